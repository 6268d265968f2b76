//! The four-lane functions (`Builder::lanes(4)`, issue 16) against four calls
//! of the scalar function of the same module, on random states of the PUMA
//! 560 and the Stanford arm: equal bit for bit, since every lane performs
//! exactly the scalar function's operations in the same order (with fused
//! multiply-add too: both sides fuse the same products, in `fma_always`
//! always and in `fma` when the build has FMA). The four-lane functions of
//! supplied trigonometry (`_x4_trig`, with `trig_inputs(true)` too) against
//! the four-lane functions of the same module, folded and runtime.

use symdyn::{JointKind, Robot};
use symdyn_generated::{fma, fma_always, trig, trig_runtime, unfused};
use symdyn_test_support::{Rng, joint_range, workspace_root};

const STATES: usize = 400;

/// Four states per call: `[joint][lane]` arrays, and the states one by one.
type Batch = (
    [[[f64; 4]; 6]; 3],
    [[f64; 4]; 6],
    Vec<([f64; 6], [f64; 6], [f64; 6], [f64; 6])>,
);

fn batches(robot: &Robot, seed: u64) -> Vec<Batch> {
    let ranges: Vec<[f64; 2]> = robot
        .joints
        .iter()
        .map(|j| joint_range(j.kind == JointKind::Prismatic, j.limits))
        .collect();
    let mut rng = Rng::new(seed);
    (0..STATES / 4)
        .map(|b| {
            let mut lanes = [[[0.0; 4]; 6]; 3];
            let mut wrench = [[0.0; 4]; 6];
            let mut states = Vec::new();
            for k in 0..4 {
                let (q, qd, qdd) = symdyn_test_support::random_state(&mut rng, &ranges);
                let w: [f64; 6] = if (b + k) % 2 == 0 {
                    rng.vec(6, -20.0, 20.0).try_into().unwrap()
                } else {
                    [0.0; 6]
                };
                let s: [[f64; 6]; 3] = [q.try_into().unwrap(), qd.try_into().unwrap(), qdd.try_into().unwrap()];
                for (i, arg) in s.iter().enumerate() {
                    for j in 0..6 {
                        lanes[i][j][k] = arg[j];
                    }
                }
                for j in 0..6 {
                    wrench[j][k] = w[j];
                }
                states.push((s[0], s[1], s[2], w));
            }
            (lanes, wrench, states)
        })
        .collect()
}

/// Lane `k` of `[i][k]` elements.
fn lane<const N: usize>(x: &[[f64; 4]; N], k: usize) -> Vec<f64> {
    x.iter().map(|e| e[k]).collect()
}

/// Lane `k` of `[row][col][k]` elements, row-major.
fn lane_rows<const R: usize, const C: usize>(x: &[[[f64; 4]; C]; R], k: usize) -> Vec<f64> {
    x.iter().flat_map(|r| r.iter().map(move |e| e[k])).collect()
}

fn rows<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Vec<f64> {
    (0..R).flat_map(|r| (0..C).map(move |c| m[(r, c)])).collect()
}

/// Bit-for-bit equality (NaN never appears here; `==` on f64 would accept -0 for 0).
fn same(got: &[f64], want: &[f64], what: &str) {
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(got), bits(want), "{what}: lanes {got:?} vs scalar {want:?}");
}

/// Lane `k` of every output of a four-lane `unified` (any module's
/// `UnifiedX4`), in the order of the scalar `unified`'s fields.
macro_rules! unified_lane {
    ($u:expr, $k:expr) => {
        [
            lane_rows(&$u.pose.rotation, $k),
            lane(&$u.pose.position, $k),
            lane_rows(&$u.jacobian, $k),
            lane(&$u.velocity, $k),
            lane(&$u.jdot_qdot, $k),
            lane(&$u.tau, $k),
            lane_rows(&$u.mass_matrix, $k),
        ]
        .concat()
    };
}

macro_rules! check_lanes {
    ($m:path, $robot:expr, $label:expr) => {{
        use $m as g;
        for (b, (lanes, wrench, states)) in batches($robot, 0x1A4E5).into_iter().enumerate() {
            let [q, qd, qdd] = &lanes;
            let pose = g::forward_kinematics_x4(q);
            let jac = g::jacobian_x4(q);
            let vel = g::tip_velocity_x4(q, qd);
            let acc = g::jdot_qdot_x4(q, qd);
            let tau = g::inverse_dynamics_x4(q, qd, qdd, &wrench);
            let mass = g::mass_matrix_x4(q);
            let all = g::unified_x4(q, qd, qdd, &wrench);
            for (k, (q, qd, qdd, w)) in states.iter().enumerate() {
                let what = |f: &str| format!("{} batch {b} lane {k}: {f}", $label);
                let p = g::forward_kinematics(q);
                let want_pose = [rows(&p.rotation), p.position.iter().copied().collect()].concat();
                same(
                    &[lane_rows(&pose.rotation, k), lane(&pose.position, k)].concat(),
                    &want_pose,
                    &what("forward_kinematics"),
                );
                let want_j = rows(&g::jacobian(q));
                same(&lane_rows(&jac, k), &want_j, &what("jacobian"));
                let want_v: Vec<f64> = g::tip_velocity(q, qd).iter().copied().collect();
                same(&lane(&vel, k), &want_v, &what("tip_velocity"));
                let want_a: Vec<f64> = g::jdot_qdot(q, qd).iter().copied().collect();
                same(&lane(&acc, k), &want_a, &what("jdot_qdot"));
                let want_tau: Vec<f64> = g::inverse_dynamics(q, qd, qdd, w).iter().copied().collect();
                same(&lane(&tau, k), &want_tau, &what("inverse_dynamics"));
                let want_m = rows(&g::mass_matrix(q));
                same(&lane_rows(&mass, k), &want_m, &what("mass_matrix"));
                let u = g::unified(q, qd, qdd, w);
                let want = [
                    rows(&u.pose.rotation),
                    u.pose.position.iter().copied().collect(),
                    rows(&u.jacobian),
                    u.velocity.iter().copied().collect(),
                    u.jdot_qdot.iter().copied().collect(),
                    u.tau.iter().copied().collect(),
                    rows(&u.mass_matrix),
                ]
                .concat();
                same(&unified_lane!(all, k), &want, &what("unified"));
            }
        }
    }};
}

#[test]
fn puma560_lanes_equal_four_scalar_calls() {
    let robot = symdyn::load(workspace_root().join("robots/puma560.yaml")).unwrap();
    check_lanes!(fma::puma560, &robot, "puma560 fma");
    check_lanes!(fma_always::puma560, &robot, "puma560 fma_always");
    check_lanes!(unfused::puma560, &robot, "puma560 unfused");
}

#[test]
fn stanford_lanes_equal_four_scalar_calls() {
    let robot = symdyn::load(workspace_root().join("robots/stanford.yaml")).unwrap();
    check_lanes!(fma::stanford, &robot, "stanford fma");
    check_lanes!(fma_always::stanford, &robot, "stanford fma_always");
    check_lanes!(unfused::stanford, &robot, "stanford unfused");
}

/// `_x4_trig` against `_x4` of the same module (`$params`: the runtime
/// parameters), bit for bit: given the module's own `sin_cos` of each
/// state's angles, with the entries they must not read (`q` of the revolute
/// joints, `sin_q` and `cos_q` of a prismatic one) NaN.
macro_rules! check_lanes_trig {
    ($m:path, $robot:expr, $label:expr $(, $params:expr)?) => {{
        use $m as g;
        let robot: &Robot = $robot;
        let revolute: Vec<bool> = robot.joints.iter().map(|j| j.kind == JointKind::Revolute).collect();
        $(let p = $params;)?
        for (b, (lanes, wrench, states)) in batches(robot, 0x7A16).into_iter().enumerate() {
            let [q, qd, qdd] = &lanes;
            let mut sin_q = [[f64::NAN; 4]; 6];
            let mut cos_q = [[f64::NAN; 4]; 6];
            let mut q_read = *q;
            for (k, state) in states.iter().enumerate() {
                let (s, c) = g::sin_cos(state.0);
                for j in 0..6 {
                    if revolute[j] {
                        (sin_q[j][k], cos_q[j][k]) = (s[j], c[j]);
                        q_read[j][k] = f64::NAN;
                    }
                }
            }
            let p4 = (
                g::forward_kinematics_x4(q $(, { let _ = $params; &p })?),
                g::jacobian_x4(q $(, { let _ = $params; &p })?),
                g::tip_velocity_x4(q, qd $(, { let _ = $params; &p })?),
                g::jdot_qdot_x4(q, qd $(, { let _ = $params; &p })?),
                g::inverse_dynamics_x4(q, qd, qdd, &wrench $(, { let _ = $params; &p })?),
                g::mass_matrix_x4(q $(, { let _ = $params; &p })?),
                g::unified_x4(q, qd, qdd, &wrench $(, { let _ = $params; &p })?),
            );
            let t = (&sin_q, &cos_q);
            let got = (
                g::forward_kinematics_x4_trig(t.0, t.1, &q_read $(, { let _ = $params; &p })?),
                g::jacobian_x4_trig(t.0, t.1, &q_read $(, { let _ = $params; &p })?),
                g::tip_velocity_x4_trig(t.0, t.1, &q_read, qd $(, { let _ = $params; &p })?),
                g::jdot_qdot_x4_trig(t.0, t.1, &q_read, qd $(, { let _ = $params; &p })?),
                g::inverse_dynamics_x4_trig(t.0, t.1, &q_read, qd, qdd, &wrench $(, { let _ = $params; &p })?),
                g::mass_matrix_x4_trig(t.0, t.1, &q_read $(, { let _ = $params; &p })?),
                g::unified_x4_trig(t.0, t.1, &q_read, qd, qdd, &wrench $(, { let _ = $params; &p })?),
            );
            // One lane of every output, in a fixed order.
            type Matrix = [[[f64; 4]; 6]; 6];
            type Vector = [[f64; 4]; 6];
            type Outputs = (g::PoseX4, Matrix, Vector, Vector, Vector, Matrix, g::UnifiedX4);
            let flat = |o: &Outputs, k: usize| {
                vec![
                    ("forward_kinematics", [lane_rows(&o.0.rotation, k), lane(&o.0.position, k)].concat()),
                    ("jacobian", lane_rows(&o.1, k)),
                    ("tip_velocity", lane(&o.2, k)),
                    ("jdot_qdot", lane(&o.3, k)),
                    ("inverse_dynamics", lane(&o.4, k)),
                    ("mass_matrix", lane_rows(&o.5, k)),
                    ("unified", unified_lane!(o.6, k)),
                ]
            };
            for k in 0..4 {
                for ((f, a), (_, w)) in flat(&got, k).iter().zip(&flat(&p4, k)) {
                    same(a, w, &format!("{} batch {b} lane {k}: {f}_x4_trig vs {f}_x4", $label));
                }
            }
        }
    }};
}

#[test]
fn four_lane_trig_functions_equal_the_four_lane_ones() {
    let puma560 = symdyn::load(workspace_root().join("robots/puma560.yaml")).unwrap();
    check_lanes!(trig::puma560, &puma560, "trig::puma560");
    check_lanes_trig!(trig::puma560, &puma560, "trig::puma560");
    let p = trig_runtime::puma560::Params::default();
    check_lanes_trig!(trig_runtime::puma560, &puma560, "trig_runtime::puma560", p);
    let stanford = symdyn::load(workspace_root().join("robots/stanford.yaml")).unwrap();
    check_lanes!(trig::stanford, &stanford, "trig::stanford");
    check_lanes_trig!(trig::stanford, &stanford, "trig::stanford");
    let p = trig_runtime::stanford::Params::default();
    check_lanes_trig!(trig_runtime::stanford, &stanford, "trig_runtime::stanford", p);
}

/// On a build without FMA, the module built with `fma` (its unfused
/// fallback, scalar and four-lane) computes exactly what the module built
/// with `fma(false)` computes: the option changes nothing else.
#[cfg(not(target_feature = "fma"))]
#[test]
fn unfused_fallback_is_the_unfused_code() {
    use symdyn_generated::unfused::puma560 as default;
    let robot = symdyn::load(workspace_root().join("robots/puma560.yaml")).unwrap();
    for (lanes, wrench, states) in batches(&robot, 7) {
        let [q, qd, qdd] = &lanes;
        let tau = fma::puma560::inverse_dynamics_x4(q, qd, qdd, &wrench);
        for (k, (q, qd, qdd, w)) in states.iter().enumerate() {
            let want: Vec<f64> = default::inverse_dynamics(q, qd, qdd, w).iter().copied().collect();
            same(&lane(&tau, k), &want, "fma::puma560 x4 vs unfused::puma560");
            let got: Vec<f64> = fma::puma560::inverse_dynamics(q, qd, qdd, w).iter().copied().collect();
            same(&got, &want, "fma::puma560 vs unfused::puma560 inverse_dynamics");
            same(
                &rows(&fma::puma560::mass_matrix(q)),
                &rows(&default::mass_matrix(q)),
                "fma::puma560 vs unfused::puma560 mass_matrix",
            );
            let (a, b) = (fma::puma560::forward_kinematics(q), default::forward_kinematics(q));
            same(
                &[rows(&a.rotation), rows(&a.position)].concat(),
                &[rows(&b.rotation), rows(&b.position)].concat(),
                "fma::puma560 vs unfused::puma560 forward_kinematics",
            );
        }
    }
}
