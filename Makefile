# `make run` and `make test` work from a fresh clone: they create .venv when missing.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: run serve test test-fast lint bench screenshot clean

$(STAMP): requirements.txt requirements-dev.txt
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements-dev.txt
	touch $(STAMP)

run: $(STAMP)            ## Dash's own server on http://127.0.0.1:8050
	$(BIN)/python app.py

serve: $(STAMP)          ## the production server: the image's command, on 127.0.0.1:8050
	$(BIN)/gunicorn --config gunicorn.conf.py --no-control-socket app:server

test: $(STAMP)           ## lint, then the whole suite (browser and server tests included)
	$(BIN)/ruff check .
	$(BIN)/python -m pytest

test-fast: $(STAMP)      ## lint, then every test that starts no browser and no server (2 processes)
	$(BIN)/ruff check .
	$(BIN)/python -m pytest -n 2 -m "not browser and not server"

lint: $(STAMP)
	$(BIN)/ruff check .

bench: $(STAMP)
	$(BIN)/python bench/core.py

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache .hypothesis
