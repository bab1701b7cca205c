//! Pixel-transfer state (GL 1.5 §3.6.3, tables 6.16–6.17): the scales,
//! biases, index shift and offset and map enables of `glPixelTransfer`,
//! and the ten lookup tables of `glPixelMap`.
//!
//! Setters validate as §3.6.3 says and return the error it names; the
//! arithmetic that uses this state is in [`crate::pixels::transfer`].

use super::GlResult;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;

/// `GL_MAX_PIXEL_MAP_TABLE`: entries a map may have.
pub const MAX_PIXEL_MAP_TABLE: usize = 256;

/// The maps of table 3.3, in the order of their enums (`GL_PIXEL_MAP_I_TO_I`
/// is 0x0C70 … `GL_PIXEL_MAP_A_TO_A` is 0x0C79).
pub const MAPS: [GLenum; 10] = [
    GL_PIXEL_MAP_I_TO_I,
    GL_PIXEL_MAP_S_TO_S,
    GL_PIXEL_MAP_I_TO_R,
    GL_PIXEL_MAP_I_TO_G,
    GL_PIXEL_MAP_I_TO_B,
    GL_PIXEL_MAP_I_TO_A,
    GL_PIXEL_MAP_R_TO_R,
    GL_PIXEL_MAP_G_TO_G,
    GL_PIXEL_MAP_B_TO_B,
    GL_PIXEL_MAP_A_TO_A,
];

/// Which table of [`MAPS`] `map` names; `None` for another enum.
pub fn map_index(map: GLenum) -> Option<usize> {
    MAPS.iter().position(|&m| m == map)
}

/// Whether a map takes indices (its size must be a power of two and it is
/// looked up by masking, §3.6.3) rather than colour components.
pub fn map_is_indexed(map: GLenum) -> bool {
    !matches!(map, GL_PIXEL_MAP_R_TO_R | GL_PIXEL_MAP_G_TO_G | GL_PIXEL_MAP_B_TO_B | GL_PIXEL_MAP_A_TO_A)
}

/// Whether a map's values are colour components (clamped to [0, 1] when
/// specified, and converted as normalised integers by the `ui`/`us`
/// commands) rather than indices.
pub fn map_gives_color(map: GLenum) -> bool {
    !matches!(map, GL_PIXEL_MAP_I_TO_I | GL_PIXEL_MAP_S_TO_S)
}

#[derive(Clone, Debug, PartialEq)]
pub struct PixelTransferState {
    pub map_color: bool,
    pub map_stencil: bool,
    pub index_shift: i32,
    pub index_offset: i32,
    /// `GL_RED_SCALE` … `GL_ALPHA_SCALE`.
    pub scale: [f32; 4],
    /// `GL_RED_BIAS` … `GL_ALPHA_BIAS`.
    pub bias: [f32; 4],
    pub depth_scale: f32,
    pub depth_bias: f32,
    /// The tables of [`MAPS`]; each starts as one entry of 0 (table 6.17).
    pub maps: [Vec<f32>; 10],
}

impl Default for PixelTransferState {
    fn default() -> Self {
        PixelTransferState {
            map_color: false,
            map_stencil: false,
            index_shift: 0,
            index_offset: 0,
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth_scale: 1.0,
            depth_bias: 0.0,
            maps: std::array::from_fn(|_| vec![0.0]),
        }
    }
}

/// `glPixelTransferi` rounds a float parameter to the nearest integer for
/// integer state (§2.3 conversions).
fn to_int(v: f64) -> i32 {
    if v.is_nan() {
        0
    } else {
        v.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32
    }
}

impl PixelTransferState {
    /// `glPixelTransfer{if}(pname, param)`. The imaging subset's names are
    /// `GL_INVALID_ENUM`: softgl does not advertise `ARB_imaging`.
    pub fn set(&mut self, pname: GLenum, param: f64) -> GlResult {
        let f = param as f32;
        match pname {
            GL_MAP_COLOR => self.map_color = param != 0.0,
            GL_MAP_STENCIL => self.map_stencil = param != 0.0,
            GL_INDEX_SHIFT => self.index_shift = to_int(param),
            GL_INDEX_OFFSET => self.index_offset = to_int(param),
            GL_RED_SCALE => self.scale[0] = f,
            GL_GREEN_SCALE => self.scale[1] = f,
            GL_BLUE_SCALE => self.scale[2] = f,
            GL_ALPHA_SCALE => self.scale[3] = f,
            GL_RED_BIAS => self.bias[0] = f,
            GL_GREEN_BIAS => self.bias[1] = f,
            GL_BLUE_BIAS => self.bias[2] = f,
            GL_ALPHA_BIAS => self.bias[3] = f,
            GL_DEPTH_SCALE => self.depth_scale = f,
            GL_DEPTH_BIAS => self.depth_bias = f,
            _ => return Err(GL_INVALID_ENUM),
        }
        Ok(())
    }

    /// The value of a `glPixelTransfer` name for `glGet`, with whether it
    /// is an integer or boolean (else a float); `None` for another name.
    pub fn get(&self, pname: GLenum) -> Option<(f64, bool)> {
        let int = |v: i32| Some((v as f64, true));
        let float = |v: f32| Some((v as f64, false));
        match pname {
            GL_MAP_COLOR => int(self.map_color as i32),
            GL_MAP_STENCIL => int(self.map_stencil as i32),
            GL_INDEX_SHIFT => int(self.index_shift),
            GL_INDEX_OFFSET => int(self.index_offset),
            GL_RED_SCALE => float(self.scale[0]),
            GL_GREEN_SCALE => float(self.scale[1]),
            GL_BLUE_SCALE => float(self.scale[2]),
            GL_ALPHA_SCALE => float(self.scale[3]),
            GL_RED_BIAS => float(self.bias[0]),
            GL_GREEN_BIAS => float(self.bias[1]),
            GL_BLUE_BIAS => float(self.bias[2]),
            GL_ALPHA_BIAS => float(self.bias[3]),
            GL_DEPTH_SCALE => float(self.depth_scale),
            GL_DEPTH_BIAS => float(self.depth_bias),
            _ => None,
        }
    }

    /// `glPixelMap*(map, mapsize, values)` with the values already read as
    /// reals (colour maps: normalised; index maps: as given):
    /// `GL_INVALID_VALUE` for a size outside 1..=`MAX_PIXEL_MAP_TABLE` or,
    /// for an index-taking map, not a power of two (§3.6.3). Colour values
    /// are clamped to [0, 1].
    pub fn set_map(&mut self, map: GLenum, values: &[f64]) -> GlResult {
        let index = map_index(map).ok_or(GL_INVALID_ENUM)?;
        let n = values.len();
        if n == 0 || n > MAX_PIXEL_MAP_TABLE || (map_is_indexed(map) && !n.is_power_of_two()) {
            return Err(GL_INVALID_VALUE);
        }
        let color = map_gives_color(map);
        self.maps[index] =
            values.iter().map(|&v| if color { if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) as f32 } } else { v as f32 }).collect();
        Ok(())
    }

    /// The table `map` names (`GL_INVALID_ENUM` for another enum).
    pub fn map(&self, map: GLenum) -> GlResult<&[f32]> {
        Ok(&self.maps[map_index(map).ok_or(GL_INVALID_ENUM)?])
    }

    /// `GL_PIXEL_MAP_*_SIZE` for `glGet`.
    pub fn map_size(&self, pname: GLenum) -> Option<usize> {
        // The size names run parallel to the maps, 0x40 above them.
        map_index(pname.wrapping_sub(GL_PIXEL_MAP_I_TO_I_SIZE - GL_PIXEL_MAP_I_TO_I)).map(|i| self.maps[i].len())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn size_names_find_their_maps() {
        let mut p = PixelTransferState::default();
        p.set_map(GL_PIXEL_MAP_R_TO_R, &[0.0, 0.5, 1.0]).unwrap();
        assert_eq!(p.map_size(GL_PIXEL_MAP_R_TO_R_SIZE), Some(3));
        assert_eq!(p.map_size(GL_PIXEL_MAP_S_TO_S_SIZE), Some(1));
        assert_eq!(p.map_size(GL_PIXEL_MAP_A_TO_A_SIZE), Some(1));
        assert_eq!(p.map_size(GL_RED_SCALE), None);
    }

    #[test]
    fn map_sizes_are_checked_as_section_3_6_3_says() {
        let mut p = PixelTransferState::default();
        assert_eq!(p.set_map(GL_PIXEL_MAP_I_TO_R, &[0.0; 3]), Err(GL_INVALID_VALUE));
        assert_eq!(p.set_map(GL_PIXEL_MAP_G_TO_G, &[]), Err(GL_INVALID_VALUE));
        assert_eq!(p.set_map(GL_PIXEL_MAP_B_TO_B, &[0.0; MAX_PIXEL_MAP_TABLE + 1]), Err(GL_INVALID_VALUE));
        assert_eq!(p.set_map(GL_RED_SCALE, &[0.0]), Err(GL_INVALID_ENUM));
        assert_eq!(p.set_map(GL_PIXEL_MAP_I_TO_G, &[2.0, -1.0]), Ok(()));
        assert_eq!(p.map(GL_PIXEL_MAP_I_TO_G).unwrap(), &[1.0, 0.0]);
        assert_eq!(p.set_map(GL_PIXEL_MAP_I_TO_I, &[7.0, -3.0]), Ok(()));
        assert_eq!(p.map(GL_PIXEL_MAP_I_TO_I).unwrap(), &[7.0, -3.0]);
    }
}
