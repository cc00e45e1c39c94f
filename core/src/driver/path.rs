//! Load paths as data: segments along which each stress or strain component
//! is driven linearly to a target, the rest being solved for (mixed control).
//!
//! In TOML (JSON has the same fields):
//! ```toml
//! name = "plane-strain uniaxial compression"
//! [[segment]]
//! steps = 40
//! strain = { "11" = -2e-3, "33" = 0.0, "23" = 0.0, "13" = 0.0 }
//! stress = { "22" = 0.0, "12" = 0.0 }
//! ```
//! A path may declare its dimension, `dim = 2` or `dim = 3` (optional;
//! without it the caller decides, e.g. `mohr drive` from its rule):
//! ```toml
//! name = "biaxial compression of discs"
//! dim = 2
//! [[segment]]
//! steps = 20
//! strain = { "11" = -2e-3, "12" = 0.0 }
//! stress = { "22" = -1.0 }
//! ```
//! Components are named by their tensor indices (`"11"`, `"22"`, `"33"`,
//! `"23"`, `"13"`, `"12"` in $D = 3$; `"11"`, `"22"`, `"12"` in $D = 2$), and
//! values are tensor components ($\varepsilon_{12}$, not the engineering
//! shear $2\varepsilon_{12}$ nor the Mandel $\sqrt2\varepsilon_{12}$). In
//! every segment each component is prescribed exactly once, as strain or as
//! stress; within a segment it moves linearly, in `steps` equal increments,
//! from its value at the segment's start to the target.

use crate::tensor::mandel::{Dim, MandelDim, MandelVector, component_names, to_mandel};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use thiserror::Error;

/// A load path that cannot be run, with where it is wrong and what to write instead.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PathError {
    /// The text is not valid TOML / JSON for a load path.
    #[error("cannot read the load path: {0}")]
    Parse(String),
    /// A component name that does not exist in this dimension.
    #[error(
        "segment {segment}: unknown component \"{key}\"; the components in {dim}-D are {allowed}"
    )]
    UnknownComponent {
        /// Segment number (1-based).
        segment: usize,
        /// The name given.
        key: String,
        /// The dimension.
        dim: usize,
        /// The allowed names.
        allowed: String,
    },
    /// A component prescribed neither as strain nor as stress.
    #[error(
        "segment {segment}: component \"{key}\" is not prescribed; give it under `strain` or under `stress`"
    )]
    Missing {
        /// Segment number (1-based).
        segment: usize,
        /// The component.
        key: String,
    },
    /// A component prescribed both as strain and as stress.
    #[error(
        "segment {segment}: component \"{key}\" is prescribed as both strain and stress; keep one"
    )]
    Twice {
        /// Segment number (1-based).
        segment: usize,
        /// The component.
        key: String,
    },
    /// A segment with no steps.
    #[error("segment {segment}: `steps` must be at least 1")]
    NoSteps {
        /// Segment number (1-based).
        segment: usize,
    },
    /// A target that is not a finite number.
    #[error("segment {segment}: the target of \"{key}\" is {value}; give a finite number")]
    NotFinite {
        /// Segment number (1-based).
        segment: usize,
        /// The component.
        key: String,
        /// The value given.
        value: f64,
    },
    /// No segments at all.
    #[error("the load path has no segments; add at least one [[segment]]")]
    Empty,
    /// A declared dimension other than 2 or 3.
    #[error(
        "dim = {dim}: a load path is 2-D (dim = 2: components 11, 22, 12) or 3-D (dim = 3: components 11, 22, 33, 23, 13, 12); give 2 or 3, or leave `dim` out"
    )]
    Dimension {
        /// The value given.
        dim: usize,
    },
    /// A path declaring one dimension resolved in another.
    #[error(
        "the path declares dim = {dim} but is run in {run}-D; run it in {dim}-D, or change `dim` and the components to {run}-D ones"
    )]
    WrongDimension {
        /// The declared dimension.
        dim: usize,
        /// The dimension it is resolved in.
        run: usize,
    },
    /// A component out of the $x_1x_2$ plane (`"33"`, `"23"`, `"13"`) in a 2-D path.
    #[error(
        "segment {segment}: component \"{key}\" is out of the x1x2 plane, and a 2-D path has only 11, 22, 12; remove it, or run the path in 3-D (dim = 3 and a rule on the sphere)"
    )]
    OutOfPlane {
        /// Segment number (1-based).
        segment: usize,
        /// The component.
        key: String,
    },
}

/// One segment of a load path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Segment {
    /// Number of equal increments.
    pub steps: usize,
    /// Strain-controlled components and their targets.
    #[serde(default)]
    pub strain: BTreeMap<String, f64>,
    /// Stress-controlled components and their targets.
    #[serde(default)]
    pub stress: BTreeMap<String, f64>,
}

/// A load path: named segments, run in order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadPath {
    /// A name for reports.
    pub name: String,
    /// The declared dimension, 2 or 3 (key `dim`, optional: `None` leaves it
    /// to the caller; checked by [`LoadPath::declared_dim`] and
    /// [`LoadPath::resolve`]). Written only when set, so that paths without
    /// it read and write as before.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dim: Option<usize>,
    /// The segments.
    #[serde(rename = "segment")]
    pub segments: Vec<Segment>,
}

/// One segment resolved to Mandel components: which are stress controlled,
/// and the targets (Mandel scaled).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resolved<const M: usize> {
    /// Number of increments.
    pub steps: usize,
    /// `true` where the component is stress controlled.
    pub stress_controlled: [bool; M],
    /// Target of each Mandel component (strain or stress as controlled).
    pub target: MandelVector<M>,
}

impl LoadPath {
    /// Reads a path from TOML.
    ///
    /// # Errors
    /// [`PathError::Parse`] with the parser's message (line and column);
    /// [`PathError::NotFinite`] for a target `nan` or `inf`;
    /// [`PathError::Dimension`] for a `dim` other than 2 or 3.
    #[cfg(feature = "io")]
    pub fn from_toml(text: &str) -> Result<Self, PathError> {
        let path: Self = toml::from_str(text).map_err(|e| PathError::Parse(e.to_string()))?;
        path.checked()
    }

    /// Reads a path from JSON.
    ///
    /// # Errors
    /// [`PathError::Parse`] with the parser's message (also for a number
    /// that overflows, `1e999`); [`PathError::NotFinite`] for a non-finite
    /// target; [`PathError::Dimension`] as [`LoadPath::from_toml`].
    #[cfg(feature = "io")]
    pub fn from_json(text: &str) -> Result<Self, PathError> {
        let path: Self = serde_json::from_str(text).map_err(|e| PathError::Parse(e.to_string()))?;
        path.checked()
    }

    /// The path as read, if its targets are finite and its `dim` admissible.
    #[cfg(feature = "io")]
    fn checked(self) -> Result<Self, PathError> {
        self.check_finite()?;
        self.declared_dim()?;
        Ok(self)
    }

    /// The declared dimension: `Some(2)`, `Some(3)` or `None` (not declared).
    ///
    /// # Errors
    /// [`PathError::Dimension`] for any other value.
    pub fn declared_dim(&self) -> Result<Option<usize>, PathError> {
        match self.dim {
            None | Some(2 | 3) => Ok(self.dim),
            Some(dim) => Err(PathError::Dimension { dim }),
        }
    }

    /// The path as TOML, which [`LoadPath::from_toml`] reads back to the same path.
    ///
    /// # Errors
    /// [`PathError::NotFinite`] for a NaN or infinite target (TOML would
    /// write `nan` or `inf`, which no run accepts).
    #[cfg(feature = "io")]
    pub fn to_toml(&self) -> Result<String, PathError> {
        self.check_finite()?;
        toml::to_string(self).map_err(|e| PathError::Parse(e.to_string()))
    }

    /// Whether every target is finite (in any segment, under any name): a
    /// path read from a file or written to one never holds `nan` or `inf`.
    #[cfg(feature = "io")]
    fn check_finite(&self) -> Result<(), PathError> {
        for (s, seg) in self.segments.iter().enumerate() {
            for (key, &value) in seg.strain.iter().chain(&seg.stress) {
                finite_target(s + 1, key, value)?;
            }
        }
        Ok(())
    }

    /// Total number of steps (`usize::MAX` if that many or more: never overflows).
    pub fn steps(&self) -> usize {
        self.segments
            .iter()
            .fold(0usize, |n, s| n.saturating_add(s.steps))
    }

    /// Checks the path for dimension `D` and resolves it to Mandel components.
    ///
    /// # Errors
    /// [`PathError`] naming the segment and component at fault: in $D = 2$ a
    /// 3-D component (`"33"`, `"23"`, `"13"`) is [`PathError::OutOfPlane`];
    /// a declared `dim` other than `D` is [`PathError::WrongDimension`] (or
    /// [`PathError::Dimension`] if it is neither 2 nor 3).
    pub fn resolve<const D: usize, const M: usize>(&self) -> Result<Vec<Resolved<M>>, PathError>
    where
        Dim<D>: MandelDim<M>,
    {
        if let Some(dim) = self.declared_dim()?
            && dim != D
        {
            return Err(PathError::WrongDimension { dim, run: D });
        }
        if self.segments.is_empty() {
            return Err(PathError::Empty);
        }
        let names = component_names::<D, M>();
        let spatial = component_names::<3, 6>();
        let mut out = Vec::with_capacity(self.segments.len());
        for (s, seg) in self.segments.iter().enumerate() {
            let segment = s + 1;
            if seg.steps == 0 {
                return Err(PathError::NoSteps { segment });
            }
            for key in seg.strain.keys().chain(seg.stress.keys()) {
                if !names.contains(key) && spatial.contains(key) {
                    return Err(PathError::OutOfPlane {
                        segment,
                        key: key.clone(),
                    });
                }
                if !names.contains(key) {
                    return Err(PathError::UnknownComponent {
                        segment,
                        key: key.clone(),
                        dim: D,
                        allowed: names.join(", "),
                    });
                }
            }
            let mut stress_controlled = [false; M];
            let mut target = MandelVector::<M>::zeros();
            for (a, key) in names.iter().enumerate() {
                let value = match (seg.strain.get(key), seg.stress.get(key)) {
                    (Some(_), Some(_)) => {
                        return Err(PathError::Twice {
                            segment,
                            key: key.clone(),
                        });
                    }
                    (None, None) => {
                        return Err(PathError::Missing {
                            segment,
                            key: key.clone(),
                        });
                    }
                    (Some(&v), None) => v,
                    (None, Some(&v)) => {
                        stress_controlled[a] = true;
                        v
                    }
                };
                target[a] = to_mandel::<D, M>(a, finite_target(segment, key, value)?);
            }
            out.push(Resolved {
                steps: seg.steps,
                stress_controlled,
                target,
            });
        }
        Ok(out)
    }
}

/// `value` if it is a finite target, else [`PathError::NotFinite`].
fn finite_target(segment: usize, key: &str, value: f64) -> Result<f64, PathError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(PathError::NotFinite {
            segment,
            key: key.to_string(),
            value,
        })
    }
}

fn segment(steps: usize, strain: &[(&str, f64)], stress: &[(&str, f64)]) -> Segment {
    let map = |v: &[(&str, f64)]| v.iter().map(|&(k, x)| (k.to_string(), x)).collect();
    Segment {
        steps,
        strain: map(strain),
        stress: map(stress),
    }
}

/// The standard paths of the issue, in $D = 3$ with the loading plane
/// $x_1x_2$; each takes the number of `steps` per monotonic leg and a number
/// of `cycles` (0 for monotonic loading).
pub mod standard {
    use super::{LoadPath, segment};

    /// Plane-strain uniaxial compression: axial strain $\varepsilon_{11}$ driven
    /// to `axial` (negative: compression), lateral stress $\sigma_{22} = 0$,
    /// out-of-plane strains $\varepsilon_{33} = \varepsilon_{13} = \varepsilon_{23} = 0$, in-plane
    /// shear stress $\sigma_{12} = 0$. Cyclic: unloaded to $\varepsilon_{11} = 0$ and
    /// reloaded, `cycles` times.
    pub fn plane_strain_uniaxial_compression(axial: f64, steps: usize, cycles: usize) -> LoadPath {
        let leg = |e11: f64| {
            segment(
                steps,
                &[("11", e11), ("33", 0.0), ("13", 0.0), ("23", 0.0)],
                &[("22", 0.0), ("12", 0.0)],
            )
        };
        let mut segments = vec![leg(axial)];
        for _ in 0..cycles {
            segments.push(leg(0.0));
            segments.push(leg(axial));
        }
        LoadPath {
            name: name("plane-strain uniaxial compression", cycles),
            dim: None,
            segments,
        }
    }

    /// Confined simple shear: shear strain $\varepsilon_{12} = \gamma/2$ driven to
    /// `gamma / 2`, normal strains held at zero (the lateral confinement of the
    /// paper's Fig. 9), plane strain. Cyclic: reversed to $-\gamma/2$ and back,
    /// `cycles` times.
    pub fn confined_simple_shear(gamma: f64, steps: usize, cycles: usize) -> LoadPath {
        let leg = |g: f64, n: usize| {
            segment(
                n,
                &[
                    ("11", 0.0),
                    ("22", 0.0),
                    ("33", 0.0),
                    ("12", 0.5 * g),
                    ("13", 0.0),
                    ("23", 0.0),
                ],
                &[],
            )
        };
        let mut segments = vec![leg(gamma, steps)];
        for _ in 0..cycles {
            segments.push(leg(-gamma, 2 * steps));
            segments.push(leg(gamma, 2 * steps));
        }
        LoadPath {
            name: name("confined simple shear", cycles),
            dim: None,
            segments,
        }
    }

    /// Triaxial compression at confining stress `confining` (> 0, a pressure):
    /// isotropic compression to $\sigma_{11} = \sigma_{22} = \sigma_{33} = -p$, then the
    /// total axial strain $\varepsilon_{11}$ driven to `axial` (negative: compression,
    /// beyond the isotropic stage's $-p/3K$) at lateral stresses $-p$; shear strains zero.
    /// Cyclic: axial unloading to the end of the isotropic stage and reloading.
    pub fn triaxial_compression(
        confining: f64,
        axial: f64,
        steps: usize,
        cycles: usize,
    ) -> LoadPath {
        let p = -confining;
        let shear = [("12", 0.0), ("13", 0.0), ("23", 0.0)];
        let iso = segment(steps, &shear, &[("11", p), ("22", p), ("33", p)]);
        // Unloading is stress controlled, back to the isotropic state σ = -p·1.
        let axial_leg = segment(
            steps,
            &[("11", axial), ("12", 0.0), ("13", 0.0), ("23", 0.0)],
            &[("22", p), ("33", p)],
        );
        let unload = segment(steps, &shear, &[("11", p), ("22", p), ("33", p)]);
        let mut segments = vec![iso, axial_leg.clone()];
        for _ in 0..cycles {
            segments.push(unload.clone());
            segments.push(axial_leg.clone());
        }
        LoadPath {
            name: name("triaxial compression", cycles),
            dim: None,
            segments,
        }
    }

    fn name(base: &str, cycles: usize) -> String {
        if cycles == 0 {
            base.to_string()
        } else {
            format!("cyclic {base} ({cycles} cycles)")
        }
    }
}

#[cfg(all(test, feature = "io"))]
mod tests {
    use super::{LoadPath, PathError, standard};

    /// TOML reads `nan` and `inf`, JSON `1e999`: none makes a path, and a
    /// path holding one (the fields are public) is not written.
    #[test]
    fn non_finite_targets_are_neither_read_nor_written() {
        let toml = "name = \"x\"\n[[segment]]\nsteps = 1\nstrain = { \"11\" = nan }\n";
        assert!(matches!(
            LoadPath::from_toml(toml),
            Err(PathError::NotFinite { segment: 1, ref key, value }) if key == "11" && value.is_nan()
        ));
        let toml = "name = \"x\"\n[[segment]]\nsteps = 1\nstress = { \"22\" = -inf }\n";
        assert!(matches!(
            LoadPath::from_toml(toml),
            Err(PathError::NotFinite { segment: 1, ref key, value: f64::NEG_INFINITY }) if key == "22"
        ));
        let json = r#"{"name": "x", "segment": [{"steps": 1, "stress": {"22": 1e999}}]}"#;
        assert!(LoadPath::from_json(json).is_err());
        let mut path = standard::plane_strain_uniaxial_compression(-1e-3, 4, 0);
        path.segments[0]
            .stress
            .insert("22".into(), f64::NEG_INFINITY);
        let e = path.to_toml().expect_err("inf target");
        assert!(e.to_string().contains("\"22\" is -inf"), "{e}");
    }

    /// `dim` is optional and written only when set: a path without it reads
    /// and writes as before; with it, it is checked before anything else.
    #[test]
    fn the_declared_dimension_is_checked() {
        let std = standard::plane_strain_uniaxial_compression(-1e-3, 4, 0);
        assert!(!std.to_toml().unwrap().contains("dim"));
        let disc = "name = \"x\"\ndim = 2\n[[segment]]\nsteps = 1\nstrain = { \"11\" = -1e-3, \"22\" = 0.0, \"12\" = 0.0 }\n";
        let p = LoadPath::from_toml(disc).unwrap();
        assert_eq!(p.dim, Some(2));
        assert_eq!(LoadPath::from_toml(&p.to_toml().unwrap()).unwrap(), p);
        assert_eq!(
            LoadPath::from_json(&serde_json::to_string(&p).unwrap()).unwrap(),
            p
        );
        assert_eq!(p.resolve::<2, 3>().unwrap().len(), 1);
        assert_eq!(
            p.resolve::<3, 6>(),
            Err(PathError::WrongDimension { dim: 2, run: 3 })
        );
        let e = LoadPath::from_toml(&disc.replace("dim = 2", "dim = 4")).unwrap_err();
        assert_eq!(e, PathError::Dimension { dim: 4 });
        let mut p = p;
        p.dim = Some(1);
        assert_eq!(p.resolve::<2, 3>(), Err(PathError::Dimension { dim: 1 }));
    }

    /// In 2-D a component of the third axis is named as out of the plane;
    /// a name that is no component at all stays unknown.
    #[test]
    fn a_3d_component_in_a_2d_path_is_out_of_plane() {
        let std = standard::confined_simple_shear(1e-3, 2, 0);
        for key in ["33", "23", "13"] {
            let e = std.resolve::<2, 3>().unwrap_err();
            assert!(
                matches!(e, PathError::OutOfPlane { segment: 1, .. }),
                "{e:?}"
            );
            let mut p = std.clone();
            p.segments[0]
                .strain
                .retain(|k, _| k == key || !["33", "23", "13"].contains(&k.as_str()));
            assert_eq!(
                p.resolve::<2, 3>(),
                Err(PathError::OutOfPlane {
                    segment: 1,
                    key: key.into()
                })
            );
        }
        let mut p = std.clone();
        p.segments[0]
            .strain
            .retain(|k, _| !["33", "23", "13"].contains(&k.as_str()));
        assert!(p.resolve::<2, 3>().is_ok());
        p.segments[0].strain.insert("31".into(), 0.0);
        assert!(matches!(
            p.resolve::<2, 3>(),
            Err(PathError::UnknownComponent { dim: 2, .. })
        ));
    }
}
