//! `glGetBooleanv`, `glGetIntegerv`, `glGetFloatv` and `glGetDoublev`
//! (GL 1.5 §6.1.1–6.1.2, state tables 6.5–6.47).
//!
//! Takes: a `pname`. Hands on: a [`Value`], the state's own values tagged
//! with their kind, which the C shims convert to the type of the entry point
//! by the rules of §6.1.2 ([`Value::to_booleans`], [`Value::to_integers`],
//! [`Value::to_floats`], [`Value::to_doubles`]). Reads: every group of
//! [`crate::state::State`], the framebuffer's bit depths, and the
//! implementation limits defined here. Unknown names are `GL_INVALID_ENUM`.
//!
//! Each state group answers in its own function (`transform_value`,
//! `current_value`, ...); a new group adds one function and one line in
//! [`Context::get`].

use crate::context::Context;
use crate::ffi::enums::*;
use crate::ffi::ext_enums::*;
use crate::ffi::types::*;
use crate::pixels::read::snorm;
use crate::state::arrays::ClientArray;
use crate::state::rasterization::ALIASED_SIZE_RANGE;
use crate::state::transform::{
    MatrixStack, MAX_MODELVIEW_STACK_DEPTH, MAX_PROJECTION_STACK_DEPTH, MAX_TEXTURE_STACK_DEPTH,
    MAX_TEXTURE_UNITS, MAX_VIEWPORT_DIM,
};
use crate::state::GlResult;

/// `GL_BLEND_EQUATION_ALPHA` (`EXT_blend_equation_separate`, core in 2.0).
const GL_BLEND_EQUATION_ALPHA: GLenum = 0x883D;

/// Implementation limits (table 6.46–6.47) that no state module owns yet.
/// The stages that implement the feature must keep to these values.
pub mod limits {
    pub const MAX_LIGHTS: i32 = 8;
    pub const MAX_CLIP_PLANES: i32 = 6;
    pub use crate::texture::object::{MAX_3D_TEXTURE_SIZE, MAX_CUBE_MAP_TEXTURE_SIZE, MAX_TEXTURE_SIZE};
    pub const MAX_LIST_NESTING: i32 = crate::state::lists::MAX_LIST_NESTING as i32;
    pub const MAX_ATTRIB_STACK_DEPTH: i32 = 16;
    pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: i32 = 16;
    pub const MAX_NAME_STACK_DEPTH: i32 = 64;
    pub const MAX_EVAL_ORDER: i32 = 30;
    pub const MAX_PIXEL_MAP_TABLE: i32 = 256;
    /// `GL_MAX_ELEMENTS_VERTICES`/`_INDICES`: only a recommendation (§2.8);
    /// `glDrawRangeElements` takes any count.
    pub const MAX_ELEMENTS_VERTICES: i32 = 65536;
    pub const MAX_ELEMENTS_INDICES: i32 = 65536;
    /// Bits of subpixel precision in window coordinates (the raster stage's snap).
    pub const SUBPIXEL_BITS: i32 = 8;
    /// Antialiased points and lines are sized like aliased ones for now:
    /// whole pixels within the aliased range.
    pub const SMOOTH_SIZE_GRANULARITY: f32 = 1.0;
}

/// The most values one `pname` has (a 4×4 matrix).
pub const MAX_VALUES: usize = 16;

/// How a value converts between the four `glGet` types (§6.1.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `GL_TRUE` is 1, `GL_FALSE` is 0.
    Boolean,
    /// An integer, a bit mask or an enumerant.
    Integer,
    /// A floating-point value; integer queries round it to the nearest integer.
    Float,
    /// An RGBA colour component, a normal coordinate, a depth range or the
    /// depth clear value: integer queries map [-1, 1] linearly onto the
    /// whole `GLint` range (table 4.7, `INT` row) instead of rounding.
    Normalized,
}

/// The values of one `pname`: up to [`MAX_VALUES`] numbers of one [`Kind`].
///
/// Integers are held exactly (every `GLint` and `GLuint` is an `f64`); bit
/// masks are held as unsigned values and read back as `GLint` by their bit
/// pattern (an all-ones mask is -1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Value {
    kind: Kind,
    len: usize,
    data: [f64; MAX_VALUES],
}

impl Value {
    /// At most [`MAX_VALUES`] of `values` are kept.
    pub fn new(kind: Kind, values: &[f64]) -> Value {
        let len = values.len().min(MAX_VALUES);
        let mut data = [0.0; MAX_VALUES];
        data[..len].copy_from_slice(&values[..len]);
        Value { kind, len, data }
    }

    fn from_iter(kind: Kind, values: impl IntoIterator<Item = f64>) -> Value {
        let mut v = Value { kind, len: 0, data: [0.0; MAX_VALUES] };
        for x in values.into_iter().take(MAX_VALUES) {
            v.data[v.len] = x;
            v.len += 1;
        }
        v
    }

    pub fn boolean(b: bool) -> Value {
        Value::booleans(&[b])
    }

    pub fn booleans(b: &[bool]) -> Value {
        Value::from_iter(Kind::Boolean, b.iter().map(|&b| b as u8 as f64))
    }

    pub fn int(i: i64) -> Value {
        Value::ints(&[i])
    }

    pub fn ints(i: &[i64]) -> Value {
        Value::from_iter(Kind::Integer, i.iter().map(|&i| i as f64))
    }

    /// An enumerant (returned as its integer value).
    pub fn enumerant(e: GLenum) -> Value {
        Value::int(e as i64)
    }

    /// A bit mask, held as the unsigned value.
    pub fn mask(m: u32) -> Value {
        Value::int(m as i64)
    }

    pub fn float(f: f64) -> Value {
        Value::floats(&[f])
    }

    pub fn floats(f: &[f64]) -> Value {
        Value::new(Kind::Float, f)
    }

    pub fn floats32(f: &[f32]) -> Value {
        Value::from_iter(Kind::Float, f.iter().map(|&f| f as f64))
    }

    pub fn normalized(f: &[f64]) -> Value {
        Value::new(Kind::Normalized, f)
    }

    pub fn normalized32(f: &[f32]) -> Value {
        Value::from_iter(Kind::Normalized, f.iter().map(|&f| f as f64))
    }

    pub fn kind(&self) -> Kind {
        self.kind
    }

    /// How many values the `pname` has: what the entry point writes.
    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The values as held.
    pub fn values(&self) -> &[f64] {
        &self.data[..self.len]
    }

    /// `glGetBooleanv`: a number is `GL_FALSE` if and only if it is zero (§6.1.2).
    pub fn to_booleans(&self) -> Vec<GLboolean> {
        self.values().iter().map(|&v| if v != 0.0 { GL_TRUE } else { GL_FALSE }).collect()
    }

    /// `glGetIntegerv` (§6.1.2): booleans are 1 or 0; floats round to the
    /// nearest integer (saturating, NaN is 0); normalized values use the
    /// `INT` row of table 4.7; integers pass through, masks by bit pattern.
    pub fn to_integers(&self) -> Vec<GLint> {
        self.values()
            .iter()
            .map(|&v| match self.kind {
                Kind::Boolean | Kind::Integer => v as i64 as i32,
                Kind::Float => v.round() as i32,
                Kind::Normalized => snorm(v, 32) as i32,
            })
            .collect()
    }

    /// `glGetFloatv`: booleans are 1.0 or 0.0; integers convert to float.
    pub fn to_floats(&self) -> Vec<GLfloat> {
        self.values().iter().map(|&v| v as f32).collect()
    }

    /// `glGetDoublev`: as [`to_floats`](Self::to_floats), at double precision.
    pub fn to_doubles(&self) -> Vec<GLdouble> {
        self.values().to_vec()
    }
}

fn matrix(stack: &MatrixStack, transpose: bool) -> Value {
    let m = if transpose { stack.top().transpose() } else { *stack.top() };
    Value::floats32(&m.to_cols_array())
}

fn array_value(a: &ClientArray, what: ArrayField) -> Value {
    match what {
        ArrayField::Size => Value::int(a.size as i64),
        ArrayField::Type => Value::enumerant(a.ty),
        ArrayField::Stride => Value::int(a.stride as i64),
    }
}

#[derive(Clone, Copy)]
enum ArrayField {
    Size,
    Type,
    Stride,
}

impl Context {
    /// The value of `pname`, for the four `glGet*v` entry points (§6.1.2).
    pub fn get(&self, pname: GLenum) -> GlResult<Value> {
        self.transform_value(pname)
            .or_else(|| self.current_value(pname))
            .or_else(|| self.rasterization_value(pname))
            .or_else(|| self.per_fragment_value(pname))
            .or_else(|| self.fog_value(pname))
            .or_else(|| self.lighting_value(pname))
            .or_else(|| {
                let r = &self.state.current.raster;
                Some(match pname {
                    GL_CURRENT_RASTER_POSITION => Value::floats(&[r.window[0], r.window[1], r.window[2], r.clip_w]),
                    GL_CURRENT_RASTER_POSITION_VALID => Value::boolean(r.valid),
                    GL_CURRENT_RASTER_COLOR => Value::normalized32(&r.color),
                    GL_CURRENT_RASTER_TEXTURE_COORDS => Value::floats32(&r.tex_coords[self.state.transform.active_texture]),
                    GL_CURRENT_RASTER_DISTANCE => Value::floats32(&[r.distance]),
                    GL_ZOOM_X => Value::floats32(&[self.state.rasterization.pixel_zoom[0]]),
                    GL_ZOOM_Y => Value::floats32(&[self.state.rasterization.pixel_zoom[1]]),
                    _ => {
                        let t = &self.state.pixel_transfer;
                        if let Some(n) = t.map_size(pname) {
                            return Some(Value::int(n as i64));
                        }
                        return match t.get(pname)? {
                            (v, true) if matches!(pname, GL_MAP_COLOR | GL_MAP_STENCIL) => Some(Value::boolean(v != 0.0)),
                            (v, true) => Some(Value::int(v as i64)),
                            (v, false) => Some(Value::floats(&[v])),
                        };
                    }
                })
            })
            .or_else(|| match pname {
                GL_ATTRIB_STACK_DEPTH => Some(Value::int(self.state.attrib.server.len() as i64)),
                GL_LIST_BASE => Some(Value::int(self.state.lists.base as i64)),
                GL_LIST_INDEX => Some(Value::int(self.state.lists.compiling.as_ref().map_or(0, |c| c.name as i64))),
                GL_LIST_MODE => Some(Value::int(self.state.lists.compiling.as_ref().map_or(0, |c| c.mode as i64))),
                GL_ARRAY_BUFFER_BINDING => Some(Value::int(self.state.buffers.array_binding as i64)),
                GL_ELEMENT_ARRAY_BUFFER_BINDING => Some(Value::int(self.state.buffers.element_binding as i64)),
                GL_VERTEX_ARRAY_BUFFER_BINDING => Some(Value::int(self.state.arrays.vertex.buffer as i64)),
                GL_COLOR_ARRAY_BUFFER_BINDING => Some(Value::int(self.state.arrays.color.buffer as i64)),
                GL_NORMAL_ARRAY_BUFFER_BINDING => Some(Value::int(self.state.arrays.normal.buffer as i64)),
                GL_INDEX_ARRAY_BUFFER_BINDING => Some(Value::int(self.state.arrays.index.buffer as i64)),
                GL_EDGE_FLAG_ARRAY_BUFFER_BINDING => Some(Value::int(self.state.arrays.edge_flag.buffer as i64)),
                GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING => Some(Value::int(self.state.arrays.secondary_color.buffer as i64)),
                GL_FOG_COORD_ARRAY_BUFFER_BINDING => Some(Value::int(self.state.arrays.fog_coord.buffer as i64)),
                GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING => {
                    let a = &self.state.arrays;
                    Some(Value::int(a.tex_coord[a.client_active_texture].buffer as i64))
                }
                GL_CLIENT_ATTRIB_STACK_DEPTH => Some(Value::int(self.state.attrib.client.len() as i64)),
                _ => None,
            })
            .or_else(|| self.eval_value(pname))
            .or_else(|| self.render_mode_value(pname))
            .or_else(|| self.array_value(pname))
            .or_else(|| self.texture_value(pname))
            .or_else(|| self.framebuffer_value(pname))
            .or_else(|| self.limit_value(pname))
            .or_else(|| self.state.pixel_store.get(pname).map(|v| Value::int(v as i64)))
            .or_else(|| self.state.hints.get(pname).map(Value::enumerant))
            .or_else(|| self.state.is_enabled(pname).ok().map(Value::boolean))
            .ok_or(GL_INVALID_ENUM)
    }

    /// Table 6.34: the evaluator grids (the enables answer through
    /// `glIsEnabled`, the maps through `glGetMap`).
    fn eval_value(&self, pname: GLenum) -> Option<Value> {
        let e = &self.state.eval;
        Some(match pname {
            GL_MAP1_GRID_DOMAIN => Value::floats(&e.grid1.domain[..2]),
            GL_MAP1_GRID_SEGMENTS => Value::int(e.grid1.segments[0] as i64),
            GL_MAP2_GRID_DOMAIN => Value::floats(&e.grid2.domain),
            GL_MAP2_GRID_SEGMENTS => Value::ints(&e.grid2.segments.map(i64::from)),
            _ => return None,
        })
    }

    /// Table 6.35: render mode, selection and feedback.
    fn render_mode_value(&self, pname: GLenum) -> Option<Value> {
        let s = &self.state.select;
        Some(match pname {
            GL_RENDER_MODE => Value::enumerant(s.mode),
            GL_NAME_STACK_DEPTH => Value::int(s.select.names.len() as i64),
            GL_SELECTION_BUFFER_SIZE => Value::int(s.select.output.size as i64),
            GL_FEEDBACK_BUFFER_SIZE => Value::int(s.feedback.output.size as i64),
            GL_FEEDBACK_BUFFER_TYPE => Value::enumerant(s.feedback.ty),
            _ => return None,
        })
    }

    /// Table 6.8–6.9: matrices, stacks, viewport, depth range.
    fn transform_value(&self, pname: GLenum) -> Option<Value> {
        let t = &self.state.transform;
        let unit = t.active_texture;
        Some(match pname {
            GL_MATRIX_MODE => Value::enumerant(t.matrix_mode),
            GL_MODELVIEW_MATRIX => matrix(&t.modelview, false),
            GL_PROJECTION_MATRIX => matrix(&t.projection, false),
            GL_TEXTURE_MATRIX => matrix(&t.texture[unit], false),
            GL_TRANSPOSE_MODELVIEW_MATRIX => matrix(&t.modelview, true),
            GL_TRANSPOSE_PROJECTION_MATRIX => matrix(&t.projection, true),
            GL_TRANSPOSE_TEXTURE_MATRIX => matrix(&t.texture[unit], true),
            GL_MODELVIEW_STACK_DEPTH => Value::int(t.modelview.depth() as i64),
            GL_PROJECTION_STACK_DEPTH => Value::int(t.projection.depth() as i64),
            GL_TEXTURE_STACK_DEPTH => Value::int(t.texture[unit].depth() as i64),
            GL_MAX_MODELVIEW_STACK_DEPTH => Value::int(MAX_MODELVIEW_STACK_DEPTH as i64),
            GL_MAX_PROJECTION_STACK_DEPTH => Value::int(MAX_PROJECTION_STACK_DEPTH as i64),
            GL_MAX_TEXTURE_STACK_DEPTH => Value::int(MAX_TEXTURE_STACK_DEPTH as i64),
            GL_VIEWPORT => {
                let v = t.viewport;
                Value::ints(&[v.x as i64, v.y as i64, v.width as i64, v.height as i64])
            }
            GL_DEPTH_RANGE => Value::normalized(&t.depth_range),
            GL_MAX_VIEWPORT_DIMS => Value::ints(&[MAX_VIEWPORT_DIM as i64; 2]),
            GL_ACTIVE_TEXTURE => Value::enumerant(GL_TEXTURE0 + unit as GLenum),
            _ => return None,
        })
    }

    /// Table 6.5: current vertex attributes.
    fn current_value(&self, pname: GLenum) -> Option<Value> {
        let c = &self.state.current;
        Some(match pname {
            GL_CURRENT_COLOR => Value::normalized32(&c.color),
            GL_CURRENT_SECONDARY_COLOR => Value::normalized32(&c.secondary_color),
            GL_CURRENT_NORMAL => Value::normalized32(&c.normal),
            GL_CURRENT_TEXTURE_COORDS => Value::floats32(&c.tex_coords[self.state.transform.active_texture]),
            GL_CURRENT_FOG_COORD => Value::floats32(&[c.fog_coord]),
            GL_EDGE_FLAG => Value::boolean(c.edge_flag),
            GL_CURRENT_INDEX => Value::floats32(&[c.index]),
            _ => return None,
        })
    }

    /// Tables 6.12–6.14: points, lines, polygons, shading.
    fn rasterization_value(&self, pname: GLenum) -> Option<Value> {
        let r = &self.state.rasterization;
        Some(match pname {
            GL_POINT_SIZE => Value::floats32(&[r.point_size]),
            GL_POINT_SIZE_MIN => Value::floats32(&[r.point_size_min]),
            GL_POINT_SIZE_MAX => Value::floats32(&[r.point_size_max]),
            GL_POINT_FADE_THRESHOLD_SIZE => Value::floats32(&[r.point_fade_threshold]),
            GL_POINT_DISTANCE_ATTENUATION => Value::floats32(&r.point_distance_attenuation),
            GL_SAMPLE_COVERAGE_VALUE => Value::floats32(&[r.multisample.coverage_value]),
            GL_SAMPLE_COVERAGE_INVERT => Value::boolean(r.multisample.coverage_invert),
            GL_POLYGON_OFFSET_FACTOR => Value::floats32(&[r.polygon_offset[0]]),
            GL_LINE_STIPPLE_PATTERN => Value::int(r.line_stipple_pattern as i64),
            GL_LINE_STIPPLE_REPEAT => Value::int(r.line_stipple_factor as i64),
            GL_POLYGON_OFFSET_UNITS => Value::floats32(&[r.polygon_offset[1]]),
            GL_LINE_WIDTH => Value::floats32(&[r.line_width]),
            GL_POINT_SIZE_RANGE | GL_LINE_WIDTH_RANGE | GL_ALIASED_POINT_SIZE_RANGE
            | GL_ALIASED_LINE_WIDTH_RANGE => Value::floats32(&ALIASED_SIZE_RANGE),
            GL_POINT_SIZE_GRANULARITY | GL_LINE_WIDTH_GRANULARITY => {
                Value::floats32(&[limits::SMOOTH_SIZE_GRANULARITY])
            }
            GL_CULL_FACE_MODE => Value::enumerant(r.cull_face_mode),
            GL_FRONT_FACE => Value::enumerant(r.front_face),
            GL_POLYGON_MODE => Value::ints(&r.polygon_mode.map(|m| m as i64)),
            GL_SHADE_MODEL => Value::enumerant(r.shade_model),
            _ => return None,
        })
    }

    /// Tables 6.19–6.22: per-fragment operations and framebuffer control.
    fn per_fragment_value(&self, pname: GLenum) -> Option<Value> {
        let f = &self.state.per_fragment;
        let s = &f.stencil;
        let b = &f.blend_state;
        Some(match pname {
            GL_SCISSOR_BOX => {
                let r = f.scissor;
                Value::ints(&[r.x as i64, r.y as i64, r.width as i64, r.height as i64])
            }
            GL_ALPHA_TEST_FUNC => Value::enumerant(f.alpha_func),
            GL_ALPHA_TEST_REF => Value::normalized32(&[f.alpha_ref]),
            GL_STENCIL_FUNC => Value::enumerant(s.func),
            GL_STENCIL_REF => Value::int(s.reference as i64),
            GL_STENCIL_VALUE_MASK => Value::mask(s.value_mask),
            GL_STENCIL_FAIL => Value::enumerant(s.fail),
            GL_STENCIL_PASS_DEPTH_FAIL => Value::enumerant(s.depth_fail),
            GL_STENCIL_PASS_DEPTH_PASS => Value::enumerant(s.depth_pass),
            GL_STENCIL_WRITEMASK => Value::mask(s.write_mask),
            GL_STENCIL_CLEAR_VALUE => Value::int(f.clear_stencil as i64),
            GL_DEPTH_FUNC => Value::enumerant(f.depth_func),
            GL_DEPTH_WRITEMASK => Value::boolean(f.depth_mask),
            GL_DEPTH_CLEAR_VALUE => Value::normalized(&[f.clear_depth]),
            GL_BLEND_SRC | GL_BLEND_SRC_RGB => Value::enumerant(b.src_rgb),
            GL_BLEND_DST | GL_BLEND_DST_RGB => Value::enumerant(b.dst_rgb),
            GL_BLEND_SRC_ALPHA => Value::enumerant(b.src_alpha),
            GL_BLEND_DST_ALPHA => Value::enumerant(b.dst_alpha),
            GL_BLEND_EQUATION => Value::enumerant(b.equation_rgb),
            GL_BLEND_EQUATION_ALPHA => Value::enumerant(b.equation_alpha),
            GL_BLEND_COLOR => Value::normalized32(&b.color),
            GL_LOGIC_OP_MODE => Value::enumerant(f.logic_op),
            GL_COLOR_WRITEMASK => Value::booleans(&f.color_mask),
            GL_COLOR_CLEAR_VALUE => Value::normalized32(&f.clear_color),
            GL_ACCUM_CLEAR_VALUE => Value::normalized32(&f.clear_accum),
            GL_INDEX_CLEAR_VALUE => Value::floats32(&[f.clear_index]),
            GL_INDEX_WRITEMASK => Value::int(f.index_mask as i32 as i64),
            GL_DRAW_BUFFER => Value::enumerant(f.draw_buffer),
            GL_READ_BUFFER => Value::enumerant(f.read_buffer),
            _ => return None,
        })
    }

    /// Table 6.10: fog (`GL_FOG` and `GL_COLOR_SUM` answer through
    /// `glIsEnabled`'s table).
    /// Tables 6.9–6.11: the light model and colour material (lights and
    /// materials have their own queries, `glGetLight`/`glGetMaterial`).
    fn lighting_value(&self, pname: GLenum) -> Option<Value> {
        let l = &self.state.lighting;
        Some(match pname {
            GL_LIGHT_MODEL_AMBIENT => Value::normalized32(&l.model_ambient),
            GL_LIGHT_MODEL_LOCAL_VIEWER => Value::boolean(l.local_viewer),
            GL_LIGHT_MODEL_TWO_SIDE => Value::boolean(l.two_side),
            GL_LIGHT_MODEL_COLOR_CONTROL => Value::enumerant(l.color_control),
            GL_COLOR_MATERIAL_FACE => Value::enumerant(l.color_material_face),
            GL_COLOR_MATERIAL_PARAMETER => Value::enumerant(l.color_material_mode),
            _ => return None,
        })
    }

    fn fog_value(&self, pname: GLenum) -> Option<Value> {
        let f = &self.state.fog;
        Some(match pname {
            GL_FOG_MODE => Value::enumerant(f.mode),
            GL_FOG_DENSITY => Value::floats32(&[f.density]),
            GL_FOG_START => Value::floats32(&[f.start]),
            GL_FOG_END => Value::floats32(&[f.end]),
            GL_FOG_COLOR => Value::normalized32(&f.color),
            GL_FOG_INDEX => Value::floats32(&[f.index]),
            GL_FOG_COORD_SRC => Value::enumerant(f.coord_src),
            _ => return None,
        })
    }

    /// Tables 6.6–6.7: client vertex arrays (texture coordinates of the
    /// client active unit).
    fn array_value(&self, pname: GLenum) -> Option<Value> {
        let a = &self.state.arrays;
        let (array, field) = match pname {
            GL_VERTEX_ARRAY_SIZE => (&a.vertex, ArrayField::Size),
            GL_VERTEX_ARRAY_TYPE => (&a.vertex, ArrayField::Type),
            GL_VERTEX_ARRAY_STRIDE => (&a.vertex, ArrayField::Stride),
            GL_NORMAL_ARRAY_TYPE => (&a.normal, ArrayField::Type),
            GL_NORMAL_ARRAY_STRIDE => (&a.normal, ArrayField::Stride),
            GL_COLOR_ARRAY_SIZE => (&a.color, ArrayField::Size),
            GL_COLOR_ARRAY_TYPE => (&a.color, ArrayField::Type),
            GL_COLOR_ARRAY_STRIDE => (&a.color, ArrayField::Stride),
            GL_SECONDARY_COLOR_ARRAY_SIZE => (&a.secondary_color, ArrayField::Size),
            GL_SECONDARY_COLOR_ARRAY_TYPE => (&a.secondary_color, ArrayField::Type),
            GL_SECONDARY_COLOR_ARRAY_STRIDE => (&a.secondary_color, ArrayField::Stride),
            GL_FOG_COORD_ARRAY_TYPE => (&a.fog_coord, ArrayField::Type),
            GL_FOG_COORD_ARRAY_STRIDE => (&a.fog_coord, ArrayField::Stride),
            GL_EDGE_FLAG_ARRAY_STRIDE => (&a.edge_flag, ArrayField::Stride),
            GL_INDEX_ARRAY_TYPE => (&a.index, ArrayField::Type),
            GL_INDEX_ARRAY_STRIDE => (&a.index, ArrayField::Stride),
            GL_TEXTURE_COORD_ARRAY_SIZE => (&a.tex_coord[a.client_active_texture], ArrayField::Size),
            GL_TEXTURE_COORD_ARRAY_TYPE => (&a.tex_coord[a.client_active_texture], ArrayField::Type),
            GL_TEXTURE_COORD_ARRAY_STRIDE => (&a.tex_coord[a.client_active_texture], ArrayField::Stride),
            GL_CLIENT_ACTIVE_TEXTURE => {
                return Some(Value::enumerant(GL_TEXTURE0 + a.client_active_texture as GLenum))
            }
            _ => return None,
        };
        Some(array_value(array, field))
    }

    /// Tables 6.15–6.16: the texture bindings of the active unit.
    fn texture_value(&self, pname: GLenum) -> Option<Value> {
        use crate::texture::Target;
        let unit = &self.state.texture.units[self.state.transform.active_texture];
        let target = match pname {
            GL_TEXTURE_BINDING_1D => Target::T1D,
            GL_TEXTURE_BINDING_2D => Target::T2D,
            GL_TEXTURE_BINDING_3D => Target::T3D,
            GL_TEXTURE_BINDING_CUBE_MAP => Target::CubeMap,
            _ => return None,
        };
        Some(Value::int(unit.bound[target.index()] as i64))
    }

    /// Table 6.46 and the framebuffer's bit depths: what the drawable is.
    fn framebuffer_value(&self, pname: GLenum) -> Option<Value> {
        let fb = &self.framebuffer;
        let [r, g, b, a] = fb.color_bits();
        Some(match pname {
            GL_RED_BITS => Value::int(r as i64),
            GL_GREEN_BITS => Value::int(g as i64),
            GL_BLUE_BITS => Value::int(b as i64),
            GL_ALPHA_BITS => Value::int(a as i64),
            GL_DEPTH_BITS => Value::int(fb.depth.as_ref().map_or(0, |d| d.bits as i64)),
            GL_STENCIL_BITS => {
                Value::int(fb.stencil.as_ref().map_or(0, |_| crate::framebuffer::StencilBuffer::BITS as i64))
            }
            GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => {
                Value::int(fb.accum.as_ref().map_or(0, |_| crate::framebuffer::accum::ACCUM_BITS))
            }
            GL_INDEX_BITS | GL_AUX_BUFFERS | GL_SAMPLE_BUFFERS | GL_SAMPLES => Value::int(0),
            GL_DOUBLEBUFFER | GL_STEREO | GL_INDEX_MODE => Value::boolean(false),
            GL_RGBA_MODE => Value::boolean(true),
            _ => return None,
        })
    }

    /// Tables 6.46–6.47: implementation-dependent values.
    fn limit_value(&self, pname: GLenum) -> Option<Value> {
        use limits::*;
        let v = match pname {
            GL_SUBPIXEL_BITS => SUBPIXEL_BITS,
            GL_MAX_TEXTURE_UNITS => MAX_TEXTURE_UNITS as i32,
            GL_MAX_LIGHTS => MAX_LIGHTS,
            GL_MAX_CLIP_PLANES => MAX_CLIP_PLANES,
            GL_MAX_TEXTURE_SIZE => MAX_TEXTURE_SIZE,
            GL_MAX_3D_TEXTURE_SIZE => MAX_3D_TEXTURE_SIZE,
            GL_MAX_CUBE_MAP_TEXTURE_SIZE => MAX_CUBE_MAP_TEXTURE_SIZE,
            GL_MAX_LIST_NESTING => MAX_LIST_NESTING,
            GL_MAX_ATTRIB_STACK_DEPTH => MAX_ATTRIB_STACK_DEPTH,
            GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => MAX_CLIENT_ATTRIB_STACK_DEPTH,
            GL_MAX_NAME_STACK_DEPTH => MAX_NAME_STACK_DEPTH,
            GL_MAX_EVAL_ORDER => MAX_EVAL_ORDER,
            GL_MAX_PIXEL_MAP_TABLE => MAX_PIXEL_MAP_TABLE,
            GL_MAX_ELEMENTS_VERTICES => MAX_ELEMENTS_VERTICES,
            GL_MAX_ELEMENTS_INDICES => MAX_ELEMENTS_INDICES,
            GL_NUM_COMPRESSED_TEXTURE_FORMATS => 0,
            // No compressed formats: the list has no entries.
            GL_COMPRESSED_TEXTURE_FORMATS => return Some(Value::ints(&[])),
            _ => return None,
        };
        Some(Value::int(v as i64))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::ContextConfig;

    fn ctx() -> Context {
        Context::new(ContextConfig { format: GL_RGBA, depth_bits: 0, stencil_bits: 0, accum_bits: 0 })
    }

    #[test]
    fn booleans_convert_to_one_and_zero() {
        let v = Value::booleans(&[true, false]);
        assert_eq!(v.to_booleans(), vec![GL_TRUE, GL_FALSE]);
        assert_eq!(v.to_integers(), vec![1, 0]);
        assert_eq!(v.to_floats(), vec![1.0, 0.0]);
        assert_eq!(v.to_doubles(), vec![1.0, 0.0]);
    }

    #[test]
    fn numbers_are_false_only_when_zero() {
        let v = Value::floats(&[0.0, -0.0, 0.25, -3.0, f64::NAN]);
        assert_eq!(v.to_booleans(), vec![GL_FALSE, GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE]);
        assert_eq!(Value::ints(&[0, 7]).to_booleans(), vec![GL_FALSE, GL_TRUE]);
        assert_eq!(Value::normalized(&[0.0, 0.5]).to_booleans(), vec![GL_FALSE, GL_TRUE]);
    }

    #[test]
    fn floats_round_to_nearest_integer() {
        let v = Value::floats(&[1.4, 1.5, 2.6, -1.4, -1.6, 1e20, -1e20, f64::NAN]);
        assert_eq!(v.to_integers(), vec![1, 2, 3, -1, -2, i32::MAX, i32::MIN, 0]);
    }

    #[test]
    fn integers_convert_exactly() {
        let v = Value::ints(&[0, -5, 16384, i32::MAX as i64]);
        assert_eq!(v.to_integers(), vec![0, -5, 16384, i32::MAX]);
        assert_eq!(v.to_floats(), vec![0.0, -5.0, 16384.0, i32::MAX as f32]);
        assert_eq!(v.to_doubles(), vec![0.0, -5.0, 16384.0, i32::MAX as f64]);
        assert_eq!(Value::enumerant(GL_LESS).to_integers(), vec![GL_LESS as i32]);
        assert_eq!(Value::enumerant(GL_LESS).to_floats(), vec![GL_LESS as f32]);
    }

    #[test]
    fn masks_read_back_by_bit_pattern() {
        assert_eq!(Value::mask(!0).to_integers(), vec![-1]);
        assert_eq!(Value::mask(0xFF).to_integers(), vec![255]);
        assert_eq!(Value::mask(!0).to_doubles(), vec![4294967295.0]);
    }

    #[test]
    fn normalized_values_map_onto_the_integer_range() {
        let v = Value::normalized(&[1.0, -1.0, 0.0, 0.5, -0.5]);
        assert_eq!(v.to_integers(), vec![i32::MAX, i32::MIN, 0, 1073741823, -1073741824]);
        // Out of [-1, 1] the result is undefined; it saturates.
        assert_eq!(Value::normalized(&[2.0, -2.0]).to_integers(), vec![i32::MAX, i32::MIN]);
        // Float queries return the value itself.
        assert_eq!(Value::normalized32(&[0.25]).to_floats(), vec![0.25]);
    }

    #[test]
    fn initial_state_answers() {
        let c = ctx();
        assert_eq!(c.get(GL_MATRIX_MODE).unwrap().to_integers(), vec![GL_MODELVIEW as i32]);
        let m = c.get(GL_MODELVIEW_MATRIX).unwrap().to_floats();
        assert_eq!(m.len(), 16);
        assert_eq!(m, glam::Mat4::IDENTITY.to_cols_array().to_vec());
        assert_eq!(c.get(GL_CURRENT_COLOR).unwrap().to_integers(), vec![i32::MAX; 4]);
        assert_eq!(c.get(GL_CURRENT_NORMAL).unwrap().to_floats(), vec![0.0, 0.0, 1.0]);
        assert_eq!(c.get(GL_POLYGON_MODE).unwrap().to_integers(), vec![GL_FILL as i32; 2]);
        assert_eq!(c.get(GL_DEPTH_RANGE).unwrap().to_integers(), vec![0, i32::MAX]);
        assert_eq!(c.get(GL_COLOR_WRITEMASK).unwrap().to_booleans(), vec![GL_TRUE; 4]);
        assert_eq!(c.get(GL_STENCIL_WRITEMASK).unwrap().to_integers(), vec![-1]);
        assert_eq!(c.get(GL_BLEND_SRC).unwrap().to_integers(), vec![GL_ONE as i32]);
        assert_eq!(c.get(GL_BLEND_EQUATION_ALPHA).unwrap().to_integers(), vec![GL_FUNC_ADD as i32]);
        assert_eq!(c.get(GL_MAX_VIEWPORT_DIMS).unwrap().to_integers(), vec![16384, 16384]);
        assert_eq!(c.get(GL_ACTIVE_TEXTURE).unwrap().to_integers(), vec![GL_TEXTURE0 as i32]);
        assert_eq!(c.get(GL_UNPACK_ALIGNMENT).unwrap().to_integers(), vec![4]);
        assert_eq!(c.get(GL_FOG_HINT).unwrap().to_integers(), vec![GL_DONT_CARE as i32]);
        assert_eq!(c.get(GL_DITHER).unwrap().to_booleans(), vec![GL_TRUE]);
        assert_eq!(c.get(GL_BLEND).unwrap().to_booleans(), vec![GL_FALSE]);
        assert_eq!(c.get(GL_VERTEX_ARRAY).unwrap().to_booleans(), vec![GL_FALSE]);
        assert_eq!(c.get(GL_VERTEX_ARRAY_SIZE).unwrap().to_integers(), vec![4]);
        assert_eq!(c.get(GL_DEPTH_BITS).unwrap().to_integers(), vec![0]);
        assert_eq!(c.get(GL_RGBA_MODE).unwrap().to_booleans(), vec![GL_TRUE]);
        assert_eq!(c.get(GL_COMPRESSED_TEXTURE_FORMATS).unwrap().len(), 0);
        assert_eq!(c.get(GL_MAX_TEXTURE_UNITS).unwrap().to_integers(), vec![4]);
    }

    #[test]
    fn transposed_matrices_are_row_major() {
        let mut c = ctx();
        let mut m = [0.0f32; 16];
        for (i, v) in m.iter_mut().enumerate() {
            *v = i as f32;
        }
        c.state.transform.load(glam::Mat4::from_cols_array(&m));
        let plain = c.get(GL_MODELVIEW_MATRIX).unwrap().to_floats();
        let t = c.get(GL_TRANSPOSE_MODELVIEW_MATRIX).unwrap().to_floats();
        assert_eq!(plain, m.to_vec());
        for r in 0..4 {
            for col in 0..4 {
                assert_eq!(t[r * 4 + col], m[col * 4 + r]);
            }
        }
    }

    #[test]
    fn texture_state_follows_the_active_units() {
        let mut c = ctx();
        c.state.transform.active_texture = 2;
        c.state.current.tex_coords[2] = [0.5, 0.25, 0.0, 1.0];
        c.state.arrays.client_active_texture = 1;
        c.state.arrays.tex_coord[1].size = 2;
        assert_eq!(c.get(GL_ACTIVE_TEXTURE).unwrap().to_integers(), vec![GL_TEXTURE0 as i32 + 2]);
        assert_eq!(c.get(GL_CURRENT_TEXTURE_COORDS).unwrap().to_floats(), vec![0.5, 0.25, 0.0, 1.0]);
        assert_eq!(c.get(GL_CLIENT_ACTIVE_TEXTURE).unwrap().to_integers(), vec![GL_TEXTURE0 as i32 + 1]);
        assert_eq!(c.get(GL_TEXTURE_COORD_ARRAY_SIZE).unwrap().to_integers(), vec![2]);
    }

    #[test]
    fn unknown_names_are_invalid_enum() {
        let c = ctx();
        assert_eq!(c.get(0xFFFF_FFFF), Err(GL_INVALID_ENUM));
        assert_eq!(c.get(GL_VENDOR), Err(GL_INVALID_ENUM));
    }
}
