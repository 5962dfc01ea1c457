"""The lexicon: what can be in a home and what users call it.

The data lives in ``lexicon.yaml`` next to this file (data, not logic); this module gives it
types and checks it once at load. Every other part of the generator reads the lexicon through
:func:`load_lexicon`, so a typo in the YAML fails at start-up with the key that is wrong,
never halfway through writing a dataset.

Nouns are written ``singular/plural`` (``shelf/shelves``); a noun that exists only in the
plural (``stairs``, ``scissors``) is written once and has ``singular == plural``. The first noun
of a kind is its canonical name, the one the home file stores; the others are synonyms that
users say (``couch`` for ``sofa``) and that a pattern keeps as said (PATTERNS.md rule 4).
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field, replace
from pathlib import Path

import yaml

from ecqa.config import StrictLoader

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
PERCEPTION_CLASSES = ("remote", "close")


class LexiconError(ValueError):
    """The lexicon file breaks its schema; the message names the key."""


@dataclass(frozen=True)
class Noun:
    singular: str
    plural: str

    @property
    def plural_only(self) -> bool:
        return self.singular == self.plural


@dataclass(frozen=True)
class Floor:
    key: str
    nouns: tuple[Noun, ...]


@dataclass(frozen=True)
class Room:
    key: str
    nouns: tuple[Noun, ...]
    floors: tuple[str, ...]  # floor keys where this room may be
    weight: float  # relative chance of being picked when a home is furnished
    max: int  # most rooms of this type in one home


@dataclass(frozen=True)
class Part:
    """A V3 part of a big object: a knob, a drawer, a shelf of a bookcase."""

    key: str
    nouns: tuple[Noun, ...]
    attributes: dict[str, tuple[str, ...]]
    holds: tuple[str, ...] = ()  # how small objects sit at it: "in" a drawer, "on" a shelf or a step
    count: tuple[int, int] = (1, 1)  # how many of it one whole has (drawers, shelves, steps)
    # Several of it stand one above another, told apart by their place: "the top drawer", "the
    # third step". Counted from the top ("down": drawers, shelves) or from the bottom ("up": steps).
    stack: str | None = None


@dataclass(frozen=True)
class BigKind:
    """A V3 kind: furniture, fixtures, large appliances, structure."""

    key: str
    nouns: tuple[Noun, ...]
    rooms: dict[str, float]  # room key -> plausibility weight
    attributes: dict[str, tuple[str, ...]]
    holds: tuple[str, ...]  # relations small objects may have to it ("on", "in", "under")
    parts: tuple[str, ...] = ()  # Part keys
    max: int = 1  # most of this kind in one room
    structural: bool = False  # wall, floor, ceiling, window, door: in every room that lists it
    like: str | None = None  # household kinds: the lexicon kind it is placed like
    weight: float = 1.0  # how often it is picked, relative to its rooms' weights


@dataclass(frozen=True)
class ItemKind:
    """A V4 kind: a small, movable thing."""

    key: str
    nouns: tuple[Noun, ...]
    hosts: dict[str, tuple[str, ...]]  # BigKind key -> relations it may have to that host
    attributes: dict[str, tuple[str, ...]]
    max: int = 2  # most of this kind at one host
    holdable: bool = False  # may be held by a person ("the phone held by the person")
    like: str | None = None  # household kinds: the lexicon kind it is placed like
    weight: float = 1.0  # how often it is picked among the kinds a host can hold


@dataclass(frozen=True)
class BeingKind:
    """A V4 living being: a person or a pet."""

    key: str
    nouns: tuple[Noun, ...]
    is_person: bool
    poses: dict[str, tuple[str, ...]]  # pose -> BigKind keys it can take that pose on ("" = room floor)
    attributes: dict[str, tuple[str, ...]]


# The level of each section's kinds (PATTERNS.md: V1 storeys, V2 rooms, V3 big objects and their
# parts, V4 small objects and living beings); ecqa.datagen.homes places every node so.
SECTION_LEVELS = {"floors": 1, "rooms": 2, "parts": 3, "big": 3, "items": 4, "beings": 4}
# the attributes a yes/no question tests by saying a value ("is the mug red", "is the rug
# woollen"), not by naming them; a text ("is the label 'jam'") or a brand is asked by name
TESTED_BY_VALUE = ("state", "color", "pattern", "material", "shape", "size", "texture")


@dataclass(frozen=True)
class Lexicon:
    floors: dict[str, Floor]
    rooms: dict[str, Room]
    parts: dict[str, Part]
    big: dict[str, BigKind]
    items: dict[str, ItemKind]
    beings: dict[str, BeingKind]
    perception: dict[str, str]  # attribute -> "remote" | "close"
    perception_objects: tuple[str, ...]  # extra object names for the perception task
    relation_words: dict[str, str]  # what users say -> the pattern's relation
    values: dict[str, tuple[str, ...]] = field(default_factory=dict)  # named value pools
    sources: dict[str, tuple[str, ...]] = field(default_factory=dict)  # household kind -> category lists
    spellings: dict[str, str] = field(default_factory=dict)  # American -> British form of a word

    def kind_of(self, noun: str) -> tuple[str, str] | None:
        """(section, key) of the kind a surface noun (singular or plural) names."""
        return self._noun_index.get(noun)

    def is_being(self, noun: str) -> bool:
        """Whether a surface noun names a person or a pet (a kind of ``beings``)."""
        kind = self._noun_index.get(noun)
        return kind is not None and kind[0] == "beings"

    def names_a_part(self, noun: str) -> bool:
        """Whether a surface noun names a part kind (knob, handle, drawer)."""
        kind = self._noun_index.get(noun)
        return kind is not None and kind[0] == "parts"

    @functools.cached_property
    def hosting_kinds(self) -> frozenset[str]:
        """Big-object kinds that can hold small things or seat a person or pet: where the
        planner searches for a thing the map does not hold."""
        seats = {k for b in self.beings.values() for hosts in b.poses.values() for k in hosts if k}
        return frozenset({k for k, b in self.big.items() if b.holds} | seats)

    def likely_hosts(self, noun: str) -> frozenset[str]:
        """Big-object kinds where a thing a surface noun names is usually found (an item's
        hosts, a person's or pet's seats): the commonsense prior an LLM brings to a search.
        Empty for a noun the lexicon lacks or a kind that is not found on things."""
        kind = self._noun_index.get(noun)
        if kind is None:
            return frozenset()
        section, key = kind
        if section == "items":
            return frozenset(self.items[key].hosts)
        if section == "beings":
            return frozenset(k for hosts in self.beings[key].poses.values() for k in hosts if k)
        return frozenset()

    def worn(self, clothing: str) -> tuple[str, str] | None:
        """What a person's clothing value says they wear: its colour and the item kind of the
        garment, the longest known tail of its words ("black leather jacket" -> ("black",
        "jacket")); None when it starts with no colour or names no garment the lexicon knows.
        The generator asks of it ("what colour jacket is he wearing?"), the planner reads it."""
        color = next((c for c in sorted(self.values.get("colors", ()), key=len, reverse=True)
                      if clothing.startswith(c + " ")), None)
        words = clothing[len(color) + 1:].split() if color else []
        for i in range(len(words)):
            hit = self.kind_of(" ".join(words[i:]))
            if hit is not None and hit[0] == "items":
                return color, hit[1]
        return None

    def level_of(self, noun: str) -> int | None:
        """The scene-graph level (1-4) of what a surface noun names, None for a noun the lexicon
        lacks. One noun names one kind (see lexicon.yaml), or a part and a big kind, both V3, so
        it has one level."""
        kind = self._noun_index.get(noun)
        return None if kind is None else SECTION_LEVELS[kind[0]]

    def places_in(self, text: str) -> dict[str, int]:
        """The storeys and rooms lowercase ``text`` names (a question as the model reads it,
        ``ecqa.prompts.normalize_question``), as whole words or with "'s": each one's singular ->
        its level (1 or 2), in the order named. The longest name wins where names overlap
        ("guest room", not "room")."""
        return {self._place_singular[m["name"]]: SECTION_LEVELS[self._noun_index[m["name"]][0]]
                for m in self._place_re.finditer(text)}

    def attribute_values(self, attribute: str) -> frozenset[str]:
        """The values the lexicon's kinds have for ``attribute`` (as a pattern names it: "color"
        or the question's "colour"), in American and British spelling; for "state" the poses of
        people and pets too ("asleep", "sitting"). Empty for an attribute no kind has."""
        return self._attribute_values.get(attribute, frozenset())

    def attribute_of_value(self, value: str) -> str | None:
        """The attribute a yes/no question that ends with ``value`` tests (PATTERNS.md rule 6:
        "Is the door open?" -> ``A state``, "Is the mug red?" -> ``A color``): the one of
        ``TESTED_BY_VALUE`` the lexicon's kinds have ``value`` for, as a pattern names it. None for
        a value of none of them or of several ("gold": a color and a material)."""
        return self._attribute_of_value.get(value)

    @functools.cached_property
    def tested_values(self) -> frozenset[str]:
        """Every value of the attributes of ``TESTED_BY_VALUE`` ("light blue", "oak", "open")."""
        return frozenset().union(*(self.attribute_values(a) for a in TESTED_BY_VALUE))

    @functools.cached_property
    def _attribute_of_value(self) -> dict[str, str]:
        of: dict[str, set[str]] = {}
        for attribute in TESTED_BY_VALUE:
            for value in self.attribute_values(attribute):
                of.setdefault(value, set()).add(attribute)
        return {value: attributes.pop() for value, attributes in of.items() if len(attributes) == 1}

    @functools.cached_property
    def attribute_spellings(self) -> dict[str, frozenset[str]]:
        """Each attribute the perception table names, in American and British spelling
        ("color", "colour") -> both spellings."""
        out: dict[str, set[str]] = {}
        for a in self.perception:  # the table may hold both spellings ("color", "colour")
            both = {a, " ".join(self.spellings.get(w, w) for w in a.split())}
            for said in both:
                out.setdefault(said, set()).update(both)
        return {said: frozenset(both) for said, both in out.items()}

    def singular_of(self, name: str) -> str | None:
        """The singular of a name the lexicon knows as a plural ("coffee tables" -> "coffee
        table"), or of a name whose last word it knows as one ("coat hangers" -> "coat hanger");
        None for a singular, a noun that exists only in the plural ("glasses", "clothes"), a word
        that is also a singular ("glasses" of "wine glasses" is not made "glass" on its own), and a
        name made with "of" ("pair of shoes" names one thing, PATTERNS.md rule 4)."""
        if name in self._singulars or " of " in f" {name} ":
            return None
        if name in self._plurals:
            return self._plurals[name]
        *head, last = name.split()
        return " ".join([*head, self._plurals[last]]) if head and last in self._plurals else None

    @functools.cached_property
    def _singulars(self) -> frozenset[str]:
        return frozenset(noun.singular for section in SECTION_LEVELS for kind in getattr(self, section).values()
                         for noun in kind.nouns)

    @functools.cached_property
    def _plurals(self) -> dict[str, str]:
        """plural -> singular, for the nouns and the last words of nouns, but no word a noun says
        in the singular ("glasses": a plural-only noun and the plural of "glass")."""
        nouns = [noun for section in SECTION_LEVELS for kind in getattr(self, section).values() for noun in kind.nouns]
        # the last word of a name made with "of" is not its head ("drawers" of "chest of drawers"),
        # nor is that of a plural-only name a singular ("lights" of "fairy lights")
        said_singular = self._singulars | {n.singular.split()[-1] for n in nouns
                                           if " of " not in n.singular and not n.plural_only}
        out: dict[str, str] = {}
        for noun in nouns:
            for plural, singular in ((noun.plural, noun.singular), (noun.plural.split()[-1], noun.singular.split()[-1])):
                if plural != singular and plural not in said_singular:
                    out.setdefault(plural, singular)
        return out

    @functools.cached_property
    def _attribute_values(self) -> dict[str, frozenset[str]]:
        pools: dict[str, set[str]] = {}
        for section in ("big", "parts", "items", "beings"):
            for kind in getattr(self, section).values():
                for attribute, pool in kind.attributes.items():
                    pools.setdefault(attribute, set()).update(pool)
                pools.setdefault("state", set()).update(getattr(kind, "poses", ()))
        for pool in pools.values():
            pool |= {" ".join(self.spellings.get(w, w) for w in v.split()) for v in pool}
        out = {attribute: frozenset(pool) for attribute, pool in pools.items()}
        out.update({self.spellings[a]: out[a] for a in list(out) if a in self.spellings})
        return out

    @functools.cached_property
    def _place_singular(self) -> dict[str, str]:
        return {form: noun.singular for section in ("floors", "rooms") for kind in getattr(self, section).values()
                for noun in kind.nouns for form in (noun.singular, noun.plural)}

    @functools.cached_property
    def _place_re(self) -> re.Pattern:
        # the longest first: an alternation takes the first that matches
        names = sorted(self._place_singular, key=len, reverse=True)
        return re.compile(r"(?<![\w'-])(?P<name>" + "|".join(map(re.escape, names)) + r")(?=(?:'s)?(?![\w'-]))")

    @functools.cached_property
    def _noun_index(self) -> dict[str, tuple[str, str]]:
        index: dict[str, tuple[str, str]] = {}
        # big before parts: "shelf" names the big kind (a shelf on a wall) and a bookcase's part
        for section in ("floors", "rooms", "big", "parts", "items", "beings"):
            for key, kind in getattr(self, section).items():
                for noun in kind.nouns:
                    index.setdefault(noun.singular, (section, key))
                    index.setdefault(noun.plural, (section, key))
        return index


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

    relation_words = {str(k): str(v) for k, v in doc["relation_words"].items()}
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
