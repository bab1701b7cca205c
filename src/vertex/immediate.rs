//! Immediate mode (GL 1.5 §2.6–2.7): `glBegin`/`glEnd`, `glVertex`, and
//! the current-attribute commands, with the integer-to-float conversions of
//! table 2.9. `glRect` (§2.10) is here too: it is a polygon in immediate mode.
//!
//! Takes: calls from the C shims. Hands on: the vertex sequence of each
//! `glBegin`/`glEnd` block to [`super::primitive`], or a block of
//! independent primitives as its commands to [`super::deferred`].

use super::assemble::{is_primitive_mode, Assembly};
use super::lighting::Lighting;
use crate::context::Context;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::state::current::CurrentState;
use crate::state::GlResult;

/// Vertices kept before independent primitives are drawn early.
const EARLY_DRAW_THRESHOLD: usize = 1024;

/// Vertices from which a block of strips, fans or quads has each vertex
/// tested against the clip planes once ([`Context::test_shared_vertices`]).
const SHARED_TEST_MIN: usize = 8;

/// A command of immediate mode with its values converted (§2.7): a vertex,
/// or a current attribute. Display lists record these as values too, so
/// that a `glBegin`/`glEnd` block can be replayed as one draw
/// ([`crate::list`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum VertexCommand {
    Vertex([f32; 4]),
    Color([f32; 4]),
    SecondaryColor([f32; 3]),
    Normal([f32; 3]),
    /// Texture unit 0's coordinates.
    TexCoord([f32; 4]),
    /// `glMultiTexCoord(target, …)`.
    MultiTexCoord(GLenum, [f32; 4]),
    FogCoord(f32),
}

impl VertexCommand {
    /// Whether [`Self::set_current`] fails with `units` texture units (a
    /// `glMultiTexCoord` of a unit beyond them).
    pub fn fails(self, units: usize) -> bool {
        matches!(self, VertexCommand::MultiTexCoord(target, _) if target.wrapping_sub(GL_TEXTURE0) as usize >= units)
    }

    /// The current value a current-attribute command sets, in `cur`:
    /// `GL_INVALID_ENUM` for a texture unit beyond `GL_MAX_TEXTURE_UNITS`
    /// (nothing is set). A vertex sets nothing.
    pub fn set_current(self, cur: &mut CurrentState) -> GlResult {
        match self {
            VertexCommand::Vertex(_) => {}
            VertexCommand::Color(rgba) => cur.color = rgba,
            VertexCommand::SecondaryColor([r, g, b]) => cur.secondary_color = [r, g, b, 1.0],
            VertexCommand::Normal(n) => cur.normal = n,
            VertexCommand::TexCoord(stqr) => cur.tex_coords[0] = stqr,
            VertexCommand::MultiTexCoord(target, stqr) => {
                let unit = target.wrapping_sub(GL_TEXTURE0) as usize;
                *cur.tex_coords.get_mut(unit).ok_or(GL_INVALID_ENUM)? = stqr;
            }
            VertexCommand::FogCoord(c) => cur.fog_coord = c,
        }
        Ok(())
    }
}

/// Integer components to floating point, table 2.9 of GL 1.5: a type of
/// `bits` bits maps its full range linearly onto [0, 1] (unsigned) or
/// [-1, 1] (signed, `(2c + 1) / (2^b − 1)`).
pub trait Normalize: Copy {
    fn normalize(self) -> f32;
}

macro_rules! unsigned_norm {
    ($($t:ty),*) => {$(
        impl Normalize for $t {
            #[inline]
            fn normalize(self) -> f32 {
                (self as f64 / <$t>::MAX as f64) as f32
            }
        }
    )*};
}
macro_rules! signed_norm {
    ($($t:ty => $u:ty),*) => {$(
        impl Normalize for $t {
            #[inline]
            fn normalize(self) -> f32 {
                ((2.0 * self as f64 + 1.0) / <$u>::MAX as f64) as f32
            }
        }
    )*};
}
unsigned_norm!(u8, u16, u32);
signed_norm!(i8 => u8, i16 => u16, i32 => u32);

impl Normalize for f32 {
    fn normalize(self) -> f32 {
        self
    }
}

impl Normalize for f64 {
    fn normalize(self) -> f32 {
        self as f32
    }
}

impl Context {
    /// `glBegin`: `GL_INVALID_ENUM` for a bad mode; nested calls are caught
    /// by the boundary (`GL_INVALID_OPERATION`).
    pub fn begin(&mut self, mode: GLenum) -> GlResult {
        if !is_primitive_mode(mode) {
            return Err(GL_INVALID_ENUM);
        }
        self.validate();
        let mut asm = Assembly::new(mode);
        if super::deferred::records(self, mode) {
            let mut record = std::mem::take(&mut self.spare_record);
            record.clear();
            asm.record = Some(record);
        }
        self.assembly = Some(asm);
        Ok(())
    }

    /// `glEnd`: draws the block; `GL_INVALID_OPERATION` without `glBegin`.
    pub fn end(&mut self) -> GlResult {
        if super::pending::joins_record(self) {
            // Executed, its draw may join the pending one.
            self.execute_record();
        }
        let mut asm = self.assembly.take().ok_or(GL_INVALID_OPERATION)?;
        if !self.end_recorded(&mut asm) {
            asm.light_waiting(&self.derived);
            self.test_shared_vertices(&mut asm);
            self.draw(asm.mode, &asm.vertices);
        }
        Ok(())
    }

    /// Tests each vertex of a block whose triangles share vertices (strips,
    /// fans, quads) against the draw's polygon clip planes once, for every
    /// triangle that shares it, as an array draw does, rather than once per
    /// triangle (a strip's vertex serves three). Blocks of fewer than
    /// [`SHARED_TEST_MIN`] vertices keep the per-triangle test, which costs
    /// less than making the planes.
    fn test_shared_vertices(&self, asm: &mut Assembly) {
        let shared = matches!(asm.mode, GL_TRIANGLE_STRIP | GL_TRIANGLE_FAN | GL_QUADS | GL_QUAD_STRIP);
        if !shared || asm.vertices.len() < SHARED_TEST_MIN || !super::primitive::unclipped_in_place(&self.state) {
            return;
        }
        let planes = super::primitive::polygon_clip_planes(&self.state, &self.derived);
        for v in &mut asm.vertices {
            v.inside = Some(planes.surely_inside_polygon(v));
        }
    }

    /// `glVertex`: outside `glBegin`/`glEnd` it has no effect (§2.6.3 leaves
    /// it undefined; doing nothing is the safe choice).
    pub fn vertex(&mut self, obj: [f32; 4]) -> GlResult {
        self.vertex_with(obj, None)
    }

    /// A vertex with the attributes `cur` instead of the current ones
    /// (evaluators, §5.1, which leave the current values as they are).
    pub fn vertex_with(&mut self, obj: [f32; 4], cur: Option<&CurrentState>) -> GlResult {
        // A recorded block's vertices come through `vertex_command`, and
        // anything else inside a block through `execute`, which has
        // executed the record first.
        debug_assert!(self.assembly.as_ref().is_none_or(|a| a.record.is_none()), "a vertex behind a block's record");
        let Some(asm) = self.assembly.as_mut() else { return Ok(()) };
        let cur = cur.unwrap_or(&self.state.current);
        let lighting = asm.lighting.get_or_insert_with(|| Lighting::new(&self.state.lighting));
        // Lit eight at a time, before the block is drawn or its lighting
        // prepared again.
        asm.later.push_vertex(&mut asm.vertices, &self.derived, obj, cur, lighting);
        if asm.vertices.len() >= EARLY_DRAW_THRESHOLD && asm.flushable() > 0 {
            asm.light_waiting(&self.derived);
            // Drawn where they are (the block is taken out for the draw and
            // put back with the vertices of its unfinished primitive).
            if let Some(mut asm) = self.assembly.take() {
                let n = asm.flushable();
                self.draw(asm.mode, &asm.vertices[..n]);
                asm.vertices.drain(..n);
                self.assembly = Some(asm);
            }
        }
        Ok(())
    }

    /// One vertex command: `glVertex`, or a current-attribute command,
    /// which sets the current value (and, for `glColor` under
    /// `GL_COLOR_MATERIAL`, the tracked material, §2.14.3).
    #[inline(always)]
    pub fn vertex_command(&mut self, cmd: VertexCommand) -> GlResult {
        if let Some(result) = self.record_vertex_command(cmd) {
            return result;
        }
        match cmd {
            VertexCommand::Vertex(obj) => self.vertex(obj),
            VertexCommand::Color(rgba) => {
                self.state.lighting.track_color(rgba);
                cmd.set_current(&mut self.state.current)
            }
            _ => cmd.set_current(&mut self.state.current),
        }
    }

    pub fn color(&mut self, rgba: [f32; 4]) -> GlResult {
        self.vertex_command(VertexCommand::Color(rgba))
    }

    pub fn secondary_color(&mut self, rgb: [f32; 3]) -> GlResult {
        self.vertex_command(VertexCommand::SecondaryColor(rgb))
    }

    pub fn normal(&mut self, n: [f32; 3]) -> GlResult {
        self.vertex_command(VertexCommand::Normal(n))
    }

    /// `glMultiTexCoord`: `GL_INVALID_ENUM` for a unit beyond
    /// `GL_MAX_TEXTURE_UNITS`.
    pub fn multi_tex_coord(&mut self, target: GLenum, stqr: [f32; 4]) -> GlResult {
        self.vertex_command(VertexCommand::MultiTexCoord(target, stqr))
    }

    /// `glTexCoord`: unit 0 (§2.7).
    pub fn tex_coord(&mut self, stqr: [f32; 4]) -> GlResult {
        self.vertex_command(VertexCommand::TexCoord(stqr))
    }

    /// `glRect(x1, y1, x2, y2)`: exactly `glBegin(GL_POLYGON)` with the four
    /// corners in counter-clockwise order from (x1, y1) (§2.10).
    pub fn rect(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) -> GlResult {
        self.begin(GL_POLYGON)?;
        for (x, y) in [(x1, y1), (x2, y1), (x2, y2), (x1, y2)] {
            self.vertex([x, y, 0.0, 1.0])?;
        }
        self.end()
    }
}
