//! Evaluators (GL 1.5 §5.1) through the C ABI: evaluated values against an
//! independent Bernstein sum, `glEvalMesh` against the `glEvalCoord` loops
//! the spec gives, `GL_AUTO_NORMAL` through lighting, display lists,
//! state, queries and errors.
//!
//! Values are read back through feedback (`GL_4D_COLOR_TEXTURE`), which
//! reports texture unit 0's coordinates as the vertex carried them.

mod common;
use common::*;
use softgl::*;

/// A small deterministic generator of values in [-10, 10).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 20.0 - 10.0
    }
}

fn binomial(n: usize, i: usize) -> f64 {
    (0..i).fold(1.0, |acc, k| acc * (n - k) as f64 / (k + 1) as f64)
}

/// The i-th Bernstein polynomial of degree n, summed directly.
fn bernstein(n: usize, i: usize, t: f64) -> f64 {
    binomial(n, i) * t.powi(i as i32) * (1.0 - t).powi((n - i) as i32)
}

/// Σ_i Σ_j B_i(u') B_j(v') R_ij over points laid out `i·vorder + j`.
fn surface(points: &[[f64; 4]], uorder: usize, vorder: usize, u: f64, v: f64) -> [f64; 4] {
    let mut out = [0.0; 4];
    for i in 0..uorder {
        for j in 0..vorder {
            let b = bernstein(uorder - 1, i, u) * bernstein(vorder - 1, j, v);
            for c in 0..4 {
                out[c] += b * points[i * vorder + j][c];
            }
        }
    }
    out
}

fn error() -> GLenum {
    glGetError()
}

/// Feedback of `draw` in `GL_4D_COLOR_TEXTURE` (at most `n` values).
fn feedback(n: usize, draw: impl FnOnce()) -> Vec<f32> {
    let mut buf = vec![0.0f32; n];
    unsafe { glFeedbackBuffer(n as GLsizei, GL_4D_COLOR_TEXTURE, buf.as_mut_ptr()) };
    glRenderMode(GL_FEEDBACK);
    draw();
    let count = glRenderMode(GL_RENDER);
    assert!(count >= 0, "feedback overflowed");
    buf.truncate(count as usize);
    buf
}

/// The texture coordinates of each point in a feedback stream of points.
fn point_tex_coords(fb: &[f32]) -> Vec<[f32; 4]> {
    fb.chunks(13)
        .map(|c| {
            assert_eq!(c[0], GL_POINT_TOKEN as f32);
            [c[9], c[10], c[11], c[12]]
        })
        .collect()
}

/// A vertex map that keeps every point at the origin (so it is never
/// clipped), and the texture map to be checked.
fn origin_vertex_map(dims: usize) {
    let origin = [0.0f32; 3];
    unsafe {
        if dims == 1 {
            glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 1, origin.as_ptr());
            glEnable(GL_MAP1_VERTEX_3);
        } else {
            glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 1, 0.0, 1.0, 3, 1, origin.as_ptr());
            glEnable(GL_MAP2_VERTEX_3);
        }
    }
}

/// Bound: the evaluation is f64 and the value then rounds to f32 once, so
/// the error is within 4 f32 ulps of the largest control point (10).
const BOUND: f64 = 4.0 * 10.0 / 8_388_608.0;

#[test]
fn map2_values_match_an_independent_bernstein_sum_for_random_control_points() {
    let _o = Offscreen::new(8, 8);
    let mut rng = Lcg(7);
    origin_vertex_map(2);
    glEnable(GL_MAP2_TEXTURE_COORD_4);
    for (uorder, vorder) in [(1, 1), (2, 3), (4, 4), (7, 2), (12, 9)] {
        // A u stride with room for junk between points, as the spec allows.
        let (ustride, vstride) = (vorder * 5, 5);
        let mut data = vec![f64::NAN; uorder * vorder * 5];
        let mut pts = Vec::new();
        for i in 0..uorder {
            for j in 0..vorder {
                let p = [rng.next(), rng.next(), rng.next(), rng.next()];
                data[i * ustride + j * vstride..][..4].copy_from_slice(&p);
                pts.push(p);
            }
        }
        let (u1, u2, v1, v2) = (-1.5, 2.0, 3.0, 0.5);
        unsafe { glMap2d(GL_MAP2_TEXTURE_COORD_4, u1, u2, ustride as i32, uorder as i32, v1, v2, vstride as i32, vorder as i32, data.as_ptr()) };
        assert_eq!(error(), GL_NO_ERROR);
        // Parameters inside the domain, where the value is a convex
        // combination of the control points.
        let params: Vec<(f64, f64)> = (0..40).map(|_| (u1 + (u2 - u1) * (rng.next() + 10.0) / 20.0, v1 + (v2 - v1) * (rng.next() + 10.0) / 20.0)).collect();
        let fb = feedback(13 * params.len(), || {
            glBegin(GL_POINTS);
            for &(u, v) in &params {
                glEvalCoord2d(u, v);
            }
            glEnd();
        });
        for (got, &(u, v)) in point_tex_coords(&fb).iter().zip(&params) {
            let want = surface(&pts, uorder, vorder, (u - u1) / (u2 - u1), (v - v1) / (v2 - v1));
            for c in 0..4 {
                assert!((got[c] as f64 - want[c]).abs() <= BOUND, "order {uorder}x{vorder} at ({u}, {v}): {got:?} vs {want:?}");
            }
        }
    }
}

#[test]
fn map1_values_match_an_independent_bernstein_sum_for_random_control_points() {
    let _o = Offscreen::new(8, 8);
    let mut rng = Lcg(99);
    origin_vertex_map(1);
    glEnable(GL_MAP1_TEXTURE_COORD_4);
    for order in [1usize, 2, 3, 8, 20, 30] {
        let pts: Vec<[f64; 4]> = (0..order).map(|_| [rng.next(), rng.next(), rng.next(), rng.next()]).collect();
        let data: Vec<f32> = pts.iter().flat_map(|p| [p[0] as f32, p[1] as f32, p[2] as f32, p[3] as f32, 0.0, 0.0]).collect();
        unsafe { glMap1f(GL_MAP1_TEXTURE_COORD_4, 2.0, -2.0, 6, order as i32, data.as_ptr()) };
        assert_eq!(error(), GL_NO_ERROR);
        let us: Vec<f32> = (0..30).map(|k| 2.0 - 4.0 * k as f32 / 29.0).collect();
        let fb = feedback(13 * us.len(), || {
            glBegin(GL_POINTS);
            for &u in &us {
                glEvalCoord1f(u);
            }
            glEnd();
        });
        for (got, &u) in point_tex_coords(&fb).iter().zip(&us) {
            let t = (u as f64 - 2.0) / -4.0;
            for c in 0..4 {
                let want: f64 = (0..order).map(|i| bernstein(order - 1, i, t) * pts[i][c] as f32 as f64).sum();
                assert!((got[c] as f64 - want).abs() <= BOUND, "order {order} at {u}: {} vs {want}", got[c]);
            }
        }
    }
}

#[test]
fn vertex_4_maps_are_projected_and_texture_maps_fill_missing_coordinates() {
    let o = Offscreen::new(100, 100);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    // A rational line from (-0.5, 0) (w 1) to (1.0, 0.5) (w 2): window
    // x = (x/w + 1)·50.
    let p = [-0.5f32, 0.0, 0.0, 1.0, 2.0, 1.0, 0.0, 2.0];
    let t = [0.25f32, 0.75];
    unsafe {
        glMap1f(GL_MAP1_VERTEX_4, 0.0, 1.0, 4, 2, p.as_ptr());
        glMap1f(GL_MAP1_TEXTURE_COORD_1, 0.0, 1.0, 1, 2, t.as_ptr());
    }
    glEnable(GL_MAP1_VERTEX_4);
    glEnable(GL_MAP1_VERTEX_3); // VERTEX_4 takes precedence
    glEnable(GL_MAP1_TEXTURE_COORD_1);
    glTexCoord4f(9.0, 9.0, 9.0, 9.0);
    let fb = feedback(13, || {
        glBegin(GL_POINTS);
        glEvalCoord1f(0.5);
        glEnd();
    });
    // At u = 0.5: (0.75, 0.5, 0, 1.5) → ndc (0.5, 1/3); s = 0.5, t r q defaults.
    assert_eq!(fb.len(), 13);
    assert!((fb[1] - 75.0).abs() < 1e-3 && (fb[2] - (1.0 + 1.0 / 3.0) * 50.0).abs() < 1e-3, "{fb:?}");
    assert!((fb[4] - 1.5).abs() < 1e-6, "clip w {}", fb[4]);
    assert_eq!(&fb[9..13], &[0.5, 0.0, 0.0, 1.0]);
    drop(o);
}

#[test]
fn evaluated_values_do_not_change_the_current_attributes() {
    let _o = Offscreen::new(8, 8);
    let c = [0.1f32, 0.2, 0.3, 0.4, 0.9, 0.8, 0.7, 0.6];
    let n = [1.0f32, 0.0, 0.0, 0.0, 1.0, 0.0];
    let v = [0.0f32, 0.0, 0.0, 0.5, 0.5, 0.0];
    unsafe {
        glMap1f(GL_MAP1_COLOR_4, 0.0, 1.0, 4, 2, c.as_ptr());
        glMap1f(GL_MAP1_NORMAL, 0.0, 1.0, 3, 2, n.as_ptr());
        glMap1f(GL_MAP1_TEXTURE_COORD_2, 0.0, 1.0, 3, 2, n.as_ptr());
        glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, v.as_ptr());
    }
    for m in [GL_MAP1_COLOR_4, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_2, GL_MAP1_VERTEX_3] {
        glEnable(m);
    }
    glColor4f(0.5, 0.5, 0.5, 0.5);
    glNormal3f(0.0, 0.0, 1.0);
    glTexCoord2f(3.0, 4.0);
    glBegin(GL_LINES);
    glEvalCoord1f(0.3);
    glEvalCoord1f(0.7);
    glEnd();
    let mut got = [0.0f32; 4];
    unsafe {
        glGetFloatv(GL_CURRENT_COLOR, got.as_mut_ptr());
        assert_eq!(got, [0.5; 4]);
        glGetFloatv(GL_CURRENT_NORMAL, got.as_mut_ptr());
        assert_eq!(&got[..3], &[0.0, 0.0, 1.0]);
        glGetFloatv(GL_CURRENT_TEXTURE_COORDS, got.as_mut_ptr());
        assert_eq!(got, [3.0, 4.0, 0.0, 1.0]);
    }
    assert_eq!(error(), GL_NO_ERROR);
}

// ---------------------------------------------------------------- meshes

const W: i32 = 64;
const H: i32 = 64;

/// A curved, lit, coloured 4×4 Bézier patch over the window, defined on
/// the domain [0, 1]² (u) and [−1, 2] (v).
fn patch_state(o: &Offscreen) {
    o.pixel_projection();
    glClearColor(0.0, 0.0, 0.2, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    let mut pts = Vec::new();
    for i in 0..4 {
        for j in 0..4 {
            let z = if (1..3).contains(&i) && (1..3).contains(&j) { 0.8 } else { -0.3 * (i as f32 - j as f32) / 3.0 };
            pts.extend_from_slice(&[6.0 + 17.0 * i as f32, 5.0 + 18.0 * j as f32, z]);
        }
    }
    let colors: Vec<f32> = (0..4).flat_map(|k| [k as f32 / 3.0, 1.0 - k as f32 / 3.0, 0.5, 1.0]).collect();
    unsafe {
        glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 12, 4, -1.0, 2.0, 3, 4, pts.as_ptr());
        glMap2f(GL_MAP2_COLOR_4, 0.0, 1.0, 8, 2, -1.0, 2.0, 4, 2, colors.as_ptr());
    }
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    let pos = [0.3f32, 0.4, 1.0, 0.0];
    unsafe { glLightfv(GL_LIGHT0, GL_POSITION, pos.as_ptr()) };
}

/// Grid coordinate `i` of `n` segments over [a, b], as §5.1 defines it:
/// `i·Δ + a`, and exactly `b` for `i = n`.
fn grid(i: i32, n: i32, a: f64, b: f64) -> f64 {
    if i == n {
        b
    } else {
        i as f64 * ((b - a) / n as f64) + a
    }
}

/// The loops §5.1 gives for `glEvalMesh2(mode, i1, i2, j1, j2)` over the
/// grid (n, u1, u2) × (m, v1, v2), written out by hand.
fn mesh2_by_hand(mode: GLenum, (i1, i2, j1, j2): (i32, i32, i32, i32), (n, u1, u2): (i32, f64, f64), (m, v1, v2): (i32, f64, f64)) {
    let e = |i: i32, j: i32| glEvalCoord2d(grid(i, n, u1, u2), grid(j, m, v1, v2));
    match mode {
        GL_FILL => {
            for j in j1..j2 {
                glBegin(GL_QUAD_STRIP);
                for i in i1..=i2 {
                    e(i, j);
                    e(i, j + 1);
                }
                glEnd();
            }
        }
        GL_LINE => {
            for j in j1..=j2 {
                glBegin(GL_LINE_STRIP);
                for i in i1..=i2 {
                    e(i, j);
                }
                glEnd();
            }
            for i in i1..=i2 {
                glBegin(GL_LINE_STRIP);
                for j in j1..=j2 {
                    e(i, j);
                }
                glEnd();
            }
        }
        _ => {
            glBegin(GL_POINTS);
            for j in j1..=j2 {
                for i in i1..=i2 {
                    e(i, j);
                }
            }
            glEnd();
        }
    }
}

fn image(draw: impl FnOnce(&Offscreen)) -> Vec<u8> {
    let o = Offscreen::new(W, H);
    patch_state(&o);
    draw(&o);
    assert_eq!(error(), GL_NO_ERROR);
    glFinish();
    o.buf.clone()
}

#[test]
fn eval_mesh2_equals_the_hand_written_eval_coord_loops_byte_for_byte() {
    let ranges = (1, 11, 0, 7);
    for mode in [GL_FILL, GL_LINE, GL_POINT] {
        let mesh = image(|_| {
            glMapGrid2d(12, 0.0, 1.0, 7, -1.0, 2.0);
            glEvalMesh2(mode, ranges.0, ranges.1, ranges.2, ranges.3);
        });
        let hand = image(|_| mesh2_by_hand(mode, ranges, (12, 0.0, 1.0), (7, -1.0, 2.0)));
        assert!(mesh == hand, "mode {mode:#x}: glEvalMesh2 differs from its loops");
        let bg = image(|_| {});
        assert!(mesh != bg, "mode {mode:#x} drew nothing");
    }
    // glEvalPoint2 is the same grid point.
    let points = image(|_| {
        glMapGrid2f(5, 0.0, 1.0, 5, -1.0, 2.0);
        glBegin(GL_POINTS);
        for j in 0..=5 {
            for i in 0..=5 {
                glEvalPoint2(i, j);
            }
        }
        glEnd();
    });
    let hand = image(|_| mesh2_by_hand(GL_POINT, (0, 5, 0, 5), (5, 0.0, 1.0), (5, -1.0, 2.0)));
    assert!(points == hand);
}

#[test]
fn eval_mesh1_equals_its_loop_as_a_line_strip_and_points() {
    let setup = || {
        let p = [4.0f32, 4.0, 0.0, 60.0, 10.0, 0.0, 10.0, 60.0, 0.0, 58.0, 58.0, 0.0];
        unsafe { glMap1f(GL_MAP1_VERTEX_3, 2.0, 5.0, 3, 4, p.as_ptr()) };
        glEnable(GL_MAP1_VERTEX_3);
        glDisable(GL_LIGHTING);
        glDisable(GL_MAP2_VERTEX_3);
        glMapGrid1f(9, 2.0, 5.0);
    };
    for (mode, prim) in [(GL_LINE, GL_LINE_STRIP), (GL_POINT, GL_POINTS)] {
        let mesh = image(|_| {
            setup();
            glEvalMesh1(mode, 0, 9);
        });
        let hand = image(|_| {
            setup();
            glBegin(prim);
            for i in 0..=9 {
                glEvalCoord1d(grid(i, 9, 2.0, 5.0));
            }
            glEnd();
        });
        assert!(mesh == hand, "mode {mode:#x}");
        assert!(mesh != image(|_| {}));
    }
}

/// A map of its own (over the patch's), a grid, a mesh and a strip of
/// single evaluations.
unsafe fn list_scene(pts: &[f32]) {
    glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 12, 4, -1.0, 2.0, 3, 4, pts.as_ptr());
    glMapGrid2f(10, 0.0, 1.0, 10, -1.0, 2.0);
    glEvalMesh2(GL_FILL, 0, 10, 0, 10);
    glBegin(GL_LINE_STRIP);
    glEvalCoord2f(0.1, 0.2);
    glEvalPoint2(3, 4);
    glEvalCoord2f(0.9, 1.5);
    glEnd();
}

#[test]
fn display_lists_holding_maps_and_evaluations_render_as_the_direct_calls() {
    let pts = || -> Vec<f32> { (0..16).flat_map(|k| [4.0 + (k / 4) as f32 * 18.0, 4.0 + (k % 4) as f32 * 19.0, 0.3 * (k % 3) as f32 - 0.3]).collect() };
    let direct = image(|_| unsafe { list_scene(&pts()) });
    let listed = image(|_| {
        let mut p = pts();
        let list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        unsafe { list_scene(&p) };
        glEndList();
        assert_eq!(error(), GL_NO_ERROR);
        // The list holds a copy of the control points.
        p.iter_mut().for_each(|v| *v = -1e6);
        glCallList(list);
    });
    assert!(listed == direct, "a list of maps and evaluations renders differently");
    assert!(direct != image(|_| {}));
}

// ---------------------------------------------------------------- AUTO_NORMAL

/// Three directional lights, red along +x, green along +y, blue along +z,
/// with no ambient term: a white surface's colour is (max(0, n_x),
/// max(0, n_y), max(0, n_z)) of its unit normal.
fn normal_probe_lighting() {
    glEnable(GL_LIGHTING);
    let zero = [0.0f32, 0.0, 0.0, 1.0];
    let white = [1.0f32; 4];
    unsafe {
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero.as_ptr());
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero.as_ptr());
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white.as_ptr());
        for (k, dir) in [[1.0f32, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]].iter().enumerate() {
            let light = GL_LIGHT0 + k as GLenum;
            let mut color = [0.0f32, 0.0, 0.0, 1.0];
            color[k] = 1.0;
            glLightfv(light, GL_POSITION, dir.as_ptr());
            glLightfv(light, GL_DIFFUSE, color.as_ptr());
            glLightfv(light, GL_SPECULAR, zero.as_ptr());
            glEnable(light);
        }
    }
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

#[test]
fn auto_normal_lights_a_surface_with_the_normalised_cross_product_of_its_partials() {
    let _o = Offscreen::new(8, 8);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    normal_probe_lighting();
    // A 3×3 patch inside the view volume; one rational variant (w ≠ 1).
    let mut rng = Lcg(3);
    let pts: Vec<[f64; 4]> = (0..9).map(|_| [rng.next() * 0.08, rng.next() * 0.08, rng.next() * 0.08, 1.0 + (rng.next() + 10.0) * 0.05]).collect();
    for homogeneous in [false, true] {
        let (target, k) = if homogeneous { (GL_MAP2_VERTEX_4, 4) } else { (GL_MAP2_VERTEX_3, 3) };
        let data: Vec<f64> = pts.iter().flat_map(|p| p[..k].to_vec()).collect();
        unsafe { glMap2d(target, 0.0, 2.0, 3 * k as i32, 3, 0.0, 1.0, k as i32, 3, data.as_ptr()) };
        glDisable(GL_MAP2_VERTEX_3);
        glDisable(GL_MAP2_VERTEX_4);
        glEnable(target);
        glEnable(GL_AUTO_NORMAL);
        glNormal3f(0.0, 0.0, -1.0); // would light nothing
        let params = [(0.2, 0.3), (1.0, 0.5), (1.7, 0.9), (0.5, 0.1)];
        let fb = feedback(13 * params.len(), || {
            glBegin(GL_POINTS);
            for &(u, v) in &params {
                glEvalCoord2d(u, v);
            }
            glEnd();
        });
        assert_eq!(fb.len(), 13 * params.len());
        for (c, &(u, v)) in fb.chunks(13).zip(&params) {
            // The projected surface q(u, v) and its partials by central
            // differences of the independent sum.
            let (un, vn) = (u / 2.0, v);
            let q = |a: f64, b: f64| {
                let p = surface(&pts, 3, 3, a, b);
                let w = if homogeneous { p[3] } else { 1.0 };
                [p[0] / w, p[1] / w, p[2] / w]
            };
            let h = 1e-6;
            let qu: [f64; 3] = std::array::from_fn(|i| (q(un + h, vn)[i] - q(un - h, vn)[i]) / (2.0 * h * 2.0));
            let qv: [f64; 3] = std::array::from_fn(|i| (q(un, vn + h)[i] - q(un, vn - h)[i]) / (2.0 * h));
            let m = cross(qu, qv);
            let len = (m[0] * m[0] + m[1] * m[1] + m[2] * m[2]).sqrt();
            for i in 0..3 {
                let want = (m[i] / len).max(0.0);
                assert!((c[5 + i] as f64 - want).abs() <= 0.6 / 255.0 + 1e-6, "rational {homogeneous} at ({u}, {v}) channel {i}: {} vs {want}", c[5 + i]);
            }
        }
    }
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn without_auto_normal_the_current_normal_or_the_normal_map_is_used() {
    let _o = Offscreen::new(8, 8);
    normal_probe_lighting();
    let plane = [0.0f32, 0.0, 0.0, 0.0, 0.5, 0.0, 0.5, 0.0, 0.0, 0.5, 0.5, 0.0];
    unsafe { glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 6, 2, 0.0, 1.0, 3, 2, plane.as_ptr()) };
    glEnable(GL_MAP2_VERTEX_3);
    glNormal3f(1.0, 0.0, 0.0);
    let colour = || {
        let fb = feedback(13, || {
            glBegin(GL_POINTS);
            glEvalCoord2f(0.5, 0.5);
            glEnd();
        });
        [fb[5], fb[6], fb[7]]
    };
    assert_eq!(colour(), [1.0, 0.0, 0.0]);
    // u runs along +x and v along +y: ∂p/∂u × ∂p/∂v points along +z.
    glEnable(GL_AUTO_NORMAL);
    assert_eq!(colour(), [0.0, 0.0, 1.0]);
    // With the domain of u reversed, the partial in u and the normal flip.
    unsafe { glMap2f(GL_MAP2_VERTEX_3, 1.0, 0.0, 6, 2, 0.0, 1.0, 3, 2, plane.as_ptr()) };
    assert_eq!(colour(), [0.0, 0.0, 0.0]);
    unsafe { glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 6, 2, 0.0, 1.0, 3, 2, plane.as_ptr()) };
    // A normal map is overridden by the analytic normal, and used without it.
    let n = [0.0f32, 1.0, 0.0];
    unsafe { glMap2f(GL_MAP2_NORMAL, 0.0, 1.0, 3, 1, 0.0, 1.0, 3, 1, n.as_ptr()) };
    glEnable(GL_MAP2_NORMAL);
    assert_eq!(colour(), [0.0, 0.0, 1.0]);
    glDisable(GL_AUTO_NORMAL);
    assert_eq!(colour(), [0.0, 1.0, 0.0]);
}

// ---------------------------------------------------------------- state and errors

#[test]
fn get_map_returns_control_points_orders_and_domains_and_initial_values() {
    let _o = Offscreen::new(4, 4);
    let mut order = [0i32; 2];
    let mut domain = [0.0f64; 4];
    let mut coeff = [0.0f32; 12];
    unsafe {
        glGetMapiv(GL_MAP2_COLOR_4, GL_ORDER, order.as_mut_ptr());
        assert_eq!(order, [1, 1]);
        glGetMapdv(GL_MAP1_NORMAL, GL_DOMAIN, domain.as_mut_ptr());
        assert_eq!(&domain[..2], &[0.0, 1.0]);
        glGetMapfv(GL_MAP1_NORMAL, GL_COEFF, coeff.as_mut_ptr());
        assert_eq!(&coeff[..3], &[0.0, 0.0, 1.0]);
        glGetMapfv(GL_MAP2_VERTEX_4, GL_COEFF, coeff.as_mut_ptr());
        assert_eq!(&coeff[..4], &[0.0, 0.0, 0.0, 1.0]);
        // Strided data: only the k values of each point are kept.
        let data = [1.0f32, 2.0, 99.0, 3.0, 4.0, 99.0, 5.5, 6.5, 99.0];
        glMap2f(GL_MAP2_TEXTURE_COORD_2, 1.0, 3.0, 3, 1, -2.0, 4.0, 3, 3, data.as_ptr());
        glGetMapiv(GL_MAP2_TEXTURE_COORD_2, GL_ORDER, order.as_mut_ptr());
        assert_eq!(order, [1, 3]);
        glGetMapdv(GL_MAP2_TEXTURE_COORD_2, GL_DOMAIN, domain.as_mut_ptr());
        assert_eq!(domain, [1.0, 3.0, -2.0, 4.0]);
        glGetMapfv(GL_MAP2_TEXTURE_COORD_2, GL_COEFF, coeff.as_mut_ptr());
        assert_eq!(&coeff[..6], &[1.0, 2.0, 3.0, 4.0, 5.5, 6.5]);
        let mut ic = [0i32; 6];
        glGetMapiv(GL_MAP2_TEXTURE_COORD_2, GL_COEFF, ic.as_mut_ptr());
        assert_eq!(ic, [1, 2, 3, 4, 6, 7]);
        let mut max = 0;
        glGetIntegerv(GL_MAX_EVAL_ORDER, &mut max);
        assert!(max >= 8);
    }
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn grid_state_enables_and_the_eval_attribute_bit() {
    let _o = Offscreen::new(4, 4);
    let mut f = [0.0f32; 4];
    let mut i = [0i32; 2];
    unsafe {
        glGetFloatv(GL_MAP2_GRID_DOMAIN, f.as_mut_ptr());
        assert_eq!(f, [0.0, 1.0, 0.0, 1.0]);
        glGetIntegerv(GL_MAP1_GRID_SEGMENTS, i.as_mut_ptr());
        assert_eq!(i[0], 1);
        glMapGrid1f(7, -1.0, 3.0);
        glMapGrid2d(4, 0.5, 0.25, 9, 2.0, -2.0);
        glGetFloatv(GL_MAP1_GRID_DOMAIN, f.as_mut_ptr());
        assert_eq!(&f[..2], &[-1.0, 3.0]);
        glGetIntegerv(GL_MAP2_GRID_SEGMENTS, i.as_mut_ptr());
        assert_eq!(i, [4, 9]);
        glPushAttrib(GL_EVAL_BIT);
        glEnable(GL_MAP1_INDEX);
        glEnable(GL_MAP2_TEXTURE_COORD_3);
        glEnable(GL_AUTO_NORMAL);
        glMapGrid2f(1, 0.0, 1.0, 1, 0.0, 1.0);
        assert_eq!(glIsEnabled(GL_MAP2_TEXTURE_COORD_3), GL_TRUE);
        assert_eq!(glIsEnabled(GL_AUTO_NORMAL), GL_TRUE);
        glPopAttrib();
        assert_eq!(glIsEnabled(GL_MAP1_INDEX), GL_FALSE);
        assert_eq!(glIsEnabled(GL_MAP2_TEXTURE_COORD_3), GL_FALSE);
        assert_eq!(glIsEnabled(GL_AUTO_NORMAL), GL_FALSE);
        glGetIntegerv(GL_MAP2_GRID_SEGMENTS, i.as_mut_ptr());
        assert_eq!(i, [4, 9]);
        // GL_ENABLE_BIT holds the map enables too.
        glPushAttrib(GL_ENABLE_BIT);
        glEnable(GL_MAP1_VERTEX_4);
        glPopAttrib();
        assert_eq!(glIsEnabled(GL_MAP1_VERTEX_4), GL_FALSE);
    }
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn map_and_mesh_errors_follow_section_5_1() {
    let _o = Offscreen::new(4, 4);
    let p = [0.0f32; 64];
    unsafe {
        glMap1f(GL_MAP1_VERTEX_3, 1.0, 1.0, 3, 2, p.as_ptr());
        assert_eq!(error(), GL_INVALID_VALUE, "u1 = u2");
        glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 2, 2, p.as_ptr());
        assert_eq!(error(), GL_INVALID_VALUE, "stride < k");
        glMap1f(GL_MAP1_COLOR_4, 0.0, 1.0, 4, 0, p.as_ptr());
        assert_eq!(error(), GL_INVALID_VALUE, "order 0");
        glMap1f(GL_MAP1_INDEX, 0.0, 1.0, 1, 31, p.as_ptr());
        assert_eq!(error(), GL_INVALID_VALUE, "order beyond GL_MAX_EVAL_ORDER");
        glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 0.0, 6, 2, p.as_ptr());
        assert_eq!(error(), GL_INVALID_VALUE, "v1 = v2");
        glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 1, 2, p.as_ptr());
        assert_eq!(error(), GL_INVALID_VALUE, "vstride < k");
        glMap1f(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 2, p.as_ptr());
        assert_eq!(error(), GL_INVALID_ENUM, "a 2D target for glMap1");
        glMap2f(GL_TEXTURE_2D, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, p.as_ptr());
        assert_eq!(error(), GL_INVALID_ENUM);
        let mut v = [5.0f32; 4];
        glGetMapfv(GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_3, v.as_mut_ptr());
        assert_eq!(error(), GL_INVALID_ENUM);
        glGetMapfv(GL_LIGHT0, GL_ORDER, v.as_mut_ptr());
        assert_eq!(error(), GL_INVALID_ENUM);
        assert_eq!(v, [5.0; 4]);
        // Maps belong to texture unit 0.
        glActiveTexture(GL_TEXTURE1);
        glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, p.as_ptr());
        assert_eq!(error(), GL_INVALID_OPERATION);
        glActiveTexture(GL_TEXTURE0);
        // Between glBegin and glEnd: glMap, glMapGrid, glEvalMesh and
        // glGetMap are errors; glEvalCoord and glEvalPoint are not.
        glBegin(GL_POINTS);
        glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, p.as_ptr());
        glEnd();
        assert_eq!(error(), GL_INVALID_OPERATION);
        glBegin(GL_POINTS);
        glMapGrid1f(2, 0.0, 1.0);
        glEnd();
        assert_eq!(error(), GL_INVALID_OPERATION);
        glBegin(GL_POINTS);
        glEvalMesh1(GL_POINT, 0, 1);
        glEnd();
        assert_eq!(error(), GL_INVALID_OPERATION);
        glBegin(GL_POINTS);
        glGetMapfv(GL_MAP1_VERTEX_3, GL_ORDER, v.as_mut_ptr());
        glEnd();
        assert_eq!(error(), GL_INVALID_OPERATION);
        glBegin(GL_POINTS);
        glEvalCoord1f(0.5);
        glEvalPoint1(1);
        glEvalCoord2f(0.5, 0.5);
        glEvalPoint2(1, 1);
        glEnd();
        assert_eq!(error(), GL_NO_ERROR);
        glMapGrid1f(0, 0.0, 1.0);
        assert_eq!(error(), GL_INVALID_VALUE);
        glMapGrid2f(1, 0.0, 1.0, -3, 0.0, 1.0);
        assert_eq!(error(), GL_INVALID_VALUE);
        glEvalMesh1(GL_FILL, 0, 1);
        assert_eq!(error(), GL_INVALID_ENUM);
        glEvalMesh2(GL_LINE_STRIP, 0, 1, 0, 1);
        assert_eq!(error(), GL_INVALID_ENUM);
        // Absurd meshes are refused rather than run for hours.
        glEvalMesh2(GL_FILL, i32::MIN, i32::MAX, i32::MIN, i32::MAX);
        assert_eq!(error(), GL_OUT_OF_MEMORY);
        // NULL control points: nothing happens; failed maps kept the old one.
        glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, std::ptr::null());
        assert_eq!(error(), GL_NO_ERROR);
        let mut order = 0;
        glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &mut order);
        assert_eq!(order, 1);
        // NaN parameters and domains neither crash nor produce vertices.
        glMap1f(GL_MAP1_VERTEX_3, f32::NAN, 1.0, 3, 2, p.as_ptr());
        glEnable(GL_MAP1_VERTEX_3);
        glBegin(GL_LINES);
        glEvalCoord1f(f32::NAN);
        glEvalCoord1f(f32::INFINITY);
        glEnd();
        glEvalMesh1(GL_LINE, -5, 5);
        assert_eq!(error(), GL_NO_ERROR);
    }
}

#[test]
fn evaluator_calls_without_a_context_are_no_ops() {
    std::thread::spawn(|| {
        let p = [0.0f32; 16];
        let mut v = [7.0f32; 4];
        unsafe {
            glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, p.as_ptr());
            glMap2d(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, [0.0f64; 16].as_ptr());
            glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, v.as_mut_ptr());
            glEvalCoord1fv(p.as_ptr());
            glEvalCoord2dv([0.0f64; 2].as_ptr());
        }
        glMapGrid2f(2, 0.0, 1.0, 2, 0.0, 1.0);
        glEvalMesh2(GL_FILL, 0, 2, 0, 2);
        glEvalPoint1(0);
        assert_eq!(v, [7.0; 4]);
        assert_eq!(glGetError(), GL_NO_ERROR);
    })
    .join()
    .unwrap();
}
