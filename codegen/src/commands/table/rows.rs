//! The rows of every table, from recordings.

use super::computations::{cases, fit, general_chain, record_computations, split};
use super::published::{
    COMPUTATIONS, Row, TABLE_9_1, TABLE_9_2, TABLE_9_3, THESIS_7_1, THESIS_7_2_CASE_A, THESIS_7_2_CASE_B,
    THESIS_7_2_CASE_C, anchors_for,
};
use super::{CaseRow, ComputationRow, CyclePart, CycleTable, FittedRow, FunctionRow, TypeRow, TypeTable, UniformRow};
use crate::choose::{self, Resolved};
use crate::control::Task;
use crate::count::OpCounts;
use crate::frames::FramedRobot;
use crate::frames::enumerate::{FrameChoice, enumerate, uniform};
use crate::model::Robot;
use crate::record::{
    Mode, Recorded, Target, Variant, cycle_counts, luh_without_wrench, luh_without_wrench_in_form, record_rac,
    record_regressor, record_target, regressor_regrouping, regrouped_parameters,
};
use crate::recursions::luh;

pub(super) fn table_7_1(robot: &Robot) -> Vec<ComputationRow> {
    let (graph, rows) = record_computations(&FramedRobot::general_structure(robot), Mode::General, true);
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
            thesis: THESIS_7_1[k],
        })
        .collect()
}

pub(super) fn table_7_2(robot: &Robot, optimal: &Resolved, optimal_runtime: &Resolved) -> Vec<CaseRow> {
    let general = FramedRobot::general_structure(robot);
    let (a_u, a_l, b_u, b_l) = cases(&general, Mode::General, true);
    // Case C: the arm's type known (its twists and which a, d are zero), every
    // other number symbolic: structural mode in the file's own frames.
    let (_, _, c_u, c_l) = cases(&FramedRobot::as_written(robot), Mode::Structural, true);
    // Case C as worded: only the twists known.
    let (_, _, ca_u, ca_l) = cases(&general, Mode::AlphaFolded, true);
    let (_, _, r_u, r_l) = cases(&optimal_runtime.candidate.robot, Mode::Runtime, false);
    let (_, _, f_u, f_l) = cases(&optimal.candidate.robot, Mode::Folded, false);
    let six = robot.dof() == 6;
    vec![
        CaseRow {
            case: "A".into(),
            what: "general mode, each computation on its own (duplication included)".into(),
            unified: a_u,
            luh: a_l,
            thesis: six.then_some(THESIS_7_2_CASE_A),
        },
        CaseRow {
            case: "B".into(),
            what: "general mode, one shared graph (duplication removed)".into(),
            unified: b_u,
            luh: b_l,
            thesis: six.then_some(THESIS_7_2_CASE_B),
        },
        CaseRow {
            case: "C, twists only".into(),
            what: "as B, the twists alpha folded (exact 0, +-1), every length still symbolic".into(),
            unified: ca_u,
            luh: ca_l,
            thesis: six.then_some(THESIS_7_2_CASE_C),
        },
        CaseRow {
            case: "C".into(),
            what: "as B, the arm's type known: twists alpha folded, zero a and d folded (structural mode)".into(),
            unified: c_u,
            luh: c_l,
            thesis: six.then_some(THESIS_7_2_CASE_C),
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

pub(super) fn table_9(robot: &Robot, optimal: &Resolved) -> Option<TypeTable> {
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
    let candidates = enumerate(&robot);
    let rows = rows
        .iter()
        .map(|&(ty, pattern, n, add, mul)| {
            let ours = candidates
                .iter()
                .filter(|c| c.patterns[1..5].join(" ") == pattern)
                .min_by_key(|c| luh_without_wrench(&c.robot, Mode::Structural).cost_key());
            TypeRow {
                thesis_type: ty.to_string(),
                pattern: pattern.to_string(),
                thesis: [n, add, mul],
                ours: ours.map(|c| c.label.clone()),
                zeros: ours.map(|c| c.zeros),
                textbook: ours.map(|c| luh_without_wrench_in_form(&c.robot, Mode::Structural, luh::Form::TEXTBOOK)),
                refined: ours.map(|c| luh_without_wrench(&c.robot, Mode::Structural)),
            }
        })
        .collect();
    let thesis = choose::resolve(&robot, FrameChoice::Thesis, Mode::Folded)
        .candidate
        .label;
    // The robot's own optimal frames are already resolved unless the type differs from it.
    let optimal = if robot == *given {
        optimal.candidate.label.clone()
    } else {
        choose::resolve(&robot, FrameChoice::Optimal, Mode::Folded)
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

pub(super) fn table_7_1_fit() -> Vec<FittedRow> {
    let per_n: Vec<(usize, Vec<(OpCounts, OpCounts)>)> = (3..=8)
        .map(|n| {
            let robot = general_chain(n);
            let (graph, rows) = record_computations(&FramedRobot::general_structure(&robot), Mode::General, true);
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
                thesis: THESIS_7_1[k],
            }
        })
        .collect()
}

pub(super) fn table_9_1() -> Vec<UniformRow> {
    TABLE_9_1
        .iter()
        .map(|(t, formulas, n6)| {
            let points: Vec<(usize, OpCounts, OpCounts)> = (3..=7)
                .filter_map(|n| {
                    let mut framed = uniform(&general_chain(n), *t)?;
                    // Frame 0 and the tool are the arm's business, not the recursion's.
                    framed.base.clear();
                    framed.tool.clear();
                    Some((
                        n,
                        luh_without_wrench_in_form(&framed, Mode::General, luh::Form::TEXTBOOK),
                        luh_without_wrench(&framed, Mode::General),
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
                thesis: (*formulas, *n6),
            }
        })
        .collect()
}

/// The functions table of one robot, from its optimal frames in both modes.
pub(super) fn functions(robot: &Robot, folded: &Resolved, runtime: &Resolved) -> (String, Vec<FunctionRow>) {
    let mut rows: Vec<FunctionRow> = folded
        .functions
        .iter()
        .zip(&runtime.functions)
        .map(|(f, r)| FunctionRow {
            function: f.function.name().to_string(),
            folded: f.counts(),
            fused: fused(&f.recording),
            runtime: r.counts(),
            algorithm: f.variant.to_string(),
            anchors: anchors_for(&robot.name, Row::Function(f.function)),
        })
        .collect();
    let without_wrench = |resolved: &Resolved, mode: Mode| {
        let robot = &resolved.candidate.robot;
        let base = regrouped_parameters(robot, mode);
        record_target(robot, mode, Target::INVERSE_DYNAMICS_WITHOUT_WRENCH, base.as_deref())
    };
    let ((variant, folded_id), (_, runtime_id)) = (
        without_wrench(folded, Mode::Folded),
        without_wrench(runtime, Mode::Runtime),
    );
    rows.insert(
        5,
        FunctionRow {
            function: "inverse_dynamics without wrench".to_string(),
            folded: folded_id.counts,
            fused: fused(&folded_id),
            runtime: runtime_id.counts,
            algorithm: variant.to_string(),
            anchors: anchors_for(&robot.name, Row::InverseDynamicsWithoutWrench),
        },
    );
    // The identification regressor and the base parameters' values, in the same frames.
    let regressor = |resolved: &Resolved, mode: Mode| {
        let robot = &resolved.candidate.robot;
        regressor_regrouping(robot, mode).map(|r| record_regressor(robot, mode, &r))
    };
    if let (Some(f), Some(r)) = (regressor(folded, Mode::Folded), regressor(runtime, Mode::Runtime)) {
        for (f, r) in f.iter().zip(&r) {
            rows.push(FunctionRow {
                function: f.function.name().to_string(),
                folded: f.counts(),
                fused: fused(&f.recording),
                runtime: r.counts(),
                algorithm: f.variant.to_string(),
                anchors: anchors_for(&robot.name, Row::Function(f.function)),
            });
        }
    }
    (folded.candidate.label.clone(), rows)
}

/// The fused multiply-adds of a recording (`<NAME>_FUSED` of a module built with `fma`).
fn fused(r: &crate::record::Recording) -> usize {
    let ids: Vec<crate::symbolic::Id> = r.outputs.values().flat_map(|v| v.ids()).collect();
    crate::count::fused_pairs(&r.graph, &ids)
}

/// The parts of a recorded control cycle, named as in `RAC_COUNTS`.
pub(super) fn cycle_parts(rec: &Recorded) -> Vec<(String, OpCounts)> {
    let c = cycle_counts(rec);
    [
        ("kinematics: pose, J, J qd, Jdot qd", c.kinematics),
        ("error (7.9)-(7.10) and adjusted acceleration (7.4)", c.error),
        ("solve of (7.8)", c.solve),
        ("solve of (7.8), singularity-robust", c.damped_solve),
        ("inverse dynamics (8.2), beyond the kinematics", c.dynamics),
        ("cycle (away from singularities)", c.total()),
    ]
    .into_iter()
    .map(|(p, c)| (p.to_string(), c))
    .collect()
}

/// The control cycle of `robot` in its optimal frames, both modes.
pub(super) fn rac_table(robot: &Robot, folded: &Resolved, runtime: &Resolved) -> Option<CycleTable> {
    let task = Task::of_robot(robot)?;
    let record = |r: &Resolved, mode: Mode| {
        let framed = &r.candidate.robot;
        record_rac(framed, mode, &task, regrouped_parameters(framed, mode).as_deref())
    };
    let (f, r) = (record(folded, Mode::Folded), record(runtime, Mode::Runtime));
    let parts = cycle_parts(&f)
        .into_iter()
        .zip(cycle_parts(&r))
        .map(|((part, folded), (_, runtime))| CyclePart { part, folded, runtime })
        .collect();
    Some(CycleTable {
        task: task.components().iter().map(|c| c.name().to_string()).collect(),
        algorithm: match f.variant {
            Variant::Rac { id } => id.to_string(),
            other => other.to_string(),
        },
        parts,
    })
}
