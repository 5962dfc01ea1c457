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


def add_ask_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument("question", help="the question, in quotes")
    parser.add_argument("--scene", required=True, help="a home file (ecqa-home/1, e.g. data/ecqa/homes/test-00001.json)")
    source = parser.add_mutually_exclusive_group()
    source.add_argument("--server", help="an ECQA server URL: parse and perceive through ecqa.client")
    source.add_argument("--gold", metavar="PATTERN", help="use this standard pattern instead of a server")
    parser.add_argument("--planner", choices=["sequential", "one-step"], default="sequential")
    parser.add_argument("--seed", type=int, default=0, help="the simulator's occlusion draws")
    parser.add_argument("--visibility", type=float, default=0.7,
                        help="chance that a small thing on furniture is seen from the room")
    parser.add_argument("--budget", type=int, default=40, help="looks at most")
    parser.add_argument("--json", action="store_true", help="print the trace as one JSON object")
    return parser


def _client_errors() -> tuple[type[BaseException], ...]:
    """What a failing client raises: the exception classes of ``ecqa.client`` (whatever they are
    named), httpx's, and the OS's connection errors."""
    errors: list[type[BaseException]] = [ConnectionError, TimeoutError]
    try:
        import ecqa.client as client

        errors += [v for v in vars(client).values() if isinstance(v, type) and issubclass(v, Exception)
                   and getattr(v, "__module__", "").startswith("ecqa.client")]
    except ImportError:
        pass
    try:
        import httpx

        errors.append(httpx.HTTPError)
    except ImportError:
        pass
    return tuple(errors)


def _make_parser(args):
    from ecqa.planner.parsers import FixedParser

    if args.gold:
        return FixedParser(args.gold)
    try:
        from ecqa.client import ECQAClient
    except ImportError as e:
        raise RuntimeError(f"--server {args.server}: the client (ecqa.client) is not available: {e}") from None
    return ECQAClient(args.server)


def ask_main(args) -> int:
    from ecqa.pattern import PatternError
    from ecqa.planner.plan import run_question
    from ecqa.planner.scene import SceneError, load_scene

    if not args.gold and not args.server:
        print("error: give --server URL (the ECQA server) or --gold PATTERN", file=sys.stderr)
        return 2
    try:
        scene = load_scene(args.scene)
    except SceneError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    # The client's errors first: whatever they derive from, the message names the server.
    server_errors = _client_errors() if args.server else ()
    try:
        parser = _make_parser(args)
        trace = run_question(scene, args.question, parser, args.planner, seed=args.seed,
                             visibility=args.visibility, budget=args.budget)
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
