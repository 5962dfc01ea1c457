"""Which constructions of PATTERNS.md the generated data teaches, and in how many phrasings.

    ecqa data coverage data/ecqa          # a markdown table: construction, rule, families, phrasings, questions

Each construction is a predicate over a generated row (its question, gold pattern and template);
a phrasing is a distinct question template (``family/template``) that produced it. docs/dataset.md
keeps the table for the default dataset, and a test holds every row to at least five phrasings:
a construction the data shows in one way only is learnt as that one sentence, not as a rule.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from ecqa.datagen.homes import ORDINALS
from ecqa.io import DataError, read_jsonl
from ecqa.lexicon import load_lexicon
from ecqa.lexicon.function_words import load_function_words
from ecqa.pattern import Attribute, Pattern, PatternError, Query, parse

MIN_PHRASINGS = 5
PLACES = (*load_function_words().positions, *ORDINALS)  # a part's place among its whole's alike parts (homes.stack_place)


@dataclass(frozen=True)
class Row:
    q: str  # the question, lowercased
    p: Pattern
    template: str  # "family/template"

    @property
    def style(self) -> str:  # the template's kind: t, h, ynt, alt, q, terse, tyn, pl
        return re.sub(r"\d+$", "", self.template.split("/")[1])


def _query(level: int | None = None, relation: str | None | bool = False) -> Callable[[Row], bool]:
    def test(r: Row) -> bool:
        t = r.p.target
        return (isinstance(t, Query) and (level is None or t.level == level)
                and (relation is False or t.relation == relation))
    return test


def _attr(*names: str) -> Callable[[Row], bool]:
    return lambda r: isinstance(r.p.target, Attribute) and r.p.target.name in names


def _quals(r: Row) -> list[str]:
    return [q for n in r.p.steps for q in n.qualifiers]


def _constructions() -> list[tuple[str, str, Callable[[Row], bool]]]:
    lex = load_lexicon()
    rel_synonyms = [w for w, rel in lex.relation_words.items() if w != rel and not w.startswith("to the")]
    rooms = {n.singular for r in lex.rooms.values() for n in r.nouns}
    plural_only = {n.singular for sec in (lex.big, lex.items, lex.parts) for k in sec.values() for n in k.nouns
                   if n.plural_only}
    canonical = {n.singular for sec in (lex.big, lex.items, lex.parts, lex.beings, lex.rooms) for k in sec.values()
                 for n in k.nouns[:1]}
    british = set(lex.spellings.values())
    poses = {p for b in lex.beings.values() for p in b.poses}
    parts = {n.singular for k in lex.parts.values() for n in k.nouns}
    beings = {n.singular for k in lex.beings.values() for n in k.nouns}

    def words(r: Row) -> set[str]:
        return set(re.findall(r"[a-z0-9'-]+", r.q))

    def room_modifier(r: Row) -> bool:
        s = r.p.steps
        return any(a.level == 2 and b.level == 3 and f"{a.name} {b.name}" in r.q for a, b in zip(s, s[1:]))

    def made_singular(r: Row) -> bool:
        w = words(r)
        return any(n.name not in plural_only and n.name not in w and (n.name + "s" in w or n.name + "es" in w)
                   for n in r.p.steps)

    return [
        ("an attribute asked (`A color`, `A material`, ...)", "6", lambda r: _attr(*lex.perception)(r)
         and r.p.target.name not in ("count", "existence")),
        ("a yes/no question asks the attribute it tests", "6", lambda r: r.style in ("ynt", "tyn", "q", "alt")),
        ("an alternative (\"open or closed?\", \"in the kitchen or the hall?\")", "6",
         lambda r: r.style in ("alt", "altroom")),
        ("a quantified yes/no (\"are any of the windows open?\")", "4, 6", lambda r: r.style == "q"),
        ("the plural asked about (\"what colors are the chairs\")", "4", lambda r: r.style == "pl"),
        ("telegraphic (\"kettle colour?\")", "6", lambda r: r.style in ("terse", "tyn")),
        ("how many: `A count`", "6", _attr("count")),
        ("is there: `A existence`", "6", _attr("existence")),
        ("a yes/no that tests only where a thing is: `A existence` (\"are my keys on the hall table?\")", "6",
         lambda r: _attr("existence")(r) and r.style.startswith("where")),
        ("where is a small thing: `V3 ?`", "6", _query(3, None)),
        ("which room: `V2 ?`", "6", _query(2, None)),
        ("where is a big thing: `V2 ?` (\"where's the crib\")", "6",
         lambda r: _query(2, None)(r) and r.style in ("tw", "hw")),
        ("which floor: `V1 ?`", "6", _query(1, None)),
        ("an indirect where (\"have you seen my ...\")", "6",
         lambda r: _query(None, None)(r) and bool(re.search(r"have you seen|can't find|did i leave|^seen |where'd", r.q))),
        ("what is on / in a node: `V4 ? (on|in)`", "6", lambda r: _query(4)(r) and r.p.target.relation in ("on", "in")),
        *[(f"what is {rel} a V3 node: `V3 ? ({rel})`", "6", _query(3, rel))
          for rel in ("next to", "near", "under", "behind", "in front of", "above", "below", "left of", "right of")],
        ("around a V4 node: `V4 ? (next to|near)`", "6",
         lambda r: _query(4)(r) and r.p.target.relation in ("next to", "near")),
        ("left of, right of, behind or in front of a V4 node: `V4 ? (left of)`", "6",
         lambda r: _query(4)(r) and r.p.target.relation in ("left of", "right of", "behind", "in front of")),
        ("a relation said with another word (beside, over, beneath, on top of, ...)", "6",
         lambda r: any(re.search(rf"\b{re.escape(w)}\b", r.q) for w in rel_synonyms)),
        ("a generic head says nothing of the thing (\"the blue thing on the shelf\")", "6",
         lambda r: _query()(r) and bool(re.search(r"\b(thing|things|object|item|something)\b", r.q))),
        ("a storey: a V1 node", "2, 7", lambda r: any(n.level == 1 for n in r.p.steps)),
        ("a storey said as a modifier (\"the upstairs bathroom\")", "4",
         lambda r: any(a.level == 1 and f"{a.name} {b.name}" in r.q for a, b in zip(r.p.steps, r.p.steps[1:]))),
        ("a room told apart by its storey (`V1 upstairs > V2 bathroom`)", "2, 4",
         lambda r: any(a.level == 1 and b.level == 2 for a, b in zip(r.p.steps, r.p.steps[1:]))),
        ("a room word as a modifier (\"the kitchen cabinets\")", "4", room_modifier),
        ("the whole home, which no node names (\"do we have an X anywhere?\")", "3, 6",
         lambda r: _attr("count", "existence")(r) and len(r.p.steps) == 1 and r.p.steps[0].level >= 3),
        ("no room said: no V2", "3", lambda r: not any(n.level == 2 for n in r.p.steps)
         and not _query(2, None)(r) and not any(w in r.q for w in rooms)),
        ("a plural made singular", "4", made_singular),
        ("a plural-only noun (stairs, glasses, clothes)", "4", lambda r: any(n.name in plural_only for n in r.p.steps)),
        ("a name made with \"of\" (\"chest of drawers\")", "4", lambda r: any(" of " in n.name for n in r.p.steps)),
        ("a synonym kept as said (\"couch\")", "4", lambda r: any(n.level > 2 and n.name not in canonical
                                                              for n in r.p.steps)),
        ("a British spelling kept as said (`A colour`, `grey`)", "4",
         lambda r: bool(british & set(re.findall(r"[a-z]+", r.p.to_text())))),
        ("an owner dropped (\"my keys\")", "4", lambda r: bool(re.search(r"\b(my|our|your) ", r.q))),
        ("a qualifier: an attribute value before the noun", "5",
         lambda r: any(q in lex.values.get("colors", ()) or q in lex.values.get("sizes", ()) for q in _quals(r))),
        ("a qualifier: a pose or a state", "5",
         lambda r: any(q in poses or q in ("open", "closed", "on", "off", "asleep", "awake") for q in _quals(r))),
        ("a qualifier said in a clause after the noun (\"the lamp that's on\")", "5",
         lambda r: bool(_quals(r)) and bool(re.search(r"\b(that's|that is|which is|that are|which are|who is|who)\b", r.q))),
        ("a qualifier: a thing it carries (\"the shelf with the plant\")", "5",
         lambda r: bool(_quals(r)) and " with the " in r.q),
        ("a qualifier: a side (\"the chair on the left\")", "5", lambda r: bool({"left", "right"} & set(_quals(r)))),
        ("a qualifier: an ordinal (\"the second chair\")", "5", lambda r: bool({"first", "second"} & set(_quals(r)))),
        ("a part's place among its whole's alike parts (\"the top drawer of the desk\", \"the third step\")", "5, 7",
         lambda r: any(n.name in parts and set(PLACES) & set(n.qualifiers) for n in r.p.steps)),
        ("what is in or on a part (`V3 desk > V3 drawer (top) > V4 ? (in)`)", "6, 7",
         lambda r: _query(4)(r) and len(r.p.steps) > 0 and r.p.steps[-1].name in parts),
        ("a part follows its whole (`V3 dresser > V3 knob`)", "7",
         lambda r: any(a.level == 3 and b.level == 3 and b.name in parts for a, b in zip(r.p.steps, r.p.steps[1:]))),
        ("a person told apart by what they hold (\"the man with the umbrella\")", "5",
         lambda r: " with the " in r.q and any(n.name in beings and n.qualifiers for n in r.p.steps)),
        ("a person and what they hold (`V4 person > V4 phone`)", "2",
         lambda r: any(a.name in beings and b.level == 4 and b.name not in beings
                       for a, b in zip(r.p.steps, r.p.steps[1:]))),
        ("what a person holds, in a relative clause (\"the cup the boy is holding\")", "2",
         lambda r: bool(re.search(r" is holding\b| has\b", r.q)) and any(n.name in beings for n in r.p.steps)),
        ("what a person wears, a thing of its own (`V4 man > V4 jacket > A colour`)", "2",
         lambda r: r.template.startswith("person_worn/")),
        ("people and pets are V4", "7", lambda r: any(n.name in beings for n in r.p.steps)),
        ("the floor one walks on is V3 `floor`", "7", lambda r: any(n.level == 3 and n.name == "floor" for n in r.p.steps)),
        ("a long chain: storey or room, furniture and a thing (4+ nodes)", "2", lambda r: len(r.p.steps) >= 4),
    ]


def coverage(data_dir: str | Path, splits: tuple[str, ...] = ("train",)) -> list[dict]:
    """One entry per construction: its rule, the families and phrasings (templates) that produce
    it, and how many questions of ``splits`` show it."""
    rows = []
    for s in splits:
        path = Path(data_dir) / f"{s}.jsonl"
        if not path.exists():
            raise FileNotFoundError(f"{path}: no such split; is {data_dir} an `ecqa data generate` output?")
        for i, r in enumerate(read_jsonl(path, required=("question", "pattern", "template")), 1):
            where = f"{path}: row {r.get('id', i)!r}"  # its id, else its place among the rows
            bad = [k for k in ("question", "pattern", "template") if not isinstance(r[k], str)]
            if bad:
                raise DataError(f"{where}: its {bad[0]!r} is not a string")
            try:
                rows.append(Row(r["question"].lower(), parse(r["pattern"]), r["template"]))
            except PatternError as e:
                raise DataError(f"{where}: not a valid pattern: {' '.join(str(e).split())}") from None
    out = []
    for name, rule, test in _constructions():
        hits = [r for r in rows if test(r)]
        out.append({"construction": name, "rule": rule, "questions": len(hits),
                    "families": sorted({r.template.split("/")[0] for r in hits}),
                    "phrasings": len({r.template for r in hits})})
    return out


def format_coverage(table: list[dict]) -> str:
    lines = ["| construction | rule | families | phrasings | questions |", "|---|---|---|---|---|"]
    for t in table:
        fams = ", ".join(t["families"]) if len(t["families"]) <= 4 else f"{len(t['families'])} families"
        flag = "" if t["phrasings"] >= MIN_PHRASINGS else " **(too few)**"
        lines.append(f"| {t['construction']} | {t['rule']} | {fams} | {t['phrasings']}{flag} | {t['questions']} |")
    return "\n".join(lines)
