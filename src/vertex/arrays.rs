//! Vertex arrays (GL 1.5 §2.8): `glArrayElement`, `glDrawArrays`,
//! `glDrawElements` and `glDrawRangeElements` read the enabled client
//! arrays and feed the same path as immediate mode.
//!
//! Takes: byte slices of the enabled arrays (made by the C boundary, which
//! alone touches client pointers) and element indices. Reads: the array
//! state, current attributes for disabled arrays.

use super::assemble::is_primitive_mode;
use super::immediate::Normalize;
use super::derived::Derived;
use super::primitive::{NoChunks, VertexSource, CHUNK_MULTIPLE};
use super::lighting::Lighting;
use super::transform::LitLater;
use super::Vertex;
use crate::context::Context;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::state::arrays::{ArrayKind, ClientArray};
use crate::state::current::CurrentState;
use crate::state::GlResult;

/// Where an enabled array's elements are: client memory (a checked slice
/// from the array's pointer) or a buffer object's data from an offset.
pub enum ArrayBytes<'a> {
    Client(&'a [u8]),
    Buffer(std::sync::Arc<Vec<u8>>, usize),
}

impl ArrayBytes<'_> {
    pub fn bytes(&self) -> &[u8] {
        match self {
            ArrayBytes::Client(b) => b,
            ArrayBytes::Buffer(d, offset) => d.get(*offset..).unwrap_or(&[]),
        }
    }
}

/// The memory of each enabled array.
pub struct ArrayMemory<'a> {
    pub slices: Vec<(ArrayKind, ClientArray, ArrayBytes<'a>)>,
}

impl ArrayMemory<'_> {
    /// Whether the vertex array is among the enabled ones: without it an
    /// array draw draws nothing (§2.8).
    pub fn has_vertices(&self) -> bool {
        self.slices.iter().any(|(k, _, _)| *k == ArrayKind::Vertex)
    }

    /// Owned copies of elements `indices` of every array, packed in that
    /// order (element `k` of the copy is the `k`-th of the `n` that `indices` yields): what a
    /// display list keeps of an array command, since §5.4 has the arrays
    /// dereferenced when the command is compiled. `None` if an index lies
    /// outside an array's memory.
    pub fn gather<I: Iterator<Item = usize>>(&self, n: usize, indices: impl Fn() -> I) -> Option<ArrayMemory<'static>> {
        let mut slices = Vec::with_capacity(self.slices.len());
        for (kind, a, bytes) in &self.slices {
            let (bytes, stride, size) = (bytes.bytes(), a.effective_stride(), a.element_size());
            let mut packed = Vec::new();
            packed.try_reserve_exact(n.checked_mul(size)?).ok()?;
            for i in indices() {
                let start = i.checked_mul(stride)?;
                packed.extend_from_slice(bytes.get(start..start.checked_add(size)?)?);
            }
            let tight = ClientArray { stride: 0, pointer: 0, buffer: 0, ..*a };
            slices.push((*kind, tight, ArrayBytes::Buffer(std::sync::Arc::new(packed), 0)));
        }
        Some(ArrayMemory { slices })
    }
}

/// One enabled array as a draw reads it: its memory and layout resolved
/// once per draw instead of once per element.
#[derive(Clone, Copy)]
struct Fetcher<'a> {
    kind: ArrayKind,
    ty: GLenum,
    components: usize,
    stride: usize,
    element_size: usize,
    bytes: &'a [u8],
}

impl<'a> Fetcher<'a> {
    fn new(kind: ArrayKind, a: &ClientArray, bytes: &'a [u8]) -> Self {
        Fetcher { kind, ty: a.ty, components: a.size.clamp(0, 4) as usize, stride: a.effective_stride(), element_size: a.element_size(), bytes }
    }

    /// The fetchers of every enabled array of `mem`.
    fn of(mem: &'a ArrayMemory) -> impl Iterator<Item = Fetcher<'a>> + 'a {
        mem.slices.iter().map(|(kind, a, bytes)| Fetcher::new(*kind, a, bytes.bytes()))
    }

    /// Element `index`: `size` components, the rest from `fill`. The type
    /// is matched once per element, not per component.
    #[inline]
    fn get(&self, index: usize, normalized: bool, fill: [f32; 4]) -> Option<[f32; 4]> {
        let start = index.checked_mul(self.stride)?;
        let bytes = self.bytes.get(start..start.checked_add(self.element_size)?)?;
        let mut out = fill;
        macro_rules! read {
            ($t:ty) => {{
                const N: usize = std::mem::size_of::<$t>();
                for (o, c) in out.iter_mut().zip(bytes.chunks_exact(N)) {
                    let v = <$t>::from_ne_bytes(c.try_into().unwrap_or([0; N]));
                    *o = if normalized { v.normalize() } else { v as f32 };
                }
            }};
        }
        match self.ty {
            GL_BYTE => read!(i8),
            GL_UNSIGNED_BYTE => read!(u8),
            GL_SHORT => read!(i16),
            GL_UNSIGNED_SHORT => read!(u16),
            GL_INT => read!(i32),
            GL_UNSIGNED_INT => read!(u32),
            GL_FLOAT => read!(f32),
            GL_DOUBLE => read!(f64),
            _ => out[..self.components].fill(0.0),
        }
        Some(out)
    }
}

impl Context {
    /// `gl*Pointer`: the array takes the `GL_ARRAY_BUFFER` bound now, and
    /// `pointer` is an offset into it when one is (§2.9.1).
    pub fn array_pointer(&mut self, kind: ArrayKind, size: i32, ty: GLenum, stride: i32, pointer: usize) -> GlResult {
        let buffer = self.state.buffers.array_binding;
        self.state.arrays.set_pointer(kind, size, ty, stride, pointer, buffer)
    }

    /// `glArrayElement(i)`: inside `glBegin`/`glEnd` adds a vertex; outside,
    /// only the current attributes change.
    pub fn array_element(&mut self, mem: &ArrayMemory, index: usize) -> GlResult {
        if let Some(p) = load_element(&mut self.state.current, Fetcher::of(mem), index) {
            self.vertex(p)?;
        }
        Ok(())
    }

    /// `glDrawArrays`/`glDrawElements`: the vertices of `indices` as one
    /// primitive group of `mode`. Current attributes fed by arrays are left
    /// as the spec says: undefined, here as they were before the call (the
    /// elements are loaded into a copy).
    pub fn draw_indexed(&mut self, mode: GLenum, mem: &ArrayMemory, count: usize, indices: impl Iterator<Item = usize>, may_repeat: bool) -> GlResult {
        if !is_primitive_mode(mode) {
            return Err(GL_INVALID_ENUM);
        }
        if !mem.has_vertices() {
            return Ok(());
        }
        self.validate();
        // Within one draw an element's vertex depends on its index alone
        // (the attributes without arrays stay as they are), so a vertex
        // shared by several primitives is transformed and lit once while
        // it stays in this small direct-mapped cache (when indices can
        // repeat: a range of elements has each once). The primitives then
        // read each chunk's vertices by position (`order`) from a store
        // holding each of them once, so a vertex met again is not copied.
        // The cache holds where a vertex is, not the vertex: in this
        // chunk's store, or in the previous chunk's (kept while the next
        // is made), from which it is copied once into this one's.
        let size = count.next_power_of_two().clamp(1, VERTEX_CACHE);
        let mut cache: Vec<Option<Cached>> = if may_repeat { vec![None; size] } else { Vec::new() };
        let mut cur = self.state.current.clone();
        let fetchers: Vec<Fetcher> = Fetcher::of(mem).collect();
        // The draw changes no lighting state: prepared once. Lit vertices
        // get their colours eight at a time, before their chunk is drawn.
        let lighting = &Lighting::new(&self.state.lighting);
        let mut later = LitLater::default();
        // Where elements can repeat, each vertex is tested against the
        // polygon clip planes once, here, rather than by every triangle
        // that shares it.
        let planes = super::primitive::polygon_clip_planes(&self.state, &self.derived);
        // Adds element i to a chunk (`chunk` numbers it): its vertex to
        // `store` unless the store has it already, and where indices can
        // repeat its position to `order` (else the store is the order).
        // False: it does not load. Built where it is stored, not returned
        // through temporaries: a vertex is a few hundred bytes.
        let mut element = move |derived: &Derived, i: usize, chunk: u32, store: &mut Vec<Vertex>, order: &mut Vec<u32>, previous: &[Vertex], later: &mut LitLater| -> bool {
            if !may_repeat {
                let Some(p) = load_element(&mut cur, fetchers.iter().copied(), i) else { return false };
                later.push_vertex(store, derived, p, &cur, lighting);
                return true;
            }
            if let Some(Some(c)) = cache.get_mut(i % size) {
                if c.index == i && c.chunk == chunk {
                    order.push(c.at);
                    return true;
                }
                if c.index == i && c.chunk.wrapping_add(1) == chunk {
                    if let Some(v) = previous.get(c.at as usize) {
                        (c.chunk, c.at) = (chunk, store.len() as u32);
                        store.push(*v);
                        order.push(c.at);
                        return true;
                    }
                }
            }
            let Some(p) = load_element(&mut cur, fetchers.iter().copied(), i) else { return false };
            later.push_vertex(store, derived, p, &cur, lighting);
            let at = store.len() as u32 - 1;
            let Some(v) = store.last_mut() else { return false };
            v.inside = Some(planes.surely_inside_polygon(v));
            order.push(at);
            if let Some(slot) = cache.get_mut(i % size) {
                *slot = Some(Cached { index: i, chunk, at });
            }
            true
        };
        let mut indices = indices;
        if matches!(mode, GL_POINTS | GL_LINES | GL_TRIANGLES | GL_QUADS) && count > DRAW_CHUNK {
            // Independent primitives, chunk by chunk: the rasterizer draws
            // one chunk's primitives while the next is transformed. (The
            // memory is checked for the largest index, so every element
            // loads; one that did not would end the draw there.)
            let mut more = true;
            let mut chunk = 0u32;
            // The previous chunk's vertices, which this one may copy.
            let mut previous = std::mem::take(&mut self.draw_scratch.previous);
            self.draw_from(
                mode,
                VertexSource::Chunks(|derived: &Derived, store: &mut Vec<Vertex>, order: &mut Vec<u32>| {
                    chunk = chunk.wrapping_add(1);
                    std::mem::swap(store, &mut previous);
                    store.clear();
                    order.clear();
                    for i in indices.by_ref().take(DRAW_CHUNK) {
                        if !element(derived, i, chunk, store, order, &previous, &mut later) {
                            more = false;
                            break;
                        }
                    }
                    later.flush(store, derived, lighting);
                    let produced = more && !store.is_empty();
                    // A cut-short chunk is dropped whole (it may end inside
                    // a primitive).
                    if !more {
                        store.clear();
                        order.clear();
                    }
                    produced
                }),
            );
            self.draw_scratch.keep_previous(previous);
            return Ok(());
        }
        let mut store = std::mem::take(&mut self.draw_scratch.vertices);
        let mut order = std::mem::take(&mut self.draw_scratch.order);
        store.try_reserve_exact(count).map_err(|_| GL_OUT_OF_MEMORY)?;
        if may_repeat {
            order.try_reserve_exact(count).map_err(|_| GL_OUT_OF_MEMORY)?;
        }
        for i in indices {
            // An index past the checked memory: drop the whole draw rather
            // than read outside the client's arrays.
            if !element(&self.derived, i, 0, &mut store, &mut order, &[], &mut later) {
                self.draw_scratch.keep(store, order);
                return Ok(());
            }
        }
        later.flush(&mut store, &self.derived, lighting);
        if may_repeat {
            self.draw_from(mode, VertexSource::<NoChunks>::Ordered(&store, &order));
        } else {
            self.draw(mode, &store);
        }
        self.draw_scratch.keep(store, order);
        Ok(())
    }
}

/// A vertex in `draw_indexed`'s cache: element `index`'s is at position
/// `at` in the store of chunk `chunk` (the last chunk that used it).
#[derive(Clone, Copy)]
struct Cached {
    index: usize,
    chunk: u32,
    at: u32,
}

/// Vertices per chunk of a large array draw of independent primitives
/// (a multiple of [`CHUNK_MULTIPLE`]).
pub(crate) const DRAW_CHUNK: usize = 341 * CHUNK_MULTIPLE;

/// Sets the current attributes `cur` from element `index` of every enabled
/// array (what `glArrayElement` does before its `glVertex`, §2.8).
/// Returns the vertex position if the vertex array is enabled.
fn load_element<'a>(cur: &mut CurrentState, arrays: impl Iterator<Item = Fetcher<'a>>, index: usize) -> Option<[f32; 4]> {
    let mut position = None;
    for f in arrays {
        let fetch = |normalized: bool, fill: [f32; 4]| f.get(index, normalized, fill);
        match f.kind {
            ArrayKind::Vertex => position = fetch(false, [0.0, 0.0, 0.0, 1.0]),
            ArrayKind::Color => {
                if let Some(c) = fetch(true, [0.0, 0.0, 0.0, 1.0]) {
                    cur.color = c;
                }
            }
            ArrayKind::SecondaryColor => {
                if let Some(c) = fetch(true, [0.0, 0.0, 0.0, 1.0]) {
                    cur.secondary_color = [c[0], c[1], c[2], 1.0];
                }
            }
            ArrayKind::Normal => {
                if let Some(n) = fetch(true, [0.0; 4]) {
                    cur.normal = [n[0], n[1], n[2]];
                }
            }
            ArrayKind::FogCoord => {
                if let Some(f) = fetch(false, [0.0; 4]) {
                    cur.fog_coord = f[0];
                }
            }
            ArrayKind::Index => {
                if let Some(i) = fetch(false, [0.0; 4]) {
                    cur.index = i[0];
                }
            }
            ArrayKind::EdgeFlag => {
                if let Some(f) = fetch(false, [0.0; 4]) {
                    cur.edge_flag = f[0] != 0.0;
                }
            }
            ArrayKind::TexCoord(u) => {
                if let Some(t) = fetch(false, [0.0, 0.0, 0.0, 1.0]) {
                    cur.tex_coords[u] = t;
                }
            }
        }
    }
    position
}

/// The most entries of [`Context::draw_indexed`]'s vertex cache.
const VERTEX_CACHE: usize = 1024;

/// One format of `glInterleavedArrays` (GL 1.5 table 2.5): component
/// counts (0: array off) and byte offsets of texture coordinates, colour,
/// normal and vertex, the colour type, and the packed stride.
struct Interleaved {
    st: i32,
    sc: i32,
    tc: GLenum,
    normal: bool,
    sv: i32,
    pc: usize,
    pn: usize,
    pv: usize,
    s: usize,
}

fn interleaved(format: GLenum) -> Option<Interleaved> {
    const F: usize = 4;
    const C: usize = 4; // four unsigned bytes, a multiple of a float's size
    let l = |st, sc, tc, normal, sv, pc, pn, pv, s| Interleaved { st, sc, tc, normal, sv, pc, pn, pv, s };
    Some(match format {
        GL_V2F => l(0, 0, 0, false, 2, 0, 0, 0, 2 * F),
        GL_V3F => l(0, 0, 0, false, 3, 0, 0, 0, 3 * F),
        GL_C4UB_V2F => l(0, 4, GL_UNSIGNED_BYTE, false, 2, 0, 0, C, C + 2 * F),
        GL_C4UB_V3F => l(0, 4, GL_UNSIGNED_BYTE, false, 3, 0, 0, C, C + 3 * F),
        GL_C3F_V3F => l(0, 3, GL_FLOAT, false, 3, 0, 0, 3 * F, 6 * F),
        GL_N3F_V3F => l(0, 0, 0, true, 3, 0, 0, 3 * F, 6 * F),
        GL_C4F_N3F_V3F => l(0, 4, GL_FLOAT, true, 3, 0, 4 * F, 7 * F, 10 * F),
        GL_T2F_V3F => l(2, 0, 0, false, 3, 0, 0, 2 * F, 5 * F),
        GL_T4F_V4F => l(4, 0, 0, false, 4, 0, 0, 4 * F, 8 * F),
        GL_T2F_C4UB_V3F => l(2, 4, GL_UNSIGNED_BYTE, false, 3, 2 * F, 0, C + 2 * F, C + 5 * F),
        GL_T2F_C3F_V3F => l(2, 3, GL_FLOAT, false, 3, 2 * F, 0, 5 * F, 8 * F),
        GL_T2F_N3F_V3F => l(2, 0, 0, true, 3, 0, 2 * F, 5 * F, 8 * F),
        GL_T2F_C4F_N3F_V3F => l(2, 4, GL_FLOAT, true, 3, 2 * F, 6 * F, 9 * F, 12 * F),
        GL_T4F_C4F_N3F_V4F => l(4, 4, GL_FLOAT, true, 4, 4 * F, 8 * F, 11 * F, 15 * F),
        _ => return None,
    })
}

impl Context {
    /// `glInterleavedArrays(format, stride, pointer)` (§2.8): enables and
    /// points the arrays the format has (texture coordinates on the client
    /// active unit), disables the others.
    pub fn interleaved_arrays(&mut self, format: GLenum, stride: i32, pointer: usize) -> GlResult {
        let f = interleaved(format).ok_or(GL_INVALID_ENUM)?;
        if stride < 0 {
            return Err(GL_INVALID_VALUE);
        }
        let stride = if stride == 0 { f.s as i32 } else { stride };
        let unit = self.state.arrays.client_active_texture;
        for kind in [ArrayKind::EdgeFlag, ArrayKind::Index, ArrayKind::SecondaryColor, ArrayKind::FogCoord] {
            self.state.arrays.array_mut(kind).enabled = false;
        }
        let set = |c: &mut Context, kind: ArrayKind, on: bool, size: i32, ty: GLenum, offset: usize| -> GlResult {
            c.state.arrays.array_mut(kind).enabled = on;
            if on {
                c.array_pointer(kind, size, ty, stride, pointer + offset)?;
            }
            Ok(())
        };
        set(self, ArrayKind::TexCoord(unit), f.st > 0, f.st.max(1), GL_FLOAT, 0)?;
        set(self, ArrayKind::Color, f.sc > 0, f.sc.max(3), if f.sc > 0 { f.tc } else { GL_FLOAT }, f.pc)?;
        set(self, ArrayKind::Normal, f.normal, 3, GL_FLOAT, f.pn)?;
        set(self, ArrayKind::Vertex, true, f.sv, GL_FLOAT, f.pv)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fetch(a: &ClientArray, mem: &[u8], index: usize, normalized: bool, fill: [f32; 4]) -> Option<[f32; 4]> {
        Fetcher::new(ArrayKind::Vertex, a, mem).get(index, normalized, fill)
    }

    /// Every component type, size 1 to 4, packed and with a stride: each
    /// component read from its own bytes, converted as the type says
    /// (normalised or not), the rest from the fill.
    #[test]
    fn fetch_reads_every_type_size_and_stride_component_by_component() {
        let types: [(GLenum, usize); 8] = [(GL_BYTE, 1), (GL_UNSIGNED_BYTE, 1), (GL_SHORT, 2), (GL_UNSIGNED_SHORT, 2), (GL_INT, 4), (GL_UNSIGNED_INT, 4), (GL_FLOAT, 4), (GL_DOUBLE, 8)];
        // The expected value of one component, straight from the spec's
        // conversions (table 2.9 for normalised components).
        let expect = |ty: GLenum, b: &[u8], normalized: bool| -> f32 {
            let u = |n: usize| b[..n].iter().rev().fold(0u64, |acc, &x| (acc << 8) | x as u64);
            let (v, max): (f64, f64) = match ty {
                GL_BYTE => (b[0] as i8 as f64, 255.0),
                GL_UNSIGNED_BYTE => (b[0] as f64, 255.0),
                GL_SHORT => (u(2) as u16 as i16 as f64, 65535.0),
                GL_UNSIGNED_SHORT => (u(2) as f64, 65535.0),
                GL_INT => (u(4) as u32 as i32 as f64, 4294967295.0),
                GL_UNSIGNED_INT => (u(4) as f64, 4294967295.0),
                GL_FLOAT => return f32::from_bits(u(4) as u32),
                _ => return f64::from_bits(u(8)) as f32,
            };
            let signed = matches!(ty, GL_BYTE | GL_SHORT | GL_INT);
            match (normalized, signed) {
                (false, _) => v as f32,
                (true, false) => (v / max) as f32,
                (true, true) => ((2.0 * v + 1.0) / max) as f32,
            }
        };
        let mem: Vec<u8> = (0..512u32).map(|i| (i.wrapping_mul(97) ^ 0x5A) as u8).collect();
        let fill = [9.0, 8.0, 7.0, 6.0];
        for (ty, ts) in types {
            for size in 1..=4i32 {
                for stride in [0, 40] {
                    for normalized in [false, true] {
                        let a = ClientArray { enabled: true, size, ty, stride, pointer: 0, buffer: 0 };
                        let step = if stride == 0 { size as usize * ts } else { stride as usize };
                        for index in 0..5 {
                            let got = fetch(&a, &mem, index, normalized, fill).expect("inside the memory");
                            for c in 0..4 {
                                let want = if c < size as usize { expect(ty, &mem[index * step + c * ts..], normalized) } else { fill[c] };
                                assert_eq!(got[c].to_bits(), want.to_bits(), "type {ty:#x} size {size} stride {stride} index {index} component {c}");
                            }
                        }
                        // An element reaching past the memory is not read.
                        assert_eq!(fetch(&a, &mem[..step + size as usize * ts - 1], 1, normalized, fill), None);
                    }
                }
            }
        }
    }
}
