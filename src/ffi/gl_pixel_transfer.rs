//! Entry points of the pixel-transfer state (GL 1.5 §3.6.3, §6.1.3):
//! `glPixelTransfer`, `glPixelMap` and `glGetPixelMap` in every type.
//! `ui` and `us` values of colour maps are normalised integers (table
//! 2.9); of index maps, the integers themselves.

use super::boundary::{compiled, gl, owned, slice_mut};
use super::enums::*;
use super::types::*;
use crate::state::pixel_transfer::{map_gives_color, MAX_PIXEL_MAP_TABLE};

#[no_mangle]
pub extern "C" fn glPixelTransferf(pname: GLenum, param: GLfloat) {
    compiled(move |c| c.state.pixel_transfer.set(pname, param as f64))
}

#[no_mangle]
pub extern "C" fn glPixelTransferi(pname: GLenum, param: GLint) {
    compiled(move |c| c.state.pixel_transfer.set(pname, param as f64))
}

/// The one body of the `glPixelMap*` commands: `mapsize` values of `T`,
/// each made a real by `convert(value, is_colour_map)`.
///
/// # Safety
/// `values` is NULL or points to `mapsize` values.
unsafe fn pixel_map<T: Copy + Send + Sync + 'static>(map: GLenum, mapsize: GLsizei, values: *const T, convert: fn(T, bool) -> f64) {
    if !(0..=MAX_PIXEL_MAP_TABLE as GLsizei).contains(&mapsize) {
        compiled(|_| Err(GL_INVALID_VALUE));
        return;
    }
    if let Some(v) = owned(values, mapsize as usize) {
        let color = map_gives_color(map);
        let reals: Vec<f64> = v.into_iter().map(|x| convert(x, color)).collect();
        compiled(move |c| c.state.pixel_transfer.set_map(map, &reals))
    }
}

#[no_mangle]
pub unsafe extern "C" fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
    pixel_map(map, mapsize, values, |v, _| v as f64)
}

#[no_mangle]
pub unsafe extern "C" fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) {
    pixel_map(map, mapsize, values, |v, color| if color { v as f64 / u32::MAX as f64 } else { v as f64 })
}

#[no_mangle]
pub unsafe extern "C" fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) {
    pixel_map(map, mapsize, values, |v, color| if color { v as f64 / u16::MAX as f64 } else { v as f64 })
}

/// The one body of the `glGetPixelMap*` queries: the table, each value
/// made a `T` by `convert(value, is_colour_map)`.
///
/// # Safety
/// `values` is NULL or has room for the table (`GL_PIXEL_MAP_*_SIZE`).
unsafe fn get_pixel_map<T: Copy>(map: GLenum, values: *mut T, convert: fn(f32, bool) -> T) {
    let Some(table) = gl(|c| c.state.pixel_transfer.map(map).map(|t| Some(t.to_vec()))) else { return };
    if let Some(out) = slice_mut(values, table.len()) {
        let color = map_gives_color(map);
        for (o, &v) in out.iter_mut().zip(&table) {
            *o = convert(v, color);
        }
    }
}

/// A real as an unsigned integer of `max`: a colour scaled and rounded
/// (table 2.9 inverted), an index rounded; clamped to the type.
fn to_unsigned(v: f32, color: bool, max: f64) -> f64 {
    let x = if color { v as f64 * max } else { v as f64 };
    if x.is_nan() {
        0.0
    } else {
        x.round().clamp(0.0, max)
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) {
    get_pixel_map(map, values, |v, _| v)
}

#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) {
    get_pixel_map(map, values, |v, color| to_unsigned(v, color, u32::MAX as f64) as u32)
}

#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) {
    get_pixel_map(map, values, |v, color| to_unsigned(v, color, u16::MAX as f64) as u16)
}
