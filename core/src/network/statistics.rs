//! The distribution of a per-contact length (branch lengths $\|\mathbf l^c\|$,
//! particle radii $r_1, r_2$): moments, quantiles and an equal-width histogram.

use super::error::NetworkError;
use super::fabric::Network;

/// The quantile levels of [`Summary::quantiles`].
pub const LEVELS: [f64; 5] = [0.05, 0.25, 0.5, 0.75, 0.95];

/// An equal-width histogram on $[\min, \max]$ (the last bin closed).
#[derive(Debug, Clone, PartialEq)]
pub struct Histogram {
    /// The $n + 1$ bin edges.
    pub edges: Vec<f64>,
    /// The $n$ counts.
    pub counts: Vec<usize>,
}

/// The summary of a sample $x_1, \dots, x_n$.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// $n$.
    pub count: usize,
    /// The smallest value.
    pub min: f64,
    /// The largest value.
    pub max: f64,
    /// The mean $\bar x$.
    pub mean: f64,
    /// The population standard deviation $\big(\tfrac1n\sum_i(x_i - \bar x)^2\big)^{1/2}$.
    pub std: f64,
    /// The quantiles at [`LEVELS`], linearly interpolated between order
    /// statistics ($x_{(h)}$ at $h = 1 + (n-1)q$, Hyndman & Fan's type 7).
    pub quantiles: [f64; 5],
    /// The histogram.
    pub histogram: Histogram,
}

impl Summary {
    /// The summary of `values` with a histogram of `bins` bins.
    ///
    /// # Errors
    /// [`NetworkError::Empty`] for no values or no bins.
    pub fn of(values: &[f64], bins: usize) -> Result<Self, NetworkError> {
        if values.is_empty() || bins == 0 {
            return Err(NetworkError::Empty {
                what: "a length distribution",
            });
        }
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        let n = sorted.len();
        let (min, max) = (sorted[0], sorted[n - 1]);
        let mean = sorted.iter().sum::<f64>() / n as f64;
        let std = (sorted.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
        let quantiles = LEVELS.map(|q| {
            let h = (n - 1) as f64 * q;
            let (lo, frac) = (h.floor() as usize, h - h.floor());
            let hi = (lo + 1).min(n - 1);
            sorted[lo] + frac * (sorted[hi] - sorted[lo])
        });
        let width = (max - min) / bins as f64;
        let edges = (0..=bins).map(|i| min + width * i as f64).collect();
        let mut counts = vec![0; bins];
        for x in &sorted {
            let i = if width > 0.0 {
                (((x - min) / width) as usize).min(bins - 1)
            } else {
                0
            };
            counts[i] += 1;
        }
        Ok(Self {
            count: n,
            min,
            max,
            mean,
            std,
            quantiles,
            histogram: Histogram { edges, counts },
        })
    }
}

impl<const D: usize> Network<'_, D> {
    /// The distribution of the branch lengths $\|\mathbf l^c\|$, with a histogram of `bins` bins.
    ///
    /// # Errors
    /// [`NetworkError::Empty`] for `bins = 0`.
    pub fn branch_lengths(&self, bins: usize) -> Result<Summary, NetworkError> {
        let lengths: Vec<f64> = self
            .assembly()
            .contacts()
            .iter()
            .map(|c| c.length())
            .collect();
        Summary::of(&lengths, bins)
    }
}
