# Bad input: the sensitivity mode names a catalog file that does not exist.
guidance:
  trajectory_update:
    mode: sensitivity
    catalog: catalogs/none.gnccat
