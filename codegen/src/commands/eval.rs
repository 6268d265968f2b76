//! `symdyn eval`: the generic recursion on a list of states (JSON in, JSON out).
//!
//! Input: a JSON array of objects with `q`, `qd`, `qdd` (arrays of n numbers, SI)
//! and optional `wrench` (`[fx, fy, fz, nx, ny, nz]`, world coordinates, the force
//! and moment the tool applies at the tool point). Output, per state:
//! `position` (3), `rotation` (3 x 3, rows), `jacobian` (6 x n, rows), `velocity` (6),
//! `jdot_qdot` (6), `tau` (n), `mass_matrix` (n x n, rows).

use serde::{Deserialize, Serialize};

use crate::error::{Error, StateProblem};
use crate::recursions::{Model, Vec3, Wrench, unified};

/// One input state.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub(crate) struct StateIn {
    /// Joint positions (rad or m).
    pub(crate) q: Vec<f64>,
    /// Joint velocities.
    pub(crate) qd: Vec<f64>,
    /// Joint accelerations.
    pub(crate) qdd: Vec<f64>,
    /// Tip wrench `[fx, fy, fz, nx, ny, nz]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) wrench: Option<[f64; 6]>,
}

/// The outputs for one state.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
pub(crate) struct StateOut {
    /// Tool position, world coordinates.
    pub(crate) position: [f64; 3],
    /// Tool orientation, rows.
    pub(crate) rotation: [[f64; 3]; 3],
    /// 6 x n Jacobian, rows (linear on top).
    pub(crate) jacobian: Vec<Vec<f64>>,
    /// `J qdot`.
    pub(crate) velocity: [f64; 6],
    /// `Jdot qdot`.
    pub(crate) jdot_qdot: [f64; 6],
    /// Joint torques (forces).
    pub(crate) tau: Vec<f64>,
    /// M(q), rows.
    pub(crate) mass_matrix: Vec<Vec<f64>>,
}

/// Parses a states file. Errors name the file, line and column (JSON syntax) or
/// the state and field (wrong length, non-finite number).
pub(crate) fn parse_states(text: &str, file: &str, dof: usize) -> Result<Vec<StateIn>, Error> {
    let fail = |problems| Error::States {
        file: file.to_string(),
        problems,
    };
    let states: Vec<StateIn> = serde_json::from_str(text).map_err(|e| {
        fail(vec![StateProblem {
            position: Some((e.line(), e.column())),
            field: String::new(),
            message: format!(
                "{}; expected a JSON array of states {{\"q\": [..], \"qd\": [..], \"qdd\": [..], \"wrench\": [6 numbers, optional]}}",
                super::json_message(&e)
            ),
        }])
    })?;
    let mut problems = Vec::new();
    let mut problem = |field: String, message: String| {
        problems.push(StateProblem {
            position: None,
            field,
            message,
        })
    };
    for (k, s) in states.iter().enumerate() {
        for (name, v) in [("q", &s.q), ("qd", &s.qd), ("qdd", &s.qdd)] {
            if v.len() != dof {
                problem(
                    format!("states[{k}].{name}"),
                    format!(
                        "{} number{} given; the robot has {dof} joints",
                        v.len(),
                        if v.len() == 1 { "" } else { "s" }
                    ),
                );
            }
            if let Some(j) = v.iter().position(|x| !x.is_finite()) {
                problem(format!("states[{k}].{name}[{j}]"), "not a finite number".to_string());
            }
        }
        if let Some(w) = &s.wrench
            && let Some(j) = w.iter().position(|x| !x.is_finite())
        {
            problem(format!("states[{k}].wrench[{j}]"), "not a finite number".to_string());
        }
    }
    if problems.is_empty() {
        Ok(states)
    } else {
        Err(fail(problems))
    }
}

/// Runs the generic recursion (the thesis's unified computation) on one state.
pub(crate) fn evaluate(model: &Model<f64>, s: &StateIn) -> StateOut {
    let wrench = s.wrench.map(Wrench::from_array);
    let u = unified::unified(model, &s.q, &s.qd, &s.qdd, wrench.as_ref());
    let Vec3 { x, y, z } = u.pose.position;
    StateOut {
        position: [x, y, z],
        rotation: u.pose.rotation.rows(),
        jacobian: u.jacobian.rows(),
        velocity: u.velocity,
        jdot_qdot: u.jdot_qdot,
        tau: u.tau,
        mass_matrix: u.mass_matrix,
    }
}
