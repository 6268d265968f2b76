//! S-expressions for graphs: `(+ q0 (* 2 (cos q1)))`, for the rule tests
//! (expression in, simplified expression out).
//!
//! Atoms: numbers, and symbols (any other word: `q0`, `qd1`), each a leaf of
//! its own. Forms: `(+ a b)`, `(- a b)`, `(* a b)`, `(/ a b)`, `(neg a)`,
//! `(sin a)`, `(cos a)`, `(sqrt a)`. Parsing builds through the smart
//! constructors, so it simplifies.

use super::graph::Graph;
use super::node::{Id, LeafId, Node};

/// The names of the leaves, by leaf number.
#[derive(Default)]
pub(crate) struct Symbols(Vec<String>);

impl Symbols {
    fn leaf(&mut self, name: &str) -> LeafId {
        let k = match self.0.iter().position(|n| n == name) {
            Some(k) => k,
            None => {
                self.0.push(name.to_string());
                self.0.len() - 1
            }
        };
        LeafId(k as u32)
    }
}

/// Writes the expression rooted at `id` (shared nodes are written out in full).
pub(crate) fn to_sexpr(g: &Graph, symbols: &Symbols, id: Id) -> String {
    let bin = |op: &str, a: Id, b: Id| format!("({op} {} {})", to_sexpr(g, symbols, a), to_sexpr(g, symbols, b));
    let un = |op: &str, a: Id| format!("({op} {})", to_sexpr(g, symbols, a));
    match g.node(id) {
        Node::Const(bits) => format!("{}", f64::from_bits(bits)),
        Node::Leaf(k) => symbols.0[k.0 as usize].clone(),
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
pub(crate) fn parse(g: &mut Graph, symbols: &mut Symbols, text: &str) -> Result<Id, String> {
    let tokens: Vec<String> = text
        .replace('(', " ( ")
        .replace(')', " ) ")
        .split_whitespace()
        .map(str::to_string)
        .collect();
    let mut pos = 0;
    let id = parse_at(g, symbols, &tokens, &mut pos)?;
    if pos != tokens.len() {
        return Err(format!("trailing tokens after position {pos}"));
    }
    Ok(id)
}

fn parse_at(g: &mut Graph, symbols: &mut Symbols, t: &[String], pos: &mut usize) -> Result<Id, String> {
    let tok = t.get(*pos).ok_or("unexpected end")?.clone();
    *pos += 1;
    if tok != "(" {
        return Ok(match tok.parse::<f64>() {
            Ok(v) => g.constant(v),
            Err(_) => g.leaf(symbols.leaf(&tok)),
        });
    }
    let op = t.get(*pos).ok_or("missing operator")?.clone();
    *pos += 1;
    let mut args = Vec::new();
    while t.get(*pos).map(String::as_str) != Some(")") {
        args.push(parse_at(g, symbols, t, pos)?);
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

/// Parses and prints back: the simplified form of `text`.
pub(crate) fn simplify(text: &str) -> String {
    let (mut g, mut symbols) = (Graph::new(), Symbols::default());
    let id = parse(&mut g, &mut symbols, text).unwrap_or_else(|e| panic!("{text}: {e}"));
    to_sexpr(&g, &symbols, id)
}

/// Parses, factors the sums ([`crate::passes::factor`]) and prints back.
pub(crate) fn factor(text: &str) -> String {
    let (mut g, mut symbols) = (Graph::new(), Symbols::default());
    let id = parse(&mut g, &mut symbols, text).unwrap_or_else(|e| panic!("{text}: {e}"));
    let (f, ids) = crate::passes::factor::factored(&g, &[id], &|_| false);
    to_sexpr(&f, &symbols, ids[0])
}
