# The three radars and six manoeuvring targets of three-radar-turning.yaml,
# with clocks that are off: radar 1 stamps its plots 0.3 s late, radar 3
# 0.2 s early, and radar 2's clock drifts by 0.01 s an hour from 0.
# At 250 m/s, 0.3 s is 75 m along the track: as large as the range offsets,
# and absorbed into them unless the time offsets are estimated
# (`radbias estimate --time-offset`). The offsets are relative: the mean of
# the three is 0.033 s, so against the mean they are 0.267, -0.033 (plus
# radar 2's drift) and -0.233 s.
name: three-radar-clocks
duration_s: 1200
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
    bias: {range_offset_m: 1000.0, range_gain: 0.005, azimuth_offset_rad: 0.0087, time_offset_s: 0.3}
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
    drift_per_hour: {time_offset_s: 0.01}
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
    bias: {range_offset_m: -600.0, range_gain: 0.003, azimuth_offset_rad: -0.0105, time_offset_s: -0.2}
targets:
  # North, east, then south: two 93 deg right turns, north of the base of
  # the triangle.
  - id: 301
    speed_mps: 250
    altitude_m: 6000
    waypoints: [[44.95, 15.65], [45.65, 15.6], [45.65, 17.2], [45.0, 17.15]]
  # North-north-east, then a 125 deg right turn to the south-east.
  - id: 302
    speed_mps: 260
    altitude_m: 7000
    waypoints: [[44.45, 16.3], [45.5, 16.6], [44.85, 17.45]]
  # Straight, north-west to south-east across the triangle, at 8 km.
  - id: 303
    speed_mps: 270
    altitude_m: 8000
    waypoints: [[46.2, 16.1], [44.5, 17.5]]
  # S-turns west to east.
  - id: 304
    speed_mps: 240
    altitude_m: 5000
    waypoints: [[45.3, 15.3], [45.05, 16.3], [45.6, 16.95], [45.25, 18.0]]
  # A three-quarter circuit around the centre of the triangle: three 90 deg
  # right turns.
  - id: 305
    speed_mps: 230
    altitude_m: 6500
    waypoints: [[45.1, 16.35], [45.75, 16.35], [45.75, 17.25], [45.2, 17.25], [45.2, 16.7]]
  # A turboprop at 15 deg bank: north-east, then an 86 deg right turn.
  - id: 306
    speed_mps: 150
    altitude_m: 4500
    bank_deg: 15
    waypoints: [[44.65, 15.9], [45.3, 16.75], [44.9, 17.45]]
