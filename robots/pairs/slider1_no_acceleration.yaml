# A special case of the law with intervenient impedance (3.22)-(3.23) of
# Yokokohji (1991): the intervenient mass that needs no acceleration signal.
name: slider1_no_acceleration
description: >-
  The general control scheme with intervenient impedance, (3.22)-(3.23), of
  Y. Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, section 3.3, in the special case
  of L1037 (CONTROL.md 2.4): with m^ = 2 m_m / (1 + k_mf) = 2 m_s / (1 +
  k_sf) the law has no acceleration term. Here m_m = m_s = 2.0 kg
  (slider1.yaml) and k_mf = k_sf = 0, so m^ = 4.0 kg; k1 = 20 1/s, k2 = 100
  1/s^2, b^ = 1.0 N s/m, c^ = 0, lambda = 0.1 1/kg as in chapter 3's case 3.
  The generated controller reads neither arm's acceleration (a test checks
  it).
master: ../slider1.yaml
slave: ../slider1.yaml
law: intervenient
gains: { k1: 20, k2: 100, k_mf: 0, k_sf: 0 }
impedance: { m: 4.0, b: 1.0, c: 0, lambda: 0.1 }
