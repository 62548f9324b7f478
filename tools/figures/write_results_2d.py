#!/usr/bin/python3
"""Writes docs/results-2d.md, the service's estimator beside offline ml on 2D
radar networks, from the JSON of `radbias montecarlo --methods online,ml`
(make_results_2d.sh runs it). Every number on the page comes from those
files; the tables are those of docs/results.md (write_results.py).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import write_results  # noqa: E402  (beside this file)

HEADER = """# Results: the service's estimator on 2D radars

This page is generated; do not edit it by hand. It is rewritten, with every
number on it, by

```sh
bash tools/figures/make_results_2d.sh
```

which expects a build in `./build` (`bash deploy/setup.sh`). Most
surveillance radars are 2D (Mode S, no elevation measured): a plot's height
is its target's Mode C, and each target has an altitude offset (Mode C
against the height over the ellipsoid) that the estimators take as a
nuisance (docs/method.md, docs/online.md, "On 2D radars each target keeps
one altitude offset"). `online` is the service's estimator in process with
the settings of `deploy/radbias-service.yaml`, its estimate taken when the
feed ends; `ml` is `radbias estimate` on the same plots.

What to read in the tables, as for the 3D networks of docs/results.md: the
bias of the mean within 3 standard errors and under 0.1 of the reported
sigma, the spread at most 1.1 times the Cramer-Rao bound, the reported
sigma within 10 % of the spread (the spread of 200 runs is itself known to
about 5 %).
"""


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--online", nargs="+", required=True,
                        help="montecarlo JSONs of --methods online,ml, one per scenario")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    runs = [write_results.load(p) for p in args.online]
    page = "\n".join([HEADER, write_results.run_summary(runs), "",
                      write_results.online_section(runs)])
    with open(args.out, "w", encoding="utf-8") as f:
        f.write(page.rstrip("\n") + "\n")


if __name__ == "__main__":
    main()
