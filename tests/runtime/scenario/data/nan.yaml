# Bad input: NaN.
entry:
  velocity_mps: .nan
