//! The `#![no_std]` crate no-std/ (generated modules with nalgebra's default
//! features off, issue 16 item 5): built alone, where nalgebra really has no
//! `std` (in the workspace's build it shares the other members' nalgebra,
//! which has), and its functions compute what the generated crate's do.

use std::path::PathBuf;
use std::process::Command;

use symdyn_test_support::workspace_root;

/// `cargo <args>` in the workspace, its own target directory (the build
/// running these tests holds the lock of the usual one), offline.
fn cargo(args: &[&str]) -> std::process::Output {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("target"))
        .join("no-std");
    Command::new(cargo)
        .args(args)
        .args(["--offline", "--locked", "-p", "symdyn-no-std"])
        .env("CARGO_TARGET_DIR", target)
        .current_dir(workspace_root())
        .output()
        .expect("run cargo")
}

/// Built alone, no package the crate depends on has the `std` feature, and
/// the crate builds: the generated modules need nothing of `std`.
#[test]
fn the_no_std_crate_builds_without_std() {
    let tree = cargo(&["tree", "-e", "normal,features", "--prefix", "none", "-f", "{p} [{f}]"]);
    assert!(tree.status.success(), "{}", String::from_utf8_lossy(&tree.stderr));
    let tree = String::from_utf8(tree.stdout).unwrap();
    assert!(tree.lines().any(|l| l.starts_with("nalgebra v")), "{tree}");
    for line in tree.lines() {
        let features = line.split_once('[').map_or("", |(_, f)| f);
        assert!(
            !features.trim_end_matches(']').split(',').any(|f| f == "std"),
            "a dependency with std: {line}"
        );
    }
    let build = cargo(&["build", "--release"]);
    assert!(
        build.status.success(),
        "the #![no_std] crate does not build:\n{}",
        String::from_utf8_lossy(&build.stderr)
    );
}

const Q: [f64; 6] = [0.3, -0.7, 0.2, 1.1, -0.4, 0.9];
const QD: [f64; 6] = [0.5, 1.0, -0.3, 0.2, -1.5, 0.7];
const QDD: [f64; 6] = [-1.0, 0.4, 2.0, 0.1, 0.3, -0.6];
const W: [f64; 6] = [3.0, -1.0, 2.0, 0.2, 0.1, -0.3];

/// The `f64` modules are the generated crate's, bit for bit; the `f32` ones
/// equal the generated crate's `f32` modules (the same code) and are near the
/// `f64` ones.
#[test]
fn the_no_std_modules_compute_what_the_generated_crate_computes() {
    use symdyn_generated::{f32 as single, folded, runtime};
    use symdyn_no_std::{puma560_f32, puma560_f64, puma560_runtime_f64, stanford_f32, stanford_f64};
    let (a, b) = (
        puma560_f64::puma560::inverse_dynamics(&Q, &QD, &QDD, &W),
        folded::puma560::inverse_dynamics(&Q, &QD, &QDD, &W),
    );
    assert_eq!(a, b);
    assert_eq!(puma560_f64::puma560::mass_matrix(&Q), folded::puma560::mass_matrix(&Q));
    let (a, b) = (
        stanford_f64::stanford::unified(&Q, &QD, &QDD, &W),
        folded::stanford::unified(&Q, &QD, &QDD, &W),
    );
    assert_eq!((a.jacobian, a.tau, a.mass_matrix), (b.jacobian, b.tau, b.mass_matrix));
    let params = puma560_runtime_f64::puma560::Params::default();
    let gp = runtime::puma560::Params::default();
    assert_eq!(
        puma560_runtime_f64::puma560::inverse_dynamics(&Q, &QD, &QDD, &W, &params),
        runtime::puma560::inverse_dynamics(&Q, &QD, &QDD, &W, &gp)
    );
    // The control cycle (the numeric solve's square root is nalgebra's in no_std).
    let pose = puma560_f64::puma560::forward_kinematics(&Q);
    let target = puma560_f64::puma560::Target::at_rest(&pose);
    let gains = puma560_f64::puma560::Gains::critically_damped(10.0);
    let gpose = folded::puma560::forward_kinematics(&Q);
    let gtarget = folded::puma560::Target::at_rest(&gpose);
    let ggains = folded::puma560::Gains::critically_damped(10.0);
    let rac64 = folded::puma560::rac(&Q, &QD, &W, &gtarget, &ggains);
    let rac = puma560_f64::puma560::rac(&Q, &QD, &W, &target, &gains);
    assert_eq!(
        (rac.tau, rac.qdd, rac.manipulability),
        (rac64.tau, rac64.qdd, rac64.manipulability)
    );
    let (q, qd, qdd, w) = (
        Q.map(|x| x as f32),
        QD.map(|x| x as f32),
        QDD.map(|x| x as f32),
        W.map(|x| x as f32),
    );
    let tau32 = puma560_f32::puma560::inverse_dynamics(&q, &qd, &qdd, &w);
    assert_eq!(tau32, single::puma560::inverse_dynamics(&q, &qd, &qdd, &w));
    assert_eq!(
        stanford_f32::stanford::mass_matrix(&q),
        single::stanford::mass_matrix(&q)
    );
    let tau64 = folded::puma560::inverse_dynamics(
        &q.map(f64::from),
        &qd.map(f64::from),
        &qdd.map(f64::from),
        &w.map(f64::from),
    );
    let scale = tau64.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    for (a, b) in tau32.iter().zip(tau64.iter()) {
        assert!((f64::from(*a) - b).abs() <= 1e-5 * scale, "{tau32} vs {tau64}");
    }
    // The f32 control cycle at the same well-conditioned posture (its solve
    // amplifies rounding by the condition of J; a loose check).
    let pose32 = puma560_f32::puma560::forward_kinematics(&q);
    let target32 = puma560_f32::puma560::Target::at_rest(&pose32);
    let gains32 = puma560_f32::puma560::Gains::critically_damped(10.0);
    let rac32 = puma560_f32::puma560::rac(&q, &qd, &w, &target32, &gains32);
    let generated = single::puma560::rac(
        &q,
        &qd,
        &w,
        &single::puma560::Target::at_rest(&single::puma560::forward_kinematics(&q)),
        &single::puma560::Gains::critically_damped(10.0),
    );
    assert_eq!((rac32.tau, rac32.qdd), (generated.tau, generated.qdd));
    let scale = rac64.tau.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    for (a, b) in rac32.tau.iter().zip(rac64.tau.iter()) {
        assert!(
            (f64::from(*a) - b).abs() <= 1e-4 * scale,
            "{} vs {}",
            rac32.tau,
            rac64.tau
        );
    }
}
