//! mohr: directional constitutive models of granular and cohesive-frictional
//! materials — the discrete (DEM contact) and continuous (microplane) pictures
//! of Kuhl, D'Addetta, Herrmann & Ramm (Granular Matter 2, 2000) side by side.
//!
//! This facade re-exports the workspace crates and holds the report generator
//! and the command-line interface (the `mohr` binary):
//!
//! - [`quadrature`] (mohr-quadrature): certified rules on the circle and the sphere;
//! - [`core`] (mohr-core): tensors, fabric, granular and microplane models;
//! - [`verify`] (mohr-verify): the exact layer, the paper's identities and
//!   its §4.3 example ([`verify::example43`]);
//! - [`report`]: the report that regenerates the paper's tables and figures;
//! - [`cli`]: argument parsing and printing for the binary.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub use mohr_core as core;
pub use mohr_quadrature as quadrature;
pub use mohr_verify as verify;

pub mod cli;
pub mod report;

/// The temporary name mohr writes `target` under before renaming it over
/// the target: `.NAME.mohr-PID.tmp` beside it, the process id keeping it
/// apart from any file of the user's (and from another mohr run).
pub(crate) fn temporary_beside(target: &std::path::Path) -> std::path::PathBuf {
    let name = target
        .file_name()
        .map_or_else(Default::default, |n| n.to_string_lossy());
    target.with_file_name(format!(".{name}.mohr-{}.tmp", std::process::id()))
}

/// Creates `path` for writing, failing if anything exists there: a
/// temporary is never written over a file mohr did not create.
pub(crate) fn create_exclusive(path: &std::path::Path) -> std::io::Result<std::fs::File> {
    std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(path)
}

/// Writes `contents` to `target` through a temporary file beside it
/// ([`temporary_beside`], created exclusively) that is renamed over it, so
/// that `target` is either the old file or the whole new one; the temporary
/// file is removed on failure.
pub(crate) fn write_atomically(target: &std::path::Path, contents: &str) -> std::io::Result<()> {
    use std::io::Write;
    let tmp = temporary_beside(target);
    let mut file = create_exclusive(&tmp)?;
    file.write_all(contents.as_bytes())
        .and_then(|()| file.sync_all())
        .and_then(|()| std::fs::rename(&tmp, target))
        .inspect_err(|_| {
            let _ = std::fs::remove_file(&tmp);
        })
}
