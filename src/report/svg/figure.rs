//! The generic line plot's description: [`Figure`] of stacked [`Panel`]s, each with its [`Axis`]
//! pair and [`Series`]; [`line_plot`] is the one-panel shortcut.

/// Axis scale.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scale {
    /// linear
    #[default]
    Linear,
    /// base-10 logarithmic (only positive values are drawn)
    Log,
}

/// One axis of a panel.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Axis {
    /// label, with units if any (a common tick factor is appended automatically)
    pub label: String,
    /// linear or logarithmic
    pub scale: Scale,
    /// values increase downward (y) or leftward (x)
    pub inverted: bool,
    /// fixed limits `(lo, hi)`; automatic from the data when `None`
    pub range: Option<(f64, f64)>,
    /// automatic range is widened to include 0 (linear axes)
    pub include_zero: bool,
    /// automatic range is the exact data extent, without the 5 % margin
    pub tight: bool,
}

impl Axis {
    /// A linear axis with automatic range.
    pub fn linear(label: &str) -> Self {
        Axis { label: label.to_string(), ..Axis::default() }
    }

    /// A logarithmic axis with automatic range.
    pub fn log(label: &str) -> Self {
        Axis { label: label.to_string(), scale: Scale::Log, ..Axis::default() }
    }

    /// Inverted (values grow downward on a y axis, leftward on an x axis).
    pub fn inverted(mut self) -> Self {
        self.inverted = true;
        self
    }

    /// Fixed limits.
    pub fn range(mut self, lo: f64, hi: f64) -> Self {
        self.range = Some((lo, hi));
        self
    }

    /// Automatic range always includes zero.
    pub fn with_zero(mut self) -> Self {
        self.include_zero = true;
        self
    }

    /// Automatic range is the exact data extent.
    pub fn tight(mut self) -> Self {
        self.tight = true;
        self
    }
}

/// Marker drawn at each data point of a series.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Mark {
    /// no marker
    #[default]
    None,
    /// filled circle
    Circle,
    /// filled square
    Square,
    /// filled triangle (apex up)
    Triangle,
    /// filled diamond
    Diamond,
    /// open circle
    Ring,
}

/// One named data series.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// legend text; an empty name keeps the series out of the legend
    pub name: String,
    /// abscissae
    pub x: Vec<f64>,
    /// ordinates (same length as `x`; extra values of the longer one are ignored)
    pub y: Vec<f64>,
    /// draw the connecting line
    pub line: bool,
    /// dashed line
    pub dash: bool,
    /// marker at each point
    pub mark: Mark,
    /// CSS colour; the palette colour of the series' position when `None`
    pub color: Option<String>,
    /// shade the area between the curve and y = 0
    pub fill: bool,
}

impl Series {
    /// A solid line series with no markers.
    pub fn new(name: &str, x: &[f64], y: &[f64]) -> Self {
        Series {
            name: name.to_string(),
            x: x.to_vec(),
            y: y.to_vec(),
            line: true,
            dash: false,
            mark: Mark::None,
            color: None,
            fill: false,
        }
    }

    /// Adds markers.
    pub fn marker(mut self, m: Mark) -> Self {
        self.mark = m;
        self
    }

    /// Markers only, no line (circles unless another marker was set).
    pub fn points_only(mut self) -> Self {
        self.line = false;
        if self.mark == Mark::None {
            self.mark = Mark::Circle;
        }
        self
    }

    /// Dashed line.
    pub fn dashed(mut self) -> Self {
        self.dash = true;
        self
    }

    /// Fixed colour (any CSS colour).
    pub fn color(mut self, c: &str) -> Self {
        self.color = Some(c.to_string());
        self
    }

    /// Shade the area between the curve and zero.
    pub fn filled(mut self) -> Self {
        self.fill = true;
        self
    }
}

/// Where the legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LegendPos {
    /// the inner corner hiding the fewest data points
    #[default]
    Auto,
    /// top right, inside the plot area
    TopRight,
    /// top left
    TopLeft,
    /// bottom right
    BottomRight,
    /// bottom left
    BottomLeft,
    /// outside, to the right of the plot area (what `Auto` does for more than
    /// [`LEGEND_INSIDE_MAX`] entries)
    Outside,
    /// no legend
    Hidden,
}

/// One plot area with its axes.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Panel {
    /// x axis (ignored for all but the bottom panel's labels when the figure shares x)
    pub x: Axis,
    /// y axis
    pub y: Axis,
    /// data
    pub series: Vec<Series>,
    /// shaded x intervals `(from, to)`, e.g. lift-off stretches
    pub bands: Vec<(f64, f64)>,
    /// legend text of the bands (no legend entry when empty)
    pub band_label: String,
    /// horizontal reference lines at these y values
    pub hlines: Vec<f64>,
    /// legend placement
    pub legend: LegendPos,
}

impl Panel {
    /// A panel with these axes and no data yet.
    pub fn new(x: Axis, y: Axis) -> Self {
        Panel { x, y, ..Panel::default() }
    }

    /// Adds a series.
    pub fn with(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }
}

/// A titled stack of panels: the unit every SVG of this module is drawn from.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// bold title above the panels
    pub title: String,
    /// grey line under the title (empty for none)
    pub subtitle: String,
    /// total width in px
    pub width: f64,
    /// height of each panel's plot area in px
    pub panel_height: f64,
    /// panels, top to bottom
    pub panels: Vec<Panel>,
    /// one x range for all panels; tick labels and x label only under the bottom one
    pub share_x: bool,
}

impl Default for Figure {
    fn default() -> Self {
        Figure {
            title: String::new(),
            subtitle: String::new(),
            width: 720.0,
            panel_height: 300.0,
            panels: Vec::new(),
            share_x: false,
        }
    }
}

/// Largest legend that `LegendPos::Auto` places inside the plot area.
pub const LEGEND_INSIDE_MAX: usize = 5;

/// Series colours, in order (Okabe–Ito, colour-blind safe, without the yellow).
pub const PALETTE: [&str; 7] = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"];

/// One-panel line plot: the generic helper for studies and validation figures (see the module
/// docs for an example). Equivalent to a [`Figure`] with one [`Panel`].
pub fn line_plot(title: &str, x: Axis, y: Axis, series: Vec<Series>) -> String {
    Figure {
        title: title.to_string(),
        panels: vec![Panel { x, y, series, ..Panel::default() }],
        ..Figure::default()
    }
    .to_svg()
}

// ---------------------------------------------------------------------------------------------
// Text and number formatting
// ---------------------------------------------------------------------------------------------
