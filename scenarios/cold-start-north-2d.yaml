# The cold start of cold-start-north.yaml seen by 2D radars, as most
# surveillance radars are (Mode S, no elevation): the same sites, scans,
# noisy azimuths, few aircraft and north crossings, each plot's height from
# the target's Mode C with 25 m of noise, and every Mode C 60 m above the
# target's height over the ellipsoid (a nuisance per target). The heights
# tie the range biases to the targets' altitude offsets, which is what a
# window that cuts a trajectory into segments must not lose.
name: cold-start-north-2d
duration_s: 1800
seed: 1
altitude_offset_m: 60.0
radars:
  - id: 1
    name: west
    lat_deg: 45.0
    lon_deg: 16.0
    height_m: 120.0
    sigma_range_m: 80.0
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.006
    scan_period_s: 4.0
    scan_phase_s: 0.0
    max_range_m: 200000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 600.0, range_gain: 0.004, azimuth_offset_rad: 0.0063}
  - id: 2
    name: east
    lat_deg: 45.0
    lon_deg: 17.4
    height_m: 200.0
    sigma_range_m: 100.0
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.0075
    scan_period_s: 4.5
    scan_phase_s: 1.3
    max_range_m: 200000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -400.0, range_gain: 0.003, azimuth_offset_rad: 0.0117}
  - id: 3
    name: north
    lat_deg: 45.8
    lon_deg: 16.7
    height_m: 350.0
    sigma_range_m: 120.0
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.009
    scan_period_s: 5.0
    scan_phase_s: 2.2
    max_range_m: 200000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 900.0, range_gain: -0.002, azimuth_offset_rad: -0.008}
targets:
  # West to east 35 km north of radars 1 and 2: both see its azimuth wrap.
  - id: 401
    speed_mps: 240
    altitude_m: 9000
    waypoints: [[45.32, 15.0], [45.32, 18.4]]
  # East to west 20 km north of both, then away to the north-west.
  - id: 402
    speed_mps: 230
    altitude_m: 7000
    start_time_s: 60
    waypoints: [[45.18, 18.3], [45.18, 15.6], [45.9, 15.3]]
  # North to south, between radars 1 and 2.
  - id: 403
    speed_mps: 250
    altitude_m: 8000
    start_time_s: 300
    waypoints: [[46.4, 16.9], [44.4, 16.6]]
  # A loop round radar 3, crossing north of radar 1 on its way back.
  - id: 404
    speed_mps: 220
    altitude_m: 6000
    start_time_s: 700
    waypoints: [[45.4, 15.7], [46.2, 16.2], [46.2, 17.3], [45.5, 17.2], [45.4, 15.9], [45.6, 15.2]]
  # South of radars 1 and 2, east to west.
  - id: 405
    speed_mps: 245
    altitude_m: 10000
    start_time_s: 1000
    waypoints: [[44.6, 18.0], [44.7, 15.4]]
