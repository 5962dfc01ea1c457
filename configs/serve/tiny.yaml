# A tiny random Qwen2 GGUF: the server's plumbing in a second, no model quality.
#   ecqa serve --config configs/serve/tiny.yaml --model /tmp/tiny-chat.gguf --port 8001
# (tests/serving/serve_helpers.write_tiny_chat_gguf writes such a file.)
# Override on the command line: ecqa serve --config configs/serve/tiny.yaml --model /tmp/tiny-chat.gguf queue_size=1
engine: llama-cpp
model: /tmp/tiny-chat.gguf
model_name: tiny-random-qwen2
n_threads: 1          # one thread: the tests share a 2-core machine
n_threads_batch: 1
n_ctx: 512
max_tokens: 24        # a random model rambles; a short budget keeps every request fast
instances: 1
queue_size: 8
deadline_s: 5.0
