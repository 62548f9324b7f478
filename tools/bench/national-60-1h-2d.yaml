# A national network: 60 radars on a 10 x 6 grid of sites about 150 km apart
# (each moved by up to 10 km), 1312 flights over 3600 s at 6-12 km and
# 200-260 m/s, 265 of them with 2-4 turns. Generated, not edited by hand:
#   python3 scenarios/make-national.py --columns 10 --rows 6 --flights 1312 --duration-s 3600 --2d --name national-60-1h-2d --out tools/bench/national-60-1h-2d.yaml
# Every radar 2D (no elevation: plots at their target's Mode C height, 25 m
# noise); every flight's Mode C -150..150 m off its true height.
name: national-60-1h-2d
duration_s: 3600
seed: 24
radars:
  - id: 1
    name: r1-c1
    lat_deg: 44.06112
    lon_deg: 6.05309
    height_m: 235.5
    sigma_range_m: 80.0
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00641
    scan_period_s: 4.8
    scan_phase_s: 3.388
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -503.2, range_gain: 0.000752, azimuth_offset_rad: -0.00321}
  - id: 2
    name: r1-c2
    lat_deg: 44.08776
    lon_deg: 7.96676
    height_m: 73.9
    sigma_range_m: 80.1
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00759
    scan_period_s: 4
    scan_phase_s: 2.727
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 576.5, range_gain: -0.000719, azimuth_offset_rad: 0.00522}
  - id: 3
    name: r1-c3
    lat_deg: 43.96886
    lon_deg: 9.66502
    height_m: 113.3
    sigma_range_m: 108.9
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00174
    scan_period_s: 5
    scan_phase_s: 1.069
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 547.4, range_gain: -0.000380, azimuth_offset_rad: -0.00433}
  - id: 4
    name: r1-c4
    lat_deg: 44.05740
    lon_deg: 11.70070
    height_m: 780.8
    sigma_range_m: 86.0
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00816
    scan_period_s: 6
    scan_phase_s: 0.562
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 492.3, range_gain: -0.000392, azimuth_offset_rad: -0.00435}
  - id: 5
    name: r1-c5
    lat_deg: 43.93369
    lon_deg: 13.61968
    height_m: 270.5
    sigma_range_m: 100.5
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00723
    scan_period_s: 8
    scan_phase_s: 0.676
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -230.5, range_gain: -0.000452, azimuth_offset_rad: 0.00302}
  - id: 6
    name: r1-c6
    lat_deg: 44.05965
    lon_deg: 15.36875
    height_m: 708.3
    sigma_range_m: 114.6
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00396
    scan_period_s: 5
    scan_phase_s: 4.430
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 116.9, range_gain: 0.000733, azimuth_offset_rad: 0.00324}
  - id: 7
    name: r1-c7
    lat_deg: 43.91681
    lon_deg: 17.31785
    height_m: 654.7
    sigma_range_m: 118.7
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00565
    scan_period_s: 5
    scan_phase_s: 2.048
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 519.1, range_gain: 0.000373, azimuth_offset_rad: 0.00173}
  - id: 8
    name: r1-c8
    lat_deg: 43.92147
    lon_deg: 19.18831
    height_m: 594.9
    sigma_range_m: 71.0
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00541
    scan_period_s: 8
    scan_phase_s: 5.537
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 300.1, range_gain: 0.000915, azimuth_offset_rad: 0.00325}
  - id: 9
    name: r1-c9
    lat_deg: 43.97687
    lon_deg: 21.04689
    height_m: 663.1
    sigma_range_m: 93.8
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00483
    scan_period_s: 12
    scan_phase_s: 0.817
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -522.5, range_gain: -0.000951, azimuth_offset_rad: -0.00188}
  - id: 10
    name: r1-c10
    lat_deg: 44.05836
    lon_deg: 22.76490
    height_m: 249.2
    sigma_range_m: 71.4
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00502
    scan_period_s: 4
    scan_phase_s: 0.733
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 496.9, range_gain: -0.000878, azimuth_offset_rad: -0.00170}
  - id: 11
    name: r2-c1
    lat_deg: 45.27321
    lon_deg: 6.00102
    height_m: 494.2
    sigma_range_m: 101.3
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00644
    scan_period_s: 12
    scan_phase_s: 11.027
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 424.2, range_gain: 0.000926, azimuth_offset_rad: -0.00271}
  - id: 12
    name: r2-c2
    lat_deg: 45.28664
    lon_deg: 7.79807
    height_m: 424.8
    sigma_range_m: 90.4
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00762
    scan_period_s: 4.8
    scan_phase_s: 3.078
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -224.6, range_gain: 0.000986, azimuth_offset_rad: -0.00560}
  - id: 13
    name: r2-c3
    lat_deg: 45.29284
    lon_deg: 9.74101
    height_m: 883.5
    sigma_range_m: 103.8
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00395
    scan_period_s: 6
    scan_phase_s: 4.558
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -531.4, range_gain: -0.000252, azimuth_offset_rad: -0.00466}
  - id: 14
    name: r2-c4
    lat_deg: 45.30117
    lon_deg: 11.55751
    height_m: 454.4
    sigma_range_m: 107.3
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00793
    scan_period_s: 5
    scan_phase_s: 1.320
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 572.8, range_gain: 0.000946, azimuth_offset_rad: -0.00272}
  - id: 15
    name: r2-c5
    lat_deg: 45.31184
    lon_deg: 13.52539
    height_m: 359.8
    sigma_range_m: 83.7
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00836
    scan_period_s: 4.8
    scan_phase_s: 2.442
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 137.5, range_gain: 0.000500, azimuth_offset_rad: 0.00279}
  - id: 16
    name: r2-c6
    lat_deg: 45.36056
    lon_deg: 15.36370
    height_m: 78.7
    sigma_range_m: 79.8
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00706
    scan_period_s: 4.8
    scan_phase_s: 3.738
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -391.6, range_gain: 0.000982, azimuth_offset_rad: -0.00279}
  - id: 17
    name: r2-c7
    lat_deg: 45.37511
    lon_deg: 17.36391
    height_m: 802.7
    sigma_range_m: 101.0
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00659
    scan_period_s: 8
    scan_phase_s: 1.255
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 243.8, range_gain: -0.000356, azimuth_offset_rad: -0.00291}
  - id: 18
    name: r2-c8
    lat_deg: 45.41107
    lon_deg: 19.00615
    height_m: 461.1
    sigma_range_m: 70.3
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00500
    scan_period_s: 4.8
    scan_phase_s: 4.607
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 169.7, range_gain: -0.000858, azimuth_offset_rad: 0.00574}
  - id: 19
    name: r2-c9
    lat_deg: 45.37603
    lon_deg: 21.02878
    height_m: 582.3
    sigma_range_m: 80.8
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00702
    scan_period_s: 5
    scan_phase_s: 4.807
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -271.5, range_gain: 0.000308, azimuth_offset_rad: 0.00581}
  - id: 20
    name: r2-c10
    lat_deg: 45.35961
    lon_deg: 22.99754
    height_m: 508.5
    sigma_range_m: 88.4
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00682
    scan_period_s: 6
    scan_phase_s: 4.004
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -592.9, range_gain: -0.000583, azimuth_offset_rad: -0.00574}
  - id: 21
    name: r3-c1
    lat_deg: 46.63294
    lon_deg: 6.09417
    height_m: 478.7
    sigma_range_m: 101.8
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00680
    scan_period_s: 4
    scan_phase_s: 3.339
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 387.8, range_gain: -0.000100, azimuth_offset_rad: 0.00410}
  - id: 22
    name: r3-c2
    lat_deg: 46.63688
    lon_deg: 7.78219
    height_m: 286.9
    sigma_range_m: 127.4
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00240
    scan_period_s: 10
    scan_phase_s: 4.341
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 577.6, range_gain: -0.000530, azimuth_offset_rad: -0.00531}
  - id: 23
    name: r3-c3
    lat_deg: 46.69861
    lon_deg: 9.73416
    height_m: 715.7
    sigma_range_m: 83.9
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00233
    scan_period_s: 10
    scan_phase_s: 1.116
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -163.2, range_gain: 0.000228, azimuth_offset_rad: -0.00278}
  - id: 24
    name: r3-c4
    lat_deg: 46.68194
    lon_deg: 11.65763
    height_m: 623.4
    sigma_range_m: 119.2
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00299
    scan_period_s: 5
    scan_phase_s: 0.500
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 491.8, range_gain: -0.000641, azimuth_offset_rad: -0.00540}
  - id: 25
    name: r3-c5
    lat_deg: 46.68100
    lon_deg: 13.43467
    height_m: 766.7
    sigma_range_m: 106.8
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00233
    scan_period_s: 4.8
    scan_phase_s: 0.157
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 590.5, range_gain: 0.000490, azimuth_offset_rad: 0.00541}
  - id: 26
    name: r3-c6
    lat_deg: 46.74001
    lon_deg: 15.32220
    height_m: 564.1
    sigma_range_m: 93.5
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00810
    scan_period_s: 8
    scan_phase_s: 7.809
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -509.5, range_gain: -0.000837, azimuth_offset_rad: -0.00108}
  - id: 27
    name: r3-c7
    lat_deg: 46.74710
    lon_deg: 17.32349
    height_m: 803.7
    sigma_range_m: 129.6
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00173
    scan_period_s: 10
    scan_phase_s: 2.539
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -397.9, range_gain: 0.000253, azimuth_offset_rad: -0.00389}
  - id: 28
    name: r3-c8
    lat_deg: 46.62980
    lon_deg: 19.15034
    height_m: 684.7
    sigma_range_m: 89.7
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00728
    scan_period_s: 5
    scan_phase_s: 2.833
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 430.6, range_gain: -0.000703, azimuth_offset_rad: -0.00583}
  - id: 29
    name: r3-c9
    lat_deg: 46.73772
    lon_deg: 21.09378
    height_m: 376.5
    sigma_range_m: 125.5
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00457
    scan_period_s: 6
    scan_phase_s: 2.413
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -253.8, range_gain: 0.000976, azimuth_offset_rad: 0.00158}
  - id: 30
    name: r3-c10
    lat_deg: 46.64229
    lon_deg: 22.82178
    height_m: 893.8
    sigma_range_m: 108.0
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00607
    scan_period_s: 12
    scan_phase_s: 0.312
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -393.7, range_gain: -0.000708, azimuth_offset_rad: -0.00378}
  - id: 31
    name: r4-c1
    lat_deg: 48.13036
    lon_deg: 6.01245
    height_m: 246.2
    sigma_range_m: 83.7
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00814
    scan_period_s: 8
    scan_phase_s: 4.552
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -415.6, range_gain: -0.000923, azimuth_offset_rad: 0.00439}
  - id: 32
    name: r4-c2
    lat_deg: 48.12171
    lon_deg: 7.80101
    height_m: 392.9
    sigma_range_m: 70.1
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00384
    scan_period_s: 12
    scan_phase_s: 1.532
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 520.7, range_gain: -0.000355, azimuth_offset_rad: 0.00276}
  - id: 33
    name: r4-c3
    lat_deg: 48.00226
    lon_deg: 9.74359
    height_m: 747.1
    sigma_range_m: 89.8
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00520
    scan_period_s: 4
    scan_phase_s: 1.817
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 537.1, range_gain: -0.000962, azimuth_offset_rad: -0.00479}
  - id: 34
    name: r4-c4
    lat_deg: 47.96979
    lon_deg: 11.51260
    height_m: 767.1
    sigma_range_m: 95.5
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00582
    scan_period_s: 12
    scan_phase_s: 3.120
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -154.0, range_gain: -0.000997, azimuth_offset_rad: -0.00248}
  - id: 35
    name: r4-c5
    lat_deg: 47.97141
    lon_deg: 13.57190
    height_m: 121.9
    sigma_range_m: 108.0
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00645
    scan_period_s: 8
    scan_phase_s: 6.376
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 526.1, range_gain: 0.000483, azimuth_offset_rad: 0.00455}
  - id: 36
    name: r4-c6
    lat_deg: 47.98371
    lon_deg: 15.28047
    height_m: 290.9
    sigma_range_m: 79.4
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00255
    scan_period_s: 5
    scan_phase_s: 3.177
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 231.7, range_gain: 0.000250, azimuth_offset_rad: 0.00484}
  - id: 37
    name: r4-c7
    lat_deg: 47.98653
    lon_deg: 17.24332
    height_m: 387.2
    sigma_range_m: 75.7
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00167
    scan_period_s: 6
    scan_phase_s: 1.561
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 446.5, range_gain: -0.000751, azimuth_offset_rad: -0.00427}
  - id: 38
    name: r4-c8
    lat_deg: 47.99897
    lon_deg: 19.17430
    height_m: 166.6
    sigma_range_m: 79.8
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00472
    scan_period_s: 12
    scan_phase_s: 1.068
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 428.3, range_gain: -0.000271, azimuth_offset_rad: -0.00106}
  - id: 39
    name: r4-c9
    lat_deg: 47.96864
    lon_deg: 21.03424
    height_m: 69.1
    sigma_range_m: 94.0
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00845
    scan_period_s: 4
    scan_phase_s: 0.444
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -520.6, range_gain: -0.000196, azimuth_offset_rad: -0.00311}
  - id: 40
    name: r4-c10
    lat_deg: 48.01664
    lon_deg: 22.76617
    height_m: 883.9
    sigma_range_m: 117.7
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00255
    scan_period_s: 12
    scan_phase_s: 11.128
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 195.1, range_gain: -0.000283, azimuth_offset_rad: 0.00293}
  - id: 41
    name: r5-c1
    lat_deg: 49.46116
    lon_deg: 5.94822
    height_m: 250.2
    sigma_range_m: 104.1
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00583
    scan_period_s: 10
    scan_phase_s: 9.697
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 560.9, range_gain: -0.000415, azimuth_offset_rad: 0.00333}
  - id: 42
    name: r5-c2
    lat_deg: 49.41027
    lon_deg: 7.98962
    height_m: 191.2
    sigma_range_m: 93.6
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00514
    scan_period_s: 5
    scan_phase_s: 3.234
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 264.1, range_gain: 0.000402, azimuth_offset_rad: -0.00328}
  - id: 43
    name: r5-c3
    lat_deg: 49.41173
    lon_deg: 9.80813
    height_m: 604.5
    sigma_range_m: 75.5
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00593
    scan_period_s: 4
    scan_phase_s: 1.736
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -281.8, range_gain: 0.000381, azimuth_offset_rad: 0.00547}
  - id: 44
    name: r5-c4
    lat_deg: 49.35913
    lon_deg: 11.59423
    height_m: 861.1
    sigma_range_m: 101.1
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00591
    scan_period_s: 8
    scan_phase_s: 7.414
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 119.6, range_gain: -0.000288, azimuth_offset_rad: 0.00259}
  - id: 45
    name: r5-c5
    lat_deg: 49.43806
    lon_deg: 13.51742
    height_m: 186.8
    sigma_range_m: 72.5
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00615
    scan_period_s: 4.8
    scan_phase_s: 3.278
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 460.9, range_gain: 0.000668, azimuth_offset_rad: -0.00579}
  - id: 46
    name: r5-c6
    lat_deg: 49.30733
    lon_deg: 15.33604
    height_m: 481.9
    sigma_range_m: 102.5
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00640
    scan_period_s: 4.8
    scan_phase_s: 2.269
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 429.1, range_gain: 0.000876, azimuth_offset_rad: -0.00421}
  - id: 47
    name: r5-c7
    lat_deg: 49.47072
    lon_deg: 17.24417
    height_m: 860.7
    sigma_range_m: 89.5
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00331
    scan_period_s: 4.8
    scan_phase_s: 3.612
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 477.5, range_gain: 0.000845, azimuth_offset_rad: 0.00163}
  - id: 48
    name: r5-c8
    lat_deg: 49.41243
    lon_deg: 19.02963
    height_m: 530.6
    sigma_range_m: 83.9
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00809
    scan_period_s: 6
    scan_phase_s: 4.226
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 590.6, range_gain: -0.000110, azimuth_offset_rad: 0.00308}
  - id: 49
    name: r5-c9
    lat_deg: 49.41938
    lon_deg: 21.02769
    height_m: 321.4
    sigma_range_m: 123.1
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00473
    scan_period_s: 4
    scan_phase_s: 3.102
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -407.0, range_gain: -0.000889, azimuth_offset_rad: 0.00442}
  - id: 50
    name: r5-c10
    lat_deg: 49.35860
    lon_deg: 22.81971
    height_m: 596.3
    sigma_range_m: 87.2
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00662
    scan_period_s: 6
    scan_phase_s: 4.758
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 495.8, range_gain: -0.000368, azimuth_offset_rad: -0.00163}
  - id: 51
    name: r6-c1
    lat_deg: 50.73224
    lon_deg: 5.91151
    height_m: 89.9
    sigma_range_m: 120.3
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00837
    scan_period_s: 4
    scan_phase_s: 1.767
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -569.0, range_gain: 0.000630, azimuth_offset_rad: -0.00319}
  - id: 52
    name: r6-c2
    lat_deg: 50.78776
    lon_deg: 7.90022
    height_m: 579.4
    sigma_range_m: 88.8
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00185
    scan_period_s: 12
    scan_phase_s: 1.402
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 482.7, range_gain: 0.000925, azimuth_offset_rad: 0.00513}
  - id: 53
    name: r6-c3
    lat_deg: 50.78137
    lon_deg: 9.79530
    height_m: 148.1
    sigma_range_m: 76.4
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00396
    scan_period_s: 12
    scan_phase_s: 10.487
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 477.8, range_gain: -0.000998, azimuth_offset_rad: 0.00193}
  - id: 54
    name: r6-c4
    lat_deg: 50.78152
    lon_deg: 11.58012
    height_m: 594.8
    sigma_range_m: 112.6
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00256
    scan_period_s: 5
    scan_phase_s: 3.634
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 552.5, range_gain: 0.000954, azimuth_offset_rad: -0.00114}
  - id: 55
    name: r6-c5
    lat_deg: 50.76939
    lon_deg: 13.60251
    height_m: 475.6
    sigma_range_m: 87.7
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00470
    scan_period_s: 10
    scan_phase_s: 0.897
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 380.3, range_gain: 0.000892, azimuth_offset_rad: 0.00191}
  - id: 56
    name: r6-c6
    lat_deg: 50.67632
    lon_deg: 15.34978
    height_m: 495.1
    sigma_range_m: 117.8
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00577
    scan_period_s: 4.8
    scan_phase_s: 2.410
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 345.5, range_gain: 0.000584, azimuth_offset_rad: 0.00345}
  - id: 57
    name: r6-c7
    lat_deg: 50.70385
    lon_deg: 17.17509
    height_m: 412.1
    sigma_range_m: 113.6
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00297
    scan_period_s: 8
    scan_phase_s: 0.739
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 494.1, range_gain: -0.000806, azimuth_offset_rad: 0.00234}
  - id: 58
    name: r6-c8
    lat_deg: 50.71800
    lon_deg: 19.16717
    height_m: 774.7
    sigma_range_m: 118.2
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00393
    scan_period_s: 8
    scan_phase_s: 5.872
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -455.6, range_gain: 0.000879, azimuth_offset_rad: -0.00505}
  - id: 59
    name: r6-c9
    lat_deg: 50.74213
    lon_deg: 20.88873
    height_m: 731.0
    sigma_range_m: 111.9
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00760
    scan_period_s: 5
    scan_phase_s: 1.320
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: -137.9, range_gain: 0.000750, azimuth_offset_rad: 0.00519}
  - id: 60
    name: r6-c10
    lat_deg: 50.66287
    lon_deg: 22.77363
    height_m: 697.7
    sigma_range_m: 98.7
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00211
    scan_period_s: 4.8
    scan_phase_s: 0.890
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 504.9, range_gain: 0.000292, azimuth_offset_rad: 0.00394}
targets:
  - id: 1001
    speed_mps: 259.3
    altitude_m: 8785
    altitude_offset_m: -37
    start_time_s: 2297.9
    waypoints: [[45.1328, 16.6409], [48.2644, 13.4782]]
  - id: 1002
    speed_mps: 257.0
    altitude_m: 8284
    altitude_offset_m: 128
    start_time_s: 2397.6
    waypoints: [[46.9830, 9.2464], [49.8577, 16.3468]]
  - id: 1003
    speed_mps: 254.7
    altitude_m: 7987
    altitude_offset_m: 103
    start_time_s: 1053.2
    waypoints: [[45.4138, 13.5609], [48.2498, 9.5116]]
  - id: 1004
    speed_mps: 258.0
    altitude_m: 8612
    altitude_offset_m: -86
    start_time_s: 2404.5
    waypoints: [[50.2029, 12.8904], [49.6591, 13.5249], [49.1823, 12.7792], [49.3508, 11.7694], [49.8718, 11.0945], [50.2130, 12.0106]]
  - id: 1005
    speed_mps: 231.4
    altitude_m: 10837
    altitude_offset_m: 112
    start_time_s: 1732.0
    waypoints: [[43.7522, 11.4555], [48.7616, 10.6426]]
  - id: 1006
    speed_mps: 208.6
    altitude_m: 10047
    altitude_offset_m: 41
    start_time_s: 1690.5
    waypoints: [[45.8773, 15.5791], [46.6004, 20.8407]]
  - id: 1007
    speed_mps: 254.6
    altitude_m: 8098
    altitude_offset_m: -137
    start_time_s: 280.1
    waypoints: [[44.0687, 13.6054], [45.0874, 13.5390], [45.1222, 12.0950], [44.3172, 11.2137], [43.9630, 9.8811], [44.8788, 9.2529]]
  - id: 1008
    speed_mps: 257.5
    altitude_m: 7468
    altitude_offset_m: 136
    start_time_s: 968.0
    waypoints: [[47.3792, 5.6732], [48.1370, 11.2490]]
  - id: 1009
    speed_mps: 206.7
    altitude_m: 10168
    altitude_offset_m: -73
    start_time_s: 1121.9
    waypoints: [[47.4324, 15.3698], [50.4126, 11.2124]]
  - id: 1010
    speed_mps: 253.2
    altitude_m: 9683
    altitude_offset_m: -58
    start_time_s: 908.5
    waypoints: [[46.8446, 14.3960], [48.1435, 12.3133], [47.6688, 9.5456], [48.8816, 7.3188]]
  - id: 1011
    speed_mps: 245.5
    altitude_m: 8172
    altitude_offset_m: -23
    start_time_s: 1538.1
    waypoints: [[48.5363, 9.9369], [49.0664, 17.4097]]
  - id: 1012
    speed_mps: 251.5
    altitude_m: 6029
    altitude_offset_m: 27
    start_time_s: 700.7
    waypoints: [[48.3551, 14.7200], [47.4553, 19.7385]]
  - id: 1013
    speed_mps: 215.9
    altitude_m: 6721
    altitude_offset_m: -113
    start_time_s: 2811.5
    waypoints: [[44.4648, 13.8949], [48.8977, 16.1496]]
  - id: 1014
    speed_mps: 258.0
    altitude_m: 7021
    altitude_offset_m: 56
    start_time_s: -147.5
    waypoints: [[48.8665, 8.3076], [45.0681, 9.4913]]
  - id: 1015
    speed_mps: 205.2
    altitude_m: 8592
    altitude_offset_m: 100
    start_time_s: 404.1
    waypoints: [[44.6883, 12.7903], [49.1561, 10.9359]]
  - id: 1016
    speed_mps: 244.6
    altitude_m: 10244
    altitude_offset_m: 4
    start_time_s: 748.1
    waypoints: [[44.4139, 15.9283], [48.8104, 18.2298]]
  - id: 1017
    speed_mps: 252.5
    altitude_m: 11527
    altitude_offset_m: 88
    start_time_s: -556.8
    waypoints: [[48.5482, 13.1350], [44.4179, 16.0104]]
  - id: 1018
    speed_mps: 206.4
    altitude_m: 8138
    altitude_offset_m: 37
    start_time_s: -197.4
    waypoints: [[45.9157, 17.4775], [48.3302, 11.4626]]
  - id: 1019
    speed_mps: 258.9
    altitude_m: 8141
    altitude_offset_m: 97
    start_time_s: 1504.5
    waypoints: [[48.2506, 19.9851], [47.6993, 17.9196], [48.4200, 15.9707], [48.1675, 13.7656]]
  - id: 1020
    speed_mps: 258.5
    altitude_m: 8922
    altitude_offset_m: -96
    start_time_s: 1575.4
    waypoints: [[44.6652, 6.5582], [47.2022, 12.2501]]
  - id: 1021
    speed_mps: 229.1
    altitude_m: 7172
    altitude_offset_m: -42
    start_time_s: 688.5
    waypoints: [[47.1012, 23.0345], [47.5455, 21.3190], [48.7700, 20.9833], [48.8605, 19.0978], [47.9775, 17.7756]]
  - id: 1022
    speed_mps: 255.7
    altitude_m: 10152
    altitude_offset_m: -9
    start_time_s: -287.9
    waypoints: [[49.8864, 11.9338], [45.2654, 13.6757]]
  - id: 1023
    speed_mps: 211.0
    altitude_m: 11467
    altitude_offset_m: -119
    start_time_s: 1515.2
    waypoints: [[45.9868, 15.0160], [45.8881, 9.2702]]
  - id: 1024
    speed_mps: 252.0
    altitude_m: 10222
    altitude_offset_m: 142
    start_time_s: -223.6
    waypoints: [[48.3879, 8.5064], [46.2173, 16.4832]]
  - id: 1025
    speed_mps: 216.9
    altitude_m: 11351
    altitude_offset_m: 41
    start_time_s: 153.9
    waypoints: [[46.0359, 12.5544], [49.1630, 16.5950]]
  - id: 1026
    speed_mps: 207.6
    altitude_m: 11612
    altitude_offset_m: -121
    start_time_s: 316.2
    waypoints: [[45.2528, 7.4016], [46.2313, 11.0150]]
  - id: 1027
    speed_mps: 230.9
    altitude_m: 6767
    altitude_offset_m: 25
    start_time_s: -286.0
    waypoints: [[49.9942, 8.1405], [45.5890, 11.6947]]
  - id: 1028
    speed_mps: 207.1
    altitude_m: 11171
    altitude_offset_m: -26
    start_time_s: 1841.5
    waypoints: [[46.8572, 16.8829], [46.7592, 10.8662]]
  - id: 1029
    speed_mps: 237.9
    altitude_m: 10982
    altitude_offset_m: -93
    start_time_s: -699.7
    waypoints: [[46.4865, 14.5448], [44.9144, 10.3132]]
  - id: 1030
    speed_mps: 233.0
    altitude_m: 10870
    altitude_offset_m: -102
    start_time_s: 1516.0
    waypoints: [[46.5904, 10.5558], [47.4693, 11.3763], [46.9493, 12.7051], [47.7418, 13.7031], [46.9902, 14.7681], [45.9486, 14.7935]]
  - id: 1031
    speed_mps: 244.6
    altitude_m: 10357
    altitude_offset_m: -12
    start_time_s: 266.6
    waypoints: [[49.2125, 17.5079], [45.3594, 17.2949]]
  - id: 1032
    speed_mps: 250.3
    altitude_m: 11249
    altitude_offset_m: -129
    start_time_s: 3088.8
    waypoints: [[46.4334, 15.0657], [47.3806, 22.2766]]
  - id: 1033
    speed_mps: 206.2
    altitude_m: 9144
    altitude_offset_m: 19
    start_time_s: 465.8
    waypoints: [[45.8394, 15.8658], [49.0358, 17.7423]]
  - id: 1034
    speed_mps: 228.1
    altitude_m: 11177
    altitude_offset_m: 4
    start_time_s: 1954.3
    waypoints: [[46.5800, 17.5945], [49.5043, 19.0580]]
  - id: 1035
    speed_mps: 258.8
    altitude_m: 8057
    altitude_offset_m: -112
    start_time_s: 131.2
    waypoints: [[49.8207, 13.4261], [46.5012, 14.4426]]
  - id: 1036
    speed_mps: 200.3
    altitude_m: 7269
    altitude_offset_m: 113
    start_time_s: -230.6
    waypoints: [[47.0534, 9.3162], [48.5339, 13.9739]]
  - id: 1037
    speed_mps: 200.6
    altitude_m: 11652
    altitude_offset_m: -138
    start_time_s: -528.3
    waypoints: [[46.6634, 18.2390], [47.5647, 18.1547], [47.6151, 19.4918], [47.1385, 20.6248], [47.6372, 21.7370]]
  - id: 1038
    speed_mps: 205.0
    altitude_m: 10893
    altitude_offset_m: -98
    start_time_s: 2028.8
    waypoints: [[45.2716, 13.9898], [46.4746, 8.3100]]
  - id: 1039
    speed_mps: 235.6
    altitude_m: 11479
    altitude_offset_m: 95
    start_time_s: 1649.4
    waypoints: [[48.4192, 14.4108], [47.6873, 15.4667], [46.6814, 15.6851], [46.3090, 17.0594], [47.2812, 17.4940], [48.2311, 16.9545]]
  - id: 1040
    speed_mps: 234.3
    altitude_m: 11072
    altitude_offset_m: -84
    start_time_s: 2795.7
    waypoints: [[48.0838, 16.3418], [45.0328, 19.6914]]
  - id: 1041
    speed_mps: 213.3
    altitude_m: 6012
    altitude_offset_m: -23
    start_time_s: 2737.6
    waypoints: [[48.4134, 10.4535], [49.5529, 6.6841]]
  - id: 1042
    speed_mps: 231.5
    altitude_m: 9612
    altitude_offset_m: 18
    start_time_s: 2711.5
    waypoints: [[49.6925, 19.8778], [44.9552, 20.1482]]
  - id: 1043
    speed_mps: 253.1
    altitude_m: 11114
    altitude_offset_m: -19
    start_time_s: 2493.2
    waypoints: [[44.7330, 18.7762], [45.7466, 19.0406], [45.7014, 20.5154], [46.5850, 21.2812], [46.2096, 22.6730], [45.2120, 23.0433]]
  - id: 1044
    speed_mps: 232.0
    altitude_m: 10188
    altitude_offset_m: -2
    start_time_s: 1234.4
    waypoints: [[48.9145, 11.3508], [48.2890, 12.5256], [49.0320, 13.5329], [49.7030, 12.3998], [49.2101, 11.0659], [50.0425, 10.2178]]
  - id: 1045
    speed_mps: 200.1
    altitude_m: 11020
    altitude_offset_m: 1
    start_time_s: -470.3
    waypoints: [[48.5012, 19.6844], [46.1498, 16.4065]]
  - id: 1046
    speed_mps: 233.0
    altitude_m: 6322
    altitude_offset_m: -5
    start_time_s: 3218.1
    waypoints: [[48.1514, 18.8513], [45.1573, 20.9425]]
  - id: 1047
    speed_mps: 251.1
    altitude_m: 8571
    altitude_offset_m: -133
    start_time_s: 3235.5
    waypoints: [[48.9272, 12.2195], [47.4520, 11.5418], [47.1912, 9.2984], [45.7104, 8.6697]]
  - id: 1048
    speed_mps: 212.4
    altitude_m: 10082
    altitude_offset_m: 95
    start_time_s: 975.8
    waypoints: [[45.5445, 15.8279], [48.0259, 11.6851]]
  - id: 1049
    speed_mps: 210.3
    altitude_m: 8022
    altitude_offset_m: -65
    start_time_s: 3145.6
    waypoints: [[47.0116, 13.7284], [46.9668, 20.0430]]
  - id: 1050
    speed_mps: 222.4
    altitude_m: 6957
    altitude_offset_m: -136
    start_time_s: -247.7
    waypoints: [[45.4739, 14.8849], [46.3000, 21.9586]]
  - id: 1051
    speed_mps: 209.4
    altitude_m: 9424
    altitude_offset_m: -28
    start_time_s: -679.7
    waypoints: [[48.5221, 13.8837], [46.2488, 18.2098]]
  - id: 1052
    speed_mps: 231.9
    altitude_m: 11841
    altitude_offset_m: 94
    start_time_s: 2210.7
    waypoints: [[49.2008, 18.1987], [44.8304, 17.6444]]
  - id: 1053
    speed_mps: 259.9
    altitude_m: 6754
    altitude_offset_m: 39
    start_time_s: -446.1
    waypoints: [[46.8352, 15.9394], [49.7962, 10.5315]]
  - id: 1054
    speed_mps: 257.7
    altitude_m: 10766
    altitude_offset_m: -13
    start_time_s: 976.1
    waypoints: [[46.5144, 13.7531], [49.9402, 12.1390]]
  - id: 1055
    speed_mps: 200.9
    altitude_m: 10847
    altitude_offset_m: -7
    start_time_s: 400.3
    waypoints: [[47.8745, 9.5706], [46.5384, 10.0629], [46.2935, 12.0289], [44.9223, 12.2144]]
  - id: 1056
    speed_mps: 224.0
    altitude_m: 8956
    altitude_offset_m: -84
    start_time_s: -75.0
    waypoints: [[48.4644, 17.5694], [49.2932, 9.9003]]
  - id: 1057
    speed_mps: 225.6
    altitude_m: 9750
    altitude_offset_m: 35
    start_time_s: -683.4
    waypoints: [[48.1424, 15.7584], [47.8500, 14.5966], [47.0289, 14.4119], [46.5023, 15.3496], [47.0536, 16.2568]]
  - id: 1058
    speed_mps: 214.9
    altitude_m: 8958
    altitude_offset_m: -45
    start_time_s: 2617.5
    waypoints: [[47.4079, 19.1426], [47.0094, 14.4199]]
  - id: 1059
    speed_mps: 250.4
    altitude_m: 11020
    altitude_offset_m: -131
    start_time_s: -151.9
    waypoints: [[47.9827, 15.5437], [47.5514, 17.9523], [48.2040, 20.2530], [49.5603, 21.7485]]
  - id: 1060
    speed_mps: 245.6
    altitude_m: 11739
    altitude_offset_m: -111
    start_time_s: 1311.4
    waypoints: [[47.5210, 15.9888], [44.2955, 19.5252]]
  - id: 1061
    speed_mps: 238.3
    altitude_m: 6822
    altitude_offset_m: -122
    start_time_s: -776.8
    waypoints: [[46.7375, 12.4946], [47.4568, 6.5400]]
  - id: 1062
    speed_mps: 229.9
    altitude_m: 6911
    altitude_offset_m: 55
    start_time_s: 948.6
    waypoints: [[48.4051, 16.2171], [46.4321, 11.7830]]
  - id: 1063
    speed_mps: 252.1
    altitude_m: 9269
    altitude_offset_m: 115
    start_time_s: 304.9
    waypoints: [[45.7110, 9.6817], [47.1348, 9.3170], [47.9329, 11.1029], [47.3192, 13.0454], [45.8790, 13.2307]]
  - id: 1064
    speed_mps: 222.7
    altitude_m: 8103
    altitude_offset_m: 77
    start_time_s: 2441.7
    waypoints: [[47.8655, 17.6999], [44.6460, 16.3876]]
  - id: 1065
    speed_mps: 259.8
    altitude_m: 8537
    altitude_offset_m: -84
    start_time_s: -800.5
    waypoints: [[44.8315, 22.9776], [47.8871, 15.3818]]
  - id: 1066
    speed_mps: 254.0
    altitude_m: 7893
    altitude_offset_m: -106
    start_time_s: 2791.1
    waypoints: [[49.0826, 20.8571], [47.6539, 15.2984]]
  - id: 1067
    speed_mps: 201.8
    altitude_m: 9539
    altitude_offset_m: 135
    start_time_s: 1334.2
    waypoints: [[45.8368, 14.5834], [48.8536, 11.8501]]
  - id: 1068
    speed_mps: 237.6
    altitude_m: 9998
    altitude_offset_m: -38
    start_time_s: 867.2
    waypoints: [[48.4213, 14.7950], [47.3128, 13.7500], [46.4227, 15.1590], [45.2198, 14.4092], [44.7528, 12.6764]]
  - id: 1069
    speed_mps: 232.5
    altitude_m: 6548
    altitude_offset_m: -100
    start_time_s: 2105.7
    waypoints: [[48.5380, 13.9912], [45.1386, 7.8405]]
  - id: 1070
    speed_mps: 252.5
    altitude_m: 9204
    altitude_offset_m: 21
    start_time_s: 2582.2
    waypoints: [[47.6816, 11.3963], [45.3569, 6.1307]]
  - id: 1071
    speed_mps: 255.6
    altitude_m: 11837
    altitude_offset_m: 36
    start_time_s: 3096.9
    waypoints: [[46.5983, 17.2799], [47.2983, 16.5413], [47.0705, 15.3170], [47.3686, 14.1250], [48.2297, 14.0474], [48.1664, 15.3382]]
  - id: 1072
    speed_mps: 226.1
    altitude_m: 11436
    altitude_offset_m: 12
    start_time_s: -812.1
    waypoints: [[48.8557, 11.9416], [45.7965, 15.3010]]
  - id: 1073
    speed_mps: 232.4
    altitude_m: 9423
    altitude_offset_m: -14
    start_time_s: 1891.8
    waypoints: [[46.7773, 22.4939], [44.7122, 17.3591]]
  - id: 1074
    speed_mps: 229.5
    altitude_m: 6526
    altitude_offset_m: -59
    start_time_s: 1800.2
    waypoints: [[49.6028, 10.4087], [48.5778, 10.4808], [47.7799, 11.4481], [47.5314, 12.9261], [46.5135, 12.7363]]
  - id: 1075
    speed_mps: 234.6
    altitude_m: 9107
    altitude_offset_m: -2
    start_time_s: -699.0
    waypoints: [[44.9231, 8.7084], [48.0828, 14.0954]]
  - id: 1076
    speed_mps: 235.7
    altitude_m: 8592
    altitude_offset_m: -13
    start_time_s: 2732.9
    waypoints: [[46.9459, 7.3266], [47.7687, 8.3072], [48.7471, 7.7040], [49.1742, 9.1775], [48.7658, 10.6636], [49.5543, 11.7414]]
  - id: 1077
    speed_mps: 224.0
    altitude_m: 11386
    altitude_offset_m: 54
    start_time_s: 546.6
    waypoints: [[46.2967, 19.1569], [51.0734, 16.4667]]
  - id: 1078
    speed_mps: 254.9
    altitude_m: 10083
    altitude_offset_m: -16
    start_time_s: 643.7
    waypoints: [[47.4746, 17.7666], [47.7568, 16.4244], [48.6014, 15.7795], [49.1043, 17.0005], [48.5564, 18.1753], [47.7733, 17.3746]]
  - id: 1079
    speed_mps: 259.5
    altitude_m: 9436
    altitude_offset_m: -44
    start_time_s: 1450.1
    waypoints: [[49.5404, 15.6842], [45.0884, 18.4518]]
  - id: 1080
    speed_mps: 231.8
    altitude_m: 8320
    altitude_offset_m: 146
    start_time_s: 1554.0
    waypoints: [[48.3163, 17.5716], [47.4086, 12.0360]]
  - id: 1081
    speed_mps: 202.2
    altitude_m: 8552
    altitude_offset_m: -117
    start_time_s: 3014.1
    waypoints: [[44.4885, 20.3518], [47.4332, 16.2002]]
  - id: 1082
    speed_mps: 243.2
    altitude_m: 6300
    altitude_offset_m: 77
    start_time_s: 1398.4
    waypoints: [[45.6684, 16.8968], [48.7313, 11.7632]]
  - id: 1083
    speed_mps: 202.5
    altitude_m: 9844
    altitude_offset_m: -25
    start_time_s: -370.2
    waypoints: [[45.7435, 12.7206], [46.5686, 6.7322]]
  - id: 1084
    speed_mps: 245.3
    altitude_m: 7949
    altitude_offset_m: 92
    start_time_s: 1387.1
    waypoints: [[48.9758, 14.6375], [43.5961, 12.9032]]
  - id: 1085
    speed_mps: 248.8
    altitude_m: 9098
    altitude_offset_m: 62
    start_time_s: 1131.9
    waypoints: [[47.0776, 14.7302], [46.3106, 6.8346]]
  - id: 1086
    speed_mps: 254.6
    altitude_m: 6380
    altitude_offset_m: 20
    start_time_s: 2227.9
    waypoints: [[45.0030, 10.5668], [49.6506, 12.5206]]
  - id: 1087
    speed_mps: 204.7
    altitude_m: 8511
    altitude_offset_m: 33
    start_time_s: 2632.7
    waypoints: [[49.1637, 13.3659], [48.7052, 19.9483]]
  - id: 1088
    speed_mps: 258.7
    altitude_m: 8007
    altitude_offset_m: -81
    start_time_s: 461.9
    waypoints: [[49.3543, 7.4212], [48.0958, 13.3007]]
  - id: 1089
    speed_mps: 245.8
    altitude_m: 6273
    altitude_offset_m: -145
    start_time_s: 292.9
    waypoints: [[50.2842, 13.7917], [45.3495, 14.5095]]
  - id: 1090
    speed_mps: 217.2
    altitude_m: 9551
    altitude_offset_m: 74
    start_time_s: 1818.3
    waypoints: [[49.3754, 9.3762], [48.4311, 9.7075], [48.5902, 11.1504], [49.2796, 12.1872], [48.6500, 13.3094]]
  - id: 1091
    speed_mps: 239.5
    altitude_m: 6165
    altitude_offset_m: -72
    start_time_s: 118.2
    waypoints: [[45.6922, 18.6051], [48.8311, 19.4173]]
  - id: 1092
    speed_mps: 220.2
    altitude_m: 9433
    altitude_offset_m: -117
    start_time_s: -249.2
    waypoints: [[45.6820, 18.8580], [48.7688, 19.7157]]
  - id: 1093
    speed_mps: 208.2
    altitude_m: 8639
    altitude_offset_m: 93
    start_time_s: 3056.0
    waypoints: [[47.6886, 14.6854], [47.9318, 7.8379]]
  - id: 1094
    speed_mps: 219.4
    altitude_m: 7870
    altitude_offset_m: 27
    start_time_s: 2989.7
    waypoints: [[47.8390, 18.1516], [45.4987, 21.2633]]
  - id: 1095
    speed_mps: 238.5
    altitude_m: 8246
    altitude_offset_m: -140
    start_time_s: 819.9
    waypoints: [[45.7348, 14.1137], [46.1167, 20.8068]]
  - id: 1096
    speed_mps: 257.1
    altitude_m: 9652
    altitude_offset_m: 6
    start_time_s: 460.3
    waypoints: [[49.5630, 14.6507], [48.4393, 15.7517], [47.8326, 13.9684], [46.4969, 13.9851]]
  - id: 1097
    speed_mps: 238.6
    altitude_m: 7619
    altitude_offset_m: -101
    start_time_s: -865.5
    waypoints: [[44.5318, 20.4309], [48.4221, 16.4828]]
  - id: 1098
    speed_mps: 236.1
    altitude_m: 11259
    altitude_offset_m: 110
    start_time_s: 348.7
    waypoints: [[49.8029, 22.7112], [47.2050, 18.1490]]
  - id: 1099
    speed_mps: 238.6
    altitude_m: 6807
    altitude_offset_m: -69
    start_time_s: 1406.2
    waypoints: [[45.4936, 11.8384], [48.5049, 11.6999]]
  - id: 1100
    speed_mps: 258.9
    altitude_m: 9779
    altitude_offset_m: 132
    start_time_s: 2856.7
    waypoints: [[46.0222, 11.0565], [47.4977, 16.2705]]
  - id: 1101
    speed_mps: 201.0
    altitude_m: 10174
    altitude_offset_m: 34
    start_time_s: 1663.9
    waypoints: [[46.3103, 17.6340], [48.0743, 20.5776]]
  - id: 1102
    speed_mps: 249.3
    altitude_m: 7470
    altitude_offset_m: -127
    start_time_s: 2497.0
    waypoints: [[47.0894, 16.1117], [46.2727, 7.8949]]
  - id: 1103
    speed_mps: 258.1
    altitude_m: 9191
    altitude_offset_m: -27
    start_time_s: -184.5
    waypoints: [[48.8542, 16.9854], [44.9894, 20.3035]]
  - id: 1104
    speed_mps: 252.3
    altitude_m: 10999
    altitude_offset_m: 140
    start_time_s: 1999.1
    waypoints: [[50.3412, 14.4377], [47.2138, 17.3213]]
  - id: 1105
    speed_mps: 252.1
    altitude_m: 11231
    altitude_offset_m: 60
    start_time_s: 940.5
    waypoints: [[45.5533, 8.2860], [46.2347, 16.5517]]
  - id: 1106
    speed_mps: 255.2
    altitude_m: 10480
    altitude_offset_m: -104
    start_time_s: 2745.0
    waypoints: [[47.0168, 11.3170], [49.5146, 5.9112]]
  - id: 1107
    speed_mps: 227.4
    altitude_m: 10844
    altitude_offset_m: -40
    start_time_s: 2868.4
    waypoints: [[47.1520, 11.7777], [46.7855, 7.5958]]
  - id: 1108
    speed_mps: 248.4
    altitude_m: 8140
    altitude_offset_m: -68
    start_time_s: 302.8
    waypoints: [[43.4008, 18.4508], [44.7080, 18.3273], [45.1642, 16.5921], [44.5820, 14.9356], [43.3411, 14.3508]]
  - id: 1109
    speed_mps: 246.7
    altitude_m: 6051
    altitude_offset_m: -122
    start_time_s: 2952.0
    waypoints: [[47.2257, 15.8028], [47.6531, 9.9455]]
  - id: 1110
    speed_mps: 233.5
    altitude_m: 11402
    altitude_offset_m: 28
    start_time_s: 1349.3
    waypoints: [[47.5270, 14.4749], [46.6853, 15.7108], [45.4963, 15.7780], [44.7593, 14.4538]]
  - id: 1111
    speed_mps: 233.1
    altitude_m: 9240
    altitude_offset_m: 58
    start_time_s: 259.0
    waypoints: [[50.3315, 19.4855], [45.2851, 20.0076]]
  - id: 1112
    speed_mps: 208.3
    altitude_m: 7641
    altitude_offset_m: -85
    start_time_s: 1497.5
    waypoints: [[44.3351, 16.1300], [47.8331, 13.5534]]
  - id: 1113
    speed_mps: 218.1
    altitude_m: 9983
    altitude_offset_m: 16
    start_time_s: -614.3
    waypoints: [[44.9033, 13.8298], [48.1601, 16.5485]]
  - id: 1114
    speed_mps: 203.4
    altitude_m: 8961
    altitude_offset_m: 108
    start_time_s: 2516.0
    waypoints: [[44.2387, 15.3933], [48.0792, 14.8115]]
  - id: 1115
    speed_mps: 223.0
    altitude_m: 9965
    altitude_offset_m: 118
    start_time_s: 1012.7
    waypoints: [[48.3996, 14.9788], [45.6455, 20.3295]]
  - id: 1116
    speed_mps: 241.2
    altitude_m: 6383
    altitude_offset_m: -99
    start_time_s: 689.7
    waypoints: [[45.3005, 7.0124], [46.3386, 7.9797], [47.2276, 6.7218], [47.4638, 4.9285], [48.3115, 3.5833]]
  - id: 1117
    speed_mps: 244.8
    altitude_m: 6329
    altitude_offset_m: -128
    start_time_s: -791.1
    waypoints: [[49.8500, 14.0098], [46.0931, 20.0109]]
  - id: 1118
    speed_mps: 221.2
    altitude_m: 10695
    altitude_offset_m: 124
    start_time_s: 1137.9
    waypoints: [[46.6311, 17.6220], [50.5613, 16.9703]]
  - id: 1119
    speed_mps: 232.3
    altitude_m: 8001
    altitude_offset_m: -52
    start_time_s: -694.6
    waypoints: [[46.0702, 9.4597], [48.5052, 14.2942]]
  - id: 1120
    speed_mps: 216.3
    altitude_m: 8905
    altitude_offset_m: -100
    start_time_s: 2793.0
    waypoints: [[46.5383, 16.9049], [48.7980, 14.0376]]
  - id: 1121
    speed_mps: 243.4
    altitude_m: 10624
    altitude_offset_m: 90
    start_time_s: 2440.1
    waypoints: [[47.8048, 18.1192], [47.0767, 18.3546], [47.3082, 19.3971], [47.9796, 18.9171], [47.9880, 17.8037], [48.6779, 17.3794]]
  - id: 1122
    speed_mps: 230.7
    altitude_m: 6103
    altitude_offset_m: -71
    start_time_s: -575.9
    waypoints: [[49.7662, 21.9572], [47.0037, 18.2270]]
  - id: 1123
    speed_mps: 215.2
    altitude_m: 11327
    altitude_offset_m: 65
    start_time_s: 3214.2
    waypoints: [[44.9543, 10.6229], [48.1987, 13.4583]]
  - id: 1124
    speed_mps: 233.7
    altitude_m: 7186
    altitude_offset_m: 57
    start_time_s: 2240.4
    waypoints: [[46.0251, 11.7740], [49.3436, 8.6193]]
  - id: 1125
    speed_mps: 207.9
    altitude_m: 9194
    altitude_offset_m: -62
    start_time_s: 1129.5
    waypoints: [[46.1795, 19.3389], [50.7017, 17.4238]]
  - id: 1126
    speed_mps: 243.9
    altitude_m: 6161
    altitude_offset_m: -12
    start_time_s: 345.9
    waypoints: [[44.2220, 13.8938], [47.5927, 7.6026]]
  - id: 1127
    speed_mps: 249.6
    altitude_m: 11746
    altitude_offset_m: -63
    start_time_s: 1121.4
    waypoints: [[48.9955, 14.7962], [47.2523, 19.4787]]
  - id: 1128
    speed_mps: 249.5
    altitude_m: 7472
    altitude_offset_m: 92
    start_time_s: 2856.6
    waypoints: [[50.4532, 12.7302], [49.4152, 13.7708], [49.7954, 15.5845], [48.8426, 16.7908]]
  - id: 1129
    speed_mps: 246.7
    altitude_m: 8912
    altitude_offset_m: -65
    start_time_s: 2563.7
    waypoints: [[49.2516, 15.3498], [46.8179, 20.0590]]
  - id: 1130
    speed_mps: 217.3
    altitude_m: 10581
    altitude_offset_m: -68
    start_time_s: -261.6
    waypoints: [[48.1167, 10.6237], [45.4468, 9.6305]]
  - id: 1131
    speed_mps: 208.3
    altitude_m: 8698
    altitude_offset_m: 107
    start_time_s: -887.6
    waypoints: [[45.3865, 12.9938], [47.1703, 7.0058]]
  - id: 1132
    speed_mps: 212.5
    altitude_m: 9999
    altitude_offset_m: -67
    start_time_s: 2760.4
    waypoints: [[45.7860, 19.6652], [48.5726, 20.5918]]
  - id: 1133
    speed_mps: 225.6
    altitude_m: 6591
    altitude_offset_m: -19
    start_time_s: 1951.5
    waypoints: [[48.9715, 9.2291], [48.9796, 10.4469], [49.7694, 10.2565], [50.4825, 10.8200], [51.2457, 10.4431], [51.3822, 9.1829]]
  - id: 1134
    speed_mps: 214.1
    altitude_m: 7645
    altitude_offset_m: 5
    start_time_s: 2141.0
    waypoints: [[45.4076, 13.2248], [49.5859, 15.5970]]
  - id: 1135
    speed_mps: 237.0
    altitude_m: 7076
    altitude_offset_m: -149
    start_time_s: 918.0
    waypoints: [[46.3889, 13.6692], [46.3641, 19.8173]]
  - id: 1136
    speed_mps: 218.4
    altitude_m: 10198
    altitude_offset_m: -64
    start_time_s: 3160.3
    waypoints: [[47.1130, 6.5191], [47.7061, 7.6791], [47.1591, 8.8879], [48.0603, 9.4733], [48.4273, 10.8440], [49.3392, 11.4054]]
  - id: 1137
    speed_mps: 221.2
    altitude_m: 9309
    altitude_offset_m: 73
    start_time_s: 1036.2
    waypoints: [[45.4564, 10.9122], [45.8119, 12.1884], [44.9783, 12.8681], [44.8672, 14.2155]]
  - id: 1138
    speed_mps: 240.4
    altitude_m: 11494
    altitude_offset_m: 144
    start_time_s: 3267.8
    waypoints: [[49.8784, 18.8131], [44.2936, 18.8314]]
  - id: 1139
    speed_mps: 248.8
    altitude_m: 9183
    altitude_offset_m: -47
    start_time_s: 645.7
    waypoints: [[48.6513, 13.8872], [45.7704, 7.2673]]
  - id: 1140
    speed_mps: 250.9
    altitude_m: 10551
    altitude_offset_m: -7
    start_time_s: 815.0
    waypoints: [[47.1184, 8.8389], [46.4197, 9.8681], [45.6702, 8.9305], [46.3515, 7.8911], [46.2984, 6.4558]]
  - id: 1141
    speed_mps: 244.9
    altitude_m: 10323
    altitude_offset_m: -133
    start_time_s: 3279.6
    waypoints: [[48.4924, 11.8321], [45.1841, 17.7876]]
  - id: 1142
    speed_mps: 232.4
    altitude_m: 6292
    altitude_offset_m: -4
    start_time_s: 2814.9
    waypoints: [[51.0800, 11.6798], [50.0631, 11.5880], [49.2863, 12.6060], [48.5188, 11.5875], [47.8126, 12.6879], [47.0685, 11.6596]]
  - id: 1143
    speed_mps: 257.1
    altitude_m: 6889
    altitude_offset_m: -42
    start_time_s: -120.0
    waypoints: [[50.1483, 10.7470], [44.7457, 12.6707]]
  - id: 1144
    speed_mps: 253.1
    altitude_m: 8580
    altitude_offset_m: 1
    start_time_s: -601.3
    waypoints: [[48.9672, 19.2554], [45.4209, 19.2097]]
  - id: 1145
    speed_mps: 240.6
    altitude_m: 7650
    altitude_offset_m: -60
    start_time_s: 2629.6
    waypoints: [[46.5273, 16.8569], [46.9926, 15.4296], [48.0740, 15.3507], [48.9588, 16.2930], [50.0395, 16.3963], [50.5366, 17.9020]]
  - id: 1146
    speed_mps: 204.4
    altitude_m: 7712
    altitude_offset_m: -56
    start_time_s: -7.5
    waypoints: [[50.2212, 23.1094], [47.2428, 17.6970]]
  - id: 1147
    speed_mps: 251.5
    altitude_m: 9448
    altitude_offset_m: 124
    start_time_s: 2266.4
    waypoints: [[50.7711, 12.7556], [46.9708, 10.8938]]
  - id: 1148
    speed_mps: 206.6
    altitude_m: 11626
    altitude_offset_m: 83
    start_time_s: 91.4
    waypoints: [[47.7454, 10.4103], [49.9559, 15.1346]]
  - id: 1149
    speed_mps: 218.7
    altitude_m: 10126
    altitude_offset_m: -42
    start_time_s: 265.5
    waypoints: [[48.0990, 17.4835], [44.0384, 19.3716]]
  - id: 1150
    speed_mps: 224.6
    altitude_m: 11931
    altitude_offset_m: -129
    start_time_s: 1498.8
    waypoints: [[46.9346, 21.3653], [49.0888, 18.3107]]
  - id: 1151
    speed_mps: 232.5
    altitude_m: 9924
    altitude_offset_m: -134
    start_time_s: 3116.2
    waypoints: [[46.6954, 21.5223], [44.8259, 16.8061]]
  - id: 1152
    speed_mps: 255.1
    altitude_m: 10144
    altitude_offset_m: -121
    start_time_s: 15.0
    waypoints: [[46.9714, 18.9855], [47.7264, 18.9481], [47.6561, 20.0654], [48.0014, 21.0661], [48.7513, 21.2028], [49.4300, 20.6965]]
  - id: 1153
    speed_mps: 239.0
    altitude_m: 7135
    altitude_offset_m: -111
    start_time_s: 1562.8
    waypoints: [[49.1992, 14.3678], [43.9886, 16.4560]]
  - id: 1154
    speed_mps: 217.7
    altitude_m: 9583
    altitude_offset_m: 25
    start_time_s: 2222.3
    waypoints: [[48.7243, 19.4682], [45.7929, 20.1744]]
  - id: 1155
    speed_mps: 246.4
    altitude_m: 10725
    altitude_offset_m: 6
    start_time_s: 947.3
    waypoints: [[49.8015, 18.3953], [45.9140, 18.7449]]
  - id: 1156
    speed_mps: 201.8
    altitude_m: 11435
    altitude_offset_m: -111
    start_time_s: -141.8
    waypoints: [[45.2392, 13.6828], [45.6961, 15.3837], [46.7695, 16.3851], [46.2300, 18.0673]]
  - id: 1157
    speed_mps: 236.2
    altitude_m: 8105
    altitude_offset_m: 113
    start_time_s: 463.9
    waypoints: [[46.1018, 10.8687], [48.9700, 9.4544]]
  - id: 1158
    speed_mps: 237.1
    altitude_m: 8471
    altitude_offset_m: 51
    start_time_s: 871.8
    waypoints: [[44.4542, 10.9811], [48.4406, 14.8478]]
  - id: 1159
    speed_mps: 203.5
    altitude_m: 9470
    altitude_offset_m: 63
    start_time_s: 1996.9
    waypoints: [[45.1669, 11.8359], [49.1281, 13.5638]]
  - id: 1160
    speed_mps: 225.9
    altitude_m: 6670
    altitude_offset_m: 119
    start_time_s: 15.7
    waypoints: [[49.7675, 12.3549], [49.1936, 13.1029], [48.7977, 12.1284], [49.2161, 11.1757], [49.8481, 11.8037], [50.0620, 12.9243]]
  - id: 1161
    speed_mps: 244.8
    altitude_m: 6895
    altitude_offset_m: -56
    start_time_s: 1232.0
    waypoints: [[46.7489, 11.3139], [48.6812, 5.4728]]
  - id: 1162
    speed_mps: 221.1
    altitude_m: 9630
    altitude_offset_m: 121
    start_time_s: 3019.3
    waypoints: [[49.0212, 6.4871], [48.5062, 10.9125]]
  - id: 1163
    speed_mps: 234.8
    altitude_m: 7113
    altitude_offset_m: 143
    start_time_s: 859.4
    waypoints: [[49.5537, 9.0875], [46.1343, 14.1082]]
  - id: 1164
    speed_mps: 225.3
    altitude_m: 10201
    altitude_offset_m: 123
    start_time_s: 2973.5
    waypoints: [[47.7584, 13.2285], [45.5732, 8.3626]]
  - id: 1165
    speed_mps: 217.8
    altitude_m: 9961
    altitude_offset_m: -136
    start_time_s: -373.8
    waypoints: [[47.7246, 9.0439], [44.8768, 8.7875]]
  - id: 1166
    speed_mps: 224.5
    altitude_m: 11115
    altitude_offset_m: 105
    start_time_s: -492.2
    waypoints: [[44.3409, 16.2568], [48.9765, 19.1509]]
  - id: 1167
    speed_mps: 257.1
    altitude_m: 6979
    altitude_offset_m: 145
    start_time_s: -861.9
    waypoints: [[50.2056, 11.8098], [45.8515, 9.3371]]
  - id: 1168
    speed_mps: 247.6
    altitude_m: 8704
    altitude_offset_m: -118
    start_time_s: 3029.7
    waypoints: [[49.8496, 8.1793], [49.2381, 9.9855], [50.2943, 11.2164], [49.3972, 12.7221]]
  - id: 1169
    speed_mps: 223.0
    altitude_m: 10304
    altitude_offset_m: 110
    start_time_s: -510.2
    waypoints: [[49.4013, 19.2774], [48.3003, 12.5421]]
  - id: 1170
    speed_mps: 257.2
    altitude_m: 6443
    altitude_offset_m: 95
    start_time_s: 3037.8
    waypoints: [[46.1028, 15.7436], [47.5911, 20.0553]]
  - id: 1171
    speed_mps: 254.3
    altitude_m: 7018
    altitude_offset_m: -140
    start_time_s: 2714.7
    waypoints: [[48.2235, 6.3821], [46.2833, 12.2262]]
  - id: 1172
    speed_mps: 233.1
    altitude_m: 9929
    altitude_offset_m: 62
    start_time_s: 2904.8
    waypoints: [[49.7481, 10.0508], [49.3484, 10.9913], [49.9323, 11.6665], [50.4759, 10.9067], [51.1015, 11.5000], [51.8101, 11.2215]]
  - id: 1173
    speed_mps: 223.7
    altitude_m: 7488
    altitude_offset_m: 78
    start_time_s: 2965.1
    waypoints: [[47.8722, 12.2336], [43.8515, 10.6535]]
  - id: 1174
    speed_mps: 209.0
    altitude_m: 11745
    altitude_offset_m: 75
    start_time_s: 2308.1
    waypoints: [[47.7332, 13.4059], [47.9922, 9.3215]]
  - id: 1175
    speed_mps: 222.0
    altitude_m: 7149
    altitude_offset_m: -133
    start_time_s: 412.1
    waypoints: [[48.9065, 18.9238], [47.6819, 18.8652], [47.6184, 17.0489], [46.8054, 15.6996], [47.0262, 13.9353]]
  - id: 1176
    speed_mps: 253.2
    altitude_m: 9523
    altitude_offset_m: 141
    start_time_s: 507.3
    waypoints: [[46.0712, 18.1512], [46.8002, 18.8460], [46.6942, 20.1095], [45.8277, 20.2535], [45.7601, 21.5007], [44.9008, 21.7133]]
  - id: 1177
    speed_mps: 240.3
    altitude_m: 8285
    altitude_offset_m: -128
    start_time_s: -433.3
    waypoints: [[48.9537, 14.8881], [44.4212, 11.9508]]
  - id: 1178
    speed_mps: 214.7
    altitude_m: 7099
    altitude_offset_m: -125
    start_time_s: 1373.6
    waypoints: [[48.9685, 7.2536], [47.2371, 13.5513]]
  - id: 1179
    speed_mps: 248.6
    altitude_m: 11889
    altitude_offset_m: 134
    start_time_s: 341.5
    waypoints: [[49.4938, 13.6140], [48.8288, 12.6898], [48.0266, 13.3003], [47.1919, 12.8066], [46.9879, 14.0920]]
  - id: 1180
    speed_mps: 259.1
    altitude_m: 11031
    altitude_offset_m: -6
    start_time_s: 1218.6
    waypoints: [[45.9193, 15.3308], [46.3150, 20.0706]]
  - id: 1181
    speed_mps: 216.0
    altitude_m: 7177
    altitude_offset_m: -96
    start_time_s: 1566.8
    waypoints: [[45.3768, 15.9071], [45.9210, 22.4979]]
  - id: 1182
    speed_mps: 250.2
    altitude_m: 7600
    altitude_offset_m: -32
    start_time_s: 2563.6
    waypoints: [[49.5380, 5.1932], [47.7481, 12.6572]]
  - id: 1183
    speed_mps: 230.7
    altitude_m: 11303
    altitude_offset_m: 37
    start_time_s: 914.6
    waypoints: [[48.6465, 17.9104], [48.7013, 10.2982]]
  - id: 1184
    speed_mps: 218.1
    altitude_m: 7727
    altitude_offset_m: -70
    start_time_s: 175.4
    waypoints: [[46.8878, 13.3719], [46.4269, 9.0254]]
  - id: 1185
    speed_mps: 217.0
    altitude_m: 6085
    altitude_offset_m: 124
    start_time_s: 934.1
    waypoints: [[47.4585, 11.6692], [47.2340, 10.6788], [46.5447, 10.4444], [46.1059, 11.2484], [46.0357, 12.2634], [45.3286, 12.3045]]
  - id: 1186
    speed_mps: 258.6
    altitude_m: 10368
    altitude_offset_m: 53
    start_time_s: 2071.9
    waypoints: [[46.5156, 19.8858], [45.0115, 12.4232]]
  - id: 1187
    speed_mps: 242.7
    altitude_m: 7808
    altitude_offset_m: -34
    start_time_s: -687.2
    waypoints: [[46.0871, 16.9326], [47.7278, 22.8138]]
  - id: 1188
    speed_mps: 254.5
    altitude_m: 9623
    altitude_offset_m: -40
    start_time_s: 1930.8
    waypoints: [[50.0787, 22.2393], [45.6029, 18.4102]]
  - id: 1189
    speed_mps: 225.0
    altitude_m: 7682
    altitude_offset_m: -115
    start_time_s: -462.6
    waypoints: [[47.3332, 13.5005], [44.8612, 15.7981]]
  - id: 1190
    speed_mps: 213.6
    altitude_m: 8558
    altitude_offset_m: 146
    start_time_s: 2325.0
    waypoints: [[48.6998, 21.1359], [47.2069, 17.1083]]
  - id: 1191
    speed_mps: 258.2
    altitude_m: 9375
    altitude_offset_m: -58
    start_time_s: 2052.0
    waypoints: [[46.4312, 12.1694], [46.5743, 4.8399]]
  - id: 1192
    speed_mps: 236.3
    altitude_m: 11689
    altitude_offset_m: 131
    start_time_s: 2630.9
    waypoints: [[45.2245, 20.3569], [46.3448, 19.7215], [46.7887, 18.0925], [45.8947, 16.9228], [46.7155, 15.6462]]
  - id: 1193
    speed_mps: 250.3
    altitude_m: 6039
    altitude_offset_m: 12
    start_time_s: 2648.9
    waypoints: [[49.7131, 13.7350], [46.2200, 17.6557]]
  - id: 1194
    speed_mps: 229.0
    altitude_m: 7302
    altitude_offset_m: 11
    start_time_s: -702.8
    waypoints: [[47.6050, 5.7760], [48.9493, 12.5890]]
  - id: 1195
    speed_mps: 236.8
    altitude_m: 8613
    altitude_offset_m: -97
    start_time_s: 1888.1
    waypoints: [[47.0122, 21.3329], [49.6812, 15.8632]]
  - id: 1196
    speed_mps: 241.8
    altitude_m: 9575
    altitude_offset_m: 1
    start_time_s: 178.4
    waypoints: [[47.8727, 13.0274], [47.5065, 14.6188], [46.5104, 15.4076], [46.4636, 17.0504], [45.3405, 17.2554]]
  - id: 1197
    speed_mps: 225.1
    altitude_m: 7391
    altitude_offset_m: -120
    start_time_s: 360.0
    waypoints: [[49.0668, 7.3946], [44.2341, 9.5411]]
  - id: 1198
    speed_mps: 252.8
    altitude_m: 11799
    altitude_offset_m: -16
    start_time_s: -230.3
    waypoints: [[44.4166, 9.4794], [47.7464, 11.6579]]
  - id: 1199
    speed_mps: 209.2
    altitude_m: 8780
    altitude_offset_m: 34
    start_time_s: 1186.5
    waypoints: [[46.5715, 22.0696], [48.5452, 16.0387]]
  - id: 1200
    speed_mps: 230.8
    altitude_m: 11633
    altitude_offset_m: 128
    start_time_s: 2023.2
    waypoints: [[48.6340, 5.4515], [48.3505, 12.8790]]
  - id: 1201
    speed_mps: 256.1
    altitude_m: 11602
    altitude_offset_m: -84
    start_time_s: 3296.0
    waypoints: [[48.8978, 5.2785], [46.3639, 12.8240]]
  - id: 1202
    speed_mps: 230.1
    altitude_m: 7534
    altitude_offset_m: -96
    start_time_s: 1709.5
    waypoints: [[43.6073, 17.6156], [47.9627, 17.9919]]
  - id: 1203
    speed_mps: 226.8
    altitude_m: 11460
    altitude_offset_m: 86
    start_time_s: 1774.9
    waypoints: [[50.7715, 19.9304], [47.2129, 20.4471]]
  - id: 1204
    speed_mps: 248.2
    altitude_m: 9939
    altitude_offset_m: -110
    start_time_s: 118.9
    waypoints: [[46.4492, 14.9648], [47.2388, 15.8896], [48.2495, 15.9563], [49.0048, 16.9749], [49.1771, 18.4973]]
  - id: 1205
    speed_mps: 200.4
    altitude_m: 11986
    altitude_offset_m: -92
    start_time_s: -250.6
    waypoints: [[45.4155, 10.2553], [46.9695, 7.0745]]
  - id: 1206
    speed_mps: 241.1
    altitude_m: 9855
    altitude_offset_m: -7
    start_time_s: 2976.7
    waypoints: [[43.6730, 15.3762], [47.8106, 12.7322]]
  - id: 1207
    speed_mps: 229.2
    altitude_m: 6507
    altitude_offset_m: -22
    start_time_s: 2762.0
    waypoints: [[46.3907, 10.4406], [50.0930, 6.2207]]
  - id: 1208
    speed_mps: 228.6
    altitude_m: 7441
    altitude_offset_m: 148
    start_time_s: 1212.6
    waypoints: [[46.5346, 14.1713], [49.0713, 10.5765]]
  - id: 1209
    speed_mps: 230.6
    altitude_m: 10818
    altitude_offset_m: -130
    start_time_s: 1209.3
    waypoints: [[48.2222, 16.4976], [43.9330, 14.4803]]
  - id: 1210
    speed_mps: 230.0
    altitude_m: 10060
    altitude_offset_m: 111
    start_time_s: -477.2
    waypoints: [[51.3374, 8.9163], [46.5888, 12.3009]]
  - id: 1211
    speed_mps: 219.0
    altitude_m: 10316
    altitude_offset_m: -11
    start_time_s: 2295.0
    waypoints: [[49.0810, 7.8491], [47.4066, 11.3865]]
  - id: 1212
    speed_mps: 217.9
    altitude_m: 8158
    altitude_offset_m: -109
    start_time_s: 2578.2
    waypoints: [[50.0440, 18.7833], [45.3321, 17.0702]]
  - id: 1213
    speed_mps: 204.7
    altitude_m: 6775
    altitude_offset_m: -79
    start_time_s: 417.2
    waypoints: [[44.7959, 19.6811], [47.5132, 17.5804]]
  - id: 1214
    speed_mps: 224.9
    altitude_m: 7344
    altitude_offset_m: 123
    start_time_s: -875.4
    waypoints: [[47.7880, 19.8447], [43.6359, 17.0096]]
  - id: 1215
    speed_mps: 258.2
    altitude_m: 8082
    altitude_offset_m: -97
    start_time_s: 523.9
    waypoints: [[49.3758, 15.4917], [46.3200, 13.4561]]
  - id: 1216
    speed_mps: 250.2
    altitude_m: 11837
    altitude_offset_m: -23
    start_time_s: 1347.1
    waypoints: [[44.1480, 18.8533], [47.5812, 17.9442]]
  - id: 1217
    speed_mps: 208.8
    altitude_m: 7818
    altitude_offset_m: -138
    start_time_s: -507.2
    waypoints: [[49.3602, 16.5978], [45.8475, 16.4756]]
  - id: 1218
    speed_mps: 209.5
    altitude_m: 7538
    altitude_offset_m: -4
    start_time_s: -765.1
    waypoints: [[49.7408, 16.9254], [46.5369, 14.1846]]
  - id: 1219
    speed_mps: 205.5
    altitude_m: 8043
    altitude_offset_m: 60
    start_time_s: -749.8
    waypoints: [[49.1243, 16.9706], [46.9862, 14.5600]]
  - id: 1220
    speed_mps: 257.8
    altitude_m: 11247
    altitude_offset_m: 71
    start_time_s: 843.7
    waypoints: [[49.7383, 11.3169], [45.2446, 8.8329]]
  - id: 1221
    speed_mps: 231.4
    altitude_m: 9962
    altitude_offset_m: -48
    start_time_s: 515.6
    waypoints: [[45.7752, 19.6460], [48.6705, 15.1351]]
  - id: 1222
    speed_mps: 208.1
    altitude_m: 9995
    altitude_offset_m: -22
    start_time_s: -740.8
    waypoints: [[49.3634, 19.9681], [45.7342, 18.6827]]
  - id: 1223
    speed_mps: 214.6
    altitude_m: 11389
    altitude_offset_m: 98
    start_time_s: 1626.4
    waypoints: [[47.3298, 11.5302], [48.0952, 10.6085], [49.0795, 10.6675], [49.4048, 12.0917]]
  - id: 1224
    speed_mps: 211.7
    altitude_m: 10445
    altitude_offset_m: 113
    start_time_s: 713.4
    waypoints: [[46.5776, 13.0687], [49.2778, 9.9736]]
  - id: 1225
    speed_mps: 252.5
    altitude_m: 10443
    altitude_offset_m: -16
    start_time_s: 522.0
    waypoints: [[45.9680, 10.8285], [46.1363, 12.5261], [47.3216, 12.3711], [48.3302, 13.3120], [49.2181, 12.1094]]
  - id: 1226
    speed_mps: 235.4
    altitude_m: 7756
    altitude_offset_m: -133
    start_time_s: 1237.8
    waypoints: [[49.3315, 17.8542], [47.0729, 13.2745]]
  - id: 1227
    speed_mps: 220.6
    altitude_m: 11075
    altitude_offset_m: 132
    start_time_s: 905.2
    waypoints: [[46.3739, 13.1012], [47.2336, 12.5594], [47.7538, 13.7116], [48.6638, 13.3805]]
  - id: 1228
    speed_mps: 251.8
    altitude_m: 7240
    altitude_offset_m: -47
    start_time_s: 1255.0
    waypoints: [[49.6616, 8.2762], [46.9324, 12.3681]]
  - id: 1229
    speed_mps: 218.4
    altitude_m: 11838
    altitude_offset_m: -7
    start_time_s: 1672.3
    waypoints: [[49.2464, 20.9511], [46.0488, 15.6799]]
  - id: 1230
    speed_mps: 200.9
    altitude_m: 10534
    altitude_offset_m: -136
    start_time_s: 929.3
    waypoints: [[49.9036, 16.8915], [48.0157, 14.2102]]
  - id: 1231
    speed_mps: 211.0
    altitude_m: 7340
    altitude_offset_m: -143
    start_time_s: -189.6
    waypoints: [[46.7461, 19.6941], [45.2306, 15.0990]]
  - id: 1232
    speed_mps: 211.9
    altitude_m: 8692
    altitude_offset_m: -116
    start_time_s: -107.7
    waypoints: [[45.5999, 10.1694], [48.8616, 8.3099]]
  - id: 1233
    speed_mps: 257.0
    altitude_m: 10565
    altitude_offset_m: 13
    start_time_s: -59.8
    waypoints: [[45.5306, 18.0722], [49.4178, 12.9221]]
  - id: 1234
    speed_mps: 234.3
    altitude_m: 9378
    altitude_offset_m: -72
    start_time_s: 1522.4
    waypoints: [[50.1307, 17.0886], [45.6720, 18.6411]]
  - id: 1235
    speed_mps: 203.7
    altitude_m: 11587
    altitude_offset_m: 88
    start_time_s: 3069.4
    waypoints: [[48.5408, 21.9134], [48.0116, 21.0553], [48.5758, 20.2488], [49.3499, 20.3759], [49.5506, 21.5331]]
  - id: 1236
    speed_mps: 221.5
    altitude_m: 8089
    altitude_offset_m: -106
    start_time_s: 1671.9
    waypoints: [[46.9442, 5.6235], [49.0805, 12.6106]]
  - id: 1237
    speed_mps: 228.2
    altitude_m: 8453
    altitude_offset_m: 47
    start_time_s: 299.9
    waypoints: [[48.6034, 9.6940], [45.5685, 8.3805]]
  - id: 1238
    speed_mps: 216.5
    altitude_m: 8746
    altitude_offset_m: -144
    start_time_s: 175.0
    waypoints: [[47.7100, 14.1149], [47.0708, 18.8799]]
  - id: 1239
    speed_mps: 255.3
    altitude_m: 8039
    altitude_offset_m: -42
    start_time_s: 1097.2
    waypoints: [[45.6379, 12.4136], [45.9022, 13.6749], [45.0794, 14.2576], [44.3044, 13.5636], [44.6007, 12.3455], [45.4993, 12.0754]]
  - id: 1240
    speed_mps: 243.6
    altitude_m: 10994
    altitude_offset_m: 133
    start_time_s: 1318.9
    waypoints: [[45.5781, 20.5758], [45.6185, 19.0091], [46.4367, 17.9568], [45.8040, 16.6640], [45.7876, 15.0909]]
  - id: 1241
    speed_mps: 208.1
    altitude_m: 9210
    altitude_offset_m: -73
    start_time_s: -796.9
    waypoints: [[45.9133, 8.7098], [49.5806, 10.6974]]
  - id: 1242
    speed_mps: 256.1
    altitude_m: 10589
    altitude_offset_m: -56
    start_time_s: 3248.8
    waypoints: [[47.8372, 19.2246], [48.5165, 17.4502], [49.7297, 16.4964], [50.4473, 18.3051]]
  - id: 1243
    speed_mps: 253.2
    altitude_m: 8118
    altitude_offset_m: -141
    start_time_s: 995.2
    waypoints: [[46.6478, 17.8799], [48.6368, 12.5849]]
  - id: 1244
    speed_mps: 215.7
    altitude_m: 9460
    altitude_offset_m: 112
    start_time_s: 1919.8
    waypoints: [[44.9486, 6.4167], [46.8164, 12.7653]]
  - id: 1245
    speed_mps: 244.3
    altitude_m: 10300
    altitude_offset_m: -2
    start_time_s: 2012.7
    waypoints: [[43.6383, 17.2959], [47.9607, 14.4598]]
  - id: 1246
    speed_mps: 206.6
    altitude_m: 7485
    altitude_offset_m: -75
    start_time_s: -152.8
    waypoints: [[48.6995, 12.5627], [48.3595, 5.5732]]
  - id: 1247
    speed_mps: 241.6
    altitude_m: 9144
    altitude_offset_m: 18
    start_time_s: 1845.1
    waypoints: [[49.4207, 12.4780], [48.8531, 13.6119], [49.1244, 14.9739], [48.4944, 16.0210], [48.8325, 17.3392], [49.6794, 16.7357]]
  - id: 1248
    speed_mps: 211.7
    altitude_m: 11193
    altitude_offset_m: -70
    start_time_s: 387.8
    waypoints: [[47.5775, 11.3903], [45.0812, 6.3194]]
  - id: 1249
    speed_mps: 227.8
    altitude_m: 8720
    altitude_offset_m: 116
    start_time_s: 2268.0
    waypoints: [[48.9564, 16.3224], [48.1204, 17.1796], [48.6417, 18.4829], [47.8043, 19.3318], [48.4489, 20.4978], [49.2987, 19.6665]]
  - id: 1250
    speed_mps: 210.8
    altitude_m: 11377
    altitude_offset_m: -22
    start_time_s: 879.1
    waypoints: [[47.8765, 15.3619], [49.7182, 10.7974]]
  - id: 1251
    speed_mps: 215.2
    altitude_m: 9547
    altitude_offset_m: -130
    start_time_s: 2575.4
    waypoints: [[48.1328, 13.1825], [49.1320, 19.6220]]
  - id: 1252
    speed_mps: 212.9
    altitude_m: 9463
    altitude_offset_m: -85
    start_time_s: 1672.6
    waypoints: [[47.9375, 17.4814], [47.9677, 16.6731], [48.4980, 16.8425], [48.5989, 16.0377], [48.3610, 15.3027], [48.4422, 14.4953]]
  - id: 1253
    speed_mps: 233.0
    altitude_m: 6693
    altitude_offset_m: -134
    start_time_s: -215.0
    waypoints: [[46.3109, 18.2642], [47.2997, 17.9773], [47.8665, 16.7413], [47.6346, 15.2821], [48.6408, 15.1899], [49.1704, 13.8848]]
  - id: 1254
    speed_mps: 201.2
    altitude_m: 11600
    altitude_offset_m: 79
    start_time_s: -488.6
    waypoints: [[48.7675, 11.1988], [49.0933, 17.0710]]
  - id: 1255
    speed_mps: 231.3
    altitude_m: 7238
    altitude_offset_m: -119
    start_time_s: 678.1
    waypoints: [[46.6438, 13.0069], [49.8325, 16.0658]]
  - id: 1256
    speed_mps: 230.1
    altitude_m: 6292
    altitude_offset_m: -5
    start_time_s: -685.5
    waypoints: [[47.7262, 15.5044], [45.4015, 11.4212]]
  - id: 1257
    speed_mps: 250.7
    altitude_m: 8017
    altitude_offset_m: 28
    start_time_s: 3036.1
    waypoints: [[49.5014, 12.6845], [44.3077, 13.0999]]
  - id: 1258
    speed_mps: 208.3
    altitude_m: 6186
    altitude_offset_m: -122
    start_time_s: -24.1
    waypoints: [[45.7082, 13.5969], [49.9736, 11.3142]]
  - id: 1259
    speed_mps: 239.4
    altitude_m: 10726
    altitude_offset_m: 42
    start_time_s: 2865.1
    waypoints: [[49.1612, 14.4832], [48.5625, 20.2881]]
  - id: 1260
    speed_mps: 253.4
    altitude_m: 6699
    altitude_offset_m: 38
    start_time_s: -528.6
    waypoints: [[47.1654, 11.0268], [47.7919, 11.7979], [48.5827, 11.5024], [48.7826, 10.3057], [48.0032, 9.9470]]
  - id: 1261
    speed_mps: 227.0
    altitude_m: 6208
    altitude_offset_m: 130
    start_time_s: 1019.6
    waypoints: [[45.5425, 20.6444], [49.1095, 18.9853]]
  - id: 1262
    speed_mps: 238.5
    altitude_m: 8405
    altitude_offset_m: 131
    start_time_s: 985.6
    waypoints: [[50.5715, 20.5033], [49.9276, 20.0678], [49.7186, 21.1057], [50.2509, 21.8164], [50.7794, 21.0910], [50.3291, 20.2443]]
  - id: 1263
    speed_mps: 223.5
    altitude_m: 11346
    altitude_offset_m: 144
    start_time_s: 1765.9
    waypoints: [[49.7492, 15.0422], [46.0381, 17.4511]]
  - id: 1264
    speed_mps: 236.8
    altitude_m: 8372
    altitude_offset_m: 8
    start_time_s: 3084.7
    waypoints: [[46.0789, 8.1819], [47.5462, 12.5984]]
  - id: 1265
    speed_mps: 253.2
    altitude_m: 11108
    altitude_offset_m: -4
    start_time_s: 490.3
    waypoints: [[48.6743, 16.0799], [49.1701, 23.9894]]
  - id: 1266
    speed_mps: 222.4
    altitude_m: 11451
    altitude_offset_m: -21
    start_time_s: -469.3
    waypoints: [[46.8094, 15.8902], [50.2006, 18.7592]]
  - id: 1267
    speed_mps: 235.6
    altitude_m: 8537
    altitude_offset_m: -110
    start_time_s: 3279.3
    waypoints: [[45.0933, 10.2982], [49.0707, 11.3056]]
  - id: 1268
    speed_mps: 223.2
    altitude_m: 6867
    altitude_offset_m: 29
    start_time_s: 78.8
    waypoints: [[45.5811, 6.3500], [45.8073, 13.0565]]
  - id: 1269
    speed_mps: 238.4
    altitude_m: 7339
    altitude_offset_m: 150
    start_time_s: 1646.7
    waypoints: [[50.5813, 20.4130], [46.5347, 20.4276]]
  - id: 1270
    speed_mps: 212.6
    altitude_m: 6509
    altitude_offset_m: 1
    start_time_s: -734.6
    waypoints: [[45.5827, 15.6766], [46.7917, 22.4703]]
  - id: 1271
    speed_mps: 215.6
    altitude_m: 7281
    altitude_offset_m: 106
    start_time_s: -241.5
    waypoints: [[45.3282, 15.8631], [50.2973, 16.8636]]
  - id: 1272
    speed_mps: 206.7
    altitude_m: 9916
    altitude_offset_m: -71
    start_time_s: 643.7
    waypoints: [[45.0182, 11.5579], [46.4731, 7.2950]]
  - id: 1273
    speed_mps: 253.9
    altitude_m: 6417
    altitude_offset_m: -37
    start_time_s: 1854.5
    waypoints: [[44.9959, 13.4583], [48.3709, 17.9095]]
  - id: 1274
    speed_mps: 205.6
    altitude_m: 7643
    altitude_offset_m: -23
    start_time_s: 1091.6
    waypoints: [[45.8143, 11.6136], [46.7456, 12.2879], [46.1252, 13.5015], [45.3469, 12.5102], [45.4075, 11.0303]]
  - id: 1275
    speed_mps: 223.8
    altitude_m: 9142
    altitude_offset_m: 141
    start_time_s: 2187.8
    waypoints: [[47.7973, 15.7030], [46.2074, 8.9464]]
  - id: 1276
    speed_mps: 207.2
    altitude_m: 8026
    altitude_offset_m: -39
    start_time_s: 1636.1
    waypoints: [[49.9677, 14.8998], [46.4120, 15.0276]]
  - id: 1277
    speed_mps: 234.3
    altitude_m: 8460
    altitude_offset_m: 78
    start_time_s: 1058.6
    waypoints: [[44.8556, 14.1462], [48.7373, 11.6551]]
  - id: 1278
    speed_mps: 252.0
    altitude_m: 9260
    altitude_offset_m: -106
    start_time_s: 2825.2
    waypoints: [[43.5675, 15.3701], [48.5014, 16.8233]]
  - id: 1279
    speed_mps: 228.0
    altitude_m: 7974
    altitude_offset_m: 77
    start_time_s: -575.3
    waypoints: [[48.8846, 12.9594], [44.7273, 8.6549]]
  - id: 1280
    speed_mps: 233.8
    altitude_m: 6853
    altitude_offset_m: -8
    start_time_s: 1970.8
    waypoints: [[48.2603, 14.5664], [45.1263, 12.7669]]
  - id: 1281
    speed_mps: 259.0
    altitude_m: 6963
    altitude_offset_m: 147
    start_time_s: 2007.1
    waypoints: [[49.2458, 11.8201], [48.2780, 12.6716], [48.6954, 14.2375], [47.8262, 15.2953], [47.6330, 16.9335]]
  - id: 1282
    speed_mps: 215.2
    altitude_m: 10149
    altitude_offset_m: -145
    start_time_s: 1795.8
    waypoints: [[47.6617, 16.1184], [47.4199, 21.4933]]
  - id: 1283
    speed_mps: 221.9
    altitude_m: 11669
    altitude_offset_m: -72
    start_time_s: 1422.9
    waypoints: [[46.8522, 13.3260], [46.5191, 6.3541]]
  - id: 1284
    speed_mps: 214.7
    altitude_m: 10012
    altitude_offset_m: 116
    start_time_s: 2918.3
    waypoints: [[45.9643, 11.9897], [46.9067, 11.6142], [46.6460, 10.2388], [45.6920, 9.9324], [44.8160, 10.5481], [44.6943, 11.9137]]
  - id: 1285
    speed_mps: 227.2
    altitude_m: 6796
    altitude_offset_m: -18
    start_time_s: 2521.5
    waypoints: [[46.7130, 13.6293], [46.7416, 15.2746], [47.8625, 15.0856], [48.7573, 14.0524]]
  - id: 1286
    speed_mps: 241.8
    altitude_m: 9165
    altitude_offset_m: -66
    start_time_s: -285.3
    waypoints: [[46.7087, 11.2048], [50.3861, 5.9895]]
  - id: 1287
    speed_mps: 219.4
    altitude_m: 6489
    altitude_offset_m: 111
    start_time_s: 2695.5
    waypoints: [[48.2463, 12.9164], [47.8887, 12.1799], [48.2009, 11.3991], [47.7700, 10.7577], [47.9728, 9.9028], [48.5742, 10.0403]]
  - id: 1288
    speed_mps: 242.9
    altitude_m: 6326
    altitude_offset_m: -22
    start_time_s: 1514.5
    waypoints: [[44.5246, 10.9342], [47.0809, 18.1140]]
  - id: 1289
    speed_mps: 226.6
    altitude_m: 11605
    altitude_offset_m: 114
    start_time_s: 2404.3
    waypoints: [[47.6651, 17.0168], [48.3107, 16.3313], [48.9352, 17.0682], [49.6888, 16.6948], [49.5515, 15.4908]]
  - id: 1290
    speed_mps: 256.5
    altitude_m: 8031
    altitude_offset_m: 14
    start_time_s: 798.5
    waypoints: [[48.9030, 17.8655], [45.2096, 13.6472]]
  - id: 1291
    speed_mps: 244.9
    altitude_m: 10376
    altitude_offset_m: -132
    start_time_s: 328.2
    waypoints: [[50.1869, 19.2970], [46.6121, 21.0565]]
  - id: 1292
    speed_mps: 233.5
    altitude_m: 10358
    altitude_offset_m: -120
    start_time_s: 1434.1
    waypoints: [[49.4623, 5.7291], [47.5234, 11.6506]]
  - id: 1293
    speed_mps: 234.0
    altitude_m: 10001
    altitude_offset_m: 110
    start_time_s: 2821.1
    waypoints: [[49.1708, 18.8011], [48.4766, 18.1918], [48.2990, 17.0144], [48.7889, 16.0555], [48.1622, 15.3010], [48.2676, 14.1082]]
  - id: 1294
    speed_mps: 246.1
    altitude_m: 6443
    altitude_offset_m: 124
    start_time_s: 1292.6
    waypoints: [[47.7115, 20.4531], [47.0030, 19.3894], [46.1099, 20.0772], [45.4251, 19.0117], [45.8762, 17.7180]]
  - id: 1295
    speed_mps: 217.0
    altitude_m: 11375
    altitude_offset_m: -99
    start_time_s: 1167.1
    waypoints: [[45.2957, 16.0493], [46.1217, 17.1107], [45.5825, 18.5034], [46.0685, 19.9352], [47.1570, 19.6204]]
  - id: 1296
    speed_mps: 232.3
    altitude_m: 9601
    altitude_offset_m: 148
    start_time_s: -209.1
    waypoints: [[45.1408, 11.5159], [48.2430, 10.5708]]
  - id: 1297
    speed_mps: 255.4
    altitude_m: 7202
    altitude_offset_m: 102
    start_time_s: 2036.8
    waypoints: [[46.0402, 16.7174], [45.3309, 24.1906]]
  - id: 1298
    speed_mps: 207.8
    altitude_m: 11423
    altitude_offset_m: 10
    start_time_s: 1884.1
    waypoints: [[50.2105, 13.2747], [46.0919, 15.0391]]
  - id: 1299
    speed_mps: 249.0
    altitude_m: 11870
    altitude_offset_m: 82
    start_time_s: 1403.4
    waypoints: [[44.3173, 19.6976], [49.9339, 18.4726]]
  - id: 1300
    speed_mps: 248.5
    altitude_m: 8973
    altitude_offset_m: 9
    start_time_s: 1521.1
    waypoints: [[46.0669, 13.0513], [49.6294, 15.7752]]
  - id: 1301
    speed_mps: 224.2
    altitude_m: 9833
    altitude_offset_m: -140
    start_time_s: -888.6
    waypoints: [[46.2352, 13.2716], [50.8425, 11.9714]]
  - id: 1302
    speed_mps: 214.8
    altitude_m: 6886
    altitude_offset_m: -62
    start_time_s: 314.8
    waypoints: [[47.7451, 18.0815], [44.2245, 19.6532]]
  - id: 1303
    speed_mps: 236.4
    altitude_m: 9058
    altitude_offset_m: -48
    start_time_s: -67.2
    waypoints: [[48.2493, 6.2469], [49.5791, 10.8341]]
  - id: 1304
    speed_mps: 253.4
    altitude_m: 10339
    altitude_offset_m: 118
    start_time_s: 2505.0
    waypoints: [[51.2031, 17.6129], [46.2816, 14.5123]]
  - id: 1305
    speed_mps: 227.7
    altitude_m: 7870
    altitude_offset_m: -68
    start_time_s: 1982.0
    waypoints: [[50.9958, 9.8722], [46.4068, 13.0982]]
  - id: 1306
    speed_mps: 234.4
    altitude_m: 6472
    altitude_offset_m: 59
    start_time_s: -156.8
    waypoints: [[43.6561, 7.8217], [48.3768, 10.3646]]
  - id: 1307
    speed_mps: 210.1
    altitude_m: 9961
    altitude_offset_m: 40
    start_time_s: -25.9
    waypoints: [[47.0243, 14.6059], [49.3665, 9.6882]]
  - id: 1308
    speed_mps: 248.1
    altitude_m: 7091
    altitude_offset_m: -115
    start_time_s: -583.7
    waypoints: [[44.7171, 17.4934], [48.9914, 19.2818]]
  - id: 1309
    speed_mps: 258.5
    altitude_m: 8013
    altitude_offset_m: -12
    start_time_s: -600.1
    waypoints: [[48.2425, 9.6709], [45.8073, 15.1289]]
  - id: 1310
    speed_mps: 238.5
    altitude_m: 11282
    altitude_offset_m: 15
    start_time_s: 1227.3
    waypoints: [[49.9499, 8.7247], [46.8329, 8.1700]]
  - id: 1311
    speed_mps: 203.7
    altitude_m: 6275
    altitude_offset_m: 68
    start_time_s: 74.9
    waypoints: [[46.6790, 8.9763], [46.1968, 10.1982], [45.2708, 9.7833], [45.5752, 8.4706]]
  - id: 1312
    speed_mps: 227.8
    altitude_m: 6912
    altitude_offset_m: -44
    start_time_s: 2706.9
    waypoints: [[48.0978, 18.5023], [44.1816, 17.8329]]
  - id: 1313
    speed_mps: 243.2
    altitude_m: 7459
    altitude_offset_m: 146
    start_time_s: 1627.2
    waypoints: [[46.0455, 4.6366], [45.7523, 12.7338]]
  - id: 1314
    speed_mps: 246.1
    altitude_m: 7759
    altitude_offset_m: 92
    start_time_s: 2754.6
    waypoints: [[48.3704, 15.3932], [46.3292, 21.7931]]
  - id: 1315
    speed_mps: 203.3
    altitude_m: 11935
    altitude_offset_m: -143
    start_time_s: -497.9
    waypoints: [[48.9540, 16.2951], [45.0385, 13.9276]]
  - id: 1316
    speed_mps: 226.9
    altitude_m: 11230
    altitude_offset_m: 114
    start_time_s: 1233.0
    waypoints: [[48.8832, 6.8431], [46.4803, 11.7693]]
  - id: 1317
    speed_mps: 252.0
    altitude_m: 9470
    altitude_offset_m: 33
    start_time_s: 3295.8
    waypoints: [[46.5667, 20.4827], [47.1836, 19.8123], [46.6574, 18.9923], [47.2715, 18.3152], [46.7953, 17.4303], [46.1702, 18.0794]]
  - id: 1318
    speed_mps: 236.3
    altitude_m: 6540
    altitude_offset_m: 132
    start_time_s: 892.6
    waypoints: [[45.5760, 14.2122], [47.4257, 9.3036]]
  - id: 1319
    speed_mps: 250.0
    altitude_m: 10752
    altitude_offset_m: -81
    start_time_s: 2136.5
    waypoints: [[50.6925, 19.9427], [49.2465, 17.9492], [47.5658, 19.3859], [46.7546, 21.9656]]
  - id: 1320
    speed_mps: 204.8
    altitude_m: 10799
    altitude_offset_m: 82
    start_time_s: 3247.1
    waypoints: [[45.6219, 13.3497], [46.2502, 13.1499], [46.1191, 12.2399], [46.4632, 11.4530], [45.8888, 11.0340], [45.7948, 10.1202]]
  - id: 1321
    speed_mps: 205.4
    altitude_m: 9991
    altitude_offset_m: 65
    start_time_s: 448.9
    waypoints: [[48.5379, 14.7103], [46.6795, 19.2985]]
  - id: 1322
    speed_mps: 259.8
    altitude_m: 11933
    altitude_offset_m: -30
    start_time_s: 3193.1
    waypoints: [[44.3901, 20.0893], [47.6673, 17.9294]]
  - id: 1323
    speed_mps: 221.9
    altitude_m: 10531
    altitude_offset_m: -44
    start_time_s: 2740.7
    waypoints: [[46.7379, 17.6683], [46.5474, 16.1565], [47.0982, 14.8411], [47.9073, 15.8438], [48.9264, 15.4314]]
  - id: 1324
    speed_mps: 241.3
    altitude_m: 8250
    altitude_offset_m: 30
    start_time_s: 3040.9
    waypoints: [[46.8442, 11.5272], [49.9268, 7.5596]]
  - id: 1325
    speed_mps: 222.3
    altitude_m: 10326
    altitude_offset_m: 144
    start_time_s: -405.0
    waypoints: [[49.3883, 17.1146], [44.8588, 19.1670]]
  - id: 1326
    speed_mps: 239.3
    altitude_m: 8961
    altitude_offset_m: 56
    start_time_s: 2739.0
    waypoints: [[43.8393, 16.3659], [48.6926, 15.8773]]
  - id: 1327
    speed_mps: 256.5
    altitude_m: 10956
    altitude_offset_m: 43
    start_time_s: 60.1
    waypoints: [[45.6168, 9.7214], [49.0016, 15.2796]]
  - id: 1328
    speed_mps: 256.0
    altitude_m: 9791
    altitude_offset_m: 56
    start_time_s: 3248.0
    waypoints: [[49.3531, 12.7728], [48.6222, 12.0443], [48.7947, 10.7469], [49.4703, 9.9009], [49.3159, 8.5801]]
  - id: 1329
    speed_mps: 242.7
    altitude_m: 9361
    altitude_offset_m: 103
    start_time_s: -484.8
    waypoints: [[47.4726, 13.1007], [49.0187, 18.6398]]
  - id: 1330
    speed_mps: 250.1
    altitude_m: 11698
    altitude_offset_m: 27
    start_time_s: 662.1
    waypoints: [[44.6505, 14.4525], [48.6208, 8.5916]]
  - id: 1331
    speed_mps: 217.6
    altitude_m: 9066
    altitude_offset_m: 63
    start_time_s: -738.1
    waypoints: [[48.0958, 13.1791], [49.4518, 8.7618]]
  - id: 1332
    speed_mps: 237.6
    altitude_m: 9154
    altitude_offset_m: -139
    start_time_s: 2633.8
    waypoints: [[47.7744, 23.7543], [47.2224, 22.0435], [47.9503, 20.4808], [49.0477, 21.4778], [48.6103, 23.3066]]
  - id: 1333
    speed_mps: 244.8
    altitude_m: 8677
    altitude_offset_m: 110
    start_time_s: 2756.1
    waypoints: [[47.7631, 19.0240], [47.1319, 17.9133], [47.1340, 16.4711], [48.1096, 16.6245], [48.7484, 17.7467]]
  - id: 1334
    speed_mps: 214.8
    altitude_m: 10172
    altitude_offset_m: 139
    start_time_s: 1066.1
    waypoints: [[47.0794, 19.4961], [44.9752, 16.9456]]
  - id: 1335
    speed_mps: 248.8
    altitude_m: 11173
    altitude_offset_m: 23
    start_time_s: 1362.1
    waypoints: [[45.7390, 21.2721], [50.8312, 18.0873]]
  - id: 1336
    speed_mps: 201.4
    altitude_m: 10978
    altitude_offset_m: 22
    start_time_s: 2718.1
    waypoints: [[47.4562, 19.2893], [49.1066, 14.8840]]
  - id: 1337
    speed_mps: 250.6
    altitude_m: 11995
    altitude_offset_m: 130
    start_time_s: 1243.8
    waypoints: [[48.0456, 17.4811], [47.9149, 19.4890], [46.5733, 19.7153], [46.7408, 21.6676]]
  - id: 1338
    speed_mps: 229.4
    altitude_m: 6310
    altitude_offset_m: 20
    start_time_s: 2789.2
    waypoints: [[49.8081, 21.4576], [48.6589, 20.5795], [48.8051, 18.6450], [49.9278, 17.6870], [51.2109, 17.7754]]
  - id: 1339
    speed_mps: 218.5
    altitude_m: 6327
    altitude_offset_m: 118
    start_time_s: 2427.5
    waypoints: [[45.4830, 18.2436], [47.8140, 14.5615]]
  - id: 1340
    speed_mps: 238.1
    altitude_m: 8739
    altitude_offset_m: 14
    start_time_s: 1550.3
    waypoints: [[46.0139, 16.0586], [50.3474, 11.0872]]
  - id: 1341
    speed_mps: 233.6
    altitude_m: 9965
    altitude_offset_m: 21
    start_time_s: 2264.9
    waypoints: [[49.4072, 20.0750], [44.7841, 18.3034]]
  - id: 1342
    speed_mps: 224.4
    altitude_m: 8939
    altitude_offset_m: 125
    start_time_s: 383.1
    waypoints: [[48.3401, 16.5852], [43.9652, 12.6853]]
  - id: 1343
    speed_mps: 235.2
    altitude_m: 10630
    altitude_offset_m: 127
    start_time_s: 3158.6
    waypoints: [[47.4808, 6.8823], [44.3818, 10.4578]]
  - id: 1344
    speed_mps: 236.8
    altitude_m: 11287
    altitude_offset_m: 29
    start_time_s: 3091.1
    waypoints: [[45.6303, 21.2938], [47.9635, 16.4632]]
  - id: 1345
    speed_mps: 215.8
    altitude_m: 6393
    altitude_offset_m: 13
    start_time_s: -269.1
    waypoints: [[48.5979, 10.9662], [45.2001, 13.4928]]
  - id: 1346
    speed_mps: 257.3
    altitude_m: 10688
    altitude_offset_m: 16
    start_time_s: 2825.3
    waypoints: [[48.2686, 20.1202], [44.2163, 19.7239]]
  - id: 1347
    speed_mps: 251.2
    altitude_m: 6681
    altitude_offset_m: -9
    start_time_s: 2047.7
    waypoints: [[45.1622, 19.8020], [49.5966, 15.9748]]
  - id: 1348
    speed_mps: 247.9
    altitude_m: 6906
    altitude_offset_m: -39
    start_time_s: 1076.5
    waypoints: [[46.6874, 17.1489], [46.1388, 15.2156], [47.4371, 14.3009], [48.0996, 12.3963]]
  - id: 1349
    speed_mps: 239.8
    altitude_m: 8309
    altitude_offset_m: -82
    start_time_s: -496.1
    waypoints: [[49.2165, 6.1148], [49.0533, 7.9263], [47.9000, 7.4463], [47.3264, 5.8887]]
  - id: 1350
    speed_mps: 223.2
    altitude_m: 7857
    altitude_offset_m: -63
    start_time_s: 754.3
    waypoints: [[48.7677, 10.4677], [46.0116, 9.4454]]
  - id: 1351
    speed_mps: 242.4
    altitude_m: 8468
    altitude_offset_m: -83
    start_time_s: -469.8
    waypoints: [[44.2566, 12.0685], [44.8868, 12.4230], [45.1564, 11.5415], [45.7935, 11.8756], [45.4799, 12.7367], [45.5655, 13.6979]]
  - id: 1352
    speed_mps: 202.7
    altitude_m: 11716
    altitude_offset_m: 133
    start_time_s: 406.6
    waypoints: [[46.9202, 16.5298], [46.6135, 11.6539]]
  - id: 1353
    speed_mps: 230.2
    altitude_m: 7884
    altitude_offset_m: -28
    start_time_s: 2298.2
    waypoints: [[45.8001, 20.4806], [45.9634, 14.9444]]
  - id: 1354
    speed_mps: 242.8
    altitude_m: 8996
    altitude_offset_m: 113
    start_time_s: 2392.6
    waypoints: [[48.1555, 15.1006], [47.9982, 13.0005], [46.5865, 13.0311], [46.4363, 15.0711]]
  - id: 1355
    speed_mps: 209.2
    altitude_m: 10174
    altitude_offset_m: -9
    start_time_s: 2452.3
    waypoints: [[45.0412, 6.9508], [46.0319, 8.3175], [47.3735, 8.7735], [48.2936, 7.2461]]
  - id: 1356
    speed_mps: 202.5
    altitude_m: 9113
    altitude_offset_m: 149
    start_time_s: -217.5
    waypoints: [[49.0434, 15.8475], [48.7868, 10.5110]]
  - id: 1357
    speed_mps: 245.0
    altitude_m: 6994
    altitude_offset_m: 28
    start_time_s: -79.8
    waypoints: [[43.3424, 17.7878], [44.9114, 17.7248], [45.4016, 19.8396], [46.9689, 19.9645]]
  - id: 1358
    speed_mps: 205.5
    altitude_m: 10382
    altitude_offset_m: -47
    start_time_s: 3245.7
    waypoints: [[46.6368, 19.2274], [47.4884, 15.4651]]
  - id: 1359
    speed_mps: 243.1
    altitude_m: 8524
    altitude_offset_m: -23
    start_time_s: 2235.7
    waypoints: [[46.4558, 15.5425], [46.8392, 14.3432], [46.3304, 13.2487], [46.7090, 12.0491], [46.1357, 11.0274], [45.3507, 11.6815]]
  - id: 1360
    speed_mps: 242.4
    altitude_m: 10043
    altitude_offset_m: -70
    start_time_s: 429.0
    waypoints: [[44.7927, 7.2181], [48.8552, 11.5983]]
  - id: 1361
    speed_mps: 257.7
    altitude_m: 7639
    altitude_offset_m: -51
    start_time_s: 1405.8
    waypoints: [[47.8321, 8.9176], [47.4629, 17.6665]]
  - id: 1362
    speed_mps: 204.4
    altitude_m: 7193
    altitude_offset_m: -64
    start_time_s: 787.0
    waypoints: [[48.5030, 9.5537], [45.2971, 11.6683]]
  - id: 1363
    speed_mps: 229.1
    altitude_m: 10339
    altitude_offset_m: -66
    start_time_s: -885.1
    waypoints: [[47.7882, 18.8170], [49.6597, 15.1106]]
  - id: 1364
    speed_mps: 204.8
    altitude_m: 8525
    altitude_offset_m: -35
    start_time_s: 814.4
    waypoints: [[49.3092, 10.3212], [46.4538, 11.8493]]
  - id: 1365
    speed_mps: 241.3
    altitude_m: 8619
    altitude_offset_m: -142
    start_time_s: 954.4
    waypoints: [[49.4777, 17.0859], [44.3287, 14.5014]]
  - id: 1366
    speed_mps: 200.6
    altitude_m: 9385
    altitude_offset_m: 134
    start_time_s: 2793.5
    waypoints: [[49.5392, 13.4696], [48.0539, 16.6713]]
  - id: 1367
    speed_mps: 220.5
    altitude_m: 8122
    altitude_offset_m: 93
    start_time_s: 2282.0
    waypoints: [[48.4098, 16.9569], [46.4706, 10.5469]]
  - id: 1368
    speed_mps: 210.4
    altitude_m: 10149
    altitude_offset_m: -48
    start_time_s: 2286.8
    waypoints: [[47.4952, 16.3495], [45.2624, 18.9925]]
  - id: 1369
    speed_mps: 233.2
    altitude_m: 10439
    altitude_offset_m: 102
    start_time_s: -617.6
    waypoints: [[46.7938, 13.0501], [48.3529, 7.0842]]
  - id: 1370
    speed_mps: 213.7
    altitude_m: 11662
    altitude_offset_m: -135
    start_time_s: 1706.4
    waypoints: [[48.1772, 14.1691], [45.5772, 18.6873]]
  - id: 1371
    speed_mps: 256.3
    altitude_m: 7617
    altitude_offset_m: 35
    start_time_s: 1882.9
    waypoints: [[49.0455, 17.4450], [49.0083, 16.3676], [49.3916, 15.4577], [49.0910, 14.4769], [49.3662, 13.4791], [49.9736, 14.0394]]
  - id: 1372
    speed_mps: 258.3
    altitude_m: 8470
    altitude_offset_m: 27
    start_time_s: -513.7
    waypoints: [[48.2756, 16.4497], [47.9736, 17.9316], [46.9882, 18.3961], [46.1937, 17.4325], [45.1597, 17.3970]]
  - id: 1373
    speed_mps: 205.4
    altitude_m: 11626
    altitude_offset_m: 114
    start_time_s: 1526.7
    waypoints: [[49.6019, 14.3670], [46.7151, 12.8185]]
  - id: 1374
    speed_mps: 254.3
    altitude_m: 10972
    altitude_offset_m: 144
    start_time_s: -849.2
    waypoints: [[46.6930, 16.7316], [49.9552, 19.7465]]
  - id: 1375
    speed_mps: 228.9
    altitude_m: 8501
    altitude_offset_m: 33
    start_time_s: 435.4
    waypoints: [[48.4422, 18.9788], [44.6394, 21.8702]]
  - id: 1376
    speed_mps: 232.9
    altitude_m: 9200
    altitude_offset_m: 99
    start_time_s: 3071.0
    waypoints: [[50.0201, 11.0875], [45.7307, 9.7970]]
  - id: 1377
    speed_mps: 251.1
    altitude_m: 6632
    altitude_offset_m: 60
    start_time_s: 16.1
    waypoints: [[47.9386, 14.4344], [44.2350, 8.7505]]
  - id: 1378
    speed_mps: 259.6
    altitude_m: 8554
    altitude_offset_m: -122
    start_time_s: 1070.3
    waypoints: [[49.4127, 13.7272], [45.7343, 17.9532]]
  - id: 1379
    speed_mps: 200.9
    altitude_m: 8594
    altitude_offset_m: -117
    start_time_s: -674.4
    waypoints: [[47.0366, 10.6381], [44.3890, 11.7077]]
  - id: 1380
    speed_mps: 253.5
    altitude_m: 7549
    altitude_offset_m: -116
    start_time_s: 3277.5
    waypoints: [[45.3489, 14.7467], [45.9964, 22.0565]]
  - id: 1381
    speed_mps: 236.3
    altitude_m: 8355
    altitude_offset_m: 76
    start_time_s: 562.5
    waypoints: [[47.6478, 18.3137], [45.2792, 13.0063]]
  - id: 1382
    speed_mps: 243.6
    altitude_m: 9662
    altitude_offset_m: -9
    start_time_s: -564.2
    waypoints: [[47.1306, 17.2193], [50.7947, 11.5453]]
  - id: 1383
    speed_mps: 255.3
    altitude_m: 10234
    altitude_offset_m: -44
    start_time_s: -165.1
    waypoints: [[47.4117, 15.5514], [45.0837, 22.5496]]
  - id: 1384
    speed_mps: 219.5
    altitude_m: 6277
    altitude_offset_m: -1
    start_time_s: 2337.5
    waypoints: [[50.5924, 12.9018], [49.4175, 14.0884], [50.1064, 15.9765], [49.5131, 17.9429]]
  - id: 1385
    speed_mps: 254.6
    altitude_m: 9047
    altitude_offset_m: 132
    start_time_s: 1432.3
    waypoints: [[50.8902, 11.8543], [46.8508, 14.0197]]
  - id: 1386
    speed_mps: 214.8
    altitude_m: 6873
    altitude_offset_m: -5
    start_time_s: 2858.2
    waypoints: [[47.2313, 16.4871], [49.0382, 20.2691]]
  - id: 1387
    speed_mps: 222.5
    altitude_m: 6008
    altitude_offset_m: 100
    start_time_s: 61.4
    waypoints: [[46.4285, 12.1209], [50.0655, 14.7400]]
  - id: 1388
    speed_mps: 253.6
    altitude_m: 9227
    altitude_offset_m: -40
    start_time_s: 882.6
    waypoints: [[49.2757, 16.3551], [48.5061, 24.2093]]
  - id: 1389
    speed_mps: 258.1
    altitude_m: 9507
    altitude_offset_m: 46
    start_time_s: 3016.5
    waypoints: [[49.7419, 12.7366], [45.0878, 15.6443]]
  - id: 1390
    speed_mps: 211.9
    altitude_m: 9946
    altitude_offset_m: 84
    start_time_s: -563.3
    waypoints: [[47.3170, 18.5068], [46.1117, 11.5033]]
  - id: 1391
    speed_mps: 236.3
    altitude_m: 8163
    altitude_offset_m: -95
    start_time_s: 357.8
    waypoints: [[46.9539, 5.9995], [47.0916, 7.3130], [47.9648, 7.6706], [48.7837, 7.0872], [49.4889, 7.9565], [49.4381, 9.3482]]
  - id: 1392
    speed_mps: 223.9
    altitude_m: 6247
    altitude_offset_m: 123
    start_time_s: 1864.0
    waypoints: [[48.4625, 10.5254], [47.7644, 9.4126], [46.8197, 9.9777], [47.0545, 11.4307]]
  - id: 1393
    speed_mps: 227.4
    altitude_m: 6547
    altitude_offset_m: -91
    start_time_s: 3265.3
    waypoints: [[47.4355, 11.0181], [46.8287, 12.0017], [45.9819, 11.5458], [45.5485, 12.6818], [46.1252, 13.6797], [47.0231, 13.8223]]
  - id: 1394
    speed_mps: 229.2
    altitude_m: 6623
    altitude_offset_m: -103
    start_time_s: 118.8
    waypoints: [[44.3506, 10.3065], [45.2535, 10.8628], [45.9973, 9.9386], [45.8816, 8.5314], [46.8592, 8.3524], [46.6848, 6.9363]]
  - id: 1395
    speed_mps: 221.6
    altitude_m: 8542
    altitude_offset_m: 141
    start_time_s: -116.3
    waypoints: [[48.7943, 12.2248], [44.2778, 12.1952]]
  - id: 1396
    speed_mps: 232.5
    altitude_m: 8514
    altitude_offset_m: -80
    start_time_s: 2018.8
    waypoints: [[49.2842, 18.8800], [44.2462, 18.7463]]
  - id: 1397
    speed_mps: 237.0
    altitude_m: 9863
    altitude_offset_m: -21
    start_time_s: 2089.1
    waypoints: [[50.6163, 18.0699], [46.8194, 17.9383]]
  - id: 1398
    speed_mps: 239.5
    altitude_m: 10006
    altitude_offset_m: 132
    start_time_s: 815.5
    waypoints: [[46.1732, 23.1659], [47.9323, 16.3588]]
  - id: 1399
    speed_mps: 255.7
    altitude_m: 9950
    altitude_offset_m: -87
    start_time_s: 2422.8
    waypoints: [[46.0000, 5.4048], [46.3851, 7.3938], [47.7287, 6.6764], [48.1618, 8.7106]]
  - id: 1400
    speed_mps: 247.0
    altitude_m: 11183
    altitude_offset_m: 48
    start_time_s: 1344.4
    waypoints: [[44.6065, 17.1973], [47.5843, 21.9089]]
  - id: 1401
    speed_mps: 237.1
    altitude_m: 9964
    altitude_offset_m: 65
    start_time_s: 1532.6
    waypoints: [[44.5612, 16.6790], [46.1308, 16.5885], [47.2387, 18.2119], [46.1182, 19.8167]]
  - id: 1402
    speed_mps: 251.8
    altitude_m: 7315
    altitude_offset_m: -127
    start_time_s: 416.7
    waypoints: [[46.0278, 12.8067], [47.9830, 7.3998]]
  - id: 1403
    speed_mps: 254.3
    altitude_m: 6138
    altitude_offset_m: -116
    start_time_s: -607.1
    waypoints: [[49.4496, 15.3343], [45.5336, 16.1158]]
  - id: 1404
    speed_mps: 258.1
    altitude_m: 10759
    altitude_offset_m: 145
    start_time_s: 1557.5
    waypoints: [[45.8115, 12.5266], [46.9100, 8.0632]]
  - id: 1405
    speed_mps: 259.6
    altitude_m: 11958
    altitude_offset_m: 98
    start_time_s: 251.4
    waypoints: [[47.8021, 14.4184], [47.0610, 14.4335], [47.0676, 15.5217], [47.7984, 15.7052], [48.0496, 14.6645], [47.5618, 13.8335]]
  - id: 1406
    speed_mps: 227.2
    altitude_m: 9080
    altitude_offset_m: 50
    start_time_s: 1696.2
    waypoints: [[47.4493, 13.7459], [45.1161, 10.4115]]
  - id: 1407
    speed_mps: 240.5
    altitude_m: 11193
    altitude_offset_m: 39
    start_time_s: 2994.6
    waypoints: [[48.0542, 18.9082], [44.6096, 20.7123]]
  - id: 1408
    speed_mps: 235.2
    altitude_m: 6765
    altitude_offset_m: -3
    start_time_s: 3142.0
    waypoints: [[47.0168, 19.8652], [46.2702, 12.3667]]
  - id: 1409
    speed_mps: 239.4
    altitude_m: 8131
    altitude_offset_m: 123
    start_time_s: 3099.9
    waypoints: [[50.7934, 10.0477], [46.6637, 15.4196]]
  - id: 1410
    speed_mps: 232.6
    altitude_m: 6320
    altitude_offset_m: -143
    start_time_s: 1907.9
    waypoints: [[48.6085, 10.9035], [43.4710, 10.6564]]
  - id: 1411
    speed_mps: 255.3
    altitude_m: 10691
    altitude_offset_m: -65
    start_time_s: 2251.8
    waypoints: [[44.4863, 7.3460], [47.1187, 13.4533]]
  - id: 1412
    speed_mps: 224.3
    altitude_m: 10802
    altitude_offset_m: -64
    start_time_s: 1293.2
    waypoints: [[45.5388, 16.4492], [49.5317, 14.3260]]
  - id: 1413
    speed_mps: 207.8
    altitude_m: 6578
    altitude_offset_m: 42
    start_time_s: 737.2
    waypoints: [[46.3253, 10.9067], [49.1662, 9.1684]]
  - id: 1414
    speed_mps: 218.9
    altitude_m: 7323
    altitude_offset_m: 132
    start_time_s: 57.0
    waypoints: [[45.5031, 16.9161], [49.2894, 14.9262]]
  - id: 1415
    speed_mps: 228.2
    altitude_m: 9089
    altitude_offset_m: -76
    start_time_s: 2942.9
    waypoints: [[43.7218, 10.5495], [48.4552, 11.9673]]
  - id: 1416
    speed_mps: 207.1
    altitude_m: 8791
    altitude_offset_m: -117
    start_time_s: 1713.8
    waypoints: [[47.2901, 23.4295], [48.9065, 17.0981]]
  - id: 1417
    speed_mps: 225.9
    altitude_m: 9061
    altitude_offset_m: -77
    start_time_s: 3014.6
    waypoints: [[45.5272, 23.2688], [46.5972, 15.9377]]
  - id: 1418
    speed_mps: 201.7
    altitude_m: 6528
    altitude_offset_m: 106
    start_time_s: 1993.9
    waypoints: [[47.2937, 8.2346], [47.0210, 13.1063]]
  - id: 1419
    speed_mps: 219.6
    altitude_m: 11563
    altitude_offset_m: 36
    start_time_s: 402.5
    waypoints: [[47.1254, 16.5126], [48.4179, 12.1343]]
  - id: 1420
    speed_mps: 206.1
    altitude_m: 10301
    altitude_offset_m: -106
    start_time_s: 2342.2
    waypoints: [[46.6038, 11.5578], [49.5638, 17.1576]]
  - id: 1421
    speed_mps: 228.2
    altitude_m: 10068
    altitude_offset_m: 63
    start_time_s: 956.9
    waypoints: [[44.7771, 13.2589], [49.5468, 12.3596]]
  - id: 1422
    speed_mps: 202.9
    altitude_m: 7511
    altitude_offset_m: -28
    start_time_s: 1006.3
    waypoints: [[44.8091, 18.2366], [46.9147, 14.6144]]
  - id: 1423
    speed_mps: 201.6
    altitude_m: 7520
    altitude_offset_m: -133
    start_time_s: -122.0
    waypoints: [[45.7311, 13.1792], [47.7979, 8.6188]]
  - id: 1424
    speed_mps: 222.2
    altitude_m: 6164
    altitude_offset_m: -55
    start_time_s: 1702.9
    waypoints: [[48.1242, 10.5775], [44.0734, 14.0669]]
  - id: 1425
    speed_mps: 219.9
    altitude_m: 6204
    altitude_offset_m: 106
    start_time_s: 2936.7
    waypoints: [[45.5143, 13.4737], [46.0797, 8.8097]]
  - id: 1426
    speed_mps: 241.1
    altitude_m: 6011
    altitude_offset_m: 135
    start_time_s: 2695.8
    waypoints: [[47.3295, 9.7790], [45.7731, 15.8755]]
  - id: 1427
    speed_mps: 214.0
    altitude_m: 7624
    altitude_offset_m: -34
    start_time_s: 3249.6
    waypoints: [[48.5050, 13.6810], [47.3637, 19.2020]]
  - id: 1428
    speed_mps: 257.9
    altitude_m: 11551
    altitude_offset_m: 84
    start_time_s: 115.2
    waypoints: [[50.2269, 16.3034], [48.6328, 15.5265], [47.6661, 13.4813], [46.2102, 14.6863]]
  - id: 1429
    speed_mps: 242.9
    altitude_m: 9394
    altitude_offset_m: 130
    start_time_s: 856.8
    waypoints: [[47.7666, 22.1815], [47.2275, 17.2956]]
  - id: 1430
    speed_mps: 231.3
    altitude_m: 9430
    altitude_offset_m: -118
    start_time_s: -201.7
    waypoints: [[47.0646, 20.3779], [50.4049, 14.2770]]
  - id: 1431
    speed_mps: 216.9
    altitude_m: 11440
    altitude_offset_m: -93
    start_time_s: 2500.6
    waypoints: [[46.4410, 19.7924], [45.3676, 15.0973]]
  - id: 1432
    speed_mps: 230.6
    altitude_m: 10073
    altitude_offset_m: -50
    start_time_s: 3071.2
    waypoints: [[49.1808, 16.0453], [46.4144, 13.5762]]
  - id: 1433
    speed_mps: 201.1
    altitude_m: 9729
    altitude_offset_m: -51
    start_time_s: 493.1
    waypoints: [[48.3462, 17.2267], [45.5829, 14.2099]]
  - id: 1434
    speed_mps: 239.1
    altitude_m: 8633
    altitude_offset_m: 42
    start_time_s: -376.5
    waypoints: [[46.3327, 6.8493], [46.0740, 7.9406], [46.8358, 8.2868], [47.3366, 9.2000], [48.0884, 8.8009]]
  - id: 1435
    speed_mps: 212.4
    altitude_m: 9061
    altitude_offset_m: 146
    start_time_s: 3271.0
    waypoints: [[47.0774, 11.6879], [46.8097, 13.8347], [45.4472, 14.7045], [45.6867, 16.8050]]
  - id: 1436
    speed_mps: 213.4
    altitude_m: 8818
    altitude_offset_m: -91
    start_time_s: 988.0
    waypoints: [[47.5153, 13.3748], [48.3876, 7.5488]]
  - id: 1437
    speed_mps: 219.1
    altitude_m: 7262
    altitude_offset_m: -67
    start_time_s: 2390.2
    waypoints: [[48.1413, 12.0543], [47.7645, 12.6876], [47.2482, 12.3394], [46.7246, 12.6593], [46.3917, 13.3275], [46.8360, 13.8411]]
  - id: 1438
    speed_mps: 235.6
    altitude_m: 6367
    altitude_offset_m: 4
    start_time_s: -629.9
    waypoints: [[49.3162, 20.2365], [44.6790, 16.0615]]
  - id: 1439
    speed_mps: 241.3
    altitude_m: 11945
    altitude_offset_m: 69
    start_time_s: 2749.0
    waypoints: [[45.5760, 10.2809], [48.8505, 11.7405]]
  - id: 1440
    speed_mps: 217.0
    altitude_m: 8081
    altitude_offset_m: -105
    start_time_s: -430.1
    waypoints: [[46.6392, 17.7701], [49.2054, 20.5257]]
  - id: 1441
    speed_mps: 220.7
    altitude_m: 9178
    altitude_offset_m: 19
    start_time_s: 579.4
    waypoints: [[47.6053, 15.9665], [44.4609, 16.7063]]
  - id: 1442
    speed_mps: 219.2
    altitude_m: 6359
    altitude_offset_m: 36
    start_time_s: 1636.1
    waypoints: [[44.0313, 16.8401], [44.9808, 16.9280], [45.6390, 17.9052], [46.2373, 16.8411], [47.1603, 17.1789]]
  - id: 1443
    speed_mps: 229.0
    altitude_m: 7871
    altitude_offset_m: 81
    start_time_s: 3285.8
    waypoints: [[46.9547, 22.7682], [46.6561, 21.3491], [45.6753, 21.7332], [46.0262, 23.1025], [47.0362, 22.9396], [47.2462, 21.4778]]
  - id: 1444
    speed_mps: 211.3
    altitude_m: 9251
    altitude_offset_m: -44
    start_time_s: 1825.5
    waypoints: [[46.0566, 16.1271], [48.7889, 16.4273]]
  - id: 1445
    speed_mps: 240.9
    altitude_m: 7578
    altitude_offset_m: -54
    start_time_s: 2176.0
    waypoints: [[49.0416, 18.9541], [46.2740, 13.3056]]
  - id: 1446
    speed_mps: 235.9
    altitude_m: 8323
    altitude_offset_m: 23
    start_time_s: 2736.9
    waypoints: [[46.3917, 14.2626], [47.9530, 10.5004]]
  - id: 1447
    speed_mps: 230.7
    altitude_m: 10424
    altitude_offset_m: -37
    start_time_s: 284.0
    waypoints: [[45.6217, 17.6611], [48.7667, 19.8908]]
  - id: 1448
    speed_mps: 218.7
    altitude_m: 8930
    altitude_offset_m: -16
    start_time_s: 1949.4
    waypoints: [[45.5190, 12.9434], [46.0742, 11.9459], [45.3879, 11.1342], [44.7849, 12.0613], [44.1180, 11.2358], [43.3130, 11.7607]]
  - id: 1449
    speed_mps: 218.6
    altitude_m: 8215
    altitude_offset_m: 83
    start_time_s: 2362.5
    waypoints: [[48.4492, 9.8126], [44.2458, 13.0655]]
  - id: 1450
    speed_mps: 242.3
    altitude_m: 8374
    altitude_offset_m: 142
    start_time_s: -443.0
    waypoints: [[44.2259, 16.8592], [48.6246, 19.6044]]
  - id: 1451
    speed_mps: 209.9
    altitude_m: 8986
    altitude_offset_m: 147
    start_time_s: 2031.5
    waypoints: [[45.9249, 15.8922], [45.6205, 19.8063]]
  - id: 1452
    speed_mps: 206.3
    altitude_m: 7430
    altitude_offset_m: -98
    start_time_s: -773.9
    waypoints: [[45.6983, 10.1458], [49.3897, 7.1630]]
  - id: 1453
    speed_mps: 219.8
    altitude_m: 10377
    altitude_offset_m: 12
    start_time_s: 3222.3
    waypoints: [[47.7011, 11.1098], [47.4595, 10.0797], [46.7426, 9.8372], [46.0537, 10.2112], [46.0202, 11.2698], [45.2931, 11.1094]]
  - id: 1454
    speed_mps: 216.9
    altitude_m: 11566
    altitude_offset_m: 13
    start_time_s: -389.0
    waypoints: [[43.9755, 15.5449], [47.4973, 13.0323]]
  - id: 1455
    speed_mps: 205.8
    altitude_m: 9129
    altitude_offset_m: 16
    start_time_s: 3132.8
    waypoints: [[45.1601, 18.2153], [47.1689, 21.2388]]
  - id: 1456
    speed_mps: 207.9
    altitude_m: 6845
    altitude_offset_m: -91
    start_time_s: -438.8
    waypoints: [[47.0906, 21.9254], [46.6407, 20.1405], [45.5216, 19.1849], [44.2940, 19.7915]]
  - id: 1457
    speed_mps: 259.6
    altitude_m: 6434
    altitude_offset_m: -53
    start_time_s: 2676.9
    waypoints: [[49.2218, 20.7829], [44.3509, 18.6032]]
  - id: 1458
    speed_mps: 218.9
    altitude_m: 10330
    altitude_offset_m: -31
    start_time_s: 2645.4
    waypoints: [[47.2152, 7.3515], [45.2364, 11.8807]]
  - id: 1459
    speed_mps: 234.9
    altitude_m: 7407
    altitude_offset_m: -92
    start_time_s: 949.6
    waypoints: [[49.9213, 10.2864], [47.0198, 13.7828]]
  - id: 1460
    speed_mps: 252.9
    altitude_m: 6362
    altitude_offset_m: -4
    start_time_s: 2611.5
    waypoints: [[47.4207, 10.3536], [45.1035, 15.6997]]
  - id: 1461
    speed_mps: 210.1
    altitude_m: 10108
    altitude_offset_m: 122
    start_time_s: 766.5
    waypoints: [[46.8373, 20.6562], [50.2413, 17.0543]]
  - id: 1462
    speed_mps: 229.2
    altitude_m: 10457
    altitude_offset_m: 48
    start_time_s: 1213.4
    waypoints: [[45.1497, 15.0649], [47.8334, 17.2543]]
  - id: 1463
    speed_mps: 203.5
    altitude_m: 6835
    altitude_offset_m: -103
    start_time_s: 598.9
    waypoints: [[47.7153, 10.3902], [47.6811, 14.5403]]
  - id: 1464
    speed_mps: 254.1
    altitude_m: 10555
    altitude_offset_m: -75
    start_time_s: 2488.1
    waypoints: [[44.6011, 15.9751], [47.8545, 19.3750]]
  - id: 1465
    speed_mps: 201.1
    altitude_m: 6925
    altitude_offset_m: -40
    start_time_s: -48.5
    waypoints: [[45.7480, 14.6685], [46.4695, 10.3196]]
  - id: 1466
    speed_mps: 209.8
    altitude_m: 11164
    altitude_offset_m: 98
    start_time_s: 1795.7
    waypoints: [[48.8841, 16.6267], [48.3275, 12.5521]]
  - id: 1467
    speed_mps: 230.4
    altitude_m: 9572
    altitude_offset_m: -141
    start_time_s: -604.7
    waypoints: [[43.9068, 14.7235], [45.1596, 14.5258], [45.0564, 12.7454], [46.0665, 11.6678], [45.9073, 9.8678]]
  - id: 1468
    speed_mps: 244.5
    altitude_m: 6331
    altitude_offset_m: -124
    start_time_s: 2829.7
    waypoints: [[45.3564, 15.9578], [47.7535, 12.7305]]
  - id: 1469
    speed_mps: 200.6
    altitude_m: 7463
    altitude_offset_m: 102
    start_time_s: 3163.8
    waypoints: [[47.0193, 20.6411], [45.1940, 17.4414]]
  - id: 1470
    speed_mps: 232.2
    altitude_m: 10069
    altitude_offset_m: -40
    start_time_s: 2452.3
    waypoints: [[50.2998, 21.0624], [47.5442, 16.4145]]
  - id: 1471
    speed_mps: 233.0
    altitude_m: 8300
    altitude_offset_m: -95
    start_time_s: 148.0
    waypoints: [[45.9862, 16.4037], [46.4170, 17.3314], [47.1371, 16.9199], [47.5110, 15.9215], [48.1975, 16.4516], [48.8214, 15.7620]]
  - id: 1472
    speed_mps: 202.4
    altitude_m: 10890
    altitude_offset_m: 13
    start_time_s: 689.9
    waypoints: [[46.9088, 12.7150], [49.7363, 15.4706]]
  - id: 1473
    speed_mps: 232.3
    altitude_m: 9636
    altitude_offset_m: -138
    start_time_s: -890.4
    waypoints: [[45.3219, 15.7614], [49.3807, 12.3507]]
  - id: 1474
    speed_mps: 204.3
    altitude_m: 9252
    altitude_offset_m: 64
    start_time_s: -867.1
    waypoints: [[48.1915, 14.5998], [48.3908, 15.4271], [47.8160, 15.5930], [47.5700, 14.8037], [47.0724, 14.3487], [46.5438, 14.7163]]
  - id: 1475
    speed_mps: 208.8
    altitude_m: 11801
    altitude_offset_m: 117
    start_time_s: -529.9
    waypoints: [[44.9864, 11.1375], [49.5790, 12.5575]]
  - id: 1476
    speed_mps: 225.2
    altitude_m: 9895
    altitude_offset_m: -132
    start_time_s: 1055.0
    waypoints: [[48.9794, 19.0305], [48.4715, 17.1284], [49.4822, 15.7564], [50.8300, 15.5622]]
  - id: 1477
    speed_mps: 207.1
    altitude_m: 7218
    altitude_offset_m: 7
    start_time_s: 2653.1
    waypoints: [[47.0021, 11.1302], [48.7602, 17.2834]]
  - id: 1478
    speed_mps: 248.1
    altitude_m: 11124
    altitude_offset_m: 129
    start_time_s: 1849.8
    waypoints: [[49.2628, 20.8453], [44.5432, 18.2829]]
  - id: 1479
    speed_mps: 226.7
    altitude_m: 11045
    altitude_offset_m: -56
    start_time_s: 3178.4
    waypoints: [[45.9405, 21.3768], [45.9384, 19.9635], [44.9584, 20.0688], [44.2215, 20.9822]]
  - id: 1480
    speed_mps: 233.1
    altitude_m: 7551
    altitude_offset_m: -61
    start_time_s: 428.5
    waypoints: [[50.1187, 18.5249], [48.6478, 17.7723], [49.0793, 15.5087], [50.6070, 15.1002]]
  - id: 1481
    speed_mps: 202.1
    altitude_m: 6420
    altitude_offset_m: 115
    start_time_s: 2363.7
    waypoints: [[49.9370, 7.7664], [49.0985, 9.6124], [47.7523, 10.4743], [47.1392, 8.5107]]
  - id: 1482
    speed_mps: 242.9
    altitude_m: 8609
    altitude_offset_m: -150
    start_time_s: 1747.7
    waypoints: [[45.0319, 9.5727], [46.0105, 10.8447], [47.3052, 10.4440], [48.1809, 8.9680], [49.3697, 9.8510]]
  - id: 1483
    speed_mps: 227.9
    altitude_m: 9494
    altitude_offset_m: -137
    start_time_s: -645.2
    waypoints: [[45.4610, 19.5718], [46.0674, 19.8003], [46.2889, 20.6474], [46.8883, 20.3794], [47.3544, 20.9956], [47.4602, 21.9087]]
  - id: 1484
    speed_mps: 227.2
    altitude_m: 7922
    altitude_offset_m: 30
    start_time_s: 356.9
    waypoints: [[47.2575, 14.9881], [47.0373, 12.6473], [45.5554, 11.7471], [46.2642, 9.6740]]
  - id: 1485
    speed_mps: 208.7
    altitude_m: 7963
    altitude_offset_m: 98
    start_time_s: 416.1
    waypoints: [[49.0752, 18.0378], [48.5592, 18.9130], [47.8425, 18.4765], [47.4578, 17.4804], [47.9172, 16.5560], [47.2298, 16.0304]]
  - id: 1486
    speed_mps: 208.4
    altitude_m: 9094
    altitude_offset_m: 21
    start_time_s: 2248.4
    waypoints: [[47.9589, 20.1490], [45.8050, 14.9986]]
  - id: 1487
    speed_mps: 225.9
    altitude_m: 8539
    altitude_offset_m: 56
    start_time_s: -674.9
    waypoints: [[46.6278, 11.7093], [46.7144, 19.3222]]
  - id: 1488
    speed_mps: 213.6
    altitude_m: 11502
    altitude_offset_m: -26
    start_time_s: 2905.2
    waypoints: [[48.4043, 14.3724], [49.1634, 9.1521]]
  - id: 1489
    speed_mps: 214.8
    altitude_m: 9538
    altitude_offset_m: 138
    start_time_s: -326.0
    waypoints: [[50.1751, 9.4261], [47.3933, 9.7158]]
  - id: 1490
    speed_mps: 259.0
    altitude_m: 8188
    altitude_offset_m: -55
    start_time_s: -769.5
    waypoints: [[50.1277, 12.2956], [46.0815, 13.1931]]
  - id: 1491
    speed_mps: 244.8
    altitude_m: 10804
    altitude_offset_m: 19
    start_time_s: 607.0
    waypoints: [[44.5075, 19.1235], [46.8880, 15.1473]]
  - id: 1492
    speed_mps: 207.5
    altitude_m: 8170
    altitude_offset_m: -98
    start_time_s: 2434.5
    waypoints: [[49.2591, 14.2900], [47.2761, 20.2495]]
  - id: 1493
    speed_mps: 240.0
    altitude_m: 7898
    altitude_offset_m: -59
    start_time_s: -500.6
    waypoints: [[44.1439, 16.8312], [49.5117, 16.4236]]
  - id: 1494
    speed_mps: 230.6
    altitude_m: 6265
    altitude_offset_m: 35
    start_time_s: -539.6
    waypoints: [[47.5654, 19.4246], [47.7452, 15.0858]]
  - id: 1495
    speed_mps: 229.8
    altitude_m: 8728
    altitude_offset_m: -128
    start_time_s: 2027.3
    waypoints: [[46.5137, 18.3346], [45.4869, 13.3537]]
  - id: 1496
    speed_mps: 251.3
    altitude_m: 6056
    altitude_offset_m: 77
    start_time_s: -211.8
    waypoints: [[47.7557, 21.0520], [49.6729, 16.4948]]
  - id: 1497
    speed_mps: 215.2
    altitude_m: 10681
    altitude_offset_m: -78
    start_time_s: -469.7
    waypoints: [[45.8189, 17.9198], [46.8197, 14.1686]]
  - id: 1498
    speed_mps: 252.6
    altitude_m: 6654
    altitude_offset_m: 87
    start_time_s: -870.3
    waypoints: [[44.7193, 15.1697], [48.1734, 15.0814]]
  - id: 1499
    speed_mps: 207.0
    altitude_m: 11355
    altitude_offset_m: -109
    start_time_s: 495.3
    waypoints: [[47.3549, 16.2543], [44.2367, 15.0830]]
  - id: 1500
    speed_mps: 224.7
    altitude_m: 8180
    altitude_offset_m: 38
    start_time_s: 1625.9
    waypoints: [[44.9949, 10.4386], [47.5806, 16.1852]]
  - id: 1501
    speed_mps: 217.4
    altitude_m: 7979
    altitude_offset_m: -1
    start_time_s: 619.6
    waypoints: [[48.5090, 8.4279], [47.1004, 15.2309]]
  - id: 1502
    speed_mps: 201.2
    altitude_m: 11976
    altitude_offset_m: -76
    start_time_s: 1376.8
    waypoints: [[50.1801, 18.4171], [49.5528, 17.6537], [49.2698, 16.5080], [49.4056, 15.3023], [48.6318, 15.0094]]
  - id: 1503
    speed_mps: 243.1
    altitude_m: 8077
    altitude_offset_m: 86
    start_time_s: 2882.7
    waypoints: [[51.0781, 13.2536], [46.4477, 13.5241]]
  - id: 1504
    speed_mps: 219.1
    altitude_m: 8489
    altitude_offset_m: 57
    start_time_s: 1785.1
    waypoints: [[48.9362, 18.8045], [48.1394, 17.9675], [47.1701, 17.8945], [47.0172, 19.3024]]
  - id: 1505
    speed_mps: 236.3
    altitude_m: 7151
    altitude_offset_m: -28
    start_time_s: 20.4
    waypoints: [[50.4946, 12.2885], [46.5305, 10.7865]]
  - id: 1506
    speed_mps: 233.5
    altitude_m: 6206
    altitude_offset_m: 15
    start_time_s: 636.2
    waypoints: [[48.7105, 11.3677], [43.2655, 10.8258]]
  - id: 1507
    speed_mps: 234.6
    altitude_m: 7628
    altitude_offset_m: -22
    start_time_s: 8.5
    waypoints: [[49.1931, 14.7322], [48.0639, 15.1569], [47.0658, 14.2707], [47.1266, 12.5638]]
  - id: 1508
    speed_mps: 242.8
    altitude_m: 7230
    altitude_offset_m: 80
    start_time_s: -120.5
    waypoints: [[47.3207, 14.0858], [50.0038, 17.1559]]
  - id: 1509
    speed_mps: 251.5
    altitude_m: 9904
    altitude_offset_m: -140
    start_time_s: -712.8
    waypoints: [[44.0964, 17.6795], [47.9065, 12.3799]]
  - id: 1510
    speed_mps: 222.6
    altitude_m: 11428
    altitude_offset_m: -134
    start_time_s: 765.8
    waypoints: [[48.7850, 9.8688], [46.3853, 12.9559]]
  - id: 1511
    speed_mps: 206.6
    altitude_m: 8321
    altitude_offset_m: 21
    start_time_s: -897.3
    waypoints: [[49.9810, 10.2866], [46.5384, 7.5027]]
  - id: 1512
    speed_mps: 219.0
    altitude_m: 11153
    altitude_offset_m: -131
    start_time_s: 946.4
    waypoints: [[47.9654, 15.5483], [43.7264, 19.2117]]
  - id: 1513
    speed_mps: 255.6
    altitude_m: 8135
    altitude_offset_m: 114
    start_time_s: -459.6
    waypoints: [[47.2967, 13.0235], [45.8512, 17.8506]]
  - id: 1514
    speed_mps: 228.4
    altitude_m: 10446
    altitude_offset_m: 117
    start_time_s: -370.0
    waypoints: [[46.4012, 11.2610], [50.5244, 8.4367]]
  - id: 1515
    speed_mps: 236.1
    altitude_m: 8557
    altitude_offset_m: -80
    start_time_s: 400.9
    waypoints: [[47.3490, 13.0147], [45.7329, 5.6524]]
  - id: 1516
    speed_mps: 249.3
    altitude_m: 6118
    altitude_offset_m: -95
    start_time_s: -192.5
    waypoints: [[50.2533, 11.7991], [49.2522, 12.0591], [49.2145, 13.6126], [49.8336, 14.8518], [49.1122, 15.9508]]
  - id: 1517
    speed_mps: 222.0
    altitude_m: 6502
    altitude_offset_m: 111
    start_time_s: 2475.2
    waypoints: [[45.3673, 18.2793], [47.5990, 14.1314]]
  - id: 1518
    speed_mps: 256.4
    altitude_m: 10164
    altitude_offset_m: -130
    start_time_s: 2249.0
    waypoints: [[48.0756, 15.8028], [47.9651, 24.0624]]
  - id: 1519
    speed_mps: 245.4
    altitude_m: 7893
    altitude_offset_m: 3
    start_time_s: 1721.4
    waypoints: [[49.3837, 16.3368], [47.4956, 20.7755]]
  - id: 1520
    speed_mps: 200.6
    altitude_m: 9015
    altitude_offset_m: -116
    start_time_s: -165.7
    waypoints: [[49.4770, 14.3047], [47.7986, 9.9591]]
  - id: 1521
    speed_mps: 242.7
    altitude_m: 8832
    altitude_offset_m: 148
    start_time_s: -475.3
    waypoints: [[44.3540, 17.5669], [48.7435, 16.0053]]
  - id: 1522
    speed_mps: 229.9
    altitude_m: 6479
    altitude_offset_m: -24
    start_time_s: 467.8
    waypoints: [[48.2880, 14.7430], [48.0892, 12.3932], [49.4478, 11.1719], [51.0265, 11.2207]]
  - id: 1523
    speed_mps: 234.5
    altitude_m: 10312
    altitude_offset_m: 52
    start_time_s: 908.1
    waypoints: [[47.6720, 17.0341], [46.9896, 16.3579], [47.0397, 15.1546], [46.4860, 14.2678], [45.6780, 14.4852]]
  - id: 1524
    speed_mps: 248.4
    altitude_m: 11179
    altitude_offset_m: -63
    start_time_s: 2612.7
    waypoints: [[47.3825, 17.3594], [50.0830, 12.2497]]
  - id: 1525
    speed_mps: 200.1
    altitude_m: 8538
    altitude_offset_m: 112
    start_time_s: 1095.7
    waypoints: [[47.0103, 18.0293], [47.3030, 19.5633], [46.2604, 19.9935], [45.2363, 19.4869]]
  - id: 1526
    speed_mps: 215.9
    altitude_m: 8741
    altitude_offset_m: 68
    start_time_s: -200.0
    waypoints: [[47.3397, 20.7979], [46.6473, 19.4143], [47.0811, 17.8243], [46.8356, 16.1475]]
  - id: 1527
    speed_mps: 203.7
    altitude_m: 9630
    altitude_offset_m: -148
    start_time_s: 3148.3
    waypoints: [[45.5808, 16.2085], [46.0413, 21.8360]]
  - id: 1528
    speed_mps: 214.3
    altitude_m: 8807
    altitude_offset_m: -126
    start_time_s: -790.1
    waypoints: [[49.3371, 17.5976], [48.2448, 12.2728]]
  - id: 1529
    speed_mps: 255.2
    altitude_m: 7506
    altitude_offset_m: -59
    start_time_s: 292.1
    waypoints: [[46.2354, 15.1637], [49.5240, 15.5482]]
  - id: 1530
    speed_mps: 258.5
    altitude_m: 9525
    altitude_offset_m: -52
    start_time_s: 1439.9
    waypoints: [[45.5621, 15.2919], [45.8067, 9.8306]]
  - id: 1531
    speed_mps: 225.0
    altitude_m: 10804
    altitude_offset_m: -142
    start_time_s: 2203.5
    waypoints: [[48.4071, 12.6765], [44.7091, 16.3525]]
  - id: 1532
    speed_mps: 259.5
    altitude_m: 9875
    altitude_offset_m: 37
    start_time_s: 1364.5
    waypoints: [[45.3858, 19.6396], [49.8350, 16.1272]]
  - id: 1533
    speed_mps: 213.8
    altitude_m: 9984
    altitude_offset_m: -142
    start_time_s: 1986.6
    waypoints: [[48.7555, 16.2787], [46.7522, 13.0509]]
  - id: 1534
    speed_mps: 250.3
    altitude_m: 8078
    altitude_offset_m: 12
    start_time_s: 3297.1
    waypoints: [[47.4659, 16.2850], [47.4397, 14.6069], [46.8268, 13.2025], [47.0243, 11.5659], [47.8537, 10.4204]]
  - id: 1535
    speed_mps: 233.2
    altitude_m: 9935
    altitude_offset_m: 75
    start_time_s: 1020.5
    waypoints: [[48.4442, 19.9564], [48.9641, 13.7510]]
  - id: 1536
    speed_mps: 228.6
    altitude_m: 9729
    altitude_offset_m: -66
    start_time_s: -175.9
    waypoints: [[48.4212, 11.1274], [48.5538, 6.7846]]
  - id: 1537
    speed_mps: 254.8
    altitude_m: 8614
    altitude_offset_m: -59
    start_time_s: 160.7
    waypoints: [[48.7237, 22.5063], [49.0902, 14.6960]]
  - id: 1538
    speed_mps: 209.2
    altitude_m: 10186
    altitude_offset_m: 107
    start_time_s: 2375.9
    waypoints: [[50.3373, 12.8280], [47.4930, 18.3524]]
  - id: 1539
    speed_mps: 229.1
    altitude_m: 7752
    altitude_offset_m: 81
    start_time_s: 1981.7
    waypoints: [[44.5081, 16.8088], [46.9925, 13.6144]]
  - id: 1540
    speed_mps: 208.5
    altitude_m: 7553
    altitude_offset_m: 80
    start_time_s: 344.1
    waypoints: [[50.0780, 16.7827], [47.1693, 20.4582]]
  - id: 1541
    speed_mps: 253.9
    altitude_m: 7101
    altitude_offset_m: -121
    start_time_s: 2868.4
    waypoints: [[43.6662, 14.5730], [44.9568, 14.9205], [46.0421, 13.8629], [47.3562, 13.8919], [48.2541, 12.4628]]
  - id: 1542
    speed_mps: 248.8
    altitude_m: 6757
    altitude_offset_m: -73
    start_time_s: 2796.7
    waypoints: [[44.5959, 17.4536], [48.2354, 20.7648]]
  - id: 1543
    speed_mps: 229.4
    altitude_m: 8201
    altitude_offset_m: -40
    start_time_s: 1051.5
    waypoints: [[47.0052, 10.3243], [49.7642, 7.1703]]
  - id: 1544
    speed_mps: 212.4
    altitude_m: 7902
    altitude_offset_m: -3
    start_time_s: 180.7
    waypoints: [[46.9244, 13.3915], [44.8158, 18.1343]]
  - id: 1545
    speed_mps: 247.7
    altitude_m: 10067
    altitude_offset_m: 77
    start_time_s: 2068.8
    waypoints: [[46.3497, 18.3675], [50.9251, 20.0256]]
  - id: 1546
    speed_mps: 240.4
    altitude_m: 7744
    altitude_offset_m: 120
    start_time_s: 1489.6
    waypoints: [[43.9305, 20.2298], [44.6645, 19.2833], [44.2462, 18.0125], [43.2905, 18.4145], [42.3849, 17.8400], [41.4435, 18.2886]]
  - id: 1547
    speed_mps: 250.5
    altitude_m: 7209
    altitude_offset_m: 23
    start_time_s: 1508.9
    waypoints: [[50.0829, 18.5113], [45.1403, 16.0830]]
  - id: 1548
    speed_mps: 206.6
    altitude_m: 6552
    altitude_offset_m: -129
    start_time_s: 2610.6
    waypoints: [[46.3675, 16.4514], [48.6763, 19.0278]]
  - id: 1549
    speed_mps: 236.8
    altitude_m: 6143
    altitude_offset_m: -140
    start_time_s: 2032.6
    waypoints: [[48.8434, 17.8173], [48.5385, 12.4852]]
  - id: 1550
    speed_mps: 238.7
    altitude_m: 11633
    altitude_offset_m: -30
    start_time_s: 2689.4
    waypoints: [[44.8794, 17.0882], [48.7196, 22.1366]]
  - id: 1551
    speed_mps: 204.1
    altitude_m: 11013
    altitude_offset_m: 133
    start_time_s: -814.6
    waypoints: [[47.7705, 20.0419], [47.5421, 19.3347], [47.8045, 18.6537], [48.3204, 18.8235], [48.6246, 18.1720], [48.4337, 17.4282]]
  - id: 1552
    speed_mps: 216.2
    altitude_m: 10012
    altitude_offset_m: -127
    start_time_s: 2271.4
    waypoints: [[49.5463, 16.8459], [46.5274, 17.4734]]
  - id: 1553
    speed_mps: 212.5
    altitude_m: 6189
    altitude_offset_m: 143
    start_time_s: 676.5
    waypoints: [[45.5946, 17.0645], [46.5749, 13.3736]]
  - id: 1554
    speed_mps: 206.7
    altitude_m: 10436
    altitude_offset_m: -146
    start_time_s: 2900.8
    waypoints: [[46.9044, 11.4947], [48.2693, 7.5842]]
  - id: 1555
    speed_mps: 208.3
    altitude_m: 10018
    altitude_offset_m: -143
    start_time_s: -32.2
    waypoints: [[47.3436, 8.8021], [49.2172, 11.7006]]
  - id: 1556
    speed_mps: 234.5
    altitude_m: 10607
    altitude_offset_m: -8
    start_time_s: 120.0
    waypoints: [[47.7145, 21.3700], [47.5756, 20.0148], [48.1989, 18.9985], [49.0236, 19.6272], [48.6462, 20.9077], [47.7658, 21.3263]]
  - id: 1557
    speed_mps: 202.1
    altitude_m: 11354
    altitude_offset_m: -129
    start_time_s: -92.1
    waypoints: [[45.2456, 12.1795], [46.4130, 12.4580], [46.8280, 10.8442], [45.9853, 9.6391]]
  - id: 1558
    speed_mps: 239.6
    altitude_m: 11506
    altitude_offset_m: -48
    start_time_s: 552.7
    waypoints: [[50.3304, 9.9315], [45.6765, 9.0002]]
  - id: 1559
    speed_mps: 209.6
    altitude_m: 11071
    altitude_offset_m: 144
    start_time_s: -259.1
    waypoints: [[45.1902, 19.3165], [47.7222, 16.0374]]
  - id: 1560
    speed_mps: 223.0
    altitude_m: 7224
    altitude_offset_m: 142
    start_time_s: -549.6
    waypoints: [[47.0676, 8.5406], [44.9697, 12.9613]]
  - id: 1561
    speed_mps: 232.3
    altitude_m: 9893
    altitude_offset_m: 87
    start_time_s: 905.1
    waypoints: [[45.0637, 8.3480], [49.4376, 10.6542]]
  - id: 1562
    speed_mps: 216.6
    altitude_m: 6679
    altitude_offset_m: 54
    start_time_s: 2195.9
    waypoints: [[45.9461, 11.2529], [45.8627, 12.8706], [46.9625, 13.2397], [47.1217, 14.8796]]
  - id: 1563
    speed_mps: 240.5
    altitude_m: 10694
    altitude_offset_m: -43
    start_time_s: 2069.1
    waypoints: [[45.6161, 12.5195], [49.6805, 12.5378]]
  - id: 1564
    speed_mps: 212.9
    altitude_m: 6189
    altitude_offset_m: -29
    start_time_s: 1178.3
    waypoints: [[48.6265, 17.4706], [44.9355, 13.7288]]
  - id: 1565
    speed_mps: 228.9
    altitude_m: 11349
    altitude_offset_m: 8
    start_time_s: 252.8
    waypoints: [[44.0591, 19.3294], [47.5776, 14.2499]]
  - id: 1566
    speed_mps: 232.2
    altitude_m: 10576
    altitude_offset_m: -48
    start_time_s: -532.6
    waypoints: [[48.3154, 11.4970], [48.8248, 17.2539]]
  - id: 1567
    speed_mps: 207.5
    altitude_m: 10236
    altitude_offset_m: 39
    start_time_s: 66.0
    waypoints: [[47.1410, 10.8901], [48.0854, 11.1937], [48.9045, 10.4199], [49.1354, 8.9891], [50.1017, 8.9991]]
  - id: 1568
    speed_mps: 214.6
    altitude_m: 6259
    altitude_offset_m: -89
    start_time_s: -499.5
    waypoints: [[45.5348, 13.0143], [45.6458, 12.1558], [46.2491, 12.0173], [46.6372, 11.3326], [47.2185, 11.6078], [47.7306, 11.1149]]
  - id: 1569
    speed_mps: 212.7
    altitude_m: 11794
    altitude_offset_m: 6
    start_time_s: 1897.9
    waypoints: [[47.1088, 11.4287], [44.5473, 15.6424]]
  - id: 1570
    speed_mps: 200.2
    altitude_m: 11618
    altitude_offset_m: -29
    start_time_s: 2657.5
    waypoints: [[47.2688, 10.1621], [44.2051, 10.4124]]
  - id: 1571
    speed_mps: 220.7
    altitude_m: 7306
    altitude_offset_m: -110
    start_time_s: 322.7
    waypoints: [[45.9177, 18.1065], [48.3349, 13.2658]]
  - id: 1572
    speed_mps: 217.1
    altitude_m: 9829
    altitude_offset_m: -100
    start_time_s: 3242.7
    waypoints: [[47.3694, 13.3083], [50.2027, 8.8713]]
  - id: 1573
    speed_mps: 218.4
    altitude_m: 8707
    altitude_offset_m: -14
    start_time_s: 2198.1
    waypoints: [[48.8769, 15.1056], [48.7456, 10.6181]]
  - id: 1574
    speed_mps: 228.3
    altitude_m: 6249
    altitude_offset_m: -41
    start_time_s: 2887.4
    waypoints: [[47.8497, 13.5173], [46.4202, 20.4718]]
  - id: 1575
    speed_mps: 239.4
    altitude_m: 9740
    altitude_offset_m: -34
    start_time_s: 1134.1
    waypoints: [[46.5108, 8.6179], [45.3530, 13.4791]]
  - id: 1576
    speed_mps: 246.9
    altitude_m: 8383
    altitude_offset_m: 128
    start_time_s: 835.1
    waypoints: [[49.0165, 16.7808], [47.9011, 9.1243]]
  - id: 1577
    speed_mps: 236.5
    altitude_m: 11684
    altitude_offset_m: -65
    start_time_s: -698.3
    waypoints: [[46.8802, 14.7351], [47.1622, 19.4306]]
  - id: 1578
    speed_mps: 256.2
    altitude_m: 7254
    altitude_offset_m: -37
    start_time_s: 2939.0
    waypoints: [[49.6187, 16.3666], [48.3552, 20.9991]]
  - id: 1579
    speed_mps: 207.2
    altitude_m: 10138
    altitude_offset_m: -38
    start_time_s: 2236.5
    waypoints: [[45.7050, 21.4558], [45.8457, 20.1397], [46.7582, 20.3893], [47.0995, 19.1245]]
  - id: 1580
    speed_mps: 245.7
    altitude_m: 7553
    altitude_offset_m: 134
    start_time_s: 2320.0
    waypoints: [[47.0474, 10.9732], [47.5244, 11.6763], [47.1317, 12.4855], [47.1312, 13.4770], [46.5672, 14.0180], [45.9031, 13.8476]]
  - id: 1581
    speed_mps: 249.2
    altitude_m: 9071
    altitude_offset_m: 146
    start_time_s: -61.2
    waypoints: [[47.4164, 13.7172], [48.8117, 20.8436]]
  - id: 1582
    speed_mps: 203.2
    altitude_m: 6800
    altitude_offset_m: 74
    start_time_s: 2692.7
    waypoints: [[48.5601, 8.7923], [47.6088, 8.7288], [47.0934, 9.9109], [47.7978, 10.8586], [48.4569, 9.8288]]
  - id: 1583
    speed_mps: 219.5
    altitude_m: 11650
    altitude_offset_m: -149
    start_time_s: 2587.8
    waypoints: [[48.3505, 15.9447], [48.5540, 11.2978]]
  - id: 1584
    speed_mps: 250.2
    altitude_m: 9644
    altitude_offset_m: 8
    start_time_s: -561.0
    waypoints: [[45.9409, 10.2253], [45.7192, 15.3110]]
  - id: 1585
    speed_mps: 201.2
    altitude_m: 11497
    altitude_offset_m: 136
    start_time_s: 2824.4
    waypoints: [[44.9835, 14.0660], [47.2846, 17.5646]]
  - id: 1586
    speed_mps: 213.6
    altitude_m: 10258
    altitude_offset_m: -76
    start_time_s: 1236.0
    waypoints: [[46.4174, 9.2936], [47.9724, 12.6146]]
  - id: 1587
    speed_mps: 207.4
    altitude_m: 10188
    altitude_offset_m: 79
    start_time_s: 1341.8
    waypoints: [[47.7311, 14.5850], [45.1740, 18.2412]]
  - id: 1588
    speed_mps: 219.2
    altitude_m: 8783
    altitude_offset_m: 54
    start_time_s: 1790.1
    waypoints: [[46.2889, 17.8549], [47.2008, 23.1159]]
  - id: 1589
    speed_mps: 213.6
    altitude_m: 6187
    altitude_offset_m: 12
    start_time_s: -187.7
    waypoints: [[44.2525, 10.6901], [47.9228, 10.9981]]
  - id: 1590
    speed_mps: 251.2
    altitude_m: 6215
    altitude_offset_m: 133
    start_time_s: 358.1
    waypoints: [[49.7130, 11.1913], [46.6751, 9.7726]]
  - id: 1591
    speed_mps: 203.3
    altitude_m: 8499
    altitude_offset_m: -68
    start_time_s: 1203.5
    waypoints: [[49.4273, 12.4491], [45.9831, 12.6322]]
  - id: 1592
    speed_mps: 253.4
    altitude_m: 11640
    altitude_offset_m: 139
    start_time_s: 2614.0
    waypoints: [[45.1196, 9.8806], [46.3615, 10.7257], [46.9668, 8.9271], [45.7694, 7.9482], [46.3746, 6.1689]]
  - id: 1593
    speed_mps: 240.9
    altitude_m: 9617
    altitude_offset_m: -61
    start_time_s: 2867.6
    waypoints: [[48.3706, 13.3686], [47.3440, 5.4110]]
  - id: 1594
    speed_mps: 228.1
    altitude_m: 11065
    altitude_offset_m: 106
    start_time_s: 682.2
    waypoints: [[45.0960, 15.5411], [45.9329, 16.7352], [45.2395, 18.1055], [44.0695, 17.8569]]
  - id: 1595
    speed_mps: 245.8
    altitude_m: 7011
    altitude_offset_m: 57
    start_time_s: 846.1
    waypoints: [[49.4204, 18.8210], [47.2256, 14.8225]]
  - id: 1596
    speed_mps: 202.0
    altitude_m: 8855
    altitude_offset_m: 21
    start_time_s: 164.1
    waypoints: [[49.7826, 9.0397], [46.5821, 8.6973]]
  - id: 1597
    speed_mps: 243.2
    altitude_m: 8616
    altitude_offset_m: -17
    start_time_s: -637.4
    waypoints: [[47.7553, 24.3913], [48.8254, 16.3677]]
  - id: 1598
    speed_mps: 205.2
    altitude_m: 9209
    altitude_offset_m: -103
    start_time_s: 2539.0
    waypoints: [[50.2972, 14.0000], [47.5882, 19.2211]]
  - id: 1599
    speed_mps: 243.9
    altitude_m: 7406
    altitude_offset_m: -46
    start_time_s: -864.5
    waypoints: [[48.6308, 13.8168], [48.2684, 20.2051]]
  - id: 1600
    speed_mps: 222.6
    altitude_m: 6781
    altitude_offset_m: 113
    start_time_s: -746.7
    waypoints: [[47.5127, 12.4297], [48.4118, 8.3116]]
  - id: 1601
    speed_mps: 254.1
    altitude_m: 7471
    altitude_offset_m: 13
    start_time_s: 1096.6
    waypoints: [[49.7649, 15.5030], [47.7964, 23.2663]]
  - id: 1602
    speed_mps: 237.9
    altitude_m: 9280
    altitude_offset_m: -109
    start_time_s: 3255.8
    waypoints: [[49.7745, 20.4965], [48.7711, 19.9792], [48.9462, 18.3922], [49.9682, 17.9675], [50.3634, 19.5008]]
  - id: 1603
    speed_mps: 233.9
    altitude_m: 8461
    altitude_offset_m: 27
    start_time_s: -869.7
    waypoints: [[49.4951, 11.0115], [46.3680, 12.7067]]
  - id: 1604
    speed_mps: 223.9
    altitude_m: 8471
    altitude_offset_m: 6
    start_time_s: -807.6
    waypoints: [[48.7161, 15.9989], [48.9966, 22.2932]]
  - id: 1605
    speed_mps: 256.4
    altitude_m: 11891
    altitude_offset_m: 116
    start_time_s: 786.7
    waypoints: [[46.2192, 20.7008], [46.9757, 12.1968]]
  - id: 1606
    speed_mps: 253.5
    altitude_m: 10500
    altitude_offset_m: 118
    start_time_s: -593.2
    waypoints: [[46.2102, 18.4855], [50.2596, 22.4965]]
  - id: 1607
    speed_mps: 259.7
    altitude_m: 6450
    altitude_offset_m: 114
    start_time_s: 421.9
    waypoints: [[49.0886, 17.5695], [47.8265, 12.3185]]
  - id: 1608
    speed_mps: 231.0
    altitude_m: 10074
    altitude_offset_m: -105
    start_time_s: 1007.9
    waypoints: [[50.0480, 7.0809], [47.5492, 13.1337]]
  - id: 1609
    speed_mps: 247.5
    altitude_m: 6953
    altitude_offset_m: 3
    start_time_s: 35.6
    waypoints: [[44.1961, 14.3402], [48.0383, 17.5966]]
  - id: 1610
    speed_mps: 200.0
    altitude_m: 10389
    altitude_offset_m: -1
    start_time_s: 663.9
    waypoints: [[48.6022, 11.6760], [47.9486, 17.0193]]
  - id: 1611
    speed_mps: 213.0
    altitude_m: 7695
    altitude_offset_m: -21
    start_time_s: 4.4
    waypoints: [[46.4723, 14.8237], [47.0556, 13.7069], [47.9996, 13.9803], [48.6685, 15.0203]]
  - id: 1612
    speed_mps: 228.9
    altitude_m: 8927
    altitude_offset_m: 110
    start_time_s: 12.4
    waypoints: [[48.1950, 15.6882], [44.2395, 11.0741]]
  - id: 1613
    speed_mps: 234.8
    altitude_m: 6566
    altitude_offset_m: 135
    start_time_s: 3115.0
    waypoints: [[49.3757, 18.7768], [49.0181, 16.1662], [49.9756, 13.9238], [51.6728, 13.2960]]
  - id: 1614
    speed_mps: 228.7
    altitude_m: 7800
    altitude_offset_m: -112
    start_time_s: 680.8
    waypoints: [[45.6625, 14.8175], [50.2475, 11.0386]]
  - id: 1615
    speed_mps: 203.6
    altitude_m: 9227
    altitude_offset_m: 89
    start_time_s: 2568.2
    waypoints: [[46.7159, 10.4449], [49.8051, 12.5073]]
  - id: 1616
    speed_mps: 254.9
    altitude_m: 9704
    altitude_offset_m: -26
    start_time_s: 1694.7
    waypoints: [[47.2686, 13.0948], [50.6029, 14.0153]]
  - id: 1617
    speed_mps: 232.2
    altitude_m: 8866
    altitude_offset_m: -29
    start_time_s: -465.1
    waypoints: [[45.5922, 11.2875], [49.6063, 12.0855]]
  - id: 1618
    speed_mps: 220.1
    altitude_m: 10969
    altitude_offset_m: -143
    start_time_s: 266.4
    waypoints: [[49.0742, 15.6521], [46.5016, 13.0708]]
  - id: 1619
    speed_mps: 231.1
    altitude_m: 9721
    altitude_offset_m: 3
    start_time_s: 2485.6
    waypoints: [[47.9400, 20.8102], [47.2978, 19.0600], [48.1360, 17.5000], [49.4581, 17.8589]]
  - id: 1620
    speed_mps: 207.8
    altitude_m: 8130
    altitude_offset_m: 34
    start_time_s: 1147.0
    waypoints: [[48.2363, 11.8655], [44.4505, 8.9849]]
  - id: 1621
    speed_mps: 236.0
    altitude_m: 9012
    altitude_offset_m: 62
    start_time_s: -894.6
    waypoints: [[44.2004, 15.5292], [47.8229, 11.4893]]
  - id: 1622
    speed_mps: 201.1
    altitude_m: 6392
    altitude_offset_m: -109
    start_time_s: 2064.8
    waypoints: [[46.8247, 13.6257], [49.0844, 10.0583]]
  - id: 1623
    speed_mps: 224.4
    altitude_m: 7587
    altitude_offset_m: -63
    start_time_s: 3208.2
    waypoints: [[49.3654, 13.4216], [45.5239, 9.9883]]
  - id: 1624
    speed_mps: 210.0
    altitude_m: 10392
    altitude_offset_m: 11
    start_time_s: 1210.3
    waypoints: [[48.1642, 21.6157], [47.3101, 17.6099]]
  - id: 1625
    speed_mps: 213.4
    altitude_m: 9079
    altitude_offset_m: -69
    start_time_s: 575.1
    waypoints: [[46.0192, 11.6969], [47.1025, 18.7356]]
  - id: 1626
    speed_mps: 203.6
    altitude_m: 10033
    altitude_offset_m: 113
    start_time_s: 182.6
    waypoints: [[48.6687, 19.4939], [47.7287, 19.5036], [46.9513, 20.2838], [46.3120, 19.2801]]
  - id: 1627
    speed_mps: 221.7
    altitude_m: 11225
    altitude_offset_m: -16
    start_time_s: 189.8
    waypoints: [[47.4005, 13.5759], [47.4039, 12.1608], [46.4464, 12.1227], [45.8553, 13.2108], [44.9941, 12.6133], [44.1666, 13.2904]]
  - id: 1628
    speed_mps: 250.5
    altitude_m: 8645
    altitude_offset_m: -141
    start_time_s: -108.3
    waypoints: [[49.0992, 17.6910], [47.1816, 12.5676]]
  - id: 1629
    speed_mps: 209.3
    altitude_m: 10051
    altitude_offset_m: 13
    start_time_s: -835.4
    waypoints: [[47.9199, 7.8033], [48.3214, 9.7778], [47.6346, 11.5623], [46.4043, 12.4721]]
  - id: 1630
    speed_mps: 227.1
    altitude_m: 10133
    altitude_offset_m: -100
    start_time_s: 250.7
    waypoints: [[45.0634, 17.4351], [49.3626, 15.1639]]
  - id: 1631
    speed_mps: 219.5
    altitude_m: 7030
    altitude_offset_m: 70
    start_time_s: 1926.8
    waypoints: [[47.7805, 17.6601], [46.0800, 12.9651]]
  - id: 1632
    speed_mps: 259.7
    altitude_m: 10675
    altitude_offset_m: -28
    start_time_s: 2311.5
    waypoints: [[47.3484, 18.0552], [44.5018, 14.2403]]
  - id: 1633
    speed_mps: 202.1
    altitude_m: 8449
    altitude_offset_m: 125
    start_time_s: -118.1
    waypoints: [[47.9047, 20.1145], [45.9441, 16.6534]]
  - id: 1634
    speed_mps: 210.3
    altitude_m: 11925
    altitude_offset_m: -102
    start_time_s: 2537.6
    waypoints: [[47.7945, 11.6462], [47.5742, 15.9209]]
  - id: 1635
    speed_mps: 230.0
    altitude_m: 8529
    altitude_offset_m: 60
    start_time_s: 2136.2
    waypoints: [[45.2450, 15.6239], [46.6532, 19.6801]]
  - id: 1636
    speed_mps: 209.3
    altitude_m: 8187
    altitude_offset_m: 56
    start_time_s: -790.7
    waypoints: [[46.8257, 14.3403], [46.3169, 15.6570], [45.4490, 14.8381], [45.9145, 13.5095]]
  - id: 1637
    speed_mps: 238.7
    altitude_m: 8106
    altitude_offset_m: -40
    start_time_s: -382.3
    waypoints: [[44.9631, 20.4186], [46.1750, 19.2260], [45.8868, 17.1473], [44.4245, 16.9114]]
  - id: 1638
    speed_mps: 225.1
    altitude_m: 6006
    altitude_offset_m: 102
    start_time_s: 1146.9
    waypoints: [[45.0306, 9.7930], [48.5113, 15.3283]]
  - id: 1639
    speed_mps: 222.4
    altitude_m: 7253
    altitude_offset_m: 100
    start_time_s: 339.1
    waypoints: [[49.5969, 9.7413], [49.1653, 10.3531], [49.5427, 11.0439], [50.1231, 11.1835], [50.6434, 10.7564], [50.7024, 9.8344]]
  - id: 1640
    speed_mps: 256.4
    altitude_m: 8284
    altitude_offset_m: 137
    start_time_s: 3195.1
    waypoints: [[47.2421, 6.5850], [45.9799, 10.9593]]
  - id: 1641
    speed_mps: 228.8
    altitude_m: 8794
    altitude_offset_m: 30
    start_time_s: 1610.2
    waypoints: [[49.1829, 12.6178], [46.1303, 18.6513]]
  - id: 1642
    speed_mps: 201.8
    altitude_m: 6795
    altitude_offset_m: -88
    start_time_s: 2489.9
    waypoints: [[46.7315, 18.8136], [49.1234, 17.2135]]
  - id: 1643
    speed_mps: 230.8
    altitude_m: 6573
    altitude_offset_m: 99
    start_time_s: -721.1
    waypoints: [[45.5871, 13.1395], [46.4106, 5.5334]]
  - id: 1644
    speed_mps: 221.2
    altitude_m: 7839
    altitude_offset_m: -95
    start_time_s: -735.9
    waypoints: [[47.6136, 13.1645], [47.9453, 11.4897], [46.9351, 10.6073], [47.5961, 9.1788]]
  - id: 1645
    speed_mps: 204.4
    altitude_m: 11910
    altitude_offset_m: 66
    start_time_s: -845.5
    waypoints: [[46.8583, 11.8528], [45.0764, 15.4659]]
  - id: 1646
    speed_mps: 209.2
    altitude_m: 8679
    altitude_offset_m: -59
    start_time_s: 2839.2
    waypoints: [[50.3884, 19.1565], [47.0655, 20.4448]]
  - id: 1647
    speed_mps: 200.4
    altitude_m: 7537
    altitude_offset_m: -34
    start_time_s: 2692.2
    waypoints: [[44.7343, 9.8359], [48.4819, 10.7467]]
  - id: 1648
    speed_mps: 258.7
    altitude_m: 6768
    altitude_offset_m: -53
    start_time_s: -276.3
    waypoints: [[46.8096, 10.3795], [49.4761, 15.7650]]
  - id: 1649
    speed_mps: 246.9
    altitude_m: 9349
    altitude_offset_m: 35
    start_time_s: 1548.0
    waypoints: [[46.4000, 13.6036], [51.5462, 15.7705]]
  - id: 1650
    speed_mps: 231.1
    altitude_m: 6832
    altitude_offset_m: 110
    start_time_s: 866.3
    waypoints: [[46.7119, 16.5595], [44.7247, 10.5510]]
  - id: 1651
    speed_mps: 241.8
    altitude_m: 10438
    altitude_offset_m: 99
    start_time_s: 1869.7
    waypoints: [[45.7399, 11.4173], [45.9890, 6.0358]]
  - id: 1652
    speed_mps: 259.0
    altitude_m: 8115
    altitude_offset_m: -146
    start_time_s: 3220.8
    waypoints: [[48.8581, 13.7695], [48.9168, 15.1282], [48.4940, 16.3241], [47.6114, 16.0990], [47.6072, 14.7710]]
  - id: 1653
    speed_mps: 223.8
    altitude_m: 10013
    altitude_offset_m: 106
    start_time_s: -491.2
    waypoints: [[48.0432, 11.3664], [45.5783, 8.1588]]
  - id: 1654
    speed_mps: 208.9
    altitude_m: 9243
    altitude_offset_m: 59
    start_time_s: -238.6
    waypoints: [[47.7261, 8.0134], [44.8029, 13.5371]]
  - id: 1655
    speed_mps: 200.4
    altitude_m: 11515
    altitude_offset_m: -36
    start_time_s: 634.2
    waypoints: [[48.5637, 8.1300], [45.9415, 11.6027]]
  - id: 1656
    speed_mps: 256.6
    altitude_m: 7875
    altitude_offset_m: 113
    start_time_s: 3092.2
    waypoints: [[46.5326, 16.5313], [49.3941, 13.9099]]
  - id: 1657
    speed_mps: 204.0
    altitude_m: 8039
    altitude_offset_m: -68
    start_time_s: 2041.3
    waypoints: [[44.9121, 8.9322], [48.1287, 13.9340]]
  - id: 1658
    speed_mps: 243.6
    altitude_m: 11808
    altitude_offset_m: 104
    start_time_s: -258.0
    waypoints: [[46.4413, 16.5202], [49.1792, 11.9586]]
  - id: 1659
    speed_mps: 259.6
    altitude_m: 10675
    altitude_offset_m: 136
    start_time_s: -132.0
    waypoints: [[50.6945, 21.0132], [46.9677, 18.8256]]
  - id: 1660
    speed_mps: 250.7
    altitude_m: 8880
    altitude_offset_m: 61
    start_time_s: 881.4
    waypoints: [[50.4557, 15.1209], [46.0063, 16.8267]]
  - id: 1661
    speed_mps: 259.8
    altitude_m: 9857
    altitude_offset_m: -47
    start_time_s: -311.7
    waypoints: [[47.7003, 9.3614], [45.0750, 15.2827]]
  - id: 1662
    speed_mps: 229.3
    altitude_m: 8050
    altitude_offset_m: -38
    start_time_s: 2587.5
    waypoints: [[45.3171, 15.6391], [48.6079, 13.8474]]
  - id: 1663
    speed_mps: 214.7
    altitude_m: 8561
    altitude_offset_m: -62
    start_time_s: -464.8
    waypoints: [[47.0330, 8.3571], [50.6112, 9.9631]]
  - id: 1664
    speed_mps: 255.1
    altitude_m: 11204
    altitude_offset_m: -22
    start_time_s: 1853.8
    waypoints: [[49.7922, 19.6728], [46.2742, 16.2963]]
  - id: 1665
    speed_mps: 247.0
    altitude_m: 8521
    altitude_offset_m: -104
    start_time_s: 1472.8
    waypoints: [[48.0518, 11.2076], [44.5898, 17.2201]]
  - id: 1666
    speed_mps: 253.0
    altitude_m: 6747
    altitude_offset_m: 110
    start_time_s: 2274.4
    waypoints: [[46.2190, 22.4474], [46.1833, 17.3767]]
  - id: 1667
    speed_mps: 220.2
    altitude_m: 8442
    altitude_offset_m: -46
    start_time_s: 1784.9
    waypoints: [[47.6406, 13.9788], [44.8698, 15.8861]]
  - id: 1668
    speed_mps: 247.9
    altitude_m: 6790
    altitude_offset_m: -84
    start_time_s: 2283.9
    waypoints: [[43.8435, 15.8588], [48.9626, 17.5665]]
  - id: 1669
    speed_mps: 224.3
    altitude_m: 7411
    altitude_offset_m: -89
    start_time_s: 186.3
    waypoints: [[46.1096, 16.7390], [47.8996, 9.5308]]
  - id: 1670
    speed_mps: 258.2
    altitude_m: 8792
    altitude_offset_m: 29
    start_time_s: 716.7
    waypoints: [[49.4208, 14.3257], [45.9806, 9.6614]]
  - id: 1671
    speed_mps: 227.6
    altitude_m: 11540
    altitude_offset_m: -132
    start_time_s: 1086.8
    waypoints: [[48.0930, 10.2154], [44.5775, 13.5643]]
  - id: 1672
    speed_mps: 257.9
    altitude_m: 11743
    altitude_offset_m: 89
    start_time_s: 1477.2
    waypoints: [[45.1128, 12.1022], [48.7508, 11.6748]]
  - id: 1673
    speed_mps: 239.4
    altitude_m: 11524
    altitude_offset_m: 107
    start_time_s: 1858.1
    waypoints: [[47.8153, 10.9576], [48.8728, 17.6421]]
  - id: 1674
    speed_mps: 201.1
    altitude_m: 8075
    altitude_offset_m: -56
    start_time_s: 186.2
    waypoints: [[47.6898, 11.8712], [48.2287, 11.0468], [48.9777, 10.7675], [49.1849, 9.6329], [48.7717, 8.6402]]
  - id: 1675
    speed_mps: 256.6
    altitude_m: 7189
    altitude_offset_m: -98
    start_time_s: -410.0
    waypoints: [[45.2742, 14.4775], [46.8841, 13.8974], [48.3226, 15.1249], [48.9882, 17.4263]]
  - id: 1676
    speed_mps: 251.4
    altitude_m: 11019
    altitude_offset_m: 140
    start_time_s: -842.7
    waypoints: [[44.3190, 12.9800], [48.1647, 7.5860]]
  - id: 1677
    speed_mps: 241.1
    altitude_m: 10965
    altitude_offset_m: -26
    start_time_s: 414.4
    waypoints: [[45.6114, 15.8173], [46.6374, 15.9124], [47.1187, 14.5834], [46.9655, 13.0915], [45.9403, 12.9797], [45.4591, 11.6788]]
  - id: 1678
    speed_mps: 230.7
    altitude_m: 7885
    altitude_offset_m: 143
    start_time_s: 1769.4
    waypoints: [[48.4555, 20.4692], [48.8279, 13.7479]]
  - id: 1679
    speed_mps: 204.9
    altitude_m: 10042
    altitude_offset_m: 55
    start_time_s: 3013.4
    waypoints: [[45.7220, 17.7187], [49.8795, 16.8971]]
  - id: 1680
    speed_mps: 259.6
    altitude_m: 8958
    altitude_offset_m: 46
    start_time_s: 2220.0
    waypoints: [[46.9485, 6.9400], [44.5907, 12.1082]]
  - id: 1681
    speed_mps: 202.0
    altitude_m: 7682
    altitude_offset_m: 20
    start_time_s: 3263.2
    waypoints: [[47.1144, 11.5945], [46.4937, 12.6635], [46.5563, 14.0551], [45.9189, 15.0920], [46.1760, 16.4239]]
  - id: 1682
    speed_mps: 214.9
    altitude_m: 6799
    altitude_offset_m: -127
    start_time_s: 2137.1
    waypoints: [[46.8914, 20.3959], [51.2016, 19.4577]]
  - id: 1683
    speed_mps: 232.2
    altitude_m: 6455
    altitude_offset_m: -107
    start_time_s: 1606.0
    waypoints: [[45.9748, 19.7213], [46.8998, 18.9693], [47.8226, 19.7399], [48.6169, 18.6857], [48.4304, 17.1099]]
  - id: 1684
    speed_mps: 220.0
    altitude_m: 11588
    altitude_offset_m: 73
    start_time_s: -366.8
    waypoints: [[43.9150, 14.1814], [47.7652, 15.7900]]
  - id: 1685
    speed_mps: 206.0
    altitude_m: 11110
    altitude_offset_m: -44
    start_time_s: 2635.0
    waypoints: [[46.7628, 18.3438], [49.5616, 19.9461]]
  - id: 1686
    speed_mps: 227.0
    altitude_m: 11393
    altitude_offset_m: -58
    start_time_s: -98.4
    waypoints: [[48.3428, 9.1458], [43.2582, 7.7896]]
  - id: 1687
    speed_mps: 216.9
    altitude_m: 11724
    altitude_offset_m: 131
    start_time_s: 67.1
    waypoints: [[49.2782, 11.8659], [45.4327, 7.3439]]
  - id: 1688
    speed_mps: 253.9
    altitude_m: 11561
    altitude_offset_m: -75
    start_time_s: 291.6
    waypoints: [[49.5439, 18.0473], [48.1944, 10.7874]]
  - id: 1689
    speed_mps: 210.5
    altitude_m: 9441
    altitude_offset_m: 2
    start_time_s: 838.3
    waypoints: [[47.5753, 12.4386], [44.6604, 13.7837]]
  - id: 1690
    speed_mps: 254.9
    altitude_m: 8488
    altitude_offset_m: -12
    start_time_s: 2068.3
    waypoints: [[47.3465, 14.6494], [45.1324, 21.8048]]
  - id: 1691
    speed_mps: 240.5
    altitude_m: 8982
    altitude_offset_m: 104
    start_time_s: 2768.2
    waypoints: [[45.7897, 15.7640], [47.0347, 10.4687]]
  - id: 1692
    speed_mps: 259.3
    altitude_m: 10458
    altitude_offset_m: -93
    start_time_s: 2055.5
    waypoints: [[50.9019, 18.8654], [46.9411, 14.2787]]
  - id: 1693
    speed_mps: 230.3
    altitude_m: 8981
    altitude_offset_m: -50
    start_time_s: 1114.9
    waypoints: [[44.6672, 12.9278], [48.0624, 14.5281]]
  - id: 1694
    speed_mps: 201.3
    altitude_m: 8763
    altitude_offset_m: -48
    start_time_s: 1172.1
    waypoints: [[43.8438, 13.3670], [47.5015, 17.4268]]
  - id: 1695
    speed_mps: 228.9
    altitude_m: 8515
    altitude_offset_m: -105
    start_time_s: -852.0
    waypoints: [[48.0147, 10.8195], [48.0129, 5.9331]]
  - id: 1696
    speed_mps: 206.6
    altitude_m: 8171
    altitude_offset_m: -9
    start_time_s: 950.4
    waypoints: [[47.1330, 16.1607], [48.9433, 11.1816]]
  - id: 1697
    speed_mps: 259.5
    altitude_m: 6184
    altitude_offset_m: 77
    start_time_s: 1090.1
    waypoints: [[47.4829, 15.6220], [47.6258, 6.9187]]
  - id: 1698
    speed_mps: 223.5
    altitude_m: 6736
    altitude_offset_m: 74
    start_time_s: 3053.5
    waypoints: [[49.5397, 9.3676], [48.5643, 9.3363], [48.0501, 10.5828], [48.6358, 11.7568], [49.5803, 12.1300]]
  - id: 1699
    speed_mps: 257.6
    altitude_m: 10009
    altitude_offset_m: -53
    start_time_s: 1950.6
    waypoints: [[45.9849, 6.7370], [47.9434, 10.7476]]
  - id: 1700
    speed_mps: 239.1
    altitude_m: 11958
    altitude_offset_m: 49
    start_time_s: 946.2
    waypoints: [[44.1514, 11.4591], [47.4585, 13.4947]]
  - id: 1701
    speed_mps: 200.5
    altitude_m: 11816
    altitude_offset_m: -6
    start_time_s: 1742.0
    waypoints: [[49.4869, 17.6195], [48.0330, 17.3598], [47.8847, 15.1848], [49.3168, 14.7249]]
  - id: 1702
    speed_mps: 248.4
    altitude_m: 9333
    altitude_offset_m: -38
    start_time_s: 1186.8
    waypoints: [[49.0713, 17.9700], [48.8346, 12.2889]]
  - id: 1703
    speed_mps: 225.8
    altitude_m: 7245
    altitude_offset_m: 74
    start_time_s: 1980.0
    waypoints: [[46.9785, 19.0530], [47.8407, 14.8106]]
  - id: 1704
    speed_mps: 255.5
    altitude_m: 8367
    altitude_offset_m: 32
    start_time_s: 1744.2
    waypoints: [[49.2189, 8.8635], [48.2507, 17.0647]]
  - id: 1705
    speed_mps: 209.0
    altitude_m: 9407
    altitude_offset_m: -114
    start_time_s: 1120.1
    waypoints: [[45.4346, 18.9006], [49.0257, 14.1616]]
  - id: 1706
    speed_mps: 222.4
    altitude_m: 9112
    altitude_offset_m: -41
    start_time_s: -806.6
    waypoints: [[49.8795, 19.8690], [47.7416, 14.2669]]
  - id: 1707
    speed_mps: 206.6
    altitude_m: 6035
    altitude_offset_m: 46
    start_time_s: -480.1
    waypoints: [[45.8998, 21.8039], [48.6278, 16.6012]]
  - id: 1708
    speed_mps: 241.3
    altitude_m: 9883
    altitude_offset_m: -63
    start_time_s: -44.2
    waypoints: [[48.4469, 9.8088], [47.6588, 9.9899], [47.6510, 8.8063], [48.4407, 8.6418], [48.3321, 7.4524]]
  - id: 1709
    speed_mps: 210.0
    altitude_m: 7926
    altitude_offset_m: 32
    start_time_s: 1650.3
    waypoints: [[46.0916, 8.4784], [45.7844, 12.5773]]
  - id: 1710
    speed_mps: 220.1
    altitude_m: 6477
    altitude_offset_m: -92
    start_time_s: 1188.1
    waypoints: [[49.3499, 13.2125], [46.5729, 8.3207]]
  - id: 1711
    speed_mps: 222.5
    altitude_m: 11678
    altitude_offset_m: -69
    start_time_s: 1799.5
    waypoints: [[46.1976, 21.2035], [47.1953, 19.3464], [48.8055, 19.5829], [48.5557, 22.0041]]
  - id: 1712
    speed_mps: 205.5
    altitude_m: 9115
    altitude_offset_m: -88
    start_time_s: 3220.2
    waypoints: [[47.3017, 17.2763], [50.1675, 19.3125]]
  - id: 1713
    speed_mps: 239.9
    altitude_m: 11396
    altitude_offset_m: 95
    start_time_s: -873.7
    waypoints: [[46.3656, 10.9884], [50.4782, 15.7402]]
  - id: 1714
    speed_mps: 252.4
    altitude_m: 11898
    altitude_offset_m: -10
    start_time_s: 367.3
    waypoints: [[44.4113, 13.8111], [47.8649, 20.5090]]
  - id: 1715
    speed_mps: 213.4
    altitude_m: 9237
    altitude_offset_m: -115
    start_time_s: -877.7
    waypoints: [[50.0122, 18.6054], [45.3645, 21.2012]]
  - id: 1716
    speed_mps: 229.2
    altitude_m: 8559
    altitude_offset_m: 28
    start_time_s: 3045.8
    waypoints: [[51.3685, 16.5035], [46.5623, 16.0873]]
  - id: 1717
    speed_mps: 242.5
    altitude_m: 11871
    altitude_offset_m: -89
    start_time_s: 2435.4
    waypoints: [[47.3938, 20.4509], [48.1258, 18.9741], [47.7798, 17.2063], [46.8008, 16.1000], [46.8696, 14.2997]]
  - id: 1718
    speed_mps: 257.2
    altitude_m: 8503
    altitude_offset_m: -142
    start_time_s: 1127.6
    waypoints: [[46.2412, 18.6282], [47.1926, 11.1134]]
  - id: 1719
    speed_mps: 251.4
    altitude_m: 11464
    altitude_offset_m: 134
    start_time_s: 27.8
    waypoints: [[47.6988, 23.2126], [48.3584, 15.8662]]
  - id: 1720
    speed_mps: 224.7
    altitude_m: 7999
    altitude_offset_m: -125
    start_time_s: 1347.6
    waypoints: [[46.4226, 8.2619], [47.1331, 13.0411]]
  - id: 1721
    speed_mps: 232.4
    altitude_m: 7264
    altitude_offset_m: 135
    start_time_s: 2254.0
    waypoints: [[46.9781, 17.7465], [45.5252, 13.9014]]
  - id: 1722
    speed_mps: 217.0
    altitude_m: 8934
    altitude_offset_m: -31
    start_time_s: 2155.2
    waypoints: [[45.1421, 19.0549], [46.0446, 18.5624], [46.0779, 17.1710], [46.8584, 16.3444], [47.7982, 16.6744], [48.2993, 15.4390]]
  - id: 1723
    speed_mps: 230.8
    altitude_m: 9350
    altitude_offset_m: -114
    start_time_s: 1123.0
    waypoints: [[49.6744, 19.1813], [48.2923, 14.7016]]
  - id: 1724
    speed_mps: 244.3
    altitude_m: 6593
    altitude_offset_m: 107
    start_time_s: 1931.1
    waypoints: [[46.8259, 15.1536], [47.1985, 21.1904]]
  - id: 1725
    speed_mps: 242.8
    altitude_m: 9190
    altitude_offset_m: 46
    start_time_s: 2078.9
    waypoints: [[50.4502, 14.0373], [46.8537, 20.3209]]
  - id: 1726
    speed_mps: 255.4
    altitude_m: 10809
    altitude_offset_m: 35
    start_time_s: 1258.0
    waypoints: [[49.0119, 21.1893], [48.7692, 15.5062]]
  - id: 1727
    speed_mps: 249.3
    altitude_m: 6918
    altitude_offset_m: -106
    start_time_s: -488.6
    waypoints: [[47.5751, 21.9908], [46.0051, 17.0686]]
  - id: 1728
    speed_mps: 240.4
    altitude_m: 9562
    altitude_offset_m: 135
    start_time_s: 1055.1
    waypoints: [[46.9301, 17.7472], [44.9520, 22.8308]]
  - id: 1729
    speed_mps: 256.2
    altitude_m: 6569
    altitude_offset_m: 102
    start_time_s: -858.7
    waypoints: [[48.2517, 7.5873], [49.0241, 14.8062]]
  - id: 1730
    speed_mps: 250.5
    altitude_m: 8489
    altitude_offset_m: 11
    start_time_s: -478.0
    waypoints: [[49.3574, 16.1975], [48.2748, 21.7051]]
  - id: 1731
    speed_mps: 214.9
    altitude_m: 9354
    altitude_offset_m: -26
    start_time_s: 2996.7
    waypoints: [[47.2237, 15.4267], [44.9639, 19.9901]]
  - id: 1732
    speed_mps: 206.9
    altitude_m: 10335
    altitude_offset_m: 147
    start_time_s: 1664.3
    waypoints: [[49.9091, 20.1092], [45.2900, 20.4936]]
  - id: 1733
    speed_mps: 229.3
    altitude_m: 8706
    altitude_offset_m: 131
    start_time_s: 240.6
    waypoints: [[45.9357, 14.2982], [46.4030, 18.9933]]
  - id: 1734
    speed_mps: 259.9
    altitude_m: 9183
    altitude_offset_m: -51
    start_time_s: 678.2
    waypoints: [[46.2632, 10.6923], [49.8398, 16.1725]]
  - id: 1735
    speed_mps: 252.8
    altitude_m: 10426
    altitude_offset_m: -23
    start_time_s: 1153.5
    waypoints: [[47.0503, 15.5437], [50.3401, 19.9832]]
  - id: 1736
    speed_mps: 243.1
    altitude_m: 9710
    altitude_offset_m: 15
    start_time_s: 2821.1
    waypoints: [[45.5351, 13.9906], [46.2007, 14.6486], [46.4642, 15.7549], [47.2668, 15.6185], [47.3204, 14.4298]]
  - id: 1737
    speed_mps: 243.0
    altitude_m: 7492
    altitude_offset_m: 51
    start_time_s: -793.8
    waypoints: [[46.4948, 16.9580], [46.3311, 18.2309], [45.6549, 19.0697], [44.8626, 18.4853], [44.7739, 17.2330], [43.8850, 17.1170]]
  - id: 1738
    speed_mps: 243.1
    altitude_m: 7365
    altitude_offset_m: 149
    start_time_s: 541.0
    waypoints: [[45.1019, 7.8663], [50.5833, 9.6785]]
  - id: 1739
    speed_mps: 209.5
    altitude_m: 8211
    altitude_offset_m: 83
    start_time_s: -21.0
    waypoints: [[45.4348, 7.3363], [47.0608, 11.0958]]
  - id: 1740
    speed_mps: 225.7
    altitude_m: 11436
    altitude_offset_m: -84
    start_time_s: 3291.9
    waypoints: [[47.7786, 20.6304], [48.6365, 16.2941]]
  - id: 1741
    speed_mps: 236.7
    altitude_m: 10269
    altitude_offset_m: -117
    start_time_s: -688.8
    waypoints: [[46.5025, 12.4734], [50.4125, 8.8008]]
  - id: 1742
    speed_mps: 216.8
    altitude_m: 11049
    altitude_offset_m: -137
    start_time_s: 2869.2
    waypoints: [[46.1768, 11.8348], [49.7854, 11.5339]]
  - id: 1743
    speed_mps: 208.1
    altitude_m: 10807
    altitude_offset_m: -116
    start_time_s: -797.3
    waypoints: [[48.7038, 18.0152], [48.6794, 13.9638]]
  - id: 1744
    speed_mps: 235.6
    altitude_m: 11960
    altitude_offset_m: -120
    start_time_s: 275.9
    waypoints: [[47.0152, 21.5377], [46.5463, 20.6530], [45.8305, 20.2583], [45.1834, 20.8436], [44.9661, 21.8840], [44.3047, 22.4273]]
  - id: 1745
    speed_mps: 255.7
    altitude_m: 7626
    altitude_offset_m: -39
    start_time_s: -487.3
    waypoints: [[47.1248, 20.9633], [46.9968, 13.1654]]
  - id: 1746
    speed_mps: 228.0
    altitude_m: 11882
    altitude_offset_m: 12
    start_time_s: 1923.6
    waypoints: [[45.0542, 9.8732], [48.5173, 10.3701]]
  - id: 1747
    speed_mps: 223.1
    altitude_m: 9394
    altitude_offset_m: 5
    start_time_s: 503.9
    waypoints: [[46.0051, 11.2912], [47.0366, 15.2965]]
  - id: 1748
    speed_mps: 214.7
    altitude_m: 7897
    altitude_offset_m: 24
    start_time_s: -774.0
    waypoints: [[46.8090, 15.0317], [49.2060, 8.4455]]
  - id: 1749
    speed_mps: 203.2
    altitude_m: 10977
    altitude_offset_m: 77
    start_time_s: 2679.3
    waypoints: [[47.2209, 13.7108], [49.4437, 17.3274]]
  - id: 1750
    speed_mps: 218.8
    altitude_m: 9949
    altitude_offset_m: -148
    start_time_s: 1461.8
    waypoints: [[45.5760, 13.2207], [45.8361, 17.7240]]
  - id: 1751
    speed_mps: 241.9
    altitude_m: 10302
    altitude_offset_m: 62
    start_time_s: -295.0
    waypoints: [[47.5492, 22.7772], [46.4605, 20.8988], [45.2848, 22.6246], [43.6663, 23.2618]]
  - id: 1752
    speed_mps: 208.7
    altitude_m: 10693
    altitude_offset_m: -108
    start_time_s: 356.3
    waypoints: [[48.6159, 12.6727], [44.9066, 13.6431]]
  - id: 1753
    speed_mps: 204.4
    altitude_m: 6169
    altitude_offset_m: 74
    start_time_s: 315.4
    waypoints: [[46.7130, 19.2803], [47.2971, 18.1656], [47.2055, 16.7597], [46.3471, 16.1364], [45.4179, 16.4747]]
  - id: 1754
    speed_mps: 243.0
    altitude_m: 6771
    altitude_offset_m: 109
    start_time_s: 588.5
    waypoints: [[45.2633, 21.5142], [46.6145, 16.7978]]
  - id: 1755
    speed_mps: 257.0
    altitude_m: 9204
    altitude_offset_m: -121
    start_time_s: -124.0
    waypoints: [[45.7824, 10.6773], [49.8354, 15.1013]]
  - id: 1756
    speed_mps: 227.5
    altitude_m: 6808
    altitude_offset_m: 37
    start_time_s: 1037.2
    waypoints: [[45.7255, 7.5497], [48.2123, 13.6283]]
  - id: 1757
    speed_mps: 254.6
    altitude_m: 7463
    altitude_offset_m: -104
    start_time_s: 323.9
    waypoints: [[47.0318, 13.0548], [49.5035, 19.5607]]
  - id: 1758
    speed_mps: 214.9
    altitude_m: 10259
    altitude_offset_m: 13
    start_time_s: 369.7
    waypoints: [[49.7965, 16.9430], [45.8010, 18.9320]]
  - id: 1759
    speed_mps: 208.7
    altitude_m: 9348
    altitude_offset_m: -92
    start_time_s: 2700.6
    waypoints: [[45.8537, 9.5386], [48.7023, 12.7501]]
  - id: 1760
    speed_mps: 241.4
    altitude_m: 9263
    altitude_offset_m: 66
    start_time_s: 2811.4
    waypoints: [[47.5638, 17.0432], [44.1314, 20.7617]]
  - id: 1761
    speed_mps: 258.6
    altitude_m: 6234
    altitude_offset_m: -44
    start_time_s: 1163.6
    waypoints: [[48.0154, 18.9221], [44.9039, 21.5712]]
  - id: 1762
    speed_mps: 208.7
    altitude_m: 11557
    altitude_offset_m: 137
    start_time_s: 2808.2
    waypoints: [[47.0224, 17.6249], [47.6801, 17.6473], [47.7476, 16.6747], [48.4016, 16.7823], [48.7742, 17.6020]]
  - id: 1763
    speed_mps: 252.2
    altitude_m: 7621
    altitude_offset_m: 14
    start_time_s: -262.3
    waypoints: [[48.4711, 14.1411], [48.6657, 12.7172], [47.7365, 12.3427], [47.6237, 10.9236], [48.5842, 10.8410]]
  - id: 1764
    speed_mps: 230.6
    altitude_m: 9352
    altitude_offset_m: 101
    start_time_s: 2047.9
    waypoints: [[46.9435, 15.5922], [47.7165, 13.2189], [49.4859, 12.8679], [51.0110, 14.3173]]
  - id: 1765
    speed_mps: 241.5
    altitude_m: 9933
    altitude_offset_m: -61
    start_time_s: -107.6
    waypoints: [[47.2607, 10.6838], [49.4422, 17.7212]]
  - id: 1766
    speed_mps: 201.3
    altitude_m: 9333
    altitude_offset_m: 105
    start_time_s: 852.4
    waypoints: [[50.4517, 20.3770], [46.8494, 17.7262]]
  - id: 1767
    speed_mps: 249.4
    altitude_m: 9720
    altitude_offset_m: -119
    start_time_s: 255.8
    waypoints: [[46.6160, 12.2758], [46.7032, 14.1310], [45.5576, 14.9427], [45.6945, 16.7571]]
  - id: 1768
    speed_mps: 224.5
    altitude_m: 9252
    altitude_offset_m: 79
    start_time_s: 2557.0
    waypoints: [[48.5802, 15.3873], [47.6353, 8.7020]]
  - id: 1769
    speed_mps: 250.7
    altitude_m: 9660
    altitude_offset_m: 107
    start_time_s: -161.1
    waypoints: [[44.9779, 10.8841], [46.6344, 5.8330]]
  - id: 1770
    speed_mps: 242.6
    altitude_m: 8105
    altitude_offset_m: -127
    start_time_s: 1532.6
    waypoints: [[44.0082, 20.3814], [47.8253, 17.2692]]
  - id: 1771
    speed_mps: 202.0
    altitude_m: 9870
    altitude_offset_m: 12
    start_time_s: 2310.9
    waypoints: [[45.8008, 20.8200], [49.2595, 16.7603]]
  - id: 1772
    speed_mps: 226.7
    altitude_m: 9975
    altitude_offset_m: -96
    start_time_s: -676.5
    waypoints: [[45.8214, 15.3457], [46.5400, 15.4001], [46.4287, 16.4327], [47.1453, 16.5308], [46.9773, 17.5581]]
  - id: 1773
    speed_mps: 225.9
    altitude_m: 6139
    altitude_offset_m: -88
    start_time_s: -606.2
    waypoints: [[48.8278, 13.9584], [45.6825, 16.8066]]
  - id: 1774
    speed_mps: 240.2
    altitude_m: 9539
    altitude_offset_m: 104
    start_time_s: 1778.6
    waypoints: [[45.2458, 14.2876], [48.4979, 9.2169]]
  - id: 1775
    speed_mps: 250.5
    altitude_m: 11377
    altitude_offset_m: -115
    start_time_s: 12.2
    waypoints: [[46.3683, 21.5760], [44.9519, 15.1494]]
  - id: 1776
    speed_mps: 252.1
    altitude_m: 8606
    altitude_offset_m: 88
    start_time_s: 815.7
    waypoints: [[44.8334, 12.2133], [45.2505, 13.3138], [44.5967, 14.1506], [43.7149, 14.1055], [43.6936, 12.8853], [44.2676, 11.9540]]
  - id: 1777
    speed_mps: 245.9
    altitude_m: 10197
    altitude_offset_m: -6
    start_time_s: 1849.3
    waypoints: [[45.7893, 16.4040], [45.6447, 22.3737]]
  - id: 1778
    speed_mps: 205.3
    altitude_m: 6147
    altitude_offset_m: -107
    start_time_s: 266.9
    waypoints: [[48.3588, 17.6528], [48.6255, 12.7668]]
  - id: 1779
    speed_mps: 228.9
    altitude_m: 11281
    altitude_offset_m: -68
    start_time_s: 2277.5
    waypoints: [[48.4323, 15.1949], [48.0941, 13.3745], [49.2288, 12.5517], [49.4344, 10.6470], [48.4540, 9.4467]]
  - id: 1780
    speed_mps: 215.7
    altitude_m: 8227
    altitude_offset_m: 30
    start_time_s: 620.1
    waypoints: [[46.9714, 14.4861], [50.7436, 17.7938]]
  - id: 1781
    speed_mps: 206.3
    altitude_m: 6048
    altitude_offset_m: -92
    start_time_s: 2067.5
    waypoints: [[48.7810, 15.2214], [47.9800, 18.9534]]
  - id: 1782
    speed_mps: 244.3
    altitude_m: 10774
    altitude_offset_m: 54
    start_time_s: -71.5
    waypoints: [[46.7594, 21.0153], [49.0920, 13.9376]]
  - id: 1783
    speed_mps: 228.7
    altitude_m: 8277
    altitude_offset_m: 140
    start_time_s: 676.9
    waypoints: [[47.3721, 9.3112], [44.9999, 15.5203]]
  - id: 1784
    speed_mps: 243.0
    altitude_m: 10941
    altitude_offset_m: 147
    start_time_s: 199.0
    waypoints: [[49.6363, 12.4059], [48.2541, 18.2739]]
  - id: 1785
    speed_mps: 229.0
    altitude_m: 8995
    altitude_offset_m: -118
    start_time_s: 1827.9
    waypoints: [[46.0440, 14.7127], [50.5402, 18.8922]]
  - id: 1786
    speed_mps: 254.6
    altitude_m: 6491
    altitude_offset_m: -136
    start_time_s: -86.8
    waypoints: [[50.4532, 10.9718], [48.6926, 9.8392], [47.8886, 12.4393], [46.0747, 11.5737]]
  - id: 1787
    speed_mps: 250.3
    altitude_m: 8243
    altitude_offset_m: -39
    start_time_s: -430.9
    waypoints: [[49.4784, 23.2952], [46.3301, 17.1599]]
  - id: 1788
    speed_mps: 209.0
    altitude_m: 6382
    altitude_offset_m: 96
    start_time_s: 2337.5
    waypoints: [[48.4004, 16.3992], [47.0727, 15.2849], [46.3979, 13.2902], [47.5986, 11.9126]]
  - id: 1789
    speed_mps: 249.3
    altitude_m: 10327
    altitude_offset_m: 126
    start_time_s: 2789.4
    waypoints: [[49.5709, 13.5310], [46.9071, 7.0124]]
  - id: 1790
    speed_mps: 223.9
    altitude_m: 8638
    altitude_offset_m: -7
    start_time_s: -599.3
    waypoints: [[47.2706, 17.0397], [49.6440, 20.1603]]
  - id: 1791
    speed_mps: 232.0
    altitude_m: 7318
    altitude_offset_m: -42
    start_time_s: -103.4
    waypoints: [[47.9709, 22.1437], [45.7017, 16.2170]]
  - id: 1792
    speed_mps: 233.8
    altitude_m: 6758
    altitude_offset_m: -62
    start_time_s: 178.1
    waypoints: [[43.2786, 8.9140], [44.3428, 8.8262], [44.7101, 7.4224], [45.7638, 7.6532], [46.5504, 8.6920], [46.5374, 10.2420]]
  - id: 1793
    speed_mps: 222.3
    altitude_m: 10544
    altitude_offset_m: 88
    start_time_s: 2787.9
    waypoints: [[48.3064, 10.4026], [47.8714, 16.0826]]
  - id: 1794
    speed_mps: 244.0
    altitude_m: 10026
    altitude_offset_m: 45
    start_time_s: -791.5
    waypoints: [[45.4941, 19.1683], [49.6233, 16.9460]]
  - id: 1795
    speed_mps: 235.3
    altitude_m: 8720
    altitude_offset_m: -36
    start_time_s: 2067.5
    waypoints: [[49.8414, 7.6985], [47.4754, 11.1284]]
  - id: 1796
    speed_mps: 225.8
    altitude_m: 9309
    altitude_offset_m: 22
    start_time_s: 2892.9
    waypoints: [[45.5182, 16.3578], [49.4187, 15.8428]]
  - id: 1797
    speed_mps: 241.8
    altitude_m: 8788
    altitude_offset_m: -3
    start_time_s: 165.3
    waypoints: [[46.3321, 21.8170], [46.1339, 19.5573], [47.4211, 18.2304], [48.9949, 18.3416]]
  - id: 1798
    speed_mps: 215.8
    altitude_m: 7262
    altitude_offset_m: 93
    start_time_s: 2465.7
    waypoints: [[46.1939, 14.7443], [50.5890, 17.1221]]
  - id: 1799
    speed_mps: 235.7
    altitude_m: 9337
    altitude_offset_m: 109
    start_time_s: 1491.6
    waypoints: [[48.0646, 10.5235], [47.1882, 11.4242], [47.6322, 12.8563], [48.6798, 13.1524]]
  - id: 1800
    speed_mps: 219.3
    altitude_m: 8712
    altitude_offset_m: 138
    start_time_s: 1691.0
    waypoints: [[47.1240, 6.9856], [46.5780, 13.0713]]
  - id: 1801
    speed_mps: 257.0
    altitude_m: 7243
    altitude_offset_m: 85
    start_time_s: 2372.0
    waypoints: [[46.5206, 15.8461], [49.8749, 19.1775]]
  - id: 1802
    speed_mps: 222.2
    altitude_m: 10768
    altitude_offset_m: 24
    start_time_s: 1252.0
    waypoints: [[47.9820, 20.7506], [47.3663, 19.2499], [48.4554, 18.5597], [48.9112, 16.9059], [50.0941, 16.8583]]
  - id: 1803
    speed_mps: 237.8
    altitude_m: 10166
    altitude_offset_m: 91
    start_time_s: 2957.4
    waypoints: [[48.1480, 6.4801], [47.5141, 7.7410], [48.3253, 8.7532], [49.3570, 8.4007], [50.0437, 9.6442], [50.9052, 8.6806]]
  - id: 1804
    speed_mps: 253.1
    altitude_m: 9806
    altitude_offset_m: -84
    start_time_s: 3237.7
    waypoints: [[49.8434, 12.2230], [47.0051, 9.4802]]
  - id: 1805
    speed_mps: 202.5
    altitude_m: 7271
    altitude_offset_m: 94
    start_time_s: 334.4
    waypoints: [[46.5052, 15.9598], [48.4660, 20.0184]]
  - id: 1806
    speed_mps: 247.0
    altitude_m: 11282
    altitude_offset_m: -106
    start_time_s: -457.2
    waypoints: [[47.8083, 7.9954], [49.8794, 13.1674]]
  - id: 1807
    speed_mps: 236.0
    altitude_m: 10523
    altitude_offset_m: 108
    start_time_s: 1365.6
    waypoints: [[44.3075, 17.5429], [47.7139, 12.7466]]
  - id: 1808
    speed_mps: 204.4
    altitude_m: 11986
    altitude_offset_m: 74
    start_time_s: 2506.3
    waypoints: [[47.1734, 9.3770], [44.4293, 9.7637]]
  - id: 1809
    speed_mps: 252.3
    altitude_m: 9603
    altitude_offset_m: -100
    start_time_s: 2305.8
    waypoints: [[50.7471, 23.0541], [46.9540, 17.5513]]
  - id: 1810
    speed_mps: 216.1
    altitude_m: 11030
    altitude_offset_m: 94
    start_time_s: 1704.5
    waypoints: [[47.4395, 19.8986], [44.7024, 14.8348]]
  - id: 1811
    speed_mps: 204.5
    altitude_m: 10196
    altitude_offset_m: -30
    start_time_s: 494.1
    waypoints: [[47.9808, 12.5253], [47.7296, 11.0962], [48.5551, 10.2737], [48.7160, 8.7935], [47.9868, 7.7831]]
  - id: 1812
    speed_mps: 240.8
    altitude_m: 10301
    altitude_offset_m: 8
    start_time_s: 477.4
    waypoints: [[48.4951, 14.6420], [45.0199, 16.8454]]
  - id: 1813
    speed_mps: 220.9
    altitude_m: 11185
    altitude_offset_m: -105
    start_time_s: 270.0
    waypoints: [[45.3256, 19.3768], [48.2719, 18.9449]]
  - id: 1814
    speed_mps: 210.2
    altitude_m: 9632
    altitude_offset_m: -21
    start_time_s: 124.4
    waypoints: [[46.9405, 12.8035], [47.6957, 18.7962]]
  - id: 1815
    speed_mps: 252.2
    altitude_m: 8237
    altitude_offset_m: -8
    start_time_s: 439.9
    waypoints: [[47.6551, 15.0171], [47.0191, 16.3290], [45.9585, 16.7137], [46.2301, 18.2406], [45.5618, 19.4835]]
  - id: 1816
    speed_mps: 219.1
    altitude_m: 6570
    altitude_offset_m: 1
    start_time_s: 56.9
    waypoints: [[48.1606, 11.8050], [47.1779, 10.5287], [47.3780, 8.6272], [48.3838, 7.3860]]
  - id: 1817
    speed_mps: 242.1
    altitude_m: 11860
    altitude_offset_m: -22
    start_time_s: 1502.8
    waypoints: [[50.0088, 14.9363], [49.2714, 15.0250], [49.0193, 16.0880], [48.2874, 15.9268], [47.9803, 14.9186], [48.6484, 14.4415]]
  - id: 1818
    speed_mps: 231.3
    altitude_m: 10050
    altitude_offset_m: -148
    start_time_s: 480.1
    waypoints: [[43.8992, 9.3748], [44.8799, 9.3708], [44.7776, 7.9955], [43.9621, 7.2334], [43.4843, 8.4185], [42.5468, 8.8123]]
  - id: 1819
    speed_mps: 228.3
    altitude_m: 6186
    altitude_offset_m: 71
    start_time_s: 2259.5
    waypoints: [[47.4060, 20.3994], [47.6215, 18.7507], [46.6645, 17.8557], [47.3858, 16.5717]]
  - id: 1820
    speed_mps: 207.8
    altitude_m: 7641
    altitude_offset_m: 128
    start_time_s: 1488.4
    waypoints: [[49.1882, 15.1222], [47.7395, 11.2878]]
  - id: 1821
    speed_mps: 259.3
    altitude_m: 6747
    altitude_offset_m: -31
    start_time_s: -744.4
    waypoints: [[49.7735, 12.3099], [46.4416, 10.7890]]
  - id: 1822
    speed_mps: 203.4
    altitude_m: 8526
    altitude_offset_m: 51
    start_time_s: 99.1
    waypoints: [[46.5035, 11.8188], [50.1446, 12.1514]]
  - id: 1823
    speed_mps: 201.6
    altitude_m: 10623
    altitude_offset_m: 78
    start_time_s: 2163.4
    waypoints: [[49.1508, 11.8813], [46.5001, 10.7502]]
  - id: 1824
    speed_mps: 218.7
    altitude_m: 7354
    altitude_offset_m: -95
    start_time_s: 9.6
    waypoints: [[46.1973, 15.2845], [49.4214, 12.3363]]
  - id: 1825
    speed_mps: 206.6
    altitude_m: 6859
    altitude_offset_m: 29
    start_time_s: 518.7
    waypoints: [[47.1518, 19.0226], [47.5941, 19.5910], [48.1385, 19.2666], [48.4941, 19.9676], [49.0785, 20.0381], [49.1039, 20.9326]]
  - id: 1826
    speed_mps: 242.4
    altitude_m: 11211
    altitude_offset_m: 35
    start_time_s: 364.4
    waypoints: [[49.7803, 8.2316], [45.5586, 9.4913]]
  - id: 1827
    speed_mps: 222.4
    altitude_m: 10127
    altitude_offset_m: 104
    start_time_s: 1046.0
    waypoints: [[43.9615, 12.2928], [48.0344, 11.4236]]
  - id: 1828
    speed_mps: 259.0
    altitude_m: 8879
    altitude_offset_m: 66
    start_time_s: 1894.9
    waypoints: [[48.0332, 10.9932], [45.0978, 16.9088]]
  - id: 1829
    speed_mps: 200.9
    altitude_m: 10829
    altitude_offset_m: 14
    start_time_s: 1904.9
    waypoints: [[46.0977, 20.8109], [47.2979, 17.3070]]
  - id: 1830
    speed_mps: 224.4
    altitude_m: 6786
    altitude_offset_m: -84
    start_time_s: 1286.2
    waypoints: [[47.6462, 12.4062], [48.0031, 13.4689], [47.7092, 14.5741], [47.0802, 15.2989], [46.6765, 14.2923], [46.0152, 14.9385]]
  - id: 1831
    speed_mps: 219.4
    altitude_m: 6068
    altitude_offset_m: -140
    start_time_s: 2661.6
    waypoints: [[49.9756, 19.6209], [49.5303, 18.7345], [50.1572, 18.1685], [50.4376, 17.1211], [50.1665, 16.0678], [49.4639, 15.7879]]
  - id: 1832
    speed_mps: 243.2
    altitude_m: 10438
    altitude_offset_m: -122
    start_time_s: 2837.6
    waypoints: [[47.1774, 10.1840], [50.7582, 11.0404]]
  - id: 1833
    speed_mps: 202.0
    altitude_m: 7200
    altitude_offset_m: 107
    start_time_s: -867.5
    waypoints: [[47.1623, 10.5852], [47.4685, 6.4538]]
  - id: 1834
    speed_mps: 205.2
    altitude_m: 9552
    altitude_offset_m: 126
    start_time_s: 1149.2
    waypoints: [[48.2681, 9.8493], [47.8329, 10.6075], [48.2053, 11.4366], [48.8150, 11.8489], [48.8895, 12.8579]]
  - id: 1835
    speed_mps: 223.1
    altitude_m: 7238
    altitude_offset_m: -79
    start_time_s: 948.1
    waypoints: [[45.1549, 8.0706], [47.0311, 13.6831]]
  - id: 1836
    speed_mps: 238.8
    altitude_m: 8206
    altitude_offset_m: 73
    start_time_s: 604.9
    waypoints: [[45.7391, 10.9442], [46.7510, 9.3362], [47.7923, 10.9347], [49.2778, 10.5844]]
  - id: 1837
    speed_mps: 211.7
    altitude_m: 8093
    altitude_offset_m: -87
    start_time_s: -619.9
    waypoints: [[44.2256, 13.4283], [48.5099, 11.6954]]
  - id: 1838
    speed_mps: 210.4
    altitude_m: 6627
    altitude_offset_m: -7
    start_time_s: 1854.3
    waypoints: [[45.9694, 10.9470], [49.3957, 10.0426]]
  - id: 1839
    speed_mps: 218.3
    altitude_m: 8544
    altitude_offset_m: -104
    start_time_s: 176.1
    waypoints: [[44.4977, 18.6089], [47.4609, 16.9894]]
  - id: 1840
    speed_mps: 219.8
    altitude_m: 9796
    altitude_offset_m: -18
    start_time_s: 3248.2
    waypoints: [[45.7206, 13.0923], [46.3836, 8.0205]]
  - id: 1841
    speed_mps: 217.3
    altitude_m: 9104
    altitude_offset_m: -113
    start_time_s: 2325.2
    waypoints: [[48.7729, 22.2122], [47.8376, 16.4794]]
  - id: 1842
    speed_mps: 239.3
    altitude_m: 9786
    altitude_offset_m: 86
    start_time_s: 576.0
    waypoints: [[49.4096, 12.5921], [45.9245, 18.9954]]
  - id: 1843
    speed_mps: 258.7
    altitude_m: 11683
    altitude_offset_m: -2
    start_time_s: 2650.2
    waypoints: [[45.8617, 16.5306], [51.6556, 17.6567]]
  - id: 1844
    speed_mps: 239.6
    altitude_m: 8960
    altitude_offset_m: -77
    start_time_s: 1647.1
    waypoints: [[44.9453, 6.5600], [46.6634, 11.7362]]
  - id: 1845
    speed_mps: 221.7
    altitude_m: 9171
    altitude_offset_m: 118
    start_time_s: -775.2
    waypoints: [[46.2881, 9.8658], [49.4255, 13.1195]]
  - id: 1846
    speed_mps: 205.5
    altitude_m: 8586
    altitude_offset_m: -82
    start_time_s: 584.2
    waypoints: [[48.6009, 16.2120], [45.3318, 18.8171]]
  - id: 1847
    speed_mps: 204.6
    altitude_m: 10015
    altitude_offset_m: -63
    start_time_s: 1349.1
    waypoints: [[45.0690, 12.2718], [47.0472, 15.6993]]
  - id: 1848
    speed_mps: 244.0
    altitude_m: 10860
    altitude_offset_m: 20
    start_time_s: 2726.6
    waypoints: [[44.6088, 8.6216], [50.1316, 8.2780]]
  - id: 1849
    speed_mps: 218.7
    altitude_m: 11445
    altitude_offset_m: -93
    start_time_s: 21.1
    waypoints: [[47.2570, 13.8471], [48.6657, 19.6470]]
  - id: 1850
    speed_mps: 228.3
    altitude_m: 6339
    altitude_offset_m: 137
    start_time_s: 1299.4
    waypoints: [[44.4191, 11.9190], [45.3273, 12.2387], [45.4178, 13.5649], [46.0705, 14.5264], [45.5833, 15.6734], [44.6552, 15.5001]]
  - id: 1851
    speed_mps: 219.8
    altitude_m: 7322
    altitude_offset_m: -38
    start_time_s: 1049.3
    waypoints: [[49.0281, 21.5515], [47.1917, 17.2607]]
  - id: 1852
    speed_mps: 222.9
    altitude_m: 10773
    altitude_offset_m: -112
    start_time_s: 1683.0
    waypoints: [[49.8637, 15.7512], [49.3463, 16.8871], [48.6857, 15.9557], [48.9617, 14.6550], [49.8395, 14.3515], [49.8932, 12.9582]]
  - id: 1853
    speed_mps: 223.1
    altitude_m: 10111
    altitude_offset_m: -89
    start_time_s: 2315.0
    waypoints: [[45.9646, 16.1217], [46.0529, 14.4533], [47.2150, 14.4685], [47.4466, 12.7882], [48.5775, 12.3884]]
  - id: 1854
    speed_mps: 222.5
    altitude_m: 10360
    altitude_offset_m: -64
    start_time_s: 2866.7
    waypoints: [[47.0386, 9.9591], [44.9266, 14.9201]]
  - id: 1855
    speed_mps: 213.5
    altitude_m: 11310
    altitude_offset_m: 142
    start_time_s: 1038.5
    waypoints: [[48.5096, 19.2528], [44.8735, 17.7704]]
  - id: 1856
    speed_mps: 228.2
    altitude_m: 6088
    altitude_offset_m: -108
    start_time_s: 174.1
    waypoints: [[48.4554, 13.3120], [48.6634, 11.9829], [47.7708, 11.7688], [46.9366, 12.2826], [47.1367, 13.5760]]
  - id: 1857
    speed_mps: 231.4
    altitude_m: 11851
    altitude_offset_m: -56
    start_time_s: -271.7
    waypoints: [[46.7946, 23.5213], [46.1667, 15.9111]]
  - id: 1858
    speed_mps: 212.4
    altitude_m: 10116
    altitude_offset_m: -135
    start_time_s: 226.3
    waypoints: [[47.8906, 16.0411], [43.8971, 19.3621]]
  - id: 1859
    speed_mps: 259.8
    altitude_m: 7047
    altitude_offset_m: 133
    start_time_s: 1035.4
    waypoints: [[48.7340, 9.5099], [44.0397, 13.2828]]
  - id: 1860
    speed_mps: 244.5
    altitude_m: 8081
    altitude_offset_m: 60
    start_time_s: -382.3
    waypoints: [[46.8767, 15.3343], [48.4064, 21.7226]]
  - id: 1861
    speed_mps: 206.9
    altitude_m: 7154
    altitude_offset_m: -145
    start_time_s: 1193.2
    waypoints: [[48.0295, 17.3524], [47.5581, 21.6566]]
  - id: 1862
    speed_mps: 221.3
    altitude_m: 9408
    altitude_offset_m: 86
    start_time_s: 2032.4
    waypoints: [[46.4850, 14.8892], [47.9009, 21.7693]]
  - id: 1863
    speed_mps: 224.4
    altitude_m: 11587
    altitude_offset_m: -61
    start_time_s: -530.7
    waypoints: [[50.0550, 11.1241], [49.2468, 11.1838], [48.6492, 12.0141], [47.9176, 11.4949], [47.3604, 12.3655], [46.5835, 12.6963]]
  - id: 1864
    speed_mps: 210.8
    altitude_m: 6372
    altitude_offset_m: -8
    start_time_s: 154.5
    waypoints: [[49.3751, 13.7410], [48.7955, 12.6555], [49.4798, 11.7219], [50.1916, 12.6190]]
  - id: 1865
    speed_mps: 238.9
    altitude_m: 6940
    altitude_offset_m: -125
    start_time_s: 2174.2
    waypoints: [[47.9763, 15.0453], [48.9248, 21.0545]]
  - id: 1866
    speed_mps: 233.0
    altitude_m: 6607
    altitude_offset_m: -134
    start_time_s: 2509.3
    waypoints: [[47.6161, 8.6540], [50.3018, 15.7181]]
  - id: 1867
    speed_mps: 231.9
    altitude_m: 6140
    altitude_offset_m: 82
    start_time_s: 170.3
    waypoints: [[48.0937, 15.7811], [44.6480, 16.6227]]
  - id: 1868
    speed_mps: 226.3
    altitude_m: 6626
    altitude_offset_m: 57
    start_time_s: 1106.8
    waypoints: [[48.3532, 14.4276], [45.7594, 16.3984]]
  - id: 1869
    speed_mps: 202.6
    altitude_m: 8198
    altitude_offset_m: 38
    start_time_s: -61.5
    waypoints: [[47.0866, 17.4757], [47.2900, 13.4409]]
  - id: 1870
    speed_mps: 239.1
    altitude_m: 11603
    altitude_offset_m: 47
    start_time_s: 238.9
    waypoints: [[47.4829, 6.6242], [46.5996, 11.5065]]
  - id: 1871
    speed_mps: 212.1
    altitude_m: 9479
    altitude_offset_m: 57
    start_time_s: 575.5
    waypoints: [[49.0396, 11.2447], [46.2981, 14.9527]]
  - id: 1872
    speed_mps: 233.3
    altitude_m: 10165
    altitude_offset_m: -104
    start_time_s: -788.4
    waypoints: [[47.7382, 13.7213], [45.8431, 19.5970]]
  - id: 1873
    speed_mps: 229.1
    altitude_m: 8114
    altitude_offset_m: -11
    start_time_s: 62.9
    waypoints: [[49.2811, 8.2998], [48.3740, 13.4291]]
  - id: 1874
    speed_mps: 210.5
    altitude_m: 7492
    altitude_offset_m: -5
    start_time_s: 2781.6
    waypoints: [[45.6562, 17.8465], [47.8106, 20.7171]]
  - id: 1875
    speed_mps: 251.7
    altitude_m: 9900
    altitude_offset_m: -28
    start_time_s: 2268.1
    waypoints: [[45.8095, 15.3794], [47.8522, 11.3534]]
  - id: 1876
    speed_mps: 202.7
    altitude_m: 10624
    altitude_offset_m: 78
    start_time_s: 1881.2
    waypoints: [[45.2471, 11.3673], [46.0476, 11.5817], [46.3807, 10.5076], [45.7116, 9.8384], [45.8162, 8.6805]]
  - id: 1877
    speed_mps: 226.6
    altitude_m: 11419
    altitude_offset_m: -53
    start_time_s: 1759.0
    waypoints: [[47.7526, 12.8638], [43.9125, 10.5910]]
  - id: 1878
    speed_mps: 208.9
    altitude_m: 6662
    altitude_offset_m: 37
    start_time_s: 1942.9
    waypoints: [[45.4449, 14.5254], [48.9173, 12.0230]]
  - id: 1879
    speed_mps: 220.8
    altitude_m: 6357
    altitude_offset_m: -149
    start_time_s: -711.8
    waypoints: [[47.7936, 20.0597], [43.9648, 15.0890]]
  - id: 1880
    speed_mps: 214.9
    altitude_m: 6344
    altitude_offset_m: -130
    start_time_s: -549.8
    waypoints: [[50.1140, 19.6042], [45.6691, 21.0890]]
  - id: 1881
    speed_mps: 242.4
    altitude_m: 10570
    altitude_offset_m: 7
    start_time_s: 2676.3
    waypoints: [[48.2461, 17.0306], [47.9928, 15.9579], [47.3262, 15.4170], [47.7930, 14.5289], [47.1851, 13.8547], [46.4255, 13.8729]]
  - id: 1882
    speed_mps: 256.6
    altitude_m: 6971
    altitude_offset_m: 83
    start_time_s: 2344.1
    waypoints: [[46.3922, 14.8372], [49.6508, 15.5083]]
  - id: 1883
    speed_mps: 245.4
    altitude_m: 9250
    altitude_offset_m: 104
    start_time_s: 2564.8
    waypoints: [[48.5150, 11.0260], [48.2873, 9.7384], [47.4685, 10.2378], [47.1225, 9.0373], [46.3340, 9.6224]]
  - id: 1884
    speed_mps: 217.5
    altitude_m: 8455
    altitude_offset_m: 141
    start_time_s: 473.0
    waypoints: [[50.0813, 13.0811], [47.0031, 14.0682]]
  - id: 1885
    speed_mps: 246.7
    altitude_m: 7269
    altitude_offset_m: -38
    start_time_s: -518.1
    waypoints: [[46.2855, 20.9589], [46.8105, 20.3390], [46.9858, 19.3829], [47.6621, 19.3713], [47.9614, 18.4682], [47.3651, 17.9943]]
  - id: 1886
    speed_mps: 244.2
    altitude_m: 6377
    altitude_offset_m: 94
    start_time_s: 2957.5
    waypoints: [[46.1325, 18.5192], [47.0707, 17.6248], [48.0227, 18.5033], [47.3784, 19.8674], [48.0356, 21.2180]]
  - id: 1887
    speed_mps: 211.7
    altitude_m: 9498
    altitude_offset_m: 109
    start_time_s: 2933.8
    waypoints: [[45.5101, 9.0170], [48.4682, 12.9566]]
  - id: 1888
    speed_mps: 259.2
    altitude_m: 9245
    altitude_offset_m: 78
    start_time_s: -711.2
    waypoints: [[46.9005, 14.4826], [45.3965, 20.9746]]
  - id: 1889
    speed_mps: 235.5
    altitude_m: 6285
    altitude_offset_m: -34
    start_time_s: -153.0
    waypoints: [[46.4219, 18.8588], [46.9405, 14.1798]]
  - id: 1890
    speed_mps: 255.2
    altitude_m: 8919
    altitude_offset_m: 6
    start_time_s: 992.9
    waypoints: [[47.0385, 9.4268], [48.5749, 15.8882]]
  - id: 1891
    speed_mps: 223.9
    altitude_m: 9975
    altitude_offset_m: 53
    start_time_s: 775.5
    waypoints: [[46.5245, 12.5485], [47.9928, 17.7765]]
  - id: 1892
    speed_mps: 206.0
    altitude_m: 11525
    altitude_offset_m: -82
    start_time_s: -437.9
    waypoints: [[45.8650, 9.5207], [46.0263, 10.7396], [46.8380, 10.3151], [47.6834, 10.5683], [48.0473, 11.7344], [48.8934, 11.9888]]
  - id: 1893
    speed_mps: 231.2
    altitude_m: 9862
    altitude_offset_m: -76
    start_time_s: -102.6
    waypoints: [[50.8726, 16.1640], [46.7826, 17.8427]]
  - id: 1894
    speed_mps: 231.7
    altitude_m: 8387
    altitude_offset_m: -141
    start_time_s: -564.1
    waypoints: [[48.5449, 17.1178], [48.4283, 10.4033]]
  - id: 1895
    speed_mps: 255.4
    altitude_m: 6846
    altitude_offset_m: 113
    start_time_s: 2914.3
    waypoints: [[48.3161, 6.5185], [48.2284, 8.3606], [49.0646, 9.7244], [49.8547, 8.2757]]
  - id: 1896
    speed_mps: 225.7
    altitude_m: 9952
    altitude_offset_m: -50
    start_time_s: 86.8
    waypoints: [[46.5464, 16.9821], [47.0156, 21.2861]]
  - id: 1897
    speed_mps: 206.3
    altitude_m: 6145
    altitude_offset_m: -117
    start_time_s: 1167.4
    waypoints: [[47.5746, 9.1368], [44.2232, 13.4439]]
  - id: 1898
    speed_mps: 215.8
    altitude_m: 7412
    altitude_offset_m: -6
    start_time_s: 2784.6
    waypoints: [[47.3674, 9.9569], [48.1120, 14.0336]]
  - id: 1899
    speed_mps: 211.5
    altitude_m: 6011
    altitude_offset_m: -45
    start_time_s: 959.4
    waypoints: [[47.1276, 16.7128], [45.1691, 11.8986]]
  - id: 1900
    speed_mps: 217.7
    altitude_m: 8846
    altitude_offset_m: -130
    start_time_s: 933.9
    waypoints: [[45.7342, 22.1445], [46.6673, 17.9478]]
  - id: 1901
    speed_mps: 202.4
    altitude_m: 8008
    altitude_offset_m: 70
    start_time_s: 1244.9
    waypoints: [[46.2989, 18.8057], [47.2421, 14.7913]]
  - id: 1902
    speed_mps: 201.0
    altitude_m: 11036
    altitude_offset_m: 23
    start_time_s: 2990.2
    waypoints: [[46.4086, 18.6596], [47.3287, 12.8682]]
  - id: 1903
    speed_mps: 228.3
    altitude_m: 11771
    altitude_offset_m: 32
    start_time_s: 1410.2
    waypoints: [[50.7105, 15.4298], [47.2312, 14.2467]]
  - id: 1904
    speed_mps: 224.3
    altitude_m: 8227
    altitude_offset_m: 134
    start_time_s: -344.3
    waypoints: [[44.7768, 22.0744], [45.8831, 20.3483], [47.5045, 20.7261], [48.6556, 22.4788]]
  - id: 1905
    speed_mps: 208.2
    altitude_m: 6253
    altitude_offset_m: 61
    start_time_s: 823.4
    waypoints: [[49.1909, 8.3894], [45.6156, 9.5096]]
  - id: 1906
    speed_mps: 256.2
    altitude_m: 11468
    altitude_offset_m: -76
    start_time_s: 653.1
    waypoints: [[45.1292, 18.1960], [49.6455, 15.8400]]
  - id: 1907
    speed_mps: 239.8
    altitude_m: 6798
    altitude_offset_m: 84
    start_time_s: 599.0
    waypoints: [[44.9389, 6.9488], [47.2702, 13.7295]]
  - id: 1908
    speed_mps: 220.5
    altitude_m: 11602
    altitude_offset_m: 145
    start_time_s: 2369.6
    waypoints: [[48.7673, 13.9693], [47.0775, 19.5971]]
  - id: 1909
    speed_mps: 239.4
    altitude_m: 6133
    altitude_offset_m: 45
    start_time_s: 2590.8
    waypoints: [[46.3365, 14.7988], [45.5172, 20.8262]]
  - id: 1910
    speed_mps: 235.3
    altitude_m: 8548
    altitude_offset_m: -12
    start_time_s: 2020.5
    waypoints: [[44.9192, 18.9884], [48.4309, 17.9343]]
  - id: 1911
    speed_mps: 203.9
    altitude_m: 7262
    altitude_offset_m: -26
    start_time_s: 1948.3
    waypoints: [[49.3213, 15.5289], [46.4914, 11.1804]]
  - id: 1912
    speed_mps: 245.6
    altitude_m: 6632
    altitude_offset_m: -124
    start_time_s: 2578.0
    waypoints: [[43.7638, 14.6754], [47.9062, 14.1151]]
  - id: 1913
    speed_mps: 212.6
    altitude_m: 10173
    altitude_offset_m: 85
    start_time_s: 869.3
    waypoints: [[46.5994, 15.9563], [46.5583, 21.4483]]
  - id: 1914
    speed_mps: 255.5
    altitude_m: 10216
    altitude_offset_m: 69
    start_time_s: -426.6
    waypoints: [[49.1536, 20.9989], [48.7155, 13.6764]]
  - id: 1915
    speed_mps: 216.8
    altitude_m: 8496
    altitude_offset_m: -98
    start_time_s: -305.8
    waypoints: [[45.0850, 8.7698], [49.3165, 10.7599]]
  - id: 1916
    speed_mps: 250.4
    altitude_m: 8834
    altitude_offset_m: -78
    start_time_s: -636.8
    waypoints: [[45.0227, 15.1034], [45.3514, 15.9725], [44.9746, 16.8009], [44.2847, 16.6819], [44.1772, 17.6403], [43.6696, 18.2996]]
  - id: 1917
    speed_mps: 221.5
    altitude_m: 6080
    altitude_offset_m: -23
    start_time_s: 1364.5
    waypoints: [[49.4220, 17.0038], [48.6257, 19.1435], [50.0361, 20.3454], [49.9853, 22.8547]]
  - id: 1918
    speed_mps: 213.8
    altitude_m: 7503
    altitude_offset_m: 77
    start_time_s: 2713.7
    waypoints: [[47.3250, 12.0579], [50.1879, 18.1414]]
  - id: 1919
    speed_mps: 235.7
    altitude_m: 6308
    altitude_offset_m: -88
    start_time_s: 501.1
    waypoints: [[45.2315, 13.2627], [46.0883, 13.9151], [46.4161, 12.5939], [47.3818, 12.7356], [47.1733, 14.1328]]
  - id: 1920
    speed_mps: 228.4
    altitude_m: 7453
    altitude_offset_m: 94
    start_time_s: 1615.1
    waypoints: [[47.5880, 15.4803], [46.7781, 16.1300], [46.4943, 17.4084], [47.3956, 17.6967], [48.1239, 16.8543]]
  - id: 1921
    speed_mps: 229.0
    altitude_m: 8655
    altitude_offset_m: 123
    start_time_s: 3257.0
    waypoints: [[46.6935, 18.2334], [44.8156, 21.4362]]
  - id: 1922
    speed_mps: 225.1
    altitude_m: 8871
    altitude_offset_m: -101
    start_time_s: 2314.1
    waypoints: [[44.3754, 21.2587], [48.9456, 19.1457]]
  - id: 1923
    speed_mps: 216.4
    altitude_m: 6663
    altitude_offset_m: -85
    start_time_s: 651.6
    waypoints: [[50.1442, 10.0675], [47.6747, 15.7255]]
  - id: 1924
    speed_mps: 220.0
    altitude_m: 9301
    altitude_offset_m: -124
    start_time_s: 1445.1
    waypoints: [[50.6821, 18.0925], [46.4451, 22.2790]]
  - id: 1925
    speed_mps: 230.3
    altitude_m: 8367
    altitude_offset_m: -12
    start_time_s: 2235.1
    waypoints: [[48.4693, 18.1968], [44.6608, 20.9554]]
  - id: 1926
    speed_mps: 240.6
    altitude_m: 8205
    altitude_offset_m: 69
    start_time_s: 2578.1
    waypoints: [[45.2589, 8.5133], [49.5289, 12.9394]]
  - id: 1927
    speed_mps: 231.7
    altitude_m: 10034
    altitude_offset_m: -113
    start_time_s: 658.2
    waypoints: [[46.3062, 13.6635], [50.2099, 18.2453]]
  - id: 1928
    speed_mps: 247.8
    altitude_m: 7107
    altitude_offset_m: -46
    start_time_s: 1002.1
    waypoints: [[46.4205, 21.2155], [47.1479, 20.5941], [46.8919, 19.4164], [47.4159, 18.4458], [48.2495, 18.2616]]
  - id: 1929
    speed_mps: 205.0
    altitude_m: 11738
    altitude_offset_m: -42
    start_time_s: 2844.8
    waypoints: [[46.0387, 10.1628], [49.9888, 12.5844]]
  - id: 1930
    speed_mps: 245.1
    altitude_m: 10696
    altitude_offset_m: -32
    start_time_s: -883.5
    waypoints: [[49.3838, 12.5277], [48.7522, 13.0962], [49.1367, 14.0468], [48.5111, 14.6277], [47.8486, 14.1568], [48.1091, 13.1330]]
  - id: 1931
    speed_mps: 224.9
    altitude_m: 11333
    altitude_offset_m: -25
    start_time_s: 1592.6
    waypoints: [[46.9084, 9.7448], [47.8121, 9.1071], [48.5353, 10.1465], [48.5077, 11.6583]]
  - id: 1932
    speed_mps: 234.1
    altitude_m: 11187
    altitude_offset_m: -139
    start_time_s: 1332.0
    waypoints: [[49.1307, 13.3685], [44.1426, 12.7510]]
  - id: 1933
    speed_mps: 204.5
    altitude_m: 6298
    altitude_offset_m: 97
    start_time_s: -127.8
    waypoints: [[49.5750, 11.4587], [47.9801, 14.7785]]
  - id: 1934
    speed_mps: 249.4
    altitude_m: 10433
    altitude_offset_m: 92
    start_time_s: 2698.0
    waypoints: [[46.6093, 12.8901], [47.9346, 5.1562]]
  - id: 1935
    speed_mps: 259.6
    altitude_m: 9438
    altitude_offset_m: -130
    start_time_s: 2271.4
    waypoints: [[45.1345, 22.0899], [47.5772, 18.0423]]
  - id: 1936
    speed_mps: 257.6
    altitude_m: 6072
    altitude_offset_m: -123
    start_time_s: 2106.5
    waypoints: [[51.0193, 20.5106], [45.4383, 18.6854]]
  - id: 1937
    speed_mps: 206.7
    altitude_m: 8842
    altitude_offset_m: -107
    start_time_s: 2421.0
    waypoints: [[48.0573, 16.6537], [47.3494, 12.4036]]
  - id: 1938
    speed_mps: 253.8
    altitude_m: 7672
    altitude_offset_m: 90
    start_time_s: 1085.6
    waypoints: [[50.4848, 18.9771], [45.3513, 19.1611]]
  - id: 1939
    speed_mps: 207.5
    altitude_m: 9141
    altitude_offset_m: -139
    start_time_s: 1694.4
    waypoints: [[46.9824, 21.7219], [47.1331, 20.3730], [46.7074, 19.1603], [47.5363, 18.5364], [47.1206, 17.3070], [46.2744, 17.8741]]
  - id: 1940
    speed_mps: 207.2
    altitude_m: 8747
    altitude_offset_m: 78
    start_time_s: 2801.2
    waypoints: [[47.0881, 13.4783], [49.8417, 14.0119]]
  - id: 1941
    speed_mps: 252.0
    altitude_m: 8724
    altitude_offset_m: -50
    start_time_s: 595.1
    waypoints: [[48.5729, 7.0270], [46.3528, 14.7057]]
  - id: 1942
    speed_mps: 218.8
    altitude_m: 8611
    altitude_offset_m: 113
    start_time_s: -78.7
    waypoints: [[47.0937, 11.5609], [45.3403, 5.6216]]
  - id: 1943
    speed_mps: 246.8
    altitude_m: 8197
    altitude_offset_m: -49
    start_time_s: 605.0
    waypoints: [[45.1817, 8.9823], [48.6618, 8.2207]]
  - id: 1944
    speed_mps: 251.4
    altitude_m: 6655
    altitude_offset_m: 85
    start_time_s: -432.1
    waypoints: [[49.4065, 14.1639], [45.9469, 16.7431]]
  - id: 1945
    speed_mps: 208.0
    altitude_m: 9620
    altitude_offset_m: -138
    start_time_s: 1885.0
    waypoints: [[50.4770, 19.7475], [46.9116, 19.7852]]
  - id: 1946
    speed_mps: 247.2
    altitude_m: 7968
    altitude_offset_m: -39
    start_time_s: -848.9
    waypoints: [[48.7471, 15.0741], [45.5084, 16.7307]]
  - id: 1947
    speed_mps: 227.0
    altitude_m: 9315
    altitude_offset_m: -91
    start_time_s: -128.9
    waypoints: [[48.8935, 18.7000], [45.7998, 13.3754]]
  - id: 1948
    speed_mps: 225.2
    altitude_m: 7155
    altitude_offset_m: 2
    start_time_s: -3.3
    waypoints: [[47.7422, 19.7991], [48.6464, 14.8918]]
  - id: 1949
    speed_mps: 232.1
    altitude_m: 10549
    altitude_offset_m: 126
    start_time_s: -829.8
    waypoints: [[45.7939, 10.5297], [48.4552, 14.0361]]
  - id: 1950
    speed_mps: 257.0
    altitude_m: 9961
    altitude_offset_m: 89
    start_time_s: 2760.7
    waypoints: [[46.9118, 11.8334], [49.7199, 8.6239]]
  - id: 1951
    speed_mps: 213.4
    altitude_m: 8184
    altitude_offset_m: -37
    start_time_s: 2517.7
    waypoints: [[49.5296, 12.0495], [47.2657, 9.5313]]
  - id: 1952
    speed_mps: 217.6
    altitude_m: 7545
    altitude_offset_m: -84
    start_time_s: 233.8
    waypoints: [[47.4708, 22.1199], [49.4185, 16.1815]]
  - id: 1953
    speed_mps: 238.0
    altitude_m: 6740
    altitude_offset_m: -122
    start_time_s: 1779.5
    waypoints: [[49.5233, 15.0536], [46.5082, 21.3887]]
  - id: 1954
    speed_mps: 251.9
    altitude_m: 11740
    altitude_offset_m: 41
    start_time_s: 2550.7
    waypoints: [[44.7714, 14.1349], [45.7502, 15.3821], [45.7662, 17.2665], [47.0055, 17.9030], [48.2115, 17.1262]]
  - id: 1955
    speed_mps: 253.0
    altitude_m: 9882
    altitude_offset_m: 95
    start_time_s: 3083.2
    waypoints: [[47.2441, 18.8221], [45.8663, 11.3415]]
  - id: 1956
    speed_mps: 246.6
    altitude_m: 8135
    altitude_offset_m: -22
    start_time_s: 3131.5
    waypoints: [[46.8210, 8.6985], [51.1697, 8.9095]]
  - id: 1957
    speed_mps: 226.5
    altitude_m: 9155
    altitude_offset_m: 122
    start_time_s: 1672.4
    waypoints: [[50.2612, 17.7493], [46.6668, 22.7831]]
  - id: 1958
    speed_mps: 243.5
    altitude_m: 7519
    altitude_offset_m: -108
    start_time_s: -234.8
    waypoints: [[46.0514, 10.4755], [47.8072, 6.7154]]
  - id: 1959
    speed_mps: 222.0
    altitude_m: 8416
    altitude_offset_m: -101
    start_time_s: 2852.1
    waypoints: [[46.3363, 19.7050], [48.1164, 14.0114]]
  - id: 1960
    speed_mps: 228.1
    altitude_m: 9799
    altitude_offset_m: -120
    start_time_s: 505.9
    waypoints: [[46.9384, 19.7334], [45.7400, 13.6875]]
  - id: 1961
    speed_mps: 235.2
    altitude_m: 11066
    altitude_offset_m: 2
    start_time_s: 2134.6
    waypoints: [[44.9916, 7.3182], [45.5169, 8.6413], [45.4099, 10.1583], [46.3844, 10.7908], [45.9412, 12.1959], [44.8846, 12.4301]]
  - id: 1962
    speed_mps: 208.9
    altitude_m: 8955
    altitude_offset_m: -117
    start_time_s: 79.4
    waypoints: [[48.9196, 11.9271], [45.4691, 10.3835]]
  - id: 1963
    speed_mps: 252.0
    altitude_m: 11364
    altitude_offset_m: 66
    start_time_s: -808.3
    waypoints: [[46.7209, 16.0070], [47.0584, 21.6536]]
  - id: 1964
    speed_mps: 251.2
    altitude_m: 10049
    altitude_offset_m: 86
    start_time_s: 1750.7
    waypoints: [[47.6469, 23.8682], [48.6937, 17.1168]]
  - id: 1965
    speed_mps: 223.7
    altitude_m: 7133
    altitude_offset_m: -65
    start_time_s: -423.6
    waypoints: [[45.6462, 8.3484], [45.8193, 9.5072], [45.0999, 10.0893], [44.9008, 11.2248], [44.1511, 11.7151]]
  - id: 1966
    speed_mps: 233.0
    altitude_m: 10313
    altitude_offset_m: 132
    start_time_s: 169.6
    waypoints: [[47.2592, 19.4570], [50.0686, 20.9815]]
  - id: 1967
    speed_mps: 236.6
    altitude_m: 6931
    altitude_offset_m: -150
    start_time_s: -851.1
    waypoints: [[48.4737, 12.4260], [47.7621, 13.4910], [48.5823, 14.3641], [48.5369, 15.8824], [49.3117, 16.8587], [50.1713, 16.0502]]
  - id: 1968
    speed_mps: 216.7
    altitude_m: 10808
    altitude_offset_m: 62
    start_time_s: 383.0
    waypoints: [[47.8757, 11.7173], [45.8384, 15.4592]]
  - id: 1969
    speed_mps: 255.0
    altitude_m: 11752
    altitude_offset_m: 14
    start_time_s: -9.4
    waypoints: [[46.5902, 16.6056], [47.8658, 18.5236], [48.1304, 21.2192], [47.3020, 23.6330]]
  - id: 1970
    speed_mps: 232.9
    altitude_m: 11480
    altitude_offset_m: -9
    start_time_s: 555.3
    waypoints: [[48.0650, 13.8189], [46.6037, 9.7812]]
  - id: 1971
    speed_mps: 225.3
    altitude_m: 9972
    altitude_offset_m: -46
    start_time_s: 2117.0
    waypoints: [[49.7475, 15.0016], [48.7046, 16.9066], [49.6029, 18.9740], [49.4403, 21.4621]]
  - id: 1972
    speed_mps: 211.3
    altitude_m: 6067
    altitude_offset_m: 116
    start_time_s: 1061.4
    waypoints: [[47.4910, 14.2722], [43.9016, 11.6979]]
  - id: 1973
    speed_mps: 244.0
    altitude_m: 8295
    altitude_offset_m: -135
    start_time_s: 848.4
    waypoints: [[45.0738, 19.2282], [48.2461, 15.1911]]
  - id: 1974
    speed_mps: 201.1
    altitude_m: 7721
    altitude_offset_m: 75
    start_time_s: 2139.4
    waypoints: [[49.0184, 6.8120], [47.4124, 12.2499]]
  - id: 1975
    speed_mps: 247.8
    altitude_m: 11837
    altitude_offset_m: 1
    start_time_s: -111.1
    waypoints: [[47.1667, 10.6135], [50.8531, 16.6416]]
  - id: 1976
    speed_mps: 259.4
    altitude_m: 9782
    altitude_offset_m: 20
    start_time_s: 617.2
    waypoints: [[44.6566, 19.1272], [48.3050, 19.9443]]
  - id: 1977
    speed_mps: 251.3
    altitude_m: 6821
    altitude_offset_m: -116
    start_time_s: 1739.4
    waypoints: [[47.1526, 12.3273], [47.3650, 19.9709]]
  - id: 1978
    speed_mps: 237.3
    altitude_m: 7798
    altitude_offset_m: 72
    start_time_s: 593.3
    waypoints: [[47.8618, 14.7881], [49.7592, 20.0374]]
  - id: 1979
    speed_mps: 201.0
    altitude_m: 9693
    altitude_offset_m: -20
    start_time_s: 3221.9
    waypoints: [[50.0227, 8.1343], [47.3383, 11.4966]]
  - id: 1980
    speed_mps: 205.7
    altitude_m: 7305
    altitude_offset_m: -88
    start_time_s: 267.2
    waypoints: [[45.4499, 16.8176], [48.0953, 21.2280]]
  - id: 1981
    speed_mps: 200.0
    altitude_m: 8075
    altitude_offset_m: -14
    start_time_s: 554.3
    waypoints: [[48.9748, 7.2012], [46.5388, 12.3790]]
  - id: 1982
    speed_mps: 226.3
    altitude_m: 10895
    altitude_offset_m: 61
    start_time_s: -813.8
    waypoints: [[49.4089, 14.1832], [46.5957, 8.1220]]
  - id: 1983
    speed_mps: 237.5
    altitude_m: 11839
    altitude_offset_m: 42
    start_time_s: 2598.9
    waypoints: [[47.7628, 7.7484], [43.8071, 12.9890]]
  - id: 1984
    speed_mps: 253.7
    altitude_m: 10409
    altitude_offset_m: 148
    start_time_s: -122.5
    waypoints: [[47.8374, 22.6327], [47.5767, 15.6027]]
  - id: 1985
    speed_mps: 201.4
    altitude_m: 10378
    altitude_offset_m: 42
    start_time_s: 2613.4
    waypoints: [[47.7954, 13.3636], [49.7307, 10.1185]]
  - id: 1986
    speed_mps: 202.5
    altitude_m: 10801
    altitude_offset_m: 149
    start_time_s: 2777.4
    waypoints: [[47.6600, 9.5507], [44.3756, 10.3072]]
  - id: 1987
    speed_mps: 218.6
    altitude_m: 8640
    altitude_offset_m: -140
    start_time_s: -393.8
    waypoints: [[45.1346, 20.2045], [49.6452, 18.5028]]
  - id: 1988
    speed_mps: 238.2
    altitude_m: 10523
    altitude_offset_m: 44
    start_time_s: 1598.7
    waypoints: [[49.2469, 16.5763], [46.1471, 11.0273]]
  - id: 1989
    speed_mps: 239.5
    altitude_m: 6732
    altitude_offset_m: 112
    start_time_s: 3153.5
    waypoints: [[45.6497, 11.9037], [49.8400, 10.2479]]
  - id: 1990
    speed_mps: 258.1
    altitude_m: 6130
    altitude_offset_m: -43
    start_time_s: 955.8
    waypoints: [[45.9127, 10.7216], [49.8640, 7.8575]]
  - id: 1991
    speed_mps: 235.9
    altitude_m: 7969
    altitude_offset_m: -98
    start_time_s: 1233.6
    waypoints: [[48.7876, 21.1441], [47.6821, 15.2184]]
  - id: 1992
    speed_mps: 253.1
    altitude_m: 11041
    altitude_offset_m: -136
    start_time_s: 2859.6
    waypoints: [[46.4738, 12.1791], [45.9824, 5.9328]]
  - id: 1993
    speed_mps: 249.3
    altitude_m: 6720
    altitude_offset_m: -54
    start_time_s: -339.5
    waypoints: [[44.1489, 9.9937], [48.5868, 11.0874]]
  - id: 1994
    speed_mps: 210.9
    altitude_m: 10659
    altitude_offset_m: 76
    start_time_s: -727.8
    waypoints: [[49.4975, 17.7326], [46.7401, 18.6966]]
  - id: 1995
    speed_mps: 251.1
    altitude_m: 10908
    altitude_offset_m: -100
    start_time_s: 2612.5
    waypoints: [[45.8921, 12.0507], [50.4052, 16.2895]]
  - id: 1996
    speed_mps: 245.6
    altitude_m: 11837
    altitude_offset_m: -53
    start_time_s: 2894.5
    waypoints: [[50.1796, 11.4196], [46.7776, 7.4294]]
  - id: 1997
    speed_mps: 224.1
    altitude_m: 10400
    altitude_offset_m: -17
    start_time_s: -608.1
    waypoints: [[45.8008, 8.2766], [48.6169, 10.2143]]
  - id: 1998
    speed_mps: 225.4
    altitude_m: 9184
    altitude_offset_m: -135
    start_time_s: 865.0
    waypoints: [[49.2077, 10.5797], [44.0989, 8.9166]]
  - id: 1999
    speed_mps: 206.5
    altitude_m: 9965
    altitude_offset_m: -104
    start_time_s: 245.2
    waypoints: [[49.7402, 17.1395], [48.0855, 20.4468]]
  - id: 2000
    speed_mps: 204.2
    altitude_m: 11806
    altitude_offset_m: -57
    start_time_s: 150.2
    waypoints: [[45.8814, 18.7387], [47.6489, 21.6355]]
  - id: 2001
    speed_mps: 240.2
    altitude_m: 7680
    altitude_offset_m: 83
    start_time_s: 1789.5
    waypoints: [[50.3826, 15.5740], [45.4169, 12.8025]]
  - id: 2002
    speed_mps: 207.4
    altitude_m: 7533
    altitude_offset_m: 83
    start_time_s: 1918.5
    waypoints: [[47.6748, 9.3834], [47.7781, 14.8589]]
  - id: 2003
    speed_mps: 229.4
    altitude_m: 8060
    altitude_offset_m: -46
    start_time_s: 1813.4
    waypoints: [[44.6514, 11.3150], [45.7495, 11.5303], [45.5415, 13.0879], [44.5658, 13.8329], [44.3392, 15.3531]]
  - id: 2004
    speed_mps: 217.2
    altitude_m: 10410
    altitude_offset_m: -56
    start_time_s: 2060.3
    waypoints: [[45.6823, 10.7288], [49.5283, 6.0655]]
  - id: 2005
    speed_mps: 224.3
    altitude_m: 10938
    altitude_offset_m: -75
    start_time_s: 582.6
    waypoints: [[46.1820, 13.0608], [49.6759, 9.5183]]
  - id: 2006
    speed_mps: 240.3
    altitude_m: 6177
    altitude_offset_m: -6
    start_time_s: 937.0
    waypoints: [[43.6058, 15.6132], [48.0003, 12.1521]]
  - id: 2007
    speed_mps: 242.1
    altitude_m: 9354
    altitude_offset_m: 51
    start_time_s: 3051.7
    waypoints: [[49.3817, 16.9079], [45.1593, 16.9873]]
  - id: 2008
    speed_mps: 237.6
    altitude_m: 7453
    altitude_offset_m: 104
    start_time_s: 2210.2
    waypoints: [[45.8464, 10.9737], [49.3247, 11.6909]]
  - id: 2009
    speed_mps: 259.2
    altitude_m: 6822
    altitude_offset_m: 137
    start_time_s: 1711.5
    waypoints: [[44.4565, 7.5764], [46.0139, 9.3547], [47.9997, 9.6807], [48.3978, 12.6187]]
  - id: 2010
    speed_mps: 205.7
    altitude_m: 11192
    altitude_offset_m: -42
    start_time_s: -190.5
    waypoints: [[45.3922, 13.1248], [46.2790, 8.6596]]
  - id: 2011
    speed_mps: 242.3
    altitude_m: 6928
    altitude_offset_m: -39
    start_time_s: 1596.9
    waypoints: [[48.2525, 15.9137], [45.5214, 9.3964]]
  - id: 2012
    speed_mps: 238.2
    altitude_m: 6453
    altitude_offset_m: -80
    start_time_s: 353.6
    waypoints: [[48.0116, 10.4824], [45.0184, 8.0494]]
  - id: 2013
    speed_mps: 244.2
    altitude_m: 8068
    altitude_offset_m: -5
    start_time_s: 2519.6
    waypoints: [[46.9323, 19.2280], [50.1664, 19.3933]]
  - id: 2014
    speed_mps: 225.9
    altitude_m: 9532
    altitude_offset_m: -128
    start_time_s: 1784.1
    waypoints: [[46.7458, 8.5431], [50.1286, 10.1796]]
  - id: 2015
    speed_mps: 241.8
    altitude_m: 8776
    altitude_offset_m: -50
    start_time_s: 1330.3
    waypoints: [[48.6170, 12.3309], [45.5701, 11.9996]]
  - id: 2016
    speed_mps: 240.7
    altitude_m: 8116
    altitude_offset_m: -131
    start_time_s: 1104.4
    waypoints: [[49.2602, 14.6817], [44.0727, 16.0418]]
  - id: 2017
    speed_mps: 217.6
    altitude_m: 8862
    altitude_offset_m: -51
    start_time_s: 2369.0
    waypoints: [[48.3703, 15.2992], [45.3075, 10.5187]]
  - id: 2018
    speed_mps: 221.0
    altitude_m: 9167
    altitude_offset_m: 106
    start_time_s: 105.0
    waypoints: [[50.5781, 20.5640], [47.1021, 17.0167]]
  - id: 2019
    speed_mps: 212.4
    altitude_m: 8334
    altitude_offset_m: -29
    start_time_s: -482.4
    waypoints: [[49.3219, 6.9061], [45.2230, 10.2924]]
  - id: 2020
    speed_mps: 221.1
    altitude_m: 11914
    altitude_offset_m: 150
    start_time_s: -877.6
    waypoints: [[45.1631, 13.0033], [46.7321, 16.5012]]
  - id: 2021
    speed_mps: 219.7
    altitude_m: 7434
    altitude_offset_m: 104
    start_time_s: 318.6
    waypoints: [[48.7335, 9.5036], [47.8517, 9.3968], [47.7952, 8.0818], [47.1896, 7.1273], [47.3522, 5.8456], [47.0529, 4.6203]]
  - id: 2022
    speed_mps: 208.8
    altitude_m: 11186
    altitude_offset_m: 42
    start_time_s: -107.6
    waypoints: [[47.2983, 18.0065], [44.7140, 21.0610]]
  - id: 2023
    speed_mps: 233.0
    altitude_m: 10066
    altitude_offset_m: 121
    start_time_s: 1060.2
    waypoints: [[44.2003, 18.9523], [45.1710, 19.1160], [45.4375, 20.4532], [44.6813, 21.3302], [43.8345, 20.6481], [44.3698, 19.5090]]
  - id: 2024
    speed_mps: 236.2
    altitude_m: 11006
    altitude_offset_m: 17
    start_time_s: 1563.0
    waypoints: [[49.3809, 19.8035], [45.8929, 15.3798]]
  - id: 2025
    speed_mps: 247.2
    altitude_m: 11786
    altitude_offset_m: 117
    start_time_s: 3129.5
    waypoints: [[44.6564, 8.7704], [48.4009, 15.0631]]
  - id: 2026
    speed_mps: 207.5
    altitude_m: 8030
    altitude_offset_m: -72
    start_time_s: 1165.7
    waypoints: [[44.1502, 16.9191], [48.0068, 13.7460]]
  - id: 2027
    speed_mps: 235.5
    altitude_m: 7737
    altitude_offset_m: -67
    start_time_s: 1063.5
    waypoints: [[48.1095, 13.5273], [47.1939, 14.1883], [46.3015, 13.4734], [46.4792, 12.0200], [47.4957, 12.1013], [48.2185, 13.1700]]
  - id: 2028
    speed_mps: 202.8
    altitude_m: 11437
    altitude_offset_m: 113
    start_time_s: -874.1
    waypoints: [[50.2644, 19.4463], [47.6168, 21.4248]]
  - id: 2029
    speed_mps: 209.1
    altitude_m: 9690
    altitude_offset_m: 48
    start_time_s: 679.3
    waypoints: [[45.7881, 21.5820], [47.6904, 15.0910]]
  - id: 2030
    speed_mps: 221.9
    altitude_m: 10283
    altitude_offset_m: 22
    start_time_s: -562.3
    waypoints: [[47.3834, 10.5473], [50.2240, 15.4065]]
  - id: 2031
    speed_mps: 254.4
    altitude_m: 9282
    altitude_offset_m: -71
    start_time_s: 1471.5
    waypoints: [[49.8076, 12.1402], [45.5438, 13.4048]]
  - id: 2032
    speed_mps: 228.6
    altitude_m: 7024
    altitude_offset_m: 10
    start_time_s: 2457.6
    waypoints: [[49.0573, 15.7648], [45.1916, 18.3233]]
  - id: 2033
    speed_mps: 248.4
    altitude_m: 7844
    altitude_offset_m: -63
    start_time_s: 2228.0
    waypoints: [[45.4774, 16.5833], [47.9925, 20.5612]]
  - id: 2034
    speed_mps: 208.9
    altitude_m: 8950
    altitude_offset_m: -135
    start_time_s: 3252.0
    waypoints: [[47.3500, 16.0448], [45.0775, 21.0042]]
  - id: 2035
    speed_mps: 248.0
    altitude_m: 6059
    altitude_offset_m: 64
    start_time_s: 579.6
    waypoints: [[48.8986, 11.8463], [46.8998, 6.5777]]
  - id: 2036
    speed_mps: 214.9
    altitude_m: 8244
    altitude_offset_m: 60
    start_time_s: 233.3
    waypoints: [[49.5231, 15.9658], [48.7134, 16.9241], [48.9364, 18.4423], [49.7376, 19.4215]]
  - id: 2037
    speed_mps: 256.6
    altitude_m: 11241
    altitude_offset_m: -5
    start_time_s: -159.0
    waypoints: [[49.1024, 6.9611], [46.4946, 11.7639]]
  - id: 2038
    speed_mps: 222.1
    altitude_m: 11088
    altitude_offset_m: 132
    start_time_s: 2498.7
    waypoints: [[45.0377, 12.0759], [49.5618, 12.7214]]
  - id: 2039
    speed_mps: 238.2
    altitude_m: 11491
    altitude_offset_m: -127
    start_time_s: 1948.5
    waypoints: [[45.0205, 16.8211], [48.2346, 18.0064]]
  - id: 2040
    speed_mps: 237.4
    altitude_m: 7939
    altitude_offset_m: 61
    start_time_s: 1616.7
    waypoints: [[48.0162, 14.2242], [43.7385, 10.2568]]
  - id: 2041
    speed_mps: 223.8
    altitude_m: 11848
    altitude_offset_m: -119
    start_time_s: 1938.7
    waypoints: [[48.5660, 10.1828], [46.1600, 14.8669]]
  - id: 2042
    speed_mps: 243.9
    altitude_m: 6817
    altitude_offset_m: 68
    start_time_s: 2211.3
    waypoints: [[47.7966, 11.0869], [43.9838, 12.4465]]
  - id: 2043
    speed_mps: 230.5
    altitude_m: 10831
    altitude_offset_m: 123
    start_time_s: 2332.5
    waypoints: [[47.0400, 9.7530], [47.5494, 14.7257]]
  - id: 2044
    speed_mps: 257.1
    altitude_m: 7671
    altitude_offset_m: -145
    start_time_s: 490.3
    waypoints: [[46.1027, 7.3240], [45.2121, 12.6050]]
  - id: 2045
    speed_mps: 256.0
    altitude_m: 8991
    altitude_offset_m: 122
    start_time_s: 1383.2
    waypoints: [[45.5253, 15.6062], [49.6013, 18.8017]]
  - id: 2046
    speed_mps: 236.7
    altitude_m: 9101
    altitude_offset_m: 57
    start_time_s: 1656.9
    waypoints: [[47.2046, 11.4902], [48.6087, 17.6831]]
  - id: 2047
    speed_mps: 200.7
    altitude_m: 11337
    altitude_offset_m: -5
    start_time_s: 2157.6
    waypoints: [[46.5318, 15.5685], [49.2837, 15.5524]]
  - id: 2048
    speed_mps: 202.4
    altitude_m: 9702
    altitude_offset_m: 22
    start_time_s: 1439.6
    waypoints: [[47.5610, 18.2556], [49.9568, 22.0272]]
  - id: 2049
    speed_mps: 228.8
    altitude_m: 6161
    altitude_offset_m: -139
    start_time_s: 2569.7
    waypoints: [[50.6222, 19.3496], [47.1764, 18.0475]]
  - id: 2050
    speed_mps: 242.1
    altitude_m: 7578
    altitude_offset_m: -143
    start_time_s: -528.8
    waypoints: [[48.7807, 18.1135], [45.4667, 22.4973]]
  - id: 2051
    speed_mps: 259.0
    altitude_m: 9659
    altitude_offset_m: 31
    start_time_s: 808.6
    waypoints: [[44.3667, 13.4301], [48.7857, 15.5016]]
  - id: 2052
    speed_mps: 254.4
    altitude_m: 9233
    altitude_offset_m: -104
    start_time_s: 898.3
    waypoints: [[48.4304, 5.2311], [47.9437, 12.2490]]
  - id: 2053
    speed_mps: 209.1
    altitude_m: 6840
    altitude_offset_m: -104
    start_time_s: -273.5
    waypoints: [[48.0270, 9.0754], [44.3895, 11.4971]]
  - id: 2054
    speed_mps: 243.7
    altitude_m: 7051
    altitude_offset_m: -38
    start_time_s: 916.8
    waypoints: [[49.4334, 17.7634], [44.7377, 16.8516]]
  - id: 2055
    speed_mps: 254.1
    altitude_m: 7575
    altitude_offset_m: 8
    start_time_s: -669.6
    waypoints: [[49.6011, 11.0392], [44.6643, 13.1559]]
  - id: 2056
    speed_mps: 257.1
    altitude_m: 10104
    altitude_offset_m: 75
    start_time_s: -39.7
    waypoints: [[48.1776, 7.3235], [45.0769, 14.5909]]
  - id: 2057
    speed_mps: 211.2
    altitude_m: 9382
    altitude_offset_m: 51
    start_time_s: 178.2
    waypoints: [[49.4479, 14.0459], [47.1029, 11.3675]]
  - id: 2058
    speed_mps: 213.0
    altitude_m: 11700
    altitude_offset_m: 18
    start_time_s: 1180.8
    waypoints: [[46.0508, 13.2986], [45.4530, 7.1358]]
  - id: 2059
    speed_mps: 217.2
    altitude_m: 9500
    altitude_offset_m: -146
    start_time_s: -40.7
    waypoints: [[48.4772, 6.9223], [47.9637, 14.3614]]
  - id: 2060
    speed_mps: 200.2
    altitude_m: 11670
    altitude_offset_m: 116
    start_time_s: 1889.3
    waypoints: [[45.4492, 12.0018], [47.6078, 16.2058]]
  - id: 2061
    speed_mps: 255.1
    altitude_m: 11798
    altitude_offset_m: -146
    start_time_s: -430.3
    waypoints: [[48.8193, 16.8887], [48.2296, 9.7429]]
  - id: 2062
    speed_mps: 216.4
    altitude_m: 6494
    altitude_offset_m: 146
    start_time_s: 578.1
    waypoints: [[49.5886, 15.2869], [44.8748, 15.7199]]
  - id: 2063
    speed_mps: 237.4
    altitude_m: 10963
    altitude_offset_m: -9
    start_time_s: 979.1
    waypoints: [[46.3635, 9.5274], [51.4458, 8.2872]]
  - id: 2064
    speed_mps: 240.8
    altitude_m: 11229
    altitude_offset_m: 67
    start_time_s: 924.2
    waypoints: [[46.9289, 8.3709], [45.7210, 12.4357]]
  - id: 2065
    speed_mps: 237.4
    altitude_m: 7188
    altitude_offset_m: 28
    start_time_s: -421.6
    waypoints: [[45.0647, 20.3063], [48.3588, 14.0280]]
  - id: 2066
    speed_mps: 239.4
    altitude_m: 6822
    altitude_offset_m: -44
    start_time_s: 173.2
    waypoints: [[46.9885, 17.3990], [46.4226, 15.9546], [47.2007, 14.7358], [48.3411, 14.6956], [48.3553, 12.9794]]
  - id: 2067
    speed_mps: 223.6
    altitude_m: 9941
    altitude_offset_m: 47
    start_time_s: -538.3
    waypoints: [[48.6608, 8.0207], [47.0058, 15.2329]]
  - id: 2068
    speed_mps: 227.3
    altitude_m: 8107
    altitude_offset_m: 72
    start_time_s: 1895.9
    waypoints: [[45.9600, 14.0969], [47.3952, 7.3648]]
  - id: 2069
    speed_mps: 230.8
    altitude_m: 10789
    altitude_offset_m: -74
    start_time_s: 2256.4
    waypoints: [[47.5994, 16.0959], [47.4129, 20.6599]]
  - id: 2070
    speed_mps: 255.2
    altitude_m: 6148
    altitude_offset_m: 94
    start_time_s: -726.6
    waypoints: [[46.0188, 14.0514], [45.6020, 7.2086]]
  - id: 2071
    speed_mps: 235.7
    altitude_m: 8906
    altitude_offset_m: -28
    start_time_s: -156.1
    waypoints: [[46.5440, 14.6668], [49.5574, 17.3247]]
  - id: 2072
    speed_mps: 232.1
    altitude_m: 6116
    altitude_offset_m: -69
    start_time_s: 1864.9
    waypoints: [[48.4195, 11.5897], [48.4536, 18.1109]]
  - id: 2073
    speed_mps: 225.1
    altitude_m: 7489
    altitude_offset_m: -58
    start_time_s: 1852.8
    waypoints: [[47.5198, 15.1022], [49.2704, 21.3852]]
  - id: 2074
    speed_mps: 201.1
    altitude_m: 9410
    altitude_offset_m: 56
    start_time_s: 2201.6
    waypoints: [[46.6363, 14.8088], [50.9606, 13.6799]]
  - id: 2075
    speed_mps: 253.4
    altitude_m: 10538
    altitude_offset_m: -79
    start_time_s: 3065.4
    waypoints: [[45.2892, 7.4965], [46.7672, 15.7615]]
  - id: 2076
    speed_mps: 215.7
    altitude_m: 7075
    altitude_offset_m: -49
    start_time_s: 2013.2
    waypoints: [[47.8471, 12.0413], [44.7379, 7.0375]]
  - id: 2077
    speed_mps: 252.3
    altitude_m: 6281
    altitude_offset_m: -147
    start_time_s: 2253.8
    waypoints: [[47.3018, 15.0677], [50.4887, 8.2677]]
  - id: 2078
    speed_mps: 259.2
    altitude_m: 8403
    altitude_offset_m: -144
    start_time_s: 2729.9
    waypoints: [[45.3465, 14.7530], [46.9813, 21.5536]]
  - id: 2079
    speed_mps: 216.7
    altitude_m: 6240
    altitude_offset_m: 132
    start_time_s: -858.3
    waypoints: [[47.0057, 13.8923], [48.7727, 10.4179]]
  - id: 2080
    speed_mps: 238.5
    altitude_m: 6809
    altitude_offset_m: -26
    start_time_s: 313.8
    waypoints: [[48.4837, 7.8084], [48.4119, 10.1664], [49.9686, 10.4215], [51.2865, 9.0888]]
  - id: 2081
    speed_mps: 230.4
    altitude_m: 7117
    altitude_offset_m: 113
    start_time_s: 2784.7
    waypoints: [[48.8255, 21.8773], [46.2502, 18.8489]]
  - id: 2082
    speed_mps: 200.8
    altitude_m: 10747
    altitude_offset_m: 68
    start_time_s: 1669.7
    waypoints: [[45.3436, 10.4275], [46.4350, 10.2358], [46.5846, 8.6529], [47.6729, 8.8842], [47.6764, 7.2511]]
  - id: 2083
    speed_mps: 238.2
    altitude_m: 7727
    altitude_offset_m: 110
    start_time_s: 562.1
    waypoints: [[51.1515, 10.6166], [46.1216, 8.6339]]
  - id: 2084
    speed_mps: 251.3
    altitude_m: 11059
    altitude_offset_m: -86
    start_time_s: 402.6
    waypoints: [[44.3905, 15.1822], [48.7237, 19.8038]]
  - id: 2085
    speed_mps: 251.9
    altitude_m: 9256
    altitude_offset_m: 0
    start_time_s: -317.4
    waypoints: [[49.5575, 11.9103], [44.4763, 9.2805]]
  - id: 2086
    speed_mps: 259.8
    altitude_m: 11327
    altitude_offset_m: 116
    start_time_s: 351.3
    waypoints: [[46.1021, 16.6576], [50.4154, 22.1994]]
  - id: 2087
    speed_mps: 258.7
    altitude_m: 11324
    altitude_offset_m: -35
    start_time_s: 2446.2
    waypoints: [[45.5390, 16.2260], [46.8585, 8.9221]]
  - id: 2088
    speed_mps: 233.2
    altitude_m: 10844
    altitude_offset_m: -69
    start_time_s: 273.0
    waypoints: [[46.5592, 12.2921], [47.1311, 11.8386], [46.7638, 11.0520], [46.1135, 11.0198], [45.6435, 11.6660], [46.0228, 12.4247]]
  - id: 2089
    speed_mps: 232.4
    altitude_m: 6798
    altitude_offset_m: 116
    start_time_s: 2474.5
    waypoints: [[51.5898, 13.0334], [46.2702, 11.8171]]
  - id: 2090
    speed_mps: 221.9
    altitude_m: 7527
    altitude_offset_m: 9
    start_time_s: 314.3
    waypoints: [[45.0909, 22.3679], [45.6178, 21.2816], [46.5224, 21.5770], [47.0708, 20.4843], [46.4278, 19.5086], [45.6924, 20.3232]]
  - id: 2091
    speed_mps: 258.7
    altitude_m: 11624
    altitude_offset_m: 68
    start_time_s: 2738.2
    waypoints: [[46.8702, 21.2353], [49.0003, 12.9852]]
  - id: 2092
    speed_mps: 205.9
    altitude_m: 6497
    altitude_offset_m: -78
    start_time_s: -740.9
    waypoints: [[47.7913, 21.7843], [46.6737, 16.1241]]
  - id: 2093
    speed_mps: 241.0
    altitude_m: 8390
    altitude_offset_m: 84
    start_time_s: -688.4
    waypoints: [[46.6278, 13.0338], [46.9009, 7.7497]]
  - id: 2094
    speed_mps: 212.4
    altitude_m: 7285
    altitude_offset_m: -24
    start_time_s: 692.7
    waypoints: [[46.2751, 11.3681], [45.6574, 15.2836]]
  - id: 2095
    speed_mps: 235.6
    altitude_m: 11354
    altitude_offset_m: 108
    start_time_s: 1274.7
    waypoints: [[48.3094, 13.8787], [49.3546, 8.0059]]
  - id: 2096
    speed_mps: 242.8
    altitude_m: 7741
    altitude_offset_m: -4
    start_time_s: 449.6
    waypoints: [[45.4090, 16.5192], [46.3894, 24.0017]]
  - id: 2097
    speed_mps: 200.4
    altitude_m: 6802
    altitude_offset_m: -24
    start_time_s: 345.2
    waypoints: [[47.7366, 10.2372], [50.3596, 9.7962]]
  - id: 2098
    speed_mps: 207.5
    altitude_m: 9671
    altitude_offset_m: -105
    start_time_s: 1259.7
    waypoints: [[48.3921, 10.5277], [45.1257, 13.6921]]
  - id: 2099
    speed_mps: 202.4
    altitude_m: 7475
    altitude_offset_m: 100
    start_time_s: 2054.6
    waypoints: [[50.0538, 18.0012], [47.3815, 22.0232]]
  - id: 2100
    speed_mps: 219.4
    altitude_m: 7276
    altitude_offset_m: -59
    start_time_s: 1587.6
    waypoints: [[46.6915, 9.5293], [46.0229, 16.5252]]
  - id: 2101
    speed_mps: 230.5
    altitude_m: 10470
    altitude_offset_m: 48
    start_time_s: 1585.4
    waypoints: [[47.5899, 18.6187], [48.0378, 17.4483], [48.7927, 18.1994], [48.5099, 19.5002], [48.6997, 20.8379], [47.9430, 21.5836]]
  - id: 2102
    speed_mps: 238.1
    altitude_m: 10246
    altitude_offset_m: 17
    start_time_s: 525.1
    waypoints: [[45.8906, 11.2352], [51.0309, 12.3409]]
  - id: 2103
    speed_mps: 252.4
    altitude_m: 10511
    altitude_offset_m: -10
    start_time_s: 1291.5
    waypoints: [[46.5680, 14.9970], [49.1377, 19.6620]]
  - id: 2104
    speed_mps: 244.3
    altitude_m: 10657
    altitude_offset_m: -10
    start_time_s: 1740.5
    waypoints: [[43.7731, 10.5109], [48.1942, 11.4456]]
  - id: 2105
    speed_mps: 213.6
    altitude_m: 7529
    altitude_offset_m: -74
    start_time_s: 675.3
    waypoints: [[47.2887, 9.4646], [44.2141, 8.6947]]
  - id: 2106
    speed_mps: 228.1
    altitude_m: 9373
    altitude_offset_m: -128
    start_time_s: -550.7
    waypoints: [[45.3901, 9.5927], [48.4312, 8.9429]]
  - id: 2107
    speed_mps: 258.1
    altitude_m: 11753
    altitude_offset_m: -68
    start_time_s: 599.2
    waypoints: [[43.9385, 9.2151], [47.4887, 12.2027]]
  - id: 2108
    speed_mps: 226.1
    altitude_m: 8748
    altitude_offset_m: -79
    start_time_s: 1990.4
    waypoints: [[46.7856, 12.1966], [47.9540, 13.7496], [49.2659, 12.4395], [50.5935, 13.7474]]
  - id: 2109
    speed_mps: 240.2
    altitude_m: 7040
    altitude_offset_m: -80
    start_time_s: 2450.7
    waypoints: [[45.1119, 12.4339], [46.0802, 12.9321], [45.7042, 14.3084], [44.7018, 14.6392], [44.7529, 16.0859]]
  - id: 2110
    speed_mps: 232.4
    altitude_m: 10264
    altitude_offset_m: 127
    start_time_s: 1815.2
    waypoints: [[49.3042, 18.0290], [44.3742, 15.5295]]
  - id: 2111
    speed_mps: 234.2
    altitude_m: 6265
    altitude_offset_m: 130
    start_time_s: 2450.0
    waypoints: [[45.1349, 16.8535], [48.6094, 20.2346]]
  - id: 2112
    speed_mps: 236.6
    altitude_m: 10332
    altitude_offset_m: -16
    start_time_s: -133.1
    waypoints: [[47.5894, 14.5368], [48.0856, 21.9243]]
  - id: 2113
    speed_mps: 225.8
    altitude_m: 7477
    altitude_offset_m: 146
    start_time_s: -628.3
    waypoints: [[48.4925, 20.6463], [46.2536, 17.0926]]
  - id: 2114
    speed_mps: 235.8
    altitude_m: 10329
    altitude_offset_m: -148
    start_time_s: 1155.5
    waypoints: [[49.5773, 10.9789], [46.0216, 8.7201]]
  - id: 2115
    speed_mps: 202.4
    altitude_m: 10424
    altitude_offset_m: -127
    start_time_s: 305.5
    waypoints: [[48.2266, 11.3840], [45.7885, 15.4571]]
  - id: 2116
    speed_mps: 234.5
    altitude_m: 10022
    altitude_offset_m: -3
    start_time_s: -879.1
    waypoints: [[46.1593, 23.0583], [49.5760, 16.7175]]
  - id: 2117
    speed_mps: 201.7
    altitude_m: 11523
    altitude_offset_m: -79
    start_time_s: 577.2
    waypoints: [[46.5805, 21.2715], [47.3205, 19.7417], [48.5490, 20.2777], [49.3765, 21.7649]]
  - id: 2118
    speed_mps: 220.8
    altitude_m: 9329
    altitude_offset_m: 43
    start_time_s: 2539.4
    waypoints: [[48.3373, 13.1338], [44.2022, 17.3500]]
  - id: 2119
    speed_mps: 245.1
    altitude_m: 8932
    altitude_offset_m: -15
    start_time_s: 2435.2
    waypoints: [[47.4580, 9.6380], [47.6053, 10.8296], [47.1909, 11.8716], [47.4907, 12.9947], [47.1463, 14.0891], [46.4191, 13.5422]]
  - id: 2120
    speed_mps: 248.4
    altitude_m: 10367
    altitude_offset_m: -88
    start_time_s: 1803.5
    waypoints: [[51.0425, 10.7403], [46.9007, 13.6524]]
  - id: 2121
    speed_mps: 243.8
    altitude_m: 8886
    altitude_offset_m: -130
    start_time_s: 276.2
    waypoints: [[45.9995, 16.6856], [48.7210, 11.1165]]
  - id: 2122
    speed_mps: 242.8
    altitude_m: 8583
    altitude_offset_m: 135
    start_time_s: 54.7
    waypoints: [[45.8714, 20.3341], [46.2221, 13.4104]]
  - id: 2123
    speed_mps: 258.9
    altitude_m: 8450
    altitude_offset_m: -62
    start_time_s: 2755.8
    waypoints: [[43.1725, 14.3004], [48.2815, 13.2120]]
  - id: 2124
    speed_mps: 248.8
    altitude_m: 8617
    altitude_offset_m: 77
    start_time_s: 532.9
    waypoints: [[47.1199, 14.5500], [47.0194, 9.5946]]
  - id: 2125
    speed_mps: 210.0
    altitude_m: 7318
    altitude_offset_m: 7
    start_time_s: 631.4
    waypoints: [[48.9662, 13.5021], [47.9951, 13.0351], [47.9837, 11.5122], [46.9677, 11.3922], [46.5912, 10.0091]]
  - id: 2126
    speed_mps: 205.1
    altitude_m: 6034
    altitude_offset_m: -142
    start_time_s: 873.7
    waypoints: [[46.9843, 18.3369], [50.5364, 18.0792]]
  - id: 2127
    speed_mps: 215.3
    altitude_m: 6391
    altitude_offset_m: 100
    start_time_s: 1442.5
    waypoints: [[50.9076, 21.7980], [49.9609, 20.9327], [48.9381, 21.5364], [48.6008, 19.9550], [47.5058, 19.9991]]
  - id: 2128
    speed_mps: 228.3
    altitude_m: 10320
    altitude_offset_m: -85
    start_time_s: 3287.7
    waypoints: [[48.2203, 16.0117], [46.8210, 20.4764]]
  - id: 2129
    speed_mps: 201.0
    altitude_m: 11896
    altitude_offset_m: -70
    start_time_s: 1717.9
    waypoints: [[48.5070, 11.1328], [45.5901, 12.6290]]
  - id: 2130
    speed_mps: 205.3
    altitude_m: 8754
    altitude_offset_m: -133
    start_time_s: -401.7
    waypoints: [[45.8362, 10.5548], [49.1625, 15.2504]]
  - id: 2131
    speed_mps: 238.6
    altitude_m: 7912
    altitude_offset_m: -19
    start_time_s: -188.2
    waypoints: [[47.7671, 8.8554], [48.0221, 17.0115]]
  - id: 2132
    speed_mps: 200.3
    altitude_m: 7671
    altitude_offset_m: 119
    start_time_s: -319.3
    waypoints: [[49.1295, 12.2299], [46.2377, 14.3114]]
  - id: 2133
    speed_mps: 209.1
    altitude_m: 11290
    altitude_offset_m: -130
    start_time_s: 2043.8
    waypoints: [[45.6091, 6.0770], [48.5768, 11.0814]]
  - id: 2134
    speed_mps: 252.0
    altitude_m: 9360
    altitude_offset_m: -98
    start_time_s: 2940.4
    waypoints: [[49.0623, 7.1603], [48.3623, 8.5435], [47.2456, 8.9543], [46.7593, 10.4828], [47.3140, 11.9613]]
  - id: 2135
    speed_mps: 246.0
    altitude_m: 11758
    altitude_offset_m: -30
    start_time_s: 2357.1
    waypoints: [[46.5560, 15.5739], [50.4580, 17.3219]]
  - id: 2136
    speed_mps: 243.6
    altitude_m: 9052
    altitude_offset_m: 47
    start_time_s: -133.2
    waypoints: [[45.2092, 20.0696], [49.4151, 14.8020]]
  - id: 2137
    speed_mps: 249.2
    altitude_m: 8171
    altitude_offset_m: -59
    start_time_s: 2472.5
    waypoints: [[47.9765, 20.8036], [46.1265, 16.5044]]
  - id: 2138
    speed_mps: 252.9
    altitude_m: 10483
    altitude_offset_m: 3
    start_time_s: 1489.0
    waypoints: [[46.7259, 17.3934], [46.7603, 23.1071]]
  - id: 2139
    speed_mps: 249.5
    altitude_m: 8320
    altitude_offset_m: -70
    start_time_s: 2274.5
    waypoints: [[47.0468, 17.9605], [50.4017, 12.3063]]
  - id: 2140
    speed_mps: 220.8
    altitude_m: 7761
    altitude_offset_m: 143
    start_time_s: 2752.5
    waypoints: [[48.2133, 18.6086], [44.3819, 18.0749]]
  - id: 2141
    speed_mps: 230.3
    altitude_m: 6209
    altitude_offset_m: -47
    start_time_s: -591.6
    waypoints: [[50.5204, 21.1176], [46.0839, 17.5411]]
  - id: 2142
    speed_mps: 219.3
    altitude_m: 9211
    altitude_offset_m: 123
    start_time_s: 2797.2
    waypoints: [[45.1793, 13.5787], [48.3139, 15.8748]]
  - id: 2143
    speed_mps: 232.3
    altitude_m: 8123
    altitude_offset_m: -74
    start_time_s: 2707.2
    waypoints: [[47.7155, 8.1140], [47.1974, 9.4424], [47.7241, 10.7635], [48.6427, 11.4848], [49.4261, 10.4485]]
  - id: 2144
    speed_mps: 242.4
    altitude_m: 10234
    altitude_offset_m: 139
    start_time_s: 2279.1
    waypoints: [[46.0834, 19.4534], [46.9732, 14.6402]]
  - id: 2145
    speed_mps: 202.6
    altitude_m: 8801
    altitude_offset_m: 39
    start_time_s: 120.4
    waypoints: [[45.8062, 8.8064], [49.5921, 12.4501]]
  - id: 2146
    speed_mps: 249.8
    altitude_m: 7407
    altitude_offset_m: 146
    start_time_s: 700.5
    waypoints: [[47.7600, 21.2955], [44.7364, 16.6072]]
  - id: 2147
    speed_mps: 253.9
    altitude_m: 10639
    altitude_offset_m: -128
    start_time_s: -529.2
    waypoints: [[43.7556, 7.7555], [48.2955, 13.0972]]
  - id: 2148
    speed_mps: 201.8
    altitude_m: 11561
    altitude_offset_m: -132
    start_time_s: 835.3
    waypoints: [[49.2704, 16.2515], [48.5770, 22.4601]]
  - id: 2149
    speed_mps: 231.3
    altitude_m: 6427
    altitude_offset_m: 149
    start_time_s: -211.5
    waypoints: [[46.0742, 11.5410], [46.1101, 5.7074]]
  - id: 2150
    speed_mps: 210.3
    altitude_m: 6852
    altitude_offset_m: -129
    start_time_s: 288.1
    waypoints: [[47.0907, 19.0807], [45.6780, 12.6466]]
  - id: 2151
    speed_mps: 206.6
    altitude_m: 6261
    altitude_offset_m: -69
    start_time_s: 1353.2
    waypoints: [[48.1616, 19.1903], [47.1688, 19.7677], [47.6931, 21.1402], [46.7532, 21.8813], [46.1429, 20.6123]]
  - id: 2152
    speed_mps: 214.3
    altitude_m: 8270
    altitude_offset_m: 136
    start_time_s: 384.6
    waypoints: [[46.5506, 14.3828], [46.5683, 7.9708]]
  - id: 2153
    speed_mps: 215.9
    altitude_m: 6171
    altitude_offset_m: -114
    start_time_s: 2370.3
    waypoints: [[46.4883, 10.3902], [47.7865, 17.2643]]
  - id: 2154
    speed_mps: 200.3
    altitude_m: 10058
    altitude_offset_m: 52
    start_time_s: 427.3
    waypoints: [[47.4591, 14.1299], [48.4993, 13.0930], [48.6257, 11.2130], [49.7417, 10.3495]]
  - id: 2155
    speed_mps: 224.8
    altitude_m: 10118
    altitude_offset_m: -82
    start_time_s: -115.3
    waypoints: [[47.7365, 14.8096], [44.1422, 18.8589]]
  - id: 2156
    speed_mps: 234.8
    altitude_m: 9780
    altitude_offset_m: -29
    start_time_s: 1041.7
    waypoints: [[47.1884, 22.2186], [46.1923, 15.9706]]
  - id: 2157
    speed_mps: 224.0
    altitude_m: 8190
    altitude_offset_m: -101
    start_time_s: 29.2
    waypoints: [[49.8973, 18.2326], [47.4784, 21.5079]]
  - id: 2158
    speed_mps: 234.8
    altitude_m: 8159
    altitude_offset_m: 81
    start_time_s: -440.4
    waypoints: [[46.3854, 15.9054], [46.9588, 8.3757]]
  - id: 2159
    speed_mps: 234.3
    altitude_m: 7385
    altitude_offset_m: -96
    start_time_s: 937.2
    waypoints: [[46.5818, 20.2006], [50.4724, 16.4915]]
  - id: 2160
    speed_mps: 236.2
    altitude_m: 6809
    altitude_offset_m: -22
    start_time_s: 2896.7
    waypoints: [[47.6327, 15.6456], [47.2350, 16.9064], [46.2974, 16.7891], [45.5762, 17.6583], [44.6567, 17.3746], [44.4174, 18.6513]]
  - id: 2161
    speed_mps: 216.1
    altitude_m: 11558
    altitude_offset_m: -116
    start_time_s: 1069.8
    waypoints: [[47.9103, 12.9476], [47.3573, 16.9818]]
  - id: 2162
    speed_mps: 233.7
    altitude_m: 10766
    altitude_offset_m: 78
    start_time_s: 923.2
    waypoints: [[45.6279, 9.0423], [46.4502, 9.9717], [47.4310, 9.4428], [47.8951, 10.8334]]
  - id: 2163
    speed_mps: 231.0
    altitude_m: 11950
    altitude_offset_m: 113
    start_time_s: -637.0
    waypoints: [[48.0156, 10.4217], [45.4317, 7.2374]]
  - id: 2164
    speed_mps: 215.3
    altitude_m: 6365
    altitude_offset_m: -7
    start_time_s: 867.9
    waypoints: [[48.3357, 21.5124], [47.3675, 20.4716], [46.1839, 20.6977], [45.8669, 22.3552], [44.6731, 22.3528]]
  - id: 2165
    speed_mps: 229.5
    altitude_m: 8031
    altitude_offset_m: 89
    start_time_s: 195.9
    waypoints: [[47.7740, 15.7786], [50.2575, 11.5274]]
  - id: 2166
    speed_mps: 251.0
    altitude_m: 10028
    altitude_offset_m: 72
    start_time_s: 2838.4
    waypoints: [[48.7526, 21.0735], [48.7762, 15.7816]]
  - id: 2167
    speed_mps: 256.4
    altitude_m: 9438
    altitude_offset_m: 48
    start_time_s: 936.9
    waypoints: [[47.4811, 11.5598], [46.0872, 19.4359]]
  - id: 2168
    speed_mps: 258.3
    altitude_m: 10507
    altitude_offset_m: 117
    start_time_s: 293.5
    waypoints: [[46.9662, 10.8214], [50.2453, 6.4383]]
  - id: 2169
    speed_mps: 210.1
    altitude_m: 10652
    altitude_offset_m: 150
    start_time_s: 25.1
    waypoints: [[45.9274, 14.4615], [47.9313, 10.8088]]
  - id: 2170
    speed_mps: 246.3
    altitude_m: 9268
    altitude_offset_m: -38
    start_time_s: 1551.5
    waypoints: [[44.6123, 13.8524], [48.5151, 13.7351]]
  - id: 2171
    speed_mps: 213.2
    altitude_m: 7987
    altitude_offset_m: -12
    start_time_s: 492.0
    waypoints: [[49.4857, 15.0018], [45.4563, 11.0277]]
  - id: 2172
    speed_mps: 255.2
    altitude_m: 10429
    altitude_offset_m: 122
    start_time_s: 549.0
    waypoints: [[45.7032, 9.4461], [46.7251, 14.0540]]
  - id: 2173
    speed_mps: 203.4
    altitude_m: 9169
    altitude_offset_m: -2
    start_time_s: 658.8
    waypoints: [[50.6468, 7.9874], [46.6701, 10.6958]]
  - id: 2174
    speed_mps: 237.8
    altitude_m: 8503
    altitude_offset_m: -100
    start_time_s: -780.0
    waypoints: [[44.4777, 6.7061], [45.4445, 7.7945], [45.2931, 9.5407], [46.5156, 9.8025], [47.4701, 8.6510]]
  - id: 2175
    speed_mps: 256.0
    altitude_m: 9385
    altitude_offset_m: 84
    start_time_s: 1845.2
    waypoints: [[45.1945, 12.5315], [49.2808, 12.6423]]
  - id: 2176
    speed_mps: 255.7
    altitude_m: 6154
    altitude_offset_m: -146
    start_time_s: 3260.1
    waypoints: [[44.9933, 9.2246], [48.9642, 8.4652]]
  - id: 2177
    speed_mps: 211.1
    altitude_m: 8466
    altitude_offset_m: 139
    start_time_s: 2906.6
    waypoints: [[46.6930, 11.6190], [48.0906, 10.4942], [47.4799, 8.3069], [45.9820, 7.5223]]
  - id: 2178
    speed_mps: 218.6
    altitude_m: 11402
    altitude_offset_m: 75
    start_time_s: -692.4
    waypoints: [[46.0753, 9.3119], [49.6372, 14.7478]]
  - id: 2179
    speed_mps: 240.1
    altitude_m: 9184
    altitude_offset_m: 137
    start_time_s: 1684.8
    waypoints: [[50.7523, 13.5084], [46.0084, 9.1701]]
  - id: 2180
    speed_mps: 251.4
    altitude_m: 8401
    altitude_offset_m: 82
    start_time_s: 1628.7
    waypoints: [[44.4859, 20.7944], [47.4072, 14.0964]]
  - id: 2181
    speed_mps: 230.0
    altitude_m: 7347
    altitude_offset_m: -39
    start_time_s: 2586.4
    waypoints: [[49.3673, 19.9757], [47.1217, 15.6226]]
  - id: 2182
    speed_mps: 207.5
    altitude_m: 11635
    altitude_offset_m: 106
    start_time_s: 150.2
    waypoints: [[49.4269, 6.6565], [48.4487, 13.6861]]
  - id: 2183
    speed_mps: 221.7
    altitude_m: 9942
    altitude_offset_m: 7
    start_time_s: 1920.2
    waypoints: [[46.9227, 21.2476], [47.9668, 14.0484]]
  - id: 2184
    speed_mps: 202.7
    altitude_m: 8674
    altitude_offset_m: -113
    start_time_s: -404.6
    waypoints: [[46.0011, 14.3962], [49.9012, 10.4005]]
  - id: 2185
    speed_mps: 222.3
    altitude_m: 9409
    altitude_offset_m: -87
    start_time_s: 477.7
    waypoints: [[44.6326, 15.9916], [47.4152, 12.3125]]
  - id: 2186
    speed_mps: 200.1
    altitude_m: 7046
    altitude_offset_m: -31
    start_time_s: 3056.7
    waypoints: [[47.3531, 17.8198], [49.7473, 22.6792]]
  - id: 2187
    speed_mps: 220.5
    altitude_m: 11188
    altitude_offset_m: 34
    start_time_s: 2557.5
    waypoints: [[47.3467, 6.1950], [46.8620, 12.9615]]
  - id: 2188
    speed_mps: 238.1
    altitude_m: 8989
    altitude_offset_m: -40
    start_time_s: 2751.0
    waypoints: [[46.8999, 17.1259], [48.2256, 15.6153], [49.4427, 17.3577], [51.1150, 17.3720]]
  - id: 2189
    speed_mps: 258.6
    altitude_m: 6240
    altitude_offset_m: 64
    start_time_s: 1443.5
    waypoints: [[48.6074, 6.8889], [48.3801, 7.9593], [47.7179, 8.4695], [47.3327, 9.4136], [47.8296, 10.2363], [48.5052, 9.7662]]
  - id: 2190
    speed_mps: 231.5
    altitude_m: 9813
    altitude_offset_m: -130
    start_time_s: 65.5
    waypoints: [[48.9159, 12.8816], [46.2479, 10.3356]]
  - id: 2191
    speed_mps: 222.0
    altitude_m: 11987
    altitude_offset_m: -35
    start_time_s: 2896.6
    waypoints: [[45.2210, 11.1312], [49.2845, 11.3597]]
  - id: 2192
    speed_mps: 256.0
    altitude_m: 8000
    altitude_offset_m: 100
    start_time_s: 756.5
    waypoints: [[45.0575, 13.6380], [47.5744, 8.4936]]
  - id: 2193
    speed_mps: 234.4
    altitude_m: 10395
    altitude_offset_m: 107
    start_time_s: 2351.7
    waypoints: [[45.4027, 16.2464], [48.9240, 22.1437]]
  - id: 2194
    speed_mps: 234.6
    altitude_m: 9895
    altitude_offset_m: 127
    start_time_s: 1603.0
    waypoints: [[47.7116, 13.3370], [44.8718, 16.9896]]
  - id: 2195
    speed_mps: 253.2
    altitude_m: 10673
    altitude_offset_m: 21
    start_time_s: 1677.0
    waypoints: [[44.7816, 14.0194], [49.1842, 13.0364]]
  - id: 2196
    speed_mps: 221.6
    altitude_m: 7284
    altitude_offset_m: 129
    start_time_s: -466.7
    waypoints: [[46.5214, 6.1248], [47.2412, 12.0180]]
  - id: 2197
    speed_mps: 245.4
    altitude_m: 11304
    altitude_offset_m: 50
    start_time_s: 2919.7
    waypoints: [[48.2217, 12.7946], [48.2046, 11.2520], [47.6311, 9.9789], [48.2392, 8.7416], [49.2666, 8.7980], [49.6294, 7.3184]]
  - id: 2198
    speed_mps: 223.2
    altitude_m: 11815
    altitude_offset_m: 54
    start_time_s: 3156.0
    waypoints: [[47.2843, 14.0273], [50.1686, 19.1400]]
  - id: 2199
    speed_mps: 231.4
    altitude_m: 8862
    altitude_offset_m: -92
    start_time_s: 1480.3
    waypoints: [[51.2589, 15.6281], [46.6122, 18.2192]]
  - id: 2200
    speed_mps: 207.6
    altitude_m: 11665
    altitude_offset_m: -30
    start_time_s: 142.5
    waypoints: [[46.1960, 8.3203], [46.8002, 12.8581]]
  - id: 2201
    speed_mps: 203.0
    altitude_m: 10399
    altitude_offset_m: 80
    start_time_s: 2623.1
    waypoints: [[47.3803, 6.9121], [46.9514, 8.1018], [46.0374, 8.0252], [45.8398, 6.7397], [44.9763, 7.1731]]
  - id: 2202
    speed_mps: 220.9
    altitude_m: 7222
    altitude_offset_m: 89
    start_time_s: 1196.8
    waypoints: [[47.3619, 12.1435], [47.0452, 13.5563], [46.1137, 14.1274], [45.2204, 13.4507], [44.2271, 13.7142], [44.0993, 15.1119]]
  - id: 2203
    speed_mps: 206.4
    altitude_m: 11265
    altitude_offset_m: 20
    start_time_s: -562.7
    waypoints: [[47.0610, 15.8303], [47.7570, 15.7916], [47.7929, 16.8266], [47.1836, 17.3259], [46.9357, 16.3705], [46.3016, 16.7902]]
  - id: 2204
    speed_mps: 207.5
    altitude_m: 6507
    altitude_offset_m: -81
    start_time_s: -180.4
    waypoints: [[47.7314, 15.9803], [48.4531, 10.7380]]
  - id: 2205
    speed_mps: 255.0
    altitude_m: 9588
    altitude_offset_m: 44
    start_time_s: 3003.9
    waypoints: [[50.0030, 9.8155], [44.5815, 7.9109]]
  - id: 2206
    speed_mps: 204.7
    altitude_m: 11379
    altitude_offset_m: -46
    start_time_s: 1708.7
    waypoints: [[49.5257, 19.4396], [46.4375, 21.5245]]
  - id: 2207
    speed_mps: 233.4
    altitude_m: 7981
    altitude_offset_m: -69
    start_time_s: 2118.3
    waypoints: [[46.2105, 12.4565], [45.2496, 16.8595]]
  - id: 2208
    speed_mps: 259.5
    altitude_m: 11848
    altitude_offset_m: 13
    start_time_s: 2154.0
    waypoints: [[48.0568, 9.5616], [44.3869, 10.3911]]
  - id: 2209
    speed_mps: 208.1
    altitude_m: 9088
    altitude_offset_m: 84
    start_time_s: -357.2
    waypoints: [[44.7593, 12.0346], [47.7706, 7.5994]]
  - id: 2210
    speed_mps: 254.2
    altitude_m: 7644
    altitude_offset_m: -67
    start_time_s: 1079.5
    waypoints: [[46.6375, 11.1366], [49.3271, 7.3082]]
  - id: 2211
    speed_mps: 249.6
    altitude_m: 9192
    altitude_offset_m: -141
    start_time_s: -718.9
    waypoints: [[45.4032, 13.6075], [48.6333, 14.9337]]
  - id: 2212
    speed_mps: 253.0
    altitude_m: 7221
    altitude_offset_m: 133
    start_time_s: -353.1
    waypoints: [[49.4808, 12.3481], [45.9972, 10.3547]]
  - id: 2213
    speed_mps: 241.3
    altitude_m: 9161
    altitude_offset_m: 148
    start_time_s: 2707.2
    waypoints: [[46.3692, 18.7935], [48.6048, 15.1061]]
  - id: 2214
    speed_mps: 202.1
    altitude_m: 8570
    altitude_offset_m: 21
    start_time_s: 142.8
    waypoints: [[46.7889, 11.3114], [49.4110, 9.2797]]
  - id: 2215
    speed_mps: 251.1
    altitude_m: 6048
    altitude_offset_m: -24
    start_time_s: 820.2
    waypoints: [[47.9516, 9.2906], [44.7888, 11.7703]]
  - id: 2216
    speed_mps: 217.2
    altitude_m: 11139
    altitude_offset_m: -106
    start_time_s: 2268.6
    waypoints: [[46.4082, 11.5234], [47.0038, 10.0611], [46.8542, 8.3673], [45.6909, 8.4882], [44.7245, 9.4150]]
  - id: 2217
    speed_mps: 233.0
    altitude_m: 9457
    altitude_offset_m: 78
    start_time_s: 2161.8
    waypoints: [[45.5241, 15.3365], [47.6099, 21.8964]]
  - id: 2218
    speed_mps: 226.8
    altitude_m: 11308
    altitude_offset_m: -133
    start_time_s: 1269.1
    waypoints: [[48.1994, 14.4696], [46.2575, 9.9762]]
  - id: 2219
    speed_mps: 228.4
    altitude_m: 10456
    altitude_offset_m: -63
    start_time_s: 1698.7
    waypoints: [[47.8159, 10.8708], [44.8309, 13.2672]]
  - id: 2220
    speed_mps: 236.2
    altitude_m: 7750
    altitude_offset_m: -9
    start_time_s: 500.8
    waypoints: [[45.6234, 11.6437], [48.3470, 6.1843]]
  - id: 2221
    speed_mps: 258.4
    altitude_m: 6394
    altitude_offset_m: -79
    start_time_s: 1693.5
    waypoints: [[44.9711, 17.0961], [48.6459, 19.8366]]
  - id: 2222
    speed_mps: 250.7
    altitude_m: 8712
    altitude_offset_m: -90
    start_time_s: 2863.9
    waypoints: [[44.3670, 14.9264], [49.4514, 10.6465]]
  - id: 2223
    speed_mps: 239.7
    altitude_m: 8182
    altitude_offset_m: -71
    start_time_s: -229.0
    waypoints: [[47.5454, 10.8473], [49.4689, 6.0148]]
  - id: 2224
    speed_mps: 237.9
    altitude_m: 11156
    altitude_offset_m: 123
    start_time_s: 2378.5
    waypoints: [[46.8624, 22.3613], [45.5076, 16.3298]]
  - id: 2225
    speed_mps: 258.6
    altitude_m: 11474
    altitude_offset_m: -55
    start_time_s: 3217.6
    waypoints: [[49.6929, 10.9010], [44.6932, 10.1715]]
  - id: 2226
    speed_mps: 259.8
    altitude_m: 7192
    altitude_offset_m: -102
    start_time_s: 1775.2
    waypoints: [[47.5215, 17.2079], [48.2046, 11.2630]]
  - id: 2227
    speed_mps: 202.7
    altitude_m: 11188
    altitude_offset_m: -25
    start_time_s: 2813.6
    waypoints: [[47.5428, 7.9423], [47.2235, 8.8601], [47.7862, 9.4732], [48.1785, 8.6095], [47.7214, 7.8205]]
  - id: 2228
    speed_mps: 210.8
    altitude_m: 9550
    altitude_offset_m: -129
    start_time_s: -243.6
    waypoints: [[50.1322, 19.4281], [46.5885, 21.4991]]
  - id: 2229
    speed_mps: 228.5
    altitude_m: 10025
    altitude_offset_m: 17
    start_time_s: 1272.5
    waypoints: [[48.1326, 15.4330], [44.3238, 15.7329]]
  - id: 2230
    speed_mps: 211.1
    altitude_m: 8744
    altitude_offset_m: 43
    start_time_s: 618.1
    waypoints: [[46.8345, 19.9148], [46.7781, 14.3593]]
  - id: 2231
    speed_mps: 207.5
    altitude_m: 8847
    altitude_offset_m: 67
    start_time_s: 927.1
    waypoints: [[45.0208, 13.6154], [46.8454, 9.4218]]
  - id: 2232
    speed_mps: 234.7
    altitude_m: 11318
    altitude_offset_m: -106
    start_time_s: -787.4
    waypoints: [[45.5762, 15.9685], [48.8665, 21.3086]]
  - id: 2233
    speed_mps: 253.7
    altitude_m: 11144
    altitude_offset_m: 148
    start_time_s: -549.3
    waypoints: [[49.0732, 10.8421], [47.3799, 10.0922], [46.4246, 7.9190], [44.6655, 7.7046]]
  - id: 2234
    speed_mps: 218.0
    altitude_m: 9901
    altitude_offset_m: 98
    start_time_s: 421.7
    waypoints: [[45.6596, 13.5747], [46.7257, 9.6421]]
  - id: 2235
    speed_mps: 250.1
    altitude_m: 9954
    altitude_offset_m: 102
    start_time_s: 335.5
    waypoints: [[46.5212, 12.4167], [49.3713, 7.8811]]
  - id: 2236
    speed_mps: 202.7
    altitude_m: 7331
    altitude_offset_m: 15
    start_time_s: 1214.0
    waypoints: [[48.5971, 16.4358], [49.3545, 21.3505]]
  - id: 2237
    speed_mps: 237.0
    altitude_m: 11660
    altitude_offset_m: 119
    start_time_s: -384.1
    waypoints: [[51.2203, 10.8357], [49.8852, 11.2888], [50.1412, 13.3765], [49.4519, 15.2031], [48.0889, 15.0732]]
  - id: 2238
    speed_mps: 229.5
    altitude_m: 7633
    altitude_offset_m: 114
    start_time_s: 1451.8
    waypoints: [[48.2534, 10.3395], [45.4140, 6.9308]]
  - id: 2239
    speed_mps: 208.7
    altitude_m: 11063
    altitude_offset_m: -8
    start_time_s: -728.9
    waypoints: [[47.6415, 18.8794], [45.4467, 14.5898]]
  - id: 2240
    speed_mps: 225.3
    altitude_m: 6907
    altitude_offset_m: 51
    start_time_s: -357.9
    waypoints: [[49.3403, 11.1742], [46.4497, 13.2640]]
  - id: 2241
    speed_mps: 230.5
    altitude_m: 7633
    altitude_offset_m: -81
    start_time_s: 3235.3
    waypoints: [[46.7161, 17.9971], [48.9853, 22.9957]]
  - id: 2242
    speed_mps: 204.8
    altitude_m: 8320
    altitude_offset_m: 4
    start_time_s: -730.5
    waypoints: [[46.8819, 10.4052], [44.6440, 16.3387]]
  - id: 2243
    speed_mps: 200.8
    altitude_m: 10662
    altitude_offset_m: -83
    start_time_s: 2639.8
    waypoints: [[48.7345, 13.8635], [48.6769, 18.7378]]
  - id: 2244
    speed_mps: 229.4
    altitude_m: 10218
    altitude_offset_m: 45
    start_time_s: 3001.9
    waypoints: [[48.9500, 20.1443], [44.2021, 20.7866]]
  - id: 2245
    speed_mps: 218.5
    altitude_m: 9341
    altitude_offset_m: -70
    start_time_s: -87.2
    waypoints: [[46.6110, 22.3113], [49.0420, 17.7609]]
  - id: 2246
    speed_mps: 203.1
    altitude_m: 7209
    altitude_offset_m: -58
    start_time_s: -241.8
    waypoints: [[46.5793, 17.1831], [50.5675, 16.8036]]
  - id: 2247
    speed_mps: 225.3
    altitude_m: 6194
    altitude_offset_m: 65
    start_time_s: 2147.1
    waypoints: [[49.1094, 14.5453], [48.4010, 12.6723], [47.0126, 12.2049], [46.1708, 13.8755]]
  - id: 2248
    speed_mps: 254.5
    altitude_m: 7725
    altitude_offset_m: -54
    start_time_s: 2448.8
    waypoints: [[44.9803, 10.5028], [50.2781, 8.0069]]
  - id: 2249
    speed_mps: 225.7
    altitude_m: 9313
    altitude_offset_m: 122
    start_time_s: 1261.7
    waypoints: [[48.6097, 14.8085], [48.3004, 19.8207]]
  - id: 2250
    speed_mps: 249.7
    altitude_m: 8743
    altitude_offset_m: 101
    start_time_s: 2789.3
    waypoints: [[45.9631, 17.0069], [50.4184, 13.9844]]
  - id: 2251
    speed_mps: 246.1
    altitude_m: 9553
    altitude_offset_m: 143
    start_time_s: 3156.9
    waypoints: [[49.4118, 22.8008], [47.1944, 15.5000]]
  - id: 2252
    speed_mps: 217.0
    altitude_m: 8706
    altitude_offset_m: -69
    start_time_s: 2987.0
    waypoints: [[46.6819, 15.2022], [48.6269, 9.5996]]
  - id: 2253
    speed_mps: 205.1
    altitude_m: 7386
    altitude_offset_m: -26
    start_time_s: 261.0
    waypoints: [[46.2323, 15.9637], [46.8397, 16.8021], [47.6575, 17.0684], [48.2640, 16.2056], [48.9721, 16.8824]]
  - id: 2254
    speed_mps: 213.5
    altitude_m: 8389
    altitude_offset_m: 92
    start_time_s: 3272.5
    waypoints: [[47.1684, 9.4751], [49.2629, 12.9228]]
  - id: 2255
    speed_mps: 212.6
    altitude_m: 9481
    altitude_offset_m: 145
    start_time_s: 1880.9
    waypoints: [[47.8063, 13.0914], [44.0291, 11.1192]]
  - id: 2256
    speed_mps: 234.1
    altitude_m: 7029
    altitude_offset_m: 49
    start_time_s: 1946.9
    waypoints: [[45.3567, 17.6089], [48.3903, 18.8654]]
  - id: 2257
    speed_mps: 224.4
    altitude_m: 6574
    altitude_offset_m: -86
    start_time_s: 629.5
    waypoints: [[49.4180, 9.1084], [45.1645, 12.8385]]
  - id: 2258
    speed_mps: 215.3
    altitude_m: 9999
    altitude_offset_m: -134
    start_time_s: -443.0
    waypoints: [[47.0388, 9.6981], [44.6554, 12.6492]]
  - id: 2259
    speed_mps: 239.6
    altitude_m: 6474
    altitude_offset_m: -64
    start_time_s: 1093.9
    waypoints: [[47.1203, 7.1888], [45.8220, 13.3492]]
  - id: 2260
    speed_mps: 208.6
    altitude_m: 6156
    altitude_offset_m: -18
    start_time_s: 1606.6
    waypoints: [[49.5492, 9.0431], [48.7872, 9.3068], [48.7150, 8.1270], [48.0055, 7.6349], [48.0438, 6.4682], [48.8236, 6.5373]]
  - id: 2261
    speed_mps: 249.6
    altitude_m: 7928
    altitude_offset_m: 98
    start_time_s: 1067.8
    waypoints: [[43.6723, 17.2748], [49.2866, 17.8970]]
  - id: 2262
    speed_mps: 226.2
    altitude_m: 9318
    altitude_offset_m: -145
    start_time_s: 2674.5
    waypoints: [[46.8037, 10.1470], [46.8671, 11.7403], [45.8743, 12.3986], [45.6809, 13.9392]]
  - id: 2263
    speed_mps: 251.3
    altitude_m: 11943
    altitude_offset_m: 41
    start_time_s: 2476.6
    waypoints: [[50.9494, 18.0655], [45.2398, 17.3580]]
  - id: 2264
    speed_mps: 205.8
    altitude_m: 7426
    altitude_offset_m: 89
    start_time_s: 2388.1
    waypoints: [[50.1093, 16.0963], [47.1787, 14.9360]]
  - id: 2265
    speed_mps: 231.4
    altitude_m: 8482
    altitude_offset_m: -82
    start_time_s: -323.7
    waypoints: [[47.1300, 16.8512], [50.6206, 17.6658]]
  - id: 2266
    speed_mps: 255.0
    altitude_m: 9897
    altitude_offset_m: -47
    start_time_s: -766.2
    waypoints: [[46.6838, 16.1934], [45.1138, 23.5830]]
  - id: 2267
    speed_mps: 241.2
    altitude_m: 9168
    altitude_offset_m: 113
    start_time_s: -500.8
    waypoints: [[46.2620, 10.5517], [46.1913, 11.5015], [46.7840, 11.9260], [47.2332, 11.2152], [47.1211, 10.2571], [47.3515, 9.3449]]
  - id: 2268
    speed_mps: 216.3
    altitude_m: 11488
    altitude_offset_m: -65
    start_time_s: 1408.4
    waypoints: [[46.4274, 16.9866], [45.2225, 12.1795]]
  - id: 2269
    speed_mps: 206.3
    altitude_m: 11511
    altitude_offset_m: 73
    start_time_s: 126.4
    waypoints: [[47.3181, 10.9914], [46.2212, 15.4359]]
  - id: 2270
    speed_mps: 214.1
    altitude_m: 8817
    altitude_offset_m: 50
    start_time_s: -660.9
    waypoints: [[45.1283, 10.6757], [49.0315, 15.1533]]
  - id: 2271
    speed_mps: 250.7
    altitude_m: 8757
    altitude_offset_m: -98
    start_time_s: 3240.5
    waypoints: [[48.5385, 17.9607], [44.4240, 17.3163]]
  - id: 2272
    speed_mps: 239.2
    altitude_m: 6415
    altitude_offset_m: -28
    start_time_s: 1498.9
    waypoints: [[46.4227, 16.3405], [49.5928, 20.3135]]
  - id: 2273
    speed_mps: 235.8
    altitude_m: 11569
    altitude_offset_m: 52
    start_time_s: 2124.4
    waypoints: [[46.2493, 21.9761], [45.6486, 17.3189]]
  - id: 2274
    speed_mps: 220.7
    altitude_m: 8002
    altitude_offset_m: 80
    start_time_s: 2999.1
    waypoints: [[47.7612, 13.5418], [47.3128, 12.2431], [47.4206, 10.7979], [48.3741, 10.4305], [48.5654, 11.8876]]
  - id: 2275
    speed_mps: 240.5
    altitude_m: 8483
    altitude_offset_m: 26
    start_time_s: 1471.1
    waypoints: [[46.5187, 15.9508], [47.6892, 11.3051]]
  - id: 2276
    speed_mps: 238.3
    altitude_m: 11332
    altitude_offset_m: 119
    start_time_s: 2770.4
    waypoints: [[47.3588, 17.9721], [50.6708, 23.2595]]
  - id: 2277
    speed_mps: 242.2
    altitude_m: 7371
    altitude_offset_m: -84
    start_time_s: -286.6
    waypoints: [[45.4309, 17.1197], [46.2746, 21.8694]]
  - id: 2278
    speed_mps: 238.7
    altitude_m: 11496
    altitude_offset_m: -76
    start_time_s: 1795.3
    waypoints: [[49.2141, 13.3494], [48.5891, 7.5005]]
  - id: 2279
    speed_mps: 258.0
    altitude_m: 8232
    altitude_offset_m: 120
    start_time_s: 1729.2
    waypoints: [[48.1160, 16.5664], [47.2083, 9.5627]]
  - id: 2280
    speed_mps: 212.7
    altitude_m: 7260
    altitude_offset_m: 103
    start_time_s: -256.4
    waypoints: [[49.3170, 19.2087], [46.6251, 19.4850]]
  - id: 2281
    speed_mps: 259.6
    altitude_m: 7762
    altitude_offset_m: 40
    start_time_s: 2447.1
    waypoints: [[47.0678, 16.2609], [50.9889, 15.8251]]
  - id: 2282
    speed_mps: 230.9
    altitude_m: 9096
    altitude_offset_m: -145
    start_time_s: 1417.2
    waypoints: [[45.0095, 15.0237], [48.3126, 19.1485]]
  - id: 2283
    speed_mps: 236.7
    altitude_m: 10663
    altitude_offset_m: 80
    start_time_s: 828.6
    waypoints: [[46.1027, 15.0623], [47.3276, 19.1371]]
  - id: 2284
    speed_mps: 203.2
    altitude_m: 7829
    altitude_offset_m: -27
    start_time_s: 1682.6
    waypoints: [[46.1984, 15.5312], [47.9784, 10.2045]]
  - id: 2285
    speed_mps: 245.1
    altitude_m: 10518
    altitude_offset_m: -72
    start_time_s: 3243.5
    waypoints: [[49.2265, 6.7339], [47.0369, 10.0847]]
  - id: 2286
    speed_mps: 237.9
    altitude_m: 10401
    altitude_offset_m: 146
    start_time_s: -874.0
    waypoints: [[44.8335, 17.9658], [49.0045, 13.3082]]
  - id: 2287
    speed_mps: 236.2
    altitude_m: 9621
    altitude_offset_m: 78
    start_time_s: -441.1
    waypoints: [[46.0635, 18.2501], [47.3901, 19.0724], [48.7834, 18.5196], [49.7620, 16.8974]]
  - id: 2288
    speed_mps: 220.4
    altitude_m: 9762
    altitude_offset_m: 19
    start_time_s: 2049.9
    waypoints: [[46.5835, 18.7345], [47.2616, 18.4574], [47.5313, 19.4181], [48.2352, 19.4004], [48.8181, 19.9963]]
  - id: 2289
    speed_mps: 227.3
    altitude_m: 8991
    altitude_offset_m: 40
    start_time_s: 567.1
    waypoints: [[49.0923, 17.1029], [46.4737, 14.6394]]
  - id: 2290
    speed_mps: 245.1
    altitude_m: 8380
    altitude_offset_m: -32
    start_time_s: 2269.7
    waypoints: [[47.2578, 13.7353], [48.1834, 8.9743]]
  - id: 2291
    speed_mps: 227.9
    altitude_m: 9665
    altitude_offset_m: 116
    start_time_s: -595.1
    waypoints: [[45.9708, 10.4654], [46.6623, 10.0916], [46.9119, 11.1060], [46.6761, 12.1276], [46.0479, 12.6889]]
  - id: 2292
    speed_mps: 246.4
    altitude_m: 11397
    altitude_offset_m: 93
    start_time_s: 1990.8
    waypoints: [[44.9231, 13.2559], [47.7577, 10.3196]]
  - id: 2293
    speed_mps: 204.0
    altitude_m: 8072
    altitude_offset_m: -111
    start_time_s: 2150.0
    waypoints: [[44.5072, 13.3444], [49.0183, 12.9108]]
  - id: 2294
    speed_mps: 219.6
    altitude_m: 7783
    altitude_offset_m: -69
    start_time_s: 2347.5
    waypoints: [[45.2742, 18.8266], [49.3130, 14.5009]]
  - id: 2295
    speed_mps: 217.4
    altitude_m: 9645
    altitude_offset_m: -69
    start_time_s: 1296.4
    waypoints: [[46.8037, 17.5854], [50.0602, 21.4983]]
  - id: 2296
    speed_mps: 237.4
    altitude_m: 11923
    altitude_offset_m: 112
    start_time_s: -277.4
    waypoints: [[46.3365, 8.5167], [47.7507, 13.5368]]
  - id: 2297
    speed_mps: 256.7
    altitude_m: 10976
    altitude_offset_m: 35
    start_time_s: 2283.7
    waypoints: [[48.0600, 14.1029], [49.3762, 8.0256]]
  - id: 2298
    speed_mps: 254.1
    altitude_m: 8704
    altitude_offset_m: 15
    start_time_s: 1598.5
    waypoints: [[44.8922, 18.4456], [49.7889, 17.1493]]
  - id: 2299
    speed_mps: 231.6
    altitude_m: 8963
    altitude_offset_m: 145
    start_time_s: -625.2
    waypoints: [[49.3795, 11.9959], [45.8834, 17.3774]]
  - id: 2300
    speed_mps: 219.3
    altitude_m: 9401
    altitude_offset_m: 53
    start_time_s: 1638.7
    waypoints: [[45.6822, 11.7222], [48.2966, 14.0375]]
  - id: 2301
    speed_mps: 201.7
    altitude_m: 11315
    altitude_offset_m: -37
    start_time_s: 1725.0
    waypoints: [[46.9044, 13.6006], [49.6776, 12.7722]]
  - id: 2302
    speed_mps: 236.5
    altitude_m: 7022
    altitude_offset_m: -101
    start_time_s: 651.2
    waypoints: [[46.6132, 13.4162], [47.7931, 13.3707], [48.6242, 12.1131], [47.8395, 10.7895]]
  - id: 2303
    speed_mps: 227.3
    altitude_m: 11936
    altitude_offset_m: -135
    start_time_s: -669.3
    waypoints: [[48.1040, 16.3971], [46.4440, 12.4285]]
  - id: 2304
    speed_mps: 228.9
    altitude_m: 9853
    altitude_offset_m: -54
    start_time_s: 559.0
    waypoints: [[46.6981, 18.8747], [46.1906, 17.1211], [44.9101, 17.5197], [44.2219, 19.0853], [43.1275, 18.0883]]
  - id: 2305
    speed_mps: 227.6
    altitude_m: 10510
    altitude_offset_m: -8
    start_time_s: 677.3
    waypoints: [[49.3011, 8.3233], [47.4856, 13.2684]]
  - id: 2306
    speed_mps: 216.3
    altitude_m: 9534
    altitude_offset_m: -7
    start_time_s: 57.8
    waypoints: [[48.0428, 23.4806], [45.5973, 17.1058]]
  - id: 2307
    speed_mps: 226.3
    altitude_m: 6161
    altitude_offset_m: 149
    start_time_s: -515.5
    waypoints: [[46.6180, 15.4475], [48.6171, 22.4227]]
  - id: 2308
    speed_mps: 202.2
    altitude_m: 6079
    altitude_offset_m: -79
    start_time_s: 1408.1
    waypoints: [[47.6482, 15.6403], [45.0662, 15.2500]]
  - id: 2309
    speed_mps: 209.1
    altitude_m: 9274
    altitude_offset_m: -1
    start_time_s: 1679.0
    waypoints: [[45.8470, 15.9088], [49.2599, 13.7312]]
  - id: 2310
    speed_mps: 204.1
    altitude_m: 9831
    altitude_offset_m: 138
    start_time_s: 642.8
    waypoints: [[50.6956, 19.6297], [46.7146, 17.7260]]
  - id: 2311
    speed_mps: 236.0
    altitude_m: 8249
    altitude_offset_m: 87
    start_time_s: -585.2
    waypoints: [[45.7263, 19.1983], [50.1928, 20.4826]]
  - id: 2312
    speed_mps: 205.9
    altitude_m: 6999
    altitude_offset_m: 38
    start_time_s: 2058.1
    waypoints: [[48.3408, 5.8301], [47.1014, 12.7019]]
