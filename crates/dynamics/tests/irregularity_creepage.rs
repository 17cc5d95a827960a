//! Regression (issue 13, item 2): a lateral irregularity is a translation of the rail, so a wheelset
//! that follows it — displaced with the rail, yawed with its slope, moving laterally at V·y_r′ — must
//! see the same contact as on ideal track. The lateral velocity was corrected by −V·y_r′ while the yaw
//! stayed absolute, which left a spurious lateral creepage −y_r′ (≈ 1e-3 here: several kN of creep).
#![allow(clippy::unwrap_used)]

mod common;
use common::{crh380a, system, system_with};
use stochrail_dynamics::{Irregularities, static_equilibrium};
use stochrail_vehicle::BodyId;

#[test]
fn a_wheelset_following_a_lateral_alignment_ramp_sees_the_ideal_contact() {
    let (kmh, slope) = (300.0, 1e-3);
    let ramp = Irregularities::new(
        vec![-500.0, 500.0],
        vec![
            [-500.0 * slope, 0.0, -500.0 * slope, 0.0],
            [500.0 * slope, 0.0, 500.0 * slope, 0.0],
        ],
    )
    .unwrap();
    let ideal = system(kmh);
    let aligned = system_with(&crh380a(), "LMA", kmh, ramp);
    let eq = static_equilibrium(&ideal, 0.0).unwrap();
    let mut on_ideal = ideal.evaluation();
    ideal
        .evaluate(0.0, &eq.q, &eq.v, &eq.s, &mut on_ideal)
        .unwrap();

    let (mut q, mut v) = (eq.q.clone(), eq.v.clone());
    for i in 0..4 {
        let k = aligned.vehicle.layout.index(BodyId::Wheelset(i));
        let mileage = aligned.wheelset_mileage(0.0, i, q[k]);
        q[k + 1] += slope * mileage;
        q[k + 5] += slope;
        v[k + 1] += kmh / 3.6 * slope;
    }
    let mut on_ramp = aligned.evaluation();
    aligned.evaluate(0.0, &q, &v, &eq.s, &mut on_ramp).unwrap();
    for i in 0..4 {
        for side in 0..2 {
            let (a, b) = (
                on_ideal.wheels[i][side].total,
                on_ramp.wheels[i][side].total,
            );
            // The contact frame turns with the rail by 1e-3 rad: components may differ by that
            // fraction of the force, nothing more.
            let scale = (a[0].abs() + a[1].abs() + a[2].abs()) * 2e-3 + 1.0;
            for c in 0..3 {
                assert!(
                    (a[c] - b[c]).abs() < scale,
                    "wheelset {i} side {side} component {c}: {} on the ramp vs {} on ideal track",
                    b[c],
                    a[c]
                );
            }
        }
    }
}
