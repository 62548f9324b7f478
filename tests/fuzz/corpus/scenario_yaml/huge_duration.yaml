# The paper's simulation (method.md section 6, its Table 1): two radars 126 km
# apart on an east-west baseline, the paper's noise and biases, and four
# targets at 6 km crossing the common coverage for about 900 s, so that the
# cluster jackknife has 4 targets x 7.5 buckets of 120 s = about 30 clusters.
# Target 101 flies parallel to the baseline 50 km north of it; 102-104 cross
# it north-south and diagonally. No target overflies a site: plots at high
# elevation right above a radar are single clusters of very high leverage,
# and with them the cluster jackknife over-states the spread of the range
# offset and gain (measured: 1.7 times over 50 runs with target 101 along the
# baseline, against 0.91-1.15 with this geometry).
name: paper-two-radar
duration_s: 1e300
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
  # West to east, parallel to the baseline 50 km north of it: 252 km.
  - id: 101
    speed_mps: 280
    altitude_m: 6000
    start_time_s: 0
    waypoints: [[45.45, 15.2], [45.45, 18.4]]
  # North to south across the middle of the baseline: 222 km.
  - id: 102
    speed_mps: 250
    altitude_m: 6000
    start_time_s: 0
    waypoints: [[46.0, 16.8], [44.0, 16.8]]
  # North-west to south-east: 240 km.
  - id: 103
    speed_mps: 265
    altitude_m: 6000
    start_time_s: 0
    waypoints: [[45.8, 15.6], [44.3, 17.8]]
  # South-west to north-east: 216 km.
  - id: 104
    speed_mps: 240
    altitude_m: 6000
    start_time_s: 0
    waypoints: [[44.3, 15.9], [45.7, 17.8]]
