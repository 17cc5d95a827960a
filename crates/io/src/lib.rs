//! # stochrail-io — reading inputs and writing results
//!
//! The file formats of stochrail (see `ARCHITECTURE.md`, "File formats"): CSV inputs with the
//! project's conventions ([`csv_table`] and the tables on top of it: [`histories_csv`],
//! [`probabilities`], [`irregularities_csv`]), NetCDF-3 files ([`netcdf`]), a run's channels as
//! NetCDF and CSV ([`run_channels`]), and atomic writes of every result file ([`atomic`]).
//!
//! Every failure is an [`IoError`] whose message starts with the file and, where there is one, the
//! line (`FILE:LINE: problem`).

pub mod atomic;
pub mod csv_number;
pub mod csv_table;
pub mod error;
pub mod histories_csv;
pub mod irregularities_csv;
pub mod netcdf;
mod netcdf_header_check;
pub mod probabilities;
pub mod run_channels;

pub use csv_number::{Num, OptNum, grid_point};
pub use error::IoError;
