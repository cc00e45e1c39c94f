//! The isotropic coefficients of the fabric integrals (eqs. 6–7), derived in
//! exact arithmetic by projecting the exact tensors of [`crate::fabric`] onto
//! $\mathcal I^{vol}$ and $\mathcal I$, with the derivation status of each identity.

use std::fmt;

use num_rational::BigRational;
use num_traits::Zero;

use crate::ExactError;
use crate::fabric::{fabric_tensor, mean_nn, mean_tt};
use crate::tensor::{ExactTensor, identity_sym, identity_vol, unit};

/// The dimensions [`fabric_coefficients`] accepts: those of the tensor core.
pub const SUPPORTED_DIMS: [usize; 2] = [2, 3];

/// The largest dimension [`fabric_coefficients_any_dim`] accepts.
pub const MAX_ANY_DIM: usize = 8;

/// The coefficients $(a, b)$ of $a\,\mathcal I^{vol} + b\,\mathcal I$.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct IsotropicPair {
    /// The coefficient of $\mathcal I^{vol} = \tfrac1D\mathbf 1\otimes\mathbf 1$.
    pub vol: BigRational,
    /// The coefficient of $\mathcal I$, $\mathcal I_{ijkl} = \tfrac12(\delta_{ik}\delta_{jl}+\delta_{il}\delta_{jk})$.
    pub sym: BigRational,
}

impl fmt::Display for IsotropicPair {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}·I_vol + {}·I", self.vol, self.sym)
    }
}

/// A fourth-order tensor split as $\mathbf X = a\,\mathcal I^{vol} + b\,\mathcal I + \mathbf R$,
/// with $(a, b)$ the Frobenius projection onto the span of $\mathcal I^{vol}$ and $\mathcal I$.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct IsotropicProjection {
    /// The coefficients $(a, b)$.
    pub coefficients: IsotropicPair,
    /// The residual $\mathbf R$; exactly zero iff $\mathbf X$ lies in the span.
    pub residual: ExactTensor,
}

/// Projects a 4th-order exact tensor onto $\mathcal I^{vol}$ and $\mathcal I$ by
/// solving the $2\times2$ normal equations exactly:
/// $$\begin{pmatrix}\mathcal I^{vol}::\mathcal I^{vol} & \mathcal I^{vol}::\mathcal I\\
///   \mathcal I::\mathcal I^{vol} & \mathcal I::\mathcal I\end{pmatrix}
///   \begin{pmatrix}a\\ b\end{pmatrix} =
///   \begin{pmatrix}\mathbf X::\mathcal I^{vol}\\ \mathbf X::\mathcal I\end{pmatrix},$$
/// whose determinant $D(D+1)/2 - 1 = (D-1)(D+2)/2$ vanishes only for $D = 1$.
///
/// # Errors
/// [`ExactError::WrongOrder`] unless `x` has order 4; [`ExactError::UnsupportedDim`]
/// for $D < 2$ (there $\mathcal I^{vol} = \mathcal I$).
pub fn project_isotropic(x: &ExactTensor) -> Result<IsotropicProjection, ExactError> {
    if x.order() != 4 {
        return Err(ExactError::WrongOrder {
            expected: 4,
            found: x.order(),
        });
    }
    let dim = x.dim();
    if dim < 2 {
        return Err(ExactError::UnsupportedDim {
            dim,
            allowed: "at least 2 (in D = 1, I_vol = I)",
        });
    }
    let vol = identity_vol(dim)?;
    let sym = identity_sym(dim)?;
    let (g11, g12, g22) = (inner(&vol, &vol), inner(&vol, &sym), inner(&sym, &sym));
    let (r1, r2) = (inner(x, &vol), inner(x, &sym));
    let det = &g11 * &g22 - &g12 * &g12;
    let a = (&g22 * &r1 - &g12 * &r2) / &det;
    let b = (&g11 * &r2 - &g12 * &r1) / &det;
    let mut k = 0;
    let residual = x.map(|xi| {
        let rest = xi - &a * &vol.entries()[k] - &b * &sym.entries()[k];
        k += 1;
        rest
    });
    Ok(IsotropicProjection {
        coefficients: IsotropicPair { vol: a, sym: b },
        residual,
    })
}

/// Same shapes by construction in this module.
fn inner(a: &ExactTensor, b: &ExactTensor) -> BigRational {
    a.inner(b).unwrap_or_else(BigRational::zero)
}

/// One identity of eqs. 6–7: the value derived from the exact tensors, the
/// target from the paper (general-$D$ form), and whether it holds exactly.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DerivationCheck {
    /// The paper's equation, e.g. `"eq. 7a"`.
    pub equation: &'static str,
    /// The quantity, e.g. `"D⟨N⊗N⟩"`.
    pub quantity: &'static str,
    /// The basis the coefficients refer to, e.g. `["I_vol", "I"]`; empty for a scalar.
    pub basis: &'static [&'static str],
    /// The derived coefficients, one per basis element (one for a scalar).
    pub derived: Vec<BigRational>,
    /// The target coefficients.
    pub target: Vec<BigRational>,
    /// Whether the exact tensor lies in the span of the basis (residual exactly zero).
    pub in_span: bool,
    /// `in_span` and `derived == target`.
    pub holds: bool,
}

impl DerivationCheck {
    fn new(
        equation: &'static str,
        quantity: &'static str,
        basis: &'static [&'static str],
        derived: Vec<BigRational>,
        target: Vec<BigRational>,
        in_span: bool,
    ) -> Self {
        let holds = in_span && derived == target;
        Self {
            equation,
            quantity,
            basis,
            derived,
            target,
            in_span,
            holds,
        }
    }
}

/// Writes `c0·b0 + c1·b1`, or the bare scalar for an empty basis.
fn expansion(f: &mut fmt::Formatter<'_>, coeffs: &[BigRational], basis: &[&str]) -> fmt::Result {
    if basis.is_empty() {
        return coeffs.iter().try_for_each(|c| write!(f, "{c}"));
    }
    for (k, (c, b)) in coeffs.iter().zip(basis).enumerate() {
        let sep = if k == 0 { "" } else { " + " };
        write!(f, "{sep}{c}·{b}")?;
    }
    Ok(())
}

impl fmt::Display for DerivationCheck {
    /// `eq. 7a: D⟨N⊗N⟩ = 3/5·I_vol + 2/5·I (target 3/5·I_vol + 2/5·I) holds`
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {} = ", self.equation, self.quantity)?;
        expansion(f, &self.derived, self.basis)?;
        write!(f, " (target ")?;
        expansion(f, &self.target, self.basis)?;
        let verdict = match (self.in_span, self.holds) {
            (_, true) => "holds",
            (false, _) => "FAILS: not in the span of the basis",
            (true, false) => "FAILS: coefficients differ",
        };
        write!(f, ") {verdict}")
    }
}

/// The exact coefficients of eqs. 6–7 in dimension $D$, each derived from the
/// exact tensors, in the paper's normalisation $D\langle\cdot\rangle$
/// (the $\frac{3}{4\pi}\int_\Omega$ of $D = 3$). Rationals display as `3/5`, `-1/2`, `1`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FabricCoefficients {
    /// The dimension $D$.
    pub dim: usize,
    /// $D\langle 1\rangle$ (eq. 6a; target $D$).
    pub zeroth: BigRational,
    /// $s$ in $D\langle\mathbf n\otimes\mathbf n\rangle = s\,\mathbf 1$ (eq. 6b; target 1,
    /// i.e. $\langle\mathbf n\otimes\mathbf n\rangle = \tfrac1D\mathbf 1$).
    pub second: BigRational,
    /// $D\langle\mathbf n\otimes\mathbf n\otimes\mathbf n\otimes\mathbf n\rangle$ (eq. 6c).
    pub fourth: IsotropicPair,
    /// $D\langle\mathbf N\otimes\mathbf N\rangle$ (eq. 7a; target $\frac{D}{D+2}\mathcal I^{vol} + \frac{2}{D+2}\mathcal I$).
    pub nn: IsotropicPair,
    /// $D\langle\mathbf T^T\cdot\mathbf T\rangle$ (eq. 7b; target $-\frac{D}{D+2}\mathcal I^{vol} + \frac{D}{D+2}\mathcal I$).
    pub ttt: IsotropicPair,
    /// The derivation status of each identity, in the order above.
    pub checks: Vec<DerivationCheck>,
}

impl FabricCoefficients {
    /// Whether every identity holds exactly.
    pub fn all_hold(&self) -> bool {
        self.checks.iter().all(|c| c.holds)
    }
}

impl fmt::Display for FabricCoefficients {
    /// One line per identity, headed by the dimension.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "fabric integrals over S^{}, D = {}; D⟨·⟩ is D × the mean, the paper's (3/4π)∫dΩ for D = 3",
            self.dim - 1,
            self.dim
        )?;
        for check in &self.checks {
            writeln!(f, "  {check}")?;
        }
        Ok(())
    }
}

/// The exact coefficients of eqs. 6–7 for $D \in$ [`SUPPORTED_DIMS`], derived
/// (not typed in) with their derivation status.
///
/// # Errors
/// [`ExactError::UnsupportedDim`] for any other `dim`, naming the allowed values.
pub fn fabric_coefficients(dim: usize) -> Result<FabricCoefficients, ExactError> {
    if !SUPPORTED_DIMS.contains(&dim) {
        return Err(ExactError::UnsupportedDim {
            dim,
            allowed: "2 or 3",
        });
    }
    derive(dim)
}

/// [`fabric_coefficients`] for any $2 \le D \le$ [`MAX_ANY_DIM`]: the general-$D$
/// identities, beyond the dimensions of the tensor core.
///
/// # Errors
/// [`ExactError::UnsupportedDim`] for `dim` outside `2..=MAX_ANY_DIM`.
pub fn fabric_coefficients_any_dim(dim: usize) -> Result<FabricCoefficients, ExactError> {
    if !(2..=MAX_ANY_DIM).contains(&dim) {
        return Err(ExactError::UnsupportedDim {
            dim,
            allowed: "2 to 8",
        });
    }
    derive(dim)
}

const ISO: &[&str] = &["I_vol", "I"];

fn derive(dim: usize) -> Result<FabricCoefficients, ExactError> {
    let d = BigRational::from_integer(dim.into());
    let d2 = &d + BigRational::from_integer(2.into());

    let zeroth = &d * &fabric_tensor(dim, 0)?.entries()[0];
    let zeroth_check = DerivationCheck::new(
        "eq. 6a",
        "D⟨1⟩",
        &[],
        vec![zeroth.clone()],
        vec![d.clone()],
        true,
    );

    // D<n⊗n> = s·1 with s = (D<n⊗n> : 1)/(1 : 1), then check the residual.
    let second_tensor = fabric_tensor(dim, 2)?.map(|x| x * &d);
    let one = unit(dim)?;
    let second = inner(&second_tensor, &one) / inner(&one, &one);
    let second_in_span = second_tensor == one.map(|x| x * &second);
    let second_check = DerivationCheck::new(
        "eq. 6b",
        "D⟨n⊗n⟩",
        &["𝟏"],
        vec![second.clone()],
        vec![BigRational::from_integer(1.into())],
        second_in_span,
    );

    let nn_target = [&d / &d2, BigRational::from_integer(2.into()) / &d2];
    let ttt_target = [-&d / &d2, &d / &d2];
    let (fourth, fourth_check) = iso_check(
        "eq. 6c",
        "D⟨n⊗n⊗n⊗n⟩",
        &fabric_tensor(dim, 4)?,
        &d,
        &nn_target,
    )?;
    let (nn, nn_check) = iso_check("eq. 7a", "D⟨N⊗N⟩", &mean_nn(dim)?, &d, &nn_target)?;
    let (ttt, ttt_check) = iso_check("eq. 7b", "D⟨T^T·T⟩", &mean_tt(dim)?, &d, &ttt_target)?;

    Ok(FabricCoefficients {
        dim,
        zeroth,
        second,
        fourth,
        nn,
        ttt,
        checks: vec![
            zeroth_check,
            second_check,
            fourth_check,
            nn_check,
            ttt_check,
        ],
    })
}

/// Projects $D\,\mathbf X$ and compares with the target pair.
fn iso_check(
    equation: &'static str,
    quantity: &'static str,
    mean: &ExactTensor,
    d: &BigRational,
    target: &[BigRational; 2],
) -> Result<(IsotropicPair, DerivationCheck), ExactError> {
    let projection = project_isotropic(&mean.map(|x| x * d))?;
    let pair = projection.coefficients;
    let check = DerivationCheck::new(
        equation,
        quantity,
        ISO,
        vec![pair.vol.clone(), pair.sym.clone()],
        target.to_vec(),
        projection.residual.is_zero(),
    );
    Ok((pair, check))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tensor::FullTensor;
    use crate::test_util::r;

    fn pair(a: (i64, i64), b: (i64, i64)) -> IsotropicPair {
        IsotropicPair {
            vol: r(a.0, a.1),
            sym: r(b.0, b.1),
        }
    }

    #[test]
    fn three_dimensions_reproduce_eqs_6_and_7() {
        let c = fabric_coefficients(3).unwrap();
        assert_eq!(c.zeroth, r(3, 1));
        assert_eq!(c.second, r(1, 1));
        assert_eq!(c.fourth, pair((3, 5), (2, 5)));
        assert_eq!(c.nn, pair((3, 5), (2, 5)));
        assert_eq!(c.ttt, pair((-3, 5), (3, 5)));
        assert!(c.all_hold(), "{c}");
        assert!(c.checks.iter().all(|k| k.in_span));
    }

    #[test]
    fn two_dimensions_give_halves() {
        let c = fabric_coefficients(2).unwrap();
        assert_eq!(c.zeroth, r(2, 1));
        assert_eq!(c.second, r(1, 1));
        assert_eq!(c.nn, pair((1, 2), (1, 2)));
        assert_eq!(c.ttt, pair((-1, 2), (1, 2)));
        assert!(c.all_hold(), "{c}");
    }

    #[test]
    fn general_dimension_matches_the_closed_forms() {
        for dim in 2..=MAX_ANY_DIM {
            let c = fabric_coefficients_any_dim(dim).unwrap();
            let d = dim as i64;
            assert_eq!(c.nn, pair((d, d + 2), (2, d + 2)), "D={dim}");
            assert_eq!(c.ttt, pair((-d, d + 2), (d, d + 2)), "D={dim}");
            assert!(c.all_hold(), "{c}");
        }
    }

    #[test]
    fn unsupported_dimensions_are_typed_errors_naming_the_allowed_values() {
        for dim in [0, 1, 4] {
            let err = fabric_coefficients(dim).unwrap_err();
            assert_eq!(
                err,
                ExactError::UnsupportedDim {
                    dim,
                    allowed: "2 or 3"
                }
            );
            let msg = err.to_string();
            assert!(
                msg.contains(&dim.to_string()) && msg.contains("2 or 3"),
                "{msg}"
            );
        }
        assert!(fabric_coefficients_any_dim(1).is_err());
        assert!(fabric_coefficients_any_dim(MAX_ANY_DIM + 1).is_err());
    }

    #[test]
    fn projection_reports_a_nonzero_residual_outside_the_span() {
        // 1⊗e1⊗e1-like anisotropic tensor: X_ijkl = δ_ij δ_k0 δ_l0.
        let x = FullTensor::from_fn(3, 4, |i| {
            if i[0] == i[1] && i[2] == 0 && i[3] == 0 {
                r(1, 1)
            } else {
                r(0, 1)
            }
        })
        .unwrap();
        let p = project_isotropic(&x).unwrap();
        assert!(!p.residual.is_zero());
        // An isotropic combination is recovered exactly.
        let y = FullTensor::from_fn(3, 4, |i| {
            r(2, 1) * identity_vol(3).unwrap().get(i).unwrap().clone()
                - r(1, 7) * identity_sym(3).unwrap().get(i).unwrap().clone()
        })
        .unwrap();
        let q = project_isotropic(&y).unwrap();
        assert_eq!(q.coefficients, pair((2, 1), (-1, 7)));
        assert!(q.residual.is_zero());
        assert!(matches!(
            project_isotropic(&fabric_tensor(3, 2).unwrap()),
            Err(ExactError::WrongOrder {
                expected: 4,
                found: 2
            })
        ));
        assert!(matches!(
            project_isotropic(&fabric_tensor(1, 4).unwrap()),
            Err(ExactError::UnsupportedDim { dim: 1, .. })
        ));
    }

    #[test]
    fn a_failed_identity_displays_as_failing() {
        let bad = DerivationCheck::new(
            "eq. 7a",
            "D⟨N⊗N⟩",
            ISO,
            vec![r(1, 2), r(1, 2)],
            vec![r(3, 5), r(2, 5)],
            true,
        );
        assert!(!bad.holds);
        assert!(
            bad.to_string().ends_with("FAILS: coefficients differ"),
            "{bad}"
        );
        let out = DerivationCheck::new(
            "eq. 7a",
            "D⟨N⊗N⟩",
            ISO,
            vec![r(3, 5), r(2, 5)],
            vec![r(3, 5), r(2, 5)],
            false,
        );
        assert!(!out.holds);
        assert!(
            out.to_string()
                .ends_with("FAILS: not in the span of the basis"),
            "{out}"
        );
    }

    #[test]
    fn summary_text_is_stable() {
        insta::assert_snapshot!("fabric_d3", fabric_coefficients(3).unwrap().to_string());
        insta::assert_snapshot!("fabric_d2", fabric_coefficients(2).unwrap().to_string());
    }
}
