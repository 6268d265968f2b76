//! Prints the ratios of the last `cargo bench -p symdyn-generated --bench
//! generated_vs_generic` run, from criterion's estimates (the median, robust
//! on a shared machine; per call of one function on one state).

use std::path::Path;

fn median_ns(group: &str, bench: &str) -> Option<f64> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/criterion");
    let text = std::fs::read_to_string(dir.join(group).join(bench).join("new/estimates.json")).ok()?;
    // {..., "median":{"confidence_interval":{...},"point_estimate":123.4,...}, ...}
    let median = text.split("\"median\"").nth(1)?;
    let value = median.split("\"point_estimate\":").nth(1)?;
    let number: String = value
        .chars()
        .take_while(|c| c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '-' | '+'))
        .collect();
    number.parse::<f64>().ok().map(|ns| ns / 1000.0) // 1,000 states per iteration
}

fn main() {
    let rows = [
        ("inverse_dynamics", "generated_folded", "generic_unified"),
        ("inverse_dynamics", "generated_folded", "generic_luh"),
        ("inverse_dynamics", "generated_runtime", "generic_luh"),
        ("jacobian", "generated_folded", "generic"),
        ("jdot_qdot", "generated_folded", "generic"),
        ("unified", "generated_folded", "generic"),
    ];
    if let (Some(std), Some(batched), Some(id)) = (
        median_ns("sin_cos", "six_angles"),
        median_ns("sin_cos", "batched"),
        median_ns("inverse_dynamics", "generated_folded"),
    ) {
        println!(
            "\nsin and cos of the six joint angles, per state: f64::sin_cos {std:.1} ns (what the generic \
             recursion calls), the generated batched sin_cos {batched:.1} ns ({:.0} % of the generated \
             inverse_dynamics)\n",
            100.0 * batched / id
        );
    }
    println!("| function | generated | ns/call | generic | ns/call | ratio |");
    println!("| --- | --- | --- | --- | --- | --- |");
    for (group, fast, slow) in rows {
        match (median_ns(group, fast), median_ns(group, slow)) {
            (Some(a), Some(b)) => println!("| {group} | {fast} | {a:.1} | {slow} | {b:.1} | {:.1}x |", b / a),
            _ => println!("| {group} | {fast} | - | {slow} | - | no estimates: run the bench first |"),
        }
    }
}
