//! The append-only, hash-consed expression graph and its smart constructors.
//! The graph knows expressions and opaque leaves only ([`LeafId`]); what a
//! leaf stands for belongs to the recording.
//!
//! Every node is simplified before it is interned, by directional rules that
//! never make an expression more expensive (in the spirit of Cranelift's
//! mid-end). Interning structurally equal nodes once is the common
//! subexpression elimination. Commutative operands are put in a canonical order
//! (non-constants by id, constants last), so `a*b` and `b*a` are one node.
//!
//! Semantics: inputs are finite reals. `x * 0 = 0` and `x - x = 0` are exact over
//! the reals, not over IEEE NaN and infinity; generated code is compared with
//! the generic recursion with a tolerance.

use std::collections::HashMap;
use std::hash::BuildHasherDefault;

use super::node::{Id, LeafId, Memo, Node, NodeHasher};
use crate::scalar::Section;
use crate::spatial::exact_sin_cos;

/// How far a graph had grown: [`Graph::truncate`] goes back there.
#[derive(Clone, Copy, Debug)]
pub struct Mark {
    nodes: usize,
    sections: usize,
    current: u32,
}

/// An append-only arena of nodes with a memo table.
#[derive(Clone, Debug, Default)]
pub struct Graph {
    nodes: Vec<Node>,
    memo: Memo,
    /// For each node, the index (into `sections`) of the section that was
    /// current when it was created.
    section_of: Vec<u32>,
    /// `None` first: before any section.
    sections: Vec<Option<Section>>,
    section_index: HashMap<Section, u32, BuildHasherDefault<NodeHasher>>,
    current: u32,
    /// The nodes of the constants 0 and 1, once made (checked on use: after a
    /// truncation the id may be gone or name another node).
    units: [Option<Id>; 2],
}

impl Graph {
    /// An empty graph.
    pub fn new() -> Graph {
        Graph::with_capacity(1 << 12)
    }

    /// An empty graph with room for about `n` nodes.
    pub fn with_capacity(n: usize) -> Graph {
        Graph {
            nodes: Vec::with_capacity(n),
            section_of: Vec::with_capacity(n),
            sections: vec![None],
            memo: Memo::with_capacity(n),
            ..Graph::default()
        }
    }

    /// The node with id `id`.
    pub fn node(&self, id: Id) -> Node {
        self.nodes[id.index()]
    }

    /// All nodes, in id (topological) order.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The graph's present extent, to [`truncate`](Graph::truncate) back to.
    pub fn mark(&self) -> Mark {
        Mark {
            nodes: self.nodes.len(),
            sections: self.sections.len(),
            current: self.current,
        }
    }

    /// Forgets every node and section created since `mark`: the graph is then
    /// exactly what it was there (a graph is append-only, so this is the only
    /// way back), and what is recorded next gets the ids a fresh recording
    /// of the same operations would give.
    pub fn truncate(&mut self, mark: Mark) {
        self.memo.remove_newest(mark.nodes, &self.nodes[mark.nodes..]);
        self.nodes.truncate(mark.nodes);
        self.section_of.truncate(mark.nodes);
        for s in self.sections.drain(mark.sections..).flatten() {
            self.section_index.remove(&s);
        }
        self.current = mark.current;
    }

    /// The section a node was created in (`None` before any section).
    pub fn section(&self, id: Id) -> Option<Section> {
        self.sections[self.section_of[id.index()] as usize]
    }

    /// Whether two nodes were created in the same section.
    pub fn same_section(&self, a: Id, b: Id) -> bool {
        self.section_of[a.index()] == self.section_of[b.index()]
    }

    /// Starts a section: nodes created from now on are labelled with it
    /// (`None`: with no section).
    pub fn begin_section(&mut self, section: Option<Section>) {
        if self.sections[self.current as usize] == section {
            return;
        }
        self.current = match section {
            None => 0,
            Some(s) => match self.section_index.get(&s) {
                Some(&k) => k,
                None => {
                    let k = self.sections.len() as u32;
                    self.sections.push(Some(s));
                    self.section_index.insert(s, k);
                    k
                }
            },
        };
    }

    fn intern(&mut self, node: Node) -> Id {
        let (id, new) = self.memo.intern(&self.nodes, node);
        if new {
            self.push(node);
        }
        id
    }

    fn push(&mut self, node: Node) {
        debug_assert!(node.children().all(|c| c.index() < self.nodes.len()));
        self.nodes.push(node);
        self.section_of.push(self.current);
    }

    /// The value of a constant node (`Const c` or `Neg(Const c)`).
    pub fn value(&self, id: Id) -> Option<f64> {
        match self.node(id) {
            Node::Const(bits) => Some(f64::from_bits(bits)),
            Node::Neg(a) => match self.node(a) {
                Node::Const(bits) => Some(-f64::from_bits(bits)),
                _ => None,
            },
            _ => None,
        }
    }

    fn is(&self, id: Id, v: f64) -> bool {
        self.value(id) == Some(v)
    }

    fn negated(&self, id: Id) -> Option<Id> {
        match self.node(id) {
            Node::Neg(a) => Some(a),
            _ => None,
        }
    }

    /// `(x, c)` if `id` is `x * c` with a constant `c`, else `(id, 1)`.
    fn scaled(&self, id: Id) -> (Id, f64) {
        if let Node::Mul(x, k) = self.node(id)
            && let Some(c) = self.value(k)
        {
            return (x, c);
        }
        (id, 1.0)
    }

    /// `(x, c)` if `id` is `x + c` or `x - c` (as `x + (-c)`) with a constant `c`.
    fn offset(&self, id: Id) -> Option<(Id, f64)> {
        match self.node(id) {
            Node::Add(x, k) => self.value(k).map(|c| (x, c)),
            Node::Sub(x, k) => self.value(k).map(|c| (x, -c)),
            _ => None,
        }
    }

    /// `x * c` with the constant's sign folded into a negation.
    fn times(&mut self, x: Id, c: f64) -> Id {
        let k = self.constant(c);
        self.mul(x, k)
    }

    /// `x + c` with the constant's sign folded into a subtraction.
    fn plus(&mut self, x: Id, c: f64) -> Id {
        let k = self.constant(c);
        self.add(x, k)
    }

    /// Like terms: `a*c1 +- b*c2` with `a == b` is `a*(c1 +- c2)`, and
    /// `(x + c1) +- c2` is `x + (c1 +- c2)`. Only rules that never add a node.
    fn collect(&mut self, a: Id, b: Id, sign: f64) -> Option<Id> {
        let ((x, c1), (y, c2)) = (self.scaled(a), self.scaled(b));
        // (x + x stays an addition: 2 x would trade it for a multiplication.)
        if x == y && self.value(x).is_none() && !(c1 == 1.0 && c2 == 1.0 && sign > 0.0) {
            return Some(self.times(x, c1 + sign * c2)); // x c1 + x c2 == x (c1 + c2)
        }
        if let Some(c2) = self.value(b)
            && let Some((x, c1)) = self.offset(a)
        {
            return Some(self.plus(x, c1 + sign * c2)); // (x + c1) + c2 == x + (c1 + c2)
        }
        if let Some(c1) = self.value(a)
            && let Some((x, c2)) = self.offset(b)
        {
            // c1 + (x + c2) == x + (c1 + c2);  c1 - (x + c2) == (c1 - c2) - x
            if sign > 0.0 {
                return Some(self.plus(x, c1 + c2));
            }
            let k = self.constant(c1 - c2);
            return Some(self.sub(k, x));
        }
        None
    }

    /// A constant. Non-finite values are refused (the model never has them).
    pub fn constant(&mut self, v: f64) -> Id {
        assert!(v.is_finite(), "non-finite constant {v}");
        // 0 and 1 are most of the constants the recursions make: their ids are kept.
        let cached = if v == 0.0 {
            Some(0)
        } else if v == 1.0 {
            Some(1)
        } else {
            None
        };
        if let Some(k) = cached {
            let node = Node::Const(v.abs().to_bits());
            if let Some(id) = self.units[k].filter(|id| self.nodes.get(id.index()) == Some(&node)) {
                return id;
            }
            let id = self.intern(node);
            self.units[k] = Some(id);
            return id;
        }
        if v < 0.0 {
            // a negative constant is -(|v|), so constants are never negative
            let c = self.intern(Node::Const((-v).to_bits()));
            self.intern(Node::Neg(c))
        } else {
            // -0.0 and 0.0 are one constant
            self.intern(Node::Const((v + 0.0).to_bits()))
        }
    }

    /// A leaf (an input element or a parameter).
    pub fn leaf(&mut self, leaf: LeafId) -> Id {
        self.intern(Node::Leaf(leaf))
    }

    /// Folds `f(a, b)` if both are constants and the result is finite.
    fn fold2(&mut self, a: Id, b: Id, f: impl Fn(f64, f64) -> f64) -> Option<Id> {
        let v = f(self.value(a)?, self.value(b)?);
        v.is_finite().then(|| self.constant(v))
    }

    /// Canonical order of commutative operands: non-constants by id, constants last.
    fn ordered(&self, a: Id, b: Id) -> (Id, Id) {
        let key = |id: Id| (self.value(id).is_some(), id);
        if key(a) <= key(b) { (a, b) } else { (b, a) }
    }

    /// `a + b`
    pub fn add(&mut self, a: Id, b: Id) -> Id {
        if let Some(c) = self.fold2(a, b, |x, y| x + y) {
            return c; // c1 + c2 == c
        }
        if self.is(a, 0.0) {
            return b; // 0 + x == x
        }
        if self.is(b, 0.0) {
            return a; // x + 0 == x
        }
        if let Some(r) = self.collect(a, b, 1.0) {
            return r;
        }
        match (self.negated(a), self.negated(b)) {
            (Some(x), Some(y)) => {
                let s = self.add(x, y);
                self.neg(s) // (-x) + (-y) == -(x + y)
            }
            (None, Some(y)) => self.sub(a, y), // x + (-y) == x - y
            (Some(x), None) => self.sub(b, x), // (-x) + y == y - x
            (None, None) => {
                let (a, b) = self.ordered(a, b);
                self.intern(Node::Add(a, b))
            }
        }
    }

    /// `a - b`
    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        if let Some(c) = self.fold2(a, b, |x, y| x - y) {
            return c; // c1 - c2 == c
        }
        if a == b {
            return self.constant(0.0); // x - x == 0
        }
        if self.is(b, 0.0) {
            return a; // x - 0 == x
        }
        if self.is(a, 0.0) {
            return self.neg(b); // 0 - x == -x
        }
        if let Some(y) = self.negated(b) {
            return self.add(a, y); // x - (-y) == x + y
        }
        if let Some(r) = self.collect(a, b, -1.0) {
            return r;
        }
        if let Some(x) = self.negated(a) {
            let s = self.add(x, b);
            return self.neg(s); // (-x) - y == -(x + y)
        }
        if let Node::Add(p, q) = self.node(a) {
            if q == b {
                return p; // (p + q) - q == p
            }
            if p == b {
                return q; // (p + q) - p == q
            }
        }
        self.intern(Node::Sub(a, b))
    }

    /// `a * b`
    pub fn mul(&mut self, a: Id, b: Id) -> Id {
        if let Some(c) = self.fold2(a, b, |x, y| x * y) {
            return c; // c1 * c2 == c
        }
        if self.is(a, 0.0) || self.is(b, 0.0) {
            return self.constant(0.0); // x * 0 == 0 (finite x)
        }
        if self.is(a, 1.0) {
            return b; // 1 * x == x
        }
        if self.is(b, 1.0) {
            return a; // x * 1 == x
        }
        if let Some(x) = self.negated(a) {
            let p = self.mul(x, b);
            return self.neg(p); // (-x) * y == -(x * y), so (-x) * (-y) == x * y
        }
        if let Some(y) = self.negated(b) {
            let p = self.mul(a, y);
            return self.neg(p); // x * (-y) == -(x * y)
        }
        let (a, b) = self.ordered(a, b);
        if let (Node::Mul(x, k1), Some(c2)) = (self.node(a), self.value(b))
            && let Some(c1) = self.value(k1)
        {
            let k = self.constant(c1 * c2);
            return self.mul(x, k); // (x * c1) * c2 == x * (c1 c2)
        }
        self.intern(Node::Mul(a, b))
    }

    /// `a / b`
    pub fn div(&mut self, a: Id, b: Id) -> Id {
        if let Some(c) = self.fold2(a, b, |x, y| x / y) {
            return c; // c1 / c2 == c
        }
        if self.is(a, 0.0) && !self.is(b, 0.0) {
            return a; // 0 / x == 0
        }
        if self.is(b, 1.0) {
            return a; // x / 1 == x
        }
        if let Some(x) = self.negated(a) {
            let q = self.div(x, b);
            return self.neg(q); // (-x) / y == -(x / y)
        }
        if let Some(y) = self.negated(b) {
            let q = self.div(a, y);
            return self.neg(q); // x / (-y) == -(x / y)
        }
        self.intern(Node::Div(a, b))
    }

    /// `-a`
    pub fn neg(&mut self, a: Id) -> Id {
        if let Some(v) = self.value(a) {
            return self.constant(-v); // -(c) == (-c)
        }
        match self.node(a) {
            Node::Neg(x) => x,                 // -(-x) == x
            Node::Sub(x, y) => self.sub(y, x), // -(x - y) == y - x
            _ => self.intern(Node::Neg(a)),
        }
    }

    /// `sin a`; exact at multiples of 90 degrees.
    pub fn sin(&mut self, a: Id) -> Id {
        if let Some(v) = self.value(a) {
            return self.constant(exact_sin_cos(v).0); // sin(c), exact at k pi/2
        }
        if let Some(x) = self.negated(a) {
            let s = self.sin(x);
            return self.neg(s); // sin(-x) == -sin x
        }
        self.intern(Node::Sin(a))
    }

    /// `cos a`; exact at multiples of 90 degrees.
    pub fn cos(&mut self, a: Id) -> Id {
        if let Some(v) = self.value(a) {
            return self.constant(exact_sin_cos(v).1); // cos(c), exact at k pi/2
        }
        if let Some(x) = self.negated(a) {
            return self.cos(x); // cos(-x) == cos x
        }
        self.intern(Node::Cos(a))
    }

    /// `sqrt a`
    pub fn sqrt(&mut self, a: Id) -> Id {
        if let Some(v) = self.value(a)
            && v >= 0.0
        {
            return self.constant(v.sqrt()); // sqrt(c) == c'
        }
        self.intern(Node::Sqrt(a))
    }

    /// Marks the nodes reachable from `outputs`.
    pub fn live(&self, outputs: &[Id]) -> Vec<bool> {
        let mut live = vec![false; self.nodes.len()];
        for o in outputs {
            live[o.index()] = true;
        }
        for i in (0..self.nodes.len()).rev() {
            if live[i] {
                for c in self.nodes[i].children() {
                    live[c.index()] = true;
                }
            }
        }
        live
    }

    /// How many live nodes use each node (outputs count as one use each).
    pub fn uses(&self, outputs: &[Id], live: &[bool]) -> Vec<u32> {
        let mut uses = vec![0u32; self.nodes.len()];
        for (i, node) in self.nodes.iter().enumerate() {
            if live[i] {
                for c in node.children() {
                    uses[c.index()] += 1;
                }
            }
        }
        for o in outputs {
            uses[o.index()] += 1;
        }
        uses
    }
}
