radars:
  - id: 1
    name: "west"
    lat_deg: 45.0
    lon_deg: 16.0
    height_m: 100.0
    sigma_range_m: 100.0
    sigma_elevation_rad: 0.0087
    sigma_azimuth_rad: 0.0087
    scan_period_s: 2.0
  - id: 2
    name: "east"
    lat_deg: 45.0
    lon_deg: 17.6
    height_m: 150.0
    sigma_range_m: 100.0
    sigma_elevation_rad: 0.0087
    sigma_azimuth_rad: 0.0087
    scan_period_s: 2.0
