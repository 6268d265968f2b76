//! Chapter 2 analyses of 1-DOF bilateral laws (`symdyn::analysis`) against independent values.
//!
//! The expected numbers come from the control specification `docs/CONTROL.md` (computed there
//! with scipy/sympy from the thesis's formulas), from closed forms derived there (2.3, 2.4, 2.5,
//! 4.7), or from a direct
//! solve of the time-domain equations written out in this file. None is taken from the code
//! under test.

use super::helpers::Rng;
use symdyn::analysis::{
    AnalysisError, AnalysisSettings, Arm, ArmSignals, Arms, Complex, ConventionalScheme, DEFAULT_TOLERANCE, Damping,
    FrequencyGrid, GeneralLaw, IdealResponse, Impedance, IndexSettings, IntervenientParams, KappaLaw, Laurent, Object,
    PASSIVITY_TOLERANCE, Quadrature, ServoGains, TwoPort, analyze, indices, intervenient_passivity,
    intervenient_scattering_matrix, intervenient_singular_values, passivity, performance_indices, polynomial,
    singular_values,
};

// ------------------------------------------------------------------------------------------
// Helpers

/// Asserts that `value` rounds to the printed reference `expected` ("0.03361", "1.455e6",
/// "-0.083"): it lies within half a unit of the last printed digit.
fn assert_rounds_to(value: f64, expected: &str, what: &str) {
    let (mantissa, exponent) = match expected.split_once('e') {
        Some((m, e)) => (m, e.parse::<i32>().unwrap()),
        None => (expected, 0),
    };
    let decimals = mantissa.split_once('.').map_or(0, |(_, d)| d.len() as i32);
    let unit = 10f64.powi(exponent - decimals);
    let reference: f64 = expected.parse().unwrap();
    assert!(
        (value - reference).abs() <= 0.5 * unit * (1.0 + 1e-9),
        "{what}: computed {value} does not round to the reference {expected}"
    );
}

const OPERATOR: Impedance = Impedance::CHAPTER_2_OPERATOR;

/// The five objects of the chapter 2 example, in the order of CONTROL.md's tables.
fn objects() -> [(Object, &'static str); 5] {
    [
        (Object::Impedance(Impedance::CHAPTER_2_CASE_1), "case 1"),
        (Object::Impedance(Impedance::CHAPTER_2_CASE_2), "case 2"),
        (Object::Impedance(Impedance::CHAPTER_2_CASE_3), "case 3"),
        (Object::FreeSpace, "Z_L = 0"),
        (Object::Immovable, "Z_L = inf"),
    ]
}

const SCHEMES: [(ConventionalScheme, &str); 3] = [
    (ConventionalScheme::SymmetricPositionServo, "SPS"),
    (ConventionalScheme::ForceReflection, "FR"),
    (ConventionalScheme::ForceReflectingServo, "FRS"),
];

fn chapter2_two_port(scheme: ConventionalScheme) -> TwoPort {
    TwoPort::new(&GeneralLaw::chapter2(scheme), &Arms::THESIS)
}

fn random_arms(rng: &mut Rng) -> Arms {
    Arms {
        master: Arm {
            m: rng.uniform(0.5, 5.0),
            b: rng.uniform(0.0, 1.0),
        },
        slave: Arm {
            m: rng.uniform(0.5, 5.0),
            b: rng.uniform(0.0, 1.0),
        },
    }
}

fn random_admissible(rng: &mut Rng) -> IntervenientParams {
    IntervenientParams {
        k1: rng.uniform(0.5, 30.0),
        k2: rng.uniform(1.0, 200.0),
        lambda: rng.uniform(0.0, 2.0),
        m_hat: rng.uniform(0.0, 3.0),
        b_hat: rng.uniform(0.0, 3.0),
        c_hat: rng.uniform(0.0, 100.0),
        k_mf: rng.uniform(0.0, 3.0),
        k_sf: rng.uniform(0.0, 3.0),
    }
}

fn random_gains(rng: &mut Rng) -> GeneralLaw {
    let mut g = [0.0; 16];
    for x in &mut g {
        *x = rng.uniform(-3.0, 3.0);
    }
    GeneralLaw {
        k_mpm: 100.0 * g[0],
        kd_mpm: 10.0 * g[1],
        kdd_mpm: g[2],
        k_mfm: g[3],
        k_mps: 100.0 * g[4],
        kd_mps: 10.0 * g[5],
        kdd_mps: g[6],
        k_mfs: g[7],
        k_spm: 100.0 * g[8],
        kd_spm: 10.0 * g[9],
        kdd_spm: g[10],
        k_sfm: g[11],
        k_sps: 100.0 * g[12],
        kd_sps: 10.0 * g[13],
        kdd_sps: g[14],
        k_sfs: g[15],
    }
}

fn random_signals(rng: &mut Rng) -> ArmSignals {
    ArmSignals {
        x: rng.uniform(-1.0, 1.0),
        v: rng.uniform(-1.0, 1.0),
        a: rng.uniform(-1.0, 1.0),
        f: rng.uniform(-1.0, 1.0),
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}

fn laws_equal(a: &GeneralLaw, b: &GeneralLaw, tol: f64) -> bool {
    let fa = [
        a.k_mpm, a.kd_mpm, a.kdd_mpm, a.k_mfm, a.k_mps, a.kd_mps, a.kdd_mps, a.k_mfs, a.k_spm, a.kd_spm, a.kdd_spm,
        a.k_sfm, a.k_sps, a.kd_sps, a.kdd_sps, a.k_sfs,
    ];
    let fb = [
        b.k_mpm, b.kd_mpm, b.kdd_mpm, b.k_mfm, b.k_mps, b.kd_mps, b.kdd_mps, b.k_mfs, b.k_spm, b.kd_spm, b.kdd_spm,
        b.k_sfm, b.k_sps, b.kd_sps, b.kdd_sps, b.k_sfs,
    ];
    fa.iter().zip(&fb).all(|(x, y)| close(*x, *y, tol))
}

// ------------------------------------------------------------------------------------------
// A direct solve of the time-domain equations in the Laplace domain (independent of the N's)

/// Solves `a u = b` by Gaussian elimination with partial pivoting.
fn solve(mut a: Vec<Vec<Complex>>, mut b: Vec<Complex>) -> Vec<Complex> {
    let n = b.len();
    for k in 0..n {
        let p = (k..n).max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs())).unwrap();
        a.swap(k, p);
        b.swap(k, p);
        assert!(a[k][k].abs() > 0.0, "singular system");
        for i in k + 1..n {
            let f = a[i][k] / a[k][k];
            for j in k..n {
                let t = a[k][j];
                a[i][j] -= f * t;
            }
            let t = b[k];
            b[i] -= f * t;
        }
    }
    let mut u = vec![Complex::ZERO; n];
    for k in (0..n).rev() {
        let mut acc = b[k];
        for j in k + 1..n {
            acc -= a[k][j] * u[j];
        }
        u[k] = acc / a[k][k];
    }
    u
}

/// The rows of the arm equations (2.1)-(2.2) and the law (2.5)-(2.6) in the unknowns
/// `u = [X_m, X_s, F_m, F_s, T_m, T_s]`, each row `sum a_j u_j = 0`:
/// `T_m + F_m = (m_m s^2 + b_m s) X_m`, `T_s - F_s = (m_s s^2 + b_s s) X_s`,
/// `T_m = (K_mpm + K'_mpm s + K''_mpm s^2) X_m + K_mfm F_m - (K_mps + ...) X_s - K_mfs F_s`, etc.
fn arm_and_law_rows(law: &GeneralLaw, arms: &Arms, s: Complex) -> Vec<Vec<Complex>> {
    let c = Complex::real;
    let s2 = s * s;
    let poly = |k: f64, kd: f64, kdd: f64| s2 * kdd + s * kd + k;
    let (mm, bm, ms, bs) = (arms.master.m, arms.master.b, arms.slave.m, arms.slave.b);
    vec![
        // (2.1): (m_m s^2 + b_m s) X_m - F_m - T_m = 0
        vec![s2 * mm + s * bm, c(0.0), c(-1.0), c(0.0), c(-1.0), c(0.0)],
        // (2.2): (m_s s^2 + b_s s) X_s + F_s - T_s = 0
        vec![c(0.0), s2 * ms + s * bs, c(0.0), c(1.0), c(0.0), c(-1.0)],
        // (2.5)
        vec![
            -poly(law.k_mpm, law.kd_mpm, law.kdd_mpm),
            poly(law.k_mps, law.kd_mps, law.kdd_mps),
            c(-law.k_mfm),
            c(law.k_mfs),
            c(1.0),
            c(0.0),
        ],
        // (2.6)
        vec![
            -poly(law.k_spm, law.kd_spm, law.kdd_spm),
            poly(law.k_sps, law.kd_sps, law.kdd_sps),
            c(-law.k_sfm),
            c(law.k_sfs),
            c(0.0),
            c(1.0),
        ],
    ]
}

/// `[X_m, X_s, F_m, F_s]` for `tau_op = 1` (the four transfer functions), with the object (3.3)
/// `F_s = (m_w s^2 + b_w s + c_w) X_s` (or `F_s = 0`, or `X_s = 0`) and the operator (2.4)
/// `1 - F_m = (m_op s^2 + b_op s + c_op) X_m`.
fn direct_transfer_functions(
    law: &GeneralLaw,
    arms: &Arms,
    object: &Object,
    op: &Impedance,
    s: Complex,
) -> [Complex; 4] {
    let c = Complex::real;
    let s2 = s * s;
    let mut rows = arm_and_law_rows(law, arms, s);
    rows.push(match object {
        Object::Impedance(o) => vec![c(0.0), -(s2 * o.m + s * o.b + o.c), c(0.0), c(1.0), c(0.0), c(0.0)],
        Object::FreeSpace => vec![c(0.0), c(0.0), c(0.0), c(1.0), c(0.0), c(0.0)],
        Object::Immovable => vec![c(0.0), c(1.0), c(0.0), c(0.0), c(0.0), c(0.0)],
    });
    rows.push(vec![
        s2 * op.m + s * op.b + op.c,
        c(0.0),
        c(1.0),
        c(0.0),
        c(0.0),
        c(0.0),
    ]);
    let b = vec![c(0.0), c(0.0), c(0.0), c(0.0), c(0.0), c(1.0)];
    let u = solve(rows, b);
    [u[0], u[1], u[2], u[3]]
}

/// The scattering matrix from the waves: impose `a = (V + I)/2` at both ports
/// (`V = [F_m, F_s]`, `I = [s X_m, -s X_s]`) and read `b = (V - I)/2`, one column per unit `a`.
fn direct_scattering(law: &GeneralLaw, arms: &Arms, s: Complex) -> [[Complex; 2]; 2] {
    let c = Complex::real;
    let mut m = [[Complex::ZERO; 2]; 2];
    for j in 0..2 {
        let mut rows = arm_and_law_rows(law, arms, s);
        rows.push(vec![s, c(0.0), c(1.0), c(0.0), c(0.0), c(0.0)]); // F_m + s X_m = 2 a_1
        rows.push(vec![c(0.0), -s, c(0.0), c(1.0), c(0.0), c(0.0)]); // F_s - s X_s = 2 a_2
        let mut b = vec![c(0.0); 6];
        b[4 + j] = c(2.0);
        let u = solve(rows, b);
        m[0][j] = (u[2] - s * u[0]) / 2.0;
        m[1][j] = (u[3] + s * u[1]) / 2.0;
    }
    m
}

/// Every law family of this module, for the cross-checks.
fn assorted_laws() -> Vec<(GeneralLaw, Arms, String)> {
    let mut out = Vec::new();
    for (scheme, name) in SCHEMES {
        out.push((GeneralLaw::chapter2(scheme), Arms::THESIS, format!("{name} ch2")));
        out.push((
            GeneralLaw::chapter6(scheme),
            Arms::equal(5.48, 0.0),
            format!("{name} ch6"),
        ));
    }
    out.push((
        GeneralLaw::ideal_response_iii(&Arms::THESIS, 20.0, 100.0, 0.5, 1.5),
        Arms::THESIS,
        "(3.17)".into(),
    ));
    out.push((
        GeneralLaw::intervenient(&Arms::THESIS, &IntervenientParams::CHAPTER_3_CASE_3),
        Arms::THESIS,
        "(3.22)".into(),
    ));
    let kappa = KappaLaw::chapter6(0.5);
    out.push((kappa.gains(), kappa.arms(), "kappa 0.5".into()));
    let mut rng = Rng::new(7);
    for i in 0..4 {
        let arms = random_arms(&mut rng);
        out.push((random_gains(&mut rng), arms, format!("random {i}")));
        let p = random_admissible(&mut rng);
        out.push((GeneralLaw::intervenient(&arms, &p), arms, format!("random (3.22) {i}")));
    }
    out
}

// ------------------------------------------------------------------------------------------
// Cross-check against the time-domain equations (cannot pass vacuously)

#[test]
fn two_port_transfer_functions_equal_a_direct_solve_of_the_time_domain_equations() {
    let mut objects: Vec<Object> = objects().iter().map(|o| o.0).collect();
    objects.push(Object::Impedance(Impedance::CHAPTER_3_OBJECT));
    let mut checked = 0;
    for (law, arms, name) in assorted_laws() {
        let tp = TwoPort::new(&law, &arms);
        for object in &objects {
            for op in [OPERATOR, Impedance::CHAPTER_3_OPERATOR] {
                let tf = tp.transfer_functions(object, &op);
                let dp = tp.position_difference(object, &op);
                let df = tp.force_difference(object, &op);
                for w in [0.01, 0.3, 4.66, 50.0, 1000.0] {
                    let s = Complex::on_axis(w);
                    let [xm, xs, fm, fs] = direct_transfer_functions(&law, &arms, object, &op, s);
                    // Scales: the input is tau_op = 1 N, so forces are compared to 1e-10 N at least,
                    // and displacements to 1e-10 of the operator's own response 1/(s Z_G) at
                    // least (a law with an ideal response makes some of them vanish exactly).
                    let pos = xm.abs().max(xs.abs()).max((s * op.at(s)).recip().abs());
                    let force = fm.abs().max(fs.abs()).max(1.0);
                    let ok = |a: Complex, b: Complex, scale: f64| (a - b).abs() <= 1e-10 * scale;
                    assert!(ok(tf.g_mp.eval(s), xm, pos), "{name} {object:?} w={w}: G_mp");
                    assert!(ok(tf.g_sp.eval(s), xs, pos), "{name} {object:?} w={w}: G_sp");
                    assert!(ok(tf.g_mf.eval(s), fm, force), "{name} {object:?} w={w}: G_mf");
                    assert!(ok(tf.g_sf.eval(s), fs, force), "{name} {object:?} w={w}: G_sf");
                    assert!(ok(dp.eval(s), xm - xs, pos), "{name} {object:?} w={w}: G_mp - G_sp");
                    assert!(ok(df.eval(s), fm - fs, force), "{name} {object:?} w={w}: G_mf - G_sf");
                    if let Object::Impedance(o) = object {
                        // Relative differences against G_0p = 1/(s (Z_L + Z_G)), G_0f = Z_L/(Z_L + Z_G).
                        let (zl, zg) = (o.at(s), op.at(s));
                        let g0p = (s * (zl + zg)).recip();
                        let g0f = zl / (zl + zg);
                        let rp = tp.relative_position_difference(object, &op).unwrap().eval(s);
                        let rf = tp.relative_force_difference(object, &op).unwrap().eval(s);
                        assert!(
                            ok(rp, (xm - xs) / g0p, pos / g0p.abs()),
                            "{name} {object:?} w={w}: relative p"
                        );
                        assert!(
                            ok(rf, (fm - fs) / g0f, force / g0f.abs()),
                            "{name} {object:?} w={w}: relative f"
                        );
                    } else {
                        assert!(tp.relative_position_difference(object, &op).is_none());
                        assert!(tp.relative_force_difference(object, &op).is_none());
                    }
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 1000);
}

#[test]
fn scattering_matrix_2_59_equals_the_wave_solve_of_the_time_domain_equations() {
    for (law, arms, name) in assorted_laws() {
        let tp = TwoPort::new(&law, &arms);
        for w in [1e-3, 0.05, 1.0, 7.447, 120.0, 1e4] {
            let s = Complex::on_axis(w);
            let a = tp.scattering_matrix(s);
            let b = direct_scattering(&law, &arms, s);
            // Compared to 1e-10 of the matrix's size: the direct solve is ill-conditioned for stiff
            // laws at low frequency (K_p/w = 1.4e6 for the chapter 6 gains at w = 1e-3, where it
            // loses about 1e-10 absolute against the hand value of (3.30)); an error in (2.59)
            // would show as a difference of order 1.
            let norm = b.iter().flatten().map(|z| z.abs()).fold(0.0, f64::max);
            for i in 0..2 {
                for j in 0..2 {
                    assert!(
                        (a[i][j] - b[i][j]).abs() <= 1e-10 * (1.0 + norm),
                        "{name} w={w} S[{i}][{j}]: {a:?} vs {b:?}"
                    );
                }
            }
        }
    }
}

// ------------------------------------------------------------------------------------------
// CONTROL.md 4.4: J_p, J_f

#[test]
fn j_p_and_j_f_reproduce_the_tables_of_control_4_4() {
    // Interpretation A; rows SPS, FR, FRS; columns case 1, 2, 3, Z_L = 0, Z_L = inf.
    let j_p = [
        ["0.03361", "0.03837", "0.04120", "0.03219", "0.04120"],
        ["0.07057", "0.06942", "0.06962", "0.07234", "0.06963"],
        ["0.09632", "0.08765", "0.08504", "0.1014", "0.08504"],
    ];
    let j_f = [
        ["304.2", "305.1", "306.3", "304.5", "306.3"],
        ["298.8", "304.0", "307.4", "298.2", "307.4"],
        ["161.1", "164.2", "166.1", "160.5", "166.1"],
    ];
    for (row, (scheme, name)) in SCHEMES.iter().enumerate() {
        let tp = chapter2_two_port(*scheme);
        for (col, (object, oname)) in objects().iter().enumerate() {
            let ix = performance_indices(&tp, object, &OPERATOR, &IndexSettings::interpretation_a()).unwrap();
            assert_rounds_to(ix.j_p, j_p[row][col], &format!("J_p {name} {oname}"));
            assert_rounds_to(ix.j_f, j_f[row][col], &format!("J_f {name} {oname}"));
        }
    }
}

#[test]
fn relative_indices_reproduce_control_4_4_and_are_undefined_for_the_limits() {
    // (J_p, J_f) relative, cases 1, 2, 3.
    let reference = [
        [("297.7", "643.5"), ("1598", "337.4"), ("1.455e6", "306.4")],
        [("309.1", "615.0"), ("1665", "336.7"), ("1.536e6", "307.4")],
        [("581.0", "328.7"), ("3148", "181.5"), ("2.905e6", "166.1")],
    ];
    for (row, (scheme, name)) in SCHEMES.iter().enumerate() {
        let tp = chapter2_two_port(*scheme);
        for (col, (object, oname)) in objects().iter().enumerate() {
            let ix = performance_indices(&tp, object, &OPERATOR, &IndexSettings::default()).unwrap();
            if col < 3 {
                assert_rounds_to(
                    ix.j_p_relative.unwrap(),
                    reference[row][col].0,
                    &format!("rel J_p {name} {oname}"),
                );
                assert_rounds_to(
                    ix.j_f_relative.unwrap(),
                    reference[row][col].1,
                    &format!("rel J_f {name} {oname}"),
                );
            } else {
                assert_eq!((ix.j_p_relative, ix.j_f_relative), (None, None), "{name} {oname}");
            }
        }
    }
}

#[test]
fn interpretations_b_and_c_of_the_frequency_unit() {
    let tp = chapter2_two_port(ConventionalScheme::SymmetricPositionServo);
    let case1 = Object::Impedance(Impedance::CHAPTER_2_CASE_1);
    let b = performance_indices(&tp, &case1, &OPERATOR, &IndexSettings::interpretation_b()).unwrap();
    assert_rounds_to(b.j_p, "0.005349", "J_p interpretation B");
    assert_rounds_to(b.j_f, "48.42", "J_f interpretation B");
    let c = performance_indices(&tp, &case1, &OPERATOR, &IndexSettings::interpretation_c()).unwrap();
    assert_rounds_to(c.j_p, "0.02811", "J_p interpretation C");
    assert_rounds_to(c.j_f, "49.69", "J_f interpretation C");
}

#[test]
fn j_f_tends_to_the_apparent_mass_asymptote_of_control_4_4() {
    // Above about 30 rad/s abs(G_mf - G_sf) -> m_m/(m_m + m_op) = 2/3 for SPS and FR, and
    // 0.364 (= (2/3.5)/(2/3.5 + 1)) for FRS; the integral of the weight alone is "453"
    // (CONTROL.md truncates: integral_0^W dw/sqrt(1 + (w T)^2) = asinh(W T)/T = 453.53).
    let t = 1.0 / (2.0 * std::f64::consts::PI * 50.0);
    let w_max = 2.0 * std::f64::consts::PI * 100.0;
    let lag = indices::Weight::FirstOrderLag { time_constant: t };
    let total = indices::integrate(|w| lag.at(w), 0.0, w_max, &Quadrature::default())
        .unwrap()
        .value;
    assert!(
        (total - (w_max * t).asinh() / t).abs() < 1e-9 * total && total.floor() == 453.0,
        "{total}"
    );
    let w = Complex::on_axis(2000.0);
    for (scheme, asymptote) in [
        (ConventionalScheme::SymmetricPositionServo, 2.0 / 3.0),
        (ConventionalScheme::ForceReflection, 2.0 / 3.0),
        (
            ConventionalScheme::ForceReflectingServo,
            (2.0 / 3.5) / (2.0 / 3.5 + 1.0),
        ),
    ] {
        let tp = chapter2_two_port(scheme);
        let df = tp
            .force_difference(&Object::Impedance(Impedance::CHAPTER_2_CASE_1), &OPERATOR)
            .eval(w)
            .abs();
        assert!((df - asymptote).abs() < 0.01, "{scheme:?}: {df} vs {asymptote}");
    }
}

// ------------------------------------------------------------------------------------------
// CONTROL.md 4.5: stability

#[test]
fn stability_root_real_parts_reproduce_control_4_5() {
    let reference = [
        ["-0.165", "-6.00", "-1.006", "-0.083", "-11.7"],
        ["-1.21", "-1.89", "-1.0006", "-0.54", "-3.37"],
        ["-1.08", "-2.45", "-1.0007", "-0.52", "-6.38"],
    ];
    for (row, (scheme, name)) in SCHEMES.iter().enumerate() {
        let tp = chapter2_two_port(*scheme);
        for (col, (object, oname)) in objects().iter().enumerate() {
            let st = tp.stability(object, &OPERATOR, DEFAULT_TOLERANCE);
            assert!(st.stable, "{name} {oname}");
            assert_rounds_to(
                st.max_real_part,
                reference[row][col],
                &format!("max Re root {name} {oname}"),
            );
            // s^2 H has degree 4 (m_m m_s (m_w + m_op)... leading); s (N11 + D_Z Z_G) degree 2.
            let degree = if col == 4 { 2 } else { 4 };
            assert_eq!(st.roots.len(), degree, "{name} {oname}");
            // Each root is a root of the polynomial.
            for r in &st.roots {
                let p = st.polynomial.eval(*r).abs();
                let bound: f64 = st
                    .polynomial
                    .coefficients()
                    .iter()
                    .enumerate()
                    .map(|(k, c)| c.abs() * r.abs().powi(k as i32 + st.polynomial.low()))
                    .sum();
                assert!(p <= 1e-12 * bound, "{name} {oname}: residual {p} at {r:?}");
            }
        }
    }
    // The nearly rigid object's own mode: 1e4 s^2 + 2e4 s + 4e4 has roots -1 +- j sqrt(3); the
    // closed loop's slowest pair sits next to it.
    let st =
        chapter2_two_port(ConventionalScheme::ForceReflection).stability(&objects()[2].0, &OPERATOR, DEFAULT_TOLERANCE);
    assert!(
        st.roots
            .iter()
            .any(|r| (r.re + 1.0).abs() < 0.01 && (r.im.abs() - 3f64.sqrt()).abs() < 0.01)
    );
}

#[test]
fn an_unstable_loop_is_reported_unstable() {
    // A position servo with negative velocity gains: (2.55) must have a right-half-plane root.
    let law = GeneralLaw::symmetric_position_servo(&ServoGains {
        k_p: 500.0,
        k_v: -60.0,
        damping: Damping::OwnVelocity,
    });
    let st = TwoPort::new(&law, &Arms::THESIS).stability(&Object::FreeSpace, &OPERATOR, DEFAULT_TOLERANCE);
    assert!(!st.stable && st.max_real_part > 0.0);
}

// ------------------------------------------------------------------------------------------
// CONTROL.md 4.6: scattering matrix and passivity

#[test]
fn sigma_max_of_the_conventional_schemes_reproduces_control_4_6() {
    let grid = FrequencyGrid::thesis();
    // SPS: 1.000000000, approached from below as w -> 0 (the lowest grid point).
    let sps = passivity(
        &chapter2_two_port(ConventionalScheme::SymmetricPositionServo),
        &grid,
        PASSIVITY_TOLERANCE,
    )
    .unwrap();
    assert_rounds_to(sps.max_singular_value, "1.000000000", "SPS sigma_max");
    assert!(sps.max_singular_value <= 1.0);
    assert_eq!(sps.at_frequency, 1e-3);
    assert!(sps.refined_maximum.is_none());
    assert!(sps.passive);
    // FR: 1.104172725 at 4.66 rad/s.
    let fr = passivity(
        &chapter2_two_port(ConventionalScheme::ForceReflection),
        &grid,
        PASSIVITY_TOLERANCE,
    )
    .unwrap();
    assert_rounds_to(fr.max_singular_value, "1.104172725", "FR sigma_max on the grid");
    assert_rounds_to(fr.refined_maximum.unwrap().1, "1.104172725", "FR sigma_max refined");
    assert_rounds_to(fr.at_frequency, "4.66", "FR frequency");
    assert!(!fr.passive);
    // FRS: 1.3695919 on the grid at 7.447 rad/s; 1.369592601 between grid points at 7.44.
    let frs = passivity(
        &chapter2_two_port(ConventionalScheme::ForceReflectingServo),
        &grid,
        PASSIVITY_TOLERANCE,
    )
    .unwrap();
    assert_rounds_to(frs.max_singular_value, "1.3695919", "FRS sigma_max on the grid");
    assert_rounds_to(frs.at_frequency, "7.447", "FRS grid frequency");
    let (w, refined) = frs.refined_maximum.unwrap();
    assert_rounds_to(w, "7.44", "FRS refined frequency");
    // CONTROL.md's 1.369592601 is the maximum on the finer grid logspace(-3, 5, 40001); the
    // maximum between grid points is 2.2e-9 higher, 1.3695926032 at 7.43639 rad/s. Evaluated
    // independently there (wave solve, and the textbook 2 x 2 formula
    // sigma^2 = (F + sqrt(F^2 - 4 abs(det)^2))/2), sigma_max exceeds 1.369592601.
    let finer = passivity(
        &chapter2_two_port(ConventionalScheme::ForceReflectingServo),
        &FrequencyGrid::logspace(-3.0, 5.0, 40001),
        PASSIVITY_TOLERANCE,
    )
    .unwrap();
    assert_rounds_to(
        finer.max_singular_value,
        "1.369592601",
        "FRS sigma_max on logspace(-3, 5, 40001)",
    );
    assert_rounds_to(refined, "1.3695926032", "FRS sigma_max refined");
    let law = GeneralLaw::chapter2(ConventionalScheme::ForceReflectingServo);
    let m = direct_scattering(&law, &Arms::THESIS, Complex::on_axis(w));
    let f: f64 = m.iter().flatten().map(|z| z.norm_sqr()).sum();
    let det = (m[0][0] * m[1][1] - m[0][1] * m[1][0]).abs();
    let textbook = ((f + (f * f - 4.0 * det * det).sqrt()) / 2.0).sqrt();
    assert!(
        (textbook - refined).abs() < 1e-11 && textbook > 1.369592601 + 2e-9,
        "{textbook}"
    );
    assert!(!frs.passive);
    // The poles of S are in the left half-plane for all three: FR and FRS fail on sigma alone.
    for r in [&sps, &fr, &frs] {
        assert!(r.max_pole_real_part.unwrap() < 0.0);
    }
}

#[test]
fn ideal_response_iii_is_lossless_at_every_frequency() {
    let mut rng = Rng::new(3);
    let mut cases = vec![(Arms::THESIS, IntervenientParams::CHAPTER_3_CASE_1)];
    for _ in 0..5 {
        let mut p = random_admissible(&mut rng);
        (p.lambda, p.m_hat, p.b_hat, p.c_hat) = (0.0, 0.0, 0.0, 0.0);
        cases.push((random_arms(&mut rng), p));
    }
    let grid = FrequencyGrid::thesis();
    for (arms, p) in cases {
        let law = GeneralLaw::ideal_response_iii(&arms, p.k1, p.k2, p.k_mf, p.k_sf);
        let tp = TwoPort::new(&law, &arms);
        for &w in grid.points().iter().step_by(10) {
            let [smax, smin] = singular_values(&tp.scattering_matrix(Complex::on_axis(w)));
            assert!(
                (smax - 1.0).abs() < 1e-9 && (smin - 1.0).abs() < 1e-9,
                "{p:?} w={w}: {smax} {smin}"
            );
        }
        let r = passivity(&tp, &grid, PASSIVITY_TOLERANCE).unwrap();
        assert!(r.passive && (r.max_singular_value - 1.0).abs() < 1e-9);
    }
}

#[test]
fn intervenient_case_3_is_passive_with_sigma_one_only_in_the_limits() {
    let tp = TwoPort::new(
        &GeneralLaw::intervenient(&Arms::THESIS, &IntervenientParams::CHAPTER_3_CASE_3),
        &Arms::THESIS,
    );
    let r = passivity(&tp, &FrequencyGrid::thesis(), PASSIVITY_TOLERANCE).unwrap();
    assert!(r.passive, "{r:?}");
    assert!(r.max_singular_value <= 1.0 + PASSIVITY_TOLERANCE);
    assert!(r.max_singular_value > 1.0 - 1e-6, "tends to 1 at an end of the grid");
    assert!(r.at_frequency == 1e-3 || r.at_frequency == 1e5);
    // Strictly below 1 inside the band, e.g. at w = sqrt(k2) = 10, where A = k1 = 20 and
    // B = 1 + 20 j: sigma_2 = 19.95/20.05, sigma_1 = abs(-1 + 20 j)/abs(3 + 20 j) (by hand).
    for w in [0.1, 1.0, 10.0, 100.0, 1e4] {
        let smax = singular_values(&tp.scattering_matrix(Complex::on_axis(w)))[0];
        assert!(smax < 1.0, "w={w}: {smax}");
    }
    let [smax, smin] = singular_values(&tp.scattering_matrix(Complex::on_axis(10.0)));
    assert!((smax - 19.95 / 20.05).abs() < 1e-12 && (smin - 401f64.sqrt() / 409f64.sqrt()).abs() < 1e-12);
}

#[test]
fn negative_intervenient_viscosity_or_lambda_is_not_passive() {
    let grid = FrequencyGrid::thesis();
    // b^ = -0.5: sigma_1 = abs(B - 2)/abs(B + 2) -> 2.5/1.5 = 1.667 as w -> 0 (c^ = 0).
    let p = IntervenientParams {
        b_hat: -0.5,
        ..IntervenientParams::CHAPTER_3_CASE_3
    };
    let r = passivity(
        &TwoPort::new(&GeneralLaw::intervenient(&Arms::THESIS, &p), &Arms::THESIS),
        &grid,
        PASSIVITY_TOLERANCE,
    )
    .unwrap();
    assert_rounds_to(r.max_singular_value, "1.667", "b^ = -0.5");
    assert!(!r.passive && !intervenient_passivity(&p).passive);
    // lambda = -0.1: sigma_2 = abs(A + 0.05)/abs(A - 0.05) -> 20.05/19.95 = 1.005 at w = sqrt(k2).
    let p = IntervenientParams {
        lambda: -0.1,
        ..IntervenientParams::CHAPTER_3_CASE_3
    };
    let r = passivity(
        &TwoPort::new(&GeneralLaw::intervenient(&Arms::THESIS, &p), &Arms::THESIS),
        &grid,
        PASSIVITY_TOLERANCE,
    )
    .unwrap();
    assert_rounds_to(r.max_singular_value, "1.005", "lambda = -0.1");
    assert_rounds_to(r.at_frequency, "10", "lambda = -0.1 at sqrt(k2)");
    assert!(!r.passive && !intervenient_passivity(&p).passive);
}

// ------------------------------------------------------------------------------------------
// CONTROL.md 4.7: the closed form (3.30)-(3.32) and its parameter conditions

#[test]
fn closed_form_3_30_to_3_32_equals_the_numeric_svd_of_2_59() {
    let mut rng = Rng::new(11);
    let grid = FrequencyGrid::logspace(-2.0, 3.0, 61);
    for _ in 0..20 {
        let arms = random_arms(&mut rng);
        let p = random_admissible(&mut rng);
        let tp = TwoPort::new(&GeneralLaw::intervenient(&arms, &p), &arms);
        for &w in grid.points() {
            let s = Complex::on_axis(w);
            let numeric = tp.scattering_matrix(s);
            let closed = intervenient_scattering_matrix(&p, s);
            for i in 0..2 {
                for j in 0..2 {
                    assert!((numeric[i][j] - closed[i][j]).abs() < 1e-12, "{p:?} w={w} S[{i}][{j}]");
                }
            }
            let svd = singular_values(&numeric);
            let [s1, s2] = intervenient_singular_values(&p, s);
            let (hi, lo) = (s1.max(s2), s1.min(s2));
            assert!(
                (svd[0] - hi).abs() < 1e-12 && (svd[1] - lo).abs() < 1e-12,
                "{p:?} w={w}: {svd:?} {s1} {s2}"
            );
            assert!(hi <= 1.0 + 1e-12);
        }
        let r = passivity(&tp, &FrequencyGrid::thesis(), PASSIVITY_TOLERANCE).unwrap();
        assert!(r.passive, "{p:?}: {r:?}");
    }
}

#[test]
fn closed_form_is_independent_of_arms_and_force_gains() {
    let mut rng = Rng::new(5);
    let p = random_admissible(&mut rng);
    let s = Complex::on_axis(3.3);
    let reference = TwoPort::new(&GeneralLaw::intervenient(&Arms::THESIS, &p), &Arms::THESIS).scattering_matrix(s);
    for _ in 0..5 {
        let arms = random_arms(&mut rng);
        let q = IntervenientParams {
            k_mf: rng.uniform(0.0, 5.0),
            k_sf: rng.uniform(0.0, 5.0),
            ..p
        };
        let m = TwoPort::new(&GeneralLaw::intervenient(&arms, &q), &arms).scattering_matrix(s);
        for i in 0..2 {
            for j in 0..2 {
                assert!((m[i][j] - reference[i][j]).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn passivity_conditions_of_4_7_hold_on_both_sides_on_a_parameter_grid() {
    let grid = FrequencyGrid::thesis();
    let arms = Arms {
        master: Arm { m: 2.0, b: 0.2 },
        slave: Arm { m: 3.0, b: 0.5 },
    };
    let mut tally = [[0usize; 2]; 4]; // [condition failing][numeric verdict]
    let mut passive_cases = 0;
    for b_hat in [-0.5, -0.05, 0.0, 0.3, 2.0] {
        for lambda in [-0.1, 0.0, 0.1, 1.0] {
            for (k1, k2) in [(20.0, 100.0), (3.0, 50.0), (0.0, 100.0), (-1.0, 100.0), (5.0, -10.0)] {
                for (m_hat, c_hat) in [(2.0, 0.0), (0.5, 30.0), (0.0, 5.0), (-0.5, 0.0), (1.0, -20.0)] {
                    let p = IntervenientParams {
                        k1,
                        k2,
                        lambda,
                        m_hat,
                        b_hat,
                        c_hat,
                        k_mf: 0.4,
                        k_sf: 1.1,
                    };
                    let predicted = intervenient_passivity(&p);
                    let tp = TwoPort::new(&GeneralLaw::intervenient(&arms, &p), &arms);
                    let r = passivity(&tp, &grid, PASSIVITY_TOLERANCE).unwrap();
                    assert_eq!(r.passive, predicted.passive, "{p:?}: {predicted:?} vs {r:?}");
                    // Each part separately: the sigma conditions against the grid maximum, the
                    // analyticity condition against the poles of (2.59). (The sigma part not where
                    // k1 + lambda/2 = 0: the denominator of (2.59) then vanishes at w = sqrt(k2),
                    // a grid point, and S(j 10) is 0/0 there even when lambda = 0 cancels the
                    // factor; the pole check alone decides those cases.)
                    let sigma_ok = r.max_singular_value <= 1.0 + PASSIVITY_TOLERANCE;
                    if p.k1 + p.lambda / 2.0 != 0.0 {
                        let predicted_sigma = predicted.impedance_bounded && predicted.position_loop_bounded;
                        assert_eq!(sigma_ok, predicted_sigma, "{p:?}: {r:?}");
                    }
                    assert_eq!(r.stable_poles, predicted.analytic, "{p:?}: {r:?}");
                    let failing = [
                        !predicted.impedance_bounded,
                        !predicted.position_loop_bounded,
                        !predicted.analytic,
                    ];
                    if failing.iter().filter(|&&f| f).count() == 1 {
                        let k = failing.iter().position(|&f| f).unwrap();
                        tally[k][r.passive as usize] += 1;
                    } else if predicted.passive {
                        passive_cases += 1;
                        tally[3][r.passive as usize] += 1;
                    }
                }
            }
        }
    }
    // Each condition was seen failing alone (and then the numeric verdict is "not passive"),
    // and the all-satisfied side occurs too.
    for k in 0..3 {
        assert!(tally[k][0] > 0 && tally[k][1] == 0, "condition {k}: {tally:?}");
    }
    assert!(passive_cases > 10 && tally[3][0] == 0, "{tally:?}");
}

// ------------------------------------------------------------------------------------------
// Conditions (A)-(D) and the ideal responses (CONTROL.md 2.3, 2.4, 4.2)

#[test]
fn conditions_hold_for_ideal_iii_and_fail_for_the_conventional_schemes() {
    let mut rng = Rng::new(1);
    for i in 0..8 {
        let arms = if i == 0 { Arms::THESIS } else { random_arms(&mut rng) };
        let (k1, k2) = (rng.uniform(1.0, 40.0), rng.uniform(1.0, 400.0));
        let (k_mf, k_sf) = if i == 0 {
            (0.0, 0.0)
        } else {
            (rng.uniform(0.0, 3.0), rng.uniform(0.0, 3.0))
        };
        let tp = TwoPort::new(&GeneralLaw::ideal_response_iii(&arms, k1, k2, k_mf, k_sf), &arms);
        let c = tp.conditions(DEFAULT_TOLERANCE);
        assert!(c.a && c.b && c.c && c.d, "{c:?}");
        assert_eq!(c.ideal_response(), Some(IdealResponse::III));
        // Z_IN = Z_L (2.32) for any object: D_Y + N11 Z_L = Z_L (N22 + D_Z Z_L).
        let zl = Laurent::mass_damper_spring(rng.uniform(0.0, 10.0), rng.uniform(0.0, 10.0), rng.uniform(0.0, 100.0));
        let zin = tp.input_impedance(&zl);
        assert!(zin.num.approx_eq(&(&zl * &zin.den), 1e-12));
    }
    for (scheme, name) in SCHEMES {
        for (law, arms) in [
            (GeneralLaw::chapter2(scheme), Arms::THESIS),
            (GeneralLaw::chapter6(scheme), Arms::equal(5.48, 0.0)),
        ] {
            let c = TwoPort::new(&law, &arms).conditions(DEFAULT_TOLERANCE);
            assert!(!c.a && !c.b && !c.c && !c.d, "{name}: {c:?}");
            assert_eq!(c.ideal_response(), None);
        }
    }
}

#[test]
fn ideal_iii_n21_equals_its_closed_form() {
    // N21 = (s^2 + k1 s + k2)(m_m + m_s + k_mf m_s + k_sf m_m)/(4 s)   (CONTROL.md 2.3)
    let mut rng = Rng::new(2);
    for _ in 0..10 {
        let arms = random_arms(&mut rng);
        let (k1, k2, k_mf, k_sf) = (
            rng.uniform(1.0, 40.0),
            rng.uniform(1.0, 400.0),
            rng.uniform(0.0, 3.0),
            rng.uniform(0.0, 3.0),
        );
        let tp = TwoPort::new(&GeneralLaw::ideal_response_iii(&arms, k1, k2, k_mf, k_sf), &arms);
        let (mm, ms) = (arms.master.m, arms.slave.m);
        let closed = Laurent::new(-1, &[k2, k1, 1.0]) * ((mm + ms + k_mf * ms + k_sf * mm) / 4.0);
        assert!(tp.n21.approx_eq(&closed, 1e-12), "{:?} vs {closed:?}", tp.n21);
        assert!(!tp.n21.is_negligible(DEFAULT_TOLERANCE));
    }
}

#[test]
fn intervenient_special_cases_of_2_4() {
    let mut rng = Rng::new(4);
    for _ in 0..10 {
        let arms = random_arms(&mut rng);
        let base = random_admissible(&mut rng);
        let (mm, ms) = (arms.master.m, arms.slave.m);
        let big_m = mm + ms + base.k_mf * ms + base.k_sf * mm;
        let b = Laurent::mass_damper_spring(base.m_hat, base.b_hat, base.c_hat);
        let err = Laurent::new(-1, &[base.k2, base.k1, 1.0]); // s + k1 + k2/s
        let zl = Laurent::mass_damper_spring(rng.uniform(0.0, 10.0), rng.uniform(0.0, 10.0), rng.uniform(0.0, 100.0));

        // lambda = 0: ideal response I; (D) holds too; D_Y = B (s + k1 + k2/s) M/4; Z_IN = Z_L + B.
        let p = IntervenientParams { lambda: 0.0, ..base };
        let tp = TwoPort::new(&GeneralLaw::intervenient(&arms, &p), &arms);
        let c = tp.conditions(DEFAULT_TOLERANCE);
        assert!(c.a && c.b && !c.c && c.d, "lambda = 0: {c:?}");
        assert_eq!(c.ideal_response(), Some(IdealResponse::I));
        assert!(tp.d_y.approx_eq(&(&b * &err * (big_m / 4.0)), 1e-12));
        let zin = tp.input_impedance(&zl);
        assert!(zin.num.approx_eq(&(&(&zl + &b) * &zin.den), 1e-12));
        let object = Object::Impedance(Impedance::new(zl.coefficient(1), zl.coefficient(0), zl.coefficient(-1)));
        let ix = performance_indices(&tp, &object, &OPERATOR, &IndexSettings::default()).unwrap();
        assert!(ix.j_p < 1e-12 && ix.j_f > 1e-3, "ideal I: {ix:?}");

        // m^ = b^ = c^ = 0, lambda != 0: ideal response II; D_Z = lambda M/4.
        let p = IntervenientParams {
            m_hat: 0.0,
            b_hat: 0.0,
            c_hat: 0.0,
            lambda: base.lambda + 0.1,
            ..base
        };
        let tp = TwoPort::new(&GeneralLaw::intervenient(&arms, &p), &arms);
        let c = tp.conditions(DEFAULT_TOLERANCE);
        // (B) holds as well (CONTROL.md lists only (C), (D)): in free space f_s = 0 and f_m = f_s,
        // so f_ms = 0 and (3.21) gives e = 0, i.e. (2.47) N22 - N21 vanishes. Without (A) it is
        // still ideal response II, and J_p vanishes in free space only.
        assert!(!c.a && c.b && c.c && c.d, "ideal II: {c:?}");
        assert_eq!(c.ideal_response(), Some(IdealResponse::II));
        assert!(tp.d_z.approx_eq(&Laurent::constant(p.lambda * big_m / 4.0), 1e-12));
        for object in [object, Object::FreeSpace, Object::Immovable] {
            let ix = performance_indices(&tp, &object, &OPERATOR, &IndexSettings::default()).unwrap();
            assert!(ix.j_f < 1e-12, "ideal II {object:?}: {ix:?}");
            assert_eq!(
                ix.j_p < 1e-12,
                object == Object::FreeSpace,
                "ideal II {object:?}: {ix:?}"
            );
        }

        // All zero: exactly (3.17)-(3.18).
        let p = IntervenientParams {
            lambda: 0.0,
            m_hat: 0.0,
            b_hat: 0.0,
            c_hat: 0.0,
            ..base
        };
        let iii = GeneralLaw::ideal_response_iii(&arms, p.k1, p.k2, p.k_mf, p.k_sf);
        assert!(laws_equal(&GeneralLaw::intervenient(&arms, &p), &iii, 1e-14));
    }
    // No acceleration signal when m^ = 2 m_m/(1 + k_mf) = 2 m_s/(1 + k_sf); no force signal when
    // m_m = m_s = m, lambda = 2/m, k_mf = k_sf = 0 (L1037-1041).
    let arms = Arms {
        master: Arm { m: 2.0, b: 0.2 },
        slave: Arm { m: 3.0, b: 0.2 },
    };
    let p = IntervenientParams {
        m_hat: 2.0 * 2.0 / 1.5,
        k_mf: 0.5,
        k_sf: 1.25,
        ..IntervenientParams::CHAPTER_3_CASE_3
    };
    let law = GeneralLaw::intervenient(&arms, &p);
    for k in [law.kdd_mpm, law.kdd_mps, law.kdd_spm, law.kdd_sps] {
        assert!(k.abs() < 1e-14, "{law:?}");
    }
    let p = IntervenientParams {
        lambda: 2.0 / 2.0,
        k_mf: 0.0,
        k_sf: 0.0,
        ..IntervenientParams::CHAPTER_3_CASE_3
    };
    let law = GeneralLaw::intervenient(&Arms::THESIS, &p);
    for k in [law.k_mfm, law.k_mfs, law.k_sfm, law.k_sfs] {
        assert!(k.abs() < 1e-14, "{law:?}");
    }
}

#[test]
fn determinant_identity_n11_n22_minus_n12_n21_equals_d_y_d_z() {
    let mut rng = Rng::new(9);
    let mut laws = assorted_laws();
    for _ in 0..20 {
        let arms = random_arms(&mut rng);
        laws.push((random_gains(&mut rng), arms, "random".into()));
    }
    for (law, arms, name) in laws {
        let tp = TwoPort::new(&law, &arms);
        let lhs = &(&tp.n11 * &tp.n22) - &(&tp.n12 * &tp.n21);
        let rhs = &tp.d_y * &tp.d_z;
        assert!(lhs.approx_eq(&rhs, 1e-12), "{name}: {lhs:?} vs {rhs:?}");
        // And the identity is not vacuous: each side is a nonzero polynomial for general gains.
        if name == "random" {
            assert!(!rhs.is_negligible(DEFAULT_TOLERANCE));
        }
    }
}

#[test]
fn without_acceleration_gains_condition_c_cannot_hold() {
    // Proposition of 2.3.4: with K'' = 0, s^2 D_Y has leading coefficient m_m m_s.
    let mut rng = Rng::new(13);
    for _ in 0..20 {
        let arms = random_arms(&mut rng);
        let law = GeneralLaw {
            kdd_mpm: 0.0,
            kdd_mps: 0.0,
            kdd_spm: 0.0,
            kdd_sps: 0.0,
            ..random_gains(&mut rng)
        };
        let tp = TwoPort::new(&law, &arms);
        assert!(close(tp.d_y.coefficient(2), arms.master.m * arms.slave.m, 1e-14));
        assert!(!tp.conditions(DEFAULT_TOLERANCE).c);
    }
}

// ------------------------------------------------------------------------------------------
// Gains (CONTROL.md 2.1, 2.2, 2.4, 2.5)

#[test]
fn intervenient_network_coefficients_equal_the_closed_forms_of_2_4() {
    let mut rng = Rng::new(17);
    for _ in 0..20 {
        let arms = random_arms(&mut rng);
        let mut p = random_admissible(&mut rng);
        p.lambda = rng.uniform(-1.0, 2.0);
        let n = GeneralLaw::intervenient(&arms, &p).network();
        let (mm, bm, ms, bs) = (arms.master.m, arms.master.b, arms.slave.m, arms.slave.b);
        let (k1, k2, lam, kmf, ksf) = (p.k1, p.k2, p.lambda, p.k_mf, p.k_sf);
        let b = Laurent::mass_damper_spring(p.m_hat, p.b_hat, p.c_hat);
        let minus = Laurent::new(-1, &[-k2, -k1, 1.0]); // s - k1 - k2/s
        let plus = Laurent::new(-1, &[k2, k1, 1.0]); // s + k1 + k2/s
        let c = Laurent::constant;
        let expect = [
            ("P_m", &n.p_m, &minus * (mm / 2.0) + c(bm) - &b * ((1.0 + kmf) / 4.0)),
            ("Q_m", &n.q_m, c((kmf - 1.0) / 2.0 + lam * mm / 4.0)),
            ("R_m", &n.r_m, &plus * (-mm / 2.0) + &b * ((1.0 + kmf) / 4.0)),
            ("S_m", &n.s_m, c((kmf + 1.0) / 2.0 - lam * mm / 4.0)),
            ("P_s", &n.p_s, &plus * (ms / 2.0) - &b * ((1.0 + ksf) / 4.0)),
            ("Q_s", &n.q_s, c((ksf + 1.0) / 2.0 - lam * ms / 4.0)),
            ("R_s", &n.r_s, &minus * (-ms / 2.0) - c(bs) + &b * ((1.0 + ksf) / 4.0)),
            ("S_s", &n.s_s, c((ksf - 1.0) / 2.0 + lam * ms / 4.0)),
        ];
        for (name, got, want) in expect {
            assert!(got.approx_eq(&want, 1e-12), "{name}: {got:?} vs {want:?}");
        }
    }
}

#[test]
fn ideal_iii_network_coefficients_equal_those_printed_after_3_18() {
    let mut rng = Rng::new(19);
    let arms = random_arms(&mut rng);
    let (k1, k2, kmf, ksf) = (12.0, 70.0, 0.7, 1.9);
    let n = GeneralLaw::ideal_response_iii(&arms, k1, k2, kmf, ksf).network();
    let (mm, bm, ms, bs) = (arms.master.m, arms.master.b, arms.slave.m, arms.slave.b);
    let minus = Laurent::new(-1, &[-k2, -k1, 1.0]);
    let plus = Laurent::new(-1, &[k2, k1, 1.0]);
    let c = Laurent::constant;
    assert!(n.p_m.approx_eq(&(&minus * (mm / 2.0) + c(bm)), 1e-12));
    assert!(n.q_m.approx_eq(&c((kmf - 1.0) / 2.0), 1e-12));
    assert!(n.r_m.approx_eq(&(&plus * (-mm / 2.0)), 1e-12));
    assert!(n.s_m.approx_eq(&c((kmf + 1.0) / 2.0), 1e-12));
    assert!(n.p_s.approx_eq(&(&plus * (ms / 2.0)), 1e-12));
    assert!(n.q_s.approx_eq(&c((ksf + 1.0) / 2.0), 1e-12));
    assert!(n.r_s.approx_eq(&(&minus * (-ms / 2.0) - c(bs)), 1e-12));
    assert!(n.s_s.approx_eq(&c((ksf - 1.0) / 2.0), 1e-12));
}

#[test]
fn kappa_law_is_the_intervenient_law_under_the_mapping_of_2_5() {
    for (kappa, m_hat) in [(0.0, "10.96"), (0.5, "5.48"), (0.8, "2.192"), (1.0, "0")] {
        let law = KappaLaw::chapter6(kappa);
        let (arms, p) = law.as_intervenient();
        assert_rounds_to(p.m_hat, m_hat, "intervenient mass");
        assert!(
            laws_equal(&law.gains(), &GeneralLaw::intervenient(&arms, &p), 1e-13),
            "kappa {kappa}"
        );
        let c = TwoPort::new(&law.gains(), &arms).conditions(DEFAULT_TOLERANCE);
        let expected = if kappa == 1.0 {
            IdealResponse::III
        } else {
            IdealResponse::I
        };
        assert_eq!(c.ideal_response(), Some(expected), "kappa {kappa}");
        // Negative control: the printed law read with chapter 2-3 force signs (no f6 = -f flip)
        // is a different law.
        let unflipped = GeneralLaw::read_off(|m, s| {
            let flipped_m = ArmSignals { f: -m.f, ..*m };
            let flipped_s = ArmSignals { f: -s.f, ..*s };
            law.torques(&flipped_m, &flipped_s)
        });
        assert!(!laws_equal(&unflipped, &GeneralLaw::intervenient(&arms, &p), 1e-6));
    }
}

#[test]
fn conventional_gains_are_the_printed_formulas() {
    let mut rng = Rng::new(23);
    for _ in 0..10 {
        let (m, s) = (random_signals(&mut rng), random_signals(&mut rng));
        let check = |law: GeneralLaw, tau_m: f64, tau_s: f64, what: &str| {
            let (tm, ts) = law.torques(&m, &s);
            assert!(
                close(tm, tau_m, 1e-12) && close(ts, tau_s, 1e-12),
                "{what}: {tm} {ts} vs {tau_m} {tau_s}"
            );
        };
        use ConventionalScheme::*;
        // Chapter 2 (L788-802).
        let slave2 = 500.0 * (m.x - s.x) - 50.0 * s.v;
        check(
            GeneralLaw::chapter2(SymmetricPositionServo),
            500.0 * (s.x - m.x) - 50.0 * m.v,
            slave2,
            "SPS ch2",
        );
        check(GeneralLaw::chapter2(ForceReflection), -s.f, slave2, "FR ch2");
        check(
            GeneralLaw::chapter2(ForceReflectingServo),
            -s.f + 2.5 * (m.f - s.f),
            slave2,
            "FRS ch2",
        );
        // Chapter 6 (L2080-2112) as printed, with f6 = -f.
        let (kv, kp, kf) = (163.5, 1406.1, 0.3);
        let (f6m, f6s) = (-m.f, -s.f);
        let slave6 = kv * (m.v - s.v) + kp * (m.x - s.x);
        check(
            GeneralLaw::chapter6(SymmetricPositionServo),
            kv * (s.v - m.v) + kp * (s.x - m.x),
            slave6,
            "SPS ch6",
        );
        check(GeneralLaw::chapter6(ForceReflection), f6s, slave6, "FR ch6");
        check(
            GeneralLaw::chapter6(ForceReflectingServo),
            f6s + kf * (f6s - f6m),
            slave6,
            "FRS ch6",
        );
    }
    // The gains of CONTROL.md 2.2 (note the minus sign in front of the slave-signal gains).
    let sps = GeneralLaw::chapter2(ConventionalScheme::SymmetricPositionServo);
    assert_eq!(
        (sps.k_mpm, sps.k_mps, sps.kd_mpm, sps.k_spm, sps.k_sps, sps.kd_sps),
        (-500.0, -500.0, -50.0, 500.0, 500.0, 50.0)
    );
    assert_eq!(
        (sps.kd_mps, sps.kd_spm),
        (0.0, 0.0),
        "chapter 2 damps each arm's own velocity"
    );
    let sps6 = GeneralLaw::chapter6(ConventionalScheme::SymmetricPositionServo);
    assert_eq!(
        (sps6.kd_mpm, sps6.kd_mps, sps6.kd_spm, sps6.kd_sps),
        (-163.5, -163.5, 163.5, 163.5)
    );
    let frs6 = GeneralLaw::chapter6(ConventionalScheme::ForceReflectingServo);
    assert!(close(frs6.k_mfm, 0.3, 1e-15) && close(frs6.k_mfs, 1.3, 1e-15));
}

#[test]
fn force_reflection_at_rest_gives_equal_forces() {
    // CONTROL.md pitfall 1: the master must feel +f_s, so at rest (tau_m + f_m = 0) f_m = f_s.
    let law = GeneralLaw::chapter2(ConventionalScheme::ForceReflection);
    let f_s = 3.7;
    let (tau_m, _) = law.torques(
        &ArmSignals::default(),
        &ArmSignals {
            f: f_s,
            ..ArmSignals::default()
        },
    );
    assert_eq!(-tau_m, f_s);
}

#[test]
fn intervenient_law_read_off_reproduces_the_formula_on_random_signals() {
    // read_off is exact for a linear law: the 16 gains give back (3.22)-(3.23) on any signals.
    let mut rng = Rng::new(29);
    let arms = random_arms(&mut rng);
    let p = random_admissible(&mut rng);
    let law = GeneralLaw::intervenient(&arms, &p);
    for _ in 0..10 {
        let (m, s) = (random_signals(&mut rng), random_signals(&mut rng));
        let (a, b) = law.torques(&m, &s);
        let (c, d) = symdyn::analysis::law::intervenient_torques(&arms, &p, &m, &s);
        assert!(close(a, c, 1e-12) && close(b, d, 1e-12));
    }
}

// ------------------------------------------------------------------------------------------
// The numerics underneath

#[test]
fn root_finder_recovers_known_roots() {
    // (s + 1)(s + 2)(s^2 + 2 s + 5)(s - 3): roots -1, -2, -1 +- 2j, 3.
    let expand = |roots: &[Complex]| {
        let mut c = vec![Complex::ONE];
        for r in roots {
            let mut next = vec![Complex::ZERO; c.len() + 1];
            for (k, ck) in c.iter().enumerate() {
                next[k + 1] += *ck;
                next[k] -= *ck * *r;
            }
            c = next;
        }
        c.iter().map(|z| z.re).collect::<Vec<f64>>()
    };
    let sets: Vec<Vec<Complex>> = vec![
        vec![
            Complex::real(-1.0),
            Complex::real(-2.0),
            Complex::new(-1.0, 2.0),
            Complex::new(-1.0, -2.0),
            Complex::real(3.0),
        ],
        // Spread over seven orders of magnitude.
        vec![
            Complex::real(-1e-3),
            Complex::new(-1.0, 1.0),
            Complex::new(-1.0, -1.0),
            Complex::real(-1e4),
        ],
        vec![Complex::new(0.5, 40.0), Complex::new(0.5, -40.0), Complex::real(-7.0)],
    ];
    for roots in sets {
        let c = expand(&roots);
        let found = polynomial::polynomial_roots(&c);
        assert_eq!(found.len(), roots.len());
        for r in &roots {
            let nearest = found.iter().map(|z| (*z - *r).abs()).fold(f64::INFINITY, f64::min);
            assert!(nearest <= 1e-10 * (1.0 + r.abs()), "{r:?} in {found:?}");
        }
    }
    // Zero roots, a double root, and degenerate inputs.
    let found = polynomial::polynomial_roots(&[0.0, 0.0, 100.0, 20.0, 1.0]); // s^2 (s + 10)^2
    assert_eq!(found.iter().filter(|z| **z == Complex::ZERO).count(), 2);
    assert!(
        found
            .iter()
            .filter(|z| **z != Complex::ZERO)
            .all(|z| (*z + 10.0).abs() < 1e-6)
    );
    assert!(polynomial::polynomial_roots(&[3.0]).is_empty());
    assert!(polynomial::polynomial_roots(&[]).is_empty());
    assert_eq!(
        polynomial::polynomial_roots(&[2.0, 4.0, 0.0]),
        vec![Complex::real(-0.5)]
    );
}

#[test]
fn quadrature_is_exact_for_polynomials_and_accurate_for_smooth_functions() {
    // (1e-13: the per-panel round-off floor of the error estimate is 50 eps = 1.1e-14.)
    let q = Quadrature {
        rel_tol: 1e-13,
        abs_tol: 0.0,
        max_intervals: 200,
    };
    for k in 0..=22 {
        let v = indices::integrate(|x| x.powi(k), 0.0, 2.0, &q).unwrap().value;
        let exact = 2f64.powi(k + 1) / (k + 1) as f64;
        assert!((v - exact).abs() <= 1e-14 * exact, "x^{k}: {v} vs {exact}");
    }
    // A single 15-point panel integrates degree 22 exactly (Kronrod's degree 3 n + 1 for n = 7).
    let one = Quadrature {
        rel_tol: 1e-300,
        abs_tol: 0.0,
        max_intervals: 1,
    };
    match indices::integrate(|x| x.powi(22), -1.0, 1.0, &one) {
        Err(AnalysisError::QuadratureNotConverged { value, .. })
        | Ok(symdyn::analysis::indices::Integral { value, .. }) => {
            assert!((value - 2.0 / 23.0).abs() < 1e-15)
        }
        Err(e) => panic!("{e}"),
    }
    let v = indices::integrate(f64::sin, 0.0, std::f64::consts::PI, &Quadrature::default())
        .unwrap()
        .value;
    assert!((v - 2.0).abs() < 1e-12);
    let v = indices::integrate(
        |x| 1.0 / (1.0 + 1e4 * (x - 0.3).powi(2)),
        0.0,
        1.0,
        &Quadrature::default(),
    )
    .unwrap()
    .value;
    let exact = ((100.0f64 * 0.7).atan() + (100.0f64 * 0.3).atan()) / 100.0;
    assert!((v - exact).abs() < 1e-10 * exact, "{v} vs {exact}");
}

#[test]
fn laurent_arithmetic_and_round_off_scales() {
    let a = Laurent::mass_damper_spring(2.0, 3.0, 5.0); // 2 s + 3 + 5/s
    let b = Laurent::new(0, &[1.0, -1.0]); // 1 - s
    let p = &a * &b; // -2 s^2 - s - 2 + 5/s... check: (2s + 3 + 5/s)(1 - s) = 2s - 2s^2 + 3 - 3s + 5/s - 5
    assert_eq!((p.low(), p.high()), (-1, 2));
    assert_eq!(p.coefficients(), &[5.0, -2.0, -1.0, -2.0]);
    assert_eq!(p.scales(), &[5.0, 8.0, 5.0, 2.0]);
    let s = Complex::new(0.3, 1.7);
    assert!(((a.eval(s) * b.eval(s)) - p.eval(s)).abs() < 1e-13);
    // A cancellation to round-off is negligible; a small but real coefficient is not.
    let x = Laurent::constant(0.1) + Laurent::constant(0.2) - Laurent::constant(0.3);
    assert!(x.coefficient(0) != 0.0 && x.is_negligible(DEFAULT_TOLERANCE));
    assert!(!Laurent::constant(1e-30).is_negligible(DEFAULT_TOLERANCE));
    let t = (&p + &Laurent::monomial(1e-18, 3) - Laurent::monomial(0.0, 3)).trimmed(DEFAULT_TOLERANCE);
    assert_eq!(t.high(), 3, "1e-18 s^3 is an input coefficient, not round-off");
}

#[test]
fn analyze_collects_the_keys_and_bad_settings_are_errors() {
    let law = GeneralLaw::chapter2(ConventionalScheme::ForceReflection);
    let object = Object::Impedance(Impedance::CHAPTER_2_CASE_2);
    let a = analyze(&law, &Arms::THESIS, &OPERATOR, &object, &AnalysisSettings::default()).unwrap();
    assert_rounds_to(a.j_p, "0.06942", "J_p");
    assert_rounds_to(a.j_f, "304.0", "J_f");
    assert_rounds_to(a.j_p_relative.unwrap(), "1665", "rel J_p");
    assert_rounds_to(a.max_root_real_part, "-1.89", "root");
    assert_rounds_to(a.max_singular_value, "1.104172725", "sigma");
    assert!(a.stable && !a.passive && a.ideal_response.is_none());

    let bad = IndexSettings {
        w_max: -1.0,
        ..IndexSettings::default()
    };
    let tp = TwoPort::new(&law, &Arms::THESIS);
    assert!(matches!(
        performance_indices(&tp, &object, &OPERATOR, &bad),
        Err(AnalysisError::InvalidSettings(_))
    ));
    let bad = IndexSettings {
        weight: indices::Weight::FirstOrderLag {
            time_constant: f64::NAN,
        },
        ..IndexSettings::default()
    };
    assert!(matches!(
        performance_indices(&tp, &object, &OPERATOR, &bad),
        Err(AnalysisError::InvalidSettings(_))
    ));
    assert!(matches!(
        passivity(&tp, &FrequencyGrid::from_points(vec![]), 1e-9),
        Err(AnalysisError::InvalidSettings(_))
    ));
    // A lossless loop (no damping anywhere): its roots are on the imaginary axis, so it is not
    // (asymptotically) stable, whatever sign round-off gives their real parts.
    let undamped = GeneralLaw::symmetric_position_servo(&ServoGains {
        k_p: 500.0,
        k_v: 0.0,
        damping: Damping::OwnVelocity,
    });
    let lossless_arms = Arms::equal(2.0, 0.0);
    let tp = TwoPort::new(&undamped, &lossless_arms);
    let spring = Impedance::new(1.0, 0.0, 10.0);
    let st = tp.stability(&Object::FreeSpace, &spring, DEFAULT_TOLERANCE);
    assert!(
        !st.stable && st.max_real_part.abs() < 1e-9 && st.roots.iter().all(|r| r.im.abs() > 1.0),
        "{st:?}"
    );
    assert!(!tp.stability(&Object::FreeSpace, &spring, DEFAULT_TOLERANCE).stable);
}
