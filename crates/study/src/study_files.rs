//! The study's result tables: `stats_<r>.csv` of a Monte Carlo study, `spread_<r>.csv`,
//! `summary.csv`, `reliability.csv`, `transitions_vs_parameter.csv` and `samples.nc` (every
//! sample's responses at the channel pitch). Writers of the typed results, nothing computed here.

use std::fmt::Write as _;
use std::path::Path;
use stochrail_io::{Num, OptNum};

use stochrail_io::atomic::write_atomically;
use stochrail_io::netcdf::{Variable, write_netcdf};

use crate::density_results::STATS_COLUMNS;
use crate::error::StudyError;
use crate::monte_carlo_statistics::SampleStatistics;
use crate::plan::EXTRA_BASE;
use crate::reliability::Reliability;
use crate::response_summary::ResponseSummary;
use crate::responses::Response;
use crate::sample_store::Sample;
use crate::spread::ResponseSpread;
use crate::study_file::StudyFile;

/// `stats_<r>.csv` of a Monte Carlo study: the columns of the PDEM's (`density_results`), the
/// point-set moments equal to the sample's, no mass off the grid.
pub fn write_monte_carlo_stats(
    path: &Path,
    t: &[f64],
    stats: &[SampleStatistics],
) -> Result<(), StudyError> {
    let mut csv = format!("mileage_m,{STATS_COLUMNS}\n");
    for (t, s) in t.iter().zip(stats) {
        let (m, sd, q) = (s.mean, s.std, &s.quantiles);
        let (av, ap) = (OptNum(s.atom.map(|a| a.0)), OptNum(s.atom.map(|a| a.1)));
        let (t, m, sd) = (Num(*t), Num(m), Num(sd));
        let _ = writeln!(
            csv,
            "{t},{m},{sd},{},{},{},{},{},1,{av},{ap},{m},{sd},0,0,0",
            Num(q[0]),
            Num(q[1]),
            Num(q[2]),
            Num(q[3]),
            Num(q[4])
        );
    }
    Ok(write_atomically(path, csv.as_bytes())?)
}

/// `spread_<r>.csv`.
pub fn write_spread(path: &Path, s: &ResponseSpread) -> Result<(), StudyError> {
    let mut csv = String::from(
        "mileage_m,p05,p95,spread_p95_p05,point_spread_p95_p05,sample_min,sample_max,range_max_min\n",
    );
    for k in 0..s.t.len() {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{}",
            Num(s.t[k]),
            Num(s.p05[k]),
            Num(s.p95[k]),
            Num(s.spread[k]),
            Num(s.point_spread[k]),
            Num(s.sample_min[k]),
            Num(s.sample_max[k]),
            Num(s.range[k])
        );
    }
    Ok(write_atomically(path, csv.as_bytes())?)
}

/// `summary.csv`: one row per response.
pub fn write_summary(path: &Path, summaries: &[ResponseSummary]) -> Result<(), StudyError> {
    let mut csv = String::from(
        "response,unit,max_mean,max_mean_at_m,max_std,max_std_at_m,max_spread_p95_p05,max_spread_at_m,max_point_spread_p95_p05,max_point_spread_at_m,max_range,max_range_at_m,max_value,max_value_at_m,min_value,min_value_at_m,raw_max\n",
    );
    for s in summaries {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            s.name,
            s.unit,
            Num(s.max_mean.0),
            Num(s.max_mean.1),
            Num(s.max_std.0),
            Num(s.max_std.1),
            Num(s.max_spread.0),
            Num(s.max_spread.1),
            Num(s.max_point_spread.0),
            Num(s.max_point_spread.1),
            Num(s.max_range.0),
            Num(s.max_range.1),
            Num(s.max_value.0),
            Num(s.max_value.1),
            Num(s.min_value.0),
            Num(s.min_value.1),
            Num(s.raw_max)
        );
    }
    Ok(write_atomically(path, csv.as_bytes())?)
}

/// `reliability.csv`: one row per safety index.
pub fn write_reliability(path: &Path, rows: &[Reliability]) -> Result<(), StudyError> {
    let mut csv = String::from(
        "response,limit,failure_probability,point_set_probability,max_extreme,mean_extreme\n",
    );
    for r in rows {
        let _ = writeln!(
            csv,
            "{},{},{:e},{:e},{},{}",
            r.response,
            Num(r.limit),
            r.failure_probability,
            r.point_set_probability,
            Num(r.max_extreme),
            Num(r.mean_extreme)
        );
    }
    Ok(write_atomically(path, csv.as_bytes())?)
}

/// `transitions_vs_parameter.csv`: every transition of every sample and extra run with the value
/// of each random parameter (`parameters`, one column each, in the study's order), m from the toe
/// to the millimetre.
pub fn write_transitions_vs_parameter(
    path: &Path,
    parameters: &[&str],
    samples: &[Sample],
    extras: &[Sample],
) -> Result<(), StudyError> {
    let mut csv = format!(
        "sample,{},wheelset,side,from_rail,to_rail,start_m,end_m,crossover_m\n",
        parameters.join(",")
    );
    let opt = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x:.3}"));
    for s in samples.iter().chain(extras) {
        for tr in &s.record.transitions {
            let _ = write!(
                csv,
                "{}",
                if s.record.index >= EXTRA_BASE {
                    "extra".to_string()
                } else {
                    s.record.index.to_string()
                }
            );
            for i in 0..parameters.len() {
                let _ = write!(
                    csv,
                    ",{}",
                    Num(s.record.parameters.get(i).copied().unwrap_or(f64::NAN))
                );
            }
            let _ = writeln!(
                csv,
                ",{},{},{},{},{},{},{}",
                tr.wheelset,
                tr.side,
                tr.from,
                tr.to,
                opt(tr.start_m),
                opt(tr.end_m),
                opt(tr.crossover_m)
            );
        }
    }
    Ok(write_atomically(path, csv.as_bytes())?)
}

/// `samples.nc`: dimensions `sample`, `mileage`; every response per sample at the channel pitch,
/// the assigned probability and each random parameter per sample (CF-1.8).
pub fn write_samples_netcdf(
    path: &Path,
    study: &StudyFile,
    responses: &[Response],
    samples: &[Sample],
    mileage: &[f64],
    probability: &[f64],
) -> Result<(), StudyError> {
    let (n, rows) = (samples.len(), mileage.len());
    let mut vars_data: Vec<(String, Vec<f64>, String, String)> = Vec::new();
    for (r, resp) in responses.iter().enumerate() {
        let mut data = Vec::with_capacity(n * rows);
        for s in samples {
            data.extend_from_slice(s.response(r));
        }
        vars_data.push((
            resp.name.clone(),
            data,
            resp.unit.clone(),
            resp.description.clone(),
        ));
    }
    let params: Vec<Vec<f64>> = (0..study.random.len())
        .map(|d| samples.iter().map(|s| s.record.parameters[d]).collect())
        .collect();
    let pnames: Vec<String> = study
        .random
        .iter()
        .map(|p| format!("parameter_{}", p.parameter))
        .collect();
    let mut variables = vec![
        Variable {
            name: "mileage_m",
            dims: &["mileage"],
            data: mileage,
            attributes: vec![
                ("units", "m".into()),
                (
                    "long_name",
                    "distance of wheelset 1 from the switch toe".into(),
                ),
            ],
        },
        Variable {
            name: "probability",
            dims: &["sample"],
            data: probability,
            attributes: vec![
                ("units", "1".into()),
                ("long_name", "assigned probability of the sample".into()),
            ],
        },
    ];
    for (name, data) in pnames.iter().zip(&params) {
        variables.push(Variable {
            name,
            dims: &["sample"],
            data,
            attributes: vec![("long_name", name.clone())],
        });
    }
    for (name, data, unit, description) in &vars_data {
        variables.push(Variable {
            name,
            dims: &["sample", "mileage"],
            data,
            attributes: vec![("units", unit.clone()), ("long_name", description.clone())],
        });
    }
    Ok(write_netcdf(
        path,
        &[("sample", n), ("mileage", rows)],
        &variables,
        &[
            ("Conventions", "CF-1.8".into()),
            (
                "title",
                format!("stochrail study {}: per-sample responses", study.name),
            ),
        ],
    )?)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use crate::sample_store::SampleRecord;

    /// Regression (issue 18): a study with the irregularity field and the inside distance wrote
    /// its transitions against θ₁ alone, so the inside distance behind each transition was lost.
    #[test]
    fn transitions_carry_every_random_parameter() {
        let record: SampleRecord = serde_json::from_value(serde_json::json!({
            "index": 7, "parameters": [0.25, 0.75, 1.354], "probability": 0.01,
            "study_hash": "", "modal_hash": "", "completed": true, "failure": null,
            "responses": [], "rows": 0, "first_mileage_m": 0.0, "pitch_m": 0.01,
            "raw_max": [], "steps": 0, "wall_s": 0.0,
            "transitions": [{"wheelset": 1, "side": "right", "from": "curved_stock",
                "to": "straight_switch", "start_m": 5.48, "end_m": 5.97, "crossover_m": 5.74}]
        }))
        .unwrap();
        let sample = Sample {
            record,
            values: Vec::new(),
        };
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("transitions_vs_parameter.csv");
        let names = [
            "irregularity_theta_1",
            "irregularity_theta_2",
            "inside_distance_m",
        ];
        write_transitions_vs_parameter(&path, &names, &[sample], &[]).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(
            lines,
            [
                "sample,irregularity_theta_1,irregularity_theta_2,inside_distance_m,wheelset,side,from_rail,to_rail,start_m,end_m,crossover_m",
                "7,0.25,0.75,1.354,1,right,curved_stock,straight_switch,5.480,5.970,5.740",
            ]
        );
    }
}
