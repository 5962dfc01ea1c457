"""The Language Parsing tool and the perception question: the :class:`Parser` protocol.

The planner needs two things from a language model: the standard pattern of a question
(``parse``, with the perception class attached to an attribute target) and, for any attribute
and object, whether it can be seen from afar (``perceive``). ``ecqa.client.ECQAClient`` does
both through the server; it satisfies the protocol by duck typing. The parsers here serve
tests and the upper bound of the benchmark:

- :class:`GoldParser`: the dataset's gold pattern of each question;
- :class:`FixedParser`: one given pattern for whatever is asked (``ecqa ask --gold``).

Both answer ``perceive`` from the lexicon's perception table (the classes the dataset labels).
"""

from __future__ import annotations

import functools
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

from ecqa.io import read_jsonl
from ecqa.lexicon import load_lexicon
from ecqa.pattern import Attribute, Pattern, from_json, parse


@runtime_checkable
class Parser(Protocol):
    def parse(self, question: str) -> Pattern: ...

    def perceive(self, attribute: str, object: str) -> str: ...  # "remote" | "close"


class ParserError(LookupError):
    """A parser with no pattern for a question."""


def client_errors() -> tuple[type[BaseException], ...]:
    """What a failing ECQA client raises: ``ecqa.client.ClientError`` (the base of every client
    failure), httpx's errors and the OS's connection errors (imported here only: the planner
    runs without the client installed)."""
    errors: list[type[BaseException]] = [ConnectionError, TimeoutError]
    try:
        from ecqa.client import ClientError

        errors.append(ClientError)
    except ImportError:
        pass
    try:
        import httpx

        errors.append(httpx.HTTPError)
    except ImportError:
        pass
    return tuple(errors)


@functools.lru_cache(maxsize=1)
def _table() -> dict[str, str]:
    return dict(load_lexicon().perception)


def table_perception(attribute: str, object: str | None = None) -> str:
    """The lexicon's class of an attribute (the dataset's label); unlisted ones need a close look."""
    return _table().get(attribute, "close")


def _with_class(pattern: Pattern) -> Pattern:
    if isinstance(pattern.target, Attribute) and pattern.perception is None:
        return pattern.with_perception(table_perception(pattern.target.name, pattern.last_node.name))
    return pattern


class GoldParser:
    """Looks the gold pattern of a question up: dataset rows, or a mapping question -> pattern
    (text, JSON form or :class:`Pattern`)."""

    def __init__(self, patterns: Mapping[str, Pattern | str | dict[str, Any]]):
        self.patterns: dict[str, Pattern] = {}
        for question, p in patterns.items():
            if isinstance(p, str):
                p = parse(p)
            elif isinstance(p, dict):
                p = from_json(p)
            self.patterns[question] = _with_class(p)

    @classmethod
    def from_rows(cls, rows: Iterable[Mapping[str, Any]]) -> GoldParser:
        """Dataset rows (``pattern_json`` carries the perception; ``pattern`` alone is enough)."""
        return cls({r["question"]: r.get("pattern_json") or r["pattern"] for r in rows})

    @classmethod
    def from_dataset(cls, directory: str | Path, splits: Iterable[str] = ("test",)) -> GoldParser:
        return cls.from_rows([r for s in splits for r in read_jsonl(Path(directory) / f"{s}.jsonl")])

    def parse(self, question: str) -> Pattern:
        try:
            return self.patterns[question]
        except KeyError:
            raise ParserError(f"no gold pattern for {question!r}") from None

    def perceive(self, attribute: str, object: str) -> str:
        return table_perception(attribute, object)


class FixedParser:
    """The same pattern for every question: a person (or a test) who already knows the pattern."""

    def __init__(self, pattern: Pattern | str):
        self.pattern = _with_class(parse(pattern) if isinstance(pattern, str) else pattern)

    def parse(self, question: str) -> Pattern:
        return self.pattern

    def perceive(self, attribute: str, object: str) -> str:
        return table_perception(attribute, object)
