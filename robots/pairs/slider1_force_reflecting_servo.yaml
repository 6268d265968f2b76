# Force-reflecting servo of Yokokohji (1991), chapter 2 and chapter 3 case 2.
name: slider1_force_reflecting_servo
description: >-
  Force-reflecting servo of Y. Yokokohji, "Analysis and Design of
  Master-Slave Teleoperation Systems", doctoral thesis, Kyoto University,
  1991, section 2.4.2 (L788-802) and case 2 of the simulation of section 3.4
  (L1130-1134): tau_m = -f_s + 2.5 (f_m - f_s) (K_mfm = 2.5, K_mfs = 3.5), the
  slave a position servo tau_s = 500 (x_m - x_s) - 50 v_s (K_spm = K_sps =
  500 N/m, K'_sps = 50 N s/m); CONTROL.md 2.2 and 6.2. Master and slave are
  the 1-DOF arms of chapters 2-3 (m = 2.0 kg, b = 0.2 N s/m).
master: ../slider1.yaml
slave: ../slider1.yaml
law: force_reflecting_servo
gains: { kp: 500, kv: 50, kf: 2.5, damping: own }
