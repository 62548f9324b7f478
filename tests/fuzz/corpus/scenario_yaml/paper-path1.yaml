# The paper's path 1 (method.md section 6, its Table 1): the well-observed
# flight. The paper's two radars, noise and biases (the radars of
# paper-two-radar.yaml) and one target at 6 km flying a zigzag across the
# common coverage for 1230 s: four legs that cross the baseline four times,
# joined by turns of 103, 82 and 99 degrees (25 deg bank, 1.05 deg/s, radius
# 13.7 km), passing 13-15 km from the sites but never over one. Both radars
# see it from ever-changing directions at ranges of 15-176 km, which
# separates each range offset from its gain.
#
# Measured (seed 1; scenarios/README.md): 1148 observations, Deg(scaled)
# 0.023, Deg(raw) 9.2e-12; Cramer-Rao bound drb 20.6 / 20.4 m, drg 0.021 /
# 0.021 %, da 0.42 / 0.41 mrad (radar 1 / radar 2).
name: paper-path1
duration_s: 1300
seed: 1
radars:
  - id: 1
    name: west
    lat_deg: 45.0
    lon_deg: 16.0
    height_m: 100.0
    sigma_range_m: 100.0
    sigma_elevation_rad: 0.0087
    sigma_azimuth_rad: 0.0087
    scan_period_s: 2.0
    scan_phase_s: 0.0
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 1000.0, range_gain: 0.005, azimuth_offset_rad: 0.0087}
  - id: 2
    name: east
    lat_deg: 45.0
    lon_deg: 17.6
    height_m: 150.0
    sigma_range_m: 100.0
    sigma_elevation_rad: 0.0087
    sigma_azimuth_rad: 0.0087
    scan_period_s: 2.0
    scan_phase_s: 0.7
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 1000.0, range_gain: 0.004, azimuth_offset_rad: 0.014}
targets:
  # North-west of radar 1, south-south-east across the baseline 16 km west
  # of it, then north-east, south-east and north-east again, crossing the
  # baseline between the sites and 18 km east of radar 2: 323 km of legs.
  - id: 1
    speed_mps: 250
    altitude_m: 6000
    start_time_s: 0
    waypoints: [[45.45, 15.45], [44.75, 16.0], [45.25, 16.8], [44.75, 17.6], [45.3, 18.1]]
