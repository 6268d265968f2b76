# Cartesian master of case (ii-2) of Yokokohji (1991), section 4.3.3:
# J_m = E_2, M_m = diag(m_x, m_y) = diag(2.5, 0.5) kg (4.16)-(4.17).
name: ch4_master_cartesian_2
description: >-
  Cartesian-coordinates master arm of case (ii-2) of the numerical example of
  Y. Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, section 4.3.3, eqs. (4.16)-(4.17):
  J_m = E_2 and M_m = diag(m_x, m_y) with m_x = 2.5 kg, m_y = 0.5 kg. The
  thesis gives only these two matrices; here they are realized as a serial
  arm of two horizontal prismatic joints (the project's choice): joint 1
  slides along the world x axis (base rpy [0, 90, 0] turns z_0 onto x) and
  carries the y carriage, joint 2 slides along world y (alpha_1 = -90 deg
  turns z_1 onto y). The x axis moves both carriages and the y axis only the
  second, so M_m = diag(m_1 + m_2, m_2): m_1 = m_x - m_y = 2.0 kg, m_2 = m_y =
  0.5 kg, point masses (no rotation occurs). The tool point is at x = q_1, y
  = q_2, so J_m = E_2 exactly. Gravity [0, 0, -9.81] is perpendicular to both
  joints. The master is passive; no stroke limits are given.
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
      mass: 2.0
      com: [0, 0, 0]
      inertia: { xx: 0, yy: 0, zz: 0, xy: 0, xz: 0, yz: 0 }
  - name: y
    type: prismatic
    a: 0
    alpha: 0
    d: 0
    theta: 0
    link:
      mass: 0.5
      com: [0, 0, 0]
      inertia: { xx: 0, yy: 0, zz: 0, xy: 0, xz: 0, yz: 0 }
