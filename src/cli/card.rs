//! The **material card**: the calibrated directions of an anisotropic
//! microplane model, written by `mohr calibrate --out CARD.toml` and read by
//! `mohr drive` (`[material] card = "CARD.toml"`).
//!
//! The model it defines is eq. 47 with direction-dependent moduli,
//! $$\mathcal C = D\sum_c w_c\,\big[C_N(\mathbf n_c)\,\mathbf N_c\otimes\mathbf N_c + C_T(\mathbf n_c)\,\mathbf T_c^T\cdot\mathbf T_c\big],\qquad \sum_cw_c = 1$$
//! ([`mohr_core::plasticity::Model::microplane_directional`]). The format (TOML):
//!
//! ```toml
//! # mohr material card: anisotropic microplane moduli (eq. 47)
//! # network: contacts.csv, 2000 contacts, V = 1000, directions: branch vectors
//! # rule: lebedev:9 (degree 9, 38 points); calibration: order-4 expansion
//! # written by mohr 0.1.0
//! dim = 3
//!
//! [[direction]]
//! n = [1.0, 0.0, 0.0]     # unit normal n_c
//! w = 0.009523809523809525 # weight w_c (the weights sum to 1)
//! c_n = 12.5              # C_N(n_c) > 0
//! c_t = 3.25              # C_T(n_c) > 0
//! ```
//!
//! The first line marks a card mohr wrote: `--out` replaces only such a file
//! (or writes a new one), through a temporary file renamed over the target.
//! Numbers are printed with Rust's `{:?}` of `f64`, the shortest text that
//! reads back to the same `f64` (round-trip exact), with an exponent for very
//! large or small values, so a card read back gives the model bit for bit.
//!
//! [`read`] validates a card as [`Model::microplane_directional`] would, with
//! errors naming the card, the entry and the fix: `dim` 2 or 3, at least one
//! direction, `n` of `dim` components and unit length within $10^{-12}$ (the
//! tolerance of the model), `w` positive and finite, the weights summing to
//! one within $N\varepsilon$ ($N$ directions, summed in the card's order, as
//! the model checks), `c_n`, `c_t` positive and finite.
//!
//! [`Model::microplane_directional`]: mohr_core::plasticity::Model::microplane_directional

use mohr_core::microplane::DirectionalModuli;
use serde::Deserialize;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// The first line of every card mohr writes, whole.
pub const MARKER: &str = "# mohr material card: anisotropic microplane moduli (eq. 47)";

/// The tolerance on the length of a card's normal, that of the model.
const UNIT_TOLERANCE: f64 = 1e-12;

/// Where a card's directions come from, for its header comment.
#[derive(Debug, Clone)]
pub struct Provenance {
    /// The network file.
    pub network: String,
    /// Its number of contacts.
    pub contacts: usize,
    /// Its volume.
    pub volume: f64,
    /// Branch vectors or contact normals.
    pub directions: String,
    /// The rule's name.
    pub rule: String,
    /// The rule's certified degree, if any.
    pub degree: Option<u32>,
    /// The rule's number of points.
    pub points: usize,
    /// The calibration, e.g. `order-4 expansion` or `Voronoi binning`.
    pub calibration: String,
}

/// The card text of `moduli` (see the [module docs](self)).
pub fn to_toml<const D: usize>(moduli: &[DirectionalModuli<D>], p: &Provenance) -> String {
    let degree = p.degree.map_or_else(
        || "no certified degree".to_string(),
        |d| format!("degree {d}"),
    );
    let mut t = format!(
        "{MARKER}\n\
         # network: {}, {} contacts, V = {:?}, directions: {}\n\
         # rule: {} ({degree}, {} points); calibration: {}\n\
         # written by mohr {}\n\
         dim = {D}\n",
        p.network.replace(char::is_control, "\u{fffd}"),
        p.contacts,
        p.volume,
        p.directions,
        p.rule,
        p.points,
        p.calibration,
        env!("CARGO_PKG_VERSION"),
    );
    for m in moduli {
        let n: Vec<String> = m.normal.iter().map(|x| format!("{x:?}")).collect();
        t += &format!(
            "\n[[direction]]\nn = [{}]\nw = {:?}\nc_n = {:?}\nc_t = {:?}\n",
            n.join(", "),
            m.weight,
            m.c_n,
            m.c_t
        );
    }
    t
}

/// A card that cannot be written or read, naming the card, the entry and the fix.
#[derive(Debug, Error)]
pub enum CardError {
    /// The file cannot be read.
    #[error("the card {error} (a card named in a path file is relative to that file's directory)")]
    Read {
        /// The card.
        card: PathBuf,
        /// The error (the file cannot be read, is not UTF-8 or is larger
        /// than [`mohr_core::input::MAX_FILE`]).
        error: mohr_core::input::InputError,
    },
    /// Not TOML of the card's keys.
    #[error(
        "card {card}: {message}; a card has `dim` and [[direction]] tables with n, w, c_n, c_t (`mohr calibrate --out` writes one)"
    )]
    Parse {
        /// The card.
        card: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// `dim` is not 2 or 3.
    #[error("card {card}: dim = {dim}; give dim = 2 or dim = 3")]
    Dim {
        /// The card.
        card: PathBuf,
        /// The value.
        dim: usize,
    },
    /// No directions.
    #[error("card {card}: no [[direction]] entries; give at least one (n, w, c_n, c_t)")]
    Empty {
        /// The card.
        card: PathBuf,
    },
    /// An entry's normal has the wrong number of components.
    #[error(
        "card {card}: direction {index}: n has {given} components, but dim = {dim}; give {dim}"
    )]
    Components {
        /// The card.
        card: PathBuf,
        /// The entry (from 1).
        index: usize,
        /// Components given.
        given: usize,
        /// The card's dim.
        dim: usize,
    },
    /// An entry's normal is not of unit length.
    #[error(
        "card {card}: direction {index}: |n| = {length}, not 1 within 1e-12; give a unit normal with all its digits"
    )]
    NotUnit {
        /// The card.
        card: PathBuf,
        /// The entry (from 1).
        index: usize,
        /// Its length.
        length: f64,
    },
    /// A weight or modulus that is not positive and finite.
    #[error("card {card}: direction {index}: {key} = {value}; give a positive finite number")]
    NotPositive {
        /// The card.
        card: PathBuf,
        /// The entry (from 1).
        index: usize,
        /// `w`, `c_n` or `c_t`.
        key: &'static str,
        /// The value.
        value: f64,
    },
    /// The weights do not sum to one.
    #[error(
        "card {card}: the weights w sum to {sum}, not 1 within {tolerance:e} ({points} directions); give weights summing to 1 (eq. 47), e.g. recalibrate with `mohr calibrate --out`"
    )]
    WeightSum {
        /// The card.
        card: PathBuf,
        /// The sum.
        sum: f64,
        /// The number of directions.
        points: usize,
        /// $N\varepsilon$.
        tolerance: f64,
    },
    /// `--out` names a directory, or a directory that does not exist.
    #[error("--out {card}: {why}; give the path of a card file in an existing directory")]
    NotAFile {
        /// The target.
        card: PathBuf,
        /// What it is.
        why: &'static str,
    },
    /// `--out` names a file that is not a card mohr wrote.
    #[error(
        "--out {card}: the file exists and is not a material card mohr wrote (its first line is not `{MARKER}`); move it away or give another --out"
    )]
    NotOwned {
        /// The target.
        card: PathBuf,
    },
    /// The card cannot be written.
    #[error("cannot write {card}: {error}")]
    Write {
        /// The target.
        card: PathBuf,
        /// The error.
        error: std::io::Error,
    },
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    dim: usize,
    #[serde(default, rename = "direction")]
    directions: Vec<Entry>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    n: Vec<f64>,
    w: f64,
    c_n: f64,
    c_t: f64,
}

/// A validated card: its dimension and directions.
#[derive(Debug, Clone, PartialEq)]
pub struct Card {
    /// $D$, 2 or 3.
    pub dim: usize,
    /// The directions $(\mathbf n_c, w_c, C_N, C_T)$, $D$ components per normal.
    directions: Vec<(Vec<f64>, f64, f64, f64)>,
}

impl Card {
    /// The directions as [`DirectionalModuli`] of dimension `D`; `None` unless `D` is the card's dim.
    pub fn moduli<const D: usize>(&self) -> Option<Vec<DirectionalModuli<D>>> {
        (self.dim == D).then(|| {
            self.directions
                .iter()
                .map(|(n, w, c_n, c_t)| DirectionalModuli {
                    normal: std::array::from_fn(|i| n[i]),
                    weight: *w,
                    c_n: *c_n,
                    c_t: *c_t,
                })
                .collect()
        })
    }
}

/// Parses and validates the card text `text` of the file `card` (see the [module docs](self)).
///
/// # Errors
/// A [`CardError`] naming the card, the entry and the fix.
pub fn parse(card: &Path, text: &str) -> Result<Card, CardError> {
    let name = || card.to_path_buf();
    let file: File = toml::from_str(text).map_err(|e: toml::de::Error| {
        let line = e
            .span()
            .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
        CardError::Parse {
            card: name(),
            message: format!(
                "{}{}",
                line.map_or(String::new(), |l| format!("line {l}: ")),
                e.message().trim().replace('\n', " ")
            ),
        }
    })?;
    let dim = file.dim;
    if !(dim == 2 || dim == 3) {
        return Err(CardError::Dim { card: name(), dim });
    }
    if file.directions.is_empty() {
        return Err(CardError::Empty { card: name() });
    }
    let mut sum = 0.0;
    for (i, e) in file.directions.iter().enumerate() {
        let index = i + 1;
        if e.n.len() != dim {
            return Err(CardError::Components {
                card: name(),
                index,
                given: e.n.len(),
                dim,
            });
        }
        let length = e.n.iter().map(|x| x * x).sum::<f64>().sqrt();
        let unit = (length - 1.0).abs() <= UNIT_TOLERANCE;
        if !unit {
            return Err(CardError::NotUnit {
                card: name(),
                index,
                length,
            });
        }
        for (key, value) in [("w", e.w), ("c_n", e.c_n), ("c_t", e.c_t)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(CardError::NotPositive {
                    card: name(),
                    index,
                    key,
                    value,
                });
            }
        }
        sum += e.w;
    }
    let points = file.directions.len();
    let tolerance = points as f64 * f64::EPSILON;
    if (sum - 1.0).abs() > tolerance {
        return Err(CardError::WeightSum {
            card: name(),
            sum,
            points,
            tolerance,
        });
    }
    Ok(Card {
        dim,
        directions: file
            .directions
            .into_iter()
            .map(|e| (e.n, e.w, e.c_n, e.c_t))
            .collect(),
    })
}

/// Reads and validates the card `card`.
///
/// # Errors
/// [`CardError::Read`] and as [`parse`].
pub fn read(card: &Path) -> Result<Card, CardError> {
    let text = mohr_core::input::read_to_string(card).map_err(|error| CardError::Read {
        card: card.to_path_buf(),
        error,
    })?;
    parse(card, &text)
}

/// Refuses a `target` that exists and is not a card mohr wrote (checked
/// before anything is computed).
///
/// # Errors
/// [`CardError::NotAFile`], [`CardError::NotOwned`].
pub fn owned(target: &Path) -> Result<(), CardError> {
    let not = |why| CardError::NotAFile {
        card: target.to_path_buf(),
        why,
    };
    if target.is_dir() || target.as_os_str().to_string_lossy().ends_with('/') {
        return Err(not("a directory, not a file"));
    }
    let parent = target
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if !parent.is_dir() {
        return Err(not("its directory does not exist"));
    }
    if !target.exists() {
        return Ok(());
    }
    if !target.is_file() {
        return Err(not("not a regular file (a device or a pipe)"));
    }
    // The first line only (a foreign file may be large).
    let first = std::fs::File::open(target).ok().and_then(|f| {
        use std::io::{BufRead, Read};
        let mut line = String::new();
        std::io::BufReader::new(f.take(4096))
            .read_line(&mut line)
            .ok()
            .map(|_| line.trim_end().to_string())
    });
    match first {
        Some(line) if line == MARKER => Ok(()),
        _ => Err(CardError::NotOwned {
            card: target.to_path_buf(),
        }),
    }
}

/// Writes the card `text` to `target`, complete under a temporary name and
/// then renamed over it; refuses a target that is not a card mohr wrote.
///
/// # Errors
/// [`CardError::NotOwned`], [`CardError::Write`].
pub fn save(target: &Path, text: &str) -> Result<(), CardError> {
    owned(target)?;
    crate::write_atomically(target, text).map_err(|error| CardError::Write {
        card: target.to_path_buf(),
        error,
    })
}
