"""The lexicon's types: the kinds of things a home holds (storeys, rooms, big objects and their
parts, small objects, people and pets), their nouns and attributes, and :class:`Lexicon`, what
the rest of the package asks of them (a noun's kind and level, the places a text names, the
values of an attribute). Loading and checking the YAML is ``ecqa.lexicon.load``'s job.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field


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
