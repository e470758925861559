//! Load cases, combinations and self-weight: how a scene with several load sets becomes the
//! plain scenes that are solved.
//!
//! A *case* k is a named set of loads $L_k$ (`[[case]]` with its `[[case.load]]` tables); a
//! *combination* c is a name and a factor $f_{ck}$ per case (`[[combination]]`,
//! `factors = { dead = 1.35, live = 1.5 }`). The combination applies the loads
//! $\sum_k f_{ck} L_k$ — every load of case k with its force, pressure or moment multiplied by
//! $f_{ck}$ — and **is solved as its own tensionless problem**. The contact problem is
//! nonlinear (eq. 24: the contact set depends on the load), so the response to a combination is
//! not the combination of the responses, $\mathbf u(\sum_k f_k L_k) \ne \sum_k f_k
//! \mathbf u(L_k)$, as soon as any part of the plate lifts off; superposing case results would
//! give reactions of the wrong sign where one case lifts the plate and another presses it.
//!
//! *Self-weight*: `plate.density` ρ with the top-level `gravity` g adds the uniform pressure
//! $\rho\, g\, t$ (t the thickness) to the scene's loads ([`Scene::self_weight`]), so a plate
//! of area $l_x l_y$ weighs $\rho g t l_x l_y$. In a combination it is the pseudo-case
//! [`SELF_WEIGHT`] (`"self-weight"`), with factor 1 unless the combination lists it.
//!
//! Without `[[combination]]`, every case is solved alone (factor 1) and named after it.

use super::validate::{fail_key, new_name, UNIQUE};
use super::{Load, Scene, SceneError, MAX_ITEMS};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// The name of the self-weight in a combination's `factors`.
pub const SELF_WEIGHT: &str = "self-weight";

/// A named load case (`[[case]]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Case {
    /// Unique, non-empty name (not [`SELF_WEIGHT`]).
    pub name: String,
    /// Its loads (`[[case.load]]`); a case needs at least one load or column.
    pub loads: Vec<Load>,
    /// Its shares of the columns' loads (`[[case.column]]`): a column of one name may appear in
    /// several cases, at the same place with the same footprint; a combination adds its shares.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub columns: Vec<super::Column>,
}

/// A load combination (`[[combination]]`): a factor per case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Combination {
    /// Unique, non-empty name.
    pub name: String,
    /// `(case name, factor)` in file order; cases not listed have factor 0, the self-weight
    /// ([`SELF_WEIGHT`]) factor 1.
    pub factors: Vec<(String, f64)>,
    /// The combination's group (`group = "ULS"`, `"SLS"` or any name): the envelope is also
    /// formed per group, and `foundation.allowable_group` names the group the allowable
    /// bearing pressure applies to. `None`: in no group (the envelope over all only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub group: Option<String>,
}

impl Load {
    /// This load with its force, pressure or moment multiplied by `factor`.
    pub fn scaled(&self, factor: f64) -> Load {
        match *self {
            Load::Point { x, y, force } => Load::Point { x, y, force: force * factor },
            Load::Uniform { pressure } => Load::Uniform { pressure: pressure * factor },
            Load::Patch { x, y, pressure } => Load::Patch { x, y, pressure: pressure * factor },
            Load::EdgeMoment { edge, moment } => Load::EdgeMoment { edge, moment: moment * factor },
            Load::Line { from, to, force } => {
                Load::Line { from, to, force: [force[0] * factor, force[1] * factor] }
            }
        }
    }
}

impl Combination {
    /// The factor of case `name` (0 when not listed; 1 for an unlisted [`SELF_WEIGHT`]).
    pub fn factor(&self, name: &str) -> f64 {
        let default = if name == SELF_WEIGHT { 1.0 } else { 0.0 };
        self.factors.iter().find(|(n, _)| n == name).map_or(default, |(_, f)| *f)
    }
}

impl Scene {
    /// The self-weight as a uniform load, pressure ρ g t (`plate.density` × `gravity` ×
    /// `plate.thickness`), when the plate has a density.
    pub fn self_weight(&self) -> Option<Load> {
        (self.plate.density > 0.0)
            .then(|| Load::uniform(self.plate.density * self.gravity * self.plate.thickness))
    }

    /// Whether the plate or one of its zones has a density (then the self-weight ρ g t acts,
    /// element by element, and `gravity` is set).
    pub fn has_self_weight(&self) -> bool {
        self.plate.density > 0.0 || self.zones.iter().any(|z| z.density.is_some_and(|d| d > 0.0))
    }

    /// Whether the plate is uniform: no zone changes its thickness, material or density (then
    /// its self-weight is the one uniform pressure [`Scene::self_weight`]).
    pub fn is_homogeneous(&self) -> bool {
        self.zones.is_empty()
    }

    /// The same scene with its self-weight as an explicit uniform `[[load]]` (density and
    /// gravity 0): the same problem, for code that reads the loads (analytic references). A
    /// zoned plate's self-weight is not uniform: the scene is returned as it is.
    pub fn self_weight_as_load(&self) -> Scene {
        let mut s = self.clone();
        if !self.is_homogeneous() {
            return s;
        }
        if let Some(w) = self.self_weight() {
            s.loads.push(w);
            s.plate.density = 0.0;
            s.gravity = 0.0;
        }
        s
    }

    /// Whether the contact is unilateral, so that the problem is an LCP: a tensionless
    /// foundation, or compression-only piles under a plate without soil (the validation refuses
    /// compression-only piles on bilateral soil).
    pub fn is_unilateral(&self) -> bool {
        use super::{Contact, FoundationModel};
        match self.foundation.model {
            FoundationModel::None => self.piles.iter().any(|p| !p.tension),
            _ => self.foundation.contact == Contact::Tensionless,
        }
    }

    /// Combination `c` with every factor written out, in the cases' order: 0 for a case it
    /// leaves out, then the self-weight's (1 unless given) when the plate has weight. The same
    /// combination ([`Combination::factor`] is unchanged); what the reports and the input echo
    /// show, so that no factor is implicit.
    pub fn explicit_factors(&self, c: &Combination) -> Combination {
        let mut factors: Vec<(String, f64)> =
            self.cases.iter().map(|case| (case.name.clone(), c.factor(&case.name))).collect();
        if self.has_self_weight() {
            factors.push((SELF_WEIGHT.to_string(), c.factor(SELF_WEIGHT)));
        }
        Combination { name: c.name.clone(), factors, group: c.group.clone() }
    }

    /// Whether the scene has load cases (then `run` solves its combinations).
    pub fn has_cases(&self) -> bool {
        !self.cases.is_empty()
    }

    /// The combinations `run` solves: the `[[combination]]`s, or, when there are none, one per
    /// case with factor 1, named after the case.
    pub fn effective_combinations(&self) -> Vec<Combination> {
        if self.combinations.is_empty() {
            self.cases
                .iter()
                .map(|c| Combination {
                    name: c.name.clone(),
                    factors: vec![(c.name.clone(), 1.0)],
                    group: None,
                })
                .collect()
        } else {
            self.combinations.clone()
        }
    }

    /// The plain scene (no cases) of combination `c`: the loads of every case times its factor
    /// (factor 0 drops them), the density times the self-weight factor, the title suffixed with
    /// the combination's name.
    pub fn combination_scene(&self, c: &Combination) -> Scene {
        let mut s = self.clone();
        if s.mesh.size.is_some() {
            // one mesh for every combination: each case's load points stay grid lines
            s.mesh.pinned.extend(crate::model::layout::load_points(self));
        }
        s.cases.clear();
        s.combinations.clear();
        s.loads = self
            .cases
            .iter()
            .flat_map(|case| {
                let f = c.factor(&case.name);
                case.loads.iter().filter(move |_| f != 0.0).map(move |l| l.scaled(f))
            })
            .collect();
        // the columns: each case's share times its factor, added by name (in order of first
        // appearance)
        s.columns = Vec::new();
        for case in &self.cases {
            let f = c.factor(&case.name);
            if f == 0.0 {
                continue;
            }
            for col in &case.columns {
                let share = col.scaled(f);
                match s.columns.iter_mut().find(|k| k.name == col.name) {
                    Some(k) => {
                        k.force += share.force;
                        k.moment[0] += share.moment[0];
                        k.moment[1] += share.moment[1];
                    }
                    None => s.columns.push(share),
                }
            }
        }
        let f = c.factor(SELF_WEIGHT);
        s.plate.density = self.plate.density * f;
        for z in &mut s.zones {
            z.density = z.density.map(|d| d * f);
        }
        if !s.has_self_weight() {
            s.gravity = 0.0;
        }
        // the allowable bearing pressure applies to the combinations of its group only
        if let Some(g) = &self.foundation.allowable_group {
            if c.group.as_deref() != Some(g.as_str()) {
                s.foundation.allowable = None;
            }
        }
        s.foundation.allowable_group = None;
        s.title = format!("{} [combination {}]", self.title, c.name);
        s
    }

    /// The checks of a scene with cases or combinations: names, factors, no top-level loads;
    /// then each case's loads (as a plain scene, keys `case[i].load[j]…`) and each combination
    /// (its plain scene: symmetry, representable resultants) by [`Scene::validate`].
    pub(crate) fn validate_cases(&self) -> Result<(), SceneError> {
        let s = self;
        if s.cases.is_empty() {
            return fail_key(
                "combination[0]",
                "",
                "a [[combination]] combines [[case]]s, but the scene has none: put the loads in \
                 [[case]] tables",
            );
        }
        if !s.columns.is_empty() {
            return fail_key(
                "column[0]",
                "",
                "with [[case]]s every column load belongs to a case: move this [[column]] into a \
                 [[case.column]] (a column of one name may appear in several cases)",
            );
        }
        if !s.loads.is_empty() {
            return fail_key(
                "load[0]",
                "",
                "with [[case]]s every load belongs to a case: move this [[load]] into a \
                 [[case.load]] (a load present in every combination is a case with factor 1 in each)",
            );
        }
        for (what, n) in [("case", s.cases.len()), ("combination", s.combinations.len())] {
            if n > MAX_ITEMS {
                return fail_key(what, "", format!("at most {MAX_ITEMS} [[{what}]] tables are allowed"));
            }
        }
        let mut names: HashMap<&str, usize> = HashMap::new();
        for (i, c) in s.cases.iter().enumerate() {
            new_name(&mut names, "case", i, &c.name, UNIQUE)?;
            if c.name == SELF_WEIGHT {
                return fail_key(
                    format!("case[{i}].name"),
                    super::write::fmt_str(&c.name),
                    "\"self-weight\" is reserved: it is the plate's own weight (plate.density)",
                );
            }
            if c.loads.is_empty() && c.columns.is_empty() {
                return fail_key(
                    format!("case[{i}].load"),
                    "",
                    "a case needs at least one [[case.load]] or [[case.column]]",
                );
            }
            let mut plain = s.clone();
            plain.cases.clear();
            plain.combinations.clear();
            plain.loads = c.loads.clone();
            plain.columns = c.columns.clone();
            plain.foundation.allowable_group = None;
            plain.validate().map_err(|e| {
                // the case's own tables: keys and the indices its message names
                let inner = |s: &str| {
                    s.replace("load[", &format!("case[{i}].load["))
                        .replace("column[", &format!("case[{i}].column["))
                };
                if e.key.starts_with("load") || e.key.starts_with("column") {
                    return SceneError { key: inner(&e.key), message: inner(&e.message), ..e };
                }
                e
            })?;
        }
        // a column of one name stands at one place with one footprint in every case
        let mut first: HashMap<&str, (usize, usize)> = HashMap::new();
        for (i, c) in s.cases.iter().enumerate() {
            for (j, col) in c.columns.iter().enumerate() {
                match first.get(col.name.as_str()) {
                    None => {
                        first.insert(&col.name, (i, j));
                    }
                    Some(&(i0, j0)) => {
                        let other = &s.cases[i0].columns[j0];
                        // (a duplicate inside one case was refused by its own validation)
                        if other.at != col.at || other.size != col.size {
                            // the key that differs: `at`, else `size` (absent in one of them: its
                            // column's table)
                            let (key, value) = if other.at != col.at {
                                (format!("case[{i}].column[{j}].at"), super::write::fmt_pair(col.at))
                            } else if let Some(b) = col.size {
                                (format!("case[{i}].column[{j}].size"), super::write::fmt_pair(b))
                            } else {
                                (format!("case[{i}].column[{j}]"), String::new())
                            };
                            return fail_key(
                                key,
                                value,
                                format!(
                                    "column \"{}\" is placed differently in case[{i0}] (at {}{}): a column's \
                                     shares in several cases must have the same `at` and `size`",
                                    col.name,
                                    super::write::fmt_pair(other.at),
                                    other.size.map_or(String::new(), |b| format!(", size {}", super::write::fmt_pair(b)))
                                ),
                            );
                        }
                    }
                }
            }
        }
        let mut seen: HashMap<&str, usize> = HashMap::new();
        for (k, c) in s.combinations.iter().enumerate() {
            new_name(&mut seen, "combination", k, &c.name, "")?;
            if let Some(g) = &c.group {
                super::validate::name(&format!("combination[{k}].group"), g, "combination group")?;
            }
            if c.factors.is_empty() {
                return fail_key(
                    format!("combination[{k}].factors"),
                    "",
                    "a combination needs at least one factor: factors = { CASE = FACTOR, ... }",
                );
            }
            for (n, f) in &c.factors {
                let fkey = format!("combination[{k}].factors.{n}");
                let is_case = names.contains_key(n.as_str());
                if n == SELF_WEIGHT && !s.has_self_weight() {
                    return fail_key(
                        fkey,
                        super::write::fmt_num(*f),
                        "the plate has no self-weight: set plate.density and gravity, or remove this factor",
                    );
                }
                if n != SELF_WEIGHT && !is_case {
                    let all: Vec<&str> = s.cases.iter().map(|c| c.name.as_str()).collect();
                    return fail_key(
                        fkey,
                        super::write::fmt_num(*f),
                        format!("no such case; cases: {}", all.join(", ")),
                    );
                }
                if !f.is_finite() || (n == SELF_WEIGHT && *f < 0.0) {
                    return fail_key(
                        fkey,
                        super::write::fmt_num(*f),
                        "a factor must be finite (and ≥ 0 for the self-weight)",
                    );
                }
            }
            let plain = s.combination_scene(c);
            if plain.loads.is_empty() && plain.columns.is_empty() && !plain.has_self_weight() {
                return fail_key(
                    format!("combination[{k}].factors"),
                    "",
                    "every factor of this combination is 0: it applies no load",
                );
            }
            plain.validate().map_err(|e| SceneError {
                key: if e.key.starts_with("load") || e.key.starts_with("column") {
                    format!("combination[{k}]")
                } else {
                    e.key
                },
                message: format!("in combination \"{}\": {}", c.name, e.message),
                ..e
            })?;
        }
        if let Some(g) = &s.foundation.allowable_group {
            let groups: Vec<&str> = s.groups();
            if !groups.contains(&g.as_str()) {
                let known = if groups.is_empty() {
                    "no [[combination]] has a `group`: give the combinations it applies to \
                     group = NAME"
                        .to_string()
                } else {
                    format!("no combination is in this group; groups: {}", groups.join(", "))
                };
                return fail_key("foundation.allowable_group", super::write::fmt_str(g), known);
            }
        }
        Ok(())
    }

    /// The combination groups (`group` of the `[[combination]]`s), in order of first
    /// appearance.
    pub fn groups(&self) -> Vec<&str> {
        let mut out: Vec<&str> = Vec::new();
        for g in self.combinations.iter().filter_map(|c| c.group.as_deref()) {
            if !out.contains(&g) {
                out.push(g);
            }
        }
        out
    }
}
