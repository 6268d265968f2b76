//! The batched `sin_cos` of a generated file's `common` module (when a
//! function of the file has a joint angle): the sines and cosines of all joint angles of
//! a function in one call, evaluated the same way for every element so the
//! compiler packs several angles into each SIMD instruction.
//!
//! Method (Cody-Waite reduction, fdlibm's kernels): x = k pi/2 + r with k the
//! nearest integer to x 2/pi and |r| <= pi/4; pi/2 is split in three parts, the
//! first two of 33 significant bits so that their products with k (|k| < 2^19)
//! are exact; sin r and cos r are fdlibm's minimax polynomials (k_sin.c and
//! k_cos.c of fdlibm, Sun Microsystems, 1993; the split of pi/2 from its
//! e_rem_pio2.c), and k mod 4 picks and signs them. Angles beyond 2^19 rad,
//! infinities and NaN take `f64::sin_cos`. On targets with FMA
//! (`cfg(target_feature = "fma")`) the same steps are fused multiply-adds and
//! the polynomials are evaluated by Estrin's scheme rather than Horner's
//! (about half the dependency chain); elsewhere they are fdlibm's, unfused.
//! With AVX the angles go four, then two, then one per instruction, so the
//! compiler needs no masked loads or stores (slow on AMD's Zen) for a
//! count that is not a multiple of four. Accuracy against `f64::sin_cos`
//! (tests/batched_trig.rs, on either kind of target): within 1 ulp for
//! |x| <= 100, 2 ulps up to 2^19.

use proc_macro2::TokenStream;

/// 1.5 * 2^52: adding it rounds to an integer and leaves that integer in the
/// low bits of the significand.
const SHIFT: f64 = 6755399441055744.0;
// The constants by their bits, as fdlibm's sources list them (high and low
// 32-bit words), so each can be checked against k_sin.c, k_cos.c and
// e_rem_pio2.c.
/// pi/2 = PIO2_1 + PIO2_2 + PIO2_3 (fdlibm's pio2_1, pio2_2, pio2_2t).
const PIO2_1: f64 = f64::from_bits(0x3FF921FB_54400000);
const PIO2_2: f64 = f64::from_bits(0x3DD0B461_1A600000);
const PIO2_3: f64 = f64::from_bits(0x3BA3198A_2E037073);
/// sin r = r + S1 r^3 + ... + S6 r^13 on |r| <= pi/4 (fdlibm k_sin.c).
const S: [f64; 6] = [
    f64::from_bits(0xBFC55555_55555549),
    f64::from_bits(0x3F811111_1110F8A6),
    f64::from_bits(0xBF2A01A0_19C161D5),
    f64::from_bits(0x3EC71DE3_57B1FE7D),
    f64::from_bits(0xBE5AE5E6_8A2B9CEB),
    f64::from_bits(0x3DE5D93A_5ACFD57C),
];
/// cos r = 1 - r^2/2 + C1 r^4 + ... + C6 r^14 on |r| <= pi/4 (fdlibm k_cos.c).
const C: [f64; 6] = [
    f64::from_bits(0x3FA55555_5555554C),
    f64::from_bits(0xBF56C16C_16C15177),
    f64::from_bits(0x3EFA01A0_19CB1590),
    f64::from_bits(0xBE927E4F_809C52AD),
    f64::from_bits(0x3E21EE9E_BDB4B1C4),
    f64::from_bits(0xBDA8FAE9_BE8838D4),
];

/// The shortest scientific literal that reads back as `v`.
fn lit(v: f64) -> String {
    format!("{v:e}")
}

/// The helper's items: the batched `sin_cos` and `sin_cos_one`, its steps for
/// one angle.
pub(crate) fn helper() -> TokenStream {
    let marker = super::body::SECTION_MARKER;
    let source = format!(
        r#"
        /// Sine and cosine of every angle (rad): `(sin, cos)` element by element.
        ///
        /// The robot modules' functions take the sines and cosines of their joint angles from one call
        /// of this. Each angle is reduced by the nearest multiple k of pi/2 (pi/2 in three parts, the first two
        /// of 33 significant bits, so that their products with k are exact for |k| < 2^19), fdlibm's
        /// minimax polynomials give sin and cos of the remainder on [-pi/4, pi/4], and k mod 4 picks and
        /// signs them: the same branch-free steps for every element, which the compiler evaluates several
        /// angles per SIMD instruction (two per SSE2 instruction on the x86-64 baseline, where the generated
        /// functions pass an even number of angles, padding with 0.0; with AVX four, then two, then one,
        /// so that no masked loads or stores are needed). Where the target has FMA
        /// (`cfg(target_feature = "fma")`), the reduction and the polynomials are fused multiply-adds
        /// and the polynomials are evaluated by Estrin's scheme (shorter dependency chains); elsewhere they
        /// are fdlibm's Horner forms, unfused. The results are within one unit in the last place of
        /// `f64::sin_cos` for |x| <= 100 rad and two up to 2^19 rad (measured by symdyn's tests);
        /// larger angles, infinities and NaN are passed to `f64::sin_cos`.
        #[inline(always)]
        pub fn sin_cos<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {{
            {marker}!("beyond LIMIT, products with k are inexact");
            const LIMIT: f64 = 524288.0;
            if !x.iter().all(|v| v.abs() <= LIMIT) {{
                return (x.map(f64::sin), x.map(f64::cos));
            }}
            let mut sin = [0.0; N];
            let mut cos = [0.0; N];
            {marker}!("with AVX four angles per instruction, then two, then one: no masked loads or stores");
            #[cfg(target_feature = "avx")]
            {{
                let (x4, x) = x.as_chunks::<4>();
                let (sin4, sin) = sin.as_chunks_mut::<4>();
                let (cos4, cos) = cos.as_chunks_mut::<4>();
                for ((x, sin), cos) in x4.iter().zip(sin4).zip(cos4) {{
                    for ((x, sin), cos) in x.iter().zip(sin).zip(cos) {{
                        (*sin, *cos) = sin_cos_one(*x);
                    }}
                }}
                let (x2, x) = x.as_chunks::<2>();
                let (sin2, sin) = sin.as_chunks_mut::<2>();
                let (cos2, cos) = cos.as_chunks_mut::<2>();
                for ((x, sin), cos) in x2.iter().zip(sin2).zip(cos2) {{
                    for ((x, sin), cos) in x.iter().zip(sin).zip(cos) {{
                        (*sin, *cos) = sin_cos_one(*x);
                    }}
                }}
                for ((x, sin), cos) in x.iter().zip(sin).zip(cos) {{
                    (*sin, *cos) = sin_cos_one(*x);
                }}
            }}
            #[cfg(not(target_feature = "avx"))]
            for ((x, sin), cos) in x.iter().zip(&mut sin).zip(&mut cos) {{
                (*sin, *cos) = sin_cos_one(*x);
            }}
            (sin, cos)
        }}

        /// The steps of [`sin_cos`] for one angle, |x| <= 2^19.
        #[inline(always)]
        fn sin_cos_one(x: f64) -> (f64, f64) {{
            {constants}
            #[cfg(target_feature = "fma")]
            let (t, sin_r, cos_r) = {{
                {fused}
            }};
            #[cfg(not(target_feature = "fma"))]
            let (t, sin_r, cos_r) = {{
                {unfused}
            }};
            {marker}!("k mod 4 picks and signs them");
            {pick}
            (sin, cos)
        }}
        "#,
        constants = constant_items(),
        fused = fused_kernel("f64::mul_add"),
        unfused = unfused_kernel(),
        pick = pick(),
    );
    source.parse().expect("the sin_cos template is Rust")
}

/// The constants' items of `sin_cos_one` (`SHIFT`, the parts of pi/2, the
/// coefficients), each with its comment.
fn constant_items() -> String {
    let marker = super::body::SECTION_MARKER;
    let constants = |prefix: &str, values: &[f64; 6]| {
        values
            .iter()
            .enumerate()
            .map(|(k, v)| format!("const {prefix}{}: f64 = {};", k + 1, lit(*v)))
            .collect::<Vec<_>>()
            .join("\n")
    };
    format!(
        r#"{marker}!("adding SHIFT = 1.5 * 2^52 rounds to an integer");
        const SHIFT: f64 = {shift};
        {marker}!("pi/2 = PIO2_1 + PIO2_2 + PIO2_3");
        const PIO2_1: f64 = {p1};
        const PIO2_2: f64 = {p2};
        const PIO2_3: f64 = {p3};
        {marker}!("fdlibm's minimax coefficients, |r| <= pi/4");
        {s}
        {c}"#,
        shift = lit(SHIFT),
        p1 = lit(PIO2_1),
        p2 = lit(PIO2_2),
        p3 = lit(PIO2_3),
        s = constants("S", &S),
        c = constants("C", &C)
    )
}

/// The last step for one angle: `sin` and `cos` from `t` (whose low bits
/// are k), `sin_r` and `cos_r`.
fn pick() -> &'static str {
    "let quadrant = t.to_bits();
    let (s, c) = if quadrant & 1 == 0 { (sin_r, cos_r) } else { (cos_r, sin_r) };
    let sin = f64::from_bits(s.to_bits() ^ ((quadrant & 2) << 62));
    let cos = f64::from_bits(c.to_bits() ^ ((quadrant.wrapping_add(1) & 2) << 62));"
}

/// fdlibm's steps (Horner's scheme, no fused operations): `(t, sin r, cos r)`
/// for `x`, `t`'s low bits holding k; the same text for an `f64` and for an
/// `F64x4` (whose operators take `f64` constants).
fn unfused_kernel() -> String {
    let marker = super::body::SECTION_MARKER;
    format!(
        r#"
                {marker}!("x = k pi/2 + r with |r| <= pi/4");
                let t = x * ::core::f64::consts::FRAC_2_PI + SHIFT;
                let k = t - SHIFT;
                let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
                {marker}!("sin r and cos r");
                let z = r * r;
                let sin_r = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
                let half = 0.5 * z;
                let w = 1.0 - half;
                let cos_r = w + (((1.0 - w) - half) + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6))))));
                (t, sin_r, cos_r)
        "#
    )
}

/// The same steps fused (`mul_add`, the function `f64::mul_add` or
/// `F64x4::mul_add`), the polynomials by Estrin's scheme: `(t, sin r, cos r)`
/// for `x`.
fn fused_kernel(mul_add: &str) -> String {
    let marker = super::body::SECTION_MARKER;
    format!(
        r#"
                {marker}!("x = k pi/2 + r with |r| <= pi/4");
                let t = {m}(x, ::core::f64::consts::FRAC_2_PI, SHIFT);
                let k = t - SHIFT;
                let r = {m}(-k, PIO2_3, {m}(-k, PIO2_2, {m}(-k, PIO2_1, x)));
                {marker}!("sin r and cos r, the polynomials in z = r^2 by Estrin's scheme");
                let z = r * r;
                let z2 = z * z;
                let z4 = z2 * z2;
                let p = {m}(z4, {m}(z, S6, S5), {m}(z2, {m}(z, S4, S3), {m}(z, S2, S1)));
                let q = {m}(z4, {m}(z, C6, C5), {m}(z2, {m}(z, C4, C3), {m}(z, C2, C1)));
                let sin_r = {m}(r * z, p, r);
                let half = 0.5 * z;
                let w = 1.0 - half;
                let cos_r = w + {m}(z2, q, (1.0 - w) - half);
                (t, sin_r, cos_r)
        "#,
        m = mul_add
    )
}

/// `sin_cos_x4` of the lane items: with AVX [`helper`]'s `sin_cos_one` lane
/// by lane (which LLVM packs into one instruction per step), elsewhere the
/// same steps written over `F64x4` (`sin_cos_one_x4`, each step one operation
/// of the four lanes as in the four-lane functions; a loop over lanes LLVM
/// vectorized across angles, with shuffles, on SSE2: slower per state than
/// the scalar `sin_cos`); angles beyond 2^19 rad, infinities and NaN go to a
/// function of their own that is never inlined, so that the compiler cannot
/// evaluate its `f64::sin_cos` calls speculatively on the common path (it
/// may for calls written inline, since they have no side effects). The
/// range check is one test of all lanes, so the common path has one branch.
pub(crate) fn lane_helper() -> TokenStream {
    let source = r#"
        /// `sin_cos` of four lanes per angle: `(sin, cos)` element by element, by the steps of the
        /// batched [`sin_cos`] (the same results lane by lane).
        #[inline(always)]
        pub fn sin_cos_x4<const N: usize>(x: [F64x4; N]) -> ([F64x4; N], [F64x4; N]) {
            const LIMIT: f64 = 524288.0;
            let mut within = true;
            for v in &x {
                for a in &v.0 {
                    within &= a.abs() <= LIMIT;
                }
            }
            if !within {
                return sin_cos_x4_beyond(x);
            }
            let mut sin = [F64x4([0.0; 4]); N];
            let mut cos = [F64x4([0.0; 4]); N];
            {marker}!("with AVX lane by lane (LLVM packs the four lanes), elsewhere over F64x4");
            #[cfg(target_feature = "avx")]
            for ((x, sin), cos) in x.iter().zip(&mut sin).zip(&mut cos) {
                for ((x, sin), cos) in x.0.iter().zip(&mut sin.0).zip(&mut cos.0) {
                    (*sin, *cos) = sin_cos_one(*x);
                }
            }
            #[cfg(not(target_feature = "avx"))]
            for ((x, sin), cos) in x.iter().zip(&mut sin).zip(&mut cos) {
                (*sin, *cos) = sin_cos_one_x4(*x);
            }
            (sin, cos)
        }

        /// The steps of `sin_cos_one` for four lanes, written over `F64x4` so that each is one
        /// operation of all lanes (the same operations lane by lane).
        #[cfg(not(target_feature = "avx"))]
        #[inline(always)]
        fn sin_cos_one_x4(x: F64x4) -> (F64x4, F64x4) {
            {constants}
            #[cfg(target_feature = "fma")]
            let (t, sin_r, cos_r) = {
                {fused}
            };
            #[cfg(not(target_feature = "fma"))]
            let (t, sin_r, cos_r) = {
                {unfused}
            };
            {marker}!("k mod 4 picks and signs them, lane by lane");
            let mut sin = [0.0; 4];
            let mut cos = [0.0; 4];
            let lanes = sin.iter_mut().zip(&mut cos).zip(t.0).zip(sin_r.0).zip(cos_r.0);
            for ((((s_out, c_out), t), sin_r), cos_r) in lanes {
                {pick}
                (*s_out, *c_out) = (sin, cos);
            }
            (F64x4(sin), F64x4(cos))
        }

        /// [`sin_cos_x4`] by `f64::sin` and `f64::cos`, for angles beyond 2^19 rad, infinities and NaN.
        #[cold]
        #[inline(never)]
        pub fn sin_cos_x4_beyond<const N: usize>(x: [F64x4; N]) -> ([F64x4; N], [F64x4; N]) {
            (x.map(|v| F64x4(v.0.map(f64::sin))), x.map(|v| F64x4(v.0.map(f64::cos))))
        }
        "#
    .replace("{constants}", &constant_items())
    .replace("{fused}", &fused_kernel("F64x4::mul_add"))
    .replace("{unfused}", &unfused_kernel())
    .replace("{pick}", pick())
    .replace("{marker}", super::body::SECTION_MARKER);
    source.parse().expect("the sin_cos_x4 template is Rust")
}
