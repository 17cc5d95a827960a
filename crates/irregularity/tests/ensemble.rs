//! The random fields against their target: the ensemble PSD octave by octave over the band, the
//! variance of each component, the components' mutual correlation — for the random-function field
//! on a 2-D GLP point set (PDEM) and for seeded random-phase samples (Monte Carlo); and
//! determinism. Run with `--nocapture` to see the per-octave table.

#![allow(clippy::unwrap_used)]

use stochrail_irregularity::{
    MileageGrid, OctaveComparison, PsdEstimate, RandomFunctionField, RandomPhaseField,
    SpectralModel, Spectrum, TrackComponent, TrackIrregularity, ensemble_mean, octave_comparison,
    welch,
};
use stochrail_pdem::{Distribution, PointSetOptions, representative_points};

/// Sample length (m) and step (m): 4097 points, three half-overlapping Welch segments of 2048.
const LENGTH: f64 = 1024.0;
const STEP: f64 = 0.25;
const SEGMENT: usize = 2048;
/// Lattice size of the point set and number of Monte Carlo samples.
const POINTS: usize = 300;
const SAMPLES: usize = 300;
/// Bins within two widths of a band edge are left out (the Hann main lobe).
const GUARD: f64 = 2.0;

fn model(name: &str) -> SpectralModel {
    let spectrum = Spectrum::builtin(name).unwrap();
    let band = spectrum.default_band().unwrap();
    let terms = SpectralModel::terms_for_length(&band, LENGTH);
    SpectralModel::new(spectrum, band, terms).unwrap()
}

fn grid() -> MileageGrid {
    MileageGrid::new(0.0, LENGTH, STEP).unwrap()
}

/// The samples and weights of the random-function field on a GLP set of uniform(0,1) points in
/// as many dimensions as the field has elementary variables.
fn point_set_samples(field: &RandomFunctionField) -> (Vec<TrackIrregularity>, Vec<f64>) {
    let u = Distribution::Uniform { lo: 0.0, hi: 1.0 };
    let dists = vec![u; field.dims()];
    let set = representative_points(&dists, POINTS, &PointSetOptions::default()).unwrap();
    let samples = (0..set.len())
        .map(|q| field.sample(set.point(q), &grid()).unwrap())
        .collect();
    (samples, set.probability.clone())
}

fn mc_samples(field: &RandomPhaseField) -> (Vec<TrackIrregularity>, Vec<f64>) {
    let samples = (0..SAMPLES as u64)
        .map(|seed| field.sample(seed, &grid()).unwrap())
        .collect();
    (samples, vec![1.0; SAMPLES])
}

fn ensemble_psd(samples: &[TrackIrregularity], w: &[f64], c: TrackComponent) -> PsdEstimate {
    let each: Vec<PsdEstimate> = samples
        .iter()
        .map(|s| welch(s.component(c), STEP, SEGMENT).unwrap())
        .collect();
    ensemble_mean(&each, w).unwrap()
}

/// The statistical allowance of an octave: the relative standard deviation of a Welch average of
/// `segments` periodograms over `bins` bins is about 1/√(segments·bins) for independent bins and
/// segments; Hann bins are correlated with their neighbours and half-overlapping segments with
/// theirs, so the count is halved twice (conservative). Four standard deviations, plus 3 % for the
/// bias of the window's smoothing of the curved spectrum near the band's low end.
fn tolerance(o: &OctaveComparison, segments: usize) -> f64 {
    4.0 / ((segments * o.bins) as f64 / 4.0).sqrt() + 0.03
}

fn check_octaves(
    label: &str,
    samples: &[TrackIrregularity],
    w: &[f64],
    model: &SpectralModel,
) -> f64 {
    let mut worst: f64 = 0.0;
    for c in TrackComponent::ALL {
        let psd = ensemble_psd(samples, w, c);
        let rows = octave_comparison(&psd, |f| model.spectrum().psd(c, f), model.band(), GUARD);
        assert!(rows.len() >= 6, "{label} {c}: only {} octaves", rows.len());
        for o in &rows {
            let (e, tol) = (o.relative_error(), tolerance(o, psd.segments));
            eprintln!(
                "{label:>14} {c:>16} octave {:.5}–{:.5} 1/m ({:>3} bins): error {:+.4} (tolerance ±{:.3})",
                o.f_lo, o.f_hi, o.bins, e, tol
            );
            assert!(
                e.abs() < tol,
                "{label} {c} octave {:.5}–{:.5}: error {e:+.4} beyond ±{tol:.3}",
                o.f_lo,
                o.f_hi
            );
            worst = worst.max(e.abs());
        }
    }
    worst
}

/// E[x²] over the ensemble and the mileages, and the correlation coefficients of the pairs.
fn second_moments(samples: &[TrackIrregularity], w: &[f64]) -> ([f64; 4], [[f64; 4]; 4]) {
    let total: f64 = w.iter().sum();
    let mut m = [[0.0; 4]; 4];
    for (s, &wq) in samples.iter().zip(w) {
        let n = s.mileage().len() as f64;
        for a in TrackComponent::ALL {
            for b in TrackComponent::ALL {
                let dot: f64 = s
                    .component(a)
                    .iter()
                    .zip(s.component(b))
                    .map(|(x, y)| x * y)
                    .sum();
                m[a.index()][b.index()] += wq / total * dot / n;
            }
        }
    }
    let var = std::array::from_fn(|i| m[i][i]);
    let rho =
        std::array::from_fn(|i| std::array::from_fn(|j| m[i][j] / (m[i][i] * m[j][j]).sqrt()));
    (var, rho)
}

/// The variance over the ensemble against the discrete model's Σ S(f_k)Δf (which the spectra
/// tests hold to ∫ S df over the band within 0.3 %). A sample is 1024 m long, about 1/Δf, over
/// which the harmonics are nearly orthogonal, so the mileage mean of x² is close to
/// Σ a_k² (X_k² + Y_k²)/2: exactly Σ a_k² for random phases (X² + Y² = 2), and on average for the
/// point set, whose one-dimensional projections are equally spaced so that the mean of cas²(nΘ) is
/// 1 except for the few n with 2n a multiple of the lattice size. What is left is the harmonics'
/// overlap over a length not exactly 1/Δf: 1 % is asserted (1e-4 measured).
const VARIANCE_TOLERANCE: f64 = 0.01;
/// |ρ| of two components: for random phases the estimate's standard deviation is about
/// 1/√(samples · m) with m ≈ 20 the effective number of independent harmonics of a German sample
/// (its variance sits in the lowest frequencies), ≈ 0.013; 0.06 is over 4σ. The point set's
/// components use disjoint integers n_k and are uncorrelated up to aliasing on the lattice.
const CORRELATION_TOLERANCE: f64 = 0.06;

fn check_moments(label: &str, samples: &[TrackIrregularity], w: &[f64], model: &SpectralModel) {
    let (var, rho) = second_moments(samples, w);
    for c in TrackComponent::ALL {
        let exact = model.discrete_variance(c);
        let e = var[c.index()] / exact - 1.0;
        eprintln!(
            "{label:>14} {c:>16} variance {:.4e} m² against ΣS(f_k)Δf = {exact:.4e} m²: {e:+.4}",
            var[c.index()]
        );
        assert!(
            e.abs() < VARIANCE_TOLERANCE,
            "{label} {c}: variance error {e:+.4}"
        );
    }
    for a in 0..4 {
        for b in a + 1..4 {
            eprintln!(
                "{label:>14} correlation {} / {}: {:+.4}",
                TrackComponent::ALL[a],
                TrackComponent::ALL[b],
                rho[a][b]
            );
            assert!(
                rho[a][b].abs() < CORRELATION_TOLERANCE,
                "{label}: ρ({a},{b}) = {}",
                rho[a][b]
            );
        }
    }
}

#[test]
fn random_function_point_set_matches_the_target() {
    let model = model("german-low");
    let field = RandomFunctionField::new(model.clone(), 2).unwrap();
    let (samples, w) = point_set_samples(&field);
    eprintln!("point set: {} points", samples.len());
    let worst = check_octaves("GLP 2-D", &samples, &w, &model);
    eprintln!("GLP 2-D worst octave error {worst:.4}");
    check_moments("GLP 2-D", &samples, &w, &model);
}

/// The same with four elementary variables (vertical-plane and lateral components on separate
/// pairs) and the TB/T 3352 spectrum over its default band, 2–120 m.
#[test]
fn random_function_four_dimensional_point_set_matches_the_target() {
    let model = model("tbt3352");
    let field = RandomFunctionField::new(model.clone(), 4).unwrap();
    let (samples, w) = point_set_samples(&field);
    let worst = check_octaves("GLP 4-D", &samples, &w, &model);
    eprintln!("GLP 4-D worst octave error {worst:.4}");
    check_moments("GLP 4-D", &samples, &w, &model);
}

#[test]
fn random_phase_monte_carlo_matches_the_target() {
    let model = model("german-low");
    let field = RandomPhaseField::new(model.clone());
    let (samples, w) = mc_samples(&field);
    let worst = check_octaves("MC", &samples, &w, &model);
    eprintln!("MC worst octave error {worst:.4}");
    check_moments("MC", &samples, &w, &model);
}

#[test]
fn samples_are_deterministic_and_points_differ() {
    let model = model("german-high");
    let field = RandomFunctionField::new(model.clone(), 2).unwrap();
    let g = grid();
    let a = field.sample(&[0.3, 0.7], &g).unwrap();
    let b = field.sample(&[0.3, 0.7], &g).unwrap();
    assert_eq!(a, b);
    let c = field.sample(&[0.3, 0.71], &g).unwrap();
    assert_ne!(a, c);
    let mc = RandomPhaseField::new(model);
    assert_eq!(mc.sample(7, &g).unwrap(), mc.sample(7, &g).unwrap());
    assert_ne!(mc.sample(7, &g).unwrap(), mc.sample(8, &g).unwrap());
    // A sample stays within the ±50 mm the irregularities CSV reader accepts.
    assert!(a.max_abs_rail_deviation() < 0.05);
}

#[test]
fn bad_points_dims_and_steps_are_refused() {
    let model = model("german-low");
    assert!(RandomFunctionField::new(model.clone(), 3).is_err());
    let field = RandomFunctionField::new(model.clone(), 2).unwrap();
    for theta in [
        vec![0.5],
        vec![0.5, 1.5],
        vec![f64::NAN, 0.5],
        vec![0.1, 0.2, 0.3],
    ] {
        let e = field.sample(&theta, &grid()).unwrap_err().to_string();
        assert!(e.contains("expected 2 coordinates in [0, 1]"), "{e}");
    }
    // Shortest wavelength 1 m: a 0.6 m step cannot carry it.
    let coarse = MileageGrid::new(0.0, 100.0, 0.6).unwrap();
    let e = field.sample(&[0.5, 0.5], &coarse).unwrap_err().to_string();
    assert!(e.contains("half the shortest wavelength"), "{e}");
}

#[test]
fn four_variables_give_the_same_target_variance_and_rails_follow_the_sign_conventions() {
    let model = model("german-low");
    let field = RandomFunctionField::new(model, 4).unwrap();
    let s = field.sample(&[0.1, 0.2, 0.3, 0.4], &grid()).unwrap();
    let rails = s.rail_deviations();
    for (j, r) in rails.iter().enumerate() {
        let v = s.component(TrackComponent::VerticalProfile)[j];
        let a = s.component(TrackComponent::Alignment)[j];
        let c = s.component(TrackComponent::CrossLevel)[j];
        let g = s.component(TrackComponent::Gauge)[j];
        // Left − right lateral is the gauge deviation (wide: left rail further left); left −
        // right vertical is the cross level; the means are alignment and profile.
        assert!((r[0] - r[2] - g).abs() < 1e-15 && (r[1] - r[3] - c).abs() < 1e-15);
        assert!((0.5 * (r[0] + r[2]) - a).abs() < 1e-15 && (0.5 * (r[1] + r[3]) - v).abs() < 1e-15);
    }
}

#[test]
fn a_taper_fades_the_ends_to_zero_and_keeps_the_middle() {
    let model = model("german-low");
    let field = RandomPhaseField::new(model);
    let s = field.sample(11, &grid()).unwrap();
    let t = s.tapered(10.0).unwrap();
    let n = s.mileage().len();
    for c in TrackComponent::ALL {
        let (a, b) = (s.component(c), t.component(c));
        assert_eq!((b[0], b[n - 1]), (0.0, 0.0));
        // 10 m = 40 steps: inside, the sample is untouched; at 5 m the weight is one half.
        assert_eq!(a[40..n - 40], b[40..n - 40]);
        assert!((b[20] - 0.5 * a[20]).abs() <= 1e-15 * a[20].abs().max(1e-300));
    }
    assert_eq!(s.tapered(0.0).unwrap(), s);
    assert!(s.tapered(-1.0).is_err() && s.tapered(f64::NAN).is_err());
}

/// The field a study builds: [`RandomFunctionField::on_lattice`] on the lattice of its own 2-D
/// point set, 36 logarithmically spaced terms per component. Its ensemble is exactly second order
/// (`lattice_exactness.rs`), so its mean periodogram is the field's expected one and nothing
/// statistical is left: the field's variance sits on one line per logarithmic bin (ratio 1.14), and
/// an octave whose edge cuts a bin cannot match the continuous target better than that bin's
/// power. The comparison is therefore made over octaves of whole bins (5 bins, 0.96 octave), whose
/// target is ∫ S df over exactly those bins, with the Welch estimate of one Hann segment over a
/// 4096 m sample (resolution 1/4096 1/m, so every line is at least two bins inside its octave's
/// edges). Allowance 0.5 %: the Hann window's sidelobes and its bias on the curved spectrum (1e-4
/// measured).
#[test]
fn lattice_field_on_its_point_set_matches_the_target() {
    const LONG: f64 = 4096.0;
    let spectrum = Spectrum::builtin("german-low").unwrap();
    let band = spectrum.default_band().unwrap();
    let u = Distribution::Uniform { lo: 0.0, hi: 1.0 };
    let set = representative_points(&[u, u], POINTS, &PointSetOptions::default()).unwrap();
    let layout = stochrail_irregularity::LatticeLayout::new(
        set.lattice_size,
        set.generating_vector.clone(),
        vec![],
    )
    .unwrap();
    let field = RandomFunctionField::on_lattice(spectrum, band, &layout, None).unwrap();
    let long = MileageGrid::new(0.0, LONG, STEP).unwrap();
    let samples: Vec<TrackIrregularity> = (0..set.len())
        .map(|q| field.sample(set.point(q), &long).unwrap())
        .collect();
    let model = field.model();
    let terms = model.terms();
    let ratio = (band.f_max() / band.f_min()).powf(1.0 / terms as f64);
    let edge = |k: usize| band.f_min() * ratio.powi(k as i32);
    let segment = (LONG / STEP) as usize;
    let mut worst: f64 = 0.0;
    for c in TrackComponent::ALL {
        let each: Vec<PsdEstimate> = samples
            .iter()
            .map(|s| welch(s.component(c), STEP, segment).unwrap())
            .collect();
        let psd = ensemble_mean(&each, &set.probability).unwrap();
        for first in (0..terms).step_by(5) {
            let last = (first + 5).min(terms);
            let (lo, hi) = (edge(first), edge(last));
            let target: f64 = model.amplitudes(c)[first..last].iter().map(|a| a * a).sum();
            let estimate: f64 = psd
                .frequency
                .iter()
                .zip(&psd.density)
                .filter(|&(&f, _)| f >= lo && f < hi)
                .map(|(_, s)| s * psd.bin_width())
                .sum();
            let e = estimate / target - 1.0;
            eprintln!(
                "lattice 2-D {c:>16} bins {first:>2}–{last:>2}, {lo:.5}–{hi:.5} 1/m: error {e:+.4}"
            );
            assert!(
                e.abs() < 0.005,
                "{c} {lo:.5}–{hi:.5}: error {e:+.4} beyond ±0.005"
            );
            worst = worst.max(e.abs());
        }
        // And the bins' power against the continuous target over the whole band.
        let exact = model.spectrum().band_variance(c, &band);
        let e = model.discrete_variance(c) / exact - 1.0;
        assert!(e.abs() < 1e-6, "{c}: Σ a_k² off ∫ S df by {e:+.2e}");
    }
    eprintln!("lattice 2-D worst octave error {worst:.4}");
}
