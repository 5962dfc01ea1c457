"""Question families: programs that write a question, its gold pattern and its answer.

Each family picks what to ask about in a home, decides which context to mention (floor, room,
big object, holder, qualifiers; ``ecqa.datagen.phrases``), and renders the question from one of
its templates (its frames, data below). The gold pattern is built from the same choices, never
parsed back from the text, so it says exactly what the program meant. A template is held out
(``heldout``) when it may only be used for the ``test_unseen_phrasing`` split.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from ecqa.datagen.homes import HomeNode
from ecqa.datagen.phrases import FLOOR_ADVERBS, NOT_COUNTED, Mention, Writer, Written
from ecqa.lexicon.function_words import load_function_words
from ecqa.pattern import Attribute, Pattern, Query


@dataclass
class Family:
    """A question program. ``write(family, writer, phrasing)`` returns a question or None when
    this home offers nothing it can ask unambiguously; ``phrasing`` is "seen" or "heldout"
    (the templates kept for ``test_unseen_phrasing``)."""

    name: str
    group: str  # eqa, template, multi_step, small_object, people, floor
    write: Callable[[Family, Writer, str], Written | None]
    frames: tuple[int, int]  # how many seen / held-out phrasings the family has


def _be(m: Mention) -> str:
    return "are" if m.grammatical_plural else "is"


def _storey_last(q: str, storey: str, nouns: list[str]) -> str:
    """People say the storey last, after the verb: "What are the kids doing upstairs?". Only
    where the question ends with a thing it names (one of ``nouns``, or its plural) or with
    "doing": after "please" or a value ("Is the lamp red in color upstairs?") it reads badly."""
    if storey not in FLOOR_ADVERBS or len(re.findall(rf"\b{storey}\b", q)) != 1:
        return q
    body = re.sub(rf" {storey}\b", "", q)
    m = re.match(r"(.*?)([?.!]*)$", body)
    if not m.group(1) or body.endswith(storey):
        return q
    last = m.group(1).rsplit(" ", 1)[-1].lower()
    if last != "doing" and not any(last in (n, n + "s", n + "es") for n in (x.split()[-1] for x in nouns)):
        return q
    return f"{m.group(1)} {storey}{m.group(2)}"


def _fill(template: str, **slots: str) -> str:
    text = template.format(**slots)
    return text[0].upper() + text[1:]


ATTR_PHRASES: dict[str, list[str]] = {
    # Attribute-specific frames; {np} the thing, {be} is/are. The generic ones apply to all.
    "color": ["What color {be} {np}?", "Which color {be} {np}?", "What is the color of {np}?"],
    "material": ["What {be} {np} made of?", "What material {be} {np} made of?", "What material is used for {np}?"],
    "texture": ["What texture does {np} have?", "How does {np} feel?", "What does {np} feel like?"],
    "state": ["What state {be} {np} in?", "What is the state of {np}?"],
    "title": ["What is the title of {np}?", "Which title does {np} have?", "What title is on {np}?",
              "What is {np} called?"],
    "brand": ["What brand {be} {np}?", "Which brand made {np}?", "Who makes {np}?"],
    "label": ["What does the label of {np} say?", "What label does {np} have?", "What does the label on {np} say?",
              "What does the label say on {np}?"],
    "writing": ["What is written on {np}?", "What does {np} say?", "What does the writing on {np} say?",
                "What does it say on {np}?"],
    "time shown": ["What time does {np} show?", "What time is it on {np}?", "What time is shown on {np}?",
                   "What time does {np} say?"],
    "number shown": ["What number does {np} show?", "What number is shown on {np}?"],
    "contents": ["What are the contents of {np}?", "What does {np} contain?"],
    "pattern": ["What pattern does {np} have?", "What is the pattern on {np}?"],
    "activity": ["What is {np} doing?", "What activity is {np} doing?", "What are the activities of {np}?",
                 "What {be} {np} up to?"],
    "clothing": ["What is {np} wearing?", "What clothes is {np} wearing?", "What does {np} have on?"],
    "expression": ["What expression does {np} have?", "What is the facial expression of {np}?"],
    "size": ["How big {be} {np}?", "What size {be} {np}?"],
    "shape": ["What shape {be} {np}?", "What is the shape of {np}?"],
}
GENERIC_ATTR = ["What is the {attr} of {np}?", "Tell me the {attr} of {np}.", "Can you check the {attr} of {np}?",
                "Do you know the {attr} of {np}?", "I'd like to know the {attr} of {np}."]
HELDOUT_ATTR = ["Could you find out the {attr} of {np} for me?", "I wonder what the {attr} of {np} is.",
                "Any idea about the {attr} of {np}?"]
YESNO = {  # yes/no frames test one value: "Is the mug red?" -> A color
    "color": ["{Be} {np} {val}?", "{Be} {np} {val} in color?"],
    "state": ["{Be} {np} {val}?", "{Be} {np} {val} right now?", "Can you tell me whether {np} {be} {val}?"],
    "material": ["{Be} {np} made of {val}?"],
    "texture": ["Does {np} feel {val}?"],
    "expression": ["{Be} {np} {val}?"],
    "pattern": ["{Be} {np} {val}?"],  # "Is the duvet stripy?"
}
YESNO_HELDOUT = {"color": ["Would you say {np} {be} {val}?"], "state": ["Check if {np} {be} {val}, please."]}
# Yes/no the way people also ask it; each still tests the attribute (PATTERNS.md rule 6):
# "Is the oven on or off?", "Are any of the windows open?" -> A state, never A existence.
YESNO_ALTERNATIVE = ["{Be} {np} {val} or {val2}?", "{Np}: {val} or {val2}?", "Is it {val} or {val2}, {np}?"]
YESNO_QUANTIFIED = ["Are any of {np} {val}?", "Are all {np} {val}?", "Are all of {np} {val}?",
                    "Is any of {np} {val}?", "Are {np} all {val}?"]
# Telegraphic speech: "kettle colour?", "fridge open?" (the noun phrase without its article),
# and the topic said first: "the rug in the hall, what colour is it?".
TERSE_ATTR = ["{np} {attr}?", "{attr} of {np}?", "{np} - {attr}?", "{np}, {attr}?",
              "{tnp}, what {attr} is it?", "{tnp} - what's its {attr}?"]
TERSE_YESNO = ["{np} {val}?", "{np} {val}??"]
# The plural asked about: "What colors are the chairs in the kitchen?" -> V3 chair > A color.
PLURAL_ATTR = {"color": ["What {attrs} are {np}?", "Which {attrs} are {np}?"],
               "material": ["What are {np} made of?"], "size": ["How big are {np}?"],
               "state": ["What {attrs} are {np} in?"]}
TEXT_ATTRIBUTES = ("title", "brand", "label", "writing", "time shown", "number shown", "contents")
GENERIC_ADJECTIVES = ("shiny", "small", "big", "little", "round", "long", "weird", "square", "tall")
OWNERS = load_function_words().owners  # "my mug": the owner is no node (PATTERNS.md rule 4)


def attribute_family(name: str, group: str, attrs: tuple[str, ...], levels: tuple[int, ...],
                     room: float, floor: float, host: float, min_chain: int = 1, max_chain: int = 5,
                     beings: bool | None = None, yesno: float = 0.25) -> Family:
    """A family that asks one attribute of one node, with context mentioned by chance."""

    def write(fam: Family, w: Writer, split_kind: str) -> Written | None:
        nodes = [n for n in w.home.nodes.values() if n.level in levels and any(a in n.attributes for a in attrs)
                 and (beings is None or bool(w.lex.beings.get(n.kind)) == beings)]
        if not nodes:
            return None
        node = w.rng.choice(nodes)
        attr = w.rng.choice([a for a in attrs if a in node.attributes])
        ctx = w.context(node, room=room, floor=floor, host=host)
        if ctx is None or not (min_chain <= len(ctx) + 1 <= max_chain):
            return None
        if floor >= 1.0 and not any(c.level == 1 for c in ctx):
            return None  # a floor-level family must name the floor
        chain = w.mentions(ctx)
        main = w.mention(node, main=True)
        if chain is None or main is None or not w.single_out(chain, main, avoid=(attr,)):
            return None
        for m in (*chain, main):
            w.add_with([c for c in (*chain, main) if c is not m], m, 0.1)
        if not any(q[0] == "with" for q in main.quals):
            chain = w.locate_by(chain, main, 0.08)
        chain.append(main)
        held = split_kind == "heldout_phrasing"
        value = node.attributes[attr]
        values = w.kind_attributes(node).get(attr, (value,))
        asked_yesno = attr in YESNO and w.rng.random() < yesno
        if asked_yesno:
            pool = (YESNO_HELDOUT.get(attr, []) if held else YESNO[attr])
            if not pool:
                asked_yesno = False
        # The seen phrasings also take the ways people speak (the held-out split keeps its own
        # frames only): alternatives, quantified and plural questions, telegraphic speech, owners.
        style = "" if held else w.rng.choices(["", "alt", "all", "plural", "terse"], [0.72, 0.06, 0.06, 0.06, 0.1])[0]
        plural_ok = not main.noun.plural_only and not main.mass and not w.lex.beings.get(node.kind)
        if style == "alt" and (attr not in YESNO or len(set(values)) < 2):
            style = ""
        if style == "all" and (attr not in ("state", "color") or not plural_ok):
            style = ""
        if style == "plural" and (attr not in PLURAL_ATTR or not plural_ok):
            style = ""
        det = "the"
        if (node.level == 4 and not w.lex.beings.get(node.kind) and not main.quals and style in ("", "terse")
                and w.rng.random() < 0.15):
            det = w.rng.choice(OWNERS)  # "What colour is my mug?"
        if style in ("all", "plural"):
            main.plural = True
        if style == "alt":
            val2 = w.rng.choice([v for v in values if v != value])
            a, b = (value, val2) if w.rng.random() < 0.5 else (val2, value)
            i = w.rng.randrange(len(YESNO_ALTERNATIVE))
            np = w.np(chain, det=det)
            tid, answer = f"{fam.name}/alt{i}", value
            q = _fill(YESNO_ALTERNATIVE[i], np=np, Np=np[0].upper() + np[1:], be=_be(main),
                      Be=_be(main).capitalize(), val=a, val2=b)
        elif style == "all" or (style == "terse" and asked_yesno):
            frames = YESNO_QUANTIFIED if style == "all" else TERSE_YESNO
            val = value if w.rng.random() < 0.5 else w.rng.choice(values)
            i = w.rng.randrange(len(frames))
            tid, answer = f"{fam.name}/{'q' if style == 'all' else 'tyn'}{i}", "yes" if val == value else "no"
            q = _fill(frames[i], np=w.np(chain, det="the" if style == "all" else ""), val=val)
        elif style == "terse":
            i = w.rng.randrange(len(TERSE_ATTR))
            tid, answer = f"{fam.name}/terse{i}", value
            if "{tnp}" in TERSE_ATTR[i]:
                q = _fill(TERSE_ATTR[i], tnp=w.np(chain, det=det), attr=attr)
            else:
                q = _fill(TERSE_ATTR[i], np=w.np(chain, det="" if det == "the" else det), attr=attr)
        elif style == "plural":
            i = w.rng.randrange(len(PLURAL_ATTR[attr]))
            tid, answer = f"{fam.name}/pl{i}", value
            q = _fill(PLURAL_ATTR[attr][i], np=w.np(chain), attrs=attr + "s")
        elif asked_yesno:
            val = value if w.rng.random() < 0.5 else w.rng.choice(values)
            i = w.rng.randrange(len(pool))
            tpl, tid = pool[i], f"{fam.name}/yn{'h' if held else 't'}{i}"
            answer = "yes" if val == value else "no"
            q = _fill(tpl, np=w.np(chain, det=det), be=_be(main), Be=_be(main).capitalize(), val=val)
        else:
            frames = HELDOUT_ATTR if held else ATTR_PHRASES.get(attr, []) + GENERIC_ATTR
            i = w.rng.randrange(len(frames))
            tpl, tid = frames[i], f"{fam.name}/{'h' if held else 't'}{i}"
            answer = value
            q = _fill(tpl, np=w.np(chain, det=det), be=_be(main), attr=attr)
        if chain[0].node.level == 1 and w.rng.random() < 0.35:
            q = _storey_last(q, chain[0].word, [m.word for m in chain[1:]])
        perception = w.lex.perception[attr]
        return Written(q, Pattern(tuple(m.step() for m in chain), Attribute(attr, perception)), answer, tid)

    n_seen = len(GENERIC_ATTR) + min(len(ATTR_PHRASES.get(a, [])) for a in attrs)
    return Family(name, group, write, (n_seen, len(HELDOUT_ATTR)))


# What a person wears, asked as a thing of its own: "What colour jumper is the man by the door
# wearing?" -> ``V3 door > V4 man > V4 jumper > A colour`` (rule 2: V4 after V4, as a thing held).
# The garment is the item kind of the person's clothing value ("green sweater", Lexicon.worn),
# said with one of its nouns; its colour is the answer.
WORN_FRAMES = (["What {attr} {garment} {pbe} {np} wearing?", "What {attr} {gbe} the {garment} {np} {pbe} wearing?",
                "What {attr} {gbe} the {garment} on {np}?", "What {attr} {garment} does {np} have on?",
                "What {attr} {gbe} the {garment} {np} {has} on?", "What {attr} {gbe} {np}'s {garment}?",
                "{Np}'s {garment} - what {attr}?"],
               ["Tell me the {attr} of the {garment} {np} {pbe} wearing.", "Which {attr} {garment} {has} {np} got on?"])
# Said of no man or boy (their clothing values come from shared pools)
NOT_FOR_MEN = ("dress", "sundress", "blouse")


def worn_family(name: str, group: str) -> Family:
    """The colour of what a person wears: ``... > V4 person > V4 garment > A color``."""

    def write(fam: Family, w: Writer, split_kind: str) -> Written | None:
        people = [(n, found) for n in w.home.nodes.values() if w.lex.beings.get(n.kind)
                  and (found := w.lex.worn(n.attributes.get("clothing", ""))) is not None]
        if not people:
            return None
        node, (color, kind) = w.rng.choice(people)
        ctx = w.context(node, room=0.4, floor=0.0, host=0.6)
        if ctx is None:
            return None
        chain = w.mentions(ctx)
        main = w.mention(node, main=True)
        if chain is None or main is None or not w.single_out(chain, main, avoid=("clothing",)):
            return None  # (never "the man in the black shirt": the question would say its own answer)
        garment = w.mention(HomeNode("worn", 4, w.lex.items[kind].nouns[0].singular, kind, node.id, "worn by", {}))
        if garment is None or garment.noun.singular.startswith("pair of") or \
                (node.kind in ("man", "boy") and garment.noun.singular in NOT_FOR_MEN):
            return None
        chain.append(main)
        held = split_kind == "heldout_phrasing"
        frames = WORN_FRAMES[1 if held else 0]
        i = w.rng.randrange(len(frames))
        np = w.np(chain)
        if "'s" in frames[i] and (len(chain) > 1 or main.quals):
            return None  # "the man sitting on the sofa's jumper" reads badly
        q = _fill(frames[i], attr="color", garment=garment.word, np=np, Np=np[0].upper() + np[1:], pbe=_be(main),
                  gbe=_be(garment), has="have" if _be(main) == "are" else "has")
        steps = (*(m.step() for m in chain), garment.step())
        return Written(q, Pattern(steps, Attribute("color", w.lex.perception["color"])), color,
                       f"{fam.name}/{'h' if held else 't'}{i}")

    return Family(name, group, write, (len(WORN_FRAMES[0]), len(WORN_FRAMES[1])))


CARRIED_VERBS = ("leave", " go", "went")  # where frames for things that move: not for a sofa
LOCATION_FRAMES = {
    2: (["What room is {np} located in?", "What room is {np} in?", "In which room {be} {np}?",
         "Which room {be} {np} in?", "Where in the house {be} {np}?", "In what room can I find {np}?",
         "Which room has {np} in it?", "What room did I leave {np} in?"],
        ["{Np} {be} in which room?", "Tell me which room {np} {be} in.", "Do you know what room {np} {be} in?"]),
    3: (["Where {be} {np}?", "Where can I find {np}?", "Have you seen {np}?", "Where did I leave {np}?",
         "Where {be} {np} right now?", "Do you know where {np} {be}?", "I can't find {np}. Where {be} {be_it}?",
         "Have you seen {np} anywhere?", "I can't find {np}.", "Where'd {np} go?", "Where {np}?",
         "Seen {np}?", "Has anyone seen {np}?", "No idea where {np} {be}.", "Where on earth {be} {np}?"],
        ["Any idea where {np} went?", "Help me find {np}.", "Where might {np} be?"]),
    1: (["Which floor {be} {np} on?", "What floor {be} {np} on?", "On which floor {be} {np}?",
         "Is {np} upstairs or downstairs?", "What level of the house {be} {np} on?"],
        ["{Np} {be} on which floor?", "Tell me the floor where {np} {be}."]),
}


# "Is the hoover in the kitchen or the hall?" asks the room: the rooms offered are no nodes of the
# pattern (it says where to look, not where to go), so the pattern is ``V4 hoover > V2 ?``.
LOCATION_ALTERNATIVES = ["{Be} {np} in the {a} or the {b}?", "Did I leave {np} in the {a} or in the {b}?",
                         "{Np}: {a} or {b}?"]


def location_family(name: str, group: str, node_levels: tuple[int, ...], query_level: int | None = None,
                    beings: bool | None = None, room: float = 0.0, possessive: float = 0.0) -> Family:
    """Where is X: ``... > V? ?`` one level coarser (V3 for small things, V2 for big ones)."""

    def write(fam: Family, w: Writer, split_kind: str) -> Written | None:
        nodes = [n for n in w.home.nodes.values() if n.level in node_levels and n.relation != "part of"
                 and (beings is None or bool(w.lex.beings.get(n.kind)) == beings)]
        if not nodes:
            return None
        node = w.rng.choice(nodes)
        qlevel = query_level or (3 if node.level == 4 else 2)
        if query_level is None and node.level == 4 and split_kind != "heldout_phrasing" and w.rng.random() < 0.3:
            qlevel = 2  # "Which room is my gym bag in?" asks the room of a small thing: V2 ?
        if qlevel == 1 and len(w.home.of_level(1)) < 2:
            return None
        if qlevel >= node.level:
            return None
        ctx = w.context(node, room=room if qlevel < 2 or node.level == 4 and qlevel == 3 else 0.0, floor=0.0, host=0.0)
        if ctx is None:
            return None
        if qlevel <= 2:  # "which floor is the towel on" names no floor; "which room" no room
            ctx = [c for c in ctx if c.level < qlevel]
        chain = w.mentions(ctx)
        main = w.mention(node, main=True)
        if chain is None or main is None or not w.single_out(chain, main):
            return None
        if node.level == 4 and not main.quals and w.rng.random() < 0.3:
            main.plural = True  # "Where are the keys?" -> V4 key
        chain.append(main)
        answer_node = w.home.ancestor_at(node, qlevel)
        answer = answer_node.name if answer_node else "floor"  # on a room's floor: V3 floor (rule 7)
        det = w.rng.choice(("my", "my", *OWNERS)) if (node.level == 4 and not w.lex.beings.get(node.kind)
                                                    and not main.quals and w.rng.random() < possessive) else "the"
        held = split_kind == "heldout_phrasing"
        # "Where is the sofa?" asks the room of a big thing (PATTERNS.md rule 6): a V3 node is
        # asked with the where frames as often as with the what-room ones.
        where = qlevel == 2 and node.level == 3 and w.rng.random() < 0.5
        frames = LOCATION_FRAMES[3 if where else qlevel][1 if held else 0]
        i = w.rng.randrange(len(frames))
        if where:  # a sofa is not left anywhere, nor does it go: the frames of carried things are out
            i = w.rng.choice([k for k, f in enumerate(frames) if not any(v in f for v in CARRIED_VERBS)])
        be = _be(main)
        np = w.np(chain, det=det)
        tid = f"{fam.name}/{'h' if held else 't'}{'w' if where else ''}{i}"
        storey = next((m.node for m in chain if m.node.level == 1), None)  # offered rooms on the storey it names
        others = sorted({r.name for r in w.home.of_level(2)
                         if storey is None or w.home.ancestor_at(r, 1) is storey} - {answer})
        if qlevel == 2 and not held and others and w.rng.random() < 0.12:
            carried = node.level == 4 and not w.lex.beings.get(node.kind)  # "did I leave" the keys, not the sofa
            i = w.rng.randrange(len(LOCATION_ALTERNATIVES))
            if "leave" in LOCATION_ALTERNATIVES[i] and not carried:
                i = 0
            a, b = answer, w.rng.choice(others)
            a, b = (a, b) if w.rng.random() < 0.5 else (b, a)
            tid, frames = f"{fam.name}/altroom{i}", LOCATION_ALTERNATIVES
            q = _fill(frames[i], np=np, Np=np[0].upper() + np[1:], Be=be.capitalize(), a=a, b=b)
        else:
            q = _fill(frames[i], np=np, Np=np[0].upper() + np[1:], be=be, be_it="they" if be == "are" else "it")
        return Written(q, Pattern(tuple(m.step() for m in chain), Query(qlevel, None)), answer, tid)

    levels = {query_level} if query_level else {2} | ({3} if 4 in node_levels else set())
    if 2 in levels and 3 in node_levels:
        levels.add(3)  # the where frames, for big things
    return Family(name, group, write, tuple(sum(len(LOCATION_FRAMES[q][k]) for q in levels) for k in (0, 1)))


COUNT_FRAMES = (["How many {pl} are there {ctx}?", "How many {pl} are {ctx}?", "How many {pl} can you see {ctx}?",
                 "Count the {pl} {ctx}.", "What is the number of {pl} {ctx}?", "How many {pl} do we have {ctx}?",
                 "How many {pl} does {ctxnp} have?", "Are there more than two {pl} {ctx}?", "How many {pl} {ctx}?",
                 "Could you count the {pl} {ctx} for me?"],
                ["Tell me how many {pl} there are {ctx}.", "What's the count of {pl} {ctx}?",
                 "Number of {pl} {ctx}?"])
EXIST_FRAMES = (["Is there {ind} {ctx}?", "Are there any {pl} {ctx}?", "Do we have {ind} {ctx}?",
                 "Can you see {ind} {ctx}?", "Is there any {sg} {ctx}?", "Does {ctxnp} have {ind}?"],
                ["I wonder if there is {ind} {ctx}.", "Check whether there's {ind} {ctx}.",
                 "Any {pl} {ctx}?"])
# A yes/no question that tests only where a known thing is asks its existence there (PATTERNS.md
# rule 6): "Are my keys on the hall table?" -> ``V2 hall > V3 table > V4 key > A existence``. The
# thing is definite ({def}: "the mug", "my keys"), so a place must be said: never the whole home.
WHERE_TEST_FRAMES = (["{Be} {def} {ctx}?", "Did I leave {def} {ctx}?", "{Be} {def} still {ctx}?",
                      "Can you check if {def} {be} {ctx}?", "{Def} {ctx}?"],
                     ["I think {def} {be} {ctx}. {Be} {it} there?", "Is it true that {def} {be} {ctx}?"])
WHERE_TEST_RATE = 0.3  # of the existence questions over a place


# The whole home, as people say it when no room is meant; "" says nothing: "How many chairs do we have?"
WHOLE_HOME = {"existence": ("anywhere", "anywhere", "in the house", "at home", "anywhere in the house",
                            "in the flat", "around the house", "somewhere in the house"),
              "count": ("in the house", "at home", "in the whole house", "in total", "altogether", "in the flat",
                        "")}
NO_PLACE = ("in total", "altogether", "")  # not after "are": "How many chairs are altogether?"


def _indefinite(word: str) -> str:
    return ("an " if word[0] in "aeiou" else "a ") + word


def count_family(name: str, group: str, level: int, anchor_levels: tuple[int, ...], existence: bool = False,
                 beings: bool | None = None, whole: float = 0.0) -> Family:
    """How many / is there: ``context > Vk kind > A count|existence`` over one anchor, or, at rate
    ``whole``, over the whole home, which no node names: "Do we have an extension lead anywhere?"
    -> ``V4 extension lead > A existence`` (PATTERNS.md rule 3: no room said, no V2)."""

    def write(fam: Family, w: Writer, split_kind: str) -> Written | None:
        anchors = [n for n in w.home.nodes.values() if n.level in anchor_levels
                   and (n.relation != "part of" or (level == 4 and not beings and w.holds_things(n)))]
        if beings:  # people and pets sit on furniture, not on ceilings
            seats = {k for b in w.lex.beings.values() for hosts in b.poses.values() for k in hosts}
            anchors = [n for n in anchors if n.level < 3 or n.kind in seats]
        anchor = None  # None: the whole home
        if w.rng.random() >= whole:
            if not anchors:
                return None
            anchor = w.rng.choice(anchors)
            if anchor.level == 1 and len(w.home.of_level(1)) < 2:
                return None  # "how many beds are downstairs" in a one-storey home
        inside = [n for n in w.home.nodes.values() if n.level == level
                  and (anchor is None or anchor in w.home.ancestors(n))
                  and n.relation != "held by" and n.relation != "part of" and n.kind not in NOT_COUNTED
                  and (beings is None or bool(w.lex.beings.get(n.kind)) == beings)]
        # The asked kind: present (most often), or a plausible absent one for a "no".
        if existence and w.rng.random() < 0.4:
            if beings:
                kinds = dict(w.lex.beings)
            elif level == 4:
                kinds = {k: it for k, it in w.lex.items.items()
                         if anchor is None or anchor.kind in it.hosts or anchor.level < 3}
            else:
                kinds = {k: b for k, b in w.lex.big.items()
                         if (anchor is None or anchor.kind in b.rooms) and not b.structural}
            pool = [k for k in kinds if all(n.kind != k for n in inside)]
            if not pool:
                return None
            kind_key = w.rng.choice(pool)
            on_host = anchor is not None and anchor.level == 3
            rel = kinds[kind_key].hosts[anchor.kind][0] if level == 4 and on_host and not beings else "in"
            if beings and on_host:
                rel = "on"
            probe = HomeNode("probe", level, kinds[kind_key].nouns[0].singular, kind_key,
                             anchor.id if anchor else None, rel, {})
        else:
            if not inside:
                return None
            probe = w.rng.choice(inside)
        chain: list[Mention] | None = []  # the whole home: no node said
        if anchor is not None:
            ctx_nodes = w.context(anchor, room=0.6 if anchor.level > 2 else 0.0, floor=0.1) if anchor.level > 1 else []
            if ctx_nodes is None:
                return None
            chain = w.mentions([*ctx_nodes, anchor])
        main = w.mention(probe, main=True)
        if chain is None or main is None or main.mass:
            return None  # "how many bread"
        if probe.id != "probe" and w.rng.random() < 0.2 and "color" in probe.attributes:
            main.quals.append(("color", probe.attributes["color"]))  # "how many red cups"
        # "on the table" counts what is on it, not what is under it; what is on a cupboard's
        # shelves or in a dresser's drawers is in it (the question says "in" for those).
        said = probe.relation if anchor is not None and probe.parent == anchor.id else "in"
        matching = [n for n in inside if n.kind == probe.kind
                    and all(n.attributes.get(a) == v for a, v in main.quals)
                    and (anchor is None or anchor.level != 3 or (n.parent == anchor.id and n.relation == said)
                         or (said == "in" and n.parent != anchor.id and w.holds_things(w.home.nodes[n.parent])))]
        held = split_kind == "heldout_phrasing"
        frames = (EXIST_FRAMES if existence else COUNT_FRAMES)[1 if held else 0]
        being = bool(w.lex.beings.get(probe.kind))
        carried = level == 4 and not being  # "my keys", not "my sofa" or "my cat"
        big = w.lex.big.get(probe.kind)
        # "is the door in the den?" asks nothing a person would: no structure is where-tested
        definite = (existence and anchor is not None and not (big and big.structural)
                    and w.rng.random() < WHERE_TEST_RATE)
        if definite:
            frames = WHERE_TEST_FRAMES[1 if held else 0]
        i = w.rng.randrange(len(frames))
        if definite and "leave" in frames[i] and not carried:
            i = 0  # one leaves the keys somewhere, not the sofa or the cat
        if "{ctxnp}" in frames[i] and (anchor is None or anchor.level != 2 and (existence or anchor.level != 3)):
            return None  # "Does the kitchen have a kettle?", "How many drawers does the desk have?"
        if anchor is None:
            ctx = w.rng.choice(WHOLE_HOME["existence" if existence else "count"])
            if ctx in NO_PLACE and "are {ctx}" in frames[i]:
                ctx = "in the house"
        elif anchor.level == 1:
            ctx = w.floor_phrase(chain[-1])
        else:
            ctx = f"{w.relation_word(said, anchor)} {w.np(chain)}"
        pre = " ".join(v for _, v in main.quals)
        pl = (pre + " " if pre else "") + main.noun.plural
        sg = (pre + " " if pre else "") + main.noun.singular
        if definite:
            plural = main.noun.plural_only or (not main.quals and w.rng.random() < 0.3)  # "my keys"
            owners = ("my", "our") if "leave" in frames[i] else OWNERS  # not "did I leave your keys"
            owner = w.rng.choice(owners) if carried and w.rng.random() < 0.5 else "the"
            the = f"{owner} {pl if plural else sg}"
            be = "are" if plural else "is"
            q = _fill(frames[i], Be=be.capitalize(), be=be, it="they" if plural else "it", ctx=ctx,
                      **{"def": the, "Def": the[0].upper() + the[1:]})
        else:
            q = _fill(frames[i], pl=pl, sg=sg, ind=_indefinite(sg) if not main.noun.plural_only else f"any {pl}",
                      ctx=ctx, ctxnp=w.np(chain) if chain else "")
        q = re.sub(r" +([?.])", r"\1", re.sub(r"  +", " ", q))  # the whole home said by no word: "How many chairs do we have?"
        target = Attribute("existence" if existence else "count", w.lex.perception["existence" if existence else "count"])
        answer = ("yes" if matching else "no") if existence else str(len(matching))
        return Written(q, Pattern(tuple([*(m.step() for m in chain), main.step()]), target), answer,
                       f"{fam.name}/{'where' if definite else ''}{'h' if held else 't'}{i}")

    frames = EXIST_FRAMES if existence else COUNT_FRAMES
    extra = WHERE_TEST_FRAMES if existence else ((), ())
    return Family(name, group, write, (len(frames[0]) + len(extra[0]), len(frames[1]) + len(extra[1])))


RELATION_FRAMES = (["What is {relw} {np}?", "What's {relw} {np}?", "What can you see {relw} {np}?",
                    "Tell me what is {relw} {np}.", "What do we have {relw} {np}?", "Anything {relw} {np}?",
                    # A generic head says nothing of the thing (PATTERNS.md rule 6): still a query.
                    "What's the {adj}thing {relw} {np}?", "What is that {adj}object {relw} {np}?",
                    "What are the {adj}things {relw} {np}?", "Is there something {relw} {np}?",
                    "{Relw} {np}, what's there?", "What's sitting {relw} {np}?", "What item is placed {relw} {np}?",
                    "There's something {relw} {np}, what is it?", "What's all that {adj}stuff {relw} {np}?",
                    "What's hanging {relw} {np}?", "Something's {relw} {np}, what is it?"],
                   ["Is anything {relw} {np}? What is it?", "I'd like to know what's {relw} {np}.",
                    "Describe what is {relw} {np}.", "What kind of {adj}item is {relw} {np}?"])


def relation_family(name: str, group: str, anchor_levels: tuple[int, ...], min_chain: int = 1,
                    room: float = 0.7, host: float = 1.0) -> Family:
    """What is on / in / next to X: ``... > X > Vk ? (relation)``."""

    def write(fam: Family, w: Writer, split_kind: str) -> Written | None:
        anchors = [n for n in w.home.nodes.values() if n.level in anchor_levels and not w.lex.beings.get(n.kind)
                   and (n.relation != "part of" or w.holds_things(n))]
        if not anchors:
            return None
        # walls and floors are many and hold only "on": pick furniture more often
        anchor = w.rng.choices(anchors, [0.3 if (w.lex.big.get(n.kind) and w.lex.big[n.kind].structural) else 1.0
                                         for n in anchors])[0]
        part = anchor.relation == "part of"
        big = w.lex.big.get(anchor.kind) if not part else None
        holds = w.lex.parts[anchor.kind].holds if part else big.holds if big else ()
        rels = [r for r in ("on", "in", "under") if r in holds]
        # Only the spatial relations the homes record, so that every answer is real.
        # (no part: the homes relate no part to its neighbours)
        if anchor.level == 4:
            rels += ["next to", "near", "left of", "right of", "behind", "in front of"]
        elif big and not big.structural:  # the homes relate furniture, not walls and ceilings
            rels += ["next to", "left of", "right of", "near", "behind", "in front of", "above", "below"]
            if "under" not in rels:
                # "what's under the sofa?" is asked of any furniture; the homes put things only
                # under what holds them there, so for the rest the true answer is "nothing"
                rels.append("under")
        if not rels:
            return None
        rel = w.rng.choices(rels, [2.0 if r in ("on", "in", "under") else 1.0 for r in rels])[0]
        if rel in ("on", "in"):
            qlevel = 4
            found = [n for n in w.home.children(anchor.id) if n.relation == rel]
        else:
            qlevel = anchor.level  # next to / behind / under a V3 node: V3 ? (rel); around a V4 node: V4 ?
            spatial = "next to" if rel == "near" else rel
            found = [n for n in w.home.children(anchor.id) if n.relation == rel] + w.home.related(anchor.id, spatial)
        ctx = w.context(anchor, room=room, floor=0.1, host=host)
        if ctx is None or len(ctx) + 2 < min_chain:
            return None
        chain = w.mentions(ctx)
        main = w.mention(anchor, main=True)
        if chain is None or main is None or not w.single_out(chain, main):
            return None
        w.add_with(chain, main, 0.1)
        if not main.quals:
            chain = w.locate_by(chain, main, 0.06)
        chain.append(main)
        held = split_kind == "heldout_phrasing"
        frames = RELATION_FRAMES[1 if held else 0]
        i = w.rng.randrange(len(frames))
        relw = w.relation_word(rel, anchor)
        if relw in ("by",):
            relw = "next to"  # "what is by the bed" reads as an agent
        adj = w.rng.choice([*w.lex.values["colors"], *GENERIC_ADJECTIVES]) + " " if w.rng.random() < 0.5 else ""
        q = _fill(frames[i], relw=relw, Relw=relw[0].upper() + relw[1:], np=w.np(chain), adj=adj)
        return Written(q, Pattern(tuple(m.step() for m in chain), Query(qlevel, rel)), w.names(found),
                       f"{fam.name}/{'h' if held else 't'}{i}")

    return Family(name, group, write, (len(RELATION_FRAMES[0]), len(RELATION_FRAMES[1])))


def build_families() -> dict[str, Family]:
    """Every family by name. The groups follow the issue: EQA-v1, template-based, multi-step,
    small objects, people, floor level."""
    fams = [
        # EQA-v1 style: short questions about big objects.
        location_family("eqa_location", "eqa", (3,), 2),
        attribute_family("eqa_color", "eqa", ("color",), (3, 4), room=0.0, floor=0.0, host=0.0, max_chain=1,
                         beings=False, yesno=0.1),
        attribute_family("eqa_color_room", "eqa", ("color",), (3,), room=1.0, floor=0.0, host=0.0, min_chain=2,
                         max_chain=2, yesno=0.1),
        relation_family("eqa_preposition", "eqa", (3,), room=0.8),
        count_family("eqa_existence", "eqa", 3, (2,), existence=True, whole=0.2),
        count_family("eqa_count", "eqa", 3, (2,), whole=0.15),
        # Template-based: richer context, more attributes.
        location_family("tpl_location", "template", (3, 4), beings=False, room=0.3),
        count_family("tpl_quantity", "template", 4, (3,)),
        attribute_family("tpl_material", "template", ("material",), (3, 4), room=0.5, floor=0.0, host=0.5, beings=False),
        attribute_family("tpl_color", "template", ("color",), (3, 4), room=0.5, floor=0.0, host=0.6, beings=False),
        count_family("tpl_existence", "template", 4, (3,), existence=True),
        attribute_family("tpl_state", "template", ("state",), (3, 4), room=0.5, floor=0.0, host=0.6, beings=False,
                         yesno=0.5),
        attribute_family("tpl_texture", "template", ("texture", "pattern", "shape", "size"), (3, 4), room=0.5,
                         floor=0.0, host=0.5, beings=False),
        # What a label, a note, a clock or a book says, with the short context people give:
        # "What does the note on the fridge say?" (multi_step asks it only in chains of 3-5).
        attribute_family("tpl_text", "template", TEXT_ATTRIBUTES, (3, 4), room=0.4, floor=0.0, host=0.7,
                         beings=False),
        # Multi-step: chains of 3-5 nodes with qualifiers.
        attribute_family("multi_step", "multi_step", (*TEXT_ATTRIBUTES, "color", "state", "material"),
                         (3, 4), room=0.9, floor=0.3, host=1.0, min_chain=3, max_chain=5),
        relation_family("multi_relation", "multi_step", (4,), min_chain=3, room=1.0),
        # Small objects.
        count_family("small_number", "small_object", 4, (2, 3), whole=0.15),
        attribute_family("small_color", "small_object", ("color",), (4,), room=0.3, floor=0.0, host=0.7, beings=False),
        attribute_family("small_state", "small_object", ("state",), (4,), room=0.3, floor=0.0, host=0.7,
                         beings=False, yesno=0.5),
        location_family("small_location", "small_object", (4,), beings=False, possessive=0.5),
        # "What's next to the router?": a small thing's neighbours, said with little or no context
        # (multi_relation says the same with a room and a holder).
        relation_family("small_relation", "small_object", (4,), room=0.2, host=0.5),
        count_family("small_existence", "small_object", 4, (2, 3), existence=True, whole=0.25),
        # People and pets.
        attribute_family("person_state", "people", ("state",), (4,), room=0.4, floor=0.0, host=0.8, beings=True,
                         yesno=0.6),
        location_family("person_location", "people", (4,), beings=True),
        count_family("person_existence", "people", 4, (2, 3), existence=True, beings=True, whole=0.1),
        attribute_family("person_activity", "people", ("activity",), (4,), room=0.5, floor=0.0, host=0.8, beings=True),
        worn_family("person_worn", "people"),
        attribute_family("person_clothing", "people", ("clothing", "expression"), (4,), room=0.5, floor=0.0,
                         host=0.8, beings=True),
        # Floor level (V1).
        location_family("floor_location", "floor", (2, 3, 4), query_level=1),
        attribute_family("floor_attribute", "floor", ("color", "material", "state"), (3,), room=0.2, floor=1.0,
                         host=0.0, min_chain=2, beings=False),
        count_family("floor_count", "floor", 3, (1,)),
    ]
    return {f.name: f for f in fams}


FAMILIES = build_families()
