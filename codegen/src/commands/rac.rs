//! `symdyn rac`: the generic resolved acceleration control cycle on a list of
//! states (JSON in, JSON out), DESIGN.md "Resolved acceleration control".
//!
//! Input, per state: `q`, `qd` (n numbers), optional `wrench` (6, default
//! zeros), `target` `{position [3], rotation [3][3] rows, velocity [6],
//! acceleration [6]}`, `gains` `{k1 [6], k2 [6]}`. Output, per state: `error`
//! [6], `acceleration` [6], `qdd` [n], `tau` [n], `manipulability`, `damping`.

use serde::{Deserialize, Serialize};

use super::json_path::{Step, locate};
use crate::control::Task;
use crate::control::rac::{Cycle, Gains, Target, cycle};
use crate::control::solve::Damping;
use crate::error::{Error, StateProblem};
use crate::recursions::{Mat3, Model, Vec3, Wrench};

/// The desired motion, as read.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub(crate) struct TargetIn {
    position: [f64; 3],
    rotation: [[f64; 3]; 3],
    velocity: [f64; 6],
    acceleration: [f64; 6],
}

/// The gains, as read.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub(crate) struct GainsIn {
    k1: [f64; 6],
    k2: [f64; 6],
}

/// One input state.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub(crate) struct RacStateIn {
    q: Vec<f64>,
    qd: Vec<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    wrench: Option<[f64; 6]>,
    target: TargetIn,
    gains: GainsIn,
}

/// One cycle's outputs.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
pub(crate) struct RacStateOut {
    error: [f64; 6],
    acceleration: [f64; 6],
    qdd: Vec<f64>,
    tau: Vec<f64>,
    manipulability: f64,
    damping: f64,
}

/// How far from orthonormal (`max |R R^T - I|`) a target rotation may be.
pub(crate) const ROTATION_TOLERANCE: f64 = 1e-6;

const EXPECTED: &str = "expected a JSON array of states {\"q\": [n], \"qd\": [n], \"wrench\": [6, optional], \
     \"target\": {\"position\": [3], \"rotation\": [3 rows of 3], \"velocity\": [6], \"acceleration\": [6]}, \
     \"gains\": {\"k1\": [6], \"k2\": [6]}}";

/// Parses a states file. Every problem is reported with the file, line and
/// column, and the field (a syntax error, a wrong length, a rotation that is
/// not orthonormal with determinant +1 to [`ROTATION_TOLERANCE`]).
pub(crate) fn parse_states(text: &str, file: &str, dof: usize) -> Result<Vec<RacStateIn>, Error> {
    let fail = |problems| Error::States {
        file: file.to_string(),
        problems,
    };
    let states: Vec<RacStateIn> = serde_json::from_str(text).map_err(|e| {
        fail(vec![StateProblem {
            position: Some((e.line(), e.column())),
            field: String::new(),
            message: format!("{}; {EXPECTED}", super::json_message(&e)),
        }])
    })?;
    let mut problems = Vec::new();
    let mut problem = |path: &[Step], message: String| {
        let field = path.iter().fold("states".to_string(), |f, s| match s {
            Step::Index(k) => format!("{f}[{k}]"),
            Step::Key(key) => format!("{f}.{key}"),
        });
        problems.push(StateProblem {
            position: locate(text, path),
            field,
            message,
        })
    };
    for (k, s) in states.iter().enumerate() {
        for (name, v) in [("q", &s.q), ("qd", &s.qd)] {
            if v.len() != dof {
                let plural = if v.len() == 1 { "" } else { "s" };
                problem(
                    &[Step::Index(k), Step::Key(name)],
                    format!("{} number{plural} given; the robot has {dof} joints", v.len()),
                );
            }
        }
        let r = s.target.rotation;
        let off = (0..3)
            .flat_map(|i| (0..3).map(move |j| (i, j)))
            .map(|(i, j)| {
                let dot: f64 = (0..3).map(|c| r[i][c] * r[j][c]).sum();
                (dot - if i == j { 1.0 } else { 0.0 }).abs()
            })
            .fold(0.0, f64::max);
        let det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
            + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
        let is_rotation = off <= ROTATION_TOLERANCE && det > 0.0;
        if !is_rotation {
            problem(
                &[Step::Index(k), Step::Key("target"), Step::Key("rotation")],
                format!(
                    "not a rotation matrix: max |R R^T - I| = {off:.3e}, det R = {det:.6}; expected an \
                     orthonormal matrix with determinant +1, rows, to {ROTATION_TOLERANCE:e}"
                ),
            );
        }
    }
    if problems.is_empty() {
        Ok(states)
    } else {
        Err(fail(problems))
    }
}

/// Runs the generic cycle on one state.
pub(crate) fn evaluate(model: &Model<f64>, task: &Task, damping: &Damping, s: &RacStateIn) -> RacStateOut {
    let t = &s.target;
    let target = Target {
        position: Vec3::new(t.position[0], t.position[1], t.position[2]),
        rotation: Mat3::from_rows(t.rotation),
        velocity: t.velocity,
        acceleration: t.acceleration,
    };
    let gains = Gains {
        k1: s.gains.k1,
        k2: s.gains.k2,
    };
    let wrench = Wrench::from_array(s.wrench.unwrap_or([0.0; 6]));
    let Cycle {
        tau,
        qdd,
        acceleration,
        error,
        manipulability,
        damping,
    } = cycle(model, task, damping, &s.q, &s.qd, &wrench, &target, &gains)
        .expect("lengths checked by parse_states, task by the caller");
    RacStateOut {
        error,
        acceleration,
        qdd,
        tau,
        manipulability,
        damping,
    }
}
