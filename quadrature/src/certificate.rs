//! The certificate of a rule's degree: the per-degree errors $e_l$ of
//! [`harmonics`](crate::harmonics) and what they say about the degree $p$ the
//! rule claims. The test suite, `mohr rules check` and the report all decide
//! with this one piece of code.
//!
//! With the harmonics normalised to mean square one on the sphere, $e_l$ is the
//! norm of the rule's error on the $2l+1$ harmonics of degree $l$ (on $S^1$, on
//! the two Fourier modes $\sqrt2\cos l\theta$, $\sqrt2\sin l\theta$), and
//! $e_0 = |\sum_c w_c - 1|$. A claimed degree $p$ is *confirmed* when
//!
//! $$e_l \le \varepsilon_{exact} = 10^{-14}\quad(1 \le l \le p), \qquad
//! e_{p+1} > \varepsilon_{inexact} = 10^{-6}.$$
//!
//! **The thresholds.** A rule exact to degree $p$ has $e_l$ at the rounding of
//! its stored digits and of the sum of its $N$ weighted terms: each of the
//! $2l+1$ harmonics of degree $l$ carries an error of order $\varepsilon$ times
//! the sum of $|w_c\,Y_{lm}(\mathbf n_c)|$, so $e_l \sim \varepsilon\sqrt{2l+1}$
//! up to the conditioning of the table. On the built-in rules the largest such
//! $e_l$ is $9.3\cdot10^{-15}$ (`lebedev:25`, from its published 16-digit
//! table), which [`EXACT`] $= 10^{-14}$ admits; a real quadrature error is many
//! orders larger. A rule that is not exact at degree $p+1$ misses it by the
//! size of its first non-vanishing moment: the smallest $e_{p+1}$ of the
//! registry is $1.1\cdot10^{-2}$ (`icosahedral:61:as_published`), so
//! [`INEXACT`] $= 10^{-6}$ rejects an under-claimed degree with a margin of
//! four orders while no rounding error comes near it. The test suite
//! (`tests/certification/degree.rs`, run with `--nocapture`) prints both
//! figures for every rule.
//!
//! On the circle the rounding of $e_l$ grows with $l$ (the mode is a power
//! of the point, [`CIRCLE_GROWTH`]), so there the threshold is
//! $\max(\varepsilon_{exact}, 4l\epsilon)$ ([`Certificate::exact_at`]); a real
//! quadrature error ($\approx\sqrt2$ at $l = N$ for `circle:N`) stays far above it.
//!
//! A direction set (`…:directions`, the antipodal half with doubled weights)
//! integrates even integrands only: its odd $e_l$ do not count, and the first
//! degree checked above $p$ is the next even one.
//!
//! ```
//! use mohr_quadrature::{Certificate, sphere};
//!
//! let rule = sphere("bazant-oh:37")?;
//! let c = Certificate::sphere(&rule);
//! assert_eq!((c.claimed, c.measured()), (Some(11), 11));
//! assert_eq!(c.check(), Ok(11));
//! # Ok::<(), mohr_quadrature::QuadratureError>(())
//! ```

use thiserror::Error;

use crate::harmonics::{circle_errors, sphere_errors};
use crate::rule::{Meta, Rule};

/// The exactness threshold: $e_l \le 10^{-14}$ for $1 \le l \le p$ (see the
/// [module docs](self) for why).
pub const EXACT: f64 = 1e-14;

/// The failure threshold just above the degree: $e_{p+1} > 10^{-6}$.
pub const INEXACT: f64 = 1e-6;

/// Highest degree computed for a rule that claims none.
const UNCLAIMED_LMAX: usize = 6;

/// The per-degree errors $e_l$ of a rule ([`sphere_errors`], [`circle_errors`])
/// and what they say about its claimed degree $p$.
#[derive(Debug, Clone, PartialEq)]
pub struct Certificate {
    /// The rule's name.
    pub name: String,
    /// The degree in the rule's metadata (`None` for random rules).
    pub claimed: Option<u32>,
    /// $e_0 = |\sum_c w_c - 1|$, $e_1$, … .
    pub errors: Vec<f64>,
    /// A direction set (`…:directions`) integrates even integrands only: odd
    /// $l$ do not count.
    pub even_only: bool,
    /// Growth of the exactness threshold with the degree, $e_l \le
    /// \max(\varepsilon_{exact}, g\,l)$ ([`Certificate::exact_at`]): 0 on the
    /// sphere, [`CIRCLE_GROWTH`] on the circle.
    pub growth: f64,
}

/// The growth of the rounding of $e_l$ on the circle with $l$: the Fourier
/// mode is $(x_c + iy_c)^l$ by binary powering, and a point rounded to
/// $|\delta\mathbf n_c| \le \epsilon$ ($\epsilon$ = `f64::EPSILON`) and
/// raised to the power $l$, with $2\lceil\log_2 l\rceil$ rounded products on the
/// way, is off by at most $2l\epsilon$ in each of its real and imaginary
/// parts; with weights summing to one and the factor $\sqrt2$ of $e_l$, an
/// exact rule has $e_l \le 4l\epsilon$. `circle:410` has $e_{378} = 1.07\cdot10^{-14}$,
/// above the fixed [`EXACT`] and far below $4\cdot378\,\epsilon = 3.4\cdot10^{-13}$.
pub const CIRCLE_GROWTH: f64 = 4.0 * f64::EPSILON;

/// Why the errors do not confirm a claimed degree.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CertificateError {
    /// The rule claims no degree (a random rule: exact for constants only).
    #[error("`{name}` claims no degree")]
    Unclaimed {
        /// The rule's name.
        name: String,
    },
    /// The errors stop before the first counted degree above the claim.
    #[error("`{name}`: errors up to l = {computed} only, degree {claimed} needs a larger one")]
    TooFewDegrees {
        /// The rule's name.
        name: String,
        /// The claimed degree.
        claimed: u32,
        /// The highest degree computed.
        computed: usize,
    },
    /// A degree within the claim is not integrated exactly: over-claimed.
    #[error("`{name}`: e_{l} = {error:.3e} > {tolerance:.3e} (degree {claimed} claimed)")]
    NotExact {
        /// The rule's name.
        name: String,
        /// The claimed degree.
        claimed: u32,
        /// The first degree with $e_l >$ [`Certificate::exact_at`].
        l: usize,
        /// Its error.
        error: f64,
        /// The threshold it exceeds, [`Certificate::exact_at`] `(l)`.
        tolerance: f64,
    },
    /// The first degree above the claim is integrated nearly exactly: under-claimed.
    #[error("`{name}`: e_{l} = {error:.3e} <= {INEXACT:e}: degree {claimed} is under-claimed")]
    UnderClaimed {
        /// The rule's name.
        name: String,
        /// The claimed degree.
        claimed: u32,
        /// The first counted degree above the claim.
        l: usize,
        /// Its error.
        error: f64,
    },
}

impl Certificate {
    /// The degrees computed by [`Certificate::sphere`] and [`Certificate::circle`]:
    /// up to $p + 2$ (so that a direction set has an even degree above $p$),
    /// or to 6 for a rule that claims none.
    pub fn lmax(claimed: Option<u32>) -> usize {
        claimed.map_or(UNCLAIMED_LMAX, |p| p as usize + 2)
    }

    /// The certificate of a rule with metadata `meta` from its errors
    /// $e_0, e_1, \dots$ (computed to any degree).
    pub fn from_errors(meta: &Meta, errors: Vec<f64>) -> Self {
        Self {
            name: meta.name.clone(),
            claimed: meta.degree,
            errors,
            even_only: meta.name.contains(":directions"),
            growth: 0.0,
        }
    }

    /// The exactness threshold at degree `l`: $\max(\varepsilon_{exact}, g\,l)$
    /// with [`EXACT`] and the [`growth`](Certificate::growth) $g$; [`EXACT`] on the sphere.
    pub fn exact_at(&self, l: usize) -> f64 {
        EXACT.max(self.growth * l as f64)
    }

    /// The certificate of a rule on $S^2$, errors up to [`Certificate::lmax`].
    pub fn sphere(rule: &Rule<3>) -> Self {
        let meta = rule.meta();
        Self::from_errors(meta, sphere_errors(rule, Self::lmax(meta.degree)))
    }

    /// The certificate of a rule on $S^1$, errors up to [`Certificate::lmax`].
    pub fn circle(rule: &Rule<2>) -> Self {
        let meta = rule.meta();
        Self {
            growth: CIRCLE_GROWTH,
            ..Self::from_errors(meta, circle_errors(rule, Self::lmax(meta.degree)))
        }
    }

    /// Whether degree `l` counts (all, or the even ones for a direction set).
    pub fn counts(&self, l: usize) -> bool {
        !self.even_only || l.is_multiple_of(2)
    }

    /// The largest $p$ with $e_l \le$ [`Certificate::exact_at`] for every
    /// counted $1\le l\le p$, within the degrees computed.
    pub fn measured(&self) -> usize {
        (1..self.errors.len())
            .find(|&l| self.counts(l) && self.errors[l] > self.exact_at(l))
            .map_or(self.errors.len() - 1, |l| l - 1)
    }

    /// The first counted degree above the claim, where the error must be large.
    pub fn next(&self) -> Option<usize> {
        let p = self.claimed? as usize;
        (p + 1..self.errors.len()).find(|&l| self.counts(l))
    }

    /// $\max e_l$ over the counted $1 \le l \le p$ of the claimed degree
    /// (`None` when none is claimed or the errors stop below it).
    pub fn max_exact_error(&self) -> Option<f64> {
        let p = self.claimed? as usize;
        let errors = self.errors.get(1..=p)?;
        Some(
            (1..=p)
                .zip(errors)
                .filter(|(l, _)| self.counts(*l))
                .map(|(_, &e)| e)
                .fold(0.0, f64::max),
        )
    }

    /// The claimed degree if the errors confirm it: $e_l \le$ [`EXACT`] for
    /// every counted $1 \le l \le p$ and $e > $ [`INEXACT`] at [`Certificate::next`].
    ///
    /// # Errors
    /// [`CertificateError`] naming the degree and error that refute the claim,
    /// or why there is nothing to confirm.
    pub fn check(&self) -> Result<u32, CertificateError> {
        let name = || self.name.clone();
        let claimed = self
            .claimed
            .ok_or_else(|| CertificateError::Unclaimed { name: name() })?;
        let next = self.next().ok_or_else(|| CertificateError::TooFewDegrees {
            name: name(),
            claimed,
            computed: self.errors.len().saturating_sub(1),
        })?;
        if let Some(l) =
            (1..=claimed as usize).find(|&l| self.counts(l) && self.errors[l] > self.exact_at(l))
        {
            return Err(CertificateError::NotExact {
                name: name(),
                claimed,
                l,
                error: self.errors[l],
                tolerance: self.exact_at(l),
            });
        }
        if self.errors[next] <= INEXACT {
            return Err(CertificateError::UnderClaimed {
                name: name(),
                claimed,
                l: next,
                error: self.errors[next],
            });
        }
        Ok(claimed)
    }

    /// `Some(true)` when the errors confirm the claimed degree exactly
    /// ([`Certificate::check`]), `Some(false)` when they refute it, `None` when
    /// none is claimed or too few degrees were computed.
    pub fn confirms(&self) -> Option<bool> {
        match self.check() {
            Ok(_) => Some(true),
            Err(CertificateError::Unclaimed { .. } | CertificateError::TooFewDegrees { .. }) => {
                None
            }
            Err(_) => Some(false),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry::{circle, sphere};

    /// `circle:410` is exact to degree 409 but its $e_{378} = 1.07\cdot10^{-14}$
    /// is the rounding of a power 378 of its points: the fixed threshold
    /// refuted it, the one growing with $l$ confirms it, and still refutes
    /// a claim one degree too high.
    #[test]
    fn large_circle_rules_are_confirmed_to_their_degree() {
        for n in [410, 1000] {
            let rule = circle(&format!("circle:{n}")).expect("valid name");
            let mut c = Certificate::circle(&rule);
            assert!(c.errors.iter().take(n).any(|&e| e > EXACT), "circle:{n}");
            assert_eq!(c.check(), Ok(n as u32 - 1), "circle:{n}");
            c.claimed = Some(n as u32);
            assert!(matches!(c.check(), Err(CertificateError::NotExact { l, .. }) if l == n));
        }
    }

    #[test]
    fn an_over_claimed_degree_is_not_confirmed() {
        let rule = sphere("bazant-oh:37").expect("built-in rule");
        let mut c = Certificate::sphere(&rule);
        assert_eq!((c.claimed, c.confirms()), (Some(11), Some(true)));
        c.claimed = Some(13);
        c.errors = sphere_errors(&rule, 15);
        assert_eq!(c.measured(), 11);
        assert_eq!(c.confirms(), Some(false));
        assert!(
            matches!(
                c.check(),
                Err(CertificateError::NotExact {
                    l: 12,
                    claimed: 13,
                    ..
                })
            ),
            "{:?}",
            c.check()
        );
        c.claimed = Some(9);
        assert_eq!(c.confirms(), Some(false), "under-claimed");
        assert!(
            matches!(
                c.check(),
                Err(CertificateError::UnderClaimed {
                    l: 10,
                    claimed: 9,
                    ..
                })
            ),
            "{:?}",
            c.check()
        );
    }

    #[test]
    fn a_random_rule_or_too_few_errors_confirm_nothing() {
        let rule = sphere("montecarlo:100:seed=1").expect("valid name");
        let c = Certificate::sphere(&rule);
        assert_eq!(c.errors.len(), UNCLAIMED_LMAX + 1);
        assert_eq!(c.confirms(), None);
        assert!(matches!(c.check(), Err(CertificateError::Unclaimed { .. })));
        let lebedev = sphere("lebedev:17").expect("built-in rule");
        let short = Certificate::from_errors(lebedev.meta(), sphere_errors(&lebedev, 17));
        assert_eq!(short.confirms(), None);
        assert_eq!(
            short.check(),
            Err(CertificateError::TooFewDegrees {
                name: "lebedev:17".into(),
                claimed: 17,
                computed: 17
            })
        );
    }

    #[test]
    fn a_direction_set_skips_the_odd_degrees() {
        let rule = sphere("bazant-oh:21:directions").expect("valid name");
        let c = Certificate::sphere(&rule);
        assert!(c.even_only && c.counts(4) && !c.counts(5));
        let p = c.claimed.expect("built-in degree") as usize;
        assert_eq!(c.next(), Some(p + 1 + (p + 1) % 2));
        assert!(c.errors[p + 1] > INEXACT, "odd degrees are not integrated");
        assert_eq!(c.check(), Ok(p as u32));
    }
}
