//! Each pile's answer on the full plate: its force $F$, head deflection $w_p = N_w\mathbf u$,
//! whether it carries force, and its utilisation.
//!
//! The modelled part holds the share s of a pile on a mirror plane (½, ¼ on two,
//! [`crate::model::Mirror::share`]) with the stiffness $s\,k$, so the full pile's force is the
//! part's force over s: $F = a_p r / s$ for a compression-only pile (its contact unknown
//! $r = F_{part}/a_p$), $F = k\,w_p$ for one that pulls too (a spring in K). A pile in the
//! mirrored-away part is the image of a modelled one: its force and deflection are its twin's.
//! A compression-only pile is `active` when $F > 0$ (lifted off, its force is exactly zero by
//! the LCP); a pile that pulls is always active. Utilisation: $F / N_{Rd}$ in compression,
//! $-F / N_{t,Rd}$ in tension, where the scene gives those capacities.

use crate::assembly::System;
use crate::formulation::Fields;
use crate::model::Model;
use crate::result::PileOut;
use crate::scene::Scene;

/// The answer for every pile of the scene, in scene order, with its name.
pub fn results(scene: &Scene, model: &Model, sys: &System, f: &Fields) -> Vec<(String, PileOut)> {
    let tol = 1e-9 * model.h_min();
    scene
        .piles
        .iter()
        .map(|p| {
            // the modelled pile standing at this one's folded position (itself, or its twin)
            let ([fx, fy], _, _) = model.fold(p.at[0], p.at[1]);
            let twin = sys.piles.iter().find(|row| {
                let site = &model.piles[row.site];
                (site.at[0] - fx).abs() <= tol && (site.at[1] - fy).abs() <= tol
            });
            let (force, w) = match twin {
                Some(row) => {
                    let share = model.piles[row.site].share;
                    (row.force(&f.u, &f.r) / share, row.deflection(&f.u))
                }
                None => (0.0, 0.0), // (the validation keeps every pile on the plate)
            };
            let utilisation = if force >= 0.0 {
                p.capacity.map(|c| force / c)
            } else {
                p.tension_capacity.map(|c| -force / c)
            };
            let out = PileOut {
                at: p.at,
                force,
                w,
                active: p.tension || force > 0.0,
                utilisation,
                stiffness: p.stiffness,
                tension: p.tension,
            };
            (p.name.clone(), out)
        })
        .collect()
}
