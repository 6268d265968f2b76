//! How fast any scalar code with the generated PUMA 560 `inverse_dynamics`'s
//! operations can be on this machine, measured beside that function, its
//! batched `sin_cos` and the generic Luh recursion in one run.
//!
//! 1. The core's peak rate of scalar `f64` arithmetic: `addsd` and `mulsd`
//!    on 7 + 7 independent chains (in inline assembly, so the compiler can
//!    neither pack nor remove them), and each kind alone on 14 chains.
//! 2. The fewest nanoseconds the function's counted operations
//!    (`INVERSE_DYNAMICS_COUNTS`: mul + add + neg + div) take at the mixed peak,
//!    plus what its six sines and cosines take (the batched `sin_cos`, timed).
//! 3. The generic Luh and unified recursions on the same states, and for each
//!    the ratio the floor gives (what scalar SSE2 code with these operations
//!    and this `sin_cos` could reach at best), beside the ratio measured.
//!
//! The floor is a model, not a proof: it takes the sines and cosines as not
//! overlapping the arithmetic (out-of-order execution can overlap them a
//! little across states) and the 1:1 mixed rate for the function's own mix
//! (about 4 : 3 for the PUMA 560; the rates measured here fit two ports for each
//! kind and three in all, on which any mix between 1:2 and 2:1 runs at the
//! mixed rate).
//!
//! Run: `cargo run --release -p symdyn-generated --example fp_ceiling [ROUNDS]`
//! (x86_64 only; default 200 rounds, medians).

use std::hint::black_box;
use std::time::Instant;

#[allow(dead_code)] // the other harnesses use the rest of it
mod common;
use common::{Workload, ns_per_state, quantile};
use symdyn_generated::folded::puma560::INVERSE_DYNAMICS_COUNTS;

/// Iterations of one peak-rate sample.
const ITERATIONS: u64 = 2_000_000;

/// Which instructions a peak-rate sample runs.
#[derive(Clone, Copy)]
enum Kind {
    Mix,
    Add,
    Mul,
}

/// One peak-rate sample: 14 scalar SSE2 instructions per iteration, each on
/// its own register, so 14 independent dependency chains (enough for the
/// latency of 4 cycles of a multiplication at two per cycle). The operand
/// registers `d` (added) and `m` (multiplied) bring the count to all 16 XMM
/// registers; each instruction list gets its own loop.
#[cfg(target_arch = "x86_64")]
macro_rules! peak {
    ($($op:literal),* $(,)?) => {{
        let (d, m) = (black_box(1e-12_f64), black_box(1.000_000_000_1_f64));
        let mut x = [1.0_f64; 14];
        let [x0, x1, x2, x3, x4, x5, x6, x7, x8, x9, x10, x11, x12, x13] = &mut x;
        let t = Instant::now();
        for _ in 0..ITERATIONS {
            // SAFETY: arithmetic on the listed registers only: no memory, no
            // stack, and the flags are left as they were.
            unsafe {
                std::arch::asm!(
                    $($op),*,
                    inout(xmm_reg) *x0, inout(xmm_reg) *x1, inout(xmm_reg) *x2, inout(xmm_reg) *x3,
                    inout(xmm_reg) *x4, inout(xmm_reg) *x5, inout(xmm_reg) *x6, inout(xmm_reg) *x7,
                    inout(xmm_reg) *x8, inout(xmm_reg) *x9, inout(xmm_reg) *x10, inout(xmm_reg) *x11,
                    inout(xmm_reg) *x12, inout(xmm_reg) *x13,
                    d = in(xmm_reg) d, m = in(xmm_reg) m,
                    options(nomem, nostack, preserves_flags),
                );
            }
        }
        let ns = t.elapsed().as_secs_f64() * 1e9;
        black_box(x);
        14.0 * ITERATIONS as f64 / ns
    }};
}

/// Scalar `f64` operations per ns (SSE2 `addsd` and `mulsd`, what the x86-64
/// baseline build executes): `Mix` = 7 additions and 7 multiplications per
/// iteration; otherwise 14 of one kind.
#[cfg(target_arch = "x86_64")]
fn peak_ops_per_ns(kind: Kind) -> f64 {
    match kind {
        Kind::Mix => peak!(
            "addsd {0}, {d}",
            "addsd {1}, {d}",
            "addsd {2}, {d}",
            "addsd {3}, {d}",
            "addsd {4}, {d}",
            "addsd {5}, {d}",
            "addsd {6}, {d}",
            "mulsd {7}, {m}",
            "mulsd {8}, {m}",
            "mulsd {9}, {m}",
            "mulsd {10}, {m}",
            "mulsd {11}, {m}",
            "mulsd {12}, {m}",
            "mulsd {13}, {m}",
        ),
        Kind::Add => peak!(
            "addsd {0}, {d}",
            "addsd {1}, {d}",
            "addsd {2}, {d}",
            "addsd {3}, {d}",
            "addsd {4}, {d}",
            "addsd {5}, {d}",
            "addsd {6}, {d}",
            "addsd {7}, {d}",
            "addsd {8}, {d}",
            "addsd {9}, {d}",
            "addsd {10}, {d}",
            "addsd {11}, {d}",
            "addsd {12}, {d}",
            "addsd {13}, {d}",
            "/* {m} */",
        ),
        Kind::Mul => peak!(
            "mulsd {0}, {m}",
            "mulsd {1}, {m}",
            "mulsd {2}, {m}",
            "mulsd {3}, {m}",
            "mulsd {4}, {m}",
            "mulsd {5}, {m}",
            "mulsd {6}, {m}",
            "mulsd {7}, {m}",
            "mulsd {8}, {m}",
            "mulsd {9}, {m}",
            "mulsd {10}, {m}",
            "mulsd {11}, {m}",
            "mulsd {12}, {m}",
            "mulsd {13}, {m}",
            "/* {d} */",
        ),
    }
}

#[cfg(not(target_arch = "x86_64"))]
fn peak_ops_per_ns(_: Kind) -> f64 {
    eprintln!("fp_ceiling measures x86_64 instructions; this is not x86_64");
    std::process::exit(2)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    quantile(&v, 0.5)
}

fn main() {
    let rounds: usize = match std::env::args().nth(1).map(|a| a.parse::<usize>()) {
        None => 200,
        Some(Ok(n)) if n > 0 => n,
        Some(_) => {
            eprintln!("ROUNDS: a positive number of rounds");
            std::process::exit(2)
        }
    };
    let w = Workload::new();
    let mut samples: [Vec<f64>; 7] = Default::default();
    // Every quantity once per round, in turn, so that all share the drift.
    for round in 0..rounds + rounds / 10 {
        let row = [
            peak_ops_per_ns(Kind::Mix),
            peak_ops_per_ns(Kind::Add),
            peak_ops_per_ns(Kind::Mul),
            ns_per_state(&|| w.batch(Workload::id_folded)),
            ns_per_state(&|| w.batch(Workload::trig_batched)),
            ns_per_state(&|| w.batch(Workload::id_luh)),
            ns_per_state(&|| w.batch(Workload::id_unified)),
        ];
        if round >= rounds / 10 {
            for (s, v) in samples.iter_mut().zip(row) {
                s.push(v);
            }
        }
    }
    let [mix, add, mul, id, trig, luh, unified] = samples.map(median);
    let c = INVERSE_DYNAMICS_COUNTS;
    let ops = (c.mul + c.add + c.neg + c.div) as f64;
    let floor = ops / mix + trig;
    println!("{rounds} rounds, medians\n");
    println!("| quantity | value |");
    println!("| --- | --- |");
    println!("| peak scalar f64 rate, additions and multiplications mixed 1:1 | {mix:.2} per ns |");
    println!("| peak scalar f64 rate, additions alone / multiplications alone | {add:.2} / {mul:.2} per ns |");
    println!(
        "| generated inverse_dynamics: counted operations ({} mul, {} add, {} neg, {} div) at the mixed peak | {:.1} ns |",
        c.mul,
        c.add,
        c.neg,
        c.div,
        ops / mix
    );
    println!("| its batched sin_cos of the 6 joint angles, timed | {trig:.1} ns |");
    println!("| floor: the two together | {floor:.1} ns |");
    println!(
        "| generated inverse_dynamics, timed | {id:.1} ns (the floor is {:.0} % of it) |",
        100.0 * floor / id
    );
    for (name, generic) in [("Luh", luh), ("unified", unified)] {
        println!(
            "| generic {name} recursion, timed; ratio measured / the floor's | {generic:.1} ns; {:.2}x / {:.2}x |",
            generic / id,
            generic / floor
        );
    }
}
