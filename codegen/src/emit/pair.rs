//! A master-slave pair's generated file: `pub mod <pair>` holding the
//! shared `common` module, the master's and the slave's robot modules (as
//! `master` and `slave`), and the controller `control` recorded as one body
//! ([`crate::record::record_pair`]).

use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};

use super::body;
use super::function::solve_calls;
use super::{Module, common_module, counts_tokens, doc, format};
use crate::control::Task;
use crate::frames::FramedRobot;
use crate::record::{Arm, GainField, PairCounts, PairRecording};
use crate::symbolic::Id;

/// What the pair's file says of itself, for the module's doc, and how its
/// controller is written.
pub(crate) struct PairHeader<'a> {
    /// The module's name.
    pub(crate) name: &'a str,
    /// The pair file's description.
    pub(crate) description: &'a str,
    /// The law, as the pair file names it.
    pub(crate) law: &'a str,
    /// The pair file, as the user named it.
    pub(crate) source: &'a str,
    /// The damping of the task-space laws' solves, as the pair file sets it.
    pub(crate) damping: crate::control::solve::Damping,
    /// The controller's fused variant (the arms' modules' own option).
    pub(crate) fma: super::Fma,
}

/// The `control_with_damping` function (with `fma`, fused under
/// `cfg(target_feature = "fma")` and unfused otherwise), `CONTROL_COUNTS`
/// (and `CONTROL_FUSED`), and whether the body calls the batched `sin_cos`.
fn controller(
    r: &PairRecording,
    counts: &PairCounts,
    task: &Task,
    law: &str,
    frames: [&FramedRobot; 2],
    runtime: bool,
    fma: super::Fma,
) -> (TokenStream, bool) {
    let dofs = [frames[0].dof(), frames[1].dof()];
    let components = task.components();
    let arms = [Arm::Master, Arm::Slave];
    let mut named: Vec<(String, Id)> = Vec::new();
    for (arm, tau) in arms.iter().zip([&r.tau_master, &r.tau_slave]) {
        named.extend(
            tau.iter()
                .enumerate()
                .map(|(j, &id)| (format!("tau_{}_{}", arm.name(), j + 1), id)),
        );
    }
    for (arm, system) in arms.iter().zip(&r.systems) {
        let a = arm.name();
        for (k, c) in components.iter().enumerate() {
            for j in 0..system.dof {
                named.push((
                    format!("jacobian_{a}_{}_{j}", c.name()),
                    system.jacobian[k * system.dof + j],
                ));
            }
        }
        for (k, c) in components.iter().enumerate() {
            named.push((format!("rhs_{a}_{}", c.name()), system.rhs[k]));
        }
        // By blocks, the body also computes each block's values.
        if let Some(blocks) = &system.blocks {
            for d in &blocks.diagonal {
                named.extend(d.jacobian.element_names(&[]).into_iter().zip(d.jacobian.ids()));
                named.extend(d.rhs.element_names(&[]).into_iter().zip(d.rhs.ids()));
            }
            named.extend(blocks.x.element_names(&[]).into_iter().zip(blocks.x.ids()));
            named.extend(blocks.det.element_names(&[]).into_iter().zip(blocks.det.ids()));
        }
    }
    // The numeric solves, made afresh for each variant of the body.
    let calls = || {
        let mut calls = Vec::new();
        for (arm, system) in arms.iter().zip(&r.systems) {
            calls.extend(solve_calls(
                system.jacobian.clone(),
                system.rhs.clone(),
                system.rows,
                system.blocks.as_ref(),
                Some(*arm),
            ));
        }
        calls
    };
    // Section labels name links by number: the two arms' joints differ.
    let most = dofs[0].max(dofs[1]);
    let joint_names: Vec<String> = (1..=most).map(|i| format!("joint {i}")).collect();
    let param_name = |arm: Option<Arm>, q| -> Ident {
        let robot = if arm == Some(Arm::Slave) { frames[1] } else { frames[0] };
        super::params::ident(robot, q)
    };
    // Each variant's body, whether it is fused, and its `cfg`.
    let bodies: Vec<(body::Body, bool, Option<TokenStream>)> = super::fused_variants(fma)
        .into_iter()
        .map(|(fuse, cfg)| {
            let style = body::Style {
                fuse,
                ..Default::default()
            };
            let b = body::body(&r.graph, &r.leaves, &named, &joint_names, &param_name, calls(), style);
            (b, fuse, cfg)
        })
        .collect();
    let damping_unused = r.systems.is_empty().then(|| quote!(let _ = damping;));
    // Runtime: the gains and both arms' parameters, read where the body needs them.
    let (runtime_args, runtime_pass, runtime_unused) = match runtime {
        true => (
            quote!(gains: &Gains, master_params: &master::Params, slave_params: &slave::Params,),
            quote!(gains, master_params, slave_params,),
            quote!(let _ = (gains, master_params, slave_params);),
        ),
        false => (quote!(), quote!(), quote!()),
    };
    let total = counts.total();
    let what = format!(
        "One cycle of the bilateral law `{law}`: from both arms' measured signals, both arms' torques \
         (the thesis's master-slave laws; the numeric solves of the task-space laws with the \
         singularity-robust inverse as `damping` says).\n\nOperations: {total} away from singularities \
         (`CONTROL_COUNTS`)."
    );
    let docs = doc(&what);
    let [kinematics, law_counts, solve, damped_solve, dynamics, total] = [
        counts.kinematics,
        counts.law,
        counts.solve,
        counts.damped_solve,
        counts.dynamics,
        total,
    ]
    .map(|c| counts_tokens(&c));
    let counts_doc = format!(
        " Operations of [`control`], by part: {} in all away from singularities.",
        counts.total()
    );
    let uses_batched_trig = bodies.iter().any(|(b, ..)| b.uses_batched_trig);
    let trig = uses_batched_trig.then(|| {
        quote!(
            use self::common::sin_cos;
        )
    });
    let float_methods = bodies.iter().any(|(b, ..)| b.float_methods).then(super::no_std_import);
    let fused_const = bodies.iter().find(|(_, fuse, _)| *fuse).map(|(b, ..)| {
        let n = Literal::usize_unsuffixed(b.fused);
        quote! {
            /// Multiply-adds that the fused [`control_with_damping`] (built with
            /// `target_feature = "fma"`) computes as one `mul_add` each: each is
            /// one multiplication and one addition of [`CONTROL_COUNTS`].
            pub const CONTROL_FUSED: usize = #n;
        }
    });
    let functions = bodies.iter().map(|(b, _, cfg)| {
        let statements = &b.statements;
        let (tm, rest) = b.outputs.split_at(dofs[0]);
        let ts = &rest[..dofs[1]];
        let unused = arms
            .iter()
            .filter(|a| !b.uses_arg.contains(&crate::record::Arg::Arm(**a)))
            .map(|a| format_ident!("{}", a.name()));
        quote! {
            #docs
            #cfg
            pub fn control_with_damping(
                master: &ArmSignals<MASTER_DOF>,
                slave: &ArmSignals<SLAVE_DOF>,
                #runtime_args
                damping: &Damping,
            ) -> Control {
                #(let _ = #unused;)*
                #damping_unused
                #runtime_unused
                #statements
                Control {
                    tau_master: SVector::from([#(#tm),*]),
                    tau_slave: SVector::from([#(#ts),*]),
                }
            }
        }
    });
    let tokens = quote! {
        #trig

        #float_methods

        #[doc = #counts_doc]
        pub const CONTROL_COUNTS: ControlCounts = ControlCounts {
            kinematics: #kinematics,
            law: #law_counts,
            solve: #solve,
            damped_solve: #damped_solve,
            dynamics: #dynamics,
            total: #total,
        };

        #fused_const

        #(#functions)*

        /// [`control_with_damping`] with the pair file's [`DAMPING`].
        pub fn control(master: &ArmSignals<MASTER_DOF>, slave: &ArmSignals<SLAVE_DOF>, #runtime_args) -> Control {
            control_with_damping(master, slave, #runtime_pass &DAMPING)
        }
    };
    (tokens, uses_batched_trig)
}

/// The generated module of a pair, not yet formatted: `arms` are the
/// master's and the slave's robot modules, made with
/// [`super::Common::Beside`] and named `master` and `slave`.
pub(crate) fn pair_module(
    header: &PairHeader,
    arms: [&Module; 2],
    frames: [&FramedRobot; 2],
    r: &PairRecording,
    counts: &PairCounts,
    task: &Task,
    gains: Option<&[GainField]>,
) -> TokenStream {
    let dofs = [frames[0].dof(), frames[1].dof()];
    let (control, trig) = controller(r, counts, task, header.law, frames, gains.is_some(), header.fma);
    let gains_struct = gains.map(gains_struct);
    let (w0, k0) = (super::literal(header.damping.w0), super::literal(header.damping.k0));
    let common = common_module(
        trig || arms.iter().any(|m| m.uses_batched_trig),
        true,
        false,
        super::ScalarType::F64,
    );
    let (master, slave) = (&arms[0].tokens, &arms[1].tokens);
    let name = format_ident!("{}", header.name);
    let (nm, ns) = (Literal::usize_unsuffixed(dofs[0]), Literal::usize_unsuffixed(dofs[1]));
    let module_doc = doc(&format!(
        "The master-slave pair `{}`, generated by symdyn {} from `{}`.\n\n{}\n\nLaw: `{}`. `master` and \
         `slave` are the arms' modules; `control` is the controller.",
        header.name,
        env!("CARGO_PKG_VERSION"),
        header.source,
        // Free text: brackets are not links.
        header
            .description
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
            .replace('[', "\\[")
            .replace(']', "\\]"),
        header.law,
    ));
    quote! {
        #module_doc
        #[allow(non_snake_case, clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal)]
        pub mod #name {
            pub use self::common::{Block, Damping, OpCounts, solve, solve_block, solve_blocks};

            use ::nalgebra::SVector;

            /// The master's joints.
            pub const MASTER_DOF: usize = #nm;

            /// The slave's joints.
            pub const SLAVE_DOF: usize = #ns;

            /// The singularity-robust inverse of the pair file (`damping`, else
            /// [`Damping::DEFAULT`]), as [`control`] uses it.
            pub const DAMPING: Damping = Damping { w0: #w0, k0: #k0 };

            /// What the controller reads of one arm per cycle.
            #[derive(Clone, Copy, Debug, PartialEq)]
            pub struct ArmSignals<const N: usize> {
                /// Joint positions (rad or m).
                pub q: [f64; N],
                /// Joint velocities.
                pub qd: [f64; N],
                /// Joint accelerations, measured or estimated (the laws need them).
                pub qdd: [f64; N],
                /// The measured wrench `[f; n]`, world coordinates at the tool point:
                /// for the master what the operator applies to it, for the slave what
                /// it applies to the object.
                pub wrench: [f64; 6],
            }

            /// Both arms' torques (N m) or forces (N).
            #[derive(Clone, Copy, Debug, PartialEq)]
            pub struct Control {
                /// The master's.
                pub tau_master: SVector<f64, MASTER_DOF>,
                /// The slave's.
                pub tau_slave: SVector<f64, SLAVE_DOF>,
            }

            /// The operations of [`control`] by part.
            #[derive(Clone, Copy, Debug, PartialEq, Eq)]
            pub struct ControlCounts {
                /// Both arms' kinematics: pose, J, J qd, Jdot qd, J qdd (and a
                /// virtual arm's inverse dynamics).
                pub kinematics: OpCounts,
                /// The law's algebra.
                pub law: OpCounts,
                /// Both numeric solves away from singularities.
                pub solve: OpCounts,
                /// Both with the singularity-robust inverse.
                pub damped_solve: OpCounts,
                /// Both inverse dynamics beyond the kinematics.
                pub dynamics: OpCounts,
                /// The cycle away from singularities.
                pub total: OpCounts,
            }

            #gains_struct

            #control

            #common

            #master

            #slave
        }
    }
}

/// `Gains` (runtime mode): one array field per gain vector of the law, and
/// the pair file's values as `Gains::FILE` and `Default`.
fn gains_struct(fields: &[GainField]) -> TokenStream {
    let decl = fields.iter().map(|g| {
        let (name, n) = (format_ident!("{}", g.name), Literal::usize_unsuffixed(g.values.len()));
        let d = format!(" {}.", g.what);
        quote!(#[doc = #d] pub #name: [f64; #n],)
    });
    let values = fields.iter().map(|g| {
        let name = format_ident!("{}", g.name);
        let v = g.values.iter().map(|&x| super::literal(x));
        quote!(#name: [#(#v),*],)
    });
    let len = Literal::usize_unsuffixed(fields.iter().map(|g| g.values.len()).sum());
    let mut names = Vec::new();
    let mut reads = Vec::new();
    let mut writes = Vec::new();
    let mut at = 0usize;
    for g in fields {
        let name = format_ident!("{}", g.name);
        let mut slots = Vec::new();
        for i in 0..g.values.len() {
            names.push(format!("{}[{i}]", g.name));
            let (k, j) = (Literal::usize_unsuffixed(i), Literal::usize_unsuffixed(at));
            reads.push(quote!(self.#name[#k]));
            slots.push(quote!(v[#j]));
            at += 1;
        }
        writes.push(quote!(#name: [#(#slots),*],));
    }
    quote! {
        /// The law's gains, read by [`control`] each cycle.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Gains {
            #(#decl)*
        }

        impl Gains {
            /// The pair file's gains.
            pub const FILE: Gains = Gains { #(#values)* };

            /// The number of gain values.
            pub const LEN: usize = #len;

            /// Every gain value's name (`k1[0]`, ...), in [`to_array`](Gains::to_array)'s order.
            pub const NAMES: [&'static str; #len] = [#(#names),*];

            /// Every gain value, in [`NAMES`](Gains::NAMES)' order.
            pub fn to_array(&self) -> [f64; #len] {
                [#(#reads),*]
            }

            /// The gains from [`to_array`](Gains::to_array)'s layout.
            pub fn from_array(v: [f64; #len]) -> Gains {
                Gains { #(#writes)* }
            }
        }

        impl Default for Gains {
            fn default() -> Gains {
                Gains::FILE
            }
        }
    }
}

/// The text of a generated file of pairs: an `@generated` header, then each
/// pair's module (each holding its own shared items).
pub(crate) fn pairs_file(modules: &[TokenStream]) -> String {
    format!(
        "// @generated by symdyn {}. Do not edit: regenerate from the pairs' YAML.\n\n{}",
        env!("CARGO_PKG_VERSION"),
        format(quote!(#(#modules)*))
    )
}
