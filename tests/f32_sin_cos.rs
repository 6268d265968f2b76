//! The float32 `sin_cos` of the `f32` modules (codegen/src/emit/trig_f32.rs)
//! against `f64::sin_cos` of the same `f32` input (accurate to about 1e-16,
//! so the difference is the kernel's error): within 1e-7 absolute for
//! |x| <= 4096 rad, within 1.5 units in the last place of the result's own
//! magnitude for |x| <= pi/4 (where the reduction is exact), as its doc
//! states; beyond 4096 rad, infinities and NaN, `f32::sin` and `f32::cos`.

use symdyn_generated::f32::common::sin_cos;

/// The ulp of `f32` at the magnitude of `v` (at least the smallest normal's).
fn ulp(v: f64) -> f64 {
    let a = (v.abs() as f32).max(f32::MIN_POSITIVE);
    f64::from(f32::from_bits(a.to_bits() + 1) - a)
}

/// The largest absolute error and the largest error in ulps over `xs`,
/// each angle evaluated in a batch of eight (as the generated functions call it).
fn errors(xs: impl Iterator<Item = f32>) -> (f64, f64, usize) {
    let (mut abs, mut ulps, mut count) = (0.0f64, 0.0f64, 0);
    let xs: Vec<f32> = xs.collect();
    for chunk in xs.chunks(8) {
        let mut batch = [0.0f32; 8];
        batch[..chunk.len()].copy_from_slice(chunk);
        let (s, c) = sin_cos(batch);
        for (k, &x) in chunk.iter().enumerate() {
            let (es, ec) = f64::from(x).sin_cos();
            for (got, want) in [(f64::from(s[k]), es), (f64::from(c[k]), ec)] {
                let e = (got - want).abs();
                abs = abs.max(e);
                ulps = ulps.max(e / ulp(want));
            }
            count += 1;
        }
    }
    (abs, ulps, count)
}

/// `n + 1` evenly spaced angles over `[lo, hi]`.
fn sweep(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f32> {
    (0..=n).map(move |i| (lo + (hi - lo) * i as f64 / n as f64) as f32)
}

#[test]
fn within_one_and_a_half_ulps_below_pi_over_four() {
    let quarter = std::f64::consts::FRAC_PI_4;
    let (abs, ulps, count) = errors(sweep(-quarter, quarter, 1_000_000));
    assert!(count > 1_000_000);
    assert!(ulps <= 1.5, "{ulps} ulps");
    assert!(abs <= 1e-7, "{abs:e}");
    // Tiny angles: sin x = x, cos x = 1, to the last bit.
    let tiny: Vec<f32> = (1..200).map(|k| k as f32 * 1e-30).collect();
    let (s, c) = sin_cos::<199>(tiny.clone().try_into().unwrap());
    assert_eq!(s.to_vec(), tiny);
    assert!(c.iter().all(|&c| c == 1.0));
}

#[test]
fn within_1e_7_up_to_4096_rad() {
    for (lo, hi, n) in [
        (-10.0, 10.0, 1_000_000),
        (-100.0, 100.0, 1_000_000),
        (-4096.0, 4096.0, 2_000_000),
    ] {
        let (abs, _, _) = errors(sweep(lo, hi, n));
        assert!(abs <= 1e-7, "[{lo}, {hi}]: {abs:e}");
    }
    // Random angles, and the 32 floats nearest each multiple of pi/2 up to
    // 4096 rad (where the remainder is smallest, so its relative error largest).
    let mut rng = symdyn_test_support::Rng::new(0x5EED);
    let (abs, _, _) = errors((0..1_000_000).map(|_| rng.uniform(-4096.0, 4096.0) as f32));
    assert!(abs <= 1e-7, "random: {abs:e}");
    let near = (-2607i64..=2607).flat_map(|k| {
        let m = (k as f64 * std::f64::consts::FRAC_PI_2) as f32;
        (0..32u32).map(move |i| f32::from_bits(m.to_bits().wrapping_add(i).wrapping_sub(16)))
    });
    let (abs, _, _) = errors(near.filter(|x| x.abs() <= 4096.0));
    assert!(abs <= 1e-7, "near multiples of pi/2: {abs:e}");
}

#[test]
fn beyond_the_limit_and_special_values_use_f32_sin_cos() {
    let x = [4096.5f32, -1e6, 3.0e38, 0.5, 1.0, 2.0];
    let (s, c) = sin_cos(x);
    for k in 0..x.len() {
        assert_eq!((s[k], c[k]), (x[k].sin(), x[k].cos()), "{}", x[k]);
    }
    let (s, c) = sin_cos([f32::INFINITY, f32::NEG_INFINITY, f32::NAN, 0.0]);
    assert!(s[..3].iter().chain(&c[..3]).all(|v| v.is_nan()));
    assert_eq!((s[3], c[3]), (0.0, 1.0));
    // Exactly at the limit, still the kernel, within the bound.
    let (s, c) = sin_cos([4096.0f32, -4096.0]);
    let (es, ec) = 4096f64.sin_cos();
    assert!((f64::from(s[0]) - es).abs() <= 1e-7 && (f64::from(c[0]) - ec).abs() <= 1e-7);
    assert_eq!((s[1], c[1]), (-s[0], c[0]));
}
