"""ecqa.decoding: the llama.cpp decoding loop that the evaluation and the server share."""

from __future__ import annotations

import math

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from ecqa.decoding import (
    CHECKS,
    DRAFT_YIELD,
    LLAMA_CPP_VERSION,
    Drafter,
    Greedy,
    KVSlot,
    Redo,
    anchor_node,
    answer_checks,
    asked_attribute,
    asked_value,
    attribute_asked,
    check_llama_cpp,
    choose_draft,
    end_of_generation,
    generic_node,
    greedy_decode,
    level_redo,
    lookup_draft,
    misplaced_level,
    offered_place,
    offered_places,
    place_redo,
    plural_name,
    query_level,
    question_places,
    relevel,
    room_node,
    stray_qualifier,
    unasked_location,
    unnamed_place,
    value_tested,
    with_qualifier,
)
from ecqa.prompts import parse_messages


def test_the_llama_cpp_whose_internals_we_use_is_pinned_everywhere(monkeypatch):
    import re

    import llama_cpp
    from conftest import REPO

    makefile = re.search(r"^LLAMA_CPP_VERSION := (\S+)$", (REPO / "Makefile").read_text(), re.M).group(1)
    pinned = re.search(r'"llama-cpp-python\[server\]==([^"]+)"', (REPO / "pyproject.toml").read_text()).group(1)
    assert makefile == pinned == LLAMA_CPP_VERSION == llama_cpp.__version__
    check_llama_cpp()
    monkeypatch.setattr(llama_cpp, "__version__", "0.3.99")
    with pytest.raises(RuntimeError, match=r"llama-cpp-python 0.3.99 is installed; .* internals of 0.3.36"):
        check_llama_cpp()


QUESTIONS = ["What color is the sofa in the living room?", "Where are my scissors?", "How many cups are on the table?",
             "Is the laptop on the desk closed?", "what's the title of the red book"]


def test_lookup_draft_continues_the_latest_match_of_the_longest_tail():
    seq = [7, 1, 2, 3, 9, 1, 2, 4, 5, 1, 2]
    assert lookup_draft(seq, 2) == [4, 5]  # "1 2" last followed by "4 5"
    assert lookup_draft([1, 2, 3, 4, 2, 3], 3) == [4, 2, 3]  # a 2-token match beats the later 1-token one
    assert lookup_draft([1, 2, 3], 2) == [] and lookup_draft([1, 2, 3], 2, min_ngram=2) == []
    assert lookup_draft([5, 6, 5], 4) == [6, 5]  # as much as there is


def test_choose_draft_weighs_the_pass_cost_against_the_tokens_it_writes():
    assert choose_draft({1: 22.0, 2: 22.0, 3: 22.0, 4: 22.0}) == 3  # free drafts: all of them
    # ms per pass over n tokens, as measured: the AVX-512 hosts (2-4 tokens cost about what one did),
    # where a third draft writes 0.04 tokens more per pass for 16% more time ...
    assert choose_draft({1: 22.0, 2: 23.0, 3: 25.0, 4: 29.0}) == 2
    # ... and the AVX2 host (Q4_0, one thread), where every draft length loses
    assert choose_draft({1: 9.9, 2: 14.8, 3: 19.8, 4: 20.1}) == 0
    # a draft must win by the margin: 1.36 tokens for 1.3x the time is a tie, not a win
    assert choose_draft({1: 10.0, 2: 13.0}, {0: 1.0, 1: 1.36}) == 0
    assert choose_draft({1: 10.0, 2: 11.0}, {0: 1.0, 1: 1.36}) == 1
    assert choose_draft({1: 10.0}) == 0  # nothing else timed: no drafts
    assert list(DRAFT_YIELD) == sorted(DRAFT_YIELD) and DRAFT_YIELD[0] == 1.0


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


def _chars(text):
    """A character 'tokenizer': one token per character."""
    return [ord(c) for c in text]


def _text(ids):
    return "".join(map(chr, ids))


def test_relevel_puts_the_dropped_storey_in_and_lets_the_model_go_on_from_it():
    """relevel's loop on the character 'tokenizer', whose model is a script: what it writes after
    each forced beginning."""
    written = {"V1 upstairs": " > V3 kid > A state", "V1 upstairs > V4": " kid > A state"}

    def redecode(forced):
        return _chars(written[_text(forced)]), "stop"

    checks = {"place": lambda t: place_redo(t, {"upstairs": 1}), "level": lambda t: level_redo(t, {"kid": 4}.get)}
    out, reason, made = relevel(_chars("V4 kid > A state"), "stop", _text, _chars, redecode, checks)
    # the storey went in with its name, then the lexicon's level of "kid" was put back where the model strayed
    assert (_text(out), reason, made) == ("V1 upstairs > V4 kid > A state", "stop", ["place", "level"])
    # a fix is tried once: two checks that undo each other (a lexicon that calls the kitchen V3)
    # stop after each has been tried, rather than going round
    calls = []
    after = {"V2 kitchen": " > V3 cupboard > A colour", "V3": " kitchen > V3 cupboard > A colour"}

    def model(forced):
        calls.append(_text(forced))
        return _chars(after[_text(forced)]), "stop"

    checks = {"place": lambda t: place_redo(t, {"kitchen": 2}),
              "level": lambda t: level_redo(t, {"kitchen": 3, "cupboard": 3}.get)}
    out, _, made = relevel(_chars("V3 cupboard > A colour"), "stop", _text, _chars, model, checks)
    assert _text(out) == "V3 kitchen > V3 cupboard > A colour" and calls == ["V2 kitchen", "V3"]
    assert made == ["place", "level"]


def test_relevel_keeps_the_answer_when_a_fix_cannot_be_made():
    checks = {"place": lambda t: place_redo(t, {"upstairs": 1}), "level": lambda t: level_redo(t, {"kid": 4}.get)}
    place = {"place": checks["place"]}
    # the grammar refuses the place: the level fix still runs
    calls = []

    def refuses_the_place(forced):
        calls.append(_text(forced))
        return None if _text(forced).startswith("V1") else (_chars(" kid > A state"), "stop")

    out, reason, made = relevel(_chars("V3 kid > A state"), "stop", _text, _chars, refuses_the_place, checks)
    assert (_text(out), reason, made) == ("V4 kid > A state", "stop", ["level"])
    assert calls == ["V1 upstairs", "V4"]
    # a redone answer cut off at the token limit: the answer before it stands
    out, reason, made = relevel(_chars("V4 kid > A state"), "stop", _text, _chars,
                                lambda forced: (_chars(" > V4 kid > V4 kid > V4"), "length"), place)
    assert (_text(out), reason, made) == ("V4 kid > A state", "stop", [])
    # a tokenizer that writes its own space before a text: the fallback (the digit alone) is
    # forced, where it tokenizes as written
    seen = []

    def spaced(text):
        return _chars(text if text.isdigit() else f" {text}")

    relevel(_chars("V4 kid > A state"), "stop", _text, spaced,
            lambda forced: seen.append(_text(forced)) or (_chars(" upstairs > V4 kid > A state"), "stop"), place)
    assert seen == ["V1"]
    # tokens that do not split where the fix goes: nothing forced
    seen.clear()
    v4 = 0x10000  # one token for "V4"

    def joined(ids):
        return "".join("V4" if i == v4 else chr(i) for i in ids)

    out, _, made = relevel([v4, *_chars(" kid > A state")], "stop", joined, _chars,
                           lambda forced: seen.append(forced) or ([], "stop"), place)
    assert seen == [] and made == []
    # a fix whose redone answer is the answer again is not made (nor counted)
    out, _, made = relevel(_chars("V4 kid > A state"), "stop", _text, _chars,
                           lambda forced: (_chars(" kid > A state"), "stop"),
                           {"level": lambda t: Redo(1, "4")})
    assert _text(out) == "V4 kid > A state" and made == []


def test_asked_value_drops_the_value_a_yes_no_question_tests():
    from ecqa.lexicon import load_lexicon

    values = load_lexicon().attribute_values
    assert {"open", "asleep", "sitting"} <= values("state") and "grey" in values("colour") == values("color")
    text = "V2 garage > V3 door (open) > A state"
    assert asked_value(text, "did i leave the garage door open", values) == Redo(text.index(" ("), " >")
    text = " V3 mug (large, red) > A color"  # leading space, as decoded; the other qualifiers stay
    assert asked_value(text, "is the large mug red?", values) == Redo(text.index(" ("), " (large) >")
    text = "V4 person (sitting) > V4 cup (red) > A color"  # the node before the target
    assert asked_value(text, "is the cup the person sitting holds red", values) == Redo(text.index(" (red"), " >")
    # a value the question does not test stays a qualifier
    assert asked_value("V3 window (open) > A state", "is the open window locked", values) is None  # two values
    assert asked_value("V3 bed (made) > A state", "is the made bed tidy", values) is None  # a value the lexicon lacks ends it
    assert asked_value("V4 baby (sleeping) > A state", "can you check the sleeping baby", values) is None
    assert asked_value("V4 girl (sleeping) > A activity", "what is the activity of the girl sleeping", values) is None
    assert asked_value("V4 man (sitting) > A state", "can you check the state of the man sitting", values) is None
    assert asked_value("V3 lamp (brass) > A color", "hi! what is the color of the brass lamp", values) is None
    assert asked_value("V4 book (open) > A title", "is the book open", values) is None  # not the attribute asked
    assert asked_value("V3 door > A state", "is the door open", values) is None
    assert asked_value("V3 door > V3 ?", "is the door open", values) is None  # a query: nothing tested
    assert asked_value("V3 door (open) >", "is the door open", values) is None  # not a pattern


def test_unasked_location_redoes_a_where_that_a_question_does_not_ask():
    text = "V4 husband > V3 ?"
    assert unasked_location(text, "is my husband asleep in his armchair? i don't want to wake him") \
        == Redo(len("V4 husband >"), " A")
    text = " V4 xbox > V3 ?"  # leading space, as decoded
    assert unasked_location(text, "how many controllers next to the xbox") == Redo(len(" V4 xbox >"), " A count")
    assert unasked_location("V4 kid > V1 ?", "hey, are the kids awake yet upstairs") == Redo(len("V4 kid >"), " A")
    # a where the question asks, directly, indirectly or by offering places
    for question in ("where is my husband", "is the hoover in the kitchen or the hall", "have you seen my keys",
                     "did i leave my keys in the car", "which room is the cat in", "is the cat upstairs or downstairs",
                     "did you see my purse", "have you spotted my purse", "is my purse anywhere"):
        assert unasked_location("V4 husband > V3 ?", question) is None, question
    # neither a yes/no question nor how many: telegraphic speech may ask where ("keys?")
    assert unasked_location("V4 key > V3 ?", "keys?") is None
    assert unasked_location("V4 key > V3 ?", "my keys, are they in a bag? i can't find them") is None  # "find"
    assert unasked_location("V3 box > V4 ? (in)", "is there anything in the box") is None  # a query with a relation
    assert unasked_location("V4 husband > A state", "is my husband asleep") is None


def test_offered_place_drops_the_alternatives_and_asks_the_query_at_their_level():
    from ecqa.lexicon import load_lexicon

    places_in = load_lexicon().places_in

    def offered(question):
        return offered_places(question, question_places(question, places_in))

    assert offered("is the hoover in the kitchen or the hall") == ("kitchen", "hall", 2)
    assert offered("is the study upstairs or downstairs") == ("upstairs", "downstairs", 1)
    assert offered("the bidet: bathroom or family room?") == ("bathroom", "family room", 2)
    assert offered("is the cat in the kitchen? or is it in the hall") is None  # an afterthought offers nothing
    assert offered("is the kitchen light on or off") is None and offered("is the cat upstairs or in the garden") is None
    where = offered("is the hoover in the kitchen or the hall")
    # a node named by an alternative is dropped: redone from it with the next step's level
    assert offered_place("V2 kitchen > V4 hoover > V3 ?", where) == Redo(0, "V4")
    text = " V1 upstairs > V2 hall > V4 hoover > V3 ?"  # leading space, as decoded
    assert offered_place(text, where) == Redo(text.index(" V2"), " V4")  # with the space a token joins
    # then the target is the query at their level
    assert offered_place("V4 hoover > V3 ?", where) == Redo(len("V4 hoover >"), " V2 ?")
    assert offered_place("V4 hoover > V2 ?", where) is None and offered_place("V4 hoover > V2 ?", None) is None
    assert offered_place("V2 kitchen > V2 ?", where) is None  # nothing left to ask it of
    assert offered_place("V2 utility room > V2 ?", where) is None  # V2 ? after a V2 node: rule 2
    # an attribute target: the question asks something else of the places ("any towels in the
    # bathroom or the kitchen?" asks existence)
    assert offered_place("V2 kitchen > V4 hoover > A existence", where) is None
    # nor does the place check put an offered place in
    assert answer_checks("is the hoover in the kitchen or the hall", load_lexicon())["place"]("V4 hoover > V2 ?") is None
    assert answer_checks("is the hoover in the kitchen", load_lexicon())["place"]("V4 hoover > A existence") is not None


def test_generic_node_makes_the_thing_asked_about_a_query():
    text = "V2 hall > V3 wall > V4 round thing > A title"
    assert generic_node(text, "what's the round thing hanging on the wall in the hall?") \
        == Redo(text.index("V4") + 1, "4 ?")
    assert generic_node("V3 tv > V4 object (black) > A existence", "hey, what is that black object by the tv") \
        == Redo(len("V3 tv > V"), "4 ?")
    # an attribute of the thing asked by name, a thing the question names, or no node to hang on
    assert generic_node("V3 shelf > V4 thing > A colour", "what is the colour of the thing on the shelf") is None
    for question in ("what's the thing's colour", "what are those objects made of", "what is the name on the item",
                     "what is this thing used for"):
        assert generic_node("V3 shelf > V4 thing > A colour", question) is None, question
    assert generic_node("V3 shelf > V4 book > A title", "what's the title of the book on the shelf") is None
    assert generic_node("V4 thing > A colour", "what's the blue thing?") is None
    assert generic_node("V3 shelf > V4 ? (on)", "what's the blue thing on the shelf") is None


def test_query_level_puts_a_query_where_rule_6_does():
    assert query_level("V3 tv > V4 ? (next to)") == Redo(len("V3 tv > V"), "3 ? (next to)")
    assert query_level(" V3 nightstand (left) > V3 ? (on)") == Redo(len(" V3 nightstand (left) > V"), "4 ? (on)")
    assert query_level("V3 box > V3 ? (in)") == Redo(len("V3 box > V"), "4 ? (in)")
    for text in ("V4 toaster > V4 ? (next to)", "V3 bed > V3 ? (under)", "V3 bed > V4 ? (on)", "V4 cup > V4 ? (in)",
                 "V2 kitchen > V3 ? (in)", "V4 key > V3 ?", "V4 key > A color", "V3 bed > V4 ?"):
        assert query_level(text) is None, text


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


def test_stray_qualifier_drops_what_singles_nothing_out():
    assert stray_qualifier("V1 upstairs > V3 bed (may) > A count") == Redo(len("V1 upstairs > V3 bed"), " >")
    assert stray_qualifier(" V4 man (in, blue tunic) > A activity") == Redo(len(" V4 man"), " (blue tunic) >")
    text = "V2 garden > V4 man (holding) > V4 lead > A colour"  # the chain is the relation
    assert stray_qualifier(text) == Redo(len("V2 garden > V4 man"), " >")
    # a thing or a state that reads like a function word, "holding" with no node after it
    for text in ("V3 shelf (can) > A color", "V4 lamp (on) > A state", "V4 man (holding) > A activity",
                 "V4 dog (carried) > V4 collar > A colour",
                 "V4 book (open) > A title", "V3 sofa > A color", "no pattern"):
        assert stray_qualifier(text) is None, text


def test_room_node_splits_a_room_and_a_thing_written_as_one_name():
    from ecqa.lexicon import load_lexicon

    lexicon = load_lexicon()

    def room(text, question):
        return room_node(text, question_places(question, lexicon.places_in), lexicon.level_of)

    assert room("V2 hall table > V3 ? (on)", "what's that silver thing on the hall table?") \
        == Redo(0, "V2 hall > V3 table >")
    assert room(" V2 kitchen counter (white) > A color", "what colour is the white kitchen counter") \
        == Redo(0, " V2 kitchen > V3 counter (")
    # a room word inside a later name ("gym bag") is left as written: our reading of rule 4 makes
    # it the room (docs/pattern-readings.md), the human-written labels keep the name whole
    assert room("V2 gym > V4 gym bag > V2 ?", "which room is my gym bag in") is None
    for text, question in (("V2 hall > V3 table > V4 ? (on)", "what's on the hall table"),
                           ("V2 guest bathroom > V3 towel rail > A color", "what colour is the guest bathroom's rail"),
                           ("V2 kitchen > V3 cabinet > A color", "what colour are the kitchen cabinets"),
                           ("V2 gym > V2 ?", "which room is the gym")):
        assert room(text, question) is None, text


def test_asked_attribute_makes_the_target_the_attribute_asked_by_name():
    from ecqa.lexicon import load_lexicon

    spellings = load_lexicon().attribute_spellings
    asked = attribute_asked("um so what color did we end up painting the accent wall", spellings)
    assert asked == ("color", frozenset({"color", "colour"}))
    assert asked_attribute("V3 accent wall > V3 ? (next to)", "", asked) == Redo(len("V3 accent wall >"), " A color")
    assert asked_attribute("V3 accent wall > A colour", "", asked) is None  # either spelling
    colours = attribute_asked("what colours are the chairs?", spellings)
    assert asked_attribute("V3 chair > A existence", "", colours) == Redo(len("V3 chair >"), " A colour")  # singular
    assert attribute_asked("which brand is the kettle", spellings)[0] == "brand"
    assert attribute_asked("sofa, what colour", spellings)[0] == attribute_asked("what colour's the sofa", spellings)[0]
    # not asked by that name: an aside, a noun after it, a where (rule 6), an afterthought
    for question in ("what is the colour of the sofa", "what's on the table", "is the sofa red? what colours suit it",
                     "can you find my scarf i forgot what colour it is", "what label maker is on the desk",
                     "what location is the fridge in", "what number of people are in the kitchen"):
        assert attribute_asked(question, spellings) is None, question
    # "what time" asks the time a thing shows; "how many" a count, "many" misspelled too; "what
    # does it say" the writing, unless the question names what says it ("the label of the jar")
    assert attribute_asked("what time does the grandfather clock in the hall say", spellings)[0] == "time shown"
    for question in ("how many beds upstairs", "how mnay beds upstairs?", "do you know how manny cups are here"):
        assert attribute_asked(question, spellings) == ("count", frozenset({"count"})), question
    assert asked_attribute("V1 upstairs > V3 bed > A color", "", attribute_asked("how mnay beds upstairs?", spellings)) \
        == Redo(len("V1 upstairs > V3 bed >"), " A count")
    assert attribute_asked("what does the note on the fridge say", spellings)[0] == "writing"
    assert attribute_asked("what does it say on the fridge magnet", spellings)[0] == "writing"
    assert attribute_asked("what time is it on the oven clock", spellings)[0] == "time shown"
    assert "time shown" in attribute_asked("what does the clock say", spellings)[1]  # what a display shows answers it
    is_being = load_lexicon().is_being
    assert attribute_asked("what are the kids doing upstairs, its gone awfully quiet", spellings, is_being)[0] == "activity"
    assert attribute_asked("what is the girl on the sofa doing", spellings, is_being)[0] == "activity"
    for question in ("what is the washing machine doing", "what are my keys doing in the fridge",
                     "what's on the tv the kids are watching, what are they doing"):
        assert attribute_asked(question, spellings, is_being) is None, question
    for question in ("what does the label of the jar say", "how may i help", "how are the kids", "what does the sign mean",
                     "what time did the kids go to bed", "how many degrees is the oven set to", "can you check how mary is doing",
                     "what did grandma say about the vase", "what do the kids do, the nanny says they are painting"):
        assert attribute_asked(question, spellings) is None, question
    mug = attribute_asked("what colour is it and where did i put it", spellings)
    assert asked_attribute("V4 mug > V3 ?", "what colour is it and where did i put it", mug) is None
    assert asked_attribute("V3 sofa > A color", "", None) is None


def test_with_qualifier_keeps_what_a_thing_is_with_as_one_qualifier_of_it():
    from ecqa.lexicon import load_lexicon

    lexicon = load_lexicon()
    fix = lambda text, question: with_qualifier(text, question, lexicon.singular_of, lexicon.level_of,  # noqa: E731
                                                 lexicon.attribute_values("state"))
    # cut in two
    assert fix("V3 wardrobe (long, mirror) > A colour", "what colour is the wardrobe with the long mirror?") \
        == Redo(len("V3 wardrobe"), " (long mirror) >")
    # made a node of its own, before or after the thing, said in the plural
    assert fix("V4 christmas lights > V4 box > V3 ?", "wheres the box with the christmas lights") \
        == Redo(0, "V4 box (christmas lights) > V3 ?")
    assert fix("V3 cabinet > V3 door (glass) > A color", "what color is the cabinet with the glass doors") \
        == Redo(0, "V3 cabinet (glass doors) > A color")
    # the thing before "with" left out: the node written for what it is with becomes it, at its level
    assert fix("V3 wardrobe > V3 lid (red) > V4 ? (in)", "what's in the box with the red lid on top of the wardrobe?") \
        == Redo(len("V3 wardrobe >"), " V4 box (red lid) > V4 ? (in)")
    for text, question in (("V3 wardrobe (long mirror) > A colour", "what colour is the wardrobe with the long mirror"),
                           ("V4 key > V3 ?", "what did you do with my keys"),  # no thing before "with"
                           ("V4 boy > V4 dog > A state", "is the boy playing with the dog"),
                           ("V3 tv > A state", "what's wrong with the tv"),
                           ("V4 man > V4 dog > A color", "what color is the dog of the man with the hat"),
                           ("V4 man (hat, sitting) > A activity", "what is the man with the hat sitting on the sofa doing"),
                           ("V4 dad > V4 boy (red hat) > A existence", "is the boy in the red hat with his dad"),
                           ("V4 grandma > V4 kid > A existence", "is grandma with the kids"),  # what it asks
                           ("V3 is > A x", "is with the door open")):  # a model that names a node "is"
        assert fix(text, question) is None, question
    # a query's anchor is the thing the phrase qualifies, not the thing said after "with"
    assert fix("V3 shelf > V4 box (red) > V4 ? (on)", "what's on the shelf with the red box") \
        == Redo(0, "V3 shelf (red box) > V4 ? (on)")


def test_anchor_node_puts_in_the_thing_the_question_places_another_by():
    from ecqa.lexicon import load_lexicon

    lexicon = load_lexicon()

    def fix(text, question):
        return anchor_node(text, question, lexicon.relation_words, lexicon.singular_of, lexicon.level_of,
                           lexicon.is_being, lexicon.attribute_values("state"), lexicon.tested_values)

    # before the thing it places, at its level, with the words said before its name as qualifiers
    assert fix("V4 controller > A count", "how many controllers next to the xbox") \
        == Redo(0, "V4 xbox > V4 controller > A count")
    assert fix("V3 bar stool > A count", "how many bar stools at the counter") == Redo(0, "V3 counter > V3 bar stool > A count")
    assert fix("V4 husband > A state", "is my husband asleep in his armchair? i don't want to wake him") \
        == Redo(0, "V3 armchair > V4 husband > A state")  # a pose between
    assert fix("V4 thermos > A state", "is the thermos in the lunch bag full or empty?") \
        == Redo(0, "V4 lunch bag > V4 thermos > A state")  # alternatives of the state, not of the place
    assert fix("V2 hall > V4 broom > A material", "the broom in the light brown base cabinet in the hall") \
        == Redo(len("V2 hall >"), " V3 base cabinet (light brown) > V4 broom > A material")  # not the "light" of it
    assert fix("V4 towel > A color", "towel on the radiator orange?") == Redo(0, "V3 radiator > V4 towel > A color")
    assert fix("V4 shorts > A color", "are your shorts on the chest of drawers black") \
        == Redo(0, "V3 chest of drawers > V4 shorts > A color")
    for text, question in (("V3 table > V4 cup > A state", "is the cup on the table clean"),  # there already
                           ("V4 man (black shirt) > A state", "is the man in a black shirt asleep"),  # a qualifier
                           ("V4 girl > A activity", "what is the girl in the red dress doing"),  # worn
                           ("V4 phone > A existence", "is the phone next to grandma"),  # a person
                           ("V3 smoke alarm > A count", "how many smoke alarms on the first floor"),  # a storey
                           ("V2 tv room > V4 boy > A state", "is the boy in the tv room asleep"),  # a room
                           ("V3 television > A brand", "the brand of the television. sorry, i'm in the car"),
                           ("V4 book > V3 ?", "is the book on the table or the shelf"),  # alternatives
                           ("V4 key > V3 ?", "did i leave my keys on the table, or in the drawer?"),
                           ("V4 mum > A activity", "is mum on the phone?"),  # using it
                           ("V4 baby > A state", "is the baby on the monitor asleep?"),  # seen there
                           ("V4 iron > A state", "is the iron on the shirt needs ironing?"),  # the state tested
                           ("V3 shelf > V4 book > A existence", "is the book on plants on the shelf?"),  # a topic
                           ("V3 nightstand > V4 phone > A state", "is the phone on the night stand charged?"),
                           ("V4 controller > A count", "how many are next to the xbox")):  # nothing placed
        assert fix(text, question) is None, question


def test_value_tested_makes_the_target_the_attribute_a_yes_no_question_tests():
    from ecqa.lexicon import load_lexicon

    lexicon = load_lexicon()
    assert (lexicon.attribute_of_value("on"), lexicon.attribute_of_value("stripy")) == ("state", "pattern")
    assert lexicon.attribute_of_value("gold") is None  # a colour and a material
    tested = lambda text, question: value_tested(text, question, lexicon.attribute_of_value,  # noqa: E731
                                                 lexicon.attribute_spellings)
    assert tested("V3 hob > A existence", "hob on?") == Redo(len("V3 hob >"), " A state")
    assert tested("V4 kettle > V3 ?", "kettle on?") == Redo(len("V4 kettle >"), " A state")
    assert tested("V3 window > A existence", "are any of the windows open") == Redo(len("V3 window >"), " A state")
    assert tested("V4 man > A existence", "is the man lying down") == Redo(len("V4 man >"), " A state")  # two words
    assert tested("V4 duvet > A material", "is the duvet stripy?") == Redo(len("V4 duvet >"), " A pattern")
    assert tested("V3 hob > A state", "hob on?") is None
    assert tested("V4 mug > A colour", "is the mug red") is None  # either spelling
    # asked by name, or whether something is there, or where; a value said as a noun; no value at the end
    for text, question in (("V3 stove (on) > A brand", "can you check the brand of the stove that's on"),
                           ("V4 light (on) > A existence", "is there a light on?"),
                           ("V4 man (sitting) > V3 ?", "have you seen the man sitting?"),
                           ("V4 person (asleep) > V3 ?", "hi! wheer is the person sitting asleep?"),
                           ("V3 chair > A existence", "do we have a chair in the flat?"),
                           ("V3 door > V4 tuxedo > A count", "number of tuxedos on the door open?"),
                           ("V3 lamp > A existence", "is the lamp on the table"),
                           ("V3 door > A state", "what's the kettle on"),
                           # a value in another sense: what a sign says, the end of a name, a setting, clear
                           ("V4 sign > A writing", "does the sign on the door say closed"),
                           ("V4 wine glass > V4 spoon > A existence", "is the spoon in the wine glass"),
                           ("V4 cat > V4 collar > A existence", "does the cat have a collar on"),
                           ("V3 heating > A setting", "is the heating turned up"),
                           ("V2 hallway > A state", "is the hallway clear"),
                           ("V4 kid > A activity", "did the kids eat the last orange")):
        assert tested(text, question) is None, question


@pytest.mark.parametrize("question, answer, written, served, made", [
    # the misnamed storey, then the where the question does not ask
    ("are any of the windows open upstairs", "V1 open upstairs > V3 window > A state",
     {"V1 upstairs": " > V3 window > V2 ?", "V1 upstairs > V3 window > A": " state"},
     "V1 upstairs > V3 window > A state", ["place", "where"]),
    # the generic thing made a query, which the model puts beside the tv, then at the tv's level
    ("what's the black object next to the tv", "V3 tv > V4 black object > A existence",
     {"V3 tv > V4 ?": " (next to)", "V3 tv > V3 ? (next to)": ""}, "V3 tv > V3 ? (next to)",
     ["generic", "query level"]),
    # an offered room dropped, then the query at its level
    ("is the hoover in the kitchen or the hall", "V2 kitchen > V4 hoover > V3 ?",
     {"V4": " hoover > V3 ?", "V4 hoover > V2 ?": ""}, "V4 hoover > V2 ?", ["offered", "offered"]),
    # a name in the plural made singular, the model writing on after it
    ("how many cushions are on the sofa", "V3 sofa > V4 cushions > A count",
     {"V3 sofa > V4 cushion >": " A count"}, "V3 sofa > V4 cushion > A count", ["plural"]),
])
def test_answer_checks_run_coarse_to_fine_and_relevel_makes_them_all(question, answer, written, served, made):
    """The served checks on a scripted model: what it writes after each forced beginning."""
    from ecqa.lexicon import load_lexicon

    checks = answer_checks(question, load_lexicon())
    assert list(checks) == list(CHECKS)
    out, reason, fixes = relevel(_chars(answer), "stop", _text, _chars,
                                 lambda forced: (_chars(written[_text(forced)]), "stop"), checks)
    assert (_text(out), reason, fixes) == (served, "stop", made)


def test_the_served_checks_leave_every_gold_pattern_alone():
    """A check that fires on a gold pattern would redo a right answer: none of the place and
    target checks does on the regression set or ``human_dev`` (``human_test`` is not looked at). The level check is left out: two ``human_dev`` labels put a name at another level than the
    lexicon's (``V4 lamp`` on a bedside table, a hob's ``V3 ring``)."""
    import json
    from pathlib import Path

    from ecqa.lexicon import load_lexicon
    from ecqa.prompts import normalize_question

    lexicon, root = load_lexicon(), Path(__file__).resolve().parents[1] / "data" / "eval"
    rows = [json.loads(line) for name in ("regression.jsonl", "human.jsonl") for line in open(root / name)]
    rows = [r for r in rows if r.get("split") != "human_test"]
    assert len(rows) > 900
    for r in rows:
        checks = answer_checks(normalize_question(r["question"]), lexicon)
        del checks["level"]
        assert {name: check(r["pattern"]) for name, check in checks.items()} == dict.fromkeys(checks), r["id"]


def test_drafter_learns_continuations_and_stays_bounded():
    d = Drafter(3, max_keys=50)
    assert d.draft([1, 2], 3) == []
    d.learn([10, 11, 12, 13])
    d.learn([20, 11, 12, 14])
    d.learn([30, 11, 12, 14])
    assert d.draft([99, 11], 3) == [12, 14]  # "11" -> "12", then "11 12" -> "14" (2 of 3), then nothing follows
    assert d.draft([99, 11], 1) == [12]
    assert d.draft([4, 5, 6, 4, 5], 3) == [6, 4, 5]  # a 2-token match in the sequence comes first
    for i in range(200):
        d.learn([1000 + i, 2000 + i])
    assert len(d.next) <= 51 + 2


class Guesser(Drafter):
    """Drafts a fixed guess: the true answer (an oracle) or something the model never writes."""

    def __init__(self, answer: list[int] | None, n: int = 3):
        super().__init__(n)
        self.answer, self.calls = answer, 0

    def draft(self, sequence, n):
        self.calls += 1
        if self.answer is None:
            return [0] * min(n, self.n_draft)  # "!" in Qwen2's vocabulary: never right
        done = len(sequence) - self.n_prompt
        return self.answer[done:done + min(n, self.n_draft)]


@pytest.mark.llama
def test_verification_keeps_the_greedy_output_whatever_the_drafts(tiny_chat_gguf):
    from llama_cpp import Llama

    from ecqa.inference.llama import LlamaModel

    gen = LlamaModel(tiny_chat_gguf, n_threads=1, max_tokens=24, draft=0, grammar="none", levels="model")
    llm: Llama = gen.llm
    slot: KVSlot = gen.slots["parse"]
    evals = []
    real_eval = slot.eval
    slot.eval = lambda tokens, n_logits=1: evals.append(len(tokens)) or real_eval(tokens, n_logits)
    stop = end_of_generation(llm)
    try:
        for q in QUESTIONS:
            prompt = gen.prompt_tokens(parse_messages(q))
            evals.clear()
            plain, reason = greedy_decode(slot, prompt, Greedy(), stop, 24, math.inf)
            plain_passes = len(evals)
            for answer in (None, plain):
                guesser = Guesser(answer)
                guesser.n_prompt = len(prompt)
                slot.keep(0)  # a cold cache as well as a warm one
                evals.clear()
                got = greedy_decode(slot, prompt, Greedy(), stop, 24, math.inf, guesser)
                assert got == (plain, reason), (q, answer is None)
                if answer is not None and len(plain) > 4:  # the oracle: every guess kept, fewer passes
                    assert len(evals) < plain_passes
            assert slot.tokens[:len(prompt)] == prompt  # the prompt stays cached for the next request
        # a cache that cannot drop a tail (as a sliding-window one may refuse): it starts over,
        # re-evaluates what it lost, and writes the same
        slot.ctx.kv_cache_seq_rm = lambda *args: False
        for q in QUESTIONS[:2]:
            prompt = gen.prompt_tokens(parse_messages(q))
            slot.keep(0)
            want = greedy_decode(slot, prompt, Greedy(), stop, 24, math.inf)
            assert greedy_decode(slot, prompt, Greedy(), stop, 24, math.inf, Guesser(None)) == want, q
    finally:
        slot.ctx.__dict__.pop("kv_cache_seq_rm", None)
        gen.close()


@pytest.mark.llama
def test_prompts_longer_than_a_batch_and_the_context_guard(tiny_chat_gguf):
    from llama_cpp import Llama

    from ecqa.inference.llama import LlamaModel

    gen = LlamaModel(tiny_chat_gguf, n_threads=1, max_tokens=12, draft=0, grammar="none", levels="model")
    small = Llama(model_path=str(tiny_chat_gguf), n_ctx=64, n_batch=8, n_threads=1, n_threads_batch=1, verbose=False)
    try:
        slot = KVSlot.of(small)
        stop = end_of_generation(small)
        prompt = gen.prompt_tokens(parse_messages(QUESTIONS[0]))
        assert 8 < len(prompt) < 64 - 12
        want = greedy_decode(gen.slots["parse"], prompt, Greedy(), gen.is_stop, 12, math.inf)
        assert greedy_decode(slot, prompt, Greedy(), stop, 12, math.inf, Drafter(3)) == want
        with pytest.raises(ValueError, match="the context holds 64"):
            greedy_decode(slot, prompt * 3, Greedy(), stop, 12, math.inf)
        with pytest.raises(ValueError, match="the batch holds 8"):
            slot.eval(prompt[:9])
    finally:
        small.close()
        gen.close()


@pytest.mark.llama
def test_fast_forward_writes_the_same_answer_in_fewer_passes(tiny_chat_gguf):
    """The tokens the grammar forces go into the next pass without a choice: the same tokens as
    one choice per pass, in fewer passes, alone and with drafts (right or wrong) beside them."""
    from ecqa.decoding import GreedyGrammar
    from ecqa.inference.llama import LlamaModel

    gen = LlamaModel(tiny_chat_gguf, n_threads=1, max_tokens=24, draft=0, levels="model")
    slot: KVSlot = gen.slots["parse"]
    saved = 0
    try:
        for q in [*QUESTIONS, "Which room is the fabric toy box in?", "What is on the gray filing cabinet?"]:
            prompt = gen.prompt_tokens(parse_messages(q))

            def decode(fast_forward, drafter=None, q=q, prompt=prompt):
                chooser = GreedyGrammar(gen.guidance, gen.parse_grammar(q))
                slot.keep(0)
                before = slot.passes
                out = greedy_decode(slot, prompt, chooser, gen.is_stop, 24, math.inf, drafter, fast_forward=fast_forward)
                # what the cache holds is the prompt and the answer, position by position
                assert slot.tokens == (prompt + out[0])[:len(slot.tokens)] and len(slot.tokens) >= len(prompt)
                return out, slot.passes - before

            plain, plain_passes = decode(False)
            fast, fast_passes = decode(True)
            assert fast == plain, q
            assert fast_passes <= plain_passes
            saved += plain_passes - fast_passes
            for answer in (None, plain[0]):
                guesser = Guesser(answer)
                guesser.n_prompt = len(prompt)
                assert decode(True, guesser)[0] == plain, (q, answer is None)
            assert slot.tokens[:len(prompt)] == prompt
        assert saved > 0, "no question had a forced token: the test cannot tell fast forward from plain decoding"
    finally:
        gen.close()


def _regression_questions(n: int) -> list[str]:
    from ecqa.io import read_jsonl

    return [r["question"] for r in read_jsonl("data/eval/regression.jsonl")][:n]


@pytest.mark.llama
def test_parallel_decoders_share_their_passes_and_write_the_same_answers(tiny_chat_gguf):
    """Four decoders of one batched context (``parallel=4``), one per thread, write what one
    decoder writes alone, question by question (up to rounding), in fewer passes than they ask for."""
    from ecqa.inference.llama import LlamaModel, complete_all
    from ecqa.prompts import perceive_messages

    questions = _regression_questions(48)
    alone = LlamaModel(tiny_chat_gguf, n_threads=1, max_tokens=24, draft=0)
    try:
        want = [alone.complete("parse", parse_messages(q)).text for q in questions]
        want_perceive = alone.complete("perceive", perceive_messages("color", "sofa")).text
    finally:
        alone.close()
    first = LlamaModel(tiny_chat_gguf, n_threads=1, max_tokens=24, draft=0, parallel=4)
    decoders = [first]
    try:
        decoders += [first.fork() for _ in range(3)]
        with pytest.raises(RuntimeError, match="no fork left"):
            first.fork()
        got = complete_all(decoders, [parse_messages(q) for q in questions])
        # up to the rounding of a pass over several sequences, which can flip a near tie of the
        # random model (tests/serving/test_server.py); a mix-up of sequences changes most answers
        differ = [(q, a, b) for q, a, b in zip(questions, got, want) if a != b]
        assert len(differ) <= 2, differ
        asked = sum(s.passes for d in decoders for s in d.slots.values())
        assert first.shared.passes < 0.6 * asked, (first.shared.passes, asked)
        # each decoder's sequences are its own: a perception question after the parses
        assert decoders[2].complete("perceive", perceive_messages("color", "sofa")).text == want_perceive
    finally:
        for d in reversed(decoders):
            d.close()


@pytest.mark.llama
def test_a_failed_batched_pass_reaches_every_decoder_and_the_next_pass_runs(tiny_chat_gguf):
    from concurrent.futures import ThreadPoolExecutor

    from ecqa.inference.llama import LlamaModel

    gen = LlamaModel(tiny_chat_gguf, n_threads=1, max_tokens=24, draft=0, parallel=2)
    other = gen.fork()
    try:
        want = gen.complete("parse", parse_messages(QUESTIONS[0])).text
        real = gen.shared.ctx.decode

        def broken(batch):
            raise RuntimeError("llama_decode returned 1")

        gen.shared.ctx.decode = broken
        with ThreadPoolExecutor(2) as pool:  # both decoders, each with its own error
            futures = [pool.submit(d.complete, "parse", parse_messages(q)) for d, q in ((gen, QUESTIONS[1]),
                                                                                      (other, QUESTIONS[2]))]
            for f in futures:
                with pytest.raises(RuntimeError, match="llama_decode returned 1"):
                    f.result(timeout=60)
        gen.shared.ctx.decode = real
        assert gen.shared.active == 0 and not gen.shared.running and not gen.shared.waiting
        assert gen.complete("parse", parse_messages(QUESTIONS[0])).text == want
        assert other.complete("parse", parse_messages(QUESTIONS[0])).text == want
        with pytest.raises(ValueError, match="a pass holds"):
            gen.shared.eval(0, 0, [1] * (gen.shared.n_ctx + 1), 1)
    finally:
        other.close()
        gen.close()



_FUZZ_WORDS = ["is", "are", "the", "with", "how", "many", "mnay", "what", "time", "does", "say", "on", "off", "open",
               "red", "box", "lid", "christmas", "lights", "man", "hat", "sitting", "kitchen", "upstairs", "where",
               "there", "a", "of", "or", "colour", "gold", "in", "?"]
_FUZZ_NAMES = st.lists(st.sampled_from(_FUZZ_WORDS[:-1]), min_size=1, max_size=2).map(" ".join)


@given(st.lists(st.sampled_from(_FUZZ_WORDS), max_size=12),
       st.lists(st.tuples(st.integers(1, 4), _FUZZ_NAMES, st.lists(_FUZZ_NAMES, max_size=2)), min_size=1, max_size=4),
       st.sampled_from(["A state", "A color", "A count", "A writing", "V1 ?", "V4 ? (on)"]))
@example(["is", "with", "the", "door", "open"], [(3, "is", [])], "A state")  # the one-word start once raised
@settings(max_examples=300, deadline=None)
def test_no_check_raises_on_any_question_and_answer(question, nodes, target):
    """The checks run on every served answer: a question of any words (a one-word start, "with"
    at the end, a misspelt "many") and an answer of any names (a node named "is") give a Redo
    inside the answer or None, never an exception (a 500)."""
    from ecqa.lexicon import load_lexicon
    from ecqa.pattern import Node, is_valid

    text = " > ".join([*(Node(level, name, tuple(quals)).to_text() for level, name, quals in sorted(nodes)), target])
    if not is_valid(text):  # a query at a level rule 2 forbids after these nodes
        text = text.rsplit(" > ", 1)[0] + " > A state"
    for name, check in answer_checks(" ".join(question), load_lexicon()).items():
        redo = check(text)
        assert redo is None or 0 <= redo.pos <= len(text), (name, text)
