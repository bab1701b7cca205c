//! GL error semantics through the C ABI (GL 1.5 §2.5, §2.6.3), commands with
//! no current context, hostile pointers, and the OSMesa entry points'
//! refusals (Mesa's `GL/osmesa.h`).

mod common;
mod support;

use std::ffi::{CStr, CString};

use common::*;
use softgl::*;
use support::*;

const BOGUS: GLenum = 0xFFFF;

/// Asserts that the flag holds `expected` and is clear afterwards.
fn assert_error(expected: GLenum, what: &str) {
    assert_eq!(glGetError(), expected, "{what}: wrong error");
    assert_eq!(glGetError(), GL_NO_ERROR, "{what}: glGetError did not clear the flag");
}

// ---------------------------------------------------------------------------
// The error flag (§2.5)

#[test]
fn fresh_context_has_no_error() {
    let _o = Offscreen::new(4, 4);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn first_of_two_errors_is_kept_and_get_error_then_clears_it() {
    let _o = Offscreen::new(4, 4);
    glEnable(BOGUS); // INVALID_ENUM
    glViewport(0, 0, -1, -1); // INVALID_VALUE, not recorded: the flag is set
    glPopMatrix(); // STACK_UNDERFLOW, not recorded either
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert_eq!(glGetError(), GL_NO_ERROR);
    // Once read, the next error is recorded again.
    glViewport(0, 0, -1, -1);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
}

#[test]
fn blend_func_with_src_alpha_saturate_as_destination_is_invalid_enum_and_changes_nothing() {
    let _o = Offscreen::new(4, 4);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    assert_error(GL_NO_ERROR, "valid glBlendFunc");
    glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE);
    assert_error(GL_INVALID_ENUM, "SRC_ALPHA_SATURATE as dfactor");
    assert_eq!(int(GL_BLEND_SRC) as GLenum, GL_SRC_ALPHA);
    assert_eq!(int(GL_BLEND_DST) as GLenum, GL_ONE_MINUS_SRC_ALPHA);
    // As a source factor it is legal (table 4.2).
    glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
    assert_error(GL_NO_ERROR, "SRC_ALPHA_SATURATE as sfactor");
    assert_eq!(int(GL_BLEND_SRC) as GLenum, GL_SRC_ALPHA_SATURATE);
}

#[test]
fn enable_disable_and_is_enabled_reject_non_capabilities_with_invalid_enum() {
    let _o = Offscreen::new(4, 4);
    for cap in [GL_TRIANGLES, GL_SRC_ALPHA, BOGUS] {
        glEnable(cap);
        assert_error(GL_INVALID_ENUM, "glEnable");
        glDisable(cap);
        assert_error(GL_INVALID_ENUM, "glDisable");
        assert_eq!(glIsEnabled(cap), GL_FALSE);
        assert_error(GL_INVALID_ENUM, "glIsEnabled");
    }
    // A real capability still works afterwards.
    glEnable(GL_BLEND);
    assert_eq!(glIsEnabled(GL_BLEND), GL_TRUE);
    assert_error(GL_NO_ERROR, "glEnable(GL_BLEND)");
}

#[test]
fn matrix_mode_with_a_bad_mode_is_invalid_enum_and_keeps_the_mode() {
    let _o = Offscreen::new(4, 4);
    glMatrixMode(GL_PROJECTION);
    glMatrixMode(GL_BLEND);
    assert_error(GL_INVALID_ENUM, "glMatrixMode(GL_BLEND)");
    assert_eq!(int(GL_MATRIX_MODE) as GLenum, GL_PROJECTION);
}

#[test]
fn depth_func_with_a_bad_func_is_invalid_enum_and_keeps_the_func() {
    let _o = Offscreen::new(4, 4);
    glDepthFunc(GL_GEQUAL);
    for bad in [GL_NEVER - 1, GL_ALWAYS + 1, GL_BLEND] {
        glDepthFunc(bad);
        assert_error(GL_INVALID_ENUM, "glDepthFunc");
    }
    assert_eq!(int(GL_DEPTH_FUNC) as GLenum, GL_GEQUAL);
}

#[test]
fn stencil_op_with_any_bad_op_is_invalid_enum_and_changes_no_op() {
    let _o = Offscreen::new(4, 4);
    glStencilOp(GL_ZERO, GL_INCR, GL_REPLACE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ALWAYS);
    assert_error(GL_INVALID_ENUM, "bad zpass");
    glStencilOp(BOGUS, GL_KEEP, GL_KEEP);
    assert_error(GL_INVALID_ENUM, "bad sfail");
    assert_eq!(int(GL_STENCIL_FAIL) as GLenum, GL_ZERO);
    assert_eq!(int(GL_STENCIL_PASS_DEPTH_FAIL) as GLenum, GL_INCR);
    assert_eq!(int(GL_STENCIL_PASS_DEPTH_PASS) as GLenum, GL_REPLACE);
}

#[test]
fn blend_equation_with_a_bad_mode_is_invalid_enum_and_keeps_the_equation() {
    let _o = Offscreen::new(4, 4);
    glBlendEquation(GL_MAX);
    glBlendEquation(GL_SRC_ALPHA);
    assert_error(GL_INVALID_ENUM, "glBlendEquation(GL_SRC_ALPHA)");
    assert_eq!(int(GL_BLEND_EQUATION) as GLenum, GL_MAX);
}

#[test]
fn hint_with_a_bad_target_or_mode_is_invalid_enum_and_keeps_the_hint() {
    let _o = Offscreen::new(4, 4);
    glHint(GL_FOG_HINT, GL_NICEST);
    glHint(GL_FOG_HINT, GL_FRONT);
    assert_error(GL_INVALID_ENUM, "bad hint mode");
    glHint(GL_BLEND, GL_FASTEST);
    assert_error(GL_INVALID_ENUM, "bad hint target");
    assert_eq!(int(GL_FOG_HINT) as GLenum, GL_NICEST);
}

#[test]
fn polygon_mode_with_a_bad_face_or_mode_is_invalid_enum_and_keeps_both_modes() {
    let _o = Offscreen::new(4, 4);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_TRIANGLES);
    assert_error(GL_INVALID_ENUM, "bad polygon mode");
    glPolygonMode(GL_LEFT, GL_POINT);
    assert_error(GL_INVALID_ENUM, "bad polygon face");
    assert_eq!(ints::<2>(GL_POLYGON_MODE), [GL_LINE as GLint, GL_FILL as GLint]);
}

#[test]
fn begin_with_a_bad_mode_is_invalid_enum_and_does_not_enter_begin_end() {
    let _o = Offscreen::new(4, 4);
    glBegin(GL_POLYGON + 1);
    assert_error(GL_INVALID_ENUM, "glBegin(GL_POLYGON + 1)");
    // Not inside glBegin/glEnd: glEnable is legal and glEnd is not.
    glEnable(GL_BLEND);
    assert_error(GL_NO_ERROR, "glEnable after a refused glBegin");
    glEnd();
    assert_error(GL_INVALID_OPERATION, "glEnd after a refused glBegin");
}

// ---------------------------------------------------------------------------
// INVALID_VALUE

#[test]
fn viewport_with_a_negative_size_is_invalid_value_and_keeps_the_viewport() {
    let _o = Offscreen::new(8, 8);
    glViewport(1, 2, 3, 4);
    glViewport(0, 0, -1, 5);
    assert_error(GL_INVALID_VALUE, "negative width");
    glViewport(0, 0, 5, -1);
    assert_error(GL_INVALID_VALUE, "negative height");
    assert_eq!(ints::<4>(GL_VIEWPORT), [1, 2, 3, 4]);
}

#[test]
fn scissor_with_a_negative_size_is_invalid_value_and_keeps_the_box() {
    let _o = Offscreen::new(8, 8);
    glScissor(1, 2, 3, 4);
    glScissor(0, 0, -1, 5);
    assert_error(GL_INVALID_VALUE, "negative width");
    glScissor(0, 0, 5, -1);
    assert_error(GL_INVALID_VALUE, "negative height");
    assert_eq!(ints::<4>(GL_SCISSOR_BOX), [1, 2, 3, 4]);
}

#[test]
fn point_size_zero_or_negative_is_invalid_value_and_keeps_the_size() {
    let _o = Offscreen::new(4, 4);
    glPointSize(3.0);
    glPointSize(0.0);
    assert_error(GL_INVALID_VALUE, "glPointSize(0)");
    glPointSize(-2.0);
    assert_error(GL_INVALID_VALUE, "glPointSize(-2)");
    assert_eq!(floats::<1>(GL_POINT_SIZE), [3.0]);
}

#[test]
fn line_width_zero_or_negative_is_invalid_value_and_keeps_the_width() {
    let _o = Offscreen::new(4, 4);
    glLineWidth(2.0);
    glLineWidth(-1.0);
    assert_error(GL_INVALID_VALUE, "glLineWidth(-1)");
    glLineWidth(0.0);
    assert_error(GL_INVALID_VALUE, "glLineWidth(0)");
    assert_eq!(floats::<1>(GL_LINE_WIDTH), [2.0]);
}

#[test]
fn draw_arrays_with_a_negative_count_is_invalid_value_and_draws_nothing() {
    let o = Offscreen::new(4, 4);
    o.pixel_projection();
    let verts: [f32; 8] = [0.0, 0.0, 4.0, 0.0, 4.0, 4.0, 0.0, 4.0];
    glColor4ub(255, 255, 255, 255);
    glVertexPointer(2, GL_FLOAT, 0, verts.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_QUADS, 0, -1);
    assert_error(GL_INVALID_VALUE, "glDrawArrays count -1");
    assert_eq!(o.pixel(1, 1), [0, 0, 0, 0]);
    glDrawArrays(GL_QUADS, 0, 4);
    assert_error(GL_NO_ERROR, "glDrawArrays count 4");
    assert_eq!(o.pixel(1, 1), [255, 255, 255, 255]);
}

#[test]
fn clear_with_bits_other_than_buffer_bits_is_invalid_value_and_clears_nothing() {
    let o = Offscreen::new(4, 4);
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_CURRENT_BIT);
    assert_error(GL_INVALID_VALUE, "glClear with GL_CURRENT_BIT");
    assert_eq!(o.pixel(0, 0), [0, 0, 0, 0]);
    glClear(GL_COLOR_BUFFER_BIT | 0x8000_0000);
    assert_error(GL_INVALID_VALUE, "glClear with a high bit");
    assert_eq!(o.pixel(0, 0), [0, 0, 0, 0]);
}

#[test]
fn pack_alignment_3_is_invalid_value_and_keeps_the_alignment() {
    let _o = Offscreen::new(4, 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    glPixelStorei(GL_PACK_ALIGNMENT, 3);
    assert_error(GL_INVALID_VALUE, "GL_PACK_ALIGNMENT 3");
    glPixelStorei(GL_PACK_ALIGNMENT, 0);
    assert_error(GL_INVALID_VALUE, "GL_PACK_ALIGNMENT 0");
    assert_eq!(int(GL_PACK_ALIGNMENT), 2);
}

// ---------------------------------------------------------------------------
// Matrix stacks (§2.11.2)

fn check_stack(mode: GLenum, max_pname: GLenum, depth_pname: GLenum, matrix_pname: GLenum) {
    let _o = Offscreen::new(4, 4);
    glMatrixMode(mode);
    let max = int(max_pname);
    assert!(max >= 2, "stack depth {max} below the spec's minimum");
    assert_eq!(int(depth_pname), 1);
    for _ in 1..max {
        glPushMatrix();
    }
    assert_error(GL_NO_ERROR, "pushing up to the maximum depth");
    assert_eq!(int(depth_pname), max);
    glTranslatef(1.0, 2.0, 3.0);
    let top = floats::<16>(matrix_pname);
    glPushMatrix();
    assert_error(GL_STACK_OVERFLOW, "push on a full stack");
    assert_eq!(int(depth_pname), max, "overflowing push changed the depth");
    assert_eq!(floats::<16>(matrix_pname), top, "overflowing push changed the matrix");
    for _ in 1..max {
        glPopMatrix();
    }
    assert_error(GL_NO_ERROR, "popping down to one matrix");
    assert_eq!(int(depth_pname), 1);
    glPopMatrix();
    assert_error(GL_STACK_UNDERFLOW, "pop with one matrix left");
    assert_eq!(int(depth_pname), 1);
}

#[test]
fn modelview_stack_overflows_past_its_maximum_depth_and_underflows_at_one() {
    check_stack(GL_MODELVIEW, GL_MAX_MODELVIEW_STACK_DEPTH, GL_MODELVIEW_STACK_DEPTH, GL_MODELVIEW_MATRIX);
}

#[test]
fn projection_stack_overflows_past_its_maximum_depth_and_underflows_at_one() {
    check_stack(GL_PROJECTION, GL_MAX_PROJECTION_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_PROJECTION_MATRIX);
}

// ---------------------------------------------------------------------------
// glBegin/glEnd (§2.6.3)

fn white_triangle_cover(o: &Offscreen) {
    o.pixel_projection();
    glColor4ub(255, 255, 255, 255);
}

#[test]
fn nested_begin_is_invalid_operation_and_the_outer_block_still_draws() {
    let o = Offscreen::new(8, 8);
    white_triangle_cover(&o);
    glBegin(GL_TRIANGLES);
    glBegin(GL_POINTS);
    glVertex2f(0.0, 0.0);
    glVertex2f(8.0, 0.0);
    glVertex2f(0.0, 8.0);
    glEnd();
    assert_error(GL_INVALID_OPERATION, "nested glBegin");
    // The vertices formed a triangle, not points.
    assert_eq!(o.pixel(2, 2), [255, 255, 255, 255]);
    assert_eq!(o.pixel(6, 6), [0, 0, 0, 0]);
}

#[test]
fn end_without_begin_is_invalid_operation() {
    let _o = Offscreen::new(4, 4);
    glEnd();
    assert_error(GL_INVALID_OPERATION, "glEnd without glBegin");
}

#[test]
fn commands_illegal_inside_begin_end_record_invalid_operation_and_have_no_effect() {
    let o = Offscreen::new(8, 8);
    white_triangle_cover(&o);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    type Cmd = (&'static str, fn());
    let cmds: [Cmd; 4] = [
        ("glEnable", || glEnable(GL_BLEND)),
        ("glClear", || glClear(GL_COLOR_BUFFER_BIT)),
        ("glMatrixMode", || glMatrixMode(GL_PROJECTION)),
        ("glGetError", || assert_eq!(glGetError(), GL_NO_ERROR, "glGetError inside glBegin/glEnd returns 0")),
    ];
    for (name, cmd) in cmds {
        glBegin(GL_POINTS);
        cmd();
        glEnd();
        assert_error(GL_INVALID_OPERATION, name);
    }
    assert_eq!(glIsEnabled(GL_BLEND), GL_FALSE, "glEnable took effect inside glBegin/glEnd");
    assert_eq!(o.pixel(3, 3), [0, 0, 0, 0], "glClear took effect inside glBegin/glEnd");
    assert_eq!(int(GL_MATRIX_MODE) as GLenum, GL_MODELVIEW, "glMatrixMode took effect inside glBegin/glEnd");
}

#[test]
fn vertex_attribute_commands_and_array_element_are_legal_inside_begin_end() {
    let o = Offscreen::new(8, 8);
    o.pixel_projection();
    let verts: [f32; 2] = [8.0, 0.0];
    glVertexPointer(2, GL_FLOAT, 0, verts.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glBegin(GL_TRIANGLES);
    glColor4ub(0, 255, 0, 255);
    glNormal3f(0.0, 0.0, 1.0);
    glTexCoord2f(0.5, 0.5);
    glVertex2f(0.0, 0.0);
    glArrayElement(0);
    glVertex2f(0.0, 8.0);
    glEnd();
    assert_error(GL_NO_ERROR, "attribute commands inside glBegin/glEnd");
    assert_eq!(o.pixel(2, 2), [0, 255, 0, 255]);
}

#[test]
fn multi_tex_coord_of_a_missing_unit_inside_a_block_is_invalid_enum_and_sets_nothing() {
    let o = Offscreen::new(8, 8);
    o.pixel_projection();
    glMultiTexCoord4f(GL_TEXTURE1, 0.25, 0.5, 0.75, 1.0);
    let mut units = 0;
    unsafe { glGetIntegerv(GL_MAX_TEXTURE_UNITS, &mut units) };
    // A block that immediate mode records (independent triangles), and a
    // strip, which it executes as it comes.
    for mode in [GL_TRIANGLES, GL_TRIANGLE_STRIP] {
        glBegin(mode);
        glColor4ub(0, 255, 0, 255);
        glMultiTexCoord4f(GL_TEXTURE0 + units as GLenum, 1.0, 1.0, 1.0, 1.0);
        glVertex2f(0.0, 0.0);
        glVertex2f(8.0, 0.0);
        glVertex2f(0.0, 8.0);
        glEnd();
        assert_error(GL_INVALID_ENUM, "glMultiTexCoord of a missing unit inside glBegin/glEnd");
        assert_eq!(o.pixel(2, 2), [0, 255, 0, 255], "the block still draws");
        let mut tc = [0.0f32; 4];
        glActiveTexture(GL_TEXTURE1);
        unsafe { glGetFloatv(GL_CURRENT_TEXTURE_COORDS, tc.as_mut_ptr()) };
        glActiveTexture(GL_TEXTURE0);
        assert_eq!(tc, [0.25, 0.5, 0.75, 1.0], "another unit's coordinates changed");
    }
}

#[test]
fn begin_left_open_across_illegal_calls_still_draws_at_end_with_the_old_state() {
    let o = Offscreen::new(8, 8);
    white_triangle_cover(&o);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.0, 0.0);
    glVertex2f(8.0, 0.0);
    glEnable(GL_BLEND); // illegal here: no effect
    glBlendFunc(GL_ZERO, GL_ZERO);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glVertex2f(0.0, 8.0);
    glEnd();
    assert_error(GL_INVALID_OPERATION, "illegal calls in an open glBegin");
    assert_eq!(glIsEnabled(GL_BLEND), GL_FALSE);
    assert_eq!(int(GL_BLEND_DST) as GLenum, GL_ZERO, "initial dfactor");
    assert_eq!(int(GL_BLEND_SRC) as GLenum, GL_ONE, "glBlendFunc took effect inside glBegin/glEnd");
    assert_eq!(o.pixel(2, 2), [255, 255, 255, 255]);
    assert_eq!(o.pixel(6, 6), [0, 0, 0, 0], "glClear took effect inside glBegin/glEnd");
}

// ---------------------------------------------------------------------------
// No current context

#[test]
fn calls_without_a_current_context_do_nothing_and_return_zero_or_null() {
    std::thread::spawn(|| {
        assert!(OSMesaGetCurrentContext().is_null());
        glClearColor(1.0, 1.0, 1.0, 1.0);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        glVertex2f(0.0, 0.0);
        glEnd();
        glEnable(GL_BLEND);
        glFinish();
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert!(glGetString(GL_VENDOR).is_null());
        assert!(glGetString(GL_EXTENSIONS).is_null());
        assert_eq!(glIsEnabled(GL_BLEND), GL_FALSE);
        assert_eq!(glIsEnabled(GL_DITHER), GL_FALSE);
        let mut v = [7; 4];
        unsafe { glGetIntegerv(GL_VIEWPORT, v.as_mut_ptr()) };
        assert_eq!(v, [7; 4]);
        let mut f = [7.0f32; 4];
        unsafe { glGetFloatv(GL_COLOR_CLEAR_VALUE, f.as_mut_ptr()) };
        assert_eq!(f, [7.0; 4]);
        let mut px = [9u8; 4];
        unsafe { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.as_mut_ptr().cast()) };
        assert_eq!(px, [9; 4]);
        let mut o = 5;
        unsafe { OSMesaGetIntegerv(OSMESA_WIDTH, &mut o) };
        assert_eq!(o, 5);
    })
    .join()
    .expect("a call without a current context panicked");
}

#[test]
fn a_context_current_on_one_thread_is_not_current_on_another() {
    let o = Offscreen::new(4, 4);
    glEnable(GL_BLEND);
    std::thread::spawn(|| {
        assert!(OSMesaGetCurrentContext().is_null());
        assert_eq!(glIsEnabled(GL_BLEND), GL_FALSE);
        glDisable(GL_BLEND);
    })
    .join()
    .unwrap();
    assert_eq!(glIsEnabled(GL_BLEND), GL_TRUE);
    assert_eq!(OSMesaGetCurrentContext(), o.ctx);
}

// ---------------------------------------------------------------------------
// NULL pointers

#[test]
fn null_pointers_to_gl_entry_points_do_not_crash_and_the_context_keeps_working() {
    let o = Offscreen::new(4, 4);
    o.pixel_projection();
    let null_f = std::ptr::null::<GLfloat>();
    unsafe {
        glGetIntegerv(GL_VIEWPORT, std::ptr::null_mut());
        glGetFloatv(GL_VIEWPORT, std::ptr::null_mut());
        glLoadMatrixf(null_f);
        glMultMatrixf(null_f);
        glBegin(GL_TRIANGLES);
        glVertex3fv(null_f);
        glColor4fv(null_f);
        glEnd();
        glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, std::ptr::null_mut());
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, std::ptr::null());
        glVertexPointer(2, GL_FLOAT, 0, std::ptr::null());
        glEnableClientState(GL_VERTEX_ARRAY);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glDisableClientState(GL_VERTEX_ARRAY);
    }
    while glGetError() != GL_NO_ERROR {}
    // glLoadMatrixf(NULL) left the projection intact: a quad still maps to pixels.
    glColor4ub(10, 20, 30, 40);
    quad(0.0, 0.0, 4.0, 4.0, 0.0);
    assert_eq!(o.pixel(3, 3), [10, 20, 30, 40]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

// ---------------------------------------------------------------------------
// OSMesa refusals

fn new_ctx() -> OSMesaContext {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, std::ptr::null_mut());
    assert!(!ctx.is_null());
    ctx
}

#[test]
fn make_current_refuses_a_bogus_context_pointer() {
    let mut buf = vec![0u8; 4 * 4 * 4];
    let ok = unsafe { OSMesaMakeCurrent(0x1234 as OSMesaContext, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) };
    assert_eq!(ok, GL_FALSE);
    assert!(OSMesaGetCurrentContext().is_null());
}

#[test]
fn make_current_refuses_a_null_buffer_zero_width_huge_height_and_unsupported_type() {
    let ctx = new_ctx();
    let mut buf = vec![0u8; 4 * 4 * 4];
    let p = buf.as_mut_ptr().cast();
    unsafe {
        assert_eq!(OSMesaMakeCurrent(ctx, std::ptr::null_mut(), GL_UNSIGNED_BYTE, 4, 4), GL_FALSE, "NULL buffer");
        assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 0, 4), GL_FALSE, "width 0");
        assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 4, -3), GL_FALSE, "negative height");
        // The height is checked before the buffer is touched: 1 × 100000 is
        // beyond OSMESA_MAX_HEIGHT.
        assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 1, 100_000), GL_FALSE, "height 100000");
        assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_INT, 4, 4), GL_FALSE, "GL_UNSIGNED_INT");
        assert_eq!(OSMesaMakeCurrent(ctx, p, GL_BYTE, 4, 4), GL_FALSE, "GL_BYTE");
    }
    assert!(OSMesaGetCurrentContext().is_null());
    assert!(buf.iter().all(|&b| b == 0), "a refused make-current wrote to the buffer");
    unsafe { assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 4, 4), GL_TRUE, "valid arguments") };
    assert_eq!(OSMesaGetCurrentContext(), ctx);
    OSMesaDestroyContext(ctx);
}

#[test]
fn create_context_ext_with_a_bad_format_returns_null() {
    for format in [OSMESA_COLOR_INDEX, OSMESA_RGB_565, 0, 0x3, GL_LUMINANCE, BOGUS] {
        let ctx = OSMesaCreateContextExt(format, 16, 0, 0, std::ptr::null_mut());
        assert!(ctx.is_null(), "format {format:#x} accepted");
    }
}

#[test]
fn create_context_attribs_refuses_a_core_profile_gl_3() {
    let attribs = [OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0];
    let ctx = unsafe { OSMesaCreateContextAttribs(attribs.as_ptr(), std::ptr::null_mut()) };
    assert!(ctx.is_null());
}

#[test]
fn create_context_attribs_with_an_empty_list_gives_a_usable_rgba_context() {
    let attribs = [0];
    let ctx = unsafe { OSMesaCreateContextAttribs(attribs.as_ptr(), std::ptr::null_mut()) };
    assert!(!ctx.is_null());
    let mut buf = vec![0u8; 2 * 2 * 4];
    unsafe { assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 2, 2), GL_TRUE) };
    glClearColor(1.0, 0.0, 1.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    assert_eq!(&buf[0..4], &[255, 0, 255, 0]);
    assert_eq!(osmesa_int(OSMESA_FORMAT), OSMESA_RGBA as GLint);
    OSMesaDestroyContext(ctx);
}

#[test]
fn create_context_attribs_honours_depth_and_stencil_sizes() {
    let cases: [(i32, i32); 3] = [(24, 8), (16, 0), (0, 0)];
    for (depth, stencil) in cases {
        let attribs = [OSMESA_DEPTH_BITS, depth, OSMESA_STENCIL_BITS, stencil, 0];
        let ctx = unsafe { OSMesaCreateContextAttribs(attribs.as_ptr(), std::ptr::null_mut()) };
        assert!(!ctx.is_null(), "depth {depth} stencil {stencil}");
        let mut buf = vec![0u8; 2 * 2 * 4];
        unsafe { assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 2, 2), GL_TRUE) };
        let (d, s) = (int(GL_DEPTH_BITS), int(GL_STENCIL_BITS));
        if depth == 0 {
            assert_eq!(d, 0, "no depth buffer was asked for");
        } else {
            assert!(d >= depth, "asked for {depth} depth bits, got {d}");
        }
        if stencil == 0 {
            assert_eq!(s, 0, "no stencil buffer was asked for");
        } else {
            assert!(s >= stencil, "asked for {stencil} stencil bits, got {s}");
        }
        OSMesaDestroyContext(ctx);
    }
}

#[test]
fn create_context_attribs_accepts_the_version_that_gl_version_reports() {
    let _o = Offscreen::new(2, 2);
    let v = unsafe { CStr::from_ptr(glGetString(GL_VERSION).cast()) }.to_str().unwrap().to_owned();
    let num = v.split(' ').next().unwrap();
    let mut it = num.split('.').map(|p| p.parse::<i32>().unwrap());
    let (major, minor) = (it.next().unwrap(), it.next().unwrap());
    for (ma, mi) in [(1, 0), (major, minor)] {
        let attribs = [OSMESA_CONTEXT_MAJOR_VERSION, ma, OSMESA_CONTEXT_MINOR_VERSION, mi, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0];
        let ctx = unsafe { OSMesaCreateContextAttribs(attribs.as_ptr(), std::ptr::null_mut()) };
        assert!(!ctx.is_null(), "GL {ma}.{mi} refused while GL_VERSION is {v}");
        OSMesaDestroyContext(ctx);
    }
}

#[test]
fn destroying_the_current_context_leaves_gl_calls_harmless() {
    let ctx = new_ctx();
    let mut buf = vec![0u8; 4 * 4 * 4];
    unsafe { assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), GL_TRUE) };
    OSMesaDestroyContext(ctx);
    assert!(OSMesaGetCurrentContext().is_null());
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1.0, -1.0);
    glVertex2f(1.0, -1.0);
    glVertex2f(0.0, 1.0);
    glEnd();
    glFinish();
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(glIsEnabled(GL_BLEND), GL_FALSE);
    assert!(glGetString(GL_VERSION).is_null());
    assert!(buf.iter().all(|&b| b == 0), "a destroyed context wrote to the buffer");
    // Its handle is stale now: making it current is refused.
    unsafe { assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), GL_FALSE) };
    OSMesaDestroyContext(ctx); // a second destroy of a stale handle is harmless
}

// ---------------------------------------------------------------------------
// OSMesaGetProcAddress and the extension string

fn proc_address(name: &str) -> OSMESAproc {
    let c = CString::new(name).unwrap();
    unsafe { OSMesaGetProcAddress(c.as_ptr()) }
}

#[test]
fn get_proc_address_of_gl_enable_is_callable_and_enables() {
    let _o = Offscreen::new(2, 2);
    let p = proc_address("glEnable").expect("glEnable has no address");
    let enable: extern "C" fn(GLenum) = unsafe { std::mem::transmute(p) };
    enable(GL_BLEND);
    assert_eq!(glIsEnabled(GL_BLEND), GL_TRUE);
    let p = proc_address("glIsEnabled").expect("glIsEnabled has no address");
    let is_enabled: extern "C" fn(GLenum) -> GLboolean = unsafe { std::mem::transmute(p) };
    assert_eq!(is_enabled(GL_BLEND), GL_TRUE);
    assert_eq!(is_enabled(GL_DEPTH_TEST), GL_FALSE);
}

#[test]
fn get_proc_address_knows_suffixed_extension_names() {
    assert!(proc_address("glBlendFuncSeparateEXT").is_some());
    let _o = Offscreen::new(2, 2);
    let p = proc_address("glBlendFuncSeparateEXT").unwrap();
    let f: extern "C" fn(GLenum, GLenum, GLenum, GLenum) = unsafe { std::mem::transmute(p) };
    f(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
    assert_eq!(int(GL_BLEND_SRC_ALPHA) as GLenum, GL_ONE);
    assert_eq!(int(GL_BLEND_DST_RGB) as GLenum, GL_ONE_MINUS_SRC_ALPHA);
}

#[test]
fn get_proc_address_returns_null_for_unknown_empty_and_null_names() {
    assert!(proc_address("glNotAFunction").is_none());
    assert!(proc_address("").is_none());
    assert!(proc_address("glenable").is_none(), "names are case-sensitive");
    assert!(proc_address("glEnable ").is_none());
    assert!(unsafe { OSMesaGetProcAddress(std::ptr::null()) }.is_none());
}

#[test]
fn every_extension_name_is_a_well_formed_token() {
    let _o = Offscreen::new(2, 2);
    let p = glGetString(GL_EXTENSIONS);
    assert!(!p.is_null());
    let s = unsafe { CStr::from_ptr(p.cast()) }.to_str().expect("extension string is not ASCII");
    assert!(!s.starts_with(' ') && !s.contains("  "), "stray spaces in {s:?}");
    let names: Vec<&str> = s.split_whitespace().collect();
    assert!(!names.is_empty());
    for n in &names {
        assert!(n.starts_with("GL_"), "{n:?} does not start with GL_");
        let rest = &n[3..];
        let (vendor, name) = rest.split_once('_').unwrap_or_else(|| panic!("{n:?} has no vendor prefix"));
        assert!(!vendor.is_empty() && vendor.chars().all(|c| c.is_ascii_uppercase() || c.is_ascii_digit()), "{n:?}: bad vendor");
        assert!(!name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'), "{n:?}: bad name");
    }
    let mut sorted = names.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), names.len(), "duplicate extension names");
}
