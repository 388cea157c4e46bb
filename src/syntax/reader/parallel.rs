//! The parallel reading: worker threads read the stretches ahead of the caller, and
//! the caller takes each stretch's reading if it starts where its own reading stopped.

use std::collections::{BTreeMap, VecDeque};
use std::sync::{Condvar, Mutex, MutexGuard};

use super::{Stretch, skip_trivia};
use crate::diag::{Diagnostic, FileId};
use crate::syntax::MAX_ERRORS;
use crate::syntax::ast::Item;
use crate::syntax::balance::Structure;
use crate::syntax::intern::{Interner, Symbol};
use crate::syntax::remap;

/// What reading one stretch produced.
pub(super) struct StretchRead {
    /// The items before the stretch's first error.
    pub(super) items: Vec<Item>,
    /// The errors, grouped by the reading step that found them.
    pub(super) error_groups: Vec<Vec<Diagnostic>>,
    /// Where the reading stopped.
    pub(super) end: usize,
    /// The names the items' symbols refer to.
    pub(super) names: Interner,
}

/// The cuts between stretches: 0, then top-level line starts about `stretch_bytes`
/// apart, then one past the end of the file.
pub(super) fn cuts(text: &str, structure: &Structure, stretch_bytes: usize) -> Vec<usize> {
    let mut cuts = vec![0];
    let mut target = stretch_bytes;
    let line_starts = structure.resume_points.iter().copied().filter(|&p| p > 0 && text.as_bytes()[p - 1] == b'\n');
    for p in line_starts {
        if p >= target && p < text.len() {
            cuts.push(p);
            target = p.saturating_add(stretch_bytes);
        }
    }
    cuts.push(text.len() + 1);
    cuts
}

/// What the workers and the caller share: which stretch is next to read, and the
/// stretches read but not yet taken.
pub(super) struct Shared {
    state: Mutex<SharedState>,
    changed: Condvar,
    /// How far ahead of the caller the workers may read.
    window: usize,
}

pub(super) struct SharedState {
    next_to_read: usize,
    /// Stretches before this one have been taken by the caller.
    taken: usize,
    done: BTreeMap<usize, StretchRead>,
    cancelled: bool,
    /// A worker panicked: the stretch it was reading will never come.
    failed: bool,
}

impl Shared {
    pub(super) fn new(window: usize) -> Shared {
        let state = SharedState { next_to_read: 0, taken: 0, done: BTreeMap::new(), cancelled: false, failed: false };
        Shared { state: Mutex::new(state), changed: Condvar::new(), window }
    }

    fn lock(&self) -> MutexGuard<'_, SharedState> {
        // A worker that panicked has already failed the whole reading; the state itself
        // is never left half-updated.
        self.state.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    /// The next stretch for a worker to read, once it is within the window; `None` when
    /// there is nothing left or the reading was cancelled.
    fn claim(&self, stretches: usize) -> Option<usize> {
        let mut state = self.lock();
        loop {
            if state.cancelled || state.next_to_read >= stretches {
                return None;
            }
            if state.next_to_read < state.taken + self.window {
                state.next_to_read += 1;
                return Some(state.next_to_read - 1);
            }
            state = self.changed.wait(state).unwrap_or_else(|poisoned| poisoned.into_inner());
        }
    }

    fn deliver(&self, i: usize, read: StretchRead) {
        self.lock().done.insert(i, read);
        self.changed.notify_all();
    }

    /// Waits for stretch `i`, the next one the caller needs.
    fn take(&self, i: usize) -> StretchRead {
        let mut state = self.lock();
        loop {
            if let Some(read) = state.done.remove(&i) {
                state.taken = i + 1;
                self.changed.notify_all();
                return read;
            }
            assert!(!state.failed, "a reading thread failed");
            state = self.changed.wait(state).unwrap_or_else(|poisoned| poisoned.into_inner());
        }
    }

    fn cancel(&self) {
        self.lock().cancelled = true;
        self.changed.notify_all();
    }
}

/// Cancels the reading when dropped.
pub(super) struct StopOnDrop<'a>(pub(super) &'a Shared);

impl Drop for StopOnDrop<'_> {
    fn drop(&mut self) {
        self.0.cancel();
    }
}

/// Tells the caller when a worker unwinds, so that it fails instead of waiting forever.
pub(super) struct FailOnPanic<'a>(&'a Shared);

impl Drop for FailOnPanic<'_> {
    fn drop(&mut self) {
        if std::thread::panicking() {
            self.0.lock().failed = true;
            self.0.changed.notify_all();
        }
    }
}

/// A worker: reads whichever stretch is next until none is left.
pub(super) fn read_ahead(text: &str, file: FileId, structure: &Structure, cuts: &[usize], shared: &Shared) {
    let _report = FailOnPanic(shared);
    while let Some(i) = shared.claim(cuts.len() - 1) {
        let read = Stretch::new(text, file, structure, cuts[i], cuts[i + 1]).read_all();
        shared.deliver(i, read);
    }
}

/// The caller's side of a parallel reading.
pub struct Parallel<'t> {
    pub(super) text: &'t str,
    pub(super) file: FileId,
    pub(super) structure: &'t Structure,
    pub(super) cuts: &'t [usize],
    pub(super) shared: &'t Shared,
    /// The next stretch to take.
    pub(super) next: usize,
    /// Where the reading of the stretches taken so far stopped.
    pub(super) pos: usize,
    /// Items of the current stretch, all before any error.
    pub(super) ready: VecDeque<Item>,
    /// The current stretch's errors, which come after its ready items.
    pub(super) pending: Vec<Vec<Diagnostic>>,
    pub(super) errors: Vec<Diagnostic>,
    /// The caller has been told there are no more items.
    pub(super) exhausted: bool,
}

impl Parallel<'_> {
    pub(super) fn next_item(&mut self, names: &mut Interner) -> Option<Item> {
        loop {
            if let Some(item) = self.ready.pop_front() {
                return Some(item);
            }
            self.take_pending_errors();
            if self.errors.len() >= MAX_ERRORS || self.next + 1 >= self.cuts.len() {
                self.exhausted = true;
                return None;
            }
            let read = self.take_stretch();
            self.pos = read.end;
            if self.errors.is_empty() {
                self.ready.extend(in_scene_names(read.items, &read.names, names));
            }
            self.pending = read.error_groups;
        }
    }

    /// Moves the pending errors to the reported ones, stopping where a sequential
    /// reading would have stopped: at the first step that begins with too many.
    pub(super) fn take_pending_errors(&mut self) {
        for group in std::mem::take(&mut self.pending) {
            if self.errors.len() >= MAX_ERRORS {
                break;
            }
            self.errors.extend(group);
        }
    }

    /// The next stretch as a sequential reading would see it: the worker's reading if
    /// the reading so far stopped where the worker started (the same next token),
    /// otherwise a reading from where it did stop.
    fn take_stretch(&mut self) -> StretchRead {
        let i = self.next;
        self.next += 1;
        if skip_trivia(self.text, self.pos) == skip_trivia(self.text, self.cuts[i]) {
            return self.shared.take(i);
        }
        let read = Stretch::new(self.text, self.file, self.structure, self.pos, self.cuts[i + 1]).read_all();
        // The worker's reading is not needed, but taking it moves the read-ahead window.
        drop(self.shared.take(i));
        read
    }
}

/// The items with their symbols renumbered from the stretch's names to the scene's.
pub(super) fn in_scene_names(mut items: Vec<Item>, from: &Interner, to: &mut Interner) -> Vec<Item> {
    let map: Vec<Symbol> = (0..from.len()).map(|i| to.intern(from.name(Symbol(i as u32)))).collect();
    remap::remap_items(&mut items, &map);
    items
}
