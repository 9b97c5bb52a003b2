# The simulator's object set: the paper's eight test objects (Sec. VI) and the 400 g iron disc
# of the hover benchmark (Table II). The paper gives no sizes or masses except the 219 g coffee
# can, so these are plausible retail values, each with its source. All are uniform solids
# (inertia of the solid box or cylinder of that mass), so ground truth is exact.
# box: size = [l, w, h]; cylinder: size = [diameter, diameter, height] (axis along z).
# Prompt words: colour and shape as a person would name them.
objects:
  solid_plastic_box:
    shape: box
    size_m: [0.090, 0.060, 0.050]
    mass_kg: 0.310
    color: blue
    description: a blue solid plastic box
    source: solid ABS/PP block (density ~1150 kg/m^3, ABS 1040-1200) of a small parts-box size
  tissue_box:
    shape: box
    size_m: [0.190, 0.110, 0.080]
    mass_kg: 0.120
    color: yellow
    description: a yellow tissue box
    source: compact facial-tissue box (retail 19 x 11 x 8 cm, ~120 g with tissues)
  mouse_box:
    shape: box
    size_m: [0.160, 0.100, 0.060]
    mass_kg: 0.180
    color: black
    description: a black cardboard box with a computer mouse inside
    source: retail computer-mouse packaging (~16 x 10 x 6 cm; mouse ~100 g + box and inserts)
  cardboard_box:
    shape: box
    size_m: [0.150, 0.100, 0.070]
    mass_kg: 0.095
    color: brown
    description: a brown solid cardboard box
    source: corrugated board box with card inserts (board ~600 g/m^2 over 0.099 m^2 + inserts)
  coffee_can:
    shape: cylinder
    size_m: [0.085, 0.085, 0.120]
    mass_kg: 0.219
    color: red
    description: a red cylindrical iron can filled with coffee beans
    source: paper Table III (219 g); can size of a 250 g coffee tin; beans ~320 kg/m^3 bulk
  candy_can:
    shape: cylinder
    size_m: [0.075, 0.075, 0.100]
    mass_kg: 0.260
    color: white
    description: a white iron can with candy
    source: tinplate candy tin (7.5 x 10 cm) filled with hard candy (bulk ~590 kg/m^3)
  extinguisher_box:
    shape: box
    size_m: [0.080, 0.080, 0.180]
    mass_kg: 0.340
    color: orange
    description: an orange box of a dry powder extinguisher
    source: packaging of a 250 g car dry-powder extinguisher (8 x 8 x 18 cm, ~340 g packed)
  coke_can:
    shape: cylinder
    size_m: [0.066, 0.066, 0.122]
    mass_kg: 0.355
    color: red
    description: a red coke can
    source: 330 ml aluminium can, 66 x 122 mm (Ball/Crown standard), 341 g liquid + 14 g can
  iron_disc_400g:
    shape: cylinder
    size_m: [0.090, 0.090, 0.0079]
    mass_kg: 0.400
    color: gray
    description: a gray iron disc
    source: paper Table II payload; steel 7870 kg/m^3, 90 mm diameter gives 7.9 mm thickness
  payload_envelope_400g:
    shape: box
    size_m: [0.200, 0.200, 0.200]
    mass_kg: 0.400
    color: green
    description: a green foam cube with a steel core
    source: the paper's payload envelope (heaviest 400 g inside 20 x 20 x 20 cm, Table I), the worst case for K_k
