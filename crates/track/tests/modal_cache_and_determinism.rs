//! The modal model does not depend on the caller's thread count (fixed parallelism), is cached on
//! disk under a hash of its inputs (a changed input is a different key; a damaged file is
//! recomputed), and reads back bit for bit.

use stochrail_track::structure::modal::ModalModel;
use stochrail_track::structure::{StructureOptions, modal_hash, obtain_modes, plain_structure};

const AXES: [f64; 2] = [0.753, -0.753];

fn options(fmax: f64) -> StructureOptions {
    StructureOptions {
        fmax_hz: Some(fmax),
        range_m: Some((0.0, 9.0)),
        ..Default::default()
    }
}

fn compute_in_pool(threads: usize) -> ModalModel {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool");
    pool.install(|| {
        let (file, s) = plain_structure(&options(1500.0), AXES).expect("builds");
        obtain_modes(s, &file, None).expect("modes")
    })
}

#[test]
fn modes_are_bitwise_identical_for_one_and_two_threads() {
    let (a, b) = (compute_in_pool(1), compute_in_pool(2));
    assert_eq!(a.modes(), b.modes());
    for (ca, cb) in a.components.iter().zip(&b.components) {
        assert!(
            ca.frequencies
                .iter()
                .zip(&cb.frequencies)
                .all(|(x, y)| x.to_bits() == y.to_bits())
        );
        assert!(
            ca.shapes
                .iter()
                .zip(&cb.shapes)
                .all(|(x, y)| x.to_bits() == y.to_bits())
        );
    }
}

#[test]
fn cache_reads_back_exactly_and_keys_on_the_inputs() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (file, s) = plain_structure(&options(1500.0), AXES).expect("builds");
    let first = obtain_modes(s.clone(), &file, Some(dir.path())).expect("computed");
    assert!(first.seconds > 0.0);
    let files: Vec<_> = std::fs::read_dir(dir.path())
        .expect("listing")
        .map(|e| e.expect("entry").path())
        .collect();
    assert_eq!(files.len(), 1, "{files:?}");
    let second = obtain_modes(s.clone(), &file, Some(dir.path())).expect("read");
    assert_eq!(second.seconds, 0.0, "read from the cache");
    assert_eq!(first.hash, second.hash);
    assert_eq!(first.components, second.components);
    // Another cut-off, another stiffness: other keys.
    let (file2, s2) = plain_structure(&options(1200.0), AXES).expect("builds");
    assert_ne!(modal_hash(&s2, &file2), first.hash);
    let mut stiffer = file.clone();
    if let Some(p) = stiffer.supports.get_mut("plain") {
        p.rail_pad_vertical_n_m *= 1.01;
    }
    let s3 = stochrail_track::structure::plain_structure_of(&stiffer, AXES).expect("builds");
    assert_ne!(modal_hash(&s3, &stiffer), first.hash);
    // A damaged file is recomputed, not trusted.
    std::fs::write(&files[0], b"STOCHRAIL-MODES1 garbage").expect("write");
    let third = obtain_modes(s, &file, Some(dir.path())).expect("recomputed");
    assert!(third.seconds > 0.0);
    assert_eq!(third.components, first.components);
}
