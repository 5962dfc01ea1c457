# End-to-end planning benchmark: both planners over the generated test homes and questions.
#   ecqa bench e2e --config configs/bench/e2e.yaml
# Override any key on the command line, or add the real parser (the gold one always runs):
#   ecqa bench e2e --config configs/bench/e2e.yaml --server http://127.0.0.1:8080 visibility=0.5 limit=300
data: data/ecqa            # ecqa data generate --config configs/data/ecqa.yaml --out data/ecqa
splits: [test]             # also: test_unseen_phrasing, test_unseen_vocab (same homes)
limit: 0                   # questions per split; 0: all 1500
server: null               # ECQA server URL for ecqa.client
planners: [sequential, one-step]
seed: 0                    # the simulator's occlusion draws
visibility: 0.7            # a small thing on furniture is seen from the room 7 times in 10
budget: 40                 # looks per question; a whole-home search of a 9-room home takes about 30
judge:
  url: null                # an OpenAI-compatible base URL (http://host:8000/v1); null: the offline matcher
  model: gpt-4o-mini
  api_key_env: OPENAI_API_KEY
  timeout_s: 60.0
out: benchmarks/results/e2e
