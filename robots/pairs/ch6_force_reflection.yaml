# Force reflection of the one-DOF experiments of Yokokohji (1991), chapter 6,
# on the tip-mass arms of the simulation analog (CONTROL.md 6.4).
name: ch6_force_reflection
description: >-
  Force reflection of the one-DOF experiments of Y. Yokokohji, "Analysis and
  Design of Master-Slave Teleoperation Systems", doctoral thesis, Kyoto
  University, 1991, section 6.3.3 (L2097), printed there in chapter 6's force
  signs as tau_m = f6_s; in chapter 2's signs (f6 = -f, CONTROL.md 2.2 and
  2.5) tau_m = -f_s (K_mfs = 1). The slave is the chapter 6 position servo
  tau_s = K_v (v_m - v_s) + K_p (x_m - x_s) with the experiments' gains K_p =
  1406.1 N/m and K_v = 163.5 N s/m, damping the velocity error (damping:
  error: K_spm = K_sps = K_p, K'_spm = K'_sps = K_v). Master and slave are
  the tip-mass arms of the simulation analog of CONTROL.md 6.4
  (slider1_ch6.yaml, Mbar = 5.48 kg, b = 0).
master: ../slider1_ch6.yaml
slave: ../slider1_ch6.yaml
law: force_reflection
gains: { kp: 1406.1, kv: 163.5, damping: error }
