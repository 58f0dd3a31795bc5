# FT-SMC baseline for the two-link arm of the paper's Section 6 (its ref. [46]). A
# RECONSTRUCTION (../shared/baselines.md section 2): super-twisting sliding-mode control with
# linear feedback, tau = K s + k1 sig(s)^(1/2) + nu, nu_dot = k2 sgn(s), F_hat = nu, on the
# NINA surface s = Lambda e + e_dot. Gains from baselines.md section 2.2: K equal to the NINA K of each side under the literal Table 2 reading (load 5, motor 10);
# k2 = 1.1 L_F and k1 = 1.5 sqrt(m L_F) with L_F = 50 N m/s (load) and 1e4 N m/s (motor) and
# m = 2.5 / 0.16 kg m^2 (load, M11 mid-range and M22) and J_1 / J_2 (motor). Both
# differentiator options are off, as in the paper's comparison. boundary_layer 0 keeps the
# exact sign: integrate with the paper's fixed-step RK4 (configs/paper/section6.yaml uses
# h = 4 us), where the switching chatters at the step as in the paper's Figure 7. For CVODE
# give a boundary layer (e.g. 1e-3 rad/s), which removes the chattering.
controller:
  type: ftsmc
  inverse_map:
    - {k_s: 120.0, k_d: 6.79e-2}   # joint 1 (Table 1)
    - {k_s: 100.0, k_d: 3.69e-2}   # joint 2 (Table 1)
  ftsmc:
    load: {boundary_layer: 0.0, reference_shaping: 0.0, differentiator_lipschitz: 0.0}
    motor: {boundary_layer: 0.0, reference_shaping: 0.0, differentiator_lipschitz: 0.0}
  subsystems:
    - {name: load_1,  Lambda: 5.0, K: 5.0, k1: 16.8, k2: 55.0}
    - {name: motor_1, Lambda: 5.0, K: 10.0, k1: 7.04, k2: 1.1e4}
    - {name: load_2,  Lambda: 5.0, K: 5.0, k1: 4.24, k2: 55.0}
    - {name: motor_2, Lambda: 5.0, K: 10.0, k1: 3.79, k2: 1.1e4}
