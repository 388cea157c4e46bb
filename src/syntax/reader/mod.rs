//! Reading a file's top-level items, one at a time and, for large files, on several
//! threads.
//!
//! Items are handed out one at a time so that a caller can evaluate each one and drop
//! it before the next: a large flat scene never holds its whole tree.
//!
//! A large file is cut into stretches at top-level line starts, and worker threads read
//! the stretches ahead of the caller, each with its own names table. A cut is only a
//! guess at where an item starts (a line start at depth 0 can be inside a `#declare`
//! written over several lines), so the caller accepts a stretch only when the reading
//! before it stopped at the stretch's first token, with nothing but blanks and comments
//! in between; otherwise it reads that stretch again itself, from where the reading
//! really stopped. Every parse starts at a token, so both ways parse from the same
//! places: the caller receives exactly the items (up to the first error) and the errors
//! of one sequential reading, on any number of threads.

use std::collections::VecDeque;

use pest::Parser as _;

use super::ast::{Item, ItemKind};
use super::balance::{self, Structure, block_comment_end};
use super::intern::Interner;
use super::{MAX_ERRORS, Rule, SceneParser, errors, fast, lower};
use crate::diag::{Diagnostic, FileId, Span};

mod parallel;

use parallel::{Parallel, Shared, StopOnDrop, StretchRead, cuts, read_ahead};

/// How a file is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ReadPlan {
    /// Threads reading stretches ahead of the caller; 0 or 1 reads on the caller's
    /// thread only.
    pub threads: usize,
    /// Roughly how many bytes one stretch holds.
    pub stretch_bytes: usize,
}

impl ReadPlan {
    /// Everything on the caller's thread.
    pub const SEQUENTIAL: ReadPlan = ReadPlan { threads: 0, stretch_bytes: usize::MAX };

    /// Several threads for files of more than a few stretches, when there are several
    /// cores (or `cores` of them, if given): one reader more than there are cores, since
    /// the caller's thread (which evaluates the items and frees them) keeps part of a
    /// core busy. On 2 cores that measured 2.3 to 2.7 s for a 21.7 MB flat scene,
    /// against 2.7 to 3.1 s with 2 readers and 3.9 to 4.2 s with none.
    pub fn for_len(len: usize, cores: Option<usize>) -> ReadPlan {
        const STRETCH_BYTES: usize = 256 << 10;
        let cores = cores.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
        if len < 4 * STRETCH_BYTES || cores < 2 {
            return ReadPlan::SEQUENTIAL;
        }
        ReadPlan { threads: (cores + 1).min(8), stretch_bytes: STRETCH_BYTES }
    }
}

/// Stack for each reading thread: the same as the caller's, since pest fails a parse
/// when its stack runs low, and a deeply nested item must fail the same way on any
/// thread.
const READER_STACK: usize = super::PARSE_STACK;

/// Stretches each worker may be ahead of the caller: enough that no worker waits while
/// another finishes a slow stretch, few enough to bound the memory held.
const READ_AHEAD: usize = 4;

/// Runs the structural scan on `text`, then calls `body` with the file's items. Returns
/// what `body` returned with the syntax errors found (none for a sound file); a file
/// that fails the structural scan is not read at all, and its errors are the `Err`.
pub fn read_items<T>(
    text: &str,
    file: FileId,
    plan: ReadPlan,
    body: impl FnOnce(&mut Items<'_>) -> T,
) -> Result<(T, Vec<Diagnostic>), Vec<Diagnostic>> {
    let structure = balance::check(text, file)?;
    let cuts = cuts(text, &structure, plan.stretch_bytes);
    if plan.threads < 2 || cuts.len() < 3 {
        return read_alone(text, file, &structure, body);
    }
    let workers = plan.threads.min(cuts.len() - 1);
    let shared = Shared::new(READ_AHEAD * workers);
    std::thread::scope(|scope| {
        // Stops the workers once the caller is done, even if it stopped early or
        // panicked: the scope waits for every worker.
        let _stop = StopOnDrop(&shared);
        let started = (0..workers)
            .filter(|_| {
                let (structure, cuts, shared) = (&structure, &cuts, &shared);
                std::thread::Builder::new()
                    .name("rayscene-read".into())
                    .stack_size(READER_STACK)
                    .spawn_scoped(scope, move || read_ahead(text, file, structure, cuts, shared))
                    .is_ok()
            })
            .count();
        // Any one worker reads every stretch in time; with none (the system refused
        // the threads), the caller reads alone.
        if started == 0 {
            return read_alone(text, file, &structure, body);
        }
        let mut items = Items::Parallel(Box::new(Parallel {
            text,
            file,
            structure: &structure,
            cuts: &cuts,
            shared: &shared,
            next: 0,
            pos: 0,
            ready: VecDeque::new(),
            pending: Vec::new(),
            errors: Vec::new(),
            exhausted: false,
        }));
        let result = body(&mut items);
        Ok((result, items.finish()))
    })
}

/// The items of a fragment of a file that starts at byte `base`: a region kept as text
/// until its conditions were known, or a macro body read when the macro is called. The
/// spans point into the file.
pub fn read_fragment(
    text: &str,
    file: FileId,
    base: usize,
    names: &mut Interner,
) -> Result<Vec<Item>, Vec<Diagnostic>> {
    let structure = balance::check_at(text, file, base)?;
    let mut items = Items::Sequential(Stretch { base, ..Stretch::new(text, file, &structure, 0, usize::MAX) });
    let mut out = Vec::new();
    while let Some(item) = items.next_item(names) {
        out.push(item);
    }
    let errors = items.finish();
    if errors.is_empty() { Ok(out) } else { Err(errors) }
}

/// [`read_items`] on the caller's thread only.
fn read_alone<T>(
    text: &str,
    file: FileId,
    structure: &Structure,
    body: impl FnOnce(&mut Items<'_>) -> T,
) -> Result<(T, Vec<Diagnostic>), Vec<Diagnostic>> {
    let mut items = Items::Sequential(Stretch::new(text, file, structure, 0, usize::MAX));
    let result = body(&mut items);
    Ok((result, items.finish()))
}

/// The top-level items of one file, in order.
pub enum Items<'t> {
    Sequential(Stretch<'t>),
    Parallel(Box<Parallel<'t>>),
}

impl Items<'_> {
    /// The next top-level item, or `None` at the end of the file (or after too many
    /// errors). A syntax error is recorded and reading resumes after it. Once there is
    /// an error, items may or may not still be handed out; callers must not use them.
    pub fn next_item(&mut self, names: &mut Interner) -> Option<Item> {
        match self {
            Items::Sequential(s) => s.next_item(names),
            Items::Parallel(p) => p.next_item(names),
        }
    }

    /// Whether a syntax error has been found before or in the last item returned.
    pub fn has_errors(&self) -> bool {
        match self {
            Items::Sequential(s) => !s.errors.is_empty(),
            Items::Parallel(p) => !p.errors.is_empty(),
        }
    }

    /// The syntax errors found.
    fn finish(self) -> Vec<Diagnostic> {
        match self {
            Items::Sequential(s) => s.errors,
            Items::Parallel(mut p) => {
                // Errors past the last item handed out only count if the caller read on.
                if p.exhausted {
                    p.take_pending_errors();
                }
                p.errors
            }
        }
    }
}

/// Reads items from `pos` until the reading reaches `limit`: the position of the next
/// stretch's cut, or past the end of the file.
pub struct Stretch<'t> {
    text: &'t str,
    file: FileId,
    /// Where `text` starts in the file: non-zero for a fragment read on its own.
    base: usize,
    structure: &'t Structure,
    pos: usize,
    limit: usize,
    errors: Vec<Diagnostic>,
    /// How many errors there were after each parse that added some: the lowering of one
    /// item can add several.
    group_ends: Vec<usize>,
}

impl<'t> Stretch<'t> {
    fn new(text: &'t str, file: FileId, structure: &'t Structure, pos: usize, limit: usize) -> Stretch<'t> {
        Stretch { text, file, base: 0, structure, pos, limit, errors: Vec::new(), group_ends: Vec::new() }
    }

    /// A top-level item kept as text until it is evaluated (see
    /// [`Structure::loose_regions`]), if one starts at `pos`.
    fn loose_region(&mut self) -> Option<Item> {
        let regions = &self.structure.loose_regions;
        let i = regions.partition_point(|&(_, end)| end <= self.pos);
        let &(start, end) = regions.get(i).filter(|&&(start, _)| start <= self.pos)?;
        self.pos = end;
        let span = Span::new(self.file, self.base + start, self.base + end);
        Some(Item { kind: ItemKind::Deferred(span), span })
    }

    fn next_item(&mut self, interner: &mut Interner) -> Option<Item> {
        while self.pos <= self.text.len() && self.errors.len() < MAX_ERRORS {
            // Every parse starts at a token, wherever the last one ended: pest words a
            // mistake at the very start differently when blanks come before it.
            self.pos = skip_trivia(self.text, self.pos);
            if self.pos >= self.limit {
                break;
            }
            if let Some(item) = self.loose_region() {
                return Some(item);
            }
            let item = self.parse_one(interner);
            if self.group_ends.last().copied().unwrap_or(0) != self.errors.len() {
                self.group_ends.push(self.errors.len());
            }
            if item.is_some() {
                return item;
            }
        }
        None
    }

    /// Parses and lowers the item at `pos`, or records the syntax error there and moves
    /// to where reading can resume.
    fn parse_one(&mut self, interner: &mut Interner) -> Option<Item> {
        let pos = self.pos;
        let mut lowerer =
            lower::Lowerer { file: self.file, offset: self.base + pos, interner, errors: &mut self.errors, depth: 0 };
        if let Some((item, len)) = fast::top_level_block(&self.text[pos..], &mut lowerer) {
            self.pos = pos + len;
            return Some(item);
        }
        self.parse_one_with_grammar(interner)
    }

    /// [`Stretch::parse_one`] by the grammar alone.
    fn parse_one_with_grammar(&mut self, interner: &mut Interner) -> Option<Item> {
        let pos = self.pos;
        match SceneParser::parse(Rule::scene_step, &self.text[pos..]) {
            Ok(mut pairs) => {
                let step = pairs.next().expect("scene_step matched");
                let Some(pair) = step.into_inner().find(|p| p.as_rule() != Rule::EOI) else {
                    self.pos = self.text.len() + 1;
                    return None;
                };
                self.pos = pos + pair.as_span().end();
                let mut lowerer = lower::Lowerer {
                    file: self.file,
                    offset: self.base + pos,
                    interner,
                    errors: &mut self.errors,
                    depth: 0,
                };
                lowerer.item(pair)
            }
            Err(err) => {
                let mut diag = errors::parse_error(&err, self.text, pos, self.file);
                let at = diag.span.map_or(pos, |s| s.start as usize);
                if let Some(s) = &mut diag.span {
                    s.start += self.base as u32;
                    s.end += self.base as u32;
                }
                self.errors.push(diag);
                // An item too large to read has no known end to resume after: the rest
                // of the stretch would only report the middle of it.
                let resume = if errors::is_work_exceeded(&err) { None } else { self.structure.resume_after(at) };
                self.pos = resume.unwrap_or(self.text.len() + 1);
                None
            }
        }
    }

    /// Reads the whole stretch with its own names table: the items before its first
    /// error, then its errors.
    fn read_all(mut self) -> StretchRead {
        let mut names = Interner::default();
        let mut items = Vec::new();
        while let Some(item) = self.next_item(&mut names) {
            if self.errors.is_empty() {
                items.push(item);
            }
        }
        let mut errors = self.errors.into_iter();
        let mut start = 0;
        let error_groups = self
            .group_ends
            .iter()
            .map(|&end| {
                let group = errors.by_ref().take(end - start).collect();
                start = end;
                group
            })
            .collect();
        StretchRead { items, error_groups, end: self.pos, names }
    }
}

/// The first token at or after `pos`: blanks and comments skipped, as the grammar skips
/// them between tokens.
fn skip_trivia(text: &str, mut pos: usize) -> usize {
    let bytes = text.as_bytes();
    loop {
        while pos < bytes.len() && matches!(bytes[pos], b' ' | b'\t'..=b'\r') {
            pos += 1;
        }
        match bytes.get(pos..pos + 2) {
            Some(b"//") => pos += bytes[pos..].iter().position(|&b| b == b'\n').unwrap_or(bytes.len() - pos),
            Some(b"/*") => match block_comment_end(bytes, pos) {
                Some(end) => pos = end,
                None => return pos,
            },
            _ => return pos,
        }
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;
    use crate::syntax::{parse, printer};

    /// The printed tree, or the errors, of one reading.
    fn read(text: &str, plan: ReadPlan) -> Result<String, Vec<Diagnostic>> {
        let mut names = Interner::default();
        parse(text, FileId(0), &mut names, plan).map(|ast| printer::print(&ast, &names))
    }

    /// Plans that cut at every top-level line start or nearly, on two and three threads.
    const SMALL_STRETCHES: [ReadPlan; 4] = [
        ReadPlan { threads: 2, stretch_bytes: 1 },
        ReadPlan { threads: 3, stretch_bytes: 1 },
        ReadPlan { threads: 2, stretch_bytes: 40 },
        ReadPlan { threads: 3, stretch_bytes: 300 },
    ];

    fn assert_same_as_sequential(name: &str, text: &str) {
        let sequential = read(text, ReadPlan::SEQUENTIAL);
        for plan in SMALL_STRETCHES {
            assert_eq!(read(text, plan), sequential, "{name} read with {plan:?}");
        }
    }

    fn scene_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                scene_files(&path, out);
            } else if path.extension().is_some_and(|e| e == "scn" || e == "pov" || e == "inc") {
                out.push(path);
            }
        }
    }

    /// Reads `text` item by item with the grammar, and at each top-level item also with
    /// the hand-written fast path: wherever the fast path takes an item, it must build the
    /// very same item (spans included), end where the grammar ends, and the grammar must
    /// find no error there. Returns how many items there were and how many it took.
    fn compare_fast_path(name: &str, text: &str) -> (usize, usize) {
        let Ok(structure) = balance::check(text, FileId(0)) else { return (0, 0) };
        let mut stretch = Stretch::new(text, FileId(0), &structure, 0, usize::MAX);
        let (mut items, mut taken) = (0, 0);
        let mut names = Interner::default();
        loop {
            stretch.pos = skip_trivia(text, stretch.pos);
            if stretch.pos >= text.len() || stretch.errors.len() >= MAX_ERRORS {
                break;
            }
            if stretch.loose_region().is_some() {
                continue;
            }
            let pos = stretch.pos;
            // One names table for both paths, so that both number a name alike.
            let mut fast_errors = Vec::new();
            let mut lowerer = lower::Lowerer {
                file: FileId(0),
                offset: pos,
                interner: &mut names,
                errors: &mut fast_errors,
                depth: 0,
            };
            let fast = fast::top_level_block(&text[pos..], &mut lowerer);
            let errors_before = stretch.errors.len();
            let slow = stretch.parse_one_with_grammar(&mut names);
            items += 1;
            let Some((fast_item, len)) = fast else { continue };
            taken += 1;
            let at = &text[pos..(pos + 60).min(text.len())];
            assert!(fast_errors.is_empty(), "{name} at {pos} ({at:?}): the fast path reported errors");
            assert_eq!(stretch.errors.len(), errors_before, "{name} at {pos} ({at:?}): the grammar finds an error");
            assert_eq!(format!("{:?}", Some(fast_item)), format!("{slow:?}"), "{name} at {pos} ({at:?})");
            assert_eq!(pos + len, stretch.pos, "{name} at {pos} ({at:?}): the item ends elsewhere");
        }
        (items, taken)
    }

    #[test]
    fn the_fast_path_builds_what_the_grammar_builds() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut files = Vec::new();
        for dir in ["scenes", "tests", "bench"] {
            scene_files(&root.join(dir), &mut files);
        }
        let (mut items, mut taken) = (0, 0);
        for path in &files {
            let Ok(text) = std::fs::read_to_string(path) else { continue };
            let (i, t) = compare_fast_path(&path.display().to_string(), &text);
            items += i;
            taken += t;
        }
        // The subset fixture is written to lie inside the fast path's subset throughout.
        let subset = std::fs::read_to_string(root.join("tests/fixtures/parse/ok/plain_blocks.scn")).unwrap();
        let (i, t) = compare_fast_path("plain_blocks.scn", &subset);
        assert!(i >= 10 && t == i, "plain_blocks.scn: {t} of {i} items taken");
        assert!(taken * 10 > items, "only {taken} of {items} items were taken by the fast path");
    }

    /// The subset fixture with random edits (characters dropped, doubled or swapped for
    /// ones that matter to the grammar): wherever the fast path still takes an item, it
    /// must agree with the grammar, and it must never panic.
    #[test]
    fn the_fast_path_agrees_with_the_grammar_on_edited_text() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(root.join("tests/fixtures/parse/ok/plain_blocks.scn")).unwrap();
        let bytes = text.as_bytes();
        const SPICE: &[u8] = b"{}<>,.-+*/()#\"; 1e9xX_ aZ";
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = |n: usize| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % n as u64) as usize
        };
        let (mut items, mut taken) = (0, 0);
        for round in 0..400 {
            let mut edited = bytes.to_vec();
            for _ in 0..1 + round % 4 {
                let at = next(edited.len());
                match next(3) {
                    0 => {
                        edited.remove(at);
                    }
                    1 => edited.insert(at, edited[at]),
                    _ => edited[at] = SPICE[next(SPICE.len())],
                }
            }
            let edited = String::from_utf8(edited).expect("ASCII stays ASCII");
            let (i, t) = compare_fast_path(&format!("edit {round}"), &edited);
            items += i;
            taken += t;
        }
        assert!(taken * 2 > items, "only {taken} of {items} edited items were taken by the fast path");
    }

    #[test]
    fn every_project_scene_reads_the_same_on_several_threads() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut files = Vec::new();
        for dir in ["scenes", "tests", "bench"] {
            scene_files(&root.join(dir), &mut files);
        }
        assert!(files.len() > 50, "only {} scene files found", files.len());
        for path in files {
            // The invalid UTF-8 fixture is refused before any reading.
            let Ok(text) = std::fs::read_to_string(&path) else { continue };
            assert_same_as_sequential(&path.display().to_string(), &text);
        }
        for (name, text) in crate::eval::BUILTIN_INCLUDES {
            assert_same_as_sequential(name, text);
        }
    }

    /// Items written over several lines, `;` after a block, comments across cuts, and
    /// errors: one, two in one item, and more than the report holds.
    #[test]
    fn cuts_inside_items_and_error_limits_read_the_same() {
        let mut text = String::new();
        for i in 0..360 {
            text.push_str(&format!("sphere {{ <{i}, 0, 0>, 1 pigment {{ rgb 1 }} }}\n"));
            match i % 6 {
                0 => text.push_str("#declare A = 1 +\n  2 +\n  3;\n"),
                1 => text.push_str("#declare S = sphere { 0, 1 }\n;\n"),
                2 => text.push_str("/* a comment\n   over lines */ #declare C = <1, 2,\n3>;\n"),
                3 => text.push_str("#macro M(X)\n  sphere { X, 0.1 }\n#end\nM(<1, 2, 3>)\n"),
                _ => text.push_str("union {\n  sphere { 0, 1 }\n  box { 0, 1 }\n}\n"),
            }
        }
        assert_same_as_sequential("valid", &text);
        assert!(read(&text, ReadPlan::SEQUENTIAL).is_ok());
        let mut with_errors = String::new();
        for (n, line) in text.lines().enumerate() {
            with_errors.push_str(line);
            with_errors.push('\n');
            if line.starts_with("sphere {") {
                match n % 7 {
                    2 => with_errors.push_str("sphere { 1.2.3, 4.5.6 }\n"),
                    5 => with_errors.push_str("sphere { , }\n"),
                    _ => {}
                }
            }
        }
        let errors = read(&with_errors, ReadPlan::SEQUENTIAL).unwrap_err();
        assert!(errors.len() >= MAX_ERRORS, "{} errors", errors.len());
        assert_same_as_sequential("with errors", &with_errors);

        // One error short of the limit, then an item with two: the reading stops after
        // that item, one past the limit.
        let mut over_the_limit = String::new();
        for i in 0..MAX_ERRORS + 4 {
            over_the_limit.push_str(if i == MAX_ERRORS - 1 { "sphere { 1.2.3, 4.5.6 }\n" } else { "sphere { , }\n" });
            over_the_limit.push_str("sphere { 0, 1 }\n");
        }
        assert_eq!(read(&over_the_limit, ReadPlan::SEQUENTIAL).unwrap_err().len(), MAX_ERRORS + 1);
        assert_same_as_sequential("over the limit", &over_the_limit);

        // Mistakes with no good item between them: the reading still stops at the limit.
        let in_a_row = "sphere { , }\n".repeat(MAX_ERRORS + 5);
        assert_eq!(read(&in_a_row, ReadPlan::SEQUENTIAL).unwrap_err().len(), MAX_ERRORS);
        assert_same_as_sequential("in a row", &in_a_row);
    }

    #[test]
    fn cuts_are_top_level_line_starts_at_least_a_stretch_apart() {
        let text = "a {\n b\n}\nc\nd { }\ne\n";
        let structure = balance::check(text, FileId(0)).unwrap();
        assert_eq!(cuts(text, &structure, 1), vec![0, 9, 11, 17, text.len() + 1]);
        assert_eq!(cuts(text, &structure, 10), vec![0, 11, text.len() + 1]);
        assert_eq!(cuts(text, &structure, 1000), vec![0, text.len() + 1]);
    }

    #[test]
    fn trivia_is_blanks_and_comments_as_the_grammar_skips_them() {
        let text = "a }  \n\t\x0b /* x /* y */ z */ // w\n b /* open";
        assert_eq!(skip_trivia(text, 0), 0);
        assert_eq!(skip_trivia(text, 3), text.find('b').unwrap());
        assert_eq!(skip_trivia(text, text.find('b').unwrap() + 1), text.find("/* open").unwrap());
        assert_eq!(skip_trivia(text, text.len()), text.len());
        assert_eq!(skip_trivia("x / y", 1), 2);
    }

    /// A mistake at the start of a line is worded the same whether the reading comes to
    /// it from the end of the line before or from a cut.
    #[test]
    fn a_mistake_right_after_a_cut_reads_the_same() {
        let text = "sphere { 0, 1 }\n;\nsphere { 0, 1 } // note\n= 2\nsphere { 0, 1 }\n";
        assert_same_as_sequential("after a cut", text);
        assert_eq!(read(text, ReadPlan::SEQUENTIAL).unwrap_err().len(), 2);
    }
}
