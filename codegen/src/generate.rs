//! Recording: the generic recursion run with the symbolic scalar, once per
//! generated function, in the chosen parameter mode.
//!
//! Where two correct algorithms exist for a function (the thesis's unified
//! inverse dynamics and Luh's; composite inertias and columns of the inverse
//! dynamics for M), each is recorded and the one with the fewest operations
//! after folding is kept (ties: fewer multiplications).

use crate::algorithms::base_parameters::{OriginInertia, regrouped};
use crate::algorithms::jacobian::{Jacobian, Rates};
use crate::algorithms::kinematics::kinematics;
use crate::algorithms::mass_matrix::composite_mass_matrix;
use crate::algorithms::{Model, Quantity, Wrench, luh, unified};
use crate::count::OpCounts;
use crate::frames::FramedRobot;
use crate::scalar::Scalar;
use crate::spatial::Vec3;
use crate::symbolic::{Expr, Graph, Id, InputKind, record, section};

/// How the robot's constants enter the generated code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ParamMode {
    /// Every geometric and inertial constant is a literal; every zero folds away.
    Folded,
    /// Masses, centres of mass, inertia tensors, gravity and viscous friction
    /// are fields of a `Params` struct (entries that are exactly zero in the
    /// YAML stay folded; gravity is always a parameter); geometry is folded.
    Runtime,
    /// For counting the way chapter 9 does: rotations folded (alpha exactly 0
    /// or +-1 where it is), every nonzero translation and joint offset a
    /// parameter (the zero pattern of p* kept), every inertial parameter and
    /// gravity a parameter even where zero ("general symbolic inertial
    /// parameters"), nonzero friction a parameter.
    Structural,
    /// Table 7.2's Case C as the issue words it: general mode with the twists
    /// (every rotation) folded, nothing else known.
    AlphaFolded,
    /// No zero knowledge at all (Table 7.1's "uncustomized" algorithm): every
    /// geometric constant (cosine and sine of every rotation, every
    /// translation component), every inertial parameter, gravity and friction
    /// is a parameter, zero or not; the joint offsets are folded (the joint
    /// variable is theta or d itself, as in (7.1)). Use it with
    /// [`FramedRobot::general_structure`].
    General,
}

impl ParamMode {
    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ParamMode::Folded => "folded",
            ParamMode::Runtime => "runtime",
            ParamMode::Structural => "structural",
            ParamMode::General => "general",
            ParamMode::AlphaFolded => "alpha_folded",
        }
    }

    /// Whether a constant becomes a runtime parameter.
    pub fn is_param(self, q: Quantity, value: f64) -> bool {
        match self {
            ParamMode::Folded => false,
            ParamMode::Runtime => match q {
                Quantity::Gravity(_) => true,
                Quantity::Mass(_) | Quantity::Com(..) | Quantity::Inertia(..) | Quantity::Viscous(_) => value != 0.0,
                _ => false,
            },
            ParamMode::Structural => match q {
                Quantity::Gravity(_) | Quantity::Mass(_) | Quantity::Com(..) | Quantity::Inertia(..) => true,
                Quantity::Viscous(_) | Quantity::Translation(..) | Quantity::JointOffset(_) => value != 0.0,
                Quantity::RotationCos(..) | Quantity::RotationSin(..) => false,
            },
            // The joint variable is theta (or d) itself, as in (7.1)-(7.3).
            ParamMode::General => !matches!(q, Quantity::JointOffset(_)),
            ParamMode::AlphaFolded => !matches!(
                q,
                Quantity::JointOffset(_) | Quantity::RotationCos(..) | Quantity::RotationSin(..)
            ),
        }
    }
}

/// The generated functions of DESIGN.md's API.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Function {
    /// Tool pose.
    ForwardKinematics,
    /// 6 x n Jacobian.
    Jacobian,
    /// J qdot.
    TipVelocity,
    /// Jdot qdot.
    JdotQdot,
    /// Joint torques.
    InverseDynamics,
    /// M(q).
    MassMatrix,
    /// Everything of one state, sharing work.
    Unified,
    /// Joint torques without a tip wrench: not emitted, counted for comparison
    /// with published counts that have no external force.
    InverseDynamicsWithoutWrench,
}

impl Function {
    /// All functions, in emission order.
    pub const ALL: [Function; 7] = [
        Function::ForwardKinematics,
        Function::Jacobian,
        Function::TipVelocity,
        Function::JdotQdot,
        Function::InverseDynamics,
        Function::MassMatrix,
        Function::Unified,
    ];

    /// The generated function's name.
    pub fn name(self) -> &'static str {
        match self {
            Function::ForwardKinematics => "forward_kinematics",
            Function::Jacobian => "jacobian",
            Function::TipVelocity => "tip_velocity",
            Function::JdotQdot => "jdot_qdot",
            Function::InverseDynamics => "inverse_dynamics",
            Function::MassMatrix => "mass_matrix",
            Function::Unified => "unified",
            Function::InverseDynamicsWithoutWrench => "inverse_dynamics without wrench",
        }
    }

    /// The inputs it takes, in order.
    pub fn inputs(self) -> &'static [InputKind] {
        use InputKind::*;
        match self {
            Function::ForwardKinematics | Function::Jacobian | Function::MassMatrix => &[Q],
            Function::TipVelocity | Function::JdotQdot => &[Q, Qd],
            Function::InverseDynamics | Function::Unified => &[Q, Qd, Qdd, Wrench],
            Function::InverseDynamicsWithoutWrench => &[Q, Qd, Qdd],
        }
    }
}

/// One function's recorded graph.
pub struct Recorded {
    /// The function.
    pub function: Function,
    /// The graph (all variants' nodes are in their own graphs; this is the chosen one).
    pub graph: Graph,
    /// Labelled outputs, in the order of the function's result layout.
    pub outputs: Vec<(String, Id)>,
    /// Which algorithm was kept.
    pub algorithm: String,
    /// Operation counts of the pruned graph.
    pub counts: OpCounts,
    /// Counts of every variant that was tried, by name.
    pub variants: Vec<(String, OpCounts)>,
}

/// The robot's model with symbolic constants for `mode`.
pub fn symbolic_model(robot: &FramedRobot, mode: ParamMode) -> Model<Expr> {
    Model::cast_with(robot, mode == ParamMode::Runtime, |q, v| {
        if mode.is_param(q, v) {
            Expr::param(q)
        } else {
            Expr::constant(v)
        }
    })
}

struct Inputs {
    q: Vec<Expr>,
    qd: Vec<Expr>,
    qdd: Vec<Expr>,
    wrench: Wrench<Expr>,
}

fn inputs(n: usize) -> Inputs {
    let w = Expr::inputs(InputKind::Wrench, 6);
    Inputs {
        q: Expr::inputs(InputKind::Q, n),
        qd: Expr::inputs(InputKind::Qd, n),
        qdd: Expr::inputs(InputKind::Qdd, n),
        wrench: Wrench::from_array([w[0], w[1], w[2], w[3], w[4], w[5]]),
    }
}

fn vec_labels(prefix: &str, v: Vec3<Expr>, out: &mut Vec<(String, Id)>) {
    for (k, x) in ["x", "y", "z"].iter().zip(v.to_array()) {
        out.push((format!("{prefix}_{k}"), x.id()));
    }
}

fn push_pose(pose: &crate::algorithms::Pose<Expr>, out: &mut Vec<(String, Id)>) {
    for (r, row) in pose.rotation.rows().iter().enumerate() {
        for (c, x) in row.iter().enumerate() {
            out.push((format!("rotation_{r}{c}"), x.id()));
        }
    }
    vec_labels("position", pose.position, out);
}

fn push_six(prefix: &str, v: [Expr; 6], out: &mut Vec<(String, Id)>) {
    for (k, x) in v.iter().enumerate() {
        out.push((format!("{prefix}_{k}"), x.id()));
    }
}

fn push_jacobian(j: &Jacobian<Expr>, out: &mut Vec<(String, Id)>) {
    for (r, row) in j.rows().iter().enumerate() {
        for (c, x) in row.iter().enumerate() {
            out.push((format!("jacobian_{r}_{c}"), x.id()));
        }
    }
}

fn push_tau(model: &Model<Expr>, tau: &[Expr], out: &mut Vec<(String, Id)>) {
    for (link, x) in model.links.iter().zip(tau) {
        out.push((format!("tau_{}", link.name), x.id()));
    }
}

fn push_matrix(m: &[Vec<Expr>], out: &mut Vec<(String, Id)>) {
    for (r, row) in m.iter().enumerate() {
        for (c, x) in row.iter().enumerate() {
            out.push((format!("mass_{r}_{c}"), x.id()));
        }
    }
}

#[derive(Clone, Copy)]
enum Id_ {
    Unified,
    Luh(luh::Form),
    /// Luh's recursion on the regrouped parameters (folded mode only).
    LuhRegrouped(luh::Form),
}

#[derive(Clone, Copy)]
enum Mass {
    Composite,
    LuhColumns,
    Crba,
    /// The composite-rigid-body algorithm on the regrouped parameters (folded mode only).
    CrbaRegrouped,
}

/// M(q) as the columns of Luh's inverse dynamics at qdot = 0, qddot = e_j,
/// without gravity and friction.
fn mass_by_columns(model: &Model<Expr>, q: &[Expr]) -> Vec<Vec<Expr>> {
    let n = model.dof();
    let mut m = model.clone();
    m.gravity = Vec3::zero();
    for l in &mut m.links {
        l.viscous = Expr::zero();
    }
    let zero = vec![Expr::zero(); n];
    let cols: Vec<Vec<Expr>> = (0..n)
        .map(|j| {
            let mut e = zero.clone();
            e[j] = Expr::one();
            luh::inverse_dynamics(&m, q, &zero, &e, None)
        })
        .collect();
    (0..n).map(|r| (0..n).map(|c| cols[c][r]).collect()).collect()
}

fn mass(
    model: &Model<Expr>,
    q: &[Expr],
    which: Mass,
    kin: &crate::algorithms::kinematics::Kinematics<Expr>,
    jac: &Jacobian<Expr>,
    base: &[OriginInertia<f64>],
) -> Vec<Vec<Expr>> {
    match which {
        Mass::Composite => composite_mass_matrix(model, kin, jac),
        Mass::LuhColumns => mass_by_columns(model, q),
        Mass::Crba => crate::algorithms::mass_matrix::crba(model, q),
        Mass::CrbaRegrouped => crate::algorithms::mass_matrix::crba_about_origins(model, &as_literals(base), q),
    }
}

/// One way of computing a function.
#[derive(Clone)]
struct Variant {
    name: String,
    id: Id_,
    mass: Mass,
    /// Link frame whose coordinates the kinematic rates are computed in (None: the world).
    frame: Option<usize>,
}

/// `v` (in the coordinates of the frame whose orientation in the world is `r`) in world coordinates.
fn to_world(r: &crate::spatial::Mat3<Expr>, v: [Expr; 6]) -> [Expr; 6] {
    let a = r.mul_vec(Vec3::new(v[0], v[1], v[2]));
    let b = r.mul_vec(Vec3::new(v[3], v[4], v[5]));
    [a.x, a.y, a.z, b.x, b.y, b.z]
}

/// `base`: the robot's regrouped parameters where a variant uses them (folded mode), else empty.
/// The graph, its labelled outputs, and their counts.
fn record_variant(
    robot: &FramedRobot,
    mode: ParamMode,
    f: Function,
    v: &Variant,
    base: &[OriginInertia<f64>],
) -> (Graph, Vec<(String, Id)>, OpCounts) {
    let (id, m) = (v.id, v.mass);
    let (outputs, graph) = record(|| {
        let model = symbolic_model(robot, mode);
        let x = inputs(model.dof());
        let mut out = Vec::new();
        // The kinematics in the chosen frame, and its rotation into the world.
        let local = || match v.frame {
            Some(j) => {
                let (kin, r) = crate::algorithms::kinematics::kinematics_in_frame(&model, &x.q, j);
                (kin, Some(r))
            }
            None => (kinematics(&model, &x.q), None),
        };
        match f {
            Function::ForwardKinematics => match v.frame {
                None => push_pose(&kinematics(&model, &x.q).tool, &mut out),
                Some(j) => {
                    // world <- frame j (forward from the world), frame j <- tool (forward from frame j)
                    let head = kinematics(&model, &x.q).frames[j - 1];
                    let tail = crate::algorithms::kinematics::kinematics_in_frame(&model, &x.q, j)
                        .0
                        .tool;
                    section(|| format!("tool pose = pose of frame {j} * tool pose in frame {j}"));
                    let pose = crate::algorithms::Pose {
                        rotation: head.rotation.mul_mat(&tail.rotation),
                        position: head.position + head.rotation.mul_vec(tail.position),
                    };
                    push_pose(&pose, &mut out)
                }
            },
            Function::Jacobian => {
                let (kin, r) = local();
                let jac = Jacobian::from_kinematics(&model, &kin);
                let jac = match r {
                    None => jac,
                    Some(r) => {
                        let cols: Vec<[Expr; 6]> = (0..model.dof()).map(|c| to_world(&r, jac.column(c))).collect();
                        Jacobian {
                            beta: cols.iter().map(|c| Vec3::new(c[0], c[1], c[2])).collect(),
                            gamma: cols.iter().map(|c| Vec3::new(c[3], c[4], c[5])).collect(),
                        }
                    }
                };
                push_jacobian(&jac, &mut out)
            }
            Function::TipVelocity | Function::JdotQdot => {
                let (kin, r) = local();
                let rates = Rates::new(&Jacobian::from_kinematics(&model, &kin), &x.qd);
                let (name, value) = match f {
                    Function::TipVelocity => ("velocity", rates.tip_velocity()),
                    _ => ("jdot_qdot", rates.jdot_qdot()),
                };
                section(|| "into world coordinates".into());
                let value = match r {
                    Some(r) => to_world(&r, value),
                    None => value,
                };
                push_six(name, value, &mut out);
            }
            Function::InverseDynamics | Function::InverseDynamicsWithoutWrench => {
                let wrench = (f == Function::InverseDynamics).then_some(&x.wrench);
                let tau = match id {
                    Id_::Unified => unified::inverse_dynamics(&model, &x.q, &x.qd, &x.qdd, wrench),
                    Id_::Luh(form) => luh::inverse_dynamics_in_form(&model, &x.q, &x.qd, &x.qdd, wrench, form),
                    Id_::LuhRegrouped(form) => {
                        let p = as_literals(base);
                        luh::inverse_dynamics_about_origins(&model, &p, &x.q, &x.qd, &x.qdd, wrench, form)
                    }
                };
                push_tau(&model, &tau, &mut out);
            }
            Function::MassMatrix => {
                let kin = kinematics(&model, &x.q);
                let jac = Jacobian::from_kinematics(&model, &kin);
                push_matrix(&mass(&model, &x.q, m, &kin, &jac, base), &mut out);
            }
            Function::Unified => {
                let kin = kinematics(&model, &x.q);
                let jac = Jacobian::from_kinematics(&model, &kin);
                let rates = Rates::new(&jac, &x.qd);
                // J, J qdot and Jdot qdot may come from another link frame, rotated into the world.
                let (out_jac, out_vel, out_jdq) = match v.frame {
                    None => (jac.clone(), rates.tip_velocity(), rates.jdot_qdot()),
                    Some(j) => {
                        let (kin_j, r) = crate::algorithms::kinematics::kinematics_in_frame(&model, &x.q, j);
                        let jac_j = Jacobian::from_kinematics(&model, &kin_j);
                        let rates_j = Rates::new(&jac_j, &x.qd);
                        section(|| "into world coordinates".into());
                        let cols: Vec<[Expr; 6]> = (0..model.dof()).map(|c| to_world(&r, jac_j.column(c))).collect();
                        let world = Jacobian {
                            beta: cols.iter().map(|c| Vec3::new(c[0], c[1], c[2])).collect(),
                            gamma: cols.iter().map(|c| Vec3::new(c[3], c[4], c[5])).collect(),
                        };
                        (
                            world,
                            to_world(&r, rates_j.tip_velocity()),
                            to_world(&r, rates_j.jdot_qdot()),
                        )
                    }
                };
                let tau = match id {
                    Id_::Unified => unified::torques(&model, &kin, &jac, &rates, &x.qd, &x.qdd, Some(&x.wrench)),
                    Id_::Luh(form) => luh::inverse_dynamics_with_tool_rotation(
                        &model,
                        None,
                        &x.q,
                        &x.qd,
                        &x.qdd,
                        &x.wrench,
                        &kin.tool.rotation,
                        form,
                    ),
                    Id_::LuhRegrouped(form) => luh::inverse_dynamics_with_tool_rotation(
                        &model,
                        Some(&as_literals(base)),
                        &x.q,
                        &x.qd,
                        &x.qdd,
                        &x.wrench,
                        &kin.tool.rotation,
                        form,
                    ),
                };
                let mm = mass(&model, &x.q, m, &kin, &jac, base);
                push_pose(&kin.tool, &mut out);
                push_jacobian(&out_jac, &mut out);
                push_six("velocity", out_vel, &mut out);
                push_six("jdot_qdot", out_jdq, &mut out);
                push_tau(&model, &tau, &mut out);
                push_matrix(&mm, &mut out);
            }
        }
        out
    });
    factor_if_cheaper(graph, outputs)
}

/// The graph with its sums factored ([`crate::symbolic::factor`]) if that makes
/// the whole graph cheaper, else as recorded; with the counts of the one kept.
fn factor_if_cheaper(graph: Graph, outputs: Vec<(String, Id)>) -> (Graph, Vec<(String, Id)>, OpCounts) {
    let ids: Vec<Id> = outputs.iter().map(|o| o.1).collect();
    let (factored, new_ids) = crate::symbolic::factor::factored(&graph, &ids);
    let (recorded, counts) = (OpCounts::of(&graph, &ids), OpCounts::of(&factored, &new_ids));
    if counts.cost_key() < recorded.cost_key() {
        let outputs = outputs
            .into_iter()
            .zip(new_ids)
            .map(|((label, _), id)| (label, id))
            .collect();
        (factored, outputs, counts)
    } else {
        (graph, outputs, recorded)
    }
}

/// Numeric inertial parameters as literals.
fn as_literals(base: &[OriginInertia<f64>]) -> Vec<OriginInertia<Expr>> {
    base.iter().map(|p| p.map(Expr::constant)).collect()
}

/// The counts of Luh's inverse dynamics without a tip wrench in `robot`'s frames
/// (the computation chapter 9 counts per frame assignment).
/// The fewest over the forms of [`luh::Form`].
pub fn luh_without_wrench(robot: &FramedRobot, mode: ParamMode) -> OpCounts {
    luh::Form::ALL
        .iter()
        .map(|&form| luh_without_wrench_in_form(robot, mode, form))
        .min_by_key(|c| c.cost_key())
        .expect("a form")
}

/// Luh's inverse dynamics without a tip wrench, in one form.
pub fn luh_without_wrench_in_form(robot: &FramedRobot, mode: ParamMode, form: luh::Form) -> OpCounts {
    let (ids, graph) = record(|| {
        let model = symbolic_model(robot, mode);
        let x = inputs(model.dof());
        luh::inverse_dynamics_in_form(&model, &x.q, &x.qd, &x.qdd, None, form)
            .iter()
            .map(|t| t.id())
            .collect::<Vec<_>>()
    });
    OpCounts::of(&graph, &ids)
}

/// The robot's regrouped inertial parameters where `mode` may use them:
/// folded mode knows every inertial number and gravity, so the recursions may
/// also run on them (same torques and M, more zeros). `None` in the other
/// modes, or where the regrouping declines (its closing check fails).
pub fn regrouped_parameters(robot: &FramedRobot, mode: ParamMode) -> Option<Vec<OriginInertia<f64>>> {
    match mode {
        ParamMode::Folded => regrouped(&Model::numeric(robot)),
        _ => None,
    }
}

/// Records `f` for `robot` in `mode`, keeping the cheapest correct variant.
pub fn record_function(robot: &FramedRobot, mode: ParamMode, f: Function) -> Recorded {
    let dynamics = matches!(
        f,
        Function::InverseDynamics | Function::InverseDynamicsWithoutWrench | Function::MassMatrix | Function::Unified
    );
    let base = if dynamics {
        regrouped_parameters(robot, mode)
    } else {
        None
    };
    record_function_on(robot, mode, f, base.as_deref())
}

/// As [`record_function`], with the robot's [`regrouped_parameters`] already
/// computed (once for all the functions of a module); with `base`, the
/// inverse dynamics and M are also recorded on them.
pub fn record_function_on(
    robot: &FramedRobot,
    mode: ParamMode,
    f: Function,
    base: Option<&[OriginInertia<f64>]>,
) -> Recorded {
    const ID: [(&str, Id_); 5] = [
        (
            "the thesis's unified algorithm in base coordinates (7.40)-(7.61)",
            Id_::Unified,
        ),
        (
            "Luh's recursion in link coordinates (acceleration operator, gyroscopic products)",
            Id_::Luh(luh::Form::ALL[0]),
        ),
        (
            "Luh's recursion in link coordinates (textbook form)",
            Id_::Luh(luh::Form::ALL[1]),
        ),
        (
            "Luh's recursion in link coordinates (acceleration operator)",
            Id_::Luh(luh::Form::ALL[2]),
        ),
        (
            "Luh's recursion in link coordinates (gyroscopic products)",
            Id_::Luh(luh::Form::ALL[3]),
        ),
    ];
    const ON_BASE: &str = "in link coordinates on regrouped (base) inertial parameters";
    let regrouped_ids: Vec<(String, Id_)> = ID
        .iter()
        .filter_map(|(name, id)| match id {
            Id_::Luh(form) if base.is_some() => {
                Some((name.replace("in link coordinates", ON_BASE), Id_::LuhRegrouped(*form)))
            }
            _ => None,
        })
        .collect();
    let id: Vec<(&str, Id_)> = ID
        .iter()
        .copied()
        .chain(regrouped_ids.iter().map(|(name, id)| (name.as_str(), *id)))
        .collect();
    const MASS: [(&str, Mass); 4] = [
        ("composite rigid bodies at the tool point", Mass::Composite),
        ("columns of Luh's recursion", Mass::LuhColumns),
        ("the composite-rigid-body algorithm in link coordinates", Mass::Crba),
        (
            "the composite-rigid-body algorithm in link coordinates on regrouped (base) inertial parameters",
            Mass::CrbaRegrouped,
        ),
    ];
    let mass_variants = if base.is_some() { 4 } else { 3 };
    let base = base.unwrap_or_default();
    let plain = |name: String, id, mass| Variant {
        name,
        id,
        mass,
        frame: None,
    };
    let variants: Vec<Variant> = match f {
        Function::InverseDynamics | Function::InverseDynamicsWithoutWrench => id
            .iter()
            .map(|(s, id)| plain(s.to_string(), *id, Mass::Composite))
            .collect(),
        Function::MassMatrix => MASS[..mass_variants]
            .iter()
            .map(|(s, m)| plain(s.to_string(), Id_::Unified, *m))
            .collect(),
        Function::Unified => id
            .iter()
            .flat_map(|(si, id)| {
                MASS[..mass_variants]
                    .iter()
                    .map(move |(sm, m)| plain(format!("inverse dynamics by {si}; M by {sm}"), *id, *m))
            })
            .collect(),
        Function::Jacobian | Function::TipVelocity | Function::JdotQdot => {
            let what = match f {
                Function::Jacobian => "(7.14)-(7.16)",
                Function::TipVelocity => "(7.14)-(7.20)",
                _ => "(7.14)-(7.24)",
            };
            std::iter::once(plain(
                format!("{what} in world coordinates"),
                Id_::Unified,
                Mass::Composite,
            ))
            .chain((0..=robot.dof()).map(|j| Variant {
                name: format!("{what} in the coordinates of link frame {j}, then rotated into the world"),
                id: Id_::Unified,
                mass: Mass::Composite,
                frame: Some(j),
            }))
            .collect()
        }
        Function::ForwardKinematics => {
            std::iter::once(plain("(7.11)-(7.13)".to_string(), Id_::Unified, Mass::Composite))
                .chain((1..robot.dof()).map(|j| Variant {
                    name: format!("(7.11)-(7.13) in two halves: base to link frame {j}, link frame {j} to the tool"),
                    id: Id_::Unified,
                    mass: Mass::Composite,
                    frame: Some(j),
                }))
                .collect()
        }
    };
    let mut best: Option<Recorded> = None;
    let mut tried = Vec::new();
    for v in &variants {
        let name = v.name.clone();
        let (graph, outputs, counts) = record_variant(robot, mode, f, v, base);
        tried.push((name.clone(), counts));
        if best.as_ref().is_none_or(|b| counts.cost_key() < b.counts.cost_key()) {
            best = Some(Recorded {
                function: f,
                graph,
                outputs,
                algorithm: name,
                counts,
                variants: Vec::new(),
            });
        }
    }
    let mut best = best.expect("at least one variant");
    // For the unified function, the kinematic rates of the best combination
    // are also tried in every link frame (a second stage, not every combination).
    if f == Function::Unified
        && let Some(v) = variants.iter().find(|v| v.name == best.algorithm).cloned()
    {
        for j in 0..=robot.dof() {
            let w = Variant {
                name: format!(
                    "{}; J, J qdot and Jdot qdot in link frame {j}, rotated into the world",
                    v.name
                ),
                frame: Some(j),
                ..v.clone()
            };
            let (graph, outputs, counts) = record_variant(robot, mode, f, &w, base);
            tried.push((w.name.clone(), counts));
            if counts.cost_key() < best.counts.cost_key() {
                best = Recorded {
                    function: f,
                    graph,
                    outputs,
                    algorithm: w.name,
                    counts,
                    variants: Vec::new(),
                };
            }
        }
    }
    best.variants = tried;
    best
}
