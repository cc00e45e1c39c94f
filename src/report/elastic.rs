//! Report section: the elastic models side by side (paper §2–3) — Table 1
//! derived by mohr-verify, Fig. 4, the $N^{-1/2}$ convergence of random
//! isotropic assemblies (eq. 16 → eq. 21), and the rule-by-rule equivalence of
//! the assembly on a rule's points with the microplane tensor of that rule (eq. 47).

use super::plot::{Axes, Series, line_plot};
use super::{Figure, Report, ReportError, Section};
use mohr_core::granular::{
    Assembly, ContactStiffness, ConvergenceStudy, MonteCarlo, Packing, Radii,
};
use mohr_core::microplane::elastic::homogenize;
use mohr_core::tensor::fabric::rule_points;
use mohr_core::{Dim, Isotropic, MandelDim, NormalTangential};
use mohr_quadrature::{Rule, circle_rules, sphere_rules};
use mohr_verify::markdown::table1_markdown_dim;
use mohr_verify::{fig4_rows, table1_markdown};
use std::fmt::Write as _;

/// Contact counts and seeds of the convergence study (fixed: deterministic).
const SIZES: [usize; 4] = [100, 1_000, 10_000, 100_000];
const SEEDS: u64 = 8;

/// Fig. 4: $C_N/E$ and $C_T/E$ over $\nu$ (the point $\nu = -1$, where $C_T/E$ is infinite, is left out).
fn fig4() -> Result<String, ReportError> {
    let rows = fig4_rows().map_err(|e| ReportError::section("elastic", e))?;
    let (mut cn, mut ct) = (Vec::new(), Vec::new());
    for row in &rows {
        let [nu, n, t] = row.to_f64();
        if n.is_finite() && t.is_finite() {
            cn.push((nu, n));
            ct.push((nu, t));
        }
    }
    let axes = Axes {
        title: "Fig. 4: contact stiffnesses / microplane moduli over Poisson's ratio".into(),
        x_label: "Poisson's ratio ν".into(),
        y_label: "k/E* = C/E".into(),
        log: false,
    };
    let series = [
        Series {
            label: "k_N/E* = C_N/E = 1/(1-2ν)".into(),
            points: cn,
        },
        Series {
            label: "k_T/E* = C_T/E = (1-4ν)/((1+ν)(1-2ν))".into(),
            points: ct,
        },
    ];
    line_plot(&axes, &series).map_err(|e| ReportError::section("elastic", e))
}

/// RMS over the seeds of $\|\mathcal C_N - \mathcal C_\infty\|/\|\mathcal C_\infty\|$ per size, and the
/// least-squares slope of its logarithm against $\ln N$ ([`ConvergenceStudy`]).
fn convergence<const D: usize, const M: usize>() -> Result<(Vec<(f64, f64)>, f64), ReportError>
where
    Dim<D>: MandelDim<M> + MonteCarlo<D>,
{
    let study = ConvergenceStudy {
        sizes: SIZES.to_vec(),
        seeds: SEEDS,
        seed_stride: 7919,
        radii: Radii::Equal(0.5),
        stiffness: ContactStiffness { k_n: 1.0, k_t: 0.3 },
    };
    let c = study
        .run::<D, M>()
        .map_err(|e| ReportError::section("elastic", e))?;
    Ok((c.points, c.slope))
}

/// The relative (Frobenius) difference between the Voigt tensor (eq. 16) of an
/// assembly with one contact per point of `rule` — multiplicity $wN$ folded into
/// the stiffnesses, $\|\mathbf l\| = 2r$, $k = \frac{DV}{4Nr^2}C$ — and the
/// microplane tensor of eq. 47 on the same rule.
fn equivalence<const D: usize, const M: usize>(
    rule: &Rule<D>,
    c: &NormalTangential,
) -> Result<f64, ReportError>
where
    Dim<D>: MandelDim<M>,
{
    let (r, volume) = (0.5, 1.0);
    let n = rule.len();
    let k = Packing::new(n, r, volume)
        .map_err(|e| ReportError::section("elastic", e))?
        .from_microplane::<D>(c);
    let granular = Assembly::on_rule(rule_points(rule), r, volume, &k)
        .map_err(|e| ReportError::section("elastic", e))?
        .voigt_tensor::<M>()
        .ok_or_else(|| ReportError::section("elastic", "a rule contact without stiffness"))?;
    let microplane = homogenize::<D, M>(rule_points(rule), c);
    Ok((granular - microplane).norm() / microplane.norm())
}

pub(super) fn add(report: &mut Report) -> Result<(), ReportError> {
    let mut body = String::from(
        "Both models under Voigt's hypothesis, derived in exact rational arithmetic by \
         mohr-verify (the coefficients below are produced by the code, not typed in). \
         **Spheres, $D = 3$:**\n\n",
    );
    body.push_str(&table1_markdown());
    body.push_str("\n**Discs, $D = 2$** ($V$ is the area):\n\n");
    body.push_str(&table1_markdown_dim(2));

    body.push_str(
        "\n### Fig. 4\n\n$k_N/E^* = C_N/E$ and $k_T/E^* = C_T/E$ over $\\nu$ (eqs. 25, 44, \
         $E^* = \\frac{3V}{4Nr^2}E$), from the exact rows of `mohr_verify::fig4_rows` at \
         $\\nu = -0.95, -0.9, \\dots, 0.25$ ($C_T/E \\to +\\infty$ at $\\nu = -1$; $C_T = 0$ at \
         $\\nu = 1/4$, beyond which the N–T split needs $C_T < 0$).\n\n\
         ![Fig. 4](fig4-moduli.svg)\n",
    );
    report.figures.push(Figure {
        name: "fig4-moduli.svg".into(),
        svg: fig4()?,
    });

    let (c3, s3) = convergence::<3, 6>()?;
    let (c2, s2) = convergence::<2, 3>()?;
    let _ = write!(
        body,
        "\n### Random isotropic assemblies → the continuum limit\n\n\
         The discrete tensor (eq. 16) of $N$ contacts with i.i.d. uniform normals \
         (mohr-quadrature's Monte Carlo rule), equal radii $r = 1/2$, $k_N = 1$, \
         $k_T = 0.3$, $V = N$, against the continuum limit (eq. 21): RMS over {SEEDS} fixed \
         seeds of the relative Frobenius error. The central limit theorem predicts the slope \
         $-1/2$ (the core's `convergence` test bounds it from the math).\n\n\
         | $N$ | RMS error, $D = 3$ | RMS error, $D = 2$ |\n|---|---|---|\n"
    );
    for ((n, e3), (_, e2)) in c3.iter().zip(&c2) {
        let _ = writeln!(body, "| {n} | {e3:.3e} | {e2:.3e} |");
    }
    let _ = writeln!(
        body,
        "\nFitted slope of $\\ln e$ against $\\ln N$: **{s3:.3}** ($D = 3$), **{s2:.3}** ($D = 2$).\n\n\
         ![convergence](elastic-convergence.svg)"
    );
    let axes = Axes {
        title: "Random isotropic assemblies: eq. 16 → eq. 21".into(),
        x_label: "number of contacts N".into(),
        y_label: "RMS relative error".into(),
        log: true,
    };
    let reference: Vec<(f64, f64)> = c3
        .iter()
        .map(|&(n, _)| (n, c3[0].1 * (c3[0].0 / n).sqrt()))
        .collect();
    let series = [
        Series {
            label: format!("D = 3 (slope {s3:.3})"),
            points: c3,
        },
        Series {
            label: format!("D = 2 (slope {s2:.3})"),
            points: c2,
        },
        Series {
            label: "N^-1/2".into(),
            points: reference,
        },
    ];
    report.figures.push(Figure {
        name: "elastic-convergence.svg".into(),
        svg: line_plot(&axes, &series).map_err(|e| ReportError::section("elastic", e))?,
    });

    let iso = Isotropic::from_young_poisson(30_000.0, 0.2)
        .map_err(|e| ReportError::section("elastic", e))?;
    let c3 = NormalTangential::from_isotropic_in::<3>(&iso)
        .map_err(|e| ReportError::section("elastic", e))?;
    let c2 = NormalTangential::from_isotropic_in::<2>(&iso)
        .map_err(|e| ReportError::section("elastic", e))?;
    body.push_str(
        "\n### Table 1, numerically: rule by rule\n\n\
         For every rule of the registry, an assembly with one contact per rule point \
         (multiplicity $wN$ folded into the stiffnesses), $\\|\\mathbf l\\| = 2r$, $r = 1/2$, \
         $V = 1$ and the stiffnesses mapped by $k = \\frac{DV}{4Nr^2}C$ (eqs. 24 vs 43) has the \
         Voigt tensor (eq. 16) of the microplane model on that rule (eq. 47). $E = 30000$, \
         $\\nu = 0.2$. Relative Frobenius difference (the bound of the core's `equivalence` \
         property test is $10^{-13}$):\n\n| D | rule | points | relative difference |\n|---|---|---|---|\n",
    );
    let mut worst: f64 = 0.0;
    for rule in circle_rules() {
        let e = equivalence::<2, 3>(rule, &c2)?;
        worst = worst.max(e);
        let _ = writeln!(
            body,
            "| 2 | `{}` | {} | {e:.1e} |",
            rule.meta().name,
            rule.len()
        );
    }
    for rule in sphere_rules() {
        let e = equivalence::<3, 6>(rule, &c3)?;
        worst = worst.max(e);
        let _ = writeln!(
            body,
            "| 3 | `{}` | {} | {e:.1e} |",
            rule.meta().name,
            rule.len()
        );
    }
    let _ = writeln!(body, "\nLargest difference over all rules: {worst:.1e}.");
    report.sections.push(Section {
        title: "Elastic models side by side (§2–3, Table 1, Fig. 4)".into(),
        body,
    });
    Ok(())
}
