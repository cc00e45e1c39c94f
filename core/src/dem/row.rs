//! One CSV record: typed fields with their location for the error message.

use super::error::{DemError, Location, Problem};
use crate::tensor::tensor2::Vector;

/// A record of a CSV file with its line and the header's names.
pub(crate) struct Row<'a> {
    pub file: &'a str,
    pub names: &'a [String],
    pub rec: &'a csv::ByteRecord,
    pub line: u64,
}

impl Row<'_> {
    /// The location of field `i` (0-based).
    pub fn at(&self, i: usize) -> Location {
        Location::field(
            self.file,
            self.line,
            i + 1,
            self.names.get(i).map(String::as_str),
        )
    }

    /// Refuses a row whose field count differs from the header's.
    pub fn check_len(&self) -> Result<(), DemError> {
        let (found, expected) = (self.rec.len(), self.names.len());
        if found == expected {
            return Ok(());
        }
        Err(DemError::new(
            self.at(found.min(expected)),
            Problem::FieldCount { found, expected },
        ))
    }

    fn text(&self, i: usize) -> Result<&str, DemError> {
        let bytes = self.rec.get(i).unwrap_or_default().trim_ascii();
        std::str::from_utf8(bytes).map_err(|_| {
            DemError::new(
                self.at(i),
                Problem::NotANumber {
                    value: String::from_utf8_lossy(bytes).into_owned(),
                },
            )
        })
    }

    /// Field `i` as a finite number.
    pub fn number(&self, i: usize) -> Result<f64, DemError> {
        let s = self.text(i)?;
        match s.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            Ok(_) => Err(DemError::new(
                self.at(i),
                Problem::NonFinite { value: s.into() },
            )),
            Err(_) => Err(DemError::new(
                self.at(i),
                Problem::NotANumber { value: s.into() },
            )),
        }
    }

    /// Field `i` as a particle id.
    pub fn id(&self, i: usize) -> Result<u64, DemError> {
        let s = self.text(i)?;
        s.parse::<u64>()
            .map_err(|_| DemError::new(self.at(i), Problem::NotAnId { value: s.into() }))
    }

    /// The first `D` of the columns `idx` as a vector.
    pub fn vector<const D: usize>(&self, idx: &[usize; 3]) -> Result<Vector<D>, DemError> {
        let mut v = Vector::<D>::zeros();
        for k in 0..D {
            v[k] = self.number(idx[k])?;
        }
        Ok(v)
    }
}
