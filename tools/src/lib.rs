//! softgl's harness for real C programs.
//!
//! - [`cprog`] finds the repository and the built libraries, builds them on
//!   request, compiles a C program against softgl or against Mesa's
//!   libOSMesa, runs it in a chosen environment and collects the image it
//!   writes.
//! - [`images`] reads the programs' PAM/PPM output, reads and writes PNG,
//!   compares images with a per-channel tolerance, finds primitive edges and,
//!   on a mismatch, writes the expected, actual and diff PNGs side by side.
//! - [`bench`] is the arithmetic of `softgl-bench`: parsing what the scene
//!   programs print, medians, growth exponents, image error, Markdown.
//! - [`blend`] is the exact 8-bit reference for the blend functions the
//!   lecture uses (GL 1.5 §4.1.8 on values already rounded to 8 bits).
//! - [`steadiness`] times a fixed piece of work on every core at once, so
//!   that a benchmark run shows how steady the machine was while it ran.
//!
//! Nothing here panics on a failed build or run: errors come back as
//! [`cprog::Error`] with the command and its output, for the caller to report.

pub mod bench;
pub mod blend;
pub mod cprog;
pub mod images;
pub mod steadiness;
