# Slave arm of the "different configuration" simulation of Yokokohji (1991),
# section 5.5, Fig. 5.4: the Table 5.1 arm of planar2.yaml on its own base,
# its joint coordinates measured from the initial posture of Fig. 5.3.
name: planar2_ch5_slave
description: >-
  Slave arm of the simulation of the task-space law (5.15)-(5.16) ("control
  scheme for different configuration arms", Fig. 5.4) of Y. Yokokohji,
  "Analysis and Design of Master-Slave Teleoperation Systems", doctoral
  thesis, Kyoto University, 1991, section 5.5: the arm of Table 5.1, columns
  "Master & Slave", exactly as robots/planar2.yaml (l_1 = l_2 = 1.0 m, m_1 =
  m_2 = 2.0 kg, l_g1 = l_g2 = 0.5 m, I~_1 = I~_2 = 1.0 kg m^2 about the
  centre of mass about the joint axis, no friction, horizontal plane). The
  thesis sets different initial postures for the two arms (Fig. 5.3) and,
  for the next simulation, says it changes "the initial posture and base
  position of the master and slave arms", so the bases differ here. Fig. 5.3
  is missing from the text; the geometry is the one proposed in the
  project's control specification (CONTROL.md 6.3): slave base at (2, 0) m
  in the master's world frame, initial posture (90, 90) deg, tip at (1, 1) m
  where the master's is, |sin q2| = 1. The slave's tip "is just attaching to
  the environment in the initial state" (section 5.5). Differences from
  planar2.yaml: base xyz [2, 0, 0], and theta = 90 deg on both joints at q =
  0, so that q = 0 is the initial posture.
convention: standard
angle_unit: deg
gravity: [0, 0, -9.81]
task: [x, y]                     # the tool components a task-space controller controls
base: { xyz: [2, 0, 0], rpy: [0, 0, 0] }
joints:
  - name: j1
    type: revolute
    a: 1.0
    alpha: 0
    d: 0
    theta: 90                    # joint 1 at q = 0: the initial posture of Fig. 5.3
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
    theta: 90
    viscous: 0
    link:
      mass: 2.0
      com: [-0.5, 0, 0]
      inertia: { xx: 0, yy: 1.0, zz: 1.0, xy: 0, xz: 0, yz: 0 }
