//! Rust emission: one `pub mod <robot>` with the functions of DESIGN.md's
//! generated API, built with `quote` and formatted with `prettyplease`.
//!
//! The generated module depends only on nalgebra (for the output types), has no
//! allocation, no `unsafe` and no panicking operation; it is deterministic:
//! generating twice gives the same bytes.

pub mod body;
mod trig;

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

use crate::algorithms::Quantity;
use crate::count::OpCounts;
use crate::frames::FramedRobot;
use crate::frames::choose::{self, Candidate, FrameChoice};
use crate::generate::{Function, ParamMode, Recorded, record_function_on, regrouped_parameters};
use crate::model::Robot;
use crate::symbolic::InputKind;

/// What to generate.
#[derive(Clone, Debug)]
pub struct Options {
    /// Parameter mode.
    pub params: ParamMode,
    /// Link frames.
    pub frames: FrameChoice,
    /// How the source file is named in the docs (e.g. `robots/puma560.yaml`).
    pub source: String,
}

/// A generated module: its source and the recorded functions behind it.
pub struct Module {
    /// The module's name (the robot's).
    pub name: String,
    /// Formatted Rust source of `pub mod <name> { ... }`.
    pub source: String,
    /// The link frames used (the assignment's label).
    pub frames: String,
    /// The recorded functions, in emission order.
    pub functions: Vec<Recorded>,
}

/// The name of a runtime parameter's field.
pub fn param_field(robot: &FramedRobot, q: Quantity) -> String {
    const AXES: [&str; 3] = ["x", "y", "z"];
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

fn segment(robot: &FramedRobot, s: crate::algorithms::Segment) -> String {
    match s {
        crate::algorithms::Segment::Base => "base".to_string(),
        crate::algorithms::Segment::Tool => "tool".to_string(),
        crate::algorithms::Segment::Link(i) => robot.links[i].name.clone(),
    }
}

/// Every runtime parameter of `robot` in `mode`, with its YAML value, in a fixed order.
pub fn runtime_params(robot: &FramedRobot, mode: ParamMode) -> Vec<(Quantity, f64)> {
    let mut out = Vec::new();
    // Model::cast visits every constant once; collect those that are parameters.
    let _ = crate::algorithms::Model::<f64>::cast_with(robot, mode == ParamMode::Runtime, |q, v| {
        if mode.is_param(q, v) {
            out.push((q, v));
        }
        v
    });
    out.sort_by_key(|p| p.0);
    out
}

fn lit(v: f64) -> TokenStream {
    let l = Literal::f64_unsuffixed(v.abs());
    if v < 0.0 { quote!(-#l) } else { quote!(#l) }
}

fn counts_tokens(c: &OpCounts) -> TokenStream {
    let [mul, add, neg, div, sqrt, trig] = [c.mul, c.add, c.neg, c.div, c.sqrt, c.trig].map(Literal::usize_unsuffixed);
    quote!(OpCounts { mul: #mul, add: #add, neg: #neg, div: #div, sqrt: #sqrt, trig: #trig })
}

fn doc(text: &str) -> TokenStream {
    let lines = text.lines().map(|l| format!(" {l}").trim_end().to_string());
    quote!(#(#[doc = #lines])*)
}

/// Generates the module for `robot` with the link frames of `framed`.
pub fn module(robot: &Robot, options: &Options) -> Module {
    if matches!(options.params, ParamMode::General | ParamMode::AlphaFolded) {
        // No zero knowledge: the file's own D-H structure with every step kept.
        return module_in_frames(robot, &choose::general_candidate(robot), options);
    }
    let chosen = choose::resolve(robot, options.frames, options.params);
    emit_recorded(robot, &chosen.candidate, chosen.functions, options)
}

/// Generates the module for `robot` in the frames of `candidate`.
pub fn module_in_frames(robot: &Robot, candidate: &Candidate, options: &Options) -> Module {
    let functions = record_all(&candidate.robot, options.params);
    emit_recorded(robot, candidate, functions, options)
}

/// Every function of the API, recorded.
pub fn record_all(framed: &FramedRobot, mode: ParamMode) -> Vec<Recorded> {
    let base = regrouped_parameters(framed, mode);
    Function::ALL
        .iter()
        .map(|&f| record_function_on(framed, mode, f, base.as_deref()))
        .collect()
}

fn emit_recorded(robot: &Robot, candidate: &Candidate, functions: Vec<Recorded>, options: &Options) -> Module {
    let framed = &candidate.robot;
    let n = framed.dof();
    let joint_names: Vec<String> = framed.links.iter().map(|l| l.name.clone()).collect();
    let params = runtime_params(framed, options.params);
    let runtime = options.params != ParamMode::Folded;
    let param_ident = |q: Quantity| Ident::new(&param_field(framed, q), Span::call_site());

    let mut items = TokenStream::new();
    let dof = Literal::usize_unsuffixed(n);
    items.extend(quote! {
        use ::nalgebra::{ArrayStorage, Matrix3, SMatrix, SVector, Vector3, Vector6};

        /// Number of joints.
        pub const DOF: usize = #dof;

        /// Arithmetic operations of one generated function, as emitted: `add`
        /// counts additions and subtractions, `trig` counts the angles whose
        /// sine and cosine are taken (by the module's batched `sin_cos`, or a
        /// `sin_cos()`, `sin()` or `cos()` call).
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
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
            /// Angles whose sine and cosine are taken.
            pub trig: usize,
        }

        /// Orientation and position of the tool frame in the world frame.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Pose {
            /// Rotation matrix; its columns are the tool frame's axes in world coordinates.
            pub rotation: Matrix3<f64>,
            /// Position of the tool point, world coordinates (m).
            pub position: Vector3<f64>,
        }

        /// Every output of [`unified`] for one state.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Unified {
            /// Tool pose.
            pub pose: Pose,
            /// 6 x DOF Jacobian of the tool point, world coordinates, linear part on top.
            pub jacobian: SMatrix<f64, 6, DOF>,
            /// Tool velocity `J qd`: linear (m/s) then angular (rad/s).
            pub velocity: Vector6<f64>,
            /// `Jdot qd`: the tool point's acceleration at zero joint acceleration.
            pub jdot_qdot: Vector6<f64>,
            /// Joint torques (N m) or forces (N).
            pub tau: SVector<f64, DOF>,
            /// Joint-space inertia matrix M(q).
            pub mass_matrix: SMatrix<f64, DOF, DOF>,
        }
    });
    if runtime {
        let fields = params.iter().map(|(q, v)| {
            let f = param_ident(*q);
            let d = format!(" {} (YAML value {v:?}).", describe(framed, *q));
            quote!(#[doc = #d] pub #f: f64,)
        });
        let defaults = params.iter().map(|(q, v)| {
            let f = param_ident(*q);
            let v = lit(*v);
            quote!(#f: #v,)
        });
        let folded_note = " Masses, centres of mass, inertia entries and friction coefficients that are exactly \
                           zero in the YAML are folded into the code and have no field here; gravity is always a \
                           parameter.";
        let count = Literal::usize_unsuffixed(params.len());
        let names = params.iter().map(|(q, _)| param_field(framed, *q));
        let getters = params.iter().map(|(q, _)| {
            let f = param_ident(*q);
            quote!(self.#f)
        });
        let setters = params.iter().enumerate().map(|(k, (q, _))| {
            let f = param_ident(*q);
            let k = Literal::usize_unsuffixed(k);
            quote!(#f: values[#k],)
        });
        items.extend(quote! {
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
        });
    }
    for rec in &functions {
        let counts_name = format_ident!("{}_COUNTS", rec.function.name().to_uppercase());
        let counts = counts_tokens(&rec.counts);
        let d = format!(" Operations of [`{}`]: {}.", rec.function.name(), rec.counts);
        items.extend(quote! { #[doc = #d] pub const #counts_name: OpCounts = #counts; });
    }
    let mut uses_batched_trig = false;
    for rec in &functions {
        let (tokens, batched) = function(rec, n, &joint_names, runtime, &param_ident);
        items.extend(tokens);
        uses_batched_trig |= batched;
    }
    if uses_batched_trig {
        items.extend(trig::helper());
    }

    let name = format_ident!("{}", robot.name);
    let convention = match robot.convention {
        crate::model::Convention::Standard => "standard",
        crate::model::Convention::Modified => "modified",
    };
    let header = format!(
        "Kinematics and dynamics of `{}`, generated by symdyn {} from `{}`.\n\n\
         {}\n\n\
         D-H convention of the file: {convention}; link frames: {} ({}); \
         parameters: {}. Inputs are SI (rad, m); outputs in world coordinates: see each function.",
        robot.name,
        env!("CARGO_PKG_VERSION"),
        options.source,
        first_sentence(&robot.description),
        options.frames.name(),
        candidate.label,
        options.params.name(),
    );
    let header = doc(&header);
    let file = quote! {
        #header
        #[allow(non_snake_case, clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal)]
        pub mod #name {
            #items
        }
    };
    Module {
        name: robot.name.clone(),
        source: format(file),
        frames: candidate.label.clone(),
        functions,
    }
}

fn first_sentence(text: &str) -> String {
    let t = text.split_whitespace().collect::<Vec<_>>().join(" ");
    match t.find(". ") {
        Some(k) => t[..=k].to_string(),
        None => t,
    }
}

fn describe(robot: &FramedRobot, q: Quantity) -> String {
    let joint = |i: usize| robot.links[i].name.as_str();
    match q {
        Quantity::Mass(i) => format!("Mass of the link moved by `{}` (kg)", joint(i)),
        Quantity::Com(i, k) => format!("Centre of mass of link `{}`, {} (m)", joint(i), ["x", "y", "z"][k]),
        Quantity::Inertia(i, r, c) => format!(
            "Inertia of link `{}` about its centre of mass, entry {} (kg m^2)",
            joint(i),
            ["x", "y", "z"][r].to_string() + ["x", "y", "z"][c]
        ),
        Quantity::Viscous(i) => format!("Viscous friction of `{}`", joint(i)),
        Quantity::Gravity(k) => format!("Gravity, world {} (m/s^2)", ["x", "y", "z"][k]),
        Quantity::JointOffset(i) => format!("Joint variable offset of `{}`", joint(i)),
        Quantity::Translation(seg, step, k) => {
            format!(
                "Translation step {step} of `{}`, {} (m)",
                segment(robot, seg),
                ["x", "y", "z"][k]
            )
        }
        Quantity::RotationCos(seg, step) => format!("Cosine of rotation step {step} of `{}`", segment(robot, seg)),
        Quantity::RotationSin(seg, step) => format!("Sine of rotation step {step} of `{}`", segment(robot, seg)),
    }
}

fn function(
    rec: &Recorded,
    n: usize,
    joint_names: &[String],
    runtime: bool,
    param_ident: &dyn Fn(Quantity) -> Ident,
) -> (TokenStream, bool) {
    let b = body::body(&rec.graph, &rec.outputs, joint_names, param_ident);
    let name = format_ident!("{}", rec.function.name());
    let o = &b.outputs;
    let args = rec.function.inputs().iter().map(|k| {
        let v = Ident::new(k.name(), Span::call_site());
        match k {
            InputKind::Wrench => quote!(#v: &[f64; 6]),
            _ => quote!(#v: &[f64; DOF]),
        }
    });
    let unused = rec
        .function
        .inputs()
        .iter()
        .filter(|k| !b.uses_input.contains_key(k))
        .map(|k| Ident::new(k.name(), Span::call_site()));
    let (params_arg, params_unused) = if runtime {
        (
            quote!(, params: &Params),
            (!b.uses_params).then(|| quote!(let _ = params;)),
        )
    } else {
        (quote!(), None)
    };
    let pose = |o: &[TokenStream]| {
        let (r, p) = (&o[..9], &o[9..12]);
        quote!(Pose { rotation: Matrix3::new(#(#r),*), position: Vector3::new(#(#p),*) })
    };
    // Column-major storage from row-major outputs.
    let matrix = |o: &[TokenStream], rows: usize, cols: usize| {
        let columns = (0..cols).map(|c| {
            let col = (0..rows).map(|r| &o[r * cols + c]);
            quote!([#(#col),*])
        });
        quote!(SMatrix::from_array_storage(ArrayStorage([#(#columns),*])))
    };
    let vector = |o: &[TokenStream]| quote!(SVector::from_array_storage(ArrayStorage([[#(#o),*]])));
    let six = |o: &[TokenStream]| quote!(Vector6::new(#(#o),*));
    let (ret, value, what) = match rec.function {
        Function::ForwardKinematics => (quote!(Pose), pose(o), "The pose of the tool frame in the world frame."),
        Function::Jacobian => (
            quote!(SMatrix<f64, 6, DOF>),
            matrix(o, 6, n),
            "The 6 x DOF Jacobian of the tool point in world coordinates: linear velocity on top, angular below.",
        ),
        Function::TipVelocity => (
            quote!(Vector6<f64>),
            six(o),
            "The tool velocity `J qd`: linear velocity of the tool point, then angular velocity, world coordinates.",
        ),
        Function::JdotQdot => (
            quote!(Vector6<f64>),
            six(o),
            "`Jdot qd`: the classical acceleration of the tool point (and the angular acceleration) at zero \
             joint acceleration, world coordinates.",
        ),
        Function::InverseDynamics => (
            quote!(SVector<f64, DOF>),
            vector(o),
            "Joint torques (forces for prismatic joints) for the acceleration `qdd` at `(q, qd)`, with gravity, \
             viscous friction, and the tool applying `wrench` = `[fx, fy, fz, nx, ny, nz]` (world coordinates, at \
             the tool point) to the environment.",
        ),
        Function::MassMatrix => (
            quote!(SMatrix<f64, DOF, DOF>),
            matrix(o, n, n),
            "The joint-space inertia matrix M(q).",
        ),
        Function::InverseDynamicsWithoutWrench => unreachable!("counted for the tables, never emitted"),
        Function::Unified => {
            let k = 12 + 6 * n;
            let value = {
                let (p, j) = (pose(&o[..12]), matrix(&o[12..k], 6, n));
                let (v, a) = (six(&o[k..k + 6]), six(&o[k + 6..k + 12]));
                let t = vector(&o[k + 12..k + 12 + n]);
                let m = matrix(&o[k + 12 + n..], n, n);
                quote!(Unified { pose: #p, jacobian: #j, velocity: #v, jdot_qdot: #a, tau: #t, mass_matrix: #m })
            };
            (
                quote!(Unified),
                value,
                "Every output for one state, computed in one body that shares all common work (the thesis's \
                 unified computation, Table 7.2 Case B): pose, Jacobian, `J qd`, `Jdot qd`, torques (as \
                 [`inverse_dynamics`]) and M(q).",
            )
        }
    };
    let docs = doc(&format!(
        "{what}\n\nAlgorithm: {}.\nOperations: {}.{}",
        rec.algorithm,
        rec.counts,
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
            #value
        }
    };
    (tokens, b.uses_batched_trig)
}

/// The text of a generated file: an `@generated` header, then the modules.
pub fn generated_file(modules: &[Module]) -> String {
    let mut out = format!(
        "// @generated by symdyn {}. Do not edit: regenerate from the robot's YAML.\n\n",
        env!("CARGO_PKG_VERSION")
    );
    for (k, m) in modules.iter().enumerate() {
        if k > 0 {
            out.push('\n');
        }
        out.push_str(&m.source);
    }
    out
}

/// prettyplease, then the section markers become comments.
fn format(tokens: TokenStream) -> String {
    let file: syn::File = syn::parse2(tokens).expect("generated tokens parse as a file");
    let text = prettyplease::unparse(&file);
    let marker = format!("{}!(\"", body::SECTION_MARKER);
    let mut out = String::with_capacity(text.len());
    for line in text.lines() {
        let trimmed = line.trim_start();
        if let Some(rest) = trimmed.strip_prefix(&marker) {
            let indent = &line[..line.len() - trimmed.len()];
            let label = rest.trim_end_matches("\");");
            if !out.ends_with("{\n") {
                out.push('\n');
            }
            out.push_str(&format!("{indent}// {label}\n"));
        } else {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}
