# Homogeneous-inertia master of case (iii) of Yokokohji (1991), section
# 4.3.3: J_m = E_2, M_m = diag(1.5, 1.5) kg (4.16)-(4.17).
name: ch4_master_homogeneous
description: >-
  Homogeneous-inertia master arm of case (iii) of the numerical example of
  Y. Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, section 4.3.3, eqs. (4.16)-(4.17):
  J_m = E_2, M_m = diag(m_x, m_y) with m_x = m_y = 1.5 kg, "an ideally
  homogeneous inertia arm which keeps the same inertia at any posture" (the
  type of Ioi et al., reference [44]; the thesis models it only by these two
  matrices). Realized here (the project's choice) as the serial Cartesian arm
  of robots/ch4_master_cartesian_2.yaml (joint 1 along world x carrying the
  y carriage, joint 2 along world y; M_m = diag(m_1 + m_2, m_2)) with a
  massless x carriage: m_1 = 0, m_2 = 1.5 kg, so that M_m = 1.5 E_2 and J_m
  = E_2 exactly. The massless carriage is an idealization, as is the
  thesis's. Gravity [0, 0, -9.81] is perpendicular to both joints. The
  master is passive; no stroke limits are given.
convention: standard
angle_unit: deg
gravity: [0, 0, -9.81]
task: [x, y]                     # the hand position in the horizontal plane
base: { xyz: [0, 0, 0], rpy: [0, 90, 0] }
joints:
  - name: x
    type: prismatic
    a: 0
    alpha: -90
    d: 0
    theta: 0
    link:
      mass: 0
      com: [0, 0, 0]
      inertia: { xx: 0, yy: 0, zz: 0, xy: 0, xz: 0, yz: 0 }
  - name: y
    type: prismatic
    a: 0
    alpha: 0
    d: 0
    theta: 0
    link:
      mass: 1.5
      com: [0, 0, 0]
      inertia: { xx: 0, yy: 0, zz: 0, xy: 0, xz: 0, yz: 0 }
