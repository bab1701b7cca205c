//! softgl: OpenGL 1.x fixed function on the CPU, with the OSMesa offscreen API.
//!
//! The C ABI lives in [`ffi`]; everything below it is safe Rust, organised as
//! the GL pipeline (see `docs/ARCHITECTURE.md`):
//!
//! `ffi` → `context` → `state` → `vertex` → `clip` → `raster` → `fragment` →
//! `framebuffer`, with `pixels` for reads and `query` for `glGet*`.
#![allow(non_snake_case, non_upper_case_globals, non_camel_case_types, clippy::missing_safety_doc)]

pub mod ffi;
pub mod numeric;
pub mod cpu;

pub mod clip;
pub mod context;
pub mod eval;
pub mod feedback;
pub mod fragment;
pub mod framebuffer;
pub mod list;
pub mod osmesa;
pub mod pixels;
pub mod query;
pub mod raster;
pub mod select;
pub mod state;
pub mod texture;
pub mod vertex;

pub use ffi::*;
