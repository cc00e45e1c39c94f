//! Contact networks from DEM codes (LAMMPS, LIGGGHTS, YADE, MercuryDPM, …) as
//! CSV, read into an [`Assembly`] for the homogenization of eqs. 12 and 16.
//!
//! # The contact file
//! A header whose column names (case-insensitive, any order) select the fields;
//! one row per contact, comma-separated:
//!
//! | columns | field | |
//! |---|---|---|
//! | `lx,ly[,lz]` | branch vector $\mathbf l$ from the centre of particle 1 to that of particle 2 | required, unless rebuilt from positions |
//! | `fx,fy[,fz]` | the contact force **on particle 2**, as DEM codes report it (repulsive, along $+\mathbf n$, in compression) | optional |
//! | `fnx,fny[,fnz],ftx,fty[,ftz]` | the same force as normal + tangential parts (summed) | instead of `fx…` |
//! | `kn,kt` | contact stiffnesses $k_N$, $k_T$ of eq. 8 | optional |
//! | `id1,id2` | particle ids (non-negative integers) | optional; required with positions |
//! | `r1,r2` | particle radii, kept per contact ([`DemData::contact_radii`]) | optional |
//! | `nx,ny[,nz]` | the contact normal (non-spherical particles), kept per contact ([`DemData::normals`]) | optional |
//!
//! A file without `z` columns is 2-D (discs, $V$ an area) and gives $D = 2$
//! results; with them, $D = 3$. Other columns (overlaps, torques, …) are
//! accepted, not used, and listed in [`DemData::ignored_columns`].
//!
//! **Contact normals.** With `nx,ny[,nz]` the contact directions of the
//! network statistics ([`crate::network`]) are these normals, otherwise the
//! branch directions; [`DemData::directions`] says which. Each normal must
//! have unit length within [`NORMAL_TOLERANCE`] $= 10^{-6}$ (the rounding of 7
//! printed digits is below it; a wrong column is far outside) and is stored
//! normalised. The branch vectors stay those of `lx…` (eqs. 12, 16 use them).
//!
//! **Signs.** The CSV force is the force on particle 2. It is stored as such
//! ([`Contact::with_force_on_particle2`]); the one conversion to mohr's
//! tension-positive convention, [`crate::granular::dem_to_mohr`], is applied by
//! [`Contact::force`], so a compressed packing has a negative stress.
//!
//! # Branch vectors from positions
//! When the contact file has `id1,id2` but no `l` columns, give a positions file
//! `id,x,y[,z]` (one row per particle, every particle once; rattlers may be
//! listed) and a periodic cell: each branch vector is the minimum image of
//! $\mathbf x_2 - \mathbf x_1$ in fractional coordinates ([`Cell::minimum_image`](crate::granular::Cell::minimum_image)).
//! The number of particles, and so the coordination number $Z = 2N_c/N_p$, is
//! then the number of rows of the positions file.
//!
//! # The volume
//! [`Volume::Given`] ($V > 0$, the area in 2-D) or [`Volume::Cell`]: $D$ cell
//! vectors, from flags or from the JSON sidecar
//! `{"cell": [[h1x, h1y, h1z], [h2x, h2y, h2z], [h3x, h3y, h3z]]}`
//! ([`CellVectors::from_json`]); $V = |\det\mathbf h|$.
//!
//! # Errors
//! Every malformed input is refused with the file, the line and the column
//! (number and name) of the offending field, the value, and the fix
//! ([`DemError`]): a missing column, a non-numeric, NaN or infinite field, a
//! row with the wrong number of fields, a zero-length branch vector, $V \le 0$,
//! an unknown particle id, a degenerate cell, a line longer than 1 MiB (an
//! endless input without newlines), a contact of a particle with itself
//! (`id1 = id2`), the same contact twice (same pair of ids, same branch
//! vector: refused rather than warned, since its force would count twice).
//! No row is skipped.
//!
//! ```
//! use mohr_core::dem::{parse, DemAssembly, Source, Volume};
//! let csv = "lx,ly,fx,fy\n1,0,2,0\n0,1,0,2\n";
//! let volume = Volume::Given { value: 1.0, source: "--volume".into() };
//! let data = parse(Source::new("square.csv", csv.as_bytes()), None::<Source<&[u8]>>, &volume)?;
//! let DemAssembly::Two(a) = &data.assembly else { panic!("2-D file") };
//! // Forces pushing particle 2 away: compression, σ = -2·1 (tension positive).
//! assert_eq!(a.stress().unwrap().sym[(0, 0)], -2.0);
//! # Ok::<(), mohr_core::dem::DemError>(())
//! ```

mod error;
mod header;
mod limit;
mod periodic;
mod row;

pub use error::{Column, DemError, Location, Problem};
pub use header::{BranchSource, ForceColumns};
pub use periodic::{CellVectors, Volume};

use crate::granular::{Assembly, Contact, GranularError};
use crate::network::fabric::{DirectionSource, NORMAL_TOLERANCE};
use crate::network::{NetworkError, Summary};
use crate::tensor::tensor2::Vector;
use header::{Layout, Names};
use periodic::{Positions, positions_header, read_positions};
use row::Row;
use std::fs::File;
use std::io::Read;
use std::path::Path;

/// A named CSV input (the name is used in error messages).
#[derive(Debug)]
pub struct Source<R> {
    /// The name, e.g. the path as the user typed it.
    pub name: String,
    /// The bytes.
    pub reader: R,
}

impl<R: Read> Source<R> {
    /// The input `reader` called `name`.
    pub fn new(name: &str, reader: R) -> Self {
        Self {
            name: name.to_string(),
            reader,
        }
    }
}

impl Source<File> {
    /// Opens the file at `path`.
    ///
    /// # Errors
    /// [`Problem::Io`] naming the file.
    pub fn open(path: &Path) -> Result<Self, DemError> {
        let name = path.display().to_string();
        let file = File::open(path).map_err(|e| DemError::new(Location::file(&name), e))?;
        Ok(Self { name, reader: file })
    }
}

/// The assembly in the dimension of the file.
#[derive(Debug, Clone, PartialEq)]
pub enum DemAssembly {
    /// Discs (no `z` columns).
    Two(Assembly<2>),
    /// Spheres.
    Three(Assembly<3>),
}

/// What was read.
#[derive(Debug, Clone, PartialEq)]
pub struct DemData {
    /// The contacts in their volume.
    pub assembly: DemAssembly,
    /// The contact file's name.
    pub file: String,
    /// Where the branch vectors came from.
    pub branch: BranchSource,
    /// How the forces were given.
    pub forces: ForceColumns,
    /// Columns accepted but not used.
    pub ignored_columns: Vec<String>,
    /// Mean, smallest and largest particle radius over `r1,r2`, when given.
    pub radii: Option<[f64; 3]>,
    /// The radii `[r1, r2]` of each contact, in row order, when given (kept
    /// beside the contacts: [`Contact`] stays small for the homogenization loop).
    pub contact_radii: Option<Vec<[f64; 2]>>,
    /// The unit contact normals `nx,ny[,nz]`, $D$ components per contact in row
    /// order, when given ([`DemData::normal_vectors`]).
    pub normals: Option<Vec<f64>>,
    /// Where the contact directions come from: the normals when given, else the branch vectors.
    pub directions: DirectionSource,
}

impl DemData {
    /// The dimension $D$.
    pub fn dim(&self) -> usize {
        match self.assembly {
            DemAssembly::Two(_) => 2,
            DemAssembly::Three(_) => 3,
        }
    }

    /// The contact normals as vectors of dimension `D` (for
    /// [`crate::network::Network::with_normals`]); `None` without normals or
    /// when `D` is not the file's dimension.
    pub fn normal_vectors<const D: usize>(&self) -> Option<Vec<Vector<D>>> {
        let flat = self.normals.as_ref().filter(|_| self.dim() == D)?;
        Some(
            flat.chunks_exact(D)
                .map(Vector::<D>::from_column_slice)
                .collect(),
        )
    }

    /// The distribution of the particle radii over the contact ends (each
    /// contact gives $r_1$ and $r_2$, so a particle counts once per contact:
    /// the contact-weighted radius distribution), with `bins` histogram bins;
    /// `None` without `r1,r2`.
    ///
    /// # Errors
    /// [`NetworkError::Empty`] for `bins = 0`.
    pub fn radius_summary(&self, bins: usize) -> Option<Result<Summary, NetworkError>> {
        let radii: Vec<f64> = self
            .contact_radii
            .as_ref()?
            .iter()
            .flatten()
            .copied()
            .collect();
        Some(Summary::of(&radii, bins))
    }
}

/// What [`build`] reads besides the assembly.
struct Extras {
    radii: Option<[f64; 3]>,
    contact_radii: Option<Vec<[f64; 2]>>,
    normals: Option<Vec<f64>>,
}

pub(crate) fn csv_error(file: &str, e: &csv::Error) -> DemError {
    if let Some(limit::LineTooLong { line }) = limit::line_too_long(e) {
        return DemError::new(
            Location::line(file, line),
            Problem::LineTooLong {
                max: limit::MAX_LINE,
            },
        );
    }
    let location = match e.position() {
        Some(p) => Location::line(file, p.line()),
        None => Location::file(file),
    };
    DemError::new(location, Problem::Csv(e.to_string()))
}

fn csv_reader<R: Read>(reader: R) -> csv::Reader<limit::LineCap<R>> {
    // Fields are trimmed where they are parsed (`Row`), cheaper than csv's Trim::All.
    csv::ReaderBuilder::new()
        .flexible(true)
        .from_reader(limit::LineCap::new(reader))
}

/// Reads the contact file `contacts` (and the positions file, if any) into an assembly.
///
/// # Errors
/// [`DemError`] with file, line and column; see the [module docs](self).
pub fn read(
    contacts: &Path,
    positions: Option<&Path>,
    volume: &Volume,
) -> Result<DemData, DemError> {
    let positions = positions.map(Source::open).transpose()?;
    parse(Source::open(contacts)?, positions, volume)
}

/// Parses a contact CSV (and a positions CSV, if any) from readers.
///
/// # Errors
/// [`DemError`] with file, line and column; see the [module docs](self).
pub fn parse<R: Read, P: Read>(
    contacts: Source<R>,
    positions: Option<Source<P>>,
    volume: &Volume,
) -> Result<DemData, DemError> {
    let file = contacts.name;
    let mut reader = csv_reader(contacts.reader);
    let header = reader.headers().map_err(|e| csv_error(&file, &e))?.clone();
    let names = Names::new(&file, &header)?;
    let mut positions = match positions {
        Some(p) => {
            let mut r = csv_reader(p.reader);
            let (names, dim) = positions_header(&p.name, &mut r)?;
            Some((p.name, names, dim, r))
        }
        None => None,
    };
    let layout = Layout::resolve(&names, positions.as_ref().map(|p| p.2))?;
    let pos = positions
        .as_mut()
        .map(|(n, h, _, r)| (n.as_str(), h.as_slice(), r));
    let (assembly, extras) = match layout.dim {
        2 => build::<2, _, _>(&file, &layout, &mut reader, pos, volume)
            .map(|(a, r)| (DemAssembly::Two(a), r))?,
        _ => build::<3, _, _>(&file, &layout, &mut reader, pos, volume)
            .map(|(a, r)| (DemAssembly::Three(a), r))?,
    };
    let directions = if extras.normals.is_some() {
        DirectionSource::ContactNormals
    } else {
        DirectionSource::Branch
    };
    Ok(DemData {
        assembly,
        branch: if layout.branch.is_some() {
            BranchSource::Columns
        } else {
            BranchSource::MinimumImage
        },
        forces: layout.force_form,
        ignored_columns: layout.ignored,
        radii: extras.radii,
        contact_radii: extras.contact_radii,
        normals: extras.normals,
        directions,
        file,
    })
}

type PositionsReader<'a, P> = (&'a str, &'a [String], &'a mut csv::Reader<P>);

fn build<const D: usize, R: Read, P: Read>(
    file: &str,
    layout: &Layout,
    reader: &mut csv::Reader<R>,
    positions: Option<PositionsReader<'_, P>>,
    volume: &Volume,
) -> Result<(Assembly<D>, Extras), DemError> {
    let (cell, given) = match volume {
        Volume::Cell(v) => (Some(v.cell::<D>()?), f64::NAN),
        Volume::Given { value, source } => (None, Volume::checked(*value, source)?),
    };
    let positions: Option<Positions<D>> = match positions {
        Some((name, names, r)) => {
            if cell.is_none() {
                return Err(DemError::new(
                    Location::file(file),
                    Problem::Conflict(
                        "rebuilding branch vectors from positions by the minimum-image convention needs the periodic cell; give the cell vectors (--cell FILE or --cell-vector) instead of --volume".into(),
                    ),
                ));
            }
            Some(read_positions::<D, P>(name, names, r)?)
        }
        None => None,
    };
    let mut contacts = Vec::new();
    let mut seen = std::collections::HashMap::<([u64; 2], [u64; D]), u64>::new();
    let (mut r_sum, mut r_min, mut r_max) = (0.0, f64::INFINITY, 0.0_f64);
    let mut contact_radii = layout.radii.map(|_| Vec::new());
    let mut normals = layout.normals.map(|_| Vec::new());
    let mut rec = csv::ByteRecord::new();
    while reader
        .read_byte_record(&mut rec)
        .map_err(|e| csv_error(file, &e))?
    {
        let row = Row {
            file,
            names: &layout.names,
            rec: &rec,
            line: rec.position().map_or(0, csv::Position::line),
        };
        row.check_len()?;
        let c = contact::<D>(&row, layout, positions.as_ref(), cell.as_ref())?;
        if let Some([a, b]) = c.ids() {
            // The pair in one order, the branch vector pointing from the first.
            let (pair, sign) = if a < b { ([a, b], 1.0) } else { ([b, a], -1.0) };
            let branch: [u64; D] = std::array::from_fn(|i| (sign * c.branch()[i] + 0.0).to_bits());
            if let Some(&first) = seen.get(&(pair, branch)) {
                let problem = Problem::DuplicateContact {
                    id1: a,
                    id2: b,
                    first,
                };
                return Err(DemError::new(Location::line(file, row.line), problem));
            }
            seen.insert((pair, branch), row.line);
        }
        contacts.push(c);
        if let (Some([i, j]), Some(out)) = (layout.radii, contact_radii.as_mut()) {
            let mut pair = [0.0; 2];
            for (slot, k) in pair.iter_mut().zip([i, j]) {
                let r = row.number(k)?;
                if r <= 0.0 {
                    let bad = GranularError::BadRadius {
                        what: "particle radius",
                        value: r,
                    };
                    return Err(DemError::new(row.at(k), bad));
                }
                (r_sum, r_min, r_max) = (r_sum + r, r_min.min(r), r_max.max(r));
                *slot = r;
            }
            out.push(pair);
        }
        if let (Some(idx), Some(out)) = (layout.normals, normals.as_mut()) {
            let n = row.vector::<D>(&idx)?;
            let length = n.norm();
            if (length - 1.0).abs() > NORMAL_TOLERANCE {
                let bad = Problem::NotUnitNormal {
                    length,
                    tolerance: NORMAL_TOLERANCE,
                };
                return Err(DemError::new(row.at(idx[0]), bad));
            }
            out.extend((n / length).iter());
        }
    }
    if contacts.is_empty() {
        return Err(DemError::new(Location::file(file), Problem::NoRows));
    }
    let radii = layout
        .radii
        .map(|_| [r_sum / (2 * contacts.len()) as f64, r_min, r_max]);
    let whole = |e: GranularError| DemError::new(Location::file(file), e);
    let assembly = match cell {
        Some(cell) => Assembly::periodic(contacts, cell),
        None => Assembly::new(contacts, given),
    }
    .map_err(whole)?;
    let assembly = match &positions {
        Some(p) => assembly.with_particles(p.at.len()).map_err(whole)?,
        None => assembly,
    };
    let extras = Extras {
        radii,
        contact_radii,
        normals,
    };
    Ok((assembly, extras))
}

/// The contact of one row.
fn contact<const D: usize>(
    row: &Row<'_>,
    layout: &Layout,
    positions: Option<&Positions<D>>,
    cell: Option<&crate::granular::Cell<D>>,
) -> Result<Contact<D>, DemError> {
    let ids = match layout.ids {
        Some([i, j]) => Some(([i, j], [row.id(i)?, row.id(j)?])),
        None => None,
    };
    if let Some((cols, [a, b])) = ids
        && a == b
    {
        return Err(DemError::new(
            row.at(cols[1]),
            Problem::SelfContact { id: a },
        ));
    }
    let (l, l_col) = match (layout.branch, positions, cell, ids) {
        (Some(idx), ..) => (row.vector::<D>(&idx)?, idx[0]),
        (None, Some(p), Some(cell), Some((cols, ids))) => {
            let x = |k: usize| {
                p.at.get(&ids[k]).ok_or_else(|| {
                    DemError::new(
                        row.at(cols[k]),
                        Problem::UnknownParticle {
                            id: ids[k],
                            positions: p.file.clone(),
                        },
                    )
                })
            };
            (cell.minimum_image(&(x(1)? - x(0)?)), cols[1])
        }
        _ => {
            let text = "no branch vectors: give the columns lx,ly[,lz], or id1,id2 with a positions file and a periodic cell";
            return Err(DemError::new(row.at(0), Problem::Conflict(text.into())));
        }
    };
    let mut c = Contact::new(l).map_err(|e| DemError::new(row.at(l_col), e))?;
    if let Some(idx) = layout.force {
        let mut f = row.vector::<D>(&idx)?;
        if let Some(t) = layout.force_tangential {
            f += row.vector::<D>(&t)?;
        }
        c = c
            .with_force_on_particle2(f)
            .map_err(|e| DemError::new(row.at(idx[0]), e))?;
    }
    if let Some([i, j]) = layout.stiffness {
        c = c
            .with_stiffness(row.number(i)?, row.number(j)?)
            .map_err(|e| DemError::new(row.at(i), e))?;
    }
    if let Some((_, [a, b])) = ids {
        c = c.with_ids(a, b);
    }
    Ok(c)
}
