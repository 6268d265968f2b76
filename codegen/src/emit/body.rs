//! A function body from a pruned graph: one `let` per shared node, in
//! topological (creation) order, grouped into per-link blocks with a comment.
//!
//! A node used once, in the same block, is written inline into its user;
//! every other live operation gets a `let`. Every live node is therefore
//! written exactly once, so the operators in the emitted Rust are exactly the
//! counted operations. The sines and cosines of the angles that depend on
//! the inputs alone (the joint angles) are one call of the module's batched
//! `sin_cos` at the top, one counted trig operation per angle, named after
//! the joint (`s_elbow`, `c_elbow`) when the angle is that joint's; any other
//! angle is a `sin_cos()` (or `sin()`, `cos()`) call where it is needed.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

use super::labels;
use crate::count::{Fused, fusion};
use crate::record::{Arg, Arm, Input, Leaf, Leaves};
use crate::recursions::Quantity;
use crate::symbolic::{Graph, Id, LeafId, Node};

/// Marker macro that the formatter turns into a `// comment` line.
pub(crate) const SECTION_MARKER: &str = "symdyn_section";

/// Writes a call's statement from the atoms of what it reads.
pub(crate) type Statement = Box<dyn Fn(&[TokenStream]) -> TokenStream>;

/// A numeric call in the middle of a body (a control cycle's solve, or one
/// block of it): emitted after every value it reads and before every value
/// that reads what it returns. What it reads must be among the named outputs.
pub(crate) struct Call {
    /// The values it reads, in the order `statement` takes their atoms.
    pub(crate) reads: Vec<Id>,
    /// The statement, from the atoms of `reads`.
    pub(crate) statement: Statement,
    /// Whether an input leaf (which element) is what it returns.
    pub(crate) returns: Box<dyn Fn(Input, usize) -> bool>,
}

/// How a parameter leaf is written (`params.elbow_mass`).
/// (`None`: the robot's own; `Some(arm)`: a pair's arm's, `master_params.x`.)
pub(crate) type ParamName<'a> = &'a dyn Fn(Option<Arm>, Quantity) -> Ident;

/// How a body is written: with fused multiply-adds, over four lanes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Style {
    /// Products that feed a sum become `mul_add` calls ([`fusion`]'s rule).
    pub(crate) fuse: bool,
    /// Every value is an `F64x4` (four states at once); the inputs are
    /// rebound to lanes before the body, the joint angles' sines and cosines
    /// come from `sin_cos_x4`.
    pub(crate) lanes: bool,
    /// The sines and cosines of the joint angles that are a joint variable
    /// `q[j]` itself are read from the arguments `sin_q[j]` and `cos_q[j]`
    /// instead of the batched `sin_cos` (any other angle is computed as
    /// without it).
    pub(crate) trig_inputs: bool,
}

/// The emitted statements and, for each output, an expression naming it.
pub(crate) struct Body {
    /// `let` statements and section markers.
    pub(crate) statements: TokenStream,
    /// One atom (a name or a literal) per output.
    pub(crate) outputs: Vec<TokenStream>,
    /// Which arguments the body reads.
    pub(crate) uses_arg: BTreeSet<Arg>,
    /// Whether `params` is read.
    pub(crate) uses_params: bool,
    /// Whether the module's batched `sin_cos` is called.
    pub(crate) uses_batched_trig: bool,
    /// The products fused into a sum (`mul_add` calls).
    pub(crate) fused: usize,
    /// The joints `j` whose `q[j]` the body reads.
    pub(crate) reads_q: BTreeSet<usize>,
    /// With [`Style::trig_inputs`]: the joints `j` whose `sin_q[j]` or
    /// `cos_q[j]` the body reads (each one angle fewer to take the sine and
    /// cosine of).
    pub(crate) reads_trig: BTreeSet<usize>,
    /// Whether a float method that `core` lacks is called (`sqrt`, `sin_cos`,
    /// `sin`, `cos`, `mul_add`): in a `#![no_std]` crate it is nalgebra's
    /// `ComplexField`'s, which the module then imports ([`super::no_std_import`]).
    pub(crate) float_methods: bool,
}

#[derive(Clone, Copy, PartialEq, PartialOrd)]
enum Prec {
    Add,
    Mul,
    Unary,
    Atom,
}

struct Emitter<'a> {
    g: &'a Graph,
    leaves: &'a Leaves,
    live: Vec<bool>,
    names: Vec<Option<Ident>>,
    /// Nodes written inline into their single user.
    inline: Vec<bool>,
    joint_names: &'a [String],
    param_name: ParamName<'a>,
    /// The number of each angle whose sine and cosine are `s<k>`, `c<k>`.
    trig_numbers: HashMap<Id, usize>,
    uses_arg: BTreeSet<Arg>,
    uses_params: bool,
    uses_batched_trig: bool,
    reads_q: BTreeSet<usize>,
    reads_trig: BTreeSet<usize>,
    float_methods: bool,
    /// The calls' statements, and for each node the number of calls it comes after.
    calls: Option<(Vec<TokenStream>, Vec<usize>)>,
    /// For each sum, the operand fused into it, if any.
    fusion: Vec<Option<Fused>>,
    style: Style,
}

/// Builds the body computing `outputs` (each with the name of the variable
/// that holds it), with the numeric `calls` in the middle, in order.
pub(crate) fn body(
    g: &Graph,
    leaves: &Leaves,
    outputs: &[(String, Id)],
    joint_names: &[String],
    param_name: ParamName,
    calls: Vec<Call>,
    style: Style,
) -> Body {
    let ids: Vec<Id> = outputs.iter().map(|o| o.1).collect();
    let live = g.live(&ids);
    let uses = g.uses(&ids, &live);
    let n = g.nodes().len();
    // The section of each node's first user decides whether it can be inlined there.
    let mut user: Vec<Option<Id>> = vec![None; n];
    let mut cross_section = vec![false; n];
    for (i, node) in g.nodes().iter().enumerate() {
        if !live[i] {
            continue;
        }
        let here = Id(i as u32);
        for c in node.children() {
            match user[c.index()] {
                None => user[c.index()] = Some(here),
                Some(u) if !g.same_section(u, here) => cross_section[c.index()] = true,
                _ => {}
            }
        }
    }
    let is_output: Vec<bool> = {
        let mut v = vec![false; n];
        for id in &ids {
            v[id.index()] = true;
        }
        v
    };
    let mut e = Emitter {
        g,
        leaves,
        live,
        names: vec![None; n],
        inline: vec![false; n],
        joint_names,
        param_name,
        trig_numbers: HashMap::new(),
        uses_arg: BTreeSet::new(),
        uses_params: false,
        uses_batched_trig: false,
        reads_q: BTreeSet::new(),
        reads_trig: BTreeSet::new(),
        float_methods: false,
        calls: None,
        fusion: if style.fuse { fusion(g, &ids) } else { Vec::new() },
        style,
    };
    for i in 0..n {
        let node = g.nodes()[i];
        let same_block = user[i].is_some_and(|u| g.same_section(u, Id(i as u32))) && !cross_section[i];
        e.inline[i] = e.live[i]
            && !node.is_leaf()
            && !matches!(node, Node::Sin(_) | Node::Cos(_))
            && uses[i] == 1
            && same_block
            && !is_output[i];
    }
    // A fused product is written inside its sum's `mul_add`, wherever that is.
    for (i, f) in e.fusion.iter().enumerate() {
        if let (Some(f), Node::Add(a, b) | Node::Sub(a, b)) = (f, g.nodes()[i]) {
            let product = if *f == Fused::Left { a } else { b };
            e.inline[product.index()] = true;
        }
    }
    let fused = e.fusion.iter().filter(|f| f.is_some()).count();
    // Names: sin/cos after the joint (or numbered pairs), outputs after their
    // element, the rest t1, t2, ... (an output that is a sine is returned as `s_joint`).
    let mut output_label: BTreeMap<usize, &str> = BTreeMap::new();
    for (label, id) in outputs {
        output_label.entry(id.index()).or_insert(label);
    }
    let mut counter = 0usize;
    let mut taken = BTreeSet::new();
    for i in 0..n {
        let node = g.nodes()[i];
        if !e.live[i] || node.is_leaf() || e.inline[i] {
            continue;
        }
        let name = match (node, output_label.get(&i)) {
            (Node::Sin(a) | Node::Cos(a), _) => {
                let prefix = if matches!(node, Node::Sin(_)) { "s" } else { "c" };
                match e.joint_of(a) {
                    Some(j) => format_ident!("{prefix}_{}", e.joint_names[j]),
                    None => {
                        // pair numbering: both of one angle share a number
                        let next = e.trig_numbers.len() + 1;
                        let k = *e.trig_numbers.entry(a).or_insert(next);
                        format_ident!("{prefix}{k}")
                    }
                }
            }
            (_, Some(label)) if taken.insert(label.to_string()) => format_ident!("{}", label),
            _ => {
                counter += 1;
                format_ident!("t{counter}")
            }
        };
        e.names[i] = Some(name);
    }
    if !calls.is_empty() {
        // Each node comes after the calls whose results it reads.
        let mut level = vec![0usize; n];
        for (i, node) in g.nodes().iter().enumerate() {
            level[i] = match *node {
                Node::Leaf(k) => match leaves.get(k) {
                    Leaf::Input(input, i) => calls.iter().position(|c| (c.returns)(input, i)).map_or(0, |k| k + 1),
                    Leaf::Param(_) | Leaf::ArmParam(..) => 0,
                },
                _ => node.children().map(|c| level[c.index()]).max().unwrap_or(0),
            };
        }
        let statements = calls
            .iter()
            .map(|call| {
                let atoms: Vec<TokenStream> = call.reads.iter().map(|&id| e.atom(id)).collect();
                (call.statement)(&atoms)
            })
            .collect();
        e.calls = Some((statements, level));
    }
    let statements = e.statements();
    let outputs = ids.iter().map(|&id| e.atom(id)).collect();
    Body {
        statements,
        outputs,
        uses_arg: e.uses_arg,
        uses_params: e.uses_params,
        uses_batched_trig: e.uses_batched_trig,
        fused,
        reads_q: e.reads_q,
        reads_trig: e.reads_trig,
        float_methods: e.float_methods,
    }
}

/// How the generated code reads element `i` of an input.
/// The variable holding diagonal block `k`'s solution: `block_<k + 1>`, or
/// `<arm>_block_<k + 1>` in a pair's controller.
pub(crate) fn block_name(arm: Option<Arm>, k: usize) -> Ident {
    match arm {
        None => format_ident!("block_{}", k + 1),
        Some(arm) => format_ident!("{}_block_{}", arm.name(), k + 1),
    }
}

fn access(input: Input, i: usize) -> TokenStream {
    let k = Literal::usize_unsuffixed(i);
    match input {
        Input::Q => quote!(q[#k]),
        Input::Qd => quote!(qd[#k]),
        Input::Qdd => quote!(qdd[#k]),
        Input::Wrench => quote!(wrench[#k]),
        Input::TargetPosition => quote!(target.position[#k]),
        Input::TargetRotation => {
            let (r, c) = (Literal::usize_unsuffixed(i / 3), Literal::usize_unsuffixed(i % 3));
            quote!(target.rotation[(#r, #c)])
        }
        Input::TargetVelocity => quote!(target.velocity[#k]),
        Input::TargetAcceleration => quote!(target.acceleration[#k]),
        Input::K1 => quote!(gains.k1[#k]),
        Input::K2 => quote!(gains.k2[#k]),
        Input::Solution => quote!(solution.x[#k]),
        Input::Block(arm, b) => {
            let block = block_name(arm, b);
            quote!(#block.x[#k])
        }
        Input::BlockDet(arm) => {
            let block = block_name(arm, i);
            quote!(#block.det)
        }
        Input::Signal(arm, signal) => {
            let (arm, signal) = (format_ident!("{}", arm.name()), format_ident!("{}", signal.name()));
            quote!(#arm.#signal[#k])
        }
        Input::LawGain(name) => {
            let name = format_ident!("{name}");
            quote!(gains.#name[#k])
        }
        Input::ArmSolution(arm) => {
            let solution = format_ident!("{}_solution", arm.name());
            quote!(#solution.x[#k])
        }
    }
}

impl Emitter<'_> {
    /// Whether `id` depends on an input (a lane value in lane mode).
    fn reads_input(&self, id: Id) -> bool {
        match self.g.node(id) {
            Node::Leaf(k) => matches!(self.leaves.get(k), Leaf::Input(..)),
            node => node.children().any(|c| self.reads_input(c)),
        }
    }

    /// `id` as an argument of a `mul_add` call, negated if `negate` (a
    /// constant by its sign, anything else by a unary minus that the fused
    /// instruction absorbs).
    fn fma_arg(&mut self, id: Id, negate: bool) -> TokenStream {
        if !negate {
            return self.operand(id, Prec::Add);
        }
        match self.g.value(id) {
            Some(v) => super::literal(-v),
            None => {
                let x = self.operand(id, Prec::Unary);
                quote!(-#x)
            }
        }
    }

    /// `mul_add(x, y, addend)` for the sum `id`, its product on side `side`.
    fn fused(&mut self, id: Id, side: Fused) -> TokenStream {
        let (product, addend, negate_product, negate_addend) = match (self.g.node(id), side) {
            (Node::Add(a, b), Fused::Left) => (a, b, false, false),
            (Node::Add(a, b), Fused::Right) => (b, a, false, false),
            (Node::Sub(a, b), Fused::Left) => (a, b, false, true),
            (Node::Sub(a, b), Fused::Right) => (b, a, true, false),
            _ => unreachable!("only sums fuse"),
        };
        let Node::Mul(x, y) = self.g.node(product) else {
            unreachable!("a fused operand is a product")
        };
        // A negated product negates its constant factor if it has one.
        let (x, y) = if negate_product && self.g.value(y).is_some() {
            (y, x)
        } else {
            (x, y)
        };
        let x = self.fma_arg(x, negate_product);
        let y = self.fma_arg(y, false);
        let c = self.fma_arg(addend, negate_addend);
        let ty = if self.style.lanes { quote!(F64x4) } else { quote!(f64) };
        self.float_methods |= !self.style.lanes;
        quote!(#ty::mul_add(#x, #y, #c))
    }

    /// The joint `j` if `a` is `q[j]` or `q[j] + constant`.
    fn joint_of(&self, a: Id) -> Option<usize> {
        let joint = |id: Id| match self.g.node(id) {
            Node::Leaf(k) => match self.leaves.get(k) {
                Leaf::Input(Input::Q, j) => Some(j),
                _ => None,
            },
            _ => None,
        };
        match self.g.node(a) {
            Node::Leaf(_) => joint(a),
            Node::Add(x, c) if self.g.value(c).is_some() => joint(x),
            _ => None,
        }
    }

    /// A leaf as the generated code reads it.
    fn leaf(&mut self, k: LeafId) -> TokenStream {
        match self.leaves.get(k) {
            Leaf::Input(input, i) => {
                if let Some(arg) = input.arg() {
                    self.uses_arg.insert(arg);
                }
                if input == Input::Q {
                    self.reads_q.insert(i);
                }
                access(input, i)
            }
            Leaf::Param(q) => {
                self.uses_params = true;
                let f = (self.param_name)(None, q);
                quote!(params.#f)
            }
            Leaf::ArmParam(arm, q) => {
                self.uses_params = true;
                let (params, f) = (format_ident!("{}_params", arm.name()), (self.param_name)(Some(arm), q));
                quote!(#params.#f)
            }
        }
    }

    fn statements(&mut self) -> TokenStream {
        let mut out = TokenStream::new();
        let mut current: Option<labels::Block> = None;
        let marker = Ident::new(SECTION_MARKER, Span::call_site());
        let n = self.g.nodes().len();
        let mut done_trig = vec![false; n];
        // sin/cos of the joint angles come first, in one batched call, before
        // any other value is live.
        let leaf_only = |id: Id| {
            let node = self.g.node(id);
            node.is_leaf() || (self.names[id.index()].is_none() && node.children().all(|c| self.g.node(c).is_leaf()))
        };
        let hoisted: Vec<usize> = (0..n)
            .filter(|&i| {
                self.names[i].is_some() && matches!(self.g.nodes()[i], Node::Sin(a) | Node::Cos(a) if leaf_only(a))
            })
            .collect();
        let trig_section = labels::Block::Trig;
        // The hoisted angles, each once, in order: one call of the module's
        // batched `sin_cos`, a name (or `_` if unused) for each sin and cos.
        let mut angles: Vec<(Id, Option<Ident>, Option<Ident>)> = Vec::new();
        for &i in &hoisted {
            let (Node::Sin(a) | Node::Cos(a)) = self.g.nodes()[i] else {
                unreachable!("hoisted nodes are sin or cos")
            };
            let k = match angles.iter().position(|x| x.0 == a) {
                Some(k) => k,
                None => {
                    angles.push((a, None, None));
                    angles.len() - 1
                }
            };
            let name = self.names[i].clone();
            if matches!(self.g.nodes()[i], Node::Sin(_)) {
                angles[k].1 = name;
            } else {
                angles[k].2 = name;
            }
        }
        if self.style.trig_inputs {
            // An angle that is `q[j]` itself: its sine and cosine are the
            // arguments `sin_q[j]`, `cos_q[j]` (over lanes, as
            // `F64x4`s); the others stay below.
            let lanes = self.style.lanes;
            let mut supplied = TokenStream::new();
            angles.retain(|(a, s, c)| {
                let Node::Leaf(k) = self.g.node(*a) else { return true };
                let Leaf::Input(Input::Q, j) = self.leaves.get(k) else {
                    return true;
                };
                let index = Literal::usize_unsuffixed(j);
                let (sin, cos) = match lanes {
                    true => (quote!(F64x4(sin_q[#index])), quote!(F64x4(cos_q[#index]))),
                    false => (quote!(sin_q[#index]), quote!(cos_q[#index])),
                };
                if let Some(s) = s {
                    supplied.extend(quote! { let #s = #sin; });
                }
                if let Some(c) = c {
                    supplied.extend(quote! { let #c = #cos; });
                }
                self.reads_trig.insert(j);
                false
            });
            if !supplied.is_empty() {
                let text = labels::TRIG_INPUTS;
                out.extend(quote! { #marker!(#text); });
                out.extend(supplied);
                current = Some(trig_section);
            }
        }
        if !angles.is_empty() {
            let text = labels::TRIG;
            out.extend(quote! { #marker!(#text); });
            let pattern = |name: &Option<Ident>| match name {
                Some(n) => quote!(#n),
                None => quote!(_),
            };
            let mut sines = angles.iter().map(|x| pattern(&x.1)).collect::<Vec<_>>();
            let mut cosines = angles.iter().map(|x| pattern(&x.2)).collect::<Vec<_>>();
            let mut args = angles.iter().map(|x| self.operand(x.0, Prec::Add)).collect::<Vec<_>>();
            if self.style.lanes {
                // Four lanes per angle: each angle's four are one call of
                // `sin_cos` inside `sin_cos_x4`. An angle of constants and
                // parameters alone is the same in every lane.
                for (arg, angle) in args.iter_mut().zip(&angles) {
                    if !self.reads_input(angle.0) {
                        *arg = quote!(F64x4::splat(#arg));
                    }
                }
                out.extend(quote! {
                    let (sin, cos) = sin_cos_x4([#(#args),*]);
                    let [#(#sines),*] = sin;
                    let [#(#cosines),*] = cos;
                });
            } else {
                // An even number of angles: the compiler vectorizes `sin_cos`'s
                // loop two lanes at a time, and leaves an odd count's loop scalar.
                if args.len() % 2 == 1 {
                    args.push(quote!(0.0));
                    sines.push(quote!(_));
                    cosines.push(quote!(_));
                }
                out.extend(quote! {
                    let (sin, cos) = sin_cos([#(#args),*]);
                    let [#(#sines),*] = sin;
                    let [#(#cosines),*] = cos;
                });
            }
            self.uses_batched_trig = true;
            current = Some(trig_section);
        }
        // Without calls, one pass; with them, the values the first needs, the
        // first call, the values that read its results, and so on (a stable
        // partition of the topological order, so still topological).
        let (statements, level) = self.calls.take().unwrap_or_default();
        let level_of = |i: usize| level.get(i).copied().unwrap_or(0);
        let mut passes: Vec<Vec<usize>> = vec![Vec::new(); statements.len() + 1];
        for i in (0..n).filter(|i| !hoisted.contains(i)) {
            passes[level_of(i)].push(i);
        }
        for (pass, indices) in passes.into_iter().enumerate() {
            if pass > 0 {
                if pass == 1 {
                    let text = labels::SOLVE;
                    out.extend(quote! { #marker!(#text); });
                }
                out.extend(statements[pass - 1].clone());
                current = Some(labels::Block::Solve);
            }
            for i in indices {
                let id = Id(i as u32);
                let node = self.g.node(id);
                if self.names[i].is_none() {
                    continue;
                }
                if let Some(section) = self.g.section(id)
                    && current != Some(labels::Block::Section(section))
                {
                    let text = labels::label(section, self.joint_names);
                    out.extend(quote! { #marker!(#text); });
                    current = Some(labels::Block::Section(section));
                }
                let name = self.names[i].clone().expect("named");
                match node {
                    Node::Sin(a) | Node::Cos(a) => {
                        if done_trig[i] {
                            continue;
                        }
                        let partner = self.g.nodes().iter().enumerate().position(|(k, other)| {
                            k != i
                                && self.live[k]
                                && match (node, other) {
                                    (Node::Sin(_), Node::Cos(x)) | (Node::Cos(_), Node::Sin(x)) => *x == a,
                                    _ => false,
                                }
                        });
                        let arg = self.operand(a, Prec::Atom);
                        self.float_methods |= !self.style.lanes;
                        match partner {
                            Some(k) => {
                                done_trig[k] = true;
                                let other = self.names[k].clone().expect("named");
                                let (s, c) = if matches!(node, Node::Sin(_)) {
                                    (name, other)
                                } else {
                                    (other, name)
                                };
                                out.extend(quote! { let (#s, #c) = #arg.sin_cos(); });
                            }
                            None => {
                                let f = if matches!(node, Node::Sin(_)) {
                                    quote!(sin)
                                } else {
                                    quote!(cos)
                                };
                                out.extend(quote! { let #name = #arg.#f(); });
                            }
                        }
                    }
                    _ => {
                        let (value, _) = self.expr(id);
                        out.extend(quote! { let #name = #value; });
                    }
                }
            }
        }
        out
    }

    /// An output as an atom: its name, or the leaf itself.
    fn atom(&mut self, id: Id) -> TokenStream {
        self.operand(id, Prec::Atom)
    }

    /// `id` as an operand that needs at least precedence `min`.
    fn operand(&mut self, id: Id, min: Prec) -> TokenStream {
        let (tokens, prec) = match &self.names[id.index()] {
            Some(name) => (quote!(#name), Prec::Atom),
            None => self.expr(id),
        };
        if prec >= min { tokens } else { quote!((#tokens)) }
    }

    /// The defining expression of `id` and its precedence.
    fn expr(&mut self, id: Id) -> (TokenStream, Prec) {
        let node = self.g.node(id);
        let bin = |e: &mut Self, a: Id, b: Id, op: TokenStream, prec: Prec, right: Prec| {
            let l = e.operand(a, prec);
            let r = e.operand(b, right);
            (quote!(#l #op #r), prec)
        };
        if let Some(Some(side)) = self.fusion.get(id.index()) {
            return (self.fused(id, *side), Prec::Atom);
        }
        match node {
            Node::Const(bits) => (super::literal(f64::from_bits(bits)), Prec::Atom),
            Node::Leaf(k) => (self.leaf(k), Prec::Atom),
            // The right operand of + - * / keeps its grouping: a - (b - c), a * (b * c).
            Node::Add(a, b) => bin(self, a, b, quote!(+), Prec::Add, Prec::Mul),
            Node::Sub(a, b) => bin(self, a, b, quote!(-), Prec::Add, Prec::Mul),
            Node::Mul(a, b) => bin(self, a, b, quote!(*), Prec::Mul, Prec::Unary),
            Node::Div(a, b) => bin(self, a, b, quote!(/), Prec::Mul, Prec::Unary),
            Node::Neg(a) => {
                let x = self.operand(a, Prec::Unary);
                (quote!(-#x), Prec::Unary)
            }
            Node::Sqrt(a) => {
                self.float_methods |= !self.style.lanes;
                let x = self.operand(a, Prec::Atom);
                (quote!(#x.sqrt()), Prec::Atom)
            }
            Node::Sin(_) | Node::Cos(_) => unreachable!("sin and cos are always named"),
        }
    }
}
