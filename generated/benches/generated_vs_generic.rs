//! Generated code against the generic recursion, PUMA 560, side by side in one
//! run: `inverse_dynamics`, `jacobian`, `jdot_qdot` and `unified`, each over the
//! same pre-generated array of 1,000 random states; every result is consumed
//! (summed into a black box) so nothing is optimised away.
//!
//! Run: `cargo bench -p symdyn-generated --bench generated_vs_generic`; the
//! ratios in the README come from `cargo run -p symdyn-generated --example bench_ratios`
//! reading criterion's estimates of that run.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use symdyn::algorithms::{Model, Wrench, jacobian, luh, unified};
use symdyn::{FramedRobot, Robot};
use symdyn_generated::{folded::puma560 as folded, runtime::puma560 as runtime};

const STATES: usize = 1000;

struct States {
    q: Vec<[f64; 6]>,
    qd: Vec<[f64; 6]>,
    qdd: Vec<[f64; 6]>,
    w: Vec<[f64; 6]>,
}

fn states() -> States {
    // SplitMix64, fixed seed.
    let mut s = 0x1234_5678_9abc_def0u64;
    let mut next = move |lo: f64, hi: f64| {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        lo + (hi - lo) * (((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64)
    };
    let mut six = |lo, hi| std::array::from_fn(|_| next(lo, hi));
    let mut out = States {
        q: vec![],
        qd: vec![],
        qdd: vec![],
        w: vec![],
    };
    for _ in 0..STATES {
        out.q.push(six(-3.0, 3.0));
        out.qd.push(six(-2.0, 2.0));
        out.qdd.push(six(-5.0, 5.0));
        out.w.push(six(-20.0, 20.0));
    }
    out
}

fn model() -> Model<f64> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/puma560.yaml");
    let robot = Robot::from_yaml_file(path).expect("robots/puma560.yaml");
    Model::numeric(&FramedRobot::as_written(&robot))
}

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
