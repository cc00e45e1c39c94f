//! Subsection: the §4.3 example on the anisotropic packing — the calibrated
//! (order-4) microplane model against the isotropic model of the same mean
//! moduli, along the §4.3 paths, and how the distributions of sliding and
//! opening over the directions change.

use super::{ANISOTROPIC, Packing, Part, find};
use crate::report::ReportError;
use crate::report::example43::{BAND, curve, slug};
use crate::report::plot::{Axes, Series, line_plot, polar_plot};
use mohr_core::NormalTangential;
use mohr_core::dem::DemAssembly;
use mohr_core::driver::{Distribution, Measure, Options, angle_to_axis, drive};
use mohr_core::microplane::DirectionalModuli;
use mohr_core::network::{Network, Order, from_expansion};
use mohr_core::plasticity::Model;
use mohr_core::tensor::mandel::from_mandel;
use mohr_quadrature::{Rule, registry};
use mohr_verify::example43::{Case, FRICTION, LOAD_AXIS, POISSON, Problem, RULE, law};
use std::fmt::Write as _;

fn fail(e: impl ToString) -> ReportError {
    ReportError::section("anisotropic", e)
}

/// The two models of the comparison, on the antipodal half of [`RULE`].
struct Models {
    /// The order-4 calibration, rotated so that the packing's major fabric axis is $x_1$.
    anisotropic: Vec<DirectionalModuli<3>>,
    /// The same directions with the weighted means $\bar C_N$, $\bar C_T$.
    isotropic: Vec<DirectionalModuli<3>>,
    /// The weighted means $\bar C_N$, $\bar C_T$ (the moduli of `isotropic`).
    mean: NormalTangential,
    /// The axis (0, 1, 2) of the largest diagonal entry of $\mathbf F^{(2)}$, moved to $x_1$.
    axis: usize,
}

fn models(p: &Packing, rule: &Rule<3>) -> Result<Models, ReportError> {
    let DemAssembly::Three(a) = &p.data.assembly else {
        return Err(fail(format!("{} is not a sphere packing", p.stem)));
    };
    let fabric = Network::new(a).map_err(fail)?.fabric();
    let f2 = |i: usize| {
        fabric
            .count
            .moment(2)
            .and_then(|t| t.get(&[i, i]))
            .unwrap_or(f64::NAN)
    };
    let axis = (0..3).fold(0, |best, i| if f2(i) > f2(best) { i } else { best });
    // The cyclic relabelling x_axis → x1 (a rotation): n' = (n_k, n_{k+1}, n_{k+2}).
    let rotate = |n: [f64; 3]| std::array::from_fn(|i| n[(axis + i) % 3]);
    let anisotropic: Vec<DirectionalModuli<3>> = from_expansion(&fabric, Order::Four, rule)
        .map_err(fail)?
        .into_iter()
        .map(|m| DirectionalModuli {
            normal: rotate(m.normal),
            ..m
        })
        .collect();
    let mean = |c: &dyn Fn(&DirectionalModuli<3>) -> f64| {
        anisotropic.iter().map(|m| m.weight * c(m)).sum::<f64>()
    };
    let (c_n, c_t) = (mean(&|m| m.c_n), mean(&|m| m.c_t));
    let isotropic = anisotropic
        .iter()
        .map(|m| DirectionalModuli { c_n, c_t, ..*m })
        .collect();
    Ok(Models {
        anisotropic,
        isotropic,
        mean: NormalTangential { c_n, c_t },
        axis,
    })
}

/// One run of `problem` on the directions `moduli` (a [`Case`] of the §4.3
/// example, its `moduli` the mean ones $\bar C_N$, $\bar C_T$ of both models).
fn run(
    moduli: &[DirectionalModuli<3>],
    mean: NormalTangential,
    problem: Problem,
    rule: &Rule<3>,
) -> Result<Case, ReportError> {
    let (_, law) = law(POISSON[0]).map_err(fail)?;
    let model = Model::microplane_directional(moduli.iter().copied(), law).map_err(fail)?;
    let history = drive(&model, &problem.path(), &Options::default(), None).map_err(fail)?;
    let distribution = Distribution::new(&history, rule).map_err(fail)?;
    Ok(Case {
        problem,
        nu: POISSON[0],
        moduli: mean,
        history,
        distribution,
    })
}

/// The stress–strain curves of both models on `problem`, as in the §4.3 section.
fn curves(problem: Problem, iso: &Case, aniso: &Case) -> Result<String, String> {
    let runs = [("isotropic", iso), ("calibrated", aniso)];
    let (series, axes) = match problem {
        Problem::UniaxialCompression => (
            runs.iter()
                .map(|(label, c)| Series {
                    label: format!("σ11, {label}"),
                    points: curve(c, (false, 0, 1.0), (true, 0)),
                })
                .collect::<Vec<_>>(),
            ("axial strain ε11", "axial stress σ11"),
        ),
        Problem::SimpleShear => (
            runs.iter()
                .flat_map(|(label, c)| {
                    [(5, "σ12"), (0, "σ11")].map(|(a, name)| Series {
                        label: format!("{name}, {label}"),
                        points: curve(c, (false, 5, 2.0), (true, a)),
                    })
                })
                .collect(),
            ("shear strain 2ε12", "stress"),
        ),
    };
    line_plot(
        &Axes {
            title: format!("{}: isotropic vs calibrated", problem.name()),
            x_label: axes.0.into(),
            y_label: axes.1.into(),
            log: false,
        },
        &series,
    )
}

fn row(body: &mut String, problem: Problem, label: &str, r: &Case) -> Result<(), ReportError> {
    let last = r
        .history
        .records
        .last()
        .ok_or_else(|| fail("a run has no steps"))?;
    let s = |a: usize| from_mandel::<3, 6>(a, last.stress[a]);
    let stress = match problem {
        Problem::UniaxialCompression => format!("σ11 = {:.2}", s(0)),
        Problem::SimpleShear => format!("σ12 = {:.2}, σ11 = {:.2}", s(5), s(0)),
    };
    let d = &r.distribution;
    let peak = |m: Measure| {
        let p = d.peak(m);
        format!(
            "{:.3e} at {:.1}°",
            p.value,
            angle_to_axis(&p.direction, &LOAD_AXIS)
        )
    };
    let _ = writeln!(
        body,
        "| {} | {label} | {stress} | {:.3} / {:.3} | {:.3e} | {} | {:.3e} | {} |",
        problem.name(),
        last.sliding,
        last.open,
        d.mean(Measure::Sliding),
        peak(Measure::Sliding),
        d.mean(Measure::Opening),
        peak(Measure::Opening)
    );
    Ok(())
}

/// Relative size below which a change is rounding (sums of some hundred terms of size one).
const ROUNDING: f64 = 1e-12;

/// `x` to three digits, or as a bound when it is rounding (so that the text
/// does not change with the order of floating-point operations).
fn shown(x: f64) -> String {
    if x.abs() <= ROUNDING {
        format!("< {ROUNDING:e}")
    } else {
        format!("{x:.2e}")
    }
}

/// $\max_d|m^a_d - m^i_d|/\max_d m^i_d$ of `measure` between two distributions on the same directions.
fn change(a: &Distribution<3>, i: &Distribution<3>, measure: Measure) -> f64 {
    let peak = i.peak(measure).value;
    (0..a.directions.len())
        .map(|d| (a.value(measure, d) - i.value(measure, d)).abs())
        .fold(0.0, f64::max)
        / peak
}

pub(super) fn add(packings: &[Packing], part: &mut Part) -> Result<(), ReportError> {
    let p = find(packings, ANISOTROPIC)?;
    let full = registry::sphere(RULE).map_err(fail)?;
    let rule = full.directions().map_err(fail)?;
    let m = models(p, rule)?;
    let (lo, hi) = m
        .anisotropic
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), d| {
            (lo.min(d.c_n), hi.max(d.c_n))
        });
    let (ratio_lo, ratio_hi) = m
        .anisotropic
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), d| {
            let r = d.c_t / d.c_n;
            (lo.min(r), hi.max(r))
        });
    let (mean, mean_t) = (m.mean.c_n, m.mean.c_t);
    part.subsection("The §4.3 example on the anisotropic packing");
    let _ = write!(
        part.body,
        "The §4.3 paths (plane-strain uniaxial compression and confined simple shear, as in \
         the §4.3 section above: same strains, steps, $\\varphi = {FRICTION}°$, $Y = 0$, \
         $\\mu_N = 0$) on two microplane models on `{RULE}` ({} directions): the order-4 \
         calibration of `{}` ($C_N(\\mathbf n)$, $C_T(\\mathbf n)$ from its \
         $\\lVert\\mathbf l\\rVert^2k/V$-weighted distributions; exact Voigt tensor by the table \
         above), and the isotropic model of the same mean moduli, $\\bar C_N = \\sum_dw_dC_N(\\mathbf n_d) = {mean:.4e}$, \
         $\\bar C_T = {mean_t:.4e}$ (`Model::microplane_directional` for both). The packing is \
         turned (cyclic relabelling of the axes) so that its major fabric axis $x_{}$ is the \
         loading axis $x_1$; $C_N$ ranges over $[{:.3}, {:.3}]\\,\\bar C_N$. Stresses in the \
         packing's units. Peaks: value and angle of the direction to $x_1$.\n\n\
         | problem | model | final stress | sliding / open fraction | mean γ | peak γ | mean g | peak g |\n\
         |---|---|---|---|---|---|---|---|\n",
        rule.len(),
        p.stem,
        m.axis + 1,
        lo / mean,
        hi / mean
    );
    let mut figures = Vec::new();
    let mut changes = String::new();
    for problem in Problem::ALL {
        let iso = run(&m.isotropic, m.mean, problem, rule)?;
        let aniso = run(&m.anisotropic, m.mean, problem, rule)?;
        figures.push((
            format!("aniso43-{}-curves.svg", slug(problem)),
            format!("{} curves, {}", problem.name(), p.stem),
            curves(problem, &iso, &aniso),
        ));
        row(&mut part.body, problem, "isotropic", &iso)?;
        row(&mut part.body, problem, "calibrated", &aniso)?;
        for measure in [Measure::Sliding, Measure::Opening] {
            let (a, i) = (&aniso.distribution, &iso.distribution);
            let _ = writeln!(
                changes,
                "| {} | {} | {} | {} |",
                problem.name(),
                measure.label(),
                shown(change(a, i, measure)),
                shown((a.mean(measure) - i.mean(measure)) / i.mean(measure))
            );
        }
        for measure in [Measure::Sliding, Measure::Opening] {
            let series = [("isotropic", &iso), ("calibrated", &aniso)]
                .iter()
                .map(|(label, r)| Series {
                    label: (*label).into(),
                    points: r.distribution.in_plane(measure, BAND),
                })
                .collect::<Vec<_>>();
            let short = if measure == Measure::Sliding {
                "sliding"
            } else {
                "opening"
            };
            figures.push((
                format!("aniso43-{}-polar-{short}.svg", slug(problem)),
                format!("{} {short}, {}", problem.name(), p.stem),
                polar_plot(
                    &format!(
                        "{}, {}: {} vs in-plane angle of n (|n3| ≤ sin {BAND}°)",
                        problem.name(),
                        p.stem,
                        measure.label()
                    ),
                    &series,
                ),
            ));
        }
    }
    let _ = write!(
        part.body,
        "\nHow the distributions over the directions change from the isotropic to the \
         calibrated model: the largest change at a direction, relative to the largest value \
         of the isotropic model, $\\max_d|m^{{cal}}_d - m^{{iso}}_d|/\\max_dm^{{iso}}_d$, and the \
         relative change of the mean $\\sum_dw_dm_d$.\n\n\
         | problem | measure | largest change at a direction | change of the mean |\n\
         |---|---|---|---|\n{changes}\n\
         **Why so little.** The packing's contacts all have $k_T/k_N = $ one constant, so the \
         calibrated $C_T(\\mathbf n)/C_N(\\mathbf n)$ is the same in every direction \
         (computed: $[{ratio_lo:.6}, {ratio_hi:.6}]$); with $Y = 0$ the return map of a \
         direction (eqs. 59–66) is then positively homogeneous of degree one in its moduli at \
         a given strain, so on a strain-controlled path γ and g of every direction are those \
         of the isotropic model and only the tractions scale with $C_N(\\mathbf n)$. What \
         changes is the stress (table above) and, through the stress-controlled \
         $\\sigma_{{22}} = 0$ of uniaxial compression, the lateral strain, hence γ and g a \
         little. In simple shear every strain component is prescribed: the distributions \
         agree to rounding, the stresses do not. (The fraction of directions \
         sliding in the last step is a count, and can differ on directions on the cone even \
         where γ agrees.)\n\n"
    );
    for (name, caption, svg) in figures {
        part.figure(name, &caption, svg)?;
    }
    Ok(())
}
