# The law with intervenient impedance (3.22)-(3.23) of Yokokohji (1991), chapter 3 case 3.
name: slider1_intervenient
description: >-
  The general control scheme with intervenient impedance, (3.22)-(3.23), of
  Y. Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, section 3.3, with the parameters
  of case 3 of the simulation of section 3.4 (L1136): k1 = 20 1/s, k2 = 100
  1/s^2, m^ = 2.0 kg, b^ = 1.0 N s/m, c^ = 0, lambda = 0.1 1/kg, k_mf = k_sf
  = 0 (CONTROL.md 2.4 and 6.2): f_m - f_s = m^ a_ms + b^ v_ms + c^ x_ms and
  e'' + k1 e' + k2 e = lambda f_ms. The arms are the 1-DOF arms of chapters
  2-3 (slider1.yaml). The spring's rest defaults to the arms' position at q =
  0 (c^ = 0 here, so it does not act).
master: ../slider1.yaml
slave: ../slider1.yaml
law: intervenient
gains: { k1: 20, k2: 100, k_mf: 0, k_sf: 0 }
impedance: { m: 2.0, b: 1.0, c: 0, lambda: 0.1 }
