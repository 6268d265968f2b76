//! What the leaves of a recorded graph stand for: an element of one of the
//! generated function's inputs, or a runtime parameter of the model.

use std::collections::HashMap;

use super::pair::{Arm, Signal};
use crate::recursions::Quantity;
use crate::symbolic::{Expr, LeafId};

/// An argument of a generated function.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) enum Arg {
    /// Joint positions `q`.
    Q,
    /// Joint velocities `qd`.
    Qd,
    /// Joint accelerations `qdd`.
    Qdd,
    /// Tip wrench `[fx, fy, fz, nx, ny, nz]`.
    Wrench,
    /// A control cycle's desired motion of the tool.
    Target,
    /// A control cycle's gains.
    Gains,
    /// A control cycle's damping of the singularity-robust inverse (read by
    /// its numeric solve, never by a leaf).
    Damping,
    /// One arm's signals, of a master-slave pair.
    Arm(Arm),
    /// A pair's law's gains (runtime gains).
    LawGains,
}

impl Arg {
    /// The argument's name in generated code.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Arg::Q => "q",
            Arg::Qd => "qd",
            Arg::Qdd => "qdd",
            Arg::Wrench => "wrench",
            Arg::Target => "target",
            Arg::Gains => "gains",
            Arg::Damping => "damping",
            Arg::Arm(arm) => arm.name(),
            Arg::LawGains => "gains",
        }
    }
}

/// What an input leaf reads: an element of an argument, or of the solution
/// of a control cycle's numeric solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) enum Input {
    /// `q[i]`.
    Q,
    /// `qd[i]`.
    Qd,
    /// `qdd[i]`.
    Qdd,
    /// `wrench[i]`.
    Wrench,
    /// `target.position[i]`.
    TargetPosition,
    /// `target.rotation[(i / 3, i % 3)]`.
    TargetRotation,
    /// `target.velocity[i]`.
    TargetVelocity,
    /// `target.acceleration[i]`.
    TargetAcceleration,
    /// `gains.k1[i]`.
    K1,
    /// `gains.k2[i]`.
    K2,
    /// `solution.x[i]`: the joint accelerations a control cycle solved for.
    Solution,
    /// `block_<k + 1>.x[i]` (`<arm>_block_<k + 1>` in a pair): the unknowns
    /// of diagonal block `k` of a block-triangular solve.
    Block(Option<Arm>, usize),
    /// `block_<i + 1>.det`: the magnitude of block `i`'s determinant.
    BlockDet(Option<Arm>),
    /// `<arm>.<signal>[i]`: a signal of one arm of a master-slave pair.
    Signal(Arm, Signal),
    /// `<arm>_solution.x[i]`: one arm's joint accelerations a pair's
    /// controller solved for.
    ArmSolution(Arm),
    /// `gains.<name>[i]`: a pair's law's gain (runtime gains).
    LawGain(&'static str),
}

impl Input {
    /// The argument it is read from (`None`: a value the body computes).
    pub(crate) fn arg(self) -> Option<Arg> {
        match self {
            Input::Q => Some(Arg::Q),
            Input::Qd => Some(Arg::Qd),
            Input::Qdd => Some(Arg::Qdd),
            Input::Wrench => Some(Arg::Wrench),
            Input::TargetPosition | Input::TargetRotation | Input::TargetVelocity | Input::TargetAcceleration => {
                Some(Arg::Target)
            }
            Input::K1 | Input::K2 => Some(Arg::Gains),
            Input::Signal(arm, _) => Some(Arg::Arm(arm)),
            Input::LawGain(_) => Some(Arg::LawGains),
            Input::Solution | Input::Block(..) | Input::BlockDet(_) | Input::ArmSolution(_) => None,
        }
    }
}

/// What a leaf stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) enum Leaf {
    /// Element `index` of an input.
    Input(Input, usize),
    /// A constant of the model that is a field of `Params`.
    Param(Quantity),
    /// A constant of one arm of a pair that is a field of its `Params`.
    ArmParam(Arm, Quantity),
}

/// The leaves of one recording, numbered in the order they were first used.
#[derive(Clone, Debug, Default)]
pub(crate) struct Leaves {
    table: Vec<Leaf>,
    index: HashMap<Leaf, LeafId>,
}

impl Leaves {
    /// The leaf as an expression of the current recording.
    pub(crate) fn expr(&mut self, leaf: Leaf) -> Expr {
        let next = LeafId(self.table.len() as u32);
        let id = *self.index.entry(leaf).or_insert(next);
        if id == next {
            self.table.push(leaf);
        }
        Expr::leaf(id)
    }

    /// The elements `0..len` of an input.
    pub(crate) fn inputs(&mut self, input: Input, len: usize) -> Vec<Expr> {
        (0..len).map(|i| self.expr(Leaf::Input(input, i))).collect()
    }

    /// What leaf `id` stands for.
    pub(crate) fn get(&self, id: LeafId) -> Leaf {
        self.table[id.0 as usize]
    }

    /// Whether leaf `id` is a runtime parameter.
    pub(crate) fn is_param(&self, id: LeafId) -> bool {
        matches!(self.get(id), Leaf::Param(_) | Leaf::ArmParam(..))
    }
}
