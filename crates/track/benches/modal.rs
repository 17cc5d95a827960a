//! The modal reduction of the whole 07(009) turnout model (both sides, cut-off 2000 Hz), and the
//! plain-track model of 60 m. Run: `cargo bench -p stochrail-track --bench modal`.

use stochrail_track::Turnout;
use stochrail_track::structure::modal::ModalModel;
use stochrail_track::structure::{StructureOptions, plain_structure, turnout_structure};

fn main() {
    divan::main();
}

#[divan::bench(sample_count = 1, sample_size = 1)]
fn whole_turnout(bencher: divan::Bencher) {
    let turnout = Turnout::builtin("cn18-07009")
        .and_then(Result::ok)
        .unwrap_or_else(|| panic!("built-in turnout"));
    let (file, s) =
        turnout_structure(&turnout, &StructureOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    bencher.bench_local(|| {
        let m = ModalModel::compute(
            s.clone(),
            file.fmax_hz,
            &|f| file.damping_at(f),
            String::new(),
        )
        .unwrap_or_else(|e| panic!("{e}"));
        eprintln!(
            "turnout: {} DOFs, {} modes, residual ≤ {:.1e}",
            s.dofs,
            m.modes(),
            m.components
                .iter()
                .map(|c| c.residual_max)
                .fold(0.0, f64::max)
        );
        m
    });
}

#[divan::bench(sample_count = 3, sample_size = 1)]
fn plain_track_60m(bencher: divan::Bencher) {
    let (file, s) = plain_structure(&StructureOptions::default(), [0.753, -0.753])
        .unwrap_or_else(|e| panic!("{e}"));
    bencher.bench_local(|| {
        ModalModel::compute(
            s.clone(),
            file.fmax_hz,
            &|f| file.damping_at(f),
            String::new(),
        )
        .unwrap_or_else(|e| panic!("{e}"))
    });
}
