//! The pair file's schema, walked over the located YAML tree of
//! [`crate::model::yaml`] as robot files are, so that every problem is
//! reported at its place: unknown and missing fields, wrong types and
//! lengths, robot files that cannot be read or are invalid (at the line
//! naming them, then with their own diagnostics), and laws that do not fit
//! the arms.

use std::path::{Path, PathBuf};

use super::{PairSpec, fit, numeric};
use crate::control::Task;
use crate::control::bilateral::{
    Correspondence, GENERAL_GAIN_NAMES, GeneralGains, Impedance, IsomorphicLaw, JointGains, Law, OneDofLaw, Scale,
    SpecialCase, TaskGains, TaskLaw, VirtualArm,
};
use crate::control::solve::Damping;
use crate::error::{Diagnostic, LoadError, PairError, Severity};
use crate::model::yaml::{self, AngleUnit, Cx, Loc, Map, Node, Value};
use crate::model::{Angle, JointKind, Robot};
use crate::recursions::kinematics::forward_kinematics;
use crate::recursions::mass_matrix::mass_matrix;
use crate::recursions::{Axis, Mat3, Model, Pose, Rotation, Vec3};

const TOP_FIELDS: &[&str] = &[
    "name",
    "description",
    "angle_unit",
    "master",
    "slave",
    "task",
    "law",
    "gains",
    "impedance",
    "virtual_arm",
    "scale",
    "damping",
];
const SCALE_FIELDS: &[&str] = &["position", "force"];
const DAMPING_FIELDS: &[&str] = &["w0", "k0"];
const REST_FIELDS: &[&str] = &["position", "rpy"];

/// The laws a pair file can name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    General,
    PositionServo,
    ForceReflection,
    ForceReflectingServo,
    IdealIii,
    Intervenient,
    Kappa,
    IsomorphicIdealIii,
    IsomorphicVirtual,
}

const KINDS: [(&str, Kind); 9] = [
    ("general_1dof", Kind::General),
    ("symmetric_position_servo", Kind::PositionServo),
    ("force_reflection", Kind::ForceReflection),
    ("force_reflecting_servo", Kind::ForceReflectingServo),
    ("ideal_iii", Kind::IdealIii),
    ("intervenient", Kind::Intervenient),
    ("kappa", Kind::Kappa),
    ("isomorphic_ideal_iii", Kind::IsomorphicIdealIii),
    ("isomorphic_virtual", Kind::IsomorphicVirtual),
];

impl Kind {
    fn name(self) -> &'static str {
        KINDS.iter().find(|k| k.1 == self).map_or("", |k| k.0)
    }

    fn one_dof(self) -> bool {
        matches!(
            self,
            Kind::General | Kind::PositionServo | Kind::ForceReflection | Kind::ForceReflectingServo | Kind::Kappa
        )
    }

    fn task_space(self) -> bool {
        matches!(self, Kind::IdealIii | Kind::Intervenient)
    }

    fn isomorphic(self) -> bool {
        matches!(self, Kind::IsomorphicIdealIii | Kind::IsomorphicVirtual)
    }

    fn gain_fields(self) -> &'static [&'static str] {
        match self {
            Kind::General => &GENERAL_GAIN_NAMES,
            Kind::PositionServo | Kind::ForceReflection => &["kp", "kv", "damping"],
            Kind::ForceReflectingServo => &["kp", "kv", "damping", "kf"],
            Kind::Kappa => &["kappa", "mass", "kv", "kp"],
            Kind::IdealIii => &["k1", "k2", "k_mf", "k_sf"],
            Kind::Intervenient => &["k1", "k2", "k_mf", "k_sf", "special_case"],
            Kind::IsomorphicIdealIii => &["g1", "g2", "g_mf", "g_sf"],
            Kind::IsomorphicVirtual => &["g1", "g2", "g_mf", "g_sf", "special_case"],
        }
    }

    fn impedance_fields(self) -> Option<&'static [&'static str]> {
        match self {
            Kind::Intervenient => Some(&["m", "b", "c", "lambda", "rest"]),
            Kind::IsomorphicVirtual => Some(&["b", "c", "lambda", "rest"]),
            _ => None,
        }
    }
}

/// What a gain means, for the message of a missing one.
fn meaning(key: &str) -> &'static str {
    match key {
        "k1" => "K1, the error damping (1/s)",
        "k2" => "K2, the error stiffness (1/s^2)",
        "k_mf" => "K_mf, the master's force gain (-)",
        "k_sf" => "K_sf, the slave's force gain (-)",
        "g1" => "Gamma_1, the error damping (1/s)",
        "g2" => "Gamma_2, the error stiffness (1/s^2)",
        "g_mf" => "Gamma_mf, the master's force gain (-)",
        "g_sf" => "Gamma_sf, the slave's force gain (-)",
        "kp" => "the position gain k_p (N/m)",
        "kv" => "the velocity gain k_v (N s/m)",
        "kf" => "the force gain K_f (-)",
        "kappa" => "the dynamics-compensation coefficient kappa (-)",
        "mass" => "the equivalent mass Mbar (kg)",
        "m" => "M^, the intervenient mass (kg; kg m^2 for rotations)",
        "b" => "the viscosity (N s/m; N m s/rad for rotations and joints)",
        "c" => "the stiffness (N/m; N m/rad for rotations and joints)",
        "lambda" => "the force-to-error coefficient lambda (1/kg; 1/(kg m^2) for rotations)",
        _ => "a number",
    }
}

/// How many entries a gain has and what they are.
#[derive(Clone, Copy)]
pub(crate) enum Per<'a> {
    /// One number.
    One,
    /// One per task component.
    Task(&'a Task),
    /// One per joint of the arm.
    Joint(&'a Robot),
    /// Not known (an arm did not load): any count is taken.
    Unknown,
}

impl Per<'_> {
    /// The number of entries, if known.
    pub(crate) fn len(self) -> Option<usize> {
        match self {
            Per::One => Some(1),
            Per::Task(t) => Some(t.len()),
            Per::Joint(r) => Some(r.dof()),
            Per::Unknown => None,
        }
    }

    /// "a list of 2 numbers (one per task component: x, y)".
    pub(crate) fn expected(self) -> String {
        let names: Vec<&str> = match self {
            Per::One | Per::Unknown => Vec::new(),
            Per::Task(t) => t.components().iter().map(|c| c.name()).collect(),
            Per::Joint(r) => r.joints.iter().map(|j| j.name.as_str()).collect(),
        };
        match (self, self.len()) {
            (_, None) => "a number or a list of numbers".into(),
            (_, Some(1)) => "a number".into(),
            (Per::Task(_), Some(n)) => format!("a list of {n} numbers (one per task component: {})", names.join(", ")),
            (_, Some(n)) => format!("a list of {n} numbers (one per joint: {})", names.join(", ")),
        }
    }
}

/// A robot file named by the pair, loaded.
pub(crate) struct Arm {
    pub(crate) robot: Robot,
    pub(crate) model: Model<f64>,
    /// Where the pair file names it.
    pub(crate) loc: Loc,
    /// The path as the pair file writes it.
    pub(crate) written: String,
}

/// One entry of the final list: a diagnostic of the pair file, or the
/// warnings of a robot file that loaded, placed at the line naming it; each
/// followed by the robot file's own diagnostics.
struct Entry {
    line: usize,
    column: usize,
    head: Option<Diagnostic>,
    tail: Vec<Diagnostic>,
}

/// The walk's state: the diagnostics and the files read (also the
/// scenario files' walk, `crate::scenario`).
pub(crate) struct Walk<'s> {
    pub(crate) cx: Cx<'s>,
    /// Robot files' diagnostics, after the pair diagnostic of that index (or
    /// placed at a position, for a robot file's warnings).
    pub(crate) attached: Vec<(Option<usize>, Loc, Vec<Diagnostic>)>,
    /// The directory the files named are relative to.
    pub(crate) dir: PathBuf,
    pub(crate) files: Vec<PathBuf>,
}

impl Walk<'_> {
    pub(crate) fn error(&mut self, loc: Loc, field: &str, message: impl Into<String>) {
        self.cx.error(loc, field, message);
    }

    /// Every diagnostic in document order, the robot files' after the pair
    /// line that names them.
    pub(crate) fn finish(self) -> Vec<Diagnostic> {
        let mut attached = self.attached;
        let mut entries: Vec<Entry> = Vec::new();
        for (k, d) in self.cx.diags.into_iter().enumerate() {
            let mut tail = Vec::new();
            for (index, _, list) in attached.iter_mut() {
                if *index == Some(k) {
                    tail.append(list);
                }
            }
            entries.push(Entry {
                line: d.line,
                column: d.column,
                head: Some(d),
                tail,
            });
        }
        for (index, loc, list) in attached {
            if index.is_none() && !list.is_empty() {
                entries.push(Entry {
                    line: loc.line,
                    column: loc.column,
                    head: None,
                    tail: list,
                });
            }
        }
        // Stable: a pair diagnostic before the warnings placed at its position.
        entries.sort_by_key(|e| (e.line, e.column, e.head.is_none()));
        entries
            .into_iter()
            .flat_map(|e| e.head.into_iter().chain(e.tail))
            .collect()
    }
}

/// Parses and checks a pair file.
pub(super) fn load(source: &str, path: &Path, crate_dir: Option<&Path>) -> Result<PairSpec, PairError> {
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
        "the file is empty; expected a master-slave pair (a mapping with name, master, slave, law, gains, ...)",
    );
    let spec = root.and_then(|root| pair(&mut w, &root, path, crate_dir));
    let files = std::mem::take(&mut w.files);
    let diagnostics = w.finish();
    match spec {
        Some(spec) if !diagnostics.iter().any(|d| d.severity == Severity::Error) => Ok(PairSpec {
            files,
            warnings: diagnostics,
            ..spec
        }),
        _ => Err(PairError::Invalid { file, diagnostics }),
    }
}

fn pair(w: &mut Walk, root: &Node, path: &Path, crate_dir: Option<&Path>) -> Option<PairSpec> {
    let top = w.cx.map(root, "", TOP_FIELDS)?;
    let name = top
        .required(&mut w.cx, "name", "a Rust identifier (the generated module's name)")
        .and_then(|n| w.cx.identifier(n, "name"));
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
    let master = arm_within(w, &top, "master", "the master's robot file", crate_dir);
    let slave = arm_within(w, &top, "slave", "the slave's robot file", crate_dir);
    let law_names: Vec<&str> = KINDS.iter().map(|k| k.0).collect();
    let law_node = top.required(&mut w.cx, "law", &format!("one of {}", law_names.join(", ")));
    let kind = law_node.and_then(|n| w.cx.keyword(n, "law", &KINDS));
    let law_loc = law_node.map_or(top.loc, |n| n.loc);
    if let Some(kind) = kind {
        not_for(w, &top, kind);
    }
    let virtual_arm = match kind {
        Some(Kind::IsomorphicVirtual) => arm_within(w, &top, "virtual_arm", "the virtual arm's robot file", crate_dir),
        _ => None,
    };
    // The task: the pair's, else the master's file's, else all six (not
    // known if the pair gives none and the master's file did not load).
    let given = top
        .get("task")
        .map(|n| (yaml::task(&mut w.cx, n, None).map(|c| Task::of(&c)), n.loc));
    let task = match &given {
        Some((task, _)) => task.clone(),
        None => master
            .as_ref()
            .map(|m| m.robot.task.as_ref().map_or_else(Task::full, |c| Task::of(c))),
    };
    let damping = damping(w, &top);
    let scale = scale(w, &top);
    let kind = kind?;
    // Do the arms fit the law?
    let mut fits = true;
    if kind.one_dof() {
        for (arm, role) in [(&master, "master"), (&slave, "slave")] {
            if let Some(a) = arm
                && a.robot.dof() != 1
            {
                w.error(
                    law_loc,
                    "law",
                    format!(
                        "law `{}` is a 1-DOF law, but the {role} ({}) has {} joints; expected arms of one joint \
                         each (for arms of more joints: ideal_iii, intervenient, isomorphic_ideal_iii, isomorphic_virtual)",
                        kind.name(),
                        a.written,
                        a.robot.dof()
                    ),
                );
                fits = false;
            }
        }
    }
    if kind.task_space()
        && let Some(task) = &task
    {
        let (loc, field, from) = match (&given, &master) {
            (Some((_, loc)), _) => (*loc, "task", "the pair file's task".to_string()),
            (None, Some(m)) if m.robot.task.is_some() => (law_loc, "law", format!("the task of {}", m.written)),
            (None, _) => (
                law_loc,
                "law",
                "the default task (neither the pair file nor the master's file gives one)".to_string(),
            ),
        };
        let names: Vec<&str> = task.components().iter().map(|c| c.name()).collect();
        for (arm, role) in [(&master, "master"), (&slave, "slave")] {
            if let Some(a) = arm
                && a.robot.dof() != task.len()
            {
                w.error(
                    loc,
                    field,
                    format!(
                        "law `{}` needs as many task components as joints, but {from}, [{}], has {} and the {role} \
                         ({}) has {n} joint{s}; expected a task of {n} component{s} (the thesis's task-space laws \
                         invert a square task Jacobian, n_t = n)",
                        kind.name(),
                        names.join(", "),
                        task.len(),
                        a.written,
                        n = a.robot.dof(),
                        s = if a.robot.dof() == 1 { "" } else { "s" },
                    ),
                );
                fits = false;
            }
        }
    }
    if kind.isomorphic() {
        // The slave's misfit is the law's; the virtual arm's is its own line's.
        let others = [(&slave, "slave", "law"), (&virtual_arm, "virtual arm", "virtual_arm")];
        if let Some(m) = &master {
            for (other, role, field) in others {
                let Some(o) = other else { continue };
                let loc = if field == "law" { law_loc } else { o.loc };
                if let Some(why) = different_kinematics(m, o, role) {
                    w.error(
                        loc,
                        field,
                        format!(
                            "law `{}` needs arms of the same kinematics (the tools coincide whenever the joint \
                             vectors do), but {why}; for arms that differ use ideal_iii or intervenient",
                            kind.name()
                        ),
                    );
                    fits = false;
                }
            }
        }
    }
    // The gains, with as many entries as the law has components.
    let per = if kind.one_dof() {
        Per::One
    } else if kind.task_space() {
        task.as_ref().filter(|_| fits).map_or(Per::Unknown, Per::Task)
    } else {
        master
            .as_ref()
            .filter(|_| fits)
            .map_or(Per::Unknown, |m| Per::Joint(&m.robot))
    };
    let law = law(w, &top, kind, per, unit, scale, [&master, &slave], virtual_arm.as_ref());
    if fits
        && kind.task_space()
        && let Some(task) = &task
    {
        for (arm, role) in [(&master, "master"), (&slave, "slave")] {
            let Some(a) = arm else { continue };
            let det = fit::task_determinant(&a.model, task);
            if det.is_nan() || det.abs() < fit::SINGULAR {
                let names: Vec<&str> = task.components().iter().map(|c| c.name()).collect();
                w.cx.warn(
                    a.loc,
                    role,
                    format!(
                        "the task Jacobian (rows {}) of the {role} is singular at q = 0 (|det| = {:.3e} < {:e}): \
                         near there law `{}` solves with the singularity-robust inverse and its designed response \
                         holds only approximately; start away from q = 0",
                        names.join(", "),
                        det.abs(),
                        fit::SINGULAR,
                        kind.name()
                    ),
                );
            }
        }
    }
    let (master, slave) = (master?, slave?);
    Some(PairSpec {
        name: name?,
        description: description?,
        path: path.to_path_buf(),
        master: master.robot,
        slave: slave.robot,
        virtual_arm: virtual_arm.map(|v| v.robot),
        task: task?,
        law_name: kind.name(),
        law: law.filter(|_| fits && unit.is_some())?,
        damping: damping?,
        files: Vec::new(),
        warnings: Vec::new(),
    })
}

/// Where `other` (the slave or the virtual arm) does not have the master's
/// kinematics, said for a message.
fn different_kinematics(master: &Arm, other: &Arm, role: &str) -> Option<String> {
    let (nm, no) = (master.robot.dof(), other.robot.dof());
    if nm != no {
        return Some(format!(
            "the master ({}) has {nm} joints and the {role} ({}) {no}",
            master.written, other.written
        ));
    }
    let kinds = |r: &Robot| r.joints.iter().map(|j| j.kind).collect::<Vec<JointKind>>();
    if kinds(&master.robot) != kinds(&other.robot) {
        let letters = |r: &Robot| -> String {
            r.joints
                .iter()
                .map(|j| if j.kind == JointKind::Revolute { 'R' } else { 'P' })
                .collect()
        };
        return Some(format!(
            "the master ({}) has joints {} and the {role} ({}) {}",
            master.written,
            letters(&master.robot),
            other.written,
            letters(&other.robot)
        ));
    }
    let (q, dp, dr) = fit::kinematics_differ(&master.model, &other.model)?;
    let q: Vec<String> = q.iter().map(|x| format!("{x:.4}")).collect();
    Some(format!(
        "the tools of the master ({}) and the {role} ({}) differ at q = [{}] by {dp:.3e} m in position and \
         {dr:.3e} in the rotation matrix (more than {:e})",
        master.written,
        other.written,
        q.join(", "),
        fit::SAME_KINEMATICS
    ))
}

/// Reports the fields the law does not take, and the missing ones it needs
/// besides `gains` (which `law` reports).
fn not_for(w: &mut Walk, top: &Map, kind: Kind) {
    let unused: [(&str, bool, &str); 4] = [
        (
            "task",
            !kind.task_space(),
            "the task-space laws ideal_iii and intervenient",
        ),
        (
            "impedance",
            kind.impedance_fields().is_none(),
            "the laws intervenient and isomorphic_virtual",
        ),
        (
            "virtual_arm",
            kind != Kind::IsomorphicVirtual,
            "the law isomorphic_virtual",
        ),
        (
            "scale",
            kind.isomorphic(),
            "the 1-DOF and task-space laws (the isomorphic laws compare joint vectors, which are not scaled)",
        ),
    ];
    for (field, unused, only) in unused {
        if unused && let Some(loc) = top.key_loc(field) {
            w.error(
                loc,
                field,
                format!("law `{}` takes no `{field}`; it is a field of {only}", kind.name()),
            );
        }
    }
}

/// Loads the robot file the field `key` names, relative to the pair file;
/// reports a file that cannot be read or is invalid at the field's value,
/// followed by the robot file's own diagnostics.
pub(crate) fn arm(w: &mut Walk, top: &Map, key: &str, what: &str) -> Option<Arm> {
    arm_within(w, top, key, what, None)
}

/// [`arm`], with a warning at the field if the file it names resolves
/// (`..`, an absolute path, symbolic links) outside `crate_dir`.
pub(crate) fn arm_within(w: &mut Walk, top: &Map, key: &str, what: &str, crate_dir: Option<&Path>) -> Option<Arm> {
    let expected = format!("{what}: a path relative to this file");
    let node = top.required(&mut w.cx, key, &expected)?;
    // The field's path: `key` at the top of a pair file, `operator.robot` in a scenario.
    let field = top.field(key);
    let key = field.as_str();
    let written = w.cx.string(node, key, &expected)?.to_string();
    let path = w.dir.join(&written);
    if let Some(message) = crate_dir.and_then(|dir| super::outside_crate(&written, &path, &w.dir, dir)) {
        w.cx.warn(node.loc, key, message);
    }
    let shown = path.display().to_string();
    match Robot::from_file(&path, None) {
        Ok(robot) => {
            let first = !w.files.contains(&path);
            if first {
                w.files.push(path);
                w.attached.push((None, node.loc, robot.warnings.clone()));
            }
            let model = numeric(&robot);
            Some(Arm {
                robot,
                model,
                loc: node.loc,
                written,
            })
        }
        Err(LoadError::Io { error, .. }) => {
            w.error(
                node.loc,
                key,
                format!("cannot read the robot file \"{written}\" ({shown}): {error}; expected {expected}"),
            );
            None
        }
        Err(LoadError::Invalid(diagnostics)) => {
            if !w.files.contains(&path) {
                w.files.push(path);
            }
            let n = diagnostics.iter().filter(|d| d.severity == Severity::Error).count();
            w.error(
                node.loc,
                key,
                format!(
                    "the robot file \"{written}\" is invalid ({n} error{} below); expected {what}, a valid robot \
                     description",
                    if n == 1 { "" } else { "s" }
                ),
            );
            let index = w.cx.diags.len() - 1;
            w.attached.push((Some(index), node.loc, diagnostics));
            None
        }
    }
}

/// `scale: { position, force }`, each positive (default 1).
fn scale(w: &mut Walk, top: &Map) -> Option<Scale> {
    let Some(node) = top.get("scale") else {
        return Some(Scale::ONE);
    };
    let map = w.cx.map(node, "scale", SCALE_FIELDS)?;
    let mut factor = |name: &str| match map.get(name) {
        None => Some(1.0),
        Some(n) => {
            let x = w.cx.number(n, &map.field(name))?;
            if x > 0.0 {
                Some(x)
            } else {
                w.error(
                    n.loc,
                    &map.field(name),
                    format!("a scale factor of {x}; expected a number > 0 (zeta: master per slave)"),
                );
                None
            }
        }
    };
    let position = factor("position");
    let force = factor("force");
    Some(Scale {
        position: position?,
        force: force?,
    })
}

/// `damping: { w0, k0 }`, each finite and >= 0 (default [`Damping::DEFAULT`]).
fn damping(w: &mut Walk, top: &Map) -> Option<Damping> {
    let Some(node) = top.get("damping") else {
        return Some(Damping::DEFAULT);
    };
    let map = w.cx.map(node, "damping", DAMPING_FIELDS)?;
    let mut value = |name: &str, default: f64, what: &str| match map.get(name) {
        None => Some(default),
        Some(n) => {
            let x = w.cx.number(n, &map.field(name))?;
            if x >= 0.0 {
                Some(x)
            } else {
                w.error(
                    n.loc,
                    &map.field(name),
                    format!("{x} is negative; expected {what} >= 0"),
                );
                None
            }
        }
    };
    let w0 = value(
        "w0",
        Damping::DEFAULT.w0,
        "the manipulability below which the solve is damped,",
    );
    let k0 = value("k0", Damping::DEFAULT.k0, "the largest damping k^2,");
    Some(Damping { w0: w0?, k0: k0? })
}

/// A number, or a list with the entries of `per`.
pub(crate) fn numbers(cx: &mut Cx, node: &Node, field: &str, per: Per) -> Option<Vec<f64>> {
    let expected = per.expected();
    match &node.value {
        Value::Number(_) if matches!(per.len(), None | Some(1)) => cx.number(node, field).map(|x| vec![x]),
        Value::Seq(items) => {
            if let Some(n) = per.len()
                && items.len() != n
            {
                let k = items.len();
                cx.error(
                    node.loc,
                    field,
                    format!("expected {expected}, found {k} item{}", if k == 1 { "" } else { "s" }),
                );
                return None;
            }
            let mut out = Vec::with_capacity(items.len());
            let mut ok = true;
            for (k, item) in items.iter().enumerate() {
                match cx.number(item, &format!("{field}[{k}]")) {
                    Some(x) => out.push(x),
                    None => ok = false,
                }
            }
            ok.then_some(out)
        }
        other => {
            cx.error(node.loc, field, format!("expected {expected}, found {}", other.kind()));
            None
        }
    }
}

/// The required entry `key` of `map` as [`numbers`].
fn entry(cx: &mut Cx, map: &Map, key: &str, per: Per) -> Option<Vec<f64>> {
    let what = format!("{}: {}", meaning(key), per.expected());
    let node = map.required(cx, key, &what)?;
    numbers(cx, node, &map.field(key), per)
}

/// The law's gains (and impedance and virtual arm), built into the law.
#[allow(clippy::too_many_arguments)]
fn law(
    w: &mut Walk,
    top: &Map,
    kind: Kind,
    per: Per,
    unit: Option<AngleUnit>,
    scale: Option<Scale>,
    [master, slave]: [&Option<Arm>; 2],
    virtual_arm: Option<&Arm>,
) -> Option<Law<f64>> {
    let fields = kind.gain_fields();
    let what = format!(
        "the gains of law `{}`: a mapping with {}",
        kind.name(),
        fields.join(", ")
    );
    let node = top.required(&mut w.cx, "gains", &what);
    let gains = node.and_then(|n| w.cx.map(n, "gains", fields));
    let impedance = match kind.impedance_fields() {
        Some(fields) => {
            let what = format!(
                "the intervenient impedance of law `{}`: a mapping with {}",
                kind.name(),
                fields.join(", ")
            );
            let node = top.required(&mut w.cx, "impedance", &what);
            node.and_then(|n| w.cx.map(n, "impedance", fields)).map(Some)
        }
        None => Some(None),
    };
    let gains = gains?;
    let cx = &mut w.cx;
    let one = |cx: &mut Cx, key: &str| entry(cx, &gains, key, Per::One).map(|v| v[0]);
    let special = special_case(cx, &gains, kind, impedance.as_ref().and_then(|z| z.as_ref()));
    // A special case sets the force gains (and, for no_force, A~): none given, zeros.
    // With `special_case` written but wrong, its error is the one to report:
    // the force gains are not asked for either.
    let has_special = gains.get("special_case").is_some();
    let force_gain = |cx: &mut Cx, key: &str| match has_special {
        true => Some(vec![0.0; per.len().unwrap_or(1)]),
        false => entry(cx, &gains, key, per),
    };
    match kind {
        Kind::General => {
            let mut k: GeneralGains<f64> = [0.0; 16];
            let mut ok = true;
            for (i, name) in GENERAL_GAIN_NAMES.iter().enumerate() {
                if let Some(n) = gains.get(name) {
                    match numbers(cx, n, &gains.field(name), Per::One) {
                        Some(v) => k[i] = v[0],
                        None => ok = false,
                    }
                }
            }
            ok.then_some(Law::OneDof(OneDofLaw::General(k), scale?))
        }
        Kind::PositionServo | Kind::ForceReflection | Kind::ForceReflectingServo => {
            let kp = one(cx, "kp");
            let kv = one(cx, "kv");
            let error_damping = match gains.get("damping") {
                None => Some(false),
                Some(n) => cx.keyword(n, &gains.field("damping"), &[("own", false), ("error", true)]),
            };
            let kf = match kind {
                Kind::ForceReflectingServo => one(cx, "kf"),
                _ => Some(0.0),
            };
            let k = conventional(kind, kp?, kv?, error_damping?, kf?);
            Some(Law::OneDof(OneDofLaw::General(k), scale?))
        }
        Kind::Kappa => {
            let kappa = one(cx, "kappa");
            let mass = one(cx, "mass");
            let kv = one(cx, "kv");
            let kp = one(cx, "kp");
            Some(Law::OneDof(
                OneDofLaw::Kappa {
                    kappa: kappa?,
                    mass: mass?,
                    kv: kv?,
                    kp: kp?,
                },
                scale?,
            ))
        }
        Kind::IdealIii | Kind::Intervenient => {
            let k1 = entry(cx, &gains, "k1", per);
            let k2 = entry(cx, &gains, "k2", per);
            let k_mf = force_gain(cx, "k_mf");
            let k_sf = force_gain(cx, "k_sf");
            let impedance = impedance?;
            let z = impedance.as_ref().map(|z| {
                let mut m = entry(cx, z, "m", per);
                if special == Some(Some(SpecialCase::NoAcceleration))
                    && let Some(v) = &m
                    && v.iter().any(|&x| x.is_nan() || x <= 0.0)
                {
                    let loc = z.get("m").map_or(z.loc, |n| n.loc);
                    cx.error(
                        loc,
                        &z.field("m"),
                        "special_case no_acceleration divides by M^ (its w = M^-1 (...)): every entry must be > 0",
                    );
                    m = None;
                }
                let b = entry(cx, z, "b", per);
                let c = entry(cx, z, "c", per);
                let lambda = entry(cx, z, "lambda", per);
                let rest = rest_pose(cx, z, unit);
                (m, b, c, lambda, rest)
            });
            let special = special?;
            let gains = TaskGains {
                k1: k1?,
                k2: k2?,
                k_mf: k_mf?,
                k_sf: k_sf?,
            };
            let (master, slave, scale) = (master.as_ref()?, slave.as_ref()?, scale?);
            let correspondence = Correspondence::at_zero(&master.model, &slave.model, scale);
            let impedance = match z {
                None => None,
                Some((m, b, c, lambda, rest)) => {
                    let rest = rest?;
                    let default = default_rest(&master.model, &slave.model, &correspondence);
                    Some(Impedance {
                        m: m?,
                        b: b?,
                        c: c?,
                        lambda: lambda?,
                        rest: Pose {
                            position: rest.0.unwrap_or(default.position),
                            rotation: rest.1.unwrap_or(default.rotation),
                        },
                    })
                }
            };
            Some(Law::Task(TaskLaw {
                gains,
                impedance,
                correspondence,
                special,
            }))
        }
        Kind::IsomorphicIdealIii | Kind::IsomorphicVirtual => {
            let g1 = entry(cx, &gains, "g1", per);
            let g2 = entry(cx, &gains, "g2", per);
            let g_mf = force_gain(cx, "g_mf");
            let g_sf = force_gain(cx, "g_sf");
            let impedance = impedance?;
            let z = impedance.as_ref().map(|z| {
                let b = entry(cx, z, "b", per);
                let c = entry(cx, z, "c", per);
                let lambda = match special {
                    // A~ = 2 M_ms^-1: not a number of the file (nor asked
                    // for when the special case itself is in error).
                    Some(Some(SpecialCase::NoForce)) => Some(vec![0.0; per.len().unwrap_or(1)]),
                    None if z.get("lambda").is_none() => Some(vec![0.0; per.len().unwrap_or(1)]),
                    _ => entry(cx, z, "lambda", per),
                };
                let rest = match z.get("rest") {
                    None => Some(None),
                    Some(n) => numbers(cx, n, &z.field("rest"), per).map(Some),
                };
                (b, c, lambda, rest)
            });
            let special = special?;
            if special == Some(SpecialCase::NoForce) && !same_dynamics(master.as_ref(), slave.as_ref()) {
                let loc = gains.key_loc("special_case").unwrap_or(top.loc);
                cx.error(
                    loc,
                    &gains.field("special_case"),
                    "special_case no_force needs the master's and the slave's inertia to be one matrix (M_m = M_s = \
                     M_ms, L1772): the same dynamics in both robot files; these differ",
                );
                return None;
            }
            let gains = JointGains {
                g1: g1?,
                g2: g2?,
                g_mf: g_mf?,
                g_sf: g_sf?,
            };
            let virtual_arm = match z {
                None => None,
                Some((b, c, lambda, rest)) => {
                    let (master, arm, unit) = (master.as_ref()?, virtual_arm?, unit?);
                    if special == Some(SpecialCase::NoAcceleration) && !invertible_inertia(&arm.model) {
                        cx.error(
                            arm.loc,
                            "virtual_arm",
                            "special_case no_acceleration solves with the virtual arm's inertia M~ (w = M~^-1 \
                             (...)): its robot file must give every joint some inertia (M~ is singular)",
                        );
                        return None;
                    }
                    let rest = match rest? {
                        None => vec![0.0; master.robot.dof()],
                        // Revolute joints in the file's angle unit, prismatic in m.
                        Some(r) => r
                            .iter()
                            .zip(&master.robot.joints)
                            .map(|(&x, j)| match j.kind {
                                JointKind::Revolute => unit.to_rad(x),
                                JointKind::Prismatic => x,
                            })
                            .collect(),
                    };
                    Some(VirtualArm {
                        model: arm.model.clone(),
                        b: b?,
                        c: c?,
                        lambda: lambda?,
                        rest,
                    })
                }
            };
            (master.is_some() && slave.is_some()).then_some(())?;
            Some(Law::Isomorphic(IsomorphicLaw {
                gains,
                virtual_arm,
                special,
            }))
        }
    }
}

/// `gains.special_case`: `Some(None)` when not given, `Some(Some(case))`
/// when given and allowed (then the force gains it sets, and for `no_force`
/// the impedance's `lambda`, must not be written), `None` with the errors
/// reported.
fn special_case(cx: &mut Cx, gains: &Map, kind: Kind, impedance: Option<&Map>) -> Option<Option<SpecialCase>> {
    let Some(node) = gains.get("special_case") else {
        return Some(None);
    };
    let field = gains.field("special_case");
    let choices: &[(&str, SpecialCase)] = match kind {
        Kind::Intervenient => &[("no_acceleration", SpecialCase::NoAcceleration)],
        _ => &[
            ("no_acceleration", SpecialCase::NoAcceleration),
            ("no_force", SpecialCase::NoForce),
        ],
    };
    let case = cx.keyword(node, &field, choices)?;
    let set = match (kind, case) {
        (Kind::Intervenient, _) => [
            ("k_mf", "K_mf = 2 Lambda_m M^-1 - E"),
            ("k_sf", "K_sf = 2 Lambda_s M^-1 - E"),
        ]
        .as_slice(),
        (_, SpecialCase::NoAcceleration) => &[
            ("g_mf", "Gamma_mf = 2 M_m M~^-1 - E"),
            ("g_sf", "Gamma_sf = 2 M_s M~^-1 - E"),
        ],
        (_, SpecialCase::NoForce) => &[("g_mf", "Gamma_mf = 0"), ("g_sf", "Gamma_sf = 0")],
    };
    let mut ok = true;
    for (key, value) in set {
        if let Some(loc) = gains.key_loc(key) {
            cx.error(
                loc,
                &gains.field(key),
                format!(
                    "special_case {} sets {key} ({value}, which depends on the posture); remove it",
                    case.name()
                ),
            );
            ok = false;
        }
    }
    if case == SpecialCase::NoForce
        && let Some(loc) = impedance.and_then(|z| z.key_loc("lambda"))
    {
        cx.error(
            loc,
            &impedance.map_or_else(String::new, |z| z.field("lambda")),
            "special_case no_force sets A~ = 2 M_ms^-1 (a full matrix that depends on the posture); remove lambda",
        );
        ok = false;
    }
    ok.then_some(Some(case))
}

/// Whether the two arms have the same inertia matrix (both loaded): equal
/// mass matrices at a few joint vectors, to 1e-9 of their size.
fn same_dynamics(master: Option<&Arm>, slave: Option<&Arm>) -> bool {
    let (Some(m), Some(s)) = (master, slave) else {
        return true;
    };
    if m.model.dof() != s.model.dof() {
        return false;
    }
    let n = m.model.dof();
    [0.0, 0.3, -1.1].iter().all(|&x| {
        let q: Vec<f64> = (0..n).map(|i| x * (1.0 + i as f64 * 0.37)).collect();
        let (a, b) = (mass_matrix(&m.model, &q), mass_matrix(&s.model, &q));
        let size = a.iter().flatten().fold(0.0f64, |t, v| t.max(v.abs()));
        a.iter()
            .flatten()
            .zip(b.iter().flatten())
            .all(|(x, y)| (x - y).abs() <= 1e-9 * size.max(1.0))
    })
}

/// Whether `model`'s mass matrix is positive definite at a few joint vectors
/// (every pivot of its `L D L^T` above 1e-12 of its size).
fn invertible_inertia(model: &Model<f64>) -> bool {
    let n = model.dof();
    [0.0, 0.7, -1.3].iter().all(|&x| {
        let q: Vec<f64> = (0..n).map(|i| x * (1.0 + i as f64 * 0.41)).collect();
        let mut a = mass_matrix(model, &q);
        let size = a.iter().flatten().fold(0.0f64, |t, v| t.max(v.abs()));
        for k in 0..n {
            let pivot = a[k][k];
            if pivot.is_nan() || pivot <= 1e-12 * size {
                return false;
            }
            for i in k + 1..n {
                let f = a[i][k] / pivot;
                for j in k..n {
                    a[i][j] -= f * a[k][j];
                }
            }
        }
        true
    })
}

/// A rest pose as written: its position and rotation, each if given.
type RestPose = (Option<Vec3<f64>>, Option<Mat3<f64>>);

/// `impedance.rest` of a task-space law (`None` with an error reported).
fn rest_pose(cx: &mut Cx, z: &Map, unit: Option<AngleUnit>) -> Option<RestPose> {
    let Some(node) = z.get("rest") else {
        return Some((None, None));
    };
    let map = cx.map(node, &z.field("rest"), REST_FIELDS)?;
    let position = match map.get("position") {
        None => Some(None),
        Some(n) => cx
            .vector::<3>(n, &map.field("position"))
            .map(|p| Some(Vec3::from_array(p))),
    };
    let rotation = match map.get("rpy") {
        None => Some(None),
        Some(n) => cx
            .vector::<3>(n, &map.field("rpy"))
            .and_then(|rpy| unit.map(|u| Some(rpy_matrix(rpy.map(|x| u.angle(x)))))),
    };
    Some((position?, rotation?))
}

/// `Rz(yaw) Ry(pitch) Rx(roll)`, exact at multiples of 90 degrees.
fn rpy_matrix([roll, pitch, yaw]: [Angle; 3]) -> Mat3<f64> {
    let r = |axis, a: Angle| Rotation {
        axis,
        cos: a.cos,
        sin: a.sin,
    };
    r(Axis::Z, yaw)
        .matrix()
        .mul_mat(&r(Axis::Y, pitch).matrix())
        .mul_mat(&r(Axis::X, roll).matrix())
}

/// The default rest of the intervenient spring: the midpoint of the two
/// tools' positions at q = 0 (the slave's mapped into the master's space),
/// with the master's tool rotation there.
fn default_rest(master: &Model<f64>, slave: &Model<f64>, map: &Correspondence) -> Pose<f64> {
    let pm = forward_kinematics(master, &vec![0.0; master.dof()]);
    let ps = forward_kinematics(slave, &vec![0.0; slave.dof()]);
    let (a, b) = (pm.position.to_array(), ps.position.to_array());
    let mid: [f64; 3] = std::array::from_fn(|k| (a[k] + map.scale.position * b[k] + map.offset[k]) / 2.0);
    Pose {
        rotation: pm.rotation,
        position: Vec3::from_array(mid),
    }
}

/// The 16 gains of a conventional scheme (CONTROL.md 2.2): the slave a
/// position servo `tau_s = k_p (x_m - x_s) - k_v v_s` (or `+ k_v (v_m -
/// v_s)` with error damping); the master `k_p (x_s - x_m) - k_v v_m` (or `+
/// k_v (v_s - v_m)`) for the symmetric servo, `-f_s` for force reflection,
/// `-f_s + k_f (f_m - f_s)` for the force-reflecting servo.
fn conventional(kind: Kind, kp: f64, kv: f64, error_damping: bool, kf: f64) -> GeneralGains<f64> {
    let index = |name: &str| GENERAL_GAIN_NAMES.iter().position(|n| *n == name).unwrap_or(0);
    let mut k = [0.0; 16];
    let mut set = |name: &str, value: f64| k[index(name)] = value;
    set("K_spm", kp);
    set("K_sps", kp);
    set("Kd_sps", kv);
    if error_damping {
        set("Kd_spm", kv);
    }
    match kind {
        Kind::PositionServo => {
            set("K_mpm", -kp);
            set("K_mps", -kp);
            set("Kd_mpm", -kv);
            if error_damping {
                set("Kd_mps", -kv);
            }
        }
        Kind::ForceReflection => set("K_mfs", 1.0),
        _ => {
            set("K_mfm", kf);
            set("K_mfs", 1.0 + kf);
        }
    }
    k
}
