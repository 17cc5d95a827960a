//! `stochrail gdee` end to end on small files: outputs, their contract, and every bad-input case
//! (one line naming file, line and problem; exit code 2).

mod common;
use common::{decay_files, stderr, stochrail, write};

/// netcdf3's errors implement Debug only: turn them into a test failure message.
fn nc<T, E: std::fmt::Debug>(r: Result<T, E>) -> Result<T, String> {
    r.map_err(|e| format!("{e:?}"))
}

fn run_ok(args: &[&str]) {
    let out = stochrail(args);
    assert!(out.status.success(), "{:?}: {}", args, stderr(&out));
}

#[test]
fn writes_pdf_stats_manifest_and_figures() -> std::io::Result<()> {
    let dir = tempfile::tempdir()?;
    let (hist, p) = decay_files(40);
    let h = write(dir.path(), "hist.csv", &hist);
    let p = write(dir.path(), "p.csv", &p);
    let out = dir.path().join("out");
    run_ok(&[
        "gdee",
        "--method",
        "tvd-fixed",
        "--input",
        h.to_str().unwrap_or_default(),
        "--probabilities",
        p.to_str().unwrap_or_default(),
        "--out",
        out.to_str().unwrap_or_default(),
    ]);
    for f in ["pdf.nc", "stats.csv", "gdee.json", "pdf.png", "pdf.svg"] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let stats = std::fs::read_to_string(out.join("stats.csv"))?;
    let mut lines = stats.lines();
    let header = lines.next().unwrap_or_default();
    assert!(
        header.starts_with("t,mean,std,p01,p05,p50,p95,p99,mass"),
        "{header}"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .map(|v| v.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), 101, "every input row is a station by default");
    // At t = 2 the exact mean is 0.159046 (REFERENCES.md); 40 points and a coarse Δt of 0.02
    // still give it within 1 %. The coarse rows make a coarse CFL grid (45 cells), on which a
    // little mass (< 1e-4) of the smeared deltas leaks through the lower edge: it is accounted
    // for, so mass on the grid + mass through the edges = 1.
    let last = &rows[100];
    assert!((last[0] - 2.0).abs() < 1e-12);
    assert!((last[1] / 0.159046 - 1.0).abs() < 0.01, "mean {}", last[1]);
    assert!(last[8] > 1.0 - 1e-4, "mass {}", last[8]);
    assert!(
        (last[8] + last[13] + last[15] - 1.0).abs() < 1e-12,
        "mass balance {last:?}"
    );
    let png = std::fs::read(out.join("pdf.png"))?;
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    Ok(())
}

#[test]
fn pdf_netcdf_has_coordinates_and_the_density() -> Result<(), String> {
    let dir = nc(tempfile::tempdir())?;
    let (hist, p) = decay_files(10);
    let h = write(dir.path(), "hist.csv", &hist);
    let p = write(dir.path(), "p.csv", &p);
    let out = dir.path().join("out");
    run_ok(&[
        "gdee",
        "--method",
        "tvd-fixed",
        "--input",
        h.to_str().unwrap_or_default(),
        "--probabilities",
        p.to_str().unwrap_or_default(),
        "--out",
        out.to_str().unwrap_or_default(),
        "--cells",
        "150",
        "--stations",
        "11",
        "--no-plot",
    ]);
    assert!(!out.join("pdf.png").exists(), "--no-plot draws nothing");
    let mut reader = nc(netcdf3::FileReader::open(out.join("pdf.nc")))?;
    {
        let ds = reader.data_set();
        assert_eq!(ds.dim_size("station"), Some(11));
        assert_eq!(ds.dim_size("x"), Some(150));
        assert_eq!(
            ds.get_var_attr_as_string("pdf", "long_name").as_deref(),
            Some("probability density of response")
        );
    }
    let t = nc(reader.read_var_f64("t"))?;
    assert_eq!(t.len(), 11);
    assert!((t[10] - 2.0).abs() < 1e-12 && t[0] == 0.0);
    let x = nc(reader.read_var_f64("x"))?;
    let pdf = nc(reader.read_var_f64("pdf"))?;
    let dx = x[1] - x[0];
    for s in 0..11 {
        let mass: f64 = pdf[s * 150..(s + 1) * 150].iter().sum::<f64>() * dx;
        assert!((mass - 1.0).abs() < 1e-9, "station {s}: mass {mass}");
    }
    Ok(())
}

#[test]
fn netcdf_input_with_embedded_probabilities_is_accepted() -> Result<(), Box<dyn std::error::Error>>
{
    use netcdf3::{DataSet, FileWriter, Version};
    let dir = nc(tempfile::tempdir())?;
    let path = dir.path().join("hist.nc");
    let rows = 51;
    let points = 5;
    let mut ds = DataSet::new();
    nc(ds.add_fixed_dim("point", points))?;
    nc(ds.add_fixed_dim("row", rows))?;
    nc(ds.add_var_f64("t", &["row"]))?;
    nc(ds.add_var_f64("response", &["point", "row"]))?;
    nc(ds.add_var_f64("probability", &["point"]))?;
    let t: Vec<f64> = (0..rows).map(|k| k as f64 * 0.04).collect();
    let mut response = Vec::new();
    for q in 0..points {
        let th = 0.5 + (2 * q + 1) as f64 / 10.0;
        response.extend(t.iter().map(|t| (-th * t).exp()));
    }
    {
        let mut w = nc(FileWriter::create_new(&path))?;
        nc(w.set_def(&ds, Version::Classic, 0))?;
        nc(w.write_var_f64("t", &t))?;
        nc(w.write_var_f64("response", &response))?;
        nc(w.write_var_f64("probability", &[0.2; 5]))?;
        nc(w.close())?;
    }
    let out = dir.path().join("out");
    run_ok(&[
        "gdee",
        "--method",
        "tvd-fixed",
        "--input",
        path.to_str().unwrap_or_default(),
        "--out",
        out.to_str().unwrap_or_default(),
        "--no-plot",
    ]);
    let stats = nc(std::fs::read_to_string(out.join("stats.csv")))?;
    assert_eq!(stats.lines().count(), 1 + rows);
    Ok(())
}

/// Runs gdee on the given file texts and returns (exit code, stderr).
fn gdee_on(hist: &str, p: &str, extra: &[&str]) -> (Option<i32>, String) {
    let dir = tempfile::tempdir().expect("a temp dir");
    let h = write(dir.path(), "hist.csv", hist);
    let pp = write(dir.path(), "p.csv", p);
    let out = dir.path().join("out");
    let mut args = vec![
        "gdee",
        "--method",
        "tvd-fixed",
        "--input",
        h.to_str().unwrap_or_default(),
        "--probabilities",
        pp.to_str().unwrap_or_default(),
        "--out",
        out.to_str().unwrap_or_default(),
        "--no-plot",
    ];
    args.extend_from_slice(extra);
    let o = stochrail(&args);
    (o.status.code(), stderr(&o))
}

fn assert_one_line_error(code: Option<i32>, err: &str, needles: &[&str]) {
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    for n in needles {
        assert!(err.contains(n), "'{n}' not in: {err}");
    }
}

const P3: &str = "probability\n0.25\n0.25\n0.5\n";
const H3: &str = "t,a,b,c\n0,1,1,1\n1,0.9,0.8,0.7\n2,0.8,0.6,0.5\n";

#[test]
fn good_small_files_pass() {
    let (code, err) = gdee_on(H3, P3, &[]);
    assert_eq!(code, Some(0), "{err}");
}

#[test]
fn missing_file() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let out = dir.path().join("out");
    let o = stochrail(&[
        "gdee",
        "--method",
        "tvd-fixed",
        "--input",
        "/nonexistent/hist.csv",
        "--probabilities",
        "/nonexistent/p.csv",
        "--out",
        out.to_str().unwrap_or_default(),
    ]);
    assert_one_line_error(
        o.status.code(),
        &stderr(&o),
        &["/nonexistent/hist.csv", "cannot open"],
    );
}

#[test]
fn ragged_row() {
    let (code, err) = gdee_on("t,a,b,c\n0,1,1,1\n1,0.9,0.8\n2,0.8,0.6,0.5\n", P3, &[]);
    assert_one_line_error(code, &err, &["hist.csv:3", "3 fields, expected 4"]);
}

#[test]
fn nan_value() {
    let (code, err) = gdee_on("t,a,b,c\n0,1,1,1\n1,0.9,NaN,0.7\n2,0.8,0.6,0.5\n", P3, &[]);
    assert_one_line_error(code, &err, &["hist.csv:3", "column 'b'", "not finite"]);
}

#[test]
fn not_a_number() {
    let (code, err) = gdee_on("t,a,b,c\n0,1,1,1\n1,0.9,x7,0.7\n2,0.8,0.6,0.5\n", P3, &[]);
    assert_one_line_error(code, &err, &["hist.csv:3", "'x7' is not a number"]);
}

#[test]
fn non_monotone_t() {
    let (code, err) = gdee_on("t,a,b,c\n0,1,1,1\n1,0.9,0.8,0.7\n1,0.8,0.6,0.5\n", P3, &[]);
    assert_one_line_error(code, &err, &["hist.csv:4", "not greater than the previous"]);
}

#[test]
fn negative_probability() {
    let (code, err) = gdee_on(H3, "probability\n0.75\n-0.25\n0.5\n", &[]);
    assert_one_line_error(code, &err, &["p.csv:3", "negative"]);
}

#[test]
fn probabilities_not_summing_to_one_unless_normalized() {
    let (code, err) = gdee_on(H3, "probability\n0.25\n0.25\n0.25\n", &[]);
    assert_one_line_error(code, &err, &["p.csv", "sum to 0.75", "--normalize"]);
    let (code, err) = gdee_on(H3, "probability\n0.25\n0.25\n0.25\n", &["--normalize"]);
    assert_eq!(code, Some(0), "{err}");
}

#[test]
fn point_count_mismatch() {
    let (code, err) = gdee_on(H3, "probability\n0.5\n0.5\n", &[]);
    assert_one_line_error(code, &err, &["p.csv", "2 probabilities", "3 point columns"]);
}

#[test]
fn missing_probability_column() {
    let (code, err) = gdee_on(H3, "weight\n0.25\n0.25\n0.5\n", &[]);
    assert_one_line_error(code, &err, &["p.csv:1", "no column 'probability'"]);
}

#[test]
fn range_not_containing_the_initial_values() {
    let (code, err) = gdee_on(H3, P3, &["--range", "2:3"]);
    assert_one_line_error(code, &err, &["outside the response range"]);
}

/// An independent reader: Python's `scipy.io.netcdf_file` reads `pdf.nc` (skipped, with a note,
/// where Python with SciPy is not installed; the program itself never needs Python).
#[test]
fn pdf_netcdf_reads_in_python_when_available() -> std::io::Result<()> {
    let has_scipy = std::process::Command::new("python3")
        .args(["-c", "import scipy.io"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    if !has_scipy {
        eprintln!("python3 with scipy not found: independent NetCDF reader test skipped");
        return Ok(());
    }
    let dir = tempfile::tempdir()?;
    let (hist, p) = decay_files(12);
    let h = write(dir.path(), "hist.csv", &hist);
    let p = write(dir.path(), "p.csv", &p);
    let out = dir.path().join("out");
    run_ok(&[
        "gdee",
        "--method",
        "tvd-fixed",
        "--input",
        h.to_str().unwrap_or_default(),
        "--probabilities",
        p.to_str().unwrap_or_default(),
        "--out",
        out.to_str().unwrap_or_default(),
        "--cells",
        "200",
        "--no-plot",
    ]);
    let script = "import sys, numpy as np\n\
from scipy.io import netcdf_file\n\
f = netcdf_file(sys.argv[1], 'r', mmap=False)\n\
pdf = f.variables['pdf'].data; x = f.variables['x'].data; t = f.variables['t'].data\n\
assert pdf.shape == (101, 200), pdf.shape\n\
mass = pdf.sum(axis=1) * (x[1] - x[0])\n\
assert np.all(np.abs(mass - f.variables['mass'].data) < 1e-12)\n\
assert f.variables['pdf'].long_name.decode() == 'probability density of response'\n\
print('ok', t[-1], mass.min())\n";
    let o = std::process::Command::new("python3")
        .args([
            "-c",
            script,
            out.join("pdf.nc").to_str().unwrap_or_default(),
        ])
        .output()?;
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("ok 2.0"));
    Ok(())
}

/// The written results do not depend on the thread count.
#[test]
fn results_are_bitwise_equal_for_one_and_two_threads() -> std::io::Result<()> {
    let dir = tempfile::tempdir()?;
    let (hist, p) = decay_files(30);
    let h = write(dir.path(), "hist.csv", &hist);
    let p = write(dir.path(), "p.csv", &p);
    let mut files = Vec::new();
    for threads in ["1", "2"] {
        let out = dir.path().join(format!("out{threads}"));
        run_ok(&[
            "--threads",
            threads,
            "gdee",
            "--method",
            "tvd-fixed",
            "--input",
            h.to_str().unwrap_or_default(),
            "--probabilities",
            p.to_str().unwrap_or_default(),
            "--out",
            out.to_str().unwrap_or_default(),
            "--no-plot",
        ]);
        files.push((
            std::fs::read(out.join("pdf.nc"))?,
            std::fs::read(out.join("stats.csv"))?,
        ));
    }
    assert!(
        files[0] == files[1],
        "pdf.nc or stats.csv differ between 1 and 2 threads"
    );
    Ok(())
}

/// The default method, exact characteristics, reads the points' parameters from the `theta_*`
/// columns; a force that is exactly 0 for part of the points is reported as an atom.
#[test]
fn characteristics_report_the_atom_and_unit_mass() -> std::io::Result<()> {
    let dir = tempfile::tempdir()?;
    // Four points; the first two carry no load until t = 2.
    let h = write(
        dir.path(),
        "hist.csv",
        "t,a,b,c,d\n0,0,0,10,12\n1,0,0,11,13\n2,5,6,12,14\n",
    );
    let p = write(
        dir.path(),
        "p.csv",
        "index,theta_1,probability\n1,0.1,0.25\n2,0.2,0.25\n3,0.3,0.25\n4,0.4,0.25\n",
    );
    let out = dir.path().join("out");
    run_ok(&[
        "gdee",
        "--input",
        h.to_str().unwrap_or_default(),
        "--probabilities",
        p.to_str().unwrap_or_default(),
        "--out",
        out.to_str().unwrap_or_default(),
        "--no-plot",
    ]);
    let stats = std::fs::read_to_string(out.join("stats.csv"))?;
    let rows: Vec<Vec<&str>> = stats
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 3);
    for (k, r) in rows.iter().enumerate() {
        let mass: f64 = r[8].parse().unwrap_or(f64::NAN);
        assert!((mass - 1.0).abs() < 1e-12, "{stats}");
        if k < 2 {
            assert_eq!((r[9], r[10]), ("0", "0.5"), "{stats}");
        } else {
            assert_eq!((r[9], r[10]), ("", ""), "{stats}");
        }
    }
    // The fixed-grid options belong to tvd-fixed.
    let o = stochrail(&[
        "gdee",
        "--input",
        h.to_str().unwrap_or_default(),
        "--probabilities",
        p.to_str().unwrap_or_default(),
        "--out",
        out.to_str().unwrap_or_default(),
        "--cells",
        "50",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("need --method tvd-fixed"),
        "{}",
        stderr(&o)
    );
    Ok(())
}
