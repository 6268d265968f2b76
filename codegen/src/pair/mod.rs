//! Master-slave pair files (DESIGN.md "Master-slave pairs"): a YAML file in
//! `robots/pairs/` that names two robot files and one of the thesis's
//! bilateral laws with its gains, loaded into a [`PairSpec`] with every
//! problem located like a robot file's.
//!
//! ```yaml
//! name: planar2_pair                 # a Rust identifier
//! description: free text
//! angle_unit: deg                    # optional: deg (default) | rad, for the angles below
//! master: ../planar2.yaml            # robot files, relative to this file
//! slave: ../planar2.yaml
//! task: [x, y]                       # task-space laws only (default: the master's file `task`, else all six)
//! law: intervenient
//! gains: { k1: [20, 20], k2: [100, 100], k_mf: [0, 0], k_sf: [0, 0] }
//! impedance: { m: [2, 2], b: [1, 1], c: [0, 0], lambda: [0.1, 0.1] }
//! scale: { position: 1, force: 1 }   # optional (not with the isomorphic laws)
//! damping: { w0: 0.01, k0: 0.01 }    # optional: the singularity-robust inverse of the task-space solves
//! ```
//!
//! The laws and their `gains` keys (CONTROL.md sections 2.1-2.7):
//!
//! | `law` | arms | `gains` | more |
//! | --- | --- | --- | --- |
//! | `general_1dof` | 1 joint each | any of the 16 names of [`GENERAL_GAIN_NAMES`](crate::control::bilateral::GENERAL_GAIN_NAMES); a gain not written is 0 | |
//! | `symmetric_position_servo`, `force_reflection` | 1 joint each | `kp`, `kv`, optional `damping: own \| error` (default `own`) | |
//! | `force_reflecting_servo` | 1 joint each | as above and `kf` | |
//! | `kappa` | 1 joint each | `kappa`, `mass`, `kv`, `kp` | |
//! | `ideal_iii` | as many joints as task components, each | `k1`, `k2`, `k_mf`, `k_sf` | |
//! | `intervenient` | as `ideal_iii` | as `ideal_iii` | `impedance: { m, b, c, lambda, rest }` |
//! | `isomorphic_ideal_iii` | the same kinematics | `g1`, `g2`, `g_mf`, `g_sf` | |
//! | `isomorphic_virtual` | the same kinematics | as above | `impedance: { b, c, lambda, rest }`, `virtual_arm` |
//!
//! Every key is required except where a default is said. A gain (or
//! impedance entry) is a number where the law has one component (the 1-DOF
//! laws, a task of one component, an arm of one joint), else a list with one
//! entry per task component (task-space laws) or per joint (isomorphic laws).
//!
//! - The three conventional schemes become their 16 gains of (2.5)-(2.6) as
//!   CONTROL.md 2.2 sets them (`own`: each arm damps its own velocity, the
//!   chapter 2 setting; `error`: the velocity error, chapter 6).
//! - `impedance.rest`, the rest pose of the intervenient spring C^: for
//!   `intervenient`, `{ position: [3], rpy: [3] }` (each optional) in the
//!   master's space, rpy in the file's `angle_unit` (R = Rz(yaw) Ry(pitch)
//!   Rx(roll), as robot files write `base` and `tool`); by default the
//!   midpoint of the two tools' positions at q = 0 (the slave's mapped into
//!   the master's space by the pair's [`Correspondence`](crate::control::bilateral::Correspondence))
//!   with the master's tool rotation there. For `isomorphic_virtual`, a list
//!   of n joint values (revolute joints in `angle_unit`, prismatic in m, as
//!   robot files write limits), by default zeros.
//! - `virtual_arm` names the robot file of (5.39)-(5.40)'s virtual arm; its
//!   M~ and h~ are its inverse dynamics as the file is written (the thesis's
//!   h~ has no gravity: write `gravity: [0, 0, 0]` there).
//!
//! What is checked beyond the schema: the 1-DOF laws need arms of one joint;
//! the task-space laws need a task of as many components as each arm has
//! joints (the thesis's laws invert a square task Jacobian); the isomorphic
//! laws need arms (and a virtual arm) whose forward kinematics agree, to
//! 1e-9 m and 1e-9 in the rotation matrix, at q = 0 and three fixed joint
//! vectors. A task Jacobian singular at q = 0 (|det| < 1e-9) is a warning.

mod fit;
pub(crate) mod read;

use std::path::{Path, PathBuf};

use crate::control::Task;
use crate::control::bilateral::{Law, Pair};
use crate::control::solve::Damping;
use crate::error::{Diagnostic, PairError};
use crate::frames::FramedRobot;
use crate::model::Robot;
use crate::recursions::Model;

/// A loaded and checked master-slave pair file.
#[derive(Clone, Debug)]
pub struct PairSpec {
    /// A Rust identifier: the generated module's name.
    pub name: String,
    /// Free text, with the sources.
    pub description: String,
    /// The pair file, as named when it was loaded.
    pub path: PathBuf,
    /// The master arm (the operator's).
    pub master: Robot,
    /// The slave arm.
    pub slave: Robot,
    /// The virtual arm of `isomorphic_virtual` (its model is also in the law).
    pub virtual_arm: Option<Robot>,
    /// The controlled components of a task-space law: the pair's `task`,
    /// else the master's file `task`, else all six. (For the other laws the
    /// same default; they do not use it.)
    pub task: Task,
    /// The law as the pair file names it (`ideal_iii`, `force_reflection`,
    /// ...): the three conventional schemes are all `Law::OneDof(General)`.
    pub law_name: &'static str,
    /// The law, with its gains, the slave's map into the master's space
    /// (task-space laws) and the virtual arm's model (`isomorphic_virtual`).
    pub law: Law<f64>,
    /// The singularity-robust inverse of the task-space laws' solves
    /// (`damping: { w0, k0 }`, default [`Damping::DEFAULT`]).
    pub damping: Damping,
    /// Every file read: the pair file, then each robot file once (for a
    /// build script's or macro's rebuild tracking).
    pub files: Vec<PathBuf>,
    /// Warnings, in document order: the pair file's (a task Jacobian singular
    /// at q = 0) and the robot files' (each after the line naming the file,
    /// once per file).
    pub warnings: Vec<Diagnostic>,
}

impl PairSpec {
    /// Loads and checks a pair file; the robot files it names are relative
    /// to its directory. Every problem is reported, each located.
    pub fn from_yaml_file(path: impl AsRef<Path>) -> Result<PairSpec, PairError> {
        Self::read(path.as_ref(), None)
    }

    /// [`from_yaml_file`](PairSpec::from_yaml_file), with a warning (located
    /// at the field that names it) for every robot file that resolves outside
    /// `crate_dir`: through `..`, an absolute path or a symbolic link. The
    /// file is still read, as named; the [`Builder`](crate::Builder) and the
    /// `pair!()` macro load pairs so, with the crate's `CARGO_MANIFEST_DIR`.
    pub fn from_yaml_file_within(path: impl AsRef<Path>, crate_dir: impl AsRef<Path>) -> Result<PairSpec, PairError> {
        Self::read(path.as_ref(), Some(crate_dir.as_ref()))
    }

    fn read(path: &Path, crate_dir: Option<&Path>) -> Result<PairSpec, PairError> {
        let source = crate::model::yaml::read_source(path).map_err(|error| PairError::Io {
            file: path.display().to_string(),
            error,
        })?;
        read::load(&source, path, crate_dir)
    }

    /// Loads and checks pair-file text; `path` names it in messages and its
    /// directory is where the robot files it names are looked for.
    pub fn from_yaml_str(source: &str, path: impl AsRef<Path>) -> Result<PairSpec, PairError> {
        read::load(source, path.as_ref(), None)
    }

    /// The pair as the generic laws take it (`bilateral::control`): both
    /// arms' models in their files' own frames.
    pub fn generic(&self) -> Pair {
        Pair {
            master: numeric(&self.master),
            slave: numeric(&self.slave),
            task: self.task.clone(),
            law: self.law.clone(),
            damping: self.damping,
        }
    }
}

/// The generic recursion's model of `robot`, in its file's own frames.
fn numeric(robot: &Robot) -> Model<f64> {
    Model::numeric(&FramedRobot::as_written(robot))
}

/// What every warning of [`outside_crate`] says.
pub(crate) const OUTSIDE_CRATE: &str = "outside the crate directory";

/// Where a robot file that a pair file (in `pair_dir`) names as `written`
/// (at `path`, the two joined) really is, said for a warning, if that is outside both
/// `crate_dir` and the package that holds the pair file (the nearest
/// directory above it with a `Cargo.toml`, if any: a workspace's shared
/// `robots/` is its root package's), all resolved (`..`, absolute paths and
/// symbolic links followed); `None` inside either, or where the file cannot
/// be resolved (a file that cannot be read is an error of its own).
pub(crate) fn outside_crate(written: &str, path: &Path, pair_dir: &Path, crate_dir: &Path) -> Option<String> {
    let file = path.canonicalize().ok()?;
    let dir = crate_dir.canonicalize().ok()?;
    let here = if pair_dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        pair_dir
    };
    let package = here.canonicalize().ok().and_then(|p| {
        p.ancestors()
            .find(|a| a.join("Cargo.toml").is_file())
            .map(Path::to_path_buf)
    });
    if file.starts_with(&dir) || package.as_ref().is_some_and(|p| file.starts_with(p)) {
        return None;
    }
    Some(format!(
        "the robot file \"{written}\" resolves to {}, {OUTSIDE_CRATE} {}{}; it is read as named: is this the \
         file meant? (copy it into the crate to keep the build self-contained)",
        file.display(),
        dir.display(),
        package.map_or(String::new(), |p| format!(
            " and the package of the pair file, {}",
            p.display()
        )),
    ))
}
