# Bad input: a misspelt key.
vehicle:
  mass_kg: 1050
  refrence_area_m2: 6.1575
