#!/usr/bin/env python3
"""Summarises a run of tools/bench/service-at-scale.sh (its --work folder).

    python3 tools/bench/service_compare.py --work DIR [--from-s S]

Prints: the plots the gateway published against those the service counted
(received, rejected by reason, sequence gaps and missing); the feed's wall
time against the capture's span at the rate; the service's memory (peak and
at the end, with the whole window) and CPU; the re-solve times seen on
/metrics (radbias_last_solve_duration_seconds at each sample where
radbias_estimates_computed_total moved, by quarter of the feed); every
published radbias/biases sample checked (finite, within the service's
plausibility limits, sigmas positive where there is a solution); and the
service's last estimate of each radar against offline ml (difference over
the offline sigma, sigma ratio) and against the truth (error over sigma).
Standard library only.
"""

import argparse
import json
import math
import os
import re
import statistics

COMPONENTS = [("range_offset_m", "std_range_offset_m", 10000.0),
              ("range_gain", "std_range_gain", 0.02),
              ("azimuth_offset_rad", "std_azimuth_offset_rad", 0.1)]


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def metrics(text):
    values = {}
    for line in text.splitlines():
        if line and not line.startswith("#"):
            name, _, value = line.rpartition(" ")
            values[name] = float(value)
    return values


def quantiles(values):
    values = sorted(values)
    if not values:
        return "none"
    q = lambda p: values[min(len(values) - 1, int(p * len(values)))]
    return "n %d, median %.3f s, p90 %.3f s, max %.3f s" % (
        len(values), statistics.median(values), q(0.9), values[-1])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    w = lambda name: os.path.join(args.work, name)

    # The feed.
    gateway = read(w("gateway.log"))
    published = int(re.findall(r"published (\d+) plots", gateway)[-1])
    final = metrics(read(w("metrics-final.txt")))
    received = final["radbias_service_plots_received_total"]
    rejected = {k: v for k, v in final.items()
                if k.startswith("radbias_service_plots_rejected_total") and v}
    gaps = sum(v for k, v in final.items() if k.startswith("radbias_sequence_gaps_total"))
    missing = sum(v for k, v in final.items() if k.startswith("radbias_plots_missing_total"))
    print("plots: gateway published %d, service received %d, rejected %s, sequence gaps %d, "
          "missing %d" % (published, received, rejected or "none", gaps, missing))
    feed_line = re.search(r"^.*plots in .*$", gateway, re.M)
    print(feed_line.group(0) if feed_line else "gateway stopped before the end of its capture")
    print(read(w("gateway-wall.txt")).strip())
    solves_rejected = {k: v for k, v in final.items()
                       if k.startswith("radbias_solves_rejected_total") and v}
    print("solves: %d computed, rejected %s" % (final["radbias_estimates_computed_total"],
                                                solves_rejected or "none"))

    # Memory, CPU, solves over time.
    rows = []
    with open(w("samples.tsv"), encoding="ascii") as f:
        header = f.readline().rstrip("\n").split("\t")
        for line in f:
            cells = line.rstrip("\n").split("\t")
            rows.append({h: (float(c) if c else None) for h, c in zip(header, cells)})
    fed = [r for r in rows if r["radbias_service_plots_received_total"]]
    first = fed[0]
    # The end of the feed: the first sample with every plot received and
    # none queued (the service has processed the last plot).
    end = next((r for r in fed if r["radbias_service_plots_received_total"] == received and
                r["radbias_queue_depth"] == 0), fed[-1])
    span = end["wall_s"] - first["wall_s"]
    feed_s = float(read(w("gateway-wall.txt")).split()[-1])
    print("the last plot processed %.1f s after the first was seen, the feed took %.1f s: "
          "%.1f s behind at the end (to the sampling interval and the loop's batches, "
          "between which /metrics is renewed)" % (span, feed_s, span - feed_s))
    print("service memory: peak (VmHWM) %.1f MiB; VmRSS %s" % (
        rows[-1]["hwm_mib"], ", ".join(
            "%.1f MiB at %d %% of the feed" % (
                min(fed, key=lambda r: abs(r["radbias_service_plots_received_total"] -
                                           p * received))["rss_mib"], 100 * p)
            for p in (0.25, 0.5, 0.75, 1.0))))
    print("service memory at the end (whole window): %s" %
          read(w("service-memory-final.txt")).replace("\n", " ").strip())
    cpu = (end["user_s"] + end["sys_s"]) - (first["user_s"] + first["sys_s"])
    print("service CPU from the first plot to the last processed: %.1f s over %.1f s of wall (%.0f %% of a core); "
          "in all: %s" % (cpu, span, 100 * cpu / span, read(w("service-cpu-final.txt")).strip()))
    loads = [r["load1"] for r in rows]
    print("load average (1 min) during the run: min %.2f, median %.2f, max %.2f" % (
        min(loads), statistics.median(loads), max(loads)))
    print("queue depth: max %d" % max(r["radbias_queue_depth"] or 0 for r in rows))
    # radbias_last_solve_duration_seconds is the service loop's batch in which
    # the last solve ran: one solve's time only where the count moved by
    # exactly one since the sample before (a service that fell behind runs
    # many solves in one batch; those samples are counted apart).
    solves = []
    crowded = 0
    previous = None
    for r in rows:
        count = r["radbias_estimates_computed_total"]
        if count is not None and previous is not None and count != previous:
            if count == previous + 1:
                solves.append((r, r["radbias_last_solve_duration_seconds"]))
            else:
                crowded += 1
        previous = count
    print("samples where more than one solve had run since the sample before: %d" % crowded)
    for quarter in range(4):
        lo, hi = quarter * received / 4, (quarter + 1) * received / 4
        seen = [d for r, d in solves
                if lo <= r["radbias_service_plots_received_total"] < hi or
                (quarter == 3 and r["radbias_service_plots_received_total"] >= hi)]
        print("re-solve times (wall), quarter %d of the feed: %s" % (quarter + 1, quantiles(seen)))
    # CPU per solve: the service's CPU (every thread: DDS, ingest, solves)
    # over a stretch of the feed divided by the solves in it, an upper bound
    # on a solve's CPU that the machine's load inflates far less than wall.
    for quarter in range(4):
        lo = min(fed, key=lambda r: abs(r["radbias_service_plots_received_total"] -
                                        quarter * received / 4))
        hi = min(fed, key=lambda r: abs(r["radbias_service_plots_received_total"] -
                                        (quarter + 1) * received / 4))
        n = hi["radbias_estimates_computed_total"] - lo["radbias_estimates_computed_total"]
        used = hi["user_s"] + hi["sys_s"] - lo["user_s"] - lo["sys_s"]
        if n > 0:
            print("quarter %d of the feed: %d solves, service CPU %.1f s over %.1f s of wall, "
                  "%.3f s of CPU per solve, window %d-%d observations" % (
                      quarter + 1, n, used, hi["wall_s"] - lo["wall_s"], used / n,
                      lo["radbias_observations_held"], hi["radbias_observations_held"]))
    print("re-solve time of the last solve (on everything held): %.3f s" %
          final["radbias_last_solve_duration_seconds"])

    # Every published sample.
    samples = [json.loads(line) for line in open(w("biases.jsonl"), encoding="utf-8")]
    statuses = {}
    bad = []
    for s in samples:
        statuses[s["status"]] = statuses.get(s["status"], 0) + 1
        for value_key, std_key, limit in COMPONENTS:
            value, std = s[value_key], s[std_key]
            if value is None or not math.isfinite(value) or abs(value) > limit:
                bad.append((s["radar_id"], value_key, value))
            if s["status"] == "VALID" and not (std is not None and std > 0 and math.isfinite(std)):
                bad.append((s["radar_id"], std_key, std))
    print("published radbias/biases samples: %d (%s); out of bounds or without sigma: %s" % (
        len(samples), ", ".join("%s %d" % kv for kv in sorted(statuses.items())),
        bad[:5] or "none"))

    # The last estimates against offline and the truth.
    last = {}
    for s in samples:
        last[s["radar_id"]] = s
    offline = {r["id"]: r for r in json.load(open(w("offline.json"), encoding="utf-8"))["radars"]}
    truth = {r["id"]: r for r in json.load(open(w("truth.json"), encoding="utf-8"))["radars"]}
    diffs, ratios, service_z, offline_z = [], [], [], []
    worst = (0.0, None)
    for radar, s in sorted(last.items()):
        o, t = offline[radar], truth[radar]
        for value_key, std_key, _ in COMPONENTS:
            d = (s[value_key] - o[value_key]) / o[std_key]
            diffs.append(d)
            if abs(d) > abs(worst[0]):
                worst = (d, "radar %d %s" % (radar, value_key))
            ratios.append(s[std_key] / o[std_key])
            service_z.append((s[value_key] - t[value_key]) / s[std_key])
            offline_z.append((o[value_key] - t[value_key]) / o[std_key])
    rms = lambda xs: math.sqrt(sum(x * x for x in xs) / len(xs))
    print("last estimates of %d radars (%s), %d biases:" % (
        len(last), ", ".join(sorted({s["status"] for s in last.values()})), len(diffs)))
    print("  service - offline, in offline sigmas: rms %.3f, largest %.3f (%s)" % (
        rms(diffs), worst[0], worst[1]))
    print("  service sigma / offline sigma: %.4f to %.4f (median %.4f)" % (
        min(ratios), max(ratios), statistics.median(ratios)))
    print("  error over sigma against the truth: service rms %.3f (largest %.2f), offline rms "
          "%.3f (largest %.2f)" % (rms(service_z), max(map(abs, service_z)), rms(offline_z),
                                   max(map(abs, offline_z))))
    print(read(w("offline.log")).strip().splitlines()[-1])
    for name in ("load-before.txt", "load-after.txt"):
        print(name.split(".")[0] + ":", read(w(name)).strip())


if __name__ == "__main__":
    main()
