//! Assigned probabilities as CSV: a header row with a column `probability` (other columns allowed,
//! e.g. the output of `stochrail points`), one row per point in the order of the history columns.

use std::path::Path;

use anyhow::{Result, bail};

use super::csv_table::CsvTable;

/// How far the probabilities may sum from 1 before `--normalize` is required.
pub const SUM_TOLERANCE: f64 = 1e-9;

/// Reads the `probability` column of `path`.
pub fn read_probabilities_csv(path: &Path) -> Result<Vec<f64>> {
    let mut table = CsvTable::open(path)?;
    let Some(column) = table.header().iter().position(|h| h == "probability") else {
        bail!(
            "{}:1: no column 'probability' in the header (columns: {})",
            path.display(),
            table.header().iter().collect::<Vec<_>>().join(", ")
        );
    };
    let mut out = Vec::new();
    let mut record = csv::StringRecord::new();
    while let Some(line) = table.next_row(&mut record)? {
        let p = table.number(line, column, &record[column])?;
        if p < 0.0 {
            bail!("{}:{line}: probability {p} is negative", path.display());
        }
        out.push(p);
    }
    if out.is_empty() {
        bail!("{}: no probability rows", path.display());
    }
    Ok(out)
}

/// Checks that the probabilities sum to 1 within [`SUM_TOLERANCE`], or rescales them when
/// `normalize` is set.
pub fn check_sum(path: &Path, probability: &mut [f64], normalize: bool) -> Result<()> {
    let sum: f64 = probability.iter().sum();
    if normalize {
        if sum <= 0.0 {
            bail!(
                "{}: probabilities sum to {sum}; cannot normalize",
                path.display()
            );
        }
        probability.iter_mut().for_each(|p| *p /= sum);
    } else if (sum - 1.0).abs() > SUM_TOLERANCE {
        bail!(
            "{}: probabilities sum to {sum}, not 1 within {SUM_TOLERANCE:e} (use --normalize to rescale them)",
            path.display()
        );
    }
    Ok(())
}

/// Reads the parameter columns `theta_1`, `theta_2`, … of `path` (as `stochrail points` writes
/// them): the dimension and the values point-major.
pub fn read_parameters_csv(path: &Path) -> Result<(usize, Vec<f64>)> {
    let mut table = CsvTable::open(path)?;
    let columns: Vec<usize> = table
        .header()
        .iter()
        .enumerate()
        .filter(|(_, h)| h.starts_with("theta_"))
        .map(|(i, _)| i)
        .collect();
    if columns.is_empty() {
        bail!(
            "{}:1: no parameter column theta_1, theta_2, … in the header (columns: {})",
            path.display(),
            table.header().iter().collect::<Vec<_>>().join(", ")
        );
    }
    let mut out = Vec::new();
    let mut record = csv::StringRecord::new();
    while let Some(line) = table.next_row(&mut record)? {
        for &c in &columns {
            out.push(table.number(line, c, &record[c])?);
        }
    }
    Ok((columns.len(), out))
}
