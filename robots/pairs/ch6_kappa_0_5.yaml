# The chapter 6 proposed type with dynamics-compensation coefficient kappa =
# 0.5 of Yokokohji (1991), on the tip-mass arms of the simulation analog
# (CONTROL.md 6.4).
name: ch6_kappa_0_5
description: >-
  The "proposed type" of the one-DOF experiments of Y. Yokokohji, "Analysis
  and Design of Master-Slave Teleoperation Systems", doctoral thesis, Kyoto
  University, 1991, section 6.3.3 (L2126-2138), in chapter 3's force signs
  (CONTROL.md 2.5): tau_m = kappa Mbar a_ms + K_v (v_s - v_m) + K_p (x_s -
  x_m) - f_ms, tau_s = kappa Mbar a_ms + K_v (v_m - v_s) + K_p (x_m - x_s) +
  f_ms, the law (3.22)-(3.23) with intervenient mass m^ = 2 (1 - kappa)
  Mbar. Gains of the experiments: Mbar = 5.48 kg (the identified equivalent
  tip mass), K_v = 163.5 N s/m, K_p = 1406.1 N/m, and kappa = 0.5:
  intervenient mass m^ = 2 (1 - kappa) Mbar = Mbar = 5.48 kg, the apparent
  mass of force reflection (L2138). Master and slave are the tip-mass arms
  of the simulation analog of CONTROL.md 6.4 (slider1_ch6.yaml, mass Mbar, b
  = 0, so the law's model is exact).
master: ../slider1_ch6.yaml
slave: ../slider1_ch6.yaml
law: kappa
gains: { kappa: 0.5, mass: 5.48, kv: 163.5, kp: 1406.1 }
