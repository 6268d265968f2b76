# A special case of the law with intervenient impedance (3.22)-(3.23) of
# Yokokohji (1991): the lambda that needs no force signal.
name: slider1_no_force
description: >-
  The general control scheme with intervenient impedance, (3.22)-(3.23), of
  Y. Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, section 3.3, in the special case
  of L1037 (CONTROL.md 2.4): with equal arm masses m_m = m_s = m, lambda =
  2 / m and k_mf = k_sf = 0 the law has no force term. Here m = 2.0 kg
  (slider1.yaml), so lambda = 1.0 1/kg; k1 = 20 1/s, k2 = 100 1/s^2, m^ =
  2.0 kg, b^ = 1.0 N s/m, c^ = 0 as in chapter 3's case 3. The generated
  controller reads neither arm's force (a test checks it).
master: ../slider1.yaml
slave: ../slider1.yaml
law: intervenient
gains: { k1: 20, k2: 100, k_mf: 0, k_sf: 0 }
impedance: { m: 2.0, b: 1.0, c: 0, lambda: 1.0 }
