# KUKA KR300 R2500 ultra, axis 2: kuka_axis2_scale_priors_start.yaml (started from recording A's
# estimates; its priors, gates and every other setting, below) with `gravity_sign: any`, as
# kuka_axis2_scale_priors_signed_gravity.yaml is kuka_axis2_scale_priors.yaml with it. The
# comments below are the parent spec's, of its default runs (with `any`, B's equation-error
# start ends in J_load 0.68, k_s 1.8e4 and a simulation that is not finite).
#
# KUKA KR300 R2500 ultra, axis 2: the log-normal scale priors of kuka_axis2_scale_priors.yaml,
# started from the estimates of that spec's fit of recording A (reports/kuka/out/
# axis2_A_scale_priors.txt, rounded to three digits) instead of the equation error's. From
# the equation-error start recording B lands in another minimum (J_load 0.50, k_s 9.6e3,
# q_load_offset -0.20 rad, k_d at zero) that neither the offset prior nor the k_s prior
# leaves (reports/kuka/README.md, "Log-normal scale priors"). The priors, gates and every
# other setting are those of kuka_axis2_scale_priors.yaml.
identification:
  parameters:
    J_load: {initial: 24.1}
    b_load: {initial: 0.1}
    g_load: {initial: 781}
    k_s: {initial: 3.38e5, prior: {median: 1.8e6, factor: 5}}
    k_d: {initial: 213, prior: {median: 2000, factor: 7}}
    J_motor: {initial: 0.034}
    b_motor: {initial: 0.032}
    tau_c_motor: {initial: 1.70}
    q_load_offset: {initial: -0.0049, prior: {mean: 0, sigma: 0.01}}
    tau_load_bias: {initial: -1755}
  model: rig
  gravity_sign: any
  max_iterations: 1000
  # One RK4 step per 4 ms sample, as before: `auto` picks about 22 sub-steps here (h lambda
  # 44 at the equation-error start, the Coulomb band), which makes one run take longer than
  # run.sh's 600 s (reports/kuka/README.md).
  shooting_substeps: 1
  # The link's gravity torque at the encoder's zero and the friction asymmetry: a constant
  # link torque of about -2e3 N m that g_load sin q cannot give (reports/kuka/README.md).
  load_bias: estimate
  # A closed-loop log of an axis held by its drive: free runs restarted every 0.5 s
  # (about 9 periods of the ~18 Hz joint mode), identification/validation.h.
  validation_horizon: 0.5
  constants: {gear_ratio: 267.42857142857144, coulomb_velocity: 0.005654}
  columns:
    t: {column: t_s}
    q_load: {column: act_pos_se_deg_2, scale: 0.017453292519943295}
    q_motor: {column: act_pos_mot_deg_2, scale: 4.667509085333407}
    tau_motor: {column: act_torque_abs_nm_2}
