//! The folding rules of the graph's smart constructors, one line each:
//! s-expression in, simplified s-expression out. Plus hash-consing (sharing),
//! exact trigonometry, pruning and recording, and the factoring pass's rules.

use super::sexpr::{Symbols, factor, parse, simplify, to_sexpr};
use super::{Expr, Graph, LeafId, record};
use crate::count::OpCounts;
use crate::passes::factor::factored;
use crate::scalar::Scalar;

fn rule(input: &str, expected: &str) {
    assert_eq!(simplify(input), expected, "{input}");
}

#[test]
fn constants_fold() {
    rule("(+ 2 3)", "5");
    rule("(* 2 (- 1 4))", "(neg 6)");
    rule("(/ 1 4)", "0.25");
    rule("(sqrt 16)", "4");
}

#[test]
fn zeros_and_ones() {
    rule("(* (cos q1) 0)", "0");
    rule("(* 0 q0)", "0");
    rule("(* q0 1)", "q0");
    rule("(* 1 q0)", "q0");
    rule("(+ q0 0)", "q0");
    rule("(+ 0 q0)", "q0");
    rule("(- q0 0)", "q0");
    rule("(- 0 q0)", "(neg q0)");
    rule("(/ q0 1)", "q0");
    rule("(/ 0 q0)", "0");
    rule("(- q0 q0)", "0");
    rule("(- (* q0 q1) (* q1 q0))", "0");
}

#[test]
fn minus_one_and_negations() {
    rule("(* q0 -1)", "(neg q0)");
    rule("(neg (neg q0))", "q0");
    rule("(* (neg q0) (neg q1))", "(* q0 q1)");
    rule("(* (neg q0) q1)", "(neg (* q0 q1))");
    rule("(+ q0 (neg q1))", "(- q0 q1)");
    rule("(+ (neg q0) q1)", "(- q1 q0)");
    rule("(+ (neg q0) (neg q1))", "(neg (+ q0 q1))");
    rule("(- q0 (neg q1))", "(+ q0 q1)");
    rule("(- (neg q0) q1)", "(neg (+ q0 q1))");
    rule("(neg (- q0 q1))", "(- q1 q0)");
    rule("(neg 2)", "(neg 2)");
    rule("(/ (neg q0) q1)", "(neg (/ q0 q1))");
}

#[test]
fn constant_factors_are_collected() {
    rule("(* (* q0 2) 3)", "(* q0 6)");
    rule("(* 2 (* 3 q0))", "(* q0 6)");
    rule("(* (* q0 2) -3)", "(neg (* q0 6))");
}

#[test]
fn commutative_operands_in_canonical_order() {
    rule("(* 2 q0)", "(* q0 2)");
    rule("(+ 2 q0)", "(+ q0 2)");
    // Within one graph, a + b and b + a are one node (operands ordered by id).
    let (mut g, mut s) = (Graph::new(), Symbols::default());
    let (x, y) = (
        parse(&mut g, &mut s, "(+ q1 q0)").unwrap(),
        parse(&mut g, &mut s, "(+ q0 q1)").unwrap(),
    );
    assert_eq!(x, y);
    let (x, y) = (
        parse(&mut g, &mut s, "(* q1 q0)").unwrap(),
        parse(&mut g, &mut s, "(* q0 q1)").unwrap(),
    );
    assert_eq!(x, y);
}

#[test]
fn add_then_subtract_cancels() {
    rule("(- (+ q0 q1) q1)", "q0");
    rule("(- (+ q0 q1) q0)", "q1");
}

#[test]
fn exact_trigonometry_at_multiples_of_90_degrees() {
    rule("(sin 0)", "0");
    rule("(cos 0)", "1");
    rule("(sin 1.5707963267948966)", "1");
    rule("(cos 1.5707963267948966)", "0");
    rule("(cos 3.141592653589793)", "(neg 1)");
    rule("(sin -1.5707963267948966)", "(neg 1)");
    rule("(sin (neg q0))", "(neg (sin q0))");
    rule("(cos (neg q0))", "(cos q0)");
}

#[test]
fn equal_subexpressions_are_one_node() {
    let (mut g, mut s) = (Graph::new(), Symbols::default());
    let a = parse(&mut g, &mut s, "(* (cos q0) (sin q1))").unwrap();
    let b = parse(&mut g, &mut s, "(* (sin q1) (cos q0))").unwrap();
    assert_eq!(a, b);
    let before = g.nodes().len();
    parse(&mut g, &mut s, "(+ (* (cos q0) (sin q1)) q2)").unwrap();
    assert_eq!(g.nodes().len(), before + 2, "only q2 and the sum are new");
    assert_eq!(to_sexpr(&g, &s, a), "(* (cos q0) (sin q1))");
}

#[test]
fn sin_and_cos_of_a_joint_are_computed_once() {
    let (ids, g) = record(|| {
        let q = Expr::leaf(LeafId(0));
        let (s1, c1) = q.sin_cos();
        let (s2, c2) = q.sin_cos();
        vec![(s1 * c1).id(), (s2 * c2).id()]
    });
    assert_eq!(ids[0], ids[1]);
    assert_eq!(OpCounts::of(&g, &ids).trig, 1);
}

#[test]
fn dead_nodes_are_not_counted() {
    let (out, g) = record(|| {
        let q = [Expr::leaf(LeafId(0)), Expr::leaf(LeafId(1))];
        let _unused = q[0] * q[1] + q[0];
        (q[0] - q[1] * Expr::constant(2.0)).id()
    });
    let c = OpCounts::of(&g, &[out]);
    assert_eq!((c.mul, c.add, c.neg), (1, 1, 0));
}

#[test]
fn like_terms_and_constant_offsets_are_collected() {
    rule("(+ (* q0 2) (* q0 3))", "(* q0 5)");
    rule("(- (* q0 2) (* q0 0.5))", "(* q0 1.5)");
    rule("(- q0 (* q0 0.5))", "(* q0 0.5)");
    rule("(+ q0 q0)", "(+ q0 q0)");
    rule("(- (* q0 0.5) q0)", "(neg (* q0 0.5))");
    rule("(+ (+ q0 1) 2)", "(+ q0 3)");
    rule("(- (+ q0 1) 0.5)", "(+ q0 0.5)");
    rule("(- (- q0 1) 2)", "(- q0 3)");
    rule("(- 2 (+ q0 0.5))", "(- 1.5 q0)");
    rule("(+ 2 (- q0 0.5))", "(+ q0 1.5)");
    rule("(- (* q0 2) (* q0 2))", "0");
}

fn factors(input: &str, expected: &str) {
    assert_eq!(factor(input), expected, "{input}");
}

#[test]
fn sums_are_factored_by_a_common_constant() {
    factors("(+ (* q0 3) (* q1 3))", "(* (+ q0 q1) 3)");
    factors("(- (+ (* q0 3) q2) (* q1 3))", "(+ q2 (* (- q0 q1) 3))");
    factors(
        "(+ (+ (* q0 3) (* q2 5)) (+ (* q1 3) (* q3 5)))",
        "(+ (* (+ q0 q1) 3) (* (+ q2 q3) 5))",
    );
    factors("(- (neg (* q0 3)) (* q1 3))", "(neg (* (+ q0 q1) 3))");
    factors("(- q2 (+ (* q0 3) (* q1 3)))", "(- q2 (* (+ q0 q1) 3))");
    // different constants, or one product: nothing to factor
    factors("(+ (* q0 3) (* q1 2))", "(+ (* q0 3) (* q1 2))");
    factors("(+ (* q0 3) q1)", "(+ (* q0 3) q1)");
}

#[test]
fn factoring_keeps_shared_products_and_reuses_existing_sums() {
    let (mut g, mut s) = (Graph::new(), Symbols::default());
    let sum = parse(&mut g, &mut s, "(+ (* q0 3) (* q1 3))").unwrap();
    let product = parse(&mut g, &mut s, "(* q1 3)").unwrap();
    let (f, ids) = factored(&g, &[sum, product], &|_| false);
    // q1 * 3 is needed anyway: factoring it out would add a multiplication
    assert_eq!(to_sexpr(&f, &s, ids[0]), "(+ (* q0 3) (* q1 3))");

    let (mut g, mut s) = (Graph::new(), Symbols::default());
    let difference = parse(&mut g, &mut s, "(- q0 q1)").unwrap();
    let sum = parse(&mut g, &mut s, "(- (* q0 3) (* q1 3))").unwrap();
    assert_eq!(OpCounts::of(&g, &[difference, sum]).mul, 2);
    let (f, ids) = factored(&g, &[difference, sum], &|_| false);
    assert_eq!(to_sexpr(&f, &s, ids[1]), "(* (- q0 q1) 3)");
    let c = OpCounts::of(&f, &ids);
    assert_eq!((c.mul, c.add), (1, 1), "the existing q0 - q1 is shared");
}
