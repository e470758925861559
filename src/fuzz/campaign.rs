//! A fuzz campaign: many seeds, in parallel, with its summary ([`campaign`], [`Summary`]).

use super::*;

/// Options of a campaign.
#[derive(Debug, Clone)]
pub struct FuzzOptions {
    /// number of scenes
    pub scenes: usize,
    /// campaign seed
    pub seed: u64,
    /// generator options
    pub gen: GenOptions,
    /// worker threads
    pub threads: usize,
    /// shrink budget per finding (evaluations; 0: no shrinking)
    pub shrink: usize,
    /// where finding scenes are written (None: not written)
    pub out: Option<PathBuf>,
    /// print one line per scene on stderr
    pub progress: bool,
}

impl Default for FuzzOptions {
    fn default() -> Self {
        FuzzOptions {
            scenes: 200,
            seed: 1,
            gen: GenOptions::default(),
            threads: 2,
            shrink: 8,
            out: None,
            progress: false,
        }
    }
}

/// The outcome of a campaign.
#[derive(Debug, Clone, Default)]
pub struct Summary {
    /// scenes run
    pub scenes: usize,
    /// runs (scene × configuration)
    pub runs: usize,
    /// certified runs
    pub certified: usize,
    /// certified runs off balance
    pub off_balance_runs: usize,
    /// certified runs off balance by more than 1e-4
    pub off_balance_gross: usize,
    /// scenes per consistency class
    pub agree: usize,
    /// see [`Class::SameError`]
    pub same_error: usize,
    /// see [`Class::Disagree`]
    pub disagree: usize,
    /// see [`Class::Panic`]
    pub panic: usize,
    /// scenes with an off-balance certified answer
    pub off_balance: usize,
    /// scenes with a slow run
    pub slow: usize,
    /// largest balance residual of a certified run
    pub worst_balance: f64,
    /// the slowest run, s, and its label
    pub slowest: (f64, String),
    /// total run time (sum over runs), s
    pub run_seconds: f64,
    /// wall time of the campaign, s
    pub wall_seconds: f64,
    /// finding files written
    pub files: Vec<PathBuf>,
    /// (seed, finding, detail) of every finding
    pub findings: Vec<(u64, &'static str, String)>,
    /// scenes per finding label (`disagree-fields`, `off-balance`, ...)
    pub finding_counts: std::collections::BTreeMap<&'static str, usize>,
}

impl Summary {
    pub(super) fn add(&mut self, r: &SceneReport) {
        self.scenes += 1;
        self.runs += r.runs.len();
        match r.class {
            Class::Agree => self.agree += 1,
            Class::SameError => self.same_error += 1,
            Class::Disagree => self.disagree += 1,
            Class::Panic => self.panic += 1,
        }
        self.off_balance += r.off_balance as usize;
        for f in r.findings() {
            *self.finding_counts.entry(f).or_default() += 1;
        }
        self.slow += r.slow as usize;
        for run in &r.runs {
            self.run_seconds += run.seconds;
            if run.seconds > self.slowest.0 {
                self.slowest = (run.seconds, format!("{:#018x} {}", r.seed, run.config.label()));
            }
            if let Outcome::Certified(c) = &run.outcome {
                self.certified += 1;
                if exceeds(c.balance.worst(), 1e-4) {
                    self.off_balance_gross += 1;
                }
                let w = c.balance.worst();
                if exceeds(w, BALANCE_TOL) {
                    self.off_balance_runs += 1;
                }
                if w.is_nan() {
                    self.worst_balance = f64::NAN;
                } else if w > self.worst_balance {
                    self.worst_balance = w;
                }
            }
        }
    }

    /// The summary as text.
    pub fn text(&self) -> String {
        let mut o = String::new();
        let _ = writeln!(
            o,
            "{} scenes, {} runs ({} certified) in {:.1} s wall, {:.1} s of runs; slowest run {:.2} s ({})",
            self.scenes,
            self.runs,
            self.certified,
            self.wall_seconds,
            self.run_seconds,
            self.slowest.0,
            self.slowest.1
        );
        let _ = writeln!(o, "class        scenes");
        for (name, n) in [
            ("agree", self.agree),
            ("same-error", self.same_error),
            ("disagree", self.disagree),
            ("panic", self.panic),
            ("off-balance", self.off_balance),
            ("slow", self.slow),
        ] {
            let _ = writeln!(o, "{name:<12} {n:>6}");
        }
        let _ = writeln!(o, "findings by label:");
        for (f, n) in &self.finding_counts {
            let _ = writeln!(o, "  {f:<22} {n:>6}");
        }
        let _ = writeln!(
            o,
            "certified runs off balance (> {BALANCE_TOL:.0e}): {} of {} ({} by more than 1e-4); worst balance residual {:.2e}",
            self.off_balance_runs, self.certified, self.off_balance_gross, self.worst_balance
        );
        for (seed, f, d) in &self.findings {
            let _ = writeln!(o, "{f:<12} {seed:#018x}  {d}");
        }
        for f in &self.files {
            let _ = writeln!(o, "wrote {}", f.display());
        }
        o
    }
}

pub(super) fn write_finding(dir: &Path, report: &SceneReport, finding: &str) -> std::io::Result<PathBuf> {
    std::fs::create_dir_all(dir)?;
    let path = dir.join(format!("{finding}-{:016x}.toml", report.seed));
    std::fs::write(&path, finding_toml(report, finding))?;
    Ok(path)
}

/// Run a campaign: scenes `0..scenes` of seed `seed`, on `threads` threads (each scene's 12 runs
/// on one thread), shrinking and writing the findings.
pub fn campaign(opts: &FuzzOptions) -> std::io::Result<Summary> {
    let t0 = Instant::now();
    let next = AtomicUsize::new(0);
    type Done = (SceneReport, Vec<PathBuf>);
    let reports: Mutex<Vec<Option<Done>>> = Mutex::new(vec![None; opts.scenes]);
    let configs = Config::all();
    std::thread::scope(|scope| {
        for _ in 0..opts.threads.max(1) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= opts.scenes {
                    break;
                }
                let seed = gen::scene_seed(opts.seed, i as u64);
                let scene = generate(seed, &opts.gen);
                let mut rep = evaluate(seed, &scene, Units::random(seed), &configs);
                let findings = rep.findings();
                if let Some(&first) = findings.first() {
                    if opts.shrink > 0 && !rep.slow {
                        rep = shrink(&rep, first, opts.shrink);
                    }
                }
                if opts.progress {
                    let secs: f64 = rep.runs.iter().map(|r| r.seconds).sum();
                    eprintln!(
                        "scene {i:>5} {seed:#018x} {:<10} {:>7.2} s {}{}",
                        rep.class.name(),
                        secs,
                        rep.findings().join(","),
                        if rep.findings().is_empty() { String::new() } else { format!(": {}", rep.detail) }
                    );
                }
                // findings are written as they are found, so an interrupted campaign keeps them
                let mut files = Vec::new();
                if let Some(dir) = &opts.out {
                    for f in rep.findings() {
                        match write_finding(dir, &rep, f) {
                            Ok(p) => files.push(p),
                            Err(e) => eprintln!("error: writing a finding into {}: {e}", dir.display()),
                        }
                    }
                }
                reports.lock().expect("no panic holds the lock")[i] = Some((rep, files));
            });
        }
    });
    let mut summary = Summary::default();
    for (rep, files) in reports.into_inner().expect("no panic holds the lock").into_iter().flatten() {
        summary.add(&rep);
        summary.files.extend(files);
        for f in rep.findings() {
            let detail = if f == "off-balance" {
                let worst = rep
                    .runs
                    .iter()
                    .filter_map(|r| match &r.outcome {
                        Outcome::Certified(c) if exceeds(c.balance.worst(), BALANCE_TOL) => {
                            Some((c.balance.worst(), r.config.label()))
                        }
                        _ => None,
                    })
                    .fold((0.0f64, String::new()), |a, b| if b.0 > a.0 || b.0.is_nan() { b } else { a });
                format!("balance residual {:.2e} ({})", worst.0, worst.1)
            } else if f == "slow" {
                let s = rep.runs.iter().fold((0.0f64, String::new()), |a, r| {
                    if r.seconds > a.0 {
                        (r.seconds, r.config.label())
                    } else {
                        a
                    }
                });
                format!("{:.1} s ({})", s.0, s.1)
            } else {
                rep.detail.clone()
            };
            summary.findings.push((rep.seed, f, detail));
        }
    }
    summary.wall_seconds = t0.elapsed().as_secs_f64();
    Ok(summary)
}

/// Silence the default panic message (the fuzzer reports panics itself) for the duration of `f`.
pub fn with_quiet_panics<T>(f: impl FnOnce() -> T) -> T {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let out = f();
    std::panic::set_hook(previous);
    out
}
