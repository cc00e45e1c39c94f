//! Table 1 of the paper rendered as Markdown with KaTeX, every coefficient produced
//! by the derivation of [`crate::table1`](mod@crate::table1) (only the structure of the formulas is text).

use mohr_core::plasticity::Flow;
use num_rational::BigRational;
use num_traits::One;

use crate::ExactError;
use crate::engineering::PerE;
use crate::ratio::Ratio;
use crate::symbolic::{LinearForm, Monomial, latex_rational};
use crate::table1::{
    Model, ModelForms, granular_mapped, granular_weight, inverse, inverse_per_e, mapping_factor,
    microplane_weight, model_engineering, model_forms, nu_range,
};
use crate::table2::{Factor, Identity, ROUNDING_TOLERANCE, Row, StateCheck, Table2};

/// Everything Table 1 states, derived exactly in dimension $D$ (see [`crate::table1`](mod@crate::table1)).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Table1 {
    /// The dimension $D$.
    pub dim: usize,
    /// The assembly: $\mathcal C$, $\lambda$, $\mu$ in $(k_N, k_T)$ (eqs. 21–22).
    pub granular: ModelForms,
    /// The microplane model: $\mathcal C$, $\lambda$, $\mu$ in $(C_N, C_T)$ (eqs. 40–41).
    pub microplane: ModelForms,
    /// $(f, m)$ with $k = f\,m\,C$ (eqs. 24 vs 43).
    pub factor: (BigRational, Monomial),
    /// Whether the granular forms with $k = f\,m\,C$ substituted equal the microplane forms exactly.
    pub equivalent: bool,
    /// $(k_N, k_T)$ in $(\mu, \lambda)$ (eq. 24).
    pub granular_inverse: [LinearForm; 2],
    /// $(C_N, C_T)$ in $(\mu, \lambda)$ (eq. 43).
    pub microplane_inverse: [LinearForm; 2],
    /// $(E, \nu)$ of the assembly (eq. 23).
    pub granular_engineering: (Ratio, Ratio),
    /// $(E, \nu)$ of the microplane model (eq. 42).
    pub microplane_engineering: (Ratio, Ratio),
    /// The admissible $\nu$ with non-negative stiffnesses, (lower, upper) (below eqs. 23, 42).
    pub nu_range: (BigRational, BigRational),
    /// $(k_N, k_T)$ in $(E, \nu)$ (eq. 25).
    pub granular_per_e: [PerE; 2],
    /// $(C_N, C_T)$ in $(E, \nu)$ (eq. 44).
    pub microplane_per_e: [PerE; 2],
}

impl Table1 {
    /// Derives [`Table1`] in dimension `dim` (2 or 3; eqs. 16–25 and 38–44).
    ///
    /// # Errors
    /// As [`model_forms`] (e.g. [`ExactError::UnsupportedDim`] for $D < 2$).
    pub fn derive(dim: usize) -> Result<Self, ExactError> {
        let granular = model_forms(Model::Granular, dim)?;
        let microplane = model_forms(Model::Microplane, dim)?;
        let equivalent = granular_mapped(dim)? == microplane;
        Ok(Table1 {
            dim,
            factor: mapping_factor(dim)?,
            equivalent,
            granular_inverse: inverse(&granular)?,
            microplane_inverse: inverse(&microplane)?,
            granular_engineering: model_engineering(&granular)?,
            microplane_engineering: model_engineering(&microplane)?,
            nu_range: nu_range(&microplane)?,
            granular_per_e: inverse_per_e(&granular)?,
            microplane_per_e: inverse_per_e(&microplane)?,
            granular,
            microplane,
        })
    }
}

/// Table 1 for spheres ($D = 3$) as Markdown with KaTeX: the columns granular assembly
/// and microplane model, the rows kinematics, contact/plane law, stress, constitutive
/// tensor, Lamé constants, engineering constants, and the inverse relations, then the
/// equivalence $k = \tfrac34\frac{V}{Nr^2}C$ (eqs. 24 vs 43). The report generator calls this.
pub fn table1_markdown() -> String {
    table1_markdown_dim(3)
}

/// [`table1_markdown`] in dimension `dim`; for a dimension that cannot be derived,
/// a one-line Markdown note naming the error instead of a table.
pub fn table1_markdown_dim(dim: usize) -> String {
    match Table1::derive(dim) {
        Ok(t) => t.to_markdown(),
        Err(e) => format!("Table 1 could not be derived for D = {dim}: {e}\n"),
    }
}

/// `$x$`.
fn m(x: &str) -> String {
    format!("${x}$")
}

/// The microplane integral in dimension `d` as KaTeX (opening, closing):
/// $\tfrac{3}{4\pi}\int_\Omega\cdot\,d\Omega$, $\tfrac1\pi\int_0^{2\pi}\cdot\,d\theta$, else $\langle\cdot\rangle$.
fn integral(d: usize) -> (&'static str, &'static str) {
    match d {
        3 => (r"\tfrac{3}{4\pi}\int_\Omega", r"\,d\Omega"),
        2 => (r"\tfrac{1}{\pi}\int_0^{2\pi}", r"\,d\theta"),
        _ => (r"\langle", r"\rangle"),
    }
}

impl Table1 {
    /// The Markdown table, see [`table1_markdown`].
    pub fn to_markdown(&self) -> String {
        let d = self.dim;
        let (gw, gm) = granular_weight();
        let (mw, _) = microplane_weight(d);
        let (integral, element) = integral(d);
        let g = &self.granular;
        let c = &self.microplane;
        let tensor = |f: &ModelForms| {
            format!(
                r"\mathcal C = {}\,\mathcal I^{{vol}} + {}\,\mathcal I",
                f.vol.latex_primitive(),
                f.sym.latex_primitive()
            )
        };
        let lame = |f: &ModelForms| {
            format!(
                r"$\lambda = {}$, $\mu = {}$",
                f.lambda.latex_factored(),
                f.mu.latex_factored()
            )
        };
        let eng =
            |(e, nu): &(Ratio, Ratio)| format!(r"$E = {}$, $\nu = {}$", e.latex(), nu.latex());
        let (f, fm) = &self.factor;
        let factor = format!(r"{}\,{}", latex_rational(f), fm.latex());
        // The granular inverse with the mapping factor pulled out: k = f m [C in (μ, λ)].
        let pulled = |k: &LinearForm| k.scaled(&f.recip(), &fm.inv()).latex_sum();
        let (lo, hi) = &self.nu_range;
        let range = |f: &ModelForms| {
            format!(
                r"; ${} > 0,\ {} \ge 0 \iff {} \le \nu \le {}$",
                f.vars[0].latex,
                f.vars[1].latex,
                latex_rational(lo),
                latex_rational(hi)
            )
        };
        let rows: [(&str, String, String); 8] = [
            (
                "Kinematics (eqs. 4, 29)",
                m(
                    r"\Delta l_N = \lVert\mathbf l\rVert\,\mathbf N:\boldsymbol\varepsilon,\ \Delta\mathbf l_T = \lVert\mathbf l\rVert\,\mathbf T:\boldsymbol\varepsilon",
                ),
                m(
                    r"\varepsilon_N = \mathbf N:\boldsymbol\varepsilon,\ \boldsymbol\varepsilon_T = \mathbf T:\boldsymbol\varepsilon",
                ),
            ),
            (
                "Contact / plane law (eqs. 8, 30)",
                m(r"f_N = k_N\,\Delta l_N,\ \mathbf f_T = k_T\,\Delta\mathbf l_T"),
                m(
                    r"\sigma_N = C_N\,\varepsilon_N,\ \boldsymbol\sigma_T = C_T\,\boldsymbol\varepsilon_T",
                ),
            ),
            (
                "Stress (eqs. 12, 36)",
                m(r"\boldsymbol\sigma = \tfrac1V\sum_c[\mathbf f^c\otimes\mathbf l^c]^{sym}"),
                m(&format!(
                    r"\boldsymbol\sigma = {integral}[\mathbf N\sigma_N + \mathbf T^T\cdot\boldsymbol\sigma_T]{element}"
                )),
            ),
            (
                "Measure (eqs. 17, 6)",
                m(&format!(
                    r"\lVert\mathbf l\rVert = 2r,\ \sum_c F(\mathbf n^c) = N\langle F\rangle \Rightarrow w = {}\,{}",
                    latex_rational(&gw),
                    gm.latex()
                )),
                m(&format!(
                    r"{integral}(\cdot){element} = {mw}\langle\cdot\rangle \Rightarrow w = {mw}",
                    mw = latex_rational(&mw)
                )),
            ),
            (
                "Constitutive tensor (eqs. 16–21, 38–40)",
                m(&tensor(g)),
                m(&tensor(c)),
            ),
            ("Lamé constants (eqs. 22, 41)", lame(g), lame(c)),
            (
                "Engineering constants (eqs. 23, 42)",
                eng(&self.granular_engineering) + &range(g),
                eng(&self.microplane_engineering) + &range(c),
            ),
            (
                "Inverse (eqs. 24–25, 43–44)",
                format!(
                    r"$k_N = {factor}\,[{}] = {}$, $k_T = {factor}\,[{}] = {}$",
                    pulled(&self.granular_inverse[0]),
                    self.granular_per_e[0].latex(),
                    pulled(&self.granular_inverse[1]),
                    self.granular_per_e[1].latex(),
                ),
                format!(
                    r"$C_N = {} = {}$, $C_T = {} = {}$",
                    self.microplane_inverse[0].latex_sum(),
                    self.microplane_per_e[0].latex(),
                    self.microplane_inverse[1].latex_sum(),
                    self.microplane_per_e[1].latex(),
                ),
            ),
        ];
        let mut out = format!(
            "Table 1 (D = {d}): the elastic granular assembly and the elastic microplane model, \
             $\\mathcal C = w\\,[x_N\\langle\\mathbf N\\otimes\\mathbf N\\rangle + x_T\\langle\\mathbf T^T\\cdot\\mathbf T\\rangle]$, \
             $\\langle\\cdot\\rangle$ the mean over directions.{}\n\n\
             | | Granular assembly | Microplane model |\n|---|---|---|\n",
            if d != 2 {
                ""
            } else {
                " $E$ and $\\nu$ are the constants of a genuinely two-dimensional medium (not plane strain)."
            }
        );
        for (label, gc, mc) in rows {
            out.push_str(&format!("| {label} | {gc} | {mc} |\n"));
        }
        out.push_str(&format!(
            "\nEquivalence (eqs. 24 vs 43): with $k_N = {factor}\\,C_N$, $k_T = {factor}\\,C_T$ \
             the assembly's $\\mathcal C$, $\\lambda$, $\\mu$ equal the microplane model's exactly: {}. \
             Scaled by $E^* = {factor}\\,E$, $k_N/E^* = C_N/E$ and $k_T/E^* = C_T/E$ (Fig. 4).\n",
            if self.equivalent { "yes" } else { "NO" }
        ));
        out
    }
}

/// KaTeX of a [`Factor`] $c\,m$: `1`, `\tfrac{3}{2}\,\frac{V}{N r}`, `2\,r`.
fn latex_factor((c, fm): &Factor) -> String {
    match (c.is_one(), fm.is_one()) {
        (_, true) => latex_rational(c),
        (true, false) => fm.latex(),
        (false, false) => format!(r"{}\,{}", latex_rational(c), fm.latex()),
    }
}

/// Table 2 for spheres ($D = 3$) as Markdown with KaTeX: the rows kinematics,
/// elastic–plastic split, contact/plane law, yield function, normals, flow rule,
/// multiplier, homogenized stress and tangent operator (eqs. 48–58, 59–68; the
/// tangent in the corrected factor order of docs/corrections.md), each with the
/// factor, derived by [`Table2::derive`], that maps the microplane row onto the
/// granular one under $k = \frac34\frac{V}{Nr^2}C$, and how the identity holds at
/// states ([`StateCheck`]). The report generator calls this.
pub fn table2_markdown() -> String {
    table2_markdown_dim(3)
}

/// [`table2_markdown`] in dimension `dim`; for a dimension that cannot be derived,
/// a one-line Markdown note naming the error instead of a table.
pub fn table2_markdown_dim(dim: usize) -> String {
    let checks = || -> Result<_, ExactError> {
        let mut exact = Vec::new();
        let mut rounding = Vec::new();
        for flow in [Flow::Associated, Flow::NonAssociated] {
            exact.push(StateCheck::exact(dim, flow)?);
            rounding.push(StateCheck::rounding(dim, flow)?);
        }
        Ok((Table2::derive(dim)?, exact, rounding))
    };
    match checks() {
        Ok((t, exact, rounding)) => t.to_markdown(&exact, &rounding),
        Err(e) => format!("Table 2 could not be derived for D = {dim}: {e}\n"),
    }
}

impl Table2 {
    /// The Markdown table, see [`table2_markdown`]; `exact` and `rounding` are the
    /// [`StateCheck`]s (both flow rules) whose verdicts it states.
    pub fn to_markdown(&self, exact: &[StateCheck], rounding: &[StateCheck]) -> String {
        let d = self.dim;
        let (integral, element) = integral(d);
        let yes = |b: bool| if b { "yes" } else { "NO" };
        let exact_row = |row: Row| {
            exact
                .iter()
                .all(|c| c.rows.iter().all(|(r, x)| *r != row || *x == 0.0))
        };
        let rounding_row = |row: Row| {
            rounding.iter().all(|c| {
                c.rows
                    .iter()
                    .all(|(r, x)| *r != row || *x <= ROUNDING_TOLERANCE)
            })
        };
        let text = |g: &str, c: &str| (m(g), m(c));
        let cells: [(Row, (String, String)); 9] = [
            (
                Row::Kinematics,
                text(
                    r"\Delta\mathbf l = \Delta l_N\mathbf n + \Delta\mathbf l_T,\ \Delta l_N = \lVert\mathbf l\rVert\,\mathbf N:\boldsymbol\varepsilon,\ \Delta\mathbf l_T = \lVert\mathbf l\rVert\,\mathbf T:\boldsymbol\varepsilon",
                    r"\mathbf t_\varepsilon = \varepsilon_N\mathbf n + \boldsymbol\varepsilon_T,\ \varepsilon_N = \mathbf N:\boldsymbol\varepsilon,\ \boldsymbol\varepsilon_T = \mathbf T:\boldsymbol\varepsilon",
                ),
            ),
            (
                Row::Split,
                text(
                    r"\Delta l_N = \Delta l_N^{el} + \Delta l_N^{pl},\ \Delta\mathbf l_T = \Delta\mathbf l_T^{el} + \Delta\mathbf l_T^{pl}",
                    r"\varepsilon_N = \varepsilon_N^{el} + \varepsilon_N^{pl},\ \boldsymbol\varepsilon_T = \boldsymbol\varepsilon_T^{el} + \boldsymbol\varepsilon_T^{pl}",
                ),
            ),
            (
                Row::Law,
                text(
                    r"\mathbf f = f_N\mathbf n + \mathbf f_T,\ f_N = k_N\,\Delta l_N^{el},\ \mathbf f_T = k_T\,\Delta\mathbf l_T^{el}",
                    r"\mathbf t_\sigma = \sigma_N\mathbf n + \boldsymbol\sigma_T,\ \sigma_N = C_N\,\varepsilon_N^{el},\ \boldsymbol\sigma_T = C_T\,\boldsymbol\varepsilon_T^{el}",
                ),
            ),
            (
                Row::Yield,
                text(
                    r"\Phi = \lVert\mathbf f_T\rVert - \tan\varphi\,f_N \le 0",
                    r"\Phi = \lVert\boldsymbol\sigma_T\rVert - \tan\varphi\,\sigma_N - Y \le 0",
                ),
            ),
            (
                Row::Normals,
                text(
                    r"\nu_N = \partial\Phi/\partial f_N,\ \boldsymbol\nu_T = \partial\Phi/\partial\mathbf f_T",
                    r"\nu_N = \partial\Phi/\partial\sigma_N,\ \boldsymbol\nu_T = \partial\Phi/\partial\boldsymbol\sigma_T",
                ),
            ),
            (
                Row::Flow,
                text(
                    r"\Delta\dot l_N^{pl} = \dot\gamma\,\mu_N,\ \Delta\dot{\mathbf l}_T^{pl} = \dot\gamma\,\boldsymbol\mu_T",
                    r"\dot\varepsilon_N^{pl} = \dot\gamma\,\mu_N,\ \dot{\boldsymbol\varepsilon}_T^{pl} = \dot\gamma\,\boldsymbol\mu_T",
                ),
            ),
            (
                Row::Multiplier,
                text(
                    r"\dot\gamma = \frac{\lVert\mathbf l\rVert}{h}[\nu_N k_N\mathbf N + \boldsymbol\nu_T\cdot k_T\mathbf T]:\dot{\boldsymbol\varepsilon},\ h = \nu_N k_N\mu_N + \boldsymbol\nu_T\cdot k_T\boldsymbol\mu_T",
                    r"\dot\gamma = \frac1h[\nu_N C_N\mathbf N + \boldsymbol\nu_T\cdot C_T\mathbf T]:\dot{\boldsymbol\varepsilon},\ h = \nu_N C_N\mu_N + \boldsymbol\nu_T\cdot C_T\boldsymbol\mu_T",
                ),
            ),
            (
                Row::Stress,
                (
                    m(
                        r"\boldsymbol\sigma = \tfrac1V\sum_c\lVert\mathbf l^c\rVert\,[\mathbf f^c\otimes\mathbf n^c]^{sym}",
                    ),
                    m(&format!(
                        r"\boldsymbol\sigma = {integral}[\mathbf t_\sigma\otimes\mathbf n]^{{sym}}{element}"
                    )),
                ),
            ),
            (
                Row::Tangent,
                (
                    m(
                        r"\mathcal C^{ep}_{tan} = \mathcal C^{el} - \tfrac1V\sum_c\frac{\lVert\mathbf l^c\rVert^2}{h}[\mathbf N k_N\mu_N + \mathbf T^T\cdot k_T\boldsymbol\mu_T]\otimes[\nu_N k_N\mathbf N + \boldsymbol\nu_T\cdot k_T\mathbf T]",
                    ) + " ¹",
                    m(&format!(
                        r"\mathcal C^{{ep}}_{{tan}} = \mathcal C^{{el}} - {integral}\frac1h[\mathbf N C_N\mu_N + \mathbf T^T\cdot C_T\boldsymbol\mu_T]\otimes[\nu_N C_N\mathbf N + \boldsymbol\nu_T\cdot C_T\mathbf T]{element}"
                    )) + " ¹",
                ),
            ),
        ];
        let a = latex_factor(&self.mapping);
        let mut out = format!(
            "Table 2 (D = {d}): the frictional granular assembly and the elasto-plastic microplane model. \
             Column \"granular = · × microplane\": the factor, derived from $\\lVert\\mathbf l\\rVert = {}$, \
             $k = {a}\\,C$ and $\\tfrac1V\\sum_c = \\tfrac NV\\langle\\cdot\\rangle$, that maps the microplane \
             row onto the granular one (state mapped by $\\Delta\\mathbf l^{{pl}} = \\lVert\\mathbf l\\rVert\\,\\boldsymbol\\varepsilon^{{pl}}$; \
             stress and tangent relative to the microplane weight ${}$). Column \"at states\": how the identity \
             holds — exact in rational arithmetic at every rational state, or exact where the tangential \
             stresses have rational norms and to rounding otherwise.\n\n\
             | | Granular assembly | Microplane model | granular = · × microplane | at states |\n|---|---|---|---|---|\n",
            latex_factor(&self.branch),
            latex_rational(&microplane_weight(d).0),
        );
        for (row, (gc, mc)) in cells {
            let mut factor = m(&latex_factor(self.factor(row)));
            if row == Row::Multiplier {
                factor = format!("{factor} ($h$: {})", m(&latex_factor(&self.h)));
            }
            if row == Row::Yield {
                factor.push_str(" ($Y = 0$)");
            }
            let how = match row.identity() {
                Identity::Exact => format!("exact: {}", yes(exact_row(row))),
                Identity::RationalNorms => format!(
                    "rational norms exact: {}; else to rounding: {}",
                    yes(exact_row(row)),
                    yes(rounding_row(row))
                ),
            };
            out.push_str(&format!(
                "| {} | {gc} | {mc} | {factor} | {how} |\n",
                row.label()
            ));
        }
        let rate = |cs: &[StateCheck], f: &dyn Fn(&StateCheck) -> bool| cs.iter().all(f);
        let hits = |x: f64| if x == 0.0 { "reproduces" } else { "misses" };
        out.push_str(&format!(
            "\n¹ Corrected factor order (docs/corrections.md): $\\boldsymbol\\mu$ left, $\\boldsymbol\\nu$ right; \
             the paper prints the transpose. At the exact states the corrected tangent applied to \
             $\\dot{{\\boldsymbol\\varepsilon}}$ reproduces the stress rate of the flow rule exactly: {}; \
             the printed order {} it under associated flow and {} it under non-associated flow.\n\n\
             One model (eqs. 24 vs 43): with $k = {a}\\,C$ the stress and tangent factors are $1$, \
             $\\dot\\gamma$ of the multiplier equals that of the flow rule, and $\\mathcal C^{{el}}$ is Table 1's: {}. \
             The yield functions agree for $Y = 0$, the particle model's cohesionless case.\n",
            yes(rate(exact, &|c| c.derived_rate == 0.0)),
            hits(exact[0].printed_rate),
            hits(exact[1].printed_rate),
            yes(self.equivalent),
        ));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_states_the_equivalence_and_every_row() {
        let md = table1_markdown();
        assert!(md.contains("exactly: yes"), "{md}");
        for row in [
            "Kinematics",
            "Contact / plane law",
            "Stress",
            "Constitutive tensor",
            "Lamé",
            "Engineering",
            "Inverse",
        ] {
            assert!(md.contains(&format!("| {row}")), "{row} missing:\n{md}");
        }
        assert!(Table1::derive(3).unwrap().equivalent);
        assert!(Table1::derive(2).unwrap().equivalent);
        assert!(table1_markdown_dim(1).starts_with("Table 1 could not be derived for D = 1"));
    }

    #[test]
    fn markdown_snapshots() {
        insta::assert_snapshot!("table1_d3", table1_markdown());
        insta::assert_snapshot!("table1_d2", table1_markdown_dim(2));
    }

    #[test]
    fn table2_states_one_model_and_every_row() {
        let md = table2_markdown();
        assert!(md.contains("is Table 1's: yes"), "{md}");
        assert!(!md.contains("NO"), "{md}");
        for row in Row::ALL {
            assert!(
                md.contains(&format!("| {} |", row.label())),
                "{row:?} missing:\n{md}"
            );
        }
        assert!(table2_markdown_dim(1).starts_with("Table 2 could not be derived for D = 1"));
    }

    #[test]
    fn table2_snapshots() {
        insta::assert_snapshot!("table2_d3", table2_markdown());
        insta::assert_snapshot!("table2_d2", table2_markdown_dim(2));
    }
}
