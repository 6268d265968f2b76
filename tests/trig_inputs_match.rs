//! The `_trig` functions (`Builder::trig_inputs(true)`, issue 16 item 4)
//! against the normal functions of the same module, on random states of the
//! PUMA 560 and the Stanford arm (a prismatic joint), folded and runtime:
//! given the module's own `sin_cos(q)` (the values the normal functions
//! compute and use) they return the same results bit for bit, with the
//! entries they must not read (`q` of the revolute joints, `sin_q` and
//! `cos_q` of the prismatic one) set to NaN; given the standard library's
//! `sin` and `cos` (within an ulp or so of the module's) they agree to 1e-12.
//! The normal functions of these modules equal the default modules' bit for
//! bit: the option adds functions and changes none.

use nalgebra::SMatrix;
use symdyn::{JointKind, Robot};
use symdyn_generated::{folded, runtime, trig, trig_runtime};
use symdyn_test_support::{Rng, assert_close, joint_range, workspace_root};

const STATES: usize = 300;

/// A state: q, qd, qdd, wrench, and a second posture for a control target.
type State = ([f64; 6], [f64; 6], [f64; 6], [f64; 6], [f64; 6]);

fn states(robot: &Robot, seed: u64) -> Vec<State> {
    let ranges: Vec<[f64; 2]> = robot
        .joints
        .iter()
        .map(|j| joint_range(j.kind == JointKind::Prismatic, j.limits))
        .collect();
    let mut rng = Rng::new(seed);
    (0..STATES)
        .map(|k| {
            let (q, qd, qdd) = symdyn_test_support::random_state(&mut rng, &ranges);
            let (q_target, _, _) = symdyn_test_support::random_state(&mut rng, &ranges);
            let w: [f64; 6] = if k % 2 == 0 {
                rng.vec(6, -20.0, 20.0).try_into().unwrap()
            } else {
                [0.0; 6]
            };
            let a = |v: Vec<f64>| -> [f64; 6] { v.try_into().unwrap() };
            (a(q), a(qd), a(qdd), w, a(q_target))
        })
        .collect()
}

fn rows<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> Vec<f64> {
    (0..R).flat_map(|r| (0..C).map(move |c| m[(r, c)])).collect()
}

/// Bit-for-bit equality (`==` on f64 would accept -0 for 0).
fn same(got: &[f64], want: &[f64], what: &str) {
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(got), bits(want), "{what}: _trig {got:?} vs normal {want:?}");
}

/// Every output of a module's functions at one state, in a fixed order:
/// each function of the list called with `pre` arguments first and `post` last.
macro_rules! outputs {
    ($rac_ty:ty, [$fk:path, $jac:path, $tv:path, $jd:path, $id:path, $mm:path, $un:path, $rac:path, $racd:path, $reg:path],
     [$($pre:expr),*], $q:expr, $qd:expr, $qdd:expr, $w:expr, $target:expr, $gains:expr, $damping:expr, [$($post:expr)?]) => {{
        let pose = $fk($($pre,)* &$q $(, $post)?);
        let u = $un($($pre,)* &$q, &$qd, &$qdd, &$w $(, $post)?);
        let r = $rac($($pre,)* &$q, &$qd, &$w, &$target, &$gains $(, $post)?);
        let rd = $racd($($pre,)* &$q, &$qd, &$w, &$target, &$gains, &$damping $(, $post)?);
        let rac = |r: &$rac_ty| -> Vec<f64> {
            [
                r.tau.iter().copied().collect::<Vec<_>>(),
                r.qdd.iter().copied().collect(),
                r.acceleration.iter().copied().collect(),
                r.error.iter().copied().collect(),
                vec![r.manipulability, r.damping],
            ]
            .concat()
        };
        vec![
            ("forward_kinematics", [rows(&pose.rotation), rows(&pose.position)].concat()),
            ("jacobian", rows(&$jac($($pre,)* &$q $(, $post)?))),
            ("tip_velocity", rows(&$tv($($pre,)* &$q, &$qd $(, $post)?))),
            ("jdot_qdot", rows(&$jd($($pre,)* &$q, &$qd $(, $post)?))),
            ("inverse_dynamics", rows(&$id($($pre,)* &$q, &$qd, &$qdd, &$w $(, $post)?))),
            ("mass_matrix", rows(&$mm($($pre,)* &$q $(, $post)?))),
            (
                "unified",
                [
                    rows(&u.pose.rotation),
                    rows(&u.pose.position),
                    rows(&u.jacobian),
                    rows(&u.velocity),
                    rows(&u.jdot_qdot),
                    rows(&u.tau),
                    rows(&u.mass_matrix),
                ]
                .concat(),
            ),
            ("rac", rac(&r)),
            ("rac_with_damping", rac(&rd)),
            ("regressor", rows(&$reg($($pre,)* &$q, &$qd, &$qdd $(, $post)?))),
        ]
    }};
}

/// `$m` (a `_trig` module) against itself and `$default` (the default
/// module of the same mode), `$params` the runtime parameters if any.
macro_rules! check_trig {
    ($m:ident :: $robot_mod:ident, $default:ident :: $default_mod:ident, $robot:expr, $label:expr $(, $params:expr)?) => {{
        use $m::$robot_mod as g;
        use $default::$default_mod as d;
        let robot: &Robot = $robot;
        let revolute: Vec<bool> = robot.joints.iter().map(|j| j.kind == JointKind::Revolute).collect();
        assert!(revolute.iter().any(|r| *r), "{}: a revolute joint", $label);
        $(let p = $params;
        // The default module's own `Params`, with the same values.
        let dp = d::Params::from_array(p.to_array());)?
        for (k, (q, qd, qdd, w, q_target)) in states(robot, 0x7816).into_iter().enumerate() {
            let what = |f: &str| format!("{} state {k}: {f}", $label);
            let target = g::Target::at_rest(&g::forward_kinematics(&q_target $(, { let _ = $params; &p })?));
            let gains = g::Gains::critically_damped(8.0);
            // A larger threshold than the default, so that the damped solve runs too.
            let damping = g::Damping { w0: 0.05, k0: 0.02 };
            let want = outputs!(
                g::Rac,
                [g::forward_kinematics, g::jacobian, g::tip_velocity, g::jdot_qdot, g::inverse_dynamics,
                 g::mass_matrix, g::unified, g::rac, g::rac_with_damping, g::regressor],
                [], q, qd, qdd, w, target, gains, damping, [$({ let _ = $params; &p })?]
            );
            let default_target = d::Target::at_rest(&d::forward_kinematics(&q_target $(, { let _ = $params; &dp })?));
            let default_gains = d::Gains::critically_damped(8.0);
            let default_damping = d::Damping { w0: 0.05, k0: 0.02 };
            let by_default = outputs!(
                d::Rac,
                [d::forward_kinematics, d::jacobian, d::tip_velocity, d::jdot_qdot, d::inverse_dynamics,
                 d::mass_matrix, d::unified, d::rac, d::rac_with_damping, d::regressor],
                [], q, qd, qdd, w, default_target, default_gains, default_damping, [$({ let _ = $params; &dp })?]
            );
            for ((f, a), (_, b)) in want.iter().zip(&by_default) {
                same(a, b, &what(&format!("{f} of the trig_inputs module vs the default module")));
            }
            macro_rules! supplied {
                ($sin_q:expr, $cos_q:expr, $q:expr) => {
                    outputs!(
                        g::Rac,
                        [g::forward_kinematics_trig, g::jacobian_trig, g::tip_velocity_trig, g::jdot_qdot_trig,
                         g::inverse_dynamics_trig, g::mass_matrix_trig, g::unified_trig, g::rac_trig,
                         g::rac_with_damping_trig, g::regressor_trig],
                        [&$sin_q, &$cos_q], $q, qd, qdd, w, target, gains, damping, [$({ let _ = $params; &p })?]
                    )
                };
            }

            // The module's own sines and cosines, the entries not to be read NaN.
            let (s, c) = g::sin_cos(q);
            let masked = |x: [f64; 6], keep_revolute: bool| -> [f64; 6] {
                std::array::from_fn(|j| if revolute[j] == keep_revolute { x[j] } else { f64::NAN })
            };
            let got = supplied!(masked(s, true), masked(c, true), masked(q, false));
            for ((f, a), (_, b)) in got.iter().zip(&want) {
                same(a, b, &what(f));
            }

            // The standard library's sines and cosines.
            let got = supplied!(q.map(f64::sin), q.map(f64::cos), q);
            for ((f, a), (_, b)) in got.iter().zip(&want) {
                assert_close(a, b, 1e-12, 1.0, &what(&format!("{f} with f64::sin, f64::cos")));
            }
        }
    }};
}

#[test]
fn puma560_trig_functions_equal_the_normal_ones() {
    let robot = symdyn::load(workspace_root().join("robots/puma560.yaml")).unwrap();
    check_trig!(trig::puma560, folded::puma560, &robot, "puma560 folded");
    check_trig!(
        trig_runtime::puma560,
        runtime::puma560,
        &robot,
        "puma560 runtime",
        trig_runtime::puma560::Params::default()
    );
}

#[test]
fn stanford_trig_functions_equal_the_normal_ones() {
    let robot = symdyn::load(workspace_root().join("robots/stanford.yaml")).unwrap();
    assert!(robot.joints.iter().any(|j| j.kind == JointKind::Prismatic));
    check_trig!(trig::stanford, folded::stanford, &robot, "stanford folded");
    check_trig!(
        trig_runtime::stanford,
        runtime::stanford,
        &robot,
        "stanford runtime",
        trig_runtime::stanford::Params::default()
    );
}

/// The `_TRIG_COUNTS` constants: the counts but the trig of the revolute
/// joints' angles.
#[test]
fn trig_counts_are_the_counts_but_the_revolute_angles() {
    use trig::puma560 as p;
    use trig::stanford as s;
    for (with, without, revolute) in [
        (p::INVERSE_DYNAMICS_COUNTS, p::INVERSE_DYNAMICS_TRIG_COUNTS, 6),
        (p::UNIFIED_COUNTS, p::UNIFIED_TRIG_COUNTS, 6),
        (p::RAC_COUNTS.total, p::RAC_TRIG_COUNTS.total, 6),
        (s::INVERSE_DYNAMICS_COUNTS, s::INVERSE_DYNAMICS_TRIG_COUNTS, 5),
        (s::UNIFIED_COUNTS, s::UNIFIED_TRIG_COUNTS, 5),
        (s::RAC_COUNTS.total, s::RAC_TRIG_COUNTS.total, 5),
    ] {
        assert_eq!(with.trig, revolute, "{with:?}");
        assert_eq!(without.trig, 0, "{without:?}");
        assert_eq!(
            (without.mul, without.add, without.neg, without.div, without.sqrt),
            (with.mul, with.add, with.neg, with.div, with.sqrt)
        );
    }
}
