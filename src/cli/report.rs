//! `mohr report`: regenerate the report.

use super::Failure;
use std::path::PathBuf;

/// Arguments of `mohr report`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Output directory (created if missing); index.md and the SVG figures are
    /// written there. It must be missing, empty, or one an earlier report wrote
    /// (marked by its .mohr-report file), so no other file is replaced.
    #[arg(long)]
    out: PathBuf,
}

/// Builds the report and writes it.
pub fn run(args: &Args) -> Result<(), Failure> {
    // Refuse a directory the report does not own before the long computation.
    crate::report::owned(&args.out).map_err(|e| Failure::usage(e.to_string()))?;
    let report = crate::report::build().map_err(|e| Failure::runtime(e.to_string()))?;
    let written = report
        .write(&args.out)
        .map_err(|e| Failure::runtime(e.to_string()))?;
    super::print_out(&format!(
        "wrote {written} files to {}\n",
        args.out.display()
    ))
}
