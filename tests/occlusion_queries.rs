//! Occlusion queries (GL 1.5 §4.1.6, ARB_occlusion_query) through the C ABI:
//! the samples that pass the depth test between `glBeginQuery` and
//! `glEndQuery`, the query-object state and the errors.

mod common;
use common::*;
use softgl::*;

fn gen_query() -> GLuint {
    let mut q = 0;
    unsafe { glGenQueries(1, &mut q) };
    q
}

fn result(q: GLuint) -> GLuint {
    let mut available = 0;
    let mut v = u32::MAX;
    unsafe {
        glGetQueryObjectuiv(q, GL_QUERY_RESULT_AVAILABLE, &mut available);
        glGetQueryObjectuiv(q, GL_QUERY_RESULT, &mut v);
    }
    assert_eq!(available, 1, "a result is available as soon as its query has ended");
    v
}

/// Samples passed while `draw` runs, counted by a new query.
fn samples_of(draw: impl FnOnce()) -> GLuint {
    let q = gen_query();
    glBeginQuery(GL_SAMPLES_PASSED, q);
    draw();
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(glGetError(), GL_NO_ERROR);
    result(q)
}

#[test]
fn samples_passed_counts_the_fragments_that_pass_the_depth_test() {
    let o = Offscreen::new(16, 8);
    o.pixel_projection();
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // glOrtho(-1, 1) maps eye z = 0.5 to window depth 0.25: nearer than 0.
    assert_eq!(samples_of(|| quad(0.0, 0.0, 16.0, 8.0, 0.0)), 128);
    // Behind what is drawn: nothing passes; partly in front: only that part.
    assert_eq!(samples_of(|| quad(0.0, 0.0, 16.0, 8.0, -0.5)), 0);
    assert_eq!(samples_of(|| quad(4.0, 0.0, 8.0, 8.0, 0.5)), 32);
    // Colour writes off still count (the usual bounding-box test).
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    assert_eq!(samples_of(|| quad(0.0, 0.0, 16.0, 8.0, 0.75)), 128);
}

#[test]
fn fragments_failing_the_alpha_scissor_or_stencil_tests_are_not_counted() {
    let o = Offscreen::new(8, 8);
    o.pixel_projection();
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5);
    glColor4f(1.0, 1.0, 1.0, 0.25);
    assert_eq!(samples_of(|| quad(0.0, 0.0, 8.0, 8.0, 0.0)), 0);
    glDisable(GL_ALPHA_TEST);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 2, 8);
    assert_eq!(samples_of(|| quad(0.0, 0.0, 8.0, 8.0, 0.0)), 16);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 0, 0xff);
    assert_eq!(samples_of(|| quad(0.0, 0.0, 8.0, 8.0, 0.0)), 0);
}

#[test]
fn points_lines_and_draw_pixels_are_counted_too() {
    let o = Offscreen::new(8, 8);
    o.pixel_projection();
    let n = samples_of(|| {
        glBegin(GL_POINTS);
        glVertex2f(0.5, 0.5);
        glVertex2f(3.5, 3.5);
        glEnd();
        glBegin(GL_LINES);
        glVertex2f(0.0, 6.5);
        glVertex2f(5.0, 6.5);
        glEnd();
        let px = [255u8; 4 * 3 * 2];
        glRasterPos2i(5, 0);
        unsafe { glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, px.as_ptr().cast()) };
    });
    assert_eq!(n, 2 + 5 + 6);
}

#[test]
fn counts_accumulate_over_commands_and_restart_at_each_begin() {
    let o = Offscreen::new(8, 8);
    o.pixel_projection();
    let q = gen_query();
    glBeginQuery(GL_SAMPLES_PASSED, q);
    quad(0.0, 0.0, 4.0, 4.0, 0.0);
    quad(0.0, 0.0, 8.0, 1.0, 0.0);
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(result(q), 24);
    // Drawing with no query active counts nowhere.
    quad(0.0, 0.0, 8.0, 8.0, 0.0);
    assert_eq!(result(q), 24);
    glBeginQuery(GL_SAMPLES_PASSED, q);
    quad(0.0, 0.0, 1.0, 1.0, 0.0);
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(result(q), 1);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn query_object_state_follows_gen_begin_and_delete() {
    let _o = Offscreen::new(4, 4);
    let q = gen_query();
    assert_ne!(q, 0);
    assert_eq!(glIsQuery(q), GL_FALSE, "a generated name is no query until begun");
    let mut v = -1;
    unsafe { glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &mut v) };
    assert!(v >= 32, "counter bits {v}");
    glBeginQuery(GL_SAMPLES_PASSED, q);
    assert_eq!(glIsQuery(q), GL_TRUE);
    unsafe { glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &mut v) };
    assert_eq!(v as u32, q);
    glEndQuery(GL_SAMPLES_PASSED);
    unsafe { glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &mut v) };
    assert_eq!(v, 0);
    // A name never generated may be begun too (GL 1.5).
    glBeginQuery(GL_SAMPLES_PASSED, 1234);
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(glIsQuery(1234), GL_TRUE);
    unsafe { glDeleteQueries(1, &q) };
    assert_eq!(glIsQuery(q), GL_FALSE);
    assert_eq!(glGetError(), GL_NO_ERROR);
    // The ARB names are the same commands.
    let mut a = 0;
    unsafe { glGenQueriesARB(1, &mut a) };
    glBeginQueryARB(GL_SAMPLES_PASSED_ARB, a);
    glEndQueryARB(GL_SAMPLES_PASSED_ARB);
    assert_eq!(glIsQueryARB(a), GL_TRUE);
    let mut r = -1;
    unsafe { glGetQueryObjectivARB(a, GL_QUERY_RESULT_ARB, &mut r) };
    assert_eq!(r, 0);
}

#[test]
fn misuse_records_the_errors_the_spec_names() {
    let _o = Offscreen::new(4, 4);
    let q = gen_query();
    let mut v = 7u32;
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(glGetError(), GL_INVALID_OPERATION, "end without begin");
    glBeginQuery(GL_TEXTURE_2D, q);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glBeginQuery(GL_SAMPLES_PASSED, 0);
    assert_eq!(glGetError(), GL_INVALID_OPERATION, "query name 0");
    glBeginQuery(GL_SAMPLES_PASSED, q);
    glBeginQuery(GL_SAMPLES_PASSED, q);
    assert_eq!(glGetError(), GL_INVALID_OPERATION, "begin while active");
    unsafe { glGetQueryObjectuiv(q, GL_QUERY_RESULT, &mut v) };
    assert_eq!(glGetError(), GL_INVALID_OPERATION, "result of the active query");
    assert_eq!(v, 7, "a failed query leaves the output untouched");
    glEndQuery(GL_SAMPLES_PASSED);
    unsafe { glGetQueryObjectuiv(q, GL_TEXTURE_2D, &mut v) };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    unsafe { glGetQueryObjectuiv(999, GL_QUERY_RESULT, &mut v) };
    assert_eq!(glGetError(), GL_INVALID_OPERATION, "no such query");
    unsafe { glGenQueries(-1, &mut v) };
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    unsafe { glDeleteQueries(-1, &v) };
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    unsafe { glGenQueries(i32::MAX, std::ptr::null_mut()) };
    assert_eq!(glGetError(), GL_OUT_OF_MEMORY);
    glBegin(GL_TRIANGLES);
    glBeginQuery(GL_SAMPLES_PASSED, q);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION, "begin query inside glBegin");
    unsafe { glGetQueryObjectuiv(q, GL_QUERY_RESULT, std::ptr::null_mut()) };
    assert_eq!(glGetError(), GL_NO_ERROR, "a NULL output is a no-op");
}

/// A glDrawArrays of 10,000 small triangles (rasterized in batches, on a
/// second thread where there is one) counts the samples of the same
/// triangles drawn between glBegin and glEnd, and the pixels they cover.
#[test]
fn samples_of_a_large_array_draw_are_those_of_the_same_triangles_in_immediate_mode() {
    let o = Offscreen::new(128, 128);
    o.pixel_projection();
    glEnable(GL_DEPTH_TEST);
    const TRIANGLES: usize = 10_000;
    let xy: Vec<f32> = (0..TRIANGLES)
        .flat_map(|k| {
            let (x, y) = ((k % 100) as f32 * 1.25, (k / 100) as f32 * 1.25);
            [x, y, x + 4.0, y, x, y + 4.0]
        })
        .collect();
    let arrays = samples_of(|| {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glVertexPointer(2, GL_FLOAT, 0, xy.as_ptr().cast());
        glEnableClientState(GL_VERTEX_ARRAY);
        glDrawArrays(GL_TRIANGLES, 0, (xy.len() / 2) as GLsizei);
        glDisableClientState(GL_VERTEX_ARRAY);
    });
    let immediate = samples_of(|| {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        for v in xy.chunks(2) {
            glVertex2f(v[0], v[1]);
        }
        glEnd();
    });
    // The triangles overlap at equal depth: under GL_LESS only the first
    // fragment at a pixel passes, so both count the pixels of the union
    // (most of the 125 × 125 the triangles span).
    assert!(arrays > 10_000 && arrays <= 129 * 129, "{arrays}");
    assert_eq!(arrays, immediate);
}
