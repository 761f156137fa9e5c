"""Regenerate docs/readme.png: the homework tractor of problem 14.6(a) with its free-body
forces (left) and the two bounce-pitch modes of problem 14.9 (right).

    .venv/bin/python docs/make_readme_figure.py
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import tractorlib as tl  # noqa: E402
from tractorlib import drawing, ride  # noqa: E402
from tractorlib.units import deg, kN  # noqa: E402


def main(out=None):
    out = Path(__file__).with_name("readme.png") if out is None else out
    t = tl.load_tractor()
    op = tl.operating_point(t, 30 * kN, 7, drawbar_angle=15 * deg, cone_index=1750e3)
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 3.8))
    drawing.free_body_diagram(
        t,
        op,
        drawbar_angle=15 * deg,
        ax=left,
        title=f"problem 14.6(a): 30 kN pull in 7th gear, {float(op.travel_speed):.3f} m/s",
    )
    modes = ride.natural_frequencies(ride.ride_model(t))
    f1, ratio = float(modes.f1), float(modes.ratio[0])  # low mode, Z/Theta (m/rad)
    drawing.draw_mode_shape(
        right,
        t,
        ratio,
        1.0,
        amplitude=0.12,
        label=f"problem 14.9: the {f1:.2f} Hz bounce-pitch mode",
    )
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    print(out)


if __name__ == "__main__":
    main()
