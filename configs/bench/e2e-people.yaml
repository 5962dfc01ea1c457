# End to end on the questions people wrote and asked (data/eval/human.jsonl, real.jsonl): each in
# a home built around its gold pattern (ecqa.planner.around), the right answer the planner's with
# the gold pattern there. With a server, n_best 3 also runs server+map: the most confident reading
# the map can hold, and a question back (answered from the gold) below ask_below.
#   ecqa bench e2e --config configs/bench/e2e-people.yaml --server http://127.0.0.1:8000
# The held-out splits are scored only to report (counts); choose ask_below on the dev ones:
#   ecqa bench e2e --config configs/bench/e2e-people.yaml --server URL 'splits=[human_dev,real_dev]'
questions: [data/eval/human.jsonl, data/eval/real.jsonl]
splits: [human_test, real_test]
limit: 0
server: null
planners: [sequential]
seed: 0
visibility: 0.7
budget: 40
n_best: 3
ask_below: 0.5
out: benchmarks/results/e2e-people
