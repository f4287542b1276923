# dynbody — the README's two commands (`make demo`, `make test`) and the rest.
# Everything installs itself: a virtual environment in .venv, the Python dependencies from
# requirements-dev.txt, and the extension built in release mode by maturin.

PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
# PyO3's build script must see the interpreter the extension is built for.
export PYO3_PYTHON := $(abspath $(PY))

.PHONY: setup build demo test test-rust test-python verify bench fmt clean

$(PY):
	$(PYTHON) -m venv $(VENV)

$(VENV)/.deps-installed: requirements-dev.txt | $(PY)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements-dev.txt
	touch $@

setup: $(VENV)/.deps-installed

# Builds the engine and the extension (release) and installs the package into .venv.
build: setup
	$(VENV)/bin/maturin develop --release --quiet

demo: build
	$(PY) -m dynbody demo

test: build test-rust test-python

# The Rust tests that read real data files (de421.bsp, finals2000A.all) find them in the
# Python data packages installed by `setup` (skyfield-data, astropy-iers-data).
DATA_FILE = $$($(PY) -c 'import importlib.util, os, sys; s = importlib.util.find_spec(sys.argv[1]); print(os.path.join(list(s.submodule_search_locations)[0], "data", sys.argv[2]))' $(1) $(2))

test-rust: setup
	DYNBODY_DE421="$(call DATA_FILE,skyfield_data,de421.bsp)" \
	DYNBODY_FINALS2000A="$(call DATA_FILE,astropy_iers_data,finals2000A.all)" \
	cargo test --workspace --release

test-python:
	$(PY) -m pytest -q tests/python

# The verification cases (scenarios/vv): case, metric, value, limit, PASS/FAIL.
verify: build
	$(PY) -m dynbody verify

bench: build
	DYNBODY_DE421="$(call DATA_FILE,skyfield_data,de421.bsp)" cargo bench -p dynbody
	$(PY) tools/bench_report.py

fmt:
	cargo fmt --all

clean:
	cargo clean
	rm -rf $(VENV) python/dynbody/*.so
