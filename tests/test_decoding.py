"""ecqa.decoding: the choosers, the contexts and slots, the drafts and the decode loop that the evaluation and the server share."""

from __future__ import annotations

import math

import pytest

from ecqa.decoding.contexts import LLAMA_CPP_VERSION, KVSlot, check_llama_cpp, end_of_generation
from ecqa.decoding.drafting import DRAFT_YIELD, Drafter, choose_draft, choose_fast_forward, lookup_draft
from ecqa.decoding.grammars import Greedy
from ecqa.decoding.loop import greedy_decode, relevel
from ecqa.prompts import parse_messages
from ecqa.readings import NAMES, Redo, bind
from ecqa.readings.places import level_redo, place_redo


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


def test_fast_forward_is_on_where_a_pass_over_two_tokens_costs_less_than_two_over_one():
    assert choose_fast_forward({1: 9.9, 2: 14.8, 3: 19.8})  # the AVX2 host: 1.5x
    assert not choose_fast_forward({1: 6.3, 2: 27.2})  # the AVX-512 host of issue 45: 4.3x
    assert not choose_fast_forward({1: 10.0, 2: 19.5})  # within the margin: off, the plainer path
    with pytest.raises(ValueError, match="over 1 and 2 tokens"):
        choose_fast_forward({1: 10.0})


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
        return _chars(written[_text(forced)]), "stop", {}

    checks = {"place": lambda t: place_redo(t, {"upstairs": 1}), "level": lambda t: level_redo(t, {"kid": 4}.get)}
    out, reason, made, _ = relevel(_chars("V4 kid > A state"), "stop", _text, _chars, redecode, checks)
    # the storey went in with its name, then the lexicon's level of "kid" was put back where the model strayed
    assert (_text(out), reason, made) == ("V1 upstairs > V4 kid > A state", "stop", ["place", "level"])
    # a fix is tried once: two checks that undo each other (a lexicon that calls the kitchen V3)
    # stop after each has been tried, rather than going round
    calls = []
    after = {"V2 kitchen": " > V3 cupboard > A colour", "V3": " kitchen > V3 cupboard > A colour"}

    def model(forced):
        calls.append(_text(forced))
        return _chars(after[_text(forced)]), "stop", {}

    checks = {"place": lambda t: place_redo(t, {"kitchen": 2}),
              "level": lambda t: level_redo(t, {"kitchen": 3, "cupboard": 3}.get)}
    out, _, made, _ = relevel(_chars("V3 cupboard > A colour"), "stop", _text, _chars, model, checks)
    assert _text(out) == "V3 kitchen > V3 cupboard > A colour" and calls == ["V2 kitchen", "V3"]
    assert made == ["place", "level"]


def test_relevel_keeps_the_choices_before_a_fix_and_takes_the_redone_pass_after_it():
    """The fixed answer's choices: the model's before the fix, none for the text the reading
    wrote, the redone pass's after it (by position in the answer)."""
    answer = "V4 kid > A state"
    before = {0: -0.1, 1: -0.5, 3: -0.2, 9: -0.7}  # position 1 is the "4" the level reading changes

    def redecode(forced):
        assert _text(forced) == "V3"
        return _chars(" kid > A state"), "stop", {3: -0.05, 9: -0.3, len(answer): -0.01}

    out, _, made, choices = relevel(_chars(answer), "stop", _text, _chars, redecode,
                                    {"level": lambda t: level_redo(t, {"kid": 3}.get)}, choices=before)
    assert (_text(out), made) == ("V3 kid > A state", ["level"])
    assert choices == {0: -0.1, 3: -0.05, 9: -0.3, len(answer): -0.01}
    # no fix: the choices as they were
    assert relevel(_chars(answer), "stop", _text, _chars, redecode, {}, choices=before)[3] == before


def test_relevel_keeps_the_answer_when_a_fix_cannot_be_made():
    checks = {"place": lambda t: place_redo(t, {"upstairs": 1}), "level": lambda t: level_redo(t, {"kid": 4}.get)}
    place = {"place": checks["place"]}
    # the grammar refuses the place: the level fix still runs
    calls = []

    def refuses_the_place(forced):
        calls.append(_text(forced))
        return None if _text(forced).startswith("V1") else (_chars(" kid > A state"), "stop", {})

    out, reason, made, _ = relevel(_chars("V3 kid > A state"), "stop", _text, _chars, refuses_the_place, checks)
    assert (_text(out), reason, made) == ("V4 kid > A state", "stop", ["level"])
    assert calls == ["V1 upstairs", "V4"]
    # a redone answer cut off at the token limit: the answer before it stands
    out, reason, made, _ = relevel(_chars("V4 kid > A state"), "stop", _text, _chars,
                                lambda forced: (_chars(" > V4 kid > V4 kid > V4"), "length", {}), place)
    assert (_text(out), reason, made) == ("V4 kid > A state", "stop", [])
    # a tokenizer that writes its own space before a text: the fallback (the digit alone) is
    # forced, where it tokenizes as written
    seen = []

    def spaced(text):
        return _chars(text if text.isdigit() else f" {text}")

    relevel(_chars("V4 kid > A state"), "stop", _text, spaced,
            lambda forced: seen.append(_text(forced)) or (_chars(" upstairs > V4 kid > A state"), "stop", {}), place)
    assert seen == ["V1"]
    # tokens that do not split where the fix goes: nothing forced
    seen.clear()
    v4 = 0x10000  # one token for "V4"

    def joined(ids):
        return "".join("V4" if i == v4 else chr(i) for i in ids)

    out, _, made, _ = relevel([v4, *_chars(" kid > A state")], "stop", joined, _chars,
                           lambda forced: seen.append(forced) or ([], "stop", {}), place)
    assert seen == [] and made == []
    # a fix whose redone answer is the answer again is not made (nor counted)
    out, _, made, _ = relevel(_chars("V4 kid > A state"), "stop", _text, _chars,
                           lambda forced: (_chars(" kid > A state"), "stop", {}),
                           {"level": lambda t: Redo(1, "4")})
    assert _text(out) == "V4 kid > A state" and made == []


@pytest.mark.parametrize("question, answer, written, served, made", [
    # the misnamed storey put in, the model writing on after it
    ("are any of the windows open upstairs", "V1 open upstairs > V3 window > A state",
     {"V1 upstairs": " > V3 window > A state"}, "V1 upstairs > V3 window > A state", ["place"]),
    # the storey left out put in, then the query put at the tv's level
    ("what is next to the tv upstairs", "V3 tv > V4 ? (next to)",
     {"V1 upstairs": " > V3 tv > V4 ? (next to)", "V1 upstairs > V3 tv > V3 ? (next to)": ""},
     "V1 upstairs > V3 tv > V3 ? (next to)", ["place", "query level"]),
    # the attribute a yes/no question tests by its value
    ("is the kettle on", "V4 kettle > A existence", {"V4 kettle > A state": ""}, "V4 kettle > A state", ["tested"]),
    # a name in the plural made singular, the model writing on after it
    ("how many cushions are on the sofa", "V3 sofa > V4 cushions > A count",
     {"V3 sofa > V4 cushion >": " A count"}, "V3 sofa > V4 cushion > A count", ["plural"]),
])
def test_the_readings_run_coarse_to_fine_and_relevel_makes_them_all(question, answer, written, served, made):
    """The served checks on a scripted model: what it writes after each forced beginning."""
    from ecqa.lexicon import load_lexicon

    checks = bind(question, load_lexicon())
    assert tuple(checks) == NAMES
    out, reason, fixes, _ = relevel(_chars(answer), "stop", _text, _chars,
                                 lambda forced: (_chars(written[_text(forced)]), "stop", {}), checks)
    assert (_text(out), reason, fixes) == (served, "stop", made)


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

    gen = LlamaModel(tiny_chat_gguf, n_threads=1, max_tokens=24, draft=0, grammar="none", readings="none")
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

    gen = LlamaModel(tiny_chat_gguf, n_threads=1, max_tokens=12, draft=0, grammar="none", readings="none")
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
    from ecqa.decoding.grammars import GreedyGrammar
    from ecqa.inference.llama import LlamaModel

    gen = LlamaModel(tiny_chat_gguf, n_threads=1, max_tokens=24, draft=0, readings="none")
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


