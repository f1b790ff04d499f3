# Bad input: an unclosed flow list (YAML syntax error).
name: malformed
entry:
  altitude_m: [120000, 5
vehicle:
  mass_kg: 1050
