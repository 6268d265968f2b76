//! `symdyn-no-std`: generated modules in a `#![no_std]` crate (issue 16 item
//! 5), with nalgebra's default features off (`default-features = false,
//! features = ["libm"]`): the committed snapshots of codegen/tests/snapshots/
//! (which `emit::tests::snapshots_are_current` keeps equal to what symdyn
//! generates), the PUMA 560 and the Stanford arm folded and with runtime
//! parameters in `f64`, and both folded in `f32`.
//!
//! In the workspace's build nalgebra is compiled once for every member, with
//! its `std` feature (the other members want it), and a `#![no_std]` crate
//! can then still call std's float methods; tests/no_std.rs therefore also
//! builds this crate alone (`cargo build -p symdyn-no-std`), where nalgebra
//! has no `std`, and checks the values in a std test harness.
#![no_std]
#![deny(warnings)]

/// The PUMA 560, folded parameters, `f64`.
pub mod puma560_f64 {
    include!("../../codegen/tests/snapshots/puma560_folded.rs");
}

/// The PUMA 560, runtime parameters, `f64`.
pub mod puma560_runtime_f64 {
    include!("../../codegen/tests/snapshots/puma560_runtime.rs");
}

/// The PUMA 560, folded parameters, `f32`.
pub mod puma560_f32 {
    include!("../../codegen/tests/snapshots/puma560_f32.rs");
}

/// The Stanford arm, folded parameters, `f64`.
pub mod stanford_f64 {
    include!("../../codegen/tests/snapshots/stanford_folded.rs");
}

/// The Stanford arm, runtime parameters, `f64`.
pub mod stanford_runtime_f64 {
    include!("../../codegen/tests/snapshots/stanford_runtime.rs");
}

/// The Stanford arm, folded parameters, `f32`.
pub mod stanford_f32 {
    include!("../../codegen/tests/snapshots/stanford_f32.rs");
}
