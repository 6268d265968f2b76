//! What the `robot!()` macro calls: everything but the token parsing, so the
//! macro stays a thin shell and its output is the [`Builder`](crate::Builder)'s,
//! byte for byte. Not an API for other uses.

use std::path::{Path, PathBuf};

use crate::builder::Builder;
use crate::error::Error;
use crate::frames::enumerate::FrameChoice;
use crate::pipeline::Source;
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
}

/// The result of a successful expansion.
#[derive(Clone, Debug)]
pub struct Expansion {
    /// The generated file's text (identical to what [`Builder::generate`] writes).
    pub source: String,
    /// The file that was read, absolute, for `include_str!` rebuild tracking.
    pub file: PathBuf,
}

/// Resolves the path relative to `manifest_dir` (`CARGO_MANIFEST_DIR`), or if
/// no file is there, relative to `calling_dir` (the directory of the source
/// file that invokes the macro), reads it, and generates.
///
/// The error's text is the full message for `compile_error!`: for an invalid
/// description every problem with its file, line, column and field.
pub fn expand(options: &MacroOptions, manifest_dir: &Path, calling_dir: Option<&Path>) -> Result<Expansion, Error> {
    let candidates: Vec<PathBuf> = std::iter::once(manifest_dir.join(&options.path))
        .chain(calling_dir.map(|d| d.join(&options.path)))
        .collect();
    let Some(file) = candidates.iter().find(|p| p.is_file()) else {
        return Err(Error::NotFound {
            path: options.path.clone(),
            looked_in: if calling_dir.is_some() {
                "CARGO_MANIFEST_DIR and to the calling file"
            } else {
                "CARGO_MANIFEST_DIR"
            },
        });
    };
    let text = std::fs::read_to_string(file).map_err(|error| Error::Io {
        path: PathBuf::from(&options.path),
        action: "read the robot description",
        error,
    })?;
    let files = Builder::new()
        .params(options.params)
        .frames(options.frames)
        .generate(&[Source {
            file: &options.path,
            text: &text,
        }])?;
    let file = file.canonicalize().unwrap_or_else(|_| file.clone());
    Ok(Expansion {
        source: files.contents,
        file,
    })
}
