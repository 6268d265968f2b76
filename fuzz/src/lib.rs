//! What the fuzz targets run: one function per file format, each taking
//! the input as text and panicking (a crash for libFuzzer) where symdyn
//! breaks a promise of issue 17: a panic inside symdyn, an error that is not
//! located (every error diagnostic has a line and a column, both >= 1), or a
//! generated module that does not parse.
//!
//! Pair and scenario files name other files by relative path. Each target
//! copies the shipped `robots/`, `robots/pairs/` and `robots/scenarios/`
//! once per process into a fresh temporary directory and gives the input
//! the path `<tmp>/robots/pairs/fuzz_input.yaml` (pairs) or
//! `<tmp>/robots/scenarios/fuzz_input.yaml` (scenarios), so that
//! `../planar2.yaml` or `../pairs/slider1_ideal_iii.yaml` resolve to the
//! copies. Robot files are given the name `fuzz_input.yaml`.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use symdyn::control::bilateral::{self, Signals};
use symdyn::{Builder, Diagnostic, FrameChoice, PairSpec, ParamMode, Robot, ScenarioSpec, Severity, Source};

/// Arms with more joints than this are loaded and framed but not generated
/// (a 3-joint arm generates in tens of milliseconds, a 6-joint one in
/// 0.2-0.5 s, several times that instrumented, a 40-joint one in seconds;
/// the fuzzer wants many executions).
pub const MAX_GENERATED_DOF: usize = 3;

/// Pairs whose arms have more joints than this in all are loaded and run
/// one control cycle, but not generated.
pub const MAX_GENERATED_PAIR_DOF: usize = 4;

/// Scenarios with more RK4 steps than this (samples times substeps) are
/// loaded but not simulated.
pub const MAX_SIMULATED_STEPS: usize = 400;

/// The directory holding the copies of the shipped files (`<tmp>/robots/...`).
pub fn fixtures() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
        let dir = std::env::temp_dir().join(format!("symdyn-fuzz-{}", std::process::id()));
        for sub in ["", "pairs", "scenarios"] {
            let to = dir.join("robots").join(sub);
            std::fs::create_dir_all(&to).expect("create the fixture directory");
            for entry in std::fs::read_dir(shipped.join(sub)).expect("read robots/") {
                let path = entry.expect("a directory entry").path();
                if path.extension().is_some_and(|e| e == "yaml" || e == "urdf") {
                    std::fs::copy(&path, to.join(path.file_name().unwrap())).expect("copy a shipped file");
                }
            }
        }
        dir
    })
}

/// Panics unless every error of `diagnostics` is located; renders each.
fn check_located(diagnostics: &[&Diagnostic], what: &str) {
    assert!(!diagnostics.is_empty(), "{what}: an invalid file with no error");
    for d in diagnostics {
        assert_eq!(d.severity, Severity::Error);
        assert!(
            d.line >= 1 && d.column >= 1,
            "{what}: an error that is not located: {d}"
        );
        let _ = d.to_string();
    }
}

/// A robot file's text through load, frames and generation.
pub fn robot(text: &str) {
    let file = "fuzz_input.yaml";
    let robot = match Robot::from_yaml_str(text, file) {
        Ok(robot) => robot,
        Err(e) => {
            let _ = e.to_string();
            check_located(&e.errors(), "robot");
            return;
        }
    };
    for w in &robot.warnings {
        let _ = w.to_string();
    }
    // The file's own frames and D-H's: no recording, cheap at any size.
    for choice in [FrameChoice::AsWritten, FrameChoice::Dh, FrameChoice::Craig] {
        let framed = symdyn::framed(&robot, choice, ParamMode::Folded);
        let _ = symdyn::recursions::Model::numeric(&framed);
    }
    if robot.dof() > MAX_GENERATED_DOF {
        return;
    }
    let _ = symdyn::runtime_parameters(&robot, ParamMode::Runtime);
    // Optimal frames (the search, recording every candidate) folded; the
    // file's frames with runtime parameters; general mode.
    for (params, frames) in [
        (ParamMode::Folded, FrameChoice::Optimal),
        (ParamMode::Runtime, FrameChoice::AsWritten),
        (ParamMode::General, FrameChoice::AsWritten),
    ] {
        let generated = Builder::new()
            .params(params)
            .frames(frames)
            .generate(&[Source { file, text }])
            .unwrap_or_else(|e| panic!("a valid robot file fails to generate ({params:?}, {frames:?}): {e}"));
        if let Err(e) = syn::parse_file(&generated.contents) {
            panic!("the generated module does not parse ({params:?}, {frames:?}): {e}");
        }
    }
}

/// A URDF file's text (named `fuzz_input.urdf`) through load, frames and
/// generation, as [`robot`] does for YAML. It is read with the default tip
/// and, when it names the Panda's flange `panda_link8` (the Panda's fingers
/// make two chains, so its default tip is an error), with that tip as well.
pub fn urdf(text: &str) {
    let file = "fuzz_input.urdf";
    let flange = text.contains("\"panda_link8\"").then_some("panda_link8");
    urdf_with_tip(text, file, None);
    if flange.is_some() {
        urdf_with_tip(text, file, flange);
    }
}

fn urdf_with_tip(text: &str, file: &str, tip: Option<&str>) {
    let robot = match Robot::from_source(text, file, tip) {
        Ok(robot) => robot,
        Err(e) => {
            let _ = e.to_string();
            check_located(&e.errors(), "urdf");
            return;
        }
    };
    for w in &robot.warnings {
        let _ = w.to_string();
    }
    for choice in [FrameChoice::AsWritten, FrameChoice::Dh, FrameChoice::Craig] {
        let framed = symdyn::framed(&robot, choice, ParamMode::Folded);
        let _ = symdyn::recursions::Model::numeric(&framed);
    }
    if robot.dof() > MAX_GENERATED_DOF {
        return;
    }
    for (params, frames) in [
        (ParamMode::Folded, FrameChoice::Optimal),
        (ParamMode::Runtime, FrameChoice::AsWritten),
    ] {
        let mut builder = Builder::new();
        if let Some(tip) = tip {
            builder.tip(tip);
        }
        let generated = builder
            .params(params)
            .frames(frames)
            .print_warnings(false)
            .generate(&[Source { file, text }])
            .unwrap_or_else(|e| panic!("a valid URDF file fails to generate ({params:?}, {frames:?}): {e}"));
        if let Err(e) = syn::parse_file(&generated.contents) {
            panic!("the generated module does not parse ({params:?}, {frames:?}): {e}");
        }
    }
}

/// The signals of an arm of `n` joints, all zero but `q` at `value`.
fn signals(n: usize, value: f64) -> Signals<f64> {
    Signals {
        q: vec![value; n],
        qd: vec![0.0; n],
        qdd: vec![0.0; n],
        wrench: [0.0; 6],
    }
}

/// A pair file's text through load, one cycle of the generic law at two
/// postures and, for small arms, generation.
pub fn pair(text: &str) {
    let dir = fixtures().join("robots/pairs");
    let path = dir.join("fuzz_input.yaml");
    let spec = match PairSpec::from_yaml_str(text, &path) {
        Ok(spec) => spec,
        Err(e) => {
            let _ = e.to_string();
            if let symdyn::PairError::Invalid { .. } = e {
                check_located(&e.errors(), "pair");
            }
            return;
        }
    };
    let generic = spec.generic();
    let (m, s) = (spec.master.dof(), spec.slave.dof());
    for q in [0.0, 0.5] {
        let _ = bilateral::control(&generic, &signals(m, q), &signals(s, q));
    }
    if m + s > MAX_GENERATED_PAIR_DOF {
        return;
    }
    // Generation reads the file: a name of its own per process, beside the copies.
    let file = dir.join(format!("fuzz_input_{}.yaml", std::process::id()));
    std::fs::write(&file, text).expect("write the input");
    let generated = Builder::new()
        .generate_pairs(&[&file])
        .unwrap_or_else(|e| panic!("a valid pair file fails to generate: {e}"));
    if let Err(e) = syn::parse_file(&generated) {
        panic!("the generated pair module does not parse: {e}");
    }
}

/// A scenario file's text through load and, if short, the simulation with
/// the generic controller.
pub fn scenario(text: &str) {
    let path = fixtures().join("robots/scenarios/fuzz_input.yaml");
    let spec = match ScenarioSpec::from_yaml_str(text, &path) {
        Ok(spec) => spec,
        Err(e) => {
            let _ = e.to_string();
            if let symdyn::ScenarioError::Invalid { .. } = e {
                check_located(&e.errors(), "scenario");
            }
            return;
        }
    };
    if spec.steps().saturating_mul(spec.substeps) > MAX_SIMULATED_STEPS {
        return;
    }
    let mut controller = symdyn::simulate::generic_controller(&spec);
    match symdyn::simulate::simulate(&spec, &mut controller, &mut |_, _| {}) {
        Ok(run) => {
            let _ = run.csv();
        }
        Err(e) => {
            let _ = e.to_string();
        }
    }
}
