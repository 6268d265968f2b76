//! Link frames: geometry and assignment (chapter 9), the robot as the
//! recursions see it. Numbers only: this layer imports the model, never the
//! recursions or the recording.
//!
//! A [`FramedRobot`] describes each link by the chain of elementary steps that
//! carries link frame i-1 to link frame i (constant rotations about x, y or z,
//! constant translations, and exactly one joint step), plus the link's inertials
//! expressed in frame i. The base steps carry the world frame to frame 0, the
//! tool steps carry frame n to the tool frame.
//!
//! Standard D-H (frame i on axis i+1): `A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)`.
//! Modified D-H (frame i on axis i): `A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)`.
//! The joint step is the rotation about z (revolute, by `offset + q`) or the
//! translation along z (prismatic, by `offset + q`). A constant joint angle that
//! is a multiple of 90 degrees becomes its own exact rotation step, so the joint
//! step itself needs only sin and cos of `q`.
//!
//! Notation, used throughout: frame `i` is link frame i; `rot_0_i` is the
//! orientation of frame i in the world (the thesis's 0A_i), `pos_0_i` its origin.

pub mod assign;
pub mod enumerate;
pub mod geometry;
#[cfg(test)]
mod tests;

use crate::model::{Angle, Convention, Inertial, JointKind, Robot, Transform};
use crate::spatial::{Axis, Pose, Rotation, Vec3};

/// One elementary step of a link's transform.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Step {
    /// A constant rotation of the frame about one of its own axes.
    Rotate {
        /// Axis of the current frame.
        axis: Axis,
        /// The angle, with exact sin/cos.
        angle: Angle,
    },
    /// A constant translation of the origin, in the current frame's axes.
    Translate([f64; 3]),
    /// A constant translation whose absent components are structurally zero
    /// (used by the general structure, where a present component is a
    /// parameter even when its value is zero).
    TranslateSome {
        /// The translation (absent components are 0).
        v: [f64; 3],
        /// Which components are present.
        present: [bool; 3],
    },
    /// The joint: rotation about (revolute) or translation along (prismatic) the
    /// current z axis by `offset + q`.
    Joint,
}

/// A link with its frame transform and inertials.
#[derive(Clone, Debug, PartialEq)]
pub struct FramedLink {
    /// The joint's name (a Rust identifier).
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Joint variable offset: theta (rad) or d (m) at q = 0, as applied in the joint step.
    pub offset: f64,
    /// Steps from frame i-1 to frame i; exactly one is [`Step::Joint`].
    pub steps: Vec<Step>,
    /// Inertials of link i in frame i.
    pub inertial: Inertial,
    /// The inertials as the file gives them (in the file's link frame i).
    pub file_inertial: Inertial,
    /// The pose of the file's link frame i in this frame i (identity for the
    /// file's own frames): `com = p + R com_file`, `I = R I_file R^T`.
    pub file_frame: Pose<f64>,
    /// Viscous friction coefficient.
    pub viscous: f64,
}

/// A robot with its link frames assigned.
#[derive(Clone, Debug, PartialEq)]
pub struct FramedRobot {
    /// The robot's name.
    pub name: String,
    /// Gravity, world coordinates.
    pub gravity: [f64; 3],
    /// Steps from the world frame to frame 0 (constant).
    pub base: Vec<Step>,
    /// Links from base to tip.
    pub links: Vec<FramedLink>,
    /// Steps from frame n to the tool frame (constant).
    pub tool: Vec<Step>,
}

impl FramedRobot {
    /// The robot in the link frames of the convention its file is written in.
    pub fn as_written(robot: &Robot) -> FramedRobot {
        let links = robot
            .joints
            .iter()
            .map(|j| {
                let mut steps = Vec::new();
                let (offset, joint_angle) = match j.kind {
                    JointKind::Revolute if is_quarter_multiple(j.theta) => (0.0, Some(j.theta)),
                    JointKind::Revolute => (j.theta.rad, None),
                    JointKind::Prismatic => (j.d, Some(j.theta)),
                };
                // The joint step with its constant rotation about z (they commute).
                let joint = |steps: &mut Vec<Step>| {
                    steps.push(Step::Joint);
                    if let Some(angle) = joint_angle {
                        push_rotate(steps, Axis::Z, angle);
                    }
                };
                let d = match j.kind {
                    JointKind::Revolute => j.d,
                    JointKind::Prismatic => 0.0,
                };
                match robot.convention {
                    Convention::Standard => {
                        joint(&mut steps);
                        push_translate(&mut steps, [j.a, 0.0, d]);
                        push_rotate(&mut steps, Axis::X, j.alpha);
                    }
                    Convention::Modified => {
                        push_rotate(&mut steps, Axis::X, j.alpha);
                        push_translate(&mut steps, [j.a, 0.0, 0.0]);
                        joint(&mut steps);
                        push_translate(&mut steps, [0.0, 0.0, d]);
                    }
                }
                FramedLink {
                    name: j.name.clone(),
                    kind: j.kind,
                    offset,
                    steps,
                    inertial: j.link,
                    file_inertial: j.link,
                    file_frame: Pose::identity(),
                    viscous: j.viscous,
                }
            })
            .collect();
        FramedRobot {
            name: robot.name.clone(),
            gravity: robot.gravity,
            base: transform_steps(&robot.base),
            links,
            tool: transform_steps(&robot.tool),
        }
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.links.len()
    }

    /// The robot in its file's own convention with every D-H step kept, even
    /// a zero translation or a zero twist, and every joint angle as an offset:
    /// the uncustomized structure that [`crate::ParamMode::General`] counts
    /// (only the revolute/prismatic structure is known).
    pub fn general_structure(robot: &Robot) -> FramedRobot {
        let mut out = FramedRobot::as_written(robot);
        for (link, j) in out.links.iter_mut().zip(&robot.joints) {
            let rx = Step::Rotate {
                axis: Axis::X,
                angle: j.alpha,
            };
            let (joint, offset) = match j.kind {
                JointKind::Revolute => (vec![Step::Joint], j.theta.rad),
                JointKind::Prismatic => (
                    vec![
                        Step::Rotate {
                            axis: Axis::Z,
                            angle: j.theta,
                        },
                        Step::Joint,
                    ],
                    j.d,
                ),
            };
            let d = match j.kind {
                JointKind::Revolute => j.d,
                JointKind::Prismatic => 0.0,
            };
            link.offset = offset;
            link.steps = match robot.convention {
                Convention::Standard => [joint, vec![some([j.a, 0.0, d], [true, false, true]), rx]].concat(),
                Convention::Modified => [
                    vec![rx, some([j.a, 0.0, 0.0], [true, false, false])],
                    joint,
                    vec![some([0.0, 0.0, d], [false, false, true])],
                ]
                .concat(),
            };
        }
        out
    }
}

impl Step {
    /// Applies a constant step to a numeric pose (the joint step is the caller's).
    fn apply(&self, pose: &mut Pose<f64>) {
        match *self {
            Step::Rotate { axis, angle } => {
                pose.rotation = rotation(axis, angle.cos, angle.sin).right_multiply(&pose.rotation)
            }
            Step::Translate(v) => pose.position = pose.position + pose.rotation.mul_vec(Vec3::from_array(v)),
            Step::TranslateSome { v, present } => {
                let part = |j: usize| if present[j] { v[j] } else { 0.0 };
                pose.position = pose.position + pose.rotation.mul_vec(Vec3::new(part(0), part(1), part(2)));
            }
            Step::Joint => unreachable!("joint steps are applied by the caller"),
        }
    }
}

fn rotation(axis: Axis, cos: f64, sin: f64) -> Rotation<f64> {
    Rotation { axis, cos, sin }
}

/// The numeric poses of one configuration, in the coordinates of the base steps' start.
pub(crate) struct Walk {
    /// Joint axes: (direction, a point on it), base to tip.
    pub axes: Vec<(Vec3<f64>, Vec3<f64>)>,
    /// Link frames 1..n.
    pub frames: Vec<Pose<f64>>,
    /// The tool frame.
    pub tool: Pose<f64>,
}

impl FramedRobot {
    /// Every number and structural choice of the framed robot as words (the
    /// numbers by their bits), for telling assignments apart.
    pub(crate) fn fingerprint(&self) -> Vec<u64> {
        let mut out = Vec::new();
        let steps = |out: &mut Vec<u64>, steps: &[Step]| {
            for step in steps {
                match *step {
                    Step::Rotate { axis, angle } => out.extend([
                        1,
                        axis.index() as u64,
                        angle.rad.to_bits(),
                        angle.cos.to_bits(),
                        angle.sin.to_bits(),
                    ]),
                    Step::Translate(v) => out.extend([2].into_iter().chain(v.map(f64::to_bits))),
                    Step::TranslateSome { v, present } => {
                        out.extend([3].into_iter().chain(v.map(f64::to_bits)).chain(present.map(u64::from)))
                    }
                    Step::Joint => out.push(4),
                }
            }
            out.push(0);
        };
        let inertial = |out: &mut Vec<u64>, i: &Inertial| {
            out.push(i.mass.to_bits());
            out.extend(i.com.map(f64::to_bits));
            out.extend(i.inertia.concat().into_iter().map(f64::to_bits));
        };
        out.extend(self.gravity.map(f64::to_bits));
        steps(&mut out, &self.base);
        for link in &self.links {
            out.extend([
                u64::from(link.kind == JointKind::Prismatic),
                link.offset.to_bits(),
                link.viscous.to_bits(),
            ]);
            steps(&mut out, &link.steps);
            inertial(&mut out, &link.inertial);
            inertial(&mut out, &link.file_inertial);
            out.extend(link.file_frame.rotation.rows().concat().into_iter().map(f64::to_bits));
            out.extend(link.file_frame.position.to_array().map(f64::to_bits));
        }
        steps(&mut out, &self.tool);
        out
    }

    /// Walks the steps at joint values `q` (the same operations, in the same
    /// order, as the recursions' kinematics with `f64`).
    pub(crate) fn walk(&self, q: &[f64]) -> Walk {
        let mut pose = Pose::identity();
        for step in &self.base {
            step.apply(&mut pose);
        }
        let mut axes = Vec::with_capacity(self.dof());
        let mut frames = Vec::with_capacity(self.dof());
        for (link, &qi) in self.links.iter().zip(q) {
            for step in &link.steps {
                if let Step::Joint = step {
                    let axis = pose.rotation.col(Axis::Z);
                    axes.push((axis, pose.position));
                    match link.kind {
                        JointKind::Revolute => {
                            let (sin, cos) = (qi + link.offset).sin_cos();
                            pose.rotation = rotation(Axis::Z, cos, sin).right_multiply(&pose.rotation);
                        }
                        JointKind::Prismatic => pose.position = pose.position + axis * (qi + link.offset),
                    }
                } else {
                    step.apply(&mut pose);
                }
            }
            frames.push(pose);
        }
        for step in &self.tool {
            step.apply(&mut pose);
        }
        Walk {
            axes,
            frames,
            tool: pose,
        }
    }
}

fn some(v: [f64; 3], present: [bool; 3]) -> Step {
    Step::TranslateSome { v, present }
}

fn is_quarter_multiple(a: Angle) -> bool {
    (a.cos == 0.0 || a.sin == 0.0) && a.rad != 0.0
}

/// Appends a rotation unless it is the identity.
fn push_rotate(steps: &mut Vec<Step>, axis: Axis, angle: Angle) {
    if !(angle.cos == 1.0 && angle.sin == 0.0) {
        steps.push(Step::Rotate { axis, angle });
    }
}

/// Appends a translation unless it is zero, merging it with a preceding one.
fn push_translate(steps: &mut Vec<Step>, v: [f64; 3]) {
    if v == [0.0; 3] {
        return;
    }
    if let Some(Step::Translate(prev)) = steps.last_mut() {
        for k in 0..3 {
            prev[k] += v[k];
        }
    } else {
        steps.push(Step::Translate(v));
    }
}

/// `Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll)` as steps.
fn transform_steps(t: &Transform) -> Vec<Step> {
    let mut steps = Vec::new();
    push_translate(&mut steps, t.xyz);
    let [roll, pitch, yaw] = t.rpy;
    push_rotate(&mut steps, Axis::Z, yaw);
    push_rotate(&mut steps, Axis::Y, pitch);
    push_rotate(&mut steps, Axis::X, roll);
    steps
}
