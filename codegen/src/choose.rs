//! Choosing the link frames by what they cost: the frame choices that need
//! recorded operation counts (the optimal assignment, the thesis's criterion
//! with its tie rule). Sits above the recording; the candidates themselves
//! come from [`crate::frames::enumerate`].

use crate::count::OpCounts;
use crate::frames::enumerate::{Candidate, FrameChoice, enumerate, named};
use crate::model::Robot;
use crate::parallel;
use crate::record::{Mode, Recorded, luh_without_wrench_in_form, record_all};
use crate::recursions::luh;

/// A resolved choice: the candidate and, when the choice needed them, its
/// recorded functions (so they are not recorded twice).
pub(crate) struct Resolved {
    /// The chosen assignment.
    pub(crate) candidate: Candidate,
    /// Its functions, recorded in the requested mode.
    pub(crate) functions: Vec<Recorded>,
}

/// The counts of a whole module, summed over its functions.
pub(crate) fn total(functions: &[Recorded]) -> OpCounts {
    functions.iter().fold(OpCounts::default(), |t, f| t.plus(&f.counts()))
}

/// Every candidate the choices consider: STEPs 1-3 (narrowed to
/// [`SHORTLIST`] when there are more), then D-H, Craig and the file's own
/// frames where they differ from those. Also returns how many come from STEPs 1-3.
pub(crate) fn all_candidates(robot: &Robot, mode: Mode) -> (Vec<Candidate>, usize) {
    let mut all = shortlist(enumerate(robot), mode);
    let enumerated = all.len();
    for c in [FrameChoice::Dh, FrameChoice::Craig, FrameChoice::AsWritten] {
        if let Some(k) = named(robot, c)
            && !all.iter().any(|a| a.robot == k.robot)
        {
            all.push(k);
        }
    }
    (all, enumerated)
}

/// Candidates scored in full (every generated function) by the choices and
/// listed by `symdyn frames`; a larger pool is first narrowed by the cheaper
/// count of Luh's inverse dynamics alone.
pub(crate) const SHORTLIST: usize = 48;

/// The pool, narrowed to [`SHORTLIST`] candidates when larger (order kept).
fn shortlist(pool: Vec<Candidate>, mode: Mode) -> Vec<Candidate> {
    if pool.len() <= SHORTLIST {
        return pool;
    }
    let mut keyed: Vec<(usize, (usize, usize))> = pool
        .iter()
        .enumerate()
        .map(|(k, c)| {
            (
                k,
                luh_without_wrench_in_form(&c.robot, mode, luh::Form::REFINED).cost_key(),
            )
        })
        .collect();
    keyed.sort_by_key(|&(k, cost)| (cost, k));
    let mut keep: Vec<usize> = keyed.into_iter().take(SHORTLIST).map(|(k, _)| k).collect();
    keep.sort_unstable();
    let mut pool: Vec<Option<Candidate>> = pool.into_iter().map(Some).collect();
    keep.into_iter()
        .map(|k| pool[k].take().expect("each kept once"))
        .collect()
}

/// Resolves `choice` for `robot` when generating in `mode`.
pub(crate) fn resolve(robot: &Robot, choice: FrameChoice, mode: Mode) -> Resolved {
    let record = |c: &Candidate| record_all(&c.robot, mode);
    match choice {
        FrameChoice::Dh | FrameChoice::Craig | FrameChoice::AsWritten => {
            let candidate = named(robot, choice).expect("named choice");
            let functions = record(&candidate);
            Resolved { candidate, functions }
        }
        FrameChoice::Optimal | FrameChoice::Thesis => {
            let pool = match choice {
                FrameChoice::Optimal => all_candidates(robot, mode).0,
                _ => {
                    // The thesis: most zeros, then a nonzero element in 1p2*.
                    let all = enumerate(robot);
                    let key = |c: &Candidate| (c.zeros, c.nonzero_1p2);
                    let best = all.iter().map(key).max().expect("at least one candidate");
                    all.into_iter().filter(|c| key(c) == best).collect()
                }
            };
            // Every candidate's module, recorded in parallel; the cheapest kept (ties: the first).
            let modules = parallel::map(&pool, record);
            let best = (0..pool.len())
                .min_by_key(|&k| (total(&modules[k]).cost_key(), k))
                .expect("at least one candidate");
            let functions = modules.into_iter().nth(best).expect("the best candidate");
            let candidate = pool.into_iter().nth(best).expect("the best candidate");
            Resolved { candidate, functions }
        }
    }
}
