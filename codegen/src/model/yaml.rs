//! YAML to [`Robot`]: the only module that knows YAML exists.
//!
//! The text is parsed by serde-saphyr into a generic tree in which every node
//! keeps its line and column ([`serde_saphyr::Spanned`]). The schema is then
//! walked by hand, so that *every* problem in a file is reported (unknown and
//! missing fields, wrong types, non-finite numbers, semantic errors such as a
//! negative mass), each at its own position, instead of stopping at the first
//! one as a derived `Deserialize` would.
//!
//! The tree and its walker ([`parse`], [`Cx`], [`Node`]) are also what the
//! pair files of `crate::pair` are read with, so that serde-saphyr stays in
//! this one file and both kinds of file report their problems alike.

use std::fmt;

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_saphyr::Spanned;

use super::validate;
use super::{Angle, Convention, Inertial, Joint, JointKind, Robot, TaskComponent, Transform};
use crate::error::{Diagnostic, LoadError, Severity};

/// Default gravity, world coordinates.
pub const DEFAULT_GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// Position of a node in the source.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Loc {
    pub(crate) line: usize,
    pub(crate) column: usize,
    pub(crate) width: usize,
}

/// A YAML node and where it is.
#[derive(Debug)]
pub(crate) struct Node {
    pub(crate) value: Value,
    pub(crate) loc: Loc,
}

/// A YAML value (numbers as f64).
#[derive(Debug)]
pub(crate) enum Value {
    Null,
    Bool(bool),
    Number(f64),
    Str(String),
    Seq(Vec<Node>),
    Map(Vec<(Node, Node)>),
}

impl Value {
    /// How a message names the value: "the number 3", "a list of 2 items".
    pub(crate) fn kind(&self) -> String {
        match self {
            Value::Null => "nothing (null)".into(),
            Value::Bool(b) => format!("the boolean {b}"),
            Value::Number(x) => format!("the number {x}"),
            Value::Str(s) => format!("the string \"{s}\""),
            Value::Seq(v) => format!("a list of {} item{}", v.len(), if v.len() == 1 { "" } else { "s" }),
            Value::Map(_) => "a mapping".into(),
        }
    }
}

impl<'de> Deserialize<'de> for Node {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = Spanned::<Value>::deserialize(d)?;
        let l = s.referenced;
        Ok(Node {
            value: s.value,
            loc: Loc {
                line: l.line() as usize,
                column: l.column() as usize,
                width: l.span().len() as usize,
            },
        })
    }
}

impl<'de> Deserialize<'de> for Value {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ValueVisitor)
    }
}

struct ValueVisitor;

impl<'de> Visitor<'de> for ValueVisitor {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any YAML value")
    }
    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Value, E> {
        Ok(Value::Number(v as f64))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Value, E> {
        Ok(Value::Number(v as f64))
    }
    fn visit_i128<E: de::Error>(self, v: i128) -> Result<Value, E> {
        Ok(Value::Number(v as f64))
    }
    fn visit_u128<E: de::Error>(self, v: u128) -> Result<Value, E> {
        Ok(Value::Number(v as f64))
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Value, E> {
        Ok(Value::Number(v))
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Value, E> {
        Ok(Value::Str(v.to_string()))
    }
    fn visit_string<E: de::Error>(self, v: String) -> Result<Value, E> {
        Ok(Value::Str(v))
    }
    fn visit_unit<E: de::Error>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_none<E: de::Error>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        Value::deserialize(d)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut items = Vec::new();
        while let Some(item) = seq.next_element::<Node>()? {
            items.push(item);
        }
        Ok(Value::Seq(items))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut entries = Vec::new();
        while let Some(key) = map.next_key::<Node>()? {
            let value = map.next_value::<Node>()?;
            entries.push((key, value));
        }
        Ok(Value::Map(entries))
    }
}

/// Collects diagnostics while the schema is walked.
pub(crate) struct Cx<'s> {
    file: &'s str,
    lines: Vec<&'s str>,
    /// The diagnostics so far, in the order found.
    pub(crate) diags: Vec<Diagnostic>,
}

impl<'s> Cx<'s> {
    /// Collects the diagnostics of `source`, named `file` in messages.
    pub(crate) fn new(source: &'s str, file: &'s str) -> Cx<'s> {
        Cx {
            file,
            lines: source.lines().collect(),
            diags: Vec::new(),
        }
    }

    fn push(&mut self, severity: Severity, loc: Loc, field: &str, message: String) {
        let source_line = loc
            .line
            .checked_sub(1)
            .and_then(|i| self.lines.get(i))
            .map(|s| s.to_string());
        // Mark at most to the end of the line.
        let rest = source_line
            .as_ref()
            .map(|s| s.chars().count().saturating_sub(loc.column.saturating_sub(1)))
            .unwrap_or(1);
        self.diags.push(Diagnostic {
            severity,
            file: self.file.to_string(),
            line: loc.line,
            column: loc.column,
            field: field.to_string(),
            message,
            source_line,
            width: loc.width.clamp(1, rest.max(1)),
        });
    }

    pub(crate) fn error(&mut self, loc: Loc, field: &str, message: impl Into<String>) {
        self.push(Severity::Error, loc, field, message.into());
    }

    pub(crate) fn warn(&mut self, loc: Loc, field: &str, message: impl Into<String>) {
        self.push(Severity::Warning, loc, field, message.into());
    }

    pub(crate) fn has_errors(&self) -> bool {
        self.diags.iter().any(|d| d.severity == Severity::Error)
    }

    /// Views `node` as a mapping with the given accepted fields; reports every
    /// unknown or duplicated field. `None` (with an error) if it is not a mapping.
    pub(crate) fn map<'n>(&mut self, node: &'n Node, path: &str, accepted: &'static [&'static str]) -> Option<Map<'n>> {
        let Value::Map(entries) = &node.value else {
            self.error(
                node.loc,
                path,
                format!(
                    "expected a mapping with the fields {}, found {}",
                    accepted.join(", "),
                    node.value.kind()
                ),
            );
            return None;
        };
        let mut fields: Vec<(&'n str, &'n Node, Loc)> = Vec::new();
        for (key, value) in entries {
            let Value::Str(name) = &key.value else {
                self.error(
                    key.loc,
                    path,
                    format!("expected a field name, found {}", key.value.kind()),
                );
                continue;
            };
            let field = join(path, name);
            if !accepted.contains(&name.as_str()) {
                let hint = match closest(name, accepted) {
                    Some(c) => format!(" (did you mean `{c}`?)"),
                    None => String::new(),
                };
                self.error(
                    key.loc,
                    &field,
                    format!(
                        "unknown field `{name}`{hint}; accepted fields here: {}",
                        accepted.join(", ")
                    ),
                );
            } else if fields.iter().any(|(n, _, _)| n == name) {
                self.error(key.loc, &field, format!("field `{name}` is given twice; give it once"));
            } else {
                fields.push((name.as_str(), value, key.loc));
            }
        }
        Some(Map {
            fields,
            path: path.to_string(),
            loc: node.loc,
        })
    }

    pub(crate) fn string<'n>(&mut self, node: &'n Node, field: &str, what: &str) -> Option<&'n str> {
        match &node.value {
            Value::Str(s) => Some(s),
            other => {
                self.error(node.loc, field, format!("expected {what}, found {}", other.kind()));
                None
            }
        }
    }

    pub(crate) fn number(&mut self, node: &Node, field: &str) -> Option<f64> {
        match node.value {
            Value::Number(x) if x.is_finite() && x.abs() <= MAX_MAGNITUDE => Some(x),
            Value::Number(x) if x.is_finite() => {
                self.error(
                    node.loc,
                    field,
                    format!(
                        "the number {x:e} is too large; expected a physical value in SI units, of magnitude at most \
                         {MAX_MAGNITUDE:e} (larger ones overflow the generated code's folded arithmetic)"
                    ),
                );
                None
            }
            Value::Number(x) => {
                self.error(node.loc, field, format!("expected a finite number, found {x}"));
                None
            }
            ref other => {
                self.error(node.loc, field, format!("expected a number, found {}", other.kind()));
                None
            }
        }
    }

    pub(crate) fn vector<const N: usize>(&mut self, node: &Node, field: &str) -> Option<[f64; N]> {
        let Value::Seq(items) = &node.value else {
            self.error(
                node.loc,
                field,
                format!("expected a list of {N} numbers, found {}", node.value.kind()),
            );
            return None;
        };
        if items.len() != N {
            self.error(
                node.loc,
                field,
                format!(
                    "expected a list of {N} numbers, found {} item{}",
                    items.len(),
                    if items.len() == 1 { "" } else { "s" }
                ),
            );
            return None;
        }
        let mut out = [0.0; N];
        let mut ok = true;
        for (k, item) in items.iter().enumerate() {
            match self.number(item, &format!("{field}[{k}]")) {
                Some(x) => out[k] = x,
                None => ok = false,
            }
        }
        ok.then_some(out)
    }

    pub(crate) fn keyword<T: Copy>(&mut self, node: &Node, field: &str, choices: &[(&str, T)]) -> Option<T> {
        let names: Vec<&str> = choices.iter().map(|c| c.0).collect();
        let what = format!("one of {}", names.join(", "));
        let s = self.string(node, field, &what)?;
        match choices.iter().find(|c| c.0 == s) {
            Some(c) => Some(c.1),
            None => {
                self.error(node.loc, field, format!("unknown value \"{s}\"; expected {what}"));
                None
            }
        }
    }

    pub(crate) fn identifier(&mut self, node: &Node, field: &str) -> Option<String> {
        let s = self.string(node, field, "a Rust identifier")?;
        match validate::identifier(s) {
            Ok(()) => Some(s.to_string()),
            Err(why) => {
                self.error(node.loc, field, why);
                None
            }
        }
    }
}

/// A mapping's accepted fields, with the position of the mapping itself.
pub(crate) struct Map<'n> {
    fields: Vec<(&'n str, &'n Node, Loc)>,
    path: String,
    pub(crate) loc: Loc,
}

impl<'n> Map<'n> {
    /// The field's value, if given.
    pub(crate) fn get(&self, name: &str) -> Option<&'n Node> {
        self.fields.iter().find(|f| f.0 == name).map(|f| f.1)
    }

    /// The position of the field's key, if given.
    pub(crate) fn key_loc(&self, name: &str) -> Option<Loc> {
        self.fields.iter().find(|f| f.0 == name).map(|f| f.2)
    }

    /// The path of a field of this mapping, e.g. `gains.k1`.
    pub(crate) fn field(&self, name: &str) -> String {
        join(&self.path, name)
    }

    /// The field's value; an error (at the mapping) if it is missing.
    pub(crate) fn required(&self, cx: &mut Cx, name: &str, what: &str) -> Option<&'n Node> {
        let node = self.get(name);
        if node.is_none() {
            let here = if self.path.is_empty() {
                "the document".to_string()
            } else {
                format!("`{}`", self.path)
            };
            cx.error(
                self.loc,
                &self.field(name),
                format!("missing field `{name}` in {here}; expected {what}"),
            );
        }
        node
    }
}

/// `path.name` (`name` alone at the top).
pub(crate) fn join(path: &str, name: &str) -> String {
    if path.is_empty() {
        name.to_string()
    } else {
        format!("{path}.{name}")
    }
}

/// The accepted name nearest to `name`, if it is a plausible typo.
fn closest<'a>(name: &str, accepted: &[&'a str]) -> Option<&'a str> {
    fn distance(a: &str, b: &str) -> usize {
        let b: Vec<char> = b.chars().collect();
        let mut row: Vec<usize> = (0..=b.len()).collect();
        for (i, ca) in a.chars().enumerate() {
            let mut prev = row[0];
            row[0] = i + 1;
            for (j, cb) in b.iter().enumerate() {
                let next = (row[j + 1] + 1).min(row[j] + 1).min(prev + usize::from(ca != *cb));
                prev = row[j + 1];
                row[j + 1] = next;
            }
        }
        row[b.len()]
    }
    accepted
        .iter()
        .map(|a| (distance(name, a), *a))
        .filter(|(d, a)| *d <= 2.max(a.len() / 3) && *d < a.len())
        .min_by_key(|(d, _)| *d)
        .map(|(_, a)| a)
}

const TOP_FIELDS: &[&str] = &[
    "name",
    "description",
    "convention",
    "angle_unit",
    "gravity",
    "base",
    "tool",
    "joints",
    "task",
];
const TRANSFORM_FIELDS: &[&str] = &["xyz", "rpy"];
const JOINT_FIELDS: &[&str] = &["name", "type", "a", "alpha", "d", "theta", "limits", "viscous", "link"];
const LINK_FIELDS: &[&str] = &["mass", "com", "inertia"];
const INERTIA_FIELDS: &[&str] = &["xx", "yy", "zz", "xy", "xz", "yz"];

/// The unit a file writes its angles in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum AngleUnit {
    /// Degrees (the default).
    Deg,
    /// Radians.
    Rad,
}

impl AngleUnit {
    /// An angle written in this unit.
    pub(crate) fn angle(self, x: f64) -> Angle {
        match self {
            AngleUnit::Deg => Angle::from_degrees(x),
            AngleUnit::Rad => Angle::from_radians(x),
        }
    }
    /// A value written in this unit, in radians.
    pub(crate) fn to_rad(self, x: f64) -> f64 {
        match self {
            AngleUnit::Deg => x.to_radians(),
            AngleUnit::Rad => x,
        }
    }
}

/// Parses and validates a robot description.
pub(super) fn load(source: &str, file: &str) -> Result<Robot, LoadError> {
    let mut cx = Cx::new(source, file);
    let Some(root) = parse(
        &mut cx,
        source,
        "the file is empty; expected a robot description (a mapping with name, convention, joints, ...)",
    ) else {
        return Err(LoadError::Invalid(cx.diags));
    };
    let robot = robot(&mut cx, &root);
    cx.diags.sort_by_key(|d| (d.line, d.column));
    match robot {
        Some(robot) if !cx.has_errors() => Ok(Robot {
            warnings: cx.diags,
            ..robot
        }),
        _ => Err(LoadError::Invalid(cx.diags)),
    }
}

/// The largest magnitude of a number in a file symdyn reads: values are
/// physical quantities in SI units (lengths, masses, inertias, gains, ...),
/// and a product of a few numbers near `f64::MAX` would make the folded
/// constants of the generated code infinite.
pub(crate) const MAX_MAGNITUDE: f64 = 1e9;

/// The largest file symdyn reads (robot, pair and scenario files): 1 MiB.
/// The shipped files are a few KiB; a larger one is rejected before it is parsed.
pub(crate) const MAX_FILE_BYTES: usize = 1 << 20;

/// The deepest nesting of lists and mappings in a file (the document's own
/// mapping is level 1); the schemas need 5. The parser stops at the first
/// node beyond it.
pub(crate) const MAX_DEPTH: usize = 64;

/// The text of the file at `path`, for [`parse`]: at most a few bytes more
/// than [`MAX_FILE_BYTES`] are read, so that a huge file is rejected (by
/// [`check_limits`], located at the first byte beyond the limit) without
/// being read whole. The errors are `std::fs::read_to_string`'s.
pub(crate) fn read_source(path: &std::path::Path) -> std::io::Result<String> {
    use std::io::Read;
    // Up to 3 bytes past the first byte beyond the limit: a character
    // starting there is whole, so the text is valid UTF-8 up to it.
    let mut bytes = Vec::new();
    std::fs::File::open(path)?
        .take(MAX_FILE_BYTES as u64 + 4)
        .read_to_end(&mut bytes)?;
    let over = bytes.len() > MAX_FILE_BYTES;
    match String::from_utf8(bytes) {
        Ok(text) => Ok(text),
        Err(e) if over && e.utf8_error().valid_up_to() > MAX_FILE_BYTES => {
            let valid = e.utf8_error().valid_up_to();
            let mut bytes = e.into_bytes();
            bytes.truncate(valid);
            Ok(String::from_utf8(bytes).unwrap_or_default())
        }
        Err(_) => Err(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            "stream did not contain valid UTF-8",
        )),
    }
}

/// Rejects, with a located error in `cx`, a `source` larger than
/// [`MAX_FILE_BYTES`] before anything of it is parsed; `true` if it is within
/// the limits. (Nesting deeper than [`MAX_DEPTH`] is rejected by [`parse`] as
/// soon as the parser reaches it.) [`parse`] calls it first; a loader that
/// reads a file itself should read it with [`read_source`].
pub(crate) fn check_limits(cx: &mut Cx, source: &str) -> bool {
    if source.len() <= MAX_FILE_BYTES {
        return true;
    }
    // The first character beyond the limit.
    let at = (MAX_FILE_BYTES..source.len())
        .find(|&k| source.is_char_boundary(k))
        .unwrap_or(source.len());
    let before = &source[..at];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    cx.error(
        Loc { line, column, width: 1 },
        "",
        format!(
            "the file is larger than {} bytes (1 MiB), the most symdyn reads (the limit is reached here); robot, \
             pair and scenario files are a few KiB: is this the file meant?",
            MAX_FILE_BYTES
        ),
    );
    false
}

/// The located tree of `source`; `None`, with the error in `cx`, for a file
/// over the limits ([`check_limits`]), a syntax error or an empty document
/// (reported with the message `empty`).
pub(crate) fn parse(cx: &mut Cx, source: &str, empty: &str) -> Option<Node> {
    if !check_limits(cx, source) {
        return None;
    }
    // Duplicate keys and non-finite numbers reach the schema walker, which
    // reports them with every other problem instead of stopping the parse.
    let mut options = serde_saphyr::Options::default();
    let mut budget = serde_saphyr::Budget::default();
    budget.max_depth = MAX_DEPTH;
    options.budget = Some(budget);
    options.duplicate_keys = serde_saphyr::DuplicateKeyPolicy::PassThrough;
    options.non_finite_float_policy = serde_saphyr::NonFiniteFloatPolicy::PassThrough;
    // YAML 1.2 booleans (true, false) only: `task: [x, y]` means the string y.
    options.strict_booleans = true;
    options.with_snippet = false;
    match serde_saphyr::from_str_with_options(source, options) {
        Ok(Some(root)) => Some(root),
        Ok(None) => {
            cx.error(
                Loc {
                    line: 1,
                    column: 1,
                    width: 1,
                },
                "",
                empty,
            );
            None
        }
        Err(e) => {
            let loc = e.location().map(|l| Loc {
                line: l.line() as usize,
                column: l.column() as usize,
                width: 1,
            });
            let message = match &e {
                serde_saphyr::Error::Budget {
                    breach: serde_saphyr::budget::BudgetBreach::Depth { .. },
                    ..
                } => format!(
                    "lists and mappings nested more than {MAX_DEPTH} levels deep, the most symdyn reads (the \
                     limit is passed here); robot, pair and scenario files nest a few levels"
                ),
                serde_saphyr::Error::Budget { breach, .. } => {
                    format!("the document is larger than the YAML parser's budget allows ({breach:?})")
                }
                _ => format!("YAML syntax error: {}", syntax_message(&e)),
            };
            cx.error(loc.unwrap_or_default(), "", message);
            None
        }
    }
}

/// The parser's message without its own location prefix or snippet.
fn syntax_message(e: &serde_saphyr::Error) -> String {
    let text = e.to_string();
    let first = text.lines().next().unwrap_or("").trim();
    let first = first.strip_prefix("error:").unwrap_or(first).trim();
    // "line 6 column 11: invalid floating point" -> "invalid floating point"
    let first = match first.split_once(": ") {
        Some((head, rest)) if head.starts_with("line ") => rest,
        _ => first,
    };
    // "... at line 4, column 11" -> "..."
    match first.rfind(" at line ") {
        Some(k) => first[..k].to_string(),
        None => first.to_string(),
    }
}

fn robot(cx: &mut Cx, root: &Node) -> Option<Robot> {
    let top = cx.map(root, "", TOP_FIELDS)?;
    let name = top
        .required(cx, "name", "a Rust identifier (the generated module's name)")
        .and_then(|n| cx.identifier(n, "name"));
    let description = match top.get("description") {
        Some(n) => cx.string(n, "description", "free text").map(str::to_string),
        None => Some(String::new()),
    };
    let convention = top.required(cx, "convention", "standard or modified").and_then(|n| {
        cx.keyword(
            n,
            "convention",
            &[("standard", Convention::Standard), ("modified", Convention::Modified)],
        )
    });
    let unit = match top.get("angle_unit") {
        Some(n) => cx.keyword(n, "angle_unit", &[("deg", AngleUnit::Deg), ("rad", AngleUnit::Rad)]),
        None => Some(AngleUnit::Deg),
    };
    // With an unreadable unit, go on in degrees to find the other errors.
    let unit_or_deg = unit.unwrap_or(AngleUnit::Deg);
    let gravity = match top.get("gravity") {
        Some(n) => cx.vector::<3>(n, "gravity"),
        None => Some(DEFAULT_GRAVITY),
    };
    let base = transform(cx, top.get("base"), "base", unit_or_deg);
    let tool = transform(cx, top.get("tool"), "tool", unit_or_deg);
    let joints = top
        .required(cx, "joints", "a list of joints from base to tip")
        .and_then(|n| joints(cx, n, unit_or_deg));
    let task = match top.get("task") {
        None => Some(None),
        Some(n) => task(cx, n, joints.as_ref().map(Vec::len)).map(Some),
    };
    Some(Robot {
        name: name?,
        description: description?,
        convention: convention?,
        gravity: gravity?,
        base: base?,
        tool: tool?,
        joints: joints?,
        task: task?,
        warnings: Vec::new(),
    })
    .filter(|_| unit.is_some())
}

/// `task: [x, y, rz]`: distinct components, at most as many as the joints
/// (when `dof` is known).
pub(crate) fn task(cx: &mut Cx, node: &Node, dof: Option<usize>) -> Option<Vec<TaskComponent>> {
    const ACCEPTED: &str = "a list of distinct components among x, y, z, rx, ry, rz";
    let Value::Seq(items) = &node.value else {
        cx.error(
            node.loc,
            "task",
            format!("expected {ACCEPTED}, found {}", node.value.kind()),
        );
        return None;
    };
    let choices: Vec<(&str, TaskComponent)> = TaskComponent::ALL.iter().map(|c| (c.name(), *c)).collect();
    let mut out: Vec<TaskComponent> = Vec::new();
    let mut ok = true;
    for (k, item) in items.iter().enumerate() {
        let field = format!("task[{k}]");
        match cx.keyword(item, &field, &choices) {
            Some(c) if out.contains(&c) => {
                cx.error(item.loc, &field, format!("`{}` is given twice; {ACCEPTED}", c.name()));
                ok = false;
            }
            Some(c) => out.push(c),
            None => ok = false,
        }
    }
    if items.is_empty() {
        cx.error(node.loc, "task", format!("the task is empty; expected {ACCEPTED}"));
        ok = false;
    }
    if let Some(n) = dof
        && out.len() > n
    {
        cx.error(
            node.loc,
            "task",
            format!(
                "{} components for an arm with {n} joint{}; a task has at most as many components as joints",
                out.len(),
                if n == 1 { "" } else { "s" }
            ),
        );
        ok = false;
    }
    out.sort();
    ok.then_some(out)
}

fn transform(cx: &mut Cx, node: Option<&Node>, path: &str, unit: AngleUnit) -> Option<Transform> {
    let Some(node) = node else {
        return Some(Transform::IDENTITY);
    };
    let map = cx.map(node, path, TRANSFORM_FIELDS)?;
    let xyz = match map.get("xyz") {
        Some(n) => cx.vector::<3>(n, &map.field("xyz")),
        None => Some([0.0; 3]),
    };
    let rpy = match map.get("rpy") {
        Some(n) => cx.vector::<3>(n, &map.field("rpy")).map(|r| r.map(|x| unit.angle(x))),
        None => Some([Angle::ZERO; 3]),
    };
    Some(Transform { xyz: xyz?, rpy: rpy? })
}

fn joints(cx: &mut Cx, node: &Node, unit: AngleUnit) -> Option<Vec<Joint>> {
    let Value::Seq(items) = &node.value else {
        cx.error(
            node.loc,
            "joints",
            format!("expected a list of joints, found {}", node.value.kind()),
        );
        return None;
    };
    if items.is_empty() {
        cx.error(
            node.loc,
            "joints",
            "the joint list is empty; a robot needs at least one joint",
        );
        return None;
    }
    let mut out = Vec::new();
    let mut names: Vec<(String, usize)> = Vec::new();
    let mut ok = true;
    for (i, item) in items.iter().enumerate() {
        let path = format!("joints[{i}]");
        let (joint, name) = joint(cx, item, &path, unit);
        // Names are checked even when the rest of the joint is invalid.
        if let Some((name, loc)) = name {
            if let Some((_, first)) = names.iter().find(|(n, _)| *n == name) {
                cx.error(
                    loc,
                    &format!("{path}.name"),
                    format!("duplicate joint name `{name}` (already used by joints[{first}]); names must be unique"),
                );
                ok = false;
            }
            names.push((name, i));
        }
        match joint {
            Some(j) => out.push(j),
            None => ok = false,
        }
    }
    ok.then_some(out)
}

/// The joint, and its name with the name's position (when the name is valid).
type NamedJoint = (Option<Joint>, Option<(String, Loc)>);

fn joint(cx: &mut Cx, node: &Node, path: &str, unit: AngleUnit) -> NamedJoint {
    let Some(map) = cx.map(node, path, JOINT_FIELDS) else {
        return (None, None);
    };
    let name_node = map.required(cx, "name", "a Rust identifier");
    let name = name_node.and_then(|n| cx.identifier(n, &map.field("name")));
    let named = name.clone().zip(name_node.map(|n| n.loc));
    let kind = map.required(cx, "type", "revolute or prismatic").and_then(|n| {
        cx.keyword(
            n,
            &map.field("type"),
            &[("revolute", JointKind::Revolute), ("prismatic", JointKind::Prismatic)],
        )
    });
    let num = |cx: &mut Cx, f: &str, what: &str| map.required(cx, f, what).and_then(|n| cx.number(n, &map.field(f)));
    let a = num(cx, "a", "the link length a (m)");
    let alpha = num(cx, "alpha", "the twist alpha").map(|x| unit.angle(x));
    let d = num(cx, "d", "the joint offset d (m)");
    let theta = num(cx, "theta", "the joint angle theta").map(|x| unit.angle(x));
    let limits = match map.get("limits") {
        None => Some(None),
        Some(n) => cx.vector::<2>(n, &map.field("limits")).and_then(|[lo, hi]| {
            if lo < hi {
                let to_si = |x| match kind {
                    Some(JointKind::Prismatic) => x,
                    _ => unit.to_rad(x),
                };
                Some(Some([to_si(lo), to_si(hi)]))
            } else {
                cx.error(
                    n.loc,
                    &map.field("limits"),
                    format!("limits out of order: [{lo}, {hi}]; expected [lower, upper] with lower < upper"),
                );
                None
            }
        }),
    };
    let viscous = match map.get("viscous") {
        None => Some(0.0),
        Some(n) => cx.number(n, &map.field("viscous")).and_then(|b| {
            if b >= 0.0 {
                Some(b)
            } else {
                cx.error(
                    n.loc,
                    &map.field("viscous"),
                    format!("negative viscous friction {b}; expected a coefficient >= 0 (N m s/rad or N s/m)"),
                );
                None
            }
        }),
    };
    let link = map
        .required(cx, "link", "the link's inertials (mass, com, inertia)")
        .and_then(|n| link(cx, n, &map.field("link")));
    let joint = (|| {
        Some(Joint {
            name: name?,
            kind: kind?,
            a: a?,
            alpha: alpha?,
            d: d?,
            theta: theta?,
            limits: limits?,
            viscous: viscous?,
            link: link?,
        })
    })();
    (joint, named)
}

fn link(cx: &mut Cx, node: &Node, path: &str) -> Option<Inertial> {
    let map = cx.map(node, path, LINK_FIELDS)?;
    let mass = map
        .required(cx, "mass", "the link mass (kg), a number >= 0")
        .and_then(|n| {
            let m = cx.number(n, &map.field("mass"))?;
            if m < 0.0 {
                cx.error(
                    n.loc,
                    &map.field("mass"),
                    format!("negative mass {m}; expected a mass >= 0 (kg)"),
                );
                return None;
            }
            Some(m)
        });
    let com = match map.get("com") {
        Some(n) => cx.vector::<3>(n, &map.field("com")),
        None => Some([0.0; 3]),
    };
    let inertia = match map.get("inertia") {
        None => Some([[0.0; 3]; 3]),
        Some(n) => inertia(cx, n, &map.field("inertia")),
    };
    Some(Inertial {
        mass: mass?,
        com: com?,
        inertia: inertia?,
    })
}

fn inertia(cx: &mut Cx, node: &Node, path: &str) -> Option<[[f64; 3]; 3]> {
    let map = cx.map(node, path, INERTIA_FIELDS)?;
    let value = |cx: &mut Cx, f: &str, required: bool| match map.get(f) {
        Some(n) => cx.number(n, &map.field(f)),
        None if required => {
            map.required(cx, f, "a number (kg m^2)");
            None
        }
        None => Some(0.0),
    };
    let xx = value(cx, "xx", true);
    let yy = value(cx, "yy", true);
    let zz = value(cx, "zz", true);
    let xy = value(cx, "xy", false);
    let xz = value(cx, "xz", false);
    let yz = value(cx, "yz", false);
    let (xx, yy, zz, xy, xz, yz) = (xx?, yy?, zz?, xy?, xz?, yz?);
    let m = [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]];
    match validate::inertia(&m) {
        Err(why) => {
            cx.error(map.loc, path, why);
            None
        }
        Ok(Some(warning)) => {
            cx.warn(map.loc, path, warning);
            Some(m)
        }
        Ok(None) => Some(m),
    }
}
