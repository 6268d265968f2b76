# Chapter 5 simulation of Y. Yokokohji, "Analysis and Design of Master-Slave
# Teleoperation Systems", doctoral thesis, Kyoto University, 1991, section 5.5
# (L1785-1810), Fig. 5.4: the control scheme for master and slave arms of
# different configurations, (5.15)-(5.16), K1 = diag(20, 20) 1/s, K2 =
# diag(100, 100) 1/s^2, K_mf = K_sf = 0; exact models, measurement left_limit
# (M1), Ts = 10 ms. Parameters: CONTROL.md 6.3; measurement models and
# integration: CONTROL.md 6.1.
#
# Every value (thesis Table 5.1, L1756-1766, and L1799-1807 unless marked):
# - pair: ../pairs/planar2_task.yaml; arms of Table 5.1 (l_i = 1.0 m, m_i =
#   2.0 kg, l_gi = 0.5 m, I_i = 1.0 kg m^2, no friction, horizontal plane);
#   the pair's robot files (planar2_ch5_master.yaml, planar2_ch5_slave.yaml)
#   measure the joints from the initial postures of CONTROL.md 6.3's proposed
#   Fig. 5.3 (master base (0, 0), q_m0 = (90, -90) deg; slave base (2, 0) m,
#   q_s0 = (90, 90) deg; both tips at (1, 1) m), so q = 0 is the start and
#   `start` is not written.
# - operator: the 2R arm robots/operator2.yaml of Table 5.1 (l_i = 1.0 m, m_i
#   = 1.0 kg, l_gi = 0.5 m, I_i = 0.5 kg m^2), base (0, 0), gripping the
#   master's tip, at q_op0 = (0, 90) deg (hand at (1, 1) m) [CONTROL.md 6.3's
#   proposed Fig. 5.3]: elbow +1 (sin q_op2 > 0). Its joint dampers b_i = 0.5
#   N m s/rad are the robot file's viscous friction, already in its dynamics,
#   so joint_damping is [0, 0]; its joint springs c_i = 1.0 N m/rad, at rest
#   in the initial posture, are joint_stiffness [1, 1].
# - input: a constant joint torque equal to the hand force [-10, 1] N at the
#   initial posture, tau_op = J_op(q_op0)^T [-10, 1] = [11, 10] N m, as a step
#   from t = 0 (L1807).
# - environment: independent mass-spring-dampers in x and y at the slave's
#   tip, attached from the start and at rest there (L1799-1803): m_x = 10 kg,
#   b_x = 50 N s/m, c_x = 1000 N/m; m_y = 0, b_y = 1 N s/m, c_y = 0.
# - sampling: Ts = 10 ms (L1807); RK4 step 1 ms [CONTROL.md 6.1], so substeps
#   10.
# - duration 2.0 s [assumed: the thesis gives none; CONTROL.md 6.3 proposes
#   2.0 s].
# - measurement: left_limit [the thesis does not say; CONTROL.md 6.1].
# - models: exact (no model_error).
#
# Reference (CONTROL.md 6.3, ch5_sim.py / ch5_extra.py; max |.| per component
# x / y over 0-2 s): e 1.23 / 0.10 mm, df 2.14 / 0.46 N (t >= 0.1 s: e 1.22 /
# 0.10 mm, df 0.26 / 0.05 N), max |x_s - x_direct| 5.35 mm, max |tau| 13.99 N
# m.
description: >-
  Y. Yokokohji, "Analysis and Design of Master-Slave Teleoperation Systems",
  doctoral thesis, Kyoto University, 1991, section 5.5, Fig. 5.4
  ((5.15)-(5.16)), exact models, measurement left_limit, Ts = 10 ms
  (CONTROL.md 6.3).
pair: ../pairs/planar2_task.yaml
operator:
  robot: ../operator2.yaml
  joint_damping: [0, 0]       # its b_i = 0.5 N m s/rad are the file's viscous friction
  joint_stiffness: [1, 1]
  elbow: 1
input: { kind: step, value: [-10, 1] }
environment: { mass: [10, 0], damping: [50, 1], stiffness: [1000, 0] }
duration: 2.0
sampling: 0.01
substeps: 10
measurement: left_limit
