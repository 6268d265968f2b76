# Master arm of the "different configuration" simulation of Yokokohji (1991),
# section 5.5, Fig. 5.4: the Table 5.1 arm of planar2.yaml, its joint
# coordinates measured from the initial posture of Fig. 5.3.
name: planar2_ch5_master
description: >-
  Master arm of the simulation of the task-space law (5.15)-(5.16) ("control
  scheme for different configuration arms", Fig. 5.4) of Y. Yokokohji,
  "Analysis and Design of Master-Slave Teleoperation Systems", doctoral
  thesis, Kyoto University, 1991, section 5.5: the arm of Table 5.1, columns
  "Master & Slave", exactly as robots/planar2.yaml (l_1 = l_2 = 1.0 m, m_1 =
  m_2 = 2.0 kg, l_g1 = l_g2 = 0.5 m, I~_1 = I~_2 = 1.0 kg m^2 about the
  centre of mass about the joint axis, no friction, horizontal plane: joint
  axes vertical, gravity along them). The thesis sets "different initial
  postures for the master and slave arms as shown in Fig. 5.3"; that figure
  is missing from the text, and the geometry is the one proposed in the
  project's control specification (CONTROL.md 6.3), which meets every
  constraint of the text: master base at the world origin, initial posture
  (90, -90) deg (elbow opposite to the slave's), tip at (1, 1) m, |sin q2| =
  1, far from singularity. The one difference from planar2.yaml is that the
  joint coordinates are measured from that posture: theta = 90 deg (joint 1)
  and -90 deg (joint 2) at q = 0, so that q = 0 is the initial posture, where
  simulations start and where the pair's master-slave correspondence is
  taken.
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
    theta: -90
    viscous: 0
    link:
      mass: 2.0
      com: [-0.5, 0, 0]
      inertia: { xx: 0, yy: 1.0, zz: 1.0, xy: 0, xz: 0, yz: 0 }
