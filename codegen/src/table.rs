//! `symdyn table`: the operation-count tables of chapters 7 and 9 for the
//! robots given, beside the thesis's published numbers and the best-known
//! counts. Every number comes from a recorded graph (the count test parses the
//! emitted Rust of every mode used and checks it); `--json` gives the same
//! numbers, and the Markdown is a function of the JSON alone.

use std::fmt::Write;

use serde::{Deserialize, Serialize};

use crate::algorithms::jacobian::{Jacobian, Rates};
use crate::algorithms::kinematics::kinematics;
use crate::algorithms::{luh, unified};
use crate::count::OpCounts;
use crate::frames::FramedRobot;
use crate::frames::assign::FrameType;
use crate::frames::choose::{self, FrameChoice, Resolved};
use crate::generate::{
    Function, ParamMode, luh_without_wrench, luh_without_wrench_in_form, record_function, symbolic_model,
};
use crate::model::{Angle, Convention, Inertial, Joint, JointKind, Robot, Transform};
use crate::symbolic::{Expr, Graph, Id, InputKind, record};

/// A published count.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Anchor {
    /// Who counted, and what.
    pub source: String,
    /// Multiplications.
    pub mul: usize,
    /// Additions and subtractions.
    pub add: usize,
}

/// A generated function's counts in both modes.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct FunctionRow {
    /// The function (or the extra computation counted).
    pub function: String,
    /// Folded mode.
    pub folded: OpCounts,
    /// Runtime mode.
    pub runtime: OpCounts,
    /// The algorithm kept (folded).
    pub algorithm: String,
    /// Published counts for the same work.
    pub anchors: Vec<Anchor>,
}

/// A row of the Table 7.1 analogue: one computation, split into the work new
/// to it and the work an earlier row already did.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ComputationRow {
    /// The computation.
    pub computation: String,
    /// Operations not done by an earlier row.
    pub new: OpCounts,
    /// Operations an earlier row already did.
    pub duplicated: OpCounts,
    /// The thesis's formulas: `[mul new, mul duplicated, add new, add duplicated]`.
    pub thesis: [String; 4],
}

/// A linear fit `a n + b` of a count over chain lengths.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fit {
    /// Slope.
    pub a: f64,
    /// Intercept.
    pub b: f64,
    /// Largest distance of a point from the line.
    pub residual: f64,
}

/// A Table 7.1 row fitted over all-revolute chains.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FittedRow {
    /// The computation.
    pub computation: String,
    /// `(n, new, duplicated)` per chain length.
    pub points: Vec<(usize, OpCounts, OpCounts)>,
    /// Fits of `[mul new, mul duplicated, add new, add duplicated]`.
    pub fits: Vec<Fit>,
    /// The thesis's formulas, same order.
    pub thesis: [String; 4],
}

/// Table 7.2 analogue for one robot: totals of DK, J, J qdot, Jdot qdot and ID,
/// with the unified ID and with Luh's.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct CaseRow {
    /// Case A, B, C, runtime or folded.
    pub case: String,
    /// What the case is.
    pub what: String,
    /// Total with the unified ID.
    pub unified: OpCounts,
    /// Total with Luh's ID.
    pub luh: OpCounts,
    /// The thesis's `(mul, add)` with the unified ID and with Luh's, if it has the case.
    pub thesis: Option<[usize; 4]>,
}

/// One thesis type of Table 9.2 or 9.3 and the matching assignment of ours.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct TypeRow {
    /// The thesis's type (I, II, ...).
    pub thesis_type: String,
    /// Its 1p2* .. 4p5* pattern.
    pub pattern: String,
    /// The thesis's N, Add, Mul.
    pub thesis: [usize; 3],
    /// Our assignment with that pattern.
    pub ours: Option<String>,
    /// Our N.
    pub zeros: Option<usize>,
    /// Luh's ID in those frames, structural mode, textbook form.
    pub textbook: Option<OpCounts>,
    /// The same, fewest over the forms.
    pub refined: Option<OpCounts>,
}

/// The Table 9.2 / 9.3 analogue.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct TypeTable {
    /// Which thesis table.
    pub table: String,
    /// What it is computed on.
    pub model: String,
    /// Rows.
    pub rows: Vec<TypeRow>,
    /// The assignment the thesis's criterion picks, and the optimal one (folded).
    pub chosen: [String; 2],
}

/// One robot's tables.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RobotTables {
    /// The robot's name.
    pub robot: String,
    /// The file it was read from.
    pub file: String,
    /// Degrees of freedom.
    pub dof: usize,
    /// The link frames the generated code uses (optimal, folded).
    pub frames: String,
    /// The generated functions.
    pub functions: Vec<FunctionRow>,
    /// Table 7.1 analogue, general mode, this robot's joint structure.
    pub table_7_1: Vec<ComputationRow>,
    /// Table 7.2 analogue.
    pub table_7_2: Vec<CaseRow>,
    /// Table 9.2 / 9.3 analogue, for the PUMA and Stanford arms.
    pub table_9: Option<TypeTable>,
}

/// A Table 9.1 row: Luh's ID for an n-link all-revolute arm with general
/// (symbolic) twists in one frame type, general mode.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct UniformRow {
    /// Frame type.
    pub frame_type: String,
    /// `(n, textbook, refined)`.
    pub points: Vec<(usize, OpCounts, OpCounts)>,
    /// Fits of `[mul textbook, add textbook, mul refined, add refined]`.
    pub fits: Vec<Fit>,
    /// The thesis's `[mul formula, add formula]` and its n = 6 values `[mul, add]`.
    pub thesis: ([String; 2], [usize; 2]),
}

/// Everything `symdyn table` prints.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tables {
    /// Per robot.
    pub robots: Vec<RobotTables>,
    /// Table 7.1 fitted over all-revolute chains, n = 3..8.
    pub table_7_1_fit: Vec<FittedRow>,
    /// Table 9.1 analogue.
    pub table_9_1: Vec<UniformRow>,
    /// General-mode Luh ID for n = 6 beside the classical general counts.
    pub general_id: Vec<(String, OpCounts)>,
    /// Published counts for comparison, with what they count.
    pub anchors: Vec<Anchor>,
}

const COMPUTATIONS: [&str; 6] = [
    "0r_p and 0A_n (7.11)-(7.13)",
    "J (7.14)-(7.16)",
    "J qdot (7.17)-(7.20)",
    "Jdot qdot (7.21)-(7.24)",
    "ID, unified (7.40)-(7.61)",
    "ID, Luh",
];

/// Table 7.1's formulas: mul new, mul duplicated, add new, add duplicated.
const THESIS_7_1: [[&str; 4]; 8] = [
    ["34n-24", "0", "21n-18", "0"],
    ["6n", "34n-24", "3n", "21n-18"],
    ["6n", "40n-24", "6n-6", "24n-18"],
    ["12n-6", "46n-24", "15n-15", "27n-21"],
    ["100n-6", "58n-30", "91n-16", "36n-27"],
    ["129n-18", "4n", "106n-20", "0"],
    ["158n-36", "138n-78", "136n-55", "84n-66"],
    ["187n-48", "84n-48", "151n-59", "48n-39"],
];

fn formulas(k: usize) -> [String; 4] {
    THESIS_7_1[k].map(str::to_string)
}

/// The six computations recorded in one graph, each's outputs; `form` chooses
/// the textbook (thesis) forms of the recursions.
fn record_computations(robot: &FramedRobot, mode: ParamMode, textbook: bool) -> (Graph, Vec<Vec<Id>>) {
    let (rows, graph) = record(|| {
        let model = symbolic_model(robot, mode);
        let n = model.dof();
        let (q, qd, qdd) = (
            Expr::inputs(InputKind::Q, n),
            Expr::inputs(InputKind::Qd, n),
            Expr::inputs(InputKind::Qdd, n),
        );
        let ids = |v: &[Expr]| v.iter().map(|e| e.id()).collect::<Vec<_>>();
        let kin = kinematics(&model, &q);
        let pose: Vec<Expr> = kin
            .tool
            .rotation
            .rows()
            .concat()
            .into_iter()
            .chain(kin.tool.position.to_array())
            .collect();
        let jac = Jacobian::from_kinematics(&model, &kin);
        let rates = Rates::new(&jac, &qd);
        let tau = unified::torques_in_form(&model, &kin, &jac, &rates, &qd, &qdd, None, !textbook);
        let form = if textbook {
            luh::Form::TEXTBOOK
        } else {
            luh::Form::REFINED
        };
        let tau_luh = luh::inverse_dynamics_in_form(&model, &q, &qd, &qdd, None, form);
        vec![
            ids(&pose),
            ids(&jac.rows().concat()),
            ids(&rates.tip_velocity()),
            ids(&rates.jdot_qdot()),
            ids(&tau),
            ids(&tau_luh),
        ]
    });
    (graph, rows)
}

/// New and duplicated work of each computation, and the two totals.
fn split(graph: &Graph, rows: &[Vec<Id>]) -> Vec<(OpCounts, OpCounts)> {
    let live: Vec<Vec<bool>> = rows.iter().map(|r| graph.live(r)).collect();
    let n = graph.nodes().len();
    let mut out = Vec::new();
    for k in 0..rows.len() {
        // Luh's ID is an alternative to the unified one: it is compared with the kinematics only.
        let earlier: Vec<usize> = if k == 5 { (0..4).collect() } else { (0..k).collect() };
        let before: Vec<bool> = (0..n).map(|i| earlier.iter().any(|&e| live[e][i])).collect();
        let new: Vec<bool> = (0..n).map(|i| live[k][i] && !before[i]).collect();
        let dup: Vec<bool> = (0..n).map(|i| live[k][i] && before[i]).collect();
        out.push((OpCounts::of_mask(graph, &new), OpCounts::of_mask(graph, &dup)));
    }
    let total = |ks: &[usize]| {
        ks.iter()
            .fold((OpCounts::default(), OpCounts::default()), |(a, b), &k| {
                (a.plus(&out[k].0), b.plus(&out[k].1))
            })
    };
    let (t, tl) = (total(&[0, 1, 2, 3, 4]), total(&[0, 1, 2, 3, 5]));
    out.push(t);
    out.push(tl);
    out
}

fn table_7_1(robot: &Robot) -> Vec<ComputationRow> {
    let (graph, rows) = record_computations(&FramedRobot::general_structure(robot), ParamMode::General, true);
    let names = COMPUTATIONS
        .iter()
        .map(|s| s.to_string())
        .chain(["Total".to_string(), "Total (Luh)".to_string()]);
    split(&graph, &rows)
        .into_iter()
        .zip(names)
        .enumerate()
        .map(|(k, ((new, duplicated), computation))| ComputationRow {
            computation,
            new,
            duplicated,
            thesis: formulas(k),
        })
        .collect()
}

/// Case A: each computation alone. Case B: in one graph.
fn cases(robot: &FramedRobot, mode: ParamMode, textbook: bool) -> (OpCounts, OpCounts, OpCounts, OpCounts) {
    let (graph, rows) = record_computations(robot, mode, textbook);
    let alone: Vec<OpCounts> = rows.iter().map(|r| OpCounts::of(&graph, r)).collect();
    let sum = |ks: &[usize]| ks.iter().fold(OpCounts::default(), |a, &k| a.plus(&alone[k]));
    let together = |ks: &[usize]| {
        let ids: Vec<Id> = ks.iter().flat_map(|&k| rows[k].clone()).collect();
        OpCounts::of(&graph, &ids)
    };
    (
        sum(&[0, 1, 2, 3, 4]),
        sum(&[0, 1, 2, 3, 5]),
        together(&[0, 1, 2, 3, 4]),
        together(&[0, 1, 2, 3, 5]),
    )
}

fn table_7_2(robot: &Robot, optimal: &Resolved, optimal_runtime: &Resolved) -> Vec<CaseRow> {
    let general = FramedRobot::general_structure(robot);
    let (a_u, a_l, b_u, b_l) = cases(&general, ParamMode::General, true);
    // Case C: the arm's type known (its twists and which a, d are zero), every
    // other number symbolic: structural mode in the file's own frames.
    let (_, _, c_u, c_l) = cases(&FramedRobot::as_written(robot), ParamMode::Structural, true);
    // Case C as worded: only the twists known.
    let (_, _, ca_u, ca_l) = cases(&general, ParamMode::AlphaFolded, true);
    let (_, _, r_u, r_l) = cases(&optimal_runtime.candidate.robot, ParamMode::Runtime, false);
    let (_, _, f_u, f_l) = cases(&optimal.candidate.robot, ParamMode::Folded, false);
    let six = robot.dof() == 6;
    vec![
        CaseRow {
            case: "A".into(),
            what: "general mode, each computation on its own (duplication included)".into(),
            unified: a_u,
            luh: a_l,
            thesis: six.then_some([1662, 1199, 1530, 1096]),
        },
        CaseRow {
            case: "B".into(),
            what: "general mode, one shared graph (duplication removed)".into(),
            unified: b_u,
            luh: b_l,
            thesis: six.then_some([912, 761, 1074, 847]),
        },
        CaseRow {
            case: "C, twists only".into(),
            what: "as B, the twists alpha folded (exact 0, +-1), every length still symbolic".into(),
            unified: ca_u,
            luh: ca_l,
            thesis: six.then_some([704, 606, 630, 457]),
        },
        CaseRow {
            case: "C".into(),
            what: "as B, the arm's type known: twists alpha folded, zero a and d folded (structural mode)".into(),
            unified: c_u,
            luh: c_l,
            thesis: six.then_some([704, 606, 630, 457]),
        },
        CaseRow {
            case: "runtime".into(),
            what: "as B, zero pattern of the real parameters known, values symbolic; optimal frames; refined forms"
                .into(),
            unified: r_u,
            luh: r_l,
            thesis: None,
        },
        CaseRow {
            case: "folded".into(),
            what: "as B, every number known; optimal frames; refined forms".into(),
            unified: f_u,
            luh: f_l,
            thesis: None,
        },
    ]
}

/// Table 9.2 (PUMA) and 9.3 (Stanford): type, 1p2*..4p5*, N, Add, Mul.
const TABLE_9_2: [(&str, &str, usize, usize, usize); 6] = [
    ("I", "[0 0 0] [* 0 *] [* * 0] [0 0 0]", 8, 343, 429),
    ("II", "[0 0 0] [* 0 *] [* 0 0] [0 0 *]", 8, 344, 431),
    ("III", "[0 0 0] [* 0 0] [* * *] [0 0 0]", 8, 343, 427),
    ("IV", "[0 0 0] [* 0 0] [* 0 *] [0 0 *]", 8, 345, 431),
    ("V", "[0 * 0] [* 0 0] [* * 0] [0 0 0]", 8, 338, 428),
    // The converted text reads [0 0 0] for 4p5*, which contradicts its N = 8.
    ("VI", "[0 * 0] [* 0 0] [* 0 0] [0 0 *]", 8, 334, 420),
];
const TABLE_9_3: [(&str, &str, usize, usize, usize); 9] = [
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

fn table_9(robot: &Robot, optimal: &Resolved) -> Option<TypeTable> {
    let given = robot;
    let (table, rows, model, robot) = match robot.name.as_str() {
        "puma560" => (
            "9.2",
            &TABLE_9_2[..],
            format!("`{}` as given", robot.name),
            robot.clone(),
        ),
        "stanford" if robot.dof() == 6 && robot.joints[3].d == 0.0 => {
            // The thesis's Stanford type has d4 != 0 (its types I, IV, VII have
            // d4 in 3p4*); Corke's numbers have d4 = 0. Structural counts use the
            // zero pattern only, so any nonzero value gives the type.
            let mut r = robot.clone();
            r.joints[3].d = 1.0;
            let model = format!(
                "the Stanford type of Table 9.3: `{}` with its d4 = 0 made nonzero",
                robot.name
            );
            ("9.3", &TABLE_9_3[..], model, r)
        }
        "stanford" => (
            "9.3",
            &TABLE_9_3[..],
            format!("`{}` as given", robot.name),
            robot.clone(),
        ),
        _ => return None,
    };
    let candidates = choose::enumerate(&robot);
    let rows = rows
        .iter()
        .map(|&(ty, pattern, n, add, mul)| {
            let ours = candidates
                .iter()
                .filter(|c| c.patterns[1..5].join(" ") == pattern)
                .min_by_key(|c| luh_without_wrench(&c.robot, ParamMode::Structural).cost_key());
            TypeRow {
                thesis_type: ty.to_string(),
                pattern: pattern.to_string(),
                thesis: [n, add, mul],
                ours: ours.map(|c| c.label.clone()),
                zeros: ours.map(|c| c.zeros),
                textbook: ours
                    .map(|c| luh_without_wrench_in_form(&c.robot, ParamMode::Structural, luh::Form::TEXTBOOK)),
                refined: ours.map(|c| luh_without_wrench(&c.robot, ParamMode::Structural)),
            }
        })
        .collect();
    let thesis = choose::resolve(&robot, FrameChoice::Thesis, ParamMode::Folded)
        .candidate
        .label;
    // The robot's own optimal frames are already resolved unless the type differs from it.
    let optimal = if robot == *given {
        optimal.candidate.label.clone()
    } else {
        choose::resolve(&robot, FrameChoice::Optimal, ParamMode::Folded)
            .candidate
            .label
    };
    Some(TypeTable {
        table: table.to_string(),
        model,
        rows,
        chosen: [thesis, optimal],
    })
}

/// An all-revolute n-link arm with general twists and nonzero lengths and
/// offsets (the values only make the geometry general; general mode counts
/// them as symbols), standard D-H.
pub fn general_chain(n: usize) -> Robot {
    let joints = (0..n)
        .map(|i| Joint {
            name: format!("j{}", i + 1),
            kind: JointKind::Revolute,
            a: 0.1 + 0.01 * i as f64,
            alpha: Angle::from_degrees(30.0 + 7.0 * i as f64),
            d: 0.05 + 0.02 * i as f64,
            theta: Angle::from_degrees(10.0 + 3.0 * i as f64),
            limits: None,
            viscous: 0.1,
            link: Inertial {
                mass: 1.0,
                com: [0.01, 0.02, 0.03],
                inertia: [[0.1, 0.01, 0.02], [0.01, 0.2, 0.03], [0.02, 0.03, 0.3]],
            },
        })
        .collect();
    Robot {
        name: format!("chain{n}"),
        description: "general all-revolute chain for the fits".into(),
        convention: Convention::Standard,
        gravity: [0.0, 0.0, -9.81],
        base: Transform::IDENTITY,
        tool: Transform::IDENTITY,
        joints,
        warnings: Vec::new(),
    }
}

fn fit(points: &[(usize, usize)]) -> Fit {
    let m = points.len() as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), &(x, y)| (a + x as f64, b + y as f64));
    let sxx: f64 = points.iter().map(|&(x, _)| (x * x) as f64).sum();
    let sxy: f64 = points.iter().map(|&(x, y)| (x * y) as f64).sum();
    let a = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    let b = (sy - a * sx) / m;
    let residual = points
        .iter()
        .map(|&(x, y)| (y as f64 - (a * x as f64 + b)).abs())
        .fold(0.0, f64::max);
    Fit { a, b, residual }
}

fn table_7_1_fit() -> Vec<FittedRow> {
    let per_n: Vec<(usize, Vec<(OpCounts, OpCounts)>)> = (3..=8)
        .map(|n| {
            let robot = general_chain(n);
            let (graph, rows) = record_computations(&FramedRobot::general_structure(&robot), ParamMode::General, true);
            (n, split(&graph, &rows))
        })
        .collect();
    let names: Vec<String> = COMPUTATIONS
        .iter()
        .map(|s| s.to_string())
        .chain(["Total".to_string(), "Total (Luh)".to_string()])
        .collect();
    names
        .into_iter()
        .enumerate()
        .map(|(k, computation)| {
            let points: Vec<(usize, OpCounts, OpCounts)> = per_n.iter().map(|(n, s)| (*n, s[k].0, s[k].1)).collect();
            let series = |f: &dyn Fn(&(usize, OpCounts, OpCounts)) -> usize| {
                fit(&points.iter().map(|p| (p.0, f(p))).collect::<Vec<_>>())
            };
            let fits = vec![
                series(&|p| p.1.mul),
                series(&|p| p.2.mul),
                series(&|p| p.1.add),
                series(&|p| p.2.add),
            ];
            FittedRow {
                computation,
                points,
                fits,
                thesis: formulas(k),
            }
        })
        .collect()
}

fn table_9_1() -> Vec<UniformRow> {
    let thesis = [
        (FrameType::I, ["122n-92", "96n-83"], [640, 493]),
        (FrameType::IPrime, ["116n-87", "90n-77"], [609, 463]),
        (FrameType::II, ["133n-44", "106n-44"], [754, 592]),
        (FrameType::IIPrime, ["126n-42", "98n-42"], [714, 546]),
    ];
    thesis
        .iter()
        .map(|(t, formulas, n6)| {
            let points: Vec<(usize, OpCounts, OpCounts)> = (3..=7)
                .filter_map(|n| {
                    let mut framed = choose::uniform(&general_chain(n), *t)?;
                    // Frame 0 and the tool are the arm's business, not the recursion's.
                    framed.base.clear();
                    framed.tool.clear();
                    Some((
                        n,
                        luh_without_wrench_in_form(&framed, ParamMode::General, luh::Form::TEXTBOOK),
                        luh_without_wrench(&framed, ParamMode::General),
                    ))
                })
                .collect();
            let series = |f: &dyn Fn(&(usize, OpCounts, OpCounts)) -> usize| {
                fit(&points.iter().map(|p| (p.0, f(p))).collect::<Vec<_>>())
            };
            let fits = vec![
                series(&|p| p.1.mul),
                series(&|p| p.1.add),
                series(&|p| p.2.mul),
                series(&|p| p.2.add),
            ];
            UniformRow {
                frame_type: t.name().to_string(),
                points,
                fits,
                thesis: (formulas.map(str::to_string), *n6),
            }
        })
        .collect()
}

/// The functions table of one robot, from its optimal frames in both modes.
fn functions(robot: &Robot, folded: &Resolved, runtime: &Resolved) -> (String, Vec<FunctionRow>) {
    let mut rows: Vec<FunctionRow> = folded
        .functions
        .iter()
        .zip(&runtime.functions)
        .map(|(f, r)| FunctionRow {
            function: f.function.name().to_string(),
            folded: f.counts,
            runtime: r.counts,
            algorithm: f.algorithm.clone(),
            anchors: anchors_for(&robot.name, f.function),
        })
        .collect();
    let f = Function::InverseDynamicsWithoutWrench;
    let (nf, nr) = (
        record_function(&folded.candidate.robot, ParamMode::Folded, f),
        record_function(&runtime.candidate.robot, ParamMode::Runtime, f),
    );
    rows.insert(
        5,
        FunctionRow {
            function: f.name().to_string(),
            folded: nf.counts,
            runtime: nr.counts,
            algorithm: nf.algorithm,
            anchors: anchors_for(&robot.name, f),
        },
    );
    (folded.candidate.label.clone(), rows)
}

fn anchor(source: &str, mul: usize, add: usize) -> Anchor {
    Anchor {
        source: source.to_string(),
        mul,
        add,
    }
}

/// Published counts for the same work (OpenSYMORO: Khalil and co-workers'
/// customized symbolic Newton-Euler).
fn anchors_for(robot: &str, f: Function) -> Vec<Anchor> {
    match (robot, f) {
        ("puma560", Function::ForwardKinematics) => vec![anchor("OpenSYMORO direct kinematics 0T6", 61, 30)],
        ("puma560", Function::JdotQdot) => vec![anchor("OpenSYMORO Jdot*qdot", 92, 65)],
        ("puma560", Function::InverseDynamicsWithoutWrench) => vec![
            anchor("OpenSYMORO customized Newton-Euler, AKB zero pattern", 269, 208),
            anchor("OpenSYMORO customized Newton-Euler, base inertial parameters", 217, 163),
        ],
        ("stanford", Function::InverseDynamicsWithoutWrench) => vec![
            anchor("OpenSYMORO customized Newton-Euler", 324, 279),
            anchor("OpenSYMORO customized Newton-Euler, base inertial parameters", 262, 211),
        ],
        _ => Vec::new(),
    }
}

/// Every table for `robots` (path as given, robot).
pub fn tables(robots: &[(String, Robot)]) -> Tables {
    let robots = robots
        .iter()
        .map(|(file, robot)| {
            // The optimal frames are resolved once and shared by the tables that need them.
            let folded = choose::resolve(robot, FrameChoice::Optimal, ParamMode::Folded);
            let runtime = choose::resolve(robot, FrameChoice::Optimal, ParamMode::Runtime);
            let (frames, functions) = functions(robot, &folded, &runtime);
            RobotTables {
                robot: robot.name.clone(),
                file: file.clone(),
                dof: robot.dof(),
                frames,
                functions,
                table_7_1: table_7_1(robot),
                table_7_2: table_7_2(robot, &folded, &runtime),
                table_9: table_9(robot, &folded),
            }
        })
        .collect();
    let chain6 = FramedRobot::general_structure(&general_chain(6));
    let general_id = vec![
        (
            "Luh's recursion, textbook form".to_string(),
            luh_without_wrench_in_form(&chain6, ParamMode::General, luh::Form::TEXTBOOK),
        ),
        (
            "Luh's recursion, fewest over the forms".to_string(),
            luh_without_wrench(&chain6, ParamMode::General),
        ),
        ("the thesis's unified ID on its own".to_string(), {
            let (g, rows) = record_computations(&chain6, ParamMode::General, true);
            OpCounts::of(&g, &rows[4])
        }),
    ];
    Tables {
        robots,
        table_7_1_fit: table_7_1_fit(),
        table_9_1: table_9_1(),
        general_id,
        anchors: vec![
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
        ],
    }
}

fn ma(c: &OpCounts) -> String {
    let mut s = format!("{} / {}", c.mul, c.add);
    if c.div + c.sqrt > 0 {
        let _ = write!(s, " ({} div, {} sqrt)", c.div, c.sqrt);
    }
    s
}

fn fit_text(f: &Fit) -> String {
    let round = |x: f64| (x * 100.0).round() / 100.0;
    let (a, b) = (round(f.a), round(f.b));
    let b_text = if b < 0.0 { format!("- {}", -b) } else { format!("+ {b}") };
    if f.residual < 1e-9 {
        format!("{a}n {b_text}")
    } else {
        format!("{a}n {b_text} (+-{:.1})", f.residual)
    }
}

fn verdict(ours: &OpCounts, a: &Anchor) -> &'static str {
    match (ours.mul < a.mul, ours.add < a.add) {
        (true, true) => "below",
        (true, false) => "fewer mul, not fewer add",
        (false, true) => "fewer add, not fewer mul",
        (false, false) => "not below",
    }
}

fn functions_table(s: &mut String, r: &RobotTables) {
    let _ = write!(
        s,
        "\n### Generated functions\n\nLink frames (optimal, folded): {}.\n\n",
        r.frames
    );
    s.push_str(
        "| function | folded mul | add | neg | trig | runtime mul | add | neg | trig | published (mul / add) |\n",
    );
    s.push_str("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n");
    for f in &r.functions {
        let anchors: Vec<String> = f
            .anchors
            .iter()
            .map(|a| format!("{} / {}: {} ({} folded)", a.mul, a.add, a.source, verdict(&f.folded, a)))
            .collect();
        let (a, b) = (&f.folded, &f.runtime);
        let _ = writeln!(
            s,
            "| `{}` | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            f.function,
            a.mul,
            a.add,
            a.neg,
            a.trig,
            b.mul,
            b.add,
            b.neg,
            b.trig,
            if anchors.is_empty() {
                "-".into()
            } else {
                anchors.join("; ")
            }
        );
    }
    s.push_str("\nAlgorithms kept (folded):\n\n");
    for f in &r.functions {
        let _ = writeln!(s, "- `{}`: {}", f.function, f.algorithm);
    }
}

fn table_7_1_text(s: &mut String, r: &RobotTables) {
    let _ = write!(
        s,
        "\n### Table 7.1 analogue (general mode, n = {}: no zero knowledge, textbook forms)\n\n\
         New work, and (in brackets) work an earlier row already did; the thesis's formulas for \
         all-revolute arms evaluated at n = {} beside ours.\n\n",
        r.dof, r.dof
    );
    s.push_str("| computation | ours mul | thesis mul | ours add | thesis add | ours trig |\n");
    s.push_str("| --- | --- | --- | --- | --- | --- |\n");
    for c in &r.table_7_1 {
        let eval = |f: &str| eval_formula(f, r.dof);
        let _ = writeln!(
            s,
            "| {} | {} ({}) | {} ({}) | {} ({}) | {} ({}) | {} ({}) |",
            c.computation,
            c.new.mul,
            c.duplicated.mul,
            eval(&c.thesis[0]),
            eval(&c.thesis[1]),
            c.new.add,
            c.duplicated.add,
            eval(&c.thesis[2]),
            eval(&c.thesis[3]),
            c.new.trig,
            c.duplicated.trig,
        );
    }
}

fn table_7_2_text(s: &mut String, r: &RobotTables) {
    s.push_str("\n### Table 7.2 analogue: DK + J + J qdot + Jdot qdot + ID\n\n");
    s.push_str("| case | what | with unified ID | trig | with Luh's ID | trig | thesis (unified; Luh) |\n");
    s.push_str("| --- | --- | --- | ---: | --- | ---: | --- |\n");
    for c in &r.table_7_2 {
        let thesis = match c.thesis {
            Some([a, b, x, y]) => format!("{a} / {b}; {x} / {y}"),
            None => "-".into(),
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} |",
            c.case,
            c.what,
            ma(&c.unified),
            c.unified.trig,
            ma(&c.luh),
            c.luh.trig,
            thesis
        );
    }
}

fn table_9_text(s: &mut String, t9: &TypeTable) {
    let _ = write!(
        s,
        "\n### Table {} analogue: Luh's ID per frame assignment\n\nComputed on {}; structural mode \
         (alpha folded, the zero pattern of p* kept, every inertial parameter symbolic), no tip wrench.\n\n",
        t9.table, t9.model
    );
    s.push_str("| type | 1p2* .. 4p5* | thesis N | thesis mul / add | our assignment | our N | ours, textbook form | ours, fewest | trig |\n");
    s.push_str("| --- | --- | ---: | --- | --- | ---: | --- | --- | ---: |\n");
    for row in &t9.rows {
        let opt = |c: &Option<OpCounts>| c.as_ref().map(ma).unwrap_or_else(|| "-".into());
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} / {} | {} | {} | {} | {} | {} |",
            row.thesis_type,
            row.pattern,
            row.thesis[0],
            row.thesis[2],
            row.thesis[1],
            row.ours.clone().unwrap_or_else(|| "not found".into()),
            row.zeros.map(|z| z.to_string()).unwrap_or_else(|| "-".into()),
            opt(&row.textbook),
            opt(&row.refined),
            row.refined.map(|c| c.trig.to_string()).unwrap_or_else(|| "-".into()),
        );
    }
    let _ = writeln!(
        s,
        "\nThe thesis's criterion picks: {}. The fewest operations emitted (folded): {}.",
        t9.chosen[0], t9.chosen[1]
    );
}

/// The tables as Markdown (a function of [`Tables`] alone).
pub fn markdown(t: &Tables) -> String {
    let mut s = String::new();
    s.push_str(
        "Counts are multiplications / additions (additions and subtractions together, as the thesis counts); \
         negations are listed separately in the first table; the `trig` columns count the angles whose sine and cosine are taken. No division \
         or square root occurs in any of these computations (they would be shown beside the counts).\n",
    );
    for r in &t.robots {
        let _ = write!(s, "\n## {} ({}, {} DOF)\n", r.robot, r.file, r.dof);
        functions_table(&mut s, r);
        table_7_1_text(&mut s, r);
        table_7_2_text(&mut s, r);
        if let Some(t9) = &r.table_9 {
            table_9_text(&mut s, t9);
        }
    }
    s.push_str("\n## Table 7.1 fitted over all-revolute chains, n = 3..8 (general mode, textbook forms)\n\n");
    s.push_str("| computation | mul new | (dup) | thesis | add new | (dup) | thesis |\n");
    s.push_str("| --- | --- | --- | --- | --- | --- | --- |\n");
    for row in &t.table_7_1_fit {
        let _ = writeln!(
            s,
            "| {} | {} | ({}) | {} ({}) | {} | ({}) | {} ({}) |",
            row.computation,
            fit_text(&row.fits[0]),
            fit_text(&row.fits[1]),
            row.thesis[0],
            row.thesis[1],
            fit_text(&row.fits[2]),
            fit_text(&row.fits[3]),
            row.thesis[2],
            row.thesis[3]
        );
    }
    s.push_str(
        "\n## Table 9.1 analogue: Luh's ID per frame type, all-revolute arm, general twists (general mode, no tip wrench)\n\n",
    );
    s.push_str("| type | ours, textbook form: mul | add | ours, fewest: mul | add | thesis mul | add | ours n = 6, textbook | trig | thesis n = 6 |\n");
    s.push_str("| --- | --- | --- | --- | --- | --- | --- | --- | ---: | --- |\n");
    for row in &t.table_9_1 {
        let point = row.points.iter().find(|p| p.0 == 6);
        let six = point.map(|p| ma(&p.1)).unwrap_or_else(|| "-".into());
        let trig = point.map(|p| p.1.trig.to_string()).unwrap_or_else(|| "-".into());
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} / {} |",
            row.frame_type,
            fit_text(&row.fits[0]),
            fit_text(&row.fits[1]),
            fit_text(&row.fits[2]),
            fit_text(&row.fits[3]),
            row.thesis.0[0],
            row.thesis.0[1],
            six,
            trig,
            row.thesis.1[0],
            row.thesis.1[1]
        );
    }
    s.push_str("\n## General inverse dynamics, n = 6, beside the classical counts\n\n");
    s.push_str("| computation | mul / add | trig |\n| --- | --- | ---: |\n");
    for (what, c) in &t.general_id {
        let _ = writeln!(s, "| ours: {what} (general mode) | {} | {} |", ma(c), c.trig);
    }
    for a in &t.anchors {
        let _ = writeln!(s, "| {} | {} / {} | - |", a.source, a.mul, a.add);
    }
    s
}

/// Evaluates a formula such as `34n-24` or `4n` at `n`.
fn eval_formula(f: &str, n: usize) -> String {
    let f = f.replace(' ', "");
    let n = n as i64;
    let mut total = 0i64;
    let mut i = 0;
    let b = f.as_bytes();
    while i < b.len() {
        let sign = if b[i] == b'-' {
            i += 1;
            -1
        } else {
            if b[i] == b'+' {
                i += 1;
            }
            1
        };
        let start = i;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        let value: i64 = f[start..i].parse().unwrap_or(1);
        if i < b.len() && b[i] == b'n' {
            total += sign * value * n;
            i += 1;
        } else {
            total += sign * value;
        }
    }
    total.to_string()
}
