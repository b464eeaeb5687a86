# lg-avc quick start:  `make reports` builds every report, `make test` runs every test.
# Both create the virtual environment .venv (Python 3.11) on first use.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   ?= .venv
BIN    := $(VENV)/bin
# Tests to run (default: every test and every notebook, the testpaths of pyproject.toml).
TESTS  ?=

# The environment is built from the Python it was made with and the pins: a fingerprint of
# both names the stamp, so another Python (or other pins) is noticed however old the files.
WANT_PY     := $(shell $(PYTHON) -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null)
FINGERPRINT := $(shell { echo $(WANT_PY); cat requirements.txt pyproject.toml; } | cksum | cut -d' ' -f1)
STAMP       := $(VENV)/.installed-$(FINGERPRINT)

# Whatever the user's shell has, these would change what the tests or the kernels see: the
# kernels' own environment is pinned by tools/kernel_environment.py, the shell's is cleaned here.
unexport MPLBACKEND PYTHONPATH PYTHONWARNINGS PYTHONSTARTUP PYTHONOPTIMIZE PYTHONDEVMODE \
         PYTHONINSPECT PYTEST_ADDOPTS PYTEST_PLUGINS JUPYTER_PATH
export PYTHONHASHSEED := 0

# jupyter refuses to run as root without --allow-root (containers, devcontainers, CI).
ALLOW_ROOT := $(if $(filter 0,$(shell id -u)),--allow-root)

.PHONY: all venv reports test lab clean

all: test

venv: $(STAMP)

$(STAMP):
	@test -n "$(WANT_PY)" || { echo "make: no Python found (PYTHON=$(PYTHON)); install Python 3.11 or pass PYTHON=/path/to/python3.11" >&2; exit 1; }
	@have=$$($(BIN)/python -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null); \
	if [ -d $(VENV) ] && [ "$$have" != "$(WANT_PY)" ]; then \
	  echo "make: $(VENV) was built by Python $${have:-that no longer runs}, not $(WANT_PY) ($(PYTHON)): rebuilding it"; \
	  rm -rf $(VENV); \
	fi
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet -r requirements.txt
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	rm -f $(VENV)/.installed $(VENV)/.installed-*
	touch $(STAMP)

## Execute every notebook in place, refresh figures/ and the ledger CSV, write HTML to reports/.
# Byte-compile lg_avc first (where the checkout is writable): every notebook kernel imports it,
# and where PYTHONDONTWRITEBYTECODE is set nothing else would write the cache.
reports: $(STAMP)
	@if [ -w lg_avc ]; then $(BIN)/python -m compileall -q lg_avc; fi
	$(BIN)/python tools/build_reports.py

## Unit tests and strict nbval over every notebook (nothing under the checkout is written).
test: $(STAMP)
	@if [ -w lg_avc ]; then $(BIN)/python -m compileall -q lg_avc; fi
	$(BIN)/python -m pytest $(TESTS)

## Explore the workbook interactively: JupyterLab with the workbook's server configuration
## (jupyter/: saving normalises notebooks as the report builder does), no news or update
## check, CurveZMQ between server and kernels.
LAB_FLAGS := --LabApp.news_url= --LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate \
	--KernelManager.transport_encryption=auto
lab: $(STAMP)
	JUPYTER_CONFIG_PATH="$(CURDIR)/jupyter$${JUPYTER_CONFIG_PATH:+:$$JUPYTER_CONFIG_PATH}" \
	  $(BIN)/jupyter lab $(LAB_FLAGS) $(ALLOW_ROOT) notebooks/00_index.ipynb

# Caches of the checkout; the environment's own (.venv) and version control's are kept.
clean:
	rm -rf reports .pytest_cache
	find . \( -path ./$(VENV) -o -path ./.git -o -path './.venv*' \) -prune -o \
	     -name __pycache__ -type d -prune -exec rm -rf {} +
