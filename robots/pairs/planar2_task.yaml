# The task-space law (5.15)-(5.16) of Yokokohji (1991) on the 2-DOF arms of
# Table 5.1 in different configurations: the simulation of Fig. 5.4.
name: planar2_task
description: >-
  The control scheme for master and slave arms of different configurations
  realizing ideal response III in task space, (5.15)-(5.16), of Y.
  Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, section 5.3, as simulated in
  section 5.5 (Fig. 5.4, L1807): the planar 2-DOF arms of Table 5.1 in a
  horizontal plane, task [x, y] of the tip, K1 = diag(20) 1/s, K2 =
  diag(100) 1/s^2, K_mf = K_sf = 0 (CONTROL.md 2.6 and 6.3; (5.16) printed
  with K_mf in the slave's force term is a typo for K_sf). The two arms have
  the same dynamics but different initial postures and bases (Fig. 5.3, as
  CONTROL.md 6.3 proposes it since the figure is missing): the master on the
  world origin at (90, -90) deg, the slave on (2, 0) m at (90, 90) deg, both
  tips at (1, 1) m; the robot files measure the joints from those postures,
  so q = 0 is the initial state. The identification errors of the
  simulation (+10 % master, -10 % slave) belong to a scenario, not to the
  pair.
master: ../planar2_ch5_master.yaml
slave: ../planar2_ch5_slave.yaml
task: [x, y]
law: ideal_iii
gains: { k1: [20, 20], k2: [100, 100], k_mf: [0, 0], k_sf: [0, 0] }
