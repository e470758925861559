//! Shrinking a finding (loads, supports and elements removed while it persists) and writing
//! it as a scene file ([`finding_toml`]).

use super::*;

/// The smaller scenes a shrink step tries: one load fewer, one support fewer, one or two
/// elements fewer along an axis, full model instead of auto symmetry.
pub(super) fn shrink_candidates(s: &Scene) -> Vec<Scene> {
    let mut out = Vec::new();
    if s.loads.len() > 1 {
        for i in 0..s.loads.len() {
            let mut t = s.clone();
            t.loads.remove(i);
            out.push(t);
        }
    }
    for i in 0..s.supports.len() {
        let mut t = s.clone();
        t.supports.remove(i);
        out.push(t);
    }
    for d in [2, 1] {
        if s.mesh.nx >= 2 + d {
            let mut t = s.clone();
            t.mesh.nx -= d;
            out.push(t);
        }
        if s.mesh.ny >= 2 + d {
            let mut t = s.clone();
            t.mesh.ny -= d;
            out.push(t);
        }
    }
    out.retain(|t| t.validate().is_ok());
    out
}

pub(super) fn has_finding(r: &SceneReport, finding: &str) -> bool {
    r.findings().contains(&finding)
}

/// Greedy shrink: accept the first smaller scene that still shows `finding`, until none does or
/// `budget` evaluations are spent. Returns the smallest report found.
pub fn shrink(report: &SceneReport, finding: &str, budget: usize) -> SceneReport {
    let mut best = report.clone();
    let mut spent = 0;
    let configs: Vec<Config> = report.runs.iter().map(|r| r.config).collect();
    'outer: loop {
        for cand in shrink_candidates(&best.scene) {
            if spent >= budget {
                break 'outer;
            }
            spent += 1;
            let r = evaluate(best.seed, &cand, best.units, &configs);
            if has_finding(&r, finding) {
                best = r;
                continue 'outer;
            }
        }
        break;
    }
    best
}

/// A finding as a scene file: a comment header (class, seed, the runs) and the scene, with the
/// `[solver]` of the first offending run (in that run's units).
pub fn finding_toml(report: &SceneReport, finding: &str) -> String {
    let offending = report.runs.iter().find(|r| match (&r.outcome, finding) {
        (Outcome::Panic(_), "panic") => true,
        (Outcome::Certified(c), "off-balance") => exceeds(c.balance.worst(), BALANCE_TOL),
        (_, "slow") => r.seconds > SLOW_SECONDS,
        (Outcome::Failed { .. }, f) if f.starts_with("disagree") => true,
        _ => false,
    });
    // (a disagreement between certified runs has no offending run: the scene is written in its
    // first units with the solver choices left to the engine; the header lists every run)
    let config = offending.map(|r| r.config);
    let mut o = String::new();
    let _ = writeln!(o, "# fuzz finding: {finding} (scene seed {:#018x})", report.seed);
    let _ = writeln!(o, "# {}", report.detail.replace('\n', " "));
    let _ = writeln!(
        o,
        "# relative stiffness {:.3e}; second unit system λ_L = {:.6e}, λ_F = {:.6e}",
        gen::relative_stiffness(&report.scene),
        report.units.length,
        report.units.force
    );
    let scene = match config {
        Some(c) if c.scaled => {
            let _ =
                writeln!(o, "# written in the second unit system ({}); [solver] = {}", c.label(), c.label());
            c.apply(&rescale(&report.scene, report.units))
        }
        Some(c) => {
            let _ = writeln!(o, "# [solver] = {}", c.label());
            c.apply(&report.scene)
        }
        None => report.scene.clone(),
    };
    let _ = writeln!(o, "# runs:");
    for r in &report.runs {
        let what = match &r.outcome {
            Outcome::Certified(c) => format!(
                "certified (F{} {}), balance force {:.2e}, moments {} / {}, reaction {:.6e} + support {:.6e} of load {:.6e}{}",
                c.formulation.map_or("-".to_string(), |f| f.to_string()),
                c.lcp,
                c.balance.force,
                c.balance.moment_x.map_or("-".into(), |m| format!("{m:.2e}")),
                c.balance.moment_y.map_or("-".into(), |m| format!("{m:.2e}")),
                c.balance.reaction,
                c.balance.support,
                c.balance.load,
                if c.nonunique { ", non-unique displacements" } else { "" }
            ),
            Outcome::Failed { kind, message, .. } => {
                let mut m = message.replace('\n', " ");
                if m.len() > 200 {
                    let cut = (0..=200).rev().find(|&i| m.is_char_boundary(i)).unwrap_or(0);
                    m.truncate(cut);
                    m.push('…');
                }
                format!("{kind}: {m}")
            }
            Outcome::Panic(m) => format!("PANIC: {}", m.replace('\n', " ")),
            Outcome::Skipped => "not run (its first-units twin was slow)".into(),
        };
        let _ = writeln!(o, "#   {:<16} {:>8.3} s  {what}", r.config.label(), r.seconds);
    }
    o.push('\n');
    o.push_str(&scene.to_toml_string());
    o
}
