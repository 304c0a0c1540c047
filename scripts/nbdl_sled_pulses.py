#!/usr/bin/python3
"""Derives each NBDL 15 g test's sled pulse from its own T1 records.

The T1 accelerometer reads T1's acceleration in the laboratory (t1_x_accel_g); the film gives
T1's displacement relative to the sled (t1_motion_<PID>.csv, x_mm). Their difference is the
sled's acceleration:  a_sled = a_T1 - d2x/dt2  (in g, x forward, negative while decelerating).
Both are smoothed by the same 10 ms moving average before the difference (the second derivative
of filmed displacement is noisy). T1's rotation (under 20 degrees) is neglected: the
accelerometer's x axis is taken as the sled's.

Usage: /usr/bin/python3 scripts/nbdl_sled_pulses.py assets/validation/nbdl
writes sled_pulse_<PID>.csv (time_s,accel_g) beside the records and prints each pulse's plateau
and velocity change.
"""
import csv
import sys
from pathlib import Path

import numpy as np

WINDOW = 21  # samples of 0.5 ms: a 10 ms moving average
G = 9.80665


def smooth(v):
    """Returns the centred moving average, the ends padded with their end values."""
    padded = np.concatenate([np.full(WINDOW // 2, v[0]), v, np.full(WINDOW // 2, v[-1])])
    return np.convolve(padded, np.ones(WINDOW) / WINDOW, mode="valid")


def main(folder):
    folder = Path(folder)
    rows = list(csv.reader(open(folder / "t1_x_accel_g.csv")))
    header, data = rows[0], rows[1:]
    t = np.array([float(r[0]) for r in data])
    for j, name in enumerate(header[1:], start=1):
        pid = name.removeprefix("test_")
        motion = np.genfromtxt(folder / f"t1_motion_{pid}.csv", delimiter=",", names=True)
        if len(motion) != len(t) or np.any(np.abs(motion["time_s"] - t) > 1e-9):
            sys.exit(f"{pid}: the motion's times are not the accelerations'")
        accel_g = np.array([float(r[j]) if r[j] else 0.0 for r in data])
        dt = t[1] - t[0]
        x_m = smooth(1e-3 * motion["x_mm"])
        relative_g = np.gradient(np.gradient(x_m, dt), dt) / G
        sled_g = smooth(accel_g) - relative_g
        sled_g[0] = 0.0
        with open(folder / f"sled_pulse_{pid}.csv", "w") as f:
            f.write("# NBDL 15 g test %s: sled acceleration derived by "
                    "scripts/nbdl_sled_pulses.py\n" % pid)
            f.write("time_s,accel_g\n")
            for ti, a in zip(t, sled_g):
                f.write("%.4f,%.4f\n" % (ti, a))
        plateau = np.median(sled_g[(t >= 0.07) & (t <= 0.13)])
        dv = -np.trapz(sled_g, t) * G
        print(f"{pid}: plateau {plateau:.1f} g (70-130 ms), velocity change {dv:.2f} m/s")


if __name__ == "__main__":
    main(sys.argv[1])
