# Bad input: text where a number belongs.
vehicle:
  mass_kg: heavy
