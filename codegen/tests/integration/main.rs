//! symdyn's integration tests, as a user of its public API sees it: one test
//! binary, its modules sharing [`helpers`].
//!
//! - [`physics`]: independent physics checks of the generic recursion;
//! - [`analysis`]: chapter 2's analyses of 1-DOF laws against the control specification;
//! - [`manipulability`]: chapter 4's and 5.6's manipulability indices against the control
//!   specification and independent computations;
//! - [`control`]: the control cycle's pieces against independent references, and `symdyn rac`;
//! - [`bilateral`]: the designed closed-loop properties of the master-slave laws;
//! - [`pairs`]: pair files, their located errors, and `symdyn control`;
//! - [`scenarios`]: scenario files and their located errors;
//! - [`simulation`]: closed-loop simulations against the control specification's references,
//!   and `symdyn simulate`, `symdyn analyze`;
//! - `plot`: the figures' files (with the `plot` feature);
//! - [`mutation`]: seeded mutations of every shipped robot, pair and scenario file through the
//!   loaders and the pipeline: no panic, no hang, a located error or a module that parses, a few
//!   such modules compiled by cargo under `deny(warnings)` (issue 17);
//! - [`reliability`]: bounded generation, file limits, the macros' entry on mutated files, robot files
//!   named outside the crate, the same bytes in every run (issue 17);
//! - [`toolbox`]: the generic recursion against Robotics Toolbox for Python;
//! - [`base_parameters`]: the regrouped inertial parameters;
//! - [`regressor`]: the identification regressor against the torques' changes with each parameter;
//! - [`yaml_errors`]: one test per kind of bad input, each message whole;
//! - [`urdf`]: URDF import against Pinocchio, its zeros, its entry points and its located errors;
//! - [`cli`]: the command line as a user runs it;
//! - [`as_a_user`]: crates that use the macro and the Builder, built by cargo.

mod analysis;
mod as_a_user;
mod base_parameters;
mod bilateral;
mod cli;
mod control;
mod helpers;
mod manipulability;
mod mutation;
mod pairs;
mod physics;
#[cfg(feature = "plot")]
mod plot;
mod regressor;
mod reliability;
mod scenarios;
mod simulation;
mod toolbox;
mod urdf;
mod yaml_errors;
