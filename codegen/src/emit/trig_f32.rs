//! The batched `sin_cos` of an `f32` module ([`ScalarType::F32`](super::ScalarType::F32)):
//! the sines and cosines of a function's joint angles in one call, every step
//! in `f32` arithmetic (a microcontroller whose FPU has single precision only
//! has no `f64` hardware), the same branch-free steps for every element.
//!
//! Method: Cody-Waite reduction x = k pi/2 + r, k the nearest integer to
//! x 2/pi and |r| <= pi/4 (to rounding); pi/2 is split in three `f32` parts,
//! the first two of at most [`SPLIT_BITS`] significant bits, so that their
//! products with k are exact for |k| < 2^12 (|x| <= [`LIMIT`] = 4096 rad
//! gives |k| <= 2608), the third the rest rounded. sin r and cos r are the
//! minimax polynomials of FreeBSD's k_sinf.c and k_cosf.c (Bruce D. Evans,
//! 2005; musl's __sindf.c and __cosdf.c), sin r = r + S1 r^3 + ... + S4 r^9
//! (|sin(r)/r - s(r)| < 2^-37.5 on |r| <= pi/4) and cos r = 1 + C0 r^2 +
//! ... + C3 r^8 (|cos r - c(r)| < 2^-34.1), their coefficients rounded to
//! `f32` and evaluated in `f32` (the kernels there evaluate in `f64`); k mod 4
//! picks and signs them. Angles beyond `LIMIT`, infinities and NaN take
//! `f32::sin` and `f32::cos`.
//!
//! Error bound, against the exact sine and cosine of the `f32` input
//! (tests/f32_sin_cos.rs, against `f64::sin_cos` over sweeps of the range):
//! within 1e-7 absolute (0.84 `f32::EPSILON`; the largest error measured is
//! 8.7e-8) for |x| <= 4096 rad, and within 1.5 units in the last place of
//! its own magnitude for |x| <= pi/4, where the reduction is exact (k = 0).
//! Beyond pi/4 a result near zero (x near a multiple of pi/2) has the
//! absolute bound but not that relative one: the reduction's remainder is
//! accurate to about |k| 2^-48 absolute.

use proc_macro2::TokenStream;

/// 1.5 * 2^23: adding it rounds an `f32` of magnitude below 2^22 to an
/// integer and leaves that integer in the low bits of the significand.
const SHIFT: f32 = 12582912.0;

/// Beyond this (rad), `f32::sin` and `f32::cos`.
pub(crate) const LIMIT: f32 = 4096.0;

/// The significant bits of the first two parts of pi/2.
pub(crate) const SPLIT_BITS: u32 = 12;

/// `v` with only its leading [`SPLIT_BITS`] significant bits (as an `f32`).
fn leading_bits(v: f64) -> f32 {
    let bits = (v as f32).to_bits();
    // Truncate toward zero first, so the rounding of `as f32` cannot carry.
    let truncated = f32::from_bits(bits & !((1 << (24 - SPLIT_BITS)) - 1));
    if f64::from(truncated) > v {
        // `as f32` rounded up: take the part below `v`.
        f32::from_bits(truncated.to_bits() - (1 << (24 - SPLIT_BITS)))
    } else {
        truncated
    }
}

/// pi/2 = PIO2_1 + PIO2_2 + PIO2_3 (to about 2^-48 relative).
pub(crate) fn pio2() -> [f32; 3] {
    let pio2 = std::f64::consts::FRAC_PI_2;
    let p1 = leading_bits(pio2);
    let p2 = leading_bits(pio2 - f64::from(p1));
    let p3 = (pio2 - f64::from(p1) - f64::from(p2)) as f32;
    [p1, p2, p3]
}

// The coefficients by their bits: the f64 values of FreeBSD's and musl's
// hexadecimal literals (in the comments), so each can be checked there.
/// sin r = r + S1 r^3 + S2 r^5 + S3 r^7 + S4 r^9 (FreeBSD k_sinf.c; musl __sindf.c).
pub(crate) const S: [f64; 4] = [
    f64::from_bits(0xBFC55555_54CBAC77), // -0x15555554cbac77.0p-55
    f64::from_bits(0x3F811110_896EFBB2), //  0x111110896efbb2.0p-59
    f64::from_bits(0xBF2A00F9_E2CAE774), // -0x1a00f9e2cae774.0p-65
    f64::from_bits(0x3EC6CD87_8C3B46A7), //  0x16cd878c3b46a7.0p-71
];

/// cos r = 1 + C0 r^2 + C1 r^4 + C2 r^6 + C3 r^8 (FreeBSD k_cosf.c; musl __cosdf.c).
pub(crate) const C: [f64; 4] = [
    f64::from_bits(0xBFDFFFFF_FD0C5E81), // -0x1ffffffd0c5e81.0p-54
    f64::from_bits(0x3FA55553_E1053A42), //  0x155553e1053a42.0p-57
    f64::from_bits(0xBF56C087_E80F1E27), // -0x16c087e80f1e27.0p-62
    f64::from_bits(0x3EF99342_E0EE5069), //  0x199342e0ee5069.0p-68
];

/// The shortest scientific literal that reads back as `v` (an `f32`).
fn lit(v: f32) -> String {
    format!("{v:e}")
}

/// The helper's item.
pub(crate) fn helper() -> TokenStream {
    let constants = |prefix: &str, first: usize, values: &[f64; 4]| {
        values
            .iter()
            .enumerate()
            .map(|(k, v)| format!("const {prefix}{}: f32 = {};", k + first, lit(*v as f32)))
            .collect::<Vec<_>>()
            .join("\n")
    };
    let [p1, p2, p3] = pio2();
    let marker = super::body::SECTION_MARKER;
    let source = format!(
        r#"
        /// Sine and cosine of every angle (rad), in single precision: `(sin, cos)` element by element.
        ///
        /// The robot modules' functions take the sines and cosines of their joint angles from one call
        /// of this. Every step is `f32` arithmetic, for FPUs with single precision only: each angle is
        /// reduced by the nearest multiple k of pi/2 (pi/2 in three parts, the first two of at most 12
        /// significant bits, so that their products with k are exact for |k| < 2^12), the minimax
        /// polynomials of FreeBSD's k_sinf.c and k_cosf.c (degree 9 and 8, coefficients rounded to `f32`)
        /// give sin and cos of the remainder on [-pi/4, pi/4], and k mod 4 picks and signs them: the same
        /// branch-free steps for every element. For |x| <= 4096 rad each result is within 1e-7 of the exact
        /// sine or cosine, and for |x| <= pi/4 (no reduction) within 1.5 units in the last place of its own
        /// magnitude (measured against double precision by symdyn's tests); larger angles, infinities and
        /// NaN are passed to `f32::sin` and `f32::cos`.
        #[inline(always)]
        pub fn sin_cos<const N: usize>(x: [f32; N]) -> ([f32; N], [f32; N]) {{
            {marker}!("adding SHIFT = 1.5 * 2^23 rounds to an integer");
            const SHIFT: f32 = {shift};
            {marker}!("beyond LIMIT, the reduction loses accuracy");
            const LIMIT: f32 = {limit};
            {marker}!("pi/2 = PIO2_1 + PIO2_2 + PIO2_3");
            const PIO2_1: f32 = {p1};
            const PIO2_2: f32 = {p2};
            const PIO2_3: f32 = {p3};
            {marker}!("FreeBSD's minimax coefficients, |r| <= pi/4");
            {s}
            {c}
            if !x.iter().all(|v| v.abs() <= LIMIT) {{
                return (x.map(f32::sin), x.map(f32::cos));
            }}
            let mut sin = [0.0; N];
            let mut cos = [0.0; N];
            for ((x, sin), cos) in x.iter().zip(&mut sin).zip(&mut cos) {{
                {marker}!("x = k pi/2 + r with |r| <= pi/4");
                let t = x * ::core::f32::consts::FRAC_2_PI + SHIFT;
                let k = t - SHIFT;
                let quadrant = t.to_bits();
                let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
                {marker}!("sin r and cos r");
                let z = r * r;
                let sin_r = r + r * z * (S1 + z * (S2 + z * (S3 + z * S4)));
                let cos_r = 1.0 + z * (C0 + z * (C1 + z * (C2 + z * C3)));
                {marker}!("k mod 4 picks and signs them");
                let (s, c) = if quadrant & 1 == 0 {{ (sin_r, cos_r) }} else {{ (cos_r, sin_r) }};
                *sin = f32::from_bits(s.to_bits() ^ ((quadrant & 2) << 30));
                *cos = f32::from_bits(c.to_bits() ^ ((quadrant.wrapping_add(1) & 2) << 30));
            }}
            (sin, cos)
        }}
        "#,
        shift = lit(SHIFT),
        limit = lit(LIMIT),
        p1 = lit(p1),
        p2 = lit(p2),
        p3 = lit(p3),
        s = constants("S", 1, &S),
        c = constants("C", 0, &C),
    );
    source.parse().expect("the f32 sin_cos template is Rust")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The coefficients are the hexadecimal literals of the comments:
    /// significand times a power of two, exactly.
    #[test]
    fn coefficients_are_freebsds() {
        let hex = [
            (0x15555554cbac77u64, -55, -1.0),
            (0x111110896efbb2, -59, 1.0),
            (0x1a00f9e2cae774, -65, -1.0),
            (0x16cd878c3b46a7, -71, 1.0),
            (0x1ffffffd0c5e81, -54, -1.0),
            (0x155553e1053a42, -57, 1.0),
            (0x16c087e80f1e27, -62, -1.0),
            (0x199342e0ee5069, -68, 1.0),
        ];
        for ((m, e, sign), c) in hex.into_iter().zip(S.iter().chain(&C)) {
            assert_eq!(sign * m as f64 * 2f64.powi(e), *c);
        }
    }

    /// The parts of pi/2: the first two short enough that their products
    /// with any |k| < 2^12 are exact, the sum pi/2 to 2^-47 relative.
    #[test]
    fn pi_over_two_is_split_for_exact_products() {
        let [p1, p2, p3] = pio2();
        for p in [p1, p2] {
            let significand = p.to_bits() & 0x7F_FFFF;
            assert_eq!(
                significand & ((1 << (24 - SPLIT_BITS)) - 1),
                0,
                "{p:e} has at most 12 bits"
            );
            for k in [1.0f32, 3.0, 1023.0, 2608.0, 4095.0] {
                assert_eq!(
                    f64::from(k * p),
                    f64::from(k) * f64::from(p),
                    "k = {k}: k * {p:e} is exact"
                );
            }
        }
        let sum = f64::from(p1) + f64::from(p2) + f64::from(p3);
        let error = (sum - std::f64::consts::FRAC_PI_2).abs() / std::f64::consts::FRAC_PI_2;
        assert!(error < 2f64.powi(-47), "{error:e}");
        // |x| <= LIMIT keeps |k| below 2^12 (and k x 2/pi's rounding cannot add one).
        assert!(f64::from(LIMIT) * std::f64::consts::FRAC_2_PI + 1.0 < 4096.0);
    }
}
