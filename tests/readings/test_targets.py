"""ecqa.readings.targets: the readings of the target."""

from __future__ import annotations

from ecqa.readings import Redo
from ecqa.readings.question import attribute_asked
from ecqa.readings.targets import asked_attribute, query_level, value_tested


def test_query_level_puts_a_query_where_rule_6_does():
    assert query_level("V3 tv > V4 ? (next to)") == Redo(len("V3 tv > V"), "3 ? (next to)")
    assert query_level(" V3 nightstand (left) > V3 ? (on)") == Redo(len(" V3 nightstand (left) > V"), "4 ? (on)")
    assert query_level("V3 box > V3 ? (in)") == Redo(len("V3 box > V"), "4 ? (in)")
    for text in ("V4 toaster > V4 ? (next to)", "V3 bed > V3 ? (under)", "V3 bed > V4 ? (on)", "V4 cup > V4 ? (in)",
                 "V2 kitchen > V3 ? (in)", "V4 key > V3 ?", "V4 key > A color", "V3 bed > V4 ?"):
        assert query_level(text) is None, text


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
