//! The scene generator of the differential fuzzer: a small self-contained PRNG (splitmix64) and
//! random small scenes, plus the consistent change of units the runner solves a second time.

use crate::scene::{
    Contact, Edge, Foundation, FoundationModel, Interpolation, Load, Mesh, Plate, Pressure, Scene,
    SupportKind, Symmetry, Theory,
};

/// splitmix64 (Steele, Lea & Flood 2014): a 64-bit state, passes BigCrush, and every seed gives
/// its own stream, so scene `i` of a campaign is reproducible from its own seed alone.
#[derive(Debug, Clone)]
pub struct Rng(pub u64);

impl Rng {
    /// A generator seeded with `seed`.
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [−1, 1).
    pub fn sym(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in [a, b).
    pub fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }

    /// Log-uniform in [a, b) (a, b > 0).
    pub fn log_uniform(&mut self, a: f64, b: f64) -> f64 {
        (a.ln() + (b.ln() - a.ln()) * self.unit()).exp()
    }

    /// Uniform integer in lo..=hi.
    pub fn int(&mut self, lo: usize, hi: usize) -> usize {
        lo + (self.next_u64() % (hi - lo + 1) as u64) as usize
    }

    /// True with probability p.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
}

/// The seed of scene `index` of a campaign started with `seed` (one splitmix64 step of their
/// combination, so neighbouring indices give unrelated scenes).
pub fn scene_seed(seed: u64, index: u64) -> u64 {
    Rng::new(seed ^ index.wrapping_mul(0xD1B5_4A32_D192_ED03)).next_u64()
}

/// What the generator may produce.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GenOptions {
    /// largest element count per side (the smallest is 2)
    pub max_elements: usize,
}

impl Default for GenOptions {
    fn default() -> Self {
        GenOptions { max_elements: 12 }
    }
}

/// A consistent change of units: lengths are multiplied by `length`, forces by `force`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Units {
    /// λ_L
    pub length: f64,
    /// λ_F
    pub force: f64,
}

impl Units {
    /// The second unit system of scene `seed`: λ_L in 10^[−3, 3], λ_F in 10^[−4, 4], neither a
    /// power of two (a power of two would make every operation exact, and test nothing).
    pub fn random(seed: u64) -> Units {
        let mut rng = Rng::new(seed ^ 0x5555_AAAA_5555_AAAA);
        Units { length: 10f64.powf(rng.uniform(-3.0, 3.0)), force: 10f64.powf(rng.uniform(-4.0, 4.0)) }
    }
    /// The factor of a pressure (or a Young's modulus), λ_F / λ_L².
    pub fn pressure(&self) -> f64 {
        self.force / (self.length * self.length)
    }
}

/// The scene in other units: every length × λ_L, every force × λ_F; E (and pressures) ×
/// λ_F/λ_L², the Winkler modulus and the densities (ρ g with g kept) × λ_F/λ_L³, edge moments
/// (force·length/length) and line loads' forces per length × λ_F (/λ_L), a column's moments ×
/// λ_F λ_L, a pile's stiffness × λ_F/λ_L.
/// The answer must follow exactly: w × λ_L, r × λ_F/λ_L².
pub fn rescale(s: &Scene, u: Units) -> Scene {
    let (l, f) = (u.length, u.force);
    let p = u.pressure();
    let mut t = s.clone();
    t.plate.lx *= l;
    t.plate.ly *= l;
    t.plate.thickness *= l;
    t.plate.young *= p;
    // the self-weight ρ g t is a pressure: ρ g (gravity kept) scales as force / length³
    t.plate.density *= p / l;
    t.foundation.modulus *= p / l;
    t.foundation.young *= p;
    t.foundation.allowable = t.foundation.allowable.map(|a| a * p);
    for load in &mut t.loads {
        match load {
            Load::Point { x, y, force } => {
                *x *= l;
                *y *= l;
                *force *= f;
            }
            Load::Uniform { pressure } => *pressure *= p,
            Load::Patch { x, y, pressure } => {
                x.iter_mut().chain(y.iter_mut()).for_each(|c| *c *= l);
                *pressure *= p;
            }
            Load::EdgeMoment { moment, .. } => *moment *= f,
            Load::Line { from, to, force } => {
                from.iter_mut().chain(to.iter_mut()).for_each(|c| *c *= l);
                force.iter_mut().for_each(|q| *q *= f / l);
            }
        }
    }
    for c in t.columns.iter_mut().chain(t.cases.iter_mut().flat_map(|k| k.columns.iter_mut())) {
        c.at.iter_mut().for_each(|v| *v *= l);
        if let Some(b) = &mut c.size {
            b.iter_mut().for_each(|v| *v *= l);
        }
        c.force *= f;
        c.moment.iter_mut().for_each(|m| *m *= f * l);
    }
    for pile in &mut t.piles {
        pile.at.iter_mut().for_each(|v| *v *= l);
        pile.stiffness *= f / l;
        pile.capacity = pile.capacity.map(|c| c * f);
        pile.tension_capacity = pile.tension_capacity.map(|c| c * f);
    }
    t.design.punching_distance = t.design.punching_distance.map(|d| d * l);
    for pr in &mut t.probes {
        pr.x *= l;
        pr.y *= l;
    }
    for pr in &mut t.profiles {
        pr.from.iter_mut().chain(pr.to.iter_mut()).for_each(|c| *c *= l);
    }
    // the raft geometry: polygons, zones, soil zones, sizes, supported stretches
    let pts = |v: &mut Vec<[f64; 2]>| v.iter_mut().flatten().for_each(|c| *c *= l);
    pts(&mut t.plate.outline);
    t.openings.iter_mut().for_each(|o| pts(&mut o.outline));
    for z in &mut t.zones {
        pts(&mut z.outline);
        z.thickness = z.thickness.map(|v| v * l);
        z.young = z.young.map(|v| v * p);
        z.density = z.density.map(|v| v * p / l);
    }
    for z in &mut t.foundation.zones {
        pts(&mut z.outline);
        z.modulus = z.modulus.map(|v| v * p / l);
    }
    t.mesh.size = t.mesh.size.map(|h| h * l);
    for r in &mut t.mesh.refine {
        pts(&mut r.outline);
        r.size *= l;
    }
    for sup in &mut t.supports {
        if let crate::scene::SupportAt::Stretch { from, to } = &mut sup.at {
            from.iter_mut().chain(to.iter_mut()).for_each(|c| *c *= l);
        }
    }
    t
}

/// A coordinate in [−half, half] on an axis with element size h: anywhere, near an edge
/// (h·10⁻³ … 2h inside), exactly on an edge, on a node line, or on the centre line.
fn coordinate(rng: &mut Rng, half: f64, h: f64) -> f64 {
    let side = if rng.chance(0.5) { 1.0 } else { -1.0 };
    let u = rng.unit();
    let c = if u < 0.4 {
        rng.uniform(-half, half)
    } else if u < 0.6 {
        side * (half - h * rng.log_uniform(1e-3, 2.0))
    } else if u < 0.7 {
        side * half
    } else if u < 0.9 {
        let n = (2.0 * half / h).round() as usize;
        -half + rng.int(0, n) as f64 * h
    } else {
        0.0
    };
    c.clamp(-half, half)
}

/// An interval [c0, c1] ⊂ [−half, half], c0 < c1.
fn interval(rng: &mut Rng, half: f64, h: f64) -> [f64; 2] {
    let a = coordinate(rng, half, h);
    let b = coordinate(rng, half, h);
    let (lo, hi) = (a.min(b), a.max(b));
    if hi - lo > 1e-6 * half {
        [lo, hi]
    } else if lo + 0.5 * h <= half {
        [lo, lo + 0.5 * h]
    } else {
        [hi - 0.5 * h, hi]
    }
}

/// A force magnitude: log-uniform over two decades around the scene's scale, 10 % negative.
fn force(rng: &mut Rng, scale: f64) -> f64 {
    let f = scale * rng.log_uniform(0.1, 10.0);
    if rng.chance(0.1) {
        -f
    } else {
        f
    }
}

/// Mirror images that make `loads` symmetric about x = 0 (`about_x`) or y = 0.
fn symmetrize(loads: &mut Vec<Load>, about_x: bool) {
    let mut images = Vec::new();
    for l in loads.iter() {
        match l {
            Load::Point { x, y, force } => {
                if about_x && *x != 0.0 {
                    images.push(Load::point(-x, *y, *force));
                } else if !about_x && *y != 0.0 {
                    images.push(Load::point(*x, -y, *force));
                }
            }
            Load::Patch { x, y, pressure } => {
                let (mx, my) = if about_x { ([-x[1], -x[0]], *y) } else { (*x, [-y[1], -y[0]]) };
                if (mx, my) != (*x, *y) {
                    images.push(Load::patch(mx, my, *pressure));
                }
            }
            Load::Line { from, to, force } => {
                let m = |p: &[f64; 2]| if about_x { [-p[0], p[1]] } else { [p[0], -p[1]] };
                if (m(from), m(to)) != (*from, *to) && (m(to), m(from)) != (*from, *to) {
                    images.push(Load::Line { from: m(from), to: m(to), force: *force });
                }
            }
            Load::Uniform { .. } | Load::EdgeMoment { .. } => {}
        }
    }
    loads.extend(images);
}

fn try_generate(rng: &mut Rng, opts: &GenOptions) -> Scene {
    let theory = if rng.chance(0.5) { Theory::Mindlin } else { Theory::Kirchhoff };
    let max = opts.max_elements.max(2);
    // biased toward small meshes (u^1.5): most scenes are cheap, every size still occurs
    let side = |rng: &mut Rng| 2 + ((max - 1) as f64 * rng.unit().powf(1.5)).floor() as usize;
    let (nx, ny) = (side(rng), side(rng));
    let lx = rng.log_uniform(0.5, 20.0);
    let ly = lx * rng.log_uniform(0.25, 4.0);
    let l = lx.max(ly);
    let thickness = l / rng.log_uniform(5.0, 1000.0);
    let young = 10f64.powf(rng.uniform(0.0, 10.0));
    let poisson = rng.uniform(0.0, 0.45);
    let plate = match theory {
        Theory::Mindlin => Plate::mindlin(lx, ly, thickness, young, poisson),
        Theory::Kirchhoff => Plate::kirchhoff(lx, ly, thickness, young, poisson),
    };
    let d = plate.flexural_rigidity();
    // relative stiffness k·L⁴/D (Winkler) or γ = π E_b a³ / (D (1 − ν_b²)) (half-space, eq. 36,
    // a = lx/2 as the engine reports it), log-uniform over 1e-3 … 1e6
    let rel = rng.log_uniform(1e-3, 1e6);
    let mut foundation = if rng.chance(0.65) {
        let interp = if rng.chance(0.5) { Interpolation::Consistent } else { Interpolation::Lumped };
        Foundation::winkler(rel * d / l.powi(4)).with_interpolation(interp)
    } else {
        let nu_b = rng.uniform(0.0, 0.45);
        let a = 0.5 * lx;
        Foundation::half_space(rel * d * (1.0 - nu_b * nu_b) / (std::f64::consts::PI * a.powi(3)), nu_b)
    };
    if rng.chance(0.15) {
        foundation = foundation.with_contact(Contact::Bilateral);
    }
    // the pressure discretization (docs/method/foundations.md §6): 20 % one constant pressure
    // per element, Galerkin or collocated
    if rng.chance(0.2) {
        let p = if rng.chance(0.5) { Pressure::Constant } else { Pressure::ConstantCollocation };
        foundation = foundation.with_pressure(p);
    }
    let mut scene = Scene::new(plate, Mesh::new(nx, ny), foundation);
    // symmetric scenes (so that `symmetry = "auto"` models a half or a quarter)
    let (sym_x, sym_y) = if rng.chance(0.3) { (rng.chance(0.7), rng.chance(0.7)) } else { (false, false) };
    if rng.chance(0.45) {
        let kind = |rng: &mut Rng| if rng.chance(0.5) { SupportKind::Simple } else { SupportKind::Clamped };
        let mut edges: Vec<(Edge, SupportKind)> = Vec::new();
        for e in [Edge::XMinus, Edge::XPlus, Edge::YMinus, Edge::YPlus] {
            if rng.chance(0.4) {
                edges.push((e, kind(rng)));
            }
        }
        if edges.is_empty() {
            let e = [Edge::XMinus, Edge::XPlus, Edge::YMinus, Edge::YPlus][rng.int(0, 3)];
            edges.push((e, kind(rng)));
        }
        // a symmetric scene needs the mirror supports
        let mirror = |e: Edge| match e {
            Edge::XMinus | Edge::XPlus if sym_x => Some(e.mirror_x()),
            Edge::YMinus | Edge::YPlus if sym_y => Some(e.mirror_y()),
            _ => None,
        };
        let mut all = edges.clone();
        for &(e, k) in &edges {
            if let Some(m) = mirror(e) {
                all.retain(|&(f, _)| f != m);
                all.push((m, k));
            }
        }
        all.sort_by_key(|&(e, _)| e);
        all.dedup_by_key(|&mut (e, _)| e);
        for (e, k) in all {
            scene = scene.with_support(e, k);
        }
    }
    let scale = 10f64.powf(rng.uniform(-3.0, 3.0));
    let (hx, hy) = (lx / nx as f64, ly / ny as f64);
    let mut loads = Vec::new();
    for _ in 0..rng.int(1, 3) {
        let u = rng.unit();
        if u < 0.6 {
            loads.push(Load::point(
                coordinate(rng, 0.5 * lx, hx),
                coordinate(rng, 0.5 * ly, hy),
                force(rng, scale),
            ));
        } else if u < 0.85 {
            let (x, y) = (interval(rng, 0.5 * lx, hx), interval(rng, 0.5 * ly, hy));
            loads.push(Load::patch(x, y, force(rng, scale) / ((x[1] - x[0]) * (y[1] - y[0]))));
        } else {
            loads.push(Load::uniform(force(rng, scale) / (lx * ly)));
        }
    }
    if sym_x {
        symmetrize(&mut loads, true);
    }
    if sym_y {
        symmetrize(&mut loads, false);
    }
    for l in loads {
        scene = scene.with_load(l);
    }
    let symmetry = if rng.chance(0.7) { Symmetry::Auto } else { Symmetry::None };
    let scene = scene.with_symmetry(symmetry);
    // real geometry (issue 23) in 30 % of the scenes, drawn last so that the rest of the stream
    // is the rectangle's
    let scene = if rng.chance(0.3) { shaped(rng, scene, (nx, ny)) } else { scene };
    // columns, walls and piles (issue 24) in 25 %, drawn after everything else
    if rng.chance(0.25) {
        members(rng, scene, scale)
    } else {
        scene
    }
}

/// Columns, walls and piles on a generated scene, in its own coordinates: 1 … 5 piles (pulling
/// too in 20 %, always on bilateral soil) of stiffness 10⁻² … 10³ × D/L², a column in half the
/// scenes (a point or a footprint of 0.5 … 2 elements, a base moment in half of them), a wall in
/// 30 %. A scene whose member falls off the plate is refused by the validation and drawn anew.
fn members(rng: &mut Rng, mut s: Scene, scale: f64) -> Scene {
    let b = s.region().0.bbox();
    let (lx, ly) = (b[1] - b[0], b[3] - b[2]);
    let (hx, hy) = (lx / s.mesh.nx.max(1) as f64, ly / s.mesh.ny.max(1) as f64);
    let l = lx.max(ly);
    let point = |rng: &mut Rng| {
        [b[0] + 0.5 * lx + coordinate(rng, 0.5 * lx, hx), b[2] + 0.5 * ly + coordinate(rng, 0.5 * ly, hy)]
    };
    let d = s.plate.flexural_rigidity();
    let bilateral = s.foundation.contact == Contact::Bilateral;
    for i in 0..rng.int(1, 5) {
        let mut p =
            crate::scene::Pile::new(&format!("P{i}"), point(rng), d / (l * l) * rng.log_uniform(1e-2, 1e3));
        p.tension = bilateral || rng.chance(0.2);
        s = s.with_pile(p);
    }
    if rng.chance(0.5) {
        let mut c = crate::scene::Column::point("C", point(rng), force(rng, scale));
        if rng.chance(0.5) {
            c = c.with_size([hx * rng.uniform(0.5, 2.0), hy * rng.uniform(0.5, 2.0)]);
        }
        if rng.chance(0.5) {
            let f = c.force;
            c = c.with_moment([f * rng.uniform(-0.1, 0.1) * l, f * rng.uniform(-0.1, 0.1) * l]);
        }
        s = s.with_column(c);
    }
    if rng.chance(0.3) {
        let (a, e) = (point(rng), point(rng));
        if a != e {
            s = s.with_load(Load::line(a, e, force(rng, scale) / l));
        }
    }
    s
}

/// The rectangle of `s` as a raft in its own coordinates (an outline shifted off the origin), on
/// the same nx × ny grid: sometimes a notch cut from one corner (an L), an opening, a thickened
/// or softened zone and a soil zone, every corner on a grid line. Supported edges become
/// supported stretches of the outline; loads, probes and profiles move with the plate (a scene
/// whose load falls into the notch or the opening is refused and generated anew).
fn shaped(rng: &mut Rng, s: Scene, (nx, ny): (usize, usize)) -> Scene {
    let (lx, ly) = (s.plate.lx, s.plate.ly);
    let (hx, hy) = (lx / nx as f64, ly / ny as f64);
    let (dx, dy) = (rng.uniform(-3.0, 3.0) * lx, rng.uniform(-3.0, 3.0) * ly);
    let (x0, y0) = (dx - lx / 2.0, dy - ly / 2.0);
    let gx = |i: usize| x0 + i as f64 * hx;
    let gy = |j: usize| y0 + j as f64 * hy;
    // a notch of a x b cells at the (+, +) corner, when the grid has room
    let notch = (nx >= 2 && ny >= 2 && rng.chance(0.5)).then(|| (rng.int(1, nx - 1), rng.int(1, ny - 1)));
    let outline: Vec<[f64; 2]> = match notch {
        Some((a, b)) => vec![
            [gx(0), gy(0)],
            [gx(nx), gy(0)],
            [gx(nx), gy(ny - b)],
            [gx(nx - a), gy(ny - b)],
            [gx(nx - a), gy(ny)],
            [gx(0), gy(ny)],
        ],
        None => vec![[gx(0), gy(0)], [gx(nx), gy(0)], [gx(nx), gy(ny)], [gx(0), gy(ny)]],
    };
    let mut t = s.clone();
    t.plate = t.plate.with_outline(&outline);
    let shift = |p: [f64; 2]| [p[0] + dx, p[1] + dy];
    for load in &mut t.loads {
        match load {
            Load::Point { x, y, .. } => {
                *x += dx;
                *y += dy;
            }
            Load::Patch { x, y, .. } => {
                x.iter_mut().for_each(|c| *c += dx);
                y.iter_mut().for_each(|c| *c += dy);
            }
            _ => {}
        }
    }
    t.loads.retain(|l| !matches!(l, Load::EdgeMoment { .. }));
    for pr in &mut t.probes {
        pr.x += dx;
        pr.y += dy;
    }
    for pr in &mut t.profiles {
        pr.from = shift(pr.from);
        pr.to = shift(pr.to);
    }
    // supported sides: the stretch of the outline along that side (cut short by the notch)
    let (xa, xb, ya, yb) = (gx(0), gx(nx), gy(0), gy(ny));
    let (xn, yn) = notch.map_or((xb, yb), |(a, b)| (gx(nx - a), gy(ny - b)));
    t.supports = s
        .supports
        .iter()
        .filter_map(|sup| {
            let (from, to) = match sup.edge_of()? {
                Edge::XMinus => ([xa, ya], [xa, yb]),
                Edge::YMinus => ([xa, ya], [xb, ya]),
                Edge::XPlus => ([xb, ya], [xb, yn]),
                Edge::YPlus => ([xa, yb], [xn, yb]),
            };
            Some(crate::scene::Support::stretch(from, to, sup.kind))
        })
        .collect();
    // an opening of one cell, strictly inside (away from the outline and the notch)
    if nx >= 3 && ny >= 3 && rng.chance(0.4) {
        let (i, j) = (rng.int(1, nx - 2), rng.int(1, ny - 2));
        let clear = notch.is_none_or(|(a, b)| i + 1 < nx - a || j + 1 < ny - b);
        if clear {
            t = t.with_opening(&[
                [gx(i), gy(j)],
                [gx(i + 1), gy(j)],
                [gx(i + 1), gy(j + 1)],
                [gx(i), gy(j + 1)],
            ]);
        }
    }
    // a zone over the lower-left cells: thicker or softer plate
    if rng.chance(0.4) {
        let (i, j) = (rng.int(1, nx), rng.int(1, ny.min(ny - notch.map_or(0, |n| n.1)).max(1)));
        let f = rng.log_uniform(0.5, 2.0);
        let zone = crate::scene::Zone {
            outline: vec![[gx(0), gy(0)], [gx(i), gy(0)], [gx(i), gy(j)], [gx(0), gy(j)]],
            thickness: Some(t.plate.thickness * f),
            ..Default::default()
        };
        t = t.with_zone(zone);
    }
    // a soil zone (Winkler) over the same kind of region at the other corner
    if t.foundation.model == FoundationModel::Winkler && rng.chance(0.4) {
        let i = rng.int(0, nx - 1);
        let j = rng.int(0, ny.saturating_sub(notch.map_or(0, |n| n.1)).max(1) - 1);
        let m = t.foundation.modulus * rng.log_uniform(0.2, 5.0);
        t = t.with_foundation_zone(
            &[[gx(i), gy(0)], [gx(nx), gy(0)], [gx(nx), gy(j + 1)], [gx(i), gy(j + 1)]],
            m,
        );
    }
    t
}

/// A random small valid scene, reproducible from `seed`: theory, mesh (2 … max per side, even
/// and odd), aspect ratio 0.25 … 4, L/t 5 … 1000, relative stiffness 1e-3 … 1e6 of a Winkler
/// (consistent or lumped) or half-space foundation, tensionless (85 %) or bilateral, free
/// (55 %) or with simply supported / clamped edges, 1 … 3 point, patch or uniform loads
/// (anywhere, near and on edges and corners, on node lines; 10 % of them pulling), symmetric
/// loads and supports in 30 % of the scenes, symmetry auto (70 %) or none; in 30 % real
/// geometry (`shaped`: an outline off the origin, a notch, an opening, zones).
pub fn generate(seed: u64, opts: &GenOptions) -> Scene {
    let mut rng = Rng::new(seed);
    loop {
        let scene = try_generate(&mut rng, opts).with_title(format!("fuzz scene {seed:#018x}"));
        if scene.validate().is_ok() {
            return scene;
        }
    }
}

/// The foundation's relative stiffness of a generated scene (k·L⁴/D, or γ), for reports.
pub fn relative_stiffness(s: &Scene) -> f64 {
    let d = s.plate.flexural_rigidity();
    match s.foundation.model {
        FoundationModel::Winkler => s.foundation.modulus * s.plate.lx.max(s.plate.ly).powi(4) / d,
        FoundationModel::HalfSpace => crate::foundation::half_space::relative_stiffness(
            s.foundation.young,
            s.foundation.poisson,
            0.5 * s.plate.lx,
            d,
        ),
        FoundationModel::None => 0.0,
    }
}
