# Two commands for users: `make lab` opens the course, `make test` runs every test.
# Both create .venv on first use and reinstall only when pyproject.toml changes.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-dev

.PHONY: lab instructor hub grade report test test-fast system-packages bench bench-grading check course exercises format clean site

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

# The course's own packages get their bytecode from make (again before the tests: compileall
# redoes only what changed): an editable install writes none, and where PYTHONDONTWRITEBYTECODE
# is set (many containers and CI images) Python never writes it, so every kernel, judge and
# grader process would compile them again (0.15 s for the exercises alone).
BYTECODE := $(BIN)/python -m compileall -q course_tools modernrobotics_lib

$(STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e ".[dev]"
	$(BYTECODE)
	touch $@

# Students: copy the course and the exercises into my-work/ (once; later runs add only what is
# new and say so), then open JupyterLab on my-work/ with the student's tools.
lab: $(STAMP)
	$(BIN)/python -m course_tools.student.workspace lab

# Instructors: JupyterLab on the course directory, with formgrader and Create Assignment; the
# venv's bin on PATH (nbgrader runs alembic by name) and gradebook.db created before it starts.
instructor: $(STAMP)
	$(BIN)/python -m course_tools.student.workspace instructor

# Instructors: the class on JupyterHub at http://127.0.0.1:8000 (docs/instructor-guide.md, "A class
# on JupyterHub"): as root, one system account per line of hub/class.csv, the shared nbgrader
# exchange and the instructor's course, then the hub with its proxy from npm (package.json).
HUB_PROXY := node_modules/.bin/configurable-http-proxy

$(HUB_PROXY): package.json
	npm install --no-package-lock --no-audit --no-fund
	touch $@

hub: $(STAMP) $(HUB_PROXY)
	$(BIN)/python -m course_tools.hub setup
	$(BIN)/jupyterhub -f hub/jupyterhub_config.py

# Instructors: autograde every collected submission of one assignment with JOBS workers
# (default: the cores); run it again to grade what a killed run left (docs/instructor-guide.md).
#   make grade A=1.7-exponential-coordinates JOBS=2
grade: $(STAMP)
	$(if $(A),,$(error usage: make grade A=ASSIGNMENT [JOBS=N]))
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/python -m course_tools.grading.grade $(A) $(if $(JOBS),--jobs $(JOBS))

# Instructors: what the class got wrong in one assignment, reports/ASSIGNMENT/index.html (scores
# per task, named mistakes, integrity findings, the tasks nobody solved; docs/instructor-guide.md).
#   make report A=1.7-exponential-coordinates
report: $(STAMP)
	$(if $(A),,$(error usage: make report A=ASSIGNMENT))
	$(BIN)/python -m course_tools.grading.report $(A)

# The Debian packages of the tests, as package:command: bubblewrap, the grader's sandbox
# (tests/test_grading_hostile.py, tests/test_judge.py), and chromium, which the browser tests drive
# (nothing downloads a browser). Installed when missing, as root or with a sudo that needs no
# password; otherwise make stops and prints the command to run. make lab and make instructor do
# not need them: without bubblewrap the self-check and the grader work unsandboxed and say so
# (docs/judge.md, "The sandbox"), as on macOS or Windows.
SYSTEM_PACKAGES := bubblewrap:bwrap chromium:chromium

system-packages:
	@scripts/system-packages.sh $(SYSTEM_PACKAGES)

test: system-packages $(STAMP) $(HUB_PROXY)
	$(BYTECODE)
	$(BIN)/python -m pytest

# Everything but the slow tests (the browser, end-to-end nbgrader grading, the website build).
test-fast: system-packages $(STAMP)
	$(BYTECODE)
	$(BIN)/python -m pytest -m "not slow"

bench: $(STAMP)
	$(BIN)/python benchmarks/bench.py

# The grading benchmarks (docs/benchmarks.md); bench_selfcheck clicks Validate in chromium.
bench-grading: system-packages $(STAMP)
	$(BYTECODE)
	$(BIN)/python benchmarks/bench_grading.py
	$(BIN)/python benchmarks/bench_judge.py
	$(BIN)/python benchmarks/bench_selfcheck.py
	$(BIN)/python benchmarks/bench_hostile.py
	$(BIN)/python benchmarks/bench_class.py

# Self-check for self-study: grade your copy of an exercise against the hidden tests. Fewer
# points is an ordinary answer, not a failure of make (python -m course_tools.student.selfcheck exits 1
# for it); a notebook that cannot be graded fails (exit 2).
check: $(STAMP)
	@test -n "$(NB)" || { echo "usage: make check NB=path/to/your_copy.ipynb"; exit 2; }
	@$(BIN)/python -m course_tools.student.selfcheck "$(NB)"; status=$$?; \
	  if [ $$status -ne 1 ]; then exit $$status; fi

# Everyone: build the course website into _build/site from the course notebooks (executed) and
# the released exercises, offline (docs/site.md); open _build/site/index.html.
site: $(STAMP)
	$(BIN)/python site/build.py

# Authors: rebuild course/*.ipynb from their text sources course/*.md.
course: $(STAMP)
	$(BIN)/python -m course_tools.authoring.build_course

# Instructors: rebuild the source notebooks from the declarations, then let nbgrader regenerate
# the releases. nbgrader runs alembic by name, so the venv's bin must be on PATH.
exercises: $(STAMP)
	$(BIN)/python -m course_tools.authoring.build_exercises
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/nbgrader generate_assignment "*" --force

# Everyone: fix what ruff can fix and format the code (make test checks both).
format: $(STAMP)
	$(BIN)/ruff check --fix .
	$(BIN)/ruff format .

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis
