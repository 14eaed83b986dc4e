# Every target bootstraps what it needs: a .venv in the repo root with pinned dependencies.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: derive test test-slow test-all lint bench audit figures setup clean-venv c check-generated embedded qemu-test \
	.arm-cc-check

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

## c: one strict static library per shipped model (its generated C, its control fast path and
## the runtime with its delay line), and the 1 kHz example control loop on the paper's model
c: $(MODELS:%=$(BUILD_C)/lib%.a) $(BUILD_C)/control_loop

$(BUILD_C)/runtime/%.o: $(RUNTIME)/%.c $(wildcard $(RUNTIME)/*.h)
	@mkdir -p $(dir $@)
	cc $(C_STRICT) -I$(RUNTIME) -c $< -o $@

$(BUILD_C)/models/%.o: generated/%.c
	@mkdir -p $(dir $@)
	cc $(C_STRICT) -I$(RUNTIME) -I$(dir $<) -c $< -o $@

.SECONDEXPANSION:
# keep the objects of the libraries (intermediate files of the chains above)
.SECONDARY:
$(BUILD_C)/lib%.a: $(BUILD_C)/models/%/$$*.o $(BUILD_C)/models/%/$$*_control.o \
		$(BUILD_C)/runtime/hb_runtime.o $(BUILD_C)/runtime/hb_delay.o
	@rm -f $@
	ar rcs $@ $^

$(BUILD_C)/control_loop: examples/control_loop.c $(BUILD_C)/libpaper.a
	cc $(C_STRICT) -Igenerated/paper -I$(RUNTIME) $< $(BUILD_C)/libpaper.a -o $@ -lm

## embedded: every model's libraries cross-compiled (arm-none-eabi-gcc + newlib, installed by
## nothing here: Debian's gcc-arm-none-eabi libnewlib-arm-none-eabi) into
## build/embedded/<target>/<model>/lib<model>.a with -fstack-usage (.su) and
## -fcallgraph-info=su (.ci) beside each object: m4f (Cortex-M4F, FPv4-SP: the float library
## <model>_float.c, its control fast path and the runtime built with -DHB_FLOAT=1), m7
## (Cortex-M7, FPv5-D16: the double library <model>.c, its control fast path, the runtime),
## m4f-double (the double library on the Cortex-M4F, for comparison: software double).
## A model without a float library (<model>_float.c) gets its double one on m4f.
ARM_CC ?= arm-none-eabi-gcc
ARM_AR ?= arm-none-eabi-ar
EMBEDDED_BUILD ?= build/embedded
EMBEDDED_TARGETS := m4f m7 m4f-double
ARCH_m4f := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
ARCH_m4f-double := $(ARCH_m4f)
ARCH_m7 := -mcpu=cortex-m7 -mthumb -mfloat-abi=hard -mfpu=fpv5-d16
REAL_m4f := float
REAL_m4f-double := double
REAL_m7 := double
EMBEDDED_CFLAGS := $(C_STRICT) -fno-math-errno -ffunction-sections -fdata-sections \
	-fstack-usage -fcallgraph-info=su
# the float build: no double anywhere (-Wdouble-promotion), the runtime's float API
FLOAT_CFLAGS := -DHB_FLOAT=1 -Wdouble-promotion
EMBEDDED_LIBS := $(foreach t,$(EMBEDDED_TARGETS),$(foreach m,$(MODELS),$(EMBEDDED_BUILD)/$(t)/$(m)/lib$(m).a))
# the sources of a model's library of a precision: $(1) the model, $(2) double or float
model_sources = $(if $(filter float,$(2)),$(if $(wildcard generated/$(1)/$(1)_float.c),$(wildcard generated/$(1)/$(1)_float.c generated/$(1)/$(1)_control_float.c),$(call model_sources,$(1),double)),$(wildcard generated/$(1)/$(1).c generated/$(1)/$(1)_control.c))
runtime_sources = $(wildcard $(RUNTIME)/hb_runtime.c $(RUNTIME)/hb_delay.c)
# the precision really built for a model on a target (float only where the model has it)
model_real = $(if $(filter float,$(REAL_$(2))),$(if $(wildcard generated/$(1)/$(1)_float.c),float,double),double)

embedded: $(EMBEDDED_LIBS)

.arm-cc-check:
	@command -v $(ARM_CC) >/dev/null || { echo "error: $(ARM_CC) not found (Debian: apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi)"; exit 1; }

# one object of a target: $(1) target, $(2) source, $(3) object, $(4) extra flags
define EMBEDDED_OBJECT
$(3): $(2) $(wildcard $(RUNTIME)/*.h) $(wildcard $(dir $(2))*.h) | .arm-cc-check
	@mkdir -p $$(dir $$@)
	$(ARM_CC) $(ARCH_$(1)) $(EMBEDDED_CFLAGS) $(4) -I$(RUNTIME) -I$(dir $(2)) -c $(2) -o $(3)
endef
# the runtime of a target in both precisions: build/embedded/<t>/runtime/<name>[_float].o
$(foreach t,$(EMBEDDED_TARGETS),$(foreach s,$(runtime_sources),\
	$(eval $(call EMBEDDED_OBJECT,$(t),$(s),$(EMBEDDED_BUILD)/$(t)/runtime/$(notdir $(s:.c=.o)),))\
	$(eval $(call EMBEDDED_OBJECT,$(t),$(s),$(EMBEDDED_BUILD)/$(t)/runtime/$(notdir $(s:.c=_float.o)),$(FLOAT_CFLAGS)))))
# one library per target and model: $(1) the target, $(2) the model, $(3) its precision
define EMBEDDED_LIBRARY
$(foreach s,$(call model_sources,$(2),$(3)),$(eval $(call EMBEDDED_OBJECT,$(1),$(s),$(EMBEDDED_BUILD)/$(1)/$(2)/$(notdir $(s:.c=.o)),$(if $(filter float,$(3)),$(FLOAT_CFLAGS)))))
$(EMBEDDED_BUILD)/$(1)/$(2)/lib$(2).a: $(foreach s,$(call model_sources,$(2),$(3)),$(EMBEDDED_BUILD)/$(1)/$(2)/$(notdir $(s:.c=.o))) \
		$(foreach s,$(runtime_sources),$(EMBEDDED_BUILD)/$(1)/runtime/$(notdir $(s:.c=$(if $(filter float,$(3)),_float).o)))
	@rm -f $$@
	$(ARM_AR) rcs $$@ $$^
	@echo $(3) > $(EMBEDDED_BUILD)/$(1)/$(2)/precision
endef
$(foreach t,$(EMBEDDED_TARGETS),$(foreach m,$(MODELS),$(eval $(call EMBEDDED_LIBRARY,$(t),$(m),$(call model_real,$(m),$(t))))))

## qemu-test: link a test image per target and model that runs the library on reference
## vectors under QEMU (semihosting; qemu-system-arm, machines mps2-an386 and mps2-an500) and
## compare every output with the host build of the same driver (derive/bench/embedded.py)
qemu-test: $(STAMP) embedded
	$(PY) -m derive.bench.embedded --build $(EMBEDDED_BUILD)

## test: the test suite but for the long reference runs (marked slow), on every CPU
## (pytest-xdist, one test file per worker: a file's module fixtures are built once)
## test-slow: the long reference runs alone; CI (.ci/run) runs both; test-all: the two at once
TEST_JOBS ?= $(shell nproc 2>/dev/null || echo 1)
PYTEST := $(PY) -m pytest -n $(TEST_JOBS) --dist loadfile
test: $(STAMP)
	$(PYTEST) -m "not slow"

test-slow: $(STAMP)
	$(PYTEST) -m slow

test-all: $(STAMP)
	$(PYTEST)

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
	$(PY) -m derive.bench.bench_embedded
	$(PY) -m derive.bench.bench_atlas
	$(PY) -m derive.bench.bench_tests

clean-venv:
	rm -rf $(VENV)
