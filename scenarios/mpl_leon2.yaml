# The nominal entry of mpl_nominal.yaml with the guidance on a LEON2 processor in the loop
# (thesis Section 6.5.2): gnc launch starts qemu-system-sparc -M leon3_generic -cpu LEON2 with the
# guest image (scripts/build.sh --leon2) and the bridge node gnc-bridge in the
# drag-tracking node's place; the fixed reference is computed on the host and relayed to the
# guest. Its terminal state agrees with mpl_nominal to 1e-6 relative (docs/leon2.md).
# GNC_LEON2_LINK=user runs the same guest code under qemu-sparc over pipes instead.
name: mpl_leon2
seed: 1

# Entry interface point (EIP), Table 6.1: direct hyperbolic entry, steep -14.5 deg flight path.
entry:
  altitude_m: 120000
  longitude_deg: 0
  latitude_deg: 25
  velocity_mps: 5440.8
  flight_path_deg: -14.5
  heading_deg: 97.4

# Parachute opening (POC), Table 6.1, and the 430 m/s terminal-velocity target of Problem 6.15.
# The run stops at the energy E(10 km, 430 m/s) of (2.20).
target:
  altitude_m: 10000
  longitude_deg: 11.3
  latitude_deg: 23.3
  velocity_mps: 430

stop:
  altitude_floor_m: 5000
  max_time_s: 2000

planet:
  rotation: true
  j2: true

# Capsule, Table 2.1.
vehicle:
  mass_kg: 1050
  reference_area_m2: 6.1575
  nose_radius_m: 0.7

atmosphere:
  table: builtin
  variant: nominal

wind:
  model: none

aerodynamics:
  table: builtin

guidance:
  target: leon2-qemu   # the drag tracker runs on a LEON2 guest in QEMU (docs/leon2.md)
  trajectory_update:
    mode: fixed        # the nominal reference, never updated
    period_s: 10
    latency_s: 0.1
  tracking:
    rate_hz: 10

simulation:
  rate_hz: 10
  rtol: 1.0e-12
  atol: 1.0e-10
  realtime_factor: 0   # as fast as possible

transport:
  domain_id: auto
  timeout_s: 30

output:
  dir: out/mpl_leon2
