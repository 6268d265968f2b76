//! The operation counts of a recorded control cycle, by part, and of its
//! numeric solve (counted by running the solver on a counting number type:
//! its operations do not depend on the values, except for the switch to the
//! damped solve, so each path is counted once).

use std::cell::Cell;

use super::Recorded;
use crate::control::solve::{Damping, Real};
use crate::control::solve_sized;
use crate::count::OpCounts;
use crate::scalar::Section;

/// The parts of a control cycle's operations (`RAC_COUNTS` of a generated module).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct CycleCounts {
    /// Pose, J, J qd and Jdot qd.
    pub(crate) kinematics: OpCounts,
    /// The error, the adjusted acceleration and the right-hand side of (7.8).
    pub(crate) error: OpCounts,
    /// The numeric solve away from singularities.
    pub(crate) solve: OpCounts,
    /// The numeric solve with the singularity-robust inverse.
    pub(crate) damped_solve: OpCounts,
    /// The inverse dynamics' work beyond the kinematics.
    pub(crate) dynamics: OpCounts,
}

impl CycleCounts {
    /// The cycle away from singularities.
    pub(crate) fn total(&self) -> OpCounts {
        self.kinematics.plus(&self.error).plus(&self.solve).plus(&self.dynamics)
    }
}

/// The parts of `rec`, a recorded control cycle: what the solve and the
/// error need is the kinematics and the error (told apart by section); the
/// rest is the inverse dynamics; the solve is counted on its own.
pub(crate) fn cycle_counts(rec: &Recorded) -> CycleCounts {
    let r = &rec.recording;
    let g = &r.graph;
    let system = r.outputs.system.as_ref().expect("a control cycle has a system");
    let mut before: Vec<_> = system.jacobian.ids().into_iter().chain(system.rhs.ids()).collect();
    for (name, value) in &r.outputs.fields {
        if matches!(*name, "error" | "acceleration") {
            before.extend(value.ids());
        }
    }
    let all = g.live(&r.outputs.ids());
    let cycle = g.live(&before);
    let is_error = |i: usize| {
        matches!(
            g.section(crate::symbolic::Id(i as u32)),
            Some(Section::OrientationError | Section::AdjustedAcceleration)
        )
    };
    let mask = |f: &dyn Fn(usize) -> bool| -> Vec<bool> { (0..all.len()).map(f).collect() };
    let kinematics = OpCounts::of_mask(g, &mask(&|i| cycle[i] && !is_error(i)));
    let error = OpCounts::of_mask(g, &mask(&|i| cycle[i] && is_error(i)));
    let dynamics = OpCounts::of_mask(g, &mask(&|i| all[i] && !cycle[i]));
    let n = system.jacobian.ids().len() / system.rows;
    let (solve, damped_solve) = solve_counts(system.rows, n);
    CycleCounts {
        kinematics,
        error,
        solve,
        damped_solve,
        dynamics,
    }
}

thread_local! {
    static TALLY: Cell<OpCounts> = Cell::new(OpCounts::default());
}

fn tally(f: impl FnOnce(&mut OpCounts)) {
    TALLY.with(|t| {
        let mut c = t.get();
        f(&mut c);
        t.set(c);
    });
}

/// A number that counts the operations done with it.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
struct Counted(f64);

macro_rules! counted_op {
    ($trait:ident, $method:ident, $field:ident, $op:tt) => {
        impl std::ops::$trait for Counted {
            type Output = Counted;
            #[allow(clippy::suspicious_arithmetic_impl)] // the tally's `+= 1`
            fn $method(self, o: Counted) -> Counted {
                tally(|c| c.$field += 1);
                Counted(self.0 $op o.0)
            }
        }
    };
}
counted_op!(Add, add, add, +);
counted_op!(Sub, sub, add, -);
counted_op!(Mul, mul, mul, *);
counted_op!(Div, div, div, /);

impl std::ops::Neg for Counted {
    type Output = Counted;
    fn neg(self) -> Counted {
        tally(|c| c.neg += 1);
        Counted(-self.0)
    }
}

impl Real for Counted {
    fn of(value: f64) -> Self {
        Counted(value)
    }
    fn sqrt(self) -> Self {
        tally(|c| c.sqrt += 1);
        Counted(self.0.sqrt())
    }
    fn abs(self) -> Self {
        Counted(self.0.abs())
    }
}

/// The operations of the numeric solve of `rows` task rows for `n` joints:
/// away from singularities, and with the singularity-robust inverse.
pub(crate) fn solve_counts(rows: usize, n: usize) -> (OpCounts, OpCounts) {
    // A well-conditioned system: any values give the same operations.
    let j: Vec<Vec<Counted>> = (0..rows)
        .map(|r| {
            (0..n)
                .map(|c| Counted(1.0 / (1.0 + r as f64 + c as f64) + if r == c { 2.0 } else { 0.0 }))
                .collect()
        })
        .collect();
    let b: Vec<Counted> = (0..rows).map(|r| Counted(1.0 + r as f64)).collect();
    let count = |damping: Damping| {
        TALLY.with(|t| t.set(OpCounts::default()));
        let solved = solve_sized(&j, &b, &damping);
        assert!(solved.is_some(), "a supported size: {rows} x {n}");
        TALLY.with(|t| t.get())
    };
    let plain = count(Damping { w0: 0.0, k0: 0.0 });
    let damped = count(Damping { w0: f64::MAX, k0: 0.01 });
    (plain, damped)
}

#[cfg(test)]
mod tests {
    use super::solve_counts;
    use crate::count::OpCounts;

    /// The solver's operations as derived by hand from its loops.
    /// Square (Gaussian elimination, partial pivoting): below pivot `c` there
    /// are `k = m - 1 - c` rows, each with one multiplication for its factor,
    /// `k` for the row and one for the right-hand side (and `k + 1`
    /// subtractions); each pivot is inverted once and enters `|det J|`; the
    /// back substitution has `m (m - 1) / 2` products and subtractions and
    /// one multiplication by the inverse pivot per row.
    fn square(m: usize) -> OpCounts {
        let below: usize = (0..m).map(|k| k * (k + 2)).sum();
        let below_add: usize = (0..m).map(|k| k * (k + 1)).sum();
        let back = m * (m - 1) / 2;
        OpCounts {
            mul: below + m + back + m,
            add: below_add + back,
            div: m,
            ..OpCounts::default()
        }
    }

    fn ops(mul: usize, add: usize, div: usize, sqrt: usize) -> OpCounts {
        OpCounts {
            mul,
            add,
            div,
            sqrt,
            ..OpCounts::default()
        }
    }

    /// `J J^T`: `m (m + 1) / 2` dot products of length `n`.
    fn gram(m: usize, n: usize) -> OpCounts {
        let dots = m * (m + 1) / 2;
        ops(dots * n, dots * (n - 1), 0, 0)
    }

    /// The Cholesky factor: `sum_i i (i + 1) / 2` products and subtractions,
    /// `m` square roots, `m (m - 1) / 2` divisions, and `m` products for the
    /// determinant's square root.
    fn cholesky(m: usize) -> OpCounts {
        let factor: usize = (0..m).map(|i| i * (i + 1) / 2).sum();
        ops(factor + m, factor, m * (m - 1) / 2, m)
    }

    /// Forward and back substitution.
    fn substitutions(m: usize) -> OpCounts {
        ops(m * (m - 1), m * (m - 1), 2 * m, 0)
    }

    /// `J^T y`: `n` dot products of length `m`.
    fn transpose_times(m: usize, n: usize) -> OpCounts {
        ops(n * m, n * (m - 1), 0, 0)
    }

    /// Wide (`m < n`): the minimum-norm solution through `J J^T`.
    fn wide(m: usize, n: usize) -> OpCounts {
        gram(m, n)
            .plus(&cholesky(m))
            .plus(&substitutions(m))
            .plus(&transpose_times(m, n))
    }

    /// The damped solve: what finds `w` (the elimination, or `J J^T` and its
    /// factor), `k^2 = k0 (1 - w / w0)^2` (two products, a subtraction, a
    /// division), `J J^T + k^2 I` (`J J^T` formed again for a square `J`) and
    /// the minimum-norm solve on it.
    fn damped(m: usize, n: usize) -> OpCounts {
        let found = if m == n {
            square(m)
        } else {
            gram(m, n).plus(&cholesky(m))
        };
        let schedule = ops(2, 1, 1, 0);
        let gram_again = if m == n { gram(m, n) } else { OpCounts::default() };
        let shift = ops(0, m, 0, 0);
        found
            .plus(&schedule)
            .plus(&gram_again)
            .plus(&shift)
            .plus(&cholesky(m))
            .plus(&substitutions(m))
            .plus(&transpose_times(m, n))
    }

    #[test]
    fn the_solve_counts_are_those_of_its_loops() {
        for n in 1..=8 {
            for m in 1..=n.min(6) {
                let (plain, with_damping) = solve_counts(m, n);
                let want = if m == n { square(m) } else { wide(m, n) };
                assert_eq!(plain, want, "{m} x {n} plain");
                assert_eq!(with_damping, damped(m, n), "{m} x {n} damped");
            }
        }
        // The PUMA 560's: 112 mul, 85 add, 6 div (the thesis counts 139 mul,
        // 6 div, 127 add for its elimination with the orientation error).
        assert_eq!(
            solve_counts(6, 6).0,
            OpCounts {
                mul: 112,
                add: 85,
                div: 6,
                ..OpCounts::default()
            }
        );
    }
}
