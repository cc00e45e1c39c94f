//! Directional studies of driven material points: where over the directions
//! the inelastic activity of a path ends up — the accumulated sliding
//! multiplier $\gamma$ (eqs. 63–65) and the opening $g$ of planes that have
//! lost contact (the apex policy of [`mohr_core::plasticity::kernel`]) — and
//! the paper's §4.3 example (Figs. 9–11) built on it.
//!
//! Both measures are strains of the direction: $\gamma$ is the length of the
//! tangential plastic strain ($\lVert\boldsymbol\mu_T\rVert = 1$, $\mu_N = 0$)
//! and $g$ the normal strain by which the plane is open, so their sum
//! ([`Measure::Both`]) is the total inelastic strain of the direction in the
//! $\ell^1$ sense.

use mohr_core::driver::{DriveError, History, LoadPath, Options, drive, standard};
use mohr_core::plasticity::{Flow, Law, LawError, Model};
use mohr_core::projection::normal_tangential_parts;
use mohr_core::{NormalTangential, SplitError, Tensor2, Vector};
use mohr_quadrature::{QuadratureError, Rule, registry};
use thiserror::Error;

/// A per-direction quantity of a [`Distribution`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measure {
    /// The accumulated sliding multiplier $\gamma$.
    Sliding,
    /// The opening $g$.
    Opening,
    /// Sliding and opening together, $\gamma + g$.
    Both,
}

impl Measure {
    /// The three measures, in this order.
    pub const ALL: [Measure; 3] = [Measure::Sliding, Measure::Opening, Measure::Both];

    /// A short label for tables and legends.
    pub fn label(self) -> &'static str {
        match self {
            Measure::Sliding => "sliding γ",
            Measure::Opening => "opening g",
            Measure::Both => "sliding + opening γ + g",
        }
    }
}

/// The direction where a measure is largest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// Index of the direction.
    pub index: usize,
    /// The unit direction.
    pub direction: [f64; 3],
    /// The value there.
    pub value: f64,
}

/// The final per-direction state of a driven path with the rule's weights
/// (summing to one over the directions given).
#[derive(Debug, Clone, PartialEq)]
pub struct Distribution {
    /// Unit directions, one of each antipodal pair.
    pub directions: Vec<[f64; 3]>,
    /// Their weights, summing to one.
    pub weights: Vec<f64>,
    /// Final $\gamma$ per direction.
    pub gamma: Vec<f64>,
    /// Final opening $g$ per direction.
    pub opening: Vec<f64>,
}

/// The angle in degrees, in $[0°, 90°]$, between the plane normal `n` and the
/// `axis` (both unit): $\arccos|\mathbf n\cdot\mathbf a|$, the same for $\pm\mathbf n$.
pub fn angle_to_axis(n: &[f64; 3], axis: &[f64; 3]) -> f64 {
    let c: f64 = n.iter().zip(axis).map(|(a, b)| a * b).sum();
    c.abs().min(1.0).acos().to_degrees()
}

impl Distribution {
    /// The final state of `history`, driven on the directions of `rule`.
    ///
    /// # Errors
    /// [`StudyError::Mismatch`] if the rule and the history differ in size.
    pub fn new(history: &History<3, 6>, rule: &Rule<3>) -> Result<Self, StudyError> {
        if rule.len() != history.directions.len() {
            return Err(StudyError::Mismatch {
                rule: rule.len(),
                history: history.directions.len(),
            });
        }
        Ok(Self {
            directions: history.directions.clone(),
            weights: rule.weights().to_vec(),
            gamma: history.gamma.clone(),
            opening: history.opening.clone(),
        })
    }

    /// The value of `measure` at direction `i`.
    pub fn value(&self, measure: Measure, i: usize) -> f64 {
        match measure {
            Measure::Sliding => self.gamma[i],
            Measure::Opening => self.opening[i],
            Measure::Both => self.gamma[i] + self.opening[i],
        }
    }

    /// The mean of `measure` over the sphere, $\sum_c w_c\,m_c$.
    pub fn mean(&self, measure: Measure) -> f64 {
        (0..self.weights.len())
            .map(|i| self.weights[i] * self.value(measure, i))
            .sum()
    }

    /// The direction of the largest `measure` (the first one on ties).
    pub fn peak(&self, measure: Measure) -> Peak {
        let mut best = 0;
        for i in 1..self.directions.len() {
            if self.value(measure, i) > self.value(measure, best) {
                best = i;
            }
        }
        Peak {
            index: best,
            direction: self.directions[best],
            value: self.value(measure, best),
        }
    }

    /// The index of direction `n` (or of $-\mathbf n$), to 1e-12.
    pub fn find(&self, n: &[f64; 3]) -> Option<usize> {
        self.directions.iter().position(|d| {
            let dot: f64 = d.iter().zip(n).map(|(a, b)| a * b).sum();
            (dot.abs() - 1.0).abs() <= 1e-12
        })
    }

    /// The directions within `half_width` degrees of the loading plane
    /// $x_1x_2$ as `(θ, value)`: $\theta = \operatorname{atan2}(n_2, n_1)$ in degrees of
    /// both $\pm\mathbf n$ (so the profile covers the full circle), sorted by $\theta$.
    pub fn in_plane(&self, measure: Measure, half_width: f64) -> Vec<(f64, f64)> {
        let band = half_width.to_radians().sin();
        let mut out = Vec::new();
        for (i, n) in self.directions.iter().enumerate() {
            if n[2].abs() <= band {
                let theta = n[1].atan2(n[0]).to_degrees();
                let v = self.value(measure, i);
                out.push((theta, v));
                out.push((
                    if theta > 0.0 {
                        theta - 180.0
                    } else {
                        theta + 180.0
                    },
                    v,
                ));
            }
        }
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        out
    }
}

/// Why a study could not be run.
#[derive(Debug, Error)]
pub enum StudyError {
    /// The material constants are not admissible.
    #[error(transparent)]
    Split(#[from] SplitError),
    /// The law's parameters are not admissible.
    #[error(transparent)]
    Law(#[from] LawError),
    /// The quadrature rule is unknown or not antipodal.
    #[error(transparent)]
    Rule(#[from] QuadratureError),
    /// The model could not be built on the rule.
    #[error(transparent)]
    Geometry(#[from] mohr_core::plasticity::GeometryError),
    /// The driver failed.
    #[error(transparent)]
    Drive(#[from] DriveError),
    /// A history from another rule.
    #[error("the rule has {rule} directions but the history {history}")]
    Mismatch {
        /// Directions of the rule.
        rule: usize,
        /// Directions of the history.
        history: usize,
    },
}

/// The model problems of the paper's Fig. 9.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Problem {
    /// Plane-strain uniaxial compression along $x_1$ ([`standard::plane_strain_uniaxial_compression`]).
    UniaxialCompression,
    /// Confined simple shear in the $x_1x_2$ plane ([`standard::confined_simple_shear`]).
    SimpleShear,
}

impl Problem {
    /// Both problems.
    pub const ALL: [Problem; 2] = [Problem::UniaxialCompression, Problem::SimpleShear];

    /// The load path of the example.
    pub fn path(self) -> LoadPath {
        match self {
            Problem::UniaxialCompression => {
                standard::plane_strain_uniaxial_compression(AXIAL_STRAIN, STEPS, 0)
            }
            Problem::SimpleShear => standard::confined_simple_shear(SHEAR_STRAIN, STEPS, 0),
        }
    }

    /// A short name.
    pub fn name(self) -> &'static str {
        match self {
            Problem::UniaxialCompression => "uniaxial compression",
            Problem::SimpleShear => "simple shear",
        }
    }
}

/// Young's modulus of §4.3, N/mm².
pub const YOUNG: f64 = 30000.0;
/// Friction angle of §4.3, degrees.
pub const FRICTION: f64 = 30.0;
/// Poisson's ratios studied: inside the N–T range $-1 \le \nu \le 1/4$ (eq. 42), $C_T > 0$.
pub const POISSON: [f64; 3] = [0.0, 0.1, 0.2];
/// The rule: 601 directions, 20 of them in the loading plane (about 9° apart),
/// fine enough to tell 45° from 90° and to resolve the kinks of the distributions.
pub const RULE: &str = "lebedev:59";
/// Total axial strain $\varepsilon_{11}$ of the uniaxial compression.
pub const AXIAL_STRAIN: f64 = -2e-3;
/// Engineering shear strain $2\varepsilon_{12}$ of the simple shear.
pub const SHEAR_STRAIN: f64 = 4e-3;
/// A finer rule to check [`RULE`] against: 2905 directions, 44 in the plane.
pub const FINE_RULE: &str = "lebedev:131";
/// Steps of each path.
pub const STEPS: usize = 20;
/// The loading axis $x_1$ of both problems (the compression axis; the shear direction).
pub const LOAD_AXIS: [f64; 3] = [1.0, 0.0, 0.0];

/// One run of the example.
#[derive(Debug, Clone)]
pub struct Case {
    /// The problem.
    pub problem: Problem,
    /// Poisson's ratio.
    pub nu: f64,
    /// The microplane moduli (eq. 44).
    pub moduli: NormalTangential,
    /// The step history.
    pub history: History<3, 6>,
    /// The final distribution over the directions.
    pub distribution: Distribution,
}

impl Case {
    /// The final strain tensor (tensor components).
    pub fn final_strain(&self) -> [[f64; 3]; 3] {
        let mut e = [[0.0; 3]; 3];
        if let Some(r) = self.history.records.last() {
            let t = mohr_core::mandel::to_tensor2::<3, 6>(&r.strain);
            for (i, row) in e.iter_mut().enumerate() {
                for (j, x) in row.iter_mut().enumerate() {
                    *x = t[(i, j)];
                }
            }
        }
        e
    }

    /// The final strain vector of direction `n` split as in eq. 29:
    /// $(\varepsilon_N, \lVert\boldsymbol\varepsilon_T\rVert)$.
    pub fn strain_split(&self, n: &[f64; 3]) -> (f64, f64) {
        let e = self.final_strain();
        let n = Vector::<3>::from(*n);
        let v = Tensor2::<3>::from_fn(|i, j| e[i][j]) * n;
        let (e_n, e_t) = normal_tangential_parts(&n, &v);
        (e_n, e_t.norm())
    }
}

/// The §4.3 microplane law for Poisson's ratio `nu`: $E = 30000$ N/mm²,
/// $\varphi = 30°$, $Y = 0$, $\mu_N = 0$, $\boldsymbol\mu_T = \boldsymbol\nu_T$.
///
/// # Errors
/// [`StudyError`] for a $\nu$ outside the N–T range.
pub fn law(nu: f64) -> Result<(NormalTangential, Law), StudyError> {
    let c = NormalTangential::from_young_poisson(YOUNG, nu)?;
    Ok((
        c,
        Law::new(c.c_n, c.c_t, FRICTION, 0.0, Flow::NonAssociated)?,
    ))
}

/// Runs `problem` at Poisson's ratio `nu` on the antipodal half of `rule`.
///
/// # Errors
/// [`StudyError`] from the law, the rule or the driver.
pub fn run(problem: Problem, nu: f64, rule: &Rule<3>) -> Result<Case, StudyError> {
    let dirs = rule.directions()?;
    let (moduli, law) = law(nu)?;
    let model = Model::microplane_on_rule(dirs, law)?;
    let history = drive(&model, &problem.path(), &Options::default(), None)?;
    let distribution = Distribution::new(&history, dirs)?;
    Ok(Case {
        problem,
        nu,
        moduli,
        history,
        distribution,
    })
}

/// The example of §4.3: both problems at each of [`POISSON`] on [`RULE`].
#[derive(Debug, Clone)]
pub struct Example43 {
    /// Uniaxial compression cases, then simple shear, each by increasing $\nu$.
    pub cases: Vec<Case>,
}

/// A statement of §4.3 checked on one measure.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    /// The problem.
    pub problem: Problem,
    /// The measure.
    pub measure: Measure,
    /// Angle of the peak direction to the loading axis, per $\nu$ (degrees).
    pub peak_angles: [f64; 3],
    /// Mean over the sphere, per $\nu$.
    pub means: [f64; 3],
    /// Peak value, per $\nu$.
    pub peaks: [f64; 3],
    /// Whether the location statement holds for every $\nu$: the peak within
    /// [`ANGLE_TOLERANCE`] of 90° (compression) or of 45° (shear).
    pub location_holds: bool,
    /// Whether the mean grows with $\nu$ (by more than [`GROWTH_MARGIN`], relative).
    pub growth_holds: bool,
}

/// Tolerance on the angle of a peak, degrees: half the ≈9° spacing of
/// [`RULE`]'s directions in the loading plane.
pub const ANGLE_TOLERANCE: f64 = 4.5;

/// Relative change of a mean that counts as growth: far above the rounding
/// of a sum of a few hundred terms ($\sim 10^{-14}$), far below any physical change.
pub const GROWTH_MARGIN: f64 = 1e-9;

impl Example43 {
    /// Runs all six cases.
    ///
    /// # Errors
    /// [`StudyError`] from any run.
    pub fn run() -> Result<Self, StudyError> {
        Self::run_on(RULE)
    }

    /// Runs all six cases on the rule named `rule` (e.g. a finer one, to
    /// check that [`RULE`] has converged).
    ///
    /// # Errors
    /// [`StudyError`] from the rule lookup or any run.
    pub fn run_on(rule: &str) -> Result<Self, StudyError> {
        let rule = registry::sphere(rule)?;
        let mut cases = Vec::new();
        for problem in Problem::ALL {
            for nu in POISSON {
                cases.push(run(problem, nu, &rule)?);
            }
        }
        Ok(Self { cases })
    }

    /// The three cases of `problem`, by increasing $\nu$.
    pub fn cases(&self, problem: Problem) -> impl Iterator<Item = &Case> {
        self.cases.iter().filter(move |c| c.problem == problem)
    }

    /// The paper's statements on `problem`, checked on `measure`.
    pub fn verdict(&self, problem: Problem, measure: Measure) -> Verdict {
        let mut v = Verdict {
            problem,
            measure,
            peak_angles: [0.0; 3],
            means: [0.0; 3],
            peaks: [0.0; 3],
            location_holds: true,
            growth_holds: true,
        };
        let target = match problem {
            Problem::UniaxialCompression => 90.0,
            Problem::SimpleShear => 45.0,
        };
        for (k, case) in self.cases(problem).enumerate().take(3) {
            let d = &case.distribution;
            let peak = d.peak(measure);
            v.peak_angles[k] = angle_to_axis(&peak.direction, &LOAD_AXIS);
            v.peaks[k] = peak.value;
            v.means[k] = d.mean(measure);
            v.location_holds &=
                peak.value > 0.0 && (v.peak_angles[k] - target).abs() <= ANGLE_TOLERANCE;
        }
        // Grows: by more than rounding (the means are sums of ~600 terms).
        let grows = |a: f64, b: f64| b > a + GROWTH_MARGIN * a.abs().max(b.abs());
        v.growth_holds = grows(v.means[0], v.means[1]) && grows(v.means[1], v.means[2]);
        v
    }
}
