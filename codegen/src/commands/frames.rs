//! `symdyn frames`: every candidate assignment with its p* pattern, zeros and
//! operation counts, and which of them each choice picks.

use std::fmt::Write;

use serde::Serialize;

use crate::choose::{all_candidates, total};
use crate::count::OpCounts;
use crate::frames::enumerate::{Candidate, FrameChoice, named};
use crate::model::Robot;
use crate::record::{Function, Mode, Recorded, luh_without_wrench, record_all};

/// Counts of one candidate.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub(crate) struct CandidateCounts {
    /// The assignment's label.
    pub label: String,
    /// p* pattern of every link, link 1 first.
    pub patterns: Vec<String>,
    /// The thesis's N: zeros in 1p2* .. (n-2)p(n-1)*.
    pub zeros: usize,
    /// Whether 1p2* has a nonzero element.
    pub nonzero_1p2: bool,
    /// Luh's inverse dynamics (no tip wrench) in these frames: folded mode.
    pub luh_folded: OpCounts,
    /// The same, runtime mode.
    pub luh_runtime: OpCounts,
    /// The same, structural mode (counted the way chapter 9 does).
    pub luh_structural: OpCounts,
    /// The `unified` function, folded.
    pub unified_folded: OpCounts,
    /// The `unified` function, runtime.
    pub unified_runtime: OpCounts,
    /// All seven generated functions together, folded.
    pub module_folded: OpCounts,
    /// All seven generated functions together, runtime.
    pub module_runtime: OpCounts,
}

/// The report for one robot.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub(crate) struct FramesReport {
    /// The robot.
    pub robot: String,
    /// Every candidate (STEPs 1-3, then D-H, Craig and the file's own frames if distinct).
    pub candidates: Vec<CandidateCounts>,
    /// The index of the candidate each choice picks: `optimal_folded`, `optimal_runtime`,
    /// `thesis`, `dh`, `craig`, `as_written`.
    pub choices: Vec<(String, usize)>,
}

fn counts(c: &Candidate) -> CandidateCounts {
    let luh = |mode| luh_without_wrench(&c.robot, mode);
    let (folded, runtime) = (record_all(&c.robot, Mode::Folded), record_all(&c.robot, Mode::Runtime));
    let unified = |functions: &[Recorded]| {
        functions
            .iter()
            .find(|f| f.function == Function::Unified)
            .expect("every module has unified")
            .counts()
    };
    CandidateCounts {
        label: c.label.clone(),
        patterns: c.patterns.clone(),
        zeros: c.zeros,
        nonzero_1p2: c.nonzero_1p2,
        luh_folded: luh(Mode::Folded),
        luh_runtime: luh(Mode::Runtime),
        luh_structural: luh(Mode::Structural),
        unified_folded: unified(&folded),
        unified_runtime: unified(&runtime),
        module_folded: total(&folded),
        module_runtime: total(&runtime),
    }
}

/// Counts every candidate of `robot` and records each choice.
pub(crate) fn report(robot: &Robot) -> FramesReport {
    let (all, n_enumerated) = all_candidates(robot, Mode::Folded);
    let candidates: Vec<CandidateCounts> = all.iter().map(counts).collect();
    let best = |f: &dyn Fn(&CandidateCounts) -> bool, key: &dyn Fn(&CandidateCounts) -> (usize, usize)| {
        (0..candidates.len())
            .filter(|&k| f(&candidates[k]))
            .min_by_key(|&k| (key(&candidates[k]), k))
    };
    let mut choices = Vec::new();
    choices.push((
        "optimal_folded".to_string(),
        best(&|_| true, &|c| c.module_folded.cost_key()).unwrap(),
    ));
    choices.push((
        "optimal_runtime".to_string(),
        best(&|_| true, &|c| c.module_runtime.cost_key()).unwrap(),
    ));
    // The thesis: among the STEP 1-3 candidates (the first ones), most zeros and
    // a nonzero 1p2*, then the fewest operations (as `FrameChoice::Thesis` does).
    let key = |c: &CandidateCounts| (c.zeros, c.nonzero_1p2);
    let top = candidates[..n_enumerated].iter().map(key).max().expect("a candidate");
    let thesis = (0..n_enumerated)
        .filter(|&k| key(&candidates[k]) == top)
        .min_by_key(|&k| (candidates[k].module_folded.cost_key(), k))
        .expect("a candidate");
    choices.push(("thesis".to_string(), thesis));
    for choice in [FrameChoice::Dh, FrameChoice::Craig, FrameChoice::AsWritten] {
        let c = named(robot, choice).expect("named");
        let k = all
            .iter()
            .position(|a| a.robot == c.robot)
            .expect("every named choice is a candidate");
        choices.push((choice.name().to_string(), k));
    }
    FramesReport {
        robot: robot.name.clone(),
        candidates,
        choices,
    }
}

fn mul_add(c: &OpCounts) -> String {
    format!("{} / {}", c.mul, c.add)
}

/// The report as Markdown.
pub(crate) fn markdown(r: &FramesReport) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "### Link-frame assignments of {}\n", r.robot);
    s.push_str(
        "p* of link i is the vector from frame i-1's origin to frame i's (thesis (9.1)-(9.6)): `0` zero, `*` \
         nonzero, `x` containing a prismatic variable. N counts the zeros of 1p2* .. (n-2)p(n-1)*. Counts are \
         mul / add: Luh's ID (no tip wrench) folded, runtime and structural (alpha folded, every inertial \
         parameter symbolic: chapter 9's way); the `unified` function folded and runtime; all seven generated \
         functions folded and runtime.\n\n",
    );
    s.push_str("| # | assignment | p* | N | Luh folded | Luh runtime | Luh structural | unified folded | unified runtime | module folded | module runtime | chosen by |\n");
    s.push_str("| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n");
    for (k, c) in r.candidates.iter().enumerate() {
        let chosen: Vec<&str> = r
            .choices
            .iter()
            .filter(|(_, i)| *i == k)
            .map(|(n, _)| n.as_str())
            .collect();
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            k + 1,
            c.label,
            c.patterns.join(" "),
            c.zeros,
            mul_add(&c.luh_folded),
            mul_add(&c.luh_runtime),
            mul_add(&c.luh_structural),
            mul_add(&c.unified_folded),
            mul_add(&c.unified_runtime),
            mul_add(&c.module_folded),
            mul_add(&c.module_runtime),
            chosen.join(", ")
        );
    }
    let pick = |name: &str| r.choices.iter().find(|(n, _)| n == name).map(|(_, k)| *k).unwrap();
    let (t, o) = (pick("thesis"), pick("optimal_folded"));
    let (tc, oc) = (&r.candidates[t].module_folded, &r.candidates[o].module_folded);
    let _ = writeln!(
        s,
        "\nThe thesis's criterion (most zeros, then a nonzero 1p2*) picks #{}; the fewest operations (folded) are #{}: {}.",
        t + 1,
        o + 1,
        if t == o {
            "the same assignment".to_string()
        } else {
            format!(
                "{} more operations ({} mul / {} add against {} / {})",
                tc.total() as i64 - oc.total() as i64,
                tc.mul,
                tc.add,
                oc.mul,
                oc.add
            )
        }
    );
    s
}
