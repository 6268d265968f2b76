//! The comments that head the blocks of a generated function body.

use crate::scalar::{Coordinates, LinkPart, Section};

/// A block of a body: the batched sines and cosines, or a recursion's section.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Block {
    /// The one call of the module's `sin_cos`.
    Trig,
    /// A section of the recursions.
    Section(Section),
}

/// The comment over the batched `sin_cos` call.
pub(crate) const TRIG: &str = "sin and cos of the joint angles";

/// The comment over a section's block; `joints` names the links.
pub(crate) fn label(section: Section, joints: &[String]) -> String {
    let link = |i: usize| format!("link {} ({})", i + 1, joints[i]);
    match section {
        Section::Base => "base".to_string(),
        Section::BaseWalkedBack(_) => "base, walked back".to_string(),
        Section::Link { link: i, part } => {
            let what = match part {
                LinkPart::Frame(Coordinates::World | Coordinates::LinkFrame(_)) => "frame",
                LinkPart::FrameWalkedBack(_) => "frame, walked back",
                LinkPart::JacobianColumn => "Jacobian column",
                LinkPart::ForwardRecursion => "forward recursion",
                LinkPart::BackwardRecursion => "backward recursion",
                LinkPart::CompositeInertia => "composite inertia",
                LinkPart::ForwardDynamics => "forward dynamics",
                LinkPart::JointTorque => "joint torque",
            };
            format!("{}: {what}", link(i))
        }
        Section::Tool(_) => "tool frame".to_string(),
        Section::TipWrenchIntoTool => "tip wrench into the tool frame".to_string(),
        Section::VelocityTerms => "velocity terms".to_string(),
        Section::JdotQdot => "Jdot qdot".to_string(),
        Section::IntoWorld => "into world coordinates".to_string(),
        Section::ToolPoseFromHalves { frame } => {
            format!("tool pose = pose of frame {frame} * tool pose in frame {frame}")
        }
    }
}
