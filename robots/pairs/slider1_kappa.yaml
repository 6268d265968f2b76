# The chapter 6 proposed type with dynamics-compensation coefficient kappa (Yokokohji 1991).
name: slider1_kappa
description: >-
  The "proposed type" of the one-DOF experiments of Y. Yokokohji, "Analysis
  and Design of Master-Slave Teleoperation Systems", doctoral thesis, Kyoto
  University, 1991, section 6.3.3 (L2126-2138), in chapter 3's force signs
  (CONTROL.md 2.5): tau_m = kappa Mbar a_ms + K_v (v_s - v_m) + K_p (x_s -
  x_m) - f_ms, tau_s = kappa Mbar a_ms + K_v (v_m - v_s) + K_p (x_m - x_s) +
  f_ms, the law (3.22)-(3.23) with intervenient mass m^ = 2 (1 - kappa) Mbar.
  Gains of the experiments: K_v = 163.5 N s/m, K_p = 1406.1 N/m, and kappa =
  0.8, the practical upper bound found there. The thesis's Mbar = 5.48 kg is
  the identified equivalent tip mass of the experimental DD-arm; here the
  arms are the 1-DOF arms of chapters 2-3 (slider1.yaml, m = 2.0 kg), so Mbar
  is the slider's own mass, 2.0 kg [proposed] (the law compensates kappa of
  the arm's inertia; its viscosity b = 0.2 N s/m is not compensated, as the
  law assumes b = 0).
master: ../slider1.yaml
slave: ../slider1.yaml
law: kappa
gains: { kappa: 0.8, mass: 2.0, kv: 163.5, kp: 1406.1 }
