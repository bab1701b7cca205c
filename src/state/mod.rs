//! GL state, as plain data grouped like the state tables of the OpenGL 1.5
//! specification (chapter 6). Setters validate their arguments and return
//! the GL error the spec names (`Err(GL_INVALID_ENUM)`, ...) with no effect;
//! each group marks what derived state it invalidates in [`Dirty`].
//!
//! Reads: nothing but itself. Hands on: the values that
//! [`crate::context::Context::validate`] turns into derived snapshots.

pub mod arrays;
pub mod attrib;
pub mod buffers;
pub mod current;
pub mod enable;
pub mod eval;
pub mod fog;
pub mod hints;
pub mod lighting;
pub mod lists;
pub mod names;
pub mod per_fragment;
pub mod pixel_store;
pub mod pixel_transfer;
pub mod queries;
pub mod rasterization;
pub mod select;
pub mod texture;
pub mod transform;

use crate::ffi::types::GLenum;

/// The result of a state change or query: the GL error on failure.
pub type GlResult<T = ()> = Result<T, GLenum>;

/// Bits of derived state that a change invalidates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Dirty(pub u32);

impl Dirty {
    /// Modelview or projection changed: the combined matrix is stale.
    pub const MATRIX: Dirty = Dirty(1);
    /// Anything the per-fragment snapshot reads changed.
    pub const FRAGMENT: Dirty = Dirty(2);
    /// Viewport or depth range changed.
    pub const VIEWPORT: Dirty = Dirty(4);
    pub const ALL: Dirty = Dirty(!0);

    pub fn contains(self, other: Dirty) -> bool {
        self.0 & other.0 != 0
    }
}

impl std::ops::BitOrAssign for Dirty {
    fn bitor_assign(&mut self, rhs: Dirty) {
        self.0 |= rhs.0;
    }
}

/// The whole client-visible GL state of a context.
#[derive(Clone, Debug)]
pub struct State {
    pub transform: transform::TransformState,
    pub current: current::CurrentState,
    pub rasterization: rasterization::RasterizationState,
    pub per_fragment: per_fragment::PerFragmentState,
    pub arrays: arrays::ArrayState,
    pub pixel_store: pixel_store::PixelStoreState,
    pub pixel_transfer: pixel_transfer::PixelTransferState,
    pub hints: hints::HintState,
    pub texture: texture::TextureState,
    pub lighting: lighting::LightingState,
    pub attrib: attrib::AttribStacks,
    pub buffers: buffers::BufferState,
    pub queries: queries::QueryState,
    pub fog: fog::FogState,
    pub lists: lists::ListState,
    pub eval: eval::EvalState,
    pub select: select::RenderModeState,
    pub dirty: Dirty,
}

impl State {
    /// The initial state of a new context (GL 1.5 chapter 6's "initial value"
    /// columns), for a framebuffer of `width` × `height`.
    pub fn new(width: i32, height: i32) -> Self {
        State {
            transform: transform::TransformState::new(width, height),
            current: current::CurrentState::default(),
            rasterization: rasterization::RasterizationState::default(),
            per_fragment: per_fragment::PerFragmentState::new(width, height),
            arrays: arrays::ArrayState::default(),
            pixel_store: pixel_store::PixelStoreState::default(),
            pixel_transfer: pixel_transfer::PixelTransferState::default(),
            hints: hints::HintState::default(),
            texture: texture::TextureState::default(),
            lighting: lighting::LightingState::default(),
            attrib: attrib::AttribStacks::default(),
            buffers: buffers::BufferState::default(),
            queries: queries::QueryState::default(),
            fog: fog::FogState::default(),
            lists: lists::ListState::default(),
            eval: eval::EvalState::default(),
            select: select::RenderModeState::default(),
            dirty: Dirty::ALL,
        }
    }
}
