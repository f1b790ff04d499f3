# Good input: tables given relative to this folder.
atmosphere:
  table: tables/atmosphere.csv
aerodynamics:
  table: ./tables/../tables/aerodynamics.csv
wind:
  model: table
  table: tables/wind.csv
