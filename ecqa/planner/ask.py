"""``ecqa ask --scene FILE [--server URL | --gold PATTERN] "question"``: one question, one trace.

The home file is the simulated home (the planner sees only its map); the pattern comes from an
ECQA server through ``ecqa.client`` or, with ``--gold``, is given on the command line. Prints
the trace as readable steps and the answer, or with ``--json`` the trace object (the final
answer under ``answer``). Bad input and a server that cannot be reached exit with status 2.
"""

from __future__ import annotations

import argparse
import json
import sys

from ecqa.pattern import PatternError
from ecqa.planner.parsers import FixedParser, client_errors
from ecqa.planner.plan import DEFAULT_BUDGET, PLANNERS, run_question
from ecqa.planner.scene import SceneError, load_scene
from ecqa.planner.sim import DEFAULT_VISIBILITY


def _budget(text: str) -> int:
    n = int(text)
    if n < 1:
        raise argparse.ArgumentTypeError(f"the budget is a number of looks, at least 1 (got {n})")
    return n


def add_ask_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument("question", help="the question, in quotes")
    parser.add_argument("--scene", required=True, help="a home file (ecqa-home/1, e.g. data/ecqa/homes/test-00001.json)")
    source = parser.add_mutually_exclusive_group()
    source.add_argument("--server", help="an ECQA server URL: parse and perceive through ecqa.client")
    source.add_argument("--gold", metavar="PATTERN", help="use this standard pattern instead of a server")
    parser.add_argument("--planner", choices=sorted(PLANNERS), default="sequential")
    parser.add_argument("--seed", type=int, default=0, help="the simulator's occlusion draws")
    parser.add_argument("--visibility", type=float, default=DEFAULT_VISIBILITY,
                        help="chance that a small thing on furniture is seen from the room")
    parser.add_argument("--budget", type=_budget, default=DEFAULT_BUDGET, help="looks at most (>= 1)")
    parser.add_argument("--n-best", type=int, default=3, choices=range(1, 6), metavar="1-5",
                        help="--server: the readings the server offers (1: its pattern alone); the planner acts "
                             "on the most confident one its map can hold (default 3)")
    parser.add_argument("--ask-below", type=float, default=0.5, metavar="P",
                        help="ask back which reading is meant when the best that fits the map is less sure "
                             "than P and another fits too (on a terminal; else the best fit stands)")
    parser.add_argument("--json", action="store_true", help="print the trace as one JSON object")
    return parser


def _ask_person(question: str, options: list) -> int | None:
    """The question back, answered at the terminal: an option's number, or nothing for the first."""
    if not sys.stdin.isatty():
        return None
    print(question, file=sys.stderr)
    for i, p in enumerate(options, 1):
        print(f"  {i}. {p.to_text()}", file=sys.stderr)
    answer = input(f"1-{len(options)} (Enter: 1): ").strip()
    return int(answer) - 1 if answer.isdigit() and 1 <= int(answer) <= len(options) else None


def _make_parser(args):
    if args.gold:
        try:
            return FixedParser(args.gold)
        except PatternError as e:  # one line: the pattern and where it breaks, not the caret drawing
            raise ValueError(f"column {e.position + 1}: {e.message} (in --gold {args.gold!r}; "
                             "see PATTERNS.md)") from None
    try:
        from ecqa.client import ECQAClient
    except ImportError as e:
        raise RuntimeError(f"--server {args.server}: the client (ecqa.client) is not available: {e}") from None
    return ECQAClient(args.server)


def ask_main(args) -> int:
    if not args.gold and not args.server:
        print("error: give --server URL (the ECQA server) or --gold PATTERN", file=sys.stderr)
        return 2
    try:
        scene = load_scene(args.scene)
    except SceneError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    # The client's errors first: whatever they derive from, the message names the server.
    server_errors = client_errors() if args.server else ()
    try:
        parser = _make_parser(args)
        trace = run_question(scene, args.question, parser, args.planner, seed=args.seed,
                             visibility=args.visibility, budget=args.budget, n_best=args.n_best,
                             ask_below=args.ask_below, ask=_ask_person)
    except server_errors as e:
        print(f"error: the server at {args.server} did not answer: {type(e).__name__}: {e}", file=sys.stderr)
        return 2
    except (PatternError, ValueError, RuntimeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(trace.to_json()))
    else:
        print(trace.format())
    return 0
