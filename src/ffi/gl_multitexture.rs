//! Multitexture entry points of GL 1.3 and `GL_ARB_multitexture`
//! (§2.7, §3.8.15): `glMultiTexCoord` in every count and type, with and
//! without the ARB suffix, and `glActiveTexture`/`glClientActiveTexture`.

use super::boundary::{compiled, compiled_vertex, gl, read};
use crate::vertex::immediate::VertexCommand;
use super::types::*;

#[no_mangle]
pub extern "C" fn glActiveTexture(texture: GLenum) {
    compiled(move |c| c.active_texture(texture))
}

#[no_mangle]
pub extern "C" fn glClientActiveTexture(texture: GLenum) {
    gl(|c| c.client_active_texture(texture))
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord1s(target: GLenum, s: GLshort) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, 0.0, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord1sv(target: GLenum, v: *const GLshort) {
    if let Some(v) = read::<_, 1>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, 0.0, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord1i(target: GLenum, s: GLint) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, 0.0, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord1iv(target: GLenum, v: *const GLint) {
    if let Some(v) = read::<_, 1>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, 0.0, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord1f(target: GLenum, s: GLfloat) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, 0.0, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord1fv(target: GLenum, v: *const GLfloat) {
    if let Some(v) = read::<_, 1>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, 0.0, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord1d(target: GLenum, s: GLdouble) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, 0.0, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord1dv(target: GLenum, v: *const GLdouble) {
    if let Some(v) = read::<_, 1>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, 0.0, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord2s(target: GLenum, s: GLshort, t: GLshort) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord2sv(target: GLenum, v: *const GLshort) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord2i(target: GLenum, s: GLint, t: GLint) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord2iv(target: GLenum, v: *const GLint) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord2f(target: GLenum, s: GLfloat, t: GLfloat) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord2fv(target: GLenum, v: *const GLfloat) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord2d(target: GLenum, s: GLdouble, t: GLdouble) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord2dv(target: GLenum, v: *const GLdouble) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord3s(target: GLenum, s: GLshort, t: GLshort, r: GLshort) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord3sv(target: GLenum, v: *const GLshort) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord3i(target: GLenum, s: GLint, t: GLint, r: GLint) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord3iv(target: GLenum, v: *const GLint) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord3f(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord3fv(target: GLenum, v: *const GLfloat) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord3d(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord3dv(target: GLenum, v: *const GLdouble) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord4s(target: GLenum, s: GLshort, t: GLshort, r: GLshort, q: GLshort) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, q as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord4sv(target: GLenum, v: *const GLshort) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord4i(target: GLenum, s: GLint, t: GLint, r: GLint, q: GLint) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, q as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord4iv(target: GLenum, v: *const GLint) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord4f(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, q as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord4fv(target: GLenum, v: *const GLfloat) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord4d(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, q as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord4dv(target: GLenum, v: *const GLdouble) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glActiveTextureARB(texture: GLenum) {
    compiled(move |c| c.active_texture(texture))
}

#[no_mangle]
pub extern "C" fn glClientActiveTextureARB(texture: GLenum) {
    gl(|c| c.client_active_texture(texture))
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord1sARB(target: GLenum, s: GLshort) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, 0.0, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord1svARB(target: GLenum, v: *const GLshort) {
    if let Some(v) = read::<_, 1>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, 0.0, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord1iARB(target: GLenum, s: GLint) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, 0.0, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord1ivARB(target: GLenum, v: *const GLint) {
    if let Some(v) = read::<_, 1>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, 0.0, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord1fARB(target: GLenum, s: GLfloat) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, 0.0, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord1fvARB(target: GLenum, v: *const GLfloat) {
    if let Some(v) = read::<_, 1>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, 0.0, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord1dARB(target: GLenum, s: GLdouble) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, 0.0, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord1dvARB(target: GLenum, v: *const GLdouble) {
    if let Some(v) = read::<_, 1>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, 0.0, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord2sARB(target: GLenum, s: GLshort, t: GLshort) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord2svARB(target: GLenum, v: *const GLshort) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord2iARB(target: GLenum, s: GLint, t: GLint) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord2ivARB(target: GLenum, v: *const GLint) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord2fARB(target: GLenum, s: GLfloat, t: GLfloat) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord2fvARB(target: GLenum, v: *const GLfloat) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord2dARB(target: GLenum, s: GLdouble, t: GLdouble) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord2dvARB(target: GLenum, v: *const GLdouble) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord3sARB(target: GLenum, s: GLshort, t: GLshort, r: GLshort) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord3svARB(target: GLenum, v: *const GLshort) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord3iARB(target: GLenum, s: GLint, t: GLint, r: GLint) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord3ivARB(target: GLenum, v: *const GLint) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord3fARB(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord3fvARB(target: GLenum, v: *const GLfloat) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord3dARB(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord3dvARB(target: GLenum, v: *const GLdouble) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord4sARB(target: GLenum, s: GLshort, t: GLshort, r: GLshort, q: GLshort) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, q as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord4svARB(target: GLenum, v: *const GLshort) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord4iARB(target: GLenum, s: GLint, t: GLint, r: GLint, q: GLint) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, q as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord4ivARB(target: GLenum, v: *const GLint) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord4fARB(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, q as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord4fvARB(target: GLenum, v: *const GLfloat) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glMultiTexCoord4dARB(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) {
    compiled_vertex(VertexCommand::MultiTexCoord(target, [s as f32, t as f32, r as f32, q as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiTexCoord4dvARB(target: GLenum, v: *const GLdouble) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::MultiTexCoord(target, [v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}
