//! Choosing the link frames by what they cost: the frame choices that need
//! recorded operation counts (the optimal assignment, the thesis's criterion
//! with its tie rule). Sits above the recording; the candidates themselves
//! come from [`crate::frames::enumerate`].

use crate::count::OpCounts;
use crate::frames::enumerate::{Candidate, FrameChoice, SEARCH_BUDGET, enumerate_within, named};
use crate::model::Robot;
use crate::parallel;
use crate::record::{MAX_FRAME_VARIANTS, Mode, Recorded, luh_without_wrench_in_form, record_all};
use crate::recursions::luh;

/// A resolved choice: the candidate and, when the choice needed them, its
/// recorded functions (so they are not recorded twice).
pub(crate) struct Resolved {
    /// The chosen assignment.
    pub(crate) candidate: Candidate,
    /// Its functions, recorded in the requested mode.
    pub(crate) functions: Vec<Recorded>,
    /// What the search's budget cut short, said for a warning (`None` for
    /// every arm of up to 8 joints: their search is whole).
    pub(crate) bounded: Option<String>,
    /// The regrouping behind the module's identification regressor, when
    /// its functions include it (`BASE_PARAMETERS`).
    pub(crate) regrouping: Option<crate::recursions::base_parameters::Regrouping>,
}

/// The counts of a whole module, summed over its functions.
pub(crate) fn total(functions: &[Recorded]) -> OpCounts {
    functions.iter().fold(OpCounts::default(), |t, f| t.plus(&f.counts()))
}

/// Candidates scored in full (every generated function) by the choices and
/// listed by `symdyn frames`; a larger pool is first narrowed by the cheaper
/// count of Luh's inverse dynamics alone.
pub(crate) const SHORTLIST: usize = 48;

/// The work of recording candidates in full, in candidate-links squared (a
/// module's recording grows about as the square of its links): the
/// [`SHORTLIST`] and the three named assignments of an 8-joint arm, so every
/// arm of up to 8 joints is scored as without a budget; 22 candidates of a
/// 12-joint arm, 2 of a 40-joint one.
pub(crate) const RECORDING_BUDGET: usize = (SHORTLIST + 3) * 8 * 8;

/// How many candidates an arm of `n` joints may record in full (at least one).
pub(crate) fn recorded_at_most(n: usize) -> usize {
    (RECORDING_BUDGET / (n * n).max(1)).max(1)
}

/// The candidates of a search, and what its budgets cut short.
struct Search {
    /// The candidates to record, STEPs 1-3 first.
    pool: Vec<Candidate>,
    /// How many of them come from STEPs 1-3.
    #[cfg_attr(not(feature = "cli"), allow(dead_code))] // the reports of the command line
    enumerated: usize,
    /// What was cut short, if anything.
    bounded: Option<String>,
}

/// Every candidate the choices consider: STEPs 1-3 (narrowed to
/// [`SHORTLIST`], or to what [`recorded_at_most`] leaves beside the named
/// assignments, when there are more), then D-H, Craig and the file's own
/// frames where they differ from those. Also returns how many come from STEPs 1-3.
#[cfg_attr(not(feature = "cli"), allow(dead_code))] // the reports of the command line
pub(crate) fn all_candidates(robot: &Robot, mode: Mode) -> (Vec<Candidate>, usize) {
    let s = search(robot, mode);
    (s.pool, s.enumerated)
}

fn search(robot: &Robot, mode: Mode) -> Search {
    let n = robot.dof();
    let steps = enumerate_within(robot, SEARCH_BUDGET);
    let named: Vec<Candidate> = [FrameChoice::Dh, FrameChoice::Craig, FrameChoice::AsWritten]
        .into_iter()
        .filter_map(|c| named(robot, c))
        .collect();
    let distinct_named = named.len()
        - (1..named.len())
            .filter(|&k| named[..k].iter().any(|a| a.robot == named[k].robot))
            .count();
    let keep = SHORTLIST.min(recorded_at_most(n).saturating_sub(distinct_named).max(1));
    let found = steps.candidates.len();
    let mut all = shortlist(steps.candidates, mode, keep);
    let enumerated = all.len();
    for k in named {
        if !all.iter().any(|a| a.robot == k.robot) {
            all.push(k);
        }
    }
    let mut cut = Vec::new();
    if !steps.complete {
        cut.push(format!(
            "STEPs 1-3 were searched only near D-H's management (D-H's, Craig's, and D-H's with one run of \
             prismatic or parallel joints changed: {} assignments, {found} distinct; the whole product has more \
             than the {} the budget allows at {n} links)",
            steps.visited,
            SEARCH_BUDGET / n.max(1),
        ));
    }
    if found > keep && keep < SHORTLIST {
        cut.push(format!(
            "{} candidates were recorded in full (the cheapest {keep} by Luh's inverse dynamics, and D-H's, Craig's \
             and the file's own frames), where arms of up to 8 joints record up to {}",
            all.len(),
            SHORTLIST + 3,
        ));
    }
    cut.extend(frames_cut(n));
    let bounded = (!cut.is_empty()).then(|| {
        format!(
            "{n} joints: the optimal frame search of chapter 9 was bounded by its budget: {}; the frames chosen are \
             the cheapest of those: the outputs are the same in any frames, only the operation counts may be above \
             the optimum",
            cut.join("; ")
        )
    });
    Search {
        pool: all,
        enumerated,
        bounded,
    }
}

/// The recording's own bound, said for a warning: the functions that can run
/// in any link frame try only [`MAX_FRAME_VARIANTS`] of them.
fn frames_cut(n: usize) -> Option<String> {
    (n >= MAX_FRAME_VARIANTS).then(|| {
        format!(
            "and the functions that can run in any link frame (the pose's halves, the rates, the unified function) \
             tried {MAX_FRAME_VARIANTS} of the {} link frames each",
            n + 1
        )
    })
}

/// The pool, narrowed to `keep` candidates when larger (order kept).
fn shortlist(pool: Vec<Candidate>, mode: Mode, keep: usize) -> Vec<Candidate> {
    if pool.len() <= keep {
        return pool;
    }
    let mut keyed: Vec<(usize, (usize, usize))> = parallel::map(&pool, |c| {
        luh_without_wrench_in_form(&c.robot, mode, luh::Form::REFINED).cost_key()
    })
    .into_iter()
    .enumerate()
    .collect();
    keyed.sort_by_key(|&(k, cost)| (cost, k));
    let mut keep: Vec<usize> = keyed.into_iter().take(keep).map(|(k, _)| k).collect();
    keep.sort_unstable();
    let mut pool: Vec<Option<Candidate>> = pool.into_iter().map(Some).collect();
    keep.into_iter().filter_map(|k| pool[k].take()).collect()
}

/// Resolves `choice` for `robot` when generating in `mode`.
pub(crate) fn resolve(robot: &Robot, choice: FrameChoice, mode: Mode) -> Resolved {
    let record = |c: &Candidate| record_all(&c.robot, mode);
    match choice {
        FrameChoice::Dh | FrameChoice::Craig | FrameChoice::AsWritten => {
            let candidate = named(robot, choice).expect("named choice");
            let functions = record(&candidate);
            Resolved {
                candidate,
                functions,
                bounded: None,
                regrouping: None,
            }
        }
        FrameChoice::Optimal | FrameChoice::Thesis => {
            let (pool, bounded) = match choice {
                FrameChoice::Optimal => {
                    let s = search(robot, mode);
                    (s.pool, s.bounded)
                }
                _ => thesis_pool(robot, mode),
            };
            // Every candidate's module, recorded in parallel; the cheapest kept (ties: the first).
            let modules = parallel::map(&pool, record);
            let best = (0..pool.len())
                .min_by_key(|&k| (total(&modules[k]).cost_key(), k))
                .expect("at least one candidate");
            let functions = modules.into_iter().nth(best).expect("the best candidate");
            let candidate = pool.into_iter().nth(best).expect("the best candidate");
            Resolved {
                candidate,
                functions,
                bounded,
                regrouping: None,
            }
        }
    }
}

/// The thesis's candidates: most zeros, then a nonzero element in 1p2*
/// (among those STEPs 1-3 visit); more than [`recorded_at_most`] of them
/// narrowed by Luh's inverse dynamics.
fn thesis_pool(robot: &Robot, mode: Mode) -> (Vec<Candidate>, Option<String>) {
    let n = robot.dof();
    let steps = enumerate_within(robot, SEARCH_BUDGET);
    let key = |c: &Candidate| (c.zeros, c.nonzero_1p2);
    let best = steps.candidates.iter().map(key).max().expect("at least one candidate");
    let tied: Vec<Candidate> = steps.candidates.into_iter().filter(|c| key(c) == best).collect();
    let found = tied.len();
    let keep = recorded_at_most(n);
    let pool = shortlist(tied, mode, keep);
    let mut cut = Vec::new();
    if !steps.complete {
        cut.push(format!(
            "STEPs 1-3 were searched only near D-H's management ({} assignments; the whole product has more than \
             the {} the budget allows at {n} links)",
            steps.visited,
            SEARCH_BUDGET / n.max(1)
        ));
    }
    if found > keep {
        cut.push(format!(
            "{keep} of the {found} assignments with the most zeros (the cheapest by Luh's inverse dynamics) were \
             recorded in full"
        ));
    }
    cut.extend(frames_cut(n));
    let bounded = (!cut.is_empty()).then(|| {
        format!(
            "{n} joints: the thesis's frame choice was bounded by its budget: {}; the frames chosen are the \
             cheapest of those",
            cut.join("; ")
        )
    });
    (pool, bounded)
}

#[cfg(test)]
mod tests {
    use super::*;
    use symdyn_test_support::robot_files;

    /// The budgets never cut the search of a shipped robot (so their code is
    /// what the whole search gives), and they do cut a 40-joint arm's.
    #[test]
    fn budgets_leave_every_shipped_robot_whole() {
        for path in robot_files() {
            let robot = Robot::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}"));
            let steps = enumerate_within(&robot, SEARCH_BUDGET);
            assert!(steps.complete, "{}: STEPs 1-3 cut short", path.display());
            for mode in [Mode::Folded, Mode::Runtime] {
                let s = search(&robot, mode);
                assert_eq!(s.bounded, None, "{} {}", path.display(), mode.name());
                assert!(thesis_pool(&robot, mode).1.is_none(), "{} thesis", path.display());
            }
        }
    }

    /// The 40 joints of the PUMA 560's six, repeated (the first row of
    /// each repeat renamed), as YAML.
    fn forty_joints() -> Robot {
        let text = std::fs::read_to_string(symdyn_test_support::workspace_root().join("robots/puma560.yaml")).unwrap();
        let (head, joints) = text.split_once("\njoints:\n").unwrap();
        let rows: Vec<&str> = joints.split("  - name: ").skip(1).collect();
        let mut yaml = format!("{head}\njoints:\n");
        for k in 0..40 {
            let row = rows[k % rows.len()];
            let (_, rest) = row.split_once('\n').unwrap();
            yaml.push_str(&format!("  - name: j{k}\n{rest}"));
        }
        Robot::from_yaml_str(&yaml, "puma40.yaml").unwrap_or_else(|e| panic!("{e}"))
    }

    /// A 40-joint arm's search does bounded work: STEPs 1-3 visit at most
    /// the budget's assignments, and at most [`recorded_at_most`] candidates
    /// besides the named ones are recorded in full; the warning says so.
    #[test]
    fn a_long_chain_searches_within_the_budget() {
        let robot = forty_joints();
        let n = robot.dof();
        assert_eq!(n, 40);
        let steps = enumerate_within(&robot, SEARCH_BUDGET);
        assert!(!steps.complete);
        assert!(steps.visited <= SEARCH_BUDGET / n, "{} assignments", steps.visited);
        let s = search(&robot, Mode::Folded);
        assert!(s.pool.len() <= recorded_at_most(n) + 3, "{} candidates", s.pool.len());
        assert!(s.enumerated >= 1 && s.enumerated <= recorded_at_most(n));
        let warning = s.bounded.expect("a warning");
        assert!(warning.starts_with("40 joints: the optimal frame search"), "{warning}");
        let (pool, thesis) = thesis_pool(&robot, Mode::Folded);
        assert!(pool.len() <= recorded_at_most(n) && thesis.is_some());
        // Every function that can run in any link frame tries at most MAX_FRAME_VARIANTS.
        assert_eq!(crate::record::frames_tried(0, n).len(), MAX_FRAME_VARIANTS);
        assert_eq!(crate::record::frames_tried(0, 8), (0..=8).collect::<Vec<_>>());
        assert_eq!(crate::record::frames_tried(1, 39), [1, 5, 10, 15, 20, 24, 29, 34, 39]);
        assert_eq!(crate::record::frames_tried(1, 0), Vec::<usize>::new());
    }
}
