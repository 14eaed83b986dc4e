# Every target bootstraps what it needs: a .venv in the repo root with pinned dependencies.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: derive test lint bench audit figures setup clean-venv c check-generated embedded qemu-test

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

## embedded: every model's libraries cross-compiled (arm-none-eabi-gcc + newlib, installed by
## nothing here: Debian's gcc-arm-none-eabi libnewlib-arm-none-eabi) into
## build/embedded/<target>/<model>/lib<model>.a with -fstack-usage (.su) and
## -fcallgraph-info=su (.ci) beside each object: target m4f (Cortex-M4F, FPv4-SP) and m7
## (Cortex-M7, FPv5-D16, double)
ARM_CC ?= arm-none-eabi-gcc
ARM_AR ?= arm-none-eabi-ar
EMBEDDED_BUILD ?= build/embedded
EMBEDDED_TARGETS := m4f m7
ARCH_m4f := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
ARCH_m7 := -mcpu=cortex-m7 -mthumb -mfloat-abi=hard -mfpu=fpv5-d16
EMBEDDED_CFLAGS := $(C_STRICT) -fno-math-errno -ffunction-sections -fdata-sections \
	-fstack-usage -fcallgraph-info=su
EMBEDDED_LIBS := $(foreach t,$(EMBEDDED_TARGETS),$(foreach m,$(MODELS),$(EMBEDDED_BUILD)/$(t)/$(m)/lib$(m).a))

embedded: $(EMBEDDED_LIBS)

.arm-cc-check:
	@command -v $(ARM_CC) >/dev/null || { echo "error: $(ARM_CC) not found (Debian: apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi)"; exit 1; }

# one object rule per target: $(1) the target
define EMBEDDED_TARGET
$(EMBEDDED_BUILD)/$(1)/runtime/hb_runtime.o: $(RUNTIME)/hb_runtime.c $(RUNTIME)/hb_runtime.h | .arm-cc-check
	@mkdir -p $$(dir $$@)
	$(ARM_CC) $(ARCH_$(1)) $(EMBEDDED_CFLAGS) -I$(RUNTIME) -c $$< -o $$@

$(EMBEDDED_BUILD)/$(1)/%.o: generated/%.c | .arm-cc-check
	@mkdir -p $$(dir $$@)
	$(ARM_CC) $(ARCH_$(1)) $(EMBEDDED_CFLAGS) -I$(RUNTIME) -I$$(dir $$<) -c $$< -o $$@
endef
# one library per target and model: $(1) the target, $(2) the model
define EMBEDDED_LIBRARY
$(EMBEDDED_BUILD)/$(1)/$(2)/lib$(2).a: $(EMBEDDED_BUILD)/$(1)/$(2)/$(2).o \
		$(EMBEDDED_BUILD)/$(1)/runtime/hb_runtime.o
	@rm -f $$@
	$(ARM_AR) rcs $$@ $$^
endef
$(foreach t,$(EMBEDDED_TARGETS),$(eval $(call EMBEDDED_TARGET,$(t))))
$(foreach t,$(EMBEDDED_TARGETS),$(foreach m,$(MODELS),$(eval $(call EMBEDDED_LIBRARY,$(t),$(m)))))

## qemu-test: link a test image per target and model that runs the library on reference
## vectors under QEMU (semihosting; qemu-system-arm, machines mps2-an386 and mps2-an500) and
## compare every output with the host build of the same driver (derive/bench/embedded.py)
qemu-test: $(STAMP) embedded
	$(PY) -m derive.bench.embedded --build $(EMBEDDED_BUILD)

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

## bench: speed goals (not timed tests)
bench: $(STAMP)
	$(PY) -m derive.bench.bench_derivation
	$(PY) -m derive.bench.bench_continuation
	$(PY) -m derive.bench.bench_charts
	$(PY) -m derive.bench.bench_codegen

clean-venv:
	rm -rf $(VENV)
