//! Generates every robot of ../robots/ in both parameter modes with
//! `symdyn::Builder`, as a user's build script would.

use std::path::{Path, PathBuf};

use symdyn::{Builder, FrameChoice, ParamMode, ScalarType};

fn main() -> Result<(), symdyn::Error> {
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let robots = Path::new("../robots");
    println!("cargo:rerun-if-changed={}", robots.display());
    let mut files: Vec<PathBuf> = std::fs::read_dir(robots)
        .expect("../robots")
        .map(|e| e.expect("directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    // (module, parameters, frames): the default optimal frames in both modes, and
    // the thesis's criterion, so that both assignments are checked.
    let sets = [
        ("folded", ParamMode::Folded, FrameChoice::Optimal),
        ("runtime", ParamMode::Runtime, FrameChoice::Optimal),
        ("thesis", ParamMode::Folded, FrameChoice::Thesis),
        ("general", ParamMode::General, FrameChoice::AsWritten),
    ];
    let mut lib = String::new();
    for (name, mode, frames) in sets {
        Builder::new()
            .params(mode)
            .frames(frames)
            .out_dir(out.join(name))
            .print_warnings(false) // the published PUMA 560 and Stanford inertias warn, as they should
            .compile(&files)?;
        lib.push_str(&format!(
            "/// Every robot of robots/: {} parameters, {} frames.\npub mod {name} {{ include!(\"{name}/robots.rs\"); }}\n",
            mode.name(),
            frames.name()
        ));
    }
    // Fused multiply-add and four lanes (issue 16), for the PUMA 560 and the
    // Stanford arm: `fma` as a user would build it (fused under
    // cfg(target_feature = "fma"), unfused otherwise; the default, asked for
    // explicitly), `fma_always` the fused code whatever the target, so that
    // the tests check it on any host, and `unfused` without fusion, so that a
    // build for the CPU can time the fused code against the unfused one.
    let arms: Vec<PathBuf> = ["puma560.yaml", "stanford.yaml"]
        .iter()
        .map(|f| robots.join(f))
        .collect();
    for (name, what) in [
        ("fma", "fused multiply-add where the target has FMA (the default)"),
        ("fma_always", "fused multiply-add on every target"),
        ("unfused", "never fused (`Builder::fma(false)`)"),
    ] {
        let mut b = Builder::new();
        b.lanes(4).out_dir(out.join(name)).print_warnings(false);
        match name {
            "fma" => b.fma(true),
            "fma_always" => b.fma_unconditional(),
            _ => b.fma(false),
        };
        b.compile(&arms)?;
        lib.push_str(&format!(
            "/// The PUMA 560 and the Stanford arm, folded, optimal frames, with four-lane functions: {what}.\npub mod {name} {{ include!(\"{name}/robots.rs\"); }}\n"
        ));
    }
    // Trigonometry supplied by the caller (issue 16 item 4): the `_trig`
    // variants beside every function, the four-lane ones (`_x4_trig`)
    // included, folded and runtime.
    for (name, mode) in [("trig", ParamMode::Folded), ("trig_runtime", ParamMode::Runtime)] {
        Builder::new()
            .params(mode)
            .trig_inputs(true)
            .lanes(4)
            .out_dir(out.join(name))
            .print_warnings(false)
            .compile(&arms)?;
        lib.push_str(&format!(
            "/// The PUMA 560 and the Stanford arm, {} parameters, optimal frames, with the `_trig` functions taking the joint angles' sines and cosines, and the four-lane functions (`_x4`, `_x4_trig`).\npub mod {name} {{ include!(\"{name}/robots.rs\"); }}\n",
            mode.name()
        ));
    }
    // Single precision (issue 16 item 5): the PUMA 560, the Stanford arm and
    // the Panda, folded with the `_trig` functions, and the PUMA 560 with
    // runtime parameters; the URDF arms below.
    let single: Vec<PathBuf> = ["puma560.yaml", "stanford.yaml", "panda.yaml"]
        .iter()
        .map(|f| robots.join(f))
        .collect();
    Builder::new()
        .scalar(ScalarType::F32)
        .trig_inputs(true)
        .out_dir(out.join("f32"))
        .print_warnings(false)
        .compile(&single)?;
    lib.push_str("/// The PUMA 560, the Stanford arm and the Panda in `f32`: folded parameters, optimal frames, with the `_trig` functions.\npub mod f32 { include!(\"f32/robots.rs\"); }\n");
    Builder::new()
        .scalar(ScalarType::F32)
        .params(ParamMode::Runtime)
        .out_dir(out.join("f32_runtime"))
        .print_warnings(false)
        .compile(&[robots.join("puma560.yaml")])?;
    lib.push_str("/// The PUMA 560 in `f32`: runtime parameters, optimal frames.\npub mod f32_runtime { include!(\"f32_runtime/robots.rs\"); }\n");
    // Every master-slave pair of robots/pairs/, generated with its controller.
    let pairs_dir = robots.join("pairs");
    println!("cargo:rerun-if-changed={}", pairs_dir.display());
    let mut pairs: Vec<PathBuf> = std::fs::read_dir(&pairs_dir)
        .expect("../robots/pairs")
        .map(|e| e.expect("directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    pairs.sort();
    for (name, mode) in [("pairs", ParamMode::Folded), ("pairs_runtime", ParamMode::Runtime)] {
        Builder::new()
            .params(mode)
            .out_dir(out.join(name))
            .print_warnings(false)
            .compile_pairs(&pairs)?;
        lib.push_str(&format!(
            "/// Every master-slave pair of robots/pairs/ with its controller: {} gains and parameters.\npub mod {name} {{ include!(\"{name}/pairs.rs\"); }}\n",
            mode.name()
        ));
    }
    // Four pairs with the fused code on every target (each `mul_add` a
    // library call without hardware FMA), so that the tests check the fused
    // controllers on any host: the 6-DOF pair, a task-space law with its
    // solve, a three-joint operator and a chapter 6 law.
    let fused_pairs: Vec<PathBuf> = [
        "puma560_stanford.yaml",
        "planar2_task.yaml",
        "planar3_operator.yaml",
        "ch6_force_reflection.yaml",
    ]
    .iter()
    .map(|f| pairs_dir.join(f))
    .collect();
    Builder::new()
        .fma_unconditional()
        .out_dir(out.join("pairs_fma_always"))
        .print_warnings(false)
        .compile_pairs(&fused_pairs)?;
    lib.push_str("/// Four master-slave pairs, folded, fused multiply-add on every target.\npub mod pairs_fma_always { include!(\"pairs_fma_always/pairs.rs\"); }\n");
    // The URDF arms of robots/urdf/, each with its tip, folded and runtime
    // in the optimal frames (issue 18: the same pipeline from a URDF file).
    let urdf = robots.join("urdf");
    println!("cargo:rerun-if-changed={}", urdf.display());
    for (name, file, tip) in [
        ("urdf_ur5", "ur5.urdf", None),
        ("urdf_panda", "panda.urdf", Some("panda_link8")),
        ("urdf_xarm7", "xarm7.urdf", None),
    ] {
        for (suffix, mode, scalar) in [
            ("", ParamMode::Folded, ScalarType::F64),
            ("_runtime", ParamMode::Runtime, ScalarType::F64),
            ("_f32", ParamMode::Folded, ScalarType::F32),
        ] {
            let mut builder = Builder::new();
            if let Some(tip) = tip {
                builder.tip(tip);
            }
            builder
                .params(mode)
                .scalar(scalar)
                .out_dir(out.join(format!("{name}{suffix}")))
                .print_warnings(false) // the Panda's fingers are locked off the chain, as they should be; the xArm7's Coulomb friction is ignored
                .compile(&[urdf.join(file)])?;
            lib.push_str(&format!(
                "/// robots/urdf/{file}: {} parameters, optimal frames, `{}`.\npub mod {name}{suffix} {{ include!(\"{name}{suffix}/robots.rs\"); }}\n",
                mode.name(),
                scalar.name()
            ));
        }
    }
    if std::fs::read_to_string(out.join("lib.rs")).ok() != Some(lib.clone()) {
        std::fs::write(out.join("lib.rs"), lib).expect("write OUT_DIR/lib.rs");
    }
    Ok(())
}
