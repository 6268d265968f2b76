//! The pipeline, in one place: load and validate a robot file, assign its
//! link frames, record every function (the factoring pass and the counts
//! inside), choose the frames by those counts, emit. The [`Builder`](crate::Builder),
//! the `robot!()` macro and every command of the command line call it the same way.

use std::path::Path;

use crate::choose::{self, Resolved};
use crate::control::Task;
use crate::emit::{self, Common, Module};
use crate::error::{Error, LoadError};
use crate::frames::enumerate::{FrameChoice, general_candidate};
use crate::model::Robot;
use crate::pair::PairSpec;
use crate::record::{
    Function, Mode, ParamMode, record_all, record_function, record_rac, record_regressor, regressor_regrouping,
    regrouped_parameters,
};

/// A robot description given as text.
#[derive(Clone, Copy, Debug)]
pub struct Source<'a> {
    /// How the file is named in messages and docs (e.g. `robots/puma560.yaml`).
    pub file: &'a str,
    /// Its contents.
    pub text: &'a str,
}

/// Reads and validates a robot file, YAML or (a name ending in `.urdf`)
/// URDF, every problem located ([`Robot::from_file`] without a tip).
pub fn load(path: impl AsRef<Path>) -> Result<Robot, Error> {
    Robot::from_file(path, None).map_err(Error::from)
}

/// Validates a robot description given as text (`tip`: a URDF chain's tip link).
pub(crate) fn load_source(source: &Source, tip: Option<&str>) -> Result<Robot, LoadError> {
    Robot::from_source(source.text, source.file, tip)
}

/// The link frames and recorded functions for `robot` in `mode`: general mode
/// runs in the file's own D-H structure with every step kept; the others
/// resolve `frames` (recording each candidate they must compare). A robot
/// with a task ([`Task::of_robot`]) also gets its control cycle, recorded in
/// the frames chosen by the other functions; in folded and runtime modes the
/// module also gets the identification regressor ([`add_regressor`]).
pub(crate) fn resolve(robot: &Robot, frames: FrameChoice, mode: Mode) -> Resolved {
    let mut resolved = resolve_robot(robot, frames, mode);
    add_regressor(&mut resolved, mode);
    resolved
}

/// [`resolve`] without the regressor (an `f32` module, a pair's arms): the
/// inverse dynamics without a tip wrench and, for a robot with a task, the
/// control cycle, both recorded in the frames chosen by the other functions
/// (so the choice is that of the seven functions of
/// [`crate::record::Function::ALL`]) on the regrouped parameters found once;
/// the former emitted after `inverse_dynamics`.
fn resolve_robot(robot: &Robot, frames: FrameChoice, mode: Mode) -> Resolved {
    let mut resolved = resolve_frames(robot, frames, mode);
    let framed = &resolved.candidate.robot;
    let base = regrouped_parameters(framed, mode);
    let free = record_function(framed, mode, Function::InverseDynamicsWithoutWrench, base.as_deref());
    let rac = Task::of_robot(robot).map(|task| record_rac(framed, mode, &task, base.as_deref()));
    let at = resolved
        .functions
        .iter()
        .position(|r| r.function == Function::InverseDynamics)
        .map_or(resolved.functions.len(), |k| k + 1);
    resolved.functions.insert(at, free);
    resolved.functions.extend(rac);
    resolved
}

/// Adds the identification regressor and the base parameters' values to a
/// robot's resolved functions, in its chosen frames (folded and runtime
/// modes, where the regrouping is found; [`regressor_regrouping`]).
fn add_regressor(resolved: &mut Resolved, mode: Mode) {
    let framed = &resolved.candidate.robot;
    if let Some(regrouping) = regressor_regrouping(framed, mode) {
        resolved.functions.extend(record_regressor(framed, mode, &regrouping));
        resolved.regrouping = Some(regrouping);
    }
}

/// [`resolve`] without the control cycle.
fn resolve_frames(robot: &Robot, frames: FrameChoice, mode: Mode) -> Resolved {
    match mode {
        Mode::General | Mode::AlphaFolded => {
            let candidate = general_candidate(robot);
            let functions = record_all(&candidate.robot, mode);
            Resolved {
                candidate,
                functions,
                bounded: None,
                regrouping: None,
            }
        }
        _ => choose::resolve(robot, frames, mode),
    }
}

/// One generated file for the robots of `sources`, and the robots: every
/// description validated first (nothing is generated unless all are valid),
/// then each module generated; robot names must differ.
pub(crate) fn generate(
    sources: &[Source],
    params: ParamMode,
    frames: FrameChoice,
    tip: Option<&str>,
    options: emit::CodeOptions,
) -> Result<(Vec<Robot>, String), Error> {
    let options = options.check()?;
    let mut robots: Vec<(&Source, Robot)> = Vec::new();
    for s in sources {
        let robot = load_source(s, tip)?;
        if robots.iter().any(|(_, r)| r.name == robot.name) {
            return Err(Error::DuplicateRobot {
                file: s.file.to_string(),
                name: robot.name,
            });
        }
        robots.push((s, robot));
    }
    let common = if robots.len() == 1 {
        Common::Inside
    } else {
        Common::Beside
    };
    let mut modules: Vec<Module> = Vec::new();
    for (s, robot) in &mut robots {
        let mode = params.into();
        // No identification functions in f32 (docs/f32.md).
        let resolved = match options.scalar {
            emit::ScalarType::F64 => resolve(robot, frames, mode),
            emit::ScalarType::F32 => resolve_robot(robot, frames, mode),
        };
        if let Some(message) = &resolved.bounded {
            robot.warnings.push(generation_warning(s, message));
        }
        modules.push(emit::module(robot, &resolved, frames, mode, s.file, common, options));
    }
    Ok((
        robots.into_iter().map(|(_, r)| r).collect(),
        emit::generated_file(&modules),
    ))
}

/// A warning about generating from `source` (a frame search cut short by
/// its budget), at its `joints:` line.
fn generation_warning(source: &Source, message: &str) -> crate::error::Diagnostic {
    let (line, text) = source
        .text
        .lines()
        .enumerate()
        .find(|(_, l)| l.starts_with("joints:"))
        .map_or((0, None), |(k, l)| (k + 1, Some(l.to_string())));
    crate::error::Diagnostic {
        severity: crate::error::Severity::Warning,
        file: source.file.to_string(),
        line,
        column: usize::from(line > 0),
        field: "joints".to_string(),
        message: message.to_string(),
        source_line: text,
        width: "joints".len(),
    }
}

/// The link frames the generated code for `robot` runs in, for `frames` and
/// `params` (general mode: the file's D-H structure with every step kept).
/// The generic recursion gives the same outputs in any of them; only the
/// operation counts differ.
pub fn framed(robot: &Robot, frames: FrameChoice, params: ParamMode) -> crate::frames::FramedRobot {
    match frames {
        // The file's own frames need no recording.
        FrameChoice::AsWritten if params != ParamMode::General => crate::frames::FramedRobot::as_written(robot),
        _ => resolve_frames(robot, frames, params.into()).candidate.robot,
    }
}

/// The values a runtime `Params` struct of `robot` holds in `mode` (the
/// YAML's numbers), by field name in the order of `Params::NAMES`; empty in
/// folded mode. Runtime parameters are the file's own inertials, gravity and
/// friction, so they do not depend on the link frames; general mode's are
/// those of the file's D-H structure with every step kept.
pub fn runtime_parameters(robot: &Robot, params: ParamMode) -> Vec<(String, f64)> {
    let mode = Mode::from(params);
    let framed = match params {
        ParamMode::General => general_candidate(robot).robot,
        _ => crate::frames::FramedRobot::as_written(robot),
    };
    emit::runtime_params(&framed, mode)
        .into_iter()
        .map(|(q, v)| (emit::param_field(&framed, q), v))
        .collect()
}

/// The generated module of a pair (optimal frames; folded, or with the
/// gains and both arms' inertial parameters runtime values): the arms'
/// modules as `master` and `slave`, and the controller recorded in each
/// arm's optimal frames (the law's outputs do not depend on them).
pub(crate) fn pair_module(spec: &PairSpec, source: &str, mode: Mode, fma: emit::Fma) -> proc_macro2::TokenStream {
    let arm = |robot: &Robot, name: &str| {
        let mut renamed = robot.clone();
        renamed.name = name.to_string();
        let resolved = resolve_robot(&renamed, FrameChoice::Optimal, mode);
        let module = emit::module(
            &renamed,
            &resolved,
            FrameChoice::Optimal,
            mode,
            source,
            Common::Beside,
            emit::CodeOptions {
                fma,
                ..Default::default()
            },
        );
        (resolved.candidate.robot, module)
    };
    let (master_frames, master) = arm(&spec.master, "master");
    let (slave_frames, slave) = arm(&spec.slave, "slave");
    let virtual_frames = spec.virtual_arm.as_ref().map(crate::frames::FramedRobot::as_written);
    let recording = crate::record::record_pair(
        &master_frames,
        &slave_frames,
        &spec.task,
        &spec.law,
        virtual_frames.as_ref(),
        mode,
    );
    let counts = crate::record::pair_counts(&recording);
    let header = emit::PairHeader {
        name: &spec.name,
        description: &spec.description,
        law: spec.law_name,
        source,
        damping: spec.damping,
        fma,
    };
    let gains = (mode == Mode::Runtime).then(|| crate::record::gain_fields(&spec.law));
    emit::pair_module(
        &header,
        [&master, &slave],
        [&master_frames, &slave_frames],
        &recording,
        &counts,
        &spec.task,
        gains.as_deref(),
    )
}

/// One generated file for the pair files at `paths` (each loaded and
/// checked first: nothing is generated unless all are valid; names must
/// differ), and the pairs. `params`: folded, or runtime gains and inertial
/// parameters (general mode is for single robots only: a usage error);
/// `fma`: the fused variants of the controller and the arms' functions.
#[cfg_attr(not(feature = "cli"), allow(dead_code))] // the command line's `emit`
pub(crate) fn generate_pairs(
    paths: &[&Path],
    params: ParamMode,
    fma: emit::Fma,
) -> Result<(Vec<PairSpec>, String), Error> {
    generate_pairs_within(paths, params, None, fma)
}

/// [`generate_pairs`], each pair loaded with a warning for every robot file
/// it names outside `crate_dir` ([`PairSpec::from_yaml_file_within`]).
pub(crate) fn generate_pairs_within(
    paths: &[&Path],
    params: ParamMode,
    crate_dir: Option<&Path>,
    fma: emit::Fma,
) -> Result<(Vec<PairSpec>, String), Error> {
    let mode: Mode = params.into();
    if mode == Mode::General {
        return Err(Error::Usage {
            message: "pairs are generated folded or runtime; general mode is for single robots".to_string(),
        });
    }
    let mut specs: Vec<PairSpec> = Vec::new();
    for p in paths {
        let spec = match crate_dir {
            Some(dir) => PairSpec::from_yaml_file_within(p, dir)?,
            None => PairSpec::from_yaml_file(p)?,
        };
        if specs.iter().any(|s| s.name == spec.name) {
            return Err(Error::DuplicateRobot {
                file: p.display().to_string(),
                name: spec.name,
            });
        }
        specs.push(spec);
    }
    let modules: Vec<_> = specs
        .iter()
        .zip(paths)
        .map(|(spec, p)| pair_module(spec, &p.display().to_string(), mode, fma))
        .collect();
    Ok((specs, emit::pairs_file(&modules)))
}

/// The generated file of one loaded pair, named `source` in its docs:
/// what [`generate_pairs`] makes of that one pair file named so (the
/// `pair!()` macro's expansion).
pub(crate) fn pair_file(spec: &PairSpec, source: &str, params: ParamMode, fma: emit::Fma) -> String {
    emit::pairs_file(&[pair_module(spec, source, params.into(), fma)])
}
