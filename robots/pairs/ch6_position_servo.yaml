# Symmetric position servo of the one-DOF experiments of Yokokohji (1991),
# chapter 6, on the tip-mass arms of the simulation analog (CONTROL.md 6.4).
name: ch6_position_servo
description: >-
  Symmetric position servo of the one-DOF experiments of Y. Yokokohji,
  "Analysis and Design of Master-Slave Teleoperation Systems", doctoral
  thesis, Kyoto University, 1991, section 6.3.3 (L2080-2112), with the
  experiments' gains K_p = 1406.1 N/m and K_v = 163.5 N s/m: tau_m = K_v (v_s
  - v_m) + K_p (x_s - x_m), tau_s = K_v (v_m - v_s) + K_p (x_m - x_s). The
  chapter 6 servos damp the velocity error (damping: error; CONTROL.md 2.2:
  K_mpm = K_mps = -K_p, K'_mpm = K'_mps = -K_v, K_spm = K_sps = K_p, K'_spm =
  K'_sps = K_v); the law uses no force, so chapter 6's opposite force sign
  (CONTROL.md 2.5) does not enter. Master and slave are the tip-mass arms of
  the simulation analog of CONTROL.md 6.4 (slider1_ch6.yaml, Mbar = 5.48 kg,
  b = 0).
master: ../slider1_ch6.yaml
slave: ../slider1_ch6.yaml
law: symmetric_position_servo
gains: { kp: 1406.1, kv: 163.5, damping: error }
