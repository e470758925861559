//! A study report rendered: Markdown, CSV, the accuracy–cost and convergence SVG figures, and
//! the files of `tensionless study` ([`write_files`]).

use super::*;

/// A number with 3 significant digits, in plain or scientific notation.
pub(super) fn sig(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if (1e-3..1e5).contains(&a) {
        let d = (2 - a.log10().floor() as i32).max(0) as usize;
        format!("{v:.d$}")
    } else {
        format!("{v:.2e}")
    }
}

pub(super) fn opt_sig(v: Option<f64>) -> String {
    v.map_or("–".into(), sig)
}

pub(super) fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

impl StudyReport {
    /// The scene title cut to fit a figure's subtitle.
    pub(super) fn short_title(&self) -> String {
        let t = if self.title.is_empty() { "scene" } else { self.title.as_str() };
        crate::truncate::fit(t, 52)
    }

    /// The mesh parameters of the study, e.g. "4, 8, 16".
    pub(super) fn mesh_list(&self) -> String {
        let mut ns: Vec<usize> = self.rows.iter().map(|r| r.n).collect();
        ns.dedup();
        ns.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(", ")
    }

    /// The solved rows grouped by (formulation asked, solver asked), in first-seen order.
    pub(super) fn series(&self) -> Vec<(String, Vec<&StudyRow>)> {
        let mut out: Vec<(String, Vec<&StudyRow>)> = Vec::new();
        for r in &self.rows {
            let Some(s) = &r.solved else { continue };
            let label = match s.formulation {
                None => "no LCP".to_string(),
                Some(_) => format!("{} / {}", formulation_label(r.formulation), r.solver),
            };
            match out.iter_mut().find(|(l, _)| *l == label) {
                Some((_, v)) => v.push(r),
                None => out.push((label, vec![r])),
            }
        }
        out
    }

    /// Header and rule of a per-quantity table: n, F, solver, one `first` column, then one
    /// column per quantity of interest.
    pub(super) fn quantity_table_head(&self, first: &str) -> String {
        let mut head = format!("| n | F | solver | {first} |");
        let mut rule = String::from("|---|---|---|---|");
        for q in &self.quantities {
            let _ = write!(head, " {} |", q.name);
            rule.push_str("---|");
        }
        format!("{head}\n{rule}")
    }

    /// The Markdown report: scene, references, a cost table and an error table, notes.
    pub fn markdown(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "# Accuracy–cost study: {}\n",
            if self.title.is_empty() { "scene" } else { &self.title }
        );
        let _ = writeln!(s, "* scene: {}", self.scene);
        let _ = writeln!(s, "* meshes: {}", self.mesh_rule);
        let _ = writeln!(
            s,
            "* times: wall clock, median of {} run(s) per row (slow runs timed once: see the `runs` column)\n",
            self.repeats
        );
        let _ = writeln!(s, "## Quantities of interest\n");
        let _ = writeln!(s, "| quantity | reference value | source | error floor | order from errors |");
        let _ = writeln!(s, "|---|---|---|---|---|");
        for q in &self.quantities {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} |",
                q.name,
                q.reference.map_or("–".into(), |v| format!("{v:.6e}")),
                q.source.describe(),
                sig(q.scale),
                opt_sig(q.observed_order)
            );
        }
        let _ = writeln!(s, "\n## Cost\n");
        let _ = writeln!(
            s,
            "| n | mesh | F | solver | part | DOFs | contact nodes | LCP order | pivots | assemble s | build s | LCP s | other s | post s | total s | runs | note |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
        for r in &self.rows {
            let head = format!(
                "| {} | {}×{} | {} | {} |",
                r.n,
                r.nx,
                r.ny,
                formulation_label(r.formulation),
                r.solver
            );
            match &r.solved {
                Some(v) => {
                    let t = &v.times;
                    let _ = write!(
                        s,
                        "{head} {} | {} | {} | {} | {} |",
                        v.symmetry, v.dofs, v.contact_nodes, v.lcp_order, v.pivots
                    );
                    for x in t.columns() {
                        let _ = write!(s, " {} |", sig(x));
                    }
                    let _ = writeln!(
                        s,
                        " {} | {} |",
                        v.repeats,
                        if v.solver != "none" && v.solver != r.solver.as_str() {
                            format!("solved by {}; {}", v.solver, r.note)
                        } else {
                            r.note.clone()
                        }
                    );
                }
                None => {
                    let _ = writeln!(s, "{head} | | | | | | | | | | | | {} |", r.note.replace('|', "/"));
                }
            }
        }
        let _ = writeln!(s, "\n## Relative errors\n");
        let _ = writeln!(s, "{}", self.quantity_table_head("max error"));
        for r in &self.rows {
            let Some(v) = &r.solved else { continue };
            let _ = write!(
                s,
                "| {} | {} | {} | {} |",
                r.n,
                formulation_label(r.formulation),
                r.solver,
                opt_sig(v.max_error())
            );
            for e in &v.errors {
                let _ = write!(s, " {} |", opt_sig(*e));
            }
            s.push('\n');
        }
        let _ = writeln!(s, "\n## Values\n");
        let _ =
            writeln!(s, "{}", self.quantity_table_head("rel. certificate (compl., min r, min gap, equil.)"));
        for r in &self.rows {
            let Some(v) = &r.solved else { continue };
            let c = &v.certificate;
            let _ = write!(
                s,
                "| {} | {} | {} | {:.1e}, {:.1e}, {:.1e}, {:.1e} |",
                r.n,
                formulation_label(r.formulation),
                r.solver,
                c.complementarity,
                c.min_z,
                c.min_w,
                c.equilibrium
            );
            for x in &v.values {
                let _ = write!(s, " {x:.6e} |");
            }
            s.push('\n');
        }
        if !self.notes.is_empty() {
            let _ = writeln!(s, "\n## Notes\n");
            for n in &self.notes {
                let _ = writeln!(s, "* {n}");
            }
        }
        s
    }

    /// One CSV line per row (header first): mesh, formulation, solver, sizes, times, then the
    /// value and error of every quantity, the relative certificate and the note.
    pub fn csv(&self) -> String {
        let mut s = String::from(
            "n,nx,ny,formulation,solver,solved,part,dofs,contact_nodes,formulation_used,solver_used,lcp_order,pivots,\
             assemble_s,build_s,lcp_s,other_s,post_s,total_s,runs,max_error",
        );
        for q in &self.quantities {
            let _ = write!(s, ",{0},{0}_error", csv_field(&q.name));
        }
        s.push_str(",cert_complementarity,cert_min_r,cert_min_gap,cert_equilibrium,note\n");
        for r in &self.rows {
            let _ = write!(s, "{},{},{},{},{}", r.n, r.nx, r.ny, formulation_label(r.formulation), r.solver);
            match &r.solved {
                Some(v) => {
                    let t = &v.times;
                    let _ = write!(
                        s,
                        ",true,{},{},{},{},{},{},{}",
                        v.symmetry,
                        v.dofs,
                        v.contact_nodes,
                        v.formulation.map_or("none".into(), |f| f.to_string()),
                        v.solver,
                        v.lcp_order,
                        v.pivots
                    );
                    for x in t.columns() {
                        let _ = write!(s, ",{x:e}");
                    }
                    let _ = write!(
                        s,
                        ",{},{}",
                        v.repeats,
                        v.max_error().map_or(String::new(), |e| format!("{e:e}"))
                    );
                    for (x, e) in v.values.iter().zip(&v.errors) {
                        let _ = write!(s, ",{x:e},{}", e.map_or(String::new(), |e| format!("{e:e}")));
                    }
                    let c = &v.certificate;
                    let _ =
                        write!(s, ",{:e},{:e},{:e},{:e}", c.complementarity, c.min_z, c.min_w, c.equilibrium);
                }
                None => {
                    s.push_str(",false");
                    s.push_str(&",".repeat(15));
                    s.push_str(&",".repeat(2 * self.quantities.len() + 4));
                }
            }
            let _ = writeln!(s, ",{}", csv_field(&r.note));
        }
        s
    }

    /// The accuracy–cost frontier: max relative error against total time per run, log–log,
    /// one line per formulation / solver through its meshes.
    pub fn frontier_svg(&self) -> String {
        let marks = [Mark::Circle, Mark::Square, Mark::Triangle, Mark::Diamond, Mark::Ring];
        let mut panel = Panel::new(
            Axis::log("total time per run (s)"),
            Axis::log("max relative error over the quantities of interest"),
        );
        panel.legend = LegendPos::Auto;
        for (i, (label, rows)) in self.series().into_iter().enumerate() {
            let pts: Vec<(f64, f64)> = rows
                .iter()
                .filter_map(|r| {
                    let v = r.solved.as_ref()?;
                    Some((v.times.total, v.max_error()?))
                })
                .filter(|(t, e)| *t > 0.0 && *e > 0.0)
                .collect();
            if pts.is_empty() {
                continue;
            }
            let x: Vec<f64> = pts.iter().map(|p| p.0).collect();
            let y: Vec<f64> = pts.iter().map(|p| p.1).collect();
            panel.series.push(Series::new(&label, &x, &y).marker(marks[i % marks.len()]));
        }
        Figure {
            title: "Accuracy–cost frontier".into(),
            subtitle: format!("{} · one point per mesh, n = {}", self.short_title(), self.mesh_list()),
            panels: vec![panel],
            ..Figure::default()
        }
        .to_svg()
    }

    /// Error of each quantity of interest against the mesh parameter n, log–log, from the first
    /// solved run at each mesh.
    pub fn convergence_svg(&self) -> String {
        let marks = [Mark::Circle, Mark::Square, Mark::Triangle, Mark::Diamond, Mark::Ring];
        let mut panel = Panel::new(Axis::log("elements along x, n"), Axis::log("relative error"));
        let mut seen: Vec<usize> = Vec::new();
        let mut firsts: Vec<&SolvedRun> = Vec::new();
        for r in &self.rows {
            if let Some(v) = &r.solved {
                if !seen.contains(&r.n) {
                    seen.push(r.n);
                    firsts.push(v);
                }
            }
        }
        for (qi, q) in self.quantities.iter().enumerate() {
            if q.reference.is_none() {
                continue;
            }
            let pts: Vec<(f64, f64)> = seen
                .iter()
                .zip(&firsts)
                .filter_map(|(n, v)| v.errors[qi].map(|e| (*n as f64, e)))
                .filter(|(_, e)| *e > 0.0)
                .collect();
            if pts.is_empty() {
                continue;
            }
            let x: Vec<f64> = pts.iter().map(|p| p.0).collect();
            let y: Vec<f64> = pts.iter().map(|p| p.1).collect();
            panel.series.push(Series::new(&q.name, &x, &y).marker(marks[qi % marks.len()]));
        }
        Figure {
            title: "Convergence of the quantities of interest".into(),
            subtitle: format!("{} · first solved run per mesh", self.short_title()),
            panels: vec![panel],
            ..Figure::default()
        }
        .to_svg()
    }

    /// Every output file as (name, content): `study.md`, `study.csv`, `study_frontier.svg`,
    /// `study_convergence.svg`.
    pub fn files(&self) -> Vec<(String, String)> {
        vec![
            ("study.md".into(), self.markdown()),
            ("study.csv".into(), self.csv()),
            ("study_frontier.svg".into(), self.frontier_svg()),
            ("study_convergence.svg".into(), self.convergence_svg()),
        ]
    }
}

/// Write [`StudyReport::files`] into `dir`: rendered in memory, written into a fresh temporary
/// directory beside (or inside) `dir`, then moved into place by `rename`, so a failure leaves
/// no half-written file behind. Returns the final paths.
pub fn write_files(report: &StudyReport, dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    use std::io::Write;
    let files = report.files();
    let exists = dir.is_dir();
    if dir.exists() && !exists {
        return Err(std::io::Error::new(
            std::io::ErrorKind::AlreadyExists,
            format!("{} exists and is not a directory", dir.display()),
        ));
    }
    let parent = if exists {
        dir.to_path_buf()
    } else {
        match dir.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        }
    };
    std::fs::create_dir_all(&parent)?;
    let stamp =
        std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos());
    let tmp = parent.join(format!(".study-tmp-{}-{stamp}", std::process::id()));
    std::fs::create_dir(&tmp)?;
    let staged = (|| -> std::io::Result<()> {
        for (name, text) in &files {
            let mut f = std::fs::File::create(tmp.join(name))?;
            f.write_all(text.as_bytes())?;
            f.sync_all()?;
        }
        Ok(())
    })();
    if let Err(e) = staged {
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(e);
    }
    let finals: Vec<PathBuf> = files.iter().map(|(n, _)| dir.join(n)).collect();
    let moved = if exists {
        files.iter().try_for_each(|(n, _)| std::fs::rename(tmp.join(n), dir.join(n)))
    } else {
        std::fs::rename(&tmp, dir)
    };
    let _ = std::fs::remove_dir_all(&tmp);
    moved.map(|_| finals)
}
