//! Lighting state (GL 1.5 §2.14.1–2.14.3, tables 6.9–6.11): light sources
//! (`glLight`), materials (`glMaterial`), the light model (`glLightModel`)
//! and colour material (`glColorMaterial`). Positions and spot directions
//! are stored in eye coordinates, transformed by the modelview matrix
//! current when they were given.

use glam::{Mat4, Vec3, Vec4};

use super::GlResult;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;

/// `GL_MAX_LIGHTS`.
pub const MAX_LIGHTS: usize = 8;

#[derive(Clone, Debug, PartialEq)]
pub struct Light {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    /// Eye coordinates.
    pub position: [f32; 4],
    /// Eye coordinates.
    pub spot_direction: [f32; 3],
    pub spot_exponent: f32,
    pub spot_cutoff: f32,
    /// Constant, linear and quadratic attenuation.
    pub attenuation: [f32; 3],
    pub enabled: bool,
}

impl Light {
    fn new(index: usize) -> Self {
        let on = if index == 0 { [1.0; 4] } else { [0.0, 0.0, 0.0, 1.0] };
        Light {
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: on,
            specular: on,
            position: [0.0, 0.0, 1.0, 0.0],
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
            enabled: false,
        }
    }
}

/// One face's material (table 6.9).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub emission: [f32; 4],
    pub shininess: f32,
    pub color_indexes: [f32; 3],
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
            color_indexes: [0.0, 1.0, 1.0],
        }
    }
}

#[derive(Clone, Debug)]
pub struct LightingState {
    pub enabled: bool,
    pub lights: Vec<Light>,
    /// `[front, back]`.
    pub material: [Material; 2],
    pub model_ambient: [f32; 4],
    pub local_viewer: bool,
    pub two_side: bool,
    /// `GL_SINGLE_COLOR` or `GL_SEPARATE_SPECULAR_COLOR`.
    pub color_control: GLenum,
    pub color_material: bool,
    pub color_material_face: GLenum,
    pub color_material_mode: GLenum,
}

impl Default for LightingState {
    fn default() -> Self {
        LightingState {
            enabled: false,
            lights: (0..MAX_LIGHTS).map(Light::new).collect(),
            material: [Material::default(); 2],
            model_ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
            two_side: false,
            color_control: GL_SINGLE_COLOR,
            color_material: false,
            color_material_face: GL_FRONT_AND_BACK,
            color_material_mode: GL_AMBIENT_AND_DIFFUSE,
        }
    }
}

/// The faces a `face` argument names: `[front, back]`.
pub fn faces(face: GLenum) -> GlResult<[bool; 2]> {
    match face {
        GL_FRONT => Ok([true, false]),
        GL_BACK => Ok([false, true]),
        GL_FRONT_AND_BACK => Ok([true, true]),
        _ => Err(GL_INVALID_ENUM),
    }
}

/// How many values `glMaterial`/`glGetMaterial` take for `pname`.
pub fn material_param_count(pname: GLenum) -> GlResult<usize> {
    Ok(match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE => 4,
        GL_SHININESS => 1,
        GL_COLOR_INDEXES => 3,
        _ => return Err(GL_INVALID_ENUM),
    })
}

/// How many values `glLightModel` takes for `pname`.
pub fn light_model_param_count(pname: GLenum) -> GlResult<usize> {
    Ok(match pname {
        GL_LIGHT_MODEL_AMBIENT => 4,
        GL_LIGHT_MODEL_LOCAL_VIEWER | GL_LIGHT_MODEL_TWO_SIDE | GL_LIGHT_MODEL_COLOR_CONTROL => 1,
        _ => return Err(GL_INVALID_ENUM),
    })
}

/// The index of `GL_LIGHTi`.
pub fn light_index(light: GLenum) -> GlResult<usize> {
    let i = light.wrapping_sub(GL_LIGHT0) as usize;
    if i < MAX_LIGHTS {
        Ok(i)
    } else {
        Err(GL_INVALID_ENUM)
    }
}

/// How many values `glLight`/`glGetLight` take for `pname`.
pub fn light_param_count(pname: GLenum) -> GlResult<usize> {
    Ok(match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_POSITION => 4,
        GL_SPOT_DIRECTION => 3,
        GL_SPOT_EXPONENT | GL_SPOT_CUTOFF | GL_CONSTANT_ATTENUATION | GL_LINEAR_ATTENUATION | GL_QUADRATIC_ATTENUATION => 1,
        _ => return Err(GL_INVALID_ENUM),
    })
}

impl Material {
    fn set(&mut self, pname: GLenum, v: &[f32]) {
        let four = || [v[0], v[1], v[2], v[3]];
        match pname {
            GL_AMBIENT => self.ambient = four(),
            GL_DIFFUSE => self.diffuse = four(),
            GL_SPECULAR => self.specular = four(),
            GL_EMISSION => self.emission = four(),
            GL_AMBIENT_AND_DIFFUSE => {
                self.ambient = four();
                self.diffuse = four();
            }
            GL_SHININESS => self.shininess = v[0],
            _ => self.color_indexes = [v[0], v[1], v[2]],
        }
    }

    fn get(&self, pname: GLenum) -> Vec<f32> {
        match pname {
            GL_AMBIENT => self.ambient.to_vec(),
            GL_DIFFUSE => self.diffuse.to_vec(),
            GL_SPECULAR => self.specular.to_vec(),
            GL_EMISSION => self.emission.to_vec(),
            GL_SHININESS => vec![self.shininess],
            _ => self.color_indexes.to_vec(),
        }
    }
}

impl LightingState {
    /// `glMaterial*v(face, pname, v)` (§2.14.2): shininess in [0, 128].
    pub fn set_material(&mut self, face: GLenum, pname: GLenum, v: &[f32]) -> GlResult {
        let which = faces(face)?;
        let n = material_param_count(pname)?;
        let Some(v) = v.get(..n) else { return Err(GL_INVALID_VALUE) };
        if pname == GL_SHININESS && !(0.0..=128.0).contains(&v[0]) {
            return Err(GL_INVALID_VALUE);
        }
        for (m, on) in self.material.iter_mut().zip(which) {
            if on {
                m.set(pname, v);
            }
        }
        Ok(())
    }

    /// `glGetMaterial*v(face, pname)`: face FRONT or BACK.
    pub fn get_material(&self, face: GLenum, pname: GLenum) -> GlResult<Vec<f32>> {
        let m = match face {
            GL_FRONT => &self.material[0],
            GL_BACK => &self.material[1],
            _ => return Err(GL_INVALID_ENUM),
        };
        if material_param_count(pname)? == 4 && pname == GL_AMBIENT_AND_DIFFUSE {
            return Err(GL_INVALID_ENUM);
        }
        Ok(m.get(pname))
    }

    /// `glLightModel*v(pname, v)`.
    pub fn set_light_model(&mut self, pname: GLenum, v: &[f32]) -> GlResult {
        let n = light_model_param_count(pname)?;
        let Some(v) = v.get(..n) else { return Err(GL_INVALID_VALUE) };
        match pname {
            GL_LIGHT_MODEL_AMBIENT => self.model_ambient = [v[0], v[1], v[2], v[3]],
            GL_LIGHT_MODEL_LOCAL_VIEWER => self.local_viewer = v[0] != 0.0,
            GL_LIGHT_MODEL_TWO_SIDE => self.two_side = v[0] != 0.0,
            _ => {
                let e = v[0] as GLenum;
                if v[0].fract() != 0.0 || !matches!(e, GL_SINGLE_COLOR | GL_SEPARATE_SPECULAR_COLOR) {
                    return Err(GL_INVALID_ENUM);
                }
                self.color_control = e;
            }
        }
        Ok(())
    }

    /// `glColorMaterial(face, mode)` (§2.14.3).
    pub fn set_color_material(&mut self, face: GLenum, mode: GLenum) -> GlResult {
        faces(face)?;
        if !matches!(mode, GL_EMISSION | GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_AMBIENT_AND_DIFFUSE) {
            return Err(GL_INVALID_ENUM);
        }
        self.color_material_face = face;
        self.color_material_mode = mode;
        Ok(())
    }

    /// With `GL_COLOR_MATERIAL` on, the tracked material parameters follow
    /// the current colour (§2.14.3).
    pub fn track_color(&mut self, color: [f32; 4]) {
        if self.color_material {
            let (face, mode) = (self.color_material_face, self.color_material_mode);
            // Both arguments were validated when they were set.
            let _ = self.set_material(face, mode, &color);
        }
    }

    /// `glLight*v(light, pname, v)`; `modelview` is the current modelview
    /// matrix, applied to positions (as points) and spot directions (by its
    /// upper 3 × 3) (§2.14.2).
    pub fn set(&mut self, light: GLenum, pname: GLenum, v: &[f32], modelview: &Mat4) -> GlResult {
        let i = light_index(light)?;
        let n = light_param_count(pname)?;
        let Some(v) = v.get(..n) else { return Err(GL_INVALID_VALUE) };
        let l = &mut self.lights[i];
        let four = || [v[0], v[1], v[2], v[3]];
        match pname {
            GL_AMBIENT => l.ambient = four(),
            GL_DIFFUSE => l.diffuse = four(),
            GL_SPECULAR => l.specular = four(),
            GL_POSITION => l.position = (*modelview * Vec4::from_array(four())).to_array(),
            GL_SPOT_DIRECTION => l.spot_direction = modelview.transform_vector3(Vec3::new(v[0], v[1], v[2])).to_array(),
            GL_SPOT_EXPONENT => {
                if !(0.0..=128.0).contains(&v[0]) {
                    return Err(GL_INVALID_VALUE);
                }
                l.spot_exponent = v[0];
            }
            GL_SPOT_CUTOFF => {
                if !((0.0..=90.0).contains(&v[0]) || v[0] == 180.0) {
                    return Err(GL_INVALID_VALUE);
                }
                l.spot_cutoff = v[0];
            }
            _ => {
                if !(v[0] >= 0.0) {
                    return Err(GL_INVALID_VALUE);
                }
                let k = match pname {
                    GL_CONSTANT_ATTENUATION => 0,
                    GL_LINEAR_ATTENUATION => 1,
                    _ => 2,
                };
                l.attenuation[k] = v[0];
            }
        }
        Ok(())
    }

    /// `glGetLight*v(light, pname)`.
    pub fn get(&self, light: GLenum, pname: GLenum) -> GlResult<Vec<f32>> {
        let l = &self.lights[light_index(light)?];
        light_param_count(pname)?;
        Ok(match pname {
            GL_AMBIENT => l.ambient.to_vec(),
            GL_DIFFUSE => l.diffuse.to_vec(),
            GL_SPECULAR => l.specular.to_vec(),
            GL_POSITION => l.position.to_vec(),
            GL_SPOT_DIRECTION => l.spot_direction.to_vec(),
            GL_SPOT_EXPONENT => vec![l.spot_exponent],
            GL_SPOT_CUTOFF => vec![l.spot_cutoff],
            GL_CONSTANT_ATTENUATION => vec![l.attenuation[0]],
            GL_LINEAR_ATTENUATION => vec![l.attenuation[1]],
            _ => vec![l.attenuation[2]],
        })
    }
}

impl crate::context::Context {
    pub fn light(&mut self, light: GLenum, pname: GLenum, v: &[f32]) -> GlResult {
        let mv = *self.state.transform.modelview.top();
        self.state.lighting.set(light, pname, v, &mv)
    }

    /// `glMaterial`, which may come between `glBegin` and `glEnd`: the
    /// block's vertices after it are lit with the new material (the block
    /// prepares its lighting again, [`crate::vertex::lighting::Lighting`]),
    /// those before it with the old one.
    pub fn material(&mut self, face: GLenum, pname: GLenum, v: &[f32]) -> GlResult {
        self.state.lighting.set_material(face, pname, v)?;
        if let Some(asm) = self.assembly.as_mut() {
            asm.light_waiting(&self.derived);
            asm.lighting = None;
        }
        Ok(())
    }
}
