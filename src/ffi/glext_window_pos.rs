//! `glWindowPos` (GL 1.4 §2.13.1, ARB_window_pos): the raster position in
//! window coordinates, in every type and count, with and without the ARB
//! suffix.

use super::boundary::{compiled, read};
use super::types::*;

fn window(x: f64, y: f64, z: f64) {
    compiled(move |c| c.window_pos(x, y, z))
}

#[no_mangle]
pub extern "C" fn glWindowPos2s(x: GLshort, y: GLshort) {
    window(x as f64, y as f64, 0.0)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos2sv(v: *const GLshort) {
    if let Some(v) = read::<_, 2>(v) {
        window(v[0] as f64, v[1] as f64, 0.0)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2i(x: GLint, y: GLint) {
    window(x as f64, y as f64, 0.0)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos2iv(v: *const GLint) {
    if let Some(v) = read::<_, 2>(v) {
        window(v[0] as f64, v[1] as f64, 0.0)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2f(x: GLfloat, y: GLfloat) {
    window(x as f64, y as f64, 0.0)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos2fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 2>(v) {
        window(v[0] as f64, v[1] as f64, 0.0)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2d(x: GLdouble, y: GLdouble) {
    window(x as f64, y as f64, 0.0)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos2dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 2>(v) {
        window(v[0] as f64, v[1] as f64, 0.0)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3s(x: GLshort, y: GLshort, z: GLshort) {
    window(x as f64, y as f64, z as f64)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos3sv(v: *const GLshort) {
    if let Some(v) = read::<_, 3>(v) {
        window(v[0] as f64, v[1] as f64, v[2] as f64)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3i(x: GLint, y: GLint, z: GLint) {
    window(x as f64, y as f64, z as f64)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos3iv(v: *const GLint) {
    if let Some(v) = read::<_, 3>(v) {
        window(v[0] as f64, v[1] as f64, v[2] as f64)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    window(x as f64, y as f64, z as f64)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos3fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 3>(v) {
        window(v[0] as f64, v[1] as f64, v[2] as f64)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    window(x as f64, y as f64, z as f64)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos3dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 3>(v) {
        window(v[0] as f64, v[1] as f64, v[2] as f64)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2sARB(x: GLshort, y: GLshort) {
    window(x as f64, y as f64, 0.0)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos2svARB(v: *const GLshort) {
    if let Some(v) = read::<_, 2>(v) {
        window(v[0] as f64, v[1] as f64, 0.0)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2iARB(x: GLint, y: GLint) {
    window(x as f64, y as f64, 0.0)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos2ivARB(v: *const GLint) {
    if let Some(v) = read::<_, 2>(v) {
        window(v[0] as f64, v[1] as f64, 0.0)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2fARB(x: GLfloat, y: GLfloat) {
    window(x as f64, y as f64, 0.0)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos2fvARB(v: *const GLfloat) {
    if let Some(v) = read::<_, 2>(v) {
        window(v[0] as f64, v[1] as f64, 0.0)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos2dARB(x: GLdouble, y: GLdouble) {
    window(x as f64, y as f64, 0.0)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos2dvARB(v: *const GLdouble) {
    if let Some(v) = read::<_, 2>(v) {
        window(v[0] as f64, v[1] as f64, 0.0)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3sARB(x: GLshort, y: GLshort, z: GLshort) {
    window(x as f64, y as f64, z as f64)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos3svARB(v: *const GLshort) {
    if let Some(v) = read::<_, 3>(v) {
        window(v[0] as f64, v[1] as f64, v[2] as f64)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3iARB(x: GLint, y: GLint, z: GLint) {
    window(x as f64, y as f64, z as f64)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos3ivARB(v: *const GLint) {
    if let Some(v) = read::<_, 3>(v) {
        window(v[0] as f64, v[1] as f64, v[2] as f64)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3fARB(x: GLfloat, y: GLfloat, z: GLfloat) {
    window(x as f64, y as f64, z as f64)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos3fvARB(v: *const GLfloat) {
    if let Some(v) = read::<_, 3>(v) {
        window(v[0] as f64, v[1] as f64, v[2] as f64)
    }
}

#[no_mangle]
pub extern "C" fn glWindowPos3dARB(x: GLdouble, y: GLdouble, z: GLdouble) {
    window(x as f64, y as f64, z as f64)
}

#[no_mangle]
pub unsafe extern "C" fn glWindowPos3dvARB(v: *const GLdouble) {
    if let Some(v) = read::<_, 3>(v) {
        window(v[0] as f64, v[1] as f64, v[2] as f64)
    }
}
