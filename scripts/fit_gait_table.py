#!/usr/bin/python3
"""Fits the textbook gait to occsim's leg: writes assets/gait/normal_adult.csv.

Published gait angles (docs/huston17.md) are means over subjects with real feet and a pelvis that
tilts, drops and turns; played rigidly on a model's legs they leave the body with no foot on the
floor in places, a swing foot through it in others, and both feet pressed into it or pulled apart
in double support. Gait laboratories make measured kinematics consistent with a model in the same
way (OpenSim's residual reduction moves the joint angles within their measurement error): this
script moves the rows of the textbook table by the least, in units of SIGMA_DEG (the curves'
spread between subjects), that makes the stride consistent on the model's sagittal leg (from
`occsim body --model huston17 --subject m50 --format json`) under occsim's own rules
(engine/walk_plan.h: stance [0, TOE_OFF) of each foot's stride, the feet's shares, the lower
torso's height from the stance feet):

  - in double support both feet's lowest points are level (within LEVEL_M) and their contact
    points move together (the two feet slide apart by at most SLIP_M);
  - in single support the swing foot is above the floor, by CLEARANCE_M in mid-swing;
  - the lower torso's vertical and forward accelerations stay within ACCEL_G (whole-body
    centre of mass in normal walking: +-0.3 g; Winter 2009, ch. 5): its forward speed follows
    from the stance feet's contact points held still, and a gait whose contact points jump or
    whose hips swing unevenly would brake and push the body by a body weight;
  - in single support the centre of pressure that the forward acceleration asks for lies under
    the stance foot, between its heel and its toe: the linear inverted pendulum's
    c = x - (h / g) a, x the lower torso's place, h = COM_HEIGHT_M (a walker brakes while his
    centre of mass is behind the foot and speeds up once it is ahead of it).

The hip rows are measured relative to the pelvis, which tilts forward by about PELVIS_TILT_DEG
while walking; occsim's walker keeps its pelvis at the standing orientation, so they are taken
less that tilt (the thigh relative to an upright pelvis: the same thigh in space). Periodic cubic
splines through the rows, as engine/periodic_spline.h. Needs python3-numpy and python3-scipy.
Usage: scripts/fit_gait_table.py BUILD/occsim > assets/gait/normal_adult.csv
"""
import json
import subprocess
import sys

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.optimize import minimize

# The note's figures (percent: hip, knee, ankle in deg; hip relative to the pelvis as gait
# laboratories report it, ankle + dorsiflexion), with shape rows between its key points.
TEXTBOOK = [
    (0, 30, 5, 0), (7, 29, 12, -6), (15, 24, 18, -1), (25, 15, 13, 4), (40, 0, 5, 8),
    (45, -4, 6, 10), (50, -10, 10, 6), (55, -8, 20, -5), (62, 0, 38, -18), (72, 16, 63, -10),
    (80, 28, 55, -3), (85, 35, 40, 0), (92, 33, 17, 1)]
PELVIS_TILT_DEG = 10
SIGMA_DEG = 5.0
TOE_OFF = 0.60
STRIDE_S = 1.1
LEVEL_M = 0.001
SLIP_M = 0.005
CLEARANCE_M = 0.010
ACCEL_G = 0.3
SAMPLES = 220
COM_HEIGHT_M = 0.95


def leg(occsim):
    """Returns the sagittal leg: thigh and shank lengths (hip to knee, knee to ankle), the
    foot's heel and toe ends along its axis from below the ankle, the axis's depth below the
    ankle and the end radii (m)."""
    body = json.loads(subprocess.run([occsim, 'body', '--model', 'huston17', '--subject', 'm50',
                                      '--format', 'json'], check=True, capture_output=True,
                                     text=True).stdout)
    joint = {j['name']: j for j in body['joints']}
    seg = {s['name']: s for s in body['segments']}
    thigh = joint['r_knee']['pivot_in_parent_m'][2] - joint['r_hip']['pivot_in_child_m'][2]
    shank = joint['r_ankle']['pivot_in_parent_m'][2] - joint['r_knee']['pivot_in_child_m'][2]
    foot = seg['r_foot']
    ankle_in_foot = joint['r_ankle']['pivot_in_child_m']  # foot frame: y up, z forward
    heel = -foot['com_from_proximal_end_m'] - ankle_in_foot[2]
    toe = heel + foot['solid']['length_m']
    return (thigh, shank, heel, toe, ankle_in_foot[1], foot['solid']['proximal_radius_m'],
            foot['solid']['distal_radius_m'])


def rotate(theta, x, z):
    """Turns (x forward, z down) by theta about y: + takes z toward x (a limb's end forward)."""
    return x * np.cos(theta) + z * np.sin(theta), -x * np.sin(theta) + z * np.cos(theta)


def foot_pose(geometry, hip, knee, ankle):
    """Returns the ankle (x, z below and ahead of the hip) and the foot's pitch (+ toes up)."""
    thigh, shank = geometry[:2]
    x, z = rotate(hip, 0, thigh)
    dx, dz = rotate(hip - knee, 0, shank)
    return x + dx, z + dz, hip - knee + ankle


def lowest_point(geometry, pose):
    """Returns the foot's lowest point (x, z) and the same material point in the foot's frame."""
    _, _, heel, toe, depth, r_heel, r_toe = geometry
    ax, az, phi = pose
    s = np.linspace(heel, toe, 60)
    radius = r_heel + (r_toe - r_heel) * (s - heel) / (toe - heel)
    # Each cross-section's lowest point: its centre plus its radius along the axis's normal
    # that points most down.
    cx, cz = rotate(phi, s, depth)
    z = az + cz + radius * np.cos(phi)
    i = int(np.argmax(z))
    px, pz = ax + cx[i] + radius[i] * np.sin(phi), z[i]
    return (px, pz), rotate(-phi, px - ax, pz - az)


def sole_ends(geometry, pose):
    """Returns the x of the foot's heel and toe rims' lowest points (ahead of the hip)."""
    _, _, heel, toe, depth, r_heel, r_toe = geometry
    ax, _, phi = pose
    ends = [ax + rotate(phi, s, depth)[0] + r * np.sin(phi) for s, r in ((heel, r_heel),
                                                                          (toe, r_toe))]
    return min(ends), max(ends)


def material_point(pose, q):
    ax, az, phi = pose
    dx, dz = rotate(phi, *q)
    return ax + dx, az + dz


def splines(rows):
    f = np.append(rows[:, 0] / 100, 1.0)
    return [CubicSpline(f, np.append(rows[:, c], rows[0, c]), bc_type='periodic')
            for c in (1, 2, 3)]


def smoother_step(tau):
    tau = np.clip(tau, 0, 1)
    return tau ** 3 * (tau * (6 * tau - 15) + 10)


def shares(f):
    """The right foot's share of the floor's reaction (engine/walk_plan.h, walking: s0 = 1)."""
    phase_r, phase_l = f % 1, (f + 0.5) % 1
    s = np.where(phase_r < TOE_OFF, 1.0, 0.0)
    double = (phase_r < TOE_OFF) & (phase_l < TOE_OFF)
    right_trails = double & (phase_r > phase_l)
    left_trails = double & (phase_l > phase_r)
    s = np.where(right_trails, 1 - smoother_step((phase_r - 0.5) / (TOE_OFF - 0.5)), s)
    s = np.where(left_trails, smoother_step((phase_l - 0.5) / (TOE_OFF - 0.5)), s)
    return s, double


def stride(geometry, rows, n=SAMPLES):
    """Returns, over a stride, the fractions, the right foot's lowest point below the hip, its
    contact point's forward speed relative to the hip (m per stride), and the right share."""
    f = np.arange(n) / n
    h = 1.0 / n
    curves = splines(rows)

    def poses(at):
        return [foot_pose(geometry, *q) for q in zip(*(np.radians(c(at % 1)) for c in curves))]

    now, before, after = poses(f), poses(f - h), poses(f + h)
    reach, speed, heel_x, toe_x = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
    for i in range(n):
        (_, reach[i]), q = lowest_point(geometry, now[i])
        speed[i] = (material_point(after[i], q)[0] - material_point(before[i], q)[0]) / (2 * h)
        heel_x[i], toe_x[i] = sole_ends(geometry, now[i])
    s, double = shares(f)
    return f, reach, speed, s, double, heel_x, toe_x


def cost(p, geometry, base, free):
    rows = base.copy()
    rows[free] = p
    f, reach, speed, s, double, heel_x, toe_x = stride(geometry, rows)
    half = len(f) // 2
    reach_l, speed_l = np.roll(reach, -half), np.roll(speed, -half)
    height = s * reach + (1 - s) * reach_l
    stance_r = f < TOE_OFF
    dt = STRIDE_S / len(f)
    accel_g = (np.roll(height, -1) - 2 * height + np.roll(height, 1)) / dt ** 2 / 9.80665
    # The lower torso's forward speed (m/s) and acceleration: the contact points held still.
    forward = -(s * speed + (1 - s) * speed_l) / STRIDE_S
    forward_g = (np.roll(forward, -1) - np.roll(forward, 1)) / (2 * dt) / 9.80665
    # The pendulum's centre of pressure ahead of the hip in the right foot's single support,
    # against the right sole's ends (ahead of the hip too).
    cop = -COM_HEIGHT_M * forward_g
    single_r = stance_r & ~double
    beyond = (np.maximum(0, heel_x - cop) + np.maximum(0, cop - toe_x))[single_r] / 0.01
    level = (reach - reach_l)[double] / LEVEL_M
    # The swing foot's height above the floor in single support (the right foot's swing here;
    # the left's is the same half a stride later).
    single = ~double
    gap = np.where(stance_r, reach - reach_l, reach_l - reach)[single]
    fs = f[single]
    mid_swing = ((fs % 0.5) > 0.15) & ((fs % 0.5) < 0.45)
    clearance = np.maximum(0, CLEARANCE_M - gap[mid_swing]) / 0.001
    into_floor = np.maximum(0, -gap) / 0.001
    # In each double support, how far the two contact points move apart (m).
    slip = np.zeros(len(f))
    rel = (speed - speed_l) / STRIDE_S * dt
    for i in range(1, len(f)):
        slip[i] = slip[i - 1] + rel[i] if double[i] and double[i - 1] else 0
    return (np.sum(level ** 2) + np.sum(clearance ** 2) + np.sum(into_floor ** 2) +
            np.sum((np.maximum(0, np.abs(accel_g) - ACCEL_G) / 0.02) ** 2) +
            np.sum((np.maximum(0, np.abs(forward_g) - ACCEL_G) / 0.02) ** 2) +
            np.sum(beyond ** 2) +
            np.sum((slip[double] / SLIP_M) ** 2) +
            np.sum(((p - base[free]) / SIGMA_DEG) ** 2))


def write_table(base, free, x, cost_value, out=sys.stdout):
    """Prints the fitted table (rows base with the free entries x) as the asset's CSV."""
    rows = base.copy()
    rows[free] = x
    lines = [
        '# Sagittal joint angles of normal adult gait over one stride of the right leg, heel',
        '# strike at 0 % (the left leg the same half a stride later), fitted to occsim\'s leg by',
        '# scripts/fit_gait_table.py (its docstring says how) from the common textbook curves',
        '# (Winter, Biomechanics and Motor Control of Human Movement, 4th ed., 2009, ch. 4;',
        '# Perry and Burnfield, Gait Analysis, 2nd ed., 2010; docs/huston17.md): hip relative to',
        '# an upright pelvis, knee flexion, ankle dorsiflexion, in deg. Largest change from the',
        '# textbook rows: %.1f deg (cost %.1f).' % (np.max(np.abs(x - base[free])), cost_value),
        'percent,hip_flexion_deg,knee_flexion_deg,ankle_dorsiflexion_deg']
    lines += ['%g,%.2f,%.2f,%.2f' % tuple(r) for r in rows]
    out.write('\n'.join(lines) + '\n')


def main():
    geometry = leg(sys.argv[1])
    base = np.array(TEXTBOOK, dtype=float)
    base[:, 1] -= PELVIS_TILT_DEG
    free = np.zeros(base.shape, dtype=bool)
    free[:, 1:] = True
    # Quasi-Newton on numerical gradients, 1000 iterations (13 minutes on one core; the cost
    # still falls, by 0.3 % per 10 iterations).
    fit = minimize(cost, base[free], args=(geometry, base, free), method='L-BFGS-B',
                   options={'maxiter': 1000, 'maxfun': 10 ** 6, 'ftol': 1e-6})
    write_table(base, free, fit.x, fit.fun)


if __name__ == '__main__':
    main()
