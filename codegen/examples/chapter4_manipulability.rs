//! The chapter 4 manipulability table (CONTROL.md 5.4) of the master cases over the operator's
//! work area, from `symdyn::analysis::manipulability` on the robot files `robots/ch4_*.yaml`,
//! and, with `--out DIR`, one heat-map figure per master case (the master-arm manipulability
//! `w~_d` (4.14), the similarity `rho` (4.22) and `rho_s` (5.51) over the hand's positions):
//!
//! ```text
//! cargo run --release -p symdyn --example chapter4_manipulability [-- --out DIR]
//! ```

use std::path::PathBuf;

use symdyn::analysis::manipulability::{Chapter4, GridIndex, WorkArea, chapter4_markdown};
use symdyn::plot::{Figure, HeatMap};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let robots = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robots");
    let chapter4 = Chapter4::load(&robots)?;
    println!("Over the work area of CONTROL.md 5.4 (r in [0.20, 0.45] m, angle in [45, 135] deg):\n");
    print!("{}", chapter4_markdown(&chapter4.table()));
    let args: Vec<String> = std::env::args().collect();
    let Some(out) = args.iter().position(|a| a == "--out").and_then(|k| args.get(k + 1)) else {
        return Ok(());
    };
    let out = PathBuf::from(out);
    std::fs::create_dir_all(&out)?;
    // The pictures: the hand over a rectangle that holds the fan (points out of reach blank).
    let area = WorkArea::Rectangle {
        x: [-0.45, 0.45],
        y: [0.0, 0.45],
        nx: 91,
        ny: 46,
    };
    for grid in chapter4.grids(&area) {
        let mut figure = Figure::new()
            .title(format!(
                "master case {}: the indices over the hand's position",
                grid.case
            ))
            .columns(3)
            .size(1500, 500);
        for index in [GridIndex::Wd, GridIndex::Rho, GridIndex::RhoS] {
            let field = grid.field(index);
            let [xr, yr] = field.cell_ranges();
            let title = match index {
                GridIndex::Wd => "w~_d (4.14) [(m/s^2)^2]",
                GridIndex::Rho => "rho (4.22)",
                _ => "rho_s (5.51)",
            };
            let mut map = HeatMap::new(title, field.x_label, field.y_label, index.key()).grid(
                xr,
                yr,
                field.x.len(),
                field.flat(),
            );
            if index != GridIndex::Wd {
                map = map.value_range(0.0, 1.0);
            }
            figure.push(map);
        }
        let written = figure.write(&out, &format!("ch4_{}", grid.case.replace([' ', '-'], "_")))?;
        println!("wrote {}", written.png.display());
    }
    Ok(())
}
