//! Pixel transfer to and from client memory (GL 1.5 §3.6, §4.3):
//! `glReadPixels` packing with the pack pixel-store modes, and the
//! unpacking of client images (texture images) with the unpack modes.

pub mod copy;
pub mod format;
pub mod draw;
pub mod read;
pub mod transfer;
pub mod unpack;
