//! `symdyn simulate SCENARIO.yaml --out DIR`: a scenario's closed loop with
//! the pair's generic law, written as `trace.csv`, `summary.json` and plots.

use std::path::{Path, PathBuf};

use crate::error::Error;
use crate::scenario::ScenarioSpec;
use crate::simulate::{self, Run};

/// The scenario files shipped in `robots/scenarios/`, sorted, when that
/// folder is found (beside the current directory, or the source tree's).
pub(crate) fn shipped() -> (PathBuf, Vec<PathBuf>) {
    let candidates = [
        PathBuf::from("robots/scenarios"),
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/scenarios"),
    ];
    for dir in candidates {
        if let Ok(entries) = std::fs::read_dir(&dir) {
            let mut files: Vec<PathBuf> = entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
                .collect();
            files.sort();
            return (dir, files);
        }
    }
    (PathBuf::from("robots/scenarios"), Vec::new())
}

/// The list `symdyn simulate` prints without a scenario.
pub(crate) fn listing() -> String {
    let (dir, files) = shipped();
    if files.is_empty() {
        return format!("no scenario files found in {}\n", dir.display());
    }
    let mut s = format!(
        "usage: symdyn simulate SCENARIO.yaml --out DIR\n\nscenarios shipped in {}:\n",
        dir.display()
    );
    for f in &files {
        let first = std::fs::read_to_string(f)
            .ok()
            .and_then(|t| t.lines().find_map(|l| l.strip_prefix("# ").map(str::to_string)))
            .unwrap_or_default();
        let name = f
            .file_name()
            .map(|n| n.to_string_lossy().to_string())
            .unwrap_or_default();
        s.push_str(&format!("  {name:<32} {first}\n"));
    }
    s
}

/// Runs `spec` with its pair's generic law; `progress(done, total)` per sample.
pub(crate) fn run(spec: &ScenarioSpec, progress: &mut dyn FnMut(usize, usize)) -> Result<Run, Error> {
    let mut law = simulate::generic_controller(spec);
    simulate::simulate(spec, &mut law, progress).map_err(|e| Error::Simulation {
        file: spec.path.display().to_string(),
        message: format!("the scenario cannot run: {e}"),
    })
}

/// Writes `bytes` to `path` through a temporary file in the same directory
/// and a rename, so that a failure never leaves half a file.
pub(crate) fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), Error> {
    let io = |error| Error::Io {
        path: path.to_path_buf(),
        action: "write the file",
        error,
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    std::fs::write(&tmp, bytes).map_err(io)?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io(e)
    })
}

/// Writes the run's `trace.csv` and `summary.json` into `out` (created if
/// missing); the summary's JSON text is returned.
pub(crate) fn write_outputs(run: &Run, out: &Path) -> Result<String, Error> {
    std::fs::create_dir_all(out).map_err(|error| Error::Io {
        path: out.to_path_buf(),
        action: "create the output directory",
        error,
    })?;
    write_atomically(&out.join("trace.csv"), run.csv().as_bytes())?;
    let mut summary = serde_json::to_string_pretty(&run.summary).unwrap_or_default();
    summary.push('\n');
    write_atomically(&out.join("summary.json"), summary.as_bytes())?;
    Ok(summary)
}

/// A progress bar on standard error, drawn once a run has taken a second
/// (indicatif draws nothing where standard error is not a terminal).
pub(crate) struct Progress {
    started: std::time::Instant,
    name: String,
    bar: Option<indicatif::ProgressBar>,
}

impl Progress {
    /// A bar for `spec`'s samples.
    pub(crate) fn new(spec: &ScenarioSpec) -> Progress {
        Progress {
            started: std::time::Instant::now(),
            name: spec.name.clone(),
            bar: None,
        }
    }

    /// `done` of `total` samples.
    pub(crate) fn update(&mut self, done: usize, total: usize) {
        if self.bar.is_none() && done.is_multiple_of(64) && self.started.elapsed().as_secs_f64() > 1.0 {
            let bar = indicatif::ProgressBar::new(total as u64);
            if let Ok(style) = indicatif::ProgressStyle::with_template("{msg} {bar:40} {pos}/{len} samples, {eta} left")
            {
                bar.set_style(style);
            }
            bar.set_message(self.name.clone());
            self.bar = Some(bar);
        }
        if let Some(bar) = &self.bar {
            bar.set_position(done as u64);
        }
    }

    /// Clears the bar.
    pub(crate) fn finish(&mut self) {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }
}

/// The task component names (trace column suffixes) and their units.
fn components(run: &Run) -> Vec<(String, &'static str, &'static str)> {
    run.columns
        .iter()
        .filter_map(|c| c.strip_prefix("x_m_"))
        .map(|k| {
            let rotation = k.starts_with('r');
            let (x, f) = if rotation { ("rad", "N m") } else { ("m", "N") };
            (k.to_string(), x, f)
        })
        .collect()
}

/// The largest `|tau|` over a trace's `tau_{arm}_*` columns.
fn max_torque(run: &Run, arm: &str) -> f64 {
    let prefix = format!("tau_{arm}_");
    run.columns
        .iter()
        .enumerate()
        .filter(|(_, c)| c.starts_with(&prefix))
        .flat_map(|(i, _)| run.rows.iter().map(move |r| r[i].abs()))
        .fold(0.0, f64::max)
}

/// The unit of a joint torque column: N m where any master or slave joint is revolute.
fn torque_unit(spec: &ScenarioSpec) -> &'static str {
    let revolute = |r: &crate::model::Robot| r.joints.iter().any(|j| j.kind == crate::model::JointKind::Revolute);
    if revolute(&spec.pair.master) || revolute(&spec.pair.slave) {
        "N m"
    } else {
        "N"
    }
}

/// The scenario's figure in `out`: per task component, a position panel
/// (master, slave, direct manipulation) and a force panel, with the largest
/// actuator inputs in the legend (as the thesis's figures); SVG and PNG.
#[cfg(feature = "plot")]
pub(crate) fn write_plots(spec: &ScenarioSpec, run: &Run, out: &Path) -> Result<(), Error> {
    use crate::plot::{DIRECT, Dash, Figure, LinePanel, MASTER, SLAVE, Series};
    let t = run.column("t").unwrap_or_default();
    let unit = torque_unit(spec);
    let (tau_m, tau_s) = (max_torque(run, "m"), max_torque(run, "s"));
    let mut figure = Figure::new()
        .title(format!("{}: {}", spec.name, spec.pair.law_name))
        .columns(2);
    for (k, x_unit, f_unit) in components(run) {
        let col = |name: &str| run.column(&format!("{name}_{k}")).unwrap_or_default();
        figure.push(
            LinePanel::new(format!("position {k}"), "t [s]", format!("{k} [{x_unit}]"))
                .series(Series::xy("master", &t, &col("x_m")).colour(MASTER))
                .series(Series::xy("slave", &t, &col("x_s")).colour(SLAVE).dash(Dash::Dashed))
                .series(
                    Series::xy("direct manipulation", &t, &col("x_d"))
                        .colour(DIRECT)
                        .dash(Dash::Dotted),
                ),
        );
        figure.push(
            LinePanel::new(format!("force {k}"), "t [s]", format!("f_{k} [{f_unit}]"))
                .series(Series::xy(format!("master (max |tau_m| = {tau_m:.3} {unit})"), &t, &col("f_m")).colour(MASTER))
                .series(
                    Series::xy(format!("slave (max |tau_s| = {tau_s:.3} {unit})"), &t, &col("f_s"))
                        .colour(SLAVE)
                        .dash(Dash::Dashed),
                )
                .series(
                    Series::xy("direct manipulation", &t, &col("f_d"))
                        .colour(DIRECT)
                        .dash(Dash::Dotted),
                ),
        );
    }
    figure
        .write(out, &spec.name)
        .map(|_| ())
        .map_err(|e| plot_error(out, e))?;
    Ok(())
}

/// Without the `plot` feature no figure is written.
#[cfg(not(feature = "plot"))]
pub(crate) fn write_plots(spec: &ScenarioSpec, run: &Run, out: &Path) -> Result<(), Error> {
    let _ = (spec, run, out, torque_unit(spec), components(run), max_torque(run, "m"));
    Ok(())
}

/// Several runs compared in one figure (`symdyn simulate A.yaml B.yaml ...`):
/// per task component, the position error `x_m - x_s`, the force
/// difference `f_m - f_s` and the force the operator feels `f_m`, one line
/// per scenario.
#[cfg(feature = "plot")]
pub(crate) fn write_comparison(runs: &[(ScenarioSpec, Run)], out: &Path) -> Result<(), Error> {
    use crate::plot::{Figure, LinePanel, Series};
    let Some((first, first_run)) = runs.first() else {
        return Ok(());
    };
    let mut figure = Figure::new()
        .title(format!("{} scenarios compared", runs.len()))
        .columns(3);
    for (k, x_unit, f_unit) in components(first_run) {
        let mut panels = [
            LinePanel::new(format!("position error {k}"), "t [s]", format!("x_m - x_s [{x_unit}]")),
            LinePanel::new(
                format!("force difference {k}"),
                "t [s]",
                format!("f_m - f_s [{f_unit}]"),
            ),
            LinePanel::new(format!("operator's force {k}"), "t [s]", format!("f_m [{f_unit}]")),
        ];
        for (i, (spec, run)) in runs.iter().enumerate() {
            let t = run.column("t").unwrap_or_default();
            let col = |name: &str| run.column(&format!("{name}_{k}")).unwrap_or_default();
            let diff = |a: &str, b: &str| -> Vec<f64> { col(a).iter().zip(col(b)).map(|(a, b)| a - b).collect() };
            let name = spec.name.clone();
            panels[0].push(Series::xy(name.clone(), &t, &diff("x_m", "x_s")).colour(i));
            panels[1].push(Series::xy(name.clone(), &t, &diff("f_m", "f_s")).colour(i));
            panels[2].push(Series::xy(name, &t, &col("f_m")).colour(i));
        }
        for p in panels {
            figure.push(p);
        }
    }
    let _ = first;
    figure
        .write(out, "comparison")
        .map(|_| ())
        .map_err(|e| plot_error(out, e))?;
    Ok(())
}

/// Without the `plot` feature no figure is written.
#[cfg(not(feature = "plot"))]
pub(crate) fn write_comparison(runs: &[(ScenarioSpec, Run)], out: &Path) -> Result<(), Error> {
    let _ = (runs, out);
    Ok(())
}

/// A plotting failure as the command reports it.
#[cfg(feature = "plot")]
pub(crate) fn plot_error(out: &Path, e: crate::plot::PlotError) -> Error {
    match e {
        crate::plot::PlotError::Io { path, source } => Error::Io {
            path,
            action: "write the plot",
            error: source,
        },
        other => Error::Simulation {
            file: out.display().to_string(),
            message: other.to_string(),
        },
    }
}
