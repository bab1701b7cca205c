//! Entry points of coordinate transformation (GL 1.5 §2.11): matrix
//! modes and stacks, loading and multiplying matrices, the viewport and the
//! depth range.

use glam::{DMat4, Mat4};

use super::boundary::{compiled, compiled_vertex_state, gl, read};
use super::types::*;

#[no_mangle]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    compiled_vertex_state(move |c| c.transform_state(|t| t.set_matrix_mode(mode)))
}

#[no_mangle]
pub extern "C" fn glLoadIdentity() {
    compiled_vertex_state(move |c| c.load_matrix(Mat4::IDENTITY))
}

#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    if let Some(m) = read::<_, 16>(m) {
        compiled_vertex_state(move |c| c.load_matrix(Mat4::from_cols_array(&m)))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    if let Some(m) = read::<_, 16>(m) {
        compiled_vertex_state(move |c| c.load_matrix(DMat4::from_cols_array(&m).as_mat4()))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    if let Some(m) = read::<_, 16>(m) {
        compiled_vertex_state(move |c| c.mult_matrix(Mat4::from_cols_array(&m).as_dmat4()))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    if let Some(m) = read::<_, 16>(m) {
        compiled_vertex_state(move |c| c.mult_matrix(DMat4::from_cols_array(&m)))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLoadTransposeMatrixf(m: *const GLfloat) {
    if let Some(m) = read::<_, 16>(m) {
        compiled_vertex_state(move |c| c.load_matrix(Mat4::from_cols_array(&m).transpose()))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLoadTransposeMatrixd(m: *const GLdouble) {
    if let Some(m) = read::<_, 16>(m) {
        compiled_vertex_state(move |c| c.load_matrix(DMat4::from_cols_array(&m).transpose().as_mat4()))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMultTransposeMatrixf(m: *const GLfloat) {
    if let Some(m) = read::<_, 16>(m) {
        compiled_vertex_state(move |c| c.mult_matrix(Mat4::from_cols_array(&m).transpose().as_dmat4()))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMultTransposeMatrixd(m: *const GLdouble) {
    if let Some(m) = read::<_, 16>(m) {
        compiled_vertex_state(move |c| c.mult_matrix(DMat4::from_cols_array(&m).transpose()))
    }
}

#[no_mangle]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    compiled_vertex_state(move |c| c.translate(x as f64, y as f64, z as f64))
}

#[no_mangle]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    compiled_vertex_state(move |c| c.translate(x, y, z))
}

#[no_mangle]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    compiled_vertex_state(move |c| c.scale(x as f64, y as f64, z as f64))
}

#[no_mangle]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    compiled_vertex_state(move |c| c.scale(x, y, z))
}

#[no_mangle]
pub extern "C" fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    compiled_vertex_state(move |c| c.rotate(angle as f64, x as f64, y as f64, z as f64))
}

#[no_mangle]
pub extern "C" fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    compiled_vertex_state(move |c| c.rotate(angle, x, y, z))
}

#[no_mangle]
pub extern "C" fn glOrtho(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble, zNear: GLdouble, zFar: GLdouble) {
    compiled_vertex_state(move |c| c.ortho(left, right, bottom, top, zNear, zFar))
}

#[no_mangle]
pub extern "C" fn glFrustum(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble, zNear: GLdouble, zFar: GLdouble) {
    compiled_vertex_state(move |c| c.frustum(left, right, bottom, top, zNear, zFar))
}

#[no_mangle]
pub extern "C" fn glPushMatrix() {
    compiled_vertex_state(move |c| c.push_matrix())
}

#[no_mangle]
pub extern "C" fn glPopMatrix() {
    compiled_vertex_state(move |c| c.pop_matrix())
}

#[no_mangle]
pub extern "C" fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    compiled(move |c| c.transform_state(|t| t.set_viewport(x, y, width, height)))
}

#[no_mangle]
pub extern "C" fn glDepthRange(near_val: GLclampd, far_val: GLclampd) {
    compiled(move |c| {
        c.transform_state(|t| {
            t.set_depth_range(near_val, far_val);
            Ok(())
        })
    })
}

#[no_mangle]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
    if let Some(eq) = read::<_, 4>(equation) {
        compiled(move |c| c.state.transform.set_clip_plane(plane, eq))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    if let Some(eq) = gl(|c| c.state.transform.clip_plane(plane).map(Some)) {
        super::boundary::write(equation, &eq);
    }
}
