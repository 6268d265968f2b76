//! Closed-loop simulation of a master-slave pair in its scenario (CONTROL.md
//! 6, DESIGN.md "Simulation"): the plant of [`plant`](self) (both arms, the
//! operator holding the master's tip, the environment at the slave's tip),
//! a controller (the generic law of the pair, or a generated one), the
//! measurement models M0-M2, classical RK4 with the torque held over each
//! control period, and the direct-manipulation reference (the operator
//! handling the object itself).
//!
//! ```no_run
//! use symdyn::ScenarioSpec;
//! use symdyn::simulate::{generic_controller, simulate};
//!
//! let spec = ScenarioSpec::from_yaml_file("robots/scenarios/ch3_case1_m1.yaml").unwrap();
//! let mut law = generic_controller(&spec);
//! let run = simulate(&spec, &mut law, &mut |_, _| {}).unwrap();
//! println!("{}", serde_json::to_string_pretty(&run.summary).unwrap());
//! ```
//!
//! What the trace holds at each sample `t_k = k Ts` (one row per sample,
//! `k = 0..N`): the state at `t_k`, the torque the controller computed
//! there, and the contact forces the plant has at `t_k` under that torque
//! (M1, M2: "after the update", CONTROL.md Appendix C; M0: the continuous
//! solution). Task quantities are in the master's space: displacements of
//! the tool from its initial pose (positions; rotations as the orientation
//! error of CONTROL.md 1.4, the rotation vector to first order), the
//! slave's scaled by the pair's transmission ratios (`zeta_p` on
//! translations, `zeta_f` on forces and moments) so that ideal transmission
//! reads `x_m = x_s`, `f_m = f_s`.

mod generated;
mod plant;

use std::fmt;

use serde::Serialize;

use crate::control::bilateral::{self, Law, Signals, Torques};
use crate::recursions::{Model, Pose};
use crate::scenario::{Environment, Measurement, Operator, ScenarioSpec};
use plant::{
    Arm, ArmTerms, EnvironmentState, Equations, Lu, OperatorArm, OperatorState, Rows, Solution, equations, hand_input,
    operator_rows, transpose_times, wall_force,
};
pub use plant::{ArmDynamics, ArmState, GenericArm};

/// A controller: both arms' measured signals in, both arms' torques out
/// (`None`: it cannot compute them there, which stops the run).
pub type Controller<'a> = dyn FnMut(&Signals<f64>, &Signals<f64>) -> Option<Torques> + 'a;

/// The pair's generic law with the scenario's model errors: the
/// controller's arm models have their masses and inertias scaled by
/// `model_error` (CONTROL.md 6.1; lengths and centres of mass exact).
pub fn generic_controller(spec: &ScenarioSpec) -> impl FnMut(&Signals<f64>, &Signals<f64>) -> Option<Torques> + use<> {
    let mut pair = spec.pair.generic();
    scale_inertia(&mut pair.master, spec.model_error.master);
    scale_inertia(&mut pair.slave, spec.model_error.slave);
    move |m: &Signals<f64>, s: &Signals<f64>| bilateral::control(&pair, m, s)
}

/// Every link's mass and inertia times `factor`.
pub fn scale_inertia(model: &mut Model<f64>, factor: f64) {
    for link in &mut model.links {
        link.mass *= factor;
        link.inertia = link.inertia.map(|x| x * factor);
    }
}

/// One simulated run.
#[derive(Clone, Debug)]
pub struct Run {
    /// The trace's column names (DESIGN.md "Simulation").
    pub columns: Vec<String>,
    /// One row per sample, `columns.len()` values each.
    pub rows: Vec<Vec<f64>>,
    /// The run's maxima.
    pub summary: Summary,
    /// Why the run stopped before its end, if it did (the trace holds the
    /// samples up to there).
    pub stopped: Option<Stop>,
}

/// Why a run stopped early.
#[derive(Clone, Debug, PartialEq)]
pub struct Stop {
    /// The time of the last sample reached (s).
    pub time: f64,
    /// What happened.
    pub reason: String,
}

impl fmt::Display for Stop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "the simulation stopped at t = {:.6} s: {}", self.time, self.reason)
    }
}

/// The maxima of a run, over its samples (`summary.json`).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Summary {
    /// `max |x_m - x_s|` per task component.
    pub max_position_error: Vec<f64>,
    /// `max |f_m - f_s|` per task component.
    pub max_force_error: Vec<f64>,
    /// `max |x_m - x_d|` per task component (the master against direct manipulation).
    pub max_deviation_from_direct: Vec<f64>,
    /// `max |tau_m|` per master joint.
    pub max_tau_master: Vec<f64>,
    /// `max |tau_s|` per slave joint.
    pub max_tau_slave: Vec<f64>,
    /// `max |x_m|` per task component (the displacement from the start).
    pub max_x_master: Vec<f64>,
    /// `max |f_m|` per task component.
    pub max_f_master: Vec<f64>,
    /// `max |x_d|` per task component (direct manipulation).
    pub max_x_direct: Vec<f64>,
    /// `max |f_d|` per task component (direct manipulation).
    pub max_f_direct: Vec<f64>,
    /// `N`, the number of control samples of the scenario (the trace has
    /// `N + 1` rows when the run completes).
    pub steps: usize,
    /// Samples the run reached (`steps + 1` when complete).
    pub samples: usize,
    /// Why the run stopped early (`null` when complete).
    pub stopped: Option<String>,
}

/// Why a scenario cannot be run at all.
#[derive(Clone, Debug, PartialEq)]
pub struct CannotRun {
    /// What is wrong and what would fix it.
    pub message: String,
}

impl fmt::Display for CannotRun {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

/// The task component names, in the trace's column suffixes.
const COMPONENT: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];

/// The simulation's fixed parts, made once.
struct Setup<'a> {
    spec: &'a ScenarioSpec,
    master: Arm,
    slave: Arm,
    operator: OperatorSetup,
    /// Transmission ratios per task row: `zeta_p` (1 on rotations) and `zeta_f`.
    motion_ratio: Vec<f64>,
    force_ratio: f64,
    /// `zeta_f / zeta_p` per task row: the environment's impedance seen in
    /// the master's space, for the direct reference.
    direct_ratio: Vec<f64>,
    start_m: Pose<f64>,
    start_s: Pose<f64>,
    rows: Vec<usize>,
}

enum OperatorSetup {
    Impedance {
        mass: Vec<f64>,
        damping: Vec<f64>,
        stiffness: Vec<f64>,
    },
    Arm {
        arm: OperatorArm,
        /// `J_op(q_op0)^T` applied to a hand force: the input's joint torques.
        jacobian0: Rows,
    },
}

/// The state of the plant and the direct-manipulation reference, as one vector:
/// `q_m, qd_m, q_s, qd_s, d, dd` (`d`: the direct reference's coordinates,
/// task displacements for an impedance operator, joints for an operator arm).
struct Layout {
    n_m: usize,
    n_s: usize,
    t: usize,
}

impl Layout {
    fn len(&self) -> usize {
        2 * (self.n_m + self.n_s + self.t)
    }
    fn q_m<'x>(&self, x: &'x [f64]) -> &'x [f64] {
        &x[..self.n_m]
    }
    fn qd_m<'x>(&self, x: &'x [f64]) -> &'x [f64] {
        &x[self.n_m..2 * self.n_m]
    }
    fn q_s<'x>(&self, x: &'x [f64]) -> &'x [f64] {
        let o = 2 * self.n_m;
        &x[o..o + self.n_s]
    }
    fn qd_s<'x>(&self, x: &'x [f64]) -> &'x [f64] {
        let o = 2 * self.n_m + self.n_s;
        &x[o..o + self.n_s]
    }
    fn d<'x>(&self, x: &'x [f64]) -> &'x [f64] {
        let o = 2 * (self.n_m + self.n_s);
        &x[o..o + self.t]
    }
    fn dd<'x>(&self, x: &'x [f64]) -> &'x [f64] {
        let o = 2 * (self.n_m + self.n_s) + self.t;
        &x[o..o + self.t]
    }
}

/// The operator arm's last posture and joint rates, and when: its inverse
/// kinematics at `t` starts from `q + qd (t - t_last)`, within `O(dt^2)` of
/// the solution, so Newton needs one step fewer.
#[derive(Clone, Debug, Default)]
struct OperatorTrack {
    q: Vec<f64>,
    qd: Vec<f64>,
    t: f64,
}

impl OperatorTrack {
    fn guess(&self, t: f64) -> Vec<f64> {
        let dt = t - self.t;
        self.q.iter().zip(&self.qd).map(|(q, qd)| q + qd * dt).collect()
    }
}

/// The plant evaluated at one state: both arms' terms, the operator's, the
/// equations, and what the trace and the law need.
struct Evaluated {
    m: ArmTerms,
    s: ArmTerms,
    equations: Equations,
    dx_m: Vec<f64>,
    dx_s: Vec<f64>,
    /// The operator's input at this time ([`Setup::muscle`]).
    muscle: Vec<f64>,
}

impl<'a> Setup<'a> {
    fn new(spec: &'a ScenarioSpec, plant: Plant) -> Result<(Setup<'a>, Vec<f64>), CannotRun> {
        let pair = spec.pair.generic();
        let fits = |name: &str, given: usize, file: usize| {
            if given == file {
                Ok(())
            } else {
                Err(CannotRun {
                    message: format!("the plant's {name} has {given} joints; the pair's has {file}"),
                })
            }
        };
        fits("master", plant.master.dof(), pair.master.dof())?;
        fits("slave", plant.slave.dof(), pair.slave.dof())?;
        if let (Some(op), Operator::Arm { robot, .. }) = (&plant.operator, &spec.operator) {
            fits("operator", op.dof(), robot.dof())?;
        }
        let rows = spec.pair.task.rows().to_vec();
        let t = rows.len();
        let master = Arm {
            dynamics: plant.master,
            rows: rows.clone(),
        };
        let slave = Arm {
            dynamics: plant.slave,
            rows: rows.clone(),
        };
        let scale = match &pair.law {
            Law::OneDof(_, scale) => *scale,
            Law::Task(law) => law.correspondence.scale,
            Law::Isomorphic(_) => bilateral::Scale::ONE,
        };
        let motion_ratio: Vec<f64> = rows.iter().map(|&r| if r < 3 { scale.position } else { 1.0 }).collect();
        let (q_m0, q_s0) = (&spec.start.master, &spec.start.slave);
        let start_m = master.terms(q_m0, &vec![0.0; q_m0.len()]).tool;
        let start_s = slave.terms(q_s0, &vec![0.0; q_s0.len()]).tool;
        let layout = Layout {
            n_m: master.dof(),
            n_s: slave.dof(),
            t,
        };
        let mut x0 = vec![0.0; layout.len()];
        x0[..layout.n_m].copy_from_slice(q_m0);
        x0[2 * layout.n_m..2 * layout.n_m + layout.n_s].copy_from_slice(q_s0);
        let operator = match &spec.operator {
            Operator::Impedance {
                mass,
                damping,
                stiffness,
            } => OperatorSetup::Impedance {
                mass: mass.clone(),
                damping: damping.clone(),
                stiffness: stiffness.clone(),
            },
            Operator::Arm {
                robot,
                path,
                joint_damping,
                joint_stiffness,
                elbow,
            } => {
                let dynamics = plant.operator.unwrap_or_else(|| {
                    Box::new(GenericArm(Model::numeric(&crate::frames::FramedRobot::as_written(
                        robot,
                    ))))
                });
                let mut arm = OperatorArm {
                    arm: Arm {
                        dynamics,
                        rows: rows.clone(),
                    },
                    joint_damping: joint_damping.clone(),
                    joint_stiffness: joint_stiffness.clone(),
                    rest: Vec::new(),
                    rest_pose: start_m,
                };
                let q0 = arm.initial_posture(&start_m, *elbow).ok_or_else(|| CannotRun {
                    message: format!(
                        "the operator's arm ({}) cannot reach the master's tool at the start on the elbow {} \
                         branch: place the arms so that the operator's hand can hold the master's tool \
                         (or change `elbow`)",
                        path.display(),
                        if *elbow > 0.0 { "+1" } else { "-1" }
                    ),
                })?;
                let terms = arm.arm.terms(&q0, &vec![0.0; t]);
                arm.rest_pose = terms.tool;
                arm.rest = q0.clone();
                // The direct reference starts at the operator's posture.
                let o = 2 * (layout.n_m + layout.n_s);
                x0[o..o + t].copy_from_slice(&q0);
                OperatorSetup::Arm {
                    arm,
                    jacobian0: terms.jacobian,
                }
            }
        };
        Ok((
            Setup {
                spec,
                master,
                slave,
                operator,
                direct_ratio: motion_ratio.iter().map(|z| scale.force / z).collect(),
                motion_ratio,
                force_ratio: scale.force,
                start_m,
                start_s,
                rows,
            },
            x0,
        ))
    }

    fn layout(&self) -> Layout {
        Layout {
            n_m: self.master.dof(),
            n_s: self.slave.dof(),
            t: self.rows.len(),
        }
    }

    /// The operator's joint torques (arm) or hand forces (impedance) at `t`.
    fn muscle(&self, t: f64) -> Vec<f64> {
        let hand = hand_input(&self.spec.input, t);
        match &self.operator {
            OperatorSetup::Impedance { .. } => hand,
            OperatorSetup::Arm { jacobian0, .. } => transpose_times(jacobian0, &hand),
        }
    }

    /// The plant at state `x`, time `t`; `q_op` is the operator arm's
    /// last posture, its guess for this one, updated to the posture found.
    fn evaluate(&self, t: f64, x: &[f64], q_op: &mut OperatorTrack) -> Result<Evaluated, String> {
        let l = self.layout();
        let m = self.master.terms(l.q_m(x), l.qd_m(x));
        let s = self.slave.terms(l.q_s(x), l.qd_s(x));
        let dx_m = self.master.displacement(&m.tool, &self.start_m);
        let dx_s = self.slave.displacement(&s.tool, &self.start_s);
        let muscle = self.muscle(t);
        let rows = match &self.operator {
            OperatorSetup::Impedance {
                mass,
                damping,
                stiffness,
            } => operator_rows(
                &OperatorState::Impedance {
                    mass,
                    damping,
                    stiffness,
                    dx: &dx_m,
                },
                &m,
                &muscle,
            ),
            OperatorSetup::Arm { arm, .. } => {
                let guess = q_op.guess(t);
                let (q, at_rest) = arm.inverse_kinematics_with_terms(&m.tool, &guess).ok_or_else(|| {
                    "the operator's arm cannot follow the master's tool (out of its reach, or at a singular \
                     posture of the operator)"
                        .to_string()
                })?;
                let qd = plant::solve(at_rest.jacobian, m.velocity[..l.t].to_vec())
                    .ok_or_else(|| "the operator's arm is at a singular posture".to_string())?;
                let op = arm.arm.terms(&q, &qd);
                let r = operator_rows(
                    &OperatorState::Arm {
                        arm,
                        q: &q,
                        qd: &qd,
                        terms: &op,
                        tau: &muscle,
                    },
                    &m,
                    &muscle,
                );
                *q_op = OperatorTrack { q, qd, t };
                r
            }
        }
        .ok_or_else(|| "the operator's arm is at a singular posture".to_string())?;
        let env = EnvironmentState {
            environment: &self.spec.environment,
            dx: &dx_s,
        };
        let equations = equations(&m, &s, &rows, &env);
        if !equations.a.iter().chain(&equations.b0).all(|v| v.is_finite()) {
            return Err(
                "the state is no longer finite: the closed loop diverged (it is unstable with this \
                        sampling and these sensors)"
                    .into(),
            );
        }
        Ok(Evaluated {
            m,
            s,
            equations,
            dx_m,
            dx_s,
            muscle,
        })
    }

    /// The law's signals of both arms for the plant's `solution` (the
    /// measured accelerations `qdd` and the contact forces).
    fn signals(&self, x: &[f64], qdd: [&[f64]; 2], f_m: &[f64], f_s: &[f64]) -> [Signals<f64>; 2] {
        let l = self.layout();
        let wrench = |f: &[f64]| {
            let mut w = [0.0; 6];
            for (&r, f) in self.rows.iter().zip(f) {
                w[r] = *f;
            }
            w
        };
        [
            Signals {
                q: l.q_m(x).to_vec(),
                qd: l.qd_m(x).to_vec(),
                qdd: qdd[0].to_vec(),
                wrench: wrench(f_m),
            },
            Signals {
                q: l.q_s(x).to_vec(),
                qd: l.qd_s(x).to_vec(),
                qdd: qdd[1].to_vec(),
                wrench: wrench(f_s),
            },
        ]
    }

    /// The law applied at state `x` with the plant's unknowns `u`.
    fn law_at(&self, law: &mut Controller, x: &[f64], u: &[f64]) -> Option<Vec<f64>> {
        let l = self.layout();
        let s = Solution::from_unknowns(u, l.n_m, l.n_s, l.t);
        let [m, sl] = self.signals(x, [&s.qdd_m, &s.qdd_s], &s.f_m, &s.f_s);
        let tau = law(&m, &sl)?;
        let mut v = tau.master;
        v.extend(tau.slave);
        (v.len() == l.n_m + l.n_s).then_some(v)
    }

    /// M0: the plant and the law solved together (the law read off as an
    /// affine map of `u` at the state).
    fn closed_loop(&self, law: &mut Controller, x: &[f64], e: &Evaluated) -> Result<(Solution, Vec<f64>), String> {
        let size = e.equations.size();
        let zero = vec![0.0; size];
        let failed = || "the controller cannot compute torques at this state".to_string();
        let tau0 = self.law_at(law, x, &zero).ok_or_else(failed)?;
        let mut columns = Vec::with_capacity(size);
        let mut unit = zero.clone();
        for c in 0..size {
            unit[c] = 1.0;
            let tau = self.law_at(law, x, &unit).ok_or_else(failed)?;
            unit[c] = 0.0;
            columns.push(tau.iter().zip(&tau0).map(|(a, b)| a - b).collect::<Vec<f64>>());
        }
        let solution = e.equations.solve_with_law(&tau0, &columns).ok_or_else(|| {
            "the closed loop of the plant and the law has no unique solution here: the law reads the contact \
             forces and the accelerations, and where both the operator and the object are massless on a task \
             component the loop is not causal (CONTROL.md 6.1); give the operator or the object a mass there"
                .to_string()
        })?;
        let mut u = solution.qdd_m.clone();
        u.extend(&solution.qdd_s);
        u.extend(&solution.f_m);
        u.extend(&solution.f_s);
        let tau: Vec<f64> = (0..tau0.len())
            .map(|r| tau0[r] + columns.iter().zip(&u).map(|(c, u)| c[r] * u).sum::<f64>())
            .collect();
        Ok((solution, tau))
    }

    /// The direct-manipulation reference's derivative and its force (task rows).
    /// `muscle`: the operator's input at this time ([`Setup::muscle`]).
    fn direct(&self, muscle: &[f64], x: &[f64]) -> Result<Direct, String> {
        let l = self.layout();
        let (d, dd) = (l.d(x), l.dd(x));
        let env = &self.spec.environment;
        // The environment in the master's space: x_s = x / zeta_p, f = zeta_f f_s.
        let ratio = &self.direct_ratio;
        match &self.operator {
            OperatorSetup::Impedance {
                mass,
                damping,
                stiffness,
            } => {
                let mut acc = Vec::with_capacity(l.t);
                let mut force = Vec::with_capacity(l.t);
                for k in 0..l.t {
                    let (me, be, ce) = environment_terms(env, k);
                    let r = ratio[k];
                    let wall = self.force_ratio
                        * wall_force(env, k, d[k] / self.motion_ratio[k], dd[k] / self.motion_ratio[k]);
                    let total_mass = mass[k] + r * me;
                    if total_mass <= 0.0 {
                        return Err("direct manipulation: the operator and the object are both massless".into());
                    }
                    let a = (muscle[k] - (damping[k] + r * be) * dd[k] - (stiffness[k] + r * ce) * d[k] - wall)
                        / total_mass;
                    acc.push(a);
                    force.push(r * (me * a + be * dd[k] + ce * d[k]) + wall);
                }
                Ok((dd.to_vec(), acc, force))
            }
            OperatorSetup::Arm { arm, .. } => {
                let op = arm.arm.terms(d, dd);
                let dx = arm.arm.displacement(&op.tool, &arm.rest_pose);
                // (M_op + J^T R M_e J) qdd = tau - h - B qd - C dq - J^T (R (M_e Jdot qd + B_e xd + C_e dx) + wall)
                // Task-sized temporaries on the stack (a task has at most six components).
                let mut a = op.mass;
                let mut load = [0.0; 6];
                let mut me_k = [0.0; 6];
                for k in 0..l.t {
                    let (me, be, ce) = environment_terms(env, k);
                    let r = ratio[k];
                    me_k[k] = r * me;
                    let wall = self.force_ratio
                        * wall_force(
                            env,
                            k,
                            dx[k] / self.motion_ratio[k],
                            op.velocity[k] / self.motion_ratio[k],
                        );
                    load[k] = r * (me * op.jdot_qdot[k] + be * op.velocity[k] + ce * dx[k]) + wall;
                }
                for i in 0..l.t {
                    for j in 0..l.t {
                        a[i][j] += (0..l.t)
                            .map(|k| op.jacobian[k][i] * me_k[k] * op.jacobian[k][j])
                            .sum::<f64>();
                    }
                }
                let mut qdd = vec![0.0; l.t];
                for (i, b) in qdd.iter_mut().enumerate() {
                    let jt_load: f64 = (0..l.t).map(|k| op.jacobian[k][i] * load[k]).sum();
                    *b = muscle[i]
                        - op.bias[i]
                        - arm.joint_damping[i] * dd[i]
                        - arm.joint_stiffness[i] * (d[i] - arm.rest[i])
                        - jt_load;
                }
                Lu::new(l.t, a.into_flat())
                    .ok_or("direct manipulation: singular operator posture")?
                    .solve_in_place(&mut qdd);
                // f_d = R (M_e xdd + B_e xd + C_e dx) + wall: `load` holds R M_e Jdot qd already,
                // and xdd - Jdot qd = J qdd.
                let force = (0..l.t)
                    .map(|k| load[k] + me_k[k] * op.jacobian[k].iter().zip(&qdd).map(|(j, q)| j * q).sum::<f64>())
                    .collect();
                Ok((dd.to_vec(), qdd, force))
            }
        }
    }

    /// The direct reference's task displacement (master's space) at `x`.
    fn direct_displacement(&self, x: &[f64]) -> Vec<f64> {
        let l = self.layout();
        match &self.operator {
            OperatorSetup::Impedance { .. } => l.d(x).to_vec(),
            OperatorSetup::Arm { arm, .. } => {
                let tool = arm.arm.terms(l.d(x), l.dd(x)).tool;
                arm.arm.displacement(&tool, &arm.rest_pose)
            }
        }
    }
}

/// The direct-manipulation reference's derivative at a state: the rates of
/// its coordinates, their accelerations, and the force on the task rows.
type Direct = (Vec<f64>, Vec<f64>, Vec<f64>);

/// `(m_e, b_e, c_e)` of an impedance environment's component `k` (0 for the others).
fn environment_terms(env: &Environment, k: usize) -> (f64, f64, f64) {
    match env {
        Environment::Impedance {
            mass,
            damping,
            stiffness,
        } => (mass[k], damping[k], stiffness[k]),
        _ => (0.0, 0.0, 0.0),
    }
}

/// How the derivative is formed over one RK4 step.
enum Drive<'t> {
    /// The torque held.
    Held(&'t [f64]),
    /// M0: the law in the loop at every stage.
    Continuous,
}

/// Runs `spec` with `controller`; `progress(done, total)` is called once
/// per sample. The run stops at the first non-finite value or unsolvable
/// state, keeping the samples so far ([`Run::stopped`]).
pub fn simulate(
    spec: &ScenarioSpec,
    controller: &mut Controller,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Run, CannotRun> {
    simulate_with(spec, Plant::generic(spec), controller, progress)
}

/// The arms the plant integrates: the true dynamics of the master, the
/// slave and (for an operator arm) the operator.
pub struct Plant {
    /// The master's.
    pub master: Box<dyn ArmDynamics>,
    /// The slave's.
    pub slave: Box<dyn ArmDynamics>,
    /// The operator arm's (`None`: the generic recursions on its robot file).
    pub operator: Option<Box<dyn ArmDynamics>>,
}

impl Plant {
    /// The generic recursions on the scenario's robot files (their files' own frames).
    pub fn generic(spec: &ScenarioSpec) -> Plant {
        let pair = spec.pair.generic();
        Plant {
            master: Box::new(GenericArm(pair.master)),
            slave: Box::new(GenericArm(pair.slave)),
            operator: None,
        }
    }
}

/// [`simulate`] with the plant's arms given (e.g. generated dynamics); they
/// must be the scenario's arms.
pub fn simulate_with(
    spec: &ScenarioSpec,
    plant: Plant,
    controller: &mut Controller,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Run, CannotRun> {
    let (setup, mut x) = Setup::new(spec, plant)?;
    let l = setup.layout();
    let steps = spec.steps();
    let ts = spec.sampling;
    let h = ts / spec.substeps as f64;
    let mut q_op = match &setup.operator {
        OperatorSetup::Arm { arm, .. } => OperatorTrack {
            q: arm.rest.clone(),
            qd: vec![0.0; arm.rest.len()],
            t: 0.0,
        },
        OperatorSetup::Impedance { .. } => OperatorTrack::default(),
    };
    // The loop must be solvable at the start, whatever the measurement model.
    let e0 = setup
        .evaluate(0.0, &x, &mut q_op)
        .map_err(|message| CannotRun { message })?;
    if let Err(message) = setup.closed_loop(controller, &x, &e0) {
        return Err(CannotRun {
            message: format!("at the start: {message}"),
        });
    }
    let columns = columns(&setup);
    let mut rows = Vec::with_capacity(steps + 1);
    // tau(-1): the torques that hold both arms at rest where they start,
    // `h(q_0, 0)` (0 for the thesis's arms, which move in a horizontal plane).
    let mut tau_prev: Vec<f64> = e0.equations.b0[..l.n_m + l.n_s].iter().map(|b| -b).collect();
    // M2's filter: the previous velocities and the filtered accelerations.
    let mut v_prev: Vec<f64> = l.qd_m(&x).iter().chain(l.qd_s(&x)).copied().collect();
    let mut filtered = vec![0.0; l.n_m + l.n_s];
    let mut stopped = None;
    for k in 0..=steps {
        let t = k as f64 * ts;
        progress(k, steps);
        let sample = (|| -> Result<(Vec<f64>, Solution), String> {
            let e = setup.evaluate(t, &x, &mut q_op)?;
            let (tau, logged) = match spec.measurement {
                Measurement::Simultaneous => {
                    let (solution, tau) = setup.closed_loop(controller, &x, &e)?;
                    (tau, solution)
                }
                Measurement::LeftLimit | Measurement::Filtered { .. } => {
                    let before = e
                        .equations
                        .solve(&tau_prev)
                        .ok_or("the plant's equations are singular")?;
                    let qdd: Vec<f64> = match spec.measurement {
                        Measurement::Filtered { cutoff_hz } => {
                            let v: Vec<f64> = l.qd_m(&x).iter().chain(l.qd_s(&x)).copied().collect();
                            let alpha = 1.0 - (-2.0 * std::f64::consts::PI * cutoff_hz * ts).exp();
                            for (i, y) in filtered.iter_mut().enumerate() {
                                *y += alpha * ((v[i] - v_prev[i]) / ts - *y);
                            }
                            v_prev = v;
                            filtered.clone()
                        }
                        _ => before.qdd_m.iter().chain(&before.qdd_s).copied().collect(),
                    };
                    let [m, s] = setup.signals(&x, [&qdd[..l.n_m], &qdd[l.n_m..]], &before.f_m, &before.f_s);
                    let tau = controller(&m, &s).ok_or("the controller cannot compute torques at this state")?;
                    let mut tau_v = tau.master;
                    tau_v.extend(tau.slave);
                    if tau_v.len() != l.n_m + l.n_s {
                        return Err("the controller returned torques of the wrong length".into());
                    }
                    let after = e.equations.solve(&tau_v).ok_or("the plant's equations are singular")?;
                    (tau_v, after)
                }
            };
            rows.push(row(&setup, t, &x, &e, &tau, &logged)?);
            Ok((tau, logged))
        })();
        let tau = match sample {
            Ok((tau, _)) => tau,
            Err(reason) => {
                stopped = Some(Stop { time: t, reason });
                break;
            }
        };
        if rows.last().is_some_and(|r| r.iter().any(|v| !v.is_finite())) {
            stopped = Some(Stop {
                time: t,
                reason: "a value became non-finite (the closed loop is unstable at this sampling, or the \
                         operator's input or the environment is too stiff for the step)"
                    .into(),
            });
            break;
        }
        if k == steps {
            break;
        }
        let drive = match spec.measurement {
            Measurement::Simultaneous => Drive::Continuous,
            _ => Drive::Held(&tau),
        };
        let mut failure = None;
        for j in 0..spec.substeps {
            let t0 = t + j as f64 * h;
            let mut f = |tt: f64, xx: &[f64]| -> Vec<f64> {
                match derivative(&setup, controller, &drive, tt, xx, &mut q_op) {
                    Ok(d) => d,
                    Err(reason) => {
                        failure.get_or_insert(Stop { time: tt, reason });
                        vec![f64::NAN; xx.len()]
                    }
                }
            };
            x = crate::control::integrate::rk4(&mut f, t0, &x, h);
            if failure.is_some() || x.iter().any(|v| !v.is_finite()) {
                break;
            }
        }
        tau_prev = tau;
        if let Some(stop) = failure {
            stopped = Some(stop);
            break;
        }
        if x.iter().any(|v| !v.is_finite()) {
            stopped = Some(Stop {
                time: t + ts,
                reason: "the state became non-finite (the closed loop is unstable at this sampling)".into(),
            });
            break;
        }
    }
    let summary = summary(&setup, &columns, &rows, steps, stopped.as_ref());
    Ok(Run {
        columns,
        rows,
        summary,
        stopped,
    })
}

/// The state's derivative at `(t, x)`.
fn derivative(
    setup: &Setup,
    controller: &mut Controller,
    drive: &Drive,
    t: f64,
    x: &[f64],
    q_op: &mut OperatorTrack,
) -> Result<Vec<f64>, String> {
    let l = setup.layout();
    let e = setup.evaluate(t, x, q_op)?;
    let solution = match drive {
        Drive::Held(tau) => e.equations.solve(tau).ok_or("the plant's equations are singular")?,
        Drive::Continuous => setup.closed_loop(controller, x, &e)?.0,
    };
    let (dd, ddd, _) = setup.direct(&e.muscle, x)?;
    let mut d = Vec::with_capacity(l.len());
    d.extend_from_slice(l.qd_m(x));
    d.extend_from_slice(&solution.qdd_m);
    d.extend_from_slice(l.qd_s(x));
    d.extend_from_slice(&solution.qdd_s);
    d.extend_from_slice(&dd);
    d.extend_from_slice(&ddd);
    Ok(d)
}

/// The trace's columns (DESIGN.md "Simulation").
fn columns(setup: &Setup) -> Vec<String> {
    let l = setup.layout();
    let comps: Vec<&str> = setup.rows.iter().map(|&r| COMPONENT[r]).collect();
    let mut c = vec!["t".to_string()];
    c.extend((1..=l.n_m).map(|i| format!("q_m_{i}")));
    c.extend((1..=l.n_s).map(|i| format!("q_s_{i}")));
    for prefix in ["x_m", "x_s", "f_m", "f_s"] {
        c.extend(comps.iter().map(|k| format!("{prefix}_{k}")));
    }
    c.extend((1..=l.n_m).map(|i| format!("tau_m_{i}")));
    c.extend((1..=l.n_s).map(|i| format!("tau_s_{i}")));
    for prefix in ["x_d", "f_d"] {
        c.extend(comps.iter().map(|k| format!("{prefix}_{k}")));
    }
    c
}

/// One trace row.
fn row(setup: &Setup, t: f64, x: &[f64], e: &Evaluated, tau: &[f64], logged: &Solution) -> Result<Vec<f64>, String> {
    let l = setup.layout();
    let mut r = vec![t];
    r.extend_from_slice(l.q_m(x));
    r.extend_from_slice(l.q_s(x));
    r.extend_from_slice(&e.dx_m);
    r.extend(e.dx_s.iter().zip(&setup.motion_ratio).map(|(x, z)| x * z));
    r.extend_from_slice(&logged.f_m);
    r.extend(logged.f_s.iter().map(|f| f * setup.force_ratio));
    r.extend_from_slice(tau);
    r.extend(setup.direct_displacement(x));
    let (_, _, f_d) = setup.direct(&e.muscle, x)?;
    r.extend(f_d);
    let _ = (&e.m, &e.s);
    Ok(r)
}

/// The run's maxima from its trace.
fn summary(setup: &Setup, columns: &[String], rows: &[Vec<f64>], steps: usize, stopped: Option<&Stop>) -> Summary {
    let comps: Vec<&str> = setup.rows.iter().map(|&r| COMPONENT[r]).collect();
    let index = |name: &str| columns.iter().position(|c| c == name);
    let max_of = |f: &dyn Fn(&[f64]) -> f64| rows.iter().map(|r| f(r).abs()).fold(0.0f64, f64::max);
    let per_component = |a: &str, b: Option<&str>| -> Vec<f64> {
        comps
            .iter()
            .map(|k| {
                let ia = index(&format!("{a}_{k}")).unwrap_or(0);
                match b.and_then(|b| index(&format!("{b}_{k}"))) {
                    Some(ib) => max_of(&|r| r[ia] - r[ib]),
                    None => max_of(&|r| r[ia]),
                }
            })
            .collect()
    };
    let l = setup.layout();
    let joints = |prefix: &str, n: usize| -> Vec<f64> {
        (1..=n)
            .map(|i| {
                let c = index(&format!("{prefix}_{i}")).unwrap_or(0);
                max_of(&|r| r[c])
            })
            .collect()
    };
    Summary {
        max_position_error: per_component("x_m", Some("x_s")),
        max_force_error: per_component("f_m", Some("f_s")),
        max_deviation_from_direct: per_component("x_m", Some("x_d")),
        max_tau_master: joints("tau_m", l.n_m),
        max_tau_slave: joints("tau_s", l.n_s),
        max_x_master: per_component("x_m", None),
        max_f_master: per_component("f_m", None),
        max_x_direct: per_component("x_d", None),
        max_f_direct: per_component("f_d", None),
        steps,
        samples: rows.len(),
        stopped: stopped.map(|s| s.to_string()),
    }
}

impl Run {
    /// The trace as CSV text: a header row, then one row per sample (each
    /// number in Rust's shortest round-trip form).
    pub fn csv(&self) -> String {
        let mut s = self.columns.join(",");
        s.push('\n');
        for r in &self.rows {
            let cells: Vec<String> = r.iter().map(|v| format!("{v:e}")).collect();
            s.push_str(&cells.join(","));
            s.push('\n');
        }
        s
    }

    /// The column named `name`, as a series over the samples.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.columns.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }
}
