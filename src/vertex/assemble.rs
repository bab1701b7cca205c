//! Primitive assembly (GL 1.5 §2.6.1): how the ten `glBegin` modes group a
//! vertex sequence into points, line segments and triangles, and which
//! vertex provides the colour under flat shading (§2.14.7, table 2.12).
//!
//! Takes: a mode and a vertex count. Hands on: index triples/pairs/singles
//! with their provoking vertex and edge flags, to [`super::primitive`].

use crate::ffi::enums::*;
use crate::ffi::types::GLenum;

use super::Vertex;

/// One primitive, by indices into the vertex sequence.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Primitive {
    Point(usize),
    /// Endpoints; the second is the provoking vertex for strips and loops
    /// (for independent lines, also the second).
    Line([usize; 2]),
    /// Vertices, the provoking vertex, and which of the edges v0v1, v1v2,
    /// v2v0 are boundary edges of the polygon the triangle came from.
    Triangle { v: [usize; 3], provoking: usize, boundary: [bool; 3] },
}

/// Whether `mode` is one of the ten primitive types.
pub fn is_primitive_mode(mode: GLenum) -> bool {
    mode <= GL_POLYGON
}

/// Calls `emit` for each primitive of `mode` over `n` vertices, in order.
/// Incomplete trailing primitives are dropped, as the spec says.
pub fn decompose(mode: GLenum, n: usize, mut emit: impl FnMut(Primitive)) {
    let tri = |v: [usize; 3], provoking: usize| Primitive::Triangle { v, provoking, boundary: [true; 3] };
    match mode {
        GL_POINTS => (0..n).for_each(|i| emit(Primitive::Point(i))),
        GL_LINES => (0..n / 2).for_each(|i| emit(Primitive::Line([2 * i, 2 * i + 1]))),
        GL_LINE_STRIP => (1..n).for_each(|i| emit(Primitive::Line([i - 1, i]))),
        GL_LINE_LOOP => {
            if n >= 2 {
                (1..n).for_each(|i| emit(Primitive::Line([i - 1, i])));
                emit(Primitive::Line([n - 1, 0]));
            }
        }
        GL_TRIANGLES => (0..n / 3).for_each(|i| emit(tri([3 * i, 3 * i + 1, 3 * i + 2], 3 * i + 2))),
        GL_TRIANGLE_STRIP => {
            for i in 2..n {
                // Odd triangles swap their first two vertices so that every
                // triangle of the strip has the winding of the first (§2.6.1).
                let v = if i % 2 == 0 { [i - 2, i - 1, i] } else { [i - 1, i - 2, i] };
                emit(tri(v, i));
            }
        }
        GL_TRIANGLE_FAN => (2..n).for_each(|i| emit(tri([0, i - 1, i], i))),
        GL_QUADS => {
            for q in 0..n / 4 {
                let b = 4 * q;
                // Two triangles sharing the diagonal b..b+2; the flat colour is
                // the quad's last vertex (table 2.12).
                emit(Primitive::Triangle { v: [b, b + 1, b + 2], provoking: b + 3, boundary: [true, true, false] });
                emit(Primitive::Triangle { v: [b, b + 2, b + 3], provoking: b + 3, boundary: [false, true, true] });
            }
        }
        GL_QUAD_STRIP => {
            for q in 0..(n.saturating_sub(2)) / 2 {
                let b = 2 * q;
                // Quad (b, b+1, b+3, b+2); provoking vertex b+3 (table 2.12).
                emit(Primitive::Triangle { v: [b, b + 1, b + 3], provoking: b + 3, boundary: [true, true, false] });
                emit(Primitive::Triangle { v: [b, b + 3, b + 2], provoking: b + 3, boundary: [false, true, true] });
            }
        }
        GL_POLYGON => {
            if n >= 3 {
                // A fan; only the polygon's own edges are boundary edges; the
                // flat colour is the first vertex's (table 2.12).
                for i in 2..n {
                    emit(Primitive::Triangle { v: [0, i - 1, i], provoking: 0, boundary: [i == 2, true, i == n - 1] });
                }
            }
        }
        _ => {}
    }
}

/// A primitive as selection and feedback see it: a point, a line, a
/// triangle, or a whole polygon.
pub enum Whole<'a> {
    Simple(Primitive),
    /// Vertex indices in order, and the provoking vertex.
    Polygon(&'a [usize], usize),
}

/// Like [`decompose`], but a quad, a quad of a strip, or a polygon comes
/// whole (§5.3 reports polygons, not the triangles they are drawn as).
pub fn decompose_whole(mode: GLenum, n: usize, mut emit: impl FnMut(Whole)) {
    match mode {
        GL_QUADS => (0..n / 4).for_each(|q| emit(Whole::Polygon(&[4 * q, 4 * q + 1, 4 * q + 2, 4 * q + 3], 4 * q + 3))),
        GL_QUAD_STRIP => (0..n.saturating_sub(2) / 2).for_each(|q| emit(Whole::Polygon(&[2 * q, 2 * q + 1, 2 * q + 3, 2 * q + 2], 2 * q + 3))),
        GL_POLYGON => {
            if n >= 3 {
                emit(Whole::Polygon(&(0..n).collect::<Vec<_>>(), 0))
            }
        }
        _ => decompose(mode, n, |p| emit(Whole::Simple(p))),
    }
}

/// The vertices between `glBegin` and `glEnd`.
#[derive(Debug)]
pub struct Assembly {
    pub mode: GLenum,
    pub vertices: Vec<Vertex>,
    /// The block's commands, not yet executed, while it is recorded
    /// ([`super::deferred`]); `vertices` is then empty.
    pub record: Option<Vec<super::immediate::VertexCommand>>,
    /// The lighting state prepared for the block's vertices, from its
    /// first vertex until a `glMaterial` ([`crate::context::Context::material`]).
    pub lighting: Option<super::lighting::Lighting>,
    /// The lit vertices of `vertices` still waiting for their colours,
    /// which are stored before the vertices are drawn or the prepared
    /// lighting changes ([`Self::light_waiting`]).
    pub later: super::transform::LitLater,
}

impl Assembly {
    pub fn new(mode: GLenum) -> Self {
        Assembly { mode, vertices: Vec::new(), record: None, lighting: None, later: Default::default() }
    }

    /// Stores the colours of the vertices waiting for them, lit with the
    /// block's prepared lighting (none wait without it).
    pub fn light_waiting(&mut self, d: &super::derived::Derived) {
        if let Some(lighting) = &self.lighting {
            self.later.flush(&mut self.vertices, d, lighting);
        }
    }

    /// How many leading vertices form complete primitives that no later
    /// vertex can join, so they can be drawn before `glEnd` (bounded memory
    /// for long `glBegin` blocks). Strips, fans, loops and polygons keep
    /// everything until `glEnd`.
    pub fn flushable(&self) -> usize {
        complete_primitive_vertices(self.mode, self.vertices.len())
    }
}

/// Of `n` vertices in a block of `mode`, how many form complete primitives
/// that no later vertex can join: those of the independent-primitive modes
/// up to the last whole one; none for strips, fans, loops and polygons.
pub fn complete_primitive_vertices(mode: GLenum, n: usize) -> usize {
    match mode {
        GL_POINTS => n,
        GL_LINES => n - n % 2,
        GL_TRIANGLES => n - n % 3,
        GL_QUADS => n - n % 4,
        _ => 0,
    }
}
