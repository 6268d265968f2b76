//! The performance indices of maneuverability `J_p`, `J_f` (2.43)-(2.46) and their relative
//! forms (2.51)-(2.52), and the adaptive quadrature that computes them.
//!
//! `J_p = integral_{w_min}^{w_max} abs(G_mp(jw) - G_sp(jw)) W(w) dw` and likewise `J_f` with
//! `G_mf - G_sf`, where `W(w) = abs(1/(1 + j w T))` is the gain of a first-order lag (2.45)-(2.46).
//! The thesis's "`w_max = 100 (Hz)`, `1/T = 50 (Hz)`" (L804) is ambiguous; the default is
//! CONTROL.md 4.4's interpretation A: `w` in rad/s, `w_max = 2 pi 100`, `T = 1/(2 pi 50)`
//! ([`IndexSettings::interpretation_a`]). `J_p` is then in m/(N s) and `J_f` in 1/s.

use super::AnalysisError;
use super::complex::Complex;
use super::polynomial::{DEFAULT_TOLERANCE, Rational};
use super::two_port::{Impedance, Object, TwoPort};
use std::f64::consts::PI;

/// The frequency weight `W(w)` of (2.43)-(2.44).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Weight {
    /// `W = 1`.
    Unit,
    /// `W = abs(1/(1 + j w T)) = 1/sqrt(1 + (w T)^2)`, the first-order lag of (2.45)-(2.46).
    FirstOrderLag {
        /// The time constant `T` (s).
        time_constant: f64,
    },
}

impl Weight {
    /// `W(w)` for `w` in rad/s.
    pub fn at(&self, w: f64) -> f64 {
        match self {
            Weight::Unit => 1.0,
            Weight::FirstOrderLag { time_constant } => 1.0 / (w * time_constant).hypot(1.0),
        }
    }
}

/// The variable integrated over.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrequencyUnit {
    /// `dw`, `w` in rad/s (interpretations A and C).
    RadPerSecond,
    /// `df` with `f = w/(2 pi)` in Hz (interpretation B): every index is the rad/s one divided
    /// by `2 pi`.
    Hertz,
}

/// Settings of the adaptive Gauss-Kronrod quadrature ([`integrate`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quadrature {
    /// Stop when the error estimate is below `rel_tol` times the integral...
    pub rel_tol: f64,
    /// ...or below `abs_tol` (in the units of the integral; it matters only for integrals near
    /// zero, such as `J_p` of a law with ideal response I, whose integrand is round-off).
    pub abs_tol: f64,
    /// The most subintervals before giving up.
    pub max_intervals: usize,
}

impl Default for Quadrature {
    /// `rel_tol = 1e-10`, `abs_tol = 1e-12`, 2000 intervals (as scipy's `quad` in CONTROL.md 4.4).
    fn default() -> Quadrature {
        Quadrature {
            rel_tol: 1e-10,
            abs_tol: 1e-12,
            max_intervals: 2000,
        }
    }
}

/// Range, weight and measure of the indices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IndexSettings {
    /// Lower limit (rad/s) (0 in (2.45)-(2.46); the quadrature never evaluates an end point).
    pub w_min: f64,
    /// Upper limit `w_max` (rad/s).
    pub w_max: f64,
    /// The weight `W(w)`.
    pub weight: Weight,
    /// Integrate over `w` or over `f = w/(2 pi)`.
    pub unit: FrequencyUnit,
    /// The quadrature's tolerances.
    pub quadrature: Quadrature,
}

impl IndexSettings {
    /// Interpretation A (the reference): `w_max = 2 pi 100 rad/s`, `T = 1/(2 pi 50) s`, over `w`.
    pub fn interpretation_a() -> IndexSettings {
        IndexSettings {
            w_min: 0.0,
            w_max: 2.0 * PI * 100.0,
            weight: Weight::FirstOrderLag {
                time_constant: 1.0 / (2.0 * PI * 50.0),
            },
            unit: FrequencyUnit::RadPerSecond,
            quadrature: Quadrature::default(),
        }
    }

    /// Interpretation B: as A, but over `f` in Hz (every value is A's divided by `2 pi`).
    pub fn interpretation_b() -> IndexSettings {
        IndexSettings {
            unit: FrequencyUnit::Hertz,
            ..IndexSettings::interpretation_a()
        }
    }

    /// Interpretation C: the literal numbers in rad/s, `w_max = 100`, `T = 1/50`.
    pub fn interpretation_c() -> IndexSettings {
        IndexSettings {
            w_max: 100.0,
            weight: Weight::FirstOrderLag {
                time_constant: 1.0 / 50.0,
            },
            ..IndexSettings::interpretation_a()
        }
    }

    fn check(&self) -> Result<(), AnalysisError> {
        let bad = |what: &str| Err(AnalysisError::InvalidSettings(what.to_string()));
        if !(self.w_min.is_finite() && self.w_max.is_finite() && self.w_min >= 0.0 && self.w_max > self.w_min) {
            return bad("the range needs finite 0 <= w_min < w_max");
        }
        if let Weight::FirstOrderLag { time_constant } = self.weight
            && !(time_constant.is_finite() && time_constant >= 0.0)
        {
            return bad("the lag's time constant T must be finite and >= 0");
        }
        let q = &self.quadrature;
        if !(q.rel_tol >= 0.0 && q.abs_tol >= 0.0 && (q.rel_tol > 0.0 || q.abs_tol > 0.0) && q.max_intervals >= 1) {
            return bad("the quadrature needs tolerances >= 0, not both 0, and at least one interval");
        }
        Ok(())
    }
}

impl Default for IndexSettings {
    /// [`IndexSettings::interpretation_a`].
    fn default() -> IndexSettings {
        IndexSettings::interpretation_a()
    }
}

/// The indices (2.45)-(2.46) and (2.51)-(2.52) of one law, object and operator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Indices {
    /// `J_p` (2.45) (m/(N s) in interpretation A).
    pub j_p: f64,
    /// `J_f` (2.46) (1/s in interpretation A).
    pub j_f: f64,
    /// Relative `J_p` (2.51); `None` for `Z_L = 0` and `Z_L = infinity` (L831).
    pub j_p_relative: Option<f64>,
    /// Relative `J_f` (2.52); `None` for `Z_L = 0` and `Z_L = infinity`.
    pub j_f_relative: Option<f64>,
}

/// `J_p`, `J_f` and their relative forms for a two-port between an operator and an object.
///
/// Each difference is formed as one rational function (numerator and denominator polynomials,
/// [`TwoPort::position_difference`] and the like) and rid of round-off coefficients
/// ([`Rational::trimmed`] with [`DEFAULT_TOLERANCE`]) before it is integrated, so that a law
/// with an ideal response gets an index of exactly 0 where the difference vanishes identically.
pub fn performance_indices(
    two_port: &TwoPort,
    object: &Object,
    operator: &Impedance,
    settings: &IndexSettings,
) -> Result<Indices, AnalysisError> {
    let tol = DEFAULT_TOLERANCE;
    let rel_p = two_port
        .relative_position_difference(object, operator)
        .map(|r| r.trimmed(tol));
    let rel_f = two_port
        .relative_force_difference(object, operator)
        .map(|r| r.trimmed(tol));
    Ok(Indices {
        j_p: weighted_integral(&two_port.position_difference(object, operator).trimmed(tol), settings)?,
        j_f: weighted_integral(&two_port.force_difference(object, operator).trimmed(tol), settings)?,
        j_p_relative: rel_p.map(|r| weighted_integral(&r, settings)).transpose()?,
        j_f_relative: rel_f.map(|r| weighted_integral(&r, settings)).transpose()?,
    })
}

/// `integral abs(F(jw)) W(w) dw` over the settings' range (divided by `2 pi` for
/// [`FrequencyUnit::Hertz`]).
pub fn weighted_integral(f: &Rational, settings: &IndexSettings) -> Result<f64, AnalysisError> {
    settings.check()?;
    let integrand = |w: f64| f.eval(Complex::on_axis(w)).abs() * settings.weight.at(w);
    let value = integrate(integrand, settings.w_min, settings.w_max, &settings.quadrature)?.value;
    Ok(match settings.unit {
        FrequencyUnit::RadPerSecond => value,
        FrequencyUnit::Hertz => value / (2.0 * PI),
    })
}

/// A definite integral and its error estimate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Integral {
    /// The value.
    pub value: f64,
    /// The estimated absolute error (sum over the subintervals of `abs(K15 - G7)`, at least the
    /// round-off level `50 eps integral abs(f)` of each).
    pub error_estimate: f64,
    /// The number of subintervals used.
    pub intervals: usize,
}

/// Nodes of the 15-point Kronrod rule on [-1, 1] (the positive half; odd indices are the
/// 7-point Gauss nodes), QUADPACK `qk15`.
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Weights of the 15-point Kronrod rule for [`XGK`].
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Weights of the 7-point Gauss rule for `XGK(1), XGK(3), XGK(5), XGK(7)`.
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// One Gauss-Kronrod 7-15 panel: `(K15 value, error estimate)`.
fn kronrod_panel(f: &impl Fn(f64) -> f64, a: f64, b: f64) -> Result<(f64, f64), AnalysisError> {
    let c = 0.5 * (a + b);
    let h = 0.5 * (b - a);
    let mut k = 0.0;
    let mut g = 0.0;
    let mut abs_sum = 0.0;
    for i in 0..8 {
        let pts: &[f64] = if i == 7 { &[0.0] } else { &[-1.0, 1.0] };
        for &sign in pts {
            let x = c + sign * h * XGK[i];
            let y = f(x);
            if !y.is_finite() {
                return Err(AnalysisError::NonFiniteIntegrand { w: x });
            }
            k += WGK[i] * y;
            abs_sum += WGK[i] * y.abs();
            if i % 2 == 1 {
                g += WG[i / 2] * y;
            }
        }
    }
    let (k, g, abs_sum) = (k * h, g * h, abs_sum * h.abs());
    Ok((k, (k - g).abs().max(50.0 * f64::EPSILON * abs_sum)))
}

/// `integral_a^b f(x) dx` by globally adaptive Gauss-Kronrod 7-15 quadrature (the scheme of
/// QUADPACK's `qag`): the panel with the largest error estimate is halved until the total
/// estimate is below `max(abs_tol, rel_tol abs(integral))`. End points are never evaluated, so
/// an integrand with a finite limit but no value at `a` (such as `w = 0`, where the Laurent
/// polynomials have `1/s` terms) is fine.
///
/// Errors: a non-finite integrand value, or no convergence within `max_intervals` (the error
/// carries the best value and its estimate).
pub fn integrate(f: impl Fn(f64) -> f64, a: f64, b: f64, q: &Quadrature) -> Result<Integral, AnalysisError> {
    let (v, e) = kronrod_panel(&f, a, b)?;
    let mut panels = vec![(a, b, v, e)];
    loop {
        let value: f64 = panels.iter().map(|p| p.2).sum();
        let error: f64 = panels.iter().map(|p| p.3).sum();
        if error <= q.abs_tol.max(q.rel_tol * value.abs()) {
            return Ok(Integral {
                value,
                error_estimate: error,
                intervals: panels.len(),
            });
        }
        if panels.len() >= q.max_intervals {
            return Err(AnalysisError::QuadratureNotConverged {
                value,
                error_estimate: error,
                intervals: panels.len(),
            });
        }
        let worst = (0..panels.len())
            .max_by(|&i, &j| panels[i].3.total_cmp(&panels[j].3))
            .expect("at least one panel");
        let (lo, hi, _, _) = panels.swap_remove(worst);
        let mid = 0.5 * (lo + hi);
        let (v1, e1) = kronrod_panel(&f, lo, mid)?;
        let (v2, e2) = kronrod_panel(&f, mid, hi)?;
        panels.push((lo, mid, v1, e1));
        panels.push((mid, hi, v2, e2));
    }
}
