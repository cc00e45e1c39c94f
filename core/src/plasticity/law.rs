//! The per-direction elasto-plastic law shared by Coulomb contacts (eqs.
//! 48–56) and Drucker–Prager microplanes (eqs. 59–66): stiffnesses, friction,
//! yield stress with linear hardening, and the flow rule.
//!
//! **Sign convention (the one place it is converted).** mohr is tension
//! positive: $s_N > 0$ pulls a contact (or plane) apart. The paper writes
//! its yield functions (eqs. 50, 61) with the compression-positive normal
//! force $p = -s_N$, $\Phi = \|\mathbf s_T\| - \tan\varphi\,p - Y$. The
//! conversion is done by [`compressive`] and nowhere else; in mohr's
//! variables
//! $$\Phi = \|\mathbf s_T\| + \tan\varphi\, s_N - Y(\gamma),\qquad
//! \nu_N = \partial\Phi/\partial s_N = \tan\varphi,\quad
//! \boldsymbol\nu_T = \mathbf s_T/\|\mathbf s_T\|.$$

use thiserror::Error;

/// The compression-positive normal force or stress $p = -s_N$ of the paper's
/// eqs. 50 and 61, from mohr's tension-positive $s_N$. The only place where
/// the two sign conventions meet.
#[inline]
pub fn compressive(s_n: f64) -> f64 {
    -s_n
}

/// The flow rule (eqs. 52, 63): the direction $\boldsymbol\mu$ of plastic
/// straining, $\Delta e^{pl}_N = \Delta\gamma\,\mu_N$, $\Delta\mathbf e^{pl}_T = \Delta\gamma\,\boldsymbol\mu_T$.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Flow {
    /// $\boldsymbol\mu = \boldsymbol\nu$: $\mu_N = \tan\varphi$ (dilatant), $\boldsymbol\mu_T = \boldsymbol\nu_T$.
    Associated,
    /// The standard choice of particle models, $\mu_N = 0$, $\boldsymbol\mu_T = \boldsymbol\nu_T$.
    NonAssociated,
}

/// A parameter of [`Law`] outside its admissible range: the value, the range
/// and what to give instead.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LawError {
    /// A stiffness that must be positive is not.
    #[error("{name} = {value} must be positive and finite; give a stiffness > 0")]
    Stiffness {
        /// `"k_N"` or `"k_T"`.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// The friction angle is outside the open interval (0°, 90°).
    #[error(
        "friction angle φ = {degrees}° is outside 0° < φ < 90°; give a finite angle in that range (the cone needs tan φ > 0 for its apex)"
    )]
    Friction {
        /// The value given, in degrees.
        degrees: f64,
    },
    /// A negative or non-finite yield stress.
    #[error(
        "yield stress Y = {value} must be finite and ≥ 0; give Y ≥ 0 (Y = 0 for Coulomb friction)"
    )]
    Yield {
        /// The value given.
        value: f64,
    },
    /// Softening faster than the tangential stiffness can carry.
    #[error(
        "hardening modulus H = {value} must be finite and > -k_T = {min}; softening at or beyond -k_T makes the return map ill-posed"
    )]
    Hardening {
        /// The value given.
        value: f64,
        /// The bound $-k_T$.
        min: f64,
    },
}

/// The law of one direction: elastic stiffnesses $(k_N, k_T)$ (contact
/// stiffnesses of eq. 49, or microplane moduli $(C_N, C_T)$ of eq. 60), the
/// friction coefficient $\tan\varphi$, the yield stress
/// $Y(\gamma) = \max(Y_0 + H\gamma,\, 0)$ (constant for ideal plasticity,
/// $H = 0$; floored at zero under softening, $H < 0$), and the flow rule.
///
/// The yield function (eqs. 50, 61, in mohr's tension-positive form, see the
/// [module docs](self)) is $\Phi = \|\mathbf s_T\| + \tan\varphi\,s_N - Y(\gamma)$.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Law {
    k_n: f64,
    k_t: f64,
    tan_phi: f64,
    y0: f64,
    h: f64,
    flow: Flow,
    /// Derived once for the hot loop.
    derived: Derived,
}

/// The quantities of a [`Law`] that the return map would otherwise recompute
/// (or divide by) for every direction and step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Derived {
    /// $1/k_N$.
    inv_k_n: f64,
    /// $1/k_T$.
    inv_k_t: f64,
    /// $1/\tan\varphi$.
    inv_tan_phi: f64,
    /// $h_0 = \boldsymbol\nu\cdot\mathsf C\boldsymbol\mu = k_T + \tan\varphi\,k_N\mu_N$ (eqs. 55, 66).
    h0: f64,
    /// $1/h_0$.
    inv_h0: f64,
    /// $1/(h_0 + H)$.
    inv_h: f64,
}

fn stiffness(name: &'static str, value: f64) -> Result<f64, LawError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(LawError::Stiffness { name, value })
    }
}

impl Law {
    /// A law with stiffnesses $k_N, k_T > 0$, friction angle $0° < \varphi < 90°$
    /// (in degrees), yield stress $Y \ge 0$ and no hardening.
    ///
    /// # Errors
    /// [`LawError`] naming the parameter out of range.
    pub fn new(
        k_n: f64,
        k_t: f64,
        phi_degrees: f64,
        yield_stress: f64,
        flow: Flow,
    ) -> Result<Self, LawError> {
        if !(phi_degrees > 0.0 && phi_degrees < 90.0) {
            return Err(LawError::Friction {
                degrees: phi_degrees,
            });
        }
        if !(yield_stress.is_finite() && yield_stress >= 0.0) {
            return Err(LawError::Yield {
                value: yield_stress,
            });
        }
        Ok(Self {
            k_n: stiffness("k_N", k_n)?,
            k_t: stiffness("k_T", k_t)?,
            tan_phi: phi_degrees.to_radians().tan(),
            y0: yield_stress,
            h: 0.0,
            flow,
            derived: Derived::default(),
        }
        .derive())
    }

    /// Coulomb friction of a contact (eq. 50): $Y = 0$.
    ///
    /// # Errors
    /// As [`Law::new`].
    pub fn coulomb(k_n: f64, k_t: f64, phi_degrees: f64, flow: Flow) -> Result<Self, LawError> {
        Self::new(k_n, k_t, phi_degrees, 0.0, flow)
    }

    /// The same law with linear hardening ($H > 0$) or softening
    /// ($-k_T < H < 0$) of the yield stress, $Y(\gamma) = \max(Y_0 + H\gamma, 0)$.
    ///
    /// # Errors
    /// [`LawError::Hardening`] if $H \le -k_T$ or not finite.
    pub fn with_hardening(self, h: f64) -> Result<Self, LawError> {
        if !(h.is_finite() && h > -self.k_t) {
            return Err(LawError::Hardening {
                value: h,
                min: -self.k_t,
            });
        }
        Ok(Self { h, ..self }.derive())
    }

    /// The same friction, yield stress, hardening and flow rule with the
    /// stiffnesses $(k_N, k_T)$ in place of this law's: the law of one
    /// direction of an anisotropic model (eq. 60 with moduli
    /// $C_N(\mathbf n_c)$, $C_T(\mathbf n_c)$), or of one contact with its own
    /// stiffnesses (eq. 49). With this law's own stiffnesses it is this law,
    /// bit for bit.
    ///
    /// # Errors
    /// [`LawError::Stiffness`] unless $k_N, k_T > 0$ and finite,
    /// [`LawError::Hardening`] unless $H > -k_T$ for the new $k_T$.
    pub fn with_stiffnesses(self, k_n: f64, k_t: f64) -> Result<Self, LawError> {
        Self {
            k_n: stiffness("k_N", k_n)?,
            k_t: stiffness("k_T", k_t)?,
            ..self
        }
        .with_hardening(self.h)
    }

    fn derive(self) -> Self {
        let h0 = self.k_t + self.tan_phi * self.k_n * self.mu_n();
        Self {
            derived: Derived {
                inv_k_n: 1.0 / self.k_n,
                inv_k_t: 1.0 / self.k_t,
                inv_tan_phi: 1.0 / self.tan_phi,
                h0,
                inv_h0: 1.0 / h0,
                inv_h: 1.0 / (h0 + self.h),
            },
            ..self
        }
    }

    /// $h_0 = \boldsymbol\nu\cdot\mathsf C\boldsymbol\mu = k_T + \tan\varphi\,k_N\mu_N$ (eqs. 55, 66),
    /// the plastic modulus without hardening.
    #[inline]
    pub(crate) fn h0(&self) -> f64 {
        self.derived.h0
    }

    /// $1/h_0$.
    #[inline]
    pub(crate) fn inv_h0(&self) -> f64 {
        self.derived.inv_h0
    }

    /// $1/h = 1/(h_0 + H)$, the inverse plastic modulus with the law's hardening (eqs. 55, 66).
    #[inline]
    pub(crate) fn inv_h(&self) -> f64 {
        self.derived.inv_h
    }

    /// $1/k_N$.
    #[inline]
    pub(crate) fn inv_k_n(&self) -> f64 {
        self.derived.inv_k_n
    }

    /// $1/k_T$.
    #[inline]
    pub(crate) fn inv_k_t(&self) -> f64 {
        self.derived.inv_k_t
    }

    /// $1/\tan\varphi$.
    #[inline]
    pub(crate) fn inv_tan_phi(&self) -> f64 {
        self.derived.inv_tan_phi
    }

    /// Normal stiffness $k_N$ (or $C_N$).
    pub fn k_n(&self) -> f64 {
        self.k_n
    }
    /// Tangential stiffness $k_T$ (or $C_T$).
    pub fn k_t(&self) -> f64 {
        self.k_t
    }
    /// Friction coefficient $\tan\varphi$.
    pub fn tan_phi(&self) -> f64 {
        self.tan_phi
    }
    /// Initial yield stress $Y_0$.
    pub fn yield_stress(&self) -> f64 {
        self.y0
    }
    /// Hardening modulus $H$.
    pub fn hardening(&self) -> f64 {
        self.h
    }
    /// The flow rule.
    pub fn flow(&self) -> Flow {
        self.flow
    }

    /// $\mu_N$ of the flow rule: $\tan\varphi$ (associated) or $0$.
    #[inline]
    pub fn mu_n(&self) -> f64 {
        match self.flow {
            Flow::Associated => self.tan_phi,
            Flow::NonAssociated => 0.0,
        }
    }

    /// The yield stress $Y(\gamma) = \max(Y_0 + H\gamma, 0)$.
    #[inline]
    pub fn yield_at(&self, gamma: f64) -> f64 {
        (self.y0 + self.h * gamma).max(0.0)
    }

    /// $dY/d\gamma$ just after $\gamma$: $H$, or $0$ once softening has
    /// brought $Y$ to zero.
    #[inline]
    pub fn slope_at(&self, gamma: f64) -> f64 {
        if self.h < 0.0 && self.y0 + self.h * gamma <= 0.0 {
            0.0
        } else {
            self.h
        }
    }

    /// The yield function (eqs. 50, 61), $\Phi = \|\mathbf s_T\| - \tan\varphi\,p - Y(\gamma)$
    /// with $p$ = [`compressive`]$(s_N)$.
    #[inline]
    pub fn yield_function(&self, s_n: f64, s_t_norm: f64, gamma: f64) -> f64 {
        s_t_norm - self.tan_phi * compressive(s_n) - self.yield_at(gamma)
    }
}

/// Where the update finds the law of direction `d`: one [`Law`] for every
/// direction, or a slice with one per direction (an anisotropic model,
/// [`super::Model::microplane_directional`], [`super::Model::from_network`]).
/// The hot loop is generic over it, so that a model with one law runs the
/// code it ran before the slice existed.
pub(crate) trait Laws {
    /// The law of direction `d`.
    fn at(&self, d: usize) -> &Law;
}

impl Laws for Law {
    #[inline(always)]
    fn at(&self, _: usize) -> &Law {
        self
    }
}

impl Laws for [Law] {
    #[inline(always)]
    fn at(&self, d: usize) -> &Law {
        &self[d]
    }
}
