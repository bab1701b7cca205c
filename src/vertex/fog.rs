//! The per-vertex half of fog (GL 1.5 §3.10): what a vertex's fog slot
//! ([`super::slot::FOG`]) carries, decided once per vertex so that the
//! fragment stage reads one interpolated value `c` whatever the source.
//!
//! Takes: the derived state, a vertex's object coordinates and the current
//! fog coordinate. Hands on: the value for `slot::FOG`. Reads:
//! [`Derived::fog_from_depth`] (set from `GL_FOG` and
//! `GL_FOG_COORD_SRC`) and the modelview.
//!
//! * `GL_FOG_COORD_SRC = GL_FOG_COORD`: the current fog coordinate
//!   (`glFogCoord`, or the fog-coordinate array), interpolated as is.
//! * `GL_FRAGMENT_DEPTH`: §3.10 defines `c` as the eye-coordinate distance
//!   from the eye to the fragment centre and allows an implementation to
//!   approximate it by the absolute eye z. softgl uses `|z_e|`, with
//!   `z_e` the third row of the modelview applied to the object
//!   coordinates (not divided by `w_e`, which is 1 for every vertex given
//!   with 2 or 3 coordinates and an affine modelview). `z_e` is linear in
//!   eye space, so its perspective-correct interpolation is exact for a
//!   primitive on one side of the eye plane.

use glam::DVec4;

use super::derived::Derived;
use crate::state::current::CurrentState;

/// The fog slot of a vertex at object coordinates `obj`: `|z_e|` when fog
/// is on with source `GL_FRAGMENT_DEPTH`, else the current fog coordinate
/// (which the fragment stage reads only when fog is on).
#[inline]
pub fn fog_coord_for_vertex(d: &Derived, obj: DVec4, cur: &CurrentState) -> f64 {
    if d.fog_from_depth {
        eye_z(d, obj).abs()
    } else {
        cur.fog_coord as f64
    }
}

/// `z_e` of object coordinates `obj`: row 3 of the modelview times `obj`.
#[inline]
fn eye_z(d: &Derived, obj: DVec4) -> f64 {
    d.modelview.row(2).dot(obj)
}

impl crate::context::Context {
    /// `glFogCoord` (GL 1.4 §2.7): sets the current fog coordinate.
    pub fn fog_coord(&mut self, c: f32) -> crate::state::GlResult {
        self.vertex_command(crate::vertex::immediate::VertexCommand::FogCoord(c))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{Mat4, Vec3};

    fn derived(modelview: Mat4, from_depth: bool) -> Derived {
        Derived { modelview: modelview.as_dmat4(), fog_from_depth: from_depth, ..Derived::default() }
    }

    fn at(d: &Derived, obj: [f64; 4], cur: &CurrentState) -> f64 {
        fog_coord_for_vertex(d, DVec4::from_array(obj), cur)
    }

    #[test]
    fn fog_coordinate_source_passes_the_current_coordinate() {
        let cur = CurrentState { fog_coord: -2.5, ..CurrentState::default() };
        let d = derived(Mat4::from_translation(Vec3::new(0.0, 0.0, -9.0)), false);
        assert_eq!(at(&d, [1.0, 2.0, 3.0, 1.0], &cur), -2.5);
    }

    #[test]
    fn fragment_depth_source_is_the_absolute_eye_z() {
        let cur = CurrentState { fog_coord: 100.0, ..CurrentState::default() };
        let mv = Mat4::from_translation(Vec3::new(4.0, 5.0, -9.0)) * Mat4::from_scale(Vec3::new(1.0, 1.0, 2.0));
        let d = derived(mv, true);
        // z_e = 2·z − 9.
        assert_eq!(at(&d, [7.0, 8.0, 1.5, 1.0], &cur), 6.0);
        assert_eq!(at(&d, [7.0, 8.0, 6.0, 1.0], &cur), 3.0);
        // Behind the eye (z_e > 0) the distance is still positive.
        assert_eq!(at(&d, [0.0, 0.0, 5.0, 1.0], &cur), 1.0);
    }

    #[test]
    fn eye_z_uses_the_third_row_of_a_rotated_modelview() {
        // A rotation of 90° about y maps object x onto eye −z.
        let mv = Mat4::from_rotation_y(std::f32::consts::FRAC_PI_2);
        let d = derived(mv, true);
        let c = at(&d, [3.0, 0.0, 0.0, 1.0], &CurrentState::default());
        assert!((c - 3.0).abs() < 1e-6, "{c}");
    }
}
