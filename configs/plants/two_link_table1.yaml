# Two-link flexible-joint arm of the paper's Section 6, parameters from its Table 1.
# Planar in the vertical plane, angles from the horizontal, g = 9.81 m/s^2 (DESIGN.md
# section 2). The paper (ref. [52]) gives no link inertias: point masses at d_i, the default;
# `link_inertia: uniform_rod` adds I_i = m_i l_i^2 / 12.
plant:
  model: two_link_flexible_arm
  link_inertia: point_mass
  parameters:
    m_1: 6.0        # kg, mass of link 1
    m_2: 4.0        # kg, mass of link 2
    l_1: 0.6        # m, length of link 1
    l_2: 0.4        # m, length of link 2
    d_1: 0.3        # m, joint 1 to the centre of mass of link 1
    d_2: 0.2        # m, joint 2 to the centre of mass of link 2
    J_1: 2.2e-3     # kg m^2, motor 1 inertia
    J_2: 6.4e-4     # kg m^2, motor 2 inertia
    f_d1: 0.088     # N m s/rad, motor 1 damping
    f_d2: 0.057     # N m s/rad, motor 2 damping
    k_s1: 120.0     # N m/rad, joint 1 stiffness
    k_s2: 100.0     # N m/rad, joint 2 stiffness
    k_d1: 6.79e-2   # N m s/rad, joint 1 elasticity damping
    k_d2: 3.69e-2   # N m s/rad, joint 2 elasticity damping
