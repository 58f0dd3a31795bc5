# A trimmed variant of rig.yaml for the tests (tests/app/run_pipeline_test.cc) and a quick
# look at the report: the tuned gains of configs/gains/rig_tuned.yaml as the start, a budget
# of 6 evaluations on one shortened scenario. The tests run it on short copies of the logs
# (they rewrite `logs` and `validate`); as it stands it uses the full example logs.
pipeline:
  identify:
    model: rig
    logs: [../examples/rig_2kg_estimation.csv]
    validate: [../examples/rig_2kg_validation.csv]
  tune:
    problem: rig_tune_quick.yaml
    max_evals: 6
  verify: {}
  export:
    formats: [yaml, json, c-header, ros2]
