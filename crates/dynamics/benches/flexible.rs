//! The flexible 07(009) turnout (3958 modes ≤ 2000 Hz): one coupled step split into its parts —
//! the whole evaluation, the same on rigid rails (contact + vehicle), the modal projection alone
//! (mode basis at the rail points, rail motion, generalised forces, modal accelerations) and its
//! pieces (the rail motion with and without the velocity, one point with its rows in the cache,
//! the generalised forces), the vehicle's suspension forces alone — and the real-time factor of
//! the full pass at 400 km/h (150 m from 30 m before the toe, Δt = 5e-5 s) on one core.
//!
//! `cargo bench -p stochrail-dynamics --bench flexible`. The modes come from the modal cache
//! (`$STOCHRAIL_CACHE`, else `~/.cache/stochrail`); the first run computes them (≈ 2 min).

use std::sync::Arc;

use divan::{Bencher, black_box};
use stochrail_contact::{ContactModel, Side};
use stochrail_dynamics::flexible_track::{RailBasis, modal_acceleration};
use stochrail_dynamics::{
    CoupledSystem, FlexibleTrack, Irregularities, RunSettings, TurnoutTrack, simulate,
    static_equilibrium,
};
use stochrail_profile::standard::builtin;
use stochrail_track::Turnout;
use stochrail_track::structure::{StructureOptions, default_cache_dir};
use stochrail_vehicle::{Vehicle, VehicleParameters};

fn main() {
    divan::main();
}

fn systems() -> &'static (CoupledSystem, CoupledSystem) {
    static S: std::sync::OnceLock<(CoupledSystem, CoupledSystem)> = std::sync::OnceLock::new();
    S.get_or_init(|| {
        let turnout = Arc::new(
            Turnout::builtin("cn18-07009")
                .and_then(Result::ok)
                .unwrap_or_else(|| panic!("built-in turnout")),
        );
        let vehicle =
            Vehicle::new(&VehicleParameters::crh380a().expect("built-in car")).expect("car");
        let wheel = builtin("LMA").expect("LMA").expect("LMA");
        let rigid = CoupledSystem::new(
            vehicle,
            &wheel,
            1.353,
            TurnoutTrack {
                turnout: turnout.clone(),
                irregularities: Irregularities::none(),
            },
            ContactModel::default(),
            400.0 / 3.6,
        )
        .expect("system")
        .start_at(-30.0);
        let cache = default_cache_dir();
        let flex =
            FlexibleTrack::for_turnout(&turnout, &StructureOptions::default(), cache.as_deref())
                .expect("modes");
        eprintln!("flexible turnout: {} modes", flex.modes());
        let flexible = rigid.clone().with_flexible_track(flex);
        (rigid, flexible)
    })
}

/// The full pass: real-time factor printed from the run's counters.
#[divan::bench(sample_count = 1, sample_size = 1)]
fn flexible_turnout_pass(bencher: Bencher) {
    let (_, system) = systems();
    bencher.bench_local(|| {
        let r = simulate(
            black_box(system),
            &RunSettings {
                length: 150.0,
                ..RunSettings::default()
            },
        )
        .expect("run");
        eprintln!(
            "  flexible turnout: real-time factor {:.2} ({} steps, {:.2} s wall for {:.3} s)",
            r.statistics.real_time_factor(),
            r.statistics.steps,
            r.statistics.wall,
            r.statistics.simulated
        );
        r.channels.samples()
    });
}

/// Wheelset 1 at 5 m from the toe (two rails under the right wheels), at rest on its rails.
fn in_the_switch(system: &CoupledSystem) -> (CoupledSystem, stochrail_dynamics::State) {
    let s = system.clone().start_at(5.0);
    let state = static_equilibrium(&s, 0.0).expect("equilibrium");
    (s, state)
}

/// One evaluation of `system` with wheelset 1 in the switch panel.
fn bench_evaluation(bencher: Bencher, system: &CoupledSystem) {
    let (s, state) = in_the_switch(system);
    let mut e = s.evaluation();
    bencher.bench_local(|| {
        s.evaluate(0.0, black_box(&state.q), &state.v, &state.s, &mut e)
            .expect("evaluation");
        e.acceleration[0]
    });
}

#[divan::bench]
fn step_whole_evaluation_flexible(bencher: Bencher) {
    bench_evaluation(bencher, &systems().1);
}

#[divan::bench]
fn step_contact_and_vehicle_rigid(bencher: Bencher) {
    bench_evaluation(bencher, &systems().0);
}

#[divan::bench]
fn step_modal_projection(bencher: Bencher) {
    let (s, state) = in_the_switch(&systems().1);
    let flex = s.flexible.as_ref().expect("flexible");
    let model = &flex.model;
    let nv = s.vehicle.dof();
    let mut e = s.evaluation();
    s.evaluate(0.0, &state.q, &state.v, &state.s, &mut e)
        .expect("evaluation");
    // The rail points of this state: every wheel on every rail present.
    let mut points = Vec::new();
    for i in 0..4 {
        for side in Side::BOTH {
            for &slot in &e.rail_slots[i][side] {
                points.push((flex.line_of[side][slot], e.mileage[i]));
            }
        }
    }
    eprintln!("  {} wheel–rail points", points.len());
    let mut basis = vec![RailBasis::default(); points.len()];
    let mut force = vec![0.0; model.modes()];
    let mut acc = vec![0.0; model.modes()];
    let (p, pdot) = (&state.q[nv..], &state.v[nv..]);
    bencher.bench_local(|| {
        force.iter_mut().for_each(|f| *f = 0.0);
        let mut u = 0.0;
        for (b, &(li, x)) in basis.iter_mut().zip(&points) {
            b.fill(flex, li, x);
            let d = b.motion(flex, 0.01, 0.095, p, pdot);
            u += d.displacement[1];
            b.add_force(flex, 0.01, 0.095, [5e3, 1e3, -6e4], &mut force);
        }
        modal_acceleration(model, p, pdot, &force, &mut acc);
        u + acc[0]
    });
}

/// The rail points of the switch-panel state and its modal coordinates.
fn switch_points() -> (
    &'static FlexibleTrack,
    Vec<(usize, f64)>,
    stochrail_dynamics::State,
    usize,
) {
    let (s, state) = in_the_switch(&systems().1);
    let flex = systems().1.flexible.as_ref().expect("flexible");
    let mut e = s.evaluation();
    s.evaluate(0.0, &state.q, &state.v, &state.s, &mut e)
        .expect("evaluation");
    let mut points = Vec::new();
    for i in 0..4 {
        for side in Side::BOTH {
            for &slot in &e.rail_slots[i][side] {
                points.push((flex.line_of[side][slot], e.mileage[i]));
            }
        }
    }
    (flex, points, state, s.vehicle.dof())
}

/// The rail motion alone at every rail point (displacement, slope and velocity: 20 dot products
/// of the element's rows per point, one pass over the rows).
#[divan::bench]
fn step_rail_motion(bencher: Bencher) {
    let (flex, points, state, nv) = switch_points();
    let mut basis = vec![RailBasis::default(); points.len()];
    for (b, &(li, x)) in basis.iter_mut().zip(&points) {
        b.fill(flex, li, x);
    }
    let (p, pdot) = (&state.q[nv..], &state.v[nv..]);
    bencher.bench_local(|| {
        basis
            .iter()
            .map(|b| b.motion(flex, 0.01, 0.095, black_box(p), pdot).velocity[1])
            .sum::<f64>()
    });
}

/// The displacement and slope alone at every rail point (10 dot products per point): what a rail
/// without a patch costs in the hot path.
#[divan::bench]
fn step_rail_displacement(bencher: Bencher) {
    let (flex, points, state, nv) = switch_points();
    let mut basis = vec![RailBasis::default(); points.len()];
    for (b, &(li, x)) in basis.iter_mut().zip(&points) {
        b.fill(flex, li, x);
    }
    let p = &state.q[nv..];
    bencher.bench_local(|| {
        basis
            .iter()
            .map(|b| b.displacement(flex, 0.01, 0.095, black_box(p)).displacement[1])
            .sum::<f64>()
    });
}

/// The displacement of one rail point, repeated (its rows stay in the cache): against
/// `step_rail_displacement` / points, what the cache misses of the rows cost.
#[divan::bench]
fn step_rail_displacement_one_point_cached(bencher: Bencher) {
    let (flex, points, state, nv) = switch_points();
    let mut b = RailBasis::default();
    b.fill(flex, points[0].0, points[0].1);
    let p = &state.q[nv..];
    bencher.bench_local(|| b.displacement(flex, 0.01, 0.095, black_box(p)).displacement[1]);
}

/// The generalised forces alone: one set of row coefficients added per rail point.
#[divan::bench]
fn step_generalised_forces(bencher: Bencher) {
    let (flex, points, _, _) = switch_points();
    let mut basis = vec![RailBasis::default(); points.len()];
    for (b, &(li, x)) in basis.iter_mut().zip(&points) {
        b.fill(flex, li, x);
    }
    let mut force = vec![0.0; flex.modes()];
    bencher.bench_local(|| {
        for b in &basis {
            b.add_force(flex, 0.01, 0.095, [5e3, 1e3, -6e4], black_box(&mut force));
        }
        force[0]
    });
}

#[divan::bench]
fn step_vehicle_forces(bencher: Bencher) {
    let (s, state) = in_the_switch(&systems().0);
    let mut forces = s.vehicle.zero_forces();
    bencher.bench_local(|| {
        s.vehicle
            .forces(black_box(&state.q), &state.v, &state.s, &mut forces);
        forces.generalized[0]
    });
}
