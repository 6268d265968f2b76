//! A master-slave pair's controller recorded as one body (folded mode: both
//! arms' numbers and the law's gains are literals, so every zero of both
//! arms and every zero gain folds): both arms' kinematics at their measured
//! states, the law's algebra, per arm the system of (7.8) for a task-space
//! law, and both inverse dynamics at the solution. The numeric solves sit
//! between, as in the control cycle `rac`; their operations are counted by
//! running them on a counting number ([`super::cycle::solve_counts`]).

use super::cycle::solve_counts;
use super::variants::{self, IdAlgorithm};
use super::{Input, Leaf, Leaves, Mode};
use crate::control::Task;
use crate::control::bilateral::Motion;
use crate::control::bilateral::{
    self, Impedance, IsomorphicLaw, JointGains, Law, OneDofLaw, Scale, Signals, TaskGains, TaskLaw, VirtualArm,
};
use crate::count::OpCounts;
use crate::frames::FramedRobot;
use crate::recursions::base_parameters::OriginInertia;
use crate::recursions::{Model, Pose, Wrench, luh};
use crate::scalar::{Scalar, Section};
use crate::symbolic::{Expr, Graph, Id};
use crate::symbolic::{mark, truncate, with_graph};

/// Which arm of a pair.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) enum Arm {
    /// The master (the operator's arm).
    Master,
    /// The slave.
    Slave,
}

impl Arm {
    /// Its name in generated code.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Arm::Master => "master",
            Arm::Slave => "slave",
        }
    }
}

/// One arm's system `J qdd = rhs` on the task rows.
#[derive(Clone, Debug)]
pub(crate) struct ArmSystem {
    /// The task rows of `J`, row-major (`rows` x `dof`).
    pub(crate) jacobian: Vec<Id>,
    /// `a_ref - Jdot qd` on the task rows.
    pub(crate) rhs: Vec<Id>,
    /// The task rows.
    pub(crate) rows: usize,
    /// The arm's joints.
    pub(crate) dof: usize,
    /// Where the folded Jacobian is block lower triangular: solved by blocks.
    pub(crate) blocks: Option<super::outputs::Blocks>,
}

impl ArmSystem {
    /// Every value the body computes for this solve: `J`, the right-hand
    /// side, and for a solve by blocks each block's entries, right-hand side,
    /// the assembled unknowns and `|det J|`.
    pub(crate) fn values(&self) -> Vec<Id> {
        let mut out: Vec<Id> = self.jacobian.iter().chain(&self.rhs).copied().collect();
        if let Some(b) = &self.blocks {
            for d in &b.diagonal {
                out.extend(d.jacobian.ids());
                out.extend(d.rhs.ids());
            }
            out.extend(b.x.ids());
            out.extend(b.det.ids());
        }
        out
    }
}

/// A pair's controller, recorded.
#[derive(Debug)]
pub(crate) struct PairRecording {
    /// The graph.
    pub(crate) graph: Graph,
    /// Its leaves: [`Input::Signal`] of both arms, [`Input::ArmSolution`].
    pub(crate) leaves: Leaves,
    /// The master's torques.
    pub(crate) tau_master: Vec<Id>,
    /// The slave's torques.
    pub(crate) tau_slave: Vec<Id>,
    /// Per arm, for a task-space law: its system (master first).
    pub(crate) systems: Vec<ArmSystem>,
}

/// The operations of a pair's controller by part.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct PairCounts {
    /// Both arms' kinematics: pose, J, J qd, Jdot qd, J qdd (and a virtual
    /// arm's inverse dynamics).
    pub(crate) kinematics: OpCounts,
    /// The law's algebra: errors, references, wrenches.
    pub(crate) law: OpCounts,
    /// Both numeric solves away from singularities.
    pub(crate) solve: OpCounts,
    /// Both with the singularity-robust inverse.
    pub(crate) damped_solve: OpCounts,
    /// Both inverse dynamics beyond the kinematics.
    pub(crate) dynamics: OpCounts,
}

impl PairCounts {
    /// The cycle away from singularities.
    pub(crate) fn total(&self) -> OpCounts {
        self.kinematics.plus(&self.law).plus(&self.solve).plus(&self.dynamics)
    }
}

/// One gain vector of a law: its field name in a generated `Gains`, what it
/// is, and its values as the pair file gives them.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct GainField {
    /// The field's name.
    pub(crate) name: &'static str,
    /// What it is, for the field's doc.
    pub(crate) what: &'static str,
    /// The file's values.
    pub(crate) values: Vec<f64>,
}

/// Every gain of `law` in the order a generated `Gains` holds them (the
/// rest pose, the correspondence and a virtual arm stay constants).
pub(crate) fn gain_fields(law: &Law<f64>) -> Vec<GainField> {
    let f = |name, what, values: &[f64]| GainField {
        name,
        what,
        values: values.to_vec(),
    };
    match law {
        Law::OneDof(OneDofLaw::General(k), _) => {
            const WHAT: [&str; 16] = [
                "K_mpm (N/m)",
                "K'_mpm (N s/m)",
                "K''_mpm (kg)",
                "K_mfm",
                "K_mps (N/m)",
                "K'_mps (N s/m)",
                "K''_mps (kg)",
                "K_mfs",
                "K_spm (N/m)",
                "K'_spm (N s/m)",
                "K''_spm (kg)",
                "K_sfm",
                "K_sps (N/m)",
                "K'_sps (N s/m)",
                "K''_sps (kg)",
                "K_sfs",
            ];
            const NAMES: [&str; 16] = [
                "k_mpm", "kd_mpm", "kdd_mpm", "k_mfm", "k_mps", "kd_mps", "kdd_mps", "k_mfs", "k_spm", "kd_spm",
                "kdd_spm", "k_sfm", "k_sps", "kd_sps", "kdd_sps", "k_sfs",
            ];
            (0..16).map(|i| f(NAMES[i], WHAT[i], &k[i..=i])).collect()
        }
        &Law::OneDof(OneDofLaw::Kappa { kappa, mass, kv, kp }, _) => vec![
            f("kappa", "the dynamics-compensation coefficient kappa", &[kappa]),
            f("mass", "the equivalent mass Mbar (kg)", &[mass]),
            f("kv", "K_v (N s/m)", &[kv]),
            f("kp", "K_p (N/m)", &[kp]),
        ],
        Law::Task(t) => {
            let mut v = vec![
                f("k1", "K1 (1/s), per task component", &t.gains.k1),
                f("k2", "K2 (1/s^2), per task component", &t.gains.k2),
                f(
                    "k_mf",
                    "the master's force gain K_mf, per task component",
                    &t.gains.k_mf,
                ),
                f("k_sf", "the slave's force gain K_sf, per task component", &t.gains.k_sf),
            ];
            if let Some(z) = &t.impedance {
                v.extend([
                    f("m", "the intervenient mass M^, per task component", &z.m),
                    f("b", "the intervenient viscosity B^, per task component", &z.b),
                    f("c", "the intervenient stiffness C^, per task component", &z.c),
                    f("lambda", "A_lambda, per task component", &z.lambda),
                ]);
            }
            v
        }
        Law::Isomorphic(i) => {
            let mut v = vec![
                f("g1", "Gamma_1 (1/s), per joint", &i.gains.g1),
                f("g2", "Gamma_2 (1/s^2), per joint", &i.gains.g2),
                f("g_mf", "Gamma_mf, per joint", &i.gains.g_mf),
                f("g_sf", "Gamma_sf, per joint", &i.gains.g_sf),
            ];
            if let Some(a) = &i.virtual_arm {
                v.extend([
                    f("b", "B~, per joint", &a.b),
                    f("c", "C~, per joint", &a.c),
                    f("lambda", "A~, per joint", &a.lambda),
                ]);
            }
            v
        }
    }
}

/// A law with its gains from `gain` (field name, values: constants in
/// folded mode, `gains.<name>[i]` leaves in runtime mode), the rest pose,
/// the correspondence and the virtual arm's numbers as constants.
fn symbolic_law(law: &Law<f64>, virtual_arm: Option<&FramedRobot>, leaves: &mut Leaves, runtime: bool) -> Law<Expr> {
    let mut gain = |name: &'static str, values: &[f64]| -> Vec<Expr> {
        match runtime {
            true => leaves.inputs(Input::LawGain(name), values.len()),
            false => values.iter().map(|&x| Expr::constant(x)).collect(),
        }
    };
    let c = |v: &[f64]| -> Vec<Expr> { v.iter().map(|&x| Expr::constant(x)).collect() };
    let pose = |p: &Pose<f64>| Pose {
        rotation: p.rotation.map(Expr::constant),
        position: p.position.map(Expr::constant),
    };
    match law {
        Law::OneDof(OneDofLaw::General(_), scale) => {
            let fields = gain_fields(law);
            let k: Vec<Expr> = fields.iter().map(|g| gain(g.name, &g.values)[0]).collect();
            Law::OneDof(OneDofLaw::General(std::array::from_fn(|i| k[i])), *scale)
        }
        &Law::OneDof(OneDofLaw::Kappa { kappa, mass, kv, kp }, scale) => Law::OneDof(
            OneDofLaw::Kappa {
                kappa: gain("kappa", &[kappa])[0],
                mass: gain("mass", &[mass])[0],
                kv: gain("kv", &[kv])[0],
                kp: gain("kp", &[kp])[0],
            },
            scale,
        ),
        Law::Task(t) => Law::Task(TaskLaw {
            gains: TaskGains {
                k1: gain("k1", &t.gains.k1),
                k2: gain("k2", &t.gains.k2),
                k_mf: gain("k_mf", &t.gains.k_mf),
                k_sf: gain("k_sf", &t.gains.k_sf),
            },
            impedance: t.impedance.as_ref().map(|z| Impedance {
                m: gain("m", &z.m),
                b: gain("b", &z.b),
                c: gain("c", &z.c),
                lambda: gain("lambda", &z.lambda),
                rest: pose(&z.rest),
            }),
            correspondence: t.correspondence,
            special: t.special,
        }),
        Law::Isomorphic(i) => {
            let gains = JointGains {
                g1: gain("g1", &i.gains.g1),
                g2: gain("g2", &i.gains.g2),
                g_mf: gain("g_mf", &i.gains.g_mf),
                g_sf: gain("g_sf", &i.gains.g_sf),
            };
            let virtual_arm = i.virtual_arm.as_ref().map(|v| VirtualArm {
                b: gain("b", &v.b),
                c: gain("c", &v.c),
                lambda: gain("lambda", &v.lambda),
                rest: c(&v.rest),
                // The virtual arm's numbers are constants: it has no parameter leaf.
                model: Model::cast(
                    virtual_arm.expect("a virtual arm's robot for its law"),
                    Mode::Folded.inertials(),
                    |_, v| Expr::constant(v),
                ),
            });
            Law::Isomorphic(IsomorphicLaw {
                gains,
                virtual_arm,
                special: i.special,
            })
        }
    }
}

/// One arm's model: its constants folded, or in runtime mode those
/// [`Mode::is_param`] says as its own parameter leaves.
fn arm_model(robot: &FramedRobot, arm: Arm, mode: Mode, leaves: &mut Leaves) -> Model<Expr> {
    Model::cast(robot, mode.inertials(), |q, v| {
        if mode.is_param(q, v) {
            leaves.expr(Leaf::ArmParam(arm, q))
        } else {
            Expr::constant(v)
        }
    })
}

/// One arm's signals as leaves.
fn signals(arm: Arm, n: usize, leaves: &mut Leaves) -> Signals<Expr> {
    let w = leaves.inputs(Input::Signal(arm, Signal::Wrench), 6);
    Signals {
        q: leaves.inputs(Input::Signal(arm, Signal::Q), n),
        qd: leaves.inputs(Input::Signal(arm, Signal::Qd), n),
        qdd: leaves.inputs(Input::Signal(arm, Signal::Qdd), n),
        wrench: std::array::from_fn(|k| w[k]),
    }
}

/// What a pair's controller reads of each arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) enum Signal {
    /// `q`.
    Q,
    /// `qd`.
    Qd,
    /// `qdd` (measured).
    Qdd,
    /// The measured wrench.
    Wrench,
}

impl Signal {
    /// Its field name.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Signal::Q => "q",
            Signal::Qd => "qd",
            Signal::Qdd => "qdd",
            Signal::Wrench => "wrench",
        }
    }
}

/// One arm's torques `ID(q, qd, qdd, w)` by the cheapest of the inverse
/// dynamics algorithms (as the control cycle `rac` chooses): each is recorded
/// after everything the body computes so far (`keep`), the graph counted and
/// taken back, and the cheapest recorded again (ties: fewer multiplications,
/// then the first tried). Luh's recursions recompute the link rotations from
/// `q`, which the hash-consed graph shares with the kinematics.
fn cheapest_torques(
    model: &Model<Expr>,
    base: Option<&[OriginInertia<f64>]>,
    motion: &Motion<Expr>,
    signals: &Signals<Expr>,
    qdd: &[Expr],
    wrench: Option<&[Expr; 6]>,
    keep: &[Id],
) -> Vec<Expr> {
    let zero = [Expr::constant(0.0); 6];
    let w = Wrench::from_array(*wrench.unwrap_or(&zero));
    let base = base.map(super::functions::as_literals);
    let record = |id: IdAlgorithm| -> Vec<Expr> {
        let rotation = &motion.kinematics.tool.rotation;
        match id {
            IdAlgorithm::Unified => bilateral::arm_torques(model, motion, &signals.qd, qdd, wrench),
            IdAlgorithm::Luh(form) => {
                luh::inverse_dynamics_with_tool_rotation(model, None, &signals.q, &signals.qd, qdd, &w, rotation, form)
            }
            IdAlgorithm::LuhRegrouped(form) => luh::inverse_dynamics_with_tool_rotation(
                model,
                base.as_deref(),
                &signals.q,
                &signals.qd,
                qdd,
                &w,
                rotation,
                form,
            ),
        }
    };
    let start = mark();
    let mut best: Option<((usize, usize), IdAlgorithm)> = None;
    for id in variants::id_algorithms(base.is_some()) {
        truncate(start);
        let tau = record(id);
        let ids: Vec<Id> = keep.iter().copied().chain(tau.iter().map(|t| t.id())).collect();
        let c = with_graph(|g| OpCounts::of_mask(g, &g.live(&ids)));
        let key = (c.total(), c.mul);
        if best.is_none_or(|(b, _)| key < b) {
            best = Some((key, id));
        }
    }
    truncate(start);
    record(best.expect("at least one algorithm").1)
}

/// For a task-space law on two 1-DOF arms in folded mode whose torques are
/// affine in the eight signals `(x, v, a, f)` of the arms (`f = J^T w`; a
/// slider along a fixed axis, for one): its 16 gains of (2.5)-(2.6) and the
/// torques at zero signals, read off the generic law at unit signals.
/// Recorded in that form, a gain that is zero (CONTROL.md 2.4's special
/// cases: no acceleration term for `m^ = 2 m / (1 + k_mf)`, no force term for
/// `lambda = 2 / m` without force gains) folds away, which the form with a
/// numeric solve cannot show. Gains below 1e-12 of the largest are taken as
/// rounding and zeroed. `None` where the law is not of that kind, or where
/// ten random states (6-D wrenches included) do not confirm the affine form
/// to 1e-10.
fn one_dof_gain_form(
    master: &FramedRobot,
    slave: &FramedRobot,
    task: &Task,
    law: &Law<f64>,
    mode: Mode,
) -> Option<([f64; 16], [f64; 2])> {
    if mode != Mode::Folded || master.dof() != 1 || slave.dof() != 1 || !matches!(law, Law::Task(_)) {
        return None;
    }
    let pair = bilateral::Pair {
        master: Model::numeric(master),
        slave: Model::numeric(slave),
        task: task.clone(),
        law: law.clone(),
        damping: crate::control::solve::Damping::NONE,
    };
    // The wrench along each arm's joint direction that gives f = 1.
    let column = |model: &Model<f64>| crate::recursions::jacobian::jacobian(model, &[0.0]).column(0);
    let unit_wrench = |c: [f64; 6]| -> Option<[f64; 6]> {
        let norm2: f64 = c.iter().map(|x| x * x).sum();
        (norm2 > 0.0).then(|| c.map(|x| x / norm2))
    };
    let (cm, cs) = (column(&pair.master), column(&pair.slave));
    let (wm, ws) = (unit_wrench(cm)?, unit_wrench(cs)?);
    // signals: [x, v, a, f] of the master, then of the slave
    let torques = |x: [f64; 8], extra: [[f64; 6]; 2]| -> Option<[f64; 2]> {
        let arm = |o: usize, w: [f64; 6], e: [f64; 6]| Signals {
            q: vec![x[o]],
            qd: vec![x[o + 1]],
            qdd: vec![x[o + 2]],
            wrench: std::array::from_fn(|k| w[k] * x[o + 3] + e[k]),
        };
        let t = bilateral::control(&pair, &arm(0, wm, extra[0]), &arm(4, ws, extra[1]))?;
        Some([t.master[0], t.slave[0]])
    };
    let none = [[0.0; 6]; 2];
    let offset = torques([0.0; 8], none)?;
    let mut read = [[0.0; 8]; 2];
    for i in 0..8 {
        let mut x = [0.0; 8];
        x[i] = 1.0;
        let t = torques(x, none)?;
        for arm in 0..2 {
            read[arm][i] = t[arm] - offset[arm];
        }
    }
    // (2.5)-(2.6): tau = K_pm x_m + K'_pm v_m + K''_pm a_m + K_fm f_m - (slave terms)
    let mut gains = [0.0; 16];
    for arm in 0..2 {
        for i in 0..4 {
            gains[8 * arm + i] = read[arm][i];
            gains[8 * arm + 4 + i] = -read[arm][4 + i];
        }
    }
    let largest = gains.iter().fold(0.0_f64, |m, g| m.max(g.abs()));
    for g in &mut gains {
        if g.abs() <= 1e-12 * largest {
            *g = 0.0;
        }
    }
    // The affine form must hold at other states, wrenches off the joint's
    // direction included.
    let mut seed = 0x5eed_u64;
    let mut next = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    for _ in 0..10 {
        let x: [f64; 8] = std::array::from_fn(|_| next());
        let extra: [[f64; 6]; 2] = std::array::from_fn(|_| std::array::from_fn(|_| next()));
        let t = torques(x, extra)?;
        let f = |c: &[f64; 6], e: &[f64; 6], fx: f64| fx + c.iter().zip(e).map(|(a, b)| a * b).sum::<f64>();
        let s = [
            x[0],
            x[1],
            x[2],
            f(&cm, &extra[0], x[3]),
            x[4],
            x[5],
            x[6],
            f(&cs, &extra[1], x[7]),
        ];
        for arm in 0..2 {
            let k = &gains[8 * arm..8 * arm + 8];
            let want = offset[arm] + (0..4).map(|i| k[i] * s[i] - k[4 + i] * s[4 + i]).sum::<f64>();
            if (t[arm] - want).abs() > 1e-10 * (1.0 + want.abs()) {
                return None;
            }
        }
    }
    Some((gains, offset))
}

/// Records the controller of a pair (folded mode). `virtual_arm` is the
/// robot of an isomorphic law's virtual arm.
pub(crate) fn record_pair(
    master: &FramedRobot,
    slave: &FramedRobot,
    task: &Task,
    law: &Law<f64>,
    virtual_arm: Option<&FramedRobot>,
    mode: Mode,
) -> PairRecording {
    let numeric_law = law;
    let mut leaves = Leaves::default();
    let ((tau_master, tau_slave, systems), graph) = crate::symbolic::record(|| {
        let models = [
            arm_model(master, Arm::Master, mode, &mut leaves),
            arm_model(slave, Arm::Slave, mode, &mut leaves),
        ];
        let law = symbolic_law(law, virtual_arm, &mut leaves, mode == Mode::Runtime);
        let bases = [
            super::regrouped_parameters(master, mode),
            super::regrouped_parameters(slave, mode),
        ];
        let sm = signals(Arm::Master, models[0].dof(), &mut leaves);
        let ss = signals(Arm::Slave, models[1].dof(), &mut leaves);
        let ids = |v: &[Expr]| -> Vec<Id> { v.iter().map(|e| e.id()).collect() };
        if let Some((gains, offset)) = one_dof_gain_form(master, slave, task, numeric_law, mode) {
            // The law as the 16 gains of (2.5)-(2.6): its zero gains fold.
            let k = gains.map(Expr::constant);
            let one = OneDofLaw::General(k);
            let (m, s) = bilateral::one_dof_torques(&one, [&models[0], &models[1]], &sm, &ss, &Scale::ONE);
            let (m, s) = (m + Expr::constant(offset[0]), s + Expr::constant(offset[1]));
            return (vec![m.id()], vec![s.id()], Vec::new());
        }
        match &law {
            Law::OneDof(one, scale) => {
                let (m, s) = bilateral::one_dof_torques(one, [&models[0], &models[1]], &sm, &ss, scale);
                (vec![m.id()], vec![s.id()], Vec::new())
            }
            Law::Task(t) => {
                let motions = [bilateral::motion(&models[0], &sm), bilateral::motion(&models[1], &ss)];
                let refs = bilateral::task_references(t, task, [&motions[0], &motions[1]], [&sm.wrench, &ss.wrench]);
                let mut systems = Vec::new();
                let mut tau = Vec::new();
                for (k, arm) in [Arm::Master, Arm::Slave].into_iter().enumerate() {
                    let n = models[k].dof();
                    let rows = motions[k].jacobian.rows();
                    let jacobian: Vec<Expr> = task.rows().iter().flat_map(|&r| rows[r].clone()).collect();
                    Expr::section(Section::AdjustedAcceleration);
                    let rhs: Vec<Expr> = task
                        .rows()
                        .iter()
                        .zip(&refs[k].acceleration)
                        .map(|(&r, &a)| a - motions[k].jdot_qdot[r])
                        .collect();
                    let task_rows: Vec<Vec<Expr>> = task.rows().iter().map(|&r| rows[r].clone()).collect();
                    let blocks = match mode {
                        Mode::Folded => super::functions::by_blocks(&task_rows, &rhs, task, &mut leaves, Some(arm)),
                        _ => None,
                    };
                    systems.push(ArmSystem {
                        jacobian: ids(&jacobian),
                        rhs: ids(&rhs),
                        rows: task.len(),
                        dof: n,
                        blocks,
                    });
                    let qdd = leaves.inputs(Input::ArmSolution(arm), n);
                    let s = if k == 0 { &sm } else { &ss };
                    let keep: Vec<Id> = systems
                        .iter()
                        .flat_map(ArmSystem::values)
                        .chain(tau.iter().flatten().copied())
                        .collect();
                    let wrench = Some(&refs[k].wrench);
                    tau.push(ids(&cheapest_torques(
                        &models[k],
                        bases[k].as_deref(),
                        &motions[k],
                        s,
                        &qdd,
                        wrench,
                        &keep,
                    )));
                }
                let slave = tau.pop().expect("two arms");
                (tau.pop().expect("two arms"), slave, systems)
            }
            Law::Isomorphic(i) => {
                let motions = [bilateral::motion(&models[0], &sm), bilateral::motion(&models[1], &ss)];
                let refs = bilateral::isomorphic_references(i, [&motions[0], &motions[1]], [&sm, &ss]);
                let mut tau: Vec<Vec<Id>> = Vec::new();
                for (k, s) in [&sm, &ss].into_iter().enumerate() {
                    let keep: Vec<Id> = tau.iter().flatten().copied().collect();
                    let id = cheapest_torques(
                        &models[k],
                        bases[k].as_deref(),
                        &motions[k],
                        s,
                        &refs[k].acceleration,
                        None,
                        &keep,
                    );
                    tau.push(id.iter().zip(&refs[k].torques).map(|(&a, &b)| (a + b).id()).collect());
                }
                let slave = tau.pop().expect("two arms");
                (tau.pop().expect("two arms"), slave, Vec::new())
            }
        }
    });
    PairRecording {
        graph,
        leaves,
        tau_master,
        tau_slave,
        systems,
    }
}

/// The operations of a recorded pair's controller by part: what the systems
/// and the law need is the kinematics and the law (told apart by section);
/// the rest is the inverse dynamics; the solves are counted on their own.
pub(crate) fn pair_counts(r: &PairRecording) -> PairCounts {
    let g = &r.graph;
    let outputs: Vec<Id> = r.tau_master.iter().chain(&r.tau_slave).copied().collect();
    let mut before: Vec<Id> = r
        .systems
        .iter()
        .flat_map(|s| s.jacobian.iter().chain(&s.rhs))
        .copied()
        .collect();
    if r.systems.is_empty() {
        // No solve: the law's part is what reads both arms.
        before.extend(
            (0..g.nodes().len())
                .map(|i| Id(i as u32))
                .filter(|&id| g.section(id) == Some(Section::BilateralLaw)),
        );
    }
    // What the body computes: the torques, and what the solves read.
    let solves: Vec<Id> = r.systems.iter().flat_map(ArmSystem::values).collect();
    let all = g.live(&[outputs.as_slice(), &before, &solves].concat());
    let cycle = g.live(&before);
    let is_law = |i: usize| {
        matches!(
            g.section(Id(i as u32)),
            Some(Section::BilateralLaw | Section::AdjustedAcceleration)
        )
    };
    let mask = |f: &dyn Fn(usize) -> bool| -> Vec<bool> { (0..all.len()).map(f).collect() };
    let by_blocks = |i: usize| g.section(Id(i as u32)) == Some(Section::SolveByBlocks);
    let kinematics = OpCounts::of_mask(g, &mask(&|i| all[i] && cycle[i] && !is_law(i) && !by_blocks(i)));
    let law = OpCounts::of_mask(g, &mask(&|i| all[i] && is_law(i)));
    let dynamics = OpCounts::of_mask(g, &mask(&|i| all[i] && !cycle[i] && !is_law(i) && !by_blocks(i)));
    // The recorded updates of the later blocks' right-hand sides and |det J|,
    // then the numeric calls.
    let updates = OpCounts::of_mask(g, &mask(&|i| all[i] && by_blocks(i)));
    let (mut solve, mut damped_solve) = (updates, updates);
    for s in &r.systems {
        let (plain, damped) = match &s.blocks {
            None => solve_counts(s.rows, s.dof),
            Some(b) => super::cycle::block_solve_counts(&b.diagonal.iter().map(|d| d.size).collect::<Vec<_>>()),
        };
        solve = solve.plus(&plain);
        damped_solve = damped_solve.plus(&damped);
    }
    PairCounts {
        kinematics,
        law,
        solve,
        damped_solve,
        dynamics,
    }
}

#[cfg(test)]
/// The value of every node of `g` with the leaves' values given.
pub(crate) fn evaluate(g: &Graph, leaf: impl Fn(Leaf) -> f64, leaves: &Leaves) -> Vec<f64> {
    use crate::symbolic::Node;
    let mut v: Vec<f64> = Vec::with_capacity(g.nodes().len());
    for node in g.nodes() {
        let x = match *node {
            Node::Const(bits) => f64::from_bits(bits),
            Node::Leaf(k) => leaf(leaves.get(k)),
            Node::Add(a, b) => v[a.0 as usize] + v[b.0 as usize],
            Node::Sub(a, b) => v[a.0 as usize] - v[b.0 as usize],
            Node::Mul(a, b) => v[a.0 as usize] * v[b.0 as usize],
            Node::Div(a, b) => v[a.0 as usize] / v[b.0 as usize],
            Node::Neg(a) => -v[a.0 as usize],
            Node::Sin(a) => v[a.0 as usize].sin(),
            Node::Cos(a) => v[a.0 as usize].cos(),
            Node::Sqrt(a) => v[a.0 as usize].sqrt(),
        };
        v.push(x);
    }
    v
}

#[cfg(test)]
mod tests {
    use super::{Arm, Input, Leaf, Mode, PairRecording, Signal, evaluate, pair_counts, record_pair};
    use crate::control::bilateral::{
        self, Correspondence, Impedance, IsomorphicLaw, JointGains, Law, OneDofLaw, Pair, Scale, Signals, TaskGains,
        TaskLaw, VirtualArm,
    };
    use crate::control::solve::Damping;
    use crate::control::{Task, solve_sized};
    use crate::frames::FramedRobot;
    use crate::model::{Robot, TaskComponent};
    use crate::recursions::{Model, Pose};

    fn robot(name: &str) -> FramedRobot {
        let path = format!("{}/../robots/{name}.yaml", env!("CARGO_MANIFEST_DIR"));
        FramedRobot::as_written(&Robot::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}")))
    }

    /// SplitMix64, as the tests' generator.
    struct Rng(u64);
    impl Rng {
        fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
            self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^= z >> 31;
            lo + (hi - lo) * ((z >> 11) as f64 / (1u64 << 53) as f64)
        }
        fn signals(&mut self, n: usize) -> Signals<f64> {
            let mut v = |s: f64| (0..n).map(|_| self.uniform(-s, s)).collect::<Vec<_>>();
            let (q, qd, qdd) = (v(2.0), v(1.5), v(3.0));
            Signals {
                q,
                qd,
                qdd,
                wrench: std::array::from_fn(|_| self.uniform(-10.0, 10.0)),
            }
        }
    }

    /// The recorded controller evaluated at `(m, s)`: the graph once for the
    /// systems, the numeric solves, the graph again at their solutions.
    fn run(r: &PairRecording, m: &Signals<f64>, s: &Signals<f64>) -> (Vec<f64>, Vec<f64>) {
        fn value<'a>(m: &'a Signals<f64>, s: &'a Signals<f64>, solutions: &'a [Vec<f64>]) -> impl Fn(Leaf) -> f64 + 'a {
            move |leaf: Leaf| match leaf {
                Leaf::Input(Input::Signal(arm, signal), i) => {
                    let x = if arm == Arm::Master { m } else { s };
                    match signal {
                        Signal::Q => x.q[i],
                        Signal::Qd => x.qd[i],
                        Signal::Qdd => x.qdd[i],
                        Signal::Wrench => x.wrench[i],
                    }
                }
                Leaf::Input(Input::ArmSolution(arm), i) => solutions.get(arm as usize).map_or(0.0, |x| x[i]),
                // A solve by blocks' own unknowns: the torques read only the solution.
                Leaf::Input(Input::Block(..) | Input::BlockDet(_), _) => 0.0,
                other => panic!("a folded pair reads no {other:?}"),
            }
        }
        let first = evaluate(&r.graph, value(m, s, &[]), &r.leaves);
        let solutions: Vec<Vec<f64>> = r
            .systems
            .iter()
            .map(|sys| {
                let j: Vec<Vec<f64>> = sys
                    .jacobian
                    .chunks(sys.dof)
                    .map(|row| row.iter().map(|id| first[id.0 as usize]).collect())
                    .collect();
                let b: Vec<f64> = sys.rhs.iter().map(|id| first[id.0 as usize]).collect();
                solve_sized(&j, &b, &Damping::NONE).expect("a supported size").0
            })
            .collect();
        let v = evaluate(&r.graph, value(m, s, &solutions), &r.leaves);
        let get = |ids: &[crate::symbolic::Id]| ids.iter().map(|id| v[id.0 as usize]).collect();
        (get(&r.tau_master), get(&r.tau_slave))
    }

    fn close(a: &[f64], b: &[f64]) -> bool {
        let scale = b.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-10 * scale)
    }

    fn task_law(n: usize, impedance: bool, correspondence: Correspondence) -> TaskLaw<f64> {
        let v = |x: f64| vec![x; n];
        TaskLaw {
            gains: TaskGains {
                k1: v(20.0),
                k2: v(100.0),
                k_mf: v(0.5),
                k_sf: v(0.25),
            },
            impedance: impedance.then(|| Impedance {
                m: v(2.0),
                b: v(1.0),
                c: v(3.0),
                lambda: v(0.1),
                rest: Pose::identity(),
            }),
            correspondence,
            special: None,
        }
    }

    fn isomorphic(n: usize, virtual_arm: Option<Model<f64>>) -> IsomorphicLaw<f64> {
        let v = |x: f64| vec![x; n];
        IsomorphicLaw {
            gains: JointGains {
                g1: v(20.0),
                g2: v(100.0),
                g_mf: v(0.5),
                g_sf: v(0.0),
            },
            virtual_arm: virtual_arm.map(|model| VirtualArm {
                model,
                b: v(1.0),
                c: v(2.0),
                lambda: v(0.1),
                rest: v(0.1),
            }),
            special: None,
        }
    }

    /// A test pair: what it is, master, slave, task, law, virtual arm.
    type Case<'a> = (
        &'a str,
        &'a FramedRobot,
        &'a FramedRobot,
        Task,
        Law<f64>,
        Option<&'a FramedRobot>,
    );

    /// The recorded controller of every kind of law equals the generic law.
    #[test]
    fn recorded_controllers_equal_the_generic_laws() {
        let planar = robot("planar2");
        let planar3 = robot("planar3");
        let (puma, stanford) = (robot("puma560"), robot("stanford"));
        let slider = robot("slider1");
        let xy = Task::of(&[TaskComponent::X, TaskComponent::Y]);
        let xyrz = Task::of(&[TaskComponent::X, TaskComponent::Y, TaskComponent::Rz]);
        let model = Model::numeric;
        let cases: Vec<Case> = vec![
            (
                "slider1 general",
                &slider,
                &slider,
                Task::of(&[TaskComponent::X]),
                Law::OneDof(
                    OneDofLaw::General(std::array::from_fn(|k| (k as f64 - 7.0) * 3.0)),
                    Scale {
                        position: 2.0,
                        force: 0.5,
                    },
                ),
                None,
            ),
            (
                "slider1 kappa",
                &slider,
                &slider,
                Task::of(&[TaskComponent::X]),
                Law::OneDof(
                    OneDofLaw::Kappa {
                        kappa: 0.8,
                        mass: 5.48,
                        kv: 163.5,
                        kp: 1406.1,
                    },
                    Scale::ONE,
                ),
                None,
            ),
            (
                "planar2 ideal III",
                &planar,
                &planar,
                xy.clone(),
                Law::Task(task_law(2, false, Correspondence::IDENTITY)),
                None,
            ),
            (
                "planar2 intervenient, scaled",
                &planar,
                &planar,
                xy.clone(),
                Law::Task(task_law(
                    2,
                    true,
                    Correspondence::at_zero(
                        &model(&planar),
                        &model(&planar),
                        Scale {
                            position: 2.0,
                            force: 0.5,
                        },
                    ),
                )),
                None,
            ),
            (
                "planar3 intervenient",
                &planar3,
                &planar3,
                xyrz,
                Law::Task(task_law(3, true, Correspondence::IDENTITY)),
                None,
            ),
            (
                "puma560 and stanford intervenient",
                &puma,
                &stanford,
                Task::full(),
                Law::Task(task_law(
                    6,
                    true,
                    Correspondence::at_zero(&model(&puma), &model(&stanford), Scale::ONE),
                )),
                None,
            ),
            (
                "planar2 isomorphic",
                &planar,
                &planar,
                xy.clone(),
                Law::Isomorphic(isomorphic(2, None)),
                None,
            ),
            (
                "planar2 isomorphic, virtual arm",
                &planar,
                &planar,
                xy,
                Law::Isomorphic(isomorphic(2, Some(model(&planar)))),
                Some(&planar),
            ),
        ];
        let mut rng = Rng(7);
        for (what, m, s, task, law, virtual_arm) in cases {
            let r = record_pair(m, s, &task, &law, virtual_arm, Mode::Folded);
            let pair = Pair {
                master: model(m),
                slave: model(s),
                task,
                law,
                damping: Damping::NONE,
            };
            for case in 0..50 {
                let (sm, ss) = (rng.signals(m.dof()), rng.signals(s.dof()));
                let want = bilateral::control(&pair, &sm, &ss).expect("fits");
                let (tm, ts) = run(&r, &sm, &ss);
                assert!(
                    close(&tm, &want.master),
                    "{what} case {case}: master {tm:?} vs {:?}",
                    want.master
                );
                assert!(
                    close(&ts, &want.slave),
                    "{what} case {case}: slave {ts:?} vs {:?}",
                    want.slave
                );
            }
            let c = pair_counts(&r);
            assert!(c.total().mul > 0, "{what}: counted");
        }
    }

    /// Which signals a recorded controller reads.
    fn reads(r: &PairRecording, signal: Signal) -> bool {
        let outputs: Vec<_> = r.tau_master.iter().chain(&r.tau_slave).copied().collect();
        let live = r.graph.live(&outputs);
        r.graph.nodes().iter().zip(&live).any(|(node, &l)| {
            l && matches!(node, crate::symbolic::Node::Leaf(k)
                if matches!(r.leaves.get(*k), Leaf::Input(Input::Signal(_, s), _) if s == signal))
        })
    }

    /// A 1-DOF law reads a signal only through a nonzero gain: CONTROL.md
    /// 2.4's special cases (no acceleration, no force) set those gains to 0,
    /// and the folded controller then reads neither the arms' accelerations
    /// nor their forces.
    #[test]
    fn zero_gains_fold_their_signal_away() {
        let slider = robot("slider1");
        let x = Task::of(&[TaskComponent::X]);
        // K_mpm, Kd_mpm, Kdd_mpm, K_mfm, K_mps, ... as GENERAL_GAIN_NAMES.
        let gains = |acceleration: f64, force: f64| {
            let mut k = [1.0; 16];
            for i in [2, 6, 10, 14] {
                k[i] = acceleration;
            }
            for i in [3, 7, 11, 15] {
                k[i] = force;
            }
            Law::OneDof(OneDofLaw::General(k), Scale::ONE)
        };
        let general = record_pair(&slider, &slider, &x, &gains(1.0, 1.0), None, Mode::Folded);
        assert!(reads(&general, Signal::Qdd) && reads(&general, Signal::Wrench));
        let no_acceleration = record_pair(&slider, &slider, &x, &gains(0.0, 1.0), None, Mode::Folded);
        assert!(!reads(&no_acceleration, Signal::Qdd) && reads(&no_acceleration, Signal::Wrench));
        let no_force = record_pair(&slider, &slider, &x, &gains(1.0, 0.0), None, Mode::Folded);
        assert!(!reads(&no_force, Signal::Wrench) && reads(&no_force, Signal::Qdd));
    }
}

#[cfg(test)]
mod special_cases {
    use super::{Input, Leaf, Mode, Signal, record_pair};
    use crate::control::Task;
    use crate::control::bilateral::{Correspondence, Impedance, Law, TaskGains, TaskLaw};
    use crate::frames::FramedRobot;
    use crate::model::{Robot, TaskComponent};
    use crate::recursions::{Model, Pose};

    /// CONTROL.md 2.4's special cases of the intervenient law (3.22)-(3.23)
    /// on two sliders of mass m: with `m^ = 2 m / (1 + k_mf)` (`k_mf = k_sf`)
    /// the folded controller reads neither arm's acceleration; with `lambda
    /// = 2 / m` and no force gains it reads neither arm's force; in general
    /// it reads both.
    #[test]
    fn the_intervenient_laws_special_cases_read_no_acceleration_or_no_force() {
        let path = format!("{}/../robots/slider1.yaml", env!("CARGO_MANIFEST_DIR"));
        let slider = FramedRobot::as_written(&Robot::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}")));
        let m = crate::recursions::mass_matrix::mass_matrix(&Model::numeric(&slider), &[0.0])[0][0];
        let law = |m_hat: f64, lambda: f64, k_f: f64| {
            Law::Task(TaskLaw {
                gains: TaskGains {
                    k1: vec![20.0],
                    k2: vec![100.0],
                    k_mf: vec![k_f],
                    k_sf: vec![k_f],
                },
                impedance: Some(Impedance {
                    m: vec![m_hat],
                    b: vec![1.0],
                    c: vec![3.0],
                    lambda: vec![lambda],
                    rest: Pose::identity(),
                }),
                correspondence: Correspondence::IDENTITY,
                special: None,
            })
        };
        let x = Task::of(&[TaskComponent::X]);
        let reads = |law: &Law<f64>, signal: Signal| {
            let r = record_pair(&slider, &slider, &x, law, None, Mode::Folded);
            assert!(r.systems.is_empty(), "recorded as the 16 gains, without a solve");
            let outputs: Vec<_> = r.tau_master.iter().chain(&r.tau_slave).copied().collect();
            let live = r.graph.live(&outputs);
            r.graph.nodes().iter().zip(&live).any(|(node, &l)| {
                l && matches!(node, crate::symbolic::Node::Leaf(k)
                    if matches!(r.leaves.get(*k), Leaf::Input(Input::Signal(_, s), _) if s == signal))
            })
        };
        let general = law(1.0, 0.1, 0.5);
        assert!(reads(&general, Signal::Qdd) && reads(&general, Signal::Wrench));
        let no_acceleration = law(2.0 * m / (1.0 + 0.5), 0.1, 0.5);
        assert!(
            !reads(&no_acceleration, Signal::Qdd),
            "m^ = 2 m / (1 + k_mf): no acceleration"
        );
        assert!(reads(&no_acceleration, Signal::Wrench));
        let no_force = law(1.0, 2.0 / m, 0.0);
        assert!(!reads(&no_force, Signal::Wrench), "lambda = 2 / m, k_f = 0: no force");
        assert!(reads(&no_force, Signal::Qdd));
    }
}
