//! The channels of a run (`stochrail_dynamics::ChannelRecorder`) as NetCDF and CSV.
//!
//! NetCDF: one dimension `sample`, the variables `mileage_m` and `time_s`, then one variable per
//! channel under its channel name with `units` and `long_name`. CSV: `#` comment lines (the run and
//! the units of every column), then the header `mileage_m,time_s,<channels>` and one row per
//! sample; channel values in shortest round-trip exponent form (`6.01348e4`), `NaN` where a channel has no value (a
//! contact position while the wheel is in the air).

use std::fmt::Write as _;
use std::path::Path;

use stochrail_dynamics::ChannelRecorder;

use crate::atomic::write_atomically;
use crate::error::IoError;
use crate::netcdf::{Variable, write_netcdf};

/// Writes `channels.nc`.
pub fn write_channels_netcdf(
    path: &Path,
    recorder: &ChannelRecorder,
    title: &str,
) -> Result<(), IoError> {
    let n = recorder.samples();
    let columns: Vec<Vec<f64>> = (0..recorder.channels.len())
        .map(|c| column(recorder, c))
        .collect();
    let dims = ["sample"];
    let mut variables = vec![
        Variable {
            name: "mileage_m",
            dims: &dims,
            data: &recorder.mileage,
            attributes: vec![
                ("units", "m".to_string()),
                ("long_name", "mileage of wheelset 1's axle".to_string()),
            ],
        },
        Variable {
            name: "time_s",
            dims: &dims,
            data: &recorder.time,
            attributes: vec![
                ("units", "s".to_string()),
                ("long_name", "simulated time".to_string()),
            ],
        },
    ];
    for (channel, data) in recorder.channels.iter().zip(&columns) {
        variables.push(Variable {
            name: &channel.name,
            dims: &dims,
            data,
            attributes: vec![
                ("units", channel.unit.to_string()),
                ("long_name", channel.description.clone()),
            ],
        });
    }
    write_netcdf(
        path,
        &[("sample", n)],
        &variables,
        &[
            ("title", title.to_string()),
            ("Conventions", "CF-1.8".to_string()),
            ("source", format!("stochrail {}", env!("CARGO_PKG_VERSION"))),
        ],
    )
}

/// Writes `channels.csv`.
pub fn write_channels_csv(
    path: &Path,
    recorder: &ChannelRecorder,
    title: &str,
) -> Result<(), IoError> {
    let width = recorder.channels.len();
    let mut out = String::with_capacity((recorder.samples() + 4) * (width + 2) * 14);
    let _ = writeln!(out, "# {title}");
    out.push_str("# units: mileage_m m, time_s s");
    for c in &recorder.channels {
        let _ = write!(out, ", {} {}", c.name, c.unit);
    }
    out.push('\n');
    out.push_str("mileage_m,time_s");
    for c in &recorder.channels {
        out.push(',');
        out.push_str(&c.name);
    }
    out.push('\n');
    for k in 0..recorder.samples() {
        let _ = write!(out, "{},{}", recorder.mileage[k], recorder.time[k]);
        for v in &recorder.values[k * width..(k + 1) * width] {
            let _ = write!(out, ",{v:e}");
        }
        out.push('\n');
    }
    write_atomically(path, out.as_bytes())
}

fn column(recorder: &ChannelRecorder, c: usize) -> Vec<f64> {
    let width = recorder.channels.len();
    (0..recorder.samples())
        .map(|k| recorder.values[k * width + c])
        .collect()
}
