# Two commands for users: `make lab` opens the course, `make test` runs every test.
# Both create .venv on first use and reinstall only when pyproject.toml changes.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-dev

.PHONY: lab test bench bench-grading check exercises clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e ".[dev]"
	touch $@

# Jupyter refuses to run as root unless told to (containers, CI machines).
ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root)

lab: $(STAMP)
	$(BIN)/jupyter lab --notebook-dir=. $(ROOT_FLAG) course/index.ipynb

test: $(STAMP)
	$(BIN)/python -m pytest

bench: $(STAMP)
	$(BIN)/python benchmarks/bench.py

bench-grading: $(STAMP)
	$(BIN)/python benchmarks/bench_grading.py

# Self-check for self-study: grade your copy of an exercise against the hidden tests.
check: $(STAMP)
	@test -n "$(NB)" || { echo "usage: make check NB=path/to/your_copy.ipynb"; exit 2; }
	$(BIN)/python -m course_tools.selfcheck $(NB)

# Instructors: rebuild the source notebooks, then let nbgrader regenerate the releases.
# nbgrader runs alembic by name, so the venv's bin must be on PATH.
exercises: $(STAMP)
	$(BIN)/python tools/build_exercises.py
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/nbgrader generate_assignment "*" --force

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis
