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
    #[inline]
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

impl Node {
    /// A 64-bit hash of the node (Fibonacci hashing of its two words).
    #[inline]
    pub(crate) fn hash64(&self) -> u64 {
        let (tag, operands) = self.key();
        let h = (operands ^ (tag << 59)).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        h ^ (h >> 29)
    }
}

impl Hash for Node {
    fn hash<H: Hasher>(&self, state: &mut H) {
        state.write_u64(self.hash64());
    }
}

/// A multiply-rotate hasher for small keys the graph makes itself (its
/// sections), which need no protection against chosen collisions.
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
        // The multiplier of rustc's FxHasher; the shift spreads high bits down.
        self.0 = (self.0.rotate_left(5) ^ word).wrapping_mul(0xf135_7aea_2e62_a9c5);
        self.0 ^= self.0 >> 29;
    }
}

/// The hash-consing table: each node's id, found by linear probing from the
/// node's hash, with the nodes themselves held by the graph (a slot holds only
/// an id). Every entry's probe path passes only entries of older nodes (they
/// are inserted in id order), so the newest nodes can be removed by emptying
/// their slots, newest first, without breaking any other entry's path: that is
/// how a truncated graph forgets them. (This table, not a general hash map,
/// because hashing and probing are most of what recording costs.)
#[derive(Clone, Debug)]
pub(crate) struct Memo {
    slots: Vec<u32>,
    /// Entries (the number of nodes).
    used: usize,
}

const EMPTY: u32 = u32::MAX;

impl Default for Memo {
    fn default() -> Memo {
        Memo::with_capacity(1 << 10)
    }
}

impl Memo {
    /// A table for about `n` nodes.
    pub(crate) fn with_capacity(n: usize) -> Memo {
        Memo {
            slots: vec![EMPTY; (2 * n).next_power_of_two().max(16)],
            used: 0,
        }
    }

    #[inline]
    fn home(&self, node: &Node) -> usize {
        let bits = self.slots.len().trailing_zeros();
        (node.hash64().wrapping_mul(0x9E37_79B9_7F4A_7C15) >> (64 - bits)) as usize
    }

    /// The id of `node` among `nodes`, else the id it gets (`nodes.len()`),
    /// entered in the table; `true` if it is new.
    #[inline]
    pub(crate) fn intern(&mut self, nodes: &[Node], node: Node) -> (Id, bool) {
        let mask = self.slots.len() - 1;
        let mut i = self.home(&node);
        loop {
            let id = self.slots[i];
            if id == EMPTY {
                break;
            }
            if nodes[id as usize] == node {
                return (Id(id), false);
            }
            i = (i + 1) & mask;
        }
        let next = u32::try_from(nodes.len()).expect("fewer than 2^32 nodes");
        self.slots[i] = next;
        self.used += 1;
        if 2 * self.used > self.slots.len() {
            self.grow(nodes, node);
        }
        (Id(next), true)
    }

    /// Removes the entries of `removed`, the newest nodes (ids `first..`), newest first.
    pub(crate) fn remove_newest(&mut self, first: usize, removed: &[Node]) {
        let mask = self.slots.len() - 1;
        for (k, node) in removed.iter().enumerate().rev() {
            let id = (first + k) as u32;
            let mut i = self.home(node);
            while self.slots[i] != id {
                i = (i + 1) & mask;
            }
            self.slots[i] = EMPTY;
            self.used -= 1;
        }
    }

    /// Twice the slots, refilled in id order from the nodes (and the one being added).
    #[cold]
    fn grow(&mut self, nodes: &[Node], adding: Node) {
        *self = Memo {
            slots: vec![EMPTY; 2 * self.slots.len()],
            used: 0,
        };
        let mask = self.slots.len() - 1;
        for (id, node) in nodes.iter().chain([&adding]).enumerate() {
            let mut i = self.home(node);
            while self.slots[i] != EMPTY {
                i = (i + 1) & mask;
            }
            self.slots[i] = id as u32;
            self.used += 1;
        }
    }
}
