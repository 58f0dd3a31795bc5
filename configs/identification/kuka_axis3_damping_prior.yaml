# KUKA KR300 R2500 ultra, axis 3, as a single flexible joint, with the stiffness prior of
# kuka_axis3_prior.yaml and a joint-damping prior k_d ~ N(2000, 2000^2) N m s/rad as well. No
# damping is published for this robot: the prior is a scale, k_d = 2 zeta omega J for a damping
# ratio zeta of 0.05-0.1 of the ~18 Hz joint mode (omega 113 rad/s) with a link inertia of
# 20-100 kg m^2 gives 230-2300 N m s/rad (reports/kuka/README.md, "With a damping prior too").
# A Gaussian prior this wide costs 0.5 at k_d = 0 and cannot hold the damping away from zero
# where the data push it there: identify then names k_d not identifiable (exit 2).
identification:
  parameters: {k_s: {prior: {mean: 4.6e6, sigma: 2.3e6}}, k_d: {prior: {mean: 2000, sigma: 2000}}}
  model: rig
  max_iterations: 1000
  # One RK4 step per 4 ms sample, as before: `auto` picks 9 / 4 / 8 sub-steps on recordings
  # A / B / C here (h lambda 17 / 6.95 / 14.9 at the equation-error start, the Coulomb band;
  # v_c is 4.4x axis 2's), each evaluation about that many times dearer (reports/kuka/README.md).
  shooting_substeps: 1
  # The link's gravity torque at the encoder's zero and the friction asymmetry: a constant
  # link torque of about -2e3 N m that g_load sin q cannot give (reports/kuka/README.md).
  load_bias: estimate
  # A closed-loop log of an axis held by its drive: free runs restarted every 0.5 s
  # (about 9 periods of the ~18 Hz joint mode), identification/validation.h.
  validation_horizon: 0.5
  constants: {gear_ratio: 252.33333333333334, coulomb_velocity: 0.0250182}
  columns:
    t: {column: t_s}
    q_load: {column: act_pos_se_deg_3, scale: 0.017453292519943295}
    q_motor: {column: act_pos_mot_deg_3, scale: 4.404047479199025}
    tau_motor: {column: act_torque_abs_nm_3}
