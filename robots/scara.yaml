# SCARA R R P R (Adept Cobra 600 geometry), standard (distal) D-H.
# Kinematics and joint limits exactly as Corke's Robotics Toolbox for Python
# 1.5.0, rtb.models.DH.Cobra600(). NO published inertials were found: the link
# inertials below are PLACEHOLDERS (uniform bodies of assumed masses), see the
# description.
name: scara
description: >-
  SCARA arm, joints R R P R with all four axes parallel (vertical), standard
  D-H. Kinematics (a, alpha, d, theta, offsets 0) and joint limits (qlim) are
  exactly those of the Adept Cobra 600 model in Peter Corke's Robotics Toolbox
  for Python (roboticstoolbox-python) 1.5.0,
  roboticstoolbox/models/DH/Cobra600.py, rtb.models.DH.Cobra600() (the same as
  mdl_cobra600.m of the MATLAB Robotics Toolbox): d_1 = 0.387 m, a_1 = 0.325
  m, a_2 = 0.275 m, alpha_2 = 180 deg (so z_2 and the quill point down), joint
  3 prismatic (d_3 = q_3, offset 0, stroke [0, 0.210] m), joint 4 the tool
  roll; limits +-50 deg and +-88 deg for joints 1 and 2 as in the toolbox,
  none for joint 4. The toolbox model is kinematic only, and no published
  per-link masses, centres of mass or inertias of a SCARA could be found in a
  source that could be read (searched: Corke's toolboxes, ARTE, textbook and
  paper excerpts). THE INERTIALS ARE THEREFORE PLACEHOLDERS, chosen here and
  not taken from Adept or any publication, only so that the dynamics are well
  defined: link 1 (inner arm) m = 4 kg and link 2 (outer arm) m = 2 kg as
  uniform slender rods of lengths a_1 and a_2 along x (COM at x = -a/2 in the
  distal frame, xx = 0, yy = zz = m a^2/12, rounded to 6 significant digits);
  link 3 (quill) m = 1 kg as a uniform slender rod of the stroke length 0.210
  m above the frame-3 origin (z_3 points down, so COM at z = -0.105 m; xx = yy
  = m L^2/12, zz = 0); link 4 (tool flange) m = 0.5 kg as a thin disc of
  radius 0.04 m at its frame origin (zz = m r^2/2, xx = yy = m r^2/4). Replace
  them with real data when available. Gravity [0, 0, -9.81] acts along the
  vertical axes (on the prismatic joint only). No friction is modelled
  (viscous 0).
convention: standard
angle_unit: deg
gravity: [0, 0, -9.81]
task: [x, y, z, rz]                     # the tool components a task-space controller controls
joints:
  - name: shoulder
    type: revolute
    a: 0.325
    alpha: 0
    d: 0.387
    theta: 0
    limits: [-50, 50]
    viscous: 0
    link:   # PLACEHOLDER inertials
      mass: 4.0
      com: [-0.1625, 0, 0]
      inertia: { xx: 0, yy: 0.0352083, zz: 0.0352083, xy: 0, xz: 0, yz: 0 }
  - name: elbow
    type: revolute
    a: 0.275
    alpha: 180
    d: 0
    theta: 0
    limits: [-88, 88]
    viscous: 0
    link:   # PLACEHOLDER inertials
      mass: 2.0
      com: [-0.1375, 0, 0]
      inertia: { xx: 0, yy: 0.0126042, zz: 0.0126042, xy: 0, xz: 0, yz: 0 }
  - name: quill
    type: prismatic
    a: 0
    alpha: 0
    d: 0            # value at q = 0 (the toolbox's offset)
    theta: 0
    limits: [0, 0.210]   # metres
    viscous: 0
    link:   # PLACEHOLDER inertials
      mass: 1.0
      com: [0, 0, -0.105]
      inertia: { xx: 0.003675, yy: 0.003675, zz: 0, xy: 0, xz: 0, yz: 0 }
  - name: roll
    type: revolute
    a: 0
    alpha: 0
    d: 0
    theta: 0
    viscous: 0
    link:   # PLACEHOLDER inertials
      mass: 0.5
      com: [0, 0, 0]
      inertia: { xx: 0.0002, yy: 0.0002, zz: 0.0004, xy: 0, xz: 0, yz: 0 }
