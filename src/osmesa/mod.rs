//! The OSMesa offscreen API (Mesa's `GL/osmesa.h`): creating contexts,
//! binding a caller-owned colour buffer, and the queries on it.
//!
//! Takes: validated arguments from [`crate::ffi::osmesa`]. Hands on:
//! contexts made current on the calling thread ([`crate::context`]).
//!
//! Handles given to C are the addresses of live contexts, kept in a
//! registry so that a stale or made-up handle is refused instead of being
//! dereferenced.

use std::collections::HashMap;
use std::sync::{Arc, LazyLock, Mutex};

use crate::context::{self, Context, ContextConfig, SharedContext};
use crate::ffi::boundary::ExternalBuffer;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::framebuffer::{ChannelType, ColorBuffer, DepthBuffer, PixelLayout, StencilBuffer};
use crate::state::transform::MAX_VIEWPORT_DIM;
use crate::state::{Dirty, GlResult};

pub use crate::ffi::osmesa::{
    OSMESA_ARGB, OSMESA_BGR, OSMESA_BGRA, OSMESA_COMPAT_PROFILE, OSMESA_RGB, OSMESA_RGBA,
};
use crate::ffi::osmesa::*;

/// The largest buffer `OSMesaMakeCurrent` accepts (`OSMESA_MAX_WIDTH`).
pub const MAX_SIZE: i32 = MAX_VIEWPORT_DIM;

/// A context plus what OSMesa keeps beside it.
struct Entry {
    ctx: SharedContext,
}

static REGISTRY: LazyLock<Mutex<HashMap<usize, Entry>>> = LazyLock::new(|| Mutex::new(HashMap::new()));

fn registry() -> std::sync::MutexGuard<'static, HashMap<usize, Entry>> {
    REGISTRY.lock().unwrap_or_else(|e| e.into_inner())
}

/// The live context behind a handle.
pub fn lookup(handle: usize) -> Option<SharedContext> {
    registry().get(&handle).map(|e| e.ctx.clone())
}

fn layout_of(format: GLenum) -> Option<PixelLayout> {
    Some(match format {
        OSMESA_RGBA => PixelLayout::RGBA,
        OSMESA_BGRA => PixelLayout::BGRA,
        OSMESA_ARGB => PixelLayout::ARGB,
        OSMESA_RGB => PixelLayout::RGB,
        OSMESA_BGR => PixelLayout::BGR,
        _ => None?,
    })
}

/// Depth sizes are rounded up to 16, 24 or 32 bits.
fn depth_bits(requested: i32) -> u32 {
    match requested {
        i32::MIN..=0 => 0,
        1..=16 => 16,
        17..=24 => 24,
        _ => 32,
    }
}

/// `OSMesaCreateContextExt`: a handle, or `None` for an unsupported format.
pub fn create(format: GLenum, depth: i32, stencil: i32, accum: i32) -> Option<usize> {
    layout_of(format)?;
    let config = ContextConfig {
        format,
        depth_bits: depth_bits(depth),
        stencil_bits: if stencil > 0 { 8 } else { 0 },
        accum_bits: accum.clamp(0, 16) as u32,
    };
    let ctx = Arc::new(Mutex::new(Context::new(config)));
    let handle = Arc::as_ptr(&ctx) as *const () as usize;
    registry().insert(handle, Entry { ctx });
    Some(handle)
}

/// `OSMesaCreateContextAttribs`: the attribute list as (name, value) pairs.
pub fn create_with_attribs(attribs: &[(i32, i32)]) -> Option<usize> {
    let (mut format, mut depth, mut stencil, mut accum) = (OSMESA_RGBA, 0, 0, 0);
    let (mut major, mut minor, mut profile) = (1, 0, OSMESA_COMPAT_PROFILE);
    for &(name, value) in attribs {
        match name {
            OSMESA_FORMAT => format = value as GLenum,
            OSMESA_DEPTH_BITS => depth = value,
            OSMESA_STENCIL_BITS => stencil = value,
            OSMESA_ACCUM_BITS => accum = value,
            OSMESA_PROFILE => profile = value,
            OSMESA_CONTEXT_MAJOR_VERSION => major = value,
            OSMESA_CONTEXT_MINOR_VERSION => minor = value,
            _ => return None,
        }
    }
    let (imp_major, imp_minor) = context::IMPLEMENTED_GL_VERSION;
    if profile != OSMESA_COMPAT_PROFILE || (major, minor) > (imp_major as i32, imp_minor as i32) || major < 1 || minor < 0 {
        return None;
    }
    create(format, depth, stencil, accum)
}

/// `OSMesaDestroyContext`: unknown handles are ignored.
pub fn destroy(handle: usize) {
    let Some(entry) = registry().remove(&handle) else { return };
    {
        let mut ctx = entry.ctx.lock().unwrap_or_else(|e| e.into_inner());
        // Draws still waiting are dropped, not drawn: the caller may have
        // released the buffer already, and nothing can read them now.
        ctx.pending = Default::default();
        ctx.destroyed = true;
        ctx.framebuffer = Default::default();
    }
    if context::current().is_some_and(|c| Arc::ptr_eq(&c, &entry.ctx)) {
        context::set_current(None);
    }
}

fn channel_type(ty: GLenum) -> Option<ChannelType> {
    Some(match ty {
        GL_UNSIGNED_BYTE => ChannelType::U8,
        GL_UNSIGNED_SHORT => ChannelType::U16,
        GL_FLOAT => ChannelType::F32,
        _ => None?,
    })
}

/// `OSMesaMakeCurrent` with a buffer the caller vouches for.
pub fn make_current(handle: usize, mem: ExternalBuffer, ty: GLenum, width: i32, height: i32) -> bool {
    let Some(shared) = lookup(handle) else { return false };
    let Some(ty) = channel_type(ty) else { return false };
    if !(1..=MAX_SIZE).contains(&width) || !(1..=MAX_SIZE).contains(&height) {
        return false;
    }
    {
        let mut ctx = shared.lock().unwrap_or_else(|e| e.into_inner());
        let Some(layout) = layout_of(ctx.config.format) else { return false };
        // The draws waiting go to the buffer they were drawn for, still
        // bound until now.
        let _ = ctx.flush();
        let settings = ctx.osmesa;
        let row_length = if settings.row_length > width { settings.row_length } else { width };
        let Some(mut color) = ColorBuffer::new(mem, row_length, height, layout, ty) else { return false };
        color.width = width;
        color.row_length = row_length;
        color.y_up = settings.y_up;
        color.clamp = settings.clamp;
        let first_time = ctx.framebuffer.color.is_none() && ctx.framebuffer.width == 0;
        let fb = &mut ctx.framebuffer;
        let resized = fb.width != width || fb.height != height;
        fb.color = Some(color);
        if resized || (fb.depth.is_none() && ctx.config.depth_bits > 0) {
            let (d, s) = (ctx.config.depth_bits, ctx.config.stencil_bits);
            let fb = &mut ctx.framebuffer;
            fb.depth = (d > 0).then(|| DepthBuffer::new(d, width, height));
            fb.stencil = (s > 0).then(|| StencilBuffer::new(width, height));
        }
        if resized || (ctx.framebuffer.accum.is_none() && ctx.config.accum_bits > 0) {
            let a = ctx.config.accum_bits;
            ctx.framebuffer.accum = if a > 0 { crate::framebuffer::AccumBuffer::new(width, height) } else { None };
        }
        ctx.framebuffer.width = width;
        ctx.framebuffer.height = height;
        if first_time {
            // A context's first drawable sets the viewport and scissor box
            // to its size (GL 1.5 §2.11.1, §4.1.2).
            let _ = ctx.state.transform.set_viewport(0, 0, width, height);
            let _ = ctx.state.per_fragment.set_scissor(0, 0, width, height);
        }
        ctx.mark_dirty(Dirty::ALL);
    }
    if let Some(prev) = context::current() {
        if !Arc::ptr_eq(&prev, &shared) {
            let _ = prev.lock().unwrap_or_else(|e| e.into_inner()).flush();
        }
    }
    context::set_current(Some(shared));
    true
}

/// `OSMesaMakeCurrent(NULL, ...)`: releases this thread's context.
pub fn release_current() {
    if let Some(prev) = context::current() {
        let _ = prev.lock().unwrap_or_else(|e| e.into_inner()).flush();
    }
    context::set_current(None);
}

/// The handle of this thread's current context.
pub fn current_handle() -> Option<usize> {
    let cur = context::current()?;
    let h = Arc::as_ptr(&cur) as *const () as usize;
    registry().contains_key(&h).then_some(h)
}

impl Context {
    /// `OSMesaPixelStore` on the current context. For `OSMESA_ROW_LENGTH`,
    /// `mem` is the bound buffer's memory extended to the new row length
    /// (OSMesa's contract: the buffer holds row length × height pixels).
    pub fn osmesa_pixel_store(&mut self, pname: i32, value: i32, mem: Option<ExternalBuffer>) -> GlResult {
        match pname {
            OSMESA_ROW_LENGTH => {
                if value < 0 {
                    return Err(GL_INVALID_VALUE);
                }
                if let (Some(cb), Some(mem)) = (self.framebuffer.color.as_mut(), mem) {
                    if !cb.set_row_length(value, mem) {
                        return Err(GL_INVALID_VALUE);
                    }
                }
                self.osmesa.row_length = value;
            }
            OSMESA_Y_UP => {
                self.osmesa.y_up = value != 0;
                if let Some(cb) = self.framebuffer.color.as_mut() {
                    cb.y_up = value != 0;
                }
            }
            _ => return Err(GL_INVALID_ENUM),
        }
        Ok(())
    }

    /// `OSMesaColorClamp`.
    pub fn osmesa_color_clamp(&mut self, enable: bool) -> GlResult {
        self.osmesa.clamp = enable;
        if let Some(cb) = self.framebuffer.color.as_mut() {
            cb.clamp = enable;
        }
        self.mark_dirty(Dirty::FRAGMENT);
        Ok(())
    }

    /// `OSMesaGetIntegerv` on the current context.
    pub fn osmesa_get_integer(&self, pname: i32) -> GlResult<i32> {
        let cb = self.framebuffer.color.as_ref();
        Ok(match pname {
            OSMESA_WIDTH => self.framebuffer.width,
            OSMESA_HEIGHT => self.framebuffer.height,
            OSMESA_FORMAT => self.config.format as i32,
            OSMESA_TYPE => match cb.map(|c| c.ty) {
                Some(ChannelType::U16) => GL_UNSIGNED_SHORT as i32,
                Some(ChannelType::F32) => GL_FLOAT as i32,
                _ => GL_UNSIGNED_BYTE as i32,
            },
            OSMESA_ROW_LENGTH => self.osmesa.row_length,
            OSMESA_Y_UP => self.osmesa.y_up as i32,
            OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => MAX_SIZE,
            _ => return Err(GL_INVALID_ENUM),
        })
    }
}
