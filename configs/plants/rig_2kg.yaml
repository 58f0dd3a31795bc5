# Single-joint flexible rig of the paper's Section 7 with the 2 kg end load; mechanical
# parameters from its Table 5 ("measured values", under 2 kg end load). The link hangs
# down at q = 0; the motor encoder reads the motor shaft (q_motor = eta theta); see DESIGN.md
# section 2 for the equations.
# Table 5 gives no friction: b_load, b_motor and tau_c_motor are 0 here (an assumption), and
# coulomb_velocity is left at its default (it only matters when tau_c_motor > 0).
plant:
  model: flexible_joint_rig
  gear_ratio: 50.0        # eta, Table 5 (harmonic drive 50:1, Section 7.1)
  parameters:
    J_load: 1.090         # kg m^2, link and 2 kg end load about the joint (Table 5, J_alpha)
    b_load: 0.0           # N m s/rad, link-side viscous friction (not in Table 5)
    g_load: 15.12         # N m, gravity torque amplitude (Table 5, g_alpha)
    k_s: 927.0            # N m/rad, joint stiffness (Table 5)
    k_d: 1.54             # N m s/rad, joint damping (Table 5)
    J_motor: 4.65e-4      # kg m^2, motor-shaft inertia (Table 5, J_beta)
    b_motor: 0.0          # N m s/rad, motor-shaft viscous friction (not in Table 5)
    tau_c_motor: 0.0      # N m, motor-shaft Coulomb friction (not in Table 5)
