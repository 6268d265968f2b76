//! Exact Laurent-polynomial arithmetic in `s` with round-off bookkeeping, rational functions,
//! and a polynomial root finder.
//!
//! # Representation
//!
//! The network quantities of chapter 2 are **Laurent polynomials** in `s`: the gains enter as
//! `K'' s + K' + K/s` (2.12)-(2.13) and the impedances as `m s + b + c/s` (2.21)-(2.22), so `P`,
//! `R`, `N_ij` run from `s^-1` to `s^1` and `D_Y`, `H` from `s^-2` to `s^2`. [`Laurent`] stores
//! them as they are (a lowest power and the coefficients upwards) instead of multiplying through
//! by `s^k`. Sums and products are then exact in structure: `D_Y` always spans `s^-2..s^2`, and
//! multiplying by `s^2` (as the thesis does in (2.39)-(2.42) and (2.55)) is [`Laurent::shift`],
//! applied only where a true polynomial is needed (root finding).
//!
//! # Round-off bookkeeping
//!
//! Each coefficient carries a **scale**: the sum of the absolute values of all the products that
//! were added to form it (for an input coefficient, its own absolute value). Addition adds
//! scales, multiplication convolves them. The computed coefficient then differs from the exact
//! one by a few units of round-off times its scale, so a coefficient is taken as **zero** when
//! `abs(c) <= tol * scale`. This gives polynomial identities such as condition (A) `D_Z = 0` a
//! tolerance relative to the size of the terms that cancel, coefficient by coefficient, whatever
//! the units of each power of `s`.

use super::complex::Complex;
use std::ops::{Add, Mul, Neg, Sub};

/// The default relative tolerance for coefficient comparisons: a coefficient is zero when
/// `abs(c) <= DEFAULT_TOLERANCE * scale` (see the module docs). Round-off in the chapter 2 and 3
/// quantities is below `1e-15` of the scale; a real, non-cancelling coefficient is the scale
/// itself.
pub const DEFAULT_TOLERANCE: f64 = 1e-10;

/// A Laurent polynomial `sum_k c_k s^k` for `k = low ..= low + len - 1`, each coefficient with
/// its round-off scale (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Laurent {
    low: i32,
    coef: Vec<f64>,
    scale: Vec<f64>,
}

impl Laurent {
    /// The zero polynomial.
    pub fn zero() -> Laurent {
        Laurent {
            low: 0,
            coef: Vec::new(),
            scale: Vec::new(),
        }
    }

    /// The constant `c`.
    pub fn constant(c: f64) -> Laurent {
        Laurent::new(0, &[c])
    }

    /// `c s^power`.
    pub fn monomial(c: f64, power: i32) -> Laurent {
        Laurent::new(power, &[c])
    }

    /// `sum_i coefficients(i) s^(low + i)`; each scale is the coefficient's absolute value.
    pub fn new(low: i32, coefficients: &[f64]) -> Laurent {
        Laurent {
            low,
            coef: coefficients.to_vec(),
            scale: coefficients.iter().map(|c| c.abs()).collect(),
        }
    }

    /// `m s + b + c/s`: a mass, a damper and a spring as an impedance (force over velocity),
    /// (2.21)-(2.22); the gain triple `K'' s + K' + K/s` of (2.12)-(2.13) has the same form.
    pub fn mass_damper_spring(m: f64, b: f64, c: f64) -> Laurent {
        Laurent::new(-1, &[c, b, m])
    }

    /// The lowest power held (structurally; the coefficient may be zero).
    pub fn low(&self) -> i32 {
        self.low
    }

    /// The highest power held (`low - 1` for the zero polynomial).
    pub fn high(&self) -> i32 {
        self.low + self.coef.len() as i32 - 1
    }

    /// The coefficients from [`Laurent::low`] upwards.
    pub fn coefficients(&self) -> &[f64] {
        &self.coef
    }

    /// The round-off scales of [`Laurent::coefficients`] (module docs).
    pub fn scales(&self) -> &[f64] {
        &self.scale
    }

    /// The coefficient of `s^power` (0 outside the range held).
    pub fn coefficient(&self, power: i32) -> f64 {
        self.index(power).map_or(0.0, |i| self.coef[i])
    }

    /// The round-off scale of the coefficient of `s^power` (0 outside the range held).
    pub fn scale_of(&self, power: i32) -> f64 {
        self.index(power).map_or(0.0, |i| self.scale[i])
    }

    fn index(&self, power: i32) -> Option<usize> {
        let i = power - self.low;
        (i >= 0 && (i as usize) < self.coef.len()).then_some(i as usize)
    }

    /// `s^k` times the polynomial (only the powers move).
    pub fn shift(&self, k: i32) -> Laurent {
        Laurent {
            low: self.low + k,
            ..self.clone()
        }
    }

    /// The value at `s`. At `s = 0` a negative power gives an infinite or NaN result.
    pub fn eval(&self, s: Complex) -> Complex {
        let (p, low) = self.eval_parts(s);
        p * s.powi(low)
    }

    /// `(p(s), low)` with the polynomial `p = s^-low` times `self`, by Horner's rule.
    fn eval_parts(&self, s: Complex) -> (Complex, i32) {
        let mut p = Complex::ZERO;
        for &c in self.coef.iter().rev() {
            p = p * s + c;
        }
        (p, self.low)
    }

    /// True when every coefficient is zero to round-off: `abs(c) <= tol * scale` (module docs).
    pub fn is_negligible(&self, tol: f64) -> bool {
        self.coef.iter().zip(&self.scale).all(|(c, sc)| c.abs() <= tol * sc)
    }

    /// True when `self - other` is negligible: the two agree coefficient by coefficient to `tol`
    /// times the scale of the difference (the sum of both scales).
    pub fn approx_eq(&self, other: &Laurent, tol: f64) -> bool {
        (self - other).is_negligible(tol)
    }

    /// The same polynomial with every negligible coefficient set to exactly zero and the zero
    /// coefficients at both ends dropped, so that [`Laurent::low`] and [`Laurent::high`] are the
    /// powers of the lowest and highest coefficients that are not round-off.
    pub fn trimmed(&self, tol: f64) -> Laurent {
        let keep: Vec<bool> = self
            .coef
            .iter()
            .zip(&self.scale)
            .map(|(c, sc)| c.abs() > tol * sc)
            .collect();
        let Some(first) = keep.iter().position(|&k| k) else {
            return Laurent::zero();
        };
        let last = keep.iter().rposition(|&k| k).unwrap_or(first);
        let coef = (first..=last)
            .map(|i| if keep[i] { self.coef[i] } else { 0.0 })
            .collect();
        let scale = self.scale[first..=last].to_vec();
        Laurent {
            low: self.low + first as i32,
            coef,
            scale,
        }
    }

    /// The roots other than `s = 0` of the polynomial, with round-off coefficients removed first
    /// ([`Laurent::trimmed`] with `tol`): the roots of `s^-l` times `self`, `l` the lowest power
    /// kept. Found by [`polynomial_roots`].
    pub fn nonzero_roots(&self, tol: f64) -> Vec<Complex> {
        polynomial_roots(&self.trimmed(tol).coef)
    }

    /// The product with a real number.
    pub fn scaled(&self, k: f64) -> Laurent {
        Laurent {
            low: self.low,
            coef: self.coef.iter().map(|c| c * k).collect(),
            scale: self.scale.iter().map(|sc| sc * k.abs()).collect(),
        }
    }

    fn combine(&self, other: &Laurent, sign: f64) -> Laurent {
        if other.coef.is_empty() {
            return self.clone();
        }
        if self.coef.is_empty() {
            return other.scaled(sign);
        }
        let low = self.low.min(other.low);
        let high = self.high().max(other.high());
        let n = (high - low + 1) as usize;
        let mut coef = vec![0.0; n];
        let mut scale = vec![0.0; n];
        for (i, (c, sc)) in self.coef.iter().zip(&self.scale).enumerate() {
            let k = (self.low - low) as usize + i;
            coef[k] += c;
            scale[k] += sc;
        }
        for (i, (c, sc)) in other.coef.iter().zip(&other.scale).enumerate() {
            let k = (other.low - low) as usize + i;
            coef[k] += sign * c;
            scale[k] += sc;
        }
        Laurent { low, coef, scale }
    }

    fn product(&self, other: &Laurent) -> Laurent {
        if self.coef.is_empty() || other.coef.is_empty() {
            return Laurent::zero();
        }
        let n = self.coef.len() + other.coef.len() - 1;
        let mut coef = vec![0.0; n];
        let mut scale = vec![0.0; n];
        for i in 0..self.coef.len() {
            for j in 0..other.coef.len() {
                coef[i + j] += self.coef[i] * other.coef[j];
                scale[i + j] += self.scale[i] * other.scale[j];
            }
        }
        Laurent {
            low: self.low + other.low,
            coef,
            scale,
        }
    }
}

impl Add for &Laurent {
    type Output = Laurent;
    fn add(self, o: &Laurent) -> Laurent {
        self.combine(o, 1.0)
    }
}

impl Sub for &Laurent {
    type Output = Laurent;
    fn sub(self, o: &Laurent) -> Laurent {
        self.combine(o, -1.0)
    }
}

impl Mul for &Laurent {
    type Output = Laurent;
    fn mul(self, o: &Laurent) -> Laurent {
        self.product(o)
    }
}

impl Neg for &Laurent {
    type Output = Laurent;
    fn neg(self) -> Laurent {
        Laurent {
            low: self.low,
            coef: self.coef.iter().map(|c| -c).collect(),
            scale: self.scale.clone(),
        }
    }
}

impl Add for Laurent {
    type Output = Laurent;
    fn add(self, o: Laurent) -> Laurent {
        &self + &o
    }
}

impl Sub for Laurent {
    type Output = Laurent;
    fn sub(self, o: Laurent) -> Laurent {
        &self - &o
    }
}

impl Mul for Laurent {
    type Output = Laurent;
    fn mul(self, o: Laurent) -> Laurent {
        &self * &o
    }
}

impl Neg for Laurent {
    type Output = Laurent;
    fn neg(self) -> Laurent {
        -&self
    }
}

impl Mul<f64> for &Laurent {
    type Output = Laurent;
    fn mul(self, k: f64) -> Laurent {
        self.scaled(k)
    }
}

impl Mul<f64> for Laurent {
    type Output = Laurent;
    fn mul(self, k: f64) -> Laurent {
        self.scaled(k)
    }
}

/// A rational function `num(s) / den(s)` of two Laurent polynomials.
#[derive(Clone, Debug, PartialEq)]
pub struct Rational {
    /// Numerator.
    pub num: Laurent,
    /// Denominator.
    pub den: Laurent,
}

impl Rational {
    /// `num / den`.
    pub fn new(num: Laurent, den: Laurent) -> Rational {
        Rational { num, den }
    }

    /// Numerator and denominator with their round-off coefficients removed
    /// ([`Laurent::trimmed`]).
    pub fn trimmed(&self, tol: f64) -> Rational {
        Rational {
            num: self.num.trimmed(tol),
            den: self.den.trimmed(tol),
        }
    }

    /// The value at `s`. The powers of `s` of numerator and denominator are combined before
    /// dividing, so that small `abs(s)` loses no accuracy (and `s = 0` is finite whenever the
    /// lowest powers allow it).
    pub fn eval(&self, s: Complex) -> Complex {
        let (pn, ln) = self.num.eval_parts(s);
        let (pd, ld) = self.den.eval_parts(s);
        pn / pd * s.powi(ln - ld)
    }
}

/// All complex roots of the real polynomial `sum_k c(k) s^k` (coefficients in **ascending**
/// order), with multiplicity. Exact zeros at the top are dropped (the degree is that of the
/// highest nonzero coefficient); exact zeros at the bottom are roots `s = 0`. A constant or zero
/// polynomial has no roots (an empty list).
///
/// Method: the **Aberth-Ehrlich** simultaneous iteration, started on circles from the Newton
/// polygon of the coefficients (as in Bini's MPSolve), each root stopped once `abs(p(z))` is
/// within round-off of its evaluation error bound `eps * sum abs(c_k) abs(z)^k`. Chosen over
/// companion-matrix eigenvalues because it needs no eigenvalue solver (a shifted Hessenberg QR
/// would be several times the code), converges cubically to simple roots from any start, gives
/// every root to nearly full relative accuracy even when the roots span many orders of
/// magnitude (the chapter 2 examples go from 1 to 1e4), and stops on a backward-error test per
/// root. Multiple roots converge linearly and come out to about `sqrt(eps)` relative accuracy
/// (for example the double root `s = -10` of `s^2 + 20 s + 100` in ideal response III); that is
/// ample for a stability verdict. Degrees here are at most 6.
pub fn polynomial_roots(c: &[f64]) -> Vec<Complex> {
    let mut n = c.len();
    while n > 0 && c[n - 1] == 0.0 {
        n -= 1;
    }
    if n <= 1 {
        return Vec::new();
    }
    let zeros = c.iter().take_while(|&&x| x == 0.0).count();
    let mut roots = vec![Complex::ZERO; zeros];
    let c = &c[zeros..n];
    let degree = c.len() - 1;
    if degree == 1 {
        roots.push(Complex::real(-c[0] / c[1]));
        return roots;
    }
    if degree == 0 {
        return roots;
    }
    let a: Vec<f64> = c.iter().map(|x| x / c[degree]).collect();
    roots.extend(aberth(&a));
    roots
}

/// `p(z)`, `p'(z)` and the round-off bound `sum abs(a_k) abs(z)^k` by Horner's rule.
fn horner(a: &[f64], z: Complex) -> (Complex, Complex, f64) {
    let mut p = Complex::ZERO;
    let mut dp = Complex::ZERO;
    let mut bound = 0.0;
    let r = z.abs();
    for &ak in a.iter().rev() {
        dp = dp * z + p;
        p = p * z + ak;
        bound = bound * r + ak.abs();
    }
    (p, dp, bound)
}

/// Initial points on circles whose radii come from the upper convex hull of `(k, log abs(a_k))`.
fn newton_polygon_start(a: &[f64]) -> Vec<Complex> {
    let degree = a.len() - 1;
    let pts: Vec<(usize, f64)> = a
        .iter()
        .enumerate()
        .filter(|(_, x)| **x != 0.0)
        .map(|(k, x)| (k, x.abs().ln()))
        .collect();
    let mut hull: Vec<(usize, f64)> = Vec::new();
    for &p in &pts {
        while hull.len() >= 2 {
            let (k1, y1) = hull[hull.len() - 2];
            let (k2, y2) = hull[hull.len() - 1];
            // Remove the middle point if it lies on or below the chord.
            let cross = (k2 as f64 - k1 as f64) * (p.1 - y1) - (y2 - y1) * (p.0 as f64 - k1 as f64);
            if cross >= 0.0 {
                hull.pop();
            } else {
                break;
            }
        }
        hull.push(p);
    }
    let mut z = Vec::with_capacity(degree);
    let offset = 0.7;
    for pair in hull.windows(2) {
        let ((ki, yi), (kj, yj)) = (pair[0], pair[1]);
        let m = kj - ki;
        let radius = ((yi - yj) / m as f64).exp();
        for l in 0..m {
            let angle = 2.0 * std::f64::consts::PI * (l as f64 / m as f64 + ki as f64 / degree as f64) + offset;
            z.push(Complex::new(radius * angle.cos(), radius * angle.sin()));
        }
    }
    z
}

/// The Aberth-Ehrlich iteration on a monic polynomial of degree at least 2 with `a(0) != 0`.
fn aberth(a: &[f64]) -> Vec<Complex> {
    let degree = a.len() - 1;
    let mut z = newton_polygon_start(a);
    debug_assert_eq!(z.len(), degree);
    let mut done = vec![false; degree];
    for _ in 0..1000 {
        for i in 0..degree {
            if done[i] {
                continue;
            }
            let (p, dp, bound) = horner(a, z[i]);
            if p.abs() <= 4.0 * f64::EPSILON * bound {
                done[i] = true;
                continue;
            }
            let ratio = p / dp;
            let mut sum = Complex::ZERO;
            for j in 0..degree {
                if j != i {
                    sum += (z[i] - z[j]).recip();
                }
            }
            let step = ratio / (Complex::ONE - ratio * sum);
            if step.is_finite() {
                z[i] -= step;
            } else {
                // p'(z) = 0 or two iterates coincide: nudge the point off.
                z[i] = z[i] * Complex::new(1.0 + 1e-3, 1e-3) + Complex::new(1e-9, 1e-9);
            }
        }
        if done.iter().all(|&d| d) {
            break;
        }
    }
    z
}
