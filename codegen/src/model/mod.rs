//! The validated physical arm, free of YAML and URDF.
//!
//! A [`Robot`] is what a robot file describes once it has been parsed and
//! checked (a YAML file, or the serial chain of a URDF file, see [`urdf`]): joints with their Denavit-Hartenberg parameters in the file's own
//! convention, link inertials in the file's own link frames, base and tool
//! transforms, gravity. Angles are stored in radians together with their exact
//! cosine and sine (multiples of 90 degrees give exactly 0 and +-1).

pub mod urdf;
mod validate;
pub(crate) mod yaml;

use std::path::Path;

use crate::error::{Diagnostic, LoadError};
use crate::spatial;

/// Which Denavit-Hartenberg convention a file is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Convention {
    /// Standard (Paul) D-H: link frame i sits on joint axis i+1; joint i's row is
    /// `a_i, alpha_i, d_i, theta_i` with `A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha)`.
    Standard,
    /// Modified (Craig) D-H: link frame i sits on joint axis i; joint i's row is
    /// `a_{i-1}, alpha_{i-1}, d_i, theta_i` with `A_i = Rx(alpha) Tx(a) Rz(theta) Tz(d)`.
    Modified,
}

/// Revolute or prismatic.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// The joint variable is theta (rad).
    Revolute,
    /// The joint variable is d (m).
    Prismatic,
}

/// An angle in radians with its cosine and sine, exact at multiples of 90 degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Angle {
    /// Value in radians.
    pub rad: f64,
    /// cos, exactly 0 or +-1 at multiples of 90 degrees.
    pub cos: f64,
    /// sin, exactly 0 or +-1 at multiples of 90 degrees.
    pub sin: f64,
}

impl Angle {
    /// The zero angle.
    pub const ZERO: Angle = Angle {
        rad: 0.0,
        cos: 1.0,
        sin: 0.0,
    };

    /// An angle given in degrees; multiples of 90 are exact.
    pub fn from_degrees(deg: f64) -> Angle {
        let quarter = deg / 90.0;
        let rad = deg.to_radians();
        if quarter == quarter.round() && quarter.abs() < 1e15 {
            let (sin, cos) = spatial::quarter_turns(quarter as i64);
            Angle { rad, cos, sin }
        } else {
            let (sin, cos) = rad.sin_cos();
            Angle { rad, cos, sin }
        }
    }

    /// An angle given in radians. A value within 4 ulp of a multiple of pi/2 (as
    /// `1.5707963267948966` is) is taken as that multiple, so its cosine and sine
    /// are exactly 0 and +-1.
    pub fn from_radians(rad: f64) -> Angle {
        let (sin, cos) = spatial::exact_sin_cos(rad);
        Angle { rad, cos, sin }
    }
}

/// Mass, centre of mass and inertia tensor of one link, in its link frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertial {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass (m), from the link frame's origin, in link-frame axes.
    pub com: [f64; 3],
    /// Inertia tensor about the centre of mass, link-frame axes, row-major
    /// (`inertia[0][1]` is the matrix element xy = -integral(x y dm)).
    pub inertia: [[f64; 3]; 3],
}

/// A rigid transform given as translation and roll-pitch-yaw,
/// `R = Rz(yaw) Ry(pitch) Rx(roll)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// Translation (m).
    pub xyz: [f64; 3],
    /// `[roll, pitch, yaw]`.
    pub rpy: [Angle; 3],
}

impl Transform {
    /// The identity transform.
    pub const IDENTITY: Transform = Transform {
        xyz: [0.0; 3],
        rpy: [Angle::ZERO; 3],
    };

    /// Whether this is exactly the identity.
    pub fn is_identity(&self) -> bool {
        self.xyz == [0.0; 3] && self.rpy.iter().all(|a| a.cos == 1.0 && a.sin == 0.0)
    }
}

/// One joint with the link it moves.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// A Rust identifier, unique in the robot.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Link length `a` (m): `a_i` (standard) or `a_{i-1}` (modified).
    pub a: f64,
    /// Twist `alpha`: `alpha_i` (standard) or `alpha_{i-1}` (modified).
    pub alpha: Angle,
    /// Joint offset `d` (m); for a prismatic joint, its value at q = 0.
    pub d: f64,
    /// Joint angle `theta`; for a revolute joint, its value at q = 0.
    pub theta: Angle,
    /// Lower and upper limit of the joint variable (rad or m).
    pub limits: Option<[f64; 2]>,
    /// Viscous friction coefficient b_i: the joint needs `b_i qdot_i` more (7.49).
    pub viscous: f64,
    /// Inertials of the link this joint moves, in link frame i of the file's convention.
    pub link: Inertial,
}

/// A validated robot arm.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    /// A Rust identifier: the generated module's name.
    pub name: String,
    /// Free text, with the source of the parameters.
    pub description: String,
    /// The D-H convention of the joint rows and link frames.
    pub convention: Convention,
    /// Gravity in world coordinates (m/s^2).
    pub gravity: [f64; 3],
    /// Pose of link frame 0 in the world.
    pub base: Transform,
    /// Pose of the tool frame in the last link frame.
    pub tool: Transform,
    /// Joints from base to tip.
    pub joints: Vec<Joint>,
    /// The components of the tool's motion a task-space controller controls
    /// (`task: [x, y, rz]`), in the order x, y, z, rx, ry, rz; `None` if the
    /// file gives none.
    pub task: Option<Vec<TaskComponent>>,
    /// Warnings found while loading (physically dubious but accepted input).
    pub warnings: Vec<Diagnostic>,
}

/// One component of the tool's motion in world coordinates: a row of the
/// 6 x n Jacobian.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum TaskComponent {
    /// Position along x.
    X,
    /// Position along y.
    Y,
    /// Position along z.
    Z,
    /// Rotation about x.
    Rx,
    /// Rotation about y.
    Ry,
    /// Rotation about z.
    Rz,
}

impl TaskComponent {
    /// All six, in row order.
    pub const ALL: [TaskComponent; 6] = [
        TaskComponent::X,
        TaskComponent::Y,
        TaskComponent::Z,
        TaskComponent::Rx,
        TaskComponent::Ry,
        TaskComponent::Rz,
    ];

    /// Its row of the Jacobian (0 to 5).
    pub fn row(self) -> usize {
        self as usize
    }

    /// The name in YAML: `x`, `y`, `z`, `rx`, `ry`, `rz`.
    pub fn name(self) -> &'static str {
        ["x", "y", "z", "rx", "ry", "rz"][self.row()]
    }
}

impl Robot {
    /// Loads and validates a robot file: a file whose name ends in `.urdf`
    /// is read as URDF (the serial chain from its root link to `tip`, by
    /// default the child link of its last movable joint; see [`urdf`]), any
    /// other as a YAML robot description (`tip` does not apply). Every robot
    /// file symdyn reads (command line, [`Builder`](crate::Builder),
    /// `robot!()`, pair and scenario files) is read through this function or
    /// [`from_source`](Robot::from_source).
    pub fn from_file(path: impl AsRef<Path>, tip: Option<&str>) -> Result<Robot, LoadError> {
        let path = path.as_ref();
        let display = path.display().to_string();
        let source = yaml::read_source(path).map_err(|e| LoadError::io(&display, e))?;
        Self::from_source(&source, &display, tip)
    }

    /// [`from_file`](Robot::from_file) for text: `file` names it in messages
    /// and, by its extension, says whether it is URDF.
    pub fn from_source(source: &str, file: &str, tip: Option<&str>) -> Result<Robot, LoadError> {
        if urdf::is_urdf(file) {
            urdf::read::load(source, file, tip)
        } else {
            yaml::load(source, file)
        }
    }

    /// Loads and validates a YAML robot description.
    ///
    /// Every problem in the file is reported, each with file, line, column and
    /// field; nothing is returned unless the whole file is valid.
    pub fn from_yaml_file(path: impl AsRef<Path>) -> Result<Robot, LoadError> {
        let path = path.as_ref();
        let display = path.display().to_string();
        let source = yaml::read_source(path).map_err(|e| LoadError::io(&display, e))?;
        Self::from_yaml_str(&source, &display)
    }

    /// Loads and validates YAML text; `file` names it in messages.
    pub fn from_yaml_str(source: &str, file: &str) -> Result<Robot, LoadError> {
        yaml::load(source, file)
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }
}
