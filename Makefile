# Every target bootstraps what it needs: a .venv in the repo root with pinned dependencies.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: derive test lint bench audit figures setup clean-venv c check-generated

C_STRICT := -std=c99 -Wall -Wextra -Werror -pedantic -O2
BUILD_C := build/c

$(STAMP): pyproject.toml constraints.txt
	@command -v $(PYTHON) >/dev/null || { echo "error: $(PYTHON) not found (Python >= 3.11 needed)"; exit 1; }
	@command -v cc >/dev/null || { echo "error: no C compiler 'cc' found (install gcc)"; exit 1; }
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	@$(PY) -m pip uninstall -q -y derive 2>/dev/null || true  # the distribution's old name
	$(PY) -m pip install -q -c constraints.txt -e '.[dev]'
	@touch $(STAMP)

setup: $(STAMP)

## derive: set up, run the derivation and print the analysis of the paper's point M
derive: $(STAMP)
	$(PY) -m derive derive
	$(PY) -m derive analyze

## check-generated: fail with a diff if generated/ is stale
check-generated: $(STAMP)
	$(PY) -m derive derive --check

MODELS := $(basename $(notdir $(wildcard derive/models/*.toml)))
RUNTIME := generated/runtime

## c: one strict static library per shipped model (its generated C and the runtime), and the
## 1 kHz example control loop on the paper's model
c: $(MODELS:%=$(BUILD_C)/lib%.a) $(BUILD_C)/control_loop

$(BUILD_C)/runtime/hb_runtime.o: $(RUNTIME)/hb_runtime.c $(RUNTIME)/hb_runtime.h
	@mkdir -p $(dir $@)
	cc $(C_STRICT) -I$(RUNTIME) -c $< -o $@

$(BUILD_C)/models/%.o: generated/%.c
	@mkdir -p $(dir $@)
	cc $(C_STRICT) -I$(RUNTIME) -I$(dir $<) -c $< -o $@

.SECONDEXPANSION:
$(BUILD_C)/lib%.a: $(BUILD_C)/models/%/$$*.o $(BUILD_C)/runtime/hb_runtime.o
	ar rcs $@ $^

$(BUILD_C)/control_loop: examples/control_loop.c $(BUILD_C)/libpaper.a
	cc $(C_STRICT) -Igenerated/paper -I$(RUNTIME) $< $(BUILD_C)/libpaper.a -o $@ -lm

## test: the whole test suite
test: $(STAMP)
	$(PY) -m pytest

lint: $(STAMP)
	$(PY) -m ruff check derive tests

## audit: regenerate docs/audit.md (printed formulas vs derivation)
audit: $(STAMP)
	$(PY) -m derive audit

## figures: regenerate docs/figures (Figs. 2-8 and the model comparison)
figures: $(STAMP)
	$(PY) -m derive figures
	mkdir -p build && rm -rf build/atlas_pd.zarr && $(PY) -m derive atlas --x P=5:40:40 --y D=1:7:4 --output build/atlas_pd.zarr --png docs/figures/atlas_pd.png

## bench: speed goals (not timed tests)
bench: $(STAMP)
	$(PY) -m derive.bench.bench_derivation
	$(PY) -m derive.bench.bench_continuation
	$(PY) -m derive.bench.bench_charts
	$(PY) -m derive.bench.bench_codegen
	$(PY) -m derive.bench.bench_atlas

clean-venv:
	rm -rf $(VENV)
