//! Report section "Beyond the paper: polydisperse, anisotropic packings"
//! (issue 11): the LAMMPS packings, their contact distribution, the exact
//! identity of the calibrated model with eq. 16, and the §4.3 example on the
//! anisotropic packing.
//!
//! The fixtures are compiled in ([`include_str!`] from
//! `core/tests/fixtures/lammps/` under the workspace root), so `mohr report`
//! gives the same section from any working directory.
//!
//! The section is a list of subsections, each one call `add(&packings, &mut part)`
//! in [`section`]: the packings, the contact distribution, the equivalence
//! with eq. 16, the plastic response against every contact (issue 11 §4, from
//! `mohr_verify::plastic`) and the §4.3 example on the anisotropic packing.

mod distribution;
pub mod equivalence;
mod example43;
mod packings;
mod plastic;

use super::{Figure, ReportError, Section};
use mohr_core::dem::{self, CellVectors, DemData, Source, Volume};

/// The title of the section.
pub const TITLE: &str = "Beyond the paper: polydisperse, anisotropic packings";

/// One LAMMPS fixture as compiled in: its stem and its three files.
struct Fixture {
    stem: &'static str,
    contacts: &'static str,
    cell: &'static str,
    lammps: &'static str,
}

macro_rules! fixture {
    ($stem:literal) => {
        Fixture {
            stem: $stem,
            contacts: include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/core/tests/fixtures/lammps/",
                $stem,
                "-contacts.csv"
            )),
            cell: include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/core/tests/fixtures/lammps/",
                $stem,
                "-cell.json"
            )),
            lammps: include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/core/tests/fixtures/lammps/",
                $stem,
                "-lammps.json"
            )),
        }
    };
}

/// The packings of the section, in the order of its tables.
const FIXTURES: &[Fixture] = &[
    fixture!("spheres-iso"),
    fixture!("spheres-tri"),
    fixture!("discs-iso"),
    fixture!("discs-tri"),
];

/// The anisotropic 3-D packing on which the §4.3 example is repeated.
pub const ANISOTROPIC: &str = "spheres-tri";

/// A packing read from its fixture.
pub struct Packing {
    /// The fixture's stem, e.g. `spheres-iso`.
    pub stem: &'static str,
    /// The contacts in their periodic cell.
    pub data: DemData,
    /// The number of particles $N_p$ (rattlers included), from the LAMMPS side file.
    pub particles: usize,
    /// The particles with at least one contact.
    pub with_contacts: usize,
    /// The LAMMPS state, in words (from the side file).
    pub state: String,
}

fn read(f: &Fixture) -> Result<Packing, ReportError> {
    let fail = |e: &dyn std::fmt::Display| {
        ReportError::section("anisotropic", format!("fixture {}: {e}", f.stem))
    };
    let cell =
        CellVectors::from_json(f.cell, &format!("{}-cell.json", f.stem)).map_err(|e| fail(&e))?;
    let data = dem::parse(
        Source::new(&format!("{}-contacts.csv", f.stem), f.contacts.as_bytes()),
        None::<Source<&[u8]>>,
        &Volume::Cell(cell),
    )
    .map_err(|e| fail(&e))?;
    let side: serde_json::Value = serde_json::from_str(f.lammps).map_err(|e| fail(&e))?;
    let count = |key: &str| {
        side.get(key)
            .and_then(serde_json::Value::as_u64)
            .map(|n| n as usize)
            .ok_or_else(|| fail(&format!("no count `{key}` in {}-lammps.json", f.stem)))
    };
    Ok(Packing {
        stem: f.stem,
        particles: count("particles")?,
        with_contacts: count("particles_with_contacts")?,
        state: side
            .get("state")
            .and_then(serde_json::Value::as_str)
            .unwrap_or("")
            .to_string(),
        data,
    })
}

/// All packings of the section: `spheres-iso`, `spheres-tri`, `discs-iso`, `discs-tri` (the fixtures compiled in).
///
/// # Errors
/// [`ReportError::Section`] for a fixture that does not parse.
pub fn packings() -> Result<Vec<Packing>, ReportError> {
    FIXTURES.iter().map(read).collect()
}

/// The Markdown and the figures of the section as they are built.
#[derive(Debug, Default)]
pub(crate) struct Part {
    /// The Markdown body.
    pub(crate) body: String,
    /// The figures it references.
    pub(crate) figures: Vec<Figure>,
}

impl Part {
    /// Starts a subsection (level 3) titled `title`.
    pub(crate) fn subsection(&mut self, title: &str) {
        self.body.push_str("\n### ");
        self.body.push_str(title);
        self.body.push_str("\n\n");
    }

    /// Adds the figure `name` with its SVG and references it with `caption`.
    pub(crate) fn figure(
        &mut self,
        name: String,
        caption: &str,
        svg: Result<String, String>,
    ) -> Result<(), ReportError> {
        let svg = svg.map_err(|e| ReportError::section("anisotropic", e))?;
        self.body.push_str(&format!("![{caption}]({name})\n\n"));
        self.figures.push(Figure { name, svg });
        Ok(())
    }
}

/// The section and its figures.
///
/// # Errors
/// [`ReportError::Section`] if a fixture does not parse or a computation fails.
pub fn section() -> Result<(Section, Vec<Figure>), ReportError> {
    let packings = packings()?;
    let mut part = Part::default();
    part.body.push_str(
        "The paper restricts itself to equal spheres with a uniform contact distribution and \
         names the next step: a particle model of particles of different sizes gives \
         \"discrete values of a contact distribution function\", the input of a microplane \
         model. Here that step is taken on packings made by LAMMPS (GRANULAR package, periodic \
         cells, frictional, in static equilibrium; the fixtures and their provenance in \
         `core/tests/fixtures/lammps/`, the script in `tools/lammps/`), with the network statistics and \
         calibrations of `mohr_core::network`.\n",
    );
    packings::add(&packings, &mut part)?;
    distribution::add(&packings, &mut part)?;
    equivalence::add(&packings, &mut part)?;
    plastic::add(&packings, &mut part)?;
    example43::add(&packings, &mut part)?;
    Ok((
        Section {
            title: TITLE.into(),
            body: part.body,
        },
        part.figures,
    ))
}

/// Appends the section to `report`.
///
/// # Errors
/// As [`section`].
pub(super) fn add(report: &mut super::Report) -> Result<(), ReportError> {
    let (section, figures) = section()?;
    report.sections.push(section);
    report.figures.extend(figures);
    Ok(())
}

/// The packing named `stem`.
fn find<'a>(packings: &'a [Packing], stem: &str) -> Result<&'a Packing, ReportError> {
    packings
        .iter()
        .find(|p| p.stem == stem)
        .ok_or_else(|| ReportError::section("anisotropic", format!("no fixture {stem}")))
}
