# ESA Mars Precision Lander, nominal entry (thesis Table 6.1) flown by the two-degree-of-freedom
# guidance of Section 6.4 (docs/two_dof.md): every 10 s the trajectory-update node runs the
# near-optimal feedback law Theta (Algorithm 3) on the sensitivity catalog with the navigation
# estimate and the EKF factors, and the drag tracker follows the newest accepted trajectory,
# blending its vertical L/D with the feedback linearisation (6.36). Keys not written here take
# their defaults (docs/scenario.md). A campaign flies the baselines from this same file by
# changing guidance.trajectory_update.mode: fixed (the catalog's nominal, never updated) and
# open_loop.
name: mpl_two_dof
seed: 1

guidance:
  trajectory_update:
    mode: sensitivity
    period_s: 10         # 0.1 Hz (Section 6.5.1)
    latency_s: 0.1
    catalog: auto        # prepared on first use from this scenario's problem and cached
    fixed_reference: catalog
    asynchronous:
      enabled: false     # synchronous operation: a new trajectory every period
  tracking:
    rate_hz: 10          # Section 6.5.1
