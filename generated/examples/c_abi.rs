//! A C ABI over the generated PUMA 560 `forward_kinematics`, `jacobian`,
//! `tip_velocity`, `jdot_qdot`, `inverse_dynamics`, `mass_matrix` and
//! `sin_cos`, the functions' operation
//! counts, and the generic Luh recursion, so that programs in other languages
//! can time them side by side with their own code in one process
//! (`generated/pinocchio/run.sh` links it with Pinocchio's numeric algorithms,
//! the C that Pinocchio's CasADi code generation writes, and a hand-written
//! C++ recursion). The functions are those of the default module (folded
//! parameters, optimal frames), which has fused multiply-add when built for
//! a CPU that has it.
//!
//! Built as a static library:
//! `cargo build --release -p symdyn-generated --example c_abi` gives
//! `target/release/examples/libc_abi.a`. The declarations for C and C++ are in
//! `generated/pinocchio/symdyn_puma560.h`.

use std::sync::OnceLock;

use symdyn::recursions::{Model, Wrench, luh};
use symdyn::{Convention, JointKind};
use symdyn::{FramedRobot, Robot};
// The default module: the fused code when built for a CPU with FMA (`-C
// target-cpu=native` here), otherwise the unfused code.
use symdyn_generated::folded::puma560 as folded;

/// Values per joint written by [`symdyn_puma560_links`]: 8 + a 3 x 3 inertia.
pub const LINK_VALUES: usize = 17;

/// [`LINK_VALUES`], for callers to check their copy of it against.
#[unsafe(no_mangle)]
pub extern "C" fn symdyn_link_values() -> usize {
    LINK_VALUES
}

const PUMA560: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/puma560.yaml");

fn robot() -> Option<&'static Robot> {
    static ROBOT: OnceLock<Option<Robot>> = OnceLock::new();
    ROBOT.get_or_init(|| Robot::from_yaml_file(PUMA560).ok()).as_ref()
}

fn model() -> Option<&'static Model<f64>> {
    static MODEL: OnceLock<Option<Model<f64>>> = OnceLock::new();
    MODEL
        .get_or_init(|| robot().map(|r| Model::numeric(&FramedRobot::as_written(r))))
        .as_ref()
}

/// Writes robots/puma560.yaml's joints into `out[0 .. 6 * LINK_VALUES]`, joint by
/// joint: `a, cos alpha, sin alpha, d, mass, com (3), inertia about the com
/// (3 x 3, row by row)`, in SI units and in standard D-H link frames. Returns 0;
/// 1 if the file cannot be read, 2 if the robot is not what the C++ programs
/// model: six revolute joints in standard D-H with zero joint offsets and no
/// viscous friction, an identity base and tool and the gravity `[0, 0, -9.81]`
/// (nothing is written then).
///
/// # Safety
/// `out` must be non-null, aligned for `f64` and valid for writing
/// `6 * LINK_VALUES` doubles (it may be uninitialised), and nothing else may
/// access them during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn symdyn_puma560_links(out: *mut f64) -> i32 {
    let Some(robot) = robot() else { return 1 };
    let plain = robot.convention == Convention::Standard
        && robot.joints.len() == 6
        && robot.gravity == [0.0, 0.0, -9.81]
        && robot.base.xyz == [0.0; 3]
        && robot.base.rpy.iter().all(|a| a.rad == 0.0)
        && robot.tool.xyz == [0.0; 3]
        && robot.tool.rpy.iter().all(|a| a.rad == 0.0)
        && robot
            .joints
            .iter()
            .all(|j| j.kind == JointKind::Revolute && j.theta.rad == 0.0 && j.viscous == 0.0);
    if !plain {
        return 2;
    }
    let values = robot.joints.iter().flat_map(|j| {
        let l = &j.link;
        let head = [j.a, j.alpha.cos, j.alpha.sin, j.d, l.mass, l.com[0], l.com[1], l.com[2]];
        head.into_iter().chain(l.inertia.into_iter().flatten())
    });
    for (i, v) in values.enumerate().take(6 * LINK_VALUES) {
        // SAFETY: i < 6 * LINK_VALUES, which the caller provides for writing;
        // `write` does not read the (possibly uninitialised) old value.
        unsafe { out.add(i).write(v) };
    }
    0
}

/// Calls `f` on row `k` of every input and row `k` of the output, for each
/// `k < n`: `n` rows of `IN` doubles each for every input, `n` rows of `OUT`
/// doubles for the output; nothing is read or written if `n == 0`.
///
/// # Safety
/// For `n > 0`: each pointer non-null and aligned for `f64`; each input valid
/// for reading `IN * n` and `out` for writing `OUT * n` initialised doubles;
/// `out` overlapping no input; nothing else writing to any of them (or
/// reading `out`) during the call.
unsafe fn for_each_row<const K: usize, const IN: usize, const OUT: usize>(
    n: usize,
    inputs: [*const f64; K],
    out: *mut f64,
    mut f: impl FnMut([&[f64; IN]; K], &mut [f64; OUT]),
) {
    if n == 0 {
        return;
    }
    // SAFETY: as the caller promises, n > 0; [f64; N] has the alignment of f64.
    let (inputs, out) = unsafe {
        (
            inputs.map(|p| std::slice::from_raw_parts(p.cast::<[f64; IN]>(), n)),
            std::slice::from_raw_parts_mut(out.cast::<[f64; OUT]>(), n),
        )
    };
    for (k, out) in out.iter_mut().enumerate() {
        f(inputs.map(|rows| &rows[k]), out);
    }
}

/// `tau[k] = inverse_dynamics(q[k], qd[k], qdd[k], wrench[k])` for `k < n` by the
/// generated code (folded parameters, optimal frames). Rows of 6 doubles; nothing
/// is read or written if `n == 0`.
///
/// # Safety
/// For `n > 0`, as for [`for_each_row`] with rows of 6 doubles in and out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn symdyn_puma560_inverse_dynamics(
    n: usize,
    q: *const f64,
    qd: *const f64,
    qdd: *const f64,
    wrench: *const f64,
    tau: *mut f64,
) {
    // SAFETY: forwarded from the caller.
    unsafe {
        for_each_row::<4, 6, 6>(n, [q, qd, qdd, wrench], tau, |[q, qd, qdd, w], tau| {
            *tau = folded::inverse_dynamics(q, qd, qdd, w).into();
        })
    }
}

/// `tau[k] = inverse_dynamics_without_wrench(q[k], qd[k], qdd[k])` for `k < n`
/// by the generated code (as [`symdyn_puma560_inverse_dynamics`], the tool
/// free). Rows of 6 doubles; nothing is read or written if `n == 0`.
///
/// # Safety
/// For `n > 0`, as for [`for_each_row`] with rows of 6 doubles in and out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn symdyn_puma560_inverse_dynamics_without_wrench(
    n: usize,
    q: *const f64,
    qd: *const f64,
    qdd: *const f64,
    tau: *mut f64,
) {
    // SAFETY: forwarded from the caller.
    unsafe {
        for_each_row::<3, 6, 6>(n, [q, qd, qdd], tau, |[q, qd, qdd], tau| {
            *tau = folded::inverse_dynamics_without_wrench(q, qd, qdd).into();
        })
    }
}

/// As [`symdyn_puma560_inverse_dynamics`], by the generic Luh recursion on
/// `f64` (robots/puma560.yaml in its own frames). Returns 0; 1 if the file
/// cannot be read (then nothing is written).
///
/// # Safety
/// For `n > 0`, as for [`for_each_row`] with rows of 6 doubles in and out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn symdyn_puma560_generic_luh(
    n: usize,
    q: *const f64,
    qd: *const f64,
    qdd: *const f64,
    wrench: *const f64,
    tau: *mut f64,
) -> i32 {
    let Some(model) = model() else { return 1 };
    // SAFETY: forwarded from the caller.
    unsafe {
        for_each_row::<4, 6, 6>(n, [q, qd, qdd, wrench], tau, |[q, qd, qdd, w], tau| {
            let t = luh::inverse_dynamics(model, q, qd, qdd, Some(&Wrench::from_array(*w)));
            tau.copy_from_slice(&t);
        })
    }
    0
}

/// Values per state written by [`symdyn_puma560_forward_kinematics`]: the
/// rotation (9, column by column) and the position (3).
pub const POSE_VALUES: usize = 12;

/// Values per state written by [`symdyn_puma560_mass_matrix`]: M, 6 x 6.
pub const MASS_MATRIX_VALUES: usize = 36;

/// `pose[k] = forward_kinematics(q[k])` for `k < n` by the generated code:
/// rows of 6 doubles in, of [`POSE_VALUES`] out (the tool frame's rotation in
/// the world, column by column, that is its x, y and z axes, then the tool
/// point); nothing is read or written if `n == 0`.
///
/// # Safety
/// For `n > 0`, as for [`for_each_row`] with rows of 6 doubles in and 12 out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn symdyn_puma560_forward_kinematics(n: usize, q: *const f64, pose: *mut f64) {
    // SAFETY: forwarded from the caller.
    unsafe {
        for_each_row::<1, 6, POSE_VALUES>(n, [q], pose, |[q], pose| {
            let p = folded::forward_kinematics(q);
            pose[..9].copy_from_slice(p.rotation.as_slice());
            pose[9..].copy_from_slice(p.position.as_slice());
        })
    }
}

/// `m[k] = mass_matrix(q[k])` for `k < n` by the generated code: rows of 6
/// doubles in, of [`MASS_MATRIX_VALUES`] out (the whole symmetric matrix,
/// column by column); nothing is read or written if `n == 0`.
///
/// # Safety
/// For `n > 0`, as for [`for_each_row`] with rows of 6 doubles in and 36 out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn symdyn_puma560_mass_matrix(n: usize, q: *const f64, m: *mut f64) {
    // SAFETY: forwarded from the caller.
    unsafe {
        for_each_row::<1, 6, MASS_MATRIX_VALUES>(n, [q], m, |[q], m| {
            m.copy_from_slice(folded::mass_matrix(q).as_slice());
        })
    }
}

/// Values per state of a Jacobian (6 x 6, column by column: linear velocity of
/// the tool point over angular, world coordinates).
pub const JACOBIAN_VALUES: usize = 36;

/// `j[k] = jacobian(q[k])` for `k < n` by the generated code: rows of 6
/// doubles in, of [`JACOBIAN_VALUES`] out; nothing is read or written if
/// `n == 0`.
///
/// # Safety
/// For `n > 0`, as for [`for_each_row`] with rows of 6 doubles in and 36 out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn symdyn_puma560_jacobian(n: usize, q: *const f64, j: *mut f64) {
    // SAFETY: forwarded from the caller.
    unsafe {
        for_each_row::<1, 6, JACOBIAN_VALUES>(n, [q], j, |[q], j| {
            j.copy_from_slice(folded::jacobian(q).as_slice());
        })
    }
}

/// `v[k] = tip_velocity(q[k], qd[k])` for `k < n` by the generated code (the
/// tool point's linear velocity, then the angular velocity, world
/// coordinates): rows of 6 doubles; nothing is read or written if `n == 0`.
///
/// # Safety
/// For `n > 0`, as for [`for_each_row`] with rows of 6 doubles in and out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn symdyn_puma560_tip_velocity(n: usize, q: *const f64, qd: *const f64, v: *mut f64) {
    // SAFETY: forwarded from the caller.
    unsafe {
        for_each_row::<2, 6, 6>(n, [q, qd], v, |[q, qd], v| {
            v.copy_from_slice(folded::tip_velocity(q, qd).as_slice());
        })
    }
}

/// `a[k] = jdot_qdot(q[k], qd[k])` for `k < n` by the generated code (the
/// tool point's classical acceleration at zero joint acceleration, then the
/// angular one, world coordinates): rows of 6 doubles; nothing is read or
/// written if `n == 0`.
///
/// # Safety
/// For `n > 0`, as for [`for_each_row`] with rows of 6 doubles in and out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn symdyn_puma560_jdot_qdot(n: usize, q: *const f64, qd: *const f64, a: *mut f64) {
    // SAFETY: forwarded from the caller.
    unsafe {
        for_each_row::<2, 6, 6>(n, [q, qd], a, |[q, qd], a| {
            a.copy_from_slice(folded::jdot_qdot(q, qd).as_slice());
        })
    }
}

/// `out[k] = [sin q[k], cos q[k]]` (6 sines, then 6 cosines) for `k < n` by
/// the generated module's batched `sin_cos`, which its functions call for the
/// joint angles: for scale beside the C library's `sin` and `cos`. Rows of 6
/// doubles in, 12 out; nothing is read or written if `n == 0`.
///
/// # Safety
/// For `n > 0`, as for [`for_each_row`] with rows of 6 doubles in and 12 out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn symdyn_puma560_sin_cos(n: usize, q: *const f64, out: *mut f64) {
    // SAFETY: forwarded from the caller.
    unsafe {
        for_each_row::<1, 6, 12>(n, [q], out, |[q], out| {
            let (s, c) = folded::sin_cos(*q);
            out[..6].copy_from_slice(&s);
            out[6..].copy_from_slice(&c);
        })
    }
}

/// Writes the operation counts of one generated function, `mul, add, neg,
/// div, sqrt, trig` (its `OpCounts`, as emitted), into `out[0 .. 6]`:
/// `which` 0 is `forward_kinematics`, 1 `inverse_dynamics` (with its wrench),
/// 2 `mass_matrix`, 3 `jacobian`, 4 `tip_velocity`, 5 `jdot_qdot`. Returns 0;
/// 1 for any other `which` (nothing is written).
///
/// # Safety
/// `out` must be non-null, aligned for `usize` and valid for writing 6 values
/// (it may be uninitialised), and nothing else may access them during the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn symdyn_puma560_op_counts(which: u32, out: *mut usize) -> i32 {
    let c = match which {
        0 => folded::FORWARD_KINEMATICS_COUNTS,
        1 => folded::INVERSE_DYNAMICS_COUNTS,
        2 => folded::MASS_MATRIX_COUNTS,
        3 => folded::JACOBIAN_COUNTS,
        4 => folded::TIP_VELOCITY_COUNTS,
        5 => folded::JDOT_QDOT_COUNTS,
        _ => return 1,
    };
    for (i, v) in [c.mul, c.add, c.neg, c.div, c.sqrt, c.trig].into_iter().enumerate() {
        // SAFETY: i < 6, which the caller provides for writing.
        unsafe { out.add(i).write(v) };
    }
    0
}
