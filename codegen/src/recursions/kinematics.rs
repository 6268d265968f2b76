//! Direct kinematics (7.11)-(7.13): the link frames and the tool pose in the world.
//!
//! The thesis accumulates `0A_i = 0A_{i-1} i-1A_i` (7.11) and sums the relative
//! positions `0p_i* = 0A_i ip_i*` (7.12, 7.13). Here the same products are taken
//! step by step along each link's elementary transform: a constant rotation
//! right-multiplies the orientation, a translation `v` adds `rot_0_i v` to the
//! origin. With the D-H steps this is exactly (7.11)-(7.12).

use super::{Model, ModelStep, Pose};
use crate::model::JointKind;
use crate::scalar::{Coordinates, LinkPart, Scalar, Section};
use crate::spatial::{Axis, Mat3, Rotation, Vec3};

/// A joint axis in world coordinates.
#[derive(Clone, Copy, Debug)]
pub struct JointAxis<S> {
    /// Unit direction of the axis (the thesis's 0z_{i-1}).
    pub axis: Vec3<S>,
    /// A point on the axis (where the joint step is taken).
    pub point: Vec3<S>,
}

/// Every frame of one configuration.
#[derive(Clone, Debug)]
pub struct Kinematics<S> {
    /// Joint axes, base to tip.
    pub axes: Vec<JointAxis<S>>,
    /// Link frames 1..n (index 0 is frame 1).
    pub frames: Vec<Pose<S>>,
    /// The tool frame.
    pub tool: Pose<S>,
}

/// Applies one constant step to a pose.
pub(crate) fn apply_step<S: Scalar>(pose: &mut Pose<S>, step: &ModelStep<S>) {
    match step {
        ModelStep::Rotate(r) => pose.rotation = r.right_multiply(&pose.rotation),
        ModelStep::Translate(v) => pose.position = pose.position + pose.rotation.mul_vec(*v),
        ModelStep::Joint => unreachable!("joint steps are applied by the caller"),
    }
}

/// sin/cos of a revolute joint's angle `q + offset` as a rotation about z.
pub(crate) fn joint_rotation<S: Scalar>(q: S, offset: S) -> Rotation<S> {
    let (sin, cos) = (q + offset).sin_cos();
    Rotation {
        axis: Axis::Z,
        cos,
        sin,
    }
}

/// The link frames, joint axes and tool pose at `q`.
pub fn kinematics<S: Scalar>(model: &Model<S>, q: &[S]) -> Kinematics<S> {
    assert_eq!(q.len(), model.dof(), "q has the wrong length");
    let mut pose = Pose {
        rotation: Mat3::identity(),
        position: Vec3::zero(),
    };
    S::section(Section::Base);
    for step in &model.base {
        apply_step(&mut pose, step);
    }
    let mut axes = Vec::with_capacity(model.dof());
    let mut frames = Vec::with_capacity(model.dof());
    for (i, (link, &qi)) in model.links.iter().zip(q).enumerate() {
        S::section(Section::Link {
            link: i,
            part: LinkPart::Frame(Coordinates::World),
        });
        for step in &link.steps {
            if let ModelStep::Joint = step {
                let axis = pose.rotation.col(Axis::Z);
                axes.push(JointAxis {
                    axis,
                    point: pose.position,
                });
                match link.kind {
                    JointKind::Revolute => {
                        pose.rotation = joint_rotation(qi, link.offset).right_multiply(&pose.rotation)
                    }
                    JointKind::Prismatic => pose.position = pose.position + axis * (qi + link.offset),
                }
            } else {
                apply_step(&mut pose, step);
            }
        }
        frames.push(pose);
    }
    S::section(Section::Tool(Coordinates::World));
    for step in &model.tool {
        apply_step(&mut pose, step);
    }
    Kinematics {
        axes,
        frames,
        tool: pose,
    }
}

/// Pose of the tool frame in the world.
pub fn forward_kinematics<S: Scalar>(model: &Model<S>, q: &[S]) -> Pose<S> {
    kinematics(model, q).tool
}

/// The frames of one configuration expressed in link frame `j` (0..=n) instead
/// of the world, and the rotation that takes frame-`j` coordinates to world ones.
///
/// Links after `j` are walked forward from frame `j`; links up to `j` are
/// walked backward (each step undone) from frame `j`, then the base. Quantities
/// such as the Jacobian are often far cheaper in a middle frame (Renaud; Khalil
/// and Kleinfinger), and a 6-vector result costs only a rotation to bring back.
pub fn kinematics_in_frame<S: Scalar>(model: &Model<S>, q: &[S], j: usize) -> (Kinematics<S>, Mat3<S>) {
    let n = model.dof();
    assert!(j <= n && q.len() == n, "frame index or q out of range");
    let identity = Pose {
        rotation: Mat3::identity(),
        position: Vec3::zero(),
    };
    let mut axes = vec![None; n];
    let mut frames = vec![None; n];
    // Backward from frame j: undo link j's steps (its index j - 1), then the earlier links.
    let mut pose = identity;
    for i in (0..j).rev() {
        let link = &model.links[i];
        frames[i] = Some(pose);
        S::section(Section::Link {
            link: i,
            part: LinkPart::FrameWalkedBack(Coordinates::LinkFrame(j)),
        });
        for step in link.steps.iter().rev() {
            match step {
                ModelStep::Rotate(r) => pose.rotation = inverse(r).right_multiply(&pose.rotation),
                ModelStep::Translate(v) => pose.position = pose.position - pose.rotation.mul_vec(*v),
                ModelStep::Joint => {
                    let axis = pose.rotation.col(Axis::Z);
                    match link.kind {
                        JointKind::Revolute => {
                            // The axis passes through the current origin, before and after the rotation.
                            axes[i] = Some(JointAxis {
                                axis,
                                point: pose.position,
                            });
                            pose.rotation = inverse(&joint_rotation(q[i], link.offset)).right_multiply(&pose.rotation);
                        }
                        JointKind::Prismatic => {
                            pose.position = pose.position - axis * (q[i] + link.offset);
                            axes[i] = Some(JointAxis {
                                axis,
                                point: pose.position,
                            });
                        }
                    }
                }
            }
        }
    }
    // frame 0 reached; undo the base to find the world's orientation in frame j.
    S::section(Section::BaseWalkedBack(Coordinates::LinkFrame(j)));
    for step in model.base.iter().rev() {
        match step {
            ModelStep::Rotate(r) => pose.rotation = inverse(r).right_multiply(&pose.rotation),
            ModelStep::Translate(v) => pose.position = pose.position - pose.rotation.mul_vec(*v),
            ModelStep::Joint => unreachable!("the base has no joint"),
        }
    }
    let world_in_j = pose.rotation;
    // Forward from frame j.
    let mut pose = identity;
    for (i, link) in model.links.iter().enumerate().skip(j) {
        S::section(Section::Link {
            link: i,
            part: LinkPart::Frame(Coordinates::LinkFrame(j)),
        });
        for step in &link.steps {
            if let ModelStep::Joint = step {
                let axis = pose.rotation.col(Axis::Z);
                axes[i] = Some(JointAxis {
                    axis,
                    point: pose.position,
                });
                match link.kind {
                    JointKind::Revolute => {
                        pose.rotation = joint_rotation(q[i], link.offset).right_multiply(&pose.rotation)
                    }
                    JointKind::Prismatic => pose.position = pose.position + axis * (q[i] + link.offset),
                }
            } else {
                apply_step(&mut pose, step);
            }
        }
        frames[i] = Some(pose);
    }
    S::section(Section::Tool(Coordinates::LinkFrame(j)));
    for step in &model.tool {
        apply_step(&mut pose, step);
    }
    let kin = Kinematics {
        axes: axes.into_iter().map(|a| a.expect("every axis visited")).collect(),
        frames: frames.into_iter().map(|f| f.expect("every frame visited")).collect(),
        tool: pose,
    };
    // Columns of world_in_j are the world axes in frame j; its transpose maps frame-j coordinates to world.
    let rows = world_in_j.rows();
    (kin, Mat3::from_rows([0, 1, 2].map(|r| [0, 1, 2].map(|c| rows[c][r]))))
}

fn inverse<S: Scalar>(r: &Rotation<S>) -> Rotation<S> {
    Rotation {
        axis: r.axis,
        cos: r.cos,
        sin: -r.sin,
    }
}
