//! The random-function field on the lattice of a PDEM point set, station by station: the weighted
//! ensemble of the points must have the field's mean (zero), variance Σ a_k², covariance at any
//! lag Σ a_k² cos 2πf_k L and uncorrelated components at every station, not only on average
//! along the track. [`RandomFunctionField::on_lattice`] is built for this; the field of
//! [`RandomFunctionField::new`] (integers up to 4N, many terms) is printed beside it for contrast:
//! on 300 points its station variance is off by several per cent, like 300 Monte Carlo samples.
//!
//! Run with `--nocapture` for the figures.

#![allow(clippy::unwrap_used)]

use stochrail_irregularity::{
    LatticeLayout, MileageGrid, RandomFunctionField, SpectralModel, Spectrum, TrackComponent,
    TrackIrregularity, WavelengthBand,
};
use stochrail_pdem::{Distribution, PointSet, PointSetOptions, representative_points};

/// Points of the study-like set: the field's variables and one more parameter (the inside
/// distance of a two-parameter study), all uniform.
const POINTS: usize = 300;
const LENGTH: f64 = 200.0;
const STEP: f64 = 0.125;
/// Exact up to rounding: the sums are over 300 points of terms of order a_k², in double precision.
const EXACT: f64 = 1e-9;

fn point_set(dims: usize) -> PointSet {
    let u = Distribution::Uniform { lo: 0.0, hi: 1.0 };
    representative_points(&vec![u; dims], POINTS, &PointSetOptions::default()).unwrap()
}

fn layout(set: &PointSet, field_dims: usize) -> LatticeLayout {
    let h = &set.generating_vector;
    LatticeLayout::new(
        set.lattice_size,
        h[..field_dims].to_vec(),
        h[field_dims..].to_vec(),
    )
    .unwrap()
}

fn samples(field: &RandomFunctionField, set: &PointSet) -> Vec<TrackIrregularity> {
    let grid = MileageGrid::new(0.0, LENGTH, STEP).unwrap();
    (0..set.len())
        .map(|q| field.sample(&set.point(q)[..field.dims()], &grid).unwrap())
        .collect()
}

/// Worst relative errors over the stations: (mean / σ, variance, cross-component correlation,
/// lag covariance / variance).
fn station_errors(
    field: &RandomFunctionField,
    set: &PointSet,
    all: &[TrackIrregularity],
) -> [f64; 4] {
    let model = field.model();
    let w = &set.probability;
    let stations = all[0].mileage().len();
    let lag = (3.0 / STEP) as usize;
    let mut worst = [0.0f64; 4];
    for c in TrackComponent::ALL {
        let exact = model.discrete_variance(c);
        let sigma = exact.sqrt();
        let lag_exact: f64 = model
            .frequencies()
            .iter()
            .zip(model.amplitudes(c))
            .map(|(f, a)| a * a * (2.0 * std::f64::consts::PI * f * lag as f64 * STEP).cos())
            .sum();
        for j in 0..stations {
            let (mut mean, mut second, mut lagged) = (0.0, 0.0, 0.0);
            for (s, &p) in all.iter().zip(w) {
                let x = s.component(c);
                mean += p * x[j];
                second += p * x[j] * x[j];
                if j + lag < stations {
                    lagged += p * x[j] * x[j + lag];
                }
            }
            worst[0] = worst[0].max((mean / sigma).abs());
            worst[1] = worst[1].max((second / exact - 1.0).abs());
            if j + lag < stations {
                worst[3] = worst[3].max(((lagged - lag_exact) / exact).abs());
            }
        }
    }
    for a in TrackComponent::ALL {
        for b in TrackComponent::ALL {
            if a.index() >= b.index() {
                continue;
            }
            let norm = (model.discrete_variance(a) * model.discrete_variance(b)).sqrt();
            for j in 0..stations {
                let cross: f64 = all
                    .iter()
                    .zip(w)
                    .map(|(s, &p)| p * s.component(a)[j] * s.component(b)[j])
                    .sum();
                worst[2] = worst[2].max((cross / norm).abs());
            }
        }
    }
    worst
}

fn check(label: &str, field_dims: usize, spectrum: &str) {
    let set = point_set(field_dims + 1);
    let spectrum = Spectrum::builtin(spectrum).unwrap();
    let band = WavelengthBand::new(2.0, 120.0).unwrap();
    let layout = layout(&set, field_dims);
    let field = RandomFunctionField::on_lattice(spectrum.clone(), band, &layout, None).unwrap();
    let capacity = RandomFunctionField::lattice_capacity(&layout);
    assert_eq!(field.model().terms(), capacity);
    let e = station_errors(&field, &set, &samples(&field, &set));
    eprintln!(
        "{label}: {capacity} terms on {POINTS} points; worst over stations: |mean|/σ {:.1e}, variance {:.1e}, correlation {:.1e}, 3 m lag covariance {:.1e}",
        e[0], e[1], e[2], e[3]
    );
    for (v, what) in e
        .iter()
        .zip(["mean", "variance", "correlation", "lag covariance"])
    {
        assert!(*v < EXACT, "{label}: {what} off by {v:.2e} at some station");
    }
    // The field of `new`, with the terms a 200 m sample wants, on the same points.
    let terms = SpectralModel::terms_for_length(&band, LENGTH);
    let legacy = RandomFunctionField::new(
        SpectralModel::new(spectrum, band, terms).unwrap(),
        field_dims,
    )
    .unwrap();
    let e = station_errors(&legacy, &set, &samples(&legacy, &set));
    eprintln!(
        "{label}, `new` field with {terms} uniform terms: worst |mean|/σ {:.3}, variance {:.3}, correlation {:.3}, lag covariance {:.3}",
        e[0], e[1], e[2], e[3]
    );
}

#[test]
fn the_lattice_field_is_exact_at_every_station_with_two_variables() {
    check("2 variables + 1 parameter", 2, "german-low");
}

#[test]
fn the_lattice_field_is_exact_at_every_station_with_four_variables() {
    check("4 variables + 1 parameter", 4, "tbt3352");
}

#[test]
fn more_terms_than_the_lattice_carries_are_refused() {
    let set = point_set(3);
    let layout = layout(&set, 2);
    let capacity = RandomFunctionField::lattice_capacity(&layout);
    assert!((POINTS - 1) / 8 - capacity <= 2, "capacity {capacity}");
    let spectrum = Spectrum::builtin("german-low").unwrap();
    let band = WavelengthBand::new(1.0, 120.0).unwrap();
    let e = RandomFunctionField::on_lattice(spectrum, band, &layout, Some(capacity + 1))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains(&format!("at most {capacity} per component")),
        "{e}"
    );
}
