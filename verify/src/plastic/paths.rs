//! The load paths of the comparison: the §4.3 paths and a triaxial path in
//! $D = 3$ ([`mohr_core::driver::standard`]) and their analogues for discs in
//! $D = 2$ (components 11, 22, 12), all monotonic, from the virgin state.

use mohr_core::driver::{LoadPath, Segment, standard};
use std::collections::BTreeMap;

/// Rules on $S^2$ of increasing certified degree (7, 9, 11, 17, 29), all with
/// positive weights: degree 9 and up make order 4 exact, 11 and up order 6.
pub const SPHERE_RULES: [&str; 5] = [
    "lebedev:7",
    "lebedev:9",
    "lebedev:11",
    "lebedev:17",
    "lebedev:29",
];
/// Rules on $S^1$ of increasing degree (7, 11, 15, 31, 63): 11 and up make
/// orders 4 and 6 exact.
pub const CIRCLE_RULES: [&str; 5] = [
    "circle:8",
    "circle:12",
    "circle:16",
    "circle:32",
    "circle:64",
];

/// The axial strain of the compression paths (compression negative).
pub const AXIAL: f64 = -1e-3;
/// The engineering shear strain $\gamma$ of confined simple shear.
pub const GAMMA: f64 = 2e-3;
/// The confining pressure of the triaxial and biaxial paths per unit of the
/// network's stiffness scale (the mean diagonal of its Voigt tensor): small
/// against its elastic strain $|$[`AXIAL`]$|$, so the isotropic stage ends
/// well before the axial target.
pub const CONFINING: f64 = 1e-4;

/// The three paths in $D = 3$ with `steps` steps per leg: plane-strain uniaxial
/// compression and confined simple shear (§4.3), and triaxial compression at
/// the confining pressure [`CONFINING`]` · stiffness`.
pub fn spatial(stiffness: f64, steps: usize) -> Vec<LoadPath> {
    vec![
        standard::plane_strain_uniaxial_compression(AXIAL, steps, 0),
        standard::confined_simple_shear(GAMMA, steps, 0),
        standard::triaxial_compression(CONFINING * stiffness, AXIAL, steps, 0),
    ]
}

fn segment(steps: usize, strain: &[(&str, f64)], stress: &[(&str, f64)]) -> Segment {
    let map = |v: &[(&str, f64)]| -> BTreeMap<String, f64> {
        v.iter().map(|&(k, x)| (k.to_string(), x)).collect()
    };
    Segment {
        steps,
        strain: map(strain),
        stress: map(stress),
    }
}

/// The analogues in $D = 2$ (`dim = 2`) with `steps` steps per leg:
/// uniaxial compression ($\varepsilon_{11}$ to [`AXIAL`], $\sigma_{22} = \sigma_{12} = 0$; a disc
/// packing is plane strain by construction), confined simple shear
/// ($\varepsilon_{12} = \gamma/2$, normal strains zero) and biaxial compression (isotropic to
/// $\sigma_{11} = \sigma_{22} = -p$, then $\varepsilon_{11}$ to [`AXIAL`] at $\sigma_{22} = -p$,
/// $p$ = [`CONFINING`]` · stiffness`).
pub fn planar(stiffness: f64, steps: usize) -> Vec<LoadPath> {
    let p = -CONFINING * stiffness;
    let path = |name: &str, segments| LoadPath {
        name: name.to_string(),
        dim: Some(2),
        segments,
    };
    vec![
        path(
            "uniaxial compression",
            vec![segment(
                steps,
                &[("11", AXIAL)],
                &[("22", 0.0), ("12", 0.0)],
            )],
        ),
        path(
            "confined simple shear",
            vec![segment(
                steps,
                &[("11", 0.0), ("22", 0.0), ("12", 0.5 * GAMMA)],
                &[],
            )],
        ),
        path(
            "biaxial compression",
            vec![
                segment(steps, &[("12", 0.0)], &[("11", p), ("22", p)]),
                segment(steps, &[("11", AXIAL), ("12", 0.0)], &[("22", p)]),
            ],
        ),
    ]
}
