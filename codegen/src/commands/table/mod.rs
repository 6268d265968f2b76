//! `symdyn table`: the operation-count tables of chapters 7 and 9 for the
//! robots given, beside the thesis's published numbers and the best-known
//! counts. Every number comes from a recorded graph (the count test parses the
//! emitted Rust of every mode used and checks it); `--json` gives the same
//! numbers, and the Markdown is a function of the JSON alone.
//!
//! The published numbers are in [`published`], the recordings in
//! [`computations`], the rows in [`rows`], the Markdown in [`markdown`].

mod computations;
mod markdown;
mod published;
mod rows;
#[cfg(test)]
mod tests;

use serde::{Deserialize, Serialize};

use computations::{general_chain, record_computations};
use published::{Linear, general_anchors};
use rows::{cycle_parts, functions, rac_table, table_7_1, table_7_1_fit, table_7_2, table_9, table_9_1};

pub(crate) use markdown::markdown;

use crate::choose;
use crate::control::Task;
use crate::count::OpCounts;
use crate::frames::FramedRobot;
use crate::frames::enumerate::FrameChoice;
use crate::model::Robot;
use crate::record::{Mode, luh_without_wrench, luh_without_wrench_in_form, pair_counts, record_pair, record_rac};
use crate::recursions::luh;

/// A published count.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) struct Anchor {
    /// Who counted, and what.
    pub source: String,
    /// Multiplications.
    pub mul: usize,
    /// Additions and subtractions.
    pub add: usize,
}

/// A generated function's counts in both modes.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) struct FunctionRow {
    /// The function (or the extra computation counted).
    pub function: String,
    /// Folded mode.
    pub folded: OpCounts,
    /// Folded mode with fused multiply-add (`Builder::fma`): the products
    /// fused into a sum, each one of `folded`'s mul and one of its add.
    pub fused: usize,
    /// Runtime mode.
    pub runtime: OpCounts,
    /// The algorithm kept (folded).
    pub algorithm: String,
    /// Published counts for the same work.
    pub anchors: Vec<Anchor>,
}

/// A row of the Table 7.1 analogue: one computation, split into the work new
/// to it and the work an earlier row already did.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) struct ComputationRow {
    /// The computation.
    pub computation: String,
    /// Operations not done by an earlier row.
    pub new: OpCounts,
    /// Operations an earlier row already did.
    pub duplicated: OpCounts,
    /// The thesis's formulas: `[mul new, mul duplicated, add new, add duplicated]`.
    pub thesis: [Linear; 4],
}

/// A linear fit `a n + b` of a count over chain lengths.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Fit {
    /// Slope.
    pub a: f64,
    /// Intercept.
    pub b: f64,
    /// Largest distance of a point from the line.
    pub residual: f64,
}

/// A Table 7.1 row fitted over all-revolute chains.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct FittedRow {
    /// The computation.
    pub computation: String,
    /// `(n, new, duplicated)` per chain length.
    pub points: Vec<(usize, OpCounts, OpCounts)>,
    /// Fits of `[mul new, mul duplicated, add new, add duplicated]`.
    pub fits: Vec<Fit>,
    /// The thesis's formulas, same order.
    pub thesis: [Linear; 4],
}

/// Table 7.2 analogue for one robot: totals of DK, J, J qdot, Jdot qdot and ID,
/// with the unified ID and with Luh's.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) struct CaseRow {
    /// Case A, B, C, runtime or folded.
    pub case: String,
    /// What the case is.
    pub what: String,
    /// Total with the unified ID.
    pub unified: OpCounts,
    /// Total with Luh's ID.
    pub luh: OpCounts,
    /// The thesis's `(mul, add)` with the unified ID and with Luh's, if it has the case.
    pub thesis: Option<[usize; 4]>,
}

/// One thesis type of Table 9.2 or 9.3 and the matching assignment of ours.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) struct TypeRow {
    /// The thesis's type (I, II, ...).
    pub thesis_type: String,
    /// Its 1p2* .. 4p5* pattern.
    pub pattern: String,
    /// The thesis's N, Add, Mul.
    pub thesis: [usize; 3],
    /// Our assignment with that pattern.
    pub ours: Option<String>,
    /// Our N.
    pub zeros: Option<usize>,
    /// Luh's ID in those frames, structural mode, textbook form.
    pub textbook: Option<OpCounts>,
    /// The same, fewest over the forms.
    pub refined: Option<OpCounts>,
}

/// The Table 9.2 / 9.3 analogue.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) struct TypeTable {
    /// Which thesis table.
    pub table: String,
    /// What it is computed on.
    pub model: String,
    /// Rows.
    pub rows: Vec<TypeRow>,
    /// The assignment the thesis's criterion picks, and the optimal one (folded).
    pub chosen: [String; 2],
}

/// One part of a control cycle's operations, in both modes.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) struct CyclePart {
    /// The part.
    pub part: String,
    /// Folded mode.
    pub folded: OpCounts,
    /// Runtime mode.
    pub runtime: OpCounts,
}

/// The control cycle `rac` of one robot, by part (`RAC_COUNTS`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) struct CycleTable {
    /// The controlled components.
    pub task: Vec<String>,
    /// The inverse dynamics kept (folded).
    pub algorithm: String,
    /// kinematics, error, solve, damped solve, dynamics, total.
    pub parts: Vec<CyclePart>,
}

/// One robot's tables.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct RobotTables {
    /// The robot's name.
    pub robot: String,
    /// The file it was read from.
    pub file: String,
    /// Degrees of freedom.
    pub dof: usize,
    /// The link frames the generated code uses (optimal, folded).
    pub frames: String,
    /// The generated functions.
    pub functions: Vec<FunctionRow>,
    /// Table 7.1 analogue, general mode, this robot's joint structure.
    pub table_7_1: Vec<ComputationRow>,
    /// Table 7.2 analogue.
    pub table_7_2: Vec<CaseRow>,
    /// Table 9.2 / 9.3 analogue, for the PUMA and Stanford arms.
    pub table_9: Option<TypeTable>,
    /// The control cycle, for a robot with a task.
    pub rac: Option<CycleTable>,
}

/// A Table 9.1 row: Luh's ID for an n-link all-revolute arm with general
/// (symbolic) twists in one frame type, general mode.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct UniformRow {
    /// Frame type.
    pub frame_type: String,
    /// `(n, textbook, refined)`.
    pub points: Vec<(usize, OpCounts, OpCounts)>,
    /// Fits of `[mul textbook, add textbook, mul refined, add refined]`.
    pub fits: Vec<Fit>,
    /// The thesis's `[mul formula, add formula]` and its n = 6 values `[mul, add]`.
    pub thesis: ([Linear; 2], [usize; 2]),
}

/// The controller of a master-slave pair, by part (folded, optimal frames).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) struct PairTable {
    /// The pair's name.
    pub pair: String,
    /// The pair file, as given.
    pub file: String,
    /// The law.
    pub law: String,
    /// The master's and the slave's robot names and joints.
    pub arms: [(String, usize); 2],
    /// The controlled components (task-space laws).
    pub task: Vec<String>,
    /// `(part, counts)`.
    pub parts: Vec<(String, OpCounts)>,
}

/// The table of the pair `spec` (file as given).
pub(crate) fn pair_table(file: &str, spec: &crate::pair::PairSpec) -> PairTable {
    let arm = |robot: &Robot| {
        choose::resolve(robot, FrameChoice::Optimal, Mode::Folded)
            .candidate
            .robot
    };
    let virtual_arm = spec.virtual_arm.as_ref().map(FramedRobot::as_written);
    let recording = record_pair(
        &arm(&spec.master),
        &arm(&spec.slave),
        &spec.task,
        &spec.law,
        virtual_arm.as_ref(),
        Mode::Folded,
    );
    let c = pair_counts(&recording);
    let parts = [
        ("both arms' kinematics: pose, J, J qd, Jdot qd, J qdd", c.kinematics),
        ("the law: errors, references, wrenches", c.law),
        ("both solves of J qdd = a_ref - Jdot qd", c.solve),
        ("both solves, singularity-robust", c.damped_solve),
        ("both inverse dynamics, beyond the kinematics", c.dynamics),
        ("controller (away from singularities)", c.total()),
    ]
    .into_iter()
    .map(|(p, c)| (p.to_string(), c))
    .collect();
    PairTable {
        pair: spec.name.clone(),
        file: file.to_string(),
        law: spec.law_name.to_string(),
        arms: [
            (spec.master.name.clone(), spec.master.dof()),
            (spec.slave.name.clone(), spec.slave.dof()),
        ],
        task: spec.task.components().iter().map(|t| t.name().to_string()).collect(),
        parts,
    }
}

/// Everything `symdyn table` prints.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Tables {
    /// Per robot.
    pub robots: Vec<RobotTables>,
    /// Per pair given.
    pub pairs: Vec<PairTable>,
    /// Table 7.1 fitted over all-revolute chains, n = 3..8.
    pub table_7_1_fit: Vec<FittedRow>,
    /// Table 9.1 analogue.
    pub table_9_1: Vec<UniformRow>,
    /// General-mode Luh ID for n = 6 beside the classical general counts.
    pub general_id: Vec<(String, OpCounts)>,
    /// The control cycle of a general 6-DOF arm (general mode), by part, beside the thesis's.
    pub general_rac: Vec<(String, OpCounts)>,
    /// Published counts for comparison, with what they count.
    pub anchors: Vec<Anchor>,
}

/// Every table for `robots` and `pairs` (path as given, robot or pair).
pub(crate) fn tables(robots: &[(String, Robot)], pairs: &[(String, crate::pair::PairSpec)]) -> Tables {
    let pairs = pairs.iter().map(|(file, spec)| pair_table(file, spec)).collect();
    let robots = robots
        .iter()
        .map(|(file, robot)| {
            // The optimal frames are resolved once and shared by the tables that need them.
            let folded = choose::resolve(robot, FrameChoice::Optimal, Mode::Folded);
            let runtime = choose::resolve(robot, FrameChoice::Optimal, Mode::Runtime);
            let (frames, functions) = functions(robot, &folded, &runtime);
            RobotTables {
                robot: robot.name.clone(),
                file: file.clone(),
                dof: robot.dof(),
                frames,
                functions,
                table_7_1: table_7_1(robot),
                table_7_2: table_7_2(robot, &folded, &runtime),
                table_9: table_9(robot, &folded),
                rac: rac_table(robot, &folded, &runtime),
            }
        })
        .collect();
    let chain6 = FramedRobot::general_structure(&general_chain(6));
    let general_id = vec![
        (
            "Luh's recursion, textbook form".to_string(),
            luh_without_wrench_in_form(&chain6, Mode::General, luh::Form::TEXTBOOK),
        ),
        (
            "Luh's recursion, fewest over the forms".to_string(),
            luh_without_wrench(&chain6, Mode::General),
        ),
        ("the thesis's unified ID on its own".to_string(), {
            let (g, rows) = record_computations(&chain6, Mode::General, true);
            OpCounts::of(&g, &rows[4])
        }),
    ];
    let general_rac = cycle_parts(&record_rac(&chain6, Mode::General, &Task::full(), None));
    Tables {
        robots,
        pairs,
        table_7_1_fit: table_7_1_fit(),
        table_9_1: table_9_1(),
        general_id,
        general_rac,
        anchors: general_anchors(),
    }
}
