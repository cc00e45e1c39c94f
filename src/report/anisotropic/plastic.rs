//! Subsection: the plastic response of the calibrated models against the
//! discrete model with every contact, on the anisotropic packings
//! (issue 11 §4), as measured by [`mohr_verify::plastic`].

use super::{Packing, Part};
use crate::report::ReportError;
use mohr_core::dem::DemAssembly;
use mohr_core::granular::Assembly;
use mohr_core::{Dim, MandelDim};
use mohr_quadrature::{Rule, registry};
use mohr_verify::plastic::{paths, plastic_convergence_markdown};

const TITLE: &str = "The plastic response: calibrated models against every contact";

/// Steps per leg of each path.
const STEPS: usize = 40;

/// The stiffness scale of the paths: the mean diagonal of the network's
/// Voigt tensor (eq. 16).
fn stiffness<const D: usize, const M: usize>(a: &Assembly<D>) -> Result<f64, ReportError>
where
    Dim<D>: MandelDim<M>,
{
    a.voigt_tensor::<M>()
        .map(|c| c.trace() / M as f64)
        .ok_or_else(|| ReportError::section(TITLE, "a contact without stiffnesses"))
}

fn rules<const D: usize>(
    names: &[&str],
    get: impl Fn(&str) -> Result<Rule<D>, mohr_quadrature::QuadratureError>,
) -> Result<Vec<Rule<D>>, ReportError> {
    names
        .iter()
        .map(|n| get(n).map_err(|e| ReportError::section(TITLE, e)))
        .collect()
}

/// Appends the subsection: one block per anisotropic packing (`*-tri`).
///
/// # Errors
/// [`ReportError::Section`] if a model cannot be built or driven.
pub(super) fn add(packings: &[Packing], part: &mut Part) -> Result<(), ReportError> {
    part.subsection(TITLE);
    part.body.push_str(&format!(
        "The calibrated microplane models of the table above (orders 2, 4, 6 and the binning, on rules of \
         increasing degree) against the discrete model with every contact of the packing \
         (`Model::from_network`: each contact its own $\\lVert\\mathbf l\\rVert$, $k_N$, $k_T$), along the \
         §4.3 paths and a triaxial (in 2-D biaxial) path, {STEPS} steps per leg, both models virgin (the \
         packing's recorded forces are not used), with one law: Coulomb / Drucker–Prager, $\\varphi = 30°$, \
         $Y = 0$, non-associated flow — scale-free, so the contact law (forces) and the microplane law \
         (stresses) are the same law (Table 2). Columns (`mohr_verify::plastic`): *first step*, the relative \
         difference of the first step's stress and strain (the identity makes it rounding for $K \\ge 4$ on a \
         rule of degree $\\ge K + 4$ when the step is *elastic* in both models); *stress*, *strain*, \
         $\\max_k\\lVert\\cdot^m_k - \\cdot^d_k\\rVert/\\max_k\\lVert\\cdot^d_k\\rVert$ over the steps; *Δ sliding*, \
         *Δ open*, the largest difference of the stiffness-weighted fractions of sliding and open \
         directions; *cells sliding*, *cells open*, the $L^1$ distance (in $[0, 2]$) of the two models' \
         distributions of sliding (opening) over the rule's Voronoi cells, the contacts binned into them; \
         the last column, the calibrated model's final fractions. Numbers, not a claim: where the \
         differences fall with the rule's degree and the order, and where they do not, is read off the \
         rows.\n"
    ));
    for p in packings.iter().filter(|p| p.stem.ends_with("-tri")) {
        part.body.push_str(&format!("\n#### `{}`\n\n", p.stem));
        let fail = |e: mohr_verify::plastic::PlasticError| ReportError::section(TITLE, e);
        let table = match &p.data.assembly {
            DemAssembly::Two(a) => {
                let r = rules(&paths::CIRCLE_RULES, |n| {
                    registry::circle(n).map(std::borrow::Cow::into_owned)
                })?;
                plastic_convergence_markdown::<2, 3>(
                    a,
                    &paths::planar(stiffness::<2, 3>(a)?, STEPS),
                    &r,
                )
                .map_err(fail)?
            }
            DemAssembly::Three(a) => {
                let r = rules(&paths::SPHERE_RULES, |n| {
                    registry::sphere(n).map(std::borrow::Cow::into_owned)
                })?;
                plastic_convergence_markdown::<3, 6>(
                    a,
                    &paths::spatial(stiffness::<3, 6>(a)?, STEPS),
                    &r,
                )
                .map_err(fail)?
            }
        };
        part.body.push_str(&table);
    }
    Ok(())
}
