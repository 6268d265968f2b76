# The task-space law with intervenient impedance (5.20)-(5.21) of Yokokohji
# (1991) in full 6-D task space: a PUMA 560 master and a Stanford arm slave.
name: puma560_stanford
description: >-
  The general control scheme with intervenient impedance for master and
  slave arms of different configurations, (5.20)-(5.21), of Y. Yokokohji,
  "Analysis and Design of Master-Slave Teleoperation Systems", doctoral
  thesis, Kyoto University, 1991, section 5.3.3 (CONTROL.md 2.6; (5.20) and
  (5.21) printed with x_ms for xdd_ms in the bracket are typos), on two
  six-DOF arms of different kinematics: master robots/puma560.yaml, slave
  robots/stanford.yaml, task the full tool pose [x, y, z, rx, ry, rz] (the
  orientation error is (7.10), CONTROL.md 1.4). The slave's motion is mapped
  into the master's space so that the two tools' poses at q = 0 correspond.
  The thesis gives no numbers for a six-DOF pair; these are [proposed]: K1 =
  diag(20) 1/s and K2 = diag(100) 1/s^2 as in the simulations of chapters 3
  and 5, K_mf = K_sf = 0; intervenient mass M^ = 1 kg (0.01 kg m^2 for
  rotations), B^ = 5 N s/m (0.1 N m s/rad), C^ = 0, A_lambda = 0.1 1/kg on
  the positions and 0 on the rotations. The spring's rest defaults to the
  tools' pose at q = 0. Both arms are at a wrist singularity at q = 0 (q_5 =
  0; the Stanford arm's prismatic joint is also at d = 0 there, below its
  stroke), so loading this pair warns: start away from q = 0.
master: ../puma560.yaml
slave: ../stanford.yaml
task: [x, y, z, rx, ry, rz]
law: intervenient
gains:
  k1: [20, 20, 20, 20, 20, 20]
  k2: [100, 100, 100, 100, 100, 100]
  k_mf: [0, 0, 0, 0, 0, 0]
  k_sf: [0, 0, 0, 0, 0, 0]
impedance:
  m: [1, 1, 1, 0.01, 0.01, 0.01]
  b: [5, 5, 5, 0.1, 0.1, 0.1]
  c: [0, 0, 0, 0, 0, 0]
  lambda: [0.1, 0.1, 0.1, 0, 0, 0]
