"""Surface variety that users bring and that never changes the pattern: casing, punctuation,
politeness, contractions, typos and afterthoughts (:func:`add_noise`, at :class:`NoiseRates`),
and other spellings (:func:`respell`)."""

from __future__ import annotations

import random
import re
from dataclasses import dataclass

from ecqa.datagen.phrases import Written
from ecqa.pattern import Attribute, Node, Pattern
from ecqa.words import default_speller, real_words

POLITE_PREFIX = (["Hey robot, ", "Robot, ", "Please, ", "Excuse me, ", "Quick question: ", "Hi! ", "Um, ", "Ok so ",
                  "So ", "Sorry, ", "One more thing: ", "Hey, ", "Uh, quick one: "],
                 ["Yo bot, ", "Sorry to bother you, but ", "Hello there. "])
POLITE_SUFFIX = ([" please", ", thanks", ", thank you"], [" if you don't mind", ", cheers"])
CONTRACTIONS = [(r"^What is ", "What's "), (r"^Where is ", "Where's "), (r"^Where are ", "Where're "),
                (r"^How is ", "How's "), (r"\bis not\b", "isn't"), (r"^What are ", "What're "),
                (r"\bI would\b", "I'd"), (r"\bthere is\b", "there's")]


def respell(written: Written, spellings: dict[str, str], rng: random.Random, rate: float) -> Written:
    """British spellings, at ``rate``: each word of ``spellings`` the question says takes its
    other form in the question and, where the pattern says it too, in the pattern (rule 4:
    the question's own word). "What color is the gray mug?" -> "What colour is the grey mug?",
    ``V4 mug (grey) > A colour``; an attribute the question does not say stays as it is."""
    said = {w for w in re.findall(r"[a-z]+", written.question.lower()) if w in spellings}
    if not said or rng.random() >= rate:
        return written

    def swap(text: str) -> str:
        return " ".join(spellings[w] if w in said else w for w in text.split(" "))

    def swap_case(m: re.Match) -> str:
        word = spellings[m.group(0).lower()]
        return word[0].upper() + word[1:] if m.group(0)[0].isupper() else word

    question = re.sub(r"\b(" + "|".join(sorted(said)) + r")\b", swap_case, written.question, flags=re.IGNORECASE)
    p = written.pattern
    steps = tuple(Node(n.level, swap(n.name), tuple(swap(q) for q in n.qualifiers)) for n in p.steps)
    target = Attribute(swap(p.target.name), p.target.perception) if isinstance(p.target, Attribute) else p.target
    return Written(question, Pattern(steps, target), written.answer, written.template)


TYPO_MIN_LETTERS = 4  # "how mnay beds": people slip on short words too


def typo(word: str, rng: random.Random) -> str:
    """An obvious misspelling: a dropped, doubled or swapped letter (never the first)."""
    if len(word) < TYPO_MIN_LETTERS or not word.isalpha():
        return word
    i = rng.randrange(1, len(word) - 1)
    op = rng.choice(["drop", "double", "swap"])
    if op == "drop":
        return word[:i] + word[i + 1:]
    if op == "double":
        return word[:i] + word[i] + word[i:]
    return word[:i] + word[i + 1] + word[i] + word[i + 2:]


# Afterthoughts people add after the question; their words are no part of the pattern.
REMARKS = ["I can't remember.", "I need it for work.", "The kids keep asking.", "We've got guests coming.",
           "I want to paint it.", "My sister wants to know.", "It was there this morning.", "I'm in a hurry.",
           "Thanks a lot.", "Just curious.", "I think someone moved it.", "The plumber asked.",
           "I'm making a list for the shop.", "My back hurts too much to go and look.", "Sorry, I'm in the car.",
           "I don't want to wake anyone.", "It's for the insurance form.", "We're tidying up today.",
           "The cat might have knocked it over.", "I'll check later if you can't see.",
           # ... and some that name people and things of their own, which the pattern leaves out
           "The man from the shop is collecting it.", "My daughter wants it back.", "The plumber is coming at noon.",
           "It was on the table this morning.", "The kids left it there.", "Grandma is asking.",
           "The dog keeps barking at it.", "I'm looking for my glasses too.", "The carer needs to know.",
           "We've got visitors in the lounge.", "My husband says it's in the garage."]
CHAT = [(r"(?i)\b(what|where|who|that|it|there|here|how|i|you|we|they|he|she|don|can|isn|aren|didn|won)'(s|re|ll|ve|d|m|t)\b",
         r"\1\2"), (r"\byou\b", "u"), (r"\bare\b", "r"), (r"\bright now\b", "rn"), (r"\bplease\b", "pls")]


def add_noise(q: str, rng: random.Random, noise: NoiseRates, held: bool) -> str:
    """Casing, punctuation, politeness, contractions, typos, chat spellings and afterthoughts,
    at the configured rates."""
    if rng.random() < noise.contraction:
        for pat, rep in CONTRACTIONS:
            q = re.sub(pat, rep, q)
    if rng.random() < noise.chat:  # "wheres", "whats": apostrophes dropped first, then chat words
        for pat, rep in CHAT[:1 + rng.randrange(len(CHAT))]:
            q = re.sub(pat, rep, q)
    if rng.random() < noise.typo:
        words = q.split(" ")
        idx = [i for i, w in enumerate(words) if len(w) >= TYPO_MIN_LETTERS and w.isalpha()]
        # people who type one slip often type two ("is the bak door lockd")
        for i in rng.sample(idx, min(len(idx), 2 if rng.random() < 0.3 else 1)):
            wrong = typo(words[i], rng)
            # a "typo" that spells another word ("back" for "black") is no obvious misspelling,
            # nor is one the server's speller cannot take back ("teethes": teethe? teethers?)
            if wrong.lower() not in real_words() and default_speller().word(wrong.lower()) == words[i].lower():
                words[i] = wrong
        q = " ".join(words)
    if rng.random() < noise.politeness:
        if rng.random() < 0.6:
            prefix = rng.choice(POLITE_PREFIX[1 if held else 0])
            q = prefix + q[0].lower() + q[1:]
        else:
            end = q[-1] if q[-1] in "?." else ""
            q = q[: len(q) - len(end)] + rng.choice(POLITE_SUFFIX[1 if held else 0]) + end
    if rng.random() < noise.punctuation:
        q = q.rstrip("?.") + rng.choice(["", "", "??", ".", " ?", "?!"])
    if not held and rng.random() < noise.remark:
        q = q + " " + rng.choice(REMARKS)
    r = rng.random()
    if r < noise.lowercase:
        q = q.lower()
    elif r < noise.lowercase + noise.uppercase:
        q = q.upper()
    return q


@dataclass(frozen=True)
class NoiseRates:
    british: float = 0.25  # a question's words of lexicon.spellings in their British form (respell)
    chat: float = 0.1  # "wheres", "r u", "rn"
    remark: float = 0.08  # an afterthought after the question ("I need it for work.")
    contraction: float = 0.3
    typo: float = 0.05
    politeness: float = 0.15
    punctuation: float = 0.15
    lowercase: float = 0.15
    uppercase: float = 0.02

    def validate(self) -> None:
        for name, value in vars(self).items():
            if not 0.0 <= value <= 1.0:
                raise ValueError(f"noise.{name}: {value} is not a probability in [0, 1]")
        if self.lowercase + self.uppercase > 1.0:
            raise ValueError("noise.lowercase + noise.uppercase must be at most 1")
