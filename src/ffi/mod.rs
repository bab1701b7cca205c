//! The C boundary. Every `extern "C"` function of the library is here, and
//! nothing else: each shim checks its pointers and sizes with the helpers of
//! [`boundary`] and calls one safe method of the current
//! [`Context`](crate::context::Context).
//!
//! Files are named for the header that declares what they define:
//! `gl_*.rs` → `include/GL/gl.h` (OpenGL 1.0–1.3 and ARB_multitexture),
//! `glext_*.rs` → `include/GL/glext.h` (OpenGL 1.4–1.5 and the ARB/EXT
//! extensions, prototypes under `GL_GLEXT_PROTOTYPES`), `osmesa.rs` →
//! `include/GL/osmesa.h`.

pub mod boundary;
pub mod enums;
pub mod ext_enums;
pub mod types;

pub mod gl_arrays;
pub mod gl_eval;
pub mod gl_fog;
pub mod gl_fragment;
pub mod gl_immediate;
pub mod gl_index;
pub mod gl_light;
pub mod gl_list;
pub mod gl_multitexture;
pub mod gl_pixel_transfer;
pub mod gl_query;
pub mod gl_raster_pos;
pub mod gl_rasterization;
pub mod gl_select;
pub mod gl_state;
pub mod gl_texture;
pub mod gl_texture_compression;
pub mod gl_texenv;
pub mod gl_texgen;
pub mod gl_transform;
pub mod glext_arrays;
pub mod glext_blend;
pub mod glext_buffer;
pub mod glext_multi_draw;
pub mod glext_multisample;
pub mod glext_point_parameters;
pub mod glext_query;
pub mod glext_window_pos;
pub mod glext_fog;
pub mod glext_secondary_color;
pub mod glext_texture;
pub mod osmesa;

pub use enums::*;
pub use ext_enums::*;
pub use types::*;

pub use gl_arrays::*;
pub use gl_eval::*;
pub use gl_fog::*;
pub use gl_fragment::*;
pub use gl_immediate::*;
pub use gl_index::*;
pub use gl_light::*;
pub use gl_list::*;
pub use gl_multitexture::*;
pub use gl_pixel_transfer::*;
pub use gl_query::*;
pub use gl_raster_pos::*;
pub use gl_rasterization::*;
pub use gl_select::*;
pub use gl_state::*;
pub use gl_texture::*;
pub use gl_texture_compression::*;
pub use gl_texenv::*;
pub use gl_texgen::*;
pub use gl_transform::*;
pub use glext_arrays::*;
pub use glext_blend::*;
pub use glext_buffer::*;
pub use glext_multi_draw::*;
pub use glext_multisample::*;
pub use glext_point_parameters::*;
pub use glext_query::*;
pub use glext_window_pos::*;
pub use glext_fog::*;
pub use glext_secondary_color::*;
pub use glext_texture::*;
pub use osmesa::*;
