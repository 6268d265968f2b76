//! S-expressions for graphs: `(+ q0 (* 2 (cos q1)))`. Used by the rule tests
//! (expression in, simplified expression out) and for debugging.
//!
//! Atoms: numbers; inputs `q0`, `qd1`, `qdd2`, `wrench3`. Forms: `(+ a b)`,
//! `(- a b)`, `(* a b)`, `(/ a b)`, `(neg a)`, `(sin a)`, `(cos a)`, `(sqrt a)`.
//! Parsing builds through the smart constructors, so it simplifies.

use super::graph::Graph;
use super::node::{Id, InputKind, Node};

/// Writes the expression rooted at `id` (shared nodes are written out in full).
pub fn to_sexpr(g: &Graph, id: Id) -> String {
    let bin = |op: &str, a: Id, b: Id| format!("({op} {} {})", to_sexpr(g, a), to_sexpr(g, b));
    let un = |op: &str, a: Id| format!("({op} {})", to_sexpr(g, a));
    match g.node(id) {
        Node::Const(bits) => format!("{}", f64::from_bits(bits)),
        Node::Input(kind, i) => format!("{}{i}", kind.name()),
        Node::Param(q) => format!("{q:?}"),
        Node::Add(a, b) => bin("+", a, b),
        Node::Sub(a, b) => bin("-", a, b),
        Node::Mul(a, b) => bin("*", a, b),
        Node::Div(a, b) => bin("/", a, b),
        Node::Neg(a) => un("neg", a),
        Node::Sin(a) => un("sin", a),
        Node::Cos(a) => un("cos", a),
        Node::Sqrt(a) => un("sqrt", a),
    }
}

/// Parses an s-expression into `g` through the smart constructors.
pub fn parse(g: &mut Graph, text: &str) -> Result<Id, String> {
    let tokens: Vec<String> = text
        .replace('(', " ( ")
        .replace(')', " ) ")
        .split_whitespace()
        .map(str::to_string)
        .collect();
    let mut pos = 0;
    let id = parse_at(g, &tokens, &mut pos)?;
    if pos != tokens.len() {
        return Err(format!("trailing tokens after position {pos}"));
    }
    Ok(id)
}

fn parse_at(g: &mut Graph, t: &[String], pos: &mut usize) -> Result<Id, String> {
    let tok = t.get(*pos).ok_or("unexpected end")?.clone();
    *pos += 1;
    if tok != "(" {
        return atom(g, &tok);
    }
    let op = t.get(*pos).ok_or("missing operator")?.clone();
    *pos += 1;
    let mut args = Vec::new();
    while t.get(*pos).map(String::as_str) != Some(")") {
        args.push(parse_at(g, t, pos)?);
    }
    *pos += 1;
    match (op.as_str(), args.as_slice()) {
        ("+", [a, b]) => Ok(g.add(*a, *b)),
        ("-", [a, b]) => Ok(g.sub(*a, *b)),
        ("*", [a, b]) => Ok(g.mul(*a, *b)),
        ("/", [a, b]) => Ok(g.div(*a, *b)),
        ("neg", [a]) => Ok(g.neg(*a)),
        ("sin", [a]) => Ok(g.sin(*a)),
        ("cos", [a]) => Ok(g.cos(*a)),
        ("sqrt", [a]) => Ok(g.sqrt(*a)),
        _ => Err(format!("bad form ({op} ...) with {} arguments", args.len())),
    }
}

fn atom(g: &mut Graph, tok: &str) -> Result<Id, String> {
    if let Ok(v) = tok.parse::<f64>() {
        return Ok(g.constant(v));
    }
    for kind in [InputKind::Qdd, InputKind::Qd, InputKind::Q, InputKind::Wrench] {
        if let Some(i) = tok.strip_prefix(kind.name()).and_then(|r| r.parse::<usize>().ok()) {
            return Ok(g.input(kind, i));
        }
    }
    Err(format!("unknown atom `{tok}`"))
}

/// Parses and prints back: the simplified form of `text`.
pub fn simplify(text: &str) -> String {
    let mut g = Graph::new();
    let id = parse(&mut g, text).unwrap_or_else(|e| panic!("{text}: {e}"));
    to_sexpr(&g, id)
}

/// Parses, factors the sums ([`super::factor`]) and prints back.
pub fn factor(text: &str) -> String {
    let mut g = Graph::new();
    let id = parse(&mut g, text).unwrap_or_else(|e| panic!("{text}: {e}"));
    let (f, ids) = super::factor::factored(&g, &[id]);
    to_sexpr(&f, ids[0])
}
