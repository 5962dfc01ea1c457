"""The decode loop: greedy under a chooser, drafts verified in one batch, the forced tokens written
in the next pass (:func:`greedy_decode`), and an answer redone where it breaks a reading
(:func:`relevel`, the readings of ``ecqa.readings``)."""

from __future__ import annotations

import time

from ecqa.decoding.contexts import KVSlot
from ecqa.decoding.drafting import Drafter


def relevel(tokens: list[int], reason: str, detokenize, tokenize, redecode, checks: dict,
            max_fixes: int = 6, choices: dict[int, float] | None = None
            ) -> tuple[list[int], str, list[str], dict[int, float]]:
    """The answer redone where ``checks`` (the readings of its question, by name:
    :func:`ecqa.readings.bind`) find it breaks a reading of the contract that the lexicon or the
    question settles (``readings: all``).

    A greedy parser chooses a node's level before its name, and a 135M model sometimes writes a
    name it knows at the wrong level ("V3 speaker"), drops a storey or a room the question names
    ("are the kids awake upstairs" -> ``V4 kid > A state``: rule 3 names what the question
    mentions, a storey is a V1 node by rule 7, a room word a V2 node by rule 4), keeps the value a
    yes/no question tests as a qualifier or asks another attribute ("hob on?" -> ``A existence``),
    writes a name in the plural, leaves out the thing another is placed by ("the controllers next
    to the xbox"), answers a "what colour", "how many" or "what does it say" question with
    another target, or puts a query at another level than rule 6. The first check that returns a :class:`~ecqa.readings.Redo` not
    tried before is made: the answer's tokens up to its ``pos``, the tokens of its ``text``
    (``tokenize(text) -> ids``; its ``fallback`` where they do not detokenize as written), then
    ``redecode(forced)`` (greedy again, under the grammar, from the cache), so the model writes
    the rest of the pattern after it rather than having its text patched. ``redecode(forced) ->
    (tokens after forced, reason, choices)``, or None when the grammar refuses the forced tokens;
    ``choices`` (``ecqa.decoding.grammars.Choices``, by position in the answer) are the model's
    in the answer, and the fixed answer's are those before the fix and those of the pass after it:
    the text a reading wrote is no choice of the model's. A fix that cannot be made (the tokens do not split at ``pos``, the
    grammar refuses, the redone answer would not end with "stop" or is the answer again) leaves
    the answer as it was, and the other checks go on. ``max_fixes``: six, as one fix can undo
    another that the next pass makes again (a storey put in, the model wrote an offered room
    back as a node). Returns the tokens, the finish reason, the names of the checks whose
    fixes were made, in order, and the answer's choices.
    """
    made, tried = [], set()
    choices = dict(choices or {})
    while len(made) < max_fixes and reason == "stop":
        text = detokenize(tokens)
        for name, check in checks.items():
            redo = check(text)
            if redo is None or (text[:redo.pos], redo.text) in tried:
                continue
            tried.add((text[:redo.pos], redo.text))  # a fix is tried once: if the model undoes it, its answer stands
            j = next((k for k in range(len(tokens) + 1) if len(detokenize(tokens[:k])) >= redo.pos), None)
            if j is None or detokenize(tokens[:j]) != text[:redo.pos]:
                continue  # the tokens do not split there
            forced = None
            for written in (redo.text, redo.fallback):
                ids = tokens[:j] + tokenize(written) if written else None
                # a tokenizer that puts a space of its own before a text would write "V1  upstairs"
                if ids is not None and detokenize(ids) == text[:redo.pos] + written:
                    forced = ids
                    break
            more = redecode(forced) if forced is not None else None
            # refused, cut off, or the same answer again: the answer before it stands
            if more is None or more[1] != "stop" or detokenize(forced + more[0]) == text:
                continue
            tokens, reason = forced + more[0], more[1]
            choices = {k: v for k, v in choices.items() if k < j} | more[2]
            made.append(name)
            break
        else:
            break
    return tokens, reason, made, choices



def redecoder(slot: KVSlot, prompt: list[int], new_chooser, is_stop, max_tokens: int, deadline: float,
              drafter: Drafter | None = None, fast_forward: bool = True):
    """``redecode(forced)`` for :func:`relevel`: greedy decoding of ``prompt`` + ``forced`` with a
    fresh chooser that has accepted ``forced`` (None if its grammar refuses them), and that
    chooser's choices; what follows the common prefix is all that is evaluated, so redoing a node
    costs the passes after it."""

    def redecode(forced: list[int]):
        if len(forced) >= max_tokens:
            return None
        chooser = new_chooser()
        try:
            for t in forced:
                if not chooser.allows(t):
                    return None
                chooser.accept(t)
            out, reason = greedy_decode(slot, prompt + forced, chooser, is_stop, max_tokens - len(forced), deadline,
                                        drafter, fast_forward=fast_forward)
            return out, reason, dict(chooser.choices)
        finally:
            chooser.close()

    return redecode



def common_prefix(a: list[int], b: list[int]) -> int:
    """The length of the longest common prefix of ``a`` and ``b``."""
    n = 0
    for x, y in zip(a, b):
        if x != y:
            break
        n += 1
    return n



def greedy_decode(slot: KVSlot, prompt: list[int], chooser, is_stop, max_tokens: int, deadline: float,
                  drafter: Drafter | None = None, done=None, fast_forward: bool = True) -> tuple[list[int], str]:
    """Greedy decoding of ``prompt`` in ``slot``: the tokens written and the finish reason
    ("stop": an end-of-generation token, not included; "length"; "deadline").

    Only the prompt after the slot's common prefix is evaluated (its last token at least, for
    the logits). With ``fast_forward``, the tokens the grammar allows alone (``chooser.forced()``: the
    "V" that opens a pattern, the rest of a word once begun) are written without a choice and
    go into the next pass together with the token before them: one pass, and one row of
    logits, for the run. With a ``drafter``, each pass (the prompt's included) also evaluates
    the tokens it guesses come next, and keeps those the model would have written itself,
    checked one by one with ``chooser`` (greedy, under the grammar or not). Either way the output
    is the plain greedy output, in fewer passes (up to float rounding: a batch runs other kernels
    than one token, so a near tie can fall the other way; 1 of 60 regression questions differed
    with drafts on SmolLM2). ``done(tokens)``: true when the answer cannot go on (a perception
    class under its grammar), which saves the pass that would only write the end-of-turn token.
    """
    if not prompt or len(prompt) >= slot.n_ctx:
        raise ValueError(f"the prompt is {len(prompt)} tokens; the context holds {slot.n_ctx}")
    max_tokens = min(max_tokens, slot.n_ctx - len(prompt))
    slot.keep(min(common_prefix(slot.tokens, prompt), len(prompt) - 1))
    out: list[int] = []

    def finish(reason: str, n_cached: int) -> tuple[list[int], str]:
        # the cache past what was written is a void draft (forced tokens write past a draft too)
        slot.keep(min(n_cached, common_prefix(slot.tokens, prompt + out)))
        if drafter and reason == "stop":
            drafter.learn(out, prompt)
        return out, reason

    def write(t: int) -> tuple[list[int], str] | None:
        """Write ``t``; the result if the answer ends with it."""
        chooser.accept(t)
        out.append(t)
        if done is not None and done(out):
            return finish("stop", len(prompt) + len(out) - 1)
        if len(out) >= max_tokens:
            return finish("length", len(prompt) + len(out) - 1)
        return None

    def write_forced() -> tuple[list[int], str] | bool | None:
        """Write what the grammar forces: the result if the answer ends, True if any was written."""
        run = chooser.forced() if fast_forward else []
        for t in run:
            if is_stop(t):
                return finish("stop", len(prompt) + len(out))
            if (end := write(t)) is not None:
                return end
        return bool(run)

    if isinstance(end := write_forced(), tuple):
        return end
    while True:
        # what the cache lacks: the prompt after the common prefix, then the tokens written since
        # the last pass (all of prompt + out if a cache that cannot drop a tail had to start over)
        pending = (prompt + out)[len(slot.tokens):]
        while len(pending) > slot.n_batch:  # longer than a batch: the head in batch-sized passes
            slot.eval(pending[:slot.n_batch])
            pending = pending[slot.n_batch:]
        room = min(max_tokens - len(out) - 1, slot.n_ctx - len(slot.tokens) - len(pending), slot.n_batch - len(pending))
        draft = drafter.draft(prompt + out, room) if drafter and room > 0 else []
        rows = slot.eval(pending + draft, n_logits=1 + len(draft))
        # slot.tokens: prompt, out, then the draft; rows[i] follows the i-th token before the draft's end
        for i, row in enumerate(rows):
            t = chooser.choose(row)
            if is_stop(t):
                return finish("stop", len(prompt) + len(out))
            if (end := write(t)) is not None:
                return end
            if isinstance(end := write_forced(), tuple):
                return end
            if end or (i < len(draft) and t != draft[i]):
                break  # forced tokens follow, or the model disagrees with the draft: the rest of it is void
        if time.monotonic() > deadline:
            return finish("deadline", len(prompt) + len(out) - 1)
        # the cache: what agrees with the prompt and out[:-1], so the next pass has a token to evaluate
        slot.keep(min(len(prompt) + len(out) - 1, common_prefix(slot.tokens, prompt + out)))
