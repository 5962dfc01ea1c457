# Floors for the demo model as served (SmolLM2-135M, `make demo`, Q8_0, the question's-words
# grammar, lexicon levels), for a CI job that gates a retrained or requantized parser:
#   ecqa eval --server http://127.0.0.1:8000 --floors configs/eval/floors-demo.yaml --junit junit.xml
# Measured on a fresh `make demo`, 2026-12-18 (AMD EPYC, AVX2, 2 cores): exact 85.1% over the
# 1,046 default questions, human_dev 72.2, human_test 66.3, test 92.9, unseen phrasing 92.9,
# unseen vocabulary 94.0, valid 100, perception 100 (764 pairs). Each floor is 3-6 points under:
# two trainings of the same config differ by about 5 points on the 104 questions of human_test.
exact_match: 0.82
exact_match.human_dev: 0.68
exact_match.human_test: 0.60
exact_match.test: 0.89
exact_match.test_unseen_phrasing: 0.88
exact_match.test_unseen_vocab: 0.89
valid: 1.0
perception: 0.97
