# The joint-space law with an intervenient virtual arm (5.39)-(5.40) of
# Yokokohji (1991) in the special case of L1772 that reads no acceleration.
name: planar2_virtual_no_acceleration
description: >-
  The control scheme for isomorphic master and slave arms with an
  intervenient virtual arm, (5.39)-(5.40), of Y. Yokokohji, "Analysis and
  Design of Master-Slave Teleoperation Systems", doctoral thesis, Kyoto
  University, 1991, section 5.4.2, in the special case of L1772 without
  acceleration measurement (CONTROL.md 2.7): Gamma_mf = 2 M_m M~^-1 - E and
  Gamma_sf = 2 M_s M~^-1 - E, which depend on the posture, so symdyn writes
  the law in its reduced form (the acceleration terms cancel exactly): each
  arm follows the virtual arm's forward dynamics under the two arms' joint
  forces, w = -M~^-1 (h~ + B~ qd_ms + C~ (q_ms - q_ref) + tau_fs - tau_fm),
  corrected by the error dynamics. The properties are (5.37) and (5.38) as
  for the law as written. Arms: planar2.yaml (Table 5.1) on the same base;
  virtual arm planar2_virtual.yaml (as planar2_virtual). [proposed]
  Gamma_1 = diag(20) 1/s, Gamma_2 = diag(100) 1/s^2, B~ = diag(1) N m s/rad,
  C~ = 0, A~ = 0. The generated controller reads neither arm's acceleration
  (a test checks it).
master: ../planar2.yaml
slave: ../planar2.yaml
law: isomorphic_virtual
gains: { g1: [20, 20], g2: [100, 100], special_case: no_acceleration }
impedance: { b: [1, 1], c: [0, 0], lambda: [0, 0] }
virtual_arm: ../planar2_virtual.yaml
