# A national network: 24 radars on a 6 x 4 grid of sites about 150 km apart
# (each moved by up to 10 km), 300 flights over 1800 s at 6-12 km and
# 200-260 m/s, 64 of them with 2-4 turns. Generated, not edited by hand:
#   python3 scenarios/make-national.py --columns 6 --rows 4 --flights 300 --2d --name national-24-2d --out tools/bench/national-24-2d.yaml
# Every radar 2D (no elevation: plots at their target's Mode C height, 25 m
# noise); every flight's Mode C -150..150 m off its true height.
name: national-24-2d
duration_s: 1800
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
    name: r2-c1
    lat_deg: 45.26579
    lon_deg: 6.06601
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
    name: r2-c2
    lat_deg: 45.27045
    lon_deg: 7.93648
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
    name: r2-c3
    lat_deg: 45.32585
    lon_deg: 9.79505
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
    name: r2-c4
    lat_deg: 45.40734
    lon_deg: 11.51306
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
    name: r2-c5
    lat_deg: 45.27321
    lon_deg: 13.50224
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
    name: r2-c6
    lat_deg: 45.28664
    lon_deg: 15.29929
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
    name: r3-c1
    lat_deg: 46.64182
    lon_deg: 5.99040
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
    name: r3-c2
    lat_deg: 46.65016
    lon_deg: 7.80690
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
    name: r3-c3
    lat_deg: 46.66083
    lon_deg: 9.77478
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
    name: r3-c4
    lat_deg: 46.70954
    lon_deg: 11.61309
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
    name: r3-c5
    lat_deg: 46.72410
    lon_deg: 13.61330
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
    name: r3-c6
    lat_deg: 46.76006
    lon_deg: 15.25554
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
    name: r4-c1
    lat_deg: 48.07400
    lon_deg: 6.02633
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
    name: r4-c2
    lat_deg: 48.05758
    lon_deg: 7.99509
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
    name: r4-c3
    lat_deg: 47.98193
    lon_deg: 9.84478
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
    name: r4-c4
    lat_deg: 47.98587
    lon_deg: 11.53280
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
    name: r4-c5
    lat_deg: 48.04759
    lon_deg: 13.48478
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
    name: r4-c6
    lat_deg: 48.03092
    lon_deg: 15.40824
    height_m: 623.4
    sigma_range_m: 119.2
    sigma_altitude_m: 25.0
    sigma_azimuth_rad: 0.00299
    scan_period_s: 5
    scan_phase_s: 0.500
    max_range_m: 250000
    min_elevation_deg: 0.0
    bias: {range_offset_m: 491.8, range_gain: -0.000641, azimuth_offset_rad: -0.00540}
targets:
  - id: 1001
    speed_mps: 214.0
    altitude_m: 6570
    altitude_offset_m: -37
    start_time_s: 73.7
    waypoints: [[45.3803, 9.9812], [47.8267, 6.8731]]
  - id: 1002
    speed_mps: 254.2
    altitude_m: 11815
    altitude_offset_m: 128
    start_time_s: -234.6
    waypoints: [[43.5300, 7.8592], [48.3422, 12.8668]]
  - id: 1003
    speed_mps: 236.3
    altitude_m: 6434
    altitude_offset_m: 103
    start_time_s: 40.7
    waypoints: [[45.7577, 16.7778], [46.3350, 15.0836], [45.1900, 14.1713], [43.8807, 14.2268], [43.4728, 12.5056]]
  - id: 1004
    speed_mps: 210.9
    altitude_m: 9879
    altitude_offset_m: -86
    start_time_s: -211.5
    waypoints: [[44.9336, 12.3394], [45.5294, 7.3495]]
  - id: 1005
    speed_mps: 244.8
    altitude_m: 11793
    altitude_offset_m: 112
    start_time_s: -112.8
    waypoints: [[47.9963, 13.2249], [44.3180, 12.1551]]
  - id: 1006
    speed_mps: 208.7
    altitude_m: 8448
    altitude_offset_m: 41
    start_time_s: 1447.0
    waypoints: [[45.0837, 6.0488], [45.4804, 10.5080]]
  - id: 1007
    speed_mps: 251.9
    altitude_m: 6701
    altitude_offset_m: -137
    start_time_s: -646.9
    waypoints: [[47.1724, 12.1308], [44.0716, 15.4442]]
  - id: 1008
    speed_mps: 216.6
    altitude_m: 7310
    altitude_offset_m: 136
    start_time_s: -442.9
    waypoints: [[45.3554, 16.2847], [45.8848, 9.6023]]
  - id: 1009
    speed_mps: 210.3
    altitude_m: 9529
    altitude_offset_m: -73
    start_time_s: -139.2
    waypoints: [[47.4866, 9.1561], [44.7865, 7.8945]]
  - id: 1010
    speed_mps: 240.5
    altitude_m: 11487
    altitude_offset_m: -58
    start_time_s: -427.8
    waypoints: [[47.2208, 12.9036], [44.5488, 8.7442]]
  - id: 1011
    speed_mps: 251.7
    altitude_m: 6314
    altitude_offset_m: -23
    start_time_s: -194.9
    waypoints: [[45.2474, 17.0237], [46.8381, 10.5680]]
  - id: 1012
    speed_mps: 259.9
    altitude_m: 8587
    altitude_offset_m: 27
    start_time_s: -570.4
    waypoints: [[46.2024, 10.0735], [46.4352, 11.4072], [45.4953, 11.6066], [44.8071, 10.6778], [43.8689, 10.8879]]
  - id: 1013
    speed_mps: 242.2
    altitude_m: 8321
    altitude_offset_m: -113
    start_time_s: 1100.0
    waypoints: [[44.4411, 5.4024], [47.7615, 11.4298]]
  - id: 1014
    speed_mps: 223.6
    altitude_m: 6648
    altitude_offset_m: 56
    start_time_s: 1124.8
    waypoints: [[46.3137, 5.6821], [46.0719, 11.2191]]
  - id: 1015
    speed_mps: 209.3
    altitude_m: 7388
    altitude_offset_m: 100
    start_time_s: -743.5
    waypoints: [[46.4475, 14.0550], [43.8809, 11.0986]]
  - id: 1016
    speed_mps: 244.7
    altitude_m: 6733
    altitude_offset_m: 4
    start_time_s: 836.1
    waypoints: [[48.7756, 11.0702], [43.7620, 14.7598]]
  - id: 1017
    speed_mps: 203.2
    altitude_m: 11710
    altitude_offset_m: 88
    start_time_s: 645.8
    waypoints: [[44.9929, 6.6561], [46.9371, 10.2766]]
  - id: 1018
    speed_mps: 222.3
    altitude_m: 8381
    altitude_offset_m: 37
    start_time_s: -820.8
    waypoints: [[45.2992, 10.2243], [48.3125, 8.6479]]
  - id: 1019
    speed_mps: 205.7
    altitude_m: 6534
    altitude_offset_m: 97
    start_time_s: 1112.6
    waypoints: [[46.9444, 10.9280], [46.6290, 9.7262], [45.8176, 9.2293], [44.9463, 9.4175]]
  - id: 1020
    speed_mps: 242.1
    altitude_m: 10579
    altitude_offset_m: -96
    start_time_s: 474.8
    waypoints: [[43.5635, 9.1211], [47.1878, 13.5264]]
  - id: 1021
    speed_mps: 233.8
    altitude_m: 6878
    altitude_offset_m: -42
    start_time_s: -846.1
    waypoints: [[45.4362, 10.5934], [46.1903, 11.5112], [47.1781, 11.5743], [47.7085, 10.3404], [47.4344, 8.9322]]
  - id: 1022
    speed_mps: 255.6
    altitude_m: 11176
    altitude_offset_m: -9
    start_time_s: 139.6
    waypoints: [[48.9812, 6.0125], [44.9295, 11.1612]]
  - id: 1023
    speed_mps: 240.0
    altitude_m: 8393
    altitude_offset_m: -119
    start_time_s: 62.4
    waypoints: [[47.8423, 12.7986], [43.7189, 11.7497]]
  - id: 1024
    speed_mps: 221.0
    altitude_m: 9567
    altitude_offset_m: 142
    start_time_s: -280.8
    waypoints: [[44.1525, 8.9094], [46.5000, 14.6609]]
  - id: 1025
    speed_mps: 230.3
    altitude_m: 8015
    altitude_offset_m: 41
    start_time_s: 652.3
    waypoints: [[46.3726, 12.1666], [43.8544, 6.6378]]
  - id: 1026
    speed_mps: 253.2
    altitude_m: 10490
    altitude_offset_m: -121
    start_time_s: -552.1
    waypoints: [[46.7801, 13.6250], [46.2708, 12.5883], [46.6432, 11.4366], [47.4088, 10.8108], [48.0820, 11.6454]]
  - id: 1027
    speed_mps: 257.3
    altitude_m: 7254
    altitude_offset_m: 25
    start_time_s: 345.5
    waypoints: [[48.4469, 9.9445], [45.3092, 12.8233]]
  - id: 1028
    speed_mps: 215.6
    altitude_m: 9875
    altitude_offset_m: -26
    start_time_s: -54.1
    waypoints: [[43.3416, 12.8294], [47.3279, 14.3721]]
  - id: 1029
    speed_mps: 241.0
    altitude_m: 6045
    altitude_offset_m: -93
    start_time_s: 389.0
    waypoints: [[42.9537, 11.4338], [47.6967, 9.6208]]
  - id: 1030
    speed_mps: 210.2
    altitude_m: 9943
    altitude_offset_m: -102
    start_time_s: -279.0
    waypoints: [[46.1424, 12.2264], [44.5150, 6.6041]]
  - id: 1031
    speed_mps: 216.1
    altitude_m: 9468
    altitude_offset_m: -12
    start_time_s: 1276.3
    waypoints: [[46.6625, 7.4214], [46.9849, 13.5710]]
  - id: 1032
    speed_mps: 234.7
    altitude_m: 6757
    altitude_offset_m: -129
    start_time_s: 435.5
    waypoints: [[47.9957, 10.5254], [45.9548, 14.1306]]
  - id: 1033
    speed_mps: 206.6
    altitude_m: 10226
    altitude_offset_m: 19
    start_time_s: 520.2
    waypoints: [[44.0653, 8.4897], [46.8352, 13.8777]]
  - id: 1034
    speed_mps: 259.4
    altitude_m: 10585
    altitude_offset_m: 4
    start_time_s: -265.6
    waypoints: [[47.4064, 6.1422], [43.0817, 10.7233]]
  - id: 1035
    speed_mps: 225.6
    altitude_m: 7718
    altitude_offset_m: -112
    start_time_s: -133.7
    waypoints: [[45.4670, 16.5878], [45.6523, 14.8244], [44.4150, 14.5884], [44.3068, 12.8487], [45.1187, 11.5140]]
  - id: 1036
    speed_mps: 230.4
    altitude_m: 6761
    altitude_offset_m: 113
    start_time_s: 806.5
    waypoints: [[46.8719, 5.9698], [45.4390, 12.6973]]
  - id: 1037
    speed_mps: 208.8
    altitude_m: 6864
    altitude_offset_m: -138
    start_time_s: 130.9
    waypoints: [[44.0290, 11.7660], [46.7483, 11.6709]]
  - id: 1038
    speed_mps: 256.3
    altitude_m: 8854
    altitude_offset_m: -98
    start_time_s: 54.6
    waypoints: [[46.3225, 12.6681], [46.0783, 7.9076]]
  - id: 1039
    speed_mps: 208.3
    altitude_m: 11243
    altitude_offset_m: 95
    start_time_s: 146.5
    waypoints: [[48.3747, 7.5759], [47.4521, 8.6599], [47.9586, 10.2343], [49.0192, 9.4736], [48.7282, 7.7438]]
  - id: 1040
    speed_mps: 241.4
    altitude_m: 9937
    altitude_offset_m: -84
    start_time_s: 913.5
    waypoints: [[43.0075, 13.4955], [48.2019, 14.4658]]
  - id: 1041
    speed_mps: 219.2
    altitude_m: 11430
    altitude_offset_m: -23
    start_time_s: 1307.0
    waypoints: [[44.8205, 10.3064], [47.1492, 5.0172]]
  - id: 1042
    speed_mps: 218.4
    altitude_m: 9760
    altitude_offset_m: 18
    start_time_s: 535.1
    waypoints: [[46.9945, 15.1307], [45.5762, 11.6090]]
  - id: 1043
    speed_mps: 236.2
    altitude_m: 8500
    altitude_offset_m: -19
    start_time_s: -215.9
    waypoints: [[44.9615, 14.6122], [46.1589, 7.4826]]
  - id: 1044
    speed_mps: 224.8
    altitude_m: 8381
    altitude_offset_m: -2
    start_time_s: 272.2
    waypoints: [[47.3418, 14.3119], [43.9308, 11.0565]]
  - id: 1045
    speed_mps: 240.5
    altitude_m: 10357
    altitude_offset_m: 1
    start_time_s: 390.4
    waypoints: [[46.3199, 5.9765], [46.0833, 11.6991]]
  - id: 1046
    speed_mps: 226.2
    altitude_m: 9333
    altitude_offset_m: -5
    start_time_s: -409.9
    waypoints: [[45.6421, 12.3997], [46.3102, 8.0821]]
  - id: 1047
    speed_mps: 259.9
    altitude_m: 6271
    altitude_offset_m: -133
    start_time_s: -256.0
    waypoints: [[43.8153, 11.4755], [44.9221, 10.5738], [45.9176, 11.7220], [46.8748, 10.4880], [47.6992, 11.9332]]
  - id: 1048
    speed_mps: 229.1
    altitude_m: 7302
    altitude_offset_m: 95
    start_time_s: 1426.7
    waypoints: [[43.7394, 14.7552], [46.5152, 9.0893]]
  - id: 1049
    speed_mps: 244.3
    altitude_m: 10858
    altitude_offset_m: -65
    start_time_s: 243.0
    waypoints: [[42.4317, 11.8559], [44.2589, 12.5778], [45.0340, 15.0179], [44.6396, 17.6407]]
  - id: 1050
    speed_mps: 222.7
    altitude_m: 7821
    altitude_offset_m: -136
    start_time_s: 288.7
    waypoints: [[45.7979, 11.0450], [47.2346, 16.8082]]
  - id: 1051
    speed_mps: 254.2
    altitude_m: 10961
    altitude_offset_m: -28
    start_time_s: 1190.6
    waypoints: [[45.5789, 16.5080], [47.5476, 10.6618]]
  - id: 1052
    speed_mps: 209.8
    altitude_m: 8070
    altitude_offset_m: 94
    start_time_s: 1098.5
    waypoints: [[46.2048, 10.8874], [45.6468, 15.8593]]
  - id: 1053
    speed_mps: 252.6
    altitude_m: 11644
    altitude_offset_m: 39
    start_time_s: 222.9
    waypoints: [[44.6772, 12.7857], [48.5216, 14.7903]]
  - id: 1054
    speed_mps: 223.8
    altitude_m: 8593
    altitude_offset_m: -13
    start_time_s: -891.0
    waypoints: [[47.7651, 14.7600], [45.2663, 9.8693]]
  - id: 1055
    speed_mps: 206.8
    altitude_m: 10520
    altitude_offset_m: -7
    start_time_s: 1333.2
    waypoints: [[42.9163, 7.6125], [47.6561, 8.8071]]
  - id: 1056
    speed_mps: 222.3
    altitude_m: 8681
    altitude_offset_m: -84
    start_time_s: -282.3
    waypoints: [[48.1094, 11.5607], [44.2159, 11.4384]]
  - id: 1057
    speed_mps: 238.8
    altitude_m: 6073
    altitude_offset_m: 35
    start_time_s: -160.8
    waypoints: [[48.3039, 15.0945], [45.0393, 8.5520]]
  - id: 1058
    speed_mps: 217.5
    altitude_m: 6070
    altitude_offset_m: -45
    start_time_s: 423.0
    waypoints: [[47.3564, 12.5158], [43.4416, 8.2421]]
  - id: 1059
    speed_mps: 204.7
    altitude_m: 9580
    altitude_offset_m: -131
    start_time_s: 592.2
    waypoints: [[45.3801, 15.5398], [44.7199, 11.4679]]
  - id: 1060
    speed_mps: 240.0
    altitude_m: 11526
    altitude_offset_m: -111
    start_time_s: 300.3
    waypoints: [[45.3798, 10.9956], [45.5746, 12.0807], [46.3343, 11.7946], [46.9946, 12.4143], [47.6937, 11.8860], [47.5236, 10.7488]]
  - id: 1061
    speed_mps: 221.4
    altitude_m: 11994
    altitude_offset_m: -122
    start_time_s: 634.8
    waypoints: [[43.7794, 12.4755], [47.0039, 14.0073]]
  - id: 1062
    speed_mps: 242.0
    altitude_m: 11147
    altitude_offset_m: 55
    start_time_s: 1018.5
    waypoints: [[47.5947, 5.1575], [47.0451, 6.5039], [47.8872, 7.4695], [48.6786, 6.3975], [49.7283, 6.1179], [50.2113, 4.6414]]
  - id: 1063
    speed_mps: 222.9
    altitude_m: 11804
    altitude_offset_m: 115
    start_time_s: -620.8
    waypoints: [[43.5587, 13.2050], [44.5735, 12.4793], [44.0153, 11.0891], [44.7309, 9.8460], [45.8717, 9.8328]]
  - id: 1064
    speed_mps: 210.8
    altitude_m: 8592
    altitude_offset_m: 77
    start_time_s: -353.3
    waypoints: [[45.6070, 11.8179], [45.8219, 10.5363], [46.6593, 9.9843], [47.3421, 10.8892]]
  - id: 1065
    speed_mps: 244.6
    altitude_m: 10244
    altitude_offset_m: -84
    start_time_s: 41.8
    waypoints: [[43.3669, 11.0000], [47.7635, 13.2579]]
  - id: 1066
    speed_mps: 252.5
    altitude_m: 11527
    altitude_offset_m: -106
    start_time_s: -703.9
    waypoints: [[47.5518, 9.3260], [43.4213, 12.1498]]
  - id: 1067
    speed_mps: 206.4
    altitude_m: 8138
    altitude_offset_m: 135
    start_time_s: -498.5
    waypoints: [[44.6524, 13.6162], [47.0670, 7.7398]]
  - id: 1068
    speed_mps: 258.9
    altitude_m: 8141
    altitude_offset_m: -38
    start_time_s: 474.0
    waypoints: [[46.8551, 15.0379], [46.3047, 13.0256], [47.0262, 11.1281], [46.7747, 8.9808]]
  - id: 1069
    speed_mps: 258.5
    altitude_m: 8922
    altitude_offset_m: -100
    start_time_s: 514.5
    waypoints: [[43.8785, 5.1984], [46.4156, 10.8110]]
  - id: 1070
    speed_mps: 229.1
    altitude_m: 7172
    altitude_offset_m: 21
    start_time_s: 7.7
    waypoints: [[45.4774, 16.7877], [45.9225, 15.1231], [47.1470, 14.7978], [47.2384, 12.9708], [46.3558, 11.6883]]
  - id: 1071
    speed_mps: 255.7
    altitude_m: 10152
    altitude_offset_m: 36
    start_time_s: -550.2
    waypoints: [[48.4549, 8.9456], [43.8339, 10.6413]]
  - id: 1072
    speed_mps: 211.0
    altitude_m: 11467
    altitude_offset_m: 12
    start_time_s: 480.1
    waypoints: [[45.1984, 12.2860], [45.0997, 6.6203]]
  - id: 1073
    speed_mps: 252.0
    altitude_m: 10222
    altitude_offset_m: -14
    start_time_s: -513.5
    waypoints: [[47.0425, 5.7191], [44.8717, 13.4994]]
  - id: 1074
    speed_mps: 216.9
    altitude_m: 11351
    altitude_offset_m: -59
    start_time_s: -297.8
    waypoints: [[44.5899, 8.8184], [47.7171, 12.7511]]
  - id: 1075
    speed_mps: 207.6
    altitude_m: 11612
    altitude_offset_m: -2
    start_time_s: -205.0
    waypoints: [[44.5506, 6.0942], [45.5291, 9.6629]]
  - id: 1076
    speed_mps: 230.9
    altitude_m: 6767
    altitude_offset_m: -13
    start_time_s: -549.2
    waypoints: [[48.4729, 6.4980], [44.0675, 9.9517]]
  - id: 1077
    speed_mps: 207.1
    altitude_m: 11171
    altitude_offset_m: 54
    start_time_s: 666.5
    waypoints: [[45.7197, 13.3321], [45.6216, 7.4390]]
  - id: 1078
    speed_mps: 237.9
    altitude_m: 10982
    altitude_offset_m: -16
    start_time_s: -785.5
    waypoints: [[45.7990, 11.7089], [44.2269, 7.5285]]
  - id: 1079
    speed_mps: 233.0
    altitude_m: 10870
    altitude_offset_m: -44
    start_time_s: 480.5
    waypoints: [[44.6663, 7.7344], [45.5454, 8.5263], [45.0259, 9.8098], [45.8187, 10.7727], [45.0674, 11.8013], [44.0258, 11.8259]]
  - id: 1080
    speed_mps: 244.6
    altitude_m: 10357
    altitude_offset_m: 146
    start_time_s: -233.4
    waypoints: [[47.8981, 12.3889], [44.0450, 12.1811]]
  - id: 1081
    speed_mps: 250.3
    altitude_m: 11249
    altitude_offset_m: -117
    start_time_s: 1379.3
    waypoints: [[45.2502, 9.4517], [46.1975, 16.5082]]
  - id: 1082
    speed_mps: 206.2
    altitude_m: 9144
    altitude_offset_m: 77
    start_time_s: -119.5
    waypoints: [[44.4630, 11.0584], [47.6594, 12.8875]]
  - id: 1083
    speed_mps: 228.1
    altitude_m: 11177
    altitude_offset_m: -25
    start_time_s: 731.0
    waypoints: [[44.9623, 12.0796], [47.8867, 13.4990]]
  - id: 1084
    speed_mps: 258.8
    altitude_m: 8057
    altitude_offset_m: 92
    start_time_s: -310.8
    waypoints: [[48.1560, 9.9180], [44.8364, 10.9028]]
  - id: 1085
    speed_mps: 200.3
    altitude_m: 7269
    altitude_offset_m: 62
    start_time_s: -517.5
    waypoints: [[45.5277, 6.9335], [47.0083, 11.4597]]
  - id: 1086
    speed_mps: 200.6
    altitude_m: 11652
    altitude_offset_m: 20
    start_time_s: -687.6
    waypoints: [[44.8769, 12.8057], [45.7782, 12.7242], [45.8291, 14.0177], [45.3528, 15.1144], [45.8518, 16.1904]]
  - id: 1087
    speed_mps: 205.0
    altitude_m: 10893
    altitude_offset_m: 33
    start_time_s: 773.6
    waypoints: [[44.5092, 11.7060], [45.7122, 6.1026]]
  - id: 1088
    speed_mps: 235.6
    altitude_m: 11479
    altitude_offset_m: -81
    start_time_s: 556.8
    waypoints: [[47.3675, 9.4912], [46.6357, 10.5264], [45.6299, 10.7406], [45.2577, 12.0893], [46.2300, 12.5154], [47.1799, 11.9867]]
  - id: 1089
    speed_mps: 234.3
    altitude_m: 11072
    altitude_offset_m: -145
    start_time_s: 1211.8
    waypoints: [[47.0560, 10.9517], [44.0050, 14.2393]]
  - id: 1090
    speed_mps: 213.3
    altitude_m: 6012
    altitude_offset_m: 74
    start_time_s: 1178.6
    waypoints: [[46.4150, 9.3327], [47.5546, 5.7067]]
  - id: 1091
    speed_mps: 231.5
    altitude_m: 9612
    altitude_offset_m: -72
    start_time_s: 1163.7
    waypoints: [[48.3629, 13.5554], [43.6257, 13.8193]]
  - id: 1092
    speed_mps: 253.1
    altitude_m: 11114
    altitude_offset_m: -117
    start_time_s: 1039.0
    waypoints: [[43.4252, 12.7383], [44.4388, 12.9967], [44.3941, 14.4382], [45.2777, 15.1862], [44.9027, 16.5459], [43.9051, 16.9080]]
  - id: 1093
    speed_mps: 232.0
    altitude_m: 10188
    altitude_offset_m: 93
    start_time_s: 319.7
    waypoints: [[47.5549, 7.7310], [46.9297, 8.8756], [47.6729, 9.8564], [48.3441, 8.7538], [47.8516, 7.4553], [48.6842, 6.6303]]
  - id: 1094
    speed_mps: 200.1
    altitude_m: 11020
    altitude_offset_m: 27
    start_time_s: -654.4
    waypoints: [[47.1669, 14.2435], [44.8154, 11.0457]]
  - id: 1095
    speed_mps: 233.0
    altitude_m: 6322
    altitude_offset_m: -140
    start_time_s: 1453.2
    waypoints: [[47.0880, 12.5899], [44.0938, 14.6410]]
  - id: 1096
    speed_mps: 251.1
    altitude_m: 8571
    altitude_offset_m: 6
    start_time_s: 1463.1
    waypoints: [[47.8386, 9.9540], [46.3634, 9.2898], [46.1035, 7.0912], [44.6227, 6.4743]]
  - id: 1097
    speed_mps: 212.4
    altitude_m: 10082
    altitude_offset_m: -101
    start_time_s: 171.9
    waypoints: [[44.4237, 12.3310], [46.9051, 8.2721]]
  - id: 1098
    speed_mps: 210.3
    altitude_m: 8022
    altitude_offset_m: 110
    start_time_s: 1411.8
    waypoints: [[45.8003, 8.9173], [45.7556, 15.0932]]
  - id: 1099
    speed_mps: 222.4
    altitude_m: 6957
    altitude_offset_m: -69
    start_time_s: -527.3
    waypoints: [[44.6987, 9.3555], [45.5248, 16.3324]]
  - id: 1100
    speed_mps: 209.4
    altitude_m: 9424
    altitude_offset_m: 132
    start_time_s: -774.1
    waypoints: [[47.1608, 9.4267], [44.8874, 13.6449]]
  - id: 1101
    speed_mps: 231.9
    altitude_m: 11841
    altitude_offset_m: 34
    start_time_s: 877.6
    waypoints: [[47.9945, 12.8391], [43.6240, 12.2970]]
  - id: 1102
    speed_mps: 259.9
    altitude_m: 6754
    altitude_offset_m: -127
    start_time_s: -640.6
    waypoints: [[45.0980, 12.6269], [48.0592, 7.3953]]
  - id: 1103
    speed_mps: 257.7
    altitude_m: 10766
    altitude_offset_m: -27
    start_time_s: 172.0
    waypoints: [[44.8225, 10.6558], [48.2483, 9.0929]]
  - id: 1104
    speed_mps: 200.9
    altitude_m: 10847
    altitude_offset_m: 140
    start_time_s: -157.0
    waypoints: [[47.1248, 7.7281], [45.7887, 8.2138], [45.5443, 10.1534], [44.1731, 10.3365]]
  - id: 1105
    speed_mps: 224.0
    altitude_m: 8956
    altitude_offset_m: 60
    start_time_s: -428.6
    waypoints: [[46.4917, 13.9887], [47.3205, 6.6068]]
  - id: 1106
    speed_mps: 225.6
    altitude_m: 9750
    altitude_offset_m: -104
    start_time_s: -776.2
    waypoints: [[46.7063, 12.4144], [46.4143, 11.2836], [45.5932, 11.1037], [45.0668, 12.0176], [45.6182, 12.9012]]
  - id: 1107
    speed_mps: 214.9
    altitude_m: 8958
    altitude_offset_m: -40
    start_time_s: 1110.0
    waypoints: [[46.1158, 14.2588], [45.7173, 9.6473]]
  - id: 1108
    speed_mps: 250.4
    altitude_m: 11020
    altitude_offset_m: -68
    start_time_s: -472.5
    waypoints: [[46.6130, 9.6948], [46.1829, 12.0427], [46.8365, 14.2841], [48.1933, 15.7394]]
  - id: 1109
    speed_mps: 245.6
    altitude_m: 11739
    altitude_offset_m: -122
    start_time_s: 363.7
    waypoints: [[46.7526, 10.7092], [43.5271, 14.1974]]
  - id: 1110
    speed_mps: 238.3
    altitude_m: 6822
    altitude_offset_m: 28
    start_time_s: -829.6
    waypoints: [[45.4848, 10.9397], [46.2042, 5.1207]]
  - id: 1111
    speed_mps: 229.9
    altitude_m: 6911
    altitude_offset_m: 58
    start_time_s: 156.3
    waypoints: [[47.0302, 12.6293], [45.0571, 8.3071]]
  - id: 1112
    speed_mps: 252.1
    altitude_m: 9269
    altitude_offset_m: -85
    start_time_s: -211.5
    waypoints: [[43.8863, 8.4325], [45.3102, 8.0797], [46.1091, 9.8055], [45.4964, 11.6842], [44.0562, 11.8637]]
  - id: 1113
    speed_mps: 222.7
    altitude_m: 8103
    altitude_offset_m: 16
    start_time_s: 1009.6
    waypoints: [[46.9625, 12.7444], [43.7430, 11.4533]]
  - id: 1114
    speed_mps: 259.8
    altitude_m: 8537
    altitude_offset_m: 108
    start_time_s: -843.2
    waypoints: [[43.8647, 16.9293], [46.9204, 9.4651]]
  - id: 1115
    speed_mps: 254.0
    altitude_m: 7893
    altitude_offset_m: 118
    start_time_s: 1209.2
    waypoints: [[47.3240, 15.3498], [45.8951, 9.9744]]
  - id: 1116
    speed_mps: 201.8
    altitude_m: 9539
    altitude_offset_m: -99
    start_time_s: 376.7
    waypoints: [[44.4958, 11.3479], [47.5127, 8.6818]]
  - id: 1117
    speed_mps: 237.6
    altitude_m: 9998
    altitude_offset_m: -128
    start_time_s: 109.8
    waypoints: [[47.5286, 11.8287], [46.4203, 10.8010], [45.5304, 12.1874], [44.3276, 11.4491], [43.8610, 9.7424]]
  - id: 1118
    speed_mps: 232.5
    altitude_m: 6548
    altitude_offset_m: 124
    start_time_s: 817.6
    waypoints: [[47.3879, 11.8417], [43.9884, 5.8192]]
  - id: 1119
    speed_mps: 252.5
    altitude_m: 9204
    altitude_offset_m: -52
    start_time_s: 1089.8
    waypoints: [[46.6630, 10.2399], [44.3381, 5.0707]]
  - id: 1120
    speed_mps: 255.6
    altitude_m: 11837
    altitude_offset_m: -100
    start_time_s: 1383.9
    waypoints: [[44.8515, 13.0030], [45.5517, 12.2877], [45.3242, 11.1017], [45.6227, 9.9474], [46.4839, 9.8723], [46.4210, 11.1212]]
  - id: 1121
    speed_mps: 226.1
    altitude_m: 11436
    altitude_offset_m: 90
    start_time_s: -849.8
    waypoints: [[47.5210, 8.5903], [44.4617, 11.8675]]
  - id: 1122
    speed_mps: 232.4
    altitude_m: 9423
    altitude_offset_m: -71
    start_time_s: 695.3
    waypoints: [[46.0686, 16.1987], [44.0035, 11.1280]]
  - id: 1123
    speed_mps: 229.5
    altitude_m: 6526
    altitude_offset_m: 65
    start_time_s: 643.0
    waypoints: [[48.1816, 8.4543], [47.1566, 8.5245], [46.3589, 9.4664], [46.1109, 10.9058], [45.0930, 10.7208]]
  - id: 1124
    speed_mps: 234.6
    altitude_m: 9107
    altitude_offset_m: 57
    start_time_s: -785.1
    waypoints: [[43.9103, 6.4406], [47.0702, 11.7295]]
  - id: 1125
    speed_mps: 235.7
    altitude_m: 8592
    altitude_offset_m: -62
    start_time_s: 1176.0
    waypoints: [[44.9319, 5.8308], [45.7550, 6.7754], [46.7334, 6.1952], [47.1612, 7.6119], [46.7535, 9.0416], [47.5423, 10.0774]]
  - id: 1126
    speed_mps: 224.0
    altitude_m: 11386
    altitude_offset_m: -12
    start_time_s: -73.3
    waypoints: [[44.4200, 13.7783], [49.1968, 11.1841]]
  - id: 1127
    speed_mps: 254.9
    altitude_m: 10083
    altitude_offset_m: -63
    start_time_s: -17.9
    waypoints: [[45.7781, 13.9178], [46.0607, 12.6173], [46.9054, 11.9932], [47.4087, 13.1743], [46.8611, 14.3115], [46.0782, 13.5358]]
  - id: 1128
    speed_mps: 259.5
    altitude_m: 9436
    altitude_offset_m: 92
    start_time_s: 442.9
    waypoints: [[48.2117, 10.7310], [43.7596, 13.4310]]
  - id: 1129
    speed_mps: 231.8
    altitude_m: 8320
    altitude_offset_m: -65
    start_time_s: 502.3
    waypoints: [[46.7598, 13.5821], [45.8520, 8.2060]]
  - id: 1130
    speed_mps: 202.2
    altitude_m: 8552
    altitude_offset_m: -68
    start_time_s: 1336.6
    waypoints: [[43.6972, 14.7778], [46.6418, 10.6846]]
  - id: 1131
    speed_mps: 243.2
    altitude_m: 6300
    altitude_offset_m: 107
    start_time_s: 413.4
    waypoints: [[44.3782, 13.1066], [47.4413, 8.0941]]
  - id: 1132
    speed_mps: 202.5
    altitude_m: 9844
    altitude_offset_m: -67
    start_time_s: -597.3
    waypoints: [[44.8666, 11.0890], [45.6918, 5.1939]]
  - id: 1133
    speed_mps: 245.3
    altitude_m: 7949
    altitude_offset_m: -19
    start_time_s: 406.9
    waypoints: [[48.0603, 11.1988], [42.6805, 9.4931]]
  - id: 1134
    speed_mps: 248.8
    altitude_m: 9098
    altitude_offset_m: 5
    start_time_s: 261.1
    waypoints: [[45.9754, 12.6001], [45.2083, 4.8614]]
  - id: 1135
    speed_mps: 254.6
    altitude_m: 6380
    altitude_offset_m: -149
    start_time_s: 887.4
    waypoints: [[43.6708, 8.1932], [48.3184, 10.0992]]
  - id: 1136
    speed_mps: 204.7
    altitude_m: 8511
    altitude_offset_m: -64
    start_time_s: 1118.7
    waypoints: [[47.1744, 8.7104], [46.7158, 15.0441]]
  - id: 1137
    speed_mps: 258.7
    altitude_m: 8007
    altitude_offset_m: 73
    start_time_s: -121.8
    waypoints: [[47.4518, 5.6451], [46.1932, 11.3131]]
  - id: 1138
    speed_mps: 245.8
    altitude_m: 6273
    altitude_offset_m: 144
    start_time_s: -218.3
    waypoints: [[48.7573, 10.1778], [43.8226, 10.8752]]
  - id: 1139
    speed_mps: 217.2
    altitude_m: 9551
    altitude_offset_m: -47
    start_time_s: 653.3
    waypoints: [[47.9796, 7.6690], [47.0353, 7.9916], [47.1949, 9.3962], [47.8845, 10.4047], [47.2552, 11.4971]]
  - id: 1140
    speed_mps: 239.5
    altitude_m: 6165
    altitude_offset_m: -7
    start_time_s: -318.2
    waypoints: [[44.3873, 12.7586], [47.5262, 13.5514]]
  - id: 1141
    speed_mps: 220.2
    altitude_m: 9433
    altitude_offset_m: -133
    start_time_s: -528.1
    waypoints: [[44.3916, 12.8849], [47.4784, 13.7224]]
  - id: 1142
    speed_mps: 208.2
    altitude_m: 8639
    altitude_offset_m: -4
    start_time_s: 1360.6
    waypoints: [[46.1468, 12.3005], [46.3901, 5.6483]]
  - id: 1143
    speed_mps: 219.4
    altitude_m: 7870
    altitude_offset_m: -42
    start_time_s: 1322.7
    waypoints: [[46.7677, 11.9857], [44.4273, 15.0373]]
  - id: 1144
    speed_mps: 238.5
    altitude_m: 8246
    altitude_offset_m: 1
    start_time_s: 82.8
    waypoints: [[44.9463, 9.0201], [45.3282, 15.6199]]
  - id: 1145
    speed_mps: 257.1
    altitude_m: 9652
    altitude_offset_m: -60
    start_time_s: -122.7
    waypoints: [[48.0047, 10.0744], [46.8813, 11.1430], [46.2753, 9.4111], [44.9395, 9.4273]]
  - id: 1146
    speed_mps: 238.6
    altitude_m: 7619
    altitude_offset_m: -56
    start_time_s: -880.3
    waypoints: [[43.5348, 14.7615], [47.4252, 10.8842]]
  - id: 1147
    speed_mps: 236.1
    altitude_m: 11259
    altitude_offset_m: 124
    start_time_s: -186.4
    waypoints: [[47.9938, 16.1392], [45.3957, 11.7325]]
  - id: 1148
    speed_mps: 238.6
    altitude_m: 6807
    altitude_offset_m: 83
    start_time_s: 417.8
    waypoints: [[44.2939, 9.3177], [47.3052, 9.1822]]
  - id: 1149
    speed_mps: 258.9
    altitude_m: 9779
    altitude_offset_m: -42
    start_time_s: 1246.7
    waypoints: [[44.9075, 7.7306], [46.3830, 12.8397]]
  - id: 1150
    speed_mps: 201.0
    altitude_m: 10174
    altitude_offset_m: -129
    start_time_s: 565.1
    waypoints: [[45.0300, 11.7734], [46.7941, 14.6484]]
  - id: 1151
    speed_mps: 249.3
    altitude_m: 7470
    altitude_offset_m: -134
    start_time_s: 1041.1
    waypoints: [[45.9904, 13.4165], [45.1736, 5.3623]]
  - id: 1152
    speed_mps: 258.1
    altitude_m: 9191
    altitude_offset_m: -121
    start_time_s: -491.2
    waypoints: [[47.6812, 11.3051], [43.8163, 14.5525]]
  - id: 1153
    speed_mps: 252.3
    altitude_m: 10999
    altitude_offset_m: -111
    start_time_s: 756.6
    waypoints: [[48.4272, 10.0583], [45.2998, 12.8371]]
  - id: 1154
    speed_mps: 252.1
    altitude_m: 11231
    altitude_offset_m: 25
    start_time_s: 151.7
    waypoints: [[44.7679, 5.5358], [45.4493, 13.6867]]
  - id: 1155
    speed_mps: 255.2
    altitude_m: 10480
    altitude_offset_m: 6
    start_time_s: 1182.8
    waypoints: [[45.2996, 10.1432], [47.7976, 4.9112]]
  - id: 1156
    speed_mps: 227.4
    altitude_m: 10844
    altitude_offset_m: -111
    start_time_s: 1253.4
    waypoints: [[45.9577, 10.1780], [45.5911, 6.0866]]
  - id: 1157
    speed_mps: 248.4
    altitude_m: 8140
    altitude_offset_m: 113
    start_time_s: -212.7
    waypoints: [[42.5945, 12.9569], [43.9018, 12.8351], [44.3583, 11.1239], [43.7764, 9.4899], [42.5356, 8.9127]]
  - id: 1158
    speed_mps: 246.7
    altitude_m: 6051
    altitude_offset_m: 51
    start_time_s: 1301.1
    waypoints: [[45.8367, 12.6952], [46.2642, 6.9870]]
  - id: 1159
    speed_mps: 233.5
    altitude_m: 11402
    altitude_offset_m: 63
    start_time_s: 385.3
    waypoints: [[46.6116, 9.8705], [45.7701, 11.0859], [44.5811, 11.1521], [43.8444, 9.8483]]
  - id: 1160
    speed_mps: 233.1
    altitude_m: 9240
    altitude_offset_m: 119
    start_time_s: -237.7
    waypoints: [[48.8081, 13.2877], [43.7617, 13.7951]]
  - id: 1161
    speed_mps: 208.3
    altitude_m: 7641
    altitude_offset_m: -56
    start_time_s: 470.0
    waypoints: [[43.4988, 12.1572], [46.9968, 9.6190]]
  - id: 1162
    speed_mps: 218.1
    altitude_m: 9983
    altitude_offset_m: 121
    start_time_s: -736.7
    waypoints: [[43.8876, 9.7744], [47.1445, 12.4435]]
  - id: 1163
    speed_mps: 203.4
    altitude_m: 8961
    altitude_offset_m: 143
    start_time_s: 1052.0
    waypoints: [[43.3750, 11.3277], [47.2155, 10.7549]]
  - id: 1164
    speed_mps: 223.0
    altitude_m: 9965
    altitude_offset_m: 123
    start_time_s: 193.0
    waypoints: [[47.1795, 9.7761], [44.4252, 15.0080]]
  - id: 1165
    speed_mps: 241.2
    altitude_m: 6383
    altitude_offset_m: -136
    start_time_s: 8.4
    waypoints: [[43.9408, 5.8571], [44.9792, 6.8011], [45.8685, 5.5743], [46.1053, 3.8258], [46.9533, 2.5151]]
  - id: 1166
    speed_mps: 244.8
    altitude_m: 6329
    altitude_offset_m: 105
    start_time_s: -837.8
    waypoints: [[48.2480, 9.1206], [44.4909, 14.9424]]
  - id: 1167
    speed_mps: 221.2
    altitude_m: 10695
    altitude_offset_m: 145
    start_time_s: 264.5
    waypoints: [[44.7924, 12.5367], [48.7227, 11.9076]]
  - id: 1168
    speed_mps: 232.3
    altitude_m: 8001
    altitude_offset_m: -118
    start_time_s: -782.7
    waypoints: [[44.7461, 6.9720], [47.1812, 11.6893]]
  - id: 1169
    speed_mps: 216.3
    altitude_m: 8905
    altitude_offset_m: 110
    start_time_s: 1210.3
    waypoints: [[45.0679, 12.6269], [47.3276, 9.8374]]
  - id: 1170
    speed_mps: 243.4
    altitude_m: 10624
    altitude_offset_m: 95
    start_time_s: 1008.6
    waypoints: [[47.0101, 12.4036], [46.2821, 12.6355], [46.5137, 13.6627], [47.1851, 13.1899], [47.1937, 12.0933], [47.8835, 11.6755]]
  - id: 1171
    speed_mps: 230.7
    altitude_m: 6103
    altitude_offset_m: -140
    start_time_s: -714.8
    waypoints: [[48.0072, 15.5545], [45.2445, 11.9476]]
  - id: 1172
    speed_mps: 215.2
    altitude_m: 11327
    altitude_offset_m: 62
    start_time_s: 1451.0
    waypoints: [[43.9205, 8.0229], [47.1650, 10.8055]]
  - id: 1173
    speed_mps: 233.7
    altitude_m: 7186
    altitude_offset_m: 78
    start_time_s: 894.5
    waypoints: [[44.5476, 9.9189], [47.8661, 6.8504]]
  - id: 1174
    speed_mps: 207.9
    altitude_m: 9194
    altitude_offset_m: 75
    start_time_s: 259.7
    waypoints: [[44.4019, 13.7207], [48.9241, 11.8700]]
  - id: 1175
    speed_mps: 243.9
    altitude_m: 6161
    altitude_offset_m: -133
    start_time_s: -188.1
    waypoints: [[43.4429, 11.7629], [46.8137, 5.5585]]
  - id: 1176
    speed_mps: 249.6
    altitude_m: 11746
    altitude_offset_m: 141
    start_time_s: 255.1
    waypoints: [[47.3378, 9.8575], [45.5946, 14.3953]]
  - id: 1177
    speed_mps: 249.5
    altitude_m: 7472
    altitude_offset_m: -128
    start_time_s: 1246.6
    waypoints: [[48.4883, 9.0949], [47.4507, 10.0960], [47.8318, 11.8400], [46.8794, 13.0014]]
  - id: 1178
    speed_mps: 246.7
    altitude_m: 8912
    altitude_offset_m: -125
    start_time_s: 1079.2
    waypoints: [[47.6295, 10.1421], [45.1956, 14.7091]]
  - id: 1179
    speed_mps: 217.3
    altitude_m: 10581
    altitude_offset_m: 134
    start_time_s: -535.2
    waypoints: [[47.0036, 8.8581], [44.3337, 7.8849]]
  - id: 1180
    speed_mps: 208.3
    altitude_m: 8698
    altitude_offset_m: -6
    start_time_s: -892.9
    waypoints: [[44.4607, 11.2224], [46.2446, 5.3333]]
  - id: 1181
    speed_mps: 212.5
    altitude_m: 9999
    altitude_offset_m: -96
    start_time_s: 1191.7
    waypoints: [[44.5140, 13.3042], [47.3005, 14.2092]]
  - id: 1182
    speed_mps: 225.6
    altitude_m: 6591
    altitude_offset_m: -32
    start_time_s: 729.5
    waypoints: [[46.9551, 6.5944], [46.9636, 7.7656], [47.7534, 7.5826], [48.4666, 8.1234], [49.2298, 7.7621], [49.3668, 6.5544]]
  - id: 1183
    speed_mps: 214.1
    altitude_m: 7645
    altitude_offset_m: 37
    start_time_s: 837.7
    waypoints: [[44.0068, 9.5361], [48.1851, 11.8470]]
  - id: 1184
    speed_mps: 237.0
    altitude_m: 7076
    altitude_offset_m: -70
    start_time_s: 138.9
    waypoints: [[45.4232, 8.9078], [45.3984, 14.9498]]
  - id: 1185
    speed_mps: 218.4
    altitude_m: 10198
    altitude_offset_m: 124
    start_time_s: 1420.2
    waypoints: [[45.2566, 5.1956], [45.8501, 6.3162], [45.3034, 7.4849], [46.2047, 8.0502], [46.5722, 9.3733], [47.4843, 9.9145]]
  - id: 1186
    speed_mps: 221.2
    altitude_m: 9309
    altitude_offset_m: 53
    start_time_s: 206.4
    waypoints: [[44.6504, 7.9380], [45.0061, 9.1961], [44.1726, 9.8664], [44.0616, 11.1954]]
  - id: 1187
    speed_mps: 240.4
    altitude_m: 11494
    altitude_offset_m: -34
    start_time_s: 1481.6
    waypoints: [[48.6440, 13.0394], [43.0592, 13.0573]]
  - id: 1188
    speed_mps: 248.8
    altitude_m: 9183
    altitude_offset_m: -40
    start_time_s: -16.7
    waypoints: [[47.3502, 11.8756], [44.4690, 5.4133]]
  - id: 1189
    speed_mps: 250.9
    altitude_m: 10551
    altitude_offset_m: -115
    start_time_s: 80.0
    waypoints: [[46.4193, 6.7373], [45.7207, 7.7536], [44.9713, 6.8275], [45.6527, 5.8011], [45.5998, 4.3838]]
  - id: 1190
    speed_mps: 244.9
    altitude_m: 10323
    altitude_offset_m: 146
    start_time_s: 1488.3
    waypoints: [[47.3433, 7.9354], [44.0348, 13.7668]]
  - id: 1191
    speed_mps: 232.4
    altitude_m: 6292
    altitude_offset_m: -58
    start_time_s: 1222.8
    waypoints: [[49.2647, 9.3020], [48.2479, 9.2136], [47.4714, 10.1959], [46.7041, 9.2121], [45.9982, 10.2759], [45.2544, 9.2810]]
  - id: 1192
    speed_mps: 257.1
    altitude_m: 6889
    altitude_offset_m: 131
    start_time_s: -454.3
    waypoints: [[48.7681, 8.2617], [43.3655, 10.1362]]
  - id: 1193
    speed_mps: 253.1
    altitude_m: 8580
    altitude_offset_m: 12
    start_time_s: -729.3
    waypoints: [[47.6896, 13.2921], [44.1432, 13.2475]]
  - id: 1194
    speed_mps: 240.6
    altitude_m: 7650
    altitude_offset_m: 11
    start_time_s: 1116.9
    waypoints: [[45.0230, 13.5291], [45.4887, 12.1404], [46.5702, 12.0636], [47.4552, 12.9787], [48.5359, 13.0789], [49.0335, 14.5385]]
  - id: 1195
    speed_mps: 204.4
    altitude_m: 7712
    altitude_offset_m: -97
    start_time_s: -390.0
    waypoints: [[48.3179, 16.5375], [45.3393, 11.3204]]
  - id: 1196
    speed_mps: 251.5
    altitude_m: 9448
    altitude_offset_m: 1
    start_time_s: 909.4
    waypoints: [[48.8215, 10.1897], [45.0211, 8.3970]]
  - id: 1197
    speed_mps: 206.6
    altitude_m: 11626
    altitude_offset_m: -120
    start_time_s: -333.5
    waypoints: [[45.7970, 7.5350], [48.0077, 12.0845]]
  - id: 1198
    speed_mps: 218.7
    altitude_m: 10126
    altitude_offset_m: -16
    start_time_s: -234.0
    waypoints: [[47.2701, 11.8914], [43.2095, 13.7515]]
  - id: 1199
    speed_mps: 224.6
    altitude_m: 11931
    altitude_offset_m: 34
    start_time_s: 470.7
    waypoints: [[45.3264, 15.0650], [47.4807, 12.1018]]
  - id: 1200
    speed_mps: 232.5
    altitude_m: 9924
    altitude_offset_m: 128
    start_time_s: 1395.0
    waypoints: [[45.9821, 15.5779], [44.1125, 10.9210]]
  - id: 1201
    speed_mps: 255.1
    altitude_m: 10144
    altitude_offset_m: -84
    start_time_s: -377.1
    waypoints: [[45.0279, 13.1758], [45.7828, 13.1397], [45.7129, 14.2175], [46.0585, 15.1825], [46.8084, 15.3142], [47.4872, 14.8269]]
  - id: 1202
    speed_mps: 239.0
    altitude_m: 7135
    altitude_offset_m: -96
    start_time_s: 507.3
    waypoints: [[48.1599, 10.1673], [42.9493, 12.2161]]
  - id: 1203
    speed_mps: 217.7
    altitude_m: 9583
    altitude_offset_m: 86
    start_time_s: 884.2
    waypoints: [[47.4207, 13.2379], [44.4893, 13.9273]]
  - id: 1204
    speed_mps: 246.4
    altitude_m: 10725
    altitude_offset_m: -110
    start_time_s: 155.6
    waypoints: [[48.2584, 12.7405], [44.3708, 13.0800]]
  - id: 1205
    speed_mps: 201.8
    altitude_m: 11435
    altitude_offset_m: -92
    start_time_s: -466.8
    waypoints: [[44.4513, 9.1473], [44.9086, 10.8249], [45.9820, 11.8119], [45.4429, 13.4705]]
  - id: 1206
    speed_mps: 236.2
    altitude_m: 8105
    altitude_offset_m: -7
    start_time_s: -120.6
    waypoints: [[44.6867, 9.0663], [47.5549, 7.6888]]
  - id: 1207
    speed_mps: 237.1
    altitude_m: 8471
    altitude_offset_m: -22
    start_time_s: 112.5
    waypoints: [[43.4693, 7.9974], [47.4557, 11.7956]]
  - id: 1208
    speed_mps: 203.5
    altitude_m: 9470
    altitude_offset_m: 148
    start_time_s: 755.4
    waypoints: [[43.9068, 8.9206], [47.8679, 10.6087]]
  - id: 1209
    speed_mps: 225.9
    altitude_m: 6670
    altitude_offset_m: -130
    start_time_s: -376.7
    waypoints: [[48.0268, 8.7576], [47.4531, 9.4805], [47.0574, 8.5383], [47.4760, 7.6176], [48.1081, 8.2240], [48.3223, 9.3059]]
  - id: 1210
    speed_mps: 244.8
    altitude_m: 6895
    altitude_offset_m: 111
    start_time_s: 318.3
    waypoints: [[45.2499, 10.2518], [47.1823, 4.5725]]
  - id: 1211
    speed_mps: 221.1
    altitude_m: 9630
    altitude_offset_m: -11
    start_time_s: 1339.6
    waypoints: [[47.1086, 5.4612], [46.5936, 9.7265]]
  - id: 1212
    speed_mps: 234.8
    altitude_m: 7113
    altitude_offset_m: -109
    start_time_s: 105.4
    waypoints: [[48.0067, 6.6887], [44.5871, 11.5651]]
  - id: 1213
    speed_mps: 225.3
    altitude_m: 10201
    altitude_offset_m: -79
    start_time_s: 1313.4
    waypoints: [[46.6828, 11.1323], [44.4975, 6.3606]]
  - id: 1214
    speed_mps: 217.8
    altitude_m: 9961
    altitude_offset_m: 123
    start_time_s: -599.3
    waypoints: [[46.8043, 7.8417], [43.9565, 7.5895]]
  - id: 1215
    speed_mps: 224.5
    altitude_m: 11115
    altitude_offset_m: -97
    start_time_s: -667.0
    waypoints: [[43.2740, 11.0525], [47.9098, 13.8906]]
  - id: 1216
    speed_mps: 257.1
    altitude_m: 6979
    altitude_offset_m: -23
    start_time_s: -878.2
    waypoints: [[48.5919, 9.8257], [44.2378, 7.4276]]
  - id: 1217
    speed_mps: 247.6
    altitude_m: 8704
    altitude_offset_m: -138
    start_time_s: 1345.6
    waypoints: [[47.8575, 6.1585], [47.2470, 7.8957], [48.3036, 9.0778], [47.4072, 10.5258]]
  - id: 1218
    speed_mps: 223.0
    altitude_m: 10304
    altitude_offset_m: -4
    start_time_s: -677.3
    waypoints: [[47.4447, 14.7363], [46.3436, 8.2510]]
  - id: 1219
    speed_mps: 257.2
    altitude_m: 6443
    altitude_offset_m: 60
    start_time_s: 1350.2
    waypoints: [[44.9567, 10.4525], [46.4451, 14.6749]]
  - id: 1220
    speed_mps: 254.3
    altitude_m: 7018
    altitude_offset_m: 71
    start_time_s: 1165.5
    waypoints: [[46.9090, 5.0505], [44.9687, 10.7542]]
  - id: 1221
    speed_mps: 233.1
    altitude_m: 9929
    altitude_offset_m: -48
    start_time_s: 1274.1
    waypoints: [[47.8367, 7.3199], [47.4373, 8.2257], [48.0213, 8.8756], [48.5651, 8.1448], [49.1908, 8.7149], [49.8993, 8.4476]]
  - id: 1222
    speed_mps: 223.7
    altitude_m: 7488
    altitude_offset_m: -22
    start_time_s: 1308.6
    waypoints: [[47.1264, 9.8671], [43.1058, 8.3078]]
  - id: 1223
    speed_mps: 209.0
    altitude_m: 11745
    altitude_offset_m: 98
    start_time_s: 933.2
    waypoints: [[46.1818, 11.0140], [46.4409, 7.0469]]
  - id: 1224
    speed_mps: 222.0
    altitude_m: 7149
    altitude_offset_m: 113
    start_time_s: -150.2
    waypoints: [[47.9235, 13.1564], [46.6989, 13.0988], [46.6359, 11.3158], [45.8232, 9.9905], [46.0444, 8.2579]]
  - id: 1225
    speed_mps: 253.2
    altitude_m: 9523
    altitude_offset_m: -16
    start_time_s: -95.8
    waypoints: [[44.5071, 11.9428], [45.2362, 12.6183], [45.1306, 13.8466], [44.2641, 13.9868], [44.1969, 15.2004], [43.3375, 15.4074]]
  - id: 1226
    speed_mps: 240.3
    altitude_m: 8285
    altitude_offset_m: -133
    start_time_s: -633.3
    waypoints: [[47.8753, 11.6043], [43.3428, 8.7244]]
  - id: 1227
    speed_mps: 214.7
    altitude_m: 7099
    altitude_offset_m: 132
    start_time_s: 399.2
    waypoints: [[47.3127, 5.4432], [45.5811, 11.5465]]
  - id: 1228
    speed_mps: 248.6
    altitude_m: 11889
    altitude_offset_m: -47
    start_time_s: -190.6
    waypoints: [[47.8202, 11.0476], [47.1554, 10.1529], [46.3534, 10.7444], [45.5187, 10.2656], [45.3151, 11.5125]]
  - id: 1229
    speed_mps: 259.1
    altitude_m: 11031
    altitude_offset_m: -7
    start_time_s: 310.6
    waypoints: [[45.0634, 10.1143], [45.4591, 14.7820]]
  - id: 1230
    speed_mps: 216.0
    altitude_m: 7177
    altitude_offset_m: -136
    start_time_s: 509.6
    waypoints: [[44.6994, 10.0040], [45.2436, 16.5163]]
  - id: 1231
    speed_mps: 250.2
    altitude_m: 7600
    altitude_offset_m: -143
    start_time_s: 1079.2
    waypoints: [[47.6606, 4.0955], [45.8705, 11.2948]]
  - id: 1232
    speed_mps: 230.7
    altitude_m: 11303
    altitude_offset_m: -116
    start_time_s: 136.9
    waypoints: [[46.7559, 14.1775], [46.8107, 6.8372]]
  - id: 1233
    speed_mps: 218.1
    altitude_m: 7727
    altitude_offset_m: 13
    start_time_s: -285.5
    waypoints: [[45.8174, 11.0787], [45.3565, 6.8159]]
  - id: 1234
    speed_mps: 217.0
    altitude_m: 6085
    altitude_offset_m: -72
    start_time_s: 148.0
    waypoints: [[46.2857, 10.2910], [46.0614, 9.3218], [45.3721, 9.0923], [44.9335, 9.8797], [44.8634, 10.8738], [44.1563, 10.9141]]
  - id: 1235
    speed_mps: 258.6
    altitude_m: 10368
    altitude_offset_m: 88
    start_time_s: 798.2
    waypoints: [[45.7875, 15.3168], [44.2832, 7.9500]]
  - id: 1236
    speed_mps: 242.7
    altitude_m: 7808
    altitude_offset_m: -106
    start_time_s: -778.4
    waypoints: [[44.9106, 10.7546], [46.5513, 16.5105]]
  - id: 1237
    speed_mps: 254.5
    altitude_m: 9623
    altitude_offset_m: 47
    start_time_s: 717.6
    waypoints: [[48.5369, 15.7488], [44.0610, 12.0295]]
  - id: 1238
    speed_mps: 225.0
    altitude_m: 7682
    altitude_offset_m: -144
    start_time_s: -650.1
    waypoints: [[46.4922, 9.6592], [44.0202, 11.9224]]
  - id: 1239
    speed_mps: 213.6
    altitude_m: 8558
    altitude_offset_m: -42
    start_time_s: 942.9
    waypoints: [[47.1124, 15.1755], [45.6195, 11.2666]]
  - id: 1240
    speed_mps: 258.2
    altitude_m: 9375
    altitude_offset_m: 133
    start_time_s: 786.9
    waypoints: [[45.4088, 11.0886], [45.5519, 3.8933]]
  - id: 1241
    speed_mps: 236.3
    altitude_m: 11689
    altitude_offset_m: -73
    start_time_s: 1117.7
    waypoints: [[43.8347, 14.4202], [44.9550, 13.8004], [45.3994, 12.2120], [44.5057, 11.0704], [45.3268, 9.8256]]
  - id: 1242
    speed_mps: 250.3
    altitude_m: 6039
    altitude_offset_m: -56
    start_time_s: 1128.0
    waypoints: [[48.1208, 9.4375], [44.6276, 13.2419]]
  - id: 1243
    speed_mps: 229.0
    altitude_m: 7302
    altitude_offset_m: -141
    start_time_s: -787.3
    waypoints: [[45.8769, 4.5783], [47.2213, 11.1709]]
  - id: 1244
    speed_mps: 236.8
    altitude_m: 8613
    altitude_offset_m: 112
    start_time_s: 693.2
    waypoints: [[45.2624, 15.5462], [47.9316, 10.2562]]
  - id: 1245
    speed_mps: 241.8
    altitude_m: 9575
    altitude_offset_m: -2
    start_time_s: -283.8
    waypoints: [[46.5920, 8.5252], [46.2263, 10.0791], [45.2302, 10.8499], [45.1840, 12.4555], [44.0609, 12.6560]]
  - id: 1246
    speed_mps: 225.1
    altitude_m: 7391
    altitude_offset_m: -75
    start_time_s: -180.0
    waypoints: [[48.0048, 6.4010], [43.1721, 8.5062]]
  - id: 1247
    speed_mps: 252.8
    altitude_m: 11799
    altitude_offset_m: 18
    start_time_s: -517.3
    waypoints: [[43.5821, 7.5450], [46.9119, 9.6911]]
  - id: 1248
    speed_mps: 209.2
    altitude_m: 8780
    altitude_offset_m: -70
    start_time_s: 292.3
    waypoints: [[45.1342, 16.0871], [47.1081, 10.2157]]
  - id: 1249
    speed_mps: 230.8
    altitude_m: 11633
    altitude_offset_m: 116
    start_time_s: 770.4
    waypoints: [[46.8169, 4.2580], [46.5333, 11.4316]]
  - id: 1250
    speed_mps: 256.1
    altitude_m: 11602
    altitude_offset_m: -22
    start_time_s: 1497.7
    waypoints: [[47.4240, 4.0819], [44.8898, 11.4220]]
  - id: 1251
    speed_mps: 230.1
    altitude_m: 7534
    altitude_offset_m: -130
    start_time_s: 591.2
    waypoints: [[42.8932, 12.3175], [47.2486, 12.6890]]
  - id: 1252
    speed_mps: 226.8
    altitude_m: 11460
    altitude_offset_m: -85
    start_time_s: 628.5
    waypoints: [[48.7745, 13.5325], [45.2159, 14.0295]]
  - id: 1253
    speed_mps: 248.2
    altitude_m: 9939
    altitude_offset_m: -134
    start_time_s: -317.8
    waypoints: [[44.8298, 10.1822], [45.6196, 11.0799], [46.6303, 11.1446], [47.3858, 12.1315], [47.5587, 13.6063]]
  - id: 1254
    speed_mps: 200.4
    altitude_m: 11986
    altitude_offset_m: 79
    start_time_s: -528.9
    waypoints: [[44.5344, 9.1353], [46.0884, 6.0044]]
  - id: 1255
    speed_mps: 241.1
    altitude_m: 9855
    altitude_offset_m: -119
    start_time_s: 1315.3
    waypoints: [[42.9734, 11.7659], [47.1110, 9.1546]]
  - id: 1256
    speed_mps: 229.2
    altitude_m: 6507
    altitude_offset_m: -5
    start_time_s: 1192.6
    waypoints: [[44.6873, 9.4132], [48.3897, 5.3282]]
  - id: 1257
    speed_mps: 228.6
    altitude_m: 7441
    altitude_offset_m: 28
    start_time_s: 307.2
    waypoints: [[45.0085, 11.3061], [47.5453, 7.8130]]
  - id: 1258
    speed_mps: 230.6
    altitude_m: 10818
    altitude_offset_m: -122
    start_time_s: 305.3
    waypoints: [[47.3895, 12.2638], [43.1003, 10.2764]]
  - id: 1259
    speed_mps: 230.0
    altitude_m: 10060
    altitude_offset_m: 42
    start_time_s: -658.4
    waypoints: [[49.3481, 6.9690], [44.5994, 10.2248]]
  - id: 1260
    speed_mps: 219.0
    altitude_m: 10316
    altitude_offset_m: 38
    start_time_s: 925.7
    waypoints: [[47.3789, 6.3691], [45.7044, 9.7939]]
  - id: 1261
    speed_mps: 217.9
    altitude_m: 8158
    altitude_offset_m: 130
    start_time_s: 1087.6
    waypoints: [[48.5677, 13.4144], [43.8557, 11.7482]]
  - id: 1262
    speed_mps: 204.7
    altitude_m: 6775
    altitude_offset_m: 131
    start_time_s: -147.3
    waypoints: [[43.9323, 13.9688], [46.6496, 11.9004]]
  - id: 1263
    speed_mps: 224.9
    altitude_m: 7344
    altitude_offset_m: 144
    start_time_s: -886.0
    waypoints: [[47.0999, 14.2586], [42.9478, 11.4579]]
  - id: 1264
    speed_mps: 258.2
    altitude_m: 8082
    altitude_offset_m: 8
    start_time_s: -86.4
    waypoints: [[47.8351, 11.7073], [44.7793, 9.7299]]
  - id: 1265
    speed_mps: 250.2
    altitude_m: 11837
    altitude_offset_m: -4
    start_time_s: 384.1
    waypoints: [[43.4019, 13.2631], [46.8350, 12.3660]]
  - id: 1266
    speed_mps: 208.8
    altitude_m: 7818
    altitude_offset_m: -21
    start_time_s: -675.5
    waypoints: [[47.9187, 11.8781], [44.4059, 11.7592]]
  - id: 1267
    speed_mps: 209.5
    altitude_m: 7538
    altitude_offset_m: -110
    start_time_s: -822.9
    waypoints: [[48.0825, 12.6333], [44.8785, 9.9774]]
  - id: 1268
    speed_mps: 205.5
    altitude_m: 8043
    altitude_offset_m: 29
    start_time_s: -814.2
    waypoints: [[47.5000, 12.5808], [45.3619, 10.2431]]
  - id: 1269
    speed_mps: 257.8
    altitude_m: 11247
    altitude_offset_m: 150
    start_time_s: 96.4
    waypoints: [[48.3394, 9.5691], [43.8456, 7.1492]]
  - id: 1270
    speed_mps: 231.4
    altitude_m: 9962
    altitude_offset_m: 1
    start_time_s: -91.1
    waypoints: [[44.4781, 14.4552], [47.3735, 10.0514]]
  - id: 1271
    speed_mps: 208.1
    altitude_m: 9995
    altitude_offset_m: 106
    start_time_s: -809.0
    waypoints: [[47.9433, 13.9540], [44.3141, 12.7023]]
  - id: 1272
    speed_mps: 214.6
    altitude_m: 11389
    altitude_offset_m: -71
    start_time_s: 543.6
    waypoints: [[45.5337, 9.7067], [46.2993, 8.8157], [47.2836, 8.8726], [47.6094, 10.2472]]
  - id: 1273
    speed_mps: 211.7
    altitude_m: 10445
    altitude_offset_m: -37
    start_time_s: 21.9
    waypoints: [[45.0029, 10.6041], [47.7032, 7.5996]]
  - id: 1274
    speed_mps: 252.5
    altitude_m: 10443
    altitude_offset_m: -23
    start_time_s: -87.4
    waypoints: [[45.0177, 7.2383], [45.1864, 8.9074], [46.3717, 8.7550], [47.3805, 9.6789], [48.2686, 8.4988]]
  - id: 1275
    speed_mps: 235.4
    altitude_m: 7756
    altitude_offset_m: 141
    start_time_s: 321.6
    waypoints: [[47.6429, 13.5308], [45.3842, 9.0957]]
  - id: 1276
    speed_mps: 220.6
    altitude_m: 11075
    altitude_offset_m: -39
    start_time_s: 131.5
    waypoints: [[44.9067, 10.3164], [45.7665, 9.7890], [46.2870, 10.9101], [47.1970, 10.5882]]
  - id: 1277
    speed_mps: 251.8
    altitude_m: 7240
    altitude_offset_m: 78
    start_time_s: 331.4
    waypoints: [[47.9366, 6.4714], [45.2074, 10.4309]]
  - id: 1278
    speed_mps: 218.4
    altitude_m: 11838
    altitude_offset_m: -106
    start_time_s: 569.9
    waypoints: [[47.7769, 15.3709], [44.5792, 10.2428]]
  - id: 1279
    speed_mps: 200.9
    altitude_m: 10534
    altitude_offset_m: 77
    start_time_s: 145.3
    waypoints: [[47.9171, 12.5861], [46.0293, 10.0061]]
  - id: 1280
    speed_mps: 211.0
    altitude_m: 7340
    altitude_offset_m: -8
    start_time_s: -494.1
    waypoints: [[45.9422, 14.5589], [44.4267, 10.0292]]
  - id: 1281
    speed_mps: 211.9
    altitude_m: 8692
    altitude_offset_m: 147
    start_time_s: -447.3
    waypoints: [[44.3062, 8.7851], [47.5680, 6.9696]]
  - id: 1282
    speed_mps: 257.0
    altitude_m: 10565
    altitude_offset_m: -145
    start_time_s: -419.9
    waypoints: [[44.1307, 13.7296], [48.0181, 8.7124]]
  - id: 1283
    speed_mps: 234.3
    altitude_m: 9378
    altitude_offset_m: -72
    start_time_s: 484.2
    waypoints: [[48.5693, 11.7666], [44.1106, 13.2739]]
  - id: 1284
    speed_mps: 203.7
    altitude_m: 11587
    altitude_offset_m: 116
    start_time_s: 1368.2
    waypoints: [[47.1408, 15.4672], [46.6117, 14.6315], [47.1760, 13.8465], [47.9502, 13.9701], [48.1511, 15.0954]]
  - id: 1285
    speed_mps: 221.5
    altitude_m: 8089
    altitude_offset_m: -18
    start_time_s: 569.7
    waypoints: [[45.3209, 4.4620], [47.4575, 11.2381]]
  - id: 1286
    speed_mps: 228.2
    altitude_m: 8453
    altitude_offset_m: -66
    start_time_s: -214.4
    waypoints: [[47.3683, 8.4291], [44.3335, 7.1452]]
  - id: 1287
    speed_mps: 216.5
    altitude_m: 8746
    altitude_offset_m: 111
    start_time_s: -285.7
    waypoints: [[46.3451, 9.4681], [45.7059, 14.1140]]
  - id: 1288
    speed_mps: 255.3
    altitude_m: 8039
    altitude_offset_m: -22
    start_time_s: 241.3
    waypoints: [[44.6955, 8.2006], [44.9601, 9.4410], [44.1373, 10.0143], [43.3624, 9.3312], [43.6589, 8.1323], [44.5575, 7.8667]]
  - id: 1289
    speed_mps: 243.6
    altitude_m: 10994
    altitude_offset_m: 114
    start_time_s: 367.9
    waypoints: [[44.8898, 15.4005], [44.9305, 13.8526], [45.7488, 12.8134], [45.1163, 11.5363], [45.1001, 9.9822]]
  - id: 1290
    speed_mps: 208.1
    altitude_m: 9210
    altitude_offset_m: 14
    start_time_s: -841.1
    waypoints: [[44.4130, 7.1858], [48.0803, 9.1181]]
  - id: 1291
    speed_mps: 256.1
    altitude_m: 10589
    altitude_offset_m: -132
    start_time_s: 1470.8
    waypoints: [[45.8765, 14.3833], [46.5567, 12.6740], [47.7702, 11.7568], [48.4887, 13.4945]]
  - id: 1292
    speed_mps: 253.2
    altitude_m: 8118
    altitude_offset_m: -120
    start_time_s: 183.0
    waypoints: [[45.1801, 13.6720], [47.1693, 8.5203]]
  - id: 1293
    speed_mps: 215.7
    altitude_m: 9460
    altitude_offset_m: 110
    start_time_s: 711.3
    waypoints: [[44.1792, 4.9693], [46.0470, 11.2315]]
  - id: 1294
    speed_mps: 244.3
    altitude_m: 10300
    altitude_offset_m: 124
    start_time_s: 764.4
    waypoints: [[42.9152, 12.8396], [47.2376, 10.0399]]
  - id: 1295
    speed_mps: 206.6
    altitude_m: 7485
    altitude_offset_m: -99
    start_time_s: -473.0
    waypoints: [[46.8699, 11.1749], [46.5298, 4.4262]]
  - id: 1296
    speed_mps: 241.6
    altitude_m: 9144
    altitude_offset_m: 148
    start_time_s: 668.6
    waypoints: [[47.8023, 8.3995], [47.2351, 9.4982], [47.5068, 10.8177], [46.8771, 11.8328], [47.2155, 13.1103], [48.0625, 12.5261]]
  - id: 1297
    speed_mps: 211.7
    altitude_m: 11193
    altitude_offset_m: 102
    start_time_s: -164.1
    waypoints: [[46.6355, 10.1982], [44.1391, 5.2126]]
  - id: 1298
    speed_mps: 227.8
    altitude_m: 8720
    altitude_offset_m: 10
    start_time_s: 910.3
    waypoints: [[47.7994, 10.7460], [46.9635, 11.5844], [47.4852, 12.8588], [46.6479, 13.6894], [47.2927, 14.8296], [48.1426, 14.0173]]
  - id: 1299
    speed_mps: 210.8
    altitude_m: 11377
    altitude_offset_m: 82
    start_time_s: 116.6
    waypoints: [[45.9500, 12.1401], [47.7918, 7.7423]]
  - id: 1300
    speed_mps: 215.2
    altitude_m: 9547
    altitude_offset_m: 9
    start_time_s: 1085.9
    waypoints: [[46.2647, 8.6509], [47.2640, 14.8634]]
