//! `stochrail track modes|receptance|stiffness` and `simulate --track flexible` end to end (reduced
//! models: short plain track, low cut-off), and their bad input.

mod common;
use common::{path, stderr, stdout, stochrail};

type TestResult = Result<(), Box<dyn std::error::Error>>;

#[test]
fn track_modes_lists_ascending_frequencies_and_plots_shapes() -> TestResult {
    let dir = tempfile::tempdir()?;
    let run = stochrail(&[
        "track",
        "modes",
        "--length",
        "6",
        "--fmax",
        "800",
        "--no-cache",
        "--plot",
        "--mode",
        "1",
        "--mode",
        "3",
        "--out",
        path(dir.path()),
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
    let text = stdout(&run);
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("mode,frequency_hz"));
    let f: Vec<f64> = lines
        .map(|l| {
            l.split(',')
                .nth(1)
                .and_then(|v| v.parse().ok())
                .unwrap_or(f64::NAN)
        })
        .collect();
    assert!(f.len() > 10);
    assert!(f.windows(2).all(|w| w[0] <= w[1]), "ascending");
    assert!(f.iter().all(|&x| x > 0.0 && x <= 800.0 * (1.0 + 1e-9)));
    for file in ["mode_1.png", "mode_1.svg", "mode_3.png"] {
        assert!(dir.path().join(file).exists(), "{file}");
    }
    assert!(stderr(&run).contains("residual"), "{}", stderr(&run));
    Ok(())
}

#[test]
fn track_receptance_writes_magnitude_and_phase_and_uses_the_cache() -> TestResult {
    let dir = tempfile::tempdir()?;
    let cache = dir.path().join("cache");
    let args = |at: &str| {
        vec![
            "track".to_string(),
            "receptance".into(),
            "--length".into(),
            "12".into(),
            "--at".into(),
            at.into(),
            "--rail".into(),
            "left".into(),
            "--dir".into(),
            "vertical".into(),
            "--fmin".into(),
            "50".into(),
            "--fmax".into(),
            "600".into(),
            "--df".into(),
            "5".into(),
            "--cutoff".into(),
            "1500".into(),
            "--cache".into(),
            cache.display().to_string(),
        ]
    };
    let a: Vec<String> = args("6.3");
    let first = stochrail(&a.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(first.status.success(), "{}", stderr(&first));
    assert!(stderr(&first).contains("computed"));
    let b: Vec<String> = args("6.0");
    let second = stochrail(&b.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(second.status.success(), "{}", stderr(&second));
    assert!(
        stderr(&second).contains("read from the cache"),
        "{}",
        stderr(&second)
    );
    let text = stdout(&first);
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("frequency_hz,magnitude_m_per_n,phase_rad")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').filter_map(|v| v.parse().ok()).collect())
        .collect();
    assert_eq!(rows.len(), 111);
    // Well below the track resonance the rail follows the static flexibility: ≈ 1/(72 MN/m)
    // above a sleeper-ish point, with a phase near 0; all magnitudes positive and finite.
    assert!(
        rows.iter()
            .all(|r| r.len() == 3 && r[1] > 0.0 && r[1].is_finite())
    );
    assert!(
        rows[0][1] > 0.5 / 72e6 && rows[0][1] < 3.0 / 72e6,
        "{:?}",
        rows[0]
    );
    assert!(rows[0][2].abs() < 0.3);
    Ok(())
}

#[test]
fn track_stiffness_of_the_turnout_reports_its_variation() -> TestResult {
    let dir = tempfile::tempdir()?;
    let run = stochrail(&[
        "track",
        "stiffness",
        "--turnout",
        "cn18-07009",
        "--plot",
        "--out",
        path(dir.path()),
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
    let text = stdout(&run);
    assert!(text.starts_with("x_m,rail,side,vertical_n_per_m,lateral_n_per_m"));
    // Plain approach track: the Winkler value of REFERENCES.md (71.7 MN/m) within 10 %.
    let plain: Vec<f64> = text
        .lines()
        .skip(1)
        .filter(|l| l.starts_with("-30.000,L1,"))
        .filter_map(|l| l.split(',').nth(3).and_then(|v| v.parse().ok()))
        .collect();
    assert_eq!(plain.len(), 1);
    assert!((plain[0] / 71.7e6 - 1.0).abs() < 0.1, "{}", plain[0]);
    assert!(stderr(&run).contains("max/min"));
    assert!(dir.path().join("stiffness_vertical.png").exists());
    assert!(dir.path().join("stiffness_lateral.svg").exists());
    Ok(())
}

#[test]
fn simulate_on_flexible_plain_track_records_the_modal_model() -> TestResult {
    let dir = tempfile::tempdir()?;
    let out = dir.path().join("run");
    let run = stochrail(&[
        "simulate",
        "--track",
        "flexible",
        "--length",
        "3",
        "--fmax",
        "600",
        "--no-cache",
        "--out",
        path(&out),
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json"))?)?;
    let model = &manifest["inputs"]["track_model"];
    assert_eq!(model["hash"].as_str().map(str::len), Some(64));
    assert!(model["modes"].as_u64().unwrap_or(0) > 50);
    assert_eq!(model["fmax_hz"].as_f64(), Some(600.0));
    assert_eq!(manifest["outcome"]["completed"], true);
    Ok(())
}

#[test]
fn bad_track_options_are_refused_with_the_option_named() {
    for (args, expected) in [
        (
            vec![
                "track",
                "modes",
                "--length",
                "6",
                "--element",
                "0.25",
                "--no-cache",
            ],
            "element_length_m",
        ),
        (
            vec![
                "track",
                "modes",
                "--length",
                "6",
                "--fmax",
                "0",
                "--no-cache",
            ],
            "cut-off",
        ),
        (
            vec![
                "track",
                "receptance",
                "--length",
                "6",
                "--at",
                "3",
                "--rail",
                "middle",
                "--no-cache",
            ],
            "--rail middle",
        ),
        (
            vec![
                "track",
                "receptance",
                "--length",
                "6",
                "--at",
                "30",
                "--rail",
                "left",
                "--no-cache",
                "--fmax",
                "300",
            ],
            "--at 30",
        ),
        (
            vec![
                "simulate",
                "--track",
                "flexible",
                "--length",
                "3",
                "--modal-damping",
                "1.5",
                "--out",
                "/tmp/stochrail-never-written",
            ],
            "--modal-damping",
        ),
    ] {
        let run = stochrail(&args);
        assert!(!run.status.success(), "{args:?} accepted");
        assert!(
            stderr(&run).contains(expected),
            "{args:?}: {}",
            stderr(&run)
        );
    }
}
