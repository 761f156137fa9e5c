"""Benchmark of the design layer: a 100 x 100 ballast map and optimum_ballast.

Prints one JSON object: ``ballast_map_100x100_ms`` (target <= 200) and
``optimum_ballast_ms`` (target <= 500), each the median of several runs, for the homework
tractor pulling 30 kN in seventh gear on the homework soil (1750 kPa, drawbar at 15 deg).
"""

import json
import math
import statistics
import time

import numpy as np

import tractorlib as tl
from tractorlib import design

DUTY_KW = dict(drawbar_pull=30e3, gear=7, drawbar_angle=math.radians(15), cone_index=1750e3)
DUTY = design.Duty(**DUTY_KW)
TARGETS = {"ballast_map_100x100_ms": 200.0, "optimum_ballast_ms": 500.0}


def ballast_map(n=100, tractor=None):
    """Front weights 0-2000 kg x rear-wheel ballast 0-3000 kg, n x n set-ups."""
    t = tl.load_tractor() if tractor is None else tractor
    fm = np.linspace(0.0, 2000.0, n)[:, None]
    rm = np.linspace(0.0, 3000.0, n)[None, :]
    return design.ballast_study(t, DUTY, fm, rm)


def optimum(n=21, refine=3, tractor=None):
    t = tl.load_tractor() if tractor is None else tractor
    return design.optimum_ballast(t, DUTY, 2000.0, 3000.0, n=n, refine=refine)


def _median_ms(fn, runs):
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(times)


def main():
    t = tl.load_tractor()
    ballast_map(10, t)  # warm-up
    out = {
        "ballast_map_100x100_ms": round(_median_ms(lambda: ballast_map(100, t), 7), 1),
        "optimum_ballast_ms": round(_median_ms(lambda: optimum(tractor=t), 7), 1),
    }
    out["within_targets"] = all(out[k] <= v for k, v in TARGETS.items())
    print(json.dumps(out))


if __name__ == "__main__":
    main()
