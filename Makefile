# lg-avc quick start:  `make reports` builds every report, `make test` runs every test.
# Both create the virtual environment .venv (Python 3.11) on first use.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: all venv reports test lab clean

all: test

venv: $(STAMP)

$(STAMP): requirements.txt pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet -r requirements.txt
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	touch $(STAMP)

## Execute every notebook in place, refresh figures/ and the ledger CSV, write HTML to reports/.
# Byte-compile lg_avc first: every notebook kernel imports it, and where
# PYTHONDONTWRITEBYTECODE is set nothing else would write the cache.
reports: $(STAMP)
	$(BIN)/python -m compileall -q lg_avc
	$(BIN)/python tools/build_reports.py

## Unit tests and strict nbval over every notebook.
test: $(STAMP)
	$(BIN)/python -m compileall -q lg_avc
	$(BIN)/python -m pytest

## Explore the workbook interactively: JupyterLab with the workbook's server configuration
## (jupyter/: saving normalises notebooks as the report builder does), no news or update
## check, CurveZMQ between server and kernels.
LAB_FLAGS := --LabApp.news_url= --LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate \
	--KernelManager.transport_encryption=auto
lab: $(STAMP)
	JUPYTER_CONFIG_PATH="$(CURDIR)/jupyter$${JUPYTER_CONFIG_PATH:+:$$JUPYTER_CONFIG_PATH}" \
	  $(BIN)/jupyter lab $(LAB_FLAGS) $$([ "$$(id -u)" = 0 ] && echo --allow-root) notebooks/00_index.ipynb

clean:
	rm -rf reports .pytest_cache
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
