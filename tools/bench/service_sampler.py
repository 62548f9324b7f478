#!/usr/bin/env python3
"""Samples a running radbias-service: its memory and CPU from /proc, the
machine's load average, and its counters from /metrics, every --interval-s.

    python3 tools/bench/service_sampler.py --pid PID --port 18126 --out samples.tsv

One tab-separated line per sample (header first): wall seconds since the
start, VmRSS and VmHWM (MiB), the process's user and system CPU seconds, the
1-minute load average, then the /metrics values of METRICS (empty before the
service has any). Runs until the process exits or SIGTERM. Standard library
only.
"""

import argparse
import os
import signal
import sys
import time
import urllib.request

METRICS = [
    "radbias_service_plots_received_total",
    "radbias_queue_depth",
    "radbias_observations_held",
    "radbias_estimates_computed_total",
    "radbias_last_solve_duration_seconds",
    "radbias_feed_silent",
]


def proc_status(pid):
    values = {}
    with open("/proc/%d/status" % pid, encoding="ascii") as f:
        for line in f:
            key, _, rest = line.partition(":")
            if key in ("VmRSS", "VmHWM"):
                values[key] = int(rest.split()[0]) / 1024.0
    return values


def proc_cpu(pid):
    with open("/proc/%d/stat" % pid, encoding="ascii") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    ticks = os.sysconf("SC_CLK_TCK")
    return int(fields[11]) / ticks, int(fields[12]) / ticks  # utime, stime


def scrape(port):
    try:
        with urllib.request.urlopen("http://127.0.0.1:%d/metrics" % port, timeout=5) as r:
            body = r.read().decode("utf-8")
    except OSError:
        return {}
    values = {}
    for line in body.splitlines():
        if line.startswith("#") or not line:
            continue
        name, _, value = line.rpartition(" ")
        values[name] = value
    return values


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--pid", type=int, required=True)
    parser.add_argument("--port", type=int, required=True)
    parser.add_argument("--interval-s", type=float, default=1.0)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    running = [True]
    signal.signal(signal.SIGTERM, lambda *_: running.__setitem__(0, False))
    start = time.monotonic()
    with open(args.out, "w", encoding="ascii") as out:
        out.write("\t".join(["wall_s", "rss_mib", "hwm_mib", "user_s", "sys_s", "load1"] + METRICS)
                  + "\n")
        while running[0]:
            try:
                status = proc_status(args.pid)
                user, system = proc_cpu(args.pid)
            except OSError:
                break
            with open("/proc/loadavg", encoding="ascii") as f:
                load1 = f.read().split()[0]
            metrics = scrape(args.port)
            row = ["%.2f" % (time.monotonic() - start), "%.1f" % status.get("VmRSS", 0.0),
                   "%.1f" % status.get("VmHWM", 0.0), "%.2f" % user, "%.2f" % system, load1]
            row += [metrics.get(name, "") for name in METRICS]
            out.write("\t".join(row) + "\n")
            out.flush()
            time.sleep(args.interval_s)
    return 0


if __name__ == "__main__":
    sys.exit(main())
