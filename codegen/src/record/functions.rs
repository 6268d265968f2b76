//! One variant of one function, recorded: the recursions called with symbolic
//! inputs, their results typed as [`Outputs`].

use super::outputs::{Blocks, DiagonalBlock, Dim, System};
use super::{Function, IdAlgorithm, Input, Leaf, Leaves, MassAlgorithm, Mode, Outputs, Rate, Target, Value, Variant};
use crate::control::Task;
use crate::control::rac::{self, Gains, Target as Desired};
use crate::frames::FramedRobot;
use crate::recursions::base_parameters::{self, BaseParameter, OriginInertia};
use crate::recursions::jacobian::{Jacobian, Rates};
use crate::recursions::kinematics::{Kinematics, kinematics, kinematics_in_frame};
use crate::recursions::mass_matrix::{composite_mass_matrix, crba, crba_about_origins};
use crate::recursions::{Mat3, Model, Pose, Vec3, Wrench, luh, unified};
use crate::scalar::{Scalar, Section};
use crate::symbolic::{Expr, Id, mark, truncate, with_graph};

/// The symbolic inputs of a recording.
struct Inputs {
    q: Vec<Expr>,
    qd: Vec<Expr>,
    qdd: Vec<Expr>,
    wrench: Wrench<Expr>,
}

impl Inputs {
    fn new(n: usize, leaves: &mut Leaves) -> Inputs {
        Inputs::with_accelerations(n, leaves, Input::Qdd)
    }

    /// With the joint accelerations read from `qdd` (an argument, or a control
    /// cycle's solution).
    fn with_accelerations(n: usize, leaves: &mut Leaves, qdd: Input) -> Inputs {
        // (The wrench first: the leaves' order decides the operands' canonical order.)
        let w = leaves.inputs(Input::Wrench, 6);
        let (q, qd, qdd) = (
            leaves.inputs(Input::Q, n),
            leaves.inputs(Input::Qd, n),
            leaves.inputs(qdd, n),
        );
        Inputs {
            q,
            qd,
            qdd,
            wrench: Wrench::from_array([w[0], w[1], w[2], w[3], w[4], w[5]]),
        }
    }
}

/// One recording's model, inputs and regrouped parameters.
struct Context<'a> {
    model: Model<Expr>,
    x: Inputs,
    base: &'a [OriginInertia<f64>],
}

/// Luh's inverse dynamics without a tip wrench in one form (inside an active recording).
pub(super) fn luh_without_wrench(robot: &FramedRobot, mode: Mode, form: luh::Form, leaves: &mut Leaves) -> Vec<Id> {
    let model = super::symbolic_model(robot, mode, leaves);
    let x = Inputs::new(model.dof(), leaves);
    luh::inverse_dynamics_in_form(&model, &x.q, &x.qd, &x.qdd, None, form)
        .iter()
        .map(|t| t.id())
        .collect()
}

/// Several variants of `target` recorded in one session, sharing the work
/// their recordings have in common: a fresh recording of each variant would
/// repeat the same prefix (the model, the inputs, for the unified function the
/// kinematics, Jacobian and rates, then per link frame the rates there, then
/// per algorithm the torques); here each prefix is recorded once and the
/// graph truncated back to it ([`mark`]) for the next continuation, which
/// gives every variant exactly the graph its own recording would give.
/// `finish` sees each variant's graph and outputs (its index in `variants`)
/// before the graph is truncated again; the leaves are the same for all.
pub(super) fn branches(
    robot: &FramedRobot,
    mode: Mode,
    target: Target,
    variants: &[Variant],
    base: &[OriginInertia<f64>],
    finish: &mut super::Branches,
) {
    let mut leaves = Leaves::default();
    crate::symbolic::record(|| {
        let model = super::symbolic_model(robot, mode, &mut leaves);
        let x = Inputs::new(model.dof(), &mut leaves);
        let c = Context { model, x, base };
        let mut done = |k: usize, outputs: Outputs| with_graph(|g| finish(k, g, &leaves, outputs));
        match target {
            Target::Function(Function::Unified) => c.unified_branches(variants, &mut done),
            _ => {
                let start = mark();
                for (k, v) in variants.iter().enumerate() {
                    truncate(start);
                    let outputs = c.variant(target, v);
                    done(k, outputs);
                }
            }
        }
    });
}

/// The control cycle's variants (one per inverse dynamics algorithm),
/// recorded in one session: the cycle up to the solve once, then the torques
/// of each algorithm from it ([`branches`]).
pub(super) fn rac_branches(
    robot: &FramedRobot,
    mode: Mode,
    task: &Task,
    variants: &[Variant],
    base: &[OriginInertia<f64>],
    finish: &mut super::Branches,
) {
    let mut leaves = Leaves::default();
    crate::symbolic::record(|| {
        let model = super::symbolic_model(robot, mode, &mut leaves);
        let x = Inputs::with_accelerations(model.dof(), &mut leaves, Input::Solution);
        let c = Context { model, x, base };
        let target = {
            let p = leaves.inputs(Input::TargetPosition, 3);
            let r = leaves.inputs(Input::TargetRotation, 9);
            let six = |input, leaves: &mut Leaves| -> [Expr; 6] {
                let v = leaves.inputs(input, 6);
                std::array::from_fn(|k| v[k])
            };
            Desired {
                position: Vec3::new(p[0], p[1], p[2]),
                rotation: Mat3::from_rows([[r[0], r[1], r[2]], [r[3], r[4], r[5]], [r[6], r[7], r[8]]]),
                velocity: six(Input::TargetVelocity, &mut leaves),
                acceleration: six(Input::TargetAcceleration, &mut leaves),
            }
        };
        let gains = {
            let (k1, k2) = (leaves.inputs(Input::K1, 6), leaves.inputs(Input::K2, 6));
            Gains {
                k1: std::array::from_fn(|k| k1[k]),
                k2: std::array::from_fn(|k| k2[k]),
            }
        };
        let prepared = rac::prepare(&c.model, task, &c.x.q, &c.x.qd, &target, &gains);
        // The system named by task component: jacobian_rz_0, rhs_rz.
        let components = task.components();
        let n = c.model.dof();
        let system = System {
            jacobian: Value::labelled(
                components
                    .iter()
                    .flat_map(|t| (0..n).map(move |j| format!("jacobian_{}_{j}", t.name())))
                    .collect(),
                &prepared.task_jacobian.concat(),
            ),
            rhs: Value::labelled(
                components.iter().map(|t| format!("rhs_{}", t.name())).collect(),
                &prepared.rhs,
            ),
            rows: task.len(),
            blocks: by_blocks(&prepared.task_jacobian, &prepared.rhs, task, &mut leaves, None),
        };
        let shared = Shared {
            kin: prepared.kinematics.clone(),
            jac: prepared.jacobian.clone(),
            rates: prepared.rates.clone(),
        };
        let start = mark();
        for (k, v) in variants.iter().enumerate() {
            let Variant::Rac { id } = *v else {
                unreachable!("control cycle variants only")
            };
            truncate(start);
            let tau = c.unified_torques(&shared, id);
            let outputs = Outputs {
                fields: vec![
                    ("tau", Value::joints("tau", &tau)),
                    ("qdd", Value::joints("qdd", &c.x.qdd)),
                    ("acceleration", Value::six("acceleration", prepared.acceleration)),
                    ("error", Value::six("error", prepared.error)),
                ],
                system: Some(system.clone()),
            };
            with_graph(|g| finish(k, g, &leaves, outputs));
        }
    });
}

/// The regressor's variants (one per form of Luh's recursion) in one session
/// ([`branches`]): for each base parameter of `base`, the torques with that
/// standard parameter alone equal to 1 and no friction (the model's gravity:
/// a parameter in runtime mode), then for each joint the column of its
/// viscous friction, `qd_i` in row `i`. Row-major, `DOF x (base + DOF)`.
pub(super) fn regressor_branches(
    robot: &FramedRobot,
    mode: Mode,
    base: &[BaseParameter],
    variants: &[Variant],
    finish: &mut super::Branches,
) {
    let mut leaves = Leaves::default();
    crate::symbolic::record(|| {
        let model = super::symbolic_model(robot, mode, &mut leaves);
        let n = model.dof();
        let (q, qd, qdd) = (
            leaves.inputs(Input::Q, n),
            leaves.inputs(Input::Qd, n),
            leaves.inputs(Input::Qdd, n),
        );
        let start = mark();
        for (k, v) in variants.iter().enumerate() {
            let Variant::Regressor(form) = *v else {
                unreachable!("regressor variants only")
            };
            truncate(start);
            let columns = base_parameters::regressor(&model, base, &q, &qd, &qdd, form);
            let cols = columns.len();
            let ids = (0..n).flat_map(|r| columns.iter().map(move |c| c[r].id())).collect();
            let outputs = Outputs::one(Value::Matrix {
                element: "regressor",
                rows: Dim::Dof,
                cols: Dim::Fixed(cols),
                ids,
            });
            with_graph(|g| finish(k, g, &leaves, outputs));
        }
    });
}

/// The base parameters' values (one variant, [`base_parameters::base_values`]
/// on the symbolic model: in runtime mode the `Params` fields, carried into
/// the module's frames).
pub(super) fn base_values_branch(
    robot: &FramedRobot,
    mode: Mode,
    base: &[BaseParameter],
    finish: &mut super::Branches,
) {
    let mut leaves = Leaves::default();
    crate::symbolic::record(|| {
        let model = super::symbolic_model(robot, mode, &mut leaves);
        let values = base_parameters::base_values(&model, base);
        let outputs = Outputs::one(Value::Matrix {
            element: "base",
            rows: Dim::Fixed(values.len()),
            cols: Dim::Fixed(1),
            ids: values.iter().map(|v| v.id()).collect(),
        });
        with_graph(|g| finish(0, g, &leaves, outputs));
    });
}

/// For a square task Jacobian whose zeros make it block lower triangular
/// ([`super::blocks::block_triangular`], more than one block): the blocks,
/// the right-hand side of each less the columns of the blocks before it
/// (recorded here, in [`Section::SolveByBlocks`]), the solution assembled from
/// the blocks' leaves, and `|det J|` as the product of theirs.
pub(super) fn by_blocks(
    j: &[Vec<Expr>],
    rhs: &[Expr],
    task: &Task,
    leaves: &mut Leaves,
    owner: Option<super::Arm>,
) -> Option<Blocks> {
    let n = j.first()?.len();
    if j.len() != n {
        return None;
    }
    let is_zero = |e: &Expr| with_graph(|g| g.value(e.id()) == Some(0.0));
    let pattern: Vec<Vec<bool>> = j.iter().map(|row| row.iter().map(|e| !is_zero(e)).collect()).collect();
    let order = super::blocks::block_triangular(&pattern).filter(|b| b.len() > 1)?;
    let components = task.components();
    let prefix = owner.map_or(String::new(), |arm| format!("{}_", arm.name()));
    Expr::section(Section::SolveByBlocks);
    let mut x: Vec<Option<Expr>> = vec![None; n];
    let mut diagonal = Vec::new();
    let mut det: Option<Expr> = None;
    for (k, (rows, cols)) in order.iter().enumerate() {
        let block_rhs: Vec<Expr> = rows
            .iter()
            .map(|&r| {
                (0..n).fold(rhs[r], |s, c| match x[c] {
                    Some(xc) if pattern[r][c] => s - j[r][c] * xc,
                    _ => s,
                })
            })
            .collect();
        let entries: Vec<Expr> = rows.iter().flat_map(|&r| cols.iter().map(move |&c| j[r][c])).collect();
        let names = |what: &str| -> Vec<String> {
            rows.iter()
                .flat_map(|&r| cols.iter().map(move |&c| (r, c)))
                .map(|(r, c)| format!("{prefix}{what}_{}_{c}", components[r].name()))
                .collect()
        };
        diagonal.push(DiagonalBlock {
            jacobian: Value::labelled(names("jacobian"), &entries),
            rhs: Value::labelled(
                rows.iter()
                    .map(|&r| format!("{prefix}block_rhs_{}", components[r].name()))
                    .collect(),
                &block_rhs,
            ),
            size: rows.len(),
        });
        let unknowns = leaves.inputs(Input::Block(owner, k), cols.len());
        for (i, &c) in cols.iter().enumerate() {
            x[c] = Some(unknowns[i]);
        }
        let det_k = leaves.expr(Leaf::Input(Input::BlockDet(owner), k));
        det = Some(det.map_or(det_k, |d| d * det_k));
    }
    let x: Vec<Expr> = x.into_iter().map(|e| e.expect("every column in a block")).collect();
    Some(Blocks {
        diagonal,
        x: Value::labelled((0..n).map(|c| format!("{prefix}x_{c}")).collect(), &x),
        det: Value::labelled(vec![format!("{prefix}det_j")], &[det.expect("blocks")]),
    })
}

/// Numeric inertial parameters as literals.
pub(super) fn as_literals(base: &[OriginInertia<f64>]) -> Vec<OriginInertia<Expr>> {
    base.iter().map(|p| p.map(Expr::constant)).collect()
}

/// `v` (in the coordinates of the frame whose orientation in the world is `r`) in world coordinates.
fn to_world(r: &Mat3<Expr>, v: [Expr; 6]) -> [Expr; 6] {
    let a = r.mul_vec(Vec3::new(v[0], v[1], v[2]));
    let b = r.mul_vec(Vec3::new(v[3], v[4], v[5]));
    [a.x, a.y, a.z, b.x, b.y, b.z]
}

/// A Jacobian in the coordinates of the frame whose orientation is `r`, in world coordinates.
fn jacobian_to_world(r: &Mat3<Expr>, jac: &Jacobian<Expr>) -> Jacobian<Expr> {
    let cols: Vec<[Expr; 6]> = (0..jac.beta.len()).map(|c| to_world(r, jac.column(c))).collect();
    Jacobian {
        beta: cols.iter().map(|c| Vec3::new(c[0], c[1], c[2])).collect(),
        gamma: cols.iter().map(|c| Vec3::new(c[3], c[4], c[5])).collect(),
    }
}

/// The kinematic terms every unified variant starts from.
struct Shared {
    kin: Kinematics<Expr>,
    jac: Jacobian<Expr>,
    rates: Rates<Expr>,
}

/// J, J qdot and Jdot qdot in world coordinates.
type WorldRates = (Jacobian<Expr>, [Expr; 6], [Expr; 6]);

impl Context<'_> {
    /// One variant of `target` (after the model and inputs).
    fn variant(&self, target: Target, variant: &Variant) -> Outputs {
        let with_wrench = target != Target::INVERSE_DYNAMICS_WITHOUT_WRENCH;
        match (*variant, target) {
            (Variant::Pose { halves_at }, _) => Outputs::one(Value::pose(&self.pose(halves_at))),
            (Variant::Rates { rate, frame }, _) => self.rates(rate, frame),
            (Variant::InverseDynamics(id), _) => {
                let tau = self.inverse_dynamics(id, with_wrench.then_some(&self.x.wrench));
                Outputs::one(Value::joints("tau", &tau))
            }
            (Variant::MassMatrix(m), _) => {
                let kin = kinematics(&self.model, &self.x.q);
                let jac = Jacobian::from_kinematics(&self.model, &kin);
                Outputs::one(Value::joint_matrix("mass", &self.mass(m, &kin, &jac)))
            }
            (Variant::Unified { id, mass, rates_frame }, Target::Function(Function::Unified)) => {
                let shared = self.shared();
                let world = self.world_rates(&shared, rates_frame);
                let tau = self.unified_torques(&shared, id);
                self.unified_outputs(&shared, world, &tau, mass)
            }
            (Variant::Unified { .. }, _) => unreachable!("unified variants belong to the unified function"),
            (Variant::Rac { .. }, _) => unreachable!("control cycle variants are recorded by rac_branches"),
            (Variant::Regressor(_) | Variant::BaseParameterValues, _) => {
                unreachable!("the regressor is recorded by regressor_branches")
            }
        }
    }

    /// The unified variants, each prefix recorded once (see [`branches`]).
    fn unified_branches(&self, variants: &[Variant], done: &mut dyn FnMut(usize, Outputs)) {
        let key = |v: &Variant| match *v {
            Variant::Unified { id, mass, rates_frame } => (rates_frame, id, mass),
            _ => unreachable!("unified variants only"),
        };
        let shared = self.shared();
        let after_shared = mark();
        let mut recorded = vec![false; variants.len()];
        for k in 0..variants.len() {
            if recorded[k] {
                continue;
            }
            let (frame, _, _) = key(&variants[k]);
            truncate(after_shared);
            let world = self.world_rates(&shared, frame);
            let after_world = mark();
            for i in k..variants.len() {
                let (frame_i, id, _) = key(&variants[i]);
                if recorded[i] || frame_i != frame {
                    continue;
                }
                truncate(after_world);
                let tau = self.unified_torques(&shared, id);
                let after_tau = mark();
                for j in i..variants.len() {
                    let (frame_j, id_j, mass) = key(&variants[j]);
                    if recorded[j] || frame_j != frame || id_j != id {
                        continue;
                    }
                    truncate(after_tau);
                    let outputs = self.unified_outputs(&shared, world.clone(), &tau, mass);
                    done(j, outputs);
                    recorded[j] = true;
                }
            }
        }
    }

    /// The tool pose, in one pass or in two halves meeting at link frame `j`:
    /// world <- frame j (forward from the world), frame j <- tool (forward from frame j).
    fn pose(&self, halves_at: Option<usize>) -> Pose<Expr> {
        let (model, q) = (&self.model, &self.x.q);
        match halves_at {
            None => kinematics(model, q).tool,
            Some(j) => {
                let head = kinematics(model, q).frames[j - 1];
                let tail = kinematics_in_frame(model, q, j).0.tool;
                Expr::section(Section::ToolPoseFromHalves { frame: j });
                Pose {
                    rotation: head.rotation.mul_mat(&tail.rotation),
                    position: head.position + head.rotation.mul_vec(tail.position),
                }
            }
        }
    }

    /// The kinematics in the world or in link frame `j`, with the rotation of frame `j`.
    fn kinematics_in(&self, frame: Option<usize>) -> (Kinematics<Expr>, Option<Mat3<Expr>>) {
        match frame {
            Some(j) => {
                let (kin, r) = kinematics_in_frame(&self.model, &self.x.q, j);
                (kin, Some(r))
            }
            None => (kinematics(&self.model, &self.x.q), None),
        }
    }

    fn rates(&self, rate: Rate, frame: Option<usize>) -> Outputs {
        let (kin, r) = self.kinematics_in(frame);
        let jac = Jacobian::from_kinematics(&self.model, &kin);
        if rate == Rate::Jacobian {
            let jac = match r {
                None => jac,
                Some(r) => {
                    Expr::section(Section::IntoWorld);
                    jacobian_to_world(&r, &jac)
                }
            };
            return Outputs::one(Value::jacobian(&jac));
        }
        let rates = Rates::new(&jac, &self.x.qd);
        let (element, value) = match rate {
            Rate::TipVelocity => ("velocity", rates.tip_velocity()),
            _ => ("jdot_qdot", rates.jdot_qdot()),
        };
        Expr::section(Section::IntoWorld);
        let value = match r {
            Some(r) => to_world(&r, value),
            None => value,
        };
        Outputs::one(Value::six(element, value))
    }

    fn inverse_dynamics(&self, id: IdAlgorithm, wrench: Option<&Wrench<Expr>>) -> Vec<Expr> {
        let (m, x) = (&self.model, &self.x);
        match id {
            IdAlgorithm::Unified => unified::inverse_dynamics(m, &x.q, &x.qd, &x.qdd, wrench),
            IdAlgorithm::Luh(form) => luh::inverse_dynamics_in_form(m, &x.q, &x.qd, &x.qdd, wrench, form),
            IdAlgorithm::LuhRegrouped(form) => {
                let p = as_literals(self.base);
                luh::inverse_dynamics_about_origins(m, &p, &x.q, &x.qd, &x.qdd, wrench, form)
            }
        }
    }

    /// M(q) as the columns of Luh's inverse dynamics at qdot = 0, qddot = e_j,
    /// without gravity and friction.
    fn mass_by_columns(&self) -> Vec<Vec<Expr>> {
        let n = self.model.dof();
        let mut m = self.model.clone();
        m.gravity = Vec3::zero();
        for l in &mut m.links {
            l.viscous = Expr::zero();
        }
        let zero = vec![Expr::zero(); n];
        let cols: Vec<Vec<Expr>> = (0..n)
            .map(|j| {
                let mut e = zero.clone();
                e[j] = Expr::one();
                luh::inverse_dynamics(&m, &self.x.q, &zero, &e, None)
            })
            .collect();
        (0..n).map(|r| (0..n).map(|c| cols[c][r]).collect()).collect()
    }

    fn mass(&self, which: MassAlgorithm, kin: &Kinematics<Expr>, jac: &Jacobian<Expr>) -> Vec<Vec<Expr>> {
        match which {
            MassAlgorithm::Composite => composite_mass_matrix(&self.model, kin, jac),
            MassAlgorithm::LuhColumns => self.mass_by_columns(),
            MassAlgorithm::Crba => crba(&self.model, &self.x.q),
            MassAlgorithm::CrbaRegrouped => crba_about_origins(&self.model, &as_literals(self.base), &self.x.q),
        }
    }

    /// The unified function's first part: kinematics, Jacobian and rates in the world.
    fn shared(&self) -> Shared {
        let kin = kinematics(&self.model, &self.x.q);
        let jac = Jacobian::from_kinematics(&self.model, &kin);
        let rates = Rates::new(&jac, &self.x.qd);
        Shared { kin, jac, rates }
    }

    /// J, J qdot and Jdot qdot as the unified function returns them: from the
    /// world rates, or computed in link frame `j` and rotated into the world.
    fn world_rates(&self, s: &Shared, rates_frame: Option<usize>) -> WorldRates {
        let (model, x) = (&self.model, &self.x);
        match rates_frame {
            None => (s.jac.clone(), s.rates.tip_velocity(), s.rates.jdot_qdot()),
            Some(j) => {
                let (kin_j, r) = kinematics_in_frame(model, &x.q, j);
                let jac_j = Jacobian::from_kinematics(model, &kin_j);
                let rates_j = Rates::new(&jac_j, &x.qd);
                Expr::section(Section::IntoWorld);
                let world = jacobian_to_world(&r, &jac_j);
                (
                    world,
                    to_world(&r, rates_j.tip_velocity()),
                    to_world(&r, rates_j.jdot_qdot()),
                )
            }
        }
    }

    /// The unified function's torques, reusing the kinematic terms.
    fn unified_torques(&self, s: &Shared, id: IdAlgorithm) -> Vec<Expr> {
        let (model, x) = (&self.model, &self.x);
        let (kin, jac, rates) = (&s.kin, &s.jac, &s.rates);
        let tool_rotation = &kin.tool.rotation;
        match id {
            IdAlgorithm::Unified => unified::torques(model, kin, jac, rates, &x.qd, &x.qdd, Some(&x.wrench)),
            IdAlgorithm::Luh(form) => luh::inverse_dynamics_with_tool_rotation(
                model,
                None,
                &x.q,
                &x.qd,
                &x.qdd,
                &x.wrench,
                tool_rotation,
                form,
            ),
            IdAlgorithm::LuhRegrouped(form) => luh::inverse_dynamics_with_tool_rotation(
                model,
                Some(&as_literals(self.base)),
                &x.q,
                &x.qd,
                &x.qdd,
                &x.wrench,
                tool_rotation,
                form,
            ),
        }
    }

    /// The unified function's M(q) and its outputs.
    fn unified_outputs(&self, s: &Shared, world: WorldRates, tau: &[Expr], mass: MassAlgorithm) -> Outputs {
        let (out_jac, out_vel, out_jdq) = world;
        let mm = self.mass(mass, &s.kin, &s.jac);
        Outputs::fields(vec![
            ("pose", Value::pose(&s.kin.tool)),
            ("jacobian", Value::jacobian(&out_jac)),
            ("velocity", Value::six("velocity", out_vel)),
            ("jdot_qdot", Value::six("jdot_qdot", out_jdq)),
            ("tau", Value::joints("tau", tau)),
            ("mass_matrix", Value::joint_matrix("mass", &mm)),
        ])
    }
}
