# RBFN baseline for the two-link arm of the paper's Section 6 (its ref. [51]). A
# RECONSTRUCTION (../shared/baselines.md section 3): the Lewis / J. Liu filtered-error RBF
# controller, tau = K zeta + W_hat^T h(x_bar), W_hat_dot = Gamma (h zeta^T - kappa |zeta| W_hat),
# one network of five Gaussian units per side with the paper's inputs (Lambda e + r_dot,
# Lambda e_dot + r_ddot, q, q_dot), normalised and clipped to [-2, 2], centres on the diagonal
# (-1, -0.5, 0, 0.5, 1), width b = 3. The motor side estimates beta_r_ddot by a 2 ms dirty
# derivative. K equal to the NINA K of each side under the literal Table 2 reading (load 5, motor 10), for a like-for-like comparison; kappa = 5e-4 (baselines.md: 1e-3 caps
# |W_hat| too low for the 40 N m gravity torque with these K).
controller:
  type: rbfn
  inverse_map:
    - {k_s: 120.0, k_d: 6.79e-2}   # joint 1 (Table 1)
    - {k_s: 100.0, k_d: 3.69e-2}   # joint 2 (Table 1)
  rbfn:
    load: {units: 5, width: 3.0, gamma: 1000.0, kappa: 5.0e-4, input_scale: [1.5, 3.0, 1.5, 1.5], ref_ddot_filter: 0.0}
    motor: {units: 5, width: 3.0, gamma: 1000.0, kappa: 5.0e-4, input_scale: [3.0, 20.0, 1.5, 3.0], ref_ddot_filter: 2.0e-3}
  subsystems:
    - {name: load_1,  Lambda: 5.0, K: 5.0}
    - {name: motor_1, Lambda: 5.0, K: 10.0}
    - {name: load_2,  Lambda: 5.0, K: 5.0}
    - {name: motor_2, Lambda: 5.0, K: 10.0}
