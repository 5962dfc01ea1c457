"""ecqa.readings.qualifiers: the readings of qualifiers and of the things others are placed by."""

from __future__ import annotations

from ecqa.readings import Redo
from ecqa.readings.qualifiers import anchor_node, asked_value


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
