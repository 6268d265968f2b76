//! # symdyn
//!
//! symdyn reads a serial robot arm described by Denavit-Hartenberg parameters
//! in YAML and generates specialized, straight-line Rust for its kinematics and
//! dynamics (Yokokohji 1991, chapters 7 and 9): every zero and unit term folded
//! away, every operation counted, every output checked against a generic
//! recursion. There are three ways in; all three run the same pipeline and give
//! the same code for the same options.
//!
//! ## 1. A build script
//!
//! With `symdyn` as a build-dependency and `nalgebra` as a dependency, the
//! build script turns each YAML file into `OUT_DIR/<robot>.rs`, like
//! prost-build does for `.proto` files:
//!
//! ```no_run
//! // build.rs
//! fn main() -> Result<(), symdyn::Error> {
//!     symdyn::Builder::new()
//!         .params(symdyn::ParamMode::Folded) // or Runtime: inertials, gravity, friction in a `Params` struct
//!         .compile(&["robots/puma560.yaml"])
//! }
//! ```
//!
//! ```text
//! // src/lib.rs
//! include!(concat!(env!("OUT_DIR"), "/robots.rs"));
//!
//! pub fn torques(q: &[f64; 6], qd: &[f64; 6], qdd: &[f64; 6]) -> nalgebra::SVector<f64, 6> {
//!     puma560::inverse_dynamics(q, qd, qdd, &[0.0; 6])
//! }
//! ```
//!
//! The files are rewritten only when their bytes change, `cargo:rerun-if-changed`
//! is printed for every YAML read, and an invalid file fails the build with
//! every problem located (`cargo::error=arm.yaml:7:13: error: joints[0].link.mass: ...`).
//! (`codegen/tests/as_a_user.rs` builds exactly such a crate.)
//!
//! ## 2. The `robot!()` macro
//!
//! With `symdyn-macros` and `nalgebra` as dependencies; the path is relative to
//! the crate's `Cargo.toml`:
//!
//! ```
//! symdyn_macros::robot!("../robots/planar2.yaml");
//!
//! let tau = planar2::inverse_dynamics(&[0.3, -0.5], &[1.0, 0.5], &[0.0, 2.0], &[0.0; 6]);
//! let m = planar2::mass_matrix(&[0.3, -0.5]);
//! assert!((m - m.transpose()).norm() < 1e-12);
//! println!("{tau} needs {} multiplications", planar2::INVERSE_DYNAMICS_COUNTS.mul);
//! ```
//!
//! Options: `robot!(path = "...", params = runtime)`. Errors are compile errors
//! at the path, with the YAML's line, column and field.
//!
//! ## 3. The command line
//!
//! ```text
//! cargo run --release -p symdyn -- table                       # operation counts beside published ones
//! cargo run --release -p symdyn -- emit robots/puma560.yaml    # the generated module
//! cargo run --release -p symdyn -- eval robots/puma560.yaml --states states.json
//! ```
//!
//! The same commands from Rust:
//!
//! ```
//! use symdyn::cli::{Command, execute};
//! execute(&Command::Table { robots: vec!["../robots/stanford.yaml".into()], json: true, tip: None }).unwrap();
//! ```
//!
//! ## The generic recursion
//!
//! ```text
//! YAML --load+validate--> Robot --frames--> FramedRobot --cast--> Model<S> --recursions--> outputs
//! ```
//!
//! Every algorithm is written once over [`Scalar`](recursions::Scalar): with
//! `f64` it is the reference, with the symbolic scalar it records the graph
//! that is emitted.
//!
//! ```
//! use symdyn::{Robot, FramedRobot, recursions::{self, Model}};
//! let robot = Robot::from_yaml_str(r#"
//! name: pendulum
//! convention: standard
//! joints:
//!   - { name: swing, type: revolute, a: 1.0, alpha: 0, d: 0, theta: 0,
//!       link: { mass: 2.0, com: [-0.5, 0, 0] } }
//! "#, "pendulum.yaml").unwrap();
//! let model = Model::numeric(&FramedRobot::as_written(&robot));
//! let tau = recursions::unified::inverse_dynamics(&model, &[0.0], &[0.0], &[0.0], None);
//! // Horizontal pendulum, gravity along -z of the world, joint axis along z: no torque.
//! assert!(tau[0].abs() < 1e-12);
//! ```
#![deny(missing_docs)]

// Layers, each importing only those above it in this list (checked by the
// test `layers` in tests.rs):
//   scalar, spatial, error       the scalar algebra, small vectors, errors
//   parallel                     work over the cores, in a fixed order
//   model                        YAML in, physical arm out
//   frames                       geometry and assignment of link frames
//   recursions                   the algorithms, generic over Scalar
//   control                      control cycles and laws, generic over Scalar
//   pair                         master-slave pair files in, checked laws out
//   scenario                     scenario files in (a pair and its surroundings)
//   symbolic                     the expression graph (knows no robot)
//   passes, count                factoring; operation counts
//   record                       the recursions recorded, variants kept
//   choose                       frame choices that need recorded counts
//   emit                         Rust from recorded functions
//   pipeline                     load -> frames -> record -> choose -> emit
//   builder, macro_support, commands, cli   the entry points
//   analysis                     chapter 2's analyses of 1-DOF laws (numeric)
//   simulate                     closed-loop simulation of a scenario (numeric)
pub mod analysis;
mod builder;
mod choose;
#[cfg(feature = "cli")]
pub mod cli;
#[cfg(feature = "cli")]
mod commands;
pub mod control;
mod count;
mod emit;
mod error;
mod frames;
#[doc(hidden)]
pub mod macro_support;
mod model;
mod pair;
mod parallel;
mod passes;
mod pipeline;
#[cfg(feature = "plot")]
pub mod plot;
mod record;
pub mod recursions;
mod scalar;
pub mod scenario;
pub mod simulate;
mod spatial;
mod symbolic;
#[cfg(test)]
mod tests;

pub use builder::{Builder, EXAMPLE_YAML, GeneratedFile};
pub use emit::ScalarType;
pub use error::{Diagnostic, Error, LoadError, PairError, ScenarioError, Severity, StateProblem};
pub use frames::FramedRobot;
pub use frames::enumerate::FrameChoice;
pub use model::{Angle, Convention, Inertial, Joint, JointKind, Robot, TaskComponent, Transform, urdf};
pub use pair::PairSpec;
pub use pipeline::{Source, framed, load, runtime_parameters};
pub use record::ParamMode;
pub use scenario::ScenarioSpec;
