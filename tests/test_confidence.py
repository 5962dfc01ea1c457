"""ecqa.confidence: the calibration's fit and file, and the measures the report gives."""

import json
import math
import random

import pytest

from ecqa.confidence import (
    Calibration,
    CalibrationError,
    accuracy_at_coverage,
    calibration_path,
    confidence,
    coverage_curve,
    expected_calibration_error,
    load_beside,
    measures,
    roc_auc,
)


def _sample(n=2000, temperature=0.5, seed=0):
    """Answers whose chance of being right is exp(logprob / temperature)."""
    rng = random.Random(seed)
    xs = [-rng.expovariate(2.0) for _ in range(n)]
    ys = [rng.random() < math.exp(x / temperature) for x in xs]
    return xs, ys


def test_the_fit_finds_the_temperature_that_made_the_data_and_is_calibrated_on_it():
    xs, ys = _sample()
    cal = Calibration.fit(xs, ys, {"splits": ["dev"]})
    assert cal.temperature == pytest.approx(0.5, abs=0.05)
    assert cal.fitted_on == {"n": 2000, "right": sum(ys), "splits": ["dev"]}
    # data made at temperature 1 give back about 1: the raw probability stays as it is
    assert Calibration.fit(*_sample(temperature=1.0, seed=1)).temperature == pytest.approx(1.0, abs=0.1)
    conf = [cal(x) for x in xs]
    assert expected_calibration_error(conf, ys) < 0.03
    # the raw probability exp(logprob) is not: it is far over the accuracy here
    assert expected_calibration_error([math.exp(x) for x in xs], ys) > 0.1
    # a monotone map: the ranking, so the ROC area, is the raw score's
    assert roc_auc(conf, ys) == pytest.approx(roc_auc(xs, ys))


def test_a_fit_needs_right_and_wrong_answers_and_stays_finite_where_they_separate():
    with pytest.raises(CalibrationError, match="right and wrong"):
        Calibration.fit([-0.1] * 30, [True] * 30)
    with pytest.raises(CalibrationError, match="at least 20"):
        Calibration.fit([-0.1, -2.0], [True, False])
    with pytest.raises(CalibrationError, match="2 scores but 1"):
        Calibration.fit([-0.1, -2.0], [True])
    # separable: every wrong answer below every right one; the penalty keeps the numbers finite
    cal = Calibration.fit([-3.0 - i / 10 for i in range(20)] + [-i / 100 for i in range(20)], [False] * 20 + [True] * 20)
    assert math.isfinite(cal.temperature) and cal(-0.05) > 0.9 > 0.1 > cal(-4.0)


def test_the_file_round_trips_beside_the_model_and_a_bad_one_is_a_clear_error(tmp_path):
    model = tmp_path / "ecqa-Q8_0.gguf"
    assert calibration_path(model) == tmp_path / "ecqa-Q8_0.gguf.confidence.json"
    assert load_beside(model) is None
    cal = Calibration(0.5, fitted_on={"splits": ["human_dev"]})
    cal.save(calibration_path(model))
    assert load_beside(model) == cal
    assert confidence(-0.25, cal) == pytest.approx(math.exp(-0.5), abs=1e-6)
    assert confidence(-0.25, None) == pytest.approx(math.exp(-0.25), abs=1e-6)
    assert confidence(None, cal) is None
    for text, why in (("{", "not JSON"), ('{"method": "isotonic"}', "not a calibration"),
                      ('{"method": "temperature", "temperature": "x"}', "must be a number"),
                      ('{"method": "temperature", "temperature": 0}', "a positive number")):
        calibration_path(model).write_text(text)
        with pytest.raises(CalibrationError, match=why):
            load_beside(model)
    json.loads(json.dumps(cal.to_json()))  # plain JSON


def test_the_measures_on_answers_worked_by_hand():
    conf = [0.9, 0.8, 0.7, 0.6, 0.3]
    right = [True, True, False, True, False]
    # right above wrong: (0.9, 0.8, 0.6) over 0.7 -> 2 of 3; over 0.3 -> 3 of 3; 5 of 6
    assert roc_auc(conf, right) == pytest.approx(5 / 6)
    assert roc_auc([0.5, 0.5], [True, False]) == 0.5  # a tie counts half
    assert roc_auc([0.5, 0.6], [True, True]) is None
    assert coverage_curve(conf, right) == [(0.2, 1.0), (0.4, 1.0), (0.6, 2 / 3), (0.8, 0.75), (1.0, 0.6)]
    assert accuracy_at_coverage(conf, right, 0.8) == 0.75
    # bins of 0.1: 0.9 (1 right), 0.8 (1), 0.7 (0), 0.6 (1), 0.3 (0): gaps .1 .2 .7 .4 .3, a fifth each
    assert expected_calibration_error(conf, right) == pytest.approx((0.1 + 0.2 + 0.7 + 0.4 + 0.3) / 5)
    m = measures(conf, right)
    assert m == {"n": 5, "accuracy": 0.6, "roc_auc": 0.8333, "ece": 0.34, "accuracy_at_80": 0.75,
                 "mean_confidence": 0.66}
    with pytest.raises(ValueError, match="no answers"):
        measures([], [])
