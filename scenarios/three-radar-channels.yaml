# The radars and targets of three-radar.yaml, radar 2 a combined radar
# whose PSR and SSR / Mode S channels are estimated apart (channels:
# separate): its SSR channel has three-radar's radar 2 biases, its PSR
# channel its own (range offset 250 m against 1000 m, gain 0.1 % against
# 0.4 %, azimuth 4 mrad against 14 mrad). Of radar 2's plots 30 % are
# PSR-only detections (PSR channel), 20 % SSR-only and 50 % combined (SSR
# channel); radars 1 and 3 are one sensor each, as in three-radar.yaml.
name: three-radar-channels
duration_s: 900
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
    channels: separate
    psr_bias: {range_offset_m: 250.0, range_gain: 0.001, azimuth_offset_rad: 0.004}
    detections: {psr_only: 0.3, ssr_only: 0.2}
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
  # West, north-east, east, then south-east: 253 km.
  - id: 201
    speed_mps: 280
    altitude_m: 6000
    waypoints: [[45.0, 15.5], [45.55, 16.3], [45.55, 17.2], [44.8, 17.8]]
  # North to south, zigzagging through the triangle: 246 km.
  - id: 202
    speed_mps: 270
    altitude_m: 8000
    waypoints: [[46.3, 16.5], [45.5, 17.0], [44.6, 16.7], [44.3, 17.1]]
  # East to west along the southern side, then north-west: 225 km.
  - id: 203
    speed_mps: 250
    altitude_m: 5000
    waypoints: [[45.3, 18.4], [45.2, 17.0], [45.5, 15.6]]
  # South-west to north, then east past radar 3: 249 km.
  - id: 204
    speed_mps: 275
    altitude_m: 7000
    waypoints: [[44.5, 15.9], [45.3, 16.4], [46.1, 16.9], [46.2, 17.6]]
  # A closed circuit around the centre of the triangle: 230 km.
  - id: 205
    speed_mps: 255
    altitude_m: 6000
    waypoints: [[45.3, 16.3], [45.7, 16.8], [45.3, 17.3], [44.9, 16.8], [45.25, 16.35]]
