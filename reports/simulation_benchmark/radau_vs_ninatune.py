#!/usr/bin/python3
"""The Section 6.2 closed loop (two-link arm of Table 1, NINA with the Table 2 gains, the 10 s
sinusoid) in scipy's solve_ivp(Radau) beside `ninatune simulate` (CVODE), side by side in one
invocation, and the ratio of their times.

The right-hand side here is an independent numpy transcription of the same equations
(DESIGN.md sections 2-3): the plant with the physical spring sign, the NINA law (7), (18),
(27), (29)-(30), (36) on both sides of the cascade and the inverse map (51); no torque
limits, so no saturation and no conditional integration. Both integrators run at rtol 1e-6,
atol 1e-8 with output every 1 ms. That they solve the same problem is checked on the states
at the end: the load and motor angles of the two runs must agree to 1e-4 rad.

Usage (from the repository root, after building; /usr/bin/python3 has scipy):
    /usr/bin/python3 reports/simulation_benchmark/radau_vs_ninatune.py [--repeats N]
        [--binary build/src/app/ninatune]

Times: each repetition runs Radau, then `ninatune simulate`, then the same simulation in
the benchmark `BM_Section6Continuous_CVODE` (tests/bench/section6_bench.cc, skipped when
the benchmark executable is missing); the figures are medians. The ratios: by CPU time, the
robust one when other jobs load the machine (Radau: the Python process's CPU time; ninatune:
the benchmark's CPU time per simulation, and the CPU time of the whole `simulate` process,
i.e. with start-up, loading and writing the 10k-row trace, an upper bound), and by wall
time (Radau's over the simulation wall time `simulate` prints).
"""
import argparse
import csv
import json
import math
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
import yaml
from scipy.integrate import solve_ivp

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
PLANT = "configs/plants/two_link_table1.yaml"
GAINS = "configs/gains/two_link_table2.yaml"
SCENARIO = "configs/scenarios/section6_sinusoid.yaml"
GRAVITY = 9.81


def load(path):
    with open(os.path.join(ROOT, path)) as f:
        return yaml.safe_load(f)


def make_rhs(plant, gains, scenario):
    p = plant["plant"]["parameters"]
    assert plant["plant"].get("link_inertia", "point_mass") == "point_mass"
    m1, m2, l1, d1, d2 = p["m_1"], p["m_2"], p["l_1"], p["d_1"], p["d_2"]
    jm = np.array([p["J_1"], p["J_2"]])
    bm = np.array([p["f_d1"], p["f_d2"]])
    ks = np.array([p["k_s1"], p["k_s2"]])
    kd = np.array([p["k_d1"], p["k_d2"]])
    c = gains["controller"]
    assert c["type"] == "nina" and not c.get("load_torque_limit") and not c.get("motor_torque_limit")
    subsystems = {s["name"]: s for s in c["subsystems"]}

    def side(prefix):
        rows = [subsystems[f"{prefix}_{j + 1}"] for j in range(2)]
        return {k: np.array([float(r[k]) for r in rows]) for k in ("theta_s", "K", "A", "B", "Lambda")}

    load_g, motor_g = side("load"), side("motor")
    map_ks = np.array([m["k_s"] for m in c["inverse_map"]])
    map_kd = np.array([m["k_d"] for m in c["inverse_map"]])
    refs = scenario["scenario"]["reference"]
    assert all(r["type"] == "sinusoid" for r in refs)
    offset = np.array([r["offset"] for r in refs])
    amp = np.array([r["amplitude"] for r in refs])
    w = np.array([r["angular_frequency"] for r in refs])
    phase = np.array([r["phase"] for r in refs])
    coupling = m2 * l1 * d2

    def nina(g, e, e_dot, w_hat, fs_hat):
        xi = g["Lambda"] * e + e_dot
        sigma = xi / (g["theta_s"] + np.abs(xi))
        tau = g["K"] * xi + fs_hat + w_hat * sigma
        leak = g["A"] * xi * xi
        return tau, -leak * w_hat + g["B"] * sigma * xi, -leak * fs_hat + g["B"] * xi

    def controller(t, x):
        q, qm, qd, qmd = x[0:2], x[2:4], x[4:6], x[6:8]
        arg = w * t + phase
        r, r_dot = offset + amp * np.sin(arg), amp * w * np.cos(arg)
        tau_alpha, wl_dot, fl_dot = nina(load_g, r - q, r_dot - qd, x[8:12:2], x[9:12:2])
        beta = x[16:18]
        beta_dot = -(map_ks / map_kd) * beta + (tau_alpha + map_ks * q) / map_kd + qd  # Eq. (51)
        tau_m, wm_dot, fm_dot = nina(motor_g, beta - qm, beta_dot - qmd, x[12:16:2], x[13:16:2])
        return tau_alpha, tau_m, beta_dot, (wl_dot, fl_dot, wm_dot, fm_dot)

    def rhs(t, x):
        q, qm, qd, qmd = x[0:2], x[2:4], x[4:6], x[6:8]
        _, tau_m, beta_dot, (wl_dot, fl_dot, wm_dot, fm_dot) = controller(t, x)
        c2, s2 = math.cos(q[1]), math.sin(q[1])
        m11 = m1 * d1 * d1 + m2 * (l1 * l1 + d2 * d2) + 2 * coupling * c2
        m12 = m2 * d2 * d2 + coupling * c2
        m22 = m2 * d2 * d2
        c1, c12 = math.cos(q[0]), math.cos(q[0] + q[1])
        h1 = -coupling * s2 * (2 * qd[0] * qd[1] + qd[1] * qd[1]) + (m1 * d1 + m2 * l1) * GRAVITY * c1 \
            + m2 * d2 * GRAVITY * c12
        h2 = coupling * s2 * qd[0] * qd[0] + m2 * d2 * GRAVITY * c12
        tau_e = ks * (qm - q) + kd * (qmd - qd)
        b1, b2 = tau_e[0] - h1, tau_e[1] - h2
        det = m11 * m22 - m12 * m12
        qdd = np.array([(m22 * b1 - m12 * b2) / det, (m11 * b2 - m12 * b1) / det])
        qmdd = (tau_m - bm * qmd - tau_e) / jm
        dx = np.empty(18)
        dx[0:2], dx[2:4], dx[4:6], dx[6:8] = qd, qmd, qdd, qmdd
        dx[8:12:2], dx[9:12:2], dx[12:16:2], dx[13:16:2] = wl_dot, fl_dot, wm_dot, fm_dot
        dx[16:18] = beta_dot
        return dx

    def initial_state():
        x = np.zeros(18)  # at rest at q = qm = 0, estimates W_hat(0) = F_hat_s(0) = 0
        for name, j, idx in (("load", 0, 8), ("load", 1, 10), ("motor", 0, 12), ("motor", 1, 14)):
            s = subsystems[f"{name}_{j + 1}"]
            x[idx], x[idx + 1] = s.get("W_hat0", 0.0), s.get("F_hat0", 0.0)
        tau_alpha, _, _, _ = controller(0.0, x)
        x[16:18] = x[0:2] + tau_alpha / map_ks  # beta_r(0) = alpha(0) + tau_alpha(0)/k_s
        return x

    return rhs, initial_state()


def run_radau(rhs, x0, duration, output_period):
    t_eval = np.arange(0.0, duration + 0.5 * output_period, output_period)
    t_eval[-1] = duration
    cpu0, wall0 = time.process_time(), time.perf_counter()
    sol = solve_ivp(rhs, (0.0, duration), x0, method="Radau", rtol=1e-6, atol=1e-8, t_eval=t_eval)
    cpu, wall = time.process_time() - cpu0, time.perf_counter() - wall0
    if not sol.success:
        sys.exit(f"Radau failed: {sol.message}")
    return sol, cpu, wall


def run_ninatune(binary, out_dir):
    command = [binary, "simulate", "--plant", PLANT, "--gains", GAINS, "--scenario", SCENARIO,
               "--out", out_dir]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        sys.exit(f"ninatune simulate failed ({done.returncode}): {done.stderr}")
    m = re.search(r"simulated in ([0-9.]+) s wall", done.stdout)
    counts = re.search(r"integrator: (.*)", done.stdout)
    cpu = (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)
    return float(m.group(1)), cpu, counts.group(1) if counts else ""


def run_bench(bench):
    """CPU and real seconds per simulation of BM_Section6Continuous_CVODE (its median of 5)."""
    done = subprocess.run([bench, "--benchmark_filter=BM_Section6Continuous_CVODE/", "--benchmark_format=json"],
                          cwd=ROOT, capture_output=True, text=True)
    if done.returncode != 0 or not done.stdout.strip():
        sys.exit(f"{bench} failed ({done.returncode}): {done.stdout} {done.stderr}")
    row = [b for b in json.loads(done.stdout)["benchmarks"] if b.get("aggregate_name") == "median"][0]
    scale = {"ms": 1e-3, "us": 1e-6, "ns": 1e-9, "s": 1.0}[row["time_unit"]]
    return row["cpu_time"] * scale, row["real_time"] * scale


def last_trace_angles(trace_csv):
    with open(trace_csv) as f:
        rows = list(csv.DictReader(f))
    last = rows[-1]
    return float(last["t"]), np.array([float(last[k]) for k in ("load_1.q", "load_2.q", "motor_1.q", "motor_2.q")])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/src/app/ninatune"))
    parser.add_argument("--bench", default=os.path.join(ROOT, "build/tests/ninatune_bench"))
    args = parser.parse_args()
    have_bench = os.path.exists(args.bench)
    plant, gains, scenario = load(PLANT), load(GAINS), load(SCENARIO)
    duration = float(scenario["scenario"]["duration"])
    output_period = float(scenario["scenario"]["output_period"])
    rhs, x0 = make_rhs(plant, gains, scenario)
    radau_cpu, radau_wall, nt_cpu, nt_wall, bench_cpu, bench_wall = [], [], [], [], [], []
    with tempfile.TemporaryDirectory() as out_dir:
        for _ in range(args.repeats):
            sol, cpu, wall = run_radau(rhs, x0, duration, output_period)
            radau_cpu.append(cpu)
            radau_wall.append(wall)
            wall, cpu, counts = run_ninatune(args.binary, out_dir)
            nt_wall.append(wall)
            nt_cpu.append(cpu)
            if have_bench:
                cpu, wall = run_bench(args.bench)
                bench_cpu.append(cpu)
                bench_wall.append(wall)
        t_end, angles = last_trace_angles(os.path.join(out_dir, "trace.csv"))
    radau_angles = np.array([sol.y[0, -1], sol.y[1, -1], sol.y[2, -1], sol.y[3, -1]])
    difference = np.max(np.abs(angles - radau_angles))
    print(f"problem: Section 6.2, Table 2 gains, {duration:g} s, rtol 1e-6, atol 1e-8, output every "
          f"{1e3 * output_period:g} ms")
    print(f"scipy {__import__('scipy').__version__} Radau: {sol.nfev} RHS, {sol.njev} Jacobians, "
          f"{sol.nlu} LU; median of {args.repeats}: {statistics.median(radau_cpu):.3f} s CPU, "
          f"{statistics.median(radau_wall):.3f} s wall")
    print(f"ninatune simulate (CVODE): {counts}; median of {args.repeats}: "
          f"{statistics.median(nt_cpu):.4f} s CPU (whole process), "
          f"{statistics.median(nt_wall):.4f} s simulation wall")
    if have_bench:
        print(f"ninatune_bench BM_Section6Continuous_CVODE (median of 5), median of {args.repeats}: "
              f"{statistics.median(bench_cpu):.4f} s CPU, {statistics.median(bench_wall):.4f} s wall per simulation")
    print(f"same problem: max |angle difference| at t = {t_end:g} s over load_1, load_2, motor_1, "
          f"motor_2: {difference:.2e} rad")
    rc, rw = statistics.median(radau_cpu), statistics.median(radau_wall)
    if have_bench:
        print(f"ratio Radau / ninatune (CPU, benchmark): {rc / statistics.median(bench_cpu):.1f}x")
    print(f"ratio Radau / ninatune (CPU, whole simulate process): {rc / statistics.median(nt_cpu):.1f}x")
    print(f"ratio Radau / ninatune (wall, simulation): {rw / statistics.median(nt_wall):.1f}x")
    if difference > 1e-4:
        sys.exit("the two runs disagree: not the same problem")


if __name__ == "__main__":
    main()
