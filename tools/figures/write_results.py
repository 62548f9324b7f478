#!/usr/bin/python3
"""Writes docs/results.md from tools/figures/results-template.md and the JSON
of `radbias montecarlo` (make_results.sh runs it). Every number on the page
comes from those files, except the paper's published Table 1 (method.md
section 6), which is copied here to stand beside ours.
"""

import argparse
import json
import math
import os
import sys

# (JSON key, label, display unit, factor from SI, decimals of a mean)
PARAMETERS = [
    ("range_offset_m", "drb", "m", 1.0, 1),
    ("range_gain", "drg", "%", 100.0, 4),
    ("azimuth_offset_rad", "da", "mrad", 1000.0, 3),
]
# "online": the service's estimator (radbias montecarlo --methods online).
METHODS = ["wls", "iterated", "ml", "online"]

# The paper's Table 1 (method.md section 6): per path and set, per radar
# (drb m, drg %, da mrad) as "mean / std" exactly as published.
PAPER = {
    ("1", "all"): ["989 / 18", "0.52 / 0.014", "5.1 / 0.78", "1004 / 18", "0.42 / 0.016",
                   "10 / 0.84"],
    ("1", "pruned"): ["995 / 25", "0.51 / 0.03", "8.4 / 1.0", "995 / 22", "0.42 / 0.022",
                      "13.7 / 0.9"],
    ("2", "all"): ["942 / 57", "0.65 / 0.14", "5.5 / 0.9", "964 / 48", "0.55 / 0.14",
                   "10.3 / 0.996"],
    ("2", "pruned"): ["989 / 42", "0.52 / 0.079", "8.5 / 1.0", "993 / 30", "0.429 / 0.069",
                      "13.5 / 1.067"],
}


def fail(message):
    sys.stderr.write("write_results.py: " + message + "\n")
    sys.exit(1)


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as error:
        fail("%s: %s" % (path, error))


def finite(value):
    return value is not None and isinstance(value, (int, float)) and math.isfinite(value)


def fixed(value, decimals):
    return "%.*f" % (decimals, value) if finite(value) else "n/a"


def ratio(value):
    return "%.2f" % value if finite(value) else "n/a"


def general(value):
    return "%.3g" % value if finite(value) else "n/a"


def columns(mc):
    """The parameters of a run in table order: (radar id, PARAMETERS entry)."""
    return [(r["id"], p) for r in mc["truth"]["radars"] for p in PARAMETERS]


def header(mc, first="method, set"):
    cells = ["%s%d (%s)" % (p[1], radar_id, p[2]) for radar_id, p in columns(mc)]
    return "| %s | %s |\n|---|%s\n" % (first, " | ".join(cells), "---|" * len(cells))


def parameter_stats(result, radar_id, key):
    return next(p for p in result["parameters"] if p["radar_id"] == radar_id and p["name"] == key)


def mean_std_cell(stats, parameter):
    _, _, _, factor, decimals = parameter
    return "%s / %s" % (fixed(factor * stats["mean"], decimals) if finite(stats["mean"]) else "n/a",
                        fixed(factor * stats["std"], decimals + 1)
                        if finite(stats["std"]) else "n/a")


def result_of(mc, method, set_name):
    return next((r for r in mc["results"] if r["method"] == method and r["set"] == set_name), None)


def row_label(method, set_name, deg_kind):
    return "%s, %s" % (method, "all data" if set_name == "all" else
                       "pruned, Deg %s" % deg_kind)


def table1(path, runs_by_deg):
    """The paper's rows beside ours for every method, all data and pruned."""
    main = runs_by_deg[0]
    out = header(main, "path %s" % path if path else "method, set")
    truth = {r["id"]: r for r in main["truth"]["radars"]}
    out += "| truth | %s |\n" % " | ".join(
        fixed(p[3] * truth[radar_id][p[0]], p[4]) for radar_id, p in columns(main))
    for set_name in ("all", "pruned"):
        if path:
            out += "| **paper, %s** | %s |\n" % (
                "all data" if set_name == "all" else "pruned", " | ".join(PAPER[(path, set_name)]))
        sources = [main] if set_name == "all" else runs_by_deg
        for mc in sources:
            for method in METHODS:
                result = result_of(mc, method, set_name)
                if result is None:
                    continue
                cells = [mean_std_cell(parameter_stats(result, radar_id, p[0]), p)
                         for radar_id, p in columns(mc)]
                out += "| %s | %s |\n" % (row_label(method, set_name, mc["deg_kind"]),
                                          " | ".join(cells))
    bound = {r["id"]: r for r in main["crlb"]["radars"]}
    if main["crlb"]["ok"]:
        out += "| CRLB std | %s |\n" % " | ".join(
            fixed(p[3] * bound[radar_id]["std_" + p[0]], p[4] + 1) for radar_id, p in columns(main))
    else:
        out += "\nThe Cramer-Rao bound failed: %s\n" % main["crlb"]["error"]
    return out


def every_result(runs_by_deg):
    """(label, result, mc) of all data (first run) and every pruned set."""
    rows = []
    for set_name in ("all", "pruned"):
        for mc in runs_by_deg[:1] if set_name == "all" else runs_by_deg:
            for method in METHODS:
                result = result_of(mc, method, set_name)
                if result is not None:
                    rows.append((row_label(method, set_name, mc["deg_kind"]), result, mc))
    return rows


def statistic_table(runs_by_deg, title, cell):
    main = runs_by_deg[0]
    out = "%s\n\n%s" % (title, header(main))
    for label, result, mc in every_result(runs_by_deg):
        cells = [cell(parameter_stats(result, radar_id, p[0]), p, result)
                 for radar_id, p in columns(mc)]
        out += "| %s | %s |\n" % (label, " | ".join(cells))
    return out


def bias_in_standard_errors(stats, parameter, result):
    """(mean - truth) over the standard error of the mean: beyond about 3 the
    estimator is biased, whatever its spread."""
    del parameter
    n = result["runs_ok"]
    if n < 2 or not finite(stats["std"]) or stats["std"] == 0:
        return "n/a"
    return "%+.1f" % ((stats["mean"] - stats["truth"]) / (stats["std"] / math.sqrt(n)))


def bias_in_reported_std(stats, parameter, result):
    del parameter, result
    if not finite(stats["reported_std_mean"]) or stats["reported_std_mean"] == 0:
        return "n/a"
    return "%+.2f" % ((stats["mean"] - stats["truth"]) / stats["reported_std_mean"])


def extra_statistics(runs_by_deg):
    parts = [
        statistic_table(runs_by_deg, "RMSE against the truth (m, %, mrad):",
                        lambda s, p, r: fixed(p[3] * s["rmse"], p[4] + 1)),
        statistic_table(runs_by_deg,
                        "Honesty of the reported standard deviation: its mean over the runs "
                        "divided by the actual spread (1 is honest, below 1 optimistic):",
                        lambda s, p, r: ratio(s["reported_over_spread"])),
        statistic_table(runs_by_deg,
                        "Efficiency: the spread divided by the Cramer-Rao bound (1 is the best "
                        "any unbiased estimator can do):",
                        lambda s, p, r: ratio(s["spread_over_crlb"])),
        statistic_table(runs_by_deg,
                        "Bias: (mean - truth) in standard errors of the mean (std / sqrt(runs)); "
                        "beyond about 3 the bias is real:",
                        bias_in_standard_errors),
    ]
    return "\n".join(parts)


def run_table(runs_by_deg):
    out = ("| method, set | runs ok | failed | not converged | Deg mean [min, max] | "
           "observations used (of) | covariance | estimate time (s, one core) |\n"
           "|---|---|---|---|---|---|---|---|\n")
    for label, result, mc in every_result(runs_by_deg):
        del mc
        kinds = ", ".join("%s %d" % (k, c) for k, c in sorted(result["covariance_kinds"].items()))
        out += "| %s | %d | %d | %d | %s [%s, %s] | %s (%s) | %s | %.1f |\n" % (
            label, result["runs_ok"], result["failures"], result["not_converged"],
            general(result["deg"]["mean"]), general(result["deg"]["min"]),
            general(result["deg"]["max"]), fixed(result["observations_used_mean"], 0),
            fixed(result["observations_total_mean"], 0), kinds or "n/a",
            result["estimate_seconds_total"])
    errors = []
    for label, result, _ in every_result(runs_by_deg):
        for error in result["errors"]:
            errors.append("* %s: %d runs failed: %s" % (label, error["count"], error["message"]))
    if errors:
        out += "\nFailed runs are counted above and left out of the statistics:\n\n"
        out += "\n".join(errors) + "\n"
    return out


def figures(prefix, turning=False):
    lines = ["![Monte-Carlo histograms, all data](figures/%s-histograms-all.png)" % prefix,
             "![Monte-Carlo histograms, pruned](figures/%s-histograms-pruned.png)" % prefix]
    if not turning:
        lines += [
            "",
            "One run (seed 1): the estimates and their reported +-1 sigma band against the "
            "number of observations n, on growing time prefixes of the plots, all data and "
            "pruned, for wls and ml; and Deg(n) with and without pruning:",
            "",
            "![estimates against n, wls](figures/%s-trace-wls-biases.png)" % prefix,
            "![estimates against n, ml](figures/%s-trace-ml-biases.png)" % prefix,
            "![Deg(n)](figures/%s-trace-wls-deg.png)" % prefix,
        ]
    return "\n".join(lines)


def path_section(path, prefix, runs_by_deg):
    main = runs_by_deg[0]
    intro = ("%d runs (seeds %d..%d) of `%s`. The paper's rows are its published Table 1 "
             "(method.md section 6).\n" % (main["runs"], main["seed0"],
                                            main["seed0"] + main["runs"] - 1,
                                            main["scenario_file"]))
    return "\n".join([intro, table1(path, runs_by_deg), extra_statistics(runs_by_deg),
                      run_table(runs_by_deg), figures(prefix)])


def turning_section(mc):
    intro = ("%d runs (seeds %d..%d) of `%s`: three radars, targets that turn by 70-125 "
             "degrees at the waypoints (fewer runs than the paper paths: each run has six "
             "targets and three radar pairs). Whether turns bias the estimate: the bias rows "
             "below, in standard errors of the mean and in reported standard deviations.\n"
             % (mc["runs"], mc["seed0"], mc["seed0"] + mc["runs"] - 1, mc["scenario_file"]))
    bias_reported = statistic_table(
        [mc], "Bias in reported standard deviations, (mean - truth) / mean reported std "
              "(within +-1: smaller than the spread the estimate reports):",
        bias_in_reported_std)
    return "\n".join([intro, table1(None, [mc]), extra_statistics([mc]), bias_reported,
                      run_table([mc]),
                      "![sites and paths](figures/map-three-radar-turning.png)",
                      figures("turning", turning=True)])


def online_section(runs):
    """The service's estimator beside offline ml on each scenario."""
    parts = []
    for mc in runs:
        parts.append("### %s\n\n%d runs (seeds %d..%d) of `%s`, `--methods online,ml "
                     "--no-prune`.\n" % (mc["scenario"], mc["runs"], mc["seed0"],
                                         mc["seed0"] + mc["runs"] - 1, mc["scenario_file"]))
        parts.append(table1(None, [mc]))
        parts.append(statistic_table(
            [mc], "Bias: (mean - truth) in standard errors of the mean (std / sqrt(runs)):",
            bias_in_standard_errors))
        parts.append(statistic_table(
            [mc], "Bias in reported standard deviations, (mean - truth) / mean reported std:",
            bias_in_reported_std))
        parts.append(statistic_table(
            [mc], "Efficiency: the spread divided by the Cramer-Rao bound:",
            lambda s, p, r: ratio(s["spread_over_crlb"])))
        parts.append(statistic_table(
            [mc], "Honesty: the mean reported standard deviation divided by the spread:",
            lambda s, p, r: ratio(s["reported_over_spread"])))
        parts.append(run_table([mc]))
    return "\n".join(parts)


def national_section(mc):
    """One run of a national network: per method, how far each bias is from
    the truth in its own reported sigma, and how the sigmas compare with the
    bound."""
    truth = {r["id"]: r for r in mc["truth"]["radars"]}
    bound = {r["id"]: r for r in mc["crlb"]["radars"]} if mc["crlb"]["ok"] else {}
    out = ("One run (seed %d) of `%s`: %d radars, %d plots. Per method, the errors of its "
           "%d biases over their reported standard deviations (honest: an rms near 1, "
           "the largest near 3), and the reported standard deviations over the Cramer-Rao "
           "bound (1 is the best possible).\n\n" % (
               mc["seed0"], mc["scenario_file"], len(mc["truth"]["radars"]),
               mc["plots_per_run"][0], 3 * len(mc["truth"]["radars"])))
    out += ("| method | rms of error / reported std | largest abs(error) / reported std | "
            "reported std / CRLB, mean [max] | estimate time (s, one core) |\n"
            "|---|---|---|---|---|\n")
    for result in mc["results"]:
        if result["runs_ok"] != 1:
            out += "| %s | failed | | | |\n" % result["method"]
            continue
        radars = {r["id"]: r for r in result["per_run"]["radars"]}
        z, over_bound = [], []
        for radar_id, p in columns(mc):
            run = radars[radar_id]
            value, std = run[p[0]][0], run["std_" + p[0]][0]
            z.append((value - truth[radar_id][p[0]]) / std)
            if bound:
                over_bound.append(std / bound[radar_id]["std_" + p[0]])
        rms = math.sqrt(sum(v * v for v in z) / len(z))
        out += "| %s | %.2f | %.2f | %s | %.1f |\n" % (
            result["method"], rms, max(abs(v) for v in z),
            "%.2f [%.2f]" % (sum(over_bound) / len(over_bound), max(over_bound))
            if over_bound else "n/a", result["estimate_seconds_total"])
    return out


def observability_table(path_runs):
    out = ("| path | plots per run | observations | Deg mean (%s) | Deg mean (%s) | %s |\n"
           % (path_runs[0][1][0]["deg_kind"],
              path_runs[0][1][1]["deg_kind"] if len(path_runs[0][1]) > 1 else "-",
              " | ".join("CRLB %s%d (%s)" % (p[1], radar_id, p[2])
                         for radar_id, p in columns(path_runs[0][1][0]))))
    out += "|---|---|---|---|---|%s\n" % ("---|" * len(columns(path_runs[0][1][0])))
    for path, runs in path_runs:
        main = runs[0]
        wls = result_of(main, "wls", "all") or main["results"][0]
        second = (result_of(runs[1], "wls", "all") or runs[1]["results"][0]) \
            if len(runs) > 1 else None
        plots = main["plots_per_run"]
        bound = {r["id"]: r for r in main["crlb"]["radars"]}
        cells = [fixed(p[3] * bound[radar_id]["std_" + p[0]], p[4] + 1) if main["crlb"]["ok"]
                 else "n/a" for radar_id, p in columns(main)]
        out += "| %s | %.0f | %s | %s | %s | %s |\n" % (
            path, sum(plots) / len(plots), fixed(wls["observations_total_mean"], 0),
            general(wls["deg"]["mean"]), general(second["deg"]["mean"]) if second else "-",
            " | ".join(cells))
    return out


# The configurations of "Clocks and ADS-B", in their order on the page:
# (label, time offsets estimated, ADS-B used).
CLOCK_RUNS = [
    ("clocks ignored, no ADS-B", False, False),
    ("time offsets, no ADS-B", True, False),
    ("clocks ignored, ADS-B", False, True),
    ("time offsets and ADS-B", True, True),
]
TIME_OFFSET = ("time_offset_s", "dt", "ms", 1000.0, 1)


def clocks_section(runs):
    """What time offsets and ADS-B change: ml on three-radar-adsb.yaml in
    the four combinations, each parameter's error of the mean and spread
    against the truth and the bound."""
    if len(runs) != len(CLOCK_RUNS):
        fail("--clocks: expected %d montecarlo JSONs (%s)" %
             (len(CLOCK_RUNS), "; ".join(label for label, _, _ in CLOCK_RUNS)))
    radar_ids = [r["id"] for r in runs[0]["truth"]["radars"]]
    names = [p for p in PARAMETERS] + [TIME_OFFSET]
    head = "| configuration | time reference |" + "".join(
        " %s%d %s |" % (label, radar, unit) for radar in radar_ids
        for key, label, unit, _, _ in names) + "\n"
    rule = "|---|---|" + "---|" * (len(radar_ids) * len(names)) + "\n"
    bias_rows, spread_rows, honesty_rows = "", "", ""
    for (label, timed, adsb), mc in zip(CLOCK_RUNS, runs):
        if bool(mc.get("time_offsets")) != timed or bool(mc.get("adsb")) != adsb:
            fail("--clocks: %s is not '%s'" % (mc["scenario_file"], label))
        result = mc["results"][0]
        reference = mc.get("time_reference") or "(none)"
        bias_cells, spread_cells, honesty_cells = "", "", ""
        for radar in radar_ids:
            for parameter in names:
                stats = next((q for q in result["parameters"]
                              if q["radar_id"] == radar and q["name"] == parameter[0]), None)
                if stats is None:
                    bias_cells += " |"
                    spread_cells += " |"
                    honesty_cells += " |"
                    continue
                factor, decimals = parameter[3], parameter[4]
                error = (stats["mean"] - stats["truth"]) * factor
                se = stats["std"] * factor / math.sqrt(result["runs_ok"])
                bias_cells += " %s (%.1f) |" % (fixed(error, decimals + 1), error / se)
                spread_cells += " %s / %s |" % (fixed(stats["std"] * factor, decimals + 1),
                                                fixed(stats["crlb_std"] * factor, decimals + 1))
                honesty_cells += " %s |" % ratio(stats["reported_over_spread"])
        bias_rows += "| %s | %s |%s\n" % (label, reference, bias_cells)
        spread_rows += "| %s | %s |%s\n" % (label, reference, spread_cells)
        honesty_rows += "| %s | %s |%s\n" % (label, reference, honesty_cells)
    runs_ok = runs[0]["results"][0]["runs_ok"]
    return (
        "ml on `%s` (three radars whose clocks are off: radar 1 0.3 s late, radar 3 0.2 s "
        "early, radar 2 drifting 0.01 s an hour; ADS-B on four of the six aircraft and a "
        "2.5 km fault on a fifth), %d runs of each combination of estimating the time offsets "
        "and using the ADS-B. The truth of the time offsets is absolute against ADS-B and "
        "relative to the mean of the three radars without it.\n\n"
        "Error of the mean over the runs (display units; in brackets, in standard errors of "
        "the mean):\n\n%s%s%s\n"
        "Spread over the runs / Cramer-Rao bound of the same configuration (display units):\n\n"
        "%s%s%s\n"
        "Mean reported standard deviation / spread:\n\n%s%s%s\n"
        "![Errors of the mean, in standard errors, of each configuration]"
        "(figures/clocks-adsb.png)\n"
        % (runs[0]["scenario_file"], runs_ok, head, rule, bias_rows, head, rule, spread_rows,
           head, rule, honesty_rows))


def run_summary(all_runs):
    lines = []
    for mc in all_runs:
        methods = []
        for result in mc["results"]:
            if result["method"] not in methods:
                methods.append(result["method"])
        extra = "" if methods == ["wls", "iterated", "ml"] else " --methods " + ",".join(methods)
        if all(result["set"] == "all" for result in mc["results"]) and not (
                mc.get("time_offsets") or mc.get("adsb")):
            extra += " --no-prune"
        if mc.get("time_offsets"):
            extra += " --time-offset"
        if mc.get("no_adsb"):
            extra += " --no-adsb"
        lines.append("* `radbias montecarlo --scenario %s --runs %d --deg %s%s`: %d thread%s, "
                     "%.0f s" % (mc["scenario_file"], mc["runs"], mc["deg_kind"], extra,
                                 mc["threads"], "" if mc["threads"] == 1 else "s",
                                 mc["wall_time_s"]))
    return "Monte-Carlo runs behind this page (wall time on this machine):\n\n" + "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--template", required=True)
    parser.add_argument("--discussion", required=True,
                        help="kept as the Discussion section if the file exists")
    parser.add_argument("--path1", nargs="+", required=True,
                        help="montecarlo JSON of path 1: raw Deg first, then scaled")
    parser.add_argument("--path2", nargs="+", required=True)
    parser.add_argument("--turning", required=True)
    parser.add_argument("--online", nargs="+", required=True,
                        help="montecarlo JSONs of --methods online,ml, one per scenario")
    parser.add_argument("--national", required=True,
                        help="montecarlo JSON of one run of a national network")
    parser.add_argument("--clocks", nargs="+", required=True,
                        help="montecarlo JSONs of three-radar-adsb with ml: clocks ignored "
                             "and no ADS-B, time offsets without ADS-B, ADS-B with the clocks "
                             "ignored, time offsets and ADS-B")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()

    path1 = [load(p) for p in args.path1]
    path2 = [load(p) for p in args.path2]
    turning = load(args.turning)
    online = [load(p) for p in args.online]
    national = load(args.national)
    clocks = [load(p) for p in args.clocks]
    try:
        with open(args.template, encoding="utf-8") as f:
            page = f.read()
    except OSError as error:
        fail("%s: %s" % (args.template, error))
    if os.path.exists(args.discussion):
        with open(args.discussion, encoding="utf-8") as f:
            discussion = f.read().strip()
    else:
        discussion = ("*(Not written yet: the discussion is kept from "
                      "`docs/results-discussion.md` when that file exists.)*")
    fills = {
        "{{RUN_SUMMARY}}": run_summary(path1 + path2 + [turning] + online + [national] + clocks),
        "{{OBSERVABILITY_TABLE}}": observability_table([("1", path1), ("2", path2)]),
        "{{PATH1}}": path_section("1", "path1", path1),
        "{{PATH2}}": path_section("2", "path2", path2),
        "{{TURNING}}": turning_section(turning),
        "{{ONLINE}}": online_section(online),
        "{{NATIONAL}}": national_section(national),
        "{{CLOCKS}}": clocks_section(clocks),
        "{{DISCUSSION}}": discussion,
    }
    for placeholder, text in fills.items():
        if placeholder not in page:
            fail("%s: no %s" % (args.template, placeholder))
        page = page.replace(placeholder, text.rstrip("\n"))
    with open(args.out, "w", encoding="utf-8") as f:
        f.write(page.rstrip("\n") + "\n")


if __name__ == "__main__":
    main()
