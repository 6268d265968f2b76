//! The closed-loop simulation (`symdyn::simulate`) with a pair's GENERATED
//! controller in the loop, and model errors through the generated code's
//! runtime parameters.
//!
//! The chapter 5 scenarios with +-10 % models (CONTROL.md 6.3) run twice on
//! the same (generic) plant: with the generic law on the pair's models, their
//! masses and inertias scaled by the scenario's `model_error`
//! (`simulate::generic_controller`), and with the controller generated with
//! `params: runtime` (`symdyn_generated::pairs_runtime`), the same scaling
//! applied to its `master::Params` and `slave::Params` (every `*_mass` and
//! `*_inertia_*` field). The two traces agree to 1e-9 of their largest value;
//! the generated controller with the file's parameters (exact models) gives a
//! visibly different trace, so the parameters are what carries the error.

use symdyn::ScenarioSpec;
use symdyn::simulate::{Controller, Plant, Run, generic_controller, simulate, simulate_with};
use symdyn_generated::pairs_runtime::{planar2_isomorphic, planar2_task};

fn scenario(name: &str) -> ScenarioSpec {
    let path = format!("{}/robots/scenarios/{name}.yaml", env!("CARGO_MANIFEST_DIR"));
    ScenarioSpec::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// A generated module's `Params` with its masses and inertias times `factor`.
macro_rules! scaled {
    ($params:ty, $factor:expr) => {{
        let mut values = <$params>::default().to_array();
        let mut scaled = 0;
        for (v, name) in values.iter_mut().zip(<$params>::NAMES) {
            if name.ends_with("_mass") || name.contains("_inertia_") {
                *v *= $factor;
                scaled += 1;
            }
        }
        assert!(scaled > 0, "no mass or inertia among {:?}", <$params>::NAMES);
        <$params>::from_array(values)
    }};
}

/// The runtime-parameter pair module's controller, its models scaled by
/// `(master, slave)`.
macro_rules! generated {
    ($module:ident, $master:expr, $slave:expr) => {
        symdyn::generated_controller!(
            $module,
            $module::Gains::FILE,
            scaled!($module::master::Params, $master),
            scaled!($module::slave::Params, $slave)
        )
    };
}

/// The largest difference of two traces over the largest value of the first.
fn relative_difference(a: &Run, b: &Run) -> f64 {
    assert_eq!(a.columns, b.columns);
    assert_eq!(a.rows.len(), b.rows.len());
    let size = a.rows.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let d = a
        .rows
        .iter()
        .flatten()
        .zip(b.rows.iter().flatten())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    d / size
}

fn run(spec: &ScenarioSpec, controller: &mut Controller) -> Run {
    let run = simulate_with(spec, Plant::generic(spec), controller, &mut |_, _| {}).expect("runs");
    assert!(run.stopped.is_none(), "{:?}", run.stopped);
    run
}

fn check(name: &str, with_error: Box<Controller<'static>>, exact: Box<Controller<'static>>) {
    let spec = scenario(name);
    let (fm, fs) = (spec.model_error.master, spec.model_error.slave);
    assert!(
        fm != 1.0 && fs != 1.0,
        "{name}: expected a scenario with model errors, got {fm} / {fs}"
    );
    let mut generic = generic_controller(&spec);
    let reference = simulate(&spec, &mut generic, &mut |_, _| {}).expect("runs");
    let (mut with_error, mut exact) = (with_error, exact);
    let d = relative_difference(&reference, &run(&spec, &mut *with_error));
    assert!(
        d < 1e-9,
        "{name}: generated (runtime parameters scaled) and generic traces differ by {d:e}"
    );
    let e = relative_difference(&reference, &run(&spec, &mut *exact));
    assert!(
        e > 1e-4,
        "{name}: the exact-model controller is as close as {e:e}: the error is not in the loop"
    );
}

#[test]
fn task_law_model_errors_through_runtime_parameters() {
    for name in ["ch5_task_error_m1", "ch5_task_error_m0"] {
        let spec = scenario(name);
        let (m, s) = (spec.model_error.master, spec.model_error.slave);
        check(name, generated!(planar2_task, m, s), generated!(planar2_task, 1.0, 1.0));
    }
}

#[test]
fn isomorphic_law_model_errors_through_runtime_parameters() {
    let spec = scenario("ch5_isomorphic_error_m1");
    let (m, s) = (spec.model_error.master, spec.model_error.slave);
    check(
        "ch5_isomorphic_error_m1",
        generated!(planar2_isomorphic, m, s),
        generated!(planar2_isomorphic, 1.0, 1.0),
    );
}
