//! The comments that head the blocks of a generated function body.

use crate::scalar::{Coordinates, LinkPart, Section};

/// A block of a body: the batched sines and cosines, or a recursion's section.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Block {
    /// The one call of the module's `sin_cos`.
    Trig,
    /// A section of the recursions.
    Section(Section),
    /// A control cycle's numeric solve.
    Solve,
}

/// The comment over the batched `sin_cos` call.
pub(crate) const TRIG: &str = "sin and cos of the joint angles";

/// The comment over the sines and cosines a `_trig` function reads from its arguments.
pub(crate) const TRIG_INPUTS: &str = "sin and cos of the joint angles, as given";

/// The comment over a control cycle's numeric solve.
pub(crate) const SOLVE: &str = "the numeric solve of (7.8): J qdd = rhs on the task rows";

/// The comment over a section's block; `joints` names the links. Where the
/// same link's work is done in two passes (the tool pose in two halves, the
/// rates in a link frame beside the world's), the label says which.
pub(crate) fn label(section: Section, joints: &[String]) -> String {
    let link = |i: usize| format!("link {} ({})", i + 1, joints[i]);
    let coordinates = |c: Coordinates| match c {
        Coordinates::World => "world coordinates".to_string(),
        Coordinates::LinkFrame(j) => format!("link frame {j} coordinates"),
    };
    match section {
        Section::Base => "base".to_string(),
        Section::BaseWalkedBack(c) => format!("base steps undone: the world's axes in {}", coordinates(c)),
        Section::Link { link: i, part } => {
            let what = match part {
                LinkPart::Frame(c) => format!("frame, in {}", coordinates(c)),
                LinkPart::FrameWalkedBack(c) => format!("steps undone, in {}", coordinates(c)),
                LinkPart::JacobianColumn => "Jacobian column".to_string(),
                LinkPart::ForwardRecursion => "forward recursion".to_string(),
                LinkPart::BackwardRecursion => "backward recursion".to_string(),
                LinkPart::CompositeInertia => "composite inertia".to_string(),
                LinkPart::ForwardDynamics => "forward dynamics".to_string(),
                LinkPart::JointTorque => "joint torque".to_string(),
            };
            format!("{}: {what}", link(i))
        }
        Section::Tool(c) => format!("tool frame, in {}", coordinates(c)),
        Section::TipWrenchIntoTool => "tip wrench into the tool frame".to_string(),
        Section::VelocityTerms => "velocity terms".to_string(),
        Section::JdotQdot => "Jdot qdot".to_string(),
        Section::IntoWorld => "into world coordinates".to_string(),
        Section::OrientationError => "error: position difference, orientation error (7.9)-(7.10)".to_string(),
        Section::AdjustedAcceleration => "adjusted acceleration (7.4) and the right-hand side of (7.8)".to_string(),
        Section::SolveByBlocks => {
            "(7.8) by blocks: the next block's right-hand side less the joints solved; |det J|".to_string()
        }
        Section::BilateralLaw => "the bilateral law: both arms' signals into references".to_string(),
        Section::BilateralTorques => "the bilateral law: inverse dynamics at the reference".to_string(),
        Section::ToolPoseFromHalves { frame } => {
            format!("tool pose = link frame {frame} (first half) * tool pose in link frame {frame} (second half)")
        }
    }
}
