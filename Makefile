# tractorlib: the two commands a newcomer needs are `make lab` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp
# Debian's Chromium for the browser tests (the tests read it as TRACTORLIB_CHROMIUM)
CHROMIUM ?= /usr/bin/chromium
export TRACTORLIB_CHROMIUM := $(CHROMIUM)

.PHONY: lab test check lint venv bench bench-compare homework clean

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

## make test: lint and format check (ruff), then the whole test suite (library, doctests,
## homework, notebooks, the book, the browser tests). This is what CI runs (.ci/run).
test: $(STAMP) browser-deps lint
	$(BIN)/python -m pytest $(PYTEST_ARGS)

## make lint: ruff's linter and its format check ([tool.ruff] in pyproject.toml)
lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

## make check: the quick loop while editing (about two minutes): library tests and doctests.
## Deselected by marker: browser, slow and book (needs the built book) tests; not collected:
## the notebooks (only tests/ and tractorlib/ are given, so nbval finds none).
## Extra pytest options for `make check` or `make test`: PYTEST_ARGS="-x -k ride".
check: $(STAMP)
	$(BIN)/python -m pytest -m "not browser and not slow and not book" $(PYTEST_ARGS) tests tractorlib

## make check-oldest: the quick loop (`make check`'s selection) in a second venv, .venv-oldest,
## with every declared dependency at exactly its floor (.ci/oldest_constraints.py turns each
## `>=X` in pyproject.toml into `==X`): the floors are promises, this keeps them.
OLDEST       := .venv-oldest
OLDEST_STAMP := $(OLDEST)/.installed-stamp
$(OLDEST_STAMP): pyproject.toml .ci/oldest_constraints.py
	test -x $(OLDEST)/bin/python || $(PYTHON) -m venv $(OLDEST)
	$(OLDEST)/bin/python -m pip install --quiet --upgrade pip
	$(OLDEST)/bin/python .ci/oldest_constraints.py > $(OLDEST)/constraints.txt
	$(OLDEST)/bin/python -m pip install --quiet -c $(OLDEST)/constraints.txt -e '.[test,notebooks]'
	touch $(OLDEST_STAMP)

.PHONY: check-oldest
check-oldest: $(OLDEST_STAMP)
	$(OLDEST)/bin/python -m pip list --format=freeze > $(OLDEST)/installed.txt
	$(OLDEST)/bin/python -m pytest -m "not browser and not slow and not book" $(PYTEST_ARGS) tests tractorlib

## make homework: every homework answer, book vs computed
homework: $(STAMP)
	$(BIN)/python -m tractorlib homework

## make bench: benchmark scripts, each prints one JSON object; then the timing targets
## (tests marked `benchmark`, never part of `make test` or `make check`). On a quiet machine.
bench: $(STAMP)
	@for b in benchmarks/*.py; do [ $$b = benchmarks/compare.py ] && continue; \
	  echo "== $$b"; $(BIN)/python $$b || exit 1; done
	$(BIN)/python -m pytest -m benchmark -q $(PYTEST_ARGS) tests

## make bench-compare OLD=<git revision or folder>: solver, widgets and dynamics benchmarks
## of OLD and of this tree, alternately in one run (ABBA); medians and new/old as JSON.
bench-compare: $(STAMP)
	@test -n "$(OLD)" || { echo "make bench-compare OLD=<git revision or folder>"; exit 2; }
	$(BIN)/python benchmarks/compare.py $(OLD) $(COMPARE_ARGS)

clean:
	rm -rf $(VENV) $(OLDEST) .pytest_cache .hypothesis book/_build tests/artifacts

## make notebooks: rebuild notebooks/*.ipynb from notebooks/_src/ and execute them in place
## (jupyter nbconvert --execute --inplace), printing each notebook's run time
.PHONY: notebooks
notebooks: $(STAMP)
	$(BIN)/python notebooks/_src/build.py
	$(BIN)/python notebooks/_src/time_notebooks.py

## make browser-deps: headless Chromium (Debian package) for the browser tests; never a
## browser download. As root with apt-get (CI, containers) it installs `chromium` when
## $(CHROMIUM) is missing; otherwise it only says so, and the browser tests skip
## (with that reason) -- except under CI=true, where they fail.
.PHONY: browser-deps
browser-deps:
	@if test -x $(CHROMIUM); then :; \
	elif test "$$(id -u)" = 0 && command -v apt-get >/dev/null; then \
	  apt-get update && apt-get install -y chromium; \
	else \
	  echo "browser-deps: $(CHROMIUM) is missing and cannot be installed here (needs root" \
	       "and apt-get: apt-get install chromium); the browser tests will skip" \
	       "(under CI=true they fail)."; \
	fi

## make book: the static, offline HTML book in book/_build/html (see book/README.md). Needs
## only the `book` extra (Sphinx, myst-nb, sphinx-book-theme, sphinxcontrib-bibtex,
## sphinx-mathjax-offline); no network. The notebooks are executed (cached); every page is
## re-read (-E) and any warning fails the build.
.PHONY: book
book: $(STAMP)
	@rm -f book/_build/.book-built
	$(BIN)/python -m sphinx -b html -W --keep-going -E -d book/_build/doctrees book book/_build/html
	@touch book/_build/.book-built
