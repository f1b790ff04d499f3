# The two_dof guidance with the numeric predictor-corrector as its fallback (campaign mode
# `hybrid`, docs/two_dof.md "Predictor-corrector fallback"): on every update slot (0.1 Hz) the
# trajectory-update node runs Theta's full step on the sensitivity catalog and re-plans by the
# predictor-corrector (Section 3.2.2); Theta's trajectory is flown when it converges, the
# predictor-corrector's plan when Theta rejects. The plan is flown directly, as the
# predictor-corrector flies its own (tracking.drag_feedback false): the vertical L/D u_ref(E)
# with the tracker's bank law and reversal logic.
name: mpl_hybrid
seed: 1

guidance:
  trajectory_update:
    mode: sensitivity
    period_s: 10         # 0.1 Hz (Section 6.5.1)
    latency_s: 0.1
    catalog: auto        # prepared on first use from this scenario's problem and cached
    sensitivity:
      partial_steps: false                # a rejected full step goes to the fallback
      predictor_corrector_fallback: true
    predictor_corrector:
      step_s: 1
      max_iterations: 6
      tolerance_km: 0.05
      factor_gain: 0.1
  tracking:
    rate_hz: 10          # Section 6.5.1
    drag_feedback: false # the plan is flown directly
