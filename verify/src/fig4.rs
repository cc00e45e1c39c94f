//! The data of Fig. 4: the contact stiffnesses / microplane moduli over Young's
//! modulus as functions of Poisson's ratio, $k_N/E^* = C_N/E = \frac{1}{1-2\nu}$ and
//! $k_T/E^* = C_T/E = \frac{1-4\nu}{(1+\nu)(1-2\nu)}$ (eqs. 25, 44, $E^* = \frac{3V}{4Nr^2}E$),
//! evaluated exactly from the derived inverse relations of [`crate::table1`](mod@crate::table1).
//!
//! At $\nu = -1$, $C_N/E = \tfrac13$ is finite (the factor $1+\nu$ cancels exactly), but
//! $C_T/E$ diverges: its numerator $1 - 4\nu = 5$ does not vanish. The row reports the
//! one-sided limit from inside the range, $+\infty$ (`inf`), never NaN. At $\nu = \tfrac14$,
//! $C_T = 0$.

use std::fmt::Write as _;

use num_rational::BigRational;

use crate::ExactError;
use crate::decimal::{Extended, round_significant};
use crate::table1::{Model, inverse_per_e, model_forms};

/// The significant digits of the snapshot of Fig. 4.
pub const FIG4_DIGITS: u32 = 12;

/// One point of Fig. 4, exact.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Fig4Row {
    /// Poisson's ratio $\nu$.
    pub nu: BigRational,
    /// $C_N/E = k_N/E^*$ (eqs. 25, 44).
    pub cn_over_e: Extended,
    /// $C_T/E = k_T/E^*$ (eqs. 25, 44); $+\infty$ at $\nu = -1$.
    pub ct_over_e: Extended,
}

impl Fig4Row {
    /// $(\nu, C_N/E, C_T/E)$ as `f64` ($+\infty$ stays infinite).
    pub fn to_f64(&self) -> [f64; 3] {
        [
            Extended::Finite(self.nu.clone()).to_f64(),
            self.cn_over_e.to_f64(),
            self.ct_over_e.to_f64(),
        ]
    }

    /// $(\nu, C_N/E, C_T/E)$ rounded exactly to [`FIG4_DIGITS`] significant digits
    /// (`inf` for $+\infty$).
    pub fn rounded(&self) -> [String; 3] {
        [
            round_significant(&self.nu, FIG4_DIGITS),
            self.cn_over_e.rounded(FIG4_DIGITS),
            self.ct_over_e.rounded(FIG4_DIGITS),
        ]
    }
}

/// Fig. 4 at $\nu = k/20$, $k = -20, \dots, 5$ ($\nu = -1, -0.95, \dots, 0.25$: 26 points),
/// exact, from the $D = 3$ microplane inverse (eq. 44), which equals the granular one
/// over $E^*$ (eq. 25, tested).
///
/// # Errors
/// Only if the derivation itself fails (a defect, see [`ExactError::NotIsotropic`]).
pub fn fig4_rows() -> Result<Vec<Fig4Row>, ExactError> {
    let forms = model_forms(Model::Microplane, 3)?;
    let [cn, ct] = inverse_per_e(&forms)?;
    (-20..=5_i64)
        .map(|k| {
            let nu = BigRational::new(k.into(), 20.into());
            Ok(Fig4Row {
                cn_over_e: cn.eval(&nu)?,
                ct_over_e: ct.eval(&nu)?,
                nu,
            })
        })
        .collect()
}

/// [`fig4_rows`] as CSV text, header `nu,kN/E*=CN/E,kT/E*=CT/E`, values rounded to
/// [`FIG4_DIGITS`] significant digits; a failed derivation gives a one-line `error,…` body.
pub fn fig4_csv() -> String {
    let mut out = String::from("nu,kN/E*=CN/E,kT/E*=CT/E\n");
    match fig4_rows() {
        Ok(rows) => {
            for row in rows {
                let [a, b, c] = row.rounded();
                let _ = writeln!(out, "{a},{b},{c}");
            }
        }
        Err(e) => {
            let _ = writeln!(out, "error,{e}");
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engineering::{PerE, lame_from_engineering};
    use crate::symbolic::Symbol;
    use crate::table1::{inverse, mapping_factor};
    use crate::test_util::r;

    fn finite(x: &Extended) -> BigRational {
        match x {
            Extended::Finite(v) => v.clone(),
            other => panic!("expected a finite value, got {other}"),
        }
    }

    #[test]
    fn rows_follow_eq_44_exactly() {
        let rows = fig4_rows().unwrap();
        assert_eq!(rows.len(), 26);
        assert_eq!(rows[0].nu, r(-1, 1));
        assert_eq!(rows[25].nu, r(1, 4));
        for row in &rows {
            let nu = &row.nu;
            let one = r(1, 1);
            let cn = &one / (&one - r(2, 1) * nu);
            assert_eq!(finite(&row.cn_over_e), cn, "ν = {nu}");
            if *nu == r(-1, 1) {
                assert_eq!(row.ct_over_e, Extended::PlusInfinity);
                continue;
            }
            let ct = (&one - r(4, 1) * nu) / ((&one + nu) * (&one - r(2, 1) * nu));
            assert_eq!(finite(&row.ct_over_e), ct, "ν = {nu}");
            // And through the Lamé constants of E = 1 (eqs. 43 from λ, μ).
            let (l, m) = lame_from_engineering(3, &one, nu).unwrap();
            assert_eq!(cn, r(2, 1) * &m + r(3, 1) * &l);
            assert_eq!(ct, r(2, 1) * &m - r(2, 1) * &l);
        }
        assert_eq!(finite(&rows[0].cn_over_e), r(1, 3));
        assert_eq!(finite(&rows[25].ct_over_e), r(0, 1));
    }

    #[test]
    fn granular_stiffness_over_e_star_equals_microplane_modulus_over_e() {
        // k/E* with E* = f m E: the granular inverse divided by the mapping factor.
        let g = model_forms(Model::Granular, 3).unwrap();
        let c = model_forms(Model::Microplane, 3).unwrap();
        let (f, m) = mapping_factor(3).unwrap();
        let gi = inverse(&g).unwrap();
        let ci = inverse_per_e(&c).unwrap();
        for (k, cc) in gi.iter().zip(&ci) {
            let over_e_star = PerE::of(3, &k.scaled(&f.recip(), &m.inv())).unwrap();
            assert_eq!(&over_e_star, cc);
        }
        assert_eq!(gi[0].scale().exponent(Symbol::V), 1);
    }

    #[test]
    fn csv_snapshot() {
        let csv = fig4_csv();
        assert_eq!(csv.lines().count(), 27);
        assert!(!csv.contains("NaN") && !csv.contains("error"), "{csv}");
        insta::assert_snapshot!("fig4", csv);
    }

    #[test]
    fn f64_view_keeps_the_infinity() {
        let rows = fig4_rows().unwrap();
        let [nu, cn, ct] = rows[0].to_f64();
        assert_eq!((nu, ct), (-1.0, f64::INFINITY));
        assert!((cn - 1.0 / 3.0).abs() < 1e-16);
    }
}
