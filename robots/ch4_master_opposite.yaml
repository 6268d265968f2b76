# Articulated master of cases (ia-1), (ia-2) of Yokokohji (1991), section
# 4.3.3: the Table 4.1 arm, its base at the "opposite origin".
name: ch4_master_opposite
description: >-
  Articulated master arm of cases (ia-1) and (ia-2) of the numerical example
  of Y. Yokokohji, "Analysis and Design of Master-Slave Teleoperation
  Systems", doctoral thesis, Kyoto University, 1991, section 4.3.3: "an
  articulated type master arm which is identical with the operator arm"
  (Table 4.1: l_1 = 0.25 m, l_2 = 0.30 m, l_g1 = 0.125 m, l_g2 = 0.15 m, m_1 =
  m_2 = 1.5 kg, I^_1 = 0.0078, I^_2 = 0.0113 kg m^2 about the centre of mass;
  exactly as robots/ch4_operator.yaml), "the case when the position of the
  first joint of each arm is apart just sum of the length of link 1 and 2,
  l_1 + l_2" ("opposite origin"). Fig. 4.3 is missing from the thesis; as
  CONTROL.md 5.4 proposes, with the operator's shoulder at the world origin
  facing +y, this base is at (0, l_1 + l_2) = (0, 0.55) m with the same axes.
  The master is passive (no joint torque). Horizontal plane: joint axes
  vertical, gravity along them.
convention: standard
angle_unit: deg
gravity: [0, 0, -9.81]
task: [x, y]                     # the hand position in the horizontal plane
base: { xyz: [0, 0.55, 0], rpy: [0, 0, 0] }
joints:
  - name: shoulder
    type: revolute
    a: 0.25
    alpha: 0
    d: 0
    theta: 0
    link:
      mass: 1.5
      com: [-0.125, 0, 0]
      inertia: { xx: 0.0039, yy: 0.0039, zz: 0.0078, xy: 0, xz: 0, yz: 0 }
  - name: elbow
    type: revolute
    a: 0.30
    alpha: 0
    d: 0
    theta: 0
    link:
      mass: 1.5
      com: [-0.15, 0, 0]
      inertia: { xx: 0.00565, yy: 0.00565, zz: 0.0113, xy: 0, xz: 0, yz: 0 }
