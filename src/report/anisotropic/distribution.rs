//! Subsection: pictures of the contact distribution — its order-2/4/6
//! expansions and its binned values, on the circle and on the sphere.

use super::{Packing, Part};
use crate::report::ReportError;
use crate::report::plot::{Series, ValuedHemisphere, hemisphere_values_plot, polar_plot};
use mohr_core::dem::DemAssembly;
use mohr_core::granular::Assembly;
use mohr_core::network::{Expansion, Network, Order};
use mohr_quadrature::{Rule, registry};
use std::fmt::Write as _;

/// The circle rule whose cells show the binned distribution of discs.
const CIRCLE_RULE: &str = "circle:36";
/// The sphere rule whose cells show the binned distribution of spheres.
const SPHERE_RULE: &str = "lebedev:17";
/// The angular step at which the expansions are drawn on the circle, degrees.
const STEP: usize = 2;

fn fail(e: impl ToString) -> ReportError {
    ReportError::section("anisotropic", e)
}

/// The count-weighted expansions of order 2, 4, 6 and the binned density
/// $W_d/(N_c\,w_d)$ on `rule` (both of mean one over the sphere).
fn density<const D: usize>(
    a: &Assembly<D>,
    rule: &Rule<D>,
) -> Result<(Vec<Expansion<D>>, Vec<f64>), ReportError> {
    let network = Network::new(a).map_err(fail)?;
    let fabric = network.fabric();
    let expansions = Order::ALL
        .iter()
        .map(|&o| Expansion::new(&fabric.count, o))
        .collect();
    let n = a.contacts().len() as f64;
    let bins = network.bins(rule);
    let binned = bins
        .bins
        .iter()
        .zip(&bins.weights)
        .map(|(b, w)| b.count / (n * w))
        .collect();
    Ok((expansions, binned))
}

fn circle(p: &Packing, a: &Assembly<2>, part: &mut Part) -> Result<(), ReportError> {
    let rule = registry::circle(CIRCLE_RULE).map_err(fail)?;
    let (expansions, binned) = density(a, &rule)?;
    let mut series: Vec<Series> = expansions
        .iter()
        .map(|e| Series {
            label: format!("order {}", e.order().degree()),
            points: (0..360)
                .step_by(STEP)
                .map(|deg| {
                    let t = (deg as f64).to_radians();
                    (deg as f64, e.eval(&[t.cos(), t.sin()]).max(0.0))
                })
                .collect(),
        })
        .collect();
    series.push(Series {
        label: format!("binned, {CIRCLE_RULE}"),
        points: rule
            .points()
            .iter()
            .zip(&binned)
            .map(|(n, &v)| (n[1].atan2(n[0]).to_degrees(), v))
            .collect(),
    });
    let svg = polar_plot(
        &format!("{}: contact-count density f(θ), mean 1", p.stem),
        &series,
    );
    part.figure(
        format!("aniso-{}-circle.svg", p.stem),
        &format!("{} contact distribution", p.stem),
        svg,
    )
}

fn sphere(p: &Packing, a: &Assembly<3>, part: &mut Part) -> Result<(), ReportError> {
    let rule = registry::sphere(SPHERE_RULE).map_err(fail)?;
    let (expansions, binned) = density(a, &rule)?;
    let mut panels: Vec<ValuedHemisphere> = expansions
        .iter()
        .filter(|e| e.order() != Order::Six)
        .map(|e| ValuedHemisphere {
            title: format!("order-{} expansion", e.order().degree()),
            points: rule
                .points()
                .iter()
                .map(|n| (*n, e.eval(n).max(0.0)))
                .collect(),
        })
        .collect();
    panels.push(ValuedHemisphere {
        title: format!("binned, {SPHERE_RULE} cells"),
        points: rule.points().iter().copied().zip(binned).collect(),
    });
    let svg = hemisphere_values_plot(
        &format!(
            "{}: contact-count density f(n) at the {SPHERE_RULE} points (pole x3)",
            p.stem
        ),
        &panels,
    );
    part.figure(
        format!("aniso-{}-sphere.svg", p.stem),
        &format!("{} contact distribution", p.stem),
        svg,
    )
}

pub(super) fn add(packings: &[Packing], part: &mut Part) -> Result<(), ReportError> {
    part.subsection("The contact distribution");
    let _ = write!(
        part.body,
        "The density $f(\\mathbf n)$ of the contact directions (mean one over the sphere), as \
         Kanatani's deviatoric expansion of order 2, 4 and 6 of the contact-count moments, \
         $f = \\sum_{{k\\le K}}\\mathbf D_{{(k)}}\\cdot\\mathbf n^{{\\otimes k}}$ \
         (`mohr_core::network::Expansion`), and binned: every contact (both ends $\\pm\\mathbf n$, \
         half each) counted in the Voronoi cell of the nearest rule direction, the cell's share \
         divided by its weight, $W_d/(N_c w_d)$ (`Network::bins`). Discs: a polar plot, \
         the expansions every {STEP}° and the cells of `{CIRCLE_RULE}`. Spheres: the \
         equal-area view of the hemisphere about $x_3$ at the points of `{SPHERE_RULE}` \
         (marker size and colour grow with $f$). A negative value of a truncated expansion \
         would be drawn as zero; the calibration below refuses it.\n\n"
    );
    for p in packings {
        match &p.data.assembly {
            DemAssembly::Two(a) => circle(p, a, part)?,
            DemAssembly::Three(a) => sphere(p, a, part)?,
        }
    }
    Ok(())
}
