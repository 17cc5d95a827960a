//! The car on flexible plain track (reduced model: a short stretch, 1000 Hz cut-off): the
//! coupling's virtual-work identity, the static deflection of the equilibrium against a direct
//! solve of K u = F, and a short run at 400 km/h that stays at the static load on average.
#![allow(clippy::unwrap_used)]

mod common;

use std::sync::OnceLock;

use faer::linalg::solvers::Solve;
use stochrail_dynamics::flexible_track::RailBasis;
use stochrail_dynamics::{
    CoupledSystem, FlexibleTrack, RunSettings, Track, simulate, static_equilibrium,
};
use stochrail_track::structure::StructureOptions;

/// The canonical car on flexible plain track from −25 m to 15 m, modes up to 1000 Hz.
fn flexible_system() -> &'static CoupledSystem {
    static S: OnceLock<CoupledSystem> = OnceLock::new();
    S.get_or_init(|| {
        let system = common::system(400.0);
        let Track::Plain(plain) = &system.track else {
            unreachable!()
        };
        let options = StructureOptions {
            fmax_hz: Some(1000.0),
            range_m: Some((-25.0, 15.0)),
            ..Default::default()
        };
        let flex = FlexibleTrack::for_plain(plain, &options, None).unwrap();
        system.with_flexible_track(flex)
    })
}

#[test]
fn generalised_forces_and_rail_motion_satisfy_the_virtual_work_identity() {
    let system = flexible_system();
    let flex = system.flexible.as_ref().unwrap();
    let model = &flex.model;
    let n = model.modes();
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut rnd = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut basis = RailBasis::default();
    for trial in 0..40 {
        let li = trial % 2;
        let x = -20.0 + 30.0 * (rnd() + 0.5);
        basis.fill(flex, li, x);
        assert!(basis.valid);
        let q: Vec<f64> = (0..n).map(|_| 1e-3 * rnd()).collect();
        let (dy, dz) = (0.04 * rnd(), 0.095 + 0.01 * rnd());
        let force = [2e4 * rnd(), 8e4 * rnd()];
        let (u, _) = basis.motion(dy, dz, &q, &q);
        let mut f = vec![0.0; n];
        basis.add_force(dy, dz, force, &mut f);
        let modal_work: f64 = f.iter().zip(&q).map(|(a, b)| a * b).sum();
        let point_work = force[0] * u[0] + force[1] * u[1];
        // fᵀq = F·u up to rounding.
        assert!(
            (modal_work - point_work).abs() <= 1e-10 * (1.0 + point_work.abs()),
            "trial {trial}: {modal_work} vs {point_work}"
        );
    }
}

#[test]
fn equilibrium_deflection_matches_the_direct_static_solution() {
    let system = flexible_system();
    let state = static_equilibrium(system, 0.0).unwrap();
    let mut e = system.evaluation();
    system
        .evaluate(0.0, &state.q, &state.v, &state.s, &mut e)
        .unwrap();
    let load = system.vehicle.static_wheel_load();
    for i in 0..4 {
        for side in 0..2 {
            let q = e.wheels[i][side].total[2];
            assert!(
                (q / load - 1.0).abs() < 1e-3,
                "ws{} side {side}: {q}",
                i + 1
            );
        }
    }
    // Direct solve K u = F on the left rail's component with the four left contact forces.
    let flex = system.flexible.as_ref().unwrap();
    let model = &flex.model;
    let s = &model.structure;
    let li = s.line("left").unwrap();
    let c = s.lines[li].component;
    let (k, _) = s.component_matrices(c);
    let nd = k.n;
    let dense = k.to_dense();
    let mut rhs = faer::Mat::<f64>::zeros(nd, 1);
    let h = s.lines[li].section.axis_below_top;
    for i in 0..4 {
        let x = e.mileage[i];
        let p = s.interpolation(li, x).unwrap();
        let (wy, wz) = p.weights(0.0, h);
        let f = e.wheels[i][0].total;
        for j in 0..10 {
            rhs[(s.dof_component[p.dofs[j]].1, 0)] -= wy[j] * f[1] + wz[j] * f[2];
        }
    }
    let u = dense.llt(faer::Side::Lower).unwrap().solve(&rhs);
    let nv = system.vehicle.dof();
    let p = s.interpolation(li, e.mileage[0]).unwrap();
    let (_, wz) = p.weights(0.0, h);
    let direct: f64 = (0..10)
        .map(|j| wz[j] * u[(s.dof_component[p.dofs[j]].1, 0)])
        .sum();
    let mut basis = RailBasis::default();
    basis.fill(flex, li, e.mileage[0]);
    let (modal, _) = basis.motion(0.0, h, &state.q[nv..], &state.v[nv..]);
    println!(
        "rail under ws1: modal {:.4} mm, direct {:.4} mm",
        modal[1] * 1e3,
        direct * 1e3
    );
    // The modes up to 1000 Hz carry all but a few per cent of the static flexibility (the rest
    // sits in the truncated local modes); the contact point's lateral offset adds a twist term.
    assert!(direct < -0.6e-3 && direct > -1.0e-3, "{direct}");
    assert!(
        (modal[1] / direct - 1.0).abs() < 0.05,
        "{} vs {direct}",
        modal[1]
    );
}

#[test]
fn short_run_on_flexible_track_stays_at_the_static_load_on_average() {
    let system = flexible_system();
    let r = simulate(
        system,
        &RunSettings {
            length: 6.0,
            ..RunSettings::default()
        },
    )
    .unwrap();
    let load = system.vehicle.static_wheel_load();
    for name in ["ws1_left_q", "ws4_right_q"] {
        let q = r.channels.column(name).unwrap();
        let mean = q.iter().sum::<f64>() / q.len() as f64;
        let (lo, hi) = q
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        println!("{name}: mean {mean:.0} N, {lo:.0}..{hi:.0}");
        // Ideal track: the sleeper-passing excitation (185 Hz) modulates Q by a few kN around
        // the static load; the mean stays at it.
        assert!((mean / load - 1.0).abs() < 0.01, "{name}: mean {mean}");
        assert!(lo > 0.8 * load && hi < 1.2 * load, "{name}: {lo}..{hi}");
    }
}
