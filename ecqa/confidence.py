"""How sure the parser is of an answer: a confidence in [0, 1] that a parse is right, and the
measures of how well it tells right answers from wrong ones.

The raw score is the answer's log-probability over the model's choices under the grammar
(``Generation.logprob``: at each token the grammar left more than one choice, the chosen token's
probability among the allowed ones alone; the tokens it allowed alone and the text a reading
wrote are no choice). A calibration maps it to the probability that the answer is right, fitted
on the dev splits of questions people wrote (``ecqa calibrate``) and stored beside the GGUF as
``MODEL.gguf.confidence.json``; the server and ``ecqa eval`` read it there. The map is a
temperature on the answer's log-probability, ``exp(logprob / T)``, one number fitted by maximum
likelihood: it is monotone, so it never changes which answers rank above which (the ROC area is
the raw score's), and it is the identity where the raw probability is calibrated already. (Platt's
two-number logistic was tried on the demo model's dev answers and fitted them worse: an
expected calibration error of 0.059 where the raw probability had 0.028; docs/serving.md.)
Without a calibration the confidence is the raw probability, ``exp(logprob)``, and
``/v1/models`` says ``calibrated: false``.

    cal = Calibration.fit(logprobs, right, fitted_on={"splits": ["human_dev", "real_dev"]})
    cal.save(calibration_path("exports/ecqa-Q8_0.gguf"))
    measures(confidences, right)   # roc_auc, ece, accuracy of the most confident 80%, the curve

Pure Python: it reads numbers any engine wrote.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path

from ecqa.io import atomic_write_text

SUFFIX = ".confidence.json"
COVERAGE = 0.8  # the share of answers kept by the threshold the report gives the accuracy at
ECE_BINS = 10


class CalibrationError(ValueError):
    """A calibration file that is not one, or data a calibration cannot be fitted on."""


def calibration_path(model: str | Path) -> Path:
    """Where the calibration of the GGUF ``model`` lives: beside it, ``MODEL.gguf.confidence.json``."""
    model = Path(model)
    return model.with_name(model.name + SUFFIX)


@dataclass(frozen=True)
class Calibration:
    """``confidence(logprob) = exp(logprob / temperature)``: the answer's probability, sharpened
    (temperature under 1) or softened (over 1) to match how often such answers were right."""

    temperature: float
    method: str = "temperature"
    fitted_on: dict = field(default_factory=dict)  # what it was fitted on: splits, n, right

    def __call__(self, logprob: float) -> float:
        return math.exp(min(0.0, logprob) / self.temperature)

    @classmethod
    def fit(cls, logprobs: Sequence[float], right: Sequence[bool], fitted_on: dict | None = None) -> Calibration:
        """The temperature of greatest likelihood. The log-likelihood is concave in 1/T (a linear
        term plus ``log(1 - exp(x / T))``, x < 0), so a golden-section search over
        ``log T`` in [-5, 5] finds its one maximum."""
        if len(logprobs) != len(right):
            raise CalibrationError(f"{len(logprobs)} scores but {len(right)} verdicts")
        pairs = [(min(0.0, float(x)), bool(y)) for x, y in zip(logprobs, right) if x is not None]
        if len(pairs) < 20 or len({y for _, y in pairs}) < 2:
            raise CalibrationError(f"{len(pairs)} answers, {sum(y for _, y in pairs)} right: a calibration needs "
                                   "at least 20, right and wrong ones both")

        def loglik(log_t: float) -> float:
            t, total = math.exp(log_t), 0.0
            for x, y in pairs:
                p = min(max(math.exp(x / t), 1e-9), 1 - 1e-9)  # an answer the grammar forced whole: p = 1
                total += math.log(p) if y else math.log1p(-p)
            return total

        lo, hi, golden = -5.0, 5.0, (math.sqrt(5) - 1) / 2
        a, b = hi - golden * (hi - lo), lo + golden * (hi - lo)
        fa, fb = loglik(a), loglik(b)
        while hi - lo > 1e-6:
            if fa < fb:
                lo, a, fa = a, b, fb
                b = lo + golden * (hi - lo)
                fb = loglik(b)
            else:
                hi, b, fb = b, a, fa
                a = hi - golden * (hi - lo)
                fa = loglik(a)
        info = {"n": len(pairs), "right": sum(y for _, y in pairs), **(fitted_on or {})}
        return cls(round(math.exp((lo + hi) / 2), 4), fitted_on=info)

    def to_json(self) -> dict:
        return asdict(self)

    @classmethod
    def from_json(cls, data, where: str = "calibration") -> Calibration:
        if not isinstance(data, dict) or data.get("method") != "temperature":
            raise CalibrationError(f"{where}: not a calibration (a JSON object with method: temperature)")
        try:
            temperature = float(data["temperature"])
        except (KeyError, TypeError, ValueError):
            raise CalibrationError(f"{where}: temperature must be a number") from None
        if not (math.isfinite(temperature) and temperature > 0):
            raise CalibrationError(f"{where}: temperature {temperature}; a positive number")
        return cls(temperature, fitted_on=dict(data.get("fitted_on") or {}))

    def save(self, path: str | Path) -> Path:
        atomic_write_text(path, json.dumps(self.to_json(), indent=2) + "\n")
        return Path(path)

    @classmethod
    def load(cls, path: str | Path) -> Calibration:
        try:
            data = json.loads(Path(path).read_text())
        except json.JSONDecodeError as e:
            raise CalibrationError(f"{path}: not JSON ({e})") from None
        return cls.from_json(data, str(path))


def load_beside(model: str | Path) -> Calibration | None:
    """The calibration stored beside the GGUF ``model``, or None where there is none."""
    path = calibration_path(model)
    return Calibration.load(path) if path.is_file() else None


def confidence(logprob: float | None, calibration: Calibration | None) -> float | None:
    """The answer's confidence: calibrated where there is a calibration, else ``exp(logprob)``."""
    if logprob is None:
        return None
    return round(calibration(logprob) if calibration is not None else math.exp(logprob), 6)


# ---------------------------------------------------------------------------------------------
# Measures: how well the confidences tell the right answers from the wrong ones
# ---------------------------------------------------------------------------------------------
def roc_auc(scores: Sequence[float], right: Sequence[bool]) -> float | None:
    """The probability that a right answer scores above a wrong one (ties count half); None
    where the answers are all right or all wrong."""
    ranked = sorted(zip(scores, right))
    n_right = sum(right)
    n_wrong = len(ranked) - n_right
    if not n_right or not n_wrong:
        return None
    rank_sum, i = 0.0, 0
    while i < len(ranked):  # mid-ranks over ties
        j = i
        while j < len(ranked) and ranked[j][0] == ranked[i][0]:
            j += 1
        mid = (i + 1 + j) / 2
        rank_sum += mid * sum(y for _, y in ranked[i:j])
        i = j
    return (rank_sum - n_right * (n_right + 1) / 2) / (n_right * n_wrong)


def expected_calibration_error(conf: Sequence[float], right: Sequence[bool], bins: int = ECE_BINS) -> float:
    """The mean gap between confidence and accuracy over ``bins`` equal-width bins, weighted by
    the answers in each."""
    total, gap = len(conf), 0.0
    for k in range(bins):
        lo, hi = k / bins, (k + 1) / bins
        members = [(c, y) for c, y in zip(conf, right) if lo <= c < hi or (k == bins - 1 and c == 1.0)]
        if members:
            gap += len(members) / total * abs(sum(c for c, _ in members) / len(members)
                                              - sum(y for _, y in members) / len(members))
    return gap


def coverage_curve(conf: Sequence[float], right: Sequence[bool]) -> list[tuple[float, float]]:
    """(share of answers kept, accuracy of those kept), keeping the most confident first."""
    ranked = sorted(zip(conf, right), key=lambda p: -p[0])
    out, hits = [], 0
    for k, (_, y) in enumerate(ranked, 1):
        hits += y
        out.append((k / len(ranked), hits / k))
    return out


def accuracy_at_coverage(conf: Sequence[float], right: Sequence[bool], coverage: float = COVERAGE) -> float:
    """The accuracy of the ``coverage`` most confident answers (ties at the threshold kept whole
    would favour no one: the answers are ranked, and the first ``ceil(coverage * n)`` kept)."""
    curve = coverage_curve(conf, right)
    k = max(1, math.ceil(coverage * len(curve) - 1e-9))
    return curve[k - 1][1]


def measures(conf: Sequence[float], right: Sequence[bool]) -> dict:
    """The report's confidence measures of one set of answers."""
    conf, right = list(conf), [bool(y) for y in right]
    if not conf:
        raise ValueError("no answers to measure")
    auc = roc_auc(conf, right)
    return {"n": len(conf), "accuracy": round(sum(right) / len(right), 4),
            "roc_auc": None if auc is None else round(auc, 4),
            "ece": round(expected_calibration_error(conf, right), 4),
            f"accuracy_at_{round(COVERAGE * 100)}": round(accuracy_at_coverage(conf, right), 4),
            "mean_confidence": round(sum(conf) / len(conf), 4)}
