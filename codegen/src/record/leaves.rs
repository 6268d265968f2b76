//! What the leaves of a recorded graph stand for: an element of one of the
//! generated function's arguments, or a runtime parameter of the model.

use std::collections::HashMap;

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
}

impl Arg {
    /// The argument's name in generated code.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Arg::Q => "q",
            Arg::Qd => "qd",
            Arg::Qdd => "qdd",
            Arg::Wrench => "wrench",
        }
    }

    /// Whether the argument has one element per joint (else it has six).
    pub(crate) fn per_joint(self) -> bool {
        !matches!(self, Arg::Wrench)
    }
}

/// What a leaf stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) enum Leaf {
    /// Element `index` of argument `arg`.
    Input(Arg, usize),
    /// A constant of the model that is a field of `Params`.
    Param(Quantity),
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

    /// The elements `0..len` of an argument.
    pub(crate) fn inputs(&mut self, arg: Arg, len: usize) -> Vec<Expr> {
        (0..len).map(|i| self.expr(Leaf::Input(arg, i))).collect()
    }

    /// What leaf `id` stands for.
    pub(crate) fn get(&self, id: LeafId) -> Leaf {
        self.table[id.0 as usize]
    }

    /// Whether leaf `id` is a runtime parameter.
    pub(crate) fn is_param(&self, id: LeafId) -> bool {
        matches!(self.get(id), Leaf::Param(_))
    }
}
