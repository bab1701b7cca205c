//! Entry points of immediate mode (GL 1.5 §2.6–2.7, §2.10): `glBegin`,
//! `glEnd`, `glVertex`, `glColor`, `glNormal`, `glTexCoord`, `glRect`, in
//! every type and count. Each converts its arguments (table 2.9 via
//! [`Normalize`]) and calls one `Context` method.

use super::boundary::{compiled, compiled_begin, compiled_end, compiled_vertex, read};
use crate::vertex::immediate::VertexCommand;
use super::types::*;
use crate::vertex::immediate::Normalize;

#[no_mangle]
pub extern "C" fn glBegin(mode: GLenum) {
    compiled_begin(mode)
}

#[no_mangle]
pub extern "C" fn glEnd() {
    compiled_end()
}

#[no_mangle]
pub extern "C" fn glVertex2s(x: GLshort, y: GLshort) {
    compiled_vertex(VertexCommand::Vertex([x as f32, y as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glVertex2sv(v: *const GLshort) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::Vertex([v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glVertex2i(x: GLint, y: GLint) {
    compiled_vertex(VertexCommand::Vertex([x as f32, y as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glVertex2iv(v: *const GLint) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::Vertex([v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glVertex2f(x: GLfloat, y: GLfloat) {
    compiled_vertex(VertexCommand::Vertex([x as f32, y as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glVertex2fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::Vertex([v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glVertex2d(x: GLdouble, y: GLdouble) {
    compiled_vertex(VertexCommand::Vertex([x as f32, y as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glVertex2dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::Vertex([v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glVertex3s(x: GLshort, y: GLshort, z: GLshort) {
    compiled_vertex(VertexCommand::Vertex([x as f32, y as f32, z as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glVertex3sv(v: *const GLshort) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Vertex([v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glVertex3i(x: GLint, y: GLint, z: GLint) {
    compiled_vertex(VertexCommand::Vertex([x as f32, y as f32, z as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glVertex3iv(v: *const GLint) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Vertex([v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glVertex3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    compiled_vertex(VertexCommand::Vertex([x as f32, y as f32, z as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glVertex3fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Vertex([v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glVertex3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    compiled_vertex(VertexCommand::Vertex([x as f32, y as f32, z as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glVertex3dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Vertex([v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glVertex4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    compiled_vertex(VertexCommand::Vertex([x as f32, y as f32, z as f32, w as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glVertex4sv(v: *const GLshort) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::Vertex([v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glVertex4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    compiled_vertex(VertexCommand::Vertex([x as f32, y as f32, z as f32, w as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glVertex4iv(v: *const GLint) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::Vertex([v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glVertex4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    compiled_vertex(VertexCommand::Vertex([x as f32, y as f32, z as f32, w as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glVertex4fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::Vertex([v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glVertex4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    compiled_vertex(VertexCommand::Vertex([x as f32, y as f32, z as f32, w as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glVertex4dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::Vertex([v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glColor3b(red: GLbyte, green: GLbyte, blue: GLbyte) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor3bv(v: *const GLbyte) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glColor3s(red: GLshort, green: GLshort, blue: GLshort) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor3sv(v: *const GLshort) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glColor3i(red: GLint, green: GLint, blue: GLint) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor3iv(v: *const GLint) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glColor3f(red: GLfloat, green: GLfloat, blue: GLfloat) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor3fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glColor3d(red: GLdouble, green: GLdouble, blue: GLdouble) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor3dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glColor3ub(red: GLubyte, green: GLubyte, blue: GLubyte) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor3ubv(v: *const GLubyte) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glColor3us(red: GLushort, green: GLushort, blue: GLushort) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor3usv(v: *const GLushort) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glColor3ui(red: GLuint, green: GLuint, blue: GLuint) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor3uiv(v: *const GLuint) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glColor4b(red: GLbyte, green: GLbyte, blue: GLbyte, alpha: GLbyte) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), alpha.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor4bv(v: *const GLbyte) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), v[3].normalize()]))
    }
}

#[no_mangle]
pub extern "C" fn glColor4s(red: GLshort, green: GLshort, blue: GLshort, alpha: GLshort) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), alpha.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor4sv(v: *const GLshort) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), v[3].normalize()]))
    }
}

#[no_mangle]
pub extern "C" fn glColor4i(red: GLint, green: GLint, blue: GLint, alpha: GLint) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), alpha.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor4iv(v: *const GLint) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), v[3].normalize()]))
    }
}

#[no_mangle]
pub extern "C" fn glColor4f(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), alpha.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor4fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), v[3].normalize()]))
    }
}

#[no_mangle]
pub extern "C" fn glColor4d(red: GLdouble, green: GLdouble, blue: GLdouble, alpha: GLdouble) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), alpha.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor4dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), v[3].normalize()]))
    }
}

#[no_mangle]
pub extern "C" fn glColor4ub(red: GLubyte, green: GLubyte, blue: GLubyte, alpha: GLubyte) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), alpha.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor4ubv(v: *const GLubyte) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), v[3].normalize()]))
    }
}

#[no_mangle]
pub extern "C" fn glColor4us(red: GLushort, green: GLushort, blue: GLushort, alpha: GLushort) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), alpha.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor4usv(v: *const GLushort) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), v[3].normalize()]))
    }
}

#[no_mangle]
pub extern "C" fn glColor4ui(red: GLuint, green: GLuint, blue: GLuint, alpha: GLuint) {
    compiled_vertex(VertexCommand::Color([red.normalize(), green.normalize(), blue.normalize(), alpha.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glColor4uiv(v: *const GLuint) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::Color([v[0].normalize(), v[1].normalize(), v[2].normalize(), v[3].normalize()]))
    }
}

#[no_mangle]
pub extern "C" fn glNormal3b(nx: GLbyte, ny: GLbyte, nz: GLbyte) {
    compiled_vertex(VertexCommand::Normal([nx.normalize(), ny.normalize(), nz.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glNormal3bv(v: *const GLbyte) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Normal([v[0].normalize(), v[1].normalize(), v[2].normalize()]))
    }
}

#[no_mangle]
pub extern "C" fn glNormal3s(nx: GLshort, ny: GLshort, nz: GLshort) {
    compiled_vertex(VertexCommand::Normal([nx.normalize(), ny.normalize(), nz.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glNormal3sv(v: *const GLshort) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Normal([v[0].normalize(), v[1].normalize(), v[2].normalize()]))
    }
}

#[no_mangle]
pub extern "C" fn glNormal3i(nx: GLint, ny: GLint, nz: GLint) {
    compiled_vertex(VertexCommand::Normal([nx.normalize(), ny.normalize(), nz.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glNormal3iv(v: *const GLint) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Normal([v[0].normalize(), v[1].normalize(), v[2].normalize()]))
    }
}

#[no_mangle]
pub extern "C" fn glNormal3f(nx: GLfloat, ny: GLfloat, nz: GLfloat) {
    compiled_vertex(VertexCommand::Normal([nx.normalize(), ny.normalize(), nz.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glNormal3fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Normal([v[0].normalize(), v[1].normalize(), v[2].normalize()]))
    }
}

#[no_mangle]
pub extern "C" fn glNormal3d(nx: GLdouble, ny: GLdouble, nz: GLdouble) {
    compiled_vertex(VertexCommand::Normal([nx.normalize(), ny.normalize(), nz.normalize()]))
}

#[no_mangle]
pub unsafe extern "C" fn glNormal3dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::Normal([v[0].normalize(), v[1].normalize(), v[2].normalize()]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord1s(s: GLshort) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, 0.0, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord1sv(v: *const GLshort) {
    if let Some(v) = read::<_, 1>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, 0.0, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord1i(s: GLint) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, 0.0, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord1iv(v: *const GLint) {
    if let Some(v) = read::<_, 1>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, 0.0, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord1f(s: GLfloat) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, 0.0, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord1fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 1>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, 0.0, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord1d(s: GLdouble) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, 0.0, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord1dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 1>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, 0.0, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord2s(s: GLshort, t: GLshort) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, t as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord2sv(v: *const GLshort) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord2i(s: GLint, t: GLint) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, t as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord2iv(v: *const GLint) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord2f(s: GLfloat, t: GLfloat) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, t as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord2fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord2d(s: GLdouble, t: GLdouble) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, t as f32, 0.0, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord2dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 2>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, v[1] as f32, 0.0, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord3s(s: GLshort, t: GLshort, r: GLshort) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, t as f32, r as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord3sv(v: *const GLshort) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord3i(s: GLint, t: GLint, r: GLint) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, t as f32, r as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord3iv(v: *const GLint) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord3f(s: GLfloat, t: GLfloat, r: GLfloat) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, t as f32, r as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord3fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord3d(s: GLdouble, t: GLdouble, r: GLdouble) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, t as f32, r as f32, 1.0]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord3dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 3>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, v[1] as f32, v[2] as f32, 1.0]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord4s(s: GLshort, t: GLshort, r: GLshort, q: GLshort) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, t as f32, r as f32, q as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord4sv(v: *const GLshort) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord4i(s: GLint, t: GLint, r: GLint, q: GLint) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, t as f32, r as f32, q as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord4iv(v: *const GLint) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord4f(s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, t as f32, r as f32, q as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord4fv(v: *const GLfloat) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glTexCoord4d(s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) {
    compiled_vertex(VertexCommand::TexCoord([s as f32, t as f32, r as f32, q as f32]))
}

#[no_mangle]
pub unsafe extern "C" fn glTexCoord4dv(v: *const GLdouble) {
    if let Some(v) = read::<_, 4>(v) {
        compiled_vertex(VertexCommand::TexCoord([v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32]))
    }
}

#[no_mangle]
pub extern "C" fn glRects(x1: GLshort, y1: GLshort, x2: GLshort, y2: GLshort) {
    compiled(move |c| c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32))
}

#[no_mangle]
pub unsafe extern "C" fn glRectsv(v1: *const GLshort, v2: *const GLshort) {
    if let (Some(a), Some(b)) = (read::<_, 2>(v1), read::<_, 2>(v2)) {
        compiled(move |c| c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32))
    }
}

#[no_mangle]
pub extern "C" fn glRecti(x1: GLint, y1: GLint, x2: GLint, y2: GLint) {
    compiled(move |c| c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32))
}

#[no_mangle]
pub unsafe extern "C" fn glRectiv(v1: *const GLint, v2: *const GLint) {
    if let (Some(a), Some(b)) = (read::<_, 2>(v1), read::<_, 2>(v2)) {
        compiled(move |c| c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32))
    }
}

#[no_mangle]
pub extern "C" fn glRectf(x1: GLfloat, y1: GLfloat, x2: GLfloat, y2: GLfloat) {
    compiled(move |c| c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32))
}

#[no_mangle]
pub unsafe extern "C" fn glRectfv(v1: *const GLfloat, v2: *const GLfloat) {
    if let (Some(a), Some(b)) = (read::<_, 2>(v1), read::<_, 2>(v2)) {
        compiled(move |c| c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32))
    }
}

#[no_mangle]
pub extern "C" fn glRectd(x1: GLdouble, y1: GLdouble, x2: GLdouble, y2: GLdouble) {
    compiled(move |c| c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32))
}

#[no_mangle]
pub unsafe extern "C" fn glRectdv(v1: *const GLdouble, v2: *const GLdouble) {
    if let (Some(a), Some(b)) = (read::<_, 2>(v1), read::<_, 2>(v2)) {
        compiled(move |c| c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32))
    }
}
