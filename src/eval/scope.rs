//! Symbol tables with POV-Ray's rules.
//!
//! There is one global table and a stack of local tables, one per macro call and per
//! included file. Lookup goes from the innermost table outwards, so scoping is dynamic:
//! a macro sees its caller's locals. `#declare` overwrites the visible entry wherever it
//! lives and creates a global only for a new name; `#local` writes to the innermost
//! table. A macro parameter passed a bare identifier is a reference to the caller's
//! entry, so both `#declare` and `#local` of the parameter write through to it.

use super::value::Value;
use crate::syntax::intern::Symbol;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    Global(Symbol),
    Local { frame: usize, index: usize },
}

#[derive(Debug)]
enum Slot {
    Value(Value),
    /// A by-reference macro parameter; always points at a `Value` slot or a global.
    Ref(Location),
    /// Removed by `#undef`. Kept as a tombstone so that locations stay valid.
    Removed,
}

#[derive(Debug, Default)]
struct Frame {
    entries: Vec<(Symbol, Slot)>,
}

#[derive(Debug, Default)]
pub struct Scopes {
    globals: Vec<Option<Value>>,
    frames: Vec<Frame>,
    /// Incremented on every write; `written[sym]` holds the tick of the last write to a
    /// variable of that name, so a loop can tell whether its condition could change.
    tick: u64,
    written: Vec<u64>,
    /// The outermost table written to since the last [`Scopes::start_watch`]: 0 for the
    /// globals, i + 1 for local table i. A loop uses it to see whether an iteration
    /// changed anything that outlives it.
    lowest_written: usize,
}

impl Scopes {
    pub fn push_frame(&mut self) {
        self.frames.push(Frame::default());
    }

    pub fn pop_frame(&mut self) {
        self.frames.pop();
    }

    /// The innermost visible entry for `sym`, with references followed.
    pub fn find(&self, sym: Symbol) -> Option<Location> {
        for (fi, frame) in self.frames.iter().enumerate().rev() {
            for (ei, (s, slot)) in frame.entries.iter().enumerate().rev() {
                if *s != sym {
                    continue;
                }
                match slot {
                    Slot::Value(_) => return Some(Location::Local { frame: fi, index: ei }),
                    Slot::Ref(target) => return Some(*target),
                    Slot::Removed => {}
                }
            }
        }
        self.globals.get(sym.index()).and_then(Option::as_ref).map(|_| Location::Global(sym))
    }

    pub fn get(&self, sym: Symbol) -> Option<&Value> {
        if self.frames.is_empty() {
            return self.globals.get(sym.index()).and_then(Option::as_ref);
        }
        self.find(sym).and_then(|loc| self.get_at(loc))
    }

    pub fn get_at(&self, loc: Location) -> Option<&Value> {
        match loc {
            Location::Global(sym) => self.globals.get(sym.index()).and_then(Option::as_ref),
            Location::Local { frame, index } => match &self.frames.get(frame)?.entries.get(index)?.1 {
                Slot::Value(v) => Some(v),
                _ => None,
            },
        }
    }

    /// `#declare`: overwrite the visible entry, or create a global.
    pub fn declare(&mut self, sym: Symbol, value: Value) {
        let loc = self.find(sym).unwrap_or(Location::Global(sym));
        self.set_at(loc, sym, value);
    }

    /// `#local`: write to the innermost table (through a reference parameter if that is
    /// what the innermost table holds). At the top level it is the same as `#declare`.
    pub fn local(&mut self, sym: Symbol, value: Value) {
        let Some(frame) = self.frames.len().checked_sub(1) else {
            return self.set_at(Location::Global(sym), sym, value);
        };
        let found =
            self.frames[frame].entries.iter().rposition(|(s, slot)| *s == sym && !matches!(slot, Slot::Removed));
        let loc = match found.map(|i| &self.frames[frame].entries[i].1) {
            Some(Slot::Ref(target)) => *target,
            Some(_) => Location::Local { frame, index: found.unwrap() }, // `found` is Some here
            None => {
                self.frames[frame].entries.push((sym, Slot::Removed));
                Location::Local { frame, index: self.frames[frame].entries.len() - 1 }
            }
        };
        self.set_at(loc, sym, value);
    }

    /// Binds a macro parameter in the innermost table: a value, or a reference.
    pub fn bind(&mut self, sym: Symbol, value: Result<Value, Location>) {
        let slot = match value {
            Ok(v) => Slot::Value(v),
            Err(loc) => Slot::Ref(loc),
        };
        self.frames.last_mut().expect("bind: a macro frame is open").entries.push((sym, slot));
    }

    /// Writes `value` at `loc`. Writing the value already there changes nothing, and is
    /// not counted as a write: a loop whose iterations only store the same values again
    /// makes no progress.
    pub fn set_at(&mut self, loc: Location, sym: Symbol, value: Value) {
        if self.get_at(loc).is_some_and(|old| old.same_as(&value)) {
            return;
        }
        self.tick += 1;
        self.mark(sym);
        match loc {
            Location::Global(g) => {
                self.mark(g);
                self.lowest_written = 0;
                if self.globals.len() <= g.index() {
                    self.globals.resize_with(g.index() + 1, || None);
                }
                self.globals[g.index()] = Some(value);
            }
            Location::Local { frame, index } => {
                let entry = &mut self.frames[frame].entries[index];
                let target = entry.0;
                entry.1 = Slot::Value(value);
                self.mark(target);
                self.lowest_written = self.lowest_written.min(frame + 1);
            }
        }
    }

    fn mark(&mut self, sym: Symbol) {
        if self.written.len() <= sym.index() {
            self.written.resize(sym.index() + 1, 0);
        }
        self.written[sym.index()] = self.tick;
    }

    /// `#undef`: removes the innermost visible entry; an outer one of the same name
    /// becomes visible again. Returns false if nothing was defined.
    pub fn undef(&mut self, sym: Symbol) -> bool {
        self.tick += 1;
        self.mark(sym);
        self.lowest_written = 0;
        for frame in self.frames.iter_mut().rev() {
            if let Some((_, slot)) =
                frame.entries.iter_mut().rev().find(|(s, slot)| *s == sym && !matches!(slot, Slot::Removed))
            {
                *slot = Slot::Removed;
                return true;
            }
        }
        match self.globals.get_mut(sym.index()) {
            Some(v @ Some(_)) => {
                *v = None;
                true
            }
            _ => false,
        }
    }

    /// Removes a global, whatever locals of the name there are (a file identifier is
    /// always global).
    pub fn undef_global(&mut self, sym: Symbol) {
        self.tick += 1;
        self.mark(sym);
        self.lowest_written = 0;
        if let Some(v) = self.globals.get_mut(sym.index()) {
            *v = None;
        }
    }

    /// Marks a change to state outside every table (a random stream advancing).
    pub fn note_global_change(&mut self) {
        self.tick += 1;
        self.lowest_written = 0;
    }

    /// Starts watching for writes; returns the previous watch, for [`Scopes::end_watch`].
    pub fn start_watch(&mut self) -> usize {
        std::mem::replace(&mut self.lowest_written, usize::MAX)
    }

    /// Whether anything written since `start_watch` outlives the current tables (is in
    /// the globals or a table that is open now); restores the enclosing watch.
    pub fn end_watch(&mut self, previous: usize) -> bool {
        let lowest = self.lowest_written;
        self.lowest_written = previous.min(lowest);
        lowest <= self.frames.len()
    }

    pub fn tick(&self) -> u64 {
        self.tick
    }

    /// Whether any of `syms` was written after `since`.
    pub fn written_since(&self, syms: &[Symbol], since: u64) -> bool {
        syms.iter().any(|s| self.written.get(s.index()).is_some_and(|&t| t > since))
    }

    /// Bytes of the strings held by any table, each shared string counted once.
    pub fn string_bytes(&self) -> usize {
        let mut seen = std::collections::HashSet::new();
        let globals = self.globals.iter().flatten();
        let locals = self.frames.iter().flat_map(|f| &f.entries).filter_map(|(_, slot)| match slot {
            Slot::Value(v) => Some(v),
            _ => None,
        });
        globals
            .chain(locals)
            .filter_map(|v| match v {
                Value::Str(s) if seen.insert(s.as_ptr()) => Some(s.len()),
                _ => None,
            })
            .sum()
    }

    /// Every visible name, innermost first, for "did you mean" suggestions.
    pub fn visible(&self) -> Vec<Symbol> {
        let mut out = Vec::new();
        for frame in self.frames.iter().rev() {
            out.extend(frame.entries.iter().filter(|(_, s)| !matches!(s, Slot::Removed)).map(|(s, _)| *s));
        }
        out.extend(self.globals.iter().enumerate().filter(|(_, v)| v.is_some()).map(|(i, _)| Symbol(i as u32)));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(v: &Option<&Value>) -> f64 {
        match v {
            Some(Value::Float(x)) => *x,
            other => panic!("not a float: {other:?}"),
        }
    }

    #[test]
    fn declare_overwrites_the_visible_local() {
        let (a, b) = (Symbol(0), Symbol(1));
        let mut s = Scopes::default();
        s.declare(a, Value::Float(1.0));
        s.push_frame();
        s.local(a, Value::Float(2.0));
        s.declare(a, Value::Float(3.0)); // hits the local
        s.declare(b, Value::Float(4.0)); // new name: global
        assert_eq!(f(&s.get(a)), 3.0);
        s.pop_frame();
        assert_eq!(f(&s.get(a)), 1.0);
        assert_eq!(f(&s.get(b)), 4.0);
    }

    #[test]
    fn reference_parameters_write_through() {
        let (q, p) = (Symbol(0), Symbol(1));
        let mut s = Scopes::default();
        s.declare(q, Value::Float(1.0));
        let target = s.find(q).unwrap();
        s.push_frame();
        s.bind(p, Err(target));
        s.local(p, Value::Float(5.0));
        assert_eq!(f(&s.get(p)), 5.0);
        s.pop_frame();
        assert_eq!(f(&s.get(q)), 5.0);
    }

    #[test]
    fn writing_the_same_value_again_is_no_write() {
        let a = Symbol(0);
        let mut s = Scopes::default();
        s.declare(a, Value::Float(1.0));
        let before = s.tick();
        let watch = s.start_watch();
        s.declare(a, Value::Float(1.0));
        assert!(!s.written_since(&[a], before));
        assert!(!s.end_watch(watch));
        s.declare(a, Value::Float(2.0));
        assert!(s.written_since(&[a], before));
    }

    #[test]
    fn shared_strings_are_counted_once() {
        let mut s = Scopes::default();
        let text: std::sync::Arc<str> = "x".repeat(100).into();
        s.declare(Symbol(0), Value::Str(text.clone()));
        s.push_frame();
        s.local(Symbol(1), Value::Str(text));
        s.local(Symbol(2), Value::Str("y".repeat(10).into()));
        assert_eq!(s.string_bytes(), 110);
        s.pop_frame();
        assert_eq!(s.string_bytes(), 100);
    }

    #[test]
    fn undef_uncovers_the_outer_entry() {
        let a = Symbol(0);
        let mut s = Scopes::default();
        s.declare(a, Value::Float(1.0));
        s.push_frame();
        s.local(a, Value::Float(2.0));
        assert!(s.undef(a));
        assert_eq!(f(&s.get(a)), 1.0);
        assert!(s.undef(a));
        assert!(s.get(a).is_none());
        assert!(!s.undef(a));
    }
}
