//! The batched `sin_cos` of the generated modules (every function's joint
//! angles go through it) against the standard library's `f64::sin_cos`
//! (glibc's correctly rounded sin and cos here): random angles over several
//! ranges, angles at and next to multiples of pi/2, the fast path's limit,
//! non-finite input, and every array length used. The steps differ by target
//! (fused multiply-adds and Estrin's scheme under `target_feature = "fma"`,
//! fdlibm's unfused Horner forms elsewhere; four, two, one angles at a time
//! with AVX): run these tests both on the baseline build and with
//! `RUSTFLAGS="-C target-cpu=native"` on a CPU with FMA; the bounds are the
//! same for both.

use symdyn_generated::folded::puma560::sin_cos;
use symdyn_test_support::Rng;

/// Error of `got` against `want` in units of `want`'s last place (at least the
/// smallest normal's, so an exact zero does not divide by zero).
fn ulps(got: f64, want: f64) -> f64 {
    let ulp = |v: f64| {
        let v = v.abs().max(f64::MIN_POSITIVE);
        f64::from_bits(v.to_bits() + 1) - v
    };
    (got - want).abs() / ulp(want)
}

/// The worst error in ulps of sin and cos over `angles`, six at a time.
fn worst(angles: &[f64]) -> (f64, f64, f64) {
    let mut w = (0.0f64, 0.0f64, 0.0);
    for chunk in angles.chunks_exact(6) {
        let x: [f64; 6] = chunk.try_into().unwrap();
        let (s, c) = sin_cos(x);
        for i in 0..6 {
            let (ws, wc) = x[i].sin_cos();
            let (es, ec) = (ulps(s[i], ws), ulps(c[i], wc));
            if es > w.0 {
                w = (es, w.1, x[i]);
            }
            if ec > w.1 {
                w = (w.0, ec, x[i]);
            }
        }
    }
    w
}

#[test]
fn random_angles_are_within_two_ulps_of_std() {
    // Below pi/4 only the polynomials' error shows; beyond, the roundings of
    // the reduction add up to one ulp of the remainder.
    for (k, scale) in [std::f64::consts::FRAC_PI_4, 4.0, 100.0, 1e4, 524288.0]
        .into_iter()
        .enumerate()
    {
        let angles = Rng::new(k as u64 + 1).vec(600_000, -scale, scale);
        let (s, c, at) = worst(&angles);
        eprintln!(
            "|x| <= {scale}: worst sin {s:.3} ulps, cos {c:.3} ulps (fused: {})",
            cfg!(target_feature = "fma")
        );
        let bound = if k == 0 { 1.0 } else { 2.0 };
        assert!(
            s <= bound && c <= bound,
            "|x| <= {scale}: sin {s} ulps, cos {c} ulps (worst near x = {at:e})"
        );
    }
}

#[test]
fn angles_at_and_next_to_multiples_of_half_pi() {
    // The remainder r is tiny here, so this is where the reduction's error
    // shows: measured in ulps of the result, sin(k pi) ~ 1e-16 included.
    let mut angles = Vec::new();
    for k in (-2000..=2000).chain([-333_000, 333_000, 100_001, -77_777]) {
        let x = k as f64 * std::f64::consts::FRAC_PI_2;
        let mut y = x;
        let mut z = x;
        for _ in 0..4 {
            angles.extend([y, z]);
            y = y.next_up();
            z = z.next_down();
        }
    }
    angles.resize(angles.len().div_ceil(6) * 6, 0.5);
    let (s, c, at) = worst(&angles);
    eprintln!("next to multiples of pi/2: worst sin {s:.3} ulps, cos {c:.3} ulps");
    assert!(
        s <= 2.0 && c <= 2.0,
        "sin {s} ulps, cos {c} ulps (worst near x = {at:e})"
    );
}

#[test]
fn exact_values_and_the_fallback_path() {
    let (s, c) = sin_cos([0.0, -0.0]);
    assert_eq!((s[0], c[0]), (0.0, 1.0));
    assert_eq!((s[1].abs(), c[1]), (0.0, 1.0));
    // Non-finite and beyond-limit angles are std's own results, for the
    // whole call (the fast path is all-or-nothing).
    let x = [0.3, f64::NAN, -1.2, f64::INFINITY, 524288.0f64.next_up(), 1e300];
    let (s, c) = sin_cos(x);
    for i in 0..6 {
        let (ws, wc) = x[i].sin_cos();
        assert!(
            s[i].to_bits() == ws.to_bits() || (s[i].is_nan() && ws.is_nan()),
            "sin {}",
            x[i]
        );
        assert!(
            c[i].to_bits() == wc.to_bits() || (c[i].is_nan() && wc.is_nan()),
            "cos {}",
            x[i]
        );
    }
    // At the limit itself the fast path is taken and still accurate.
    let (s, c) = sin_cos([524288.0, -524288.0]);
    for (i, x) in [524288.0f64, -524288.0].into_iter().enumerate() {
        assert!(ulps(s[i], x.sin()) <= 2.0 && ulps(c[i], x.cos()) <= 2.0, "x = {x}");
    }
}

#[test]
fn every_array_length_gives_the_same_values() {
    let mut rng = Rng::new(99);
    let x: [f64; 7] = std::array::from_fn(|_| rng.uniform(-7.0, 7.0));
    let one: Vec<(f64, f64)> = x
        .iter()
        .map(|&v| {
            let (s, c) = sin_cos([v]);
            (s[0], c[0])
        })
        .collect();
    macro_rules! check {
        ($($n:literal)*) => {$(
            let a: [f64; $n] = x[..$n].try_into().unwrap();
            let (s, c) = sin_cos(a);
            for i in 0..$n {
                assert_eq!((s[i], c[i]), one[i], "length {}, element {i}", $n);
            }
        )*};
    }
    check!(2 3 4 5 6 7);
}
