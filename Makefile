# `make run` and `make test` work from a fresh clone: they create .venv when missing.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: run serve test lint bench screenshot clean

$(STAMP): requirements.txt requirements-dev.txt
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements-dev.txt
	touch $(STAMP)

run: $(STAMP)            ## Dash's own server on http://127.0.0.1:8050
	$(BIN)/python app.py

serve: $(STAMP)          ## the production server (gunicorn)
	$(BIN)/gunicorn --workers 2 --threads 4 --no-control-socket -b 127.0.0.1:8050 app:server

test: $(STAMP)           ## lint, then the whole suite (browser tests included)
	$(BIN)/ruff check .
	$(BIN)/python -m pytest

lint: $(STAMP)
	$(BIN)/ruff check .

bench: $(STAMP)
	$(BIN)/python bench/core.py

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache .hypothesis
