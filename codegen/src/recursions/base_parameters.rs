//! Regrouped ("base") inertial parameters, found numerically.
//!
//! The joint torques are linear in the inertial parameters of the links when
//! each link's are written about its frame origin: mass `m`, first moment
//! `h = m c` and inertia `I_o = I_c + m (|c|^2 E - c c^T)` ([`OriginInertia`]).
//! Stacking these ten numbers per link into `phi`, `tau = Y(q, qdot, qddot) phi`
//! (gravity included in `Y`). Some columns of `Y` are zero or combinations of
//! others whatever the state (for a revolute joint, the link's mass, its first
//! moment along the joint axis and one moment of inertia perpendicular to the
//! axis act only in sums with the previous links' parameters), so many `phi`
//! give the same torques. [`regrouped`] picks one with at most as many nonzero
//! parameters as `Y` has independent columns: Gautier's numerical method (1991)
//! on the generic recursion itself. It samples `Y` at random states column by
//! column, keeps
//! the columns that are independent of those already kept (in the order base
//! to tip, inertia before first moment before mass, so that the parameters
//! that cost the most to carry, masses and first moments, are the ones
//! eliminated, as in Khalil's regrouping rules), writes every other column as
//! a combination of the kept ones, and moves its parameter's value onto theirs.
//!
//! The result gives the same torques, and hence the same `M(q)`, as the file's
//! parameters in every state (the null space of `Y` is structural: it does not
//! depend on the state), but the individual links' wrenches it implies are not
//! physical; only joint torques and M(q) may be computed from it. It holds for
//! the model's gravity vector only (gravity is part of `Y`: the first moments
//! of a first link whose axis is parallel to gravity drop out), so it is used
//! only where every inertial number and gravity are folded into the code
//! (`ParamMode::Folded`). [`regrouped`] closes with a check against the
//! textbook recursion on the model's own parameters (torques and M(q) at
//! fresh states), and `tests/generated_matches_generic.rs` checks the emitted
//! code against the generic recursion.
//!
//! The sampling runs in a scalar of its own whose sine and cosine are plain
//! IEEE arithmetic, not the platform's libm, so that the regrouped numbers
//! (which become literals of the generated code) are the same bit for bit on
//! every platform.

use super::luh::{self, Form};
use super::mass_matrix::crba;
use super::{Model, ModelLink};
use crate::scalar::Scalar;
use crate::spatial::{Mat3, Vec3};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A link's inertial parameters about its frame origin, in its frame's axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OriginInertia<S> {
    /// Mass `m`.
    pub mass: S,
    /// First moment `h = m c`.
    pub first_moment: Vec3<S>,
    /// Inertia about the frame origin, `I_c + m (|c|^2 E - c c^T)` (symmetric).
    pub inertia: Mat3<S>,
}

impl<S: Scalar> OriginInertia<S> {
    /// Each parameter mapped through `f` (into another scalar).
    pub fn map<T: Scalar>(&self, f: impl Fn(S) -> T) -> OriginInertia<T> {
        OriginInertia {
            mass: f(self.mass),
            first_moment: self.first_moment.map(&f),
            inertia: self.inertia.map(&f),
        }
    }

    /// The parameters of `link` (mass, centre of mass, inertia about the centre
    /// of mass) about its frame origin: `h = m c`, `I_o = I_c + m (|c|^2 E - c c^T)`,
    /// written as `I_aa + h_b c_b + h_c c_c` and `I_ab - h_a c_b`.
    pub fn of(link: &ModelLink<S>) -> Self {
        let (m, c) = (link.mass, link.com);
        let h = c * m;
        let (cv, hv) = (c.to_array(), h.to_array());
        let rows = link.inertia.rows();
        let mut io = [[S::zero(); 3]; 3];
        for (r, k) in ENTRIES {
            let v = if r == k {
                let (a, b) = ((r + 1) % 3, (r + 2) % 3);
                rows[r][r] + (hv[a] * cv[a] + hv[b] * cv[b])
            } else {
                rows[r][k] - hv[r] * cv[k]
            };
            io[r][k] = v;
            io[k][r] = v;
        }
        OriginInertia {
            mass: m,
            first_moment: h,
            inertia: Mat3::from_rows(io),
        }
    }
}

/// Parameters per link in the layout of [`regrouped`]'s regressor: the inertia
/// entries ([`ENTRIES`]), the first moment x, y, z, the mass.
pub const PER_LINK: usize = 10;
/// The independent entries `(row, column)` of a symmetric 3x3 matrix: xx, yy, zz, xy, xz, yz.
pub const ENTRIES: [(usize, usize); 6] = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];

impl OriginInertia<f64> {
    fn to_array(self) -> [f64; PER_LINK] {
        let i = self.inertia.rows();
        let h = self.first_moment.to_array();
        let mut a = [0.0; PER_LINK];
        for (k, &(r, c)) in ENTRIES.iter().enumerate() {
            a[k] = i[r][c];
        }
        a[6..9].copy_from_slice(&h);
        a[9] = self.mass;
        a
    }

    fn from_array(a: &[f64]) -> Self {
        let mut i = [[0.0; 3]; 3];
        for (k, &(r, c)) in ENTRIES.iter().enumerate() {
            i[r][c] = a[k];
            i[c][r] = a[k];
        }
        OriginInertia {
            mass: a[9],
            first_moment: Vec3::new(a[6], a[7], a[8]),
            inertia: Mat3::from_rows(i),
        }
    }
}

/// A small deterministic generator (SplitMix64): the regrouping must give the
/// same numbers, hence the same generated bytes, every time.
struct SplitMix(u64);

impl SplitMix {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        lo + (hi - lo) * ((z >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// `f64` for the sampling, with a sine and cosine of plain IEEE arithmetic
/// (the same bits on every platform, unlike the platform's libm).
#[derive(Clone, Copy, Debug)]
struct Sample(f64);

macro_rules! sample_op {
    ($trait:ident, $method:ident, $op:tt) => {
        impl $trait for Sample {
            type Output = Sample;
            fn $method(self, o: Sample) -> Sample {
                Sample(self.0 $op o.0)
            }
        }
    };
}
sample_op!(Add, add, +);
sample_op!(Sub, sub, -);
sample_op!(Mul, mul, *);
sample_op!(Div, div, /);

impl Neg for Sample {
    type Output = Sample;
    fn neg(self) -> Sample {
        Sample(-self.0)
    }
}

impl Scalar for Sample {
    fn constant(value: f64) -> Self {
        Sample(value)
    }

    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = sin_cos(self.0);
        (Sample(s), Sample(c))
    }

    fn sqrt(self) -> Self {
        Sample(self.0.sqrt()) // IEEE: correctly rounded everywhere
    }
}

/// `(sin x, cos x)` to a few ulps for the moderate angles sampled here: `x`
/// reduced by `pi/2` (fdlibm's 33-bit first part, exact in `k * PIO2_1`, and
/// its tail), then the Taylor series to `r^17` and `r^18` (remainder below
/// 1e-19 for `|r| <= pi/4`), the quadrant chosen by `k mod 4`.
fn sin_cos(x: f64) -> (f64, f64) {
    const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000); // 1.57079632673412561417
    const PIO2_1T: f64 = f64::from_bits(0x3DD0_B461_1A62_6331); // 6.07710050650619224932e-11
    let k = (x * std::f64::consts::FRAC_2_PI).round();
    let r = (x - k * PIO2_1) - k * PIO2_1T;
    let z = r * r;
    // sin r = r (1 - z/(2*3) (1 - z/(4*5) (...))), cos r = 1 - z/(1*2) (1 - z/(3*4) (...)).
    let (mut s, mut c) = (1.0, 1.0);
    for j in (1..=8).rev() {
        let j = j as f64;
        s = 1.0 - z / ((2.0 * j) * (2.0 * j + 1.0)) * s;
    }
    for j in (1..=9).rev() {
        let j = j as f64;
        c = 1.0 - z / ((2.0 * j - 1.0) * (2.0 * j)) * c;
    }
    let s = r * s;
    match (k as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// Sampled states: more rows (n per state, one per joint) than parameters (10 n).
const STATES: usize = 2 * PER_LINK;
/// A column whose part independent of the kept ones is below this fraction of
/// its own norm is a combination of them.
const DEPENDENT: f64 = 1e-9;
/// Coefficients and regrouped values this small, relative to their scale, are
/// rounding of an exact zero.
const ROUNDING: f64 = 1e-12;
/// The closing check's tolerance, relative to each joint's (each entry's)
/// largest value over the checked states. A wrong regrouping moves an output by
/// the value of a parameter it misplaces; a right one by rounding only, which
/// for a file of full-precision numbers (a URDF's) reaches about 2e-11 of a
/// small wrist entry of M (the xArm7's M_55 in some frames).
const CHECK: f64 = 1e-10;

/// Regrouped parameters of every link of `model`: the same joint torques and
/// M(q) as the model's own (viscous friction aside, which is not inertial) at
/// every state, for the model's gravity, with at most as many nonzero
/// parameters as there are independent columns in the regressor.
///
/// `None` when the regrouped set fails the check that closes the computation:
/// at fresh random states its torques and M(q) must equal those of the
/// textbook recursion and the CRBA on the model's own parameters to 1e-12 of
/// each joint's (entry's) largest value. (A column that is almost, but not
/// exactly, a combination of others, as with a link offset of 1e-10 m where
/// the dependence would be exact without it, can be taken as dependent; the
/// check catches it.)
pub fn regrouped(model: &Model<f64>) -> Option<Vec<OriginInertia<f64>>> {
    regrouping(model).map(|r| r.values)
}

/// One regrouped (base) parameter: a standard parameter kept (an index into
/// the layout of [`standard_name`], ten per link) and the linear
/// combination of standard parameters it stands for.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseParameter {
    /// The kept standard parameter (link `index / 10`, entry `index % 10`).
    pub index: usize,
    /// `(standard parameter, coefficient)`: the kept one first, with 1, then
    /// those regrouped onto it.
    pub terms: Vec<(usize, f64)>,
}

/// The regrouping of [`regrouped`] in full: which columns of the regressor
/// are kept, what each kept parameter stands for, and the regrouped values.
#[derive(Clone, Debug, PartialEq)]
pub struct Regrouping {
    /// The base parameters, in the order their columns were kept (base to tip).
    pub base: Vec<BaseParameter>,
    /// The regrouped parameters of every link ([`regrouped`]).
    pub values: Vec<OriginInertia<f64>>,
}

/// The name of standard parameter `index` (ten per link, in the layout of
/// [`regrouping`]), Khalil's: `XX`, `YY`, `ZZ`, `XY`, `XZ`, `YZ` (inertia
/// about the link frame's origin), `MX`, `MY`, `MZ` (first moment), `M`
/// (mass), followed by the link's number from 1.
pub fn standard_name(index: usize) -> String {
    const NAMES: [&str; PER_LINK] = ["XX", "YY", "ZZ", "XY", "XZ", "YZ", "MX", "MY", "MZ", "M"];
    format!("{}{}", NAMES[index % PER_LINK], index / PER_LINK + 1)
}

/// The standard parameters of `inertia` in the layout of [`regrouping`]
/// (the inertia entries of [`ENTRIES`], the first moment, the mass).
pub fn standard_parameters<S: Scalar>(inertia: &OriginInertia<S>) -> [S; PER_LINK] {
    let i = inertia.inertia.rows();
    let h = inertia.first_moment.to_array();
    let mut a = [S::zero(); PER_LINK];
    for (k, &(r, c)) in ENTRIES.iter().enumerate() {
        a[k] = i[r][c];
    }
    a[6..9].copy_from_slice(&h);
    a[9] = inertia.mass;
    a
}

/// The inertial parameters of `links` links with standard parameter `index`
/// (in the layout of [`standard_name`]) equal to 1 and every other 0: the
/// parameters whose torques are column `index` of the regressor.
pub fn unit_parameters(links: usize, index: usize) -> Vec<OriginInertia<f64>> {
    let mut phi = vec![0.0; links * PER_LINK];
    phi[index] = 1.0;
    phi.chunks(PER_LINK).map(OriginInertia::from_array).collect()
}

/// The identification regressor on the base parameters `base`, in columns:
/// for each base parameter, the torques of Luh's recursion (in `form`) with
/// its kept standard parameter alone equal to 1 and no friction (gravity as
/// the model's); then one column per joint for its viscous friction, `qd_i`
/// in row `i`. With the values of [`base_values`], `sum_k column_k value_k`
/// is the model's inverse dynamics without a tip wrench.
pub fn regressor<S: Scalar>(
    model: &Model<S>,
    base: &[BaseParameter],
    q: &[S],
    qd: &[S],
    qdd: &[S],
    form: Form,
) -> Vec<Vec<S>> {
    let n = model.dof();
    let mut unit = model.clone();
    for l in &mut unit.links {
        l.viscous = S::zero();
    }
    let mut columns: Vec<Vec<S>> = base
        .iter()
        .map(|b| {
            let p: Vec<OriginInertia<S>> = unit_parameters(n, b.index).iter().map(|p| p.map(S::constant)).collect();
            luh::inverse_dynamics_about_origins(&unit, &p, q, qd, qdd, None, form)
        })
        .collect();
    columns.extend((0..n).map(|j| {
        let mut c = vec![S::zero(); n];
        c[j] = qd[j];
        c
    }));
    columns
}

/// The values of the base parameters `base` for `model`'s inertials: each
/// link's standard parameters about its frame origin ([`OriginInertia::of`]),
/// combined as each [`BaseParameter`] says; then each joint's viscous friction.
pub fn base_values<S: Scalar>(model: &Model<S>, base: &[BaseParameter]) -> Vec<S> {
    let standard: Vec<S> = model
        .links
        .iter()
        .flat_map(|l| standard_parameters(&OriginInertia::of(l)))
        .collect();
    let mut values: Vec<S> = base
        .iter()
        .map(|b| {
            b.terms
                .iter()
                .map(|&(k, c)| {
                    if c == 1.0 {
                        standard[k]
                    } else {
                        S::constant(c) * standard[k]
                    }
                })
                .reduce(|a, b| a + b)
                .unwrap_or_else(S::zero)
        })
        .collect();
    values.extend(model.links.iter().map(|l| l.viscous));
    values
}

/// [`regrouped`] with what it found: the kept columns and the combination
/// each stands for ([`Regrouping`]). The kept columns depend only on the
/// kinematics and the gravity's direction, never on the inertial values.
pub fn regrouping(model: &Model<f64>) -> Option<Regrouping> {
    let n = model.dof();
    let cols = n * PER_LINK;
    let mut unit = model.map(Sample);
    for l in &mut unit.links {
        l.viscous = Sample(0.0);
    }
    let mut rng = SplitMix(0x0ba5_e9a2_a3e7_e125);
    let draw = |rng: &mut SplitMix| -> [Vec<Sample>; 3] {
        let pi = std::f64::consts::PI;
        [(-pi, pi), (-2.0, 2.0), (-2.0, 2.0)].map(|(lo, hi)| (0..n).map(|_| Sample(rng.uniform(lo, hi))).collect())
    };
    let as_params = |phi: &[f64]| -> Vec<OriginInertia<Sample>> {
        phi.chunks(PER_LINK)
            .map(|a| OriginInertia::from_array(a).map(Sample))
            .collect()
    };
    let torques = |params: &[OriginInertia<Sample>], [q, qd, qdd]: &[Vec<Sample>; 3]| -> Vec<f64> {
        luh::inverse_dynamics_about_origins(&unit, params, q, qd, qdd, None, Form::REFINED)
            .iter()
            .map(|t| t.0)
            .collect()
    };
    let states: Vec<[Vec<Sample>; 3]> = (0..STATES).map(|_| draw(&mut rng)).collect();
    // Column k of Y, over all sampled states: the torques with parameter k alone equal to 1.
    let column = |k: usize| -> Vec<f64> {
        let mut phi = vec![0.0; cols];
        phi[k] = 1.0;
        let params = as_params(&phi);
        states.iter().flat_map(|x| torques(&params, x)).collect()
    };
    let y: Vec<Vec<f64>> = (0..cols).map(column).collect();
    let scale = y.iter().map(|c| norm(c)).fold(0.0, f64::max);
    // Kept columns as Q R (Gram-Schmidt, twice), in the order they are kept.
    let mut basis: Vec<Vec<f64>> = Vec::new();
    let mut r: Vec<Vec<f64>> = Vec::new(); // r[t]: coefficients of kept column t on basis[0..=t]
    let mut kept: Vec<usize> = Vec::new();
    let mut dependent: Vec<(usize, Vec<f64>)> = Vec::new(); // (parameter, coefficients on `basis`)
    for (k, col) in y.iter().enumerate() {
        let own = norm(col);
        if own <= ROUNDING * scale {
            dependent.push((k, Vec::new()));
            continue;
        }
        let mut rest = col.clone();
        let mut coef = vec![0.0; basis.len()];
        for _ in 0..2 {
            for (t, b) in basis.iter().enumerate() {
                let d = dot(b, &rest);
                coef[t] += d;
                for (x, bi) in rest.iter_mut().zip(b) {
                    *x -= d * bi;
                }
            }
        }
        let left = norm(&rest);
        if left > DEPENDENT * own {
            coef.push(left);
            basis.push(rest.iter().map(|x| x / left).collect());
            r.push(coef);
            kept.push(k);
        } else {
            dependent.push((k, coef));
        }
    }
    // Each dependent column is sum_t beta_t (kept column t): solve R beta = coef.
    let original: Vec<f64> = model
        .links
        .iter()
        .flat_map(|l| OriginInertia::of(l).to_array())
        .collect();
    let mut phi = original.clone();
    let size = original.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let mut terms: Vec<Vec<(usize, f64)>> = kept.iter().map(|&j| vec![(j, 1.0)]).collect();
    for (k, coef) in &dependent {
        let mut beta = vec![0.0; coef.len()];
        for t in (0..coef.len()).rev() {
            let s: f64 = (t + 1..coef.len()).map(|u| r[u][t] * beta[u]).sum();
            beta[t] = (coef[t] - s) / r[t][t];
        }
        let value = original[*k];
        phi[*k] = 0.0;
        let col_scale = norm(&y[*k]);
        for (t, b) in beta.iter().enumerate() {
            let j = kept[t];
            // beta_t is a ratio of column norms; drop the rounding of an exact zero.
            if b.abs() * norm(&y[j]) > ROUNDING * col_scale {
                phi[j] += b * value;
                terms[t].push((*k, significant(*b)));
            }
        }
    }
    for x in &mut phi {
        *x = if x.abs() <= ROUNDING * size {
            0.0
        } else {
            significant(*x)
        };
    }
    // The check: the textbook recursion and the CRBA on the model's own
    // parameters (centre-of-mass form: another path than the sampling's).
    let base = as_params(&phi);
    let fresh: Vec<[Vec<Sample>; 3]> = (0..STATES).map(|_| draw(&mut rng)).collect();
    let got: Vec<Vec<f64>> = fresh
        .iter()
        .map(|x| {
            let mut v = torques(&base, x);
            v.extend(
                super::mass_matrix::crba_about_origins(&unit, &base, &x[0])
                    .iter()
                    .flatten()
                    .map(|m| m.0),
            );
            v
        })
        .collect();
    let expected: Vec<Vec<f64>> = fresh
        .iter()
        .map(|[q, qd, qdd]| {
            let mut v: Vec<f64> = luh::inverse_dynamics_in_form(&unit, q, qd, qdd, None, Form::TEXTBOOK)
                .iter()
                .map(|t| t.0)
                .collect();
            v.extend(crba(&unit, q).iter().flatten().map(|m| m.0));
            v
        })
        .collect();
    // Per output, the largest value over the states; an entry of M is measured
    // against its diagonal (|M_ij| <= sqrt(M_ii M_jj)), a torque against at
    // least 1e-6 of the largest torque (a joint that never carries load).
    let peak: Vec<f64> = (0..n + n * n)
        .map(|k| expected.iter().map(|v| v[k].abs()).fold(0.0, f64::max))
        .collect();
    let largest_torque = peak[..n].iter().fold(0.0f64, |a, &b| a.max(b));
    let tolerance: Vec<f64> = (0..n + n * n)
        .map(|k| {
            let at = if k < n {
                peak[k].max(1e-6 * largest_torque)
            } else {
                let (i, j) = ((k - n) / n, (k - n) % n);
                (peak[n + i * n + i] * peak[n + j * n + j]).sqrt()
            };
            CHECK * at.max(f64::MIN_POSITIVE)
        })
        .collect();
    let same = got.iter().zip(&expected).all(|(a, b)| {
        a.iter()
            .zip(b)
            .zip(&tolerance)
            .all(|((x, y), tol)| (x - y).abs() <= *tol)
    });
    same.then(|| Regrouping {
        base: kept
            .iter()
            .zip(terms)
            .map(|(&index, terms)| BaseParameter { index, terms })
            .collect(),
        values: phi.chunks(PER_LINK).map(OriginInertia::from_array).collect(),
    })
}

/// Significant digits kept of a regrouped value. Each is an exact sum of
/// products of the file's numbers (a few digits each), which the sampling
/// recovers to a few ulps; rounding to 13 digits gives back that decimal
/// (`0.6903913435`, not `0.6903913434999986`), so values that are equal come
/// out equal, and fold as such, and the literals read as the file's numbers.
/// The rounding is below 5e-14 relative, and the closing check runs after it.
const DIGITS: usize = 13;

fn significant(x: f64) -> f64 {
    format!("{x:.prec$e}", prec = DIGITS - 1)
        .parse()
        .expect("a formatted f64 parses")
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}
