//! The forms of one cubic: its Hermite form (P_i, P_{i+1}, m_i, m_{i+1}), its power form
//! (a0..a3, [`Hermite`]) and its Bézier form (B0..B3), the basis matrices between them, and de
//! Casteljau's construction of a point of the Bézier form.
//!
//! Each form is four vectors, a column G of four (x, y) pairs; a basis matrix M maps one column to
//! another row by row, out_k = Σ_j M[k][j] G_j, for x and y alike. Where the interval's length in
//! u, h_i = u_{i+1} - u_i, enters (MATH.md, "One interval"), the matrix is a function of h: the
//! slopes m_i = dP/du are per unit of u, while ū = (u - u_i)/h_i runs over [0, 1], so the tangents
//! of the power form are h_i m_i.

use glam::DVec2;

use crate::Hermite;

/// A 4×4 basis matrix, row by row: out_k = Σ_j M[k][j] in_j.
pub type Basis = [[f64; 4]; 4];

/// The interval's Hermite form: its end points and the slopes dP/du there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HermiteForm {
    /// P_i.
    pub start: DVec2,
    /// P_{i+1}.
    pub end: DVec2,
    /// m_i = dP/du at u_i, the slope the interval starts with.
    pub start_slope: DVec2,
    /// m_{i+1} = dP/du at u_{i+1}, the slope the interval ends with.
    pub end_slope: DVec2,
}

impl HermiteForm {
    /// The column G_H = (P_i, P_{i+1}, m_i, m_{i+1}).
    #[must_use]
    pub fn column(&self) -> [DVec2; 4] {
        [self.start, self.end, self.start_slope, self.end_slope]
    }
}

/// The Hermite matrix: a = M_H(h) G_H for G_H = (P_i, P_{i+1}, m_i, m_{i+1}), the coefficients of
/// MATH.md as a matrix: a0 = P_i, a1 = h m_i, a2 = -3 P_i + 3 P_{i+1} - 2h m_i - h m_{i+1},
/// a3 = 2 P_i - 2 P_{i+1} + h m_i + h m_{i+1}.
#[must_use]
pub fn hermite_to_power(h: f64) -> Basis {
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, h, 0.0],
        [-3.0, 3.0, -2.0 * h, -h],
        [2.0, -2.0, h, h],
    ]
}

/// The Bézier matrix: a = M_B B, the power form of the Bernstein polynomials
/// (1-ū)³ B0 + 3(1-ū)²ū B1 + 3(1-ū)ū² B2 + ū³ B3: a0 = B0, a1 = 3(B1 - B0),
/// a2 = 3(B0 - 2 B1 + B2), a3 = -B0 + 3 B1 - 3 B2 + B3. It does not depend on h.
pub const BEZIER_TO_POWER: Basis = [
    [1.0, 0.0, 0.0, 0.0],
    [-3.0, 3.0, 0.0, 0.0],
    [3.0, -6.0, 3.0, 0.0],
    [-1.0, 3.0, -3.0, 1.0],
];

/// M_B⁻¹: B = M_B⁻¹ a, the conversion [`Hermite::bezier`] computes: B0 = a0, B1 = a0 + a1/3,
/// B2 = a0 + (2 a1 + a2)/3, B3 = a0 + a1 + a2 + a3.
pub const POWER_TO_BEZIER: Basis = [
    [1.0, 0.0, 0.0, 0.0],
    [1.0, 1.0 / 3.0, 0.0, 0.0],
    [1.0, 2.0 / 3.0, 1.0 / 3.0, 0.0],
    [1.0, 1.0, 1.0, 1.0],
];

/// B = M_HB(h) G_H: B0 = P_i, B1 = P_i + h m_i/3, B2 = P_{i+1} - h m_{i+1}/3, B3 = P_{i+1}
/// (MATH.md, "Equivalent cubic Bézier"); it equals M_B⁻¹ M_H(h).
#[must_use]
pub fn hermite_to_bezier(h: f64) -> Basis {
    let third = h / 3.0;
    [
        [1.0, 0.0, 0.0, 0.0],
        [1.0, 0.0, third, 0.0],
        [0.0, 1.0, 0.0, -third],
        [0.0, 1.0, 0.0, 0.0],
    ]
}

/// The inverse of [`hermite_to_bezier`]: P_i = B0, P_{i+1} = B3, m_i = 3(B1 - B0)/h,
/// m_{i+1} = 3(B3 - B2)/h (h > 0).
#[must_use]
pub fn bezier_to_hermite(h: f64) -> Basis {
    let scale = 3.0 / h;
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [-scale, scale, 0.0, 0.0],
        [0.0, 0.0, -scale, scale],
    ]
}

/// M G: out_k = Σ_j M[k][j] G_j, for x and y alike.
#[must_use]
pub fn apply(matrix: &Basis, column: [DVec2; 4]) -> [DVec2; 4] {
    matrix.map(|row| {
        row.iter()
            .zip(column)
            .fold(DVec2::ZERO, |sum, (&weight, vector)| sum + weight * vector)
    })
}

/// The product A B: (A B)[k][j] = Σ_l A[k][l] B[l][j].
#[must_use]
pub fn multiply(a: &Basis, b: &Basis) -> Basis {
    a.map(|row| core::array::from_fn(|j| (0..4).map(|l| row[l] * b[l][j]).sum()))
}

impl Hermite {
    /// The interval's Hermite form read back from a0..a3 and h, the inverse of [`Hermite::new`]:
    /// P_i = a0, P_{i+1} = a0 + a1 + a2 + a3, m_i = a1/h, m_{i+1} = (a1 + 2 a2 + 3 a3)/h (the
    /// value and dP/du = (a1 + 2 a2 ū + 3 a3 ū²)/h at ū = 0 and 1). Read from the cubic itself,
    /// so it names the slopes the interval really starts and ends with.
    #[must_use]
    pub fn hermite_form(&self) -> HermiteForm {
        let [a0, a1, a2, a3] = self.a;
        HermiteForm {
            start: a0,
            end: a0 + a1 + a2 + a3,
            start_slope: a1 / self.h,
            end_slope: (a1 + 2.0 * a2 + 3.0 * a3) / self.h,
        }
    }
}

/// De Casteljau's construction at t in [0, 1] on the Bézier points B0..B3: each level is the
/// points (1 - t) B_k + t B_{k+1} of the one before, three, then two, then the point of the curve,
/// B(t) = (1-t)³ B0 + 3(1-t)²t B1 + 3(1-t)t² B2 + t³ B3.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeCasteljau {
    /// The first level: on the legs B0B1, B1B2, B2B3.
    pub first: [DVec2; 3],
    /// The second level: on the two legs of the first.
    pub second: [DVec2; 2],
    /// The point of the curve at t, on the leg of the second level.
    pub point: DVec2,
}

/// De Casteljau's construction of B(t) on `bezier` (see [`DeCasteljau`]); t outside [0, 1]
/// extrapolates the same cubic.
#[must_use]
pub fn de_casteljau(bezier: [DVec2; 4], t: f64) -> DeCasteljau {
    let between = |a: DVec2, b: DVec2| (1.0 - t) * a + t * b;
    let [b0, b1, b2, b3] = bezier;
    let first = [between(b0, b1), between(b1, b2), between(b2, b3)];
    let second = [between(first[0], first[1]), between(first[1], first[2])];
    DeCasteljau {
        first,
        second,
        point: between(second[0], second[1]),
    }
}
