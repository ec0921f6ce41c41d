# The README's commands. Each creates .venv and installs what it needs on first use;
# the stamp file makes the second run quick (reinstalls only when pyproject.toml changes).
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: test book bench lint format notebooks clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e ".[book,test,dev]"
	touch $@

test: $(STAMP)
	$(VENV)/bin/ruff check pkg tests benchmarks
	$(VENV)/bin/ruff format --check pkg tests benchmarks
	$(PY) -m pytest

book: $(STAMP)
	@echo "The book has no chapters yet."

bench: $(STAMP)
	$(PY) benchmarks/run.py

lint: $(STAMP)
	$(VENV)/bin/ruff check pkg tests benchmarks

format: $(STAMP)
	$(VENV)/bin/ruff format pkg tests benchmarks
	$(VENV)/bin/ruff check --fix pkg tests benchmarks

clean:
	rm -rf _build .pytest_cache .hypothesis .jupyter_cache
