# Force-reflecting servo of the one-DOF experiments of Yokokohji (1991),
# chapter 6, on the tip-mass arms of the simulation analog (CONTROL.md 6.4).
name: ch6_force_reflecting_servo
description: >-
  Force-reflecting servo of the one-DOF experiments of Y. Yokokohji,
  "Analysis and Design of Master-Slave Teleoperation Systems", doctoral
  thesis, Kyoto University, 1991, section 6.3.3 (L2080-2112), printed there
  in chapter 6's force signs as tau_m = f6_s + K_f (f6_s - f6_m); in chapter
  2's signs (f6 = -f, CONTROL.md 2.2 and 2.5) tau_m = -f_s + K_f (f_m - f_s),
  K_mfm = K_f = 0.3, K_mfs = 1 + K_f = 1.3. The slave is the chapter 6
  position servo tau_s = K_v (v_m - v_s) + K_p (x_m - x_s) with the
  experiments' gains K_p = 1406.1 N/m and K_v = 163.5 N s/m, damping the
  velocity error (damping: error: K_spm = K_sps = K_p, K'_spm = K'_sps =
  K_v). Master and slave are the tip-mass arms of the simulation analog of
  CONTROL.md 6.4 (slider1_ch6.yaml, Mbar = 5.48 kg, b = 0).
master: ../slider1_ch6.yaml
slave: ../slider1_ch6.yaml
law: force_reflecting_servo
gains: { kp: 1406.1, kv: 163.5, kf: 0.3, damping: error }
