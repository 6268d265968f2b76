//! The physical arm as geometry: joint axes as lines at q = 0, in the
//! coordinates of the YAML's frame 0 (the base link), and the link bodies.
//!
//! Geometry first, frames second (DESIGN.md): every frame assignment is built
//! from these lines, so none of them moves a link, the base or the tool.
//! Arithmetic is f64; values within `EPS` (relative to the arm's size) of zero,
//! and direction cosines within `EPS` of 0 or +-1, are snapped to exactly those
//! values, so that zeros survive into the symbolic code.

use crate::frames::FramedRobot;
use crate::model::{Inertial, JointKind};
use crate::spatial::{Axis, Pose};

// The snapping rule and the line helpers live in `spatial` (the URDF
// reader in `model` uses them too); their names are this module's as well.
pub use crate::spatial::geometry::{EPS, Line, closest_points, normalize, parallel, project, snap_dir, snap_unit};

/// The arm at q = 0, in the YAML's frame 0.
#[derive(Clone, Debug)]
pub struct Geometry {
    /// Joint kinds.
    pub kinds: Vec<JointKind>,
    /// Joint names.
    pub names: Vec<String>,
    /// Viscous friction per joint.
    pub viscous: Vec<f64>,
    /// Joint axes 1..n.
    pub axes: Vec<Line>,
    /// The YAML's link frames 1..n.
    pub frames: Vec<Pose<f64>>,
    /// Link inertials in the YAML's link frames.
    pub inertials: Vec<Inertial>,
    /// The tool frame.
    pub tool: Pose<f64>,
    /// A virtual axis n+1: the z axis of the YAML's last link frame (standard
    /// convention), which carries the D-H frame n.
    pub last: Line,
    /// The YAML's base steps (world to frame 0).
    pub base: Vec<crate::frames::Step>,
    /// Gravity, world.
    pub gravity: [f64; 3],
    /// Name of the robot.
    pub name: String,
    /// Length scale for snapping (largest distance in the arm, at least 1).
    pub scale: f64,
}

impl Geometry {
    /// The geometry of a framed robot (normally the YAML's own frames).
    pub fn of(robot: &FramedRobot) -> Geometry {
        let local = FramedRobot {
            base: Vec::new(),
            ..robot.clone()
        };
        let n = robot.dof();
        let kin = local.walk(&vec![0.0; n]);
        let axes: Vec<Line> = kin.axes.iter().map(|&(dir, point)| Line { point, dir }).collect();
        let last_frame = *kin.frames.last().expect("at least one joint");
        let mut scale: f64 = 1.0;
        for f in kin.frames.iter().chain([&kin.tool]) {
            scale = scale.max(f.position.dot(f.position).sqrt());
        }
        Geometry {
            kinds: robot.links.iter().map(|l| l.kind).collect(),
            names: robot.links.iter().map(|l| l.name.clone()).collect(),
            viscous: robot.links.iter().map(|l| l.viscous).collect(),
            axes,
            frames: kin.frames.clone(),
            inertials: robot.links.iter().map(|l| l.inertial).collect(),
            tool: kin.tool,
            last: Line {
                point: last_frame.position,
                dir: last_frame.rotation.col(Axis::Z),
            },
            base: robot.base.clone(),
            gravity: robot.gravity,
            name: robot.name.clone(),
            scale,
        }
    }

    /// Snaps a length to 0 when it is within `EPS * scale` of it.
    pub fn snap_length(&self, x: f64) -> f64 {
        if x.abs() <= EPS * self.scale { 0.0 } else { x }
    }
}
