# Symmetric position servo on the 1-DOF arms of Yokokohji (1991), chapter 2.
name: slider1_position_servo
description: >-
  Symmetric position servo of Y. Yokokohji, "Analysis and Design of
  Master-Slave Teleoperation Systems", doctoral thesis, Kyoto University,
  1991, section 2.4.2 (L788-802), with the gains of its numerical example:
  tau_m = 500 (x_s - x_m) - 50 v_m, tau_s = 500 (x_m - x_s) - 50 v_s (each arm
  damps its own velocity, the chapter 2 setting; CONTROL.md 2.2: K_mpm = K_mps
  = -500, K'_mpm = -50, K_spm = K_sps = 500, K'_sps = 50). Master and slave
  are the 1-DOF arms of chapters 2-3 (m = 2.0 kg, b = 0.2 N s/m).
master: ../slider1.yaml
slave: ../slider1.yaml
law: symmetric_position_servo
gains: { kp: 500, kv: 50, damping: own }
