# NINA gains for the two-link arm of the paper's Section 6: Table 2, DEFAULT reading.
# The note under Table 2 says subscripts 1, 2 are the motor side of joints 1, 2 and 3, 4 the
# load side; the paper's Declaration 1 suggests the opposite (DESIGN.md section 3). This file
# follows the note literally:
#   motor side (1, 2): theta_s = 0.3, K = 10, A = 0.3, B = 1000, Lambda = 5
#   load side  (3, 4): theta_s = 6,   K = 5,  A = 1,   B = 1000, Lambda = 5
# The other reading is two_link_table2_swapped.yaml.
# inverse_map: k_s, k_d of Eq. (51) per joint, from Table 1 (k_s1, k_d1; k_s2, k_d2).
# Continuous-time gains as in the paper's simulation: no sample_time, no torque limits.
controller:
  type: nina
  inverse_map:
    - {k_s: 120.0, k_d: 6.79e-2}   # joint 1
    - {k_s: 100.0, k_d: 3.69e-2}   # joint 2
  subsystems:
    - {name: load_1,  theta_s: 6.0, K: 5.0,  A: 1.0, B: 1000.0, Lambda: 5.0}   # Table 2, subscript 3
    - {name: motor_1, theta_s: 0.3, K: 10.0, A: 0.3, B: 1000.0, Lambda: 5.0}   # Table 2, subscript 1
    - {name: load_2,  theta_s: 6.0, K: 5.0,  A: 1.0, B: 1000.0, Lambda: 5.0}   # Table 2, subscript 4
    - {name: motor_2, theta_s: 0.3, K: 10.0, A: 0.3, B: 1000.0, Lambda: 5.0}   # Table 2, subscript 2
