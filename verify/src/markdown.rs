//! Table 1 of the paper rendered as Markdown with KaTeX, every coefficient produced
//! by the derivation of [`crate::table1`](mod@crate::table1) (only the structure of the formulas is text).

use num_rational::BigRational;

use crate::ExactError;
use crate::engineering::PerE;
use crate::ratio::Ratio;
use crate::symbolic::{LinearForm, Monomial, latex_rational};
use crate::table1::{
    Model, ModelForms, granular_mapped, granular_weight, inverse, inverse_per_e, mapping_factor,
    microplane_weight, model_engineering, model_forms, nu_range,
};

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

impl Table1 {
    /// The Markdown table, see [`table1_markdown`].
    pub fn to_markdown(&self) -> String {
        let d = self.dim;
        let (gw, gm) = granular_weight();
        let (mw, _) = microplane_weight(d);
        let (integral, element) = match d {
            3 => (r"\tfrac{3}{4\pi}\int_\Omega", r"\,d\Omega"),
            2 => (r"\tfrac{1}{\pi}\int_0^{2\pi}", r"\,d\theta"),
            _ => (r"\langle", r"\rangle"),
        };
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
}
