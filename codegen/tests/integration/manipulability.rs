//! Manipulability of master arms (`symdyn::analysis::manipulability`, thesis chapter 4 and 5.6)
//! against independent values.
//!
//! The expected numbers come from the control specification (CONTROL.md 5.3-5.4, computed there
//! with numpy), from closed forms derived here (the planar 2R `M` and `J` of CONTROL.md 5.4, the
//! exoskeleton's halving, the limits of a massless and an infinitely heavy master), or from
//! other algorithms written out in this file with nalgebra: singular values by nalgebra's SVD,
//! the loaded acceleration map by solving the coupled dynamics (4.7)-(4.8) of both arms with the
//! hand constraint as one linear system, `W~` as `(W_op^-1 + W_s^-1)^-1`, the rank by nalgebra.
//! None is taken from the code under test.

use nalgebra::{DMatrix, DVector};

use super::helpers::{Rng, workspace_root};
use symdyn::Robot;
use symdyn::analysis::manipulability::{
    self, ArmState, Chapter4, Chapter4Row, Elbow, Ellipse, GridIndex, MasterCase, OperatorArm, PlanarArm,
    TABLE_4_1_TORQUE_LIMITS, WorkArea,
};

// ------------------------------------------------------------------------------------------
// Helpers: the Table 4.1 arm in closed form (CONTROL.md 5.4), nalgebra conversions

const L: [f64; 2] = [0.25, 0.30];
const LG: [f64; 2] = [0.125, 0.15];
const MASS: [f64; 2] = [1.5, 1.5];
const INERTIA: [f64; 2] = [0.0078, 0.0113];
const TAU: [f64; 2] = [15.0, 10.0];

fn robots() -> std::path::PathBuf {
    workspace_root().join("robots")
}

fn arm(file: &str) -> PlanarArm {
    PlanarArm::from_yaml_file(robots().join(file)).unwrap_or_else(|e| panic!("{e}"))
}

fn dm(a: &[Vec<f64>]) -> DMatrix<f64> {
    let cols = a.first().map_or(0, Vec::len);
    DMatrix::from_fn(a.len(), cols, |i, j| a[i][j])
}

/// M(q) of CONTROL.md 5.4: `M11 = I1 + I2 + m1 lg1^2 + m2 (l1^2 + lg2^2 + 2 l1 lg2 c2)`,
/// `M12 = I2 + m2 (lg2^2 + l1 lg2 c2)`, `M22 = I2 + m2 lg2^2`.
fn mass_cf(q2: f64) -> DMatrix<f64> {
    let c2 = q2.cos();
    let m11 = INERTIA[0]
        + INERTIA[1]
        + MASS[0] * LG[0] * LG[0]
        + MASS[1] * (L[0] * L[0] + LG[1] * LG[1] + 2.0 * L[0] * LG[1] * c2);
    let m12 = INERTIA[1] + MASS[1] * (LG[1] * LG[1] + L[0] * LG[1] * c2);
    let m22 = INERTIA[1] + MASS[1] * LG[1] * LG[1];
    DMatrix::from_row_slice(2, 2, &[m11, m12, m12, m22])
}

/// J(q) of CONTROL.md 5.4.
fn jacobian_cf(q: [f64; 2]) -> DMatrix<f64> {
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    DMatrix::from_row_slice(
        2,
        2,
        &[-L[0] * s1 - L[1] * s12, -L[1] * s12, L[0] * c1 + L[1] * c12, L[1] * c12],
    )
}

/// The 2R inverse kinematics of the Table 4.1 arm with its base at `base`:
/// `c2 = (d^2 - l1^2 - l2^2) / (2 l1 l2)`, `q2 = e acos(c2)`,
/// `q1 = atan2(d_y, d_x) - atan2(l2 s2, l1 + l2 c2)`.
fn ik_cf(hand: [f64; 2], base: [f64; 2], elbow: f64) -> Option<[f64; 2]> {
    let (x, y) = (hand[0] - base[0], hand[1] - base[1]);
    let c2 = (x * x + y * y - L[0] * L[0] - L[1] * L[1]) / (2.0 * L[0] * L[1]);
    if c2.abs() > 1.0 {
        return None;
    }
    let q2 = elbow * c2.acos();
    Some([y.atan2(x) - (L[1] * q2.sin()).atan2(L[0] + L[1] * q2.cos()), q2])
}

/// A master of the independent reference: (J_m, M_m) at a hand point.
#[derive(Clone, Copy)]
enum RefMaster {
    Articulated { base: [f64; 2], elbow: f64 },
    Cartesian { mx: f64, my: f64 },
}

impl RefMaster {
    fn at(self, hand: [f64; 2]) -> Option<(DMatrix<f64>, DMatrix<f64>)> {
        match self {
            RefMaster::Articulated { base, elbow } => {
                let q = ik_cf(hand, base, elbow)?;
                Some((jacobian_cf(q), mass_cf(q[1])))
            }
            RefMaster::Cartesian { mx, my } => Some((
                DMatrix::identity(2, 2),
                DMatrix::from_row_slice(2, 2, &[mx, 0.0, 0.0, my]),
            )),
        }
    }
}

/// The seven master cases of CONTROL.md 5.4, in the order of its table.
fn reference_cases() -> [(&'static str, RefMaster); 7] {
    let opposite = [0.0, 0.55];
    [
        (
            "ia-1",
            RefMaster::Articulated {
                base: opposite,
                elbow: 1.0,
            },
        ),
        (
            "ia-2",
            RefMaster::Articulated {
                base: opposite,
                elbow: -1.0,
            },
        ),
        (
            "ib-1",
            RefMaster::Articulated {
                base: [0.0, 0.0],
                elbow: -1.0,
            },
        ),
        (
            "ib-2",
            RefMaster::Articulated {
                base: [0.0, 0.0],
                elbow: 1.0,
            },
        ),
        ("ii-1", RefMaster::Cartesian { mx: 0.5, my: 2.5 }),
        ("ii-2", RefMaster::Cartesian { mx: 2.5, my: 0.5 }),
        ("iii", RefMaster::Cartesian { mx: 1.5, my: 1.5 }),
    ]
}

/// Independent indices: `(w_d of G_op, w~_d, rho, rho_s)`.
///
/// `G~` solves the coupled dynamics of both arms and the hand constraint as one system, for each
/// column `tau = tau_max,k e_k`: `M_op qdd_op + J_op^T f = tau` (4.7), `M_m qdd_m = J_m^T f` (the
/// passive master pushed by f), `J_op qdd_op = J_m qdd_m` (one hand); `G~ e_k = J_op qdd_op`.
/// `w_d` are products of nalgebra's singular values; `W~ = (W_op^-1 + W_m^-1)^-1`.
fn reference_indices(
    j_op: &DMatrix<f64>,
    m_op: &DMatrix<f64>,
    tau: &[f64],
    j_m: &DMatrix<f64>,
    m_m: &DMatrix<f64>,
) -> (f64, f64, f64, f64) {
    let (m, n, nm) = (j_op.nrows(), j_op.ncols(), j_m.ncols());
    let size = n + nm + m;
    let mut a = DMatrix::zeros(size, size);
    a.view_mut((0, 0), (n, n)).copy_from(m_op);
    a.view_mut((0, n + nm), (n, m)).copy_from(&j_op.transpose());
    a.view_mut((n, n), (nm, nm)).copy_from(m_m);
    a.view_mut((n, n + nm), (nm, m)).copy_from(&(-j_m.transpose()));
    a.view_mut((n + nm, 0), (m, n)).copy_from(j_op);
    a.view_mut((n + nm, n), (m, nm)).copy_from(&(-j_m));
    let lu = a.lu();
    let mut g_tilde = DMatrix::zeros(m, n);
    for k in 0..n {
        let mut rhs = DVector::zeros(size);
        rhs[k] = tau[k];
        let x = lu.solve(&rhs).expect("the coupled system is regular");
        g_tilde.set_column(k, &(j_op * x.rows(0, n)));
    }
    let t = DMatrix::from_diagonal(&DVector::from_column_slice(tau));
    let m_op_inv = m_op.clone().try_inverse().unwrap();
    let g_op = j_op * &m_op_inv * t;
    let w_op = j_op * &m_op_inv * j_op.transpose();
    let w_m = j_m * m_m.clone().try_inverse().unwrap() * j_m.transpose();
    let product = |g: &DMatrix<f64>| g.clone().svd(false, false).singular_values.iter().product::<f64>();
    let rho = (&g_tilde * g_op.transpose()).trace() / (&g_op * g_op.transpose()).trace();
    let w_tilde = (w_op.clone().try_inverse().unwrap() + w_m.try_inverse().unwrap())
        .try_inverse()
        .unwrap();
    let rho_s = (&w_tilde * w_op.transpose()).trace() / (&w_op * w_op.transpose()).trace();
    (product(&g_op), product(&g_tilde), rho, rho_s)
}

/// The fan of CONTROL.md 5.4 written out: 11 radii 0.20..0.45 m, 19 angles 45..135 deg.
fn fan_points() -> Vec<(usize, usize, [f64; 2])> {
    let mut out = Vec::new();
    for j in 0..19 {
        for i in 0..11 {
            let r = 0.20 + 0.025 * i as f64;
            let a = (45.0 + 5.0 * j as f64).to_radians();
            out.push((i, j, [r * a.cos(), r * a.sin()]));
        }
    }
    out
}

fn close(a: f64, b: f64, rel: f64, what: &str) {
    assert!(
        (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300),
        "{what}: {a} vs {b} (relative {})",
        (a - b).abs() / a.abs().max(b.abs())
    );
}

/// Asserts that `value` lies within `units` units of the last printed digit of `expected`
/// (`units = 0.5`: it rounds to it).
fn assert_printed(value: f64, expected: &str, units: f64, what: &str) {
    let decimals = expected.split_once('.').map_or(0, |(_, d)| d.len() as i32);
    let unit = 10f64.powi(-decimals);
    let reference: f64 = expected.parse().unwrap();
    assert!(
        (value - reference).abs() <= units * unit * (1.0 + 1e-9),
        "{what}: computed {value} is not within {units} units of the last digit of {expected}"
    );
}

fn chapter4() -> Chapter4 {
    Chapter4::load(robots()).unwrap_or_else(|e| panic!("{e}"))
}

// ------------------------------------------------------------------------------------------
// The robot files

#[test]
fn the_chapter_4_robot_files_give_the_closed_form_m_and_j() {
    let mut rng = Rng::new(41);
    let operator = arm("ch4_operator.yaml");
    let opposite = arm("ch4_master_opposite.yaml");
    for _ in 0..20 {
        let q = [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)];
        for a in [&operator, &opposite] {
            let s = a.state(&q);
            assert!((dm(&s.mass) - mass_cf(q[1])).abs().max() < 1e-14, "{}: M", a.name);
            assert!((dm(&s.jacobian) - jacobian_cf(q)).abs().max() < 1e-14, "{}: J", a.name);
        }
        // The opposite-origin base sits at (0, l1 + l2).
        let (h_op, h_m) = (operator.hand(&q), opposite.hand(&q));
        assert!((h_m[0] - h_op[0]).abs() < 1e-15 && (h_m[1] - h_op[1] - 0.55).abs() < 1e-15);
    }
    // Cartesian and homogeneous masters: W_m = J_m M_m^-1 J_m^T = diag(1/m_x, 1/m_y) (4.16)-(4.17).
    for (file, j, mx, my) in [
        ("ch4_master_cartesian_1.yaml", [0.0, 1.0, 1.0, 0.0], 0.5, 2.5),
        ("ch4_master_cartesian_2.yaml", [1.0, 0.0, 0.0, 1.0], 2.5, 0.5),
        ("ch4_master_homogeneous.yaml", [1.0, 0.0, 0.0, 1.0], 1.5, 1.5),
    ] {
        let a = arm(file);
        assert!(!a.is_two_link());
        let q = [rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)];
        let s = a.state(&q);
        assert!(
            (dm(&s.jacobian) - DMatrix::from_row_slice(2, 2, &j)).abs().max() < 1e-15,
            "{file}: J"
        );
        let w = manipulability::inverse_inertia(&s).unwrap();
        let want = DMatrix::from_row_slice(2, 2, &[1.0 / mx, 0.0, 0.0, 1.0 / my]);
        assert!((dm(&w) - want).abs().max() < 1e-14, "{file}: W_m = {w:?}");
    }
}

#[test]
fn postures_reach_the_hand_with_the_chosen_elbow() {
    let mut rng = Rng::new(7);
    let arms = [
        arm("ch4_operator.yaml"),
        arm("ch4_master_opposite.yaml"),
        arm("planar2_ch5_master.yaml"),
        arm("ch4_master_cartesian_1.yaml"),
    ];
    for a in &arms {
        for _ in 0..50 {
            let reach = if a.name.starts_with("planar2") { 2.0 } else { 0.55 };
            let (r, phi) = (rng.uniform(0.1, 0.99) * reach, rng.uniform(-3.1, 3.1));
            // For the 2R arms, about the shoulder (the base of ch4 files; planar2_ch5_master's is the origin).
            let centre = if a.name == "ch4_master_opposite" {
                [0.0, 0.55]
            } else {
                [0.0, 0.0]
            };
            let hand = [centre[0] + r * phi.cos(), centre[1] + r * phi.sin()];
            for elbow in [Elbow::Positive, Elbow::Negative] {
                let q = a.posture(hand, elbow).unwrap();
                let got = a.hand(&q);
                assert!(
                    (got[0] - hand[0]).abs() < 1e-12 && (got[1] - hand[1]).abs() < 1e-12,
                    "{}: {got:?} vs {hand:?}",
                    a.name
                );
                if a.name.starts_with("ch4_operator") || a.name == "ch4_master_opposite" {
                    assert_eq!(q[1] > 0.0, elbow == Elbow::Positive, "{}: q2 = {}", a.name, q[1]);
                }
                if a.name == "planar2_ch5_master" {
                    // theta offsets (90, -90) deg: the relative link angle is q2 - 90 deg.
                    let relative = q[1] - std::f64::consts::FRAC_PI_2;
                    assert_eq!(
                        relative.sin() > 0.0,
                        elbow == Elbow::Positive,
                        "relative angle {relative}"
                    );
                }
            }
        }
    }
    // Out of reach: none.
    assert!(arms[0].posture([0.4, 0.4], Elbow::Positive).is_none());
    assert!(arms[0].posture([0.0, 0.04], Elbow::Positive).is_none()); // inside |l2 - l1| = 0.05
}

#[test]
fn offsets_of_the_joint_angles_do_not_change_the_arm() {
    // planar2_ch5_master.yaml is planar2.yaml with theta = (90, -90) deg at q = 0.
    let (plain, offset) = (arm("planar2.yaml"), arm("planar2_ch5_master.yaml"));
    let mut rng = Rng::new(3);
    for _ in 0..20 {
        let hand = [rng.uniform(-1.3, 1.3), rng.uniform(-1.3, 1.3)];
        for elbow in [Elbow::Positive, Elbow::Negative] {
            let (a, b) = (
                plain.state(&plain.posture(hand, elbow).unwrap()),
                offset.state(&offset.posture(hand, elbow).unwrap()),
            );
            assert!((dm(&a.mass) - dm(&b.mass)).abs().max() < 1e-12);
            assert!((dm(&a.jacobian) - dm(&b.jacobian)).abs().max() < 1e-12);
        }
    }
}

#[test]
fn files_that_are_not_planar_two_dof_arms_are_refused() {
    for file in ["puma560.yaml", "slider1.yaml", "planar3.yaml"] {
        let robot = Robot::from_yaml_file(robots().join(file)).unwrap();
        let err = PlanarArm::from_robot(&robot).unwrap_err();
        assert!(err.to_string().contains("not a planar 2-DOF arm"), "{file}: {err}");
    }
    let err = PlanarArm::from_yaml_file(robots().join("no_such_robot.yaml")).unwrap_err();
    assert!(err.to_string().contains("no_such_robot.yaml"), "{err}");
}

// ------------------------------------------------------------------------------------------
// CONTROL.md 5.4: the grid table and the exoskeleton

/// CONTROL.md 5.4's table: `case, w~_d min, max, max/min, rho min, max, rho_s min, max`.
const CONTROL_TABLE: [(&str, [&str; 7]); 8] = [
    ("operator", ["1932.3", "2012.7", "1.042", "", "", "", ""]),
    ("ia-1", ["126.4", "581.4", "4.60", "0.173", "0.552", "0.149", "0.502"]),
    ("ia-2", ["70.5", "526.0", "7.46", "0.108", "0.563", "0.086", "0.501"]),
    ("ib-1", ["214.6", "325.3", "1.52", "0.238", "0.322", "0.145", "0.244"]),
    (
        "ib-2",
        ["483.1", "503.2", "1.042", "0.5000", "0.5000", "0.5000", "0.5000"],
    ),
    ("ii-1", ["266.7", "530.9", "1.99", "0.241", "0.537", "0.173", "0.497"]),
    ("ii-2", ["266.7", "535.0", "2.01", "0.264", "0.554", "0.174", "0.496"]),
    ("iii", ["285.8", "318.5", "1.11", "0.306", "0.323", "0.248", "0.269"]),
];

/// Entries of CONTROL.md's table that were rounded twice (to 4 or 5 digits, then to the printed
/// ones): the exact values are 530.845 (ii-1 w~_d max, printed 530.9), 0.107487 (ia-2 rho min,
/// printed 0.108), 0.500482 (ia-2 rho_s max, printed 0.501) and 0.305469 (iii rho min, printed
/// 0.306), each confirmed by the independent computation of `grid_matches_an_independent_closed_form`.
/// They lie within one unit of the last printed digit, not half.
const TWICE_ROUNDED: [(&str, usize); 4] = [("ii-1", 1), ("ia-2", 3), ("ia-2", 6), ("iii", 3)];

fn row_values(r: &Chapter4Row) -> [Option<f64>; 7] {
    [
        Some(r.w_d_min),
        Some(r.w_d_max),
        Some(r.w_d_ratio),
        r.rho_min,
        r.rho_max,
        r.rho_s_min,
        r.rho_s_max,
    ]
}

#[test]
fn chapter4_table_reproduces_control_md() {
    let rows = manipulability::chapter4_table(robots()).unwrap();
    assert_eq!(rows.len(), CONTROL_TABLE.len());
    for (row, (case, printed)) in rows.iter().zip(CONTROL_TABLE) {
        assert_eq!(row.case, case);
        for (k, (value, expected)) in row_values(row).into_iter().zip(printed).enumerate() {
            if expected.is_empty() {
                assert_eq!(value, None, "{case} column {k}");
                continue;
            }
            let units = if TWICE_ROUNDED.contains(&(case, k)) { 1.0 } else { 0.5 };
            assert_printed(value.unwrap(), expected, units, &format!("{case} column {k}"));
        }
    }
    // CONTROL.md 5.4's claims: (ia), (ii) have the largest max w~_d; (ib), (iii) the most uniform;
    // (iii) is below 0.5; (ib-1) is worse than (iii).
    let by = |c: &str| rows.iter().find(|r| r.case == c).unwrap();
    let largest = rows[1..].iter().map(|r| r.w_d_max).fold(0.0, f64::max);
    assert!(["ia-1", "ii-2"].iter().any(|c| by(c).w_d_max == largest));
    for uniform in ["ib-2", "iii", "ib-1"] {
        for spread in ["ia-1", "ia-2", "ii-1", "ii-2"] {
            assert!(by(uniform).w_d_ratio < by(spread).w_d_ratio, "{uniform} vs {spread}");
        }
    }
    assert!(by("iii").rho_max.unwrap() < 0.5);
    // "(ib-1) is worse than (iii)" (L1363): not by the extremes, which overlap (ib-1's largest rho
    // 0.322 exceeds iii's smallest 0.305, against CONTROL.md's "at most 0.322, against at least
    // 0.306"), but on the mean over the area.
    assert!(by("ib-1").rho_max.unwrap() > by("iii").rho_min.unwrap());
    assert!(by("ib-1").rho_mean.unwrap() < by("iii").rho_mean.unwrap() - 0.02);
    // Every rho of the example is in (0, 0.57] (CONTROL.md 5.3).
    for r in &rows[1..] {
        assert!(r.rho_min.unwrap() > 0.0 && r.rho_max.unwrap() <= 0.57, "{}", r.case);
    }
}

#[test]
fn grid_matches_an_independent_closed_form() {
    let ch4 = chapter4();
    let grids = ch4.grids(&WorkArea::CHAPTER_4);
    assert_eq!(grids.len(), 7);
    let mut table = Vec::new();
    for (grid, (name, master)) in grids.iter().zip(reference_cases()) {
        assert_eq!(grid.case, name);
        assert_eq!((grid.x.len(), grid.y.len()), (11, 19));
        let (mut wd, mut rho, mut rho_s, mut wd_op) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for (i, j, hand) in fan_points() {
            let h = grid.hands[j][i];
            assert!((h[0] - hand[0]).abs() < 1e-15 && (h[1] - hand[1]).abs() < 1e-15);
            let q = ik_cf(hand, [0.0, 0.0], 1.0).unwrap();
            let (jm, mm) = master.at(hand).unwrap();
            let want = reference_indices(&jacobian_cf(q), &mass_cf(q[1]), &TAU, &jm, &mm);
            let got = grid.points[j][i].as_ref().unwrap();
            let what = |k: &str| format!("{name} at {hand:?}: {k}");
            close(got.w_d_operator, want.0, 1e-11, &what("w_d"));
            close(got.w_d, want.1, 1e-11, &what("w~_d"));
            close(got.rho.unwrap(), want.2, 1e-11, &what("rho"));
            close(got.rho_s.unwrap(), want.3, 1e-11, &what("rho_s"));
            wd_op.push(want.0);
            wd.push(want.1);
            rho.push(want.2);
            rho_s.push(want.3);
        }
        let range = |v: &[f64]| {
            v.iter()
                .fold([f64::INFINITY, f64::NEG_INFINITY], |[a, b], &x| [a.min(x), b.max(x)])
        };
        table.push((name, range(&wd_op), range(&wd), range(&rho), range(&rho_s)));
    }
    // The independent table to 4 significant digits against the library's.
    let rows = ch4.table();
    let four = |x: f64| format!("{x:.4e}");
    let [lo, hi] = table[0].1;
    assert_eq!((four(rows[0].w_d_min), four(rows[0].w_d_max)), (four(lo), four(hi)));
    for (row, (name, _, wd, rho, rho_s)) in rows[1..].iter().zip(&table) {
        assert_eq!(row.case, *name);
        let got = row_values(row).map(|v| four(v.unwrap()));
        let want = [wd[0], wd[1], wd[1] / wd[0], rho[0], rho[1], rho_s[0], rho_s[1]].map(four);
        assert_eq!(got, want, "{name}");
    }
}

#[test]
fn the_exoskeleton_halves_the_operators_acceleration_everywhere() {
    // (ib-2): W_m = W_op, so G~ = W_op (2 W_op)^-1 G_op = G_op / 2, rho = rho_s = 1/2 and
    // w~_d = w_d / 2^m (CONTROL.md 5.4).
    let ch4 = chapter4();
    let exo = ch4.cases.iter().find(|c| c.name == "ib-2").unwrap();
    let grid = manipulability::master_grid(&ch4.operator, exo, &ch4.area);
    for p in grid.points.iter().flatten() {
        let p = p.as_ref().unwrap();
        let g = dm(p.g_tilde.as_ref().unwrap());
        assert!((g * 2.0 - dm(&p.g_op)).abs().max() < 1e-12 * dm(&p.g_op).abs().max());
        assert!((p.rho.unwrap() - 0.5).abs() < 1e-13);
        assert!((p.rho_s.unwrap() - 0.5).abs() < 1e-13);
        close(p.w_d, p.w_d_operator / 4.0, 1e-12, "w~_d = w_d / 4");
        assert_eq!(p.rank, 2);
    }
}

// ------------------------------------------------------------------------------------------
// Independent checks of the formulas

#[test]
fn dynamic_manipulability_is_the_product_of_singular_values() {
    let mut rng = Rng::new(11);
    for _ in 0..200 {
        let (m, n) = (1 + rng.below(3) as usize, 3 + rng.below(3) as usize);
        let g: Vec<Vec<f64>> = (0..m).map(|_| rng.vec(n, -2.0, 2.0)).collect();
        let sv = dm(&g).svd(false, false).singular_values;
        let product: f64 = sv.iter().product();
        close(manipulability::dynamic_manipulability(&g), product, 1e-10, "w_d");
        let gram = dm(&g) * dm(&g).transpose();
        close(
            manipulability::dynamic_manipulability(&g),
            gram.determinant().sqrt(),
            1e-9,
            "sqrt(det(G G^T))",
        );
        close(
            manipulability::yoshikawa_manipulability(&g),
            product,
            1e-10,
            "Yoshikawa w",
        );
    }
    // Near a singularity: G = R(theta) diag(s1, s2) [rows of an orthogonal V^T], built with
    // known singular values; w_d = s1 s2 to round-off relative to s2 even for s2/s1 = 1e-9.
    for k in 0..50 {
        let n = 2 + k % 3;
        let basis = DMatrix::from_fn(n, n, |_, _| rng.uniform(-1.0, 1.0)).qr().q();
        let theta = rng.uniform(-3.0, 3.0);
        let (s1, s2) = (rng.uniform(1.0, 100.0), 10f64.powf(rng.uniform(-9.0, 0.0)));
        let rot = DMatrix::from_row_slice(2, 2, &[theta.cos(), -theta.sin(), theta.sin(), theta.cos()]);
        let g = rot * DMatrix::from_row_slice(2, 2, &[s1, 0.0, 0.0, s2]) * basis.rows(0, 2);
        let rows: Vec<Vec<f64>> = (0..2).map(|i| g.row(i).iter().copied().collect()).collect();
        close(
            manipulability::dynamic_manipulability(&rows),
            s1 * s2,
            1e-6,
            "w_d near a singularity",
        );
    }
    // The ellipse of a 2 x n map: semi-axes the singular values, major axis an eigenvector of
    // G G^T, area pi w_d.
    for _ in 0..200 {
        let n = 2 + rng.below(3) as usize;
        let g: Vec<Vec<f64>> = (0..2).map(|_| rng.vec(n, -2.0, 2.0)).collect();
        let e = Ellipse::of(&g, [0.1, 0.2]);
        let mut sv: Vec<f64> = dm(&g).svd(false, false).singular_values.iter().copied().collect();
        sv.sort_by(|a, b| b.total_cmp(a));
        close(e.semi_axes[0], sv[0], 1e-12, "major semi-axis");
        close(e.semi_axes[1], sv[1], 1e-10, "minor semi-axis");
        let u = DVector::from_column_slice(&[e.angle.cos(), e.angle.sin()]);
        let ggt = dm(&g) * dm(&g).transpose();
        assert!((&ggt * &u - &u * sv[0] * sv[0]).norm() < 1e-10 * sv[0] * sv[0]);
        assert!(e.angle > -std::f64::consts::FRAC_PI_2 && e.angle <= std::f64::consts::FRAC_PI_2);
        close(
            std::f64::consts::PI * e.semi_axes[0] * e.semi_axes[1],
            std::f64::consts::PI * manipulability::dynamic_manipulability(&g),
            1e-10,
            "area",
        );
        assert_eq!(e.center, [0.1, 0.2]);
    }
    // The operator's w_d of Table 4.1 at q2 in closed form: |det G| = |det J| tau1 tau2 / det M,
    // det J = l1 l2 sin q2.
    let operator = arm("ch4_operator.yaml");
    for q2 in [0.3, 1.0, 2.0, -1.4] {
        let s = operator.state(&[0.7, q2]);
        let g = manipulability::acceleration_matrix(&s, &TAU).unwrap();
        let want = (L[0] * L[1] * q2.sin()).abs() * TAU[0] * TAU[1] / mass_cf(q2).determinant();
        close(
            manipulability::dynamic_manipulability(&g),
            want,
            1e-12,
            "w_d closed form",
        );
    }
}

#[test]
fn w_op_plus_w_m_is_the_block_form_4_13() {
    let ch4 = chapter4();
    let mut rng = Rng::new(13);
    for case in &ch4.cases {
        for _ in 0..20 {
            let (r, a) = (rng.uniform(0.2, 0.45), rng.uniform(0.8, 2.3));
            let hand = [r * a.cos(), r * a.sin()];
            let op = ch4
                .operator
                .arm
                .state(&ch4.operator.arm.posture(hand, Elbow::Positive).unwrap());
            let ms = case.arm.state(&case.arm.posture(hand, case.elbow).unwrap());
            let p = manipulability::master_manipulability(&op, &TABLE_4_1_TORQUE_LIMITS, &ms).unwrap();
            let joined = DMatrix::from_fn(2, 4, |i, j| {
                if j < 2 {
                    op.jacobian[i][j]
                } else {
                    ms.jacobian[i][j - 2]
                }
            });
            let mut block = DMatrix::zeros(4, 4);
            block.view_mut((0, 0), (2, 2)).copy_from(&dm(&op.mass));
            block.view_mut((2, 2), (2, 2)).copy_from(&dm(&ms.mass));
            let want = &joined * block.try_inverse().unwrap() * joined.transpose();
            let got = dm(&p.w_op) + dm(&p.w_m);
            assert!((&got - &want).abs().max() < 1e-12 * want.abs().max(), "{}", case.name);
            assert_eq!(p.rank, joined.rank(1e-10), "{}", case.name);
            assert!(
                want.symmetric_eigenvalues().min() > 0.0,
                "positive definite at full rank"
            );
        }
    }
}

#[test]
fn the_loaded_map_solves_the_coupled_dynamics() {
    // Random postures, random torque limits; the master as a random 2R or 3-joint arm too
    // (n' = 3: the generic sizes), against the coupled system of `reference_indices`.
    let mut rng = Rng::new(17);
    let planar3 = Robot::from_yaml_file(robots().join("planar3.yaml")).unwrap();
    let model3 = symdyn::recursions::Model::numeric(&symdyn::FramedRobot::as_written(&planar3));
    let operator = arm("ch4_operator.yaml");
    for _ in 0..50 {
        let q = [rng.uniform(-3.0, 3.0), rng.uniform(0.2, 2.9)];
        let op = operator.state(&q);
        let tau = [rng.uniform(1.0, 20.0), rng.uniform(1.0, 20.0)];
        // Away from the master's singularity (q3_2 = 0, pi), where G~ is ill-conditioned and two
        // routes to it differ by more than round-off.
        let q3 = [rng.uniform(-3.0, 3.0), rng.uniform(0.3, 2.8), rng.uniform(-3.0, 3.0)];
        let master = ArmState::of(&model3, &[symdyn::TaskComponent::X, symdyn::TaskComponent::Y], &q3);
        let p = manipulability::master_manipulability(&op, &tau, &master).unwrap();
        let want = reference_indices(
            &dm(&op.jacobian),
            &dm(&op.mass),
            &tau,
            &dm(&master.jacobian),
            &dm(&master.mass),
        );
        close(p.w_d_operator, want.0, 1e-10, "w_d");
        close(p.w_d, want.1, 1e-9, "w~_d");
        close(p.rho.unwrap(), want.2, 1e-9, "rho");
        close(p.rho_s.unwrap(), want.3, 1e-9, "rho_s");
        // (A.16) against (4.10) written with J_op M_op^-1 T^-1 directly.
        let g_op = dm(&op.jacobian)
            * dm(&op.mass).try_inverse().unwrap()
            * DMatrix::from_diagonal(&DVector::from_column_slice(&tau));
        assert!((dm(&p.g_op) - &g_op).abs().max() < 1e-10 * g_op.abs().max());
    }
}

#[test]
fn a_massless_master_gives_the_free_operator_and_a_heavy_one_nothing() {
    let operator = arm("ch4_operator.yaml");
    let op = operator.state(&[0.9, 1.4]);
    let cartesian = |m: f64| ArmState {
        jacobian: vec![vec![1.0, 0.0], vec![0.0, 1.0]],
        mass: vec![vec![m * 0.7, 0.0], vec![0.0, m * 1.9]],
    };
    let light = manipulability::master_manipulability(&op, &TAU, &cartesian(1e-9)).unwrap();
    let g_op = dm(&light.g_op);
    assert!((dm(light.g_tilde.as_ref().unwrap()) - &g_op).abs().max() < 1e-6 * g_op.abs().max());
    assert!((light.rho.unwrap() - 1.0).abs() < 1e-6);
    assert!((light.rho_s.unwrap() - 1.0).abs() < 1e-6);
    close(light.w_d, light.w_d_operator, 1e-6, "w~_d -> w_d");
    // rho -> 1 monotonically as M_m -> 0 for this master.
    let rhos: Vec<f64> = [10.0, 1.0, 0.1, 0.01]
        .iter()
        .map(|&m| {
            manipulability::master_manipulability(&op, &TAU, &cartesian(m))
                .unwrap()
                .rho
                .unwrap()
        })
        .collect();
    assert!(rhos.windows(2).all(|w| w[0] < w[1]), "{rhos:?}");
    let heavy = manipulability::master_manipulability(&op, &TAU, &cartesian(1e9)).unwrap();
    assert!(heavy.rho.unwrap().abs() < 1e-6 && heavy.rho_s.unwrap().abs() < 1e-6);
    assert!(heavy.w_d < 1e-9 * heavy.w_d_operator);
    // A master with a singular inertia matrix has no W_m.
    let massless = ArmState {
        jacobian: vec![vec![1.0, 0.0], vec![0.0, 1.0]],
        mass: vec![vec![0.0, 0.0], vec![0.0, 0.0]],
    };
    assert!(manipulability::master_manipulability(&op, &TAU, &massless).is_none());
}

#[test]
fn the_rank_condition_of_4_14() {
    let operator = arm("ch4_operator.yaml");
    // Stretched operator (q2 = 0) held by the identical master in the same posture: both singular
    // in the same direction, rank [J_op J_m] = 1 < m, w~_d = 0 and G~, rho, rho_s undefined.
    let stretched = operator.state(&[0.6, 0.0]);
    let p = manipulability::master_manipulability(&stretched, &TAU, &stretched).unwrap();
    assert_eq!(p.rank, 1);
    assert_eq!((p.w_d, p.g_tilde.is_none(), p.rho, p.rho_s), (0.0, true, None, None));
    let regular = operator.state(&[0.6, 1.0]);
    let typical = manipulability::master_manipulability(&regular, &TAU, &regular).unwrap();
    assert!(p.w_d_operator < 1e-6 * typical.w_d_operator);
    assert!(p.value(GridIndex::Rho).is_nan() && p.value(GridIndex::Wd) == 0.0);
    // The same operator holding a Cartesian master: rank 2, G~ defined, but it inherits the
    // operator's singular direction, so w~_d = 0 to round-off.
    let cartesian = arm("ch4_master_homogeneous.yaml").state(&[0.0, 0.0]);
    let p = manipulability::master_manipulability(&stretched, &TAU, &cartesian).unwrap();
    assert_eq!(p.rank, 2);
    assert!(p.g_tilde.is_some() && p.rho.unwrap() > 0.0);
    assert!(
        p.w_d
            < 1e-6
                * manipulability::master_manipulability(&regular, &TAU, &cartesian)
                    .unwrap()
                    .w_d
    );
    // Near the common singularity w~_d tends to 0 (L1268).
    let w: Vec<f64> = [0.3, 0.1, 0.01]
        .iter()
        .map(|&q2| {
            let s = operator.state(&[0.6, q2]);
            manipulability::master_manipulability(&s, &TAU, &s).unwrap().w_d
        })
        .collect();
    assert!(w[0] > w[1] && w[1] > w[2] && w[2] < 0.05 * w[0], "{w:?}");
}

#[test]
fn rho_can_exceed_one_control_md_5_3() {
    // CONTROL.md 5.3: the Table 4.1 operator at r = 0.53 m, 120 deg, elbow -1, holding a Cartesian
    // master m_x = 0.01 kg, m_y = 100 kg: rho = 1.093, sigma_max(W_m (W_op + W_m)^-1) = 1.56.
    let operator = arm("ch4_operator.yaml");
    let a = 120f64.to_radians();
    let q = operator
        .posture([0.53 * a.cos(), 0.53 * a.sin()], Elbow::Negative)
        .unwrap();
    let op = operator.state(&q);
    let master = ArmState {
        jacobian: vec![vec![1.0, 0.0], vec![0.0, 1.0]],
        mass: vec![vec![0.01, 0.0], vec![0.0, 100.0]],
    };
    let p = manipulability::master_manipulability(&op, &TABLE_4_1_TORQUE_LIMITS, &master).unwrap();
    assert_printed(p.rho.unwrap(), "1.093", 0.5, "rho");
    let transfer = dm(&p.w_m) * (dm(&p.w_op) + dm(&p.w_m)).try_inverse().unwrap();
    let sigma = transfer.svd(false, false).singular_values.max();
    assert_printed(sigma, "1.56", 0.5, "sigma_max");
    assert!(p.rho_s.unwrap() < 1.0);
}

#[test]
fn rho_s_is_below_one_and_w_tilde_symmetric_for_random_arms() {
    let mut rng = Rng::new(19);
    let spd = |rng: &mut Rng, n: usize| {
        let a = DMatrix::from_fn(n, n, |_, _| rng.uniform(-1.0, 1.0));
        &a * a.transpose() + DMatrix::identity(n, n) * 0.05
    };
    let rows = |m: &DMatrix<f64>| {
        (0..m.nrows())
            .map(|i| m.row(i).iter().copied().collect())
            .collect::<Vec<Vec<f64>>>()
    };
    for _ in 0..500 {
        let m = 1 + rng.below(3) as usize;
        let (w_op, w_s) = (spd(&mut rng, m), spd(&mut rng, m));
        let rho_s = manipulability::collision_similarity(&rows(&w_op), &rows(&w_s)).unwrap();
        assert!(rho_s > 0.0 && rho_s < 1.0, "{rho_s}");
        let w = dm(&manipulability::collision_inverse_inertia(&rows(&w_op), &rows(&w_s)).unwrap());
        let want = (w_op.clone().try_inverse().unwrap() + w_s.try_inverse().unwrap())
            .try_inverse()
            .unwrap();
        assert!((&w - &want).abs().max() < 1e-9 * want.abs().max());
        assert!((&w - w.transpose()).abs().max() < 1e-9 * want.abs().max());
    }
}

#[test]
fn the_indices_are_invariant_under_scalings_and_a_rotation_of_the_scene() {
    let ch4 = chapter4();
    let op_arm = &ch4.operator.arm;
    let mut rng = Rng::new(23);
    // Scaling the torque limits by c: rho, rho_s unchanged, w_d times c^2 (m = 2). Scaling every
    // mass by c: W and G divided by c, rho and rho_s unchanged, w_d divided by c^2.
    for case in &ch4.cases {
        let (r, a) = (rng.uniform(0.2, 0.45), rng.uniform(0.8, 2.3));
        let hand = [r * a.cos(), r * a.sin()];
        let op = op_arm.state(&op_arm.posture(hand, Elbow::Positive).unwrap());
        let ms = case.arm.state(&case.arm.posture(hand, case.elbow).unwrap());
        let base = manipulability::master_manipulability(&op, &TAU, &ms).unwrap();
        let c = 3.0;
        let scaled = manipulability::master_manipulability(&op, &TAU.map(|t| t * c), &ms).unwrap();
        close(scaled.rho.unwrap(), base.rho.unwrap(), 1e-12, "rho, torques");
        close(scaled.rho_s.unwrap(), base.rho_s.unwrap(), 1e-12, "rho_s, torques");
        close(scaled.w_d, base.w_d * c * c, 1e-12, "w~_d, torques");
        let heavier = |s: &ArmState| ArmState {
            jacobian: s.jacobian.clone(),
            mass: s.mass.iter().map(|row| row.iter().map(|v| v * c).collect()).collect(),
        };
        let scaled = manipulability::master_manipulability(&heavier(&op), &TAU, &heavier(&ms)).unwrap();
        close(scaled.rho.unwrap(), base.rho.unwrap(), 1e-12, "rho, masses");
        close(scaled.rho_s.unwrap(), base.rho_s.unwrap(), 1e-12, "rho_s, masses");
        close(scaled.w_d, base.w_d / (c * c), 1e-12, "w~_d, masses");
    }
    // The whole scene of case (ia) rotated by 30 deg about z (both bases, the master's position
    // too): every index is unchanged at the rotated hand point. This also exercises a base
    // rotation in the inverse kinematics.
    let yaw = 30f64.to_radians();
    let rotate = |p: [f64; 2]| [p[0] * yaw.cos() - p[1] * yaw.sin(), p[0] * yaw.sin() + p[1] * yaw.cos()];
    let text = |file: &str| std::fs::read_to_string(robots().join(file)).unwrap();
    let operator_text =
        text("ch4_operator.yaml").replace("joints:\n", "base: { xyz: [0, 0, 0], rpy: [0, 0, 30] }\njoints:\n");
    let b = rotate([0.0, 0.55]);
    let master_text = text("ch4_master_opposite.yaml").replace(
        "base: { xyz: [0, 0.55, 0], rpy: [0, 0, 0] }",
        &format!("base: {{ xyz: [{:?}, {:?}, 0], rpy: [0, 0, 30] }}", b[0], b[1]),
    );
    let load = |t: &str| PlanarArm::from_robot(&Robot::from_yaml_str(t, "rotated.yaml").unwrap()).unwrap();
    let (op_rot, m_rot) = (load(&operator_text), load(&master_text));
    let m_arm = &ch4.cases[0].arm;
    for elbow in [Elbow::Positive, Elbow::Negative] {
        for _ in 0..10 {
            let (r, a) = (rng.uniform(0.2, 0.45), rng.uniform(0.8, 2.3));
            let hand = [r * a.cos(), r * a.sin()];
            let at = |o: &PlanarArm, m: &PlanarArm, h: [f64; 2]| {
                let op = o.state(&o.posture(h, Elbow::Positive).unwrap());
                let ms = m.state(&m.posture(h, elbow).unwrap());
                manipulability::master_manipulability(&op, &TAU, &ms).unwrap()
            };
            let (p, q) = (at(op_arm, m_arm, hand), at(&op_rot, &m_rot, rotate(hand)));
            close(q.w_d_operator, p.w_d_operator, 1e-12, "w_d, rotated");
            close(q.w_d, p.w_d, 1e-12, "w~_d, rotated");
            close(q.rho.unwrap(), p.rho.unwrap(), 1e-12, "rho, rotated");
            close(q.rho_s.unwrap(), p.rho_s.unwrap(), 1e-12, "rho_s, rotated");
        }
    }
}

#[test]
fn the_operators_w_d_is_constant_on_circles() {
    // Fig. 4.11 "concentric": w_d = |det J| tau1 tau2 / det M depends on q2 only, hence on r.
    // For the Table 4.1 operator on the chapter 4 fan, and for the Table 5.1 operator of
    // operator2.yaml (torque limits not given in the thesis: 1 N m each) on a wider fan.
    let ch4 = chapter4();
    let operator2 = OperatorArm {
        arm: arm("operator2.yaml"),
        torque_limits: vec![1.0, 1.0],
        elbow: Elbow::Positive,
    };
    let held = |a: &str| MasterCase {
        name: "homogeneous".into(),
        description: String::new(),
        arm: arm(a),
        elbow: Elbow::Positive,
    };
    let wide = WorkArea::Fan {
        center: [0.0, 0.0],
        radius: [0.3, 1.9],
        angle_deg: [-170.0, 170.0],
        radii: 9,
        angles: 35,
    };
    for (operator, area) in [(&ch4.operator, ch4.area), (&operator2, wide)] {
        let grid = manipulability::master_grid(operator, &held("ch4_master_homogeneous.yaml"), &area);
        let field = grid.field(GridIndex::OperatorWd);
        assert_eq!((field.x_label, field.y_label), ("r [m]", "angle [deg]"));
        for i in 0..field.x.len() {
            let column: Vec<f64> = field.values.iter().map(|row| row[i]).collect();
            let (lo, hi) = column
                .iter()
                .fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
            assert!(
                lo.is_finite() && (hi - lo) <= 1e-9 * hi,
                "{}: r = {}: {lo} .. {hi}",
                operator.arm.name,
                field.x[i]
            );
        }
        // The homogeneous master is isotropic, so the loaded indices are constant on circles too.
        for index in [GridIndex::Wd, GridIndex::Rho, GridIndex::RhoS] {
            let field = grid.field(index);
            for i in 0..field.x.len() {
                let column: Vec<f64> = field.values.iter().map(|row| row[i]).collect();
                let spread = column.iter().fold(0.0f64, |m, v| m.max((v - column[0]).abs()));
                assert!(spread <= 1e-9 * column[0].abs(), "{index:?} at r = {}", field.x[i]);
            }
        }
    }
}

#[test]
fn points_out_of_reach_are_nan_on_a_rectangle() {
    let ch4 = chapter4();
    let area = WorkArea::Rectangle {
        x: [-0.6, 0.6],
        y: [-0.3, 0.9],
        nx: 12,
        ny: 12,
    };
    for grid in ch4.grids(&area) {
        let case = ch4.cases.iter().find(|c| c.name == grid.case).unwrap();
        let master_base = if case.arm.name == "ch4_master_opposite" {
            [0.0, 0.55]
        } else {
            [0.0, 0.0]
        };
        for index in GridIndex::ALL {
            let field = grid.field(index);
            assert_eq!((field.x.len(), field.y.len(), field.values.len()), (12, 12, 12));
            assert_eq!((field.x_label, field.y_label), ("x [m]", "y [m]"));
            for (j, &y) in field.y.iter().enumerate() {
                for (i, &x) in field.x.iter().enumerate() {
                    let reach = |b: [f64; 2]| {
                        let d = (x - b[0]).hypot(y - b[1]);
                        (0.05..=0.55).contains(&d)
                    };
                    let inside = reach([0.0, 0.0]) && (!case.arm.is_two_link() || reach(master_base));
                    assert_eq!(
                        field.values[j][i].is_finite(),
                        inside,
                        "{} {index:?} at ({x}, {y})",
                        grid.case
                    );
                }
            }
        }
        // Heat-map cells centred on the grid points, values from the lowest row.
        let field = grid.field(GridIndex::Rho);
        let step = 1.2 / 11.0;
        let [(x0, x1), (y0, y1)] = field.cell_ranges();
        assert!((x0 + 0.6 + step / 2.0).abs() < 1e-12 && (x1 - 0.6 - step / 2.0).abs() < 1e-12);
        assert!((y0 + 0.3 + step / 2.0).abs() < 1e-12 && (y1 - 0.9 - step / 2.0).abs() < 1e-12);
        let flat = field.flat();
        assert_eq!(flat.len(), 144);
        assert!(flat[13].to_bits() == field.values[1][1].to_bits());
        let ellipses = grid.ellipses(true);
        assert_eq!(
            ellipses.len(),
            grid.points.iter().flatten().filter(|p| p.is_some()).count()
        );
    }
}

#[test]
fn force_feedback_divides_the_masters_inertia_4_15() {
    // tau_m = K_f J_m^T f: M_m qdd_m = (E + K_f) J_m^T f, so the master's W_m is
    // J_m M_m^-1 (E + K_f) J_m^T; with K_f = k E the inertia is M_m / (1 + k).
    let mut rng = Rng::new(29);
    let master = arm("ch4_master_opposite.yaml");
    for _ in 0..20 {
        let s = master.state(&[rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)]);
        let k: Vec<Vec<f64>> = (0..2).map(|_| rng.vec(2, 0.0, 2.0)).collect();
        let equivalent = manipulability::force_feedback_inertia(&s.mass, &k).unwrap();
        let w = manipulability::inverse_inertia(&ArmState {
            jacobian: s.jacobian.clone(),
            mass: equivalent,
        })
        .unwrap();
        let want = dm(&s.jacobian)
            * dm(&s.mass).try_inverse().unwrap()
            * (DMatrix::identity(2, 2) + dm(&k))
            * dm(&s.jacobian).transpose();
        assert!((dm(&w) - &want).abs().max() < 1e-10 * want.abs().max());
        let kk = rng.uniform(0.0, 3.0);
        let diagonal = vec![vec![kk, 0.0], vec![0.0, kk]];
        let m = dm(&manipulability::force_feedback_inertia(&s.mass, &diagonal).unwrap());
        assert!((m * (1.0 + kk) - dm(&s.mass)).abs().max() < 1e-14);
    }
}

#[test]
fn the_markdown_table_lists_every_case() {
    let rows = manipulability::chapter4_table(robots()).unwrap();
    let text = manipulability::chapter4_markdown(&rows);
    assert_eq!(text.lines().count(), 2 + rows.len());
    assert!(text.starts_with("| case | w~_d min | w~_d max | max/min | rho min |"));
    assert!(
        text.contains("| operator | 1932.3 | 2012.7 | 1.0416 | - | - | - | - |"),
        "{text}"
    );
    assert!(
        text.contains("| ib-2 | 483.1 | 503.2 | 1.0416 | 0.5000 | 0.5000 | 0.5000 | 0.5000 |"),
        "{text}"
    );
}
