//! Scenes: one analysis described in a TOML file (schema 1, the contract in `SCENES.md`,
//! documented key by key in `docs/scenes.md`), parsed into a [`Scene`], validated, and written
//! back.
//!
//! * [`Scene::from_toml_str`] / [`Scene::from_file`] parse a scene file, fill the defaults and
//!   [validate](Scene::validate) it. Unknown keys are refused everywhere.
//! * [`Scene::validate`] checks a scene built in code (ranges, physically meaningless
//!   combinations, symmetry that the supports and loads do not have, ...).
//! * [`Scene::new`] and the `with_*` methods build a scene in code; [`Scene::to_toml_string`]
//!   writes it as a scene file that parses back to the same scene.
//! * [`examples`] holds the built-in scenes of the paper's §3 (embedded TOML files).
//!
//! Every refusal is a [`SceneError`] that names the dotted key (`plate.poisson`, `load[2].x`;
//! array-of-tables indices count from 0 in file order), the value as written, the 1-based line of
//! the key in the file (`None` for scenes built in code) and a plain message saying what is
//! allowed.
//!
//! ```
//! use tensionless::scene::{Edge, Foundation, Load, Mesh, Plate, Scene, SupportKind};
//!
//! let scene = Scene::new(
//!     Plate::mindlin(1.0, 1.0, 0.018, 10.0, 0.25),
//!     Mesh::new(20, 20),
//!     Foundation::winkler(1000.0),
//! )
//! .with_title("free plate, central point load")
//! .with_load(Load::point(0.0, 0.0, 1.0))
//! .with_probe("centre", 0.0, 0.0)
//! .with_profile("x-axis", [-0.5, 0.0], [0.5, 0.0], 41);
//! scene.validate().unwrap();
//!
//! // Round trip through the file format.
//! let text = scene.to_toml_string();
//! assert_eq!(Scene::from_toml_str(&text).unwrap(), scene);
//!
//! // Errors name the key, the value as written and the line.
//! let bad = text.replace("poisson = 0.25", "poisson = 0.5");
//! let err = Scene::from_toml_str(&bad).unwrap_err();
//! assert_eq!(err.key, "plate.poisson");
//! assert_eq!(err.value, "0.5");
//! assert!(err.line.is_some());
//!
//! // Supports are added the same way.
//! let supported = scene.clone().with_support(Edge::XMinus, SupportKind::Clamped);
//! supported.validate().unwrap();
//! ```

use serde::{Deserialize, Serialize};

pub use cases::{Case, Combination, SELF_WEIGHT};
pub use units::Units;

/// A number as scene files and error messages write it (shortest round trip).
pub fn fmt_value(v: f64) -> String {
    write::fmt_num(v)
}

mod cases;
pub mod examples;
mod parse;
mod units;
mod validate;
mod write;

#[cfg(test)]
mod tests;

/// Default shear correction factor of a Reissner–Mindlin plate, 5/6.
pub const DEFAULT_SHEAR_FACTOR: f64 = 5.0 / 6.0;

/// The scene-file schema this module reads and writes.
pub const SCHEMA: u32 = 1;

/// Largest number of elements along one axis (`mesh.nx`, `mesh.ny`).
pub const MAX_ELEMENTS_PER_AXIS: usize = 2000;
/// Largest number of sample points of one `[[profile]]`.
pub const MAX_PROFILE_POINTS: usize = 10_000;
/// Largest number of `[[load]]`, `[[probe]]` or `[[profile]]` tables in one scene.
pub const MAX_ITEMS: usize = 10_000;
/// Longest probe or profile name, in bytes (profile names become file names, `profile-NAME.svg`,
/// and file systems cap a name at 255 bytes).
pub const MAX_NAME_BYTES: usize = 100;
/// Every derived quantity the engine builds its matrices from (flexural rigidity, shear
/// stiffness, element areas, foundation stiffness of an element, load resultants) must have a
/// magnitude in `[1/DERIVED_LIMIT, DERIVED_LIMIT]`: the solver forms products and squares of
/// them, which then stay normal doubles (1e±300) — else the scene is refused before any work,
/// naming the key, instead of failing late on a NaN or a zero pivot.
pub const DERIVED_LIMIT: f64 = 1e150;

/// Spellings shared by the parser, the writer and the error messages.
pub(crate) trait Named: Sized + Copy + 'static {
    const ALL: &'static [Self];
    fn name(self) -> &'static str;
}

macro_rules! named_enum {
    ($ty:ident { $($var:ident => $name:literal),+ $(,)? }) => {
        impl $ty {
            /// Every variant, in the order the documentation lists them.
            pub const ALL: &'static [$ty] = &[$($ty::$var),+];

            /// The spelling used in scene files.
            pub fn as_str(self) -> &'static str {
                match self {
                    $($ty::$var => $name),+
                }
            }

            /// The variant spelled `name` in scene files, if any.
            pub fn from_name(name: &str) -> Option<Self> {
                match name {
                    $($name => Some($ty::$var),)+
                    _ => None,
                }
            }
        }

        impl Named for $ty {
            const ALL: &'static [Self] = $ty::ALL;
            fn name(self) -> &'static str {
                self.as_str()
            }
        }

        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}

/// Plate theory (`plate.theory`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Theory {
    /// Reissner–Mindlin: transverse shear deformation, 8-node serendipity elements.
    Mindlin,
    /// Kirchhoff thin plate: Bogner–Fox–Schmit rectangles.
    Kirchhoff,
}
named_enum!(Theory { Mindlin => "mindlin", Kirchhoff => "kirchhoff" });

/// Which part of the plate is modelled (`mesh.symmetry`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Symmetry {
    /// The model picks the smallest part that the plate, supports and loads allow, halving an
    /// axis only when its element count is even.
    #[default]
    Auto,
    /// The full plate.
    None,
    /// Mirror about the plane x = 0 (half of the plate, `nx` even).
    X,
    /// Mirror about the plane y = 0 (half of the plate, `ny` even).
    Y,
    /// Mirror about x = 0 and y = 0 (a quarter of the plate, `nx` and `ny` even).
    Xy,
}
named_enum!(Symmetry { Auto => "auto", None => "none", X => "x", Y => "y", Xy => "xy" });

impl Symmetry {
    /// Whether this explicit choice mirrors about x = 0 (halves the mesh along x).
    pub fn mirrors_x(self) -> bool {
        matches!(self, Symmetry::X | Symmetry::Xy)
    }
    /// Whether this explicit choice mirrors about y = 0 (halves the mesh along y).
    pub fn mirrors_y(self) -> bool {
        matches!(self, Symmetry::Y | Symmetry::Xy)
    }
}

/// Foundation model (`foundation.model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FoundationModel {
    /// Winkler springs: contact pressure = `modulus` × deflection.
    Winkler,
    /// Elastic half-space (Boussinesq), described by its Young's modulus and Poisson's ratio.
    HalfSpace,
    /// No foundation: the plate is held by its supports alone.
    None,
}
named_enum!(FoundationModel { Winkler => "winkler", HalfSpace => "half-space", None => "none" });

/// Interpolation of the Winkler reaction (`foundation.interpolation`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Interpolation {
    /// Consistent flexibility matrix T (paper eq. 22).
    #[default]
    Consistent,
    /// Lumped (diagonal) flexibility.
    Lumped,
}
named_enum!(Interpolation { Consistent => "consistent", Lumped => "lumped" });

/// Discretization of the contact pressure (`foundation.pressure`; docs/method/foundations.md §6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Pressure {
    /// Bilinear on the element vertices, eq. (19) (the paper's; default).
    #[default]
    Bilinear,
    /// One constant pressure per element, Galerkin: $A_e = \int_e N_w$, $T$ of eq. (22).
    Constant,
    /// One constant pressure per element, collocated at the element centres: the element's
    /// pressure acts as its resultant at the centre, and the gap is taken there.
    ConstantCollocation,
}
named_enum!(Pressure {
    Bilinear => "bilinear",
    Constant => "constant",
    ConstantCollocation => "constant-collocation"
});

/// Contact law (`foundation.contact`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Contact {
    /// Unilateral: the foundation reacts in compression only.
    #[default]
    Tensionless,
    /// Bilateral: the foundation reacts in tension too (conventional model).
    Bilateral,
}
named_enum!(Contact { Tensionless => "tensionless", Bilateral => "bilateral" });

/// An edge of the plate `[-lx/2, lx/2] × [-ly/2, ly/2]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, PartialOrd, Ord)]
pub enum Edge {
    /// x = −lx/2
    #[serde(rename = "x-")]
    XMinus,
    /// x = +lx/2
    #[serde(rename = "x+")]
    XPlus,
    /// y = −ly/2
    #[serde(rename = "y-")]
    YMinus,
    /// y = +ly/2
    #[serde(rename = "y+")]
    YPlus,
}
named_enum!(Edge { XMinus => "x-", XPlus => "x+", YMinus => "y-", YPlus => "y+" });

impl Edge {
    /// The edge seen in the mirror about x = 0 (x- ↔ x+, y edges unchanged).
    pub fn mirror_x(self) -> Edge {
        match self {
            Edge::XMinus => Edge::XPlus,
            Edge::XPlus => Edge::XMinus,
            e => e,
        }
    }
    /// The edge seen in the mirror about y = 0 (y- ↔ y+, x edges unchanged).
    pub fn mirror_y(self) -> Edge {
        match self {
            Edge::YMinus => Edge::YPlus,
            Edge::YPlus => Edge::YMinus,
            e => e,
        }
    }
}

/// Support condition of an edge (`support[i].kind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SupportKind {
    /// w = 0 along the edge (rotations free).
    Simple,
    /// w = 0 and all rotations = 0 along the edge.
    Clamped,
}
named_enum!(SupportKind { Simple => "simple", Clamped => "clamped" });

/// The plate (`[plate]`). It occupies `[-lx/2, lx/2] × [-ly/2, ly/2]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plate {
    /// Plate theory.
    pub theory: Theory,
    /// Full size along x (also when symmetry is used), > 0.
    pub lx: f64,
    /// Full size along y, > 0.
    pub ly: f64,
    /// Thickness, > 0.
    pub thickness: f64,
    /// Young's modulus of the plate, > 0.
    pub young: f64,
    /// Poisson's ratio of the plate, 0 ≤ ν < 0.5.
    pub poisson: f64,
    /// Mindlin only; default 5/6. Ignored (and kept at 5/6 by the constructors) for Kirchhoff.
    pub shear_factor: f64,
    /// Mass density ρ (mass per unit volume), ≥ 0; default 0 (weightless). With the scene's
    /// [`Scene::gravity`] g it adds the self-weight ρ g t as a uniform pressure
    /// ([`Scene::self_weight`]).
    pub density: f64,
}

impl Plate {
    /// A Reissner–Mindlin plate with the default shear factor 5/6.
    pub fn mindlin(lx: f64, ly: f64, thickness: f64, young: f64, poisson: f64) -> Plate {
        Plate {
            theory: Theory::Mindlin,
            lx,
            ly,
            thickness,
            young,
            poisson,
            shear_factor: DEFAULT_SHEAR_FACTOR,
            density: 0.0,
        }
    }

    /// A Kirchhoff plate.
    pub fn kirchhoff(lx: f64, ly: f64, thickness: f64, young: f64, poisson: f64) -> Plate {
        Plate { theory: Theory::Kirchhoff, ..Plate::mindlin(lx, ly, thickness, young, poisson) }
    }

    /// The same plate with another shear correction factor (Mindlin only).
    pub fn with_shear_factor(mut self, shear_factor: f64) -> Plate {
        self.shear_factor = shear_factor;
        self
    }

    /// Flexural rigidity D = E t³ / (12 (1 − ν²)) ([`flexural_rigidity`]).
    pub fn flexural_rigidity(&self) -> f64 {
        flexural_rigidity(self.young, self.thickness, self.poisson)
    }
}

/// Flexural rigidity of a plate, D = E t³ / (12 (1 − ν²)): the one definition that the scene
/// checks, the elements and the reports use.
pub fn flexural_rigidity(young: f64, thickness: f64, poisson: f64) -> f64 {
    young * thickness.powi(3) / (12.0 * (1.0 - poisson * poisson))
}

/// The finite-element mesh (`[mesh]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mesh {
    /// Elements along x over the FULL plate.
    pub nx: usize,
    /// Elements along y over the FULL plate.
    pub ny: usize,
    /// Which part of the plate is modelled; default [`Symmetry::Auto`].
    pub symmetry: Symmetry,
}

impl Mesh {
    /// `nx × ny` elements over the full plate, symmetry `auto`.
    pub fn new(nx: usize, ny: usize) -> Mesh {
        Mesh { nx, ny, symmetry: Symmetry::Auto }
    }

    /// The same mesh with an explicit symmetry choice.
    pub fn with_symmetry(mut self, symmetry: Symmetry) -> Mesh {
        self.symmetry = symmetry;
        self
    }
}

/// The foundation (`[foundation]`). Fields that do not apply to the model are ignored; the
/// constructors set them to the canonical values (modulus 0, young 0, poisson 0,
/// interpolation consistent, contact tensionless) that [`Scene::normalized`] also uses.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Foundation {
    /// Foundation model.
    pub model: FoundationModel,
    /// winkler: pressure per unit deflection, > 0.
    pub modulus: f64,
    /// winkler: interpolation of the reaction; default consistent.
    pub interpolation: Interpolation,
    /// half-space: Young's modulus of the half-space, > 0.
    pub young: f64,
    /// half-space: Poisson's ratio of the half-space, 0 ≤ ν ≤ 0.5 (Boussinesq needs only 1 − ν²).
    pub poisson: f64,
    /// winkler and half-space: contact law; default tensionless.
    pub contact: Contact,
    /// winkler and half-space: discretization of the contact pressure; default bilinear.
    #[serde(default)]
    pub pressure: Pressure,
}

impl Foundation {
    /// A tensionless Winkler foundation of modulus `modulus`, consistent interpolation.
    pub fn winkler(modulus: f64) -> Foundation {
        Foundation { model: FoundationModel::Winkler, modulus, ..Foundation::none() }
    }

    /// A tensionless elastic half-space of Young's modulus `young` and Poisson's ratio `poisson`.
    pub fn half_space(young: f64, poisson: f64) -> Foundation {
        Foundation { model: FoundationModel::HalfSpace, young, poisson, ..Foundation::none() }
    }

    /// No foundation (the supports must hold the plate).
    pub fn none() -> Foundation {
        Foundation {
            model: FoundationModel::None,
            modulus: 0.0,
            interpolation: Interpolation::Consistent,
            young: 0.0,
            poisson: 0.0,
            contact: Contact::Tensionless,
            pressure: Pressure::Bilinear,
        }
    }

    /// The same foundation with another contact law.
    pub fn with_contact(mut self, contact: Contact) -> Foundation {
        self.contact = contact;
        self
    }

    /// The same foundation with another pressure discretization.
    pub fn with_pressure(mut self, pressure: Pressure) -> Foundation {
        self.pressure = pressure;
        self
    }

    /// The same foundation with another interpolation (Winkler only).
    pub fn with_interpolation(mut self, interpolation: Interpolation) -> Foundation {
        self.interpolation = interpolation;
        self
    }

    /// This foundation with the fields that do not apply to its model set to canonical values.
    pub fn normalized(&self) -> Foundation {
        let none = Foundation::none();
        match self.model {
            FoundationModel::Winkler => Foundation { young: 0.0, poisson: 0.0, ..self.clone() },
            FoundationModel::HalfSpace => {
                Foundation { modulus: 0.0, interpolation: Interpolation::Consistent, ..self.clone() }
            }
            FoundationModel::None => none,
        }
    }
}

/// A supported edge (`[[support]]`); edges not listed are free.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Support {
    /// Which edge.
    pub edge: Edge,
    /// Simple or clamped.
    pub kind: SupportKind,
}

/// A load (`[[load]]`). Positive loads push the plate onto the foundation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Load {
    /// `kind = "point"`: a force at (x, y), inside the closed plate.
    Point {
        /// Position x.
        x: f64,
        /// Position y.
        y: f64,
        /// Force (≠ 0).
        force: f64,
    },
    /// `kind = "uniform"`: a pressure over the whole plate.
    Uniform {
        /// Pressure (force per unit area, ≠ 0).
        pressure: f64,
    },
    /// `kind = "patch"`: a pressure over the rectangle `[x0, x1] × [y0, y1]` inside the plate.
    Patch {
        /// `[x0, x1]`, x0 < x1.
        x: [f64; 2],
        /// `[y0, y1]`, y0 < y1.
        y: [f64; 2],
        /// Pressure (≠ 0).
        pressure: f64,
    },
    /// `kind = "edge-moment"`: a distributed moment along an edge, per unit length; `moment` is
    /// the boundary value of the sagging-positive normal moment it imposes (mx on x-edges,
    /// my on y-edges).
    EdgeMoment {
        /// Which edge.
        edge: Edge,
        /// Moment per unit length (≠ 0).
        moment: f64,
    },
}

impl Load {
    /// A point force at (x, y).
    pub fn point(x: f64, y: f64, force: f64) -> Load {
        Load::Point { x, y, force }
    }
    /// A uniform pressure over the whole plate.
    pub fn uniform(pressure: f64) -> Load {
        Load::Uniform { pressure }
    }
    /// A pressure over the rectangle `[x0, x1] × [y0, y1]`.
    pub fn patch(x: [f64; 2], y: [f64; 2], pressure: f64) -> Load {
        Load::Patch { x, y, pressure }
    }
    /// A distributed moment along an edge (sagging-positive boundary value).
    pub fn edge_moment(edge: Edge, moment: f64) -> Load {
        Load::EdgeMoment { edge, moment }
    }
    /// The scene-file spelling of this load's `kind`.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Load::Point { .. } => "point",
            Load::Uniform { .. } => "uniform",
            Load::Patch { .. } => "patch",
            Load::EdgeMoment { .. } => "edge-moment",
        }
    }
}

/// A point where every field is reported (`[[probe]]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Probe {
    /// Unique, non-empty name (the key in the result's `probes` object).
    pub name: String,
    /// Position x, inside the closed plate.
    pub x: f64,
    /// Position y, inside the closed plate.
    pub y: f64,
}

/// A straight line along which every field is reported (`[[profile]]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Profile {
    /// Unique, non-empty name (the key in the result's `profiles` object).
    pub name: String,
    /// Start point `[x, y]`, inside the closed plate.
    pub from: [f64; 2],
    /// End point `[x, y]`, inside the closed plate, ≠ `from`.
    pub to: [f64; 2],
    /// Number of equally spaced sample points, endpoints included, ≥ 2.
    pub points: usize,
}

/// `solver.formulation`: which of the paper's three LCP formulations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum FormulationChoice {
    /// Let the engine choose.
    #[default]
    Auto,
    /// Formulation 1 (plate displacements and reactions, eqs. 25–28).
    F1,
    /// Formulation 2 (reactions, eqs. 29–31).
    F2,
    /// Formulation 3 (by condensation onto the contact nodes: z the gap, w the reaction,
    /// eqs. 32–35).
    F3,
}

impl FormulationChoice {
    /// Every variant.
    pub const ALL: &'static [FormulationChoice] =
        &[FormulationChoice::Auto, FormulationChoice::F1, FormulationChoice::F2, FormulationChoice::F3];

    /// The formulation number 1, 2 or 3 (`None` for auto).
    pub fn number(self) -> Option<u8> {
        match self {
            FormulationChoice::Auto => None,
            FormulationChoice::F1 => Some(1),
            FormulationChoice::F2 => Some(2),
            FormulationChoice::F3 => Some(3),
        }
    }

    /// The formulation with number `n` (1, 2 or 3).
    pub fn from_number(n: i64) -> Option<FormulationChoice> {
        match n {
            1 => Some(FormulationChoice::F1),
            2 => Some(FormulationChoice::F2),
            3 => Some(FormulationChoice::F3),
            _ => None,
        }
    }
}

impl std::fmt::Display for FormulationChoice {
    /// `auto`, `1`, `2` or `3`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.number() {
            Some(n) => write!(f, "{n}"),
            None => f.write_str("auto"),
        }
    }
}

/// `solver.lcp`: which LCP solver.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum LcpChoice {
    /// Lemke while it is cheap, else the fastest certified solver.
    #[default]
    Auto,
    /// Lemke's complementary pivoting.
    Lemke,
    /// block principal pivoting
    Bpp,
    /// the sparse active-set solver of Winkler foundations ([`crate::formulation::active_set`]):
    /// formulation 2's LCP solved on the sparse system, no dense matrix
    ActiveSet,
}
named_enum!(LcpChoice { Auto => "auto", Lemke => "lemke", Bpp => "bpp", ActiveSet => "active-set" });

/// Solver choices (`[solver]`); defaults auto/auto.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Solver {
    /// LCP formulation.
    pub formulation: FormulationChoice,
    /// LCP solver.
    pub lcp: LcpChoice,
}

/// One analysis, validated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Scene {
    /// Scene-file schema, 1.
    pub schema: u32,
    /// Free text; default "".
    pub title: String,
    /// The plate.
    pub plate: Plate,
    /// The mesh.
    pub mesh: Mesh,
    /// The foundation.
    pub foundation: Foundation,
    /// Supported edges (`[[support]]`), each edge at most once; unlisted edges are free.
    pub supports: Vec<Support>,
    /// Loads (`[[load]]`), at least one.
    pub loads: Vec<Load>,
    /// Probes (`[[probe]]`).
    pub probes: Vec<Probe>,
    /// Profiles (`[[profile]]`).
    pub profiles: Vec<Profile>,
    /// Solver choices.
    pub solver: Solver,
    /// Acceleration of gravity g (top-level `gravity`), > 0 when `plate.density` is set, else 0.
    pub gravity: f64,
    /// Named load cases (`[[case]]`); when present the top-level `loads` are empty.
    pub cases: Vec<Case>,
    /// Load combinations (`[[combination]]`); each is solved as its own tensionless problem.
    pub combinations: Vec<Combination>,
    /// Unit names for the labels of the outputs (`[units]`, optional; [`Units`]).
    #[serde(default, skip_serializing_if = "Units::is_empty")]
    pub units: Units,
}

impl Scene {
    /// A scene with no supports, loads, probes or profiles yet, title "", solver auto/auto.
    /// Add the rest with the `with_*` methods, then [`validate`](Scene::validate).
    pub fn new(plate: Plate, mesh: Mesh, foundation: Foundation) -> Scene {
        Scene {
            schema: SCHEMA,
            title: String::new(),
            plate,
            mesh,
            foundation,
            supports: Vec::new(),
            loads: Vec::new(),
            probes: Vec::new(),
            profiles: Vec::new(),
            solver: Solver::default(),
            gravity: 0.0,
            cases: Vec::new(),
            combinations: Vec::new(),
            units: Units::default(),
        }
    }

    /// Sets the title.
    pub fn with_title(mut self, title: impl Into<String>) -> Scene {
        self.title = title.into();
        self
    }

    /// Adds a supported edge.
    pub fn with_support(mut self, edge: Edge, kind: SupportKind) -> Scene {
        self.supports.push(Support { edge, kind });
        self
    }

    /// Adds a load.
    pub fn with_load(mut self, load: Load) -> Scene {
        self.loads.push(load);
        self
    }

    /// Adds a probe.
    pub fn with_probe(mut self, name: impl Into<String>, x: f64, y: f64) -> Scene {
        self.probes.push(Probe { name: name.into(), x, y });
        self
    }

    /// Adds a profile of `points` equally spaced points from `from` to `to`.
    pub fn with_profile(
        mut self,
        name: impl Into<String>,
        from: [f64; 2],
        to: [f64; 2],
        points: usize,
    ) -> Scene {
        self.profiles.push(Profile { name: name.into(), from, to, points });
        self
    }

    /// Sets the mesh symmetry.
    pub fn with_symmetry(mut self, symmetry: Symmetry) -> Scene {
        self.mesh.symmetry = symmetry;
        self
    }

    /// Sets the solver choices.
    pub fn with_solver(mut self, formulation: FormulationChoice, lcp: LcpChoice) -> Scene {
        self.solver = Solver { formulation, lcp };
        self
    }

    /// Parses a scene file (schema 1), fills the defaults and validates it.
    ///
    /// Unknown keys, missing required keys, wrong types, values out of range and physically
    /// meaningless combinations are refused with a [`SceneError`] that names the dotted key,
    /// the value as written and its 1-based line. Never panics.
    pub fn from_toml_str(text: &str) -> Result<Scene, SceneError> {
        let (scene, locations) = parse::parse(text)?;
        scene.validate().map_err(|e| locations.locate(e))?;
        Ok(scene)
    }

    /// Reads and parses a scene file ([`Scene::from_toml_str`]). I/O failures come out as
    /// [`crate::Error::Io`], malformed scenes as [`crate::Error::Scene`].
    pub fn from_file(path: impl AsRef<std::path::Path>) -> Result<Scene, crate::Error> {
        let path = path.as_ref();
        let bytes = std::fs::read(path).map_err(|source| crate::Error::Io {
            context: format!("cannot read scene file {}", path.display()),
            source,
        })?;
        let text = String::from_utf8(bytes).map_err(|e| {
            SceneError::new(
                "",
                "",
                format!(
                    "{} is not UTF-8 text (invalid byte at offset {})",
                    path.display(),
                    e.utf8_error().valid_up_to()
                ),
            )
        })?;
        Ok(Scene::from_toml_str(&text)?)
    }

    /// Writes the scene as a schema-1 TOML file. Only the keys that apply are written
    /// (`shear_factor` for Mindlin plates, `modulus`/`interpolation` for Winkler,
    /// `young`/`poisson` for the half-space, ...), so
    /// `Scene::from_toml_str(&s.to_toml_string()) == Ok(s.normalized())` for every valid `s`,
    /// and `== Ok(s)` when `s` is already [normalized](Scene::normalized) (as the constructors
    /// make it).
    pub fn to_toml_string(&self) -> String {
        write::to_toml(self)
    }

    /// This scene with the fields that do not apply set to canonical values: the Kirchhoff
    /// `shear_factor` to 5/6, and the foundation fields per [`Foundation::normalized`].
    pub fn normalized(&self) -> Scene {
        let mut s = self.clone();
        if s.plate.theory == Theory::Kirchhoff {
            s.plate.shear_factor = DEFAULT_SHEAR_FACTOR;
        }
        s.foundation = s.foundation.normalized();
        s
    }
}

/// A malformed scene: the key (dotted path, e.g. `load[2].x`), the offending value, the line
/// (1-based, for file input) and what is wrong.
///
/// Displayed as `line L: KEY = VALUE: MESSAGE`; the `line L: ` part is left out when the line is
/// unknown (scenes built in code), ` = VALUE` when the key is missing (empty value), and
/// `KEY = VALUE: ` when the error is not about one key (TOML syntax errors, empty key).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}", self.render())]
pub struct SceneError {
    /// Dotted key, e.g. `plate.poisson`, `load[2].x` (indices from 0, in file order); `load`
    /// for the `[[load]]` array as a whole; empty for TOML syntax errors.
    pub key: String,
    /// The value as written in the file (for scenes built in code: as `to_toml_string` would
    /// write it); empty when the key is missing.
    pub value: String,
    /// 1-based line of the key in the file; `None` for scenes built in code.
    pub line: Option<usize>,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl SceneError {
    /// An error about `key` with value `value` (line unknown).
    pub fn new(key: impl Into<String>, value: impl Into<String>, message: impl Into<String>) -> SceneError {
        SceneError { key: key.into(), value: value.into(), line: None, message: message.into() }
    }

    /// The same error at 1-based line `line`.
    pub fn at_line(mut self, line: usize) -> SceneError {
        self.line = Some(line);
        self
    }

    fn render(&self) -> String {
        let mut s = String::new();
        if let Some(l) = self.line {
            s.push_str(&format!("line {l}: "));
        }
        if !self.key.is_empty() {
            s.push_str(&self.key);
            if !self.value.is_empty() {
                s.push_str(" = ");
                s.push_str(&self.value);
            }
            s.push_str(": ");
        }
        s.push_str(&self.message);
        s
    }
}
