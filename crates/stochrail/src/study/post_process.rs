//! The post-processing of a finished study: per response the PDF surface over mileage (GDEE, TVD)
//! with its statistics, the spread p95 − p05 and the full range over the samples, the curves of the
//! extra deterministic runs; the wheel-load transitions against the parameter; the extreme-value
//! distributions and failure probabilities of the safety indices; Monte Carlo statistics and the
//! PDEM–MC comparison; the per-sample responses as NetCDF; `summary.csv`.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, Result, bail};
use stochrail_pdem::extreme_value::{ExtremeValueSettings, equivalent_extreme_value_distribution};
use stochrail_pdem::{
    Bandwidth, GdeeSettings, Grid, Histories, Limiter, default_grid, default_range, kernel_density,
    solve_gdee,
};

use super::responses::Response;
use super::sample_store::Sample;
use super::study_file::StudyFile;
use crate::density_results::{Axes, DensityResults};
use crate::io::atomic::write_atomically;
use crate::io::netcdf::{Variable, write_netcdf};
use crate::plot::{Colormap, Curve, CurveStyle, LinePlot, Series, SeriesStyle, write_line_plot};

/// What the post-processing found, per response.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ResponseSummary {
    /// Response.
    pub name: String,
    /// Unit.
    pub unit: String,
    /// Description.
    pub description: String,
    /// Largest mean and where (m).
    pub max_mean: (f64, f64),
    /// Smallest mean and where.
    pub min_mean: (f64, f64),
    /// Largest std and where.
    pub max_std: (f64, f64),
    /// Largest p95 − p05 and where.
    pub max_spread: (f64, f64),
    /// Largest p95 − p05 of the weighted point set and where.
    pub max_point_spread: (f64, f64),
    /// Largest max − min over the samples and where.
    pub max_range: (f64, f64),
    /// Largest value of any sample and where.
    pub max_value: (f64, f64),
    /// Smallest value of any sample and where.
    pub min_value: (f64, f64),
    /// Largest raw (unfiltered) value of the channels behind it.
    pub raw_max: f64,
    /// Grid cells and Δx of the PDF (PDEM).
    pub grid: Option<(usize, f64, f64, f64)>,
    /// Worst mass-balance error of the PDF over the stations.
    pub worst_mass_error: Option<f64>,
}

/// A failure probability.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Reliability {
    /// The index.
    pub response: String,
    /// Its limit.
    pub limit: f64,
    /// P(W > limit) from the equivalent extreme-value density (PDEM) or the sample fraction (MC).
    pub failure_probability: f64,
    /// Σ P_q [W_q > limit] over the points.
    pub point_set_probability: f64,
    /// Largest extreme over the samples.
    pub max_extreme: f64,
    /// Mean extreme.
    pub mean_extreme: f64,
}

/// A transition against the parameter.
#[derive(Debug, Clone, serde::Serialize)]
pub struct TransitionTrend {
    /// `from → to` (wheelset, side).
    pub label: String,
    /// Slope of the crossover against the first random parameter (m per unit), least squares.
    pub crossover_slope: Option<f64>,
    /// Slope of the start (taking rail starts carrying load).
    pub start_slope: Option<f64>,
    /// Crossover range over the samples (m).
    pub crossover_range: Option<(f64, f64)>,
}

/// Everything the report needs.
#[derive(Debug, Clone, serde::Serialize)]
pub struct PostResults {
    /// Per response.
    pub responses: Vec<ResponseSummary>,
    /// Safety indices.
    pub reliability: Vec<Reliability>,
    /// Transitions.
    pub transitions: Vec<TransitionTrend>,
    /// Whether this is Monte Carlo.
    pub monte_carlo: bool,
    /// Seconds spent in the GDEE.
    pub gdee_s: f64,
    /// Seconds spent on figures.
    pub figures_s: f64,
}

fn argmax(t: &[f64], v: &[f64]) -> (f64, f64) {
    v.iter().zip(t).filter(|(x, _)| x.is_finite()).fold(
        (f64::NEG_INFINITY, f64::NAN),
        |a, (x, m)| {
            if *x > a.0 { (*x, *m) } else { a }
        },
    )
}

fn argmin(t: &[f64], v: &[f64]) -> (f64, f64) {
    let (x, m) = argmax(t, &v.iter().map(|x| -x).collect::<Vec<_>>());
    (-x, m)
}

/// Weighted quantile of values with probabilities.
fn weighted_quantile(pairs: &mut [(f64, f64)], q: f64) -> f64 {
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let total: f64 = pairs.iter().map(|p| p.1).sum();
    let mut acc = 0.0;
    for (v, p) in pairs.iter() {
        acc += p / total;
        if acc >= q {
            return *v;
        }
    }
    pairs.last().map_or(f64::NAN, |p| p.0)
}

fn slope(x: &[f64], y: &[f64]) -> Option<f64> {
    let pts: Vec<(f64, f64)> = x
        .iter()
        .zip(y)
        .filter(|(a, b)| a.is_finite() && b.is_finite())
        .map(|(a, b)| (*a, *b))
        .collect();
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

/// Post-processes `samples` (all complete, in plan order) and `extras` into `out`.
#[allow(clippy::too_many_arguments)]
pub fn post_process(
    study: &StudyFile,
    responses: &[Response],
    samples: &[Sample],
    extras: &[Sample],
    out: &Path,
    monte_carlo: bool,
    static_wheel_load: f64,
    panels: Option<(f64, f64)>,
) -> Result<PostResults> {
    let failed: Vec<String> = samples
        .iter()
        .filter(|s| !s.record.completed)
        .map(|s| {
            format!(
                "{} ({:?}: {})",
                s.record.index,
                s.record.parameters,
                s.record.failure.clone().unwrap_or_default()
            )
        })
        .collect();
    if !failed.is_empty() {
        bail!(
            "{} sample(s) did not finish their run, so the density cannot be evolved: {}; their channels are in {}",
            failed.len(),
            failed.join("; "),
            out.join("samples").display()
        );
    }
    let Some(first) = samples.first() else {
        bail!("no sample to post-process");
    };
    let rows = first.record.rows;
    if let Some(bad) = samples.iter().find(|s| s.record.rows != rows) {
        bail!(
            "sample {} has {} rows, sample {} has {rows}: not the same run",
            bad.record.index,
            bad.record.rows,
            first.record.index
        );
    }
    let pitch = first.record.pitch_m;
    let mileage: Vec<f64> = (0..rows)
        .map(|k| first.record.first_mileage_m + k as f64 * pitch)
        .collect();
    let every = ((study.gdee.station_pitch_m / pitch).round() as usize).max(1);
    let station_rows: Vec<usize> = (0..rows).step_by(every).collect();
    let t: Vec<f64> = station_rows.iter().map(|&k| mileage[k]).collect();
    let n = samples.len();
    let probability: Vec<f64> = {
        let total: f64 = samples.iter().map(|s| s.record.probability).sum();
        samples
            .iter()
            .map(|s| s.record.probability / total)
            .collect()
    };
    let limiter: Limiter = study.gdee.limiter.parse()?;
    let parameter = &study.random[0].parameter;
    let mut summaries = Vec::new();
    let (mut gdee_s, mut figures_s) = (0.0, 0.0);
    let mut summary_csv = String::from(
        "response,unit,max_mean,max_mean_at_m,max_std,max_std_at_m,max_spread_p95_p05,max_spread_at_m,max_point_spread_p95_p05,max_point_spread_at_m,max_range,max_range_at_m,max_value,max_value_at_m,min_value,min_value_at_m,raw_max\n",
    );
    for (r, resp) in responses.iter().enumerate() {
        // Row-major values at the stations: values[k * n + q].
        let mut values = Vec::with_capacity(t.len() * n);
        for &k in &station_rows {
            for s in samples {
                values.push(s.response(r)[k]);
            }
        }
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            bail!(
                "response {}: sample {} has a non-finite value at {:.2} m",
                resp.name,
                samples[i % n].record.index,
                t[i / n]
            );
        }
        let row = |k: usize| &values[k * n..(k + 1) * n];
        let sample_min: Vec<f64> = (0..t.len())
            .map(|k| row(k).iter().copied().fold(f64::INFINITY, f64::min))
            .collect();
        let sample_max: Vec<f64> = (0..t.len())
            .map(|k| row(k).iter().copied().fold(f64::NEG_INFINITY, f64::max))
            .collect();
        let (mut mean, mut std, mut p05, mut p95) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let mut grid_info = None;
        let mut worst_mass = None;
        let axes = Axes {
            t_name: "mileage_m".into(),
            t_units: Some("m".into()),
            x_name: resp.name.clone(),
            x_units: Some(resp.unit.clone()),
        };
        let extra_curves: Vec<(String, Vec<f64>)> = extras
            .iter()
            .filter(|e| e.record.rows == rows)
            .map(|e| {
                (
                    format!(
                        "{parameter} = {}",
                        e.record.parameters.first().copied().unwrap_or(f64::NAN)
                    ),
                    station_rows.iter().map(|&k| e.response(r)[k]).collect(),
                )
            })
            .collect();
        if monte_carlo {
            let mut csv = String::from(
                "mileage_m,mean,std,p01,p05,p50,p95,p99,mass,point_mean,point_std,mass_through_edges,mass_absorbed,mass_trimmed\n",
            );
            for k in 0..t.len() {
                let v = row(k);
                let m = v.iter().sum::<f64>() / n as f64;
                let sd =
                    (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n.max(2) - 1) as f64).sqrt();
                let mut pairs: Vec<(f64, f64)> = v.iter().map(|x| (*x, 1.0)).collect();
                let qs: Vec<f64> = [0.01, 0.05, 0.5, 0.95, 0.99]
                    .iter()
                    .map(|q| weighted_quantile(&mut pairs, *q))
                    .collect();
                let _ = writeln!(
                    csv,
                    "{},{m},{sd},{},{},{},{},{},1,{m},{sd},0,0,0",
                    t[k], qs[0], qs[1], qs[2], qs[3], qs[4]
                );
                mean.push(m);
                std.push(sd);
                p05.push(qs[1]);
                p95.push(qs[3]);
            }
            write_atomically(
                &out.join(format!("stats_{}.csv", resp.name)),
                csv.as_bytes(),
            )?;
        } else {
            let started = std::time::Instant::now();
            // The density evolves through every row at the channel pitch (the velocities of the
            // GDEE are differences of the stored histories, so a coarser sampling would steepen
            // the jumps of a rail taking the load) and is kept at the stations.
            let mut all = Vec::with_capacity(rows * n);
            for k in 0..rows {
                for s in samples {
                    all.push(s.response(r)[k]);
                }
            }
            let histories = Histories::from_row_major(mileage.clone(), &all, n)?;
            let stations = station_rows.clone();
            let cfl = GdeeSettings::default().cfl;
            let grid = match study.gdee.cells {
                None => default_grid(&histories, &stations, cfl)?.0,
                Some(c) => {
                    let (lo, hi) = default_range(&histories);
                    Grid::new(lo, hi, c)?
                }
            };
            let settings = GdeeSettings {
                limiter,
                ..GdeeSettings::default()
            };
            let evolution = if study.gdee.method == "kernel" {
                kernel_density(
                    &histories,
                    &probability,
                    &grid,
                    &stations,
                    Bandwidth::Silverman,
                )
            } else {
                solve_gdee(&histories, &probability, &grid, &stations, &settings)
            }
            .with_context(|| format!("response {}", resp.name))?;
            let results = DensityResults::new(evolution, &histories, &probability);
            gdee_s += started.elapsed().as_secs_f64();
            let e = &results.evolution;
            worst_mass = Some(
                e.mass
                    .iter()
                    .map(|m| (m.total() - 1.0).abs())
                    .fold(0.0, f64::max),
            );
            grid_info = Some((grid.cells(), grid.dx(), grid.lo(), grid.hi()));
            results.write_netcdf(
                &out.join(format!("pdf_{}.nc", resp.name)),
                &axes,
                &[
                    (
                        "title",
                        format!("PDEM density of {} along the mileage", resp.name),
                    ),
                    ("study", study.name.clone()),
                    ("description", resp.description.clone()),
                ],
            )?;
            results.write_stats_csv(&out.join(format!("stats_{}.csv", resp.name)), "mileage_m")?;
            let fig = std::time::Instant::now();
            let curves: Vec<Curve> = extra_curves
                .iter()
                .map(|(label, y)| Curve {
                    label: label.clone(),
                    t: &t,
                    y,
                    style: CurveStyle::Dashed,
                })
                .collect();
            results.write_figure(
                &out.join(format!("pdf_{}.png", resp.name)),
                &out.join(format!("pdf_{}.svg", resp.name)),
                &axes,
                &format!("PDF of {} ({} points)", resp.name, n),
                Colormap::default(),
                curves,
            )?;
            figures_s += fig.elapsed().as_secs_f64();
            for s in &results.stats {
                mean.push(s.mean);
                std.push(s.std);
                p05.push(s.quantiles[1]);
                p95.push(s.quantiles[3]);
            }
        }
        // Spread and range along the mileage.
        let spread: Vec<f64> = p95.iter().zip(&p05).map(|(a, b)| a - b).collect();
        let range: Vec<f64> = sample_max
            .iter()
            .zip(&sample_min)
            .map(|(a, b)| a - b)
            .collect();
        // The same quantiles of the weighted point set, beside the density's: where a response
        // jumps (a rail taking the load) the evolved density is smeared over the jump.
        let point_spread: Vec<f64> = (0..t.len())
            .map(|k| {
                let mut pairs: Vec<(f64, f64)> = row(k)
                    .iter()
                    .copied()
                    .zip(probability.iter().copied())
                    .collect();
                weighted_quantile(&mut pairs, 0.95) - weighted_quantile(&mut pairs, 0.05)
            })
            .collect();
        let mut csv = String::from(
            "mileage_m,p05,p95,spread_p95_p05,point_spread_p95_p05,sample_min,sample_max,range_max_min\n",
        );
        for k in 0..t.len() {
            let _ = writeln!(
                csv,
                "{},{},{},{},{},{},{},{}",
                t[k],
                p05[k],
                p95[k],
                spread[k],
                point_spread[k],
                sample_min[k],
                sample_max[k],
                range[k]
            );
        }
        write_atomically(
            &out.join(format!("spread_{}.csv", resp.name)),
            csv.as_bytes(),
        )?;
        let fig = std::time::Instant::now();
        let mut plot = LinePlot::new(
            &format!("{}: spread over the samples", resp.name),
            "mileage from the switch toe (m)",
            &format!("{} ({})", resp.name, resp.unit),
        );
        plot.series.push(Series {
            label: "p95 − p05 of the evolved density".into(),
            x: &t,
            y: &spread,
            style: SeriesStyle::Line,
        });
        plot.series.push(Series {
            label: "p95 − p05 of the weighted points".into(),
            x: &t,
            y: &point_spread,
            style: SeriesStyle::Line,
        });
        plot.series.push(Series {
            label: "max − min over the samples".into(),
            x: &t,
            y: &range,
            style: SeriesStyle::Dashed,
        });
        write_line_plot(
            &plot,
            Some(&out.join(format!("spread_{}.png", resp.name))),
            Some(&out.join(format!("spread_{}.svg", resp.name))),
        )?;
        figures_s += fig.elapsed().as_secs_f64();
        let raw_max = samples
            .iter()
            .map(|s| s.record.raw_max.get(r).copied().unwrap_or(f64::NAN))
            .fold(f64::NEG_INFINITY, f64::max);
        // The summary looks at the turnout's panels (the whole run on plain track).
        let (pa, pb) = panels.unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
        let inside = |v: &[f64]| -> Vec<f64> {
            v.iter()
                .zip(&t)
                .map(|(x, m)| if *m >= pa && *m <= pb { *x } else { f64::NAN })
                .collect()
        };
        let (mean, std, spread, point_spread, range, sample_max, sample_min) = (
            inside(&mean),
            inside(&std),
            inside(&spread),
            inside(&point_spread),
            inside(&range),
            inside(&sample_max),
            inside(&sample_min),
        );
        let summary = ResponseSummary {
            name: resp.name.clone(),
            unit: resp.unit.clone(),
            description: resp.description.clone(),
            max_mean: argmax(&t, &mean),
            min_mean: argmin(&t, &mean),
            max_std: argmax(&t, &std),
            max_spread: argmax(&t, &spread),
            max_point_spread: argmax(&t, &point_spread),
            max_range: argmax(&t, &range),
            max_value: argmax(&t, &sample_max),
            min_value: argmin(&t, &sample_min),
            raw_max,
            grid: grid_info,
            worst_mass_error: worst_mass,
        };
        let _ = writeln!(
            summary_csv,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            summary.name,
            summary.unit,
            summary.max_mean.0,
            summary.max_mean.1,
            summary.max_std.0,
            summary.max_std.1,
            summary.max_spread.0,
            summary.max_spread.1,
            summary.max_point_spread.0,
            summary.max_point_spread.1,
            summary.max_range.0,
            summary.max_range.1,
            summary.max_value.0,
            summary.max_value.1,
            summary.min_value.0,
            summary.min_value.1,
            summary.raw_max
        );
        summaries.push(summary);
    }
    write_atomically(&out.join("summary.csv"), summary_csv.as_bytes())?;

    // Per-sample responses at the full pitch.
    {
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
                data: &mileage,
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
                data: &probability,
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
        write_netcdf(
            &out.join("samples.nc"),
            &[("sample", n), ("mileage", rows)],
            &variables,
            &[
                ("Conventions", "CF-1.8".into()),
                (
                    "title",
                    format!("stochrail study {}: per-sample responses", study.name),
                ),
            ],
        )?;
    }

    // Wheel-load transitions against the first parameter.
    let mut transitions = Vec::new();
    let mut tcsv =
        format!("sample,{parameter},wheelset,side,from_rail,to_rail,start_m,end_m,crossover_m\n");
    let opt = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x:.3}"));
    let mut keys: Vec<(usize, String, String, String)> = Vec::new();
    for s in samples.iter().chain(extras) {
        for tr in &s.record.transitions {
            let _ = writeln!(
                tcsv,
                "{},{},{},{},{},{},{},{},{}",
                if s.record.index >= super::run_study::EXTRA_BASE {
                    "extra".to_string()
                } else {
                    s.record.index.to_string()
                },
                s.record.parameters.first().copied().unwrap_or(f64::NAN),
                tr.wheelset,
                tr.side,
                tr.from,
                tr.to,
                opt(tr.start_m),
                opt(tr.end_m),
                opt(tr.crossover_m)
            );
            let key = (tr.wheelset, tr.side.clone(), tr.from.clone(), tr.to.clone());
            if !keys.contains(&key) {
                keys.push(key);
            }
        }
    }
    if !keys.is_empty() {
        write_atomically(&out.join("transitions_vs_parameter.csv"), tcsv.as_bytes())?;
    }
    for (ws, side, from, to) in &keys {
        let mut x = Vec::new();
        let (mut cross, mut start) = (Vec::new(), Vec::new());
        for s in samples {
            if let Some(tr) =
                s.record.transitions.iter().find(|t| {
                    t.wheelset == *ws && t.side == *side && t.from == *from && t.to == *to
                })
            {
                x.push(s.record.parameters[0]);
                cross.push(tr.crossover_m.unwrap_or(f64::NAN));
                start.push(tr.start_m.unwrap_or(f64::NAN));
            }
        }
        let finite: Vec<f64> = cross.iter().copied().filter(|v| v.is_finite()).collect();
        transitions.push(TransitionTrend {
            label: format!("ws{ws} {side}: {from} → {to}"),
            crossover_slope: slope(&x, &cross),
            start_slope: slope(&x, &start),
            crossover_range: (!finite.is_empty()).then(|| {
                (
                    finite.iter().copied().fold(f64::INFINITY, f64::min),
                    finite.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                )
            }),
        });
    }

    // Safety indices: the extreme over the turnout (or the whole run) of each filtered index.
    let axle_limit = study
        .safety
        .axle_lateral_force_n
        .unwrap_or(10e3 + 2.0 * static_wheel_load / 3.0);
    let mut reliability = Vec::new();
    let mut rcsv = String::from(
        "response,limit,failure_probability,point_set_probability,max_extreme,mean_extreme\n",
    );
    let (a, b) = panels.unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
    let rows_in: Vec<usize> = (0..rows)
        .filter(|&k| mileage[k] >= a && mileage[k] <= b)
        .collect();
    for (r, resp) in responses.iter().enumerate() {
        let limit = if resp.name.ends_with("_yq") {
            study.safety.derailment_quotient
        } else if resp.name.ends_with("_unloading") {
            study.safety.unloading_ratio
        } else if resp.name.ends_with("_axle_lateral_force") {
            axle_limit
        } else {
            continue;
        };
        let abs = resp.name.ends_with("_axle_lateral_force");
        let extremes: Vec<f64> = samples
            .iter()
            .map(|s| {
                rows_in
                    .iter()
                    .map(|&k| {
                        if abs {
                            s.response(r)[k].abs()
                        } else {
                            s.response(r)[k]
                        }
                    })
                    .fold(f64::NEG_INFINITY, f64::max)
            })
            .collect();
        let point_set: f64 = extremes
            .iter()
            .zip(&probability)
            .filter(|(w, _)| **w > limit)
            .map(|(_, p)| p)
            .sum::<f64>()
            + 0.0; // an empty sum is −0.0
        let failure = if monte_carlo {
            point_set
        } else {
            equivalent_extreme_value_distribution(
                &extremes,
                &probability,
                &ExtremeValueSettings::default(),
            )
            .map(|d| d.exceedance_probability(limit))
            .unwrap_or(point_set)
        };
        let rel = Reliability {
            response: resp.name.clone(),
            limit,
            failure_probability: failure,
            point_set_probability: point_set,
            max_extreme: extremes.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            mean_extreme: extremes.iter().zip(&probability).map(|(w, p)| w * p).sum(),
        };
        let _ = writeln!(
            rcsv,
            "{},{},{:e},{:e},{},{}",
            rel.response,
            rel.limit,
            rel.failure_probability,
            rel.point_set_probability,
            rel.max_extreme,
            rel.mean_extreme
        );
        reliability.push(rel);
    }
    if !reliability.is_empty() {
        write_atomically(&out.join("reliability.csv"), rcsv.as_bytes())?;
    }
    Ok(PostResults {
        responses: summaries,
        reliability,
        transitions,
        monte_carlo,
        gdee_s,
        figures_s,
    })
}

/// Writes `comparison_<response>.csv` and a figure of the mean and std of this (Monte Carlo) study
/// against a PDEM study's `stats_<response>.csv` in `pdem_dir`.
pub fn compare_with_pdem(
    out: &Path,
    pdem_dir: &Path,
    responses: &[Response],
) -> Result<Vec<(String, f64, f64)>> {
    let read = |path: &Path| -> Result<Vec<(f64, f64, f64)>> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("{}: cannot read", path.display()))?;
        Ok(text
            .lines()
            .skip(1)
            .filter_map(|l| {
                let v: Vec<f64> = l
                    .split(',')
                    .take(3)
                    .filter_map(|x| x.parse().ok())
                    .collect();
                (v.len() == 3).then(|| (v[0], v[1], v[2]))
            })
            .collect())
    };
    let mut out_rows = Vec::new();
    for resp in responses {
        let name = format!("stats_{}.csv", resp.name);
        let (pdem, mc) = (read(&pdem_dir.join(&name))?, read(&out.join(&name))?);
        if pdem.len() != mc.len() {
            bail!(
                "{}: {} stations, the Monte Carlo study has {}",
                pdem_dir.join(&name).display(),
                pdem.len(),
                mc.len()
            );
        }
        let mut csv = String::from("mileage_m,mean_pdem,mean_mc,std_pdem,std_mc\n");
        let (mut dmean, mut dstd) = (0.0f64, 0.0f64);
        let scale_m = mc.iter().map(|r| r.1.abs()).fold(0.0, f64::max).max(1e-300);
        let scale_s = mc.iter().map(|r| r.2.abs()).fold(0.0, f64::max).max(1e-300);
        for (p, m) in pdem.iter().zip(&mc) {
            let _ = writeln!(csv, "{},{},{},{},{}", p.0, p.1, m.1, p.2, m.2);
            dmean = dmean.max((p.1 - m.1).abs() / scale_m);
            dstd = dstd.max((p.2 - m.2).abs() / scale_s);
        }
        write_atomically(
            &out.join(format!("comparison_{}.csv", resp.name)),
            csv.as_bytes(),
        )?;
        let t: Vec<f64> = pdem.iter().map(|r| r.0).collect();
        let cols: Vec<Vec<f64>> = vec![
            pdem.iter().map(|r| r.1).collect(),
            mc.iter().map(|r| r.1).collect(),
            pdem.iter().map(|r| r.2).collect(),
            mc.iter().map(|r| r.2).collect(),
        ];
        for (label, a, b) in [("mean", &cols[0], &cols[1]), ("std", &cols[2], &cols[3])] {
            let mut plot = LinePlot::new(
                &format!("{}: {label}, PDEM vs Monte Carlo", resp.name),
                "mileage from the switch toe (m)",
                &format!("{label} of {} ({})", resp.name, resp.unit),
            );
            plot.series.push(Series {
                label: "PDEM".into(),
                x: &t,
                y: a,
                style: SeriesStyle::Line,
            });
            plot.series.push(Series {
                label: "Monte Carlo".into(),
                x: &t,
                y: b,
                style: SeriesStyle::Dashed,
            });
            write_line_plot(
                &plot,
                Some(&out.join(format!("comparison_{label}_{}.png", resp.name))),
                Some(&out.join(format!("comparison_{label}_{}.svg", resp.name))),
            )?;
        }
        out_rows.push((resp.name.clone(), dmean, dstd));
    }
    Ok(out_rows)
}
