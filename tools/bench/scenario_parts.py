#!/usr/bin/env python3
"""Cuts a long scenario into consecutive parts that radbias simulate accepts.

    python3 tools/bench/scenario_parts.py --scenario tools/bench/national-60-1h-2d.yaml \
        --part-s 1200 --out-dir /tmp/parts

The scenario reader refuses a scenario that could make more than 2e7 plots
(scenarios/README.md, its bound counts every radar over every flight), which
an hour of 60 radars and 1312 flights exceeds (4.2e7) although it makes
about 2.7 million. Part k is the same radars and flights over
[k part_s, (k + 1) part_s): its duration part_s, every start_time_s less
k part_s, every scan_phase_s moved by k part_s modulo its scan period (so
that the beams point where they would in the whole run) and the seed
seed + k (independent noise in each part). Simulated with
`--time-origin k*part_s` and concatenated in order, the parts are the whole
run's plots, except that their noise draws differ from one simulation of
the whole. Writes part-0.yaml, part-1.yaml, ... and prints their names.
Needs python3-yaml.
"""

import argparse
import math
import os

import yaml


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenario", required=True)
    parser.add_argument("--part-s", type=float, required=True)
    parser.add_argument("--out-dir", required=True)
    args = parser.parse_args()
    with open(args.scenario, encoding="utf-8") as f:
        scenario = yaml.safe_load(f)
    duration = float(scenario["duration_s"])
    parts = int(math.ceil(duration / args.part_s - 1e-9))
    os.makedirs(args.out_dir, exist_ok=True)
    for k in range(parts):
        shift = k * args.part_s
        part = dict(scenario)
        part["name"] = "%s-part-%d" % (scenario["name"], k)
        part["duration_s"] = min(args.part_s, duration - shift)
        part["seed"] = int(scenario.get("seed", 1)) + k
        part["radars"] = []
        for radar in scenario["radars"]:
            radar = dict(radar)
            period = float(radar["scan_period_s"])
            phase = round((float(radar["scan_phase_s"]) - shift) % period, 9)
            radar["scan_phase_s"] = 0.0 if phase >= period else phase
            part["radars"].append(radar)
        part["targets"] = []
        for target in scenario["targets"]:
            target = dict(target)
            target["start_time_s"] = float(target.get("start_time_s", 0.0)) - shift
            part["targets"].append(target)
        path = os.path.join(args.out_dir, "part-%d.yaml" % k)
        with open(path, "w", encoding="ascii") as out:
            out.write("# Part %d of %s over [%g, %g) s, by tools/bench/scenario_parts.py\n"
                      % (k, args.scenario, shift, shift + part["duration_s"]))
            yaml.safe_dump(part, out, sort_keys=False, default_flow_style=None, width=1000)
        print(path)


if __name__ == "__main__":
    main()
