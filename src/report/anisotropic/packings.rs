//! Subsection: the packings — particles, contacts, coordination numbers,
//! radius distribution and fabric anisotropy.

use super::{Packing, Part};
use crate::report::ReportError;
use crate::report::plot::{Axes, Series, line_plot};
use mohr_core::Tensor2;
use mohr_core::dem::DemAssembly;
use mohr_core::granular::Assembly;
use mohr_core::network::{Network, NetworkFabric, SymmetricTensor};
use std::fmt::Write as _;

/// Bins of the radius histogram.
const RADIUS_BINS: usize = 12;

/// The fabric anisotropy of a network: $\lVert\operatorname{dev}\mathbf F^{(2)}\rVert/\lVert\mathbf F^{(2)}\rVert$,
/// $\lVert\operatorname{dev}\mathbf F^{(4)}\rVert/\lVert\mathbf F^{(4)}\rVert$ of the
/// contact-count moments, and the eigenvalues of $\mathbf F^{(2)}$, largest first.
struct Anisotropy {
    /// Relative deviator of $\mathbf F^{(2)}$.
    pub dev2: f64,
    /// Relative deviator of $\mathbf F^{(4)}$.
    pub dev4: f64,
    /// Eigenvalues of $\mathbf F^{(2)}$ (trace one), decreasing.
    pub eigenvalues: Vec<f64>,
}

fn relative_deviator<const D: usize>(fabric: &NetworkFabric<D>, k: usize) -> f64 {
    fabric
        .count
        .moment(k)
        .map_or(f64::NAN, SymmetricTensor::relative_deviator)
}

/// $\mathbf F^{(2)}$ of the contact count as a matrix.
fn fabric2<const D: usize>(fabric: &NetworkFabric<D>) -> Tensor2<D> {
    let f2 = fabric.count.moment(2);
    Tensor2::<D>::from_fn(|i, j| f2.and_then(|t| t.get(&[i, j])).unwrap_or(f64::NAN))
}

/// The [`Anisotropy`] of `fabric`, with the eigenvalues `eigenvalues` of its $\mathbf F^{(2)}$.
fn anisotropy<const D: usize>(fabric: &NetworkFabric<D>, eigenvalues: &[f64]) -> Anisotropy {
    let mut eigenvalues = eigenvalues.to_vec();
    eigenvalues.sort_by(|a, b| b.total_cmp(a));
    Anisotropy {
        dev2: relative_deviator(fabric, 2),
        dev4: relative_deviator(fabric, 4),
        eigenvalues,
    }
}

fn fabric_of<const D: usize>(a: &Assembly<D>) -> Result<NetworkFabric<D>, ReportError> {
    Ok(Network::new(a)
        .map_err(|e| ReportError::section("anisotropic", e))?
        .fabric())
}

/// The count-weighted fabric of a packing, with its anisotropy.
fn row(p: &Packing) -> Result<(usize, usize, Anisotropy), ReportError> {
    Ok(match &p.data.assembly {
        DemAssembly::Two(a) => {
            let f = fabric_of(a)?;
            let e = fabric2(&f).symmetric_eigenvalues();
            (2, a.contacts().len(), anisotropy(&f, e.as_slice()))
        }
        DemAssembly::Three(a) => {
            let f = fabric_of(a)?;
            let e = fabric2(&f).symmetric_eigenvalues();
            (3, a.contacts().len(), anisotropy(&f, e.as_slice()))
        }
    })
}

pub(super) fn add(packings: &[Packing], part: &mut Part) -> Result<(), ReportError> {
    part.subsection("The packings");
    part.body.push_str(
        "Every packing is in a periodic cell; its LAMMPS state (from the fixture's side \
         file) is listed below the table. $Z = 2N_c/N_p$ counts every particle; \
         without rattlers it counts only the particles with at least one contact. The radii \
         are those of the contact ends ($r_1$, $r_2$ of each contact: a particle counts once \
         per contact). Fabric anisotropy from the contact-count moments \
         $\\mathbf F^{(k)} = \\frac1{N_c}\\sum_c(\\mathbf n^c)^{\\otimes k}$ (branch directions), \
         relative to $\\lVert\\mathbf F^{(k)}\\rVert$; the eigenvalues of $\\mathbf F^{(2)}$ sum to one \
         ($1/D$ each when isotropic).\n\n\
         | packing | D | particles | contacts | Z | Z without rattlers | radius min / mean / max | $\\lVert\\operatorname{dev}\\mathbf F^{(2)}\\rVert$ rel. | $\\lVert\\operatorname{dev}\\mathbf F^{(4)}\\rVert$ rel. | eigenvalues of $\\mathbf F^{(2)}$ |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    let mut series = Vec::new();
    for p in packings {
        let (dim, contacts, a) = row(p)?;
        let summary = p
            .data
            .radius_summary(RADIUS_BINS)
            .ok_or_else(|| ReportError::section("anisotropic", format!("{}: no radii", p.stem)))?
            .map_err(|e| ReportError::section("anisotropic", e))?;
        let z = |n: usize| 2.0 * contacts as f64 / n as f64;
        let eig: Vec<String> = a.eigenvalues.iter().map(|x| format!("{x:.4}")).collect();
        let _ = writeln!(
            part.body,
            "| `{}` | {dim} | {} | {contacts} | {:.3} | {:.3} | {:.3} / {:.3} / {:.3} | {:.2e} | {:.2e} | {} |",
            p.stem,
            p.particles,
            z(p.particles),
            z(p.with_contacts),
            summary.min,
            summary.mean,
            summary.max,
            a.dev2,
            a.dev4,
            eig.join(", ")
        );
        let h = &summary.histogram;
        let total = summary.count as f64;
        series.push(Series {
            label: p.stem.to_string(),
            points: h
                .counts
                .iter()
                .enumerate()
                .map(|(i, &c)| (0.5 * (h.edges[i] + h.edges[i + 1]), c as f64 / total))
                .collect(),
        });
    }
    part.body.push('\n');
    for p in packings {
        let _ = writeln!(part.body, "- `{}`: {}.", p.stem, p.state);
    }
    part.body.push('\n');
    let svg = line_plot(
        &Axes {
            title: format!("Radius distribution of the contact ends ({RADIUS_BINS} bins)"),
            x_label: "radius".into(),
            y_label: "fraction of contact ends".into(),
            log: false,
        },
        &series,
    );
    part.figure("aniso-radii.svg".into(), "radius distribution", svg)
}
