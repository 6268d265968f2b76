//! One generated function: signature, doc, body and return value, with the
//! layout of the return value derived from the recorded outputs' types.

use proc_macro2::{Ident, Span, TokenStream};
use quote::{format_ident, quote};

use super::body::{self, ParamName};
use super::doc;
use crate::record::{Dim, Function, Recorded, Value};

/// What each function computes, for its doc comment.
fn what(f: Function) -> &'static str {
    match f {
        Function::ForwardKinematics => "The pose of the tool frame in the world frame.",
        Function::Jacobian => {
            "The 6 x DOF Jacobian of the tool point in world coordinates: linear velocity on top, angular below."
        }
        Function::TipVelocity => {
            "The tool velocity `J qd`: linear velocity of the tool point, then angular velocity, world coordinates."
        }
        Function::JdotQdot => {
            "`Jdot qd`: the classical acceleration of the tool point (and the angular acceleration) at zero \
             joint acceleration, world coordinates."
        }
        Function::InverseDynamics => {
            "Joint torques (forces for prismatic joints) for the acceleration `qdd` at `(q, qd)`, with gravity, \
             viscous friction, and the tool applying `wrench` = `[fx, fy, fz, nx, ny, nz]` (world coordinates, at \
             the tool point) to the environment."
        }
        Function::MassMatrix => "The joint-space inertia matrix M(q).",
        Function::Unified => {
            "Every output for one state, computed in one body that shares all common work (the thesis's \
             unified computation, Table 7.2 Case B): pose, Jacobian, `J qd`, `Jdot qd`, torques (as \
             [`inverse_dynamics`]) and M(q)."
        }
    }
}

/// The name of the struct a function returns when it has several outputs.
fn struct_name(f: Function) -> &'static str {
    match f {
        Function::Unified => "Unified",
        _ => unreachable!("only unified returns a struct"),
    }
}

fn dim(d: Dim) -> TokenStream {
    match d {
        Dim::Dof => quote!(DOF),
        Dim::Fixed(n) => {
            let n = proc_macro2::Literal::usize_unsuffixed(n);
            quote!(#n)
        }
    }
}

/// A value's type and its constructor from the atoms of its elements.
fn value(v: &Value, o: &[TokenStream], dof: usize) -> (TokenStream, TokenStream) {
    match v {
        Value::Pose { .. } => {
            let (r, p) = (&o[..9], &o[9..12]);
            (
                quote!(Pose),
                quote!(Pose { rotation: Matrix3::new(#(#r),*), position: Vector3::new(#(#p),*) }),
            )
        }
        Value::Matrix { rows, cols, .. } => {
            // Column-major storage from row-major elements.
            let (r, c) = (rows.of(dof), cols.of(dof));
            let columns = (0..c).map(|j| {
                let col = (0..r).map(|i| &o[i * c + j]);
                quote!([#(#col),*])
            });
            let (rt, ct) = (dim(*rows), dim(*cols));
            (
                quote!(SMatrix<f64, #rt, #ct>),
                quote!(SMatrix::from_array_storage(ArrayStorage([#(#columns),*]))),
            )
        }
        Value::Six { .. } => (quote!(Vector6<f64>), quote!(Vector6::new(#(#o),*))),
        Value::Joints { .. } => (
            quote!(SVector<f64, DOF>),
            quote!(SVector::from_array_storage(ArrayStorage([[#(#o),*]]))),
        ),
    }
}

/// The function `rec` as tokens, and whether it calls the batched `sin_cos`.
pub(crate) fn function(
    rec: &Recorded,
    joint_names: &[String],
    runtime: bool,
    param_name: ParamName,
) -> (TokenStream, bool) {
    let r = &rec.recording;
    let dof = joint_names.len();
    // Every output element with the name of its variable.
    let named: Vec<(String, crate::symbolic::Id)> = r
        .outputs
        .fields
        .iter()
        .flat_map(|(_, v)| v.element_names(joint_names).into_iter().zip(v.ids()))
        .collect();
    let b = body::body(&r.graph, &r.leaves, &named, joint_names, param_name);
    let name = format_ident!("{}", rec.function.name());
    let args = rec.function.args().iter().map(|arg| {
        let v = Ident::new(arg.name(), Span::call_site());
        if arg.per_joint() {
            quote!(#v: &[f64; DOF])
        } else {
            quote!(#v: &[f64; 6])
        }
    });
    let unused = rec
        .function
        .args()
        .iter()
        .filter(|arg| !b.uses_arg.contains(arg))
        .map(|arg| Ident::new(arg.name(), Span::call_site()));
    let (params_arg, params_unused) = if runtime {
        (
            quote!(, params: &Params),
            (!b.uses_params).then(|| quote!(let _ = params;)),
        )
    } else {
        (quote!(), None)
    };
    // The atoms of each output value, in layout order.
    let mut atoms = b.outputs.iter().cloned();
    let values: Vec<(&str, TokenStream, TokenStream)> = r
        .outputs
        .fields
        .iter()
        .map(|(field, v)| {
            let o: Vec<TokenStream> = atoms.by_ref().take(v.ids().len()).collect();
            let (ty, ctor) = value(v, &o, dof);
            (*field, ty, ctor)
        })
        .collect();
    let (ret, result) = match values.as_slice() {
        [(_, ty, ctor)] => (ty.clone(), ctor.clone()),
        fields => {
            let s = Ident::new(struct_name(rec.function), Span::call_site());
            let inits = fields.iter().map(|(f, _, ctor)| {
                let f = Ident::new(f, Span::call_site());
                quote!(#f: #ctor)
            });
            (quote!(#s), quote!(#s { #(#inits),* }))
        }
    };
    let docs = doc(&format!(
        "{}\n\nAlgorithm: {}.\nOperations: {}.{}",
        what(rec.function),
        rec.variant,
        r.counts,
        if runtime {
            "\nConstants marked as parameters are read from `params`."
        } else {
            ""
        }
    ));
    let statements = &b.statements;
    let tokens = quote! {
        #docs
        pub fn #name(#(#args),* #params_arg) -> #ret {
            #(let _ = #unused;)*
            #params_unused
            #statements
            #result
        }
    };
    (tokens, b.uses_batched_trig)
}
