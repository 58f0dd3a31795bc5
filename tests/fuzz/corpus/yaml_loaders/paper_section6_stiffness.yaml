# The paper's Section 6.3, Figure 10: NINA on the Section 6 sinusoid with the arm's
# stiffness scaled by 0.8, 1.0 and 1.2 (stiffness_scale; the controller keeps its nominal gains and
# its nominal k_s, k_d in Eq. (51)). CVODE at rtol 1e-6.
# Regenerate: ninatune compare --config configs/paper/section6_stiffness.yaml --out DIR
compare:
  name: section6_stiffness
  plant: ../plants/two_link_table1.yaml
  scenario: ../scenarios/section6_sinusoid.yaml
  integrator: {kind: cvode, rtol: 1.0e-6, atol: 1.0e-8}
  sweep: {parameter: stiffness_scale, values: [0.8, 1.0, 1.2]}
  controllers:
    - {name: nina, gains: ../gains/two_link_table2.yaml}
