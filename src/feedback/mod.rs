//! Feedback (GL 1.5 §5.3): in `GL_FEEDBACK` mode primitives are not
//! rasterized but described, token by token, in the caller's array.
//!
//! Contract:
//!
//! * **Takes** the feedback buffer and type from the C boundary (an
//!   [`ExternalArray`]), and from the vertex stage
//!   ([`crate::vertex::primitive`]) the primitives that survive clipping
//!   and culling, after flat shading and polygon mode, as [`Reported`]
//!   items; pixel rectangles (`glBitmap`, `glDrawPixels`, `glCopyPixels`)
//!   through [`Context::pixel_rectangle`]; `glPassThrough`.
//! * **Hands on** the values of table 5.3 to the caller's array: tokens
//!   (`GL_POINT_TOKEN`, `GL_LINE_TOKEN`/`GL_LINE_RESET_TOKEN` where the
//!   stipple counter restarts, `GL_POLYGON_TOKEN` with its vertex count,
//!   `GL_BITMAP_TOKEN`, `GL_DRAW_PIXEL_TOKEN`, `GL_COPY_PIXEL_TOKEN`,
//!   `GL_PASS_THROUGH_TOKEN`) as floats, each vertex as the type says
//!   (table 5.2): window x, y (and z), clip w for `GL_4D_COLOR_TEXTURE`,
//!   the RGBA colour in [0, 1], and texture unit 0's (s, t, r, q). Values
//!   that do not fit set the overflow flag (`glRenderMode` returns −1).
//! * **Reads and writes** [`crate::state::select::RenderModeState`]; reads
//!   the current raster position for pixel rectangles.
//! * Quads, quad strips and polygons are reported whole (one
//!   `GL_POLYGON_TOKEN` per polygon, with the vertices clipping leaves),
//!   not as the triangles the rasterizer draws.

use crate::context::Context;
use crate::ffi::boundary::ExternalArray;
use crate::ffi::enums::*;
use crate::ffi::types::GLenum;
use crate::state::GlResult;

/// One vertex as feedback describes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeedbackVertex {
    pub window: [f64; 3],
    /// The clip-coordinate w.
    pub w: f64,
    /// Normalised RGBA.
    pub color: [f32; 4],
    /// Texture unit 0's coordinates.
    pub tex: [f32; 4],
}

/// A primitive after clipping, culling and (in feedback) polygon mode.
#[derive(Clone, Debug)]
pub enum Reported {
    Point(FeedbackVertex),
    /// A segment, and whether the line stipple counter restarts at it.
    Line(FeedbackVertex, FeedbackVertex, bool),
    Polygon(Vec<FeedbackVertex>),
}

impl Reported {
    /// The window z of each vertex (what selection records).
    fn depths(&self) -> Vec<f64> {
        match self {
            Reported::Point(v) => vec![v.window[2]],
            Reported::Line(a, b, _) => vec![a.window[2], b.window[2]],
            Reported::Polygon(vs) => vs.iter().map(|v| v.window[2]).collect(),
        }
    }
}

/// Whether `ty` is a feedback type of table 5.2.
fn is_feedback_type(ty: GLenum) -> bool {
    matches!(ty, GL_2D | GL_3D | GL_3D_COLOR | GL_3D_COLOR_TEXTURE | GL_4D_COLOR_TEXTURE)
}

impl Context {
    /// `glFeedbackBuffer(n, type, buffer)`: `buffer` is `None` for NULL.
    pub fn feedback_buffer(&mut self, n: i32, ty: GLenum, buffer: Option<ExternalArray<f32>>) -> GlResult {
        if self.state.select.mode == GL_FEEDBACK {
            return Err(GL_INVALID_OPERATION);
        }
        if !is_feedback_type(ty) {
            return Err(GL_INVALID_ENUM);
        }
        if n < 0 {
            return Err(GL_INVALID_VALUE);
        }
        let f = &mut self.state.select.feedback;
        f.ty = ty;
        (f.output.buffer, f.output.size, f.output.specified) = (buffer, n, true);
        f.output.reset();
        Ok(())
    }

    /// `glPassThrough(token)`: a marker in the feedback stream.
    pub fn pass_through(&mut self, token: f32) -> GlResult {
        if self.state.select.mode == GL_FEEDBACK {
            let out = &mut self.state.select.feedback.output;
            out.push(GL_PASS_THROUGH_TOKEN as f32);
            out.push(token);
        }
        Ok(())
    }

    /// Primitives drawn in `GL_SELECT` or `GL_FEEDBACK` mode: hits, or
    /// tokens.
    pub fn report(&mut self, items: &[Reported]) {
        if self.state.select.mode == GL_SELECT {
            for item in items {
                self.select_hit(item.depths());
            }
            return;
        }
        for item in items {
            match item {
                Reported::Point(v) => {
                    self.feedback_token(GL_POINT_TOKEN);
                    self.feedback_vertex(v);
                }
                Reported::Line(a, b, reset) => {
                    self.feedback_token(if *reset { GL_LINE_RESET_TOKEN } else { GL_LINE_TOKEN });
                    self.feedback_vertex(a);
                    self.feedback_vertex(b);
                }
                Reported::Polygon(vs) => {
                    self.feedback_token(GL_POLYGON_TOKEN);
                    self.state.select.feedback.output.push(vs.len() as f32);
                    for v in vs {
                        self.feedback_vertex(v);
                    }
                }
            }
        }
    }

    /// A pixel rectangle command (`glBitmap` with `GL_BITMAP_TOKEN`,
    /// `glDrawPixels` with `GL_DRAW_PIXEL_TOKEN`, `glCopyPixels` with
    /// `GL_COPY_PIXEL_TOKEN`) is about to draw at the current raster
    /// position. Returns whether it should produce fragments: in
    /// `GL_RENDER` mode yes; in `GL_FEEDBACK` mode the token and the raster
    /// position's vertex are written (when the position is valid) and no;
    /// in `GL_SELECT` mode no (§5.2: only the raster position hits).
    /// `glBitmap` still moves the raster position afterwards.
    pub fn pixel_rectangle(&mut self, token: GLenum) -> bool {
        match self.state.select.mode {
            GL_FEEDBACK => {
                let r = &self.state.current.raster;
                if r.valid {
                    let v = FeedbackVertex { window: r.window, w: r.clip_w, color: r.color, tex: r.tex_coords[0] };
                    self.feedback_token(token);
                    self.feedback_vertex(&v);
                }
                false
            }
            GL_SELECT => false,
            _ => true,
        }
    }

    fn feedback_token(&mut self, token: GLenum) {
        self.state.select.feedback.output.push(token as f32);
    }

    /// One vertex in the layout of the feedback type (table 5.2).
    fn feedback_vertex(&mut self, v: &FeedbackVertex) {
        let f = &mut self.state.select.feedback;
        let [x, y, z] = v.window.map(|c| c as f32);
        let mut values: Vec<f32> = vec![x, y];
        match f.ty {
            GL_2D => {}
            GL_3D => values.push(z),
            GL_3D_COLOR => {
                values.push(z);
                values.extend_from_slice(&v.color);
            }
            GL_3D_COLOR_TEXTURE => {
                values.push(z);
                values.extend_from_slice(&v.color);
                values.extend_from_slice(&v.tex);
            }
            _ => {
                values.extend_from_slice(&[z, v.w as f32]);
                values.extend_from_slice(&v.color);
                values.extend_from_slice(&v.tex);
            }
        }
        for x in values {
            f.output.push(x);
        }
    }
}
