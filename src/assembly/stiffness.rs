//! The plate stiffness $K = \sum_e L_e^\top K_e L_e$ over the free DOFs, assembled straight into
//! its lower triangle in compressed columns ([`SymLower`]).
//!
//! **Pattern.** Free DOFs are numbered node by node (`Model::free_index` is increasing in the
//! global DOF $g = n\,d_n + p$), so column $j = (b, q)$ of the lower triangle holds, in
//! ascending order, the free components $p \ge q$ of its own node $b$, then every free
//! component of each node $c > b$ that shares an element with $b$. With $N_b^>$ those nodes
//! (sorted) and $f(n)$ the free components of node $n$, the entry $(c, p)$ of column $(b, q)$
//! sits at
//!
//! $$ \text{col}_j + \begin{cases} \#\{p' \in f(b): q \le p' < p\} & c = b,\\
//!    \#\{p' \in f(b): p' \ge q\} + \sum_{c' \in N_b^>,\, c' < c} |f(c')|
//!    + \#\{p' \in f(c): p' < p\} & c > b, \end{cases} $$
//!
//! so an element finds each of its node pairs once (a binary search in $N_b^>$) and every
//! DOF pair by arithmetic. Element matrices are added in element order, each entry of each
//! element once: the sums are those of the triplet list $\{(L_e)_{ij}\}$ summed in order
//! (what the golden matrices document exports). An entry to which no element contributes a
//! nonzero (the element matrix has exact zeros: 32 of 576 for the Q8 element) is dropped, as
//! the triplet list dropped zeros, so the stored pattern is the triplets' exactly.

use crate::model::Model;
use crate::sparse::{SymLower, Triplets};
use nalgebra::DMatrix;

/// K (free × free, lower triangle) and its rows at the constrained DOFs (fixed × free), from
/// the element matrices `ke(e)` (shared by the elements of equal size and material).
pub(super) fn assemble<'k>(model: &Model, ke_of: &dyn Fn(usize) -> &'k DMatrix<f64>) -> (SymLower, Triplets) {
    let dpn = model.dofs_per_node;
    let nn = model.nodes.len();
    let nf = model.n_free;
    let free = |n: usize, p: usize| model.free_index[n * dpn + p];
    // free components of each node: before component p, and in all
    let mut before = vec![0usize; nn * dpn];
    let mut nfree = vec![0usize; nn];
    for n in 0..nn {
        for p in 0..dpn {
            before[n * dpn + p] = nfree[n];
            nfree[n] += usize::from(free(n, p).is_some());
        }
    }
    // N_b^>: the nodes c > b sharing an element with b, sorted, with the prefix sums of |f(c)|
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); nn];
    for e in &model.elements {
        for &b in &e.nodes {
            adj[b].extend(e.nodes.iter().copied().filter(|&c| c > b));
        }
    }
    let mut prefix: Vec<Vec<usize>> = Vec::with_capacity(nn);
    for list in adj.iter_mut() {
        list.sort_unstable();
        list.dedup();
        let mut acc = 0;
        prefix.push(
            list.iter()
                .map(|&c| {
                    let at = acc;
                    acc += nfree[c];
                    at
                })
                .collect(),
        );
    }
    // column starts, and each column's rows
    let mut col_ptr = Vec::with_capacity(nf + 1);
    col_ptr.push(0);
    for b in 0..nn {
        let others: usize = adj[b].iter().map(|&c| nfree[c]).sum();
        for p in 0..dpn {
            if free(b, p).is_some() {
                let own = nfree[b] - before[b * dpn + p];
                col_ptr.push(col_ptr.last().expect("pushed") + own + others);
            }
        }
    }
    debug_assert_eq!(col_ptr.len(), nf + 1);
    let len = col_ptr[nf];
    let mut row_idx = Vec::with_capacity(len);
    for b in 0..nn {
        for q in 0..dpn {
            if free(b, q).is_none() {
                continue;
            }
            row_idx.extend((q..dpn).filter_map(|p| free(b, p)));
            for &c in &adj[b] {
                row_idx.extend((0..dpn).filter_map(|p| free(c, p)));
            }
        }
    }
    debug_assert_eq!(row_idx.len(), len);
    let mut values = vec![0.0; len];
    let mut touched = vec![false; len];
    let mut k_fixed = Triplets::new(model.n_fixed, nf);
    for (ie, e) in model.elements.iter().enumerate() {
        let ke = ke_of(ie);
        for (lb, &b) in e.nodes.iter().enumerate() {
            for (la, &c) in e.nodes.iter().enumerate() {
                if c < b {
                    continue;
                }
                // offset of node c's block in the columns of node b (after b's own rows)
                let off_c = if c == b {
                    0
                } else {
                    let k = adj[b].binary_search(&c).expect("c shares an element with b");
                    prefix[b][k]
                };
                for q in 0..dpn {
                    let Some(j) = free(b, q) else { continue };
                    let own = nfree[b] - before[b * dpn + q];
                    for p in 0..dpn {
                        if free(c, p).is_none() || (c == b && p < q) {
                            continue;
                        }
                        let v = ke[(la * dpn + p, lb * dpn + q)];
                        if v == 0.0 {
                            continue;
                        }
                        let at = if c == b {
                            before[b * dpn + p] - before[b * dpn + q]
                        } else {
                            own + off_c + before[c * dpn + p]
                        };
                        let pos = col_ptr[j] + at;
                        debug_assert_eq!(Some(row_idx[pos]), free(c, p));
                        values[pos] += v;
                        touched[pos] = true;
                    }
                }
            }
        }
        // the rows of the constrained DOFs, as triplets (in the order they always had)
        let dofs = model.element_dofs(e);
        for (li, &gi) in dofs.iter().enumerate() {
            let Some(i) = model.fixed_index[gi] else { continue };
            for (lj, &gj) in dofs.iter().enumerate() {
                if let Some(j) = model.free_index[gj] {
                    k_fixed.push(i, j, ke[(li, lj)]);
                }
            }
        }
    }
    // drop the entries no element gave a nonzero (exact zeros of the element matrix)
    let mut out = 0;
    let mut start = 0;
    for j in 0..nf {
        let end = col_ptr[j + 1];
        for pos in start..end {
            if touched[pos] {
                row_idx[out] = row_idx[pos];
                values[out] = values[pos];
                out += 1;
            }
        }
        start = end;
        col_ptr[j + 1] = out;
    }
    row_idx.truncate(out);
    values.truncate(out);
    (SymLower { nrows: nf, col_ptr, row_idx, values }, k_fixed)
}

#[cfg(test)]
mod tests {
    use crate::model::Model;
    use crate::scene::{examples, Scene};

    /// GOAL: K assembled in place equals the sum of the element matrices written out entry by
    /// entry (the triplet list it replaces, summed into a dense matrix in element order), bit for
    /// bit, with the same pattern (an entry stored iff some element gives it a nonzero) — on
    /// Mindlin Q8 and Kirchhoff BFS meshes with constrained DOFs: ex33's free plate 6 × 5
    /// (symmetry auto: the modelled part carries the symmetry plane's constraints), ex33 6 × 6
    /// with a simply supported and a clamped edge (full plate), ex32's Kirchhoff plate (a
    /// quarter). TOLERANCE: exact (the same additions in the same order).
    #[test]
    fn in_place_assembly_equals_the_element_sum() {
        let scenes = [
            examples::get("ex33-center").unwrap().replace("nx = 20", "nx = 6").replace("ny = 20", "ny = 5"),
            examples::get("ex33-center").unwrap().replace("nx = 20", "nx = 6").replace("ny = 20", "ny = 6")
                + "\n[[support]]\nedge = \"x+\"\nkind = \"simple\"\n\n[[support]]\nedge = \"y-\"\nkind = \"clamped\"\n",
            examples::get("ex32-point-g300").unwrap().to_string(),
        ];
        let mut kirchhoff = false;
        for text in &scenes {
            let scene = Scene::from_toml_str(text).unwrap();
            let model = Model::new(&scene);
            kirchhoff |= model.element.name() == "kirchhoff-bfs";
            let ke = model.element.stiffness(&model.elements[0].rect, &model.material);
            let (k, k_fixed) = super::assemble(&model, &|_| &ke);
            let nf = model.n_free;
            // the element sum, entry by entry, in element order
            let mut dense = vec![0.0; nf * nf];
            let mut given = vec![false; nf * nf];
            let mut fixed = 0;
            for e in &model.elements {
                let dofs = model.element_dofs(e);
                for (li, &gi) in dofs.iter().enumerate() {
                    for (lj, &gj) in dofs.iter().enumerate() {
                        let v = ke[(li, lj)];
                        match (model.free_index[gi], model.free_index[gj]) {
                            (Some(i), Some(j)) if v != 0.0 => {
                                dense[i * nf + j] += v;
                                given[i * nf + j] = true;
                            }
                            (None, Some(_)) if v != 0.0 => fixed += 1,
                            _ => {}
                        }
                    }
                }
            }
            let mut stored = vec![false; nf * nf];
            k.for_each(|i, j, v| {
                assert_eq!(v.to_bits(), dense[i * nf + j].to_bits(), "K[{i}][{j}]");
                stored[i * nf + j] = true;
            });
            assert_eq!(stored, given, "the pattern");
            assert!(k.col_ptr.windows(2).all(|w| w[0] <= w[1]));
            for j in 0..nf {
                let rows = &k.row_idx[k.col_ptr[j]..k.col_ptr[j + 1]];
                assert!(rows.windows(2).all(|w| w[0] < w[1]) && rows.iter().all(|&i| i >= j), "column {j}");
            }
            assert_eq!(k_fixed.entries.len(), fixed);
        }
        assert!(kirchhoff, "a Kirchhoff scene is among them");
    }
}
