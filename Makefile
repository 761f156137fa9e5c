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
# (as root, e.g. in a container, JupyterLab refuses to start without --allow-root)
ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root,)
lab: $(STAMP)
	$(BIN)/jupyter lab --notebook-dir=notebooks $(ROOT_FLAG)

## make test: the whole test suite (library, doctests, homework, notebooks)
test: $(STAMP) browser-deps
	$(BIN)/python -m pytest

## make homework: every homework answer, book vs computed
homework: $(STAMP)
	$(BIN)/python -m tractorlib homework

## make bench: benchmark scripts, each prints one JSON object
bench: $(STAMP)
	@for b in benchmarks/*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis book/_build tests/artifacts

## make notebooks: rebuild notebooks/*.ipynb from notebooks/_src/ and execute them in place
## (jupyter nbconvert --execute --inplace), printing each notebook's run time
.PHONY: notebooks
notebooks: $(STAMP)
	$(BIN)/python notebooks/_src/build.py
	$(BIN)/python notebooks/_src/time_notebooks.py

## make browser-deps: headless Chromium (Debian package) for the browser tests; never a download
.PHONY: browser-deps
browser-deps:
	test -x /usr/bin/chromium || (apt-get update && apt-get install -y chromium)

## make book: the static, offline HTML book in book/_build/html (see book/README.md). MathJax
## is installed from the npm registry into book/_build/mathjax (the build's only download);
## the notebooks are executed (cached); every page is re-read (-E) and any warning fails it.
.PHONY: book
book: $(STAMP)
	@rm -f book/_build/.book-built
	$(BIN)/python book/fetch_mathjax.py
	$(BIN)/python -m sphinx -b html -W --keep-going -E -d book/_build/doctrees book book/_build/html
	@touch book/_build/.book-built
