//! The `symdyn` command line: the third entry point over the same pipeline.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::commands::{analyze, control, eval, frames, rac, simulate, table};
use crate::control::Task;
use crate::control::solve::Damping;
use crate::emit::ScalarType;
use crate::error::Error;
use crate::frames::enumerate::FrameChoice;
use crate::model::{Robot, TaskComponent};
use crate::pair::PairSpec;
use crate::pipeline::{self, Source};
use crate::record::ParamMode;
use crate::recursions::Model;

/// symdyn: D-H robot arms in YAML to kinematics and dynamics.
#[derive(Debug, Parser)]
#[command(name = "symdyn", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Operation counts of the generated functions beside published counts.
    Table {
        /// Robot descriptions, and master-slave pair files (a file whose top
        /// level names a `master`).
        #[arg(default_values = ["robots/puma560.yaml", "robots/stanford.yaml", "robots/pairs/puma560_stanford.yaml"])]
        robots: Vec<PathBuf>,
        /// The same numbers as JSON.
        #[arg(long)]
        json: bool,
        /// The tip link of a URDF file's chain (default: the child link of
        /// its last movable joint, where its movable joints form one chain).
        #[arg(long, value_name = "LINK")]
        tip: Option<String>,
    },
    /// Print the generated Rust module for a robot.
    Emit {
        /// Robot description.
        robot: PathBuf,
        /// How the robot's constants enter the code.
        #[arg(long, value_enum, default_value = "folded")]
        params: Params,
        /// Link frames: optimal, thesis, dh, craig or as_written.
        #[arg(long, default_value = "optimal", value_parser = parse_frames)]
        frames: FrameChoice,
        /// Fused multiply-add, the default for f64: every function also
        /// fused (`mul_add`) under `cfg(target_feature = "fma")`, the unfused
        /// code the fallback (with --scalar f32: an error).
        #[arg(long, overrides_with = "no_fma")]
        fma: bool,
        /// The unfused functions only, without `cfg` (the default for f32).
        #[arg(long, overrides_with = "fma")]
        no_fma: bool,
        /// States per call: 1, or 4 for the four-lane functions too
        /// (`inverse_dynamics_x4`, ...: four states in struct-of-arrays form).
        #[arg(long, default_value_t = 1, value_parser = parse_lanes)]
        lanes: usize,
        /// Trigonometry supplied by the caller: every function also as
        /// `<function>_trig(sin_q, cos_q, q, ...)`, taking the joint angles'
        /// sines and cosines instead of computing them (with --lanes 4 the
        /// four-lane ones too, `<function>_x4_trig`).
        #[arg(long)]
        trig_inputs: bool,
        /// The floating-point type: f64, or f32 (single precision for
        /// microcontrollers; not with --lanes 4 or --fma).
        #[arg(long, default_value = "f64", value_parser = parse_scalar)]
        scalar: ScalarType,
        /// The tip link of a URDF file's chain (default: the child link of
        /// its last movable joint, where its movable joints form one chain).
        #[arg(long, value_name = "LINK")]
        tip: Option<String>,
    },
    /// Write a robot as another format: `--urdf`, an equivalent URDF file
    /// (links, joints, inertials, limits, damping; the tool frame is the
    /// link `tool`).
    Export {
        /// Robot description (YAML, or URDF).
        robot: PathBuf,
        /// Write URDF (the one format export writes).
        #[arg(long)]
        urdf: bool,
        /// Write to this file (through a temporary file and a rename)
        /// instead of stdout.
        #[arg(long, value_name = "FILE")]
        out: Option<PathBuf>,
        /// The tip link of a URDF file's chain (default: the child link of
        /// its last movable joint, where its movable joints form one chain).
        #[arg(long, value_name = "LINK")]
        tip: Option<String>,
    },
    /// Every link-frame assignment of chapter 9 with its p* pattern and operation counts.
    Frames {
        /// Robot description.
        robot: PathBuf,
        /// The same numbers as JSON.
        #[arg(long)]
        json: bool,
        /// The tip link of a URDF file's chain (default: the child link of
        /// its last movable joint, where its movable joints form one chain).
        #[arg(long, value_name = "LINK")]
        tip: Option<String>,
    },
    /// Run the generic recursion on each state of a JSON file.
    Eval {
        /// Robot description.
        robot: PathBuf,
        /// JSON array of {"q", "qd", "qdd", "wrench"?} states.
        #[arg(long)]
        states: PathBuf,
        /// Link frames the recursion runs in (the outputs do not depend on them):
        /// as_written (default), optimal, thesis, dh or craig.
        #[arg(long, default_value = "as_written", value_parser = parse_frames)]
        frames: FrameChoice,
        /// The tip link of a URDF file's chain (default: the child link of
        /// its last movable joint, where its movable joints form one chain).
        #[arg(long, value_name = "LINK")]
        tip: Option<String>,
    },
    /// Run the generic resolved acceleration control cycle on each state of a JSON file.
    Rac {
        /// Robot description.
        robot: PathBuf,
        /// JSON array of {"q", "qd", "wrench"?, "target", "gains"} states.
        #[arg(long)]
        states: PathBuf,
        /// Link frames the cycle runs in (the outputs do not depend on them):
        /// as_written (default), optimal, thesis, dh or craig.
        #[arg(long, default_value = "as_written", value_parser = parse_frames)]
        frames: FrameChoice,
        /// The controlled components, e.g. `x,y,rz` (default: the robot file's
        /// `task`, else all six for an arm of six or more joints).
        #[arg(long, value_delimiter = ',', value_parser = parse_component)]
        task: Option<Vec<TaskComponent>>,
        /// The manipulability below which the singularity-robust inverse damps.
        #[arg(long, default_value_t = Damping::DEFAULT.w0)]
        w0: f64,
        /// The largest damping k^2 of the singularity-robust inverse (at manipulability 0).
        #[arg(long, default_value_t = Damping::DEFAULT.k0)]
        k0: f64,
        /// The tip link of a URDF file's chain (default: the child link of
        /// its last movable joint, where its movable joints form one chain).
        #[arg(long, value_name = "LINK")]
        tip: Option<String>,
    },
    /// Run a master-slave pair's generic law on each state of a JSON file.
    Control {
        /// Pair file (robots/pairs/*.yaml).
        pair: PathBuf,
        /// JSON array of {"master": {"q", "qd", "qdd", "wrench"?}, "slave": {...}} states.
        #[arg(long)]
        states: PathBuf,
    },
    /// The chapter 2 analyses of a 1-DOF scenario's law: conditions (A)-(D),
    /// the ideal response, J_p and J_f, stability and passivity.
    Analyze {
        /// Scenario file with a 1-DOF pair, an impedance operator and an
        /// impedance object or none.
        scenario: PathBuf,
        /// The same numbers as JSON.
        #[arg(long)]
        json: bool,
        /// The indices' upper frequency w_max (rad/s; default 2 pi 100).
        #[arg(long)]
        w_max: Option<f64>,
        /// The time constant T of the indices' first-order-lag weight (s;
        /// default 1/(2 pi 50); 0 for no weight).
        #[arg(long)]
        lag: Option<f64>,
        /// Integrate the indices over f in Hz instead of w in rad/s.
        #[arg(long)]
        hertz: bool,
        /// Write the plots (Bode magnitudes, sigma_max(S(jw))) into this directory.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Simulate a master-slave pair in a scenario: trace.csv, summary.json
    /// and plots in --out (without a scenario: list the shipped ones).
    Simulate {
        /// Scenario files (robots/scenarios/*.yaml). With several, each run
        /// goes into `DIR/<scenario>/` and a comparison figure into DIR.
        scenarios: Vec<PathBuf>,
        /// Output directory (created if missing).
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

fn parse_component(s: &str) -> Result<TaskComponent, String> {
    TaskComponent::ALL
        .iter()
        .copied()
        .find(|c| c.name() == s)
        .ok_or_else(|| format!("unknown task component `{s}`; expected x, y, z, rx, ry or rz"))
}

/// `--params`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Params {
    /// Every constant a literal.
    Folded,
    /// Inertials, gravity and friction in a `Params` struct.
    Runtime,
}

impl From<Params> for ParamMode {
    fn from(p: Params) -> ParamMode {
        match p {
            Params::Folded => ParamMode::Folded,
            Params::Runtime => ParamMode::Runtime,
        }
    }
}

fn parse_lanes(s: &str) -> Result<usize, String> {
    match s {
        "1" => Ok(1),
        "4" => Ok(4),
        _ => Err(format!("unknown lanes `{s}`; expected 1 or 4")),
    }
}

fn parse_scalar(s: &str) -> Result<ScalarType, String> {
    ScalarType::from_name(s).ok_or_else(|| format!("unknown scalar `{s}`; expected {}", ScalarType::expected()))
}

fn parse_frames(s: &str) -> Result<FrameChoice, String> {
    FrameChoice::from_name(s).ok_or_else(|| {
        let names: Vec<&str> = FrameChoice::ALL.iter().map(|c| c.name()).collect();
        format!("unknown frames `{s}`; expected one of {}", names.join(", "))
    })
}

/// Parses the arguments and runs; errors go to stderr.
pub fn run() -> ExitCode {
    let cli = Cli::parse();
    match execute(&cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("{error}");
            ExitCode::FAILURE
        }
    }
}

/// Loads a robot file (URDF: the chain to `tip`), printing its warnings to stderr.
fn load(path: &std::path::Path, tip: Option<&str>) -> Result<Robot, Error> {
    check_tip(path, tip)?;
    let robot = Robot::from_file(path, tip)?;
    for w in &robot.warnings {
        eprintln!("{w}");
    }
    Ok(robot)
}

/// `--tip` names a link of a URDF file; for a YAML robot it is a usage error.
fn check_tip(path: &std::path::Path, tip: Option<&str>) -> Result<(), Error> {
    match tip {
        Some(link) if !crate::model::urdf::is_urdf(&path.display().to_string()) => Err(Error::Usage {
            message: format!(
                "--tip {link}: {} is not a URDF file (a name ending in .urdf); the tip link applies to URDF files only",
                path.display()
            ),
        }),
        _ => Ok(()),
    }
}

/// Whether a description is a master-slave pair file: its top level names
/// a `master` (a robot file never has that key).
fn is_pair_file(text: &str) -> bool {
    text.lines().any(|l| l.starts_with("master:"))
}

fn load_pair(path: &std::path::Path) -> Result<PairSpec, Error> {
    let spec = PairSpec::from_yaml_file(path)?;
    for w in &spec.warnings {
        eprintln!("{w}");
    }
    Ok(spec)
}

fn read(path: &std::path::Path, what: &'static str) -> Result<String, Error> {
    std::fs::read_to_string(path).map_err(|error| Error::Io {
        path: path.to_path_buf(),
        action: what,
        error,
    })
}

fn json(value: &impl serde::Serialize) -> String {
    let mut text = serde_json::to_string_pretty(value).expect("the outputs serialize");
    text.push('\n');
    text
}

/// Runs one command, writing its output to stdout (only once it is complete).
pub fn execute(command: &Command) -> Result<(), Error> {
    let text = match command {
        Command::Table {
            robots,
            json: as_json,
            tip,
        } => {
            let (mut loaded, mut pairs) = (Vec::new(), Vec::new());
            if tip.is_some()
                && !robots
                    .iter()
                    .any(|p| crate::model::urdf::is_urdf(&p.display().to_string()))
            {
                check_tip(&robots[0], tip.as_deref())?;
            }
            for path in robots {
                let file = path.display().to_string();
                if crate::model::urdf::is_urdf(&file) {
                    loaded.push((file, load(path, tip.as_deref())?));
                } else if is_pair_file(&read(path, "read the description")?) {
                    pairs.push((file, load_pair(path)?));
                } else {
                    loaded.push((file, load(path, None)?));
                }
            }
            let tables = table::tables(&loaded, &pairs);
            if *as_json {
                json(&tables)
            } else {
                table::markdown(&tables)
            }
        }
        Command::Emit {
            robot,
            params,
            frames,
            tip,
            fma,
            no_fma,
            lanes,
            trig_inputs,
            scalar,
        } => {
            check_tip(robot, tip.as_deref())?;
            // What was asked for (`None`: the default, fused under `cfg` for f64).
            let fma = match (*fma, *no_fma) {
                (true, _) => Some(crate::emit::Fma::Target),
                (_, true) => Some(crate::emit::Fma::Off),
                _ => None,
            };
            let file = robot.display().to_string();
            let text = read(robot, "read the robot description")?;
            if !crate::model::urdf::is_urdf(&file) && is_pair_file(&text) {
                if *scalar != ScalarType::F64 {
                    return Err(Error::Usage {
                        message: format!(
                            "emit: --scalar {} applies to robots; a pair's module is f64",
                            scalar.name()
                        ),
                    });
                }
                // The robot-only options, which would otherwise be ignored.
                let mut robot_only = Vec::new();
                if *frames != FrameChoice::Optimal {
                    robot_only.push(format!("--frames {}", frames.name()));
                }
                if *lanes != 1 {
                    robot_only.push(format!("--lanes {lanes}"));
                }
                if *trig_inputs {
                    robot_only.push("--trig-inputs".to_string());
                }
                if !robot_only.is_empty() {
                    return Err(Error::Usage {
                        message: format!(
                            "emit: {} apply to robots; a pair's module has its arms' functions in the optimal \
                             frames, one state per call, and its controller (for a pair file: --params, --fma, \
                             --no-fma)",
                            robot_only.join(", ")
                        ),
                    });
                }
                // A pair: optimal frames, folded or runtime.
                let (specs, generated) =
                    pipeline::generate_pairs(&[robot.as_path()], (*params).into(), fma.unwrap_or_default())?;
                for w in specs.iter().flat_map(|s| &s.warnings) {
                    eprintln!("{w}");
                }
                generated
            } else {
                let source = Source {
                    file: &file,
                    text: &text,
                };
                let options = crate::emit::CodeOptions::new(fma, *lanes == 4, *trig_inputs, *scalar)?;
                let (robots, generated) =
                    pipeline::generate(&[source], (*params).into(), *frames, tip.as_deref(), options)?;
                for w in robots.iter().flat_map(|r| &r.warnings) {
                    eprintln!("{w}");
                }
                generated
            }
        }
        Command::Export { robot, urdf, out, tip } => {
            if !urdf {
                return Err(Error::Usage {
                    message: "export: name the format: --urdf (the one format export writes)".to_string(),
                });
            }
            let file = robot.display().to_string();
            let loaded = load(robot, tip.as_deref())?;
            if loaded.gravity != crate::model::urdf::write::URDF_GRAVITY {
                eprintln!(
                    "{file}: warning: gravity {:?} is not in the URDF (it has none; symdyn reads URDF with [0, 0, -9.81])",
                    loaded.gravity
                );
            }
            let text = crate::model::urdf::write::urdf(&loaded, &file);
            match out {
                Some(path) => {
                    crate::builder::write_if_changed(path, &text)?;
                    String::new()
                }
                None => text,
            }
        }
        Command::Frames {
            robot,
            json: as_json,
            tip,
        } => {
            let robot = load(robot, tip.as_deref())?;
            let report = frames::report(&robot);
            if *as_json {
                json(&report)
            } else {
                frames::markdown(&report)
            }
        }
        Command::Eval {
            robot,
            states,
            frames,
            tip,
        } => {
            let robot = load(robot, tip.as_deref())?;
            let file = states.display().to_string();
            let text = read(states, "read the file")?;
            let states = eval::parse_states(&text, &file, robot.dof())?;
            let model = Model::numeric(&pipeline::framed(&robot, *frames, ParamMode::Folded));
            let results: Vec<_> = states.iter().map(|s| eval::evaluate(&model, s)).collect();
            json(&results)
        }
        Command::Rac {
            robot: path,
            states,
            frames,
            task,
            w0,
            k0,
            tip,
        } => {
            let robot = load(path, tip.as_deref())?;
            let task = match task {
                Some(components) => Task::of(components),
                None => Task::of_robot(&robot).ok_or_else(|| Error::Usage {
                    message: format!(
                        "{}: the robot has {} joints and its file names no `task`; give one there \
                         (`task: [x, y]`) or with --task x,y",
                        path.display(),
                        robot.dof()
                    ),
                })?,
            };
            if robot.dof() > crate::control::MAX_JOINTS {
                return Err(Error::Usage {
                    message: format!(
                        "{}: {} joints; the control cycle is made for arms of up to {} joints",
                        path.display(),
                        robot.dof(),
                        crate::control::MAX_JOINTS
                    ),
                });
            }
            if task.len() > robot.dof() {
                return Err(Error::Usage {
                    message: format!(
                        "--task: {} components for an arm with {} joints; a task has at most as many components as joints",
                        task.len(),
                        robot.dof()
                    ),
                });
            }
            if !(*w0 >= 0.0 && *k0 >= 0.0 && w0.is_finite() && k0.is_finite()) {
                return Err(Error::Usage {
                    message: format!("--w0 {w0} --k0 {k0}: both must be finite and non-negative"),
                });
            }
            let damping = Damping { w0: *w0, k0: *k0 };
            let file = states.display().to_string();
            let text = read(states, "read the file")?;
            let states = rac::parse_states(&text, &file, robot.dof())?;
            let model = Model::numeric(&pipeline::framed(&robot, *frames, ParamMode::Folded));
            let results: Vec<_> = states
                .iter()
                .map(|s| rac::evaluate(&model, &task, &damping, s))
                .collect();
            json(&results)
        }
        Command::Control { pair, states } => {
            let pair = PairSpec::from_yaml_file(pair)?;
            for w in &pair.warnings {
                eprintln!("{w}");
            }
            let file = states.display().to_string();
            let text = read(states, "read the file")?;
            let parsed = control::parse_states(&text, &file, [pair.master.dof(), pair.slave.dof()])?;
            json(&control::evaluate(&pair.generic(), &parsed, &text, &file)?)
        }
        Command::Analyze {
            scenario,
            json: as_json,
            w_max,
            lag,
            hertz,
            out,
        } => {
            let spec = crate::scenario::ScenarioSpec::from_yaml_file(scenario)?;
            for w in &spec.warnings {
                eprintln!("{w}");
            }
            let defaults = analyze::Options::default();
            let options = analyze::Options {
                w_max: w_max.unwrap_or(defaults.w_max),
                lag: lag.unwrap_or(defaults.lag),
                hertz: *hertz,
            };
            let (setting, report) = analyze::report(&spec, &options)?;
            if let Some(out) = out {
                analyze::write_plots(&spec, &setting, out)?;
            }
            if *as_json {
                json(&report)
            } else {
                analyze::text(&report)
            }
        }
        Command::Simulate { scenarios, out } => match (scenarios.as_slice(), out) {
            ([], _) => simulate::listing(),
            (_, None) => {
                return Err(Error::Usage {
                    message: "simulate: give the output directory with --out DIR".into(),
                });
            }
            (paths, Some(out)) => {
                let mut specs = Vec::with_capacity(paths.len());
                for path in paths {
                    let spec = crate::scenario::ScenarioSpec::from_yaml_file(path)?;
                    for w in &spec.warnings {
                        eprintln!("{w}");
                    }
                    specs.push(spec);
                }
                let mut summaries = Vec::new();
                let mut runs = Vec::new();
                for spec in specs {
                    let dir = if paths.len() == 1 {
                        out.clone()
                    } else {
                        out.join(&spec.name)
                    };
                    let mut progress = simulate::Progress::new(&spec);
                    let run = simulate::run(&spec, &mut |k, n| progress.update(k, n));
                    progress.finish();
                    let run = run?;
                    let summary = simulate::write_outputs(&run, &dir)?;
                    simulate::write_plots(&spec, &run, &dir)?;
                    if let Some(stop) = &run.stopped {
                        return Err(Error::Simulation {
                            file: spec.path.display().to_string(),
                            message: format!("{stop}; the trace up to there is in {}", dir.display()),
                        });
                    }
                    summaries.push(summary);
                    runs.push((spec, run));
                }
                if runs.len() > 1 {
                    simulate::write_comparison(&runs, out)?;
                }
                summaries.concat()
            }
        },
    };
    std::io::stdout()
        .lock()
        .write_all(text.as_bytes())
        .map_err(|error| Error::Io {
            path: "<stdout>".into(),
            action: "write the output",
            error,
        })
}
