# Ideal response III (3.17)-(3.18) of Yokokohji (1991), chapter 3 case 1.
name: slider1_ideal_iii
description: >-
  The control scheme realizing ideal response III, (3.17)-(3.18), of Y.
  Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, section 3.2, with the gains of
  case 1 of the simulation of section 3.4 (L1130): k1 = 20 1/s, k2 = 100
  1/s^2, k_mf = k_sf = 0 (CONTROL.md 2.3 and 6.2). It cancels both arms'
  dynamics (m = 2.0 kg, b = 0.2 N s/m, the models of slider1.yaml) and gives
  f_m = f_s and e'' + k1 e' + k2 e = 0. On these 1-DOF arms the task-space
  form (5.15)-(5.16) with the task [x] of slider1.yaml is exactly
  (3.17)-(3.18).
master: ../slider1.yaml
slave: ../slider1.yaml
law: ideal_iii
gains: { k1: 20, k2: 100, k_mf: 0, k_sf: 0 }
