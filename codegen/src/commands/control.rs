//! `symdyn control`: a master-slave pair's generic law on a list of states
//! (JSON in, JSON out), DESIGN.md "Master-slave pairs".
//!
//! Input, per state: `master` and `slave`, each `{ "q": [n], "qd": [n],
//! "qdd": [n], "wrench": [6] }` (the wrench optional, default zeros: for the
//! master what the operator applies to it, for the slave what it applies to
//! the object, world coordinates at the tool point). Output, per state:
//! `tau_master` [n], `tau_slave` [n], computed by
//! [`bilateral::control`](crate::control::bilateral::control).

use serde::{Deserialize, Serialize};

use super::json_path::{Step, locate};
use crate::control::bilateral::{Pair, Signals, control};
use crate::error::{Error, StateProblem};

/// One arm's measured signals, as read.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub(crate) struct ArmIn {
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    wrench: Option<[f64; 6]>,
}

/// One input state.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub(crate) struct ControlStateIn {
    master: ArmIn,
    slave: ArmIn,
}

/// One cycle's torques.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
pub(crate) struct ControlStateOut {
    tau_master: Vec<f64>,
    tau_slave: Vec<f64>,
}

const EXPECTED: &str = "expected a JSON array of states {\"master\": {\"q\": [n], \"qd\": [n], \"qdd\": [n], \
     \"wrench\": [6, optional]}, \"slave\": {\"q\": [n], \"qd\": [n], \"qdd\": [n], \"wrench\": [6, optional]}}";

fn field(path: &[Step]) -> String {
    path.iter().fold("states".to_string(), |f, s| match s {
        Step::Index(k) => format!("{f}[{k}]"),
        Step::Key(key) => format!("{f}.{key}"),
    })
}

/// Parses a states file for arms of `dof` = (master, slave) joints. Every
/// problem is reported with the file, line and column, and the field.
pub(crate) fn parse_states(text: &str, file: &str, dof: [usize; 2]) -> Result<Vec<ControlStateIn>, Error> {
    let fail = |problems| Error::States {
        file: file.to_string(),
        problems,
    };
    let states: Vec<ControlStateIn> = serde_json::from_str(text).map_err(|e| {
        fail(vec![StateProblem {
            position: Some((e.line(), e.column())),
            field: String::new(),
            message: format!("{}; {EXPECTED}", super::json_message(&e)),
        }])
    })?;
    let mut problems = Vec::new();
    for (k, s) in states.iter().enumerate() {
        for (role, arm, n) in [("master", &s.master, dof[0]), ("slave", &s.slave, dof[1])] {
            for (name, v) in [("q", &arm.q), ("qd", &arm.qd), ("qdd", &arm.qdd)] {
                if v.len() != n {
                    let path = [Step::Index(k), Step::Key(role), Step::Key(name)];
                    let plural = if v.len() == 1 { "" } else { "s" };
                    let joints = if n == 1 { "joint" } else { "joints" };
                    problems.push(StateProblem {
                        position: locate(text, &path),
                        field: field(&path),
                        message: format!("{} number{plural} given; the {role} has {n} {joints}", v.len()),
                    });
                }
            }
        }
    }
    if problems.is_empty() {
        Ok(states)
    } else {
        Err(fail(problems))
    }
}

fn signals(arm: &ArmIn) -> Signals<f64> {
    Signals {
        q: arm.q.clone(),
        qd: arm.qd.clone(),
        qdd: arm.qdd.clone(),
        wrench: arm.wrench.unwrap_or([0.0; 6]),
    }
}

/// Runs the generic law on every state (lengths checked by [`parse_states`]).
pub(crate) fn evaluate(
    pair: &Pair,
    states: &[ControlStateIn],
    text: &str,
    file: &str,
) -> Result<Vec<ControlStateOut>, Error> {
    let mut out = Vec::with_capacity(states.len());
    for (k, s) in states.iter().enumerate() {
        let Some(tau) = control(pair, &signals(&s.master), &signals(&s.slave)) else {
            let path = [Step::Index(k)];
            return Err(Error::States {
                file: file.to_string(),
                problems: vec![StateProblem {
                    position: locate(text, &path),
                    field: field(&path),
                    message: "the law cannot be evaluated on this state (its lengths do not fit the arms)".into(),
                }],
            });
        };
        out.push(ControlStateOut {
            tau_master: tau.master,
            tau_slave: tau.slave,
        });
    }
    Ok(out)
}
