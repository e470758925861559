//! The bilateral problem: the same discretization with the foundation reacting in tension too,
//! $\mathbf g = T\mathbf r - A\mathbf u = 0$, solved as one sparse saddle-point system
//!
//! $$ S \begin{bmatrix}\mathbf u\\ \mathbf r\end{bmatrix}
//!  = \begin{bmatrix}K & A^\top\\ A & -T\end{bmatrix}
//!    \begin{bmatrix}\mathbf u\\ \mathbf r\end{bmatrix}
//!  = \begin{bmatrix}R\\ 0\end{bmatrix}. $$
//!
//! $S$ is symmetric quasi-definite when $K$ is positive definite; for a free plate $K$ is only
//! semi-definite but $S$ stays nonsingular as long as the foundation restrains the rigid modes
//! ($A\Phi$ of full column rank) — and then it is ill-conditioned in the rigid directions
//! when the plate is stiff or the foundation soft, so it is solved with the rigid modes split
//! off exactly ([`super::rigid_split`]). Without a foundation this is $K\mathbf u = R$, by
//! sparse Cholesky.

use super::rigid_split::SplitFactor;
use super::Fields;
use crate::assembly::System;
use crate::model::Model;
use crate::Error;

/// Factorize S (or K without foundation) with the rigid modes split off
/// ([`super::rigid_split`]).
pub fn factorize(model: &Model, sys: &System) -> Result<SplitFactor, Error> {
    if sys.T.nrows == 0 && !model.rigid_modes.is_empty() {
        return Err(Error::IllPosed(format!(
            "the plate has no foundation and its supports leave {} rigid-body motion(s) free \
             (translation/rotation): it has no equilibrium; add supports or a foundation",
            model.rigid_modes.len()
        )));
    }
    SplitFactor::new(model, sys, &vec![true; sys.T.nrows])
}

/// Solve the bilateral problem.
pub fn solve(model: &Model, sys: &System) -> Result<(Fields, SplitFactor), Error> {
    let f = factorize(model, sys)?;
    Ok((f.fields(sys), f))
}
