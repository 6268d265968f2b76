//! Reading a URDF file into a [`Robot`]: the rules are in the parent module's
//! docs ([`super`]). Every problem is located (file, line, column, the
//! element and attribute); nothing is returned unless the whole chain is valid.

use std::collections::{BTreeMap, BTreeSet};

use roxmltree::{Document, Node, ParsingOptions};

use super::{AXIS_SNAP, LENGTH_SNAP, matrix_rpy, rpy_matrix, snap_angle};
use crate::error::LoadError;
use crate::model::yaml::{Cx, Loc, MAX_MAGNITUDE, check_limits};
use crate::model::{Angle, Convention, Inertial, Joint, JointKind, Robot, Transform, validate};
use crate::spatial::Vec3;
use crate::spatial::geometry::{EPS, Line, closest_points, normalize, parallel, project, snap_unit};

type Mat = [[f64; 3]; 3];

/// The most XML nodes a URDF may hold (the shipped ones hold a few hundred).
const MAX_NODES: u32 = 200_000;

/// The most `<joint>` elements a URDF may hold (a whole humanoid has under a
/// hundred); bounds the time the tree's checks take.
const MAX_JOINTS: usize = 2_000;

/// Parses `source` (named `file` in messages) as URDF and builds the serial
/// chain from the root link to `tip` (default: the rule in [`super`]).
pub(crate) fn load(source: &str, file: &str, tip: Option<&str>) -> Result<Robot, LoadError> {
    let mut cx = Cx::new(source, file);
    if !check_limits(&mut cx, source) {
        return Err(LoadError::Invalid(cx.diags));
    }
    let options = ParsingOptions {
        allow_dtd: false,
        nodes_limit: MAX_NODES,
        ..ParsingOptions::default()
    };
    let doc = match Document::parse_with_options(source, options) {
        Ok(doc) => doc,
        Err(e) => {
            let pos = e.pos();
            let message = e.to_string();
            // roxmltree appends " at L:C"; the position is the headline's.
            let message = message
                .rsplit_once(" at ")
                .map_or(message.as_str(), |(m, _)| m)
                .to_string();
            cx.error(
                Loc {
                    line: pos.row as usize,
                    column: pos.col as usize,
                    width: 1,
                },
                "",
                format!("XML syntax error: {message}"),
            );
            return Err(LoadError::Invalid(cx.diags));
        }
    };
    let mut r = Reader { doc: &doc, cx, file };
    let robot = r.robot(tip);
    let mut cx = r.cx;
    cx.diags.sort_by_key(|d| (d.line, d.column));
    match robot {
        Some(robot) if !cx.has_errors() => Ok(Robot {
            warnings: cx.diags,
            ..robot
        }),
        _ => Err(LoadError::Invalid(cx.diags)),
    }
}

struct Reader<'d, 's> {
    doc: &'d Document<'s>,
    cx: Cx<'s>,
    file: &'s str,
}

/// A rigid transform: `p' = r p + t`.
#[derive(Clone, Copy, Debug)]
struct Frame {
    r: Mat,
    t: [f64; 3],
}

impl Frame {
    const IDENTITY: Frame = Frame {
        r: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        t: [0.0; 3],
    };

    fn then(&self, child: &Frame) -> Frame {
        Frame {
            r: mat_mul(&self.r, &child.r),
            t: add(self.t, mat_vec(&self.r, child.t)),
        }
    }
}

/// One `<link>`.
struct UrdfLink {
    /// Mass, centre of mass and inertia about it, all in the link's frame.
    inertial: Option<Inertial>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Type {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    Floating,
    Planar,
}

/// One `<joint>`.
struct UrdfJoint<'d, 's> {
    node: Node<'d, 's>,
    name: String,
    kind: Type,
    parent: String,
    child: String,
    origin: Frame,
    axis: [f64; 3],
    limits: Option<[f64; 2]>,
    damping: f64,
    mimic: Option<Node<'d, 's>>,
}

impl UrdfJoint<'_, '_> {
    fn movable(&self) -> bool {
        self.kind != Type::Fixed
    }
}

/// A body of the chain at q = 0: the merged links, each as mass, centre of
/// mass and inertia about it, in root coordinates.
#[derive(Clone, Debug, Default)]
struct Body {
    parts: Vec<(f64, [f64; 3], Mat)>,
}

impl Body {
    fn add(&mut self, inertial: &Inertial, pose: &Frame) {
        let c = add(pose.t, mat_vec(&pose.r, inertial.com));
        let i = mat_mul(&mat_mul(&pose.r, &inertial.inertia), &transpose(&pose.r));
        self.parts.push((inertial.mass, c, i));
    }

    /// The inertial in the frame `frame` (a pose in root coordinates): the
    /// parts combined about their joint centre of mass (parallel-axis
    /// theorem); a body of one massive part keeps its numbers unrounded.
    fn in_frame(&self, frame: &Frame) -> Inertial {
        let mass: f64 = self.parts.iter().map(|p| p.0).sum();
        let massive: Vec<&(f64, [f64; 3], Mat)> = self.parts.iter().filter(|p| p.0 > 0.0).collect();
        let c = match massive.as_slice() {
            [] => frame.t,
            [one] => one.1,
            many => scale(
                many.iter().fold([0.0; 3], |acc, p| add(acc, scale(p.1, p.0))),
                1.0 / mass,
            ),
        };
        let mut i_com = [[0.0; 3]; 3];
        for (m, ck, ik) in &self.parts {
            i_com = mat_add(&i_com, ik);
            if *m > 0.0 && massive.len() > 1 {
                i_com = mat_add(&i_com, &steiner(*m, sub(*ck, c)));
            }
        }
        let rt = transpose(&frame.r);
        let mut inertia = mat_mul(&mat_mul(&rt, &i_com), &frame.r);
        // Symmetric by construction up to rounding; make it exactly so.
        for a in 0..3 {
            for b in a + 1..3 {
                let m = 0.5 * (inertia[a][b] + inertia[b][a]);
                inertia[a][b] = m;
                inertia[b][a] = m;
            }
        }
        Inertial {
            mass,
            com: mat_vec(&rt, sub(c, frame.t)),
            inertia,
        }
    }
}

/// `m (|c|^2 E - c c^T)`: the inertia of a point mass at `c` about the origin.
fn steiner(m: f64, c: [f64; 3]) -> Mat {
    let cc = dot(c, c);
    let mut out = [[0.0; 3]; 3];
    for a in 0..3 {
        for b in 0..3 {
            out[a][b] = m * (if a == b { cc } else { 0.0 } - c[a] * c[b]);
        }
    }
    out
}

impl<'d, 's> Reader<'d, 's> {
    fn loc(&self, range: std::ops::Range<usize>) -> Loc {
        let pos = self.doc.text_pos_at(range.start);
        let text = &self.doc.input_text()[range.clone()];
        Loc {
            line: pos.row as usize,
            column: pos.col as usize,
            width: text.lines().next().map_or(1, |l| l.chars().count().max(1)),
        }
    }

    /// The location of an element's start tag name (`<joint`).
    fn at(&self, node: Node) -> Loc {
        let start = node.range().start;
        let name = node.tag_name().name();
        Loc {
            width: name.len() + 1,
            ..self.loc(start..start + name.len() + 1)
        }
    }

    /// A field path for messages: `joint[elbow]/origin@xyz`.
    fn field(&self, node: Node, attribute: &str) -> String {
        let mut parts = Vec::new();
        let mut n = Some(node);
        while let Some(e) = n {
            if !e.is_element() || e.tag_name().name() == "robot" {
                break;
            }
            let tag = e.tag_name().name();
            parts.push(match e.attribute("name") {
                Some(name) if matches!(tag, "link" | "joint") => format!("{tag}[{name}]"),
                _ => tag.to_string(),
            });
            n = e.parent();
        }
        parts.reverse();
        let mut f = parts.join("/");
        if !attribute.is_empty() {
            f.push('@');
            f.push_str(attribute);
        }
        f
    }

    fn error_at_attribute(&mut self, node: Node, attribute: &str, message: String) {
        let loc = match node.attribute_node(attribute) {
            Some(a) => self.loc(a.range_value()),
            None => self.at(node),
        };
        let field = self.field(node, attribute);
        self.cx.error(loc, &field, message);
    }

    /// A required attribute's text.
    fn required(&mut self, node: Node<'d, 's>, attribute: &str, expected: &str) -> Option<&'d str> {
        match node.attribute(attribute) {
            Some(v) => Some(v),
            None => {
                let tag = node.tag_name().name();
                let loc = self.at(node);
                let field = self.field(node, attribute);
                self.cx.error(
                    loc,
                    &field,
                    format!("missing attribute `{attribute}` in <{tag}>; expected {expected}"),
                );
                None
            }
        }
    }

    /// The numbers of an attribute's value (`count` of them, whitespace separated).
    fn numbers(&mut self, node: Node, attribute: &str, count: usize, what: &str) -> Option<Vec<f64>> {
        let text = node.attribute(attribute)?;
        let words: Vec<&str> = text.split_whitespace().collect();
        let expected = if count == 1 {
            format!("expected {what}, a number")
        } else {
            format!("expected {what}, {count} numbers separated by spaces")
        };
        if words.len() != count {
            self.error_at_attribute(
                node,
                attribute,
                format!("\"{text}\" holds {} values; {expected}", words.len()),
            );
            return None;
        }
        let mut out = Vec::with_capacity(count);
        for w in words {
            match w.parse::<f64>() {
                Ok(x) if x.is_finite() && x.abs() <= MAX_MAGNITUDE => out.push(x),
                Ok(x) if x.is_finite() => {
                    self.error_at_attribute(
                        node,
                        attribute,
                        format!(
                            "{w} is larger in magnitude than {MAX_MAGNITUDE:e} (larger ones overflow the \
                             generated code's folded arithmetic); {expected}"
                        ),
                    );
                    return None;
                }
                Ok(_) => {
                    self.error_at_attribute(node, attribute, format!("`{w}` is not finite; {expected}"));
                    return None;
                }
                Err(_) => {
                    self.error_at_attribute(node, attribute, format!("`{w}` is not a number; {expected}"));
                    return None;
                }
            }
        }
        Some(out)
    }

    /// An optional attribute of one number, `default` when absent.
    fn number_or(&mut self, node: Node, attribute: &str, default: f64, what: &str) -> Option<f64> {
        if node.attribute(attribute).is_none() {
            return Some(default);
        }
        self.numbers(node, attribute, 1, what).map(|v| v[0])
    }

    /// A required attribute of one number.
    fn number(&mut self, node: Node<'d, 's>, attribute: &str, what: &str) -> Option<f64> {
        self.required(node, attribute, &format!("{what}, a number"))?;
        self.numbers(node, attribute, 1, what).map(|v| v[0])
    }

    /// `<origin xyz rpy>` (both optional, default 0), snapped (rules 1 and 3).
    fn origin(&mut self, parent: Node, snap: bool) -> Option<Frame> {
        let Some(node) = child(parent, "origin") else {
            return Some(Frame::IDENTITY);
        };
        let xyz = match node.attribute("xyz") {
            None => Some(vec![0.0; 3]),
            Some(_) => self.numbers(node, "xyz", 3, "the translation x y z (m)"),
        };
        let rpy = match node.attribute("rpy") {
            None => Some(vec![0.0; 3]),
            Some(_) => self.numbers(node, "rpy", 3, "the rotation roll pitch yaw (rad)"),
        };
        let (xyz, rpy) = (xyz?, rpy?);
        let mut t = [xyz[0], xyz[1], xyz[2]];
        let mut angles = [rpy[0], rpy[1], rpy[2]];
        if snap {
            t = t.map(|x| if x.abs() <= LENGTH_SNAP { 0.0 } else { x });
            angles = angles.map(snap_angle);
        }
        Some(Frame {
            r: rpy_matrix(angles),
            t,
        })
    }

    fn link(&mut self, node: Node<'d, 's>) -> Option<UrdfLink> {
        let Some(inertial) = child(node, "inertial") else {
            return Some(UrdfLink { inertial: None });
        };
        let origin = self.origin(inertial, false);
        let mass = match child(inertial, "mass") {
            Some(m) => self.number(m, "value", "the mass (kg)").and_then(|v| {
                if v < 0.0 {
                    self.error_at_attribute(
                        m,
                        "value",
                        format!("negative mass {v}; expected a mass of 0 kg or more"),
                    );
                    None
                } else {
                    Some(v)
                }
            }),
            None => {
                let loc = self.at(inertial);
                let field = self.field(inertial, "");
                self.cx.error(
                    loc,
                    &field,
                    "missing element <mass value=\"...\"/> in <inertial>; expected the link's mass (kg)",
                );
                None
            }
        };
        let inertia = match child(inertial, "inertia") {
            Some(i) => {
                let mut v = [0.0; 6];
                let mut ok = true;
                for (k, a) in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"].iter().enumerate() {
                    match self.number(i, a, "an entry of the inertia matrix about the centre of mass (kg m^2)") {
                        Some(x) => v[k] = x,
                        None => ok = false,
                    }
                }
                if !ok {
                    return None;
                }
                let m = [[v[0], v[1], v[2]], [v[1], v[3], v[4]], [v[2], v[4], v[5]]];
                match validate::inertia(&m) {
                    Err(message) => {
                        let loc = self.at(i);
                        let field = self.field(i, "");
                        self.cx.error(loc, &field, message);
                        return None;
                    }
                    Ok(Some(warning)) => {
                        let loc = self.at(i);
                        let field = self.field(i, "");
                        self.cx.warn(loc, &field, warning);
                    }
                    Ok(None) => {}
                }
                Some(m)
            }
            None => {
                let loc = self.at(inertial);
                let field = self.field(inertial, "");
                self.cx.error(
                    loc,
                    &field,
                    "missing element <inertia ixx=... iyy=... izz=... ixy=... ixz=... iyz=.../> in <inertial>; \
                     expected the inertia about the centre of mass (kg m^2)",
                );
                None
            }
        };
        let (origin, mass, inertia) = (origin?, mass?, inertia?);
        // The inertia is given in the inertial frame (origin rotated by rpy);
        // in the link frame it is R I R^T about the same centre of mass.
        let inertia = mat_mul(&mat_mul(&origin.r, &inertia), &transpose(&origin.r));
        Some(UrdfLink {
            inertial: Some(Inertial {
                mass,
                com: origin.t,
                inertia,
            }),
        })
    }

    fn joint(&mut self, node: Node<'d, 's>) -> Option<UrdfJoint<'d, 's>> {
        let name = self.required(node, "name", "the joint's name");
        let kind = self
            .required(
                node,
                "type",
                "revolute, continuous, prismatic, fixed, floating or planar",
            )
            .and_then(|t| match t {
                "revolute" => Some(Type::Revolute),
                "continuous" => Some(Type::Continuous),
                "prismatic" => Some(Type::Prismatic),
                "fixed" => Some(Type::Fixed),
                "floating" => Some(Type::Floating),
                "planar" => Some(Type::Planar),
                other => {
                    self.error_at_attribute(
                        node,
                        "type",
                        format!(
                            "unknown joint type `{other}`; expected revolute, continuous, prismatic, fixed, \
                             floating or planar"
                        ),
                    );
                    None
                }
            });
        let link_of = |r: &mut Self, tag: &str| -> Option<String> {
            match child(node, tag) {
                Some(e) => r
                    .required(e, "link", &format!("the name of the {tag} link"))
                    .map(str::to_string),
                None => {
                    let loc = r.at(node);
                    let field = r.field(node, "");
                    r.cx.error(
                        loc,
                        &field,
                        format!("missing element <{tag} link=\"...\"/> in <joint>; expected the {tag} link's name"),
                    );
                    None
                }
            }
        };
        let parent = link_of(self, "parent");
        let child_link = link_of(self, "child");
        let origin = self.origin(node, true);
        let axis = match child(node, "axis") {
            // URDF ignores the axis of a fixed or floating joint (published
            // files write a zero one there, e.g. example-robot-data's Kinova).
            _ if matches!(kind, Some(Type::Fixed | Type::Floating)) => Some([1.0, 0.0, 0.0]),
            None => Some([1.0, 0.0, 0.0]),
            Some(a) => self
                .required(a, "xyz", "the axis direction x y z")
                .and_then(|_| self.numbers(a, "xyz", 3, "the axis direction x y z"))
                .and_then(|v| {
                    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                    if n == 0.0 || !n.is_finite() {
                        self.error_at_attribute(
                            a,
                            "xyz",
                            "the axis is the zero vector; expected a direction (it is normalized)".to_string(),
                        );
                        return None;
                    }
                    // Rule 2: normalize, snap components near 0, normalize again.
                    let v = [v[0] / n, v[1] / n, v[2] / n].map(|c| if c.abs() <= AXIS_SNAP { 0.0 } else { c });
                    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                    Some(v.map(|c| c / n).map(|c| {
                        if (c.abs() - 1.0).abs() <= f64::EPSILON {
                            c.signum()
                        } else {
                            c
                        }
                    }))
                }),
        };
        let limits = match child(node, "limit") {
            None => Some(None),
            Some(l) => {
                let lower = self.number_or(l, "lower", 0.0, "the lower limit (rad or m)");
                let upper = self.number_or(l, "upper", 0.0, "the upper limit (rad or m)");
                match (lower, upper) {
                    (Some(lo), Some(hi)) if lo > hi => {
                        self.error_at_attribute(
                            l,
                            "upper",
                            format!("upper limit {hi} is below the lower limit {lo}; expected lower <= upper"),
                        );
                        None
                    }
                    (Some(lo), Some(hi)) => Some(Some([lo, hi])),
                    _ => None,
                }
            }
        };
        let damping = match child(node, "dynamics") {
            None => Some(0.0),
            Some(d) => {
                let damping = self.number_or(d, "damping", 0.0, "the viscous damping (N m s/rad or N s/m)");
                let friction = self.number_or(d, "friction", 0.0, "the Coulomb friction");
                if let Some(f) = friction.filter(|&f| f != 0.0) {
                    let loc = self.loc(d.attribute_node("friction").expect("read above").range_value());
                    let field = self.field(d, "friction");
                    self.cx.warn(
                        loc,
                        &field,
                        format!("Coulomb friction {f} is ignored (symdyn models viscous friction, `damping`, only)"),
                    );
                }
                match damping {
                    Some(b) if b < 0.0 => {
                        self.error_at_attribute(
                            d,
                            "damping",
                            format!("negative damping {b}; expected a viscous coefficient of 0 or more"),
                        );
                        None
                    }
                    other => other,
                }
            }
        };
        Some(UrdfJoint {
            node,
            name: name?.to_string(),
            kind: kind?,
            parent: parent?,
            child: child_link?,
            origin: origin?,
            axis: axis?,
            limits: limits?,
            damping: damping?,
            mimic: child(node, "mimic"),
        })
    }

    fn robot(&mut self, tip: Option<&str>) -> Option<Robot> {
        let root = self.doc.root_element();
        if root.tag_name().name() != "robot" {
            let loc = self.at(root);
            let tag = root.tag_name().name().to_string();
            self.cx.error(
                loc,
                "",
                format!("the root element is <{tag}>; expected <robot name=\"...\">, a URDF robot description"),
            );
            return None;
        }
        let name = self.required(
            root,
            "name",
            "the robot's name (a Rust identifier: the generated module's name)",
        );
        if let Some(n) = name
            && let Err(message) = validate::identifier(n)
        {
            self.error_at_attribute(
                root,
                "name",
                format!("{message} (the robot's name names the generated module)"),
            );
        }
        // Links and joints, each read whole (every problem reported).
        let mut links: BTreeMap<String, UrdfLink> = BTreeMap::new();
        let mut joints: Vec<UrdfJoint> = Vec::new();
        for node in root.children().filter(Node::is_element) {
            match node.tag_name().name() {
                "link" => {
                    let Some(link_name) = self.required(node, "name", "the link's name") else {
                        continue;
                    };
                    if links.contains_key(link_name) {
                        self.error_at_attribute(
                            node,
                            "name",
                            format!("a second link named `{link_name}`; expected link names to differ"),
                        );
                        continue;
                    }
                    if let Some(link) = self.link(node) {
                        links.insert(link_name.to_string(), link);
                    }
                }
                "joint" => {
                    if let Some(j) = self.joint(node) {
                        if joints.iter().any(|o| o.name == j.name) {
                            self.error_at_attribute(
                                node,
                                "name",
                                format!("a second joint named `{}`; expected joint names to differ", j.name),
                            );
                            continue;
                        }
                        joints.push(j);
                    }
                }
                _ => {}
            }
        }
        if self.cx.has_errors() {
            return None;
        }
        if joints.len() > MAX_JOINTS {
            let loc = self.at(joints[MAX_JOINTS].node);
            self.cx.error(
                loc,
                "joint",
                format!(
                    "{} joints, more than the {MAX_JOINTS} symdyn reads from a URDF (the limit is reached here); \
                     expected a robot arm's description",
                    joints.len()
                ),
            );
            return None;
        }
        // The tree: every joint's links exist; a link has at most one parent joint.
        let mut parent_joint: BTreeMap<&str, usize> = BTreeMap::new();
        for (k, j) in joints.iter().enumerate() {
            for (tag, l) in [("parent", &j.parent), ("child", &j.child)] {
                if !links.contains_key(l.as_str()) {
                    let e = child(j.node, tag).expect("read above");
                    self.error_at_attribute(
                        e,
                        "link",
                        format!("no link named `{l}`; expected the name of a <link> of this file"),
                    );
                }
            }
            if let Some(&other) = parent_joint.get(j.child.as_str()) {
                let e = child(j.node, "child").expect("read above");
                self.error_at_attribute(
                    e,
                    "link",
                    format!(
                        "link `{}` is already the child of joint `{}`; a URDF is a tree (each link has at most \
                         one parent joint, no loops)",
                        j.child, joints[other].name
                    ),
                );
            } else {
                parent_joint.insert(j.child.as_str(), k);
            }
        }
        if self.cx.has_errors() {
            return None;
        }
        let roots: Vec<&str> = links
            .keys()
            .map(String::as_str)
            .filter(|l| !parent_joint.contains_key(l))
            .collect();
        if roots.len() != 1 {
            let loc = self.at(root);
            let message = if roots.is_empty() {
                "every link is some joint's child (a loop); expected one root link".to_string()
            } else {
                format!(
                    "{} links are no joint's child ({}); expected one root link, all others connected to it by \
                     joints",
                    roots.len(),
                    roots.join(", ")
                )
            };
            self.cx.error(loc, "robot", message);
            return None;
        }
        let root_link = roots[0];
        // Path of joints from the root to a link (None if a loop cuts it off).
        let path_to = |link: &str| -> Option<Vec<usize>> {
            let mut path = Vec::new();
            let mut at = link;
            while let Some(&k) = parent_joint.get(at) {
                if path.len() > joints.len() {
                    return None;
                }
                path.push(k);
                at = joints[k].parent.as_str();
            }
            path.reverse();
            Some(path)
        };
        for (k, j) in joints.iter().enumerate() {
            if path_to(&j.child).is_none() {
                let loc = self.at(j.node);
                let field = self.field(j.node, "");
                self.cx.error(
                    loc,
                    &field,
                    format!(
                        "joint `{}` is on a loop of joints not connected to the root link `{root_link}`; a URDF \
                         is a tree",
                        joints[k].name
                    ),
                );
                return None;
            }
        }
        // The tip.
        let tip_link = match tip {
            Some(t) => {
                if !links.contains_key(t) {
                    let loc = self.at(root);
                    let names: Vec<&str> = links.keys().map(String::as_str).collect();
                    self.cx.error(
                        loc,
                        "tip",
                        format!(
                            "the tip `{t}` is no link of this file; expected one of {}",
                            names.join(", ")
                        ),
                    );
                    return None;
                }
                t.to_string()
            }
            None => self.default_tip(&joints, &path_to)?,
        };
        let chain = path_to(&tip_link).expect("checked above");
        let movable: Vec<usize> = chain.iter().copied().filter(|&k| joints[k].movable()).collect();
        if movable.is_empty() {
            let loc = self.at(root);
            self.cx.error(
                loc,
                "tip",
                format!(
                    "no movable joint between the root link `{root_link}` and the tip `{tip_link}`; expected a \
                     chain with at least one revolute, continuous or prismatic joint"
                ),
            );
            return None;
        }
        for &k in &movable {
            let j = &joints[k];
            if let Some(m) = j.mimic {
                let loc = self.at(m);
                let field = self.field(m, "");
                self.cx.error(
                    loc,
                    &field,
                    format!(
                        "joint `{}` on the chain mimics another joint; symdyn's joints are independent (expected \
                         no <mimic> on the joints from the root to the tip)",
                        j.name
                    ),
                );
            }
            if matches!(j.kind, Type::Floating | Type::Planar) {
                let kind = if j.kind == Type::Floating { "floating" } else { "planar" };
                self.error_at_attribute(
                    j.node,
                    "type",
                    format!(
                        "joint `{}` on the chain is {kind}; expected revolute, continuous, prismatic or fixed (a \
                         serial arm's joints have one degree of freedom)",
                        j.name
                    ),
                );
            }
            if let Err(message) = validate::identifier(&j.name) {
                self.error_at_attribute(
                    j.node,
                    "name",
                    format!("{message} (the joint's name names its variable in the generated code)"),
                );
            }
        }
        if self.cx.has_errors() {
            return None;
        }
        // Poses of every link at q = 0 (joints locked at 0), in root coordinates.
        let mut pose: BTreeMap<&str, Frame> = BTreeMap::new();
        pose.insert(root_link, Frame::IDENTITY);
        let mut stack = vec![root_link];
        while let Some(l) = stack.pop() {
            let base = pose[l];
            for j in joints.iter().filter(|j| j.parent == l) {
                pose.insert(j.child.as_str(), base.then(&j.origin));
                stack.push(j.child.as_str());
            }
        }
        // Which body each link belongs to: the number of movable chain joints
        // above the chain link it hangs from (0: the base, ignored).
        let on_chain: BTreeSet<&str> = std::iter::once(root_link)
            .chain(chain.iter().map(|&k| joints[k].child.as_str()))
            .collect();
        let mut bodies = vec![Body::default(); movable.len() + 1];
        let mut locked: Vec<usize> = Vec::new();
        for (name, link) in &links {
            // Walk up to the chain.
            let mut at = name.as_str();
            while !on_chain.contains(at) {
                let k = parent_joint[at];
                if joints[k].movable() && !locked.contains(&k) {
                    locked.push(k);
                }
                at = joints[k].parent.as_str();
            }
            let path = path_to(at).expect("checked above");
            let body = path.iter().filter(|&&k| joints[k].movable()).count();
            if let Some(inertial) = &link.inertial {
                bodies[body].add(inertial, &pose[name.as_str()]);
            }
        }
        locked.sort_by_key(|&k| joints[k].node.range().start);
        for &k in &locked {
            let j = &joints[k];
            let loc = self.at(j.node);
            let field = self.field(j.node, "");
            let kind = match j.kind {
                Type::Revolute => "revolute",
                Type::Continuous => "continuous",
                Type::Prismatic => "prismatic",
                Type::Floating => "floating",
                Type::Planar => "planar",
                Type::Fixed => "fixed",
            };
            let mimic = if j.mimic.is_some() { ", a mimic joint," } else { "" };
            self.cx.warn(
                loc,
                &field,
                format!(
                    "joint `{}` ({kind}{mimic}) is off the chain from `{root_link}` to `{tip_link}`: locked at 0, \
                     its link `{}` merged rigidly into the link it hangs from",
                    j.name, j.child
                ),
            );
        }
        // The joint axes as lines at q = 0 (the joint frame is the child link's frame).
        let lines: Vec<Line> = movable
            .iter()
            .map(|&k| {
                let j = &joints[k];
                let f = pose[j.child.as_str()];
                Line {
                    point: v3(f.t),
                    dir: v3(mat_vec(&f.r, j.axis)),
                }
            })
            .collect();
        let hints: Vec<Vec3<f64>> = movable
            .iter()
            .map(|&k| {
                let r = pose[joints[k].child.as_str()].r;
                Vec3::new(r[0][0], r[1][0], r[2][0])
            })
            .collect();
        let tool = pose[tip_link.as_str()];
        let craig = CraigFrames::new(&lines, &hints, &tool);
        let mut robot_joints = Vec::with_capacity(movable.len());
        for (i, &k) in movable.iter().enumerate() {
            let j = &joints[k];
            let (kind, limits) = match j.kind {
                Type::Prismatic => (JointKind::Prismatic, j.limits),
                Type::Continuous => (JointKind::Revolute, None),
                _ => (JointKind::Revolute, j.limits),
            };
            let (a, alpha, d, theta) = craig.row(i);
            robot_joints.push(Joint {
                name: j.name.clone(),
                kind,
                a,
                alpha,
                d,
                theta,
                limits,
                viscous: j.damping,
                link: bodies[i + 1].in_frame(&craig.frames[i + 1]),
            });
        }
        let name = name?.to_string();
        let file = self.file;
        Some(Robot {
            description: format!(
                "imported from the URDF file {file} (robot `{name}`): the chain from link `{root_link}` to link \
                 `{tip_link}`, in Craig link frames found from its joint axes"
            ),
            name,
            convention: Convention::Modified,
            gravity: [0.0, 0.0, -9.81],
            base: transform(&craig.frames[0]),
            tool: transform(&craig.relative_tool()),
            joints: robot_joints,
            task: None,
            warnings: Vec::new(),
        })
    }

    /// The child link of the last movable joint, where the movable joints
    /// form one chain; an error naming the chains' ends otherwise.
    fn default_tip(&mut self, joints: &[UrdfJoint], path_to: &dyn Fn(&str) -> Option<Vec<usize>>) -> Option<String> {
        let movable: Vec<usize> = (0..joints.len()).filter(|&k| joints[k].movable()).collect();
        let paths: Vec<(usize, Vec<usize>)> = movable
            .iter()
            .map(|&k| (k, path_to(&joints[k].child).expect("checked")))
            .collect();
        // Ends: movable joints that no other movable joint lies below.
        let mut below = vec![false; joints.len()];
        for (k, path) in &paths {
            for &above in path.iter().filter(|&&a| a != *k) {
                below[above] = true;
            }
        }
        let ends: Vec<usize> = paths.iter().map(|(k, _)| *k).filter(|&k| !below[k]).collect();
        match ends.as_slice() {
            [k] => Some(joints[*k].child.clone()),
            [] => {
                let loc = self.at(self.doc.root_element());
                self.cx.error(
                    loc,
                    "tip",
                    "no movable joint in the file; expected a chain with at least one revolute, continuous or \
                     prismatic joint",
                );
                None
            }
            _ => {
                let names: Vec<String> = ends.iter().map(|&k| format!("`{}`", joints[k].child)).collect();
                let loc = self.at(self.doc.root_element());
                self.cx.error(
                    loc,
                    "tip",
                    format!(
                        "the movable joints form {} chains, ending at the links {}; name the tip link (`--tip \
                         LINK`, the Builder's `.tip(..)`, the macro's `tip = \"..\"`)",
                        ends.len(),
                        names.join(", ")
                    ),
                );
                None
            }
        }
    }
}

/// The first child element named `tag`.
fn child<'d, 's>(node: Node<'d, 's>, tag: &str) -> Option<Node<'d, 's>> {
    node.children().find(|c| c.is_element() && c.tag_name().name() == tag)
}

/// Craig's link frames for the axes `lines` (root coordinates, q = 0):
/// `frames[0]` is frame 0 (on axis 1), `frames[i]` frame i on axis i.
struct CraigFrames {
    frames: Vec<Frame>,
    /// Q_i: where the common normal from axis i-1 (frame 0's origin for
    /// axis 1) meets axis i.
    feet: Vec<[f64; 3]>,
    scale: f64,
    tool: Frame,
}

impl CraigFrames {
    /// `hints[i]`: the x axis of joint i's own link frame (its child link's
    /// frame at q = 0), which chooses the sign of x_i where the geometry
    /// leaves it free (a file written in Craig's frames keeps them).
    fn new(lines: &[Line], hints: &[Vec3<f64>], tool: &Frame) -> CraigFrames {
        let n = lines.len();
        let mut scale: f64 = 1.0;
        for l in lines {
            scale = scale.max(l.point.dot(l.point).sqrt());
        }
        scale = scale.max(dot(tool.t, tool.t).sqrt());
        let snap_len = |x: f64| if x.abs() <= EPS * scale { 0.0 } else { x };
        let snap_point = |p: Vec3<f64>| Vec3::new(snap_len(p.x), snap_len(p.y), snap_len(p.z));
        let unit = |v: Vec3<f64>| {
            let v = normalize(v);
            normalize(Vec3::new(snap_unit(v.x), snap_unit(v.y), snap_unit(v.z)))
        };
        let lines: Vec<Line> = lines
            .iter()
            .map(|l| Line {
                point: snap_point(l.point),
                dir: unit(l.dir),
            })
            .collect();
        // x perpendicular to z, from a preferred direction (or the next one).
        let perpendicular = |z: Vec3<f64>, preferred: [Vec3<f64>; 2]| {
            for p in preferred {
                let v = p - z * z.dot(p);
                if v.dot(v).sqrt() > 1e-6 {
                    return unit(v);
                }
            }
            unreachable!("two perpendicular directions cannot both be parallel to z")
        };
        // +-x, the sign agreeing with the hint, else with the previous x.
        let signed = |x: Vec3<f64>, hint: Vec3<f64>, prev: Vec3<f64>| {
            for h in [hint, prev] {
                let c = x.dot(h);
                if c.abs() > 1e-6 {
                    return if c < 0.0 { -x } else { x };
                }
            }
            x
        };
        let world_x = Vec3::new(1.0, 0.0, 0.0);
        let world_y = Vec3::new(0.0, 1.0, 0.0);
        let z0 = lines[0].dir;
        let q0 = snap_point(project(&lines[0], Vec3::zero()));
        let x0 = perpendicular(z0, [world_x, world_y]);
        let mut frames = vec![frame_of(q0, x0, z0)];
        let mut feet = vec![q0];
        let mut q = q0; // Q_i
        let mut x_prev = x0;
        for i in 0..n {
            let z = lines[i].dir;
            let (p, x, q_next) = if i + 1 == n {
                // The last frame: origin Q_n, x from the tool's x.
                let tx = Vec3::new(tool.r[0][0], tool.r[1][0], tool.r[2][0]);
                let ty = Vec3::new(tool.r[0][1], tool.r[1][1], tool.r[2][1]);
                (q, perpendicular(z, [tx, ty]), q)
            } else {
                let next = lines[i + 1];
                if parallel(z, next.dir) {
                    // The normal may slide: d_i = 0.
                    let q_next = snap_point(project(&next, q));
                    let diff = q_next - q;
                    let x = if diff.dot(diff).sqrt() <= EPS * scale {
                        x_prev
                    } else {
                        signed(unit(diff), hints[i], x_prev)
                    };
                    (q, x, q_next)
                } else {
                    let (p, q_next) = closest_points(&lines[i], &next);
                    let (p, q_next) = (snap_point(p), snap_point(q_next));
                    let diff = q_next - p;
                    if diff.dot(diff).sqrt() <= EPS * scale {
                        // Intersecting axes: one point, x along z_i x z_{i+1}.
                        (p, signed(unit(z.cross(next.dir)), hints[i], x_prev), p)
                    } else {
                        (p, signed(unit(diff), hints[i], x_prev), q_next)
                    }
                }
            };
            frames.push(frame_of(p, x, z));
            feet.push(q);
            q = q_next;
            x_prev = x;
        }
        CraigFrames {
            frames,
            feet: feet.into_iter().map(Vec3::to_array).collect(),
            scale,
            tool: *tool,
        }
    }

    /// Joint i's row (0-based): `a_{i-1}, alpha_{i-1}, d_i, theta_i`.
    fn row(&self, i: usize) -> (f64, Angle, f64, Angle) {
        let snap_len = |x: f64| if x.abs() <= EPS * self.scale { 0.0 } else { x };
        let (prev, this) = (&self.frames[i], &self.frames[i + 1]);
        let col = |f: &Frame, c: usize| [f.r[0][c], f.r[1][c], f.r[2][c]];
        let (x_prev, z_prev) = (col(prev, 0), col(prev, 2));
        let (x, z) = (col(this, 0), col(this, 2));
        let foot = self.feet[i + 1];
        let a = snap_len(dot(sub(foot, prev.t), x_prev));
        let alpha = angle(dot(z_prev, z), dot(cross(z_prev, z), x_prev));
        let d = snap_len(dot(sub(this.t, foot), z));
        let theta = angle(dot(x_prev, x), dot(cross(x_prev, x), z));
        (a, alpha, d, theta)
    }

    /// The tool frame in the last link frame, snapped.
    fn relative_tool(&self) -> Frame {
        let last = self.frames.last().expect("at least one joint");
        let rt = transpose(&last.r);
        let snap_len = |x: f64| if x.abs() <= EPS * self.scale { 0.0 } else { x };
        let r = mat_mul(&rt, &self.tool.r).map(|row| row.map(snap_unit));
        Frame {
            r,
            t: mat_vec(&rt, sub(self.tool.t, last.t)).map(snap_len),
        }
    }
}

/// The angle with this (snapped) cosine and sine; exact at quarter turns.
fn angle(cos: f64, sin: f64) -> Angle {
    let (cos, sin) = (snap_unit(cos), snap_unit(sin));
    Angle::from_radians(sin.atan2(cos))
}

fn frame_of(origin: Vec3<f64>, x: Vec3<f64>, z: Vec3<f64>) -> Frame {
    let y = z.cross(x);
    let y = Vec3::new(snap_unit(y.x), snap_unit(y.y), snap_unit(y.z));
    Frame {
        r: [[x.x, y.x, z.x], [x.y, y.y, z.y], [x.z, y.z, z.z]],
        t: origin.to_array(),
    }
}

/// A frame as translation and roll-pitch-yaw.
fn transform(f: &Frame) -> Transform {
    let rpy = matrix_rpy(&f.r);
    Transform {
        xyz: f.t.map(|x| if x == 0.0 { 0.0 } else { x }),
        rpy: rpy.map(Angle::from_radians),
    }
}

fn v3(a: [f64; 3]) -> Vec3<f64> {
    Vec3::from_array(a)
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    a.map(|x| x * s)
}
fn mat_vec(m: &Mat, v: [f64; 3]) -> [f64; 3] {
    [dot(m[0], v), dot(m[1], v), dot(m[2], v)]
}
fn mat_mul(a: &Mat, b: &Mat) -> Mat {
    let mut out = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    out
}
fn mat_add(a: &Mat, b: &Mat) -> Mat {
    let mut out = *a;
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] += b[i][j];
        }
    }
    out
}
fn transpose(m: &Mat) -> Mat {
    let mut out = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = m[j][i];
        }
    }
    out
}
