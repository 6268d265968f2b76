//! Scenario files (DESIGN.md "Simulation"): a YAML file in
//! `robots/scenarios/` that names a master-slave pair file and says what
//! surrounds the pair in a closed-loop simulation (the operator, the
//! operator's input, the environment at the slave's tip) and how to run it
//! (duration, control period, RK4 substeps, the measurement model, the
//! controller's model errors, the initial joint values), loaded into a
//! [`ScenarioSpec`] with every problem located like a pair file's.
//!
//! ```yaml
//! pair: ../pairs/slider1_ideal_iii.yaml   # relative to this file
//! description: free text                  # optional
//! angle_unit: deg                         # optional: deg (default) | rad, for `start`
//! operator:                               # an impedance per task component, gripping the master's tip
//!   mass: 1.0
//!   damping: 2.0
//!   stiffness: 10.0
//!   # or an arm: robot: ../operator2.yaml, joint_damping: [..], joint_stiffness: [..], elbow: 1
//! input: { kind: raised_cosine, amplitude: 5, frequency: 2 }   # or { kind: step, value: [..] }
//! environment: { mass: [3.0], damping: [1.0], stiffness: [100.0] }   # optional; or { kind: wall, ... }
//! duration: 2.0
//! sampling: 0.001
//! substeps: 10
//! measurement: left_limit                 # simultaneous | left_limit | { kind: filtered, cutoff_hz: 19.8 }
//! model_error: { master: 1.1, slave: 0.9 }
//! start: { master: [0], slave: [0] }
//! ```
//!
//! Every quantity is in SI units (m, kg, s, N, rad; `start` in `angle_unit`
//! on revolute joints). "Per task component" means the pair's task (the
//! pair's `task`, else its master's file `task`, else all six), in the order
//! x, y, z, rx, ry, rz: a list with one entry per component, or a single
//! number where the task has one component (no broadcasting: a number for a
//! task of two or more components is an error, as in pair files). A 1-DOF
//! law needs a task of one component (x = q; the master's robot file writes
//! e.g. `task: [x]`).
//!
//! | key | required | value | default |
//! | --- | --- | --- | --- |
//! | `pair` | yes | the pair file, relative to this file | |
//! | `description` | no | free text | empty |
//! | `angle_unit` | no | `deg` or `rad`: the unit of `start` on revolute joints | `deg` |
//! | `operator` | yes | an impedance `{ mass, damping, stiffness }` (each required, per task component, >= 0), or an arm `{ robot, joint_damping, joint_stiffness, elbow }` (a form has only its own keys; see below) | |
//! | `input` | yes | `{ kind: raised_cosine, amplitude, frequency }` (amplitude per task component, frequency > 0 Hz) or `{ kind: step, value }` (per task component) | |
//! | `environment` | no | `{ kind: impedance, mass, damping, stiffness }` (`kind` may be left out; each entry per task component, >= 0, optional) or `{ kind: wall, position, stiffness, damping }` (position and stiffness required, damping optional; per task component) | free (`f_s = 0`) |
//! | `duration` | yes | simulated time, s, > 0 | |
//! | `sampling` | yes | control period Ts, s, > 0, at most `duration`; `round(duration / sampling)` at most [`MAX_STEPS`] | |
//! | `substeps` | no | RK4 steps per control period, an integer from 1 to [`MAX_SUBSTEPS`] | 1 |
//! | `measurement` | no | `simultaneous` (M0), `left_limit` (M1), or the mapping `{ kind: filtered, cutoff_hz }` (M2, cutoff_hz > 0); any kind may be written as `{ kind: ... }`, and `cutoff_hz` is taken by `filtered` only | `left_limit` |
//! | `model_error` | no | `{ master, slave }`: factors > 0 on the masses and inertias of the controller's models (each optional) | 1, 1 |
//! | `start` | no | `{ master, slave }`: one joint value per joint of each arm (each optional), at rest | zeros |
//!
//! The arm operator: `robot` names a robot file relative to this file (an
//! unreadable or invalid one is reported at this line, followed by its own
//! diagnostics), with as many joints as the task has components (it is
//! eliminated through its inverse kinematics); `joint_damping` and
//! `joint_stiffness` have one entry per operator joint, >= 0, default zeros
//! (its file's `viscous` is its own joint friction, already in its
//! dynamics; `joint_damping` adds to it); `elbow` is 1 or -1, default 1.
//!
//! The wall: a component whose stiffness or damping is > 0 needs a
//! `position` != 0 (its sign is the side the wall is on); where both are 0
//! the component is free.
//!
//! Every problem is reported at its place (file, line, column, field, what
//! is accepted); an unknown key is an error listing the keys accepted there.
//! What is checked beyond the schema: negative masses, dampings and
//! stiffnesses, non-finite numbers, the operator arm's joint count, the
//! lengths of every list (task components, or joints for `start` and the
//! operator's joint lists), `sampling <= duration` and the two limits. A
//! `start` value outside its joint's limits is a warning, and so is a
//! `start` where the arms are not together (the law's error is not 0 to
//! within [`STARTS_TOGETHER`]: the tools, the slave's mapped by the pair's
//! correspondence at q = 0, for task-space laws; the joint vectors for the
//! isomorphic laws; `x_m - zeta_p x_s` for the 1-DOF laws). The pair
//! file's warnings (and its robot files') are the scenario's, placed at the
//! `pair` line. The number of control samples is `N = round(duration /
//! sampling)`; the run ends at `N sampling`, which may differ from
//! `duration` by up to half a period.

mod read;

use std::path::{Path, PathBuf};

use crate::error::{Diagnostic, ScenarioError};
use crate::model::Robot;
use crate::pair::PairSpec;

/// The most control samples a scenario may ask for (`round(duration / sampling)`).
pub const MAX_STEPS: usize = 10_000_000;

/// The most RK4 steps per control period (`substeps`).
pub const MAX_SUBSTEPS: usize = 10_000;

/// How far apart (m, rad, or the entries of a joint vector) the arms may be
/// at the start and still count as together (no warning).
pub const STARTS_TOGETHER: f64 = 1e-6;

/// A loaded and checked scenario file.
#[derive(Clone, Debug)]
pub struct ScenarioSpec {
    /// The file's stem (`ch3_case1_m1` for `robots/scenarios/ch3_case1_m1.yaml`).
    pub name: String,
    /// Free text (empty where the file has none).
    pub description: String,
    /// The scenario file, as named when it was loaded.
    pub path: PathBuf,
    /// The pair file it names, loaded and checked.
    pub pair: PairSpec,
    /// Who holds the master's tip.
    pub operator: Operator,
    /// The operator's muscle input.
    pub input: Input,
    /// What the slave's tip touches, per task component.
    pub environment: Environment,
    /// Simulated time, s (> 0).
    pub duration: f64,
    /// The control period `Ts`, s (> 0, at most `duration`): the torque is
    /// held over each period.
    pub sampling: f64,
    /// Classical RK4 steps per control period (>= 1).
    pub substeps: usize,
    /// How the controller measures accelerations and forces.
    pub measurement: Measurement,
    /// The factors on the masses and inertias of the arm models the
    /// controller uses (CONTROL.md 6.1); 1 and 1 by default.
    pub model_error: ModelError,
    /// Initial joint values (rad for revolute joints, m for prismatic), at
    /// rest; zeros by default.
    pub start: Start,
    /// Every file read: the scenario file, the pair's files, then the
    /// operator's robot file if any (for rebuild tracking).
    pub files: Vec<PathBuf>,
    /// Warnings, in document order (the pair file's and robot files' among
    /// them, each after the line naming the file).
    pub warnings: Vec<Diagnostic>,
}

/// Who holds the master's tip.
#[derive(Clone, Debug)]
// One per scenario: the arm's robot is kept inline, not boxed, for its users' patterns.
#[allow(clippy::large_enum_variant)]
pub enum Operator {
    /// A mass-spring-damper per task component rigidly gripping the master's
    /// tip: `f_m = tau_op - m xdd_m - b xd_m - c (x_m - x_m0)` (CONTROL.md
    /// 6.2; on the task rows, world coordinates at the tool point).
    Impedance {
        /// `m_op` per task component (kg, or kg m^2 on a rotation), >= 0.
        mass: Vec<f64>,
        /// `b_op` per task component (N s/m or N m s/rad), >= 0.
        damping: Vec<f64>,
        /// `c_op` per task component (N/m or N m/rad), >= 0; its rest is the
        /// master tip's initial pose.
        stiffness: Vec<f64>,
    },
    /// An arm gripping the master's tip (CONTROL.md 6.3), eliminated through
    /// its inverse kinematics: it has as many joints as the pair's task has
    /// components, and its tip is where the master's is at the start.
    Arm {
        /// The operator's arm (its own viscous friction included in its
        /// dynamics).
        robot: Robot,
        /// The robot file, as resolved from the scenario file's directory.
        path: PathBuf,
        /// Extra joint dampers `B_op` (N m s/rad), one per joint, >= 0;
        /// zeros by default.
        joint_damping: Vec<f64>,
        /// Joint springs `C_op` (N m/rad), one per joint, >= 0, at rest in
        /// the initial posture; zeros by default.
        joint_stiffness: Vec<f64>,
        /// Which inverse-kinematics branch the initial posture takes: the
        /// sign (+1 or -1) of `sin q_2` (the elbow of a 2R arm); +1 by default.
        elbow: f64,
    },
}

/// The operator's muscle input.
#[derive(Clone, Debug, PartialEq)]
pub enum Input {
    /// `tau_op(t) = A (1 - cos(2 pi f t))` per task component (a force at
    /// the hand of an impedance operator; mapped by `J_op(q_op0)^T` for an
    /// arm).
    RaisedCosine {
        /// `A` per task component (N, or N m on a rotation).
        amplitude: Vec<f64>,
        /// `f`, Hz (> 0).
        frequency: f64,
    },
    /// A constant hand force per task component from `t = 0` (for an arm:
    /// the joint torques `J_op(q_op0)^T value`, held constant).
    Step {
        /// The hand force (N, or N m on a rotation), per task component.
        value: Vec<f64>,
    },
}

/// What the slave's tip touches.
#[derive(Clone, Debug, PartialEq)]
pub enum Environment {
    /// Nothing: `f_s = 0` (`environment` not written).
    Free,
    /// A mass-spring-damper per task component attached to the slave's tip
    /// from the start, at rest there: `f_s = M_e xdd_s + B_e xd_s + C_e (x_s
    /// - x_s0)` (a component with all three 0 is free).
    Impedance {
        /// `m_w` per task component, >= 0.
        mass: Vec<f64>,
        /// `b_w` per task component, >= 0.
        damping: Vec<f64>,
        /// `c_w` per task component, >= 0.
        stiffness: Vec<f64>,
    },
    /// A unilateral wall per task component (CONTROL.md 6.4, task 2): where
    /// the penetration `d = s (x_s - x_s0 - position)` is positive (`s` the
    /// sign of `position`), `f_s = s max(0, k d + b s xd_s)`, else 0; a
    /// component with `stiffness` 0 is free.
    Wall {
        /// Where the wall is, relative to the slave tip's initial position
        /// (m); its sign says which side.
        position: Vec<f64>,
        /// `k` per task component (N/m), >= 0.
        stiffness: Vec<f64>,
        /// `b` per task component (N s/m), >= 0.
        damping: Vec<f64>,
    },
}

/// How the controller measures accelerations and contact forces (CONTROL.md 6.1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Measurement {
    /// M0: ideal sensors in continuous time; the plant and the law solved
    /// together at every derivative evaluation (no sampling of the torque).
    Simultaneous,
    /// M1: at `t_k` the plant's true accelerations and forces at `t_k^-`,
    /// under the torque held over the previous period (0 before the first).
    LeftLimit,
    /// M2: the velocity's backward difference through a first-order
    /// low-pass `y += alpha (u - y)`, `alpha = 1 - exp(-2 pi f_c Ts)`;
    /// forces as in M1.
    Filtered {
        /// `f_c`, Hz (> 0).
        cutoff_hz: f64,
    },
}

/// The factors on the masses and inertias of the arm models the controller uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelError {
    /// The master's (> 0).
    pub master: f64,
    /// The slave's (> 0).
    pub slave: f64,
}

impl ModelError {
    /// Exact models.
    pub const NONE: ModelError = ModelError {
        master: 1.0,
        slave: 1.0,
    };
}

/// Initial joint values of both arms.
#[derive(Clone, Debug, PartialEq)]
pub struct Start {
    /// The master's, one per joint.
    pub master: Vec<f64>,
    /// The slave's, one per joint.
    pub slave: Vec<f64>,
}

impl ScenarioSpec {
    /// Loads and checks a scenario file; the files it names are relative to
    /// its directory. Every problem is reported, each located.
    pub fn from_yaml_file(path: impl AsRef<Path>) -> Result<ScenarioSpec, ScenarioError> {
        let path = path.as_ref();
        // At most a few bytes past the size limit are read, as robot and pair files are.
        let source = crate::model::yaml::read_source(path).map_err(|error| ScenarioError::Io {
            file: path.display().to_string(),
            error,
        })?;
        Self::from_yaml_str(&source, path)
    }

    /// Loads and checks scenario-file text; `path` names it in messages and
    /// its directory is where the files it names are looked for.
    pub fn from_yaml_str(source: &str, path: impl AsRef<Path>) -> Result<ScenarioSpec, ScenarioError> {
        read::load(source, path.as_ref())
    }

    /// The number of control samples, `N = round(duration / sampling)`.
    pub fn steps(&self) -> usize {
        (self.duration / self.sampling).round() as usize
    }
}
