{radars: [{id: 3, name: "a \"q\" \x01", lat_deg: 90, lon_deg: -180, height_m: 0, sigma_range_m: 1e-300, sigma_elevation_rad: 1, sigma_azimuth_rad: 1, scan_period_s: 12}]}
