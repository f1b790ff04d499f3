# Bad input: entry above 200 km.
entry:
  latitude_deg: 25
  altitude_m: 250000
