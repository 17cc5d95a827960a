//! Line figures beside the density maps: the extra deterministic runs against the PDEM mean and
//! band along the run (the seed's Fig. 5b), the spread and range along the run, and per
//! wheel-load transition a zoom on the vertical forces of both rails (the seed's Fig. 7).

use std::path::Path;

use stochrail_plot::{LinePlot, Series, SeriesStyle, write_line_plot};

use crate::choices::RandomParameterName;
use crate::density_method::{evolve, response_histories};
use crate::error::{Context, StudyError};
use crate::responses::Response;
use crate::sample_store::Sample;
use crate::spread::ResponseSpread;
use crate::study_file::StudyFile;

/// The mileage axis of a study's figures: from the switch toe through a turnout, plain mileage on
/// plain track (a plain-track study's figures said "from the switch toe").
pub fn mileage_label(study: &StudyFile) -> &'static str {
    if study.run.turnout.is_some() {
        "mileage from the switch toe (m)"
    } else {
        "mileage (m)"
    }
}

/// `runs_<r>.png/svg`: the PDEM mean and p05/p95 (envelopes, as on the map) with the extra runs.
pub fn write_runs_figure(
    out: &Path,
    axis: &str,
    resp: &Response,
    t: &[f64],
    band: (&[f64], &[f64], &[f64]),
    band_label: &str,
    extras: &[(String, Vec<f64>)],
) -> Result<(), StudyError> {
    let (mean, p05, p95) = band;
    // p05 and p95 as one series (a gap between them), so that they share the legend's colour.
    let band_x: Vec<f64> = t
        .iter()
        .chain([f64::NAN].iter())
        .chain(t)
        .copied()
        .collect();
    let band_y: Vec<f64> = p05
        .iter()
        .chain([f64::NAN].iter())
        .chain(p95)
        .copied()
        .collect();
    let mut plot = LinePlot::new(
        &format!("{}: PDEM mean and band, extra runs", resp.name),
        axis,
        &format!("{} ({})", resp.name, resp.unit),
    );
    plot.series.push(Series {
        label: "PDEM mean".into(),
        x: t,
        y: mean,
        style: SeriesStyle::Line,
    });
    plot.series.push(Series {
        label: band_label.to_string(),
        x: &band_x,
        y: &band_y,
        style: SeriesStyle::Dashed,
    });
    for (label, y) in extras {
        plot.series.push(Series {
            label: label.clone(),
            x: t,
            y,
            style: SeriesStyle::Line,
        });
    }
    Ok(write_line_plot(
        &plot,
        Some(&out.join(format!("runs_{}.png", resp.name))),
        Some(&out.join(format!("runs_{}.svg", resp.name))),
    )?)
}

/// `spread_<r>.png/svg`: p95 − p05 of the evolved density and of the weighted points, and the
/// range over the samples, along the run.
pub fn write_spread_figure(
    out: &Path,
    axis: &str,
    resp: &Response,
    spread: &ResponseSpread,
) -> Result<(), StudyError> {
    let t = &spread.t;
    let mut plot = LinePlot::new(
        &format!("{}: spread over the samples", resp.name),
        axis,
        &format!("{} ({})", resp.name, resp.unit),
    );
    plot.series.push(Series {
        label: "p95 − p05 of the evolved density".into(),
        x: t,
        y: &spread.spread,
        style: SeriesStyle::Line,
    });
    plot.series.push(Series {
        label: "p95 − p05 of the weighted points".into(),
        x: t,
        y: &spread.point_spread,
        style: SeriesStyle::Line,
    });
    plot.series.push(Series {
        label: "max − min over the samples".into(),
        x: t,
        y: &spread.range,
        style: SeriesStyle::Dashed,
    });
    Ok(write_line_plot(
        &plot,
        Some(&out.join(format!("spread_{}.png", resp.name))),
        Some(&out.join(format!("spread_{}.svg", resp.name))),
    )?)
}

/// The inside distance of an extra run (the `[extra]` runs vary it alone; their parameters are in
/// the order of the `[[random]]` entries, like every sample's).
pub fn extra_inside_distance(study: &StudyFile, extra: &Sample) -> f64 {
    study
        .random
        .iter()
        .position(|p| p.parameter == RandomParameterName::InsideDistance)
        .and_then(|k| extra.record.parameters.get(k).copied())
        .unwrap_or(study.run.inside_distance_m)
}

/// A parameter value as a legend reads it: `inside distance 1.350 m`.
pub fn parameter_label(parameter: &str, value: f64) -> String {
    match parameter {
        "inside_distance_m" => format!("inside distance {value:.3} m"),
        "speed_kmh" => format!("speed {value:.0} km/h"),
        "friction" => format!("friction {value:.3}"),
        other => format!("{other} = {value}"),
    }
}

/// The response that holds the vertical force of wheelset 1 on `rail`, if the study has one.
fn force_response(responses: &[Response], rail: &str) -> Option<usize> {
    let direct = format!("ws1_q_{rail}");
    responses.iter().position(|r| r.name == direct).or_else(|| {
        matches!(
            rail,
            "straight_switch" | "straight_closure" | "straight_wing"
        )
        .then(|| responses.iter().position(|r| r.name == "ws1_q_switch_wing"))
        .flatten()
    })
}

/// `transition_<from>_<to>.png/svg` for every wheel-load transition of wheelset 1: the vertical
/// force on the rail giving up the load and on the rail taking it, over the transition's extent
/// (every sample's start to end, 0.3 m added each side), for the extra runs and the PDEM mean
/// evolved through every row of the window. Returns the files' stems.
#[allow(clippy::too_many_arguments)]
pub fn write_transition_figures(
    out: &Path,
    study: &StudyFile,
    responses: &[Response],
    samples: &[Sample],
    extras: &[Sample],
    probability: &[f64],
    parameters: &[f64],
    mileage: &[f64],
) -> Result<Vec<String>, StudyError> {
    let mut keys: Vec<(String, String)> = Vec::new();
    for s in samples {
        for tr in s.record.transitions.iter().filter(|t| t.wheelset == 1) {
            let key = (tr.from.clone(), tr.to.clone());
            if !keys.contains(&key) {
                keys.push(key);
            }
        }
    }
    let mut written = Vec::new();
    for (from, to) in keys {
        let (Some(rf), Some(rt)) = (
            force_response(responses, &from),
            force_response(responses, &to),
        ) else {
            continue;
        };
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for s in samples.iter().chain(extras) {
            for tr in s
                .record
                .transitions
                .iter()
                .filter(|t| t.wheelset == 1 && t.from == from && t.to == to)
            {
                for v in [tr.start_m, tr.end_m, tr.crossover_m].into_iter().flatten() {
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
            }
        }
        if !(lo.is_finite() && hi.is_finite()) {
            continue;
        }
        let (lo, hi) = (lo - 0.3, hi + 0.3);
        let rows: Vec<usize> = (0..mileage.len())
            .filter(|&k| mileage[k] >= lo && mileage[k] <= hi)
            .collect();
        if rows.len() < 2 {
            continue;
        }
        let t: Vec<f64> = rows.iter().map(|&k| mileage[k]).collect();
        let mut curves: Vec<(String, Vec<f64>, SeriesStyle)> = Vec::new();
        for (r, rail) in [(rf, &from), (rt, &to)] {
            let histories = response_histories(samples, r, mileage)?;
            let field = evolve(
                study.gdee.method,
                &study.gdee,
                &histories,
                probability,
                parameters,
                study.random.len(),
                &rows,
            )
            .with_context(|| format!("transition {from} → {to}"))?;
            let mean: Vec<f64> = field
                .densities
                .iter()
                .map(|d| d.statistics(&[]).mean)
                .collect();
            let rail = rail.replace('_', " ");
            curves.push((format!("{rail}: PDEM mean"), mean, SeriesStyle::Line));
            for e in extras.iter().filter(|e| e.record.rows == mileage.len()) {
                curves.push((
                    format!(
                        "{rail}: {}",
                        parameter_label("inside_distance_m", extra_inside_distance(study, e))
                    ),
                    rows.iter().map(|&k| e.response(r)[k]).collect(),
                    SeriesStyle::Dashed,
                ));
            }
        }
        let mut plot = LinePlot::new(
            &format!(
                "Wheel-load transition {} → {} (wheelset 1)",
                from.replace('_', " "),
                to.replace('_', " ")
            ),
            "mileage from the switch toe (m)",
            "vertical wheel force (N)",
        );
        for (label, y, style) in &curves {
            plot.series.push(Series {
                label: label.clone(),
                x: &t,
                y,
                style: *style,
            });
        }
        let stem = format!("transition_{from}_{to}");
        write_line_plot(
            &plot,
            Some(&out.join(format!("{stem}.png"))),
            Some(&out.join(format!("{stem}.svg"))),
        )?;
        written.push(stem);
    }
    Ok(written)
}
