//! `symdyn::plot`: figures written as SVG and PNG, checked by their bytes, and
//! the promise that plotters stays out of the build.rs and macro paths.

use std::path::{Path, PathBuf};
use std::process::Command;

use symdyn::plot::{DIRECT, Dash, Figure, HeatMap, Legend, LinePanel, MASTER, PlotError, SLAVE, Scale, Series};

/// A fresh, empty directory for one test, removed by [`Scratch`]'s drop
/// unless `SYMDYN_KEEP_PLOTS` is set (to look at the figures).
struct Scratch(PathBuf);

impl Scratch {
    fn new(test: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("symdyn-plot-{}-{test}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Scratch(dir)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if std::env::var_os("SYMDYN_KEEP_PLOTS").is_some() {
            return;
        }
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The names of the files in `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// A minimal well-formedness check: an `<svg` root after an optional XML
/// declaration, every element closed in order, `</svg>` last, and each of
/// `texts` present as character data.
fn check_svg(path: &Path, texts: &[&str]) -> String {
    let svg = std::fs::read_to_string(path).unwrap();
    let body = svg.trim();
    assert!(
        body.starts_with("<svg") || body.starts_with("<?xml"),
        "{}: no <svg root",
        path.display()
    );
    assert!(body.ends_with("</svg>"), "{}: does not end with </svg>", path.display());
    let mut open: Vec<&str> = Vec::new();
    let mut rest = body;
    let mut roots = 0;
    while let Some(i) = rest.find('<') {
        rest = &rest[i..];
        let end = rest
            .find('>')
            .unwrap_or_else(|| panic!("{}: unclosed tag", path.display()));
        let tag = &rest[1..end];
        rest = &rest[end + 1..];
        if tag.starts_with('?') || tag.starts_with('!') {
            continue;
        }
        if let Some(name) = tag.strip_prefix('/') {
            assert_eq!(
                open.pop(),
                Some(name.trim()),
                "{}: mismatched </{name}>",
                path.display()
            );
        } else {
            let name = tag.split(|c: char| c.is_whitespace() || c == '/').next().unwrap();
            if open.is_empty() {
                assert_eq!(name, "svg", "{}: the root is <{name}>", path.display());
                roots += 1;
            }
            if !tag.ends_with('/') {
                open.push(name);
            }
        }
    }
    assert!(
        open.is_empty() && roots == 1,
        "{}: unbalanced: {open:?}",
        path.display()
    );
    for text in texts {
        assert!(
            svg.contains(&format!(">\n{text}\n</text>")),
            "{}: no text `{text}`",
            path.display()
        );
    }
    svg
}

/// The PNG signature and the IHDR chunk's width and height.
fn check_png(path: &Path, size: (u32, u32)) {
    let png = std::fs::read(path).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{}: not a PNG", path.display());
    assert_eq!(&png[12..16], b"IHDR", "{}: IHDR is not first", path.display());
    let be = |b: &[u8]| u32::from_be_bytes(b.try_into().unwrap());
    assert_eq!(
        (be(&png[16..20]), be(&png[20..24])),
        size,
        "{}: IHDR size",
        path.display()
    );
}

fn time_figure() -> Figure {
    let t: Vec<f64> = (0..=2000).map(|k| k as f64 * 1e-3).collect();
    let wave = |delay: f64, a: f64| -> Vec<f64> {
        t.iter()
            .map(|t| a * (0.5 - 0.5 * (2.0 * std::f64::consts::PI * 2.0 * (t - delay).max(0.0)).cos()))
            .collect()
    };
    Figure::new()
        .title("Chapter 3, case 1: intervenient impedance")
        .panel(
            LinePanel::new("Positions", "t [s]", "x [m]")
                .series(Series::xy("master", &t, &wave(0.0, 0.05)).colour(MASTER))
                .series(
                    Series::xy("slave", &t, &wave(0.01, 0.048))
                        .colour(SLAVE)
                        .dash(Dash::Dashed),
                )
                .series(
                    Series::xy("direct", &t, &wave(0.0, 0.052))
                        .colour(DIRECT)
                        .dash(Dash::Dotted),
                ),
        )
        .panel(
            LinePanel::new("Forces", "t [s]", "f [N]")
                .legend(Legend::UpperLeft)
                .series(
                    Series::xy("max |tau_m| = 7.74 N, the operator's hand force", &t, &wave(0.0, 5.0)).colour(MASTER),
                )
                .series(
                    Series::xy("f_s (environment)", &t, &wave(0.02, 4.8))
                        .colour(SLAVE)
                        .dash(Dash::Dashed),
                ),
        )
}

fn frequency_figure() -> Figure {
    let w: Vec<f64> = (0..=400).map(|k| 10f64.powf(-3.0 + 8.0 * k as f64 / 400.0)).collect();
    let g: Vec<f64> = w.iter().map(|w| 1.0 / (1.0 + (w / 10.0).powi(2)).sqrt()).collect();
    let sigma: Vec<f64> = w.iter().map(|w| 1.0 + 0.2 / (1.0 + (w / 30.0 - 1.0).powi(2))).collect();
    Figure::new()
        .panel(
            LinePanel::new("Bode magnitude", "w [rad/s]", "|G(jw)|")
                .x_scale(Scale::Log)
                .y_scale(Scale::Log)
                .series(Series::xy("|G_p|", &w, &g).colour(MASTER)),
        )
        .panel(
            LinePanel::new("Scattering matrix", "w [rad/s]", "sigma_max(S(jw))")
                .x_scale(Scale::Log)
                .series(Series::xy("sigma_max", &w, &sigma).colour(SLAVE))
                .series(
                    Series::new("passivity bound", [(1e-3, 1.0), (1e5, 1.0)])
                        .colour(6)
                        .dash(Dash::Dashed),
                ),
        )
}

fn heat_map_figure() -> Figure {
    // A planar 2R arm of links 1 and 0.8 over a square: sqrt(det(J J^T)) = l1 l2 |sin q2|,
    // NaN out of reach.
    let (l1, l2) = (1.0, 0.8);
    let map = HeatMap::new("Manipulability", "x [m]", "y [m]", "w [m^2]").sample(
        (-2.0, 2.0),
        (-2.0, 2.0),
        (80, 80),
        |x, y| {
            let c2 = (x * x + y * y - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
            if c2.abs() > 1.0 {
                f64::NAN
            } else {
                l1 * l2 * (1.0 - c2 * c2).sqrt()
            }
        },
    );
    Figure::new().size(900, 800).panel(map)
}

#[test]
fn a_two_panel_time_figure_writes_an_svg_and_a_1200_px_png() {
    let dir = Scratch::new("time");
    let figure = time_figure();
    let written = figure.write(&dir.0, "positions").unwrap();
    assert_eq!(written.svg, dir.0.join("positions.svg"));
    assert_eq!(written.png, dir.0.join("positions.png"));
    check_svg(
        &written.svg,
        &[
            "Chapter 3, case 1: intervenient impedance",
            "Positions",
            "Forces",
            "t [s]",
            "x [m]",
            "f [N]",
            "master",
            "slave",
            "direct",
            "max |tau_m| = 7.74 N, the operator&apos;s hand force",
        ],
    );
    assert_eq!(figure.pixel_size().0, 1200);
    check_png(&written.png, figure.pixel_size());
    // Only the two files: no temporary left behind.
    assert_eq!(listing(&dir.0), ["positions.png", "positions.svg"]);
}

#[test]
fn a_log_frequency_figure_and_a_heat_map_write() {
    let dir = Scratch::new("frequency");
    let figure = frequency_figure();
    let written = figure.write(&dir.0, "bode").unwrap();
    let svg = check_svg(
        &written.svg,
        &["w [rad/s]", "|G(jw)|", "sigma_max(S(jw))", "passivity bound"],
    );
    // Decades labelled on the log axes, both ends included: 0.001 on both
    // panels' w axes and on the Bode panel's |G| axis.
    let ticks = |t: &str| svg.matches(&format!(">\n{t}\n</text>")).count();
    assert_eq!(
        (ticks("0.001"), ticks("1e5"), ticks("1e-5"), ticks("100")),
        (3, 2, 1, 2)
    );
    check_png(&written.png, figure.pixel_size());

    let figure = heat_map_figure();
    let written = figure.write(&dir.0, "manipulability").unwrap();
    check_svg(&written.svg, &["Manipulability", "x [m]", "y [m]", "w [m^2]"]);
    check_png(&written.png, (900, 800));
    assert_eq!(
        listing(&dir.0),
        ["bode.png", "bode.svg", "manipulability.png", "manipulability.svg"]
    );
}

#[test]
fn the_same_figure_gives_the_same_bytes() {
    let (a, b) = (Scratch::new("same-a"), Scratch::new("same-b"));
    for figure in [time_figure(), frequency_figure(), heat_map_figure()] {
        let first = figure.write(&a.0, "f").unwrap();
        let second = figure.write(&b.0, "f").unwrap();
        for (x, y) in [(&first.svg, &second.svg), (&first.png, &second.png)] {
            assert!(
                std::fs::read(x).unwrap() == std::fs::read(y).unwrap(),
                "{} differs",
                x.display()
            );
        }
        assert_eq!(figure.to_svg().unwrap(), std::fs::read_to_string(&first.svg).unwrap());
    }
}

#[test]
fn nan_inf_empty_and_constant_series_draw_without_panicking() {
    let dir = Scratch::new("degenerate");
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let broken = [
        (0.0, 1.0),
        (1.0, nan),
        (2.0, 2.0),
        (3.0, 3.0),
        (inf, 1.0),
        (4.0, -inf),
        (5.0, 0.5),
        (6.0, 0.7),
    ];
    let figure = Figure::new()
        .columns(2)
        .panel(LinePanel::new("NaN and inf", "t [s]", "x [m]").series(Series::new("broken", broken)))
        .panel(LinePanel::new("Empty", "t [s]", "x [m]").series(Series::new("nothing", [])))
        .panel(LinePanel::new("No series at all", "t [s]", "x [m]"))
        .panel(LinePanel::new("Constant", "t [s]", "f [N]").series(Series::new("zero", [(0.0, 0.0), (1.0, 0.0)])))
        .panel(LinePanel::new("One point", "t [s]", "f [N]").series(Series::new("alone", [(2.0, 3.0)])))
        .panel(
            LinePanel::new("Log of non-positive", "w [rad/s]", "|G|")
                .x_scale(Scale::Log)
                .y_scale(Scale::Log)
                .series(Series::new(
                    "mostly bad",
                    [(0.0, 1.0), (-1.0, 2.0), (1.0, 0.0), (nan, 3.0), (10.0, 10.0)],
                )),
        )
        .panel(
            LinePanel::new("Clipped", "t [s]", "x [m]")
                .x_range(1.0, 2.0)
                .y_range(-4.0, 4.0)
                .series(Series::new("big", [(0.0, -5.0), (1.5, 5.0), (3.0, -5.0)])),
        )
        .panel(HeatMap::new("All blank", "x [m]", "y [m]", "w [m^2]").grid((0.0, 1.0), (0.0, 1.0), 2, vec![nan; 4]))
        .panel(HeatMap::new("Constant", "x [m]", "y [m]", "w [m^2]").grid((0.0, 1.0), (0.0, 1.0), 2, vec![0.5; 4]));
    let written = figure.write(&dir.0, "degenerate").unwrap();
    check_svg(&written.svg, &["NaN and inf", "Empty", "Constant", "All blank"]);
    check_png(&written.png, (1200, 5 * 420));
}

#[test]
fn a_missing_directory_is_an_error_and_leaves_no_file() {
    let dir = Scratch::new("missing");
    let missing = dir.0.join("not-there");
    let error = time_figure().write(&missing, "positions").unwrap_err();
    match &error {
        PlotError::Io { path, source } => {
            assert_eq!(path, &missing.join("positions.svg"));
            assert_eq!(source.kind(), std::io::ErrorKind::NotFound);
        }
        other => panic!("expected an I/O error, got {other:?}"),
    }
    assert!(error.to_string().contains("not-there/positions.svg"), "{error}");
    assert!(!missing.exists());
    assert!(listing(&dir.0).is_empty());
}

#[test]
fn bad_descriptions_are_errors_before_anything_is_written() {
    let dir = Scratch::new("invalid");
    let invalid = |figure: Figure, name: &str| match figure.write(&dir.0, name) {
        Err(PlotError::Invalid(why)) => why,
        other => panic!("expected PlotError::Invalid, got {other:?}"),
    };
    let lines = || LinePanel::new("p", "t [s]", "x [m]");
    assert!(invalid(Figure::new(), "f").contains("no panels"));
    assert!(invalid(Figure::new().panel(lines()), "../escape").contains("not a plain file name"));
    assert!(invalid(Figure::new().panel(lines().x_range(1.0, 1.0)), "f").contains("x range"));
    assert!(invalid(Figure::new().panel(lines().y_scale(Scale::Log).y_range(0.0, 1.0)), "f").contains("y range"));
    let ragged = HeatMap::new("ragged", "x [m]", "y [m]", "w").grid((0.0, 1.0), (0.0, 1.0), 3, vec![1.0; 5]);
    assert!(invalid(Figure::new().panel(ragged), "f").contains("5 values do not fill rows of 3"));
    assert!(listing(&dir.0).is_empty());
}

/// DESIGN.md: plotting is a leaf that nothing in the build.rs/macro path
/// depends on. The macro crate (with its build dependencies) and the
/// generated crate's build script must not pull plotters in through symdyn's
/// default features; the symdyn binary's own tree does have it (so the check
/// would see it). `cargo tree --offline` takes well under a second.
#[test]
fn plotters_stays_out_of_the_build_script_and_macro_paths() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let tree = |args: &[&str]| -> String {
        let out = Command::new(env!("CARGO"))
            .args(["tree", "--offline", "--prefix", "none"])
            .args(args)
            .current_dir(root)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "cargo tree {args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let has_plotters = |text: &str| text.lines().any(|l| l.starts_with("plotters"));
    let macros = tree(&["-p", "symdyn-macros", "-e", "normal,build"]);
    assert!(
        macros.contains("symdyn v") && !has_plotters(&macros),
        "symdyn-macros:\n{macros}"
    );
    let generated = tree(&["-p", "symdyn-generated", "-e", "normal,build"]);
    assert!(
        generated.contains("symdyn v") && !has_plotters(&generated),
        "symdyn-generated:\n{generated}"
    );
    assert!(
        has_plotters(&tree(&["-p", "symdyn", "-e", "normal"])),
        "the check would not see plotters"
    );
}
