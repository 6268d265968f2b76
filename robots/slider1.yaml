# 1-DOF prismatic "arm" of the 1-DOF master-slave model of Yokokohji (1991),
# chapters 2-3 (eqs. 2.1, 2.2; simulation set-up of section 3.4).
name: slider1
description: >-
  One-DOF master (or identical slave) arm of Y. Yokokohji, "Analysis and
  Design of Master-Slave Teleoperation Systems", doctoral thesis, Kyoto
  University, 1991: the arm dynamics tau_m + f_m = m_m xdd_m + b_m xd_m (eqs.
  2.1, 2.2) with the values of the simulation of section 3.4 (also used in the
  numerical example of section 2.4.2): m_m = m_s = 2.0 kg, b_m = b_s = 0.2
  Ns/m. Modelled as a single prismatic joint whose variable is the arm
  displacement x. The thesis does not say how the axis is oriented; it is made
  horizontal so that gravity does not act along the joint: base rpy [0, 90, 0]
  (pitch 90 deg about y) turns the joint axis z_0 onto the world x axis, while
  gravity stays [0, 0, -9.81] in world coordinates. The moving link is a
  point-like 2.0 kg mass at the origin of its frame (COM [0, 0, 0], zero
  inertia: no rotation occurs). No stroke limits are given. The object (m_w,
  b_w, c_w) and operator (m_op, b_op, c_op) models of the same chapters are
  not part of the arm.
convention: standard
angle_unit: deg
gravity: [0, 0, -9.81]
task: [x]                     # the tool components a task-space controller controls
base: { xyz: [0, 0, 0], rpy: [0, 90, 0] }
joints:
  - name: x
    type: prismatic
    a: 0
    alpha: 0
    d: 0
    theta: 0
    viscous: 0.2
    link:
      mass: 2.0
      com: [0, 0, 0]
      inertia: { xx: 0, yy: 0, zz: 0, xy: 0, xz: 0, yz: 0 }
