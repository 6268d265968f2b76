# The joint-space law with an intervenient virtual arm (5.39)-(5.40) of
# Yokokohji (1991) in the special case of L1772 that reads no force.
name: planar2_virtual_no_force
description: >-
  The control scheme for isomorphic master and slave arms with an
  intervenient virtual arm, (5.39)-(5.40), of Y. Yokokohji, "Analysis and
  Design of Master-Slave Teleoperation Systems", doctoral thesis, Kyoto
  University, 1991, section 5.4.2, in the special case of L1772 without
  force measurement (CONTROL.md 2.7): M_m = M_s = M_ms, Gamma_mf = Gamma_sf
  = 0 and A~ = 2 M_ms^-1 (a full matrix that depends on the posture, so the
  file gives no lambda): the force terms cancel, and each arm's torque is
  its inverse dynamics at qdd_ms -+ (Gamma_1 e' + Gamma_2 e)/2 less half of
  the virtual arm's Psi. (5.37) and (5.38), with that A~, hold exactly where
  both arms have the same inertia matrix (one robot file, so at q_m = q_s)
  and to first order in e elsewhere. Arms: planar2.yaml on the same base;
  virtual arm planar2_virtual.yaml. [proposed] Gamma_1 = diag(20) 1/s,
  Gamma_2 = diag(100) 1/s^2, B~ = diag(1) N m s/rad, C~ = 0. The generated
  controller reads neither arm's force (a test checks it).
master: ../planar2.yaml
slave: ../planar2.yaml
law: isomorphic_virtual
gains: { g1: [20, 20], g2: [100, 100], special_case: no_force }
impedance: { b: [1, 1], c: [0, 0] }
virtual_arm: ../planar2_virtual.yaml
