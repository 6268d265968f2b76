//! Generated code against the generic recursion, PUMA 560, timed interleaved:
//! each round times one batch of 1,000 states with the generated function and
//! one with the generic recursion, back to back (alternating which goes first),
//! and the ratio of that round is kept, pair after pair. The median of the per-round ratios
//! cancels the drift of a shared machine, which criterion's one-bench-after-
//! another runs (`generated_vs_generic`) do not. Every result is consumed.
//!
//! Run: `cargo run --release -p symdyn-generated --example bench_interleaved [ROUNDS [FILTER]]`
//! (default 400 rounds after 40 warm-up rounds; FILTER keeps the rows whose
//! function or baseline contains it). The `rac` rows first check that the
//! generated, generic and composed cycles agree on every state.

mod common;
use common::{Batch, STATES, Workload, ns_per_state as time, quantile};

fn main() {
    let rounds: usize = std::env::args()
        .nth(1)
        .map_or(400, |a| a.parse().expect("ROUNDS: a number"));
    let w = Workload::new();
    type Pair<'a> = (&'a str, &'a str, Batch<'a>, &'a str, Batch<'a>);
    let pairs: [Pair; 11] = [
        (
            "inverse_dynamics",
            "folded",
            &|| w.batch(Workload::id_folded),
            "generic Luh",
            &|| w.batch(Workload::id_luh),
        ),
        (
            "inverse_dynamics",
            "folded",
            &|| w.batch(Workload::id_folded),
            "generic unified",
            &|| w.batch(Workload::id_unified),
        ),
        (
            "inverse_dynamics",
            "runtime",
            &|| w.batch(Workload::id_runtime),
            "generic Luh",
            &|| w.batch(Workload::id_luh),
        ),
        (
            "jacobian",
            "folded",
            &|| w.batch(Workload::jacobian_generated),
            "generic",
            &|| w.batch(Workload::jacobian_generic),
        ),
        (
            "jdot_qdot",
            "folded",
            &|| w.batch(Workload::jdot_qdot_generated),
            "generic",
            &|| w.batch(Workload::jdot_qdot_generic),
        ),
        (
            "unified",
            "folded",
            &|| w.batch(Workload::unified_generated),
            "generic",
            &|| w.batch(Workload::unified_generic),
        ),
        (
            "rac",
            "folded",
            &|| w.batch(Workload::rac_folded),
            "generic cycle",
            &|| w.batch(Workload::rac_generic),
        ),
        (
            "rac",
            "runtime",
            &|| w.batch(Workload::rac_runtime),
            "generic cycle",
            &|| w.batch(Workload::rac_generic),
        ),
        (
            "rac, no damping",
            "folded",
            &|| w.batch(Workload::rac_folded_undamped),
            "generic cycle",
            &|| w.batch(Workload::rac_generic_undamped),
        ),
        // What fusing the cycle into one body saves over composing it of the
        // generated functions there were before it (`unified` computes M(q),
        // which `rac` does not need).
        (
            "rac",
            "folded",
            &|| w.batch(Workload::rac_folded),
            "folded unified + solve",
            &|| w.batch(Workload::rac_composed_sum),
        ),
        (
            "sin and cos of 6 angles",
            "batched sin_cos",
            &|| w.batch(Workload::trig_batched),
            "f64::sin_cos",
            &|| w.batch(Workload::trig_std),
        ),
    ];
    let filter = std::env::args().nth(2).unwrap_or_default();
    let pairs: Vec<Pair> = pairs
        .into_iter()
        .filter(|p| p.0.contains(&filter) || p.3.contains(&filter))
        .collect();
    if pairs.iter().any(|p| p.0.starts_with("rac")) {
        let damped = w.check_rac();
        let total = symdyn_generated::folded::puma560::RAC_COUNTS.total;
        println!("rac: the four cycles agree on all {STATES} states; {damped} took the damped solve");
        println!("rac: folded puma560 RAC_COUNTS.total = {total:?}\n");
    }
    let warm_up = rounds / 10;
    let mut samples = vec![(Vec::new(), Vec::new(), Vec::new()); pairs.len()];
    // Pair by pair: the two functions of a pair alternate with each other only,
    // so neither runs with branch predictors and caches trained by other rows.
    for (p, (_, _, fast, _, slow)) in pairs.iter().enumerate() {
        for round in 0..warm_up + rounds {
            let (a, b) = if round % 2 == 0 {
                let a = time(*fast);
                (a, time(*slow))
            } else {
                let b = time(*slow);
                (time(*fast), b)
            };
            if round >= warm_up {
                samples[p].0.push(a);
                samples[p].1.push(b);
                samples[p].2.push(b / a);
            }
        }
    }
    println!("{rounds} rounds of {STATES} states, interleaved; medians, ratio quartiles in brackets\n");
    println!("| function | generated | ns/call | generic | ns/call | ratio (median) | ratio (25-75 %) |");
    println!("| --- | --- | --- | --- | --- | --- | --- |");
    for ((group, fast, _, slow, _), (a, b, r)) in pairs.iter().zip(&mut samples) {
        for v in [&mut *a, &mut *b, &mut *r] {
            v.sort_by(f64::total_cmp);
        }
        println!(
            "| {group} | {fast} | {:.1} | {slow} | {:.1} | {:.2}x | {:.2}-{:.2} |",
            quantile(a, 0.5),
            quantile(b, 0.5),
            quantile(r, 0.5),
            quantile(r, 0.25),
            quantile(r, 0.75)
        );
    }
}
