//! Report section: the elasto-plastic example of §4.3 (Figs. 9–11) —
//! stress–strain curves and the distribution over the directions of the
//! sliding multiplier γ and of the opening g, with the paper's statements
//! checked on the run (the computation is [`mohr_verify::example43`], the
//! post-processing of the paths [`mohr_core::driver::Distribution`]).

use super::plot::{Axes, Series, ValuedHemisphere, hemisphere_values_plot, line_plot, polar_plot};
use super::{Figure, Report, ReportError, Section};
use mohr_core::driver::Measure;
use mohr_core::tensor::mandel::from_mandel;
use mohr_verify::example43::{
    ANGLE_TOLERANCE, AXIAL_STRAIN, Case, Example43, FINE_RULE, FRICTION, GROWTH_MARGIN, POISSON,
    Problem, RULE, SHEAR_STRAIN, STEPS, YOUNG,
};
use mohr_verify::markdown::{table2_markdown, table2_markdown_dim};
use std::fmt::Write as _;

/// Relative size below which a computed value is rounding (sums of a few
/// hundred terms of size one in double precision: $\sim 10^{-14}$ at most).
const ROUNDING: f64 = 1e-12;

/// Half-width of the band around the loading plane shown in the polar plots, degrees.
pub(super) const BAND: f64 = 6.0;

/// Tensor component `a` (Mandel order 11, 22, 33, 23, 13, 12) of the strain
/// or stress of every step, from the origin.
pub(super) fn curve(case: &Case, x: (bool, usize, f64), y: (bool, usize)) -> Vec<(f64, f64)> {
    let pick = |r: &mohr_core::driver::Record<6>, stress: bool, a: usize| {
        from_mandel::<3, 6>(a, if stress { r.stress[a] } else { r.strain[a] })
    };
    std::iter::once((0.0, 0.0))
        .chain(
            case.history
                .records
                .iter()
                .map(|r| (x.2 * pick(r, x.0, x.1), pick(r, y.0, y.1))),
        )
        .collect()
}

/// Largest deviation of the stress history from proportional loading,
/// $\max_k\lVert\boldsymbol\sigma_k - \tfrac{k}{n}\boldsymbol\sigma_n\rVert/\lVert\boldsymbol\sigma_n\rVert$.
fn non_proportionality(case: &Case) -> f64 {
    let recs = &case.history.records;
    let Some(last) = recs.last() else {
        return 0.0;
    };
    let n = recs.len() as f64;
    recs.iter()
        .enumerate()
        .map(|(k, r)| (r.stress - last.stress * ((k + 1) as f64 / n)).norm() / last.stress.norm())
        .fold(0.0, f64::max)
}

fn nu_label(nu: f64) -> String {
    format!("ν = {nu}")
}

fn curves(ex: &Example43) -> Result<Vec<Figure>, ReportError> {
    let mut uni = Vec::new();
    for c in ex.cases(Problem::UniaxialCompression) {
        uni.push(Series {
            label: format!("σ11, {}", nu_label(c.nu)),
            points: curve(c, (false, 0, 1.0), (true, 0)),
        });
    }
    let mut shear = Vec::new();
    for c in ex.cases(Problem::SimpleShear) {
        shear.push(Series {
            label: format!("σ12, {}", nu_label(c.nu)),
            points: curve(c, (false, 5, 2.0), (true, 5)),
        });
        shear.push(Series {
            label: format!("σ11 = σ22, {}", nu_label(c.nu)),
            points: curve(c, (false, 5, 2.0), (true, 0)),
        });
    }
    Ok(vec![
        Figure {
            name: "fig43-uniaxial-curves.svg".into(),
            svg: line_plot(
                &Axes {
                    title: "Plane-strain uniaxial compression (σ22 = 0)".into(),
                    x_label: "axial strain ε11".into(),
                    y_label: "axial stress σ11 [N/mm²]".into(),
                    log: false,
                },
                &uni,
            )
            .map_err(|e| ReportError::section("example43", e))?,
        },
        Figure {
            name: "fig43-shear-curves.svg".into(),
            svg: line_plot(
                &Axes {
                    title: "Confined simple shear (normal strains held)".into(),
                    x_label: "shear strain 2ε12".into(),
                    y_label: "stress [N/mm²]".into(),
                    log: false,
                },
                &shear,
            )
            .map_err(|e| ReportError::section("example43", e))?,
        },
    ])
}

pub(super) fn slug(p: Problem) -> &'static str {
    match p {
        Problem::UniaxialCompression => "uniaxial",
        Problem::SimpleShear => "shear",
    }
}

fn distributions(ex: &Example43) -> Result<Vec<Figure>, ReportError> {
    let mut figures = Vec::new();
    for problem in Problem::ALL {
        for measure in [Measure::Sliding, Measure::Opening] {
            let series: Vec<Series> = ex
                .cases(problem)
                .map(|c| Series {
                    label: nu_label(c.nu),
                    points: c.distribution.in_plane(measure, BAND),
                })
                .collect();
            let short = if measure == Measure::Sliding {
                "sliding"
            } else {
                "opening"
            };
            figures.push(Figure {
                name: format!("fig43-{}-polar-{short}.svg", slug(problem)),
                svg: polar_plot(
                    &format!(
                        "{}: {} vs in-plane angle of n (|n3| ≤ sin {BAND}°)",
                        problem.name(),
                        measure.label()
                    ),
                    &series,
                )
                .map_err(|e| ReportError::section("example43", e))?,
            });
        }
        let Some(c) = ex.cases(problem).last() else {
            continue;
        };
        let panel = |m: Measure| ValuedHemisphere {
            title: format!("{}, {}", m.label(), nu_label(c.nu)),
            points: (0..c.distribution.directions.len())
                .map(|i| (c.distribution.directions[i], c.distribution.value(m, i)))
                .collect(),
        };
        figures.push(Figure {
            name: format!("fig43-{}-sphere.svg", slug(problem)),
            svg: hemisphere_values_plot(
                &format!(
                    "{}: equal-area view of the hemisphere (rim = loading plane x1x2)",
                    problem.name()
                ),
                &[panel(Measure::Sliding), panel(Measure::Opening)],
            )
            .map_err(|e| ReportError::section("example43", e))?,
        });
    }
    Ok(figures)
}

/// The three per-ν values, formatted and comma separated.
fn per_nu(values: &[f64; 3], fmt: impl Fn(f64) -> String) -> String {
    values
        .iter()
        .map(|&x| fmt(x))
        .collect::<Vec<_>>()
        .join(", ")
}

fn yes(b: bool) -> &'static str {
    if b { "holds" } else { "**fails**" }
}

fn statements(ex: &Example43, body: &mut String) {
    body.push_str(
        "\n### The paper's statements, checked\n\n\
         Location: the direction where the measure is largest lies within \
         ",
    );
    let _ = write!(
        body,
        "{ANGLE_TOLERANCE}° of the stated angle to the loading axis $x_1$ (90° in compression, \
         45° in shear; half the ≈9° spacing of the rule's in-plane directions), for every ν. \
         Growth: the mean over the sphere $\\sum_c w_c m_c$ grows with ν (by more than \
         {GROWTH_MARGIN:e}, relative). Angles are $\\arccos|\\mathbf n\\cdot\\mathbf e_1|$ of the \
         peak direction; values at ν = {}, {}, {}.\n\n\
         | problem | measure | peak angle to $x_1$ | peak value | mean | location | growth with ν |\n\
         |---|---|---|---|---|---|---|\n",
        POISSON[0], POISSON[1], POISSON[2]
    );
    for problem in Problem::ALL {
        for measure in Measure::ALL {
            let v = ex.verdict(problem, measure);
            let f = |a: &[f64; 3]| per_nu(a, |x| format!("{x:.3e}"));
            let angles = per_nu(&v.peak_angles, |x| format!("{x:.1}°"));
            let _ = writeln!(
                body,
                "| {} | {} | {angles} | {} | {} | {} | {} |",
                problem.name(),
                measure.label(),
                f(&v.peaks),
                f(&v.means),
                yes(v.location_holds),
                yes(v.growth_holds)
            );
        }
    }
}

fn principal(ex: &Example43, body: &mut String) {
    body.push_str(
        "\n**Why.** The directions the paper names are the principal directions of \
         tensile strain: $\\mathbf e_2$ in uniaxial compression (the lateral expansion), \
         $(\\mathbf e_1 + \\mathbf e_2)/\\sqrt2$ in simple shear. On a principal direction the \
         strain vector $\\boldsymbol\\varepsilon\\cdot\\mathbf n$ is parallel to $\\mathbf n$, so the \
         tangential strain $\\boldsymbol\\varepsilon_T$ (eq. 29) vanishes and nothing can slide; \
         with $Y = 0$ the tensile normal strain leaves no traction on the cone, and the plane \
         opens. Computed at the end of each run:\n\n\
         | problem | ν | direction | $\\varepsilon_N$ | $\\lVert\\boldsymbol\\varepsilon_T\\rVert$ | γ | opening g |\n\
         |---|---|---|---|---|---|---|\n",
    );
    let s = std::f64::consts::FRAC_1_SQRT_2;
    for c in &ex.cases {
        let (n, label) = match c.problem {
            Problem::UniaxialCompression => ([0.0, 1.0, 0.0], "e2"),
            Problem::SimpleShear => ([s, s, 0.0], "(e1+e2)/√2"),
        };
        let (e_n, e_t) = c.history.strain_split(&n);
        let (g, o) = c.distribution.find(&n).map_or((f64::NAN, f64::NAN), |i| {
            (c.distribution.gamma[i], c.distribution.opening[i])
        });
        // Rounding-level values are shown as a bound, so that the report does not
        // change with the order of floating-point operations.
        let tiny = |x: f64| {
            if x.abs() <= ROUNDING * e_n {
                format!("< {ROUNDING:e}·ε_N")
            } else {
                format!("{x:.3e}")
            }
        };
        let (e_t, g) = (tiny(e_t), tiny(g));
        let _ = writeln!(
            body,
            "| {} | {} | {label} | {e_n:.3e} | {e_t} | {g} | {o:.3e} |",
            c.problem.name(),
            c.nu
        );
    }
    body.push_str(
        "\nSliding is largest where the tangential strain is large *and* the plane is \
         not held by friction: in compression on planes inclined to the load, in shear \
         on the planes of the shear itself (normals along $x_1$ and $x_2$), where \
         $\\boldsymbol\\varepsilon\\cdot\\mathbf n$ is purely tangential. The paper's closed-form \
         multiplier $\\Delta\\gamma = \\Phi^{tr}/h$ (eqs. 65–66), applied on a plane in tension \
         without an opening policy, returns by tangential flow alone and so books the \
         tension as sliding, $\\tan\\varphi\\,C_N\\varepsilon_N/C_T$ on top of \
         $\\lVert\\boldsymbol\\varepsilon_T\\rVert$ — largest exactly on the principal tension \
         directions and growing with ν through $C_N/C_T = (1+\\nu)/(1-4\\nu)$, at the \
         price of reversing the tangential traction, which the apex policy forbids. \
         In mohr that part is the opening g.\n",
    );
}

/// The same statistics on [`FINE_RULE`]: is [`RULE`] fine enough?
fn rule_check(ex: &Example43, body: &mut String) -> Result<(), ReportError> {
    let fine = Example43::run_on(FINE_RULE).map_err(|e| ReportError::section("example43", e))?;
    let _ = write!(
        body,
        "\nIs `{RULE}` fine enough? The same runs on `{FINE_RULE}` ({} directions): largest \
         relative change of a mean, and the peak angles there (the verdicts on the fine rule \
         in the last column).\n\n\
         | problem | measure | max rel. change of the mean | peak angles on `{FINE_RULE}` | verdicts (location, growth) |\n\
         |---|---|---|---|---|\n",
        fine.cases
            .first()
            .map_or(0, |c| c.distribution.directions.len())
    );
    for problem in Problem::ALL {
        for measure in Measure::ALL {
            let (a, b) = (ex.verdict(problem, measure), fine.verdict(problem, measure));
            let change = (0..3)
                .map(|k| (a.means[k] - b.means[k]).abs() / b.means[k].abs())
                .fold(0.0, f64::max);
            let angles = per_nu(&b.peak_angles, |x| format!("{x:.1}°"));
            let _ = writeln!(
                body,
                "| {} | {} | {change:.1e} | {angles} | {}, {} |",
                problem.name(),
                measure.label(),
                yes(b.location_holds),
                yes(b.growth_holds)
            );
        }
    }
    Ok(())
}

/// The outcome in words, from the verdicts.
fn summary(ex: &Example43, body: &mut String) {
    body.push_str("\nIn short (from the table above):\n\n");
    for problem in Problem::ALL {
        let list = |pick: &dyn Fn(&mohr_verify::example43::Verdict) -> bool, want: bool| {
            let names: Vec<&str> = Measure::ALL
                .iter()
                .filter(|&&m| pick(&ex.verdict(problem, m)) == want)
                .map(|m| m.label())
                .collect();
            if names.is_empty() {
                "none".to_string()
            } else {
                names.join(", ")
            }
        };
        let _ = writeln!(
            body,
            "- {}: the location statement holds for {} and fails for {}; growth with ν holds for {} and fails for {}.",
            problem.name(),
            list(&|v| v.location_holds, true),
            list(&|v| v.location_holds, false),
            list(&|v| v.growth_holds, true),
            list(&|v| v.growth_holds, false),
        );
    }
}

/// Table 2 as derived by mohr-verify, for spheres and discs.
fn table2(body: &mut String) {
    body.push_str(
        "\n### Table 2, derived\n\n\
         The two elasto-plastic models (§4.1–4.2) side by side, derived in exact rational \
         arithmetic by mohr-verify (`mohr_verify::Table2::derive`; the rows checked at states by \
         `mohr_verify::table2::StateCheck`, one code path for both columns, in rationals and in \
         `f64`). The step-by-step agreement of mohr-core's two models is measured under \
         Verification at a glance. **Spheres, $D = 3$:**\n\n",
    );
    body.push_str(&table2_markdown());
    body.push_str("\n**Discs, $D = 2$** ($V$ is the area):\n\n");
    body.push_str(&table2_markdown_dim(2));
}

pub(super) fn add(report: &mut Report) -> Result<(), ReportError> {
    let ex = Example43::run().map_err(|e| ReportError::section("example43", e))?;
    let mut body = String::new();
    let _ = write!(
        body,
        "Microplane Drucker–Prager plasticity (eqs. 59–68) with the paper's parameters: \
         $E = {YOUNG}$ N/mm², $\\varphi = {FRICTION}°$, $Y = 0$, non-associated flow \
         $\\mu_N = 0$, $\\boldsymbol\\mu_T = \\boldsymbol\\nu_T$; three Poisson ratios inside the \
         N–T range $-1 \\le \\nu \\le 1/4$ (eq. 42). Plane strain with 3-D microplanes: \
         $\\varepsilon_{{33}} = \\varepsilon_{{13}} = \\varepsilon_{{23}} = 0$, rule `{RULE}` \
         ({} directions, antipodal half), driven by Newton's method with the consistent \
         tangent in {STEPS} steps. Uniaxial compression: $\\varepsilon_{{11}}$ to \
         {AXIAL_STRAIN:e}, $\\sigma_{{22}} = \\sigma_{{12}} = 0$. Simple shear: \
         $2\\varepsilon_{{12}}$ to {SHEAR_STRAIN:e} with all normal strains held (the \
         lateral confinement of Fig. 9). Planes in tension open (zero traction, opening \
         $g$ recorded), see `mohr_core::plasticity::kernel`.\n\n\
         | ν | $C_N$ [N/mm²] | $C_T$ [N/mm²] | final σ11 (compression) | final σ12, σ11 (shear) | sliding / open fraction (compression) | sliding / open fraction (shear) |\n\
         |---|---|---|---|---|---|---|\n",
        ex.cases
            .first()
            .map_or(0, |c| c.distribution.directions.len())
    );
    let mut worst: f64 = 0.0;
    for (k, nu) in POISSON.iter().enumerate() {
        let u = &ex.cases[k];
        let s = &ex.cases[POISSON.len() + k];
        let (ul, sl) = (u.history.records.last(), s.history.records.last());
        let (Some(ul), Some(sl)) = (ul, sl) else {
            return Err(ReportError::section("example43", "a run has no steps"));
        };
        worst = worst
            .max(non_proportionality(u))
            .max(non_proportionality(s));
        let _ = writeln!(
            body,
            "| {nu} | {:.0} | {:.0} | {:.2} | {:.2}, {:.2} | {:.3} / {:.3} | {:.3} / {:.3} |",
            u.moduli.c_n,
            u.moduli.c_t,
            from_mandel::<3, 6>(0, ul.stress[0]),
            from_mandel::<3, 6>(5, sl.stress[5]),
            from_mandel::<3, 6>(0, sl.stress[0]),
            ul.sliding,
            ul.open,
            sl.sliding,
            sl.open
        );
    }
    let worst = if worst <= ROUNDING {
        format!("below {ROUNDING:e}")
    } else {
        format!("{worst:.1e}")
    };
    let _ = write!(
        body,
        "\nWith $Y = 0$ the cone has its apex at the origin and the model is positively \
         homogeneous of degree one: on a proportional path every state scales with the \
         load, so the curves are straight and the load magnitudes above only scale γ and \
         g. Largest deviation of the computed stresses from proportionality: {worst}. \
         The normal stresses in shear are the Reynolds effect of the confinement: the \
         planes that open stop carrying their tension.\n\n\
         ![uniaxial compression](fig43-uniaxial-curves.svg)\n\n\
         ![simple shear](fig43-shear-curves.svg)\n\n\
         Distributions over the directions at the end of each path (γ and g are strains \
         of the direction, γ the tangential slip, g the normal opening). Polar plots: \
         directions within {BAND}° of the loading plane, at their in-plane angle from $x_1$; \
         sphere views: all directions, equal-area projection of the hemisphere about $x_3$, \
         ν = {}.\n\n",
        POISSON[2]
    );
    for problem in Problem::ALL {
        let s = slug(problem);
        let _ = write!(
            body,
            "![{0} sliding](fig43-{s}-polar-sliding.svg)\n\n\
             ![{0} opening](fig43-{s}-polar-opening.svg)\n\n\
             ![{0} sphere](fig43-{s}-sphere.svg)\n\n",
            problem.name()
        );
    }
    statements(&ex, &mut body);
    rule_check(&ex, &mut body)?;
    principal(&ex, &mut body);
    summary(&ex, &mut body);
    table2(&mut body);
    report.sections.push(Section {
        title: "Elasto-plastic example (§4.3, Figs. 9–11)".into(),
        body,
    });
    report.figures.extend(curves(&ex)?);
    report.figures.extend(distributions(&ex)?);
    Ok(())
}
