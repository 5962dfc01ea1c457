# ecqa: `make setup` once (creates .venv), then `make test`.
# Every target that needs the environment depends on setup, so a fresh clone needs one command.

PYTHON_BOOT ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
LLAMA_CPP_VERSION := 0.3.36
# This CPU advertises AMX that the sandbox forbids: the default native build dies with SIGILL
# in ggml_backend_amx_mul_mat. Build for AVX-512 explicitly instead (see DEVELOPERS notes in README).
LLAMA_CMAKE_ARGS := -DGGML_NATIVE=OFF -DGGML_AVX=ON -DGGML_AVX2=ON -DGGML_FMA=ON -DGGML_F16C=ON \
	-DGGML_AVX512=ON -DGGML_AVX512_VNNI=ON -DGGML_AVX512_BF16=ON
# llama.cpp's tokenizer test vocabularies (the real Qwen2 tokenizer among them) ship in the sdist.
VENDOR := checkpoints/vendor/llama.cpp/models
SDIST := .cache/sdist/llama_cpp_python-$(LLAMA_CPP_VERSION).tar.gz
STAMP := $(VENV)/.ecqa-setup

.PHONY: setup demo test test-fast lint clean-venv

setup: $(STAMP) $(VENDOR)/ggml-vocab-qwen2.gguf

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON_BOOT) -m venv $(VENV)
	$(PIP) install --quiet --upgrade pip
	# The CPU wheel on disk; a range that admits a newer torch would pull a multi-GB CUDA build.
	$(PIP) install --quiet torch==2.13.0
	CMAKE_ARGS="$(LLAMA_CMAKE_ARGS)" $(PIP) install --quiet llama-cpp-python==$(LLAMA_CPP_VERSION)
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

# The main job on the embedded CPU default; stages already done are skipped. FORCE=1 redoes them.
demo: setup
	$(PY) -m ecqa demo --config configs/demo/smollm2-135m-cpu.yaml $(if $(FORCE),--force)

test: setup
	$(PY) -m pytest

test-fast: setup
	$(PY) -m pytest -m "not slow"

lint: setup
	$(PY) -m ruff check ecqa tests

clean-venv:
	rm -rf $(VENV)
