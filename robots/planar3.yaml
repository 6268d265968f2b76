# 3-link planar DD-arm ("RATSU-WAN" master/slave) of Yokokohji (1991), chapter 6.
# Lengths and joint ranges from Table 6.3; link inertials of links 1-2 from the
# operator-arm model of Table 6.1 (Table 6.3 gives none); see description.
name: planar3
description: >-
  Three-link planar direct-drive arm (2 DOF position + 1 DOF wrist) designed
  as master and slave arm of Y. Yokokohji, "Analysis and Design of
  Master-Slave Teleoperation Systems", doctoral thesis, Kyoto University,
  1991, chapter 6. From Table 6.3 "Specifications of the designed DD-arm":
  link lengths l_1 = 250 mm, l_2 = 300 mm, motion range joint 1 +-160 deg,
  joint 2 +-160 deg, joint 3 "no restriction" (no limits here). Table 6.3
  gives no masses or inertias, and the thesis publishes none for the DD-arm
  (section 6.2.2 only says they were estimated from the aluminium links and
  the motors; section 6.3.3 gives the identified equivalent mass about joint
  2, M-bar = 5.48 kg at l_2 = 0.3 m, i.e. about 0.49 kg m^2). Therefore, by
  combination: the inertials of links 1 and 2 are those of the operator-arm
  model of Table 6.1, which the arm was designed to match (section 6.2.2,
  policy (iii): same configuration and link lengths as the human-arm model):
  m_1 = m_2 = 1.5 kg, l_g1 = 0.125 m, l_g2 = 0.15 m, hat-I_1 = 0.0078 kg m^2,
  hat-I_2 = 0.0113 kg m^2 (uniform links, "inertia and location of the centre
  of gravity ... determined by assuming that mass of each link is uniformly
  distributed"); hat-I is the inertia about the COM about the joint-axis
  direction (zz); it equals m l^2/12, rounded. The real DD-arm is much heavier
  (its inertia about joint 2 is about 11 times that of this model). Link 3
  (wrist) has no length or mass in either table: a_3 = 0 (tool frame on the
  joint-3 axis) and, as the only published number, its inertia is the rotor
  inertia of the wrist motor B09-25 of Table 6.2, 7.8e-5 kg m^2 (zz), with
  mass 0 and xx = yy = zz/2 (thin disc), so that the mass matrix stays
  positive definite. Other moments of links 1 and 2 (not given, not entering
  the joint torques of a planar arm) as for a slender rod along x (xx = 0, yy
  = zz). Standard D-H, link frame i at the distal end of link i, x along the
  link: COM of link i at x = -(l_i - l_gi). The arm moves in a horizontal
  plane (it is isomorphic to the operator model of Fig. 6.1, "Operator arm
  model in a horizontal plane", and reaches objects on the base table, section
  6.2.2): joint axes vertical (z), gravity [0, 0, -9.81] along them, producing
  no joint torque. No friction is given (the control laws in section 6.3.3 use
  b_m = b_s = 0): viscous 0. Motor masses and inertias of joints 1 and 2
  (Table 6.2) are not modelled.
convention: standard
angle_unit: deg
gravity: [0, 0, -9.81]
task: [x, y, rz]                     # the tool components a task-space controller controls
joints:
  - name: shoulder
    type: revolute
    a: 0.25
    alpha: 0
    d: 0
    theta: 0
    limits: [-160, 160]
    viscous: 0
    link:
      mass: 1.5
      com: [-0.125, 0, 0]
      inertia: { xx: 0, yy: 0.0078, zz: 0.0078, xy: 0, xz: 0, yz: 0 }
  - name: elbow
    type: revolute
    a: 0.30
    alpha: 0
    d: 0
    theta: 0
    limits: [-160, 160]
    viscous: 0
    link:
      mass: 1.5
      com: [-0.15, 0, 0]
      inertia: { xx: 0, yy: 0.0113, zz: 0.0113, xy: 0, xz: 0, yz: 0 }
  - name: wrist
    type: revolute
    a: 0
    alpha: 0
    d: 0
    theta: 0
    viscous: 0
    link:
      mass: 0
      com: [0, 0, 0]
      inertia: { xx: 3.9e-5, yy: 3.9e-5, zz: 7.8e-5, xy: 0, xz: 0, yz: 0 }
