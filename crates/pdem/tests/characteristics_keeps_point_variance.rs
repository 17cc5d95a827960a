//! The characteristics estimate with several random parameters spreads each point over an interval
//! X_q ± |∇X|ℓ/2; the points themselves are the quadrature of the response's distribution, so the
//! density must keep their mean and variance. It did not: the intervals added their own variance,
//! and for a response that varies faster in θ than the points resolve (a random irregularity field)
//! the density's standard deviation came out 8.5 % above the points' and Monte Carlo's (the first
//! PDEM-against-Monte-Carlo check of issue 18). Cases on a 2-D GLP set of 300 uniform points, each
//! against closed forms and the points' own moments, station by station.

use stochrail_pdem::{
    CharacteristicsSettings, Distribution, Histories, PdemError, PointParameters, PointSet,
    PointSetOptions, characteristics_density, representative_points,
};

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

fn point_set() -> Result<PointSet, PdemError> {
    let u = Distribution::Uniform { lo: 0.0, hi: 1.0 };
    representative_points(&[u, u], 300, &PointSetOptions::default())
}

/// Weighted mean and standard deviation of the point values.
fn point_moments(x: &[f64], p: &[f64]) -> (f64, f64) {
    let m: f64 = x.iter().zip(p).map(|(x, p)| x * p).sum();
    let v: f64 = x.iter().zip(p).map(|(x, p)| p * (x - m).powi(2)).sum();
    (m, v.sqrt())
}

/// (worst |density mean − point mean| / point std, worst |density std / point std − 1|) over the
/// stations of `response(θ₁, θ₂, t)`, and the point stds.
fn compare(response: impl Fn(f64, f64, f64) -> f64) -> Result<(f64, f64, Vec<f64>), PdemError> {
    let set = point_set()?;
    let t: Vec<f64> = (0..21).map(|k| k as f64 * 0.05).collect();
    let h = Histories::from_fn(t.clone(), set.len(), |q, t| {
        let th = set.point(q);
        response(th[0], th[1], t)
    })?;
    let stations: Vec<usize> = (0..t.len()).collect();
    let field = characteristics_density(
        &h,
        &set.probability,
        PointParameters {
            dimension: 2,
            values: &set.theta,
        },
        &stations,
        &CharacteristicsSettings::default(),
    )?;
    let (mut worst_mean, mut worst_std, mut stds) = (0.0f64, 0.0f64, Vec::new());
    for (s, &tk) in t.iter().enumerate() {
        let x: Vec<f64> = (0..set.len())
            .map(|q| {
                let th = set.point(q);
                response(th[0], th[1], tk)
            })
            .collect();
        let (m, sd) = point_moments(&x, &set.probability);
        let st = field.densities[s].statistics(&[]);
        worst_mean = worst_mean.max((st.mean - m).abs() / sd);
        worst_std = worst_std.max((st.std / sd - 1.0).abs());
        stds.push(sd);
    }
    Ok((worst_mean, worst_std, stds))
}

/// A response of two harmonics of 37 and 53 cycles over θ₁ and θ₂, far more than the 300 points
/// resolve locally (≈ 17 per coordinate): its variance is exactly 1 (½ + ½), and the lattice's
/// equally spaced projections integrate it exactly, so the points give std 1 to round-off. The
/// density must give the same (before the fix: 7.4 % above).
#[test]
fn density_std_is_not_inflated_by_the_cells_of_a_rapidly_varying_response() -> Result<(), PdemError>
{
    let (worst_mean, worst_std, stds) =
        compare(|a, b, t| (TWO_PI * 37.0 * a + t).cos() + (TWO_PI * 53.0 * b + 2.0 * t).sin())?;
    eprintln!("rapid: worst mean error {worst_mean:.1e} σ, std error {worst_std:.1e}");
    for sd in stds {
        assert!((sd - 1.0).abs() < 1e-12, "the points' std {sd}");
    }
    assert!(worst_mean < 1e-12 && worst_std < 1e-12);
    Ok(())
}

/// A smooth response X = (1 + t)θ₁ + 3θ₂: exact std (1 + t)²/12 + 9/12 under the square root; the
/// points give it within the lattice's quadrature error (0.5 % asserted), and the density keeps
/// the points' moments to round-off.
#[test]
fn a_smooth_response_keeps_its_moments() -> Result<(), PdemError> {
    let (worst_mean, worst_std, stds) = compare(|a, b, t| (1.0 + t) * a + 3.0 * b)?;
    for (k, sd) in stds.iter().enumerate() {
        let t = k as f64 * 0.05;
        let exact = (((1.0 + t) * (1.0 + t) + 9.0) / 12.0).sqrt();
        assert!(
            (sd / exact - 1.0).abs() < 5e-3,
            "points' std {sd} against {exact}"
        );
    }
    assert!(
        worst_mean < 1e-12 && worst_std < 1e-12,
        "{worst_mean} {worst_std}"
    );
    Ok(())
}

/// A one-sided force with an atom at 0 N (a rail out of contact for part of the points): the
/// atom's probability is the points' share at 0, and the whole distribution (atom and density)
/// keeps the points' mean and std.
#[test]
fn a_force_with_an_atom_at_zero_keeps_its_moments_and_atom() -> Result<(), PdemError> {
    let force = |a: f64, b: f64, t: f64| 60e3 * (a + b - 0.8 + 0.5 * t).max(0.0);
    let (worst_mean, worst_std, _) = compare(force)?;
    eprintln!("atom: worst mean error {worst_mean:.1e} σ, std error {worst_std:.1e}");
    assert!(
        worst_mean < 1e-10 && worst_std < 1e-10,
        "{worst_mean} {worst_std}"
    );
    Ok(())
}
