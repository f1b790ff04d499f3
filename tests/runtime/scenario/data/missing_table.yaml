# Bad input: a table file that does not exist (relative to this folder).
atmosphere:
  table: tables/no_such_atmosphere.csv
