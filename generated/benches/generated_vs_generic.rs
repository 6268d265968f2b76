//! Generated code against the generic recursion, PUMA 560, side by side in one
//! run: `inverse_dynamics`, `jacobian`, `jdot_qdot`, `unified` and the control
//! cycle `rac`, each over the same pre-generated array of 1,000 random states
//! (for `rac` each with a target and gains); every result is consumed
//! (summed into a black box) so nothing is optimised away.
//!
//! Run: `cargo bench -p symdyn-generated --bench generated_vs_generic`; the
//! ratios in the README come from `cargo run -p symdyn-generated --example bench_ratios`
//! reading criterion's estimates of that run. `--example bench_interleaved`
//! times the same pairs interleaved, round by round (robust to a shared
//! machine's drift); the states and the model are shared with it
//! (examples/common).

use criterion::{Criterion, criterion_group, criterion_main};

#[path = "../examples/common/mod.rs"]
#[allow(dead_code)] // the examples use the rest of it
mod common;
use common::{Batch, Workload};

fn bench(c: &mut Criterion) {
    let w = Workload::new();
    let groups: [(&str, &[(&str, Batch)]); 6] = [
        (
            "inverse_dynamics",
            &[
                ("generated_folded", &|| w.batch(Workload::id_folded)),
                ("generated_runtime", &|| w.batch(Workload::id_runtime)),
                ("generic_luh", &|| w.batch(Workload::id_luh)),
                ("generic_unified", &|| w.batch(Workload::id_unified)),
            ],
        ),
        // sin and cos of the six joint angles: the generated module's batched
        // one, and the standard library's, which the generic recursion calls.
        (
            "sin_cos",
            &[
                ("batched", &|| w.batch(Workload::trig_batched)),
                ("six_angles", &|| w.batch(Workload::trig_std)),
            ],
        ),
        (
            "jacobian",
            &[
                ("generated_folded", &|| w.batch(Workload::jacobian_generated)),
                ("generic", &|| w.batch(Workload::jacobian_generic)),
            ],
        ),
        (
            "jdot_qdot",
            &[
                ("generated_folded", &|| w.batch(Workload::jdot_qdot_generated)),
                ("generic", &|| w.batch(Workload::jdot_qdot_generic)),
            ],
        ),
        (
            "unified",
            &[
                ("generated_folded", &|| w.batch(Workload::unified_generated)),
                ("generic", &|| w.batch(Workload::unified_generic)),
            ],
        ),
        // The control cycle: each state with its own target and gains.
        (
            "rac",
            &[
                ("generated_folded", &|| w.batch(Workload::rac_folded)),
                ("generated_runtime", &|| w.batch(Workload::rac_runtime)),
                ("generic", &|| w.batch(Workload::rac_generic)),
            ],
        ),
    ];
    for (group, benches) in groups {
        let mut g = c.benchmark_group(group);
        for (name, f) in benches {
            g.bench_function(*name, |b| b.iter(f));
        }
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
