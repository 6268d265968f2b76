# Simulation analog [proposed by CONTROL.md 6.4] of the one-DOF experiments of
# Y. Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
# doctoral thesis, Kyoto University, 1991, chapter 6, section 6.3.3
# (L1940-2170): the symmetric position servo (chapter 6 setting: both arms
# damp the velocity error), task 3 (L2051-2079): a sponge pushed periodically.
# Laws and gains: CONTROL.md 2.2 and 2.5; the analog and its assumed values:
# CONTROL.md 6.4; measurement models and integration: CONTROL.md 6.1.
#
# Every value (thesis unless marked):
# - pair: ../pairs/ch6_position_servo.yaml, K_p = 1406.1 N/m, K_v = 163.5 N
#   s/m, damping the velocity error (L2080-2112; CONTROL.md 2.2); arms
#   [CONTROL.md 6.4]: 1-DOF tip masses Mbar = 5.48 kg, b = 0, no mass beyond
#   the force sensor (robots/slider1_ch6.yaml; x = l_2 theta at the
#   experimental arm's tip, l_2 = 0.3 m).
# - operator [assumed, CONTROL.md 6.4]: m_op = 1 kg, b_op = 20 N s/m, c_op =
#   200 N/m (chapter 3's c_op = 10 would push the free arm about 1 m, beyond
#   the 0.55 m reach).
# - input [assumed, CONTROL.md 6.4]: tau_op(t) = 5 - 5 cos(2 pi t) N from t =
#   0 (amplitude 5 N, frequency 1 Hz).
# - environment [assumed, CONTROL.md 6.4]: a sponge attached to the slave's
#   tip from the start, at rest there: m_w = 0, b_w = 5 N s/m, c_w = 300 N/m.
# - sampling Ts = 1.68 ms (the experiments' constant period); RK4 step Ts/8
#   [CONTROL.md 6.1], so substeps 8.
# - measurement: filtered at f_c = 19.8 Hz (M2: the velocity's backward
#   difference through a first-order low-pass; the thesis's digital filter of
#   cut-off 19.8 Hz, its order not given: first order assumed).
# - duration 3.0 s [assumed, CONTROL.md 6.4]: round(3.0 / 0.00168) = 1786
#   samples, so the run ends at t = 3.00048 s.
# - exact models (no model_error) and the start at rest at x_m = x_s = 0 (the
#   defaults).
#
# Reference (CONTROL.md 6.4, ch6_sim.py, maxima over 3 s): max |e| [mm] / max
# |f_m - f_s| [N] = 3.47 / 12.6.
description: >-
  Simulation analog of the one-DOF experiments of Y. Yokokohji, "Analysis
  and Design of Master-Slave Teleoperation Systems", doctoral thesis, Kyoto
  University, 1991, section 6.3.3: the symmetric position servo (chapter 6
  setting: both arms damp the velocity error), task 3 (CONTROL.md 6.4).
pair: ../pairs/ch6_position_servo.yaml
operator: { mass: 1.0, damping: 20.0, stiffness: 200.0 }
input: { kind: raised_cosine, amplitude: 5, frequency: 1 }
environment: { mass: [0], damping: [5], stiffness: [300] }
duration: 3.0
sampling: 0.00168
substeps: 8
measurement: { kind: filtered, cutoff_hz: 19.8 }
