# KUKA KR300 R2500 ultra, axis 3: kuka_axis3_scale_priors.yaml (its priors, gates and every other
# setting, below) with `gravity_sign: any`: g_load of either sign. With the constant link
# torque (load_bias: estimate) g_load sin q + tau_load_bias is the first-order form of a gravity
# g sin(q - q_h) whose zero q_h is not the encoder's, and g_load = g cos q_h has the sign of
# the link's position at q = 0 against its pivot's horizontal; the rigid torque balance puts it
# below 0 on four of the six recordings, with an interval that holds 0 on all six
# (reports/kuka/README.md, "A gravity torque of either sign"); the default (g_load >= 0) holds
# B's fits at zero, where with `any` B's best of 16 starts puts it at -340 [-732, 262].
#
# KUKA KR300 R2500 ultra, axis 3, as a single flexible joint, with log-normal *scale* priors
# (prior: {median, factor}: log p ~ N(log median, (log factor)^2), within the factor at one
# sigma). No stiffness or damping is published for this robot (the data authors' model is
# rigid): the medians are orders of magnitude from the joint mode and the inertia, not
# datasheet values (reports/kuka/README.md, "Log-normal scale priors").
#   k_s = omega^2 J_r: a joint mode of 19 Hz (omega = 2 pi 19 = 119 rad/s, omega^2 = 14,250),
#     taken from the flexible fits' own output (18-20 Hz), not an independent measurement,
#     and J_r, the reduced inertia of the link and the reflected motor, at most a quarter of
#     the total link-side inertia (an equal split) and far less for an uneven one: the total
#     from the rigid torque balance (reports/kuka/rigid_regression.py) is about
#     1,200 kg m^2 (868-2,154 on recordings A-C; their geometric mean); J_r = total / 20 (a choice) = 60 kg m^2 (chosen as the geometric middle of
#     total / 100 .. total / 4, a factor 5 either side): 14,250 x 60 = 8.6e5 N m/rad, factor 5.
#   k_d = 2 zeta omega J_r: a damping ratio zeta of 0.07, a choice, not measured (within a factor 3: 0.025-0.2) of the
#     same mode and J_r: 2 x 0.07 x 119 x 60 = 1.0e3 N m s/rad; the factors 3 and 5 combined
#     (exp(sqrt(log(3)^2 + log(5)^2)) = 7): factor 7. Unlike the Gaussian 2000 +- 2000 of
#     kuka_axis3_damping_prior.yaml (cost 0.5 at k_d = 0), this one costs 0.5 (log(k_d /
#     median) / log 7)^2: 18 at a millionth of the median.
#   q_load_offset ~ N(0, 0.01 rad): 10 mrad is a choice: the dataset's README gives no number
#     for the encoders' zero; fits without this prior put the offset at a few mrad.
identification:
  parameters:
    k_s: {prior: {median: 9e5, factor: 5}}
    k_d: {prior: {median: 1000, factor: 7}}
    q_load_offset: {prior: {mean: 0, sigma: 0.01}}
  model: rig
  gravity_sign: any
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
