# The "true" 4 kg rig behind the shipped example logs (see rig_2kg_truth.yaml).
plant:
  model: flexible_joint_rig
  gear_ratio: 50.0
  coulomb_velocity: 0.05
  parameters: {J_load: 2.05, b_load: 0.08, g_load: 26.0, k_s: 850.0, k_d: 1.8,
               J_motor: 5.2e-4, b_motor: 3.0e-4, tau_c_motor: 0.012}
