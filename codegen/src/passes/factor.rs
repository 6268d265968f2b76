//! Distributive factoring of sums: the terms of one sum that are multiplied by
//! the same constant (or, in runtime mode, the same parameter) are added first
//! and multiplied once, `x*c + y*c - z*c -> (x + y - z)*c`. A pass over the
//! graph alone: which leaves may serve as factors is the caller's to say.
//!
//! The smart constructors of [`Graph`] see one operation at a time, so they
//! cannot find two products three terms apart in a sum. This pass rebuilds the
//! graph: every maximal sum (additions, subtractions and negations whose inner
//! nodes have no other use, within one section) is flattened into signed
//! terms, products by one factor that have no other use are grouped, and the
//! sum is rebuilt from its terms, left to right, through the same constructors
//! (so a regrouped inner sum that already exists, `t21 - t14`, is shared). A
//! group of k products saves k - 1 multiplications and adds no addition. Every
//! flattened sum is rebuilt so, grouped or not: its association, and with it
//! the rounding, may change, and a constructor's rule may fire that did not
//! before, which may save or (rarely) cost an operation. (Rebuilding the sums
//! without a group as recorded was tried: one to three more operations in
//! some functions of the PUMA 560 and the Stanford arm.) So the pass is not
//! guaranteed to make every sum cheaper: the caller keeps its result only if
//! the whole graph is (`generate.rs`).

use crate::symbolic::{Graph, Id, LeafId, Node};

/// What a product's terms are grouped by: a constant (by its bits) or a
/// runtime parameter.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
enum Factor {
    Constant(u64),
    Leaf(Id),
}

/// `g` rebuilt, from the nodes `outputs` need, with its sums factored, and the
/// outputs' new ids in order. Products by a constant, or by a leaf for which
/// `is_factor` holds (the runtime parameters), are grouped. Nodes that the
/// factoring replaced stay in the new graph, unused (counts and emission look
/// only at what the outputs need).
#[cfg(test)]
pub fn factored(g: &Graph, outputs: &[Id], is_factor: &dyn Fn(LeafId) -> bool) -> (Graph, Vec<Id>) {
    factored_live(g, outputs, &g.live(outputs), is_factor)
}

/// As [`factored`], with the nodes `outputs` need already marked in `live`.
pub fn factored_live(g: &Graph, outputs: &[Id], live: &[bool], is_factor: &dyn Fn(LeafId) -> bool) -> (Graph, Vec<Id>) {
    let uses = g.uses(outputs, live);
    let n = g.nodes().len();
    // The one user of each node used once.
    let mut user = vec![None; n];
    for (i, node) in g.nodes().iter().enumerate() {
        if live[i] {
            for c in node.children() {
                user[c.index()] = Some(i);
            }
        }
    }
    let summing = |node: Node| matches!(node, Node::Add(..) | Node::Sub(..) | Node::Neg(_));
    // A sum node inside another sum: built as part of that sum, not on its own.
    // (An output never is: being an output is a use besides its user's.)
    let absorbed: Vec<bool> = (0..n)
        .map(|i| {
            let node = g.nodes()[i];
            live[i]
                && matches!(node, Node::Add(..) | Node::Sub(..))
                && uses[i] == 1
                && user[i].is_some_and(|u| summing(g.nodes()[u]) && g.same_section(Id(u as u32), Id(i as u32)))
        })
        .collect();
    let mut f = Factoring {
        g,
        is_factor,
        uses: &uses,
        absorbed: &absorbed,
        new: Graph::with_capacity(live.iter().filter(|l| **l).count()),
        map: vec![None; n],
        terms: Vec::new(),
        factors: Vec::new(),
    };
    let mut section = None;
    for i in 0..n {
        if !live[i] || absorbed[i] {
            continue;
        }
        let id = Id(i as u32);
        if section.is_none_or(|s| !g.same_section(s, id)) {
            f.new.begin_section(g.section(id));
            section = Some(id);
        }
        let rebuilt = f.rebuild(id);
        f.map[i] = Some(rebuilt);
    }
    let ids = outputs
        .iter()
        .map(|o| f.map[o.index()].expect("outputs are rebuilt"))
        .collect();
    (f.new, ids)
}

struct Factoring<'a> {
    g: &'a Graph,
    is_factor: &'a dyn Fn(LeafId) -> bool,
    uses: &'a [u32],
    absorbed: &'a [bool],
    new: Graph,
    map: Vec<Option<Id>>,
    /// Scratch for one sum's terms and their factors.
    terms: Vec<(bool, Id)>,
    factors: Vec<Option<(Factor, Id)>>,
}

impl Factoring<'_> {
    /// The new id of an already rebuilt node.
    fn mapped(&self, id: Id) -> Id {
        self.map[id.index()].expect("children are rebuilt before their users")
    }

    fn rebuild(&mut self, id: Id) -> Id {
        let node = self.g.node(id);
        if let Some(v) = self.g.value(id) {
            return self.new.constant(v);
        }
        match node {
            Node::Add(..) | Node::Sub(..) => self.sum(id),
            Node::Neg(a) if self.absorbed[a.index()] => self.sum(id),
            Node::Neg(a) => {
                let a = self.mapped(a);
                self.new.neg(a)
            }
            Node::Const(_) => unreachable!("constants have a value"),
            Node::Leaf(k) => self.new.leaf(k),
            Node::Mul(a, b) => {
                let (a, b) = (self.mapped(a), self.mapped(b));
                self.new.mul(a, b)
            }
            Node::Div(a, b) => {
                let (a, b) = (self.mapped(a), self.mapped(b));
                self.new.div(a, b)
            }
            Node::Sqrt(a) => {
                let a = self.mapped(a);
                self.new.sqrt(a)
            }
            Node::Sin(a) => {
                let a = self.mapped(a);
                self.new.sin(a)
            }
            Node::Cos(a) => {
                let a = self.mapped(a);
                self.new.cos(a)
            }
        }
    }

    /// The signed terms of the sum rooted at `id`, in order.
    fn terms(&self, id: Id, positive: bool, out: &mut Vec<(bool, Id)>) {
        match self.g.node(id) {
            Node::Add(a, b) => {
                self.term(a, positive, out);
                self.term(b, positive, out);
            }
            Node::Sub(a, b) => {
                self.term(a, positive, out);
                self.term(b, !positive, out);
            }
            Node::Neg(a) => self.term(a, !positive, out),
            _ => unreachable!("only sums are flattened"),
        }
    }

    fn term(&self, id: Id, positive: bool, out: &mut Vec<(bool, Id)>) {
        if self.absorbed[id.index()] {
            self.terms(id, positive, out);
        } else {
            out.push((positive, id));
        }
    }

    /// The factor a term may be grouped by, and the term without it: a product
    /// by a constant or a runtime parameter that nothing else uses.
    fn factor_of(&self, id: Id) -> Option<(Factor, Id)> {
        let Node::Mul(a, b) = self.g.node(id) else {
            return None;
        };
        if self.uses[id.index()] != 1 {
            return None;
        }
        if let Some(c) = self.g.value(b) {
            return Some((Factor::Constant(c.to_bits()), a));
        }
        let leaf = |x: Id| matches!(self.g.node(x), Node::Leaf(k) if (self.is_factor)(k));
        if leaf(b) {
            return Some((Factor::Leaf(b), a));
        }
        if leaf(a) {
            return Some((Factor::Leaf(a), b));
        }
        None
    }

    /// Rebuilds a flattened sum with its groups factored.
    fn sum(&mut self, id: Id) -> Id {
        let mut terms = std::mem::take(&mut self.terms);
        terms.clear();
        self.terms(id, true, &mut terms);
        let mut factors = std::mem::take(&mut self.factors);
        factors.clear();
        factors.extend(terms.iter().map(|&(_, t)| self.factor_of(t)));
        // Each term's group: the first term with the same factor (a sum has few
        // terms), and how many terms share it.
        let group = |k: usize| {
            let f = factors[k].map(|(f, _)| f);
            f.map(|f| {
                (0..=k)
                    .find(|&j| factors[j].is_some_and(|(g, _)| g == f))
                    .expect("k itself")
            })
        };
        let mut acc: Option<Id> = None;
        for (k, &(positive, t)) in terms.iter().enumerate() {
            let first = group(k);
            let members = first.map_or(0, |g| (g..terms.len()).filter(|&j| group(j) == Some(g)).count());
            let part = match factors[k] {
                Some((factor, rest)) if members > 1 => {
                    if first != Some(k) {
                        continue; // folded into the group's first term
                    }
                    // sum of the cofactors, signed relative to the first
                    let mut inner = self.mapped(rest);
                    for m in k + 1..terms.len() {
                        if group(m) != Some(k) {
                            continue;
                        }
                        let p = terms[m].0;
                        let (_, r) = factors[m].expect("a member has the factor");
                        let r = self.mapped(r);
                        inner = if p == positive {
                            self.new.add(inner, r)
                        } else {
                            self.new.sub(inner, r)
                        };
                    }
                    let factor = match factor {
                        Factor::Constant(bits) => self.new.constant(f64::from_bits(bits)),
                        Factor::Leaf(leaf) => self.mapped(leaf),
                    };
                    self.new.mul(inner, factor)
                }
                _ => self.mapped(t),
            };
            acc = Some(match acc {
                None if positive => part,
                None => self.new.neg(part),
                Some(a) if positive => self.new.add(a, part),
                Some(a) => self.new.sub(a, part),
            });
        }
        self.terms = terms;
        self.factors = factors;
        acc.expect("a sum has terms")
    }
}
