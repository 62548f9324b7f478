# The three radars, clocks and six manoeuvring targets of
# three-radar-clocks.yaml (radar 1 stamps 0.3 s late, radar 3 0.2 s early,
# radar 2's clock drifts 0.01 s an hour), with ADS-B: the absolute reference
# that radar-to-radar differences lack. Four targets broadcast sound ADS-B
# every second (301 NACp 8, 302 and 304 NACp 9, 303 NACp 10: horizontal
# sigmas of 37.8, 12.3 and 4.1 m per axis, 15 m vertically), 305 is not
# equipped, and 306's transponder is faulty: it announces NACp 9 but its GNSS
# position is 2.5 km north of the aircraft (bad GNSS or spoofing), which
# every radar contradicts and an estimator must refuse. The addresses are
# the target ids, as the plots' target ids, and the ground station is
# SAC 0 SIC 250. The radar plots are those of three-radar-clocks.yaml,
# bit for bit, for every seed: ADS-B has random streams of its own.
name: three-radar-adsb
duration_s: 1200
seed: 1
adsb_station: {sac: 0, sic: 250}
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
    adsb: {nacp: 8, interval_s: 1.0}
  # North-north-east, then a 125 deg right turn to the south-east.
  - id: 302
    speed_mps: 260
    altitude_m: 7000
    waypoints: [[44.45, 16.3], [45.5, 16.6], [44.85, 17.45]]
    adsb: {nacp: 9, interval_s: 1.0}
  # Straight, north-west to south-east across the triangle, at 8 km.
  - id: 303
    speed_mps: 270
    altitude_m: 8000
    waypoints: [[46.2, 16.1], [44.5, 17.5]]
    adsb: {nacp: 10, interval_s: 1.0}
  # S-turns west to east.
  - id: 304
    speed_mps: 240
    altitude_m: 5000
    waypoints: [[45.3, 15.3], [45.05, 16.3], [45.6, 16.95], [45.25, 18.0]]
    adsb: {nacp: 9, interval_s: 1.0}
  # A three-quarter circuit around the centre of the triangle: three 90 deg
  # right turns. No ADS-B.
  - id: 305
    speed_mps: 230
    altitude_m: 6500
    waypoints: [[45.1, 16.35], [45.75, 16.35], [45.75, 17.25], [45.2, 17.25], [45.2, 16.7]]
  # A turboprop at 15 deg bank: north-east, then an 86 deg right turn. Its
  # ADS-B is 2.5 km north of it.
  - id: 306
    speed_mps: 150
    altitude_m: 4500
    bank_deg: 15
    waypoints: [[44.65, 15.9], [45.3, 16.75], [44.9, 17.45]]
    adsb: {nacp: 9, interval_s: 1.0, fault: {north_m: 2500.0}}
