//! Benchmarks of the GDEE solvers on one core.
//!
//! The case of issue 2: 100 points × 60 000 rows of a signal shaped like a vertical wheel force
//! (static level, impulsive peaks, 0 where the wheel leaves the rail) along a 69 m turnout, with all
//! 6901 stations of that mileage at 1 cm. Run with `cargo bench -p stochrail-pdem --bench gdee`.

use std::sync::OnceLock;

use divan::Bencher;
use stochrail_pdem::cases::{ExponentialDecay, wheel_force_like};
use stochrail_pdem::{
    GdeeSettings, Grid, Histories, Limiter, UpdateRegion, default_cells, default_range,
    evenly_spaced_stations, kernel_density, solve_gdee,
};

fn main() {
    divan::main();
}

struct Case {
    histories: Histories,
    probability: Vec<f64>,
    grid: Grid,
    stations: Vec<usize>,
}

fn wheel_force_case() -> &'static Case {
    static CASE: OnceLock<Case> = OnceLock::new();
    CASE.get_or_init(|| {
        let histories = wheel_force_like(100, 60_000).expect("valid synthetic histories");
        let stations = evenly_spaced_stations(histories.rows(), 6901);
        let (lo, hi) = default_range(&histories);
        let choice = default_cells(&histories, &stations, lo, hi, 0.95);
        eprintln!(
            "wheel-force case: {} cells (dx_cfl {:.1} N, dx_spacing {:.1} N)",
            choice.cells, choice.dx_cfl, choice.dx_spacing
        );
        Case {
            probability: vec![0.01; 100],
            grid: Grid::new(lo, hi, choice.cells).expect("valid grid"),
            histories,
            stations,
        }
    })
}

fn one_core<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a one-thread pool")
        .install(f)
}

/// The default solver: moving window, per-point sub-cycling, superbee.
#[divan::bench(sample_count = 10, sample_size = 1)]
fn wheel_force_100_points_60000_rows(bencher: Bencher) {
    let case = wheel_force_case();
    bencher.bench(|| {
        one_core(|| {
            solve_gdee(
                &case.histories,
                &case.probability,
                &case.grid,
                &case.stations,
                &GdeeSettings::default(),
            )
            .expect("solves")
        })
    });
}

/// The straightforward full-grid update of the same case: the same per-point sub-steps, but every
/// cell of the grid updated.
#[divan::bench(sample_count = 3, sample_size = 1)]
fn wheel_force_full_grid_same_substeps(bencher: Bencher) {
    let case = wheel_force_case();
    let settings = GdeeSettings {
        update: UpdateRegion::FullGrid,
        ..GdeeSettings::default()
    };
    bencher.bench(|| {
        one_core(|| {
            solve_gdee(
                &case.histories,
                &case.probability,
                &case.grid,
                &case.stations,
                &settings,
            )
            .expect("solves")
        })
    });
}

/// The published scheme on the same case: every cell, every point, one global step.
#[divan::bench(sample_count = 1, sample_size = 1)]
fn wheel_force_published_full_grid(bencher: Bencher) {
    let case = wheel_force_case();
    bencher.bench(|| {
        one_core(|| {
            let d = solve_gdee(
                &case.histories,
                &case.probability,
                &case.grid,
                &case.stations,
                &GdeeSettings::published_full_grid(Limiter::Superbee),
            )
            .expect("solves");
            eprintln!("published full grid: {:?}", d.statistics);
            d
        })
    });
}

/// The kernel estimator on the same case.
#[divan::bench(sample_count = 10, sample_size = 1)]
fn wheel_force_kernel(bencher: Bencher) {
    let case = wheel_force_case();
    bencher.bench(|| {
        one_core(|| {
            kernel_density(
                &case.histories,
                &case.probability,
                &case.grid,
                &case.stations,
                Default::default(),
            )
            .expect("solves")
        })
    });
}

/// The decay case of REFERENCES.md with 100 points and 1000 rows.
#[divan::bench]
fn exponential_decay_100_points(bencher: Bencher) {
    let case = ExponentialDecay::REFERENCE;
    let (thetas, probs) = case.midpoint_rates(100);
    let h = case.histories(&thetas, 2.0, 1000).expect("valid histories");
    let grid = Grid::new(-0.1, 1.1, 360).expect("valid grid");
    let stations = evenly_spaced_stations(h.rows(), h.rows());
    bencher.bench(|| {
        one_core(|| {
            solve_gdee(&h, &probs, &grid, &stations, &GdeeSettings::default()).expect("solves")
        })
    });
}

/// The study's default method on one response of the seed study's size: 100 points × 15 001 rows
/// (150 m at 1 cm) of the synthetic wheel force, 3001 stations (5 cm). The seed study evolves 8
/// such responses.
#[divan::bench(sample_count = 10, sample_size = 1)]
fn seed_response_characteristics(bencher: Bencher) {
    let (h, stations, p, theta) = seed_response_case();
    let (h, stations, p, theta) = (h, stations.as_slice(), p.as_slice(), theta.as_slice());
    bencher.bench(|| {
        one_core(|| {
            stochrail_pdem::characteristics_density(
                h,
                p,
                stochrail_pdem::PointParameters {
                    dimension: 1,
                    values: theta,
                },
                stations,
                &stochrail_pdem::CharacteristicsSettings::default(),
            )
            .expect("solves")
        })
    });
}

/// The co-moving TVD on the same response.
#[divan::bench(sample_count = 10, sample_size = 1)]
fn seed_response_tvd_in_the_cloud_frame(bencher: Bencher) {
    let (h, stations, p, _) = seed_response_case();
    let (stations, p) = (stations.as_slice(), p.as_slice());
    bencher.bench(|| {
        one_core(|| {
            stochrail_pdem::solve_gdee_comoving(
                h,
                p,
                stations,
                &stochrail_pdem::TvdSettings::default(),
            )
            .expect("solves")
        })
    });
}

type SeedCase = (Histories, Vec<usize>, Vec<f64>, Vec<f64>);

fn seed_response_case() -> &'static SeedCase {
    static CASE: OnceLock<SeedCase> = OnceLock::new();
    CASE.get_or_init(|| {
        let h = wheel_force_like(100, 15_001).expect("valid synthetic histories");
        let stations: Vec<usize> = (0..h.rows()).step_by(5).collect();
        let theta = (0..100).map(|q| q as f64 / 99.0).collect();
        (h, stations, vec![0.01; 100], theta)
    })
}
