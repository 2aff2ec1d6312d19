# polarcad: two commands for a fresh clone (see README.md)
#   make demo   create the environment and run the main job
#   make test   create one environment per CAD stack and run the whole suite in each
#
# build123d 0.13 (OCCT 8.0) and CadQuery 2.8 (OCCT 7.9) cannot share one
# environment: both install the module OCP. Each environment is rebuilt only
# when pyproject.toml changes.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
STACKS := build123d cadquery
VENV := .venv
PYTEST_ARGS ?=

.PHONY: demo test test-build123d test-cadquery environments bench clean

environments: $(foreach stack,$(STACKS),$(VENV)/$(stack)/.installed)

$(VENV)/%/.installed: pyproject.toml
	rm -rf $(VENV)/$*
	$(PYTHON) -m venv $(VENV)/$*
	$(VENV)/$*/bin/python -m pip install --quiet --disable-pip-version-check --upgrade "pip>=24"
	$(VENV)/$*/bin/python -m pip install --quiet --disable-pip-version-check -e ".[$*,report,test]"
	touch $@

# The demo builds the CadQuery model with the CadQuery environment's Python.
demo: environments
	$(VENV)/build123d/bin/polarcad demo --out out

# Phony targets skip pattern rules, so each stack gets an explicit rule.
run-suite = @echo "=== test suite in the $(1) stack ===" && \
	POLARCAD_EXPECT_STACK=$(1) $(VENV)/$(1)/bin/python -m pytest $(PYTEST_ARGS)

test-build123d: $(VENV)/build123d/.installed
	$(call run-suite,build123d)

test-cadquery: $(VENV)/cadquery/.installed
	$(call run-suite,cadquery)

# Both stacks run even if the first fails; the target fails if either did.
test: environments
	@status=0; \
	for stack in $(STACKS); do $(MAKE) --no-print-directory test-$$stack || status=1; done; \
	exit $$status

# Benchmarks (not part of the test run): one table, both stacks.
bench: environments
	$(VENV)/build123d/bin/python -m benchmarks.run
	$(VENV)/cadquery/bin/python -m benchmarks.run

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis out
