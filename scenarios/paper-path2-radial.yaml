# An extreme of the paper's path 2 (method.md section 6): the flight that
# method.md calls poorly observed, taken literally. The radars of paper-path1.yaml and one target at 6 km that runs
# radially away beyond radar 2 on the extension of the baseline (the WGS-84
# geodesic through both sites), from 10 to 120 km beyond radar 2: radar 1
# sees it at a bearing of 89.4 deg, radar 2 at 90.6 deg, all the time. A
# turboprop at 120 m/s, so that the 110 km inside radar 1's 250 km take as
# long (916 s) and give about as many plots as path 1.
# paper-path2.yaml is the path 2 of the results: this one is so poorly
# observed that the synchronised methods do not converge to the truth.
#
# Measured (seed 1; scenarios/README.md): 897 observations, Deg(scaled)
# 4.6e-7 (path 1: 0.023), Deg(raw) 1.2e-16 (path 1: 9.2e-12); Cramer-Rao
# bound drb 3527 / 436 m, drg 2.6 / 2.6 %, da 1.2 / 3.6 mrad. Seen along one
# line, a range gain common to both radars and the range offsets that it
# implies (drb1 - drb2 = -drg * baseline) change no observation except
# through the elevations: the range biases are all but unobservable, far
# more so than in the paper's path 2.
name: paper-path2-radial
duration_s: 950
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
  - id: 1
    speed_mps: 120
    altitude_m: 6000
    start_time_s: 0
    waypoints: [[44.99904, 17.72682], [44.97920, 19.12140]]
