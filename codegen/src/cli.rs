//! The `symdyn` command line: the third entry point over the same pipeline.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::commands::{eval, frames, table};
use crate::error::Error;
use crate::frames::FramedRobot;
use crate::frames::enumerate::FrameChoice;
use crate::model::Robot;
use crate::pipeline::{self, Source};
use crate::record::{Mode, ParamMode};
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
        /// Robot descriptions.
        #[arg(default_values = ["robots/puma560.yaml", "robots/stanford.yaml"])]
        robots: Vec<PathBuf>,
        /// The same numbers as JSON.
        #[arg(long)]
        json: bool,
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
    },
    /// Every link-frame assignment of chapter 9 with its p* pattern and operation counts.
    Frames {
        /// Robot description.
        robot: PathBuf,
        /// The same numbers as JSON.
        #[arg(long)]
        json: bool,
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
    },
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

/// Loads a robot file, printing its warnings to stderr.
fn load(path: &std::path::Path) -> Result<Robot, Error> {
    let robot = pipeline::load(path)?;
    for w in &robot.warnings {
        eprintln!("{w}");
    }
    Ok(robot)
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
        Command::Table { robots, json: as_json } => {
            let mut loaded = Vec::new();
            for path in robots {
                loaded.push((path.display().to_string(), load(path)?));
            }
            let tables = table::tables(&loaded);
            if *as_json {
                json(&tables)
            } else {
                table::markdown(&tables)
            }
        }
        Command::Emit { robot, params, frames } => {
            let file = robot.display().to_string();
            let text = read(robot, "read the robot description")?;
            let source = Source {
                file: &file,
                text: &text,
            };
            let (robots, generated) = pipeline::generate(&[source], (*params).into(), *frames)?;
            for w in robots.iter().flat_map(|r| &r.warnings) {
                eprintln!("{w}");
            }
            generated
        }
        Command::Frames { robot, json: as_json } => {
            let robot = load(robot)?;
            let report = frames::report(&robot);
            if *as_json {
                json(&report)
            } else {
                frames::markdown(&report)
            }
        }
        Command::Eval { robot, states, frames } => {
            let robot = load(robot)?;
            let file = states.display().to_string();
            let text = read(states, "read the file")?;
            let states = eval::parse_states(&text, &file, robot.dof())?;
            let framed = match frames {
                FrameChoice::AsWritten => FramedRobot::as_written(&robot),
                choice => pipeline::resolve(&robot, *choice, Mode::Folded).candidate.robot,
            };
            let model = Model::numeric(&framed);
            let results: Vec<_> = states.iter().map(|s| eval::evaluate(&model, s)).collect();
            json(&results)
        }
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
