//! Entry points of vertex arrays (GL 1.5 §2.8): array pointers, client
//! state, and the drawing commands that read them.

use super::boundary::{array_memory, compiled_from_memory, gl, slice};
use crate::context::Context;
use crate::state::GlResult;
use super::types::*;
use crate::ffi::enums::*;
use crate::state::arrays::ArrayKind;
use crate::vertex::assemble::is_primitive_mode;

fn pointer(kind: ArrayKind, size: GLint, ty: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    gl(|c| c.array_pointer(kind, size, ty, stride, ptr as usize))
}

#[no_mangle]
pub extern "C" fn glVertexPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer(ArrayKind::Vertex, size, type_, stride, ptr)
}

#[no_mangle]
pub extern "C" fn glColorPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer(ArrayKind::Color, size, type_, stride, ptr)
}

#[no_mangle]
pub extern "C" fn glNormalPointer(type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer(ArrayKind::Normal, 3, type_, stride, ptr)
}

#[no_mangle]
pub extern "C" fn glTexCoordPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    gl(|c| {
        let unit = c.state.arrays.client_active_texture;
        c.array_pointer(ArrayKind::TexCoord(unit), size, type_, stride, ptr as usize)
    })
}

#[no_mangle]
pub extern "C" fn glIndexPointer(type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    pointer(ArrayKind::Index, 1, type_, stride, ptr)
}

#[no_mangle]
pub extern "C" fn glEdgeFlagPointer(stride: GLsizei, ptr: *const GLvoid) {
    pointer(ArrayKind::EdgeFlag, 1, GL_UNSIGNED_BYTE, stride, ptr)
}

fn client_state(cap: GLenum, enabled: bool) {
    gl(|c| {
        let kind = c.state.arrays.kind_of_cap(cap).ok_or(GL_INVALID_ENUM)?;
        c.state.arrays.array_mut(kind).enabled = enabled;
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glEnableClientState(cap: GLenum) {
    client_state(cap, true)
}

#[no_mangle]
pub extern "C" fn glDisableClientState(cap: GLenum) {
    client_state(cap, false)
}

#[no_mangle]
pub extern "C" fn glArrayElement(i: GLint) {
    let index = move || if i < 0 { Err(GL_INVALID_VALUE) } else { Ok(i as usize) };
    compiled_from_memory(
        true,
        |c| {
            let i = index()?;
            // SAFETY: the GL contract for enabled arrays (boundary::array_memory).
            match unsafe { array_memory(&c.state.arrays, &c.state.buffers, i) } {
                Some(mem) => c.array_element(&mem, i),
                None => Ok(()),
            }
        },
        |c| {
            let i = index()?;
            // SAFETY: as above.
            let copy = unsafe { array_memory(&c.state.arrays, &c.state.buffers, i) }.and_then(|m| m.gather(1, || std::iter::once(i)));
            Ok(move |c: &mut Context| copy.as_ref().map_or(Ok(()), |m| c.array_element(m, 0)))
        },
    )
}

/// The elements an array draw reads, in order.
enum Elements {
    /// `glDrawArrays`: `first..first + count`, never materialised.
    Range(std::ops::Range<usize>),
    /// `glDrawElements`: the indices read from the index array.
    List(Vec<usize>),
}

impl Elements {
    /// Whether an element may come more than once (only an index list can
    /// repeat one), so that caching transformed vertices can pay.
    fn may_repeat(&self) -> bool {
        matches!(self, Elements::List(_))
    }

    fn len(&self) -> usize {
        match self {
            Elements::Range(r) => r.len(),
            Elements::List(v) => v.len(),
        }
    }

    /// The elements in order, without a dynamic call per element (the
    /// draw reads one per vertex).
    fn iter(&self) -> ElementsIter<'_> {
        match self {
            Elements::Range(r) => ElementsIter::Range(r.clone()),
            Elements::List(v) => ElementsIter::List(v.iter()),
        }
    }

    fn max(&self) -> Option<usize> {
        match self {
            Elements::Range(r) => r.clone().next_back(),
            Elements::List(v) => v.iter().max().copied(),
        }
    }
}

enum ElementsIter<'a> {
    Range(std::ops::Range<usize>),
    List(std::slice::Iter<'a, usize>),
}

impl Iterator for ElementsIter<'_> {
    type Item = usize;

    #[inline]
    fn next(&mut self) -> Option<usize> {
        match self {
            ElementsIter::Range(r) => r.next(),
            ElementsIter::List(l) => l.next().copied(),
        }
    }
}

/// An array draw of the elements `elements` gives (`None`: nothing to
/// draw): drawn now from the arrays in place, or, in a display list, from a
/// copy of just those elements (§5.4).
fn draw(mode: GLenum, elements: impl Fn(&Context) -> GlResult<Option<Elements>>) {
    let checked = |c: &Context| {
        if !is_primitive_mode(mode) {
            return Err(GL_INVALID_ENUM);
        }
        elements(c)
    };
    // SAFETY (both closures): the GL contract for enabled arrays
    // (boundary::array_memory).
    let memory = |c: &Context, e: &Elements| e.max().and_then(|max| unsafe { array_memory(&c.state.arrays, &c.state.buffers, max) });
    compiled_from_memory(
        false,
        |c| {
            let Some(e) = checked(c)? else { return Ok(()) };
            match memory(c, &e) {
                Some(mem) => c.draw_indexed(mode, &mem, e.len(), e.iter(), e.may_repeat()),
                None => Ok(()),
            }
        },
        |c| {
            let e = checked(c)?.unwrap_or(Elements::List(Vec::new()));
            let copy = memory(c, &e).and_then(|m| m.gather(e.len(), || e.iter()));
            let n = e.len();
            // The copy holds each element where it is used: none repeats.
            Ok(move |c: &mut Context| copy.as_ref().map_or(Ok(()), |m| c.draw_indexed(mode, m, n, 0..n, false)))
        },
    )
}

#[no_mangle]
pub extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    draw(mode, move |_| {
        if first < 0 || count < 0 {
            return Err(GL_INVALID_VALUE);
        }
        let (first, count) = (first as usize, count as usize);
        Ok(Some(Elements::Range(first..first + count)))
    })
}

/// Reads `count` indices of `type_` (from the bound element buffer, where
/// `indices` is an offset, or from client memory) and draws them.
unsafe fn draw_elements(mode: GLenum, count: GLsizei, type_: GLenum, indices: *const GLvoid) {
    draw(mode, move |c| {
        let size = match type_ {
            GL_UNSIGNED_BYTE => 1,
            GL_UNSIGNED_SHORT => 2,
            GL_UNSIGNED_INT => 4,
            _ => return Err(GL_INVALID_ENUM),
        };
        if count < 0 {
            return Err(GL_INVALID_VALUE);
        }
        let n = count as usize * size;
        let element = c.state.buffers.element_binding;
        let held;
        let bytes: &[u8] = if element != 0 {
            let Some(b) = c.state.buffers.objects.get(&element) else { return Ok(None) };
            let offset = indices as usize;
            if b.mapped.is_some() || offset.checked_add(n).is_none_or(|e| e > b.data.len()) {
                return Ok(None);
            }
            held = b.data.clone();
            &held[offset..offset + n]
        } else {
            match slice(indices as *const u8, n) {
                Some(b) => b,
                None => return Ok(None),
            }
        };
        let index = |b: &[u8]| match size {
            1 => b[0] as usize,
            2 => u16::from_ne_bytes([b[0], b[1]]) as usize,
            _ => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as usize,
        };
        let mut v = Vec::new();
        v.try_reserve_exact(count as usize).map_err(|_| GL_OUT_OF_MEMORY)?;
        v.extend(bytes.chunks_exact(size).map(index));
        Ok(Some(Elements::List(v)))
    })
}

#[no_mangle]
pub unsafe extern "C" fn glDrawElements(mode: GLenum, count: GLsizei, type_: GLenum, indices: *const GLvoid) {
    draw_elements(mode, count, type_, indices)
}

#[no_mangle]
pub unsafe extern "C" fn glDrawRangeElements(mode: GLenum, start: GLuint, end: GLuint, count: GLsizei, type_: GLenum, indices: *const GLvoid) {
    if end < start {
        gl(|_| Err::<(), _>(GL_INVALID_VALUE));
        return;
    }
    draw_elements(mode, count, type_, indices)
}

#[no_mangle]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut GLvoid) {
    let p = gl(|c| {
        let a = &c.state.arrays;
        let kind = match pname {
            GL_VERTEX_ARRAY_POINTER => ArrayKind::Vertex,
            GL_NORMAL_ARRAY_POINTER => ArrayKind::Normal,
            GL_COLOR_ARRAY_POINTER => ArrayKind::Color,
            GL_TEXTURE_COORD_ARRAY_POINTER => ArrayKind::TexCoord(a.client_active_texture),
            GL_EDGE_FLAG_ARRAY_POINTER => ArrayKind::EdgeFlag,
            GL_INDEX_ARRAY_POINTER => ArrayKind::Index,
            crate::ffi::ext_enums::GL_SECONDARY_COLOR_ARRAY_POINTER => ArrayKind::SecondaryColor,
            crate::ffi::ext_enums::GL_FOG_COORD_ARRAY_POINTER => ArrayKind::FogCoord,
            GL_SELECTION_BUFFER_POINTER => return Ok(Some(c.state.select.select.output.pointer())),
            GL_FEEDBACK_BUFFER_POINTER => return Ok(Some(c.state.select.feedback.output.pointer())),
            _ => return Err(GL_INVALID_ENUM),
        };
        Ok(Some(a.array(kind).pointer))
    });
    if let Some(p) = p {
        super::boundary::write_one(params, p as *mut GLvoid);
    }
}

#[no_mangle]
pub extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    gl(|c| c.interleaved_arrays(format, stride, pointer as usize))
}
