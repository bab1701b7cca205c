//! Current vertex attributes (GL 1.5 §2.7, table 6.5): what `glColor`,
//! `glNormal`, `glTexCoord` and friends set, and each `glVertex` takes.

use super::transform::MAX_TEXTURE_UNITS;

#[derive(Clone, Debug)]
pub struct CurrentState {
    pub color: [f32; 4],
    pub secondary_color: [f32; 4],
    pub normal: [f32; 3],
    pub tex_coords: [[f32; 4]; MAX_TEXTURE_UNITS],
    pub fog_coord: f32,
    pub edge_flag: bool,
    /// `GL_CURRENT_INDEX`: kept for queries; RGBA rendering does not use
    /// colour indices.
    pub index: f32,
    /// The current raster position (§2.13).
    pub raster: RasterPos,
}

/// The current raster position and its associated data (§2.13, table 6.5):
/// window coordinates, colours (normalised), texture coordinates and
/// distance, and whether it is valid.
#[derive(Clone, Debug, PartialEq)]
pub struct RasterPos {
    pub valid: bool,
    pub window: [f64; 3],
    /// The clip-coordinate w (the fourth value of
    /// `GL_CURRENT_RASTER_POSITION`, and of 4D feedback vertices).
    pub clip_w: f64,
    pub color: [f32; 4],
    pub secondary: [f32; 4],
    pub tex_coords: [[f32; 4]; MAX_TEXTURE_UNITS],
    pub distance: f32,
}

impl Default for RasterPos {
    fn default() -> Self {
        RasterPos {
            valid: true,
            window: [0.0; 3],
            clip_w: 1.0,
            color: [1.0; 4],
            secondary: [0.0, 0.0, 0.0, 1.0],
            tex_coords: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            distance: 0.0,
        }
    }
}

impl Default for CurrentState {
    fn default() -> Self {
        CurrentState {
            color: [1.0; 4],
            secondary_color: [0.0, 0.0, 0.0, 1.0],
            normal: [0.0, 0.0, 1.0],
            tex_coords: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            fog_coord: 0.0,
            edge_flag: true,
            index: 1.0,
            raster: RasterPos::default(),
        }
    }
}
