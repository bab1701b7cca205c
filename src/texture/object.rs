//! Texture objects (GL 1.5 §3.8.12) and their parameters (§3.8.4, table
//! 6.17): what `glBindTexture` binds and `glTexParameter` sets, the images
//! of every level (and cube face), and completeness (§3.8.10).
//!
//! Takes: the object commands (`glGenTextures`, `glDeleteTextures`,
//! `glBindTexture`, `glIsTexture`, `glAreTexturesResident`,
//! `glPrioritizeTextures`), `glTexParameter*`, `glGetTexParameter*` and
//! `glGetTexLevelParameter*`. Hands on: the objects in
//! [`TextureState`](crate::state::texture::TextureState), which the
//! sampler reads through [`TextureState::bound`] and [`TextureObject`]'s
//! completeness ([`TextureObject::is_complete`],
//! [`TextureObject::uses_mipmaps`], [`TextureObject::max_level_used`]).
//! Reads: `state.transform.active_texture` for the unit that binds.
//!
//! Every change marks `Dirty::FRAGMENT`, so the fragment snapshot (which
//! depends on what is bound and whether it is complete) is rebuilt.

use super::{Image, Target};
use crate::context::Context;
use crate::ffi::enums::*;
use crate::ffi::ext_enums::*;
use crate::ffi::types::GLenum;
use crate::query::get::Value;
use crate::state::texture::TextureState;
use crate::state::{Dirty, GlResult};

/// The largest number of mipmap levels (`log2(GL_MAX_TEXTURE_SIZE) + 1`).
pub const MAX_LEVELS: usize = 13;
/// `GL_MAX_TEXTURE_SIZE` (and cube-map size).
pub const MAX_TEXTURE_SIZE: i32 = 4096;
/// `GL_MAX_3D_TEXTURE_SIZE`.
pub const MAX_3D_TEXTURE_SIZE: i32 = 256;

/// Sampler state of a texture object (table 6.17).
#[derive(Clone, Debug, PartialEq)]
pub struct SamplerParams {
    pub min_filter: GLenum,
    pub mag_filter: GLenum,
    /// `[S, T, R]`.
    pub wrap: [GLenum; 3],
    pub border_color: [f32; 4],
    pub min_lod: f32,
    pub max_lod: f32,
    pub base_level: i32,
    pub max_level: i32,
    /// `GL_TEXTURE_LOD_BIAS` of the object (EXT_texture_lod_bias puts the
    /// per-unit bias in the environment; GL 1.4 has both).
    pub lod_bias: f32,
    pub generate_mipmap: bool,
    /// `GL_DEPTH_TEXTURE_MODE`: LUMINANCE, INTENSITY or ALPHA.
    pub depth_texture_mode: GLenum,
    /// `GL_TEXTURE_COMPARE_MODE`: NONE or COMPARE_R_TO_TEXTURE.
    pub compare_mode: GLenum,
    pub compare_func: GLenum,
}

impl Default for SamplerParams {
    fn default() -> Self {
        SamplerParams {
            min_filter: GL_NEAREST_MIPMAP_LINEAR,
            mag_filter: GL_LINEAR,
            wrap: [GL_REPEAT; 3],
            border_color: [0.0; 4],
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
            generate_mipmap: false,
            depth_texture_mode: GL_LUMINANCE,
            compare_mode: GL_NONE,
            compare_func: GL_LEQUAL,
        }
    }
}

/// A texture object: its target, parameters and images.
#[derive(Clone, Debug)]
pub struct TextureObject {
    pub name: u32,
    pub target: Target,
    pub params: SamplerParams,
    pub priority: f32,
    /// `faces[f][level]`; one face except for cube maps (+X, −X, +Y, −Y,
    /// +Z, −Z, in the order of the `GL_TEXTURE_CUBE_MAP_POSITIVE_X`… enums).
    pub faces: Vec<Vec<Option<Image>>>,
}

impl TextureObject {
    pub fn new(name: u32, target: Target) -> Self {
        let nfaces = if target == Target::CubeMap { 6 } else { 1 };
        TextureObject {
            name,
            target,
            params: SamplerParams::default(),
            priority: 1.0,
            faces: vec![vec![None; MAX_LEVELS]; nfaces],
        }
    }

    /// The image of `level` on `face` (face 0 for non-cube targets).
    pub fn image(&self, face: usize, level: usize) -> Option<&Image> {
        self.faces.get(face)?.get(level)?.as_ref()
    }
}

/// `GL_MAX_CUBE_MAP_TEXTURE_SIZE`.
pub const MAX_CUBE_MAP_TEXTURE_SIZE: i32 = 4096;

/// The largest width (and height, depth) of level 0 on `target`.
pub fn max_size(target: Target) -> i32 {
    match target {
        Target::T1D | Target::T2D => MAX_TEXTURE_SIZE,
        Target::T3D => MAX_3D_TEXTURE_SIZE,
        Target::CubeMap => MAX_CUBE_MAP_TEXTURE_SIZE,
    }
}

/// The highest level an image may be specified for: `log2` of
/// [`max_size`] (§3.8.1: `level > log2(max)` is `GL_INVALID_VALUE`).
pub fn max_level(target: Target) -> i32 {
    31 - max_size(target).leading_zeros() as i32
}

/// The targets of `glBindTexture`, `glTexParameter` and
/// `glGetTexParameter` (§3.8.4, §3.8.12); anything else is
/// `GL_INVALID_ENUM`. The ARB/EXT cube-map names share these values.
pub fn parse_target(target: GLenum) -> GlResult<Target> {
    Ok(match target {
        GL_TEXTURE_1D => Target::T1D,
        GL_TEXTURE_2D => Target::T2D,
        GL_TEXTURE_3D => Target::T3D,
        GL_TEXTURE_CUBE_MAP => Target::CubeMap,
        _ => return Err(GL_INVALID_ENUM),
    })
}

/// Where an image command puts its image: a texture (a cube-map face for
/// cube maps) or the proxy of a target (§3.8.11).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImageTarget {
    pub target: Target,
    /// 0 for non-cube targets and proxies; 0–5 for +X, −X, +Y, −Y, +Z, −Z.
    pub face: usize,
    pub proxy: bool,
}

/// An image target enumerant and the dimensionality of its images
/// (1 for 1D, 2 for 2D and cube-map faces, 3 for 3D); `None` for
/// anything else, `GL_TEXTURE_CUBE_MAP` itself included (§3.8.1, §3.8.11).
pub fn image_target(target: GLenum) -> Option<(ImageTarget, u8)> {
    let t = |target, face, proxy| ImageTarget { target, face, proxy };
    Some(match target {
        GL_TEXTURE_1D => (t(Target::T1D, 0, false), 1),
        GL_PROXY_TEXTURE_1D => (t(Target::T1D, 0, true), 1),
        GL_TEXTURE_2D => (t(Target::T2D, 0, false), 2),
        GL_PROXY_TEXTURE_2D => (t(Target::T2D, 0, true), 2),
        GL_TEXTURE_3D => (t(Target::T3D, 0, false), 3),
        GL_PROXY_TEXTURE_3D => (t(Target::T3D, 0, true), 3),
        GL_PROXY_TEXTURE_CUBE_MAP => (t(Target::CubeMap, 0, true), 2),
        GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z => {
            (t(Target::CubeMap, (target - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize, false), 2)
        }
        _ => return None,
    })
}

fn is_mipmap_filter(filter: GLenum) -> bool {
    matches!(
        filter,
        GL_NEAREST_MIPMAP_NEAREST | GL_NEAREST_MIPMAP_LINEAR | GL_LINEAR_MIPMAP_NEAREST | GL_LINEAR_MIPMAP_LINEAR
    )
}

/// `floor(log2(v))` for `v ≥ 1`.
fn log2_floor(v: i32) -> i32 {
    31 - v.max(1).leading_zeros() as i32
}

impl TextureObject {
    /// Whether the minification filter reads mipmaps (§3.8.8: any filter
    /// but `NEAREST` and `LINEAR`).
    pub fn uses_mipmaps(&self) -> bool {
        is_mipmap_filter(self.params.min_filter)
    }

    /// Whether no level of detail can change a sample: no mipmaps, and
    /// the same filter for minification and magnification (§3.8.9).
    pub fn lod_free(&self) -> bool {
        !self.uses_mipmaps() && self.params.min_filter == self.params.mag_filter
    }

    /// `q` of §3.8.8: `min(p, level_max)` with `p = ⌊log2(max(w_b, h_b,
    /// d_b))⌋ + level_base`, the last level a mipmapped lookup uses (and
    /// `level_base` when the base image is missing); never past the last
    /// level an object holds.
    pub fn max_level_used(&self) -> i32 {
        let base = self.params.base_level;
        let p = match self.image(0, base.max(0) as usize) {
            Some(img) => base + log2_floor(img.width.max(img.height).max(img.depth)),
            None => base,
        };
        p.min(self.params.max_level).min(MAX_LEVELS as i32 - 1).max(base.min(MAX_LEVELS as i32 - 1))
    }

    /// Texture completeness (§3.8.10). The `level_base` image exists with
    /// positive sizes on every face (cube maps: "cube complete", six square
    /// faces of one size, internal format and border); with a mipmapping
    /// minification filter also `level_base ≤ level_max` and every level
    /// `level_base + 1 ..= q` exists on every face with sizes halved
    /// (`max(1, ⌊size/2⌋)`, non-power-of-two sizes included), the base
    /// level's internal format and its border.
    pub fn is_complete(&self) -> bool {
        let base = self.params.base_level;
        if base < 0 || base as usize >= MAX_LEVELS {
            return false;
        }
        let Some(b) = self.image(0, base as usize) else { return false };
        if b.width <= 0 || b.height <= 0 || b.depth <= 0 {
            return false;
        }
        let same = |img: &Image| img.internal_format == b.internal_format && img.border == b.border;
        if self.target == Target::CubeMap {
            let cube_complete = (0..6).all(|f| {
                self.image(f, base as usize)
                    .is_some_and(|img| same(img) && img.width == b.width && img.height == b.width)
            });
            if !cube_complete {
                return false;
            }
        }
        if !self.uses_mipmaps() {
            return true;
        }
        if base > self.params.max_level {
            return false;
        }
        let q = self.max_level_used();
        (0..self.faces.len()).all(|f| {
            (base + 1..=q).all(|level| {
                let shift = (level - base) as u32;
                let halve = |s: i32| (s >> shift.min(31)).max(1);
                self.image(f, level as usize).is_some_and(|img| {
                    same(img)
                        && img.width == halve(b.width)
                        && img.height == halve(b.height)
                        && img.depth == halve(b.depth)
                })
            })
        })
    }
}

impl TextureState {
    /// `glGenTextures` (§3.8.12): `n` names not in use, marked used (they
    /// name no object until first bound).
    pub fn gen_names(&mut self, n: usize) -> GlResult<Vec<u32>> {
        crate::state::names::gen_names(n, &mut self.next_name, &self.objects, &mut self.reserved)
    }

    /// `glDeleteTextures` (§3.8.12): the objects and names are freed, and
    /// every unit's binding of a deleted object reverts to 0; 0 and unused
    /// names are ignored.
    pub fn delete(&mut self, names: &[u32]) {
        for &name in names.iter().filter(|&&n| n != 0) {
            self.reserved.remove(&name);
            if let Some(obj) = self.objects.remove(&name) {
                let t = obj.target.index();
                for unit in self.units.iter_mut() {
                    if unit.bound[t] == name {
                        unit.bound[t] = 0;
                    }
                }
            }
        }
    }

    /// `glBindTexture` on `unit` (§3.8.12): creates the object on first
    /// bind; `GL_INVALID_OPERATION` if `name` is an object of another target.
    pub fn bind(&mut self, unit: usize, target: Target, name: u32) -> GlResult {
        if name != 0 {
            match self.objects.get(&name) {
                Some(o) if o.target != target => return Err(GL_INVALID_OPERATION),
                Some(_) => {}
                None => {
                    self.objects.insert(name, TextureObject::new(name, target));
                    self.reserved.insert(name);
                }
            }
        }
        self.units[unit].bound[target.index()] = name;
        Ok(())
    }

    /// `glIsTexture` (§6.1.13): a name of an object (a name from
    /// `glGenTextures` that was never bound is not).
    pub fn is_texture(&self, name: u32) -> bool {
        name != 0 && self.objects.contains_key(&name)
    }

    /// The object an image command on `it` changes: the proxy of its target,
    /// or the object bound to the target on `unit`.
    pub fn image_object_mut(&mut self, unit: usize, it: ImageTarget) -> &mut TextureObject {
        if it.proxy {
            &mut self.proxies[it.target.index()]
        } else {
            self.bound_mut(unit, it.target)
        }
    }

    pub fn image_object(&self, unit: usize, it: ImageTarget) -> &TextureObject {
        if it.proxy {
            &self.proxies[it.target.index()]
        } else {
            self.bound(unit, it.target)
        }
    }
}

/// A `glTexParameter` value as the entry point passed it.
#[derive(Clone, Copy, Debug)]
pub enum ParamValues<'a> {
    Floats(&'a [f32]),
    Ints(&'a [i32]),
}

impl ParamValues<'_> {
    fn len(&self) -> usize {
        match self {
            ParamValues::Floats(v) => v.len(),
            ParamValues::Ints(v) => v.len(),
        }
    }

    /// Value `k` as a float; integers convert directly (§2.3).
    fn float(&self, k: usize) -> f32 {
        match self {
            ParamValues::Floats(v) => v[k],
            ParamValues::Ints(v) => v[k] as f32,
        }
    }

    /// Value `k` as an integer; floats round to the nearest (NaN is 0).
    fn int(&self, k: usize) -> i64 {
        match self {
            ParamValues::Floats(v) => v[k].round() as i64,
            ParamValues::Ints(v) => v[k] as i64,
        }
    }

    /// Value `k` as an enumerant (exact for floats holding one).
    fn enumerant(&self, k: usize) -> GLenum {
        let v = self.int(k);
        if (0..=u32::MAX as i64).contains(&v) {
            v as GLenum
        } else {
            0
        }
    }

    /// Value `k` as a colour component: integers map [−2³¹, 2³¹ − 1] onto
    /// [−1, 1] (table 2.9, `(2c + 1)/(2³² − 1)`).
    fn color(&self, k: usize) -> f32 {
        match self {
            ParamValues::Floats(v) => v[k],
            ParamValues::Ints(v) => ((2.0 * v[k] as f64 + 1.0) / u32::MAX as f64) as f32,
        }
    }
}

/// How many values `glTexParameter*v` reads for `pname` (4 for the border
/// colour, else 1).
pub fn tex_parameter_count(pname: GLenum) -> usize {
    if pname == GL_TEXTURE_BORDER_COLOR {
        4
    } else {
        1
    }
}

fn is_wrap_mode(mode: GLenum) -> bool {
    // The ARB/IBM names of CLAMP_TO_BORDER and MIRRORED_REPEAT share these values.
    matches!(mode, GL_REPEAT | GL_CLAMP | GL_CLAMP_TO_EDGE | GL_CLAMP_TO_BORDER | GL_MIRRORED_REPEAT)
}

fn is_compare_func(func: GLenum) -> bool {
    matches!(func, GL_NEVER | GL_LESS | GL_EQUAL | GL_LEQUAL | GL_GREATER | GL_NOTEQUAL | GL_GEQUAL | GL_ALWAYS)
}

impl TextureObject {
    /// `glTexParameter` (§3.8.4, table 3.19): validates `pname` and its
    /// value (`GL_INVALID_ENUM` for unknown names and values,
    /// `GL_INVALID_VALUE` for negative base/max levels); `vector` is false
    /// for the scalar entry points, which cannot set the border colour.
    pub fn set_parameter(&mut self, pname: GLenum, v: ParamValues<'_>, vector: bool) -> GlResult {
        if v.len() < tex_parameter_count(pname) {
            return Err(GL_INVALID_ENUM);
        }
        let p = &mut self.params;
        match pname {
            GL_TEXTURE_MIN_FILTER => {
                let f = v.enumerant(0);
                if !(matches!(f, GL_NEAREST | GL_LINEAR) || is_mipmap_filter(f)) {
                    return Err(GL_INVALID_ENUM);
                }
                p.min_filter = f;
            }
            GL_TEXTURE_MAG_FILTER => {
                let f = v.enumerant(0);
                if !matches!(f, GL_NEAREST | GL_LINEAR) {
                    return Err(GL_INVALID_ENUM);
                }
                p.mag_filter = f;
            }
            GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T | GL_TEXTURE_WRAP_R => {
                let m = v.enumerant(0);
                if !is_wrap_mode(m) {
                    return Err(GL_INVALID_ENUM);
                }
                let axis = match pname {
                    GL_TEXTURE_WRAP_S => 0,
                    GL_TEXTURE_WRAP_T => 1,
                    _ => 2,
                };
                p.wrap[axis] = m;
            }
            GL_TEXTURE_BORDER_COLOR => {
                if !vector {
                    return Err(GL_INVALID_ENUM);
                }
                // Clamped to [0, 1] when specified (§3.8.4).
                p.border_color = [0, 1, 2, 3].map(|k| {
                    let c = v.color(k);
                    if c.is_nan() {
                        0.0
                    } else {
                        c.clamp(0.0, 1.0)
                    }
                });
            }
            GL_TEXTURE_PRIORITY => {
                let pr = v.float(0);
                self.priority = if pr.is_nan() { 0.0 } else { pr.clamp(0.0, 1.0) };
            }
            GL_TEXTURE_MIN_LOD => p.min_lod = v.float(0),
            GL_TEXTURE_MAX_LOD => p.max_lod = v.float(0),
            GL_TEXTURE_LOD_BIAS => p.lod_bias = v.float(0),
            GL_TEXTURE_BASE_LEVEL | GL_TEXTURE_MAX_LEVEL => {
                let l = v.int(0);
                if l < 0 {
                    return Err(GL_INVALID_VALUE);
                }
                let l = l.min(i32::MAX as i64) as i32;
                if pname == GL_TEXTURE_BASE_LEVEL {
                    p.base_level = l;
                } else {
                    p.max_level = l;
                }
            }
            GL_GENERATE_MIPMAP => p.generate_mipmap = v.float(0) != 0.0,
            GL_DEPTH_TEXTURE_MODE => {
                let m = v.enumerant(0);
                if !matches!(m, GL_LUMINANCE | GL_INTENSITY | GL_ALPHA) {
                    return Err(GL_INVALID_ENUM);
                }
                p.depth_texture_mode = m;
            }
            GL_TEXTURE_COMPARE_MODE => {
                let m = v.enumerant(0);
                if !matches!(m, GL_NONE | GL_COMPARE_R_TO_TEXTURE) {
                    return Err(GL_INVALID_ENUM);
                }
                p.compare_mode = m;
            }
            GL_TEXTURE_COMPARE_FUNC => {
                let f = v.enumerant(0);
                if !is_compare_func(f) {
                    return Err(GL_INVALID_ENUM);
                }
                p.compare_func = f;
            }
            _ => return Err(GL_INVALID_ENUM),
        }
        Ok(())
    }

    /// `glGetTexParameter` (§6.1.3, table 6.17); `GL_TEXTURE_RESIDENT` is
    /// always true (every texture is resident).
    pub fn parameter(&self, pname: GLenum) -> GlResult<Value> {
        let p = &self.params;
        Ok(match pname {
            GL_TEXTURE_MIN_FILTER => Value::enumerant(p.min_filter),
            GL_TEXTURE_MAG_FILTER => Value::enumerant(p.mag_filter),
            GL_TEXTURE_WRAP_S => Value::enumerant(p.wrap[0]),
            GL_TEXTURE_WRAP_T => Value::enumerant(p.wrap[1]),
            GL_TEXTURE_WRAP_R => Value::enumerant(p.wrap[2]),
            GL_TEXTURE_BORDER_COLOR => Value::normalized32(&p.border_color),
            GL_TEXTURE_PRIORITY => Value::floats32(&[self.priority]),
            GL_TEXTURE_RESIDENT => Value::boolean(true),
            GL_TEXTURE_MIN_LOD => Value::floats32(&[p.min_lod]),
            GL_TEXTURE_MAX_LOD => Value::floats32(&[p.max_lod]),
            GL_TEXTURE_LOD_BIAS => Value::floats32(&[p.lod_bias]),
            GL_TEXTURE_BASE_LEVEL => Value::int(p.base_level as i64),
            GL_TEXTURE_MAX_LEVEL => Value::int(p.max_level as i64),
            GL_GENERATE_MIPMAP => Value::boolean(p.generate_mipmap),
            GL_DEPTH_TEXTURE_MODE => Value::enumerant(p.depth_texture_mode),
            GL_TEXTURE_COMPARE_MODE => Value::enumerant(p.compare_mode),
            GL_TEXTURE_COMPARE_FUNC => Value::enumerant(p.compare_func),
            _ => return Err(GL_INVALID_ENUM),
        })
    }
}

/// The level of an image command or query: `GL_INVALID_VALUE` below 0 or
/// above `log2` of the target's largest size (§3.8.1).
pub fn check_level(level: i32, target: Target) -> GlResult<usize> {
    if level < 0 || level > max_level(target) {
        return Err(GL_INVALID_VALUE);
    }
    Ok(level as usize)
}

impl Context {
    fn active_unit(&self) -> usize {
        self.state.transform.active_texture
    }

    /// `glDeleteTextures` of `names`.
    pub fn delete_textures(&mut self, names: &[u32]) {
        self.state.texture.delete(names);
        self.mark_dirty(Dirty::FRAGMENT);
    }

    /// `glBindTexture` on the active unit.
    pub fn bind_texture(&mut self, target: GLenum, name: u32) -> GlResult {
        let target = parse_target(target)?;
        let unit = self.active_unit();
        self.state.texture.bind(unit, target, name)?;
        self.mark_dirty(Dirty::FRAGMENT);
        Ok(())
    }

    pub fn is_texture(&self, name: u32) -> GlResult<bool> {
        Ok(self.state.texture.is_texture(name))
    }

    /// `glAreTexturesResident` (§3.8.12): every texture is resident, so the
    /// answer is true and `residences` is left as it was; negative `n`, or a
    /// name that is 0 or names no texture, is `GL_INVALID_VALUE`.
    pub fn are_textures_resident(&self, n: i32, names: &[u32]) -> GlResult<bool> {
        if n < 0 || names.iter().any(|&name| !self.state.texture.is_texture(name)) {
            return Err(GL_INVALID_VALUE);
        }
        Ok(true)
    }

    /// `glPrioritizeTextures` (§3.8.12): priorities clamped to [0, 1]; 0
    /// and names of no texture are ignored; negative `n` is `GL_INVALID_VALUE`.
    pub fn prioritize_textures(&mut self, n: i32, names: &[u32], priorities: &[f32]) -> GlResult {
        if n < 0 {
            return Err(GL_INVALID_VALUE);
        }
        for (name, &p) in names.iter().zip(priorities) {
            if let Some(o) = self.state.texture.objects.get_mut(name).filter(|_| *name != 0) {
                o.priority = if p.is_nan() { 0.0 } else { p.clamp(0.0, 1.0) };
            }
        }
        Ok(())
    }

    /// `glTexParameter{i,f}[v]` on the object bound to `target` on the
    /// active unit.
    pub fn tex_parameter(&mut self, target: GLenum, pname: GLenum, v: ParamValues<'_>, vector: bool) -> GlResult {
        let target = parse_target(target)?;
        let unit = self.active_unit();
        self.state.texture.bound_mut(unit, target).set_parameter(pname, v, vector)?;
        self.mark_dirty(Dirty::FRAGMENT);
        Ok(())
    }

    /// `glGetTexParameter{i,f}v`.
    pub fn get_tex_parameter(&self, target: GLenum, pname: GLenum) -> GlResult<Value> {
        let target = parse_target(target)?;
        self.state.texture.bound(self.active_unit(), target).parameter(pname)
    }

    /// `glGetTexLevelParameter{i,f}v` (§6.1.3, table 6.18) for any image
    /// target, proxies included. A level without an image reports sizes of
    /// 0 and internal format 1 (the initial values); component sizes are
    /// those the texels are stored with (see
    /// [`InternalFormat`](super::image::InternalFormat)); no image is
    /// compressed.
    pub fn get_tex_level_parameter(&self, target: GLenum, level: i32, pname: GLenum) -> GlResult<Value> {
        let (it, _) = image_target(target).ok_or(GL_INVALID_ENUM)?;
        let level = check_level(level, it.target)?;
        let obj = self.state.texture.image_object(self.active_unit(), it);
        let raw = obj.image(it.face, level);
        // A proxy image that could not be supported has all its state zero
        // (§3.8.11); it is held as an image of internal format 0.
        let failed_proxy = raw.is_some_and(|i| i.internal_format == 0);
        let img = raw.filter(|i| i.internal_format != 0);
        let sizes = img.and_then(|i| super::image::InternalFormat::parse(i.internal_format)).map(|f| f.component_sizes());
        let size = |k: usize| Value::int(sizes.map_or(0, |s| s[k]) as i64);
        Ok(match pname {
            GL_TEXTURE_WIDTH => Value::int(img.map_or(0, |i| i.width + 2 * i.border) as i64),
            GL_TEXTURE_HEIGHT => Value::int(img.map_or(0, |i| i.stored_size()[1]) as i64),
            GL_TEXTURE_DEPTH => Value::int(img.map_or(0, |i| i.stored_size()[2]) as i64),
            GL_TEXTURE_BORDER => Value::int(img.map_or(0, |i| i.border) as i64),
            GL_TEXTURE_INTERNAL_FORMAT => {
                Value::int(if failed_proxy { 0 } else { img.map_or(1, |i| i.internal_format as i64) })
            }
            GL_TEXTURE_RED_SIZE => size(0),
            GL_TEXTURE_GREEN_SIZE => size(1),
            GL_TEXTURE_BLUE_SIZE => size(2),
            GL_TEXTURE_ALPHA_SIZE => size(3),
            GL_TEXTURE_LUMINANCE_SIZE => size(4),
            GL_TEXTURE_INTENSITY_SIZE => size(5),
            GL_TEXTURE_DEPTH_SIZE => size(6),
            GL_TEXTURE_COMPRESSED => Value::boolean(false),
            // Only compressed images have a compressed size (§6.1.3).
            GL_TEXTURE_COMPRESSED_IMAGE_SIZE => return Err(GL_INVALID_OPERATION),
            _ => return Err(GL_INVALID_ENUM),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::BaseFormat;

    fn img(dims: u8, w: i32, h: i32, d: i32, internal_format: GLenum) -> Option<Image> {
        Some(Image {
            dims,
            width: w,
            height: h,
            depth: d,
            border: 0,
            internal_format,
            base: BaseFormat::Rgba,
            texels: vec![[0.0; 4]; (w * h * d) as usize],
            packed: Default::default(),
        })
    }

    /// A 2D object with levels 0.. of `w × h` halving down to 1×1.
    fn mipmapped(w: i32, h: i32) -> TextureObject {
        let mut o = TextureObject::new(1, Target::T2D);
        let (mut w, mut h, mut level) = (w, h, 0);
        loop {
            o.faces[0][level] = img(2, w, h, 1, GL_RGBA);
            if w == 1 && h == 1 {
                break;
            }
            w = (w / 2).max(1);
            h = (h / 2).max(1);
            level += 1;
        }
        o
    }

    #[test]
    fn a_texture_without_a_base_image_is_incomplete() {
        let mut o = TextureObject::new(1, Target::T2D);
        o.params.min_filter = GL_LINEAR;
        assert!(!o.is_complete());
        o.faces[0][0] = img(2, 0, 0, 1, GL_RGBA);
        assert!(!o.is_complete(), "a zero-sized base image disables texturing");
        o.faces[0][0] = img(2, 4, 4, 1, GL_RGBA);
        assert!(o.is_complete());
    }

    #[test]
    fn mipmap_filters_need_every_level_down_to_q() {
        let mut o = mipmapped(8, 2);
        assert!(o.uses_mipmaps());
        assert_eq!(o.max_level_used(), 3);
        assert!(o.is_complete());
        o.faces[0][2] = None;
        assert!(!o.is_complete());
        o.params.min_filter = GL_LINEAR;
        assert!(!o.uses_mipmaps());
        assert!(o.is_complete(), "only the base level matters without mipmapping");
        o.params.min_filter = GL_NEAREST_MIPMAP_NEAREST;
        // Levels past max_level are not needed.
        o.params.max_level = 1;
        assert_eq!(o.max_level_used(), 1);
        assert!(o.is_complete());
    }

    #[test]
    fn levels_must_halve_and_share_the_internal_format() {
        let mut o = mipmapped(4, 4);
        o.faces[0][1] = img(2, 2, 1, 1, GL_RGBA);
        assert!(!o.is_complete(), "wrong size");
        let mut o = mipmapped(4, 4);
        o.faces[0][2] = img(2, 1, 1, 1, GL_RGBA8);
        assert!(!o.is_complete(), "another internal format");
    }

    #[test]
    fn non_power_of_two_levels_halve_by_floor() {
        let o = mipmapped(5, 3);
        // 5×3, 2×1, 1×1.
        assert_eq!(o.max_level_used(), 2);
        assert!(o.is_complete());
    }

    #[test]
    fn base_and_max_level_select_the_levels_checked() {
        let mut o = mipmapped(4, 4);
        o.faces[0][0] = None;
        o.params.base_level = 1;
        assert_eq!(o.max_level_used(), 2);
        assert!(o.is_complete());
        o.params.max_level = 0;
        assert!(!o.is_complete(), "base level above max level");
    }

    #[test]
    fn cube_maps_need_six_square_faces_of_one_size_and_format() {
        let mut o = TextureObject::new(1, Target::CubeMap);
        o.params.min_filter = GL_LINEAR;
        for f in 0..5 {
            o.faces[f][0] = img(2, 4, 4, 1, GL_RGBA);
        }
        assert!(!o.is_complete());
        o.faces[5][0] = img(2, 2, 2, 1, GL_RGBA);
        assert!(!o.is_complete());
        o.faces[5][0] = img(2, 4, 4, 1, GL_RGB);
        assert!(!o.is_complete());
        o.faces[5][0] = img(2, 4, 4, 1, GL_RGBA);
        assert!(o.is_complete());
        o.params.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        assert!(!o.is_complete());
        for f in 0..6 {
            o.faces[f][1] = img(2, 2, 2, 1, GL_RGBA);
            o.faces[f][2] = img(2, 1, 1, 1, GL_RGBA);
        }
        assert!(o.is_complete());
    }

    #[test]
    fn three_d_levels_halve_depth_too() {
        let mut o = TextureObject::new(1, Target::T3D);
        o.faces[0][0] = img(3, 2, 2, 4, GL_RGBA);
        o.faces[0][1] = img(3, 1, 1, 2, GL_RGBA);
        o.faces[0][2] = img(3, 1, 1, 1, GL_RGBA);
        assert!(o.is_complete());
        o.faces[0][1] = img(3, 1, 1, 1, GL_RGBA);
        assert!(!o.is_complete());
    }

    #[test]
    fn parameters_validate_their_values() {
        let mut o = TextureObject::new(1, Target::T2D);
        let set = |o: &mut TextureObject, p, v: i32| o.set_parameter(p, ParamValues::Ints(&[v]), false);
        for f in [GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR] {
            assert_eq!(set(&mut o, GL_TEXTURE_MIN_FILTER, f as i32), Ok(()));
        }
        assert_eq!(set(&mut o, GL_TEXTURE_MIN_FILTER, GL_REPEAT as i32), Err(GL_INVALID_ENUM));
        assert_eq!(set(&mut o, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR as i32), Err(GL_INVALID_ENUM));
        for m in [GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER_ARB, GL_MIRRORED_REPEAT_ARB] {
            assert_eq!(set(&mut o, GL_TEXTURE_WRAP_R, m as i32), Ok(()));
        }
        assert_eq!(o.params.wrap[2], GL_MIRRORED_REPEAT);
        assert_eq!(set(&mut o, GL_TEXTURE_WRAP_S, GL_LINEAR as i32), Err(GL_INVALID_ENUM));
        assert_eq!(set(&mut o, GL_TEXTURE_BASE_LEVEL, -1), Err(GL_INVALID_VALUE));
        assert_eq!(set(&mut o, GL_TEXTURE_MAX_LEVEL, -1), Err(GL_INVALID_VALUE));
        assert_eq!(set(&mut o, GL_TEXTURE_BORDER_COLOR, 0), Err(GL_INVALID_ENUM), "border colour is vector only");
        assert_eq!(set(&mut o, GL_TEXTURE_RESIDENT, 1), Err(GL_INVALID_ENUM));
        assert_eq!(set(&mut o, GL_DEPTH_TEXTURE_MODE, GL_RGBA as i32), Err(GL_INVALID_ENUM));
        assert_eq!(set(&mut o, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE as i32), Ok(()));
        assert_eq!(set(&mut o, GL_TEXTURE_COMPARE_FUNC, GL_NOTEQUAL as i32), Ok(()));
        assert_eq!(set(&mut o, GL_TEXTURE_COMPARE_FUNC, GL_ZERO as i32), Err(GL_INVALID_ENUM));
        // Floats holding enumerants and levels.
        assert_eq!(o.set_parameter(GL_TEXTURE_MAG_FILTER, ParamValues::Floats(&[GL_NEAREST as f32]), false), Ok(()));
        assert_eq!(o.params.mag_filter, GL_NEAREST);
        assert_eq!(o.set_parameter(GL_TEXTURE_MAX_LEVEL, ParamValues::Floats(&[2.6]), false), Ok(()));
        assert_eq!(o.params.max_level, 3);
    }

    #[test]
    fn border_colour_and_priority_are_clamped_and_integers_normalised() {
        let mut o = TextureObject::new(1, Target::T2D);
        o.set_parameter(GL_TEXTURE_BORDER_COLOR, ParamValues::Floats(&[-1.0, 0.5, 2.0, f32::NAN]), true).unwrap();
        assert_eq!(o.params.border_color, [0.0, 0.5, 1.0, 0.0]);
        o.set_parameter(GL_TEXTURE_BORDER_COLOR, ParamValues::Ints(&[i32::MAX, 0, i32::MIN, -1]), true).unwrap();
        assert_eq!(o.params.border_color[0], 1.0);
        assert_eq!(o.params.border_color[2], 0.0);
        assert!(o.params.border_color[1] > 0.0 && o.params.border_color[1] < 1e-9);
        o.set_parameter(GL_TEXTURE_PRIORITY, ParamValues::Floats(&[3.0]), false).unwrap();
        assert_eq!(o.priority, 1.0);
        assert_eq!(o.parameter(GL_TEXTURE_PRIORITY).unwrap().to_floats(), [1.0]);
        assert_eq!(o.parameter(GL_TEXTURE_RESIDENT).unwrap().to_integers(), [1]);
        assert_eq!(o.parameter(GL_TEXTURE_BORDER_COLOR).unwrap().to_integers()[0], i32::MAX);
    }

    #[test]
    fn names_are_unique_and_deleting_unbinds_on_every_unit() {
        let mut s = TextureState::default();
        let names = s.gen_names(3).unwrap();
        assert_eq!(names, vec![1, 2, 3]);
        assert!(!s.is_texture(2), "a generated name is no texture until bound");
        s.bind(0, Target::T2D, 2).unwrap();
        s.bind(3, Target::T2D, 2).unwrap();
        assert!(s.is_texture(2));
        assert_eq!(s.bind(1, Target::T1D, 2), Err(GL_INVALID_OPERATION));
        // A name bound without glGenTextures is used too.
        s.bind(0, Target::T3D, 7).unwrap();
        assert_eq!(s.gen_names(5).unwrap(), vec![4, 5, 6, 8, 9]);
        s.delete(&[2, 0, 1234]);
        assert_eq!(s.units[0].bound[Target::T2D.index()], 0);
        assert_eq!(s.units[3].bound[Target::T2D.index()], 0);
        assert!(!s.is_texture(2));
        assert_eq!(s.units[0].bound[Target::T3D.index()], 7);
    }

    #[test]
    fn levels_above_log2_of_the_maximum_size_are_invalid() {
        assert_eq!(max_level(Target::T2D), 12);
        assert_eq!(max_level(Target::T3D), 8);
        assert_eq!(check_level(12, Target::CubeMap), Ok(12));
        assert_eq!(check_level(13, Target::T2D), Err(GL_INVALID_VALUE));
        assert_eq!(check_level(9, Target::T3D), Err(GL_INVALID_VALUE));
        assert_eq!(check_level(-1, Target::T1D), Err(GL_INVALID_VALUE));
    }
}
