# The task-space intervenient law (5.20)-(5.21) of Yokokohji (1991) in the
# special case of CONTROL.md 2.6 that reads no acceleration, on the chapter 5
# arms of Table 5.1 (different bases and postures, task [x, y]).
name: planar2_intervenient_no_acceleration
description: >-
  The general control scheme with intervenient impedance for master and
  slave arms of different configurations, (5.20)-(5.21), of Y. Yokokohji,
  "Analysis and Design of Master-Slave Teleoperation Systems", doctoral
  thesis, Kyoto University, 1991, section 5.3.3, in its special case without
  acceleration measurement (CONTROL.md 2.6, derived there and not in the
  thesis): K_mf = 2 Lambda_m M^-1 - E and K_sf = 2 Lambda_s M^-1 - E, with
  Lambda = J^-T M J^-1 each arm's inertia on the task rows. These force gains
  depend on the posture, so symdyn writes the law in its reduced form (the
  acceleration terms cancel exactly): each arm follows the intervenient
  object's acceleration -M^-1 (B^ xd_ms + C^ (x_ms - x_ref) + f_s - f_m),
  corrected by the error dynamics, and its inverse dynamics cancels its own
  measured force. The properties are (5.18) and (5.19) as for the law as
  written. Arms: planar2_ch5_master.yaml and planar2_ch5_slave.yaml (as
  planar2_task); task [x, y]; [proposed] K1 = diag(20) 1/s, K2 = diag(100)
  1/s^2 as in section 5.5, M^ = diag(1) kg, B^ = diag(5) N s/m, C^ = 0,
  A_lambda = diag(0.1) 1/kg. The generated controller reads neither arm's
  acceleration (a test checks it).
master: ../planar2_ch5_master.yaml
slave: ../planar2_ch5_slave.yaml
task: [x, y]
law: intervenient
gains: { k1: [20, 20], k2: [100, 100], special_case: no_acceleration }
impedance: { m: [1, 1], b: [5, 5], c: [0, 0], lambda: [0.1, 0.1] }
