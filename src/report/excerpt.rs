//! The part of a source file a report shows: a few lines around each label, each line
//! clipped to a window around the labels, as miette [`SourceCode`].
//!
//! miette is never handed a whole file. It would print every line between two labels
//! that it judges close (and it judges by a line count that includes everything before
//! them), and it panics on a label past column 65,535. So the excerpt holds only the
//! lines to show, grouped in regions (one per cluster of nearby labels), and reports
//! the original line and column numbers. Every line break (LF, CRLF or a lone CR, which
//! old Mac files use and POV-Ray reads as a newline) becomes LF, so miette counts lines
//! as the scene language does, and control characters become visible escapes.
//!
//! Offsets handed to miette are excerpt offsets: region after region, one byte apart,
//! so that no offset belongs to two regions.

use miette::{MietteError, MietteSpanContents, SourceCode, SourceSpan, SpanContents};

use super::text::{Shown, shown};

/// Lines shown before and after a label, as miette's default.
const CONTEXT_LINES: usize = 1;

/// A label covering more lines than this is cut at the end of its first line.
const MAX_LABEL_LINES: usize = 6;

/// Lines longer than this many characters are clipped to a window of this width...
const WINDOW_CHARS: usize = 240;

/// ...which starts this many characters before the leftmost label.
const WINDOW_LEAD: usize = 80;

/// A byte range of the original text to label.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Range {
    pub start: usize,
    pub end: usize,
}

/// Lines of one file prepared for miette.
#[derive(Debug)]
pub struct Excerpt {
    name: String,
    regions: Vec<Region>,
    /// The original 0-based column (in characters) of each label start, by excerpt
    /// offset, for the `file:line:column` header.
    columns: Vec<(usize, usize)>,
}

/// Consecutive lines of the original, as shown.
#[derive(Debug)]
struct Region {
    /// The excerpt offset of the region's first byte.
    base: usize,
    /// The original 0-based line number of its first line.
    first_line: usize,
    /// How many lines it has.
    lines: usize,
    text: String,
}

impl Excerpt {
    /// The excerpt of `text` (named `name`) that shows `ranges`, and each range as an
    /// excerpt span.
    pub fn new(name: String, text: &str, ranges: &[Range]) -> (Excerpt, Vec<SourceSpan>) {
        let b = text.as_bytes();
        let labels: Vec<Placed> = ranges.iter().map(|r| Placed::new(text, *r)).collect();
        let mut order: Vec<usize> = (0..labels.len()).collect();
        order.sort_by_key(|&i| (labels[i].line, labels[i].range.start));
        let mut excerpt = Excerpt { name, regions: Vec::new(), columns: Vec::new() };
        let mut spans = vec![SourceSpan::new(0.into(), 0); labels.len()];
        let mut base = 0;
        for group in clusters(&labels, &order) {
            let region = RegionBuilder::new(b, text, &labels, &group);
            let (region_text, mapped) = region.render();
            for (&i, (start, end)) in group.iter().zip(mapped) {
                spans[i] = SourceSpan::new((base + start).into(), end - start);
                excerpt.columns.push((base + start, labels[i].column(text)));
            }
            let len = region_text.len();
            let lines = region.lines.len();
            excerpt.regions.push(Region { base, first_line: region.first_line, lines, text: region_text });
            base += len + 1;
        }
        (excerpt, spans)
    }

    fn region_at(&self, offset: usize) -> Option<&Region> {
        self.regions.iter().rev().find(|r| r.base <= offset)
    }
}

impl SourceCode for Excerpt {
    fn read_span<'a>(
        &'a self,
        span: &SourceSpan,
        context_lines_before: usize,
        context_lines_after: usize,
    ) -> Result<Box<dyn SpanContents<'a> + 'a>, MietteError> {
        let region = self.region_at(span.offset()).ok_or(MietteError::OutOfBounds)?;
        let local_start = span.offset() - region.base;
        if local_start + span.len() > region.text.len() {
            return Err(MietteError::OutOfBounds);
        }
        let local = SourceSpan::new(local_start.into(), span.len());
        let c = region.text.read_span(&local, context_lines_before, context_lines_after)?;
        let column = match self.columns.iter().find(|(o, _)| *o == span.offset()) {
            Some(&(_, column)) if context_lines_before == 0 => column,
            _ => c.column(),
        };
        // miette joins two labels' snippets when the first one's line plus its line
        // count reaches the second one's line: the region's line count joins every
        // snippet of one region, and a joined span across regions cannot be read.
        Ok(Box::new(MietteSpanContents::new_named(
            self.name.clone(),
            c.data(),
            SourceSpan::new((c.span().offset() + region.base).into(), c.span().len()),
            c.line() + region.first_line,
            column,
            region.lines,
        )))
    }
}

/// A label range located in the original text.
#[derive(Clone, Copy, Debug)]
struct Placed {
    range: Range,
    /// 0-based line of the start, and where that line starts.
    line: usize,
    line_start: usize,
    end_line: usize,
}

impl Placed {
    fn new(text: &str, r: Range) -> Placed {
        let start = floor_boundary(text, r.start.min(text.len()));
        let end = ceil_boundary(text, r.end.clamp(start, text.len()));
        let (line, line_start) = locate(text.as_bytes(), start, (0, 0));
        let (end_line, _) = locate(text.as_bytes(), end, (line, line_start));
        let mut placed = Placed { range: Range { start, end }, line, line_start, end_line };
        if end_line - line >= MAX_LABEL_LINES {
            // A label over a whole block: its first line says where it is.
            placed.range.end = line_bounds(text.as_bytes(), line_start).0.max(start);
            placed.end_line = line;
        }
        placed
    }

    /// The 0-based column of the start, in characters.
    fn column(&self, text: &str) -> usize {
        text[self.line_start..self.range.start].chars().count()
    }
}

/// Groups labels (in `order`, by line) whose shown lines overlap, touch, or have one
/// line between them (which is then shown too, as miette joins such snippets).
fn clusters(labels: &[Placed], order: &[usize]) -> Vec<Vec<usize>> {
    // Each group with the last line it shows.
    let mut groups: Vec<(Vec<usize>, usize)> = Vec::new();
    for &i in order {
        let first = labels[i].line.saturating_sub(CONTEXT_LINES);
        let last = labels[i].end_line + CONTEXT_LINES;
        match groups.last_mut() {
            Some((group, end)) if first <= *end + 2 => {
                group.push(i);
                *end = (*end).max(last);
            }
            _ => groups.push((vec![i], last)),
        }
    }
    groups.into_iter().map(|(group, _)| group).collect()
}

/// One original line as shown: its bytes, the character window, and how offsets in it
/// map to the excerpt.
struct ShownLine {
    content: (usize, usize),
    has_break: bool,
    /// (original offset, region offset) for each shown character and the end of the
    /// window, ascending.
    map: Vec<(usize, usize)>,
    /// The region offset just after the shown content (an ellipsis included).
    after: usize,
}

struct RegionBuilder<'t> {
    text: &'t str,
    labels: Vec<Placed>,
    first_line: usize,
    /// (start, content end, next line start) of every line of the region.
    lines: Vec<(usize, usize, Option<usize>)>,
}

impl<'t> RegionBuilder<'t> {
    fn new(b: &[u8], text: &'t str, all: &[Placed], group: &[usize]) -> RegionBuilder<'t> {
        let labels: Vec<Placed> = group.iter().map(|&i| all[i]).collect();
        let top = labels.iter().min_by_key(|l| l.line).copied().expect("a region has a label");
        let last = labels.iter().map(|l| l.end_line).max().unwrap_or(top.line) + CONTEXT_LINES;
        let (mut first_line, mut start) = (top.line, top.line_start);
        for _ in 0..CONTEXT_LINES {
            if start > 0 {
                start = prev_line_start(b, start);
                first_line -= 1;
            }
        }
        let mut lines = Vec::new();
        let mut at = Some(start);
        for _ in first_line..=last {
            let Some(s) = at else { break };
            let (end, next) = line_bounds(b, s);
            lines.push((s, end, next));
            at = next;
        }
        RegionBuilder { text, labels, first_line, lines }
    }

    /// The characters shown of the line from `s` to `e`: all of them, unless there are
    /// too many; then a window starting a little before the line's leftmost label end.
    fn window(&self, (s, e): (usize, usize)) -> (usize, usize) {
        if self.text[s..e].chars().nth(WINDOW_CHARS).is_none() {
            return (0, usize::MAX);
        }
        let ends = self.labels.iter().flat_map(|l| [l.range.start, l.range.end]).filter(|&o| (s..=e).contains(&o));
        let left = ends.map(|o| self.text[s..o].chars().count()).min().unwrap_or(0);
        let start = left.saturating_sub(WINDOW_LEAD);
        (start, start + WINDOW_CHARS)
    }

    /// The region's text, and each label's (start, end) in it.
    fn render(&self) -> (String, Vec<(usize, usize)>) {
        let mut out = String::new();
        let shown: Vec<ShownLine> = self
            .lines
            .iter()
            .map(|&(s, e, next)| render_line(&mut out, self.text, (s, e), next.is_some(), self.window((s, e))))
            .collect();
        let map = |offset: usize| {
            let line = self.lines.partition_point(|&(s, _, _)| s <= offset).saturating_sub(1);
            shown.get(line).map_or(out.len(), |l| l.map_offset(offset))
        };
        let spans = self
            .labels
            .iter()
            .map(|l| {
                let start = map(l.range.start);
                (start, map(l.range.end).max(start))
            })
            .collect();
        (out, spans)
    }
}

/// Appends one line, clipped to `window` (in characters), to `out`.
fn render_line(
    out: &mut String,
    text: &str,
    (s, e): (usize, usize),
    has_break: bool,
    window: (usize, usize),
) -> ShownLine {
    let mut map = Vec::new();
    let mut chars = text[s..e].char_indices().skip(window.0).peekable();
    if window.0 > 0 && s < e {
        out.push('…');
    }
    for _ in window.0..window.1 {
        let Some((i, c)) = chars.next() else { break };
        map.push((s + i, out.len()));
        match shown(c) {
            Shown::Char(c) => out.push(c),
            Shown::Escape(esc) => out.push_str(&esc),
        }
    }
    let window_end = chars.peek().map_or(e, |&(i, _)| s + i);
    map.push((window_end, out.len()));
    if window_end < e {
        out.push('…');
    }
    let after = out.len();
    if has_break {
        out.push('\n');
    }
    ShownLine { content: (s, e), has_break, map, after }
}

impl ShownLine {
    /// Where an original offset on this line lands in the region.
    fn map_offset(&self, offset: usize) -> usize {
        if offset > self.content.1 {
            // In the line break, which is one `\n` in the excerpt.
            return self.after + usize::from(self.has_break);
        }
        if offset >= self.content.1 {
            return self.after;
        }
        let i = self.map.partition_point(|&(o, _)| o <= offset);
        self.map[i.saturating_sub(1)].1
    }
}

/// The 0-based line of `offset` and the start of that line, counting from `from` (a
/// line start at or before `offset` and its line number). LF, CRLF and a lone CR each
/// end a line.
fn locate(b: &[u8], offset: usize, from: (usize, usize)) -> (usize, usize) {
    let (mut line, mut start) = from;
    for i in from.1..offset.min(b.len()) {
        let breaks = match b[i] {
            b'\n' => true,
            b'\r' => b.get(i + 1) != Some(&b'\n'),
            _ => false,
        };
        if breaks {
            line += 1;
            start = i + 1;
        }
    }
    (line, start)
}

/// The end of the line starting at `start` (before its break) and the start of the
/// next line, if there is one.
fn line_bounds(b: &[u8], start: usize) -> (usize, Option<usize>) {
    match b[start..].iter().position(|&c| c == b'\n' || c == b'\r') {
        None => (b.len(), None),
        Some(i) => {
            let end = start + i;
            let crlf = b[end] == b'\r' && b.get(end + 1) == Some(&b'\n');
            (end, Some(end + 1 + usize::from(crlf)))
        }
    }
}

/// The start of the line before the one starting at `start` (> 0).
fn prev_line_start(b: &[u8], start: usize) -> usize {
    let mut i = start - 1;
    if i > 0 && b[i] == b'\n' && b[i - 1] == b'\r' {
        i -= 1;
    }
    while i > 0 && b[i - 1] != b'\n' && b[i - 1] != b'\r' {
        i -= 1;
    }
    i
}

/// The nearest character boundary at or after `i` (at most the end).
fn ceil_boundary(text: &str, mut i: usize) -> usize {
    while !text.is_char_boundary(i) {
        i += 1;
    }
    i
}

/// The nearest character boundary at or before `i`.
fn floor_boundary(text: &str, mut i: usize) -> usize {
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(e: &Excerpt, span: SourceSpan) -> (String, usize, usize) {
        let c = e.read_span(&span, 0, 0).unwrap();
        (String::from_utf8_lossy(c.data()).into_owned(), c.line(), c.column())
    }

    #[test]
    fn lines_end_at_lf_crlf_and_lone_cr() {
        let text = "a\nb\r\nc\rd";
        assert_eq!(locate(text.as_bytes(), text.find('d').unwrap(), (0, 0)), (3, 7));
        assert_eq!(line_bounds(text.as_bytes(), 2), (3, Some(5)));
        assert_eq!(prev_line_start(text.as_bytes(), 5), 2);
        let (e, spans) = Excerpt::new("f".into(), text, &[Range { start: 7, end: 8 }]);
        assert_eq!(e.regions[0].text, "c\nd");
        assert_eq!(read(&e, spans[0]), ("d".into(), 3, 0));
    }

    #[test]
    fn long_lines_are_clipped_around_the_label_with_the_true_column() {
        let text = format!("x\n{}HERE{}\ny", "a".repeat(100_000), "b".repeat(100_000));
        let at = text.find("HERE").unwrap();
        let (e, spans) = Excerpt::new("f".into(), &text, &[Range { start: at, end: at + 4 }]);
        let shown = &e.regions[0].text;
        assert!(shown.len() < 3 * WINDOW_CHARS, "{} bytes shown", shown.len());
        assert!(shown.contains("…aaaa") && shown.contains("HEREbbb") && shown.contains("b…"), "{shown}");
        assert_eq!(read(&e, spans[0]), ("HERE".into(), 1, 100_000));
    }

    #[test]
    fn distant_labels_get_regions_of_their_own() {
        let text: String = (0..5000).map(|i| format!("line {i}\n")).collect();
        let at = |s: &str| text.find(s).unwrap();
        let ranges = [
            Range { start: at("line 2100\n"), end: at("line 2100\n") + 4 },
            Range { start: at("line 4100\n"), end: at("line 4100\n") + 4 },
        ];
        let (e, spans) = Excerpt::new("f".into(), &text, &ranges);
        assert_eq!(e.regions.len(), 2);
        assert_eq!(e.regions[0].text, "line 2099\nline 2100\nline 2101\n");
        assert_eq!(read(&e, spans[1]).1, 4100);
    }

    #[test]
    fn a_label_over_many_lines_is_cut_to_its_first() {
        let text = "union {\n".to_string() + &"  sphere { 0, 1 }\n".repeat(50) + "}\n";
        let (e, spans) = Excerpt::new("f".into(), &text, &[Range { start: 0, end: text.len() - 1 }]);
        assert_eq!(e.regions[0].text, "union {\n  sphere { 0, 1 }\n");
        assert_eq!(read(&e, spans[0]).0, "union {");
    }

    #[test]
    fn control_characters_are_escaped_and_labels_follow() {
        let text = "a \x1b[2J b";
        let (e, spans) = Excerpt::new("f".into(), text, &[Range { start: 7, end: 8 }]);
        assert_eq!(e.regions[0].text, "a \\x1b[2J b");
        assert_eq!(read(&e, spans[0]).0, "b");
    }
}
