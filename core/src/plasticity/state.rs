//! The per-direction internal variables of a [`Model`](super::Model) (eqs. 48, 59).

use super::kernel::Branch;
use crate::tensor::tensor2::Vector;

/// The per-direction internal variables of a model, stored as a structure of
/// arrays (one contiguous array per variable).
#[derive(Debug, Clone, PartialEq)]
pub struct State<const D: usize> {
    /// Plastic normal parts $e^{pl}_N$ (eqs. 48, 59).
    pub pl_n: Vec<f64>,
    /// Plastic tangential parts $\mathbf e^{pl}_T$.
    pub pl_t: Vec<Vector<D>>,
    /// Accumulated plastic multipliers $\gamma$.
    pub gamma: Vec<f64>,
    /// Increments $\Delta\gamma$ of the last step.
    pub dgamma: Vec<f64>,
    /// Openings $g \ge 0$ (zero unless open).
    pub opening: Vec<f64>,
    /// Branch of the last step.
    pub branch: Vec<Branch>,
}

/// The committed variables a step reads, borrowed: $e^{pl}_N$, $\mathbf e^{pl}_T$
/// and $\gamma$ of every direction (eqs. 59, 64; the rest of a [`State`] —
/// $\Delta\gamma$, the opening and the branch — is an output of each step,
/// never read by the next). For a caller whose state lives in its own arrays
/// (a NumPy row, a UMAT's `STATEV`): [`Model::stress_from`](super::Model::stress_from)
/// and [`Model::stress_tangent_from`](super::Model::stress_tangent_from)
/// read them in place, with the bits [`State::committed`] gives for the
/// same values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Committed<'a, const D: usize> {
    pub(super) pl_n: &'a [f64],
    /// $D$ floats per direction, direction-major.
    pub(super) pl_t: &'a [f64],
    pub(super) gamma: &'a [f64],
}

impl<'a, const D: usize> Committed<'a, D> {
    /// The variables of $n$ directions: `pl_n` and `gamma` of $n$ floats,
    /// `pl_t` of $nD$ (the $D$ components of direction 0, then of direction
    /// 1, …); `None` if the lengths disagree.
    pub fn new(pl_n: &'a [f64], pl_t: &'a [f64], gamma: &'a [f64]) -> Option<Self> {
        (gamma.len() == pl_n.len() && pl_t.len() == D * pl_n.len()).then_some(Self {
            pl_n,
            pl_t,
            gamma,
        })
    }

    /// Number of directions.
    pub fn len(&self) -> usize {
        self.pl_n.len()
    }

    /// Whether there are no directions.
    pub fn is_empty(&self) -> bool {
        self.pl_n.is_empty()
    }

    /// $e^{pl}_N$ of every direction.
    pub fn pl_n(&self) -> &'a [f64] {
        self.pl_n
    }

    /// $\mathbf e^{pl}_T$ of every direction: $D$ floats each, direction-major.
    pub fn pl_t(&self) -> &'a [f64] {
        self.pl_t
    }

    /// $\gamma$ of every direction.
    pub fn gamma(&self) -> &'a [f64] {
        self.gamma
    }
}

impl<const D: usize> State<D> {
    /// The variables of this state that the next step reads, borrowed
    /// ([`Committed`]).
    pub fn committed(&self) -> Committed<'_, D> {
        Committed {
            pl_n: &self.pl_n,
            pl_t: bytemuck::cast_slice(&self.pl_t),
            gamma: &self.gamma,
        }
    }

    /// The virgin state of `n` directions.
    pub fn new(n: usize) -> Self {
        Self {
            pl_n: vec![0.0; n],
            pl_t: vec![Vector::<D>::zeros(); n],
            gamma: vec![0.0; n],
            dgamma: vec![0.0; n],
            opening: vec![0.0; n],
            branch: vec![Branch::Elastic; n],
        }
    }

    /// Number of directions.
    pub fn len(&self) -> usize {
        self.gamma.len()
    }

    /// Whether there are no directions.
    pub fn is_empty(&self) -> bool {
        self.gamma.is_empty()
    }

    /// Whether direction `i` is open: its opening is positive, $g_i > 0$ (the
    /// one definition of "open"). A direction whose return reached the apex
    /// exactly, with $g = 0$ (branch [`Branch::Open`], zero traction), is not.
    ///
    /// # Panics
    /// If `i` is not a direction of this state.
    #[inline]
    pub fn is_open(&self, i: usize) -> bool {
        self.opening[i] > 0.0
    }

    /// Fractions of directions (by count) that slid ([`Branch::Sliding`]) and
    /// that are open ([`State::is_open`], $g > 0$) after the last step. A
    /// direction that reached the apex exactly ($g = 0$) counts as neither.
    /// A state that is not finite ([`State::is_finite`]; a non-finite strain
    /// given to the unchecked update) has no fractions: both are NaN.
    pub fn fractions(&self) -> (f64, f64) {
        if !self.is_finite() {
            return (f64::NAN, f64::NAN);
        }
        let n = self.len().max(1) as f64;
        let sliding = self
            .branch
            .iter()
            .filter(|&&b| b == Branch::Sliding)
            .count();
        let open = (0..self.len()).filter(|&i| self.is_open(i)).count();
        (sliding as f64 / n, open as f64 / n)
    }
}

#[cfg(test)]
mod tests {
    use super::{Branch, State};

    /// "Open" is $g > 0$, not the branch: a direction that reached the apex
    /// exactly ($g = 0$) counts as neither sliding nor open.
    #[test]
    fn open_means_a_positive_opening() {
        let mut s = State::<3>::new(4);
        s.branch = vec![Branch::Sliding, Branch::Open, Branch::Open, Branch::Elastic];
        s.opening = vec![0.0, 2e-7, 0.0, 0.0];
        assert!(!s.is_open(0) && s.is_open(1) && !s.is_open(2) && !s.is_open(3));
        assert_eq!(s.fractions(), (0.25, 0.25));
    }

    /// The borrowed committed variables need $n$, $nD$ and $n$ values, and
    /// a state's own are those.
    #[test]
    fn committed_lengths_must_agree() {
        use super::Committed;
        let (a, b, c) = ([0.0; 4], [0.0; 12], [0.0; 3]);
        assert!(Committed::<3>::new(&a, &b, &a).is_some_and(|x| x.len() == 4));
        assert!(
            Committed::<3>::new(&a, &b, &c).is_none(),
            "gamma of 3, not 4"
        );
        assert!(
            Committed::<3>::new(&a, &b[..11], &a).is_none(),
            "pl_t of 11, not 12"
        );
        assert!(
            Committed::<2>::new(&a, &b, &a).is_none(),
            "pl_t of 12, not 8"
        );
        assert!(Committed::<2>::new(&[], &[], &[]).is_some_and(|x| x.is_empty()));
        let mut s = State::<3>::new(2);
        s.pl_t[1][2] = 5.0;
        s.gamma[0] = 1.5;
        let k = s.committed();
        assert_eq!(k.pl_t(), &[0.0, 0.0, 0.0, 0.0, 0.0, 5.0]);
        assert_eq!((k.pl_n(), k.gamma()), (&[0.0, 0.0][..], &[1.5, 0.0][..]));
    }

    /// A NaN state (what the unchecked update writes for a NaN strain) is
    /// neither open nor closed: its fractions are NaN, not "100 % open".
    #[test]
    fn a_nan_state_has_no_fractions() {
        let mut s = State::<3>::new(2);
        s.branch = vec![Branch::Open, Branch::Open];
        s.opening = vec![f64::INFINITY, 1.0];
        s.pl_n = vec![f64::NAN, 0.0];
        let (sliding, open) = s.fractions();
        assert!(sliding.is_nan() && open.is_nan(), "{sliding} {open}");
    }
}
