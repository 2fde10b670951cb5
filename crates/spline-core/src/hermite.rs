//! One interval in the course's local cubic Hermite form.

use glam::DVec2;

/// Interval i as x_[i](ū) = a0 + a1 ū + a2 ū² + a3 ū³ for ū = (u - u_i)/h_i in [0, 1], per coordinate:
/// a0 = P_i, a1 = m_i h_i, a2 = 3(P_{i+1} - P_i) - 2 m_i h_i - m_{i+1} h_i,
/// a3 = 2(P_i - P_{i+1}) + m_i h_i + m_{i+1} h_i.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hermite {
    /// [a0, a1, a2, a3], each an (x, y) pair.
    pub a: [DVec2; 4],
    /// h_i = u_{i+1} - u_i.
    pub h: f64,
}

/// The curve and its first two derivatives with respect to u at one parameter value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HermitePoint {
    /// P(u).
    pub value: DVec2,
    /// dP/du = (a1 + 2 a2 ū + 3 a3 ū²) / h.
    pub first: DVec2,
    /// d²P/du² = (2 a2 + 6 a3 ū) / h².
    pub second: DVec2,
}
