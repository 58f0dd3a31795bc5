#!/usr/bin/python3
"""The exported rig controller, built as a shared library and driven from Python's ctypes
over a simulated trace's own columns, returns the trace's motor_1.tau at every sample.

`ninatune simulate --mode sampled` runs the shipped rig gains on the encoder-only ramp swing
(configs/scenarios/section7_ramp_swing_encoders.yaml: velocities by backward differences, as
nina_step forms them; output period = T_c, so every sample is a row). Each row's load_1.q,
motor_1.q, load_1.ref, load_1.ref_dot and load_1.ref_ddot go into nina_step, and its output
must be the row's motor_1.tau.

Tolerance: 1e-9 relative, as the in-process replay (c_controller_replay_test.cc). The
trace writes every number so that it reads back to the same double (src/io/trace_csv.h), so
the step sees exactly what the simulator's controller saw; with 10 significant digits the
velocity differences and the gear ratio turned the rounding into up to 1.5e-2 N m.
Exit 0 on success, 1 on a mismatch.
"""
import argparse
import ctypes
import os
import subprocess
import sys

import numpy as np

REL_TOL = 1e-9


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lib", required=True)
    parser.add_argument("--ninatune", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--plant", default="configs/plants/rig_2kg.yaml")
    args = parser.parse_args()

    out = os.path.join(args.work, "simulate")
    os.makedirs(args.work, exist_ok=True)
    subprocess.run([args.ninatune, "simulate", "--plant", args.plant,
                    "--gains", "configs/gains/rig_tuned.yaml",
                    "--scenario", "configs/scenarios/section7_ramp_swing_encoders.yaml",
                    "--mode", "sampled", "--out", out], check=True, stdout=subprocess.DEVNULL)
    path = os.path.join(out, "trace.csv")
    with open(path) as f:
        header = f.readline().strip().split(",")
    table = np.loadtxt(path, delimiter=",", skiprows=1)
    col = {name: table[:, i] for i, name in enumerate(header)}
    dt = np.diff(col["t"])
    if not np.allclose(dt, 1e-3, rtol=0, atol=1e-9):
        print("the trace is not at the 1 kHz sample period", file=sys.stderr)
        return 1

    lib = ctypes.CDLL(args.lib)
    lib.nina_state_size.restype = ctypes.c_size_t
    lib.nina_state_size.argtypes = []
    lib.nina_reset.argtypes = [ctypes.c_void_p]
    vec = ctypes.POINTER(ctypes.c_double)
    lib.nina_step.argtypes = [ctypes.c_void_p, vec, vec, vec, vec, vec, vec]
    lib.nina_step.restype = ctypes.c_int
    state = (ctypes.c_double * (lib.nina_state_size() // ctypes.sizeof(ctypes.c_double)))()
    lib.nina_reset(state)

    one = ctypes.c_double * 1
    q_load, q_motor, ref, ref_dot, ref_ddot, tau = one(), one(), one(), one(), one(), one()
    expected = col["motor_1.tau"]
    worst, worst_k = 0.0, 0
    failures = 0
    for k in range(len(expected)):
        q_load[0] = col["load_1.q"][k]
        q_motor[0] = col["motor_1.q"][k]
        ref[0] = col["load_1.ref"][k]
        ref_dot[0] = col["load_1.ref_dot"][k]
        ref_ddot[0] = col["load_1.ref_ddot"][k]
        status = lib.nina_step(state, q_load, q_motor, ref, ref_dot, ref_ddot, tau)
        if status != 0:
            print(f"t = {col['t'][k]:.3f} s: nina_step refused the sample ({status})",
                  file=sys.stderr)
            return 1
        error = abs(tau[0] - expected[k])
        if error > worst:
            worst, worst_k = error, k
        if not error <= REL_TOL * abs(expected[k]):
            if failures < 5:
                print(f"t = {col['t'][k]:.3f} s: nina_step {tau[0]:.10g}, trace {expected[k]:.10g}",
                      file=sys.stderr)
            failures += 1
    saturated = int(np.sum(col["motor_1.saturated"]))
    print(f"{len(expected)} samples ({saturated} at the torque limit), largest |difference| "
          f"{worst:.3g} N m at t = {col['t'][worst_k]:.3f} s, {failures} beyond the tolerance")
    if saturated == 0:
        print("the run never reaches the torque limit: the test would not see the limit logic",
              file=sys.stderr)
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
