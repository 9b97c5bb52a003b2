# Offline knowledge base of the physical-prior service (paper Sec. III-A-3, the default backend).
# Words of an object's description map to a density range rho~ [kg/m^3] of the object as a whole
# within its fitted box or cylinder (the bulk density: container plus contents, air included).
# Priority: what an object is filled with (contents, 3) beats the object kind (2) beats the
# material of its shell (1); among matches of the highest priority the ranges are intersected
# (their hull if disjoint). The point estimate is the geometric mean of the range, its 1-sigma a
# quarter of the range. beta and alpha come from the shape (analytic, REFERENCE.md).
# Keywords are lower case, singular; phrases match whole words in order.
version: 1
default:
  density_kg_m3: [100, 1000]
  source: household objects span light packaging (~100) to water-like fills (~1000)
entries:
  # --- contents (priority 3)
  - name: coffee_beans
    keywords: [coffee bean, coffee]
    priority: 3
    density_kg_m3: [280, 420]
    source: roasted coffee beans, bulk 330-450 kg/m^3 (Bicho et al. 2014); a can with headspace less
  - name: candy
    keywords: [candy, sweet, bonbon, hard candy]
    priority: 3
    density_kg_m3: [480, 720]
    source: hard candy, bulk 550-750 kg/m^3 packed in a tin
  - name: tissue
    keywords: [tissue, tissue paper, napkin]
    priority: 3
    density_kg_m3: [45, 110]
    source: facial-tissue box, 100-180 g in 1.2-1.8 L
  - name: electronics_packaged
    keywords: [computer mouse, mouse, keyboard, charger, electronic]
    priority: 3
    density_kg_m3: [120, 280]
    source: retail packaging of small electronics (device 60-150 g in a 0.6-1 L box with inserts)
  - name: beverage
    keywords: [coke, cola, soda, beer, juice, drink, beverage]
    priority: 3
    density_kg_m3: [760, 950]
    source: a full 330 ml drink can, 350 g in its 0.42 L bounding cylinder
  - name: water
    keywords: [water, milk]
    priority: 3
    density_kg_m3: [850, 1000]
    source: liquid of 1000 kg/m^3 filling 85-100 % of its container
  - name: powder_extinguisher
    keywords: [extinguisher, dry powder]
    priority: 3
    density_kg_m3: [200, 450]
    source: packaged car dry-powder extinguisher (250-500 g unit in its 1.1-1.5 L box)
  - name: detergent
    keywords: [detergent, bleach, clorox, shampoo]
    priority: 3
    density_kg_m3: [600, 1050]
    source: liquid of ~1050 kg/m^3 in a bottle with handle and headspace
  # --- object kinds (priority 2)
  - name: mug
    keywords: [mug, cup]
    priority: 2
    density_kg_m3: [350, 700]
    source: ceramic mug, 300-400 g in a 0.5-0.8 L bounding cylinder
  - name: book
    keywords: [book, notebook]
    priority: 2
    density_kg_m3: [550, 900]
    source: paper 700-1150 kg/m^3, books with air and covers lower
  # --- solid materials (priority 2: the whole volume is the material)
  - name: solid_plastic
    keywords: [solid plastic, plastic block]
    priority: 2
    density_kg_m3: [900, 1400]
    source: ABS 1040-1200, PP 900, PVC 1400 kg/m^3 (engineering tables)
  - name: solid_cardboard
    keywords: [solid cardboard, cardboard box, carton]
    priority: 2
    density_kg_m3: [60, 150]
    source: corrugated box with inserts, 600 g/m^2 board over its surface plus card fill
  - name: iron_solid
    keywords: [iron disc, iron plate, steel plate, iron disk, iron block, steel block, solid iron, solid steel, weight]
    priority: 2
    density_kg_m3: [7000, 7900]
    source: cast iron 7000-7300, steel 7850 kg/m^3
  - name: wood
    keywords: [wood, wooden]
    priority: 2
    density_kg_m3: [400, 800]
    source: pine 400-500, oak 700-800 kg/m^3
  # --- shell materials (priority 1: a hollow container of it)
  - name: plastic_container
    keywords: [plastic]
    priority: 1
    density_kg_m3: [50, 400]
    source: hollow plastic containers, 1-3 mm walls
  - name: cardboard
    keywords: [cardboard, paper]
    priority: 1
    density_kg_m3: [30, 150]
    source: empty to lightly filled paperboard packaging
  - name: metal_can
    keywords: [iron, tin, steel, aluminium, aluminum, metal]
    priority: 1
    density_kg_m3: [100, 900]
    source: tinplate or aluminium can, empty (~100) to filled (~900)
  - name: glass
    keywords: [glass]
    priority: 1
    density_kg_m3: [300, 900]
    source: glass jar or bottle, walls 2500 kg/m^3, hollow
