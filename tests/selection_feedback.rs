//! Selection and feedback (GL 1.5 §5.2–5.3) through the C ABI: picking
//! overlapping quads by name with their depth ranges, the token stream of
//! every feedback type (clipping, culling, polygon mode, flat shading, edge
//! flags, pass-through, pixel rectangles), overflow, `glRenderMode`'s
//! return values, state queries, display lists, and the errors.

mod common;
use common::*;
use softgl::*;

fn error() -> GLenum {
    glGetError()
}

/// Window z in [0, 1] as a hit record holds it.
fn zword(z: f64) -> u32 {
    (z * u32::MAX as f64).round() as u32
}

/// Selects over `draw` with a buffer of `n` words: (glRenderMode's value,
/// the words written).
fn select(n: usize, draw: impl FnOnce()) -> (i32, Vec<u32>) {
    let mut buf = vec![0xDEAD_BEEFu32; n];
    unsafe { glSelectBuffer(n as GLsizei, buf.as_mut_ptr()) };
    assert_eq!(glRenderMode(GL_SELECT), 0);
    draw();
    let hits = glRenderMode(GL_RENDER);
    (hits, buf)
}

/// Feedback values agree to within the f32 rounding of the vertex
/// transformation (window coordinates of a few pixels).
#[track_caller]
fn assert_close(got: &[f32], want: &[f32]) {
    assert_eq!(got.len(), want.len(), "{got:?} vs {want:?}");
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() <= 1e-5 * w.abs().max(1.0), "{got:?} vs {want:?}");
    }
}

fn feedback(ty: GLenum, n: usize, draw: impl FnOnce()) -> (i32, Vec<f32>) {
    let mut buf = vec![-7.0f32; n];
    unsafe { glFeedbackBuffer(n as GLsizei, ty, buf.as_mut_ptr()) };
    assert_eq!(glRenderMode(GL_FEEDBACK), 0);
    draw();
    let count = glRenderMode(GL_RENDER);
    (count, buf)
}

/// glOrtho over the pixels with z in [-1, 1] → window z = (1 − z)/2
/// (glOrtho's near plane is at z = +1 in eye space... eye z = −near).
fn window_z(z: f32) -> f64 {
    (1.0 - z as f64) / 2.0
}

#[test]
fn picking_overlapping_quads_reports_names_and_depth_ranges() {
    let o = Offscreen::new(40, 40);
    o.pixel_projection();
    glClearColor(0.2, 0.4, 0.6, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    let before = o.buf.clone();
    let (hits, buf) = select(64, || {
        glInitNames();
        glPushName(1);
        quad(5.0, 5.0, 25.0, 25.0, 0.5);
        glLoadName(2);
        // A tilted quad: depths 0.2 to −0.6 across it.
        glBegin(GL_QUADS);
        glVertex3f(15.0, 15.0, 0.2);
        glVertex3f(35.0, 15.0, -0.6);
        glVertex3f(35.0, 35.0, -0.6);
        glVertex3f(15.0, 35.0, 0.2);
        glEnd();
        glPushName(7);
        // Entirely outside the view: no hit, no record.
        quad(50.0, 50.0, 60.0, 60.0, 0.0);
        glPopName();
        glLoadName(3);
        // Half outside: the clipped part's depths count.
        glBegin(GL_TRIANGLES);
        glVertex3f(-20.0, 10.0, 0.9);
        glVertex3f(20.0, 10.0, -0.9);
        glVertex3f(20.0, 12.0, -0.9);
        glEnd();
        // glClear and a culled polygon produce nothing in selection mode.
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(GL_CULL_FACE);
        glLoadName(4);
        glBegin(GL_TRIANGLES);
        glVertex3f(5.0, 5.0, 0.0);
        glVertex3f(5.0, 20.0, 0.0);
        glVertex3f(20.0, 5.0, 0.0);
        glEnd();
        glDisable(GL_CULL_FACE);
        // A raster position hits.
        glLoadName(5);
        glRasterPos3f(10.0, 10.0, -0.5);
    });
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(hits, 4);
    // The triangle is clipped at x = 0, where z = 0.9 − 1.8·(20/40) = 0.
    let expected = [
        1, zword(window_z(0.5)), zword(window_z(0.5)), 1,
        1, zword(window_z(0.2)), zword(window_z(-0.6)), 2,
        1, zword(window_z(0.0)), zword(window_z(-0.9)), 3,
        1, zword(window_z(-0.5)), zword(window_z(-0.5)), 5,
    ];
    for (k, (&got, &want)) in buf.iter().zip(&expected).enumerate() {
        // One step of rounding in the window z of clipped vertices.
        assert!(got.abs_diff(want) <= 256, "word {k}: {got} vs {want} in {:?}", &buf[..16]);
    }
    assert_eq!(buf[16], 0xDEAD_BEEF);
    // No fragments were produced.
    glFinish();
    assert!(o.buf == before);
}

#[test]
fn hit_records_hold_the_whole_name_stack_bottom_first() {
    let o = Offscreen::new(16, 16);
    o.pixel_projection();
    let (hits, buf) = select(32, || {
        glPushName(10);
        glPushName(20);
        glPushName(30);
        glBegin(GL_POINTS);
        glVertex3f(4.0, 4.0, 1.0);
        glVertex3f(5.0, 5.0, -1.0);
        glEnd();
        glPopName();
        let mut depth = 0;
        unsafe { glGetIntegerv(GL_NAME_STACK_DEPTH, &mut depth) };
        assert_eq!(depth, 2);
        // No hit since the last change: no record.
        glPopName();
        glBegin(GL_LINES);
        glVertex2f(1.0, 1.0);
        glVertex2f(9.0, 1.0);
        glEnd();
        // glInitNames writes the pending record and empties the stack.
        glInitNames();
        glRectf(1.0, 1.0, 3.0, 3.0);
    });
    assert_eq!(hits, 3);
    assert_eq!(&buf[..6], &[3, 0, u32::MAX, 10, 20, 30]);
    assert_eq!(&buf[6..10], &[1, zword(0.5), zword(0.5), 10]);
    assert_eq!(&buf[10..13], &[0, zword(0.5), zword(0.5)]);
    let mut depth = 5;
    unsafe { glGetIntegerv(GL_NAME_STACK_DEPTH, &mut depth) };
    assert_eq!(depth, 0, "leaving selection mode empties the name stack");
}

#[test]
fn selection_overflow_returns_minus_one_and_writes_what_fits() {
    let o = Offscreen::new(16, 16);
    o.pixel_projection();
    let draw = || {
        for name in 0..3 {
            glPushName(name);
            glRectf(1.0, 1.0, 5.0, 5.0);
            glPopName();
        }
    };
    let (hits, buf) = select(10, draw);
    assert_eq!(hits, -1);
    assert_eq!(&buf[..10], &[1, zword(0.5), zword(0.5), 0, 1, zword(0.5), zword(0.5), 1, 1, zword(0.5)]);
    // The next selection starts afresh.
    let (hits, _) = select(12, draw);
    assert_eq!(hits, 3);
}

#[test]
fn name_stack_errors_and_commands_outside_selection_mode() {
    let o = Offscreen::new(8, 8);
    o.pixel_projection();
    // Outside GL_SELECT the name-stack commands are ignored.
    glPushName(3);
    glLoadName(4);
    glPopName();
    glPopName();
    glInitNames();
    assert_eq!(error(), GL_NO_ERROR);
    let mut max = 0;
    unsafe { glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &mut max) };
    assert!(max >= 64);
    let (_, _) = select(8, || {
        glLoadName(1);
        assert_eq!(error(), GL_INVALID_OPERATION, "glLoadName on an empty stack");
        glPopName();
        assert_eq!(error(), GL_STACK_UNDERFLOW);
        for i in 0..max {
            glPushName(i as u32);
        }
        assert_eq!(error(), GL_NO_ERROR);
        glPushName(99);
        assert_eq!(error(), GL_STACK_OVERFLOW);
        let mut depth = 0;
        unsafe { glGetIntegerv(GL_NAME_STACK_DEPTH, &mut depth) };
        assert_eq!(depth, max);
    });
}

#[test]
fn render_mode_values_state_and_errors() {
    let _o = Offscreen::new(8, 8);
    let mut v = 0;
    unsafe { glGetIntegerv(GL_RENDER_MODE, &mut v) };
    assert_eq!(v as GLenum, GL_RENDER);
    // No buffer yet.
    assert_eq!(glRenderMode(GL_SELECT), 0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(glRenderMode(GL_FEEDBACK), 0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(glRenderMode(GL_LINE), 0);
    assert_eq!(error(), GL_INVALID_ENUM);
    assert_eq!(glRenderMode(GL_RENDER), 0);
    let mut sel = [0u32; 8];
    let mut fb = [0.0f32; 8];
    unsafe {
        glSelectBuffer(-1, sel.as_mut_ptr());
        assert_eq!(error(), GL_INVALID_VALUE);
        glFeedbackBuffer(-1, GL_2D, fb.as_mut_ptr());
        assert_eq!(error(), GL_INVALID_VALUE);
        glFeedbackBuffer(8, GL_RGBA, fb.as_mut_ptr());
        assert_eq!(error(), GL_INVALID_ENUM);
        glSelectBuffer(8, sel.as_mut_ptr());
        glFeedbackBuffer(6, GL_3D_COLOR, fb.as_mut_ptr());
        assert_eq!(error(), GL_NO_ERROR);
        let mut p: *mut GLvoid = std::ptr::null_mut();
        glGetPointerv(GL_SELECTION_BUFFER_POINTER, &mut p);
        assert_eq!(p, sel.as_mut_ptr().cast());
        glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &mut p);
        assert_eq!(p, fb.as_mut_ptr().cast());
        glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &mut v);
        assert_eq!(v, 8);
        glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &mut v);
        assert_eq!(v, 6);
        glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &mut v);
        assert_eq!(v as GLenum, GL_3D_COLOR);
        assert_eq!(glRenderMode(GL_SELECT), 0);
        glGetIntegerv(GL_RENDER_MODE, &mut v);
        assert_eq!(v as GLenum, GL_SELECT);
        glSelectBuffer(8, sel.as_mut_ptr());
        assert_eq!(error(), GL_INVALID_OPERATION, "glSelectBuffer in selection mode");
        // Selection to feedback: 0 hits; feedback to feedback: its count.
        assert_eq!(glRenderMode(GL_FEEDBACK), 0);
        glFeedbackBuffer(6, GL_3D_COLOR, fb.as_mut_ptr());
        assert_eq!(error(), GL_INVALID_OPERATION, "glFeedbackBuffer in feedback mode");
        glPassThrough(1.5);
        assert_eq!(glRenderMode(GL_FEEDBACK), 2);
        assert_eq!(&fb[..2], &[GL_PASS_THROUGH_TOKEN as f32, 1.5]);
        glBegin(GL_POINTS);
        assert_eq!(glRenderMode(GL_RENDER), 0);
        glEnd();
        assert_eq!(error(), GL_INVALID_OPERATION, "glRenderMode between glBegin and glEnd");
        assert_eq!(glRenderMode(GL_RENDER), 0);
        // glRenderMode, glSelectBuffer and glFeedbackBuffer are not compiled.
        glNewList(1, GL_COMPILE);
        glFeedbackBuffer(4, GL_2D, fb.as_mut_ptr());
        glRenderMode(GL_FEEDBACK);
        glPassThrough(2.0);
        glEndList();
        glGetIntegerv(GL_RENDER_MODE, &mut v);
        assert_eq!(v as GLenum, GL_FEEDBACK);
        glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &mut v);
        assert_eq!(v, 4);
        assert_eq!(glRenderMode(GL_RENDER), 0, "the compiled glPassThrough did not run");
        // NULL buffers: every value overflows, nothing is written.
        glFeedbackBuffer(100, GL_2D, std::ptr::null_mut());
        glRenderMode(GL_FEEDBACK);
        glPassThrough(1.0);
        assert_eq!(glRenderMode(GL_RENDER), -1);
        assert_eq!(error(), GL_NO_ERROR);
    }
}

#[test]
fn feedback_vertex_layouts_of_every_type() {
    let o = Offscreen::new(20, 10);
    o.pixel_projection();
    glColor4f(1.0, 0.0, 0.2, 0.6);
    glTexCoord4f(0.25, 0.5, 0.75, 2.0);
    let draw = || {
        glBegin(GL_POINTS);
        glVertex3f(3.0, 4.0, 0.5);
        glEnd();
    };
    let a = (0.6f32 * 255.0).round() / 255.0;
    let b = (0.2f32 * 255.0).round() / 255.0;
    let t = GL_POINT_TOKEN as f32;
    for (ty, want) in [
        (GL_2D, vec![t, 3.0, 4.0]),
        (GL_3D, vec![t, 3.0, 4.0, 0.25]),
        (GL_3D_COLOR, vec![t, 3.0, 4.0, 0.25, 1.0, 0.0, b, a]),
        (GL_3D_COLOR_TEXTURE, vec![t, 3.0, 4.0, 0.25, 1.0, 0.0, b, a, 0.25, 0.5, 0.75, 2.0]),
        (GL_4D_COLOR_TEXTURE, vec![t, 3.0, 4.0, 0.25, 1.0, 1.0, 0.0, b, a, 0.25, 0.5, 0.75, 2.0]),
    ] {
        let (n, buf) = feedback(ty, 20, draw);
        assert_eq!(n as usize, want.len(), "type {ty:#x}");
        assert_close(&buf[..want.len()], &want[..]);
        assert_eq!(buf[want.len()], -7.0);
    }
}

#[test]
fn feedback_lines_use_reset_tokens_where_the_stipple_restarts_and_clip() {
    let o = Offscreen::new(20, 20);
    o.pixel_projection();
    let (n, buf) = feedback(GL_2D, 64, || {
        glBegin(GL_LINE_STRIP);
        glVertex2f(2.0, 2.0);
        glVertex2f(8.0, 2.0);
        glVertex2f(8.0, 30.0); // leaves the window at y = 20
        glEnd();
        glBegin(GL_LINES);
        glVertex2f(1.0, 1.0);
        glVertex2f(3.0, 1.0);
        glVertex2f(1.0, 5.0);
        glVertex2f(3.0, 5.0);
        glEnd();
        glBegin(GL_LINE_LOOP);
        glVertex2f(10.0, 10.0);
        glVertex2f(12.0, 10.0);
        glVertex2f(12.0, 12.0);
        glEnd();
    });
    let (r, l) = (GL_LINE_RESET_TOKEN as f32, GL_LINE_TOKEN as f32);
    let want = vec![
        r, 2.0, 2.0, 8.0, 2.0, l, 8.0, 2.0, 8.0, 20.0, // strip, clipped
        r, 1.0, 1.0, 3.0, 1.0, r, 1.0, 5.0, 3.0, 5.0, // independent lines
        r, 10.0, 10.0, 12.0, 10.0, l, 12.0, 10.0, 12.0, 12.0, l, 12.0, 12.0, 10.0, 10.0,
    ];
    assert_close(&buf[..n as usize], &want[..]);
}

#[test]
fn feedback_polygons_are_clipped_culled_and_split_by_polygon_mode() {
    let o = Offscreen::new(20, 20);
    o.pixel_projection();
    glShadeModel(GL_FLAT);
    let (n, buf) = feedback(GL_3D_COLOR, 256, || {
        // A quad is one polygon; flat shading gives every vertex the last
        // vertex's colour.
        glBegin(GL_QUADS);
        glColor3f(1.0, 0.0, 0.0);
        glVertex2f(1.0, 1.0);
        glVertex2f(5.0, 1.0);
        glVertex2f(5.0, 5.0);
        glColor3f(0.0, 1.0, 0.0);
        glVertex2f(1.0, 5.0);
        glEnd();
        // A triangle crossing the right edge becomes a quadrilateral.
        glBegin(GL_TRIANGLES);
        glVertex2f(10.0, 10.0);
        glVertex2f(30.0, 10.0);
        glVertex2f(10.0, 14.0);
        glEnd();
        // Back-facing and culled.
        glEnable(GL_CULL_FACE);
        glBegin(GL_TRIANGLES);
        glVertex2f(1.0, 1.0);
        glVertex2f(1.0, 5.0);
        glVertex2f(5.0, 1.0);
        glEnd();
        glDisable(GL_CULL_FACE);
    });
    let p = GL_POLYGON_TOKEN as f32;
    let g = |x: f32, y: f32| [x, y, 0.5, 0.0, 1.0, 0.0, 1.0];
    let mut want = vec![p, 4.0];
    for (x, y) in [(1.0, 1.0), (5.0, 1.0), (5.0, 5.0), (1.0, 5.0)] {
        want.extend_from_slice(&g(x, y));
    }
    assert_close(&buf[..want.len()], &want[..]);
    let rest = &buf[want.len()..n as usize];
    assert_eq!(&rest[..2], &[p, 4.0], "{rest:?}");
    let xs: Vec<f32> = rest[2..].chunks(7).map(|v| v[0]).collect();
    let ys: Vec<f32> = rest[2..].chunks(7).map(|v| v[1]).collect();
    assert_eq!(xs.len(), 4);
    assert!(xs.iter().all(|&x| (10.0..=20.0).contains(&x)) && xs.iter().any(|&x| (x - 20.0).abs() < 1e-4), "{xs:?}");
    assert!(ys.iter().any(|&y| (y - 12.0).abs() < 1e-4), "the clipped edge meets x = 20 at y = 12: {ys:?}");

    // Polygon mode LINE: edges with their edge flags; the first edge
    // restarts the stipple. POINT: the vertices that start an edge.
    glShadeModel(GL_SMOOTH);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    let square = || {
        glBegin(GL_POLYGON);
        glVertex2f(1.0, 1.0);
        glEdgeFlag(GL_FALSE);
        glVertex2f(5.0, 1.0);
        glEdgeFlag(GL_TRUE);
        glVertex2f(5.0, 5.0);
        glVertex2f(1.0, 5.0);
        glEnd();
    };
    let (n, buf) = feedback(GL_2D, 64, square);
    let (r, l) = (GL_LINE_RESET_TOKEN as f32, GL_LINE_TOKEN as f32);
    let want = [r, 1.0, 1.0, 5.0, 1.0, l, 5.0, 5.0, 1.0, 5.0, l, 1.0, 5.0, 1.0, 1.0];
    assert_close(&buf[..n as usize], &want[..]);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    let (n, buf) = feedback(GL_2D, 64, square);
    let t = GL_POINT_TOKEN as f32;
    assert_close(&buf[..n as usize], &[t, 1.0, 1.0, t, 5.0, 5.0, t, 1.0, 5.0]);
    // Selection ignores the polygon mode: one hit.
    let (hits, sel) = select(8, square);
    assert_eq!((hits, sel[0]), (1, 0));
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

#[test]
fn feedback_honours_user_clip_planes_and_reports_clip_w() {
    let o = Offscreen::new(20, 20);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    // Keep x ≥ 0 (eye coordinates).
    let plane = [1.0f64, 0.0, 0.0, 0.0];
    unsafe { glClipPlane(GL_CLIP_PLANE0, plane.as_ptr()) };
    glEnable(GL_CLIP_PLANE0);
    let (n, buf) = feedback(GL_4D_COLOR_TEXTURE, 64, || {
        glBegin(GL_POINTS);
        glVertex3f(-0.5, 0.0, -2.0);
        glVertex3f(0.5, 0.5, -4.0);
        glEnd();
    });
    assert_eq!(n, 13);
    // (0.5, 0.5, -4): ndc x = y = 0.125 → window 11.25; clip w = 4.
    assert!((buf[1] - 11.25).abs() < 1e-4 && (buf[2] - 11.25).abs() < 1e-4, "{:?}", &buf[..5]);
    assert!((buf[4] - 4.0).abs() < 1e-5);
    drop(o);
}

#[test]
fn feedback_of_pixel_rectangles_copies_and_pass_through() {
    let o = Offscreen::new(16, 16);
    o.pixel_projection();
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    let before = o.buf.clone();
    let bits = [0xFFu8; 8];
    let pixels = [255u8; 4 * 4];
    let (n, buf) = feedback(GL_3D, 64, || unsafe {
        glPassThrough(42.0);
        glRasterPos2f(2.0, 3.0);
        glBitmap(8, 8, 0.0, 0.0, 4.0, 1.0, bits.as_ptr());
        glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels.as_ptr().cast());
        glCopyPixels(0, 0, 4, 4, GL_COLOR);
        // An invalid raster position: no tokens.
        glRasterPos2f(100.0, 3.0);
        glBitmap(8, 8, 0.0, 0.0, 4.0, 1.0, bits.as_ptr());
        glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels.as_ptr().cast());
        glCopyPixels(0, 0, 4, 4, GL_COLOR);
    });
    let want = [
        GL_PASS_THROUGH_TOKEN as f32, 42.0,
        GL_BITMAP_TOKEN as f32, 2.0, 3.0, 0.5,
        // glBitmap moved the raster position.
        GL_DRAW_PIXEL_TOKEN as f32, 6.0, 4.0, 0.5,
        GL_COPY_PIXEL_TOKEN as f32, 6.0, 4.0, 0.5,
    ];
    assert_close(&buf[..n as usize], &want[..]);
    glFinish();
    assert!(o.buf == before, "feedback drew pixels");
    // The raster position moved in feedback mode too.
    let mut rp = [0.0f32; 4];
    glRasterPos2f(2.0, 3.0);
    let (_, _) = feedback(GL_2D, 8, || unsafe { glBitmap(0, 0, 0.0, 0.0, 4.0, 1.0, std::ptr::null()) });
    unsafe { glGetFloatv(GL_CURRENT_RASTER_POSITION, rp.as_mut_ptr()) };
    assert_eq!(&rp[..2], &[6.0, 4.0]);
}

#[test]
fn feedback_overflow_returns_minus_one_and_writes_what_fits() {
    let o = Offscreen::new(16, 16);
    o.pixel_projection();
    let (n, buf) = feedback(GL_2D, 7, || {
        glBegin(GL_POINTS);
        glVertex2f(1.0, 2.0);
        glVertex2f(3.0, 4.0);
        glVertex2f(5.0, 6.0);
        glEnd();
    });
    let t = GL_POINT_TOKEN as f32;
    assert_eq!(n, -1);
    assert_close(&buf[..7], &[t, 1.0, 2.0, t, 3.0, 4.0, t]);
}

#[test]
fn display_lists_hold_name_stack_commands_and_pass_through() {
    let o = Offscreen::new(16, 16);
    o.pixel_projection();
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glInitNames();
    glPushName(8);
    glRectf(1.0, 1.0, 4.0, 4.0);
    glLoadName(9);
    glRectf(1.0, 1.0, 4.0, 4.0);
    glPassThrough(3.0);
    glEndList();
    let (hits, buf) = select(16, || glCallList(list));
    assert_eq!(hits, 2);
    assert_eq!(&buf[..8], &[1, zword(0.5), zword(0.5), 8, 1, zword(0.5), zword(0.5), 9]);
    let (n, buf) = feedback(GL_2D, 64, || glCallList(list));
    assert_eq!(n, 2 * (2 + 8) + 2);
    assert_eq!(&buf[20..22], &[GL_PASS_THROUGH_TOKEN as f32, 3.0]);
}

#[test]
fn selection_and_feedback_calls_without_a_context_are_no_ops() {
    std::thread::spawn(|| {
        let mut sel = [5u32; 4];
        let mut fb = [5.0f32; 4];
        unsafe {
            glSelectBuffer(4, sel.as_mut_ptr());
            glFeedbackBuffer(4, GL_2D, fb.as_mut_ptr());
        }
        assert_eq!(glRenderMode(GL_SELECT), 0);
        glInitNames();
        glPushName(1);
        glLoadName(2);
        glPopName();
        glPassThrough(1.0);
        assert_eq!(glRenderMode(GL_RENDER), 0);
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(sel, [5; 4]);
        assert_eq!(fb, [5.0; 4]);
    })
    .join()
    .unwrap();
}

/// A large array draw (more vertices than one chunk of the rendering
/// path) in feedback mode: every triangle is reported, in order, as from
/// the same vertices between glBegin and glEnd.
#[test]
fn feedback_of_a_large_array_draw_reports_every_triangle_as_immediate_mode_does() {
    let _o = Offscreen::new(64, 64);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
    const TRIANGLES: usize = 2_000;
    let xy: Vec<f32> = (0..TRIANGLES)
        .flat_map(|k| {
            let (x, y) = ((k % 60) as f32, (k / 60) as f32 % 60.0);
            [x, y, x + 3.0, y, x, y + 3.0]
        })
        .collect();
    let n = TRIANGLES * 8 + 16;
    let (count_arrays, arrays) = feedback(GL_2D, n, || {
        glVertexPointer(2, GL_FLOAT, 0, xy.as_ptr().cast());
        glEnableClientState(GL_VERTEX_ARRAY);
        glDrawArrays(GL_TRIANGLES, 0, (xy.len() / 2) as GLsizei);
        glDisableClientState(GL_VERTEX_ARRAY);
    });
    let (count_immediate, immediate) = feedback(GL_2D, n, || {
        glBegin(GL_TRIANGLES);
        for v in xy.chunks(2) {
            glVertex2f(v[0], v[1]);
        }
        glEnd();
    });
    assert_eq!(error(), GL_NO_ERROR);
    // A polygon token, the count 3, then three (x, y) pairs per triangle.
    assert_eq!(count_arrays as usize, TRIANGLES * 8);
    assert_eq!(count_arrays, count_immediate);
    assert_eq!(arrays, immediate);
}
