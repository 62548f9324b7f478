#!/usr/bin/env python3
"""Writes a national-network scenario: radars on a jittered grid, many flights.

    python3 scenarios/make-national.py --columns 6 --rows 4 --flights 300 \
        --out scenarios/national-24.yaml
    python3 scenarios/make-national.py --columns 8 --rows 6 --flights 600 \
        --out scenarios/national-48.yaml
    python3 scenarios/make-national.py --columns 10 --rows 6 --flights 750 \
        --out scenarios/national-60.yaml
    python3 scenarios/make-national.py --columns 10 --rows 6 --flights 1312 \
        --duration-s 3600 --2d --name national-60-1h-2d \
        --out tools/bench/national-60-1h-2d.yaml

The grid's sites are --spacing-km apart (east-west and north-south), each
moved by up to --jitter-km in both directions, so that neighbours are
130-170 km apart with the defaults. Every radar is 3D with its own noise,
scan period, phase and biases; the flights start over the whole run (some
already flying at 0) and cross the grid's interior, most in a straight line,
a fifth with two to four turns. Everything is drawn from one fixed seed: the
same arguments give the same file, byte for byte. Standard library only.

With --2d every radar is 2D instead (no elevation measured, its plots placed
by their target's Mode C, as CAT048 carries them) and every flight has its
own Mode C offset, drawn after everything else from a second generator: the
sites, their noise, scans and biases and the flights are those of the same
arguments without --2d.
"""

import argparse
import math
import random
import sys

EARTH_RADIUS_KM = 6371.0  # spherical placement of waypoints is all a scenario needs


def destination(lat_deg, lon_deg, bearing_deg, distance_km):
    """The point distance_km from (lat, lon) along bearing_deg on the sphere."""
    lat = math.radians(lat_deg)
    lon = math.radians(lon_deg)
    bearing = math.radians(bearing_deg)
    d = distance_km / EARTH_RADIUS_KM
    lat2 = math.asin(math.sin(lat) * math.cos(d) + math.cos(lat) * math.sin(d) * math.cos(bearing))
    lon2 = lon + math.atan2(math.sin(bearing) * math.sin(d) * math.cos(lat),
                            math.cos(d) - math.sin(lat) * math.sin(lat2))
    return math.degrees(lat2), math.degrees(lon2)


def offset(lat0_deg, lon0_deg, east_km, north_km):
    """A point east_km, north_km from (lat0, lon0) on a local flat grid."""
    lat = lat0_deg + math.degrees(north_km / EARTH_RADIUS_KM)
    lon = lon0_deg + math.degrees(east_km / (EARTH_RADIUS_KM * math.cos(math.radians(lat0_deg))))
    return lat, lon


def make_radars(rng, args):
    radars = []
    for row in range(args.rows):
        for column in range(args.columns):
            east = column * args.spacing_km + rng.uniform(-args.jitter_km, args.jitter_km)
            north = row * args.spacing_km + rng.uniform(-args.jitter_km, args.jitter_km)
            lat, lon = offset(args.lat_deg, args.lon_deg, east, north)
            period = rng.choice([4.0, 4.8, 5.0, 6.0, 8.0, 10.0, 12.0])
            radars.append({
                "id": len(radars) + 1,
                "name": "r%d-c%d" % (row + 1, column + 1),
                "lat_deg": lat,
                "lon_deg": lon,
                "height_m": rng.uniform(50.0, 900.0),
                "sigma_range_m": rng.uniform(70.0, 130.0),
                "sigma_elevation_rad": rng.uniform(0.003, 0.0087),
                "sigma_azimuth_rad": rng.uniform(0.0015, 0.0087),
                "scan_period_s": period,
                "scan_phase_s": rng.uniform(0.0, period),
                "range_offset_m": rng.choice([-1, 1]) * rng.uniform(100.0, 600.0),
                "range_gain": rng.choice([-1, 1]) * rng.uniform(1e-4, 1e-3),
                "azimuth_offset_rad": rng.choice([-1, 1]) * rng.uniform(0.001, 0.006),
            })
    return radars


def make_flights(rng, args):
    """Flights over the interior of the grid: a centre inside the sites' box
    (less a margin), a heading, and a length for a flight of 1400-2600 s."""
    width_km = (args.columns - 1) * args.spacing_km
    height_km = (args.rows - 1) * args.spacing_km
    margin_km = 0.25 * min(width_km, height_km)
    flights = []
    for k in range(args.flights):
        speed = rng.uniform(200.0, 260.0)
        start = rng.uniform(-900.0, args.duration_s - 300.0)
        flight_s = rng.uniform(1400.0, 2600.0)
        length_km = speed * flight_s / 1000.0
        east = rng.uniform(margin_km, width_km - margin_km)
        north = rng.uniform(margin_km, height_km - margin_km)
        centre = offset(args.lat_deg, args.lon_deg, east, north)
        heading = rng.uniform(0.0, 360.0)
        manoeuvring = rng.random() < args.manoeuvring
        if not manoeuvring:
            first = destination(centre[0], centre[1], heading + 180.0, length_km / 2.0)
            last = destination(centre[0], centre[1], heading, length_km / 2.0)
            waypoints = [first, last]
        else:
            # Two to four turns of 30-100 degrees each, either way, on legs
            # of equal length: at least 40 km, more than the two turns at
            # its ends take of a leg (R tan(dpsi / 2) <= 17.7 km each at
            # 260 m/s and the default bank of 25 degrees).
            turns = rng.randint(2, 4)
            leg_km = length_km / (turns + 1)
            point = destination(centre[0], centre[1], heading + 180.0, length_km / 2.0)
            waypoints = [point]
            bearing = heading
            for leg in range(turns + 1):
                point = destination(point[0], point[1], bearing, leg_km)
                waypoints.append(point)
                bearing += rng.choice([-1, 1]) * rng.uniform(30.0, 100.0)
        flights.append({
            "id": 1001 + k,
            "speed_mps": speed,
            "altitude_m": rng.uniform(6000.0, 12000.0),
            "start_time_s": start,
            "waypoints": waypoints,
            "manoeuvring": manoeuvring,
        })
    return flights


def write(out, args, radars, flights, command):
    turning = sum(1 for f in flights if f["manoeuvring"])
    w = out.write
    w("# A national network: %d radars on a %d x %d grid of sites about %.0f km apart\n"
      % (len(radars), args.columns, args.rows, args.spacing_km))
    w("# (each moved by up to %.0f km), %d flights over %.0f s at 6-12 km and\n"
      % (args.jitter_km, len(flights), args.duration_s))
    w("# 200-260 m/s, %d of them with 2-4 turns. Generated, not edited by hand:\n" % turning)
    w("#   %s\n" % command)
    if args.two_d:
        w("# Every radar 2D (no elevation: plots at their target's Mode C height, 25 m\n")
        w("# noise); every flight's Mode C -150..150 m off its true height.\n")
    w("name: %s\n" % args.name)
    w("duration_s: %g\n" % args.duration_s)
    w("seed: %d\n" % args.seed)
    w("radars:\n")
    for r in radars:
        w("  - id: %d\n" % r["id"])
        w("    name: %s\n" % r["name"])
        w("    lat_deg: %.5f\n" % r["lat_deg"])
        w("    lon_deg: %.5f\n" % r["lon_deg"])
        w("    height_m: %.1f\n" % r["height_m"])
        w("    sigma_range_m: %.1f\n" % r["sigma_range_m"])
        if args.two_d:
            w("    sigma_altitude_m: 25.0\n")
        else:
            w("    sigma_elevation_rad: %.5f\n" % r["sigma_elevation_rad"])
        w("    sigma_azimuth_rad: %.5f\n" % r["sigma_azimuth_rad"])
        w("    scan_period_s: %g\n" % r["scan_period_s"])
        w("    scan_phase_s: %.3f\n" % r["scan_phase_s"])
        w("    max_range_m: 250000\n")
        w("    min_elevation_deg: 0.0\n")
        w("    bias: {range_offset_m: %.1f, range_gain: %.6f, azimuth_offset_rad: %.5f}\n"
          % (r["range_offset_m"], r["range_gain"], r["azimuth_offset_rad"]))
    w("targets:\n")
    for f in flights:
        w("  - id: %d\n" % f["id"])
        w("    speed_mps: %.1f\n" % f["speed_mps"])
        w("    altitude_m: %.0f\n" % f["altitude_m"])
        if args.two_d:
            w("    altitude_offset_m: %.0f\n" % f["altitude_offset_m"])
        w("    start_time_s: %.1f\n" % f["start_time_s"])
        w("    waypoints: [%s]\n"
          % ", ".join("[%.4f, %.4f]" % (lat, lon) for lat, lon in f["waypoints"]))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--columns", type=int, default=6, help="sites east-west")
    parser.add_argument("--rows", type=int, default=4, help="sites north-south")
    parser.add_argument("--flights", type=int, default=300)
    parser.add_argument("--duration-s", type=float, default=1800.0)
    parser.add_argument("--spacing-km", type=float, default=150.0)
    parser.add_argument("--jitter-km", type=float, default=10.0)
    parser.add_argument("--manoeuvring", type=float, default=0.2,
                        help="fraction of the flights that turn")
    parser.add_argument("--lat-deg", type=float, default=44.0, help="the south-west site, before jitter")
    parser.add_argument("--lon-deg", type=float, default=6.0)
    parser.add_argument("--seed", type=int, default=24, help="of the generator and of the scenario")
    parser.add_argument("--name", default=None, help="default: national-<radars>")
    parser.add_argument("--2d", dest="two_d", action="store_true",
                        help="2D radars (Mode C heights) and a Mode C offset per flight")
    parser.add_argument("--out", required=True, help="scenario YAML to write")
    args = parser.parse_args()
    if args.name is None:
        args.name = "national-%d" % (args.columns * args.rows)
    rng = random.Random(args.seed)
    radars = make_radars(rng, args)
    flights = make_flights(rng, args)
    if args.two_d:
        offsets = random.Random(args.seed + 1)
        for f in flights:
            f["altitude_offset_m"] = offsets.uniform(-150.0, 150.0)
    command = "python3 scenarios/make-national.py " + " ".join(sys.argv[1:])
    with open(args.out, "w", encoding="ascii") as out:
        write(out, args, radars, flights, command)


if __name__ == "__main__":
    main()
