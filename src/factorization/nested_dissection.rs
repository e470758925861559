//! Nested-dissection ordering of a plate mesh's stiffness graph by coordinate bisection.
//!
//! **The math.** Let $G = (V, E)$ be the graph of the symmetric matrix $K$ (an edge for every
//! structural nonzero $K_{ij}$, $i\ne j$), each vertex (DOF) at the position of its node. Split
//! $V$ by a line $x = c$ (or $y = c$, across the longer side of the bounding box) at the median
//! position: $L = \{v : x_v < c\}$, $R = V\setminus L$, and let the separator be the vertices of
//! $R$ with a neighbour in $L$, $S = \{v\in R : \exists (v,w)\in E,\ w\in L\}$. No edge joins $L$
//! and $R\setminus S$, so ordering $L$ first, then $R\setminus S$, then $S$ makes the Cholesky
//! (or quasi-definite $LDL^\top$) factor block-diagonal on $L$ and $R\setminus S$: no fill
//! crosses the separator. Recursing on both halves is George's nested dissection (George 1973,
//! "Nested dissection of a regular finite element mesh", SIAM J. Numer. Anal. 10(2), 345–363):
//! on an $N\times N$ mesh it gives $O(N^2\log N)$ entries in the factor and $O(N^3)$
//! operations, the optimum for 2-D meshes, where minimum-degree orderings (AMD) grow faster on
//! the large, regular meshes of a raft. On a mesh of rectangular elements a cut through a line of
//! nodes makes $S$ exactly that line (elements on either side share only its nodes); the cut is
//! chosen among the distinct positions next to the median as the one with the smallest
//! separator.
//!
//! **On the mesh.** Every element couples all the DOFs of its nodes, so the DOFs of one node
//! have the same neighbours in $G$: $G$ is the node graph (an edge between two nodes of one
//! element) with each node expanded into its DOFs, and a separator of the node graph is one of
//! $G$. The engine dissects the node graph ([`mesh_order`]) and numbers each node's DOFs
//! together: the same cuts from a graph $d$ times smaller with $d^2$ times fewer edges
//! ($d$ DOFs per node), and from the mesh alone, before K exists.
//!
//! Pieces of at most [`LEAF`] vertices (DOFs) are left in their given order (their fill is
//! small). The ordering is only a permutation: any symmetric permutation of a quasi-definite matrix has
//! an $LDL^\top$ factorization ([`super`]), so correctness does not depend on it, only fill.

/// Subgraphs of at most this many vertices are not dissected further.
pub const LEAF: usize = 48;

/// The symmetric adjacency of a graph in compressed rows.
pub struct Graph {
    /// row pointers (length n + 1)
    pub ptr: Vec<usize>,
    /// neighbours
    pub adj: Vec<usize>,
}

impl Graph {
    /// Graph of the structural nonzeros (i, j), i ≠ j, both < n, symmetrized; duplicates kept
    /// (they do not change the separators).
    pub fn from_entries(n: usize, entries: impl Iterator<Item = (usize, usize)> + Clone) -> Self {
        Self::from_visitor(n, |f| entries.clone().for_each(|(i, j)| f(i, j)))
    }

    /// [`Graph::from_entries`] of the entries that `visit` hands to its argument (it is called
    /// twice and must hand over the same entries both times).
    pub fn from_visitor(n: usize, visit: impl Fn(&mut dyn FnMut(usize, usize))) -> Self {
        let mut deg = vec![0usize; n + 1];
        visit(&mut |i, j| {
            if i != j && i < n && j < n {
                deg[i] += 1;
                deg[j] += 1;
            }
        });
        let mut ptr = vec![0usize; n + 1];
        for v in 0..n {
            ptr[v + 1] = ptr[v] + deg[v];
        }
        let mut fill = ptr.clone();
        let mut adj = vec![0usize; ptr[n]];
        visit(&mut |i, j| {
            if i != j && i < n && j < n {
                adj[fill[i]] = j;
                fill[i] += 1;
                adj[fill[j]] = i;
                fill[j] += 1;
            }
        });
        Graph { ptr, adj }
    }

    fn neighbours(&self, v: usize) -> &[usize] {
        &self.adj[self.ptr[v]..self.ptr[v + 1]]
    }
}

/// A plate mesh as the dissection reads it: each element's nodes, each node's position and its
/// free DOFs. Owned, so that it can be ordered on a thread of its own while K is assembled.
pub struct Mesh {
    /// the nodes of element e: `element_nodes[e · nodes_per_element ..][.. nodes_per_element]`
    pub element_nodes: Vec<usize>,
    /// nodes per element (one element type per mesh)
    pub nodes_per_element: usize,
    /// position of each node
    pub coords: Vec<[f64; 2]>,
    /// DOFs per node
    pub dofs_per_node: usize,
    /// `free_index[node · dofs_per_node + d]`: the free DOF's number, if free
    pub free_index: Vec<Option<usize>>,
    /// the number of free DOFs
    pub n_free: usize,
}

/// The nested-dissection order of a mesh's free DOFs (position → DOF), by dissecting its node
/// graph: a vertex per node with a free DOF, an edge between two nodes of one element (the
/// element couples all their DOFs, so this is the quotient of K's graph by its nodes), each
/// node's free DOFs then consecutive in the order. It needs no entry of K: it runs while K is
/// assembled ([`crate::assembly::System::plate_order`]), and on a graph `dofs_per_node` times
/// smaller than K's, with about `dofs_per_node`² times fewer edges. The leaves hold at most
/// [`LEAF`] DOFs, as they would on K's graph.
pub fn mesh_order(mesh: &Mesh) -> (Vec<usize>, Option<[usize; 2]>) {
    let (dpn, npe) = (mesh.dofs_per_node, mesh.nodes_per_element.max(1));
    let free =
        |node: usize| (0..dpn).filter_map(move |d| mesh.free_index.get(node * dpn + d).copied().flatten());
    // vertex of each node with a free DOF
    let mut vertex = vec![usize::MAX; mesh.coords.len()];
    let mut nodes = Vec::new();
    for node in 0..mesh.coords.len() {
        if free(node).next().is_some() {
            vertex[node] = nodes.len();
            nodes.push(node);
        }
    }
    let graph = Graph::from_visitor(nodes.len(), |f| {
        for el in mesh.element_nodes.chunks_exact(npe) {
            for (a, &na) in el.iter().enumerate() {
                for &nb in &el[a + 1..] {
                    if vertex[na] != usize::MAX && vertex[nb] != usize::MAX {
                        f(vertex[na], vertex[nb]);
                    }
                }
            }
        }
    });
    let coords: Vec<[f64; 2]> = nodes.iter().map(|&n| mesh.coords[n]).collect();
    let (node_order, top) = dissect(&graph, &coords, (LEAF / dpn.max(1)).max(1));
    let mut out = Vec::with_capacity(mesh.n_free);
    let mut halves = [0usize; 2];
    for (pos, &v) in node_order.iter().enumerate() {
        let before = out.len();
        out.extend(free(nodes[v]));
        if let Some((low, high)) = top {
            if pos < low {
                halves[0] += out.len() - before;
            } else if pos < low + high {
                halves[1] += out.len() - before;
            }
        }
    }
    (out, top.map(|_| halves))
}

/// The nested-dissection order of the graph's vertices (position → vertex), every vertex at
/// `coords[v]`, pieces of at most `leaf` vertices left undissected; and the sizes of the two
/// halves of the first cut (the order is the low half's vertices, the high half's, then the
/// separator's), if the graph was cut at all.
fn dissect(graph: &Graph, coords: &[[f64; 2]], leaf: usize) -> (Vec<usize>, Option<(usize, usize)>) {
    let n = coords.len();
    // how far each vertex reaches along x and y: only vertices within that distance of a cut
    // can have a neighbour across it
    let reach: Vec<[f64; 2]> = (0..n)
        .map(|v| {
            graph.neighbours(v).iter().fold([0.0f64; 2], |r, &w| {
                [r[0].max((coords[w][0] - coords[v][0]).abs()), r[1].max((coords[w][1] - coords[v][1]).abs())]
            })
        })
        .collect();
    let mut d = Dissection {
        graph,
        coords,
        reach,
        leaf,
        stamp: vec![0; n],
        call: 0,
        out: Vec::with_capacity(n),
        top: None,
    };
    d.dissect((0..n).collect());
    (d.out, d.top)
}

struct Dissection<'a> {
    graph: &'a Graph,
    coords: &'a [[f64; 2]],
    reach: Vec<[f64; 2]>,
    /// pieces of at most this many vertices are not dissected
    leaf: usize,
    /// `stamp[v] == call`: v is on the low side of the cut being evaluated
    stamp: Vec<u32>,
    call: u32,
    out: Vec<usize>,
    /// the sizes of the first cut's two halves
    top: Option<(usize, usize)>,
}

impl Dissection<'_> {
    fn dissect(&mut self, verts: Vec<usize>) {
        if verts.len() <= self.leaf {
            self.out.extend(verts);
            return;
        }
        let (lo, hi) = verts.iter().fold(([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]), |(lo, hi), &v| {
            let p = self.coords[v];
            ([lo[0].min(p[0]), lo[1].min(p[1])], [hi[0].max(p[0]), hi[1].max(p[1])])
        });
        let axis = usize::from(hi[1] - lo[1] > hi[0] - lo[0]);
        let mut pos: Vec<f64> = verts.iter().map(|&v| self.coords[v][axis]).collect();
        let mid = pos.len() / 2;
        let (_, &mut median, _) = pos.select_nth_unstable_by(mid, |a, b| a.total_cmp(b));
        // candidate cuts: the median position and the nearest distinct positions either side
        let below = pos.iter().copied().filter(|&p| p < median).fold(f64::NEG_INFINITY, f64::max);
        let above = pos.iter().copied().filter(|&p| p > median).fold(f64::INFINITY, f64::min);
        let mut best: Option<(usize, Vec<usize>, f64)> = None;
        for c in [median, below, above] {
            if !c.is_finite() || c <= lo[axis] {
                continue;
            }
            let sep = self.separator(&verts, axis, c);
            let n_low = verts.iter().filter(|&&v| self.coords[v][axis] < c).count();
            let n_high = verts.len() - n_low - sep.len();
            // a cut that leaves one side nearly empty does not dissect
            if n_low.min(n_high) * 8 < verts.len() {
                continue;
            }
            if best.as_ref().is_none_or(|b| sep.len() < b.0) {
                best = Some((sep.len(), sep, c));
            }
        }
        let Some((_, sep, c)) = best else {
            self.out.extend(verts);
            return;
        };
        self.call += 1;
        let call = self.call;
        for &v in &sep {
            self.stamp[v] = call;
        }
        let (low, high): (Vec<usize>, Vec<usize>) =
            verts.into_iter().filter(|&v| self.stamp[v] != call).partition(|&v| self.coords[v][axis] < c);
        self.top.get_or_insert((low.len(), high.len()));
        self.dissect(low);
        self.dissect(high);
        self.out.extend(sep);
    }

    /// The vertices at or beyond `c` with a neighbour below it.
    fn separator(&mut self, verts: &[usize], axis: usize, c: f64) -> Vec<usize> {
        self.call += 1;
        let call = self.call;
        for &v in verts {
            if self.coords[v][axis] < c {
                self.stamp[v] = call;
            }
        }
        verts
            .iter()
            .copied()
            .filter(|&v| {
                let x = self.coords[v][axis];
                x >= c
                    && x - c <= self.reach[v][axis]
                    && self.graph.neighbours(v).iter().any(|&w| self.stamp[w] == call)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 9 × 9 grid of vertices, 8-connected (the graph of bilinear elements): the order is a
    /// permutation, and its first cut is the middle line x = 4 (9 vertices, ordered last).
    #[test]
    fn grid_is_cut_through_the_middle_line() {
        let m = 9;
        let id = |i: usize, j: usize| j * m + i;
        let mut e = Vec::new();
        for j in 0..m - 1 {
            for i in 0..m - 1 {
                let q = [id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)];
                for &a in &q {
                    for &b in &q {
                        e.push((a, b));
                    }
                }
            }
        }
        let coords: Vec<[f64; 2]> = (0..m * m).map(|v| [(v % m) as f64, (v / m) as f64]).collect();
        let g = Graph::from_entries(m * m, e.iter().copied());
        let o = dissect(&g, &coords, LEAF).0;
        let mut seen = o.clone();
        seen.sort_unstable();
        assert_eq!(seen, (0..m * m).collect::<Vec<_>>());
        let last: Vec<usize> = o[m * m - m..].to_vec();
        assert!(last.iter().all(|&v| coords[v][0] == 4.0), "{last:?}");
    }

    /// The same grid as bilinear elements with 3 DOFs per node, the nodes of the edge y = 0
    /// fixed and one DOF of node 13 fixed: the mesh order numbers every free DOF once, each
    /// node's free DOFs together, and its last DOFs are the middle line's nodes (the first cut,
    /// ordered last, as on the DOF graph).
    #[test]
    fn mesh_order_keeps_each_nodes_dofs_together() {
        let (m, dpn) = (9, 3);
        let id = |i: usize, j: usize| j * m + i;
        let mut element_nodes = Vec::new();
        for j in 0..m - 1 {
            for i in 0..m - 1 {
                element_nodes.extend([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        let mut free_index = vec![None; m * m * dpn];
        let mut n_free = 0;
        for node in 0..m * m {
            for d in 0..dpn {
                if node >= m && !(node == 13 && d == 1) {
                    free_index[node * dpn + d] = Some(n_free);
                    n_free += 1;
                }
            }
        }
        let coords: Vec<[f64; 2]> = (0..m * m).map(|v| [(v % m) as f64, (v / m) as f64]).collect();
        let mesh = Mesh {
            element_nodes,
            nodes_per_element: 4,
            coords: coords.clone(),
            dofs_per_node: dpn,
            free_index: free_index.clone(),
            n_free,
        };
        let (o, halves) = mesh_order(&mesh);
        let [low, high] = halves.expect("a 9 × 9 grid is cut");
        assert_eq!(low + high + 8 * dpn - 1, n_free);
        let mut seen = o.clone();
        seen.sort_unstable();
        assert_eq!(seen, (0..n_free).collect::<Vec<_>>());
        let node_of =
            |f: usize| (0..m * m * dpn).find(|&k| free_index[k] == Some(f)).map(|k| k / dpn).unwrap();
        let nodes: Vec<usize> = o.iter().map(|&f| node_of(f)).collect();
        // each node's DOFs form one run
        let mut runs = nodes.clone();
        runs.dedup();
        let mut distinct = runs.clone();
        distinct.sort_unstable();
        distinct.dedup();
        assert_eq!(runs.len(), distinct.len(), "{nodes:?}");
        // the middle line x = 4 (its 8 free nodes, 3 DOFs each but node 13's 2) is ordered last
        let last = &nodes[nodes.len() - (8 * dpn - 1)..];
        assert!(last.iter().all(|&n| coords[n][0] == 4.0), "{last:?}");
    }
}
