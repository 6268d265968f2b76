# A six-DOF scenario [proposed; the thesis simulates no six-DOF pair] for the
# task-space law with intervenient impedance (5.20)-(5.21) of Y. Yokokohji,
# "Analysis and Design of Master-Slave Teleoperation Systems", doctoral
# thesis, Kyoto University, 1991, section 5.3.3, on a PUMA 560 master and a
# Stanford arm slave in full 6-D task space (CONTROL.md 2.6 and 1.4;
# simulation rules CONTROL.md 6.1). Every value below is assumed.
#
# - pair: ../pairs/puma560_stanford.yaml (its gains and impedance are that
#   file's [proposed] values).
# - operator: an impedance on all six task components, gripping the master's
#   tool, its spring at rest at the start: mass 1 kg per translation, 0.05 kg
#   m^2 per rotation; damping 20 N s/m / 1 N m s/rad; stiffness 200 N/m / 5 N
#   m/rad.
# - input: tau_op = A (1 - cos(2 pi t)), A = [2, 1, 1.5] N on x, y, z and
#   [0.1, 0.1, 0.1] N m on rx, ry, rz, 1 Hz.
# - environment: an object held by the slave's tool from the start, at rest
#   there: on the translations soft and massless (damping 5 N s/m, stiffness
#   100 N/m), on the rotations an inertia of 0.01 kg m^2 about each axis (no
#   spring, no damper). The inertia is needed: the pair's intervenient mass on
#   the rotations, M^ = 0.01 kg m^2, is comparable to or above the wrists' own
#   inertia at the tool (their last links' moments are 4e-5 to 1.3e-2 kg m^2),
#   and under M1 the sampled loop through the measured accelerations then
#   grows by about M^ / (2 Lambda_s) per sample where the slave's rotations
#   are free (the 1-DOF form of (3.22)-(3.23) under M1: the common-mode
#   acceleration is multiplied by (Lambda - M^/2) / (Lambda + m_w) each
#   sample): with free rotations the run diverges within 20 samples at any Ts
#   (tried 1 ms to 0.01 ms), with 0.002 kg m^2 within 0.3 s, with 0.005 kg m^2
#   or more it is stable. Under M0 free rotations are stable.
# - Ts = 1 ms with 4 RK4 steps per period (0.25 ms), measurement left_limit
#   (M1), 2.0 s, exact models.
# - start: the pair's tools correspond at q = 0 (Correspondence::at_zero: the
#   slave's tool pose mapped by p_m0 - p_s0 and R_s0^T R_m0), where both arms
#   are at a wrist singularity (q_5 = 0) and the Stanford arm's prismatic
#   joint is at d = 0, below its stroke [0.3048, 1.27] m. So both arms start
#   elsewhere, with the mapped tools together (e = 0): the PUMA at q_m = (0,
#   80, 15, 85, 50, 75) deg, the Stanford arm at the solution of its inverse
#   kinematics for the pose the correspondence maps the PUMA's onto (position
#   p_s0 + (p_m - p_m0), rotation R_m R_m0^T R_s0; solved by Newton's method
#   to 1e-16 and written to 9 decimals, which leaves an error below 1e-11 m).
#   The PUMA's neighbourhood of (0, -30, 30, 0, 45, 0) deg does not work:
#   there the mapped tool is 0.26 m from the Stanford arm's shoulder, nearer
#   than the 0.34 m its stroke allows. Singular values of the task Jacobians
#   at the start (m and rad mixed): PUMA 0.217 to 1.74, Stanford 0.474 to
#   1.55; every joint within its limits.
description: >-
  A six-DOF scenario [proposed] for the law (5.20)-(5.21) of Y. Yokokohji,
  "Analysis and Design of Master-Slave Teleoperation Systems", doctoral
  thesis, Kyoto University, 1991, section 5.3.3: PUMA 560 master, Stanford
  arm slave, full 6-D task, a soft object with a rotational inertia
  (CONTROL.md 2.6, 6.1).
pair: ../pairs/puma560_stanford.yaml
operator:
  mass: [1, 1, 1, 0.05, 0.05, 0.05]
  damping: [20, 20, 20, 1, 1, 1]
  stiffness: [200, 200, 200, 5, 5, 5]
input: { kind: raised_cosine, amplitude: [2, 1, 1.5, 0.1, 0.1, 0.1], frequency: 1 }
environment: { mass: [0, 0, 0, 0.01, 0.01, 0.01], damping: [5, 5, 5, 0, 0, 0], stiffness: [100, 100, 100, 0, 0, 0] }
duration: 2.0
sampling: 0.001
substeps: 4
measurement: left_limit
start:                        # deg on the revolute joints, m on the Stanford arm's prismatic joint 3
  master: [0, 80, 15, 85, 50, 75]
  slave: [161.232606245, 91.697114469, 0.809399890, -6.888760671, -68.977134225, -13.480456618]
