//! Shared helpers of the command-line tests: run the binary, write small input files.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `stochrail` with `args` and returns its output.
pub fn stochrail(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_stochrail"))
        .args(args)
        .output()
        .expect("the stochrail binary runs")
}

/// Standard error as text.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Standard output as text.
pub fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// A path as a command-line argument.
pub fn path(p: &Path) -> &str {
    p.to_str().unwrap_or_default()
}

/// Writes `text` to `dir/name` and returns the path.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("writes a test file");
    p
}

/// Histories of X = e^{−θt} for `n` midpoint rates in [0.5, 1.5] on t = 0, 0.02, …, 2 (101 rows),
/// and the matching equal probabilities, as CSV texts.
pub fn decay_files(n: usize) -> (String, String) {
    let thetas: Vec<f64> = (0..n)
        .map(|m| 0.5 + (2 * m + 1) as f64 / (2 * n) as f64)
        .collect();
    let mut hist = String::from("t");
    for q in 1..=n {
        hist.push_str(&format!(",p{q}"));
    }
    hist.push('\n');
    for k in 0..=100 {
        let t = 0.02 * k as f64;
        hist.push_str(&format!("{t}"));
        for th in &thetas {
            hist.push_str(&format!(",{}", (-th * t).exp()));
        }
        hist.push('\n');
    }
    let mut p = String::from("index,probability\n");
    for q in 1..=n {
        p.push_str(&format!("{q},{}\n", 1.0 / n as f64));
    }
    (hist, p)
}
