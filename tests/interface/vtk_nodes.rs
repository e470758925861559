//! The VTK file of a Mindlin run carries every node of the Q8 mesh (issue 12, item 8: "the
//! Mindlin mid-side nodes are dropped").
//!
//! SOURCE: the engine's own nodal solution (no external reference: this checks the output's
//! fidelity to it).
//! GOAL: for Mindlin Q8 elements `RunResult::node_grid` (written to result.vtk) is the grid of
//! vertices, mid-side nodes and element centres, (2nx + 1) × (2ny + 1) points, and its `w` at
//! every node of the mesh — vertex or mid-side — equals that node's deflection DOF; at the
//! vertices every field equals the vertex grid's. Kirchhoff runs keep the vertex grid (their
//! nodes are the vertices).
//! MESH: ex33-center (free plate, tensionless Winkler, central point load) at 6 × 4, symmetry
//! none (so the mesh is the full plate).
//! TOLERANCE: 1e-12 relative to max |w| (w at a node is the element interpolant at that node:
//! the nodal value to round-off; shared points average two to four of them); moments and
//! pressures at the vertices to 1e-12 of their maxima (the same element evaluations, summed in
//! another order).

use tensionless::run::{analyse, report};
use tensionless::scene::{examples, Scene};

fn scene(theory: &str) -> Scene {
    let text = examples::get("ex33-center")
        .unwrap()
        .replace("nx = 20", "nx = 6")
        .replace("ny = 20", "ny = 4")
        .replace("symmetry = \"auto\"", "symmetry = \"none\"")
        .replace("theory = \"mindlin\"", &format!("theory = \"{theory}\""));
    let s = Scene::from_toml_str(&text).unwrap();
    assert_eq!((s.mesh.nx, s.mesh.ny), (6, 4), "the example's mesh lines changed");
    s
}

#[test]
fn vtk_grid_of_a_mindlin_run_holds_every_node() {
    let s = scene("mindlin");
    let a = analyse(&s).expect("certified");
    let r = report(&s, &a);
    let g = &r.node_grid;
    assert_eq!((g.nx(), g.ny()), (13, 9));
    let full = a.model.expand(&a.fields.u);
    let (dpn, wd) = (a.model.dofs_per_node, a.model.element.w_dof());
    let wmax = g.w.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let near = |c: &[f64], v: f64| c.iter().position(|&t| (t - v).abs() <= 1e-12 * (1.0 + v.abs())).unwrap();
    let mut midside = 0;
    for (n, p) in a.model.nodes.iter().enumerate() {
        let (i, j) = (near(&g.xs, p[0]), near(&g.ys, p[1]));
        let w = g.w[g.index(i, j)];
        assert!(
            (w - full[n * dpn + wd]).abs() <= 1e-12 * wmax,
            "node {n} at {p:?}: {w} vs {}",
            full[n * dpn + wd]
        );
        midside += usize::from(i % 2 == 1 || j % 2 == 1);
    }
    // 8-node serendipity: 6·4 elements have 6·5 + 7·4 = 58 mid-side nodes
    assert_eq!(midside, 58);
    // at the vertices the node grid agrees with the vertex grid
    let v = &r.grid;
    let scale = |f: &[f64]| f.iter().fold(0.0_f64, |m, x| m.max(x.abs())).max(f64::MIN_POSITIVE);
    for j in 0..v.ny() {
        for i in 0..v.nx() {
            let (k, kn) = (v.index(i, j), g.index(2 * i, 2 * j));
            for (name, a, b) in [
                ("w", &v.w, &g.w),
                ("mx", &v.mx, &g.mx),
                ("my", &v.my, &g.my),
                ("reaction", &v.reaction, &g.reaction),
            ] {
                assert!(
                    (a[k] - b[kn]).abs() <= 1e-12 * scale(a),
                    "{name} at vertex ({i}, {j}): {} vs {}",
                    a[k],
                    b[kn]
                );
            }
            assert_eq!(v.in_contact[k], g.in_contact[kn], "contact at vertex ({i}, {j})");
        }
    }
}

#[test]
fn vtk_grid_of_a_kirchhoff_run_is_the_vertex_grid() {
    let s = scene("kirchhoff");
    let a = analyse(&s).expect("certified");
    let r = report(&s, &a);
    assert!(r.node_grid.is_empty());
    assert_eq!((r.grid.nx(), r.grid.ny()), (7, 5));
}
