//! The runtime parameters of a module: which constants are fields of
//! `Params`, their names, docs and YAML values, and the struct itself.

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

use super::literal;
use crate::frames::FramedRobot;
use crate::record::Mode;
use crate::recursions::{Model, Quantity, Segment};

const AXES: [&str; 3] = ["x", "y", "z"];

/// The name of a runtime parameter's field.
pub(crate) fn field(robot: &FramedRobot, q: Quantity) -> String {
    const TENSOR: [[&str; 3]; 3] = [["xx", "xy", "xz"], ["xy", "yy", "yz"], ["xz", "yz", "zz"]];
    let joint = |i: usize| robot.links[i].name.as_str();
    match q {
        Quantity::Mass(i) => format!("{}_mass", joint(i)),
        Quantity::Com(i, k) => format!("{}_com_{}", joint(i), AXES[k]),
        Quantity::Inertia(i, r, c) => format!("{}_inertia_{}", joint(i), TENSOR[r][c]),
        Quantity::Viscous(i) => format!("{}_viscous", joint(i)),
        Quantity::Gravity(k) => format!("gravity_{}", AXES[k]),
        Quantity::JointOffset(i) => format!("{}_offset", joint(i)),
        Quantity::Translation(seg, step, k) => format!("{}_step{step}_{}", segment(robot, seg), AXES[k]),
        Quantity::RotationCos(seg, step) => format!("{}_step{step}_cos", segment(robot, seg)),
        Quantity::RotationSin(seg, step) => format!("{}_step{step}_sin", segment(robot, seg)),
    }
}

/// The field as an identifier.
pub(crate) fn ident(robot: &FramedRobot, q: Quantity) -> Ident {
    Ident::new(&field(robot, q), Span::call_site())
}

fn segment(robot: &FramedRobot, s: Segment) -> String {
    match s {
        Segment::Base => "base".to_string(),
        Segment::Tool => "tool".to_string(),
        Segment::Link(i) => robot.links[i].name.clone(),
    }
}

/// What a parameter is, for its doc comment.
fn describe(robot: &FramedRobot, q: Quantity) -> String {
    let joint = |i: usize| robot.links[i].name.as_str();
    match q {
        Quantity::Mass(i) => format!("Mass of the link moved by `{}` (kg)", joint(i)),
        Quantity::Com(i, k) => format!("Centre of mass of link `{}`, {} (m)", joint(i), AXES[k]),
        Quantity::Inertia(i, r, c) => format!(
            "Inertia of link `{}` about its centre of mass, entry {}{} (kg m^2)",
            joint(i),
            AXES[r],
            AXES[c]
        ),
        Quantity::Viscous(i) => format!("Viscous friction of `{}`", joint(i)),
        Quantity::Gravity(k) => format!("Gravity, world {} (m/s^2)", AXES[k]),
        Quantity::JointOffset(i) => format!("Joint variable offset of `{}`", joint(i)),
        Quantity::Translation(seg, step, k) => {
            format!("Translation step {step} of `{}`, {} (m)", segment(robot, seg), AXES[k])
        }
        Quantity::RotationCos(seg, step) => format!("Cosine of rotation step {step} of `{}`", segment(robot, seg)),
        Quantity::RotationSin(seg, step) => format!("Sine of rotation step {step} of `{}`", segment(robot, seg)),
    }
}

/// Every runtime parameter of `robot` in `mode`, with its YAML value, in a fixed order.
pub(crate) fn runtime_params(robot: &FramedRobot, mode: Mode) -> Vec<(Quantity, f64)> {
    let mut out = Vec::new();
    // Model::cast visits every constant once; collect those that are parameters.
    let _ = Model::<f64>::cast(robot, mode.inertials(), |q, v| {
        if mode.is_param(q, v) {
            out.push((q, v));
        }
        v
    });
    out.sort_by_key(|p| p.0);
    out
}

/// The `Params` struct, its `Default` (the YAML's values) and its array conversions.
pub(crate) fn params_struct(robot: &FramedRobot, params: &[(Quantity, f64)]) -> TokenStream {
    let fields = params.iter().map(|&(q, v)| {
        let f = ident(robot, q);
        let d = format!(" {} (YAML value {v:?}).", describe(robot, q));
        quote!(#[doc = #d] pub #f: f64,)
    });
    let defaults = params.iter().map(|&(q, v)| {
        let f = ident(robot, q);
        let v = literal(v);
        quote!(#f: #v,)
    });
    let folded_note = " Masses, centres of mass, inertia entries and friction coefficients that are exactly \
                       zero in the YAML are folded into the code and have no field here; gravity is always a \
                       parameter.";
    let count = Literal::usize_unsuffixed(params.len());
    let names = params.iter().map(|&(q, _)| field(robot, q));
    let getters = params.iter().map(|&(q, _)| {
        let f = ident(robot, q);
        quote!(self.#f)
    });
    let setters = params.iter().enumerate().map(|(k, &(q, _))| {
        let f = ident(robot, q);
        let k = Literal::usize_unsuffixed(k);
        quote!(#f: values[#k],)
    });
    quote! {
        /// The runtime parameters: inertials (inertia about the centre of mass, link-frame axes),
        /// gravity (world coordinates) and viscous friction. `Params::default()` holds the YAML's values.
        ///
        #[doc = #folded_note]
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Params {
            #(#fields)*
        }

        impl Default for Params {
            fn default() -> Self {
                Params { #(#defaults)* }
            }
        }

        impl Params {
            /// Number of parameters.
            pub const LEN: usize = #count;
            /// The field names, in the order of [`Params::to_array`].
            pub const NAMES: [&'static str; #count] = [#(#names),*];

            /// The parameters as a vector (order of [`Params::NAMES`]).
            pub fn to_array(self) -> [f64; #count] {
                [#(#getters),*]
            }

            /// Parameters from a vector (order of [`Params::NAMES`]).
            pub fn from_array(values: [f64; #count]) -> Params {
                Params { #(#setters)* }
            }
        }
    }
}
