//! Bad `[structure]` tables in a turnout description give one clear error naming the file and
//! the field (DESIGN.md: never a panic, never a silently wrong model).

use std::path::{Path, PathBuf};

use stochrail_track::structure::{StructureOptions, turnout_structure};
use stochrail_track::{Turnout, TurnoutSettings, TurnoutSource};

fn data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/turnouts/cn18-07009")
}

/// The built-in turnout copied to a temporary folder with `from` replaced by `to` in its
/// description; the error of loading it and building its structure.
fn error_with(from: &str, to: &str) -> String {
    let dir = tempfile::tempdir().expect("temp dir");
    for entry in std::fs::read_dir(data()).expect("data folder") {
        let path = entry.expect("entry").path();
        std::fs::copy(&path, dir.path().join(path.file_name().expect("name"))).expect("copy");
    }
    let toml = dir.path().join("turnout.toml");
    let text = std::fs::read_to_string(&toml).expect("read");
    assert!(text.contains(from), "the description has no `{from}`");
    std::fs::write(&toml, text.replacen(from, to, 1)).expect("write");
    let loaded = Turnout::load(
        &TurnoutSource::File(toml.clone()),
        TurnoutSettings::default(),
    );
    let message = match loaded {
        Err(e) => e.to_string(),
        Ok(t) => match turnout_structure(&t, &StructureOptions::default()) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("`{to}` was accepted"),
        },
    };
    assert!(
        message.contains("turnout.toml"),
        "the error names the file: {message}"
    );
    message
}

#[test]
fn element_length_not_dividing_the_sleeper_spacing() {
    let m = error_with("element_length_m = 0.3", "element_length_m = 0.25");
    assert!(
        m.contains("element_length_m") && m.contains("divide"),
        "{m}"
    );
}

#[test]
fn negative_pad_stiffness() {
    let m = error_with(
        "rail_pad_vertical_n_m = 275.0e6",
        "rail_pad_vertical_n_m = -1.0",
    );
    assert!(
        m.contains("supports.turnout") && m.contains("rail_pad_vertical_n_m"),
        "{m}"
    );
}

#[test]
fn link_to_an_unknown_rail() {
    let m = error_with(
        "lines = [\"R1\", \"R2\"], from_m = 6.6",
        "lines = [\"R1\", \"R9\"], from_m = 6.6",
    );
    assert!(m.contains("links[1]") && m.contains("R9"), "{m}");
}

#[test]
fn unknown_key_with_its_line() {
    let m = error_with("plate_mass_kg = 12.0", "plate_mass = 12.0");
    assert!(m.contains("plate_mass"), "{m}");
    assert!(m.contains("turnout.toml:"), "with a line number: {m}");
}

#[test]
fn unknown_support_kind() {
    let m = error_with("support = \"turnout\" }", "support = \"slab\" }");
    assert!(m.contains("zones[1].support") && m.contains("slab"), "{m}");
}

#[test]
fn sleepers_outside_every_zone() {
    let m = error_with(
        "{ from_m = -1.0e6, to_m = 1.0e6, support = \"plain\" },",
        "",
    );
    assert!(m.contains("no [[structure.zones]] row"), "{m}");
}

#[test]
fn negative_rail_pad_override() {
    let m = error_with(
        "vertical_n_m = 1.0e9, lateral_n_m = 0.0 }",
        "vertical_n_m = -5.0, lateral_n_m = 0.0 }",
    );
    assert!(
        m.contains("rail_pads[0]") && m.contains("slide plates"),
        "{m}"
    );
}

#[test]
fn an_unrestrained_rail_is_refused_by_the_cholesky_of_k() {
    // Plain track without lateral fastening: the rails' lateral DOFs are free, K is singular.
    let options = StructureOptions {
        range_m: Some((0.0, 6.0)),
        fmax_hz: Some(500.0),
        ..Default::default()
    };
    let mut file = stochrail_track::structure::plain_structure_file(&options).expect("file");
    if let Some(p) = file.supports.get_mut("plain") {
        p.rail_pad_lateral_n_m = 0.0;
    }
    let s = stochrail_track::structure::plain_structure_of(&file, [0.753, -0.753]).expect("builds");
    let e =
        stochrail_track::structure::modal::ModalModel::compute(s, 500.0, &|_| 0.02, String::new())
            .expect_err("singular");
    let m = e.to_string();
    assert!(
        m.contains("not positive definite") && m.contains("left"),
        "{m}"
    );
}
