"""The words a pattern may use for its question (ecqa.words) and the grammars built on them."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from ecqa.decoding.grammars import parse_grammar
from ecqa.io import read_jsonl
from ecqa.pattern import gbnf, is_valid, parse, regex
from ecqa.prompts import normalize_question
from ecqa.words import (
    REAL_WORDS_FILE,
    Speller,
    Vocabulary,
    build_real_words,
    default_speller,
    default_vocabulary,
    question_words,
    said_relations,
    unsaid,
    whole_words,
)

REGRESSION = Path("data/eval/regression.jsonl")


def _unsaid(text: str, allowed) -> set[str]:
    return set(unsaid(parse(text), allowed))


@pytest.mark.slow
def test_every_gold_pattern_of_the_regression_set_is_allowed():
    """The constraint must never rule out the right answer: every name and qualifier word of
    every gold pattern is in its question's set, with and without a tokenizer's real words, for
    the question as asked and as the model reads it (normalized: what the server passes)."""
    known = {"many", "have", "selves", "gren"}.__contains__  # "gren" a tokenizer piece, "green" meant
    for row in read_jsonl(REGRESSION):
        for question in (row["question"], normalize_question(row["question"])):
            for is_known in (None, known):
                missing = _unsaid(row["pattern"], question_words(question, is_known=is_known))
                assert not missing, (question, row["pattern"], missing)


@pytest.mark.slow
def test_every_gold_pattern_of_the_dataset_is_allowed(dataset_dir):
    """Over the whole default dataset, only a typo that lands on another lexicon word ("back"
    for "black": not a misspelling by our reading) can leave a gold word out."""
    n = bad = 0
    for split in ("train", "test", "test_unseen_phrasing", "test_unseen_vocab"):
        for row in read_jsonl(dataset_dir / f"{split}.jsonl"):
            n += 1
            missing = _unsaid(row["pattern"], question_words(row["question"]))
            if missing:
                bad += 1
                assert all(w in default_vocabulary().words for m in missing for w in m.split()), (row["question"], missing)
    assert n > 20000 and bad <= 5, (n, bad)


def test_misspellings_are_replaced_and_real_words_kept():
    q = "How many sinnks do we have in the kitchen?"
    words = question_words(q)
    assert {"sink", "kitchen", "in", "the"} <= words and not {"sinnks", "sinnk"} & words
    # plural of a typo: the correction's singular joins ("claendars" -> "calendars" -> "calendar")
    assert "calendar" in question_words("How many claendars are on the wall?")
    # ... but not that plural: rule 4 makes names singular, and the lexicon knows this one's singular
    assert "calendars" not in question_words("How many claendars are on the wall?")
    # a real word the lexicon lacks stays beside its correction when the tokenizer knows it
    assert {"lamb", "lamp"} <= question_words("What color is the lamb?", is_known={"lamb"}.__contains__)
    assert "lamb" not in question_words("What color is the lamb?")  # no tokenizer: replaced
    # words far from the lexicon stay as said: a new kind of thing still parses
    assert {"theremin", "xylophone"} <= question_words("Is the theremin next to the xylophone?")


def test_a_compound_name_the_question_says_is_one_unit():
    """A name of the lexicon that has several words is one item: its words do not stand alone
    where the question says only the compound (docs/pattern-readings.md, "The question's own words")."""
    def allows(question, pattern):
        return not unsaid(parse(pattern), question_words(question))

    q = "is the white bluetooth speaker in the hallway off?"
    assert allows(q, "V2 hallway > V4 bluetooth speaker (white) > A state")
    assert not allows(q, "V2 hallway > V4 speaker (white, bluetooth) > A state")
    q = "count the chests of drawers on the ground floor."
    assert allows(q, "V1 ground floor > V3 chest of drawers > A count")
    assert not allows(q, "V1 ground floor > V3 drawer > A count")
    assert not allows(q, "V1 floor (ground) > V3 chest of drawers > A count")
    # said alone elsewhere in the question, the word stands alone there
    assert allows("is the cat on the cat bed asleep?", "V3 cat bed > V4 cat > A state")
    # "cardboard box" is also the material "cardboard" of a "box": both readings stay open
    assert allows("where is the cardboard box?", "V4 box (cardboard) > V3 ?")
    assert allows("where is the cardboard box?", "V4 cardboard box > V3 ?")
    # "ceiling light" overlaps the color "light gray": not held together
    assert allows("is the hallway ceiling light gray in color?", "V2 hallway > V3 ceiling > A color")
    assert allows("is the hallway ceiling light on?", "V2 hallway > V3 ceiling light > A state")
    # the grammars take the compound as one alternative of a name's items
    words = question_words("is the white bluetooth speaker in the hallway off?")
    assert is_valid("V2 hallway > V4 bluetooth speaker (white) > A state")
    assert re.fullmatch(regex(words), "V2 hallway > V4 bluetooth speaker (white) > A state")
    assert not re.fullmatch(regex(words), "V2 hallway > V4 speaker (white) > A state")
    assert '"bluetooth speaker"' in gbnf(words) and '"speaker"' not in gbnf(words)


def test_a_multiword_qualifier_value_is_one_unit():
    """A color, size, material or clothing of several words that names no thing ("faux leather",
    "speckled gray") is one qualifier: its words do not stand alone where only it says them."""
    def allows(question, pattern):
        return not unsaid(parse(pattern), question_words(question))

    q = "what is the color of the faux leather sectional in the living room?"
    assert allows(q, "V2 living room > V3 sectional (faux leather) > A color")
    assert not allows(q, "V2 living room > V3 sectional (faux) > A color")
    assert not allows("which room is the speckled gray worktop in?", "V3 worktop (speckled, gray) > V2 ?")
    # "light" is a thing (a lamp): "light gray" is not held, so "is the light gray?" still parses
    assert allows("is the light gray?", "V3 light > A color")
    # an answer value (a title, a note) is not a qualifier: "a horse" does not hide "horse"
    assert allows("is there a horse figurine on the shelf?", "V3 shelf > V4 horse figurine > A existence")


def test_plurals_possessives_and_casing():
    words = question_words("WHERE ARE THE PEOPLE'S SHELVES? Are the stairs, scissors and sofas clean",
                           is_known={"where"}.__contains__)
    assert {"person", "shelf", "stairs", "scissors", "sofa", "where"} <= words
    # the lexicon's plurals are left out (rule 4: names are singular); nouns said only in the
    # plural stay, and so does a plural word that a singular name says ("chest of drawers")
    assert not {"shelves", "sofas"} & words
    assert {"drawers", "drawer"} <= question_words("is the dresser's drawers open?")
    assert {"sofas", "sofa"} <= question_words("how many sofas?", Vocabulary(frozenset({"sofa"}), {}))
    assert "people's" in words and all(re.fullmatch(r"[a-z0-9][a-z0-9'-]*", w) for w in words)
    assert question_words("¿¡ 🙂 \x01 ???") == frozenset()


def test_whole_words_reads_both_space_markers():
    assert whole_words(["\u0120many", "\u2581sofa", "many", "\u0120Many", "\u0120", "\u0120t-shirt", "\u0120a b"]) \
        == {"many", "sofa", "t-shirt"}


def test_vocabulary_comes_from_the_lexicon():
    v = default_vocabulary()
    assert {"sofa", "couch", "shelves", "green", "sitting", "basement"} <= v.words
    assert v.singular["shelves"] == "shelf" and v.singular["people"] == "person"
    assert v.corrections("sofa") == frozenset() and v.corrections("sfoa") == {"sofa"}
    assert v.corrections("cat") == frozenset()  # too short to call anything an obvious misspelling
    tiny = Vocabulary(frozenset({"vase"}), {})
    assert tiny.corrections("vasse") == {"vase"} and tiny.corrections("vases") == frozenset()


@pytest.mark.slow
def test_the_regex_allows_only_the_questions_words():
    for row in list(read_jsonl(REGRESSION))[:200]:
        words = question_words(row["question"])
        rx = re.compile(regex(words))
        assert rx.fullmatch(row["pattern"]), row
        foreign = "zzyzx"
        assert foreign not in words
        p = parse(row["pattern"])
        bad = row["pattern"].replace(f"V{p.steps[0].level} {p.steps[0].name}", f"V{p.steps[0].level} {foreign}", 1)
        assert is_valid(bad) and not rx.fullmatch(bad), bad
        assert re.compile(regex()).fullmatch(bad)  # the free grammar takes any word


def test_said_relations_reads_the_lexicons_relation_words():
    """PATTERNS.md rule 6 through the lexicon: the words say the relation, a typo of four or
    more letters still says it, and a question with none says none."""
    assert said_relations("please, anything beside the plaster ceiling in the study?") == {"next to", "in"}
    assert said_relations("What's on top of the desk to the left of the bed?") == {"on", "left of"}
    assert said_relations("is the lamp over the oven on?") == {"above", "on"}  # "oven" one letter from "over": wider, harmless
    assert said_relations("what can you see cloose to the jacket?") == {"near"}  # "close to", one letter off
    assert said_relations("what is underneath it") == {"under"}
    assert said_relations("what color is the vase?") == frozenset()
    assert said_relations("what is the painting made of?") == frozenset()  # "in" inside a word says nothing


def test_gbnf_and_regex_take_only_the_relations_given():
    rx = re.compile(regex(relations={"next to", "in"}))
    assert rx.fullmatch("V2 study > V3 ceiling (plaster) > V3 ? (next to)")
    assert not rx.fullmatch("V2 study > V3 ceiling (plaster) > V3 ? (near)")
    assert re.compile(regex()).fullmatch("V2 study > V3 ceiling (plaster) > V3 ? (near)")
    assert 'relation ::= "in" | "next to"\n' in gbnf(relations={"next to", "in"})
    assert gbnf(relations=set()) == gbnf() and regex(relations=()) == regex()
    with pytest.raises(ValueError, match="not relations"):
        gbnf(relations={"beside"})


@pytest.mark.slow
def test_every_gold_relation_is_one_its_question_says(dataset_dir):
    """The served grammar allows only the relations the question says (``parse_relations``): a
    gold relation outside that set could not be written. Every split the generator writes."""
    seen = 0
    for path in [REGRESSION, *sorted(dataset_dir.glob("*.jsonl"))]:
        for row in read_jsonl(path):
            target = parse(row["pattern"]).target
            if getattr(target, "relation", None) is None:
                continue
            said = said_relations(normalize_question(row["question"]))
            assert not said or target.relation in said, (path.name, row["question"], row["pattern"])
            seen += 1
    assert seen > 2000


def test_gbnf_with_words_lists_them_and_falls_back_when_none():
    g = gbnf({"sofa", "living", "room"})
    assert 'saidword ::= "living" | "room" | "sofa"' in g and '"A " name' in g
    assert gbnf(set()) == gbnf() and "saidword" not in gbnf()
    assert '"living room"' in gbnf({"living room"})  # a compound name: one item of the names
    with pytest.raises(ValueError, match="not a pattern word"):
        gbnf({"two  spaces"})
    with pytest.raises(ValueError, match="not a pattern word"):
        gbnf({"Sofa"})


def _accepts(vocab, grammar: str, token_ids: list[int]) -> bool:
    """Whether llama.cpp's grammar sampler allows ``token_ids`` one after the other."""
    import math

    import llama_cpp as lc

    smpl = lc.llama_sampler_init_grammar(vocab, grammar.encode(), b"root")
    one = (lc.llama_token_data * 1)()
    try:
        for t in token_ids:
            one[0].id, one[0].logit, one[0].p = t, 1.0, 0.0
            arr = lc.llama_token_data_array(data=one, size=1, selected=-1, sorted=False)
            lc.llama_sampler_apply(smpl, arr)
            if one[0].logit == -math.inf:
                return False
            lc.llama_sampler_accept(smpl, t)
        return True
    finally:
        lc.llama_sampler_free(smpl)


@pytest.mark.slow
@pytest.mark.llama
def test_llama_cpp_takes_the_gold_and_refuses_a_foreign_name(tiny_random_gguf):
    """The GBNF under the real llama.cpp grammar engine, on the real Qwen2 tokenizer: each gold
    pattern is allowed token by token under its question's grammar; the same pattern with the
    model's favourite wrong name ("plant" for "houseplant", "stove" for "stovetop") is not."""
    from llama_cpp import Llama

    llm = Llama(str(tiny_random_gguf), vocab_only=True, verbose=False)
    vocab = llm._model.vocab

    def ids(text):
        return llm.tokenize(text.encode(), add_bos=False, special=False)

    rows = [json.loads(line) for line in REGRESSION.read_text().splitlines()][::12]
    for row in rows:
        grammar = gbnf(question_words(row["question"]), said_relations(row["question"]))
        assert _accepts(vocab, grammar, ids(row["pattern"])), row
    cases = [("Is the medium houseplant in the living room dry?", "V2 living room > V4 houseplant (medium) > A state",
              "V2 living room > V4 plant (medium) > A state"),
             ("Is the knob on the stovetop made of glass?", "V3 stovetop > V3 knob > A material",
              "V3 stove > V3 knob > A material"),
             ("How many sinnks do we have in the kitchen?", "V2 kitchen > V3 sink > A count",
              "V2 kitchen > V3 sinnk > A count")]
    for question, gold, wrong in cases:
        g = gbnf(question_words(question))
        assert _accepts(vocab, g, ids(gold)) and not _accepts(vocab, g, ids(wrong)), question
        assert _accepts(vocab, gbnf(), ids(wrong))  # the free grammar would have let it through
    # the relation: "beside" says next to, and nothing says near
    question = "Please, anything beside the plaster ceiling in the study?"
    gold, wrong = "V2 study > V3 ceiling (plaster) > V3 ? (next to)", "V2 study > V3 ceiling (plaster) > V3 ? (near)"
    g = parse_grammar(normalize_question(question), "question")
    assert _accepts(vocab, g, ids(gold)) and not _accepts(vocab, g, ids(wrong))
    assert _accepts(vocab, parse_grammar(question, "free"), ids(wrong))


def test_the_speller_replaces_a_typo_only_when_one_real_word_is_that_near():
    lexicon = Vocabulary(frozenset({"sink", "sinks", "cushion", "amber", "floor", "color"}), {})
    speller = Speller(lexicon, frozenset({"number", "lamb", "the", "where", "there", "many"}) | lexicon.words)
    assert speller("how many sinnks are there? wherre is the cusihon?") == "how many sinks are there? where is the cushion?"
    # ambiguous (amber / number, color / floor), real ("lamb"), short, or not all letters: as typed
    assert speller("the nmber of the cloor lamb teh 4sinks sinnk's") == "the nmber of the cloor lamb teh 4sinks sinnk's"
    assert speller(speller("wherre")) == "where" and speller.word("sinnks") == "sinks"
    assert speller("sinnks" * 100) == "sinnks" * 100  # no real word is that long: not even looked up


@pytest.mark.slow
def test_every_gold_pattern_survives_the_speller(dataset_dir):
    """Over the whole default dataset, correcting the question before the model reads it keeps
    every gold word but those of the typos that land on a real word ("back" for "black", as in
    test_every_gold_pattern_of_the_dataset_is_allowed), and it changes a few percent of the
    questions, not most of them."""
    n = changed = 0
    for split in ("train", "test", "test_unseen_phrasing", "test_unseen_vocab"):
        for row in read_jsonl(dataset_dir / f"{split}.jsonl"):
            n += 1
            read = normalize_question(row["question"])
            changed += read != " ".join(row["question"].lower().split())
            missing = _unsaid(row["pattern"], question_words(read))
            assert missing <= {"black"}, (row["question"], read, missing)
    assert 0.01 < changed / n < 0.06, (changed, n)


def test_the_real_words_file_is_what_the_shipped_tokenizers_hold_whole(qwen2_tokenizer_dir, smollm2_dir):
    assert REAL_WORDS_FILE.read_text(encoding="ascii").split() == build_real_words(
        [qwen2_tokenizer_dir / "tokenizer.json", smollm2_dir / "tokenizer.json"])
    assert default_speller().real >= {"lamb", "where", "selves"} and not {"sinnks", "wherre"} & default_speller().real
