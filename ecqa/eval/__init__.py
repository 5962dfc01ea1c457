"""Evaluation of a tuned model: scores (:mod:`ecqa.eval.score`, pure Python) and reports (:mod:`ecqa.eval.report`)."""
