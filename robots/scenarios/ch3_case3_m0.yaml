# Chapter 3 simulation of Y. Yokokohji, "Analysis and Design of Master-Slave
# Teleoperation Systems", doctoral thesis, Kyoto University, 1991, section 3.4
# (L1112-1145), case 3: the general control scheme with intervenient
# impedance, (3.22)-(3.23), measured with model M0 (simultaneous: ideal
# sensors in continuous time, the plant and the law solved together).
# Parameters: CONTROL.md 6.2; measurement models and integration: CONTROL.md
# 6.1.
#
# Every value (thesis L1114-1140 unless marked):
# - pair: ../pairs/slider1_intervenient.yaml, k1 = 20 1/s, k2 = 100 1/s^2, m^
#   = 2.0 kg, b^ = 1.0 N s/m, c^ = 0, lambda = 0.1 1/kg, k_mf = k_sf = 0
#   (L1136); arms m_m = m_s = 2.0 kg, b_m = b_s = 0.2 N s/m
#   (robots/slider1.yaml).
# - operator: m_op = 1.0 kg, b_op = 2.0 N s/m, c_op = 10.0 N/m (b_op is 2.0
#   here, 20.0 in chapter 2), its spring at rest at the start.
# - input: tau_op(t) = 5 - 5 cos(4 pi t) N from t = 0 (amplitude 5 N,
#   frequency 2 Hz: a smooth start, period 0.5 s).
# - object at the slave's tip: m_w = 3.0 kg, b_w = 1.0 N s/m, c_w = 100.0 N/m,
#   attached from the start, at rest there.
# - sampling Ts = 1 ms; RK4 step 0.1 ms [CONTROL.md 6.1], so substeps 10.
# - duration 2.0 s [assumed: the thesis gives none; CONTROL.md 6.2 proposes
#   four input periods].
# - measurement: simultaneous [the thesis does not say how its simulation
#   measured accelerations and forces; CONTROL.md 6.1].
# - exact models (no model_error) and the start at rest at x_m = x_s = 0 (the
#   defaults).
#
# Reference (CONTROL.md 6.2, ch3_sim.py, maxima over 0-2 s): max |x_m - x_s|
# [mm] / max |f_m - f_s| [N] / max |x_m - x_direct| [mm] / max x_m [mm] / max
# f_m [N] / max |tau_m| [N] / max |tau_s| [N] = 6.583 / 2.8656 / 38.838 /
# 84.98 / 8.9212 / 8.486 / 8.896.
description: >-
  Y. Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, section 3.4, case 3 (the general
  control scheme with intervenient impedance, (3.22)-(3.23)), measurement
  simultaneous (CONTROL.md 6.2).
pair: ../pairs/slider1_intervenient.yaml
operator: { mass: 1.0, damping: 2.0, stiffness: 10.0 }
input: { kind: raised_cosine, amplitude: 5, frequency: 2 }
environment: { mass: [3.0], damping: [1.0], stiffness: [100.0] }
duration: 2.0
sampling: 0.001
substeps: 10
measurement: simultaneous
