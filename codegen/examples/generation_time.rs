//! How long generation takes: the module of each robot with the default
//! options (optimal frames, folded), generated through `Builder::generate` as
//! a build script or the `robot!()` macro runs it, timed over several runs.
//!
//! `cargo run --release -p symdyn --example generation_time [RUNS] [ROBOT ...]`
//! (default: 15 runs of puma560, panda and stanford). Prints, per robot, the
//! median and quartiles of the wall-clock time of one generation.

use std::time::Instant;

fn quantile(sorted: &[f64], q: f64) -> f64 {
    let k = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (k.floor() as usize, k.ceil() as usize);
    sorted[lo] + (sorted[hi] - sorted[lo]) * (k - lo as f64)
}

fn main() {
    let mut args = std::env::args().skip(1).peekable();
    let runs: usize = match args.peek().and_then(|a| a.parse().ok()) {
        Some(n) => {
            args.next();
            n
        }
        None => 15,
    };
    let mut robots: Vec<String> = args.collect();
    if robots.is_empty() {
        robots = ["puma560", "panda", "stanford"].map(String::from).to_vec();
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!("{runs} runs each, {threads} hardware threads\n");
    println!("| robot | median (ms) | quartiles (ms) | bytes |");
    println!("| --- | ---: | --- | ---: |");
    for robot in robots {
        let file = format!("robots/{robot}.yaml");
        let path = format!("{}/../{file}", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let source = symdyn::Source {
            file: &file,
            text: &text,
        };
        let mut times = Vec::with_capacity(runs);
        let mut bytes = 0;
        for _ in 0..runs {
            let start = Instant::now();
            let generated = symdyn::Builder::new()
                .generate(&[source])
                .unwrap_or_else(|e| panic!("{e}"));
            times.push(start.elapsed().as_secs_f64() * 1e3);
            bytes = generated.contents.len();
        }
        times.sort_by(f64::total_cmp);
        println!(
            "| {robot} | {:.0} | {:.0}-{:.0} | {bytes} |",
            quantile(&times, 0.5),
            quantile(&times, 0.25),
            quantile(&times, 0.75)
        );
    }
}
