# KUKA KR300 R2500 ultra, axis 2: the log-normal scale priors of kuka_axis2_scale_priors.yaml,
# started from the estimates of recording C's fit (reports/kuka/out/
# axis2_C_scale_priors_start.txt, rounded), for a fit of recording B. A check of whether the
# start chooses the minimum: from here B gives a plant (exit 0) whose k_s, J_load, k_d and
# J_motor intervals all exclude those of A's plant (reports/kuka/README.md, "Several minima
# per recording"). Priors, gates and every other setting are those of
# kuka_axis2_scale_priors.yaml.
identification:
  parameters:
    J_load: {initial: 1482.54}
    b_load: {initial: 0.0001}
    g_load: {initial: 9681.68}
    k_s: {initial: 9.49e+06, prior: {median: 1.8e6, factor: 5}}
    k_d: {initial: 48578, prior: {median: 2000, factor: 7}}
    J_motor: {initial: 0.0528}
    b_motor: {initial: 0.0308}
    tau_c_motor: {initial: 2.04}
    q_load_offset: {initial: -1.8e-05, prior: {mean: 0, sigma: 0.01}}
    tau_load_bias: {initial: -2262}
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
