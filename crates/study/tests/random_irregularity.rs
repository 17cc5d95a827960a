//! A random irregularity field in a study (issue 18, stage 2): the `[irregularity]` section and
//! its `irregularity_theta_*` entries are checked with clear errors, each sample's θ gives its own
//! rail irregularities (faded in from ideal track), and a small study with the field and the inside
//! distance runs end to end and spreads the lateral response.

#![allow(clippy::unwrap_used)]

use stochrail_study::random_irregularity::RandomIrregularity;
use stochrail_study::{RunOptions, StudyFile, StudySource, run_study};

const THETAS: &str = r#"
[[random]]
parameter = "irregularity_theta_1"
distribution = "uniform"
lower = 0.0
upper = 1.0
[[random]]
parameter = "irregularity_theta_2"
distribution = "uniform"
lower = 0.0
upper = 1.0
"#;

fn study(irregularity: &str, randoms: &str) -> Result<StudyFile, String> {
    let text = format!(
        r#"
name = "random-field"
[run]
track = "rigid"
speed_kmh = 300.0
length_m = 20.0
contact = "hertz"
{irregularity}
[[random]]
parameter = "inside_distance_m"
distribution = "uniform"
lower = 1.350
upper = 1.356
{randoms}
[points]
count = 25
[responses]
names = ["ws1_y", "ws1_left_q"]
"#
    );
    StudyFile::parse(&StudySource::text("irr.toml", &text)).map_err(|e| e.one_line())
}

const SECTION: &str = "[irregularity]\nspectrum = \"german-high\"\n";

#[test]
fn the_section_and_its_variables_are_checked() {
    let cases = [
        (
            "",
            THETAS,
            "random[1] (irregularity_theta_1): needs an [irregularity] section",
        ),
        (
            SECTION,
            "",
            "expected [[random]] entries irregularity_theta_1 and _2 (or _1 to _4), found 0",
        ),
        (
            SECTION,
            &THETAS.replace("irregularity_theta_1", "irregularity_theta_3"),
            "not numbered from 1",
        ),
        (
            SECTION,
            &THETAS.replacen("upper = 1.0", "upper = 0.5", 1),
            "expected distribution = \"uniform\", lower = 0.0, upper = 1.0",
        ),
        (
            "[irregularity]\nspectrum = \"german-medium\"\n",
            THETAS,
            "irregularity: spectrum: unknown spectrum 'german-medium'",
        ),
        (
            "[irregularity]\nspectrum = \"tbt3352\"\nband_m = [1.0, 120.0]\n",
            THETAS,
            "outside the wavelengths 2–200 m",
        ),
        (
            "[irregularity]\nspectrum = \"german-low\"\ntaper_m = -1.0\n",
            THETAS,
            "taper_m = -1",
        ),
    ];
    for (section, randoms, want) in cases {
        let e = study(section, randoms).unwrap_err();
        assert!(e.starts_with("irr.toml"), "{e}");
        assert!(e.contains(want), "'{e}' does not say '{want}'");
    }
    let ok = study(SECTION, THETAS).unwrap();
    assert!(RandomIrregularity::from_study(&ok).unwrap().is_some());
    // A study without the section keeps its serialisation (and so its hash).
    let plain = study("", "").unwrap();
    assert!(!toml::to_string(&plain).unwrap().contains("irregularity"));
}

/// The field's harmonics must fit the lattice (8 coefficients per term, and room for the inside
/// distance's low multiples): a 5-point set carries none and is refused with the count it needs.
#[test]
fn a_point_set_too_small_for_the_field_is_refused_with_the_count_it_needs() {
    let text = study(SECTION, THETAS).unwrap();
    let mut small = text.clone();
    small.points.count = 5;
    let e = RandomIrregularity::from_study(&small).unwrap_err();
    assert!(
        e.contains("a 5-point set carries no spectral term exactly"),
        "{e}"
    );
    assert!(e.contains("use at least 17 points"), "{e}");
    let mut many = text;
    many.irregularity.as_mut().unwrap().terms = Some(3);
    let e = RandomIrregularity::from_study(&many).unwrap_err();
    assert!(
        e.contains("3 spectral terms on a 25-point set: it carries at most 2 per component"),
        "{e}"
    );
}

/// GLP points of a non-uniform parameter carry its density as their probabilities, which breaks
/// the field's exactness on the lattice: refused with the remedy; inverse-CDF points are accepted.
#[test]
fn glp_points_with_a_normal_inside_distance_are_refused_and_inverse_cdf_accepted() {
    let mut s = study(SECTION, THETAS).unwrap();
    s.random[0].distribution = stochrail_study::choices::DistributionKind::TruncatedNormal;
    s.random[0].mean = Some(1.353);
    s.random[0].std = Some(0.001);
    let e = RandomIrregularity::from_study(&s).unwrap_err();
    assert!(
        e.contains("random[0] (inside_distance_m): a truncated_normal parameter gives GLP points unequal probabilities"),
        "{e}"
    );
    assert!(e.contains("method = \"inverse-cdf\""), "{e}");
    s.points.method = stochrail_pdem::PointMethod::InverseCdf;
    assert!(RandomIrregularity::from_study(&s).unwrap().is_some());
}

/// `--points` would build the point set on another lattice than the field's harmonics are chosen
/// for: refused before any sample runs.
#[test]
fn a_points_override_on_a_study_with_the_field_is_refused_before_work() {
    let dir = tempfile::tempdir().unwrap();
    let s = study(SECTION, THETAS).unwrap();
    let e = run_study(
        &s,
        &RunOptions {
            out: dir.path().join("out"),
            sampling: stochrail_study::Sampling::Pdem { points: Some(10) },
            ..RunOptions::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("10 points: the random irregularity field's harmonics are chosen for the lattice of [points] count = 25"), "{e}");
    assert!(!dir.path().join("out").exists());
}

#[test]
fn each_sample_gets_its_own_irregularities_faded_in_from_ideal_track() {
    let s = study(SECTION, THETAS).unwrap();
    let field = RandomIrregularity::from_study(&s).unwrap().unwrap();
    use stochrail_contact::Side;
    let a = field.irregularities(&[1.353, 0.2, 0.7]).unwrap();
    let b = field.irregularities(&[1.353, 0.2, 0.7]).unwrap();
    let c = field.irregularities(&[1.353, 0.6, 0.1]).unwrap();
    assert_eq!(a, b);
    assert_ne!(a, c);
    // Zero at the start of the run (wheelset 1 at start_m = 0), irregular inside it.
    assert!(a.at(Side::Left, 1e-9).vertical.abs() < 1e-9);
    let inside = a.at(Side::Left, 15.0);
    assert!(inside.vertical != 0.0 && inside.vertical.abs() < 0.05);
}

#[test]
fn a_study_with_the_field_and_the_inside_distance_runs_and_spreads_the_response() {
    let dir = tempfile::tempdir().unwrap();
    let s = study(SECTION, THETAS).unwrap();
    let outcome = run_study(
        &s,
        &RunOptions {
            out: dir.path().join("out"),
            threads: Some(1),
            ..RunOptions::default()
        },
    )
    .unwrap();
    assert_eq!(outcome.finished, outcome.planned);
    let results = outcome.results.unwrap();
    let y = &results.results.responses[0];
    assert_eq!(y.name, "ws1_y");
    // Every sample runs on other irregularities and the wheelset follows their alignment (σ ≈ 3 mm
    // for German high disturbance): its lateral displacement differs between samples by
    // millimetres (6.8 mm measured), where the inside distance alone on ideal track keeps it
    // centred. 1 mm is asserted.
    eprintln!(
        "ws1_y: largest range over the samples {:?}, largest std {:?}",
        y.max_range, y.max_std
    );
    assert!(y.max_range.0 > 1e-3, "ws1_y range {:?}", y.max_range);
}

/// Every example study with a random irregularity field parses and builds its field, with the
/// number of terms its lattice carries (`studies/README.md` lists them).
#[test]
fn every_irregularity_example_study_parses_and_builds_its_field() {
    for (file, random, terms) in [
        ("irregularity_plain.toml", 3, 36),
        // Flexible No.18, the field and the seed's inside distance on inverse-CDF points.
        ("irregularity_turnout.toml", 3, 36),
        ("irregularity_turnout_field.toml", 2, 37),
        ("verification_irregularity_plain.toml", 3, 36),
        ("verification_irregularity_plain_flexible.toml", 3, 36),
    ] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../studies")
            .join(file);
        let s = StudyFile::parse(&StudySource::file(&path).unwrap())
            .map_err(|e| e.one_line())
            .unwrap();
        assert_eq!(s.random.len(), random, "{file}");
        let field = RandomIrregularity::from_study(&s).unwrap().unwrap();
        assert_eq!(field.terms(), terms, "{file}");
    }
}
