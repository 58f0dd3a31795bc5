# The paper's Section 6.2 comparison (Tables 3-4, Figures 4-7): NINA vs FT-SMC vs RBFN on the
# two-link flexible arm of Table 1, the 10 s sinusoid from rest at 0, Table 2 gains in the
# swapped reading (DESIGN.md section 3), the baselines with the NINA K of each side.
# Integrated with the paper's own method, fixed-step RK4, at h = 4 us: the largest step that
# agrees with CVODE to 1e-4 deg on this run (tests/simulation/simulator_test.cc), and the
# step at which FT-SMC's exact switching shows the paper's motor-side chattering.
# Regenerate: ninatune compare --config configs/paper/section6_swapped.yaml --out DIR
compare:
  name: section6_swapped
  plant: ../plants/two_link_table1.yaml
  scenario: ../scenarios/section6_sinusoid.yaml
  mode: continuous
  integrator: {kind: rk4, rk4_step: 4.0e-6}
  controllers:
    - {name: nina,  gains: ../gains/two_link_table2_swapped.yaml}
    - {name: ftsmc, gains: ../gains/two_link_ftsmc_swapped.yaml}
    - {name: rbfn,  gains: ../gains/two_link_rbfn_swapped.yaml}
