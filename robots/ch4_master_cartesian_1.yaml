# Cartesian master of case (ii-1) of Yokokohji (1991), section 4.3.3:
# W_m = J_m M_m^-1 J_m^T = diag(1/m_x, 1/m_y), m_x = 0.5, m_y = 2.5 kg.
name: ch4_master_cartesian_1
description: >-
  Cartesian-coordinates master arm of case (ii-1) of the numerical example of
  Y. Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, section 4.3.3, eqs. (4.16)-(4.17):
  J_m = E_2 and M_m = diag(m_x, m_y) with m_x = 0.5 kg, m_y = 2.5 kg. The
  thesis gives only these two matrices; here they are realized as a serial
  arm of two horizontal prismatic joints (the project's choice). A serial
  Cartesian arm's first axis carries both carriages, so it must be the heavy
  one: joint 1 slides along world y (base rpy [0, 90, 90] turns z_0 onto y)
  with m_1 + m_2 = m_y, joint 2 along world x (alpha_1 = 90 deg turns z_1
  onto x) with m_2 = m_x: m_1 = 2.0 kg, m_2 = 0.5 kg, point masses. The
  joints are thus ordered (y, x): J_m = [[0, 1], [1, 0]] and M_m = diag(2.5,
  0.5) in joint order, which give the same J_m M_m^-1 J_m^T = diag(1/m_x,
  1/m_y) as the thesis's J_m = E_2, M_m = diag(m_x, m_y), and that product is
  all the chapter 4 indices use. Gravity [0, 0, -9.81] is perpendicular to
  both joints. The master is passive; no stroke limits are given.
convention: standard
angle_unit: deg
gravity: [0, 0, -9.81]
task: [x, y]                     # the hand position in the horizontal plane
base: { xyz: [0, 0, 0], rpy: [0, 90, 90] }
joints:
  - name: y
    type: prismatic
    a: 0
    alpha: 90
    d: 0
    theta: 0
    link:
      mass: 2.0
      com: [0, 0, 0]
      inertia: { xx: 0, yy: 0, zz: 0, xy: 0, xz: 0, yz: 0 }
  - name: x
    type: prismatic
    a: 0
    alpha: 0
    d: 0
    theta: 0
    link:
      mass: 0.5
      com: [0, 0, 0]
      inertia: { xx: 0, yy: 0, zz: 0, xy: 0, xz: 0, yz: 0 }
