//! Report section: the certified quadrature rules of mohr-quadrature — the
//! registry table, the error of $\langle\mathbf N\otimes\mathbf N\rangle$ and of the
//! elastic microplane tensor (eq. 47) against the number of directions, the
//! 21-direction sets of the paper's Fig. 8, and the findings on the 37- and
//! 61-direction rules, every number computed from the registry.
//!
//! The table rows are shared with `mohr rules`; the per-degree certificate is
//! mohr-quadrature's [`Certificate`], the one the test suite decides with.

use super::plot::{self, Axes, Hemisphere, Series};
use super::{Figure, Report, ReportError, Section};
use mohr_core::tensor::fabric::projection_means;
use mohr_core::tensor::mandel::from_tensor4;
use mohr_core::{Dim, Isotropic, MandelDim, MandelMatrix, NormalTangential, Tensor4, Vector};
use mohr_quadrature::certificate::{Certificate, EXACT, INEXACT};
use mohr_quadrature::{
    QuadratureError, Rule, RuleInfo, circle_rules, circle_table, sphere, sphere_table,
};
use mohr_verify::decimal::round_significant;
use mohr_verify::{mean_nn, mean_tt, sphere_moment};
use std::borrow::Cow;
use std::fmt::Write as _;

/// The columns of the registry table.
pub(crate) const REGISTRY_COLUMNS: [&str; 6] = [
    "name",
    "directions",
    "points",
    "degree",
    "min weight",
    "positive",
];

/// The registry table as text cells, in [`REGISTRY_COLUMNS`] order (`-` for
/// a rule without directions or degree).
pub(crate) fn registry_rows(table: &[RuleInfo]) -> Vec<[String; 6]> {
    let or_dash = |v: Option<String>| v.unwrap_or_else(|| "-".into());
    table
        .iter()
        .map(|r| {
            [
                r.name.clone(),
                or_dash(r.directions.map(|d| d.to_string())),
                r.points.to_string(),
                or_dash(r.degree.map(|d| d.to_string())),
                format!("{:.4e}", r.min_weight),
                if r.positive { "yes" } else { "no" }.into(),
            ]
        })
        .collect()
}

/// The exact $\langle\mathbf N\otimes\mathbf N\rangle$ and the analytic elastic tensor
/// $D\langle C_N\mathbf N\otimes\mathbf N + C_T\mathbf T^T\cdot\mathbf T\rangle$ (eqs. 7, 47) in
/// Mandel form, from the exact layer, and the moduli $(C_N, C_T)$.
struct Reference<const M: usize> {
    nn: MandelMatrix<M>,
    elastic: MandelMatrix<M>,
    moduli: NormalTangential,
}

/// $E = 1$, $\nu = 0.2$ (the paper's examples use $\nu = 0.2$).
const YOUNG: f64 = 1.0;
const POISSON: f64 = 0.2;

fn reference<const D: usize, const M: usize>() -> Result<Reference<M>, ReportError>
where
    Dim<D>: MandelDim<M>,
{
    let mandel = |t: Vec<f64>| {
        let c = Tensor4::<D>::from_fn(|i, j, k, l| t[((i * D + j) * D + k) * D + l]);
        from_tensor4::<D, M>(&c)
    };
    let nn = mandel(
        mean_nn(D)
            .map_err(|e| ReportError::section("quadrature", e))?
            .to_f64(),
    );
    let tt = mandel(
        mean_tt(D)
            .map_err(|e| ReportError::section("quadrature", e))?
            .to_f64(),
    );
    let iso = Isotropic::from_young_poisson(YOUNG, POISSON)
        .map_err(|e| ReportError::section("quadrature", e))?;
    let moduli = NormalTangential::from_isotropic(&iso)
        .map_err(|e| ReportError::section("quadrature", e))?;
    Ok(Reference {
        nn,
        elastic: microplane_tensor::<D, M>(&moduli, &nn, &tt),
        moduli,
    })
}

/// $\mathcal C = D\sum_c w_c\,[C_N\mathbf N_c\otimes\mathbf N_c + C_T\mathbf T_c^T\cdot\mathbf T_c]$ (eq. 47)
/// from the two means.
fn microplane_tensor<const D: usize, const M: usize>(
    moduli: &NormalTangential,
    nn: &MandelMatrix<M>,
    tt: &MandelMatrix<M>,
) -> MandelMatrix<M> {
    (nn * moduli.c_n + tt * moduli.c_t) * D as f64
}

/// Relative Frobenius distances of a rule's $\langle\mathbf N\otimes\mathbf N\rangle$ and
/// $\mathcal C$ from the reference, and the number of integrand evaluations
/// for an even integrand (directions of an antipodal rule, else points).
fn errors<const D: usize, const M: usize>(
    rule: &Rule<D>,
    reference: &Reference<M>,
) -> (f64, f64, f64)
where
    Dim<D>: MandelDim<M>,
{
    let (nn, tt) = projection_means::<D, M>(rule.iter().map(|(n, w)| (Vector::<D>::from(*n), w)));
    let elastic = microplane_tensor::<D, M>(&reference.moduli, &nn, &tt);
    let rel = |a: MandelMatrix<M>, b: &MandelMatrix<M>| (a - b).norm() / b.norm();
    let evaluations = rule.directions().map_or(rule.len(), Rule::len);
    (
        evaluations as f64,
        rel(nn, &reference.nn),
        rel(elastic, &reference.elastic),
    )
}

/// Errors below this (rounding, or exact zeros) are drawn at it on the log axes.
const FLOOR: f64 = 1e-17;
/// Sizes of the generated families, and the Monte Carlo seed.
const SIZES: [usize; 9] = [10, 30, 100, 300, 1000, 3000, 10_000, 30_000, 100_000];
const SEED: u64 = 7;

/// The two convergence series (⟨N⊗N⟩, 𝒞) of each family.
fn convergence() -> Result<(Vec<Series>, Vec<Series>), ReportError> {
    let (r3, r2) = (reference::<3, 6>()?, reference::<2, 3>()?);
    // The analytic D = 3 tensor is eq. 41's isotropic one: a check of the exact layer.
    let iso = Isotropic::from_young_poisson(YOUNG, POISSON)
        .map_err(|e| ReportError::section("quadrature", e))?;
    let analytic = iso.mandel::<3, 6>();
    let distance = (r3.elastic - analytic).norm() / analytic.norm();
    if distance > 1e-15 {
        return Err(ReportError::section(
            "quadrature",
            format!(
                "D⟨C_N N⊗N + C_T TᵀT⟩ is {distance:e} from the isotropic tensor of E = 1, ν = 0.2"
            ),
        ));
    }
    type Rules = Vec<Result<Cow<'static, Rule<3>>, QuadratureError>>;
    let sphere_family = |family: &str| -> Rules {
        sphere_table()
            .into_iter()
            .filter(|r| r.family == family && !r.name.ends_with(":as_published"))
            .map(|r| sphere(&r.name))
            .collect()
    };
    let generated =
        |rule: &dyn Fn(usize) -> Result<Cow<'static, Rule<3>>, QuadratureError>| -> Rules {
            SIZES.iter().map(|&n| rule(n)).collect()
        };
    let families: Vec<(String, Rules)> = vec![
        ("lebedev".into(), sphere_family("lebedev")),
        ("bazant-oh".into(), sphere_family("bazant-oh")),
        ("icosahedral".into(), sphere_family("icosahedral")),
        (
            "icosahedral:61:as_published".into(),
            vec![sphere("icosahedral:61:as_published")],
        ),
        (
            "fibonacci".into(),
            generated(&|n| sphere(&format!("fibonacci:{n}"))),
        ),
        (
            format!("montecarlo, seed {SEED}"),
            generated(&|n| Rule::<3>::monte_carlo(n, SEED).map(Cow::Owned)),
        ),
    ];
    let (mut nn_series, mut c_series) = (Vec::new(), Vec::new());
    let mut push = |label: String, rows: Vec<(f64, f64, f64)>| {
        let floor = |y: f64| y.max(FLOOR);
        nn_series.push(Series {
            label: label.clone(),
            points: rows.iter().map(|&(x, nn, _)| (x, floor(nn))).collect(),
        });
        c_series.push(Series {
            label,
            points: rows.iter().map(|&(x, _, c)| (x, floor(c))).collect(),
        });
    };
    for (label, rules) in families {
        let mut rows = Vec::new();
        for rule in rules {
            rows.push(errors::<3, 6>(
                &*rule.map_err(|e| ReportError::section("quadrature", e))?,
                &r3,
            ));
        }
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        push(format!("{label} (S²)"), rows);
    }
    let rows = circle_rules()
        .iter()
        .map(|r| errors::<2, 3>(r, &r2))
        .collect();
    push("circle (S¹)".into(), rows);
    Ok((nn_series, c_series))
}

fn markdown_table(body: &mut String, title: &str, table: &[RuleInfo]) {
    let _ = writeln!(body, "**{title}**\n");
    let _ = writeln!(body, "| {} |", REGISTRY_COLUMNS.join(" | "));
    let _ = writeln!(body, "|{}", "---|".repeat(REGISTRY_COLUMNS.len()));
    for row in registry_rows(table) {
        let _ = writeln!(body, "| `{}` | {} |", row[0], row[1..].join(" | "));
    }
    body.push('\n');
}

/// The 37- and 61-direction findings, from the metadata and the errors $e_l$.
fn findings(body: &mut String) -> Result<(), ReportError> {
    let b37 = sphere("bazant-oh:37").map_err(|e| ReportError::section("quadrature", e))?;
    let c37 = Certificate::sphere(&b37);
    let p = c37
        .claimed
        .ok_or_else(|| ReportError::section("quadrature", "bazant-oh:37 has no degree"))?
        as usize;
    let moment = sphere_moment(&[12, 0, 0]).map_err(|e| ReportError::section("quadrature", e))?;
    let exact12: f64 = round_significant(&moment, 17)
        .parse()
        .map_err(|e| ReportError::section("quadrature", e))?;
    let x12 = (b37.integrate(|n| n[0].powi(12)) - exact12).abs();
    let _ = writeln!(
        body,
        "**The 37-direction rule.** `bazant-oh:37` is often labelled degree 13. Its certified \
         degree is {p}: $e_l \\le {}$ for $l \\le {p}$ (largest ${}$), but $e_{{{}}} = {}$. \
         Odd $e_l$ vanish for any antipodal rule, so degree 13 would need $e_{{12}} = 0$. \
         The rule does integrate $\\langle x^{{12}}\\rangle$ (error ${}$), which a monomial \
         test along the axes sees; the other degree-12 harmonics it misses.\n",
        tex(EXACT),
        tex(max_exact(&c37)?),
        p + 1,
        tex(c37.errors[p + 1]),
        tex(x12),
    );
    let published =
        sphere("icosahedral:61:as_published").map_err(|e| ReportError::section("quadrature", e))?;
    let resolved = sphere("icosahedral:61").map_err(|e| ReportError::section("quadrature", e))?;
    let (cp, cr) = (
        Certificate::sphere(&published),
        Certificate::sphere(&resolved),
    );
    let pp = cp
        .claimed
        .ok_or_else(|| ReportError::section("quadrature", "no degree"))? as usize;
    let pr = cr
        .claimed
        .ok_or_else(|| ReportError::section("quadrature", "no degree"))? as usize;
    let r3 = reference::<3, 6>()?;
    let _ = writeln!(
        body,
        "**The 61-direction rule.** With the weights printed in common FE codes \
         (`icosahedral:61:as_published`) the rule has degree {pp} only: $e_{{{}}} = {}$, \
         and its weights sum to one within ${}$. Re-solved on the same {} points \
         (`icosahedral:61`), all weights stay positive (smallest {:.5}, against {:.5} \
         published) and the degree is {pr}: $e_l \\le {}$ for $l \\le {pr}$, \
         $e_{{{}}} = {}$. The elastic tensor (eq. 47, degree 4) is off by ${}$ with the \
         published weights, their mass defect, and by ${}$ re-solved.\n",
        pp + 1,
        tex(cp.errors[pp + 1]),
        tex(cp.errors[0]),
        resolved.len(),
        resolved.min_weight(),
        published.min_weight(),
        tex(max_exact(&cr)?),
        pr + 1,
        tex(cr.errors[pr + 1]),
        tex(errors::<3, 6>(&published, &r3).2),
        tex(errors::<3, 6>(&resolved, &r3).2),
    );
    Ok(())
}

/// `x` in KaTeX with three significant digits: `1.59`, `6.47\cdot10^{-16}`.
fn tex(x: f64) -> String {
    let s = format!("{x:.2e}");
    match s.split_once('e') {
        Some((m, "0")) => m.to_string(),
        Some(("1.00", e)) => format!("10^{{{e}}}"),
        Some((m, e)) => format!("{m}\\cdot10^{{{e}}}"),
        None => s,
    }
}

/// $\max_{1\le l\le p} e_l$ of the claimed degree $p$.
fn max_exact(c: &Certificate) -> Result<f64, ReportError> {
    c.max_exact_error()
        .ok_or_else(|| ReportError::section("quadrature", format!("{} has no degree", c.name)))
}

/// The 21-direction rules on the upper hemisphere (the paper's Fig. 8).
fn fig8() -> Result<String, ReportError> {
    let mut panels = Vec::new();
    for name in ["bazant-oh:21", "icosahedral:21"] {
        let rule = sphere(name).map_err(|e| ReportError::section("quadrature", e))?;
        panels.push(Hemisphere {
            title: format!("{name} ({} directions)", rule.len() / 2),
            points: rule.points().to_vec(),
        });
    }
    plot::hemisphere_plot(
        "The 21-direction rules: Lambert equal-area view from +z",
        &panels,
    )
    .map_err(|e| ReportError::section("quadrature", e))
}

pub(super) fn add(report: &mut Report) -> Result<(), ReportError> {
    let mut body = format!(
        "Every rule of mohr-quadrature stores unit points and weights summing to one; its \
         degree $p$ is certified by the test suite with real orthonormal spherical harmonics \
         (Fourier modes on $S^1$): $e_l \\le {}$ for $1 \\le l \\le p$ and \
         $e_{{p+1}} > {}$, where $e_l$ is the norm of the rule's error on the degree-$l$ \
         harmonics (`mohr rules check NAME` prints them). Antipodal rules integrate the even \
         microplane integrands with half their points, the directions.\n\n",
        tex(EXACT),
        tex(INEXACT),
    );
    markdown_table(&mut body, "Rules on the sphere S²", &sphere_table());
    markdown_table(&mut body, "Rules on the circle S¹", &circle_table());
    let (nn, elastic) = convergence()?;
    let x_label = "directions (integrand evaluations)";
    let nn_svg = plot::line_plot(
        &Axes {
            title: "Error of ⟨N⊗N⟩ (eq. 7a)".into(),
            x_label: x_label.into(),
            y_label: "relative Frobenius error".into(),
            log: true,
        },
        &nn,
    )
    .map_err(|e| ReportError::section("quadrature", e))?;
    let c_svg = plot::line_plot(
        &Axes {
            title: "Error of the elastic microplane tensor (eq. 47), E = 1, ν = 0.2".into(),
            x_label: x_label.into(),
            y_label: "relative Frobenius error".into(),
            log: true,
        },
        &elastic,
    )
    .map_err(|e| ReportError::section("quadrature", e))?;
    let _ = writeln!(
        body,
        "Convergence with the number of directions: the relative Frobenius distance of \
         mohr-core's Mandel $\\langle\\mathbf N\\otimes\\mathbf N\\rangle$ from the exact value \
         (mohr-verify), and of $\\mathcal C = D\\sum_c w_c[C_N\\mathbf N_c\\otimes\\mathbf N_c + \
         C_T\\mathbf T_c^T\\cdot\\mathbf T_c]$ (eq. 47, $C_N$, $C_T$ of eq. 43 for $E = 1$, \
         $\\nu = 0.2$) from the analytic tensor. Directions are the antipodal pairs of an \
         antipodal rule and the points otherwise (Fibonacci, Monte Carlo with seed {SEED}). \
         Rules of degree $\\ge 4$ reach rounding; errors below {FLOOR:.0e} are drawn at \
         {FLOOR:.0e}. Monte Carlo falls as $N^{{-1/2}}$.\n\n\
         ![error of N⊗N](quadrature-nn-error.svg)\n\n\
         ![error of the elastic tensor](quadrature-elastic-error.svg)\n"
    );
    findings(&mut body)?;
    body.push_str(
        "The paper's Fig. 8: the 21-direction rules, each direction drawn where it meets the \
         upper hemisphere (a direction on the equator at both ends), in the Lambert \
         azimuthal equal-area projection about $+z$; the circle is the equator.\n\n\
         ![Fig. 8](fig8-directions.svg)\n",
    );
    report.figures.push(Figure {
        name: "quadrature-nn-error.svg".into(),
        svg: nn_svg,
    });
    report.figures.push(Figure {
        name: "quadrature-elastic-error.svg".into(),
        svg: c_svg,
    });
    report.figures.push(Figure {
        name: "fig8-directions.svg".into(),
        svg: fig8()?,
    });
    report.sections.push(Section {
        title: "Quadrature rules".into(),
        body,
    });
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_typeset_with_three_digits() {
        assert_eq!(tex(1.588), "1.59");
        assert_eq!(tex(1e-14), "10^{-14}");
        assert_eq!(tex(6.47e-16), "6.47\\cdot10^{-16}");
    }
}
