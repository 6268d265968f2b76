# 2-link planar master/slave arm of Yokokohji (1991), Table 5.1
# ("Master & Slave" columns). Standard D-H, arm moving in a horizontal plane.
name: planar2
description: >-
  Two-link planar master (and identical slave) arm of the simulation of Y.
  Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, section 5.5, Table 5.1 "Parameters
  of master and slave arms, and operator arm", columns "Master & Slave": link
  lengths l_1 = l_2 = 1.0 m, masses m_1 = m_2 = 2.0 kg, l_g1 = l_g2 = 0.5 m
  (read as the distance of the centre of gravity from joint i; it is l_i/2, so
  the reading does not matter), inertia I~_1 = I~_2 = 1.0 kg m^2, viscous
  friction b_i given as "-" (none), so viscous = 0. The thesis simulates the
  arms "in a two dimensional plane" (section 5.5) with the environment in x
  and y, so the plane is horizontal here: all joint axes are vertical (z),
  gravity [0, 0, -9.81] is along them and produces no joint torque. Standard
  D-H with link frame i at the distal end of link i, x along the link: COM at
  x = -(l_i - l_gi) = -0.5 m. Assumptions: I~_i is taken as the moment of
  inertia about the centre of mass about the joint-axis direction (zz), as the
  thesis's hat-I of Tables 4.1 and 6.1 (which equal m l^2/12 there) and its
  chapter 7 notation (inertia about the gravity centre); the table does not
  say so explicitly (a uniform rod would have m l^2/12 = 0.167 kg m^2; the
  table value is kept). The moments about the other axes do not enter the
  joint torques of this planar arm and are not given; they are set as for a
  slender rod along x (xx = 0, yy = zz). No joint limits are given. The base
  positions used in the simulation (Fig. 5.3) are not given numerically; the
  base is at the world origin.
convention: standard
angle_unit: deg
gravity: [0, 0, -9.81]
task: [x, y]                     # the tool components a task-space controller controls
joints:
  - name: j1
    type: revolute
    a: 1.0
    alpha: 0
    d: 0
    theta: 0
    viscous: 0
    link:
      mass: 2.0
      com: [-0.5, 0, 0]
      inertia: { xx: 0, yy: 1.0, zz: 1.0, xy: 0, xz: 0, yz: 0 }
  - name: j2
    type: revolute
    a: 1.0
    alpha: 0
    d: 0
    theta: 0
    viscous: 0
    link:
      mass: 2.0
      com: [-0.5, 0, 0]
      inertia: { xx: 0, yy: 1.0, zz: 1.0, xy: 0, xz: 0, yz: 0 }
