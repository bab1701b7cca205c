//! Evaluator state (GL 1.5 §5.1, table 6.34): the nine one- and nine
//! two-dimensional maps with their control points, orders and domains,
//! their enables, `GL_AUTO_NORMAL`, and the grids of `glMapGrid1`/`glMapGrid2`.
//!
//! Reads and writes nothing but itself; [`crate::eval`] validates the
//! commands and evaluates the maps.

use crate::ffi::enums::*;
use crate::ffi::types::GLenum;

/// `GL_MAX_EVAL_ORDER`.
pub const MAX_EVAL_ORDER: usize = crate::query::get::limits::MAX_EVAL_ORDER as usize;

/// Maps per dimension: `COLOR_4`, `INDEX`, `NORMAL`, `TEXTURE_COORD_1..4`,
/// `VERTEX_3`, `VERTEX_4`, in the order of their enumerants.
pub const MAP_COUNT: usize = 9;

/// What a map produces (table 5.1), by its offset from `GL_MAP1_COLOR_4`
/// or `GL_MAP2_COLOR_4`.
pub mod which {
    pub const COLOR_4: usize = 0;
    pub const INDEX: usize = 1;
    pub const NORMAL: usize = 2;
    pub const TEXTURE_COORD_1: usize = 3;
    pub const TEXTURE_COORD_4: usize = 6;
    pub const VERTEX_3: usize = 7;
    pub const VERTEX_4: usize = 8;
}

/// The map a `GL_MAP1_*` (`dims` 1) or `GL_MAP2_*` (`dims` 2) target names.
pub fn map_index(target: GLenum, dims: usize) -> Option<usize> {
    let first = if dims == 1 { GL_MAP1_COLOR_4 } else { GL_MAP2_COLOR_4 };
    let i = target.wrapping_sub(first) as usize;
    (i < MAP_COUNT).then_some(i)
}

/// The number of values `k` of each control point (table 5.1).
pub fn values_per_point(map: usize) -> usize {
    [4, 1, 3, 1, 2, 3, 4, 3, 4][map]
}

/// The initial control point of each map: the initial value of the
/// attribute it produces.
fn initial_point(map: usize) -> &'static [f64] {
    const P: [&[f64]; MAP_COUNT] = [&[1.0, 1.0, 1.0, 1.0], &[1.0], &[0.0, 0.0, 1.0], &[0.0], &[0.0, 0.0], &[0.0, 0.0, 0.0], &[0.0, 0.0, 0.0, 1.0], &[0.0, 0.0, 0.0], &[0.0, 0.0, 0.0, 1.0]];
    P[map]
}

/// One map: `order[0]` (u) and, for two-dimensional maps, `order[1]` (v)
/// control points of `k` values each, stored with u varying slowest, over
/// the domain `[u1, u2]` (× `[v1, v2]`).
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    pub order: [usize; 2],
    pub domain: [f64; 4],
    pub points: Vec<f64>,
}

impl Map {
    fn initial(map: usize) -> Self {
        Map { order: [1, 1], domain: [0.0, 1.0, 0.0, 1.0], points: initial_point(map).to_vec() }
    }
}

/// `glMapGrid1`/`glMapGrid2`: `n` (and `m`) segments over `[u1, u2]`
/// (and `[v1, v2]`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    pub segments: [i32; 2],
    pub domain: [f64; 4],
}

impl Default for Grid {
    fn default() -> Self {
        Grid { segments: [1, 1], domain: [0.0, 1.0, 0.0, 1.0] }
    }
}

/// The whole evaluator state; `GL_EVAL_BIT` saves all of it but the maps
/// themselves ([`EvalEnables`] and the grids).
#[derive(Clone, Debug)]
pub struct EvalState {
    pub map1: Vec<Map>,
    pub map2: Vec<Map>,
    pub enables: EvalEnables,
    pub grid1: Grid,
    pub grid2: Grid,
}

/// The evaluator enables (`GL_EVAL_BIT` and `GL_ENABLE_BIT`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EvalEnables {
    pub map1: [bool; MAP_COUNT],
    pub map2: [bool; MAP_COUNT],
    pub auto_normal: bool,
}

impl Default for EvalState {
    fn default() -> Self {
        EvalState {
            map1: (0..MAP_COUNT).map(Map::initial).collect(),
            map2: (0..MAP_COUNT).map(Map::initial).collect(),
            enables: EvalEnables::default(),
            grid1: Grid::default(),
            grid2: Grid::default(),
        }
    }
}

impl EvalState {
    /// The maps of dimension `dims` (1 or 2).
    pub fn maps(&self, dims: usize) -> &[Map] {
        if dims == 1 {
            &self.map1
        } else {
            &self.map2
        }
    }

    pub fn maps_mut(&mut self, dims: usize) -> &mut [Map] {
        if dims == 1 {
            &mut self.map1
        } else {
            &mut self.map2
        }
    }
}
