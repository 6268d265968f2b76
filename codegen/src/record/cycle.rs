//! The operation counts of a recorded control cycle, by part, and of its
//! numeric solve (counted by running the solver on a counting number type:
//! its operations do not depend on the values, except for the switch to the
//! damped solve, so each path is counted once).

use std::cell::Cell;

use super::Recorded;
use crate::control::solve::{Damping, Real, solve_block_in, solve_blocks_in};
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
    let by_blocks = |i: usize| g.section(crate::symbolic::Id(i as u32)) == Some(Section::SolveByBlocks);
    let kinematics = OpCounts::of_mask(g, &mask(&|i| cycle[i] && !is_error(i)));
    let error = OpCounts::of_mask(g, &mask(&|i| cycle[i] && is_error(i)));
    let dynamics = OpCounts::of_mask(g, &mask(&|i| all[i] && !cycle[i] && !by_blocks(i)));
    let n = system.jacobian.ids().len() / system.rows;
    let (solve, damped_solve) = match &system.blocks {
        None => solve_counts(system.rows, n),
        Some(blocks) => {
            // The recorded updates of the right-hand sides and |det J|, then
            // the numeric calls.
            let updates = OpCounts::of_mask(g, &mask(&|i| all[i] && by_blocks(i)));
            let sizes: Vec<usize> = blocks.diagonal.iter().map(|d| d.size).collect();
            let (plain, damped) = block_solve_counts(&sizes);
            (updates.plus(&plain), updates.plus(&damped))
        }
    };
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

/// The operations of the numeric calls of a solve by blocks of `sizes`
/// (`solve_block` per block, then `solve_blocks`): away from singularities,
/// and with the singularity-robust inverse of the whole square `J`.
pub(crate) fn block_solve_counts(sizes: &[usize]) -> (OpCounts, OpCounts) {
    fn block<const M: usize>() {
        let (j, b) = system::<M>();
        let _ = solve_block_in::<Counted, M>(&j, &b);
    }
    fn assemble<const N: usize>(damping: Damping) {
        let (j, b) = system::<N>();
        let _ = solve_blocks_in::<Counted, N>(b, Counted(1.0), &j, &b, &damping);
    }
    macro_rules! sized {
        ($f:ident, $size:expr $(, $arg:expr)?) => {
            match $size {
                1 => $f::<1>($($arg)?),
                2 => $f::<2>($($arg)?),
                3 => $f::<3>($($arg)?),
                4 => $f::<4>($($arg)?),
                5 => $f::<5>($($arg)?),
                6 => $f::<6>($($arg)?),
                size => panic!("a block of {size} rows: six at most"),
            }
        };
    }
    let counted = |f: &dyn Fn()| {
        TALLY.with(|t| t.set(OpCounts::default()));
        f();
        TALLY.with(|t| t.get())
    };
    let n: usize = sizes.iter().sum();
    let blocks = sizes
        .iter()
        .fold(OpCounts::default(), |sum, &m| sum.plus(&counted(&|| sized!(block, m))));
    let plain = blocks.plus(&counted(&|| sized!(assemble, n, Damping { w0: 0.0, k0: 0.0 })));
    let damped = blocks.plus(&counted(&|| sized!(assemble, n, Damping { w0: f64::MAX, k0: 0.01 })));
    (plain, damped)
}

/// A well-conditioned `M x M` system of counting numbers (any values give
/// the same operations).
fn system<const M: usize>() -> ([[Counted; M]; M], [Counted; M]) {
    let j = std::array::from_fn(|r| {
        std::array::from_fn(|c| Counted(1.0 / (1.0 + r as f64 + c as f64) + if r == c { 2.0 } else { 0.0 }))
    });
    (j, std::array::from_fn(|r| Counted(1.0 + r as f64)))
}

#[cfg(test)]
mod tests {
    use super::{block_solve_counts, solve_counts};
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
        // By blocks: each block's elimination; assembling costs nothing away
        // from singularities (one comparison), and with damping it is the
        // damped path of the whole system without its elimination.
        for sizes in [&[3, 3][..], &[1, 2, 3], &[2, 2], &[1, 1, 1, 1, 1, 1]] {
            let n: usize = sizes.iter().sum();
            let blocks = sizes.iter().fold(OpCounts::default(), |s, &m| s.plus(&square(m)));
            let (plain, with_damping) = block_solve_counts(sizes);
            assert_eq!(plain, blocks, "{sizes:?} plain");
            let without_elimination = OpCounts {
                mul: damped(n, n).mul - square(n).mul,
                add: damped(n, n).add - square(n).add,
                div: damped(n, n).div - square(n).div,
                sqrt: damped(n, n).sqrt,
                ..OpCounts::default()
            };
            assert_eq!(with_damping, blocks.plus(&without_elimination), "{sizes:?} damped");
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
