//! Client vertex arrays (GL 1.5 §2.8, table 6.6–6.7): where `glDrawArrays`
//! and friends read attributes from. Pointers are kept as addresses; the C
//! boundary turns them into checked slices at draw time.

use super::GlResult;
use super::transform::MAX_TEXTURE_UNITS;
use crate::ffi::enums::*;
use crate::ffi::ext_enums::*;
use crate::ffi::types::GLenum;

/// Which attribute an array feeds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArrayKind {
    Vertex,
    Color,
    SecondaryColor,
    Normal,
    FogCoord,
    EdgeFlag,
    Index,
    TexCoord(usize),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClientArray {
    pub enabled: bool,
    pub size: i32,
    pub ty: GLenum,
    /// As given; 0 means tightly packed.
    pub stride: i32,
    /// An address in client memory, or an offset into `buffer`.
    pub pointer: usize,
    /// The `GL_ARRAY_BUFFER` bound when the pointer was given (0: none).
    pub buffer: u32,
}

impl ClientArray {
    fn new(size: i32, ty: GLenum) -> Self {
        ClientArray { enabled: false, size, ty, stride: 0, pointer: 0, buffer: 0 }
    }

    /// Bytes of one element.
    pub fn element_size(&self) -> usize {
        self.size as usize * type_size(self.ty)
    }

    /// Bytes from one element to the next (§2.8).
    pub fn effective_stride(&self) -> usize {
        if self.stride == 0 {
            self.element_size()
        } else {
            self.stride as usize
        }
    }

    /// Bytes read for elements `0..=max_index`, or `None` on overflow.
    pub fn extent(&self, max_index: usize) -> Option<usize> {
        max_index.checked_mul(self.effective_stride())?.checked_add(self.element_size())
    }
}

/// Size in bytes of a GL scalar type (table 2.2).
pub fn type_size(ty: GLenum) -> usize {
    match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT => 2,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT => 4,
        GL_DOUBLE => 8,
        _ => 0,
    }
}

#[derive(Clone, Debug)]
pub struct ArrayState {
    pub vertex: ClientArray,
    pub color: ClientArray,
    pub secondary_color: ClientArray,
    pub normal: ClientArray,
    pub fog_coord: ClientArray,
    pub edge_flag: ClientArray,
    /// `glIndexPointer`: read into the current index, which RGBA
    /// rendering does not use.
    pub index: ClientArray,
    pub tex_coord: [ClientArray; MAX_TEXTURE_UNITS],
    pub client_active_texture: usize,
}

impl Default for ArrayState {
    fn default() -> Self {
        ArrayState {
            vertex: ClientArray::new(4, GL_FLOAT),
            color: ClientArray::new(4, GL_FLOAT),
            secondary_color: ClientArray::new(3, GL_FLOAT),
            normal: ClientArray::new(3, GL_FLOAT),
            fog_coord: ClientArray::new(1, GL_FLOAT),
            edge_flag: ClientArray::new(1, GL_UNSIGNED_BYTE),
            index: ClientArray::new(1, GL_FLOAT),
            tex_coord: [ClientArray::new(4, GL_FLOAT); MAX_TEXTURE_UNITS],
            client_active_texture: 0,
        }
    }
}

impl ArrayState {
    pub fn array(&self, kind: ArrayKind) -> &ClientArray {
        match kind {
            ArrayKind::Vertex => &self.vertex,
            ArrayKind::Color => &self.color,
            ArrayKind::SecondaryColor => &self.secondary_color,
            ArrayKind::Normal => &self.normal,
            ArrayKind::FogCoord => &self.fog_coord,
            ArrayKind::EdgeFlag => &self.edge_flag,
            ArrayKind::Index => &self.index,
            ArrayKind::TexCoord(u) => &self.tex_coord[u],
        }
    }

    pub fn array_mut(&mut self, kind: ArrayKind) -> &mut ClientArray {
        match kind {
            ArrayKind::Vertex => &mut self.vertex,
            ArrayKind::Color => &mut self.color,
            ArrayKind::SecondaryColor => &mut self.secondary_color,
            ArrayKind::Normal => &mut self.normal,
            ArrayKind::FogCoord => &mut self.fog_coord,
            ArrayKind::EdgeFlag => &mut self.edge_flag,
            ArrayKind::Index => &mut self.index,
            ArrayKind::TexCoord(u) => &mut self.tex_coord[u],
        }
    }

    /// Every array, for draw-time slicing.
    pub fn all_kinds(&self) -> impl Iterator<Item = ArrayKind> {
        [
            ArrayKind::Vertex,
            ArrayKind::Color,
            ArrayKind::SecondaryColor,
            ArrayKind::Normal,
            ArrayKind::FogCoord,
            ArrayKind::EdgeFlag,
            ArrayKind::Index,
        ]
        .into_iter()
        .chain((0..MAX_TEXTURE_UNITS).map(ArrayKind::TexCoord))
    }

    /// `gl*Pointer`: checks size, type and stride against the table of §2.8.
    pub fn set_pointer(&mut self, kind: ArrayKind, size: i32, ty: GLenum, stride: i32, pointer: usize, buffer: u32) -> GlResult {
        let (sizes, types): (&[i32], &[GLenum]) = match kind {
            ArrayKind::Vertex => (&[2, 3, 4], &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            ArrayKind::Normal => (&[3], &[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            ArrayKind::Color => (&[3, 4], &ALL_COLOR_TYPES),
            ArrayKind::SecondaryColor => (&[3], &ALL_COLOR_TYPES),
            ArrayKind::FogCoord => (&[1], &[GL_FLOAT, GL_DOUBLE]),
            ArrayKind::EdgeFlag => (&[1], &[GL_UNSIGNED_BYTE]),
            ArrayKind::Index => (&[1], &[GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            ArrayKind::TexCoord(_) => (&[1, 2, 3, 4], &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
        };
        if !sizes.contains(&size) || stride < 0 {
            return Err(GL_INVALID_VALUE);
        }
        if !types.contains(&ty) {
            return Err(GL_INVALID_ENUM);
        }
        let a = self.array_mut(kind);
        a.size = size;
        a.ty = ty;
        a.stride = stride;
        a.pointer = pointer;
        a.buffer = buffer;
        Ok(())
    }

    /// The array a `glEnableClientState` capability names.
    pub fn kind_of_cap(&self, cap: GLenum) -> Option<ArrayKind> {
        Some(match cap {
            GL_VERTEX_ARRAY => ArrayKind::Vertex,
            GL_COLOR_ARRAY => ArrayKind::Color,
            GL_SECONDARY_COLOR_ARRAY => ArrayKind::SecondaryColor,
            GL_NORMAL_ARRAY => ArrayKind::Normal,
            GL_FOG_COORD_ARRAY => ArrayKind::FogCoord,
            GL_EDGE_FLAG_ARRAY => ArrayKind::EdgeFlag,
            GL_INDEX_ARRAY => ArrayKind::Index,
            GL_TEXTURE_COORD_ARRAY => ArrayKind::TexCoord(self.client_active_texture),
            _ => return None,
        })
    }
}

const ALL_COLOR_TYPES: [GLenum; 8] = [
    GL_BYTE,
    GL_UNSIGNED_BYTE,
    GL_SHORT,
    GL_UNSIGNED_SHORT,
    GL_INT,
    GL_UNSIGNED_INT,
    GL_FLOAT,
    GL_DOUBLE,
];
