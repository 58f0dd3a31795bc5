#!/usr/bin/env python3
"""Why the KUKA axes need a constant link torque: the rigid torque balance of each axis,
eta tau_motor = J q_ddot + f_v q_dot + f_c tanh(f_b q_dot) + f_c2 tanh(100 q_dot) + gravity,
fitted by least squares with three gravity forms (standard library only, no numpy):
  g sin q            the rig model's single gravity term (load_bias: off),
  g sin q + c        with the constant link torque tau_load_bias (load_bias: estimate),
  a sin q + b cos q  a gravity whose zero is not the encoder's.
Then the gravity term of the second form, g sin q + c: g with its delete-one-block jackknife
95 % interval (10 blocks of equal length, g +- t_{0.975, 9} sqrt(9/10 sum (g_j - g)^2)), the
sign that `gravity_sign: any` lets the flexible fit take. Then a gravity of its own zero,
a sin q + b cos q + c = g sin(q - q_h) + c: the fit, q_h = atan2(-b, a) with its jackknife
interval, g = hypot(a, b) and c; and the fit with the other axis's terms added (its
acceleration, alone and times cos and sin of axis 3's angle, its velocity squared times sin
and cos of that angle, and sin, cos of the absolute angle q2 + q3): terms a single joint's
model does not have.
Angles from the motor encoder (link-side units), 20 Hz zero-phase Butterworth (2nd order,
forward and backward), central differences; the first and last 0.1 s dropped. The fit % is
100 (1 - rms(residual) / rms(eta tau_motor - mean)).

    /usr/bin/python3 reports/kuka/rigid_regression.py [../shared/datasets/kuka_kr300]
"""
import csv
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "../../../shared/datasets/kuka_kr300")
GEAR = {2: 1872 / 7, 3: 757 / 3}
F_B = {2: 47299.0, 3: 10086.0}  # the data authors' tanh velocity scale, s/rad
H, FS = 0.004, 250.0


def load(rec):
    with open(os.path.join(DATA, f"kuka_{rec}_axes23.csv")) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def lowpass(x, fc):
    w = math.tan(math.pi * fc / FS)
    k, q = w * w, math.sqrt(2.0)
    a0 = 1 + q * w + k
    b0, b1, b2 = k / a0, 2 * k / a0, k / a0
    a1, a2 = 2 * (k - 1) / a0, (1 - q * w + k) / a0
    y, x1, x2, y1, y2 = [], x[0], x[0], x[0], x[0]
    for v in x:
        o = b0 * v + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2
        x2, x1, y2, y1 = x1, v, y1, o
        y.append(o)
    return y


def filtfilt(x, fc):
    return lowpass(lowpass(x, fc)[::-1], fc)[::-1]


def diff(x):
    n = len(x)
    return [(x[min(i + 1, n - 1)] - x[max(i - 1, 0)]) / ((min(i + 1, n - 1) - max(i - 1, 0)) * H) for i in range(n)]


def lstsq(cols, y):
    """Least squares by modified Gram-Schmidt; returns (coefficients, residual rms)."""
    m = len(cols)
    q = [list(c) for c in cols]
    r = [[0.0] * m for _ in range(m)]
    for j in range(m):
        for i in range(j):
            r[i][j] = sum(a * b for a, b in zip(q[i], q[j]))
            q[j] = [a - r[i][j] * b for a, b in zip(q[j], q[i])]
        r[j][j] = math.sqrt(sum(a * a for a in q[j]))
        q[j] = [a / r[j][j] for a in q[j]]
    qty = [sum(a * b for a, b in zip(q[j], y)) for j in range(m)]
    x = [0.0] * m
    for j in reversed(range(m)):
        x[j] = (qty[j] - sum(r[j][k] * x[k] for k in range(j + 1, m))) / r[j][j]
    res = [yi - sum(x[j] * cols[j][i] for j in range(m)) for i, yi in enumerate(y)]
    return x, math.sqrt(sum(v * v for v in res) / len(y))


def jackknife_half(cols, y, statistic):
    """Half-width of the delete-one-block jackknife 95 % interval of statistic(coefficients):
    10 blocks of equal length, t_{0.975, 9} sqrt(9/10 sum (s_j - s)^2)."""
    n = len(y)
    whole = statistic(lstsq(cols, y)[0])
    blocks = []
    for j in range(10):
        keep_j = [i for i in range(n) if not j * n // 10 <= i < (j + 1) * n // 10]
        xj, _ = lstsq([[c[i] for i in keep_j] for c in cols], [y[i] for i in keep_j])
        blocks.append(statistic(xj))
    return 2.262 * math.sqrt(0.9 * sum((b - whole) ** 2 for b in blocks))


GRAVITY_ROWS = []
ZERO_ROWS = []
print("| axis | rec. | q range (deg) | fit % g sin q | fit % g sin q + c | c (N m, link) | residual RMS with c (N m) | fit % a sin q + b cos q | J (kg m^2) with c |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for axis in (2, 3):
    for rec in "ABC":
        d = load(rec)
        eta = GEAR[axis]
        q = [math.radians(v) for v in d[f"act_pos_se_deg_{axis}"]]
        qm = [math.radians(v) for v in d[f"act_pos_mot_deg_{axis}"]]
        tau = filtfilt([v * eta for v in d[f"act_torque_abs_nm_{axis}"]], 20.0)
        v = diff(filtfilt(qm, 20.0))
        a = diff(v)
        keep = slice(25, -25)
        y = tau[keep]
        vk, qk = v[keep], q[keep]
        base = [a[keep], vk, [math.tanh(F_B[axis] * s) for s in vk], [math.tanh(100.0 * s) for s in vk]]
        sin_q = [math.sin(x) for x in qk]
        mean = sum(y) / len(y)
        spread = math.sqrt(sum((t - mean) ** 2 for t in y) / len(y))
        fit = lambda rms: 100.0 * (1.0 - rms / spread)
        _, r0 = lstsq(base + [sin_q], y)
        x1, r1 = lstsq(base + [sin_q, [1.0] * len(y)], y)
        _, r2 = lstsq(base + [sin_q, [math.cos(x) for x in qk]], y)
        span = math.degrees(max(q) - min(q))
        print(f"| {axis} | {rec} | {span:.1f} | {fit(r0):.1f} | {fit(r1):.1f} | {x1[-1]:.0f} | {r1:.0f} | {fit(r2):.1f} | {x1[0]:.0f} |")
        half = jackknife_half(base + [sin_q, [1.0] * len(y)], y, lambda x: x[-2])
        GRAVITY_ROWS.append(f"| {axis} | {rec} | {x1[-2]:.0f} | [{x1[-2] - half:.0f}, {x1[-2] + half:.0f}] |")
        # A gravity of its own zero, a sin q + b cos q + c = g sin(q - q_h) + c, and then the other
        # axis's terms: its acceleration (alone and times cos, sin of axis 3's angle), its velocity
        # squared times sin, cos of axis 3's angle, and the gravity of the absolute angle q2 + q3.
        cos_q = [math.cos(x) for x in qk]
        x3, r3 = lstsq(base + [sin_q, cos_q, [1.0] * len(y)], y)
        zero = lambda x: math.degrees(math.atan2(-x[-2], x[-3]))
        q_h, q_h_half = zero(x3), jackknife_half(base + [sin_q, cos_q, [1.0] * len(y)], y, zero)
        other = 5 - axis
        qo = filtfilt([math.radians(v) for v in d[f"act_pos_mot_deg_{other}"]], 20.0)
        vo = diff(qo)
        ao = diff(vo)
        elbow = [math.radians(v) for v in d["act_pos_se_deg_3"]][keep]
        shoulder_plus_elbow = [math.radians(u + w) for u, w in zip(d["act_pos_se_deg_2"], d["act_pos_se_deg_3"])][keep]
        ak, vok = ao[keep], vo[keep]
        coupling = [ak, [u * math.cos(e) for u, e in zip(ak, elbow)], [u * math.sin(e) for u, e in zip(ak, elbow)],
                    [u * u * math.sin(e) for u, e in zip(vok, elbow)], [u * u * math.cos(e) for u, e in zip(vok, elbow)],
                    [math.sin(x) for x in shoulder_plus_elbow], [math.cos(x) for x in shoulder_plus_elbow]]
        _, r4 = lstsq(base + [sin_q, cos_q, [1.0] * len(y)] + coupling, y)
        ZERO_ROWS.append(f"| {axis} | {rec} | {fit(r1):.1f} | {fit(r3):.1f} | {q_h:.1f} | [{q_h - q_h_half:.1f}, "
                         f"{q_h + q_h_half:.1f}] | {math.hypot(x3[-3], x3[-2]):.0f} | {x3[-1]:.0f} | {fit(r4):.1f} |")
print()
print("| axis | rec. | g (N m) in g sin q + c | jackknife 95 % (10 blocks) |")
print("| --- | --- | --- | --- |")
for line in GRAVITY_ROWS:
    print(line)
print()
print("| axis | rec. | fit % g sin q + c | fit % a sin q + b cos q + c | gravity zero q_h (deg) | jackknife 95 % (10 blocks) | amplitude g (N m) | c (N m) | fit % with the other axis's terms |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for line in ZERO_ROWS:
    print(line)
