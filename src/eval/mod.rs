//! Evaluators (GL 1.5 §5.1): `glMap1`/`glMap2` define polynomial maps,
//! `glEvalCoord` evaluates the enabled ones and issues the vertex they
//! give, `glMapGrid`/`glEvalPoint`/`glEvalMesh` step through a grid.
//!
//! Contract:
//!
//! * **Takes** control points already read from client memory (the C
//!   boundary gathers them by [`map1_layout`]/[`map2_layout`], which also
//!   validate the arguments) and domain coordinates in `f64`.
//! * **Hands on** one vertex per `glEvalCoord` to the vertex stage
//!   ([`Context::vertex_with`]), with the evaluated colour, normal and
//!   texture coordinates (unit 0) in place of the current ones. As the
//!   reference pages say (and Mesa does), evaluated values do not update
//!   the current colour, normal or texture coordinates; with
//!   `GL_COLOR_MATERIAL` the evaluated colour reaches the material of that
//!   vertex only. Index maps are accepted and kept, but a colour-index
//!   value has no effect in RGBA mode, the only mode softgl has.
//! * **Reads and writes** [`crate::state::eval::EvalState`].
//! * Evaluation is in `f64` ([`bernstein`]). With `GL_AUTO_NORMAL` and a
//!   two-dimensional vertex map, the normal is `m/‖m‖` with
//!   `m = ∂q/∂u × ∂q/∂v` (for `MAP2_VERTEX_4`, `q` is the projected
//!   point `(x, y, z)/w`); it replaces a `MAP2_NORMAL` value. A vertex
//!   map must be enabled for `glEvalCoord` to do anything.
//! * `glEvalMesh` is exactly the `glBegin`/`glEvalCoord`/`glEnd` loops of
//!   §5.1 (`LINE_STRIP` for `EvalMesh1(GL_LINE)`, `QUAD_STRIP` rows for
//!   `EvalMesh2(GL_FILL)`); grid coordinate `i` is `i·Δu + u1`, and exactly
//!   `u2` for `i = n`, as the spec requires.

pub mod bernstein;

use bernstein::P4;

use crate::context::Context;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::state::eval::{map_index, values_per_point, which, Grid, Map, MAX_EVAL_ORDER};
use crate::state::GlResult;

/// Vertices one `glEvalMesh` may generate, and the longest strip it may
/// hold until its `glEnd`: beyond these the call records
/// `GL_OUT_OF_MEMORY` instead of running for hours or exhausting memory.
const MAX_MESH_VERTICES: i64 = 1 << 26;
const MAX_MESH_STRIP: i64 = 1 << 20;

/// The layout of a `glMap1` call: values per control point and the element
/// offset of each control point in `points`, after the §5.1 checks
/// (`GL_INVALID_ENUM` for the target, `GL_INVALID_VALUE` for `u1 = u2`,
/// `stride < k`, or an order outside `1..=GL_MAX_EVAL_ORDER`).
pub fn map1_layout(target: GLenum, u1: f64, u2: f64, stride: i32, order: i32) -> GlResult<(usize, Vec<usize>)> {
    let k = values_per_point(map_index(target, 1).ok_or(GL_INVALID_ENUM)?);
    check_axis(u1, u2, stride, order, k)?;
    Ok((k, (0..order as usize).map(|i| i * stride as usize).collect()))
}

/// The layout of a `glMap2` call, as [`map1_layout`] for both axes;
/// control points come u-major (`i·ustride + j·vstride`).
#[allow(clippy::too_many_arguments)]
pub fn map2_layout(target: GLenum, u1: f64, u2: f64, ustride: i32, uorder: i32, v1: f64, v2: f64, vstride: i32, vorder: i32) -> GlResult<(usize, Vec<usize>)> {
    let k = values_per_point(map_index(target, 2).ok_or(GL_INVALID_ENUM)?);
    check_axis(u1, u2, ustride, uorder, k)?;
    check_axis(v1, v2, vstride, vorder, k)?;
    let (us, vs) = (ustride as usize, vstride as usize);
    Ok((k, (0..uorder as usize).flat_map(|i| (0..vorder as usize).map(move |j| i * us + j * vs)).collect()))
}

fn check_axis(a: f64, b: f64, stride: i32, order: i32, k: usize) -> GlResult {
    if a == b || stride < k as i32 || order < 1 || order as usize > MAX_EVAL_ORDER {
        return Err(GL_INVALID_VALUE);
    }
    Ok(())
}

/// Grid coordinate `i` of `n` segments over `[a, b]`: `i·Δ + a`, exactly
/// `b` at `i = n` (§5.1).
pub fn grid_coord(i: i32, n: i32, a: f64, b: f64) -> f64 {
    if i == n {
        b
    } else {
        i as f64 * ((b - a) / n as f64) + a
    }
}

/// The map of one target, for `glGetMap`: (dimensions, map).
fn find_map(e: &crate::state::eval::EvalState, target: GLenum) -> GlResult<(usize, &Map, usize)> {
    for dims in [1, 2] {
        if let Some(i) = map_index(target, dims) {
            return Ok((dims, &e.maps(dims)[i], values_per_point(i)));
        }
    }
    Err(GL_INVALID_ENUM)
}

/// Evaluates one map at `(u, v)` (v ignored for curves): value and the
/// partial derivatives with respect to u and v (not the normalised ones).
fn evaluate(m: &Map, k: usize, dims: usize, u: f64, v: f64) -> (P4, P4, P4) {
    let pts = bernstein::points(&m.points, k);
    let [u1, u2, v1, v2] = m.domain;
    let (su, sv) = (1.0 / (u2 - u1), 1.0 / (v2 - v1));
    let un = (u - u1) * su;
    if dims == 1 {
        let (p, d) = bernstein::curve(&pts, un);
        return (p, d.map(|x| x * su), [0.0; 4]);
    }
    let (p, pu, pv) = bernstein::surface(&pts, m.order[0], m.order[1], un, (v - v1) * sv);
    (p, pu.map(|x| x * su), pv.map(|x| x * sv))
}

/// The analytic normal of §5.1 from a surface point and its partials: for
/// four-component points, of the projection `(x, y, z)/w` (its partials by
/// the quotient rule, up to the positive factor `1/w²`).
fn auto_normal(p: &P4, pu: &P4, pv: &P4, homogeneous: bool) -> [f64; 3] {
    let proj = |d: &P4| -> [f64; 3] {
        if homogeneous {
            std::array::from_fn(|c| d[c] * p[3] - p[c] * d[3])
        } else {
            [d[0], d[1], d[2]]
        }
    };
    let (a, b) = (proj(pu), proj(pv));
    let m = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let len = (m[0] * m[0] + m[1] * m[1] + m[2] * m[2]).sqrt();
    if len > 0.0 && len.is_finite() {
        m.map(|x| x / len)
    } else {
        m
    }
}

impl Context {
    /// `glMap1{fd}` with the control points gathered by [`map1_layout`].
    pub fn map1(&mut self, target: GLenum, u1: f64, u2: f64, stride: i32, order: i32, points: &[f64]) -> GlResult {
        let (k, _) = map1_layout(target, u1, u2, stride, order)?;
        self.store_map(target, 1, [order as usize, 1], [u1, u2, 0.0, 1.0], k, points)
    }

    /// `glMap2{fd}` with the control points gathered by [`map2_layout`].
    #[allow(clippy::too_many_arguments)]
    pub fn map2(&mut self, target: GLenum, u: (f64, f64, i32, i32), v: (f64, f64, i32, i32), points: &[f64]) -> GlResult {
        let (k, _) = map2_layout(target, u.0, u.1, u.2, u.3, v.0, v.1, v.2, v.3)?;
        self.store_map(target, 2, [u.3 as usize, v.3 as usize], [u.0, u.1, v.0, v.1], k, points)
    }

    fn store_map(&mut self, target: GLenum, dims: usize, order: [usize; 2], domain: [f64; 4], k: usize, points: &[f64]) -> GlResult {
        // Maps are defined on texture unit 0 only (GL 1.3 §F.2.13, as Mesa).
        if self.state.transform.active_texture != 0 {
            return Err(GL_INVALID_OPERATION);
        }
        if points.len() != order[0] * order[1] * k {
            return Err(GL_INVALID_VALUE);
        }
        let i = map_index(target, dims).ok_or(GL_INVALID_ENUM)?;
        self.state.eval.maps_mut(dims)[i] = Map { order, domain, points: points.to_vec() };
        Ok(())
    }

    /// `glGetMap{ifd}v`: the values of `GL_COEFF`, `GL_ORDER` or `GL_DOMAIN`.
    pub fn get_map(&self, target: GLenum, query: GLenum) -> GlResult<Vec<f64>> {
        let (dims, m, _) = find_map(&self.state.eval, target)?;
        Ok(match query {
            GL_COEFF => m.points.clone(),
            GL_ORDER => m.order[..dims].iter().map(|&o| o as f64).collect(),
            GL_DOMAIN => m.domain[..2 * dims].to_vec(),
            _ => return Err(GL_INVALID_ENUM),
        })
    }

    /// `glMapGrid1`/`glMapGrid2`: `GL_INVALID_VALUE` for a segment count
    /// below 1 (as Mesa; the spec names no error).
    pub fn map_grid(&mut self, dims: usize, segments: [i32; 2], domain: [f64; 4]) -> GlResult {
        if segments[..dims].iter().any(|&n| n < 1) {
            return Err(GL_INVALID_VALUE);
        }
        let g = if dims == 1 { &mut self.state.eval.grid1 } else { &mut self.state.eval.grid2 };
        *g = Grid { segments, domain };
        Ok(())
    }

    /// `glEvalCoord1`/`glEvalCoord2` (`v` is ignored for `dims` 1).
    pub fn eval_coord(&mut self, dims: usize, u: f64, v: f64) -> GlResult {
        let e = &self.state.eval;
        let (maps, on) = if dims == 1 { (&e.map1, &e.enables.map1) } else { (&e.map2, &e.enables.map2) };
        let vertex_map = if on[which::VERTEX_4] {
            which::VERTEX_4
        } else if on[which::VERTEX_3] {
            which::VERTEX_3
        } else {
            return Ok(());
        };
        let eval = |i: usize| evaluate(&maps[i], values_per_point(i), dims, u, v);
        let mut cur = self.state.current.clone();
        if on[which::COLOR_4] {
            cur.color = eval(which::COLOR_4).0.map(|x| x as f32);
        }
        if on[which::NORMAL] {
            let n = eval(which::NORMAL).0;
            cur.normal = [n[0] as f32, n[1] as f32, n[2] as f32];
        }
        // The texture map of most coordinates wins; the others keep their
        // Table 5.1 defaults.
        if let Some(t) = (which::TEXTURE_COORD_1..=which::TEXTURE_COORD_4).rev().find(|&t| on[t]) {
            let n = t - which::TEXTURE_COORD_1 + 1;
            let s = eval(t).0;
            cur.tex_coords[0] = std::array::from_fn(|c| if c < n { s[c] as f32 } else if c == 3 { 1.0 } else { 0.0 });
        }
        let (p, pu, pv) = eval(vertex_map);
        let homogeneous = vertex_map == which::VERTEX_4;
        if dims == 2 && e.enables.auto_normal {
            cur.normal = auto_normal(&p, &pu, &pv, homogeneous).map(|x| x as f32);
        }
        let w = if homogeneous { p[3] } else { 1.0 };
        self.vertex_with([p[0] as f32, p[1] as f32, p[2] as f32, w as f32], Some(&cur))
    }

    /// `glEvalPoint1(i)`/`glEvalPoint2(i, j)`: `glEvalCoord` at grid point
    /// (i, j) of the last `glMapGrid`.
    pub fn eval_point(&mut self, dims: usize, i: i32, j: i32) -> GlResult {
        let (u, v) = self.grid_point(dims, i, j);
        self.eval_coord(dims, u, v)
    }

    fn grid_point(&self, dims: usize, i: i32, j: i32) -> (f64, f64) {
        let g = if dims == 1 { self.state.eval.grid1 } else { self.state.eval.grid2 };
        let [u1, u2, v1, v2] = g.domain;
        (grid_coord(i, g.segments[0], u1, u2), grid_coord(j, g.segments[1], v1, v2))
    }

    /// `glEvalMesh1(mode, i1, i2)`: `POINTS` or one `LINE_STRIP` through
    /// grid points i1..=i2.
    pub fn eval_mesh1(&mut self, mode: GLenum, i1: i32, i2: i32) -> GlResult {
        let prim = match mode {
            GL_POINT => GL_POINTS,
            GL_LINE => GL_LINE_STRIP,
            _ => return Err(GL_INVALID_ENUM),
        };
        let n = span(i1, i2);
        if n > MAX_MESH_VERTICES || (prim != GL_POINTS && n > MAX_MESH_STRIP) {
            return Err(GL_OUT_OF_MEMORY);
        }
        self.begin(prim)?;
        for i in i1..=i2 {
            self.eval_point(1, i, 0)?;
        }
        self.end()
    }

    /// `glEvalMesh2(mode, i1, i2, j1, j2)`, exactly the loops of §5.1.
    pub fn eval_mesh2(&mut self, mode: GLenum, i1: i32, i2: i32, j1: i32, j2: i32) -> GlResult {
        let (ni, nj) = (span(i1, i2), span(j1, j2));
        let (total, strip) = match mode {
            GL_FILL => (2 * ni * nj, 2 * ni),
            GL_LINE => (2 * ni * nj, ni.max(nj)),
            GL_POINT => (ni * nj, 0),
            _ => return Err(GL_INVALID_ENUM),
        };
        if total > MAX_MESH_VERTICES || strip > MAX_MESH_STRIP {
            return Err(GL_OUT_OF_MEMORY);
        }
        match mode {
            GL_FILL => {
                for j in j1..j2 {
                    self.begin(GL_QUAD_STRIP)?;
                    for i in i1..=i2 {
                        self.eval_point(2, i, j)?;
                        self.eval_point(2, i, j + 1)?;
                    }
                    self.end()?;
                }
            }
            GL_LINE => {
                for j in j1..=j2 {
                    self.begin(GL_LINE_STRIP)?;
                    for i in i1..=i2 {
                        self.eval_point(2, i, j)?;
                    }
                    self.end()?;
                }
                for i in i1..=i2 {
                    self.begin(GL_LINE_STRIP)?;
                    for j in j1..=j2 {
                        self.eval_point(2, i, j)?;
                    }
                    self.end()?;
                }
            }
            _ => {
                self.begin(GL_POINTS)?;
                for j in j1..=j2 {
                    for i in i1..=i2 {
                        self.eval_point(2, i, j)?;
                    }
                }
                self.end()?;
            }
        }
        Ok(())
    }
}

/// Grid points in `a..=b` (0 when b < a).
fn span(a: i32, b: i32) -> i64 {
    (b as i64 - a as i64 + 1).max(0)
}
