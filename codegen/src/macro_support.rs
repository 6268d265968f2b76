//! What the `robot!()` and `pair!()` macros call: everything but the token
//! parsing, so the macros stay thin shells and their output is the
//! [`Builder`](crate::Builder)'s, byte for byte. Not an API for other uses.

use std::path::{Path, PathBuf};

use crate::builder::Builder;
use crate::error::{Error, PairError};
use crate::frames::enumerate::FrameChoice;
use crate::model::Robot;
use crate::pair::{OUTSIDE_CRATE, PairSpec};
use crate::pipeline::{self, Source};
use crate::record::ParamMode;

/// The macro's options, parsed from its arguments.
#[derive(Clone, Debug)]
pub struct MacroOptions {
    /// The path as written in the macro call.
    pub path: String,
    /// Parameter mode.
    pub params: ParamMode,
    /// Link frames.
    pub frames: FrameChoice,
    /// The tip link of a URDF file's chain (default: its last movable joint's child link).
    pub tip: Option<String>,
    /// Fused multiply-add under `cfg(target_feature = "fma")` ([`Builder::fma`]);
    /// `None` the Builder's default.
    pub fma: Option<bool>,
    /// States per call: 1, or 4 for the four-lane functions too ([`Builder::lanes`]).
    pub lanes: usize,
    /// The `_trig` variants taking the joint angles' sines and cosines ([`Builder::trig_inputs`]).
    pub trig_inputs: bool,
    /// The floating-point type ([`Builder::scalar`]).
    pub scalar: crate::ScalarType,
}

/// The result of a successful expansion.
#[derive(Clone, Debug)]
pub struct Expansion {
    /// The generated file's text (identical to what [`Builder::generate`] writes).
    pub source: String,
    /// The file that was read, absolute, for `include_str!` rebuild tracking.
    pub file: PathBuf,
    /// Generation's warnings (a frame search that its budget cut short, for
    /// a long chain), each its full located text, for the macro to show as
    /// compiler warnings.
    pub warnings: Vec<String>,
}

/// Resolves the path relative to `manifest_dir` (`CARGO_MANIFEST_DIR`), or if
/// no file is there, relative to `calling_dir` (the directory of the source
/// file that invokes the macro), reads it, and generates.
///
/// The error's text is the full message for `compile_error!`: for an invalid
/// description every problem with its file, line, column and field.
pub fn expand(options: &MacroOptions, manifest_dir: &Path, calling_dir: Option<&Path>) -> Result<Expansion, Error> {
    let (_, file) = find(&options.path, manifest_dir, calling_dir)?;
    let text = crate::model::yaml::read_source(&file).map_err(|error| Error::Io {
        path: PathBuf::from(&options.path),
        action: "read the robot description",
        error,
    })?;
    let mut builder = Builder::new();
    builder
        .params(options.params)
        .frames(options.frames)
        .lanes(options.lanes)
        .trig_inputs(options.trig_inputs)
        .scalar(options.scalar);
    if let Some(tip) = &options.tip {
        builder.tip(tip.clone());
    }
    if let Some(fma) = options.fma {
        builder.fma(fma);
    }
    let files = builder.generate(&[Source {
        file: &options.path,
        text: &text,
    }])?;
    let file = file.canonicalize().unwrap_or(file);
    // The description's own warnings are the Builder's to print; generation's are new to the macro.
    let own = match Robot::from_source(&text, &options.path, options.tip.as_deref()) {
        Ok(robot) => robot.warnings,
        Err(_) => Vec::new(),
    };
    let warnings = files
        .warnings
        .iter()
        .filter(|w| !own.contains(w))
        .map(|w| w.to_string())
        .collect();
    Ok(Expansion {
        source: files.contents,
        file,
        warnings,
    })
}

/// The result of a successful [`expand_pair`].
#[derive(Clone, Debug)]
pub struct PairExpansion {
    /// The generated file's text: what [`Builder::compile_pairs`] writes for
    /// this one pair file named as written in the macro call.
    pub source: String,
    /// Every file the pair read ([`PairSpec::files`]: the pair file, then
    /// each robot file once), absolute, for `include_str!` rebuild tracking.
    pub files: Vec<PathBuf>,
    /// The warnings for robot files named outside the crate directory
    /// (`manifest_dir`), each its full located text, for the macro to show
    /// as compiler warnings.
    pub warnings: Vec<String>,
}

/// Resolves the pair file's path as [`expand`] resolves a robot file's,
/// loads it (the robot files it names are relative to it) and generates its
/// module.
///
/// The error's text is the full message for `compile_error!`: for an invalid
/// pair every problem, the robot files' included, with its file, line,
/// column and field; for a relative `path`, the files named relative to the
/// directory it was resolved against (so the pair file as written).
pub fn expand_pair(path: &str, manifest_dir: &Path, calling_dir: Option<&Path>) -> Result<PairExpansion, Error> {
    expand_pair_with(path, ParamMode::Folded, true, manifest_dir, calling_dir)
}

/// [`expand_pair`] with the parameter mode of both arms and the law
/// (`pair!(path = "...", params = runtime)`: the arms' inertial parameters
/// and gravity as `master::Params` / `slave::Params` arguments of `control`,
/// as `Builder::params` gives them) and fused multiply-add (`fma = false`:
/// the unfused functions alone, as `Builder::fma(false)`; default `true`).
pub fn expand_pair_with(
    path: &str,
    params: ParamMode,
    fma: bool,
    manifest_dir: &Path,
    calling_dir: Option<&Path>,
) -> Result<PairExpansion, Error> {
    let (base, file) = find(path, manifest_dir, calling_dir)?;
    let spec = PairSpec::from_yaml_file_within(&file, manifest_dir).map_err(|e| {
        let relative = Path::new(path).is_relative();
        Error::Pair(if relative { relative_to(e, base) } else { e })
    })?;
    let fma = if fma {
        crate::emit::Fma::Target
    } else {
        crate::emit::Fma::Off
    };
    let source = pipeline::pair_file(&spec, path, params, fma);
    let files = spec
        .files
        .iter()
        .map(|f| f.canonicalize().unwrap_or_else(|_| f.clone()))
        .collect();
    let warnings = spec
        .warnings
        .iter()
        .filter(|w| w.message.contains(OUTSIDE_CRATE))
        .map(|w| w.to_string())
        .collect();
    Ok(PairExpansion {
        source,
        files,
        warnings,
    })
}

/// The file `path` names: relative to `manifest_dir`, or if no file is
/// there, to `calling_dir`; with the directory it was found relative to.
fn find<'a>(path: &str, manifest_dir: &'a Path, calling_dir: Option<&'a Path>) -> Result<(&'a Path, PathBuf), Error> {
    std::iter::once(manifest_dir)
        .chain(calling_dir)
        .map(|base| (base, base.join(path)))
        .find(|(_, p)| p.is_file())
        .ok_or_else(|| Error::NotFound {
            path: path.to_string(),
            looked_in: if calling_dir.is_some() {
                "CARGO_MANIFEST_DIR and to the calling file"
            } else {
                "CARGO_MANIFEST_DIR"
            },
        })
}

/// `error` with the files under `base` named relative to it, as the macro
/// call names the pair file (the loader names them by the resolved path).
fn relative_to(error: PairError, base: &Path) -> PairError {
    if base.as_os_str().is_empty() {
        return error;
    }
    // `base/`, one separator whether `base` ends with one or not.
    let prefix = base.join("").display().to_string();
    let strip = |file: String| match file.strip_prefix(&prefix) {
        Some(rest) => rest.to_string(),
        None => file,
    };
    match error {
        PairError::Io { file, error } => PairError::Io {
            file: strip(file),
            error,
        },
        PairError::Invalid { file, diagnostics } => PairError::Invalid {
            file: strip(file),
            diagnostics: diagnostics
                .into_iter()
                .map(|mut d| {
                    d.file = strip(d.file);
                    d.message = d.message.replace(&prefix, "");
                    d
                })
                .collect(),
        },
    }
}
