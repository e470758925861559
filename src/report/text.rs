//! The readable summary printed on stdout by `tensionless run`.

use super::RunResult;
use std::fmt::Write;

/// Multi-line human-readable summary of a result.
pub fn summary(r: &RunResult) -> String {
    let mut s = String::new();
    let m = &r.model;
    let v = &r.solve;
    let _ = writeln!(s, "{}", if r.title.is_empty() { "tensionless run" } else { &r.title });
    let _ = writeln!(
        s,
        "model     {} plate, {} foundation ({}), symmetry {}: {} elements, {} nodes, {} DOFs, {} contact nodes",
        m.theory, m.foundation, m.contact, m.symmetry, m.elements, m.nodes, m.dofs, m.contact_nodes
    );
    let _ = writeln!(s, "effects   {}", m.effects.join(", "));
    if let Some(h) = &m.half_space {
        let _ = writeln!(
            s,
            "half-space relative stiffness gamma {:.4} (eq. 36, a = {}), rigid-plate settlement W_r {:.6e} ({}; rigid punch of this mesh {:.6e})",
            h.gamma,
            h.half_side,
            h.rigid_settlement,
            if h.rigid_settlement_definition == "eq37" { "eq. 37" } else { "rigid punch of the rectangle" },
            h.rigid_punch_settlement
        );
    }
    match v.formulation {
        Some(f) => {
            let _ = writeln!(
                s,
                "solve     formulation {f}, {} on an LCP of order {}, {} pivots",
                v.lcp, v.lcp_order, v.pivots
            );
        }
        None => {
            let _ = writeln!(s, "solve     no LCP needed (linear solve)");
        }
    }
    let c = &v.certificate;
    if m.contact == "bilateral" {
        // no sign condition to certify: the reactions' sign is on the `reaction` line
        let _ = writeln!(
            s,
            "certified constraint residual {:.2e} (bilateral: no sign condition), equilibrium residual {:.2e}",
            c.complementarity, c.equilibrium
        );
    } else {
        let _ = writeln!(
            s,
            "certified complementarity {:.2e}, min reaction {:.2e}, min gap {:.2e}, equilibrium residual {:.2e}",
            c.complementarity, c.min_z, c.min_w, c.equilibrium
        );
    }
    for w in &v.warnings {
        let _ = writeln!(s, "warning   {w}");
    }
    let t = &v.seconds;
    let _ = writeln!(
        s,
        "time      assemble {:.3} s, factorize {:.3} s, condense {:.3} s, LCP {:.3} s, polish {:.3} s, \
         certificate {:.3} s, post {:.3} s, total {:.3} s",
        t.assemble, t.factorize, t.condense, t.lcp, t.polish, t.certificate, t.post, t.total
    );
    if let Some(a) = &v.active_set {
        let _ = writeln!(
            s,
            "active    set {}: {} iteration(s) ({} Murty), infeasible nodes {:?}",
            a.status, a.iterations, a.murty_steps, a.infeasible
        );
    }
    if let Some(mb) = v.peak_memory_mb {
        let est = v.memory_estimate_mb.map_or(String::new(), |e| format!(" (estimated {e:.0} MiB)"));
        let _ = writeln!(s, "memory    peak resident {mb:.0} MiB{est}");
    }
    let u = &r.summary;
    let _ = writeln!(s, "deflection max {:.6e}, min {:.6e}", u.max_deflection, u.min_deflection);
    let _ = writeln!(
        s,
        "reaction  max {:.6e}, min {:.6e}; total {:.6e} of load {:.6e}",
        u.max_reaction, u.min_reaction, u.total_reaction, u.total_load
    );
    let _ = writeln!(
        s,
        "contact   area {:.6e} ({:.1} % of the plate), {} boundary curve(s)",
        u.contact_area,
        100.0 * u.contact_fraction,
        u.contact_boundary.len()
    );
    if m.contact == "bilateral" && m.contact_nodes > 0 {
        let _ = writeln!(
            s,
            "tension   area {:.6e} ({:.1} % of the plate) where the bilateral foundation pulls the plate (min reaction {:.6e})",
            u.tension_area,
            100.0 * u.tension_fraction,
            u.min_reaction
        );
    }
    for (name, p) in &r.probes {
        let _ = writeln!(
            s,
            "probe {name} ({}, {}): w {:.6e}, reaction {:.6e}, gap {:.6e}, {}, mx {:.6e}, my {:.6e}, mxy {:.6e}",
            p.x,
            p.y,
            p.w,
            p.reaction,
            p.gap,
            if p.in_contact { "in contact" } else { "lifted off" },
            p.mx,
            p.my,
            p.mxy
        );
    }
    s
}
