# Floors for the demo model as served (SmolLM2-135M, `make demo`, Q8_0, the question's-words
# grammar, lexicon levels), for a CI job that gates a retrained or requantized parser:
#   ecqa eval --server http://127.0.0.1:8000 --floors configs/eval/floors-demo.yaml --junit junit.xml
# Set on `make demo` of 2026-12-24 (AMD EPYC, AVX2, 2 cores), seed 0, on the 1,149 questions
# the demo scores: exact 78.9%, real_dev 60.9, real_test 55.6, human_dev 91.1, human_test 89.4,
# test 93.2, valid 100, perception 97.6 (790 pairs; 100 on the generated and human-written ones).
# Each floor is about 4-5 points under: two trainings of the same config have differed by 5
# points on the 104 questions of human_test. The mix of 12-25 (1,223 real questions twice; AMD
# EPYC AVX-512), seeds 0 / 1: exact 80.2 / 79.9, real_dev 62.3 / 66.7, real_test 59.5 / 57.3,
# human_dev 92.2 / 90.7, human_test 86.5 / 85.6, test 93.8 / 93.2, perception 96.7 / 97.6: both
# clear every floor, human_test by 1.6 to 2.5 points, so the floors stand. The unseen phrasing and vocabulary splits were not
# scored on this model (93.5 and 97.0 on the one before): their floors are the generated splits'
# targets. The overall floor also averages those 336 unmeasured questions, so it is lower still.
exact_match: 0.74
exact_match.real_dev: 0.56
exact_match.real_test: 0.51
exact_match.human_dev: 0.87
exact_match.human_test: 0.84
exact_match.test: 0.89
exact_match.test_unseen_phrasing: 0.85
exact_match.test_unseen_vocab: 0.85
valid: 1.0
perception: 0.94
