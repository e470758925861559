//! The contact map of a run ([`contact_map_svg`]) and overlaid contact boundaries
//! ([`contact_curves_svg`]): the plate in plan, to scale.

use super::*;

pub(super) const CONTACT_FILL: &str = "#a6cee3";
pub(super) const CONTACT_EDGE: &str = "#1f4e79";
pub(super) const LIFTED_FILL: &str = "#f4f4f4";
pub(super) const TENSION_FILL: &str = "#fdae61";
pub(super) const TENSION_EDGE: &str = "#d95f02";
pub(super) const LOAD: &str = "#d62728";
/// stroke of an upward point load
pub(super) const LOAD_UP: &str = "#1f4fb4";

/// Plan-view frame of a plate drawing: maps plate coordinates into a pixel rectangle (the
/// plate's bounding box).
pub(super) struct Plan {
    pub(super) r: Rect,
    /// the bounding box's smallest x
    pub(super) x0: f64,
    /// the bounding box's largest y
    pub(super) y1: f64,
    pub(super) k: f64,
}

impl Plan {
    pub(super) fn x(&self, x: f64) -> f64 {
        self.r.x + (x - self.x0) * self.k
    }

    pub(super) fn y(&self, y: f64) -> f64 {
        self.r.y + (self.y1 - y) * self.k
    }

    pub(super) fn path(&self, loops: &[Vec<[f64; 2]>]) -> String {
        let mut d = String::new();
        for l in loops {
            for (i, p) in l.iter().enumerate() {
                if !(p[0].is_finite() && p[1].is_finite()) {
                    continue;
                }
                let _ =
                    write!(d, "{}{} {}", if i == 0 { "M" } else { "L" }, px(self.x(p[0])), px(self.y(p[1])));
            }
            d.push('Z');
        }
        d
    }
}

/// The plate in plan: its bounding box and, when the plate is not that box (an outline that is
/// not a rectangle, openings), its edge — the boundary of the grid's plate cells
/// ([`crate::post::contour::plate_boundary`]: the outline counter-clockwise, the openings
/// clockwise). Every plan map takes its plate from here.
pub(super) struct Shape {
    /// the bounding box's lower-left corner
    pub(super) origin: [f64; 2],
    /// the bounding box's size
    pub(super) size: (f64, f64),
    /// the plate's edge; empty: the plate is its bounding box
    pub(super) edge: Vec<Vec<[f64; 2]>>,
}

impl Shape {
    /// A rectangular plate `lx × ly` centred on the origin (`(1, 1)` for sizes that are not
    /// positive and finite).
    pub(super) fn centred(plate: (f64, f64)) -> Shape {
        let valid = |v: f64| v.is_finite() && v > 0.0;
        let lx = if valid(plate.0) { plate.0 } else { 1.0 };
        let ly = if valid(plate.1) { plate.1 } else { 1.0 };
        Shape { origin: [-lx / 2.0, -ly / 2.0], size: (lx, ly), edge: Vec::new() }
    }

    /// The plate of a run: `r.plate` at `r.plate_origin`, or the grid's extent when `r.plate` is
    /// not set; the edge from the grid's cell mask ([`VertexGrid::cells`]).
    pub(super) fn of(r: &RunResult) -> Shape {
        let valid = |v: f64| v.is_finite() && v > 0.0;
        let g = &r.grid;
        let grid_ok = g.check().is_ok();
        let mut shape = if valid(r.plate.0) && valid(r.plate.1) {
            let o = r.plate_origin;
            let origin =
                if o[0].is_finite() && o[1].is_finite() { o } else { [-r.plate.0 / 2.0, -r.plate.1 / 2.0] };
            Shape { origin, size: r.plate, edge: Vec::new() }
        } else if grid_ok {
            let size = (g.xs[g.nx() - 1] - g.xs[0], g.ys[g.ny() - 1] - g.ys[0]);
            Shape { origin: [g.xs[0], g.ys[0]], size, edge: Vec::new() }
        } else {
            Shape::centred((1.0, 1.0))
        };
        if grid_ok && !g.cells.is_empty() {
            shape.edge = plate_boundary(g);
        }
        shape
    }

    /// The plate is its bounding box.
    pub(super) fn is_box(&self) -> bool {
        self.edge.is_empty()
    }
}

/// The common part of the plan-view figures: heading, plate to scale with ticks and axis labels,
/// and room for a side block of size `side` (legend, notes) to the right of the plate, or below
/// it for plates more than twice as long as wide. Returns the document so far, the plan mapping
/// and the top-left corner of the side block.
pub(super) fn plan_frame(
    title: &str,
    subtitle: &str,
    shape: &Shape,
    side: (f64, f64),
    units: &crate::scene::Units,
) -> (String, Plan, (f64, f64)) {
    let (lx, ly) = shape.size;
    let [x0, y0] = shape.origin;
    // elongated plates get the width, with the legend below them
    let below = lx / ly > 2.0;
    let (maxw, maxh) = if below { (700.0, 440.0) } else { (520.0, 440.0) };
    let k = (maxw / lx).min(maxh / ly);
    let (pw, ph) = (lx * k, ly * k);
    // the same tick spacing on both axes: one step for the longer side's count
    let long = pw.max(ph);
    let target = ((long / 55.0) as usize).clamp(2, 12);
    let step_axis = resolve_linear(&Axis::linear("").range(-lx.max(ly) / 2.0, lx.max(ly) / 2.0), &[], target);
    let step = step_axis.ticks.windows(2).map(|w| w[1].0 - w[0].0).next().unwrap_or(1.0);
    let ticks_for = |lo: f64, len: f64, label: &str| {
        let n = (len / step).round().max(1.0) as usize;
        resolve_linear(&Axis::linear(label).range(lo, lo + len), &[], n.max(1))
    };
    let mut xr = ticks_for(x0, lx, &units.label("x", "length"));
    let mut yr = ticks_for(y0, ly, &units.label("y", "length"));
    for r in [&mut xr, &mut yr] {
        if r.ticks.len() < 2 {
            *r = resolve_linear(&Axis::linear(&r.label).range(r.lo, r.hi), &[], 2);
        }
    }
    let tick_w = yr.ticks.iter().map(|t| text_width(&t.1, 11.0)).fold(0.0, f64::max);
    let left = tick_w + 40.0;
    let width0 =
        if below { (left + pw + 28.0).max(left + side.0 + 20.0) } else { left + pw + 28.0 + side.0 + 20.0 };
    let width = width0.max(480.0);
    let heading = Heading::new(title, subtitle, width);
    let top = heading.height() + 2.0;
    let (side_x, side_y) = if below { (left, top + ph + 62.0) } else { (left + pw + 28.0, top) };
    let height = (top + ph + 58.0).max(side_y + side.1 + 16.0);
    let mut s = String::new();
    svg_open(&mut s, width, height);
    let _ = writeln!(s, "<title>{}</title>", esc(title));
    heading.draw(&mut s, width / 2.0);
    let plan = Plan { r: Rect { x: left, y: top, w: pw, h: ph }, x0, y1: y0 + ly, k };
    // ticks (outside the plate), labels
    for (v, label) in &xr.ticks {
        let x = plan.x(*v);
        let y0 = top + ph;
        draw_line(&mut s, (x, y0 + 4.0), (x, y0 + 9.0), INK, 1.0, "");
        text(&mut s, x, y0 + 22.0, 11.0, "middle", "", label);
    }
    for (v, label) in &yr.ticks {
        let y = plan.y(*v);
        draw_line(&mut s, (left - 9.0, y), (left - 4.0, y), INK, 1.0, "");
        text(&mut s, left - 12.0, y + 4.0, 11.0, "end", "", label);
    }
    text(&mut s, left + pw / 2.0, top + ph + 44.0, 13.0, "middle", "", &xr.label);
    text(&mut s, left - tick_w - 22.0, top + ph / 2.0 + 4.0, 13.0, "middle", "", &yr.label);
    (s, plan, (side_x, side_y))
}

/// Writes the clip path of the plate and returns its id: 1 px beyond its bounding box for a
/// plate that is that box, the plate's edge itself (even-odd: the openings cut out) otherwise.
pub(super) fn plate_clip(s: &mut String, plan: &Plan, shape: &Shape, title: &str) -> String {
    let clip = format!("{}-plate", id_prefix(title));
    if shape.is_box() {
        let _ = writeln!(
            s,
            r#"<clipPath id="{clip}"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath>"#,
            px(plan.r.x - 1.0),
            px(plan.r.y - 1.0),
            px(plan.r.w + 2.0),
            px(plan.r.h + 2.0)
        );
    } else {
        let _ = writeln!(
            s,
            r#"<clipPath id="{clip}"><path d="{}" clip-rule="evenodd"/></clipPath>"#,
            plan.path(&shape.edge)
        );
    }
    clip
}

/// Fills the plate (only the plate: nothing outside its outline or inside an opening).
pub(super) fn plate_outline(s: &mut String, plan: &Plan, shape: &Shape, fill: &str) {
    if shape.is_box() {
        let _ = writeln!(
            s,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{fill}" stroke="none"/>"#,
            px(plan.r.x),
            px(plan.r.y),
            px(plan.r.w),
            px(plan.r.h)
        );
    } else {
        let _ = writeln!(
            s,
            r#"<path d="{}" fill="{fill}" fill-rule="evenodd" stroke="none"/>"#,
            plan.path(&shape.edge)
        );
    }
}

/// Strokes the plate's edge: its outline and every opening's (for a shaped plate, over a faint
/// frame of the bounding box).
pub(super) fn plate_border(s: &mut String, plan: &Plan, shape: &Shape) {
    let rect = |s: &mut String, stroke: &str, width: &str| {
        let _ = writeln!(
            s,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="{stroke}" stroke-width="{width}"/>"#,
            px(plan.r.x),
            px(plan.r.y),
            px(plan.r.w),
            px(plan.r.h)
        );
    };
    if shape.is_box() {
        rect(s, INK, "1.5");
    } else {
        rect(s, "#cccccc", "0.8");
        let _ = writeln!(
            s,
            r#"<path class="plate-outline" d="{}" fill="none" stroke="{INK}" stroke-width="1.5" stroke-linejoin="miter"/>"#,
            plan.path(&shape.edge)
        );
    }
}

pub(super) fn load_marker(s: &mut String, x: f64, y: f64, dir: LoadDir) {
    // a triangle pointing the way the force acts (plan view: down the page for a force
    // toward the foundation), filled red downward, hollow blue upward, so that the two read
    // apart in colour, shape and fill (and in grey print)
    let (class, d, fill, stroke) = match dir {
        LoadDir::Down => ("load-down", [(-6.0, -4.5), (6.0, -4.5), (0.0, 6.0)], LOAD, "white"),
        LoadDir::Up => ("load-up", [(-6.0, 4.5), (6.0, 4.5), (0.0, -6.0)], "white", LOAD_UP),
    };
    let _ = writeln!(
        s,
        r#"<path class="{class}" d="M{} {}L{} {}L{} {}Z" fill="{fill}" stroke="{stroke}" stroke-width="1.6" stroke-linejoin="round"/>"#,
        px(x + d[0].0),
        px(y + d[0].1),
        px(x + d[1].0),
        px(y + d[1].1),
        px(x + d[2].0),
        px(y + d[2].1)
    );
}

/// The contact map of a run: plate to scale, contact region filled, boundary stroked, load
/// points marked, legend and contact fraction. Drawn from `r.grid` when it is valid (region and
/// fraction from [`crate::post::contour`]), else from `r.summary.contact_boundary` and
/// `r.summary.contact_fraction`. The plate is `r.plate` at `r.plate_origin`, or the grid's
/// extent when `r.plate` is not set; a plate that is not its bounding box (the grid's cell
/// mask) is drawn and filled only inside its outline and outside its openings, whose edges are
/// stroked.
pub fn contact_map_svg(r: &RunResult) -> String {
    let grid_ok = r.grid.check().is_ok();
    let cells = &r.grid.cells;
    let (fill_loops, stroke_loops, area, fraction) = if grid_ok {
        let (a, f) = contact_area(&r.grid);
        let fill = contact_region(&r.grid);
        (fill, contact_boundary(&r.grid), a, f)
    } else {
        (
            r.summary.contact_boundary.clone(),
            r.summary.contact_boundary.clone(),
            r.summary.contact_area,
            r.summary.contact_fraction,
        )
    };
    // the tension zone of a bilateral foundation (drawn over the contact region)
    let bilateral = r.model.contact == "bilateral" && r.model.contact_nodes > 0;
    let (tension_loops, tension_fraction) = if !bilateral {
        (Vec::new(), 0.0)
    } else if grid_ok {
        let fill = positive_region_boundary_on(&r.grid.xs, &r.grid.ys, cells, &tension_indicator(&r.grid));
        (fill, tension_area(&r.grid).1)
    } else {
        (Vec::new(), r.summary.tension_fraction)
    };
    // the plate: its size and place, or the grid's extent when the result has none
    let shape = Shape::of(r);
    let plate = shape.size;
    let subtitle = format!(
        "Contact map · {} plate {} × {}, {} foundation, {} contact",
        r.model.theory,
        format_number(plate.0, 4),
        format_number(plate.1, 4),
        r.model.foundation,
        r.model.contact
    );
    let mut entries = vec![
        Entry::Swatch { name: "contact".into(), fill: CONTACT_FILL.into(), stroke: CONTACT_EDGE.into() },
        Entry::Swatch { name: "lift-off".into(), fill: LIFTED_FILL.into(), stroke: "#bbb".into() },
        Entry::Series {
            name: "contact boundary".into(),
            color: CONTACT_EDGE.into(),
            line: true,
            dash: false,
            mark: Mark::None,
            fill: false,
        },
    ];
    if bilateral {
        entries.insert(
            1,
            Entry::Swatch {
                name: "tension (r < 0)".into(),
                fill: TENSION_FILL.into(),
                stroke: TENSION_EDGE.into(),
            },
        );
    }
    entries.extend(applied_entries(&r.applied));
    if r.applied.points.is_empty() && !r.load_points.is_empty() {
        entries.push(Entry::Load(LoadDir::Down));
    }
    let (lw, lh) = legend_size(&entries);
    let mut stats = vec![
        format!("contact fraction  {:.1} %", 100.0 * fraction),
        format!("contact area  {}{}", format_number(area, 4), r.units.suffix("area")),
        format!("{} boundary curve{}", stroke_loops.len(), if stroke_loops.len() == 1 { "" } else { "s" }),
    ];
    if bilateral {
        stats.push(format!("tension fraction  {:.1} %", 100.0 * tension_fraction));
        stats.push(format!(
            "min reaction  {}{}",
            format_number(r.summary.min_reaction, 4),
            r.units.suffix("pressure")
        ));
    }
    let stats_w = stats.iter().map(|t| text_width(t, 12.0)).fold(0.0, f64::max);
    let side = (lw.max(stats_w), lh + 18.0 * stats.len() as f64 + 16.0);
    let (mut s, plan, (lx, top)) = plan_frame(&r.title, &subtitle, &shape, side, &r.units);
    let clip = plate_clip(&mut s, &plan, &shape, &r.title);
    plate_outline(&mut s, &plan, &shape, LIFTED_FILL);
    let _ = writeln!(s, r#"<g clip-path="url(#{clip})">"#);
    if !fill_loops.is_empty() {
        let _ = writeln!(
            s,
            r#"<path d="{}" fill="{CONTACT_FILL}" fill-rule="nonzero" stroke="none"/>"#,
            plan.path(&fill_loops)
        );
    }
    if !tension_loops.is_empty() {
        let _ = writeln!(
            s,
            r#"<path d="{}" fill="{TENSION_FILL}" fill-rule="nonzero" stroke="{TENSION_EDGE}" stroke-width="1.2" stroke-linejoin="round"/>"#,
            plan.path(&tension_loops)
        );
    }
    // faint element grid
    if grid_ok && r.grid.nx() <= 121 && r.grid.ny() <= 121 {
        let mut d = String::new();
        for &x in &r.grid.xs[1..r.grid.nx() - 1] {
            let _ = write!(d, "M{} {}V{}", px(plan.x(x)), px(plan.r.y), px(plan.r.y + plan.r.h));
        }
        for &y in &r.grid.ys[1..r.grid.ny() - 1] {
            let _ = write!(d, "M{} {}H{}", px(plan.r.x), px(plan.y(y)), px(plan.r.x + plan.r.w));
        }
        let _ = writeln!(
            s,
            r#"<path d="{d}" stroke="black" stroke-opacity="0.07" stroke-width="0.7" fill="none"/>"#
        );
    }
    if !stroke_loops.is_empty() {
        let _ = writeln!(
            s,
            r#"<path d="{}" fill="none" stroke="{CONTACT_EDGE}" stroke-width="2" stroke-linejoin="round"/>"#,
            plan.path(&stroke_loops)
        );
    }
    s.push_str("</g>\n");
    plate_border(&mut s, &plan, &shape);
    draw_applied(&mut s, &plan, &r.applied, &r.units, &clip);
    if r.applied.points.is_empty() {
        // a result built in code with load points only
        for p in &r.load_points {
            if p[0].is_finite() && p[1].is_finite() {
                load_marker(&mut s, plan.x(p[0]), plan.y(p[1]), LoadDir::Down);
            }
        }
    }
    // legend at the right of the plate
    legend_box(&mut s, lx, top, &entries);
    for (k, t) in stats.iter().enumerate() {
        text(&mut s, lx + 2.0, top + lh + 24.0 + 18.0 * k as f64, 12.0, "start", "", t);
    }
    s.push_str("</svg>\n");
    s
}

/// Several sets of contact boundary curves on one plate outline, one colour per set, with a
/// legend (e.g. the boundaries for several load positions, the paper's Fig. 12). Load points,
/// if any, are marked. The plate (bounding box, outline and openings, in the scene's own
/// coordinates) is `plate`'s, a run of the set (they share the plate).
pub fn contact_curves_svg(
    title: &str,
    plate: &RunResult,
    sets: &[(String, Vec<Vec<[f64; 2]>>)],
    load_points: &[[f64; 2]],
) -> String {
    let mut entries: Vec<Entry> = sets
        .iter()
        .enumerate()
        .map(|(k, (name, _))| Entry::Series {
            name: name.clone(),
            color: PALETTE[k % PALETTE.len()].into(),
            line: true,
            dash: k >= PALETTE.len(),
            mark: Mark::None,
            fill: false,
        })
        .collect();
    if !load_points.is_empty() {
        entries.push(Entry::Load(LoadDir::Down));
    }
    // the plate (its outline and openings, at its own coordinates) of a run of the set
    let shape = Shape::of(plate);
    let (mut s, plan, (lx, top)) = plan_frame(title, "", &shape, legend_size(&entries), &Default::default());
    let clip = plate_clip(&mut s, &plan, &shape, title);
    plate_outline(&mut s, &plan, &shape, "white");
    let _ = writeln!(s, r#"<g clip-path="url(#{clip})">"#);
    for (k, (_, loops)) in sets.iter().enumerate() {
        let da = if k >= PALETTE.len() { r#" stroke-dasharray="6 3""# } else { "" };
        let _ = writeln!(
            s,
            r#"<path d="{}" fill="none" stroke="{}" stroke-width="2" stroke-linejoin="round"{da}/>"#,
            plan.path(loops),
            PALETTE[k % PALETTE.len()]
        );
    }
    s.push_str("</g>\n");
    plate_border(&mut s, &plan, &shape);
    for p in load_points {
        if p[0].is_finite() && p[1].is_finite() {
            load_marker(&mut s, plan.x(p[0]), plan.y(p[1]), LoadDir::Down);
        }
    }
    if !entries.is_empty() {
        legend_box(&mut s, lx, top, &entries);
    }
    s.push_str("</svg>\n");
    s
}
