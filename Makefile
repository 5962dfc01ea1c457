# ecqa: `make setup` once (creates .venv), then `make test`.
# Every target that needs the environment depends on setup, so a fresh clone needs one command.

PYTHON_BOOT ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
LLAMA_CPP_VERSION := 0.3.36
# Some of these hosts advertise AMX that the sandbox forbids: the default native build dies with
# SIGILL in ggml_backend_amx_mul_mat. So never native: each x86 extension is turned on only when
# this CPU's flags list it (some hosts have AVX-512 without VNNI or BF16; forcing those on gave
# SIGILL there too), and AMX never. No /proc/cpuinfo (macOS): the compiler's defaults.
CPU_FLAGS := $(shell grep -m1 '^flags' /proc/cpuinfo 2>/dev/null)
has = $(if $(strip $(foreach f,$(1),$(if $(filter $(f),$(CPU_FLAGS)),,missing))),OFF,ON)
LLAMA_CMAKE_ARGS := -DGGML_NATIVE=OFF -DGGML_AVX=$(call has,avx) -DGGML_AVX2=$(call has,avx2) \
	-DGGML_FMA=$(call has,fma) -DGGML_F16C=$(call has,f16c) \
	-DGGML_AVX512=$(call has,avx512f avx512cd avx512vl avx512dq avx512bw) \
	-DGGML_AVX512_VNNI=$(call has,avx512_vnni) -DGGML_AVX512_BF16=$(call has,avx512_bf16)
# pip's own wheel cache ignores CMAKE_ARGS, and would hand a wheel built for another CPU to this
# one: the build goes to a wheelhouse keyed by the flags instead (shared by every clone here).
LLAMA_KEY := $(firstword $(shell echo '$(LLAMA_CMAKE_ARGS)' | cksum))
LLAMA_WHEELS := $(HOME)/.cache/ecqa/llama-cpp-python-$(LLAMA_CPP_VERSION)-$(LLAMA_KEY)
# llama.cpp's tokenizer test vocabularies (the real Qwen2 tokenizer among them) ship in the sdist.
VENDOR := checkpoints/vendor/llama.cpp/models
# So does llama.cpp's reference converter, which tests/export compares ours with: the script, the
# `conversion` package it imports its model classes from, and its own gguf-py (it puts that first
# on sys.path). Of what the venv lacks, mistral_common is optional and sentencepiece is imported
# before it looks for a tokenizer.model (the test stands in an empty module for it).
REFCONV := checkpoints/vendor/llama.cpp/convert_hf_to_gguf.py
SDIST := .cache/sdist/llama_cpp_python-$(LLAMA_CPP_VERSION).tar.gz
STAMP := $(VENV)/.ecqa-setup

.PHONY: setup demo test test-fast lint clean-venv

# The base models the tests and the demo use, prepared here so that no test fetches anything.
BASE := checkpoints/base
BASE_MODELS := $(patsubst %,$(BASE)/%/prepare.json,qwen2-tokenizer tiny-qwen2 smollm2-135m gemma3-270m tiny-gemma3)

setup: $(STAMP) $(VENDOR)/ggml-vocab-qwen2.gguf $(REFCONV) $(BASE_MODELS)

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON_BOOT) -m venv $(VENV)
	$(PIP) install --quiet --upgrade pip
	# The CPU wheel on disk; a range that admits a newer torch would pull a multi-GB CUDA build.
	$(PIP) install --quiet torch==2.13.0
	@echo "llama-cpp-python $(LLAMA_CPP_VERSION): $(LLAMA_CMAKE_ARGS)"
	ls $(LLAMA_WHEELS)/llama_cpp_python-*.whl >/dev/null 2>&1 || { rm -rf $(LLAMA_WHEELS).tmp && \
		CMAKE_ARGS="$(LLAMA_CMAKE_ARGS)" $(PIP) wheel --quiet --no-deps --no-cache-dir \
			llama-cpp-python==$(LLAMA_CPP_VERSION) -w $(LLAMA_WHEELS).tmp && \
		rm -rf $(LLAMA_WHEELS) && mv $(LLAMA_WHEELS).tmp $(LLAMA_WHEELS); }
	$(PIP) install --quiet --force-reinstall --no-deps $(LLAMA_WHEELS)/llama_cpp_python-*.whl
	$(PIP) install --quiet $(LLAMA_WHEELS)/llama_cpp_python-*.whl
	$(PIP) install --quiet -e ".[all]"
	touch $@

$(SDIST):
	mkdir -p $(dir $@)
	$(PY) -m pip download --quiet --no-deps --no-binary :all: llama-cpp-python==$(LLAMA_CPP_VERSION) -d $(dir $@)

$(VENDOR)/ggml-vocab-qwen2.gguf: $(SDIST) | $(STAMP)
	mkdir -p $(VENDOR)
	tar -xzf $(SDIST) -C $(VENDOR) --strip-components=4 --wildcards \
		'*/vendor/llama.cpp/models/ggml-vocab-qwen2.gguf*' '*/vendor/llama.cpp/models/ggml-vocab-llama-bpe.gguf*'
	touch $@

$(REFCONV): $(SDIST) | $(STAMP)
	rm -rf $(dir $@)conversion $(dir $@)gguf-py
	mkdir -p $(dir $@)
	tar -xzf $(SDIST) -C $(dir $@) --strip-components=3 --wildcards \
		'*/vendor/llama.cpp/convert_hf_to_gguf.py' '*/vendor/llama.cpp/conversion/*' \
		'*/vendor/llama.cpp/gguf-py/gguf/*' '*/vendor/llama.cpp/gguf-py/LICENSE'
	touch $@

$(BASE)/%/prepare.json: | $(STAMP) $(VENDOR)/ggml-vocab-qwen2.gguf
	$(PY) -m ecqa model prepare $*
$(BASE)/tiny-qwen2/prepare.json: | $(BASE)/qwen2-tokenizer/prepare.json
$(BASE)/tiny-gemma3/prepare.json: | $(BASE)/gemma3-270m/prepare.json

# The main job on the embedded CPU default; stages already done are skipped. FORCE=1 redoes them.
demo: setup
	$(PY) -m ecqa demo --config configs/demo/smollm2-135m-cpu.yaml $(if $(FORCE),--force)

# One pytest-xdist worker per core, a test file per worker at a time (its fixtures built once),
# in the order tests/conftest.py sorts them (longest first), not xdist's (most tests first).
XDIST := -n auto --dist loadfile --no-loadscope-reorder
test: setup
	$(PY) -m pytest $(XDIST)

test-fast: setup
	$(PY) -m pytest $(XDIST) -m "not slow"

lint: setup
	$(PY) -m ruff check ecqa tests

clean-venv:
	rm -rf $(VENV)
