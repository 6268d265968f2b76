# 2-link planar operator-arm model of Yokokohji (1991), Table 5.1
# ("Operator" columns). Standard D-H, arm moving in a horizontal plane.
name: operator2
description: >-
  Two-link planar model of the human operator's arm used in the simulation of
  Y. Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, section 5.5, Table 5.1 "Parameters
  of master and slave arms, and operator arm", columns "Operator": link
  lengths l_1 = l_2 = 1.0 m, masses m_1 = m_2 = 1.0 kg, l_g1 = l_g2 = 0.5 m
  (read as the distance of the centre of gravity from joint i; it is l_i/2, so
  the reading does not matter), inertia I~_1 = I~_2 = 0.5 kg m^2, joint
  viscous coefficients b_1 = b_2 = 0.5 Nms/rad (viscous here). The table also
  gives joint stiffnesses c_1 = c_2 = 1.0 Nm/rad ("at each joint of the
  operator, a rotational spring and a damper are attached"); this schema has
  no place for joint springs, so they are NOT modelled here and must be added
  by the user (tau_spring = -c_i q_i about the spring's rest angle, which the
  thesis does not give). The arm moves in the horizontal plane (section 5.5:
  "in a two dimensional plane"), so all joint axes are vertical (z) and
  gravity [0, 0, -9.81] along them produces no joint torque. Standard D-H with
  link frame i at the distal end of link i, x along the link: COM at x = -(l_i
  - l_gi) = -0.5 m. Assumptions: I~_i is taken as the moment of inertia about
  the centre of mass about the joint-axis direction (zz), as the thesis's
  hat-I of Tables 4.1 and 6.1 and its chapter 7 notation; the table does not
  say so explicitly (a uniform rod would have m l^2/12 = 0.083 kg m^2; the
  table value is kept). The other moments do not enter the joint torques of a
  planar arm and are not given; they are set as for a slender rod along x (xx
  = 0, yy = zz). No joint limits are given. The base position (Fig. 5.3) is
  not given numerically; it is at the world origin.
convention: standard
angle_unit: deg
gravity: [0, 0, -9.81]
task: [x, y]                     # the tool components a task-space controller controls
joints:
  - name: shoulder
    type: revolute
    a: 1.0
    alpha: 0
    d: 0
    theta: 0
    viscous: 0.5
    link:
      mass: 1.0
      com: [-0.5, 0, 0]
      inertia: { xx: 0, yy: 0.5, zz: 0.5, xy: 0, xz: 0, yz: 0 }
  - name: elbow
    type: revolute
    a: 1.0
    alpha: 0
    d: 0
    theta: 0
    viscous: 0.5
    link:
      mass: 1.0
      com: [-0.5, 0, 0]
      inertia: { xx: 0, yy: 0.5, zz: 0.5, xy: 0, xz: 0, yz: 0 }
