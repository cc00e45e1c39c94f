//! Errors of the DEM reader: where (file, line, column) and what (the value,
//! the admissible form and the fix).

use crate::granular::GranularError;
use std::fmt;
use thiserror::Error;

/// A column of a CSV file: its 1-based index and, when the header has one, its name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Column {
    /// 1-based index of the field.
    pub index: usize,
    /// The header's name of the field, if it has one.
    pub name: Option<String>,
}

/// Where a problem is: the file (or `--volume`, `--cell-vector` for flags), the
/// 1-based line and column when they are known.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    /// The file as the user named it, or the flag.
    pub file: String,
    /// 1-based line number.
    pub line: Option<u64>,
    /// The column.
    pub column: Option<Column>,
}

impl Location {
    /// The whole file (or flag).
    pub fn file(file: &str) -> Self {
        Self {
            file: file.to_string(),
            line: None,
            column: None,
        }
    }

    /// A line of the file.
    pub fn line(file: &str, line: u64) -> Self {
        Self {
            line: Some(line),
            ..Self::file(file)
        }
    }

    /// A field of the file.
    pub fn field(file: &str, line: u64, index: usize, name: Option<&str>) -> Self {
        Self {
            column: Some(Column {
                index,
                name: name.map(str::to_string),
            }),
            ..Self::line(file, line)
        }
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(line) = self.line {
            write!(f, ", line {line}")?;
        }
        if let Some(c) = &self.column {
            write!(f, ", column {}", c.index)?;
            if let Some(name) = &c.name {
                write!(f, " ({name})")?;
            }
        }
        Ok(())
    }
}

/// What is wrong with the input.
#[derive(Debug, Error)]
pub enum Problem {
    /// The file could not be read.
    #[error("cannot read it: {0}; check the path and its permissions")]
    Io(#[from] std::io::Error),
    /// The CSV layer failed (e.g. an unterminated quote).
    #[error("malformed CSV: {0}; check the quoting and the delimiter (a comma)")]
    Csv(String),
    /// A line longer than any contact or position row (an endless input
    /// without newlines, a binary file).
    #[error(
        "the line is longer than {max} bytes without a newline; this is not a CSV of contacts (a binary file or an endless stream?)"
    )]
    LineTooLong {
        /// The cap, in bytes.
        max: usize,
    },
    /// A required column is missing from the header.
    #[error(
        "no column `{missing}` in the header ({present}); {why}: add the column or fix its name"
    )]
    MissingColumn {
        /// The missing column.
        missing: String,
        /// Why it is needed.
        why: String,
        /// The columns present, comma-separated.
        present: String,
    },
    /// A column name appears twice.
    #[error("column `{name}` appears twice (also column {first}); keep one of them")]
    DuplicateColumn {
        /// The name.
        name: String,
        /// 1-based index of its first occurrence.
        first: usize,
    },
    /// Columns that contradict each other.
    #[error("{0}")]
    Conflict(String),
    /// A field that is not a number.
    #[error("`{value}` is not a number; write a decimal number such as 0.25 or -1.5e-3")]
    NotANumber {
        /// The field as written.
        value: String,
    },
    /// A NaN or infinite field.
    #[error(
        "`{value}` is not a finite number; every coordinate, force and stiffness must be finite: fix or remove this contact in the DEM output"
    )]
    NonFinite {
        /// The field as written.
        value: String,
    },
    /// A field that is not a particle id.
    #[error("`{value}` is not a particle id; ids are non-negative integers such as 17")]
    NotAnId {
        /// The field as written.
        value: String,
    },
    /// A row with a different number of fields than the header.
    #[error(
        "the row has {found} fields but the header has {expected}; every row needs one value per header column"
    )]
    FieldCount {
        /// Fields in the row.
        found: usize,
        /// Fields in the header.
        expected: usize,
    },
    /// A contact of a particle with itself (`id1 = id2`).
    #[error(
        "contact of particle {id} with itself (id1 = id2); a contact joins two particles: fix or remove the row"
    )]
    SelfContact {
        /// The id.
        id: u64,
    },
    /// The same contact twice: the same pair of ids with the same branch
    /// vector (its force would count twice in the stress).
    #[error(
        "contact {id1}–{id2} with this branch vector is already on line {first}; a contact written twice counts twice in the stress (eq. 12): remove one"
    )]
    DuplicateContact {
        /// The ids as written on this line.
        id1: u64,
        /// The second id.
        id2: u64,
        /// The line of its first occurrence.
        first: u64,
    },
    /// A file without data rows.
    #[error("the file has a header but no rows; give at least one contact")]
    NoRows,
    /// A particle id of a contact that the positions file does not list.
    #[error("particle id {id} is not in the positions file {positions}; add its position there")]
    UnknownParticle {
        /// The id.
        id: u64,
        /// The positions file.
        positions: String,
    },
    /// A particle listed twice in the positions file.
    #[error("particle id {id} appears twice (first on line {first}); give each particle once")]
    DuplicateParticle {
        /// The id.
        id: u64,
        /// 1-based line of its first occurrence.
        first: u64,
    },
    /// A cell sidecar that is not the expected JSON.
    #[error(
        "{0}; the sidecar must be JSON of the form {{\"cell\": [[h1x, h1y, h1z], [h2x, h2y, h2z], [h3x, h3y, h3z]]}} (two vectors of two components in 2-D)"
    )]
    Json(String),
    /// Cell vectors of the wrong number or size.
    #[error(
        "the cell has {vectors} vector(s) of {components:?} components, but the contacts are {dim}-D; give {dim} cell vectors of {dim} components each"
    )]
    CellShape {
        /// Number of vectors given.
        vectors: usize,
        /// Their numbers of components.
        components: Vec<usize>,
        /// The dimension of the contacts.
        dim: usize,
    },
    /// A contact normal `nx,ny[,nz]` that is not of unit length.
    #[error(
        "the contact normal has length {length}, not 1 within {tolerance:e}; give unit contact normals nx,ny[,nz] printed with at least 7 significant digits"
    )]
    NotUnitNormal {
        /// Its length.
        length: f64,
        /// The tolerance, [`crate::network::fabric::NORMAL_TOLERANCE`].
        tolerance: f64,
    },
    /// A value the granular model refuses (zero-length branch, bad volume, degenerate cell, …).
    #[error(transparent)]
    Granular(#[from] GranularError),
}

/// A rejected DEM input: where and what (boxed, so that `Result`s stay small).
#[derive(Debug, Error)]
#[error("{}: {}", .0.0, .0.1)]
pub struct DemError(Box<(Location, Problem)>);

impl DemError {
    /// The error `problem` at `location`.
    pub fn new(location: Location, problem: impl Into<Problem>) -> Self {
        Self(Box::new((location, problem.into())))
    }

    /// Where.
    pub fn location(&self) -> &Location {
        &self.0.0
    }

    /// What.
    pub fn problem(&self) -> &Problem {
        &self.0.1
    }
}
