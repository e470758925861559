//! The LCP solvers alone (they know nothing about plates): the API contract, classic and Siconos
//! problems, file formats, random-LCP properties, scaling, regressions, and the ignored timing. One
//! binary (issue 13): every former `lcp_*` binary is a module here.
// (as each former lcp_* binary did at its root: it covers the shared lcp_support module)
#![allow(clippy::needless_range_loop)]

mod lcp_support;
#[path = "common/proptest_config.rs"]
mod proptest_config;

#[path = "lcp/api.rs"]
mod api;
#[path = "lcp/classic.rs"]
mod classic;
#[path = "lcp/io.rs"]
mod io;
#[path = "lcp/properties.rs"]
mod properties;
#[path = "lcp/regressions.rs"]
mod regressions;
#[path = "lcp/scaling.rs"]
mod scaling;
#[path = "lcp/siconos.rs"]
mod siconos;
#[path = "lcp/timing.rs"]
mod timing;
