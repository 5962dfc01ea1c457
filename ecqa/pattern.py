"""The standard pattern of ``PATTERNS.md``, defined once.

Everything that reads or writes a pattern goes through this module: the dataset generator
writes gold patterns with :meth:`Pattern.to_text`, the server checks model output with
:func:`parse`, the client exchanges :meth:`Pattern.to_json`, and the decoding grammars (GBNF
for llama.cpp, a regex and a JSON schema for other engines) are generated here from the same
constants and the same rule predicate (:func:`rule_violation`) that the parser enforces. The
tests check that each grammar accepts exactly what the parser accepts.

Our reading of the places where PATTERNS.md leaves room (also in ``docs/patterns.md``):

- A pattern is one or more nodes followed by exactly one target. A lone node chain has no
  target and a lone target has no node to observe from; both are rejected (rule 1).
- "Coarser than the node before it" is compared with the last node only: a location query
  ``Vk ?`` needs ``k`` < the last node's level, a query with a relation needs ``k`` >= it.
- Rules 3-7 relate a pattern to its question (which words, which level); they are the data
  generator's and the model's job, and this module does not guess at them.
- The perception class travels in the JSON form only. The text form carries the pattern; a
  pattern parsed from text has ``perception=None`` until the model or the data says it.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable
from dataclasses import dataclass, replace
from typing import Any

# ---------------------------------------------------------------------------------------
# The one definition: constants of the grammar and the rule predicate.
# ---------------------------------------------------------------------------------------
LEVELS = (1, 2, 3, 4)
RELATIONS = ("on", "in", "under", "above", "below", "behind", "in front of", "next to",
             "near", "left of", "right of")
PERCEPTIONS = ("remote", "close")
SEPARATOR = " > "
WORD_FIRST = "a-z0-9"  # character class of a word's first character
WORD_REST = "a-z0-9'-"  # ... and of the characters after it
_WORD_FIRST_CHARS = frozenset("abcdefghijklmnopqrstuvwxyz0123456789")
_WORD_REST_CHARS = _WORD_FIRST_CHARS | {"'", "-"}
PHRASE_REGEX = f"[{WORD_FIRST}][{WORD_REST}]*(?: [{WORD_FIRST}][{WORD_REST}]*)*"
_PHRASE_RE = re.compile(PHRASE_REGEX)


@dataclass(frozen=True)
class Node:
    level: int
    name: str
    qualifiers: tuple[str, ...] = ()

    def to_text(self) -> str:
        quals = f" ({', '.join(self.qualifiers)})" if self.qualifiers else ""
        return f"V{self.level} {self.name}{quals}"


@dataclass(frozen=True)
class Query:
    """``Vk ?`` (where is it: a location query) or ``Vk ? (relation)`` (what is there)."""

    level: int
    relation: str | None = None

    def to_text(self) -> str:
        return f"V{self.level} ?" + (f" ({self.relation})" if self.relation else "")


@dataclass(frozen=True)
class Attribute:
    name: str
    perception: str | None = None  # "remote" | "close"; not part of the text form

    def to_text(self) -> str:
        return f"A {self.name}"


Step = Node | Query | Attribute
Target = Query | Attribute


def rule_violation(prev_level: int | None, step: Step) -> str | None:
    """Why ``step`` may not follow a node chain whose last node is at ``prev_level``.

    ``prev_level`` is None for the first step. Returns None when the step may follow. This is
    the single statement of rules 1 and 2: the parser, the JSON loader and the grammar
    generators all ask it, so they cannot drift apart.
    """
    if isinstance(step, Node):
        if prev_level is not None and step.level < prev_level:
            return (f"rule 2 (coarse to fine): a V{step.level} node after a V{prev_level} node; "
                    "node levels never decrease")
        return None
    if prev_level is None:
        return "rule 1 (one target, last): a target needs at least one node before it"
    if isinstance(step, Attribute):
        return None
    if step.relation is None and step.level >= prev_level:
        return (f"rule 2 (coarse to fine): a location query 'V{step.level} ?' must be coarser than "
                f"the node before it (V{prev_level})")
    if step.relation is not None and step.level < prev_level:
        return (f"rule 2 (coarse to fine): a query with a relation ('V{step.level} ? ({step.relation})') "
                f"is at the level of the node before it (V{prev_level}) or finer")
    return None


# ---------------------------------------------------------------------------------------
# The pattern object, its text form and its JSON form.
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Pattern:
    steps: tuple[Node, ...]
    target: Target

    def __post_init__(self):
        # Built in code, not parsed: hold it to the same rules.
        problem = validate_steps(self.steps, self.target)
        if problem is not None:
            raise PatternError(problem[1], position=0, rule="construction", text=None)

    # -- text form ------------------------------------------------------------------------
    def to_text(self) -> str:
        return SEPARATOR.join([*(n.to_text() for n in self.steps), self.target.to_text()])

    __str__ = to_text

    # -- JSON form ------------------------------------------------------------------------
    def to_json(self) -> dict[str, Any]:
        steps = [{"level": n.level, "name": n.name, "qualifiers": list(n.qualifiers)} for n in self.steps]
        if isinstance(self.target, Attribute):
            target = {"kind": "attribute", "name": self.target.name, "perception": self.target.perception}
        else:
            target = {"kind": "query", "level": self.target.level, "relation": self.target.relation}
        return {"steps": steps, "target": target}

    @classmethod
    def from_text(cls, text: str) -> Pattern:
        return parse(text)

    @classmethod
    def from_json(cls, obj: Any) -> Pattern:
        return from_json(obj)

    # -- what the planner asks of a pattern ----------------------------------------------
    @property
    def last_node(self) -> Node:
        return self.steps[-1]

    @property
    def perception(self) -> str | None:
        return self.target.perception if isinstance(self.target, Attribute) else None

    def with_perception(self, perception: str | None) -> Pattern:
        if not isinstance(self.target, Attribute):
            if perception is not None:
                raise ValueError("a query target has no perception class")
            return self
        if perception not in (*PERCEPTIONS, None):
            raise ValueError(f"perception must be one of {PERCEPTIONS} or None, not {perception!r}")
        return replace(self, target=replace(self.target, perception=perception))


class PatternError(ValueError):
    """Text or JSON that is not a valid pattern.

    ``position`` is the 0-based offset of the first offending character in the text (for JSON
    input, of the first offending field in its text rendering); ``rule`` says what was broken
    ("grammar", "rule 1", "rule 2", or "json"); ``incomplete`` is True when the text is a valid
    beginning of a pattern that stops too early (what a sampler cut off by a token limit leaves).
    """

    def __init__(self, message: str, *, position: int, rule: str, text: str | None,
                 incomplete: bool = False, where: str | None = None):
        self.message = message
        self.position = position
        self.rule = rule
        self.text = text
        self.incomplete = incomplete
        self.where = where  # JSON path for JSON input ("steps[2].name")
        super().__init__(self._render())

    def _render(self) -> str:
        if self.where is not None:
            return f"{self.where}: {self.message}"
        if self.text is None:
            return self.message
        head = f"column {self.position + 1}: {self.message}"
        if len(self.text) > 200:  # show a window, not 10 kB
            lo = max(0, self.position - 60)
            shown, caret = self.text[lo:lo + 120], self.position - lo
        else:
            shown, caret = self.text, self.position
        shown = "".join(c if c.isprintable() and c.isascii() else "\N{REPLACEMENT CHARACTER}" for c in shown)
        return f"{head}\n  {shown}\n  {' ' * caret}^"

    def to_json(self) -> dict[str, Any]:
        return {"message": self.message, "position": self.position, "rule": self.rule,
                "incomplete": self.incomplete, "where": self.where}


def validate_steps(steps: tuple[Node, ...], target: Target) -> tuple[int, str] | None:
    """(index of the offending step, message) for the first rule a built pattern breaks."""
    if not steps:
        return 0, "rule 1 (one target, last): a target needs at least one node before it"
    for i, step in enumerate((*steps, target)):
        level = getattr(step, "level", 1)
        if isinstance(level, bool) or level not in LEVELS:
            return i, f"level must be one of {list(LEVELS)}, got {level!r}"
    if isinstance(target, Attribute) and target.perception not in (*PERCEPTIONS, None):
        return len(steps), f"perception must be one of {list(PERCEPTIONS)} or None, got {target.perception!r}"
    prev = None
    for i, step in enumerate((*steps, target)):
        if i < len(steps) and not isinstance(step, Node):
            return i, "rule 1 (one target, last): only the last step may be a target"
        problem = rule_violation(prev, step)
        if problem:
            return i, problem
        if isinstance(step, Node):
            for text in (step.name, *step.qualifiers):
                if not _PHRASE_RE.fullmatch(text):
                    return i, f"{text!r} is not lowercase words of [a-z0-9'-] separated by single spaces"
            prev = step.level
    if isinstance(target, Attribute) and not _PHRASE_RE.fullmatch(target.name):
        return len(steps), f"attribute name {target.name!r} is not lowercase words"
    if isinstance(target, Query) and target.relation is not None and target.relation not in RELATIONS:
        return len(steps), f"unknown relation {target.relation!r}"
    return None


# ---------------------------------------------------------------------------------------
# The parser: text -> Pattern, with the first offending position.
# ---------------------------------------------------------------------------------------
class _Parser:
    def __init__(self, text: str):
        self.text = text
        self.pos = 0

    # -- errors ---------------------------------------------------------------------------
    def fail(self, message: str, position: int | None = None, rule: str = "grammar") -> PatternError:
        pos = self.pos if position is None else position
        at_end = pos >= len(self.text)
        if at_end and rule == "grammar":
            message = f"{message}, but the text ends" + (" (trailing space)" if self.text.endswith(" ") else "")
        elif rule == "grammar":
            message = f"{message}; found {self._describe(self.text[pos])}"
        return PatternError(message, position=pos, rule=rule, text=self.text,
                            incomplete=at_end and rule == "grammar")

    @staticmethod
    def _describe(ch: str) -> str:
        if not ch.isascii():
            return f"non-ASCII character U+{ord(ch):04X} (patterns are ASCII only)"
        if ch.isupper():
            return f"uppercase {ch!r} (patterns are lowercase)"
        if not ch.isprintable():
            return f"control character U+{ord(ch):04X}"
        return repr(ch)

    def literal(self, lit: str, what: str) -> None:
        for i, ch in enumerate(lit):
            if self.pos + i >= len(self.text) or self.text[self.pos + i] != ch:
                self.pos += i
                raise self.fail(f"expected {what}")
        self.pos += len(lit)

    def peek(self, lit: str) -> bool:
        return self.text.startswith(lit, self.pos)

    def peek_cut(self, lit: str, what: str) -> bool:
        """Like peek, but a text that stops partway through ``lit`` is cut off, not wrong."""
        rest = self.text[self.pos:]
        if rest and len(rest) < len(lit) and lit.startswith(rest):
            self.pos = len(self.text)
            raise self.fail(f"expected {what}")
        return rest.startswith(lit)

    # -- grammar --------------------------------------------------------------------------
    def word(self, what: str) -> str:
        start = self.pos
        if self.pos >= len(self.text) or self.text[self.pos] not in _WORD_FIRST_CHARS:
            raise self.fail(f"expected {what} (a lowercase word: a-z, 0-9)")
        self.pos += 1
        while self.pos < len(self.text) and self.text[self.pos] in _WORD_REST_CHARS:
            self.pos += 1
        return self.text[start:self.pos]

    def phrase(self, what: str) -> str:
        """word ( " " word )*: a space continues the phrase only when a word follows it."""
        words = [self.word(what)]
        while self.peek(" "):
            if self.pos + 1 == len(self.text):  # a cut-off text: another word may follow
                self.pos += 1
                raise self.fail(f"expected {what} to go on")
            if self.text[self.pos + 1] not in _WORD_FIRST_CHARS:
                break
            self.pos += 1
            words.append(self.word(what))
        return " ".join(words)

    def step(self, prev_level: int | None) -> Step:
        start = self.pos
        if self.peek("A") and prev_level is None:
            raise self.fail("rule 1 (one target, last): a target needs at least one node before it",
                            position=start, rule="rule 1")
        if self.peek("A "):
            self.pos += 2
            step: Step = Attribute(self.phrase("an attribute name"))
            self.check(prev_level, step, start)
            return step
        if self.peek("A"):
            self.pos += 1
            raise self.fail("expected ' ' after 'A'")
        if not self.peek("V"):
            raise self.fail("expected a step: a level 'V1'..'V4' or an attribute 'A name'")
        self.pos += 1
        if self.pos >= len(self.text) or self.text[self.pos] not in "1234":
            raise self.fail("expected a level digit 1-4 after 'V'")
        level = int(self.text[self.pos])
        self.pos += 1
        self.literal(" ", "' ' after the level")
        if self.peek("?"):
            self.pos += 1
            relation_ok = rule_violation(prev_level, Query(level, RELATIONS[0])) is None
            if self.peek(" (") or (relation_ok and self.peek_cut(" (", "' (relation)'")):
                self.pos += 2
                # Decide the kind of step as soon as the text does, so that the error comes
                # at the earliest position and a cut-off text is "incomplete" only if it can
                # still become valid.
                said = self.text[self.pos:].split(")", 1)[0]
                self.check(prev_level, Query(level, said if said in RELATIONS else "..."), start)
                rel = self.relation()
                self.literal(")", "')' after the relation")
                return Query(level, rel)
            step = Query(level, None)
            problem = rule_violation(prev_level, step)
            if problem and relation_ok:
                # Not a location query here, but " (relation)" could still follow: the text goes
                # wrong where it fails to, not at the step's start.
                self.literal(" (", f"' (relation)': {problem}")
            self.check(prev_level, step, start)
            return step
        if self.pos >= len(self.text):  # "V2 " may still become "V2 ?" or a node
            raise self.fail("expected a name or '?'")
        self.check(prev_level, Node(level, "x"), start)
        name = self.phrase("a name")
        qualifiers: list[str] = []
        if self.peek(" ("):
            self.pos += 2
            qualifiers.append(self.phrase("a qualifier"))
            while self.peek_cut(", ", "', ' and a qualifier"):
                self.pos += 2
                qualifiers.append(self.phrase("a qualifier"))
            self.literal(")", "', ' or ')' in the qualifier list")
        return Node(level, name, tuple(qualifiers))

    def relation(self) -> str:
        # Longest match first: "in front of" before "in".
        for rel in sorted(RELATIONS, key=len, reverse=True):
            if self.text.startswith(rel + ")", self.pos):
                self.pos += len(rel)
                return rel
        rest = self.text[self.pos:]
        if any(r.startswith(rest) for r in RELATIONS):
            self.pos = len(self.text)
            raise self.fail("expected the rest of a relation")
        raise self.fail(f"expected a relation, one of {', '.join(RELATIONS)}")

    def check(self, prev_level: int | None, step: Step, start: int) -> None:
        problem = rule_violation(prev_level, step)
        if problem:
            raise self.fail(problem, position=start, rule=problem.split(" (")[0])

    def pattern(self) -> Pattern:
        if not self.text:
            raise PatternError("empty pattern", position=0, rule="grammar", text=self.text, incomplete=True)
        nodes: list[Node] = []
        while True:
            step = self.step(nodes[-1].level if nodes else None)
            if not isinstance(step, Node):
                if self.pos < len(self.text):
                    if self.peek(SEPARATOR):
                        raise self.fail("rule 1 (one target, last): only the last step may be a target",
                                        rule="rule 1")
                    raise self.fail("expected the end of the pattern after its target")
                return Pattern(tuple(nodes), step)
            nodes.append(step)
            if self.pos >= len(self.text):
                raise PatternError("rule 1 (one target, last): the pattern ends without a target "
                                   "(a query 'Vk ?' or an attribute 'A name')", position=self.pos,
                                   rule="rule 1", text=self.text, incomplete=True)
            self.literal(SEPARATOR, "' > ' between steps")


def parse(text: str) -> Pattern:
    """Parse the text form. Raises :class:`PatternError` naming the first offending position."""
    if not isinstance(text, str):
        raise TypeError(f"a pattern is text, not {type(text).__name__}")
    return _Parser(text).pattern()


def is_valid(text: str) -> bool:
    try:
        parse(text)
    except PatternError:
        return False
    return True


# ---------------------------------------------------------------------------------------
# JSON form -> Pattern, with the same rules and a JSON path in the message.
# ---------------------------------------------------------------------------------------
def _json_fail(where: str, message: str, rule: str = "json") -> PatternError:
    return PatternError(message, position=0, rule=rule, text=None, where=where)


def _keys(where: str, obj: Any, keys: tuple[str, ...]) -> None:
    if not isinstance(obj, dict):
        raise _json_fail(where, f"expected an object, got {type(obj).__name__}")
    if set(obj) != set(keys):
        extra, missing = sorted(set(obj) - set(keys)), sorted(set(keys) - set(obj))
        raise _json_fail(where, f"keys must be exactly {list(keys)}" +
                         (f"; unknown {extra}" if extra else "") + (f"; missing {missing}" if missing else ""))


def _level(where: str, value: Any) -> int:
    # JSON has one number type: 2.0 is the integer 2 (as JSON Schema says); true is not.
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value not in LEVELS:
        raise _json_fail(where, f"level must be one of {list(LEVELS)}, got {value!r}")
    return int(value)


def _phrase_field(where: str, value: Any) -> str:
    if not isinstance(value, str) or not _PHRASE_RE.fullmatch(value):
        raise _json_fail(where, f"expected lowercase words of [a-z0-9'-] separated by single spaces, got {value!r}")
    return value


def from_json(obj: Any) -> Pattern:
    """Load the JSON form (a dict, or a JSON string). Raises :class:`PatternError`."""
    if isinstance(obj, str):
        try:
            obj = json.loads(obj)
        except json.JSONDecodeError as e:
            raise _json_fail("$", f"not JSON: {e}") from None
    _keys("$", obj, ("steps", "target"))
    raw_steps = obj["steps"]
    if not isinstance(raw_steps, list) or not raw_steps:
        raise _json_fail("steps", "expected a non-empty list of nodes", rule="rule 1")
    steps = []
    for i, raw in enumerate(raw_steps):
        w = f"steps[{i}]"
        _keys(w, raw, ("level", "name", "qualifiers"))
        quals = raw["qualifiers"]
        if not isinstance(quals, list):
            raise _json_fail(f"{w}.qualifiers", "expected a list of qualifiers")
        steps.append(Node(_level(f"{w}.level", raw["level"]), _phrase_field(f"{w}.name", raw["name"]),
                          tuple(_phrase_field(f"{w}.qualifiers[{j}]", q) for j, q in enumerate(quals))))
    raw = obj["target"]
    if not isinstance(raw, dict) or raw.get("kind") not in ("attribute", "query"):
        raise _json_fail("target", "expected an object with kind 'attribute' or 'query'")
    if raw["kind"] == "attribute":
        _keys("target", raw, ("kind", "name", "perception"))
        if raw["perception"] not in (*PERCEPTIONS, None) or isinstance(raw["perception"], bool):
            raise _json_fail("target.perception", f"must be one of {list(PERCEPTIONS)} or null")
        target: Target = Attribute(_phrase_field("target.name", raw["name"]), raw["perception"])
    else:
        _keys("target", raw, ("kind", "level", "relation"))
        rel = raw["relation"]
        if rel is not None and (not isinstance(rel, str) or rel not in RELATIONS):
            raise _json_fail("target.relation", f"must be one of {list(RELATIONS)} or null, got {rel!r}")
        target = Query(_level("target.level", raw["level"]), rel)
    problem = validate_steps(tuple(steps), target)
    if problem is not None:
        index, message = problem
        where = f"steps[{index}]" if index < len(steps) else "target"
        raise _json_fail(where, message, rule=message.split(" (")[0])
    return Pattern(tuple(steps), target)


# ---------------------------------------------------------------------------------------
# Decoding grammars, generated from the constants and rule_violation() above.
# ---------------------------------------------------------------------------------------
def _allowed_after(prev: int | None) -> tuple[list[int], list[Target]]:
    """Node levels and targets that may follow a chain whose last node is at ``prev``."""
    nodes = [lv for lv in LEVELS if rule_violation(prev, Node(lv, "x")) is None]
    targets: list[Target] = []
    if prev is not None:
        targets.append(Attribute("x"))
        for lv in LEVELS:
            for rel in (None, RELATIONS[0]):
                if rule_violation(prev, Query(lv, rel)) is None:
                    targets.append(Query(lv, rel))
    return nodes, targets


def _gbnf_literal(s: str) -> str:
    return json.dumps(s)  # GBNF string literals use JSON-style escapes


def gbnf(words: Iterable[str] | None = None, relations: Iterable[str] | None = None) -> str:
    """The GBNF grammar for llama.cpp: the spec's grammar with rules 1 and 2 built in.

    One rule ``after-k`` per level says what may follow a V``k`` node; rule 2 thereby holds by
    construction, and a target can only be the last step (rule 1). With ``words`` (a question's,
    from ``ecqa.words.question_words``), node names and qualifiers are phrases of those words
    only (rules 3-5); attribute names stay free. With ``relations`` (``ecqa.words.said_relations``),
    a query's relation is one of those (rule 6). No words and no relations give the free grammar.
    """
    words = sorted(set(words or ()))
    relations = _relations(relations)
    for w in words:
        if not _PHRASE_RE.fullmatch(w):
            raise ValueError(f"{w!r} is not a pattern word, nor words separated by single spaces")
    lines = [
        "# ecqa standard pattern (PATTERNS.md), generated by ecqa.pattern.gbnf(); do not edit.",
        "root ::= " + " | ".join(f"node{lv}" for lv in _allowed_after(None)[0]),
    ]
    for prev in LEVELS:
        lines.append(f"node{prev} ::= {_gbnf_literal(f'V{prev} ')} said qualifiers? {_gbnf_literal(SEPARATOR)} after{prev}")
    for prev in LEVELS:
        nodes, targets = _allowed_after(prev)
        alts = [f"node{lv}" for lv in nodes]
        for t in targets:
            if isinstance(t, Attribute):
                alts.append('"A " name')
            elif t.relation is None:
                alts.append(_gbnf_literal(f"V{t.level} ?"))
            else:
                alts.append(_gbnf_literal(f"V{t.level} ? (") + ' relation ")"')
        lines.append(f"after{prev} ::= " + " | ".join(alts))
    lines += [
        'qualifiers ::= " (" said ( ", " said )* ")"',
        'name ::= word ( " " word )*',
        f"word ::= [{WORD_FIRST}] [{WORD_REST}]*",
        'said ::= ' + ('saidword ( " " saidword )*' if words else "name"),
        "relation ::= " + " | ".join(_gbnf_literal(r) for r in relations),
    ]
    if words:
        lines.append("saidword ::= " + " | ".join(_gbnf_literal(w) for w in words))
    return "\n".join(lines) + "\n"


def _regex_escape(s: str) -> str:
    # re.escape writes "\\ " and "\\-", which ECMAScript's u/v mode rejects: escape only what is special.
    return "".join("\\" + c if c in "\\.^$|?*+()[]{}" else c for c in s)


def _relations(relations: Iterable[str] | None) -> list[str]:
    """``relations`` in the order of :data:`RELATIONS` (all of them for none), each checked."""
    chosen = set(relations or ())
    if unknown := chosen - set(RELATIONS):
        raise ValueError(f"{sorted(unknown)}: not relations; they are {', '.join(RELATIONS)}")
    return [r for r in RELATIONS if r in chosen or not chosen]


def regex(words: Iterable[str] | None = None, relations: Iterable[str] | None = None) -> str:
    """A regex (Python and ECMAScript syntax) that fully matches exactly the valid patterns
    (with ``words``: those whose names and qualifiers use only these words; with ``relations``:
    whose relation is one of these; as :func:`gbnf`).

    Built from the same transition table as :func:`gbnf`: ``chain[k]`` matches every node
    chain (each node followed by " > ") whose last node is at level k. The table must be
    acyclic apart from self-loops (levels never decrease), which is checked here.
    """
    esc = _regex_escape
    said = PHRASE_REGEX
    if words:
        # longest first: an alternation takes the first branch that matches
        one = "(?:" + "|".join(esc(w) for w in sorted(set(words), key=lambda w: (-len(w), w))) + ")"
        said = f"{one}(?: {one})*"
    node = {lv: f"V{lv} {said}(?: \\((?:{said})(?:, {said})*\\))?{esc(SEPARATOR)}"
            for lv in LEVELS}
    relation = "(?:" + "|".join(esc(r) for r in sorted(_relations(relations), key=len, reverse=True)) + ")"
    chain: dict[int, str] = {}
    for lv in LEVELS:  # in increasing order: every edge into lv comes from a smaller level
        into = [prev for prev in LEVELS if prev != lv and lv in _allowed_after(prev)[0]]
        assert all(prev < lv for prev in into), "the node transition table is not monotone"
        heads = ([""] if lv in _allowed_after(None)[0] else []) + [chain[p] for p in into]
        chain[lv] = "(?:" + "|".join(heads) + f")(?:{node[lv]})+"
    alts = []
    for lv in LEVELS:
        targets = []
        for t in _allowed_after(lv)[1]:
            if isinstance(t, Attribute):
                targets.append(f"A {PHRASE_REGEX}")
            elif t.relation is None:
                targets.append(esc(f"V{t.level} ?"))
            else:
                targets.append(esc(f"V{t.level} ? (") + relation + esc(")"))
        alts.append(chain[lv] + "(?:" + "|".join(targets) + ")")
    return "(?:" + "|".join(alts) + ")"


def json_schema() -> dict[str, Any]:
    """JSON Schema (draft 2020-12) of the JSON form.

    It states everything about a single step; what relates steps to each other (rule 2's
    ordering of levels, and a target's level against the last node's) is beyond JSON Schema,
    and :func:`from_json` checks it.
    """
    # "$" would let a trailing newline through in Python's re.search (jsonschema's engine);
    # "(?![\\s\\S])" means end of text in both Python and ECMAScript.
    phrase = {"type": "string", "pattern": f"^{PHRASE_REGEX}(?![\\s\\S])"}
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "ecqa standard pattern (JSON form)",
        "description": "PATTERNS.md JSON form. Level ordering (rule 2) is checked by ecqa.pattern.from_json.",
        "type": "object",
        "additionalProperties": False,
        "required": ["steps", "target"],
        "properties": {
            "steps": {"type": "array", "minItems": 1, "items": {"$ref": "#/$defs/node"}},
            "target": {"oneOf": [{"$ref": "#/$defs/attribute"}, {"$ref": "#/$defs/query"}]},
        },
        "$defs": {
            "phrase": phrase,
            "level": {"enum": list(LEVELS)},
            "node": {
                "type": "object", "additionalProperties": False,
                "required": ["level", "name", "qualifiers"],
                "properties": {"level": {"$ref": "#/$defs/level"}, "name": {"$ref": "#/$defs/phrase"},
                               "qualifiers": {"type": "array", "items": {"$ref": "#/$defs/phrase"}}},
            },
            "attribute": {
                "type": "object", "additionalProperties": False,
                "required": ["kind", "name", "perception"],
                "properties": {"kind": {"const": "attribute"}, "name": {"$ref": "#/$defs/phrase"},
                               "perception": {"enum": [*PERCEPTIONS, None]}},
            },
            "query": {
                "type": "object", "additionalProperties": False,
                "required": ["kind", "level", "relation"],
                "properties": {"kind": {"const": "query"}, "level": {"$ref": "#/$defs/level"},
                               "relation": {"enum": [*RELATIONS, None]}},
            },
        },
    }


GRAMMAR_FORMATS = {
    "gbnf": gbnf,
    "regex": regex,
    "json-schema": lambda: json.dumps(json_schema(), indent=2) + "\n",
}
