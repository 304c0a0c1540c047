"""occsim's plots, run by `occsim plot DIR` (and by occsim run / sweep) with Debian's Python.

    python3 occsim_plot.py run DIR     time histories of a run: DIR/channels.csv or .npz -> DIR/plots/
    python3 occsim_plot.py sweep DIR   criteria against the swept value: DIR/sweep.csv -> DIR/plots/
    python3 occsim_plot.py compare DIR reference, simulation and ISO/TS 18571 corridors per
                                       channel: DIR/compare.csv, compare_curves.csv -> DIR/plots/
    python3 occsim_plot.py joint_moments DIR  passive moment against angle per joint axis, occsim
                                       and the published curve: DIR/joint_moments.csv,
                                       joint_moment_onsets.csv -> DIR/plots/
    python3 occsim_plot.py regions DIR one channel against another with the published region:
                                       DIR/regions.csv, region_curves.csv -> DIR/plots/
    python3 occsim_plot.py bands DIR   each published mean +/- SD with occsim's value, in SDs:
                                       DIR/bands.csv -> DIR/plots/bands.png

Uses matplotlib's Agg backend (no display). Units are in the channel names (SAE J211 axes).
"""
import csv
import json
import math
import os
import sys

# The exit status that tells occsim matplotlib is missing (kScriptNoMatplotlib in app/plot.cpp).
NO_MATPLOTLIB_EXIT = 3
try:
    # The figure and the Agg canvas only: pyplot's machinery would add a tenth of a second.
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
except ImportError:
    sys.exit(NO_MATPLOTLIB_EXIT)

# FMVSS 208 limits for the Hybrid III 50th male, marked on the plots for orientation.
CHEST_3MS_LIMIT_G = 60.0
NECK_TENSION_LIMIT_N = 4170.0
# Behind the criteria's text on a plot, so that curves and limit lines do not cross it.
TEXT_BOX = {"facecolor": "white", "edgecolor": "none", "alpha": 0.85}
# Summary keys that describe the run, not the occupant: not plotted against the swept value.
RUN_FACTS = ("sim_time_s", "steps", "settle_steps")


def read_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    columns = {name: [] for name in header}
    for row in body:
        for name, value in zip(header, row):
            try:
                columns[name].append(float(value))
            except ValueError:
                columns[name].append(value)
    return header, columns


def save(fig, out, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=110)


def new_figure(width_in, height_in):
    """Returns a figure drawn by Agg and its one axes."""
    fig = Figure(figsize=(width_in, height_in))
    FigureCanvasAgg(fig)
    return fig, fig.add_subplot()


def headroom(ax, fraction=0.12):
    """Raises the axes' top by `fraction` of its span, so that a caption at the top covers no
    line (a limit drawn at the data's top included)."""
    bottom, top = ax.get_ylim()
    ax.set_ylim(bottom, top + fraction * (top - bottom))


def figure(title, ylabel, xlabel="time (ms)", size_in=(8, 4.5)):
    """Returns a titled, labelled and gridded figure and its axes (a time history by default)."""
    fig, ax = new_figure(*size_in)
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    return fig, ax


def plots_folder(directory):
    """Returns DIR/plots, made if missing."""
    out = os.path.join(directory, "plots")
    os.makedirs(out, exist_ok=True)
    return out


def read_run_channels(directory):
    """Returns the names and columns of a run's channels.npz (NumPy's archive) or channels.csv."""
    npz = os.path.join(directory, "channels.npz")
    if not os.path.exists(npz):
        return read_columns(os.path.join(directory, "channels.csv"))
    import numpy  # matplotlib's own dependency: present wherever the plots can be drawn
    with numpy.load(npz) as z:
        return list(z.files), {name: z[name].tolist() for name in z.files}


def run_plots(directory):
    header, c = read_run_channels(directory)
    summary = json.load(open(os.path.join(directory, "summary.json")))
    out = plots_folder(directory)
    t = [1000.0 * x for x in c["time_s"]]
    made = []
    if "head_ar_g" in c:
        fig, ax = figure(
            "Resultant accelerations (SAE J211: head, pelvis CFC 1000; chest, T8 CFC 180)", "g")
        for name, label in (("head_ar_g", "head"), ("chest_ar_g", "chest (centre of mass)"),
                            ("t8_ar_g", "mid-spine (T8)"), ("pelvis_ar_g", "pelvis")):
            if name in c:
                ax.plot(t, c[name], label=label)
        ax.axhline(CHEST_3MS_LIMIT_G, color="k", ls="--", lw=0.8, label="chest 3 ms limit 60 g")
        headroom(ax)
        ax.text(0.01, 0.97,
                "HIC15 %.0f   HIC36 %.0f   head 3 ms %.1f g   chest 3 ms %.1f g   T8 3 ms %.1f g" % (
                    summary.get("hic15") or 0, summary.get("hic36") or 0,
                    summary.get("head_3ms_g") or 0, summary.get("chest_3ms_g") or 0,
                    summary.get("t8_3ms_g") or 0), transform=ax.transAxes, va="top",
                bbox=TEXT_BOX)
        ax.legend(loc="center right")
        save(fig, out, "accelerations.png")
        made.append("accelerations.png")
    fig, ax = figure("Forward excursions relative to the vehicle", "mm")
    for name, label in (("head_x_m", "head"), ("upper_torso_x_m", "chest"),
                        ("lower_torso_x_m", "pelvis"), ("r_knee_x_m", "right knee")):
        if name in c:
            ax.plot(t, [1000.0 * v for v in c[name]], label=label)
    ax.legend(loc="upper left")
    save(fig, out, "excursions.png")
    made.append("excursions.png")
    # Forces only (belt_<span>_N at CFC 60): the payout, slid, track, angle and penetration
    # channels beside them are not forces.
    belts = [n for n in header
             if n.startswith("belt_") and n.endswith("_N") and not n.endswith("_unfiltered_N")]
    if belts:
        fig, ax = figure("Belt forces (CFC 60)", "kN")
        for name in belts:
            ax.plot(t, [v / 1000.0 for v in c[name]], label=name[5:-2])
        ax.legend(loc="upper right")
        save(fig, out, "belts.png")
        made.append("belts.png")
    if "neck_fz_N" in c:
        fig, ax = figure("Upper neck loads (Fz CFC 1000, My CFC 600)", "Fz (N), tension > 0")
        ax.plot(t, c["neck_fz_N"], label="Fz", color="C0")
        ax.axhline(NECK_TENSION_LIMIT_N, color="C0", ls="--", lw=0.8, label="tension limit 4170 N")
        ax2 = ax.twinx()
        ax2.plot(t, c["neck_my_Nm"], label="My", color="C3")
        ax2.set_ylabel("My (N m), flexion > 0")
        headroom(ax)
        headroom(ax2)
        ax.text(0.01, 0.97, "Nij %.2f (Hybrid III 50th intercepts)" % (summary.get("nij") or 0),
                transform=ax.transAxes, va="top", bbox=TEXT_BOX)
        # One legend for both axes' lines (My is drawn on the right-hand axis).
        lines = ax.get_lines() + ax2.get_lines()
        ax2.legend(lines, [line.get_label() for line in lines], loc="upper right")
        save(fig, out, "neck.png")
        made.append("neck.png")
    if "vehicle_ax_g" in c:
        fig, ax = figure("Vehicle pulse (CFC 60)", "x acceleration (g)")
        ax.plot(t, c["vehicle_ax_g"])
        save(fig, out, "pulse.png")
        made.append("pulse.png")
    if "reaction_vertical_N" in c:
        # Huston's figures 15.8-15.10: H, V and the line of action d ahead of the shoulders.
        fig = Figure(figsize=(8, 7))
        FigureCanvasAgg(fig)
        top, bottom = fig.add_subplot(2, 1, 1), fig.add_subplot(2, 1, 2)
        top.set_title("Ground reaction on the feet (W: x forward, V up)")
        top.plot(t, c["reaction_horizontal_N"], label="H (horizontal)")
        top.plot(t, c["reaction_vertical_N"], label="V (vertical)")
        top.axhline(0, color="k", lw=0.6)
        top.set_ylabel("N")
        top.legend(loc="upper right")
        d = [v if abs(v) < 2.0 else float("nan") for v in c["reaction_line_m"]]
        bottom.plot(t, d, color="C2", label="d, ahead of the shoulder axis")
        foot = summary.get("foot_length_m")
        if foot:
            bottom.axhline(foot, color="k", ls="--", lw=0.8, label="foot length %.3f m" % foot)
        bottom.set_ylim(-2.0, 2.0)
        bottom.set_xlabel("time (ms)")
        bottom.set_ylabel("m (|d| > 2 m not drawn)")
        bottom.legend(loc="upper right")
        for ax in (top, bottom):
            ax.grid(True, alpha=0.3)
        save(fig, out, "reaction.png")
        made.append("reaction.png")
    if "r_foot_vertical_bw" in c and summary.get("stride_time_s"):
        # Huston's figures 15.12-15.14: vertical foot, knee and hip forces over the last stride,
        # in body weights, against the percent of the cycle (right heel strike at 0 %).
        stride = summary["stride_time_s"]
        start = summary["stride_start_s"]
        time_s = c["time_s"]
        rows = [i for i, v in enumerate(time_s) if start - 1e-9 <= v <= start + stride + 1e-9]
        percent = [100.0 * (time_s[i] - start) / stride for i in rows]
        fig = Figure(figsize=(8, 9))
        FigureCanvasAgg(fig)
        panels = (("foot", "foot (the floor's push)"), ("knee", "knee"), ("hip", "hip"))
        for n, (joint, label) in enumerate(panels):
            ax = fig.add_subplot(3, 1, n + 1)
            for side, style in (("r", "-"), ("l", "--")):
                name = "%s_%s_vertical_bw" % (side, joint)
                if name in c:
                    ax.plot(percent, [c[name][i] for i in rows], style,
                            label="right" if side == "r" else "left")
            ax.set_ylabel("%s (body weights)" % label)
            ax.set_xlim(0, 100)
            ax.set_ylim(-0.3, 1.4)
            ax.grid(True, alpha=0.3)
            ax.legend(loc="upper right")
        fig.axes[0].set_title("Walking: weight-normalised vertical forces (Huston 15.12-15.14)")
        fig.axes[-1].set_xlabel("percent of the stride (right heel strike at 0)")
        save(fig, out, "walking.png")
        made.append("walking.png")
    if summary.get("tray_stress_ratio") is not None:
        # Huston's waitron: the statics' joint moments against what the held body carries.
        fig, ax = new_figure(8, 4.5)
        joints = ("shoulder", "elbow", "wrist")
        statics = [abs(summary["tray_%s_moment_Nm" % j]) for j in joints]
        held = []
        for j in joints:
            m = c.get("r_%s_My_Nm" % j, [])
            tail = m[len(m) // 2:]
            held.append(sum(abs(v) for v in tail) / len(tail) if tail else float("nan"))
        x = range(len(joints))
        ax.bar([i - 0.2 for i in x], statics, width=0.4, label="statics (the posture found)")
        ax.bar([i + 0.2 for i in x], held, width=0.4, label="simulated, held (second half)")
        ax.set_xticks(list(x))
        ax.set_xticklabels(["%s\nflexion %.0f deg" % (j, summary["tray_%s_flexion_deg" % j])
                            for j in joints])
        ax.set_ylabel("|moment| (N m)")
        ax.set_title("Waitron's arm: the tray at eye height (largest moment / strength %.2f)"
                     % summary["tray_stress_ratio"])
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(loc="upper right")
        save(fig, out, "tray.png")
        made.append("tray.png")
    if "kinetic_energy_J" in c:
        fig, ax = figure("Whole body", "kinetic energy (J)")
        ax.plot(t, c["kinetic_energy_J"])
        save(fig, out, "energy.png")
        made.append("energy.png")
    return made


def sweep_figures(names, c, groups, params, out):
    """Draws one PNG per criterion in `names` on one figure whose lines get new data."""
    x_name = params[0]
    fig, ax = new_figure(7, 4.2)
    # Fixed margins, wide enough for six-digit tick labels: tight_layout would draw each
    # figure twice, and clearing the axes rebuilds them.
    fig.subplots_adjust(left=0.14, right=0.97, bottom=0.12, top=0.92)
    ax.set_xlabel(x_name)
    ax.grid(True, alpha=0.3)
    lines = [(rows, ax.plot([], [], marker="o",
                            label=None if key is None else "%s = %s" % (params[1], key))[0])
             for key, rows in groups.items()]
    if len(groups) > 1:
        ax.legend()
    for name in names:
        for rows, line in lines:
            line.set_data([c[x_name][i] for i in rows],
                          [math.nan if c[name][i] == "" else c[name][i] for i in rows])
        ax.relim()
        ax.autoscale_view()
        ax.set_ylabel(name)
        ax.set_title("%s against %s" % (name, x_name))
        fig.savefig(os.path.join(out, name + ".png"), dpi=110, pil_kwargs={"compress_level": 1})


def in_parallel(work, items):
    """Runs work(share) over shares of `items` in forked processes, one per core (at most 4)."""
    count = max(1, min(os.cpu_count() or 1, 4, len(items)))
    children = []
    for k in range(1, count):
        pid = os.fork()
        if pid == 0:
            try:
                work(items[k::count])
                os._exit(0)
            except BaseException:  # noqa: B036 - a child must never return into the caller
                import traceback
                traceback.print_exc()
                os._exit(1)
        children.append(pid)
    work(items[0::count])
    if any(os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1]) != 0 for pid in children):
        raise RuntimeError("a plotting process failed")


def sweep_plots(directory):
    header, c = read_columns(os.path.join(directory, "sweep.csv"))
    status = header.index("status")
    params = header[1:status]
    # Every numeric column after the status but the run's bookkeeping.
    criteria = [n for n in header[status + 1:] if n not in RUN_FACTS and
                all(isinstance(v, float) or v == "" for v in c[n])]
    ok = [i for i, s in enumerate(c["status"]) if s == "ok"]
    out = plots_folder(directory)
    groups = {}
    for i in ok:
        key = c[params[1]][i] if len(params) > 1 else None
        groups.setdefault(key, []).append(i)
    made = []
    for name in criteria:
        values = [c[name][i] for i in ok]
        if values and not all(v == "" or (isinstance(v, float) and math.isnan(v)) for v in values):
            made.append(name)
    in_parallel(lambda share: sweep_figures(share, c, groups, params, out), made)
    return [name + ".png" for name in made]


def compare_plots(directory):
    """One overlay per rated channel: the reference with its inner and outer corridors."""
    _, table = read_columns(os.path.join(directory, "compare.csv"))
    with open(os.path.join(directory, "compare_curves.csv"), newline="") as f:
        rows = list(csv.reader(f))[1:]
    out = plots_folder(directory)
    made = []
    for i, name in enumerate(table["channel"]):
        mine = [r for r in rows if r[0] == name]
        t = [1e3 * float(r[1]) for r in mine]
        ref = [float(r[2]) for r in mine]
        sim = [float(r[3]) for r in mine]
        inner, outer = table["inner_corridor"][i], table["outer_corridor"][i]
        fig, ax = figure("%s against %s" % (name, table["reference"][i]), name)
        ax.fill_between(t, [v - outer for v in ref], [v + outer for v in ref], color="0.9",
                        label="outer corridor")
        ax.fill_between(t, [v - inner for v in ref], [v + inner for v in ref], color="0.75",
                        label="inner corridor")
        ax.plot(t, ref, color="black", label="reference")
        ax.plot(t, sim, color="tab:red", label="occsim")
        ax.text(0.02, 0.95, "ISO/TS 18571: %.3f (%s)\ncorridor %.3f  phase %.3f  magnitude %.3f  "
                "slope %.3f" % (table["rating"][i], table["grade"][i], table["corridor"][i],
                                 table["phase"][i], table["magnitude"][i], table["slope"][i]),
                transform=ax.transAxes, va="top", fontsize=9, bbox=TEXT_BOX)
        ax.legend(loc="lower right", fontsize=8)
        save(fig, out, "compare_%s.png" % name)
        made.append(name)
    return ["compare_%s.png" % name for name in made]


def table_and_curves(directory, table_name, curves_name):
    """Returns the columns of a table and its curves in DIR, and DIR/plots (made)."""
    _, table = read_columns(os.path.join(directory, table_name))
    _, curves = read_columns(os.path.join(directory, curves_name))
    return table, curves, plots_folder(directory)


def rows_where(c, first, a, second, b):
    """Returns the rows of columns c whose `first` is a and `second` is b."""
    return [k for k in range(len(c[first])) if c[first][k] == a and c[second][k] == b]


def joint_moment_plots(directory):
    """One moment-angle plot per joint axis: occsim's passive moment and the published curve."""
    onsets, c, out = table_and_curves(directory, "joint_moment_onsets.csv", "joint_moments.csv")
    made = []
    for i in range(0, len(onsets["joint"]), 2):
        joint, axis = onsets["joint"][i], onsets["axis"][i]
        rows = rows_where(c, "joint", joint, "axis", axis)
        angle = [c["angle_deg"][k] for k in rows]
        fig, ax = figure("%s %s: passive moment at rest" % (joint, axis),
                         "moment on the angle (N m)",
                         "%s angle (deg, occsim's anatomical angle)" % axis, (6.5, 4.2))
        ax.axhline(0, color="0.5", linewidth=0.8)
        ax.plot(angle, [c["published_Nm"][k] for k in rows], color="black",
                label="published: %s" % onsets["source"][i])
        ax.plot(angle, [c["occsim_Nm"][k] for k in rows], color="tab:red", label="occsim default")
        ax.set_ylim(-100, 100)
        ax.text(0.02, 0.05, "onset at 10 N m (deg): occsim %s / %s, published %s / %s" % tuple(
            "%.0f" % v if v == v else "none" for v in (
                onsets["occsim_deg"][i], onsets["occsim_deg"][i + 1],
                onsets["published_deg"][i], onsets["published_deg"][i + 1])),
            transform=ax.transAxes, fontsize=8, bbox=TEXT_BOX)
        ax.legend(loc="upper right", fontsize=8)
        name = "joint_moment_%s_%s.png" % (joint, axis)
        save(fig, out, name)
        made.append(name)
    return made


def region_plots(directory):
    """y against x for each published region: the run's path, its point at peak x, the region."""
    table, c, out = table_and_curves(directory, "regions.csv", "region_curves.csv")
    made = []
    for i, (xn, yn) in enumerate(zip(table["x_channel"], table["y_channel"])):
        rows = rows_where(c, "x_channel", xn, "y_channel", yn)
        x_lo, x_hi, y_lo, y_hi = (table[k][i] for k in ("x_lo", "x_hi", "y_lo", "y_hi"))
        fig, ax = figure("%s against %s\nat peak %s: %.4g, %.4g (%s)" % (
            yn, xn, xn, table["x_at"][i], table["y_at"][i], table["verdict"][i]), yn, xn,
            (6.5, 4.5))
        ax.title.set_fontsize(10)
        ax.fill([x_lo, x_hi, x_hi, x_lo], [y_lo, y_lo, y_hi, y_hi], color="0.8",
                label="published")
        ax.plot([c["x"][k] for k in rows], [c["y"][k] for k in rows], color="tab:red",
                label="occsim")
        ax.plot([table["x_at"][i]], [table["y_at"][i]], "o", color="tab:red")
        ax.legend(loc="lower right", fontsize=8)
        name = "region_%s_vs_%s.png" % (yn, xn)
        save(fig, out, name)
        made.append(name)
    return made


def band_plots(directory):
    """One chart of every published band: occsim's value in SDs from the published mean."""
    _, b = read_columns(os.path.join(directory, "bands.csv"))
    out = plots_folder(directory)
    n = len(b["key"])
    fig, ax = new_figure(7.5, 0.6 * n + 1.5)
    ax.axvspan(-2, 2, color="0.9", label="near: within 2 SD")
    ax.axvspan(-1, 1, color="0.75", label="inside: within 1 SD")
    ax.axvline(0, color="black", linewidth=0.8)
    for i in range(n):
        z = (b["value"][i] - b["mean"][i]) / b["sd"][i]
        ax.plot([max(-6.0, min(6.0, z))], [i], "o", color="tab:red")
        ax.text(6.2, i, "%.3g (%.3g +/- %.2g)" % (b["value"][i], b["mean"][i], b["sd"][i]),
                va="center", fontsize=8)
    ax.set_yticks(range(n))
    ax.set_yticklabels(["%s: %s" % (c, k) for c, k in zip(b["case"], b["key"])], fontsize=8)
    ax.set_xlim(-6, 6)
    ax.set_ylim(-0.7, n - 0.3)
    ax.invert_yaxis()
    ax.set_xlabel("occsim's value: SDs from the published mean (clipped at 6)")
    ax.set_title("published bands")
    ax.legend(loc="upper right", fontsize=8)
    save(fig, out, "bands.png")
    return ["bands.png"]


if __name__ == "__main__":
    kind, directory = sys.argv[1], sys.argv[2]
    made = {"run": run_plots, "sweep": sweep_plots, "compare": compare_plots,
            "joint_moments": joint_moment_plots, "regions": region_plots,
            "bands": band_plots}[kind](directory)
    print("%s: %d plots" % (os.path.join(directory, "plots"), len(made)))
    # Every file is closed: skip the interpreter's teardown of matplotlib (a quarter second).
    sys.stdout.flush()
    os._exit(0)
