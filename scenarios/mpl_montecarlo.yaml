# Base scenario of the Monte Carlo campaign (`gnc mc scenarios/mpl_montecarlo.yaml`,
# docs/montecarlo.md): the nominal ESA Mars Precision Lander entry of Table 6.1 plus the noise
# of the performance navigation (Section 6.5.1). Every case replaces `seed` (by its case seed),
# the entry and mass `perturbations`, the atmosphere blend and density sine, the CD/CL sines
# and the wind (a sinusoid in altitude, wind.model: sine) by its Table 6.4 draw; the guidance
# mode sets guidance.trajectory_update.mode (two_dof: sensitivity; fixed_reference: fixed with
# fixed_reference catalog; open_loop: the bank schedule) and, for the two catalog modes, the
# catalog file resolved once per campaign from `catalog` below. Keys not written here take their defaults (docs/scenario.md).
name: mpl_montecarlo
seed: 2026                 # campaign seed: case k flies with seed derive_seed(2026, k)

# Navigation = truth + white noise (1 sigma), then the model-parameter EKF (6.10).
navigation:
  altitude_noise_m: 10
  position_noise_deg: 0.0001   # about 6 m on the surface
  velocity_noise_mps: 0.5
  angle_noise_deg: 0.01
  ekf:
    enabled: true

# Accelerometer noise on the sensed drag and lift accelerations (1 sigma).
imu:
  drag_noise_mps2: 0.005
  lift_noise_mps2: 0.005

guidance:
  trajectory_update:
    mode: fixed            # replaced per guidance mode by the campaign
    catalog: auto          # prepared once (gnc prepare's Algorithm 2) and cached, docs/two_dof.md
    # two_dof flies the online update's defaults; sensitivity: {keep_reference_crossrange: false,
    # activate_bounds: false, partial_steps: false} flies Algorithm 3 as the thesis states it.

output:
  dir: out/mc
