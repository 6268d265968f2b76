//! symdyn used as a new user would: two crates created in a temporary folder
//! with path dependencies, one with `robot!()`, one with `Builder` in its own
//! build.rs, each with a YAML of its own. Each program prints the torques of a
//! state; they must equal `symdyn eval` on the same YAML and state. Then the
//! YAML is edited (a heavier link) and the crates rebuilt: the torques change
//! and equal `symdyn eval` on the edited file.
//!
//! The crates build with `--offline` into `target/as-a-user`, so they reuse the
//! registry cache and do not contend with the outer cargo's lock.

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
    let nalgebra = "nalgebra = \"0.35.0\"";
    let (deps, build_deps) = if build {
        (
            String::new(),
            format!(
                "[build-dependencies]\nsymdyn = {{ path = \"{}\" }}\n",
                root.join("codegen").display()
            ),
        )
    } else {
        (
            format!("symdyn-macros = {{ path = \"{}\" }}\n", root.join("macros").display()),
            String::new(),
        )
    };
    format!(
        "[package]\nname = \"{name}\"\nversion = \"0.1.0\"\nedition = \"2024\"\npublish = false\n\n\
         [dependencies]\n{nalgebra}\n{deps}\n{build_deps}\n[workspace]\n"
    )
}

fn write(path: &Path, text: &str) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(path, text).unwrap();
}

/// Builds and runs the crate, returning what it printed.
fn run(dir: &Path, target: &Path) -> Vec<f64> {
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
    serde_json::from_slice(&out.stdout).unwrap()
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
    let target = root.join("target/as-a-user");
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
    use symdyn::{Builder, FrameChoice, ParamMode, Source};
    let root = super::helpers::workspace_root();
    for path in super::helpers::robot_files() {
        let rel = path.strip_prefix(&root).unwrap().to_str().unwrap().to_string();
        let text = std::fs::read_to_string(&path).unwrap();
        for (params, frames) in [
            (ParamMode::Folded, FrameChoice::Optimal),
            (ParamMode::Runtime, FrameChoice::Optimal),
            (ParamMode::Folded, FrameChoice::Dh),
        ] {
            let options = MacroOptions {
                path: rel.clone(),
                params,
                frames,
            };
            let by_macro = expand(&options, &root, None).unwrap();
            let by_builder = Builder::new()
                .params(params)
                .frames(frames)
                .generate(&[Source {
                    file: &rel,
                    text: &text,
                }])
                .unwrap();
            assert_eq!(by_macro.source, by_builder.contents, "{rel} {}", params.name());
            assert_eq!(by_macro.file, path.canonicalize().unwrap());
        }
    }
}
