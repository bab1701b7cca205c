//! Entry points of fog parameters (GL 1.5 §3.10): `glFog{f,i}` and
//! `glFog{f,i}v`. A `GL_FOG_COLOR` given as integers is normalised by table
//! 2.9 (`(2c + 1) / (2³² − 1)`); every other integer converts directly.
//! The scalar forms refuse `GL_FOG_COLOR` (`GL_INVALID_ENUM`), which has
//! four values.

use super::boundary::{compiled, owned};
use super::enums::*;
use super::types::*;
use crate::state::fog::fog_param_count;

#[no_mangle]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    compiled(move |c| if fog_param_count(pname)? == 1 { c.fog(pname, &[param]) } else { Err(GL_INVALID_ENUM) })
}

#[no_mangle]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    glFogf(pname, param as GLfloat)
}

#[no_mangle]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    let Ok(n) = fog_param_count(pname) else {
        compiled(move |_| Err::<(), _>(GL_INVALID_ENUM));
        return;
    };
    if let Some(v) = owned(params, n) {
        compiled(move |c| c.fog(pname, &v))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    let Ok(n) = fog_param_count(pname) else {
        compiled(move |_| Err::<(), _>(GL_INVALID_ENUM));
        return;
    };
    if let Some(v) = owned(params, n) {
        let f: Vec<f32> = if pname == GL_FOG_COLOR {
            v.iter().map(|&x| ((2.0 * x as f64 + 1.0) / u32::MAX as f64) as f32).collect()
        } else {
            v.iter().map(|&x| x as f32).collect()
        };
        compiled(move |c| c.fog(pname, &f))
    }
}
