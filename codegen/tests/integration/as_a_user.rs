//! symdyn used as a new user would: two crates created in a temporary folder
//! with path dependencies, one with `robot!()`, one with `Builder` in its own
//! build.rs, each with a YAML of its own. Each program prints the torques of a
//! state; they must equal `symdyn eval` on the same YAML and state. Then the
//! YAML is edited (a heavier link) and the crates rebuilt: the torques change
//! and equal `symdyn eval` on the edited file.
//!
//! Likewise a crate with `pair!()` on a pair file of its own naming two robot
//! files of its own: its controller equals `symdyn control` on a state, and
//! after an edit of a robot file (not of the pair file) the rebuilt crate
//! equals `symdyn control` on the edited pair.
//!
//! The crates build with `--offline` into `target/as-a-user`, so they reuse the
//! registry cache and do not contend with the outer cargo's lock. The
//! mutation test's crate of mutated robots' modules uses the same helpers
//! and target directory.

use std::path::{Path, PathBuf};
use std::process::Command;

const YAML: &str = "\
name: user_arm
description: a three-joint arm of the user's own, for the as-a-user test
convention: modified
gravity: [0, 0, -9.81]
joints:
  - { name: base_yaw, type: revolute, a: 0, alpha: 0, d: 0.3, theta: 0, viscous: 0.1,
      link: { mass: 3.0, com: [0, 0.02, -0.1], inertia: { xx: 0.02, yy: 0.02, zz: 0.01 } } }
  - { name: lift, type: prismatic, a: 0.1, alpha: -90, d: 0.2, theta: 0,
      link: { mass: 2.0, com: [0, 0, -0.15], inertia: { xx: 0.01, yy: 0.01, zz: 0.002, xy: 0.001 } } }
  - { name: wrist, type: revolute, a: 0, alpha: 90, d: 0.05, theta: 30,
      link: { mass: 0.5, com: [0.01, 0, 0.03], inertia: { xx: 0.001, yy: 0.0012, zz: 0.0008 } } }
";

const STATE: &str = r#"{"q": [0.3, 0.15, -0.7], "qd": [0.5, -0.2, 1.1], "qdd": [1.0, 0.3, -2.0], "wrench": [1, -2, 3, 0.1, 0.2, -0.3]}"#;

const MAIN: &str = r#"
fn main() {
    let tau = user_arm::inverse_dynamics(&[0.3, 0.15, -0.7], &[0.5, -0.2, 1.1], &[1.0, 0.3, -2.0], &[1.0, -2.0, 3.0, 0.1, 0.2, -0.3]);
    let v: Vec<String> = tau.iter().map(|x| format!("{x:?}")).collect();
    println!("[{}]", v.join(", "));
}
"#;

fn manifest(name: &str, root: &Path, build: bool) -> String {
    if build {
        let build_deps = format!(
            "[build-dependencies]\nsymdyn = {{ path = \"{}\" }}\n",
            root.join("codegen").display()
        );
        manifest_with(name, root, "", &build_deps)
    } else {
        let deps = format!("symdyn-macros = {{ path = \"{}\" }}\n", root.join("macros").display());
        manifest_with(name, root, &deps, "")
    }
}

/// A throwaway crate's Cargo.toml: nalgebra as the workspace pins it, `deps`
/// beside it, `build_deps`, and a `[workspace]` of its own.
pub(super) fn manifest_with(name: &str, root: &Path, deps: &str, build_deps: &str) -> String {
    let nalgebra = nalgebra_dependency(root);
    format!(
        "[package]\nname = \"{name}\"\nversion = \"0.1.0\"\nedition = \"2024\"\npublish = false\n\n\
         [dependencies]\n{nalgebra}\n{deps}\n{build_deps}\n[workspace]\n"
    )
}

/// The workspace's `nalgebra = ...` line (its `[workspace.dependencies]`).
fn nalgebra_dependency(root: &Path) -> String {
    let toml = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
    let line = toml.lines().find(|l| l.starts_with("nalgebra = ")).unwrap_or_else(|| {
        panic!("the workspace's Cargo.toml pins no `nalgebra = ...`");
    });
    line.to_string()
}

/// The target directory the throwaway crates share (nalgebra built once).
pub(super) fn target_dir(root: &Path) -> PathBuf {
    root.join("target/as-a-user")
}

pub(super) fn write(path: &Path, text: &str) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(path, text).unwrap();
}

/// `cargo run --quiet --offline --release` in `dir`, into `target`: what
/// the program printed (panics with cargo's stderr if it fails).
pub(super) fn cargo_run(dir: &Path, target: &Path) -> Vec<u8> {
    let out = Command::new(env!("CARGO"))
        .args(["run", "--quiet", "--offline", "--release"])
        .current_dir(dir)
        .env("CARGO_TARGET_DIR", target)
        .env_remove("RUSTFLAGS")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{} failed:\n{}",
        dir.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

/// Builds and runs the crate, returning what it printed.
fn run(dir: &Path, target: &Path) -> Vec<f64> {
    serde_json::from_slice(&cargo_run(dir, target)).unwrap()
}

fn eval(yaml: &Path) -> Vec<f64> {
    let states = yaml.with_file_name("state.json");
    std::fs::write(&states, format!("[{STATE}]")).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args(["eval", yaml.to_str().unwrap(), "--states", states.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    v[0]["tau"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn assert_close(a: &[f64], b: &[f64], what: &str) {
    super::helpers::assert_close(a, b, 1e-12, 1e-12, what);
}

#[test]
fn a_new_users_crates_with_the_macro_and_with_builder() {
    let root = super::helpers::workspace_root();
    let base: PathBuf = std::env::temp_dir().join(format!("symdyn-as-a-user-{}", std::process::id()));
    let target = target_dir(&root);
    let _ = std::fs::remove_dir_all(&base);

    // The macro crate.
    let with_macro = base.join("with_macro");
    write(&with_macro.join("Cargo.toml"), &manifest("with_macro", &root, false));
    write(&with_macro.join("arm.yaml"), YAML);
    write(
        &with_macro.join("src/main.rs"),
        &format!("symdyn_macros::robot!(\"arm.yaml\");\n{MAIN}"),
    );

    // The build.rs crate.
    let with_builder = base.join("with_builder");
    write(&with_builder.join("Cargo.toml"), &manifest("with_builder", &root, true));
    write(&with_builder.join("robots/arm.yaml"), YAML);
    write(
        &with_builder.join("build.rs"),
        "fn main() -> Result<(), symdyn::Error> {\n    \
         symdyn::Builder::new().compile(&[\"robots/arm.yaml\"])\n}\n",
    );
    write(
        &with_builder.join("src/main.rs"),
        &format!("include!(concat!(env!(\"OUT_DIR\"), \"/robots.rs\"));\n{MAIN}"),
    );

    let expected = eval(&with_macro.join("arm.yaml"));
    assert_close(&run(&with_macro, &target), &expected, "robot!() vs symdyn eval");
    assert_close(&run(&with_builder, &target), &expected, "Builder vs symdyn eval");

    // Edit the YAML (a heavier wrist) and rebuild: the code is regenerated.
    let heavier = YAML.replace("mass: 0.5,", "mass: 1.5,");
    assert_ne!(heavier, YAML);
    write(&with_macro.join("arm.yaml"), &heavier);
    write(&with_builder.join("robots/arm.yaml"), &heavier);
    let expected_heavier = eval(&with_macro.join("arm.yaml"));
    assert!(
        (expected_heavier[0] - expected[0]).abs() > 1e-3,
        "the edit changes the torques"
    );
    assert_close(
        &run(&with_macro, &target),
        &expected_heavier,
        "robot!() after editing the YAML",
    );
    assert_close(
        &run(&with_builder, &target),
        &expected_heavier,
        "Builder after editing the YAML",
    );

    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn macro_and_builder_generate_the_same_bytes() {
    use symdyn::macro_support::{MacroOptions, expand};
    use symdyn::{Builder, FrameChoice, ParamMode, ScalarType, Source};
    let root = super::helpers::workspace_root();
    for path in super::helpers::robot_files() {
        let rel = path.strip_prefix(&root).unwrap().to_str().unwrap().to_string();
        let text = std::fs::read_to_string(&path).unwrap();
        // (params, frames, fma if set, lanes, trig_inputs, scalar)
        for (params, frames, fma, lanes, trig_inputs, scalar) in [
            (ParamMode::Folded, FrameChoice::Optimal, None, 1, false, ScalarType::F64),
            (
                ParamMode::Runtime,
                FrameChoice::Optimal,
                None,
                1,
                false,
                ScalarType::F64,
            ),
            (
                ParamMode::Folded,
                FrameChoice::Dh,
                Some(false),
                1,
                false,
                ScalarType::F64,
            ),
            (
                ParamMode::Folded,
                FrameChoice::Optimal,
                Some(true),
                4,
                true,
                ScalarType::F64,
            ),
            (
                ParamMode::Runtime,
                FrameChoice::Optimal,
                Some(false),
                1,
                true,
                ScalarType::F64,
            ),
            (ParamMode::Folded, FrameChoice::Optimal, None, 1, true, ScalarType::F32),
        ] {
            let options = MacroOptions {
                path: rel.clone(),
                params,
                frames,
                tip: None,
                fma,
                lanes,
                trig_inputs,
                scalar,
            };
            let by_macro = expand(&options, &root, None).unwrap();
            let mut builder = Builder::new();
            builder
                .params(params)
                .frames(frames)
                .lanes(lanes)
                .trig_inputs(trig_inputs)
                .scalar(scalar);
            if let Some(fma) = fma {
                builder.fma(fma);
            }
            let by_builder = builder
                .generate(&[Source {
                    file: &rel,
                    text: &text,
                }])
                .unwrap();
            assert_eq!(
                by_macro.source,
                by_builder.contents,
                "{rel} {} fma {fma:?} lanes {lanes} trig_inputs {trig_inputs} scalar {}",
                params.name(),
                scalar.name()
            );
            assert_eq!(by_macro.file, path.canonicalize().unwrap());
        }
    }
}

// ---------------------------------------------------------------------------
// `pair!()`.

/// The user's master-slave pair: robots/pairs/planar2_task.yaml with its
/// robot files beside each other in the user's `arms/`.
fn user_pair(root: &Path) -> (String, String, String) {
    let pair = std::fs::read_to_string(root.join("robots/pairs/planar2_task.yaml")).unwrap();
    let pair = pair
        .replace("master: ../planar2_ch5_master.yaml", "master: ../arms/master.yaml")
        .replace("slave: ../planar2_ch5_slave.yaml", "slave: ../arms/slave.yaml");
    assert!(pair.contains("../arms/master.yaml") && pair.contains("../arms/slave.yaml"));
    let master = std::fs::read_to_string(root.join("robots/planar2_ch5_master.yaml")).unwrap();
    let slave = std::fs::read_to_string(root.join("robots/planar2_ch5_slave.yaml")).unwrap();
    (pair, master, slave)
}

const PAIR_STATE: &str = r#"{"master": {"q": [0.3, -0.2], "qd": [0.5, 1.0], "qdd": [-1.0, 2.0], "wrench": [1, -2, 0, 0, 0, 0.5]},
  "slave": {"q": [0.35, -0.3], "qd": [0.4, 1.1], "qdd": [-0.5, 1.5], "wrench": [-1, 2, 0, 0, 0, -0.5]}}"#;

const PAIR_MAIN: &str = r#"
fn main() {
    let master = planar2_task::ArmSignals { q: [0.3, -0.2], qd: [0.5, 1.0], qdd: [-1.0, 2.0], wrench: [1.0, -2.0, 0.0, 0.0, 0.0, 0.5] };
    let slave = planar2_task::ArmSignals { q: [0.35, -0.3], qd: [0.4, 1.1], qdd: [-0.5, 1.5], wrench: [-1.0, 2.0, 0.0, 0.0, 0.0, -0.5] };
    let tau = planar2_task::control(&master, &slave);
    let v: Vec<String> = tau.tau_master.iter().chain(tau.tau_slave.iter()).map(|x| format!("{x:?}")).collect();
    println!("[{}]", v.join(", "));
}
"#;

/// `symdyn control` on the pair file and [`PAIR_STATE`]: both arms' torques, master's first.
fn control(pair: &Path) -> Vec<f64> {
    let states = pair.with_file_name("pair_state.json");
    std::fs::write(&states, format!("[{PAIR_STATE}]")).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args(["control", pair.to_str().unwrap(), "--states", states.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    ["tau_master", "tau_slave"]
        .iter()
        .flat_map(|k| v[0][k].as_array().unwrap().clone())
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// As the generated pairs' check against the generic law: the solves
/// amplify rounding by the task Jacobians' condition numbers.
fn assert_pair_close(a: &[f64], b: &[f64], what: &str) {
    super::helpers::assert_close(a, b, 1e-8, 1e-8, what);
}

#[test]
fn a_new_users_crate_with_the_pair_macro() {
    let root = super::helpers::workspace_root();
    let base: PathBuf = std::env::temp_dir().join(format!("symdyn-as-a-user-pair-{}", std::process::id()));
    let target = target_dir(&root);
    let _ = std::fs::remove_dir_all(&base);

    let (pair, master, slave) = user_pair(&root);
    let with_pair = base.join("with_pair");
    write(&with_pair.join("Cargo.toml"), &manifest("with_pair", &root, false));
    write(&with_pair.join("pairs/task.yaml"), &pair);
    write(&with_pair.join("arms/master.yaml"), &master);
    write(&with_pair.join("arms/slave.yaml"), &slave);
    write(
        &with_pair.join("src/main.rs"),
        &format!("symdyn_macros::pair!(path = \"pairs/task.yaml\");\n{PAIR_MAIN}"),
    );
    let expected = control(&with_pair.join("pairs/task.yaml"));
    assert_eq!(expected.len(), 4);
    assert_pair_close(&run(&with_pair, &target), &expected, "pair!() vs symdyn control");

    // Edit a robot file the pair names (a heavier slave), not the pair file,
    // and rebuild: the macro tracks it, so the code is regenerated.
    let heavier = slave.replacen("mass: 2.0", "mass: 3.0", 1);
    assert_ne!(heavier, slave);
    write(&with_pair.join("arms/slave.yaml"), &heavier);
    let expected_heavier = control(&with_pair.join("pairs/task.yaml"));
    assert!(
        (expected_heavier[2] - expected[2]).abs() + (expected_heavier[3] - expected[3]).abs() > 1e-3,
        "the edit changes the slave's torques: {expected:?} {expected_heavier:?}"
    );
    assert_pair_close(
        &run(&with_pair, &target),
        &expected_heavier,
        "pair!() after editing the slave's robot file",
    );

    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn pair_macro_and_builder_generate_the_same_bytes() {
    use symdyn::macro_support::{expand_pair, expand_pair_with};
    use symdyn::{Builder, PairSpec, ParamMode};
    let root = super::helpers::workspace_root();
    let out = std::env::temp_dir().join(format!("symdyn-pair-bytes-{}", std::process::id()));
    let mut pairs: Vec<PathBuf> = std::fs::read_dir(root.join("robots/pairs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    pairs.sort();
    assert!(pairs.len() >= 12);
    for path in &pairs {
        // The macro's path as the Builder's, so that the modules' docs name
        // the same file.
        let written = path.to_str().unwrap();
        let by_macro = expand_pair(written, &root, None).unwrap_or_else(|e| panic!("{e}"));
        Builder::new()
            .out_dir(&out)
            .emit_rerun_if_changed(false)
            .print_warnings(false)
            .compile_pairs(&[path])
            .unwrap();
        let by_builder = std::fs::read_to_string(out.join("pairs.rs")).unwrap();
        assert_eq!(by_macro.source, by_builder, "{written}");
        // Every file the pair reads is tracked: the pair file and its robot files.
        let spec = PairSpec::from_yaml_file(path).unwrap();
        let files: Vec<PathBuf> = spec.files.iter().map(|f| f.canonicalize().unwrap()).collect();
        assert_eq!(by_macro.files, files, "{written}");
        assert!(by_macro.files.len() >= 2, "{written}: the pair file and a robot file");
    }
    // `pair!(path = ..., params = runtime)` is the Builder with runtime parameters.
    let path = root.join("robots/pairs/planar2_task.yaml");
    let written = path.to_str().unwrap();
    let by_macro = expand_pair_with(written, ParamMode::Runtime, true, &root, None).unwrap_or_else(|e| panic!("{e}"));
    Builder::new()
        .out_dir(&out)
        .emit_rerun_if_changed(false)
        .print_warnings(false)
        .params(ParamMode::Runtime)
        .compile_pairs(&[&path])
        .unwrap();
    let by_builder = std::fs::read_to_string(out.join("pairs.rs")).unwrap();
    assert_eq!(by_macro.source, by_builder, "{written}, runtime parameters");
    assert!(by_macro.source.contains("master_params: &master::Params"));
    // `pair!(path = ..., fma = false)` is the Builder with `fma(false)`: one
    // unfused controller, no `cfg`.
    let by_macro = expand_pair_with(written, ParamMode::Folded, false, &root, None).unwrap_or_else(|e| panic!("{e}"));
    Builder::new()
        .out_dir(&out)
        .emit_rerun_if_changed(false)
        .print_warnings(false)
        .fma(false)
        .compile_pairs(&[&path])
        .unwrap();
    let by_builder = std::fs::read_to_string(out.join("pairs.rs")).unwrap();
    assert_eq!(by_macro.source, by_builder, "{written}, fma = false");
    assert_eq!(by_macro.source.matches("pub fn control_with_damping(").count(), 1);
    assert!(!by_macro.source.contains("CONTROL_FUSED"));
    // Relative to CARGO_MANIFEST_DIR, the module's doc names the file as written.
    let by_macro = expand_pair("robots/pairs/planar2_task.yaml", &root, None).unwrap();
    assert!(
        by_macro.source.contains("from `robots/pairs/planar2_task.yaml`"),
        "{}",
        &by_macro.source[..400]
    );
    assert_eq!(
        by_macro.files,
        [
            root.join("robots/pairs/planar2_task.yaml"),
            root.join("robots/planar2_ch5_master.yaml"),
            root.join("robots/planar2_ch5_slave.yaml"),
        ]
        .map(|f| f.canonicalize().unwrap())
    );
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn pair_macro_errors_name_the_files_as_written() {
    use symdyn::macro_support::expand_pair;
    let root = super::helpers::workspace_root();
    let dir = std::env::temp_dir().join(format!("symdyn-pair-macro-errors-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let (pair, master, _) = user_pair(&root);
    write(
        &dir.join("pairs/task.yaml"),
        &pair.replace("law: ideal_iii", "law: ideal_ii"),
    );
    write(&dir.join("arms/master.yaml"), &master);
    // The slave's file is missing.
    let err = expand_pair("pairs/task.yaml", &dir, None).unwrap_err().to_string();
    let lines: Vec<&str> = err.lines().filter(|l| l.starts_with("pairs/")).collect();
    assert_eq!(lines.len(), 3, "{err}");
    assert!(
        lines[0].starts_with(
            "pairs/task.yaml:21:8: error: slave: cannot read the robot file \"../arms/slave.yaml\" \
             (pairs/../arms/slave.yaml): "
        ),
        "{err}"
    );
    assert!(
        lines[1].starts_with("pairs/task.yaml:23:6: error: law: unknown value \"ideal_ii\""),
        "{err}"
    );
    assert_eq!(lines[2], "pairs/task.yaml: 2 errors in the master-slave pair", "{err}");
    assert!(!err.contains(&*dir.to_string_lossy()), "{err}");
    // Not found: where it was looked for.
    let err = expand_pair("pairs/none.yaml", &dir, Some(&root))
        .unwrap_err()
        .to_string();
    assert_eq!(
        err,
        "cannot read `pairs/none.yaml`: no such file (looked relative to CARGO_MANIFEST_DIR and to the calling file)"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
