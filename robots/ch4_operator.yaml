# 2-link planar operator-arm model of Yokokohji (1991), chapter 4, Table 4.1,
# with the geometry of the project's control specification (CONTROL.md 5.4).
name: ch4_operator
description: >-
  Two-link planar model of the human operator's arm of the numerical example
  of Y. Yokokohji, "Analysis and Design of Master-Slave Teleoperation
  Systems", doctoral thesis, Kyoto University, 1991, section 4.3.3, Table 4.1
  "Parameters of operator arm model" (repeated in Table 6.1): link lengths
  l_1 = 0.25 m, l_2 = 0.30 m, centres of mass l_g1 = 0.125 m, l_g2 = 0.15 m
  from joint i, masses m_1 = m_2 = 1.5 kg, moments of inertia I^_1 = 0.0078,
  I^_2 = 0.0113 kg m^2 about the centre of mass (the table's values, m l^2/12
  rounded; they are used as printed). The arm moves in the horizontal plane
  (Fig. 4.2, "operator arm model in the horizontal plane"): joint axes
  vertical (z), gravity [0, 0, -9.81] along them gives no joint torque.
  Standard D-H with link frame i at the distal end of link i, x along the
  link: COM at x = -(l_i - l_gi). Only zz enters a planar arm's dynamics; xx
  = yy = zz/2 meets the triangle inequality. The joint torque limits tau_max
  = (15, 10) N m of the table are not part of a robot file; the chapter 4
  analysis (symdyn::analysis::manipulability) supplies them. No joint limits
  or friction are given. Fig. 4.3 (base placement) is missing from the
  thesis; as CONTROL.md 5.4 proposes, the shoulder is at the world origin,
  the operator faces +y and holds the elbow sign +1 (q_2 > 0, right arm).
  The same file is the master of cases (ib-1) and (ib-2) ("identical with the
  operator arm", "same origin").
convention: standard
angle_unit: deg
gravity: [0, 0, -9.81]
task: [x, y]                     # the hand position in the horizontal plane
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
