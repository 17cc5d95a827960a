//! The Timoshenko element against closed forms (REFERENCES.md, track): the one-element cantilever
//! is exact; the simply supported CHN60 span of 0.6 m converges to the exact Timoshenko frequency
//! (1126.7 Hz; Euler–Bernoulli 1439.3 Hz) under mesh refinement.

use faer::{Mat, Side};
use stochrail_track::structure::timoshenko::BendingElement;

const E: f64 = 2.059e11;
const G: f64 = 7.9e10;
const RHO: f64 = 7860.0;
const A: f64 = 7.745e-3;
const I: f64 = 3.217e-5;
const KAPPA: f64 = 0.5329;

fn chn60(length: f64) -> BendingElement {
    BendingElement {
        length,
        bending_stiffness: E * I,
        shear_stiffness: KAPPA * G * A,
        mass_per_length: RHO * A,
        rotary_inertia_per_length: RHO * I,
    }
}

/// Exact bending-branch frequency (Hz) of mode n of a simply supported Timoshenko beam of span L:
/// (ρ²I/(κG)) ω⁴ − [ρA + ρI k²(1 + E/(κG))] ω² + EI k⁴ = 0, lower root.
fn exact_timoshenko(n: usize, span: f64) -> f64 {
    let k = n as f64 * std::f64::consts::PI / span;
    let a = RHO * RHO * I / (KAPPA * G);
    let b = -(RHO * A + RHO * I * k * k * (1.0 + E / (KAPPA * G)));
    let c = E * I * k.powi(4);
    let w2 = (-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
    w2.sqrt() / (2.0 * std::f64::consts::PI)
}

/// The lowest frequencies (Hz) of a simply supported span of `elements` elements.
fn fe_simply_supported(elements: usize, span: f64) -> Vec<f64> {
    let el = chn60(span / elements as f64);
    let (ke, me) = (el.stiffness(), el.mass());
    let n = 2 * (elements + 1);
    let mut k = vec![vec![0.0; n]; n];
    let mut m = vec![vec![0.0; n]; n];
    for e in 0..elements {
        for i in 0..4 {
            for j in 0..4 {
                k[2 * e + i][2 * e + j] += ke[i][j];
                m[2 * e + i][2 * e + j] += me[i][j];
            }
        }
    }
    // w = 0 at both ends (DOF 0 and 2·elements); rotations free.
    let keep: Vec<usize> = (0..n).filter(|&d| d != 0 && d != 2 * elements).collect();
    let nk = keep.len();
    let km = Mat::<f64>::from_fn(nk, nk, |i, j| k[keep[i]][keep[j]]);
    let mm = Mat::<f64>::from_fn(nk, nk, |i, j| m[keep[i]][keep[j]]);
    // Inverse formulation: K = L Lᵀ, eigenvalues of L⁻¹ M L⁻ᵀ are 1/ω².
    let llt = km.llt(Side::Lower).expect("K positive definite");
    let l = llt.L().to_owned();
    let linv = {
        let mut id = Mat::<f64>::identity(nk, nk);
        faer::linalg::triangular_solve::solve_lower_triangular_in_place(
            l.as_ref(),
            id.as_mut(),
            faer::Par::Seq,
        );
        id
    };
    let a = &linv * &mm * linv.transpose();
    let eig = a.self_adjoint_eigen(Side::Lower).expect("eigen");
    let s = eig.S();
    let mut f: Vec<f64> = (0..nk)
        .map(|i| 1.0 / s[i].sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

#[test]
fn one_element_cantilever_tip_deflection_is_exact() {
    // Clamped at node 1, tip load P at node 2: solve the 2×2 system of [w2, θ2].
    for length in [0.05, 0.3, 0.6, 2.0] {
        let el = chn60(length);
        let k = el.stiffness();
        let (a, b, c) = (k[2][2], k[2][3], k[3][3]);
        let p = 1.0e4;
        let det = a * c - b * b;
        let w = c * p / det;
        let exact = p * length.powi(3) / (3.0 * E * I) + p * length / (KAPPA * G * A);
        // Exact up to rounding: the element's shape functions solve the cantilever.
        assert!(
            ((w - exact) / exact).abs() < 1e-12,
            "L = {length}: {w} vs {exact}"
        );
    }
}

#[test]
fn reference_values_of_references_md() {
    // REFERENCES.md: 1126.7 Hz (Timoshenko), 1439.3 Hz (Euler–Bernoulli), span 0.6 m.
    assert!((exact_timoshenko(1, 0.6) - 1126.7).abs() < 0.1);
    let eb = (std::f64::consts::PI / 0.6).powi(2) * (E * I / (RHO * A)).sqrt()
        / (2.0 * std::f64::consts::PI);
    assert!((eb - 1439.3).abs() < 0.1);
}

#[test]
fn simply_supported_frequencies_converge_under_mesh_refinement() {
    let span = 0.6;
    let mut previous = f64::INFINITY;
    for elements in [1, 2, 4, 8, 16] {
        let f = fe_simply_supported(elements, span);
        let error = (f[0] - exact_timoshenko(1, span)).abs() / exact_timoshenko(1, span);
        // Consistent-mass elements converge from above; the error must fall at every refinement.
        assert!(f[0] > exact_timoshenko(1, span) * (1.0 - 1e-9));
        assert!(error < previous, "{elements} elements: error {error}");
        previous = error;
        if elements == 2 {
            // The seed's 0.3 m mesh: within 4 % (DESIGN.md: ≈ 3.5 % high near the pinned–pinned
            // frequency).
            assert!(error < 0.04, "two elements: {error}");
        }
        if elements == 16 {
            assert!(error < 1e-3, "16 elements: {error}");
        }
        if elements >= 4 {
            // Second-order convergence (at fine meshes the shear parameter Φ = 12EI/(κGAL²)
            // grows like 1/L² and the element behaves like a linear-shear one).
            let coarse =
                fe_simply_supported(elements / 2, span)[0] / exact_timoshenko(1, span) - 1.0;
            assert!(coarse / error > 3.5, "{elements}: ratio {}", coarse / error);
        }
    }
}
