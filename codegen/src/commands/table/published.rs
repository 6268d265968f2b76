//! The published numbers the tables compare with: the thesis's (Tables 7.1,
//! 7.2, 9.1, 9.2, 9.3) and the best-known customized counts (OpenSYMORO).

use std::fmt;

use serde::{Serialize, Serializer};

use super::Anchor;
use crate::frames::assign::FrameType;
use crate::record::Function;

/// A count linear in the number of links, `a n + b`, as the thesis writes
/// them (`34n-24`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Linear {
    /// Per link.
    pub(crate) a: i64,
    /// Constant.
    pub(crate) b: i64,
}

const fn n(a: i64, b: i64) -> Linear {
    Linear { a, b }
}

impl Linear {
    /// The count for `n` links.
    pub(crate) fn at(self, n: usize) -> i64 {
        self.a * n as i64 + self.b
    }
}

impl fmt::Display for Linear {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.a, self.b) {
            (0, b) => write!(f, "{b}"),
            (a, 0) => write!(f, "{a}n"),
            (a, b) if b < 0 => write!(f, "{a}n-{}", -b),
            (a, b) => write!(f, "{a}n+{b}"),
        }
    }
}

impl Serialize for Linear {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

/// The computations of Table 7.1, in the thesis's order (then Luh's ID).
pub(crate) const COMPUTATIONS: [&str; 6] = [
    "0r_p and 0A_n (7.11)-(7.13)",
    "J (7.14)-(7.16)",
    "J qdot (7.17)-(7.20)",
    "Jdot qdot (7.21)-(7.24)",
    "ID, unified (7.40)-(7.61)",
    "ID, Luh",
];

/// Table 7.1's formulas per row (the six computations, then the totals with
/// the unified ID and with Luh's): mul new, mul duplicated, add new, add duplicated.
pub(crate) const THESIS_7_1: [[Linear; 4]; 8] = [
    [n(34, -24), n(0, 0), n(21, -18), n(0, 0)],
    [n(6, 0), n(34, -24), n(3, 0), n(21, -18)],
    [n(6, 0), n(40, -24), n(6, -6), n(24, -18)],
    [n(12, -6), n(46, -24), n(15, -15), n(27, -21)],
    [n(100, -6), n(58, -30), n(91, -16), n(36, -27)],
    [n(129, -18), n(4, 0), n(106, -20), n(0, 0)],
    [n(158, -36), n(138, -78), n(136, -55), n(84, -66)],
    [n(187, -48), n(84, -48), n(151, -59), n(48, -39)],
];

/// Table 7.2 for a general 6-DOF arm: `[mul, add]` with the unified ID, then with Luh's.
pub(crate) const THESIS_7_2_CASE_A: [usize; 4] = [1662, 1199, 1530, 1096];
/// Case B (one shared graph).
pub(crate) const THESIS_7_2_CASE_B: [usize; 4] = [912, 761, 1074, 847];
/// Case C (the arm's type known).
pub(crate) const THESIS_7_2_CASE_C: [usize; 4] = [704, 606, 630, 457];

/// One row of Tables 9.2 and 9.3: type, 1p2* .. 4p5*, N, Add, Mul.
pub(crate) type TypeEntry = (&'static str, &'static str, usize, usize, usize);

/// Table 9.2 (PUMA 560).
pub(crate) const TABLE_9_2: [TypeEntry; 6] = [
    ("I", "[0 0 0] [* 0 *] [* * 0] [0 0 0]", 8, 343, 429),
    ("II", "[0 0 0] [* 0 *] [* 0 0] [0 0 *]", 8, 344, 431),
    ("III", "[0 0 0] [* 0 0] [* * *] [0 0 0]", 8, 343, 427),
    ("IV", "[0 0 0] [* 0 0] [* 0 *] [0 0 *]", 8, 345, 431),
    ("V", "[0 * 0] [* 0 0] [* * 0] [0 0 0]", 8, 338, 428),
    // The converted text reads [0 0 0] for 4p5*, which contradicts its N = 8.
    ("VI", "[0 * 0] [* 0 0] [* 0 0] [0 0 *]", 8, 334, 420),
];

/// Table 9.3 (Stanford arm).
pub(crate) const TABLE_9_3: [TypeEntry; 9] = [
    ("I", "[0 0 0] [0 x 0] [* 0 *] [0 0 0]", 9, 336, 423),
    ("II", "[0 0 0] [0 x 0] [* 0 0] [0 0 *]", 9, 337, 425),
    ("III", "[0 0 0] [0 x 0] [* 0 0] [0 0 0]", 10, 329, 415),
    ("IV", "[0 0 0] [0 x *] [0 0 *] [0 0 0]", 9, 337, 426),
    ("V", "[0 0 0] [0 x *] [0 0 0] [0 0 *]", 9, 337, 426),
    ("VI", "[0 0 0] [0 x *] [0 0 0] [0 0 0]", 10, 329, 416),
    ("VII", "[0 * 0] [0 x 0] [0 0 *] [0 0 0]", 9, 333, 422),
    ("VIII", "[0 * 0] [0 x 0] [0 0 0] [0 0 *]", 9, 333, 422),
    ("IX", "[0 * 0] [0 x 0] [0 0 0] [0 0 0]", 10, 325, 412),
];

/// Table 9.1: per frame type, the `[mul, add]` formulas and their n = 6 values.
pub(crate) const TABLE_9_1: [(FrameType, [Linear; 2], [usize; 2]); 4] = [
    (FrameType::I, [n(122, -92), n(96, -83)], [640, 493]),
    (FrameType::IPrime, [n(116, -87), n(90, -77)], [609, 463]),
    (FrameType::II, [n(133, -44), n(106, -44)], [754, 592]),
    (FrameType::IIPrime, [n(126, -42), n(98, -42)], [714, 546]),
];

fn anchor(source: &str, mul: usize, add: usize) -> Anchor {
    Anchor {
        source: source.to_string(),
        mul,
        add,
    }
}

/// What a function row is: a generated function, or the inverse dynamics
/// without a tip wrench (counted beside published counts without one).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Row {
    /// A generated function.
    Function(Function),
    /// Joint torques without a tip wrench.
    InverseDynamicsWithoutWrench,
}

/// Published counts for the same work (OpenSYMORO: Khalil and co-workers'
/// customized symbolic Newton-Euler).
pub(crate) fn anchors_for(robot: &str, row: Row) -> Vec<Anchor> {
    match (robot, row) {
        ("puma560", Row::Function(Function::ForwardKinematics)) => {
            vec![anchor("OpenSYMORO direct kinematics 0T6", 61, 30)]
        }
        ("puma560", Row::Function(Function::JdotQdot)) => vec![anchor("OpenSYMORO Jdot*qdot", 92, 65)],
        ("puma560", Row::InverseDynamicsWithoutWrench) => vec![
            anchor("OpenSYMORO customized Newton-Euler, AKB zero pattern", 269, 208),
            anchor("OpenSYMORO customized Newton-Euler, base inertial parameters", 217, 163),
        ],
        ("stanford", Row::InverseDynamicsWithoutWrench) => vec![
            anchor("OpenSYMORO customized Newton-Euler", 324, 279),
            anchor("OpenSYMORO customized Newton-Euler, base inertial parameters", 262, 211),
        ],
        _ => Vec::new(),
    }
}

/// The classical and best-known counts listed under the general table.
pub(crate) fn general_anchors() -> Vec<Anchor> {
    vec![
        anchor(
            "Luh, Walker and Paul's Newton-Euler, n = 6, general (as quoted by the thesis's sources)",
            852,
            738,
        ),
        anchor(
            "Balafoutis and Patel, best general RNEA, n = 6 (Featherstone, RBDA, Table 10.1)",
            450,
            386,
        ),
        anchor("OpenSYMORO customized NE, PUMA 560, general inertia tensors", 345, 296),
        anchor("OpenSYMORO customized NE, PUMA 560, AKB zero pattern", 269, 208),
        anchor("OpenSYMORO customized NE, PUMA 560, base parameters", 217, 163),
        anchor("OpenSYMORO customized NE, Stanford arm", 324, 279),
        anchor("OpenSYMORO customized NE, Stanford arm, base parameters", 262, 211),
        anchor("OpenSYMORO Jdot*qdot, PUMA 560", 92, 65),
        anchor("OpenSYMORO direct kinematics, PUMA 560", 61, 30),
    ]
}

impl<'de> serde::Deserialize<'de> for Linear {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        Linear::parse(&text).ok_or_else(|| serde::de::Error::custom(format!("`{text}` is not a count `an+b`")))
    }
}

impl Linear {
    /// Reads back what [`Display`](fmt::Display) writes: `34n-24`, `6n`, `0`.
    fn parse(text: &str) -> Option<Linear> {
        match text.split_once('n') {
            None => Some(n(0, text.parse().ok()?)),
            Some((a, "")) => Some(n(a.parse().ok()?, 0)),
            Some((a, b)) => Some(n(a.parse().ok()?, b.strip_prefix('+').unwrap_or(b).parse().ok()?)),
        }
    }
}
