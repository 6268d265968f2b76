# The general 1-DOF law (2.5)-(2.6) of Yokokohji (1991): chapter 3 case 3 as its 16 gains.
name: slider1_general
description: >-
  The general linear 1-DOF master-slave control law (2.5)-(2.6) of Y.
  Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, section 2.2 (L524-534), with the
  16 gains of the law with intervenient impedance (3.22)-(3.23) for case 3 of
  the simulation of section 3.4 (k1 = 20, k2 = 100, m^ = 2.0 kg, b^ = 1.0 N
  s/m, c^ = 0, lambda = 0.1 1/kg, k_mf = k_sf = 0) on the arms m_m = m_s =
  2.0 kg, b_m = b_s = 0.2 N s/m, read off by the formulas of CONTROL.md 2.4
  (e.g. K''_mpm = m_m/2 - (1 + k_mf) m^/4 = 0.5, K'_mpm = -m_m k1/2 + b_m -
  (1 + k_mf) b^/4 = -20.05, K_mfm = (k_mf - 1)/2 + lambda m_m/4 = -0.45). It
  gives the same torques as slider1_intervenient.yaml (the spring c^ being
  0). Note the minus sign in front of every slave-signal gain in (2.5)-(2.6).
  Gains not written are 0.
master: ../slider1.yaml
slave: ../slider1.yaml
law: general_1dof
gains:
  K_mpm: -100
  Kd_mpm: -20.05
  Kdd_mpm: 0.5
  K_mfm: -0.45
  K_mps: -100
  Kd_mps: -19.75
  Kdd_mps: -0.5
  K_mfs: 0.45
  K_spm: 100
  Kd_spm: 19.75
  Kdd_spm: 0.5
  K_sfm: 0.45
  K_sps: 100
  Kd_sps: 20.05
  Kdd_sps: -0.5
  K_sfs: -0.45
