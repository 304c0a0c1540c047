"""A speed sweep of the belted frontal crash from Python, plotted with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/speed_sweep.py [OUT.png]

Runs frontal_belted at 20-60 km/h on two threads (the simulations release the GIL), prints the
criteria of each case, and plots HIC15, chest 3 ms and the shoulder belt's peak against speed.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import occsim  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
scene = os.path.join(here, "..", "scenes", "frontal_belted.toml")
out = sys.argv[1] if len(sys.argv) > 1 else "speed_sweep.png"

# %% Run the cases.
speeds = list(range(20, 61, 10))
runs = occsim.sweep(scene, {"pulse.speed_kmh": speeds}, jobs=2)
for speed, run in zip(speeds, runs):
    s = run.summary
    print("%3d km/h  HIC15 %6.1f  chest 3 ms %5.1f g  shoulder belt %4.2f kN  head %3.0f mm" % (
        speed, s["hic15"], s["chest_3ms_g"], s["shoulder_belt_upper_peak_kN"],
        s["head_excursion_x_mm"]))

# %% Plot criteria against speed, and the head's acceleration over time for each case.
fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
left.plot(speeds, [r.summary["hic15"] for r in runs], marker="o", label="HIC15")
left.plot(speeds, [r.summary["chest_3ms_g"] for r in runs], marker="s", label="chest 3 ms (g)")
left.plot(speeds, [10 * r.summary["shoulder_belt_upper_peak_kN"] for r in runs], marker="^",
          label="shoulder belt (0.1 kN)")
left.set_xlabel("impact speed (km/h)")
left.legend()
left.grid(True, alpha=0.3)
for speed, run in zip(speeds, runs):
    right.plot(1000 * run.time_s, run.channels["head_ar_g"], label="%d km/h" % speed)
right.set_xlabel("time (ms)")
right.set_ylabel("head resultant acceleration, CFC 1000 (%s)" % runs[0].units["head_ar_g"])
right.legend()
right.grid(True, alpha=0.3)
fig.tight_layout()
fig.savefig(out, dpi=100)
print(out)
