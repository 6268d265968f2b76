//! Figures for the simulation and analysis results: SVG and PNG, pure Rust.
//!
//! A leaf that knows no robot: it takes plain numbers. A [`Figure`] is a grid
//! of [`Panel`]s (one column by default, so panels stack vertically); a panel
//! is either a [`LinePanel`] (line [`Series`] over linear or logarithmic axes,
//! for time traces and Bode-like frequency plots) or a [`HeatMap`] (values over
//! a rectangle of the plane with a colour bar, for indices over a work area).
//! [`Figure::write`] writes `DIR/NAME.svg` and `DIR/NAME.png`, each through a
//! temporary file in `DIR` and a rename, so a failure never leaves half a file.
//!
//! Text is drawn with the vendored DejaVu Sans (`codegen/assets/`), so no
//! system font or font library is needed; the same figure gives the same bytes
//! every time. Colours come from a fixed palette by index ([`PALETTE`],
//! [`MASTER`], [`SLAVE`], [`DIRECT`]) so that an arm has one colour in every
//! figure.
//!
//! ```
//! use symdyn::plot::{Dash, Figure, LinePanel, Scale, Series, DIRECT, MASTER, SLAVE};
//! let t: Vec<f64> = (0..=200).map(|k| k as f64 * 0.01).collect();
//! let x_m: Vec<f64> = t.iter().map(|t| 0.1 * t.sin()).collect();
//! let x_s: Vec<f64> = t.iter().map(|t| 0.1 * (t - 0.05).sin()).collect();
//! let figure = Figure::new()
//!     .title("Chapter 3, case 1")
//!     .panel(
//!         LinePanel::new("Positions", "t [s]", "x [m]")
//!             .series(Series::xy("master", &t, &x_m).colour(MASTER))
//!             .series(Series::xy("slave", &t, &x_s).colour(SLAVE).dash(Dash::Dashed)),
//!     )
//!     .panel(
//!         LinePanel::new("Sensitivity", "w [rad/s]", "|G|")
//!             .x_scale(Scale::Log)
//!             .y_scale(Scale::Log)
//!             .series(Series::new("direct", [(1e-3, 1.0), (1e5, 1e-4)]).colour(DIRECT)),
//!     );
//! let svg = figure.to_svg().unwrap();
//! assert!(svg.contains("x [m]") && svg.trim_end().ends_with("</svg>"));
//! // figure.write(Path::new("out"), "positions") writes out/positions.svg and out/positions.png.
//! ```

use std::fmt;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicU64, Ordering};

use plotters::backend::{BitMapBackend, DrawingBackend, SVGBackend};
use plotters::chart::{ChartBuilder, LabelAreaPosition, SeriesLabelPosition};
use plotters::coord::Shift;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::drawing::{DrawingArea, DrawingAreaErrorKind, IntoDrawingArea};
use plotters::element::{DashedPathElement, PathElement, Rectangle};
use plotters::series::DashedLineSeries;
use plotters::style::{BLACK, Color, FontStyle, RGBColor, ShapeStyle, TextStyle, WHITE};

/// DejaVu Sans 2.37, its licence beside it in `codegen/assets/`.
static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// The family every text is drawn in; the font above is registered under it.
const FAMILY: &str = "sans-serif";

/// An axis range, low to high.
type Span = (f64, f64);

/// Text sizes in pixels.
const FIGURE_TITLE_PX: u32 = 30;
const PANEL_TITLE_PX: u32 = 22;
const AXIS_LABEL_PX: u32 = 19;
const TICK_PX: u32 = 16;
const LEGEND_PX: u32 = 16;
/// Line width of a series in pixels.
const LINE_PX: u32 = 2;
/// Width of a heat map's colour bar strip (bar, ticks and label) in pixels.
const COLOUR_BAR_PX: u32 = 150;

/// The fixed series palette, in RGB: Okabe and Ito's colour-blind-safe colours
/// (blue, vermillion, bluish green, orange, reddish purple, sky blue, black,
/// yellow). [`Series::colour`] indexes it modulo its length.
pub const PALETTE: [(u8, u8, u8); 8] = [
    (0, 114, 178),
    (213, 94, 0),
    (0, 158, 115),
    (230, 159, 0),
    (204, 121, 167),
    (86, 180, 233),
    (0, 0, 0),
    (240, 228, 66),
];

/// Palette index of the master arm's series (blue) in every figure.
pub const MASTER: usize = 0;
/// Palette index of the slave arm's series (vermillion) in every figure.
pub const SLAVE: usize = 1;
/// Palette index of the direct-manipulation reference (bluish green) in every figure.
pub const DIRECT: usize = 2;

/// Why a figure could not be drawn or written.
#[derive(Debug)]
#[non_exhaustive]
pub enum PlotError {
    /// Creating, writing or renaming a file failed; `path` is the file that was
    /// to be written (`DIR/NAME.svg` or `DIR/NAME.png`). Nothing is left at
    /// `path` or beside it that was not there before.
    Io {
        /// The file that was to be written.
        path: PathBuf,
        /// What the operating system said.
        source: io::Error,
    },
    /// The figure cannot be drawn as described: no panels, a heat map whose
    /// values do not fill whole rows, an empty or non-finite axis range, a
    /// non-positive range on a log axis, a file name that is not a plain name.
    Invalid(String),
    /// The drawing library failed (a font or backend error), with its message.
    Draw(String),
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlotError::Io { path, source } => write!(f, "{}: {source}", path.display()),
            PlotError::Invalid(why) => write!(f, "cannot draw the figure: {why}"),
            PlotError::Draw(why) => write!(f, "drawing the figure failed: {why}"),
        }
    }
}

impl std::error::Error for PlotError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            PlotError::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

/// How a series' line is drawn.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Dash {
    /// A continuous line.
    #[default]
    Solid,
    /// Dashes of 10 px with 6 px gaps.
    Dashed,
    /// Dots: 3 px with 4 px gaps.
    Dotted,
}

/// How an axis maps values to positions.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Scale {
    /// Evenly spaced values.
    #[default]
    Linear,
    /// Evenly spaced decades (base 10). Values that are not positive are not
    /// drawn; an automatic range is widened to whole decades.
    Log,
}

/// Where a line panel's legend box sits inside its plotting area.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Legend {
    /// Upper right corner.
    #[default]
    UpperRight,
    /// Upper left corner.
    UpperLeft,
    /// Lower right corner.
    LowerRight,
    /// Lower left corner.
    LowerLeft,
    /// No legend, even if series have names.
    Hidden,
}

/// One line of a [`LinePanel`]: points joined in order.
///
/// A point with a NaN or infinite coordinate (or, on a log axis, a coordinate
/// that is not positive) is not drawn and breaks the line there.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    name: String,
    points: Vec<(f64, f64)>,
    colour: Option<usize>,
    dash: Dash,
}

impl Series {
    /// A solid series named `name` (the legend's free text, e.g.
    /// `"max |tau_m| = 7.74 N"`; empty: no legend entry) through `points`
    /// (x, y).
    pub fn new(name: impl Into<String>, points: impl IntoIterator<Item = (f64, f64)>) -> Self {
        Series {
            name: name.into(),
            points: points.into_iter().collect(),
            colour: None,
            dash: Dash::Solid,
        }
    }

    /// A series through `(x[k], y[k])`, as far as the shorter slice goes
    /// (e.g. the `t` column of a trace and one other column).
    pub fn xy(name: impl Into<String>, x: &[f64], y: &[f64]) -> Self {
        Self::new(name, x.iter().copied().zip(y.iter().copied()))
    }

    /// Colour from [`PALETTE`] by `index` (modulo its length; e.g. [`MASTER`]).
    /// Without it a series takes its position in the panel.
    pub fn colour(mut self, index: usize) -> Self {
        self.colour = Some(index);
        self
    }

    /// Line style (default [`Dash::Solid`]).
    pub fn dash(mut self, dash: Dash) -> Self {
        self.dash = dash;
        self
    }
}

/// A panel of line series with a title, axis labels and a legend.
#[derive(Clone, Debug, PartialEq)]
pub struct LinePanel {
    title: String,
    x_label: String,
    y_label: String,
    x_scale: Scale,
    y_scale: Scale,
    x_range: Option<(f64, f64)>,
    y_range: Option<(f64, f64)>,
    legend: Legend,
    series: Vec<Series>,
}

impl LinePanel {
    /// An empty panel: its title and axis labels with units (e.g. `"t [s]"`,
    /// `"x [m]"`), both axes linear, ranges fitted to the data (x exactly,
    /// y with a 5 % margin), legend upper right.
    pub fn new(title: impl Into<String>, x_label: impl Into<String>, y_label: impl Into<String>) -> Self {
        LinePanel {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
            x_range: None,
            y_range: None,
            legend: Legend::UpperRight,
            series: Vec::new(),
        }
    }

    /// Adds a series (drawn in the order added, later on top).
    pub fn series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// Adds a series to a panel held in a variable.
    pub fn push(&mut self, series: Series) {
        self.series.push(series);
    }

    /// The x axis' scale (e.g. [`Scale::Log`] for a frequency axis).
    pub fn x_scale(mut self, scale: Scale) -> Self {
        self.x_scale = scale;
        self
    }

    /// The y axis' scale (e.g. [`Scale::Log`] for a magnitude |G|).
    pub fn y_scale(mut self, scale: Scale) -> Self {
        self.y_scale = scale;
        self
    }

    /// A fixed x range instead of the data's; lines are clipped to it.
    pub fn x_range(mut self, low: f64, high: f64) -> Self {
        self.x_range = Some((low, high));
        self
    }

    /// A fixed y range instead of the data's; lines are clipped to it.
    pub fn y_range(mut self, low: f64, high: f64) -> Self {
        self.y_range = Some((low, high));
        self
    }

    /// Where the legend goes (default [`Legend::UpperRight`]). A legend is
    /// drawn only if some series has a name; its box fits the longest name.
    pub fn legend(mut self, legend: Legend) -> Self {
        self.legend = legend;
        self
    }
}

/// Values on a regular grid of cells over a rectangle of the plane, coloured
/// by a fixed map (viridis: dark blue low, yellow high) beside a colour bar.
/// Cells with a NaN or infinite value are left blank (e.g. points out of
/// reach).
#[derive(Clone, Debug, PartialEq)]
pub struct HeatMap {
    title: String,
    x_label: String,
    y_label: String,
    value_label: String,
    x_range: (f64, f64),
    y_range: (f64, f64),
    nx: usize,
    values: Vec<f64>,
    value_range: Option<(f64, f64)>,
}

impl HeatMap {
    /// An empty heat map (set its cells with [`grid`](Self::grid) or
    /// [`sample`](Self::sample)): title, axis labels (e.g. `"x [m]"`) and the
    /// colour bar's label (e.g. `"w [m^2]"`).
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        value_label: impl Into<String>,
    ) -> Self {
        HeatMap {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            value_label: value_label.into(),
            x_range: (0.0, 1.0),
            y_range: (0.0, 1.0),
            nx: 0,
            values: Vec::new(),
            value_range: None,
        }
    }

    /// The cells: `x_range` and `y_range` split into `nx` columns and
    /// `values.len() / nx` rows; `values` row by row, the first row at the
    /// bottom (lowest y), each row from low x to high x, so cell (i, j) spans
    /// x in `[x0 + i dx, x0 + (i + 1) dx]`, y likewise, value
    /// `values[j * nx + i]`. Drawing fails with [`PlotError::Invalid`] if
    /// `values` does not fill whole rows.
    pub fn grid(mut self, x_range: (f64, f64), y_range: (f64, f64), nx: usize, values: Vec<f64>) -> Self {
        self.x_range = x_range;
        self.y_range = y_range;
        self.nx = nx;
        self.values = values;
        self
    }

    /// The cells `cells = (nx, ny)` over the ranges, each valued `f(x, y)` at
    /// its centre (called row by row from the bottom, in the order of
    /// [`grid`](Self::grid)).
    pub fn sample(
        self,
        x_range: (f64, f64),
        y_range: (f64, f64),
        cells: (usize, usize),
        mut f: impl FnMut(f64, f64) -> f64,
    ) -> Self {
        let (nx, ny) = cells;
        let dx = (x_range.1 - x_range.0) / nx as f64;
        let dy = (y_range.1 - y_range.0) / ny as f64;
        let mut values = Vec::with_capacity(nx * ny);
        for j in 0..ny {
            for i in 0..nx {
                values.push(f(x_range.0 + (i as f64 + 0.5) * dx, y_range.0 + (j as f64 + 0.5) * dy));
            }
        }
        self.grid(x_range, y_range, nx, values)
    }

    /// A fixed colour scale (values below `low` take the lowest colour, above
    /// `high` the highest) instead of the finite values' minimum and maximum,
    /// so that several maps compare.
    pub fn value_range(mut self, low: f64, high: f64) -> Self {
        self.value_range = Some((low, high));
        self
    }
}

/// One cell of a [`Figure`]'s grid.
#[derive(Clone, Debug, PartialEq)]
pub enum Panel {
    /// Line series.
    Lines(LinePanel),
    /// A heat map with its colour bar.
    HeatMap(HeatMap),
}

impl From<LinePanel> for Panel {
    fn from(panel: LinePanel) -> Self {
        Panel::Lines(panel)
    }
}

impl From<HeatMap> for Panel {
    fn from(map: HeatMap) -> Self {
        Panel::HeatMap(map)
    }
}

/// Panels in a grid filled row by row (one column by default: stacked
/// vertically), under an optional title.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    title: Option<String>,
    panels: Vec<Panel>,
    columns: usize,
    width: u32,
    panel_height: u32,
}

impl Default for Figure {
    fn default() -> Self {
        Figure {
            title: None,
            panels: Vec::new(),
            columns: 1,
            width: 1200,
            panel_height: 420,
        }
    }
}

/// The files [`Figure::write`] wrote.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Written {
    /// `DIR/NAME.svg`.
    pub svg: PathBuf,
    /// `DIR/NAME.png`.
    pub png: PathBuf,
}

impl Figure {
    /// An empty figure: no title, one column, 1200 px wide, 420 px per row of
    /// panels.
    pub fn new() -> Self {
        Self::default()
    }

    /// A title above all panels.
    pub fn title(mut self, title: impl Into<String>) -> Self {
        self.title = Some(title.into());
        self
    }

    /// Adds a panel (a [`LinePanel`] or a [`HeatMap`]) at the next cell.
    pub fn panel(mut self, panel: impl Into<Panel>) -> Self {
        self.panels.push(panel.into());
        self
    }

    /// Adds a panel to a figure held in a variable.
    pub fn push(&mut self, panel: impl Into<Panel>) {
        self.panels.push(panel.into());
    }

    /// Panels per row (at least 1; default 1).
    pub fn columns(mut self, columns: usize) -> Self {
        self.columns = columns.max(1);
        self
    }

    /// The width of the whole figure and the height of one row of panels, in
    /// pixels (SVG user units and PNG pixels alike; at least 200 each).
    pub fn size(mut self, width: u32, panel_height: u32) -> Self {
        self.width = width.max(200);
        self.panel_height = panel_height.max(200);
        self
    }

    /// Width and height of the drawn figure in pixels: the width set by
    /// [`size`](Self::size), and the rows of panels plus the title's band.
    pub fn pixel_size(&self) -> (u32, u32) {
        let rows = self.panels.len().div_ceil(self.columns).max(1) as u32;
        let title = if self.title.is_some() { FIGURE_TITLE_PX * 2 } else { 0 };
        (self.width, title + rows * self.panel_height)
    }

    /// The figure as an SVG document (text as `<text>` elements in the
    /// `sans-serif` family, laid out with DejaVu Sans metrics).
    pub fn to_svg(&self) -> Result<String, PlotError> {
        self.check()?;
        register_font()?;
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, self.pixel_size()).into_drawing_area();
            self.draw(&root).map_err(PlotError::Draw)?;
            root.present().map_err(|e| PlotError::Draw(e.to_string()))?;
        }
        Ok(svg)
    }

    /// Writes `dir/name.svg` and `dir/name.png` (the PNG as wide as
    /// [`pixel_size`](Self::pixel_size), 1200 px by default), replacing files
    /// of those names. Each is written to a temporary file in `dir` and renamed
    /// into place, so a failure never leaves half a file (the SVG is written
    /// first: if only the PNG fails, the whole new SVG stays). `dir` must
    /// exist; `name` is a plain file stem (no path separator).
    pub fn write(&self, dir: &Path, name: &str) -> Result<Written, PlotError> {
        if name.is_empty() || name == "." || name == ".." || name.contains(['/', '\\', '\0']) {
            return Err(PlotError::Invalid(format!("`{name}` is not a plain file name")));
        }
        let svg_text = self.to_svg()?;
        let svg = dir.join(format!("{name}.svg"));
        replace_via_temp(&svg, |tmp| {
            fs::write(tmp, svg_text.as_bytes()).map_err(|source| PlotError::Io {
                path: svg.clone(),
                source,
            })
        })?;
        let png = dir.join(format!("{name}.png"));
        replace_via_temp(&png, |tmp| {
            let root = BitMapBackend::new(tmp, self.pixel_size()).into_drawing_area();
            self.draw(&root).map_err(PlotError::Draw)?;
            root.present()
                .map_err(|e| PlotError::Draw(format!("{}: {e}", png.display())))
        })?;
        Ok(Written { svg, png })
    }

    /// Everything [`PlotError::Invalid`] can say about the description,
    /// before anything is drawn or written.
    fn check(&self) -> Result<(), PlotError> {
        if self.panels.is_empty() {
            return Err(PlotError::Invalid("the figure has no panels".into()));
        }
        for panel in &self.panels {
            match panel {
                Panel::Lines(p) => {
                    p.ranges()?;
                }
                Panel::HeatMap(h) => {
                    h.shape()?;
                }
            }
        }
        Ok(())
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let area = match &self.title {
            Some(title) => root.titled(title, font(FIGURE_TITLE_PX)).map_err(|e| e.to_string())?,
            None => root.clone(),
        };
        let rows = self.panels.len().div_ceil(self.columns);
        for (panel, cell) in self.panels.iter().zip(area.split_evenly((rows, self.columns))) {
            match panel {
                Panel::Lines(p) => p.draw(&cell)?,
                Panel::HeatMap(h) => h.draw(&cell)?,
            }
        }
        Ok(())
    }
}

fn font(px: u32) -> TextStyle<'static> {
    TextStyle::from((FAMILY, px as f64))
}

/// Registers the vendored font once per process (plotters keeps a global table).
fn register_font() -> Result<(), PlotError> {
    static DONE: OnceLock<bool> = OnceLock::new();
    let ok = *DONE.get_or_init(|| plotters::style::register_font(FAMILY, FontStyle::Normal, FONT).is_ok());
    if ok {
        Ok(())
    } else {
        Err(PlotError::Draw("the vendored DejaVu Sans does not parse".into()))
    }
}

/// Writes `target` by `fill`ing a new temporary file beside it and renaming it
/// into place; on any failure the temporary file is removed.
fn replace_via_temp(target: &Path, fill: impl FnOnce(&Path) -> Result<(), PlotError>) -> Result<(), PlotError> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let io = |source: io::Error| PlotError::Io {
        path: target.to_path_buf(),
        source,
    };
    let stem = target.file_stem().unwrap_or_default().to_string_lossy();
    let ext = target.extension().unwrap_or_default().to_string_lossy();
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    // The extension stays last: the PNG encoder picks the format by it.
    let tmp = target.with_file_name(format!(".{stem}.{}-{n}.tmp.{ext}", std::process::id()));
    fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&tmp)
        .map_err(io)?;
    let result = fill(&tmp).and_then(|()| fs::rename(&tmp, target).map_err(io));
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

impl LinePanel {
    /// The axis ranges (in values), checked.
    fn ranges(&self) -> Result<(Span, Span), PlotError> {
        let x = axis_range(
            self.x_scale,
            self.x_range,
            self.series.iter().flat_map(|s| s.points.iter().map(|p| p.0)),
            0.0,
            "x",
        )?;
        let y = axis_range(
            self.y_scale,
            self.y_range,
            self.series.iter().flat_map(|s| s.points.iter().map(|p| p.1)),
            0.05,
            "y",
        )?;
        Ok((x, y))
    }

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        let ((x0, x1), (y0, y1)) = self.ranges().map_err(|e| e.to_string())?;
        let (width, height) = area.dim_in_pixel();
        let x = Axis::new(self.x_scale, x0, x1, width.saturating_sub(140) / 110);
        let y = Axis::new(self.y_scale, y0, y1, height.saturating_sub(120) / 40);
        let window = Window {
            x: (self.x_scale, x.lo, x.hi),
            y: (self.y_scale, y.lo, y.hi),
        };
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, font(PANEL_TITLE_PX))
            .margin(12)
            .margin_right(24)
            .x_label_area_size(56)
            .y_label_area_size(90)
            .build_cartesian_2d(x.clone(), y.clone())
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .axis_desc_style(font(AXIS_LABEL_PX))
            .label_style(font(TICK_PX))
            .x_label_formatter(&|v| x.label(*v))
            .y_label_formatter(&|v| y.label(*v))
            .bold_line_style(BLACK.mix(0.15))
            .light_line_style(BLACK.mix(0.05))
            .draw()
            .map_err(err)?;
        let mut named = false;
        for (k, series) in self.series.iter().enumerate() {
            let (r, g, b) = PALETTE[series.colour.unwrap_or(k) % PALETTE.len()];
            let style = ShapeStyle {
                color: RGBColor(r, g, b).to_rgba(),
                filled: false,
                stroke_width: LINE_PX,
            };
            let runs = window.runs(&series.points);
            let drawn = match series.dash {
                Dash::Solid => chart.draw_series(runs.into_iter().map(|run| PathElement::new(run, style))),
                Dash::Dashed | Dash::Dotted => {
                    let (on, off) = dashes(series.dash);
                    chart.draw_series(
                        runs.into_iter()
                            .flat_map(|run| DashedLineSeries::new(run, on, off, style)),
                    )
                }
            }
            .map_err(err)?;
            if series.name.is_empty() {
                continue;
            }
            named = true;
            let drawn = drawn.label(&series.name);
            match series.dash {
                Dash::Solid => drawn.legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], style)),
                dash => {
                    let (on, off) = dashes(dash);
                    drawn.legend(move |(x, y)| DashedPathElement::new(vec![(x, y), (x + 24, y)], on, off, style))
                }
            };
        }
        let position = match self.legend {
            Legend::UpperRight => SeriesLabelPosition::UpperRight,
            Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
            Legend::LowerRight => SeriesLabelPosition::LowerRight,
            Legend::LowerLeft => SeriesLabelPosition::LowerLeft,
            Legend::Hidden => return Ok(()),
        };
        if named {
            chart
                .configure_series_labels()
                .position(position)
                .margin(10)
                .legend_area_size(30)
                .label_font(font(LEGEND_PX))
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK.mix(0.4))
                .draw()
                .map_err(err)?;
        }
        Ok(())
    }
}

/// Dash and gap lengths in pixels.
fn dashes(dash: Dash) -> (i32, i32) {
    match dash {
        Dash::Dotted => (3, 4),
        _ => (10, 6),
    }
}

/// An axis range: the given one, checked, or one fitted to the drawable values
/// (`margin` of the span added on each side of a linear axis; a log axis
/// widened to whole decades); an empty or zero span widened around its value.
fn axis_range(
    scale: Scale,
    given: Option<(f64, f64)>,
    values: impl Iterator<Item = f64>,
    margin: f64,
    axis: &str,
) -> Result<(f64, f64), PlotError> {
    if let Some((lo, hi)) = given {
        let ok = lo.is_finite() && hi.is_finite() && lo < hi && (scale == Scale::Linear || lo > 0.0);
        return if ok {
            Ok((lo, hi))
        } else {
            Err(PlotError::Invalid(format!(
                "the {axis} range {lo}..{hi} is empty or not drawable on a {scale:?} axis"
            )))
        };
    }
    let drawable = |v: &f64| v.is_finite() && (scale == Scale::Linear || *v > 0.0);
    let (lo, hi) = values
        .filter(drawable)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let range = match scale {
        Scale::Linear => {
            if lo > hi {
                (0.0, 1.0)
            } else if lo == hi {
                let pad = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
                (lo - pad, hi + pad)
            } else {
                let pad = (hi - lo) * margin;
                (lo - pad, hi + pad)
            }
        }
        Scale::Log => {
            if lo > hi {
                (1.0, 10.0)
            } else {
                let (a, b) = (lo.log10().floor(), hi.log10().ceil());
                let b = if b <= a { a + 1.0 } else { b };
                (10f64.powf(a), 10f64.powf(b))
            }
        }
    };
    if (range.1 - range.0).is_finite() && range.0 < range.1 && (scale == Scale::Linear || range.0 > 0.0) {
        Ok(range)
    } else {
        Err(PlotError::Invalid(format!(
            "the {axis} values span more than a float can hold"
        )))
    }
}

/// One axis in axis coordinates (the value on a linear axis, its log10 on a
/// log axis) with its ticks: one coordinate type for every panel, so the
/// drawing code is compiled once per backend.
#[derive(Clone)]
struct Axis {
    scale: Scale,
    lo: f64,
    hi: f64,
    /// Labelled ticks (bold grid lines), in axis coordinates.
    bold: Vec<f64>,
    /// Unlabelled light grid lines, in axis coordinates.
    light: Vec<f64>,
    /// The spacing of linear ticks (in values), for their decimals.
    step: f64,
}

impl Axis {
    /// The axis over the values `lo..hi` with about `target` labelled ticks
    /// (at least 2, at most 12): 1, 2 or 5 times a power of ten apart on a
    /// linear axis; decades (every k-th if there are many) on a log axis, or
    /// linear ticks if the range holds fewer than two decades.
    fn new(scale: Scale, lo: f64, hi: f64, target: u32) -> Self {
        let target = target.clamp(2, 12) as f64;
        let linear = |lo: f64, hi: f64| {
            let step = nice_step((hi - lo) / target);
            let (k0, k1) = ((lo / step - 1e-9).ceil(), (hi / step + 1e-9).floor());
            let bold: Vec<f64> = (0..=(k1 - k0).clamp(-1.0, 1000.0) as i64)
                .map(|k| (k0 + k as f64) * step)
                .collect();
            let sub = step
                / if (step / 10f64.powf(step.log10().floor())).round() == 2.0 {
                    4.0
                } else {
                    5.0
                };
            let (m0, m1) = ((lo / sub - 1e-9).ceil(), (hi / sub + 1e-9).floor());
            let light = (0..=(m1 - m0).clamp(-1.0, 1000.0) as i64)
                .map(|k| (m0 + k as f64) * sub)
                .collect();
            (bold, light, step)
        };
        match scale {
            Scale::Linear => {
                let (bold, light, step) = linear(lo, hi);
                Axis {
                    scale,
                    lo,
                    hi,
                    bold,
                    light,
                    step,
                }
            }
            Scale::Log => {
                let (a, b) = (lo.log10(), hi.log10());
                let (k0, k1) = ((a - 1e-9).ceil() as i64, (b + 1e-9).floor() as i64);
                if k1 > k0 {
                    let every = (((k1 - k0) as f64 / target).ceil() as i64).max(1);
                    let bold = (k0..=k1)
                        .filter(|k| k.rem_euclid(every) == 0)
                        .map(|k| k as f64)
                        .collect();
                    let light = if every == 1 {
                        (k0 - 1..=k1)
                            .flat_map(|k| (2..=9).map(move |m| k as f64 + (m as f64).log10()))
                            .filter(|v| *v >= a && *v <= b)
                            .collect()
                    } else {
                        (k0..=k1)
                            .filter(|k| k.rem_euclid(every) != 0)
                            .map(|k| k as f64)
                            .collect()
                    };
                    Axis {
                        scale,
                        lo: a,
                        hi: b,
                        bold,
                        light,
                        step: 0.0,
                    }
                } else {
                    let (bold, _, step) = linear(lo, hi);
                    let bold = bold.into_iter().filter(|v| *v > 0.0).map(f64::log10).collect();
                    Axis {
                        scale,
                        lo: a,
                        hi: b,
                        bold,
                        light: Vec::new(),
                        step,
                    }
                }
            }
        }
    }

    /// The label of the tick at `a` (axis coordinates): decimals to suit the
    /// tick spacing on a linear axis (scientific beyond 1e6 and below 1e-3);
    /// plain decades 0.001 .. 10000 on a log axis, else 1e-5, 1e5.
    fn label(&self, a: f64) -> String {
        match self.scale {
            Scale::Linear => {
                let big = self.lo.abs().max(self.hi.abs());
                if big >= 1e6 || (big > 0.0 && big < 1e-3) {
                    let digits = (big.log10().floor() - self.step.log10().floor()).clamp(0.0, 6.0) as usize;
                    scientific(a, digits)
                } else {
                    let decimals = (-self.step.log10().floor()).clamp(0.0, 12.0) as usize;
                    trimmed(format!("{a:.decimals$}"))
                }
            }
            Scale::Log => {
                let k = a.round();
                if (a - k).abs() < 1e-9 {
                    if (-3.0..=4.0).contains(&k) {
                        let decimals = (-k).max(0.0) as usize;
                        format!("{:.decimals$}", 10f64.powf(k))
                    } else {
                        format!("1e{k}")
                    }
                } else {
                    let v = 10f64.powf(a);
                    if (1e-3..1e5).contains(&v) {
                        let decimals = (2.0 - a.floor()).max(0.0) as usize;
                        trimmed(format!("{v:.decimals$}"))
                    } else {
                        scientific(v, 2)
                    }
                }
            }
        }
    }
}

impl Ranged for Axis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    /// As plotters' own `f64` axis maps.
    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let along = (value - self.lo) / (self.hi - self.lo);
        let pixels = limit.1 - limit.0;
        if pixels == 0 || !along.is_finite() {
            return if along < 0.0 { limit.0 } else { limit.1 };
        }
        if pixels > 0 {
            limit.0 + (pixels as f64 * along + 1e-3).floor() as i32
        } else {
            limit.0 + (pixels as f64 * along - 1e-3).ceil() as i32
        }
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.light.clone()
        } else {
            self.bold.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.lo..self.hi
    }
}

/// 1, 2 or 5 times a power of ten, the nearest to `raw` (on a log scale).
fn nice_step(raw: f64) -> f64 {
    let magnitude = 10f64.powf(raw.log10().floor());
    let m = raw / magnitude;
    let nice = if m < 1.5 {
        1.0
    } else if m < 3.5 {
        2.0
    } else if m < 7.5 {
        5.0
    } else {
        10.0
    };
    magnitude * nice
}

/// `{:.digits e}` with trailing zeros of the mantissa removed; 0 as "0".
fn scientific(v: f64, digits: usize) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let s = format!("{v:.digits$e}");
    match s.split_once('e') {
        Some((mantissa, exponent)) => format!("{}e{exponent}", trimmed(mantissa.to_string())),
        None => s,
    }
}

/// Trailing zeros after a decimal point removed, and "-0" as "0".
fn trimmed(mut s: String) -> String {
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" { "0".into() } else { s }
}

/// The plotting window in axis coordinates (log10 of values on a log axis),
/// where lines are cut at undrawable points and clipped: (scale, low, high)
/// per axis, the ends in axis coordinates.
struct Window {
    x: (Scale, f64, f64),
    y: (Scale, f64, f64),
}

impl Window {
    /// The drawable pieces of a polyline, each of at least two points, in
    /// axis coordinates.
    fn runs(&self, points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
        let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
        let mut current: Vec<(f64, f64)> = Vec::new();
        let mut flush = |current: &mut Vec<(f64, f64)>| {
            if current.len() >= 2 {
                runs.push(std::mem::take(current));
            } else {
                current.clear();
            }
        };
        let mut previous: Option<(f64, f64)> = None;
        for &given in points {
            let p = (to_axis(self.x.0, given.0), to_axis(self.y.0, given.1));
            if !(p.0.is_finite() && p.1.is_finite()) {
                flush(&mut current);
                previous = None;
                continue;
            }
            if let Some(a) = previous {
                match self.clip(a, p) {
                    None => flush(&mut current),
                    Some((t0, t1)) => {
                        if t0 > 0.0 {
                            flush(&mut current);
                            current.push(lerp(a, p, t0));
                        } else if current.is_empty() {
                            current.push(a);
                        }
                        if t1 < 1.0 {
                            current.push(lerp(a, p, t1));
                            flush(&mut current);
                        } else {
                            current.push(p);
                        }
                    }
                }
            }
            previous = Some(p);
        }
        flush(&mut current);
        runs
    }

    /// Liang-Barsky: the parameter interval of segment a-b inside the window.
    fn clip(&self, a: (f64, f64), b: (f64, f64)) -> Option<(f64, f64)> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-dx, a.0 - self.x.1),
            (dx, self.x.2 - a.0),
            (-dy, a.1 - self.y.1),
            (dy, self.y.2 - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else {
                let t = q / p;
                if p < 0.0 {
                    t0 = t0.max(t);
                } else {
                    t1 = t1.min(t);
                }
            }
        }
        (t0 <= t1).then_some((t0, t1))
    }
}

fn lerp(a: (f64, f64), b: (f64, f64), t: f64) -> (f64, f64) {
    (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t)
}

/// A value in axis coordinates: NaN where the axis cannot draw it.
fn to_axis(scale: Scale, v: f64) -> f64 {
    match scale {
        Scale::Linear if v.is_finite() => v,
        Scale::Log if v.is_finite() && v > 0.0 => v.log10(),
        _ => f64::NAN,
    }
}

/// Viridis at nine stops, interpolated linearly.
const VIRIDIS: [(u8, u8, u8); 9] = [
    (68, 1, 84),
    (71, 44, 122),
    (59, 81, 139),
    (44, 113, 142),
    (33, 144, 141),
    (39, 173, 129),
    (92, 200, 99),
    (170, 220, 50),
    (253, 231, 37),
];

/// The colour of `t` in [0, 1] (clamped; NaN as 0).
fn viridis(t: f64) -> RGBColor {
    let s = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) } * (VIRIDIS.len() - 1) as f64;
    let k = (s.floor() as usize).min(VIRIDIS.len() - 2);
    let f = s - k as f64;
    let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * f).round() as u8;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

impl HeatMap {
    /// Columns and rows, checked with the ranges.
    fn shape(&self) -> Result<(usize, usize), PlotError> {
        let bad = |why: String| Err(PlotError::Invalid(format!("heat map `{}`: {why}", self.title)));
        if self.nx == 0 || self.values.is_empty() || !self.values.len().is_multiple_of(self.nx) {
            return bad(format!(
                "{} values do not fill rows of {} cells",
                self.values.len(),
                self.nx
            ));
        }
        for (axis, (lo, hi)) in [("x", self.x_range), ("y", self.y_range)] {
            if !(lo.is_finite() && hi.is_finite() && lo < hi && (hi - lo).is_finite()) {
                return bad(format!("the {axis} range {lo}..{hi} is empty"));
            }
        }
        if let Some((lo, hi)) = self.value_range
            && !(lo.is_finite() && hi.is_finite() && lo < hi)
        {
            return bad(format!("the value range {lo}..{hi} is empty"));
        }
        Ok((self.nx, self.values.len() / self.nx))
    }

    /// The colour scale's ends.
    fn colour_range(&self) -> (f64, f64) {
        if let Some(range) = self.value_range {
            return range;
        }
        let (lo, hi) = self
            .values
            .iter()
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            });
        if lo > hi {
            (0.0, 1.0)
        } else if lo == hi || !(hi - lo).is_finite() {
            let pad = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
            (lo - pad, lo + pad)
        } else {
            (lo, hi)
        }
    }

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        let (nx, ny) = self.shape().map_err(|e| e.to_string())?;
        let ((x0, x1), (y0, y1)) = (self.x_range, self.y_range);
        let (v0, v1) = self.colour_range();
        let area = area.titled(&self.title, font(PANEL_TITLE_PX)).map_err(err)?;
        let width = area.dim_in_pixel().0 as i32;
        let (main, bar) = area.split_horizontally(width - COLOUR_BAR_PX as i32);

        let (width, height) = main.dim_in_pixel();
        let x = Axis::new(Scale::Linear, x0, x1, width.saturating_sub(120) / 100);
        let y = Axis::new(Scale::Linear, y0, y1, height.saturating_sub(90) / 40);
        let mut chart = ChartBuilder::on(&main)
            .margin(12)
            .x_label_area_size(56)
            .y_label_area_size(90)
            .build_cartesian_2d(x.clone(), y.clone())
            .map_err(err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .axis_desc_style(font(AXIS_LABEL_PX))
            .label_style(font(TICK_PX))
            .x_label_formatter(&|v| x.label(*v))
            .y_label_formatter(&|v| y.label(*v))
            .draw()
            .map_err(err)?;
        let (dx, dy) = ((x1 - x0) / nx as f64, (y1 - y0) / ny as f64);
        let cells = self
            .values
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(k, &v)| {
                let (i, j) = ((k % nx) as f64, (k / nx) as f64);
                let corners = [(x0 + i * dx, y0 + j * dy), (x0 + (i + 1.0) * dx, y0 + (j + 1.0) * dy)];
                Rectangle::new(corners, viridis((v - v0) / (v1 - v0)).filled())
            });
        chart.draw_series(cells).map_err(err)?;

        let across = Axis {
            scale: Scale::Linear,
            lo: 0.0,
            hi: 1.0,
            bold: Vec::new(),
            light: Vec::new(),
            step: 1.0,
        };
        let values = Axis::new(Scale::Linear, v0, v1, height.saturating_sub(90) / 40);
        let mut scale = ChartBuilder::on(&bar)
            .margin(12)
            .margin_left(4)
            .x_label_area_size(56)
            .set_label_area_size(LabelAreaPosition::Right, 100)
            .build_cartesian_2d(across, values.clone())
            .map_err(err)?;
        scale
            .configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(&self.value_label)
            .axis_desc_style(font(AXIS_LABEL_PX))
            .label_style(font(TICK_PX))
            .y_label_formatter(&|v| values.label(*v))
            .draw()
            .map_err(err)?;
        const STEPS: usize = 64;
        let step = (v1 - v0) / STEPS as f64;
        let bands = (0..STEPS).map(|k| {
            let v = v0 + k as f64 * step;
            Rectangle::new(
                [(0.0, v), (1.0, v + step)],
                viridis((k as f64 + 0.5) / STEPS as f64).filled(),
            )
        });
        scale.draw_series(bands).map_err(err)?;
        scale
            .draw_series(std::iter::once(Rectangle::new(
                [(0.0, v0), (1.0, v1)],
                BLACK.mix(0.6).stroke_width(1),
            )))
            .map_err(err)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_and_their_labels() {
        let labels = |axis: &Axis| axis.bold.iter().map(|a| axis.label(*a)).collect::<Vec<_>>();
        let t = Axis::new(Scale::Linear, 0.0, 2.0, 10);
        assert_eq!(
            labels(&t),
            ["0", "0.2", "0.4", "0.6", "0.8", "1", "1.2", "1.4", "1.6", "1.8", "2"]
        );
        let x = Axis::new(Scale::Linear, -0.0525, 0.0525, 5);
        assert_eq!(labels(&x), ["-0.04", "-0.02", "0", "0.02", "0.04"]);
        assert_eq!(x.light.len(), 21); // every 0.005
        let big = Axis::new(Scale::Linear, 0.0, 2e6, 4);
        assert_eq!(labels(&big), ["0", "5e5", "1e6", "1.5e6", "2e6"]);
        let w = Axis::new(Scale::Log, 1e-3, 1e5, 10);
        assert_eq!(
            labels(&w),
            ["0.001", "0.01", "0.1", "1", "10", "100", "1000", "10000", "1e5"]
        );
        assert_eq!(w.light.len(), 8 * 8);
        let sparse = Axis::new(Scale::Log, 1e-6, 1e6, 4);
        assert_eq!(labels(&sparse), ["1e-6", "0.001", "1", "1000", "1e6"]);
        let narrow = Axis::new(Scale::Log, 2.0, 8.0, 4);
        assert_eq!(labels(&narrow), ["2", "4", "6", "8"]);
    }

    #[test]
    fn automatic_ranges() {
        let lin = |v: &[f64], m| axis_range(Scale::Linear, None, v.iter().copied(), m, "x").unwrap();
        assert_eq!(lin(&[0.0, 2.0, f64::NAN], 0.0), (0.0, 2.0));
        assert_eq!(lin(&[-1.0, 1.0, f64::INFINITY], 0.05), (-1.1, 1.1));
        assert_eq!(lin(&[], 0.05), (0.0, 1.0));
        assert_eq!(lin(&[0.0, 0.0], 0.05), (-1.0, 1.0));
        assert_eq!(lin(&[5.0], 0.05), (4.5, 5.5));
        let log = |v: &[f64]| axis_range(Scale::Log, None, v.iter().copied(), 0.05, "x").unwrap();
        assert_eq!(log(&[2e-3, 30.0, -1.0, 0.0]), (1e-3, 100.0));
        assert_eq!(log(&[1.0]), (1.0, 10.0));
        assert_eq!(log(&[-1.0]), (1.0, 10.0));
        assert!(axis_range(Scale::Linear, None, [-1e308, 1e308].into_iter(), 0.05, "y").is_err());
    }

    #[test]
    fn lines_break_at_undrawable_points_and_are_clipped() {
        let window = Window {
            x: (Scale::Linear, 0.0, 10.0),
            y: (Scale::Linear, 0.0, 10.0),
        };
        let nan = f64::NAN;
        let pts = [
            (1.0, 1.0),
            (2.0, 2.0),
            (3.0, nan),
            (4.0, 4.0),
            (5.0, 5.0),
            (6.0, 6.0),
            (7.0, f64::INFINITY),
        ];
        assert_eq!(
            window.runs(&pts),
            vec![vec![(1.0, 1.0), (2.0, 2.0)], vec![(4.0, 4.0), (5.0, 5.0), (6.0, 6.0)]]
        );
        // Out and back in: two pieces, cut at the window's edge.
        let pts = [(1.0, 5.0), (3.0, 15.0), (5.0, 5.0)];
        assert_eq!(
            window.runs(&pts),
            vec![vec![(1.0, 5.0), (2.0, 10.0)], vec![(4.0, 10.0), (5.0, 5.0)]]
        );
        // Entirely outside, a lone point, nothing.
        assert!(window.runs(&[(-1.0, -1.0), (-2.0, 20.0)]).is_empty());
        assert!(window.runs(&[(1.0, 1.0)]).is_empty());
        assert!(window.runs(&[]).is_empty());
        // Log axes: values that are not positive are undrawable.
        let log = Window {
            x: (Scale::Log, 0.0, 2.0),
            y: (Scale::Linear, 0.0, 1.0),
        };
        let pts = [
            (0.0, 0.5),
            (1.0, 0.5),
            (10.0, 0.5),
            (-5.0, 0.5),
            (20.0, 0.5),
            (50.0, 0.5),
        ];
        assert_eq!(
            log.runs(&pts),
            // In axis coordinates: log10 of x.
            vec![
                vec![(0.0, 0.5), (1.0, 0.5)],
                vec![(20f64.log10(), 0.5), (50f64.log10(), 0.5)]
            ]
        );
    }

    #[test]
    fn the_colour_map_runs_from_dark_blue_to_yellow() {
        assert_eq!(viridis(-1.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
        assert_eq!(viridis(0.5), RGBColor(33, 144, 141));
        assert_eq!(viridis(f64::NAN), RGBColor(68, 1, 84));
    }
}
