# The words that name no thing, by kind: the one list of them. The readings (ecqa.readings), the
# planner (ecqa.planner.tools, .answers, .reading), the question's-words grammar (ecqa.words) and
# the generator (ecqa.datagen) read them through ecqa.lexicon.load_function_words(), which checks
# this file at load: each kind named below and no other, each a list of distinct lowercase words.
# A kind's order is the order the generator picks from it: reordering one changes the data.
#
# PATTERNS.md rules 4 and 5 drop articles, prepositions, determiners and quantifiers from names
# and qualifiers; rule 4 drops the owner ("my mug": the owner is no node).

articles: [a, an, the]
owners: [my, our, your]  # the speaker's or the listener's (the generator's "my keys")
possessives: [his, her, its, their]
demonstratives: [this, that, these, those]
quantifiers: [some, any, all, both, most, every, each, many, much]
pronouns: [i, me, we, you, they, them, him, it]
place_adverbs: [there, here]
prepositions: [of, in, at, by, to, from, for, with, into, onto]
conjunctions: [and, or]
auxiliaries: [is, are, was, were, be, been, do, does, did, has, have, had]
# "can" is also a thing ("the shelf with the can"): a reader that drops function words keeps it
modals: [may, might, could, would, should, will, can]
question_words: [what, which, who, where, how]
# storeys and a whole's alike parts are counted so (rule 7: "the second floor"; homes.stack_place)
ordinals: [first, second, third, fourth, fifth, sixth]
# where a thing is among alike ones ("the top drawer", "the bottom step"; homes.stack_place), and a storey
positions: [top, middle, bottom]
# the other words a storey's name is made of ("the ground floor", "the upper floor")
storey_words: [ground, upper, lower, main]
# storeys said without a preposition: "the kids upstairs", never "on the upstairs"
bare_storeys: [upstairs, downstairs]
