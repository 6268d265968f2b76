//! Enumerating the frame assignments of section 9.4 (STEPs 1-3), and the
//! named ones (D-H, Craig, the file's own). Choosing among them by counts is
//! [`crate::choose`]'s business: this module records nothing.

use super::FramedRobot;
use super::assign::{Assignment, FrameType, Runs, framed, p_star, pattern};
use super::geometry::Geometry;
use crate::model::Robot;

/// Which link frames the generated code uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum FrameChoice {
    /// The assignment with the fewest operations actually emitted (ties: fewer multiplications).
    Optimal,
    /// The thesis's criterion: most zeros in p*, then a nonzero element in 1p2* (section 9.4),
    /// then fewest operations.
    Thesis,
    /// Denavit-Hartenberg: type II everywhere, backward management.
    Dh,
    /// Craig: type I everywhere, forward management.
    Craig,
    /// The frames the YAML file is written in.
    AsWritten,
}

impl FrameChoice {
    /// Every choice.
    pub const ALL: [FrameChoice; 5] = [
        FrameChoice::Optimal,
        FrameChoice::Thesis,
        FrameChoice::Dh,
        FrameChoice::Craig,
        FrameChoice::AsWritten,
    ];

    /// The name used on the command line and in the macro.
    pub fn name(self) -> &'static str {
        match self {
            FrameChoice::Optimal => "optimal",
            FrameChoice::Thesis => "thesis",
            FrameChoice::Dh => "dh",
            FrameChoice::Craig => "craig",
            FrameChoice::AsWritten => "as_written",
        }
    }

    /// From its name.
    pub fn from_name(s: &str) -> Option<FrameChoice> {
        FrameChoice::ALL.into_iter().find(|c| c.name() == s)
    }
}

/// One candidate assignment with its framed robot and p* patterns.
#[derive(Clone, Debug)]
pub struct Candidate {
    /// A readable label, e.g. `I I I' I I I; parallel 2-3 backward`.
    pub label: String,
    /// The framed robot.
    pub robot: FramedRobot,
    /// p* pattern of every link, `[* 0 x]` style, link 1 first.
    #[cfg_attr(not(feature = "cli"), allow(dead_code))] // the reports of the command line
    pub patterns: Vec<String>,
    /// Zeros in p* of links 2..n-1 (the thesis's N: 1p2* to (n-2)p(n-1)*).
    pub zeros: usize,
    /// Whether 1p2* has a nonzero element (the thesis's tie rule).
    pub nonzero_1p2: bool,
}

fn describe(runs: &Runs, a: &Assignment) -> String {
    let types: Vec<&str> = a.types.iter().map(|t| t.name()).collect();
    let mut s = types.join(" ");
    for (r, &(start, len)) in runs.prismatic.iter().enumerate() {
        let k = a.prismatic_forward[r];
        let joints = if len == 1 {
            format!("{}", start + 1)
        } else {
            format!("{}-{}", start + 1, start + len)
        };
        let how = match (k, len) {
            (0, _) => "backward".to_string(),
            (k, l) if k == l => "forward".to_string(),
            (k, _) => format!("forward {k}, backward {}", len - k),
        };
        s.push_str(&format!("; prismatic {joints} {how}"));
    }
    for (r, &(start, len)) in runs.parallel.iter().enumerate() {
        let k = a.parallel_forward[r];
        let how = match (k, len) {
            (0, _) => "backward".to_string(),
            (k, l) if k == l => "forward".to_string(),
            (k, _) => format!("forward {k}, backward {}", len - k),
        };
        s.push_str(&format!("; parallel {}-{} {how}", start + 1, start + len + 1));
    }
    if a.merge_translations {
        s.push_str("; translations merged");
    }
    s
}

fn candidate(robot: FramedRobot, label: String) -> Candidate {
    let n = robot.dof();
    let ps: Vec<[(f64, f64); 3]> = (0..n).map(|i| p_star(&robot, i)).collect();
    let patterns: Vec<String> = ps.iter().map(pattern).collect();
    let zero = |p: &[(f64, f64); 3]| p.iter().filter(|(c, v)| *c == 0.0 && *v == 0.0).count();
    let zeros = if n >= 3 { ps[1..n - 1].iter().map(zero).sum() } else { 0 };
    let nonzero_1p2 = n >= 2 && zero(&ps[1]) < 3;
    Candidate {
        label,
        robot,
        patterns,
        zeros,
        nonzero_1p2,
    }
}

/// At most this many links vary between I and I' (2^8 type choices per
/// management); beyond, the rest stay type I.
const MAX_VARYING: usize = 8;

/// The work STEPs 1-3 may do for one robot, in link-assignments (each
/// assignment visited is framed and fingerprinted, and each distinct one
/// later ranked by a recording, all in time linear in the number of links):
/// the whole product of managements and frame types is visited while its
/// assignments times the links stay within this; beyond, only the
/// neighbourhood of the D-H management ([`Enumeration::complete`] is false).
/// 2^17: 16,384 assignments of an 8-joint arm (every shipped robot's whole
/// product fits), 3,276 of a 40-joint one.
pub const SEARCH_BUDGET: usize = 1 << 17;

/// The combinations of STEPs 1-3 that [`enumerate`] visited.
#[derive(Clone, Debug)]
pub struct Enumeration {
    /// The distinct framed robots, in a fixed order.
    pub candidates: Vec<Candidate>,
    /// The assignments visited (framed and compared).
    pub visited: usize,
    /// Whether the whole product was visited; if not, only the assignments
    /// that change D-H's (all backward) management of one run at a time, and
    /// Craig's (all forward), each with every link of type I, or I' wherever
    /// that differs, each with translations merged or not.
    pub complete: bool,
}

/// The combinations of STEPs 1-3 (prismatic and parallel managements, frame
/// types I and I' per link), distinct framed robots only, in a fixed order:
/// all of them within [`SEARCH_BUDGET`], else a neighbourhood of D-H's.
#[cfg_attr(not(feature = "cli"), allow(dead_code))] // the tables of the command line
pub fn enumerate(robot: &Robot) -> Vec<Candidate> {
    enumerate_within(robot, SEARCH_BUDGET).candidates
}

/// The number of management choices of `runs` (one split per run), saturating.
fn products(runs: &[(usize, usize)]) -> usize {
    runs.iter().fold(1usize, |p, &(_, len)| p.saturating_mul(len + 1))
}

/// Every split of `runs` (how many joints of each run are managed forward),
/// the first run's choice outermost.
fn splits(runs: &[(usize, usize)]) -> Vec<Vec<usize>> {
    let mut all = vec![Vec::new()];
    for &(_, len) in runs {
        all = all
            .into_iter()
            .flat_map(|v| (0..=len).map(move |k| [v.clone(), vec![k]].concat()))
            .collect();
    }
    all
}

/// D-H's management (every run backward), Craig's (every run forward), and
/// D-H's with one run changed to each of its other splits; prismatic then
/// parallel runs, base to tip.
fn neighbourhood(runs: &Runs) -> Vec<(Vec<usize>, Vec<usize>)> {
    let backward = |r: &[(usize, usize)]| vec![0; r.len()];
    let forward = |r: &[(usize, usize)]| r.iter().map(|&(_, len)| len).collect::<Vec<usize>>();
    let (pb, qb) = (backward(&runs.prismatic), backward(&runs.parallel));
    let mut out = vec![(pb.clone(), qb.clone())];
    out.push((forward(&runs.prismatic), forward(&runs.parallel)));
    for (r, &(_, len)) in runs.prismatic.iter().enumerate() {
        for k in 1..=len {
            let mut pf = pb.clone();
            pf[r] = k;
            out.push((pf, qb.clone()));
        }
    }
    for (r, &(_, len)) in runs.parallel.iter().enumerate() {
        for k in 1..=len {
            let mut qf = qb.clone();
            qf[r] = k;
            out.push((pb.clone(), qf));
        }
    }
    out
}

/// One management to visit: the prismatic and parallel splits, the links
/// whose type varies, and the type choices (bits over those links, or
/// `u64::MAX` for I' on all of them).
type Plan = (Vec<usize>, Vec<usize>, Vec<usize>, Vec<u64>);

/// [`enumerate`] with the budget `budget` (in link-assignments, as [`SEARCH_BUDGET`]).
pub fn enumerate_within(robot: &Robot, budget: usize) -> Enumeration {
    let written = FramedRobot::as_written(robot);
    let g = Geometry::of(&written);
    let runs = g.runs();
    let n = g.axes.len();
    let allowed = budget / n.max(1);
    // I' differs from I only on a revolute link with d_i != 0: vary only those.
    let varying = |pf: &[usize], qf: &[usize]| super::assign::offset_links(&g, &runs, pf, qf);
    // The whole product's size, counted while it fits (two layouts per type choice).
    let managements = products(&runs.prismatic).saturating_mul(products(&runs.parallel));
    let mut whole: Vec<(Vec<usize>, Vec<usize>, Vec<usize>)> = Vec::new();
    let mut total = Some(0usize);
    if managements.saturating_mul(2) <= allowed {
        'count: for pf in splits(&runs.prismatic) {
            for qf in splits(&runs.parallel) {
                let v = varying(&pf, &qf);
                let t = total.unwrap_or(0) + (2usize << v.len().min(MAX_VARYING));
                if t > allowed {
                    total = None;
                    break 'count;
                }
                total = Some(t);
                whole.push((pf.clone(), qf, v));
            }
        }
    } else {
        total = None;
    }
    let complete = total.is_some();
    let plan: Vec<Plan> = if complete {
        whole
            .into_iter()
            .map(|(pf, qf, v)| {
                let combos = 1u64 << v.len().min(MAX_VARYING);
                let v: Vec<usize> = v.into_iter().take(MAX_VARYING).collect();
                (pf, qf, v, (0..combos).collect())
            })
            .collect()
    } else {
        neighbourhood(&runs)
            .into_iter()
            .map(|(pf, qf)| {
                let v = varying(&pf, &qf);
                (pf, qf, v, vec![0, u64::MAX])
            })
            .collect()
    };
    let mut out: Vec<Candidate> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    let mut visited = 0;
    for (pf, qf, varying, type_choices) in plan {
        for bits in type_choices {
            let mut types = vec![FrameType::I; n];
            for (k, &link) in varying.iter().enumerate() {
                if bits == u64::MAX || bits >> k & 1 == 1 {
                    types[link] = FrameType::IPrime;
                }
            }
            for merge_translations in [false, true] {
                let a = Assignment {
                    prismatic_forward: pf.clone(),
                    parallel_forward: qf.clone(),
                    types: types.clone(),
                    merge_translations,
                };
                visited += 1;
                let fr = framed(&g, &runs, &a);
                // Distinct robots only (their numbers compared bit for bit).
                if !seen.insert(fr.fingerprint()) {
                    continue;
                }
                let label = describe(&runs, &a);
                out.push(candidate(fr, label));
            }
        }
    }
    Enumeration {
        candidates: out,
        visited,
        complete,
    }
}

/// Every run managed forward (or every run backward), with these frame types.
fn managed(runs: &Runs, types: Vec<FrameType>, forward: bool, merge_translations: bool) -> Assignment {
    let split = |runs: &[(usize, usize)]| runs.iter().map(|&(_, len)| if forward { len } else { 0 }).collect();
    Assignment {
        prismatic_forward: split(&runs.prismatic),
        parallel_forward: split(&runs.parallel),
        types,
        merge_translations,
    }
}

/// The named assignments: D-H (II, backward), Craig (I, forward), the file's own.
pub fn named(robot: &Robot, choice: FrameChoice) -> Option<Candidate> {
    let written = FramedRobot::as_written(robot);
    if choice == FrameChoice::AsWritten {
        return Some(candidate(written, "as written in the file".to_string()));
    }
    let g = Geometry::of(&written);
    let runs = g.runs();
    let n = g.axes.len();
    let (t, forward) = match choice {
        FrameChoice::Dh => (FrameType::II, false),
        FrameChoice::Craig => (FrameType::I, true),
        _ => return None,
    };
    let a = managed(&runs, vec![t; n], forward, false);
    let label = describe(&runs, &a);
    Some(candidate(framed(&g, &runs, &a), label))
}

/// The general structure (every D-H step of the file's convention kept), for general mode.
pub fn general_candidate(robot: &Robot) -> Candidate {
    candidate(
        FramedRobot::general_structure(robot),
        "general structure: every D-H step of the file's convention".to_string(),
    )
}

/// Every valid assignment of the given uniform type (Table 9.1: all I, I', II or II'),
/// with the management that type's definition implies (I/I': forward, II/II': backward),
/// if the robot allows it.
#[cfg_attr(not(feature = "cli"), allow(dead_code))] // the tables of the command line
pub fn uniform(robot: &Robot, t: FrameType) -> Option<FramedRobot> {
    let written = FramedRobot::as_written(robot);
    let g = Geometry::of(&written);
    let runs = g.runs();
    let types = vec![t; g.axes.len()];
    if !g.allows(&types) {
        return None;
    }
    let forward = matches!(t, FrameType::I | FrameType::IPrime);
    let a = managed(&runs, types, forward, true);
    Some(framed(&g, &runs, &a))
}
