# tractorlib: the two commands a newcomer needs are `make lab` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp

.PHONY: lab test venv bench homework clean

# Create the virtual environment and install the project editable with every extra.
$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test,notebooks,book]'
	touch $(STAMP)

venv: $(STAMP)

## make lab: start JupyterLab on the notebooks
lab: $(STAMP)
	$(BIN)/jupyter lab --notebook-dir=notebooks

## make test: the whole test suite (library, doctests, homework, notebooks)
test: $(STAMP)
	$(BIN)/python -m pytest

## make homework: every homework answer, book vs computed
homework: $(STAMP)
	$(BIN)/python -m tractorlib homework

## make bench: benchmark scripts, each prints one JSON object
bench: $(STAMP)
	@for b in benchmarks/*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis book/_build tests/artifacts
