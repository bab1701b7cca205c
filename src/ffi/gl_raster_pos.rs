//! Entry points of the raster position and pixel rectangles (GL 1.5
//! §2.13, §3.6.4, §3.7): `glRasterPos` in every type and count,
//! `glBitmap`, `glDrawPixels`, `glPixelZoom`.

use super::boundary::{compiled, compiled_unpack, read};
use crate::context::Context;
use super::types::*;

fn raster(x: f64, y: f64, z: f64, w: f64) {
    compiled(move |c| c.raster_pos([x as f32, y as f32, z as f32, w as f32]))
}

#[no_mangle]
pub extern "C" fn glRasterPos2s(x: GLshort, y: GLshort) {
    raster(x as f64, y as f64, 0.0, 1.0)
}

#[no_mangle]
pub unsafe extern "C" fn glRasterPos2sv(v: *const GLshort) {
    if let Some(v) = read::<_, 2>(v) {
        raster(v[0] as f64, v[1] as f64, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos2i(x: GLint, y: GLint) {
    raster(x as f64, y as f64, 0.0, 1.0)
}

#[no_mangle]
pub unsafe extern "C" fn glRasterPos2iv(v: *const GLint) {
    if let Some(v) = read::<_, 2>(v) {
        raster(v[0] as f64, v[1] as f64, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos2f(x: GLfloat, y: GLfloat) {
    raster(x as f64, y as f64, 0.0, 1.0)
}

#[no_mangle]
pub unsafe extern "C" fn glRasterPos2fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 2>(v) {
        raster(v[0] as f64, v[1] as f64, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos2d(x: GLdouble, y: GLdouble) {
    raster(x as f64, y as f64, 0.0, 1.0)
}

#[no_mangle]
pub unsafe extern "C" fn glRasterPos2dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 2>(v) {
        raster(v[0] as f64, v[1] as f64, 0.0, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos3s(x: GLshort, y: GLshort, z: GLshort) {
    raster(x as f64, y as f64, z as f64, 1.0)
}

#[no_mangle]
pub unsafe extern "C" fn glRasterPos3sv(v: *const GLshort) {
    if let Some(v) = read::<_, 3>(v) {
        raster(v[0] as f64, v[1] as f64, v[2] as f64, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos3i(x: GLint, y: GLint, z: GLint) {
    raster(x as f64, y as f64, z as f64, 1.0)
}

#[no_mangle]
pub unsafe extern "C" fn glRasterPos3iv(v: *const GLint) {
    if let Some(v) = read::<_, 3>(v) {
        raster(v[0] as f64, v[1] as f64, v[2] as f64, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    raster(x as f64, y as f64, z as f64, 1.0)
}

#[no_mangle]
pub unsafe extern "C" fn glRasterPos3fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 3>(v) {
        raster(v[0] as f64, v[1] as f64, v[2] as f64, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    raster(x as f64, y as f64, z as f64, 1.0)
}

#[no_mangle]
pub unsafe extern "C" fn glRasterPos3dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 3>(v) {
        raster(v[0] as f64, v[1] as f64, v[2] as f64, 1.0)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    raster(x as f64, y as f64, z as f64, w as f64)
}

#[no_mangle]
pub unsafe extern "C" fn glRasterPos4sv(v: *const GLshort) {
    if let Some(v) = read::<_, 4>(v) {
        raster(v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    raster(x as f64, y as f64, z as f64, w as f64)
}

#[no_mangle]
pub unsafe extern "C" fn glRasterPos4iv(v: *const GLint) {
    if let Some(v) = read::<_, 4>(v) {
        raster(v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    raster(x as f64, y as f64, z as f64, w as f64)
}

#[no_mangle]
pub unsafe extern "C" fn glRasterPos4fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 4>(v) {
        raster(v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64)
    }
}

#[no_mangle]
pub extern "C" fn glRasterPos4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    raster(x as f64, y as f64, z as f64, w as f64)
}

#[no_mangle]
pub unsafe extern "C" fn glRasterPos4dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 4>(v) {
        raster(v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64)
    }
}

#[no_mangle]
pub unsafe extern "C" fn glBitmap(width: GLsizei, height: GLsizei, xorig: GLfloat, yorig: GLfloat, xmove: GLfloat, ymove: GLfloat, bitmap: *const GLubyte) {
    let size = move |c: &Context| {
        if width > 0 && height > 0 {
            Ok(crate::pixels::unpack::layout(width, height, 1, crate::ffi::enums::GL_COLOR_INDEX, crate::ffi::enums::GL_BITMAP, &c.state.pixel_store.unpack, false)?.size)
        } else {
            Ok(0)
        }
    };
    compiled_unpack(bitmap.cast(), size, move |c, data| c.bitmap(width, height, xorig, yorig, xmove, ymove, data))
}

#[no_mangle]
pub unsafe extern "C" fn glDrawPixels(width: GLsizei, height: GLsizei, format: GLenum, type_: GLenum, pixels: *const GLvoid) {
    compiled_unpack(pixels, move |c| c.draw_pixels_size(width, height, format, type_), move |c, data| c.draw_pixels(width, height, format, type_, data))
}

#[no_mangle]
pub extern "C" fn glCopyPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, type_: GLenum) {
    compiled(move |c| c.copy_pixels(x, y, width, height, type_))
}

#[no_mangle]
pub extern "C" fn glPixelZoom(xfactor: GLfloat, yfactor: GLfloat) {
    compiled(move |c| {
        c.state.rasterization.pixel_zoom = [xfactor, yfactor];
        Ok(())
    })
}
