//! The build.rs step: [`Builder`], in the shape of `prost_build::Config`.
//!
//! ```no_run
//! // build.rs
//! fn main() -> Result<(), symdyn::Error> {
//!     symdyn::Builder::new()
//!         .params(symdyn::ParamMode::Runtime)
//!         .compile(&["robots/puma560.yaml", "robots/stanford.yaml"])
//! }
//! ```
//!
//! ```text
//! // src/lib.rs
//! include!(concat!(env!("OUT_DIR"), "/robots.rs"));
//! ```

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::emit::{CodeOptions, Fma, ScalarType};
use crate::error::{Diagnostic, Error, Severity};
use crate::frames::enumerate::FrameChoice;
use crate::pipeline::{self, Source};
use crate::record::ParamMode;

/// The generated file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GeneratedFile {
    /// The file name ([`Builder::file_name`]).
    pub name: String,
    /// The modules it defines, one per robot, in the order given.
    pub modules: Vec<String>,
    /// The contents: an `@generated` line, then the modules (with the items
    /// they share in a `common` module beside them, or inside the one module).
    pub contents: String,
    /// The warnings, robot by robot: each description's own (such as an
    /// inertia that breaks the triangle inequality), then generation's (a
    /// frame search that its budget cut short, for a long chain).
    pub warnings: Vec<Diagnostic>,
}

/// Generates Rust modules from robot descriptions, for build scripts.
///
/// Options return `&mut Self` so they chain; [`compile`](Builder::compile)
/// reads the files, generates, and writes one file, `OUT_DIR/robots.rs` by
/// default, holding a module per robot (only when the bytes changed; through
/// a temporary file and a rename, so a build interrupted midway never leaves
/// half a file); [`generate`](Builder::generate) is the same without the file
/// system. Robots generated together share their types (`Pose`, `OpCounts`).
#[derive(Clone, Debug)]
pub struct Builder {
    params: ParamMode,
    frames: FrameChoice,
    out_dir: Option<PathBuf>,
    file_name: String,
    rerun_if_changed: bool,
    print_warnings: bool,
    crate_dir: Option<PathBuf>,
    tip: Option<String>,
    fma: Option<Fma>,
    lanes: usize,
    trig_inputs: bool,
    scalar: ScalarType,
}

impl Default for Builder {
    fn default() -> Builder {
        Builder::new()
    }
}

impl Builder {
    /// Folded parameters, optimal frames, output to `OUT_DIR/robots.rs`,
    /// `cargo:rerun-if-changed` printed for every file read.
    pub fn new() -> Builder {
        Builder {
            params: ParamMode::Folded,
            frames: FrameChoice::Optimal,
            out_dir: None,
            file_name: "robots.rs".to_string(),
            rerun_if_changed: true,
            print_warnings: true,
            crate_dir: None,
            tip: None,
            fma: None,
            lanes: 1,
            trig_inputs: false,
            scalar: ScalarType::F64,
        }
    }

    /// How the robot's constants enter the code (default [`ParamMode::Folded`]).
    ///
    /// ```
    /// let files = symdyn::Builder::new()
    ///     .params(symdyn::ParamMode::Runtime)
    ///     .generate(&[symdyn::Source { file: "arm.yaml", text: symdyn::EXAMPLE_YAML }])
    ///     .unwrap();
    /// assert!(files.contents.contains("pub struct Params"));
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
    /// assert!(files.contents.contains("link frames: dh"));
    /// ```
    pub fn frames(&mut self, choice: FrameChoice) -> &mut Self {
        self.frames = choice;
        self
    }

    /// Fused multiply-add (default `true` for `f64` code): every function is
    /// emitted twice in the same module, fused under
    /// `#[cfg(target_feature = "fma")]` (each product whose only reader is a
    /// sum becomes an `f64::mul_add` with it; a product with several readers
    /// is kept, and a sum of two such products fuses its left one) and
    /// unfused under `#[cfg(not(target_feature = "fma"))]` (without hardware
    /// FMA `f64::mul_add` is a slow library call), with a `<FUNCTION>_FUSED`
    /// constant each: the pairs fused, each one multiplication and one
    /// addition of `<FUNCTION>_COUNTS`. The fused code is what a build with
    /// `-C target-cpu=native` (on a CPU with FMA) or `-C target-feature=+fma`
    /// compiles; its results differ from the unfused ones by rounding only.
    /// It is the default because it is faster there (PUMA 560
    /// `inverse_dynamics`: 17 % fewer instructions, 1.09x the speed,
    /// docs/benchmarks.md); a default build for the x86-64 baseline compiles
    /// the unfused code. With `false`, the unfused functions alone, without
    /// `cfg`. `f32` code is never fused: with [`scalar`](Builder::scalar)
    /// `F32`, `fma(true)` is an error and the default is `false`.
    ///
    /// ```
    /// let arm = [symdyn::Source { file: "arm.yaml", text: symdyn::EXAMPLE_YAML }];
    /// let fused = symdyn::Builder::new().generate(&arm).unwrap().contents;
    /// assert_eq!(fused.matches("pub fn mass_matrix(").count(), 2);
    /// assert!(fused.contains("pub const MASS_MATRIX_FUSED: usize"));
    /// let unfused = symdyn::Builder::new().fma(false).generate(&arm).unwrap().contents;
    /// assert_eq!(unfused.matches("pub fn mass_matrix(").count(), 1);
    /// assert!(!unfused.contains("MASS_MATRIX_FUSED"));
    /// ```
    pub fn fma(&mut self, yes: bool) -> &mut Self {
        self.fma = Some(if yes { Fma::Target } else { Fma::Off });
        self
    }

    /// The fused functions of [`fma`](Builder::fma) only, without the
    /// `cfg`: for testing the fused code on a target without FMA (where each
    /// `mul_add` is a library call, correct but slow). Not for production use.
    #[doc(hidden)]
    pub fn fma_unconditional(&mut self) -> &mut Self {
        self.fma = Some(Fma::Always);
        self
    }

    /// States per call (default 1): with 4, every function but the control
    /// cycle also comes as a four-lane variant (`forward_kinematics_x4`,
    /// `jacobian_x4`, `tip_velocity_x4`, `jdot_qdot_x4`,
    /// `inverse_dynamics_x4`, `mass_matrix_x4`, `unified_x4`) taking and
    /// returning four states in struct-of-arrays form (`[[f64; 4]; DOF]`:
    /// element `[i][k]` is element `i` of state `k`; matrices
    /// `[row][col][k]`; a `PoseX4`, a `UnifiedX4`). Each operation is written
    /// once over the lanes (the module's `F64x4`, no `unsafe`, no
    /// intrinsics), which the compiler packs into SIMD instructions; each
    /// lane computes the scalar function's operations (the same counts per
    /// state) and equals it bit for bit. Any other number is an error of
    /// [`generate`](Builder::generate).
    ///
    /// ```
    /// let files = symdyn::Builder::new()
    ///     .lanes(4)
    ///     .generate(&[symdyn::Source { file: "arm.yaml", text: symdyn::EXAMPLE_YAML }])
    ///     .unwrap();
    /// assert!(files.contents.contains("pub fn inverse_dynamics_x4("));
    /// assert!(symdyn::Builder::new().lanes(3).generate(&[]).is_err());
    /// ```
    pub fn lanes(&mut self, lanes: usize) -> &mut Self {
        self.lanes = lanes;
        self
    }

    /// Trigonometry supplied by the caller (default `false`): with `true`,
    /// every function also comes as a variant that takes the sines and
    /// cosines of the joint angles first, `<function>_trig(sin_q, cos_q,
    /// q, ...)` (`forward_kinematics_trig`, `jacobian_trig`,
    /// `tip_velocity_trig`, `jdot_qdot_trig`, `inverse_dynamics_trig`,
    /// `mass_matrix_trig`, `unified_trig`, the control cycle's `rac_trig`
    /// and `rac_with_damping_trig`, and the identification regressor's
    /// `regressor_trig`), for callers who have them
    /// already (resolvers, a previous cycle, an outer loop over the same
    /// posture). `sin_q` and `cos_q` are `&[f64; DOF]` indexed by joint:
    /// entry `j` is read for a revolute joint whose angle is `q[j]` itself,
    /// and `q[j]` for a prismatic joint (and for a revolute joint whose angle
    /// has a constant offset in the module's link frames, that is a D-H theta
    /// that is not a multiple of 90 degrees, or any nonzero theta in
    /// [`ParamMode::General`]: its sine and cosine are computed from `q` as in
    /// the normal function); each function's doc lists the entries it reads,
    /// so passing the whole `q` with its sines and cosines is always right.
    /// The body is the normal function's with its `sin_cos` of those angles
    /// replaced by the inputs, with a `<FUNCTION>_TRIG_COUNTS` constant each
    /// (the counts but those angles' trig); given the module's own
    /// `sin_cos(*q)` it returns exactly what the normal function returns. The
    /// other functions are unchanged. With [`lanes`](Builder::lanes) the
    /// four-lane functions have such a variant too, `<function>_x4_trig(sin_q,
    /// cos_q, q, ...)` with `sin_q` and `cos_q` `&[[f64; 4]; DOF]` (element
    /// `[j][k]`: joint `j` of state `k`), which returns exactly what
    /// `<function>_x4` returns given each state's `sin_cos`.
    ///
    /// ```
    /// let files = symdyn::Builder::new()
    ///     .trig_inputs(true)
    ///     .generate(&[symdyn::Source { file: "arm.yaml", text: symdyn::EXAMPLE_YAML }])
    ///     .unwrap();
    /// assert!(files.contents.contains("pub fn inverse_dynamics_trig("));
    /// assert!(files.contents.contains("pub const INVERSE_DYNAMICS_TRIG_COUNTS: OpCounts"));
    /// ```
    pub fn trig_inputs(&mut self, yes: bool) -> &mut Self {
        self.trig_inputs = yes;
        self
    }

    /// The floating-point type of the generated code (default
    /// [`ScalarType::F64`]): with [`ScalarType::F32`] every constant, input, output
    /// and intermediate value is `f32` (for microcontrollers whose FPU has
    /// single precision only), the bodies the `f64` ones operation for
    /// operation (the same `<FUNCTION>_COUNTS`), and the module's `sin_cos` a
    /// float32 kernel in `f32` arithmetic (within 1e-7 of the exact values
    /// for |x| <= 4096 rad, its doc says how). The module has
    /// every function but the identification ones (`regressor`,
    /// `base_parameter_values`: identification is a least-squares fit over
    /// recorded data, offline and in `f64`); [`trig_inputs`](Builder::trig_inputs)
    /// combines with it, [`lanes`](Builder::lanes) and [`fma(true)`](Builder::fma)
    /// do not (an error of [`generate`](Builder::generate); `f32` code is
    /// unfused by default). Accuracy against
    /// the `f64` recursion, and the tolerances: docs/f32.md.
    ///
    /// ```
    /// use symdyn::ScalarType;
    /// let files = symdyn::Builder::new()
    ///     .scalar(ScalarType::F32)
    ///     .generate(&[symdyn::Source { file: "arm.yaml", text: symdyn::EXAMPLE_YAML }])
    ///     .unwrap();
    /// assert!(files.contents.contains("pub fn mass_matrix(q: &[f32; DOF]) -> SMatrix<f32, DOF, DOF>"));
    /// assert!(!files.contents.contains("f64"));
    /// assert!(symdyn::Builder::new().scalar(ScalarType::F32).lanes(4).generate(&[]).is_err());
    /// assert!(symdyn::Builder::new().scalar(ScalarType::F32).fma(true).generate(&[]).is_err());
    /// ```
    pub fn scalar(&mut self, scalar: ScalarType) -> &mut Self {
        self.scalar = scalar;
        self
    }

    /// The fusion of a pair's functions (pairs are `f64`): as asked, or the
    /// default, fused under `cfg`.
    fn pair_fma(&self) -> Fma {
        self.fma.unwrap_or_default()
    }

    /// The code options, or the error for an unsupported lane count or combination.
    fn code_options(&self) -> Result<CodeOptions, Error> {
        match self.lanes {
            1 | 4 => CodeOptions::new(self.fma, self.lanes == 4, self.trig_inputs, self.scalar),
            n => Err(Error::Usage {
                message: format!("lanes: {n} states per call is not supported; expected 1 or 4"),
            }),
        }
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
    /// assert!(dir.join("robots.rs").exists());
    /// ```
    pub fn out_dir(&mut self, dir: impl Into<PathBuf>) -> &mut Self {
        self.out_dir = Some(dir.into());
        self
    }

    /// The name of the file [`compile`](Builder::compile) writes in the
    /// output directory (default `robots.rs`); `lib.rs` includes it with
    /// `include!(concat!(env!("OUT_DIR"), "/robots.rs"));`.
    ///
    /// ```
    /// let dir = std::env::temp_dir().join(format!("symdyn-doc-file-name-{}", std::process::id()));
    /// std::fs::create_dir_all(&dir).unwrap();
    /// let yaml = dir.join("arm.yaml");
    /// std::fs::write(&yaml, symdyn::EXAMPLE_YAML).unwrap();
    /// symdyn::Builder::new()
    ///     .out_dir(&dir)
    ///     .file_name("arms.rs")
    ///     .emit_rerun_if_changed(false)
    ///     .compile(&[&yaml])
    ///     .unwrap();
    /// let text = std::fs::read_to_string(dir.join("arms.rs")).unwrap();
    /// assert!(text.contains("pub mod arm {"));
    /// ```
    pub fn file_name(&mut self, name: impl Into<String>) -> &mut Self {
        self.file_name = name.into();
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

    /// The directory that the robot files named in pair files
    /// ([`compile_pairs`](Builder::compile_pairs)) are expected in (default:
    /// the `CARGO_MANIFEST_DIR` that Cargo sets for build scripts, if set): a
    /// robot file that resolves outside it, through `..`, an absolute path or
    /// a symbolic link, is still read, with a warning that names where it is.
    ///
    /// ```
    /// let mut b = symdyn::Builder::new();
    /// b.crate_dir(env!("CARGO_MANIFEST_DIR"));
    /// ```
    pub fn crate_dir(&mut self, dir: impl Into<PathBuf>) -> &mut Self {
        self.crate_dir = Some(dir.into());
        self
    }

    /// The tip link of the serial chain read from each URDF file (default:
    /// the child link of the file's last movable joint, where its movable
    /// joints form one chain). The chain runs from the root link to it; YAML
    /// files are not affected.
    ///
    /// ```
    /// let urdf = r#"<robot name="pendulum">
    ///   <link name="base"/>
    ///   <link name="arm"><inertial><mass value="1"/><origin xyz="0 0 -0.5"/>
    ///     <inertia ixx="0.01" iyy="0.01" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
    ///   <link name="hand"/>
    ///   <joint name="swing" type="revolute"><parent link="base"/><child link="arm"/>
    ///     <axis xyz="0 1 0"/><limit lower="-1" upper="1"/></joint>
    ///   <joint name="wrist" type="fixed"><parent link="arm"/><child link="hand"/>
    ///     <origin xyz="0 0 -1"/></joint>
    /// </robot>"#;
    /// let files = symdyn::Builder::new()
    ///     .tip("hand")
    ///     .generate(&[symdyn::Source { file: "pendulum.urdf", text: urdf }])
    ///     .unwrap();
    /// assert!(files.contents.contains("pub mod pendulum {"));
    /// ```
    pub fn tip(&mut self, link: impl Into<String>) -> &mut Self {
        self.tip = Some(link.into());
        self
    }

    /// [`crate_dir`](Builder::crate_dir), or `CARGO_MANIFEST_DIR`.
    fn pairs_crate_dir(&self) -> Option<PathBuf> {
        self.crate_dir
            .clone()
            .or_else(|| std::env::var_os("CARGO_MANIFEST_DIR").map(PathBuf::from))
    }

    /// Generates the file for `sources`, without touching the file system.
    ///
    /// ```
    /// let file = symdyn::Builder::new()
    ///     .generate(&[symdyn::Source { file: "arm.yaml", text: symdyn::EXAMPLE_YAML }])
    ///     .unwrap();
    /// assert_eq!((file.name.as_str(), file.modules.as_slice()), ("robots.rs", &["arm".to_string()][..]));
    /// assert!(file.contents.starts_with("// @generated"));
    /// ```
    pub fn generate(&self, sources: &[Source]) -> Result<GeneratedFile, Error> {
        let (robots, contents) = pipeline::generate(
            sources,
            self.params,
            self.frames,
            self.tip.as_deref(),
            self.code_options()?,
        )?;
        Ok(GeneratedFile {
            name: self.file_name.clone(),
            modules: robots.iter().map(|r| r.name.clone()).collect(),
            contents,
            warnings: robots.into_iter().flat_map(|r| r.warnings).collect(),
        })
    }

    /// Reads the robot descriptions, generates, and writes `<out_dir>/<file name>`
    /// if its bytes changed.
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
            let text = crate::model::yaml::read_source(p).map_err(|error| Error::Io {
                path: p.to_path_buf(),
                action: "read the robot description",
                error,
            })?;
            texts.push((p.display().to_string(), text));
        }
        let sources: Vec<Source> = texts.iter().map(|(file, text)| Source { file, text }).collect();
        let file = self.generate(&sources)?;
        if in_build_script && self.print_warnings {
            for w in file.warnings.iter().filter(|d| d.severity == Severity::Warning) {
                println!("cargo::warning={}", w.headline());
            }
        }
        std::fs::create_dir_all(&out_dir).map_err(|error| Error::Io {
            path: out_dir.clone(),
            action: "create the output directory",
            error,
        })?;
        write_if_changed(&out_dir.join(&file.name), &file.contents)
    }
}

impl Builder {
    /// Reads the master-slave pair files at `paths` (and the robot files
    /// each names), generates one module per pair, and writes
    /// `<out_dir>/pairs.rs` if its bytes changed, with the optimal frames:
    /// folded (the law's gains and both arms' numbers literals, so every zero
    /// folds; the default), or with [`ParamMode::Runtime`] the gains a
    /// `Gains` argument and both arms' inertial parameters `Params`
    /// arguments (defaults: the files'). [`fma`](Builder::fma) applies to the
    /// controller and the arms' functions alike (fused under `cfg` by
    /// default); the frame option does not apply, nor do lanes, `_trig`
    /// variants or `f32`. Errors and rebuild tracking as [`compile`](Builder::compile),
    /// every file a pair reads tracked.
    pub fn compile_pairs(&self, paths: &[impl AsRef<Path>]) -> Result<(), Error> {
        let in_build_script = std::env::var_os("OUT_DIR").is_some();
        let result = self.compile_pairs_inner(paths, in_build_script);
        if let (Err(e), true) = (&result, in_build_script) {
            for line in e.to_string().lines() {
                println!("cargo::error={line}");
            }
        }
        result
    }

    /// The file [`compile_pairs`](Builder::compile_pairs) writes, for the
    /// pair files at `paths`, as text.
    pub fn generate_pairs(&self, paths: &[impl AsRef<Path>]) -> Result<String, Error> {
        let paths: Vec<&Path> = paths.iter().map(|p| p.as_ref()).collect();
        Ok(pipeline::generate_pairs_within(&paths, self.params, self.pairs_crate_dir().as_deref(), self.pair_fma())?.1)
    }

    fn compile_pairs_inner(&self, paths: &[impl AsRef<Path>], in_build_script: bool) -> Result<(), Error> {
        let out_dir = match (&self.out_dir, std::env::var_os("OUT_DIR")) {
            (Some(d), _) => d.clone(),
            (None, Some(d)) => PathBuf::from(d),
            (None, None) => return Err(Error::NoOutputDirectory),
        };
        let paths: Vec<&Path> = paths.iter().map(|p| p.as_ref()).collect();
        let (specs, contents) =
            pipeline::generate_pairs_within(&paths, self.params, self.pairs_crate_dir().as_deref(), self.pair_fma())?;
        if in_build_script {
            for spec in &specs {
                if self.rerun_if_changed {
                    for f in &spec.files {
                        println!("cargo:rerun-if-changed={}", f.display());
                    }
                }
                if self.print_warnings {
                    for w in spec.warnings.iter().filter(|d| d.severity == Severity::Warning) {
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
        write_if_changed(&out_dir.join("pairs.rs"), &contents)
    }
}

/// Writes `contents` to `path` unless it holds them already: into a temporary
/// file beside it, then renamed over it, so that `path` always holds either
/// its old bytes or all the new ones.
pub(crate) fn write_if_changed(path: &Path, contents: &str) -> Result<(), Error> {
    write_if_changed_with(path, contents, |file, bytes| file.write_all(bytes))
}

/// [`write_if_changed`], with `write` putting the bytes into the temporary
/// file (the seam a test uses to fail midway). Whatever fails, `path` keeps
/// its old bytes and the temporary file is removed; the temporary file is
/// flushed to the disk before the rename, and its name is unique to this
/// process and call, so builds writing the same file at once never mix.
fn write_if_changed_with(
    path: &Path,
    contents: &str,
    write: impl FnOnce(&mut dyn Write, &[u8]) -> std::io::Result<()>,
) -> Result<(), Error> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static CALLS: AtomicUsize = AtomicUsize::new(0);
    if std::fs::read(path).is_ok_and(|old| old == contents.as_bytes()) {
        return Ok(());
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let call = CALLS.fetch_add(1, Ordering::Relaxed);
    let temporary = path.with_file_name(format!(".{name}.{}.{call}.tmp", std::process::id()));
    let io = |action, error| Error::Io {
        path: path.to_path_buf(),
        action,
        error,
    };
    // Removed on every way out but the rename (an error, a panic in `write`).
    struct Temporary<'a>(&'a Path);
    impl Drop for Temporary<'_> {
        fn drop(&mut self) {
            let _ = std::fs::remove_file(self.0);
        }
    }
    let guard = Temporary(&temporary);
    std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&temporary)
        .and_then(|mut file| {
            write(&mut file, contents.as_bytes())?;
            file.sync_all()
        })
        .map_err(|e| io("write the generated file", e))?;
    std::fs::rename(&temporary, path).map_err(|e| io("replace the generated file", e))?;
    std::mem::forget(guard);
    Ok(())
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh directory for one test.
    fn directory(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("symdyn-builder-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    /// The names in `dir`, sorted.
    fn names(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    /// A writer that fails after writing half the bytes (as a full disk or
    /// an interrupted build would) leaves the old file whole and no
    /// temporary file; a good write then replaces it whole.
    #[test]
    fn a_write_that_fails_midway_leaves_the_old_file() {
        let dir = directory("midway");
        let path = dir.join("robots.rs");
        let old = "// the old module\n".repeat(100);
        std::fs::write(&path, &old).unwrap();
        let new = "// the new module, longer\n".repeat(1000);
        let half_then_fail = |file: &mut dyn Write, bytes: &[u8]| {
            file.write_all(&bytes[..bytes.len() / 2])?;
            Err(std::io::Error::other("the disk is full"))
        };
        let error = write_if_changed_with(&path, &new, half_then_fail).unwrap_err();
        assert!(error.to_string().contains("the disk is full"), "{error}");
        assert_eq!(std::fs::read_to_string(&path).unwrap(), old, "the old file is intact");
        assert_eq!(names(&dir), ["robots.rs"], "no temporary file is left");
        // A panic in the writer (an interrupted build) also leaves the old file.
        let caught = std::panic::catch_unwind(|| {
            let _ = write_if_changed_with(&path, &new, |file: &mut dyn Write, bytes: &[u8]| {
                file.write_all(&bytes[..10])?;
                panic!("interrupted")
            });
        });
        assert!(caught.is_err());
        assert_eq!(std::fs::read_to_string(&path).unwrap(), old, "the old file is intact");
        assert_eq!(names(&dir), ["robots.rs"], "no temporary file is left");
        // The good write.
        write_if_changed(&path, &new).unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), new);
        assert_eq!(names(&dir), ["robots.rs"], "no temporary file is left");
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// Unchanged bytes are not written again (the file's modification time
    /// stays, so Cargo does not rebuild), and a rename that fails (the
    /// target is a directory) leaves no temporary file.
    #[test]
    fn unchanged_bytes_are_not_rewritten_and_a_failed_rename_cleans_up() {
        let dir = directory("unchanged");
        let path = dir.join("robots.rs");
        write_if_changed(&path, "same").unwrap();
        let never = |_: &mut dyn Write, _: &[u8]| -> std::io::Result<()> { panic!("written again") };
        write_if_changed_with(&path, "same", never).unwrap();
        let target = dir.join("pairs.rs");
        std::fs::create_dir_all(target.join("inside")).unwrap();
        assert!(write_if_changed(&target, "text").is_err());
        assert_eq!(names(&dir), ["pairs.rs", "robots.rs"]);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
