//! Passivity from the scattering matrix (2.56)-(2.59), and the closed form (3.28)-(3.32) for the
//! law with intervenient impedance (3.22)-(3.23), with the typos of (3.30) corrected.
//!
//! The two-port is passive when `sigma_max(S(jw)) <= 1` at every frequency (2.58) **and** `S` is
//! analytic in the right half-plane (CONTROL.md 4.6). The first is checked on a frequency grid,
//! the second from the roots of the denominator of (2.59) as formed, before any cancellation
//! with the numerators: a cancelled unstable mode (for example the error dynamics with
//! `k1 < 0` when `lambda = 0`, which the ports cannot see) is internal instability and counts
//! as not passive.

use super::AnalysisError;
use super::complex::Complex;
use super::law::IntervenientParams;
use super::polynomial::DEFAULT_TOLERANCE;
use super::two_port::{MARGINAL_DAMPING, TwoPort};

/// The tolerance of the passivity verdict: passive when `max sigma_max <= 1 + 1e-9`. Laws built
/// to be lossless ((3.17)-(3.18), `b^ = 0` or `lambda = 0` in (3.22)-(3.23)) have
/// `sigma_max = 1` exactly, at every frequency or in the limits, so a strict `< 1` would be wrong
/// (CONTROL.md pitfall 20).
pub const PASSIVITY_TOLERANCE: f64 = 1e-9;

/// Frequencies (rad/s) at which `S(jw)` is evaluated.
#[derive(Clone, Debug, PartialEq)]
pub struct FrequencyGrid {
    points: Vec<f64>,
}

impl FrequencyGrid {
    /// `n` points from `10^lo` to `10^hi`, evenly spaced in `log10 w` (like numpy's `logspace`;
    /// `n = 1` gives `10^lo`).
    pub fn logspace(lo: f64, hi: f64, n: usize) -> FrequencyGrid {
        let step = if n > 1 { (hi - lo) / (n - 1) as f64 } else { 0.0 };
        FrequencyGrid {
            points: (0..n).map(|i| 10f64.powf(lo + step * i as f64)).collect(),
        }
    }

    /// CONTROL.md 4.6: `logspace(-3, 5, 4001)` rad/s.
    pub fn thesis() -> FrequencyGrid {
        FrequencyGrid::logspace(-3.0, 5.0, 4001)
    }

    /// Any frequencies (rad/s, expected positive and increasing).
    pub fn from_points(points: Vec<f64>) -> FrequencyGrid {
        FrequencyGrid { points }
    }

    /// The frequencies.
    pub fn points(&self) -> &[f64] {
        &self.points
    }
}

impl Default for FrequencyGrid {
    /// [`FrequencyGrid::thesis`].
    fn default() -> FrequencyGrid {
        FrequencyGrid::thesis()
    }
}

/// The singular values `[sigma_max, sigma_min]` of a complex 2 x 2 matrix.
///
/// Method: a complex Givens rotation makes the matrix upper triangular, diagonal phase factors
/// make it real and non-negative (neither changes the singular values), and LAPACK's `dlas2`
/// formula gives the singular values of the real triangle to a few ulps relative, also when they
/// are nearly equal (the lossless case `sigma_max = sigma_min = 1`, where the textbook
/// `sqrt(F^2 - 4 det^2)` form loses half the digits).
pub fn singular_values(m: &[[Complex; 2]; 2]) -> [f64; 2] {
    let (a, b, c, d) = (m[0][0], m[0][1], m[1][0], m[1][1]);
    let r11 = a.abs().hypot(c.abs());
    if r11 == 0.0 {
        // First column zero: the singular values are the norm of the second column and 0.
        return [b.abs().hypot(d.abs()), 0.0];
    }
    // G = [[conj(a), conj(c)], [-c, a]] / r11 is unitary and G [a; c] = [r11; 0].
    let r12 = (a.conj() * b + c.conj() * d) / r11;
    let r22 = (a * d - c * b) / r11;
    let [smax, smin] = dlas2(r11, r12.abs(), r22.abs());
    [smax, smin]
}

/// Singular values `[max, min]` of `[[f, g], [0, h]]` (LAPACK `dlas2`).
fn dlas2(f: f64, g: f64, h: f64) -> [f64; 2] {
    let (fa, ga, ha) = (f.abs(), g.abs(), h.abs());
    let (fhmn, fhmx) = (fa.min(ha), fa.max(ha));
    if fhmn == 0.0 {
        let smax = if fhmx == 0.0 {
            ga
        } else {
            fhmx.max(ga) * (1.0 + (fhmx.min(ga) / fhmx.max(ga)).powi(2)).sqrt()
        };
        return [smax, 0.0];
    }
    if ga < fhmx {
        let as_ = 1.0 + fhmn / fhmx;
        let at = (fhmx - fhmn) / fhmx;
        let au = (ga / fhmx).powi(2);
        let c = 2.0 / ((as_ * as_ + au).sqrt() + (at * at + au).sqrt());
        [fhmx / c, fhmn * c]
    } else {
        let au = fhmx / ga;
        if au == 0.0 {
            [ga, (fhmn * fhmx) / ga]
        } else {
            let as_ = 1.0 + fhmn / fhmx;
            let at = (fhmx - fhmn) / fhmx;
            let c = 1.0 / ((1.0 + (as_ * au).powi(2)).sqrt() + (1.0 + (at * au).powi(2)).sqrt());
            [ga / (c + c), 2.0 * (fhmn * c) * au]
        }
    }
}

/// The passivity verdict of a two-port.
#[derive(Clone, Debug, PartialEq)]
pub struct PassivityReport {
    /// The largest `sigma_max(S(jw))` on the grid (`inf` if `S` is not finite at a grid point).
    /// Where the denominator of (2.59) vanishes on the axis (a pole on it, cancelled by the
    /// numerators or not) `S` is `0/0` or infinite and the value there means nothing; such a
    /// two-port has `stable_poles == false`.
    pub max_singular_value: f64,
    /// The grid frequency (rad/s) where it occurs.
    pub at_frequency: f64,
    /// When the grid maximum is not at an end of the grid: the maximum refined between the two
    /// neighbouring grid points by golden-section search in `log w`, as `(w, sigma_max)`.
    pub refined_maximum: Option<(f64, f64)>,
    /// The largest real part of a pole of `S` (a root, other than `s = 0`, of
    /// `D_Y + N11 + N22 + D_Z`; see the module docs); `None` when it has none.
    pub max_pole_real_part: Option<f64>,
    /// Every pole in the open left half-plane, with a damping ratio `-Re p/abs(p)` above
    /// [`MARGINAL_DAMPING`] (a pole closer to the axis is taken as on it, as in
    /// [`TwoPort::stability`]).
    pub stable_poles: bool,
    /// `max_singular_value <= 1 + tolerance` and `stable_poles`.
    pub passive: bool,
}

/// `sigma_max(S(jw))` of (2.59) on the grid, the right-half-plane pole check and the verdict
/// with the given tolerance (use [`PASSIVITY_TOLERANCE`]).
///
/// The six polynomials are first rid of round-off coefficients ([`TwoPort::trimmed`] with
/// [`DEFAULT_TOLERANCE`]), so that an identically vanishing `D_Y` or `D_Z` (ideal responses)
/// contributes exactly zero at high frequency instead of round-off times `w^2`.
///
/// Errors: an empty grid.
pub fn passivity(two_port: &TwoPort, grid: &FrequencyGrid, tolerance: f64) -> Result<PassivityReport, AnalysisError> {
    if grid.points.is_empty() {
        return Err(AnalysisError::InvalidSettings(
            "the frequency grid is empty".to_string(),
        ));
    }
    let tp = two_port.trimmed(DEFAULT_TOLERANCE);
    let sigma = |w: f64| {
        let s = singular_values(&tp.scattering_matrix(Complex::on_axis(w)))[0];
        if s.is_nan() { f64::INFINITY } else { s }
    };
    let values: Vec<f64> = grid.points.iter().map(|&w| sigma(w)).collect();
    let (imax, &max_singular_value) = values
        .iter()
        .enumerate()
        .max_by(|x, y| x.1.total_cmp(y.1))
        .expect("grid not empty");
    let at_frequency = grid.points[imax];
    let refined_maximum = (imax > 0 && imax + 1 < values.len() && max_singular_value.is_finite())
        .then(|| golden_section_max(&sigma, grid.points[imax - 1], grid.points[imax + 1]));
    let poles = tp.scattering_denominator().nonzero_roots(DEFAULT_TOLERANCE);
    let max_pole_real_part = poles.iter().map(|r| r.re).reduce(f64::max);
    let stable_poles = poles.iter().all(|r| r.re < -MARGINAL_DAMPING * r.abs());
    let passive = max_singular_value <= 1.0 + tolerance && stable_poles;
    Ok(PassivityReport {
        max_singular_value,
        at_frequency,
        refined_maximum,
        max_pole_real_part,
        stable_poles,
        passive,
    })
}

/// The maximum of a unimodal `f` on `[lo, hi]` (both > 0), searched in `log w`: `(w, f(w))`.
fn golden_section_max(f: &impl Fn(f64) -> f64, lo: f64, hi: f64) -> (f64, f64) {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (lo.ln(), hi.ln());
    let mut x1 = b - g * (b - a);
    let mut x2 = a + g * (b - a);
    let (mut f1, mut f2) = (f(x1.exp()), f(x2.exp()));
    for _ in 0..80 {
        if f1 >= f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = f(x1.exp());
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = f(x2.exp());
        }
    }
    if f1 >= f2 { (x1.exp(), f1) } else { (x2.exp(), f2) }
}

/// `A(s) = s + k1 + k2/s` and `B(s) = m^ s + b^ + c^/s` of (3.30).
fn a_and_b(p: &IntervenientParams, s: Complex) -> (Complex, Complex) {
    let inv = s.recip();
    (s + p.k1 + inv * p.k2, s * p.m_hat + p.b_hat + inv * p.c_hat)
}

/// The scattering matrix of (3.22)-(3.23) in closed form, (3.30) corrected (CONTROL.md 4.7):
/// `S = [[alpha, beta], [beta, alpha]] / ((A + lambda/2)(B + 2))` with `alpha = A B - lambda`,
/// `beta = 2 A - (lambda/2) B`, `A = s + k1 + k2/s`, `B = m^ s + b^ + c^/s`. The printed (3.30)
/// has `k2/2`, `c^/2` for `k2/s`, `c^/s` in the denominator and lacks the `lambda` in `beta`.
/// It depends on neither the arm parameters nor the force gains `k_mf`, `k_sf`.
pub fn intervenient_scattering_matrix(p: &IntervenientParams, s: Complex) -> [[Complex; 2]; 2] {
    let (a, b) = a_and_b(p, s);
    let half = p.lambda / 2.0;
    let den = (a + half) * (b + 2.0);
    let alpha = (a * b - p.lambda) / den;
    let beta = (a * 2.0 - b * half) / den;
    [[alpha, beta], [beta, alpha]]
}

/// `[sigma_1, sigma_2]` of (3.31)-(3.32): `sigma_1 = abs(B - 2)/abs(B + 2)` (the eigenvalue
/// `(alpha - beta)/den` of the symmetric `S`), `sigma_2 = abs(A - lambda/2)/abs(A + lambda/2)`
/// (the eigenvalue `(alpha + beta)/den`). In this order, not sorted.
pub fn intervenient_singular_values(p: &IntervenientParams, s: Complex) -> [f64; 2] {
    let (a, b) = a_and_b(p, s);
    let half = p.lambda / 2.0;
    [(b - 2.0).abs() / (b + 2.0).abs(), (a - half).abs() / (a + half).abs()]
}

/// The parameter conditions of CONTROL.md 4.7 for the passivity of (3.22)-(3.23), derived from
/// (3.31)-(3.32) on `s = j w` (`Re A = k1`, `Re B = b^`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct IntervenientPassivity {
    /// `sigma_1 <= 1` at every `w` iff `b^ >= 0`.
    pub impedance_bounded: bool,
    /// `sigma_2 <= 1` at every `w` iff `lambda k1 >= 0`.
    pub position_loop_bounded: bool,
    /// No pole in the closed right half-plane: `s^2 + (k1 + lambda/2) s + k2` Hurwitz
    /// (`k1 + lambda/2 > 0`, `k2 > 0`) and `m^ s^2 + (b^ + 2) s + c^` without roots in
    /// `Re s >= 0` other than a root `s = 0`, which `B + 2` cancels (`m^ >= 0`, `c^ >= 0`,
    /// `b^ + 2 > 0`).
    pub analytic: bool,
    /// All three.
    pub passive: bool,
}

/// The conditions of CONTROL.md 4.7 for these parameters.
pub fn intervenient_passivity(p: &IntervenientParams) -> IntervenientPassivity {
    let impedance_bounded = p.b_hat >= 0.0;
    let position_loop_bounded = p.lambda * p.k1 >= 0.0;
    let analytic = p.k2 > 0.0 && p.k1 + p.lambda / 2.0 > 0.0 && p.m_hat >= 0.0 && p.c_hat >= 0.0 && p.b_hat + 2.0 > 0.0;
    IntervenientPassivity {
        impedance_bounded,
        position_loop_bounded,
        analytic,
        passive: impedance_bounded && position_loop_bounded && analytic,
    }
}
