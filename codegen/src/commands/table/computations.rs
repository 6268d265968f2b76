//! The computations the tables count, recorded: the six of Table 7.1 in one
//! graph (so each one's new and duplicated work can be told apart), Table
//! 7.2's cases, the general chains of the fits.

use super::Fit;
use crate::count::OpCounts;
use crate::frames::FramedRobot;
use crate::model::{Angle, Convention, Inertial, Joint, JointKind, Robot, Transform};
use crate::record::{Input, Leaves, Mode, symbolic_model};
use crate::recursions::jacobian::{Jacobian, Rates};
use crate::recursions::kinematics::kinematics;
use crate::recursions::{luh, unified};
use crate::symbolic::{Expr, Graph, Id, record};

/// The six computations recorded in one graph, each's outputs; `form` chooses
/// the textbook (thesis) forms of the recursions.
pub(crate) fn record_computations(robot: &FramedRobot, mode: Mode, textbook: bool) -> (Graph, Vec<Vec<Id>>) {
    let mut leaves = Leaves::default();
    let (rows, graph) = record(|| {
        let model = symbolic_model(robot, mode, &mut leaves);
        let n = model.dof();
        let (q, qd, qdd) = (
            leaves.inputs(Input::Q, n),
            leaves.inputs(Input::Qd, n),
            leaves.inputs(Input::Qdd, n),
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
pub(crate) fn split(graph: &Graph, rows: &[Vec<Id>]) -> Vec<(OpCounts, OpCounts)> {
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

/// Case A: each computation alone. Case B: in one graph.
pub(crate) fn cases(robot: &FramedRobot, mode: Mode, textbook: bool) -> (OpCounts, OpCounts, OpCounts, OpCounts) {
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

/// An all-revolute n-link arm with general twists and nonzero lengths and
/// offsets (the values only make the geometry general; general mode counts
/// them as symbols), standard D-H.
pub(crate) fn general_chain(n: usize) -> Robot {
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
        task: None,
        warnings: Vec::new(),
    }
}

pub(crate) fn fit(points: &[(usize, usize)]) -> Fit {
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
