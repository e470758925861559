//! Memory guard: a scene is sized before anything large is allocated, and refused with the
//! estimate when it would exceed the budget — never attempted until the machine runs out.
//!
//! Estimates (bytes, 8 per `f64`):
//! * assembly: the triplets of $K$ ($n_e\, n_{de}^2$ entries of 24 bytes) and of $A$ and $T$;
//!   for an elastic half-space $T$ is dense: the $n_c \times n_c$ matrix (8 bytes per entry)
//!   plus its triplets (24) and compressed copy (16);
//! * sparse factorization: a band estimate of the fill, $n \cdot b$ with $b$ the DOFs of
//!   $2\min(n_x, n_y)$ node rows (an upper bound for the fill-reducing orderings faer uses on
//!   structured 2-D meshes), times 2 for LU; a dense $T$ adds its dense block to the LU
//!   factors ($2 n_c^2$ entries);
//! * LCP: the dense $M$ ($n^2$), the solver's working matrix ($n^2$) and its equilibrated copy
//!   ($n^2$), plus the dense right-hand-side blocks of the condensation.
//!
//! The budget is half of the machine's physical memory (`/proc/meminfo`, else 8 GiB), or the
//! value of the environment variable `TENSIONLESS_MEMORY_MB`, or `--memory-mb` on the command line.

use crate::model::Model;
use crate::Error;

/// Bytes the engine may use.
pub fn default_budget() -> u64 {
    if let Some(mb) = std::env::var("TENSIONLESS_MEMORY_MB").ok().and_then(|v| v.trim().parse::<f64>().ok()) {
        if mb > 0.0 {
            return (mb * 1024.0 * 1024.0) as u64;
        }
    }
    let total = std::fs::read_to_string("/proc/meminfo").ok().and_then(|s| {
        s.lines()
            .find(|l| l.starts_with("MemTotal:"))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|kb| kb.parse::<u64>().ok())
            .map(|kb| kb * 1024)
    });
    total.map_or(8 << 30, |t| t / 2)
}

/// Estimated memory of the stages of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// bytes of the assembly (triplets, dense half-space T)
    pub assembly: u64,
    /// bytes of the sparse factorization
    pub factorization: u64,
    /// dense LCP of the chosen formulation (0 when no LCP is needed)
    pub lcp: u64,
}

impl Estimate {
    /// Sum of the three stages.
    pub fn total(&self) -> u64 {
        self.assembly + self.factorization + self.lcp
    }
}

fn gb(b: u64) -> f64 {
    b as f64 / (1u64 << 30) as f64
}

/// Estimate the assembly and factorization of a model; `dense_t` when the foundation's
/// flexibility matrix is dense (elastic half-space).
pub fn estimate_model(model: &Model, dense_t: bool) -> Estimate {
    let nde = (model.element.node_ref_coords().len() * model.dofs_per_node) as u64;
    let ne = model.elements.len() as u64;
    let nc = model.contact_nodes.len() as u64;
    let n = (model.n_free as u64) + nc;
    let assembly = ne * nde * nde * 24 * 2 + ne * 4 * nde * 24 + ne * 16 * 24;
    let nodes_per_row = (model.nodes.len() as u64) / (model.ny.min(model.nx) as u64 + 1).max(1);
    let band = 2 * nodes_per_row.max(1) * model.dofs_per_node as u64;
    let band = band.min(n);
    let mut factorization = n * band * 8 * 2;
    let mut assembly = assembly;
    if dense_t {
        assembly += nc * nc * (8 + 24 + 16);
        factorization += 2 * nc * nc * 8;
    }
    Estimate { assembly, factorization, lcp: 0 }
}

/// Dense LCP of order `n` with `extra` further dense entries (condensation blocks).
pub fn lcp_bytes(n: usize, extra: usize) -> u64 {
    let n = n as u64;
    3 * n * n * 8 + extra as u64 * 8
}

/// Refuse when an estimate exceeds the budget.
pub fn check(what: &str, bytes: u64, budget: u64) -> Result<(), Error> {
    if bytes > budget {
        return Err(Error::Resource(format!(
            "{what} would need about {:.2} GiB, more than the memory budget of {:.2} GiB \
             (set TENSIONLESS_MEMORY_MB or --memory-mb to change it; a coarser mesh or a symmetric \
             scene needs less)",
            gb(bytes),
            gb(budget)
        )));
    }
    Ok(())
}

/// Peak resident memory of this process so far (`VmHWM` of /proc/self/status), bytes; None where
/// the OS does not report it.
pub fn peak_resident_bytes() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let kb = s.lines().find(|l| l.starts_with("VmHWM:"))?.split_whitespace().nth(1)?.parse::<u64>().ok()?;
    Some(kb * 1024)
}
