//! Entry points of rasterization state (GL 1.5 §3.3–3.5, §2.14.7): point
//! size, line width, culling, front face, polygon mode, polygon offset,
//! shade model, sample coverage (§4.1.3).

use super::boundary::{compiled, compiled_unpack, gl};
use super::types::*;

#[no_mangle]
pub extern "C" fn glPointSize(size: GLfloat) {
    compiled(move |c| c.state.rasterization.set_point_size(size))
}

#[no_mangle]
pub extern "C" fn glLineWidth(width: GLfloat) {
    compiled(move |c| c.state.rasterization.set_line_width(width))
}

#[no_mangle]
pub extern "C" fn glCullFace(mode: GLenum) {
    compiled(move |c| c.state.rasterization.set_cull_face(mode))
}

#[no_mangle]
pub extern "C" fn glFrontFace(mode: GLenum) {
    compiled(move |c| c.state.rasterization.set_front_face(mode))
}

#[no_mangle]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    compiled(move |c| c.state.rasterization.set_polygon_mode(face, mode))
}

#[no_mangle]
pub extern "C" fn glShadeModel(mode: GLenum) {
    compiled(move |c| c.state.rasterization.set_shade_model(mode))
}

#[no_mangle]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    compiled(move |c| {
        c.state.rasterization.polygon_offset = [factor, units];
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    compiled(move |c| {
        let r = &mut c.state.rasterization;
        r.line_stipple_factor = factor.clamp(1, 256);
        r.line_stipple_pattern = pattern;
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    compiled_unpack(mask.cast(), |c| c.polygon_stipple_size(false), |c, data| match data {
        Some(bytes) => c.set_polygon_stipple(bytes),
        None => Ok(()),
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut GLubyte) {
    gl(|c| {
        let n = c.polygon_stipple_size(true)?;
        match super::boundary::slice_mut(mask, n) {
            Some(out) => c.get_polygon_stipple(out),
            None => Ok(()),
        }
    })
}

#[no_mangle]
pub extern "C" fn glSampleCoverage(value: GLclampf, invert: GLboolean) {
    compiled(move |c| {
        c.state.rasterization.multisample.set_coverage(value, invert != 0);
        Ok(())
    })
}
