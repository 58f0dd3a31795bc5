# The "true" rig behind the shipped example logs (configs/examples/): Table 5's rig with
# every value changed on purpose (and friction added), so that identifying the example logs
# visibly recovers these numbers rather than Table 5's.
plant:
  model: flexible_joint_rig
  gear_ratio: 50.0
  coulomb_velocity: 0.05
  parameters: {J_load: 1.25, b_load: 0.08, g_load: 16.5, k_s: 850.0, k_d: 1.8,
               J_motor: 5.2e-4, b_motor: 3.0e-4, tau_c_motor: 0.012}
