# The task-space law with intervenient impedance (5.20)-(5.21) of Yokokohji
# (1991) on the 3-DOF planar arms of chapter 6, task [x, y, rz].
name: planar3_operator
description: >-
  The general control scheme with intervenient impedance, (5.20)-(5.21), of
  Y. Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, section 5.3.3 (CONTROL.md 2.6), on
  the isomorphic planar 3-DOF master and slave arms "RATSU-WAN" of chapter 6,
  which were designed after the operator-arm model of Table 6.1 (section
  6.2.2): both arms planar3_bent.yaml (planar3.yaml measured from a bent
  elbow, so that q = 0 is regular), on the same base, in the task of the
  tip's position and the wrist's rotation [x, y, rz] (CONTROL.md 1.5: n_t = n
  = 3). The thesis's chapter 6 experiments move one joint only and give no
  multi-DOF gains; these are [proposed]: K1 = diag(20) 1/s and K2 =
  diag(100) 1/s^2 as in chapters 3 and 5, K_mf = K_sf = 0, M^ = 0.5 kg (1e-3
  kg m^2 for rz), B^ = 1 N s/m (0.01 N m s/rad), C^ = 0, A_lambda = 0.1 1/kg
  on x and y and 0 on rz. The spring's rest defaults to the tools' pose at q
  = 0; it is written here to show the form (position in m, rpy in degrees).
master: ../planar3_bent.yaml
slave: ../planar3_bent.yaml
task: [x, y, rz]
law: intervenient
gains: { k1: [20, 20, 20], k2: [100, 100, 100], k_mf: [0, 0, 0], k_sf: [0, 0, 0] }
impedance:
  m: [0.5, 0.5, 0.001]
  b: [1, 1, 0.01]
  c: [0, 0, 0]
  lambda: [0.1, 0.1, 0]
  rest: { position: [0.25, 0.30, 0], rpy: [0, 0, 0] }
