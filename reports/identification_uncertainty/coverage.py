#!/usr/bin/python3
"""Coverage of the output error's 95 % intervals on synthetic logs with an unmodelled effect.

For every replicate (seed), `ninatune synth-log` simulates the 2 kg truth rig
(configs/identification/rig_2kg_truth.yaml) under the estimation multisine with quantised
encoders, a noisy torque sensor and the unmodelled effect of the case (identification/
synthetic_log.h: `unmodelled: {load_coulomb, cogging_amplitude, cogging_periods}`), and
`ninatune identify` fits it with its default settings (`uncertainty: hac`). The plant file's
`identification.uncertainty.sigma_over_white` gives the white-residual sigma beside the HAC
one, so both intervals come from one fit: HAC = the printed 95 % interval; white = the same
centre with sigma / ratio (for the positive parameters exp(log p +- 1.96 sigma_z), as the fit
makes them). A parameter counts as covered when its interval holds the truth.

Each log's set point is SET_POINT (0.6 rad) plus a uniform draw in +- 0.01 rad from its seed
(`--set-point-spread`). Without it every seed ran the same trajectory: the excitation is
deterministic and its controller acts on the quantised, noise-free motor encoder, so the seed
changed only the torque sensor's noise (and the cogging / ripple phases), and every log of
every replicate carried the same encoder quantisation error. Its effect on the fit (k_s
+0.017 %, ~2 single-log sigmas) is an error common to every log of that trajectory, and with
three such logs (the same error three times, the sigma sqrt(3) smaller) k_s and q_load_offset
were never covered. `--same-set-point` puts the logs of a replicate at one set point drawn
from the replicate's first seed (one experiment repeated on one rig): their common
quantisation error is not covered either. A different set point gives a different
quantisation error (recordings decorrelate once their set points differ by ~1e-5 rad, a tenth
of a load-encoder count); the mean error over set points is small but not zero (60 three-log
replicates: k_s +0.0019 +- 0.0004 %, J_load +0.0024 +- 0.00065 %).

With `--logs C` (C >= 2) every replicate is C logs, each with its own seed (so its own
cogging / ripple phase and noise: seeds first_seed + C r .. first_seed + C r + C - 1), fitted
jointly by one `identify` with C `--log`s; its default `uncertainty: hac_and_logs` then makes
each interval the wider of the HAC one and the cluster-robust one over the logs
(t sigma_logs, t at each parameter's Bell-McCaffrey degrees of freedom). The table then gives
the printed (combined) intervals' coverage, the HAC ones' (the same centre with the HAC
sigma, from the plant file's sigma_logs_over_hac and the per-parameter logs_t_quantiles, or
logs_t_quantile at C - 1 for plant files without them), the white ones', and the median
sigma_logs / sigma_hac.

    /usr/bin/python3 reports/identification_uncertainty/coverage.py [--bin build/src/app/ninatune]
        [--replicates 40] [--case cogging_1mNm ...] [--duration 6] [--logs 1] [--values]
        [--set-point-spread 0.01] [--same-set-point] [--durations 6,6,1.5] [--jackknife 5]

`--durations` gives each log its own length (logs of unequal information; it sets --logs).
`--jackknife K` runs `identify --jackknife K` (identification/jackknife.h; one log per
replicate): the printed interval is then the hull of the HAC one and the jackknife's; the
table gives its coverage, the jackknife's alone (the plant file's
identification.jackknife.intervals_95) and the HAC one's (the printed sigma over the
jackknife's sigma_factor, as the fit makes the interval).

Prints one markdown table row per case and parameter group; exits 0.
"""
import argparse
import math
import os
import random
import re
import subprocess
import sys
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
SET_POINT = 0.6  # rad, the centre of every log's set point
TRUTH = {"J_load": 1.25, "b_load": 0.08, "g_load": 16.5, "k_s": 850.0, "k_d": 1.8,
         "J_motor": 5.2e-4, "b_motor": 3.0e-4, "tau_c_motor": 0.012,
         "tau_sensor_offset": 0.15, "q_load_offset": 0.0}
OFFSETS = {"tau_sensor_offset", "q_load_offset"}
CASES = {
    "none": "",
    "cogging_0.5mNm": "  unmodelled: {cogging_amplitude: 0.0005, cogging_periods: 48}",
    "cogging_1mNm": "  unmodelled: {cogging_amplitude: 0.001, cogging_periods: 48}",
    "cogging_2mNm": "  unmodelled: {cogging_amplitude: 0.002, cogging_periods: 48}",
    "ripple_20urad": "  unmodelled: {q_load_ripple: 2.0e-5, q_load_ripple_periods: 512}",
    "ripple_50urad": "  unmodelled: {q_load_ripple: 5.0e-5, q_load_ripple_periods: 512}",
    "load_coulomb_5mNm": "  unmodelled: {load_coulomb: 0.005}",
    "load_coulomb_20mNm": "  unmodelled: {load_coulomb: 0.02}",
}


def set_point(seed, spread):
    """The log's set point (rad): SET_POINT plus a uniform draw in +- spread from the seed."""
    return SET_POINT + random.Random(seed).uniform(-spread, spread)


def synth_log(binary, work, case, seed, point_seed, duration, name, spread):
    spec = os.path.join(work, "excitation.yaml")
    with open(spec, "w") as f:
        f.write(f"""excitation:
  duration: {duration}
  set_point: {set_point(point_seed, spread)!r}
  ramp_time: 1.0
  substeps: 4
  signal: {{type: multisine, amplitude: 0.3, f_min: 0.2, f_max: 15.0, num_tones: 30}}
  sensors: {{load_encoder_counts: 65536, motor_encoder_counts: 4096, torque_sensor_std: 0.05,
            torque_sensor_offset: 0.15}}
{CASES[case]}
""")
    log = os.path.join(work, name)
    subprocess.run([binary, "synth-log", "--plant", os.path.join(ROOT, "configs/identification/rig_2kg_truth.yaml"),
                    "--excitation", spec, "--out", log, "--seed", str(seed)], check=True,
                   stdout=subprocess.DEVNULL)
    return log


def flow_map(text, key):
    m = re.search(key + r": \{([^}]*)\}", text)
    out = {}
    if m:
        for item in m.group(1).split(","):
            k, v = item.split(":")
            out[k.strip()] = float(v)
    return out


def jackknife_intervals(text):
    """The plant file's identification.jackknife.intervals_95 ({} without the jackknife)."""
    block = re.search(r"\n\s+intervals_95:\n((?:\s+\w+: \[\S+, \S+\]\n)+)", text)
    out = {}
    if block:
        for m in re.finditer(r"(\w+): \[(\S+), (\S+)\]", block.group(1)):
            out[m.group(1)] = (float(m.group(2)), float(m.group(3)))
    return out


def run_replicate(binary, work, case, seeds, point_seeds, durations, spread, jackknife=0):
    """Fits the logs of `seeds` (of `durations` s, set points drawn from `point_seeds`) jointly:
    (printed rows, sigma_over_white, sigma_logs_over_hac, t, the jackknife's intervals)."""
    logs = [synth_log(binary, work, case, seed, point_seed, duration, f"log{i}.csv", spread)
            for i, (seed, point_seed, duration) in enumerate(zip(seeds, point_seeds, durations))]
    plant = os.path.join(work, "plant.yaml")
    command = [binary, "identify", "--model", "rig", "--out", plant]
    if jackknife:
        command += ["--jackknife", str(jackknife), "--threads", "1"]
    for log in logs:
        command += ["--log", log]
    out = subprocess.run(command, capture_output=True, text=True)
    if out.returncode != 0 or not os.path.exists(plant):
        return None
    rows = {}
    for line in out.stdout.splitlines():
        m = re.match(r"^(\w+)\s+(\S+)\s+(\S+)\s+\[(\S+), (\S+)\]$", line.strip())
        if m and m.group(1) in TRUTH:
            rows[m.group(1)] = [float(m.group(i)) for i in range(2, 6)]
    text = open(plant).read()
    ratio = flow_map(text, "sigma_over_white")
    logs_ratio = flow_map(text, "sigma_logs_over_hac")
    m = re.search(r"logs_t_quantile: (\S+?),", text)
    t = float(m.group(1)) if m else None
    # Per parameter (Bell-McCaffrey degrees of freedom) where the plant file has them.
    per_t = flow_map(text, "logs_t_quantiles")
    t = {k: per_t.get(k, t) for k in TRUTH} if t is not None else None
    jack = jackknife_intervals(text)
    # The HAC sigma behind a jackknife-widened one: the printed sigma over its factor.
    jack_block = text[text.find("\n    jackknife:"):] if "\n    jackknife:" in text else ""
    for m in re.finditer(r"(\w+): \{interval: \[\S+, \S+\], sigma_factor: (\S+)\}", jack_block):
        jack.setdefault("sigma_factor", {})[m.group(1)] = float(m.group(2))
    os.remove(plant)
    return rows, ratio, logs_ratio, t, jack


def hac_sigma(sigma, logs_ratio, t):
    """The HAC sigma behind a printed one that is max(sigma_hac, t sigma_logs / 1.96)."""
    if logs_ratio is None or t is None:
        return sigma
    return sigma / max(1.0, t * logs_ratio / 1.96)


def interval(name, value, s):
    """The 95 % interval with 1-sigma s, as the fit makes it."""
    if name in OFFSETS:
        return value - 1.96 * s, value + 1.96 * s
    sz = s / value
    return value * math.exp(-1.96 * sz), value * math.exp(1.96 * sz)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin", default=os.path.join(ROOT, "build/src/app/ninatune"))
    parser.add_argument("--replicates", type=int, default=40)
    parser.add_argument("--case", action="append", choices=sorted(CASES))
    parser.add_argument("--duration", type=float, default=6.0)
    parser.add_argument("--first-seed", type=int, default=1000)
    parser.add_argument("--logs", type=int, default=1,
                        help="logs per replicate, each with its own seed, fitted jointly")
    parser.add_argument("--set-point-spread", type=float, default=0.01,
                        help="rad: each log's set point is SET_POINT + U(-s, s) from its seed (0: "
                             "every log at SET_POINT, one trajectory and one quantisation error for "
                             "all seeds)")
    parser.add_argument("--same-set-point", action="store_true",
                        help="every log of a replicate at one set point, drawn from the "
                             "replicate's first seed (one experiment repeated on one rig)")
    parser.add_argument("--durations", type=str, default=None,
                        help="comma-separated duration of each log (s), e.g. 6,6,1.5: logs of "
                             "unequal length; sets --logs to their number")
    parser.add_argument("--jackknife", type=int, default=0,
                        help="identify --jackknife K (one log only): the table gives the printed "
                             "intervals' coverage (the hull of the HAC and the jackknife's), the "
                             "jackknife's alone and the HAC ones'")
    parser.add_argument("--values", action="store_true",
                        help="print every replicate's estimates and sigmas on stderr")
    args = parser.parse_args()
    if args.durations is not None:
        durations = [float(d) for d in args.durations.split(",")]
        if not durations or min(durations) <= 0.0:
            parser.error("--durations must be positive seconds, comma-separated")
        args.logs = len(durations)
    else:
        durations = [args.duration] * args.logs
    if args.logs < 1:
        parser.error("--logs must be at least 1")
    if args.jackknife and args.logs != 1:
        parser.error("--jackknife takes one log per replicate")
    cases = args.case or ["none", "ripple_50urad", "cogging_1mNm", "load_coulomb_5mNm"]
    if args.jackknife:
        print(f"| case | replicates | printed (HAC and jackknife K = {args.jackknife}) coverage % | "
              "jackknife coverage % | HAC coverage % | printed covered per parameter | "
              "jackknife covered per parameter | HAC covered per parameter | median sigma printed / HAC |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    elif args.logs == 1:
        print("| case | replicates | HAC coverage % (pooled) | white coverage % (pooled) | "
              "HAC covered per parameter | white covered per parameter | median sigma HAC / white |")
        print("| --- | --- | --- | --- | --- | --- | --- |")
    else:
        print(f"| case | replicates of {args.logs} logs | printed (hac_and_logs) coverage % | "
              "HAC coverage % | white coverage % | printed covered per parameter | "
              "HAC covered per parameter | median sigma_logs / sigma_hac | median sigma HAC / white |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    with tempfile.TemporaryDirectory() as work:
        for case in cases:
            printed = {k: 0 for k in TRUTH}
            hac = {k: 0 for k in TRUTH}
            white = {k: 0 for k in TRUTH}
            jackknifed = {k: 0 for k in TRUTH}
            ratios, logs_ratios = [], []
            done = 0
            for r in range(args.replicates):
                seeds = [args.first_seed + args.logs * r + i for i in range(args.logs)]
                point_seeds = [seeds[0]] * len(seeds) if args.same_set_point else seeds
                result = run_replicate(args.bin, work, case, seeds, point_seeds, durations,
                                       args.set_point_spread, args.jackknife)
                if result is None:
                    print(f"# {case} seeds {seeds}: identify failed", file=sys.stderr)
                    continue
                rows, ratio, logs_ratio, t, jack = result
                done += 1
                if args.values:
                    print(f"# {case} seeds {seeds}: " +
                          " ".join(f"{k} {rows[k][0]:.6g} +- {rows[k][1]:.2g}" for k in TRUTH),
                          file=sys.stderr)
                for name, truth in TRUTH.items():
                    value, sigma, lo, hi = rows[name]
                    printed[name] += lo <= truth <= hi
                    if args.jackknife:
                        jl, jh = jack.get(name, (lo, hi))
                        jackknifed[name] += jl <= truth <= jh
                        widening = jack.get("sigma_factor", {}).get(name, 1.0)
                        hl, hh = interval(name, value, sigma / widening)
                        hac[name] += hl <= truth <= hh
                        ratios.append(widening)
                        continue
                    s_hac = hac_sigma(sigma, logs_ratio.get(name), None if t is None else t[name])
                    hl, hh = (lo, hi) if t is None else interval(name, value, s_hac)
                    hac[name] += hl <= truth <= hh
                    wl, wh = interval(name, value, s_hac / ratio.get(name, 1.0))
                    white[name] += wl <= truth <= wh
                    ratios.append(ratio.get(name, 1.0))
                    if name in logs_ratio:
                        logs_ratios.append(logs_ratio[name])
            n = max(done * len(TRUTH), 1)
            median = lambda v: sorted(v)[len(v) // 2] if v else float("nan")
            per = lambda d: ", ".join(f"{k} {v}" for k, v in d.items())
            pct = lambda d: f"{100.0 * sum(d.values()) / n:.1f}"
            if args.jackknife:
                print(f"| {case} | {done} | {pct(printed)} | {pct(jackknifed)} | {pct(hac)} | "
                      f"{per(printed)} | {per(jackknifed)} | {per(hac)} | {median(ratios):.2f} |",
                      flush=True)
            elif args.logs == 1:
                print(f"| {case} | {done} | {pct(hac)} | {pct(white)} | {per(hac)} | {per(white)} | "
                      f"{median(ratios):.2f} |", flush=True)
            else:
                print(f"| {case} | {done} | {pct(printed)} | {pct(hac)} | {pct(white)} | "
                      f"{per(printed)} | {per(hac)} | {median(logs_ratios):.2f} | "
                      f"{median(ratios):.2f} |", flush=True)


if __name__ == "__main__":
    main()
