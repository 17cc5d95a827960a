//! The rank-1 lattice a PDEM point set is built on, as the random-function field needs to know it
//! to choose harmonics that its points reproduce exactly (see
//! [`crate::RandomFunctionField::on_lattice`]).
//!
//! The lattice is the seed's eq. 10, x_{m,i} = frac((2 m h_i − 1)/(2n)), m = 1…n: every coordinate
//! is a midpoint (2r − 1)/(2n) with r ≡ m h_i (mod n), so Θ_i = π(2x − 1) = −π − π/n + 2π r/n and
//! cas(aΘ_i), as a function of the point index m, holds only the lattice frequencies ±a h_i (mod n).
//! Two such functions of different frequencies average to zero over the n points; on one variable,
//! cas(aΘ) and cas((n − a)Θ) share theirs and are still orthogonal (the Hartley pair cos ± sin).
//! So an n-point lattice carries exactly n − 1 orthonormal functions cas(aΘ_i): no more, since n
//! points span an n-dimensional space and the constant takes one dimension.

use crate::error::IrregularityError;

/// Multiples k = 1…K of the other coordinates' generators whose lattice frequencies are kept free of
/// harmonics, so that smooth functions of those coordinates (a response's dependence on the inside
/// distance, its Fourier modes up to K) do not alias onto the field's coefficients.
pub const RESERVED_MULTIPLES: u64 = 4;

/// The lattice of size n and the generators of its coordinates.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LatticeLayout {
    size: u64,
    theta: Vec<u64>,
    others: Vec<u64>,
}

impl LatticeLayout {
    /// A lattice of `size` points whose field variables Θ₁, Θ₂, … sit on the coordinates with
    /// generators `theta` (in the field's order) and whose other coordinates have generators
    /// `others`. Every generator must be coprime with `size`.
    pub fn new(size: usize, theta: Vec<u64>, others: Vec<u64>) -> Result<Self, IrregularityError> {
        let n = size as u64;
        if n < 3 {
            return Err(IrregularityError::Input(format!(
                "a lattice of {size} points: expected at least 3"
            )));
        }
        for &h in theta.iter().chain(&others) {
            if gcd(h % n, n) != 1 {
                return Err(IrregularityError::Input(format!(
                    "lattice generator {h} shares a factor with the lattice size {size}: its coordinate does not visit every midpoint"
                )));
            }
        }
        Ok(Self {
            size: n,
            theta,
            others,
        })
    }

    /// Lattice size n.
    pub fn size(&self) -> usize {
        self.size as usize
    }

    /// Generators of the field's variables.
    pub fn theta_generators(&self) -> &[u64] {
        &self.theta
    }

    /// The frequency pairs {r, n − r}, by their representative r ∈ 1…⌊(n − 1)/2⌋, that no other
    /// coordinate's low multiples occupy, in increasing order.
    pub fn free_pairs(&self) -> Vec<u64> {
        let n = self.size;
        let mut reserved = vec![false; n as usize];
        for &h in &self.others {
            for k in 1..=RESERVED_MULTIPLES {
                let r = (k % n) * (h % n) % n;
                reserved[r as usize] = true;
                reserved[((n - r) % n) as usize] = true;
            }
        }
        // For even n, r = n/2 is its own partner: cas(aΘ) with 2a h ≡ 0 has a non-zero mean square
        // defect, so it is left out.
        (1..=(n - 1) / 2)
            .filter(|&r| !reserved[r as usize])
            .collect()
    }

    /// A lower bound on the lattice size that carries `terms` terms per component: 4 pairs per
    /// term, 2 residues per pair, and the other coordinates' reserved multiples.
    pub fn points_for(&self, terms: usize) -> usize {
        2 * (4 * terms + self.others.len() * RESERVED_MULTIPLES as usize) + 1
    }

    /// The integer a with a·h ≡ r (mod n) for generator `h` (coprime with n).
    pub fn integer_of(&self, r: u64, h: u64) -> u64 {
        let n = self.size;
        let inv = inverse_mod(h % n, n);
        ((r as u128 * inv as u128) % n as u128) as u64
    }
}

fn gcd(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// a⁻¹ mod n by the extended Euclidean algorithm (a coprime with n).
fn inverse_mod(a: u64, n: u64) -> u64 {
    let (mut r0, mut r1) = (n as i128, a as i128);
    let (mut t0, mut t1) = (0i128, 1i128);
    while r1 != 0 {
        let q = r0 / r1;
        (r0, r1) = (r1, r0 - q * r1);
        (t0, t1) = (t1, t0 - q * t1);
    }
    t0.rem_euclid(n as i128) as u64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverses_invert() {
        for n in [7u64, 300, 301, 1024] {
            for a in 1..n {
                if gcd(a, n) == 1 {
                    assert_eq!(a * inverse_mod(a, n) % n, 1, "{a} mod {n}");
                }
            }
        }
    }

    #[test]
    fn other_coordinates_reserve_their_low_multiples() {
        let Ok(layout) = LatticeLayout::new(300, vec![1, 7], vec![49]) else {
            panic!("a valid layout was refused");
        };
        let free = layout.free_pairs();
        for k in 1..=RESERVED_MULTIPLES {
            let r = k * 49 % 300;
            let rep = r.min(300 - r);
            assert!(!free.contains(&rep), "{k}·49 ≡ {r} left free");
        }
        assert_eq!(free.len(), 149 - RESERVED_MULTIPLES as usize);
        assert!(LatticeLayout::new(300, vec![1, 10], vec![]).is_err());
    }
}
