"""ecqa.readings.places: the readings of the places and levels a pattern names."""

from __future__ import annotations

from ecqa.readings import Redo, bind
from ecqa.readings.places import (
    misplaced_level,
    plural_name,
    unnamed_place,
)
from ecqa.readings.question import offered_places, question_places


def test_misplaced_level_finds_the_first_known_name_at_another_level():
    from ecqa.lexicon import load_lexicon

    level_of = load_lexicon().level_of
    assert level_of("speaker") == 4 and level_of("lamp") == 3 and level_of("basement") == 1 and level_of("zorp") is None
    text = "V2 hallway > V3 speaker (white) > A state"
    assert misplaced_level(text, level_of) == (text.index("V3") + 1, 4)
    text = " V1 top floor > V2 hallway > V3 stairs > V4 step > A color"  # leading space, as decoded
    assert misplaced_level(text, level_of) == (text.index("V4") + 1, 3)
    assert misplaced_level("V2 basement > V3 storage room > V3 ? (near)", level_of) == (1, 1)  # the first one only
    assert misplaced_level("V3 lamp (ceramic) > A color", level_of) is None  # every known name in place
    assert misplaced_level("V3 zorp > A color", level_of) is None  # a name the lexicon lacks: the model's call
    assert misplaced_level("V3 table > V3 kitchen > A color", level_of) is None  # V2 after V3 breaks rule 2
    assert misplaced_level("V3 lamp >", level_of) is None  # not a pattern


def test_unnamed_place_finds_a_storey_or_room_the_pattern_leaves_out():
    from ecqa.lexicon import load_lexicon

    places_in = load_lexicon().places_in
    places = question_places("are the kids awake yet upstairs", places_in)
    assert places == {"upstairs": 1}
    assert unnamed_place("V4 kid > A state", places) == (1, 1, "upstairs")
    assert unnamed_place(" V4 kid > A state", places) == (2, 1, "upstairs")  # leading space, as decoded
    assert unnamed_place("V1 upstairs > V4 kid > A state", places) is None
    assert unnamed_place("V1 second floor > V4 kid > A state", places) is None  # a V1 node: the model's reading of it
    # a room goes after the storeys, before the first finer node
    places = question_places("what colour are the knobs on the dresser in the guest room upstairs?", places_in)
    assert places == {"guest room": 2, "upstairs": 1}  # the longest name, not "room"
    assert question_places("how many towels are in the bathrooms", places_in) == {"bathroom": 2}  # singular
    text = "V1 upstairs > V3 dresser > V3 knob > A colour"
    assert unnamed_place(text, places) == (text.index("V3") + 1, 2, "guest room")
    assert unnamed_place("V3 dresser > A colour", places) == (1, 1, "upstairs")  # the storey first
    # named otherwise: a query at the level, a qualifier, a compound name
    def unnamed(text, question):
        return unnamed_place(text, question_places(question, places_in))

    assert unnamed("V3 exercise bike > V1 ?", "is the exercise bike upstairs or downstairs") is None
    assert unnamed("V3 door (garden) > A state", "is the door to the garden locked") is None
    assert unnamed("V4 gym bag > V2 ?", "which room is my gym bag in") is None
    # one room inside a name leaves the other unnamed; two names side by side spell no place
    assert unnamed("V4 garden hose > A existence", "is the garden hose in the garage") == (1, 2, "garage")
    assert unnamed("V3 guest > V3 room > A color", "what colour is the guest room") == (1, 2, "guest room")
    assert question_places("is the kitchen's window open", places_in) == {"kitchen": 2}  # a possessive
    # an afterthought after the question mark names nothing
    places = question_places("are there children in the basement? i told them it isn't a playroom.", places_in)
    assert places == {"basement": 1}
    assert unnamed_place("V1 basement > V4 child > A existence", places) is None
    assert unnamed_place("V1 upstairs > A count", {"kitchen": 2}) is None  # nothing finer to go before
    assert unnamed_place("V4 kid >", {"upstairs": 1}) is None and unnamed_place("V4 kid > A state", {}) is None
    # a storey inside a longer V1 name is that storey misnamed: it goes in that node's place
    places = question_places("are any of the windows open upstairs", places_in)
    assert unnamed_place("V1 open upstairs > V3 window > A state", places) == (1, 1, "upstairs")
    assert unnamed_place("V1 upstairs > V3 window > A state", places) is None
    assert unnamed_place("V1 top floor > V3 window > A state", places) is None  # no storey inside: the model's reading


def test_places_offered_as_alternatives_are_no_node_to_put_in():
    from ecqa.lexicon import load_lexicon

    places_in = load_lexicon().places_in

    def offered(question):
        return offered_places(question, question_places(question, places_in))

    assert offered("is the hoover in the kitchen or the hall") == ("kitchen", "hall", 2)
    assert offered("is the study upstairs or downstairs") == ("upstairs", "downstairs", 1)
    assert offered("the bidet: bathroom or family room?") == ("bathroom", "family room", 2)
    assert offered("is the cat in the kitchen? or is it in the hall") is None  # an afterthought offers nothing
    assert offered("is the kitchen light on or off") is None and offered("is the cat upstairs or in the garden") is None
    # the place reading puts a place the question names in, never one it offers as an alternative
    assert bind("is the hoover in the kitchen or the hall", load_lexicon())["place"]("V4 hoover > V2 ?") is None
    assert bind("is the hoover in the kitchen", load_lexicon())["place"]("V4 hoover > A existence") is not None


def test_plural_name_makes_a_name_singular_as_rule_4_does():
    from ecqa.lexicon import load_lexicon

    singular_of = load_lexicon().singular_of
    assert plural_name("V4 coat hangers > V3 ?", singular_of) == Redo(2, " coat hanger >")
    text = " V2 bedroom > V4 cushions (red) > A count"  # leading space, as decoded
    assert plural_name(text, singular_of) == Redo(text.index(" cushions"), " cushion (")
    assert plural_name("V3 shelves > V4 ? (on)", singular_of) == Redo(2, " shelf >")
    assert plural_name("V4 people > A count", singular_of) == Redo(2, " person >")
    # singulars, nouns that exist only in the plural, names made with "of", the target's name
    for text in ("V4 key > V3 ?", "V4 glasses > V3 ?", "V4 scissors > V3 ?", "V3 stairs > A color",
                 "V4 pair of shoes > V3 ?", "V3 chest of drawers > A color", "V4 wine glass > A count",
                 "V3 table > A colors", "no pattern"):
        assert plural_name(text, singular_of) is None, text
    assert singular_of("drawers") == "drawer" and singular_of("wine glasses") == "wine glass"
    assert singular_of("bathroom lights") == "bathroom light" and singular_of("fairy lights") is None


