# NINA gains for the single-joint rig of the paper's Section 7: the control parameters of
# Table 5. Subscript 1 is the load (link) side, 2 the motor side; Table 5 prints the
# adaptation gain B as lambda (lambda_1 = 125000, lambda_2 = 100000). The motor-side gains
# are in motor-shaft units (DESIGN.md section 3: the motor law tracks eta * beta_r).
# inverse_map: k_s, k_d of Eq. (51) from Table 5's mechanical parameters.
# torque_limit: ASSUMPTION, not from the paper (Table 5 gives no limit): 6 N m at the motor
# shaft, as every shipped rig config (DESIGN.md section 3); no limit on the load side.
# sample_time: 1 ms deployment period of the rig's digital controller (an assumption too:
# the paper does not state its control period).
controller:
  type: nina
  sample_time: 0.001                 # s
  inverse_map: {k_s: 927.0, k_d: 1.54}
  torque_limit: {motor: 6.0}         # N m at the motor shaft (assumption, see above)
  conditional_integration: true      # ninatune's anti-windup (not in the paper)
  subsystems:
    - {name: load_1,  theta_s: 1.125, K: 0.135, A: 1.8e-4, B: 1.25e5, Lambda: 26.5}
    - {name: motor_1, theta_s: 0.03,  K: 0.01,  A: 1.0e-6, B: 1.0e5,  Lambda: 200.0}
