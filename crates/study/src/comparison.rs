//! The verification of a PDEM study against a Monte Carlo one of the same question: the PDEM
//! samples read back, their density evolved by every method, compared station by station with
//! the Monte Carlo samples (mean, std, Kolmogorov–Smirnov distance); the worst station per
//! response and method. [`compare_response`] computes, the `write_*` functions write
//! `comparison_<r>.csv`, its figures and `verification.csv`.

use std::fmt::Write as _;
use std::path::Path;
use stochrail_io::{Num, grid_point};

use serde::Serialize;
use stochrail_io::atomic::write_atomically;
use stochrail_plot::{LinePlot, Series, SeriesStyle, write_line_plot};

use crate::density_method::{ALL_METHODS, evolve, method_name, response_histories};
use crate::error::{Context, StudyError, file_error};
use crate::plan::EXTRA_BASE;
use crate::responses::Response;
use crate::sample_store::{Sample, finished, read_sample, samples_dir};
use crate::study_file::{GdeeMethod, StudyFile};

/// One row of the verification table: how a PDEM method agrees with Monte Carlo on a response.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Verification {
    /// Response.
    pub response: String,
    /// Method (as the study file spells it).
    pub method: String,
    /// Stations where the Monte Carlo std is above its noise (and so checked).
    pub stations_checked: usize,
    /// Worst |std_PDEM / std_MC − 1| and where (m).
    pub worst_std_error: (f64, f64),
    /// Worst Kolmogorov–Smirnov distance between the PDEM CDF and the MC empirical CDF, and where.
    pub worst_ks: (f64, f64),
    /// Worst |mean_PDEM − mean_MC| / std_MC and where.
    pub worst_mean_error: (f64, f64),
}

/// A Monte Carlo std counts as above its noise where it exceeds this fraction of the largest
/// |mean| of the response along the run: 6 N of a 60 kN wheel load, 0.2 µm of a 2 mm lateral
/// displacement. Below it the spread is far under what the model resolves (on plain track before
/// the turnout the samples differ by round-off and by 1e-4 of the load at most), and a relative
/// std error means nothing.
pub const MC_STD_NOISE: f64 = 1e-4;

/// One method's curves at the stations.
#[derive(Debug, Clone, PartialEq)]
pub struct MethodCurves {
    /// The method.
    pub method: GdeeMethod,
    /// PDEM mean.
    pub mean: Vec<f64>,
    /// PDEM std.
    pub std: Vec<f64>,
    /// KS distance to the Monte Carlo samples.
    pub ks: Vec<f64>,
}

/// The comparison of one response at the stations.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseComparison {
    /// Mileage of the stations (m).
    pub t: Vec<f64>,
    /// Monte Carlo mean and std per station.
    pub mc_moments: Vec<(f64, f64)>,
    /// Every method's curves, in the order of [`ALL_METHODS`].
    pub methods: Vec<MethodCurves>,
    /// The worst station per method.
    pub verification: Vec<Verification>,
}

/// The samples of the PDEM study in `pdem_dir` (the extra runs left out), after checking that it
/// asks the same question as `study`: the same `[run]`, `[[random]]` and `[responses]`.
pub fn read_pdem_samples(pdem_dir: &Path, study: &StudyFile) -> Result<Vec<Sample>, StudyError> {
    let plan_file = pdem_dir.join("study.json");
    let text = std::fs::read_to_string(&plan_file)
        .map_err(file_error(&plan_file, "cannot read the PDEM study's plan"))?;
    let plan: serde_json::Value =
        serde_json::from_str(&text).map_err(|source| StudyError::Json {
            path: plan_file.clone(),
            what: "not a study plan",
            source,
        })?;
    let ours = serde_json::to_value(study).map_err(|source| StudyError::Serialise {
        what: "the study",
        source,
    })?;
    for part in ["run", "random", "responses"] {
        if plan["study"][part] != ours[part] {
            return Err(StudyError::PlanDiffers {
                plan: plan_file,
                part,
            });
        }
    }
    let dir = samples_dir(pdem_dir);
    let mut pdem: Vec<Sample> = Vec::new();
    for i in finished(&dir) {
        if i < EXTRA_BASE {
            pdem.push(read_sample(&dir, i)?);
        }
    }
    pdem.sort_by_key(|s| s.record.index);
    Ok(pdem)
}

/// Compares response `r` of the PDEM samples `pdem` (densities by every method) with the Monte
/// Carlo samples `mc` at the history rows `stations` of `mileage`.
pub fn compare_response(
    study: &StudyFile,
    resp: &Response,
    r: usize,
    pdem: &[Sample],
    mc: &[Sample],
    mileage: &[f64],
    stations: &[usize],
) -> Result<ResponseComparison, StudyError> {
    let total: f64 = pdem.iter().map(|s| s.record.probability).sum();
    let probability: Vec<f64> = pdem.iter().map(|s| s.record.probability / total).collect();
    let parameters: Vec<f64> = pdem
        .iter()
        .flat_map(|s| s.record.parameters.iter().copied())
        .collect();
    let histories = response_histories(pdem, r, mileage)?;
    // Monte Carlo per station: sorted values, mean and std.
    let mc_rows: Vec<Vec<f64>> = stations
        .iter()
        .map(|&k| {
            let mut v: Vec<f64> = mc.iter().map(|s| s.response(r)[k]).collect();
            v.sort_by(f64::total_cmp);
            v
        })
        .collect();
    let mc_moments: Vec<(f64, f64)> = mc_rows
        .iter()
        .map(|v| stochrail_pdem::monte_carlo::sample_moments(v))
        .collect();
    let scale = mc_moments.iter().map(|m| m.0.abs()).fold(0.0, f64::max);
    let checked = |s: usize| mc_moments[s].1 > MC_STD_NOISE * scale.max(f64::MIN_POSITIVE);
    let mut methods = Vec::new();
    let mut verification = Vec::new();
    for method in ALL_METHODS {
        let field = evolve(
            method,
            &study.gdee,
            &histories,
            &probability,
            &parameters,
            study.random.len(),
            stations,
        )
        .with_context(|| format!("response {}", resp.name))?;
        let (mut mean, mut std, mut ks) = (Vec::new(), Vec::new(), Vec::new());
        let mut v = Verification {
            response: resp.name.clone(),
            method: method_name(method).to_string(),
            stations_checked: 0,
            worst_std_error: (0.0, f64::NAN),
            worst_ks: (0.0, f64::NAN),
            worst_mean_error: (0.0, f64::NAN),
        };
        for (s, d) in field.densities.iter().enumerate() {
            let st = d.statistics(&[]);
            let distance = d.cdf().ks_distance(&mc_rows[s]);
            mean.push(st.mean);
            std.push(st.std);
            ks.push(distance);
            if checked(s) {
                let (mm, ms) = mc_moments[s];
                let at = mileage[stations[s]];
                v.stations_checked += 1;
                let e = (st.std / ms - 1.0).abs();
                if e.is_nan() || e > v.worst_std_error.0 {
                    v.worst_std_error = (e, at);
                }
                if distance.is_nan() || distance > v.worst_ks.0 {
                    v.worst_ks = (distance, at);
                }
                let e = (st.mean - mm).abs() / ms;
                if e.is_nan() || e > v.worst_mean_error.0 {
                    v.worst_mean_error = (e, at);
                }
            }
        }
        methods.push(MethodCurves {
            method,
            mean,
            std,
            ks,
        });
        verification.push(v);
    }
    Ok(ResponseComparison {
        t: stations.iter().map(|&k| mileage[k]).collect(),
        mc_moments,
        methods,
        verification,
    })
}

/// Compares this (Monte Carlo) study with the PDEM study in `pdem_dir`, station by station: the
/// PDEM samples are read back and their density evolved by every method; `comparison_<r>.csv`
/// holds the mean, std and KS distance of each method beside the Monte Carlo ones, and
/// `verification.csv` the worst station per response and method. Returns the table.
pub fn compare_with_pdem(
    out: &Path,
    pdem_dir: &Path,
    study: &StudyFile,
    responses: &[Response],
    mc: &[Sample],
) -> Result<Vec<Verification>, StudyError> {
    let pdem = read_pdem_samples(pdem_dir, study)?;
    let (Some(first), Some(mc_first)) = (pdem.first(), mc.first()) else {
        return Err(StudyError::NoPdemSamples {
            dir: pdem_dir.to_path_buf(),
        });
    };
    let rows = first.record.rows;
    if mc_first.record.rows != rows
        || mc_first.record.first_mileage_m != first.record.first_mileage_m
    {
        return Err(StudyError::RunsDiffer {
            dir: pdem_dir.to_path_buf(),
            rows,
            start: first.record.first_mileage_m,
            our_rows: mc_first.record.rows,
            our_start: mc_first.record.first_mileage_m,
        });
    }
    let pitch = first.record.pitch_m;
    let mileage: Vec<f64> = (0..rows)
        .map(|k| grid_point(first.record.first_mileage_m, pitch, k))
        .collect();
    let every = ((study.gdee.station_pitch_m / pitch).round() as usize).max(1);
    let stations: Vec<usize> = (0..rows).step_by(every).collect();
    let mut table = Vec::new();
    for (r, resp) in responses.iter().enumerate() {
        let c = compare_response(study, resp, r, &pdem, mc, &mileage, &stations)?;
        write_comparison_csv(&out.join(format!("comparison_{}.csv", resp.name)), &c)?;
        write_comparison_figures(out, study, resp, &c, pdem.len(), mc.len())?;
        table.extend(c.verification);
    }
    write_verification_csv(&out.join("verification.csv"), &table)?;
    Ok(table)
}

/// `comparison_<r>.csv`: per station the Monte Carlo mean and std, then each method's mean, std
/// and KS distance.
pub fn write_comparison_csv(path: &Path, c: &ResponseComparison) -> Result<(), StudyError> {
    let mut header = String::from("mileage_m,mean_mc,std_mc");
    for m in &c.methods {
        let name = method_name(m.method);
        let _ = write!(header, ",mean_{name},std_{name},ks_{name}");
    }
    let mut csv = header + "\n";
    for s in 0..c.t.len() {
        let _ = write!(
            csv,
            "{},{},{}",
            Num(c.t[s]),
            Num(c.mc_moments[s].0),
            Num(c.mc_moments[s].1)
        );
        for m in &c.methods {
            let _ = write!(
                csv,
                ",{},{},{}",
                Num(m.mean[s]),
                Num(m.std[s]),
                Num(m.ks[s])
            );
        }
        csv.push('\n');
    }
    Ok(write_atomically(path, csv.as_bytes())?)
}

/// `comparison_{mean,std}_<r>.png/svg`: the study's method against Monte Carlo along the run.
pub fn write_comparison_figures(
    out: &Path,
    study: &StudyFile,
    resp: &Response,
    c: &ResponseComparison,
    points: usize,
    samples: usize,
) -> Result<(), StudyError> {
    let mc_mean: Vec<f64> = c.mc_moments.iter().map(|m| m.0).collect();
    let mc_std: Vec<f64> = c.mc_moments.iter().map(|m| m.1).collect();
    let ours = c
        .methods
        .iter()
        .find(|m| m.method == study.gdee.method)
        .or(c.methods.first());
    let Some(ours) = ours else {
        return Ok(());
    };
    for (label, pdem_curve, mc_curve) in
        [("mean", &ours.mean, &mc_mean), ("std", &ours.std, &mc_std)]
    {
        let mut plot = LinePlot::new(
            &format!("{}: {label}, PDEM vs Monte Carlo", resp.name),
            crate::run_figures::mileage_label(study),
            &format!("{label} of {} ({})", resp.name, resp.unit),
        );
        plot.series.push(Series {
            label: format!("PDEM ({}, {points} points)", method_name(study.gdee.method)),
            x: &c.t,
            y: pdem_curve,
            style: SeriesStyle::Line,
        });
        plot.series.push(Series {
            label: format!("Monte Carlo ({samples} samples)"),
            x: &c.t,
            y: mc_curve,
            style: SeriesStyle::Dashed,
        });
        write_line_plot(
            &plot,
            Some(&out.join(format!("comparison_{label}_{}.png", resp.name))),
            Some(&out.join(format!("comparison_{label}_{}.svg", resp.name))),
        )?;
    }
    Ok(())
}

/// `verification.csv`: the worst station per response and method.
pub fn write_verification_csv(path: &Path, table: &[Verification]) -> Result<(), StudyError> {
    let mut csv = String::from(
        "response,method,stations_checked,worst_std_error,worst_std_error_at_m,worst_ks,worst_ks_at_m,worst_mean_error_in_std,worst_mean_error_at_m\n",
    );
    for v in table {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{}",
            v.response,
            v.method,
            v.stations_checked,
            v.worst_std_error.0,
            v.worst_std_error.1,
            v.worst_ks.0,
            v.worst_ks.1,
            v.worst_mean_error.0,
            v.worst_mean_error.1
        );
    }
    Ok(write_atomically(path, csv.as_bytes())?)
}
