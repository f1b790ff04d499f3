# Bad input: a negative mass.
name: negative_mass
vehicle:
  reference_area_m2: 6.1575
  mass_kg: -3
