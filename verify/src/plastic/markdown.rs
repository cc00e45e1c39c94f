//! The comparison as Markdown: one table per path.

use super::{Calibration, PlasticConvergence, PlasticError, compare};
use mohr_core::driver::LoadPath;
use mohr_core::granular::Assembly;
use mohr_core::plasticity::Flow;
use mohr_core::{Dim, MandelDim};
use mohr_quadrature::Rule;
use std::fmt::Write;

/// The friction angle of [`plastic_convergence_markdown`], the paper's §4.3 value.
pub const FRICTION_DEGREES: f64 = 30.0;

/// The comparison as Markdown: a line on the network and, per path, the
/// discrete model's final fractions and one table row per rule and
/// calibration (columns as in the [module docs](super)).
pub fn render(table: &PlasticConvergence) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "D = {}, {} contacts, φ = {}°, {:?} flow, Y = 0; κ(eq. 16) = {:.3}; both models virgin.\n",
        table.dim, table.contacts, table.friction_degrees, table.flow, table.condition
    );
    for p in &table.paths {
        let _ = writeln!(
            out,
            "**{}** ({} steps): discrete model, final sliding {:.4}, open {:.4} (stiffness weighted); Kuhn–Tucker max Φ {:.1e}.\n",
            p.path,
            p.steps,
            p.final_fractions[0],
            p.final_fractions[1],
            p.kuhn_tucker.max_phi.value
        );
        out.push_str(
            "| rule | degree | points | calibration | first step | elastic | stress | strain | Δ sliding | Δ open | cells sliding | cells open | final sliding / open |\n",
        );
        out.push_str("|---|---:|---:|---|---:|---|---:|---:|---:|---:|---:|---:|---:|\n");
        for r in &p.rows {
            let degree = r.degree.map_or("–".to_string(), |d| d.to_string());
            let _ = write!(
                out,
                "| {} | {} | {} | {} |",
                r.rule,
                degree,
                r.points,
                r.calibration.label()
            );
            match &r.outcome {
                Ok(m) => {
                    let _ = writeln!(
                        out,
                        " {:.2e} | {} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {:.4} / {:.4} |",
                        m.first_step,
                        if m.first_step_elastic { "yes" } else { "no" },
                        m.stress,
                        m.strain,
                        m.sliding,
                        m.open,
                        m.cells_sliding,
                        m.cells_open,
                        m.final_fractions[0],
                        m.final_fractions[1]
                    );
                }
                Err(why) => {
                    let _ = writeln!(out, " refused: {} | | | | | | | | |", why.replace('|', "/"));
                }
            }
        }
        out.push('\n');
    }
    out
}

/// The Markdown of [`compare`] on `assembly` along `paths` with every
/// [`Calibration`] on every rule of `rules`, Coulomb friction
/// $\varphi$ = [`FRICTION_DEGREES`], non-associated flow: the table of the report.
///
/// # Errors
/// As [`compare`].
pub fn plastic_convergence_markdown<const D: usize, const M: usize>(
    assembly: &Assembly<D>,
    paths: &[LoadPath],
    rules: &[Rule<D>],
) -> Result<String, PlasticError>
where
    Dim<D>: MandelDim<M>,
{
    compare::<D, M>(
        assembly,
        FRICTION_DEGREES,
        Flow::NonAssociated,
        paths,
        rules,
        &Calibration::ALL,
    )
    .map(|t| render(&t))
}
