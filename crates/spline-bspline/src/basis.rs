//! The B-spline basis functions N_{i,p}(u) by the Cox–de Boor recursion, and their derivatives.
//!
//! N_{i,0}(u) = 1 if u_i <= u < u_{i+1}, else 0;
//! N_{i,p}(u) = (u - u_i)/(u_{i+p} - u_i) N_{i,p-1}(u) + (u_{i+p+1} - u)/(u_{i+p+1} - u_{i+1}) N_{i+1,p-1}(u),
//! a fraction with a zero denominator counting as 0 (its N is zero then).

/// The p + 1 basis functions that can be nonzero on span k (u_k <= u < u_{k+1}):
/// `values[r]` = N_{k-p+r,p}(u), r = 0..=p, by the triangular form of Cox–de Boor (The NURBS Book,
/// A2.2), which never divides by zero on a span of positive length. They sum to 1.
#[must_use]
pub fn nonzero_basis(knots: &[f64], degree: usize, span: usize, u: f64) -> Vec<f64> {
    basis_derivatives(knots, degree, span, u, 0).remove(0)
}

/// The basis functions and their derivatives on span k: `result[d][r]` = d^d/du^d N_{k-p+r,p}(u)
/// for d = 0..=order, r = 0..=p (The NURBS Book, A2.3: the Cox–de Boor table of the functions of
/// degree 0..p, then N'_{i,p} = p (N_{i,p-1}/(u_{i+p} - u_i) - N_{i+1,p-1}/(u_{i+p+1} - u_{i+1})),
/// applied `order` times). Derivatives above p are 0.
#[must_use]
pub fn basis_derivatives(
    knots: &[f64],
    degree: usize,
    span: usize,
    u: f64,
    order: usize,
) -> Vec<Vec<f64>> {
    let p = degree;
    // ndu[j][r] for r <= j: the knot differences; ndu[r][j] for r <= j: N_{span-j+r, j}(u).
    let mut ndu = vec![vec![0.0; p + 1]; p + 1];
    let mut left = vec![0.0; p + 1];
    let mut right = vec![0.0; p + 1];
    ndu[0][0] = 1.0;
    for j in 1..=p {
        left[j] = u - knots[span + 1 - j];
        right[j] = knots[span + j] - u;
        let mut saved = 0.0;
        for r in 0..j {
            ndu[j][r] = right[r + 1] + left[j - r];
            let temp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    let mut result = vec![vec![0.0; p + 1]; order + 1];
    for (r, value) in result[0].iter_mut().enumerate() {
        *value = ndu[r][p];
    }
    let highest = order.min(p);
    for r in 0..=p {
        // a[s][j]: the coefficients of the derivative as a combination of the N_{.,p-k}.
        let mut a = [vec![0.0; p + 1], vec![0.0; p + 1]];
        let (mut s1, mut s2) = (0, 1);
        a[0][0] = 1.0;
        for k in 1..=highest {
            let mut d = 0.0;
            let pk = p - k;
            if r >= k {
                let rk = r - k;
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                d = a[s2][0] * ndu[rk][pk];
            }
            let j1 = if r >= k - 1 { 1 } else { k - r };
            let j2 = if r <= pk + 1 { k - 1 } else { p - r };
            for j in j1..=j2 {
                // rk + j >= 0 here: j >= k - r.
                let index = r + j - k;
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][index];
                d += a[s2][j] * ndu[index][pk];
            }
            if r <= pk {
                a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                d += a[s2][k] * ndu[r][pk];
            }
            result[k][r] = d;
            core::mem::swap(&mut s1, &mut s2);
        }
    }
    let mut factor = p as f64;
    for (k, row) in result.iter_mut().enumerate().skip(1).take(highest) {
        for value in row.iter_mut() {
            *value *= factor;
        }
        factor *= (p - k) as f64;
    }
    result
}

/// One basis function N_{i,p}(u) straight from the Cox–de Boor recursion (the plot's and the
/// exercise's definition): every N_{j,0} of the support, then degree by degree up to p.
/// Half-open spans, except that u = the last knot counts in the last span of positive length, as
/// on the curve. O(p²).
#[must_use]
pub fn basis_function(knots: &[f64], i: usize, degree: usize, u: f64) -> f64 {
    cox_de_boor_table(knots, i, degree, u)
        .pop()
        .and_then(|row| row.first().copied())
        .unwrap_or(0.0)
}

/// The Cox–de Boor table of N_{i,p}(u): row q (degree q = 0..=p) holds N_{i+r,q}(u) for
/// r = 0..=p-q, each from the two below it:
/// N_{j,q} = (u - u_j)/(u_{j+q} - u_j) N_{j,q-1} + (u_{j+q+1} - u)/(u_{j+q+1} - u_{j+1}) N_{j+1,q-1}.
#[must_use]
pub fn cox_de_boor_table(knots: &[f64], i: usize, degree: usize, u: f64) -> Vec<Vec<f64>> {
    let last = knots.len() - 1;
    // The last span of positive length takes its right end too.
    let closing_span = (0..last).rev().find(|&j| knots[j] < knots[j + 1]);
    let degree_zero = |j: usize| {
        let inside = knots[j] <= u && u < knots[j + 1];
        let at_end = Some(j) == closing_span && u == knots[j + 1];
        if inside || at_end {
            1.0
        } else {
            0.0
        }
    };
    let mut table = vec![(i..=i + degree).map(degree_zero).collect::<Vec<f64>>()];
    for q in 1..=degree {
        let below = &table[q - 1];
        let row = (0..=degree - q)
            .map(|r| {
                let j = i + r;
                ratio(u - knots[j], knots[j + q] - knots[j]) * below[r]
                    + ratio(knots[j + q + 1] - u, knots[j + q + 1] - knots[j + 1]) * below[r + 1]
            })
            .collect();
        table.push(row);
    }
    table
}

/// a / b, with 0/0 (and anything over 0) taken as 0: the convention of Cox–de Boor.
fn ratio(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        0.0
    } else {
        a / b
    }
}
