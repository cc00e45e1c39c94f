//! The volume of a DEM assembly: a given number or a periodic cell (flags or a
//! JSON sidecar), and the particle positions from which branch vectors are
//! rebuilt by the minimum-image convention.

use super::error::{DemError, Location, Problem};
use super::row::Row;
use crate::granular::{Cell, GranularError};
use crate::tensor::tensor2::Vector;
use std::collections::HashMap;
use std::io::Read;

/// The $D$ vectors of a periodic cell as given, before the dimension is known.
#[derive(Debug, Clone, PartialEq)]
pub struct CellVectors {
    /// The vectors $\mathbf h_i$, each with its components.
    pub vectors: Vec<Vec<f64>>,
    /// Where they came from (the sidecar's name or the flag), for messages.
    pub source: String,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Sidecar {
    cell: Vec<Vec<f64>>,
}

impl CellVectors {
    /// Parses the JSON sidecar `{"cell": [[h1x, h1y, h1z], [h2x, …], [h3x, …]]}`
    /// (two vectors of two components in 2-D), with or without a leading
    /// byte-order mark; `source` names it in messages.
    ///
    /// # Errors
    /// [`Problem::Json`] with the line and column of the JSON error.
    pub fn from_json(text: &str, source: &str) -> Result<Self, DemError> {
        // A byte-order mark is accepted, as in the CSV files.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let sidecar: Sidecar = serde_json::from_str(text).map_err(|e| {
            let message = e.to_string();
            let message = match message.rfind(" at line ") {
                Some(cut) => message[..cut].to_string(),
                None => message,
            };
            let location = Location::field(source, e.line() as u64, e.column(), None);
            DemError::new(location, Problem::Json(message))
        })?;
        Ok(Self {
            vectors: sidecar.cell,
            source: source.to_string(),
        })
    }

    /// The cell in dimension `D`.
    ///
    /// # Errors
    /// [`Problem::CellShape`] for the wrong number or size of vectors,
    /// [`Problem::Granular`] for a degenerate or non-finite cell.
    pub fn cell<const D: usize>(&self) -> Result<Cell<D>, DemError> {
        let at = || Location::file(&self.source);
        if self.vectors.len() != D || self.vectors.iter().any(|v| v.len() != D) {
            return Err(DemError::new(
                at(),
                Problem::CellShape {
                    vectors: self.vectors.len(),
                    components: self.vectors.iter().map(Vec::len).collect(),
                    dim: D,
                },
            ));
        }
        let vectors: [Vector<D>; D] =
            std::array::from_fn(|i| Vector::<D>::from_fn(|k, _| self.vectors[i][k]));
        Cell::new(vectors).map_err(|e| DemError::new(at(), e))
    }
}

/// Where the volume $V$ of the assembly comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum Volume {
    /// A number, with the flag or file it came from.
    Given {
        /// $V$ (the area in 2-D).
        value: f64,
        /// Its source, e.g. `"--volume"`.
        source: String,
    },
    /// A periodic cell, $V = |\det\mathbf h|$.
    Cell(CellVectors),
}

impl Volume {
    /// The checked number $V$ of [`Volume::Given`].
    pub(crate) fn checked(value: f64, source: &str) -> Result<f64, DemError> {
        if value > 0.0 && value.is_normal() {
            Ok(value)
        } else {
            Err(DemError::new(
                Location::file(source),
                GranularError::BadVolume { volume: value },
            ))
        }
    }
}

/// The particle positions of a positions file `id,x,y[,z]`.
pub(crate) struct Positions<const D: usize> {
    pub file: String,
    pub at: HashMap<u64, Vector<D>>,
}

/// Opens a positions file: its CSV reader and its dimension (3 with a `z` column).
pub(crate) fn positions_header<R: Read>(
    file: &str,
    reader: &mut csv::Reader<R>,
) -> Result<(Vec<String>, usize), DemError> {
    let header = reader
        .headers()
        .map_err(|e| super::csv_error(file, &e))?
        .iter()
        .map(|s| s.trim().to_ascii_lowercase())
        .collect::<Vec<_>>();
    let dim = if header.iter().any(|h| h == "z") {
        3
    } else {
        2
    };
    for name in ["id", "x", "y"] {
        if !header.iter().any(|h| h == name) {
            return Err(DemError::new(
                Location::line(file, 1),
                Problem::MissingColumn {
                    missing: name.into(),
                    why: "a positions file has the columns id,x,y[,z]".into(),
                    present: header.join(","),
                },
            ));
        }
    }
    Ok((header, dim))
}

/// Reads the rows of a positions file whose header has been read.
pub(crate) fn read_positions<const D: usize, R: Read>(
    file: &str,
    names: &[String],
    reader: &mut csv::Reader<R>,
) -> Result<Positions<D>, DemError> {
    let col = |n: &str| names.iter().position(|h| h == n).unwrap_or(usize::MAX);
    let (id, xyz) = (col("id"), [col("x"), col("y"), col("z")]);
    let mut at = HashMap::new();
    let mut first_line = HashMap::new();
    let mut rec = csv::ByteRecord::new();
    while reader
        .read_byte_record(&mut rec)
        .map_err(|e| super::csv_error(file, &e))?
    {
        let line = rec.position().map_or(0, csv::Position::line);
        let row = Row {
            file,
            names,
            rec: &rec,
            line,
        };
        row.check_len()?;
        let pid = row.id(id)?;
        if let Some(&first) = first_line.get(&pid) {
            return Err(DemError::new(
                row.at(id),
                Problem::DuplicateParticle { id: pid, first },
            ));
        }
        first_line.insert(pid, line);
        at.insert(pid, row.vector::<D>(&xyz)?);
    }
    if at.is_empty() {
        return Err(DemError::new(Location::file(file), Problem::NoRows));
    }
    Ok(Positions {
        file: file.to_string(),
        at,
    })
}
