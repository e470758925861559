//! The tables of a scene (`[plate]`, `[mesh]`, `[foundation]`, `[[support]]`, `[[load]]`,
//! `[[probe]]`, `[[profile]]`, `[solver]`): their fields, constructors and the quantities
//! derived from them (the flexural rigidity D = E t³ / (12 (1 − ν²)), the Winkler modulus of
//! a half-space, ...).

use serde::{Deserialize, Serialize};

use super::keywords::{
    Contact, Edge, FormulationChoice, FoundationModel, Interpolation, LcpChoice, Pressure, SupportKind,
    Symmetry, Theory,
};
use super::DEFAULT_SHEAR_FACTOR;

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
    /// [`Scene::gravity`](super::Scene::gravity) g it adds the self-weight ρ g t as a uniform pressure
    /// ([`Scene::self_weight`](super::Scene::self_weight)).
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
/// interpolation consistent, contact tensionless) that [`Scene::normalized`](super::Scene::normalized) also uses.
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

/// Solver choices (`[solver]`); defaults auto/auto.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Solver {
    /// LCP formulation.
    pub formulation: FormulationChoice,
    /// LCP solver.
    pub lcp: LcpChoice,
}
