//! The header of a contact CSV: which column holds which field.

use super::error::{DemError, Location, Problem};
use std::collections::HashMap;

/// How the force on particle 2 is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ForceColumns {
    /// No force columns.
    None,
    /// The total force `fx,fy[,fz]`.
    Total,
    /// Normal and tangential parts `fnx,fny[,fnz],ftx,fty[,ftz]`, summed.
    Parts,
}

/// Where the branch vectors come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BranchSource {
    /// The columns `lx,ly[,lz]`.
    Columns,
    /// Rebuilt from particle positions by the minimum-image convention.
    MinimumImage,
}

/// Column indices (0-based) of each field; unused components are `usize::MAX`.
#[derive(Debug, Clone)]
pub(crate) struct Layout {
    pub names: Vec<String>,
    pub dim: usize,
    pub branch: Option<[usize; 3]>,
    pub force: Option<[usize; 3]>,
    pub force_tangential: Option<[usize; 3]>,
    pub force_form: ForceColumns,
    pub stiffness: Option<[usize; 2]>,
    pub ids: Option<[usize; 2]>,
    pub radii: Option<[usize; 2]>,
    pub normals: Option<[usize; 3]>,
    pub ignored: Vec<String>,
}

const KNOWN: [&str; 22] = [
    "lx", "ly", "lz", "fx", "fy", "fz", "fnx", "fny", "fnz", "ftx", "fty", "ftz", "kn", "kt",
    "id1", "id2", "r1", "r2", "nx", "ny", "nz", "",
];

/// Column lookup by lower-cased name, refusing duplicates.
pub(crate) struct Names<'a> {
    file: &'a str,
    map: HashMap<String, usize>,
    pub list: Vec<String>,
}

impl<'a> Names<'a> {
    pub fn new(file: &'a str, header: &csv::StringRecord) -> Result<Self, DemError> {
        let mut map = HashMap::new();
        let mut list = Vec::new();
        for (i, raw) in header.iter().enumerate() {
            let raw = raw.trim();
            let name = raw.to_ascii_lowercase();
            if let Some(&first) = map.get(&name) {
                return Err(DemError::new(
                    Location::field(file, 1, i + 1, Some(raw)),
                    Problem::DuplicateColumn {
                        name,
                        first: first + 1,
                    },
                ));
            }
            map.insert(name.clone(), i);
            list.push(name);
        }
        Ok(Self { file, map, list })
    }

    pub fn get(&self, name: &str) -> Option<usize> {
        self.map.get(name).copied()
    }

    pub fn has(&self, name: &str) -> bool {
        self.map.contains_key(name)
    }

    fn header_error(&self, problem: Problem) -> DemError {
        DemError::new(Location::line(self.file, 1), problem)
    }

    pub fn missing(&self, missing: &str, why: &str) -> DemError {
        self.header_error(Problem::MissingColumn {
            missing: missing.to_string(),
            why: why.to_string(),
            present: self.list.join(","),
        })
    }

    pub fn conflict(&self, text: String) -> DemError {
        self.header_error(Problem::Conflict(text))
    }

    /// The columns `prefix{x,y[,z]}` for dimension `dim`; `None` if none of them is present.
    pub fn vector(
        &self,
        prefix: &str,
        dim: usize,
        why: &str,
    ) -> Result<Option<[usize; 3]>, DemError> {
        let axes = ["x", "y", "z"];
        let any = axes[..dim]
            .iter()
            .any(|a| self.has(&format!("{prefix}{a}")));
        if dim == 2 && self.has(&format!("{prefix}z")) {
            return Err(self.conflict(format!(
                "column `{prefix}z` is given but the contacts are 2-D (no `lz`, or positions without `z`); remove `{prefix}z` or give the z columns of the branch vector"
            )));
        }
        if !any {
            return Ok(None);
        }
        let mut idx = [usize::MAX; 3];
        for (k, a) in axes[..dim].iter().enumerate() {
            let name = format!("{prefix}{a}");
            idx[k] = self.get(&name).ok_or_else(|| self.missing(&name, why))?;
        }
        Ok(Some(idx))
    }

    /// A pair of columns that must come together; `None` if neither is present.
    pub fn pair(&self, a: &str, b: &str, why: &str) -> Result<Option<[usize; 2]>, DemError> {
        match (self.get(a), self.get(b)) {
            (None, None) => Ok(None),
            (Some(i), Some(j)) => Ok(Some([i, j])),
            (Some(_), None) => Err(self.missing(b, why)),
            (None, Some(_)) => Err(self.missing(a, why)),
        }
    }
}

impl Layout {
    /// Resolves the header. `positions_dim` is the dimension of the positions
    /// file when the branch vectors are to be rebuilt from it.
    pub fn resolve(names: &Names<'_>, positions_dim: Option<usize>) -> Result<Self, DemError> {
        let has_branch = names.has("lx") || names.has("ly") || names.has("lz");
        let dim = match (has_branch, positions_dim) {
            (true, Some(_)) => {
                return Err(names.conflict(
                    "the contacts have branch columns lx,ly[,lz] and particle positions are given too; give one source of branch vectors: drop the positions file or the l columns".into(),
                ));
            }
            (true, None) => {
                if names.has("lz") {
                    3
                } else {
                    2
                }
            }
            (false, Some(d)) => d,
            (false, None) => {
                return Err(names.missing(
                    "lx",
                    "the branch vector from particle 1 to particle 2 is lx,ly[,lz] (or give id1,id2 with a positions file and a periodic cell)",
                ));
            }
        };
        let branch = if has_branch {
            names.vector("l", dim, "the branch vector is lx,ly[,lz]")?
        } else {
            None
        };
        let total = names.vector("f", dim, "the force on particle 2 is fx,fy[,fz]")?;
        let normal = names.vector("fn", dim, "the normal part of the force is fnx,fny[,fnz]")?;
        let tangential = names.vector(
            "ft",
            dim,
            "the tangential part of the force is ftx,fty[,ftz]",
        )?;
        let (force, force_tangential, force_form) = match (total, normal, tangential) {
            (Some(_), Some(_), _) | (Some(_), _, Some(_)) => {
                return Err(names.conflict(
                    "the force is given both as fx,fy[,fz] and as parts fn*,ft*; keep one form"
                        .into(),
                ));
            }
            (Some(f), None, None) => (Some(f), None, ForceColumns::Total),
            (None, Some(n), Some(t)) => (Some(n), Some(t), ForceColumns::Parts),
            (None, Some(_), None) => {
                return Err(names.missing(
                    "ftx",
                    "a normal part fn* needs the tangential part ftx,fty[,ftz]",
                ));
            }
            (None, None, Some(_)) => {
                return Err(names.missing(
                    "fnx",
                    "a tangential part ft* needs the normal part fnx,fny[,fnz]",
                ));
            }
            (None, None, None) => (None, None, ForceColumns::None),
        };
        let ids = names.pair("id1", "id2", "particle ids come in pairs id1,id2")?;
        if branch.is_none() && ids.is_none() {
            return Err(names.missing(
                "id1",
                "rebuilding branch vectors from positions needs the particle ids id1,id2 of each contact",
            ));
        }
        let ignored = names
            .list
            .iter()
            .filter(|n| !KNOWN.contains(&n.as_str()))
            .cloned()
            .collect();
        Ok(Self {
            names: names.list.clone(),
            dim,
            branch,
            force,
            force_tangential,
            force_form,
            stiffness: names.pair("kn", "kt", "stiffnesses come in pairs kn,kt")?,
            ids,
            radii: names.pair("r1", "r2", "radii come in pairs r1,r2")?,
            normals: names.vector("n", dim, "the contact normal is nx,ny[,nz]")?,
            ignored,
        })
    }
}
