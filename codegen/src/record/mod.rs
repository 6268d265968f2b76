//! Recording: the recursions run with the symbolic scalar, once per variant of
//! each generated function, in the chosen parameter mode; the factoring pass;
//! the cheapest variant kept.
//!
//! Where two correct algorithms exist for a function (the thesis's unified
//! inverse dynamics and Luh's; composite inertias and columns of the inverse
//! dynamics for M), each is recorded and the one with the fewest operations
//! after folding is kept (ties: fewer multiplications, then the first tried).

mod blocks;
mod cycle;
mod functions;
mod leaves;
mod outputs;
mod pair;
mod variants;

use crate::control::Task;
use crate::count::OpCounts;
use crate::frames::FramedRobot;
use crate::passes::factor::factored_live;
use crate::recursions::base_parameters::{OriginInertia, Regrouping, regrouped, regrouping};
use crate::recursions::{Inertials, Model, Quantity, luh};
use crate::symbolic::{Expr, Graph};

#[cfg(test)]
pub(crate) use cycle::block_solve_counts;
pub(crate) use cycle::{CycleCounts, cycle_counts};
pub(crate) use leaves::{Arg, Input, Leaf, Leaves};
pub(crate) use outputs::{Blocks, Dim, Outputs, Value};
pub(crate) use pair::{Arm, GainField, PairCounts, PairRecording, gain_fields, pair_counts, record_pair};
pub(crate) use variants::{IdAlgorithm, MassAlgorithm, Rate, Variant};

/// How the robot's constants enter the generated code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ParamMode {
    /// Every geometric and inertial constant is a literal; every zero folds away.
    Folded,
    /// Masses, centres of mass, inertia tensors, gravity and viscous friction
    /// are fields of a `Params` struct (entries that are exactly zero in the
    /// YAML stay folded; gravity is always a parameter); geometry is folded.
    Runtime,
    /// No zero knowledge at all (the thesis's "uncustomized" algorithm of
    /// Table 7.1): every geometric constant (cosine and sine of every twist,
    /// every length of the file's D-H rows), every inertial parameter, gravity
    /// and friction is a field of `Params`, zero or not; only the structure of
    /// the file's D-H convention and the joint types are known. The code runs
    /// in the file's own frames.
    General,
}

impl ParamMode {
    /// The name used on the command line and in the macro.
    pub fn name(self) -> &'static str {
        Mode::from(self).name()
    }
}

/// The parameter modes recording knows: the public ones, and two that exist
/// only to count the way the thesis's tables do.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(not(feature = "cli"), allow(dead_code))] // Structural, AlphaFolded: the tables of the command line
pub(crate) enum Mode {
    /// [`ParamMode::Folded`].
    Folded,
    /// [`ParamMode::Runtime`].
    Runtime,
    /// [`ParamMode::General`]; use it with [`FramedRobot::general_structure`].
    General,
    /// For counting the way chapter 9 does (the tables of the command line): rotations folded (alpha exactly 0
    /// or +-1 where it is), every nonzero translation and joint offset a
    /// parameter (the zero pattern of p* kept), every inertial parameter and
    /// gravity a parameter even where zero ("general symbolic inertial
    /// parameters"), nonzero friction a parameter.
    Structural,
    /// Table 7.2's Case C with only the twists known: general mode with every
    /// rotation folded, nothing else known.
    AlphaFolded,
}

impl From<ParamMode> for Mode {
    fn from(p: ParamMode) -> Mode {
        match p {
            ParamMode::Folded => Mode::Folded,
            ParamMode::Runtime => Mode::Runtime,
            ParamMode::General => Mode::General,
        }
    }
}

impl Mode {
    /// The name used on the command line and in docs.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Mode::Folded => "folded",
            Mode::Runtime => "runtime",
            Mode::Structural => "structural",
            Mode::General => "general",
            Mode::AlphaFolded => "alpha_folded",
        }
    }

    /// Whether a constant becomes a runtime parameter.
    pub(crate) fn is_param(self, q: Quantity, value: f64) -> bool {
        match self {
            Mode::Folded => false,
            Mode::Runtime => match q {
                Quantity::Gravity(_) => true,
                Quantity::Mass(_) | Quantity::Com(..) | Quantity::Inertia(..) | Quantity::Viscous(_) => value != 0.0,
                _ => false,
            },
            Mode::Structural => match q {
                Quantity::Gravity(_) | Quantity::Mass(_) | Quantity::Com(..) | Quantity::Inertia(..) => true,
                Quantity::Viscous(_) | Quantity::Translation(..) | Quantity::JointOffset(_) => value != 0.0,
                Quantity::RotationCos(..) | Quantity::RotationSin(..) => false,
            },
            // The joint variable is theta (or d) itself, as in (7.1)-(7.3).
            Mode::General => !matches!(q, Quantity::JointOffset(_)),
            Mode::AlphaFolded => !matches!(
                q,
                Quantity::JointOffset(_) | Quantity::RotationCos(..) | Quantity::RotationSin(..)
            ),
        }
    }

    /// Which numbers the model's inertial constants come from: a runtime
    /// `Params` means what the YAML means, whatever the frames.
    pub(crate) fn inertials(self) -> Inertials {
        match self {
            Mode::Runtime => Inertials::AsInFile,
            _ => Inertials::InFrames,
        }
    }
}

/// The generated functions of the API (DESIGN.md, "Generated API").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) enum Function {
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
    /// Joint torques without a tip wrench (recorded after the frames are
    /// chosen, so the frame choice and its tables are those of the seven
    /// functions of [`Function::ALL`]).
    InverseDynamicsWithoutWrench,
    /// M(q).
    MassMatrix,
    /// Everything of one state, sharing work.
    Unified,
    /// Resolved acceleration control: one cycle, torques from the state and
    /// the desired motion (recorded for robots with a task, after the frames
    /// are chosen).
    Rac,
    /// The identification regressor on the base parameters (recorded after
    /// the frames are chosen, folded and runtime modes).
    Regressor,
    /// The base parameters' values (with [`Function::Regressor`]).
    BaseParameterValues,
}

impl Function {
    /// All functions, in emission order.
    pub(crate) const ALL: [Function; 7] = [
        Function::ForwardKinematics,
        Function::Jacobian,
        Function::TipVelocity,
        Function::JdotQdot,
        Function::InverseDynamics,
        Function::MassMatrix,
        Function::Unified,
    ];

    /// The generated function's name.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Function::ForwardKinematics => "forward_kinematics",
            Function::Jacobian => "jacobian",
            Function::TipVelocity => "tip_velocity",
            Function::JdotQdot => "jdot_qdot",
            Function::InverseDynamics => "inverse_dynamics",
            Function::InverseDynamicsWithoutWrench => "inverse_dynamics_without_wrench",
            Function::MassMatrix => "mass_matrix",
            Function::Unified => "unified",
            Function::Rac => "rac",
            Function::Regressor => "regressor",
            Function::BaseParameterValues => "base_parameter_values",
        }
    }

    /// The arguments it takes, in order.
    pub(crate) fn args(self) -> &'static [Arg] {
        use Arg::*;
        match self {
            Function::ForwardKinematics | Function::Jacobian | Function::MassMatrix => &[Q],
            Function::TipVelocity | Function::JdotQdot => &[Q, Qd],
            Function::InverseDynamics | Function::Unified => &[Q, Qd, Qdd, Wrench],
            Function::Rac => &[Q, Qd, Wrench, Target, Gains, Damping],
            Function::Regressor | Function::InverseDynamicsWithoutWrench => &[Q, Qd, Qdd],
            Function::BaseParameterValues => &[],
        }
    }

    /// Whether its algorithms may use the regrouped inertial parameters.
    fn is_dynamics(self) -> bool {
        matches!(
            self,
            Function::InverseDynamics
                | Function::InverseDynamicsWithoutWrench
                | Function::MassMatrix
                | Function::Unified
                | Function::Rac
        )
    }
}

/// What is recorded: a generated function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Target {
    /// A generated function.
    Function(Function),
}

impl Target {
    /// The inverse dynamics without a tip wrench, counted beside published
    /// counts that have no external force.
    pub(crate) const INVERSE_DYNAMICS_WITHOUT_WRENCH: Target = Target::Function(Function::InverseDynamicsWithoutWrench);

    fn is_dynamics(self) -> bool {
        match self {
            Target::Function(f) => f.is_dynamics(),
        }
    }
}

/// One recorded graph with its typed outputs.
pub(crate) struct Recording {
    /// The graph (pruned, counted and emitted from the outputs).
    pub(crate) graph: Graph,
    /// What its leaves stand for.
    pub(crate) leaves: Leaves,
    /// The outputs.
    pub(crate) outputs: Outputs,
    /// Operation counts of the pruned graph.
    pub(crate) counts: OpCounts,
}

/// A function's recording: the variant kept.
pub(crate) struct Recorded {
    /// The function.
    pub(crate) function: Function,
    /// The variant kept.
    pub(crate) variant: Variant,
    /// Its recording.
    pub(crate) recording: Recording,
}

impl Recorded {
    /// Operation counts of the kept variant.
    pub(crate) fn counts(&self) -> OpCounts {
        self.recording.counts
    }
}

/// The robot's model with symbolic constants for `mode`: literals, or leaves
/// recorded in `leaves`.
pub(crate) fn symbolic_model(robot: &FramedRobot, mode: Mode, leaves: &mut Leaves) -> Model<Expr> {
    use crate::scalar::Scalar;
    Model::cast(robot, mode.inertials(), |q, v| {
        if mode.is_param(q, v) {
            leaves.expr(Leaf::Param(q))
        } else {
            Expr::constant(v)
        }
    })
}

/// The robot's regrouped inertial parameters where `mode` may use them:
/// folded mode knows every inertial number and gravity, so the recursions may
/// also run on them (same torques and M, more zeros). `None` in the other
/// modes, or where the regrouping declines (its closing check fails).
pub(crate) fn regrouped_parameters(robot: &FramedRobot, mode: Mode) -> Option<Vec<OriginInertia<f64>>> {
    match mode {
        Mode::Folded => regrouped(&Model::numeric(robot)),
        _ => None,
    }
}

/// The regrouping behind the identification regressor of `robot` in `mode`:
/// folded and runtime modes fold the geometry, so the kept columns (which
/// depend on the kinematics and the gravity's direction only) are known;
/// `None` in general mode, or where the regrouping declines.
pub(crate) fn regressor_regrouping(robot: &FramedRobot, mode: Mode) -> Option<Regrouping> {
    match mode {
        Mode::Folded | Mode::Runtime => regrouping(&Model::numeric(robot)),
        _ => None,
    }
}

/// The identification regressor on the base parameters of `regrouping` (its
/// cheapest form of Luh's recursion) and the base parameters' values.
pub(crate) fn record_regressor(robot: &FramedRobot, mode: Mode, regrouping: &Regrouping) -> [Recorded; 2] {
    let candidates = variants(robot, Target::Function(Function::Regressor), false);
    let mut best: Option<(Variant, Recording)> = None;
    keep_cheapest(&candidates, &mut best, |finish| {
        functions::regressor_branches(robot, mode, &regrouping.base, &candidates, finish)
    });
    let (variant, recording) = best.expect("at least one variant");
    let values_variant = variants(robot, Target::Function(Function::BaseParameterValues), false);
    let mut values: Option<(Variant, Recording)> = None;
    keep_cheapest(&values_variant, &mut values, |finish| {
        functions::base_values_branch(robot, mode, &regrouping.base, finish)
    });
    let (values_variant, values) = values.expect("one variant");
    [
        Recorded {
            function: Function::Regressor,
            variant,
            recording,
        },
        Recorded {
            function: Function::BaseParameterValues,
            variant: values_variant,
            recording: values,
        },
    ]
}

/// The graph with its sums factored ([`crate::passes::factor`]) if that makes
/// the whole graph cheaper, else as recorded; with the counts of the one kept.
/// `keep` sees the kept counts first and says whether the recording is wanted
/// (the recorded graph is copied only then).
fn factor_if_cheaper(
    graph: &Graph,
    leaves: &Leaves,
    outputs: Outputs,
    keep: impl FnOnce(OpCounts) -> bool,
) -> Option<Recording> {
    let ids = outputs.ids();
    let live = graph.live(&ids);
    let recorded = OpCounts::of_mask(graph, &live);
    let (factored, new_ids) = factored_live(graph, &ids, &live, &|leaf| leaves.is_param(leaf));
    let counts = OpCounts::of(&factored, &new_ids);
    if counts.cost_key() < recorded.cost_key() {
        keep(counts).then(|| {
            let mut next = new_ids.into_iter();
            Recording {
                graph: factored,
                leaves: leaves.clone(),
                outputs: outputs.map_ids(|_| next.next().expect("one new id per output")),
                counts,
            }
        })
    } else {
        keep(recorded).then(|| Recording {
            graph: graph.clone(),
            leaves: leaves.clone(),
            outputs,
            counts: recorded,
        })
    }
}

/// What records several variants in one session, handing each variant's
/// graph, leaves and outputs (with its index) to the callback.
type Branches<'a> = dyn FnMut(usize, &Graph, &Leaves, Outputs) + 'a;

/// Records each of `variants` with `record` (which shares their common
/// prefixes, [`functions::branches`]), each factored if that is cheaper, and
/// keeps in `best` the cheapest (ties: the first), unless `best` is already cheaper.
fn keep_cheapest(variants: &[Variant], best: &mut Option<(Variant, Recording)>, record: impl FnOnce(&mut Branches)) {
    record(&mut |k, graph, leaves, outputs| {
        let better = |counts: OpCounts| {
            best.as_ref()
                .is_none_or(|(_, b)| counts.cost_key() < b.counts.cost_key())
        };
        if let Some(recording) = factor_if_cheaper(graph, leaves, outputs, better) {
            *best = Some((variants[k], recording));
        }
    });
}

/// The counts of Luh's inverse dynamics without a tip wrench in `robot`'s frames
/// (the computation chapter 9 counts per frame assignment), in one form.
pub(crate) fn luh_without_wrench_in_form(robot: &FramedRobot, mode: Mode, form: luh::Form) -> OpCounts {
    let mut leaves = Leaves::default();
    let (ids, graph) = crate::symbolic::record(|| functions::luh_without_wrench(robot, mode, form, &mut leaves));
    OpCounts::of(&graph, &ids)
}

/// As [`luh_without_wrench_in_form`], the fewest over the forms of [`luh::Form`].
#[cfg_attr(not(feature = "cli"), allow(dead_code))] // the tables of the command line
pub(crate) fn luh_without_wrench(robot: &FramedRobot, mode: Mode) -> OpCounts {
    luh::Form::ALL
        .iter()
        .map(|&form| luh_without_wrench_in_form(robot, mode, form))
        .min_by_key(|c| c.cost_key())
        .expect("a form")
}

/// Link frames a function tries where its variants can run in any one (the
/// tool pose's halves, the frame of J, J qdot and Jdot qdot, the unified
/// function's rates): every one while there are at most this many, else this
/// many spread evenly along the chain, its ends included. Each variant's
/// recording grows with the links, so trying every frame would make a
/// function's recording grow as their square; every arm of up to 8 joints
/// tries every frame.
pub(crate) const MAX_FRAME_VARIANTS: usize = 9;

/// The integers `lo..=hi`, or [`MAX_FRAME_VARIANTS`] of them spread evenly
/// (`lo` and `hi` included) when there are more.
pub(crate) fn frames_tried(lo: usize, hi: usize) -> Vec<usize> {
    if hi < lo {
        return Vec::new();
    }
    let span = hi - lo;
    if span < MAX_FRAME_VARIANTS {
        return (lo..=hi).collect();
    }
    let steps = MAX_FRAME_VARIANTS - 1;
    (0..=steps).map(|k| lo + k * span / steps).collect()
}

/// The variants of `target` tried first, in order.
fn variants(robot: &FramedRobot, target: Target, regrouped: bool) -> Vec<Variant> {
    let n = robot.dof();
    let rates = |rate| {
        std::iter::once(None)
            .chain(frames_tried(0, n).into_iter().map(Some))
            .map(|frame| Variant::Rates { rate, frame })
            .collect()
    };
    match target {
        Target::Function(Function::ForwardKinematics) => std::iter::once(None)
            .chain(frames_tried(1, n.saturating_sub(1)).into_iter().map(Some))
            .map(|halves_at| Variant::Pose { halves_at })
            .collect(),
        Target::Function(Function::Jacobian) => rates(Rate::Jacobian),
        Target::Function(Function::TipVelocity) => rates(Rate::TipVelocity),
        Target::Function(Function::JdotQdot) => rates(Rate::JdotQdot),
        Target::Function(Function::InverseDynamics | Function::InverseDynamicsWithoutWrench) => {
            variants::id_algorithms(regrouped)
                .into_iter()
                .map(Variant::InverseDynamics)
                .collect()
        }
        Target::Function(Function::MassMatrix) => variants::mass_algorithms(regrouped)
            .into_iter()
            .map(Variant::MassMatrix)
            .collect(),
        Target::Function(Function::Unified) => variants::id_algorithms(regrouped)
            .into_iter()
            .flat_map(|id| {
                variants::mass_algorithms(regrouped)
                    .into_iter()
                    .map(move |mass| Variant::Unified {
                        id,
                        mass,
                        rates_frame: None,
                    })
            })
            .collect(),
        Target::Function(Function::Rac) => variants::id_algorithms(regrouped)
            .into_iter()
            .map(|id| Variant::Rac { id })
            .collect(),
        Target::Function(Function::Regressor) => luh::Form::ALL.iter().map(|&f| Variant::Regressor(f)).collect(),
        Target::Function(Function::BaseParameterValues) => vec![Variant::BaseParameterValues],
    }
}

/// Records `target` for `robot` in `mode`, keeping the cheapest variant; with
/// `base` (the robot's [`regrouped_parameters`], computed once for a module),
/// the inverse dynamics and M are also recorded on them.
pub(crate) fn record_target(
    robot: &FramedRobot,
    mode: Mode,
    target: Target,
    base: Option<&[OriginInertia<f64>]>,
) -> (Variant, Recording) {
    let base = if target.is_dynamics() { base } else { None };
    let candidates = variants(robot, target, base.is_some());
    let base = base.unwrap_or_default();
    let mut best: Option<(Variant, Recording)> = None;
    keep_cheapest(&candidates, &mut best, |finish| {
        functions::branches(robot, mode, target, &candidates, base, finish)
    });
    // For the unified function, the kinematic rates of the best combination
    // are also tried in every link frame (a second stage, not every combination).
    if let Some((Variant::Unified { id, mass, .. }, _)) = &best {
        let (id, mass) = (*id, *mass);
        let in_frames: Vec<Variant> = frames_tried(0, robot.dof())
            .into_iter()
            .map(|j| Variant::Unified {
                id,
                mass,
                rates_frame: Some(j),
            })
            .collect();
        keep_cheapest(&in_frames, &mut best, |finish| {
            functions::branches(robot, mode, target, &in_frames, base, finish)
        });
    }
    best.expect("at least one variant")
}

/// Records function `f`, keeping its cheapest variant.
pub(crate) fn record_function(
    robot: &FramedRobot,
    mode: Mode,
    f: Function,
    base: Option<&[OriginInertia<f64>]>,
) -> Recorded {
    let (variant, recording) = record_target(robot, mode, Target::Function(f), base);
    Recorded {
        function: f,
        variant,
        recording,
    }
}

/// The control cycle for `task`, keeping its cheapest variant (`base` as for
/// [`record_target`]).
pub(crate) fn record_rac(
    robot: &FramedRobot,
    mode: Mode,
    task: &Task,
    base: Option<&[OriginInertia<f64>]>,
) -> Recorded {
    let target = Target::Function(Function::Rac);
    let candidates = variants(robot, target, base.is_some());
    let base = base.unwrap_or_default();
    let mut best: Option<(Variant, Recording)> = None;
    keep_cheapest(&candidates, &mut best, |finish| {
        functions::rac_branches(robot, mode, task, &candidates, base, finish)
    });
    let (variant, recording) = best.expect("at least one variant");
    Recorded {
        function: Function::Rac,
        variant,
        recording,
    }
}

/// Every function of the API, recorded (the regrouped parameters found once).
pub(crate) fn record_all(robot: &FramedRobot, mode: Mode) -> Vec<Recorded> {
    let base = regrouped_parameters(robot, mode);
    Function::ALL
        .iter()
        .map(|&f| record_function(robot, mode, f, base.as_deref()))
        .collect()
}
