# EMPS benchmark (../shared/datasets/emps/, Janot, Gautier, Brunot 2019) as a rigid axis:
# M q_ddot + F_v q_dot + F_c sign(q_dot) + offset = gtau vir, with gtau = 35.15065188248547 N/V.
# Preprocessing as the benchmark's IDIM-LS: zero-phase 4th-order Butterworth at 100 Hz on the
# position, central differences, decimation by 10. The force goes through the same filter
# (parallel filtering).
identification:
  model: rigid_axis
  constants: {coulomb_velocity: 0.0001}   # m/s, tanh transition ~ sign()
  columns:
    t: {column: t_s}
    q: {column: qm_m}
    tau: {column: vir_V, scale: 35.15065188248547}
  ranges: {q: [-0.5, 0.5], tau: [-400, 400]}
  preprocessing: {cutoff_hz: 100, order: 4, decimation: 10, decimation_filter: chebyshev}
  method: equation_error
  segment_duration: 0.5
