//! Atoms: a value that a response takes exactly, with positive probability.
//!
//! The vertical force on a rail that a wheel does not touch is exactly 0 N for every sample whose
//! wheel is elsewhere: its distribution is mixed, an atom at 0 plus a density of the loaded samples.
//! A density estimate that smooths across it puts probability on impossible negative forces. The
//! points whose value equals the atom value are taken out of the density and counted in the atom.

use crate::histories::Histories;

/// How the atom of a response is found.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum AtomRule {
    /// No atom: every point is part of the density.
    None,
    /// 0 when two or more points are ever exactly 0 at the same row (a force on a rail out of
    /// contact), else the value that two or more points share exactly at the most rows; no atom when
    /// no two points ever share a value.
    #[default]
    Auto,
    /// A given value.
    Value(f64),
}

/// The atom value of `histories` under `rule`.
pub fn atom_value(histories: &Histories, rule: AtomRule) -> Option<f64> {
    match rule {
        AtomRule::None => None,
        AtomRule::Value(v) => Some(v),
        AtomRule::Auto => most_shared_value(histories),
    }
}

/// Whether a point value lies in the atom `atom`: exact equality, since an atom is a value the
/// model assigns (0 N for a rail out of contact), not one it computes.
#[inline]
pub fn in_atom(value: f64, atom: Option<f64>) -> bool {
    atom.is_some_and(|a| value == a)
}

/// The value shared exactly by at least two points at the most rows.
fn most_shared_value(histories: &Histories) -> Option<f64> {
    let mut counts: Vec<(f64, usize)> = Vec::new();
    let mut row = Vec::with_capacity(histories.points());
    for k in 0..histories.rows() {
        histories.row_into(k, &mut row);
        row.sort_by(f64::total_cmp);
        let mut i = 0;
        while i < row.len() {
            let mut j = i + 1;
            while j < row.len() && row[j] == row[i] {
                j += 1;
            }
            if j - i >= 2 {
                // −0.0 and +0.0 are the same atom.
                let v = if row[i] == 0.0 { 0.0 } else { row[i] };
                match counts.iter_mut().find(|c| c.0 == v) {
                    Some(c) => c.1 += 1,
                    None => counts.push((v, 1)),
                }
            }
            i = j;
        }
    }
    if counts.iter().any(|c| c.0 == 0.0) {
        return Some(0.0);
    }
    counts
        .into_iter()
        .max_by(|a, b| a.1.cmp(&b.1).then(b.0.abs().total_cmp(&a.0.abs())))
        .map(|c| c.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::PdemError;

    #[test]
    fn zero_force_is_found() -> Result<(), PdemError> {
        // Three points take up a load at different rows; before that they carry exactly 0.
        let t: Vec<f64> = (0..10).map(|k| k as f64).collect();
        let h = Histories::from_fn(t, 3, |q, t| if t > 3.0 + q as f64 { 5.0 + t } else { 0.0 })?;
        assert_eq!(atom_value(&h, AtomRule::Auto), Some(0.0));
        assert_eq!(atom_value(&h, AtomRule::None), None);
        let smooth = Histories::from_fn((0..10).map(f64::from).collect(), 3, |q, t| q as f64 + t)?;
        assert_eq!(atom_value(&smooth, AtomRule::Auto), None);
        Ok(())
    }
}
