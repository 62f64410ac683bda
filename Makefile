# etaxi-cosim: common commands. Every target sets up the virtual environment first.
PY ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: setup browser demo test test-fast lint format bench clean

# The report test opens index.html in Debian's headless chromium; as root, 'make test' installs it.
BROWSER_DEP := $(if $(filter 0,$(shell id -u)),browser,)

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e ".[dev]"
	touch $(STAMP)

setup: $(STAMP)  ## create .venv and install the package with its dependencies

browser:  ## install Debian's chromium (headless browser of the report test) if missing; needs root
	@if [ ! -x /usr/bin/chromium ]; then \
		DEBIAN_FRONTEND=noninteractive apt-get update -qq && \
		DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium; fi

demo: setup  ## the main job on the embedded default: the small EDDF day, then chapter 5
	$(BIN)/etaxi day --airport EDDF --schedule fleets/schedules/EDDF-small.csv --fleet HubAir --out runs/demo
	$(BIN)/etaxi reproduce ch5 --out reports/ch5

test: setup $(BROWSER_DEP)  ## install everything and run the test suite
	$(BIN)/python -m pytest -q

test-fast: setup  ## the test suite without the slow (end-to-end) tests
	$(BIN)/python -m pytest -q -m "not slow"

lint: setup
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

format: setup
	$(BIN)/ruff format .
	$(BIN)/ruff check --fix .

bench: setup  ## print the benchmark figures
	for b in benchmarks/bench_*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

clean:
	rm -rf $(VENV) .pytest_cache build *.egg-info
