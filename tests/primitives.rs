//! Primitives and per-fragment operations through the C ABI, with the pixels
//! the GL 1.5 specification prescribes: point squares (§3.3), the diamond-
//! exit rule for lines (§3.4), the ten primitive types (§2.6.1), flat
//! shading's provoking vertex (§2.14.7, table 2.12), culling and polygon
//! modes (§3.5), glRect (§2.10), and scissor, alpha, stencil, depth,
//! blending, logic op and masks (chapter 4), depth range and viewport
//! (§2.11.1), and glReadPixels' formats and pack modes (§4.3.2).

mod common;
mod support;

use common::*;
use softgl::*;
use support::*;

const W: i32 = 16;

fn canvas() -> Offscreen {
    let o = Offscreen::new(W, W);
    o.pixel_projection();
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    o
}

/// Pixels whose red channel is not zero, sorted by (y, x).
fn lit(o: &Offscreen) -> Vec<(i32, i32)> {
    let mut v = Vec::new();
    for y in 0..o.height {
        for x in 0..o.width {
            if o.pixel(x, y)[0] != 0 {
                v.push((x, y));
            }
        }
    }
    v
}

/// Every pixel of `xs` × `ys`, sorted by (y, x).
fn block(xs: std::ops::RangeInclusive<i32>, ys: std::ops::RangeInclusive<i32>) -> Vec<(i32, i32)> {
    let mut v = Vec::new();
    for y in ys {
        for x in xs.clone() {
            v.push((x, y));
        }
    }
    v
}

fn sorted(mut v: Vec<(i32, i32)>) -> Vec<(i32, i32)> {
    v.sort_by_key(|&(x, y)| (y, x));
    v.dedup();
    v
}

/// Additive counting: each fragment adds `STEP` to red.
const STEP: u8 = 16;

fn start_counting() {
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4ub(STEP, STEP, STEP, STEP);
}

/// Fragment counts per pixel, row-major from the bottom.
fn counts(o: &Offscreen) -> Vec<u8> {
    glFinish();
    o.buf.chunks(4).map(|p| p[0] / STEP).collect()
}

fn count_at(c: &[u8], x: i32, y: i32) -> u8 {
    c[(y * W + x) as usize]
}

// ---------------------------------------------------------------------------
// Points (§3.3)

fn point_pixels(size: f32, x: f32, y: f32) -> Vec<(i32, i32)> {
    let o = canvas();
    glPointSize(size);
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_POINTS);
    glVertex2f(x, y);
    glEnd();
    assert_eq!(glGetError(), GL_NO_ERROR);
    lit(&o)
}

#[test]
fn point_at_a_pixel_centre_covers_a_size_by_size_square() {
    // Odd sizes centre on the pixel holding the vertex, even sizes on the
    // nearest pixel corner, here (9, 9).
    assert_eq!(point_pixels(1.0, 8.5, 8.5), block(8..=8, 8..=8));
    assert_eq!(point_pixels(2.0, 8.5, 8.5), block(8..=9, 8..=9));
    assert_eq!(point_pixels(3.0, 8.5, 8.5), block(7..=9, 7..=9));
    assert_eq!(point_pixels(4.0, 8.5, 8.5), block(7..=10, 7..=10));
}

#[test]
fn point_off_centre_snaps_odd_sizes_to_its_pixel_and_even_sizes_to_the_nearest_corner() {
    // (8.2, 8.7): odd sizes centre on (8.5, 8.5); even on (floor(8.7), floor(9.2)) = (8, 9).
    assert_eq!(point_pixels(1.0, 8.2, 8.7), block(8..=8, 8..=8));
    assert_eq!(point_pixels(3.0, 8.2, 8.7), block(7..=9, 7..=9));
    assert_eq!(point_pixels(2.0, 8.2, 8.7), block(7..=8, 8..=9));
    assert_eq!(point_pixels(4.0, 8.2, 8.7), block(6..=9, 7..=10));
}

#[test]
fn point_size_rounds_to_the_nearest_integer() {
    assert_eq!(point_pixels(2.6, 8.5, 8.5), point_pixels(3.0, 8.5, 8.5));
    assert_eq!(point_pixels(1.4, 8.5, 8.5), point_pixels(1.0, 8.5, 8.5));
}

// ---------------------------------------------------------------------------
// Lines (§3.4)

fn line_pixels(width: f32, a: (f32, f32), b: (f32, f32)) -> Vec<(i32, i32)> {
    let o = canvas();
    glLineWidth(width);
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_LINES);
    glVertex2f(a.0, a.1);
    glVertex2f(b.0, b.1);
    glEnd();
    assert_eq!(glGetError(), GL_NO_ERROR);
    lit(&o)
}

#[test]
fn horizontal_line_between_pixel_centres_covers_the_start_pixel_but_not_the_end_pixel() {
    assert_eq!(line_pixels(1.0, (0.5, 0.5), (4.5, 0.5)), block(0..=3, 0..=0));
    // Drawn the other way it starts in pixel 4 and ends in pixel 0.
    assert_eq!(line_pixels(1.0, (4.5, 0.5), (0.5, 0.5)), block(1..=4, 0..=0));
}

#[test]
fn vertical_line_is_y_major_and_half_open_too() {
    assert_eq!(line_pixels(1.0, (0.5, 0.5), (0.5, 4.5)), block(0..=0, 0..=3));
    assert_eq!(line_pixels(1.0, (3.5, 6.5), (3.5, 2.5)), block(3..=3, 3..=6));
}

#[test]
fn shallow_x_major_line_produces_one_fragment_per_column() {
    // y = 0.5 + (x − 0.5)/3 at the column centres: rows 0, 0, 1, 1, 1, 2.
    let want = sorted(vec![(0, 0), (1, 0), (2, 1), (3, 1), (4, 1), (5, 2)]);
    assert_eq!(line_pixels(1.0, (0.5, 0.5), (6.5, 2.5)), want);
}

#[test]
fn steep_y_major_line_produces_one_fragment_per_row() {
    let want = sorted(vec![(0, 0), (0, 1), (1, 2), (1, 3), (1, 4), (2, 5)]);
    assert_eq!(line_pixels(1.0, (0.5, 0.5), (2.5, 6.5)), want);
}

#[test]
fn line_strip_draws_each_shared_vertex_once() {
    let o = canvas();
    start_counting();
    glBegin(GL_LINE_STRIP);
    glVertex2f(0.5, 0.5);
    glVertex2f(4.5, 0.5);
    glVertex2f(4.5, 4.5);
    glEnd();
    let c = counts(&o);
    for x in 0..4 {
        assert_eq!(count_at(&c, x, 0), 1, "bottom segment at x = {x}");
    }
    for y in 0..4 {
        assert_eq!(count_at(&c, 4, y), 1, "right segment at y = {y}");
    }
    assert_eq!(count_at(&c, 4, 4), 0, "the strip's last vertex is not drawn");
    assert_eq!(c.iter().map(|&n| n as u32).sum::<u32>(), 8);
}

#[test]
fn line_loop_closes_back_to_the_first_vertex_covering_each_boundary_pixel_once() {
    let o = canvas();
    start_counting();
    glBegin(GL_LINE_LOOP);
    glVertex2f(0.5, 0.5);
    glVertex2f(4.5, 0.5);
    glVertex2f(4.5, 4.5);
    glVertex2f(0.5, 4.5);
    glEnd();
    let c = counts(&o);
    for y in 0..W {
        for x in 0..W {
            let boundary = (x <= 4 && y <= 4) && (x == 0 || x == 4 || y == 0 || y == 4);
            assert_eq!(count_at(&c, x, y), boundary as u8, "pixel ({x}, {y})");
        }
    }
}

#[test]
fn wide_x_major_line_of_odd_width_is_a_column_centred_on_the_line() {
    assert_eq!(line_pixels(3.0, (2.5, 4.5), (8.5, 4.5)), block(2..=7, 3..=5));
}

#[test]
fn wide_line_of_even_width_starts_its_column_at_minus_half_the_width_less_one() {
    // The segment rasterized is offset by −(w − 1)/2 in the minor direction
    // (§3.4.2): y = 5.0 → 4.5 for w = 2 (rows 4–5) and → 3.5 for w = 4 (rows 3–6).
    assert_eq!(line_pixels(2.0, (2.5, 5.0), (8.5, 5.0)), block(2..=7, 4..=5));
    assert_eq!(line_pixels(4.0, (2.5, 5.0), (8.5, 5.0)), block(2..=7, 3..=6));
    assert_eq!(line_pixels(2.0, (5.0, 2.5), (5.0, 8.5)), block(4..=5, 2..=7));
}

#[test]
fn wide_y_major_line_of_odd_width_is_a_row_centred_on_the_line() {
    assert_eq!(line_pixels(3.0, (5.5, 2.5), (5.5, 8.5)), block(4..=6, 2..=7));
    assert_eq!(line_pixels(5.0, (5.5, 2.5), (5.5, 8.5)), block(3..=7, 2..=7));
}

// ---------------------------------------------------------------------------
// The ten primitive types (§2.6.1)

const MODES: [(GLenum, &str); 10] = [
    (GL_POINTS, "POINTS"),
    (GL_LINES, "LINES"),
    (GL_LINE_STRIP, "LINE_STRIP"),
    (GL_LINE_LOOP, "LINE_LOOP"),
    (GL_TRIANGLES, "TRIANGLES"),
    (GL_TRIANGLE_STRIP, "TRIANGLE_STRIP"),
    (GL_TRIANGLE_FAN, "TRIANGLE_FAN"),
    (GL_QUADS, "QUADS"),
    (GL_QUAD_STRIP, "QUAD_STRIP"),
    (GL_POLYGON, "POLYGON"),
];

const RED: [u8; 4] = [255, 0, 0, 255];
const GREEN: [u8; 4] = [0, 255, 0, 255];
const BLUE: [u8; 4] = [0, 0, 255, 255];
const YELLOW: [u8; 4] = [255, 255, 0, 255];
const CYAN: [u8; 4] = [0, 255, 255, 255];
const MAGENTA: [u8; 4] = [255, 0, 255, 255];
const PALETTE: [[u8; 4]; 6] = [RED, GREEN, BLUE, YELLOW, CYAN, MAGENTA];

/// Vertices for `mode` on the 16 × 16 canvas, each with a palette colour, and
/// for each primitive a pixel inside it with the index of its provoking
/// vertex (table 2.12: the last vertex, except the first for GL_POLYGON).
fn scene(mode: GLenum) -> (Vec<[f32; 2]>, Vec<((i32, i32), usize)>) {
    match mode {
        GL_POINTS => (vec![[2.5, 2.5], [8.5, 3.5], [12.5, 12.5]], vec![((2, 2), 0), ((8, 3), 1), ((12, 12), 2)]),
        GL_LINES => (vec![[2.5, 2.5], [12.5, 2.5], [12.5, 12.5], [2.5, 12.5]], vec![((6, 2), 1), ((6, 12), 3)]),
        GL_LINE_STRIP => (vec![[2.5, 2.5], [12.5, 2.5], [12.5, 12.5]], vec![((6, 2), 1), ((12, 6), 2)]),
        // The closing segment (v2 → v0) is flat shaded with v0, its second vertex.
        GL_LINE_LOOP => (vec![[2.5, 2.5], [12.5, 2.5], [12.5, 12.5]], vec![((6, 2), 1), ((12, 6), 2), ((7, 7), 0)]),
        GL_TRIANGLES => (
            vec![[1.0, 1.0], [8.0, 1.0], [1.0, 8.0], [15.0, 15.0], [8.0, 15.0], [15.0, 8.0]],
            vec![((3, 3), 2), ((12, 12), 5)],
        ),
        GL_TRIANGLE_STRIP => (vec![[1.0, 1.0], [1.0, 15.0], [8.0, 1.0], [8.0, 15.0]], vec![((3, 5), 2), ((5, 10), 3)]),
        GL_TRIANGLE_FAN => (vec![[1.0, 1.0], [15.0, 1.0], [15.0, 15.0], [1.0, 15.0]], vec![((10, 5), 2), ((5, 10), 3)]),
        GL_QUADS => (vec![[1.0, 1.0], [15.0, 1.0], [15.0, 15.0], [1.0, 15.0]], vec![((10, 4), 3), ((4, 10), 3)]),
        GL_QUAD_STRIP => (
            vec![[1.0, 1.0], [1.0, 15.0], [8.0, 1.0], [8.0, 15.0], [15.0, 1.0], [15.0, 15.0]],
            vec![((4, 8), 3), ((11, 8), 5)],
        ),
        GL_POLYGON => (
            vec![[1.0, 1.0], [15.0, 1.0], [15.0, 10.0], [8.0, 15.0], [1.0, 10.0]],
            vec![((4, 4), 0), ((12, 4), 0), ((8, 12), 0)],
        ),
        _ => unreachable!(),
    }
}

fn draw_immediate(mode: GLenum, verts: &[[f32; 2]]) {
    glBegin(mode);
    for (i, v) in verts.iter().enumerate() {
        let c = PALETTE[i % PALETTE.len()];
        glColor4ub(c[0], c[1], c[2], c[3]);
        glVertex2f(v[0], v[1]);
    }
    glEnd();
}

fn colours_for(n: usize) -> Vec<u8> {
    (0..n).flat_map(|i| PALETTE[i % PALETTE.len()]).collect()
}

fn snapshot(o: &Offscreen) -> Vec<u8> {
    glFinish();
    o.buf.clone()
}

#[test]
fn each_primitive_type_gives_the_same_image_from_glbegin_gldrawarrays_and_gldrawelements() {
    for (mode, name) in MODES {
        let o = canvas();
        glPointSize(3.0);
        let (verts, _) = scene(mode);
        draw_immediate(mode, &verts);
        let immediate = snapshot(&o);
        assert!(immediate.iter().any(|&b| b != 0), "{name}: nothing drawn");

        let flat: Vec<f32> = verts.iter().flatten().copied().collect();
        let colours = colours_for(verts.len());
        glVertexPointer(2, GL_FLOAT, 0, flat.as_ptr().cast());
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours.as_ptr().cast());
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glClear(GL_COLOR_BUFFER_BIT);
        glDrawArrays(mode, 0, verts.len() as GLsizei);
        assert_eq!(snapshot(&o), immediate, "{name}: glDrawArrays differs from glBegin");

        let indices: Vec<u16> = (0..verts.len() as u16).collect();
        glClear(GL_COLOR_BUFFER_BIT);
        unsafe { glDrawElements(mode, indices.len() as GLsizei, GL_UNSIGNED_SHORT, indices.as_ptr().cast()) };
        assert_eq!(snapshot(&o), immediate, "{name}: glDrawElements differs from glBegin");
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
        assert_eq!(glGetError(), GL_NO_ERROR, "{name}");
    }
}

#[test]
fn flat_shading_takes_each_primitives_provoking_vertex_colour() {
    for (mode, name) in MODES {
        let o = canvas();
        glShadeModel(GL_FLAT);
        glPointSize(3.0);
        let (verts, probes) = scene(mode);
        draw_immediate(mode, &verts);
        for ((x, y), v) in probes {
            assert_eq!(o.pixel(x, y), PALETTE[v], "{name}: pixel ({x}, {y}) should have vertex {v}'s colour");
        }
    }
}

#[test]
fn flat_shading_through_gldrawarrays_takes_the_same_provoking_vertex() {
    for (mode, name) in MODES {
        let o = canvas();
        glShadeModel(GL_FLAT);
        glPointSize(3.0);
        let (verts, probes) = scene(mode);
        let flat: Vec<f32> = verts.iter().flatten().copied().collect();
        let colours = colours_for(verts.len());
        glVertexPointer(2, GL_FLOAT, 0, flat.as_ptr().cast());
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours.as_ptr().cast());
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glDrawArrays(mode, 0, verts.len() as GLsizei);
        for ((x, y), v) in probes {
            assert_eq!(o.pixel(x, y), PALETTE[v], "{name}: pixel ({x}, {y}) should have vertex {v}'s colour");
        }
    }
}

#[test]
fn smooth_shading_interpolates_between_vertex_colours() {
    let o = canvas();
    glBegin(GL_LINES);
    glColor4ub(0, 0, 0, 255);
    glVertex2f(0.5, 0.5);
    glColor4ub(255, 0, 0, 255);
    glVertex2f(15.5, 0.5);
    glEnd();
    // Pixel centre 8.5 is at t = 8/15 along the segment.
    let r = o.pixel(8, 0)[0] as f64;
    assert!((r - 255.0 * 8.0 / 15.0).abs() <= 1.0, "red {r}");
    assert!(o.pixel(1, 0)[0] < o.pixel(2, 0)[0]);
}

// ---------------------------------------------------------------------------
// Culling and polygon modes (§3.5)

/// A counter-clockwise quad on the left half and a clockwise one on the right.
fn ccw_left_cw_right() {
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_QUADS);
    for (x, y) in [(0.0, 0.0), (8.0, 0.0), (8.0, 16.0), (0.0, 16.0)] {
        glVertex2f(x, y);
    }
    for (x, y) in [(8.0, 0.0), (8.0, 16.0), (16.0, 16.0), (16.0, 0.0)] {
        glVertex2f(x, y);
    }
    glEnd();
}

fn culled(cull: Option<GLenum>, front: GLenum) -> (bool, bool) {
    let o = canvas();
    glFrontFace(front);
    if let Some(mode) = cull {
        glEnable(GL_CULL_FACE);
        glCullFace(mode);
    }
    ccw_left_cw_right();
    assert_eq!(glGetError(), GL_NO_ERROR);
    (o.pixel(4, 8)[0] != 0, o.pixel(12, 8)[0] != 0)
}

#[test]
fn face_culling_discards_the_selected_faces() {
    // (left CCW drawn, right CW drawn)
    assert_eq!(culled(None, GL_CCW), (true, true), "no culling");
    assert_eq!(culled(Some(GL_BACK), GL_CCW), (true, false), "cull back, CCW front");
    assert_eq!(culled(Some(GL_FRONT), GL_CCW), (false, true), "cull front, CCW front");
    assert_eq!(culled(Some(GL_FRONT_AND_BACK), GL_CCW), (false, false), "cull both");
    assert_eq!(culled(Some(GL_BACK), GL_CW), (false, true), "cull back, CW front");
    assert_eq!(culled(Some(GL_FRONT), GL_CW), (true, false), "cull front, CW front");
}

fn outline_quad() {
    glBegin(GL_QUADS);
    glVertex2f(2.5, 2.5);
    glVertex2f(9.5, 2.5);
    glVertex2f(9.5, 9.5);
    glVertex2f(2.5, 9.5);
    glEnd();
}

#[test]
fn polygon_mode_line_draws_the_quads_outline_once_without_its_diagonal() {
    let o = canvas();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    start_counting();
    outline_quad();
    let c = counts(&o);
    for y in 0..W {
        for x in 0..W {
            let inside = (2..=9).contains(&x) && (2..=9).contains(&y);
            let boundary = inside && (x == 2 || x == 9 || y == 2 || y == 9);
            assert_eq!(count_at(&c, x, y), boundary as u8, "pixel ({x}, {y})");
        }
    }
}

#[test]
fn polygon_mode_point_draws_each_corner_once() {
    let o = canvas();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    start_counting();
    outline_quad();
    let c = counts(&o);
    let corners = [(2, 2), (9, 2), (9, 9), (2, 9)];
    for y in 0..W {
        for x in 0..W {
            assert_eq!(count_at(&c, x, y), corners.contains(&(x, y)) as u8, "pixel ({x}, {y})");
        }
    }
}

#[test]
fn polygon_mode_applies_per_face() {
    let o = canvas();
    glPolygonMode(GL_BACK, GL_LINE);
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_QUADS);
    for (x, y) in [(1.5, 1.5), (6.5, 1.5), (6.5, 6.5), (1.5, 6.5)] {
        glVertex2f(x, y); // counter-clockwise: front, filled
    }
    for (x, y) in [(9.5, 1.5), (9.5, 6.5), (14.5, 6.5), (14.5, 1.5)] {
        glVertex2f(x, y); // clockwise: back, outlined
    }
    glEnd();
    assert_eq!(o.pixel(4, 4), [255; 4], "front face filled");
    assert_eq!(o.pixel(12, 4), [0; 4], "back face interior empty");
    assert_eq!(o.pixel(11, 1), [255; 4], "back face outline drawn");
    assert_eq!(o.pixel(9, 4), [255; 4], "back face outline drawn");
}

#[test]
fn rect_fills_the_pixels_between_its_corners() {
    let o = canvas();
    glColor4ub(255, 255, 255, 255);
    glRecti(2, 3, 6, 5);
    assert_eq!(lit(&o), block(2..=5, 3..=4));
}

#[test]
fn rect_winding_follows_its_corner_order_for_culling() {
    let o = canvas();
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glColor4ub(255, 255, 255, 255);
    glRectf(6.0, 3.0, 2.0, 5.0); // (6,3) (2,3) (2,5) (6,5): clockwise
    assert!(lit(&o).is_empty());
    glRectf(6.0, 5.0, 2.0, 3.0); // both axes flipped: counter-clockwise
    assert_eq!(lit(&o), block(2..=5, 3..=4));
}

// ---------------------------------------------------------------------------
// Scissor and masks (§4.1.2, §4.2.2, §4.2.3)

#[test]
fn scissor_restricts_clear_to_the_box() {
    let o = canvas();
    glEnable(GL_SCISSOR_TEST);
    glScissor(2, 3, 4, 2);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(lit(&o), block(2..=5, 3..=4));
}

#[test]
fn scissor_restricts_drawing_to_the_box() {
    let o = canvas();
    glEnable(GL_SCISSOR_TEST);
    glScissor(2, 3, 4, 2);
    glColor4ub(255, 255, 255, 255);
    rect(0.0, 0.0, 16.0, 16.0);
    assert_eq!(lit(&o), block(2..=5, 3..=4));
    glDisable(GL_SCISSOR_TEST);
    rect(0.0, 0.0, 16.0, 16.0);
    assert_eq!(lit(&o).len(), (W * W) as usize);
}

#[test]
fn color_mask_protects_masked_channels_from_drawing_and_clearing() {
    let o = canvas();
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glColor4ub(200, 200, 200, 200);
    rect(0.0, 0.0, 8.0, 16.0);
    assert_eq!(o.pixel(2, 2), [200, 0, 200, 0]);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(o.pixel(2, 2), [200, 255, 200, 0]);
    assert_eq!(o.pixel(12, 2), [0, 255, 0, 0]);
}

#[test]
fn depth_mask_false_stops_depth_writes_from_drawing_and_clearing() {
    let o = canvas();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
    glColor4ub(255, 0, 0, 255);
    glBegin(GL_QUADS); // near: window z 0.25, not written
    for (x, y) in [(0.0, 0.0), (16.0, 0.0), (16.0, 16.0), (0.0, 16.0)] {
        glVertex3f(x, y, 0.5);
    }
    glEnd();
    glColor4ub(0, 255, 0, 255);
    glBegin(GL_QUADS); // far: window z 0.75, still passes against 1.0
    for (x, y) in [(0.0, 0.0), (16.0, 0.0), (16.0, 16.0), (0.0, 16.0)] {
        glVertex3f(x, y, -0.5);
    }
    glEnd();
    assert_eq!(o.pixel(8, 8), GREEN);
    // With the mask on the far quad writes 0.75; a clear with the mask off
    // leaves it, so a quad at 0.875 then fails.
    glDepthMask(GL_TRUE);
    glBegin(GL_QUADS);
    for (x, y) in [(0.0, 0.0), (16.0, 0.0), (16.0, 16.0), (0.0, 16.0)] {
        glVertex3f(x, y, -0.5);
    }
    glEnd();
    glDepthMask(GL_FALSE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glColor4ub(0, 0, 255, 255);
    glBegin(GL_QUADS);
    for (x, y) in [(0.0, 0.0), (16.0, 0.0), (16.0, 16.0), (0.0, 16.0)] {
        glVertex3f(x, y, -0.75);
    }
    glEnd();
    assert_eq!(o.pixel(8, 8), GREEN);
}

// ---------------------------------------------------------------------------
// Alpha test (§4.1.4)

/// Draws columns with alpha 127, 128 and 129 under `func` against `reference`
/// and returns which were drawn.
fn alpha_columns(func: GLenum, reference: f32) -> [bool; 3] {
    let o = canvas();
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(func, reference);
    for (i, a) in [127u8, 128, 129].into_iter().enumerate() {
        glColor4ub(255, 255, 255, a);
        rect(i as f32 * 4.0, 0.0, i as f32 * 4.0 + 4.0, 4.0);
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    [0, 1, 2].map(|i| o.pixel(i * 4 + 1, 1)[0] != 0)
}

#[test]
fn alpha_test_compares_fragment_alpha_with_the_reference_for_each_function() {
    let r = 128.0 / 255.0;
    let cases: [(GLenum, [bool; 3]); 8] = [
        (GL_NEVER, [false, false, false]),
        (GL_LESS, [true, false, false]),
        (GL_EQUAL, [false, true, false]),
        (GL_LEQUAL, [true, true, false]),
        (GL_GREATER, [false, false, true]),
        (GL_NOTEQUAL, [true, false, true]),
        (GL_GEQUAL, [false, true, true]),
        (GL_ALWAYS, [true, true, true]),
    ];
    for (func, want) in cases {
        assert_eq!(alpha_columns(func, r), want, "func {func:#x} (columns: alpha 127, 128, 129)");
    }
}

#[test]
fn alpha_test_reference_half_is_converted_like_an_alpha_value_to_128() {
    // 0.5 · 255 = 127.5 rounds to 128 (§4.1.4 via §2.14.9).
    assert_eq!(alpha_columns(GL_EQUAL, 0.5), [false, true, false]);
}

// ---------------------------------------------------------------------------
// Stencil (§4.1.5)

fn stencil_at(x: i32, y: i32) -> u8 {
    let mut v = [0u8; 1];
    glFinish();
    unsafe { glReadPixels(x, y, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, v.as_mut_ptr().cast()) };
    v[0]
}

#[test]
fn stencil_mask_written_with_replace_limits_a_later_full_quad_to_the_shape() {
    let o = canvas();
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBegin(GL_TRIANGLES);
    glVertex2f(2.0, 2.0);
    glVertex2f(12.0, 2.0);
    glVertex2f(2.0, 12.0);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    assert!(lit(&o).is_empty(), "the mask pass wrote colour");
    let shape: Vec<(i32, i32)> = (0..W * W).map(|i| (i % W, i / W)).filter(|&(x, y)| stencil_at(x, y) == 1).collect();
    assert!(shape.contains(&(3, 3)) && !shape.contains(&(10, 10)));
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor4ub(255, 0, 0, 255);
    rect(0.0, 0.0, 16.0, 16.0);
    assert_eq!(lit(&o), sorted(shape));
}

/// Clears stencil to `clear`, then draws a quad `times` times with `op` on
/// depth pass, reference `reference` and write mask `mask`.
fn stencil_after(clear: i32, op: GLenum, reference: i32, mask: GLuint, times: usize) -> u8 {
    let _o = canvas();
    glClearStencil(clear);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, reference, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, op);
    glStencilMask(mask);
    for _ in 0..times {
        rect(0.0, 0.0, 4.0, 4.0);
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    glStencilMask(0xFF);
    stencil_at(1, 1)
}

#[test]
fn stencil_incr_and_decr_saturate() {
    assert_eq!(stencil_after(254, GL_INCR, 0, 0xFF, 3), 255);
    assert_eq!(stencil_after(1, GL_DECR, 0, 0xFF, 3), 0);
    assert_eq!(stencil_after(10, GL_INCR, 0, 0xFF, 2), 12);
}

#[test]
fn stencil_incr_wrap_and_decr_wrap_wrap_around() {
    assert_eq!(stencil_after(254, GL_INCR_WRAP, 0, 0xFF, 2), 0);
    assert_eq!(stencil_after(1, GL_DECR_WRAP, 0, 0xFF, 2), 255);
}

#[test]
fn stencil_invert_zero_keep_and_replace() {
    assert_eq!(stencil_after(0x0F, GL_INVERT, 0, 0xFF, 1), 0xF0);
    assert_eq!(stencil_after(0x77, GL_ZERO, 0, 0xFF, 1), 0);
    assert_eq!(stencil_after(0x77, GL_KEEP, 0, 0xFF, 1), 0x77);
    assert_eq!(stencil_after(0, GL_REPLACE, 0xAB, 0xFF, 1), 0xAB);
}

#[test]
fn stencil_write_mask_limits_which_bits_change() {
    assert_eq!(stencil_after(0, GL_REPLACE, 0xAB, 0x0F, 1), 0x0B);
    assert_eq!(stencil_after(0xFF, GL_ZERO, 0, 0xF0, 1), 0x0F);
    assert_eq!(stencil_after(0x0F, GL_INVERT, 0, 0x3C, 1), 0x33);
}

#[test]
fn stencil_clear_honours_the_write_mask() {
    let _o = canvas();
    glClearStencil(0xFF);
    glStencilMask(0x0F);
    glClear(GL_STENCIL_BUFFER_BIT);
    assert_eq!(stencil_at(3, 3), 0x0F);
}

#[test]
fn stencil_fail_and_depth_fail_ops_apply_where_their_test_fails() {
    let o = canvas();
    glEnable(GL_STENCIL_TEST);
    // Stencil fails: sfail runs, no colour.
    glStencilFunc(GL_NEVER, 0, 0xFF);
    glStencilOp(GL_INCR, GL_ZERO, GL_ZERO);
    glColor4ub(255, 0, 0, 255);
    rect(0.0, 0.0, 4.0, 4.0);
    assert_eq!(stencil_at(1, 1), 1);
    assert_eq!(o.pixel(1, 1), [0; 4]);
    // Stencil passes, depth fails (depth cleared to 0 with GL_LESS): zfail runs.
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glStencilFunc(GL_ALWAYS, 5, 0xFF);
    glStencilOp(GL_ZERO, GL_REPLACE, GL_ZERO);
    rect(0.0, 0.0, 4.0, 4.0);
    assert_eq!(stencil_at(1, 1), 5);
    assert_eq!(o.pixel(1, 1), [0; 4]);
    // Both pass: zpass runs and colour is written.
    glDepthFunc(GL_ALWAYS);
    glStencilOp(GL_ZERO, GL_ZERO, GL_INCR);
    rect(0.0, 0.0, 4.0, 4.0);
    assert_eq!(stencil_at(1, 1), 6);
    assert_eq!(o.pixel(1, 1), RED);
}

#[test]
fn stencil_func_compares_masked_reference_with_masked_stored_value() {
    let o = canvas();
    glClearStencil(0x35);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    // (0x15 & 0x0F) == (0x35 & 0x0F): passes although 0x15 != 0x35.
    glStencilFunc(GL_EQUAL, 0x15, 0x0F);
    glColor4ub(255, 0, 0, 255);
    rect(0.0, 0.0, 4.0, 4.0);
    assert_eq!(o.pixel(1, 1), RED);
    // LESS passes where (ref & mask) < (stored & mask): 0x40 < 0x35 fails,
    // 0x05 < 0x35 passes.
    glStencilFunc(GL_LESS, 0x40, 0xFF);
    glColor4ub(0, 255, 0, 255);
    rect(0.0, 0.0, 4.0, 4.0);
    assert_eq!(o.pixel(1, 1), RED);
    glStencilFunc(GL_LESS, 0x05, 0xFF);
    rect(0.0, 0.0, 4.0, 4.0);
    assert_eq!(o.pixel(1, 1), GREEN);
}

// ---------------------------------------------------------------------------
// Depth test (§4.1.6)

fn full_quad_at(z: f32) {
    glBegin(GL_QUADS);
    for (x, y) in [(0.0, 0.0), (16.0, 0.0), (16.0, 16.0), (0.0, 16.0)] {
        glVertex3f(x, y, z);
    }
    glEnd();
}

/// Writes depth 0.5 everywhere, then draws the same full quad nearer
/// (column 0), at the same depth (column 1) and farther (column 2), each
/// through a scissor box, under `func`; returns which columns were drawn.
fn depth_columns(func: GLenum) -> [bool; 3] {
    let o = canvas();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    full_quad_at(0.0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glDepthFunc(func);
    glEnable(GL_SCISSOR_TEST);
    glColor4ub(255, 255, 255, 255);
    for (i, z) in [0.5f32, 0.0, -0.5].into_iter().enumerate() {
        glScissor(i as i32 * 4, 0, 4, 4);
        full_quad_at(z);
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    [0, 1, 2].map(|i| o.pixel(i * 4 + 1, 1)[0] != 0)
}

#[test]
fn depth_test_compares_fragment_depth_with_the_stored_depth_for_each_function() {
    let cases: [(GLenum, [bool; 3]); 8] = [
        (GL_NEVER, [false, false, false]),
        (GL_LESS, [true, false, false]),
        (GL_EQUAL, [false, true, false]),
        (GL_LEQUAL, [true, true, false]),
        (GL_GREATER, [false, false, true]),
        (GL_NOTEQUAL, [true, false, true]),
        (GL_GEQUAL, [false, true, true]),
        (GL_ALWAYS, [true, true, true]),
    ];
    for (func, want) in cases {
        assert_eq!(depth_columns(func), want, "func {func:#x} (columns: nearer, equal, farther)");
    }
}

// ---------------------------------------------------------------------------
// Logic op (§4.1.10)

fn logic_result(op: GLenum, src: [u8; 4], dst: [u8; 4]) -> [u8; 4] {
    let o = canvas();
    glClearColor(dst[0] as f32 / 255.0, dst[1] as f32 / 255.0, dst[2] as f32 / 255.0, dst[3] as f32 / 255.0);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(o.pixel(1, 1), dst);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(op);
    glColor4ub(src[0], src[1], src[2], src[3]);
    rect(0.0, 0.0, 4.0, 4.0);
    assert_eq!(glGetError(), GL_NO_ERROR);
    o.pixel(1, 1)
}

#[test]
fn logic_ops_combine_source_and_destination_bits() {
    let (s, d) = ([0xACu8, 0x53, 0xFF, 0x00], [0xCAu8, 0x35, 0x0F, 0xF0]);
    let per = |f: fn(u8, u8) -> u8| [0, 1, 2, 3].map(|i| f(s[i], d[i]));
    let cases: [(GLenum, [u8; 4]); 16] = [
        (GL_CLEAR, [0; 4]),
        (GL_AND, per(|s, d| s & d)),
        (GL_AND_REVERSE, per(|s, d| s & !d)),
        (GL_COPY, s),
        (GL_AND_INVERTED, per(|s, d| !s & d)),
        (GL_NOOP, d),
        (GL_XOR, per(|s, d| s ^ d)),
        (GL_OR, per(|s, d| s | d)),
        (GL_NOR, per(|s, d| !(s | d))),
        (GL_EQUIV, per(|s, d| !(s ^ d))),
        (GL_INVERT, per(|_, d| !d)),
        (GL_OR_REVERSE, per(|s, d| s | !d)),
        (GL_COPY_INVERTED, per(|s, _| !s)),
        (GL_OR_INVERTED, per(|s, d| !s | d)),
        (GL_NAND, per(|s, d| !(s & d))),
        (GL_SET, [0xFF; 4]),
    ];
    assert_eq!(per(|s, d| s & d), [0x88, 0x11, 0x0F, 0x00]);
    for (op, want) in cases {
        assert_eq!(logic_result(op, s, d), want, "op {op:#x}");
    }
}

#[test]
fn logic_op_xor_twice_restores_the_destination() {
    let o = canvas();
    glClearColor(12.0 / 255.0, 34.0 / 255.0, 56.0 / 255.0, 78.0 / 255.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor4ub(0xF0, 0x0F, 0xAA, 0x55);
    rect(0.0, 0.0, 16.0, 16.0);
    assert_eq!(o.pixel(5, 5), [12 ^ 0xF0, 34 ^ 0x0F, 56 ^ 0xAA, 78 ^ 0x55]);
    rect(0.0, 0.0, 16.0, 16.0);
    assert_eq!(o.pixel(5, 5), [12, 34, 56, 78]);
}

#[test]
fn logic_op_takes_precedence_over_blending() {
    let o = canvas();
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_ZERO);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_COPY);
    glColor4ub(10, 20, 30, 40);
    rect(0.0, 0.0, 4.0, 4.0);
    assert_eq!(o.pixel(1, 1), [10, 20, 30, 40]);
}

// ---------------------------------------------------------------------------
// Blending (§4.1.8)

fn blend_result(setup: impl FnOnce(), src: [u8; 4], dst: [u8; 4]) -> [u8; 4] {
    let o = canvas();
    glClearColor(dst[0] as f32 / 255.0, dst[1] as f32 / 255.0, dst[2] as f32 / 255.0, dst[3] as f32 / 255.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    setup();
    glColor4ub(src[0], src[1], src[2], src[3]);
    rect(0.0, 0.0, 4.0, 4.0);
    assert_eq!(glGetError(), GL_NO_ERROR);
    o.pixel(1, 1)
}

const S: [u8; 4] = [200, 50, 100, 255];
const D: [u8; 4] = [100, 150, 100, 50];

#[test]
fn blend_equation_min_and_max_ignore_the_factors() {
    let eq = |mode| move || {
        glBlendEquation(mode);
        glBlendFunc(GL_ZERO, GL_ZERO);
    };
    assert_eq!(blend_result(eq(GL_MIN), S, D), [100, 50, 100, 50]);
    assert_eq!(blend_result(eq(GL_MAX), S, D), [200, 150, 100, 255]);
}

#[test]
fn blend_equation_subtract_and_reverse_subtract_clamp_at_zero() {
    let eq = |mode| move || {
        glBlendEquation(mode);
        glBlendFunc(GL_ONE, GL_ONE);
    };
    assert_eq!(blend_result(eq(GL_FUNC_SUBTRACT), S, D), [100, 0, 0, 205]);
    assert_eq!(blend_result(eq(GL_FUNC_REVERSE_SUBTRACT), S, D), [0, 100, 0, 0]);
}

#[test]
fn blend_color_feeds_the_constant_factors() {
    let k = |sf, df| move || {
        glBlendColor(0.2, 0.4, 0.6, 0.8);
        glBlendFunc(sf, df);
    };
    let white = [255u8; 4];
    assert_eq!(blend_result(k(GL_CONSTANT_COLOR, GL_ZERO), white, [0; 4]), [51, 102, 153, 204]);
    assert_eq!(blend_result(k(GL_ZERO, GL_ONE_MINUS_CONSTANT_COLOR), [0; 4], white), [204, 153, 102, 51]);
    assert_eq!(blend_result(k(GL_CONSTANT_ALPHA, GL_ZERO), white, [0; 4]), [204; 4]);
    assert_eq!(blend_result(k(GL_ZERO, GL_ONE_MINUS_CONSTANT_ALPHA), [0; 4], white), [51; 4]);
}

#[test]
fn blend_func_separate_uses_its_own_factors_for_alpha() {
    let sep = |a, b, c, d| move || glBlendFuncSeparate(a, b, c, d);
    assert_eq!(
        blend_result(sep(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO), [255, 0, 0, 128], [0, 0, 255, 255]),
        [128, 0, 127, 128]
    );
    assert_eq!(blend_result(sep(GL_ZERO, GL_ONE, GL_ONE, GL_ZERO), S, D), [100, 150, 100, 255]);
    assert_eq!(blend_result(sep(GL_ONE, GL_ZERO, GL_ZERO, GL_ONE), S, D), [200, 50, 100, 50]);
}

#[test]
fn src_alpha_saturate_uses_min_of_source_alpha_and_one_minus_destination_alpha() {
    // f = min(204/255, 1 − 102/255) = 153/255 for RGB and 1 for alpha:
    // 200·153/255 + 10 = 130; 204 + 102 clamps to 255.
    let sat = || glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
    assert_eq!(blend_result(sat, [200, 200, 200, 204], [10, 10, 10, 102]), [130, 130, 130, 255]);
    // With a small source alpha the source alpha is the minimum: 200·51/255 = 40.
    assert_eq!(blend_result(sat, [200, 200, 200, 51], [10, 10, 10, 102]), [50, 50, 50, 153]);
}

// ---------------------------------------------------------------------------
// Depth range and viewport (§2.11.1)

fn depth_at(x: i32, y: i32) -> f32 {
    let mut v = [0.0f32; 1];
    glFinish();
    unsafe { glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, v.as_mut_ptr().cast()) };
    v[0]
}

fn window_depth_of(z: f32, near: f64, far: f64) -> f32 {
    let _o = canvas();
    glDepthRange(near, far);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    full_quad_at(z);
    assert_eq!(glGetError(), GL_NO_ERROR);
    depth_at(5, 5)
}

#[test]
fn depth_range_maps_normalized_depth_onto_near_far() {
    // glOrtho(…, -1, 1) gives z_ndc = −z; z_w = n + (f − n)(z_ndc + 1)/2.
    let tol = 1e-6;
    let cases = [(0.0, 0.0, 1.0, 0.5), (0.5, 0.0, 1.0, 0.25), (0.0, 0.25, 0.75, 0.5), (0.5, 0.25, 0.75, 0.375), (-0.5, 0.25, 0.75, 0.625), (0.5, 1.0, 0.0, 0.75)];
    for (z, n, f, want) in cases {
        let got = window_depth_of(z, n, f);
        assert!((got - want).abs() <= tol, "z {z} with range ({n}, {f}): {got}, want {want}");
    }
}

#[test]
fn depth_range_values_are_clamped_to_zero_one() {
    let _o = canvas();
    glDepthRange(-1.0, 2.0);
    let r = floats::<2>(GL_DEPTH_RANGE);
    assert_eq!(r, [0.0, 1.0]);
}

#[test]
fn viewport_offset_maps_clip_space_onto_the_viewport_rectangle() {
    let o = canvas();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glViewport(4, 2, 8, 8);
    glColor4ub(255, 255, 255, 255);
    rect(-1.0, -1.0, 1.0, 1.0);
    assert_eq!(lit(&o), block(4..=11, 2..=9));
    // Geometry beyond the viewport is clipped to it.
    glClear(GL_COLOR_BUFFER_BIT);
    rect(-3.0, -3.0, 3.0, 3.0);
    assert_eq!(lit(&o), block(4..=11, 2..=9));
    // A quarter of the clip square lands in the viewport's upper-right quarter.
    glClear(GL_COLOR_BUFFER_BIT);
    rect(0.0, 0.0, 1.0, 1.0);
    assert_eq!(lit(&o), block(8..=11, 6..=9));
}

// ---------------------------------------------------------------------------
// glReadPixels (§4.3.2)

/// A distinct colour per pixel of a 4 × 3 area at the origin.
fn pattern(x: i32, y: i32) -> [u8; 4] {
    [(x * 40 + 10) as u8, (y * 50 + 20) as u8, (200 - x * 10 - y) as u8, (255 - x - 4 * y) as u8]
}

fn draw_pattern() -> Offscreen {
    let o = canvas();
    glBegin(GL_POINTS);
    for y in 0..3 {
        for x in 0..4 {
            let c = pattern(x, y);
            glColor4ub(c[0], c[1], c[2], c[3]);
            glVertex2f(x as f32 + 0.5, y as f32 + 0.5);
        }
    }
    glEnd();
    for y in 0..3 {
        for x in 0..4 {
            assert_eq!(o.pixel(x, y), pattern(x, y), "pattern at ({x}, {y})");
        }
    }
    o
}

fn read(x: i32, y: i32, w: i32, h: i32, format: GLenum, ty: GLenum, len: usize) -> Vec<u8> {
    let mut out = vec![0xEEu8; len];
    glFinish();
    unsafe { glReadPixels(x, y, w, h, format, ty, out.as_mut_ptr().cast()) };
    assert_eq!(glGetError(), GL_NO_ERROR);
    out
}

#[test]
fn read_pixels_rgba_and_bgra_return_each_pixel_in_order() {
    let _o = draw_pattern();
    let rgba = read(0, 0, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, 48);
    let bgra = read(0, 0, 4, 3, GL_BGRA, GL_UNSIGNED_BYTE, 48);
    for y in 0..3 {
        for x in 0..4 {
            let i = ((y * 4 + x) * 4) as usize;
            let [r, g, b, a] = pattern(x, y);
            assert_eq!(&rgba[i..i + 4], &[r, g, b, a], "RGBA ({x}, {y})");
            assert_eq!(&bgra[i..i + 4], &[b, g, r, a], "BGRA ({x}, {y})");
        }
    }
    // A sub-rectangle starts at its own origin.
    let sub = read(1, 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, 16);
    assert_eq!(&sub[0..4], &pattern(1, 1));
    assert_eq!(&sub[12..16], &pattern(2, 2));
}

#[test]
fn read_pixels_rgb_rows_start_at_the_pack_alignment() {
    let _o = draw_pattern();
    // 3 pixels × 3 bytes = 9 bytes a row: padded to 12 with alignment 4.
    let a4 = read(0, 0, 3, 3, GL_RGB, GL_UNSIGNED_BYTE, 36);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    let a1 = read(0, 0, 3, 3, GL_RGB, GL_UNSIGNED_BYTE, 27);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    let a8 = read(0, 0, 3, 3, GL_RGB, GL_UNSIGNED_BYTE, 48);
    for y in 0..3 {
        for x in 0..3 {
            let p = &pattern(x, y)[..3];
            let (x, y) = (x as usize, y as usize);
            assert_eq!(&a4[y * 12 + x * 3..][..3], p, "alignment 4 ({x}, {y})");
            assert_eq!(&a1[y * 9 + x * 3..][..3], p, "alignment 1 ({x}, {y})");
            assert_eq!(&a8[y * 16 + x * 3..][..3], p, "alignment 8 ({x}, {y})");
        }
    }
}

#[test]
fn read_pixels_alpha_returns_one_byte_per_pixel() {
    let _o = draw_pattern();
    let a = read(0, 0, 4, 3, GL_ALPHA, GL_UNSIGNED_BYTE, 12);
    for y in 0..3 {
        for x in 0..4 {
            assert_eq!(a[(y * 4 + x) as usize], pattern(x, y)[3], "({x}, {y})");
        }
    }
}

#[test]
fn read_pixels_luminance_is_the_clamped_sum_of_red_green_and_blue() {
    let _o = canvas();
    glClearColor(10.0 / 255.0, 20.0 / 255.0, 30.0 / 255.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    assert_eq!(read(0, 0, 2, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, 2), vec![60, 60]);
    glClearColor(0.5, 0.5, 0.5, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(read(0, 0, 2, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, 2), vec![255, 255]);
}

#[test]
fn read_pixels_depth_component_returns_window_depth() {
    let _o = canvas();
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_QUADS); // window z 0.25 over x 0..8
    for (x, y) in [(0.0, 0.0), (8.0, 0.0), (8.0, 16.0), (0.0, 16.0)] {
        glVertex3f(x, y, 0.5);
    }
    glEnd();
    let mut d = [0.0f32; 16];
    glFinish();
    unsafe { glReadPixels(0, 3, 16, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d.as_mut_ptr().cast()) };
    for (x, &v) in d.iter().enumerate() {
        let want = if x < 8 { 0.25 } else { 1.0 };
        assert!((v - want).abs() <= 1e-6, "x = {x}: {v}, want {want}");
    }
}

#[test]
fn read_pixels_stencil_index_returns_stored_values() {
    let _o = canvas();
    glClearStencil(7);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 3, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    rect(0.0, 0.0, 2.0, 16.0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    assert_eq!(read(0, 5, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, 4), vec![3, 3, 7, 7]);
}

#[test]
fn read_pixels_honours_pack_row_length_skip_pixels_and_skip_rows() {
    let _o = draw_pattern();
    let (row_length, skip_pixels, skip_rows) = (6usize, 1usize, 2usize);
    glPixelStorei(GL_PACK_ROW_LENGTH, row_length as GLint);
    glPixelStorei(GL_PACK_SKIP_PIXELS, skip_pixels as GLint);
    glPixelStorei(GL_PACK_SKIP_ROWS, skip_rows as GLint);
    let len = (skip_rows + 3) * row_length * 4;
    let out = read(0, 0, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, len);
    let mut written = vec![false; len];
    for y in 0..3usize {
        for x in 0..4usize {
            let at = ((skip_rows + y) * row_length + skip_pixels + x) * 4;
            assert_eq!(&out[at..at + 4], &pattern(x as i32, y as i32), "({x}, {y})");
            written[at..at + 4].iter_mut().for_each(|w| *w = true);
        }
    }
    for (i, (&b, &w)) in out.iter().zip(&written).enumerate() {
        if !w {
            assert_eq!(b, 0xEE, "byte {i} outside the packed groups was written");
        }
    }
}

#[test]
fn line_stipple_drops_fragments_by_pattern_bit_and_runs_on_along_a_strip() {
    let o = Offscreen::new(32, 4);
    o.pixel_projection();
    glEnable(GL_LINE_STIPPLE);
    // 0x00FF with factor 2: on for 16 fragments, off for 16.
    glLineStipple(2, 0x00FF);
    glBegin(GL_LINE_STRIP);
    glVertex2f(0.5, 1.5);
    glVertex2f(10.5, 1.5);
    glVertex2f(31.5, 1.5);
    glEnd();
    glFinish();
    let lit: Vec<bool> = (0..32).map(|x| o.pixel(x, 1)[0] == 255).collect();
    // Fragments 0..15 on, 16..30 off: the counter does not restart at the
    // strip's middle vertex (x = 10).
    assert!(lit[..16].iter().all(|&l| l), "{lit:?}");
    assert!(lit[16..31].iter().all(|&l| !l), "{lit:?}");
    // GL_LINES restarts the counter for each segment.
    glClear(GL_COLOR_BUFFER_BIT);
    glLineStipple(1, 0x0003); // two on, fourteen off
    glBegin(GL_LINES);
    glVertex2f(0.5, 2.5);
    glVertex2f(8.5, 2.5);
    glVertex2f(8.5, 2.5);
    glVertex2f(16.5, 2.5);
    glEnd();
    glFinish();
    let lit: Vec<usize> = (0..32).filter(|&x| o.pixel(x, 2)[0] == 255).map(|x| x as usize).collect();
    assert_eq!(lit, vec![0, 1, 8, 9]);
    let mut v = 0;
    unsafe { glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &mut v) };
    assert_eq!(v, 3);
}

#[test]
fn polygon_stipple_masks_filled_polygons_by_window_position_and_round_trips() {
    let o = Offscreen::new(8, 8);
    o.pixel_projection();
    // Rows alternate 0xAA and 0x55 bytes: a checkerboard, MSB first, so
    // pixel 0 of row 0 is set (bit 7 of 0xAA).
    let mut mask = [0u8; 128];
    for j in 0..32 {
        for b in 0..4 {
            mask[4 * j + b] = if j % 2 == 0 { 0xAA } else { 0x55 };
        }
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    unsafe { glPolygonStipple(mask.as_ptr()) };
    glEnable(GL_POLYGON_STIPPLE);
    quad(0.0, 0.0, 8.0, 8.0, 0.0);
    for y in 0..8 {
        for x in 0..8 {
            let on = (x + y) % 2 == 0;
            assert_eq!(o.pixel(x, y)[0] == 255, on, "pixel ({x}, {y})");
        }
    }
    // Lines are not stippled by it.
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    glVertex2f(0.0, 3.5);
    glVertex2f(8.0, 3.5);
    glEnd();
    assert!((0..8).all(|x| o.pixel(x, 3)[0] == 255));
    let mut back = [0u8; 128];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    unsafe { glGetPolygonStipple(back.as_mut_ptr()) };
    assert_eq!(back, mask);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

/// A lit, smooth-shaded grid of 48 × 48 vertices (more than the vertex
/// cache holds, so cached vertices are evicted and reloaded) with colours,
/// normals and texture coordinates from arrays: glDrawElements, which
/// transforms a shared vertex once while it stays cached, gives the image
/// of glDrawArrays over the same vertices copied out per element.
#[test]
fn draw_elements_with_shared_vertices_gives_the_image_of_the_same_vertices_unshared() {
    const N: usize = 48;
    let o = Offscreen::new(96, 96);
    o.pixel_projection();
    let (mut xyz, mut rgba, mut nrm) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..N {
        for i in 0..N {
            let (x, y) = (i as f32 * 2.0, j as f32 * 2.0);
            xyz.extend([x, y, ((i * 7 + j * 3) % 11) as f32 * 0.05]);
            rgba.extend([(i * 5) as u8, (j * 5) as u8, ((i + j) * 3) as u8, 255]);
            let (a, b) = (i as f32 * 0.3, j as f32 * 0.2);
            let n = [a.sin() * 0.5, b.cos() * 0.5, 1.0f32];
            let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            nrm.extend(n.map(|c| c / l));
        }
    }
    let mut indices: Vec<u32> = Vec::new();
    for j in 0..N - 1 {
        for i in 0..N - 1 {
            let k = (j * N + i) as u32;
            indices.extend([k, k + 1, k + N as u32 + 1, k, k + N as u32 + 1, k + N as u32]);
        }
    }
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    unsafe { glLightfv(GL_LIGHT0, GL_POSITION, [0.3f32, 0.5, 1.0, 0.0].as_ptr()) };
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0);
    unsafe { glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, [0.6f32, 0.6, 0.6, 1.0].as_ptr()) };
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    let draw = |xyz: &[f32], rgba: &[u8], nrm: &[f32], elements: Option<&[u32]>| {
        glClear(GL_COLOR_BUFFER_BIT);
        glVertexPointer(3, GL_FLOAT, 0, xyz.as_ptr().cast());
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba.as_ptr().cast());
        glNormalPointer(GL_FLOAT, 0, nrm.as_ptr().cast());
        match elements {
            Some(e) => unsafe { glDrawElements(GL_TRIANGLES, e.len() as GLsizei, GL_UNSIGNED_INT, e.as_ptr().cast()) },
            None => glDrawArrays(GL_TRIANGLES, 0, (xyz.len() / 3) as GLsizei),
        }
        snapshot(&o)
    };
    let shared = draw(&xyz, &rgba, &nrm, Some(&indices));
    let (mut x2, mut c2, mut n2) = (Vec::new(), Vec::new(), Vec::new());
    for &k in &indices {
        let k = k as usize;
        x2.extend_from_slice(&xyz[3 * k..3 * k + 3]);
        c2.extend_from_slice(&rgba[4 * k..4 * k + 4]);
        n2.extend_from_slice(&nrm[3 * k..3 * k + 3]);
    }
    let unshared = draw(&x2, &c2, &n2, None);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert!(shared.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count() > 90 * 90, "the grid covers the canvas");
    assert!(shared == unshared, "glDrawElements differs from glDrawArrays on the same vertices");
}

/// A grid whose triangles cross the near and far planes and a client clip
/// plane, its vertices shared through glDrawElements (where an array draw
/// tests each vertex against the clip planes once, for all its triangles):
/// the image is that of glDrawArrays over the same vertices copied out per
/// element, and the clipping shows (the clip plane's side is empty, and
/// triangles beyond the near and far planes are cut).
#[test]
fn draw_elements_clips_shared_vertices_as_it_clips_unshared_ones() {
    const N: usize = CLIPPED_GRID;
    let (o, xyz, rgba) = clipped_grid();
    let mut indices: Vec<u32> = Vec::new();
    for j in 0..N - 1 {
        for i in 0..N - 1 {
            let k = (j * N + i) as u32;
            indices.extend([k, k + 1, k + N as u32 + 1, k, k + N as u32 + 1, k + N as u32]);
        }
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    let draw = |xyz: &[f32], rgba: &[u8], elements: Option<&[u32]>| {
        glClear(GL_COLOR_BUFFER_BIT);
        glVertexPointer(3, GL_FLOAT, 0, xyz.as_ptr().cast());
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba.as_ptr().cast());
        match elements {
            Some(e) => unsafe { glDrawElements(GL_TRIANGLES, e.len() as GLsizei, GL_UNSIGNED_INT, e.as_ptr().cast()) },
            None => glDrawArrays(GL_TRIANGLES, 0, (xyz.len() / 3) as GLsizei),
        }
        snapshot(&o)
    };
    let shared = draw(&xyz, &rgba, Some(&indices));
    let (mut x2, mut c2) = (Vec::new(), Vec::new());
    for &k in &indices {
        let k = k as usize;
        x2.extend_from_slice(&xyz[3 * k..3 * k + 3]);
        c2.extend_from_slice(&rgba[4 * k..4 * k + 4]);
    }
    let unshared = draw(&x2, &c2, None);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_grid_clipped(&shared, "glDrawElements");
    assert!(shared == unshared, "glDrawElements clips differently from glDrawArrays on the same vertices");
}

/// Vertices per side of [`clipped_grid`].
const CLIPPED_GRID: usize = 25;

/// A 96 × 96 canvas in pixel projection with a client clip plane keeping
/// y ≥ 20 (eye coordinates are pixels here), and a grid of 25 × 25
/// vertices 4 pixels apart whose eye z runs from −1.6 to 1.6 across it,
/// past both the near and the far plane, each with its own colour: the
/// canvas, positions, RGBA bytes.
fn clipped_grid() -> (Offscreen, Vec<f32>, Vec<u8>) {
    const N: usize = CLIPPED_GRID;
    let o = Offscreen::new(96, 96);
    o.pixel_projection();
    unsafe { glClipPlane(GL_CLIP_PLANE0, [0.0f64, 1.0, 0.0, -20.0].as_ptr()) };
    glEnable(GL_CLIP_PLANE0);
    let (mut xyz, mut rgba) = (Vec::new(), Vec::new());
    for j in 0..N {
        for i in 0..N {
            // Eye z from −1.6 to 1.6 across the grid: the view volume keeps −1 ≤ z ≤ 1.
            let z = (i as f32 / (N - 1) as f32) * 3.2 - 1.6;
            xyz.extend([i as f32 * 4.0, j as f32 * 4.0, z]);
            rgba.extend([200, (j * 10) as u8, (i * 10) as u8, 255]);
        }
    }
    (o, xyz, rgba)
}

/// The clipping shows in an image of [`clipped_grid`]: its middle is drawn,
/// nothing below the clip plane, nothing beyond the near and far planes.
fn assert_grid_clipped(image: &[u8], what: &str) {
    let drawn = |x: i32, y: i32| image[4 * (y * 96 + x) as usize] != 0;
    assert!(drawn(48, 60), "{what}: the middle of the grid is drawn");
    assert!(!drawn(48, 10), "{what}: below the clip plane nothing is drawn");
    assert!(!drawn(2, 60) && !drawn(94, 60), "{what}: beyond the far and near planes nothing is drawn");
}

/// The clipped grid's rows as strips and quads between glBegin and glEnd,
/// where a block of eight vertices or more has each vertex tested against
/// the clip planes once for all its triangles: each mode gives the image of
/// the same vertices from glDrawArrays (which tests them per triangle), and
/// the clipping shows.
#[test]
fn glbegin_strips_and_quads_clip_shared_vertices_as_arrays_do() {
    const N: usize = CLIPPED_GRID;
    let (o, xyz, rgba) = clipped_grid();
    for (mode, name) in [(GL_TRIANGLE_STRIP, "GL_TRIANGLE_STRIP"), (GL_QUAD_STRIP, "GL_QUAD_STRIP"), (GL_QUADS, "GL_QUADS")] {
        // Each row of quads as its vertices in the mode's order.
        let rows: Vec<Vec<usize>> = (0..N - 1)
            .map(|j| {
                let (a, c) = (|i: usize| j * N + i, |i: usize| (j + 1) * N + i);
                if mode == GL_QUADS {
                    (0..N - 1).flat_map(|i| [a(i), a(i + 1), c(i + 1), c(i)]).collect()
                } else {
                    (0..N).flat_map(|i| [c(i), a(i)]).collect()
                }
            })
            .collect();
        glClear(GL_COLOR_BUFFER_BIT);
        for row in &rows {
            glBegin(mode);
            for &k in row {
                unsafe {
                    glColor4ubv(rgba[4 * k..].as_ptr());
                    glVertex3fv(xyz[3 * k..].as_ptr());
                }
            }
            glEnd();
        }
        let immediate = snapshot(&o);
        glClear(GL_COLOR_BUFFER_BIT);
        for row in &rows {
            let x: Vec<f32> = row.iter().flat_map(|&k| xyz[3 * k..3 * k + 3].to_vec()).collect();
            let c: Vec<u8> = row.iter().flat_map(|&k| rgba[4 * k..4 * k + 4].to_vec()).collect();
            draw_coloured_arrays(mode, &x, c.as_ptr().cast(), GL_UNSIGNED_BYTE);
        }
        let arrays = snapshot(&o);
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_grid_clipped(&immediate, name);
        assert!(immediate == arrays, "{name}: glBegin/glEnd clips differently from glDrawArrays at {} pixels", immediate.chunks(4).zip(arrays.chunks(4)).filter(|(a, b)| a != b).count());
    }
}

/// An 8 × 8 two-colour checker, bound to unit `unit` and enabled there.
fn bind_checker(unit: GLenum, a: [u8; 4], b: [u8; 4]) {
    let texels: Vec<u8> = (0..64).flat_map(|i| if (i % 8 + i / 8) % 2 == 0 { a } else { b }).collect();
    glActiveTextureARB(unit);
    texture_2d(8, 8, &texels, GL_LINEAR, GL_MODULATE);
    glActiveTextureARB(GL_TEXTURE0_ARB);
}

/// `glDrawArrays` of `mode` over the vertices `xyz` (three floats each)
/// with four colour components of `color_type` each at `rgba`.
fn draw_coloured_arrays(mode: GLenum, xyz: &[f32], rgba: *const std::ffi::c_void, color_type: GLenum) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, xyz.as_ptr().cast());
    glColorPointer(4, color_type, 0, rgba);
    glDrawArrays(mode, 0, (xyz.len() / 3) as GLsizei);
}

/// A pseudo-random value in [0, 1) from `i` (the same in every context).
fn scatter(i: usize, k: usize) -> f32 {
    (((i * 2654435761 + k * 40503) >> 7) % 1000) as f32 / 1000.0
}

/// Draws that each consume another set of attributes, along the paths a
/// draw can take: glBegin/glEnd (recorded, and long enough to go in
/// chunks), array draws held whole, in chunks and through indices.
/// Each sets up and restores its own state, on a 64 × 64 pixel projection.
const SEQUENCE_DRAWS: [(&str, fn()); 6] = [
    ("a fogged, textured, smooth-coloured fan", || {
        bind_checker(GL_TEXTURE0_ARB, [250, 240, 20, 255], [10, 60, 200, 255]);
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR as i32);
        glFogf(GL_FOG_START, 0.0);
        glFogf(GL_FOG_END, 2.0);
        glBegin(GL_TRIANGLE_FAN);
        for k in 0..7 {
            let a = k as f32 * 0.9;
            let (x, y) = if k == 0 { (32.0, 32.0) } else { (32.0 + 30.0 * a.cos(), 32.0 + 30.0 * a.sin()) };
            glColor4f(scatter(k, 0), scatter(k, 1), scatter(k, 2), 1.0);
            glTexCoord2f(x / 20.0, y / 23.0);
            glVertex3f(x, y, -scatter(k, 3));
        }
        glEnd();
    }),
    ("a smooth-coloured strip from arrays", || {
        let xyz: Vec<f32> = (0..12).flat_map(|i| [4.0 + i as f32 * 5.0, if i % 2 == 0 { 5.0 } else { 58.0 }, 0.0]).collect();
        let rgba: Vec<f32> = (0..12).flat_map(|i| [scatter(i, 4), scatter(i, 5), scatter(i, 6), 1.0]).collect();
        draw_coloured_arrays(GL_TRIANGLE_STRIP, &xyz, rgba.as_ptr().cast(), GL_FLOAT);
    }),
    ("6,000 small triangles from arrays, in chunks", || {
        let (mut xyz, mut rgba) = (Vec::new(), Vec::new());
        for t in 0..2000 {
            let (cx, cy) = (scatter(t, 7) * 60.0 + 2.0, scatter(t, 8) * 60.0 + 2.0);
            for k in 0..3 {
                let a = k as f32 * 2.1 + scatter(t, 9);
                xyz.extend([cx + 3.0 * a.cos(), cy + 3.0 * a.sin(), 0.0]);
                rgba.extend([scatter(t, k), scatter(t, k + 3), scatter(t, k + 6), 255.0].map(|c| (c * 255.0) as u8));
            }
        }
        draw_coloured_arrays(GL_TRIANGLES, &xyz, rgba.as_ptr().cast(), GL_UNSIGNED_BYTE);
    }),
    ("a smooth-coloured line loop", || {
        glBegin(GL_LINE_LOOP);
        for k in 0..9 {
            let a = k as f32 * 0.7;
            glColor3f(scatter(k, 10), scatter(k, 11), 1.0);
            glVertex2f(32.0 + 25.0 * a.cos(), 32.0 + 20.0 * a.sin());
        }
        glEnd();
    }),
    ("an indexed grid on two texture units", || {
        bind_checker(GL_TEXTURE0_ARB, [255, 255, 255, 255], [90, 90, 90, 255]);
        bind_checker(GL_TEXTURE1_ARB, [255, 120, 0, 255], [0, 200, 255, 255]);
        let (mut xyz, mut st, mut indices) = (Vec::new(), Vec::new(), Vec::new());
        for j in 0..9 {
            for i in 0..9 {
                xyz.extend([i as f32 * 7.5 + 2.0, j as f32 * 7.5 + 2.0, 0.0f32]);
                st.extend([i as f32 * 0.3, j as f32 * 0.25]);
            }
        }
        for j in 0..8u32 {
            for i in 0..8u32 {
                let k = j * 9 + i;
                indices.extend([k, k + 1, k + 10, k, k + 10, k + 9]);
            }
        }
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, xyz.as_ptr().cast());
        for unit in [GL_TEXTURE0_ARB, GL_TEXTURE1_ARB] {
            glClientActiveTextureARB(unit);
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glTexCoordPointer(2, GL_FLOAT, 0, st.as_ptr().cast());
        }
        glClientActiveTextureARB(GL_TEXTURE0_ARB);
        glColor3f(0.9, 0.8, 0.7);
        unsafe { glDrawElements(GL_TRIANGLES, indices.len() as GLsizei, GL_UNSIGNED_INT, indices.as_ptr().cast()) };
    }),
    ("5,001 lit vertices from glBegin/glEnd, in chunks", || {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE as i32);
        glBegin(GL_TRIANGLES);
        for t in 0..1667 {
            let (cx, cy) = (scatter(t, 12) * 60.0 + 2.0, scatter(t, 13) * 60.0 + 2.0);
            for k in 0..3 {
                let a = k as f32 * 2.1 * if t % 2 == 0 { 1.0 } else { -1.0 };
                glNormal3f(scatter(t, k) - 0.5, scatter(t, k + 1) - 0.5, 1.0);
                glVertex2f(cx + 4.0 * a.cos(), cy + 4.0 * a.sin());
            }
        }
        glEnd();
    }),
];

/// A context keeps a draw's vertex and job vectors for the next draw, which
/// may consume other attributes and take another path: every draw of a
/// sequence gives the bytes it gives as the first draw of a fresh context.
#[test]
fn each_draw_of_a_sequence_gives_the_bytes_it_gives_in_a_fresh_context() {
    let run = |o: &Offscreen, draw: fn()| {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glPushAttrib(GL_ALL_ATTRIB_BITS);
        glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
        draw();
        glPopClientAttrib();
        glPopAttrib();
        assert_eq!(glGetError(), GL_NO_ERROR);
        snapshot(o)
    };
    let in_sequence: Vec<Vec<u8>> = {
        let o = Offscreen::new(64, 64);
        o.pixel_projection();
        SEQUENCE_DRAWS.iter().map(|&(_, draw)| run(&o, draw)).collect()
    };
    for (&(name, draw), after_others) in SEQUENCE_DRAWS.iter().zip(&in_sequence) {
        let o = Offscreen::new(64, 64);
        o.pixel_projection();
        let first = run(&o, draw);
        assert!(first.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count() > 100, "{name} draws something");
        assert!(first == *after_others, "{name} differs after the other draws");
    }
}
