//! The controls of the Newton iteration ([`Options`]) and why they cannot be
//! used ([`OptionsError`]).

use thiserror::Error;

#[cfg(doc)]
use super::stress_scale;

/// Controls of the Newton iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Convergence when the residual on the stress-controlled components,
    /// $\lVert\mathbf r\rVert_\infty$, is at most `tolerance` times each of two stress
    /// scales: the path's [`stress_scale`] $S$ (fixed: the largest prescribed
    /// stress and the smallest elastic stiffness times the largest prescribed
    /// strain), and the current state's $\max(\lVert\boldsymbol\sigma\rVert_\infty, |\text{prescribed}|,
    /// \max|\mathcal C^{el}|\,\lVert\boldsymbol\varepsilon\rVert_\infty)$. A finite number in $(0, 1)$.
    pub tolerance: f64,
    /// Newton iterations allowed per (sub-)step, 1 to [`Options::MAX_ITERATIONS`].
    pub max_iterations: usize,
    /// Halvings allowed per step (at most $2^{\text{max\_cuts}}$ sub-steps), at most
    /// [`Options::MAX_CUTS`].
    pub max_cuts: u32,
}

impl Options {
    /// The most Newton iterations per (sub-)step [`Options::check`] accepts.
    pub const MAX_ITERATIONS: usize = 10_000;
    /// The most halvings per step [`Options::check`] accepts: $2^{30}$ sub-steps.
    pub const MAX_CUTS: u32 = 30;

    /// Checks that the options can be used.
    ///
    /// # Errors
    /// [`OptionsError`] naming the field out of its range.
    pub fn check(&self) -> Result<(), OptionsError> {
        if !(self.tolerance > 0.0 && self.tolerance < 1.0) {
            return Err(OptionsError::Tolerance(self.tolerance));
        }
        if self.max_iterations == 0 || self.max_iterations > Self::MAX_ITERATIONS {
            return Err(OptionsError::Iterations(self.max_iterations));
        }
        if self.max_cuts > Self::MAX_CUTS {
            return Err(OptionsError::Cuts(self.max_cuts));
        }
        Ok(())
    }
}

/// [`Options`] that cannot be used.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum OptionsError {
    /// A tolerance that is not a number in $(0, 1)$.
    #[error("Options::tolerance is {0}; give a number between 0 and 1 (exclusive), e.g. 1e-10")]
    Tolerance(f64),
    /// No iterations allowed, or more than [`Options::MAX_ITERATIONS`].
    #[error(
        "Options::max_iterations is {0}; give 1 to {max} (Newton converges in a few when it converges)",
        max = Options::MAX_ITERATIONS
    )]
    Iterations(usize),
    /// More halvings than [`Options::MAX_CUTS`].
    #[error(
        "Options::max_cuts is {0}; give at most {max} (2^{max} sub-steps per step)",
        max = Options::MAX_CUTS
    )]
    Cuts(u32),
}

impl Default for Options {
    fn default() -> Self {
        Self {
            tolerance: 1e-10,
            max_iterations: 25,
            max_cuts: 8,
        }
    }
}
