//! Report section: verification at a glance — the figures behind the tests
//! of the elasto-plastic models, each with the tolerance it must meet, as
//! computed by [`mohr_verify::evidence`] (the code `verify/tests/spec/evidence.rs`
//! asserts).

use super::{Report, ReportError, Section};
use mohr_verify::Measurement;
use mohr_verify::evidence::glance::{
    fd_cases, kuhn_tucker_cases, newton_cases, symmetry_cases, table2_cases, zero_step_cases,
};
use mohr_verify::evidence::kuhn_tucker::{DGAMMA_BASIS, PHI_BASIS};
use mohr_verify::evidence::newton::{ITERATIONS_NOTE, ORDER_BASIS, RESIDUAL_FLOOR};
use mohr_verify::evidence::table2::{BRANCH_BASIS, TABLE2_BASIS};
use mohr_verify::evidence::tangent::{
    EXACT_BASIS, FD_BASIS, LIMIT_BASIS, TRANSPOSE_BASIS, VISIBLE_BASIS,
};
use std::fmt::Write as _;

/// Relative size below which a figure is rounding (a few hundred roundings
/// of O(1) data in double precision): printed as a bound, not as digits.
const ROUNDING: f64 = 1e-13;

/// A number for a table: integers as such, values below `floor` in
/// magnitude as a bound, others to two significant digits.
fn number(x: f64, floor: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.fract() == 0.0 && x.abs() < 1e6 {
        format!("{x}")
    } else if x.abs() < floor {
        format!("\\|·\\| < {floor:e}")
    } else if (0.1..1000.0).contains(&x.abs()) {
        format!("{x:.2}")
    } else {
        format!("{x:.1e}")
    }
}

/// A tolerance as written in the "must be" parts.
fn tolerance(x: f64) -> String {
    if x == 0.0 || (0.1..1000.0).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The figure and its bound, e.g. `5.1e-11 (< 1e-6)`; a figure at rounding
/// level is shown as a bound, one decade below its tolerance where that is
/// smaller than [`ROUNDING`].
fn cell(m: &Measurement) -> String {
    let floor = if m.tolerance > 0.0 {
        ROUNDING.min(m.tolerance / 10.0)
    } else {
        ROUNDING
    };
    format!(
        "{} ({} {})",
        number(m.value, floor),
        m.bound.symbol(),
        tolerance(m.tolerance)
    )
}

fn status<'a>(ms: impl IntoIterator<Item = &'a Measurement>) -> &'static str {
    if ms.into_iter().all(Measurement::holds) {
        "holds"
    } else {
        "**fails**"
    }
}

fn bases(body: &mut String, list: &[(&str, &str)]) {
    body.push('\n');
    for (what, basis) in list {
        let _ = writeln!(body, "- {what}: {basis}.");
    }
    body.push('\n');
}

fn tangents(body: &mut String) -> Result<(), ReportError> {
    body.push_str(
        "### Algorithmic tangent against finite differences\n\n\
         The largest componentwise difference between the algorithmic tangent (the \
         linearised return map, eqs. 54–57 and 65–67) and central differences of the \
         stress, over the largest component of the tangent, at the last step of a path \
         that leaves directions elastic, sliding and open at once.\n\n\
         | case | elastic / sliding / open | error | status |\n|---|---|---|---|\n",
    );
    for c in fd_cases().map_err(|e| ReportError::section("verification", e))? {
        let [el, sl, op] = c.value.branches;
        let _ = writeln!(
            body,
            "| {} | {el} / {sl} / {op} | {} | {} |",
            c.case,
            cell(&c.value.error),
            status([&c.value.error])
        );
    }
    bases(body, &[("Tolerance", FD_BASIS)]);
    body.push_str(
        "### Symmetry under associated and non-associated flow\n\n\
         $\\lVert\\mathsf C - \\mathsf C^T\\rVert_\\infty/\\lVert\\mathsf C\\rVert_\\infty$ of the algorithmic \
         tangent and of the continuum tangent (eqs. 58, 68, derived order) at the same \
         kind of step: symmetric when the flow is associated ($\\boldsymbol\\mu = \\boldsymbol\\nu$, \
         eqs. 51, 62), visibly not when it is not ($\\mu_N = 0$, eqs. 52, 63).\n\n\
         | case | algorithmic | continuum | status |\n|---|---|---|---|\n",
    );
    for c in symmetry_cases().map_err(|e| ReportError::section("verification", e))? {
        let s = &c.value;
        let _ = writeln!(
            body,
            "| {} | {} | {} | {} |",
            c.case,
            cell(&s.algorithmic),
            cell(&s.continuum),
            status([&s.algorithmic, &s.continuum])
        );
    }
    bases(
        body,
        &[
            ("Associated", EXACT_BASIS),
            ("Non-associated", VISIBLE_BASIS),
        ],
    );
    body.push_str(
        "### Zero-step limit: the factor order of eqs. 58 and 68\n\n\
         The continuum tangent against the limit of the algorithmic one as the step \
         shrinks to zero (Richardson, $2\\mathsf A(t/2) - \\mathsf A(t)$), relative error, in the \
         derived factor order (flow on the stress side, yield normal on the strain side) \
         and in the order printed in the paper; the last column compares the printed \
         order with the transpose of the derived one. Under associated flow the two \
         orders coincide; under non-associated flow only the derived order is the limit \
         (see `docs/corrections.md`).\n\n\
         | case | derived | printed | printed vs derivedᵀ | status |\n|---|---|---|---|---|\n",
    );
    for c in zero_step_cases().map_err(|e| ReportError::section("verification", e))? {
        let z = &c.value;
        let _ = writeln!(
            body,
            "| {} | {} | {} | {} | {} |",
            c.case,
            cell(&z.derived),
            cell(&z.printed),
            cell(&z.transpose),
            status([&z.derived, &z.printed, &z.transpose])
        );
    }
    bases(
        body,
        &[
            ("Derived order (and printed, associated)", LIMIT_BASIS),
            ("Printed order, non-associated", VISIBLE_BASIS),
            ("Printed vs derivedᵀ", TRANSPOSE_BASIS),
        ],
    );
    Ok(())
}

/// Residuals as a list, those below the rounding floor as a bound.
fn residuals(r: &[f64]) -> String {
    r.iter()
        .map(|&x| {
            if x < RESIDUAL_FLOOR {
                format!("< {RESIDUAL_FLOOR:e}")
            } else {
                format!("{x:.0e}")
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn newton(body: &mut String) -> Result<(), ReportError> {
    let _ = write!(
        body,
        "### Newton's method on a plastic step\n\n\
         The material-point driver with the algorithmic tangent, Newton tolerance \
         {RESIDUAL_FLOOR:e} of the stress scale: the residuals of the first plastic step \
         whose last three residuals lie above that floor, the order they show, \
         $p = \\ln(r_k/r_{{k-1}})/\\ln(r_{{k-1}}/r_{{k-2}})$, the lowest order over all plastic \
         steps (a direction slid) and their largest number of iterations.\n\n\
         | case | plastic steps | residuals of step k | order at k | lowest order | most iterations | status |\n\
         |---|---|---|---|---|---|---|\n"
    );
    for c in newton_cases().map_err(|e| ReportError::section("verification", e))? {
        let steps = &c.value;
        let first = steps.iter().find(|s| s.order.is_some()).ok_or_else(|| {
            ReportError::section("verification", "no plastic step shows an order")
        })?;
        let orders: Vec<&Measurement> = steps.iter().filter_map(|s| s.order.as_ref()).collect();
        let lowest = orders
            .iter()
            .min_by(|a, b| a.value.total_cmp(&b.value))
            .ok_or_else(|| {
                ReportError::section("verification", "no plastic step shows an order")
            })?;
        let most = steps
            .iter()
            .map(|s| s.iterations)
            .max()
            .ok_or_else(|| ReportError::section("verification", "no plastic step"))?;
        let all = orders.iter().copied();
        let _ = writeln!(
            body,
            "| {} | {} | k = {}: {} | {} | {} | {} | {} |",
            c.case,
            steps.len(),
            first.step,
            residuals(&first.residuals),
            first
                .order
                .as_ref()
                .map_or_else(String::new, |o| number(o.value, ROUNDING)),
            cell(lowest),
            most,
            status(all)
        );
    }
    bases(
        body,
        &[("Order", ORDER_BASIS), ("Iterations", ITERATIONS_NOTE)],
    );
    Ok(())
}

fn table2(body: &mut String) -> Result<(), ReportError> {
    body.push_str(
        "### Table 2: contacts and microplanes are one model\n\n\
         Contacts on a rule's directions (`Model::assembly_on_rule`, stiffnesses \
         $k = \\frac{3V}{4Nr^2}C$, eqs. 24 vs 43) against Drucker–Prager microplanes with \
         $Y = 0$ on the same rule, stepped side by side along a path through every branch: \
         the largest relative difference of the stress and of the tangent over the steps, \
         that of the multiplier of a contact from $2r$ times that of its plane, and the \
         steps at which some direction took different branches.\n\n\
         | case | stress | tangent | γ | steps with other branches | status |\n\
         |---|---|---|---|---|---|\n",
    );
    for c in table2_cases().map_err(|e| ReportError::section("verification", e))? {
        let t = &c.value;
        let _ = writeln!(
            body,
            "| {} | {} | {} | {} | {} | {} |",
            c.case,
            cell(&t.stress),
            cell(&t.tangent),
            cell(&t.gamma),
            cell(&t.branch_mismatches),
            status([&t.stress, &t.tangent, &t.gamma, &t.branch_mismatches])
        );
    }
    bases(
        body,
        &[
            ("Stress, tangent, γ", TABLE2_BASIS),
            ("Branches", BRANCH_BASIS),
        ],
    );
    Ok(())
}

fn kuhn_tucker(body: &mut String) -> Result<(), ReportError> {
    body.push_str(
        "### Kuhn–Tucker after every step\n\n\
         Eqs. 53 and 64, after every step of a mixed path and of a compressed one: the \
         largest yield function in units of the traction scale $k_N\\lVert\\boldsymbol\\varepsilon\\rVert$ \
         ($\\Phi \\le 0$), the smallest multiplier increment ($\\Delta\\gamma \\ge 0$) and the \
         largest $|\\Phi|$ where $\\Delta\\gamma > 0$ (consistency, $\\Phi\\,\\Delta\\gamma = 0$).\n\n\
         | case | max Φ | min Δγ | max \\|Φ\\| with Δγ > 0 | status |\n|---|---|---|---|---|\n",
    );
    for c in kuhn_tucker_cases().map_err(|e| ReportError::section("verification", e))? {
        let k = &c.value;
        let _ = writeln!(
            body,
            "| {} | {} | {} | {} | {} |",
            c.case,
            cell(&k.max_phi),
            cell(&k.min_dgamma),
            cell(&k.max_active_phi),
            status([&k.max_phi, &k.min_dgamma, &k.max_active_phi])
        );
    }
    bases(body, &[("Φ", PHI_BASIS), ("Δγ", DGAMMA_BASIS)]);
    Ok(())
}

pub(super) fn add(report: &mut Report) -> Result<(), ReportError> {
    let mut body = String::from(
        "The figures behind the tests of the elasto-plastic models (§4), computed by \
         `mohr_verify::evidence` — the code `verify/tests/spec/evidence.rs` asserts against \
         the same tolerances, each test with a planted fault that shows it can fail. \
         Each cell gives the figure and, in parentheses, the bound it must meet; \
         figures at rounding level are shown as a bound. The material is that of §4.3 \
         ($E = 30000$, $\\nu = 0.2$, $\\varphi = 30°$) unless stated.\n\n",
    );
    tangents(&mut body)?;
    newton(&mut body)?;
    table2(&mut body)?;
    kuhn_tucker(&mut body)?;
    report.sections.push(Section {
        title: "Verification at a glance".into(),
        body,
    });
    Ok(())
}
