//! The checked update: [`Model::try_stress`] and [`Model::try_stress_tangent`]
//! refuse a strain that is not finite, and a step whose stress, state or
//! tangent is not (a strain so large that the result overflows), without
//! taking the step. They wrap the unchecked hot path ([`Model::stress`],
//! [`Model::stress_tangent`]), whose results they return bit for bit.
//!
//! The contract of the library boundary: every constructor of a [`Model`]
//! refuses non-finite or overflowing data ([`super::GeometryError`]), and
//! the checked update refuses what the constructors cannot see, the strain.
//! The unchecked update stays the hot path, for callers that guarantee
//! finite strains: the checks scan the strain, the stress and every internal
//! variable of the new state, which `core/benches/material_point.rs`
//! (`stress-checked` against `stress`, alternated A/B/A/B on a shared 2-core
//! machine) measured at 408–420 ns against 309–325 ns for `bazant-oh:21`
//! (21 directions, +25–35 %) and 48–53 µs against 43–50 µs for `lebedev:131`
//! (2905 directions, +7–12 %): too much to impose on every update of the
//! small rules the driver iterates on.

use super::model::Model;
use super::state::{Committed, State};
use crate::tensor::mandel::{Dim, MandelDim, MandelMatrix, MandelVector};
use thiserror::Error;

/// A step the checked update refuses; the state updated into is reset to the
/// committed one.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum UpdateError {
    /// A strain component that is NaN or infinite.
    #[error("strain component {component} (Mandel) is {value}; give a finite strain")]
    NonFiniteStrain {
        /// Its Mandel index.
        component: usize,
        /// The value given.
        value: f64,
    },
    /// A finite strain whose stress, state or tangent is not finite.
    #[error(
        "the step to a strain of magnitude {max_abs:e} overflows: its {what} is not finite; \
         give a strain small enough that the stiffness times the strain is a finite number"
    )]
    Overflow {
        /// The largest $|\varepsilon_a|$ of the strain given.
        max_abs: f64,
        /// `"stress"`, `"state"` or `"tangent"`.
        what: &'static str,
    },
}

/// Whether every value is finite, in one branch-free pass that the
/// compiler vectorizes ([`all_finite_in`] of one slice).
#[inline]
pub fn all_finite(values: &[f64]) -> bool {
    all_finite_in(&[values])
}

/// Whether every value of every slice of `parts` is finite, in one
/// branch-free pass that the compiler vectorizes (eight lanes, shared by the
/// slices, one reduction at the end): $0 \cdot x$ is $\pm 0$ for a finite $x$
/// and NaN for $\pm\infty$ or NaN, and a NaN survives every sum, so the
/// lanes sum to zero exactly when every value is finite. (An early-exit
/// `iter().all(f64::is_finite)` per variable cost about 990 instructions for
/// the state, stress and tangent of one 21-direction step.)
#[inline(always)]
pub fn all_finite_in(parts: &[&[f64]]) -> bool {
    let mut acc = [0.0_f64; 8];
    let mut tail = 0.0;
    for part in parts {
        let (chunks, rest) = part.as_chunks::<8>();
        for chunk in chunks {
            for l in 0..8 {
                acc[l] += 0.0 * chunk[l];
            }
        }
        for x in rest {
            tail += 0.0 * x;
        }
    }
    acc.iter().sum::<f64>() + tail == 0.0
}

impl<const D: usize> State<D> {
    /// Whether every internal variable is a finite number (a state reached
    /// by finite steps from [`State::new`] always is).
    pub fn is_finite(&self) -> bool {
        all_finite_in(&[
            &self.pl_n,
            bytemuck::cast_slice(&self.pl_t),
            &self.gamma,
            &self.dgamma,
            &self.opening,
        ])
    }
}

impl<const D: usize, const M: usize> Model<D, M>
where
    Dim<D>: MandelDim<M>,
{
    /// [`Model::stress`] for a strain from outside: the same stress (eqs. 57,
    /// 67) bit for bit, or an error if `eps` or the result is not finite.
    ///
    /// # Errors
    /// [`UpdateError`]; `to` is then a copy of `from` (the step is not taken).
    ///
    /// # Panics
    /// As [`Model::stress`].
    pub fn try_stress(
        &self,
        from: &State<D>,
        eps: &MandelVector<M>,
        to: &mut State<D>,
    ) -> Result<MandelVector<M>, UpdateError> {
        self.try_stress_from(from.committed(), eps, to)
            .inspect_err(|_| to.clone_from(from))
    }

    /// [`Model::stress_tangent`] for a strain from outside: the same stress
    /// and algorithmic tangent bit for bit, or an error if `eps`, the stress,
    /// the state or the tangent is not finite.
    ///
    /// # Errors
    /// [`UpdateError`]; `to` is then a copy of `from` and `tangent` is NaN.
    ///
    /// # Panics
    /// As [`Model::stress`].
    pub fn try_stress_tangent(
        &self,
        from: &State<D>,
        eps: &MandelVector<M>,
        to: &mut State<D>,
        tangent: &mut MandelMatrix<M>,
    ) -> Result<MandelVector<M>, UpdateError> {
        self.try_stress_tangent_from(from.committed(), eps, to, tangent)
            .inspect_err(|_| to.clone_from(from))
    }

    /// [`Model::try_stress`] from committed variables borrowed from the
    /// caller's own storage ([`Committed`], [`Model::stress_from`]): the
    /// same stress and new state bit for bit, or the same error.
    ///
    /// # Errors
    /// [`UpdateError`]; what `to` then holds is unspecified (there is no
    /// [`State`] to reset it to: a caller keeps its committed variables).
    ///
    /// # Panics
    /// As [`Model::stress_from`].
    pub fn try_stress_from(
        &self,
        from: Committed<'_, D>,
        eps: &MandelVector<M>,
        to: &mut State<D>,
    ) -> Result<MandelVector<M>, UpdateError> {
        finite_strain(eps)?;
        let s = self.stress_from(from, eps, to);
        refuse(to, eps, &s, &[]).map(|()| s)
    }

    /// [`Model::try_stress_tangent`] from committed variables borrowed from
    /// the caller's own storage ([`Committed`], [`Model::stress_tangent_from`]):
    /// the same stress, new state and tangent bit for bit, or the same error.
    ///
    /// # Errors
    /// [`UpdateError`]; `tangent` is then NaN and what `to` holds is
    /// unspecified (as [`Model::try_stress_from`]).
    ///
    /// # Panics
    /// As [`Model::stress_from`].
    pub fn try_stress_tangent_from(
        &self,
        from: Committed<'_, D>,
        eps: &MandelVector<M>,
        to: &mut State<D>,
        tangent: &mut MandelMatrix<M>,
    ) -> Result<MandelVector<M>, UpdateError> {
        finite_strain(eps).inspect_err(|_| tangent.fill(f64::NAN))?;
        let s = self.stress_tangent_from(from, eps, to, tangent);
        refuse(to, eps, &s, tangent.as_slice())
            .map(|()| s)
            .inspect_err(|_| tangent.fill(f64::NAN))
    }
}

/// `Ok` if every strain component is finite (one branch-free pass); else
/// the first that is not.
fn finite_strain<const M: usize>(eps: &MandelVector<M>) -> Result<(), UpdateError> {
    if all_finite(eps.as_slice()) {
        return Ok(());
    }
    let component = eps.iter().position(|x| !x.is_finite()).unwrap_or(0);
    Err(UpdateError::NonFiniteStrain {
        component,
        value: eps[component],
    })
}

/// `Ok` if the stress, the new state and the `tangent` entries (none for
/// the stress alone) are finite, in one pass ([`all_finite_in`]); else
/// names the first that is not, with the largest $|\varepsilon_a|$ of `eps`.
#[inline(always)]
fn refuse<const D: usize, const M: usize>(
    to: &State<D>,
    eps: &MandelVector<M>,
    stress: &MandelVector<M>,
    tangent: &[f64],
) -> Result<(), UpdateError> {
    let state: [&[f64]; 5] = [
        &to.pl_n,
        bytemuck::cast_slice(&to.pl_t),
        &to.gamma,
        &to.dgamma,
        &to.opening,
    ];
    let [a, b, c, d, e] = state;
    if all_finite_in(&[stress.as_slice(), a, b, c, d, e, tangent]) {
        return Ok(());
    }
    let what = if !all_finite(stress.as_slice()) {
        "stress"
    } else if !all_finite_in(&state) {
        "state"
    } else {
        "tangent"
    };
    let max_abs = eps.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    Err(UpdateError::Overflow { max_abs, what })
}

#[cfg(test)]
mod tests {
    use super::UpdateError;
    use crate::plasticity::{ContactGroup, Flow, GeometryError, Law, Model, Model3};
    use crate::tensor::mandel::{MandelMatrix, MandelVector};
    use crate::tensor::tensor2::Vector;
    use mohr_quadrature::registry::{circle_rules, sphere_rules};

    /// Every non-finite value is found, whatever its place (in the lanes or
    /// the tail of any slice), and every finite one passes: the extremes
    /// (`f64::MAX`, whose product with 0 is 0; the smallest subnormal; −0)
    /// included.
    #[test]
    fn all_finite_finds_every_non_finite_value() {
        use super::{all_finite, all_finite_in};
        let finite = [
            1.0,
            -0.0,
            f64::MAX,
            -f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
            -3.5,
        ];
        for len in 0..=19 {
            let base: Vec<f64> = (0..len).map(|i| finite[i % finite.len()]).collect();
            assert!(all_finite(&base), "{len}");
            assert!(all_finite_in(&[&base, &base[..len / 2], &[]]), "{len}");
            for at in 0..len {
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    let mut v = base.clone();
                    v[at] = bad;
                    assert!(!all_finite(&v), "{len} {at} {bad}");
                    assert!(!all_finite_in(&[&base, &v]), "{len} {at} {bad}");
                    assert!(!all_finite_in(&[&v, &base[..1]]), "{len} {at} {bad}");
                }
            }
        }
    }

    fn law() -> Law {
        Law::coulomb(5.0e4, 2.0e4, 30.0, Flow::NonAssociated).expect("law")
    }

    /// A step that succeeds: the checked update from borrowed committed
    /// variables gives the bits of the one from the state.
    #[test]
    fn checked_update_from_borrowed_variables_is_the_same() {
        let m = model();
        let from = mixed(&m);
        let eps = MandelVector::<6>::from([-1.1, 0.4, 0.1, 0.35, -0.25, 0.55]) * 1e-3;
        let (mut a, mut b) = (m.initial_state(), m.initial_state());
        let (mut ca, mut cb) = (MandelMatrix::<6>::zeros(), MandelMatrix::<6>::zeros());
        let sa = m
            .try_stress_tangent(&from, &eps, &mut a, &mut ca)
            .expect("finite");
        let sb = m
            .try_stress_tangent_from(from.committed(), &eps, &mut b, &mut cb)
            .expect("finite");
        assert_eq!((sa, ca, &a), (sb, cb, &b));
        let sc = m
            .try_stress_from(from.committed(), &eps, &mut b)
            .expect("finite");
        assert_eq!((sa, &a), (sc, &b));
        assert!(
            a.branch
                .iter()
                .any(|&x| x != crate::plasticity::Branch::Elastic)
        );
    }

    fn model() -> Model3 {
        let rule = mohr_quadrature::sphere("bazant-oh:21").expect("rule");
        Model::microplane_on_rule(rule.directions().expect("antipodal"), law()).expect("model")
    }

    /// A state with sliding and open directions: ten steps along one strain direction.
    fn mixed(m: &Model3) -> crate::plasticity::State3 {
        let step = MandelVector::<6>::from([-1.0, 0.35, 0.1, 0.3, -0.2, 0.5]) * 1e-4;
        (1..=10).fold(m.initial_state(), |from, k| {
            let mut to = m.initial_state();
            m.try_stress(&from, &(step * k as f64), &mut to)
                .expect("finite step");
            to
        })
    }

    /// NaN, ±∞ and strains whose stress overflows (±1e300) are refused, the
    /// state updated into is the committed one, the tangent NaN; the
    /// unchecked update wrote NaN into the state there.
    #[test]
    fn non_finite_and_overflowing_strains_are_refused_without_a_step() {
        let m = model();
        let from = mixed(&m);
        for (x, overflow) in [
            (f64::NAN, false),
            (f64::INFINITY, false),
            (f64::NEG_INFINITY, false),
            (1e300, true),
            (-1e300, true),
        ] {
            let mut eps = MandelVector::<6>::from([1e-4, 0.0, 0.0, 0.0, 0.0, 0.0]);
            eps[3] = x;
            let mut to = m.initial_state();
            let e = m.try_stress(&from, &eps, &mut to).expect_err("refused");
            assert_eq!(to, from, "{x}: the step is not taken");
            if overflow {
                assert!(
                    matches!(e, UpdateError::Overflow { max_abs, .. } if max_abs == x.abs()),
                    "{e}"
                );
            } else {
                assert!(
                    matches!(e, UpdateError::NonFiniteStrain { component: 3, .. }),
                    "{e}"
                );
            }
            let mut c = MandelMatrix::<6>::identity();
            let mut to = m.initial_state();
            let et = m.try_stress_tangent(&from, &eps, &mut to, &mut c);
            // (compared as text: a NaN value is not equal to itself)
            assert_eq!(et.err().map(|e| e.to_string()), Some(e.to_string()));
            assert_eq!(to, from);
            assert!(c.iter().all(|v| v.is_nan()), "{x}: tangent {c}");
            // From borrowed committed variables: the same errors, NaN tangent.
            let mut c = MandelMatrix::<6>::identity();
            let ef = m.try_stress_tangent_from(from.committed(), &eps, &mut to, &mut c);
            assert_eq!(ef.err().map(|e| e.to_string()), Some(e.to_string()));
            assert!(c.iter().all(|v| v.is_nan()), "{x}: tangent {c}");
            let ef = m.try_stress_from(from.committed(), &eps, &mut to);
            assert_eq!(ef.err().map(|e| e.to_string()), Some(e.to_string()));
            // The unchecked path: a non-finite stress never comes with a finite tangent.
            let s = m.stress_tangent(&from, &eps, &mut to, &mut c);
            assert!(!s.iter().all(|v| v.is_finite()), "{x}: {s}");
            assert!(c.iter().all(|v| v.is_nan()), "{x}: tangent {c}");
            // …nor is the state it wrote called open, nor its Kuhn–Tucker check satisfied.
            let (sliding, open) = to.fractions();
            assert!(sliding.is_nan() && open.is_nan(), "{x}: {sliding} {open}");
            let kt = m.kuhn_tucker(&to, &eps);
            assert!(
                kt.max_phi.is_nan() || kt.max_phi > 1e-8,
                "{x}: max_phi = {}",
                kt.max_phi
            );
        }
    }

    /// For finite strains the checked update returns the unchecked one's
    /// stress, state and tangent bit for bit.
    #[test]
    fn finite_strains_give_the_unchecked_bits() {
        let m = model();
        let from = mixed(&m);
        let eps = MandelVector::<6>::from([-1.0, 0.35, 0.1, 0.3, -0.2, 0.5]) * 1.1e-3;
        let (mut a, mut b) = (m.initial_state(), m.initial_state());
        let (mut ca, mut cb) = (MandelMatrix::<6>::zeros(), MandelMatrix::<6>::zeros());
        let sa = m.stress_tangent(&from, &eps, &mut a, &mut ca);
        let sb = m
            .try_stress_tangent(&from, &eps, &mut b, &mut cb)
            .expect("finite");
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(sa.as_slice()), bits(sb.as_slice()));
        assert_eq!(bits(ca.as_slice()), bits(cb.as_slice()));
        assert_eq!(a, b);
        assert_eq!(
            bits(m.stress(&from, &eps, &mut a).as_slice()),
            bits(
                m.try_stress(&from, &eps, &mut b)
                    .expect("finite")
                    .as_slice()
            )
        );
        assert!(a.is_finite() && a.fractions().0 > 0.0);
    }

    /// A length of 1e300 in a volume of 1e-300 gave a model with a NaN
    /// elastic tensor; the weight or the stiffness that overflows is refused.
    #[test]
    fn overflowing_assemblies_are_refused() {
        let group = |length| ContactGroup {
            normal: [1.0, 0.0, 0.0],
            length,
            multiplicity: 1.0,
        };
        let e = Model::<3, 6>::assembly(&[group(1e300)], 1e-300, law()).expect_err("inf b");
        assert!(
            matches!(
                e,
                GeometryError::NotPositive {
                    index: 0,
                    value: f64::INFINITY,
                    ..
                }
            ),
            "{e}"
        );
        let e = Model::<3, 6>::assembly(&[group(1e155)], 1.0, law()).expect_err("inf a·b·k");
        assert!(matches!(e, GeometryError::Overflow { index: 0, .. }), "{e}");
        // Each a·b·k_N = 1e307 is finite, their sum is not.
        let big = [group(1e151); 20];
        Model::<3, 6>::assembly(&big[..1], 0.5, law()).expect("one is finite");
        let e = Model::<3, 6>::assembly(&big, 0.5, law()).expect_err("inf sum");
        assert!(
            matches!(e, GeometryError::Overflow { index: 20, .. }),
            "{e}"
        );
    }

    /// Weights must sum to one to n·ε: every positive built-in rule and its
    /// direction set passes (the worst at 0.11 n·ε); half a rule, a single
    /// plane of weight 1/3, and the published icosahedral weights (their sum
    /// is 1 + 1.6e-12, from the printed digits) do not.
    #[test]
    fn microplane_weights_sum_to_one() {
        let published = "icosahedral:61:as_published";
        let rule = mohr_quadrature::sphere(published).expect("rule");
        let e = Model::<3, 6>::microplane_on_rule(&rule, law()).expect_err(published);
        assert!(
            matches!(e, GeometryError::WeightSum { points: 122, .. }),
            "{e}"
        );
        let rules = sphere_rules().iter().filter(|r| r.meta().name != published);
        for r in rules.filter(|r| r.is_positive()) {
            let pts = |r: &mohr_quadrature::Rule<3>| {
                r.iter()
                    .map(|(n, w)| (Vector::<3>::from(*n), w))
                    .collect::<Vec<_>>()
            };
            let built = Model::<3, 6>::microplane(pts(r), law());
            assert!(built.is_ok(), "{}: {built:?}", r.meta().name);
            if let Ok(d) = r.directions() {
                let built = Model::<3, 6>::microplane(pts(d), law());
                assert!(built.is_ok(), "{}: {built:?}", d.meta().name);
            }
        }
        for r in circle_rules().iter().filter(|r| r.is_positive()) {
            let pts = r.iter().map(|(n, w)| (Vector::<2>::from(*n), w));
            let built = Model::<2, 3>::microplane(pts, law());
            assert!(built.is_ok(), "{}: {built:?}", r.meta().name);
        }
        for n in [1, 10, 1000, 100_000] {
            let r = mohr_quadrature::Rule::<3>::monte_carlo(n, 7).expect("rule");
            Model::<3, 6>::microplane_on_rule(&r, law()).expect("Monte Carlo");
        }
        let r = mohr_quadrature::sphere("lebedev:17").expect("rule");
        let half = r
            .iter()
            .take(r.len() / 2)
            .map(|(n, w)| (Vector::<3>::from(*n), w));
        let e = Model::<3, 6>::microplane(half, law()).expect_err("half the weight");
        assert!(matches!(e, GeometryError::WeightSum { .. }), "{e}");
        let one = [(Vector::<3>::from([0.0, 0.0, 1.0]), 1.0 / 3.0)];
        assert!(Model::<3, 6>::microplane(one, law()).is_err());
    }
}
