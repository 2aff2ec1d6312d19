# polarcad: two commands for a fresh clone (see README.md)
#   make demo   create an environment with build123d and the report extra only, run the demo
#   make test   the static checks, then the whole suite in each CAD stack's environment
#               and the core suite in an environment with numpy only
#   make fuzz   the bad-input tests with many random examples (FUZZ_EXAMPLES=2000 per test; not in make test)
#
# build123d 0.13 (OCCT 8.0) and CadQuery 2.8 (OCCT 7.9) cannot share one
# environment: both install the module OCP. Each environment is rebuilt only
# when the project's requirements in pyproject.toml change.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
STACKS := build123d cadquery
VENV := .venv
PYTEST_ARGS ?=
PIP := -m pip install --quiet --disable-pip-version-check
# Coverage floor of the whole package over both stacks' runs (measured 91% when it was set; `make test`
# prints the figure). Below it, tests were lost or code was added without them.
COVERAGE_FLOOR := 90

.PHONY: demo test check test-core test-build123d test-cadquery coverage environments bench bench-check fuzz clean

environments: $(foreach stack,$(STACKS),$(VENV)/$(stack)/.installed) $(VENV)/core/.installed

# What the environments are made of: the [project] and [build-system] tables of pyproject.toml.
# The stamp changes only when they do (a tool's configuration there rebuilds nothing).
$(VENV)/requirements.stamp: pyproject.toml
	@mkdir -p $(VENV)
	@$(PYTHON) -c "import json, tomllib; d = tomllib.load(open('pyproject.toml', 'rb')); \
	print(json.dumps([d['project'], d['build-system']], sort_keys=True))" > $@.new
	@cmp -s $@.new $@ && rm $@.new || mv $@.new $@

# A stack's environment: the stack, reports, the suite's runner, its peers, the static checks and the
# compiled kernels (fast: numba). The core environment stays numpy only: it proves numpy works without them.
$(VENV)/%/.installed: $(VENV)/requirements.stamp
	rm -rf $(VENV)/$*
	$(PYTHON) -m venv $(VENV)/$*
	$(VENV)/$*/bin/python $(PIP) --upgrade "pip>=24"
	if [ "$*" = core ]; then \
	    $(VENV)/$*/bin/python $(PIP) -e ".[test]"; \
	elif [ "$*" = demo ]; then \
	    $(VENV)/$*/bin/python $(PIP) ".[build123d,report]"; \
	else \
	    $(VENV)/$*/bin/python $(PIP) -e ".[$*,report,test,crosscheck,check,browser,dask,fast]"; \
	fi
	touch $@

# The demo needs one stack and the report extra, nothing the tests use (the CadQuery model is
# built in .venv/cadquery when that environment exists, and skipped with a line otherwise).
demo: $(VENV)/demo/.installed
	$(VENV)/demo/bin/python $(PIP) --no-deps --force-reinstall .  # this clone's code, installed as a user installs it
	$(VENV)/demo/bin/polarcad demo --out out

# Linter, type checker and import-layer contract: zero findings.
check: $(VENV)/build123d/.installed
	$(VENV)/build123d/bin/ruff check .
	$(VENV)/build123d/bin/mypy
	$(VENV)/build123d/bin/lint-imports

# Phony targets skip pattern rules, so each stack gets an explicit rule.
run-suite = @echo "=== test suite in the $(1) stack ===" && \
	POLARCAD_EXPECT_STACK=$(1) COVERAGE_FILE=.coverage.$(1) $(VENV)/$(1)/bin/python -m pytest \
	--cov --cov-report= $(PYTEST_ARGS)

test-core: $(VENV)/core/.installed
	@echo "=== core suite with numpy only (no CAD stack) ==="
	POLARCAD_EXPECT_STACK=none $(VENV)/core/bin/python -m pytest $(PYTEST_ARGS) tests/core tests/test_package.py tests/test_layers.py tests/test_sizes.py polarcad/core polarcad/errors.py polarcad/examples README.md

test-build123d: $(VENV)/build123d/.installed
	$(call run-suite,build123d)

test-cadquery: $(VENV)/cadquery/.installed
	$(call run-suite,cadquery)

# Line and branch coverage of the package, both stacks' runs combined (child processes are not measured).
coverage: $(VENV)/build123d/.installed
	@$(VENV)/build123d/bin/python -m coverage combine --keep --quiet .coverage.build123d .coverage.cadquery
	@total=$$($(VENV)/build123d/bin/python -m coverage report --format=total --fail-under=$(COVERAGE_FLOOR)); status=$$?; \
	echo "coverage of polarcad over both stacks: $$total% (floor $(COVERAGE_FLOOR)%)"; exit $$status

# Every part runs even if one fails; the target fails if any did. The three suites run at once
# (one process each, on the machine's two cores: about 15 minutes instead of 25 one after the
# other); each suite's output is printed whole when it ends (--output-sync), never interleaved.
test: environments
	@status=0; \
	$(MAKE) --no-print-directory check || status=1; \
	$(MAKE) --no-print-directory --keep-going --jobs 3 --output-sync=target \
	    test-core $(foreach stack,$(STACKS),test-$(stack)) || status=1; \
	$(MAKE) --no-print-directory coverage || status=1; \
	exit $$status

# Benchmarks (not part of the test run): one table, both stacks.
bench: environments
	$(VENV)/build123d/bin/python -m benchmarks.run
	$(VENV)/cadquery/bin/python -m benchmarks.run

# The same run, failing when a row misses its target; writes benchmarks/RESULTS.md.
# Both stacks run even if the first misses a target; the target fails if either did.
bench-check: environments
	@status=0; \
	$(VENV)/build123d/bin/python -m benchmarks.run --check --results benchmarks/RESULTS.md --readme README.md || status=1; \
	$(VENV)/cadquery/bin/python -m benchmarks.run --check --results benchmarks/RESULTS.md --append || status=1; \
	exit $$status

# The bad-input tests (one module per layer, a few derandomized examples each in `make test`) with many
# fresh random examples: FUZZ_EXAMPLES per test, in both stacks and the numpy-only environment.
FUZZ_EXAMPLES ?= 2000
FUZZ_TESTS = $(wildcard tests/*/test_bad_input.py tests/*/*/test_bad_input.py)
fuzz: environments
	@status=0; \
	POLARCAD_FUZZ_EXAMPLES=$(FUZZ_EXAMPLES) $(VENV)/core/bin/python -m pytest -q -p no:cacheprovider tests/core/test_bad_input.py || status=1; \
	for stack in $(STACKS); do \
	    POLARCAD_FUZZ_EXAMPLES=$(FUZZ_EXAMPLES) $(VENV)/$$stack/bin/python -m pytest -q -p no:cacheprovider $(FUZZ_TESTS) || status=1; \
	done; \
	exit $$status

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis out .coverage .coverage.*
