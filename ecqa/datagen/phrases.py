"""How a home's things are said: a :class:`Mention` of a node (its name as said, its qualifiers,
the context it is placed in) and the :class:`Writer` that renders it as a noun phrase (floor,
room, big object, holder; room words as modifiers, plurals, synonyms said as they are), the gold
pattern built from the same choices, never parsed back from the text (PATTERNS.md rule 4: a
synonym stays as said)."""

from __future__ import annotations

import random
from dataclasses import dataclass, field

from ecqa.datagen.homes import Home, HomeNode
from ecqa.home import PLACE_ATTRIBUTES
from ecqa.lexicon import Lexicon, Noun
from ecqa.lexicon.function_words import load_function_words
from ecqa.pattern import Node, Pattern

# Attributes whose values read as a qualifier, and where the value stands in the phrase.
QUALIFIER_BEFORE = ("color", "size", "material")  # "the red book", "the leather sofa"
QUALIFIER_STATES_BEFORE = ("empty", "full", "clean", "dirty", "made", "unmade", "closed")
QUALIFIER_STATES_AFTER = ("open", "asleep", "awake")  # "the book open on the table"
# States said only in a clause after the noun: "the lamp that's on" (a bare "the lamp on" would
# read as a relation).
QUALIFIER_STATES_CLAUSE = ("on", "off", "running", "lit", "unlit", "locked", "unlocked", "folded", "unfolded")
CLAUSES = ("that's", "that is", "which is")  # "the book that's open"
POSE_CLAUSES = ("who is", "who's", "that is")  # "the man who's sitting" (never "the man who sitting")
FLOOR_ADVERBS = load_function_words().bare_storeys  # said without a preposition
# Parts a home holds one node for but people name in the plural: "the table with the curved legs"
SAID_PLURAL_PARTS = ("leg", "armrest", "wheel", "burner")
HANGING_HOSTS = ("wall", "door", "whiteboard", "bulletin board", "coat rack", "towel rack", "clothes rack")
NOT_COUNTED = ("floor", "ceiling", "wall")  # "how many floors are in the study" asks nothing
# How often a room directly holding a big thing is said as its modifier ("the kitchen counter",
# "the bottle in the bathroom cabinet"): 18 of the 270 human_dev questions do it (6.7%).
ROOM_MODIFIER = 0.3


# a part's ordinal said without the homes' rank (top, bottom, first, second, third, middle: the
# order the generator picks from, which the data depends on)
_POSITIONS = load_function_words().positions
PART_ORDINALS = (_POSITIONS[0], _POSITIONS[2], *load_function_words().ordinals[:3], _POSITIONS[1])


@dataclass
class Mention:
    """A node as the question names it: the word said, and the qualifiers that single it out."""

    node: HomeNode
    noun: Noun
    quals: list[tuple[str, str]] = field(default_factory=list)  # (attribute, value), question order
    plural: bool = False
    via: str | None = None  # located by the mention before it through a spatial relation ("by the desk")

    @property
    def mass(self) -> bool:
        """One form and no plural "s" ("bread", "toilet paper"): not counted, takes "is"."""
        return self.noun.plural_only and not self.noun.plural.endswith("s")

    @property
    def word(self) -> str:
        return self.noun.plural if (self.plural or self.noun.plural_only) else self.noun.singular

    def step(self) -> Node:
        # Rule 4: names are singular; rule 5: qualifiers in the question's order.
        return Node(self.node.level, self.noun.singular, tuple(v for _, v in self.quals))

    @property
    def grammatical_plural(self) -> bool:
        return (self.plural or self.noun.plural_only) and not self.mass


class Writer:
    """Shared tools of the families: noun choice, uniqueness, phrases, answers."""

    def __init__(self, lex: Lexicon, home: Home, rng: random.Random, heldout_nouns: frozenset[str],
                 vocab: str):
        assert vocab in ("seen", "heldout")
        self.lex, self.home, self.rng = lex, home, rng
        self.heldout_nouns, self.vocab = heldout_nouns, vocab
        self.used_heldout = False

    # -- nouns ----------------------------------------------------------------------------
    def kind(self, node: HomeNode):
        section = {1: "floors", 2: "rooms"}.get(node.level)
        if section is None:
            section = next(s for s in ("big", "parts", "items", "beings") if node.kind in getattr(self.lex, s))
        return getattr(self.lex, section)[node.kind]

    def kind_nouns(self, node: HomeNode) -> tuple[Noun, ...]:
        return self.kind(node).nouns

    def kind_attributes(self, node: HomeNode) -> dict[str, tuple[str, ...]]:
        return getattr(self.kind(node), "attributes", {})

    def mention(self, node: HomeNode, main: bool = False) -> Mention | None:
        nouns = self.kind_nouns(node)
        if node.level == 1 and any(f.kind == "basement" for f in self.home.of_level(1)):
            nouns = tuple(n for n in nouns if n.singular not in ("downstairs", "upstairs"))
        seen = [n for n in nouns if n.singular not in self.heldout_nouns]
        held = [n for n in nouns if n.singular in self.heldout_nouns]
        if self.vocab == "heldout" and main:
            if not held:
                return None
            self.used_heldout = True
            return Mention(node, self.rng.choice(held))
        if not seen:
            if self.vocab != "heldout" or not held:
                return None
            self.used_heldout = True
            return Mention(node, self.rng.choice(held))
        # The canonical noun half the time, a synonym otherwise: users say both.
        noun = seen[0] if self.rng.random() < 0.5 else self.rng.choice(seen)
        return Mention(node, noun)

    # -- which nodes a description picks out ----------------------------------------------
    def candidates(self, chain: list[Mention], kind: str, level: int, quals: list[tuple[str, str]]) -> list[HomeNode]:
        out = []
        for n in self.home.nodes.values():
            if n.kind != kind or n.level != level:
                continue
            ancestors = {a.id for a in self.home.ancestors(n)}
            if any(m.node.id not in ancestors for m in chain):
                continue
            if any(v not in n.attributes.values() for a, v in quals if a not in ("side", "ordinal", "with")):
                continue  # the question says the value only: "brass" may be a color or a material
            out.append(n)
        return out

    def single_out(self, chain: list[Mention], m: Mention, avoid: tuple[str, ...] = (), extra: float = 0.15) -> bool:
        """Add qualifiers to ``m`` until the chain picks out its node alone; False if it cannot."""
        node = m.node
        if "rank" in node.attributes and len(self.candidates(chain, node.kind, node.level, m.quals)) > 1:
            # one of a whole's drawers, shelves or steps: its place says which (rule 5), "the
            # top drawer", "the second shelf", "the bottom step"
            if "position" in node.attributes and self.rng.random() < 0.6:
                m.quals.append(("position", node.attributes["position"]))
            else:
                m.quals.append(("rank", node.attributes["rank"]))
        elif node.level == 3 and self.rng.random() < 0.7 and self._side(chain, m):
            return True
        options = [a for a in (*QUALIFIER_BEFORE, "state", "pose", "clothing")
                   if a in node.attributes and a not in avoid and self.qualifier_ok(a, node.attributes[a])]
        self.rng.shuffle(options)
        if options and self.rng.random() < extra:
            m.quals.append((options[0], node.attributes[options[0]]))
        for attr in options:
            if len(self.candidates(chain, node.kind, node.level, m.quals)) == 1:
                break
            if node.attributes[attr] not in [v for _, v in m.quals]:
                m.quals.append((attr, node.attributes[attr]))
        if len(self.candidates(chain, node.kind, node.level, m.quals)) != 1 and not self._side(chain, m):
            return False
        if node.relation == "part of" and "rank" not in node.attributes and self.rng.random() < 0.2:
            # "the top drawer of the dresser", "the third step": an ordinal of a part (rule 5)
            m.quals.insert(0, ("ordinal", self.rng.choice(PART_ORDINALS)))
        # Keep the question's order: adjectives first, then what stands after the noun.
        m.quals.sort(key=lambda q: 0 if self._before(q) else 1)
        return True

    def _side(self, chain: list[Mention], m: Mention) -> bool:
        """Two alike side by side: "the chair on the left", when the home says which is left of
        which (PATTERNS.md rule 5: a side is a qualifier)."""
        cands = self.candidates(chain, m.node.kind, m.node.level, m.quals)
        if len(cands) != 2 or m.node.level != 3:
            return False
        other = next(c for c in cands if c.id != m.node.id)
        for side, ordinal in (("left", "first"), ("right", "second")):
            if (m.node.id, f"{side} of", other.id) in self.home.relations:
                # our reading of an ordinal among alike: counted from the left ("the second chair")
                if self.rng.random() < 0.3:
                    m.quals.insert(0, ("ordinal", ordinal))  # first of the adjectives: "the second red chair"
                else:
                    m.quals.append(("side", side))
                return True
        return False

    @staticmethod
    def qualifier_ok(attr: str, value: str) -> bool:
        if attr == "state":
            return value in (*QUALIFIER_STATES_BEFORE, *QUALIFIER_STATES_AFTER, *QUALIFIER_STATES_CLAUSE)
        return True

    def locate_by(self, chain: list[Mention], m: Mention, rate: float) -> list[Mention]:
        """Sometimes locate a big object by a neighbour it stands beside: "the armchair in front
        of the bookcase" -> ``V3 bookcase > V3 armchair`` (rule 2: the same level may repeat; the
        neighbour is a node the question says). Returns the chain with the neighbour last."""
        if m.node.level != 3 or m.node.relation == "part of" or self.rng.random() >= rate:
            return chain
        said = {c.node.id for c in chain} | {m.node.id}
        near = [(r, self.home.nodes[o]) for s, r, o in self.home.relations
                if s == m.node.id and o not in said and r in ("next to", "in front of", "behind", "left of", "right of")]
        if not near:
            return chain
        rel, other = self.rng.choice(near)
        o = self.mention(other)
        if o is None or not self.single_out(chain, o, extra=0.0):
            return chain
        m.via = rel
        return [*chain, o]

    def add_with(self, chain: list[Mention], m: Mention, rate: float) -> None:
        """Sometimes single ``m`` out further by a thing it carries (PATTERNS.md rule 5): "the
        shelf with the plant" -> ``V3 shelf (plant)``, "the man with the umbrella" -> ``V4 man
        (umbrella)``. Only things on or in it (held, for a person or a pet), of a kind no other
        mention names, so that the chain stays a chain."""
        being = m.node.level == 4 and bool(self.lex.beings.get(m.node.kind))
        if not (m.node.level == 3 or being) or self.rng.random() >= rate * (3 if being else 1):
            return  # people are told apart by what they hold more often than shelves are
        kinds = {c.node.kind for c in chain} | {m.node.kind}
        holds = ("held by",) if being else ("on", "in")
        children = self.home.children(m.node.id)
        held = [c for c in children if c.relation in holds and c.kind not in kinds and c.level == 4]
        parts = [] if being else [c for c in children if c.relation == "part of"
                                  and c.kind not in kinds and c.kind in self.lex.parts]
        if parts and (not held or self.rng.random() < 0.5):
            self._with_part(m, self.rng.choice(parts), parts)
            return
        if not held:
            return
        child = self.rng.choice(held)
        noun = self.kind_nouns(child)[0]
        if noun.singular in self.heldout_nouns or noun.plural_only:
            return
        m.quals.append(("with", noun.singular))

    def _with_part(self, m: Mention, part: HomeNode, parts: list[HomeNode]) -> None:
        """A part said with its look: "the dresser with the brass knobs" -> ``V3 dresser (brass
        knobs)``, "the cabinet with the glass door" (rule 5: the words that single it out, as said).
        The look is one all its alike parts (of ``parts``, the whole's) share, so that the plural
        says the truth."""
        noun = self.kind_nouns(part)[0]
        if noun.singular in self.heldout_nouns or noun.plural_only:
            return
        alike = [c for c in parts if c.kind == part.kind]
        word = noun.plural if len(alike) > 1 or part.kind in SAID_PLURAL_PARTS else noun.singular
        looks = [part.attributes[a] for a in ("color", "material", "shape") if a in part.attributes
                 and all(c.attributes.get(a) == part.attributes[a] for c in alike)]
        if looks:  # a bare part says little ("the chair with the leg")
            m.quals.append(("with", f"{self.rng.choice(looks)} {word}"))

    @staticmethod
    def _before(q: tuple[str, str]) -> bool:
        attr, value = q
        return attr in (*QUALIFIER_BEFORE, "ordinal", *PLACE_ATTRIBUTES) or \
            (attr == "state" and value in QUALIFIER_STATES_BEFORE)

    # -- context chains -------------------------------------------------------------------
    def context(self, node: HomeNode, room: float, floor: float, host: float = 1.0) -> list[HomeNode] | None:
        """Coarser nodes to mention for ``node``, coarse to fine: floor?, room?, hosts..."""
        floor = max(floor, 0.18)  # people say the storey often ("the kids upstairs"), whatever else they say
        anc = self.home.ancestors(node)  # fine to coarse
        chain: list[HomeNode] = []
        # Direct hosts up to the room: a V4 on a V3 (or held by a V4), a part on its whole.
        hosts = []
        for a in anc:
            if a.level < 3:
                break
            hosts.append(a)
        if hosts and self.rng.random() < host:
            chain = list(reversed(hosts))
            # A part that holds things may stand without its whole (rule 7: a part follows the
            # whole when the whole is named): "the tin on the top shelf in the pantry".
            if len(chain) >= 2 and self.holds_things(chain[-1]) and self.rng.random() < 0.3:
                chain = chain[-1:]
        # A held item's holder, a part's whole must be said with it (no skipping within V3/V4),
        # but for a part that holds things: "what's in the top drawer in the study?".
        elif node.relation == "held by" or (node.relation == "part of" and not self.holds_things(node)):
            return None
        room_node = self.home.ancestor_at(node, 2)
        floor_node = self.home.ancestor_at(node, 1)
        say_room = room_node is not None and node.level > 2 and self.rng.random() < room
        # A room whose kind is also on another storey is told apart by its storey, as people do:
        # "the upstairs bathroom", "the bedroom downstairs" (without it the room is ambiguous).
        twin = say_room and any(r.kind == room_node.kind and self.home.ancestor_at(r, 1) is not floor_node
                                for r in self.home.of_level(2))
        pre = []
        if floor_node is not None and len(self.home.of_level(1)) > 1 and (twin or self.rng.random() < floor):
            pre.append(floor_node)
        if say_room:
            pre.append(room_node)
        return pre + chain

    def holds_things(self, node: HomeNode) -> bool:
        """A part that things are in or on: a drawer, a shelf of a bookcase, a step."""
        return node.relation == "part of" and bool(self.lex.parts[node.kind].holds)

    def mentions(self, nodes: list[HomeNode]) -> list[Mention] | None:
        out = []
        for n in nodes:
            m = self.mention(n)
            if m is None:
                return None
            if n.level > 2 and not self.single_out(out, m, extra=0.1):
                return None
            if n.level <= 2 and len(self.candidates(out, n.kind, n.level, [])) != 1:
                return None  # "the bedroom" in a home with two bedrooms says nothing
            out.append(m)
        return out

    # -- phrases --------------------------------------------------------------------------
    def relation_word(self, rel: str, host: HomeNode | None = None) -> str:
        """What users say for a pattern relation (PATTERNS.md rule 6 synonyms)."""
        words = [w for w, r in self.lex.relation_words.items() if r == rel] or [rel]
        if rel == "on" and (host is None or host.kind not in HANGING_HOSTS):
            words = ["on", "on top of"]  # nothing hangs from a table
        if rel in ("left of", "right of"):
            words = [w for w in words if w.startswith("to the")] or [f"to the {rel}"]
            return self.rng.choice(words)
        return rel if self.rng.random() < 0.6 else self.rng.choice(words)

    def clause(self, m: Mention) -> str:
        return self.rng.choice(("that are", "which are") if m.grammatical_plural else CLAUSES)

    def own_words(self, m: Mention, det: str = "the", modifier: str = "") -> str:
        """The mention's words: "the red book open", "the lamp that's on", "the shelf with the
        plant", "the man who's sitting"; ``modifier`` stands before the noun ("the upstairs bathroom")."""
        before = [v for a, v in m.quals if self._before((a, v))]
        after = []
        being = bool(self.lex.beings.get(m.node.kind))
        for a, v in m.quals:
            if self._before((a, v)):
                continue
            if a == "clothing":
                after.append(self.rng.choice(["in a", "in a", "in the", "wearing a"]) + f" {v}")
            elif a == "with":
                after.append(f"with the {v}")
            elif a == "side":
                if len(m.quals) == 1 and self.rng.random() < 0.5:
                    before.append(v)  # "the left nightstand"
                else:
                    after.append(self.rng.choice(["on the", "to the"]) + f" {v}")
            elif a == "state" and v in QUALIFIER_STATES_CLAUSE:
                after.append(f"{self.clause(m)} {v}")
            elif a == "pose" and being and not after and self.rng.random() < 0.25:
                after.append(f"{self.rng.choice(POSE_CLAUSES)} {v}")
            elif a == "state" and not after and self.rng.random() < 0.2:
                after.append(f"{self.clause(m)} {v}")
            else:
                after.append(v)
        words = [det] if det else []
        words += before + ([modifier] if modifier else []) + [m.word] + after
        return " ".join(words)

    def floor_phrase(self, m: Mention) -> str:
        if m.word in FLOOR_ADVERBS:
            return m.word
        return ("in the " if m.word in ("basement", "cellar") else "on the ") + m.word

    def np(self, chain: list[Mention], det: str = "the") -> str:
        """The noun phrase of the finest mention, followed by its context, fine to coarse.

        "the book open on the table in the living room upstairs"; a room directly holding a
        big object may also come first as a modifier: "the kitchen counter".
        """
        main = chain[-1]
        # A storey said as a modifier of the next mention: "the upstairs bathroom", "the
        # basement freezer" -> V1 upstairs > V2 bathroom (PATTERNS.md rule 4's room words, for floors).
        storey = None
        if (len(chain) >= 2 and chain[0].node.level == 1 and chain[0].word != "cellar" and chain[1].node.level in (2, 3)
                and not chain[1].quals and self.rng.random() < (0.6 if chain[1].node.level == 2 else 0.3)
                and self.lex.kind_of(f"{chain[0].word.split()[-1]} {chain[1].word.split()[0]}") is None):
            # (never where the storey's last word and the noun make another name: "the main
            # floor lamp" reads as a floor lamp)
            storey, chain = chain[0], chain[1:]
        if (len(chain) >= 2 and chain[-2].node.level == 2 and main.node.level == 3
                and main.node.parent == chain[-2].node.id and not main.quals and self.rng.random() < ROOM_MODIFIER):
            said_storey = storey if len(chain) == 2 else None
            text = _room_modified(det, said_storey, chain[-2], main)
            if said_storey is not None:
                storey = None
            rest = chain[:-2]
            finer = chain[-2]
        else:
            if storey is not None and len(chain) == 1:
                text = self.own_words(main, det, modifier=storey.word)
                storey = None
            else:
                text = self.own_words(main, det)
            rest = chain[:-1]
            finer = main
        clause = ""  # "the cup the boy on the sofa is holding": the holder's phrase, then the verb
        i = len(rest) - 1
        while i >= 0:
            c = rest[i]
            if c.node.level == 1:
                text += " " + self.floor_phrase(c)
                i -= 1
                finer = c
                continue
            modifier = storey.word if storey is not None and i == 0 else ""
            connector = self.connector(finer, c)
            if finer is main and main.node.relation == "held by" and self.rng.random() < 0.5:
                connector, clause = self.rng.choice([("", " is holding"), ("that", " is holding"),
                                                     ("", " has")])
            room = rest[i - 1] if i >= 1 else None
            if (room is not None and room.node.level == 2 and not room.quals and c.node.level == 3
                    and c.node.parent == room.node.id and not c.quals and not c.via and not modifier
                    and self.rng.random() < ROOM_MODIFIER):
                # The room word as a modifier of a big thing further up the chain too: "the
                # bottle in the bathroom cabinet", "the towels in the hall cupboard" (rule 4).
                said_storey = storey if i == 1 else None
                text += (" " + connector if connector else "") + " " + _room_modified("the", said_storey, room, c)
                if said_storey is not None:
                    storey = None
                i -= 2
            else:
                text += (" " + connector if connector else "") + " " + self.own_words(c, modifier=modifier)
                i -= 1
            finer = c
        return text + clause

    def connector(self, finer: Mention, coarser: Mention) -> str:
        if finer.via:
            return self.rng.choice(["by", "beside", "next to"]) if finer.via == "next to" else \
                self.relation_word(finer.via, coarser.node)
        rel = finer.node.relation if finer.node.parent == coarser.node.id else "in"
        if rel == "held by":
            return self.rng.choice(["held by", "in the hands of", "that is held by"])
        if rel == "part of":
            return self.rng.choice(["on", "of"])
        if finer.node.level == 4 and rel == "on" and self.lex.beings.get(finer.node.kind):
            return "on"
        if coarser.node.level == 2 and rel == "in" and self.rng.random() < 0.08:
            return self.rng.choice(["out in", "down in", "up in", "over in"])  # "the fridge out in the garage"
        return self.relation_word(rel, coarser.node) if rel in ("on", "in", "under") else rel

    # -- answers --------------------------------------------------------------------------
    def names(self, nodes: list[HomeNode]) -> str:
        names = sorted({n.name for n in nodes})
        return ", ".join(names) if names else "nothing"


def _room_modified(det: str, storey: Mention | None, room: Mention, thing: Mention) -> str:
    """A big thing with its room (and storey) said before it: "the upstairs bathroom cabinet"."""
    return " ".join(w for w in (det, storey.word if storey else "", room.word, thing.word) if w)


@dataclass
class Written:
    question: str
    pattern: Pattern
    answer: str
    template: str  # the template id, "family/index"
