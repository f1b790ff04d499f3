# ESA Mars Precision Lander (thesis Table 6.1) flown open loop at a constant 40 deg bank: no
# guidance feedback. A constant bank of 30-45 deg reaches 10 km near the lowest velocity the
# corridor allows (shared/spec/README.md); use it to check the environment and the corridor.
name: mpl_open_loop
seed: 1

entry:
  altitude_m: 120000
  longitude_deg: 0
  latitude_deg: 25
  velocity_mps: 5440.8
  flight_path_deg: -14.5
  heading_deg: 97.4

target:
  altitude_m: 10000
  longitude_deg: 11.3
  latitude_deg: 23.3
  velocity_mps: 430

vehicle:
  mass_kg: 1050
  reference_area_m2: 6.1575
  nose_radius_m: 0.7

guidance:
  trajectory_update:
    mode: open_loop
  open_loop:
    bank_deg: 40       # constant; a schedule is a list of [time_s, bank_deg] pairs

output:
  dir: out/mpl_open_loop
