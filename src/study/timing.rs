//! The timing of one study run: the analysis and its post-processing, repeated
//! [`StudyOptions::repeats`] times (once when slower than
//! [`StudyOptions::repeat_limit_seconds`]), each stage's time the median over the repeats
//! (module docs of [`super`], "Costs").

use super::*;

/// One timed run: analysis and report.
pub(super) fn timed(scene: &Scene, options: &run::Options) -> Result<(Analysis, RunResult, f64), Error> {
    let a = run::analyse_with(scene, options)?;
    let t1 = Instant::now();
    let r = run::report(scene, &a);
    let post = t1.elapsed().as_secs_f64();
    Ok((a, r, post))
}

/// A solved run measured: the first repeat's analysis and report, the median stage times over
/// the repeats that solved, how many they were, and the error of a later repeat that failed.
pub(super) struct Measured {
    pub(super) analysis: Analysis,
    pub(super) result: RunResult,
    pub(super) times: StageTimes,
    pub(super) repeats: usize,
    pub(super) later_error: Option<Error>,
}

/// Runs `scene` up to `repeats` times (stopping after a run slower than `repeat_limit`
/// seconds); an error ends the measurement, and is the result when the first repeat fails.
pub(super) fn measure(
    scene: &Scene,
    options: &run::Options,
    repeats: usize,
    repeat_limit: f64,
) -> Result<Measured, Error> {
    let mut times: Vec<StageTimes> = Vec::new();
    let mut first = None;
    let mut later_error = None;
    for _ in 0..repeats.max(1) {
        let (a, r, post) = match timed(scene, options) {
            Ok(run) => run,
            Err(e) if first.is_none() => return Err(e),
            Err(e) => {
                later_error = Some(e);
                break;
            }
        };
        let out = a.outcome.as_ref();
        let build = out.map_or(0.0, |o| o.build_seconds);
        // (no Outcome: a sparse path, whose LCP time is its iterations and its coarse levels)
        let lcp = out.map_or(a.seconds.lcp + a.seconds.warm_start, |o| o.lcp_seconds);
        let t = StageTimes {
            assemble: a.seconds.assemble,
            build,
            lcp,
            other: (a.seconds.total - a.seconds.assemble - build - lcp).max(0.0),
            post,
            total: a.seconds.total + post,
        };
        times.push(t);
        if first.is_none() {
            first = Some((a, r));
        }
        if t.total > repeat_limit {
            break;
        }
    }
    let (analysis, result) = first.expect("at least one repeat");
    let med = |g: fn(&StageTimes) -> f64| median(&mut times.iter().map(g).collect::<Vec<_>>());
    let t = StageTimes {
        assemble: med(|t| t.assemble),
        build: med(|t| t.build),
        lcp: med(|t| t.lcp),
        other: med(|t| t.other),
        post: med(|t| t.post),
        total: med(|t| t.total),
    };
    Ok(Measured { analysis, result, times: t, repeats: times.len(), later_error })
}

/// The median of `v` (0 for an empty slice); sorts `v`.
pub(super) fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    let n = v.len();
    if n == 0 {
        0.0
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}
