"""Prompt-lookup drafts (:class:`Drafter`) and whether they pay on this host: a pass over several
tokens timed against a pass over one (:func:`auto_draft`), as ``prompt_lookup: auto`` decides;
and from the same timing whether writing the grammar's forced tokens in the next pass pays
(:func:`choose_fast_forward`, ``fast_forward: auto``)."""

from __future__ import annotations

import statistics
import time
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the slots load llama.cpp's ctypes and numpy; the settings need DEFAULT_DRAFT alone
    from ecqa.decoding.contexts import KVSlot

# Draft tokens per pass at most. Whether drafting pays depends on the host: on the AVX-512 hosts
# a pass over 2-4 tokens of SmolLM2 Q4_K_M cost about what a pass over one did (22-29 ms against
# 22); on an AVX2 host a pass over 2 tokens cost 1.4x a pass over one and over 4 tokens 2-3x, and
# drafting was slower than plain decoding. Hence :func:`choose_draft`, timed where it runs.
DEFAULT_DRAFT = 3



# Tokens written per pass with k draft tokens (k=0: one), what the tuned SmolLM2 demo model's
# answers to the regression questions gave with this Drafter (14.3 passes per pattern without
# drafts; 10.5, 9.1 and 8.9 with 1, 2 and 3). Patterns copy the question's words and repeat
# " > V3"-like steps, so a pattern parser of another size should not fall far from these.
DRAFT_YIELD = {0: 1.0, 1: 1.36, 2: 1.57, 3: 1.61}



def lookup_draft(sequence: list[int], n_draft: int, min_ngram: int = 1, max_ngram: int = 3) -> list[int]:
    """Prompt lookup: the ``n_draft`` tokens that followed the latest earlier occurrence of the
    sequence's last ``max_ngram`` (down to ``min_ngram``) tokens."""
    n = len(sequence)
    for size in range(min(max_ngram, n - 1), min_ngram - 1, -1):
        tail = sequence[n - size:]
        for start in range(n - size - 1, -1, -1):
            if sequence[start:start + size] == tail:
                return sequence[start + size:start + size + n_draft]
    return []



class Drafter:
    """Draft tokens for speculative decoding, from two sources (llama.cpp's lookup decoding
    uses the same pair): the sequence itself (prompt lookup: a pattern copies the question's
    words), and a table of which token followed which one or two tokens in the answers this
    drafter has learned (a pattern's " > V3" and " > A" steps repeat across requests, not
    within a question). A wrong guess costs little where one pass over 2-4 tokens costs about as
    much as a pass over one (the AVX-512 hosts; not the AVX2 one, hence ``auto_draft``), and
    verification keeps the output exactly greedy."""

    def __init__(self, n_draft: int, max_keys: int = 1 << 16):
        self.n_draft, self.max_keys = n_draft, max_keys
        self.next: dict[tuple[int, ...], dict[int, int]] = {}

    def learn(self, answer: list[int], context: list[int] = ()) -> None:
        """Count what followed what in ``answer``; ``context`` (the prompt's last tokens, the same
        for every request of a task) lets the table guess an answer's first tokens too."""
        if len(self.next) > self.max_keys:  # a bound on memory for a server that runs for weeks
            self.next.clear()
        seq = [*context[-2:], *answer]
        for i in range(max(1, len(seq) - len(answer)), len(seq)):
            for key in (tuple(seq[max(0, i - 2):i]), (seq[i - 1],), ()):
                counts = self.next.setdefault(key, {})
                counts[seq[i]] = counts.get(seq[i], 0) + 1

    def _table(self, sequence: list[int], n: int) -> list[int]:
        out, seq = [], list(sequence[-2:])
        while len(out) < n:
            counts = self.next.get(tuple(seq[-2:])) or self.next.get((seq[-1],))
            if not counts:
                if out or not self.next.get(()):
                    break
                counts = self.next[()]  # an unseen token (a new name, mostly): what follows most tokens
            token = max(counts, key=counts.get)
            out.append(token)
            seq.append(token)
        return out

    def draft(self, sequence: list[int], n: int) -> list[int]:
        n = min(n, self.n_draft)
        if n <= 0:
            return []
        return lookup_draft(sequence, n, min_ngram=2) or self._table(sequence, n)



def pass_costs(slot: KVSlot, context: list[int], sizes, repeats: int = 7, all_logits: bool = True) -> dict[int, float]:
    """Median seconds of one pass over ``n`` tokens for each ``n`` in ``sizes``, appended to
    ``context`` (a real prompt, so the attention spans what a request's does) in ``slot``,
    whose cache is empty afterwards. With the logits after each of the ``n`` tokens (a draft's
    pass checks every one), or with ``all_logits=False`` after the last only (fast forward's:
    the forced tokens are not chosen). On a 135M model the second row of logits is a tenth of a
    pass: 2.7 ms of 24.1 on an AVX2 host."""

    n_max = max(sizes)
    if len(context) <= n_max or len(context) >= slot.n_ctx:
        raise ValueError(f"a context of {len(context)} tokens cannot time passes over {n_max}")
    head, tail = context[:-n_max], context[-n_max:]
    slot.keep(0)
    slot.eval(head)
    times: dict[int, list[float]] = {n: [] for n in sizes}
    for _ in range(repeats):  # interleaved, so a burst of load on the host falls on every size
        for n in sizes:
            slot.keep(len(head))
            t = time.perf_counter()
            slot.eval(tail[:n], n_logits=n if all_logits else 1)
            times[n].append(time.perf_counter() - t)
    slot.keep(0)
    return {n: statistics.median(ts) for n, ts in times.items()}



def choose_draft(costs: dict[int, float], yields: dict[int, float] = DRAFT_YIELD, margin: float = 0.05) -> int:
    """The number of draft tokens (0: none) that writes the most tokens per second, given the
    time of a pass over ``n`` tokens (``costs[n]``; k drafts make a pass over k+1) and the
    tokens written per pass with k drafts (``yields[k]``). Drafting must win by ``margin``:
    a tie is noise, and plain decoding is the simpler path."""
    rate = {k: y / costs[k + 1] for k, y in yields.items() if k + 1 in costs}
    best = max(rate, key=rate.get)
    return best if best == 0 or rate[best] > rate[0] * (1 + margin) else 0



def choose_fast_forward(costs: dict[int, float], margin: float = 0.05) -> bool:
    """Whether the tokens the grammar forces should be written without a pass of their own and
    evaluated in the next pass with the token before them (``greedy_decode``'s fast forward).
    A forced run is a token or two (the "V" that opens a pattern, the rest of a word once
    begun): one forced token written this way turns two passes over one token into one pass
    over two, which pays where ``costs[2] < 2 * costs[1]``, by ``margin``: ``costs`` as fast
    forward's passes run, one row of logits (:func:`pass_costs` with ``all_logits=False``). On
    an AVX2 host (2026-12-25) a pass over 2 tokens cost 1.72x one so (1.93x with both rows, which
    turned it off) and the answers took 0.95x the time with it
    (``benchmarks/fast_forward_cost.py``); on an AVX-512 host it cost 2.46x (36.1 against 14.7
    ms), so off, where on and off were within the noise (paired median 0.997)."""
    if 1 not in costs or 2 not in costs:
        raise ValueError(f"fast forward is chosen from the passes over 1 and 2 tokens; timed: {sorted(costs)}")
    return costs[2] < 2 * costs[1] * (1 - margin)



def auto_draft(slot: KVSlot, context: list[int], most: int = DEFAULT_DRAFT) -> tuple[int, dict[int, float]]:
    """The draft length for this host (``prompt_lookup: auto``), at most ``most``: passes over 1
    to ``most + 1`` tokens timed after ``context`` in ``slot`` (about half a second), then
    :func:`choose_draft`. Lengths past :data:`DRAFT_YIELD`'s are not tried: nothing says they
    would write more per pass. Returns the length (0: no drafts) and the seconds per pass over n
    tokens."""
    most = min(most, max(DRAFT_YIELD))
    costs = pass_costs(slot, context, range(1, most + 2))
    return choose_draft(costs), costs
