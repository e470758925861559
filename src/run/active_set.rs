//! The active-set route's solve ([`crate::formulation::active_set`]) and the certificate that
//! accepts its answer; a run that does not reach a certified solution hands over to the
//! reference route with the solver's record.

use super::short;
use crate::assembly::System;
use crate::formulation::{self, Fields};
use crate::model::Model;
use crate::report::Seconds;
use crate::Error;
use std::time::Instant;

/// Run the active-set solver ([`formulation::active_set`]) and certify its answer; `None` (with
/// the solver's record saying why) when it did not reach a certified solution, for the hand-over
/// to the reference path.
#[allow(clippy::type_complexity)]
pub(super) fn try_active_set(
    model: &Model,
    system: &System,
    start: formulation::active_set::Start,
    seconds: &mut Seconds,
    progress: &crate::progress::Progress,
) -> Result<(Option<(Fields, usize, crate::certificate::Certified)>, formulation::active_set::Info), Error> {
    let settings = formulation::active_set::Settings::default();
    let (out, mut info) = formulation::active_set::solve(model, system, start, &settings, progress)?;
    seconds.lcp += info.factor_seconds + info.solve_seconds;
    let out = match out {
        Some(found) if info.status == formulation::active_set::Status::Solved => found,
        _ => return Ok((None, info)),
    };
    let tc = Instant::now();
    let certified = crate::certificate::certify(model, system, &out.0, true);
    seconds.certificate += tc.elapsed().as_secs_f64();
    match certified {
        Ok(c) => Ok((Some((out.0, out.1, c)), info)),
        Err(e) => {
            info.status = formulation::active_set::Status::NumericalError;
            info.diagnosis = format!("{}; its point was refused: {}", info.diagnosis, short(&e));
            Ok((None, info))
        }
    }
}
