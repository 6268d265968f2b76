//! The build.rs step: [`Builder`], in the shape of `prost_build::Config`.
//!
//! ```no_run
//! // build.rs
//! fn main() -> Result<(), symdyn::Error> {
//!     symdyn::Builder::new()
//!         .params(symdyn::ParamMode::Runtime)
//!         .include_file("robots.rs")
//!         .compile(&["robots/puma560.yaml"])
//! }
//! ```
//!
//! ```text
//! // src/lib.rs
//! include!(concat!(env!("OUT_DIR"), "/robots.rs"));
//! ```

use std::path::{Path, PathBuf};

use crate::error::{Error, Severity};
use crate::frames::enumerate::FrameChoice;
use crate::model::Robot;
use crate::pipeline::{self, Source};
use crate::record::ParamMode;

/// One generated file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GeneratedFile {
    /// The file name, `<robot>.rs`.
    pub name: String,
    /// The module it defines, `<robot>`.
    pub module: String,
    /// The contents: an `@generated` line, then `pub mod <robot> { ... }`.
    pub contents: String,
}

/// Generates Rust modules from robot descriptions, for build scripts.
///
/// Options return `&mut Self` so they chain; [`compile`](Builder::compile)
/// reads the files, generates, and writes `OUT_DIR/<robot>.rs` (only when the
/// bytes changed); [`generate`](Builder::generate) is the same without the
/// file system.
#[derive(Clone, Debug)]
pub struct Builder {
    params: ParamMode,
    frames: FrameChoice,
    out_dir: Option<PathBuf>,
    include_file: Option<PathBuf>,
    rerun_if_changed: bool,
    print_warnings: bool,
}

impl Default for Builder {
    fn default() -> Builder {
        Builder::new()
    }
}

impl Builder {
    /// Folded parameters, optimal frames, output to `OUT_DIR`, no include file,
    /// `cargo:rerun-if-changed` printed for every file read.
    pub fn new() -> Builder {
        Builder {
            params: ParamMode::Folded,
            frames: FrameChoice::Optimal,
            out_dir: None,
            include_file: None,
            rerun_if_changed: true,
            print_warnings: true,
        }
    }

    /// How the robot's constants enter the code (default [`ParamMode::Folded`]).
    ///
    /// ```
    /// let files = symdyn::Builder::new()
    ///     .params(symdyn::ParamMode::Runtime)
    ///     .generate(&[symdyn::Source { file: "arm.yaml", text: symdyn::EXAMPLE_YAML }])
    ///     .unwrap();
    /// assert!(files[0].contents.contains("pub struct Params"));
    /// ```
    pub fn params(&mut self, mode: ParamMode) -> &mut Self {
        self.params = mode;
        self
    }

    /// Which link frames the code is computed in (default [`FrameChoice::Optimal`]:
    /// the assignment of chapter 9 with the fewest operations emitted). The
    /// outputs do not depend on it; only the operation counts do.
    ///
    /// ```
    /// use symdyn::FrameChoice;
    /// let files = symdyn::Builder::new()
    ///     .frames(FrameChoice::Dh)
    ///     .generate(&[symdyn::Source { file: "arm.yaml", text: symdyn::EXAMPLE_YAML }])
    ///     .unwrap();
    /// assert!(files[0].contents.contains("link frames: dh"));
    /// ```
    pub fn frames(&mut self, choice: FrameChoice) -> &mut Self {
        self.frames = choice;
        self
    }

    /// Where [`compile`](Builder::compile) writes (default: the `OUT_DIR`
    /// environment variable that Cargo sets for build scripts).
    ///
    /// ```
    /// let dir = std::env::temp_dir().join(format!("symdyn-doc-out-dir-{}", std::process::id()));
    /// std::fs::create_dir_all(&dir).unwrap();
    /// let yaml = dir.join("arm.yaml");
    /// std::fs::write(&yaml, symdyn::EXAMPLE_YAML).unwrap();
    /// symdyn::Builder::new().out_dir(&dir).emit_rerun_if_changed(false).compile(&[&yaml]).unwrap();
    /// assert!(dir.join("arm.rs").exists());
    /// ```
    pub fn out_dir(&mut self, dir: impl Into<PathBuf>) -> &mut Self {
        self.out_dir = Some(dir.into());
        self
    }

    /// Also write a file of this name in the output directory that includes
    /// every generated module, so `lib.rs` needs one `include!`.
    ///
    /// ```
    /// let dir = std::env::temp_dir().join(format!("symdyn-doc-include-{}", std::process::id()));
    /// std::fs::create_dir_all(&dir).unwrap();
    /// let yaml = dir.join("arm.yaml");
    /// std::fs::write(&yaml, symdyn::EXAMPLE_YAML).unwrap();
    /// symdyn::Builder::new()
    ///     .out_dir(&dir)
    ///     .include_file("robots.rs")
    ///     .emit_rerun_if_changed(false)
    ///     .compile(&[&yaml])
    ///     .unwrap();
    /// let include = std::fs::read_to_string(dir.join("robots.rs")).unwrap();
    /// assert!(include.contains("include!(\"arm.rs\");"));
    /// ```
    pub fn include_file(&mut self, name: impl Into<PathBuf>) -> &mut Self {
        self.include_file = Some(name.into());
        self
    }

    /// Whether [`compile`](Builder::compile) prints `cargo:rerun-if-changed=<file>`
    /// for every robot description it reads (default `true`), so that editing
    /// one regenerates the code.
    ///
    /// ```
    /// let mut b = symdyn::Builder::new();
    /// b.emit_rerun_if_changed(false);
    /// ```
    pub fn emit_rerun_if_changed(&mut self, yes: bool) -> &mut Self {
        self.rerun_if_changed = yes;
        self
    }

    /// Whether [`compile`](Builder::compile), in a build script, prints the
    /// descriptions' warnings (such as an inertia that breaks the triangle
    /// inequality) as `cargo::warning=` lines (default `true`).
    ///
    /// ```
    /// let mut b = symdyn::Builder::new();
    /// b.print_warnings(false); // the published PUMA 560 inertias are known to warn
    /// ```
    pub fn print_warnings(&mut self, yes: bool) -> &mut Self {
        self.print_warnings = yes;
        self
    }

    /// Generates one file per robot, without touching the file system.
    ///
    /// ```
    /// let files = symdyn::Builder::new()
    ///     .generate(&[symdyn::Source { file: "arm.yaml", text: symdyn::EXAMPLE_YAML }])
    ///     .unwrap();
    /// assert_eq!(files[0].name, "arm.rs");
    /// assert!(files[0].contents.starts_with("// @generated"));
    /// ```
    pub fn generate(&self, sources: &[Source]) -> Result<Vec<GeneratedFile>, Error> {
        let modules = pipeline::generate(sources, self.params, self.frames)?;
        Ok(modules
            .into_iter()
            .map(|(robot, module)| GeneratedFile {
                name: format!("{}.rs", robot.name),
                module: robot.name,
                contents: pipeline::file_text(&[module]),
            })
            .collect())
    }

    /// The include file's contents for `files`.
    pub fn include_contents(files: &[GeneratedFile]) -> String {
        let mut s = format!("// @generated by symdyn {}. Do not edit.\n", env!("CARGO_PKG_VERSION"));
        for f in files {
            s.push_str(&format!("include!(\"{}\");\n", f.name));
        }
        s
    }

    /// Reads the robot descriptions, generates, and writes `<out_dir>/<robot>.rs`
    /// (and the include file), each only if its bytes changed.
    ///
    /// On an invalid description nothing is written; every problem is printed
    /// as a `cargo::error=` line (file, line, column, field, what is accepted)
    /// when run by Cargo, and returned.
    pub fn compile(&self, paths: &[impl AsRef<Path>]) -> Result<(), Error> {
        let in_build_script = std::env::var_os("OUT_DIR").is_some();
        let result = self.compile_inner(paths, in_build_script);
        if let (Err(e), true) = (&result, in_build_script) {
            for line in e.to_string().lines() {
                println!("cargo::error={line}");
            }
        }
        result
    }

    fn compile_inner(&self, paths: &[impl AsRef<Path>], in_build_script: bool) -> Result<(), Error> {
        let out_dir = match (&self.out_dir, std::env::var_os("OUT_DIR")) {
            (Some(d), _) => d.clone(),
            (None, Some(d)) => PathBuf::from(d),
            (None, None) => return Err(Error::NoOutputDirectory),
        };
        let mut texts = Vec::new();
        for p in paths {
            let p = p.as_ref();
            if self.rerun_if_changed {
                println!("cargo:rerun-if-changed={}", p.display());
            }
            let text = std::fs::read_to_string(p).map_err(|error| Error::Io {
                path: p.to_path_buf(),
                action: "read the robot description",
                error,
            })?;
            texts.push((p.display().to_string(), text));
        }
        let sources: Vec<Source> = texts.iter().map(|(file, text)| Source { file, text }).collect();
        let files = self.generate(&sources)?;
        if in_build_script && self.print_warnings {
            for (file, text) in &texts {
                if let Ok(robot) = Robot::from_yaml_str(text, file) {
                    for w in robot.warnings.iter().filter(|d| d.severity == Severity::Warning) {
                        println!("cargo::warning={}", w.headline());
                    }
                }
            }
        }
        std::fs::create_dir_all(&out_dir).map_err(|error| Error::Io {
            path: out_dir.clone(),
            action: "create the output directory",
            error,
        })?;
        for f in &files {
            write_if_changed(&out_dir.join(&f.name), &f.contents)?;
        }
        if let Some(name) = &self.include_file {
            write_if_changed(&out_dir.join(name), &Builder::include_contents(&files))?;
        }
        Ok(())
    }
}

fn write_if_changed(path: &Path, contents: &str) -> Result<(), Error> {
    if std::fs::read(path).is_ok_and(|old| old == contents.as_bytes()) {
        return Ok(());
    }
    std::fs::write(path, contents).map_err(|error| Error::Io {
        path: path.to_path_buf(),
        action: "write the generated file",
        error,
    })
}

/// A small valid robot description, for examples.
pub const EXAMPLE_YAML: &str = "\
name: arm
description: a two-link planar arm, for the examples
convention: standard
joints:
  - { name: shoulder, type: revolute, a: 0.5, alpha: 0, d: 0, theta: 0,
      link: { mass: 2.0, com: [-0.25, 0, 0], inertia: { xx: 0.01, yy: 0.05, zz: 0.05 } } }
  - { name: elbow, type: revolute, a: 0.4, alpha: 0, d: 0, theta: 0,
      link: { mass: 1.0, com: [-0.2, 0, 0], inertia: { xx: 0.005, yy: 0.02, zz: 0.02 } } }
";
