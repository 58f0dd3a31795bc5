# The paper's Section 6.3, Figure 8: NINA under a step change and a 10 N m disturbance from
# 4 s to 6 s (configs/scenarios/section6_step_impulse.yaml; the step sizes are our choice, the
# paper does not give them). Table: settling time (2 %), recovery after the disturbance is
# applied and revoked, holding error. CVODE (the step restarts the solver cleanly).
# Regenerate: ninatune compare --config configs/paper/section6_step_impulse.yaml --out DIR
compare:
  name: section6_step_impulse
  plant: ../plants/two_link_table1.yaml
  scenario: ../scenarios/section6_step_impulse.yaml
  integrator: {kind: cvode, rtol: 1.0e-8, atol: 1.0e-10}
  recovery_tolerance_deg: 0.01
  controllers:
    - {name: nina, gains: ../gains/two_link_table2.yaml}
