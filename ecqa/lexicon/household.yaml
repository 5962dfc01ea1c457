# The household vocabulary: about a thousand more kinds of things people name in homes, each with
# its level (PATTERNS.md rule 7: V3 stands in its place, V4 is carried about), the names people
# use (British and American, one word or two), and the public category lists that hold it.
#
# Read by ecqa/lexicon/load.py (add_household): each kind is placed in homes like the
# lexicon.yaml kind it names in `like` (its rooms and holds for V3, its hosts for V4, and its
# attributes), less often than the hand-written kinds (lexicon.HOUSEHOLD_WEIGHT). Its names are
# lexicon nouns everywhere: the generator writes them, the served grammar holds each to its
# level (`readings: all`), the speller takes them for real words, and a share of the kinds is
# held out for test_unseen_vocab (questions.heldout_household).
#
# sources (category names matched against the published lists; 2026-12-18):
#   scannet200  ScanNet200's 200 categories (Rozenberszki et al., ECCV 2022)
#   lvis        LVIS v1 (and v0.5) categories (Gupta et al., CVPR 2019)
#   ade20k      ADE20K SceneParse150 / ADE-847 classes (Zhou et al., CVPR 2017)
#   hm3d        Matterport3D mpcat40 categories (Chang et al., 3DV 2017)
#   objects365  Objects365 v1/v2 categories (Shao et al., ICCV 2019)
#   coco        COCO's 80 categories (Lin et al., ECCV 2014)
#   common      in none of the lists checked; a thing people commonly name at home
# Written by hand with the help of those lists, checked by tests/test_lexicon.py.
# Nouns are 'singular/plural' (one form alone: plural-only or mass), as in lexicon.yaml.

kinds:
  # --- V3: furniture, fixtures, large appliances, structure, things that stand in place
  loveseat: {level: 3, like: sofa, names: [loveseat/loveseats, love seat/love seats, two-seater/two-seaters], sources: [lvis]}
  sofa_bed: {level: 3, like: sofa, names: [sofa bed/sofa beds, sleeper sofa/sleeper sofas, pull-out couch/pull-out couches, pull-out sofa/pull-out sofas], sources: [lvis, ade20k]}
  futon: {level: 3, like: sofa, names: [futon/futons], sources: [lvis]}
  chaise_longue: {level: 3, like: sofa, names: [chaise longue/chaise longues, chaise lounge/chaise lounges, chaise/chaises], sources: [lvis, ade20k]}
  daybed: {level: 3, like: bed, names: [daybed/daybeds, day bed/day beds], sources: [common]}
  beanbag: {level: 3, like: armchair, names: [beanbag/beanbags, bean bag/bean bags, beanbag chair/beanbag chairs, bean bag chair/bean bag chairs], sources: [lvis]}
  accent_chair: {level: 3, like: armchair, names: [accent chair/accent chairs, occasional chair/occasional chairs], sources: [common]}
  wingback_chair: {level: 3, like: armchair, names: [wingback chair/wingback chairs, wing chair/wing chairs, wingback/wingbacks], sources: [common]}
  papasan_chair: {level: 3, like: armchair, names: [papasan chair/papasan chairs, papasan/papasans], sources: [common]}
  hanging_chair: {level: 3, like: armchair, names: [hanging chair/hanging chairs, egg chair/egg chairs, swing chair/swing chairs, hammock chair/hammock chairs], sources: [common]}
  massage_chair: {level: 3, like: recliner, names: [massage chair/massage chairs], sources: [common]}
  gaming_chair: {level: 3, like: desk_chair, names: [gaming chair/gaming chairs], sources: [common]}
  folding_chair: {level: 3, like: chair, names: [folding chair/folding chairs, fold-up chair/fold-up chairs, folded chair/folded chairs, camping chair/camping chairs], sources: [scannet200, lvis]}
  stacking_chair: {level: 3, like: chair, names: [stacking chair/stacking chairs, stackable chair/stackable chairs], sources: [common]}
  directors_chair: {level: 3, like: chair, names: [director's chair/director's chairs, directors chair/directors chairs], sources: [common]}
  high_chair: {level: 3, like: chair, names: [high chair/high chairs, highchair/highchairs], sources: [lvis]}
  wheelchair: {level: 3, like: chair, names: [wheelchair/wheelchairs, wheel chair/wheel chairs], sources: [lvis, ade20k, objects365]}
  glider_chair: {level: 3, like: rocking_chair, names: [glider/gliders, glider chair/glider chairs, nursing chair/nursing chairs], sources: [common]}
  deck_chair: {level: 3, like: chair, names: [deck chair/deck chairs, deckchair/deckchairs, beach chair/beach chairs], sources: [lvis, ade20k]}
  sun_lounger: {level: 3, like: bench, names: [sun lounger/sun loungers, lounger/loungers, sunbed/sunbeds, sun bed/sun beds], sources: [common]}
  adirondack_chair: {level: 3, like: chair, names: [adirondack chair/adirondack chairs, muskoka chair/muskoka chairs], sources: [common]}
  outdoor_chair: {level: 3, like: chair, names: [outdoor chair/outdoor chairs, lawn chair/lawn chairs], sources: [common]}
  outdoor_sofa: {level: 3, like: bench, names: [outdoor sofa/outdoor sofas, rattan sofa/rattan sofas], sources: [common]}
  outdoor_bench: {level: 3, like: bench, names: [outdoor bench/outdoor benches, park bench/park benches], sources: [common]}
  swing: {level: 3, like: bench, names: [swing/swings, swing seat/swing seats, swing bench/swing benches], sources: [objects365]}
  hammock: {level: 3, like: bench, names: [hammock/hammocks], sources: [lvis, ade20k]}
  piano_bench: {level: 3, like: piano, names: [piano bench/piano benches, piano stool/piano stools, music stool/music stools], sources: [lvis]}
  storage_bench: {level: 3, like: bench, names: [storage bench/storage benches, bench box/bench boxes], sources: [common]}
  shoe_bench: {level: 3, like: shoe_rack, names: [shoe bench/shoe benches], sources: [common]}
  bed_bench: {level: 3, like: bench, names: [bed bench/bed benches, end-of-bed bench/end-of-bed benches, blanket bench/blanket benches], sources: [common]}
  window_seat: {level: 3, like: windowsill, names: [window seat/window seats], sources: [common]}
  banquette: {level: 3, like: bench, names: [banquette/banquettes, dining booth/dining booths, breakfast nook/breakfast nooks, booth/booths], sources: [common]}
  nest_of_tables: {level: 3, like: side_table, names: [nest of tables/nests of tables, nesting table/nesting tables], sources: [common]}
  sofa_table: {level: 3, like: side_table, names: [sofa table/sofa tables], sources: [common]}
  breakfast_bar: {level: 3, like: island, names: [breakfast bar/breakfast bars, breakfast counter/breakfast counters], sources: [common]}
  home_bar: {level: 3, like: sideboard, names: [bar/bars, home bar/home bars, wet bar/wet bars, bar counter/bar counters], sources: [scannet200, ade20k]}
  bistro_table: {level: 3, like: table, names: [bistro table/bistro tables, cafe table/cafe tables, bistro set/bistro sets], sources: [common]}
  outdoor_table: {level: 3, like: table, names: [outdoor table/outdoor tables], sources: [common]}
  picnic_table: {level: 3, like: table, names: [picnic table/picnic tables], sources: [common]}
  folding_table: {level: 3, like: table, names: [folding table/folding tables, trestle table/trestle tables, fold-out table/fold-out tables], sources: [common]}
  card_table: {level: 3, like: table, names: [card table/card tables, game table/game tables, games table/games tables, poker table/poker tables, chess table/chess tables], sources: [ade20k]}
  pool_table: {level: 3, like: table, names: [pool table/pool tables, billiard table/billiard tables, snooker table/snooker tables, billiards table/billiards tables], sources: [lvis, ade20k, objects365]}
  ping_pong_table: {level: 3, like: table, names: [ping pong table/ping pong tables, ping-pong table/ping-pong tables, table tennis table/table tennis tables], sources: [lvis, ade20k]}
  foosball_table: {level: 3, like: table, names: [foosball table/foosball tables, table football/table footballs], sources: [ade20k]}
  air_hockey_table: {level: 3, like: table, names: [air hockey table/air hockey tables], sources: [common]}
  play_table: {level: 3, like: table, names: [play table/play tables, activity table/activity tables, kids' table/kids' tables], sources: [common]}
  craft_table: {level: 3, like: table, names: [craft table/craft tables, hobby table/hobby tables], sources: [common]}
  sewing_table: {level: 3, like: table, names: [sewing table/sewing tables, sewing cabinet/sewing cabinets], sources: [common]}
  drop_leaf_table: {level: 3, like: dining_table, names: [drop-leaf table/drop-leaf tables, gateleg table/gateleg tables, drop leaf table/drop leaf tables], sources: [common]}
  dressing_table: {level: 3, like: dresser, names: [dressing table/dressing tables, vanity table/vanity tables, makeup table/makeup tables, makeup vanity/makeup vanities], sources: [common]}
  drafting_table: {level: 3, like: desk, names: [drafting table/drafting tables, drawing table/drawing tables, draughting table/draughting tables], sources: [common]}
  standing_desk: {level: 3, like: desk, names: [standing desk/standing desks, sit-stand desk/sit-stand desks, stand-up desk/stand-up desks, height-adjustable desk/height-adjustable desks], sources: [common]}
  corner_desk: {level: 3, like: desk, names: [corner desk/corner desks, l-shaped desk/l-shaped desks], sources: [common]}
  secretary_desk: {level: 3, like: desk, names: [secretary desk/secretary desks, secretaire/secretaires, writing bureau/writing bureaus], sources: [common]}
  roll_top_desk: {level: 3, like: desk, names: [roll-top desk/roll-top desks, rolltop desk/rolltop desks], sources: [common]}
  butcher_block: {level: 3, like: island, names: [butcher block/butcher blocks, chopping block/chopping blocks, butcher's block/butcher's blocks], sources: [common]}
  bunk_bed: {level: 3, like: bed, names: [bunk bed/bunk beds, bunkbed/bunkbeds, bunk/bunks], sources: [lvis]}
  high_sleeper: {level: 3, like: bed, names: [high sleeper/high sleepers, mid sleeper/mid sleepers, cabin bed/cabin beds], sources: [common]}
  trundle_bed: {level: 3, like: bed, names: [trundle bed/trundle beds, trundle/trundles], sources: [common]}
  murphy_bed: {level: 3, like: bed, names: [murphy bed/murphy beds, wall bed/wall beds, fold-down bed/fold-down beds], sources: [common]}
  four_poster_bed: {level: 3, like: bed, names: [four-poster bed/four-poster beds, four-poster/four-posters, canopy bed/canopy beds, four poster bed/four poster beds], sources: [common]}
  folding_bed: {level: 3, like: bed, names: [folding bed/folding beds, camp bed/camp beds, rollaway bed/rollaway beds, rollaway/rollaways], sources: [common]}
  waterbed: {level: 3, like: bed, names: [waterbed/waterbeds, water bed/water beds], sources: [common]}
  toddler_bed: {level: 3, like: crib, names: [toddler bed/toddler beds, junior bed/junior beds], sources: [common]}
  cradle: {level: 3, like: crib, names: [cradle/cradles, bassinet/bassinets, bassinette/bassinettes], sources: [ade20k]}
  playpen: {level: 3, like: crib, names: [playpen/playpens, play yard/play yards, travel cot/travel cots, play pen/play pens], sources: [lvis]}
  stroller: {level: 3, like: bicycle, names: [stroller/strollers, pram/prams, pushchair/pushchairs, buggy/buggies, baby carriage/baby carriages], sources: [lvis, ade20k, objects365]}
  baby_gate: {level: 3, like: stairs, names: [baby gate/baby gates, stair gate/stair gates, safety gate/safety gates, child gate/child gates, pet gate/pet gates], sources: [common]}
  rocking_horse: {level: 3, like: toy_chest, names: [rocking horse/rocking horses, hobby horse/hobby horses], sources: [ade20k]}
  dollhouse: {level: 3, like: toy_chest, names: [dollhouse/dollhouses, doll's house/doll's houses, dolls house/dolls houses], sources: [lvis, ade20k]}
  play_kitchen: {level: 3, like: toy_chest, names: [play kitchen/play kitchens, toy kitchen/toy kitchens], sources: [common]}
  play_tent: {level: 3, like: toy_chest, names: [play tent/play tents, teepee/teepees, tipi/tipis, play house/play houses, playhouse/playhouses], sources: [common]}
  toy_organizer: {level: 3, like: toy_chest, names: [toy organizer/toy organizers, toy organiser/toy organisers, toy storage unit/toy storage units, toy shelf/toy shelves], sources: [common]}
  slide: {level: 3, like: toy_chest, names: [slide/slides, play slide/play slides], sources: [lvis, objects365]}
  climbing_frame: {level: 3, like: toy_chest, names: [climbing frame/climbing frames, jungle gym/jungle gyms, climbing dome/climbing domes], sources: [ade20k]}
  trampoline: {level: 3, like: toy_chest, names: [trampoline/trampolines], sources: [lvis]}
  tricycle: {level: 3, like: bicycle, names: [tricycle/tricycles, trike/trikes], sources: [lvis, ade20k, objects365]}
  storage_chest: {level: 3, like: toy_chest, names: [chest/chests, storage chest/storage chests, trunk/trunks, steamer trunk/steamer trunks], sources: [lvis, ade20k]}
  blanket_chest: {level: 3, like: toy_chest, names: [blanket chest/blanket chests, hope chest/hope chests, blanket box/blanket boxes, ottoman chest/ottoman chests], sources: [common]}
  tallboy: {level: 3, like: chest_of_drawers, names: [tallboy/tallboys, highboy/highboys, lingerie chest/lingerie chests], sources: [ade20k]}
  jewelry_armoire: {level: 3, like: dresser, names: [jewelry armoire/jewelry armoires, jewellery armoire/jewellery armoires, jewelry cabinet/jewelry cabinets, jewellery cabinet/jewellery cabinets], sources: [common]}
  china_cabinet: {level: 3, like: sideboard, names: [china cabinet/china cabinets, display cabinet/display cabinets, vitrine/vitrines, curio cabinet/curio cabinets, showcase/showcases], sources: [ade20k]}
  welsh_dresser: {level: 3, like: sideboard, names: [welsh dresser/welsh dressers, hutch/hutches, dresser hutch/dresser hutches], sources: [common]}
  wine_cabinet: {level: 3, like: sideboard, names: [wine cabinet/wine cabinets, drinks cabinet/drinks cabinets, liquor cabinet/liquor cabinets, cocktail cabinet/cocktail cabinets], sources: [common]}
  wine_rack: {level: 3, like: shelf, names: [wine rack/wine racks, bottle rack/bottle racks], sources: [ade20k]}
  bar_cart: {level: 3, like: sideboard, names: [bar cart/bar carts, drinks trolley/drinks trolleys, serving cart/serving carts, tea trolley/tea trolleys, serving trolley/serving trolleys], sources: [common]}
  rolling_cart: {level: 3, like: shelf, names: [cart/carts, rolling cart/rolling carts, trolley/trolleys, storage cart/storage carts], sources: [scannet200, lvis, objects365]}
  built_in_wardrobe: {level: 3, like: wardrobe, names: [built-in wardrobe/built-in wardrobes, fitted wardrobe/fitted wardrobes, built-in closet/built-in closets, reach-in closet/reach-in closets], sources: [common]}
  airing_cupboard: {level: 3, like: wardrobe, names: [airing cupboard/airing cupboards, linen cupboard/linen cupboards, linen closet/linen closets, linen press/linen presses], sources: [common]}
  broom_cupboard: {level: 3, like: cabinet, names: [broom cupboard/broom cupboards, broom closet/broom closets, cleaning cupboard/cleaning cupboards], sources: [common]}
  tall_cabinet: {level: 3, like: cabinet, names: [tall cabinet/tall cabinets, storage cabinet/storage cabinets, larder cupboard/larder cupboards, larder unit/larder units], sources: [common]}
  wall_cabinet: {level: 3, like: cabinet, names: [wall cabinet/wall cabinets, wall cupboard/wall cupboards, wall unit/wall units, upper cabinet/upper cabinets], sources: [common]}
  base_cabinet: {level: 3, like: cabinet, names: [base cabinet/base cabinets, base unit/base units, lower cabinet/lower cabinets], sources: [common]}
  corner_cabinet: {level: 3, like: cabinet, names: [corner cabinet/corner cabinets, corner cupboard/corner cupboards, corner unit/corner units], sources: [common]}
  undersink_cabinet: {level: 3, like: cabinet, names: [under-sink cabinet/under-sink cabinets, sink unit/sink units, sink cupboard/sink cupboards, sink cabinet/sink cabinets], sources: [common]}
  vanity: {level: 3, like: medicine_cabinet, names: [vanity/vanities, vanity unit/vanity units, vanity cabinet/vanity cabinets, washstand/washstands], sources: [common]}
  shoe_cabinet: {level: 3, like: shoe_rack, names: [shoe cabinet/shoe cabinets, shoe cupboard/shoe cupboards, shoe storage unit/shoe storage units], sources: [common]}
  locker: {level: 3, like: wardrobe, names: [locker/lockers, storage locker/storage lockers], sources: [lvis, ade20k]}
  safe: {level: 3, like: cabinet, names: [safe/safes, wall safe/wall safes, home safe/home safes, gun safe/gun safes], sources: [common]}
  cube_shelf: {level: 3, like: shelf, names: [cube shelf/cube shelves, cube storage, cubby/cubbies, pigeonhole/pigeonholes, cubbyhole/cubbyholes], sources: [ade20k]}
  wall_shelf: {level: 3, like: shelf, names: [wall shelf/wall shelves, floating shelf/floating shelves, hanging shelf/hanging shelves], sources: [common]}
  corner_shelf: {level: 3, like: shelf, names: [corner shelf/corner shelves], sources: [common]}
  ladder_shelf: {level: 3, like: bookcase, names: [ladder shelf/ladder shelves, leaning shelf/leaning shelves, leaning bookcase/leaning bookcases], sources: [common]}
  ledge: {level: 3, like: windowsill, names: [ledge/ledges, picture ledge/picture ledges, picture shelf/picture shelves], sources: [scannet200]}
  storage_rack: {level: 3, like: shelf, names: [storage rack/storage racks, rack/racks, wire rack/wire racks, metal shelving], sources: [scannet200, ade20k]}
  magazine_rack: {level: 3, like: side_table, names: [magazine rack/magazine racks, newspaper rack/newspaper racks, magazine stand/magazine stands, newspaper stand/newspaper stands], sources: [ade20k]}
  media_tower: {level: 3, like: bookcase, names: [media tower/media towers, cd rack/cd racks, dvd rack/dvd racks, cd tower/cd towers], sources: [common]}
  plate_rack: {level: 3, like: shelf, names: [plate rack/plate racks, plate shelf/plate shelves], sources: [ade20k]}
  spice_rack: {level: 3, like: shelf, names: [spice rack/spice racks], sources: [lvis, ade20k]}
  pot_rack: {level: 3, like: shelf, names: [pot rack/pot racks, pan rack/pan racks, pot hanger/pot hangers], sources: [common]}
  pegboard: {level: 3, like: workbench, names: [pegboard/pegboards, peg board/peg boards, tool board/tool boards, tool rack/tool racks, tool wall/tool walls], sources: [lvis]}
  tool_chest: {level: 3, like: workbench, names: [tool chest/tool chests, tool cabinet/tool cabinets, tool trolley/tool trolleys, roller cabinet/roller cabinets], sources: [common]}
  bike_rack: {level: 3, like: bicycle, names: [bike rack/bike racks, bicycle rack/bicycle racks, bike stand/bike stands, bike hook/bike hooks], sources: [ade20k]}
  umbrella_stand: {level: 3, like: coat_rack, names: [umbrella stand/umbrella stands, umbrella holder/umbrella holders], sources: [ade20k]}
  key_rack: {level: 3, like: coat_rack, names: [key rack/key racks, key hook/key hooks, key holder/key holders, key cabinet/key cabinets], sources: [common]}
  wall_hook: {level: 3, like: coat_rack, names: [hook/hooks, wall hook/wall hooks, robe hook/robe hooks, door hook/door hooks], sources: [ade20k]}
  valet_stand: {level: 3, like: clothes_rack, names: [valet stand/valet stands, clothes valet/clothes valets, suit stand/suit stands, dumb valet/dumb valets], sources: [common]}
  drying_rack: {level: 3, like: clothes_rack, names: [drying rack/drying racks, clothes airer/clothes airers, airer/airers, clothes horse/clothes horses, drying horse/drying horses], sources: [common]}
  washing_line: {level: 3, like: clothes_rack, names: [washing line/washing lines, clothesline/clotheslines, clothes line/clothes lines, rotary airer/rotary airers, rotary washing line/rotary washing lines], sources: [common]}
  luggage_rack: {level: 3, like: bench, names: [luggage rack/luggage racks, suitcase stand/suitcase stands, luggage stand/luggage stands], sources: [ade20k]}
  display_stand: {level: 3, like: plant_stand, names: [display stand/display stands, pedestal/pedestals, plinth/plinths], sources: [ade20k]}
  room_divider: {level: 3, like: bookcase, names: [room divider/room dividers, folding screen/folding screens, partition/partitions, divider/dividers, privacy screen/privacy screens], sources: [scannet200, ade20k]}
  drawer_unit: {level: 3, like: filing_cabinet, names: [drawer unit/drawer units, mobile pedestal/mobile pedestals, filing pedestal/filing pedestals, desk pedestal/desk pedestals], sources: [common]}
  chest_freezer: {level: 3, like: fridge, names: [chest freezer/chest freezers, deep freezer/deep freezers, deep freeze/deep freezes], sources: [common]}
  freezer: {level: 3, like: fridge, names: [freezer/freezers, upright freezer/upright freezers, freezer cabinet/freezer cabinets], sources: [common]}
  mini_fridge: {level: 3, like: fridge, names: [mini fridge/mini fridges, minifridge/minifridges, mini-fridge/mini-fridges, bar fridge/bar fridges, compact fridge/compact fridges], sources: [scannet200, ade20k]}
  wine_fridge: {level: 3, like: fridge, names: [wine fridge/wine fridges, wine cooler/wine coolers, beverage fridge/beverage fridges, drinks fridge/drinks fridges, beer fridge/beer fridges], sources: [common]}
  ice_maker: {level: 3, like: dishwasher, names: [ice maker/ice makers, ice machine/ice machines], sources: [lvis]}
  range_hood: {level: 3, like: stove, names: [range hood/range hoods, cooker hood/cooker hoods, extractor hood/extractor hoods, hood/hoods, exhaust hood/exhaust hoods], sources: [scannet200, ade20k]}
  extractor_fan: {level: 3, like: light, names: [extractor fan/extractor fans, exhaust fan/exhaust fans, vent fan/vent fans, ventilation fan/ventilation fans], sources: [ade20k]}
  backsplash: {level: 3, like: counter, names: [backsplash/backsplashes, splashback/splashbacks], sources: [common]}
  draining_board: {level: 3, like: sink, names: [draining board/draining boards, drainboard/drainboards, drain board/drain boards], sources: [common]}
  garbage_disposal: {level: 3, like: dishwasher, names: [garbage disposal/garbage disposals, waste disposal unit/waste disposal units, waste disposer/waste disposers, garbage disposer/garbage disposers], sources: [common]}
  trash_compactor: {level: 3, like: dishwasher, names: [trash compactor/trash compactors, garbage compactor/garbage compactors], sources: [common]}
  water_cooler: {level: 3, like: fridge, names: [water cooler/water coolers, water dispenser/water dispensers, drinking fountain/drinking fountains], sources: [scannet200, lvis, ade20k]}
  washer_dryer: {level: 3, like: washing_machine, names: [washer-dryer/washer-dryers, washer dryer/washer dryers, combo washer dryer/combo washer dryers], sources: [common]}
  mop_sink: {level: 3, like: sink, names: [mop sink/mop sinks, slop sink/slop sinks, service sink/service sinks], sources: [common]}
  water_heater: {level: 3, like: washing_machine, names: [water heater/water heaters, hot water tank/hot water tanks, hot water cylinder/hot water cylinders, immersion heater/immersion heaters, geyser/geysers, immersion/immersions], sources: [lvis]}
  boiler: {level: 3, like: washing_machine, names: [boiler/boilers, combi boiler/combi boilers, furnace/furnaces], sources: [ade20k]}
  heat_pump: {level: 3, like: washing_machine, names: [heat pump/heat pumps, condenser unit/condenser units], sources: [common]}
  water_softener: {level: 3, like: washing_machine, names: [water softener/water softeners], sources: [common]}
  sump_pump: {level: 3, like: washing_machine, names: [sump pump/sump pumps], sources: [common]}
  storage_tank: {level: 3, like: washing_machine, names: [storage tank/storage tanks, oil tank/oil tanks, water tank/water tanks, tank/tanks], sources: [lvis, ade20k]}
  generator: {level: 3, like: workbench, names: [generator/generators, backup generator/backup generators, power generator/power generators], sources: [lvis]}
  air_compressor: {level: 3, like: workbench, names: [air compressor/air compressors, compressor/compressors], sources: [common]}
  air_conditioner: {level: 3, like: radiator, names: [air conditioner/air conditioners, air conditioning unit/air conditioning units, ac unit/ac units, aircon/aircons, air con/air cons], sources: [lvis, ade20k, objects365]}
  space_heater: {level: 3, like: radiator, names: [space heater/space heaters, electric heater/electric heaters, portable heater/portable heaters, fan heater/fan heaters, oil heater/oil heaters], sources: [common]}
  storage_heater: {level: 3, like: radiator, names: [storage heater/storage heaters, night storage heater/night storage heaters], sources: [common]}
  convector_heater: {level: 3, like: radiator, names: [convector heater/convector heaters, baseboard heater/baseboard heaters, panel heater/panel heaters], sources: [common]}
  radiator_cover: {level: 3, like: radiator, names: [radiator cover/radiator covers, radiator shelf/radiator shelves], sources: [common]}
  standing_fan: {level: 3, like: radiator, names: [fan/fans, standing fan/standing fans, pedestal fan/pedestal fans, floor fan/floor fans, tower fan/tower fans], sources: [scannet200, lvis, ade20k, objects365]}
  air_purifier: {level: 3, like: radiator, names: [air purifier/air purifiers, air cleaner/air cleaners], sources: [common]}
  dehumidifier: {level: 3, like: radiator, names: [dehumidifier/dehumidifiers], sources: [common]}
  wood_stove: {level: 3, like: fireplace, names: [wood stove/wood stoves, wood-burning stove/wood-burning stoves, log burner/log burners, woodburner/woodburners, wood burner/wood burners], sources: [common]}
  fireplace_screen: {level: 3, like: fireplace, names: [fireplace screen/fireplace screens, fire screen/fire screens, fireguard/fireguards, fire guard/fire guards], sources: [common]}
  chimney: {level: 3, like: fireplace, names: [chimney/chimneys, chimney breast/chimney breasts, flue/flues], sources: [ade20k]}
  vent: {level: 3, like: light, names: [vent/vents, air vent/air vents, heating vent/heating vents, air grille/air grilles, vent grille/vent grilles], sources: [scannet200, lvis, ade20k, objects365]}
  duct: {level: 3, like: radiator, names: [duct/ducts, air duct/air ducts, ventilation duct/ventilation ducts], sources: [common]}
  pipe: {level: 3, like: radiator, names: [pipe/pipes, water pipe/water pipes, heating pipe/heating pipes, drainpipe/drainpipes], sources: [scannet200, ade20k]}
  valve: {level: 3, like: sink, names: [stopcock/stopcocks, shut-off valve/shut-off valves, shutoff valve/shutoff valves, valve/valves, water valve/water valves], sources: [ade20k]}
  feature_wall: {level: 3, like: wall, names: [feature wall/feature walls, accent wall/accent walls], sources: [common]}
  chandelier: {level: 3, like: light, names: [chandelier/chandeliers], sources: [lvis, ade20k]}
  pendant_light: {level: 3, like: light, names: [pendant light/pendant lights, pendant lamp/pendant lamps, hanging lamp/hanging lamps, hanging light/hanging lights], sources: [common]}
  wall_light: {level: 3, like: light, names: [wall light/wall lights, sconce/sconces, wall lamp/wall lamps, wall sconce/wall sconces], sources: [ade20k]}
  recessed_light: {level: 3, like: light, names: [recessed light/recessed lights, downlight/downlights, can light/can lights, pot light/pot lights], sources: [common]}
  spotlight: {level: 3, like: light, names: [spotlight/spotlights, spot light/spot lights, track light/track lights, rail light/rail lights], sources: [lvis, ade20k]}
  fluorescent_light: {level: 3, like: light, names: [fluorescent light/fluorescent lights, strip light/strip lights, fluorescent tube/fluorescent tubes, tube light/tube lights, fluorescent lamp/fluorescent lamps], sources: [ade20k]}
  outdoor_light: {level: 3, like: light, names: [outdoor light/outdoor lights, floodlight/floodlights, security light/security lights, wall lantern/wall lanterns], sources: [common]}
  lamppost: {level: 3, like: plant_stand, names: [lamppost/lampposts, lamp post/lamp posts, lamp standard/lamp standards], sources: [lvis]}
  smoke_alarm: {level: 3, like: light, names: [smoke alarm/smoke alarms, smoke detector/smoke detectors, fire alarm/fire alarms, smoke sensor/smoke sensors], sources: [scannet200, lvis, ade20k]}
  co_detector: {level: 3, like: thermostat, names: [carbon monoxide detector/carbon monoxide detectors, carbon monoxide alarm/carbon monoxide alarms, co detector/co detectors, co alarm/co alarms], sources: [common]}
  alarm_panel: {level: 3, like: thermostat, names: [alarm panel/alarm panels, burglar alarm/burglar alarms, security panel/security panels, alarm keypad/alarm keypads, security system/security systems], sources: [ade20k]}
  security_camera: {level: 3, like: thermostat, names: [security camera/security cameras, cctv camera/cctv cameras, surveillance camera/surveillance cameras, cctv], sources: [ade20k, objects365]}
  doorbell: {level: 3, like: thermostat, names: [doorbell/doorbells, door bell/door bells, video doorbell/video doorbells, door chime/door chimes, bell push/bell pushes], sources: [common]}
  intercom: {level: 3, like: thermostat, names: [intercom/intercoms, entry phone/entry phones, entryphone/entryphones, door phone/door phones, buzzer/buzzers], sources: [ade20k]}
  fuse_box: {level: 3, like: washing_machine, names: [fuse box/fuse boxes, breaker box/breaker boxes, consumer unit/consumer units, electrical panel/electrical panels, breaker panel/breaker panels], sources: [common]}
  utility_meter: {level: 3, like: washing_machine, names: [meter/meters, electricity meter/electricity meters, electric meter/electric meters, smart meter/smart meters], sources: [ade20k]}
  gas_meter: {level: 3, like: washing_machine, names: [gas meter/gas meters], sources: [common]}
  water_meter: {level: 3, like: sink, names: [water meter/water meters], sources: [common]}
  control_panel: {level: 3, like: thermostat, names: [control panel/control panels, smart home panel/smart home panels], sources: [ade20k]}
  sprinkler: {level: 3, like: light, names: [sprinkler/sprinklers, fire sprinkler/fire sprinklers, sprinkler head/sprinkler heads], sources: [ade20k]}
  ev_charger: {level: 3, like: car, names: [ev charger/ev chargers, charging point/charging points, charging station/charging stations, wallbox/wallboxes], sources: [common]}
  bidet: {level: 3, like: toilet, names: [bidet/bidets], sources: [ade20k]}
  urinal: {level: 3, like: toilet, names: [urinal/urinals], sources: [lvis, ade20k, objects365]}
  cistern: {level: 3, like: toilet, names: [cistern/cisterns, toilet tank/toilet tanks, toilet cistern/toilet cisterns], sources: [lvis]}
  hot_tub: {level: 3, like: bathtub, names: [hot tub/hot tubs, jacuzzi/jacuzzis, whirlpool bath/whirlpool baths, spa bath/spa baths, whirlpool tub/whirlpool tubs], sources: [ade20k]}
  shower_tray: {level: 3, like: shower, names: [shower tray/shower trays, shower base/shower bases, shower pan/shower pans, shower floor/shower floors], sources: [scannet200]}
  shower_screen: {level: 3, like: shower, names: [shower screen/shower screens, shower door/shower doors, shower enclosure/shower enclosures, bath screen/bath screens], sources: [scannet200]}
  shower_wall: {level: 3, like: shower, names: [shower wall/shower walls, shower surround/shower surrounds, shower panel/shower panels], sources: [scannet200]}
  shower_curtain: {level: 3, like: shower, names: [shower curtain/shower curtains], sources: [scannet200, lvis]}
  shower_rod: {level: 3, like: towel_rack, names: [shower curtain rod/shower curtain rods, shower rail/shower rails, shower rod/shower rods, shower curtain rail/shower curtain rails], sources: [scannet200]}
  shower_seat: {level: 3, like: shower, names: [shower seat/shower seats, shower bench/shower benches, shower stool/shower stools], sources: [common]}
  heated_towel_rail: {level: 3, like: towel_rack, names: [heated towel rail/heated towel rails, towel radiator/towel radiators, towel warmer/towel warmers, heated towel rack/heated towel racks], sources: [common]}
  towel_ring: {level: 3, like: towel_rack, names: [towel ring/towel rings, towel hook/towel hooks, towel holder/towel holders], sources: [ade20k]}
  toilet_paper_holder: {level: 3, like: towel_rack, names: [toilet paper holder/toilet paper holders, toilet roll holder/toilet roll holders, toilet paper dispenser/toilet paper dispensers], sources: [scannet200, ade20k]}
  paper_towel_dispenser: {level: 3, like: towel_rack, names: [paper towel dispenser/paper towel dispensers, paper towel holder/paper towel holders, towel dispenser/towel dispensers, hand towel dispenser/hand towel dispensers], sources: [scannet200, ade20k]}
  grab_bar: {level: 3, like: towel_rack, names: [grab bar/grab bars, grab rail/grab rails, handicap bar/handicap bars, safety rail/safety rails], sources: [scannet200]}
  floor_mirror: {level: 3, like: mirror, names: [floor mirror/floor mirrors, full-length mirror/full-length mirrors, cheval mirror/cheval mirrors, standing mirror/standing mirrors, dressing mirror/dressing mirrors], sources: [common]}
  vanity_mirror: {level: 3, like: mirror, names: [vanity mirror/vanity mirrors, lighted mirror/lighted mirrors, illuminated mirror/illuminated mirrors], sources: [common]}
  doormat: {level: 3, like: rug, names: [doormat/doormats, door mat/door mats, welcome mat/welcome mats, coir mat/coir mats], sources: [lvis]}
  bath_mat: {level: 3, like: rug, names: [bath mat/bath mats, bathmat/bathmats, shower mat/shower mats, bath rug/bath rugs], sources: [lvis]}
  floor_mat: {level: 3, like: rug, names: [floor mat/floor mats, mat/mats, anti-fatigue mat/anti-fatigue mats], sources: [scannet200, ade20k]}
  runner_rug: {level: 3, like: rug, names: [runner/runners, runner rug/runner rugs, carpet runner/carpet runners, stair runner/stair runners], sources: [lvis]}
  skylight: {level: 3, like: window, names: [skylight/skylights, roof window/roof windows, rooflight/rooflights, roof light/roof lights], sources: [ade20k]}
  bay_window: {level: 3, like: window, names: [bay window/bay windows, bow window/bow windows, oriel window/oriel windows], sources: [common]}
  window_frame: {level: 3, like: window, names: [window frame/window frames, window casing/window casings], sources: [common]}
  shutter: {level: 3, like: blinds, names: [shutter/shutters, window shutter/window shutters, plantation shutter/plantation shutters], sources: [ade20k]}
  curtain_rod: {level: 3, like: curtain, names: [curtain rod/curtain rods, curtain pole/curtain poles, curtain rail/curtain rails, curtain track/curtain tracks], sources: [common]}
  pelmet: {level: 3, like: curtain, names: [pelmet/pelmets, valance/valances, cornice box/cornice boxes], sources: [common]}
  screen_door: {level: 3, like: door, names: [screen door/screen doors, fly screen/fly screens, insect screen/insect screens, window screen/window screens, mosquito screen/mosquito screens], sources: [ade20k]}
  french_door: {level: 3, like: door, names: [french door/french doors, french window/french windows, double door/double doors], sources: [ade20k]}
  sliding_door: {level: 3, like: door, names: [sliding door/sliding doors, sliding glass door/sliding glass doors, glass door/glass doors], sources: [common]}
  roller_door: {level: 3, like: door, names: [roller door/roller doors, up-and-over door/up-and-over doors, overhead door/overhead doors, roll-up door/roll-up doors], sources: [common]}
  pocket_door: {level: 3, like: door, names: [pocket door/pocket doors, barn door/barn doors, folding door/folding doors, bifold door/bifold doors], sources: [common]}
  door_frame: {level: 3, like: door, names: [door frame/door frames, doorframe/doorframes, door jamb/door jambs, door casing/door casings], sources: [scannet200, ade20k]}
  doorway: {level: 3, like: door, names: [doorway/doorways, opening/openings, passageway/passageways], sources: [common]}
  archway: {level: 3, like: door, names: [archway/archways, arch/arches], sources: [ade20k]}
  pet_door: {level: 3, like: door, names: [cat flap/cat flaps, dog door/dog doors, pet door/pet doors, dog flap/dog flaps], sources: [common]}
  mail_slot: {level: 3, like: door, names: [letterbox/letterboxes, mail slot/mail slots, letter slot/letter slots, letter plate/letter plates], sources: [lvis]}
  mailbox: {level: 3, like: coat_rack, names: [mailbox/mailboxes, mail box/mail boxes, post box/post boxes], sources: [scannet200, lvis, ade20k]}
  hatch: {level: 3, like: ceiling, names: [hatch/hatches, trapdoor/trapdoors, trap door/trap doors, access hatch/access hatches, ceiling hatch/ceiling hatches], sources: [common]}
  pull_down_ladder: {level: 3, like: stairs, names: [pull-down ladder/pull-down ladders, drop-down ladder/drop-down ladders, folding stairs], sources: [common]}
  stairlift: {level: 3, like: stairs, names: [stairlift/stairlifts, stair lift/stair lifts, chair lift/chair lifts], sources: [common]}
  elevator: {level: 3, like: stairs, names: [elevator/elevators, lift/lifts, home lift/home lifts, home elevator/home elevators], sources: [ade20k]}
  newel_post: {level: 3, like: stairs, names: [newel post/newel posts, newel/newels], sources: [common]}
  ramp: {level: 3, like: stairs, names: [ramp/ramps, wheelchair ramp/wheelchair ramps], sources: [ade20k]}
  beam: {level: 3, like: ceiling, names: [beam/beams, ceiling beam/ceiling beams, exposed beam/exposed beams, rafter/rafters, joist/joists], sources: [ade20k, hm3d]}
  pillar: {level: 3, like: wall, names: [pillar/pillars, column/columns, support column/support columns, support post/support posts], sources: [scannet200, ade20k, hm3d]}
  alcove: {level: 3, like: wall, names: [alcove/alcoves, recess/recesses, niche/niches, wall niche/wall niches, nook/nooks], sources: [ade20k]}
  skirting_board: {level: 3, like: wall, names: [skirting board/skirting boards, skirting, baseboard/baseboards, mopboard/mopboards], sources: [ade20k]}
  cornice: {level: 3, like: ceiling, names: [cornice/cornices, crown molding/crown moldings, crown moulding/crown mouldings, coving], sources: [lvis]}
  dado_rail: {level: 3, like: wall, names: [dado rail/dado rails, chair rail/chair rails, picture rail/picture rails], sources: [common]}
  wall_panel: {level: 3, like: wall, names: [wall panel/wall panels, panel/panels, wainscoting, paneling, panelling], sources: [ade20k]}
  ceiling_rose: {level: 3, like: ceiling, names: [ceiling rose/ceiling roses, ceiling medallion/ceiling medallions], sources: [common]}
  half_wall: {level: 3, like: wall, names: [half wall/half walls, pony wall/pony walls, knee wall/knee walls, dwarf wall/dwarf walls], sources: [common]}
  partition_wall: {level: 3, like: wall, names: [partition wall/partition walls, stud wall/stud walls, glass partition/glass partitions], sources: [common]}
  exercise_bike: {level: 3, like: treadmill, names: [exercise bike/exercise bikes, stationary bike/stationary bikes, spin bike/spin bikes, exercise bicycle/exercise bicycles, indoor bike/indoor bikes], sources: [common]}
  rowing_machine: {level: 3, like: treadmill, names: [rowing machine/rowing machines, indoor rower/indoor rowers, rowing ergometer/rowing ergometers], sources: [ade20k]}
  elliptical: {level: 3, like: treadmill, names: [elliptical/ellipticals, elliptical trainer/elliptical trainers, cross trainer/cross trainers, elliptical machine/elliptical machines], sources: [common]}
  stair_climber: {level: 3, like: treadmill, names: [stair climber/stair climbers, stepper/steppers, step machine/step machines, stair stepper/stair steppers], sources: [common]}
  weight_machine: {level: 3, like: weight_bench, names: [weight machine/weight machines, multi-gym/multi-gyms, cable machine/cable machines, exercise machine/exercise machines, smith machine/smith machines], sources: [common]}
  squat_rack: {level: 3, like: weight_bench, names: [squat rack/squat racks, power rack/power racks, squat stand/squat stands, power cage/power cages], sources: [common]}
  dumbbell_rack: {level: 3, like: weight_bench, names: [dumbbell rack/dumbbell racks, weight rack/weight racks, weight tree/weight trees, kettlebell rack/kettlebell racks], sources: [common]}
  pull_up_bar: {level: 3, like: weight_bench, names: [pull-up bar/pull-up bars, chin-up bar/chin-up bars, pullup bar/pullup bars], sources: [common]}
  punching_bag: {level: 3, like: weight_bench, names: [punching bag/punching bags, punchbag/punchbags, punch bag/punch bags, heavy bag/heavy bags, boxing bag/boxing bags], sources: [ade20k]}
  climbing_wall: {level: 3, like: weight_bench, names: [climbing wall/climbing walls, bouldering wall/bouldering walls, rock climbing wall/rock climbing walls], sources: [common]}
  massage_table: {level: 3, like: weight_bench, names: [massage table/massage tables, massage bed/massage beds], sources: [common]}
  basketball_hoop: {level: 3, like: weight_bench, names: [basketball hoop/basketball hoops, basketball net/basketball nets, basketball backboard/basketball backboards], sources: [lvis, ade20k]}
  dartboard: {level: 3, like: bulletin_board, names: [dartboard/dartboards, dart board/dart boards], sources: [lvis, ade20k]}
  arcade_machine: {level: 3, like: piano, names: [arcade machine/arcade machines, arcade cabinet/arcade cabinets, arcade game/arcade games], sources: [ade20k]}
  pinball_machine: {level: 3, like: piano, names: [pinball machine/pinball machines, pinball table/pinball tables], sources: [common]}
  jukebox: {level: 3, like: piano, names: [jukebox/jukeboxes, juke box/juke boxes], sources: [common]}
  grandfather_clock: {level: 3, like: piano, names: [grandfather clock/grandfather clocks, longcase clock/longcase clocks, grandmother clock/grandmother clocks, floor clock/floor clocks], sources: [common]}
  organ: {level: 3, like: piano, names: [organ/organs, electric organ/electric organs, harmonium/harmoniums, pipe organ/pipe organs], sources: [lvis, ade20k]}
  harp: {level: 3, like: piano, names: [harp/harps], sources: [common]}
  drum_kit: {level: 3, like: piano, names: [drum kit/drum kits, drum set/drum sets, drums], sources: [lvis, ade20k, objects365]}
  music_stand: {level: 3, like: piano, names: [music stand/music stands, sheet music stand/sheet music stands], sources: [scannet200, ade20k]}
  easel: {level: 3, like: plant_stand, names: [easel/easels], sources: [lvis, ade20k]}
  projector_screen: {level: 3, like: tv, names: [projector screen/projector screens, projection screen/projection screens, pull-down screen/pull-down screens], sources: [scannet200, ade20k]}
  tv_mount: {level: 3, like: tv, names: [tv mount/tv mounts, tv bracket/tv brackets, wall mount/wall mounts, tv wall bracket/tv wall brackets], sources: [common]}
  photocopier: {level: 3, like: desk, names: [photocopier/photocopiers, copier/copiers, copy machine/copy machines, photocopy machine/photocopy machines], sources: [scannet200, ade20k]}
  blackboard: {level: 3, like: whiteboard, names: [blackboard/blackboards, chalkboard/chalkboards, chalk board/chalk boards], sources: [scannet200, lvis, ade20k, objects365]}
  cat_tree: {level: 3, like: pet_bed, names: [cat tree/cat trees, cat tower/cat towers, cat condo/cat condos, cat climber/cat climbers], sources: [common]}
  scratching_post: {level: 3, like: pet_bed, names: [scratching post/scratching posts, scratch post/scratch posts, cat scratcher/cat scratchers], sources: [ade20k]}
  dog_crate: {level: 3, like: pet_bed, names: [dog crate/dog crates, pet crate/pet crates, dog cage/dog cages, kennel/kennels], sources: [lvis, ade20k]}
  dog_house: {level: 3, like: pet_bed, names: [dog house/dog houses, doghouse/doghouses], sources: [common]}
  litter_box: {level: 3, like: pet_bed, names: [litter box/litter boxes, litter tray/litter trays, cat litter box/cat litter boxes, kitty litter box/kitty litter boxes], sources: [common]}
  pet_cage: {level: 3, like: pet_bed, names: [pet cage/pet cages, hamster cage/hamster cages, rabbit hutch/rabbit hutches, guinea pig cage/guinea pig cages], sources: [common]}
  birdcage: {level: 3, like: plant_stand, names: [birdcage/birdcages, bird cage/bird cages, aviary/aviaries], sources: [lvis]}
  aquarium: {level: 3, like: side_table, names: [aquarium/aquariums, fish tank/fish tanks], sources: [lvis, ade20k]}
  terrarium: {level: 3, like: side_table, names: [terrarium/terrariums, vivarium/vivariums], sources: [common]}
  motorcycle: {level: 3, like: car, names: [motorcycle/motorcycles, motorbike/motorbikes, moped/mopeds, motor scooter/motor scooters], sources: [lvis, ade20k, objects365, coco]}
  lawn_mower: {level: 3, like: bicycle, names: [lawn mower/lawn mowers, lawnmower/lawnmowers, mower/mowers, ride-on mower/ride-on mowers], sources: [lvis]}
  snowblower: {level: 3, like: bicycle, names: [snowblower/snowblowers, snow blower/snow blowers, snow thrower/snow throwers], sources: [common]}
  wheelbarrow: {level: 3, like: bicycle, names: [wheelbarrow/wheelbarrows, barrow/barrows], sources: [lvis, ade20k]}
  table_saw: {level: 3, like: workbench, names: [table saw/table saws, circular saw bench/circular saw benches], sources: [common]}
  drill_press: {level: 3, like: workbench, names: [drill press/drill presses, pillar drill/pillar drills, bench drill/bench drills], sources: [common]}
  vise: {level: 3, like: workbench, names: [vise/vises, vice/vices, bench vise/bench vises, bench vice/bench vices], sources: [common]}
  sawhorse: {level: 3, like: workbench, names: [sawhorse/sawhorses, saw horse/saw horses, trestle/trestles], sources: [lvis]}
  wheelie_bin: {level: 3, like: grill, names: [wheelie bin/wheelie bins, garbage cart/garbage carts, roll-out bin/roll-out bins, dumpster/dumpsters], sources: [lvis]}
  parasol: {level: 3, like: plant_stand, names: [parasol/parasols, sun umbrella/sun umbrellas, market umbrella/market umbrellas, cantilever umbrella/cantilever umbrellas], sources: [lvis]}
  awning: {level: 3, like: plant_stand, names: [awning/awnings, sunshade/sunshades, sun awning/sun awnings, canopy/canopies], sources: [lvis, ade20k, objects365]}
  pergola: {level: 3, like: plant_stand, names: [pergola/pergolas], sources: [ade20k]}
  gazebo: {level: 3, like: plant_stand, names: [gazebo/gazebos], sources: [ade20k]}
  trellis: {level: 3, like: plant_stand, names: [trellis/trellises, lattice/lattices, plant trellis/plant trellises], sources: [ade20k]}
  window_box: {level: 3, like: plant_stand, names: [window box/window boxes, flower box/flower boxes, planter box/planter boxes, railing planter/railing planters], sources: [lvis]}
  fire_pit: {level: 3, like: grill, names: [fire pit/fire pits, firepit/firepits, chiminea/chimineas, fire bowl/fire bowls], sources: [common]}
  outdoor_heater: {level: 3, like: grill, names: [outdoor heater/outdoor heaters, heat lamp/heat lamps, mushroom heater/mushroom heaters, infrared heater/infrared heaters], sources: [common]}
  pizza_oven: {level: 3, like: grill, names: [pizza oven/pizza ovens, wood-fired oven/wood-fired ovens], sources: [common]}
  smoker: {level: 3, like: grill, names: [smoker/smokers, bbq smoker/bbq smokers, meat smoker/meat smokers], sources: [common]}
  hose_reel: {level: 3, like: grill, names: [hose reel/hose reels, hose cart/hose carts, hose hanger/hose hangers], sources: [common]}
  water_butt: {level: 3, like: plant_stand, names: [water butt/water butts, rain barrel/rain barrels, rain butt/rain butts], sources: [common]}
  birdbath: {level: 3, like: plant_stand, names: [birdbath/birdbaths, bird bath/bird baths], sources: [lvis]}
  bird_feeder: {level: 3, like: plant_stand, names: [bird feeder/bird feeders, birdfeeder/birdfeeders, bird table/bird tables], sources: [lvis]}
  birdhouse: {level: 3, like: plant_stand, names: [birdhouse/birdhouses, bird house/bird houses, nest box/nest boxes, nesting box/nesting boxes], sources: [lvis]}
  fountain: {level: 3, like: plant_stand, names: [fountain/fountains, water feature/water features], sources: [common]}
  satellite_dish: {level: 3, like: plant_stand, names: [satellite dish/satellite dishes, dish antenna/dish antennas, tv aerial/tv aerials, antenna/antennas, aerial/aerials], sources: [lvis, ade20k]}
  christmas_tree: {level: 3, like: plant_stand, names: [christmas tree/christmas trees, xmas tree/xmas trees], sources: [lvis]}
  windbreak: {level: 3, like: plant_stand, names: [windbreak/windbreaks, bamboo screen/bamboo screens, reed screen/reed screens, privacy fence/privacy fences], sources: [common]}
  range_cooker: {level: 3, like: stove, names: [range cooker/range cookers, aga/agas, range stove/range stoves], sources: [common]}
  log_store: {level: 3, like: fireplace, names: [log store/log stores, log rack/log racks, firewood rack/firewood racks, log holder/log holders], sources: [common]}
  speaker_stand: {level: 3, like: tv_stand, names: [speaker stand/speaker stands], sources: [common]}
  towel_ladder: {level: 3, like: towel_rack, names: [towel ladder/towel ladders, blanket ladder/blanket ladders], sources: [common]}
  sauna: {level: 3, like: shower, names: [sauna/saunas, sauna cabin/sauna cabins, infrared sauna/infrared saunas], sources: [ade20k]}
  coat_cupboard: {level: 3, like: coat_rack, names: [coat cupboard/coat cupboards, coat closet/coat closets, cloak cupboard/cloak cupboards], sources: [common]}
  parcel_box: {level: 3, like: coat_rack, names: [parcel box/parcel boxes, package box/package boxes, parcel locker/parcel lockers, delivery box/delivery boxes], sources: [common]}
  door_knocker: {level: 3, like: door, names: [door knocker/door knockers, knocker/knockers], sources: [lvis]}
  peephole: {level: 3, like: door, names: [peephole/peepholes, spyhole/spyholes, door viewer/door viewers], sources: [common]}
  threshold: {level: 3, like: door, names: [threshold/thresholds, door sill/door sills, doorstep/doorsteps], sources: [common]}
  dutch_door: {level: 3, like: door, names: [dutch door/dutch doors, stable door/stable doors], sources: [common]}
  storm_door: {level: 3, like: door, names: [storm door/storm doors, storm window/storm windows], sources: [common]}
  fire_door: {level: 3, like: door, names: [fire door/fire doors], sources: [common]}
  dormer_window: {level: 3, like: window, names: [dormer window/dormer windows, dormer/dormers], sources: [common]}
  window_bars: {level: 3, like: window, names: [window bars, security grille/security grilles, window grille/window grilles, window guard/window guards], sources: [common]}
  fanlight: {level: 3, like: window, names: [fanlight/fanlights, transom window/transom windows, transom/transoms], sources: [ade20k]}
  serving_hatch: {level: 3, like: counter, names: [serving hatch/serving hatches, pass-through/pass-throughs], sources: [common]}
  spin_dryer: {level: 3, like: dryer, names: [spin dryer/spin dryers, spin drier/spin driers], sources: [common]}
  bandsaw: {level: 3, like: workbench, names: [band saw/band saws, bandsaw/bandsaws], sources: [common]}
  lathe: {level: 3, like: workbench, names: [lathe/lathes, wood lathe/wood lathes], sources: [common]}
  potters_wheel: {level: 3, like: workbench, names: [potter's wheel/potter's wheels, pottery wheel/pottery wheels], sources: [common]}
  loom: {level: 3, like: workbench, names: [loom/looms, weaving loom/weaving looms], sources: [common]}
  kiln: {level: 3, like: workbench, names: [kiln/kilns, pottery kiln/pottery kilns], sources: [common]}
  dress_form: {level: 3, like: clothes_rack, names: [dress form/dress forms, dressmaker's dummy/dressmaker's dummies, tailor's dummy/tailor's dummies, mannequin/mannequins], sources: [ade20k]}
  trouser_press: {level: 3, like: clothes_rack, names: [trouser press/trouser presses, pants press/pants presses], sources: [common]}
  vibration_plate: {level: 3, like: treadmill, names: [vibration plate/vibration plates, vibration machine/vibration machines], sources: [common]}
  wall_bars: {level: 3, like: weight_bench, names: [wall bars, stall bars, swedish ladder/swedish ladders], sources: [common]}
  shuffleboard_table: {level: 3, like: table, names: [shuffleboard table/shuffleboard tables, shuffleboard/shuffleboards], sources: [common]}
  ball_pit: {level: 3, like: toy_chest, names: [ball pit/ball pits, ball pool/ball pools], sources: [common]}
  sandpit: {level: 3, like: toy_chest, names: [sandpit/sandpits, sandbox/sandboxes, sand pit/sand pits], sources: [common]}
  paddling_pool: {level: 3, like: toy_chest, names: [paddling pool/paddling pools, kiddie pool/kiddie pools, wading pool/wading pools], sources: [common]}
  swing_set: {level: 3, like: toy_chest, names: [swing set/swing sets, swingset/swingsets], sources: [common]}
  seesaw: {level: 3, like: toy_chest, names: [seesaw/seesaws, see-saw/see-saws, teeter-totter/teeter-totters], sources: [common]}
  bouncy_castle: {level: 3, like: toy_chest, names: [bouncy castle/bouncy castles, bounce house/bounce houses], sources: [ade20k]}
  train_table: {level: 3, like: toy_chest, names: [train table/train tables, train set table/train set tables], sources: [common]}
  chicken_coop: {level: 3, like: plant_stand, names: [chicken coop/chicken coops, hen house/hen houses, henhouse/henhouses, coop/coops], sources: [ade20k]}
  deck_box: {level: 3, like: bench, names: [deck box/deck boxes, cushion box/cushion boxes, outdoor storage box/outdoor storage boxes], sources: [common]}
  potting_bench: {level: 3, like: plant_stand, names: [potting bench/potting benches, potting table/potting tables], sources: [common]}
  bistro_chair: {level: 3, like: chair, names: [bistro chair/bistro chairs, cafe chair/cafe chairs], sources: [common]}
  solar_panel: {level: 3, like: plant_stand, names: [solar panel/solar panels, solar array/solar arrays], sources: [lvis]}
  flagpole: {level: 3, like: plant_stand, names: [flagpole/flagpoles, flag pole/flag poles, flagstaff/flagstaffs], sources: [lvis, ade20k]}
  home_altar: {level: 3, like: side_table, names: [altar/altars, home altar/home altars, shrine/shrines, prayer table/prayer tables], sources: [ade20k]}
  gas_fire: {level: 3, like: fireplace, names: [gas fire/gas fires, electric fire/electric fires, electric fireplace/electric fireplaces, gas fireplace/gas fireplaces], sources: [common]}
  hammock_stand: {level: 3, like: bench, names: [hammock stand/hammock stands], sources: [common]}
  commode: {level: 3, like: toilet, names: [commode/commodes, commode chair/commode chairs], sources: [common]}
  # --- V4: small movable things people pick up and carry about
  coffee_grinder: {level: 4, like: coffee_maker, names: [coffee grinder/coffee grinders, coffee mill/coffee mills, grinder/grinders], sources: [common]}
  air_fryer: {level: 4, like: toaster, names: [air fryer/air fryers, airfryer/airfryers], sources: [common]}
  toaster_oven: {level: 4, like: toaster, names: [toaster oven/toaster ovens, mini oven/mini ovens, countertop oven/countertop ovens], sources: [scannet200, lvis]}
  food_processor: {level: 4, like: blender, names: [food processor/food processors], sources: [lvis]}
  stand_mixer: {level: 4, like: blender, names: [stand mixer/stand mixers, food mixer/food mixers], sources: [common]}
  hand_mixer: {level: 4, like: blender, names: [hand mixer/hand mixers, electric whisk/electric whisks, mixer/mixers], sources: [lvis]}
  hand_blender: {level: 4, like: blender, names: [hand blender/hand blenders, immersion blender/immersion blenders, stick blender/stick blenders], sources: [common]}
  juicer: {level: 4, like: blender, names: [juicer/juicers, juice extractor/juice extractors], sources: [common]}
  citrus_squeezer: {level: 4, like: cutting_board, names: [lemon squeezer/lemon squeezers, citrus press/citrus presses, citrus juicer/citrus juicers, reamer/reamers], sources: [lvis]}
  slow_cooker: {level: 4, like: pot, names: [slow cooker/slow cookers, crock pot/crock pots, crockpot/crockpots], sources: [lvis]}
  pressure_cooker: {level: 4, like: pot, names: [pressure cooker/pressure cookers, instant pot/instant pots, multicooker/multicookers], sources: [common]}
  rice_cooker: {level: 4, like: toaster, names: [rice cooker/rice cookers], sources: [objects365]}
  waffle_maker: {level: 4, like: toaster, names: [waffle maker/waffle makers, waffle iron/waffle irons], sources: [lvis]}
  hot_plate: {level: 4, like: toaster, names: [hot plate/hot plates, hotplate/hotplates, portable hob/portable hobs], sources: [lvis]}
  food_steamer: {level: 4, like: pot, names: [steamer/steamers, food steamer/food steamers, vegetable steamer/vegetable steamers, bamboo steamer/bamboo steamers], sources: [lvis]}
  water_filter_jug: {level: 4, like: kettle, names: [water filter jug/water filter jugs, filter jug/filter jugs, water filter pitcher/water filter pitchers], sources: [common]}
  wok: {level: 4, like: pan, names: [wok/woks], sources: [lvis]}
  griddle: {level: 4, like: pan, names: [griddle/griddles, griddle pan/griddle pans, grill pan/grill pans], sources: [lvis]}
  casserole_dish: {level: 4, like: pan, names: [casserole dish/casserole dishes, casserole/casseroles, baking dish/baking dishes, oven dish/oven dishes], sources: [lvis]}
  dutch_oven: {level: 4, like: pot, names: [dutch oven/dutch ovens, cast iron pot/cast iron pots], sources: [lvis]}
  baking_tray: {level: 4, like: pan, names: [baking tray/baking trays, baking sheet/baking sheets, cookie sheet/cookie sheets, oven tray/oven trays, sheet pan/sheet pans], sources: [common]}
  cake_tin: {level: 4, like: pan, names: [cake tin/cake tins, cake pan/cake pans], sources: [common]}
  mixing_bowl: {level: 4, like: bowl, names: [mixing bowl/mixing bowls], sources: [common]}
  fruit_bowl: {level: 4, like: bowl, names: [fruit bowl/fruit bowls], sources: [common]}
  colander: {level: 4, like: bowl, names: [colander/colanders], sources: [lvis]}
  sieve: {level: 4, like: bowl, names: [sieve/sieves, strainer/strainers, sifter/sifters], sources: [lvis]}
  measuring_cup: {level: 4, like: cup, names: [measuring cup/measuring cups, measuring jug/measuring jugs], sources: [lvis, objects365]}
  measuring_spoons: {level: 4, like: spoon, names: [measuring spoon/measuring spoons], sources: [common]}
  spatula: {level: 4, like: spoon, names: [spatula/spatulas, fish slice/fish slices, turner/turners], sources: [lvis]}
  ladle: {level: 4, like: spoon, names: [ladle/ladles, soup ladle/soup ladles], sources: [lvis]}
  whisk: {level: 4, like: spoon, names: [whisk/whisks, balloon whisk/balloon whisks, eggbeater/eggbeaters], sources: [lvis]}
  tongs: {level: 4, like: spoon, names: [tongs, pair of tongs/pairs of tongs], sources: [lvis, objects365]}
  wooden_spoon: {level: 4, like: spoon, names: [wooden spoon/wooden spoons, mixing spoon/mixing spoons], sources: [lvis]}
  chopsticks: {level: 4, like: fork, names: [chopstick/chopsticks, pair of chopsticks/pairs of chopsticks], sources: [lvis, objects365]}
  cutlery: {level: 4, like: fork, names: [cutlery, silverware, flatware], sources: [common]}
  rolling_pin: {level: 4, like: cutting_board, names: [rolling pin/rolling pins], sources: [lvis]}
  grater: {level: 4, like: cutting_board, names: [grater/graters, cheese grater/cheese graters], sources: [lvis]}
  peeler: {level: 4, like: knife, names: [peeler/peelers, vegetable peeler/vegetable peelers, potato peeler/potato peelers], sources: [lvis]}
  potato_masher: {level: 4, like: spoon, names: [potato masher/potato mashers, masher/mashers], sources: [lvis]}
  garlic_press: {level: 4, like: knife, names: [garlic press/garlic presses, garlic crusher/garlic crushers], sources: [common]}
  can_opener: {level: 4, like: knife, names: [can opener/can openers, tin opener/tin openers], sources: [lvis]}
  bottle_opener: {level: 4, like: knife, names: [bottle opener/bottle openers], sources: [lvis]}
  corkscrew: {level: 4, like: knife, names: [corkscrew/corkscrews, wine opener/wine openers], sources: [lvis]}
  nutcracker: {level: 4, like: knife, names: [nutcracker/nutcrackers], sources: [lvis]}
  funnel: {level: 4, like: spoon, names: [funnel/funnels], sources: [lvis]}
  ice_cube_tray: {level: 4, like: bowl, names: [ice cube tray/ice cube trays, ice tray/ice trays], sources: [common]}
  skewer: {level: 4, like: fork, names: [skewer/skewers, kebab skewer/kebab skewers], sources: [lvis]}
  cooking_utensil: {level: 4, like: spoon, names: [cooking utensil/cooking utensils, utensil/utensils], sources: [lvis]}
  knife_block: {level: 4, like: cutting_board, names: [knife block/knife blocks], sources: [common]}
  bread_knife: {level: 4, like: knife, names: [bread knife/bread knives], sources: [common]}
  butter_knife: {level: 4, like: knife, names: [butter knife/butter knives], sources: [common]}
  steak_knife: {level: 4, like: knife, names: [steak knife/steak knives], sources: [lvis]}
  egg_timer: {level: 4, like: alarm_clock, names: [timer/timers, egg timer/egg timers, cooking timer/cooking timers], sources: [lvis]}
  food_scale: {level: 4, like: scale, names: [food scale/food scales], sources: [common]}
  oven_mitt: {level: 4, like: towel, names: [oven mitt/oven mitts, oven glove/oven gloves], sources: [common]}
  pot_holder: {level: 4, like: towel, names: [pot holder/pot holders, potholder/potholders], sources: [lvis]}
  trivet: {level: 4, like: plate, names: [trivet/trivets, pot stand/pot stands], sources: [common]}
  apron: {level: 4, like: towel, names: [apron/aprons, pinafore/pinafores], sources: [lvis]}
  tea_towel: {level: 4, like: towel, names: [tea towel/tea towels, dish towel/dish towels, dishtowel/dishtowels], sources: [lvis]}
  dishcloth: {level: 4, like: towel, names: [dishcloth/dishcloths, dish cloth/dish cloths, dishrag/dishrags], sources: [lvis]}
  saucer: {level: 4, like: plate, names: [saucer/saucers], sources: [lvis]}
  platter: {level: 4, like: plate, names: [platter/platters, serving platter/serving platters], sources: [lvis]}
  serving_dish: {level: 4, like: plate, names: [serving dish/serving dishes, serving bowl/serving bowls], sources: [lvis]}
  paper_plate: {level: 4, like: plate, names: [paper plate/paper plates, disposable plate/disposable plates], sources: [lvis]}
  gravy_boat: {level: 4, like: jar, names: [gravy boat/gravy boats, sauce boat/sauce boats], sources: [lvis]}
  tray: {level: 4, like: plate, names: [tray/trays, serving tray/serving trays, tea tray/tea trays], sources: [scannet200, lvis, ade20k]}
  placemat: {level: 4, like: plate, names: [placemat/placemats, place mat/place mats, table mat/table mats], sources: [lvis]}
  coaster: {level: 4, like: cup, names: [coaster/coasters, drinks coaster/drinks coasters], sources: [lvis]}
  tablecloth: {level: 4, like: blanket, names: [tablecloth/tablecloths, table cloth/table cloths], sources: [lvis]}
  napkin: {level: 4, like: plate, names: [napkin/napkins, serviette/serviettes, paper napkin/paper napkins], sources: [lvis, objects365]}
  salt_shaker: {level: 4, like: jar, names: [salt shaker/salt shakers, salt cellar/salt cellars, salt pot/salt pots], sources: [lvis]}
  pepper_shaker: {level: 4, like: jar, names: [pepper shaker/pepper shakers, pepper pot/pepper pots], sources: [common]}
  pepper_mill: {level: 4, like: jar, names: [pepper mill/pepper mills, pepper grinder/pepper grinders, salt grinder/salt grinders], sources: [lvis]}
  sugar_bowl: {level: 4, like: bowl, names: [sugar bowl/sugar bowls], sources: [lvis]}
  creamer: {level: 4, like: jar, names: [creamer/creamers, milk jug/milk jugs, cream jug/cream jugs, cream pitcher/cream pitchers], sources: [lvis]}
  jug: {level: 4, like: tumbler, names: [jug/jugs, pitcher/pitchers, water jug/water jugs], sources: [scannet200, lvis, objects365]}
  carafe: {level: 4, like: wine_glass, names: [carafe/carafes, decanter/decanters], sources: [common]}
  teapot: {level: 4, like: kettle, names: [teapot/teapots, tea pot/tea pots], sources: [lvis, objects365]}
  coffee_pot: {level: 4, like: coffee_maker, names: [coffee pot/coffee pots, coffeepot/coffeepots], sources: [scannet200, lvis]}
  french_press: {level: 4, like: coffee_maker, names: [french press/french presses, cafetiere/cafetieres, coffee plunger/coffee plungers, coffee press/coffee presses], sources: [common]}
  thermos: {level: 4, like: water_bottle, names: [thermos/thermoses, flask/flasks, vacuum flask/vacuum flasks, thermos flask/thermos flasks], sources: [lvis, objects365]}
  travel_mug: {level: 4, like: cup, names: [travel mug/travel mugs, travel cup/travel cups, reusable cup/reusable cups, keep cup/keep cups], sources: [common]}
  paper_cup: {level: 4, like: cup, names: [paper cup/paper cups, disposable cup/disposable cups, plastic cup/plastic cups], sources: [lvis]}
  shot_glass: {level: 4, like: tumbler, names: [shot glass/shot glasses], sources: [lvis]}
  champagne_flute: {level: 4, like: wine_glass, names: [champagne flute/champagne flutes, champagne glass/champagne glasses, flute glass/flute glasses], sources: [lvis]}
  goblet: {level: 4, like: wine_glass, names: [goblet/goblets, chalice/chalices], sources: [lvis]}
  ice_bucket: {level: 4, like: bucket, names: [ice bucket/ice buckets, wine bucket/wine buckets, champagne bucket/champagne buckets], sources: [lvis]}
  drinking_straw: {level: 4, like: cup, names: [drinking straw/drinking straws, reusable straw/reusable straws], sources: [lvis]}
  toothpick: {level: 4, like: spoon, names: [toothpick/toothpicks, cocktail stick/cocktail sticks], sources: [lvis]}
  bread_bin: {level: 4, like: cutting_board, names: [bread bin/bread bins, bread box/bread boxes, breadbin/breadbins], sources: [lvis]}
  canister: {level: 4, like: jar, names: [canister/canisters, storage canister/storage canisters], sources: [lvis]}
  cookie_jar: {level: 4, like: jar, names: [cookie jar/cookie jars, biscuit tin/biscuit tins, biscuit jar/biscuit jars], sources: [lvis]}
  spice_jar: {level: 4, like: jar, names: [spice jar/spice jars, jar of spices/jars of spices, spices], sources: [common]}
  food_container: {level: 4, like: box, names: [food container/food containers, tupperware, plastic container/plastic containers], sources: [scannet200]}
  lunch_box: {level: 4, like: box, names: [lunch box/lunch boxes, lunchbox/lunchboxes, bento box/bento boxes], sources: [common]}
  cling_film: {level: 4, like: box, names: [cling film, plastic wrap, cling wrap, saran wrap, roll of cling film/rolls of cling film], sources: [common]}
  tin_foil: {level: 4, like: box, names: [tin foil, aluminium foil, aluminum foil, roll of foil/rolls of foil], sources: [lvis]}
  freezer_bag: {level: 4, like: bag, names: [freezer bag/freezer bags, ziploc bag/ziploc bags, zip-lock bag/zip-lock bags, sandwich bag/sandwich bags], sources: [common]}
  dish_rack: {level: 4, like: cutting_board, names: [dish rack/dish racks, dish drainer/dish drainers], sources: [scannet200]}
  paper_towel: {level: 4, like: tissue_box, names: [paper towel/paper towels, paper towel roll/paper towel rolls, roll of paper towels/rolls of paper towels], sources: [scannet200, lvis, objects365]}
  pear: {level: 4, like: apple, names: [pear/pears], sources: [lvis, objects365]}
  peach: {level: 4, like: apple, names: [peach/peaches], sources: [lvis, objects365]}
  plum: {level: 4, like: apple, names: [plum/plums], sources: [objects365]}
  apricot: {level: 4, like: apple, names: [apricot/apricots], sources: [lvis]}
  lemon: {level: 4, like: orange, names: [lemon/lemons], sources: [lvis, objects365]}
  lime: {level: 4, like: orange, names: [lime/limes], sources: [lvis]}
  grapefruit: {level: 4, like: orange, names: [grapefruit/grapefruits], sources: [objects365]}
  mandarin: {level: 4, like: orange, names: [mandarin/mandarins, tangerine/tangerines, clementine/clementines, satsuma/satsumas], sources: [lvis, objects365]}
  grapes: {level: 4, like: banana, names: [grape/grapes, bunch of grapes/bunches of grapes], sources: [lvis, objects365]}
  mango: {level: 4, like: apple, names: [mango/mangoes], sources: [objects365]}
  pineapple: {level: 4, like: banana, names: [pineapple/pineapples], sources: [lvis, objects365]}
  watermelon: {level: 4, like: banana, names: [watermelon/watermelons], sources: [lvis, objects365]}
  melon: {level: 4, like: banana, names: [melon/melons, cantaloupe/cantaloupes, honeydew melon/honeydew melons], sources: [lvis, objects365]}
  kiwi: {level: 4, like: apple, names: [kiwi/kiwis, kiwi fruit/kiwi fruits, kiwifruit/kiwifruits], sources: [lvis, objects365]}
  avocado: {level: 4, like: apple, names: [avocado/avocados], sources: [lvis, objects365]}
  cherries: {level: 4, like: apple, names: [cherry/cherries, punnet of cherries/punnets of cherries], sources: [lvis, objects365]}
  strawberries: {level: 4, like: apple, names: [strawberry/strawberries, punnet of strawberries/punnets of strawberries], sources: [lvis, objects365]}
  blueberries: {level: 4, like: apple, names: [blueberry/blueberries, punnet of blueberries/punnets of blueberries], sources: [lvis]}
  raspberries: {level: 4, like: apple, names: [raspberry/raspberries], sources: [lvis]}
  blackberries: {level: 4, like: apple, names: [blackberry/blackberries], sources: [lvis]}
  coconut: {level: 4, like: apple, names: [coconut/coconuts], sources: [lvis, objects365]}
  pomegranate: {level: 4, like: apple, names: [pomegranate/pomegranates], sources: [objects365]}
  papaya: {level: 4, like: apple, names: [papaya/papayas], sources: [lvis, objects365]}
  fig: {level: 4, like: apple, names: [fig/figs], sources: [lvis]}
  dates: {level: 4, like: apple, names: [date/dates, box of dates/boxes of dates], sources: [lvis, objects365]}
  tomato: {level: 4, like: apple, names: [tomato/tomatoes], sources: [lvis, objects365]}
  potato: {level: 4, like: apple, names: [potato/potatoes, bag of potatoes/bags of potatoes], sources: [lvis, objects365]}
  sweet_potato: {level: 4, like: apple, names: [sweet potato/sweet potatoes, yam/yams], sources: [lvis]}
  carrot: {level: 4, like: apple, names: [carrot/carrots, bag of carrots/bags of carrots], sources: [lvis, objects365, coco]}
  onion: {level: 4, like: apple, names: [onion/onions, red onion/red onions], sources: [lvis, objects365]}
  garlic: {level: 4, like: apple, names: [bulb of garlic/bulbs of garlic, garlic bulb/garlic bulbs, clove of garlic/cloves of garlic, garlic], sources: [lvis, objects365]}
  ginger: {level: 4, like: apple, names: [ginger root/ginger roots, ginger], sources: [lvis]}
  cucumber: {level: 4, like: apple, names: [cucumber/cucumbers], sources: [lvis, objects365]}
  lettuce: {level: 4, like: apple, names: [lettuce/lettuces, head of lettuce/heads of lettuce], sources: [lvis, objects365]}
  cabbage: {level: 4, like: apple, names: [cabbage/cabbages, red cabbage/red cabbages], sources: [objects365]}
  broccoli: {level: 4, like: apple, names: [broccoli, head of broccoli/heads of broccoli], sources: [lvis, objects365, coco]}
  cauliflower: {level: 4, like: apple, names: [cauliflower/cauliflowers], sources: [lvis]}
  bell_pepper: {level: 4, like: apple, names: [bell pepper/bell peppers, capsicum/capsicums, sweet pepper/sweet peppers], sources: [lvis, objects365]}
  chili_pepper: {level: 4, like: apple, names: [chili pepper/chili peppers, chilli pepper/chilli peppers, chili/chilies, chilli/chillies], sources: [lvis]}
  eggplant: {level: 4, like: apple, names: [eggplant/eggplants, aubergine/aubergines], sources: [lvis, objects365]}
  zucchini: {level: 4, like: apple, names: [zucchini/zucchinis, courgette/courgettes], sources: [lvis]}
  pumpkin: {level: 4, like: apple, names: [pumpkin/pumpkins], sources: [lvis, objects365]}
  corn_on_the_cob: {level: 4, like: apple, names: [corn on the cob/corns on the cob, ear of corn/ears of corn, sweetcorn], sources: [lvis, objects365]}
  mushroom: {level: 4, like: apple, names: [mushroom/mushrooms, punnet of mushrooms/punnets of mushrooms], sources: [lvis, objects365]}
  celery: {level: 4, like: apple, names: [celery, stick of celery/sticks of celery], sources: [lvis]}
  asparagus: {level: 4, like: apple, names: [asparagus, bunch of asparagus/bunches of asparagus], sources: [lvis, objects365]}
  radish: {level: 4, like: apple, names: [radish/radishes], sources: [lvis, objects365]}
  green_beans: {level: 4, like: apple, names: [green beans, runner beans], sources: [lvis, objects365]}
  spring_onion: {level: 4, like: apple, names: [spring onion/spring onions, green onion/green onions, scallion/scallions], sources: [lvis, objects365]}
  artichoke: {level: 4, like: apple, names: [artichoke/artichokes], sources: [lvis]}
  turnip: {level: 4, like: apple, names: [turnip/turnips], sources: [lvis]}
  brussels_sprouts: {level: 4, like: apple, names: [brussels sprout/brussels sprouts], sources: [lvis]}
  egg: {level: 4, like: apple, names: [egg/eggs], sources: [lvis, objects365]}
  egg_carton: {level: 4, like: box, names: [egg carton/egg cartons, carton of eggs/cartons of eggs, egg box/egg boxes], sources: [common]}
  milk: {level: 4, like: bottle, names: [milk, milk carton/milk cartons, carton of milk/cartons of milk, bottle of milk/bottles of milk], sources: [lvis]}
  cheese: {level: 4, like: bread, names: [cheese, block of cheese/blocks of cheese, wedge of cheese/wedges of cheese], sources: [objects365]}
  butter: {level: 4, like: bread, names: [butter, block of butter/blocks of butter, tub of butter/tubs of butter, stick of butter/sticks of butter], sources: [lvis]}
  yogurt: {level: 4, like: jar, names: [yogurt, yoghurt, pot of yogurt/pots of yogurt, yogurt pot/yogurt pots], sources: [lvis]}
  bread_roll: {level: 4, like: bread, names: [bread roll/bread rolls, bun/buns, dinner roll/dinner rolls], sources: [lvis, objects365]}
  baguette: {level: 4, like: bread, names: [baguette/baguettes, french stick/french sticks, french bread], sources: [lvis]}
  croissant: {level: 4, like: bread, names: [croissant/croissants], sources: [lvis]}
  bagel: {level: 4, like: bread, names: [bagel/bagels], sources: [lvis]}
  muffin: {level: 4, like: bread, names: [muffin/muffins], sources: [lvis]}
  cupcake: {level: 4, like: bread, names: [cupcake/cupcakes, fairy cake/fairy cakes], sources: [lvis]}
  doughnut: {level: 4, like: bread, names: [doughnut/doughnuts, donut/donuts], sources: [lvis, objects365, coco]}
  cake: {level: 4, like: bread, names: [cake/cakes, birthday cake/birthday cakes], sources: [lvis, objects365, coco]}
  pie: {level: 4, like: bread, names: [pie/pies], sources: [lvis, objects365]}
  pancake: {level: 4, like: bread, names: [pancake/pancakes], sources: [lvis]}
  waffle: {level: 4, like: bread, names: [waffle/waffles], sources: [lvis]}
  toast: {level: 4, like: bread, names: [toast, slice of toast/slices of toast, piece of toast/pieces of toast], sources: [lvis]}
  tortilla: {level: 4, like: bread, names: [tortilla/tortillas], sources: [lvis]}
  pretzel: {level: 4, like: bread, names: [pretzel/pretzels], sources: [lvis]}
  brownie: {level: 4, like: bread, names: [brownie/brownies], sources: [lvis]}
  cookie: {level: 4, like: jar, names: [cookie/cookies, biscuit/biscuits], sources: [lvis, objects365]}
  cracker: {level: 4, like: jar, names: [cracker/crackers, box of crackers/boxes of crackers], sources: [lvis]}
  pizza: {level: 4, like: bread, names: [pizza/pizzas], sources: [lvis, objects365, coco]}
  pizza_box: {level: 4, like: box, names: [pizza box/pizza boxes], sources: [common]}
  sandwich: {level: 4, like: bread, names: [sandwich/sandwiches, sarnie/sarnies], sources: [lvis, objects365, coco]}
  burger: {level: 4, like: bread, names: [burger/burgers, hamburger/hamburgers, cheeseburger/cheeseburgers], sources: [lvis, objects365]}
  hot_dog: {level: 4, like: bread, names: [hot dog/hot dogs], sources: [objects365, coco]}
  french_fries: {level: 4, like: bread, names: [french fries, fries], sources: [objects365]}
  sushi: {level: 4, like: plate, names: [sushi, tray of sushi/trays of sushi], sources: [lvis, objects365]}
  salad: {level: 4, like: bowl, names: [salad/salads], sources: [lvis]}
  noodles: {level: 4, like: bowl, names: [noodles, instant noodles, pot noodle/pot noodles, cup noodles], sources: [objects365]}
  pasta: {level: 4, like: jar, names: [pasta, packet of pasta/packets of pasta, spaghetti], sources: [objects365]}
  rice: {level: 4, like: jar, names: [rice, bag of rice/bags of rice], sources: [objects365]}
  cereal: {level: 4, like: box, names: [cereal, box of cereal/boxes of cereal, cereal box/cereal boxes], sources: [common]}
  flour: {level: 4, like: jar, names: [flour, bag of flour/bags of flour], sources: [common]}
  sugar: {level: 4, like: jar, names: [sugar, bag of sugar/bags of sugar], sources: [common]}
  sausage: {level: 4, like: apple, names: [sausage/sausages], sources: [lvis, objects365]}
  steak: {level: 4, like: apple, names: [steak/steaks], sources: [lvis, objects365]}
  ham: {level: 4, like: apple, names: [ham, slice of ham/slices of ham], sources: [lvis]}
  salami: {level: 4, like: apple, names: [salami/salamis], sources: [lvis]}
  baby_food: {level: 4, like: jar, names: [baby food/baby foods, jar of baby food/jars of baby food], sources: [common]}
  jam: {level: 4, like: jar, names: [jam, jar of jam/jars of jam, marmalade], sources: [lvis]}
  honey_jar: {level: 4, like: jar, names: [honey jar/honey jars, jar of honey/jars of honey], sources: [lvis]}
  peanut_butter: {level: 4, like: jar, names: [peanut butter, jar of peanut butter/jars of peanut butter], sources: [lvis]}
  ketchup: {level: 4, like: bottle, names: [ketchup, catsup, bottle of ketchup/bottles of ketchup, tomato ketchup/tomato ketchups], sources: [common]}
  olive_oil: {level: 4, like: bottle, names: [olive oil, bottle of olive oil/bottles of olive oil, cooking oil/cooking oils, vegetable oil/vegetable oils], sources: [lvis]}
  vinegar: {level: 4, like: bottle, names: [vinegar, bottle of vinegar/bottles of vinegar], sources: [lvis]}
  hot_sauce: {level: 4, like: bottle, names: [hot sauce/hot sauces, tabasco, sriracha], sources: [lvis]}
  pickles: {level: 4, like: jar, names: [pickle/pickles, jar of pickles/jars of pickles, gherkin/gherkins], sources: [lvis]}
  tea_bag: {level: 4, like: jar, names: [tea bag/tea bags, teabag/teabags, box of tea/boxes of tea], sources: [lvis]}
  coffee_beans: {level: 4, like: jar, names: [coffee beans, bag of coffee/bags of coffee, coffee bag/coffee bags], sources: [common]}
  coffee_pod: {level: 4, like: box, names: [coffee pod/coffee pods, coffee capsule/coffee capsules, nespresso pod/nespresso pods, k-cup/k-cups], sources: [common]}
  chocolate_bar: {level: 4, like: jar, names: [chocolate bar/chocolate bars, bar of chocolate/bars of chocolate, candy bar/candy bars], sources: [lvis]}
  candy: {level: 4, like: jar, names: [candy, sweets, bag of sweets/bags of sweets, bag of candy/bags of candy], sources: [objects365]}
  lollipop: {level: 4, like: jar, names: [lollipop/lollipops], sources: [lvis]}
  chewing_gum: {level: 4, like: jar, names: [chewing gum, bubble gum, pack of gum/packs of gum], sources: [lvis]}
  mints: {level: 4, like: jar, names: [breath mint/breath mints, tin of mints/tins of mints], sources: [lvis]}
  crisps: {level: 4, like: jar, names: [crisps, potato chips, packet of crisps/packets of crisps, bag of chips/bags of chips], sources: [lvis, objects365]}
  popcorn: {level: 4, like: bowl, names: [popcorn, bag of popcorn/bags of popcorn, bowl of popcorn/bowls of popcorn], sources: [common]}
  ice_cream: {level: 4, like: jar, names: [ice cream, tub of ice cream/tubs of ice cream, ice cream cone/ice cream cones], sources: [lvis, objects365]}
  ice_lolly: {level: 4, like: jar, names: [ice lolly/ice lollies, popsicle/popsicles, ice pop/ice pops], sources: [lvis]}
  candy_cane: {level: 4, like: jar, names: [candy cane/candy canes], sources: [lvis]}
  soda_can: {level: 4, like: can, names: [soda can/soda cans, can of soda/cans of soda, fizzy drink/fizzy drinks, soft drink/soft drinks, soda], sources: [lvis]}
  juice: {level: 4, like: bottle, names: [juice, fruit juice, orange juice, carton of juice/cartons of juice, bottle of juice/bottles of juice], sources: [lvis]}
  juice_box: {level: 4, like: box, names: [juice box/juice boxes, juice carton/juice cartons], sources: [common]}
  lemonade: {level: 4, like: bottle, names: [lemonade, bottle of lemonade/bottles of lemonade], sources: [lvis]}
  beer: {level: 4, like: bottle, names: [beer/beers, beer bottle/beer bottles, beer can/beer cans, bottle of beer/bottles of beer, can of beer/cans of beer], sources: [lvis]}
  wine_bottle: {level: 4, like: bottle, names: [wine bottle/wine bottles, bottle of wine/bottles of wine], sources: [lvis]}
  liquor_bottle: {level: 4, like: bottle, names: [liquor bottle/liquor bottles, bottle of whisky/bottles of whisky, bottle of whiskey/bottles of whiskey, bottle of vodka/bottles of vodka, bottle of gin/bottles of gin], sources: [lvis]}
  smoothie: {level: 4, like: cup, names: [smoothie/smoothies], sources: [lvis]}
  milkshake: {level: 4, like: cup, names: [milkshake/milkshakes], sources: [lvis]}
  case_of_water: {level: 4, like: box, names: [case of water bottles/cases of water bottles, pack of water bottles/packs of water bottles], sources: [scannet200]}
  conditioner: {level: 4, like: shampoo, names: [conditioner/conditioners, hair conditioner/hair conditioners], sources: [common]}
  shower_gel: {level: 4, like: shampoo, names: [shower gel/shower gels, body wash/body washes], sources: [objects365]}
  soap_dispenser: {level: 4, like: soap, names: [soap dispenser/soap dispensers, soap pump/soap pumps], sources: [scannet200, objects365]}
  soap_dish: {level: 4, like: soap, names: [soap dish/soap dishes, soap holder/soap holders], sources: [scannet200]}
  toothbrush_holder: {level: 4, like: toothbrush, names: [toothbrush holder/toothbrush holders, toothbrush cup/toothbrush cups, toothbrush mug/toothbrush mugs], sources: [common]}
  dental_floss: {level: 4, like: toothpaste, names: [dental floss, floss], sources: [lvis]}
  mouthwash: {level: 4, like: shampoo, names: [mouthwash, bottle of mouthwash/bottles of mouthwash, mouth rinse/mouth rinses], sources: [lvis]}
  deodorant: {level: 4, like: shampoo, names: [deodorant/deodorants, antiperspirant/antiperspirants, roll-on/roll-ons], sources: [common]}
  perfume: {level: 4, like: shampoo, names: [perfume/perfumes, cologne/colognes, fragrance/fragrances, bottle of perfume/bottles of perfume], sources: [lvis]}
  body_lotion: {level: 4, like: shampoo, names: [body lotion/body lotions, lotion/lotions, moisturiser/moisturisers, moisturizer/moisturizers], sources: [lvis]}
  hand_cream: {level: 4, like: shampoo, names: [hand cream/hand creams, tube of hand cream/tubes of hand cream], sources: [common]}
  sunscreen: {level: 4, like: shampoo, names: [sunscreen, sun cream, suncream, sunblock, bottle of sunscreen/bottles of sunscreen], sources: [lvis]}
  face_wash: {level: 4, like: shampoo, names: [face wash/face washes, facial cleanser/facial cleansers, cleanser/cleansers], sources: [objects365]}
  hairspray: {level: 4, like: shampoo, names: [hairspray/hairsprays, hair spray/hair sprays, can of hairspray/cans of hairspray], sources: [lvis]}
  shaving_cream: {level: 4, like: shampoo, names: [shaving cream/shaving creams, shaving foam/shaving foams, shaving gel/shaving gels], sources: [lvis]}
  razor: {level: 4, like: toothbrush, names: [razor/razors, disposable razor/disposable razors, safety razor/safety razors], sources: [lvis]}
  electric_shaver: {level: 4, like: toothbrush, names: [electric shaver/electric shavers, electric razor/electric razors, shaver/shavers], sources: [lvis]}
  hair_straightener: {level: 4, like: hair_dryer, names: [hair straightener/hair straighteners, straighteners, flat iron/flat irons, hair iron/hair irons], sources: [common]}
  curling_iron: {level: 4, like: hair_dryer, names: [curling iron/curling irons, curling tongs, curling wand/curling wands], sources: [lvis]}
  hair_curlers: {level: 4, like: hairbrush, names: [hair curler/hair curlers, hair roller/hair rollers], sources: [lvis]}
  hair_tie: {level: 4, like: hairbrush, names: [hair tie/hair ties, hair elastic/hair elastics, scrunchie/scrunchies], sources: [common]}
  hair_clip: {level: 4, like: hairbrush, names: [hair clip/hair clips, hair slide/hair slides, barrette/barrettes, claw clip/claw clips], sources: [lvis]}
  bobby_pin: {level: 4, like: hairbrush, names: [bobby pin/bobby pins, hairpin/hairpins, hair grip/hair grips, kirby grip/kirby grips], sources: [lvis]}
  headband: {level: 4, like: hairbrush, names: [headband/headbands, alice band/alice bands], sources: [lvis]}
  shower_cap: {level: 4, like: shampoo, names: [shower cap/shower caps], sources: [lvis]}
  bath_sponge: {level: 4, like: soap, names: [bath sponge/bath sponges, loofah/loofahs, shower puff/shower puffs, bath puff/bath puffs, body scrubber/body scrubbers], sources: [common]}
  washcloth: {level: 4, like: towel, names: [washcloth/washcloths, face cloth/face cloths, facecloth/facecloths, flannel/flannels], sources: [lvis]}
  toilet_brush: {level: 4, like: toilet_paper, names: [toilet brush/toilet brushes], sources: [common]}
  plunger: {level: 4, like: toilet_paper, names: [plunger/plungers, toilet plunger/toilet plungers], sources: [scannet200]}
  air_freshener: {level: 4, like: detergent, names: [air freshener/air fresheners, room spray/room sprays, freshener/fresheners], sources: [lvis]}
  toiletry_bag: {level: 4, like: bag, names: [toiletry bag/toiletry bags, wash bag/wash bags, washbag/washbags, sponge bag/sponge bags, dopp kit/dopp kits], sources: [common]}
  makeup_bag: {level: 4, like: bag, names: [makeup bag/makeup bags, cosmetic bag/cosmetic bags, cosmetics bag/cosmetics bags], sources: [common]}
  makeup: {level: 4, like: hairbrush, names: [makeup, make-up, cosmetics], sources: [objects365]}
  lipstick: {level: 4, like: hairbrush, names: [lipstick/lipsticks, lip gloss/lip glosses], sources: [lvis, objects365]}
  lip_balm: {level: 4, like: hairbrush, names: [lip balm/lip balms, chapstick/chapsticks, lip salve/lip salves], sources: [lvis]}
  eyeliner: {level: 4, like: hairbrush, names: [eyeliner/eyeliners, eyeliner pencil/eyeliner pencils, eye pencil/eye pencils], sources: [objects365]}
  hand_mirror: {level: 4, like: hairbrush, names: [hand mirror/hand mirrors, makeup mirror/makeup mirrors, cosmetics mirror/cosmetics mirrors], sources: [lvis, objects365]}
  makeup_brush: {level: 4, like: hairbrush, names: [makeup brush/makeup brushes, blusher brush/blusher brushes], sources: [objects365]}
  nail_polish: {level: 4, like: hairbrush, names: [nail polish/nail polishes, nail varnish/nail varnishes, bottle of nail polish/bottles of nail polish], sources: [common]}
  nail_file: {level: 4, like: hairbrush, names: [nail file/nail files, emery board/emery boards, nailfile/nailfiles], sources: [lvis]}
  nail_clippers: {level: 4, like: hairbrush, names: [nail clippers, nail scissors], sources: [common]}
  tweezers: {level: 4, like: hairbrush, names: [tweezers, pair of tweezers/pairs of tweezers], sources: [common]}
  cotton_buds: {level: 4, like: tissue_box, names: [cotton bud/cotton buds, cotton swab/cotton swabs, q-tip/q-tips], sources: [common]}
  wet_wipes: {level: 4, like: tissue_box, names: [wet wipes, baby wipes, packet of wipes/packets of wipes, wipes], sources: [common]}
  hand_sanitizer: {level: 4, like: soap, names: [hand sanitizer/hand sanitizers, hand sanitiser/hand sanitisers, hand gel/hand gels, alcohol gel], sources: [common]}
  tampons: {level: 4, like: tissue_box, names: [tampon/tampons, box of tampons/boxes of tampons], sources: [common]}
  sanitary_pads: {level: 4, like: tissue_box, names: [sanitary pad/sanitary pads, sanitary towel/sanitary towels, panty liner/panty liners], sources: [common]}
  pills: {level: 4, like: medicine_bottle, names: [pill/pills], sources: [lvis]}
  pill_organizer: {level: 4, like: medicine_bottle, names: [pill organizer/pill organizers, pill organiser/pill organisers, pill box/pill boxes, pillbox/pillboxes, dosette box/dosette boxes], sources: [common]}
  cough_syrup: {level: 4, like: medicine_bottle, names: [cough syrup/cough syrups, cough medicine/cough medicines, bottle of cough syrup/bottles of cough syrup], sources: [common]}
  vitamins: {level: 4, like: medicine_bottle, names: [vitamin/vitamins, vitamin bottle/vitamin bottles, jar of vitamins/jars of vitamins], sources: [common]}
  painkillers: {level: 4, like: medicine_bottle, names: [painkiller/painkillers, paracetamol, ibuprofen, aspirin/aspirins], sources: [common]}
  eye_drops: {level: 4, like: medicine_bottle, names: [eye drops, bottle of eye drops/bottles of eye drops, eyedrops], sources: [common]}
  inhaler: {level: 4, like: medicine_bottle, names: [inhaler/inhalers, asthma inhaler/asthma inhalers], sources: [lvis]}
  first_aid_kit: {level: 4, like: toolbox, names: [first aid kit/first aid kits, first-aid kit/first-aid kits, medical kit/medical kits], sources: [lvis]}
  plaster: {level: 4, like: medicine_bottle, names: [band-aid/band-aids, bandaid/bandaids, sticking plaster/sticking plasters, box of plasters/boxes of plasters], sources: [lvis]}
  bandage: {level: 4, like: medicine_bottle, names: [bandage/bandages, roll of bandage/rolls of bandage, gauze/gauzes], sources: [lvis]}
  ice_pack: {level: 4, like: medicine_bottle, names: [ice pack/ice packs, cold pack/cold packs], sources: [lvis]}
  hot_water_bottle: {level: 4, like: pillow, names: [hot water bottle/hot water bottles], sources: [common]}
  thermometer: {level: 4, like: medicine_bottle, names: [thermometer/thermometers, digital thermometer/digital thermometers], sources: [lvis]}
  syringe: {level: 4, like: medicine_bottle, names: [syringe/syringes], sources: [lvis]}
  hearing_aid: {level: 4, like: glasses, names: [hearing aid/hearing aids], sources: [lvis]}
  glasses_case: {level: 4, like: glasses, names: [glasses case/glasses cases, spectacle case/spectacle cases, eyeglass case/eyeglass cases], sources: [common]}
  sunglasses: {level: 4, like: glasses, names: [sunglasses, shades, pair of sunglasses/pairs of sunglasses], sources: [lvis]}
  walking_stick: {level: 4, like: umbrella, names: [walking stick/walking sticks, cane/canes], sources: [lvis, objects365]}
  night_light: {level: 4, like: desk_lamp, names: [night light/night lights, nightlight/nightlights, plug-in light/plug-in lights], sources: [ade20k]}
  duvet_cover: {level: 4, like: blanket, names: [duvet cover/duvet covers, quilt cover/quilt covers], sources: [common]}
  walking_frame: {level: 4, like: umbrella, names: [walking frame/walking frames, zimmer frame/zimmer frames, walker/walkers], sources: [common]}
  crutch: {level: 4, like: umbrella, names: [crutch/crutches], sources: [lvis]}
  face_mask: {level: 4, like: medicine_bottle, names: [face mask/face masks, surgical mask/surgical masks, mask/masks], sources: [lvis, objects365]}
  dentures: {level: 4, like: toothbrush, names: [denture/dentures, false teeth], sources: [common]}
  earplugs: {level: 4, like: headphones, names: [earplug/earplugs, ear plug/ear plugs], sources: [lvis]}
  sleep_mask: {level: 4, like: glasses, names: [sleep mask/sleep masks, eye mask/eye masks, eyeshade/eyeshades], sources: [lvis]}
  bedpan: {level: 4, like: toilet_paper, names: [bedpan/bedpans, urinal bottle/urinal bottles], sources: [lvis]}
  nappy: {level: 4, like: toilet_paper, names: [nappy/nappies, diaper/diapers, pack of nappies/packs of nappies, pack of diapers/packs of diapers], sources: [lvis]}
  nappy_bag: {level: 4, like: bag, names: [nappy bag/nappy bags, diaper bag/diaper bags, changing bag/changing bags], sources: [common]}
  baby_bottle: {level: 4, like: water_bottle, names: [baby bottle/baby bottles, feeding bottle/feeding bottles], sources: [common]}
  dummy: {level: 4, like: toothbrush, names: [dummy/dummies, pacifier/pacifiers, soother/soothers, binky/binkies], sources: [lvis]}
  bib: {level: 4, like: towel, names: [bib/bibs], sources: [lvis]}
  rattle: {level: 4, like: toy, names: [rattle/rattles, baby rattle/baby rattles], sources: [common]}
  teether: {level: 4, like: toy, names: [teether/teethers, teething ring/teething rings, teething toy/teething toys], sources: [common]}
  sippy_cup: {level: 4, like: cup, names: [sippy cup/sippy cups, beaker/beakers, toddler cup/toddler cups], sources: [common]}
  baby_formula: {level: 4, like: jar, names: [baby formula, formula milk, tin of formula/tins of formula], sources: [common]}
  baby_carrier: {level: 4, like: backpack, names: [baby carrier/baby carriers, baby sling/baby slings, papoose/papooses], sources: [common]}
  car_seat: {level: 4, like: backpack, names: [car seat/car seats, baby car seat/baby car seats, infant carrier/infant carriers], sources: [common]}
  baby_monitor: {level: 4, like: speaker, names: [baby monitor/baby monitors], sources: [common]}
  potty: {level: 4, like: toilet_paper, names: [potty/potties, training potty/training potties], sources: [common]}
  onesie: {level: 4, like: clothes, names: [onesie/onesies, babygrow/babygrows, baby grow/baby grows, sleepsuit/sleepsuits, romper/rompers], sources: [common]}
  dress: {level: 4, like: clothes, names: [dress/dresses, sundress/sundresses], sources: [lvis]}
  skirt: {level: 4, like: clothes, names: [skirt/skirts, miniskirt/miniskirts], sources: [lvis]}
  shorts: {level: 4, like: pants, names: [shorts, pair of shorts/pairs of shorts], sources: [lvis]}
  leggings: {level: 4, like: pants, names: [leggings, pair of leggings/pairs of leggings], sources: [lvis]}
  tights: {level: 4, like: pants, names: [tights, pantyhose, pair of tights/pairs of tights], sources: [lvis]}
  stockings: {level: 4, like: sock, names: [stockings, pair of stockings/pairs of stockings], sources: [lvis]}
  sweatpants: {level: 4, like: pants, names: [sweatpants, joggers, tracksuit bottoms, jogging bottoms, track pants], sources: [lvis]}
  dungarees: {level: 4, like: pants, names: [dungarees, overalls, pair of dungarees/pairs of dungarees], sources: [lvis]}
  pyjamas: {level: 4, like: clothes, names: [pyjamas, pajamas, pjs, pair of pyjamas/pairs of pyjamas], sources: [lvis]}
  nightgown: {level: 4, like: clothes, names: [nightgown/nightgowns, nightie/nighties, nightdress/nightdresses, nightshirt/nightshirts], sources: [lvis]}
  dressing_gown: {level: 4, like: jacket, names: [dressing gown/dressing gowns, bathrobe/bathrobes, robe/robes], sources: [lvis]}
  swimsuit: {level: 4, like: clothes, names: [swimsuit/swimsuits, swimming costume/swimming costumes, bathing suit/bathing suits, swimming suit/swimming suits, swimwear], sources: [lvis]}
  bikini: {level: 4, like: clothes, names: [bikini/bikinis], sources: [common]}
  underwear: {level: 4, like: clothes, names: [underwear, underpants, undies, pair of underpants/pairs of underpants], sources: [lvis]}
  boxers: {level: 4, like: pants, names: [boxers, boxer shorts, boxer briefs], sources: [common]}
  knickers: {level: 4, like: pants, names: [knickers, panties], sources: [common]}
  bra: {level: 4, like: clothes, names: [bra/bras, brassiere/brassieres, sports bra/sports bras], sources: [lvis]}
  tank_top: {level: 4, like: shirt, names: [tank top/tank tops, vest top/vest tops, singlet/singlets, camisole/camisoles], sources: [lvis]}
  polo_shirt: {level: 4, like: shirt, names: [polo shirt/polo shirts], sources: [lvis]}
  suit: {level: 4, like: jacket, names: [suit/suits, business suit/business suits, dress suit/dress suits], sources: [lvis]}
  tuxedo: {level: 4, like: jacket, names: [tuxedo/tuxedos, tux/tuxes, dinner jacket/dinner jackets], sources: [lvis]}
  blazer: {level: 4, like: jacket, names: [blazer/blazers, sports jacket/sports jackets, suit jacket/suit jackets], sources: [lvis]}
  raincoat: {level: 4, like: jacket, names: [raincoat/raincoats, rain jacket/rain jackets, mackintosh/mackintoshes], sources: [lvis]}
  parka: {level: 4, like: jacket, names: [parka/parkas, anorak/anoraks], sources: [lvis]}
  trench_coat: {level: 4, like: jacket, names: [trench coat/trench coats, overcoat/overcoats], sources: [lvis]}
  poncho: {level: 4, like: jacket, names: [poncho/ponchos, rain poncho/rain ponchos], sources: [lvis]}
  jumpsuit: {level: 4, like: clothes, names: [jumpsuit/jumpsuits, playsuit/playsuits, boiler suit/boiler suits], sources: [lvis]}
  tracksuit: {level: 4, like: clothes, names: [tracksuit/tracksuits, track suit/track suits], sources: [common]}
  turtleneck: {level: 4, like: sweater, names: [turtleneck/turtlenecks, polo neck/polo necks, roll neck/roll necks, turtleneck sweater/turtleneck sweaters], sources: [lvis]}
  kimono: {level: 4, like: clothes, names: [kimono/kimonos], sources: [lvis]}
  costume: {level: 4, like: clothes, names: [costume/costumes, fancy dress costume/fancy dress costumes, halloween costume/halloween costumes], sources: [lvis]}
  school_uniform: {level: 4, like: clothes, names: [school uniform/school uniforms, uniform/uniforms], sources: [common]}
  tutu: {level: 4, like: clothes, names: [tutu/tutus, ballet skirt/ballet skirts], sources: [lvis]}
  football_shirt: {level: 4, like: shirt, names: [football shirt/football shirts, sports jersey/sports jerseys, football kit/football kits], sources: [lvis]}
  wetsuit: {level: 4, like: clothes, names: [wetsuit/wetsuits, wet suit/wet suits], sources: [lvis]}
  tie: {level: 4, like: clothes, names: [tie/ties, necktie/neckties], sources: [lvis, objects365, coco]}
  bow_tie: {level: 4, like: clothes, names: [bow tie/bow ties, bowtie/bowties, dickie bow/dickie bows], sources: [lvis, objects365]}
  scarf: {level: 4, like: clothes, names: [scarf/scarves], sources: [lvis]}
  shawl: {level: 4, like: clothes, names: [shawl/shawls, pashmina/pashminas], sources: [lvis]}
  gloves: {level: 4, like: clothes, names: [glove/gloves, pair of gloves/pairs of gloves], sources: [lvis, objects365]}
  mittens: {level: 4, like: clothes, names: [mitten/mittens, pair of mittens/pairs of mittens], sources: [lvis]}
  belt: {level: 4, like: clothes, names: [belt/belts], sources: [lvis, objects365]}
  suspenders: {level: 4, like: clothes, names: [suspenders], sources: [lvis]}
  handkerchief: {level: 4, like: clothes, names: [handkerchief/handkerchiefs, hanky/hankies, hankie/hankies], sources: [lvis]}
  bandana: {level: 4, like: hat, names: [bandana/bandanas, bandanna/bandannas, kerchief/kerchiefs], sources: [lvis]}
  headscarf: {level: 4, like: hat, names: [headscarf/headscarves, head scarf/head scarves, hijab/hijabs], sources: [lvis]}
  beret: {level: 4, like: hat, names: [beret/berets], sources: [lvis]}
  fedora: {level: 4, like: hat, names: [fedora/fedoras, trilby/trilbies], sources: [lvis]}
  cowboy_hat: {level: 4, like: hat, names: [cowboy hat/cowboy hats, stetson/stetsons], sources: [lvis]}
  sun_hat: {level: 4, like: hat, names: [sun hat/sun hats, sunhat/sunhats, straw hat/straw hats], sources: [lvis]}
  bowler_hat: {level: 4, like: hat, names: [bowler hat/bowler hats, derby hat/derby hats], sources: [lvis]}
  helmet: {level: 4, like: hat, names: [helmet/helmets, bike helmet/bike helmets, bicycle helmet/bicycle helmets, cycling helmet/cycling helmets], sources: [lvis, objects365]}
  visor: {level: 4, like: hat, names: [visor/visors, sun visor/sun visors], sources: [lvis]}
  tiara: {level: 4, like: hat, names: [tiara/tiaras, crown/crowns, diadem/diadems], sources: [lvis]}
  wig: {level: 4, like: hat, names: [wig/wigs, hairpiece/hairpieces], sources: [lvis]}
  jewelry: {level: 4, like: watch, names: [jewelry, jewellery, piece of jewelry/pieces of jewelry], sources: [lvis]}
  necklace: {level: 4, like: watch, names: [necklace/necklaces, pendant/pendants], sources: [lvis, objects365]}
  bracelet: {level: 4, like: watch, names: [bracelet/bracelets, bangle/bangles, charm bracelet/charm bracelets], sources: [lvis, objects365]}
  ring: {level: 4, like: watch, names: [ring/rings, wedding ring/wedding rings, engagement ring/engagement rings], sources: [lvis, objects365]}
  earrings: {level: 4, like: watch, names: [earring/earrings, pair of earrings/pairs of earrings], sources: [lvis]}
  brooch: {level: 4, like: watch, names: [brooch/brooches, broach/broaches], sources: [lvis]}
  cufflinks: {level: 4, like: watch, names: [cufflink/cufflinks, pair of cufflinks/pairs of cufflinks], sources: [lvis]}
  anklet: {level: 4, like: watch, names: [anklet/anklets, ankle bracelet/ankle bracelets], sources: [lvis]}
  choker: {level: 4, like: watch, names: [choker/chokers], sources: [lvis]}
  jewellery_box: {level: 4, like: box, names: [jewellery box/jewellery boxes, jewelry box/jewelry boxes, trinket box/trinket boxes, ring box/ring boxes], sources: [common]}
  lanyard: {level: 4, like: key, names: [lanyard/lanyards], sources: [lvis]}
  name_badge: {level: 4, like: key, names: [name badge/name badges, badge/badges, pin badge/pin badges, id badge/id badges], sources: [lvis]}
  armband: {level: 4, like: watch, names: [armband/armbands, sweatband/sweatbands, wristband/wristbands], sources: [lvis]}
  fitness_tracker: {level: 4, like: watch, names: [fitness tracker/fitness trackers, activity tracker/activity trackers], sources: [common]}
  smartwatch: {level: 4, like: watch, names: [smartwatch/smartwatches, smart watch/smart watches], sources: [common]}
  pocket_watch: {level: 4, like: watch, names: [pocket watch/pocket watches], sources: [lvis]}
  boots: {level: 4, like: shoe, names: [boot/boots, pair of boots/pairs of boots], sources: [lvis, objects365]}
  wellies: {level: 4, like: shoe, names: [wellington boot/wellington boots, welly/wellies, wellington/wellingtons, rain boot/rain boots, gumboot/gumboots], sources: [lvis]}
  sandals: {level: 4, like: shoe, names: [sandal/sandals, pair of sandals/pairs of sandals], sources: [lvis, objects365]}
  flip_flops: {level: 4, like: shoe, names: [flip-flop/flip-flops, flip flop/flip flops], sources: [lvis]}
  high_heels: {level: 4, like: shoe, names: [high heel/high heels, stiletto/stilettos, pair of heels/pairs of heels], sources: [objects365]}
  loafers: {level: 4, like: shoe, names: [loafer/loafers, moccasin/moccasins], sources: [lvis]}
  brogues: {level: 4, like: shoe, names: [brogue/brogues, dress shoe/dress shoes, leather shoe/leather shoes], sources: [objects365]}
  football_boots: {level: 4, like: shoe, names: [football boot/football boots, soccer cleat/soccer cleats, cleats], sources: [common]}
  ski_boots: {level: 4, like: shoe, names: [ski boot/ski boots], sources: [lvis]}
  ice_skates: {level: 4, like: shoe, names: [ice skate/ice skates, figure skate/figure skates], sources: [lvis]}
  roller_skates: {level: 4, like: shoe, names: [roller skate/roller skates, inline skate/inline skates, rollerblade/rollerblades, quad skate/quad skates], sources: [lvis]}
  flippers: {level: 4, like: shoe, names: [flipper/flippers, swim fin/swim fins, fins], sources: [lvis]}
  shoelaces: {level: 4, like: shoe, names: [shoelace/shoelaces, bootlace/bootlaces], sources: [common]}
  shoe_polish: {level: 4, like: shoe, names: [shoe polish, tin of shoe polish/tins of shoe polish, shoe brush/shoe brushes], sources: [common]}
  shoebox: {level: 4, like: box, names: [shoebox/shoeboxes, shoe box/shoe boxes], sources: [common]}
  clutch_bag: {level: 4, like: purse, names: [clutch bag/clutch bags, clutch/clutches, evening bag/evening bags], sources: [lvis, objects365]}
  shoulder_bag: {level: 4, like: purse, names: [shoulder bag/shoulder bags, crossbody bag/crossbody bags, cross-body bag/cross-body bags], sources: [lvis]}
  satchel: {level: 4, like: purse, names: [satchel/satchels], sources: [lvis, objects365]}
  coin_purse: {level: 4, like: wallet, names: [coin purse/coin purses, change purse/change purses], sources: [objects365]}
  briefcase: {level: 4, like: bag, names: [briefcase/briefcases, attache case/attache cases, document case/document cases], sources: [lvis, objects365]}
  laptop_bag: {level: 4, like: bag, names: [laptop bag/laptop bags, laptop case/laptop cases, laptop sleeve/laptop sleeves, computer bag/computer bags], sources: [common]}
  duffel_bag: {level: 4, like: bag, names: [duffel bag/duffel bags, duffle bag/duffle bags, holdall/holdalls, kit bag/kit bags, sports bag/sports bags], sources: [lvis]}
  plastic_bag: {level: 4, like: bag, names: [plastic bag/plastic bags, grocery bag/grocery bags, poly bag/poly bags], sources: [lvis]}
  paper_bag: {level: 4, like: bag, names: [paper bag/paper bags, brown paper bag/brown paper bags], sources: [scannet200]}
  reusable_bag: {level: 4, like: bag, names: [reusable bag/reusable bags, bag for life/bags for life, canvas bag/canvas bags, cloth bag/cloth bags, jute bag/jute bags], sources: [common]}
  bin_bag: {level: 4, like: bag, names: [bin bag/bin bags, trash bag/trash bags, garbage bag/garbage bags, bin liner/bin liners, rubbish bag/rubbish bags], sources: [common]}
  gift_bag: {level: 4, like: bag, names: [gift bag/gift bags, party bag/party bags], sources: [common]}
  cool_bag: {level: 4, like: bag, names: [cool bag/cool bags, cooler bag/cooler bags, insulated bag/insulated bags, lunch bag/lunch bags], sources: [common]}
  cool_box: {level: 4, like: box, names: [cool box/cool boxes, cooler/coolers, ice chest/ice chests], sources: [lvis]}
  sleeping_bag: {level: 4, like: blanket, names: [sleeping bag/sleeping bags], sources: [lvis]}
  hatbox: {level: 4, like: box, names: [hatbox/hatboxes, hat box/hat boxes], sources: [lvis]}
  e_reader: {level: 4, like: tablet, names: [e-reader/e-readers, ereader/ereaders, kindle/kindles, ebook reader/ebook readers], sources: [common]}
  power_bank: {level: 4, like: charger, names: [power bank/power banks, powerbank/powerbanks, battery pack/battery packs], sources: [common]}
  battery: {level: 4, like: charger, names: [battery/batteries, pack of batteries/packs of batteries, aa battery/aa batteries], sources: [lvis]}
  usb_stick: {level: 4, like: charger, names: [usb stick/usb sticks, flash drive/flash drives, thumb drive/thumb drives, memory stick/memory sticks, usb drive/usb drives], sources: [common]}
  memory_card: {level: 4, like: camera, names: [memory card/memory cards, sd card/sd cards], sources: [common]}
  router: {level: 4, like: printer, names: [router/routers, wifi router/wifi routers, modem/modems], sources: [lvis, objects365]}
  webcam: {level: 4, like: camera, names: [webcam/webcams, web camera/web cameras], sources: [lvis]}
  microphone: {level: 4, like: speaker, names: [microphone/microphones, mic/mics], sources: [lvis, objects365]}
  plug_adapter: {level: 4, like: charger, names: [plug adapter/plug adapters, travel adapter/travel adapters, adaptor/adaptors, adapter/adapters], sources: [common]}
  power_strip: {level: 4, like: cable, names: [power strip/power strips, surge protector/surge protectors, multi-plug/multi-plugs, plug board/plug boards], sources: [scannet200]}
  usb_cable: {level: 4, like: cable, names: [usb cable/usb cables, charging cable/charging cables, lightning cable/lightning cables], sources: [common]}
  hdmi_cable: {level: 4, like: cable, names: [hdmi cable/hdmi cables], sources: [common]}
  wireless_charger: {level: 4, like: charger, names: [wireless charger/wireless chargers, charging pad/charging pads, charging dock/charging docks], sources: [common]}
  laptop_charger: {level: 4, like: charger, names: [laptop charger/laptop chargers, power adapter/power adapters, power brick/power bricks], sources: [common]}
  phone_case: {level: 4, like: phone, names: [phone case/phone cases, phone cover/phone covers], sources: [common]}
  stylus: {level: 4, like: pen, names: [stylus/styluses, stylus pen/stylus pens, apple pencil/apple pencils], sources: [lvis]}
  mouse_pad: {level: 4, like: mouse, names: [mouse pad/mouse pads, mousepad/mousepads, mouse mat/mouse mats], sources: [lvis]}
  desk_fan: {level: 4, like: speaker, names: [desk fan/desk fans, table fan/table fans, usb fan/usb fans], sources: [common]}
  video_game: {level: 4, like: board_game, names: [video game/video games, game disc/game discs, game cartridge/game cartridges, game case/game cases], sources: [common]}
  dvd: {level: 4, like: board_game, names: [dvd/dvds, dvd case/dvd cases, blu-ray/blu-rays], sources: [common]}
  cd: {level: 4, like: board_game, names: [cd/cds, compact disc/compact discs, cd case/cd cases], sources: [scannet200, objects365]}
  vinyl_record: {level: 4, like: board_game, names: [vinyl record/vinyl records, record/records, lp/lps], sources: [lvis]}
  cassette_tape: {level: 4, like: board_game, names: [cassette tape/cassette tapes, cassette/cassettes, audio tape/audio tapes, mixtape/mixtapes], sources: [lvis]}
  videotape: {level: 4, like: board_game, names: [videotape/videotapes, vhs tape/vhs tapes, video cassette/video cassettes, vhs], sources: [lvis]}
  record_player: {level: 4, like: speaker, names: [record player/record players, turntable/turntables], sources: [lvis]}
  cd_player: {level: 4, like: speaker, names: [cd player/cd players], sources: [lvis]}
  mp3_player: {level: 4, like: phone, names: [mp3 player/mp3 players, ipod/ipods, music player/music players], sources: [lvis]}
  radio: {level: 4, like: speaker, names: [radio/radios, portable radio/portable radios, transistor radio/transistor radios], sources: [lvis, objects365]}
  walkie_talkie: {level: 4, like: phone, names: [walkie-talkie/walkie-talkies, walkie talkie/walkie talkies, two-way radio/two-way radios], sources: [common]}
  landline_phone: {level: 4, like: phone, names: [landline phone/landline phones, landline/landlines, cordless phone/cordless phones, home phone/home phones, house phone/house phones], sources: [scannet200, lvis, objects365]}
  vr_headset: {level: 4, like: game_console, names: [vr headset/vr headsets, virtual reality headset/virtual reality headsets], sources: [common]}
  handheld_console: {level: 4, like: game_console, names: [handheld console/handheld consoles, handheld game console/handheld game consoles], sources: [common]}
  joystick: {level: 4, like: controller, names: [joystick/joysticks], sources: [lvis]}
  camcorder: {level: 4, like: camera, names: [camcorder/camcorders, video camera/video cameras], sources: [lvis]}
  camera_lens: {level: 4, like: camera, names: [camera lens/camera lenses, lens/lenses], sources: [lvis]}
  tripod: {level: 4, like: camera, names: [tripod/tripods, camera tripod/camera tripods], sources: [lvis, objects365]}
  drone: {level: 4, like: camera, names: [drone/drones, quadcopter/quadcopters], sources: [lvis]}
  calculator: {level: 4, like: phone, names: [calculator/calculators], sources: [lvis, objects365]}
  scanner: {level: 4, like: printer, names: [scanner/scanners, document scanner/document scanners], sources: [common]}
  shredder: {level: 4, like: printer, names: [shredder/shredders, paper shredder/paper shredders], sources: [lvis]}
  typewriter: {level: 4, like: printer, names: [typewriter/typewriters], sources: [lvis]}
  printer_paper: {level: 4, like: piece_of_paper, names: [printer paper, ream of paper/reams of paper, copy paper, pack of paper/packs of paper, a4 paper], sources: [common]}
  lighter: {level: 4, like: candle, names: [lighter/lighters, cigarette lighter/cigarette lighters], sources: [lvis, objects365]}
  matches: {level: 4, like: candle, names: [match/matches, box of matches/boxes of matches, matchbox/matchboxes], sources: [lvis]}
  ashtray: {level: 4, like: bowl, names: [ashtray/ashtrays], sources: [lvis]}
  cigarettes: {level: 4, like: wallet, names: [cigarette/cigarettes, pack of cigarettes/packs of cigarettes, cigarette packet/cigarette packets], sources: [lvis, objects365]}
  cigar: {level: 4, like: wallet, names: [cigar/cigars], sources: [objects365]}
  tobacco_pipe: {level: 4, like: wallet, names: [tobacco pipe/tobacco pipes], sources: [lvis]}
  fairy_lights: {level: 4, like: candle, names: [fairy lights, string lights, christmas lights], sources: [common]}
  lava_lamp: {level: 4, like: candle, names: [lava lamp/lava lamps], sources: [common]}
  headlamp: {level: 4, like: flashlight, names: [headlamp/headlamps, head torch/head torches, headtorch/headtorches], sources: [common]}
  lantern: {level: 4, like: flashlight, names: [lantern/lanterns, camping lantern/camping lanterns, oil lamp/oil lamps], sources: [lvis, objects365]}
  stapler: {level: 4, like: pen, names: [stapler/staplers], sources: [lvis, objects365]}
  staples: {level: 4, like: pen, names: [staples, box of staples/boxes of staples], sources: [common]}
  hole_punch: {level: 4, like: pen, names: [hole punch/hole punches, hole puncher/hole punchers, paper punch/paper punches], sources: [lvis]}
  paper_clip: {level: 4, like: pen, names: [paper clip/paper clips, paperclip/paperclips, box of paper clips/boxes of paper clips], sources: [lvis]}
  drawing_pin: {level: 4, like: pen, names: [drawing pin/drawing pins, thumbtack/thumbtacks, push pin/push pins, pushpin/pushpins], sources: [lvis]}
  rubber_band: {level: 4, like: pen, names: [rubber band/rubber bands, elastic band/elastic bands], sources: [lvis]}
  sticky_tape: {level: 4, like: pen, names: [sticky tape/sticky tapes, sellotape/sellotapes, scotch tape/scotch tapes, roll of tape/rolls of tape], sources: [lvis]}
  duct_tape: {level: 4, like: toolbox, names: [duct tape/duct tapes, gaffer tape/gaffer tapes, gaffa tape/gaffa tapes, duck tape/duck tapes], sources: [lvis]}
  masking_tape: {level: 4, like: toolbox, names: [masking tape/masking tapes, painter's tape/painter's tapes], sources: [common]}
  glue: {level: 4, like: pen, names: [glue/glues, bottle of glue/bottles of glue, tube of glue/tubes of glue, super glue/super glues, superglue/superglues], sources: [common]}
  glue_stick: {level: 4, like: pen, names: [glue stick/glue sticks, pritt stick/pritt sticks], sources: [common]}
  glue_gun: {level: 4, like: drill, names: [glue gun/glue guns, hot glue gun/hot glue guns], sources: [common]}
  ruler: {level: 4, like: pen, names: [ruler/rulers, metre stick/metre sticks, yardstick/yardsticks], sources: [lvis, objects365]}
  compass: {level: 4, like: pen, names: [compass/compasses, pair of compasses/pairs of compasses], sources: [lvis]}
  eraser: {level: 4, like: pencil, names: [eraser/erasers, pencil eraser/pencil erasers], sources: [lvis, objects365]}
  pencil_sharpener: {level: 4, like: pencil, names: [pencil sharpener/pencil sharpeners, sharpener/sharpeners], sources: [lvis]}
  pencil_case: {level: 4, like: pencil, names: [pencil case/pencil cases, pencil pouch/pencil pouches, pencil box/pencil boxes], sources: [lvis, objects365]}
  fountain_pen: {level: 4, like: pen, names: [fountain pen/fountain pens, ink pen/ink pens, calligraphy pen/calligraphy pens], sources: [common]}
  crayons: {level: 4, like: pencil, names: [crayon/crayons, box of crayons/boxes of crayons], sources: [lvis]}
  coloured_pencils: {level: 4, like: pencil, names: [coloured pencil/coloured pencils, colored pencil/colored pencils, colouring pencil/colouring pencils, coloring pencil/coloring pencils], sources: [lvis]}
  chalk: {level: 4, like: pencil, names: [chalk, stick of chalk/sticks of chalk, piece of chalk/pieces of chalk], sources: [common]}
  board_eraser: {level: 4, like: marker, names: [board eraser/board erasers, whiteboard eraser/whiteboard erasers, blackboard eraser/blackboard erasers, board rubber/board rubbers], sources: [objects365]}
  clipboard: {level: 4, like: folder, names: [clipboard/clipboards], sources: [lvis]}
  planner: {level: 4, like: notebook, names: [planner/planners, diary/diaries, day planner/day planners], sources: [lvis]}
  sketchbook: {level: 4, like: notebook, names: [sketchbook/sketchbooks, sketch pad/sketch pads, drawing pad/drawing pads, sketch book/sketch books], sources: [common]}
  postage_stamp: {level: 4, like: envelope, names: [postage stamp/postage stamps, stamp/stamps, book of stamps/books of stamps], sources: [common]}
  ink_pad: {level: 4, like: pen, names: [ink pad/ink pads, inkpad/inkpads, stamp pad/stamp pads], sources: [lvis]}
  paperweight: {level: 4, like: pen, names: [paperweight/paperweights], sources: [lvis]}
  magnifying_glass: {level: 4, like: glasses, names: [magnifying glass/magnifying glasses, magnifier/magnifiers, hand lens/hand lenses], sources: [common]}
  bookmark: {level: 4, like: book, names: [bookmark/bookmarks], sources: [lvis]}
  globe: {level: 4, like: vase, names: [globe/globes, world globe/world globes, desk globe/desk globes], sources: [lvis, objects365]}
  hourglass: {level: 4, like: vase, names: [hourglass/hourglasses, sand timer/sand timers], sources: [lvis]}
  toy_car: {level: 4, like: toy, names: [toy car/toy cars, model car/model cars, matchbox car/matchbox cars, die-cast car/die-cast cars], sources: [common]}
  toy_truck: {level: 4, like: toy, names: [toy truck/toy trucks, toy tractor/toy tractors, toy digger/toy diggers], sources: [common]}
  toy_train: {level: 4, like: toy, names: [toy train/toy trains, train set/train sets], sources: [common]}
  lego: {level: 4, like: toy, names: [lego brick/lego bricks, lego, duplo], sources: [lvis]}
  building_blocks: {level: 4, like: toy, names: [building block/building blocks, toy block/toy blocks, wooden block/wooden blocks, alphabet block/alphabet blocks], sources: [common]}
  action_figure: {level: 4, like: doll, names: [action figure/action figures, toy figure/toy figures], sources: [common]}
  puppet: {level: 4, like: doll, names: [puppet/puppets, hand puppet/hand puppets, glove puppet/glove puppets, marionette/marionettes], sources: [lvis]}
  rag_doll: {level: 4, like: doll, names: [rag doll/rag dolls, baby doll/baby dolls], sources: [lvis]}
  yo_yo: {level: 4, like: toy, names: [yo-yo/yo-yos, yoyo/yoyos], sources: [common]}
  rubiks_cube: {level: 4, like: puzzle, names: [rubik's cube/rubik's cubes, rubiks cube/rubiks cubes, puzzle cube/puzzle cubes, speed cube/speed cubes], sources: [common]}
  water_pistol: {level: 4, like: toy, names: [water pistol/water pistols, water gun/water guns, squirt gun/squirt guns], sources: [lvis]}
  toy_gun: {level: 4, like: toy, names: [toy gun/toy guns, nerf gun/nerf guns, dart gun/dart guns, cap gun/cap guns], sources: [common]}
  play_dough: {level: 4, like: toy, names: [play-doh, playdough, play dough, plasticine, modelling clay], sources: [common]}
  paint_set: {level: 4, like: toy, names: [paint set/paint sets, paintbox/paintboxes, watercolour set/watercolour sets, watercolor set/watercolor sets, watercolours], sources: [lvis]}
  paintbrush: {level: 4, like: pencil, names: [paintbrush/paintbrushes, paint brush/paint brushes, artist's brush/artist's brushes], sources: [lvis, objects365]}
  palette: {level: 4, like: pencil, names: [palette/palettes, paint palette/paint palettes], sources: [lvis]}
  bubble_wand: {level: 4, like: toy, names: [bubble wand/bubble wands, bubbles, bottle of bubbles/bottles of bubbles], sources: [common]}
  balloon: {level: 4, like: ball, names: [balloon/balloons, helium balloon/helium balloons, party balloon/party balloons], sources: [lvis, objects365]}
  kite: {level: 4, like: toy, names: [kite/kites], sources: [lvis, objects365, coco]}
  frisbee: {level: 4, like: ball, names: [frisbee/frisbees, flying disc/flying discs], sources: [lvis, objects365, coco]}
  skipping_rope: {level: 4, like: toy, names: [skipping rope/skipping ropes, jump rope/jump ropes, jumping rope/jumping ropes], sources: [common]}
  hula_hoop: {level: 4, like: toy, names: [hula hoop/hula hoops], sources: [common]}
  toy_drum: {level: 4, like: toy, names: [toy drum/toy drums], sources: [common]}
  toy_animal: {level: 4, like: toy, names: [toy animal/toy animals, toy dinosaur/toy dinosaurs, plastic animal/plastic animals, toy horse/toy horses], sources: [common]}
  music_box: {level: 4, like: toy, names: [music box/music boxes, musical box/musical boxes], sources: [common]}
  snow_globe: {level: 4, like: vase, names: [snow globe/snow globes, snowglobe/snowglobes, water globe/water globes], sources: [common]}
  piggy_bank: {level: 4, like: toy, names: [piggy bank/piggy banks, money box/money boxes, coin bank/coin banks], sources: [lvis]}
  marbles: {level: 4, like: toy, names: [marbles, bag of marbles/bags of marbles], sources: [common]}
  remote_control_car: {level: 4, like: toy, names: [remote control car/remote control cars, rc car/rc cars, remote-controlled car/remote-controlled cars], sources: [common]}
  playing_cards: {level: 4, like: board_game, names: [playing card/playing cards, deck of cards/decks of cards, pack of cards/packs of cards], sources: [lvis, objects365]}
  dice: {level: 4, like: board_game, names: [dice], sources: [lvis]}
  chess_set: {level: 4, like: board_game, names: [chess set/chess sets, chessboard/chessboards, chess board/chess boards, chess pieces], sources: [lvis]}
  draughts: {level: 4, like: board_game, names: [checkerboard/checkerboards, draughts board/draughts boards, draughts], sources: [lvis]}
  dominoes: {level: 4, like: board_game, names: [domino/dominoes, set of dominoes/sets of dominoes], sources: [common]}
  poker_chips: {level: 4, like: board_game, names: [poker chip/poker chips, casino chip/casino chips], sources: [lvis]}
  football: {level: 4, like: ball, names: [football/footballs, soccer ball/soccer balls], sources: [lvis, objects365, coco]}
  basketball: {level: 4, like: ball, names: [basketball/basketballs], sources: [lvis, objects365]}
  tennis_ball: {level: 4, like: ball, names: [tennis ball/tennis balls], sources: [lvis, objects365]}
  golf_ball: {level: 4, like: ball, names: [golf ball/golf balls], sources: [objects365]}
  rugby_ball: {level: 4, like: ball, names: [rugby ball/rugby balls], sources: [common]}
  american_football: {level: 4, like: ball, names: [american football/american footballs], sources: [lvis, objects365]}
  volleyball: {level: 4, like: ball, names: [volleyball/volleyballs], sources: [lvis, objects365]}
  beach_ball: {level: 4, like: ball, names: [beach ball/beach balls, beachball/beachballs], sources: [lvis]}
  baseball: {level: 4, like: ball, names: [baseball/baseballs], sources: [lvis, objects365]}
  softball: {level: 4, like: ball, names: [softball/softballs], sources: [lvis]}
  bowling_ball: {level: 4, like: ball, names: [bowling ball/bowling balls], sources: [lvis]}
  ping_pong_ball: {level: 4, like: ball, names: [ping pong ball/ping pong balls, ping-pong ball/ping-pong balls, table tennis ball/table tennis balls], sources: [lvis]}
  exercise_ball: {level: 4, like: yoga_mat, names: [exercise ball/exercise balls, yoga ball/yoga balls, swiss ball/swiss balls, stability ball/stability balls, fitness ball/fitness balls], sources: [common]}
  tennis_racket: {level: 4, like: guitar, names: [tennis racket/tennis rackets, tennis racquet/tennis racquets, racket/rackets, racquet/racquets], sources: [lvis, objects365, coco]}
  badminton_racket: {level: 4, like: guitar, names: [badminton racket/badminton rackets, badminton racquet/badminton racquets], sources: [common]}
  table_tennis_bat: {level: 4, like: guitar, names: [table tennis bat/table tennis bats, ping pong paddle/ping pong paddles, table tennis paddle/table tennis paddles, ping pong bat/ping pong bats], sources: [objects365]}
  shuttlecock: {level: 4, like: ball, names: [shuttlecock/shuttlecocks], sources: [common]}
  baseball_bat: {level: 4, like: guitar, names: [baseball bat/baseball bats], sources: [lvis, objects365, coco]}
  baseball_glove: {level: 4, like: hat, names: [baseball glove/baseball gloves, baseball mitt/baseball mitts], sources: [lvis, objects365, coco]}
  hockey_stick: {level: 4, like: guitar, names: [hockey stick/hockey sticks], sources: [lvis]}
  golf_club: {level: 4, like: guitar, names: [golf club/golf clubs, putter/putters], sources: [lvis, objects365]}
  golf_bag: {level: 4, like: guitar, names: [golf bag/golf bags], sources: [common]}
  skis: {level: 4, like: guitar, names: [ski/skis, pair of skis/pairs of skis], sources: [lvis, objects365, coco]}
  ski_poles: {level: 4, like: guitar, names: [ski pole/ski poles, ski stick/ski sticks], sources: [lvis]}
  snowboard: {level: 4, like: guitar, names: [snowboard/snowboards], sources: [lvis, objects365, coco]}
  skateboard: {level: 4, like: guitar, names: [skateboard/skateboards, longboard/longboards], sources: [lvis, objects365, coco]}
  surfboard: {level: 4, like: guitar, names: [surfboard/surfboards, bodyboard/bodyboards, boogie board/boogie boards], sources: [lvis, objects365, coco]}
  sledge: {level: 4, like: guitar, names: [sledge/sledges, sled/sleds, toboggan/toboggans], sources: [lvis]}
  boxing_gloves: {level: 4, like: hat, names: [boxing glove/boxing gloves, pair of boxing gloves/pairs of boxing gloves], sources: [lvis]}
  resistance_band: {level: 4, like: yoga_mat, names: [resistance band/resistance bands, exercise band/exercise bands], sources: [common]}
  barbell: {level: 4, like: dumbbell, names: [barbell/barbells, curl bar/curl bars], sources: [lvis, objects365]}
  swimming_goggles: {level: 4, like: glasses, names: [goggles, swimming goggles, swim goggles, ski goggles], sources: [lvis]}
  life_jacket: {level: 4, like: jacket, names: [life jacket/life jackets, life vest/life vests, buoyancy aid/buoyancy aids], sources: [lvis]}
  knee_pads: {level: 4, like: shoe, names: [knee pad/knee pads, elbow pad/elbow pads], sources: [lvis]}
  bike_lock: {level: 4, like: key, names: [bike lock/bike locks, bicycle lock/bicycle locks, d-lock/d-locks, u-lock/u-locks], sources: [common]}
  bike_pump: {level: 4, like: drill, names: [bike pump/bike pumps, bicycle pump/bicycle pumps, tyre pump/tyre pumps, tire pump/tire pumps, foot pump/foot pumps], sources: [common]}
  bike_light: {level: 4, like: flashlight, names: [bike light/bike lights, bicycle light/bicycle lights], sources: [common]}
  tent: {level: 4, like: backpack, names: [tent/tents], sources: [ade20k, objects365]}
  binoculars: {level: 4, like: camera, names: [binoculars, pair of binoculars/pairs of binoculars, field glasses], sources: [lvis, objects365]}
  fishing_rod: {level: 4, like: guitar, names: [fishing rod/fishing rods, fishing pole/fishing poles], sources: [lvis, objects365]}
  darts: {level: 4, like: board_game, names: [dart/darts, set of darts/sets of darts], sources: [common]}
  pool_cue: {level: 4, like: guitar, names: [pool cue/pool cues, snooker cue/snooker cues], sources: [objects365]}
  whistle: {level: 4, like: key, names: [whistle/whistles, referee whistle/referee whistles], sources: [lvis]}
  trophy: {level: 4, like: vase, names: [trophy/trophies], sources: [lvis, objects365]}
  medal: {level: 4, like: picture_frame, names: [medal/medals], sources: [objects365]}
  wrench: {level: 4, like: screwdriver, names: [wrench/wrenches, spanner/spanners, adjustable wrench/adjustable wrenches, adjustable spanner/adjustable spanners, monkey wrench/monkey wrenches], sources: [lvis]}
  pliers: {level: 4, like: screwdriver, names: [pliers, pair of pliers/pairs of pliers, needle-nose pliers], sources: [lvis, objects365]}
  saw: {level: 4, like: hammer, names: [saw/saws, handsaw/handsaws, hand saw/hand saws], sources: [lvis, objects365]}
  hacksaw: {level: 4, like: hammer, names: [hacksaw/hacksaws], sources: [common]}
  chainsaw: {level: 4, like: drill, names: [chainsaw/chainsaws, chain saw/chain saws], sources: [objects365]}
  spirit_level: {level: 4, like: hammer, names: [spirit level/spirit levels, bubble level/bubble levels], sources: [common]}
  tape_measure: {level: 4, like: screwdriver, names: [tape measure/tape measures, measuring tape/measuring tapes, tape-measure/tape-measures], sources: [lvis, objects365]}
  box_cutter: {level: 4, like: screwdriver, names: [box cutter/box cutters, stanley knife/stanley knives, craft knife/craft knives, carpet knife/carpet knives], sources: [common]}
  mallet: {level: 4, like: hammer, names: [mallet/mallets, rubber mallet/rubber mallets], sources: [lvis]}
  crowbar: {level: 4, like: hammer, names: [crowbar/crowbars, pry bar/pry bars, wrecking bar/wrecking bars], sources: [lvis]}
  allen_key: {level: 4, like: screwdriver, names: [allen key/allen keys, hex key/hex keys, allen wrench/allen wrenches], sources: [common]}
  drill_bit: {level: 4, like: screwdriver, names: [drill bit/drill bits, box of drill bits/boxes of drill bits], sources: [common]}
  screws: {level: 4, like: screwdriver, names: [screw/screws, box of screws/boxes of screws], sources: [common]}
  nails: {level: 4, like: hammer, names: [nail/nails, box of nails/boxes of nails], sources: [common]}
  bolt: {level: 4, like: screwdriver, names: [bolt/bolts, nut and bolt/nuts and bolts], sources: [lvis]}
  tool_bag: {level: 4, like: toolbox, names: [tool bag/tool bags], sources: [common]}
  paint_can: {level: 4, like: bucket, names: [paint can/paint cans, tin of paint/tins of paint, can of paint/cans of paint, paint tin/paint tins], sources: [common]}
  paint_roller: {level: 4, like: broom, names: [paint roller/paint rollers], sources: [common]}
  sandpaper: {level: 4, like: screwdriver, names: [sandpaper, sheet of sandpaper/sheets of sandpaper, sand paper], sources: [common]}
  cable_ties: {level: 4, like: screwdriver, names: [cable tie/cable ties, zip tie/zip ties], sources: [common]}
  bungee_cord: {level: 4, like: toolbox, names: [bungee cord/bungee cords, bungee/bungees, bungee strap/bungee straps], sources: [common]}
  rope: {level: 4, like: toolbox, names: [rope/ropes, coil of rope/coils of rope], sources: [common]}
  string: {level: 4, like: toolbox, names: [string, ball of string/balls of string, twine], sources: [common]}
  padlock: {level: 4, like: key, names: [padlock/padlocks, combination lock/combination locks], sources: [lvis]}
  keycard: {level: 4, like: key, names: [keycard/keycards, key card/key cards, access card/access cards], sources: [lvis]}
  keyring: {level: 4, like: key, names: [keyring/keyrings, key ring/key rings, key chain/key chains, keychain/keychains, key fob/key fobs], sources: [common]}
  work_gloves: {level: 4, like: toolbox, names: [work glove/work gloves, gardening glove/gardening gloves], sources: [common]}
  rubber_gloves: {level: 4, like: detergent, names: [rubber gloves, washing-up glove/washing-up gloves, cleaning glove/cleaning gloves], sources: [common]}
  safety_glasses: {level: 4, like: toolbox, names: [safety glasses, safety goggles, protective goggles], sources: [common]}
  tarp: {level: 4, like: toolbox, names: [tarp/tarps, tarpaulin/tarpaulins, groundsheet/groundsheets], sources: [lvis]}
  watering_can: {level: 4, like: bucket, names: [watering can/watering cans], sources: [lvis]}
  hose: {level: 4, like: bucket, names: [hose/hoses, hosepipe/hosepipes, hose pipe/hose pipes], sources: [lvis]}
  trowel: {level: 4, like: screwdriver, names: [trowel/trowels, hand trowel/hand trowels], sources: [common]}
  spade: {level: 4, like: broom, names: [spade/spades, shovel/shovels], sources: [lvis, objects365]}
  rake: {level: 4, like: broom, names: [rake/rakes, leaf rake/leaf rakes], sources: [common]}
  pitchfork: {level: 4, like: broom, names: [pitchfork/pitchforks], sources: [lvis]}
  secateurs: {level: 4, like: scissors, names: [secateurs, pruning shears, pruners, pair of secateurs/pairs of secateurs], sources: [lvis]}
  shears: {level: 4, like: scissors, names: [shears, hedge shears], sources: [lvis]}
  plant_pot: {level: 4, like: plant, names: [plant pot/plant pots, flowerpot/flowerpots, flower pot/flower pots, planter/planters], sources: [lvis]}
  seed_packet: {level: 4, like: envelope, names: [seed packet/seed packets, packet of seeds/packets of seeds, seeds], sources: [common]}
  plant_food: {level: 4, like: bottle, names: [plant food, fertiliser, fertilizer, bottle of plant food/bottles of plant food], sources: [common]}
  bag_of_compost: {level: 4, like: box, names: [bag of compost/bags of compost, potting soil, potting compost, compost], sources: [common]}
  firewood: {level: 4, like: basket, names: [firewood, log/logs, bundle of firewood/bundles of firewood], sources: [lvis]}
  fire_poker: {level: 4, like: broom, names: [fire poker/fire pokers], sources: [lvis]}
  dustpan: {level: 4, like: broom, names: [dustpan/dustpans, dustpan and brush/dustpans and brushes, dust pan/dust pans], sources: [scannet200, lvis]}
  scrubbing_brush: {level: 4, like: broom, names: [scrubbing brush/scrubbing brushes, scrub brush/scrub brushes], sources: [lvis]}
  dish_brush: {level: 4, like: broom, names: [dish brush/dish brushes, washing-up brush/washing-up brushes, bottle brush/bottle brushes], sources: [common]}
  sponge: {level: 4, like: soap, names: [sponge/sponges, dish sponge/dish sponges, washing-up sponge/washing-up sponges], sources: [lvis]}
  scourer: {level: 4, like: soap, names: [scourer/scourers, scouring pad/scouring pads, brillo pad/brillo pads, scrubber/scrubbers], sources: [common]}
  cleaning_cloth: {level: 4, like: towel, names: [cleaning cloth/cleaning cloths, rag/rags, microfibre cloth/microfibre cloths, microfiber cloth/microfiber cloths, dust cloth/dust cloths], sources: [common]}
  duster: {level: 4, like: broom, names: [duster/dusters, feather duster/feather dusters], sources: [common]}
  handheld_vacuum: {level: 4, like: vacuum_cleaner, names: [handheld vacuum/handheld vacuums, hand vacuum/hand vacuums, handheld hoover/handheld hoovers, dustbuster/dustbusters], sources: [common]}
  spray_bottle: {level: 4, like: bottle, names: [spray bottle/spray bottles, squirt bottle/squirt bottles, atomizer/atomizers], sources: [lvis]}
  cleaning_spray: {level: 4, like: detergent, names: [cleaning spray/cleaning sprays, surface spray/surface sprays, all-purpose cleaner/all-purpose cleaners, multi-surface cleaner/multi-surface cleaners, cleaning product/cleaning products], sources: [lvis, objects365]}
  dish_soap: {level: 4, like: detergent, names: [dish soap/dish soaps, washing-up liquid/washing-up liquids, dishwashing liquid/dishwashing liquids, dish detergent/dish detergents], sources: [common]}
  dishwasher_tablets: {level: 4, like: detergent, names: [dishwasher tablet/dishwasher tablets, dishwasher detergent/dishwasher detergents, dishwasher pod/dishwasher pods, box of dishwasher tablets/boxes of dishwasher tablets], sources: [lvis]}
  bleach: {level: 4, like: detergent, names: [bleach, bottle of bleach/bottles of bleach], sources: [common]}
  glass_cleaner: {level: 4, like: detergent, names: [glass cleaner/glass cleaners, window spray/window sprays], sources: [common]}
  furniture_polish: {level: 4, like: detergent, names: [furniture polish/furniture polishes, can of polish/cans of polish], sources: [common]}
  lint_roller: {level: 4, like: hairbrush, names: [lint roller/lint rollers, lint brush/lint brushes, clothes brush/clothes brushes], sources: [common]}
  recycling_bin: {level: 4, like: trash_can, names: [recycling bin/recycling bins, recycle bin/recycle bins, recycling box/recycling boxes], sources: [scannet200]}
  compost_caddy: {level: 4, like: trash_can, names: [compost caddy/compost caddies, food waste caddy/food waste caddies], sources: [common]}
  clothes_peg: {level: 4, like: laundry_basket, names: [clothes peg/clothes pegs, clothespin/clothespins, clothes pin/clothes pins, peg/pegs], sources: [lvis]}
  clothes_hanger: {level: 4, like: laundry_basket, names: [clothes hanger/clothes hangers, coat hanger/coat hangers, hanger/hangers], sources: [lvis, objects365]}
  fabric_softener: {level: 4, like: detergent, names: [fabric softener/fabric softeners, fabric conditioner/fabric conditioners, softener/softeners], sources: [common]}
  stain_remover: {level: 4, like: detergent, names: [stain remover/stain removers], sources: [common]}
  dryer_sheets: {level: 4, like: detergent, names: [dryer sheet/dryer sheets, box of dryer sheets/boxes of dryer sheets], sources: [common]}
  sewing_kit: {level: 4, like: toolbox, names: [sewing kit/sewing kits, sewing box/sewing boxes, sewing basket/sewing baskets], sources: [common]}
  sewing_machine: {level: 4, like: printer, names: [sewing machine/sewing machines], sources: [lvis]}
  needle: {level: 4, like: scissors, names: [needle/needles, sewing needle/sewing needles], sources: [lvis]}
  thread: {level: 4, like: scissors, names: [thread/threads, spool of thread/spools of thread, reel of cotton/reels of cotton, cotton reel/cotton reels, bobbin/bobbins], sources: [lvis]}
  safety_pin: {level: 4, like: scissors, names: [safety pin/safety pins], sources: [lvis]}
  thimble: {level: 4, like: scissors, names: [thimble/thimbles], sources: [lvis]}
  knitting_needles: {level: 4, like: scissors, names: [knitting needle/knitting needles, pair of knitting needles/pairs of knitting needles], sources: [lvis]}
  ball_of_yarn: {level: 4, like: basket, names: [ball of yarn/balls of yarn, ball of wool/balls of wool, skein/skeins], sources: [common]}
  buttons: {level: 4, like: scissors, names: [button/buttons, jar of buttons/jars of buttons], sources: [lvis]}
  candle_holder: {level: 4, like: candle, names: [candle holder/candle holders, candlestick/candlesticks, candelabra/candelabras, tealight holder/tealight holders], sources: [lvis]}
  incense: {level: 4, like: candle, names: [incense stick/incense sticks, joss stick/joss sticks, incense, incense burner/incense burners], sources: [lvis]}
  photo_album: {level: 4, like: book, names: [photo album/photo albums, photograph album/photograph albums, scrapbook/scrapbooks], sources: [common]}
  figurine: {level: 4, like: vase, names: [figurine/figurines, statuette/statuettes, knick-knack/knick-knacks], sources: [lvis]}
  wind_chime: {level: 4, like: poster, names: [wind chime/wind chimes, windchime/windchimes], sources: [lvis]}
  wreath: {level: 4, like: poster, names: [wreath/wreaths, christmas wreath/christmas wreaths, door wreath/door wreaths], sources: [lvis]}
  christmas_stocking: {level: 4, like: sock, names: [christmas stocking/christmas stockings], sources: [common]}
  bauble: {level: 4, like: vase, names: [bauble/baubles, christmas bauble/christmas baubles, christmas ornament/christmas ornaments], sources: [common]}
  tinsel: {level: 4, like: blanket, names: [tinsel, string of tinsel/strings of tinsel], sources: [lvis]}
  advent_calendar: {level: 4, like: calendar, names: [advent calendar/advent calendars], sources: [common]}
  easter_egg: {level: 4, like: apple, names: [easter egg/easter eggs, chocolate egg/chocolate eggs], sources: [common]}
  gift: {level: 4, like: box, names: [gift/gifts, present/presents, wrapped present/wrapped presents, birthday present/birthday presents, christmas present/christmas presents], sources: [common]}
  gift_wrap: {level: 4, like: piece_of_paper, names: [gift wrap, wrapping paper, roll of wrapping paper/rolls of wrapping paper], sources: [lvis]}
  tissue_paper: {level: 4, like: piece_of_paper, names: [tissue paper, sheet of tissue paper/sheets of tissue paper], sources: [lvis]}
  ribbon: {level: 4, like: piece_of_paper, names: [ribbon/ribbons], sources: [lvis]}
  greeting_card: {level: 4, like: letter, names: [greeting card/greeting cards, birthday card/birthday cards, christmas card/christmas cards, thank-you card/thank-you cards], sources: [lvis]}
  postcard: {level: 4, like: letter, names: [postcard/postcards], sources: [lvis]}
  bouquet: {level: 4, like: vase, names: [bouquet/bouquets, bunch of flowers/bunches of flowers, flower arrangement/flower arrangements, flower/flowers, posy/posies], sources: [lvis, ade20k, objects365]}
  cushion_cover: {level: 4, like: cushion, names: [cushion cover/cushion covers, pillow cover/pillow covers], sources: [common]}
  fridge_magnet: {level: 4, like: note, names: [fridge magnet/fridge magnets, magnet/magnets], sources: [lvis]}
  fishbowl: {level: 4, like: vase, names: [fishbowl/fishbowls, goldfish bowl/goldfish bowls, fish bowl/fish bowls], sources: [lvis]}
  seashell: {level: 4, like: vase, names: [seashell/seashells, shell/shells, conch/conches], sources: [lvis]}
  pinecone: {level: 4, like: vase, names: [pinecone/pinecones, pine cone/pine cones, fir cone/fir cones], sources: [lvis]}
  wall_hanging: {level: 4, like: poster, names: [wall hanging/wall hangings, tapestry/tapestries], sources: [lvis]}
  bed_sheet: {level: 4, like: blanket, names: [bed sheet/bed sheets, bedsheet/bedsheets, fitted sheet/fitted sheets, flat sheet/flat sheets], sources: [common]}
  pillowcase: {level: 4, like: pillow, names: [pillowcase/pillowcases, pillow case/pillow cases, pillowslip/pillowslips], sources: [common]}
  cactus: {level: 4, like: plant, names: [cactus/cacti], sources: [common]}
  succulent: {level: 4, like: plant, names: [succulent/succulents, aloe vera, aloe/aloes], sources: [common]}
  orchid: {level: 4, like: plant, names: [orchid/orchids, moth orchid/moth orchids], sources: [common]}
  fern: {level: 4, like: plant, names: [fern/ferns, boston fern/boston ferns], sources: [common]}
  bonsai: {level: 4, like: plant, names: [bonsai, bonsai tree/bonsai trees], sources: [common]}
  spider_plant: {level: 4, like: plant, names: [spider plant/spider plants], sources: [common]}
  snake_plant: {level: 4, like: plant, names: [snake plant/snake plants, mother-in-law's tongue/mother-in-law's tongues], sources: [common]}
  peace_lily: {level: 4, like: plant, names: [peace lily/peace lilies], sources: [common]}
  monstera: {level: 4, like: plant, names: [monstera/monsteras, swiss cheese plant/swiss cheese plants], sources: [common]}
  pothos: {level: 4, like: plant, names: [pothos, devil's ivy/devil's ivies], sources: [common]}
  ivy: {level: 4, like: plant, names: [ivy/ivies, english ivy/english ivies], sources: [common]}
  basil_plant: {level: 4, like: plant, names: [basil plant/basil plants, pot of basil/pots of basil], sources: [common]}
  seedling: {level: 4, like: plant, names: [seedling/seedlings, tray of seedlings/trays of seedlings], sources: [lvis]}
  document: {level: 4, like: folder, names: [document/documents, paperwork, stack of papers/stacks of papers], sources: [common]}
  passport: {level: 4, like: wallet, names: [passport/passports], sources: [lvis]}
  id_card: {level: 4, like: wallet, names: [id card/id cards, identity card/identity cards], sources: [lvis]}
  driving_licence: {level: 4, like: wallet, names: [driving licence/driving licences, driver's license/driver's licenses, driver's licence/driver's licences, driving license/driving licenses], sources: [common]}
  credit_card: {level: 4, like: wallet, names: [credit card/credit cards, debit card/debit cards, bank card/bank cards], sources: [common]}
  money: {level: 4, like: wallet, names: [money, cash, banknote/banknotes, bank note/bank notes], sources: [lvis]}
  cheque_book: {level: 4, like: wallet, names: [cheque book/cheque books, checkbook/checkbooks, chequebook/chequebooks], sources: [lvis]}
  receipt: {level: 4, like: piece_of_paper, names: [receipt/receipts], sources: [lvis]}
  ticket: {level: 4, like: piece_of_paper, names: [ticket/tickets, train ticket/train tickets, concert ticket/concert tickets, boarding pass/boarding passes], sources: [common]}
  certificate: {level: 4, like: picture_frame, names: [certificate/certificates, diploma/diplomas], sources: [common]}
  parcel: {level: 4, like: box, names: [parcel/parcels, package/packages], sources: [common]}
  leaflet: {level: 4, like: magazine, names: [leaflet/leaflets, flyer/flyers, pamphlet/pamphlets, brochure/brochures], sources: [common]}
  catalogue: {level: 4, like: magazine, names: [catalogue/catalogues, catalog/catalogs], sources: [common]}
  map: {level: 4, like: magazine, names: [map/maps, road map/road maps, street map/street maps], sources: [lvis]}
  instruction_manual: {level: 4, like: book, names: [instruction manual/instruction manuals, user manual/user manuals, manual/manuals, instruction booklet/instruction booklets], sources: [common]}
  booklet: {level: 4, like: book, names: [booklet/booklets], sources: [lvis]}
  business_card: {level: 4, like: wallet, names: [business card/business cards], sources: [lvis]}
  sticker: {level: 4, like: note, names: [sticker/stickers, sheet of stickers/sheets of stickers], sources: [common]}
  comic_book: {level: 4, like: book, names: [comic book/comic books, comic/comics], sources: [lvis]}
  cookbook: {level: 4, like: book, names: [cookbook/cookbooks, cookery book/cookery books, recipe book/recipe books], sources: [common]}
  textbook: {level: 4, like: book, names: [textbook/textbooks, school book/school books], sources: [common]}
  dictionary: {level: 4, like: book, names: [dictionary/dictionaries], sources: [common]}
  picture_book: {level: 4, like: book, names: [picture book/picture books, storybook/storybooks, children's book/children's books], sources: [common]}
  colouring_book: {level: 4, like: book, names: [colouring book/colouring books, coloring book/coloring books], sources: [common]}
  bible: {level: 4, like: book, names: [bible/bibles, prayer book/prayer books], sources: [lvis]}
  dog_lead: {level: 4, like: pet_bowl, names: [lead/leads, leash/leashes, dog lead/dog leads, dog leash/dog leashes], sources: [common]}
  collar: {level: 4, like: pet_bowl, names: [collar/collars, dog collar/dog collars, cat collar/cat collars, pet collar/pet collars], sources: [lvis]}
  harness: {level: 4, like: pet_bowl, names: [harness/harnesses, dog harness/dog harnesses], sources: [common]}
  pet_carrier: {level: 4, like: pet_bowl, names: [pet carrier/pet carriers, cat carrier/cat carriers], sources: [common]}
  litter_scoop: {level: 4, like: pet_bowl, names: [litter scoop/litter scoops, poop scoop/poop scoops, pooper scooper/pooper scoopers], sources: [common]}
  poop_bags: {level: 4, like: pet_bowl, names: [poop bag/poop bags, poo bag/poo bags, dog poo bag/dog poo bags, dog waste bag/dog waste bags], sources: [common]}
  cat_litter: {level: 4, like: pet_bowl, names: [cat litter, bag of cat litter/bags of cat litter, kitty litter], sources: [common]}
  pet_food: {level: 4, like: pet_bowl, names: [pet food, dog food, cat food, bag of dog food/bags of dog food, tin of cat food/tins of cat food], sources: [lvis]}
  pet_treats: {level: 4, like: pet_bowl, names: [pet treat/pet treats, dog treat/dog treats, cat treat/cat treats, dog biscuit/dog biscuits], sources: [common]}
  dog_toy: {level: 4, like: pet_bowl, names: [dog toy/dog toys, chew toy/chew toys, squeaky toy/squeaky toys, rope toy/rope toys], sources: [common]}
  cat_toy: {level: 4, like: pet_bowl, names: [cat toy/cat toys, feather wand/feather wands, catnip toy/catnip toys], sources: [common]}
  pet_brush: {level: 4, like: pet_bowl, names: [pet brush/pet brushes, dog brush/dog brushes, grooming brush/grooming brushes], sources: [common]}
  fish_food: {level: 4, like: pet_bowl, names: [fish food, tub of fish food/tubs of fish food, fish flakes], sources: [common]}
  violin: {level: 4, like: guitar, names: [violin/violins, fiddle/fiddles], sources: [lvis, objects365]}
  ukulele: {level: 4, like: guitar, names: [ukulele/ukuleles, uke/ukes], sources: [common]}
  flute: {level: 4, like: guitar, names: [flute/flutes], sources: [objects365]}
  harmonica: {level: 4, like: guitar, names: [harmonica/harmonicas, mouth organ/mouth organs], sources: [common]}
  trumpet: {level: 4, like: guitar, names: [trumpet/trumpets], sources: [objects365]}
  saxophone: {level: 4, like: guitar, names: [saxophone/saxophones, sax/saxes], sources: [lvis, objects365]}
  clarinet: {level: 4, like: guitar, names: [clarinet/clarinets], sources: [lvis]}
  trombone: {level: 4, like: guitar, names: [trombone/trombones], sources: [objects365]}
  banjo: {level: 4, like: guitar, names: [banjo/banjos], sources: [lvis]}
  cello: {level: 4, like: guitar, names: [cello/cellos], sources: [objects365]}
  tambourine: {level: 4, like: guitar, names: [tambourine/tambourines], sources: [lvis]}
  guitar_case: {level: 4, like: suitcase, names: [guitar case/guitar cases, violin case/violin cases], sources: [scannet200]}
  drumsticks: {level: 4, like: guitar, names: [drumstick/drumsticks], sources: [lvis]}
  fire_extinguisher: {level: 4, like: toolbox, names: [fire extinguisher/fire extinguishers, extinguisher/extinguishers], sources: [lvis, objects365]}

# --- synonyms: more names for kinds of lexicon.yaml
synonyms:
  door: [front door/front doors, back door/back doors, side door/side doors]
  sofa: [chesterfield/chesterfields, three-seater/three-seaters]
  armchair: [arm chair/arm chairs, club chair/club chairs, sofa chair/sofa chairs]
  recliner: [reclining chair/reclining chairs]
  ottoman: [pouffe/pouffes, hassock/hassocks, footrest/footrests]
  coffee_table: [cocktail table/cocktail tables]
  side_table: [accent table/accent tables, occasional table/occasional tables]
  tv: [telly/tellies, television set/television sets, tv set/tv sets]
  tv_stand: [tv unit/tv units, television stand/television stands, entertainment centre/entertainment centres]
  bookcase: [book shelf/book shelves]
  fireplace: [hearth/hearths, open fire/open fires]
  rug: [area rug/area rugs]
  curtain: [drapery/draperies]
  blinds: [roller blind/roller blinds, venetian blind/venetian blinds, window shade/window shades]
  lamp: [standard lamp/standard lamps, torchiere/torchieres]
  light: [ceiling lamp/ceiling lamps, light fitting/light fittings]
  radiator: [rad/rads]
  counter: [work surface/work surfaces, counter top/counter tops]
  fridge: [icebox/iceboxes, fridge freezer/fridge freezers, fridge-freezer/fridge-freezers]
  oven: [wall oven/wall ovens]
  stove: [cooker/cookers, range/ranges, hob/hobs, gas stove/gas stoves]
  dishwasher: [dish washer/dish washers]
  sink: [basin/basins, wash basin/wash basins, butler sink/butler sinks]
  dining_table: [dinner table/dinner tables]
  stool: [barstool/barstools, counter stool/counter stools]
  bed: [double bed/double beds, single bed/single beds]
  nightstand: [night stand/night stands, bedside cabinet/bedside cabinets]
  dresser: [bureau/bureaus]
  chest_of_drawers: [set of drawers/sets of drawers]
  wardrobe: [clothes cupboard/clothes cupboards]
  mirror: [wall mirror/wall mirrors]
  crib: [baby cot/baby cots]
  changing_table: [changing unit/changing units]
  toy_chest: [toybox/toyboxes]
  clothes_rack: [garment rail/garment rails]
  toilet: [wc/wcs, lavatory/lavatories, water closet/water closets]
  bathtub: [bath tub/bath tubs]
  shower: [shower cubicle/shower cubicles]
  towel_rack: [towel horse/towel horses]
  medicine_cabinet: [mirror cabinet/mirror cabinets, medicine chest/medicine chests]
  desk: [writing table/writing tables]
  desk_chair: [task chair/task chairs]
  whiteboard: [white board/white boards]
  bulletin_board: [notice board/notice boards, noticeboard/noticeboards, cork board/cork boards]
  coat_rack: [hat stand/hat stands, hatstand/hatstands, coatrack/coatracks]
  shoe_rack: [shoe stand/shoe stands]
  car: [automobile/automobiles]
  bicycle: [push bike/push bikes, pushbike/pushbikes]
  workbench: [work bench/work benches]
  washing_machine: [clothes washer/clothes washers]
  dryer: [drier/driers, tumble drier/tumble driers]
  treadmill: [running machine/running machines]
  weight_bench: [bench press/bench presses]
  grill: [barbeque/barbeques]
  piano: [grand piano/grand pianos, digital piano/digital pianos, keyboard piano/keyboard pianos]
  pet_bed: [dog basket/dog baskets]
  stairs: [stairwell/stairwells, spiral staircase/spiral staircases]
  window: [windowpane/windowpanes, window pane/window panes, sash window/sash windows]
  windowsill: [window ledge/window ledges]
  railing: [bannister/bannisters, balustrade/balustrades, stair rail/stair rails]
  faucet: [spigot/spigots, mixer tap/mixer taps, water tap/water taps]
  outlet: [plug socket/plug sockets, wall socket/wall sockets, power point/power points]
  light_switch: [dimmer switch/dimmer switches, dimmer/dimmers]
  knob: [door knob/door knobs]
  handle: [door handle/door handles]
  mantel: [mantelshelf/mantelshelves]
  bulb: [lightbulb/lightbulbs]
  lock: [deadbolt/deadbolts]
  trash_can: [bin/bins, rubbish bin/rubbish bins, dustbin/dustbins, pedal bin/pedal bins]
  water_bottle: [waterbottle/waterbottles, drinks bottle/drinks bottles]
  blanket: [duvet/duvets, comforter/comforters, quilt/quilts, bedspread/bedspreads]
  cable: [extension lead/extension leads]
  remote: [tv remote/tv remotes, telly remote/telly remotes]
  phone: [mobile/mobiles, telephone/telephones]
  sweater: [pullover/pullovers]
  shoe: [trainer/trainers]
  teddy_bear: [soft toy/soft toys, cuddly toy/cuddly toys]
  bag: [carrier bag/carrier bags]
  backpack: [knapsack/knapsacks]
  umbrella: [brolly/brollies]
  game_console: [games console/games consoles, xbox/xboxes, playstation/playstations, games console/games consoles]
  computer: [desktop/desktops, computer tower/computer towers]
  pen: [biro/biros]
  marker: [felt-tip/felt-tips]
  hair_dryer: [hair drier/hair driers]
  hairbrush: [hair brush/hair brushes]
  plant: [pot plant/pot plants]
  shirt: [tshirt/tshirts]
  ladder: [step ladder/step ladders]
  detergent: [washing powder/washing powders]
  pan: [frypan/frypans]
  headphones: [earphones]
  glasses: [spectacles]
  suitcase: [luggage]
