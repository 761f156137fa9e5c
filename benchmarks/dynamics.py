"""Wall time of a 20-s simulation of each tractorlib.dynamics scenario (ms).

Prints ONE JSON object. Each figure is the best of ``REPEAT`` runs (after one warm-up), so
it measures the code, not a busy machine; ``cpu_ms`` gives the same runs' process time,
steadier than the wall time when other work shares the cores. Target: <= 1000 ms each. ``status`` gives each
run's outcome: a run ends early at ``"overturn"`` or ``"deflection"`` (a tyre at its section
height; the chained-post runs of problem 14.8 end there when the chassis falls back onto
its front tyres), so its time covers less than ``simulated_seconds``.

Run: ``.venv/bin/python benchmarks/dynamics.py``
"""

import json
import math
import platform
import time

from tractorlib import dynamics, load_tractor
from tractorlib.units import rpm

REPEAT = 3
DURATION = 20.0


def _best(fn):
    """(best wall time in ms, the run's status, simulated end time, best CPU time in ms)."""
    run = fn()
    best = cpu = math.inf
    for _ in range(REPEAT):
        t0, c0 = time.perf_counter(), time.process_time()
        fn()
        best = min(best, time.perf_counter() - t0)
        cpu = min(cpu, time.process_time() - c0)
    return round(best * 1e3, 1), run.status, round(float(run.t[-1]), 3), round(cpu * 1e3, 1)


def main():
    t = load_tractor()
    t4 = t.four_wheel_drive()
    a15 = math.radians(15)
    cases = {
        "constant_pull_2wd": lambda: dynamics.constant_pull(
            t, 30e3, 7, drawbar_angle=a15, duration=DURATION
        ),
        "constant_pull_4wd": lambda: dynamics.constant_pull(
            t4, 30e3, 7, drawbar_angle=a15, duration=DURATION
        ),
        "front_lift_overturn": lambda: dynamics.front_lift(t, 95e3, 3, duration=DURATION),
        "front_lift_declutch": lambda: dynamics.front_lift(
            t, 95e3, 3, duration=DURATION, declutch_angle=math.radians(10)
        ),
        "post_chained_engaged": lambda: dynamics.post_chained(
            t, engine_speed=1800 * rpm, duration=DURATION
        ),
        "post_chained_declutched_1.6": lambda: dynamics.post_chained(
            t, initial_pitch_rate=1.6, duration=DURATION
        ),
        "terrain_bump": lambda: dynamics.terrain(  # 1 m ahead of the front wheels
            t, 2.0, dynamics.Bump(t.wheelbase + 1.0, 0.3, 0.05), duration=DURATION
        ),
        "terrain_rough": lambda: dynamics.terrain(
            t, 3.0, dynamics.RoughProfile(rms=0.02), duration=DURATION
        ),
        "free_vibration_dop853": lambda: dynamics.free_vibration(
            t, bounce=0.005, duration=DURATION
        ),
    }
    results = {name: _best(fn) for name, fn in cases.items()}
    out = {
        "benchmark": "dynamics",
        "unit": "ms",
        "simulated_seconds": DURATION,
        "repeat": REPEAT,
        "python": platform.python_version(),
        "timings_ms": {name: r[0] for name, r in results.items()},
        "cpu_ms": {name: r[3] for name, r in results.items()},
        "status": {name: f"{r[1]} at {r[2]:g} s" for name, r in results.items()},
    }
    out["max_ms"] = max(out["timings_ms"].values())
    out["target_ms"] = 1000.0
    print(json.dumps(out))


if __name__ == "__main__":
    main()
