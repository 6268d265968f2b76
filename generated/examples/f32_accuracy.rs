//! The accuracy table of the `f32` modules against the generic `f64`
//! recursion (docs/f32.md): per robot and function, the largest and the
//! median error over random states, as a multiple of the scale of the terms
//! (`common/f32_accuracy.rs` defines both), beside the bound `n u` the tests
//! assert, and the largest error relative to the output itself.
//!
//! Run: `cargo run --release -p symdyn-generated --example f32_accuracy [STATES]`
//! (default 10,000 states per robot).

#[path = "common/f32_accuracy.rs"]
mod accuracy;

fn main() {
    let count: usize = std::env::args()
        .nth(1)
        .map_or(10_000, |s| s.parse().expect("STATES is a number"));
    println!("{count} random states per robot; u = 2^-24 = {:.3e}.\n", accuracy::U);
    println!("| robot | function | ops n | max error / S | median error / S | bound n u | max error / \\|y\\| |");
    println!("|---|---|---:|---:|---:|---:|---:|");
    for (robot, rows) in accuracy::all(count) {
        for row in rows {
            let relative = row.output_relative.iter().copied().fold(0.0, f64::max);
            println!(
                "| {robot} | `{}` | {} | {:.2e} | {:.2e} | {:.2e} | {:.2e} |",
                row.function,
                row.ops,
                row.max(),
                row.median(),
                row.ops as f64 * accuracy::U,
                relative
            );
        }
    }
}
