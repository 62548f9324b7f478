# The 2D network of three-radar-2d.yaml with every radar's clock 0.5 s late
# (a clock error common to all radars, which radar-to-radar differences
# cannot see) and ADS-B: 201-204 broadcast sound ADS-B every second (NACp 9,
# 8, 10, 9), 205's transponder is faulty (NACp 9 announced, its position
# 2.5 km north of the aircraft). Against ADS-B the offsets are absolute: the
# service must find +0.5 s on each radar and refuse 205
# (tests/service/service_adsb_test.cpp). The ground station is SAC 0 SIC
# 250; the addresses are the target ids.
name: three-radar-2d-adsb
duration_s: 900
seed: 1
adsb_station: {sac: 0, sic: 250}
# Every target's Mode C reads 40 m above its height over the ellipsoid (the
# geoid and a warm day); the estimators take it as a nuisance per target.
altitude_offset_m: 40.0
radars:
  - id: 1
    name: south-west
    lat_deg: 45.0
    lon_deg: 16.0
    height_m: 100.0
    sigma_range_m: 100.0
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.0087
    scan_period_s: 2.0
    scan_phase_s: 0.0
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 1000.0, range_gain: 0.005, azimuth_offset_rad: 0.0087, time_offset_s: 0.5}
  - id: 2
    name: south-east
    lat_deg: 45.0
    lon_deg: 17.6
    height_m: 150.0
    sigma_range_m: 100.0
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.0087
    scan_period_s: 2.0
    scan_phase_s: 0.7
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 1000.0, range_gain: 0.004, azimuth_offset_rad: 0.014, time_offset_s: 0.5}
  - id: 3
    name: north
    lat_deg: 45.95
    lon_deg: 16.8
    height_m: 300.0
    sigma_range_m: 100.0
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.0087
    scan_period_s: 4.0
    scan_phase_s: 1.9
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -600.0, range_gain: 0.003, azimuth_offset_rad: -0.0105, time_offset_s: 0.5}
targets:
  # West, north-east, east, then south-east: 253 km.
  - id: 201
    speed_mps: 280
    altitude_m: 6000
    waypoints: [[45.0, 15.5], [45.55, 16.3], [45.55, 17.2], [44.8, 17.8]]
    adsb: {nacp: 9, interval_s: 1.0}
  # North to south, zigzagging through the triangle: 246 km.
  - id: 202
    speed_mps: 270
    altitude_m: 8000
    waypoints: [[46.3, 16.5], [45.5, 17.0], [44.6, 16.7], [44.3, 17.1]]
    adsb: {nacp: 8, interval_s: 1.0}
  # East to west along the southern side, then north-west: 225 km.
  - id: 203
    speed_mps: 250
    altitude_m: 5000
    waypoints: [[45.3, 18.4], [45.2, 17.0], [45.5, 15.6]]
    adsb: {nacp: 10, interval_s: 1.0}
  # South-west to north, then east past radar 3: 249 km.
  - id: 204
    speed_mps: 275
    altitude_m: 7000
    waypoints: [[44.5, 15.9], [45.3, 16.4], [46.1, 16.9], [46.2, 17.6]]
    adsb: {nacp: 9, interval_s: 1.0}
  # A closed circuit around the centre of the triangle: 230 km.
  - id: 205
    speed_mps: 255
    altitude_m: 6000
    waypoints: [[45.3, 16.3], [45.7, 16.8], [45.3, 17.3], [44.9, 16.8], [45.25, 16.35]]
    adsb: {nacp: 9, interval_s: 1.0, fault: {north_m: 2500.0}}
