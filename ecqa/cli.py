"""The ``ecqa`` command: one table from subcommands to stage functions.

Heavy imports happen inside the handlers, so ``ecqa --help`` is instant and the light client
install never imports torch.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ecqa.eval import DEFAULT_DATA

DEFAULT_TOKENIZER = Path("checkpoints/base/qwen2-tokenizer")


def _pattern_check(args) -> int:
    from ecqa.pattern import PatternError, parse

    try:
        pattern = parse(args.text)
    except PatternError as e:
        print(f"invalid pattern: {e}", file=sys.stderr)
        if args.json:
            print(json.dumps({"valid": False, "error": e.to_json()}))
        return 1
    print(json.dumps(pattern.to_json(), indent=None if args.json else 2))
    return 0


def _pattern_grammar(args) -> int:
    from ecqa.pattern import GRAMMAR_FORMATS

    sys.stdout.write(GRAMMAR_FORMATS[args.format]())
    if args.format == "regex":
        sys.stdout.write("\n")
    return 0


def _data_generate(args) -> int:
    from ecqa.datagen.generate import generate, load_data_config

    cfg = load_data_config(args.config, args.override)
    manifest = generate(cfg, args.out, force=args.force, progress=not args.quiet)
    counts = ", ".join(f"{k} {v}" for k, v in manifest["counts"].items())
    print(f"wrote {args.out} in {manifest['seconds']} s: {counts}")
    return 0


def _data_stats(args) -> int:
    from ecqa.datagen.generate import format_stats, stats

    tokenizer = args.tokenizer or (DEFAULT_TOKENIZER if DEFAULT_TOKENIZER.exists() else None)
    result = stats(args.dir, tokenizer)
    print(json.dumps(result, indent=2) if args.json else format_stats(result))
    return 0


def _data_coverage(args) -> int:
    from ecqa.datagen.coverage import MIN_PHRASINGS, coverage, format_coverage

    table = coverage(args.dir, tuple(args.splits))
    print(json.dumps(table, indent=2) if args.json else format_coverage(table))
    return 0 if all(t["phrasings"] >= MIN_PHRASINGS for t in table) else 1


def _data_regression(args) -> int:
    from ecqa.datagen.generate import make_regression_set
    from ecqa.io import sha256_file

    n = make_regression_set(args.dir, args.out, args.per_family, args.per_family_heldout)
    print(f"wrote {n} questions to {args.out} (sha256 {sha256_file(args.out)})")
    return 0


def _model_prepare(args) -> int:
    from ecqa.training.models import prepare

    path = prepare(args.name, source=args.source, force=args.force)
    print(f"{args.name}: {path}")
    return 0


def _model_list(args) -> int:
    from ecqa.training.models import describe

    print(describe())
    return 0


def _train(args) -> int:
    from ecqa.training.config import load_train_config
    from ecqa.training.train import train

    cfg = load_train_config(args.config, args.override)
    run = train(cfg, force=args.force, progress=not args.quiet)
    print(f"run: {run}")
    return 0


def _merge(args) -> int:
    from ecqa.training.merge import merge

    print(f"merged: {merge(args.run, out=args.out, dtype=args.dtype, force=args.force)}")
    return 0


def _eval(args) -> int:
    """0: scored (and every floor held), 1: a floor not held, 2: bad input (main prints it)."""
    from ecqa.eval.gate import load_floors
    from ecqa.eval.run import headline, run_eval

    floors = load_floors(args.floors) if args.floors else None  # a bad floors file fails before anything loads
    result = run_eval(args.model, args.data, out=args.out, batch_size=args.batch_size, limit=args.limit,
                      progress=not args.quiet, dtype=args.dtype, threads=args.threads, lora=args.lora,
                      grammar=args.grammar, readings=args.readings, server=args.server, openai=args.openai,
                      chat_template=args.chat_template, constraint=args.constraint, floors=floors,
                      junit=args.junit, splits=args.splits)
    print(headline(result))
    print(f"report: {result['paths']['markdown']}" +
          (f", junit: {result['paths']['junit']}" if "junit" in result["paths"] else ""))
    return 0 if result.get("gate", {"passed": True})["passed"] else 1


def _eval_diff(args) -> int:
    """0: at most --max-regressed questions regressed (or no limit given), 1: more."""
    from ecqa.eval.diff import diff, format_diff, load_report, summary_json

    d = diff(load_report(args.old), load_report(args.new))
    print(json.dumps(summary_json(d), indent=2) if args.json else format_diff(d))
    if args.max_regressed is None:
        return 0
    if len(d["regressed"]) > args.max_regressed:
        print(f"{len(d['regressed'])} questions regressed; at most {args.max_regressed} allowed", file=sys.stderr)
        return 1
    if d["only_old"] and not args.allow_missing:  # a candidate scored on part of the questions proves nothing
        print(f"{len(d['only_old'])} questions of {args.old} are not in {args.new} (--allow-missing to accept)",
              file=sys.stderr)
        return 1
    return 0


def _calibrate(args) -> int:
    from ecqa.eval.calibrate import calibrate

    out = calibrate(args.model, report=args.report, data=args.data, splits=tuple(args.splits), threads=args.threads,
                    progress=not args.quiet)
    print(f"temperature {out['temperature']} (fitted on {out['fitted_on']['n']} answers of "
          f"{', '.join(out['fitted_on']['splits'])}): {out['path']}")
    for name in ("fit", "held_out"):
        if name in out:
            c, r = out[name]["calibrated"], out[name]["raw"]
            print(f"  {name}: n={c['n']} accuracy {c['accuracy']:.1%}, ROC area {c['roc_auc']}, ECE {c['ece']} "
                  f"(raw {r['ece']}), accuracy of the 80% most confident {c['accuracy_at_80']:.1%}")
    return 0


def _demo(args) -> int:
    from ecqa.demo import load_demo_config, run_demo

    run_demo(load_demo_config(args.config, args.override), force=args.force)
    return 0


def _count(text: str) -> int:
    n = int(text)
    if n < 0:
        raise argparse.ArgumentTypeError(f"{n}: not a count (0 or more)")
    return n


def make_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="ecqa", description="Embodied complex-question answering: "
                                     "data, LoRA tuning, GGUF export, serving and planning.")
    sub = parser.add_subparsers(dest="command", required=True)

    pattern = sub.add_parser("pattern", help="the standard pattern language").add_subparsers(dest="action", required=True)
    p = pattern.add_parser("check", help="validate a pattern; print its JSON form")
    p.add_argument("text")
    p.add_argument("--json", action="store_true", help="one-line JSON output, errors as JSON too")
    p.set_defaults(func=_pattern_check)
    p = pattern.add_parser("grammar", help="print the decoding grammar")
    p.add_argument("--format", choices=["gbnf", "json-schema", "regex"], default="gbnf")
    p.set_defaults(func=_pattern_grammar)

    data = sub.add_parser("data", help="the ECQA instruction dataset").add_subparsers(dest="action", required=True)
    p = data.add_parser("generate", help="generate homes, questions and splits")
    p.add_argument("--config", default="configs/data/ecqa.yaml")
    p.add_argument("--out", required=True)
    p.add_argument("--force", action="store_true", help="replace a non-empty output directory")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("override", nargs="*", help="config overrides, key=value (questions.train=2000)")
    p.set_defaults(func=_data_generate)
    p = data.add_parser("stats", help="counts per family and split, token lengths")
    p.add_argument("dir")
    p.add_argument("--tokenizer", help=f"tokenizer directory (default {DEFAULT_TOKENIZER} when it exists)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_data_stats)
    p = data.add_parser("coverage", help="the constructions of PATTERNS.md the data teaches, in how many phrasings "
                                         "(exit 1 when one has fewer than five)")
    p.add_argument("dir")
    p.add_argument("--splits", nargs="+", default=["train"])
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_data_coverage)
    p = data.add_parser("regression", help="freeze the regression set from a generated dataset")
    p.add_argument("dir")
    p.add_argument("--out", default="data/eval/regression.jsonl")
    p.add_argument("--per-family", type=int, default=12)
    p.add_argument("--per-family-heldout", type=int, default=6)
    p.set_defaults(func=_data_regression)

    model = sub.add_parser("model", help="base models").add_subparsers(dest="action", required=True)
    p = model.add_parser("prepare", help="prepare a base model into checkpoints/base/NAME (idempotent)")
    p.add_argument("name", help="see `ecqa model list`")
    p.add_argument("--source", help="where the weights are: a local directory or hub id (Qwen2.5), "
                   "or a file that replaces the default source")
    p.add_argument("--force", action="store_true", help="prepare again even when already prepared")
    p.set_defaults(func=_model_prepare)
    p = model.add_parser("list", help="the registry and what is prepared")
    p.set_defaults(func=_model_list)

    p = sub.add_parser("train", help="LoRA instruction tuning (resumes a killed run)")
    p.add_argument("--config", required=True, help="configs/train/NAME.yaml")
    p.add_argument("--force", action="store_true", help="delete the run directory and start over")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("override", nargs="*", help="config overrides, key=value (train.max_steps=20)")
    p.set_defaults(func=_train)

    p = sub.add_parser("merge", help="fold a run's LoRA adapter into its base model (RUN/merged)")
    p.add_argument("run", help="a run directory (or an adapter directory)")
    p.add_argument("--out", help="default RUN/merged")
    p.add_argument("--dtype", choices=["float32", "bfloat16", "float16"], help="default: the run's model.dtype")
    p.add_argument("--force", action="store_true")
    p.set_defaults(func=_merge)

    p = sub.add_parser("eval", help="pattern accuracy and perception accuracy of a model, a server or an "
                       "OpenAI-compatible server; a gate (--floors) and a diff (eval diff) for CI",
                       description="Exit 0: scored, every floor held; 1: a floor not held; 2: bad input "
                                   "(a bad line, an invalid gold, an unknown floor, an unreachable server).")
    src = p.add_argument_group("the model (one of)")
    src.add_argument("--model", help="a run, adapter, merged or base model directory, or a GGUF file; "
                     "with --openai the model's name on that server")
    src.add_argument("--server", metavar="URL", help="a running `ecqa serve` (ECQA_API_KEY is sent when set)")
    src.add_argument("--openai", metavar="URL", help="an OpenAI-compatible server (llama.cpp's, vLLM) asked with "
                     "our prompts and grammar, as `ecqa serve` engine=openai asks it (OPENAI_API_KEY when set)")
    p.add_argument("--data", nargs="+", default=list(DEFAULT_DATA),
                   help="question JSONL files (one {\"question\", \"pattern\"} a line; docs/evaluation.md) or "
                        "dataset directories (default: the regression set and the human-written questions)")
    p.add_argument("--out", help="report directory (default MODEL/eval/DATA, MODEL.eval/DATA for a GGUF, "
                   "eval/NAME/DATA for a server)")
    p.add_argument("--floors", metavar="FILE", help="YAML: metric -> floor (exact_match.human_test: 0.85); "
                   "exit 1 when one is not held")
    p.add_argument("--junit", metavar="FILE", help="also write JUnit XML: one test case per question")
    p.add_argument("--splits", nargs="+", metavar="SPLIT",
                   help="score only the questions of these splits (human_dev, human_test, test, ...)")
    p.add_argument("--batch-size", type=int, default=32)
    p.add_argument("--limit", type=_count, help="only the first N questions (and N perception pairs); not with --floors")
    p.add_argument("--dtype", choices=["float32", "bfloat16", "float16"], default="float32")
    p.add_argument("--threads", type=int, help="llama.cpp threads for a GGUF (default: half the cores)")
    p.add_argument("--lora", help="a GGUF LoRA adapter to apply on top of a GGUF --model")
    p.add_argument("--grammar", choices=["none", "free", "question"],
                   help="GGUF and --openai: decode under the pattern grammar (free names, or the question's words "
                        "as served); default none for a GGUF (the model alone), question for --openai")
    p.add_argument("--readings", default="none", metavar="all|none|NAMES|-NAMES",
                   help="GGUF only: redo an answer from where it breaks a reading the lexicon or the question "
                        "settles (a name at another level, a place left out, a tested value as a qualifier, a "
                        "query's level...: ecqa.readings, docs/pattern-readings.md): all, as the server does "
                        "by default, some by name ('place,level') or all but some ('-tested'); default none, "
                        "the model's answer as it wrote it")
    p.add_argument("--chat-template", metavar="GGUF", help="--openai: render the prompt with this GGUF's template "
                   "and send it to /v1/completions (default: the messages to /v1/chat/completions)")
    p.add_argument("--constraint", choices=["grammar", "guided_regex"], default="grammar",
                   help="--openai: how the grammar travels (llama.cpp: grammar, vLLM: guided_regex)")
    p.add_argument("--quiet", action="store_true", help="no progress bar (there is none when not on a terminal)")
    p.set_defaults(func=_eval)
    ev = p.add_subparsers(dest="action", metavar="diff")
    d = ev.add_parser("diff", help="the questions that went right -> wrong and wrong -> right between two reports",
                      description="Exit 0, or 1 when more than --max-regressed questions regressed.")
    d.add_argument("old", help="an eval.json or its report directory")
    d.add_argument("new")
    d.add_argument("--json", action="store_true", help='print {"regressed": [ids], "fixed": [ids], ...}')
    d.add_argument("--max-regressed", type=_count, metavar="N",
                   help="exit 1 when more than N questions regressed, or when NEW lacks questions OLD has")
    d.add_argument("--allow-missing", action="store_true", help="with --max-regressed: accept questions of OLD "
                   "that NEW lacks")
    d.set_defaults(func=_eval_diff)

    from ecqa.eval.calibrate import FIT_SPLITS

    p = sub.add_parser("calibrate", help="fit a GGUF's answer confidence on people's dev questions "
                       "(MODEL.gguf.confidence.json, which serve and eval read)")
    p.add_argument("--model", required=True, help="the GGUF file")
    p.add_argument("--report", metavar="EVAL_JSON", help="an `ecqa eval --model FILE --grammar question --readings "
                   "all` report of this file that holds the dev splits (free); default: decode them now")
    p.add_argument("--data", nargs="+", default=list(DEFAULT_DATA), help="question files (without --report)")
    p.add_argument("--splits", nargs="+", default=list(FIT_SPLITS), metavar="SPLIT",
                   help=f"the dev splits to fit on (default {' '.join(FIT_SPLITS)}; never a held-out one)")
    p.add_argument("--threads", type=int, help="llama.cpp threads (default: half the cores)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_calibrate)

    from ecqa.export import add_export_arguments, export_main

    p = sub.add_parser("export", help="GGUF export and llama.cpp quantization (a merged model or a LoRA adapter)")
    add_export_arguments(p)
    p.set_defaults(func=export_main)

    from ecqa.serving import add_serve_arguments, serve_main

    p = sub.add_parser("serve", help="the inference API: parse and perceive over HTTP (llama.cpp + grammar)")
    add_serve_arguments(p)
    p.set_defaults(func=serve_main)

    from ecqa.planner.ask import add_ask_arguments, ask_main
    from ecqa.planner.bench import add_bench_e2e_arguments, bench_e2e_main

    p = sub.add_parser("ask", help="answer a question in a home: parse, plan, move, observe (prints the trace)")
    add_ask_arguments(p)
    p.set_defaults(func=ask_main)

    bench = sub.add_parser("bench", help="benchmarks that print a table and write JSON").add_subparsers(
        dest="action", required=True)
    p = bench.add_parser("e2e", help="both planners over the test homes: answer accuracy, LLM-Match, moves")
    add_bench_e2e_arguments(p)
    p.set_defaults(func=bench_e2e_main)
    from ecqa.serving.bench import add_bench_serve_arguments, bench_serve_main

    p = bench.add_parser("serve", help="server latency and throughput: engines, grammar, prompt lookup, the floor")
    add_bench_serve_arguments(p)
    p.set_defaults(func=bench_serve_main)
    from ecqa.serving.bench_grammar import add_bench_grammar_arguments, bench_grammar_main

    p = bench.add_parser("grammar", help="the pattern grammar's cost per token: llguidance against llama.cpp's "
                         "sampler, on the Qwen2 vocabulary and the demo model's")
    add_bench_grammar_arguments(p)
    p.set_defaults(func=bench_grammar_main)
    from ecqa.training.bench import add_bench_train_arguments, bench_train_main

    p = bench.add_parser("train", help="a few training steps of a config (or a random model of a real shape): "
                         "tokens/s, step time, padding, peak memory, against a padded HF baseline")
    add_bench_train_arguments(p)
    p.set_defaults(func=bench_train_main)

    p = sub.add_parser("demo", help="the main job: every stage on the embedded default (make demo)")
    p.add_argument("--config", default="configs/demo/smollm2-135m-cpu.yaml")
    p.add_argument("--force", action="store_true", help="redo every stage")
    p.add_argument("override", nargs="*", help="config overrides, key=value (questions=3)")
    p.set_defaults(func=_demo)
    return parser


def main(argv: list[str] | None = None) -> int:
    from ecqa.confidence import CalibrationError
    from ecqa.config import ConfigError
    from ecqa.eval.sources import SourceError
    from ecqa.io import DataError, OutputExistsError
    from ecqa.training.models import PrepareError

    parser = make_parser()
    # Overrides (key=value) may stand anywhere on the line, also after options.
    args, extra = parser.parse_known_args(argv)
    if extra:
        if not hasattr(args, "override") or not all("=" in e and not e.startswith("-") for e in extra):
            parser.error(f"unrecognized arguments: {' '.join(extra)}")
        args.override = [*args.override, *extra]
    try:
        return args.func(args)
    except (ConfigError, DataError, SourceError, OutputExistsError, FileNotFoundError, PrepareError,
            CalibrationError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
