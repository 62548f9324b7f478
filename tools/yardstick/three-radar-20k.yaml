# Yardstick input of tools/yardstick/compare.sh: the radars of
# scenarios/three-radar.yaml (same sites, noise, scans and biases) and its five
# targets flown in four waves, 600 s apart, the second and fourth waves on the
# reversed paths, for 2340 s: about 20,000 plots with seed 1 (up to 10
# targets in the air at once).
name: three-radar-20k
duration_s: 2340
seed: 1
radars:
  - id: 1
    name: south-west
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
    name: south-east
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
  - id: 3
    name: north
    lat_deg: 45.95
    lon_deg: 16.8
    height_m: 300.0
    sigma_range_m: 100.0
    sigma_elevation_rad: 0.0087
    sigma_azimuth_rad: 0.0087
    scan_period_s: 4.0
    scan_phase_s: 1.9
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -600.0, range_gain: 0.003, azimuth_offset_rad: -0.0105}
targets:
  # Wave 1: from 0 s, as in three-radar.yaml.
  - id: 201
    speed_mps: 280
    altitude_m: 6000
    start_time_s: 0
    waypoints: [[45.0, 15.5], [45.55, 16.3], [45.55, 17.2], [44.8, 17.8]]
  - id: 202
    speed_mps: 270
    altitude_m: 8000
    start_time_s: 0
    waypoints: [[46.3, 16.5], [45.5, 17.0], [44.6, 16.7], [44.3, 17.1]]
  - id: 203
    speed_mps: 250
    altitude_m: 5000
    start_time_s: 0
    waypoints: [[45.3, 18.4], [45.2, 17.0], [45.5, 15.6]]
  - id: 204
    speed_mps: 275
    altitude_m: 7000
    start_time_s: 0
    waypoints: [[44.5, 15.9], [45.3, 16.4], [46.1, 16.9], [46.2, 17.6]]
  - id: 205
    speed_mps: 255
    altitude_m: 6000
    start_time_s: 0
    waypoints: [[45.3, 16.3], [45.7, 16.8], [45.3, 17.3], [44.9, 16.8], [45.25, 16.35]]
  # Wave 2: from 600 s, reversed.
  - id: 211
    speed_mps: 280
    altitude_m: 6000
    start_time_s: 600
    waypoints: [[44.8, 17.8], [45.55, 17.2], [45.55, 16.3], [45.0, 15.5]]
  - id: 212
    speed_mps: 270
    altitude_m: 8000
    start_time_s: 600
    waypoints: [[44.3, 17.1], [44.6, 16.7], [45.5, 17.0], [46.3, 16.5]]
  - id: 213
    speed_mps: 250
    altitude_m: 5000
    start_time_s: 600
    waypoints: [[45.5, 15.6], [45.2, 17.0], [45.3, 18.4]]
  - id: 214
    speed_mps: 275
    altitude_m: 7000
    start_time_s: 600
    waypoints: [[46.2, 17.6], [46.1, 16.9], [45.3, 16.4], [44.5, 15.9]]
  - id: 215
    speed_mps: 255
    altitude_m: 6000
    start_time_s: 600
    waypoints: [[45.25, 16.35], [44.9, 16.8], [45.3, 17.3], [45.7, 16.8], [45.3, 16.3]]
  # Wave 3: from 1200 s, as in three-radar.yaml.
  - id: 221
    speed_mps: 280
    altitude_m: 6000
    start_time_s: 1200
    waypoints: [[45.0, 15.5], [45.55, 16.3], [45.55, 17.2], [44.8, 17.8]]
  - id: 222
    speed_mps: 270
    altitude_m: 8000
    start_time_s: 1200
    waypoints: [[46.3, 16.5], [45.5, 17.0], [44.6, 16.7], [44.3, 17.1]]
  - id: 223
    speed_mps: 250
    altitude_m: 5000
    start_time_s: 1200
    waypoints: [[45.3, 18.4], [45.2, 17.0], [45.5, 15.6]]
  - id: 224
    speed_mps: 275
    altitude_m: 7000
    start_time_s: 1200
    waypoints: [[44.5, 15.9], [45.3, 16.4], [46.1, 16.9], [46.2, 17.6]]
  - id: 225
    speed_mps: 255
    altitude_m: 6000
    start_time_s: 1200
    waypoints: [[45.3, 16.3], [45.7, 16.8], [45.3, 17.3], [44.9, 16.8], [45.25, 16.35]]
  # Wave 4: from 1800 s, reversed.
  - id: 231
    speed_mps: 280
    altitude_m: 6000
    start_time_s: 1800
    waypoints: [[44.8, 17.8], [45.55, 17.2], [45.55, 16.3], [45.0, 15.5]]
  - id: 232
    speed_mps: 270
    altitude_m: 8000
    start_time_s: 1800
    waypoints: [[44.3, 17.1], [44.6, 16.7], [45.5, 17.0], [46.3, 16.5]]
  - id: 233
    speed_mps: 250
    altitude_m: 5000
    start_time_s: 1800
    waypoints: [[45.5, 15.6], [45.2, 17.0], [45.3, 18.4]]
  - id: 234
    speed_mps: 275
    altitude_m: 7000
    start_time_s: 1800
    waypoints: [[46.2, 17.6], [46.1, 16.9], [45.3, 16.4], [44.5, 15.9]]
  - id: 235
    speed_mps: 255
    altitude_m: 6000
    start_time_s: 1800
    waypoints: [[45.25, 16.35], [44.9, 16.8], [45.3, 17.3], [45.7, 16.8], [45.3, 16.3]]
