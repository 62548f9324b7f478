#!/usr/bin/python3
"""Figures of the results document (docs/results.md), from the outputs of the
radbias commands. Debian's python3-matplotlib, python3-numpy, python3-yaml.

  make_figures.py map --scenario S.yaml [--plots P.csv] --out map.png
  make_figures.py trace --trace T.json [--truth truth.json] [--no-deg] --out PREFIX
      -> PREFIX-biases.png (estimates against n, +-1 sigma) and PREFIX-deg.png
  make_figures.py histograms --montecarlo M.json --set all|pruned --out H.png

Display units follow the paper: drb in m, drg in %, da in mrad; the JSON
inputs are SI. Nothing here computes a result: it draws what the commands
wrote.
"""

import argparse
import csv
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

# (JSON key, label, display unit, factor from SI to the display unit)
PARAMETERS = [
    ("range_offset_m", "drb", "m", 1.0),
    ("range_gain", "drg", "%", 100.0),
    ("azimuth_offset_rad", "da", "mrad", 1000.0),
]
METHOD_COLOURS = {"wls": "tab:blue", "iterated": "tab:orange", "ml": "tab:green"}
# PNG metadata without the matplotlib version, so that a figure changes only
# when what it shows changes.
PNG_METADATA = {"Software": None}

EARTH_RADIUS_M = 6371008.8


def fail(message):
    sys.stderr.write("make_figures.py: " + message + "\n")
    sys.exit(1)


def load_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as error:
        fail("%s: %s" % (path, error))


def load_yaml(path):
    try:
        with open(path, encoding="utf-8") as f:
            return yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as error:
        fail("%s: %s" % (path, error))


def save(figure, path):
    figure.savefig(path, dpi=110, metadata=PNG_METADATA)
    plt.close(figure)


# --------------------------------------------------------------------------
# Map: sites, waypoints and the simulated plots, on a local flat projection
# (east and north in km from the mean of the sites; at 250 km the flat earth
# is off by under 1 %, which a map does not show).
# --------------------------------------------------------------------------


class LocalProjection:
    def __init__(self, latitude_deg, longitude_deg):
        self.latitude0 = math.radians(latitude_deg)
        self.longitude0 = math.radians(longitude_deg)

    def km(self, latitude_deg, longitude_deg):
        east = (math.radians(longitude_deg) - self.longitude0) * math.cos(self.latitude0)
        north = math.radians(latitude_deg) - self.latitude0
        return east * EARTH_RADIUS_M / 1000.0, north * EARTH_RADIUS_M / 1000.0


def read_plots(path):
    """Rows of a plots CSV (interfaces.md section 2) as a dict of arrays."""
    columns = {"radar_id": [], "target_id": [], "range_m": [], "elevation_rad": [],
               "azimuth_rad": []}
    try:
        with open(path, newline="", encoding="utf-8") as f:
            for row in csv.DictReader(f):
                for key in columns:
                    columns[key].append(float(row[key]))
    except (OSError, KeyError, ValueError) as error:
        fail("%s: %s" % (path, error))
    return {key: np.array(values) for key, values in columns.items()}


def command_map(args):
    scenario = load_yaml(args.scenario)
    radars = scenario["radars"]
    projection = LocalProjection(np.mean([r["lat_deg"] for r in radars]),
                                 np.mean([r["lon_deg"] for r in radars]))
    figure, axes = plt.subplots(figsize=(7.5, 6.5))
    if args.plots:
        plots = read_plots(args.plots)
        for radar in radars:
            mine = plots["radar_id"] == radar["id"]
            site_east, site_north = projection.km(radar["lat_deg"], radar["lon_deg"])
            horizontal_km = plots["range_m"][mine] * np.cos(plots["elevation_rad"][mine]) / 1000.0
            east = site_east + horizontal_km * np.sin(plots["azimuth_rad"][mine])
            north = site_north + horizontal_km * np.cos(plots["azimuth_rad"][mine])
            axes.scatter(east, north, s=1.5, alpha=0.35,
                         label="plots of radar %d" % radar["id"])
    for target in scenario["targets"]:
        points = [projection.km(lat, lon) for lat, lon in target["waypoints"]]
        xs, ys = zip(*points)
        axes.plot(xs, ys, "k--", linewidth=0.8)
        axes.plot(xs, ys, "k.", markersize=5)
        axes.annotate("%d" % target["id"], points[0], textcoords="offset points",
                      xytext=(4, 4), fontsize=8)
        axes.annotate("", xy=points[-1], xytext=points[-2],
                      arrowprops={"arrowstyle": "->", "linewidth": 0.8})
    for radar in radars:
        east, north = projection.km(radar["lat_deg"], radar["lon_deg"])
        axes.plot(east, north, "r^", markersize=10)
        axes.annotate("radar %d" % radar["id"], (east, north), textcoords="offset points",
                      xytext=(6, -12), color="r")
    axes.set_aspect("equal")
    axes.set_xlabel("east (km)")
    axes.set_ylabel("north (km)")
    axes.set_title("%s: sites, waypoints (dashed; turns cut the corners)%s"
                   % (scenario["name"], ", plots" if args.plots else ""), fontsize=10)
    axes.grid(True, linewidth=0.3)
    if args.plots:
        axes.legend(loc="best", fontsize=8, markerscale=5)
    # A figure of the map's own shape, so that an equal-aspect map of a long
    # thin area is not lost in white space.
    x_low, x_high = axes.get_xlim()
    y_low, y_high = axes.get_ylim()
    figure.set_size_inches(8.0, min(9.0, max(3.5, 7.0 * (y_high - y_low) / (x_high - x_low) + 1.3)))
    figure.tight_layout()
    save(figure, args.out)


# --------------------------------------------------------------------------
# Trace: estimates against the number of observations, and Deg(n).
# --------------------------------------------------------------------------


def truth_by_radar(path):
    if not path:
        return {}
    return {r["id"]: r for r in load_json(path)["radars"]}


def command_trace(args):
    trace = load_json(args.trace)
    truth = truth_by_radar(args.truth)
    ids = trace["radar_ids"]
    points = trace["points"]
    figure, grid = plt.subplots(len(PARAMETERS), len(ids), figsize=(4.2 * len(ids), 8.0),
                                sharex=True, squeeze=False)
    for set_name, colour in (("all", "tab:blue"), ("pruned", "tab:red")):
        usable = [p for p in points if p[set_name]["ok"]]
        # n: the observations the prefix holds (pruning then keeps a subset).
        n = np.array([p[set_name]["observations_total"] for p in usable])
        for column, radar_id in enumerate(ids):
            for row, (key, label, unit, factor) in enumerate(PARAMETERS):
                estimates = [next(r for r in p[set_name]["radars"] if r["id"] == radar_id)
                             for p in usable]
                value = factor * np.array([e[key] for e in estimates])
                sigma = factor * np.array([e["std_" + key] for e in estimates])
                axes = grid[row][column]
                axes.plot(n, value, color=colour, linewidth=1.0,
                          label="%s observations" % set_name)
                axes.fill_between(n, value - sigma, value + sigma, color=colour, alpha=0.18,
                                  linewidth=0)
                if radar_id in truth:
                    axes.axhline(factor * truth[radar_id][key], color="k", linestyle="--",
                                 linewidth=0.8)
                axes.set_ylabel("%s%d (%s)" % (label, radar_id, unit))
                axes.grid(True, linewidth=0.3)
    # The first estimates are far off, and so are the pruned ones of short
    # prefixes: the axes show the last two thirds of the all-data curve and
    # its band, and the truth; what lies outside is clipped.
    for column, radar_id in enumerate(ids):
        for row, (key, _, _, factor) in enumerate(PARAMETERS):
            usable = [p["all"] for p in points if p["all"]["ok"]]
            tail = usable[len(usable) // 3:]
            if not tail:
                continue
            estimates = [next(r for r in p["radars"] if r["id"] == radar_id) for p in tail]
            value = factor * np.array([e[key] for e in estimates])
            sigma = factor * np.array([e["std_" + key] for e in estimates])
            low, high = np.min(value - sigma), np.max(value + sigma)
            if radar_id in truth:
                low = min(low, factor * truth[radar_id][key])
                high = max(high, factor * truth[radar_id][key])
            pad = 0.3 * (high - low) + 1e-12
            grid[row][column].set_ylim(low - pad, high + pad)
    for column in range(len(ids)):
        grid[-1][column].set_xlabel("observations n")
    grid[0][0].legend(loc="upper right", fontsize=8)
    figure.suptitle("%s: estimates and +-1 reported sigma against n (truth dashed)"
                    % trace["method"], fontsize=10)
    figure.tight_layout()
    save(figure, args.out + "-biases.png")
    if args.no_deg:
        return

    figure, axes = plt.subplots(figsize=(7.0, 4.2))
    curve = trace["deg_curve"]
    axes.semilogy(curve["observations"], curve["deg"], color="tab:blue", linewidth=1.0,
                  label="all observations")
    pruned = [(p["all"]["observations_total"], p["pruned"]["deg"]) for p in points
              if p["all"]["ok"] and p["pruned"]["ok"]]
    if pruned:
        xs, ys = zip(*pruned)
        axes.semilogy(xs, ys, "o-", color="tab:red", markersize=3, linewidth=1.0,
                      label="after the greedy pruning")
    axes.set_xlabel("observations n")
    axes.set_ylabel("Deg(n) (%s)" % trace["deg_kind"])
    axes.grid(True, which="both", linewidth=0.3)
    axes.legend(loc="best", fontsize=8)
    axes.set_title("Deg(n) = 1/cond(A(n)) with and without pruning", fontsize=10)
    figure.tight_layout()
    save(figure, args.out + "-deg.png")


# --------------------------------------------------------------------------
# Monte-Carlo histograms against the truth and the Cramer-Rao bound.
# --------------------------------------------------------------------------


def command_histograms(args):
    mc = load_json(args.montecarlo)
    results = [r for r in mc["results"] if r["set"] == args.set]
    if not results:
        fail("%s: no results of the set '%s'" % (args.montecarlo, args.set))
    truth = {r["id"]: r for r in mc["truth"]["radars"]}
    bound = {r["id"]: r for r in mc["crlb"]["radars"]} if mc["crlb"]["ok"] else {}
    ids = [r["id"] for r in mc["truth"]["radars"]]
    figure, grid = plt.subplots(len(ids), len(PARAMETERS),
                                figsize=(4.0 * len(PARAMETERS), 2.9 * len(ids)), squeeze=False)
    for row, radar_id in enumerate(ids):
        for column, (key, label, unit, factor) in enumerate(PARAMETERS):
            axes = grid[row][column]
            centre = factor * truth[radar_id][key]
            crlb = factor * bound[radar_id]["std_" + key] if bound else float("nan")
            samples = {}
            for result in results:
                per_radar = next(r for r in result["per_run"]["radars"] if r["id"] == radar_id)
                values = np.array([v for v in per_radar[key] if v is not None], dtype=float)
                samples[result["method"]] = factor * values
            # Common bins over the bulk of every method's values (0.5-99.5 %),
            # widened to +-4 CRLB around the truth.
            pooled = np.concatenate([v for v in samples.values() if v.size]) \
                if any(v.size for v in samples.values()) else np.array([centre])
            low, high = np.percentile(pooled, [0.5, 99.5])
            if math.isfinite(crlb):
                low, high = min(low, centre - 4 * crlb), max(high, centre + 4 * crlb)
            bins = np.linspace(low, high, 41)
            for method, values in samples.items():
                if values.size:
                    axes.hist(values, bins=bins, density=True, histtype="step", linewidth=1.2,
                              color=METHOD_COLOURS.get(method), label=method)
            if math.isfinite(crlb) and crlb > 0:
                x = np.linspace(low, high, 300)
                axes.plot(x, np.exp(-0.5 * ((x - centre) / crlb) ** 2) / (crlb * math.sqrt(2 * math.pi)),
                          "k:", linewidth=1.0, label="N(truth, CRLB)")
            axes.axvline(centre, color="k", linestyle="--", linewidth=0.8)
            axes.set_xlabel("%s%d (%s)" % (label, radar_id, unit))
            axes.set_yticks([])
    grid[0][0].legend(loc="upper left", fontsize=7)
    figure.suptitle("%s, %d runs, %s observations: estimates (truth dashed, bound dotted)"
                    % (mc["scenario"], mc["runs"], args.set), fontsize=10)
    figure.tight_layout()
    save(figure, args.out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    p = commands.add_parser("map", help="sites, waypoints and plots of a scenario")
    p.add_argument("--scenario", required=True)
    p.add_argument("--plots", help="plots CSV of a simulated run (optional)")
    p.add_argument("--out", required=True)
    p.set_defaults(run=command_map)
    p = commands.add_parser("trace", help="estimates and Deg against n (radbias trace JSON)")
    p.add_argument("--trace", required=True)
    p.add_argument("--truth", help="truth.json of the simulated run (optional)")
    p.add_argument("--out", required=True, help="prefix of the two PNG files")
    p.add_argument("--no-deg", action="store_true",
                   help="only the estimates (Deg(n) is the same for every method)")
    p.set_defaults(run=command_trace)
    p = commands.add_parser("histograms", help="Monte-Carlo histograms (radbias montecarlo JSON)")
    p.add_argument("--montecarlo", required=True)
    p.add_argument("--set", choices=["all", "pruned"], default="all")
    p.add_argument("--out", required=True)
    p.set_defaults(run=command_histograms)
    args = parser.parse_args()
    args.run(args)


if __name__ == "__main__":
    main()
