#!/usr/bin/python3
"""The figure of docs/results.md's "Clocks and ADS-B": per configuration, the
error of the mean of each bias in standard errors of the mean (the same
montecarlo JSONs as write_results.py --clocks, in its order)."""

import argparse
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = ["clocks ignored, no ADS-B", "time offsets, no ADS-B", "clocks ignored, ADS-B",
          "time offsets and ADS-B"]
NAMES = [("range_offset_m", "drb"), ("range_gain", "drg"), ("azimuth_offset_rad", "da"),
         ("time_offset_s", "dt")]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--clocks", nargs=4, required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    runs = []
    for path in args.clocks:
        try:
            with open(path, encoding="utf-8") as f:
                runs.append(json.load(f))
        except (OSError, ValueError) as error:
            sys.exit("clocks_figure.py: %s: %s" % (path, error))
    radar_ids = [r["id"] for r in runs[0]["truth"]["radars"]]
    columns = [(radar, key, "%s%d" % (label, radar)) for radar in radar_ids for key, label in NAMES]
    figure, axes = plt.subplots(figsize=(11, 4.8))
    width = 0.8 / len(runs)
    for k, (label, mc) in enumerate(zip(LABELS, runs)):
        result = mc["results"][0]
        n = result["runs_ok"]
        values = []
        for radar, key, _ in columns:
            stats = next((p for p in result["parameters"]
                          if p["radar_id"] == radar and p["name"] == key), None)
            if stats is None:
                values.append(float("nan"))
            else:
                values.append((stats["mean"] - stats["truth"]) / (stats["std"] / math.sqrt(n)))
        axes.bar([c + (k - 1.5) * width for c in range(len(columns))], values, width, label=label)
    axes.axhspan(-3, 3, color="0.9", zorder=0, label="within 3 standard errors")
    axes.set_yscale("symlog", linthresh=3)
    axes.set_xticks(range(len(columns)))
    axes.set_xticklabels([c[2] for c in columns])
    axes.set_ylabel("error of the mean / standard error")
    axes.set_title("%s, ml, %d runs each" % (runs[0]["scenario"], runs[0]["runs"]))
    axes.legend(fontsize=8, ncol=5, loc="upper center", bbox_to_anchor=(0.5, -0.08))
    figure.tight_layout()
    figure.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
