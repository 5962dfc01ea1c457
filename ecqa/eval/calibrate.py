"""``ecqa calibrate``: fit the confidence of a GGUF's answers (``ecqa.confidence``) on questions
people wrote, and store it beside the file, where ``ecqa serve`` and ``ecqa eval`` read it.

    ecqa calibrate --model checkpoints/demo/export/ecqa-Q8_0.gguf            # decodes the dev splits
    ecqa calibrate --model FILE.gguf --report FILE.eval/regression+human+real.question.readings-all/eval.json

It fits on the dev splits (``human_dev`` and ``real_dev`` by default: people's questions, the
held-out ones never). From ``--report`` (an ``ecqa eval`` of this file under the served decoding,
what ``make demo`` has) it costs nothing; without it, the dev splits are decoded as served. Where
the report also holds the held-out splits, their measures under the new calibration are given,
to report: nothing is fitted on them.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from ecqa.confidence import Calibration, CalibrationError, calibration_path, measures
from ecqa.config import ConfigError
from ecqa.eval import DEFAULT_DATA, HELD_OUT_SPLITS
from ecqa.eval.run import run_eval

FIT_SPLITS = ("human_dev", "real_dev")


def _rows_of(report: Path, model: Path) -> list[dict]:
    try:
        result = json.loads(report.read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise ConfigError(f"--report {report}: not an eval report ({e})") from None
    rows = ((result.get("parse") or {}).get("rows")) or []
    if not rows or not all("logprob" in r for r in rows):
        raise ConfigError(f"--report {report}: its rows have no log-probabilities; it is not an `ecqa eval "
                          "--model FILE.gguf` of this ecqa (evaluate the GGUF again, or leave --report out)")
    if Path(str(result.get("model", ""))).resolve() != model.resolve():
        raise ConfigError(f"--report {report} evaluated {result.get('model')!r}, not {model}")
    engine = str((result.get("meta") or {}).get("engine", ""))
    if "grammar question" not in engine or "readings all" not in engine:
        raise ConfigError(f"--report {report}: not the served decoding (--grammar question --readings all); "
                          f"it was {result.get('meta', {}).get('engine')!r}")
    return rows


def calibrate(model: str | Path, report: str | Path | None = None, data=DEFAULT_DATA,
              splits: tuple[str, ...] = FIT_SPLITS, threads: int | None = None, progress: bool = True) -> dict:
    """Fit the temperature of ``model``'s confidences on ``splits`` and write
    ``MODEL.gguf.confidence.json``. Returns the file, the calibration and the measures."""
    model = Path(model)
    if model.suffix != ".gguf" or not model.is_file():
        raise ConfigError(f"--model {model}: a GGUF file (ecqa export writes one)")
    held = [s for s in splits if s in HELD_OUT_SPLITS]
    if held:
        raise ConfigError(f"--splits {', '.join(held)}: held-out splits are scored only to report; a calibration "
                          f"is fitted on dev splits ({', '.join(FIT_SPLITS)})")
    if report is not None:
        rows = _rows_of(Path(report), model)
    else:
        result = run_eval(model, data, threads=threads, grammar="question", readings="all", splits=list(splits),
                          progress=progress)
        rows = result["parse"]["rows"]
    fit_rows = [r for r in rows if r["split"] in splits and r.get("logprob") is not None]
    missing = [s for s in splits if not any(r["split"] == s for r in fit_rows)]
    if missing:
        raise CalibrationError(f"no answers of {', '.join(missing)} to fit on")
    cal = Calibration.fit([r["logprob"] for r in fit_rows], [r["exact"] for r in fit_rows],
                          {"splits": list(splits), "model": model.name})
    path = cal.save(calibration_path(model))
    out = {"path": str(path), "temperature": cal.temperature, "fitted_on": cal.fitted_on}
    for name, members in (("fit", fit_rows),
                          ("held_out", [r for r in rows if r["split"] in HELD_OUT_SPLITS and r.get("logprob") is not None])):
        if members:
            out[name] = {"calibrated": measures([cal(r["logprob"]) for r in members], [r["exact"] for r in members]),
                         "raw": measures([min(1.0, math.exp(r["logprob"])) for r in members],
                                         [r["exact"] for r in members])}
    return out
