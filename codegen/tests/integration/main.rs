//! symdyn's integration tests, as a user of its public API sees it: one test
//! binary, its modules sharing [`helpers`].
//!
//! - [`physics`]: independent physics checks of the generic recursion;
//! - [`analysis`]: chapter 2's analyses of 1-DOF laws against the control specification;
//! - [`control`]: the control cycle's pieces against independent references, and `symdyn rac`;
//! - [`bilateral`]: the designed closed-loop properties of the master-slave laws;
//! - [`pairs`]: pair files, their located errors, and `symdyn control`;
//! - [`toolbox`]: the generic recursion against Robotics Toolbox for Python;
//! - [`base_parameters`]: the regrouped inertial parameters;
//! - [`yaml_errors`]: one test per kind of bad input, each message whole;
//! - [`cli`]: the command line as a user runs it;
//! - [`as_a_user`]: crates that use the macro and the Builder, built by cargo.

mod analysis;
mod as_a_user;
mod base_parameters;
mod bilateral;
mod cli;
mod control;
mod helpers;
mod pairs;
mod physics;
mod toolbox;
mod yaml_errors;
