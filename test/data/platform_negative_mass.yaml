# A platform file with an invalid value, for the loader's error paths.
mass_kg: -1.379
inertia_kg_m2: [0.0092, 0.0105, 0.0147]
p_MB_m: [0.0, 0.0, 0.06]
