# Bad input: open-loop bank schedule times not increasing.
guidance:
  trajectory_update:
    mode: open_loop
  open_loop:
    bank_deg: [[0, 40], [100, 60], [50, 30]]
