//! The paper's §4.3 example (Figs. 9–11), stated and checked: plane-strain
//! uniaxial compression and confined simple shear of the Drucker–Prager
//! microplane model ($E = 30000$ N/mm², $\varphi = 30°$, $Y = 0$,
//! $\nu = 0, 0.1, 0.2$), and the paper's statements on where over the
//! directions the sliding multiplier $\gamma$ and the opening $g$ peak and how
//! their means grow with $\nu$, each turned into a [`Verdict`].
//!
//! The post-processing of a driven path (the [`Distribution`] over the
//! directions, its peaks and means, the angle to an axis) is mohr-core's
//! [`mohr_core::driver`]; this module holds only the paper's statements.
//!
//! ```no_run
//! use mohr_core::driver::Measure;
//! use mohr_verify::example43::{Example43, Problem};
//!
//! let ex = Example43::run()?;
//! let v = ex.verdict(Problem::UniaxialCompression, Measure::Opening);
//! assert!(v.location_holds);
//! # Ok::<(), mohr_verify::example43::Example43Error>(())
//! ```

use mohr_core::driver::{
    Distribution, DistributionError, DriveError, History, LoadPath, Measure, Options,
    angle_to_axis, drive, standard,
};
use mohr_core::plasticity::{Law, Model};
use mohr_core::{Material, MaterialError, NormalTangential};
use mohr_quadrature::{QuadratureError, Rule, registry};
use thiserror::Error;

/// Why the example could not be run.
#[derive(Debug, Error)]
pub enum Example43Error {
    /// The material constants are not admissible (a ν outside the N–T range).
    #[error(transparent)]
    Material(#[from] MaterialError),
    /// The quadrature rule is unknown or not antipodal.
    #[error(transparent)]
    Rule(#[from] QuadratureError),
    /// The model could not be built on the rule.
    #[error(transparent)]
    Geometry(#[from] mohr_core::plasticity::GeometryError),
    /// The driver failed.
    #[error(transparent)]
    Drive(#[from] DriveError),
    /// The history does not belong to the rule.
    #[error(transparent)]
    Distribution(#[from] DistributionError),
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
    pub distribution: Distribution<3>,
}

/// The §4.3 microplane law for Poisson's ratio `nu`: $E = 30000$ N/mm²,
/// $\varphi = 30°$, $Y = 0$, $\mu_N = 0$, $\boldsymbol\mu_T = \boldsymbol\nu_T$.
///
/// # Errors
/// [`Example43Error`] for a $\nu$ outside the N–T range.
pub fn law(nu: f64) -> Result<(NormalTangential, Law), Example43Error> {
    // Y = 0 and non-associated flow (μ_N = 0) are Material's defaults.
    let m = Material::new(YOUNG, nu, FRICTION);
    Ok((m.moduli()?, m.law()?))
}

/// Runs `problem` at Poisson's ratio `nu` on the antipodal half of `rule`.
///
/// # Errors
/// [`Example43Error`] from the law, the rule or the driver.
pub fn run(problem: Problem, nu: f64, rule: &Rule<3>) -> Result<Case, Example43Error> {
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
    /// [`Example43Error`] from any run.
    pub fn run() -> Result<Self, Example43Error> {
        Self::run_on(RULE)
    }

    /// Runs all six cases on the rule named `rule` (e.g. a finer one, to
    /// check that [`RULE`] has converged).
    ///
    /// # Errors
    /// [`Example43Error`] from the rule lookup or any run.
    pub fn run_on(rule: &str) -> Result<Self, Example43Error> {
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

#[cfg(test)]
mod tests {
    use super::*;

    /// `x` to three significant digits: far coarser than rounding, fine enough
    /// that a change of the kernel that moves a mean or a peak shows.
    fn sig3(x: f64) -> String {
        format!("{x:.2e}")
    }

    /// `f(x)`, checked to be the same string at `x` moved by `eps` either way:
    /// no value sits at a rounding boundary, so rounding-level changes cannot move the table.
    fn stable(x: f64, eps: f64, f: &dyn Fn(f64) -> String) -> String {
        let s = f(x);
        assert_eq!(
            (f(x - eps), f(x + eps)),
            (s.clone(), s.clone()),
            "{x} is at a rounding boundary"
        );
        s
    }

    /// The verdict table of §4.3, rounded: peak angles to whole degrees (the
    /// rule's in-plane directions are ≈9° apart, so a rounding-level change
    /// cannot move them, a different peak direction does), means and peaks to
    /// three significant digits, and both verdicts.
    fn verdict_table(ex: &Example43) -> String {
        let mut out = String::from(
            "| problem | measure | peak angle (°) per ν | mean per ν | peak per ν | location | growth |\n\
             |---|---|---|---|---|---|---|\n",
        );
        for problem in Problem::ALL {
            for measure in Measure::ALL {
                let v = ex.verdict(problem, measure);
                let join = |xs: [f64; 3], f: &dyn Fn(f64) -> String| {
                    xs.map(|x| stable(x, 1e-9 * x.abs().max(1.0), f)).join(", ")
                };
                out.push_str(&format!(
                    "| {} | {} | {} | {} | {} | {} | {} |\n",
                    problem.name(),
                    measure.label(),
                    join(v.peak_angles, &|a| format!("{:.0}", a.abs())),
                    join(v.means, &sig3),
                    join(v.peaks, &sig3),
                    v.location_holds,
                    v.growth_holds,
                ));
            }
        }
        out
    }

    #[test]
    fn verdicts_snapshot() {
        let ex = Example43::run().expect("the example runs");
        insta::assert_snapshot!("example43_verdicts", verdict_table(&ex));
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        // ν = 0.3 is outside the N–T range −1 ≤ ν ≤ 1/4 (eq. 42).
        assert!(
            matches!(
                law(0.3),
                Err(Example43Error::Material(MaterialError::PoissonOutsideSplit { nu })) if nu == 0.3
            ),
            "{:?}",
            law(0.3).err()
        );
        // A Monte Carlo rule is not antipodal: no direction set to run on.
        let rule = registry::sphere("montecarlo:10:seed=1").expect("valid name");
        let err = run(Problem::SimpleShear, 0.2, &rule).expect_err("not antipodal");
        assert!(
            matches!(
                err,
                Example43Error::Rule(QuadratureError::NotAntipodal { points: 10, .. })
            ),
            "{err:?}"
        );
        assert!(matches!(
            Example43::run_on("lebedev:18"),
            Err(Example43Error::Rule(QuadratureError::BadName { .. }))
        ));
    }
}
