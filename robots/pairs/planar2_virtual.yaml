# The joint-space law with an intervenient virtual arm (5.39)-(5.40) of
# Yokokohji (1991) on the isomorphic 2-DOF arms of Table 5.1.
name: planar2_virtual
description: >-
  The control scheme for isomorphic master and slave arms with an
  intervenient virtual arm, (5.39)-(5.40), of Y. Yokokohji, "Analysis and
  Design of Master-Slave Teleoperation Systems", doctoral thesis, Kyoto
  University, 1991, section 5.4.2 (CONTROL.md 2.7): J_m^T f_m - J_s^T f_s =
  M~ qdd_ms + h~ + B~ qd_ms + C~ (q_ms - q_ref) and e'' + Gamma_1 e' + Gamma_2
  e = A~ tau_fms. Arms: planar2.yaml (Table 5.1) on the same base; virtual
  arm: planar2_virtual.yaml (the same kinematics, a quarter of the mass and
  inertia, no gravity, no friction). The thesis simulates only (5.35)-(5.36);
  these numbers are [proposed]: Gamma_1 = diag(20), Gamma_2 = diag(100) and
  Gamma_mf = Gamma_sf = 0 as in Fig. 5.5, B~ = diag(1) N m s/rad, C~ = 0, A~
  = 0, which is ideal response I (the operator feels the object through the
  virtual arm and a joint damper; section 5.4.3 recommends a small
  intervenient inertia where joint accelerometers are used). q_ref defaults
  to 0.
master: ../planar2.yaml
slave: ../planar2.yaml
law: isomorphic_virtual
gains: { g1: [20, 20], g2: [100, 100], g_mf: [0, 0], g_sf: [0, 0] }
impedance: { b: [1, 1], c: [0, 0], lambda: [0, 0] }
virtual_arm: ../planar2_virtual.yaml
