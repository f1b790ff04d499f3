# Bad input: the sensitivity trajectory update is not available yet.
guidance:
  trajectory_update:
    mode: sensitivity
