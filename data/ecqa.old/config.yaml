seed: 0
homes:
  train: 300
  val: 30
  test: 40
  floors:
  - 1
  - 2
  rooms:
  - 3
  - 9
  people:
  - 0
  - 3
  pets:
  - 0
  - 1
  items_per_host:
  - 0
  - 3
  room_types: []
questions:
  train: 24000
  val: 1000
  test: 1500
  test_unseen_phrasing: 1500
  test_unseen_vocab: 1500
  families:
    eqa_location: 1.0
    eqa_color: 1.0
    eqa_color_room: 1.0
    eqa_preposition: 4.0
    eqa_existence: 1.0
    eqa_count: 1.0
    tpl_location: 1.0
    tpl_quantity: 1.0
    tpl_material: 1.0
    tpl_color: 1.0
    tpl_existence: 1.0
    tpl_state: 1.0
    tpl_texture: 1.0
    multi_step: 1.0
    multi_relation: 1.5
    small_number: 1.0
    small_color: 1.0
    small_state: 1.0
    small_location: 1.0
    small_relation: 1.0
    small_existence: 1.0
    person_state: 1.0
    person_location: 1.0
    person_existence: 1.0
    person_activity: 1.0
    person_clothing: 1.0
    floor_location: 1.0
    floor_attribute: 1.0
    floor_count: 1.0
  heldout_vocab:
  - settee
  - sectional
  - credenza
  - armoire
  - drape
  - worktop
  - cooktop
  - washbasin
  - rocker
  - pinboard
  - stairway
  - tumble dryer
  - hoover
  - rucksack
  - jumper
  - skillet
  - stockpot
  - teakettle
  - clicker
  - houseplant
  - wristwatch
  - cellphone
  - gamepad
  - torch
  - pail
  - hamper
  - stepladder
  - kettlebell
  - recliner
  - thermostat
  - yoga mat
  - exercise mat
  - foyer
  - storeroom
  - workout room
  - lady
  - bunny
  heldout_household: 0.1
  noise:
    british: 0.15
    chat: 0.1
    remark: 0.08
    contraction: 0.3
    typo: 0.05
    politeness: 0.15
    punctuation: 0.15
    lowercase: 0.15
    uppercase: 0.02
  attempts_per_question: 40
perception:
  train: 4000
  val: 300
  test: 500
  test_unseen: 500
  heldout_attributes:
  - width
  - silhouette
  - tilt
  - diameter
  - serial number
  - expiration date
  - font
  - ripeness
  - thread count
  - engraving
  heldout_objects:
  - telescope
  - theremin
  - sextant
  - orrery
  - metronome
  - abacus
  - samovar
  - astrolabe
