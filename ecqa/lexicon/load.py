"""The lexicon's files, checked once at load: ``lexicon.yaml`` (the kinds written by hand) and
``household.yaml`` (the household vocabulary), each error naming the file and the key that is
wrong (:class:`~ecqa.lexicon.kinds.LexiconError`), and turned into a
:class:`~ecqa.lexicon.kinds.Lexicon`.
"""

from __future__ import annotations

import functools
import re
from dataclasses import replace
from pathlib import Path

import yaml

from ecqa.config import StrictLoader
from ecqa.lexicon.kinds import (
    BeingKind,
    BigKind,
    Floor,
    ItemKind,
    Lexicon,
    LexiconError,
    Noun,
    Part,
    Room,
)
from ecqa.pattern import PERCEPTIONS as PERCEPTION_CLASSES
from ecqa.pattern import RELATIONS

LEXICON_PATH = Path(__file__).with_name("lexicon.yaml")
# The household vocabulary: about a thousand more kinds of things, each placed like a kind of
# lexicon.yaml (`like`), with the public category lists it comes from.
HOUSEHOLD_PATH = Path(__file__).with_name("household.yaml")
# A household kind is picked this much less often than a hand-written one of its rooms or hosts:
# homes still hold mostly familiar things, and each new name still turns up in a few hundred
# of the 24,000 training questions' homes.
HOUSEHOLD_WEIGHT = 0.3
HOUSEHOLD_SOURCES = ("scannet200", "lvis", "ade20k", "hm3d", "objects365", "coco", "common")

# The pattern grammar's word: names and values must be writable in a pattern as they are.
_PHRASE = re.compile(r"[a-z0-9][a-z0-9'-]*( [a-z0-9][a-z0-9'-]*)*")
RELATIONS_FOR_ITEMS = ("on", "in", "under")  # how a small object sits at its host


def _fail(where: str, msg: str) -> LexiconError:
    file = HOUSEHOLD_PATH if where.startswith("household") else LEXICON_PATH
    return LexiconError(f"{file.name}: {where}: {msg}")


def _check_keys(where: str, got: dict, required: set[str], optional: set[str] = frozenset()) -> None:
    if not isinstance(got, dict):
        raise _fail(where, f"expected a mapping, got {type(got).__name__}")
    unknown = set(got) - required - set(optional)
    if unknown:
        raise _fail(where, f"unknown key(s) {sorted(unknown)}; allowed: {sorted(required | set(optional))}")
    missing = required - set(got)
    if missing:
        raise _fail(where, f"missing key(s) {sorted(missing)}")


def _phrase(where: str, text) -> str:
    if not isinstance(text, str) or not _PHRASE.fullmatch(text):
        raise _fail(where, f"{text!r} is not a lowercase pattern phrase (words of [a-z0-9'-])")
    return text


def _nouns(where: str, raw) -> tuple[Noun, ...]:
    if not isinstance(raw, list) or not raw:
        raise _fail(where, "expected a non-empty list of 'singular/plural' nouns")
    out = []
    for i, text in enumerate(raw):
        parts = str(text).split("/")
        if len(parts) > 2:
            raise _fail(f"{where}[{i}]", f"{text!r}: write 'singular/plural' or one plural-only word")
        singular = _phrase(f"{where}[{i}]", parts[0])
        plural = _phrase(f"{where}[{i}]", parts[-1])
        out.append(Noun(singular, plural))
    return tuple(out)


def _attributes(where: str, raw, values: dict[str, tuple[str, ...]]) -> dict[str, tuple[str, ...]]:
    """attribute -> values; a value list may be '@pool' to name a shared pool in `values`."""
    if raw is None:
        return {}
    if not isinstance(raw, dict):
        raise _fail(where, "expected a mapping attribute -> list of values")
    out = {}
    for attr, vals in raw.items():
        _phrase(f"{where}.{attr}", attr)
        if isinstance(vals, str) and vals.startswith("@"):
            if vals[1:] not in values:
                raise _fail(f"{where}.{attr}", f"unknown value pool {vals!r}; known: {sorted(values)}")
            out[attr] = values[vals[1:]]
            continue
        out[attr] = _strings(f"{where}.{attr}", vals)
        if not out[attr]:
            raise _fail(f"{where}.{attr}", "expected a non-empty list of values or '@pool'")
    return out


def _strings(where: str, raw) -> tuple[str, ...]:
    """A list of phrases. Values must be strings: YAML reads a bare on/off/yes/no as a bool."""
    if not isinstance(raw, list):
        raise _fail(where, "expected a list")
    return tuple(_phrase(f"{where}[{i}]", v) for i, v in enumerate(raw))


def parse_lexicon(doc: dict) -> Lexicon:
    _check_keys("top level", doc, {"floors", "rooms", "parts", "big", "items", "beings",
                                   "perception", "perception_objects", "relation_words", "values"},
                {"spellings"})
    values = {k: _strings(f"values.{k}", v) for k, v in (doc["values"] or {}).items()}

    floors = {}
    for key, raw in doc["floors"].items():
        _check_keys(f"floors.{key}", raw, {"names"})
        floors[key] = Floor(key, _nouns(f"floors.{key}.names", raw["names"]))

    rooms = {}
    for key, raw in doc["rooms"].items():
        w = f"rooms.{key}"
        _check_keys(w, raw, {"names", "floors"}, {"weight", "max"})
        for fl in raw["floors"]:
            if fl not in floors:
                raise _fail(f"{w}.floors", f"unknown floor {fl!r}; known: {sorted(floors)}")
        rooms[key] = Room(key, _nouns(f"{w}.names", raw["names"]), tuple(raw["floors"]),
                          float(raw.get("weight", 1.0)), int(raw.get("max", 1)))

    parts = {}
    for key, raw in doc["parts"].items():
        w = f"parts.{key}"
        _check_keys(w, raw, {"names"}, {"attributes", "holds", "count", "stack"})
        holds = tuple(raw.get("holds") or ())
        if any(rel not in ("on", "in") for rel in holds):
            raise _fail(f"{w}.holds", f"{list(holds)}: a part holds things 'on' or 'in' it")
        count = raw.get("count", [1, 1])
        if (not isinstance(count, list) or len(count) != 2 or not all(isinstance(c, int) for c in count)
                or not 1 <= count[0] <= count[1] <= 6):
            raise _fail(f"{w}.count", f"{count!r}: write [least, most], 1 <= least <= most <= 6")
        stack = raw.get("stack")
        if stack not in (None, "down", "up") or (stack is None) != (count[1] == 1):
            raise _fail(f"{w}.stack", f"{stack!r}: a part of which a whole has several says 'down' "
                        "(counted from the top) or 'up' (from the bottom); a single part says none")
        parts[key] = Part(key, _nouns(f"{w}.names", raw["names"]),
                          _attributes(f"{w}.attributes", raw.get("attributes"), values),
                          holds, (count[0], count[1]), stack)

    big = {}
    for key, raw in doc["big"].items():
        w = f"big.{key}"
        _check_keys(w, raw, {"names", "rooms"}, {"attributes", "holds", "parts", "max", "structural"})
        for room in raw["rooms"]:
            if room not in rooms:
                raise _fail(f"{w}.rooms", f"unknown room {room!r}; known: {sorted(rooms)}")
        holds = tuple(raw.get("holds") or ())
        for rel in holds:
            if rel not in RELATIONS_FOR_ITEMS:
                raise _fail(f"{w}.holds", f"{rel!r} is not one of {RELATIONS_FOR_ITEMS}")
        for part in raw.get("parts") or ():
            if part not in parts:
                raise _fail(f"{w}.parts", f"unknown part {part!r}; known: {sorted(parts)}")
        big[key] = BigKind(key, _nouns(f"{w}.names", raw["names"]),
                           {r: float(v) for r, v in raw["rooms"].items()},
                           _attributes(f"{w}.attributes", raw.get("attributes"), values),
                           holds, tuple(raw.get("parts") or ()), int(raw.get("max", 1)),
                           bool(raw.get("structural", False)))

    items = {}
    for key, raw in doc["items"].items():
        w = f"items.{key}"
        _check_keys(w, raw, {"names", "hosts"}, {"attributes", "max", "holdable"})
        hosts = {}
        for host, rels in raw["hosts"].items():
            if host not in big:
                raise _fail(f"{w}.hosts", f"unknown big object {host!r}")
            for rel in rels:
                if rel not in big[host].holds:
                    raise _fail(f"{w}.hosts.{host}", f"{host} does not hold things {rel!r}; it holds {big[host].holds}")
            hosts[host] = tuple(rels)
        items[key] = ItemKind(key, _nouns(f"{w}.names", raw["names"]), hosts,
                              _attributes(f"{w}.attributes", raw.get("attributes"), values),
                              int(raw.get("max", 2)), bool(raw.get("holdable", False)))

    beings = {}
    for key, raw in doc["beings"].items():
        w = f"beings.{key}"
        _check_keys(w, raw, {"names", "person", "poses"}, {"attributes"})
        poses = {}
        for pose, hosts in raw["poses"].items():
            _phrase(f"{w}.poses", pose)
            for host in hosts:
                if host and host not in big:
                    raise _fail(f"{w}.poses.{pose}", f"unknown big object {host!r}")
            poses[pose] = tuple(hosts)
        beings[key] = BeingKind(key, _nouns(f"{w}.names", raw["names"]), bool(raw["person"]), poses,
                                _attributes(f"{w}.attributes", raw.get("attributes"), values))

    perception = {}
    for cls, attrs in doc["perception"].items():
        if cls not in PERCEPTION_CLASSES:
            raise _fail("perception", f"unknown class {cls!r}; classes: {PERCEPTION_CLASSES}")
        for attr in attrs:
            _phrase(f"perception.{cls}", attr)
            if attr in perception:
                raise _fail("perception", f"{attr!r} is listed under two classes")
            perception[attr] = cls

    relation_words = {_phrase("relation_words", str(k)): str(v) for k, v in doc["relation_words"].items()}
    for said, relation in relation_words.items():
        if relation not in RELATIONS:
            raise _fail(f"relation_words.{said}", f"{relation!r} is not a relation of PATTERNS.md; relations: {RELATIONS}")
    spellings = {_phrase("spellings", k): _phrase(f"spellings.{k}", v) for k, v in (doc.get("spellings") or {}).items()}
    # "What colour is ..." asks `A colour`, of the class of color.
    perception.update({brit: perception[us] for us, brit in spellings.items() if us in perception})

    lex = Lexicon(floors, rooms, parts, big, items, beings, perception,
                  tuple(_phrase("perception_objects", o) for o in doc["perception_objects"]),
                  relation_words, values, spellings=spellings)
    _check_nouns_unique(lex)
    _check_attributes_classified(lex)
    return lex


def _check_nouns_unique(lex: Lexicon, where: str = "") -> None:
    """A surface noun names one kind only, so that a question maps to one pattern name and
    level. One exception: a part and a big kind may share a noun ("shelf": a shelf of a bookcase,
    and a shelf on a wall), since both are V3 and so the pattern reads the same.
    ``where``: a prefix for the message ("household" when the household vocabulary was added)."""
    seen: dict[str, str] = {}
    shared: dict[str, str] = {}  # a part's noun -> the one big kind that shares it
    for section in ("floors", "rooms", "parts", "big", "items", "beings"):
        for key, kind in getattr(lex, section).items():
            for noun in kind.nouns:
                for form in {noun.singular, noun.plural}:
                    owner = f"{section}.{key}"
                    first = seen.setdefault(form, owner)
                    if first == owner:
                        continue
                    if first.startswith("parts.") and section == "big" and shared.setdefault(form, owner) == owner:
                        continue
                    raise _fail(f"{where}{owner}", f"noun {form!r} already names {shared.get(form, first)}")


def _check_attributes_classified(lex: Lexicon) -> None:
    """Every attribute a home can hold has a perception class, or its questions have no label."""
    kinds = [*lex.parts.values(), *lex.big.values(), *lex.items.values(), *lex.beings.values()]
    for kind in kinds:
        for attr in kind.attributes:
            if attr not in lex.perception:
                raise _fail(kind.key, f"attribute {attr!r} has no class under 'perception'")


def add_household(lex: Lexicon, doc: dict) -> Lexicon:
    """The lexicon with the household vocabulary (``household.yaml``) added.

    Each household kind names its ``level`` (3 or 4) and a lexicon kind it is ``like``: it takes
    that kind's rooms, holds and attributes (V3) or hosts and attributes (V4), at
    ``HOUSEHOLD_WEIGHT``. Things that sit on, in or under a V3 kind may sit so at its household
    likes too, and people may take their poses there. ``synonyms`` adds nouns to lexicon kinds.
    """
    w0 = "household"
    _check_keys(w0, doc, {"kinds"}, {"synonyms"})
    big, items = dict(lex.big), dict(lex.items)
    sources: dict[str, tuple[str, ...]] = {}
    for key, raw in (doc["kinds"] or {}).items():
        w = f"{w0}.kinds.{key}"
        _check_keys(w, raw, {"level", "like", "names", "sources"})
        srcs = tuple(raw["sources"] or ())
        if not srcs or any(s not in HOUSEHOLD_SOURCES for s in srcs):
            raise _fail(f"{w}.sources", f"{list(srcs)}: name one or more of {HOUSEHOLD_SOURCES}")
        if key in big or key in items:
            raise _fail(w, "key already names a lexicon kind")
        nouns, like = _nouns(f"{w}.names", raw["names"]), raw["like"]
        if raw["level"] == 3:
            if like not in lex.big:
                raise _fail(f"{w}.like", f"{like!r} is no big (V3) kind of the lexicon")
            base = lex.big[like]
            big[key] = BigKind(key, nouns, dict(base.rooms), base.attributes, base.holds, (), 1, False,
                               like=like, weight=HOUSEHOLD_WEIGHT)
        elif raw["level"] == 4:
            if like not in lex.items:
                raise _fail(f"{w}.like", f"{like!r} is no item (V4) kind of the lexicon")
            base = lex.items[like]
            items[key] = ItemKind(key, nouns, dict(base.hosts), base.attributes, min(base.max, 2),
                                  base.holdable, like=like, weight=HOUSEHOLD_WEIGHT)
        else:
            raise _fail(f"{w}.level", f"{raw['level']!r}: a household kind is level 3 or 4")
        sources[key] = srcs
    # What can stand at a V3 kind can stand at the household kinds placed like it.
    clones: dict[str, list[str]] = {}
    for key, kind in big.items():
        if kind.like:
            clones.setdefault(kind.like, []).append(key)
    for key, item in list(items.items()):
        extra = {c: rels for host, rels in item.hosts.items() for c in clones.get(host, ())}
        if extra:
            items[key] = replace(item, hosts={**item.hosts, **extra})
    beings = {key: replace(b, poses={pose: hosts + tuple(c for h in hosts for c in clones.get(h, ()))
                                     for pose, hosts in b.poses.items()})
              for key, b in lex.beings.items()}
    sections = {"parts": dict(lex.parts), "big": big, "items": items}
    for key, raw in (doc.get("synonyms") or {}).items():
        w = f"{w0}.synonyms.{key}"
        section = next((s for s in sections if key in sections[s] and not getattr(sections[s][key], "like", None)), None)
        if section is None:
            raise _fail(w, "not a part, big or item kind of lexicon.yaml")
        kind = sections[section][key]
        sections[section][key] = replace(kind, nouns=kind.nouns + _nouns(w, raw))
    out = replace(lex, parts=sections["parts"], big=sections["big"], items=sections["items"], beings=beings,
                  sources=sources)
    _check_nouns_unique(out, where="household: ")
    return out


def _read_yaml(path: str | Path) -> dict:
    with open(path, encoding="utf-8") as f:
        try:
            return yaml.load(f, Loader=StrictLoader)  # noqa: S506 - a SafeLoader subclass
        except yaml.YAMLError as e:
            raise LexiconError(f"{Path(path).name}: {e}") from None


@functools.lru_cache(maxsize=4)
def load_lexicon(path: str | Path = LEXICON_PATH, household: str | Path | None = HOUSEHOLD_PATH) -> Lexicon:
    """The lexicon of ``path``, with the household vocabulary of ``household`` (None: without)."""
    lex = parse_lexicon(_read_yaml(path))
    return lex if household is None else add_household(lex, _read_yaml(household))
