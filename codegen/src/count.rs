//! Operation counts, taken from the pruned graph that is emitted (the graph
//! alone: a count knows nothing of what the leaves stand for).

use serde::{Deserialize, Serialize};

use crate::symbolic::{Graph, Id, Node};

/// Arithmetic operations of one function.
///
/// `add` counts additions and subtractions together (as the thesis's "Add."
/// column does); `trig` counts the angles whose sine and cosine are taken
/// (the generated code takes those of the joint angles in one batched
/// `sin_cos` call).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct OpCounts {
    /// Multiplications.
    pub mul: usize,
    /// Additions and subtractions.
    pub add: usize,
    /// Negations.
    pub neg: usize,
    /// Divisions.
    pub div: usize,
    /// Square roots.
    pub sqrt: usize,
    /// Angles whose sine and cosine are taken (both of one angle count once).
    pub trig: usize,
}

impl OpCounts {
    /// The counts of the nodes reachable from `outputs`.
    pub fn of(graph: &Graph, outputs: &[Id]) -> OpCounts {
        OpCounts::of_mask(graph, &graph.live(outputs))
    }

    /// The counts of the nodes marked in `live`.
    pub fn of_mask(graph: &Graph, live: &[bool]) -> OpCounts {
        let mut c = OpCounts::default();
        let mut angles = Vec::new();
        for (node, _) in graph.nodes().iter().zip(live).filter(|(_, l)| **l) {
            match node {
                Node::Const(_) | Node::Leaf(_) => {}
                Node::Add(..) | Node::Sub(..) => c.add += 1,
                Node::Mul(..) => c.mul += 1,
                Node::Div(..) => c.div += 1,
                Node::Neg(_) => c.neg += 1,
                Node::Sqrt(_) => c.sqrt += 1,
                Node::Sin(a) | Node::Cos(a) => {
                    angles.push(*a);
                }
            }
        }
        angles.sort_unstable();
        angles.dedup();
        c.trig = angles.len();
        c
    }

    /// The sum of two counts.
    pub fn plus(&self, o: &OpCounts) -> OpCounts {
        OpCounts {
            mul: self.mul + o.mul,
            add: self.add + o.add,
            neg: self.neg + o.neg,
            div: self.div + o.div,
            sqrt: self.sqrt + o.sqrt,
            trig: self.trig + o.trig,
        }
    }

    /// All operations together.
    pub fn total(&self) -> usize {
        self.mul + self.add + self.neg + self.div + self.sqrt + self.trig
    }

    /// Orders by total, then multiplications (the tie rule for "fewest operations").
    pub fn cost_key(&self) -> (usize, usize) {
        (self.total(), self.mul)
    }
}

impl std::fmt::Display for OpCounts {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} mul, {} add, {} neg", self.mul, self.add, self.neg)?;
        for (n, what) in [(self.div, "div"), (self.sqrt, "sqrt"), (self.trig, "sin/cos")] {
            if n > 0 {
                write!(f, ", {n} {what}")?;
            }
        }
        Ok(())
    }
}

/// Which operand of a sum is a product fused into it (`mul_add`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fused {
    /// `a * b + c` or `a * b - c`: the left operand.
    Left,
    /// `c + a * b` or `c - a * b`: the right operand.
    Right,
}

/// The products fused into the sums that read them, for emission with
/// fused multiply-add: for each node, the operand of that addition or
/// subtraction that is fused, if any.
///
/// The rule, on the graph of the requested outputs: a product is fused into
/// the sum that reads it when that sum is its only reader and the product is
/// not itself an output (a product with several readers is kept: fusing it
/// into one of them would leave it computed for the others, the same number
/// of instructions and one multiplication more in the count); a sum whose
/// two operands are both such products fuses its left one (the right stays a
/// product, the addend). Each fused pair is one multiplication and one
/// addition of [`OpCounts`], so its totals are unchanged; a fused subtraction
/// negates an operand, which the instruction does for free (`vfmsub`,
/// `vfnmadd`) and is not counted.
pub fn fusion(graph: &Graph, outputs: &[Id]) -> Vec<Option<Fused>> {
    let live = graph.live(outputs);
    let uses = graph.uses(outputs, &live);
    let fusable = |id: Id| matches!(graph.node(id), Node::Mul(..)) && uses[id.index()] == 1;
    let mut plan = vec![None; graph.nodes().len()];
    for (i, node) in graph.nodes().iter().enumerate() {
        if !live[i] {
            continue;
        }
        if let Node::Add(a, b) | Node::Sub(a, b) = *node {
            // `uses` counts an output as a use: a product read by this sum
            // with one use is read by nothing else and is no output.
            plan[i] = if fusable(a) {
                Some(Fused::Left)
            } else if fusable(b) {
                Some(Fused::Right)
            } else {
                None
            };
        }
    }
    plan
}

/// The number of fused pairs of [`fusion`].
pub fn fused_pairs(graph: &Graph, outputs: &[Id]) -> usize {
    fusion(graph, outputs).iter().filter(|f| f.is_some()).count()
}
