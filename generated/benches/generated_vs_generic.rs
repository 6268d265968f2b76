//! Generated code against the generic recursion, PUMA 560, side by side in one
//! run: `inverse_dynamics`, `jacobian`, `jdot_qdot` and `unified`, each over the
//! same pre-generated array of 1,000 random states; every result is consumed
//! (summed into a black box) so nothing is optimised away.
//!
//! Run: `cargo bench -p symdyn-generated --bench generated_vs_generic`; the
//! ratios in the README come from `cargo run -p symdyn-generated --example bench_ratios`
//! reading criterion's estimates of that run. `--example bench_interleaved`
//! times the same pairs interleaved, round by round (robust to a shared
//! machine's drift); the states and the model are shared with it
//! (examples/common).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use symdyn::algorithms::{Wrench, jacobian, luh, unified};
use symdyn_generated::{folded::puma560 as folded, runtime::puma560 as runtime};

#[path = "../examples/common/mod.rs"]
mod common;
use common::{STATES, model, states};

fn bench(c: &mut Criterion) {
    let s = states();
    let model = model();
    let params = runtime::Params::default();
    let wrench = |k: usize| Wrench::from_array(s.w[k]);

    let mut g = c.benchmark_group("inverse_dynamics");
    g.bench_function("generated_folded", |b| {
        b.iter(|| {
            (0..STATES)
                .map(|k| folded::inverse_dynamics(&s.q[k], &s.qd[k], &s.qdd[k], &s.w[k]).sum())
                .sum::<f64>()
        })
    });
    g.bench_function("generated_runtime", |b| {
        b.iter(|| {
            (0..STATES)
                .map(|k| runtime::inverse_dynamics(&s.q[k], &s.qd[k], &s.qdd[k], &s.w[k], &params).sum())
                .sum::<f64>()
        })
    });
    g.bench_function("generic_luh", |b| {
        b.iter(|| {
            (0..STATES)
                .map(|k| {
                    luh::inverse_dynamics(black_box(&model), &s.q[k], &s.qd[k], &s.qdd[k], Some(&wrench(k)))
                        .iter()
                        .sum::<f64>()
                })
                .sum::<f64>()
        })
    });
    g.bench_function("generic_unified", |b| {
        b.iter(|| {
            (0..STATES)
                .map(|k| {
                    unified::inverse_dynamics(black_box(&model), &s.q[k], &s.qd[k], &s.qdd[k], Some(&wrench(k)))
                        .iter()
                        .sum::<f64>()
                })
                .sum::<f64>()
        })
    });
    g.finish();

    // sin and cos of the six joint angles: the standard library's, which the
    // generic recursion calls per link, and the generated module's batched one.
    let mut g = c.benchmark_group("sin_cos");
    g.bench_function("batched", |b| {
        b.iter(|| {
            (0..STATES)
                .map(|k| {
                    let (sn, cs) = folded::sin_cos(s.q[k]);
                    sn.iter().sum::<f64>() + cs.iter().sum::<f64>()
                })
                .sum::<f64>()
        })
    });
    g.bench_function("six_angles", |b| {
        b.iter(|| {
            (0..STATES)
                .map(|k| {
                    s.q[k]
                        .iter()
                        .map(|x| {
                            let (sn, cs) = x.sin_cos();
                            sn + cs
                        })
                        .sum::<f64>()
                })
                .sum::<f64>()
        })
    });
    g.finish();

    let mut g = c.benchmark_group("jacobian");
    g.bench_function("generated_folded", |b| {
        b.iter(|| (0..STATES).map(|k| folded::jacobian(&s.q[k]).sum()).sum::<f64>())
    });
    g.bench_function("generic", |b| {
        b.iter(|| {
            (0..STATES)
                .map(|k| {
                    let j = jacobian::jacobian(black_box(&model), &s.q[k]);
                    j.beta.iter().chain(&j.gamma).map(|v| v.x + v.y + v.z).sum::<f64>()
                })
                .sum::<f64>()
        })
    });
    g.finish();

    let mut g = c.benchmark_group("jdot_qdot");
    g.bench_function("generated_folded", |b| {
        b.iter(|| {
            (0..STATES)
                .map(|k| folded::jdot_qdot(&s.q[k], &s.qd[k]).sum())
                .sum::<f64>()
        })
    });
    g.bench_function("generic", |b| {
        b.iter(|| {
            (0..STATES)
                .map(|k| {
                    jacobian::jdot_qdot(black_box(&model), &s.q[k], &s.qd[k])
                        .iter()
                        .sum::<f64>()
                })
                .sum::<f64>()
        })
    });
    g.finish();

    let mut g = c.benchmark_group("unified");
    g.bench_function("generated_folded", |b| {
        b.iter(|| {
            (0..STATES)
                .map(|k| {
                    let u = folded::unified(&s.q[k], &s.qd[k], &s.qdd[k], &s.w[k]);
                    u.tau.sum() + u.mass_matrix.sum() + u.jacobian.sum() + u.jdot_qdot.sum() + u.pose.position.sum()
                })
                .sum::<f64>()
        })
    });
    g.bench_function("generic", |b| {
        b.iter(|| {
            (0..STATES)
                .map(|k| {
                    let u = unified::unified(black_box(&model), &s.q[k], &s.qd[k], &s.qdd[k], Some(&wrench(k)));
                    u.tau.iter().sum::<f64>()
                        + u.mass_matrix.iter().flatten().sum::<f64>()
                        + u.jdot_qdot.iter().sum::<f64>()
                        + u.pose.position.x
                })
                .sum::<f64>()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
