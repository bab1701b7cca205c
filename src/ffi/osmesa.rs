//! The OSMesa entry points (Mesa's `GL/osmesa.h`), with its constants and
//! types. Each shim checks its pointers and calls [`crate::osmesa`].

use std::os::raw::{c_char, c_int, c_void};

use super::boundary::{boundary, gl, read, slice, write_one, ExternalBuffer};
use super::types::*;
use crate::osmesa;

pub const OSMESA_MAJOR_VERSION: c_int = 11;
pub const OSMESA_MINOR_VERSION: c_int = 2;
pub const OSMESA_PATCH_VERSION: c_int = 0;

pub const OSMESA_COLOR_INDEX: GLenum = 0x1900;
pub const OSMESA_RGBA: GLenum = 0x1908;
pub const OSMESA_BGRA: GLenum = 0x1;
pub const OSMESA_ARGB: GLenum = 0x2;
pub const OSMESA_RGB: GLenum = 0x1907;
pub const OSMESA_BGR: GLenum = 0x4;
pub const OSMESA_RGB_565: GLenum = 0x5;

pub const OSMESA_ROW_LENGTH: GLint = 0x10;
pub const OSMESA_Y_UP: GLint = 0x11;

pub const OSMESA_WIDTH: GLint = 0x20;
pub const OSMESA_HEIGHT: GLint = 0x21;
pub const OSMESA_FORMAT: GLint = 0x22;
pub const OSMESA_TYPE: GLint = 0x23;
pub const OSMESA_MAX_WIDTH: GLint = 0x24;
pub const OSMESA_MAX_HEIGHT: GLint = 0x25;

pub const OSMESA_DEPTH_BITS: GLint = 0x30;
pub const OSMESA_STENCIL_BITS: GLint = 0x31;
pub const OSMESA_ACCUM_BITS: GLint = 0x32;
pub const OSMESA_PROFILE: GLint = 0x33;
pub const OSMESA_CORE_PROFILE: GLint = 0x34;
pub const OSMESA_COMPAT_PROFILE: GLint = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: GLint = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: GLint = 0x37;

/// An OSMesa context, opaque to C.
pub struct osmesa_context {
    _private: [u8; 0],
}

pub type OSMesaContext = *mut osmesa_context;

/// What `OSMesaGetProcAddress` returns.
pub type OSMESAproc = Option<unsafe extern "C" fn()>;

/// The longest attribute list `OSMesaCreateContextAttribs` reads.
const MAX_ATTRIBS: usize = 64;

fn handle(ctx: OSMesaContext) -> usize {
    ctx as usize
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    OSMesaCreateContextExt(format, 16, 8, 0, sharelist)
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContextExt(format: GLenum, depthBits: GLint, stencilBits: GLint, accumBits: GLint, sharelist: OSMesaContext) -> OSMesaContext {
    let _ = sharelist;
    boundary(|| osmesa::create(format, depthBits, stencilBits, accumBits).map_or(std::ptr::null_mut(), |h| h as OSMesaContext))
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(attribList: *const c_int, sharelist: OSMesaContext) -> OSMesaContext {
    let _ = sharelist;
    boundary(|| {
        let mut pairs = Vec::new();
        if !attribList.is_null() {
            for k in 0..MAX_ATTRIBS {
                let Some([name]) = read::<_, 1>(attribList.add(2 * k)) else { break };
                if name == 0 {
                    break;
                }
                let Some([value]) = read::<_, 1>(attribList.add(2 * k + 1)) else { break };
                pairs.push((name, value));
            }
        }
        osmesa::create_with_attribs(&pairs).map_or(std::ptr::null_mut(), |h| h as OSMesaContext)
    })
}

#[no_mangle]
pub extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    boundary(|| osmesa::destroy(handle(ctx)))
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaMakeCurrent(ctx: OSMesaContext, buffer: *mut c_void, type_: GLenum, width: GLsizei, height: GLsizei) -> GLboolean {
    boundary(|| {
        if ctx.is_null() {
            osmesa::release_current();
            return GL_TRUE_;
        }
        let bytes = match type_ {
            super::enums::GL_UNSIGNED_SHORT => 2,
            super::enums::GL_FLOAT => 4,
            _ => 1,
        };
        let Some((channels, row_length)) = osmesa::lookup(handle(ctx)).map(|c| {
            let c = c.lock().unwrap_or_else(|e| e.into_inner());
            let format = c.config.format;
            (if format == OSMESA_RGB || format == OSMESA_BGR { 3 } else { 4 }, c.osmesa.row_length)
        }) else {
            return 0;
        };
        if width <= 0 || height <= 0 {
            return 0;
        }
        let len = (width.max(row_length) as usize).saturating_mul(height as usize).saturating_mul(channels * bytes);
        // SAFETY: OSMesaMakeCurrent's contract: `buffer` holds
        // max(row length, width) × height pixels of the context's format and
        // type while it is bound.
        match ExternalBuffer::new(buffer as *mut u8, len) {
            Some(mem) => osmesa::make_current(handle(ctx), mem, type_, width, height) as GLboolean,
            None => 0,
        }
    })
}

const GL_TRUE_: GLboolean = 1;

#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    boundary(|| osmesa::current_handle().map_or(std::ptr::null_mut(), |h| h as OSMesaContext))
}

#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    gl(|c| {
        // A new row length changes how much of the caller's buffer is used.
        let mem = c.framebuffer.color.as_ref().filter(|_| pname == OSMESA_ROW_LENGTH && value >= 0).and_then(|cb| {
            let len = (value.max(cb.width) as usize).saturating_mul(cb.height as usize).saturating_mul(cb.bytes_per_pixel());
            // SAFETY: OSMesaPixelStore's contract: the bound buffer holds
            // row length × height pixels.
            unsafe { ExternalBuffer::new(cb.as_ptr(), len) }
        });
        c.osmesa_pixel_store(pname, value, mem)
    })
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    if let Some(v) = gl(|c| c.osmesa_get_integer(pname).map(Some)) {
        write_one(value, v);
    }
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(c: OSMesaContext, width: *mut GLint, height: *mut GLint, bytesPerValue: *mut GLint, buffer: *mut *mut c_void) -> GLboolean {
    let found = boundary(|| {
        let ctx = osmesa::lookup(handle(c))?;
        let mut ctx = ctx.lock().unwrap_or_else(|e| e.into_inner());
        let _ = ctx.flush();
        let db = ctx.framebuffer.depth.as_mut()?;
        Some((db.width, db.height, 4, db.data.as_mut_ptr() as *mut c_void))
    });
    let (w, h, bpv, p) = found.unwrap_or((0, 0, 0, std::ptr::null_mut()));
    write_one(width, w);
    write_one(height, h);
    write_one(bytesPerValue, bpv);
    write_one(buffer, p);
    found.is_some() as GLboolean
}

#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(c: OSMesaContext, width: *mut GLint, height: *mut GLint, format: *mut GLint, buffer: *mut *mut c_void) -> GLboolean {
    let found = boundary(|| {
        let ctx = osmesa::lookup(handle(c))?;
        let mut ctx = ctx.lock().unwrap_or_else(|e| e.into_inner());
        let _ = ctx.flush();
        let cb = ctx.framebuffer.color.as_ref()?;
        Some((cb.width, cb.height, ctx.config.format as GLint, cb.as_ptr() as *mut c_void))
    });
    let (w, h, f, p) = found.unwrap_or((0, 0, 0, std::ptr::null_mut()));
    write_one(width, w);
    write_one(height, h);
    write_one(format, f);
    write_one(buffer, p);
    found.is_some() as GLboolean
}

#[no_mangle]
pub extern "C" fn OSMesaColorClamp(enable: GLboolean) {
    gl(|c| c.osmesa_color_clamp(enable != 0))
}

/// Longest function name `OSMesaGetProcAddress` looks at.
const MAX_NAME: usize = 256;

#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(funcName: *const c_char) -> OSMESAproc {
    if funcName.is_null() {
        return None;
    }
    // Read up to the NUL, at most MAX_NAME bytes.
    let mut len = 0;
    while len < MAX_NAME && *funcName.add(len) != 0 {
        len += 1;
    }
    let name = slice(funcName as *const u8, len)?;
    let addr = boundary(|| proc_address(name))?;
    // SAFETY: every table entry is the address of an `extern "C"` function;
    // the caller casts it to the right signature, as with dlsym.
    Some(std::mem::transmute::<*const (), unsafe extern "C" fn()>(addr))
}

fn proc_address(name: &[u8]) -> Option<*const ()> {
    let name = std::str::from_utf8(name).ok()?;
    PROC_TABLE.binary_search_by(|e| e.0.cmp(name)).ok().map(|i| PROC_TABLE[i].1)
}

include!(concat!(env!("OUT_DIR"), "/proc_table.rs"));
