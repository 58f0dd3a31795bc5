#!/usr/bin/python3
"""The report of `ninatune run`: DIR/report/index.html, its Markdown twin report.md
and the PNG figures beside them, from what the pipeline's stages wrote.

    /usr/bin/python3 reports/render_report.py --run DIR --pipeline P.yaml --out OUT

Reads DIR/identify/{identify.json,*_validation.csv,stage.json},
DIR/{identify,tune,verify}/numerical_outcomes.json (the "Numerical outcomes" section),
DIR/tune/{tune.json,history.jsonl,trace_start.csv,trace_tuned.csv},
DIR/verify/verification.json and DIR/export/{export.json,...}; writes into OUT (the report
stage's work directory, renamed to DIR/report/ by `ninatune run`). The HTML is
self-contained text (inline CSS, no scripts, no network): every figure is an
<img src="name.png"> beside it, every other link points into DIR. A missing input is an
error (exit 1), never a silently shorter report.
The page opens with the answer (section "The answer"): whether the gains may be deployed (the
verification's verdict), the deployable gains, the controller rate they were verified at and
the largest safe period the verification found, how well they track (the largest load error
after t_M1 of every verification run against the paper's Section 7 experiment, 0.25 deg, and
the peak motor torque of the tuned trace) and what to do next; the numbers behind it follow.
The figures are drawn by reports/report_figures.py.
Use /usr/bin/python3: it has Debian's matplotlib and PyYAML (python3-yaml).
"""
import argparse
import html
import json
import math
import os
import sys

import yaml

from report_figures import (figure_convergence, figure_correlation, figure_traces,
                            figure_validation, read_csv)

STAGES = ["identify", "tune", "verify", "export"]
PAPER_MAX_ERROR_DEG = 0.25  # the paper's Section 7 rig experiment: largest tracking error


def load_json(path):
    with open(path) as f:
        return json.load(f)


def solve_cost(solve):
    """", cost a -> b" of one Ceres solve record ("re-weighted" for a re-solve, whose weights
    are the noise levels from the previous residuals; a cost Ceres could not evaluate is null);
    empty for a record written before the costs were recorded."""
    if "initial_cost" not in solve:
        return ""
    def cost(c):
        return "not evaluable" if c is None else fmt(c)
    weights = "re-weighted " if solve.get("weights") == "residuals" else ""
    return f", {weights}cost {cost(solve['initial_cost'])} -> {cost(solve['final_cost'])}"


def fmt(x, digits=5):
    if x is None:
        return "-"
    if isinstance(x, bool):
        return "yes" if x else "NO"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        if math.isnan(x):
            return "nan"
        return f"{x:.{digits}g}"
    return str(x)


class Report:
    """Builds the HTML and the Markdown side by side."""

    def __init__(self):
        self.html = []
        self.md = []

    def heading(self, text, level=2):
        self.html.append(f"<h{level}>{html.escape(text)}</h{level}>")
        self.md.append("#" * level + " " + text + "\n")

    def para(self, text, element_id=None, cls=None):
        attrs = (f' id="{element_id}"' if element_id else "") + (f' class="{cls}"' if cls else "")
        self.html.append(f"<p{attrs}>{html.escape(text)}</p>")
        self.md.append(("**" + text + "**" if cls else text) + "\n")

    def open_block(self, element_id):
        self.html.append(f'<section id="{element_id}">')

    def close_block(self):
        self.html.append("</section>")

    def bullets(self, items):
        if not items:
            return
        self.html.append("<ul>" + "".join(f"<li>{html.escape(i)}</li>" for i in items) + "</ul>")
        self.md.append("\n".join(f"- {i}" for i in items) + "\n")

    def table(self, header, rows, classes=None, element_id=None):
        attr_id = f' id="{element_id}"' if element_id else ""
        h = [f"<table{attr_id}><thead><tr>" + "".join(f"<th>{html.escape(c)}</th>" for c in header) +
             "</tr></thead><tbody>"]
        for r, row in enumerate(rows):
            cells = []
            for c, cell in enumerate(row):
                cls = classes[r][c] if classes else ""
                attr = f' class="{cls}"' if cls else ""
                cells.append(f"<td{attr}>{html.escape(fmt(cell))}</td>")
            h.append("<tr>" + "".join(cells) + "</tr>")
        h.append("</tbody></table>")
        self.html.append("".join(h))
        md = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        for row in rows:
            md.append("| " + " | ".join(fmt(c).replace("|", "\\|") for c in row) + " |")
        self.md.append("\n".join(md) + "\n")

    def figure(self, name, caption):
        self.html.append(f'<figure><img src="{html.escape(name)}" alt="{html.escape(caption)}">'
                         f"<figcaption>{html.escape(caption)}</figcaption></figure>")
        self.md.append(f"![{caption}]({name})\n")

    def link(self, text, href):
        self.html.append(f'<p><a href="{html.escape(href)}">{html.escape(text)}</a></p>')
        self.md.append(f"[{text}]({href})\n")

    def code(self, title, text):
        self.html.append(f"<details><summary>{html.escape(title)}</summary>"
                         f"<pre>{html.escape(text)}</pre></details>")
        self.md.append(f"<details><summary>{title}</summary>\n\n```\n{text}\n```\n\n</details>\n")


CSS = """
body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:0.6em 0 1.2em}th,td{border:1px solid #bbb;padding:3px 8px;
text-align:right;font-size:13px}th{background:#eee}td:first-child{text-align:left}
img{max-width:100%;border:1px solid #ddd}figure{margin:1em 0}figcaption{font-size:13px;color:#555}
pre{background:#f6f6f6;padding:8px;overflow-x:auto;font-size:12px}.bad{background:#f8c0c0}
.good{background:#c8efc8}.hi{background:#ffe3a0}h2{border-bottom:1px solid #ccc;margin-top:1.6em}
#answer{border:2px solid #888;padding:0.2em 1em 0.6em;margin:0.8em 0 1.6em}#answer h2{margin-top:0.4em}
#answer table{margin:0.3em 0 0.6em}p.verdict{font-size:18px;font-weight:bold;padding:6px 10px}
"""


def inverse_map_note(tune_inputs):
    """The inverse map the pipeline put into the start gains (from the identified plant)."""
    for line in tune_inputs.splitlines():
        parts = line.split()
        if parts[:1] == ["inverse_map"] and len(parts) == 3 and parts[1] != "-":
            return (f", with the inverse map of Eq. (51) from the identified plant: "
                    f"k_s = {fmt(float(parts[1]), 6)}, k_d = {fmt(float(parts[2]), 6)}")
    return ""


def identification_block(run):
    """The plant file's identification block (DESIGN.md section 9), {} when it has none."""
    with open(os.path.join(run, "identify", "plant.yaml")) as f:
        plant = yaml.safe_load(f)
    return (plant.get("plant") or {}).get("identification") or {}


def peak_abs(run, column):
    """max |column| of the tuned trace (None when the trace does not have it)."""
    trace = read_csv(os.path.join(run, "tune", "trace_tuned.csv"), {column})
    values = trace.get(column)
    return max(abs(v) for v in values) if values else None


def next_steps(verify, rate, tune, ident, errors, sample_time):
    """What to do next, from the verdict and the numbers (most important first)."""
    steps = []
    if not verify["holds"]:
        steps.append("Do not deploy: " + "; ".join(verify["reasons"]) + ". Retune with a larger "
                     "theorem2 margin or budget, or check the identified plant.")
    if not verify["sampled_checked"]:
        steps.append(f"The gains were not checked as a digital controller ({verify['sampled_note']}): "
                     "run `ninatune verify --sample-time T_c` at your controller period.")
    if rate is not None and rate.get("own_margin") is not None and rate["own_margin"] < 1:
        steps.append("The deployment period is longer than the largest safe period: run the "
                     "controller faster or retune for this rate.")
    too_large = [f"{name} ({mode})" for name, mode, e in errors
                 if e is None or e > PAPER_MAX_ERROR_DEG]
    if too_large:
        steps.append(f"Tracking error above the paper's {PAPER_MAX_ERROR_DEG:g} deg on "
                     f"{', '.join(too_large)}: retune with a larger tune.max_evals or a heavier "
                     "max_error weight.")
    if tune["failures"][1:] and sum(tune["failures"][1:]) > 0:
        steps.append(f"{sum(tune['failures'][1:])} of {tune['simulations']} tuning simulations "
                     "ended early (section 5); the result used fresh, finished runs, nothing to do "
                     "unless most failed.")
    if ident["warnings"]:
        steps.append(f"{len(ident['warnings'])} identification warning(s) (section 1): check the logs "
                     "before trusting the plant.")
    if verify["holds"] and not too_large:
        steps.append("Deploy the exported gains (section 8)" +
                     (f" at T_c = {fmt(sample_time)} s; the C controller export runs at that period."
                      if sample_time else "."))
    return steps


def answer(r, run, tune, verify, export, ident):
    """The first screen: can these gains be deployed, at what rate, how well do they track."""
    gains = load_json(os.path.join(run, "tune", "tune.json"))["tuned_gains_values"]
    with open(os.path.join(run, "tune", "gains.yaml")) as f:
        controller = yaml.safe_load(f)["controller"]
    sample_time = controller.get("sample_time")
    rate = verify.get("max_safe_sample_time_search")
    r.open_block("answer")
    r.heading("The answer")
    holds = verify["holds"]
    finished = sum(1 for x in verify["scenarios"] if x["status"] == "ok")
    r.para(("Deploy: YES. " if holds else "Deploy: NO. ") +
           (f"Theorem 2 holds on every subsystem with relative margin >= "
            f"{verify['required_relative_margin']:g}, and {finished} of {len(verify['scenarios'])} "
            "verification runs finished." if holds else "; ".join(verify["reasons"])),
           element_id="verdict", cls="verdict " + ("good" if holds else "bad"))
    fields = ["theta_s", "K", "A", "B", "Lambda"]
    im = controller.get("inverse_map") or {}
    im = im if isinstance(im, dict) else (im[0] if im else {})
    r.table(["deployable gains"] + fields,
            [[name] + [values[k] for k in fields] for name, values in gains.items()],
            element_id="deploy-gains")
    r.para(f"Inverse map of Eq. (51): k_s = {fmt(im.get('k_s'), 6)} N m/rad, "
           f"k_d = {fmt(im.get('k_d'), 6)} N m s/rad. Files: " +
           ", ".join(f["file"] for f in export["files"]) + " (section 8).")
    if sample_time:
        text = (f"Controller rate: T_c = {fmt(sample_time)} s ({1 / sample_time:.4g} Hz), the "
                "sample_time of the gains file; " +
                (f"verified as a digital controller at T_c = {fmt(verify['sample_time'])} s"
                 if verify["sampled_checked"] else "NOT verified as a digital controller") + ". ")
    else:
        text = "Controller rate: the gains have no sample_time (continuous-time only). "
    if rate is not None and rate["known"] and rate["max_safe_sample_time"] is not None:
        text += (f"Largest safe period: {fmt(rate['max_safe_sample_time'])} s "
                 f"(at least {1 / rate['max_safe_sample_time']:.4g} Hz)" +
                 (f", {rate['own_margin']:.3g}x T_c." if rate["own_margin"] is not None else "."))
    elif rate is not None:
        text += f"Largest safe period: unknown ({rate['note']})."
    else:
        text += "Largest safe period: not searched."
    r.para(text, element_id="rate")
    errors = [(x["scenario"], x["mode"], x["max_abs_load_error_deg"] if x["status"] == "ok" else None)
              for x in verify["scenarios"]]
    r.table(["verification run", "mode", "max|e| load after t_M1 (deg)",
             f"paper Section 7: {PAPER_MAX_ERROR_DEG:g} deg"],
            [[name, mode, e, "-" if e is None else ("within" if e <= PAPER_MAX_ERROR_DEG else "ABOVE")]
             for name, mode, e in errors],
            [["", "", "", "bad" if e is None or e > PAPER_MAX_ERROR_DEG else "good"]
             for _, _, e in errors], element_id="tracking")
    peak = peak_abs(run, "motor_1.tau")
    limits = (controller.get("torque_limit") or {}).get("motor")
    limit = limits[0] if isinstance(limits, list) and limits else limits
    saturates = bool(limit) and peak is not None and peak >= limit * (1 - 1e-9)
    r.para(f"Peak motor torque: {fmt(peak, 4)} N m on {tune['trace_scenario']} with the tuned gains"
           + (f" (limit {fmt(limit, 4)} N m{': the command reaches it and saturates' if saturates else ''})."
              if limit else ".") +
           " Figures in section 6.", element_id="torque")
    r.heading("What to do next", 3)
    r.bullets(next_steps(verify, rate, tune, ident, errors, sample_time))
    r.close_block()


def numerical_outcomes(r, outcomes):
    """The counts of what went wrong numerically, stage by stage."""
    r.heading("Numerical outcomes")
    r.table(["stage", "summary"], [[s, o["summary"]] for s, o in outcomes.items()])
    ident, tune, verify = outcomes["identify"], outcomes["tune"], outcomes["verify"]
    r.table(["identification fault", "count"], [[k, v] for k, v in ident["faults"].items()],
            [["", "bad" if v else ""] for v in ident["faults"].values()])
    if ident["fault_list"]:
        r.bullets([f"{f['kind']}: {f['message']}" for f in ident["fault_list"]])
    if ident["method"] == "output_error":
        r.para(f"Output error: {ident['non_finite_evaluations']} of {ident['residual_evaluations']} "
               f"residual evaluations not finite (rejected trial steps); covariance from "
               f"{ident['covariance']}; Ceres solves: " +
               "; ".join(f"{x['stage']} {x['termination']} ({x['iterations']} iterations"
                         + solve_cost(x) + ")" for x in ident["solves"]) + "." +
               (f" Driven to zero (no interval): {', '.join(ident['at_zero'])}."
                if ident["at_zero"] else ""))
    r.table(["failed tuning simulations", "count"],
            [[k, v] for k, v in tune["simulation_failures"].items()] +
            [["all (of " + str(tune["simulations"]) + " simulations)", tune["failed_simulations"]]],
            [["", "bad" if v else ""] for v in tune["simulation_failures"].values()] + [["", ""]])
    r.table(["NLopt stage stop", "count"], [[k, v] for k, v in tune["optimizer_stops"].items()])
    if tune["optimizer_stop_list"]:
        r.para("NLopt stages in order: " + "; ".join(tune["optimizer_stop_list"]) +
               f". The search stopped on {tune['stop_reason']}.")
    r.table(["failed verification simulations", "count"],
            [[k, v] for k, v in verify["failures"].items()] +
            [["all (of " + str(verify["scenario_simulations"]) + ")", verify["failed"]]],
            [["", "bad" if v else ""] for v in verify["failures"].values()] + [["", ""]])
    if verify["failed_scenarios"]:
        r.bullets([f"{x['scenario']} ({x['mode']}): {x['status']}" for x in verify["failed_scenarios"]])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", required=True, help="the pipeline's output directory DIR")
    parser.add_argument("--pipeline", required=True, help="the pipeline file")
    parser.add_argument("--out", required=True, help="where to write index.html and figures")
    args = parser.parse_args()
    run, out = args.run, args.out
    os.makedirs(out, exist_ok=True)
    rel = os.path.relpath(run, os.path.join(run, "report"))  # links from DIR/report/ into DIR

    def href(stage, name):
        return os.path.join(rel, stage, name).replace(os.sep, "/")

    ident = load_json(os.path.join(run, "identify", "identify.json"))
    tune = load_json(os.path.join(run, "tune", "tune.json"))
    verify = load_json(os.path.join(run, "verify", "verification.json"))
    export = load_json(os.path.join(run, "export", "export.json"))
    stamps = {s: load_json(os.path.join(run, s, "stage.json")) for s in STAGES}
    outcomes = {s: load_json(os.path.join(run, s, "numerical_outcomes.json"))
                for s in ("identify", "tune", "verify")}

    r = Report()
    r.heading("ninatune run report", 1)
    answer(r, run, tune, verify, export, ident)
    r.heading("Run")
    r.para(f"Pipeline file {args.pipeline}, output directory {os.path.abspath(run)}, "
           f"ninatune {stamps['identify'].get('toolkit_version', '?')}.")
    r.table(["stage", "status", "seconds", "inputs hash", "outputs"],
            [[s, stamps[s]["status"], stamps[s]["seconds"], stamps[s]["inputs_hash"],
              len(stamps[s]["outputs"].splitlines())] for s in STAGES])

    numerical_outcomes(r, outcomes)

    # --- identification -------------------------------------------------------------------
    r.heading("1. Logs and their checks")
    r.table(["role", "log", "rows", "duration (s)", "sample time (s)", "max jitter", "channels",
             "content hash"],
            [[l["role"], os.path.basename(l["path"]), l["rows"], l["duration"], l["sample_time"],
              l["max_jitter"], " ".join(l["channels"]), l["hash"]] for l in ident["logs"]])
    r.para("Checks passed on every log: " + "; ".join(ident["logs"][0]["checks"]) + ".")
    meta = ident["logs"][0]["metadata"]
    if meta:
        r.para("Metadata of the first log: " + ", ".join(f"{k} = {v}" for k, v in meta.items()))
    if ident["warnings"]:
        r.para("Warnings:")
        r.bullets(ident["warnings"])
    else:
        r.para("No excitation or data warnings.")

    r.heading("2. Identified parameters")
    oe = ident.get("output_error")
    method = ident["method"].replace("_", " ")
    if oe:
        r.para(f"Method: {method} (multiple shooting, {oe['segments']} segments), "
               f"{oe['status']} after {oe['iterations']} iterations"
               + (f", residual RMS {fmt(oe['residual_rms_sigma'])} noise sigmas (the data's noise "
                  f"levels; each solve's cost is under Numerical outcomes)"
                  if "residual_rms_sigma" in oe else "") +
               f"; {fmt(ident['seconds'], 3)} s.")
    else:
        r.para(f"Method: {method}; {fmt(ident['seconds'], 3)} s.")
    rows = []
    for p in ident["parameters"]:
        interval = "fixed" if p["fixed"] else (
            f"[{fmt(p['lower95'], 6)}, {fmt(p['upper95'], 6)}]" if p["identifiable"]
            else "at zero (its lower limit)" if p.get("at_zero") else "not identifiable")
        rows.append([p["name"], p["value"], p["sigma"], interval])
    r.table(["parameter", "value", "1-sigma", "95 % interval"], rows)
    corr = ident.get("correlation")
    if corr:
        names = corr["names"]
        cls = [["" if i == j or v is None or abs(v) < 0.9 else "hi" for j, v in enumerate(row)]
               for i, row in enumerate(corr["matrix"])]
        r.para("Correlation matrix (|rho| >= 0.9 highlighted):")
        r.table([""] + names,
                [[names[i]] + [round(v, 3) if v is not None else None for v in row]
                 for i, row in enumerate(corr["matrix"])],
                [[""] + c for c in cls])
        r.figure(figure_correlation(corr, out), "correlation matrix of the identified parameters")
    if ident.get("not_separable"):
        r.para("Not separable from these logs:")
        r.bullets(ident["not_separable"])
    block = identification_block(run)
    delays = block.get("channel_delays") or {}
    if delays:
        sigma = block.get("channel_delays_sigma") or {}
        estimates = block.get("channel_delay_estimates") or {}
        r.para(f"Channel delays against q_motor (alignment: {block.get('alignment', '-')}; "
               f"{block.get('channel_delay_rule', '')}):")
        r.table(["channel", "delay applied (s)", "1-sigma (s)", "estimate (s)", "applied"],
                [[ch, d, sigma.get(ch), (estimates.get(ch) or {}).get("estimate"),
                  (estimates.get(ch) or {}).get("applied", True)] for ch, d in delays.items()],
                element_id="channel-delays")
    offsets = block.get("sensor_offsets") or {}
    if offsets:
        sigma = block.get("sensor_offsets_sigma") or {}
        estimated = block.get("sensor_offsets_estimated") or {}
        r.para("Sensor offsets (subtracted from the logged signal before the fits):")
        r.table(["sensor", "offset", "1-sigma", "unit", "estimated"],
                [[ch, v, sigma.get(ch), "N m" if ch.startswith("tau") else "rad",
                  estimated.get(ch)] for ch, v in offsets.items()],
                element_id="sensor-offsets")
    r.link("identified plant file (plant.yaml)", href("identify", "plant.yaml"))

    r.heading("3. Measured vs simulated")
    r.table(["log", "role", "channel", "fit %", "RMSE", "residual"],
            [[os.path.basename(f["source"]), f["role"], c["name"], round(c["fit_percent"], 3),
              c["rmse"], "whiteness not measured" if c["white"] is None
              else "white" if c["white"] else f"not white ({c['lags_outside']}/20 lags)"]
             for f in ident["fits"] for c in f["channels"]])
    r.para("fit % = 100 (1 - ||y - y_hat|| / ||y - mean(y)||); the simulation is a free run "
           "from the measured motor torque.")
    for name in ident["validation_csv"]:
        stem = name[: -len(".csv")]
        fig = figure_validation(os.path.join(run, "identify", name), out, stem + ".png")
        r.figure(fig, f"measured vs simulated, {stem}")

    # --- tuning ---------------------------------------------------------------------------
    r.heading("4. Tuning problem")
    s = tune["search"]
    r.bullets([
        f"problem file: {tune['problem']} (hash {tune['problem_hash']})",
        f"plant: {tune['plant']} (the identified plant)",
        f"start gains: {tune['start_gains']}" + inverse_map_note(stamps["tune"]["inputs"]),
        f"mode: {tune['mode']}" + (f", T_c = {fmt(tune['sample_time'])} s" if tune["sample_time"] else ""),
        f"objective: {tune['aggregation']} over scenarios of " +
        " + ".join(f"{t['weight']:g} * {t['name']} / {t['scale']:g}" for t in tune["terms"]) +
        f"; failed simulation costs {fmt(tune['failure_penalty'])}",
        f"Theorem 2: required relative margin {tune['theorem2']['margin']:g}, window "
        f"{tune['theorem2']['window']:g} s, safety factor {tune['theorem2']['safety_factor']:g}",
        f"search: seed {s['seed']}, budget {s['max_evals']} evaluations: {s['lhs_points']} LHS "
        f"points, global {s['global']} ({s['global_evals']}), local {s['local']} "
        f"({s['local_starts']} x {s['local_evals']})",
    ])
    r.table(["free gain", "lower", "upper", "start", "tuned"],
            [[f["label"], f["lower"], f["upper"], f["start"], f["tuned"]] for f in tune["free"]])
    r.para("Scenario set: " + ", ".join(f"{x['name']} ({fmt(x['duration'])} s)"
                                         for x in tune["scenarios"]) + ".")

    r.heading("5. Convergence")
    fig, n = figure_convergence(os.path.join(run, "tune", "history.jsonl"), out)
    r.para(f"{tune['status']}: {tune['evaluations']} evaluations, {tune['simulations']} "
           f"simulations in {fmt(tune['wall_seconds'], 3)} s at {tune['threads']} thread(s), "
           f"stop: {tune['stop_reason']}, best at evaluation {tune['best_index']}; failed "
           f"simulations by kind {tune['failures'][1:]}." +
           (f" {tune['message']}" if tune["message"] else ""))
    r.figure(fig, "objective per evaluation and best feasible so far")
    r.link("history (JSON lines)", href("tune", "history.jsonl"))

    r.heading("6. Before and after")
    names = list(tune["tuned_gains_values"].keys())
    rows = []
    for name in names:
        for field, value in tune["tuned_gains_values"][name].items():
            rows.append([f"{name}.{field}", tune["start_gains_values"][name][field], value])
    r.table(["gain", "start", "tuned"], rows)
    rows, cls = [], []
    rows.append(["aggregate cost", tune["start_cost"], tune["tuned_cost"]])
    cls.append(["", "", ""])
    for x in tune["scenarios"]:
        a, b = x["start"], x["tuned"]
        rows.append([f"{x['name']}: cost", f"{fmt(a['cost'])} ({a['status']})",
                     f"{fmt(b['cost'])} ({b['status']})"])
        cls.append(["", "bad" if a["status"] != "ok" else "", "bad" if b["status"] != "ok" else ""])
        for k, name in enumerate(names):
            if name.startswith("load_") and k < len(b["max_abs_error_deg"]):
                def err(o):
                    ok = o["status"] == "ok" and k < len(o["max_abs_error_deg"])
                    return o["max_abs_error_deg"][k] if ok else None  # none after a failure
                rows.append([f"{x['name']}: max|e| {name} after t_M1 (deg)", err(a), err(b)])
                cls.append(["", "", ""])
    r.table(["metric", "start", "tuned"], rows, cls)
    tracking, torque = figure_traces(run, out, tune["trace_scenario"])
    r.figure(tracking, f"load angle and tracking error, start vs tuned gains ({tune['trace_scenario']})")
    r.figure(torque, f"motor torque, start vs tuned gains ({tune['trace_scenario']})")

    # --- verification ---------------------------------------------------------------------
    r.heading("7. Theorem 2 and the sampled-mode check")
    r.para(f"K_j > A_j (W_sj^2 + F_sj^2) / (4 B_j) with relative margin "
           f"{verify['required_relative_margin']:g}; |xi_j| <= sqrt(W_sj theta_sj / G_j). "
           f"Verdict: {'every condition holds' if verify['holds'] else 'FAILED'}.")
    rows, cls = [], []
    for v in verify["subsystems"]:
        rows.append([v["name"], v["K"], v["K_min"], v["margin"], v["W_s"], v["F_s"], v["xi_bound"],
                     v["max_abs_xi"], v["max_abs_xi_sampled"] if verify["sampled_checked"] else None,
                     v["holds"]])
        cls.append([""] * 9 + ["good" if v["holds"] else "bad"])
    r.table(["subsystem", "K", "K_min", "margin G", "W_s", "F_s", "|xi| bound", "max|xi|",
             "max|xi| at T_c", "holds"], rows, cls)
    if verify["sampled_checked"]:
        r.para(f"Sampled mode: the gains run as a digital controller at T_c = "
               f"{fmt(verify['sample_time'])} s over the same scenarios:")
    else:
        r.para(f"Sampled check skipped: {verify['sampled_note']}")
    rate = verify.get("max_safe_sample_time_search")
    if rate is not None:
        if rate["known"] and rate["max_safe_sample_time"] is not None:
            tail = (f"; {fmt(rate['first_unsafe_sample_time'])} s fails "
                    f"({100 * rate['relative_resolution']:g} % resolution)"
                    if rate["first_unsafe_sample_time"] is not None else f" ({rate['note']})")
            own = (f", {rate['own_margin']:.3g}x the deployment T_c"
                   if rate["own_margin"] is not None else "")
            r.para(f"Slowest safe sample rate: T_c up to {fmt(rate['max_safe_sample_time'])} s "
                   f"(at least {1 / rate['max_safe_sample_time']:.4g} Hz) finishes every scenario "
                   f"with |xi| inside the Theorem-2 bound{tail}{own}; "
                   f"{len(rate['trials'])} bisection trials.")
        else:
            r.para(f"Slowest safe sample rate: none found ({rate['note']}).")
    r.table(["scenario", "mode", "status", "max|e| load after t_M1 (deg)"],
            [[x["scenario"], x["mode"], x["status"], x["max_abs_load_error_deg"]]
             for x in verify["scenarios"]],
            [["", "", "good" if x["status"] == "ok" else "bad", ""] for x in verify["scenarios"]])
    if verify["reasons"]:
        r.bullets(verify["reasons"])

    # --- export ---------------------------------------------------------------------------
    r.heading("8. Exported files and provenance")
    r.para(f"Source: {export['source']} (hash {export['source_hash']}); {export['verification']}; "
           f"ninatune {export['toolkit_version']}.")
    r.table(["format", "file", "bytes", "content hash"],
            [[f["format"], f["file"], f["bytes"], f["hash"]] for f in export["files"]])
    for f in export["files"]:
        path = os.path.join(run, "export", f["file"])
        with open(path) as fh:
            text = fh.read()
        r.link(f"{f['file']} ({f['format']})", href("export", f["file"]))
        r.code(f"{f['file']}: contents with the provenance block", text)

    page = ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            "<title>ninatune run report</title><style>" + CSS + "</style></head><body>\n" +
            "\n".join(r.html) + "\n</body></html>\n")
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write(page)
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(r.md))
    print(f"wrote index.html and report.md with "
          f"{sum(1 for x in os.listdir(out) if x.endswith('.png'))} figures")
    return 0


if __name__ == "__main__":
    sys.exit(main())
