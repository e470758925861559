//! `[[column]]`s and `[[pile]]`s: names, places on the plate, values.

use super::*;

impl Scene {
    /// `[[column]]`s and `[[pile]]`s: unique names, on the plate (a footprint wholly on it),
    /// finite values, something applied; piles apart, positive stiffness and capacities.
    pub(super) fn validate_columns_and_piles(&self, bounds: &PlateArea) -> Res {
        let s = self;
        for (what, n) in [("column", s.columns.len()), ("pile", s.piles.len())] {
            if n > MAX_ITEMS {
                return fail(what, "", format!("at most {MAX_ITEMS} [[{what}]] tables are allowed"));
            }
        }
        let mut names: HashMap<&str, usize> = HashMap::new();
        for (i, c) in s.columns.iter().enumerate() {
            let k = |f: &str| format!("column[{i}].{f}");
            new_name(&mut names, "column", i, &c.name, UNIQUE)?;
            bounds.point(&k("at"), c.at, "the column")?;
            if let Some(b) = c.size {
                if !(b[0].is_finite() && b[1].is_finite() && b[0] > 0.0 && b[1] > 0.0) {
                    return fail(
                        k("size"),
                        fmt_pair(b),
                        "the footprint [bx, by] needs two finite sizes > 0 (omit `size` for a point column)",
                    );
                }
                let (on, all) = bounds.rect_on_plate(c.footprint());
                if on.is_nan() || on < all * (1.0 - 1e-12) {
                    return fail(
                        k("size"),
                        fmt_pair(b),
                        format!(
                            "the footprint {} × {} centred at {} reaches off the plate (outside the outline \
                             or into an opening): it must lie wholly on the plate",
                            fmt_num(b[0]),
                            fmt_num(b[1]),
                            fmt_pair(c.at)
                        ),
                    );
                }
            }
            if !c.force.is_finite() {
                return fail(k("force"), fmt_num(c.force), "the column force must be a finite number");
            }
            if !(c.moment[0].is_finite() && c.moment[1].is_finite()) {
                return fail(k("moment"), fmt_pair(c.moment), "the base moments must be finite numbers");
            }
            if c.force == 0.0 && c.moment == [0.0, 0.0] {
                return fail(
                    k("force"),
                    fmt_num(c.force),
                    "the column applies nothing: give a non-zero force or moment (a moment alone, a \
                     couple, is allowed)",
                );
            }
        }
        let mut names: HashMap<&str, usize> = HashMap::new();
        for (i, p) in s.piles.iter().enumerate() {
            let k = |f: &str| format!("pile[{i}].{f}");
            new_name(&mut names, "pile", i, &p.name, UNIQUE)?;
            bounds.point(&k("at"), p.at, "the pile")?;
            if let Some(j) = s.piles[..i].iter().position(|q| {
                (q.at[0] - p.at[0]).abs() <= bounds.tol && (q.at[1] - p.at[1]).abs() <= bounds.tol
            }) {
                return fail(
                    k("at"),
                    fmt_pair(p.at),
                    format!("pile[{j}] stands at the same point: two piles need two positions (or give one pile their summed stiffness)"),
                );
            }
            positive(&k("stiffness"), p.stiffness, "the pile's axial stiffness")?;
            if !p.tension
                && s.foundation.model != FoundationModel::None
                && s.foundation.contact == crate::scene::Contact::Bilateral
            {
                // (the value as written: none when `tension` is left at its default; the parser
                // puts back a written `false`)
                return fail(
                    k("tension"),
                    "",
                    "a compression-only pile is a unilateral contact, but foundation.contact = \"bilateral\" \
                     makes the soil pull too: set tension = true on the piles, or contact = \"tensionless\"",
                );
            }
            if let Some(c) = p.capacity {
                positive(&k("capacity"), c, "the pile's compression capacity")?;
            }
            if let Some(c) = p.tension_capacity {
                if !p.tension {
                    return fail(
                        k("tension_capacity"),
                        fmt_num(c),
                        "a compression-only pile (tension = false, the default) carries no tension: set \
                         tension = true or remove tension_capacity",
                    );
                }
                positive(&k("tension_capacity"), c, "the pile's tension capacity")?;
            }
        }
        if let Some(d) = s.design.punching_distance {
            positive("design.punching_distance", d, "the punching control perimeter's distance")?;
        }
        if let Some(a) = s.foundation.allowable {
            positive("foundation.allowable", a, "the allowable bearing pressure")?;
            if s.foundation.model == FoundationModel::None {
                return fail(
                    "foundation.allowable",
                    fmt_num(a),
                    "an allowable bearing pressure needs a foundation (model = \"none\" has no soil)",
                );
            }
        }
        if let (Some(g), false) = (&s.foundation.allowable_group, s.has_cases()) {
            return fail(
                "foundation.allowable_group",
                fmt_str(g),
                "a scene without [[case]]s has no combinations and no groups: remove \
                 allowable_group (the allowable then applies to the one load set)",
            );
        }
        Ok(())
    }
}
