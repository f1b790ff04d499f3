# Bad input: a lockstep rate of 0 Hz.
simulation:
  rtol: 1.0e-10
  rate_hz: 0
