//! Primitive clipping (GL 1.5 §2.12): homogeneous clipping of polygons and
//! lines against the view volume.
//!
//! Takes: clip-space vertices of one primitive. Hands on: the clipped
//! polygon (or segment), with every attribute interpolated linearly in clip
//! space, which is exact (attributes are linear in clip coordinates).
//!
//! Polygons are clipped against the near and far planes always, but against
//! x and y only where they leave a guard band far outside the viewport: the
//! rasterizer's own bounds test does the rest, so ordinary triangles that
//! cross the viewport edge are not cut into pieces. The guard band keeps
//! window coordinates within ±[`GUARD_BAND_PIXELS`], which bounds the
//! rasterizer's fixed-point products. Lines and points are clipped exactly.
//!
//! Plane distances and intersection points are computed in double-double
//! arithmetic ([`dd`]): with coordinates of 1e30, plain `f64` loses the
//! guard band's offset entirely and puts new vertices far from the plane.

mod dd;

use dd::Dd;

use crate::vertex::{slot, Vertex};
use crate::vertex::derived::ViewportMap;

/// Window coordinates never exceed this magnitude after clipping.
pub const GUARD_BAND_PIXELS: f64 = 524_288.0;

/// A clip plane `a·x + b·y + c·z + d·w ≥ 0`.
#[derive(Clone, Copy, Debug)]
pub struct Plane(pub [f64; 4]);

impl Plane {
    /// The signed distance (up to scale) of a vertex, exactly enough that
    /// its sign is right and interpolation can reach the plane.
    #[inline]
    fn distance(&self, v: &Vertex) -> Dd {
        let p = &self.0;
        let c = &v.clip;
        (0..4).fold(Dd::ZERO, |acc, i| acc.add(Dd::product(p[i], c[i])))
    }

    /// Whether the vertex lies strictly inside, decided in plain `f64`
    /// where that is certain: the computed sum of four products is within
    /// `γ₄ · Σ|pᵢcᵢ|` (γ₄ = 4u/(1 − 4u), u = 2⁻⁵³) of the exact distance, so
    /// a sum above `2⁻⁵⁰ · Σ|pᵢcᵢ|` has an exact distance above 0. False
    /// means "not known" ([`Self::distance`] then decides); NaN gives false.
    #[inline]
    fn surely_inside(&self, v: &Vertex) -> bool {
        let p = &self.0;
        let c = &v.clip;
        let terms = [0, 1, 2, 3].map(|i| p[i] * c[i]);
        let sum = ((terms[0] + terms[1]) + terms[2]) + terms[3];
        let size = terms.iter().map(|t| t.abs()).sum::<f64>();
        certainly_positive(sum, size)
    }
}

/// [`Plane::surely_inside`]'s decision from a computed sum of products and
/// the sum of their magnitudes.
#[inline(always)]
fn certainly_positive(sum: f64, size: f64) -> bool {
    sum > size * (1.0 / (1u64 << 50) as f64) && size.is_finite()
}

/// The planes a primitive is clipped against.
#[derive(Clone, Debug)]
pub struct ClipPlanes {
    /// Near, far, and the four x/y planes at the guard band, then the
    /// enabled user clip planes: for polygons.
    pub polygon: Vec<Plane>,
    /// Near, far, the exact view volume's sides, then the user clip planes:
    /// for lines and points.
    pub exact: Vec<Plane>,
    /// The guard band's `g_x`, `g_y`: the x and y planes of `polygon`.
    guard: [f64; 2],
}

impl ClipPlanes {
    /// Guard-band planes for a viewport: |x_ndc| ≤ g_x where the window x
    /// stays inside the band, likewise y.
    /// `user` are the enabled client clip planes (§2.12), already in clip
    /// coordinates.
    pub fn new(vp: &ViewportMap, user: &[Plane]) -> Self {
        let band = |scale: f64, offset: f64| {
            let s = scale.abs().max(0.5);
            ((GUARD_BAND_PIXELS - offset.abs()) / s).max(1.0)
        };
        let gx = band(vp.scale[0], vp.offset[0]);
        let gy = band(vp.scale[1], vp.offset[1]);
        let near = Plane([0.0, 0.0, 1.0, 1.0]);
        let far = Plane([0.0, 0.0, -1.0, 1.0]);
        let mut polygon = vec![
            near,
            far,
            Plane([1.0, 0.0, 0.0, gx]),
            Plane([-1.0, 0.0, 0.0, gx]),
            Plane([0.0, 1.0, 0.0, gy]),
            Plane([0.0, -1.0, 0.0, gy]),
        ];
        let mut exact = vec![
            near,
            far,
            Plane([1.0, 0.0, 0.0, 1.0]),
            Plane([-1.0, 0.0, 0.0, 1.0]),
            Plane([0.0, 1.0, 0.0, 1.0]),
            Plane([0.0, -1.0, 0.0, 1.0]),
        ];
        polygon.extend_from_slice(user);
        exact.extend_from_slice(user);
        ClipPlanes { polygon, exact, guard: [gx, gy] }
    }

    /// [`surely_inside_all`] of `polygon`, with its first six planes in
    /// closed form. Each of them has two nonzero coefficients, and with
    /// finite clip coordinates the other two products are zeros, which
    /// change neither sum, so the closed forms decide as the dot products
    /// do. A coordinate that is not finite makes every plane's magnitude
    /// infinite or NaN, so the answer is then false either way.
    pub fn surely_inside_polygon(&self, v: &Vertex) -> bool {
        let [x, y, z, w] = v.clip;
        if !(x.is_finite() & y.is_finite() & z.is_finite() & w.is_finite()) {
            return false;
        }
        let [gx, gy] = self.guard;
        let (gxw, gyw) = (gx * w, gy * w);
        let standard = certainly_positive(z + w, z.abs() + w.abs())
            & certainly_positive(-z + w, z.abs() + w.abs())
            & certainly_positive(x + gxw, x.abs() + gxw.abs())
            & certainly_positive(-x + gxw, x.abs() + gxw.abs())
            & certainly_positive(y + gyw, y.abs() + gyw.abs())
            & certainly_positive(-y + gyw, y.abs() + gyw.abs());
        standard && surely_inside_all(v, self.polygon.get(6..).unwrap_or(&[]))
    }
}

/// The vertex where the segment from `a` (distance `da`) to `b`
/// (distance `db`) meets the plane: a fraction `da / (da − db)` of the way.
fn intersect(a: &Vertex, b: &Vertex, da: Dd, db: Dd, edge: bool) -> Vertex {
    let t = da.div(da.sub(db));
    let mut v = *a;
    for i in 0..4 {
        let (ca, cb) = (a.clip[i], b.clip[i]);
        v.clip[i] = Dd::from(ca).add(t.mul(Dd::from(cb).sub(Dd::from(ca)))).to_f64();
    }
    let tf = t.to_f64();
    for i in 0..slot::COUNT {
        v.attrs[i] = a.attrs[i] + tf * (b.attrs[i] - a.attrs[i]);
    }
    v.edge = edge;
    v.inside = None;
    v
}

/// Whether the vertex is certainly strictly inside every one of `planes`
/// (decided in plain `f64`; false also means "not known"). A polygon whose
/// vertices all are needs no clipping.
pub fn surely_inside_all(v: &Vertex, planes: &[Plane]) -> bool {
    planes.iter().all(|p| p.surely_inside(v))
}

/// Whether the point lies inside all `planes` (for points, §2.12).
pub fn point_inside(v: &Vertex, planes: &[Plane]) -> bool {
    planes.iter().all(|p| p.surely_inside(v) || p.distance(v).is_non_negative())
}

/// Clips a convex polygon in place (Sutherland–Hodgman). The `edge` flag of
/// each output vertex says whether the edge leaving it is drawn in polygon
/// mode LINE: edges created by clipping are not boundary edges.
/// Returns false when nothing is left.
pub fn clip_polygon(poly: &mut Vec<Vertex>, planes: &[Plane], scratch: &mut Vec<Vertex>) -> bool {
    for plane in planes {
        if poly.len() < 3 {
            return false;
        }
        if poly.iter().all(|v| plane.surely_inside(v)) {
            continue;
        }
        let dist: Vec<Dd> = poly.iter().map(|v| plane.distance(v)).collect();
        if dist.iter().all(|d| d.is_non_negative()) {
            continue;
        }
        if dist.iter().all(|d| !d.is_non_negative()) {
            poly.clear();
            return false;
        }
        scratch.clear();
        let n = poly.len();
        for i in 0..n {
            let j = (i + 1) % n;
            let (a, b) = (&poly[i], &poly[j]);
            let (da, db) = (dist[i], dist[j]);
            let a_in = da.is_non_negative();
            let b_in = db.is_non_negative();
            if a_in {
                scratch.push(*a);
            }
            if a_in != b_in {
                // Interpolate from the inside vertex so that both polygons
                // sharing this edge compute the same point.
                // The edge leaving an entry point runs along the original
                // edge; the one leaving an exit point runs along the plane.
                let v = if a_in { intersect(a, b, da, db, false) } else { intersect(b, a, db, da, a.edge) };
                scratch.push(v);
            }
        }
        std::mem::swap(poly, scratch);
    }
    poly.len() >= 3
}

/// Clips a segment against `planes`; `None` when nothing is left.
pub fn clip_line(a: &Vertex, b: &Vertex, planes: &[Plane]) -> Option<(Vertex, Vertex)> {
    let (mut a, mut b) = (*a, *b);
    for plane in planes {
        if plane.surely_inside(&a) && plane.surely_inside(&b) {
            continue;
        }
        let (da, db) = (plane.distance(&a), plane.distance(&b));
        match (da.is_non_negative(), db.is_non_negative()) {
            (true, true) => {}
            (false, false) => return None,
            (false, true) => a = intersect(&b, &a, db, da, a.edge),
            (true, false) => b = intersect(&a, &b, da, db, b.edge),
        }
    }
    Some((a, b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::clear::PixelRect;
    use proptest::prelude::*;

    /// A clip coordinate: ordinary values, zeros of both signs, values at
    /// the extremes of `f64`, infinities and NaN.
    fn coordinate() -> impl Strategy<Value = f64> {
        prop_oneof![
            4 => -4.0f64..4.0,
            2 => -1e6f64..1e6,
            1 => Just(0.0),
            1 => Just(-0.0),
            1 => Just(1.0),
            1 => Just(f64::MAX),
            1 => Just(-1e300),
            1 => Just(f64::INFINITY),
            1 => Just(f64::NEG_INFINITY),
            1 => Just(f64::NAN),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(4000))]
        #[test]
        fn closed_form_polygon_test_decides_as_the_plane_dot_products(
            clip in proptest::array::uniform4(coordinate()),
            // Equal coordinates put a vertex exactly on a plane; the
            // others put it a few ulps inside, where the decision turns on
            // the magnitudes.
            tie in 0usize..9,
            ulps in 1u32..16,
            side in prop_oneof![Just(1.0f64), Just(-1.0)],
            scale in proptest::array::uniform2(prop_oneof![Just(0.25f64), 0.5f64..4096.0, Just(1e7)]),
            offset in proptest::array::uniform2(-1e6f64..1e6),
            user in proptest::collection::vec(proptest::array::uniform4(-2.0f64..2.0), 0..3),
        ) {
            let vp = ViewportMap { scale: [scale[0], scale[1], 0.5], offset: [offset[0], offset[1], 0.5], rect: PixelRect { x0: 0, y0: 0, x1: 1, y1: 1 } };
            let user: Vec<Plane> = user.into_iter().map(Plane).collect();
            let planes = ClipPlanes::new(&vp, &user);
            let [gx, gy] = planes.guard;
            let mut clip = clip;
            let near = 1.0 - ulps as f64 * f64::EPSILON;
            match tie {
                0 => clip[2] = clip[3],
                1 => clip[2] = -clip[3],
                2 => clip[0] = -clip[3],
                3 => clip[2] = side * clip[3] * near,
                4 => clip[0] = side * gx * clip[3] * near,
                5 => clip[1] = side * gy * clip[3] * near,
                _ => {}
            }
            let v = Vertex { clip, attrs: [0.0; slot::COUNT], edge: true, inside: None };
            prop_assert_eq!(planes.surely_inside_polygon(&v), surely_inside_all(&v, &planes.polygon));
        }
    }
}
