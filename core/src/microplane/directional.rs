//! One direction of an anisotropic microplane model: the interface between a
//! calibration from a contact network (which computes these) and the
//! plastic [`Model`](crate::plasticity::Model) (which is built from them).
//!
//! With direction-dependent moduli the elastic tensor of eq. 47 becomes
//! $\mathcal C = D\sum_c w_c\,[C_N(\mathbf n_c)\,\mathbf N_c\otimes\mathbf N_c +
//! C_T(\mathbf n_c)\,\mathbf T_c^T\cdot\mathbf T_c]$, the weights $w_c$
//! summing to one; isotropic moduli are the case $C_N$, $C_T$ constant.

/// A rule direction with its own microplane moduli: unit normal
/// $\mathbf n_c$, weight $w_c$ (the weights of a model sum to one) and moduli
/// $C_N(\mathbf n_c)$, $C_T(\mathbf n_c)$ (eq. 47 with direction-dependent moduli).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DirectionalModuli<const D: usize> {
    /// Unit normal $\mathbf n_c$.
    pub normal: [f64; D],
    /// Weight $w_c$.
    pub weight: f64,
    /// Normal modulus $C_N(\mathbf n_c)$.
    pub c_n: f64,
    /// Tangential modulus $C_T(\mathbf n_c)$.
    pub c_t: f64,
}
