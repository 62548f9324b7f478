radars:
  - id: 1
    name: north
    lat_deg: 45.0
    lon_deg: 16.0
    height_m: 100.0
    sigma_range_m: 100.0
    sigma_elevation_rad: 0.0087
    sigma_azimuth_rad: 0.0087
    scan_period_s: 2.0
  - id: 0x0102
    lat_deg: -33.5
    lon_deg: +200.25
    height_m: -20.5
    sigma_range_m: 50.0
    sigma_elevation_rad: 0.001
    sigma_azimuth_rad: 0.002
    scan_period_s: 4.8
