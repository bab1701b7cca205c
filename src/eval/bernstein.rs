//! Bernstein-form polynomials (GL 1.5 §5.1, equations 5.1–5.2), evaluated
//! in `f64` by de Casteljau's algorithm, with first derivatives for
//! `GL_AUTO_NORMAL`.
//!
//! Takes: control points packed `k` values each (`k` ≤ 4, order ≤
//! `MAX_EVAL_ORDER`) and a parameter in the map's normalised domain (0 to 1
//! inside it; any value extrapolates). Hands on: values and derivatives
//! with respect to that parameter.

use crate::state::eval::MAX_EVAL_ORDER;

/// A point or vector of up to four values.
pub type P4 = [f64; 4];

fn lerp(a: &P4, b: &P4, t: f64) -> P4 {
    std::array::from_fn(|c| a[c] + t * (b[c] - a[c]))
}

/// The curve `Σ B_i^n(t) R_i` of the `points.len()` control points and its
/// derivative `d/dt`.
pub fn curve(points: &[P4], t: f64) -> (P4, P4) {
    let order = points.len().min(MAX_EVAL_ORDER);
    if order <= 1 {
        return (points.first().copied().unwrap_or([0.0; 4]), [0.0; 4]);
    }
    let mut b = [[0.0f64; 4]; MAX_EVAL_ORDER];
    b[..order].copy_from_slice(&points[..order]);
    // Reduce to the two points of degree n − 1; the value lies between them
    // and the derivative is n times their difference.
    for r in 1..order - 1 {
        for i in 0..order - r {
            b[i] = lerp(&b[i], &b[i + 1], t);
        }
    }
    let n = (order - 1) as f64;
    (lerp(&b[0], &b[1], t), std::array::from_fn(|c| n * (b[1][c] - b[0][c])))
}

/// The control points of a map as [`P4`]s: `k` values each, the rest 0.
pub fn points(packed: &[f64], k: usize) -> Vec<P4> {
    packed
        .chunks_exact(k.max(1))
        .map(|p| std::array::from_fn(|c| p.get(c).copied().unwrap_or(0.0)))
        .collect()
}

/// The surface `Σ_i Σ_j B_i^n(u) B_j^m(v) R_ij` (control points with u
/// varying slowest: `R_ij` at `i·vorder + j`) and its partial derivatives
/// `∂/∂u` and `∂/∂v`.
pub fn surface(points: &[P4], uorder: usize, vorder: usize, u: f64, v: f64) -> (P4, P4, P4) {
    let mut values = Vec::with_capacity(uorder);
    let mut dv = Vec::with_capacity(uorder);
    for row in points.chunks_exact(vorder.max(1)).take(uorder) {
        let (p, d) = curve(row, v);
        values.push(p);
        dv.push(d);
    }
    let (p, pu) = curve(&values, u);
    let (pv, _) = curve(&dv, u);
    (p, pu, pv)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Direct Bernstein sums, for comparison.
    fn bernstein(n: usize, i: usize, t: f64) -> f64 {
        let binom = (0..i).fold(1.0, |acc, k| acc * (n - k) as f64 / (k + 1) as f64);
        binom * t.powi(i as i32) * (1.0 - t).powi((n - i) as i32)
    }

    #[test]
    fn curves_match_the_bernstein_sum_and_its_derivative() {
        let pts: Vec<P4> = (0..7).map(|i| [i as f64 * 0.7 - 1.0, (i * i) as f64 * 0.1, 3.0 - i as f64, 1.0]).collect();
        let n = pts.len() - 1;
        for t in [0.0, 0.13, 0.5, 0.91, 1.0] {
            let (p, d) = curve(&pts, t);
            for c in 0..4 {
                let want: f64 = (0..=n).map(|i| bernstein(n, i, t) * pts[i][c]).sum();
                let dwant: f64 = (0..n).map(|i| n as f64 * bernstein(n - 1, i, t) * (pts[i + 1][c] - pts[i][c])).sum();
                assert!((p[c] - want).abs() < 1e-12 && (d[c] - dwant).abs() < 1e-11, "t {t} c {c}");
            }
        }
    }

    #[test]
    fn order_one_is_constant() {
        assert_eq!(curve(&[[1.0, 2.0, 3.0, 4.0]], 0.3), ([1.0, 2.0, 3.0, 4.0], [0.0; 4]));
    }

    #[test]
    fn a_bilinear_patch_has_constant_partials() {
        let pts = [[0.0, 0.0, 0.0, 1.0], [0.0, 2.0, 0.0, 1.0], [3.0, 0.0, 0.0, 1.0], [3.0, 2.0, 0.0, 1.0]];
        let (p, pu, pv) = surface(&pts, 2, 2, 0.25, 0.5);
        assert_eq!(p, [0.75, 1.0, 0.0, 1.0]);
        assert_eq!(pu, [3.0, 0.0, 0.0, 0.0]);
        assert_eq!(pv, [0.0, 2.0, 0.0, 0.0]);
    }
}
