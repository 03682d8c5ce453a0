# fuzzyacc: `make run` (the main job) and `make test` (the whole suite) on a fresh machine.
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
PEERS := .venv-peers
export FUZZYACC_PEERS_PYTHON := $(abspath $(PEERS))/bin/python

.PHONY: run test lint docs bench peers fuzzylite-tool browser clean

# the core install alone for the main job; everything (all extras, the test tools) for
# the suite
$(VENV)/.core: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/python -m pip install -q --upgrade pip
	$(VENV)/bin/python -m pip install -q -e .
	touch $@

$(VENV)/.installed: $(VENV)/.core
	$(VENV)/bin/python -m pip install -q -e ".[test]"
	touch $@

# Peer libraries (bench extra) need numpy < 2: they get an environment of their own.
$(PEERS)/.installed: pyproject.toml
	$(PYTHON) -m venv $(PEERS)
	$(PEERS)/bin/python -m pip install -q --upgrade pip
	$(PEERS)/bin/python -m pip install -q $$($(PYTHON) bench/extra.py bench)
	touch $@

peers: $(PEERS)/.installed

# Debian's fuzzylite (the C++ library's command-line tool) for the .fis checks; the
# tests that need it skip, saying so, where it cannot be installed.
fuzzylite-tool:
	@command -v fuzzylite >/dev/null 2>&1 || { \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then \
	    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq fuzzylite) \
	      >/dev/null 2>&1 || echo "note: could not install Debian's fuzzylite"; \
	  else echo "note: Debian's fuzzylite is not installed (needs root and apt-get)"; fi; }

# Debian's Chromium and ChromeDriver for the report's rendering test; the test skips,
# saying so, where they cannot be installed.
browser:
	@command -v chromedriver >/dev/null 2>&1 || { \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then \
	    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	      chromium chromium-driver) >/dev/null 2>&1 || echo "note: could not install chromium"; \
	  else echo "note: chromium is not installed (needs root and apt-get)"; fi; }

run: $(VENV)/.core
	$(VENV)/bin/fuzzyacc run paper --settings paper --out out --json out/paper.jsonl

lint: $(VENV)/.installed
	$(VENV)/bin/ruff check src tests bench
	$(VENV)/bin/ruff format --check src tests bench

# the documentation site and its API reference, under out/site (warnings are errors)
docs: $(VENV)/.installed
	$(VENV)/bin/python -m mkdocs build --strict

# two workers, a test file each at a time (its module fixtures run once): the suite's
# heavy files (the MPC on the standard suite, the kernels' first compile) split over
# two cores
TEST_WORKERS ?= 2

test: $(VENV)/.installed $(PEERS)/.installed fuzzylite-tool browser lint
	$(VENV)/bin/python -m pytest -q -n $(TEST_WORKERS) --dist loadfile

# bench/records.py is no benchmark: it saves and checks records around a refactor
bench: $(VENV)/.installed $(PEERS)/.installed
	@for b in bench/*.py; do case $$b in bench/extra.py|bench/records.py|bench/_*) continue;; esac; \
	  echo "== $$b"; $(VENV)/bin/python $$b || exit 1; done

clean:
	rm -rf $(VENV) $(PEERS) out .pytest_cache
