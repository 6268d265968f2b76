//! The master-slave system as a two-port (2.7)-(2.20), its ideal-response conditions
//! (2.25)-(2.30), the closed-loop transfer functions (2.39)-(2.54) and the characteristic
//! polynomial (2.55).
//!
//! Port 1 is the master `(V_1, I_1) = (F_m, s X_m)`, port 2 the slave `(V_2, I_2) = (F_s, -s X_s)`:
//! velocity is current, force is voltage, and the slave's current counts negative (L582).
//! Everything is computed from the numerators `N_ij` and the denominators `D_Z`, `D_Y`, never
//! from `z_ij = N_ij/D_Z`, which does not exist when condition (A) `D_Z = 0` holds.

use super::complex::Complex;
use super::law::{Arms, GeneralLaw};
use super::polynomial::{Laurent, Rational};

/// An impedance `Z = m s + b + c/s` (force over velocity): the object (2.21) or the operator
/// (2.22).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Impedance {
    /// Mass `m` (kg).
    pub m: f64,
    /// Viscosity `b` (N s/m).
    pub b: f64,
    /// Stiffness `c` (N/m).
    pub c: f64,
}

impl Impedance {
    /// `m s + b + c/s`.
    pub const fn new(m: f64, b: f64, c: f64) -> Impedance {
        Impedance { m, b, c }
    }

    /// As a Laurent polynomial.
    pub fn laurent(&self) -> Laurent {
        Laurent::mass_damper_spring(self.m, self.b, self.c)
    }

    /// The value at `s`.
    pub fn at(&self, s: Complex) -> Complex {
        s * self.m + self.b + s.recip() * self.c
    }

    /// The chapter 2 operator (L792): `m_op = 1.0`, `b_op = 20.0`, `c_op = 10.0`.
    pub const CHAPTER_2_OPERATOR: Impedance = Impedance::new(1.0, 20.0, 10.0);
    /// The chapter 3 operator (L1118): `m_op = 1.0`, `b_op = 2.0`, `c_op = 10.0`.
    pub const CHAPTER_3_OPERATOR: Impedance = Impedance::new(1.0, 2.0, 10.0);
    /// Chapter 2 object case 1, soft (L786): `(1.0, 2.0, 10.0)`.
    pub const CHAPTER_2_CASE_1: Impedance = Impedance::new(1.0, 2.0, 10.0);
    /// Chapter 2 object case 2, hard: `(10, 50, 1000)`.
    pub const CHAPTER_2_CASE_2: Impedance = Impedance::new(10.0, 50.0, 1000.0);
    /// Chapter 2 object case 3, nearly rigid: `(1.0e4, 2.0e4, 4.0e4)`.
    pub const CHAPTER_2_CASE_3: Impedance = Impedance::new(1.0e4, 2.0e4, 4.0e4);
    /// The chapter 3 object (L1116): `(3.0, 1.0, 100.0)`.
    pub const CHAPTER_3_OBJECT: Impedance = Impedance::new(3.0, 1.0, 100.0);
}

/// What the slave touches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Object {
    /// An object `Z_L = m_w s + b_w + c_w/s` in rigid contact (3.3).
    Impedance(Impedance),
    /// `Z_L = 0`: no object, the slave moves in free space (2.47)-(2.48).
    FreeSpace,
    /// `Z_L = infinity`: the slave is clamped by a rigid environment and cannot move
    /// (2.49)-(2.50).
    Immovable,
}

/// The network coefficients (2.12)-(2.13) of a law,
/// `T_m = P_m I_m + Q_m V_m - R_m I_s - S_m V_s`, `T_s = P_s I_m + Q_s V_m - R_s I_s - S_s V_s`:
/// `P = K'' s + K' + K/s` of the master's position family, `R` of the slave's, `Q`, `S` the
/// force gains (constants).
#[derive(Clone, Debug, PartialEq)]
pub struct NetworkCoefficients {
    /// `P_m = K''_mpm s + K'_mpm + K_mpm/s`.
    pub p_m: Laurent,
    /// `Q_m = K_mfm`.
    pub q_m: Laurent,
    /// `R_m = K''_mps s + K'_mps + K_mps/s`.
    pub r_m: Laurent,
    /// `S_m = K_mfs`.
    pub s_m: Laurent,
    /// `P_s = K''_spm s + K'_spm + K_spm/s`.
    pub p_s: Laurent,
    /// `Q_s = K_sfm`.
    pub q_s: Laurent,
    /// `R_s = K''_sps s + K'_sps + K_sps/s`.
    pub r_s: Laurent,
    /// `S_s = K_sfs`.
    pub s_s: Laurent,
}

impl GeneralLaw {
    /// The network coefficients (2.12)-(2.13).
    pub fn network(&self) -> NetworkCoefficients {
        let triple = Laurent::mass_damper_spring;
        NetworkCoefficients {
            p_m: triple(self.kdd_mpm, self.kd_mpm, self.k_mpm),
            q_m: Laurent::constant(self.k_mfm),
            r_m: triple(self.kdd_mps, self.kd_mps, self.k_mps),
            s_m: Laurent::constant(self.k_mfs),
            p_s: triple(self.kdd_spm, self.kd_spm, self.k_spm),
            q_s: Laurent::constant(self.k_sfm),
            r_s: triple(self.kdd_sps, self.kd_sps, self.k_sps),
            s_s: Laurent::constant(self.k_sfs),
        }
    }
}

/// Conditions (A)-(D) of the ideal responses (2.25)-(2.30), each evaluated as a polynomial
/// identity in `s` (coefficient comparison, see [`Laurent::approx_eq`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Conditions {
    /// (A) `D_Z = 0` (2.25).
    pub a: bool,
    /// (B) `N21 = N22`, not zero (2.26).
    pub b: bool,
    /// (C) `D_Y = 0` (2.29).
    pub c: bool,
    /// (D) `N21 = N11`, not zero (2.30).
    pub d: bool,
}

/// The ideal responses (L614-622), independent of the object.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IdealResponse {
    /// I: `x_m = x_s` (conditions (A), (B)).
    I,
    /// II: `f_m = f_s` (conditions (C), (D)).
    II,
    /// III: both (all four conditions); then `Z_IN = Z_L` (2.32).
    III,
}

impl Conditions {
    /// The ideal response the conditions give: III if all four hold, else I for (A) and (B),
    /// else II for (C) and (D), else none.
    pub fn ideal_response(&self) -> Option<IdealResponse> {
        match (self.a && self.b, self.c && self.d) {
            (true, true) => Some(IdealResponse::III),
            (true, false) => Some(IdealResponse::I),
            (false, true) => Some(IdealResponse::II),
            (false, false) => None,
        }
    }
}

/// The four closed-loop transfer functions from `tau_op` (2.39)-(2.42), or their limits for
/// `Z_L = 0` and `Z_L = infinity`.
#[derive(Clone, Debug, PartialEq)]
pub struct TransferFunctions {
    /// `G_mp`: to the master displacement `x_m`.
    pub g_mp: Rational,
    /// `G_sp`: to the slave displacement `x_s`.
    pub g_sp: Rational,
    /// `G_mf`: to the master force `f_m`.
    pub g_mf: Rational,
    /// `G_sf`: to the slave force `f_s`.
    pub g_sf: Rational,
}

/// The two-port numerators and denominators (2.14)-(2.19), `Z = [[N11, N12], [N21, N22]]/D_Z`,
/// `det Z = D_Y/D_Z`:
///
/// ```text
/// D_Z = (1 + S_s)(1 + Q_m) - S_m Q_s             N11 = (1 + S_s)(Z_m - P_m) + S_m P_s
/// N12 = -(1 + S_s) R_m + S_m (Z_s + R_s)         N21 = (1 + Q_m) P_s + Q_s (Z_m - P_m)
/// N22 = (1 + Q_m)(Z_s + R_s) - Q_s R_m           D_Y = (Z_m - P_m)(Z_s + R_s) + P_s R_m
/// ```
///
/// with the arm impedances `Z_m = m_m s + b_m`, `Z_s = m_s s + b_s`.
#[derive(Clone, Debug, PartialEq)]
pub struct TwoPort {
    /// `D_Z`.
    pub d_z: Laurent,
    /// `N11`.
    pub n11: Laurent,
    /// `N12`.
    pub n12: Laurent,
    /// `N21`.
    pub n21: Laurent,
    /// `N22`.
    pub n22: Laurent,
    /// `D_Y`.
    pub d_y: Laurent,
}

impl TwoPort {
    /// The two-port of a law acting on the given arms.
    pub fn new(law: &GeneralLaw, arms: &Arms) -> TwoPort {
        TwoPort::from_network(&law.network(), arms)
    }

    /// The two-port from network coefficients.
    pub fn from_network(n: &NetworkCoefficients, arms: &Arms) -> TwoPort {
        let one = Laurent::constant(1.0);
        let z_m = Laurent::new(0, &[arms.master.b, arms.master.m]);
        let z_s = Laurent::new(0, &[arms.slave.b, arms.slave.m]);
        let one_s = &one + &n.s_s;
        let one_q = &one + &n.q_m;
        let zm_p = &z_m - &n.p_m;
        let zs_r = &z_s + &n.r_s;
        TwoPort {
            d_z: &one_s * &one_q - &n.s_m * &n.q_s,
            n11: &one_s * &zm_p + &n.s_m * &n.p_s,
            n12: -(&one_s * &n.r_m) + &n.s_m * &zs_r,
            n21: &one_q * &n.p_s + &n.q_s * &zm_p,
            n22: &one_q * &zs_r - &n.q_s * &n.r_m,
            d_y: &zm_p * &zs_r + &n.p_s * &n.r_m,
        }
    }

    /// The same two-port with the round-off coefficients of each polynomial set to zero
    /// ([`Laurent::trimmed`]).
    pub fn trimmed(&self, tol: f64) -> TwoPort {
        TwoPort {
            d_z: self.d_z.trimmed(tol),
            n11: self.n11.trimmed(tol),
            n12: self.n12.trimmed(tol),
            n21: self.n21.trimmed(tol),
            n22: self.n22.trimmed(tol),
            d_y: self.d_y.trimmed(tol),
        }
    }

    /// Conditions (A)-(D), with the relative tolerance `tol` of [`Laurent::approx_eq`]
    /// ([`super::DEFAULT_TOLERANCE`] is a good value).
    pub fn conditions(&self, tol: f64) -> Conditions {
        let n21_nonzero = !self.n21.is_negligible(tol);
        Conditions {
            a: self.d_z.is_negligible(tol),
            b: n21_nonzero && self.n21.approx_eq(&self.n22, tol),
            c: self.d_y.is_negligible(tol),
            d: n21_nonzero && self.n21.approx_eq(&self.n11, tol),
        }
    }

    /// The input impedance `Z_IN = V_m/I_m = (D_Y + N11 Z_L)/(N22 + D_Z Z_L)` (2.31).
    pub fn input_impedance(&self, z_l: &Laurent) -> Rational {
        Rational::new(&self.d_y + &(&self.n11 * z_l), &self.n22 + &(&self.d_z * z_l))
    }

    /// `H = D_Y + N11 Z_L + N22 Z_G + D_Z Z_L Z_G`, the bracket of (2.39)-(2.42) and (2.55); for
    /// `Z_L = 0` it is `D_Y + N22 Z_G`, for `Z_L = infinity` `N11 + D_Z Z_G` (the limit of
    /// `H/Z_L`).
    pub fn characteristic(&self, object: &Object, operator: &Impedance) -> Laurent {
        let z_g = operator.laurent();
        match object {
            Object::Impedance(o) => {
                let z_l = o.laurent();
                &(&self.d_y + &(&self.n11 * &z_l)) + &(&(&self.n22 * &z_g) + &(&(&self.d_z * &z_l) * &z_g))
            }
            Object::FreeSpace => &self.d_y + &(&self.n22 * &z_g),
            Object::Immovable => &self.n11 + &(&self.d_z * &z_g),
        }
    }

    /// The characteristic polynomial whose roots decide stability: `s^2 H` (2.55) for an
    /// impedance or `Z_L = 0`, `s (N11 + D_Z Z_G)` for `Z_L = infinity` (each the smallest power of
    /// `s` that makes the bracket a polynomial: `H` has terms down to `s^-2`, `N11 + D_Z Z_G` down
    /// to `s^-1`).
    pub fn characteristic_polynomial(&self, object: &Object, operator: &Impedance) -> Laurent {
        let h = self.characteristic(object, operator);
        match object {
            Object::Immovable => h.shift(1),
            _ => h.shift(2),
        }
    }

    /// The transfer functions (2.39)-(2.42) (with the corrected (2.41): `G_mf = (D_Y + N11 Z_L)/H`).
    /// For `Z_L = 0`: `G_mp = N22/(s H0)`, `G_sp = N21/(s H0)`, `G_mf = D_Y/H0`, `G_sf = 0`,
    /// `H0 = D_Y + N22 Z_G`. For `Z_L = infinity`: `G_mp = D_Z/(s Hi)`, `G_sp = 0`,
    /// `G_mf = N11/Hi`, `G_sf = N21/Hi`, `Hi = N11 + D_Z Z_G`.
    pub fn transfer_functions(&self, object: &Object, operator: &Impedance) -> TransferFunctions {
        let h = self.characteristic(object, operator);
        let sh = h.shift(1);
        let r = |num: Laurent, den: &Laurent| Rational::new(num, den.clone());
        match object {
            Object::Impedance(o) => {
                let z_l = o.laurent();
                TransferFunctions {
                    g_mp: r(&self.n22 + &(&self.d_z * &z_l), &sh),
                    g_sp: r(self.n21.clone(), &sh),
                    g_mf: r(&self.d_y + &(&self.n11 * &z_l), &h),
                    g_sf: r(&self.n21 * &z_l, &h),
                }
            }
            Object::FreeSpace => TransferFunctions {
                g_mp: r(self.n22.clone(), &sh),
                g_sp: r(self.n21.clone(), &sh),
                g_mf: r(self.d_y.clone(), &h),
                g_sf: r(Laurent::zero(), &h),
            },
            Object::Immovable => TransferFunctions {
                g_mp: r(self.d_z.clone(), &sh),
                g_sp: r(Laurent::zero(), &sh),
                g_mf: r(self.n11.clone(), &h),
                g_sf: r(self.n21.clone(), &h),
            },
        }
    }

    /// `G_mp - G_sp` with its numerator formed as one polynomial: `(N22 + D_Z Z_L - N21)/(s H)`;
    /// (2.47) `(N22 - N21)/(s (D_Y + N22 Z_G))` for `Z_L = 0`; (2.49) `D_Z/(s (N11 + D_Z Z_G))` for
    /// `Z_L = infinity`.
    pub fn position_difference(&self, object: &Object, operator: &Impedance) -> Rational {
        let sh = self.characteristic(object, operator).shift(1);
        let num = match object {
            Object::Impedance(o) => &(&self.n22 + &(&self.d_z * &o.laurent())) - &self.n21,
            Object::FreeSpace => &self.n22 - &self.n21,
            Object::Immovable => self.d_z.clone(),
        };
        Rational::new(num, sh)
    }

    /// `G_mf - G_sf`: `(D_Y + N11 Z_L - N21 Z_L)/H`; (2.48) `D_Y/(D_Y + N22 Z_G)` for `Z_L = 0`
    /// (corrected: the printed numerator lacks an `s`); (2.50) `(N11 - N21)/(N11 + D_Z Z_G)` for
    /// `Z_L = infinity`.
    pub fn force_difference(&self, object: &Object, operator: &Impedance) -> Rational {
        let h = self.characteristic(object, operator);
        let num = match object {
            Object::Impedance(o) => &self.d_y + &(&(&self.n11 - &self.n21) * &o.laurent()),
            Object::FreeSpace => self.d_y.clone(),
            Object::Immovable => &self.n11 - &self.n21,
        };
        Rational::new(num, h)
    }

    /// `(G_mp - G_sp)/G_0p` with `G_0p = 1/(s (Z_L + Z_G))` (2.53):
    /// `(N22 + D_Z Z_L - N21)(Z_L + Z_G)/H`. `None` for `Z_L = 0` and `Z_L = infinity`, where
    /// `G_0p` vanishes and (2.51) is undefined (L831).
    pub fn relative_position_difference(&self, object: &Object, operator: &Impedance) -> Option<Rational> {
        let Object::Impedance(o) = object else { return None };
        let z_l = o.laurent();
        let h = self.characteristic(object, operator);
        let num = &(&self.n22 + &(&self.d_z * &z_l)) - &self.n21;
        Some(Rational::new(&num * &(&z_l + &operator.laurent()), h))
    }

    /// `(G_mf - G_sf)/G_0f` with `G_0f = Z_L/(Z_L + Z_G)` (2.54):
    /// `(D_Y + N11 Z_L - N21 Z_L)(Z_L + Z_G)/(H Z_L)`. `None` for `Z_L = 0` and `Z_L = infinity`
    /// (L831).
    pub fn relative_force_difference(&self, object: &Object, operator: &Impedance) -> Option<Rational> {
        let Object::Impedance(o) = object else { return None };
        let z_l = o.laurent();
        let h = self.characteristic(object, operator);
        let num = &self.d_y + &(&(&self.n11 - &self.n21) * &z_l);
        Some(Rational::new(&num * &(&z_l + &operator.laurent()), &h * &z_l))
    }

    /// Stability of the closed loop with this object and operator from the roots of
    /// [`TwoPort::characteristic_polynomial`] (2.55). Coefficients that are round-off of an exact
    /// cancellation (below `tol` times their scale, see [`Laurent::trimmed`]) are taken as zero
    /// first: a vanishing leading coefficient lowers the degree instead of producing a spurious
    /// root near infinity, a vanishing constant term is a true root `s = 0` (marginal).
    ///
    /// Stable means every root has `Re r < -MARGINAL_DAMPING abs(r)`, i.e. a damping ratio above
    /// [`MARGINAL_DAMPING`]: a root closer to the axis than that is indistinguishable from a root
    /// on it (an undamped loop's roots come out with real parts of either sign at round-off
    /// level, a double root to about `1e-8` relative), and counts as marginal, not stable.
    pub fn stability(&self, object: &Object, operator: &Impedance, tol: f64) -> Stability {
        let polynomial = self.characteristic_polynomial(object, operator).trimmed(tol);
        let mut roots = polynomial.nonzero_roots(tol);
        for _ in 0..polynomial.low().max(0) {
            roots.push(Complex::ZERO);
        }
        let max_real_part = roots.iter().map(|r| r.re).fold(f64::NEG_INFINITY, f64::max);
        // A characteristic polynomial that vanishes identically is a singular loop (CONTROL.md
        // pitfall 10), not a stable one. A root within MARGINAL_DAMPING of the axis is on it.
        let stable = !polynomial.coefficients().is_empty() && roots.iter().all(|r| r.re < -MARGINAL_DAMPING * r.abs());
        Stability {
            stable,
            max_real_part,
            roots,
            polynomial,
        }
    }

    /// The scattering matrix (2.59) at `s`:
    /// `S = [[D_Y + N11 - N22 - D_Z, 2 N12], [2 N21, D_Y - N11 + N22 - D_Z]] / (D_Y + N11 + N22 + D_Z)`,
    /// `b = S a` with the waves `a = (V + I)/2`, `b = (V - I)/2` (2.57) and a unit reference
    /// impedance (1 N s/m).
    pub fn scattering_matrix(&self, s: Complex) -> [[Complex; 2]; 2] {
        let (dy, dz) = (self.d_y.eval(s), self.d_z.eval(s));
        let (n11, n12, n21, n22) = (self.n11.eval(s), self.n12.eval(s), self.n21.eval(s), self.n22.eval(s));
        let den = dy + n11 + n22 + dz;
        [
            [(dy + n11 - n22 - dz) / den, n12 * 2.0 / den],
            [n21 * 2.0 / den, (dy - n11 + n22 - dz) / den],
        ]
    }

    /// The denominator `D_Y + N11 + N22 + D_Z` of (2.59), whose roots are the poles of `S`
    /// (before any cancellation with the numerators).
    pub fn scattering_denominator(&self) -> Laurent {
        &(&self.d_y + &self.n11) + &(&self.n22 + &self.d_z)
    }
}

/// The damping ratio `-Re r/abs(r)` below which a root counts as on the imaginary axis in
/// [`TwoPort::stability`] (`1e-7`; the chapter 2 examples have ratios above `0.5`).
pub const MARGINAL_DAMPING: f64 = 1e-7;

/// The roots of the characteristic polynomial and the verdict.
#[derive(Clone, Debug, PartialEq)]
pub struct Stability {
    /// The characteristic polynomial (ascending powers from [`Laurent::low`]), round-off
    /// coefficients removed.
    pub polynomial: Laurent,
    /// All its roots, with multiplicity.
    pub roots: Vec<Complex>,
    /// The largest real part of a root (`-inf` if there is none).
    pub max_real_part: f64,
    /// Every root in the open left half-plane (damping ratio above [`MARGINAL_DAMPING`]), and the
    /// polynomial not identically zero.
    pub stable: bool,
}
