# The demo model (SmolLM2-135M tuned on ECQA by `make demo`, Q8_0) under llama.cpp, on loopback:8000.
#   ecqa serve --config configs/serve/demo.yaml
#   ECQA_API_KEY=secret ecqa serve --config configs/serve/demo.yaml --host 0.0.0.0   # exposed: set a key
# Override on the command line: ecqa serve --config configs/serve/demo.yaml n_threads=4 queue_size=16
# The file is what `make demo` writes (ecqa export --model checkpoints/demo/merged --out checkpoints/demo/export --name ecqa).
engine: llama-cpp
model: checkpoints/demo/export/ecqa-Q8_0.gguf
model_name: ecqa-demo
n_threads: 0          # half the cores, for the prompt too (n_threads_batch 0 = n_threads)
n_ctx: 512            # a 512-character question is ~150 tokens, the prompt ~30 more, a pattern <64
max_tokens: 64
grammar: true         # every 200 is a valid pattern by construction, and ecqa.pattern.parse checks it again
prompt_lookup: auto   # lookup drafts if this host's passes make them pay (timed at load; docs/serving.md)
instances: 1          # one model copy; a second helps only with free cores and memory
queue_size: 8
deadline_s: 10.0
