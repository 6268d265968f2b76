//! The symbolic interpretation of the recursions: an expression graph that
//! knows operations, constants and opaque leaves, nothing about robots.
//!
//! [`Expr`] is a `Copy` handle to a node of the [`Graph`] being recorded by
//! [`record`]. It implements [`Scalar`], so the very same generic recursion that
//! computes numbers with `f64` records, with `Expr`, the graph of operations it
//! performs. The graph folds constants, zeros, ones and negations as it is built
//! (see [`graph`]), shares equal subexpressions, and is then pruned to the
//! requested outputs, counted and emitted.

pub mod graph;
pub mod node;
#[cfg(test)]
pub(crate) mod sexpr;
#[cfg(test)]
mod tests;

use std::cell::{Cell, RefCell};
use std::ops::{Add, Div, Mul, Neg, Sub};

pub use graph::{Graph, Mark};
pub use node::{Id, LeafId, Node};

use crate::scalar::{Scalar, Section};

thread_local! {
    static RECORDING: RefCell<Vec<(u32, Graph)>> = const { RefCell::new(Vec::new()) };
    static NEXT_TAG: Cell<u32> = const { Cell::new(1) };
}

/// A node of the graph being recorded.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct Expr {
    id: Id,
    tag: u32,
}

impl std::fmt::Debug for Expr {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Expr({})", self.id.0)
    }
}

impl Expr {
    /// The node id.
    pub fn id(self) -> Id {
        self.id
    }

    fn with<R>(f: impl FnOnce(&mut Graph, u32) -> R) -> R {
        RECORDING.with(|r| {
            let mut stack = r.borrow_mut();
            let (tag, graph) = stack.last_mut().expect("symbolic::Expr used outside symbolic::record");
            f(graph, *tag)
        })
    }

    fn make(f: impl FnOnce(&mut Graph) -> Id) -> Expr {
        Expr::with(|g, tag| Expr { id: f(g), tag })
    }

    fn binary(self, o: Expr, f: impl FnOnce(&mut Graph, Id, Id) -> Id) -> Expr {
        Expr::with(|g, tag| {
            assert!(self.tag == tag && o.tag == tag, "Expr from another recording");
            Expr {
                id: f(g, self.id, o.id),
                tag,
            }
        })
    }

    fn unary(self, f: impl FnOnce(&mut Graph, Id) -> Id) -> Expr {
        Expr::with(|g, tag| {
            assert!(self.tag == tag, "Expr from another recording");
            Expr { id: f(g, self.id), tag }
        })
    }

    /// A leaf of the current recording.
    pub fn leaf(leaf: LeafId) -> Expr {
        Expr::make(|g| g.leaf(leaf))
    }
}

/// Runs `f` with a fresh graph as the recording target; returns its result and the graph.
///
/// Recordings nest (an inner `record` has its own graph); an `Expr` must not
/// outlive its recording or be mixed with another's (checked).
pub fn record<R>(f: impl FnOnce() -> R) -> (R, Graph) {
    let tag = NEXT_TAG.with(|t| {
        let v = t.get();
        t.set(v.wrapping_add(1));
        v
    });
    RECORDING.with(|r| r.borrow_mut().push((tag, Graph::new())));
    struct Pop;
    impl Drop for Pop {
        fn drop(&mut self) {
            RECORDING.with(|r| r.borrow_mut().pop());
        }
    }
    let guard = Pop;
    let result = f();
    let graph = RECORDING.with(|r| r.borrow_mut().last_mut().map(|(_, g)| std::mem::take(g)));
    drop(guard);
    (result, graph.expect("recording present"))
}

/// The extent of the graph being recorded. With [`truncate`], one prefix of
/// a recording can be continued in several ways without recording the prefix
/// again: each continuation gives exactly the graph a fresh recording of the
/// prefix and that continuation would (same nodes, same ids), and the prefix's
/// `Expr`s stay valid in every continuation.
///
/// Panics outside [`record`].
pub fn mark() -> Mark {
    Expr::with(|g, _| g.mark())
}

/// Takes the graph being recorded back to `mark` ([`Graph::truncate`]).
///
/// Panics outside [`record`].
pub fn truncate(mark: Mark) {
    Expr::with(|g, _| g.truncate(mark));
}

/// Runs `f` on the graph being recorded (to count or copy it).
///
/// Panics outside [`record`].
pub fn with_graph<R>(f: impl FnOnce(&Graph) -> R) -> R {
    Expr::with(|g, _| f(g))
}

impl Add for Expr {
    type Output = Expr;
    fn add(self, o: Expr) -> Expr {
        self.binary(o, Graph::add)
    }
}

impl Sub for Expr {
    type Output = Expr;
    fn sub(self, o: Expr) -> Expr {
        self.binary(o, Graph::sub)
    }
}

impl Mul for Expr {
    type Output = Expr;
    fn mul(self, o: Expr) -> Expr {
        self.binary(o, Graph::mul)
    }
}

impl Div for Expr {
    type Output = Expr;
    fn div(self, o: Expr) -> Expr {
        self.binary(o, Graph::div)
    }
}

impl Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        self.unary(Graph::neg)
    }
}

impl Scalar for Expr {
    fn constant(value: f64) -> Self {
        Expr::make(|g| g.constant(value))
    }

    fn sin_cos(self) -> (Self, Self) {
        (self.unary(Graph::sin), self.unary(Graph::cos))
    }

    fn sqrt(self) -> Self {
        self.unary(Graph::sqrt)
    }

    /// Labels the nodes created from now on (when a recording is active).
    fn section(section: Section) {
        RECORDING.with(|r| {
            if let Some((_, g)) = r.borrow_mut().last_mut() {
                g.begin_section(Some(section));
            }
        });
    }
}
