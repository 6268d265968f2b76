//! Issue 17, item 4: the generated code never panics and never allocates.
//! Every generated function of every robot module (folded, runtime, thesis
//! frames and general mode, from crate `symdyn-generated`; the regressor and
//! the base parameters' values where a module has them: not general mode), every pair
//! controller (folded and runtime) with its arms' modules, the fused,
//! four-lane, `_trig` and `f32` functions (issue 16), and the shared
//! numeric solves and `sin_cos`, run on NaN, infinite, huge (1e300) and
//! subnormal inputs (every input so, and one input so among ordinary ones;
//! the parameters, gains, targets and damping too) under a counting global
//! allocator: no call panics (the outputs may be NaN) and no call
//! allocates. The text of the emitted code is scanned for `unwrap`,
//! `panic!`, `unsafe`, heap types and fallible indexing by
//! `emit::tests::emitted_code_cannot_panic_allocate_or_be_unsafe` (codegen).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::hint::black_box;
use std::panic::{AssertUnwindSafe, catch_unwind};

use nalgebra::{Matrix3, Vector3, Vector6};
use symdyn_generated::{fma, fma_always, folded, general, pairs, pairs_fma_always, pairs_runtime, runtime, thesis};
use symdyn_test_support::{robot_files, workspace_root};

/// The system allocator, counting this thread's allocations.
struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    let _ = ALLOCATIONS.try_with(|a| a.set(a.get() + 1));
}

// SAFETY: every method forwards to `System` with the caller's arguments,
// which meet `GlobalAlloc`'s contract; counting touches only a const-initialized
// thread-local `Cell` (no allocation, no destructor).
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: as above.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: as above.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: as above.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as above.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// The inputs: NaN, infinities, huge, subnormal, signed zeros and one.
const VALUES: [f64; 11] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e300,
    -1e300,
    5e-324,
    -2.2e-308,
    f64::MAX,
    0.0,
    -0.0,
    1.0,
];

/// Every entry `v` (`one == None`), or only entry `one` (modulo the length)
/// among ordinary values.
fn fill<const N: usize>(v: f64, one: Option<usize>) -> [f64; N] {
    std::array::from_fn(|k| match one {
        None => v,
        Some(j) if k == j % N.max(1) => v,
        Some(_) => 0.3 + 0.1 * k as f64,
    })
}

/// Calls so far, and failures.
#[derive(Default)]
struct Tally {
    calls: usize,
    failures: Vec<String>,
}

impl Tally {
    /// Runs `f` once: a panic or an allocation is a failure, named by `what`.
    fn check<R>(&mut self, what: impl Fn() -> String, f: impl FnOnce() -> R) {
        self.calls += 1;
        let before = allocations();
        let result = catch_unwind(AssertUnwindSafe(f));
        let allocated = allocations() - before;
        match result {
            Ok(r) => {
                black_box(r);
                if allocated != 0 && self.failures.len() < 20 {
                    self.failures.push(format!("{}: {allocated} allocations", what()));
                }
            }
            Err(_) if self.failures.len() < 20 => self.failures.push(format!("{}: panicked", what())),
            Err(_) => {}
        }
    }

    fn assert_clean(&self, what: &str) {
        assert!(
            self.failures.is_empty(),
            "{what}: {} of {} calls failed, first ones: {:#?}",
            self.failures.len(),
            self.calls,
            self.failures
        );
    }
}

/// Every function of one robot module on every input, `$params` (a
/// function of the input value) last where the module takes `Params`. (The
/// `{ let _ = $params; &p }` only makes the optional argument a repetition
/// of `$params`; it passes `&p`.)
macro_rules! robot_module {
    ($tally:expr, $m:path, $label:expr $(, $params:expr)?) => {{
        use $m as g;
        let tally: &mut Tally = $tally;
        for v in VALUES {
            for one in [None, Some(0), Some(g::DOF - 1)] {
                $(let p = $params(v);)?
                let q: [f64; g::DOF] = fill(v, one);
                let w: [f64; 6] = fill(v, one);
                let what = |f: &'static str| move || format!("{} {f} at {v:e} ({one:?})", $label);
                tally.check(what("forward_kinematics"), || g::forward_kinematics(&q $(, { let _ = $params; &p })?));
                tally.check(what("jacobian"), || g::jacobian(&q $(, { let _ = $params; &p })?));
                tally.check(what("tip_velocity"), || g::tip_velocity(&q, &q $(, { let _ = $params; &p })?));
                tally.check(what("jdot_qdot"), || g::jdot_qdot(&q, &q $(, { let _ = $params; &p })?));
                tally.check(what("inverse_dynamics"), || g::inverse_dynamics(&q, &q, &q, &w $(, { let _ = $params; &p })?));
                tally.check(what("inverse_dynamics_without_wrench"), || g::inverse_dynamics_without_wrench(&q, &q, &q $(, { let _ = $params; &p })?));
                tally.check(what("mass_matrix"), || g::mass_matrix(&q $(, { let _ = $params; &p })?));
                tally.check(what("unified"), || g::unified(&q, &q, &q, &w $(, { let _ = $params; &p })?));
                let target = g::Target {
                    position: Vector3::from(fill::<3>(v, one)),
                    rotation: Matrix3::from_fn(|r, c| if one.is_none() || r == c { v } else { 0.0 }),
                    velocity: Vector6::from(w),
                    acceleration: Vector6::from(w),
                };
                let gains = g::Gains { k1: w, k2: w };
                tally.check(what("rac"), || g::rac(&q, &q, &w, &target, &gains $(, { let _ = $params; &p })?));
                let damping = g::Damping { w0: v, k0: v };
                tally.check(what("rac_with_damping"), || {
                    g::rac_with_damping(&q, &q, &w, &target, &gains, &damping $(, { let _ = $params; &p })?)
                });
            }
        }
    }};
}

/// The identification regressor and the base parameters' values of one
/// module (folded and runtime modes; general mode has none), as
/// [`robot_module`].
macro_rules! regressor_module {
    ($tally:expr, $m:path, $label:expr $(, $params:expr)?) => {{
        use $m as g;
        let tally: &mut Tally = $tally;
        for v in VALUES {
            for one in [None, Some(0), Some(g::DOF - 1)] {
                $(let p = $params(v);)?
                let q: [f64; g::DOF] = fill(v, one);
                let what = |f: &'static str| move || format!("{} {f} at {v:e} ({one:?})", $label);
                tally.check(what("regressor"), || g::regressor(&q, &q, &q $(, { let _ = $params; &p })?));
                tally.check(what("base_parameter_values"), || g::base_parameter_values($({ let _ = $params; &p })?));
            }
        }
    }};
}

/// The four-lane functions of one module (issue 16), every lane so, or one
/// input's first lane so among ordinary values.
macro_rules! lane_module {
    ($tally:expr, $m:path, $label:expr) => {{
        use $m as g;
        let tally: &mut Tally = $tally;
        for v in VALUES {
            for one in [None, Some(0), Some(g::DOF - 1)] {
                let lanes = |x: [f64; g::DOF]| -> [[f64; 4]; g::DOF] {
                    std::array::from_fn(|i| std::array::from_fn(|k| if k == 0 || one.is_none() { x[i] } else { 0.2 }))
                };
                let q = lanes(fill(v, one));
                let w6: [f64; 6] = fill(v, one);
                let w: [[f64; 4]; 6] = std::array::from_fn(|i| [w6[i]; 4]);
                let what = |f: &'static str| move || format!("{} {f} at {v:e} ({one:?})", $label);
                tally.check(what("forward_kinematics_x4"), || g::forward_kinematics_x4(&q));
                tally.check(what("jacobian_x4"), || g::jacobian_x4(&q));
                tally.check(what("tip_velocity_x4"), || g::tip_velocity_x4(&q, &q));
                tally.check(what("jdot_qdot_x4"), || g::jdot_qdot_x4(&q, &q));
                tally.check(what("inverse_dynamics_x4"), || g::inverse_dynamics_x4(&q, &q, &q, &w));
                tally.check(what("mass_matrix_x4"), || g::mass_matrix_x4(&q));
                tally.check(what("unified_x4"), || g::unified_x4(&q, &q, &q, &w));
            }
        }
    }};
}

/// The `_trig` functions of one module (issue 16 item 4), `sin_q`, `cos_q`
/// and `q` every entry so, or one entry so among ordinary values.
macro_rules! trig_module {
    ($tally:expr, $m:path, $label:expr $(, $params:expr)?) => {{
        use $m as g;
        let tally: &mut Tally = $tally;
        for v in VALUES {
            for one in [None, Some(0), Some(g::DOF - 1)] {
                $(let p = $params(v);)?
                let q: [f64; g::DOF] = fill(v, one);
                let w: [f64; 6] = fill(v, one);
                let (s, c) = (q, q);
                let what = |f: &'static str| move || format!("{} {f} at {v:e} ({one:?})", $label);
                tally.check(what("forward_kinematics_trig"), || g::forward_kinematics_trig(&s, &c, &q $(, { let _ = $params; &p })?));
                tally.check(what("jacobian_trig"), || g::jacobian_trig(&s, &c, &q $(, { let _ = $params; &p })?));
                tally.check(what("tip_velocity_trig"), || g::tip_velocity_trig(&s, &c, &q, &q $(, { let _ = $params; &p })?));
                tally.check(what("jdot_qdot_trig"), || g::jdot_qdot_trig(&s, &c, &q, &q $(, { let _ = $params; &p })?));
                tally.check(what("inverse_dynamics_trig"), || g::inverse_dynamics_trig(&s, &c, &q, &q, &q, &w $(, { let _ = $params; &p })?));
                tally.check(what("mass_matrix_trig"), || g::mass_matrix_trig(&s, &c, &q $(, { let _ = $params; &p })?));
                tally.check(what("unified_trig"), || g::unified_trig(&s, &c, &q, &q, &q, &w $(, { let _ = $params; &p })?));
                let target = g::Target {
                    position: Vector3::from(fill::<3>(v, one)),
                    rotation: Matrix3::from_fn(|r, c| if one.is_none() || r == c { v } else { 0.0 }),
                    velocity: Vector6::from(w),
                    acceleration: Vector6::from(w),
                };
                let gains = g::Gains { k1: w, k2: w };
                tally.check(what("rac_trig"), || g::rac_trig(&s, &c, &q, &q, &w, &target, &gains $(, { let _ = $params; &p })?));
                let damping = g::Damping { w0: v, k0: v };
                tally.check(what("rac_with_damping_trig"), || {
                    g::rac_with_damping_trig(&s, &c, &q, &q, &w, &target, &gains, &damping $(, { let _ = $params; &p })?)
                });
            }
        }
    }};
}

/// The `_trig` functions and the normal ones of the PUMA 560 and the
/// Stanford arm built with `trig_inputs`, folded and runtime.
#[test]
fn trig_input_functions_on_extreme_inputs_neither_panic_nor_allocate() {
    use symdyn_generated::{trig, trig_runtime};
    let mut tally = Tally::default();
    trig_module!(&mut tally, trig::puma560, "puma560 trig");
    trig_module!(&mut tally, trig::stanford, "stanford trig");
    trig_module!(&mut tally, trig_runtime::puma560, "puma560 trig_runtime", |v: f64| {
        trig_runtime::puma560::Params::from_array([v; trig_runtime::puma560::Params::LEN])
    });
    trig_module!(&mut tally, trig_runtime::stanford, "stanford trig_runtime", |v: f64| {
        trig_runtime::stanford::Params::from_array([v; trig_runtime::stanford::Params::LEN])
    });
    robot_module!(&mut tally, trig::puma560, "puma560 trig (normal functions)");
    robot_module!(&mut tally, trig::stanford, "stanford trig (normal functions)");
    tally.assert_clean("trig-input functions");
    assert!(tally.calls > 1000, "{} calls", tally.calls);
}

/// Every function of one `f32` module (with its `_trig` forms where it has
/// them), as [`robot_module`] with the values in `f32` (1e300 overflows to
/// infinity; the smallest `f32` subnormal added).
macro_rules! f32_module {
    ($tally:expr, $m:path, $label:expr $(, $params:expr)?) => {{
        use $m as g;
        let tally: &mut Tally = $tally;
        let values = VALUES.map(|v| v as f32);
        for v in values.into_iter().chain([f32::from_bits(1)]) {
            for one in [None, Some(0), Some(g::DOF - 1)] {
                $(let p = $params(v);)?
                let q: [f32; g::DOF] = fill(f64::from(v), one).map(|x| x as f32);
                let w: [f32; 6] = fill(f64::from(v), one).map(|x| x as f32);
                let what = |f: &'static str| move || format!("{} {f} at {v:e} ({one:?})", $label);
                tally.check(what("forward_kinematics"), || g::forward_kinematics(&q $(, { let _ = $params; &p })?));
                tally.check(what("jacobian"), || g::jacobian(&q $(, { let _ = $params; &p })?));
                tally.check(what("tip_velocity"), || g::tip_velocity(&q, &q $(, { let _ = $params; &p })?));
                tally.check(what("jdot_qdot"), || g::jdot_qdot(&q, &q $(, { let _ = $params; &p })?));
                tally.check(what("inverse_dynamics"), || g::inverse_dynamics(&q, &q, &q, &w $(, { let _ = $params; &p })?));
                tally.check(what("inverse_dynamics_without_wrench"), || g::inverse_dynamics_without_wrench(&q, &q, &q $(, { let _ = $params; &p })?));
                tally.check(what("mass_matrix"), || g::mass_matrix(&q $(, { let _ = $params; &p })?));
                tally.check(what("unified"), || g::unified(&q, &q, &q, &w $(, { let _ = $params; &p })?));
                tally.check(what("sin_cos"), || g::sin_cos(q));
                let target = g::Target {
                    position: Vector3::from(fill::<3>(f64::from(v), one).map(|x| x as f32)),
                    rotation: Matrix3::from_fn(|r, c| if one.is_none() || r == c { v } else { 0.0 }),
                    velocity: Vector6::from(w),
                    acceleration: Vector6::from(w),
                };
                let gains = g::Gains { k1: w, k2: w };
                tally.check(what("rac"), || g::rac(&q, &q, &w, &target, &gains $(, { let _ = $params; &p })?));
                let damping = g::Damping { w0: v, k0: v };
                tally.check(what("rac_with_damping"), || {
                    g::rac_with_damping(&q, &q, &w, &target, &gains, &damping $(, { let _ = $params; &p })?)
                });
            }
        }
    }};
}

/// The `_trig` functions of one folded `f32` module, as [`f32_module`].
macro_rules! f32_trig_module {
    ($tally:expr, $m:path, $label:expr) => {{
        use $m as g;
        let tally: &mut Tally = $tally;
        for v in VALUES.map(|v| v as f32) {
            for one in [None, Some(0), Some(g::DOF - 1)] {
                let q: [f32; g::DOF] = fill(f64::from(v), one).map(|x| x as f32);
                let w: [f32; 6] = fill(f64::from(v), one).map(|x| x as f32);
                let what = |f: &'static str| move || format!("{} {f} at {v:e} ({one:?})", $label);
                tally.check(what("forward_kinematics_trig"), || {
                    g::forward_kinematics_trig(&q, &q, &q)
                });
                tally.check(what("inverse_dynamics_trig"), || {
                    g::inverse_dynamics_trig(&q, &q, &q, &q, &q, &w)
                });
                tally.check(what("mass_matrix_trig"), || g::mass_matrix_trig(&q, &q, &q));
                tally.check(what("unified_trig"), || g::unified_trig(&q, &q, &q, &q, &q, &w));
            }
        }
    }};
}

/// The `f32` modules of `symdyn-generated`: the PUMA 560, the Stanford arm
/// and the Panda (with their `_trig` forms), the PUMA 560 with runtime
/// parameters, the URDF arms.
#[test]
fn f32_functions_on_extreme_inputs_neither_panic_nor_allocate() {
    use symdyn_generated::{f32 as single, f32_runtime, urdf_panda_f32, urdf_ur5_f32, urdf_xarm7_f32};
    let mut tally = Tally::default();
    f32_module!(&mut tally, single::puma560, "puma560 f32");
    f32_module!(&mut tally, single::stanford, "stanford f32");
    f32_module!(&mut tally, single::panda, "panda f32");
    f32_trig_module!(&mut tally, single::puma560, "puma560 f32");
    f32_trig_module!(&mut tally, single::stanford, "stanford f32");
    f32_trig_module!(&mut tally, single::panda, "panda f32");
    f32_module!(&mut tally, f32_runtime::puma560, "puma560 f32_runtime", |v: f32| {
        f32_runtime::puma560::Params::from_array([v; f32_runtime::puma560::Params::LEN])
    });
    f32_module!(&mut tally, urdf_ur5_f32::ur5, "ur5 f32");
    f32_module!(&mut tally, urdf_panda_f32::panda, "panda.urdf f32");
    f32_module!(&mut tally, urdf_xarm7_f32::UF_ROBOT, "xarm7 f32");
    tally.assert_clean("f32 functions");
    assert!(tally.calls > 1000, "{} calls", tally.calls);
}

/// The fused modules (scalar and four-lane) of the PUMA 560 and the Stanford arm.
#[test]
fn fused_and_lane_functions_on_extreme_inputs_neither_panic_nor_allocate() {
    let mut tally = Tally::default();
    robot_module!(&mut tally, fma::puma560, "puma560 fma");
    robot_module!(&mut tally, fma_always::puma560, "puma560 fma_always");
    robot_module!(&mut tally, fma::stanford, "stanford fma");
    robot_module!(&mut tally, fma_always::stanford, "stanford fma_always");
    regressor_module!(&mut tally, fma::puma560, "puma560 fma");
    regressor_module!(&mut tally, fma_always::puma560, "puma560 fma_always");
    regressor_module!(&mut tally, fma::stanford, "stanford fma");
    regressor_module!(&mut tally, fma_always::stanford, "stanford fma_always");
    lane_module!(&mut tally, fma::puma560, "puma560 fma");
    lane_module!(&mut tally, fma_always::puma560, "puma560 fma_always");
    lane_module!(&mut tally, fma::stanford, "stanford fma");
    lane_module!(&mut tally, fma_always::stanford, "stanford fma_always");
    tally.assert_clean("fused and four-lane functions");
    assert!(tally.calls > 1000, "{} calls", tally.calls);
}

/// One robot in every mode of `symdyn-generated`.
macro_rules! robots {
    ($($name:ident),* $(,)?) => {
        #[test]
        fn every_robot_function_on_extreme_inputs_neither_panics_nor_allocates() {
            let mut tally = Tally::default();
            $(
                robot_module!(&mut tally, folded::$name, concat!(stringify!($name), " folded"));
                robot_module!(&mut tally, thesis::$name, concat!(stringify!($name), " thesis"));
                robot_module!(&mut tally, runtime::$name, concat!(stringify!($name), " runtime (defaults)"),
                    |_: f64| runtime::$name::Params::default());
                robot_module!(&mut tally, runtime::$name, concat!(stringify!($name), " runtime"),
                    |v: f64| runtime::$name::Params::from_array([v; runtime::$name::Params::LEN]));
                regressor_module!(&mut tally, folded::$name, concat!(stringify!($name), " folded"));
                regressor_module!(&mut tally, thesis::$name, concat!(stringify!($name), " thesis"));
                regressor_module!(&mut tally, runtime::$name, concat!(stringify!($name), " runtime (defaults)"),
                    |_: f64| runtime::$name::Params::default());
                regressor_module!(&mut tally, runtime::$name, concat!(stringify!($name), " runtime"),
                    |v: f64| runtime::$name::Params::from_array([v; runtime::$name::Params::LEN]));
                robot_module!(&mut tally, general::$name, concat!(stringify!($name), " general"),
                    |v: f64| general::$name::Params::from_array([v; general::$name::Params::LEN]));
            )*
            tally.assert_clean("robot modules");
            eprintln!("{} calls of robot modules", tally.calls);
        }

        /// The list above covers every robot in robots/.
        #[test]
        fn every_robot_is_run() {
            let listed = [$(stringify!($name)),*];
            for file in robot_files() {
                let stem = file.file_stem().unwrap().to_string_lossy().into_owned();
                assert!(listed.contains(&stem.as_str()), "add {stem} to robots! in {}", file!());
            }
        }
    };
}

robots!(
    ch4_master_cartesian_1,
    ch4_master_cartesian_2,
    ch4_master_homogeneous,
    ch4_master_opposite,
    ch4_operator,
    operator2,
    panda,
    planar2,
    planar2_ch5_master,
    planar2_ch5_slave,
    planar2_virtual,
    planar3,
    planar3_bent,
    puma560,
    scara,
    slider1,
    slider1_ch6,
    stanford,
);

/// The arms read from URDF files (robots/urdf/), folded and runtime, their
/// regressors included.
#[test]
fn every_urdf_arm_function_on_extreme_inputs_neither_panics_nor_allocates() {
    use symdyn_generated::{
        urdf_panda, urdf_panda_runtime, urdf_ur5, urdf_ur5_runtime, urdf_xarm7, urdf_xarm7_runtime,
    };
    let mut tally = Tally::default();
    macro_rules! arm {
        ($folded:path, $runtime:path, $label:expr) => {{
            use $runtime as r;
            robot_module!(&mut tally, $folded, concat!($label, " folded"));
            regressor_module!(&mut tally, $folded, concat!($label, " folded"));
            robot_module!(&mut tally, $runtime, concat!($label, " runtime"), |v: f64| {
                r::Params::from_array([v; r::Params::LEN])
            });
            regressor_module!(&mut tally, $runtime, concat!($label, " runtime"), |v: f64| {
                r::Params::from_array([v; r::Params::LEN])
            });
        }};
    }
    arm!(urdf_ur5::ur5, urdf_ur5_runtime::ur5, "ur5.urdf");
    arm!(urdf_panda::panda, urdf_panda_runtime::panda, "panda.urdf");
    arm!(urdf_xarm7::UF_ROBOT, urdf_xarm7_runtime::UF_ROBOT, "xarm7.urdf");
    tally.assert_clean("URDF arm modules");
    assert!(tally.calls > 1000, "{} calls", tally.calls);
}

/// Every pair's controller, folded and runtime, and its arms' modules.
/// Each pair of robots/pairs/ (those marked `fused` also in
/// `pairs_fma_always`, whose controller is fused on every target).
macro_rules! pairs {
    ($($name:ident $($fused:ident)?),* $(,)?) => {
        #[test]
        fn every_pair_controller_on_extreme_inputs_neither_panics_nor_allocates() {
            let mut tally = Tally::default();
            $({
                use pairs::$name as f;
                use pairs_runtime::$name as r;
                for v in VALUES {
                    for one in [None, Some(0), Some(5)] {
                        let what = |how: &'static str| move || format!("{} {how} at {v:e} ({one:?})", stringify!($name));
                        let master = f::ArmSignals::<{ f::MASTER_DOF }> { q: fill(v, one), qd: fill(v, one), qdd: fill(v, one), wrench: fill(v, one) };
                        let slave = f::ArmSignals::<{ f::SLAVE_DOF }> { q: fill(v, one), qd: fill(v, one), qdd: fill(v, one), wrench: fill(v, one) };
                        let damping = f::Damping { w0: v, k0: v };
                        tally.check(what("control"), || f::control(&master, &slave));
                        tally.check(what("control_with_damping"), || f::control_with_damping(&master, &slave, &damping));
                        $({
                            let _ = stringify!($fused);
                            use pairs_fma_always::$name as ff;
                            let master = ff::ArmSignals::<{ ff::MASTER_DOF }> { q: master.q, qd: master.qd, qdd: master.qdd, wrench: master.wrench };
                            let slave = ff::ArmSignals::<{ ff::SLAVE_DOF }> { q: slave.q, qd: slave.qd, qdd: slave.qdd, wrench: slave.wrench };
                            let damping = ff::Damping { w0: v, k0: v };
                            tally.check(what("fused control_with_damping"), || ff::control_with_damping(&master, &slave, &damping));
                        })?
                        let master = r::ArmSignals::<{ r::MASTER_DOF }> { q: master.q, qd: master.qd, qdd: master.qdd, wrench: master.wrench };
                        let slave = r::ArmSignals::<{ r::SLAVE_DOF }> { q: slave.q, qd: slave.qd, qdd: slave.qdd, wrench: slave.wrench };
                        let damping = r::Damping { w0: v, k0: v };
                        let gains = r::Gains::from_array([v; r::Gains::LEN]);
                        let mp = r::master::Params::from_array([v; r::master::Params::LEN]);
                        let sp = r::slave::Params::from_array([v; r::slave::Params::LEN]);
                        tally.check(what("runtime control"), || r::control(&master, &slave, &gains, &mp, &sp));
                        tally.check(what("runtime control_with_damping"), || {
                            r::control_with_damping(&master, &slave, &gains, &mp, &sp, &damping)
                        });
                        let (gains, mp, sp) = (r::Gains::default(), r::master::Params::default(), r::slave::Params::default());
                        tally.check(what("runtime control (defaults)"), || r::control(&master, &slave, &gains, &mp, &sp));
                    }
                }
                robot_module!(&mut tally, f::master, concat!(stringify!($name), " master"));
                robot_module!(&mut tally, f::slave, concat!(stringify!($name), " slave"));
                robot_module!(&mut tally, r::master, concat!(stringify!($name), " runtime master"),
                    |v: f64| r::master::Params::from_array([v; r::master::Params::LEN]));
            })*
            tally.assert_clean("pair modules");
            eprintln!("{} calls of pair modules", tally.calls);
        }

        /// The list above covers every pair in robots/pairs/.
        #[test]
        fn every_pair_is_run() {
            let listed = [$(stringify!($name)),*];
            let dir = workspace_root().join("robots/pairs");
            for entry in std::fs::read_dir(&dir).unwrap() {
                let path = entry.unwrap().path();
                if path.extension().is_some_and(|e| e == "yaml") {
                    let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
                    assert!(listed.contains(&stem.as_str()), "add {stem} to pairs! in {}", file!());
                }
            }
        }
    };
}

pairs!(
    ch6_force_reflecting_servo,
    ch6_force_reflection fused,
    ch6_kappa_0,
    ch6_kappa_0_5,
    ch6_kappa_0_8,
    ch6_position_servo,
    planar2_intervenient_no_acceleration,
    planar2_isomorphic,
    planar2_task fused,
    planar2_virtual,
    planar2_virtual_no_acceleration,
    planar2_virtual_no_force,
    planar3_operator fused,
    puma560_stanford fused,
    slider1_force_reflecting_servo,
    slider1_force_reflection,
    slider1_general,
    slider1_ideal_iii,
    slider1_intervenient,
    slider1_kappa,
    slider1_no_acceleration,
    slider1_no_force,
    slider1_position_servo,
);

/// The numeric solves every module shares (`common`), and `sin_cos`, at
/// the sizes in use (1 to 7 unknowns, 1 to 6 equations, square or not).
#[test]
fn the_shared_solves_and_sin_cos_neither_panic_nor_allocate() {
    use folded::common::{Damping, sin_cos, solve, solve_block, solve_blocks};
    let mut tally = Tally::default();
    macro_rules! sizes {
        ($(($m:literal, $n:literal)),*) => {$(
            for v in VALUES {
                for one in [None, Some(0), Some(3)] {
                    let what = |f: &'static str| move || format!("{f}::<{}, {}> at {v:e} ({one:?})", $m, $n);
                    let rows: [[f64; $n]; $m] = std::array::from_fn(|r| fill(v, one.map(|k| k + r)));
                    let b: [f64; $m] = fill(v, one);
                    for damping in [Damping { w0: v, k0: v }, Damping::DEFAULT, Damping::NONE] {
                        tally.check(what("solve"), || solve::<$m, $n>(&rows, &b, &damping));
                    }
                    let square: [[f64; $n]; $n] = std::array::from_fn(|r| fill(v, one.map(|k| k + r)));
                    let x: [f64; $n] = fill(v, one);
                    tally.check(what("solve_block"), || solve_block::<$n>(&square, &x));
                    tally.check(what("solve_blocks"), || solve_blocks::<$n>(x, v, &square, &x, &Damping { w0: v, k0: v }));
                    tally.check(what("sin_cos"), || sin_cos::<$n>(x));
                }
            }
        )*};
    }
    sizes!((1, 1), (2, 2), (3, 2), (2, 3), (3, 3), (6, 6), (6, 7), (1, 6), (6, 1));
    tally.assert_clean("shared solves");
}

/// The counter counts (so that zero means none).
#[test]
fn the_counting_allocator_counts() {
    let before = allocations();
    black_box(vec![1.0f64; 4]);
    assert_eq!(allocations() - before, 1);
}
