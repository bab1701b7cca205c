//! Entry points of evaluators (GL 1.5 §5.1): `glMap1`, `glMap2` (their
//! control points are gathered at the call, and a display list keeps the
//! copy), `glGetMap` (executed at once), `glEvalCoord` and `glEvalPoint`
//! (allowed between `glBegin` and `glEnd`), `glMapGrid` and `glEvalMesh`.

use super::boundary::{compiled, compiled_in_begin, gl, read, strided, write};
use super::types::*;
use crate::eval::{map1_layout, map2_layout};

/// `glMap1{fd}`: the §5.1 checks first (an error is the command's, and is
/// recorded when it executes), then the control points copied.
unsafe fn map1<T: Copy + Into<f64>>(target: GLenum, u1: f64, u2: f64, stride: GLint, order: GLint, points: *const T) {
    match map1_layout(target, u1, u2, stride, order) {
        Err(e) => compiled(move |_| Err(e)),
        Ok((k, starts)) => {
            if let Some(p) = strided(points, starts, k) {
                let p: Vec<f64> = p.into_iter().map(Into::into).collect();
                compiled(move |c| c.map1(target, u1, u2, stride, order, &p))
            }
        }
    }
}

#[allow(clippy::too_many_arguments)]
unsafe fn map2<T: Copy + Into<f64>>(target: GLenum, u: (f64, f64, GLint, GLint), v: (f64, f64, GLint, GLint), points: *const T) {
    match map2_layout(target, u.0, u.1, u.2, u.3, v.0, v.1, v.2, v.3) {
        Err(e) => compiled(move |_| Err(e)),
        Ok((k, starts)) => {
            if let Some(p) = strided(points, starts, k) {
                let p: Vec<f64> = p.into_iter().map(Into::into).collect();
                compiled(move |c| c.map2(target, u, v, &p))
            }
        }
    }
}

/// # Safety
/// `points` is NULL or holds the control points the arguments describe.
#[no_mangle]
pub unsafe extern "C" fn glMap1f(target: GLenum, u1: GLfloat, u2: GLfloat, stride: GLint, order: GLint, points: *const GLfloat) {
    map1(target, u1 as f64, u2 as f64, stride, order, points)
}

/// # Safety
/// As [`glMap1f`].
#[no_mangle]
pub unsafe extern "C" fn glMap1d(target: GLenum, u1: GLdouble, u2: GLdouble, stride: GLint, order: GLint, points: *const GLdouble) {
    map1(target, u1, u2, stride, order, points)
}

/// # Safety
/// As [`glMap1f`].
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glMap2f(target: GLenum, u1: GLfloat, u2: GLfloat, ustride: GLint, uorder: GLint, v1: GLfloat, v2: GLfloat, vstride: GLint, vorder: GLint, points: *const GLfloat) {
    map2(target, (u1 as f64, u2 as f64, ustride, uorder), (v1 as f64, v2 as f64, vstride, vorder), points)
}

/// # Safety
/// As [`glMap1f`].
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glMap2d(target: GLenum, u1: GLdouble, u2: GLdouble, ustride: GLint, uorder: GLint, v1: GLdouble, v2: GLdouble, vstride: GLint, vorder: GLint, points: *const GLdouble) {
    map2(target, (u1, u2, ustride, uorder), (v1, v2, vstride, vorder), points)
}

/// # Safety
/// `v` is NULL or has room for every value of the query.
#[no_mangle]
pub unsafe extern "C" fn glGetMapdv(target: GLenum, query: GLenum, v: *mut GLdouble) {
    write(v, &gl(|c| c.get_map(target, query)));
}

/// # Safety
/// As [`glGetMapdv`].
#[no_mangle]
pub unsafe extern "C" fn glGetMapfv(target: GLenum, query: GLenum, v: *mut GLfloat) {
    let values: Vec<f32> = gl(|c| c.get_map(target, query)).into_iter().map(|x| x as f32).collect();
    write(v, &values);
}

/// Integer queries round to the nearest integer (§6.1.2).
///
/// # Safety
/// As [`glGetMapdv`].
#[no_mangle]
pub unsafe extern "C" fn glGetMapiv(target: GLenum, query: GLenum, v: *mut GLint) {
    let values: Vec<GLint> = gl(|c| c.get_map(target, query)).into_iter().map(|x| x.round() as GLint).collect();
    write(v, &values);
}

fn eval_coord(dims: usize, u: f64, v: f64) {
    compiled_in_begin(move |c| c.eval_coord(dims, u, v))
}

#[no_mangle]
pub extern "C" fn glEvalCoord1d(u: GLdouble) {
    eval_coord(1, u, 0.0)
}

#[no_mangle]
pub extern "C" fn glEvalCoord1f(u: GLfloat) {
    eval_coord(1, u as f64, 0.0)
}

/// # Safety
/// `u` is NULL or points to one value.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord1dv(u: *const GLdouble) {
    if let Some([u]) = read::<_, 1>(u) {
        eval_coord(1, u, 0.0)
    }
}

/// # Safety
/// `u` is NULL or points to one value.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord1fv(u: *const GLfloat) {
    if let Some([u]) = read::<_, 1>(u) {
        eval_coord(1, u as f64, 0.0)
    }
}

#[no_mangle]
pub extern "C" fn glEvalCoord2d(u: GLdouble, v: GLdouble) {
    eval_coord(2, u, v)
}

#[no_mangle]
pub extern "C" fn glEvalCoord2f(u: GLfloat, v: GLfloat) {
    eval_coord(2, u as f64, v as f64)
}

/// # Safety
/// `u` is NULL or points to two values.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord2dv(u: *const GLdouble) {
    if let Some([u, v]) = read::<_, 2>(u) {
        eval_coord(2, u, v)
    }
}

/// # Safety
/// `u` is NULL or points to two values.
#[no_mangle]
pub unsafe extern "C" fn glEvalCoord2fv(u: *const GLfloat) {
    if let Some([u, v]) = read::<_, 2>(u) {
        eval_coord(2, u as f64, v as f64)
    }
}

#[no_mangle]
pub extern "C" fn glMapGrid1d(un: GLint, u1: GLdouble, u2: GLdouble) {
    compiled(move |c| c.map_grid(1, [un, 1], [u1, u2, 0.0, 1.0]))
}

#[no_mangle]
pub extern "C" fn glMapGrid1f(un: GLint, u1: GLfloat, u2: GLfloat) {
    glMapGrid1d(un, u1 as f64, u2 as f64)
}

#[no_mangle]
pub extern "C" fn glMapGrid2d(un: GLint, u1: GLdouble, u2: GLdouble, vn: GLint, v1: GLdouble, v2: GLdouble) {
    compiled(move |c| c.map_grid(2, [un, vn], [u1, u2, v1, v2]))
}

#[no_mangle]
pub extern "C" fn glMapGrid2f(un: GLint, u1: GLfloat, u2: GLfloat, vn: GLint, v1: GLfloat, v2: GLfloat) {
    glMapGrid2d(un, u1 as f64, u2 as f64, vn, v1 as f64, v2 as f64)
}

#[no_mangle]
pub extern "C" fn glEvalPoint1(i: GLint) {
    compiled_in_begin(move |c| c.eval_point(1, i, 0))
}

#[no_mangle]
pub extern "C" fn glEvalPoint2(i: GLint, j: GLint) {
    compiled_in_begin(move |c| c.eval_point(2, i, j))
}

#[no_mangle]
pub extern "C" fn glEvalMesh1(mode: GLenum, i1: GLint, i2: GLint) {
    compiled(move |c| c.eval_mesh1(mode, i1, i2))
}

#[no_mangle]
pub extern "C" fn glEvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
    compiled(move |c| c.eval_mesh2(mode, i1, i2, j1, j2))
}
