# The 3-link planar DD-arm of planar3.yaml (Yokokohji 1991, chapter 6), its
# joint coordinates measured from a bent-elbow working posture, so that the
# task-space laws start away from the stretched-out singularity at q = 0.
name: planar3_bent
description: >-
  The three-link planar direct-drive master (and slave) arm "RATSU-WAN" of Y.
  Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, chapter 6, with every number of
  robots/planar3.yaml (Table 6.3 lengths l_1 = 250 mm, l_2 = 300 mm, joint
  ranges +-160 deg for joints 1 and 2; link inertials of the operator-arm
  model of Table 6.1, m_1 = m_2 = 1.5 kg, l_g1 = 0.125 m, l_g2 = 0.15 m,
  hat-I_1 = 0.0078, hat-I_2 = 0.0113 kg m^2; wrist rotor inertia 7.8e-5 kg
  m^2 of Table 6.2; no friction; horizontal plane; see planar3.yaml for the
  reasoning). The one difference: the joint coordinates are measured from a
  working posture with the elbow bent, theta = (0, 90, -90) deg at q = 0
  (tip at (0.25, 0.30) m, tool x axis along the world x axis). At planar3's
  own q = 0 the arm is stretched out and its task Jacobian on [x, y, rz] is
  singular (det = l_1 l_2 sin q_2); the thesis's task-space laws (5.15)-(5.21)
  invert it (L1672), so a pair that starts at q = 0 needs a regular posture
  there. The posture is [proposed]: chapter 6 does not give the arms'
  postures in the experiments (in the 1-DOF experiments only joint 2 moves).
  The joint-2 range +-160 deg of Table 6.3, measured from the stretched arm,
  is [-250, 70] deg in these coordinates.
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
    theta: 90                          # the elbow bent at q = 0
    limits: [-250, 70]                 # +-160 deg from the stretched arm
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
    theta: -90                         # the tool along the world x axis at q = 0
    viscous: 0
    link:
      mass: 0
      com: [0, 0, 0]
      inertia: { xx: 3.9e-5, yy: 3.9e-5, zz: 7.8e-5, xy: 0, xz: 0, yz: 0 }
