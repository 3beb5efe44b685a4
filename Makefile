# `make run` and `make test` work from a fresh clone: they create .venv when missing, and
# `make test` installs the system packages its tests need (Debian's Chromium, nginx and
# redis-server) when
# missing.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
#: Debian packages of the browser tests, of the scale test (nginx in front of replicas) and of
#: the class rooms' tests (redis-server);
#: installed once, then this stamp says so (checked again when this list changes).
TEST_PACKAGES := chromium chromium-driver nginx redis-server
SYSTEM_STAMP  ?= $(VENV)/.system-packages

.PHONY: run serve test test-fast lint bench screenshot image-check system-packages clean

$(STAMP): requirements.txt requirements-dev.txt
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements-dev.txt
	touch $(STAMP)

$(SYSTEM_STAMP): scripts/system-packages.sh Makefile
	bash scripts/system-packages.sh $(TEST_PACKAGES)
	mkdir -p $(dir $(SYSTEM_STAMP)) && touch $(SYSTEM_STAMP)

system-packages: $(SYSTEM_STAMP)   ## the test's system packages (apt-get as root on Debian)

run: $(STAMP)            ## Dash's own server on http://127.0.0.1:8050
	$(BIN)/python app.py

serve: $(STAMP)          ## the production server: the image's command, on 127.0.0.1:8050
	$(BIN)/python -m suspdash.ui.static .precompressed
	SUSPDASH_PRECOMPRESSED_DIR=.precompressed \
	    $(BIN)/gunicorn --config gunicorn.conf.py --no-control-socket app:server

#: pytest keeps the test modules it rewrote (their asserts) as bytecode, so the next run
#: reads them instead of rewriting them again (a machine may turn bytecode off globally).
PYTEST := PYTHONDONTWRITEBYTECODE= $(BIN)/python -m pytest

test: $(STAMP) $(SYSTEM_STAMP)  ## lint, then the whole suite (browser and server tests included, 2 processes)
	$(BIN)/ruff check .
	$(PYTEST) -n 2 --dist worksteal

test-fast: $(STAMP)      ## lint, then every test that starts no browser and no server (2 processes)
	$(BIN)/ruff check .
	$(PYTEST) -n 2 --dist worksteal -m "not browser and not server"

lint: $(STAMP)
	$(BIN)/ruff check .

bench: $(STAMP)
	$(BIN)/python bench/core.py

screenshot: $(STAMP)     ## docs/screenshot*.png: desk, phone, projector (Chromium and a CJK font)
	bash scripts/system-packages.sh chromium fonts-noto-cjk
	$(BIN)/python scripts/screenshot.py

image-check:             ## the Docker image built, run and checked with podman (installs it)
	bash scripts/container_check.sh

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache .hypothesis
