# The bundled example of `ninatune run`: from the example rig logs to verified,
# exported NINA gains and a report, in one command:
#
#     ninatune run configs/pipeline/rig.yaml --out runs/rig
#
# Stages, each writing DIR/<stage>/: identify (writes identify/plant.yaml) -> tune
# (tune/gains.yaml) -> verify -> export -> report (report/index.html and report.md).
# A rerun skips every stage whose inputs (file contents and the settings below) are unchanged;
# --force reruns all. Paths are relative to this file. To run on your own rig, replace the
# logs (DESIGN.md section 9 format) and, if needed, the tuning problem.
#
# The logs come from `ninatune synth-log` on a rig whose parameters all differ from Table 5
# (configs/examples/README.md), so identification has real work to do. Wall time on 2 cores:
# 180 s measured (262 s with the machine busy compiling), almost all of it the tune.
pipeline:
  identify:
    model: rig
    logs: [../examples/rig_2kg_estimation.csv]
    validate: [../examples/rig_2kg_validation.csv]
  tune:
    problem: rig_tune.yaml     # its `plant` is replaced by identify/plant.yaml
  verify:                      # encoder velocities at 1 kHz, full 20 s, as the rig runs
    problem: rig_verify.yaml
  export:
    formats: [yaml, json, c-header, ros2]
