# Virtual arm of the isomorphic intervenient law (5.39)-(5.40) of Yokokohji
# (1991), section 5.4.2, for the planar2 master and slave of Table 5.1.
# Standard D-H, the kinematics of planar2.yaml; no gravity, no friction.
name: planar2_virtual
description: >-
  Virtual arm ("intervenient virtual arm", Fig. 5.2) of the control scheme
  (5.39)-(5.40) of Y. Yokokohji, "Analysis and Design of Master-Slave
  Teleoperation Systems", doctoral thesis, Kyoto University, 1991, section
  5.4.2, for the isomorphic pair of robots/planar2.yaml (Table 5.1, "Master &
  Slave"): "a virtual arm ... has the same configuration as that of the
  master and slave arms and its joint angle is q_ms". Its inertia matrix
  M~(q_ms) and Coriolis and centrifugal vector h~(q_ms, qd_ms) are this
  file's inverse dynamics; the thesis's h~ has no gravity term, so gravity is
  [0, 0, 0] here, and the joint viscosity B~ is a gain of the pair file, so
  the joints have no friction here. The kinematics are exactly those of
  planar2.yaml (link lengths l_1 = l_2 = 1.0 m, joint axes vertical, base at
  the world origin), as the isomorphic laws require. The thesis gives no
  numbers for the virtual arm; section 5.4.3 recommends "a small intervenient
  inertia", so [proposed] each link has a quarter of the Table 5.1 arm's
  mass and inertia: m_i = 0.5 kg, centre of mass at the middle of the link
  (l_gi = 0.5 m, COM at x = -0.5 m in the distal link frame), I~_i = 0.25 kg
  m^2 about the centre of mass about the joint axis (zz); the other moments,
  which do not enter the joint torques of a planar arm, as for a slender rod
  along x (xx = 0, yy = zz).
convention: standard
angle_unit: deg
gravity: [0, 0, 0]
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
      mass: 0.5
      com: [-0.5, 0, 0]
      inertia: { xx: 0, yy: 0.25, zz: 0.25, xy: 0, xz: 0, yz: 0 }
  - name: j2
    type: revolute
    a: 1.0
    alpha: 0
    d: 0
    theta: 0
    viscous: 0
    link:
      mass: 0.5
      com: [-0.5, 0, 0]
      inertia: { xx: 0, yy: 0.25, zz: 0.25, xy: 0, xz: 0, yz: 0 }
