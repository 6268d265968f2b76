# Force reflection on the 1-DOF arms of Yokokohji (1991), chapter 2.
name: slider1_force_reflection
description: >-
  Force reflection of Y. Yokokohji, "Analysis and Design of Master-Slave
  Teleoperation Systems", doctoral thesis, Kyoto University, 1991, section
  2.4.2 (L788-802): tau_m = -f_s (the slave's contact force fed back to the
  master, K_mfs = 1), the slave a position servo to the master, tau_s = 500
  (x_m - x_s) - 50 v_s, with the gains of the chapter 2 numerical example
  (CONTROL.md 2.2). Master and slave are the 1-DOF arms of chapters 2-3 (m =
  2.0 kg, b = 0.2 N s/m).
master: ../slider1.yaml
slave: ../slider1.yaml
law: force_reflection
gains: { kp: 500, kv: 50, damping: own }
