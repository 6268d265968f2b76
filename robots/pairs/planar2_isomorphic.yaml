# The joint-space law (5.35)-(5.36) of Yokokohji (1991) on the isomorphic
# 2-DOF arms of Table 5.1: the simulation of Fig. 5.5.
name: planar2_isomorphic
description: >-
  The control scheme for isomorphic master and slave arms realizing ideal
  response III in joint space, (5.35)-(5.36), of Y. Yokokohji, "Analysis and
  Design of Master-Slave Teleoperation Systems", doctoral thesis, Kyoto
  University, 1991, section 5.4.1, as simulated in section 5.5 (Fig. 5.5,
  L1809): the planar 2-DOF arms of Table 5.1 (planar2.yaml) on the same base,
  Gamma_1 = diag(20) 1/s, Gamma_2 = diag(100) 1/s^2, Gamma_mf = Gamma_sf = 0
  (CONTROL.md 2.7 and 6.3). The law uses no Jacobian inverse, so it holds at
  singular postures too; the simulation starts both arms at the operator's
  posture (0, 90) deg (the exoskeleton posture), given by the scenario.
master: ../planar2.yaml
slave: ../planar2.yaml
law: isomorphic_ideal_iii
gains: { g1: [20, 20], g2: [100, 100], g_mf: [0, 0], g_sf: [0, 0] }
