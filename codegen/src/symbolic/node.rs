//! The nodes of the expression graph.

use std::hash::{Hash, Hasher};

/// Index of a node in its [`Graph`](super::Graph). Children always have smaller
/// ids than their parents, so id order is a topological order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Id(pub u32);

impl Id {
    /// As an index into the node list.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// An opaque leaf: an input element or a runtime parameter. What it stands for
/// is the recording's business (its table of leaves), not the graph's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct LeafId(pub u32);

/// One node. Constants are stored as the bits of a finite, non-negative `f64`
/// (`-0.0` is normalised to `0.0`; a negative constant is `Neg(Const)`), so the
/// bits are a valid hash key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Node {
    /// A non-negative constant.
    Const(u64),
    /// A leaf: an input element or a runtime parameter.
    Leaf(LeafId),
    /// `a + b`
    Add(Id, Id),
    /// `a - b`
    Sub(Id, Id),
    /// `a * b`
    Mul(Id, Id),
    /// `a / b`
    Div(Id, Id),
    /// `-a`
    Neg(Id),
    /// `sin a`
    Sin(Id),
    /// `cos a`
    Cos(Id),
    /// `sqrt a`
    Sqrt(Id),
}

impl Node {
    /// The node's children.
    pub fn children(&self) -> impl Iterator<Item = Id> {
        let (a, b) = match *self {
            Node::Const(_) | Node::Leaf(_) => (None, None),
            Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) => (Some(a), Some(b)),
            Node::Neg(a) | Node::Sin(a) | Node::Cos(a) | Node::Sqrt(a) => (Some(a), None),
        };
        a.into_iter().chain(b)
    }

    /// Whether this is a leaf (constant, input or parameter).
    pub fn is_leaf(&self) -> bool {
        matches!(self, Node::Const(_) | Node::Leaf(_))
    }

    /// The node as two words: a tag and its operands.
    fn key(&self) -> (u64, u64) {
        let pair = |a: Id, b: Id| (u64::from(a.0) << 32) | u64::from(b.0);
        match *self {
            Node::Const(bits) => (0, bits),
            Node::Leaf(k) => (1, u64::from(k.0)),
            Node::Add(a, b) => (2, pair(a, b)),
            Node::Sub(a, b) => (3, pair(a, b)),
            Node::Mul(a, b) => (4, pair(a, b)),
            Node::Div(a, b) => (5, pair(a, b)),
            Node::Neg(a) => (6, u64::from(a.0)),
            Node::Sin(a) => (7, u64::from(a.0)),
            Node::Cos(a) => (8, u64::from(a.0)),
            Node::Sqrt(a) => (9, u64::from(a.0)),
        }
    }
}

impl Hash for Node {
    fn hash<H: Hasher>(&self, state: &mut H) {
        let (tag, operands) = self.key();
        state.write_u64(operands ^ (tag << 59));
    }
}

/// A multiply-rotate hasher for the graph's memo table (the keys are small
/// integers the graph made itself, so no protection against chosen collisions
/// is needed; SipHash cost half of the generation time).
#[derive(Clone, Copy, Default)]
pub(crate) struct NodeHasher(u64);

impl Hasher for NodeHasher {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }

    fn write_u64(&mut self, word: u64) {
        // The multiplier of rustc's FxHasher; the rotation spreads high bits down.
        self.0 = (self.0.rotate_left(5) ^ word).wrapping_mul(0xf135_7aea_2e62_a9c5);
        self.0 ^= self.0 >> 29;
    }
}
