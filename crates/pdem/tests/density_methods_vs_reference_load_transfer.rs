//! A synthetic wheel-load transfer that stresses the density methods the way the turnout does: a
//! rail carries nothing (an atom at 0 N), takes up 60 kN over 0.6 m at a mileage that depends on the
//! inside distance, and oscillates by 5 % at the sleeper spacing with a phase that depends on it too.
//! The inside distance is the seed's field (truncated normal 1.353 ± 0.001 on [1.350, 1.356] m) with
//! the seed's 100 GLP points. Reference: 20 000 stratified inverse-CDF samples (their ECDF is exact to
//! 5e-5, far below the tolerances), station by station — not averaged, not normalised by a maximum.

use stochrail_pdem::{
    CharacteristicsSettings, Distribution, Histories, PdemError, PointParameters, PointSetOptions,
    TvdSettings, characteristics_density, representative_points, solve_gdee_comoving,
};

const LOAD: f64 = 60e3;

/// The force at mileage `s` (m) for inside distance `theta` (m).
fn force(theta: f64, s: f64) -> f64 {
    let u = (theta - 1.353) / 0.001;
    let start = 5.0 + 0.05 * u;
    let ramp = ((s - start) / 0.6).clamp(0.0, 1.0);
    let ripple = 1.0 + 0.05 * (2.0 * std::f64::consts::PI * s / 0.6 + 0.3 * u).sin();
    LOAD * ramp * ripple
}

#[test]
fn load_transfer_with_sleeper_ripple_matches_the_reference_at_every_station()
-> Result<(), PdemError> {
    let dist = Distribution::truncated_normal(1.353, 0.001, 1.350, 1.356)?;
    let set = representative_points(&[dist], 100, &PointSetOptions::default())?;
    let t: Vec<f64> = (0..1001).map(|k| k as f64 * 0.01).collect();
    let h = Histories::from_fn(t.clone(), set.len(), |q, s| force(set.theta[q], s))?;
    let stations: Vec<usize> = (0..1001).step_by(5).collect();
    let chars = characteristics_density(
        &h,
        &set.probability,
        PointParameters {
            dimension: 1,
            values: &set.theta,
        },
        &stations,
        &CharacteristicsSettings::default(),
    )?;
    let tvd = solve_gdee_comoving(&h, &set.probability, &stations, &TvdSettings::default())?;
    let reference_theta: Vec<f64> = (0..20_000)
        .map(|i| dist.quantile((i as f64 + 0.5) / 20_000.0))
        .collect();
    let mut worst = [(0.0f64, 0.0f64, 0.0f64); 2];
    let mut checked = 0;
    for (s, &k) in stations.iter().enumerate() {
        let mut reference: Vec<f64> = reference_theta.iter().map(|&th| force(th, t[k])).collect();
        reference.sort_by(f64::total_cmp);
        let n = reference.len() as f64;
        let mean = reference.iter().sum::<f64>() / n;
        let std = (reference.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt();
        for (m, field) in [&chars, &tvd].into_iter().enumerate() {
            let d = &field.densities[s];
            assert!((d.mass.total() - 1.0).abs() < 1e-6, "mass at {} m", t[k]);
            let ks = d.cdf().ks_distance(&reference);
            worst[m].1 = worst[m].1.max(ks);
            if std > 1e-4 * LOAD {
                let e = (d.statistics(&[]).std / std - 1.0).abs();
                if e > worst[m].0 {
                    worst[m] = (e, worst[m].1, t[k]);
                }
            }
        }
        if std > 1e-4 * LOAD {
            checked += 1;
        }
    }
    eprintln!(
        "load transfer with ripple, {checked} stations: characteristics worst std error {:.2} % (at {} m), worst KS {:.4}; co-moving TVD {:.2} %, KS {:.4}",
        100.0 * worst[0].0,
        worst[0].2,
        worst[0].1,
        100.0 * worst[1].0,
        worst[1].1
    );
    assert!(checked > 100);
    // The criteria: std within 5 %, KS below 0.05, at every station.
    assert!(
        worst[0].0 < 0.05,
        "characteristics std error {:?}",
        worst[0]
    );
    assert!(worst[0].1 < 0.05, "characteristics KS {:?}", worst[0]);
    Ok(())
}
