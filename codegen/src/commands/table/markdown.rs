//! The tables as Markdown: a function of [`Tables`] alone.

use std::fmt::Write;

use super::published::Linear;
use super::{Anchor, CycleTable, Fit, PairTable, RobotTables, Tables, TypeTable};
use crate::count::OpCounts;

pub(super) fn ma(c: &OpCounts) -> String {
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
        "| function | folded mul | add | neg | trig | fused (fma) | runtime mul | add | neg | trig | published (mul / add) |\n",
    );
    s.push_str("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n");
    for f in &r.functions {
        let anchors: Vec<String> = f
            .anchors
            .iter()
            .map(|a| format!("{} / {}: {} ({} folded)", a.mul, a.add, a.source, verdict(&f.folded, a)))
            .collect();
        let (a, b) = (&f.folded, &f.runtime);
        let _ = writeln!(
            s,
            "| `{}` | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            f.function,
            a.mul,
            a.add,
            a.neg,
            a.trig,
            f.fused,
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

fn rac_text(s: &mut String, c: &CycleTable) {
    let _ = write!(
        s,
        "\n### Control cycle `rac` (resolved acceleration control, (7.4)-(7.10), (8.1)-(8.2))\n\n\
         Task: {}. Torques by {}. The solve's pivot search compares but does not compute; \
         its comparisons are not counted.\n\n",
        c.task.join(", "),
        c.algorithm
    );
    s.push_str("| part | folded mul / add | neg | div | sqrt | trig | all | runtime mul / add | all |\n");
    s.push_str("| --- | --- | ---: | ---: | ---: | ---: | ---: | --- | ---: |\n");
    for p in &c.parts {
        let (f, r) = (&p.folded, &p.runtime);
        let _ = writeln!(
            s,
            "| {} | {} / {} | {} | {} | {} | {} | {} | {} / {} | {} |",
            p.part,
            f.mul,
            f.add,
            f.neg,
            f.div,
            f.sqrt,
            f.trig,
            f.total(),
            r.mul,
            r.add,
            r.total()
        );
    }
}

fn pair_text(s: &mut String, p: &PairTable) {
    let [(master, nm), (slave, ns)] = &p.arms;
    let _ = write!(
        s,
        "\n## Pair {} ({}): law `{}`, master {master} ({nm} DOF), slave {slave} ({ns} DOF)\n\n\
         The controller `control` (folded, each arm in its optimal frames); task {}. The solves' \
         pivot searches compare but do not compute.\n\n",
        p.pair,
        p.file,
        p.law,
        p.task.join(", "),
    );
    s.push_str(
        "| part | mul / add | neg | div | sqrt | trig | all |\n| --- | --- | ---: | ---: | ---: | ---: | ---: |\n",
    );
    for (part, c) in &p.parts {
        let _ = writeln!(
            s,
            "| {part} | {} / {} | {} | {} | {} | {} | {} |",
            c.mul,
            c.add,
            c.neg,
            c.div,
            c.sqrt,
            c.trig,
            c.total()
        );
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
        let eval = |f: &Linear| f.at(r.dof);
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

/// One robot's section: its heading, generated functions, Tables 7.1, 7.2 and
/// 9.x analogues and control cycle.
pub(crate) fn robot_text(s: &mut String, r: &RobotTables) {
    let _ = write!(s, "\n## {} ({}, {} DOF)\n", r.robot, r.file, r.dof);
    functions_table(s, r);
    table_7_1_text(s, r);
    table_7_2_text(s, r);
    if let Some(t9) = &r.table_9 {
        table_9_text(s, t9);
    }
    if let Some(c) = &r.rac {
        rac_text(s, c);
    }
}

/// The tables as Markdown (a function of [`Tables`] alone).
pub(crate) fn markdown(t: &Tables) -> String {
    let mut s = String::new();
    s.push_str(
        "Counts are multiplications / additions (additions and subtractions together, as the thesis counts); \
         negations are listed separately in the first table; the `trig` columns count the angles whose sine and cosine are taken. No division \
         or square root occurs in any of these computations (they would be shown beside the counts).\n",
    );
    for r in &t.robots {
        robot_text(&mut s, r);
    }
    for p in &t.pairs {
        pair_text(&mut s, p);
    }
    s.push_str(
        "\n## The control cycle of a general 6-DOF arm (general mode) beside the thesis's\n\n\
         The thesis counts, for a general 6-DOF arm, 912 mul / 761 add = 1,673 operations for DK, J, J qd, \
         Jdot qd and the unified ID with duplication removed (Table 7.2, Case B), and 139 mul, 6 div, 127 add \
         for (7.8) with the orientation error (7.10) and Gaussian elimination: 1,945 in all.\n\n",
    );
    s.push_str(
        "| part | mul / add | neg | div | sqrt | trig | all |\n| --- | --- | ---: | ---: | ---: | ---: | ---: |\n",
    );
    for (part, c) in &t.general_rac {
        let _ = writeln!(
            s,
            "| {part} | {} / {} | {} | {} | {} | {} | {} |",
            c.mul,
            c.add,
            c.neg,
            c.div,
            c.sqrt,
            c.trig,
            c.total()
        );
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
