# A national network: 60 radars on a 10 x 6 grid of sites about 150 km apart
# (each moved by up to 10 km), 750 flights over 1800 s at 6-12 km and
# 200-260 m/s, 162 of them with 2-4 turns. Generated, not edited by hand:
#   python3 scenarios/make-national.py --columns 10 --rows 6 --flights 750 --out scenarios/national-60.yaml
name: national-60
duration_s: 1800
seed: 24
radars:
  - id: 1
    name: r1-c1
    lat_deg: 44.06112
    lon_deg: 6.05309
    height_m: 235.5
    sigma_range_m: 80.0
    sigma_elevation_rad: 0.00397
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
    sigma_elevation_rad: 0.00580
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
    sigma_elevation_rad: 0.00677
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
    sigma_elevation_rad: 0.00723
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
    sigma_elevation_rad: 0.00429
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
    sigma_elevation_rad: 0.00771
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
    sigma_elevation_rad: 0.00607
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
    sigma_elevation_rad: 0.00450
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
    sigma_elevation_rad: 0.00311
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
    sigma_elevation_rad: 0.00852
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
    sigma_elevation_rad: 0.00474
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
    sigma_elevation_rad: 0.00846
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
    sigma_elevation_rad: 0.00571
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
    sigma_elevation_rad: 0.00631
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
    sigma_elevation_rad: 0.00766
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
    sigma_elevation_rad: 0.00317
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
    sigma_elevation_rad: 0.00648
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
    sigma_elevation_rad: 0.00590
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
    sigma_elevation_rad: 0.00644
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
    sigma_elevation_rad: 0.00568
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
    sigma_elevation_rad: 0.00652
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
    sigma_elevation_rad: 0.00667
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
    sigma_elevation_rad: 0.00753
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
    sigma_elevation_rad: 0.00851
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
    sigma_elevation_rad: 0.00584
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
    sigma_elevation_rad: 0.00806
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
    sigma_elevation_rad: 0.00660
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
    sigma_elevation_rad: 0.00445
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
    sigma_elevation_rad: 0.00629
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
    sigma_elevation_rad: 0.00389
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
    sigma_elevation_rad: 0.00712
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
    sigma_elevation_rad: 0.00680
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
    sigma_elevation_rad: 0.00534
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
    sigma_elevation_rad: 0.00391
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
    sigma_elevation_rad: 0.00804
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
    sigma_elevation_rad: 0.00573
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
    sigma_elevation_rad: 0.00778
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
    sigma_elevation_rad: 0.00738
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
    sigma_elevation_rad: 0.00734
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
    sigma_elevation_rad: 0.00710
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
    sigma_elevation_rad: 0.00502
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
    sigma_elevation_rad: 0.00639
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
    sigma_elevation_rad: 0.00576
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
    sigma_elevation_rad: 0.00395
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
    sigma_elevation_rad: 0.00445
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
    sigma_elevation_rad: 0.00842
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
    sigma_elevation_rad: 0.00612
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
    sigma_elevation_rad: 0.00385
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
    sigma_elevation_rad: 0.00792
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
    sigma_elevation_rad: 0.00589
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
    sigma_elevation_rad: 0.00799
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
    sigma_elevation_rad: 0.00350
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
    sigma_elevation_rad: 0.00719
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
    sigma_elevation_rad: 0.00606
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
    sigma_elevation_rad: 0.00446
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
    sigma_elevation_rad: 0.00479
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
    sigma_elevation_rad: 0.00549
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
    sigma_elevation_rad: 0.00841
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
    sigma_elevation_rad: 0.00342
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
    sigma_elevation_rad: 0.00562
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
    start_time_s: 927.4
    waypoints: [[45.1328, 16.6409], [48.2644, 13.4782]]
  - id: 1002
    speed_mps: 257.0
    altitude_m: 8284
    start_time_s: 984.3
    waypoints: [[46.9830, 9.2464], [49.8577, 16.3468]]
  - id: 1003
    speed_mps: 254.7
    altitude_m: 7987
    start_time_s: 216.1
    waypoints: [[45.4138, 13.5609], [48.2498, 9.5116]]
  - id: 1004
    speed_mps: 258.0
    altitude_m: 8612
    start_time_s: 988.3
    waypoints: [[50.2029, 12.8904], [49.6591, 13.5249], [49.1823, 12.7792], [49.3508, 11.7694], [49.8718, 11.0945], [50.2130, 12.0106]]
  - id: 1005
    speed_mps: 231.4
    altitude_m: 10837
    start_time_s: 604.0
    waypoints: [[43.7522, 11.4555], [48.7616, 10.6426]]
  - id: 1006
    speed_mps: 208.6
    altitude_m: 10047
    start_time_s: 580.3
    waypoints: [[45.8773, 15.5791], [46.6004, 20.8407]]
  - id: 1007
    speed_mps: 254.6
    altitude_m: 8098
    start_time_s: -225.7
    waypoints: [[44.0687, 13.6054], [45.0874, 13.5390], [45.1222, 12.0950], [44.3172, 11.2137], [43.9630, 9.8811], [44.8788, 9.2529]]
  - id: 1008
    speed_mps: 257.5
    altitude_m: 7468
    start_time_s: 167.4
    waypoints: [[47.3792, 5.6732], [48.1370, 11.2490]]
  - id: 1009
    speed_mps: 206.7
    altitude_m: 10168
    start_time_s: 255.3
    waypoints: [[47.4324, 15.3698], [50.4126, 11.2124]]
  - id: 1010
    speed_mps: 253.2
    altitude_m: 9683
    start_time_s: 133.4
    waypoints: [[46.8446, 14.3960], [48.1435, 12.3133], [47.6688, 9.5456], [48.8816, 7.3188]]
  - id: 1011
    speed_mps: 245.5
    altitude_m: 8172
    start_time_s: 493.2
    waypoints: [[48.5363, 9.9369], [49.0664, 17.4097]]
  - id: 1012
    speed_mps: 251.5
    altitude_m: 6029
    start_time_s: 14.7
    waypoints: [[48.3551, 14.7200], [47.4553, 19.7385]]
  - id: 1013
    speed_mps: 215.9
    altitude_m: 6721
    start_time_s: 1220.9
    waypoints: [[44.4648, 13.8949], [48.8977, 16.1496]]
  - id: 1014
    speed_mps: 258.0
    altitude_m: 7021
    start_time_s: -470.0
    waypoints: [[48.8665, 8.3076], [45.0681, 9.4913]]
  - id: 1015
    speed_mps: 205.2
    altitude_m: 8592
    start_time_s: -154.8
    waypoints: [[44.6883, 12.7903], [49.1561, 10.9359]]
  - id: 1016
    speed_mps: 244.6
    altitude_m: 10244
    start_time_s: 41.8
    waypoints: [[44.4139, 15.9283], [48.8104, 18.2298]]
  - id: 1017
    speed_mps: 252.5
    altitude_m: 11527
    start_time_s: -703.9
    waypoints: [[48.5482, 13.1350], [44.4179, 16.0104]]
  - id: 1018
    speed_mps: 206.4
    altitude_m: 8138
    start_time_s: -498.5
    waypoints: [[45.9157, 17.4775], [48.3302, 11.4626]]
  - id: 1019
    speed_mps: 258.9
    altitude_m: 8141
    start_time_s: 474.0
    waypoints: [[48.2506, 19.9851], [47.6993, 17.9196], [48.4200, 15.9707], [48.1675, 13.7656]]
  - id: 1020
    speed_mps: 258.5
    altitude_m: 8922
    start_time_s: 514.5
    waypoints: [[44.6652, 6.5582], [47.2022, 12.2501]]
  - id: 1021
    speed_mps: 229.1
    altitude_m: 7172
    start_time_s: 7.7
    waypoints: [[47.1012, 23.0345], [47.5455, 21.3190], [48.7700, 20.9833], [48.8605, 19.0978], [47.9775, 17.7756]]
  - id: 1022
    speed_mps: 255.7
    altitude_m: 10152
    start_time_s: -550.2
    waypoints: [[49.8864, 11.9338], [45.2654, 13.6757]]
  - id: 1023
    speed_mps: 211.0
    altitude_m: 11467
    start_time_s: 480.1
    waypoints: [[45.9868, 15.0160], [45.8881, 9.2702]]
  - id: 1024
    speed_mps: 252.0
    altitude_m: 10222
    start_time_s: -513.5
    waypoints: [[48.3879, 8.5064], [46.2173, 16.4832]]
  - id: 1025
    speed_mps: 216.9
    altitude_m: 11351
    start_time_s: -297.8
    waypoints: [[46.0359, 12.5544], [49.1630, 16.5950]]
  - id: 1026
    speed_mps: 207.6
    altitude_m: 11612
    start_time_s: -205.0
    waypoints: [[45.2528, 7.4016], [46.2313, 11.0150]]
  - id: 1027
    speed_mps: 230.9
    altitude_m: 6767
    start_time_s: -549.2
    waypoints: [[49.9942, 8.1405], [45.5890, 11.6947]]
  - id: 1028
    speed_mps: 207.1
    altitude_m: 11171
    start_time_s: 666.5
    waypoints: [[46.8572, 16.8829], [46.7592, 10.8662]]
  - id: 1029
    speed_mps: 237.9
    altitude_m: 10982
    start_time_s: -785.5
    waypoints: [[46.4865, 14.5448], [44.9144, 10.3132]]
  - id: 1030
    speed_mps: 233.0
    altitude_m: 10870
    start_time_s: 480.5
    waypoints: [[46.5904, 10.5558], [47.4693, 11.3763], [46.9493, 12.7051], [47.7418, 13.7031], [46.9902, 14.7681], [45.9486, 14.7935]]
  - id: 1031
    speed_mps: 244.6
    altitude_m: 10357
    start_time_s: -233.4
    waypoints: [[49.2125, 17.5079], [45.3594, 17.2949]]
  - id: 1032
    speed_mps: 250.3
    altitude_m: 11249
    start_time_s: 1379.3
    waypoints: [[46.4334, 15.0657], [47.3806, 22.2766]]
  - id: 1033
    speed_mps: 206.2
    altitude_m: 9144
    start_time_s: -119.5
    waypoints: [[45.8394, 15.8658], [49.0358, 17.7423]]
  - id: 1034
    speed_mps: 228.1
    altitude_m: 11177
    start_time_s: 731.0
    waypoints: [[46.5800, 17.5945], [49.5043, 19.0580]]
  - id: 1035
    speed_mps: 258.8
    altitude_m: 8057
    start_time_s: -310.8
    waypoints: [[49.8207, 13.4261], [46.5012, 14.4426]]
  - id: 1036
    speed_mps: 200.3
    altitude_m: 7269
    start_time_s: -517.5
    waypoints: [[47.0534, 9.3162], [48.5339, 13.9739]]
  - id: 1037
    speed_mps: 200.6
    altitude_m: 11652
    start_time_s: -687.6
    waypoints: [[46.6634, 18.2390], [47.5647, 18.1547], [47.6151, 19.4918], [47.1385, 20.6248], [47.6372, 21.7370]]
  - id: 1038
    speed_mps: 205.0
    altitude_m: 10893
    start_time_s: 773.6
    waypoints: [[45.2716, 13.9898], [46.4746, 8.3100]]
  - id: 1039
    speed_mps: 235.6
    altitude_m: 11479
    start_time_s: 556.8
    waypoints: [[48.4192, 14.4108], [47.6873, 15.4667], [46.6814, 15.6851], [46.3090, 17.0594], [47.2812, 17.4940], [48.2311, 16.9545]]
  - id: 1040
    speed_mps: 234.3
    altitude_m: 11072
    start_time_s: 1211.8
    waypoints: [[48.0838, 16.3418], [45.0328, 19.6914]]
  - id: 1041
    speed_mps: 213.3
    altitude_m: 6012
    start_time_s: 1178.6
    waypoints: [[48.4134, 10.4535], [49.5529, 6.6841]]
  - id: 1042
    speed_mps: 231.5
    altitude_m: 9612
    start_time_s: 1163.7
    waypoints: [[49.6925, 19.8778], [44.9552, 20.1482]]
  - id: 1043
    speed_mps: 253.1
    altitude_m: 11114
    start_time_s: 1039.0
    waypoints: [[44.7330, 18.7762], [45.7466, 19.0406], [45.7014, 20.5154], [46.5850, 21.2812], [46.2096, 22.6730], [45.2120, 23.0433]]
  - id: 1044
    speed_mps: 232.0
    altitude_m: 10188
    start_time_s: 319.7
    waypoints: [[48.9145, 11.3508], [48.2890, 12.5256], [49.0320, 13.5329], [49.7030, 12.3998], [49.2101, 11.0659], [50.0425, 10.2178]]
  - id: 1045
    speed_mps: 200.1
    altitude_m: 11020
    start_time_s: -654.4
    waypoints: [[48.5012, 19.6844], [46.1498, 16.4065]]
  - id: 1046
    speed_mps: 233.0
    altitude_m: 6322
    start_time_s: 1453.2
    waypoints: [[48.1514, 18.8513], [45.1573, 20.9425]]
  - id: 1047
    speed_mps: 251.1
    altitude_m: 8571
    start_time_s: 1463.1
    waypoints: [[48.9272, 12.2195], [47.4520, 11.5418], [47.1912, 9.2984], [45.7104, 8.6697]]
  - id: 1048
    speed_mps: 212.4
    altitude_m: 10082
    start_time_s: 171.9
    waypoints: [[45.5445, 15.8279], [48.0259, 11.6851]]
  - id: 1049
    speed_mps: 210.3
    altitude_m: 8022
    start_time_s: 1411.8
    waypoints: [[47.0116, 13.7284], [46.9668, 20.0430]]
  - id: 1050
    speed_mps: 222.4
    altitude_m: 6957
    start_time_s: -527.3
    waypoints: [[45.4739, 14.8849], [46.3000, 21.9586]]
  - id: 1051
    speed_mps: 209.4
    altitude_m: 9424
    start_time_s: -774.1
    waypoints: [[48.5221, 13.8837], [46.2488, 18.2098]]
  - id: 1052
    speed_mps: 231.9
    altitude_m: 11841
    start_time_s: 877.6
    waypoints: [[49.2008, 18.1987], [44.8304, 17.6444]]
  - id: 1053
    speed_mps: 259.9
    altitude_m: 6754
    start_time_s: -640.6
    waypoints: [[46.8352, 15.9394], [49.7962, 10.5315]]
  - id: 1054
    speed_mps: 257.7
    altitude_m: 10766
    start_time_s: 172.0
    waypoints: [[46.5144, 13.7531], [49.9402, 12.1390]]
  - id: 1055
    speed_mps: 200.9
    altitude_m: 10847
    start_time_s: -157.0
    waypoints: [[47.8745, 9.5706], [46.5384, 10.0629], [46.2935, 12.0289], [44.9223, 12.2144]]
  - id: 1056
    speed_mps: 224.0
    altitude_m: 8956
    start_time_s: -428.6
    waypoints: [[48.4644, 17.5694], [49.2932, 9.9003]]
  - id: 1057
    speed_mps: 225.6
    altitude_m: 9750
    start_time_s: -776.2
    waypoints: [[48.1424, 15.7584], [47.8500, 14.5966], [47.0289, 14.4119], [46.5023, 15.3496], [47.0536, 16.2568]]
  - id: 1058
    speed_mps: 214.9
    altitude_m: 8958
    start_time_s: 1110.0
    waypoints: [[47.4079, 19.1426], [47.0094, 14.4199]]
  - id: 1059
    speed_mps: 250.4
    altitude_m: 11020
    start_time_s: -472.5
    waypoints: [[47.9827, 15.5437], [47.5514, 17.9523], [48.2040, 20.2530], [49.5603, 21.7485]]
  - id: 1060
    speed_mps: 245.6
    altitude_m: 11739
    start_time_s: 363.7
    waypoints: [[47.5210, 15.9888], [44.2955, 19.5252]]
  - id: 1061
    speed_mps: 238.3
    altitude_m: 6822
    start_time_s: -829.6
    waypoints: [[46.7375, 12.4946], [47.4568, 6.5400]]
  - id: 1062
    speed_mps: 229.9
    altitude_m: 6911
    start_time_s: 156.3
    waypoints: [[48.4051, 16.2171], [46.4321, 11.7830]]
  - id: 1063
    speed_mps: 252.1
    altitude_m: 9269
    start_time_s: -211.5
    waypoints: [[45.7110, 9.6817], [47.1348, 9.3170], [47.9329, 11.1029], [47.3192, 13.0454], [45.8790, 13.2307]]
  - id: 1064
    speed_mps: 222.7
    altitude_m: 8103
    start_time_s: 1009.6
    waypoints: [[47.8655, 17.6999], [44.6460, 16.3876]]
  - id: 1065
    speed_mps: 259.8
    altitude_m: 8537
    start_time_s: -843.2
    waypoints: [[44.8315, 22.9776], [47.8871, 15.3818]]
  - id: 1066
    speed_mps: 254.0
    altitude_m: 7893
    start_time_s: 1209.2
    waypoints: [[49.0826, 20.8571], [47.6539, 15.2984]]
  - id: 1067
    speed_mps: 201.8
    altitude_m: 9539
    start_time_s: 376.7
    waypoints: [[45.8368, 14.5834], [48.8536, 11.8501]]
  - id: 1068
    speed_mps: 237.6
    altitude_m: 9998
    start_time_s: 109.8
    waypoints: [[48.4213, 14.7950], [47.3128, 13.7500], [46.4227, 15.1590], [45.2198, 14.4092], [44.7528, 12.6764]]
  - id: 1069
    speed_mps: 232.5
    altitude_m: 6548
    start_time_s: 817.6
    waypoints: [[48.5380, 13.9912], [45.1386, 7.8405]]
  - id: 1070
    speed_mps: 252.5
    altitude_m: 9204
    start_time_s: 1089.8
    waypoints: [[47.6816, 11.3963], [45.3569, 6.1307]]
  - id: 1071
    speed_mps: 255.6
    altitude_m: 11837
    start_time_s: 1383.9
    waypoints: [[46.5983, 17.2799], [47.2983, 16.5413], [47.0705, 15.3170], [47.3686, 14.1250], [48.2297, 14.0474], [48.1664, 15.3382]]
  - id: 1072
    speed_mps: 226.1
    altitude_m: 11436
    start_time_s: -849.8
    waypoints: [[48.8557, 11.9416], [45.7965, 15.3010]]
  - id: 1073
    speed_mps: 232.4
    altitude_m: 9423
    start_time_s: 695.3
    waypoints: [[46.7773, 22.4939], [44.7122, 17.3591]]
  - id: 1074
    speed_mps: 229.5
    altitude_m: 6526
    start_time_s: 643.0
    waypoints: [[49.6028, 10.4087], [48.5778, 10.4808], [47.7799, 11.4481], [47.5314, 12.9261], [46.5135, 12.7363]]
  - id: 1075
    speed_mps: 234.6
    altitude_m: 9107
    start_time_s: -785.1
    waypoints: [[44.9231, 8.7084], [48.0828, 14.0954]]
  - id: 1076
    speed_mps: 235.7
    altitude_m: 8592
    start_time_s: 1176.0
    waypoints: [[46.9459, 7.3266], [47.7687, 8.3072], [48.7471, 7.7040], [49.1742, 9.1775], [48.7658, 10.6636], [49.5543, 11.7414]]
  - id: 1077
    speed_mps: 224.0
    altitude_m: 11386
    start_time_s: -73.3
    waypoints: [[46.2967, 19.1569], [51.0734, 16.4667]]
  - id: 1078
    speed_mps: 254.9
    altitude_m: 10083
    start_time_s: -17.9
    waypoints: [[47.4746, 17.7666], [47.7568, 16.4244], [48.6014, 15.7795], [49.1043, 17.0005], [48.5564, 18.1753], [47.7733, 17.3746]]
  - id: 1079
    speed_mps: 259.5
    altitude_m: 9436
    start_time_s: 442.9
    waypoints: [[49.5404, 15.6842], [45.0884, 18.4518]]
  - id: 1080
    speed_mps: 231.8
    altitude_m: 8320
    start_time_s: 502.3
    waypoints: [[48.3163, 17.5716], [47.4086, 12.0360]]
  - id: 1081
    speed_mps: 202.2
    altitude_m: 8552
    start_time_s: 1336.6
    waypoints: [[44.4885, 20.3518], [47.4332, 16.2002]]
  - id: 1082
    speed_mps: 243.2
    altitude_m: 6300
    start_time_s: 413.4
    waypoints: [[45.6684, 16.8968], [48.7313, 11.7632]]
  - id: 1083
    speed_mps: 202.5
    altitude_m: 9844
    start_time_s: -597.3
    waypoints: [[45.7435, 12.7206], [46.5686, 6.7322]]
  - id: 1084
    speed_mps: 245.3
    altitude_m: 7949
    start_time_s: 406.9
    waypoints: [[48.9758, 14.6375], [43.5961, 12.9032]]
  - id: 1085
    speed_mps: 248.8
    altitude_m: 9098
    start_time_s: 261.1
    waypoints: [[47.0776, 14.7302], [46.3106, 6.8346]]
  - id: 1086
    speed_mps: 254.6
    altitude_m: 6380
    start_time_s: 887.4
    waypoints: [[45.0030, 10.5668], [49.6506, 12.5206]]
  - id: 1087
    speed_mps: 204.7
    altitude_m: 8511
    start_time_s: 1118.7
    waypoints: [[49.1637, 13.3659], [48.7052, 19.9483]]
  - id: 1088
    speed_mps: 258.7
    altitude_m: 8007
    start_time_s: -121.8
    waypoints: [[49.3543, 7.4212], [48.0958, 13.3007]]
  - id: 1089
    speed_mps: 245.8
    altitude_m: 6273
    start_time_s: -218.3
    waypoints: [[50.2842, 13.7917], [45.3495, 14.5095]]
  - id: 1090
    speed_mps: 217.2
    altitude_m: 9551
    start_time_s: 653.3
    waypoints: [[49.3754, 9.3762], [48.4311, 9.7075], [48.5902, 11.1504], [49.2796, 12.1872], [48.6500, 13.3094]]
  - id: 1091
    speed_mps: 239.5
    altitude_m: 6165
    start_time_s: -318.2
    waypoints: [[45.6922, 18.6051], [48.8311, 19.4173]]
  - id: 1092
    speed_mps: 220.2
    altitude_m: 9433
    start_time_s: -528.1
    waypoints: [[45.6820, 18.8580], [48.7688, 19.7157]]
  - id: 1093
    speed_mps: 208.2
    altitude_m: 8639
    start_time_s: 1360.6
    waypoints: [[47.6886, 14.6854], [47.9318, 7.8379]]
  - id: 1094
    speed_mps: 219.4
    altitude_m: 7870
    start_time_s: 1322.7
    waypoints: [[47.8390, 18.1516], [45.4987, 21.2633]]
  - id: 1095
    speed_mps: 238.5
    altitude_m: 8246
    start_time_s: 82.8
    waypoints: [[45.7348, 14.1137], [46.1167, 20.8068]]
  - id: 1096
    speed_mps: 257.1
    altitude_m: 9652
    start_time_s: -122.7
    waypoints: [[49.5630, 14.6507], [48.4393, 15.7517], [47.8326, 13.9684], [46.4969, 13.9851]]
  - id: 1097
    speed_mps: 238.6
    altitude_m: 7619
    start_time_s: -880.3
    waypoints: [[44.5318, 20.4309], [48.4221, 16.4828]]
  - id: 1098
    speed_mps: 236.1
    altitude_m: 11259
    start_time_s: -186.4
    waypoints: [[49.8029, 22.7112], [47.2050, 18.1490]]
  - id: 1099
    speed_mps: 238.6
    altitude_m: 6807
    start_time_s: 417.8
    waypoints: [[45.4936, 11.8384], [48.5049, 11.6999]]
  - id: 1100
    speed_mps: 258.9
    altitude_m: 9779
    start_time_s: 1246.7
    waypoints: [[46.0222, 11.0565], [47.4977, 16.2705]]
  - id: 1101
    speed_mps: 201.0
    altitude_m: 10174
    start_time_s: 565.1
    waypoints: [[46.3103, 17.6340], [48.0743, 20.5776]]
  - id: 1102
    speed_mps: 249.3
    altitude_m: 7470
    start_time_s: 1041.1
    waypoints: [[47.0894, 16.1117], [46.2727, 7.8949]]
  - id: 1103
    speed_mps: 258.1
    altitude_m: 9191
    start_time_s: -491.2
    waypoints: [[48.8542, 16.9854], [44.9894, 20.3035]]
  - id: 1104
    speed_mps: 252.3
    altitude_m: 10999
    start_time_s: 756.6
    waypoints: [[50.3412, 14.4377], [47.2138, 17.3213]]
  - id: 1105
    speed_mps: 252.1
    altitude_m: 11231
    start_time_s: 151.7
    waypoints: [[45.5533, 8.2860], [46.2347, 16.5517]]
  - id: 1106
    speed_mps: 255.2
    altitude_m: 10480
    start_time_s: 1182.8
    waypoints: [[47.0168, 11.3170], [49.5146, 5.9112]]
  - id: 1107
    speed_mps: 227.4
    altitude_m: 10844
    start_time_s: 1253.4
    waypoints: [[47.1520, 11.7777], [46.7855, 7.5958]]
  - id: 1108
    speed_mps: 248.4
    altitude_m: 8140
    start_time_s: -212.7
    waypoints: [[43.4008, 18.4508], [44.7080, 18.3273], [45.1642, 16.5921], [44.5820, 14.9356], [43.3411, 14.3508]]
  - id: 1109
    speed_mps: 246.7
    altitude_m: 6051
    start_time_s: 1301.1
    waypoints: [[47.2257, 15.8028], [47.6531, 9.9455]]
  - id: 1110
    speed_mps: 233.5
    altitude_m: 11402
    start_time_s: 385.3
    waypoints: [[47.5270, 14.4749], [46.6853, 15.7108], [45.4963, 15.7780], [44.7593, 14.4538]]
  - id: 1111
    speed_mps: 233.1
    altitude_m: 9240
    start_time_s: -237.7
    waypoints: [[50.3315, 19.4855], [45.2851, 20.0076]]
  - id: 1112
    speed_mps: 208.3
    altitude_m: 7641
    start_time_s: 470.0
    waypoints: [[44.3351, 16.1300], [47.8331, 13.5534]]
  - id: 1113
    speed_mps: 218.1
    altitude_m: 9983
    start_time_s: -736.7
    waypoints: [[44.9033, 13.8298], [48.1601, 16.5485]]
  - id: 1114
    speed_mps: 203.4
    altitude_m: 8961
    start_time_s: 1052.0
    waypoints: [[44.2387, 15.3933], [48.0792, 14.8115]]
  - id: 1115
    speed_mps: 223.0
    altitude_m: 9965
    start_time_s: 193.0
    waypoints: [[48.3996, 14.9788], [45.6455, 20.3295]]
  - id: 1116
    speed_mps: 241.2
    altitude_m: 6383
    start_time_s: 8.4
    waypoints: [[45.3005, 7.0124], [46.3386, 7.9797], [47.2276, 6.7218], [47.4638, 4.9285], [48.3115, 3.5833]]
  - id: 1117
    speed_mps: 244.8
    altitude_m: 6329
    start_time_s: -837.8
    waypoints: [[49.8500, 14.0098], [46.0931, 20.0109]]
  - id: 1118
    speed_mps: 221.2
    altitude_m: 10695
    start_time_s: 264.5
    waypoints: [[46.6311, 17.6220], [50.5613, 16.9703]]
  - id: 1119
    speed_mps: 232.3
    altitude_m: 8001
    start_time_s: -782.7
    waypoints: [[46.0702, 9.4597], [48.5052, 14.2942]]
  - id: 1120
    speed_mps: 216.3
    altitude_m: 8905
    start_time_s: 1210.3
    waypoints: [[46.5383, 16.9049], [48.7980, 14.0376]]
  - id: 1121
    speed_mps: 243.4
    altitude_m: 10624
    start_time_s: 1008.6
    waypoints: [[47.8048, 18.1192], [47.0767, 18.3546], [47.3082, 19.3971], [47.9796, 18.9171], [47.9880, 17.8037], [48.6779, 17.3794]]
  - id: 1122
    speed_mps: 230.7
    altitude_m: 6103
    start_time_s: -714.8
    waypoints: [[49.7662, 21.9572], [47.0037, 18.2270]]
  - id: 1123
    speed_mps: 215.2
    altitude_m: 11327
    start_time_s: 1451.0
    waypoints: [[44.9543, 10.6229], [48.1987, 13.4583]]
  - id: 1124
    speed_mps: 233.7
    altitude_m: 7186
    start_time_s: 894.5
    waypoints: [[46.0251, 11.7740], [49.3436, 8.6193]]
  - id: 1125
    speed_mps: 207.9
    altitude_m: 9194
    start_time_s: 259.7
    waypoints: [[46.1795, 19.3389], [50.7017, 17.4238]]
  - id: 1126
    speed_mps: 243.9
    altitude_m: 6161
    start_time_s: -188.1
    waypoints: [[44.2220, 13.8938], [47.5927, 7.6026]]
  - id: 1127
    speed_mps: 249.6
    altitude_m: 11746
    start_time_s: 255.1
    waypoints: [[48.9955, 14.7962], [47.2523, 19.4787]]
  - id: 1128
    speed_mps: 249.5
    altitude_m: 7472
    start_time_s: 1246.6
    waypoints: [[50.4532, 12.7302], [49.4152, 13.7708], [49.7954, 15.5845], [48.8426, 16.7908]]
  - id: 1129
    speed_mps: 246.7
    altitude_m: 8912
    start_time_s: 1079.2
    waypoints: [[49.2516, 15.3498], [46.8179, 20.0590]]
  - id: 1130
    speed_mps: 217.3
    altitude_m: 10581
    start_time_s: -535.2
    waypoints: [[48.1167, 10.6237], [45.4468, 9.6305]]
  - id: 1131
    speed_mps: 208.3
    altitude_m: 8698
    start_time_s: -892.9
    waypoints: [[45.3865, 12.9938], [47.1703, 7.0058]]
  - id: 1132
    speed_mps: 212.5
    altitude_m: 9999
    start_time_s: 1191.7
    waypoints: [[45.7860, 19.6652], [48.5726, 20.5918]]
  - id: 1133
    speed_mps: 225.6
    altitude_m: 6591
    start_time_s: 729.5
    waypoints: [[48.9715, 9.2291], [48.9796, 10.4469], [49.7694, 10.2565], [50.4825, 10.8200], [51.2457, 10.4431], [51.3822, 9.1829]]
  - id: 1134
    speed_mps: 214.1
    altitude_m: 7645
    start_time_s: 837.7
    waypoints: [[45.4076, 13.2248], [49.5859, 15.5970]]
  - id: 1135
    speed_mps: 237.0
    altitude_m: 7076
    start_time_s: 138.9
    waypoints: [[46.3889, 13.6692], [46.3641, 19.8173]]
  - id: 1136
    speed_mps: 218.4
    altitude_m: 10198
    start_time_s: 1420.2
    waypoints: [[47.1130, 6.5191], [47.7061, 7.6791], [47.1591, 8.8879], [48.0603, 9.4733], [48.4273, 10.8440], [49.3392, 11.4054]]
  - id: 1137
    speed_mps: 221.2
    altitude_m: 9309
    start_time_s: 206.4
    waypoints: [[45.4564, 10.9122], [45.8119, 12.1884], [44.9783, 12.8681], [44.8672, 14.2155]]
  - id: 1138
    speed_mps: 240.4
    altitude_m: 11494
    start_time_s: 1481.6
    waypoints: [[49.8784, 18.8131], [44.2936, 18.8314]]
  - id: 1139
    speed_mps: 248.8
    altitude_m: 9183
    start_time_s: -16.7
    waypoints: [[48.6513, 13.8872], [45.7704, 7.2673]]
  - id: 1140
    speed_mps: 250.9
    altitude_m: 10551
    start_time_s: 80.0
    waypoints: [[47.1184, 8.8389], [46.4197, 9.8681], [45.6702, 8.9305], [46.3515, 7.8911], [46.2984, 6.4558]]
  - id: 1141
    speed_mps: 244.9
    altitude_m: 10323
    start_time_s: 1488.3
    waypoints: [[48.4924, 11.8321], [45.1841, 17.7876]]
  - id: 1142
    speed_mps: 232.4
    altitude_m: 6292
    start_time_s: 1222.8
    waypoints: [[51.0800, 11.6798], [50.0631, 11.5880], [49.2863, 12.6060], [48.5188, 11.5875], [47.8126, 12.6879], [47.0685, 11.6596]]
  - id: 1143
    speed_mps: 257.1
    altitude_m: 6889
    start_time_s: -454.3
    waypoints: [[50.1483, 10.7470], [44.7457, 12.6707]]
  - id: 1144
    speed_mps: 253.1
    altitude_m: 8580
    start_time_s: -729.3
    waypoints: [[48.9672, 19.2554], [45.4209, 19.2097]]
  - id: 1145
    speed_mps: 240.6
    altitude_m: 7650
    start_time_s: 1116.9
    waypoints: [[46.5273, 16.8569], [46.9926, 15.4296], [48.0740, 15.3507], [48.9588, 16.2930], [50.0395, 16.3963], [50.5366, 17.9020]]
  - id: 1146
    speed_mps: 204.4
    altitude_m: 7712
    start_time_s: -390.0
    waypoints: [[50.2212, 23.1094], [47.2428, 17.6970]]
  - id: 1147
    speed_mps: 251.5
    altitude_m: 9448
    start_time_s: 909.4
    waypoints: [[50.7711, 12.7556], [46.9708, 10.8938]]
  - id: 1148
    speed_mps: 206.6
    altitude_m: 11626
    start_time_s: -333.5
    waypoints: [[47.7454, 10.4103], [49.9559, 15.1346]]
  - id: 1149
    speed_mps: 218.7
    altitude_m: 10126
    start_time_s: -234.0
    waypoints: [[48.0990, 17.4835], [44.0384, 19.3716]]
  - id: 1150
    speed_mps: 224.6
    altitude_m: 11931
    start_time_s: 470.7
    waypoints: [[46.9346, 21.3653], [49.0888, 18.3107]]
  - id: 1151
    speed_mps: 232.5
    altitude_m: 9924
    start_time_s: 1395.0
    waypoints: [[46.6954, 21.5223], [44.8259, 16.8061]]
  - id: 1152
    speed_mps: 255.1
    altitude_m: 10144
    start_time_s: -377.1
    waypoints: [[46.9714, 18.9855], [47.7264, 18.9481], [47.6561, 20.0654], [48.0014, 21.0661], [48.7513, 21.2028], [49.4300, 20.6965]]
  - id: 1153
    speed_mps: 239.0
    altitude_m: 7135
    start_time_s: 507.3
    waypoints: [[49.1992, 14.3678], [43.9886, 16.4560]]
  - id: 1154
    speed_mps: 217.7
    altitude_m: 9583
    start_time_s: 884.2
    waypoints: [[48.7243, 19.4682], [45.7929, 20.1744]]
  - id: 1155
    speed_mps: 246.4
    altitude_m: 10725
    start_time_s: 155.6
    waypoints: [[49.8015, 18.3953], [45.9140, 18.7449]]
  - id: 1156
    speed_mps: 201.8
    altitude_m: 11435
    start_time_s: -466.8
    waypoints: [[45.2392, 13.6828], [45.6961, 15.3837], [46.7695, 16.3851], [46.2300, 18.0673]]
  - id: 1157
    speed_mps: 236.2
    altitude_m: 8105
    start_time_s: -120.6
    waypoints: [[46.1018, 10.8687], [48.9700, 9.4544]]
  - id: 1158
    speed_mps: 237.1
    altitude_m: 8471
    start_time_s: 112.5
    waypoints: [[44.4542, 10.9811], [48.4406, 14.8478]]
  - id: 1159
    speed_mps: 203.5
    altitude_m: 9470
    start_time_s: 755.4
    waypoints: [[45.1669, 11.8359], [49.1281, 13.5638]]
  - id: 1160
    speed_mps: 225.9
    altitude_m: 6670
    start_time_s: -376.7
    waypoints: [[49.7675, 12.3549], [49.1936, 13.1029], [48.7977, 12.1284], [49.2161, 11.1757], [49.8481, 11.8037], [50.0620, 12.9243]]
  - id: 1161
    speed_mps: 244.8
    altitude_m: 6895
    start_time_s: 318.3
    waypoints: [[46.7489, 11.3139], [48.6812, 5.4728]]
  - id: 1162
    speed_mps: 221.1
    altitude_m: 9630
    start_time_s: 1339.6
    waypoints: [[49.0212, 6.4871], [48.5062, 10.9125]]
  - id: 1163
    speed_mps: 234.8
    altitude_m: 7113
    start_time_s: 105.4
    waypoints: [[49.5537, 9.0875], [46.1343, 14.1082]]
  - id: 1164
    speed_mps: 225.3
    altitude_m: 10201
    start_time_s: 1313.4
    waypoints: [[47.7584, 13.2285], [45.5732, 8.3626]]
  - id: 1165
    speed_mps: 217.8
    altitude_m: 9961
    start_time_s: -599.3
    waypoints: [[47.7246, 9.0439], [44.8768, 8.7875]]
  - id: 1166
    speed_mps: 224.5
    altitude_m: 11115
    start_time_s: -667.0
    waypoints: [[44.3409, 16.2568], [48.9765, 19.1509]]
  - id: 1167
    speed_mps: 257.1
    altitude_m: 6979
    start_time_s: -878.2
    waypoints: [[50.2056, 11.8098], [45.8515, 9.3371]]
  - id: 1168
    speed_mps: 247.6
    altitude_m: 8704
    start_time_s: 1345.6
    waypoints: [[49.8496, 8.1793], [49.2381, 9.9855], [50.2943, 11.2164], [49.3972, 12.7221]]
  - id: 1169
    speed_mps: 223.0
    altitude_m: 10304
    start_time_s: -677.3
    waypoints: [[49.4013, 19.2774], [48.3003, 12.5421]]
  - id: 1170
    speed_mps: 257.2
    altitude_m: 6443
    start_time_s: 1350.2
    waypoints: [[46.1028, 15.7436], [47.5911, 20.0553]]
  - id: 1171
    speed_mps: 254.3
    altitude_m: 7018
    start_time_s: 1165.5
    waypoints: [[48.2235, 6.3821], [46.2833, 12.2262]]
  - id: 1172
    speed_mps: 233.1
    altitude_m: 9929
    start_time_s: 1274.1
    waypoints: [[49.7481, 10.0508], [49.3484, 10.9913], [49.9323, 11.6665], [50.4759, 10.9067], [51.1015, 11.5000], [51.8101, 11.2215]]
  - id: 1173
    speed_mps: 223.7
    altitude_m: 7488
    start_time_s: 1308.6
    waypoints: [[47.8722, 12.2336], [43.8515, 10.6535]]
  - id: 1174
    speed_mps: 209.0
    altitude_m: 11745
    start_time_s: 933.2
    waypoints: [[47.7332, 13.4059], [47.9922, 9.3215]]
  - id: 1175
    speed_mps: 222.0
    altitude_m: 7149
    start_time_s: -150.2
    waypoints: [[48.9065, 18.9238], [47.6819, 18.8652], [47.6184, 17.0489], [46.8054, 15.6996], [47.0262, 13.9353]]
  - id: 1176
    speed_mps: 253.2
    altitude_m: 9523
    start_time_s: -95.8
    waypoints: [[46.0712, 18.1512], [46.8002, 18.8460], [46.6942, 20.1095], [45.8277, 20.2535], [45.7601, 21.5007], [44.9008, 21.7133]]
  - id: 1177
    speed_mps: 240.3
    altitude_m: 8285
    start_time_s: -633.3
    waypoints: [[48.9537, 14.8881], [44.4212, 11.9508]]
  - id: 1178
    speed_mps: 214.7
    altitude_m: 7099
    start_time_s: 399.2
    waypoints: [[48.9685, 7.2536], [47.2371, 13.5513]]
  - id: 1179
    speed_mps: 248.6
    altitude_m: 11889
    start_time_s: -190.6
    waypoints: [[49.4938, 13.6140], [48.8288, 12.6898], [48.0266, 13.3003], [47.1919, 12.8066], [46.9879, 14.0920]]
  - id: 1180
    speed_mps: 259.1
    altitude_m: 11031
    start_time_s: 310.6
    waypoints: [[45.9193, 15.3308], [46.3150, 20.0706]]
  - id: 1181
    speed_mps: 216.0
    altitude_m: 7177
    start_time_s: 509.6
    waypoints: [[45.3768, 15.9071], [45.9210, 22.4979]]
  - id: 1182
    speed_mps: 250.2
    altitude_m: 7600
    start_time_s: 1079.2
    waypoints: [[49.5380, 5.1932], [47.7481, 12.6572]]
  - id: 1183
    speed_mps: 230.7
    altitude_m: 11303
    start_time_s: 136.9
    waypoints: [[48.6465, 17.9104], [48.7013, 10.2982]]
  - id: 1184
    speed_mps: 218.1
    altitude_m: 7727
    start_time_s: -285.5
    waypoints: [[46.8878, 13.3719], [46.4269, 9.0254]]
  - id: 1185
    speed_mps: 217.0
    altitude_m: 6085
    start_time_s: 148.0
    waypoints: [[47.4585, 11.6692], [47.2340, 10.6788], [46.5447, 10.4444], [46.1059, 11.2484], [46.0357, 12.2634], [45.3286, 12.3045]]
  - id: 1186
    speed_mps: 258.6
    altitude_m: 10368
    start_time_s: 798.2
    waypoints: [[46.5156, 19.8858], [45.0115, 12.4232]]
  - id: 1187
    speed_mps: 242.7
    altitude_m: 7808
    start_time_s: -778.4
    waypoints: [[46.0871, 16.9326], [47.7278, 22.8138]]
  - id: 1188
    speed_mps: 254.5
    altitude_m: 9623
    start_time_s: 717.6
    waypoints: [[50.0787, 22.2393], [45.6029, 18.4102]]
  - id: 1189
    speed_mps: 225.0
    altitude_m: 7682
    start_time_s: -650.1
    waypoints: [[47.3332, 13.5005], [44.8612, 15.7981]]
  - id: 1190
    speed_mps: 213.6
    altitude_m: 8558
    start_time_s: 942.9
    waypoints: [[48.6998, 21.1359], [47.2069, 17.1083]]
  - id: 1191
    speed_mps: 258.2
    altitude_m: 9375
    start_time_s: 786.9
    waypoints: [[46.4312, 12.1694], [46.5743, 4.8399]]
  - id: 1192
    speed_mps: 236.3
    altitude_m: 11689
    start_time_s: 1117.7
    waypoints: [[45.2245, 20.3569], [46.3448, 19.7215], [46.7887, 18.0925], [45.8947, 16.9228], [46.7155, 15.6462]]
  - id: 1193
    speed_mps: 250.3
    altitude_m: 6039
    start_time_s: 1128.0
    waypoints: [[49.7131, 13.7350], [46.2200, 17.6557]]
  - id: 1194
    speed_mps: 229.0
    altitude_m: 7302
    start_time_s: -787.3
    waypoints: [[47.6050, 5.7760], [48.9493, 12.5890]]
  - id: 1195
    speed_mps: 236.8
    altitude_m: 8613
    start_time_s: 693.2
    waypoints: [[47.0122, 21.3329], [49.6812, 15.8632]]
  - id: 1196
    speed_mps: 241.8
    altitude_m: 9575
    start_time_s: -283.8
    waypoints: [[47.8727, 13.0274], [47.5065, 14.6188], [46.5104, 15.4076], [46.4636, 17.0504], [45.3405, 17.2554]]
  - id: 1197
    speed_mps: 225.1
    altitude_m: 7391
    start_time_s: -180.0
    waypoints: [[49.0668, 7.3946], [44.2341, 9.5411]]
  - id: 1198
    speed_mps: 252.8
    altitude_m: 11799
    start_time_s: -517.3
    waypoints: [[44.4166, 9.4794], [47.7464, 11.6579]]
  - id: 1199
    speed_mps: 209.2
    altitude_m: 8780
    start_time_s: 292.3
    waypoints: [[46.5715, 22.0696], [48.5452, 16.0387]]
  - id: 1200
    speed_mps: 230.8
    altitude_m: 11633
    start_time_s: 770.4
    waypoints: [[48.6340, 5.4515], [48.3505, 12.8790]]
  - id: 1201
    speed_mps: 256.1
    altitude_m: 11602
    start_time_s: 1497.7
    waypoints: [[48.8978, 5.2785], [46.3639, 12.8240]]
  - id: 1202
    speed_mps: 230.1
    altitude_m: 7534
    start_time_s: 591.2
    waypoints: [[43.6073, 17.6156], [47.9627, 17.9919]]
  - id: 1203
    speed_mps: 226.8
    altitude_m: 11460
    start_time_s: 628.5
    waypoints: [[50.7715, 19.9304], [47.2129, 20.4471]]
  - id: 1204
    speed_mps: 248.2
    altitude_m: 9939
    start_time_s: -317.8
    waypoints: [[46.4492, 14.9648], [47.2388, 15.8896], [48.2495, 15.9563], [49.0048, 16.9749], [49.1771, 18.4973]]
  - id: 1205
    speed_mps: 200.4
    altitude_m: 11986
    start_time_s: -528.9
    waypoints: [[45.4155, 10.2553], [46.9695, 7.0745]]
  - id: 1206
    speed_mps: 241.1
    altitude_m: 9855
    start_time_s: 1315.3
    waypoints: [[43.6730, 15.3762], [47.8106, 12.7322]]
  - id: 1207
    speed_mps: 229.2
    altitude_m: 6507
    start_time_s: 1192.6
    waypoints: [[46.3907, 10.4406], [50.0930, 6.2207]]
  - id: 1208
    speed_mps: 228.6
    altitude_m: 7441
    start_time_s: 307.2
    waypoints: [[46.5346, 14.1713], [49.0713, 10.5765]]
  - id: 1209
    speed_mps: 230.6
    altitude_m: 10818
    start_time_s: 305.3
    waypoints: [[48.2222, 16.4976], [43.9330, 14.4803]]
  - id: 1210
    speed_mps: 230.0
    altitude_m: 10060
    start_time_s: -658.4
    waypoints: [[51.3374, 8.9163], [46.5888, 12.3009]]
  - id: 1211
    speed_mps: 219.0
    altitude_m: 10316
    start_time_s: 925.7
    waypoints: [[49.0810, 7.8491], [47.4066, 11.3865]]
  - id: 1212
    speed_mps: 217.9
    altitude_m: 8158
    start_time_s: 1087.6
    waypoints: [[50.0440, 18.7833], [45.3321, 17.0702]]
  - id: 1213
    speed_mps: 204.7
    altitude_m: 6775
    start_time_s: -147.3
    waypoints: [[44.7959, 19.6811], [47.5132, 17.5804]]
  - id: 1214
    speed_mps: 224.9
    altitude_m: 7344
    start_time_s: -886.0
    waypoints: [[47.7880, 19.8447], [43.6359, 17.0096]]
  - id: 1215
    speed_mps: 258.2
    altitude_m: 8082
    start_time_s: -86.4
    waypoints: [[49.3758, 15.4917], [46.3200, 13.4561]]
  - id: 1216
    speed_mps: 250.2
    altitude_m: 11837
    start_time_s: 384.1
    waypoints: [[44.1480, 18.8533], [47.5812, 17.9442]]
  - id: 1217
    speed_mps: 208.8
    altitude_m: 7818
    start_time_s: -675.5
    waypoints: [[49.3602, 16.5978], [45.8475, 16.4756]]
  - id: 1218
    speed_mps: 209.5
    altitude_m: 7538
    start_time_s: -822.9
    waypoints: [[49.7408, 16.9254], [46.5369, 14.1846]]
  - id: 1219
    speed_mps: 205.5
    altitude_m: 8043
    start_time_s: -814.2
    waypoints: [[49.1243, 16.9706], [46.9862, 14.5600]]
  - id: 1220
    speed_mps: 257.8
    altitude_m: 11247
    start_time_s: 96.4
    waypoints: [[49.7383, 11.3169], [45.2446, 8.8329]]
  - id: 1221
    speed_mps: 231.4
    altitude_m: 9962
    start_time_s: -91.1
    waypoints: [[45.7752, 19.6460], [48.6705, 15.1351]]
  - id: 1222
    speed_mps: 208.1
    altitude_m: 9995
    start_time_s: -809.0
    waypoints: [[49.3634, 19.9681], [45.7342, 18.6827]]
  - id: 1223
    speed_mps: 214.6
    altitude_m: 11389
    start_time_s: 543.6
    waypoints: [[47.3298, 11.5302], [48.0952, 10.6085], [49.0795, 10.6675], [49.4048, 12.0917]]
  - id: 1224
    speed_mps: 211.7
    altitude_m: 10445
    start_time_s: 21.9
    waypoints: [[46.5776, 13.0687], [49.2778, 9.9736]]
  - id: 1225
    speed_mps: 252.5
    altitude_m: 10443
    start_time_s: -87.4
    waypoints: [[45.9680, 10.8285], [46.1363, 12.5261], [47.3216, 12.3711], [48.3302, 13.3120], [49.2181, 12.1094]]
  - id: 1226
    speed_mps: 235.4
    altitude_m: 7756
    start_time_s: 321.6
    waypoints: [[49.3315, 17.8542], [47.0729, 13.2745]]
  - id: 1227
    speed_mps: 220.6
    altitude_m: 11075
    start_time_s: 131.5
    waypoints: [[46.3739, 13.1012], [47.2336, 12.5594], [47.7538, 13.7116], [48.6638, 13.3805]]
  - id: 1228
    speed_mps: 251.8
    altitude_m: 7240
    start_time_s: 331.4
    waypoints: [[49.6616, 8.2762], [46.9324, 12.3681]]
  - id: 1229
    speed_mps: 218.4
    altitude_m: 11838
    start_time_s: 569.9
    waypoints: [[49.2464, 20.9511], [46.0488, 15.6799]]
  - id: 1230
    speed_mps: 200.9
    altitude_m: 10534
    start_time_s: 145.3
    waypoints: [[49.9036, 16.8915], [48.0157, 14.2102]]
  - id: 1231
    speed_mps: 211.0
    altitude_m: 7340
    start_time_s: -494.1
    waypoints: [[46.7461, 19.6941], [45.2306, 15.0990]]
  - id: 1232
    speed_mps: 211.9
    altitude_m: 8692
    start_time_s: -447.3
    waypoints: [[45.5999, 10.1694], [48.8616, 8.3099]]
  - id: 1233
    speed_mps: 257.0
    altitude_m: 10565
    start_time_s: -419.9
    waypoints: [[45.5306, 18.0722], [49.4178, 12.9221]]
  - id: 1234
    speed_mps: 234.3
    altitude_m: 9378
    start_time_s: 484.2
    waypoints: [[50.1307, 17.0886], [45.6720, 18.6411]]
  - id: 1235
    speed_mps: 203.7
    altitude_m: 11587
    start_time_s: 1368.2
    waypoints: [[48.5408, 21.9134], [48.0116, 21.0553], [48.5758, 20.2488], [49.3499, 20.3759], [49.5506, 21.5331]]
  - id: 1236
    speed_mps: 221.5
    altitude_m: 8089
    start_time_s: 569.7
    waypoints: [[46.9442, 5.6235], [49.0805, 12.6106]]
  - id: 1237
    speed_mps: 228.2
    altitude_m: 8453
    start_time_s: -214.4
    waypoints: [[48.6034, 9.6940], [45.5685, 8.3805]]
  - id: 1238
    speed_mps: 216.5
    altitude_m: 8746
    start_time_s: -285.7
    waypoints: [[47.7100, 14.1149], [47.0708, 18.8799]]
  - id: 1239
    speed_mps: 255.3
    altitude_m: 8039
    start_time_s: 241.3
    waypoints: [[45.6379, 12.4136], [45.9022, 13.6749], [45.0794, 14.2576], [44.3044, 13.5636], [44.6007, 12.3455], [45.4993, 12.0754]]
  - id: 1240
    speed_mps: 243.6
    altitude_m: 10994
    start_time_s: 367.9
    waypoints: [[45.5781, 20.5758], [45.6185, 19.0091], [46.4367, 17.9568], [45.8040, 16.6640], [45.7876, 15.0909]]
  - id: 1241
    speed_mps: 208.1
    altitude_m: 9210
    start_time_s: -841.1
    waypoints: [[45.9133, 8.7098], [49.5806, 10.6974]]
  - id: 1242
    speed_mps: 256.1
    altitude_m: 10589
    start_time_s: 1470.8
    waypoints: [[47.8372, 19.2246], [48.5165, 17.4502], [49.7297, 16.4964], [50.4473, 18.3051]]
  - id: 1243
    speed_mps: 253.2
    altitude_m: 8118
    start_time_s: 183.0
    waypoints: [[46.6478, 17.8799], [48.6368, 12.5849]]
  - id: 1244
    speed_mps: 215.7
    altitude_m: 9460
    start_time_s: 711.3
    waypoints: [[44.9486, 6.4167], [46.8164, 12.7653]]
  - id: 1245
    speed_mps: 244.3
    altitude_m: 10300
    start_time_s: 764.4
    waypoints: [[43.6383, 17.2959], [47.9607, 14.4598]]
  - id: 1246
    speed_mps: 206.6
    altitude_m: 7485
    start_time_s: -473.0
    waypoints: [[48.6995, 12.5627], [48.3595, 5.5732]]
  - id: 1247
    speed_mps: 241.6
    altitude_m: 9144
    start_time_s: 668.6
    waypoints: [[49.4207, 12.4780], [48.8531, 13.6119], [49.1244, 14.9739], [48.4944, 16.0210], [48.8325, 17.3392], [49.6794, 16.7357]]
  - id: 1248
    speed_mps: 211.7
    altitude_m: 11193
    start_time_s: -164.1
    waypoints: [[47.5775, 11.3903], [45.0812, 6.3194]]
  - id: 1249
    speed_mps: 227.8
    altitude_m: 8720
    start_time_s: 910.3
    waypoints: [[48.9564, 16.3224], [48.1204, 17.1796], [48.6417, 18.4829], [47.8043, 19.3318], [48.4489, 20.4978], [49.2987, 19.6665]]
  - id: 1250
    speed_mps: 210.8
    altitude_m: 11377
    start_time_s: 116.6
    waypoints: [[47.8765, 15.3619], [49.7182, 10.7974]]
  - id: 1251
    speed_mps: 215.2
    altitude_m: 9547
    start_time_s: 1085.9
    waypoints: [[48.1328, 13.1825], [49.1320, 19.6220]]
  - id: 1252
    speed_mps: 212.9
    altitude_m: 9463
    start_time_s: 570.1
    waypoints: [[47.9375, 17.4814], [47.9677, 16.6731], [48.4980, 16.8425], [48.5989, 16.0377], [48.3610, 15.3027], [48.4422, 14.4953]]
  - id: 1253
    speed_mps: 233.0
    altitude_m: 6693
    start_time_s: -508.6
    waypoints: [[46.3109, 18.2642], [47.2997, 17.9773], [47.8665, 16.7413], [47.6346, 15.2821], [48.6408, 15.1899], [49.1704, 13.8848]]
  - id: 1254
    speed_mps: 201.2
    altitude_m: 11600
    start_time_s: -664.9
    waypoints: [[48.7675, 11.1988], [49.0933, 17.0710]]
  - id: 1255
    speed_mps: 231.3
    altitude_m: 7238
    start_time_s: 1.8
    waypoints: [[46.6438, 13.0069], [49.8325, 16.0658]]
  - id: 1256
    speed_mps: 230.1
    altitude_m: 6292
    start_time_s: -777.4
    waypoints: [[47.7262, 15.5044], [45.4015, 11.4212]]
  - id: 1257
    speed_mps: 250.7
    altitude_m: 8017
    start_time_s: 1349.2
    waypoints: [[49.5014, 12.6845], [44.3077, 13.0999]]
  - id: 1258
    speed_mps: 208.3
    altitude_m: 6186
    start_time_s: -399.5
    waypoints: [[45.7082, 13.5969], [49.9736, 11.3142]]
  - id: 1259
    speed_mps: 239.4
    altitude_m: 10726
    start_time_s: 1251.5
    waypoints: [[49.1612, 14.4832], [48.5625, 20.2881]]
  - id: 1260
    speed_mps: 253.4
    altitude_m: 6699
    start_time_s: -687.8
    waypoints: [[47.1654, 11.0268], [47.7919, 11.7979], [48.5827, 11.5024], [48.7826, 10.3057], [48.0032, 9.9470]]
  - id: 1261
    speed_mps: 227.0
    altitude_m: 6208
    start_time_s: 196.9
    waypoints: [[45.5425, 20.6444], [49.1095, 18.9853]]
  - id: 1262
    speed_mps: 238.5
    altitude_m: 8405
    start_time_s: 177.5
    waypoints: [[50.5715, 20.5033], [49.9276, 20.0678], [49.7186, 21.1057], [50.2509, 21.8164], [50.7794, 21.0910], [50.3291, 20.2443]]
  - id: 1263
    speed_mps: 223.5
    altitude_m: 11346
    start_time_s: 623.4
    waypoints: [[49.7492, 15.0422], [46.0381, 17.4511]]
  - id: 1264
    speed_mps: 236.8
    altitude_m: 8372
    start_time_s: 1377.0
    waypoints: [[46.0789, 8.1819], [47.5462, 12.5984]]
  - id: 1265
    speed_mps: 253.2
    altitude_m: 11108
    start_time_s: -105.5
    waypoints: [[48.6743, 16.0799], [49.1701, 23.9894]]
  - id: 1266
    speed_mps: 222.4
    altitude_m: 11451
    start_time_s: -653.9
    waypoints: [[46.8094, 15.8902], [50.2006, 18.7592]]
  - id: 1267
    speed_mps: 235.6
    altitude_m: 8537
    start_time_s: 1488.1
    waypoints: [[45.0933, 10.2982], [49.0707, 11.3056]]
  - id: 1268
    speed_mps: 223.2
    altitude_m: 6867
    start_time_s: -340.7
    waypoints: [[45.5811, 6.3500], [45.8073, 13.0565]]
  - id: 1269
    speed_mps: 238.4
    altitude_m: 7339
    start_time_s: 555.2
    waypoints: [[50.5813, 20.4130], [46.5347, 20.4276]]
  - id: 1270
    speed_mps: 212.6
    altitude_m: 6509
    start_time_s: -805.5
    waypoints: [[45.5827, 15.6766], [46.7917, 22.4703]]
  - id: 1271
    speed_mps: 215.6
    altitude_m: 7281
    start_time_s: -523.7
    waypoints: [[45.3282, 15.8631], [50.2973, 16.8636]]
  - id: 1272
    speed_mps: 206.7
    altitude_m: 9916
    start_time_s: -17.9
    waypoints: [[45.0182, 11.5579], [46.4731, 7.2950]]
  - id: 1273
    speed_mps: 253.9
    altitude_m: 6417
    start_time_s: 674.0
    waypoints: [[44.9959, 13.4583], [48.3709, 17.9095]]
  - id: 1274
    speed_mps: 205.6
    altitude_m: 7643
    start_time_s: 238.1
    waypoints: [[45.8143, 11.6136], [46.7456, 12.2879], [46.1252, 13.5015], [45.3469, 12.5102], [45.4075, 11.0303]]
  - id: 1275
    speed_mps: 223.8
    altitude_m: 9142
    start_time_s: 864.4
    waypoints: [[47.7973, 15.7030], [46.2074, 8.9464]]
  - id: 1276
    speed_mps: 207.2
    altitude_m: 8026
    start_time_s: 549.2
    waypoints: [[49.9677, 14.8998], [46.4120, 15.0276]]
  - id: 1277
    speed_mps: 234.3
    altitude_m: 8460
    start_time_s: 219.2
    waypoints: [[44.8556, 14.1462], [48.7373, 11.6551]]
  - id: 1278
    speed_mps: 252.0
    altitude_m: 9260
    start_time_s: 1228.7
    waypoints: [[43.5675, 15.3701], [48.5014, 16.8233]]
  - id: 1279
    speed_mps: 228.0
    altitude_m: 7974
    start_time_s: -714.4
    waypoints: [[48.8846, 12.9594], [44.7273, 8.6549]]
  - id: 1280
    speed_mps: 233.8
    altitude_m: 6853
    start_time_s: 740.4
    waypoints: [[48.2603, 14.5664], [45.1263, 12.7669]]
  - id: 1281
    speed_mps: 259.0
    altitude_m: 6963
    start_time_s: 761.2
    waypoints: [[49.2458, 11.8201], [48.2780, 12.6716], [48.6954, 14.2375], [47.8262, 15.2953], [47.6330, 16.9335]]
  - id: 1282
    speed_mps: 215.2
    altitude_m: 10149
    start_time_s: 640.4
    waypoints: [[47.6617, 16.1184], [47.4199, 21.4933]]
  - id: 1283
    speed_mps: 221.9
    altitude_m: 11669
    start_time_s: 427.4
    waypoints: [[46.8522, 13.3260], [46.5191, 6.3541]]
  - id: 1284
    speed_mps: 214.7
    altitude_m: 10012
    start_time_s: 1281.9
    waypoints: [[45.9643, 11.9897], [46.9067, 11.6142], [46.6460, 10.2388], [45.6920, 9.9324], [44.8160, 10.5481], [44.6943, 11.9137]]
  - id: 1285
    speed_mps: 227.2
    altitude_m: 6796
    start_time_s: 1055.1
    waypoints: [[46.7130, 13.6293], [46.7416, 15.2746], [47.8625, 15.0856], [48.7573, 14.0524]]
  - id: 1286
    speed_mps: 241.8
    altitude_m: 9165
    start_time_s: -548.7
    waypoints: [[46.7087, 11.2048], [50.3861, 5.9895]]
  - id: 1287
    speed_mps: 219.4
    altitude_m: 6489
    start_time_s: 1154.6
    waypoints: [[48.2463, 12.9164], [47.8887, 12.1799], [48.2009, 11.3991], [47.7700, 10.7577], [47.9728, 9.9028], [48.5742, 10.0403]]
  - id: 1288
    speed_mps: 242.9
    altitude_m: 6326
    start_time_s: 479.7
    waypoints: [[44.5246, 10.9342], [47.0809, 18.1140]]
  - id: 1289
    speed_mps: 226.6
    altitude_m: 11605
    start_time_s: 988.2
    waypoints: [[47.6651, 17.0168], [48.3107, 16.3313], [48.9352, 17.0682], [49.6888, 16.6948], [49.5515, 15.4908]]
  - id: 1290
    speed_mps: 256.5
    altitude_m: 8031
    start_time_s: 70.6
    waypoints: [[48.9030, 17.8655], [45.2096, 13.6472]]
  - id: 1291
    speed_mps: 244.9
    altitude_m: 10376
    start_time_s: -198.2
    waypoints: [[50.1869, 19.2970], [46.6121, 21.0565]]
  - id: 1292
    speed_mps: 233.5
    altitude_m: 10358
    start_time_s: 433.8
    waypoints: [[49.4623, 5.7291], [47.5234, 11.6506]]
  - id: 1293
    speed_mps: 234.0
    altitude_m: 10001
    start_time_s: 1226.3
    waypoints: [[49.1708, 18.8011], [48.4766, 18.1918], [48.2990, 17.0144], [48.7889, 16.0555], [48.1622, 15.3010], [48.2676, 14.1082]]
  - id: 1294
    speed_mps: 246.1
    altitude_m: 6443
    start_time_s: 352.9
    waypoints: [[47.7115, 20.4531], [47.0030, 19.3894], [46.1099, 20.0772], [45.4251, 19.0117], [45.8762, 17.7180]]
  - id: 1295
    speed_mps: 217.0
    altitude_m: 11375
    start_time_s: 281.2
    waypoints: [[45.2957, 16.0493], [46.1217, 17.1107], [45.5825, 18.5034], [46.0685, 19.9352], [47.1570, 19.6204]]
  - id: 1296
    speed_mps: 232.3
    altitude_m: 9601
    start_time_s: -505.2
    waypoints: [[45.1408, 11.5159], [48.2430, 10.5708]]
  - id: 1297
    speed_mps: 255.4
    altitude_m: 7202
    start_time_s: 778.2
    waypoints: [[46.0402, 16.7174], [45.3309, 24.1906]]
  - id: 1298
    speed_mps: 207.8
    altitude_m: 11423
    start_time_s: 690.9
    waypoints: [[50.2105, 13.2747], [46.0919, 15.0391]]
  - id: 1299
    speed_mps: 249.0
    altitude_m: 11870
    start_time_s: 416.2
    waypoints: [[44.3173, 19.6976], [49.9339, 18.4726]]
  - id: 1300
    speed_mps: 248.5
    altitude_m: 8973
    start_time_s: 483.5
    waypoints: [[46.0669, 13.0513], [49.6294, 15.7752]]
  - id: 1301
    speed_mps: 224.2
    altitude_m: 9833
    start_time_s: -893.5
    waypoints: [[46.2352, 13.2716], [50.8425, 11.9714]]
  - id: 1302
    speed_mps: 214.8
    altitude_m: 6886
    start_time_s: -205.8
    waypoints: [[47.7451, 18.0815], [44.2245, 19.6532]]
  - id: 1303
    speed_mps: 236.4
    altitude_m: 9058
    start_time_s: -424.1
    waypoints: [[48.2493, 6.2469], [49.5791, 10.8341]]
  - id: 1304
    speed_mps: 253.4
    altitude_m: 10339
    start_time_s: 1045.7
    waypoints: [[51.2031, 17.6129], [46.2816, 14.5123]]
  - id: 1305
    speed_mps: 227.7
    altitude_m: 7870
    start_time_s: 746.9
    waypoints: [[50.9958, 9.8722], [46.4068, 13.0982]]
  - id: 1306
    speed_mps: 234.4
    altitude_m: 6472
    start_time_s: -475.3
    waypoints: [[43.6561, 7.8217], [48.3768, 10.3646]]
  - id: 1307
    speed_mps: 210.1
    altitude_m: 9961
    start_time_s: -400.5
    waypoints: [[47.0243, 14.6059], [49.3665, 9.6882]]
  - id: 1308
    speed_mps: 248.1
    altitude_m: 7091
    start_time_s: -719.3
    waypoints: [[44.7171, 17.4934], [48.9914, 19.2818]]
  - id: 1309
    speed_mps: 258.5
    altitude_m: 8013
    start_time_s: -728.6
    waypoints: [[48.2425, 9.6709], [45.8073, 15.1289]]
  - id: 1310
    speed_mps: 238.5
    altitude_m: 11282
    start_time_s: 315.6
    waypoints: [[49.9499, 8.7247], [46.8329, 8.1700]]
  - id: 1311
    speed_mps: 203.7
    altitude_m: 6275
    start_time_s: -342.9
    waypoints: [[46.6790, 8.9763], [46.1968, 10.1982], [45.2708, 9.7833], [45.5752, 8.4706]]
  - id: 1312
    speed_mps: 227.8
    altitude_m: 6912
    start_time_s: 1161.1
    waypoints: [[48.0978, 18.5023], [44.1816, 17.8329]]
  - id: 1313
    speed_mps: 243.2
    altitude_m: 7459
    start_time_s: 544.1
    waypoints: [[46.0455, 4.6366], [45.7523, 12.7338]]
  - id: 1314
    speed_mps: 246.1
    altitude_m: 7759
    start_time_s: 1188.4
    waypoints: [[48.3704, 15.3932], [46.3292, 21.7931]]
  - id: 1315
    speed_mps: 203.3
    altitude_m: 11935
    start_time_s: -670.2
    waypoints: [[48.9540, 16.2951], [45.0385, 13.9276]]
  - id: 1316
    speed_mps: 226.9
    altitude_m: 11230
    start_time_s: 318.9
    waypoints: [[48.8832, 6.8431], [46.4803, 11.7693]]
  - id: 1317
    speed_mps: 252.0
    altitude_m: 9470
    start_time_s: 1497.6
    waypoints: [[46.5667, 20.4827], [47.1836, 19.8123], [46.6574, 18.9923], [47.2715, 18.3152], [46.7953, 17.4303], [46.1702, 18.0794]]
  - id: 1318
    speed_mps: 236.3
    altitude_m: 6540
    start_time_s: 124.3
    waypoints: [[45.5760, 14.2122], [47.4257, 9.3036]]
  - id: 1319
    speed_mps: 250.0
    altitude_m: 10752
    start_time_s: 835.1
    waypoints: [[50.6925, 19.9427], [49.2465, 17.9492], [47.5658, 19.3859], [46.7546, 21.9656]]
  - id: 1320
    speed_mps: 204.8
    altitude_m: 10799
    start_time_s: 1469.8
    waypoints: [[45.6219, 13.3497], [46.2502, 13.1499], [46.1191, 12.2399], [46.4632, 11.4530], [45.8888, 11.0340], [45.7948, 10.1202]]
  - id: 1321
    speed_mps: 205.4
    altitude_m: 9991
    start_time_s: -129.2
    waypoints: [[48.5379, 14.7103], [46.6795, 19.2985]]
  - id: 1322
    speed_mps: 259.8
    altitude_m: 11933
    start_time_s: 1438.9
    waypoints: [[44.3901, 20.0893], [47.6673, 17.9294]]
  - id: 1323
    speed_mps: 221.9
    altitude_m: 10531
    start_time_s: 1180.4
    waypoints: [[46.7379, 17.6683], [46.5474, 16.1565], [47.0982, 14.8411], [47.9073, 15.8438], [48.9264, 15.4314]]
  - id: 1324
    speed_mps: 241.3
    altitude_m: 8250
    start_time_s: 1351.9
    waypoints: [[46.8442, 11.5272], [49.9268, 7.5596]]
  - id: 1325
    speed_mps: 222.3
    altitude_m: 10326
    start_time_s: -617.1
    waypoints: [[49.3883, 17.1146], [44.8588, 19.1670]]
  - id: 1326
    speed_mps: 239.3
    altitude_m: 8961
    start_time_s: 1179.4
    waypoints: [[43.8393, 16.3659], [48.6926, 15.8773]]
  - id: 1327
    speed_mps: 256.5
    altitude_m: 10956
    start_time_s: -351.4
    waypoints: [[45.6168, 9.7214], [49.0016, 15.2796]]
  - id: 1328
    speed_mps: 256.0
    altitude_m: 9791
    start_time_s: 1470.3
    waypoints: [[49.3531, 12.7728], [48.6222, 12.0443], [48.7947, 10.7469], [49.4703, 9.9009], [49.3159, 8.5801]]
  - id: 1329
    speed_mps: 242.7
    altitude_m: 9361
    start_time_s: -662.7
    waypoints: [[47.4726, 13.1007], [49.0187, 18.6398]]
  - id: 1330
    speed_mps: 250.1
    altitude_m: 11698
    start_time_s: -7.3
    waypoints: [[44.6505, 14.4525], [48.6208, 8.5916]]
  - id: 1331
    speed_mps: 217.6
    altitude_m: 9066
    start_time_s: -807.5
    waypoints: [[48.0958, 13.1791], [49.4518, 8.7618]]
  - id: 1332
    speed_mps: 237.6
    altitude_m: 9154
    start_time_s: 1119.3
    waypoints: [[47.7744, 23.7543], [47.2224, 22.0435], [47.9503, 20.4808], [49.0477, 21.4778], [48.6103, 23.3066]]
  - id: 1333
    speed_mps: 244.8
    altitude_m: 8677
    start_time_s: 1189.2
    waypoints: [[47.7631, 19.0240], [47.1319, 17.9133], [47.1340, 16.4711], [48.1096, 16.6245], [48.7484, 17.7467]]
  - id: 1334
    speed_mps: 214.8
    altitude_m: 10172
    start_time_s: 223.5
    waypoints: [[47.0794, 19.4961], [44.9752, 16.9456]]
  - id: 1335
    speed_mps: 248.8
    altitude_m: 11173
    start_time_s: 392.6
    waypoints: [[45.7390, 21.2721], [50.8312, 18.0873]]
  - id: 1336
    speed_mps: 201.4
    altitude_m: 10978
    start_time_s: 1167.5
    waypoints: [[47.4562, 19.2893], [49.1066, 14.8840]]
  - id: 1337
    speed_mps: 250.6
    altitude_m: 11995
    start_time_s: 325.0
    waypoints: [[48.0456, 17.4811], [47.9149, 19.4890], [46.5733, 19.7153], [46.7408, 21.6676]]
  - id: 1338
    speed_mps: 229.4
    altitude_m: 6310
    start_time_s: 1208.1
    waypoints: [[49.8081, 21.4576], [48.6589, 20.5795], [48.8051, 18.6450], [49.9278, 17.6870], [51.2109, 17.7754]]
  - id: 1339
    speed_mps: 218.5
    altitude_m: 6327
    start_time_s: 1001.4
    waypoints: [[45.4830, 18.2436], [47.8140, 14.5615]]
  - id: 1340
    speed_mps: 238.1
    altitude_m: 8739
    start_time_s: 500.2
    waypoints: [[46.0139, 16.0586], [50.3474, 11.0872]]
  - id: 1341
    speed_mps: 233.6
    altitude_m: 9965
    start_time_s: 908.5
    waypoints: [[49.4072, 20.0750], [44.7841, 18.3034]]
  - id: 1342
    speed_mps: 224.4
    altitude_m: 8939
    start_time_s: -166.8
    waypoints: [[48.3401, 16.5852], [43.9652, 12.6853]]
  - id: 1343
    speed_mps: 235.2
    altitude_m: 10630
    start_time_s: 1419.2
    waypoints: [[47.4808, 6.8823], [44.3818, 10.4578]]
  - id: 1344
    speed_mps: 236.8
    altitude_m: 11287
    start_time_s: 1380.6
    waypoints: [[45.6303, 21.2938], [47.9635, 16.4632]]
  - id: 1345
    speed_mps: 215.8
    altitude_m: 6393
    start_time_s: -539.5
    waypoints: [[48.5979, 10.9662], [45.2001, 13.4928]]
  - id: 1346
    speed_mps: 257.3
    altitude_m: 10688
    start_time_s: 1228.7
    waypoints: [[48.2686, 20.1202], [44.2163, 19.7239]]
  - id: 1347
    speed_mps: 251.2
    altitude_m: 6681
    start_time_s: 784.4
    waypoints: [[45.1622, 19.8020], [49.5966, 15.9748]]
  - id: 1348
    speed_mps: 247.9
    altitude_m: 6906
    start_time_s: 229.4
    waypoints: [[46.6874, 17.1489], [46.1388, 15.2156], [47.4371, 14.3009], [48.0996, 12.3963]]
  - id: 1349
    speed_mps: 239.8
    altitude_m: 8309
    start_time_s: -669.2
    waypoints: [[49.2165, 6.1148], [49.0533, 7.9263], [47.9000, 7.4463], [47.3264, 5.8887]]
  - id: 1350
    speed_mps: 223.2
    altitude_m: 7857
    start_time_s: 45.3
    waypoints: [[48.7677, 10.4677], [46.0116, 9.4454]]
  - id: 1351
    speed_mps: 242.4
    altitude_m: 8468
    start_time_s: -654.2
    waypoints: [[44.2566, 12.0685], [44.8868, 12.4230], [45.1564, 11.5415], [45.7935, 11.8756], [45.4799, 12.7367], [45.5655, 13.6979]]
  - id: 1352
    speed_mps: 202.7
    altitude_m: 11716
    start_time_s: -153.3
    waypoints: [[46.9202, 16.5298], [46.6135, 11.6539]]
  - id: 1353
    speed_mps: 230.2
    altitude_m: 7884
    start_time_s: 927.5
    waypoints: [[45.8001, 20.4806], [45.9634, 14.9444]]
  - id: 1354
    speed_mps: 242.8
    altitude_m: 8996
    start_time_s: 981.5
    waypoints: [[48.1555, 15.1006], [47.9982, 13.0005], [46.5865, 13.0311], [46.4363, 15.0711]]
  - id: 1355
    speed_mps: 209.2
    altitude_m: 10174
    start_time_s: 1015.6
    waypoints: [[45.0412, 6.9508], [46.0319, 8.3175], [47.3735, 8.7735], [48.2936, 7.2461]]
  - id: 1356
    speed_mps: 202.5
    altitude_m: 9113
    start_time_s: -510.0
    waypoints: [[49.0434, 15.8475], [48.7868, 10.5110]]
  - id: 1357
    speed_mps: 245.0
    altitude_m: 6994
    start_time_s: -431.3
    waypoints: [[43.3424, 17.7878], [44.9114, 17.7248], [45.4016, 19.8396], [46.9689, 19.9645]]
  - id: 1358
    speed_mps: 205.5
    altitude_m: 10382
    start_time_s: 1469.0
    waypoints: [[46.6368, 19.2274], [47.4884, 15.4651]]
  - id: 1359
    speed_mps: 243.1
    altitude_m: 8524
    start_time_s: 891.8
    waypoints: [[46.4558, 15.5425], [46.8392, 14.3432], [46.3304, 13.2487], [46.7090, 12.0491], [46.1357, 11.0274], [45.3507, 11.6815]]
  - id: 1360
    speed_mps: 242.4
    altitude_m: 10043
    start_time_s: -140.6
    waypoints: [[44.7927, 7.2181], [48.8552, 11.5983]]
  - id: 1361
    speed_mps: 257.7
    altitude_m: 7639
    start_time_s: 417.6
    waypoints: [[47.8321, 8.9176], [47.4629, 17.6665]]
  - id: 1362
    speed_mps: 204.4
    altitude_m: 7193
    start_time_s: 64.0
    waypoints: [[48.5030, 9.5537], [45.2971, 11.6683]]
  - id: 1363
    speed_mps: 229.1
    altitude_m: 10339
    start_time_s: -891.5
    waypoints: [[47.7882, 18.8170], [49.6597, 15.1106]]
  - id: 1364
    speed_mps: 204.8
    altitude_m: 8525
    start_time_s: 79.7
    waypoints: [[49.3092, 10.3212], [46.4538, 11.8493]]
  - id: 1365
    speed_mps: 241.3
    altitude_m: 8619
    start_time_s: 159.7
    waypoints: [[49.4777, 17.0859], [44.3287, 14.5014]]
  - id: 1366
    speed_mps: 200.6
    altitude_m: 9385
    start_time_s: 1210.6
    waypoints: [[49.5392, 13.4696], [48.0539, 16.6713]]
  - id: 1367
    speed_mps: 220.5
    altitude_m: 8122
    start_time_s: 918.3
    waypoints: [[48.4098, 16.9569], [46.4706, 10.5469]]
  - id: 1368
    speed_mps: 210.4
    altitude_m: 10149
    start_time_s: 921.1
    waypoints: [[47.4952, 16.3495], [45.2624, 18.9925]]
  - id: 1369
    speed_mps: 233.2
    altitude_m: 10439
    start_time_s: -738.6
    waypoints: [[46.7938, 13.0501], [48.3529, 7.0842]]
  - id: 1370
    speed_mps: 213.7
    altitude_m: 11662
    start_time_s: 589.4
    waypoints: [[48.1772, 14.1691], [45.5772, 18.6873]]
  - id: 1371
    speed_mps: 256.3
    altitude_m: 7617
    start_time_s: 690.2
    waypoints: [[49.0455, 17.4450], [49.0083, 16.3676], [49.3916, 15.4577], [49.0910, 14.4769], [49.3662, 13.4791], [49.9736, 14.0394]]
  - id: 1372
    speed_mps: 258.3
    altitude_m: 8470
    start_time_s: -679.2
    waypoints: [[48.2756, 16.4497], [47.9736, 17.9316], [46.9882, 18.3961], [46.1937, 17.4325], [45.1597, 17.3970]]
  - id: 1373
    speed_mps: 205.4
    altitude_m: 11626
    start_time_s: 486.7
    waypoints: [[49.6019, 14.3670], [46.7151, 12.8185]]
  - id: 1374
    speed_mps: 254.3
    altitude_m: 10972
    start_time_s: -871.0
    waypoints: [[46.6930, 16.7316], [49.9552, 19.7465]]
  - id: 1375
    speed_mps: 228.9
    altitude_m: 8501
    start_time_s: -136.9
    waypoints: [[48.4422, 18.9788], [44.6394, 21.8702]]
  - id: 1376
    speed_mps: 232.9
    altitude_m: 9200
    start_time_s: 1369.1
    waypoints: [[50.0201, 11.0875], [45.7307, 9.7970]]
  - id: 1377
    speed_mps: 251.1
    altitude_m: 6632
    start_time_s: -376.5
    waypoints: [[47.9386, 14.4344], [44.2350, 8.7505]]
  - id: 1378
    speed_mps: 259.6
    altitude_m: 8554
    start_time_s: 225.9
    waypoints: [[49.4127, 13.7272], [45.7343, 17.9532]]
  - id: 1379
    speed_mps: 200.9
    altitude_m: 8594
    start_time_s: -771.1
    waypoints: [[47.0366, 10.6381], [44.3890, 11.7077]]
  - id: 1380
    speed_mps: 253.5
    altitude_m: 7549
    start_time_s: 1487.1
    waypoints: [[45.3489, 14.7467], [45.9964, 22.0565]]
  - id: 1381
    speed_mps: 236.3
    altitude_m: 8355
    start_time_s: -64.3
    waypoints: [[47.6478, 18.3137], [45.2792, 13.0063]]
  - id: 1382
    speed_mps: 243.6
    altitude_m: 9662
    start_time_s: -708.1
    waypoints: [[47.1306, 17.2193], [50.7947, 11.5453]]
  - id: 1383
    speed_mps: 255.3
    altitude_m: 10234
    start_time_s: -480.1
    waypoints: [[47.4117, 15.5514], [45.0837, 22.5496]]
  - id: 1384
    speed_mps: 219.5
    altitude_m: 6277
    start_time_s: 950.0
    waypoints: [[50.5924, 12.9018], [49.4175, 14.0884], [50.1064, 15.9765], [49.5131, 17.9429]]
  - id: 1385
    speed_mps: 254.6
    altitude_m: 9047
    start_time_s: 432.8
    waypoints: [[50.8902, 11.8543], [46.8508, 14.0197]]
  - id: 1386
    speed_mps: 214.8
    altitude_m: 6873
    start_time_s: 1247.6
    waypoints: [[47.2313, 16.4871], [49.0382, 20.2691]]
  - id: 1387
    speed_mps: 222.5
    altitude_m: 6008
    start_time_s: -350.6
    waypoints: [[46.4285, 12.1209], [50.0655, 14.7400]]
  - id: 1388
    speed_mps: 253.6
    altitude_m: 9227
    start_time_s: 118.6
    waypoints: [[49.2757, 16.3551], [48.5061, 24.2093]]
  - id: 1389
    speed_mps: 258.1
    altitude_m: 9507
    start_time_s: 1338.0
    waypoints: [[49.7419, 12.7366], [45.0878, 15.6443]]
  - id: 1390
    speed_mps: 211.9
    altitude_m: 9946
    start_time_s: -707.6
    waypoints: [[47.3170, 18.5068], [46.1117, 11.5033]]
  - id: 1391
    speed_mps: 236.3
    altitude_m: 8163
    start_time_s: -181.2
    waypoints: [[46.9539, 5.9995], [47.0916, 7.3130], [47.9648, 7.6706], [48.7837, 7.0872], [49.4889, 7.9565], [49.4381, 9.3482]]
  - id: 1392
    speed_mps: 223.9
    altitude_m: 6247
    start_time_s: 679.4
    waypoints: [[48.4625, 10.5254], [47.7644, 9.4126], [46.8197, 9.9777], [47.0545, 11.4307]]
  - id: 1393
    speed_mps: 227.4
    altitude_m: 6547
    start_time_s: 1480.2
    waypoints: [[47.4355, 11.0181], [46.8287, 12.0017], [45.9819, 11.5458], [45.5485, 12.6818], [46.1252, 13.6797], [47.0231, 13.8223]]
  - id: 1394
    speed_mps: 229.2
    altitude_m: 6623
    start_time_s: -317.9
    waypoints: [[44.3506, 10.3065], [45.2535, 10.8628], [45.9973, 9.9386], [45.8816, 8.5314], [46.8592, 8.3524], [46.6848, 6.9363]]
  - id: 1395
    speed_mps: 221.6
    altitude_m: 8542
    start_time_s: -452.2
    waypoints: [[48.7943, 12.2248], [44.2778, 12.1952]]
  - id: 1396
    speed_mps: 232.5
    altitude_m: 8514
    start_time_s: 767.9
    waypoints: [[49.2842, 18.8800], [44.2462, 18.7463]]
  - id: 1397
    speed_mps: 237.0
    altitude_m: 9863
    start_time_s: 808.1
    waypoints: [[50.6163, 18.0699], [46.8194, 17.9383]]
  - id: 1398
    speed_mps: 239.5
    altitude_m: 10006
    start_time_s: 80.3
    waypoints: [[46.1732, 23.1659], [47.9323, 16.3588]]
  - id: 1399
    speed_mps: 255.7
    altitude_m: 9950
    start_time_s: 998.7
    waypoints: [[46.0000, 5.4048], [46.3851, 7.3938], [47.7287, 6.6764], [48.1618, 8.7106]]
  - id: 1400
    speed_mps: 247.0
    altitude_m: 11183
    start_time_s: 382.5
    waypoints: [[44.6065, 17.1973], [47.5843, 21.9089]]
  - id: 1401
    speed_mps: 237.1
    altitude_m: 9964
    start_time_s: 490.1
    waypoints: [[44.5612, 16.6790], [46.1308, 16.5885], [47.2387, 18.2119], [46.1182, 19.8167]]
  - id: 1402
    speed_mps: 251.8
    altitude_m: 7315
    start_time_s: -147.6
    waypoints: [[46.0278, 12.8067], [47.9830, 7.3998]]
  - id: 1403
    speed_mps: 254.3
    altitude_m: 6138
    start_time_s: -732.6
    waypoints: [[49.4496, 15.3343], [45.5336, 16.1158]]
  - id: 1404
    speed_mps: 258.1
    altitude_m: 10759
    start_time_s: 504.3
    waypoints: [[45.8115, 12.5266], [46.9100, 8.0632]]
  - id: 1405
    speed_mps: 259.6
    altitude_m: 11958
    start_time_s: -242.1
    waypoints: [[47.8021, 14.4184], [47.0610, 14.4335], [47.0676, 15.5217], [47.7984, 15.7052], [48.0496, 14.6645], [47.5618, 13.8335]]
  - id: 1406
    speed_mps: 227.2
    altitude_m: 9080
    start_time_s: 583.5
    waypoints: [[47.4493, 13.7459], [45.1161, 10.4115]]
  - id: 1407
    speed_mps: 240.5
    altitude_m: 11193
    start_time_s: 1325.5
    waypoints: [[48.0542, 18.9082], [44.6096, 20.7123]]
  - id: 1408
    speed_mps: 235.2
    altitude_m: 6765
    start_time_s: 1409.7
    waypoints: [[47.0168, 19.8652], [46.2702, 12.3667]]
  - id: 1409
    speed_mps: 239.4
    altitude_m: 8131
    start_time_s: 1385.7
    waypoints: [[50.7934, 10.0477], [46.6637, 15.4196]]
  - id: 1410
    speed_mps: 232.6
    altitude_m: 6320
    start_time_s: 704.5
    waypoints: [[48.6085, 10.9035], [43.4710, 10.6564]]
  - id: 1411
    speed_mps: 255.3
    altitude_m: 10691
    start_time_s: 901.0
    waypoints: [[44.4863, 7.3460], [47.1187, 13.4533]]
  - id: 1412
    speed_mps: 224.3
    altitude_m: 10802
    start_time_s: 353.3
    waypoints: [[45.5388, 16.4492], [49.5317, 14.3260]]
  - id: 1413
    speed_mps: 207.8
    altitude_m: 6578
    start_time_s: 35.5
    waypoints: [[46.3253, 10.9067], [49.1662, 9.1684]]
  - id: 1414
    speed_mps: 218.9
    altitude_m: 7323
    start_time_s: -353.1
    waypoints: [[45.5031, 16.9161], [49.2894, 14.9262]]
  - id: 1415
    speed_mps: 228.2
    altitude_m: 9089
    start_time_s: 1295.9
    waypoints: [[43.7218, 10.5495], [48.4552, 11.9673]]
  - id: 1416
    speed_mps: 207.1
    altitude_m: 8791
    start_time_s: 593.6
    waypoints: [[47.2901, 23.4295], [48.9065, 17.0981]]
  - id: 1417
    speed_mps: 225.9
    altitude_m: 9061
    start_time_s: 1336.9
    waypoints: [[45.5272, 23.2688], [46.5972, 15.9377]]
  - id: 1418
    speed_mps: 201.7
    altitude_m: 6528
    start_time_s: 753.6
    waypoints: [[47.2937, 8.2346], [47.0210, 13.1063]]
  - id: 1419
    speed_mps: 219.6
    altitude_m: 11563
    start_time_s: -155.7
    waypoints: [[47.1254, 16.5126], [48.4179, 12.1343]]
  - id: 1420
    speed_mps: 206.1
    altitude_m: 10301
    start_time_s: 952.7
    waypoints: [[46.6038, 11.5578], [49.5638, 17.1576]]
  - id: 1421
    speed_mps: 228.2
    altitude_m: 10068
    start_time_s: 161.1
    waypoints: [[44.7771, 13.2589], [49.5468, 12.3596]]
  - id: 1422
    speed_mps: 202.9
    altitude_m: 7511
    start_time_s: 189.3
    waypoints: [[44.8091, 18.2366], [46.9147, 14.6144]]
  - id: 1423
    speed_mps: 201.6
    altitude_m: 7520
    start_time_s: -455.4
    waypoints: [[45.7311, 13.1792], [47.7979, 8.6188]]
  - id: 1424
    speed_mps: 222.2
    altitude_m: 6164
    start_time_s: 587.3
    waypoints: [[48.1242, 10.5775], [44.0734, 14.0669]]
  - id: 1425
    speed_mps: 219.9
    altitude_m: 6204
    start_time_s: 1292.4
    waypoints: [[45.5143, 13.4737], [46.0797, 8.8097]]
  - id: 1426
    speed_mps: 241.1
    altitude_m: 6011
    start_time_s: 1154.8
    waypoints: [[47.3295, 9.7790], [45.7731, 15.8755]]
  - id: 1427
    speed_mps: 214.0
    altitude_m: 7624
    start_time_s: 1471.2
    waypoints: [[48.5050, 13.6810], [47.3637, 19.2020]]
  - id: 1428
    speed_mps: 257.9
    altitude_m: 11551
    start_time_s: -319.9
    waypoints: [[50.2269, 16.3034], [48.6328, 15.5265], [47.6661, 13.4813], [46.2102, 14.6863]]
  - id: 1429
    speed_mps: 242.9
    altitude_m: 9394
    start_time_s: 103.9
    waypoints: [[47.7666, 22.1815], [47.2275, 17.2956]]
  - id: 1430
    speed_mps: 231.3
    altitude_m: 9430
    start_time_s: -501.0
    waypoints: [[47.0646, 20.3779], [50.4049, 14.2770]]
  - id: 1431
    speed_mps: 216.9
    altitude_m: 11440
    start_time_s: 1043.2
    waypoints: [[46.4410, 19.7924], [45.3676, 15.0973]]
  - id: 1432
    speed_mps: 230.6
    altitude_m: 10073
    start_time_s: 1369.2
    waypoints: [[49.1808, 16.0453], [46.4144, 13.5762]]
  - id: 1433
    speed_mps: 201.1
    altitude_m: 9729
    start_time_s: -104.0
    waypoints: [[48.3462, 17.2267], [45.5829, 14.2099]]
  - id: 1434
    speed_mps: 239.1
    altitude_m: 8633
    start_time_s: -600.9
    waypoints: [[46.3327, 6.8493], [46.0740, 7.9406], [46.8358, 8.2868], [47.3366, 9.2000], [48.0884, 8.8009]]
  - id: 1435
    speed_mps: 212.4
    altitude_m: 9061
    start_time_s: 1483.4
    waypoints: [[47.0774, 11.6879], [46.8097, 13.8347], [45.4472, 14.7045], [45.6867, 16.8050]]
  - id: 1436
    speed_mps: 213.4
    altitude_m: 8818
    start_time_s: 178.9
    waypoints: [[47.5153, 13.3748], [48.3876, 7.5488]]
  - id: 1437
    speed_mps: 219.1
    altitude_m: 7262
    start_time_s: 980.1
    waypoints: [[48.1413, 12.0543], [47.7645, 12.6876], [47.2482, 12.3394], [46.7246, 12.6593], [46.3917, 13.3275], [46.8360, 13.8411]]
  - id: 1438
    speed_mps: 235.6
    altitude_m: 6367
    start_time_s: -745.7
    waypoints: [[49.3162, 20.2365], [44.6790, 16.0615]]
  - id: 1439
    speed_mps: 241.3
    altitude_m: 11945
    start_time_s: 1185.1
    waypoints: [[45.5760, 10.2809], [48.8505, 11.7405]]
  - id: 1440
    speed_mps: 217.0
    altitude_m: 8081
    start_time_s: -631.5
    waypoints: [[46.6392, 17.7701], [49.2054, 20.5257]]
  - id: 1441
    speed_mps: 220.7
    altitude_m: 9178
    start_time_s: -54.6
    waypoints: [[47.6053, 15.9665], [44.4609, 16.7063]]
  - id: 1442
    speed_mps: 219.2
    altitude_m: 6359
    start_time_s: 549.2
    waypoints: [[44.0313, 16.8401], [44.9808, 16.9280], [45.6390, 17.9052], [46.2373, 16.8411], [47.1603, 17.1789]]
  - id: 1443
    speed_mps: 229.0
    altitude_m: 7871
    start_time_s: 1491.9
    waypoints: [[46.9547, 22.7682], [46.6561, 21.3491], [45.6753, 21.7332], [46.0262, 23.1025], [47.0362, 22.9396], [47.2462, 21.4778]]
  - id: 1444
    speed_mps: 211.3
    altitude_m: 9251
    start_time_s: 657.4
    waypoints: [[46.0566, 16.1271], [48.7889, 16.4273]]
  - id: 1445
    speed_mps: 240.9
    altitude_m: 7578
    start_time_s: 857.7
    waypoints: [[49.0416, 18.9541], [46.2740, 13.3056]]
  - id: 1446
    speed_mps: 235.9
    altitude_m: 8323
    start_time_s: 1178.2
    waypoints: [[46.3917, 14.2626], [47.9530, 10.5004]]
  - id: 1447
    speed_mps: 230.7
    altitude_m: 10424
    start_time_s: -223.4
    waypoints: [[45.6217, 17.6611], [48.7667, 19.8908]]
  - id: 1448
    speed_mps: 218.7
    altitude_m: 8930
    start_time_s: 728.2
    waypoints: [[45.5190, 12.9434], [46.0742, 11.9459], [45.3879, 11.1342], [44.7849, 12.0613], [44.1180, 11.2358], [43.3130, 11.7607]]
  - id: 1449
    speed_mps: 218.6
    altitude_m: 8215
    start_time_s: 964.3
    waypoints: [[48.4492, 9.8126], [44.2458, 13.0655]]
  - id: 1450
    speed_mps: 242.3
    altitude_m: 8374
    start_time_s: -638.9
    waypoints: [[44.2259, 16.8592], [48.6246, 19.6044]]
  - id: 1451
    speed_mps: 209.9
    altitude_m: 8986
    start_time_s: 775.1
    waypoints: [[45.9249, 15.8922], [45.6205, 19.8063]]
  - id: 1452
    speed_mps: 206.3
    altitude_m: 7430
    start_time_s: -828.0
    waypoints: [[45.6983, 10.1458], [49.3897, 7.1630]]
  - id: 1453
    speed_mps: 219.8
    altitude_m: 10377
    start_time_s: 1455.6
    waypoints: [[47.7011, 11.1098], [47.4595, 10.0797], [46.7426, 9.8372], [46.0537, 10.2112], [46.0202, 11.2698], [45.2931, 11.1094]]
  - id: 1454
    speed_mps: 216.9
    altitude_m: 11566
    start_time_s: -608.0
    waypoints: [[43.9755, 15.5449], [47.4973, 13.0323]]
  - id: 1455
    speed_mps: 205.8
    altitude_m: 9129
    start_time_s: 1404.4
    waypoints: [[45.1601, 18.2153], [47.1689, 21.2388]]
  - id: 1456
    speed_mps: 207.9
    altitude_m: 6845
    start_time_s: -636.5
    waypoints: [[47.0906, 21.9254], [46.6407, 20.1405], [45.5216, 19.1849], [44.2940, 19.7915]]
  - id: 1457
    speed_mps: 259.6
    altitude_m: 6434
    start_time_s: 1144.0
    waypoints: [[49.2218, 20.7829], [44.3509, 18.6032]]
  - id: 1458
    speed_mps: 218.9
    altitude_m: 10330
    start_time_s: 1125.9
    waypoints: [[47.2152, 7.3515], [45.2364, 11.8807]]
  - id: 1459
    speed_mps: 234.9
    altitude_m: 7407
    start_time_s: 156.9
    waypoints: [[49.9213, 10.2864], [47.0198, 13.7828]]
  - id: 1460
    speed_mps: 252.9
    altitude_m: 6362
    start_time_s: 1106.6
    waypoints: [[47.4207, 10.3536], [45.1035, 15.6997]]
  - id: 1461
    speed_mps: 210.1
    altitude_m: 10108
    start_time_s: 52.3
    waypoints: [[46.8373, 20.6562], [50.2413, 17.0543]]
  - id: 1462
    speed_mps: 229.2
    altitude_m: 10457
    start_time_s: 307.7
    waypoints: [[45.1497, 15.0649], [47.8334, 17.2543]]
  - id: 1463
    speed_mps: 203.5
    altitude_m: 6835
    start_time_s: -43.5
    waypoints: [[47.7153, 10.3902], [47.6811, 14.5403]]
  - id: 1464
    speed_mps: 254.1
    altitude_m: 10555
    start_time_s: 1036.1
    waypoints: [[44.6011, 15.9751], [47.8545, 19.3750]]
  - id: 1465
    speed_mps: 201.1
    altitude_m: 6925
    start_time_s: -413.4
    waypoints: [[45.7480, 14.6685], [46.4695, 10.3196]]
  - id: 1466
    speed_mps: 209.8
    altitude_m: 11164
    start_time_s: 640.4
    waypoints: [[48.8841, 16.6267], [48.3275, 12.5521]]
  - id: 1467
    speed_mps: 230.4
    altitude_m: 9572
    start_time_s: -731.2
    waypoints: [[43.9068, 14.7235], [45.1596, 14.5258], [45.0564, 12.7454], [46.0665, 11.6678], [45.9073, 9.8678]]
  - id: 1468
    speed_mps: 244.5
    altitude_m: 6331
    start_time_s: 1231.3
    waypoints: [[45.3564, 15.9578], [47.7535, 12.7305]]
  - id: 1469
    speed_mps: 200.6
    altitude_m: 7463
    start_time_s: 1422.2
    waypoints: [[47.0193, 20.6411], [45.1940, 17.4414]]
  - id: 1470
    speed_mps: 232.2
    altitude_m: 10069
    start_time_s: 1015.6
    waypoints: [[50.2998, 21.0624], [47.5442, 16.4145]]
  - id: 1471
    speed_mps: 233.0
    altitude_m: 8300
    start_time_s: -301.1
    waypoints: [[45.9862, 16.4037], [46.4170, 17.3314], [47.1371, 16.9199], [47.5110, 15.9215], [48.1975, 16.4516], [48.8214, 15.7620]]
  - id: 1472
    speed_mps: 202.4
    altitude_m: 10890
    start_time_s: 8.5
    waypoints: [[46.9088, 12.7150], [49.7363, 15.4706]]
  - id: 1473
    speed_mps: 232.3
    altitude_m: 9636
    start_time_s: -894.5
    waypoints: [[45.3219, 15.7614], [49.3807, 12.3507]]
  - id: 1474
    speed_mps: 204.3
    altitude_m: 9252
    start_time_s: -881.2
    waypoints: [[48.1915, 14.5998], [48.3908, 15.4271], [47.8160, 15.5930], [47.5700, 14.8037], [47.0724, 14.3487], [46.5438, 14.7163]]
  - id: 1475
    speed_mps: 208.8
    altitude_m: 11801
    start_time_s: -688.5
    waypoints: [[44.9864, 11.1375], [49.5790, 12.5575]]
  - id: 1476
    speed_mps: 225.2
    altitude_m: 9895
    start_time_s: 217.1
    waypoints: [[48.9794, 19.0305], [48.4715, 17.1284], [49.4822, 15.7564], [50.8300, 15.5622]]
  - id: 1477
    speed_mps: 207.1
    altitude_m: 7218
    start_time_s: 1130.3
    waypoints: [[47.0021, 11.1302], [48.7602, 17.2834]]
  - id: 1478
    speed_mps: 248.1
    altitude_m: 11124
    start_time_s: 671.3
    waypoints: [[49.2628, 20.8453], [44.5432, 18.2829]]
  - id: 1479
    speed_mps: 226.7
    altitude_m: 11045
    start_time_s: 1430.5
    waypoints: [[45.9405, 21.3768], [45.9384, 19.9635], [44.9584, 20.0688], [44.2215, 20.9822]]
  - id: 1480
    speed_mps: 233.1
    altitude_m: 7551
    start_time_s: -140.9
    waypoints: [[50.1187, 18.5249], [48.6478, 17.7723], [49.0793, 15.5087], [50.6070, 15.1002]]
  - id: 1481
    speed_mps: 202.1
    altitude_m: 6420
    start_time_s: 965.0
    waypoints: [[49.9370, 7.7664], [49.0985, 9.6124], [47.7523, 10.4743], [47.1392, 8.5107]]
  - id: 1482
    speed_mps: 242.9
    altitude_m: 8609
    start_time_s: 612.9
    waypoints: [[45.0319, 9.5727], [46.0105, 10.8447], [47.3052, 10.4440], [48.1809, 8.9680], [49.3697, 9.8510]]
  - id: 1483
    speed_mps: 227.9
    altitude_m: 9494
    start_time_s: -754.4
    waypoints: [[45.4610, 19.5718], [46.0674, 19.8003], [46.2889, 20.6474], [46.8883, 20.3794], [47.3544, 20.9956], [47.4602, 21.9087]]
  - id: 1484
    speed_mps: 227.2
    altitude_m: 7922
    start_time_s: -181.8
    waypoints: [[47.2575, 14.9881], [47.0373, 12.6473], [45.5554, 11.7471], [46.2642, 9.6740]]
  - id: 1485
    speed_mps: 208.7
    altitude_m: 7963
    start_time_s: -147.9
    waypoints: [[49.0752, 18.0378], [48.5592, 18.9130], [47.8425, 18.4765], [47.4578, 17.4804], [47.9172, 16.5560], [47.2298, 16.0304]]
  - id: 1486
    speed_mps: 208.4
    altitude_m: 9094
    start_time_s: 899.1
    waypoints: [[47.9589, 20.1490], [45.8050, 14.9986]]
  - id: 1487
    speed_mps: 225.9
    altitude_m: 8539
    start_time_s: -771.3
    waypoints: [[46.6278, 11.7093], [46.7144, 19.3222]]
  - id: 1488
    speed_mps: 213.6
    altitude_m: 11502
    start_time_s: 1274.4
    waypoints: [[48.4043, 14.3724], [49.1634, 9.1521]]
  - id: 1489
    speed_mps: 214.8
    altitude_m: 9538
    start_time_s: -572.0
    waypoints: [[50.1751, 9.4261], [47.3933, 9.7158]]
  - id: 1490
    speed_mps: 259.0
    altitude_m: 8188
    start_time_s: -825.4
    waypoints: [[50.1277, 12.2956], [46.0815, 13.1931]]
  - id: 1491
    speed_mps: 244.8
    altitude_m: 10804
    start_time_s: -38.8
    waypoints: [[44.5075, 19.1235], [46.8880, 15.1473]]
  - id: 1492
    speed_mps: 207.5
    altitude_m: 8170
    start_time_s: 1005.4
    waypoints: [[49.2591, 14.2900], [47.2761, 20.2495]]
  - id: 1493
    speed_mps: 240.0
    altitude_m: 7898
    start_time_s: -671.8
    waypoints: [[44.1439, 16.8312], [49.5117, 16.4236]]
  - id: 1494
    speed_mps: 230.6
    altitude_m: 6265
    start_time_s: -694.1
    waypoints: [[47.5654, 19.4246], [47.7452, 15.0858]]
  - id: 1495
    speed_mps: 229.8
    altitude_m: 8728
    start_time_s: 772.7
    waypoints: [[46.5137, 18.3346], [45.4869, 13.3537]]
  - id: 1496
    speed_mps: 251.3
    altitude_m: 6056
    start_time_s: -506.7
    waypoints: [[47.7557, 21.0520], [49.6729, 16.4948]]
  - id: 1497
    speed_mps: 215.2
    altitude_m: 10681
    start_time_s: -654.1
    waypoints: [[45.8189, 17.9198], [46.8197, 14.1686]]
  - id: 1498
    speed_mps: 252.6
    altitude_m: 6654
    start_time_s: -883.0
    waypoints: [[44.7193, 15.1697], [48.1734, 15.0814]]
  - id: 1499
    speed_mps: 207.0
    altitude_m: 11355
    start_time_s: -102.7
    waypoints: [[47.3549, 16.2543], [44.2367, 15.0830]]
  - id: 1500
    speed_mps: 224.7
    altitude_m: 8180
    start_time_s: 543.4
    waypoints: [[44.9949, 10.4386], [47.5806, 16.1852]]
  - id: 1501
    speed_mps: 217.4
    altitude_m: 7979
    start_time_s: -31.6
    waypoints: [[48.5090, 8.4279], [47.1004, 15.2309]]
  - id: 1502
    speed_mps: 201.2
    altitude_m: 11976
    start_time_s: 401.0
    waypoints: [[50.1801, 18.4171], [49.5528, 17.6537], [49.2698, 16.5080], [49.4056, 15.3023], [48.6318, 15.0094]]
  - id: 1503
    speed_mps: 243.1
    altitude_m: 8077
    start_time_s: 1261.6
    waypoints: [[51.0781, 13.2536], [46.4477, 13.5241]]
  - id: 1504
    speed_mps: 219.1
    altitude_m: 8489
    start_time_s: 634.3
    waypoints: [[48.9362, 18.8045], [48.1394, 17.9675], [47.1701, 17.8945], [47.0172, 19.3024]]
  - id: 1505
    speed_mps: 236.3
    altitude_m: 7151
    start_time_s: -374.0
    waypoints: [[50.4946, 12.2885], [46.5305, 10.7865]]
  - id: 1506
    speed_mps: 233.5
    altitude_m: 6206
    start_time_s: -22.2
    waypoints: [[48.7105, 11.3677], [43.2655, 10.8258]]
  - id: 1507
    speed_mps: 234.6
    altitude_m: 7628
    start_time_s: -380.9
    waypoints: [[49.1931, 14.7322], [48.0639, 15.1569], [47.0658, 14.2707], [47.1266, 12.5638]]
  - id: 1508
    speed_mps: 242.8
    altitude_m: 7230
    start_time_s: -454.5
    waypoints: [[47.3207, 14.0858], [50.0038, 17.1559]]
  - id: 1509
    speed_mps: 251.5
    altitude_m: 9904
    start_time_s: -793.1
    waypoints: [[44.0964, 17.6795], [47.9065, 12.3799]]
  - id: 1510
    speed_mps: 222.6
    altitude_m: 11428
    start_time_s: 51.9
    waypoints: [[48.7850, 9.8688], [46.3853, 12.9559]]
  - id: 1511
    speed_mps: 206.6
    altitude_m: 8321
    start_time_s: -898.5
    waypoints: [[49.9810, 10.2866], [46.5384, 7.5027]]
  - id: 1512
    speed_mps: 219.0
    altitude_m: 11153
    start_time_s: 155.1
    waypoints: [[47.9654, 15.5483], [43.7264, 19.2117]]
  - id: 1513
    speed_mps: 255.6
    altitude_m: 8135
    start_time_s: -648.3
    waypoints: [[47.2967, 13.0235], [45.8512, 17.8506]]
  - id: 1514
    speed_mps: 228.4
    altitude_m: 10446
    start_time_s: -597.2
    waypoints: [[46.4012, 11.2610], [50.5244, 8.4367]]
  - id: 1515
    speed_mps: 236.1
    altitude_m: 8557
    start_time_s: -156.6
    waypoints: [[47.3490, 13.0147], [45.7329, 5.6524]]
  - id: 1516
    speed_mps: 249.3
    altitude_m: 6118
    start_time_s: -495.7
    waypoints: [[50.2533, 11.7991], [49.2522, 12.0591], [49.2145, 13.6126], [49.8336, 14.8518], [49.1122, 15.9508]]
  - id: 1517
    speed_mps: 222.0
    altitude_m: 6502
    start_time_s: 1028.7
    waypoints: [[45.3673, 18.2793], [47.5990, 14.1314]]
  - id: 1518
    speed_mps: 256.4
    altitude_m: 10164
    start_time_s: 899.4
    waypoints: [[48.0756, 15.8028], [47.9651, 24.0624]]
  - id: 1519
    speed_mps: 245.4
    altitude_m: 7893
    start_time_s: 598.0
    waypoints: [[49.3837, 16.3368], [47.4956, 20.7755]]
  - id: 1520
    speed_mps: 200.6
    altitude_m: 9015
    start_time_s: -480.4
    waypoints: [[49.4770, 14.3047], [47.7986, 9.9591]]
  - id: 1521
    speed_mps: 242.7
    altitude_m: 8832
    start_time_s: -657.3
    waypoints: [[44.3540, 17.5669], [48.7435, 16.0053]]
  - id: 1522
    speed_mps: 229.9
    altitude_m: 6479
    start_time_s: -118.4
    waypoints: [[48.2880, 14.7430], [48.0892, 12.3932], [49.4478, 11.1719], [51.0265, 11.2207]]
  - id: 1523
    speed_mps: 234.5
    altitude_m: 10312
    start_time_s: 133.2
    waypoints: [[47.6720, 17.0341], [46.9896, 16.3579], [47.0397, 15.1546], [46.4860, 14.2678], [45.6780, 14.4852]]
  - id: 1524
    speed_mps: 248.4
    altitude_m: 11179
    start_time_s: 1107.3
    waypoints: [[47.3825, 17.3594], [50.0830, 12.2497]]
  - id: 1525
    speed_mps: 200.1
    altitude_m: 8538
    start_time_s: 240.4
    waypoints: [[47.0103, 18.0293], [47.3030, 19.5633], [46.2604, 19.9935], [45.2363, 19.4869]]
  - id: 1526
    speed_mps: 215.9
    altitude_m: 8741
    start_time_s: -500.0
    waypoints: [[47.3397, 20.7979], [46.6473, 19.4143], [47.0811, 17.8243], [46.8356, 16.1475]]
  - id: 1527
    speed_mps: 203.7
    altitude_m: 9630
    start_time_s: 1413.3
    waypoints: [[45.5808, 16.2085], [46.0413, 21.8360]]
  - id: 1528
    speed_mps: 214.3
    altitude_m: 8807
    start_time_s: -837.2
    waypoints: [[49.3371, 17.5976], [48.2448, 12.2728]]
  - id: 1529
    speed_mps: 255.2
    altitude_m: 7506
    start_time_s: -218.8
    waypoints: [[46.2354, 15.1637], [49.5240, 15.5482]]
  - id: 1530
    speed_mps: 258.5
    altitude_m: 9525
    start_time_s: 437.1
    waypoints: [[45.5621, 15.2919], [45.8067, 9.8306]]
  - id: 1531
    speed_mps: 225.0
    altitude_m: 10804
    start_time_s: 873.4
    waypoints: [[48.4071, 12.6765], [44.7091, 16.3525]]
  - id: 1532
    speed_mps: 259.5
    altitude_m: 9875
    start_time_s: 394.0
    waypoints: [[45.3858, 19.6396], [49.8350, 16.1272]]
  - id: 1533
    speed_mps: 213.8
    altitude_m: 9984
    start_time_s: 749.5
    waypoints: [[48.7555, 16.2787], [46.7522, 13.0509]]
  - id: 1534
    speed_mps: 250.3
    altitude_m: 8078
    start_time_s: 1498.4
    waypoints: [[47.4659, 16.2850], [47.4397, 14.6069], [46.8268, 13.2025], [47.0243, 11.5659], [47.8537, 10.4204]]
  - id: 1535
    speed_mps: 233.2
    altitude_m: 9935
    start_time_s: 197.4
    waypoints: [[48.4442, 19.9564], [48.9641, 13.7510]]
  - id: 1536
    speed_mps: 228.6
    altitude_m: 9729
    start_time_s: -486.2
    waypoints: [[48.4212, 11.1274], [48.5538, 6.7846]]
  - id: 1537
    speed_mps: 254.8
    altitude_m: 8614
    start_time_s: -293.9
    waypoints: [[48.7237, 22.5063], [49.0902, 14.6960]]
  - id: 1538
    speed_mps: 209.2
    altitude_m: 10186
    start_time_s: 971.9
    waypoints: [[50.3373, 12.8280], [47.4930, 18.3524]]
  - id: 1539
    speed_mps: 229.1
    altitude_m: 7752
    start_time_s: 746.7
    waypoints: [[44.5081, 16.8088], [46.9925, 13.6144]]
  - id: 1540
    speed_mps: 208.5
    altitude_m: 7553
    start_time_s: -189.1
    waypoints: [[50.0780, 16.7827], [47.1693, 20.4582]]
  - id: 1541
    speed_mps: 253.9
    altitude_m: 7101
    start_time_s: 1253.4
    waypoints: [[43.6662, 14.5730], [44.9568, 14.9205], [46.0421, 13.8629], [47.3562, 13.8919], [48.2541, 12.4628]]
  - id: 1542
    speed_mps: 248.8
    altitude_m: 6757
    start_time_s: 1212.4
    waypoints: [[44.5959, 17.4536], [48.2354, 20.7648]]
  - id: 1543
    speed_mps: 229.4
    altitude_m: 8201
    start_time_s: 215.2
    waypoints: [[47.0052, 10.3243], [49.7642, 7.1703]]
  - id: 1544
    speed_mps: 212.4
    altitude_m: 7902
    start_time_s: -282.5
    waypoints: [[46.9244, 13.3915], [44.8158, 18.1343]]
  - id: 1545
    speed_mps: 247.7
    altitude_m: 10067
    start_time_s: 796.4
    waypoints: [[46.3497, 18.3675], [50.9251, 20.0256]]
  - id: 1546
    speed_mps: 240.4
    altitude_m: 7744
    start_time_s: 465.5
    waypoints: [[43.9305, 20.2298], [44.6645, 19.2833], [44.2462, 18.0125], [43.2905, 18.4145], [42.3849, 17.8400], [41.4435, 18.2886]]
  - id: 1547
    speed_mps: 250.5
    altitude_m: 7209
    start_time_s: 476.5
    waypoints: [[50.0829, 18.5113], [45.1403, 16.0830]]
  - id: 1548
    speed_mps: 206.6
    altitude_m: 6552
    start_time_s: 1106.1
    waypoints: [[46.3675, 16.4514], [48.6763, 19.0278]]
  - id: 1549
    speed_mps: 236.8
    altitude_m: 6143
    start_time_s: 775.8
    waypoints: [[48.8434, 17.8173], [48.5385, 12.4852]]
  - id: 1550
    speed_mps: 238.7
    altitude_m: 11633
    start_time_s: 1151.1
    waypoints: [[44.8794, 17.0882], [48.7196, 22.1366]]
  - id: 1551
    speed_mps: 204.1
    altitude_m: 11013
    start_time_s: -851.2
    waypoints: [[47.7705, 20.0419], [47.5421, 19.3347], [47.8045, 18.6537], [48.3204, 18.8235], [48.6246, 18.1720], [48.4337, 17.4282]]
  - id: 1552
    speed_mps: 216.2
    altitude_m: 10012
    start_time_s: 912.3
    waypoints: [[49.5463, 16.8459], [46.5274, 17.4734]]
  - id: 1553
    speed_mps: 212.5
    altitude_m: 6189
    start_time_s: 0.8
    waypoints: [[45.5946, 17.0645], [46.5749, 13.3736]]
  - id: 1554
    speed_mps: 206.7
    altitude_m: 10436
    start_time_s: 1271.9
    waypoints: [[46.9044, 11.4947], [48.2693, 7.5842]]
  - id: 1555
    speed_mps: 208.3
    altitude_m: 10018
    start_time_s: -404.1
    waypoints: [[47.3436, 8.8021], [49.2172, 11.7006]]
  - id: 1556
    speed_mps: 234.5
    altitude_m: 10607
    start_time_s: -317.1
    waypoints: [[47.7145, 21.3700], [47.5756, 20.0148], [48.1989, 18.9985], [49.0236, 19.6272], [48.6462, 20.9077], [47.7658, 21.3263]]
  - id: 1557
    speed_mps: 202.1
    altitude_m: 11354
    start_time_s: -438.3
    waypoints: [[45.2456, 12.1795], [46.4130, 12.4580], [46.8280, 10.8442], [45.9853, 9.6391]]
  - id: 1558
    speed_mps: 239.6
    altitude_m: 11506
    start_time_s: -69.9
    waypoints: [[50.3304, 9.9315], [45.6765, 9.0002]]
  - id: 1559
    speed_mps: 209.6
    altitude_m: 11071
    start_time_s: -533.8
    waypoints: [[45.1902, 19.3165], [47.7222, 16.0374]]
  - id: 1560
    speed_mps: 223.0
    altitude_m: 7224
    start_time_s: -699.8
    waypoints: [[47.0676, 8.5406], [44.9697, 12.9613]]
  - id: 1561
    speed_mps: 232.3
    altitude_m: 9893
    start_time_s: 131.5
    waypoints: [[45.0637, 8.3480], [49.4376, 10.6542]]
  - id: 1562
    speed_mps: 216.6
    altitude_m: 6679
    start_time_s: 869.1
    waypoints: [[45.9461, 11.2529], [45.8627, 12.8706], [46.9625, 13.2397], [47.1217, 14.8796]]
  - id: 1563
    speed_mps: 240.5
    altitude_m: 10694
    start_time_s: 796.6
    waypoints: [[45.6161, 12.5195], [49.6805, 12.5378]]
  - id: 1564
    speed_mps: 212.9
    altitude_m: 6189
    start_time_s: 287.6
    waypoints: [[48.6265, 17.4706], [44.9355, 13.7288]]
  - id: 1565
    speed_mps: 228.9
    altitude_m: 11349
    start_time_s: -241.2
    waypoints: [[44.0591, 19.3294], [47.5776, 14.2499]]
  - id: 1566
    speed_mps: 232.2
    altitude_m: 10576
    start_time_s: -690.1
    waypoints: [[48.3154, 11.4970], [48.8248, 17.2539]]
  - id: 1567
    speed_mps: 207.5
    altitude_m: 10236
    start_time_s: -348.0
    waypoints: [[47.1410, 10.8901], [48.0854, 11.1937], [48.9045, 10.4199], [49.1354, 8.9891], [50.1017, 8.9991]]
  - id: 1568
    speed_mps: 214.6
    altitude_m: 6259
    start_time_s: -671.2
    waypoints: [[45.5348, 13.0143], [45.6458, 12.1558], [46.2491, 12.0173], [46.6372, 11.3326], [47.2185, 11.6078], [47.7306, 11.1149]]
  - id: 1569
    speed_mps: 212.7
    altitude_m: 11794
    start_time_s: 698.8
    waypoints: [[47.1088, 11.4287], [44.5473, 15.6424]]
  - id: 1570
    speed_mps: 200.2
    altitude_m: 11618
    start_time_s: 1132.8
    waypoints: [[47.2688, 10.1621], [44.2051, 10.4124]]
  - id: 1571
    speed_mps: 220.7
    altitude_m: 7306
    start_time_s: -201.3
    waypoints: [[45.9177, 18.1065], [48.3349, 13.2658]]
  - id: 1572
    speed_mps: 217.1
    altitude_m: 9829
    start_time_s: 1467.3
    waypoints: [[47.3694, 13.3083], [50.2027, 8.8713]]
  - id: 1573
    speed_mps: 218.4
    altitude_m: 8707
    start_time_s: 870.3
    waypoints: [[48.8769, 15.1056], [48.7456, 10.6181]]
  - id: 1574
    speed_mps: 228.3
    altitude_m: 6249
    start_time_s: 1264.2
    waypoints: [[47.8497, 13.5173], [46.4202, 20.4718]]
  - id: 1575
    speed_mps: 239.4
    altitude_m: 9740
    start_time_s: 262.3
    waypoints: [[46.5108, 8.6179], [45.3530, 13.4791]]
  - id: 1576
    speed_mps: 246.9
    altitude_m: 8383
    start_time_s: 91.5
    waypoints: [[49.0165, 16.7808], [47.9011, 9.1243]]
  - id: 1577
    speed_mps: 236.5
    altitude_m: 11684
    start_time_s: -784.7
    waypoints: [[46.8802, 14.7351], [47.1622, 19.4306]]
  - id: 1578
    speed_mps: 256.2
    altitude_m: 7254
    start_time_s: 1293.7
    waypoints: [[49.6187, 16.3666], [48.3552, 20.9991]]
  - id: 1579
    speed_mps: 207.2
    altitude_m: 10138
    start_time_s: 892.3
    waypoints: [[45.7050, 21.4558], [45.8457, 20.1397], [46.7582, 20.3893], [47.0995, 19.1245]]
  - id: 1580
    speed_mps: 245.7
    altitude_m: 7553
    start_time_s: 940.0
    waypoints: [[47.0474, 10.9732], [47.5244, 11.6763], [47.1317, 12.4855], [47.1312, 13.4770], [46.5672, 14.0180], [45.9031, 13.8476]]
  - id: 1581
    speed_mps: 249.2
    altitude_m: 9071
    start_time_s: -420.7
    waypoints: [[47.4164, 13.7172], [48.8117, 20.8436]]
  - id: 1582
    speed_mps: 203.2
    altitude_m: 6800
    start_time_s: 1152.9
    waypoints: [[48.5601, 8.7923], [47.6088, 8.7288], [47.0934, 9.9109], [47.7978, 10.8586], [48.4569, 9.8288]]
  - id: 1583
    speed_mps: 219.5
    altitude_m: 11650
    start_time_s: 1093.0
    waypoints: [[48.3505, 15.9447], [48.5540, 11.2978]]
  - id: 1584
    speed_mps: 250.2
    altitude_m: 9644
    start_time_s: -706.3
    waypoints: [[45.9409, 10.2253], [45.7192, 15.3110]]
  - id: 1585
    speed_mps: 201.2
    altitude_m: 11497
    start_time_s: 1228.2
    waypoints: [[44.9835, 14.0660], [47.2846, 17.5646]]
  - id: 1586
    speed_mps: 213.6
    altitude_m: 10258
    start_time_s: 320.6
    waypoints: [[46.4174, 9.2936], [47.9724, 12.6146]]
  - id: 1587
    speed_mps: 207.4
    altitude_m: 10188
    start_time_s: 381.0
    waypoints: [[47.7311, 14.5850], [45.1740, 18.2412]]
  - id: 1588
    speed_mps: 219.2
    altitude_m: 8783
    start_time_s: 637.2
    waypoints: [[46.2889, 17.8549], [47.2008, 23.1159]]
  - id: 1589
    speed_mps: 213.6
    altitude_m: 6187
    start_time_s: -493.0
    waypoints: [[44.2525, 10.6901], [47.9228, 10.9981]]
  - id: 1590
    speed_mps: 251.2
    altitude_m: 6215
    start_time_s: -181.1
    waypoints: [[49.7130, 11.1913], [46.6751, 9.7726]]
  - id: 1591
    speed_mps: 203.3
    altitude_m: 8499
    start_time_s: 302.0
    waypoints: [[49.4273, 12.4491], [45.9831, 12.6322]]
  - id: 1592
    speed_mps: 253.4
    altitude_m: 11640
    start_time_s: 1108.0
    waypoints: [[45.1196, 9.8806], [46.3615, 10.7257], [46.9668, 8.9271], [45.7694, 7.9482], [46.3746, 6.1689]]
  - id: 1593
    speed_mps: 240.9
    altitude_m: 9617
    start_time_s: 1252.9
    waypoints: [[48.3706, 13.3686], [47.3440, 5.4110]]
  - id: 1594
    speed_mps: 228.1
    altitude_m: 11065
    start_time_s: 4.1
    waypoints: [[45.0960, 15.5411], [45.9329, 16.7352], [45.2395, 18.1055], [44.0695, 17.8569]]
  - id: 1595
    speed_mps: 245.8
    altitude_m: 7011
    start_time_s: 97.8
    waypoints: [[49.4204, 18.8210], [47.2256, 14.8225]]
  - id: 1596
    speed_mps: 202.0
    altitude_m: 8855
    start_time_s: -291.9
    waypoints: [[49.7826, 9.0397], [46.5821, 8.6973]]
  - id: 1597
    speed_mps: 243.2
    altitude_m: 8616
    start_time_s: -750.0
    waypoints: [[47.7553, 24.3913], [48.8254, 16.3677]]
  - id: 1598
    speed_mps: 205.2
    altitude_m: 9209
    start_time_s: 1065.1
    waypoints: [[50.2972, 14.0000], [47.5882, 19.2211]]
  - id: 1599
    speed_mps: 243.9
    altitude_m: 7406
    start_time_s: -879.7
    waypoints: [[48.6308, 13.8168], [48.2684, 20.2051]]
  - id: 1600
    speed_mps: 222.6
    altitude_m: 6781
    start_time_s: -812.4
    waypoints: [[47.5127, 12.4297], [48.4118, 8.3116]]
  - id: 1601
    speed_mps: 254.1
    altitude_m: 7471
    start_time_s: 240.9
    waypoints: [[49.7649, 15.5030], [47.7964, 23.2663]]
  - id: 1602
    speed_mps: 237.9
    altitude_m: 9280
    start_time_s: 1474.7
    waypoints: [[49.7745, 20.4965], [48.7711, 19.9792], [48.9462, 18.3922], [49.9682, 17.9675], [50.3634, 19.5008]]
  - id: 1603
    speed_mps: 233.9
    altitude_m: 8461
    start_time_s: -882.7
    waypoints: [[49.4951, 11.0115], [46.3680, 12.7067]]
  - id: 1604
    speed_mps: 223.9
    altitude_m: 8471
    start_time_s: -847.2
    waypoints: [[48.7161, 15.9989], [48.9966, 22.2932]]
  - id: 1605
    speed_mps: 256.4
    altitude_m: 11891
    start_time_s: 63.8
    waypoints: [[46.2192, 20.7008], [46.9757, 12.1968]]
  - id: 1606
    speed_mps: 253.5
    altitude_m: 10500
    start_time_s: -724.7
    waypoints: [[46.2102, 18.4855], [50.2596, 22.4965]]
  - id: 1607
    speed_mps: 259.7
    altitude_m: 6450
    start_time_s: -144.6
    waypoints: [[49.0886, 17.5695], [47.8265, 12.3185]]
  - id: 1608
    speed_mps: 231.0
    altitude_m: 10074
    start_time_s: 190.3
    waypoints: [[50.0480, 7.0809], [47.5492, 13.1337]]
  - id: 1609
    speed_mps: 247.5
    altitude_m: 6953
    start_time_s: -365.4
    waypoints: [[44.1961, 14.3402], [48.0383, 17.5966]]
  - id: 1610
    speed_mps: 200.0
    altitude_m: 10389
    start_time_s: -6.4
    waypoints: [[48.6022, 11.6760], [47.9486, 17.0193]]
  - id: 1611
    speed_mps: 213.0
    altitude_m: 7695
    start_time_s: -383.2
    waypoints: [[46.4723, 14.8237], [47.0556, 13.7069], [47.9996, 13.9803], [48.6685, 15.0203]]
  - id: 1612
    speed_mps: 228.9
    altitude_m: 8927
    start_time_s: -378.6
    waypoints: [[48.1950, 15.6882], [44.2395, 11.0741]]
  - id: 1613
    speed_mps: 234.8
    altitude_m: 6566
    start_time_s: 1394.3
    waypoints: [[49.3757, 18.7768], [49.0181, 16.1662], [49.9756, 13.9238], [51.6728, 13.2960]]
  - id: 1614
    speed_mps: 228.7
    altitude_m: 7800
    start_time_s: 3.3
    waypoints: [[45.6625, 14.8175], [50.2475, 11.0386]]
  - id: 1615
    speed_mps: 203.6
    altitude_m: 9227
    start_time_s: 1081.9
    waypoints: [[46.7159, 10.4449], [49.8051, 12.5073]]
  - id: 1616
    speed_mps: 254.9
    altitude_m: 9704
    start_time_s: 582.7
    waypoints: [[47.2686, 13.0948], [50.6029, 14.0153]]
  - id: 1617
    speed_mps: 232.2
    altitude_m: 8866
    start_time_s: -651.5
    waypoints: [[45.5922, 11.2875], [49.6063, 12.0855]]
  - id: 1618
    speed_mps: 220.1
    altitude_m: 10969
    start_time_s: -233.5
    waypoints: [[49.0742, 15.6521], [46.5016, 13.0708]]
  - id: 1619
    speed_mps: 231.1
    altitude_m: 9721
    start_time_s: 1034.7
    waypoints: [[47.9400, 20.8102], [47.2978, 19.0600], [48.1360, 17.5000], [49.4581, 17.8589]]
  - id: 1620
    speed_mps: 207.8
    altitude_m: 8130
    start_time_s: 269.7
    waypoints: [[48.2363, 11.8655], [44.4505, 8.9849]]
  - id: 1621
    speed_mps: 236.0
    altitude_m: 9012
    start_time_s: -896.9
    waypoints: [[44.2004, 15.5292], [47.8229, 11.4893]]
  - id: 1622
    speed_mps: 201.1
    altitude_m: 6392
    start_time_s: 794.2
    waypoints: [[46.8247, 13.6257], [49.0844, 10.0583]]
  - id: 1623
    speed_mps: 224.4
    altitude_m: 7587
    start_time_s: 1447.6
    waypoints: [[49.3654, 13.4216], [45.5239, 9.9883]]
  - id: 1624
    speed_mps: 210.0
    altitude_m: 10392
    start_time_s: 305.9
    waypoints: [[48.1642, 21.6157], [47.3101, 17.6099]]
  - id: 1625
    speed_mps: 213.4
    altitude_m: 9079
    start_time_s: -57.1
    waypoints: [[46.0192, 11.6969], [47.1025, 18.7356]]
  - id: 1626
    speed_mps: 203.6
    altitude_m: 10033
    start_time_s: -281.4
    waypoints: [[48.6687, 19.4939], [47.7287, 19.5036], [46.9513, 20.2838], [46.3120, 19.2801]]
  - id: 1627
    speed_mps: 221.7
    altitude_m: 11225
    start_time_s: -277.3
    waypoints: [[47.4005, 13.5759], [47.4039, 12.1608], [46.4464, 12.1227], [45.8553, 13.2108], [44.9941, 12.6133], [44.1666, 13.2904]]
  - id: 1628
    speed_mps: 250.5
    altitude_m: 8645
    start_time_s: -447.6
    waypoints: [[49.0992, 17.6910], [47.1816, 12.5676]]
  - id: 1629
    speed_mps: 209.3
    altitude_m: 10051
    start_time_s: -863.1
    waypoints: [[47.9199, 7.8033], [48.3214, 9.7778], [47.6346, 11.5623], [46.4043, 12.4721]]
  - id: 1630
    speed_mps: 227.1
    altitude_m: 10133
    start_time_s: -242.5
    waypoints: [[45.0634, 17.4351], [49.3626, 15.1639]]
  - id: 1631
    speed_mps: 219.5
    altitude_m: 7030
    start_time_s: 715.3
    waypoints: [[47.7805, 17.6601], [46.0800, 12.9651]]
  - id: 1632
    speed_mps: 259.7
    altitude_m: 10675
    start_time_s: 935.1
    waypoints: [[47.3484, 18.0552], [44.5018, 14.2403]]
  - id: 1633
    speed_mps: 202.1
    altitude_m: 8449
    start_time_s: -453.2
    waypoints: [[47.9047, 20.1145], [45.9441, 16.6534]]
  - id: 1634
    speed_mps: 210.3
    altitude_m: 11925
    start_time_s: 1064.4
    waypoints: [[47.7945, 11.6462], [47.5742, 15.9209]]
  - id: 1635
    speed_mps: 230.0
    altitude_m: 8529
    start_time_s: 835.0
    waypoints: [[45.2450, 15.6239], [46.6532, 19.6801]]
  - id: 1636
    speed_mps: 209.3
    altitude_m: 8187
    start_time_s: -837.5
    waypoints: [[46.8257, 14.3403], [46.3169, 15.6570], [45.4490, 14.8381], [45.9145, 13.5095]]
  - id: 1637
    speed_mps: 238.7
    altitude_m: 8106
    start_time_s: -604.2
    waypoints: [[44.9631, 20.4186], [46.1750, 19.2260], [45.8868, 17.1473], [44.4245, 16.9114]]
  - id: 1638
    speed_mps: 225.1
    altitude_m: 6006
    start_time_s: 269.7
    waypoints: [[45.0306, 9.7930], [48.5113, 15.3283]]
  - id: 1639
    speed_mps: 222.4
    altitude_m: 7253
    start_time_s: -191.9
    waypoints: [[49.5969, 9.7413], [49.1653, 10.3531], [49.5427, 11.0439], [50.1231, 11.1835], [50.6434, 10.7564], [50.7024, 9.8344]]
  - id: 1640
    speed_mps: 256.4
    altitude_m: 8284
    start_time_s: 1440.1
    waypoints: [[47.2421, 6.5850], [45.9799, 10.9593]]
  - id: 1641
    speed_mps: 228.8
    altitude_m: 8794
    start_time_s: 534.4
    waypoints: [[49.1829, 12.6178], [46.1303, 18.6513]]
  - id: 1642
    speed_mps: 201.8
    altitude_m: 6795
    start_time_s: 1037.1
    waypoints: [[46.7315, 18.8136], [49.1234, 17.2135]]
  - id: 1643
    speed_mps: 230.8
    altitude_m: 6573
    start_time_s: -797.8
    waypoints: [[45.5871, 13.1395], [46.4106, 5.5334]]
  - id: 1644
    speed_mps: 221.2
    altitude_m: 7839
    start_time_s: -806.2
    waypoints: [[47.6136, 13.1645], [47.9453, 11.4897], [46.9351, 10.6073], [47.5961, 9.1788]]
  - id: 1645
    speed_mps: 204.4
    altitude_m: 11910
    start_time_s: -868.9
    waypoints: [[46.8583, 11.8528], [45.0764, 15.4659]]
  - id: 1646
    speed_mps: 209.2
    altitude_m: 8679
    start_time_s: 1236.7
    waypoints: [[50.3884, 19.1565], [47.0655, 20.4448]]
  - id: 1647
    speed_mps: 200.4
    altitude_m: 7537
    start_time_s: 1152.7
    waypoints: [[44.7343, 9.8359], [48.4819, 10.7467]]
  - id: 1648
    speed_mps: 258.7
    altitude_m: 6768
    start_time_s: -543.6
    waypoints: [[46.8096, 10.3795], [49.4761, 15.7650]]
  - id: 1649
    speed_mps: 246.9
    altitude_m: 9349
    start_time_s: 498.9
    waypoints: [[46.4000, 13.6036], [51.5462, 15.7705]]
  - id: 1650
    speed_mps: 231.1
    altitude_m: 6832
    start_time_s: 109.3
    waypoints: [[46.7119, 16.5595], [44.7247, 10.5510]]
  - id: 1651
    speed_mps: 241.8
    altitude_m: 10438
    start_time_s: 682.7
    waypoints: [[45.7399, 11.4173], [45.9890, 6.0358]]
  - id: 1652
    speed_mps: 259.0
    altitude_m: 8115
    start_time_s: 1454.8
    waypoints: [[48.8581, 13.7695], [48.9168, 15.1282], [48.4940, 16.3241], [47.6114, 16.0990], [47.6072, 14.7710]]
  - id: 1653
    speed_mps: 223.8
    altitude_m: 10013
    start_time_s: -666.4
    waypoints: [[48.0432, 11.3664], [45.5783, 8.1588]]
  - id: 1654
    speed_mps: 208.9
    altitude_m: 9243
    start_time_s: -522.1
    waypoints: [[47.7261, 8.0134], [44.8029, 13.5371]]
  - id: 1655
    speed_mps: 200.4
    altitude_m: 11515
    start_time_s: -23.3
    waypoints: [[48.5637, 8.1300], [45.9415, 11.6027]]
  - id: 1656
    speed_mps: 256.6
    altitude_m: 7875
    start_time_s: 1381.3
    waypoints: [[46.5326, 16.5313], [49.3941, 13.9099]]
  - id: 1657
    speed_mps: 204.0
    altitude_m: 8039
    start_time_s: 780.8
    waypoints: [[44.9121, 8.9322], [48.1287, 13.9340]]
  - id: 1658
    speed_mps: 243.6
    altitude_m: 11808
    start_time_s: -533.2
    waypoints: [[46.4413, 16.5202], [49.1792, 11.9586]]
  - id: 1659
    speed_mps: 259.6
    altitude_m: 10675
    start_time_s: -461.2
    waypoints: [[50.6945, 21.0132], [46.9677, 18.8256]]
  - id: 1660
    speed_mps: 250.7
    altitude_m: 8880
    start_time_s: 118.0
    waypoints: [[50.4557, 15.1209], [46.0063, 16.8267]]
  - id: 1661
    speed_mps: 259.8
    altitude_m: 9857
    start_time_s: -563.8
    waypoints: [[47.7003, 9.3614], [45.0750, 15.2827]]
  - id: 1662
    speed_mps: 229.3
    altitude_m: 8050
    start_time_s: 1092.9
    waypoints: [[45.3171, 15.6391], [48.6079, 13.8474]]
  - id: 1663
    speed_mps: 214.7
    altitude_m: 8561
    start_time_s: -651.3
    waypoints: [[47.0330, 8.3571], [50.6112, 9.9631]]
  - id: 1664
    speed_mps: 255.1
    altitude_m: 11204
    start_time_s: 673.6
    waypoints: [[49.7922, 19.6728], [46.2742, 16.2963]]
  - id: 1665
    speed_mps: 247.0
    altitude_m: 8521
    start_time_s: 455.9
    waypoints: [[48.0518, 11.2076], [44.5898, 17.2201]]
  - id: 1666
    speed_mps: 253.0
    altitude_m: 6747
    start_time_s: 913.9
    waypoints: [[46.2190, 22.4474], [46.1833, 17.3767]]
  - id: 1667
    speed_mps: 220.2
    altitude_m: 8442
    start_time_s: 634.2
    waypoints: [[47.6406, 13.9788], [44.8698, 15.8861]]
  - id: 1668
    speed_mps: 247.9
    altitude_m: 6790
    start_time_s: 919.4
    waypoints: [[43.8435, 15.8588], [48.9626, 17.5665]]
  - id: 1669
    speed_mps: 224.3
    altitude_m: 7411
    start_time_s: -279.2
    waypoints: [[46.1096, 16.7390], [47.8996, 9.5308]]
  - id: 1670
    speed_mps: 258.2
    altitude_m: 8792
    start_time_s: 23.8
    waypoints: [[49.4208, 14.3257], [45.9806, 9.6614]]
  - id: 1671
    speed_mps: 227.6
    altitude_m: 11540
    start_time_s: 235.3
    waypoints: [[48.0930, 10.2154], [44.5775, 13.5643]]
  - id: 1672
    speed_mps: 257.9
    altitude_m: 11743
    start_time_s: 458.4
    waypoints: [[45.1128, 12.1022], [48.7508, 11.6748]]
  - id: 1673
    speed_mps: 239.4
    altitude_m: 11524
    start_time_s: 676.1
    waypoints: [[47.8153, 10.9576], [48.8728, 17.6421]]
  - id: 1674
    speed_mps: 201.1
    altitude_m: 8075
    start_time_s: -279.3
    waypoints: [[47.6898, 11.8712], [48.2287, 11.0468], [48.9777, 10.7675], [49.1849, 9.6329], [48.7717, 8.6402]]
  - id: 1675
    speed_mps: 256.6
    altitude_m: 7189
    start_time_s: -620.0
    waypoints: [[45.2742, 14.4775], [46.8841, 13.8974], [48.3226, 15.1249], [48.9882, 17.4263]]
  - id: 1676
    speed_mps: 251.4
    altitude_m: 11019
    start_time_s: -867.3
    waypoints: [[44.3190, 12.9800], [48.1647, 7.5860]]
  - id: 1677
    speed_mps: 241.1
    altitude_m: 10965
    start_time_s: -148.9
    waypoints: [[45.6114, 15.8173], [46.6374, 15.9124], [47.1187, 14.5834], [46.9655, 13.0915], [45.9403, 12.9797], [45.4591, 11.6788]]
  - id: 1678
    speed_mps: 230.7
    altitude_m: 7885
    start_time_s: 625.4
    waypoints: [[48.4555, 20.4692], [48.8279, 13.7479]]
  - id: 1679
    speed_mps: 204.9
    altitude_m: 10042
    start_time_s: 1336.3
    waypoints: [[45.7220, 17.7187], [49.8795, 16.8971]]
  - id: 1680
    speed_mps: 259.6
    altitude_m: 8958
    start_time_s: 882.8
    waypoints: [[46.9485, 6.9400], [44.5907, 12.1082]]
  - id: 1681
    speed_mps: 202.0
    altitude_m: 7682
    start_time_s: 1479.0
    waypoints: [[47.1144, 11.5945], [46.4937, 12.6635], [46.5563, 14.0551], [45.9189, 15.0920], [46.1760, 16.4239]]
  - id: 1682
    speed_mps: 214.9
    altitude_m: 6799
    start_time_s: 835.5
    waypoints: [[46.8914, 20.3959], [51.2016, 19.4577]]
  - id: 1683
    speed_mps: 232.2
    altitude_m: 6455
    start_time_s: 532.0
    waypoints: [[45.9748, 19.7213], [46.8998, 18.9693], [47.8226, 19.7399], [48.6169, 18.6857], [48.4304, 17.1099]]
  - id: 1684
    speed_mps: 220.0
    altitude_m: 11588
    start_time_s: -595.3
    waypoints: [[43.9150, 14.1814], [47.7652, 15.7900]]
  - id: 1685
    speed_mps: 206.0
    altitude_m: 11110
    start_time_s: 1120.0
    waypoints: [[46.7628, 18.3438], [49.5616, 19.9461]]
  - id: 1686
    speed_mps: 227.0
    altitude_m: 11393
    start_time_s: -441.9
    waypoints: [[48.3428, 9.1458], [43.2582, 7.7896]]
  - id: 1687
    speed_mps: 216.9
    altitude_m: 11724
    start_time_s: -347.4
    waypoints: [[49.2782, 11.8659], [45.4327, 7.3439]]
  - id: 1688
    speed_mps: 253.9
    altitude_m: 11561
    start_time_s: -219.1
    waypoints: [[49.5439, 18.0473], [48.1944, 10.7874]]
  - id: 1689
    speed_mps: 210.5
    altitude_m: 9441
    start_time_s: 93.3
    waypoints: [[47.5753, 12.4386], [44.6604, 13.7837]]
  - id: 1690
    speed_mps: 254.9
    altitude_m: 8488
    start_time_s: 796.2
    waypoints: [[47.3465, 14.6494], [45.1324, 21.8048]]
  - id: 1691
    speed_mps: 240.5
    altitude_m: 8982
    start_time_s: 1196.1
    waypoints: [[45.7897, 15.7640], [47.0347, 10.4687]]
  - id: 1692
    speed_mps: 259.3
    altitude_m: 10458
    start_time_s: 788.9
    waypoints: [[50.9019, 18.8654], [46.9411, 14.2787]]
  - id: 1693
    speed_mps: 230.3
    altitude_m: 8981
    start_time_s: 251.4
    waypoints: [[44.6672, 12.9278], [48.0624, 14.5281]]
  - id: 1694
    speed_mps: 201.3
    altitude_m: 8763
    start_time_s: 284.1
    waypoints: [[43.8438, 13.3670], [47.5015, 17.4268]]
  - id: 1695
    speed_mps: 228.9
    altitude_m: 8515
    start_time_s: -872.6
    waypoints: [[48.0147, 10.8195], [48.0129, 5.9331]]
  - id: 1696
    speed_mps: 206.6
    altitude_m: 8171
    start_time_s: 157.4
    waypoints: [[47.1330, 16.1607], [48.9433, 11.1816]]
  - id: 1697
    speed_mps: 259.5
    altitude_m: 6184
    start_time_s: 237.2
    waypoints: [[47.4829, 15.6220], [47.6258, 6.9187]]
  - id: 1698
    speed_mps: 223.5
    altitude_m: 6736
    start_time_s: 1359.2
    waypoints: [[49.5397, 9.3676], [48.5643, 9.3363], [48.0501, 10.5828], [48.6358, 11.7568], [49.5803, 12.1300]]
  - id: 1699
    speed_mps: 257.6
    altitude_m: 10009
    start_time_s: 728.9
    waypoints: [[45.9849, 6.7370], [47.9434, 10.7476]]
  - id: 1700
    speed_mps: 239.1
    altitude_m: 11958
    start_time_s: 154.9
    waypoints: [[44.1514, 11.4591], [47.4585, 13.4947]]
  - id: 1701
    speed_mps: 200.5
    altitude_m: 11816
    start_time_s: 609.7
    waypoints: [[49.4869, 17.6195], [48.0330, 17.3598], [47.8847, 15.1848], [49.3168, 14.7249]]
  - id: 1702
    speed_mps: 248.4
    altitude_m: 9333
    start_time_s: 292.5
    waypoints: [[49.0713, 17.9700], [48.8346, 12.2889]]
  - id: 1703
    speed_mps: 225.8
    altitude_m: 7245
    start_time_s: 745.7
    waypoints: [[46.9785, 19.0530], [47.8407, 14.8106]]
  - id: 1704
    speed_mps: 255.5
    altitude_m: 8367
    start_time_s: 611.0
    waypoints: [[49.2189, 8.8635], [48.2507, 17.0647]]
  - id: 1705
    speed_mps: 209.0
    altitude_m: 9407
    start_time_s: 254.4
    waypoints: [[45.4346, 18.9006], [49.0257, 14.1616]]
  - id: 1706
    speed_mps: 222.4
    altitude_m: 9112
    start_time_s: -846.6
    waypoints: [[49.8795, 19.8690], [47.7416, 14.2669]]
  - id: 1707
    speed_mps: 206.6
    altitude_m: 6035
    start_time_s: -660.1
    waypoints: [[45.8998, 21.8039], [48.6278, 16.6012]]
  - id: 1708
    speed_mps: 241.3
    altitude_m: 9883
    start_time_s: -411.0
    waypoints: [[48.4469, 9.8088], [47.6588, 9.9899], [47.6510, 8.8063], [48.4407, 8.6418], [48.3321, 7.4524]]
  - id: 1709
    speed_mps: 210.0
    altitude_m: 7926
    start_time_s: 557.3
    waypoints: [[46.0916, 8.4784], [45.7844, 12.5773]]
  - id: 1710
    speed_mps: 220.1
    altitude_m: 6477
    start_time_s: 293.2
    waypoints: [[49.3499, 13.2125], [46.5729, 8.3207]]
  - id: 1711
    speed_mps: 222.5
    altitude_m: 11678
    start_time_s: 642.5
    waypoints: [[46.1976, 21.2035], [47.1953, 19.3464], [48.8055, 19.5829], [48.5557, 22.0041]]
  - id: 1712
    speed_mps: 205.5
    altitude_m: 9115
    start_time_s: 1454.4
    waypoints: [[47.3017, 17.2763], [50.1675, 19.3125]]
  - id: 1713
    speed_mps: 239.9
    altitude_m: 11396
    start_time_s: -885.0
    waypoints: [[46.3656, 10.9884], [50.4782, 15.7402]]
  - id: 1714
    speed_mps: 252.4
    altitude_m: 11898
    start_time_s: -175.8
    waypoints: [[44.4113, 13.8111], [47.8649, 20.5090]]
  - id: 1715
    speed_mps: 213.4
    altitude_m: 9237
    start_time_s: -887.3
    waypoints: [[50.0122, 18.6054], [45.3645, 21.2012]]
  - id: 1716
    speed_mps: 229.2
    altitude_m: 8559
    start_time_s: 1354.7
    waypoints: [[51.3685, 16.5035], [46.5623, 16.0873]]
  - id: 1717
    speed_mps: 242.5
    altitude_m: 11871
    start_time_s: 1006.0
    waypoints: [[47.3938, 20.4509], [48.1258, 18.9741], [47.7798, 17.2063], [46.8008, 16.1000], [46.8696, 14.2997]]
  - id: 1718
    speed_mps: 257.2
    altitude_m: 8503
    start_time_s: 258.6
    waypoints: [[46.2412, 18.6282], [47.1926, 11.1134]]
  - id: 1719
    speed_mps: 251.4
    altitude_m: 11464
    start_time_s: -369.8
    waypoints: [[47.6988, 23.2126], [48.3584, 15.8662]]
  - id: 1720
    speed_mps: 224.7
    altitude_m: 7999
    start_time_s: 384.4
    waypoints: [[46.4226, 8.2619], [47.1331, 13.0411]]
  - id: 1721
    speed_mps: 232.4
    altitude_m: 7264
    start_time_s: 902.3
    waypoints: [[46.9781, 17.7465], [45.5252, 13.9014]]
  - id: 1722
    speed_mps: 217.0
    altitude_m: 8934
    start_time_s: 845.8
    waypoints: [[45.1421, 19.0549], [46.0446, 18.5624], [46.0779, 17.1710], [46.8584, 16.3444], [47.7982, 16.6744], [48.2993, 15.4390]]
  - id: 1723
    speed_mps: 230.8
    altitude_m: 9350
    start_time_s: 256.0
    waypoints: [[49.6744, 19.1813], [48.2923, 14.7016]]
  - id: 1724
    speed_mps: 244.3
    altitude_m: 6593
    start_time_s: 717.8
    waypoints: [[46.8259, 15.1536], [47.1985, 21.1904]]
  - id: 1725
    speed_mps: 242.8
    altitude_m: 9190
    start_time_s: 802.2
    waypoints: [[50.4502, 14.0373], [46.8537, 20.3209]]
  - id: 1726
    speed_mps: 255.4
    altitude_m: 10809
    start_time_s: 333.1
    waypoints: [[49.0119, 21.1893], [48.7692, 15.5062]]
  - id: 1727
    speed_mps: 249.3
    altitude_m: 6918
    start_time_s: -664.9
    waypoints: [[47.5751, 21.9908], [46.0051, 17.0686]]
  - id: 1728
    speed_mps: 240.4
    altitude_m: 9562
    start_time_s: 217.2
    waypoints: [[46.9301, 17.7472], [44.9520, 22.8308]]
  - id: 1729
    speed_mps: 256.2
    altitude_m: 6569
    start_time_s: -876.4
    waypoints: [[48.2517, 7.5873], [49.0241, 14.8062]]
  - id: 1730
    speed_mps: 250.5
    altitude_m: 8489
    start_time_s: -658.8
    waypoints: [[49.3574, 16.1975], [48.2748, 21.7051]]
  - id: 1731
    speed_mps: 214.9
    altitude_m: 9354
    start_time_s: 1326.7
    waypoints: [[47.2237, 15.4267], [44.9639, 19.9901]]
  - id: 1732
    speed_mps: 206.9
    altitude_m: 10335
    start_time_s: 565.3
    waypoints: [[49.9091, 20.1092], [45.2900, 20.4936]]
  - id: 1733
    speed_mps: 229.3
    altitude_m: 8706
    start_time_s: -248.2
    waypoints: [[45.9357, 14.2982], [46.4030, 18.9933]]
  - id: 1734
    speed_mps: 259.9
    altitude_m: 9183
    start_time_s: 1.9
    waypoints: [[46.2632, 10.6923], [49.8398, 16.1725]]
  - id: 1735
    speed_mps: 252.8
    altitude_m: 10426
    start_time_s: 273.4
    waypoints: [[47.0503, 15.5437], [50.3401, 19.9832]]
  - id: 1736
    speed_mps: 243.1
    altitude_m: 9710
    start_time_s: 1226.3
    waypoints: [[45.5351, 13.9906], [46.2007, 14.6486], [46.4642, 15.7549], [47.2668, 15.6185], [47.3204, 14.4298]]
  - id: 1737
    speed_mps: 243.0
    altitude_m: 7492
    start_time_s: -839.3
    waypoints: [[46.4948, 16.9580], [46.3311, 18.2309], [45.6549, 19.0697], [44.8626, 18.4853], [44.7739, 17.2330], [43.8850, 17.1170]]
  - id: 1738
    speed_mps: 243.1
    altitude_m: 7365
    start_time_s: -76.6
    waypoints: [[45.1019, 7.8663], [50.5833, 9.6785]]
  - id: 1739
    speed_mps: 209.5
    altitude_m: 8211
    start_time_s: -397.7
    waypoints: [[45.4348, 7.3363], [47.0608, 11.0958]]
  - id: 1740
    speed_mps: 225.7
    altitude_m: 11436
    start_time_s: 1495.4
    waypoints: [[47.7786, 20.6304], [48.6365, 16.2941]]
  - id: 1741
    speed_mps: 236.7
    altitude_m: 10269
    start_time_s: -779.3
    waypoints: [[46.5025, 12.4734], [50.4125, 8.8008]]
  - id: 1742
    speed_mps: 216.8
    altitude_m: 11049
    start_time_s: 1253.8
    waypoints: [[46.1768, 11.8348], [49.7854, 11.5339]]
  - id: 1743
    speed_mps: 208.1
    altitude_m: 10807
    start_time_s: -841.3
    waypoints: [[48.7038, 18.0152], [48.6794, 13.9638]]
  - id: 1744
    speed_mps: 235.6
    altitude_m: 11960
    start_time_s: -228.1
    waypoints: [[47.0152, 21.5377], [46.5463, 20.6530], [45.8305, 20.2583], [45.1834, 20.8436], [44.9661, 21.8840], [44.3047, 22.4273]]
  - id: 1745
    speed_mps: 255.7
    altitude_m: 7626
    start_time_s: -664.2
    waypoints: [[47.1248, 20.9633], [46.9968, 13.1654]]
  - id: 1746
    speed_mps: 228.0
    altitude_m: 11882
    start_time_s: 713.5
    waypoints: [[45.0542, 9.8732], [48.5173, 10.3701]]
  - id: 1747
    speed_mps: 223.1
    altitude_m: 9394
    start_time_s: -97.8
    waypoints: [[46.0051, 11.2912], [47.0366, 15.2965]]
  - id: 1748
    speed_mps: 214.7
    altitude_m: 7897
    start_time_s: -828.0
    waypoints: [[46.8090, 15.0317], [49.2060, 8.4455]]
  - id: 1749
    speed_mps: 203.2
    altitude_m: 10977
    start_time_s: 1145.3
    waypoints: [[47.2209, 13.7108], [49.4437, 17.3274]]
  - id: 1750
    speed_mps: 218.8
    altitude_m: 9949
    start_time_s: 449.6
    waypoints: [[45.5760, 13.2207], [45.8361, 17.7240]]
