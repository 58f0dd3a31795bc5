# KUKA KR300 R2500 ultra, axis 2, WITHOUT any prior: the start of
# kuka_axis2_scale_priors_start.yaml (recording A's scale-prior estimates, rounded to three
# digits) and otherwise the settings of kuka_axis2.yaml. A check of what the priors do: from
# this start recording B gives a plant without them (reports/kuka/README.md, "Several minima
# per recording"), so the start, not the priors, is what gives B a plant.
identification:
  parameters:
    J_load: {initial: 24.1}
    b_load: {initial: 0.1}
    g_load: {initial: 781}
    k_s: {initial: 3.38e5}
    k_d: {initial: 213}
    J_motor: {initial: 0.034}
    b_motor: {initial: 0.032}
    tau_c_motor: {initial: 1.70}
    q_load_offset: {initial: -0.0049}
    tau_load_bias: {initial: -1755}
  model: rig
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
