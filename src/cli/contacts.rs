//! What `mohr homogenize` and `mohr calibrate` share: the volume of a contact
//! network (`--volume`, `--cell` or `--cell-vector`), one piece of code for both.

use super::Failure;
use mohr_core::dem::{CellVectors, Volume};
use std::path::PathBuf;

/// The volume of the network: given, or that of its periodic cell.
#[derive(Debug, clap::Args)]
#[group(id = "volume_source", required = true, multiple = false)]
pub struct VolumeArgs {
    /// Volume V of the assembly (the area in 2-D).
    #[arg(long, allow_negative_numbers = true)]
    volume: Option<f64>,
    /// JSON sidecar with the periodic cell: {"cell": [[h1x,h1y,h1z],[h2x,…],[h3x,…]]}.
    #[arg(long)]
    cell: Option<PathBuf>,
    /// One periodic cell vector, comma-separated; give it D times.
    #[arg(long = "cell-vector", allow_negative_numbers = true)]
    cell_vector: Vec<String>,
}

/// The [`Volume`] the arguments name; a sidecar that cannot be read or
/// parsed, or a malformed cell vector, is a usage error naming the fix.
pub fn volume(args: &VolumeArgs) -> Result<Volume, Failure> {
    if let Some(v) = args.volume {
        return Ok(Volume::Given {
            value: v,
            source: "--volume".into(),
        });
    }
    if let Some(path) = &args.cell {
        let name = path.display().to_string();
        let text = mohr_core::input::read_to_string(path)
            .map_err(|e| Failure::usage(format!("the cell sidecar {e}")))?;
        return CellVectors::from_json(&text, &name)
            .map(Volume::Cell)
            .map_err(|e| Failure::usage(e.to_string()));
    }
    let vectors = args
        .cell_vector
        .iter()
        .map(|v| {
            v.split(',')
                .map(|x| x.trim().parse::<f64>())
                .collect::<Result<Vec<f64>, _>>()
                .map_err(|_| {
                    Failure::usage(format!(
                        "--cell-vector {v}: write the components comma-separated, e.g. --cell-vector 4,0,0"
                    ))
                })
        })
        .collect::<Result<_, _>>()?;
    Ok(Volume::Cell(CellVectors {
        vectors,
        source: "--cell-vector".into(),
    }))
}
