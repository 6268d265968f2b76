//! The control half of the thesis, beside the recursions and written like
//! them: once over [`Scalar`](crate::recursions::Scalar), so that a control
//! cycle is recorded, folded, counted and emitted like the kinematics and
//! dynamics, and importing only the recursions (never the graph or the
//! emitter).
//!
//! - [`rac`]: resolved acceleration control, chapters 7 and 8;
//! - [`bilateral`]: the master-slave laws of chapters 2, 3, 5 and 6;
//! - [`solve`]: the numeric solve of `J qdd = b` the cycle needs (Gaussian
//!   elimination with partial pivoting, the minimum-norm solution, the
//!   singularity-robust inverse), the same code in symdyn and in generated modules;
//! - [`Task`]: which components of the tool's motion a cycle controls.

pub mod bilateral;
pub mod integrate;
pub mod rac;
/// The numeric solve of `J x = b` (thesis (7.8)): the one step of a control
/// cycle with branches (the pivot search, the damping switch), so written for
/// numbers only. Its text is also copied into the generated modules.
pub mod solve;

use crate::model::{Robot, TaskComponent};
use solve::{Damping, Real, solve_in};

/// The most joints a control cycle is made for (the sizes [`solve_sized`] knows).
pub const MAX_JOINTS: usize = 8;

/// [`solve_in`] for the sizes of the arms in use (1 to [`MAX_JOINTS`] joints,
/// at most 6 task rows), from rows held in vectors: `(x, manipulability,
/// k^2)`, or `None` for another size.
pub fn solve_sized<R: Real>(j: &[Vec<R>], b: &[R], damping: &Damping) -> Option<(Vec<R>, R, R)> {
    fn fixed<R: Real, const M: usize, const N: usize>(j: &[Vec<R>], b: &[R], d: &Damping) -> (Vec<R>, R, R) {
        let jm: [[R; N]; M] = std::array::from_fn(|r| std::array::from_fn(|c| j[r][c]));
        let bm: [R; M] = std::array::from_fn(|r| b[r]);
        let (x, w, k2) = solve_in::<R, M, N>(&jm, &bm, d);
        (x.to_vec(), w, k2)
    }
    let n = j.first().map_or(0, Vec::len);
    if b.len() != j.len() || j.iter().any(|row| row.len() != n) {
        return None;
    }
    macro_rules! by_size {
        ($($m:literal: [$($n:literal),*]),*) => {
            match (j.len(), n) {
                $($(($m, $n) => Some(fixed::<R, $m, $n>(j, b, damping)),)*)*
                _ => None,
            }
        };
    }
    by_size!(
        1: [1, 2, 3, 4, 5, 6, 7, 8],
        2: [2, 3, 4, 5, 6, 7, 8],
        3: [3, 4, 5, 6, 7, 8],
        4: [4, 5, 6, 7, 8],
        5: [5, 6, 7, 8],
        6: [6, 7, 8]
    )
}

/// The components of the tool's motion a cycle controls: rows of the 6 x n
/// world-frame Jacobian, in the order x, y, z, rx, ry, rz.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Task {
    rows: Vec<usize>,
}

impl Task {
    /// All six components.
    pub fn full() -> Task {
        Task { rows: (0..6).collect() }
    }

    /// The components given (sorted, duplicates dropped).
    pub fn of(components: &[TaskComponent]) -> Task {
        let mut rows: Vec<usize> = components.iter().map(|c| c.row()).collect();
        rows.sort_unstable();
        rows.dedup();
        Task { rows }
    }

    /// The task of `robot`: its file's `task`, else all six components for an
    /// arm of six or more joints; `None` for a smaller arm without one (which
    /// components it should control is the user's choice) and for an arm of
    /// more than [`MAX_JOINTS`] joints.
    pub fn of_robot(robot: &Robot) -> Option<Task> {
        if robot.dof() > MAX_JOINTS {
            return None;
        }
        match &robot.task {
            Some(components) => Some(Task::of(components)),
            None if robot.dof() >= 6 => Some(Task::full()),
            None => None,
        }
    }

    /// The rows, ascending.
    pub fn rows(&self) -> &[usize] {
        &self.rows
    }

    /// The number of components.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// Whether it has no component.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The components.
    pub fn components(&self) -> Vec<TaskComponent> {
        self.rows.iter().map(|&r| TaskComponent::ALL[r]).collect()
    }
}
