//! Display-list state (GL 1.5 §5.4, table 6.27 "list" rows): the defined
//! lists, the list under construction, `GL_LIST_BASE` and the current
//! nesting depth of `glCallList`.
//!
//! The commands a list holds are [`crate::list::Command`]s; this module only
//! keeps them. Executing and compiling are in [`crate::list`].

use std::collections::BTreeMap;
use std::sync::Arc;

use crate::list::Command;

/// `GL_MAX_LIST_NESTING` (§5.4: at least 64): how deep `glCallList` may
/// recurse; calls deeper than this are ignored.
pub const MAX_LIST_NESTING: u32 = 64;

/// Most display lists that may exist at once. `glGenLists` beyond it fails
/// with `GL_OUT_OF_MEMORY`, so an absurd range cannot exhaust memory.
pub const MAX_LISTS: usize = 1 << 20;

/// A list being built by `glNewList` (§5.4).
#[derive(Clone)]
pub struct Compiling {
    pub name: u32,
    /// `GL_COMPILE` or `GL_COMPILE_AND_EXECUTE`.
    pub mode: u32,
    pub commands: Vec<Command>,
}

#[derive(Clone, Default)]
pub struct ListState {
    /// Every list that exists, by name; an empty list is one `glGenLists`
    /// made and nothing has yet defined.
    pub objects: BTreeMap<u32, Arc<[Command]>>,
    pub compiling: Option<Compiling>,
    /// `GL_LIST_BASE`: the offset `glCallLists` adds to each name.
    pub base: u32,
    /// How many `glCallList`s are executing, one inside the other.
    pub depth: u32,
}

impl std::fmt::Debug for ListState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ListState")
            .field("lists", &self.objects.len())
            .field("compiling", &self.compiling.as_ref().map(|c| (c.name, c.mode, c.commands.len())))
            .field("base", &self.base)
            .field("depth", &self.depth)
            .finish()
    }
}

impl ListState {
    /// The first name of `range` consecutive unused names (§5.4 `glGenLists`),
    /// or `None` if no such run exists below 2³².
    pub fn free_run(&self, range: u32) -> Option<u32> {
        let mut start: u64 = 1;
        for &name in self.objects.keys() {
            if u64::from(name) >= start + u64::from(range) {
                break;
            }
            start = start.max(u64::from(name) + 1);
        }
        (start + u64::from(range) - 1 <= u64::from(u32::MAX)).then_some(start as u32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn free_run_finds_the_first_gap_wide_enough() {
        let mut s = ListState::default();
        let empty: Arc<[Command]> = Arc::from(Vec::new());
        for n in [1, 2, 5, 9] {
            s.objects.insert(n, empty.clone());
        }
        assert_eq!(s.free_run(1), Some(3));
        assert_eq!(s.free_run(2), Some(3));
        assert_eq!(s.free_run(3), Some(6));
        assert_eq!(s.free_run(4), Some(10));
        s.objects.insert(u32::MAX - 1, empty);
        assert_eq!(s.free_run(u32::MAX), None);
    }
}
