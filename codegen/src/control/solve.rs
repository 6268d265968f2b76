// The linear solve of resolved acceleration control, `J x = b` (thesis (7.8),
// (8.1)): numeric, with branches. This file is compiled into symdyn (the
// generic cycle calls it) and its text is copied into every generated module
// that has a control cycle, so both run the very same code. It uses `core`
// only and nothing else of symdyn.

/// A real number as the solver sees it: `f64`, or a counting wrapper that
/// tallies the solver's operations.
pub trait Real:
    Copy
    + PartialOrd
    + core::ops::Add<Output = Self>
    + core::ops::Sub<Output = Self>
    + core::ops::Mul<Output = Self>
    + core::ops::Div<Output = Self>
    + core::ops::Neg<Output = Self>
{
    /// A constant.
    fn of(value: f64) -> Self;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn of(value: f64) -> Self {
        value
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
}

/// When and how much the singularity-robust inverse of Nakamura and Hanafusa
/// (1986) damps: below the manipulability `w0` (Yoshikawa's `w = sqrt(det(J
/// J^T))`) the solve is `x = J^T (J J^T + k^2 I)^-1 b` with `k^2 = k0 (1 -
/// w / w0)^2`; at or above it, the plain solve. `w` is in the units of `J`'s
/// rows (m for the linear ones). `k0 = 0` never damps: at an exactly singular
/// posture the plain solve then gives non-finite values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Damping {
    /// The manipulability below which the solve is damped.
    pub w0: f64,
    /// The largest damping `k^2`, reached at `w = 0`.
    pub k0: f64,
}

impl Damping {
    /// `w0 = 0.01`, `k0 = 0.01` (a damping of up to 0.1 in the units of `J`'s rows).
    pub const DEFAULT: Damping = Damping { w0: 0.01, k0: 0.01 };

    /// No damping: always the plain solve.
    pub const NONE: Damping = Damping { w0: 0.0, k0: 0.0 };
}

/// The solution of `J x = b` and what the solver saw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solution<const N: usize> {
    /// `x`: the joint accelerations.
    pub x: [f64; N],
    /// Yoshikawa's manipulability `sqrt(det(J J^T))` of the task rows.
    pub manipulability: f64,
    /// The damping `k^2` used (0 away from singularities).
    pub damping: f64,
}

/// Solves `J x = b` for the `M` task rows of a Jacobian with `N` joints,
/// `M <= N`: for `M = N` by Gaussian elimination with partial pivoting, for
/// `M < N` the minimum-norm solution `J^T (J J^T)^-1 b` by a Cholesky
/// factorization of `J J^T`; below `damping.w0` the singularity-robust
/// inverse ([`Damping`]). Never panics; an exactly singular `J` without
/// damping gives non-finite values.
pub fn solve<const M: usize, const N: usize>(j: &[[f64; N]; M], b: &[f64; M], damping: &Damping) -> Solution<N> {
    let (x, manipulability, damping) = solve_in::<f64, M, N>(j, b, damping);
    Solution {
        x,
        manipulability,
        damping,
    }
}

/// [`solve`] in any [`Real`]: `(x, manipulability, k^2)`.
pub fn solve_in<R: Real, const M: usize, const N: usize>(
    j: &[[R; N]; M],
    b: &[R; M],
    damping: &Damping,
) -> ([R; N], R, R) {
    let (zero, w0) = (R::of(0.0), R::of(damping.w0));
    if M == N {
        // Square: Gaussian elimination with partial pivoting; w = |det J|.
        let (x, w) = eliminate(j, b);
        if w >= w0 {
            return (x, w, zero);
        }
        let k2 = damping_at(w, damping);
        return (damped(j, b, k2), w, k2);
    }
    // Wide: J J^T is M x M and symmetric positive (semi-)definite; w = sqrt(det(J J^T)).
    let a = gram(j);
    let w = match cholesky(&a, zero) {
        Some((l, w)) if w >= w0 => return (transpose_times(j, &substitute(&l, b)), w, zero),
        Some((_, w)) => w,
        // Not positive definite to rounding: singular.
        None => zero,
    };
    let k2 = damping_at(w, damping);
    (damped_from_gram(j, a, b, k2), w, k2)
}

/// One diagonal block of a block lower-triangular `J` solved: `x` and `|det|`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Block<const M: usize> {
    /// The block's unknowns.
    pub x: [f64; M],
    /// The magnitude of the block's determinant.
    pub det: f64,
}

/// Solves one square diagonal block of a block lower-triangular `J` (its
/// right-hand side already less the columns of the blocks solved before) by
/// Gaussian elimination with partial pivoting. Never panics; a singular block
/// gives non-finite values (and `det` 0), which [`solve_blocks`] replaces.
pub fn solve_block<const M: usize>(j: &[[f64; M]; M], b: &[f64; M]) -> Block<M> {
    let (x, det) = solve_block_in(j, b);
    Block { x, det }
}

/// The solution of a square `J x = b` solved by blocks: `x` from the blocks
/// and `w = |det J|` (the product of the blocks' `det`), kept at or above
/// `damping.w0`; below it, the singularity-robust inverse of the whole `J`,
/// as [`solve`] gives it.
pub fn solve_blocks<const N: usize>(
    x: [f64; N],
    w: f64,
    j: &[[f64; N]; N],
    b: &[f64; N],
    damping: &Damping,
) -> Solution<N> {
    let (x, manipulability, damping) = solve_blocks_in::<f64, N>(x, w, j, b, damping);
    Solution {
        x,
        manipulability,
        damping,
    }
}

/// [`solve_blocks`] in any [`Real`]: `(x, manipulability, k^2)`.
pub fn solve_blocks_in<R: Real, const N: usize>(
    x: [R; N],
    w: R,
    j: &[[R; N]; N],
    b: &[R; N],
    damping: &Damping,
) -> ([R; N], R, R) {
    if w >= R::of(damping.w0) {
        return (x, w, R::of(0.0));
    }
    let k2 = damping_at(w, damping);
    (damped(j, b, k2), w, k2)
}

/// [`solve_block`] in any [`Real`]: `(x, |det|)`.
pub fn solve_block_in<R: Real, const M: usize>(j: &[[R; M]; M], b: &[R; M]) -> ([R; M], R) {
    eliminate(j, b)
}

/// `k^2 = k0 (1 - w / w0)^2` for `w < w0`.
fn damping_at<R: Real>(w: R, damping: &Damping) -> R {
    let s = R::of(1.0) - w / R::of(damping.w0);
    R::of(damping.k0) * s * s
}

/// `J^T (J J^T + k^2 I)^-1 b`; non-finite where `J J^T + k^2 I` is singular.
fn damped<R: Real, const M: usize, const N: usize>(j: &[[R; N]; M], b: &[R; M], k2: R) -> [R; N] {
    damped_from_gram(j, gram(j), b, k2)
}

/// [`damped`] with `a = J J^T` already formed.
fn damped_from_gram<R: Real, const M: usize, const N: usize>(
    j: &[[R; N]; M],
    mut a: [[R; M]; M],
    b: &[R; M],
    k2: R,
) -> [R; N] {
    for (i, row) in a.iter_mut().enumerate() {
        row[i] = row[i] + k2;
    }
    match cholesky(&a, R::of(0.0)) {
        Some((l, _)) => transpose_times(j, &substitute(&l, b)),
        None => [R::of(f64::NAN); N],
    }
}

/// `J J^T`.
fn gram<R: Real, const M: usize, const N: usize>(j: &[[R; N]; M]) -> [[R; M]; M] {
    let mut a = [[R::of(0.0); M]; M];
    for r in 0..M {
        for c in 0..=r {
            let mut s = j[r][0] * j[c][0];
            for k in 1..N {
                s = s + j[r][k] * j[c][k];
            }
            a[r][c] = s;
            a[c][r] = s;
        }
    }
    a
}

/// `J^T y`.
fn transpose_times<R: Real, const M: usize, const N: usize>(j: &[[R; N]; M], y: &[R; M]) -> [R; N] {
    let mut x = [R::of(0.0); N];
    for (k, xk) in x.iter_mut().enumerate() {
        let mut s = j[0][k] * y[0];
        for r in 1..M {
            s = s + j[r][k] * y[r];
        }
        *xk = s;
    }
    x
}

/// The lower Cholesky factor of a symmetric positive definite `a` and the
/// product of its diagonal (`sqrt(det a)`); `None` if a pivot is not above
/// `floor`.
fn cholesky<R: Real, const M: usize>(a: &[[R; M]; M], floor: R) -> Option<([[R; M]; M], R)> {
    let mut l = [[R::of(0.0); M]; M];
    let mut product = R::of(1.0);
    for i in 0..M {
        for k in 0..=i {
            let mut s = a[i][k];
            for p in 0..k {
                s = s - l[i][p] * l[k][p];
            }
            if i == k {
                // (Not above the floor, or NaN.)
                if s.partial_cmp(&floor) != Some(core::cmp::Ordering::Greater) {
                    return None;
                }
                l[i][i] = s.sqrt();
                product = product * l[i][i];
            } else {
                l[i][k] = s / l[k][k];
            }
        }
    }
    Some((l, product))
}

/// `(L L^T)^-1 b` by forward and back substitution.
fn substitute<R: Real, const M: usize>(l: &[[R; M]; M], b: &[R; M]) -> [R; M] {
    let mut y = *b;
    for i in 0..M {
        for p in 0..i {
            y[i] = y[i] - l[i][p] * y[p];
        }
        y[i] = y[i] / l[i][i];
    }
    for i in (0..M).rev() {
        for p in i + 1..M {
            y[i] = y[i] - l[p][i] * y[p];
        }
        y[i] = y[i] / l[i][i];
    }
    y
}

/// `x` with `J x = b` (square `J`) by Gaussian elimination with partial
/// pivoting, and `|det J|` (the product of the pivots' magnitudes). Each
/// pivot is inverted once; the back substitution multiplies by the inverses.
fn eliminate<R: Real, const M: usize, const N: usize>(j: &[[R; N]; M], b: &[R; M]) -> ([R; N], R) {
    let zero = R::of(0.0);
    let mut a = *j;
    let mut rhs = *b;
    let mut inverses = [zero; M];
    let mut det = R::of(1.0);
    for col in 0..M {
        // The largest remaining entry of this column becomes the pivot.
        let mut pivot = col;
        for r in col + 1..M {
            if a[r][col].abs() > a[pivot][col].abs() {
                pivot = r;
            }
        }
        a.swap(pivot, col);
        rhs.swap(pivot, col);
        let p = a[col][col];
        det = det * p;
        // A zero pivot (J exactly singular) gives non-finite values below, not a panic.
        let inverse = R::of(1.0) / p;
        inverses[col] = inverse;
        for r in col + 1..M {
            let factor = a[r][col] * inverse;
            for c in col + 1..N {
                a[r][c] = a[r][c] - factor * a[col][c];
            }
            rhs[r] = rhs[r] - factor * rhs[col];
        }
    }
    let mut x = [zero; N];
    for r in (0..M).rev() {
        let mut s = rhs[r];
        for c in r + 1..N {
            s = s - a[r][c] * x[c];
        }
        x[r] = s * inverses[r];
    }
    // A zero pivot makes the later ones non-finite, and so the product; the
    // determinant is then 0 (partial pivoting took the largest entry left).
    let det = det.abs();
    (x, if det >= zero { det } else { zero })
}
