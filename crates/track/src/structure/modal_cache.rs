//! The modal model on disk: keyed by a SHA-256 of everything that determines it (the assembled
//! stiffness and mass matrices of every component, the cut-off, the damping rule and this file
//! format), so a changed input never reuses stale modes. Written atomically (temporary file, then
//! rename), read back with its sizes and hash checked.

use std::io::{BufReader, BufWriter, Read, Write};
use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

use super::modal::{ModalComponent, ModalModel};
use super::model::TrackStructure;
use super::structure_file::StructureFile;
use crate::error::TrackError;

const MAGIC: &[u8; 16] = b"STOCHRAIL-MODES1";

/// The hash of the inputs of a modal model.
pub fn modal_hash(structure: &TrackStructure, file: &StructureFile) -> String {
    let mut h = Sha256::new();
    h.update(MAGIC);
    h.update(file.fmax_hz.to_le_bytes());
    h.update(file.modal_damping.to_le_bytes());
    for row in &file.damping_table {
        h.update(row.up_to_hz.to_le_bytes());
        h.update(row.ratio.to_le_bytes());
    }
    for c in 0..structure.components.len() {
        let (k, m) = structure.component_matrices(c);
        for a in [&k, &m] {
            h.update((a.n as u64).to_le_bytes());
            for &r in &a.row_start {
                h.update((r as u64).to_le_bytes());
            }
            for &col in &a.columns {
                h.update((col as u64).to_le_bytes());
            }
            for &v in &a.values {
                h.update(v.to_le_bytes());
            }
        }
    }
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

/// The default cache folder: `$STOCHRAIL_CACHE`, else `$XDG_CACHE_HOME/stochrail`, else
/// `$HOME/.cache/stochrail`; `None` if none is set.
pub fn default_cache_dir() -> Option<PathBuf> {
    if let Some(d) = std::env::var_os("STOCHRAIL_CACHE") {
        return Some(PathBuf::from(d));
    }
    if let Some(d) = std::env::var_os("XDG_CACHE_HOME") {
        return Some(PathBuf::from(d).join("stochrail"));
    }
    std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache").join("stochrail"))
}

/// The modes of `structure`: from `cache` if a file with the inputs' hash is there, else computed
/// (and then stored in `cache`). `cache = None` always computes.
pub fn obtain_modes(
    structure: TrackStructure,
    file: &StructureFile,
    cache: Option<&Path>,
) -> Result<ModalModel, TrackError> {
    let hash = modal_hash(&structure, file);
    if let Some(dir) = cache {
        let path = dir.join(format!("modes-{}.bin", &hash[..32]));
        if path.exists() {
            match read(&path, &structure, &hash) {
                Ok(components) => {
                    return Ok(ModalModel {
                        structure,
                        components,
                        fmax: file.fmax_hz,
                        hash,
                        seconds: 0.0,
                    });
                }
                // A damaged or foreign file is recomputed and replaced.
                Err(_) => {
                    let _ = std::fs::remove_file(&path);
                }
            }
        }
        let model = ModalModel::compute(structure, file.fmax_hz, &|f| file.damping_at(f), hash)?;
        write(dir, &path, &model)?;
        return Ok(model);
    }
    ModalModel::compute(structure, file.fmax_hz, &|f| file.damping_at(f), hash)
}

fn cache_error(path: &Path, e: impl std::fmt::Display) -> TrackError {
    TrackError::Cache {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

fn write(dir: &Path, path: &Path, model: &ModalModel) -> Result<(), TrackError> {
    std::fs::create_dir_all(dir).map_err(|e| cache_error(dir, e))?;
    let tmp = path.with_extension(format!("tmp{}", std::process::id()));
    {
        let f = std::fs::File::create(&tmp).map_err(|e| cache_error(&tmp, e))?;
        let mut w = BufWriter::new(f);
        let mut put = |bytes: &[u8]| w.write_all(bytes).map_err(|e| cache_error(&tmp, e));
        put(MAGIC)?;
        put(model.hash.as_bytes())?;
        put(&(model.components.len() as u64).to_le_bytes())?;
        for c in &model.components {
            let n = c.shapes.len() / c.modes().max(1);
            put(&(n as u64).to_le_bytes())?;
            put(&(c.modes() as u64).to_le_bytes())?;
            put(&c.residual_max.to_le_bytes())?;
            for v in c
                .frequencies
                .iter()
                .chain(&c.omega)
                .chain(&c.damping)
                .chain(&c.shapes)
            {
                put(&v.to_le_bytes())?;
            }
        }
        w.flush().map_err(|e| cache_error(&tmp, e))?;
    }
    std::fs::rename(&tmp, path).map_err(|e| cache_error(path, e))
}

fn read(
    path: &Path,
    structure: &TrackStructure,
    hash: &str,
) -> Result<Vec<ModalComponent>, TrackError> {
    let f = std::fs::File::open(path).map_err(|e| cache_error(path, e))?;
    let mut r = BufReader::new(f);
    let mut magic = [0u8; 16];
    r.read_exact(&mut magic).map_err(|e| cache_error(path, e))?;
    let mut stored = vec![0u8; hash.len()];
    r.read_exact(&mut stored)
        .map_err(|e| cache_error(path, e))?;
    if &magic != MAGIC || stored != hash.as_bytes() {
        return Err(cache_error(path, "not the modes of these inputs"));
    }
    let mut word = [0u8; 8];
    let mut u64_ = |r: &mut BufReader<std::fs::File>| -> Result<u64, TrackError> {
        r.read_exact(&mut word).map_err(|e| cache_error(path, e))?;
        Ok(u64::from_le_bytes(word))
    };
    let count = u64_(&mut r)? as usize;
    if count != structure.components.len() {
        return Err(cache_error(path, "component count differs"));
    }
    let mut out = Vec::with_capacity(count);
    for comp in &structure.components {
        let n = u64_(&mut r)? as usize;
        let modes = u64_(&mut r)? as usize;
        let residual_max = f64::from_bits(u64_(&mut r)?);
        if n != comp.dofs.len() && modes > 0 {
            return Err(cache_error(path, "component size differs"));
        }
        let mut vec_of = |len: usize| -> Result<Vec<f64>, TrackError> {
            let mut bytes = vec![0u8; len * 8];
            r.read_exact(&mut bytes).map_err(|e| cache_error(path, e))?;
            Ok(bytes
                .chunks_exact(8)
                .map(|c| f64::from_le_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]))
                .collect())
        };
        let frequencies = vec_of(modes)?;
        let omega = vec_of(modes)?;
        let damping = vec_of(modes)?;
        let shapes = vec_of(comp.dofs.len() * modes)?;
        out.push(ModalComponent {
            frequencies,
            omega,
            damping,
            shapes,
            residual_max,
        });
    }
    Ok(out)
}
