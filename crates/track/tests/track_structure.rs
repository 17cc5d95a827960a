//! The track model against REFERENCES.md (track): static deflection on plain track vs Winkler,
//! positive definite stiffness of the whole turnout, mode residuals and mass normalisation, the
//! pinned–pinned frequency, the receptance above a sleeper and at mid-span, the virtual-work
//! identity of the point interpolation, bad descriptions.

use stochrail_track::Turnout;
use stochrail_track::structure::modal::ModalModel;
use stochrail_track::structure::model::TrackStructure;
use stochrail_track::structure::response::{Direction, receptance, seat_stiffness};
use stochrail_track::structure::{StructureOptions, plain_structure, turnout_structure};

/// Plain-track rail axes: ±(gauge/2 + 35.5 mm), the head centres.
const AXES: [f64; 2] = [0.7175 + 0.0355, -(0.7175 + 0.0355)];

fn plain(options: StructureOptions) -> (stochrail_track::structure::StructureFile, TrackStructure) {
    plain_structure(&options, AXES).expect("plain track builds")
}

fn modes(file: &stochrail_track::structure::StructureFile, s: TrackStructure) -> ModalModel {
    ModalModel::compute(s, file.fmax_hz, &|f| file.damping_at(f), String::new())
        .expect("modes pass their residual check")
}

#[test]
fn plain_track_static_deflection_within_ten_percent_of_winkler() {
    let (_, s) = plain(StructureOptions::default());
    let seats = seat_stiffness(&s).expect("stiffness");
    let mid = seats
        .iter()
        .find(|r| (r.x - 30.0).abs() < 1e-6 && r.line == "left")
        .expect("a seat at 30 m");
    let deflection = 60e3 / mid.vertical;
    // REFERENCES.md: Winkler 0.81 mm (Euler–Bernoulli) / 0.84 mm (Timoshenko) under 60 kN; a
    // discretely supported rail agrees within ≈ 10 %.
    println!(
        "60 kN above a sleeper: {:.4} mm ({:.1} MN/m)",
        deflection * 1e3,
        mid.vertical * 1e-6
    );
    assert!(
        (deflection / 0.84e-3 - 1.0).abs() < 0.10,
        "{deflection} m vs 0.84 mm"
    );
}

#[test]
fn whole_turnout_stiffness_is_positive_definite() {
    let turnout = Turnout::builtin("cn18-07009")
        .expect("built in")
        .expect("loads");
    let (_, s) = turnout_structure(&turnout, &StructureOptions::default()).expect("builds");
    assert_eq!(s.components.len(), 2, "left and right side are independent");
    for c in 0..s.components.len() {
        let (k, _) = s.component_matrices(c);
        let n = k.n;
        let dense = k.to_dense();
        println!("component {c}: {n} DOFs");
        assert!(
            dense.llt(faer::Side::Lower).is_ok(),
            "component {c}: Cholesky of K failed"
        );
    }
    // Every rail body of the through route is a beam, with baseplates in the turnout.
    for name in ["L1", "R1", "R2", "R3"] {
        assert!(s.line(name).is_some(), "{name}");
    }
    assert!(s.plates.iter().any(|p| p.lines.len() == 2 && p.x < 21.0));
    assert!(s.plates.iter().any(|p| p.lines.len() == 2 && p.x > 53.0));
}

#[test]
fn every_kept_mode_of_a_turnout_window_passes_its_residual_and_is_mass_normalised() {
    let turnout = Turnout::builtin("cn18-07009")
        .expect("built in")
        .expect("loads");
    let options = StructureOptions {
        fmax_hz: Some(1000.0),
        range_m: Some((-3.0, 9.0)),
        ..Default::default()
    };
    let (file, s) = turnout_structure(&turnout, &options).expect("builds");
    let model = modes(&file, s);
    for (c, comp) in model.components.iter().enumerate() {
        assert!(comp.modes() > 10);
        assert!(
            comp.residual_max <= 1e-8,
            "component {c}: {}",
            comp.residual_max
        );
        assert!(
            comp.frequencies
                .windows(2)
                .all(|w| w[0] <= w[1] * (1.0 + 1e-12))
        );
        assert!(*comp.frequencies.last().expect("modes") <= 1000.0 * (1.0 + 1e-9));
        // φᵀ M φ = 1 for a few modes.
        let (_, m) = model.structure.component_matrices(c);
        let n = m.n;
        for r in [0, comp.modes() / 2, comp.modes() - 1] {
            let phi: Vec<f64> = (0..n).map(|d| comp.row(d)[r]).collect();
            let mut mphi = vec![0.0; n];
            m.multiply(&phi, &mut mphi);
            let mass: f64 = phi.iter().zip(&mphi).map(|(a, b)| a * b).sum();
            assert!((mass - 1.0).abs() < 1e-9, "mode {r}: {mass}");
        }
        println!(
            "component {c}: {} modes, residual ≤ {:.1e}",
            comp.modes(),
            comp.residual_max
        );
    }
}

/// The frequency (Hz) of the largest |H| in [lo, hi] on a 2 Hz grid.
fn peak(h: &[(f64, f64)], f: &[f64], lo: f64, hi: f64) -> (f64, f64) {
    f.iter()
        .zip(h)
        .filter(|(x, _)| **x >= lo && **x <= hi)
        .map(|(x, (m, _))| (*x, *m))
        .fold((0.0, 0.0), |a, b| if b.1 > a.1 { b } else { a })
}

#[test]
fn pinned_pinned_frequency_on_rigid_supports() {
    // Very stiff pads: the rail on (nearly) rigid supports at 0.6 m; the mid-span receptance peaks
    // at the pinned–pinned frequency, the simply supported span's 1126.7 Hz (REFERENCES.md).
    for (element, tolerance) in [(0.3, 0.04), (0.15, 0.014)] {
        let mut file = stochrail_track::structure::plain_structure_file(&StructureOptions {
            fmax_hz: Some(4000.0),
            element_length_m: Some(element),
            range_m: Some((0.0, 12.0)),
            modal_damping: Some(0.005),
        })
        .expect("file");
        if let Some(s) = file.supports.get_mut("plain") {
            s.rail_pad_vertical_n_m = 1e11;
        }
        let s = stochrail_track::structure::plain_structure_of(&file, AXES).expect("builds");
        let model = modes(&file, s);
        let li = model.structure.line("left").expect("left");
        let comp = &model.components[model.structure.lines[li].component];
        let p = model.structure.interpolation(li, 6.3).expect("mid-span");
        let (mut sy, mut sz) = (Vec::new(), Vec::new());
        model.point_shapes(&p, 0.0, 0.095, &mut sy, &mut sz);
        // The lowest mode moving the mid-span vertically (mass-normalised amplitude of a sine
        // over the 12 m rail: √(2/(ρA L)) ≈ 0.052) is the pinned–pinned mode: every span bends
        // as a simply supported beam.
        let typical = (2.0 / (60.87 * 12.0f64)).sqrt();
        let r = (0..comp.modes())
            .find(|&r| sz[r].abs() > 0.2 * typical)
            .expect("a vertical mode");
        let fp = comp.frequencies[r];
        println!("element {element} m: pinned–pinned mode {fp:.1} Hz");
        // Tolerance: the mesh error of the simply supported span (3.5 % with two elements per
        // span, 0.9 % with four: timoshenko_simply_supported.rs) plus 0.5 % for the elastic
        // (1e11 N/m) supports; the FE value lies above the exact one.
        assert!(
            fp > 1126.7 && fp / 1126.7 - 1.0 < tolerance,
            "element {element}: {fp} Hz"
        );
    }
}

#[test]
fn mid_span_receptance_peaks_near_pinned_pinned_where_the_sleeper_point_does_not() {
    let (file, s) = plain(StructureOptions {
        fmax_hz: Some(3000.0),
        ..Default::default()
    });
    let model = modes(&file, s);
    let li = model.structure.line("left").expect("left");
    let f: Vec<f64> = (600..=1600).step_by(2).map(f64::from).collect();
    let mid = receptance(&model, li, 30.3, Direction::Vertical, &f).expect("mid-span");
    let above = receptance(&model, li, 30.0, Direction::Vertical, &f).expect("above sleeper");
    // The ratio mid-span / above-sleeper removes most of the finite model's standing waves.
    let ratio: Vec<(f64, f64)> = mid
        .iter()
        .zip(&above)
        .map(|(m, a)| (m.0 / a.0, 0.0))
        .collect();
    let (fr, rmax) = peak(&ratio, &f, 800.0, 1500.0);
    let i = f.iter().position(|x| *x == fr).expect("on grid");
    println!(
        "ratio peak {fr} Hz ({rmax:.2}); |H| mid {:.3e}, above {:.3e}",
        mid[i].0, above[i].0
    );
    // Pinned–pinned: 1126.7 Hz on rigid supports, ≈ 3.5 % high with the 0.3 m mesh, lowered
    // somewhat by the elastic pads (real track ≈ 1000 Hz, REFERENCES.md).
    assert!((1000.0..=1250.0).contains(&fr), "{fr}");
    assert!(rmax > 1.3, "{rmax}");
    // Mid-span has a local maximum there, the sleeper point a local minimum (an anti-resonance).
    let window = |h: &[(f64, f64)], max: bool| {
        let pts: Vec<(f64, f64)> = f
            .iter()
            .zip(h)
            .filter(|(x, _)| (**x - fr).abs() <= 60.0)
            .map(|(x, v)| (*x, if max { v.0 } else { -v.0 }))
            .collect();
        pts.iter()
            .fold(
                (0.0, f64::NEG_INFINITY),
                |a, b| if b.1 > a.1 { *b } else { a },
            )
            .0
    };
    let (fm, fa) = (window(&mid, true), window(&above, false));
    println!("mid-span local maximum {fm} Hz, sleeper local minimum {fa} Hz");
    assert!(
        (fm - fr).abs() < 58.0 && (fa - fr).abs() < 58.0,
        "{fm} {fa}"
    );
}

#[test]
fn point_interpolation_satisfies_the_virtual_work_identity() {
    let (_, s) = plain(StructureOptions {
        range_m: Some((0.0, 6.0)),
        ..Default::default()
    });
    let li = s.line("right").expect("right");
    // Deterministic pseudo-random DOFs and forces.
    let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
    let mut rnd = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for _ in 0..50 {
        let x = 0.1 + 5.8 * (rnd() + 0.5);
        let p = s.interpolation(li, x).expect("inside");
        let d: Vec<f64> = (0..s.dofs).map(|_| rnd()).collect();
        let (dy, dz) = (0.05 * rnd(), 0.095);
        let force = [1e4 * rnd(), 1e5 * rnd()];
        let (wy, wz) = p.weights(dy, dz);
        let u = [
            (0..10).map(|j| wy[j] * d[p.dofs[j]]).sum::<f64>(),
            (0..10).map(|j| wz[j] * d[p.dofs[j]]).sum::<f64>(),
        ];
        // Generalised forces f = Nᵀ F on the element DOFs.
        let f: Vec<f64> = (0..10)
            .map(|j| wy[j] * force[0] + wz[j] * force[1])
            .collect();
        let work_dofs: f64 = (0..10).map(|j| f[j] * d[p.dofs[j]]).sum();
        let work_point = force[0] * u[0] + force[1] * u[1];
        assert!(
            (work_dofs - work_point).abs() <= 1e-12 * (1.0 + work_point.abs()),
            "{work_dofs} vs {work_point}"
        );
        // The twist term: u_y = v − dz φ, u_z = w + dy φ at a node.
        let node = s.lines[li].node_at(3.0).expect("node");
        let pn = s.interpolation(li, 3.0).expect("node point");
        let base = s.lines[li].node_dof[node];
        let (wy, wz) = pn.weights(dy, dz);
        let uy: f64 = (0..10).map(|j| wy[j] * d[pn.dofs[j]]).sum();
        let uz: f64 = (0..10).map(|j| wz[j] * d[pn.dofs[j]]).sum();
        assert!((uy - (d[base] - dz * d[base + 4])).abs() < 1e-12);
        assert!((uz - (d[base + 2] + dy * d[base + 4])).abs() < 1e-12);
    }
}
