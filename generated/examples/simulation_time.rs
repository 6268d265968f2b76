//! How long a closed-loop simulation takes (`symdyn::simulate`): with the
//! pair's generated controller and the arms' generated dynamics (`unified`
//! of each robot's module) as the plant, against the generic law and the
//! generic recursions, side by side: the chapter 5 scenario (2-DOF arms and
//! the operator's 2-DOF arm, 2 s at 10 ms with 10 RK4 substeps) and the
//! 6-DOF pair (PUMA 560 master, Stanford slave, 2 s at 1 kHz with 4
//! substeps).
//!
//! ```text
//! cargo run --release -p symdyn-generated --example simulation_time [RUNS] [SCENARIO]
//! ```
//!
//! Each run is timed on its own (the scenario loaded once, outside the
//! timing); the median of RUNS (default 15) runs is printed, generated and
//! generic interleaved. The two are first checked to give the same trace to
//! 1e-9 of its largest value.

use std::time::Instant;

use symdyn::ScenarioSpec;
use symdyn::simulate::{Plant, Run, generic_controller, simulate, simulate_with};
use symdyn::{generated_arm, generated_controller};
use symdyn_generated::folded::{operator2, planar2_ch5_master, planar2_ch5_slave, puma560, stanford};
use symdyn_generated::pairs::{planar2_task, puma560_stanford};

fn scenario(name: &str) -> ScenarioSpec {
    let path = format!("{}/../robots/scenarios/{name}.yaml", env!("CARGO_MANIFEST_DIR"));
    ScenarioSpec::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn largest_difference(a: &Run, b: &Run) -> f64 {
    let size = a.rows.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let d = a
        .rows
        .iter()
        .flatten()
        .zip(b.rows.iter().flatten())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    d / size
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// One case: the scenario, and its generated controller and plant.
struct Case {
    name: &'static str,
    what: &'static str,
    controller: fn() -> Box<symdyn::simulate::Controller<'static>>,
    plant: fn() -> Plant,
}

fn main() {
    let runs: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(15)
        .max(1);
    // Optionally only the case of that scenario (for a profiler).
    let only = std::env::args().nth(2);
    let cases = [
        Case {
            name: "ch5_task_exact_m1",
            what: "chapter 5, (5.15)-(5.16), 2 s at 10 ms x 10",
            controller: || generated_controller!(planar2_task),
            plant: || Plant {
                master: generated_arm!(planar2_ch5_master),
                slave: generated_arm!(planar2_ch5_slave),
                operator: Some(generated_arm!(operator2)),
            },
        },
        Case {
            name: "puma560_stanford_soft",
            what: "PUMA 560 master, Stanford slave, 2 s at 1 ms x 4",
            controller: || generated_controller!(puma560_stanford),
            plant: || Plant {
                master: generated_arm!(puma560),
                slave: generated_arm!(stanford),
                operator: None,
            },
        },
    ];
    println!("| scenario | samples | generated controller and plant | generic law and plant | ratio |");
    println!("| --- | --- | --- | --- | --- |");
    for case in cases
        .into_iter()
        .filter(|c| only.as_deref().is_none_or(|o| o == c.name))
    {
        let spec = scenario(case.name);
        let mut generated = (case.controller)();
        let mut generic = generic_controller(&spec);
        let a = simulate_with(&spec, (case.plant)(), &mut *generated, &mut |_, _| {}).expect("runs");
        let b = simulate(&spec, &mut generic, &mut |_, _| {}).expect("runs");
        assert!(a.stopped.is_none() && b.stopped.is_none());
        let d = largest_difference(&a, &b);
        assert!(d < 1e-9, "{}: generated and generic traces differ by {d:e}", case.name);
        let (mut tg, mut tl) = (Vec::new(), Vec::new());
        for _ in 0..runs {
            let plant = (case.plant)();
            let t = Instant::now();
            let r = simulate_with(&spec, plant, &mut *generated, &mut |_, _| {}).expect("runs");
            tg.push(t.elapsed().as_secs_f64());
            std::hint::black_box(r);
            let t = Instant::now();
            let r = simulate(&spec, &mut generic, &mut |_, _| {}).expect("runs");
            tl.push(t.elapsed().as_secs_f64());
            std::hint::black_box(r);
        }
        let (g, l) = (median(tg), median(tl));
        println!(
            "| {} ({}) | {} | {:.1} ms | {:.1} ms | {:.2}x |",
            case.name,
            case.what,
            a.rows.len(),
            g * 1e3,
            l * 1e3,
            l / g
        );
    }
}
