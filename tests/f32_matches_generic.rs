//! The `f32` modules (crate `symdyn-generated`, `Builder::scalar(ScalarType::F32)`)
//! against the generic `f64` recursion, for the PUMA 560, the Stanford arm,
//! the Panda and the URDF arms of robots/urdf/, on 1,000 random states each:
//! every function's error is within `n u` of the scale of its terms (`n` its
//! operation count, `u = 2^-24`; the scales and the argument are in
//! generated/examples/common/f32_accuracy.rs and docs/f32.md). The `_trig`
//! functions given the module's own `sin_cos` return exactly what the
//! normal functions return.

#[path = "../generated/examples/common/f32_accuracy.rs"]
#[allow(dead_code)] // the table's medians are the example's
mod accuracy;

#[test]
fn f32_modules_are_within_the_rounding_bound_of_the_generic_recursion() {
    for (robot, rows) in accuracy::all(1000) {
        for row in rows {
            let bound = row.ops as f64 * accuracy::U;
            assert!(
                row.max() <= bound,
                "{robot} {}: error {:e} of the scale exceeds n u = {} u = {bound:e}",
                row.function,
                row.max(),
                row.ops
            );
            // Not vacuous: the f32 code differs from the f64 reference.
            assert!(row.max() > 0.0, "{robot} {}: no rounding at all", row.function);
        }
    }
}

#[test]
fn f32_trig_functions_equal_the_normal_ones_given_the_modules_sin_cos() {
    use symdyn_generated::f32::puma560 as g;
    let robot = accuracy::load("robots/puma560.yaml", None);
    for state in accuracy::states(&robot, 100) {
        let q: [f32; 6] = state.0.clone().try_into().unwrap();
        let qd: [f32; 6] = state.1.clone().try_into().unwrap();
        let qdd: [f32; 6] = state.2.clone().try_into().unwrap();
        let (s, c) = g::sin_cos(q);
        assert_eq!(
            g::inverse_dynamics_trig(&s, &c, &q, &qd, &qdd, &state.3),
            g::inverse_dynamics(&q, &qd, &qdd, &state.3)
        );
        assert_eq!(g::mass_matrix_trig(&s, &c, &q), g::mass_matrix(&q));
        assert_eq!(g::jacobian_trig(&s, &c, &q), g::jacobian(&q));
    }
}

/// The runtime-parameter `f32` module with its default parameters computes
/// what the folded one computes, to rounding (the constants enter as `f32`
/// fields instead of literals, the same operations but the folded zeros).
#[test]
fn f32_runtime_parameters_match_the_folded_module() {
    use symdyn_generated::f32::puma560 as folded;
    use symdyn_generated::f32_runtime::puma560 as runtime;
    let robot = accuracy::load("robots/puma560.yaml", None);
    let model = accuracy::model(&robot);
    let params = runtime::Params::default();
    for state in accuracy::states(&robot, 200) {
        let q: [f32; 6] = state.0.clone().try_into().unwrap();
        let qd: [f32; 6] = state.1.clone().try_into().unwrap();
        let qdd: [f32; 6] = state.2.clone().try_into().unwrap();
        let r = accuracy::reference(&model, &state);
        let tau = |t: nalgebra::SVector<f32, 6>| t.iter().map(|&x| f64::from(x)).collect::<Vec<f64>>();
        let bound = ops!(runtime::INVERSE_DYNAMICS_COUNTS) as f64 * accuracy::U;
        let (e, _) = accuracy::error(
            &tau(runtime::inverse_dynamics(&q, &qd, &qdd, &state.3, &params)),
            &r.tau,
            r.scales[4],
        );
        assert!(e <= bound, "runtime inverse_dynamics: {e:e} > {bound:e}");
        let (e, _) = accuracy::error(
            &tau(folded::inverse_dynamics(&q, &qd, &qdd, &state.3)),
            &r.tau,
            r.scales[4],
        );
        assert!(e <= bound, "folded inverse_dynamics: {e:e} > {bound:e}");
        let m = accuracy::rows(&runtime::mass_matrix(&q, &params));
        let bound = ops!(runtime::MASS_MATRIX_COUNTS) as f64 * accuracy::U;
        let (e, _) = accuracy::error(&m, &r.mass_matrix, r.scales[5]);
        assert!(e <= bound, "runtime mass_matrix: {e:e} > {bound:e}");
    }
}
