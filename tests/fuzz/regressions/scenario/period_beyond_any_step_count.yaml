guidance:
  trajectory_update:
    period_s: 1e61
