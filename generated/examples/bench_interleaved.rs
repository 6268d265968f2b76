//! Generated code against the generic recursion, PUMA 560, timed interleaved:
//! each round times one batch of 1,000 states with the generated function and
//! one with the generic recursion, back to back (alternating which goes first),
//! and the ratio of that round is kept, pair after pair. The median of the per-round ratios
//! cancels the drift of a shared machine, which criterion's one-bench-after-
//! another runs (`generated_vs_generic`) do not. Every result is consumed.
//!
//! Run: `cargo run --release -p symdyn-generated --example bench_interleaved [ROUNDS [FILTER]]`
//! (default 400 rounds after 40 warm-up rounds; FILTER keeps the rows whose
//! function or baseline contains it).

use std::hint::black_box;
use std::time::Instant;

use symdyn::algorithms::{Wrench, jacobian, luh, unified};
use symdyn_generated::{folded::puma560 as folded, runtime::puma560 as runtime};

mod common;
use common::{STATES, model, states};

/// ns per state of one batch.
fn time(f: &dyn Fn() -> f64) -> f64 {
    let t = Instant::now();
    black_box(f());
    t.elapsed().as_secs_f64() * 1e9 / STATES as f64
}

/// The sum of `f` over every state (inlined: one indirect call per batch, none per state).
fn all(f: impl Fn(usize) -> f64) -> f64 {
    (0..STATES).map(f).sum()
}

fn quantile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

fn main() {
    let rounds: usize = std::env::args()
        .nth(1)
        .map_or(400, |a| a.parse().expect("ROUNDS: a number"));
    let s = states();
    let model = model();
    let params = runtime::Params::default();
    let wrench = |k: usize| Wrench::from_array(s.w[k]);

    let id_folded = || all(|k| folded::inverse_dynamics(&s.q[k], &s.qd[k], &s.qdd[k], &s.w[k]).sum());
    let id_runtime = || all(|k| runtime::inverse_dynamics(&s.q[k], &s.qd[k], &s.qdd[k], &s.w[k], &params).sum());
    let id_luh = || {
        all(|k| {
            luh::inverse_dynamics(black_box(&model), &s.q[k], &s.qd[k], &s.qdd[k], Some(&wrench(k)))
                .iter()
                .sum()
        })
    };
    let id_unified = || {
        all(|k| {
            unified::inverse_dynamics(black_box(&model), &s.q[k], &s.qd[k], &s.qdd[k], Some(&wrench(k)))
                .iter()
                .sum()
        })
    };
    let jac_generated = || all(|k| folded::jacobian(&s.q[k]).sum());
    let jac_generic = || {
        all(|k| {
            let j = jacobian::jacobian(black_box(&model), &s.q[k]);
            j.beta.iter().chain(&j.gamma).map(|v| v.x + v.y + v.z).sum()
        })
    };
    let jdot_generated = || all(|k| folded::jdot_qdot(&s.q[k], &s.qd[k]).sum());
    let jdot_generic = || all(|k| jacobian::jdot_qdot(black_box(&model), &s.q[k], &s.qd[k]).iter().sum());
    let unified_generated = || {
        all(|k| {
            let u = folded::unified(&s.q[k], &s.qd[k], &s.qdd[k], &s.w[k]);
            u.tau.sum() + u.mass_matrix.sum() + u.jacobian.sum() + u.jdot_qdot.sum() + u.pose.position.sum()
        })
    };
    let unified_generic = || {
        all(|k| {
            let u = unified::unified(black_box(&model), &s.q[k], &s.qd[k], &s.qdd[k], Some(&wrench(k)));
            u.tau.iter().sum::<f64>()
                + u.mass_matrix.iter().flatten().sum::<f64>()
                + u.jdot_qdot.iter().sum::<f64>()
                + u.pose.position.x
        })
    };
    let trig_batched = || {
        all(|k| {
            let (sn, cs) = folded::sin_cos(black_box(s.q[k]));
            sn.iter().sum::<f64>() + cs.iter().sum::<f64>()
        })
    };
    let trig_std = || {
        all(|k| {
            black_box(s.q[k])
                .iter()
                .map(|x| {
                    let (sn, cs) = x.sin_cos();
                    sn + cs
                })
                .sum()
        })
    };

    type Pair<'a> = (&'a str, &'a str, &'a dyn Fn() -> f64, &'a str, &'a dyn Fn() -> f64);
    let pairs: [Pair; 7] = [
        ("inverse_dynamics", "folded", &id_folded, "generic Luh", &id_luh),
        ("inverse_dynamics", "folded", &id_folded, "generic unified", &id_unified),
        ("inverse_dynamics", "runtime", &id_runtime, "generic Luh", &id_luh),
        ("jacobian", "folded", &jac_generated, "generic", &jac_generic),
        ("jdot_qdot", "folded", &jdot_generated, "generic", &jdot_generic),
        ("unified", "folded", &unified_generated, "generic", &unified_generic),
        (
            "sin and cos of 6 angles",
            "batched sin_cos",
            &trig_batched,
            "f64::sin_cos",
            &trig_std,
        ),
    ];
    let filter = std::env::args().nth(2).unwrap_or_default();
    let pairs: Vec<Pair> = pairs
        .into_iter()
        .filter(|p| p.0.contains(&filter) || p.3.contains(&filter))
        .collect();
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
