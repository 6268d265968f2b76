# 1-DOF prismatic "arm" of the simulation analog of the one-DOF experiments of
# Yokokohji (1991), chapter 6 (CONTROL.md 6.4): the tip mass Mbar = 5.48 kg.
name: slider1_ch6
description: >-
  One-DOF master (or identical slave) arm of the simulation analog of the
  one-DOF experiments of Y. Yokokohji, "Analysis and Design of Master-Slave
  Teleoperation Systems", doctoral thesis, Kyoto University, 1991, section
  6.3.3 (L2080-2138), as the project's control specification proposes it
  (CONTROL.md 6.4): the experimental arm's joint 2 seen at its tip, x = l_2
  theta with l_2 = 0.3 m, as a point mass Mbar = 5.48 kg (the thesis's
  identified equivalent tip mass, joint inertia Mbar l_2^2 = 0.493 kg m^2)
  with no friction (b = 0, assumed: the thesis identifies none) and no mass
  beyond the force sensor. Modelled as robots/slider1.yaml is: a single
  prismatic joint whose variable is the tip displacement x, made horizontal
  (base rpy [0, 90, 0] turns the joint axis z_0 onto the world x axis) so
  that gravity [0, 0, -9.81] does not act along it; the moving link is a
  point mass at the origin of its frame (zero inertia). No stroke limits
  (the experimental arm reaches about 0.55 m).
convention: standard
angle_unit: deg
gravity: [0, 0, -9.81]
task: [x]                     # the tool components a task-space controller controls
base: { xyz: [0, 0, 0], rpy: [0, 90, 0] }
joints:
  - name: x
    type: prismatic
    a: 0
    alpha: 0
    d: 0
    theta: 0
    viscous: 0
    link:
      mass: 5.48
      com: [0, 0, 0]
      inertia: { xx: 0, yy: 0, zz: 0, xy: 0, xz: 0, yz: 0 }
