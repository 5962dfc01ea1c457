# The ecqa lexicon: what can be in a procedural home, and what users call it.
#
# Read and checked by ecqa/lexicon/load.py (parse_lexicon / load_lexicon); the contract for
# levels, names and relations is shared/PATTERNS.md (V1 floors, V2 rooms, V3 big objects,
# V4 small objects, people and pets).
#
# Conventions
# - Nouns are written 'singular/plural'; one word alone is plural-only (stairs, scissors) and for
#   floors simply "no plural". The first noun of a kind is its canonical name (the one a home
#   file stores); the others are synonyms that users say, kept as said in a pattern.
# - A surface noun (either form) names ONE kind across floors, rooms, parts, big, items, beings,
#   but that a part may share one with a big kind, both V3 ("shelf": a bookcase's, or on a wall).
#   No noun starts with a room word used as a modifier ("kitchen island", "office chair",
#   "bathroom scale"): PATTERNS.md rule 4 reads those as room + object.
# - Every value is a lowercase phrase of [a-z0-9'-] words, so that it can be a qualifier.
# - YAML 1.1 reads bare on / off / yes / no as booleans: 'on' and 'off' are always quoted.

# --- values: named pools of attribute values, used as '@name' -------------------------------
values:
  # colors
  colors: [red, blue, green, yellow, black, white, gray, brown, beige, orange, pink, purple,
           navy, teal, cream, maroon, turquoise, olive, dark blue, light blue, dark green,
           light green, dark gray, light gray, silver, gold]
  furniture_colors: [brown, dark brown, light brown, black, white, gray, beige, cream, natural,
                     honey, espresso, navy, green, blue]
  wood_colors: [natural, light brown, dark brown, brown, honey, espresso, reddish brown, black,
                white, gray]
  appliance_colors: [white, black, silver, gray, cream, red, blue]
  metal_colors: [silver, black, gold, bronze, copper, white, gray, brass]
  electronics_colors: [black, white, silver, gray, space gray, gold, rose gold, blue, red, green]
  hair_colors: [black, brown, blond, red, gray, white, auburn, dark brown, light brown]
  # sides and ordinals that single out one of two alike ("the left nightstand", "the top drawer")
  sides: [left, right, top, bottom, middle, front, first, second, third, last]
  # sizes and shapes
  sizes: [small, medium, large]
  furniture_shapes: [round, square, rectangular, oval]
  object_shapes: [round, square, rectangular, oval, cylindrical, triangular, heart-shaped]
  # materials and surfaces
  furniture_materials: [wood, oak, pine, walnut, maple, metal, steel, glass, plastic, wicker,
                        bamboo, rattan, marble]
  wood_materials: [wood, oak, pine, walnut, maple, birch, mahogany, cherry wood, plywood]
  upholstery: [leather, fabric, velvet, linen, suede, cotton, microfiber, faux leather, wool,
               chenille]
  counter_materials: [granite, marble, quartz, wood, butcher block, laminate, stainless steel,
                      concrete, tile]
  fixture_materials: [porcelain, ceramic, stainless steel, enamel, acrylic, stone, marble,
                      cast iron, granite, copper]
  kitchenware_materials: [ceramic, porcelain, glass, plastic, stoneware, stainless steel,
                          melamine, bamboo, enamel]
  cookware_materials: [stainless steel, cast iron, aluminum, copper, non-stick, ceramic, enamel]
  fabric_materials: [cotton, wool, linen, silk, polyester, fleece, velvet, cashmere, satin]
  clothing_materials: [cotton, wool, linen, silk, polyester, denim, leather, cashmere, fleece,
                       nylon]
  fabric_textures: [soft, smooth, rough, velvety, fluffy, fuzzy, plush, coarse, silky, woven,
                    ribbed, knitted, shaggy]
  hard_textures: [smooth, rough, glossy, matte, polished, grainy, textured, worn, scratched]
  patterns: [striped, floral, plaid, checkered, polka-dot, solid, geometric, paisley, chevron,
             herringbone, leopard print, zigzag, houndstooth]
  # text, titles and brands (answers; lowercase words too)
  book_titles: [the great gatsby, moby dick, pride and prejudice, to kill a mockingbird,
                war and peace, the hobbit, little women, jane eyre, the odyssey, dune,
                frankenstein, dracula, brave new world, the catcher in the rye, treasure island,
                wuthering heights, the little prince, anna karenina, great expectations,
                the old man and the sea, animal farm, the joy of cooking, a brief history of time,
                the art of war, lord of the flies, charlotte's web, the secret garden,
                alice in wonderland, don quixote, the jungle book, nineteen eighty-four,
                the road, beloved, the alchemist, harry potter]
  authors: [jane austen, mark twain, charles dickens, george orwell, leo tolstoy, agatha christie,
            ernest hemingway, virginia woolf, toni morrison, stephen king, j k rowling,
            harper lee, mary shelley, homer, frank herbert, cormac mccarthy, paulo coelho]
  magazine_titles: [national geographic, time, vogue, the new yorker, wired, good housekeeping,
                    sports illustrated, rolling stone, people, popular science, bon appetit,
                    the economist, reader's digest, scientific american]
  newspaper_titles: [the new york times, the guardian, the washington post, the daily news,
                     the wall street journal, usa today, the times, the local gazette,
                     the morning herald, the chronicle]
  headlines: [storm hits the coast, local team wins the final, new bridge opens downtown,
              prices rise again, election results are in, heat wave this weekend,
              city plans new park, scientists find new planet]
  board_game_titles: [monopoly, scrabble, chess, checkers, clue, risk, catan, snakes and ladders,
                      connect four, candy land, the game of life, trivial pursuit, battleship]
  brands: [apple, samsung, sony, lg, dell, hp, lenovo, asus, acer, google, microsoft, panasonic,
           philips, toshiba, amazon, xiaomi]
  appliance_brands: [whirlpool, bosch, samsung, lg, ge, frigidaire, kitchenaid, miele,
                     electrolux, maytag, smeg, siemens]
  kitchen_brands: [kitchenaid, cuisinart, breville, oster, hamilton beach, ninja, vitamix, smeg,
                   philips, dualit, russell hobbs]
  shoe_brands: [nike, adidas, puma, reebok, new balance, converse, vans, asics, skechers,
                timberland, clarks]
  clothing_brands: [the north face, patagonia, columbia, zara, levi's, uniqlo, h and m, gap,
                    nike, adidas]
  fashion_brands: [gucci, coach, prada, louis vuitton, michael kors, chanel, kate spade, fossil]
  toiletry_brands: [colgate, crest, dove, pantene, nivea, oral-b, gillette, neutrogena,
                    head and shoulders, garnier, l'oreal, aveeno]
  drink_brands: [coca-cola, pepsi, evian, fiji, sprite, perrier, san pellegrino, heineken,
                 tropicana, gatorade]
  water_bottle_brands: [hydro flask, nalgene, camelbak, yeti, contigo, s'well, stanley]
  tool_brands: [dewalt, makita, bosch, black and decker, stanley, craftsman, milwaukee, ryobi]
  car_brands: [toyota, honda, ford, tesla, bmw, volkswagen, subaru, chevrolet, audi, hyundai,
               kia, volvo, nissan, mazda, mercedes-benz]
  channels: [the news, a cooking show, a cartoon, a football game, a movie, the weather channel,
             a nature documentary, a game show, cnn, bbc, espn, a music video]
  # labels, writing, contents
  box_labels: [fragile, books, toys, kitchen, christmas decorations, winter clothes, photos,
               handle with care, this side up, tools, donations, old papers]
  jar_labels: [sugar, flour, salt, coffee, tea, rice, pasta, cookies, honey, jam, oats, spices]
  can_labels: [tomato soup, baked beans, sweet corn, tuna, peas, chickpeas, coconut milk,
               chicken soup, peaches, cat food, dog food]
  bottle_labels: [water, olive oil, vinegar, soy sauce, ketchup, orange juice, milk, red wine,
                  white wine, sparkling water, lemonade, hot sauce]
  medicine_labels: [aspirin, ibuprofen, vitamin c, cough syrup, allergy pills, take twice daily,
                    antibiotics, sleep aid, multivitamins, painkillers]
  folder_labels: [taxes, bills, receipts, school, insurance, medical, work, recipes, bank]
  writings: [buy milk, call mom, dentist at three, pick up the kids, pay the rent,
             happy birthday, i love you, back soon, feed the cat, water the plants,
             meeting at ten, do not disturb, grocery list, take out the trash, walk the dog,
             thank you, call the plumber, gone shopping, dinner is in the fridge, wifi password]
  letter_writings: [dear john, happy birthday, thank you for everything, see you soon,
                    love grandma, welcome home, congratulations, get well soon]
  whiteboard_writings: [to do list, meeting notes, math homework, weekly schedule, project plan,
                        shopping list, chore chart, phone numbers]
  poster_texts: [keep calm and carry on, dream big, hang in there, never give up, home sweet home,
                 good vibes only, the beatles, star wars, paris, live laugh love]
  mug_texts: [world's best dad, world's best mom, but first coffee, good morning, i love ny,
              monday again, happy birthday, coffee time]
  subjects: [a family, a beach, a wedding, a dog, a cat, a baby, mountains, a city skyline,
             a sunset, flowers, the ocean, a forest, a bowl of fruit, a horse, a boat]
  box_contents: [toys, books, shoes, tools, photos, cables, old clothes, papers, letters,
                 batteries, craft supplies, christmas decorations, kitchen utensils]
  jar_contents: [cookies, sugar, coffee beans, honey, jam, pickles, rice, pasta, candy, flour,
                 salt, peanut butter, olives, buttons, coins]
  bowl_contents: [fruit, soup, cereal, salad, popcorn, pasta, rice, nuts, chips, candy,
                  ice cream, oatmeal, apples, strawberries]
  basket_contents: [fruit, laundry, towels, toys, bread, apples, yarn, magazines, blankets,
                    firewood, vegetables, shoes]
  bag_contents: [groceries, books, clothes, a laptop, gym clothes, shoes, toys, snacks,
                 school books, vegetables]
  laundry_contents: [dirty clothes, clean clothes, towels, socks, bed sheets, baby clothes]
  vase_contents: [roses, tulips, sunflowers, lilies, daisies, dried flowers, water, orchids,
                  carnations]
  glass_contents: [water, red wine, white wine, juice, milk, orange juice, iced tea, soda,
                   lemonade, beer]
  scents: [lavender, vanilla, lemon, rose, coconut, unscented, eucalyptus, sandalwood, mint,
           ocean breeze]
  # numbers and times, written as words
  times: [seven thirty, ten o'clock, a quarter past three, noon, midnight, half past six,
          five fifteen, eleven forty-five, nine o'clock, two twenty, four o'clock, eight ten,
          twelve thirty, a quarter to five, six forty, one o'clock]
  day_numbers: [one, two, three, four, five, six, seven, eight, nine, ten, eleven, twelve,
                thirteen, fourteen, fifteen, sixteen, seventeen, eighteen, nineteen, twenty,
                twenty-one, twenty-two, twenty-three, twenty-four, twenty-five, twenty-six,
                twenty-seven, twenty-eight, twenty-nine, thirty, thirty-one]
  months: [january, february, march, april, may, june, july, august, september, october,
           november, december]
  thermostat_numbers: [sixty-five, sixty-eight, seventy, seventy-one, seventy-two, seventy-five,
                       twenty, twenty-one, twenty-two]
  weight_numbers: [one hundred twenty, one hundred fifty, one hundred eighty, two hundred,
                   sixty-five, seventy-two, eighty]
  oven_temperatures: [three fifty degrees, four hundred degrees, three twenty-five degrees,
                      four twenty-five degrees, two hundred degrees, one eighty degrees]
  # people and pets
  clothing: [black shirt, red dress, blue jacket, white t-shirt, green sweater, striped pajamas,
             gray hoodie, denim jacket, yellow raincoat, black suit, blue jeans, plaid shirt,
             pink bathrobe, white blouse, brown coat, red scarf, orange vest, purple sweater,
             black leather jacket, green apron, floral dress, navy polo shirt, gray tracksuit,
             white lab coat]
  kids_clothing: [red t-shirt, blue overalls, striped pajamas, yellow raincoat, pink dress,
                  green hoodie, school uniform, dinosaur pajamas, denim shorts, purple sweater,
                  white t-shirt, orange jacket]
  activities: [reading, cooking, typing, watching tv, talking on the phone, eating,
               drinking coffee, sleeping, writing, cleaning, vacuuming, folding laundry,
               washing dishes, playing guitar, playing the piano, playing video games,
               working on a laptop, exercising, stretching, doing yoga, ironing, knitting,
               drawing, studying, texting, listening to music, sweeping, watering plants, resting,
               chatting, dancing, playing cards, drinking tea, doing a puzzle]
  child_activities: [playing, reading, drawing, doing homework, watching tv, eating,
                     playing video games, sleeping, coloring, building with blocks,
                     playing with toys, jumping, dancing, singing, crying, laughing]
  expressions: [smiling, frowning, laughing, yawning, crying, grinning, scowling, pouting,
                squinting, surprised, sleepy, worried, bored, confused, calm, serious]
  cat_colors: [black, white, orange, gray, brown, tabby, calico, black and white,
               tortoiseshell, cream]
  dog_colors: [black, brown, white, golden, tan, gray, black and white, cream, spotted, red]
  cat_breeds: [siamese, persian, maine coon, bengal, ragdoll, sphynx, british shorthair,
               domestic shorthair]
  dog_breeds: [labrador, golden retriever, poodle, beagle, german shepherd, bulldog, dachshund,
               chihuahua, husky, corgi, terrier, border collie, pug]
  pet_activities: [eating, playing, sleeping, grooming, drinking water, napping, stretching,
                   chewing a toy, sniffing around, looking out the window]

# --- floors: V1 storeys; what users call each one ---------------------------------------------
floors:
  ground: {names: [ground floor, downstairs, main floor]}
  upper: {names: [second floor, upstairs, upper floor, top floor]}
  basement: {names: [basement, lower level, cellar]}

# --- rooms: V2 room types; names (canonical first), floors, weight (how often picked), max ----
rooms:
  living_room: {names: [living room/living rooms, lounge/lounges, sitting room/sitting rooms, front room/front rooms,
                        tv room/tv rooms],
                floors: [ground], weight: 1.0, max: 1}
  kitchen: {names: [kitchen/kitchens], floors: [ground], weight: 1.0, max: 1}
  dining_room: {names: [dining room/dining rooms], floors: [ground], weight: 0.6, max: 1}
  bedroom: {names: [bedroom/bedrooms], floors: [upper, ground], weight: 1.0, max: 3}
  guest_room: {names: [guest room/guest rooms, spare room/spare rooms],
               floors: [upper, ground, basement], weight: 0.3, max: 1}
  nursery: {names: [nursery/nurseries], floors: [upper], weight: 0.2, max: 1}
  bathroom: {names: [bathroom/bathrooms, restroom/restrooms, washroom/washrooms, loo/loos, ensuite/ensuites,
                     powder room/powder rooms],
             floors: [ground, upper, basement], weight: 1.0, max: 2}
  study: {names: [study/studies, office/offices, home office/home offices],
          floors: [ground, upper, basement], weight: 0.5, max: 1}
  hallway: {names: [hallway/hallways, hall/halls, corridor/corridors, landing/landings], floors: [ground, upper],
            weight: 0.8, max: 1}
  entryway: {names: [entryway/entryways, foyer/foyers, entrance/entrances, porch/porches, mudroom/mudrooms,
                     boot room/boot rooms], floors: [ground],
             weight: 0.4, max: 1}
  family_room: {names: [family room/family rooms, den/dens], floors: [ground, basement],
                weight: 0.4, max: 1}
  playroom: {names: [playroom/playrooms, games room/games rooms], floors: [upper, basement],
             weight: 0.2, max: 1}
  closet: {names: [closet/closets, walk-in closet/walk-in closets], floors: [upper, ground],
           weight: 0.4, max: 1}
  laundry_room: {names: [laundry room/laundry rooms, utility room/utility rooms],
                 floors: [basement, ground, upper], weight: 0.4, max: 1}
  pantry: {names: [pantry/pantries], floors: [ground], weight: 0.3, max: 1}
  garage: {names: [garage/garages, shed/sheds, workshop/workshops], floors: [ground, basement], weight: 0.5, max: 1}
  gym: {names: [gym/gyms, home gym/home gyms, workout room/workout rooms],
        floors: [basement, ground], weight: 0.2, max: 1}
  storage_room: {names: [storage room/storage rooms, storeroom/storerooms, box room/box rooms],
                 floors: [basement, ground], weight: 0.2, max: 1}
  attic: {names: [attic/attics, loft/lofts], floors: [upper], weight: 0.2, max: 1}
  balcony: {names: [balcony/balconies, terrace/terraces, patio/patios, garden/gardens, yard/yards, backyard/backyards],
            floors: [upper, ground], weight: 0.3, max: 1}

# --- parts: parts of big objects (V3, follow the whole: "the knobs on the white dresser") -----
# Every part a big kind lists is built for each object of that kind: once, or `count: [least,
# most]` times, one above another (`stack`: counted from the top, "down", or from the bottom,
# "up"), each with its place ("the top drawer", "the second shelf", "the bottom step"). A part
# that `holds` things has small objects in or on it, those its whole would hold.
parts:
  handle: {names: [handle/handles], attributes: {color: '@metal_colors',
           material: [metal, brass, steel, chrome, plastic, wood, glass, ceramic]}}
  knob: {names: [knob/knobs, doorknob/doorknobs], attributes: {color: '@metal_colors',
         material: [metal, brass, chrome, ceramic, glass, wood, plastic], shape: [round, square, oval]}}
  drawer: {names: [drawer/drawers], holds: [in], count: [1, 3], stack: down, attributes: {color: '@furniture_colors',
           material: '@wood_materials', state: [open, closed]}}
  leg: {names: [leg/legs], attributes: {color: '@furniture_colors',
        material: [wood, metal, steel, chrome, plastic, oak], shape: [straight, tapered, curved]}}
  seat: {names: [seat/seats], attributes: {color: '@colors', material: [wood, plastic, leather,
         fabric, metal, wicker], texture: '@fabric_textures'}}
  armrest: {names: [armrest/armrests], attributes: {color: '@colors', material: '@upholstery'}}
  headboard: {names: [headboard/headboards], attributes: {color: '@furniture_colors',
              material: [wood, metal, fabric, velvet, leather, rattan],
              shape: [rectangular, arched, curved]}}
  mattress: {names: [mattress/mattresses], attributes: {color: [white, cream, gray, beige],
             texture: [soft, firm, medium, plush]}}
  burner: {names: [burner/burners], attributes: {color: [black, silver, gray],
           state: ['on', 'off']}}
  bulb: {names: [bulb/bulbs, light bulb/light bulbs], attributes: {color: [white, warm white,
         yellow, blue, clear], state: ['on', 'off']}}
  lampshade: {names: [lampshade/lampshades, lamp shade/lamp shades], attributes: {color: '@colors',
              material: [fabric, linen, paper, glass, metal, silk], pattern: '@patterns'}}
  screen: {names: [screen/screens], attributes: {color: [black, gray], state: ['on', 'off'],
           size: '@sizes'}}
  faucet: {names: [faucet/faucets, tap/taps], attributes: {color: '@metal_colors',
           material: [chrome, brass, stainless steel, copper, nickel], state: [running, 'off']}}
  shower_head: {names: [shower head/shower heads, showerhead/showerheads],
                attributes: {color: '@metal_colors', state: [running, 'off']}}
  toilet_seat: {names: [toilet seat/toilet seats], attributes: {color: [white, black, beige, natural],
                state: [up, down]}}
  inner_shelf: {names: [shelf/shelves], holds: ['on'], count: [2, 4], stack: down,
                attributes: {color: '@furniture_colors', material: [wood, glass, metal, wire, plastic]}}
  mantel: {names: [mantel/mantels, mantelpiece/mantelpieces], attributes: {color: '@wood_colors',
           material: [wood, stone, marble, brick]}}
  step: {names: [step/steps], holds: ['on'], count: [3, 4], stack: up, attributes: {color: '@wood_colors', material: [wood, carpet, stone,
         concrete, metal, tile]}}
  railing: {names: [railing/railings, banister/banisters, handrail/handrails],
            attributes: {color: '@furniture_colors', material: [wood, metal, iron, glass, steel]}}
  lock: {names: [lock/locks], attributes: {color: '@metal_colors', state: [locked, unlocked]}}
  wheel: {names: [wheel/wheels], attributes: {color: [black, silver, gray, white],
          size: '@sizes'}}
  light_switch: {names: [light switch/light switches, switch/switches],
                 attributes: {color: [white, black, cream, silver], state: [up, down]}}
  outlet: {names: [outlet/outlets, socket/sockets, power outlet/power outlets],
           attributes: {color: [white, black, cream, gray]}}

# --- big: V3 kinds (furniture, fixtures, large appliances, structure) -------------------------
# Each kind is one mapping: names and the small fields first, then rooms and attributes.
# rooms: room key -> plausibility weight; holds: how small objects sit at it (on / in / under);
# parts: part keys; max: most of this kind in one room (default 1); structural: part of every
# room that lists it (wall, floor, ceiling, window, door).
big:
  # structure
  wall: {names: [wall/walls], holds: ['on'], parts: [light_switch, outlet], max: 4, structural: true,
    rooms: &indoor {living_room: 1, kitchen: 1, dining_room: 1, bedroom: 1, guest_room: 1, nursery: 1,
      bathroom: 1, study: 1, hallway: 1, entryway: 1, family_room: 1, playroom: 1, closet: 1,
      laundry_room: 1, pantry: 1, garage: 1, gym: 1, storage_room: 1, attic: 1},
    attributes: {color: '@colors',
      material: [drywall, brick, wood paneling, tile, concrete, stone, plaster, wallpaper],
      texture: [smooth, textured, rough], pattern: '@patterns'}}
  floor: {names: [floor/floors], holds: ['on'], structural: true,
    rooms: {<<: *indoor, balcony: 1},
    attributes: {color: '@wood_colors',
      material: [hardwood, tile, carpet, laminate, concrete, vinyl, marble, stone, cork],
      texture: [smooth, rough, soft, polished, worn]}}
  ceiling: {names: [ceiling/ceilings], structural: true,
    rooms: *indoor,
    attributes: {color: [white, cream, light gray, beige, blue],
      material: [plaster, drywall, wood, concrete], height: [high, low, vaulted]}}
  window: {names: [window/windows], parts: [handle], max: 3, structural: true,
    rooms: {living_room: 1, kitchen: 1, dining_room: 1, bedroom: 1, guest_room: 1, nursery: 1,
      bathroom: 1, study: 1, hallway: 1, entryway: 1, family_room: 1, playroom: 1, laundry_room: 1,
      garage: 1, gym: 1, attic: 1, balcony: 1},
    attributes: {color: [white, black, brown, gray, natural], material: [wood, vinyl, aluminum, steel],
      size: '@sizes', shape: [rectangular, square, round, arched], state: [open, closed]}}
  door: {names: [door/doors], holds: ['on'], parts: [handle, lock], max: 2, structural: true,
    rooms: {<<: *indoor, balcony: 1},
    attributes: {color: '@colors', material: [wood, oak, glass, metal, steel, pine],
      state: [open, closed]}}
  stairs: {holds: ['on'], parts: [step, railing],
    names: [stairs, staircase/staircases, stairway/stairways],
    rooms: {hallway: 2, entryway: 2, living_room: 0.5},
    attributes: {color: '@wood_colors', material: [wood, carpet, stone, concrete, metal, marble],
      shape: [straight, spiral, l-shaped, curved]}}
  windowsill: {names: [windowsill/windowsills, window sill/window sills], holds: ['on'],
    rooms: {living_room: 1, kitchen: 1.5, bedroom: 1, bathroom: 0.8, study: 0.8, family_room: 0.8,
      nursery: 0.5, guest_room: 0.5, dining_room: 0.5, hallway: 0.3},
    attributes: {color: [white, cream, brown, gray, black],
      material: [wood, marble, stone, vinyl, tile]}}

  # living room and family room
  sofa: {holds: ['on', under], parts: [armrest, leg],
    names: [sofa/sofas, couch/couches, settee/settees, sectional/sectionals],
    rooms: {living_room: 3, family_room: 3, study: 0.3, playroom: 0.3, guest_room: 0.3, attic: 0.1},
    attributes: {color: '@colors', material: '@upholstery', texture: '@fabric_textures',
      pattern: '@patterns', size: '@sizes', shape: [l-shaped, straight, curved, u-shaped]}}
  armchair: {holds: ['on'], parts: [armrest, seat], max: 2,
    names: [armchair/armchairs, easy chair/easy chairs],
    rooms: {living_room: 2, family_room: 1.5, bedroom: 0.5, study: 0.5, guest_room: 0.5},
    attributes: {color: '@colors', material: '@upholstery', texture: '@fabric_textures',
      pattern: '@patterns', size: '@sizes'}}
  recliner: {names: [recliner/recliners], holds: ['on'], parts: [armrest],
    rooms: {living_room: 1, family_room: 1.5, bedroom: 0.2},
    attributes: {color: '@colors', material: '@upholstery', texture: '@fabric_textures',
      state: [reclined, upright]}}
  ottoman: {names: [ottoman/ottomans, footstool/footstools, pouf/poufs], holds: ['on'],
    rooms: {living_room: 1, family_room: 1, bedroom: 0.3},
    attributes: {color: '@colors', material: '@upholstery', texture: '@fabric_textures',
      shape: [round, square, rectangular], pattern: '@patterns'}}
  coffee_table: {names: [coffee table/coffee tables], holds: ['on', under], parts: [leg],
    rooms: {living_room: 3, family_room: 2},
    attributes: {color: '@furniture_colors', material: '@furniture_materials',
      shape: '@furniture_shapes', size: '@sizes', texture: '@hard_textures'}}
  side_table: {holds: ['on', under], parts: [leg, drawer], max: 2,
    names: [side table/side tables, end table/end tables, console table/console tables],
    rooms: {living_room: 2, family_room: 1, bedroom: 0.5, hallway: 0.5, entryway: 0.8, guest_room: 0.3},
    attributes: {color: '@furniture_colors', material: '@furniture_materials',
      shape: '@furniture_shapes', size: '@sizes'}}
  tv: {names: [tv/tvs, television/televisions], parts: [screen],
    rooms: {living_room: 3, family_room: 3, bedroom: 1, guest_room: 0.5, kitchen: 0.2, gym: 0.3,
      playroom: 0.5},
    attributes: {color: [black, silver, white, gray], size: '@sizes', brand: '@brands',
      state: ['on', 'off'], channel: '@channels'}}
  tv_stand: {holds: ['on', in], parts: [drawer, knob],
    names: [tv stand/tv stands, media console/media consoles,
      entertainment center/entertainment centers],
    rooms: {living_room: 2.5, family_room: 2.5, bedroom: 0.4, playroom: 0.3},
    attributes: {color: '@furniture_colors', material: '@furniture_materials', size: '@sizes'}}
  bookcase: {names: [bookcase/bookcases, bookshelf/bookshelves], holds: ['on', in], parts: [inner_shelf], max: 2,
    rooms: {study: 3, living_room: 1.5, family_room: 1, bedroom: 0.8, playroom: 1, nursery: 0.5,
      guest_room: 0.5, hallway: 0.3, attic: 0.3},
    attributes: {color: '@furniture_colors', material: '@wood_materials', height: [tall, short],
      size: '@sizes'}}
  shelf: {names: [shelf/shelves, shelving unit/shelving units], holds: ['on'], max: 3,
    rooms: {pantry: 3, storage_room: 3, garage: 2, closet: 2, attic: 2, laundry_room: 1.5, kitchen: 1,
      living_room: 1, study: 1, bedroom: 1, bathroom: 1, playroom: 1, nursery: 1, family_room: 0.5,
      gym: 0.5},
    attributes: {color: '@furniture_colors', material: [wood, metal, glass, plastic, wire, pine],
      size: '@sizes'}}
  fireplace: {names: [fireplace/fireplaces], holds: ['on'], parts: [mantel],
    rooms: {living_room: 1.2, family_room: 1, bedroom: 0.1},
    attributes: {color: [red, brown, gray, white, black, cream],
      material: [brick, stone, marble, tile, concrete], state: ['on', 'off']}}
  piano: {names: [piano/pianos], holds: ['on'], parts: [leg],
    rooms: {living_room: 1, family_room: 0.5, study: 0.3, playroom: 0.3},
    attributes: {color: [black, white, brown, dark brown], material: [wood, lacquered wood],
      brand: [yamaha, steinway, kawai, baldwin, roland, casio], state: [open, closed]}}
  rug: {names: [rug/rugs, carpet/carpets], holds: ['on'], max: 2,
    rooms: {living_room: 2, bedroom: 1.5, family_room: 1.5, playroom: 1.5, dining_room: 1, hallway: 1,
      nursery: 1, study: 0.8, bathroom: 0.8, entryway: 0.8, guest_room: 0.8},
    attributes: {color: '@colors', pattern: '@patterns', texture: '@fabric_textures',
      material: [wool, cotton, jute, silk, nylon, polyester], size: '@sizes',
      shape: [rectangular, round, oval, square]}}
  curtain: {names: [curtain/curtains, drape/drapes], max: 2,
    rooms: {living_room: 2, bedroom: 2, dining_room: 1, family_room: 1, study: 1, nursery: 1,
      guest_room: 1, playroom: 0.5, bathroom: 0.3},
    attributes: {color: '@colors', pattern: '@patterns',
      material: [cotton, linen, velvet, silk, polyester, sheer fabric], state: [open, closed],
      length: [long, short]}}
  blinds: {names: [blind/blinds, window blind/window blinds], max: 2,
    rooms: {study: 1.5, bedroom: 1, kitchen: 1, bathroom: 0.8, living_room: 0.8, guest_room: 0.8,
      laundry_room: 0.3},
    attributes: {color: [white, cream, gray, black, brown, beige],
      material: [wood, aluminum, vinyl, fabric, bamboo], state: [open, closed]}}
  lamp: {parts: [lampshade, bulb], max: 3,
    names: [lamp/lamps, floor lamp/floor lamps, standing lamp/standing lamps],
    rooms: {living_room: 2, bedroom: 2, study: 2, family_room: 1.5, guest_room: 1.5, nursery: 1,
      hallway: 0.5, entryway: 0.5, playroom: 0.5},
    attributes: {color: '@colors', material: [metal, brass, glass, ceramic, wood, plastic],
      state: ['on', 'off'], height: [tall, short]}}
  light: {parts: [bulb], max: 4,
    names: [light/lights, ceiling light/ceiling lights, light fixture/light fixtures],
    rooms: {<<: *indoor, balcony: 0.5},
    attributes: {color: [white, warm white, yellow, blue], state: ['on', 'off'],
      brightness: [bright, dim]}}
  ceiling_fan: {names: [ceiling fan/ceiling fans],
    rooms: {bedroom: 1.2, living_room: 1, family_room: 1, guest_room: 0.8, study: 0.5, balcony: 0.3},
    attributes: {color: [white, brown, black, silver, bronze], material: [wood, metal],
      state: ['on', 'off']}}
  radiator: {names: [radiator/radiators, heater/heaters], holds: ['on'],
    rooms: {living_room: 0.5, bedroom: 0.5, bathroom: 0.8, hallway: 0.5, kitchen: 0.3, study: 0.5,
      dining_room: 0.3, nursery: 0.3},
    attributes: {color: [white, silver, black, gray, cream],
      material: [metal, cast iron, steel, aluminum], temperature: [hot, warm, cold]}}
  plant_stand: {names: [plant stand/plant stands], holds: ['on'], max: 2,
    rooms: {balcony: 1.5, living_room: 0.8, family_room: 0.5, entryway: 0.5, bedroom: 0.3, study: 0.3},
    attributes: {color: '@furniture_colors', material: [wood, metal, bamboo, wicker, ceramic],
      height: [tall, short]}}
  pet_bed: {names: [pet bed/pet beds, dog bed/dog beds, cat bed/cat beds], holds: ['on', in],
    rooms: {living_room: 1, family_room: 1, bedroom: 0.5, kitchen: 0.3, hallway: 0.3,
      laundry_room: 0.3},
    attributes: {color: '@colors', material: [fabric, cotton, fleece, wicker, faux fur], size: '@sizes',
      shape: [round, oval, rectangular]}}
  thermostat: {names: [thermostat/thermostats],
    rooms: {hallway: 1, living_room: 0.8, entryway: 0.5, family_room: 0.3},
    attributes: {color: [white, black, silver, gray], number shown: '@thermostat_numbers',
      brand: [nest, honeywell, ecobee], shape: [round, rectangular, square]}}

  # kitchen and dining room
  counter: {holds: ['on'], parts: [drawer], max: 2,
    names: [counter/counters, countertop/countertops, worktop/worktops],
    rooms: {kitchen: 4, bathroom: 1, laundry_room: 0.5, pantry: 0.5},
    attributes: {color: [white, black, gray, beige, brown, cream, speckled gray],
      material: '@counter_materials', texture: '@hard_textures'}}
  island: {names: [island/islands], holds: ['on'], parts: [drawer],
    rooms: {kitchen: 1.5},
    attributes: {color: [white, black, gray, beige, brown, navy, green], material: '@counter_materials',
      texture: '@hard_textures'}}
  fridge: {names: [fridge/fridges, refrigerator/refrigerators], holds: [in, 'on'], parts: [handle, inner_shelf],
    rooms: {kitchen: 4, garage: 0.5, pantry: 0.2},
    attributes: {color: '@appliance_colors', brand: '@appliance_brands', state: [open, closed],
      size: '@sizes'}}
  oven: {names: [oven/ovens], holds: [in], parts: [handle, knob],
    rooms: {kitchen: 4},
    attributes: {color: '@appliance_colors', brand: '@appliance_brands',
      state: [open, closed, 'on', 'off'], temperature: '@oven_temperatures'}}
  stove: {holds: ['on'], parts: [burner, knob],
    names: [stove/stoves, stovetop/stovetops, cooktop/cooktops],
    rooms: {kitchen: 4},
    attributes: {color: '@appliance_colors', brand: '@appliance_brands', state: ['on', 'off'],
      material: [stainless steel, glass, ceramic, cast iron, enamel]}}
  microwave: {holds: [in], parts: [handle],
    names: [microwave/microwaves, microwave oven/microwave ovens],
    rooms: {kitchen: 3.5, pantry: 0.2},
    attributes: {color: '@appliance_colors', brand: '@appliance_brands',
      state: [open, closed, 'on', 'off'], time shown: '@times'}}
  dishwasher: {names: [dishwasher/dishwashers], holds: [in], parts: [handle],
    rooms: {kitchen: 3},
    attributes: {color: '@appliance_colors', brand: '@appliance_brands',
      state: [open, closed, running, full, empty]}}
  sink: {names: [sink/sinks, washbasin/washbasins], holds: [in, under], parts: [faucet],
    rooms: {kitchen: 4, bathroom: 4, laundry_room: 1.5, garage: 0.3},
    attributes: {color: [white, silver, black, gray, beige, cream], material: '@fixture_materials',
      shape: [round, oval, rectangular, square]}}
  cabinet: {names: [cabinet/cabinets, cupboard/cupboards], holds: [in, 'on'], parts: [handle, inner_shelf], max: 3,
    rooms: {kitchen: 4, bathroom: 2, laundry_room: 2, garage: 1.5, pantry: 1.5, dining_room: 1,
      storage_room: 1, living_room: 0.8, study: 0.5, hallway: 0.5},
    attributes: {color: '@furniture_colors', material: '@furniture_materials', state: [open, closed],
      size: '@sizes'}}
  table: {names: [table/tables], holds: ['on', under], parts: [leg], max: 2,
    rooms: {kitchen: 2, balcony: 1.5, dining_room: 1, playroom: 1, study: 0.5, family_room: 0.5,
      living_room: 0.3, garage: 0.3, nursery: 0.3, attic: 0.3},
    attributes: {color: '@furniture_colors', material: '@furniture_materials',
      shape: '@furniture_shapes', size: '@sizes'}}
  dining_table: {names: [dining table/dining tables], holds: ['on', under], parts: [leg],
    rooms: {dining_room: 4, kitchen: 1, living_room: 0.3},
    attributes: {color: '@furniture_colors', material: '@furniture_materials',
      shape: '@furniture_shapes', size: '@sizes', texture: '@hard_textures'}}
  chair: {holds: ['on', under], parts: [leg, seat], max: 6,
    names: [chair/chairs, dining chair/dining chairs],
    rooms: {dining_room: 4, kitchen: 2.5, balcony: 2, study: 1, bedroom: 0.8, living_room: 0.8,
      playroom: 0.8, family_room: 0.5, guest_room: 0.5, garage: 0.3, attic: 0.3, entryway: 0.3},
    attributes: {color: '@colors', material: [wood, metal, plastic, leather, fabric, wicker, rattan],
      size: '@sizes'}}
  stool: {names: [stool/stools, bar stool/bar stools], holds: ['on'], parts: [seat], max: 4,
    rooms: {kitchen: 2, garage: 0.8, bathroom: 0.3, laundry_room: 0.3, playroom: 0.3},
    attributes: {color: '@colors', material: [wood, metal, plastic, leather, chrome],
      height: [tall, short], shape: [round, square]}}
  sideboard: {holds: ['on', in], parts: [drawer, handle],
    names: [sideboard/sideboards, buffet/buffets, credenza/credenzas],
    rooms: {dining_room: 2, living_room: 0.8, hallway: 0.3},
    attributes: {color: '@furniture_colors', material: '@wood_materials', size: '@sizes'}}

  # bedrooms and nursery
  bed: {names: [bed/beds], holds: ['on', under], parts: [headboard, mattress], max: 2,
    rooms: {bedroom: 4, guest_room: 4, attic: 0.1},
    attributes: {color: '@colors', material: [wood, metal, fabric, leather, iron],
      size: [single, twin, double, full, queen, king], state: [made, unmade], pattern: '@patterns'}}
  nightstand: {holds: ['on', in], parts: [drawer, knob], max: 2,
    names: [nightstand/nightstands, bedside table/bedside tables, night table/night tables],
    rooms: {bedroom: 3, guest_room: 2.5, nursery: 0.3},
    attributes: {color: '@furniture_colors', material: '@furniture_materials',
      shape: [square, rectangular, round]}}
  dresser: {names: [dresser/dressers], holds: ['on', in], parts: [drawer, knob],
    rooms: {bedroom: 2.5, guest_room: 1.5, nursery: 1.5, closet: 1},
    attributes: {color: '@furniture_colors', material: '@wood_materials', size: '@sizes'}}
  chest_of_drawers: {holds: ['on', in], parts: [drawer, handle],
    names: [chest of drawers/chests of drawers],
    rooms: {bedroom: 1.5, guest_room: 1, nursery: 1, closet: 0.5, hallway: 0.3, attic: 0.3},
    attributes: {color: '@furniture_colors', material: '@wood_materials', size: '@sizes'}}
  wardrobe: {names: [wardrobe/wardrobes, armoire/armoires], holds: [in, 'on'], parts: [handle, inner_shelf],
    rooms: {bedroom: 2, guest_room: 1.5, nursery: 0.8, hallway: 0.3, attic: 0.3},
    attributes: {color: '@furniture_colors', material: '@wood_materials', state: [open, closed],
      size: '@sizes'}}
  mirror: {names: [mirror/mirrors],
    rooms: {bathroom: 4, bedroom: 2, hallway: 1.5, entryway: 1.5, gym: 1.5, closet: 1, guest_room: 1,
      living_room: 0.5},
    attributes: {shape: [round, oval, rectangular, square, arched], size: '@sizes',
      color: [gold, silver, black, white, brown], material: [wood, metal, plastic, glass],
      state: [clean, dirty, foggy]}}
  bench: {names: [bench/benches], holds: ['on', under], parts: [leg], max: 2,
    rooms: {entryway: 2, hallway: 1.5, balcony: 1, bedroom: 0.8, dining_room: 0.5, garage: 0.5,
      closet: 0.5},
    attributes: {color: '@furniture_colors', material: [wood, metal, stone, wicker, upholstered fabric],
      texture: '@hard_textures'}}
  crib: {names: [crib/cribs, cot/cots], holds: [in],
    rooms: {nursery: 4, bedroom: 0.2},
    attributes: {color: [white, gray, natural, brown, pink, blue], material: [wood, metal, plastic]}}
  changing_table: {names: [changing table/changing tables], holds: ['on'], parts: [drawer],
    rooms: {nursery: 3},
    attributes: {color: [white, gray, natural, brown], material: [wood, plastic]}}
  rocking_chair: {names: [rocking chair/rocking chairs, rocker/rockers], holds: ['on'],
    rooms: {nursery: 2, balcony: 0.5, living_room: 0.3, family_room: 0.3},
    attributes: {color: '@furniture_colors', material: [wood, wicker, rattan, metal]}}
  toy_chest: {names: [toy chest/toy chests, toy box/toy boxes], holds: [in, 'on'],
    rooms: {playroom: 2.5, nursery: 1.5, bedroom: 0.5, family_room: 0.3},
    attributes: {color: '@colors', material: [wood, plastic, wicker, fabric], state: [open, closed]}}
  clothes_rack: {holds: ['on'], max: 2,
    names: [clothes rack/clothes racks, clothes rail/clothes rails, garment rack/garment racks],
    rooms: {closet: 2.5, laundry_room: 0.8, bedroom: 0.5, guest_room: 0.3},
    attributes: {color: '@metal_colors', material: [metal, wood, chrome, steel]}}

  # bathroom
  toilet: {names: [toilet/toilets], holds: ['on'], parts: [toilet_seat, handle],
    rooms: {bathroom: 4},
    attributes: {color: [white, black, beige, ivory, gray], material: [porcelain, ceramic],
      state: [clean, dirty]}}
  bathtub: {names: [bathtub/bathtubs, tub/tubs, bath/baths], holds: [in, 'on'], parts: [faucet],
    rooms: {bathroom: 3},
    attributes: {color: [white, cream, beige, black, gray, ivory],
      material: [porcelain, acrylic, cast iron, enamel, stone, fiberglass], state: [full, empty],
      shape: [rectangular, oval, round]}}
  shower: {names: [shower/showers, shower stall/shower stalls], holds: [in], parts: [shower_head],
    rooms: {bathroom: 3, gym: 0.3},
    attributes: {color: [white, gray, beige, black, blue],
      material: [tile, glass, acrylic, stone, fiberglass, marble], state: ['on', 'off']}}
  towel_rack: {holds: ['on'], max: 2,
    names: [towel rack/towel racks, towel rail/towel rails, towel bar/towel bars],
    rooms: {bathroom: 3, kitchen: 0.5, laundry_room: 0.5, gym: 0.5},
    attributes: {color: '@metal_colors', material: [chrome, stainless steel, brass, wood, metal]}}
  medicine_cabinet: {names: [medicine cabinet/medicine cabinets], holds: [in, 'on'], parts: [handle, inner_shelf],
    rooms: {bathroom: 2.5},
    attributes: {color: [white, silver, brown, black], material: [wood, metal, glass],
      state: [open, closed]}}

  # study
  desk: {holds: ['on', under, in], parts: [drawer, leg], max: 2,
    names: [desk/desks, writing desk/writing desks, computer desk/computer desks],
    rooms: {study: 4, bedroom: 1.2, guest_room: 0.5, playroom: 0.5, living_room: 0.3, family_room: 0.2,
      attic: 0.2},
    attributes: {color: '@furniture_colors', material: '@furniture_materials', size: '@sizes',
      shape: [rectangular, l-shaped, square, curved]}}
  desk_chair: {holds: ['on'], parts: [armrest, wheel, seat],
    names: [desk chair/desk chairs, swivel chair/swivel chairs, computer chair/computer chairs],
    rooms: {study: 3, bedroom: 1, playroom: 0.3},
    attributes: {color: [black, gray, white, blue, red, brown],
      material: [leather, mesh, fabric, plastic, faux leather, vinyl]}}
  filing_cabinet: {holds: [in, 'on'], parts: [drawer, lock], max: 2,
    names: [filing cabinet/filing cabinets, file cabinet/file cabinets],
    rooms: {study: 2, storage_room: 0.5, garage: 0.3, attic: 0.2},
    attributes: {color: [gray, black, white, beige, silver, blue],
      material: [metal, steel, wood, plastic], state: [open, closed, locked]}}
  whiteboard: {names: [whiteboard/whiteboards, dry-erase board/dry-erase boards], holds: ['on'],
    rooms: {study: 1.5, playroom: 0.8, kitchen: 0.3, garage: 0.3},
    attributes: {size: '@sizes', writing: '@whiteboard_writings', color: [white, silver, black, brown]}}
  bulletin_board: {holds: ['on'],
    names: [bulletin board/bulletin boards, corkboard/corkboards, pinboard/pinboards],
    rooms: {study: 1, kitchen: 0.5, playroom: 0.5, hallway: 0.3, bedroom: 0.3},
    attributes: {color: [brown, black, white, gray, blue], material: [cork, felt, fabric],
      size: '@sizes'}}

  # hallway and entryway
  coat_rack: {holds: ['on'],
    names: [coat rack/coat racks, coat stand/coat stands, coat hook/coat hooks],
    rooms: {entryway: 2.5, hallway: 2, closet: 0.5, bedroom: 0.3},
    attributes: {color: '@furniture_colors', material: [wood, metal, iron, bamboo]}}
  shoe_rack: {names: [shoe rack/shoe racks, shoe shelf/shoe shelves], holds: ['on'],
    rooms: {entryway: 2.5, hallway: 1.5, closet: 1.5, garage: 0.5, bedroom: 0.3},
    attributes: {color: '@furniture_colors', material: [wood, metal, bamboo, plastic]}}

  # garage, laundry room, gym, balcony
  car: {names: [car/cars], holds: [in], parts: [wheel], max: 2,
    rooms: {garage: 3},
    attributes: {color: '@colors', brand: '@car_brands', state: [locked, unlocked], size: '@sizes'}}
  bicycle: {names: [bicycle/bicycles, bike/bikes], parts: [wheel, seat], max: 2,
    rooms: {garage: 2, storage_room: 0.5, hallway: 0.3, balcony: 0.3},
    attributes: {color: '@colors', brand: [trek, specialized, giant, cannondale, schwinn, raleigh],
      size: '@sizes'}}
  workbench: {names: [workbench/workbenches], holds: ['on', under], parts: [drawer, leg],
    rooms: {garage: 3, storage_room: 0.5, attic: 0.2, laundry_room: 0.2},
    attributes: {color: '@wood_colors', material: [wood, metal, steel, plywood],
      texture: '@hard_textures'}}
  washing_machine: {holds: [in, 'on'], parts: [knob],
    names: [washing machine/washing machines, washer/washers],
    rooms: {laundry_room: 4, bathroom: 0.5, kitchen: 0.5, garage: 0.5},
    attributes: {color: '@appliance_colors', brand: '@appliance_brands',
      state: [open, closed, running, 'off']}}
  dryer: {holds: [in, 'on'], parts: [knob],
    names: [dryer/dryers, tumble dryer/tumble dryers, clothes dryer/clothes dryers],
    rooms: {laundry_room: 3.5, garage: 0.3, kitchen: 0.2},
    attributes: {color: '@appliance_colors', brand: '@appliance_brands',
      state: [open, closed, running, 'off']}}
  ironing_board: {names: [ironing board/ironing boards], holds: ['on'],
    rooms: {laundry_room: 2, closet: 0.5, bedroom: 0.3, guest_room: 0.3},
    attributes: {color: '@colors', pattern: '@patterns', material: [metal, wood]}}
  treadmill: {names: [treadmill/treadmills], holds: ['on'], parts: [screen],
    rooms: {gym: 3, garage: 0.3, family_room: 0.2, storage_room: 0.2},
    attributes: {color: [black, gray, silver, white],
      brand: [nordictrack, peloton, proform, life fitness, technogym], state: ['on', 'off']}}
  weight_bench: {names: [weight bench/weight benches], holds: ['on', under],
    rooms: {gym: 2, garage: 0.5},
    attributes: {color: [black, red, gray, blue], material: [metal, vinyl, leather, steel]}}
  grill: {names: [grill/grills, barbecue/barbecues, bbq/bbqs], parts: [knob, handle],
    rooms: {balcony: 2, garage: 0.5},
    attributes: {color: [black, silver, red, gray], brand: [weber, char-broil, traeger, napoleon],
      state: ['on', 'off'], material: [stainless steel, cast iron, steel]}}

# --- items: V4 small movable things -----------------------------------------------------------
# Each kind is one mapping: names and the small fields first, then hosts and attributes.
# hosts: big key -> relations it may have there (each in that host's holds); max: most at one
# host (default 2); holdable: a person may hold it ("the phone held by the person").
items:
  # living room things
  book: {names: [book/books, novel/novels, paperback/paperbacks], max: 4, holdable: true,
    hosts: {coffee_table: ['on'], side_table: ['on'], bookcase: ['on', in], shelf: ['on'],
      nightstand: ['on', in], desk: ['on'], table: ['on'], dining_table: ['on'], sofa: ['on'],
      armchair: ['on'], bed: ['on'], floor: ['on'], windowsill: ['on'], ottoman: ['on']},
    attributes: {color: '@colors', title: '@book_titles', author: '@authors', state: [open, closed],
      size: '@sizes', thickness: [thick, thin]}}
  magazine: {names: [magazine/magazines], max: 3, holdable: true,
    hosts: {coffee_table: ['on', under], side_table: ['on', under], sofa: ['on'], nightstand: ['on'],
      table: ['on'], dining_table: ['on'], desk: ['on'], bed: ['on'], ottoman: ['on'], toilet: ['on'],
      floor: ['on']},
    attributes: {color: '@colors', title: '@magazine_titles', state: [open, closed]}}
  newspaper: {names: [newspaper/newspapers], max: 2, holdable: true,
    hosts: {coffee_table: ['on'], dining_table: ['on'], table: ['on'], sofa: ['on'], armchair: ['on'],
      recliner: ['on'], side_table: ['on'], counter: ['on'], island: ['on'], floor: ['on']},
    attributes: {title: '@newspaper_titles', headline: '@headlines', state: [open, folded]}}
  remote: {max: 2, holdable: true,
    names: [remote/remotes, remote control/remote controls, clicker/clickers],
    hosts: {coffee_table: ['on'], sofa: ['on', under], side_table: ['on'], tv_stand: ['on'],
      armchair: ['on'], recliner: ['on'], bed: ['on'], nightstand: ['on'], ottoman: ['on']},
    attributes: {color: [black, gray, white, silver], brand: '@brands', size: '@sizes'}}
  pillow: {names: [pillow/pillows, throw pillow/throw pillows], max: 4,
    hosts: {bed: ['on'], sofa: ['on'], armchair: ['on'], recliner: ['on'], bench: ['on'], floor: ['on'],
      rug: ['on']},
    attributes: {color: '@colors', pattern: '@patterns', texture: '@fabric_textures',
      material: '@fabric_materials', shape: [square, rectangular, round], size: '@sizes'}}
  cushion: {names: [cushion/cushions], max: 4,
    hosts: {sofa: ['on'], armchair: ['on'], chair: ['on'], bench: ['on'], rocking_chair: ['on'],
      ottoman: ['on'], floor: ['on'], desk_chair: ['on'], pet_bed: ['on']},
    attributes: {color: '@colors', pattern: '@patterns', texture: '@fabric_textures',
      material: '@fabric_materials', shape: [square, rectangular, round]}}
  blanket: {names: [blanket/blankets, throw/throws], max: 2,
    hosts: {sofa: ['on'], bed: ['on'], armchair: ['on'], recliner: ['on'], crib: [in], ottoman: ['on'],
      bench: ['on'], floor: ['on'], toy_chest: [in], pet_bed: ['on', in], changing_table: ['on']},
    attributes: {color: '@colors', pattern: '@patterns', texture: '@fabric_textures',
      material: [wool, cotton, fleece, cashmere, knit, acrylic], state: [folded, unfolded]}}
  plant: {names: [plant/plants, potted plant/potted plants, houseplant/houseplants], max: 3,
    hosts: {windowsill: ['on'], shelf: ['on'], floor: ['on'], side_table: ['on'], coffee_table: ['on'],
      plant_stand: ['on'], counter: ['on'], desk: ['on'], table: ['on'], dining_table: ['on'],
      bookcase: ['on'], nightstand: ['on'], fireplace: ['on'], chest_of_drawers: ['on']},
    attributes: {size: '@sizes', height: [tall, short],
      color: [green, dark green, light green, variegated, red], state: [healthy, wilted, dry]}}
  vase: {names: [vase/vases], max: 2, holdable: true,
    hosts: {coffee_table: ['on'], dining_table: ['on'], side_table: ['on'], shelf: ['on'],
      windowsill: ['on'], fireplace: ['on'], table: ['on'], sideboard: ['on'], bookcase: ['on'],
      counter: ['on'], nightstand: ['on'], piano: ['on'], dresser: ['on'], chest_of_drawers: ['on'],
      plant_stand: ['on']},
    attributes: {color: '@colors', material: [glass, ceramic, porcelain, crystal, metal, clay],
      shape: '@object_shapes', contents: '@vase_contents', size: '@sizes', pattern: '@patterns'}}
  candle: {names: [candle/candles], max: 3, holdable: true,
    hosts: {coffee_table: ['on'], dining_table: ['on'], fireplace: ['on'], side_table: ['on'],
      shelf: ['on'], windowsill: ['on'], bathtub: ['on'], nightstand: ['on'], sideboard: ['on'],
      table: ['on'], dresser: ['on'], chest_of_drawers: ['on']},
    attributes: {color: '@colors', state: [lit, unlit], size: '@sizes', scent: '@scents',
      shape: [cylindrical, square, round]}}
  picture_frame: {max: 3, holdable: true,
    names: [picture frame/picture frames, photo frame/photo frames],
    hosts: {wall: ['on'], shelf: ['on'], side_table: ['on'], nightstand: ['on'], desk: ['on'],
      fireplace: ['on'], piano: ['on'], dresser: ['on'], bookcase: ['on'], sideboard: ['on'],
      tv_stand: ['on'], chest_of_drawers: ['on']},
    attributes: {color: [black, white, gold, silver, brown, natural],
      material: [wood, metal, silver, glass, plastic], shape: [rectangular, square, oval, round],
      size: '@sizes', subject: '@subjects'}}
  photo: {names: [photo/photos, photograph/photographs, picture/pictures], max: 3, holdable: true,
    hosts: {wall: ['on'], fridge: ['on'], bulletin_board: ['on'], desk: ['on'], shelf: ['on'],
      nightstand: ['on'], bookcase: ['on']},
    attributes: {subject: '@subjects', size: '@sizes'}}
  painting: {names: [painting/paintings, artwork/artworks], max: 2,
    hosts: {wall: ['on'], floor: ['on'], fireplace: ['on']},
    attributes: {color: '@colors', subject: '@subjects', size: '@sizes',
      shape: [rectangular, square, oval, round]}}
  poster: {names: [poster/posters], max: 2,
    hosts: {wall: ['on'], door: ['on'], bulletin_board: ['on']},
    attributes: {color: '@colors', text: '@poster_texts', size: '@sizes'}}
  clock: {names: [clock/clocks, wall clock/wall clocks], max: 1,
    hosts: {wall: ['on'], shelf: ['on'], fireplace: ['on'], desk: ['on'], side_table: ['on'],
      bookcase: ['on'], counter: ['on']},
    attributes: {color: '@colors', shape: [round, square, rectangular, oval], time shown: '@times',
      material: [wood, metal, plastic, glass], size: '@sizes'}}
  board_game: {names: [board game/board games], max: 2,
    hosts: {shelf: ['on'], coffee_table: ['on'], table: ['on'], dining_table: ['on'], floor: ['on'],
      bookcase: ['on', in], cabinet: [in], toy_chest: [in]},
    attributes: {title: '@board_game_titles', color: '@colors', state: [open, closed]}}
  puzzle: {names: [puzzle/puzzles, jigsaw puzzle/jigsaw puzzles], max: 1,
    hosts: {table: ['on'], coffee_table: ['on'], dining_table: ['on'], floor: ['on'], shelf: ['on']},
    attributes: {subject: '@subjects', state: [finished, unfinished], size: '@sizes'}}
  game_console: {names: [game console/game consoles, video game console/video game consoles], max: 1,
    hosts: {tv_stand: ['on', in], shelf: ['on'], desk: ['on'], floor: ['on']},
    attributes: {color: [black, white, gray], brand: [sony, nintendo, microsoft], state: ['on', 'off']}}
  controller: {max: 2, holdable: true,
    names: [controller/controllers, game controller/game controllers, gamepad/gamepads],
    hosts: {coffee_table: ['on'], sofa: ['on'], tv_stand: ['on'], floor: ['on'], desk: ['on'],
      bed: ['on']},
    attributes: {color: [black, white, gray, red, blue], brand: [sony, nintendo, microsoft, logitech],
      state: ['on', 'off']}}
  speaker: {max: 2,
    names: [speaker/speakers, bluetooth speaker/bluetooth speakers, smart speaker/smart speakers],
    hosts: {shelf: ['on'], tv_stand: ['on'], desk: ['on'], side_table: ['on'], counter: ['on'],
      nightstand: ['on'], bookcase: ['on'], floor: ['on']},
    attributes: {color: [black, white, gray, blue, red],
      brand: [bose, jbl, sonos, sony, amazon, google, apple], state: ['on', 'off'], size: '@sizes',
      shape: [round, cylindrical, rectangular]}}
  tissue_box: {names: [tissue box/tissue boxes, box of tissues/boxes of tissues], max: 1,
    hosts: {coffee_table: ['on'], nightstand: ['on'], side_table: ['on'], desk: ['on'], counter: ['on'],
      toilet: ['on'], dresser: ['on']},
    attributes: {color: '@colors', pattern: '@patterns', state: [full, empty],
      brand: [kleenex, puffs, scotties]}}
  basket: {names: [basket/baskets], max: 2, holdable: true,
    hosts: {floor: ['on'], shelf: ['on'], counter: ['on'], table: ['on'], bookcase: ['on', in],
      dining_table: ['on'], coffee_table: ['on'], wardrobe: ['on'], bench: [under],
      side_table: [under]},
    attributes: {color: [brown, natural, white, black, beige, gray],
      material: [wicker, straw, rattan, plastic, wire, jute], contents: '@basket_contents',
      state: [full, empty], size: '@sizes'}}

  # kitchen things
  cup: {names: [cup/cups, mug/mugs, coffee cup/coffee cups, teacup/teacups], max: 4, holdable: true,
    hosts: {counter: ['on'], dining_table: ['on'], table: ['on'], coffee_table: ['on'],
      side_table: ['on'], desk: ['on'], nightstand: ['on'], sink: [in], dishwasher: [in], cabinet: [in],
      island: ['on'], microwave: [in]},
    attributes: {color: '@colors', material: '@kitchenware_materials',
      state: [full, empty, clean, dirty], pattern: '@patterns', text: '@mug_texts', size: '@sizes'}}
  wine_glass: {names: [wine glass/wine glasses], max: 4, holdable: true,
    hosts: {dining_table: ['on'], counter: ['on'], coffee_table: ['on'], table: ['on'], sink: [in],
      cabinet: [in], dishwasher: [in], sideboard: ['on', in], island: ['on']},
    attributes: {state: [full, empty, clean, dirty], contents: '@glass_contents', size: '@sizes'}}
  tumbler: {max: 4, holdable: true,
    names: [tumbler/tumblers, drinking glass/drinking glasses, water glass/water glasses],
    hosts: {counter: ['on'], dining_table: ['on'], table: ['on'], nightstand: ['on'],
      coffee_table: ['on'], desk: ['on'], sink: [in], dishwasher: [in], cabinet: [in]},
    attributes: {state: [full, empty, clean, dirty], contents: '@glass_contents',
      color: [clear, blue, green, amber, smoky gray], size: '@sizes'}}
  plate: {names: [plate/plates, dish/dishes], max: 4, holdable: true,
    hosts: {dining_table: ['on'], counter: ['on'], table: ['on'], sink: [in], dishwasher: [in],
      cabinet: [in], island: ['on'], coffee_table: ['on'], sideboard: ['on', in]},
    attributes: {color: '@colors', material: '@kitchenware_materials', state: [clean, dirty],
      pattern: '@patterns', shape: [round, square, oval], size: '@sizes'}}
  bowl: {names: [bowl/bowls], max: 3, holdable: true,
    hosts: {dining_table: ['on'], counter: ['on'], table: ['on'], sink: [in], dishwasher: [in],
      cabinet: [in], island: ['on'], coffee_table: ['on'], fridge: [in], microwave: [in]},
    attributes: {color: '@colors', material: '@kitchenware_materials',
      state: [full, empty, clean, dirty], contents: '@bowl_contents', size: '@sizes',
      pattern: '@patterns'}}
  fork: {names: [fork/forks], max: 4, holdable: true,
    hosts: {dining_table: ['on'], counter: ['on'], table: ['on'], sink: [in], dishwasher: [in],
      island: ['on']},
    attributes: {material: [stainless steel, silver, plastic, wood],
      color: [silver, gold, black, white], state: [clean, dirty]}}
  knife: {names: [knife/knives], max: 3, holdable: true,
    hosts: {counter: ['on'], dining_table: ['on'], table: ['on'], sink: [in], dishwasher: [in],
      island: ['on']},
    attributes: {material: [stainless steel, steel, ceramic, silver, plastic],
      color: [silver, black, white, gold], size: '@sizes', state: [clean, dirty]}}
  spoon: {names: [spoon/spoons, teaspoon/teaspoons], max: 4, holdable: true,
    hosts: {dining_table: ['on'], counter: ['on'], table: ['on'], sink: [in], dishwasher: [in],
      island: ['on']},
    attributes: {material: [stainless steel, silver, plastic, wood],
      color: [silver, gold, black, white], state: [clean, dirty], size: '@sizes'}}
  pan: {names: [pan/pans, frying pan/frying pans, skillet/skillets], max: 2, holdable: true,
    hosts: {stove: ['on'], oven: [in], cabinet: [in], sink: [in], counter: ['on'], dishwasher: [in],
      island: ['on']},
    attributes: {material: '@cookware_materials', color: [black, silver, red, gray, copper],
      state: [clean, dirty], size: '@sizes'}}
  pot: {names: [pot/pots, saucepan/saucepans, stockpot/stockpots], max: 2, holdable: true,
    hosts: {stove: ['on'], oven: [in], cabinet: [in], sink: [in], counter: ['on'], fridge: [in],
      dishwasher: [in], island: ['on']},
    attributes: {material: '@cookware_materials', color: [black, silver, red, gray, copper, blue],
      state: [clean, dirty, full, empty], size: '@sizes'}}
  kettle: {names: [kettle/kettles, teakettle/teakettles], max: 1, holdable: true,
    hosts: {stove: ['on'], counter: ['on'], island: ['on']},
    attributes: {color: '@appliance_colors',
      material: [stainless steel, glass, plastic, ceramic, copper], brand: '@kitchen_brands',
      state: [full, empty], temperature: [hot, warm, cold]}}
  toaster: {names: [toaster/toasters], max: 1,
    hosts: {counter: ['on'], island: ['on'], cabinet: [in]},
    attributes: {color: '@appliance_colors', brand: '@kitchen_brands', state: ['on', 'off'],
      material: [stainless steel, plastic, chrome]}}
  blender: {names: [blender/blenders], max: 1,
    hosts: {counter: ['on'], island: ['on'], cabinet: [in]},
    attributes: {color: '@appliance_colors', brand: '@kitchen_brands',
      state: [full, empty, 'on', 'off'], contents: [smoothie, soup, milkshake, juice],
      material: [glass, plastic]}}
  coffee_maker: {max: 1,
    names: [coffee maker/coffee makers, coffee machine/coffee machines,
      espresso machine/espresso machines],
    hosts: {counter: ['on'], island: ['on']},
    attributes: {color: '@appliance_colors', brand: [keurig, nespresso, breville,
      de'longhi, mr coffee, cuisinart, krups], state: ['on', 'off']}}
  cutting_board: {max: 2, holdable: true,
    names: [cutting board/cutting boards, chopping board/chopping boards],
    hosts: {counter: ['on'], island: ['on'], cabinet: [in], table: ['on'], sink: [in]},
    attributes: {color: [brown, natural, white, black, green, red],
      material: [wood, bamboo, plastic, marble, glass], shape: [rectangular, round, square],
      state: [clean, dirty], size: '@sizes'}}
  apple: {names: [apple/apples], max: 4, holdable: true,
    hosts: {counter: ['on'], dining_table: ['on'], table: ['on'], island: ['on'], fridge: [in],
      coffee_table: ['on'], desk: ['on']},
    attributes: {color: [red, green, yellow], size: '@sizes', state: [whole, sliced, half-eaten]}}
  banana: {names: [banana/bananas], max: 4, holdable: true,
    hosts: {counter: ['on'], island: ['on'], dining_table: ['on'], table: ['on']},
    attributes: {color: [yellow, green, brown], ripeness: [ripe, unripe, overripe],
      state: [peeled, unpeeled]}}
  orange: {names: [orange/oranges], max: 4, holdable: true,
    hosts: {counter: ['on'], island: ['on'], dining_table: ['on'], table: ['on'], fridge: [in]},
    attributes: {size: '@sizes', state: [whole, peeled, sliced], ripeness: [ripe, unripe, overripe]}}
  bread: {names: [bread, loaf of bread/loaves of bread], max: 1,
    hosts: {counter: ['on'], island: ['on'], dining_table: ['on'], table: ['on'], cabinet: [in]},
    attributes: {state: [sliced, whole, fresh, stale], color: [white, brown, golden brown]}}
  jar: {names: [jar/jars], max: 3, holdable: true,
    hosts: {counter: ['on'], shelf: ['on'], cabinet: [in], fridge: [in], island: ['on'], table: ['on']},
    attributes: {label: '@jar_labels', contents: '@jar_contents', state: [open, closed, full, empty],
      material: [glass, plastic, ceramic], size: '@sizes'}}
  can: {names: [can/cans, tin/tins], max: 4, holdable: true,
    hosts: {shelf: ['on'], cabinet: [in], counter: ['on'], fridge: [in], table: ['on']},
    attributes: {label: '@can_labels', state: [open, closed, full, empty], size: '@sizes'}}
  bottle: {names: [bottle/bottles], max: 3, holdable: true,
    hosts: {counter: ['on'], fridge: [in], table: ['on'], dining_table: ['on'], shelf: ['on'],
      cabinet: [in], desk: ['on'], nightstand: ['on'], island: ['on'], coffee_table: ['on']},
    attributes: {color: [clear, green, brown, blue, amber], label: '@bottle_labels',
      brand: '@drink_brands', state: [open, closed, full, empty], material: [glass, plastic],
      size: '@sizes'}}
  water_bottle: {names: [water bottle/water bottles], max: 2, holdable: true,
    hosts: {desk: ['on'], nightstand: ['on'], counter: ['on'], table: ['on'], treadmill: ['on'],
      weight_bench: ['on', under], car: [in], coffee_table: ['on'], floor: ['on']},
    attributes: {color: '@colors', brand: '@water_bottle_brands',
      material: [plastic, stainless steel, glass, aluminum], state: [full, empty, open, closed]}}
  trash_can: {max: 1,
    names: [trash can/trash cans, garbage can/garbage cans, wastebasket/wastebaskets,
      waste basket/waste baskets],
    hosts: {floor: ['on'], cabinet: [in], sink: [under], desk: [under]},
    attributes: {color: '@colors', material: [plastic, metal, stainless steel, wicker],
      state: [full, empty], size: '@sizes', shape: [round, square, rectangular]}}

  # bathroom things
  towel: {names: [towel/towels, bath towel/bath towels, hand towel/hand towels], max: 3, holdable: true,
    hosts: {towel_rack: ['on'], door: ['on'], bathtub: ['on'], floor: ['on'], shelf: ['on'],
      counter: ['on'], cabinet: [in], bench: ['on'], washing_machine: [in], dryer: [in],
      weight_bench: ['on'], bed: ['on'], radiator: ['on'], changing_table: ['on'], treadmill: ['on']},
    attributes: {color: '@colors', pattern: '@patterns', texture: '@fabric_textures',
      material: [cotton, linen, bamboo, microfiber, terry cloth],
      state: [clean, dirty, wet, dry, folded], size: '@sizes'}}
  soap: {names: [soap/soaps, bar of soap/bars of soap, hand soap/hand soaps], max: 2, holdable: true,
    hosts: {sink: [in], counter: ['on'], bathtub: ['on'], shower: [in], cabinet: [in]},
    attributes: {color: '@colors', brand: '@toiletry_brands', scent: '@scents',
      shape: [rectangular, oval, round]}}
  toothbrush: {max: 4, holdable: true,
    names: [toothbrush/toothbrushes, electric toothbrush/electric toothbrushes],
    hosts: {counter: ['on'], cabinet: [in], medicine_cabinet: [in, 'on'], shelf: ['on']},
    attributes: {color: '@colors', brand: [oral-b, colgate, philips, crest], state: [wet, dry]}}
  toothpaste: {max: 1, holdable: true,
    names: [toothpaste/toothpastes, tube of toothpaste/tubes of toothpaste],
    hosts: {counter: ['on'], medicine_cabinet: [in, 'on'], cabinet: [in], shelf: ['on']},
    attributes: {color: [white, blue, red, green],
      brand: [colgate, crest, sensodyne, aquafresh, oral-b], state: [open, closed, full, empty]}}
  shampoo: {names: [shampoo/shampoos, shampoo bottle/shampoo bottles], max: 2, holdable: true,
    hosts: {bathtub: ['on', in], shower: [in], shelf: ['on'], cabinet: [in], counter: ['on']},
    attributes: {color: '@colors', brand: [pantene, head and shoulders, dove, herbal essences, garnier,
      l'oreal], scent: '@scents', state: [full, empty]}}
  hair_dryer: {max: 1, holdable: true,
    names: [hair dryer/hair dryers, blow dryer/blow dryers, hairdryer/hairdryers],
    hosts: {counter: ['on'], cabinet: [in], dresser: ['on'], shelf: ['on']},
    attributes: {color: [black, white, pink, red, purple, silver],
      brand: [dyson, conair, remington, philips, revlon, panasonic], state: ['on', 'off']}}
  hairbrush: {names: [hairbrush/hairbrushes, comb/combs], max: 1, holdable: true,
    hosts: {counter: ['on'], dresser: ['on'], nightstand: ['on'], medicine_cabinet: [in],
      cabinet: [in]},
    attributes: {color: '@colors', material: [plastic, wood, bamboo, metal]}}
  toilet_paper: {max: 3, holdable: true,
    names: [toilet paper, roll of toilet paper/rolls of toilet paper, toilet roll/toilet rolls],
    hosts: {toilet: ['on'], shelf: ['on'], cabinet: [in], counter: ['on'], floor: ['on']},
    attributes: {color: [white, cream, pink], state: [full, empty],
      brand: [charmin, cottonelle, scott, andrex, quilted northern]}}
  medicine_bottle: {max: 3, holdable: true,
    names: [medicine bottle/medicine bottles, pill bottle/pill bottles],
    hosts: {medicine_cabinet: [in, 'on'], counter: ['on'], nightstand: ['on'], cabinet: [in],
      shelf: ['on']},
    attributes: {color: [orange, white, brown, amber, blue], label: '@medicine_labels',
      state: [open, closed, full, empty], expiration date: [march twenty twenty-five,
      june twenty twenty-six, january twenty twenty-seven, december twenty twenty-five]}}
  scale: {names: [scale/scales, weighing scale/weighing scales], max: 1,
    hosts: {floor: ['on'], counter: ['on']},
    attributes: {color: [white, black, silver, clear], number shown: '@weight_numbers'}}

  # bedroom things: clothes, accessories, bags
  # PATTERNS.md rule 7: a desk lamp is carried about (V4); a floor lamp stands in its place (V3 lamp)
  desk_lamp: {names: [desk lamp/desk lamps, table lamp/table lamps, bedside lamp/bedside lamps,
      reading lamp/reading lamps], max: 1, holdable: true,
    hosts: {desk: ['on'], nightstand: ['on'], side_table: ['on'], dresser: ['on'], table: ['on'],
      bookcase: ['on'], shelf: ['on'], chest_of_drawers: ['on']},
    attributes: {color: '@colors', material: [metal, brass, glass, ceramic, wood, plastic],
      state: ['on', 'off'], height: [tall, short]}}
  alarm_clock: {names: [alarm clock/alarm clocks], max: 1, holdable: true,
    hosts: {nightstand: ['on'], dresser: ['on'], desk: ['on'], shelf: ['on'], bookcase: ['on']},
    attributes: {color: '@colors', time shown: '@times', shape: [round, square, rectangular]}}
  glasses: {names: [glasses, eyeglasses, reading glasses], max: 1, holdable: true,
    hosts: {nightstand: ['on'], desk: ['on'], coffee_table: ['on'], side_table: ['on'], dresser: ['on'],
      counter: ['on'], table: ['on'], sofa: ['on'], bed: ['on']},
    attributes: {color: [black, brown, gold, silver, tortoiseshell, red, blue, clear],
      shape: [round, square, rectangular, oval, cat-eye], material: [plastic, metal, titanium, acetate],
      brand: [ray-ban, oakley, warby parker, gucci, prada]}}
  watch: {names: [watch/watches, wristwatch/wristwatches], max: 1, holdable: true,
    hosts: {nightstand: ['on'], dresser: ['on'], desk: ['on'], counter: ['on'], side_table: ['on'],
      shelf: ['on']},
    attributes: {color: '@metal_colors',
      material: [gold, silver, stainless steel, leather, plastic, titanium, rubber],
      brand: [rolex, casio, omega, seiko, apple, timex, fossil, swatch, citizen], time shown: '@times',
      shape: [round, square, rectangular]}}
  wallet: {names: [wallet/wallets], max: 1, holdable: true,
    hosts: {nightstand: ['on'], dresser: ['on'], desk: ['on'], counter: ['on'], side_table: ['on'],
      coffee_table: ['on'], table: ['on'], island: ['on'], car: [in], sofa: ['on']},
    attributes: {color: [black, brown, tan, red, navy, gray],
      material: [leather, fabric, canvas, nylon, faux leather], brand: '@fashion_brands',
      contents: [cash, credit cards, receipts, photos, an id card]}}
  purse: {names: [purse/purses, handbag/handbags], max: 1, holdable: true,
    hosts: {counter: ['on'], table: ['on'], chair: ['on'], bed: ['on'], sofa: ['on'], dresser: ['on'],
      side_table: ['on'], coat_rack: ['on'], floor: ['on'], car: [in], bench: ['on'],
      dining_table: ['on'], island: ['on'], stool: ['on']},
    attributes: {color: '@colors', material: [leather, fabric, suede, canvas, faux leather, straw],
      brand: '@fashion_brands', state: [open, closed], size: '@sizes'}}
  bag: {names: [bag/bags, tote bag/tote bags, shopping bag/shopping bags], max: 2, holdable: true,
    hosts: {floor: ['on'], counter: ['on'], table: ['on', under], chair: ['on'], bed: ['on'],
      sofa: ['on'], car: [in], bench: ['on'], island: ['on'], dining_table: ['on'], stool: ['on'],
      desk_chair: ['on']},
    attributes: {color: '@colors', material: [canvas, plastic, paper, leather, fabric, nylon, cotton],
      contents: '@bag_contents', state: [full, empty, open, closed], size: '@sizes'}}
  backpack: {max: 1, holdable: true,
    names: [backpack/backpacks, rucksack/rucksacks, school bag/school bags],
    hosts: {floor: ['on'], chair: ['on', under], bed: ['on'], desk: ['on', under], bench: ['on'],
      coat_rack: ['on'], sofa: ['on'], car: [in], desk_chair: ['on'], stairs: ['on'], table: [under]},
    attributes: {color: '@colors', brand: [jansport, the north face, herschel, nike, adidas],
      pattern: '@patterns', contents: '@bag_contents', state: [open, closed, full, empty],
      material: [nylon, canvas, leather, polyester]}}
  suitcase: {names: [suitcase/suitcases], max: 1,
    hosts: {floor: ['on'], bed: ['on', under], wardrobe: [in, 'on'], car: [in]},
    attributes: {color: '@colors', size: '@sizes',
      material: [plastic, leather, fabric, aluminum, polycarbonate],
      state: [open, closed, packed, empty], brand: [samsonite, rimowa, tumi, american tourister, away]}}
  clothes: {names: [clothes], max: 1,
    hosts: {bed: ['on'], floor: ['on'], chair: ['on'], wardrobe: [in], dresser: [in, 'on'],
      chest_of_drawers: [in], washing_machine: [in], dryer: [in], clothes_rack: ['on'],
      ironing_board: ['on'], sofa: ['on'], bench: ['on']},
    attributes: {color: '@colors', state: [clean, dirty, folded, wet, dry]}}
  pants: {names: [pants, trousers, jeans], max: 2, holdable: true,
    hosts: {bed: ['on'], chair: ['on'], floor: ['on'], wardrobe: [in], dresser: [in],
      chest_of_drawers: [in], clothes_rack: ['on'], washing_machine: [in], dryer: [in],
      ironing_board: ['on']},
    attributes: {color: '@colors', material: [denim, cotton, wool, linen, corduroy, polyester, leather],
      state: [clean, dirty, folded, wrinkled]}}
  shirt: {names: [shirt/shirts, t-shirt/t-shirts, blouse/blouses], max: 2, holdable: true,
    hosts: {bed: ['on'], chair: ['on'], floor: ['on'], wardrobe: [in], dresser: [in],
      chest_of_drawers: [in], clothes_rack: ['on'], washing_machine: [in], dryer: [in],
      ironing_board: ['on']},
    attributes: {color: '@colors', pattern: '@patterns', material: '@clothing_materials',
      state: [clean, dirty, folded, ironed, wrinkled], size: '@sizes', brand: '@clothing_brands'}}
  sweater: {max: 1, holdable: true,
    names: [sweater/sweaters, jumper/jumpers, hoodie/hoodies, cardigan/cardigans],
    hosts: {bed: ['on'], chair: ['on'], sofa: ['on'], wardrobe: [in], dresser: [in],
      chest_of_drawers: [in], clothes_rack: ['on'], floor: ['on']},
    attributes: {color: '@colors', pattern: '@patterns',
      material: [wool, cotton, cashmere, acrylic, fleece], texture: '@fabric_textures'}}
  jacket: {names: [jacket/jackets, coat/coats], max: 2, holdable: true,
    hosts: {coat_rack: ['on'], chair: ['on'], door: ['on'], sofa: ['on'], bed: ['on'], wardrobe: [in],
      bench: ['on'], clothes_rack: ['on'], desk_chair: ['on']},
    attributes: {color: '@colors', material: [leather, denim, wool, nylon, fleece, suede, cotton],
      brand: '@clothing_brands', size: '@sizes'}}
  hat: {names: [hat/hats, cap/caps, beanie/beanies], max: 2, holdable: true,
    hosts: {coat_rack: ['on'], shelf: ['on'], bed: ['on'], chair: ['on'], dresser: ['on'],
      table: ['on'], wardrobe: [in, 'on'], bench: ['on']},
    attributes: {color: '@colors', material: [wool, cotton, straw, felt, leather],
      pattern: '@patterns'}}
  shoe: {names: [shoe/shoes, sneaker/sneakers], max: 2, holdable: true,
    hosts: {floor: ['on'], shoe_rack: ['on'], wardrobe: [in], bed: [under], stairs: ['on'],
      bench: [under, 'on'], rug: ['on'], chair: [under], dining_table: [under]},
    attributes: {color: '@colors', brand: '@shoe_brands',
      material: [leather, canvas, suede, rubber, mesh], size: '@sizes'}}
  slipper: {names: [slipper/slippers], max: 2,
    hosts: {floor: ['on'], bed: [under], shoe_rack: ['on'], rug: ['on']},
    attributes: {color: '@colors', material: [fleece, wool, cotton, faux fur, suede],
      texture: '@fabric_textures'}}
  sock: {names: [sock/socks], max: 3, holdable: true,
    hosts: {floor: ['on'], bed: ['on', under], dresser: [in], chest_of_drawers: [in],
      washing_machine: [in], dryer: [in], sofa: [under], rug: ['on'], radiator: ['on']},
    attributes: {color: '@colors', pattern: '@patterns', material: [cotton, wool, nylon]}}

  # children's and baby things
  teddy_bear: {max: 2, holdable: true,
    names: [teddy bear/teddy bears, teddy/teddies, stuffed animal/stuffed animals],
    hosts: {bed: ['on'], crib: [in], shelf: ['on'], toy_chest: [in, 'on'], sofa: ['on'],
      armchair: ['on'], rocking_chair: ['on'], floor: ['on'], rug: ['on'], bookcase: ['on'],
      changing_table: ['on']},
    attributes: {color: [brown, white, tan, pink, gray, beige, blue], size: '@sizes',
      texture: [soft, fluffy, fuzzy, plush]}}
  doll: {names: [doll/dolls], max: 2, holdable: true,
    hosts: {bed: ['on'], shelf: ['on'], toy_chest: [in], floor: ['on'], crib: [in], dresser: ['on'],
      bookcase: ['on'], rug: ['on']},
    attributes: {clothing: '@kids_clothing', hair color: '@hair_colors', size: '@sizes'}}
  toy: {names: [toy/toys], max: 4, holdable: true,
    hosts: {floor: ['on'], rug: ['on'], toy_chest: [in, 'on'], shelf: ['on'], bed: ['on', under],
      sofa: ['on'], crib: [in], bookcase: ['on'], table: ['on', under], pet_bed: ['on'], stairs: ['on'],
      dining_table: [under], chair: [under]},
    attributes: {color: '@colors', material: [plastic, wood, rubber, fabric, metal], size: '@sizes'}}
  ball: {names: [ball/balls], max: 2, holdable: true,
    hosts: {floor: ['on'], rug: ['on'], toy_chest: [in], shelf: ['on'], bed: [under], sofa: [under],
      pet_bed: [in], table: [under], dining_table: [under], chair: [under]},
    attributes: {color: '@colors', size: '@sizes', material: [rubber, leather, plastic, foam],
      pattern: '@patterns'}}

  # study and electronics
  laptop: {names: [laptop/laptops], max: 1, holdable: true,
    hosts: {desk: ['on'], coffee_table: ['on'], table: ['on'], dining_table: ['on'], bed: ['on'],
      sofa: ['on'], nightstand: ['on'], counter: ['on'], island: ['on'], side_table: ['on'],
      ottoman: ['on']},
    attributes: {color: '@electronics_colors',
      brand: [apple, dell, hp, lenovo, asus, acer, microsoft, samsung, razer],
      state: [open, closed, 'on', 'off'], size: '@sizes'}}
  computer: {names: [computer/computers, desktop computer/desktop computers, pc/pcs], max: 1,
    hosts: {desk: ['on', under]},
    attributes: {color: [black, white, silver, gray], brand: [dell, hp, lenovo, apple, asus, acer],
      state: ['on', 'off']}}
  tablet: {names: [tablet/tablets, ipad/ipads], max: 1, holdable: true,
    hosts: {desk: ['on'], coffee_table: ['on'], bed: ['on'], sofa: ['on'], nightstand: ['on'],
      counter: ['on'], table: ['on'], armchair: ['on'], side_table: ['on'], island: ['on']},
    attributes: {color: '@electronics_colors',
      brand: [apple, samsung, amazon, lenovo, microsoft, google], state: ['on', 'off'], size: '@sizes'}}
  phone: {max: 1, holdable: true,
    names: [phone/phones, cell phone/cell phones, smartphone/smartphones, mobile phone/mobile phones,
      cellphone/cellphones],
    hosts: {nightstand: ['on'], desk: ['on'], coffee_table: ['on'], side_table: ['on'], counter: ['on'],
      table: ['on'], dining_table: ['on'], sofa: ['on'], bed: ['on'], armchair: ['on'],
      recliner: ['on'], island: ['on'], dresser: ['on'], car: [in]},
    attributes: {color: '@electronics_colors',
      brand: [apple, samsung, google, motorola, oneplus, nokia, xiaomi, sony, huawei],
      state: ['on', 'off'], size: '@sizes'}}
  keyboard: {names: [keyboard/keyboards], max: 1,
    hosts: {desk: ['on']},
    attributes: {color: [black, white, gray, silver, pink],
      brand: [logitech, apple, microsoft, razer, corsair, dell]}}
  mouse: {names: [mouse/mice, computer mouse/computer mice], max: 1, holdable: true,
    hosts: {desk: ['on']},
    attributes: {color: [black, white, gray, silver, pink],
      brand: [logitech, apple, microsoft, razer, corsair, dell]}}
  monitor: {names: [monitor/monitors, computer monitor/computer monitors], max: 2,
    hosts: {desk: ['on']},
    attributes: {color: [black, white, silver, gray], brand: [dell, lg, samsung, asus, acer, hp, benq],
      size: '@sizes', state: ['on', 'off']}}
  printer: {names: [printer/printers], max: 1,
    hosts: {desk: ['on'], shelf: ['on'], cabinet: ['on'], filing_cabinet: ['on'], table: ['on']},
    attributes: {color: [black, white, gray], brand: [hp, canon, epson, brother, xerox],
      state: ['on', 'off']}}
  charger: {names: [charger/chargers, phone charger/phone chargers], max: 2, holdable: true,
    hosts: {nightstand: ['on'], desk: ['on', in], counter: ['on'], side_table: ['on'], floor: ['on']},
    attributes: {color: [white, black, gray]}}
  cable: {names: [cable/cables, cord/cords, extension cord/extension cords], max: 3, holdable: true,
    hosts: {desk: ['on', under], floor: ['on'], tv_stand: ['on', in], nightstand: ['on']},
    attributes: {color: [black, white, gray, red, blue], length: [long, short]}}
  headphones: {names: [headphones, headset/headsets, earbud/earbuds], max: 1, holdable: true,
    hosts: {desk: ['on'], nightstand: ['on'], bed: ['on'], sofa: ['on'], coffee_table: ['on'],
      side_table: ['on'], shelf: ['on']},
    attributes: {color: '@electronics_colors',
      brand: [sony, bose, apple, beats, sennheiser, jbl, skullcandy]}}
  camera: {names: [camera/cameras], max: 1, holdable: true,
    hosts: {desk: ['on'], shelf: ['on'], table: ['on'], dresser: ['on'], coffee_table: ['on'],
      nightstand: ['on'], bookcase: ['on']},
    attributes: {color: [black, silver, gray, white],
      brand: [canon, nikon, sony, fujifilm, panasonic, olympus, gopro, leica, kodak],
      state: ['on', 'off'], battery level: [full, half, low, empty]}}
  notebook: {names: [notebook/notebooks, notepad/notepads, journal/journals], max: 2, holdable: true,
    hosts: {desk: ['on', in], nightstand: ['on'], table: ['on'], coffee_table: ['on'],
      bookcase: ['on', in], shelf: ['on'], bed: ['on'], dining_table: ['on']},
    attributes: {color: '@colors', state: [open, closed], writing: '@writings', size: '@sizes'}}
  pen: {names: [pen/pens, ballpoint pen/ballpoint pens], max: 3, holdable: true,
    hosts: {desk: ['on', in], nightstand: ['on'], table: ['on'], counter: ['on'], coffee_table: ['on'],
      dining_table: ['on']},
    attributes: {color: '@colors', brand: [bic, parker, pilot, uni-ball, paper mate],
      ink color: [blue, black, red, green]}}
  pencil: {names: [pencil/pencils], max: 3, holdable: true,
    hosts: {desk: ['on'], table: ['on'], nightstand: ['on'], counter: ['on'], dining_table: ['on']},
    attributes: {color: [yellow, red, blue, green, black, pink], state: [sharp, blunt],
      length: [long, short]}}
  marker: {names: [marker/markers, highlighter/highlighters], max: 3, holdable: true,
    hosts: {desk: ['on'], whiteboard: ['on'], table: ['on'], shelf: ['on']},
    attributes: {color: '@colors', brand: [sharpie, crayola, expo, stabilo], state: [capped, uncapped]}}
  note: {names: [note/notes, sticky note/sticky notes, post-it/post-its], max: 3, holdable: true,
    hosts: {fridge: ['on'], desk: ['on'], bulletin_board: ['on'], door: ['on'], wall: ['on'],
      counter: ['on'], table: ['on'], dining_table: ['on'], nightstand: ['on'], whiteboard: ['on']},
    attributes: {color: [yellow, pink, blue, green, orange, white], writing: '@writings'}}
  letter: {names: [letter/letters], max: 2, holdable: true,
    hosts: {desk: ['on'], table: ['on'], dining_table: ['on'], counter: ['on'], coffee_table: ['on'],
      side_table: ['on'], nightstand: ['on'], island: ['on'], floor: ['on'], sideboard: ['on']},
    attributes: {writing: '@letter_writings', state: [open, sealed], color: [white, cream, blue, pink]}}
  envelope: {names: [envelope/envelopes], max: 2, holdable: true,
    hosts: {desk: ['on'], table: ['on'], dining_table: ['on'], counter: ['on'], side_table: ['on'],
      sideboard: ['on'], island: ['on']},
    attributes: {color: [white, brown, manila, yellow, red, blue], state: [open, sealed],
      writing: [for mom, to grandma, urgent, bills, happy birthday, personal], size: '@sizes'}}
  piece_of_paper: {max: 3, holdable: true,
    names: [piece of paper/pieces of paper, sheet of paper/sheets of paper],
    hosts: {desk: ['on'], table: ['on'], dining_table: ['on'], counter: ['on'], floor: ['on'],
      coffee_table: ['on'], fridge: ['on'], nightstand: ['on'], bulletin_board: ['on']},
    attributes: {writing: '@writings', color: [white, yellow, blue, pink, green],
      state: [folded, crumpled, flat]}}
  folder: {names: [folder/folders, file folder/file folders, binder/binders], max: 3, holdable: true,
    hosts: {desk: ['on'], filing_cabinet: [in, 'on'], shelf: ['on'], bookcase: ['on'], table: ['on']},
    attributes: {color: '@colors', label: '@folder_labels', state: [open, closed],
      contents: [bills, receipts, tax forms, homework, contracts, photos]}}
  calendar: {names: [calendar/calendars], max: 1,
    hosts: {wall: ['on'], fridge: ['on'], desk: ['on'], bulletin_board: ['on'], door: ['on']},
    attributes: {number shown: '@day_numbers', month shown: '@months', subject: '@subjects'}}
  scissors: {names: [scissors, pair of scissors/pairs of scissors], max: 1, holdable: true,
    hosts: {desk: ['on', in], counter: ['on'], table: ['on'], cabinet: [in], shelf: ['on'],
      dining_table: ['on'], island: ['on'], workbench: ['on']},
    attributes: {color: [black, red, blue, orange, silver, green], size: '@sizes',
      material: [metal, stainless steel, plastic]}}
  coin: {names: [coin/coins], max: 4, holdable: true,
    hosts: {desk: ['on'], nightstand: ['on'], counter: ['on'], dresser: ['on'], floor: ['on'],
      table: ['on'], coffee_table: ['on'], car: [in], sofa: [under]},
    attributes: {color: [gold, silver, copper, bronze], size: '@sizes',
      denomination: [penny, nickel, dime, quarter, one euro, two euros, one pound]}}
  key: {names: [key/keys, car key/car keys, house key/house keys], max: 1, holdable: true,
    hosts: {counter: ['on'], table: ['on'], side_table: ['on'], nightstand: ['on'], dresser: ['on'],
      desk: ['on'], coffee_table: ['on'], island: ['on'], dining_table: ['on'], coat_rack: ['on'],
      car: [in], sideboard: ['on'], sofa: ['on']},
    attributes: {color: [silver, gold, brass, black, copper], material: [brass, metal, steel, nickel],
      size: '@sizes'}}

  # garage, tools and cleaning
  toolbox: {names: [toolbox/toolboxes, tool box/tool boxes, tool kit/tool kits], max: 1, holdable: true,
    hosts: {workbench: ['on', under], shelf: ['on'], floor: ['on'], car: [in], cabinet: [in, 'on']},
    attributes: {color: [red, black, gray, blue, yellow, orange, silver, green],
      material: [metal, plastic, steel], state: [open, closed], brand: '@tool_brands',
      contents: [tools, screws, nails, wrenches, screwdrivers, drill bits]}}
  hammer: {names: [hammer/hammers], max: 1, holdable: true,
    hosts: {workbench: ['on'], shelf: ['on'], floor: ['on'], cabinet: [in], wall: ['on']},
    attributes: {color: [black, red, yellow, blue, brown, orange], material: [steel, wood, fiberglass],
      brand: '@tool_brands', size: '@sizes'}}
  screwdriver: {names: [screwdriver/screwdrivers], max: 2, holdable: true,
    hosts: {workbench: ['on'], shelf: ['on'], cabinet: [in], wall: ['on'], counter: ['on']},
    attributes: {color: [black, red, yellow, blue, orange, green], size: '@sizes',
      brand: '@tool_brands'}}
  drill: {max: 1, holdable: true,
    names: [drill/drills, power drill/power drills, cordless drill/cordless drills],
    hosts: {workbench: ['on'], shelf: ['on'], floor: ['on'], cabinet: [in]},
    attributes: {color: [yellow, black, green, teal, blue, red, orange], brand: '@tool_brands',
      state: ['on', 'off'], battery level: [full, half, low, empty]}}
  flashlight: {names: [flashlight/flashlights, torch/torches], max: 1, holdable: true,
    hosts: {workbench: ['on'], shelf: ['on'], nightstand: [in, 'on'], cabinet: [in], car: [in],
      counter: ['on']},
    attributes: {color: [black, red, yellow, blue, silver], state: ['on', 'off'], size: '@sizes'}}
  ladder: {names: [ladder/ladders, stepladder/stepladders], max: 1,
    hosts: {wall: ['on'], floor: ['on']},
    attributes: {material: [aluminum, wood, fiberglass, steel], height: [tall, short],
      state: [open, folded], color: [silver, orange, yellow, brown, gray]}}
  bucket: {names: [bucket/buckets, pail/pails], max: 1, holdable: true,
    hosts: {floor: ['on'], shelf: ['on'], sink: [in, under], workbench: [under], bathtub: [in],
      cabinet: [in]},
    attributes: {color: '@colors', material: [plastic, metal, galvanized steel], state: [full, empty],
      contents: [water, soapy water, cleaning supplies, sand, ice, paint]}}
  broom: {names: [broom/brooms], max: 1, holdable: true,
    hosts: {wall: ['on'], floor: ['on'], cabinet: [in]},
    attributes: {color: '@colors', material: [straw, plastic, wood, metal]}}
  mop: {names: [mop/mops], max: 1, holdable: true,
    hosts: {wall: ['on'], floor: ['on'], cabinet: [in], bathtub: [in]},
    attributes: {color: '@colors', state: [wet, dry, clean, dirty]}}
  vacuum_cleaner: {names: [vacuum cleaner/vacuum cleaners, vacuum/vacuums, hoover/hoovers], max: 1,
    hosts: {floor: ['on'], cabinet: [in]},
    attributes: {color: [red, purple, gray, black, yellow, blue, silver],
      brand: [dyson, shark, hoover, bissell, miele, eureka], state: ['on', 'off']}}

  # laundry room
  iron: {names: [iron/irons, clothes iron/clothes irons], max: 1, holdable: true,
    hosts: {ironing_board: ['on'], shelf: ['on'], counter: ['on'], cabinet: [in]},
    attributes: {color: [white, blue, purple, black, silver, red],
      brand: [rowenta, philips, tefal, sunbeam, black and decker, hamilton beach], state: ['on', 'off'],
      temperature: [hot, warm, cold]}}
  laundry_basket: {max: 1, holdable: true,
    names: [laundry basket/laundry baskets, hamper/hampers, laundry hamper/laundry hampers],
    hosts: {floor: ['on'], washing_machine: ['on'], dryer: ['on'], bed: ['on'], bench: ['on'],
      stairs: ['on']},
    attributes: {color: [white, blue, gray, brown, natural, black, pink],
      material: [plastic, wicker, mesh, fabric, bamboo, canvas], contents: '@laundry_contents',
      state: [full, empty], size: '@sizes'}}
  detergent: {max: 1, holdable: true,
    names: [detergent/detergents, laundry detergent/laundry detergents],
    hosts: {washing_machine: ['on'], dryer: ['on'], shelf: ['on'], cabinet: [in], counter: ['on'],
      floor: ['on']},
    attributes: {brand: [tide, persil, gain, ariel, arm and hammer, seventh generation],
      color: [orange, blue, white, green, purple], state: [full, empty, open, closed],
      scent: '@scents'}}

  # hobbies, sports and storage
  guitar: {names: [guitar/guitars], max: 1, holdable: true,
    hosts: {floor: ['on'], wall: ['on'], bed: ['on'], sofa: ['on'], armchair: ['on']},
    attributes: {color: [natural, black, red, sunburst, white, blue, brown],
      brand: [fender, gibson, yamaha, martin, taylor, ibanez, epiphone],
      material: [wood, maple, mahogany, spruce]}}
  yoga_mat: {names: [yoga mat/yoga mats, exercise mat/exercise mats], max: 1, holdable: true,
    hosts: {floor: ['on'], shelf: ['on'], wall: ['on'], bench: ['on']},
    attributes: {color: '@colors', material: [rubber, foam, cork, pvc], state: [rolled up, unrolled],
      pattern: '@patterns'}}
  dumbbell: {names: [dumbbell/dumbbells, kettlebell/kettlebells], max: 4, holdable: true,
    hosts: {floor: ['on'], weight_bench: ['on', under], shelf: ['on']},
    attributes: {color: [black, gray, silver, blue, pink, red],
      material: [iron, cast iron, rubber, neoprene, chrome],
      weight: [five pounds, ten pounds, fifteen pounds, twenty pounds, twenty-five pounds]}}
  umbrella: {names: [umbrella/umbrellas], max: 1, holdable: true,
    hosts: {coat_rack: ['on'], floor: ['on'], door: ['on'], car: [in], wardrobe: [in],
      shoe_rack: ['on']},
    attributes: {color: '@colors', pattern: '@patterns', state: [open, closed, wet, dry],
      size: '@sizes'}}
  box: {max: 3, holdable: true,
    names: [box/boxes, cardboard box/cardboard boxes, storage box/storage boxes],
    hosts: {floor: ['on'], shelf: ['on'], wardrobe: [in, 'on'], bed: [under], desk: [under, 'on'],
      table: ['on'], counter: ['on'], cabinet: [in, 'on'], workbench: ['on', under], car: [in],
      bookcase: ['on']},
    attributes: {color: [brown, white, black, gray, blue, red, clear],
      material: [cardboard, plastic, wood, metal], label: '@box_labels', contents: '@box_contents',
      state: [open, closed, full, empty], size: '@sizes'}}

  # pets' things
  pet_bowl: {max: 2,
    names: [pet bowl/pet bowls, dog bowl/dog bowls, cat bowl/cat bowls, food bowl/food bowls,
      water bowl/water bowls],
    hosts: {floor: ['on']},
    attributes: {color: '@colors', material: [stainless steel, ceramic, plastic], state: [full, empty],
      contents: [dog food, cat food, water, kibble]}}

# --- beings: V4 people and pets; poses -> big keys they take that pose on ("" = room floor) ---
beings:
  person:
    names: [person/people, flatmate/flatmates, housemate/housemates, roommate/roommates, partner/partners,
            friend/friends, carer/carers, caregiver/caregivers, nurse/nurses, visitor/visitors, guest/guests,
            neighbour/neighbours, neighbor/neighbors, cleaner/cleaners]
    person: true
    poses: &adult_poses
      sitting: [sofa, armchair, recliner, chair, desk_chair, stool, bench, bed, rocking_chair,
                ottoman, ""]
      standing: [""]
      lying: [bed, sofa, ""]
      sleeping: [bed, sofa, recliner, armchair]
    attributes: &adult_attributes
      clothing: '@clothing'
      activity: '@activities'
      expression: '@expressions'
      state: [asleep, awake]
      hair color: '@hair_colors'
  man:
    names: [man/men, guy/guys, boyfriend/boyfriends, gentleman/gentlemen, husband/husbands, dad/dads, father/fathers,
            grandpa/grandpas, grandad/grandads, grandfather/grandfathers, son/sons, brother/brothers, uncle/uncles]
    person: true
    poses: *adult_poses
    attributes: *adult_attributes
  woman:
    names: [woman/women, lady/ladies, girlfriend/girlfriends, wife/wives, mum/mums, mom/moms, mother/mothers, grandma/grandmas,
            granny/grannies, grandmother/grandmothers, daughter/daughters, sister/sisters, aunt/aunts]
    person: true
    poses: *adult_poses
    attributes: *adult_attributes
  child:
    names: [child/children, kid/kids, teenager/teenagers, teen/teens]
    person: true
    poses: &child_poses
      sitting: [sofa, chair, bed, stool, bench, armchair, ""]
      standing: [""]
      lying: [bed, sofa, rug, ""]
      sleeping: [bed, sofa]
    attributes: &child_attributes
      clothing: '@kids_clothing'
      activity: '@child_activities'
      expression: '@expressions'
      state: [asleep, awake]
      hair color: '@hair_colors'
  boy:
    names: [boy/boys]
    person: true
    poses: *child_poses
    attributes: *child_attributes
  girl:
    names: [girl/girls]
    person: true
    poses: *child_poses
    attributes: *child_attributes
  baby:
    names: [baby/babies, toddler/toddlers, infant/infants]
    person: true
    poses:
      sitting: [rug, ""]
      lying: [crib, changing_table, rug, bed]
      sleeping: [crib, bed]
      crawling: [rug, ""]
    attributes:
      clothing: [white onesie, pink onesie, blue onesie, yellow romper, striped onesie,
                 green pajamas]
      activity: [sleeping, crying, playing, eating, crawling, laughing]
      expression: [smiling, crying, laughing, yawning, sleepy, surprised, calm]
      state: [asleep, awake]
  cat:
    names: [cat/cats, kitten/kittens]
    person: false
    poses:
      sleeping: [sofa, bed, rug, armchair, pet_bed, windowsill, ""]
      sitting: [windowsill, sofa, chair, counter, bed, desk, ""]
      lying: [rug, sofa, bed, pet_bed, ""]
      standing: [""]
    attributes:
      color: '@cat_colors'
      breed: '@cat_breeds'
      state: [asleep, awake]
      activity: '@pet_activities'
      size: [small, medium, large]
  dog:
    names: [dog/dogs, puppy/puppies]
    person: false
    poses:
      sleeping: [pet_bed, rug, sofa, bed, ""]
      sitting: [rug, ""]
      lying: [rug, pet_bed, sofa, ""]
      standing: [""]
    attributes:
      color: '@dog_colors'
      breed: '@dog_breeds'
      state: [asleep, awake]
      activity: '@pet_activities'
      size: [small, medium, large]
  rabbit:
    names: [rabbit/rabbits, bunny/bunnies]
    person: false
    poses:
      sitting: [rug, ""]
      sleeping: [rug, ""]
    attributes:
      color: [white, brown, gray, black, black and white, tan]
      state: [asleep, awake]
      activity: [eating, sleeping, grooming, hopping around]
      size: [small, medium, large]

# --- perception: where the robot must stand to observe an attribute ---------------------------
# remote: perceivable from the parent level at a glance (geometry, overall look, where it is);
# close: needs a close look at (or touch of) the thing itself (fine print, surface, inner state,
# readings). The first line of each list is PATTERNS.md's table; the rest are extra attributes
# for the perception task, some used by the homes above and some only there.
perception:
  remote: [color, size, shape, count, existence, position, height, length,
           width, depth, thickness, diameter, orientation, location, arrangement, distance,
           clothing, silhouette, outline, style, layout, angle, tilt, alignment, spacing,
           brightness, hair color, occupancy, direction, color scheme, proportions, visibility,
           breed, number of people, overall appearance]
  close: [material, texture, state, text, title, brand, label, writing, number shown, time shown,
          activity, expression, contents, pattern,
          font, page number, serial number, model number, expiration date, ingredients, price,
          temperature, battery level, volume level, weight, smell, scent, dust, condition,
          handwriting, logo, screen content, channel, song playing, author, headline, subject,
          month shown, ripeness, ink color, denomination, firmness, stitching, engraving,
          inscription, signature, freshness, moisture, damage, setting, mode, fabric,
          thread count, language]

# --- perception_objects: extra object names (outside the homes) for the perception task -------
perception_objects: [abacus, accordion, anvil, astrolabe, bagpipes, barometer, bellows, bongo,
                     butter churn, canoe, cuckoo clock, didgeridoo, dreamcatcher, gong, gramophone,
                     gyroscope, harpsichord, hookah, humidifier, inkwell, kaleidoscope, kayak,
                     lute, mandolin, metronome, microscope, model train, orrery, periscope,
                     projector, quill, robot vacuum, samovar, sculpture, sewing dummy, sextant,
                     ship in a bottle, sousaphone, spinning wheel, statue, suit of armor, sundial,
                     telescope, theremin, totem pole, treasure chest, tuba, weather vane,
                     wind turbine, zither]

# --- relation_words: what users say -> the pattern relation (PATTERNS.md rule 6) -------------
relation_words:
  'on': 'on'
  in: in
  under: under
  above: above
  below: below
  behind: behind
  in front of: in front of
  next to: next to
  near: near
  left of: left of
  right of: right of
  beside: next to
  by: next to
  alongside: next to
  over: above
  beneath: under
  underneath: under
  inside: in
  within: in
  on top of: 'on'
  hanging on: 'on'
  hanging from: 'on'
  leaning on: 'on'
  attached to: 'on'
  around: near
  close to: near
  to the left of: left of
  to the right of: right of

# --- spellings: American -> British forms of the same word (PATTERNS.md rule 4: a pattern keeps
# the question's own word, so "What colour is the grey mug?" is `V4 mug (grey) > A colour`).
# The generator writes the British form in some questions (questions.noise.british).
spellings:
  color: colour
  colors: colours
  gray: grey
  aluminum: aluminium
  pajamas: pyjamas
  jewelry: jewellery
  center: centre
  fiber: fibre
  microfiber: microfibre
  cozy: cosy
  checkered: chequered
  mold: mould
  theater: theatre
  catalog: catalogue
  favorite: favourite
  striped: stripy
