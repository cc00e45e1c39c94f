//! Report section: the fabric identities of eqs. 5–7, exact and numeric.

use super::{Report, ReportError, Section};
use mohr_core::tensor::fabric::projection_means;
use mohr_core::{Isotropic, MandelMatrix, Vector};
use mohr_quadrature::registry;
use mohr_verify::{check_fabric, fabric_coefficients};
use std::fmt::Write as _;

/// Rules used for the numeric check: one coarse and one fine per family.
const SPHERE_RULES: &[&str] = &[
    "lebedev:5",
    "lebedev:17",
    "bazant-oh:21",
    "icosahedral:61",
    "fibonacci:1000",
    "montecarlo:1000:seed=7",
];
const CIRCLE_RULES: &[&str] = &["circle:6", "circle:64", "montecarlo:1000:seed=7"];

/// Relative distance of the core's Mandel ⟨N⊗N⟩ and ⟨TᵀT⟩ from the exact
/// isotropic forms $\frac{1}{D+2}(D\mathcal I^{vol} + 2\mathcal I)/D$ and $(\mathcal I-\mathcal I^{vol})/(D+2)$.
fn core_check<const D: usize, const M: usize>(
    rule: impl IntoIterator<Item = ([f64; D], f64)>,
) -> f64
where
    mohr_core::Dim<D>: mohr_core::MandelDim<M>,
{
    let (nn, tt) =
        projection_means::<D, M>(rule.into_iter().map(|(p, w)| (Vector::<D>::from(p), w)));
    let d = D as f64;
    // ⟨N⊗N⟩ = (1·1⊗1 + 2 I)/(D(D+2)): λ = 1/(D(D+2)), 2μ = 2/(D(D+2)).
    let nn_exact: MandelMatrix<M> = Isotropic {
        lambda: 1.0 / (d * (d + 2.0)),
        mu: 1.0 / (d * (d + 2.0)),
    }
    .mandel::<D, M>();
    // ⟨TᵀT⟩ = (I − I_vol)/(D+2): λ = −1/(D(D+2)), 2μ = 1/(D+2).
    let tt_exact: MandelMatrix<M> = Isotropic {
        lambda: -1.0 / (d * (d + 2.0)),
        mu: 0.5 / (d + 2.0),
    }
    .mandel::<D, M>();
    ((nn - nn_exact).norm() / nn_exact.norm()).max((tt - tt_exact).norm() / tt_exact.norm())
}

pub(super) fn add(report: &mut Report) -> Result<(), ReportError> {
    let mut body = String::from(
        "Means over the unit sphere $S^{D-1}$ with weights summing to one; \
         $D\\langle\\cdot\\rangle$ is the paper's $\\frac{3}{4\\pi}\\int_\\Omega d\\Omega$ for $D = 3$. \
         The coefficients are derived in exact rational arithmetic (mohr-verify): each tensor \
         entry is expanded into monomials of $\\mathbf n$, averaged with the exact moments \
         $\\langle n_1^{a_1}\\cdots n_D^{a_D}\\rangle$, and projected onto $\\mathcal I^{vol}$ and \
         $\\mathcal I$ with an exactly zero residual.\n\n\
         | D | identity | derived | target | status |\n|---|---|---|---|---|\n",
    );
    for dim in [2, 3] {
        let c = fabric_coefficients(dim).map_err(|e| ReportError::section("fabric", e))?;
        for check in &c.checks {
            let line = check.to_string();
            let (derived, target) = split_check(&line);
            let _ = writeln!(
                body,
                "| {dim} | {} ({}) | {derived} | {target} | {} |",
                check.quantity,
                check.equation,
                if check.holds { "holds" } else { "**fails**" }
            );
        }
    }
    body.push_str(
        "\nNumeric check of the same identities with quadrature rules: the largest \
         deviation of $\\langle\\mathbf n\\otimes\\mathbf n\\rangle$, $\\langle\\mathbf N\\otimes\\mathbf N\\rangle$ \
         and $\\langle\\mathbf T^T\\cdot\\mathbf T\\rangle$ from the exact tensors (mohr-verify, full index), and \
         the relative distance of mohr-core's Mandel fast path from the exact isotropic forms. \
         Exact rules reach rounding level; Monte Carlo errors are of order $N^{-1/2}$.\n\n\
         | D | rule | points | max deviation (verify) | relative distance (core, Mandel) |\n|---|---|---|---|---|\n",
    );
    for name in CIRCLE_RULES {
        let rule = registry::circle(name).map_err(|e| ReportError::section("fabric", e))?;
        let pts = || rule.iter().map(|(p, w)| (*p, w));
        let _ = writeln!(
            body,
            "| 2 | `{name}` | {} | {:.1e} | {:.1e} |",
            rule.len(),
            check_fabric(pts()).max_deviation(),
            core_check::<2, 3>(pts())
        );
    }
    for name in SPHERE_RULES {
        let rule = registry::sphere(name).map_err(|e| ReportError::section("fabric", e))?;
        let pts = || rule.iter().map(|(p, w)| (*p, w));
        let _ = writeln!(
            body,
            "| 3 | `{name}` | {} | {:.1e} | {:.1e} |",
            rule.len(),
            check_fabric(pts()).max_deviation(),
            core_check::<3, 6>(pts())
        );
    }
    report.sections.push(Section {
        title: "Fabric identities (eqs. 5–7)".into(),
        body,
    });
    Ok(())
}

/// Splits `eq. 7a: Q = A (target B) holds` into `(A, B)`.
fn split_check(line: &str) -> (String, String) {
    let after_eq = line.split_once(" = ").map_or(line, |(_, r)| r);
    match after_eq.split_once(" (target ") {
        Some((derived, rest)) => {
            let target = rest.rsplit_once(')').map_or(rest, |(t, _)| t);
            (derived.to_string(), target.to_string())
        }
        None => (after_eq.to_string(), String::new()),
    }
}
