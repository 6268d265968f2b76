//! The scenario file's schema, walked over the located YAML tree of
//! [`crate::model::yaml`] with the pair files' walk
//! ([`crate::pair::read::Walk`]), so that every problem is reported at its
//! place: unknown and missing fields, wrong types and lengths, values out of
//! range, and pair or robot files that cannot be read or are invalid (at the
//! line naming them, then with their own diagnostics).

use std::path::Path;

use super::{
    Environment, Input, MAX_STEPS, MAX_SUBSTEPS, Measurement, ModelError, Operator, STARTS_TOGETHER, ScenarioSpec,
    Start,
};
use crate::control::Task;
use crate::control::bilateral::{Correspondence, Law};
use crate::control::rac::orientation_error;
use crate::error::{PairError, ScenarioError, Severity};
use crate::model::yaml::{self, AngleUnit, Cx, Map, Node, Value};
use crate::model::{JointKind, Robot};
use crate::pair::PairSpec;
use crate::pair::read::{self as pair_read, Per, Walk, numbers};
use crate::recursions::kinematics::forward_kinematics;
use crate::recursions::{Mat3, Model};

const TOP_FIELDS: &[&str] = &[
    "pair",
    "description",
    "angle_unit",
    "operator",
    "input",
    "environment",
    "duration",
    "sampling",
    "substeps",
    "measurement",
    "model_error",
    "start",
];
const OPERATOR_FIELDS: &[&str] = &[
    "mass",
    "damping",
    "stiffness",
    "robot",
    "joint_damping",
    "joint_stiffness",
    "elbow",
];
const IMPEDANCE_OPERATOR_FIELDS: &[&str] = &["mass", "damping", "stiffness"];
const ARM_OPERATOR_FIELDS: &[&str] = &["robot", "joint_damping", "joint_stiffness", "elbow"];
const INPUT_FIELDS: &[&str] = &["kind", "amplitude", "frequency", "value"];
const ENVIRONMENT_FIELDS: &[&str] = &["kind", "mass", "damping", "stiffness", "position"];
const MEASUREMENT_FIELDS: &[&str] = &["kind", "cutoff_hz"];
const MODEL_ERROR_FIELDS: &[&str] = &["master", "slave"];
const START_FIELDS: &[&str] = &["master", "slave"];

/// The input kinds and the fields each takes (besides `kind`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum InputKind {
    RaisedCosine,
    Step,
}

const INPUT_KINDS: [(&str, InputKind); 2] = [("raised_cosine", InputKind::RaisedCosine), ("step", InputKind::Step)];

/// The environment kinds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum EnvironmentKind {
    Impedance,
    Wall,
}

const ENVIRONMENT_KINDS: [(&str, EnvironmentKind); 2] = [
    ("impedance", EnvironmentKind::Impedance),
    ("wall", EnvironmentKind::Wall),
];

/// The measurement models as written (`filtered` then needs its cut-off).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum MeasurementKind {
    Simultaneous,
    LeftLimit,
    Filtered,
}

const MEASUREMENT_KINDS: [(&str, MeasurementKind); 3] = [
    ("simultaneous", MeasurementKind::Simultaneous),
    ("left_limit", MeasurementKind::LeftLimit),
    ("filtered", MeasurementKind::Filtered),
];

/// Parses and checks a scenario file.
pub(super) fn load(source: &str, path: &Path) -> Result<ScenarioSpec, ScenarioError> {
    let file = path.display().to_string();
    let mut w = Walk {
        cx: Cx::new(source, &file),
        attached: Vec::new(),
        dir: path.parent().map(Path::to_path_buf).unwrap_or_default(),
        files: vec![path.to_path_buf()],
    };
    let root = yaml::parse(
        &mut w.cx,
        source,
        "the file is empty; expected a scenario (a mapping with pair, operator, input, duration, sampling, ...)",
    );
    let spec = root.and_then(|root| scenario(&mut w, &root, path));
    let files = std::mem::take(&mut w.files);
    let diagnostics = w.finish();
    match spec {
        Some(spec) if !diagnostics.iter().any(|d| d.severity == Severity::Error) => Ok(ScenarioSpec {
            files,
            warnings: diagnostics,
            ..spec
        }),
        _ => Err(ScenarioError::Invalid { file, diagnostics }),
    }
}

fn scenario(w: &mut Walk, root: &Node, path: &Path) -> Option<ScenarioSpec> {
    let top = w.cx.map(root, "", TOP_FIELDS)?;
    let pair = pair_file(w, &top);
    let description = match top.get("description") {
        Some(n) => w.cx.string(n, "description", "free text").map(str::to_string),
        None => Some(String::new()),
    };
    let unit = match top.get("angle_unit") {
        Some(n) => {
            w.cx.keyword(n, "angle_unit", &[("deg", AngleUnit::Deg), ("rad", AngleUnit::Rad)])
        }
        None => Some(AngleUnit::Deg),
    };
    let task = pair.as_ref().and_then(|p| task(w, &top, p));
    let per = task.as_ref().map_or(Per::Unknown, Per::Task);
    let operator = operator(w, &top, per, task.as_ref());
    let input = input(w, &top, per);
    let environment = environment(w, &top, per);
    let (duration, sampling) = timing(w, &top);
    let substeps = substeps(w, &top);
    let measurement = measurement(w, &top);
    let model_error = model_error(w, &top);
    let start = start(w, &top, pair.as_ref(), unit);
    if let (Some(pair), Some(start), Some(node)) = (&pair, &start, top.get("start")) {
        apart_at_start(w, node, pair, start);
    }
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    Some(ScenarioSpec {
        name,
        description: description?,
        path: path.to_path_buf(),
        pair: pair?,
        operator: operator?,
        input: input?,
        environment: environment?,
        duration: duration?,
        sampling: sampling?,
        substeps: substeps?,
        measurement: measurement?,
        model_error: model_error?,
        start: start?,
        files: Vec::new(),
        warnings: Vec::new(),
    })
}

/// Loads the pair file `pair` names, relative to the scenario file; reports
/// a file that cannot be read or is invalid at the field's value, followed
/// by the pair file's own diagnostics, and places its warnings there.
fn pair_file(w: &mut Walk, top: &Map) -> Option<PairSpec> {
    let expected = "the master-slave pair file: a path relative to this file";
    let node = top.required(&mut w.cx, "pair", expected)?;
    let written = w.cx.string(node, "pair", expected)?.to_string();
    let path = w.dir.join(&written);
    let shown = path.display().to_string();
    match PairSpec::from_yaml_file(&path) {
        Ok(pair) => {
            for file in &pair.files {
                if !w.files.contains(file) {
                    w.files.push(file.clone());
                }
            }
            w.attached.push((None, node.loc, pair.warnings.clone()));
            Some(pair)
        }
        Err(PairError::Io { error, .. }) => {
            w.error(
                node.loc,
                "pair",
                format!("cannot read the pair file \"{written}\" ({shown}): {error}; expected {expected}"),
            );
            None
        }
        Err(PairError::Invalid { diagnostics, .. }) => {
            if !w.files.contains(&path) {
                w.files.push(path);
            }
            let n = diagnostics.iter().filter(|d| d.severity == Severity::Error).count();
            w.error(
                node.loc,
                "pair",
                format!(
                    "the pair file \"{written}\" is invalid ({n} error{} below); expected the master-slave pair \
                     file, a valid pair",
                    if n == 1 { "" } else { "s" }
                ),
            );
            let index = w.cx.diags.len() - 1;
            w.attached.push((Some(index), node.loc, diagnostics));
            None
        }
    }
}

/// The task components the scenario's lists follow: the pair's task; for a
/// 1-DOF law it must have one component (x = q).
fn task(w: &mut Walk, top: &Map, pair: &PairSpec) -> Option<Task> {
    if matches!(pair.law, Law::OneDof(..)) && pair.task.len() != 1 {
        let names: Vec<&str> = pair.task.components().iter().map(|c| c.name()).collect();
        let loc = top.get("pair").map_or(top.loc, |n| n.loc);
        w.error(
            loc,
            "pair",
            format!(
                "the 1-DOF law `{}` of this pair moves one task component (x = q), but the pair's task is [{}] (the \
                 master's robot file gives {}); expected a master whose robot file writes a task of one component, \
                 e.g. `task: [x]`",
                pair.law_name,
                names.join(", "),
                if pair.master.task.is_some() {
                    "that task"
                } else {
                    "no task, so all six"
                }
            ),
        );
        return None;
    }
    Some(pair.task.clone())
}

/// Entry `k` of `node` as written (the list's item, or the node itself for
/// a single number): where a range check reports it.
fn item(node: &Node, k: usize) -> &Node {
    match &node.value {
        Value::Seq(items) => items.get(k).unwrap_or(node),
        _ => node,
    }
}

/// The field path of entry `k` of `field` as written.
fn item_field(node: &Node, field: &str, k: usize) -> String {
    match node.value {
        Value::Seq(_) => format!("{field}[{k}]"),
        _ => field.to_string(),
    }
}

/// The entry `key` of `map` as [`numbers`] (`what` says what it is for the
/// message of a missing one), each >= 0; `default` (zeros of the right
/// length) where it is not written, or an error if `default` is `None`.
fn non_negative(cx: &mut Cx, map: &Map, key: &str, per: Per, what: &str, default: Option<usize>) -> Option<Vec<f64>> {
    let node = match (map.get(key), default) {
        (Some(node), _) => node,
        (None, Some(n)) => return Some(vec![0.0; n]),
        (None, None) => {
            map.required(cx, key, &format!("{what}, >= 0: {}", per.expected()));
            return None;
        }
    };
    let field = map.field(key);
    let values = numbers(cx, node, &field, per)?;
    let mut ok = true;
    for (k, &x) in values.iter().enumerate() {
        if x < 0.0 {
            cx.error(
                item(node, k).loc,
                &item_field(node, &field, k),
                format!("{x} is negative; expected {what} >= 0"),
            );
            ok = false;
        }
    }
    ok.then_some(values)
}

/// The entry `key` of `map`: one number > 0 (`default` where not written,
/// or an error if `None`).
fn positive(cx: &mut Cx, map: &Map, key: &str, what: &str, default: Option<f64>) -> Option<f64> {
    let node = match (map.get(key), default) {
        (Some(node), _) => node,
        (None, Some(x)) => return Some(x),
        (None, None) => {
            map.required(cx, key, &format!("{what}: a number > 0"));
            return None;
        }
    };
    let field = map.field(key);
    let x = cx.number(node, &field)?;
    if x > 0.0 {
        Some(x)
    } else {
        cx.error(
            node.loc,
            &field,
            format!("{x} is not positive; expected {what}: a number > 0"),
        );
        None
    }
}

/// Reports each field of `map` in `unused` that the form `form` does not
/// take; `its` lists the fields it does take. Whether none was found.
fn only_fields(cx: &mut Cx, map: &Map, unused: &[&str], form: &str, its: &[&str]) -> bool {
    let mut ok = true;
    for field in unused {
        if let Some(loc) = map.key_loc(field) {
            cx.error(
                loc,
                &map.field(field),
                format!("{form} takes no `{field}`; its fields are {}", its.join(", ")),
            );
            ok = false;
        }
    }
    ok
}

/// `operator`: an impedance `{ mass, damping, stiffness }` per task
/// component, or an arm `{ robot, joint_damping, joint_stiffness, elbow }`.
fn operator(w: &mut Walk, top: &Map, per: Per, task: Option<&Task>) -> Option<Operator> {
    let what = "who holds the master's tip: an impedance { mass, damping, stiffness } (one entry per task component \
                each) or an arm { robot, joint_damping, joint_stiffness, elbow }";
    let node = top.required(&mut w.cx, "operator", what)?;
    let map = w.cx.map(node, "operator", OPERATOR_FIELDS)?;
    if map.get("robot").is_none() {
        let fits = only_fields(
            &mut w.cx,
            &map,
            &["joint_damping", "joint_stiffness", "elbow"],
            "an impedance operator (one without `robot`)",
            IMPEDANCE_OPERATOR_FIELDS,
        );
        let cx = &mut w.cx;
        let mass = non_negative(
            cx,
            &map,
            "mass",
            per,
            "the operator's mass m_op (kg; kg m^2 on a rotation)",
            None,
        );
        let damping = non_negative(
            cx,
            &map,
            "damping",
            per,
            "the operator's damping b_op (N s/m; N m s/rad on a rotation)",
            None,
        );
        let stiffness = non_negative(
            cx,
            &map,
            "stiffness",
            per,
            "the operator's stiffness c_op (N/m; N m/rad on a rotation)",
            None,
        );
        fits.then_some(())?;
        return Some(Operator::Impedance {
            mass: mass?,
            damping: damping?,
            stiffness: stiffness?,
        });
    }
    let fits = only_fields(
        &mut w.cx,
        &map,
        IMPEDANCE_OPERATOR_FIELDS,
        "an arm operator (one with `robot`)",
        ARM_OPERATOR_FIELDS,
    );
    let arm = pair_read::arm(w, &map, "robot", "the operator's robot file");
    // Its joints against the task: the arm is eliminated through its inverse
    // kinematics, so it has as many joints as the task has components.
    let arm = match (arm, task) {
        (Some(arm), Some(task)) if arm.robot.dof() != task.len() => {
            let names: Vec<&str> = task.components().iter().map(|c| c.name()).collect();
            w.error(
                arm.loc,
                "operator.robot",
                format!(
                    "the operator's arm (\"{}\") has {} joint{}, but the pair's task, [{}], has {} component{}; \
                     expected an arm of {} joints (its tip follows the master's on the task components and its \
                     joints come from its inverse kinematics, which needs a square task Jacobian)",
                    arm.written,
                    arm.robot.dof(),
                    if arm.robot.dof() == 1 { "" } else { "s" },
                    names.join(", "),
                    task.len(),
                    if task.len() == 1 { "" } else { "s" },
                    task.len()
                ),
            );
            None
        }
        (arm, _) => arm,
    };
    let cx = &mut w.cx;
    let joints = arm.as_ref().map_or(Per::Unknown, |a| Per::Joint(&a.robot));
    let n = arm.as_ref().map_or(0, |a| a.robot.dof());
    let joint_damping = non_negative(
        cx,
        &map,
        "joint_damping",
        joints,
        "the operator's joint damper B_op (N m s/rad; N s/m on a prismatic joint)",
        Some(n),
    );
    let joint_stiffness = non_negative(
        cx,
        &map,
        "joint_stiffness",
        joints,
        "the operator's joint spring C_op (N m/rad; N/m on a prismatic joint)",
        Some(n),
    );
    let elbow = match map.get("elbow") {
        None => Some(1.0),
        Some(n) => {
            let x = cx.number(n, "operator.elbow")?;
            if x == 1.0 || x == -1.0 {
                Some(x)
            } else {
                cx.error(
                    n.loc,
                    "operator.elbow",
                    format!(
                        "{x} is not an elbow sign; expected 1 or -1 (the sign of sin q_2 of the initial posture, the \
                         branch of the inverse kinematics)"
                    ),
                );
                None
            }
        }
    };
    fits.then_some(())?;
    let arm = arm?;
    let path = w.dir.join(&arm.written);
    Some(Operator::Arm {
        robot: arm.robot,
        path,
        joint_damping: joint_damping?,
        joint_stiffness: joint_stiffness?,
        elbow: elbow?,
    })
}

/// `input`: `{ kind: raised_cosine, amplitude, frequency }` or
/// `{ kind: step, value }`.
fn input(w: &mut Walk, top: &Map, per: Per) -> Option<Input> {
    let what = "the operator's input: { kind: raised_cosine, amplitude, frequency } or { kind: step, value }";
    let node = top.required(&mut w.cx, "input", what)?;
    let cx = &mut w.cx;
    let map = cx.map(node, "input", INPUT_FIELDS)?;
    let kind = map
        .required(cx, "kind", "raised_cosine or step")
        .and_then(|n| cx.keyword(n, "input.kind", &INPUT_KINDS))?;
    match kind {
        InputKind::RaisedCosine => {
            let fits = only_fields(
                cx,
                &map,
                &["value"],
                "input kind `raised_cosine`",
                &["kind", "amplitude", "frequency"],
            );
            let amplitude = match map.required(
                cx,
                "amplitude",
                &format!(
                    "A of tau_op = A (1 - cos(2 pi f t)) (N; N m on a rotation): {}",
                    per.expected()
                ),
            ) {
                Some(n) => numbers(cx, n, "input.amplitude", per),
                None => None,
            };
            let frequency = positive(cx, &map, "frequency", "f of tau_op = A (1 - cos(2 pi f t)) (Hz)", None);
            fits.then_some(())?;
            Some(Input::RaisedCosine {
                amplitude: amplitude?,
                frequency: frequency?,
            })
        }
        InputKind::Step => {
            let fits = only_fields(
                cx,
                &map,
                &["amplitude", "frequency"],
                "input kind `step`",
                &["kind", "value"],
            );
            let value = match map.required(
                cx,
                "value",
                &format!("the hand force from t = 0 (N; N m on a rotation): {}", per.expected()),
            ) {
                Some(n) => numbers(cx, n, "input.value", per),
                None => None,
            };
            fits.then_some(())?;
            Some(Input::Step { value: value? })
        }
    }
}

/// `environment` (optional, `Free` if absent): an impedance `{ mass,
/// damping, stiffness }` (each optional, zeros) or `{ kind: wall, position,
/// stiffness, damping }` (damping optional, zeros).
fn environment(w: &mut Walk, top: &Map, per: Per) -> Option<Environment> {
    let Some(node) = top.get("environment") else {
        return Some(Environment::Free);
    };
    let cx = &mut w.cx;
    let map = cx.map(node, "environment", ENVIRONMENT_FIELDS)?;
    let kind = match map.get("kind") {
        None => Some(EnvironmentKind::Impedance),
        Some(n) => cx.keyword(n, "environment.kind", &ENVIRONMENT_KINDS),
    }?;
    // Zeros where not written: as many as the task has components.
    let n = per.len().unwrap_or(0);
    match kind {
        EnvironmentKind::Impedance => {
            let fits = only_fields(
                cx,
                &map,
                &["position"],
                "an impedance environment",
                &["kind", "mass", "damping", "stiffness"],
            );
            let mass = non_negative(
                cx,
                &map,
                "mass",
                per,
                "the object's mass m_w (kg; kg m^2 on a rotation)",
                Some(n),
            );
            let damping = non_negative(
                cx,
                &map,
                "damping",
                per,
                "the object's damping b_w (N s/m; N m s/rad on a rotation)",
                Some(n),
            );
            let stiffness = non_negative(
                cx,
                &map,
                "stiffness",
                per,
                "the object's stiffness c_w (N/m; N m/rad on a rotation)",
                Some(n),
            );
            fits.then_some(())?;
            Some(Environment::Impedance {
                mass: mass?,
                damping: damping?,
                stiffness: stiffness?,
            })
        }
        EnvironmentKind::Wall => {
            let fits = only_fields(
                cx,
                &map,
                &["mass"],
                "environment kind `wall`",
                &["kind", "position", "stiffness", "damping"],
            );
            let position = match map.required(
                cx,
                "position",
                &format!(
                    "where the wall is, relative to the slave tip's initial position (m; rad on a rotation), its \
                     sign the side: {}",
                    per.expected()
                ),
            ) {
                Some(n) => numbers(cx, n, "environment.position", per),
                None => None,
            };
            let stiffness = non_negative(
                cx,
                &map,
                "stiffness",
                per,
                "the wall's stiffness k (N/m; N m/rad on a rotation)",
                None,
            );
            let damping = non_negative(
                cx,
                &map,
                "damping",
                per,
                "the wall's damping b (N s/m; N m s/rad on a rotation)",
                Some(n),
            );
            let (position, stiffness, damping) = (position?, stiffness?, damping?);
            // A wall that acts needs a side: the sign of its position.
            let mut sided = true;
            if let Some(node) = map.get("position") {
                for (k, &p) in position.iter().enumerate() {
                    let acts = stiffness.get(k).is_some_and(|&s| s > 0.0) || damping.get(k).is_some_and(|&b| b > 0.0);
                    if acts && p == 0.0 {
                        cx.error(
                            item(node, k).loc,
                            &item_field(node, "environment.position", k),
                            "a wall at 0 has no side; expected a position != 0 where the wall has a stiffness or \
                             damping (its sign says which side of the slave tip's initial position the wall is on), \
                             or stiffness and damping 0 for a free component",
                        );
                        sided = false;
                    }
                }
            }
            (fits && sided).then_some(Environment::Wall {
                position,
                stiffness,
                damping,
            })
        }
    }
}

/// `duration` and `sampling`, each > 0, `sampling <= duration`, and at most
/// [`MAX_STEPS`] control samples.
fn timing(w: &mut Walk, top: &Map) -> (Option<f64>, Option<f64>) {
    let cx = &mut w.cx;
    let duration = positive(cx, top, "duration", "the simulated time (s)", None);
    let sampling = positive(
        cx,
        top,
        "sampling",
        "the control period Ts (s), at most the duration",
        None,
    );
    let (Some(d), Some(ts), Some(node)) = (duration, sampling, top.get("sampling")) else {
        return (duration, sampling);
    };
    if ts > d {
        cx.error(
            node.loc,
            "sampling",
            format!("a control period of {ts} s is longer than the duration, {d} s; expected 0 < sampling <= duration"),
        );
        return (duration, None);
    }
    let steps = (d / ts).round();
    if steps > MAX_STEPS as f64 {
        cx.error(
            node.loc,
            "sampling",
            format!(
                "duration / sampling = {d} / {ts} gives {steps:e} control samples, more than the {MAX_STEPS} a \
                 simulation runs; expected a sampling of at least duration / {MAX_STEPS} = {:e} s",
                d / MAX_STEPS as f64
            ),
        );
        return (duration, None);
    }
    (duration, sampling)
}

/// `substeps`: an integer from 1 to [`MAX_SUBSTEPS`], 1 by default.
fn substeps(w: &mut Walk, top: &Map) -> Option<usize> {
    let Some(node) = top.get("substeps") else {
        return Some(1);
    };
    let x = w.cx.number(node, "substeps")?;
    if x.fract() == 0.0 && (1.0..=MAX_SUBSTEPS as f64).contains(&x) {
        Some(x as usize)
    } else {
        w.error(
            node.loc,
            "substeps",
            format!(
                "{x} RK4 steps per control period; expected an integer from 1 to {MAX_SUBSTEPS} (the RK4 step is \
                 sampling / substeps)"
            ),
        );
        None
    }
}

/// `measurement`: `simultaneous`, `left_limit` (the default) or `{ kind:
/// filtered, cutoff_hz }` (any kind may be written as a mapping).
fn measurement(w: &mut Walk, top: &Map) -> Option<Measurement> {
    let Some(node) = top.get("measurement") else {
        return Some(Measurement::LeftLimit);
    };
    let cx = &mut w.cx;
    let filtered_form = "{ kind: filtered, cutoff_hz: F } (F > 0, Hz)";
    if let Value::Map(_) = node.value {
        let map = cx.map(node, "measurement", MEASUREMENT_FIELDS)?;
        let kind = map
            .required(cx, "kind", "simultaneous, left_limit or filtered")
            .and_then(|n| cx.keyword(n, "measurement.kind", &MEASUREMENT_KINDS))?;
        return match kind {
            MeasurementKind::Filtered => {
                let cutoff = positive(
                    cx,
                    &map,
                    "cutoff_hz",
                    "the cut-off f_c of the first-order low-pass (Hz)",
                    None,
                );
                Some(Measurement::Filtered { cutoff_hz: cutoff? })
            }
            MeasurementKind::Simultaneous | MeasurementKind::LeftLimit => {
                let name = MEASUREMENT_KINDS.iter().find(|k| k.1 == kind).map_or("", |k| k.0);
                let fits = only_fields(cx, &map, &["cutoff_hz"], &format!("measurement `{name}`"), &["kind"]);
                fits.then_some(if kind == MeasurementKind::Simultaneous {
                    Measurement::Simultaneous
                } else {
                    Measurement::LeftLimit
                })
            }
        };
    }
    let what = format!("simultaneous, left_limit or {filtered_form}");
    let s = cx.string(node, "measurement", &what)?;
    match MEASUREMENT_KINDS.iter().find(|k| k.0 == s).map(|k| k.1) {
        Some(MeasurementKind::Simultaneous) => Some(Measurement::Simultaneous),
        Some(MeasurementKind::LeftLimit) => Some(Measurement::LeftLimit),
        Some(MeasurementKind::Filtered) => {
            cx.error(
                node.loc,
                "measurement",
                format!("measurement `filtered` needs its cut-off; expected {filtered_form}"),
            );
            None
        }
        None => {
            cx.error(
                node.loc,
                "measurement",
                format!("unknown value \"{s}\"; expected {what}"),
            );
            None
        }
    }
}

/// `model_error: { master, slave }`, each > 0 (default 1).
fn model_error(w: &mut Walk, top: &Map) -> Option<ModelError> {
    let Some(node) = top.get("model_error") else {
        return Some(ModelError::NONE);
    };
    let cx = &mut w.cx;
    let map = cx.map(node, "model_error", MODEL_ERROR_FIELDS)?;
    let master = positive(
        cx,
        &map,
        "master",
        "the factor on the master model's masses and inertias",
        Some(1.0),
    );
    let slave = positive(
        cx,
        &map,
        "slave",
        "the factor on the slave model's masses and inertias",
        Some(1.0),
    );
    Some(ModelError {
        master: master?,
        slave: slave?,
    })
}

/// `start: { master, slave }`: one value per joint of each arm (revolute in
/// `angle_unit`, prismatic in m), zeros by default; a value outside the
/// joint's limits is a warning.
fn start(w: &mut Walk, top: &Map, pair: Option<&PairSpec>, unit: Option<AngleUnit>) -> Option<Start> {
    let zeros = |r: &Robot| vec![0.0; r.dof()];
    let Some(node) = top.get("start") else {
        return pair.map(|p| Start {
            master: zeros(&p.master),
            slave: zeros(&p.slave),
        });
    };
    let cx = &mut w.cx;
    let map = cx.map(node, "start", START_FIELDS)?;
    let mut arm = |key: &str, robot: Option<&Robot>| -> Option<Vec<f64>> {
        let Some(node) = map.get(key) else {
            return robot.map(zeros);
        };
        let field = map.field(key);
        let per = robot.map_or(Per::Unknown, Per::Joint);
        let written = numbers(cx, node, &field, per)?;
        let (robot, unit) = (robot?, unit?);
        let mut values = Vec::with_capacity(written.len());
        for (k, (&x, joint)) in written.iter().zip(&robot.joints).enumerate() {
            let value = match joint.kind {
                JointKind::Revolute => unit.to_rad(x),
                JointKind::Prismatic => x,
            };
            if let Some([lo, hi]) = joint.limits
                && !(lo..=hi).contains(&value)
            {
                let (lo, hi, units) = match (joint.kind, unit) {
                    (JointKind::Prismatic, _) => (lo, hi, "m"),
                    (JointKind::Revolute, AngleUnit::Deg) => (lo.to_degrees(), hi.to_degrees(), "deg"),
                    (JointKind::Revolute, AngleUnit::Rad) => (lo, hi, "rad"),
                };
                cx.warn(
                    item(node, k).loc,
                    &item_field(node, &field, k),
                    format!(
                        "{x} is outside the limits [{}, {}] ({units}) of joint `{}` of the {key}; the simulation \
                         does not enforce limits, but the arm cannot start there",
                        round6(lo),
                        round6(hi),
                        joint.name
                    ),
                );
            }
            values.push(value);
        }
        Some(values)
    };
    let master = arm("master", pair.map(|p| &p.master));
    let slave = arm("slave", pair.map(|p| &p.slave));
    Some(Start {
        master: master?,
        slave: slave?,
    })
}

/// `x` rounded to 6 decimals (limits converted from radians, for messages).
fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

/// Warns (at `start`) where the arms do not start together: the law's error
/// is not 0 at the start (CONTROL.md 6.1 starts with the tips coincident).
fn apart_at_start(w: &mut Walk, node: &Node, pair: &PairSpec, start: &Start) {
    let generic = pair.generic();
    let why = match &pair.law {
        Law::OneDof(_, scale) => {
            let (xm, xs) = (start.master[0], start.slave[0]);
            let e = xm - scale.position * xs;
            (e.abs() > STARTS_TOGETHER).then(|| {
                format!(
                    "the 1-DOF law's error x_m - zeta_p x_s is {e:e} at the start (x_m = {xm}, x_s = {xs}, zeta_p = \
                     {})",
                    scale.position
                )
            })
        }
        Law::Isomorphic(_) => {
            let e = start
                .master
                .iter()
                .zip(&start.slave)
                .map(|(m, s)| (m - s).abs())
                .fold(0.0, f64::max);
            (e > STARTS_TOGETHER).then(|| {
                format!("the joint-space law's error q_m - q_s is {e:e} (largest entry, rad or m) at the start")
            })
        }
        Law::Task(law) => {
            let e = task_error(&generic.master, &generic.slave, &law.correspondence, &pair.task, start);
            (e > STARTS_TOGETHER).then(|| {
                format!(
                    "the master's tool and the slave's, mapped into the master's space (the pair's tools correspond \
                     at q = 0), are {e:e} apart (largest task component of the position and orientation error (7.10), \
                     m or rad) at the start"
                )
            })
        }
    };
    if let Some(why) = why {
        w.cx.warn(
            node.loc,
            "start",
            format!(
                "{why}: the simulation starts with that error instead of at rest with the tips together; expected a \
                 start where the error is 0 (within {STARTS_TOGETHER:e})"
            ),
        );
    }
}

/// The largest task component of the task-space error between the master's
/// tool and the slave's mapped into the master's space, at `start`.
fn task_error(master: &Model<f64>, slave: &Model<f64>, map: &Correspondence, task: &Task, start: &Start) -> f64 {
    let m = forward_kinematics(master, &start.master);
    let s = forward_kinematics(slave, &start.slave);
    let ps = s.position.to_array();
    let pm = m.position.to_array();
    let mapped: [f64; 3] = std::array::from_fn(|k| map.scale.position * ps[k] + map.offset[k]);
    let rotation = s.rotation.mul_mat(&Mat3::constant_rows(map.turn));
    let eo = orientation_error(&rotation, &m.rotation).to_array();
    let e: [f64; 6] = std::array::from_fn(|k| if k < 3 { mapped[k] - pm[k] } else { eo[k - 3] });
    task.rows().iter().map(|&r| e[r].abs()).fold(0.0, |a, b| {
        // NaN counts as apart.
        if b.is_nan() { f64::INFINITY } else { a.max(b) }
    })
}
