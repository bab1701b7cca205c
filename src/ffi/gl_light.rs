//! Entry points of lighting (GL 1.5 §2.14.2–2.14.3): `glLight`,
//! `glMaterial`, `glLightModel` and their queries in every type, and
//! `glColorMaterial`. Integer colours are normalised (table 2.9); other
//! integers convert directly.

use super::boundary::{compiled, compiled_vertex_state, compiled_vertex_state_in_begin, gl, owned, write};
use super::enums::*;
use super::types::*;
use crate::state::lighting::{light_model_param_count, light_param_count, material_param_count};

fn is_color(pname: GLenum) -> bool {
    matches!(pname, GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE)
}

/// Integer colours map [−2³¹, 2³¹ − 1] onto [−1, 1] (table 2.9).
fn normalized(v: &[GLint]) -> Vec<f32> {
    v.iter().map(|&x| ((2.0 * x as f64 + 1.0) / u32::MAX as f64) as f32).collect()
}

/// Integer parameters: colours normalised, others converted directly.
fn ints_to_floats(pname: GLenum, v: &[GLint]) -> Vec<f32> {
    if is_color(pname) {
        normalized(v)
    } else {
        v.iter().map(|&x| x as f32).collect()
    }
}

/// Colours to integers map [−1, 1] linearly onto the integer range; other
/// values are rounded (§6.1.2).
fn floats_to_ints(pname: GLenum, v: &[f32]) -> Vec<GLint> {
    if is_color(pname) {
        v.iter().map(|&x| (x as f64 * i32::MAX as f64).round() as GLint).collect()
    } else {
        v.iter().map(|&x| (x as f64).round() as GLint).collect()
    }
}

#[no_mangle]
pub extern "C" fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) {
    compiled_vertex_state(move |c| if light_param_count(pname)? == 1 { c.light(light, pname, &[param]) } else { Err(GL_INVALID_ENUM) })
}

#[no_mangle]
pub extern "C" fn glLighti(light: GLenum, pname: GLenum, param: GLint) {
    glLightf(light, pname, param as GLfloat)
}

#[no_mangle]
pub unsafe extern "C" fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) {
    let Ok(n) = light_param_count(pname) else {
        compiled_vertex_state(move |_| Err::<(), _>(GL_INVALID_ENUM));
        return;
    };
    if let Some(v) = owned(params, n) {
        compiled_vertex_state(move |c| c.light(light, pname, &v))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) {
    let Ok(n) = light_param_count(pname) else {
        compiled_vertex_state(move |_| Err::<(), _>(GL_INVALID_ENUM));
        return;
    };
    if let Some(v) = owned(params, n) {
        let f = ints_to_floats(pname, &v);
        compiled_vertex_state(move |c| c.light(light, pname, &f))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = gl(|c| c.state.lighting.get(light, pname).map(Some)) {
        write(params, &v);
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetLightiv(light: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some(v) = gl(|c| c.state.lighting.get(light, pname).map(Some)) {
        write(params, &floats_to_ints(pname, &v));
    }
}

#[no_mangle]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    compiled_vertex_state_in_begin(move |c| if material_param_count(pname)? == 1 { c.material(face, pname, &[param]) } else { Err(GL_INVALID_ENUM) })
}

#[no_mangle]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    glMaterialf(face, pname, param as GLfloat)
}

#[no_mangle]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    let Ok(n) = material_param_count(pname) else {
        compiled_vertex_state_in_begin(move |_| Err::<(), _>(GL_INVALID_ENUM));
        return;
    };
    if let Some(v) = owned(params, n) {
        compiled_vertex_state_in_begin(move |c| c.material(face, pname, &v))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    let Ok(n) = material_param_count(pname) else {
        compiled_vertex_state_in_begin(move |_| Err::<(), _>(GL_INVALID_ENUM));
        return;
    };
    if let Some(v) = owned(params, n) {
        let f = ints_to_floats(pname, &v);
        compiled_vertex_state_in_begin(move |c| c.material(face, pname, &f))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = gl(|c| c.state.lighting.get_material(face, pname).map(Some)) {
        write(params, &v);
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some(v) = gl(|c| c.state.lighting.get_material(face, pname).map(Some)) {
        write(params, &floats_to_ints(pname, &v));
    }
}

#[no_mangle]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    compiled(move |c| if light_model_param_count(pname)? == 1 { c.state.lighting.set_light_model(pname, &[param]) } else { Err(GL_INVALID_ENUM) })
}

#[no_mangle]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    glLightModelf(pname, param as GLfloat)
}

#[no_mangle]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    let Ok(n) = light_model_param_count(pname) else {
        compiled(move |_| Err::<(), _>(GL_INVALID_ENUM));
        return;
    };
    if let Some(v) = owned(params, n) {
        compiled(move |c| c.state.lighting.set_light_model(pname, &v))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    let Ok(n) = light_model_param_count(pname) else {
        compiled(move |_| Err::<(), _>(GL_INVALID_ENUM));
        return;
    };
    if let Some(v) = owned(params, n) {
        let f = if pname == GL_LIGHT_MODEL_AMBIENT { normalized(&v) } else { v.iter().map(|&x| x as f32).collect() };
        compiled(move |c| c.state.lighting.set_light_model(pname, &f))
    }
}

#[no_mangle]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    compiled_vertex_state(move |c| c.state.lighting.set_color_material(face, mode))
}
