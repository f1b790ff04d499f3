# ESA Mars Precision Lander, nominal entry (thesis Table 6.1) flown by the numeric
# predictor-corrector of Section 3.2.2 (docs/predictor_corrector.md): every 10 s the
# trajectory-update node re-plans the bank profile, linear in energy from the current energy to
# the stop energy, on the on-board model scaled by fading-memory averages of the EKF ratios, so
# that the predicted flight reaches the target, and the vehicle flies the newest plan's vertical
# L/D directly (the drag tracker's reversal logic, its drag feedback never engaged: Section 3.2.2
# commands the corrected control itself). Keys not written here take their defaults
# (docs/scenario.md).
name: mpl_predictor_corrector
seed: 1

guidance:
  trajectory_update:
    mode: predictor_corrector
    period_s: 10         # 0.1 Hz, as the sensitivity updates (Section 6.5.1)
    latency_s: 0.1
    predictor_corrector:
      step_s: 1          # RK4 step of the predictor
      max_iterations: 6  # Levenberg-Marquardt iterations per update
      tolerance_km: 0.05
      factor_gain: 0.1   # fading memory of the EKF ratios kD/km, kL/km per update
  tracking:
    rate_hz: 10          # Section 6.5.1
    drag_feedback: false # the plan is flown directly (u_ref), as the NPC of Section 3.2.2
