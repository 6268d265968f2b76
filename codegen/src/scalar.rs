//! The narrow scalar algebra every recursion is written against, and the
//! labels of the blocks a recursion's work falls into.
//!
//! Each recursion is generic over `S: Scalar`. Run with `f64` it is the
//! reference ("the generic recursion"); run with the symbolic expression type
//! it records a graph that is folded, counted and emitted. The trait is
//! deliberately small: the four arithmetic operators, negation, constants,
//! sin/cos and sqrt. There is no comparison, so a recursion cannot branch on a
//! value and both interpretations always follow the same path.
//!
//! [`Scalar::section`] is the one hook recording needs: a recursion announces
//! which block of its work (a link's forward recursion, a Jacobian column)
//! the operations that follow belong to. With `f64` it does nothing; the
//! symbolic scalar labels the nodes it creates, and the emitted code heads
//! each block with a comment.

use std::fmt::Debug;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A real number as the recursions see it.
///
/// Implemented by `f64`. Values are assumed finite: folding rules such as
/// `x * 0 = 0` are exact over the reals, not over IEEE NaN and infinity.
pub trait Scalar:
    Copy + Debug + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    /// A numeric constant.
    fn constant(value: f64) -> Self;

    /// `(sin x, cos x)`, computed together (one pair per angle).
    fn sin_cos(self) -> (Self, Self);

    /// Square root.
    fn sqrt(self) -> Self;

    /// The constant 0.
    fn zero() -> Self {
        Self::constant(0.0)
    }

    /// The constant 1.
    fn one() -> Self {
        Self::constant(1.0)
    }

    /// The operations from here on belong to `section` (a no-op unless the
    /// scalar records).
    fn section(section: Section) {
        let _ = section;
    }
}

impl Scalar for f64 {
    fn constant(value: f64) -> Self {
        value
    }

    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
    }

    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
}

/// Coordinates a pass of the kinematics works in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Coordinates {
    /// The world frame.
    World,
    /// Link frame `j` (0 is the base link's frame).
    LinkFrame(usize),
}

/// What part of one link's work a block is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum LinkPart {
    /// The link's frame (pose), walked forward from the previous link's.
    Frame(Coordinates),
    /// The previous link's frame, found by undoing this link's steps.
    FrameWalkedBack(Coordinates),
    /// Its column of the Jacobian.
    JacobianColumn,
    /// Luh's forward recursion: the link's motion and inertial wrench.
    ForwardRecursion,
    /// Luh's backward recursion: the wrench carried to the joint, its torque.
    BackwardRecursion,
    /// The composite inertia of this link and those beyond it.
    CompositeInertia,
    /// The unified algorithm's forward part (7.40)-(7.51).
    ForwardDynamics,
    /// The unified algorithm's backward part (7.59)-(7.61).
    JointTorque,
}

/// The block a recursion's operations belong to: the comment heading the
/// block in generated code, and the unit within which the emitter inlines
/// single-use values and the factoring pass groups sums.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Section {
    /// The constant steps from the world to link frame 0.
    Base,
    /// The base steps undone, from link frame 0 back to the world.
    BaseWalkedBack(Coordinates),
    /// Link `link` (0-based).
    Link {
        /// The link.
        link: usize,
        /// Which part of its work.
        part: LinkPart,
    },
    /// The constant steps from the last link frame to the tool frame.
    Tool(Coordinates),
    /// The tip wrench carried into the tool frame (Luh's recursion).
    TipWrenchIntoTool,
    /// The rate terms shared by the tip velocity, Jdot qdot and the dynamics (7.17)-(7.24).
    VelocityTerms,
    /// Jdot qdot (7.21)-(7.22).
    JdotQdot,
    /// A result computed in a link frame, rotated into the world.
    IntoWorld,
    /// The tool pose from the pose of link frame `frame` and the tool pose in that frame.
    ToolPoseFromHalves {
        /// The link frame where the two halves meet.
        frame: usize,
    },
    /// A control cycle's error: position difference and orientation error (7.9)-(7.10).
    OrientationError,
    /// A control cycle's adjusted acceleration (7.4) and the right-hand side of (7.8).
    AdjustedAcceleration,
    /// A control cycle's solve of (7.8) by blocks: the right-hand sides of the
    /// later blocks less the columns already solved, and `|det J|`.
    SolveByBlocks,
    /// A bilateral law's algebra: both arms' signals into references.
    BilateralLaw,
    /// A bilateral law's inverse dynamics calls.
    BilateralTorques,
}
