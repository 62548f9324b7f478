#!/usr/bin/python3
"""The table of tools/soak/soak.sh: for each sample of the service's RSS, the
newest estimate received by then (hours simulated = its newest observation's
time; the replay keeps the scenario's seconds as nanoseconds since 1970) and
the true drifting bias at that time.

usage: report.py SCENARIO.yaml ECHO.jsonl RSS.txt
"""
import json
import sys

import yaml


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        scenario = yaml.safe_load(f)
    radars = {r["id"]: r for r in scenario["radars"]}
    estimates = []  # (wall s, line)
    status = []
    with open(sys.argv[2]) as f:
        for raw in f:
            wall, _, text = raw.partition(" ")
            line = json.loads(text)
            (estimates if line["topic"] == "radbias/biases" else status).append((float(wall), line))
    samples = []
    with open(sys.argv[3]) as f:
        for raw in f:
            wall, rss = raw.split()
            samples.append((float(wall), int(rss)))

    def truth(radar_id, key, hours):
        r = radars[radar_id]
        return r["bias"].get(key, 0.0) + r.get("drift_per_hour", {}).get(key, 0.0) * hours

    print("| wall s | hours simulated | RSS MiB | held | r1 drb m (true) | r1 da mrad (true) "
          "| r2 drb m (true) | r2 da mrad (true) | status |")
    print("|---|---|---|---|---|---|---|---|---|")
    start = samples[0][0]
    rss_at = {}
    for wall, rss in samples:
        latest = {}
        for w, line in estimates:
            if w > wall:
                break
            if line["time_ns"] > 0:
                latest[line["radar_id"]] = line
        held = ""
        for w, line in status:
            if w > wall:
                break
            held = line["observations_held"]
        if not latest:
            print(f"| {wall - start:.0f} | - | {rss / 1024:.1f} | {held} | | | | | no estimate |")
            continue
        hours = max(l["time_ns"] for l in latest.values()) / 3.6e12
        rss_at[hours] = rss
        cells = []
        states = []
        for radar_id in (1, 2):
            l = latest.get(radar_id)
            if l is None or l["range_offset_m"] is None:
                cells += ["", ""]
                continue
            h = l["time_ns"] / 3.6e12
            cells.append(f"{l['range_offset_m']:.1f} +- {l['std_range_offset_m'] or float('inf'):.1f} "
                         f"({truth(radar_id, 'range_offset_m', h):.1f})")
            cells.append(f"{1e3 * l['azimuth_offset_rad']:.3f} +- "
                         f"{1e3 * (l['std_azimuth_offset_rad'] or float('inf')):.3f} "
                         f"({1e3 * truth(radar_id, 'azimuth_offset_rad', h):.3f})")
            states.append(l["status"])
        print(f"| {wall - start:.0f} | {hours:.2f} | {rss / 1024:.1f} | {held} | " + " | ".join(cells)
              + f" | {'/'.join(states)} |")
    if status:
        last = status[-1][1]
        print(f"\nlast status: plots {last['plots_received']}, rejected {last['plots_rejected']}, "
              f"observations formed {last['observations_formed']}, held {last['observations_held']}, "
              f"estimates {last['estimates_computed']}")


if __name__ == "__main__":
    main()
