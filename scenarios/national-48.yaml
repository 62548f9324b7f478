# A national network: 48 radars on a 8 x 6 grid of sites about 150 km apart
# (each moved by up to 10 km), 600 flights over 1800 s at 6-12 km and
# 200-260 m/s, 139 of them with 2-4 turns. Generated, not edited by hand:
#   python3 scenarios/make-national.py --columns 8 --rows 6 --flights 600 --out scenarios/national-48.yaml
name: national-48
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
    name: r2-c1
    lat_deg: 45.32585
    lon_deg: 6.04444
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
    name: r2-c2
    lat_deg: 45.40734
    lon_deg: 7.76245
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
    name: r2-c3
    lat_deg: 45.27321
    lon_deg: 9.75163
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
    name: r2-c4
    lat_deg: 45.28664
    lon_deg: 11.54868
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
    name: r2-c5
    lat_deg: 45.29284
    lon_deg: 13.49163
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
    name: r2-c6
    lat_deg: 45.30117
    lon_deg: 15.30812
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
    name: r2-c7
    lat_deg: 45.31184
    lon_deg: 17.27601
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
    name: r2-c8
    lat_deg: 45.36056
    lon_deg: 19.11431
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
    name: r3-c1
    lat_deg: 46.72410
    lon_deg: 6.11207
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
    name: r3-c2
    lat_deg: 46.76006
    lon_deg: 7.75432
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
    name: r3-c3
    lat_deg: 46.72501
    lon_deg: 9.77694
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
    name: r3-c4
    lat_deg: 46.70859
    lon_deg: 11.74570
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
    name: r3-c5
    lat_deg: 46.63294
    lon_deg: 13.59540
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
    name: r3-c6
    lat_deg: 46.63688
    lon_deg: 15.28342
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
    name: r3-c7
    lat_deg: 46.69861
    lon_deg: 17.23539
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
    name: r3-c8
    lat_deg: 46.68194
    lon_deg: 19.15886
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
    name: r4-c1
    lat_deg: 48.02999
    lon_deg: 5.93344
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
    name: r4-c2
    lat_deg: 48.08899
    lon_deg: 7.82098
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
    name: r4-c3
    lat_deg: 48.09608
    lon_deg: 9.82227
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
    name: r4-c4
    lat_deg: 47.97878
    lon_deg: 11.64912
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
    name: r4-c5
    lat_deg: 48.08670
    lon_deg: 13.59255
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
    name: r4-c6
    lat_deg: 47.99127
    lon_deg: 15.32055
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
    name: r4-c7
    lat_deg: 48.13036
    lon_deg: 17.26429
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
    name: r4-c8
    lat_deg: 48.12171
    lon_deg: 19.05285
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
    name: r5-c1
    lat_deg: 49.35125
    lon_deg: 5.99297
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
    name: r5-c2
    lat_deg: 49.31877
    lon_deg: 7.76199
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
    name: r5-c3
    lat_deg: 49.32039
    lon_deg: 9.82129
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
    name: r5-c4
    lat_deg: 49.33270
    lon_deg: 11.52986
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
    name: r5-c5
    lat_deg: 49.33552
    lon_deg: 13.49271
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
    name: r5-c6
    lat_deg: 49.34796
    lon_deg: 15.42369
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
    name: r5-c7
    lat_deg: 49.31762
    lon_deg: 17.28363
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
    name: r5-c8
    lat_deg: 49.36563
    lon_deg: 19.01555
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
    name: r6-c1
    lat_deg: 50.81014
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
    name: r6-c2
    lat_deg: 50.75925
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
    name: r6-c3
    lat_deg: 50.76071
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
    name: r6-c4
    lat_deg: 50.70811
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
    name: r6-c5
    lat_deg: 50.78705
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
    name: r6-c6
    lat_deg: 50.65631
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
    name: r6-c7
    lat_deg: 50.81970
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
    name: r6-c8
    lat_deg: 50.76141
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
targets:
  - id: 1001
    speed_mps: 236.1
    altitude_m: 11317
    start_time_s: 612.9
    waypoints: [[49.5480, 13.0873], [46.5042, 11.2444]]
  - id: 1002
    speed_mps: 236.8
    altitude_m: 9856
    start_time_s: -749.8
    waypoints: [[47.2327, 10.3080], [45.8231, 17.8255]]
  - id: 1003
    speed_mps: 217.2
    altitude_m: 11001
    start_time_s: 317.6
    waypoints: [[48.5463, 16.8110], [44.8259, 13.3809]]
  - id: 1004
    speed_mps: 207.6
    altitude_m: 7766
    start_time_s: -549.4
    waypoints: [[47.1797, 6.2643], [48.5727, 11.1766]]
  - id: 1005
    speed_mps: 208.6
    altitude_m: 10688
    start_time_s: 1351.1
    waypoints: [[48.5809, 10.1384], [45.7270, 7.1003]]
  - id: 1006
    speed_mps: 228.5
    altitude_m: 6931
    start_time_s: -568.2
    waypoints: [[46.6801, 19.0004], [47.0623, 13.2441]]
  - id: 1007
    speed_mps: 229.8
    altitude_m: 8049
    start_time_s: -590.1
    waypoints: [[44.2020, 6.4564], [47.9095, 10.7118]]
  - id: 1008
    speed_mps: 252.4
    altitude_m: 7010
    start_time_s: 754.8
    waypoints: [[49.6950, 11.5706], [49.3251, 13.5047], [48.0160, 13.4863], [47.0033, 14.7148], [46.2155, 13.1926]]
  - id: 1009
    speed_mps: 201.1
    altitude_m: 6538
    start_time_s: -0.2
    waypoints: [[46.7308, 9.8141], [46.5650, 15.3173]]
  - id: 1010
    speed_mps: 229.4
    altitude_m: 8381
    start_time_s: 1248.8
    waypoints: [[48.2581, 12.5346], [46.9260, 14.0745], [47.8585, 16.1548], [46.6237, 17.8524]]
  - id: 1011
    speed_mps: 240.5
    altitude_m: 10357
    start_time_s: 390.4
    waypoints: [[47.8095, 7.2435], [47.5729, 13.1278]]
  - id: 1012
    speed_mps: 226.2
    altitude_m: 9333
    start_time_s: -409.9
    waypoints: [[46.9721, 14.2037], [47.6402, 9.7786]]
  - id: 1013
    speed_mps: 259.9
    altitude_m: 6271
    start_time_s: -256.0
    waypoints: [[45.1813, 13.1122], [46.2879, 12.1882], [47.2832, 13.3658], [48.2400, 12.0991], [49.0639, 13.5836]]
  - id: 1014
    speed_mps: 229.1
    altitude_m: 7302
    start_time_s: 1426.7
    waypoints: [[44.5133, 17.0393], [47.2890, 11.2946]]
  - id: 1015
    speed_mps: 244.3
    altitude_m: 10858
    start_time_s: 243.0
    waypoints: [[43.2187, 14.3515], [45.0459, 15.0833], [45.8202, 17.5577], [45.4251, 20.2167]]
  - id: 1016
    speed_mps: 222.7
    altitude_m: 7821
    start_time_s: 288.7
    waypoints: [[47.4974, 13.7438], [48.9339, 19.6960]]
  - id: 1017
    speed_mps: 254.2
    altitude_m: 10961
    start_time_s: 1190.6
    waypoints: [[47.3103, 19.3189], [49.2788, 13.2767]]
  - id: 1018
    speed_mps: 209.8
    altitude_m: 8070
    start_time_s: 1098.5
    waypoints: [[47.5054, 13.4721], [46.9474, 18.5649]]
  - id: 1019
    speed_mps: 252.6
    altitude_m: 11644
    start_time_s: 222.9
    waypoints: [[46.4127, 15.5062], [50.2572, 17.5784]]
  - id: 1020
    speed_mps: 223.8
    altitude_m: 8593
    start_time_s: -891.0
    waypoints: [[49.4579, 17.1693], [46.9593, 12.1186]]
  - id: 1021
    speed_mps: 206.8
    altitude_m: 10520
    start_time_s: 1333.2
    waypoints: [[43.7747, 8.7644], [48.5145, 9.9777]]
  - id: 1022
    speed_mps: 222.3
    altitude_m: 8681
    start_time_s: -282.3
    waypoints: [[49.5512, 13.6690], [45.6577, 13.5434]]
  - id: 1023
    speed_mps: 238.8
    altitude_m: 6073
    start_time_s: -160.8
    waypoints: [[50.1128, 17.3916], [46.8486, 10.6179]]
  - id: 1024
    speed_mps: 217.5
    altitude_m: 6070
    start_time_s: 423.0
    waypoints: [[48.3016, 14.3222], [44.3869, 9.9748]]
  - id: 1025
    speed_mps: 204.7
    altitude_m: 9580
    start_time_s: 592.2
    waypoints: [[46.0917, 18.2424], [45.4315, 14.1189]]
  - id: 1026
    speed_mps: 240.0
    altitude_m: 11526
    start_time_s: 300.3
    waypoints: [[46.6528, 13.6682], [46.8473, 14.7787], [47.6071, 14.4857], [48.2673, 15.1207], [48.9663, 14.5791], [48.7960, 13.4132]]
  - id: 1027
    speed_mps: 221.4
    altitude_m: 11994
    start_time_s: 634.8
    waypoints: [[44.7087, 15.0621], [47.9332, 16.6199]]
  - id: 1028
    speed_mps: 242.0
    altitude_m: 11147
    start_time_s: 1018.5
    waypoints: [[49.1186, 6.3211], [48.5685, 7.7076], [49.4104, 8.7028], [50.2016, 7.5970], [51.2512, 7.3083], [51.7338, 5.7825]]
  - id: 1029
    speed_mps: 222.9
    altitude_m: 11804
    start_time_s: -620.8
    waypoints: [[44.6263, 15.4178], [45.6410, 14.6783], [45.0824, 13.2624], [45.7978, 11.9958], [46.9386, 11.9823]]
  - id: 1030
    speed_mps: 210.8
    altitude_m: 8592
    start_time_s: -353.3
    waypoints: [[46.9103, 13.5149], [47.1249, 12.2021], [47.9623, 11.6365], [48.6449, 12.5644]]
  - id: 1031
    speed_mps: 244.6
    altitude_m: 10244
    start_time_s: 41.8
    waypoints: [[44.4139, 13.2550], [48.8104, 15.5565]]
  - id: 1032
    speed_mps: 252.5
    altitude_m: 11527
    start_time_s: -703.9
    waypoints: [[48.5482, 11.2017], [44.4179, 14.0771]]
  - id: 1033
    speed_mps: 206.4
    altitude_m: 8138
    start_time_s: -498.5
    waypoints: [[45.9157, 15.5716], [48.3302, 9.5567]]
  - id: 1034
    speed_mps: 258.9
    altitude_m: 8141
    start_time_s: 474.0
    waypoints: [[48.2506, 17.3670], [47.6993, 15.3014], [48.4200, 13.3525], [48.1675, 11.1475]]
  - id: 1035
    speed_mps: 258.5
    altitude_m: 8922
    start_time_s: 514.5
    waypoints: [[44.6652, 6.2521], [47.2022, 11.9440]]
  - id: 1036
    speed_mps: 229.1
    altitude_m: 7172
    start_time_s: 7.7
    waypoints: [[47.1012, 19.5614], [47.5455, 17.8459], [48.7700, 17.5102], [48.8605, 15.6247], [47.9775, 14.3025]]
  - id: 1037
    speed_mps: 255.7
    altitude_m: 10152
    start_time_s: -550.2
    waypoints: [[49.8864, 10.5495], [45.2654, 12.2914]]
  - id: 1038
    speed_mps: 211.0
    altitude_m: 11467
    start_time_s: 480.1
    waypoints: [[45.9868, 13.8479], [45.8881, 8.1021]]
  - id: 1039
    speed_mps: 252.0
    altitude_m: 10222
    start_time_s: -513.5
    waypoints: [[48.3879, 7.2040], [46.2173, 15.1808]]
  - id: 1040
    speed_mps: 216.9
    altitude_m: 11351
    start_time_s: -297.8
    waypoints: [[46.0359, 10.6559], [49.1630, 14.6964]]
  - id: 1041
    speed_mps: 207.6
    altitude_m: 11612
    start_time_s: -205.0
    waypoints: [[45.2528, 7.1406], [46.2313, 10.7539]]
  - id: 1042
    speed_mps: 230.9
    altitude_m: 6767
    start_time_s: -549.2
    waypoints: [[49.9942, 7.6332], [45.5890, 11.1874]]
  - id: 1043
    speed_mps: 207.1
    altitude_m: 11171
    start_time_s: 666.5
    waypoints: [[46.8572, 15.1821], [46.7592, 9.1654]]
  - id: 1044
    speed_mps: 237.9
    altitude_m: 10982
    start_time_s: -785.5
    waypoints: [[46.4865, 13.2971], [44.9144, 9.0655]]
  - id: 1045
    speed_mps: 233.0
    altitude_m: 10870
    start_time_s: 480.5
    waypoints: [[46.5904, 9.2545], [47.4693, 10.0750], [46.9493, 11.4039], [47.7418, 12.4018], [46.9902, 13.4668], [45.9486, 13.4923]]
  - id: 1046
    speed_mps: 244.6
    altitude_m: 10357
    start_time_s: -233.4
    waypoints: [[49.2125, 14.7222], [45.3594, 14.5092]]
  - id: 1047
    speed_mps: 250.3
    altitude_m: 11249
    start_time_s: 1379.3
    waypoints: [[46.4334, 11.8980], [47.3806, 19.1089]]
  - id: 1048
    speed_mps: 206.2
    altitude_m: 9144
    start_time_s: -119.5
    waypoints: [[45.8394, 13.2715], [49.0358, 15.1480]]
  - id: 1049
    speed_mps: 228.1
    altitude_m: 11177
    start_time_s: 731.0
    waypoints: [[46.5800, 14.5294], [49.5043, 15.9930]]
  - id: 1050
    speed_mps: 258.8
    altitude_m: 8057
    start_time_s: -310.8
    waypoints: [[49.8207, 11.7009], [46.5012, 12.7175]]
  - id: 1051
    speed_mps: 200.3
    altitude_m: 7269
    start_time_s: -517.5
    waypoints: [[47.0534, 8.3107], [48.5339, 12.9685]]
  - id: 1052
    speed_mps: 200.6
    altitude_m: 11652
    start_time_s: -687.6
    waypoints: [[46.6634, 15.2453], [47.5647, 15.1611], [47.6151, 16.4982], [47.1385, 17.6312], [47.6372, 18.7434]]
  - id: 1053
    speed_mps: 205.0
    altitude_m: 10893
    start_time_s: 773.6
    waypoints: [[45.2716, 13.1171], [46.4746, 7.4372]]
  - id: 1054
    speed_mps: 235.6
    altitude_m: 11479
    start_time_s: 556.8
    waypoints: [[48.4192, 11.7203], [47.6873, 12.7762], [46.6814, 12.9945], [46.3090, 14.3688], [47.2812, 14.8034], [48.2311, 14.2639]]
  - id: 1055
    speed_mps: 234.3
    altitude_m: 11072
    start_time_s: 1211.8
    waypoints: [[48.0838, 13.3512], [45.0328, 16.7007]]
  - id: 1056
    speed_mps: 213.3
    altitude_m: 6012
    start_time_s: 1178.6
    waypoints: [[48.4134, 10.3777], [49.5529, 6.6084]]
  - id: 1057
    speed_mps: 231.5
    altitude_m: 9612
    start_time_s: 1163.7
    waypoints: [[49.6925, 16.2855], [44.9552, 16.5560]]
  - id: 1058
    speed_mps: 253.1
    altitude_m: 11114
    start_time_s: 1039.0
    waypoints: [[44.7330, 15.3665], [45.7466, 15.6310], [45.7014, 17.1058], [46.5850, 17.8716], [46.2096, 19.2634], [45.2120, 19.6337]]
  - id: 1059
    speed_mps: 232.0
    altitude_m: 10188
    start_time_s: 319.7
    waypoints: [[48.9145, 9.5106], [48.2890, 10.6854], [49.0320, 11.6928], [49.7030, 10.5596], [49.2101, 9.2257], [50.0425, 8.3777]]
  - id: 1060
    speed_mps: 200.1
    altitude_m: 11020
    start_time_s: -654.4
    waypoints: [[48.5012, 16.7106], [46.1498, 13.4327]]
  - id: 1061
    speed_mps: 233.0
    altitude_m: 6322
    start_time_s: 1453.2
    waypoints: [[48.1514, 15.2877], [45.1573, 17.3789]]
  - id: 1062
    speed_mps: 251.1
    altitude_m: 8571
    start_time_s: 1463.1
    waypoints: [[48.9272, 11.3490], [47.4520, 10.6712], [47.1912, 8.4279], [45.7104, 7.7991]]
  - id: 1063
    speed_mps: 212.4
    altitude_m: 10082
    start_time_s: 171.9
    waypoints: [[45.5445, 14.1478], [48.0259, 10.0050]]
  - id: 1064
    speed_mps: 210.3
    altitude_m: 8022
    start_time_s: 1411.8
    waypoints: [[47.0116, 11.0998], [46.9668, 17.4144]]
  - id: 1065
    speed_mps: 222.4
    altitude_m: 6957
    start_time_s: -527.3
    waypoints: [[45.4739, 11.7922], [46.3000, 18.8659]]
  - id: 1066
    speed_mps: 209.4
    altitude_m: 9424
    start_time_s: -774.1
    waypoints: [[48.5221, 11.4993], [46.2488, 15.8254]]
  - id: 1067
    speed_mps: 231.9
    altitude_m: 11841
    start_time_s: 877.6
    waypoints: [[49.2008, 15.2553], [44.8304, 14.7010]]
  - id: 1068
    speed_mps: 259.9
    altitude_m: 6754
    start_time_s: -640.6
    waypoints: [[46.8352, 14.4103], [49.7962, 9.0023]]
  - id: 1069
    speed_mps: 257.7
    altitude_m: 10766
    start_time_s: 172.0
    waypoints: [[46.5144, 12.3288], [49.9402, 10.7147]]
  - id: 1070
    speed_mps: 200.9
    altitude_m: 10847
    start_time_s: -157.0
    waypoints: [[47.8745, 8.9602], [46.5384, 9.4525], [46.2935, 11.4186], [44.9223, 11.6040]]
  - id: 1071
    speed_mps: 224.0
    altitude_m: 8956
    start_time_s: -428.6
    waypoints: [[48.4644, 15.9010], [49.2932, 8.2318]]
  - id: 1072
    speed_mps: 225.6
    altitude_m: 9750
    start_time_s: -776.2
    waypoints: [[48.1424, 14.1961], [47.8500, 13.0344], [47.0289, 12.8497], [46.5023, 13.7874], [47.0536, 14.6945]]
  - id: 1073
    speed_mps: 214.9
    altitude_m: 8958
    start_time_s: 1110.0
    waypoints: [[47.4079, 16.5493], [47.0094, 11.8266]]
  - id: 1074
    speed_mps: 250.4
    altitude_m: 11020
    start_time_s: -472.5
    waypoints: [[47.9827, 12.2073], [47.5514, 14.6159], [48.2040, 16.9166], [49.5603, 18.4121]]
  - id: 1075
    speed_mps: 245.6
    altitude_m: 11739
    start_time_s: 363.7
    waypoints: [[47.5210, 13.0767], [44.2955, 16.6131]]
  - id: 1076
    speed_mps: 238.3
    altitude_m: 6822
    start_time_s: -829.6
    waypoints: [[46.7375, 12.1274], [47.4568, 6.1728]]
  - id: 1077
    speed_mps: 229.9
    altitude_m: 6911
    start_time_s: 156.3
    waypoints: [[48.4051, 14.4896], [46.4321, 10.0555]]
  - id: 1078
    speed_mps: 252.1
    altitude_m: 9269
    start_time_s: -211.5
    waypoints: [[45.7110, 9.4887], [47.1348, 9.1240], [47.9329, 10.9099], [47.3192, 12.8525], [45.8790, 13.0377]]
  - id: 1079
    speed_mps: 222.7
    altitude_m: 8103
    start_time_s: 1009.6
    waypoints: [[47.8655, 15.0290], [44.6460, 13.7167]]
  - id: 1080
    speed_mps: 259.8
    altitude_m: 8537
    start_time_s: -843.2
    waypoints: [[44.8315, 19.6108], [47.8871, 12.0150]]
  - id: 1081
    speed_mps: 254.0
    altitude_m: 7893
    start_time_s: 1209.2
    waypoints: [[49.0826, 17.8742], [47.6539, 12.3154]]
  - id: 1082
    speed_mps: 201.8
    altitude_m: 9539
    start_time_s: 376.7
    waypoints: [[45.8368, 13.0721], [48.8536, 10.3388]]
  - id: 1083
    speed_mps: 237.6
    altitude_m: 9998
    start_time_s: 109.8
    waypoints: [[48.4213, 13.4670], [47.3128, 12.4220], [46.4227, 13.8309], [45.2198, 13.0812], [44.7528, 11.3484]]
  - id: 1084
    speed_mps: 232.5
    altitude_m: 6548
    start_time_s: 817.6
    waypoints: [[48.5380, 13.2299], [45.1386, 7.0791]]
  - id: 1085
    speed_mps: 252.5
    altitude_m: 9204
    start_time_s: 1089.8
    waypoints: [[47.6816, 11.2846], [45.3569, 6.0190]]
  - id: 1086
    speed_mps: 255.6
    altitude_m: 11837
    start_time_s: 1383.9
    waypoints: [[46.5983, 15.0911], [47.2983, 14.3526], [47.0705, 13.1282], [47.3686, 11.9363], [48.2297, 11.8587], [48.1664, 13.1495]]
  - id: 1087
    speed_mps: 226.1
    altitude_m: 11436
    start_time_s: -849.8
    waypoints: [[48.8557, 10.3029], [45.7965, 13.6623]]
  - id: 1088
    speed_mps: 232.4
    altitude_m: 9423
    start_time_s: 695.3
    waypoints: [[46.7773, 18.9447], [44.7122, 13.8099]]
  - id: 1089
    speed_mps: 229.5
    altitude_m: 6526
    start_time_s: 643.0
    waypoints: [[49.6028, 9.7281], [48.5778, 9.8002], [47.7799, 10.7676], [47.5314, 12.2456], [46.5135, 12.0557]]
  - id: 1090
    speed_mps: 234.6
    altitude_m: 9107
    start_time_s: -785.1
    waypoints: [[44.9231, 7.7917], [48.0828, 13.1787]]
  - id: 1091
    speed_mps: 235.7
    altitude_m: 8592
    start_time_s: 1176.0
    waypoints: [[46.9459, 6.8971], [47.7687, 7.8777], [48.7471, 7.2745], [49.1742, 8.7480], [48.7658, 10.2341], [49.5543, 11.3119]]
  - id: 1092
    speed_mps: 224.0
    altitude_m: 11386
    start_time_s: -73.3
    waypoints: [[46.2967, 16.2241], [51.0734, 13.5339]]
  - id: 1093
    speed_mps: 254.9
    altitude_m: 10083
    start_time_s: -17.9
    waypoints: [[47.4746, 15.8946], [47.7568, 14.5523], [48.6014, 13.9075], [49.1043, 15.1284], [48.5564, 16.3032], [47.7733, 15.5026]]
  - id: 1094
    speed_mps: 259.5
    altitude_m: 9436
    start_time_s: 442.9
    waypoints: [[49.5404, 12.9820], [45.0884, 15.7496]]
  - id: 1095
    speed_mps: 231.8
    altitude_m: 8320
    start_time_s: 502.3
    waypoints: [[48.3163, 15.5915], [47.4086, 10.0558]]
  - id: 1096
    speed_mps: 202.2
    altitude_m: 8552
    start_time_s: 1336.6
    waypoints: [[44.4885, 17.2788], [47.4332, 13.1273]]
  - id: 1097
    speed_mps: 243.2
    altitude_m: 6300
    start_time_s: 413.4
    waypoints: [[45.6684, 15.0321], [48.7313, 9.8986]]
  - id: 1098
    speed_mps: 202.5
    altitude_m: 9844
    start_time_s: -597.3
    waypoints: [[45.7435, 12.2884], [46.5686, 6.3000]]
  - id: 1099
    speed_mps: 245.3
    altitude_m: 7949
    start_time_s: 406.9
    waypoints: [[48.9758, 12.9810], [43.5961, 11.2467]]
  - id: 1100
    speed_mps: 248.8
    altitude_m: 9098
    start_time_s: 261.1
    waypoints: [[47.0776, 13.9886], [46.3106, 6.0930]]
  - id: 1101
    speed_mps: 254.6
    altitude_m: 6380
    start_time_s: 887.4
    waypoints: [[45.0030, 9.5955], [49.6506, 11.5494]]
  - id: 1102
    speed_mps: 204.7
    altitude_m: 8511
    start_time_s: 1118.7
    waypoints: [[49.1637, 10.8034], [48.7052, 17.3858]]
  - id: 1103
    speed_mps: 258.7
    altitude_m: 8007
    start_time_s: -121.8
    waypoints: [[49.3543, 6.7893], [48.0958, 12.6688]]
  - id: 1104
    speed_mps: 245.8
    altitude_m: 6273
    start_time_s: -218.3
    waypoints: [[50.2842, 11.9999], [45.3495, 12.7177]]
  - id: 1105
    speed_mps: 217.2
    altitude_m: 9551
    start_time_s: 653.3
    waypoints: [[49.3754, 8.8509], [48.4311, 9.1822], [48.5902, 10.6251], [49.2796, 11.6619], [48.6500, 12.7842]]
  - id: 1106
    speed_mps: 239.5
    altitude_m: 6165
    start_time_s: -318.2
    waypoints: [[45.6922, 15.3266], [48.8311, 16.1388]]
  - id: 1107
    speed_mps: 220.2
    altitude_m: 9433
    start_time_s: -528.1
    waypoints: [[45.6820, 15.4948], [48.7688, 16.3526]]
  - id: 1108
    speed_mps: 208.2
    altitude_m: 8639
    start_time_s: 1360.6
    waypoints: [[47.6886, 13.7852], [47.9318, 6.9378]]
  - id: 1109
    speed_mps: 219.4
    altitude_m: 7870
    start_time_s: 1322.7
    waypoints: [[47.8390, 14.6448], [45.4987, 17.7566]]
  - id: 1110
    speed_mps: 238.5
    altitude_m: 8246
    start_time_s: 82.8
    waypoints: [[45.7348, 11.3123], [46.1167, 18.0054]]
  - id: 1111
    speed_mps: 257.1
    altitude_m: 9652
    start_time_s: -122.7
    waypoints: [[49.5630, 12.1905], [48.4393, 13.2915], [47.8326, 11.5082], [46.4969, 11.5249]]
  - id: 1112
    speed_mps: 238.6
    altitude_m: 7619
    start_time_s: -880.3
    waypoints: [[44.5318, 17.2976], [48.4221, 13.3495]]
  - id: 1113
    speed_mps: 236.1
    altitude_m: 11259
    start_time_s: -186.4
    waypoints: [[49.8029, 19.0105], [47.2050, 14.4482]]
  - id: 1114
    speed_mps: 238.6
    altitude_m: 6807
    start_time_s: 417.8
    waypoints: [[45.4936, 10.7839], [48.5049, 10.6455]]
  - id: 1115
    speed_mps: 258.9
    altitude_m: 9779
    start_time_s: 1246.7
    waypoints: [[46.0222, 9.4307], [47.4977, 14.6448]]
  - id: 1116
    speed_mps: 201.0
    altitude_m: 10174
    start_time_s: 565.1
    waypoints: [[46.3103, 14.3302], [48.0743, 17.2739]]
  - id: 1117
    speed_mps: 249.3
    altitude_m: 7470
    start_time_s: 1041.1
    waypoints: [[47.0894, 14.9954], [46.2727, 6.7786]]
  - id: 1118
    speed_mps: 258.1
    altitude_m: 9191
    start_time_s: -491.2
    waypoints: [[48.8542, 13.7976], [44.9894, 17.1158]]
  - id: 1119
    speed_mps: 252.3
    altitude_m: 10999
    start_time_s: 756.6
    waypoints: [[50.3412, 12.1053], [47.2138, 14.9889]]
  - id: 1120
    speed_mps: 252.1
    altitude_m: 11231
    start_time_s: 151.7
    waypoints: [[45.5533, 7.0401], [46.2347, 15.3057]]
  - id: 1121
    speed_mps: 255.2
    altitude_m: 10480
    start_time_s: 1182.8
    waypoints: [[47.0168, 11.2136], [49.5146, 5.8078]]
  - id: 1122
    speed_mps: 227.4
    altitude_m: 10844
    start_time_s: 1253.4
    waypoints: [[47.1520, 11.3668], [46.7855, 7.1849]]
  - id: 1123
    speed_mps: 248.4
    altitude_m: 8140
    start_time_s: -212.7
    waypoints: [[43.4008, 15.4154], [44.7080, 15.2919], [45.1642, 13.5567], [44.5820, 11.9002], [43.3411, 11.3154]]
  - id: 1124
    speed_mps: 246.7
    altitude_m: 6051
    start_time_s: 1301.1
    waypoints: [[47.2257, 14.4053], [47.6531, 8.5480]]
  - id: 1125
    speed_mps: 233.5
    altitude_m: 11402
    start_time_s: 385.3
    waypoints: [[47.5270, 12.0090], [46.6853, 13.2449], [45.4963, 13.3121], [44.7593, 11.9879]]
  - id: 1126
    speed_mps: 233.1
    altitude_m: 9240
    start_time_s: -237.7
    waypoints: [[50.3315, 15.9731], [45.2851, 16.4953]]
  - id: 1127
    speed_mps: 208.3
    altitude_m: 7641
    start_time_s: 470.0
    waypoints: [[44.3351, 14.1182], [47.8331, 11.5416]]
  - id: 1128
    speed_mps: 218.1
    altitude_m: 9983
    start_time_s: -736.7
    waypoints: [[44.9033, 11.7361], [48.1601, 14.4549]]
  - id: 1129
    speed_mps: 203.4
    altitude_m: 8961
    start_time_s: 1052.0
    waypoints: [[44.2387, 13.3107], [48.0792, 12.7289]]
  - id: 1130
    speed_mps: 223.0
    altitude_m: 9965
    start_time_s: 193.0
    waypoints: [[48.3996, 12.0929], [45.6455, 17.4436]]
  - id: 1131
    speed_mps: 241.2
    altitude_m: 6383
    start_time_s: 8.4
    waypoints: [[45.3005, 6.8380], [46.3386, 7.8053], [47.2276, 6.5473], [47.4638, 4.7541], [48.3115, 3.4088]]
  - id: 1132
    speed_mps: 244.8
    altitude_m: 6329
    start_time_s: -837.8
    waypoints: [[49.8500, 11.3096], [46.0931, 17.3108]]
  - id: 1133
    speed_mps: 221.2
    altitude_m: 10695
    start_time_s: 264.5
    waypoints: [[46.6311, 14.8636], [50.5613, 14.2119]]
  - id: 1134
    speed_mps: 232.3
    altitude_m: 8001
    start_time_s: -782.7
    waypoints: [[46.0702, 8.3899], [48.5052, 13.2243]]
  - id: 1135
    speed_mps: 216.3
    altitude_m: 8905
    start_time_s: 1210.3
    waypoints: [[46.5383, 14.7024], [48.7980, 11.8350]]
  - id: 1136
    speed_mps: 243.4
    altitude_m: 10624
    start_time_s: 1008.6
    waypoints: [[47.8048, 14.9279], [47.0767, 15.1633], [47.3082, 16.2058], [47.9796, 15.7258], [47.9880, 14.6124], [48.6779, 14.1881]]
  - id: 1137
    speed_mps: 230.7
    altitude_m: 6103
    start_time_s: -714.8
    waypoints: [[49.7662, 18.3580], [47.0037, 14.6278]]
  - id: 1138
    speed_mps: 215.2
    altitude_m: 11327
    start_time_s: 1451.0
    waypoints: [[44.9543, 9.4986], [48.1987, 12.3340]]
  - id: 1139
    speed_mps: 233.7
    altitude_m: 7186
    start_time_s: 894.5
    waypoints: [[46.0251, 11.1886], [49.3436, 8.0339]]
  - id: 1140
    speed_mps: 207.9
    altitude_m: 9194
    start_time_s: 259.7
    waypoints: [[46.1795, 16.2374], [50.7017, 14.3223]]
  - id: 1141
    speed_mps: 243.9
    altitude_m: 6161
    start_time_s: -188.1
    waypoints: [[44.2220, 13.1247], [47.5927, 6.8335]]
  - id: 1142
    speed_mps: 249.6
    altitude_m: 11746
    start_time_s: 255.1
    waypoints: [[48.9955, 12.0783], [47.2523, 16.7609]]
  - id: 1143
    speed_mps: 249.5
    altitude_m: 7472
    start_time_s: 1246.6
    waypoints: [[50.4532, 10.8899], [49.4152, 11.9305], [49.7954, 13.7442], [48.8426, 14.9505]]
  - id: 1144
    speed_mps: 246.7
    altitude_m: 8912
    start_time_s: 1079.2
    waypoints: [[49.2516, 12.4526], [46.8179, 17.1618]]
  - id: 1145
    speed_mps: 217.3
    altitude_m: 10581
    start_time_s: -535.2
    waypoints: [[48.1167, 10.0789], [45.4468, 9.0857]]
  - id: 1146
    speed_mps: 208.3
    altitude_m: 8698
    start_time_s: -892.9
    waypoints: [[45.3865, 12.4694], [47.1703, 6.4813]]
  - id: 1147
    speed_mps: 212.5
    altitude_m: 9999
    start_time_s: 1191.7
    waypoints: [[45.7860, 16.0430], [48.5726, 16.9695]]
  - id: 1148
    speed_mps: 225.6
    altitude_m: 6591
    start_time_s: 729.5
    waypoints: [[48.9715, 8.0199], [48.9796, 9.2378], [49.7694, 9.0473], [50.4825, 9.6108], [51.2457, 9.2339], [51.3822, 7.9737]]
  - id: 1149
    speed_mps: 214.1
    altitude_m: 7645
    start_time_s: 837.7
    waypoints: [[45.4076, 11.3726], [49.5859, 13.7448]]
  - id: 1150
    speed_mps: 237.0
    altitude_m: 7076
    start_time_s: 138.9
    waypoints: [[46.3889, 11.0847], [46.3641, 17.2327]]
  - id: 1151
    speed_mps: 218.4
    altitude_m: 10198
    start_time_s: 1420.2
    waypoints: [[47.1130, 6.1983], [47.7061, 7.3583], [47.1591, 8.5671], [48.0603, 9.1525], [48.4273, 10.5232], [49.3392, 11.0846]]
  - id: 1152
    speed_mps: 221.2
    altitude_m: 9309
    start_time_s: 206.4
    waypoints: [[45.4564, 9.5367], [45.8119, 10.8129], [44.9783, 11.4926], [44.8672, 12.8401]]
  - id: 1153
    speed_mps: 240.4
    altitude_m: 11494
    start_time_s: 1481.6
    waypoints: [[49.8784, 15.5890], [44.2936, 15.6072]]
  - id: 1154
    speed_mps: 248.8
    altitude_m: 9183
    start_time_s: -16.7
    waypoints: [[48.6513, 13.2278], [45.7704, 6.6079]]
  - id: 1155
    speed_mps: 250.9
    altitude_m: 10551
    start_time_s: 80.0
    waypoints: [[47.1184, 8.0450], [46.4197, 9.0742], [45.6702, 8.1366], [46.3515, 7.0972], [46.2984, 5.6619]]
  - id: 1156
    speed_mps: 244.9
    altitude_m: 10323
    start_time_s: 1488.3
    waypoints: [[48.4924, 9.8144], [45.1841, 15.7699]]
  - id: 1157
    speed_mps: 232.4
    altitude_m: 6292
    start_time_s: 1222.8
    waypoints: [[51.0800, 10.7255], [50.0631, 10.6337], [49.2863, 11.6518], [48.5188, 10.6332], [47.8126, 11.7337], [47.0685, 10.7053]]
  - id: 1158
    speed_mps: 257.1
    altitude_m: 6889
    start_time_s: -454.3
    waypoints: [[50.1483, 9.6965], [44.7457, 11.6202]]
  - id: 1159
    speed_mps: 253.1
    altitude_m: 8580
    start_time_s: -729.3
    waypoints: [[48.9672, 15.9053], [45.4209, 15.8597]]
  - id: 1160
    speed_mps: 240.6
    altitude_m: 7650
    start_time_s: 1116.9
    waypoints: [[46.5273, 15.3263], [46.9926, 13.8990], [48.0740, 13.8201], [48.9588, 14.7624], [50.0395, 14.8657], [50.5366, 16.3714]]
  - id: 1161
    speed_mps: 204.4
    altitude_m: 7712
    start_time_s: -390.0
    waypoints: [[50.2212, 19.4236], [47.2428, 14.0112]]
  - id: 1162
    speed_mps: 251.5
    altitude_m: 9448
    start_time_s: 909.4
    waypoints: [[50.7711, 11.6955], [46.9708, 9.8337]]
  - id: 1163
    speed_mps: 206.6
    altitude_m: 11626
    start_time_s: -333.5
    waypoints: [[47.7454, 9.0638], [49.9559, 13.7881]]
  - id: 1164
    speed_mps: 218.7
    altitude_m: 10126
    start_time_s: -234.0
    waypoints: [[48.0990, 14.3702], [44.0384, 16.2583]]
  - id: 1165
    speed_mps: 224.6
    altitude_m: 11931
    start_time_s: 470.7
    waypoints: [[46.9346, 17.8189], [49.0888, 14.7643]]
  - id: 1166
    speed_mps: 232.5
    altitude_m: 9924
    start_time_s: 1395.0
    waypoints: [[46.6954, 18.2052], [44.8259, 13.4890]]
  - id: 1167
    speed_mps: 255.1
    altitude_m: 10144
    start_time_s: -377.1
    waypoints: [[46.9714, 15.7395], [47.7264, 15.7022], [47.6561, 16.8195], [48.0014, 17.8202], [48.7513, 17.9569], [49.4300, 17.4506]]
  - id: 1168
    speed_mps: 239.0
    altitude_m: 7135
    start_time_s: 507.3
    waypoints: [[49.1992, 12.1777], [43.9886, 14.2658]]
  - id: 1169
    speed_mps: 217.7
    altitude_m: 9583
    start_time_s: 884.2
    waypoints: [[48.7243, 15.9337], [45.7929, 16.6400]]
  - id: 1170
    speed_mps: 246.4
    altitude_m: 10725
    start_time_s: 155.6
    waypoints: [[49.8015, 15.2468], [45.9140, 15.5964]]
  - id: 1171
    speed_mps: 201.8
    altitude_m: 11435
    start_time_s: -466.8
    waypoints: [[45.2392, 11.2613], [45.6961, 12.9623], [46.7695, 13.9637], [46.2300, 15.6459]]
  - id: 1172
    speed_mps: 236.2
    altitude_m: 8105
    start_time_s: -120.6
    waypoints: [[46.1018, 10.3036], [48.9700, 8.8892]]
  - id: 1173
    speed_mps: 237.1
    altitude_m: 8471
    start_time_s: 112.5
    waypoints: [[44.4542, 9.5966], [48.4406, 13.4633]]
  - id: 1174
    speed_mps: 203.5
    altitude_m: 9470
    start_time_s: 755.4
    waypoints: [[45.1669, 10.5056], [49.1281, 12.2335]]
  - id: 1175
    speed_mps: 225.9
    altitude_m: 6670
    start_time_s: -376.7
    waypoints: [[49.7675, 10.5386], [49.1936, 11.2866], [48.7977, 10.3121], [49.2161, 9.3594], [49.8481, 9.9875], [50.0620, 11.1080]]
  - id: 1176
    speed_mps: 244.8
    altitude_m: 6895
    start_time_s: 318.3
    waypoints: [[46.7489, 11.2821], [48.6812, 5.4410]]
  - id: 1177
    speed_mps: 221.1
    altitude_m: 9630
    start_time_s: 1339.6
    waypoints: [[49.0212, 6.3742], [48.5062, 10.7996]]
  - id: 1178
    speed_mps: 234.8
    altitude_m: 7113
    start_time_s: 105.4
    waypoints: [[49.5537, 8.0609], [46.1343, 13.0816]]
  - id: 1179
    speed_mps: 225.3
    altitude_m: 10201
    start_time_s: 1313.4
    waypoints: [[47.7584, 12.4894], [45.5732, 7.6234]]
  - id: 1180
    speed_mps: 217.8
    altitude_m: 9961
    start_time_s: -599.3
    waypoints: [[47.7246, 8.8691], [44.8768, 8.6126]]
  - id: 1181
    speed_mps: 224.5
    altitude_m: 11115
    start_time_s: -667.0
    waypoints: [[44.3409, 13.3960], [48.9765, 16.2900]]
  - id: 1182
    speed_mps: 257.1
    altitude_m: 6979
    start_time_s: -878.2
    waypoints: [[50.2056, 11.1400], [45.8515, 8.6672]]
  - id: 1183
    speed_mps: 247.6
    altitude_m: 8704
    start_time_s: 1345.6
    waypoints: [[49.8496, 7.3857], [49.2381, 9.1920], [50.2943, 10.4228], [49.3972, 11.9286]]
  - id: 1184
    speed_mps: 223.0
    altitude_m: 10304
    start_time_s: -677.3
    waypoints: [[49.4013, 16.9609], [48.3003, 10.2256]]
  - id: 1185
    speed_mps: 257.2
    altitude_m: 6443
    start_time_s: 1350.2
    waypoints: [[46.1028, 12.8127], [47.5911, 17.1244]]
  - id: 1186
    speed_mps: 254.3
    altitude_m: 7018
    start_time_s: 1165.5
    waypoints: [[48.2235, 6.0702], [46.2833, 11.9143]]
  - id: 1187
    speed_mps: 233.1
    altitude_m: 9929
    start_time_s: 1274.1
    waypoints: [[49.7481, 8.7962], [49.3484, 9.7367], [49.9323, 10.4119], [50.4759, 9.6520], [51.1015, 10.2454], [51.8101, 9.9669]]
  - id: 1188
    speed_mps: 223.7
    altitude_m: 7488
    start_time_s: 1308.6
    waypoints: [[47.8722, 11.2887], [43.8515, 9.7086]]
  - id: 1189
    speed_mps: 209.0
    altitude_m: 11745
    start_time_s: 933.2
    waypoints: [[47.7332, 12.4752], [47.9922, 8.3908]]
  - id: 1190
    speed_mps: 222.0
    altitude_m: 7149
    start_time_s: -150.2
    waypoints: [[48.9065, 15.7055], [47.6819, 15.6469], [47.6184, 13.8306], [46.8054, 12.4813], [47.0262, 10.7170]]
  - id: 1191
    speed_mps: 253.2
    altitude_m: 9523
    start_time_s: -95.8
    waypoints: [[46.0712, 14.6063], [46.8002, 15.3011], [46.6942, 16.5646], [45.8277, 16.7086], [45.7601, 17.9558], [44.9008, 18.1684]]
  - id: 1192
    speed_mps: 240.3
    altitude_m: 8285
    start_time_s: -633.3
    waypoints: [[48.9537, 13.3454], [44.4212, 10.4081]]
  - id: 1193
    speed_mps: 214.7
    altitude_m: 7099
    start_time_s: 399.2
    waypoints: [[48.9685, 6.6040], [47.2371, 12.9016]]
  - id: 1194
    speed_mps: 248.6
    altitude_m: 11889
    start_time_s: -190.6
    waypoints: [[49.4938, 12.5690], [48.8288, 11.6448], [48.0266, 12.2552], [47.1919, 11.7616], [46.9879, 13.0470]]
  - id: 1195
    speed_mps: 259.1
    altitude_m: 11031
    start_time_s: 310.6
    waypoints: [[45.9193, 12.4545], [46.3150, 17.1942]]
  - id: 1196
    speed_mps: 216.0
    altitude_m: 7177
    start_time_s: 509.6
    waypoints: [[45.3768, 12.5710], [45.9210, 19.1618]]
  - id: 1197
    speed_mps: 250.2
    altitude_m: 7600
    start_time_s: 1079.2
    waypoints: [[49.5380, 4.9940], [47.7481, 12.4580]]
  - id: 1198
    speed_mps: 230.7
    altitude_m: 11303
    start_time_s: 136.9
    waypoints: [[48.6465, 16.1374], [48.7013, 8.5252]]
  - id: 1199
    speed_mps: 218.1
    altitude_m: 7727
    start_time_s: -285.5
    waypoints: [[46.8878, 12.4964], [46.4269, 8.1499]]
  - id: 1200
    speed_mps: 217.0
    altitude_m: 6085
    start_time_s: 148.0
    waypoints: [[47.4585, 11.4113], [47.2340, 10.4209], [46.5447, 10.1865], [46.1059, 10.9905], [46.0357, 12.0055], [45.3286, 12.0466]]
  - id: 1201
    speed_mps: 258.6
    altitude_m: 10368
    start_time_s: 798.2
    waypoints: [[46.5156, 17.4981], [45.0115, 10.0355]]
  - id: 1202
    speed_mps: 242.7
    altitude_m: 7808
    start_time_s: -778.4
    waypoints: [[46.0871, 13.3991], [47.7278, 19.2803]]
  - id: 1203
    speed_mps: 254.5
    altitude_m: 9623
    start_time_s: 717.6
    waypoints: [[50.0787, 18.5784], [45.6029, 14.7492]]
  - id: 1204
    speed_mps: 225.0
    altitude_m: 7682
    start_time_s: -650.1
    waypoints: [[47.3332, 11.5526], [44.8612, 13.8501]]
  - id: 1205
    speed_mps: 213.6
    altitude_m: 8558
    start_time_s: 942.9
    waypoints: [[48.6998, 17.8286], [47.2069, 13.8010]]
  - id: 1206
    speed_mps: 258.2
    altitude_m: 9375
    start_time_s: 786.9
    waypoints: [[46.4312, 12.1186], [46.5743, 4.7890]]
  - id: 1207
    speed_mps: 236.3
    altitude_m: 11689
    start_time_s: 1117.7
    waypoints: [[45.2245, 17.0438], [46.3448, 16.4084], [46.7887, 14.7794], [45.8947, 13.6097], [46.7155, 12.3331]]
  - id: 1208
    speed_mps: 250.3
    altitude_m: 6039
    start_time_s: 1128.0
    waypoints: [[49.7131, 11.4527], [46.2200, 15.3734]]
  - id: 1209
    speed_mps: 229.0
    altitude_m: 7302
    start_time_s: -787.3
    waypoints: [[47.6050, 5.5318], [48.9493, 12.3448]]
  - id: 1210
    speed_mps: 236.8
    altitude_m: 8613
    start_time_s: 693.2
    waypoints: [[47.0122, 18.1558], [49.6812, 12.6861]]
  - id: 1211
    speed_mps: 241.8
    altitude_m: 9575
    start_time_s: -283.8
    waypoints: [[47.8727, 10.5999], [47.5065, 12.1913], [46.5104, 12.9802], [46.4636, 14.6230], [45.3405, 14.8280]]
  - id: 1212
    speed_mps: 225.1
    altitude_m: 7391
    start_time_s: -180.0
    waypoints: [[49.0668, 7.3417], [44.2341, 9.4883]]
  - id: 1213
    speed_mps: 252.8
    altitude_m: 11799
    start_time_s: -517.3
    waypoints: [[44.4166, 8.8050], [47.7464, 10.9835]]
  - id: 1214
    speed_mps: 209.2
    altitude_m: 8780
    start_time_s: 292.3
    waypoints: [[46.5715, 18.7567], [48.5452, 12.7258]]
  - id: 1215
    speed_mps: 230.8
    altitude_m: 11633
    start_time_s: 770.4
    waypoints: [[48.6340, 5.1957], [48.3505, 12.6231]]
  - id: 1216
    speed_mps: 256.1
    altitude_m: 11602
    start_time_s: 1497.7
    waypoints: [[48.8978, 5.0328], [46.3639, 12.5782]]
  - id: 1217
    speed_mps: 230.1
    altitude_m: 7534
    start_time_s: 591.2
    waypoints: [[43.6073, 14.7073], [47.9627, 15.0835]]
  - id: 1218
    speed_mps: 226.8
    altitude_m: 11460
    start_time_s: 628.5
    waypoints: [[50.7715, 16.2831], [47.2129, 16.7998]]
  - id: 1219
    speed_mps: 248.2
    altitude_m: 9939
    start_time_s: -317.8
    waypoints: [[46.4492, 12.3669], [47.2388, 13.2917], [48.2495, 13.3584], [49.0048, 14.3770], [49.1771, 15.8994]]
  - id: 1220
    speed_mps: 200.4
    altitude_m: 11986
    start_time_s: -528.9
    waypoints: [[45.4155, 10.1496], [46.9695, 6.9689]]
  - id: 1221
    speed_mps: 241.1
    altitude_m: 9855
    start_time_s: 1315.3
    waypoints: [[43.6730, 13.6042], [47.8106, 10.9602]]
  - id: 1222
    speed_mps: 229.2
    altitude_m: 6507
    start_time_s: 1192.6
    waypoints: [[46.3907, 10.4212], [50.0930, 6.2014]]
  - id: 1223
    speed_mps: 228.6
    altitude_m: 7441
    start_time_s: 307.2
    waypoints: [[46.5346, 12.9178], [49.0713, 9.3231]]
  - id: 1224
    speed_mps: 230.6
    altitude_m: 10818
    start_time_s: 305.3
    waypoints: [[48.2222, 14.3113], [43.9330, 12.2939]]
  - id: 1225
    speed_mps: 230.0
    altitude_m: 10060
    start_time_s: -658.4
    waypoints: [[51.3374, 8.1947], [46.5888, 11.5794]]
  - id: 1226
    speed_mps: 219.0
    altitude_m: 10316
    start_time_s: 925.7
    waypoints: [[49.0810, 7.4483], [47.4066, 10.9857]]
  - id: 1227
    speed_mps: 217.9
    altitude_m: 8158
    start_time_s: 1087.6
    waypoints: [[50.0440, 15.8467], [45.3321, 14.1336]]
  - id: 1228
    speed_mps: 204.7
    altitude_m: 6775
    start_time_s: -147.3
    waypoints: [[44.7959, 16.5080], [47.5132, 14.4073]]
  - id: 1229
    speed_mps: 224.9
    altitude_m: 7344
    start_time_s: -886.0
    waypoints: [[47.7880, 16.7585], [43.6359, 13.9233]]
  - id: 1230
    speed_mps: 258.2
    altitude_m: 8082
    start_time_s: -86.4
    waypoints: [[49.3758, 13.6149], [46.3200, 11.5792]]
  - id: 1231
    speed_mps: 250.2
    altitude_m: 11837
    start_time_s: 384.1
    waypoints: [[44.1480, 15.7552], [47.5812, 14.8462]]
  - id: 1232
    speed_mps: 208.8
    altitude_m: 7818
    start_time_s: -675.5
    waypoints: [[49.3602, 14.0776], [45.8475, 13.9554]]
  - id: 1233
    speed_mps: 209.5
    altitude_m: 7538
    start_time_s: -822.9
    waypoints: [[49.7408, 14.7199], [46.5369, 11.9791]]
  - id: 1234
    speed_mps: 205.5
    altitude_m: 8043
    start_time_s: -814.2
    waypoints: [[49.1243, 14.6949], [46.9862, 12.2843]]
  - id: 1235
    speed_mps: 257.8
    altitude_m: 11247
    start_time_s: 96.4
    waypoints: [[49.7383, 10.8007], [45.2446, 8.3167]]
  - id: 1236
    speed_mps: 231.4
    altitude_m: 9962
    start_time_s: -91.1
    waypoints: [[45.7752, 16.8435], [48.6705, 12.3326]]
  - id: 1237
    speed_mps: 208.1
    altitude_m: 9995
    start_time_s: -809.0
    waypoints: [[49.3634, 16.5961], [45.7342, 15.3107]]
  - id: 1238
    speed_mps: 214.6
    altitude_m: 11389
    start_time_s: 543.6
    waypoints: [[47.3298, 10.9691], [48.0952, 10.0474], [49.0795, 10.1063], [49.4048, 11.5306]]
  - id: 1239
    speed_mps: 211.7
    altitude_m: 10445
    start_time_s: 21.9
    waypoints: [[46.5776, 12.0788], [49.2778, 8.9837]]
  - id: 1240
    speed_mps: 252.5
    altitude_m: 10443
    start_time_s: -87.4
    waypoints: [[45.9680, 9.0223], [46.1363, 10.7200], [47.3216, 10.5649], [48.3302, 11.5058], [49.2181, 10.3033]]
  - id: 1241
    speed_mps: 235.4
    altitude_m: 7756
    start_time_s: 321.6
    waypoints: [[49.3315, 15.6482], [47.0729, 11.0685]]
  - id: 1242
    speed_mps: 220.6
    altitude_m: 11075
    start_time_s: 131.5
    waypoints: [[46.3739, 11.8836], [47.2336, 11.3418], [47.7538, 12.4940], [48.6638, 12.1629]]
  - id: 1243
    speed_mps: 251.8
    altitude_m: 7240
    start_time_s: 331.4
    waypoints: [[49.6616, 7.6507], [46.9324, 11.7426]]
  - id: 1244
    speed_mps: 218.4
    altitude_m: 11838
    start_time_s: 569.9
    waypoints: [[49.2464, 17.9079], [46.0488, 12.6366]]
  - id: 1245
    speed_mps: 200.9
    altitude_m: 10534
    start_time_s: 145.3
    waypoints: [[49.9036, 14.6819], [48.0157, 12.0006]]
  - id: 1246
    speed_mps: 211.0
    altitude_m: 7340
    start_time_s: -494.1
    waypoints: [[46.7461, 16.9184], [45.2306, 12.3233]]
  - id: 1247
    speed_mps: 211.9
    altitude_m: 8692
    start_time_s: -447.3
    waypoints: [[45.5999, 9.8850], [48.8616, 8.0255]]
  - id: 1248
    speed_mps: 257.0
    altitude_m: 10565
    start_time_s: -419.9
    waypoints: [[45.5306, 15.8419], [49.4178, 10.6918]]
  - id: 1249
    speed_mps: 234.3
    altitude_m: 9378
    start_time_s: 484.2
    waypoints: [[50.1307, 14.1488], [45.6720, 15.7014]]
  - id: 1250
    speed_mps: 203.7
    altitude_m: 11587
    start_time_s: 1368.2
    waypoints: [[48.5408, 18.2718], [48.0116, 17.4137], [48.5758, 16.6072], [49.3499, 16.7343], [49.5506, 17.8915]]
  - id: 1251
    speed_mps: 221.5
    altitude_m: 8089
    start_time_s: 569.7
    waypoints: [[46.9442, 5.4079], [49.0805, 12.3951]]
  - id: 1252
    speed_mps: 228.2
    altitude_m: 8453
    start_time_s: -214.4
    waypoints: [[48.6034, 9.4865], [45.5685, 8.1730]]
  - id: 1253
    speed_mps: 216.5
    altitude_m: 8746
    start_time_s: -285.7
    waypoints: [[47.7100, 11.6017], [47.0708, 16.3667]]
  - id: 1254
    speed_mps: 255.3
    altitude_m: 8039
    start_time_s: 241.3
    waypoints: [[45.6379, 10.1957], [45.9022, 11.4569], [45.0794, 12.0396], [44.3044, 11.3457], [44.6007, 10.1275], [45.4993, 9.8575]]
  - id: 1255
    speed_mps: 243.6
    altitude_m: 10994
    start_time_s: 367.9
    waypoints: [[45.5781, 17.7758], [45.6185, 16.2091], [46.4367, 15.1568], [45.8040, 13.8641], [45.7876, 12.2909]]
  - id: 1256
    speed_mps: 208.1
    altitude_m: 9210
    start_time_s: -841.1
    waypoints: [[45.9133, 8.3023], [49.5806, 10.2899]]
  - id: 1257
    speed_mps: 256.1
    altitude_m: 10589
    start_time_s: 1470.8
    waypoints: [[47.8372, 16.6850], [48.5165, 14.9106], [49.7297, 13.9569], [50.4473, 15.7655]]
  - id: 1258
    speed_mps: 253.2
    altitude_m: 8118
    start_time_s: 183.0
    waypoints: [[46.6478, 15.7449], [48.6368, 10.4499]]
  - id: 1259
    speed_mps: 215.7
    altitude_m: 9460
    start_time_s: 711.3
    waypoints: [[44.9486, 6.0495], [46.8164, 12.3981]]
  - id: 1260
    speed_mps: 244.3
    altitude_m: 10300
    start_time_s: 764.4
    waypoints: [[43.6383, 14.9609], [47.9607, 12.1248]]
  - id: 1261
    speed_mps: 206.6
    altitude_m: 7485
    start_time_s: -473.0
    waypoints: [[48.6995, 12.3436], [48.3595, 5.3541]]
  - id: 1262
    speed_mps: 241.6
    altitude_m: 9144
    start_time_s: 668.6
    waypoints: [[49.4207, 10.3237], [48.8531, 11.4576], [49.1244, 12.8196], [48.4944, 13.8666], [48.8325, 15.1849], [49.6794, 14.5814]]
  - id: 1263
    speed_mps: 211.7
    altitude_m: 11193
    start_time_s: -164.1
    waypoints: [[47.5775, 11.2510], [45.0812, 6.1800]]
  - id: 1264
    speed_mps: 227.8
    altitude_m: 8720
    start_time_s: 910.3
    waypoints: [[48.9564, 13.1972], [48.1204, 14.0544], [48.6417, 15.3577], [47.8043, 16.2067], [48.4489, 17.3726], [49.2987, 16.5414]]
  - id: 1265
    speed_mps: 210.8
    altitude_m: 11377
    start_time_s: 116.6
    waypoints: [[47.8765, 13.8919], [49.7182, 9.3275]]
  - id: 1266
    speed_mps: 215.2
    altitude_m: 9547
    start_time_s: 1085.9
    waypoints: [[48.1328, 10.7129], [49.1320, 17.1524]]
  - id: 1267
    speed_mps: 212.9
    altitude_m: 9463
    start_time_s: 570.1
    waypoints: [[47.9375, 15.2914], [47.9677, 14.4831], [48.4980, 14.6525], [48.5989, 13.8477], [48.3610, 13.1127], [48.4422, 12.3052]]
  - id: 1268
    speed_mps: 233.0
    altitude_m: 6693
    start_time_s: -508.6
    waypoints: [[46.3109, 15.4285], [47.2997, 15.1416], [47.8665, 13.9056], [47.6346, 12.4464], [48.6408, 12.3542], [49.1704, 11.0491]]
  - id: 1269
    speed_mps: 201.2
    altitude_m: 11600
    start_time_s: -664.9
    waypoints: [[48.7675, 9.4200], [49.0933, 15.2922]]
  - id: 1270
    speed_mps: 231.3
    altitude_m: 7238
    start_time_s: 1.8
    waypoints: [[46.6438, 11.1163], [49.8325, 14.1752]]
  - id: 1271
    speed_mps: 230.1
    altitude_m: 6292
    start_time_s: -777.4
    waypoints: [[47.7262, 13.9429], [45.4015, 9.8597]]
  - id: 1272
    speed_mps: 250.7
    altitude_m: 8017
    start_time_s: 1349.2
    waypoints: [[49.5014, 11.2820], [44.3077, 11.6974]]
  - id: 1273
    speed_mps: 208.3
    altitude_m: 6186
    start_time_s: -399.5
    waypoints: [[45.7082, 12.3174], [49.9736, 10.0347]]
  - id: 1274
    speed_mps: 239.4
    altitude_m: 10726
    start_time_s: 1251.5
    waypoints: [[49.1612, 11.6959], [48.5625, 17.5008]]
  - id: 1275
    speed_mps: 253.4
    altitude_m: 6699
    start_time_s: -687.8
    waypoints: [[47.1654, 9.7325], [47.7919, 10.5036], [48.5827, 10.2081], [48.7826, 9.0114], [48.0032, 8.6527]]
  - id: 1276
    speed_mps: 227.0
    altitude_m: 6208
    start_time_s: 196.9
    waypoints: [[45.5425, 17.1063], [49.1095, 15.4472]]
  - id: 1277
    speed_mps: 238.5
    altitude_m: 8405
    start_time_s: 177.5
    waypoints: [[50.5715, 17.1016], [49.9276, 16.6660], [49.7186, 17.7040], [50.2509, 18.4147], [50.7794, 17.6893], [50.3291, 16.8426]]
  - id: 1278
    speed_mps: 223.5
    altitude_m: 11346
    start_time_s: 623.4
    waypoints: [[49.7492, 12.5974], [46.0381, 15.0063]]
  - id: 1279
    speed_mps: 236.8
    altitude_m: 8372
    start_time_s: 1377.0
    waypoints: [[46.0789, 7.5616], [47.5462, 11.9781]]
  - id: 1280
    speed_mps: 253.2
    altitude_m: 11108
    start_time_s: -105.5
    waypoints: [[48.6743, 12.4889], [49.1701, 20.3984]]
  - id: 1281
    speed_mps: 222.4
    altitude_m: 11451
    start_time_s: -653.9
    waypoints: [[46.8094, 13.1417], [50.2006, 16.0108]]
  - id: 1282
    speed_mps: 235.6
    altitude_m: 8537
    start_time_s: 1488.1
    waypoints: [[45.0933, 9.5477], [49.0707, 10.5552]]
  - id: 1283
    speed_mps: 223.2
    altitude_m: 6867
    start_time_s: -340.7
    waypoints: [[45.5811, 5.9339], [45.8073, 12.6404]]
  - id: 1284
    speed_mps: 238.4
    altitude_m: 7339
    start_time_s: 555.2
    waypoints: [[50.5813, 16.6972], [46.5347, 16.7118]]
  - id: 1285
    speed_mps: 212.6
    altitude_m: 6509
    start_time_s: -805.5
    waypoints: [[45.5827, 12.3868], [46.7917, 19.1804]]
  - id: 1286
    speed_mps: 215.6
    altitude_m: 7281
    start_time_s: -523.7
    waypoints: [[45.3282, 13.4030], [50.2973, 14.4035]]
  - id: 1287
    speed_mps: 206.7
    altitude_m: 9916
    start_time_s: -17.9
    waypoints: [[45.0182, 11.2163], [46.4731, 6.9534]]
  - id: 1288
    speed_mps: 253.9
    altitude_m: 6417
    start_time_s: 674.0
    waypoints: [[44.9959, 11.2213], [48.3709, 15.6726]]
  - id: 1289
    speed_mps: 205.6
    altitude_m: 7643
    start_time_s: 238.1
    waypoints: [[45.8143, 10.1998], [46.7456, 10.8740], [46.1252, 12.0876], [45.3469, 11.0963], [45.4075, 9.6164]]
  - id: 1290
    speed_mps: 223.8
    altitude_m: 9142
    start_time_s: 864.4
    waypoints: [[47.7973, 14.4937], [46.2074, 7.7371]]
  - id: 1291
    speed_mps: 207.2
    altitude_m: 8026
    start_time_s: 549.2
    waypoints: [[49.9677, 12.8623], [46.4120, 12.9901]]
  - id: 1292
    speed_mps: 234.3
    altitude_m: 8460
    start_time_s: 219.2
    waypoints: [[44.8556, 12.7304], [48.7373, 10.2393]]
  - id: 1293
    speed_mps: 252.0
    altitude_m: 9260
    start_time_s: 1228.7
    waypoints: [[43.5675, 12.9947], [48.5014, 14.4479]]
  - id: 1294
    speed_mps: 228.0
    altitude_m: 7974
    start_time_s: -714.4
    waypoints: [[48.8846, 12.2272], [44.7273, 7.9227]]
  - id: 1295
    speed_mps: 233.8
    altitude_m: 6853
    start_time_s: 740.4
    waypoints: [[48.2603, 12.9368], [45.1263, 11.1372]]
  - id: 1296
    speed_mps: 259.0
    altitude_m: 6963
    start_time_s: 761.2
    waypoints: [[49.2458, 10.2165], [48.2780, 11.0679], [48.6954, 12.6339], [47.8262, 13.6917], [47.6330, 15.3299]]
  - id: 1297
    speed_mps: 215.2
    altitude_m: 10149
    start_time_s: 640.4
    waypoints: [[47.6617, 12.8975], [47.4199, 18.2724]]
  - id: 1298
    speed_mps: 221.9
    altitude_m: 11669
    start_time_s: 427.4
    waypoints: [[46.8522, 12.8690], [46.5191, 5.8971]]
  - id: 1299
    speed_mps: 214.7
    altitude_m: 10012
    start_time_s: 1281.9
    waypoints: [[45.9643, 11.1517], [46.9067, 10.7763], [46.6460, 9.4009], [45.6920, 9.0945], [44.8160, 9.7102], [44.6943, 11.0758]]
  - id: 1300
    speed_mps: 227.2
    altitude_m: 6796
    start_time_s: 1055.1
    waypoints: [[46.7130, 11.2441], [46.7416, 12.8894], [47.8625, 12.7003], [48.7573, 11.6671]]
  - id: 1301
    speed_mps: 241.8
    altitude_m: 9165
    start_time_s: -548.7
    waypoints: [[46.7087, 11.0978], [50.3861, 5.8825]]
  - id: 1302
    speed_mps: 219.4
    altitude_m: 6489
    start_time_s: 1154.6
    waypoints: [[48.2463, 12.0800], [47.8887, 11.3436], [48.2009, 10.5627], [47.7700, 9.9213], [47.9728, 9.0664], [48.5742, 9.2040]]
  - id: 1303
    speed_mps: 242.9
    altitude_m: 6326
    start_time_s: 479.7
    waypoints: [[44.5246, 9.0580], [47.0809, 16.2378]]
  - id: 1304
    speed_mps: 226.6
    altitude_m: 11605
    start_time_s: 988.2
    waypoints: [[47.6651, 14.7649], [48.3107, 14.0794], [48.9352, 14.8162], [49.6888, 14.4429], [49.5515, 13.2389]]
  - id: 1305
    speed_mps: 256.5
    altitude_m: 8031
    start_time_s: 70.6
    waypoints: [[48.9030, 15.6073], [45.2096, 11.3890]]
  - id: 1306
    speed_mps: 244.9
    altitude_m: 10376
    start_time_s: -198.2
    waypoints: [[50.1869, 15.6467], [46.6121, 17.4062]]
  - id: 1307
    speed_mps: 233.5
    altitude_m: 10358
    start_time_s: 433.8
    waypoints: [[49.4623, 5.6053], [47.5234, 11.5268]]
  - id: 1308
    speed_mps: 234.0
    altitude_m: 10001
    start_time_s: 1226.3
    waypoints: [[49.1708, 16.0587], [48.4766, 15.4495], [48.2990, 14.2720], [48.7889, 13.3132], [48.1622, 12.5587], [48.2676, 11.3658]]
  - id: 1309
    speed_mps: 246.1
    altitude_m: 6443
    start_time_s: 352.9
    waypoints: [[47.7115, 17.3908], [47.0030, 16.3270], [46.1099, 17.0148], [45.4251, 15.9494], [45.8762, 14.6556]]
  - id: 1310
    speed_mps: 217.0
    altitude_m: 11375
    start_time_s: 281.2
    waypoints: [[45.2957, 13.0349], [46.1217, 14.0963], [45.5825, 15.4890], [46.0685, 16.9208], [47.1570, 16.6060]]
  - id: 1311
    speed_mps: 232.3
    altitude_m: 9601
    start_time_s: -505.2
    waypoints: [[45.1408, 10.6812], [48.2430, 9.7361]]
  - id: 1312
    speed_mps: 255.4
    altitude_m: 7202
    start_time_s: 778.2
    waypoints: [[46.0402, 12.9840], [45.3309, 20.4572]]
  - id: 1313
    speed_mps: 207.8
    altitude_m: 11423
    start_time_s: 690.9
    waypoints: [[50.2105, 11.4752], [46.0919, 13.2397]]
  - id: 1314
    speed_mps: 249.0
    altitude_m: 11870
    start_time_s: 416.2
    waypoints: [[44.3173, 16.3827], [49.9339, 15.1578]]
  - id: 1315
    speed_mps: 248.5
    altitude_m: 8973
    start_time_s: 483.5
    waypoints: [[46.0669, 11.1983], [49.6294, 13.9221]]
  - id: 1316
    speed_mps: 224.2
    altitude_m: 9833
    start_time_s: -893.5
    waypoints: [[46.2352, 11.9464], [50.8425, 10.6461]]
  - id: 1317
    speed_mps: 214.8
    altitude_m: 6886
    start_time_s: -205.8
    waypoints: [[47.7451, 14.8359], [44.2245, 16.4076]]
  - id: 1318
    speed_mps: 236.4
    altitude_m: 9058
    start_time_s: -424.1
    waypoints: [[48.2493, 6.1958], [49.5791, 10.7831]]
  - id: 1319
    speed_mps: 253.4
    altitude_m: 10339
    start_time_s: 1045.7
    waypoints: [[51.2031, 15.2614], [46.2816, 12.1608]]
  - id: 1320
    speed_mps: 227.7
    altitude_m: 7870
    start_time_s: 746.9
    waypoints: [[50.9958, 8.8831], [46.4068, 12.1091]]
  - id: 1321
    speed_mps: 234.4
    altitude_m: 6472
    start_time_s: -475.3
    waypoints: [[43.6561, 7.6079], [48.3768, 10.1509]]
  - id: 1322
    speed_mps: 210.1
    altitude_m: 9961
    start_time_s: -400.5
    waypoints: [[47.0243, 13.4185], [49.3665, 8.5008]]
  - id: 1323
    speed_mps: 248.1
    altitude_m: 7091
    start_time_s: -719.3
    waypoints: [[44.7171, 14.4140], [48.9914, 16.2024]]
  - id: 1324
    speed_mps: 258.5
    altitude_m: 8013
    start_time_s: -728.6
    waypoints: [[48.2425, 8.4038], [45.8073, 13.8618]]
  - id: 1325
    speed_mps: 238.5
    altitude_m: 11282
    start_time_s: 315.6
    waypoints: [[49.9499, 8.6956], [46.8329, 8.1409]]
  - id: 1326
    speed_mps: 203.7
    altitude_m: 6275
    start_time_s: -342.9
    waypoints: [[46.6790, 8.2128], [46.1968, 9.4347], [45.2708, 9.0198], [45.5752, 7.7072]]
  - id: 1327
    speed_mps: 227.8
    altitude_m: 6912
    start_time_s: 1161.1
    waypoints: [[48.0978, 15.4833], [44.1816, 14.8139]]
  - id: 1328
    speed_mps: 243.2
    altitude_m: 7459
    start_time_s: 544.1
    waypoints: [[46.0455, 4.5284], [45.7523, 12.6255]]
  - id: 1329
    speed_mps: 246.1
    altitude_m: 7759
    start_time_s: 1188.4
    waypoints: [[48.3704, 12.2206], [46.3292, 18.6205]]
  - id: 1330
    speed_mps: 203.3
    altitude_m: 11935
    start_time_s: -670.2
    waypoints: [[48.9540, 14.2262], [45.0385, 11.8588]]
  - id: 1331
    speed_mps: 226.9
    altitude_m: 11230
    start_time_s: 318.9
    waypoints: [[48.8832, 6.5296], [46.4803, 11.4558]]
  - id: 1332
    speed_mps: 252.0
    altitude_m: 9470
    start_time_s: 1497.6
    waypoints: [[46.5667, 17.2576], [47.1836, 16.5872], [46.6574, 15.7671], [47.2715, 15.0901], [46.7953, 14.2051], [46.1702, 14.8542]]
  - id: 1333
    speed_mps: 236.3
    altitude_m: 6540
    start_time_s: 124.3
    waypoints: [[45.5760, 13.1490], [47.4257, 8.2403]]
  - id: 1334
    speed_mps: 250.0
    altitude_m: 10752
    start_time_s: 835.1
    waypoints: [[50.6925, 17.3220], [49.2465, 15.3286], [47.5658, 16.7653], [46.7546, 19.3450]]
  - id: 1335
    speed_mps: 204.8
    altitude_m: 10799
    start_time_s: 1469.8
    waypoints: [[45.6219, 11.9614], [46.2502, 11.7617], [46.1191, 10.8517], [46.4632, 10.0647], [45.8888, 9.6457], [45.7948, 8.7319]]
  - id: 1336
    speed_mps: 205.4
    altitude_m: 9991
    start_time_s: -129.2
    waypoints: [[48.5379, 12.0331], [46.6795, 16.6213]]
  - id: 1337
    speed_mps: 259.8
    altitude_m: 11933
    start_time_s: 1438.9
    waypoints: [[44.3901, 16.7978], [47.6673, 14.6379]]
  - id: 1338
    speed_mps: 221.9
    altitude_m: 10531
    start_time_s: 1180.4
    waypoints: [[46.7379, 15.7331], [46.5474, 14.2213], [47.0982, 12.9059], [47.9073, 13.9086], [48.9264, 13.4962]]
  - id: 1339
    speed_mps: 241.3
    altitude_m: 8250
    start_time_s: 1351.9
    waypoints: [[46.8442, 11.1397], [49.9268, 7.1721]]
  - id: 1340
    speed_mps: 222.3
    altitude_m: 10326
    start_time_s: -617.1
    waypoints: [[49.3883, 14.0868], [44.8588, 16.1392]]
  - id: 1341
    speed_mps: 239.3
    altitude_m: 8961
    start_time_s: 1179.4
    waypoints: [[43.8393, 13.9695], [48.6926, 13.4809]]
  - id: 1342
    speed_mps: 256.5
    altitude_m: 10956
    start_time_s: -351.4
    waypoints: [[45.6168, 8.4699], [49.0016, 14.0281]]
  - id: 1343
    speed_mps: 256.0
    altitude_m: 9791
    start_time_s: 1470.3
    waypoints: [[49.3531, 11.8651], [48.6222, 11.1366], [48.7947, 9.8391], [49.4703, 8.9931], [49.3159, 7.6724]]
  - id: 1344
    speed_mps: 242.7
    altitude_m: 9361
    start_time_s: -662.7
    waypoints: [[47.4726, 10.7979], [49.0187, 16.3369]]
  - id: 1345
    speed_mps: 250.1
    altitude_m: 11698
    start_time_s: -7.3
    waypoints: [[44.6505, 13.4416], [48.6208, 7.5807]]
  - id: 1346
    speed_mps: 217.6
    altitude_m: 9066
    start_time_s: -807.5
    waypoints: [[48.0958, 12.3618], [49.4518, 7.9446]]
  - id: 1347
    speed_mps: 237.6
    altitude_m: 9154
    start_time_s: 1119.3
    waypoints: [[47.7744, 20.0769], [47.2224, 18.3661], [47.9503, 16.8034], [49.0477, 17.8003], [48.6103, 19.6292]]
  - id: 1348
    speed_mps: 244.8
    altitude_m: 8677
    start_time_s: 1189.2
    waypoints: [[47.7631, 16.4296], [47.1319, 15.3190], [47.1340, 13.8768], [48.1096, 14.0301], [48.7484, 15.1524]]
  - id: 1349
    speed_mps: 214.8
    altitude_m: 10172
    start_time_s: 223.5
    waypoints: [[47.0794, 16.4645], [44.9752, 13.9141]]
  - id: 1350
    speed_mps: 248.8
    altitude_m: 11173
    start_time_s: 392.6
    waypoints: [[45.7390, 17.7598], [50.8312, 14.5750]]
  - id: 1351
    speed_mps: 201.4
    altitude_m: 10978
    start_time_s: 1167.5
    waypoints: [[47.4562, 16.5884], [49.1066, 12.1830]]
  - id: 1352
    speed_mps: 250.6
    altitude_m: 11995
    start_time_s: 325.0
    waypoints: [[48.0456, 13.7405], [47.9149, 15.7484], [46.5733, 15.9747], [46.7408, 17.9270]]
  - id: 1353
    speed_mps: 229.4
    altitude_m: 6310
    start_time_s: 1208.1
    waypoints: [[49.8081, 17.9757], [48.6589, 17.0976], [48.8051, 15.1630], [49.9278, 14.2051], [51.2109, 14.2934]]
  - id: 1354
    speed_mps: 218.5
    altitude_m: 6327
    start_time_s: 1001.4
    waypoints: [[45.4830, 15.7519], [47.8140, 12.0698]]
  - id: 1355
    speed_mps: 238.1
    altitude_m: 8739
    start_time_s: 500.2
    waypoints: [[46.0139, 14.4174], [50.3474, 9.4460]]
  - id: 1356
    speed_mps: 233.6
    altitude_m: 9965
    start_time_s: 908.5
    waypoints: [[49.4072, 16.7499], [44.7841, 14.9783]]
  - id: 1357
    speed_mps: 224.4
    altitude_m: 8939
    start_time_s: -166.8
    waypoints: [[48.3401, 14.6734], [43.9652, 10.7734]]
  - id: 1358
    speed_mps: 235.2
    altitude_m: 10630
    start_time_s: 1419.2
    waypoints: [[47.4808, 6.7666], [44.3818, 10.3421]]
  - id: 1359
    speed_mps: 236.8
    altitude_m: 11287
    start_time_s: 1380.6
    waypoints: [[45.6303, 18.0364], [47.9635, 13.2058]]
  - id: 1360
    speed_mps: 215.8
    altitude_m: 6393
    start_time_s: -539.5
    waypoints: [[48.5979, 9.7584], [45.2001, 12.2850]]
  - id: 1361
    speed_mps: 257.3
    altitude_m: 10688
    start_time_s: 1228.7
    waypoints: [[48.2686, 16.5600], [44.2163, 16.1637]]
  - id: 1362
    speed_mps: 251.2
    altitude_m: 6681
    start_time_s: 784.4
    waypoints: [[45.1622, 16.8406], [49.5966, 13.0133]]
  - id: 1363
    speed_mps: 247.9
    altitude_m: 6906
    start_time_s: 229.4
    waypoints: [[46.6874, 15.3412], [46.1388, 13.4078], [47.4371, 12.4932], [48.0996, 10.5886]]
  - id: 1364
    speed_mps: 239.8
    altitude_m: 8309
    start_time_s: -669.2
    waypoints: [[49.2165, 5.9617], [49.0533, 7.7733], [47.9000, 7.2933], [47.3264, 5.7357]]
  - id: 1365
    speed_mps: 223.2
    altitude_m: 7857
    start_time_s: 45.3
    waypoints: [[48.7677, 9.9756], [46.0116, 8.9534]]
  - id: 1366
    speed_mps: 242.4
    altitude_m: 8468
    start_time_s: -654.2
    waypoints: [[44.2566, 10.6528], [44.8868, 11.0073], [45.1564, 10.1258], [45.7935, 10.4600], [45.4799, 11.3210], [45.5655, 12.2823]]
  - id: 1367
    speed_mps: 202.7
    altitude_m: 11716
    start_time_s: -153.3
    waypoints: [[46.9202, 14.7634], [46.6135, 9.8875]]
  - id: 1368
    speed_mps: 230.2
    altitude_m: 7884
    start_time_s: 927.5
    waypoints: [[45.8001, 17.5968], [45.9634, 12.0606]]
  - id: 1369
    speed_mps: 242.8
    altitude_m: 8996
    start_time_s: 981.5
    waypoints: [[48.1555, 13.9941], [47.9982, 11.8940], [46.5865, 11.9246], [46.4363, 13.9647]]
  - id: 1370
    speed_mps: 209.2
    altitude_m: 10174
    start_time_s: 1015.6
    waypoints: [[45.0412, 6.7598], [46.0319, 8.1264], [47.3735, 8.5825], [48.2936, 7.0550]]
  - id: 1371
    speed_mps: 202.5
    altitude_m: 9113
    start_time_s: -510.0
    waypoints: [[49.0434, 14.3619], [48.7868, 9.0253]]
  - id: 1372
    speed_mps: 245.0
    altitude_m: 6994
    start_time_s: -431.3
    waypoints: [[43.3424, 14.9104], [44.9114, 14.8474], [45.4016, 16.9621], [46.9689, 17.0871]]
  - id: 1373
    speed_mps: 205.5
    altitude_m: 10382
    start_time_s: 1469.0
    waypoints: [[46.6368, 16.4529], [47.4884, 12.6906]]
  - id: 1374
    speed_mps: 243.1
    altitude_m: 8524
    start_time_s: 891.8
    waypoints: [[46.4558, 14.2437], [46.8392, 13.0445], [46.3304, 11.9499], [46.7090, 10.7503], [46.1357, 9.7286], [45.3507, 10.3827]]
  - id: 1375
    speed_mps: 242.4
    altitude_m: 10043
    start_time_s: -140.6
    waypoints: [[44.7927, 6.9162], [48.8552, 11.2964]]
  - id: 1376
    speed_mps: 257.7
    altitude_m: 7639
    start_time_s: 417.6
    waypoints: [[47.8321, 7.3904], [47.4629, 16.1393]]
  - id: 1377
    speed_mps: 204.4
    altitude_m: 7193
    start_time_s: 64.0
    waypoints: [[48.5030, 8.8464], [45.2971, 10.9611]]
  - id: 1378
    speed_mps: 229.1
    altitude_m: 10339
    start_time_s: -891.5
    waypoints: [[47.7882, 16.1541], [49.6597, 12.4477]]
  - id: 1379
    speed_mps: 204.8
    altitude_m: 8525
    start_time_s: 79.7
    waypoints: [[49.3092, 9.4713], [46.4538, 10.9994]]
  - id: 1380
    speed_mps: 241.3
    altitude_m: 8619
    start_time_s: 159.7
    waypoints: [[49.4777, 14.8128], [44.3287, 12.2283]]
  - id: 1381
    speed_mps: 200.6
    altitude_m: 9385
    start_time_s: 1210.6
    waypoints: [[49.5392, 11.3927], [48.0539, 14.5944]]
  - id: 1382
    speed_mps: 220.5
    altitude_m: 8122
    start_time_s: 918.3
    waypoints: [[48.4098, 15.3111], [46.4706, 8.9012]]
  - id: 1383
    speed_mps: 210.4
    altitude_m: 10149
    start_time_s: 921.1
    waypoints: [[47.4952, 13.4714], [45.2624, 16.1144]]
  - id: 1384
    speed_mps: 233.2
    altitude_m: 10439
    start_time_s: -738.6
    waypoints: [[46.7938, 12.5063], [48.3529, 6.5404]]
  - id: 1385
    speed_mps: 213.7
    altitude_m: 11662
    start_time_s: 589.4
    waypoints: [[48.1772, 11.6648], [45.5772, 16.1831]]
  - id: 1386
    speed_mps: 256.3
    altitude_m: 7617
    start_time_s: 690.2
    waypoints: [[49.0455, 15.4742], [49.0083, 14.3969], [49.3916, 13.4869], [49.0910, 12.5061], [49.3662, 11.5083], [49.9736, 12.0686]]
  - id: 1387
    speed_mps: 258.3
    altitude_m: 8470
    start_time_s: -679.2
    waypoints: [[48.2756, 13.0382], [47.9736, 14.5201], [46.9882, 14.9846], [46.1937, 14.0210], [45.1597, 13.9855]]
  - id: 1388
    speed_mps: 205.4
    altitude_m: 11626
    start_time_s: 486.7
    waypoints: [[49.6019, 12.7587], [46.7151, 11.2103]]
  - id: 1389
    speed_mps: 254.3
    altitude_m: 10972
    start_time_s: -871.0
    waypoints: [[46.6930, 13.7018], [49.9552, 16.7168]]
  - id: 1390
    speed_mps: 228.9
    altitude_m: 8501
    start_time_s: -136.9
    waypoints: [[48.4422, 15.2462], [44.6394, 18.1376]]
  - id: 1391
    speed_mps: 232.9
    altitude_m: 9200
    start_time_s: 1369.1
    waypoints: [[50.0201, 10.4501], [45.7307, 9.1597]]
  - id: 1392
    speed_mps: 251.1
    altitude_m: 6632
    start_time_s: -376.5
    waypoints: [[47.9386, 13.4643], [44.2350, 7.7804]]
  - id: 1393
    speed_mps: 259.6
    altitude_m: 8554
    start_time_s: 225.9
    waypoints: [[49.4127, 11.3979], [45.7343, 15.6238]]
  - id: 1394
    speed_mps: 200.9
    altitude_m: 8594
    start_time_s: -771.1
    waypoints: [[47.0366, 9.7638], [44.3890, 10.8334]]
  - id: 1395
    speed_mps: 253.5
    altitude_m: 7549
    start_time_s: 1487.1
    waypoints: [[45.3489, 11.6586], [45.9964, 18.9684]]
  - id: 1396
    speed_mps: 236.3
    altitude_m: 8355
    start_time_s: -64.3
    waypoints: [[47.6478, 16.0804], [45.2792, 10.7731]]
  - id: 1397
    speed_mps: 243.6
    altitude_m: 9662
    start_time_s: -708.1
    waypoints: [[47.1306, 15.3293], [50.7947, 9.6553]]
  - id: 1398
    speed_mps: 255.3
    altitude_m: 10234
    start_time_s: -480.1
    waypoints: [[47.4117, 12.2342], [45.0837, 19.2325]]
  - id: 1399
    speed_mps: 219.5
    altitude_m: 6277
    start_time_s: 950.0
    waypoints: [[50.5924, 10.9382], [49.4175, 12.1249], [50.1064, 14.0130], [49.5131, 15.9793]]
  - id: 1400
    speed_mps: 254.6
    altitude_m: 9047
    start_time_s: 432.8
    waypoints: [[50.8902, 10.4276], [46.8508, 12.5930]]
  - id: 1401
    speed_mps: 214.8
    altitude_m: 6873
    start_time_s: 1247.6
    waypoints: [[47.2313, 13.4099], [49.0382, 17.1920]]
  - id: 1402
    speed_mps: 222.5
    altitude_m: 6008
    start_time_s: -350.6
    waypoints: [[46.4285, 10.5702], [50.0655, 13.1893]]
  - id: 1403
    speed_mps: 253.6
    altitude_m: 9227
    start_time_s: 118.6
    waypoints: [[49.2757, 12.6726], [48.5061, 20.5268]]
  - id: 1404
    speed_mps: 258.1
    altitude_m: 9507
    start_time_s: 1338.0
    waypoints: [[49.7419, 10.9180], [45.0878, 13.8256]]
  - id: 1405
    speed_mps: 211.9
    altitude_m: 9946
    start_time_s: -707.6
    waypoints: [[47.3170, 16.4694], [46.1117, 9.4658]]
  - id: 1406
    speed_mps: 236.3
    altitude_m: 8163
    start_time_s: -181.2
    waypoints: [[46.9539, 5.7129], [47.0916, 7.0264], [47.9648, 7.3840], [48.7837, 6.8007], [49.4889, 7.6699], [49.4381, 9.0616]]
  - id: 1407
    speed_mps: 223.9
    altitude_m: 6247
    start_time_s: 679.4
    waypoints: [[48.4625, 10.3749], [47.7644, 9.2621], [46.8197, 9.8272], [47.0545, 11.2801]]
  - id: 1408
    speed_mps: 227.4
    altitude_m: 6547
    start_time_s: 1480.2
    waypoints: [[47.4355, 9.4301], [46.8287, 10.4136], [45.9819, 9.9577], [45.5485, 11.0937], [46.1252, 12.0916], [47.0231, 12.2342]]
  - id: 1409
    speed_mps: 229.2
    altitude_m: 6623
    start_time_s: -317.9
    waypoints: [[44.3506, 9.2815], [45.2535, 9.8378], [45.9973, 8.9136], [45.8816, 7.5064], [46.8592, 7.3274], [46.6848, 5.9113]]
  - id: 1410
    speed_mps: 221.6
    altitude_m: 8542
    start_time_s: -452.2
    waypoints: [[48.7943, 11.0355], [44.2778, 11.0059]]
  - id: 1411
    speed_mps: 232.5
    altitude_m: 8514
    start_time_s: 767.9
    waypoints: [[49.2842, 15.6597], [44.2462, 15.5260]]
  - id: 1412
    speed_mps: 237.0
    altitude_m: 9863
    start_time_s: 808.1
    waypoints: [[50.6163, 15.0983], [46.8194, 14.9668]]
  - id: 1413
    speed_mps: 239.5
    altitude_m: 10006
    start_time_s: 80.3
    waypoints: [[46.1732, 19.6353], [47.9323, 12.8282]]
  - id: 1414
    speed_mps: 255.7
    altitude_m: 9950
    start_time_s: 998.7
    waypoints: [[46.0000, 5.3975], [46.3851, 7.3865], [47.7287, 6.6691], [48.1618, 8.7033]]
  - id: 1415
    speed_mps: 247.0
    altitude_m: 11183
    start_time_s: 382.5
    waypoints: [[44.6065, 13.7680], [47.5843, 18.4796]]
  - id: 1416
    speed_mps: 237.1
    altitude_m: 9964
    start_time_s: 490.1
    waypoints: [[44.5612, 14.1551], [46.1308, 14.0645], [47.2387, 15.6880], [46.1182, 17.2928]]
  - id: 1417
    speed_mps: 251.8
    altitude_m: 7315
    start_time_s: -147.6
    waypoints: [[46.0278, 12.2502], [47.9830, 6.8433]]
  - id: 1418
    speed_mps: 254.3
    altitude_m: 6138
    start_time_s: -732.6
    waypoints: [[49.4496, 13.0588], [45.5336, 13.8403]]
  - id: 1419
    speed_mps: 258.1
    altitude_m: 10759
    start_time_s: 504.3
    waypoints: [[45.8115, 11.9194], [46.9100, 7.4561]]
  - id: 1420
    speed_mps: 259.6
    altitude_m: 11958
    start_time_s: -242.1
    waypoints: [[47.8021, 12.5376], [47.0610, 12.5527], [47.0676, 13.6409], [47.7984, 13.8244], [48.0496, 12.7837], [47.5618, 11.9527]]
  - id: 1421
    speed_mps: 227.2
    altitude_m: 9080
    start_time_s: 583.5
    waypoints: [[47.4493, 12.6078], [45.1161, 9.2733]]
  - id: 1422
    speed_mps: 240.5
    altitude_m: 11193
    start_time_s: 1325.5
    waypoints: [[48.0542, 15.3714], [44.6096, 17.1755]]
  - id: 1423
    speed_mps: 235.2
    altitude_m: 6765
    start_time_s: 1409.7
    waypoints: [[47.0168, 17.4818], [46.2702, 9.9833]]
  - id: 1424
    speed_mps: 239.4
    altitude_m: 8131
    start_time_s: 1385.7
    waypoints: [[50.7934, 8.6631], [46.6637, 14.0350]]
  - id: 1425
    speed_mps: 232.6
    altitude_m: 6320
    start_time_s: 704.5
    waypoints: [[48.6085, 10.1558], [43.4710, 9.9087]]
  - id: 1426
    speed_mps: 255.3
    altitude_m: 10691
    start_time_s: 901.0
    waypoints: [[44.4863, 6.7358], [47.1187, 12.8431]]
  - id: 1427
    speed_mps: 224.3
    altitude_m: 10802
    start_time_s: 353.3
    waypoints: [[45.5388, 14.2695], [49.5317, 12.1463]]
  - id: 1428
    speed_mps: 207.8
    altitude_m: 6578
    start_time_s: 35.5
    waypoints: [[46.3253, 10.3784], [49.1662, 8.6400]]
  - id: 1429
    speed_mps: 218.9
    altitude_m: 7323
    start_time_s: -353.1
    waypoints: [[45.5031, 14.5737], [49.2894, 12.5838]]
  - id: 1430
    speed_mps: 228.2
    altitude_m: 9089
    start_time_s: 1295.9
    waypoints: [[43.7218, 9.6622], [48.4552, 11.0800]]
  - id: 1431
    speed_mps: 207.1
    altitude_m: 8791
    start_time_s: 593.6
    waypoints: [[47.2901, 19.7466], [48.9065, 13.4152]]
  - id: 1432
    speed_mps: 225.9
    altitude_m: 9061
    start_time_s: 1336.9
    waypoints: [[45.5272, 19.7935], [46.5972, 12.4624]]
  - id: 1433
    speed_mps: 201.7
    altitude_m: 6528
    start_time_s: 753.6
    waypoints: [[47.2937, 7.5169], [47.0210, 12.3886]]
  - id: 1434
    speed_mps: 219.6
    altitude_m: 11563
    start_time_s: -155.7
    waypoints: [[47.1254, 14.6644], [48.4179, 10.2861]]
  - id: 1435
    speed_mps: 206.1
    altitude_m: 10301
    start_time_s: 952.7
    waypoints: [[46.6038, 9.7323], [49.5638, 15.3321]]
  - id: 1436
    speed_mps: 228.2
    altitude_m: 10068
    start_time_s: 161.1
    waypoints: [[44.7771, 11.8788], [49.5468, 10.9795]]
  - id: 1437
    speed_mps: 202.9
    altitude_m: 7511
    start_time_s: 189.3
    waypoints: [[44.8091, 15.7395], [46.9147, 12.1172]]
  - id: 1438
    speed_mps: 201.6
    altitude_m: 7520
    start_time_s: -455.4
    waypoints: [[45.7311, 12.3796], [47.7979, 7.8192]]
  - id: 1439
    speed_mps: 222.2
    altitude_m: 6164
    start_time_s: 587.3
    waypoints: [[48.1242, 9.3337], [44.0734, 12.8232]]
  - id: 1440
    speed_mps: 219.9
    altitude_m: 6204
    start_time_s: 1292.4
    waypoints: [[45.5143, 12.6093], [46.0797, 7.9453]]
  - id: 1441
    speed_mps: 241.1
    altitude_m: 6011
    start_time_s: 1154.8
    waypoints: [[47.3295, 8.3861], [45.7731, 14.4826]]
  - id: 1442
    speed_mps: 214.0
    altitude_m: 7624
    start_time_s: 1471.2
    waypoints: [[48.5050, 11.1801], [47.3637, 16.7011]]
  - id: 1443
    speed_mps: 257.9
    altitude_m: 11551
    start_time_s: -319.9
    waypoints: [[50.2269, 14.2248], [48.6328, 13.4479], [47.6661, 11.4026], [46.2102, 12.6077]]
  - id: 1444
    speed_mps: 242.9
    altitude_m: 9394
    start_time_s: 103.9
    waypoints: [[47.7666, 18.6794], [47.2275, 13.7935]]
  - id: 1445
    speed_mps: 231.3
    altitude_m: 9430
    start_time_s: -501.0
    waypoints: [[47.0646, 17.5826], [50.4049, 11.4817]]
  - id: 1446
    speed_mps: 216.9
    altitude_m: 11440
    start_time_s: 1043.2
    waypoints: [[46.4410, 16.9992], [45.3676, 12.3040]]
  - id: 1447
    speed_mps: 230.6
    altitude_m: 10073
    start_time_s: 1369.2
    waypoints: [[49.1808, 14.0657], [46.4144, 11.5966]]
  - id: 1448
    speed_mps: 201.1
    altitude_m: 9729
    start_time_s: -104.0
    waypoints: [[48.3462, 14.9697], [45.5829, 11.9529]]
  - id: 1449
    speed_mps: 239.1
    altitude_m: 8633
    start_time_s: -600.9
    waypoints: [[46.3327, 6.6345], [46.0740, 7.7257], [46.8358, 8.0720], [47.3366, 8.9852], [48.0884, 8.5860]]
  - id: 1450
    speed_mps: 212.4
    altitude_m: 9061
    start_time_s: 1483.4
    waypoints: [[47.0774, 9.6631], [46.8097, 11.8099], [45.4472, 12.6797], [45.6867, 14.7802]]
  - id: 1451
    speed_mps: 213.4
    altitude_m: 8818
    start_time_s: 178.9
    waypoints: [[47.5153, 12.7157], [48.3876, 6.8896]]
  - id: 1452
    speed_mps: 219.1
    altitude_m: 7262
    start_time_s: 980.1
    waypoints: [[48.1413, 10.4220], [47.7645, 11.0553], [47.2482, 10.7071], [46.7246, 11.0270], [46.3917, 11.6952], [46.8360, 12.2088]]
  - id: 1453
    speed_mps: 235.6
    altitude_m: 6367
    start_time_s: -745.7
    waypoints: [[49.3162, 17.2475], [44.6790, 13.0725]]
  - id: 1454
    speed_mps: 241.3
    altitude_m: 11945
    start_time_s: 1185.1
    waypoints: [[45.5760, 9.4673], [48.8505, 10.9269]]
  - id: 1455
    speed_mps: 217.0
    altitude_m: 8081
    start_time_s: -631.5
    waypoints: [[46.6392, 14.4564], [49.2054, 17.2120]]
  - id: 1456
    speed_mps: 220.7
    altitude_m: 9178
    start_time_s: -54.6
    waypoints: [[47.6053, 13.5041], [44.4609, 14.2439]]
  - id: 1457
    speed_mps: 219.2
    altitude_m: 6359
    start_time_s: 549.2
    waypoints: [[44.0313, 14.1728], [44.9808, 14.2606], [45.6390, 15.2379], [46.2373, 14.1737], [47.1603, 14.5115]]
  - id: 1458
    speed_mps: 229.0
    altitude_m: 7871
    start_time_s: 1491.9
    waypoints: [[46.9547, 19.4280], [46.6561, 18.0089], [45.6753, 18.3930], [46.0262, 19.7623], [47.0362, 19.5994], [47.2462, 18.1376]]
  - id: 1459
    speed_mps: 211.3
    altitude_m: 9251
    start_time_s: 657.4
    waypoints: [[46.0566, 13.6874], [48.7889, 13.9875]]
  - id: 1460
    speed_mps: 240.9
    altitude_m: 7578
    start_time_s: 857.7
    waypoints: [[49.0416, 16.5816], [46.2740, 10.9330]]
  - id: 1461
    speed_mps: 235.9
    altitude_m: 8323
    start_time_s: 1178.2
    waypoints: [[46.3917, 13.0118], [47.9530, 9.2496]]
  - id: 1462
    speed_mps: 230.7
    altitude_m: 10424
    start_time_s: -223.4
    waypoints: [[45.6217, 14.4615], [48.7667, 16.6912]]
  - id: 1463
    speed_mps: 218.7
    altitude_m: 8930
    start_time_s: 728.2
    waypoints: [[45.5190, 12.2880], [46.0742, 11.2905], [45.3879, 10.4788], [44.7849, 11.4059], [44.1180, 10.5804], [43.3130, 11.1053]]
  - id: 1464
    speed_mps: 218.6
    altitude_m: 8215
    start_time_s: 964.3
    waypoints: [[48.4492, 8.8411], [44.2458, 12.0939]]
  - id: 1465
    speed_mps: 242.3
    altitude_m: 8374
    start_time_s: -638.9
    waypoints: [[44.2259, 13.8339], [48.6246, 16.5791]]
  - id: 1466
    speed_mps: 209.9
    altitude_m: 8986
    start_time_s: 775.1
    waypoints: [[45.9249, 12.9659], [45.6205, 16.8800]]
  - id: 1467
    speed_mps: 206.3
    altitude_m: 7430
    start_time_s: -828.0
    waypoints: [[45.6983, 10.0342], [49.3897, 7.0514]]
  - id: 1468
    speed_mps: 219.8
    altitude_m: 10377
    start_time_s: 1455.6
    waypoints: [[47.7011, 11.0550], [47.4595, 10.0249], [46.7426, 9.7824], [46.0537, 10.1564], [46.0202, 11.2150], [45.2931, 11.0546]]
  - id: 1469
    speed_mps: 216.9
    altitude_m: 11566
    start_time_s: -608.0
    waypoints: [[43.9755, 13.7036], [47.4973, 11.1910]]
  - id: 1470
    speed_mps: 205.8
    altitude_m: 9129
    start_time_s: 1404.4
    waypoints: [[45.1601, 14.7214], [47.1689, 17.7449]]
  - id: 1471
    speed_mps: 207.9
    altitude_m: 6845
    start_time_s: -636.5
    waypoints: [[47.0906, 18.5773], [46.6407, 16.7925], [45.5216, 15.8369], [44.2940, 16.4435]]
  - id: 1472
    speed_mps: 259.6
    altitude_m: 6434
    start_time_s: 1144.0
    waypoints: [[49.2218, 17.3061], [44.3509, 15.1264]]
  - id: 1473
    speed_mps: 218.9
    altitude_m: 10330
    start_time_s: 1125.9
    waypoints: [[47.2152, 6.9475], [45.2364, 11.4768]]
  - id: 1474
    speed_mps: 234.9
    altitude_m: 7407
    start_time_s: 156.9
    waypoints: [[49.9213, 9.1355], [47.0198, 12.6319]]
  - id: 1475
    speed_mps: 252.9
    altitude_m: 6362
    start_time_s: 1106.6
    waypoints: [[47.4207, 8.8954], [45.1035, 14.2415]]
  - id: 1476
    speed_mps: 210.1
    altitude_m: 10108
    start_time_s: 52.3
    waypoints: [[46.8373, 17.4034], [50.2413, 13.8015]]
  - id: 1477
    speed_mps: 229.2
    altitude_m: 10457
    start_time_s: 307.7
    waypoints: [[45.1497, 12.6684], [47.8334, 14.8579]]
  - id: 1478
    speed_mps: 203.5
    altitude_m: 6835
    start_time_s: -43.5
    waypoints: [[47.7153, 9.1220], [47.6811, 13.2720]]
  - id: 1479
    speed_mps: 254.1
    altitude_m: 10555
    start_time_s: 1036.1
    waypoints: [[44.6011, 13.1196], [47.8545, 16.5195]]
  - id: 1480
    speed_mps: 201.1
    altitude_m: 6925
    start_time_s: -413.4
    waypoints: [[45.7480, 13.3872], [46.4695, 9.0384]]
  - id: 1481
    speed_mps: 209.8
    altitude_m: 11164
    start_time_s: 640.4
    waypoints: [[48.8841, 14.7086], [48.3275, 10.6340]]
  - id: 1482
    speed_mps: 230.4
    altitude_m: 9572
    start_time_s: -731.2
    waypoints: [[43.9068, 12.8796], [45.1596, 12.6820], [45.0564, 10.9016], [46.0665, 9.8239], [45.9073, 8.0239]]
  - id: 1483
    speed_mps: 244.5
    altitude_m: 6331
    start_time_s: 1231.3
    waypoints: [[45.3564, 14.1007], [47.7535, 10.8734]]
  - id: 1484
    speed_mps: 200.6
    altitude_m: 7463
    start_time_s: 1422.2
    waypoints: [[47.0193, 17.3578], [45.1940, 14.1582]]
  - id: 1485
    speed_mps: 232.2
    altitude_m: 10069
    start_time_s: 1015.6
    waypoints: [[50.2998, 17.8839], [47.5442, 13.2360]]
  - id: 1486
    speed_mps: 233.0
    altitude_m: 8300
    start_time_s: -301.1
    waypoints: [[45.9862, 13.2157], [46.4170, 14.1435], [47.1371, 13.7320], [47.5110, 12.7335], [48.1975, 13.2636], [48.8214, 12.5740]]
  - id: 1487
    speed_mps: 202.4
    altitude_m: 10890
    start_time_s: 8.5
    waypoints: [[46.9088, 10.9579], [49.7363, 13.7135]]
  - id: 1488
    speed_mps: 232.3
    altitude_m: 9636
    start_time_s: -894.5
    waypoints: [[45.3219, 13.9837], [49.3807, 10.5730]]
  - id: 1489
    speed_mps: 204.3
    altitude_m: 9252
    start_time_s: -881.2
    waypoints: [[48.1915, 12.0410], [48.3908, 12.8683], [47.8160, 13.0342], [47.5700, 12.2449], [47.0724, 11.7899], [46.5438, 12.1575]]
  - id: 1490
    speed_mps: 208.8
    altitude_m: 11801
    start_time_s: -688.5
    waypoints: [[44.9864, 10.0690], [49.5790, 11.4890]]
  - id: 1491
    speed_mps: 225.2
    altitude_m: 9895
    start_time_s: 217.1
    waypoints: [[48.9794, 16.6293], [48.4715, 14.7272], [49.4822, 13.3552], [50.8300, 13.1610]]
  - id: 1492
    speed_mps: 207.1
    altitude_m: 7218
    start_time_s: 1130.3
    waypoints: [[47.0021, 9.3424], [48.7602, 15.4956]]
  - id: 1493
    speed_mps: 248.1
    altitude_m: 11124
    start_time_s: 671.3
    waypoints: [[49.2628, 17.4103], [44.5432, 14.8479]]
  - id: 1494
    speed_mps: 226.7
    altitude_m: 11045
    start_time_s: 1430.5
    waypoints: [[45.9405, 18.0191], [45.9384, 16.6058], [44.9584, 16.7111], [44.2215, 17.6245]]
  - id: 1495
    speed_mps: 233.1
    altitude_m: 7551
    start_time_s: -140.9
    waypoints: [[50.1187, 15.7502], [48.6478, 14.9976], [49.0793, 12.7340], [50.6070, 12.3255]]
  - id: 1496
    speed_mps: 202.1
    altitude_m: 6420
    start_time_s: 965.0
    waypoints: [[49.9370, 7.0774], [49.0985, 8.9234], [47.7523, 9.7853], [47.1392, 7.8217]]
  - id: 1497
    speed_mps: 242.9
    altitude_m: 8609
    start_time_s: 612.9
    waypoints: [[45.0319, 8.4255], [46.0105, 9.6974], [47.3052, 9.2967], [48.1809, 7.8207], [49.3697, 8.7037]]
  - id: 1498
    speed_mps: 227.9
    altitude_m: 9494
    start_time_s: -754.4
    waypoints: [[45.4610, 15.9433], [46.0674, 16.1718], [46.2889, 17.0189], [46.8883, 16.7509], [47.3544, 17.3671], [47.4602, 18.2802]]
  - id: 1499
    speed_mps: 227.2
    altitude_m: 7922
    start_time_s: -181.8
    waypoints: [[47.2575, 14.0288], [47.0373, 11.6881], [45.5554, 10.7878], [46.2642, 8.7147]]
  - id: 1500
    speed_mps: 208.7
    altitude_m: 7963
    start_time_s: -147.9
    waypoints: [[49.0752, 14.3750], [48.5592, 15.2501], [47.8425, 14.8137], [47.4578, 13.8175], [47.9172, 12.8931], [47.2298, 12.3675]]
  - id: 1501
    speed_mps: 208.4
    altitude_m: 9094
    start_time_s: 899.1
    waypoints: [[47.9589, 17.3250], [45.8050, 12.1746]]
  - id: 1502
    speed_mps: 225.9
    altitude_m: 8539
    start_time_s: -771.3
    waypoints: [[46.6278, 9.5036], [46.7144, 17.1165]]
  - id: 1503
    speed_mps: 213.6
    altitude_m: 11502
    start_time_s: 1274.4
    waypoints: [[48.4043, 13.3146], [49.1634, 8.0943]]
  - id: 1504
    speed_mps: 214.8
    altitude_m: 9538
    start_time_s: -572.0
    waypoints: [[50.1751, 9.0474], [47.3933, 9.3370]]
  - id: 1505
    speed_mps: 259.0
    altitude_m: 8188
    start_time_s: -825.4
    waypoints: [[50.1277, 10.9362], [46.0815, 11.8337]]
  - id: 1506
    speed_mps: 244.8
    altitude_m: 10804
    start_time_s: -38.8
    waypoints: [[44.5075, 16.4055], [46.8880, 12.4292]]
  - id: 1507
    speed_mps: 207.5
    altitude_m: 8170
    start_time_s: 1005.4
    waypoints: [[49.2591, 11.5258], [47.2761, 17.4853]]
  - id: 1508
    speed_mps: 240.0
    altitude_m: 7898
    start_time_s: -671.8
    waypoints: [[44.1439, 14.2793], [49.5117, 13.8718]]
  - id: 1509
    speed_mps: 230.6
    altitude_m: 6265
    start_time_s: -694.1
    waypoints: [[47.5654, 16.6816], [47.7452, 12.3428]]
  - id: 1510
    speed_mps: 229.8
    altitude_m: 8728
    start_time_s: 772.7
    waypoints: [[46.5137, 16.0340], [45.4869, 11.0531]]
  - id: 1511
    speed_mps: 251.3
    altitude_m: 6056
    start_time_s: -506.7
    waypoints: [[47.7557, 17.8296], [49.6729, 13.2724]]
  - id: 1512
    speed_mps: 215.2
    altitude_m: 10681
    start_time_s: -654.1
    waypoints: [[45.8189, 15.5453], [46.8197, 11.7940]]
  - id: 1513
    speed_mps: 252.6
    altitude_m: 6654
    start_time_s: -883.0
    waypoints: [[44.7193, 13.0827], [48.1734, 12.9943]]
  - id: 1514
    speed_mps: 207.0
    altitude_m: 11355
    start_time_s: -102.7
    waypoints: [[47.3549, 14.0056], [44.2367, 12.8344]]
  - id: 1515
    speed_mps: 224.7
    altitude_m: 8180
    start_time_s: 543.4
    waypoints: [[44.9949, 8.9309], [47.5806, 14.6775]]
  - id: 1516
    speed_mps: 217.4
    altitude_m: 7979
    start_time_s: -31.6
    waypoints: [[48.5090, 7.3413], [47.1004, 14.1443]]
  - id: 1517
    speed_mps: 201.2
    altitude_m: 11976
    start_time_s: 401.0
    waypoints: [[50.1801, 15.7936], [49.5528, 15.0302], [49.2698, 13.8846], [49.4056, 12.6789], [48.6318, 12.3860]]
  - id: 1518
    speed_mps: 243.1
    altitude_m: 8077
    start_time_s: 1261.6
    waypoints: [[51.0781, 11.6994], [46.4477, 11.9700]]
  - id: 1519
    speed_mps: 219.1
    altitude_m: 8489
    start_time_s: 634.3
    waypoints: [[48.9362, 15.9783], [48.1394, 15.1413], [47.1701, 15.0684], [47.0172, 16.4763]]
  - id: 1520
    speed_mps: 236.3
    altitude_m: 7151
    start_time_s: -374.0
    waypoints: [[50.4946, 11.3149], [46.5305, 9.8130]]
  - id: 1521
    speed_mps: 233.5
    altitude_m: 6206
    start_time_s: -22.2
    waypoints: [[48.7105, 10.5249], [43.2655, 9.9829]]
  - id: 1522
    speed_mps: 234.6
    altitude_m: 7628
    start_time_s: -380.9
    waypoints: [[49.1931, 12.5661], [48.0639, 12.9909], [47.0658, 12.1047], [47.1266, 10.3978]]
  - id: 1523
    speed_mps: 242.8
    altitude_m: 7230
    start_time_s: -454.5
    waypoints: [[47.3207, 11.8594], [50.0038, 14.9295]]
  - id: 1524
    speed_mps: 251.5
    altitude_m: 9904
    start_time_s: -793.1
    waypoints: [[44.0964, 15.5943], [47.9065, 10.2947]]
  - id: 1525
    speed_mps: 222.6
    altitude_m: 11428
    start_time_s: 51.9
    waypoints: [[48.7850, 8.9139], [46.3853, 12.0009]]
  - id: 1526
    speed_mps: 206.6
    altitude_m: 8321
    start_time_s: -898.5
    waypoints: [[49.9810, 10.1316], [46.5384, 7.3477]]
  - id: 1527
    speed_mps: 219.0
    altitude_m: 11153
    start_time_s: 155.1
    waypoints: [[47.9654, 12.7465], [43.7264, 16.4099]]
  - id: 1528
    speed_mps: 255.6
    altitude_m: 8135
    start_time_s: -648.3
    waypoints: [[47.2967, 10.8312], [45.8512, 15.6583]]
  - id: 1529
    speed_mps: 228.4
    altitude_m: 10446
    start_time_s: -597.2
    waypoints: [[46.4012, 10.7803], [50.5244, 7.9561]]
  - id: 1530
    speed_mps: 236.1
    altitude_m: 8557
    start_time_s: -156.6
    waypoints: [[47.3490, 12.7272], [45.7329, 5.3649]]
  - id: 1531
    speed_mps: 249.3
    altitude_m: 6118
    start_time_s: -495.7
    waypoints: [[50.2533, 10.5727], [49.2522, 10.8327], [49.2145, 12.3862], [49.8336, 13.6254], [49.1122, 14.7244]]
  - id: 1532
    speed_mps: 222.0
    altitude_m: 6502
    start_time_s: 1028.7
    waypoints: [[45.3673, 15.8474], [47.5990, 11.6994]]
  - id: 1533
    speed_mps: 256.4
    altitude_m: 10164
    start_time_s: 899.4
    waypoints: [[48.0756, 12.2358], [47.9651, 20.4953]]
  - id: 1534
    speed_mps: 245.4
    altitude_m: 7893
    start_time_s: 598.0
    waypoints: [[49.3837, 13.1820], [47.4956, 17.6206]]
  - id: 1535
    speed_mps: 200.6
    altitude_m: 9015
    start_time_s: -480.4
    waypoints: [[49.4770, 13.1504], [47.7986, 8.8047]]
  - id: 1536
    speed_mps: 242.7
    altitude_m: 8832
    start_time_s: -657.3
    waypoints: [[44.3540, 14.9597], [48.7435, 13.3980]]
  - id: 1537
    speed_mps: 229.9
    altitude_m: 6479
    start_time_s: -118.4
    waypoints: [[48.2880, 13.8631], [48.0892, 11.5133], [49.4478, 10.2920], [51.0265, 10.3408]]
  - id: 1538
    speed_mps: 234.5
    altitude_m: 10312
    start_time_s: 133.2
    waypoints: [[47.6720, 14.7818], [46.9896, 14.1056], [47.0397, 12.9023], [46.4860, 12.0155], [45.6780, 12.2329]]
  - id: 1539
    speed_mps: 248.4
    altitude_m: 11179
    start_time_s: 1107.3
    waypoints: [[47.3825, 15.3505], [50.0830, 10.2407]]
  - id: 1540
    speed_mps: 200.1
    altitude_m: 8538
    start_time_s: 240.4
    waypoints: [[47.0103, 14.3451], [47.3030, 15.8791], [46.2604, 16.3093], [45.2363, 15.8027]]
  - id: 1541
    speed_mps: 215.9
    altitude_m: 8741
    start_time_s: -500.0
    waypoints: [[47.3397, 17.6129], [46.6473, 16.2293], [47.0811, 14.6393], [46.8356, 12.9625]]
  - id: 1542
    speed_mps: 203.7
    altitude_m: 9630
    start_time_s: 1413.3
    waypoints: [[45.5808, 12.9265], [46.0413, 18.5540]]
  - id: 1543
    speed_mps: 214.3
    altitude_m: 8807
    start_time_s: -837.2
    waypoints: [[49.3371, 15.5785], [48.2448, 10.2537]]
  - id: 1544
    speed_mps: 255.2
    altitude_m: 7506
    start_time_s: -218.8
    waypoints: [[46.2354, 13.0081], [49.5240, 13.3926]]
  - id: 1545
    speed_mps: 258.5
    altitude_m: 9525
    start_time_s: 437.1
    waypoints: [[45.5621, 13.9925], [45.8067, 8.5312]]
  - id: 1546
    speed_mps: 225.0
    altitude_m: 10804
    start_time_s: 873.4
    waypoints: [[48.4071, 10.7586], [44.7091, 14.4347]]
  - id: 1547
    speed_mps: 259.5
    altitude_m: 9875
    start_time_s: 394.0
    waypoints: [[45.3858, 16.6814], [49.8350, 13.1690]]
  - id: 1548
    speed_mps: 213.8
    altitude_m: 9984
    start_time_s: 749.5
    waypoints: [[48.7555, 14.3434], [46.7522, 11.1157]]
  - id: 1549
    speed_mps: 250.3
    altitude_m: 8078
    start_time_s: 1498.4
    waypoints: [[47.4659, 14.8751], [47.4397, 13.1970], [46.8268, 11.7926], [47.0243, 10.1560], [47.8537, 9.0105]]
  - id: 1550
    speed_mps: 233.2
    altitude_m: 9935
    start_time_s: 197.4
    waypoints: [[48.4442, 17.3331], [48.9641, 11.1278]]
  - id: 1551
    speed_mps: 228.6
    altitude_m: 9729
    start_time_s: -486.2
    waypoints: [[48.4212, 10.9383], [48.5538, 6.5955]]
  - id: 1552
    speed_mps: 254.8
    altitude_m: 8614
    start_time_s: -293.9
    waypoints: [[48.7237, 19.3459], [49.0902, 11.5356]]
  - id: 1553
    speed_mps: 209.2
    altitude_m: 10186
    start_time_s: 971.9
    waypoints: [[50.3373, 10.5743], [47.4930, 16.0986]]
  - id: 1554
    speed_mps: 229.1
    altitude_m: 7752
    start_time_s: 746.7
    waypoints: [[44.5081, 14.6848], [46.9925, 11.4904]]
  - id: 1555
    speed_mps: 208.5
    altitude_m: 7553
    start_time_s: -189.1
    waypoints: [[50.0780, 13.6044], [47.1693, 17.2799]]
  - id: 1556
    speed_mps: 253.9
    altitude_m: 7101
    start_time_s: 1253.4
    waypoints: [[43.6662, 12.4473], [44.9568, 12.7948], [46.0421, 11.7372], [47.3562, 11.7662], [48.2541, 10.3371]]
  - id: 1557
    speed_mps: 248.8
    altitude_m: 6757
    start_time_s: 1212.4
    waypoints: [[44.5959, 14.1583], [48.2354, 17.4695]]
  - id: 1558
    speed_mps: 229.4
    altitude_m: 8201
    start_time_s: 215.2
    waypoints: [[47.0052, 10.1871], [49.7642, 7.0331]]
  - id: 1559
    speed_mps: 212.4
    altitude_m: 7902
    start_time_s: -282.5
    waypoints: [[46.9244, 11.0950], [44.8158, 15.8378]]
  - id: 1560
    speed_mps: 247.7
    altitude_m: 10067
    start_time_s: 796.4
    waypoints: [[46.3497, 15.0399], [50.9251, 16.6980]]
  - id: 1561
    speed_mps: 240.4
    altitude_m: 7744
    start_time_s: 465.5
    waypoints: [[43.9305, 17.2916], [44.6645, 16.3452], [44.2462, 15.0744], [43.2905, 15.4764], [42.3849, 14.9019], [41.4435, 15.3505]]
  - id: 1562
    speed_mps: 250.5
    altitude_m: 7209
    start_time_s: 476.5
    waypoints: [[50.0829, 15.7742], [45.1403, 13.3459]]
  - id: 1563
    speed_mps: 206.6
    altitude_m: 6552
    start_time_s: 1106.1
    waypoints: [[46.3675, 13.5692], [48.6763, 16.1456]]
  - id: 1564
    speed_mps: 236.8
    altitude_m: 6143
    start_time_s: 775.8
    waypoints: [[48.8434, 15.7253], [48.5385, 10.3932]]
  - id: 1565
    speed_mps: 238.7
    altitude_m: 11633
    start_time_s: 1151.1
    waypoints: [[44.8794, 13.6488], [48.7196, 18.6971]]
  - id: 1566
    speed_mps: 204.1
    altitude_m: 11013
    start_time_s: -851.2
    waypoints: [[47.7705, 16.9890], [47.5421, 16.2818], [47.8045, 15.6009], [48.3204, 15.7706], [48.6246, 15.1191], [48.4337, 14.3753]]
  - id: 1567
    speed_mps: 216.2
    altitude_m: 10012
    start_time_s: 912.3
    waypoints: [[49.5463, 14.1306], [46.5274, 14.7581]]
  - id: 1568
    speed_mps: 212.5
    altitude_m: 6189
    start_time_s: 0.8
    waypoints: [[45.5946, 14.9441], [46.5749, 11.2532]]
  - id: 1569
    speed_mps: 206.7
    altitude_m: 10436
    start_time_s: 1271.9
    waypoints: [[46.9044, 11.1191], [48.2693, 7.2086]]
  - id: 1570
    speed_mps: 208.3
    altitude_m: 10018
    start_time_s: -404.1
    waypoints: [[47.3436, 8.2235], [49.2172, 11.1219]]
  - id: 1571
    speed_mps: 234.5
    altitude_m: 10607
    start_time_s: -317.1
    waypoints: [[47.7145, 18.4076], [47.5756, 17.0524], [48.1989, 16.0361], [49.0236, 16.6647], [48.6462, 17.9453], [47.7658, 18.3639]]
  - id: 1572
    speed_mps: 202.1
    altitude_m: 11354
    start_time_s: -438.3
    waypoints: [[45.2456, 10.8735], [46.4130, 11.1520], [46.8280, 9.5382], [45.9853, 8.3331]]
  - id: 1573
    speed_mps: 239.6
    altitude_m: 11506
    start_time_s: -69.9
    waypoints: [[50.3304, 9.5928], [45.6765, 8.6615]]
  - id: 1574
    speed_mps: 209.6
    altitude_m: 11071
    start_time_s: -533.8
    waypoints: [[45.1902, 16.4332], [47.7222, 13.1540]]
  - id: 1575
    speed_mps: 223.0
    altitude_m: 7224
    start_time_s: -699.8
    waypoints: [[47.0676, 7.7872], [44.9697, 12.2078]]
  - id: 1576
    speed_mps: 232.3
    altitude_m: 9893
    start_time_s: 131.5
    waypoints: [[45.0637, 8.0066], [49.4376, 10.3129]]
  - id: 1577
    speed_mps: 216.6
    altitude_m: 6679
    start_time_s: 869.1
    waypoints: [[45.9461, 9.6100], [45.8627, 11.2278], [46.9625, 11.5969], [47.1217, 13.2368]]
  - id: 1578
    speed_mps: 240.5
    altitude_m: 10694
    start_time_s: 796.6
    waypoints: [[45.6161, 11.2321], [49.6805, 11.2504]]
  - id: 1579
    speed_mps: 212.9
    altitude_m: 6189
    start_time_s: 287.6
    waypoints: [[48.6265, 15.2578], [44.9355, 11.5161]]
  - id: 1580
    speed_mps: 228.9
    altitude_m: 11349
    start_time_s: -241.2
    waypoints: [[44.0591, 16.7061], [47.5776, 11.6266]]
  - id: 1581
    speed_mps: 232.2
    altitude_m: 10576
    start_time_s: -690.1
    waypoints: [[48.3154, 9.6457], [48.8248, 15.4026]]
  - id: 1582
    speed_mps: 207.5
    altitude_m: 10236
    start_time_s: -348.0
    waypoints: [[47.1410, 9.9232], [48.0854, 10.2269], [48.9045, 9.4531], [49.1354, 8.0223], [50.1017, 8.0323]]
  - id: 1583
    speed_mps: 214.6
    altitude_m: 6259
    start_time_s: -671.2
    waypoints: [[45.5348, 12.2365], [45.6458, 11.3779], [46.2491, 11.2395], [46.6372, 10.5548], [47.2185, 10.8300], [47.7306, 10.3371]]
  - id: 1584
    speed_mps: 212.7
    altitude_m: 11794
    start_time_s: 698.8
    waypoints: [[47.1088, 9.8164], [44.5473, 14.0301]]
  - id: 1585
    speed_mps: 200.2
    altitude_m: 11618
    start_time_s: 1132.8
    waypoints: [[47.2688, 9.5631], [44.2051, 9.8135]]
  - id: 1586
    speed_mps: 220.7
    altitude_m: 7306
    start_time_s: -201.3
    waypoints: [[45.9177, 15.8305], [48.3349, 10.9898]]
  - id: 1587
    speed_mps: 217.1
    altitude_m: 9829
    start_time_s: 1467.3
    waypoints: [[47.3694, 12.4442], [50.2027, 8.0072]]
  - id: 1588
    speed_mps: 218.4
    altitude_m: 8707
    start_time_s: 870.3
    waypoints: [[48.8769, 13.7165], [48.7456, 9.2289]]
  - id: 1589
    speed_mps: 228.3
    altitude_m: 6249
    start_time_s: 1264.2
    waypoints: [[47.8497, 10.8412], [46.4202, 17.7957]]
  - id: 1590
    speed_mps: 239.4
    altitude_m: 9740
    start_time_s: 262.3
    waypoints: [[46.5108, 7.7780], [45.3530, 12.6392]]
  - id: 1591
    speed_mps: 246.9
    altitude_m: 8383
    start_time_s: 91.5
    waypoints: [[49.0165, 15.3757], [47.9011, 7.7193]]
  - id: 1592
    speed_mps: 236.5
    altitude_m: 11684
    start_time_s: -784.7
    waypoints: [[46.8802, 12.0482], [47.1622, 16.7436]]
  - id: 1593
    speed_mps: 256.2
    altitude_m: 7254
    start_time_s: 1293.7
    waypoints: [[49.6187, 13.1764], [48.3552, 17.8089]]
  - id: 1594
    speed_mps: 207.2
    altitude_m: 10138
    start_time_s: 892.3
    waypoints: [[45.7050, 18.0274], [45.8457, 16.7113], [46.7582, 16.9608], [47.0995, 15.6961]]
  - id: 1595
    speed_mps: 245.7
    altitude_m: 7553
    start_time_s: 940.0
    waypoints: [[47.0474, 9.6282], [47.5244, 10.3313], [47.1317, 11.1405], [47.1312, 12.1320], [46.5672, 12.6730], [45.9031, 12.5026]]
  - id: 1596
    speed_mps: 249.2
    altitude_m: 9071
    start_time_s: -420.7
    waypoints: [[47.4164, 10.9825], [48.8117, 18.1089]]
  - id: 1597
    speed_mps: 203.2
    altitude_m: 6800
    start_time_s: 1152.9
    waypoints: [[48.5601, 8.6942], [47.6088, 8.6307], [47.0934, 9.8127], [47.7978, 10.7604], [48.4569, 9.7307]]
  - id: 1598
    speed_mps: 219.5
    altitude_m: 11650
    start_time_s: 1093.0
    waypoints: [[48.3505, 14.3196], [48.5540, 9.6726]]
  - id: 1599
    speed_mps: 250.2
    altitude_m: 9644
    start_time_s: -706.3
    waypoints: [[45.9409, 8.8625], [45.7192, 13.9482]]
  - id: 1600
    speed_mps: 201.2
    altitude_m: 11497
    start_time_s: 1228.2
    waypoints: [[44.9835, 11.7784], [47.2846, 15.2770]]
