"""Ride benchmarks (section 14.7): prints ONE JSON object, times in ms (median of runs).

* ``natural_frequencies_10000_ms``: :func:`tractorlib.ride.natural_frequencies` for 10 000
  (K_f, K_r) pairs in one vectorised call (target <= 50 ms);
* ``ride_response_60s_200hz_ms``: one 60-s response at 200 Hz (12 001 samples) to a
  random-phase terrain profile sampled every 20 mm, exact discretisation (target <= 200 ms);
* ``ride_response_parametric_60s_200hz_ms``: the same with the parametric K8 terms (RK4),
  for information.

Run: ``.venv/bin/python benchmarks/ride.py``
"""

import json
import statistics
import time

import numpy as np

from tractorlib import load_tractor, ride


def median_ms(fn, runs):
    fn()  # warm-up
    out = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        out.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(out)


def main():
    t = load_tractor()
    mdl = ride.ride_model(t, C_f=4e3, C_r=8e3)
    rng = np.random.default_rng(1)
    kf = rng.uniform(3e5, 2e6, 10_000)
    kr = rng.uniform(5e5, 4e6, 10_000)
    # a rough-field profile: sum of 40 sinusoids, wavelengths 0.5-20 m, 10 mm rms
    lam = np.geomspace(0.5, 20.0, 40)
    ph = rng.uniform(0, 2 * np.pi, 40)
    amp = 0.01 * np.sqrt(2 / 40) * np.ones(40)

    xs = np.arange(-5.0, 250.0, 0.02)  # sampled once, like a measured profile
    zs = np.sum(amp * np.sin(2 * np.pi * xs[:, None] / lam + ph), axis=-1)
    profile = (xs, zs)

    nf = median_ms(lambda: ride.natural_frequencies(mdl, kf, kr), 15)
    resp = median_ms(lambda: ride.ride_response(mdl, 4.0, profile, 60.0, 200.0), 9)
    par = median_ms(lambda: ride.ride_response(mdl, 4.0, profile, 60.0, 200.0, parametric=True), 3)
    print(
        json.dumps(
            {
                "natural_frequencies_10000_ms": round(nf, 3),
                "natural_frequencies_target_ms": 50,
                "ride_response_60s_200hz_ms": round(resp, 3),
                "ride_response_target_ms": 200,
                "ride_response_parametric_60s_200hz_ms": round(par, 1),
            }
        )
    )


if __name__ == "__main__":
    main()
