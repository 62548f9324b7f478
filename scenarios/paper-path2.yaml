# The paper's path 2 (method.md section 6, its Table 1): the poorly observed
# flight. The radars of paper-path1.yaml and one target at 6 km that crosses
# the common coverage once, diagonally, in a straight line: it is seen from
# a narrow range of bearings by each radar, at long range most of the time,
# and never near a site, so range offset and range gain are hard to separate.
#
# Measured (40 runs of `radbias montecarlo --methods wls,ml`): Cramer-Rao
# bound drb 162 / 98 m, drg 0.155 / 0.111 %, da 0.74 / 0.91 mrad, against
# 20.6 / 20.4 m, 0.021 / 0.021 %, 0.42 / 0.41 mrad on path 1; the paper's
# path 2 spread was 57 / 48 m, 0.14 / 0.14 %, 0.9 / 1.0 mrad. The literal
# reading of method.md, a flight radially away beyond one site, is
# paper-path2-radial.yaml: its range biases are all but unobservable.
name: paper-path2
duration_s: 1100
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
  # A straight diagonal crossing of the common coverage, north-west to
  # south-east, past the middle of the baseline at 200 m/s: 235 km.
  - id: 1
    speed_mps: 200
    altitude_m: 6000
    start_time_s: 0
    waypoints: [[45.7, 15.9], [44.4, 17.9]]
