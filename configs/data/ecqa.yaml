# The default ECQA-style dataset (about 24k training questions, under a minute on 2 cores).
#   ecqa data generate --config configs/data/ecqa.yaml --out data/ecqa
# Override any key on the command line:
#   ecqa data generate --config configs/data/ecqa.yaml --out /tmp/small questions.train=2000 homes.train=40
seed: 0

homes:
  train: 300          # homes for the train split; val and test homes are disjoint from them
  val: 30
  test: 40            # test, test_unseen_phrasing and test_unseen_vocab all ask about these
  floors: [1, 2]      # min, max storeys
  rooms: [3, 9]
  people: [0, 3]
  pets: [0, 1]
  items_per_host: [0, 3]   # kinds of small objects on/in/under one big object
  room_types: []      # empty: every room type of the lexicon

questions:
  train: 24000
  val: 1000
  test: 1500
  test_unseen_phrasing: 1500
  test_unseen_vocab: 1500
  # name: weight (empty: every family equally). Relation queries weigh more: one family holds
  # nine V3 relations, and with equal weights each relation came up in fewer than ten of the 3,600
  # training questions the demo samples (ecqa data coverage).
  families: {eqa_location: 1, eqa_color: 1, eqa_color_room: 1, eqa_preposition: 4, eqa_existence: 1,
             eqa_count: 1, tpl_location: 1, tpl_quantity: 1, tpl_material: 1, tpl_color: 1,
             tpl_existence: 1, tpl_state: 1, tpl_texture: 1, tpl_text: 1, multi_step: 1, multi_relation: 1.5,
             small_number: 1, small_color: 1, small_state: 1, small_location: 1, small_relation: 1,
             small_existence: 1,
             person_state: 1, person_location: 1, person_existence: 1, person_activity: 1,
             person_clothing: 1, person_worn: 0.5, floor_location: 1, floor_attribute: 1, floor_count: 1}
  # Words no split but test_unseen_vocab may say: synonyms of known kinds, and whole kinds
  # (recliner, thermostat, yoga mat) that the homes hold but no training question names.
  heldout_vocab: [settee, sectional, credenza, armoire, drape, worktop, cooktop, washbasin, rocker,
                  pinboard, stairway, tumble dryer, hoover, rucksack, jumper, skillet, stockpot,
                  teakettle, clicker, houseplant, wristwatch, cellphone, gamepad, torch, pail, hamper,
                  stepladder, kettlebell, recliner, thermostat, yoga mat, exercise mat, foyer, storeroom,
                  workout room, lady, bunny]
  noise:
    british: 0.25       # "colour", "grey": the pattern keeps the word as said (28% of human_dev is British)
    chat: 0.1           # "wheres", "r u", "rn"
    remark: 0.08        # an afterthought after the question ("I need it for work.")
    contraction: 0.3    # "what's", "where's"
    typo: 0.05          # one dropped, doubled or swapped letter; the pattern keeps the right word
    politeness: 0.15    # "Hey robot, ...", "..., please"
    punctuation: 0.15   # no "?", "??", "."
    lowercase: 0.15
    uppercase: 0.02
  attempts_per_question: 40

perception:
  train: 4000
  val: 300
  test: 500
  test_unseen: 500
  # Held out of train/val/test: the model must place these by the idea (far vs close look).
  heldout_attributes: [width, silhouette, tilt, diameter, serial number, expiration date, font,
                       ripeness, thread count, engraving]
  heldout_objects: [telescope, theremin, sextant, orrery, metronome, abacus, samovar, astrolabe]
