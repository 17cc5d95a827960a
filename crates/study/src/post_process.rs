//! The post-processing of a finished study, in order: per response the statistics at the
//! stations (the PDEM density evolved by the study's method, or the Monte Carlo samples' own),
//! the spread and range, the summary; the per-sample responses; the wheel-load transitions
//! against the parameter; the reliability of the safety indices. The numbers come from the pure
//! functions of [`crate::monte_carlo_statistics`], [`crate::spread`],
//! [`crate::response_summary`], [`crate::transition_trends`] and [`crate::reliability`]; the
//! files from the writers of [`crate::study_files`], [`crate::density_results`] and
//! [`crate::run_figures`].

use std::path::Path;
use std::time::Instant;

use serde::Serialize;
use stochrail_plot::Colormap;

use crate::density_method::{evolve, method_name, response_histories};
use crate::density_results::{Axes, DensityResults, FigureOptions, running_envelope};
use crate::error::{Context, StudyError};
use crate::monte_carlo_statistics::monte_carlo_statistics;
use crate::reliability::{Reliability, extremes, reliability, safety_limit};
use crate::response_summary::{DensityFacts, ResponseSummary, summarise};
use crate::responses::Response;
use crate::run_figures::{
    extra_inside_distance, mileage_label, parameter_label, write_runs_figure, write_spread_figure,
    write_transition_figures,
};
use crate::sample_store::Sample;
use crate::spread::response_spread;
use crate::station_values::StationValues;
use crate::study_file::StudyFile;
use crate::study_files::{
    write_monte_carlo_stats, write_reliability, write_samples_netcdf, write_spread, write_summary,
    write_transitions_vs_parameter,
};
use crate::transition_trends::{TransitionTrend, transition_keys, transition_trends};

pub use crate::comparison::{MC_STD_NOISE, Verification, compare_with_pdem};

/// Everything the report needs.
#[derive(Debug, Clone, Serialize)]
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
    /// Stems of the transition zoom figures.
    pub transition_figures: Vec<String>,
}

/// The samples must all have finished their runs, over the same rows: the rows.
fn common_rows(samples: &[Sample], out: &Path) -> Result<usize, StudyError> {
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
        return Err(StudyError::UnfinishedSamples {
            count: failed.len(),
            list: failed.join("; "),
            dir: out.join("samples"),
        });
    }
    let Some(first) = samples.first() else {
        return Err(StudyError::NoSamples);
    };
    let rows = first.record.rows;
    if let Some(bad) = samples.iter().find(|s| s.record.rows != rows) {
        return Err(StudyError::RowsDiffer {
            sample: bad.record.index,
            rows: bad.record.rows,
            first: first.record.index,
            first_rows: rows,
        });
    }
    Ok(rows)
}

/// The mean, std, p05 and p95 of a response at the stations.
struct Moments {
    mean: Vec<f64>,
    std: Vec<f64>,
    p05: Vec<f64>,
    p95: Vec<f64>,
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
) -> Result<PostResults, StudyError> {
    let rows = common_rows(samples, out)?;
    let first = &samples[0].record;
    let pitch = first.pitch_m;
    let mileage: Vec<f64> = (0..rows)
        .map(|k| stochrail_io::grid_point(first.first_mileage_m, pitch, k))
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
    let parameters: Vec<f64> = samples
        .iter()
        .flat_map(|s| s.record.parameters.iter().copied())
        .collect();
    let mut summaries = Vec::new();
    let (mut gdee_s, mut figures_s) = (0.0, 0.0);
    for (r, resp) in responses.iter().enumerate() {
        let values = StationValues::gather(resp, r, samples, &station_rows, &t)?;
        let (moments, density) = if monte_carlo {
            let stats = monte_carlo_statistics(&values, study.gdee.atoms)?;
            write_monte_carlo_stats(&out.join(format!("stats_{}.csv", resp.name)), &t, &stats)?;
            let moments = Moments {
                mean: stats.iter().map(|s| s.mean).collect(),
                std: stats.iter().map(|s| s.std).collect(),
                p05: stats.iter().map(|s| s.quantiles[1]).collect(),
                p95: stats.iter().map(|s| s.quantiles[3]).collect(),
            };
            (moments, DensityFacts::default())
        } else {
            let started = Instant::now();
            // The density evolves through every row at the channel pitch (the velocities of the
            // GDEE are differences of the stored histories, so a coarser sampling would steepen
            // the jumps of a rail taking the load) and is kept at the stations.
            let histories = response_histories(samples, r, &mileage)?;
            let field = evolve(
                study.gdee.method,
                &study.gdee,
                &histories,
                &probability,
                &parameters,
                study.random.len(),
                &station_rows,
            )
            .with_context(|| format!("response {}", resp.name))?;
            let results = DensityResults::from_field(field, &histories, &probability);
            gdee_s += started.elapsed().as_secs_f64();
            let facts = density_facts(&results);
            let moments = Moments {
                mean: results.stats.iter().map(|s| s.mean).collect(),
                std: results.stats.iter().map(|s| s.std).collect(),
                p05: results.stats.iter().map(|s| s.quantiles[1]).collect(),
                p95: results.stats.iter().map(|s| s.quantiles[3]).collect(),
            };
            figures_s += write_density(
                out,
                study,
                resp,
                r,
                &results,
                &moments,
                &t,
                (extras, &station_rows, rows, n),
            )?;
            (moments, facts)
        };
        let spread = response_spread(&values, &moments.p05, &moments.p95, &probability);
        write_spread(&out.join(format!("spread_{}.csv", resp.name)), &spread)?;
        let fig = Instant::now();
        write_spread_figure(out, mileage_label(study), resp, &spread)?;
        figures_s += fig.elapsed().as_secs_f64();
        let raw_max = samples
            .iter()
            .map(|s| s.record.raw_max.get(r).copied().unwrap_or(f64::NAN))
            .fold(f64::NEG_INFINITY, f64::max);
        // The summary looks at the turnout's panels (the whole run on plain track).
        summaries.push(summarise(
            resp,
            &moments.mean,
            &moments.std,
            &spread,
            panels,
            raw_max,
            density,
        ));
    }
    write_summary(&out.join("summary.csv"), &summaries)?;
    write_samples_netcdf(
        &out.join("samples.nc"),
        study,
        responses,
        samples,
        &mileage,
        &probability,
    )?;

    // Zoom on the forces of both rails at each wheel-load transition (PDEM studies).
    let transition_figures = if monte_carlo {
        Vec::new()
    } else {
        let fig = Instant::now();
        let written = write_transition_figures(
            out,
            study,
            responses,
            samples,
            extras,
            &probability,
            &parameters,
            &mileage,
        )?;
        figures_s += fig.elapsed().as_secs_f64();
        written
    };

    // Wheel-load transitions against every random parameter (one column each).
    let keys = transition_keys(samples, extras);
    if !keys.is_empty() {
        let names: Vec<&str> = study.random.iter().map(|p| p.parameter.name()).collect();
        write_transitions_vs_parameter(
            &out.join("transitions_vs_parameter.csv"),
            &names,
            samples,
            extras,
        )?;
    }
    let transitions = transition_trends(samples, &keys);

    // Safety indices: the extreme over the turnout (or the whole run) of each filtered index.
    let (a, b) = panels.unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
    let rows_in: Vec<usize> = (0..rows)
        .filter(|&k| mileage[k] >= a && mileage[k] <= b)
        .collect();
    let reliability: Vec<Reliability> = responses
        .iter()
        .enumerate()
        .filter_map(|(r, resp)| {
            let limit = safety_limit(&resp.name, &study.safety, static_wheel_load)?;
            let w = extremes(samples, r, &rows_in, limit.absolute);
            Some(reliability(
                &resp.name,
                limit.limit,
                &w,
                &probability,
                monte_carlo,
            ))
        })
        .collect();
    if !reliability.is_empty() {
        write_reliability(&out.join("reliability.csv"), &reliability)?;
    }
    Ok(PostResults {
        responses: summaries,
        reliability,
        transitions,
        monte_carlo,
        gdee_s,
        figures_s,
        transition_figures,
    })
}

/// The grid (the finest cell and the extent over all stations where they have grids of their
/// own) and the worst mass-balance error of a density.
fn density_facts(results: &DensityResults) -> DensityFacts {
    let grid = match results.field.common_grid() {
        Some(g) => (g.cells(), g.dx(), g.lo(), g.hi()),
        None => {
            let d = &results.field.densities;
            (
                d.iter().map(|s| s.grid.cells()).max().unwrap_or(0),
                d.iter().map(|s| s.grid.dx()).fold(f64::INFINITY, f64::min),
                d.iter().map(|s| s.grid.lo()).fold(f64::INFINITY, f64::min),
                d.iter()
                    .map(|s| s.grid.hi())
                    .fold(f64::NEG_INFINITY, f64::max),
            )
        }
    };
    DensityFacts {
        grid: Some(grid),
        worst_mass_error: Some(results.worst_mass_error(1.0)),
    }
}

/// Writes the density of response `r`: `pdf_<r>.nc`, `stats_<r>.csv`, the map `pdf_<r>.png/svg`
/// and `runs_<r>.png/svg` (the PDEM mean and p05/p95 envelopes with the extra runs). Returns the
/// seconds spent on figures.
#[allow(clippy::too_many_arguments)]
fn write_density(
    out: &Path,
    study: &StudyFile,
    resp: &Response,
    r: usize,
    results: &DensityResults,
    moments: &Moments,
    t: &[f64],
    (extras, station_rows, rows, n): (&[Sample], &[usize], usize, usize),
) -> Result<f64, StudyError> {
    let axes = Axes {
        t_name: "mileage_m".into(),
        t_units: Some("m".into()),
        x_name: resp.name.clone(),
        x_units: Some(resp.unit.clone()),
    };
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
    let fig = Instant::now();
    // The figure's axis says what the mileage is measured from; the files keep `mileage_m`.
    let figure_axes = Axes {
        t_name: mileage_label(study).trim_end_matches(" (m)").into(),
        ..axes.clone()
    };
    results.write_figure_with(
        &out.join(format!("pdf_{}.png", resp.name)),
        &out.join(format!("pdf_{}.svg", resp.name)),
        &figure_axes,
        &format!(
            "PDF of {} ({} points, {})",
            resp.name,
            n,
            method_name(study.gdee.method)
        ),
        Colormap::default(),
        Vec::new(),
        &FigureOptions { density_only: true },
    )?;
    let extra_curves: Vec<(String, Vec<f64>)> = extras
        .iter()
        .filter(|e| e.record.rows == rows)
        .map(|e| {
            (
                parameter_label("inside_distance_m", extra_inside_distance(study, e)),
                station_rows.iter().map(|&k| e.response(r)[k]).collect(),
            )
        })
        .collect();
    let w = study.gdee.envelope_window_m;
    let (lo, hi, label) = if w > 0.0 {
        (
            running_envelope(t, &moments.p05, w, f64::min),
            running_envelope(t, &moments.p95, w, f64::max),
            format!("PDEM p05, p95 (envelopes over {w} m)"),
        )
    } else {
        (
            moments.p05.clone(),
            moments.p95.clone(),
            "PDEM p05, p95".to_string(),
        )
    };
    write_runs_figure(
        out,
        mileage_label(study),
        resp,
        t,
        (&moments.mean, &lo, &hi),
        &label,
        &extra_curves,
    )?;
    Ok(fig.elapsed().as_secs_f64())
}
