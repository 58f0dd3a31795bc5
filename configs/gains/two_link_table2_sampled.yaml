# NINA gains for the two-link arm of the paper's Section 6 as a digital controller: the
# Table 2 gains of two_link_table2.yaml (the literal reading of its note; see there), run every
# T_c = 0.1 ms. The paper simulates them in continuous time only; DESIGN.md section 3 puts
# the sampled motor loop's limit at T_c < 2 J/K (about 0.13 ms for joint 2), so 0.1 ms is
# the slowest round period under it. Both are choices of this file, not the paper's.
# torque_limit: ASSUMPTION (the paper has none): 150 N m and 50 N m on tau_alpha of joints 1
# and 2, which the start from rest (0 against a reference at pi/6) reaches for the first
# ~0.09 s and ~0.04 s, so that a sampled run exercises the load-side limit and conditional
# integration.
# What it does (ninatune simulate --plant configs/plants/two_link_table1.yaml --gains
# configs/gains/two_link_table2_sampled.yaml --scenario configs/scenarios/section6_sinusoid.yaml
# --mode sampled): status ok, load errors after 4 s within [-0.64, 0.73] deg and
# [-0.25, 0.27] deg; but the motor torques alternate from sample to sample (a period-2
# oscillation of a few hundred N m that a 1 ms trace does not show; the motor errors are 4-13
# deg), so these gains are a test case for the exported controller
# (tests/tuners/c_controller_replay_test.cc), not gains to deploy. No stability block: only
# `tune` writes one, so exporting them needs --plant (verify now) or --force.
controller:
  type: nina
  sample_time: 0.0001                # s
  torque_limit: {load: [150.0, 50.0]}  # N m on tau_alpha (assumption, see above)
  conditional_integration: true      # ninatune's anti-windup (not in the paper)
  inverse_map:
    - {k_s: 120.0, k_d: 6.79e-2}   # joint 1 (Table 1)
    - {k_s: 100.0, k_d: 3.69e-2}   # joint 2 (Table 1)
  subsystems:
    - {name: load_1,  theta_s: 6.0, K: 5.0,  A: 1.0, B: 1000.0, Lambda: 5.0}   # Table 2, subscript 3
    - {name: motor_1, theta_s: 0.3, K: 10.0, A: 0.3, B: 1000.0, Lambda: 5.0}   # Table 2, subscript 1
    - {name: load_2,  theta_s: 6.0, K: 5.0,  A: 1.0, B: 1000.0, Lambda: 5.0}   # Table 2, subscript 4
    - {name: motor_2, theta_s: 0.3, K: 10.0, A: 0.3, B: 1000.0, Lambda: 5.0}   # Table 2, subscript 2
