//! A hand-written reader for the plainest top-level blocks, tried before the grammar.
//!
//! Exporters write scenes as long runs of objects like
//! `sphere { <0.1, -3.2, 4>, 0.05 pigment { color rgb <0.1, 0.3, 0.9> } finish { phong 0.5 } }`:
//! keywords, braces, plain numbers, literal vectors and colours. The general grammar reads
//! each number through half a dozen rules with their lookaheads, and each setting keyword
//! several times over while it rules out the other kinds of item. This reader takes such a
//! block in one pass and builds exactly the items the grammar and the lowering pass would
//! (a test compares the two on every fixture), handing each block's items to the same
//! [`Lowerer::push_item`] that gives settings their values.
//!
//! It covers a subset only (names of declared values included), and gives up (returns
//! `None`, having changed nothing but the names it interned) at the first thing outside
//! it: a macro call, an operator, a comment, a directive, a string, a keyword used as
//! what it is not, or anything that would be an error. The grammar then
//! reads the item, so it stays the only source of syntax errors.

use super::ast::*;
use super::keywords::{Channel, ColourModel, Kw, TransformOp};
use super::lower::{Lowerer, absorb};
use crate::diag::Span;

/// The top-level block at the start of `text`, and the bytes it takes (up to its `}`),
/// if it lies wholly inside the subset this reader handles.
pub(super) fn top_level_block(text: &str, lowerer: &mut Lowerer<'_>) -> Option<(Item, usize)> {
    let mut r = Reader { text, bytes: text.as_bytes(), pos: 0, lowerer };
    let kw = r.keyword_here()?;
    let block = r.keyword_or_block(kw)?.ok()?;
    let span = block.span;
    Some((Item { kind: ItemKind::Block(block), span }, r.pos))
}

struct Reader<'t, 'l, 'a> {
    text: &'t str,
    bytes: &'t [u8],
    pos: usize,
    lowerer: &'l mut Lowerer<'a>,
}

impl Reader<'_, '_, '_> {
    fn peek(&self) -> u8 {
        self.bytes.get(self.pos).copied().unwrap_or(0)
    }

    fn span(&self, start: usize, end: usize) -> Span {
        Span::new(self.lowerer.file, start + self.lowerer.offset, end + self.lowerer.offset)
    }

    /// Skips blanks; `None` at a comment or a `#`, which the grammar handles.
    fn blanks(&mut self) -> Option<()> {
        while matches!(self.peek(), b' ' | b'\t'..=b'\r') {
            self.pos += 1;
        }
        match (self.peek(), self.bytes.get(self.pos + 1)) {
            (b'#', _) | (b'/', Some(b'/' | b'*')) => None,
            _ => Some(()),
        }
    }

    /// Where the run of word characters starting here ends.
    fn word_end(&self) -> usize {
        let len = self.bytes[self.pos..].iter().position(|&b| !(b.is_ascii_alphanumeric() || b == b'_'));
        self.pos + len.unwrap_or(self.bytes.len() - self.pos)
    }

    /// A lowercase word, without moving: the text of the word starting here, if any.
    fn word_here(&self) -> &str {
        if !self.peek().is_ascii_lowercase() {
            return "";
        }
        &self.text[self.pos..self.word_end()]
    }

    /// The keyword starting here, unless it starts a colour: `None` where a value starts
    /// (a number, a vector, a colour, a name).
    fn keyword_here(&self) -> Option<Kw> {
        let word = self.word_here();
        if word.is_empty() || is_colour_word(word) { None } else { Kw::from_text(word) }
    }

    /// The keyword `kw` (the one here) and, when a `{` follows it, its block (`Ok`);
    /// otherwise the keyword and where it is written (`Err`), the position past the
    /// blanks after it. `None` for the words that are not blocks or settings here: a
    /// mesh2 list (see [`Reader::number_list`]), `default { }`, `function { }` and `pwr(`.
    fn keyword_or_block(&mut self, kw: Kw) -> Option<Result<Block, (Kw, Span)>> {
        if kw.is_mesh2_list() || matches!(kw, Kw::Default | Kw::Function | Kw::Pwr) {
            return None;
        }
        let start = self.pos;
        self.pos += kw.text().len();
        let keyword = self.span(start, self.pos);
        self.blanks()?;
        if self.peek() == b'{' {
            return self.block(kw, keyword, start).map(Ok);
        }
        Some(Err((kw, keyword)))
    }

    /// `keyword { items }`, at its `{`.
    fn block(&mut self, kw: Kw, keyword: Span, start: usize) -> Option<Block> {
        if !kw.opens_block() {
            return None;
        }
        self.pos += 1;
        let mut items: Vec<Item> = Vec::new();
        loop {
            self.blanks()?;
            if self.peek() == b'}' {
                self.pos += 1;
                break;
            }
            let item = self.item()?;
            self.blanks()?;
            if self.peek() == b',' {
                self.pos += 1;
            }
            if let Some(item) = absorb(items.last_mut(), item) {
                self.lowerer.push_item(&mut items, item);
            }
        }
        items.shrink_to_fit();
        Some(Block { kw, keyword, items, span: self.span(start, self.pos) })
    }

    /// One item of a block: a block, a mesh2 list, a setting or a value.
    fn item(&mut self) -> Option<Item> {
        let Some(kw) = self.keyword_here() else {
            let value = self.value()?;
            let span = value.span;
            return Some(Item { kind: ItemKind::Value(value), span });
        };
        if kw.is_mesh2_list() {
            return self.number_list(kw);
        }
        let (kw, keyword) = match self.keyword_or_block(kw)? {
            Ok(block) => {
                let span = block.span;
                return Some(Item { kind: ItemKind::Block(block), span });
            }
            Err(word) => word,
        };
        if kw.info().expr || kw.info().setting.is_none() {
            return None;
        }
        let setting = self.setting(kw, keyword)?;
        Some(Item { kind: ItemKind::Setting(setting), span: keyword })
    }

    /// `vertex_vectors { 2, <0, 0, 0>, <1, 0, 0> }` written with plain numbers only, as the
    /// grammar's `number_list` rule matches it: the same spans, and the entries left in
    /// the text for the evaluator. `None` for any other list, which the grammar reads as
    /// an ordinary block.
    fn number_list(&mut self, kw: Kw) -> Option<Item> {
        let start = self.pos;
        self.pos += kw.text().len();
        let keyword = self.span(start, self.pos);
        self.blanks()?;
        if self.peek() != b'{' {
            return None;
        }
        self.pos += 1;
        self.blanks()?;
        let body_start = self.pos;
        let (body_len, len) = list_body(&self.bytes[body_start..])?;
        let trimmed = self.text[body_start..body_start + body_len].trim_end().len();
        let body = self.span(body_start, body_start + trimmed);
        // Past the `}` the body stops at.
        self.pos = body_start + body_len + 1;
        let list = NumberList { kw, keyword, body, len };
        Some(Item { kind: ItemKind::NumberList(Box::new(list)), span: self.span(start, self.pos) })
    }

    /// The values after a setting's keyword: as many as are written, comma-separated;
    /// [`Lowerer::push_item`] keeps the ones the keyword takes.
    fn setting(&mut self, kw: Kw, keyword_span: Span) -> Option<Setting> {
        if self.word_here() == "albedo" {
            return None;
        }
        let mut args = Vec::new();
        if let Some(arg) = self.setting_arg()? {
            args.push(arg);
            loop {
                let before_comma = self.pos;
                self.blanks()?;
                if self.peek() != b',' {
                    self.pos = before_comma;
                    break;
                }
                self.pos += 1;
                self.blanks()?;
                match self.setting_arg()? {
                    Some(arg) => args.push(arg),
                    None => {
                        self.pos = before_comma;
                        break;
                    }
                }
            }
        }
        // A transform without its value is an error, which the grammar's path reports.
        if args.is_empty() && TransformOp::from_text(kw.text()).is_some() {
            return None;
        }
        Some(Setting { kw, keyword_span, albedo: false, args })
    }

    /// A setting's value, if one starts here: `Some(None)` where the setting's values
    /// end (another setting's keyword, a `}`), `None` to give up.
    fn setting_arg(&mut self) -> Option<Option<Expr>> {
        let c = self.peek();
        if c == b'}' || c == 0 {
            return Some(None);
        }
        let Some(kw) = self.keyword_here() else { return self.value().map(Some) };
        let start = self.pos;
        match self.keyword_or_block(kw)? {
            Ok(block) => {
                let span = block.span;
                Some(Some(Expr { kind: ExprKind::Block(Box::new(block)), span }))
            }
            Err(_) if kw.info().expr => None,
            Err(_) => {
                // The next setting: the values end before its keyword.
                self.pos = start;
                Some(None)
            }
        }
    }

    /// A value that no operator follows: what the grammar's `sum_expr` reads as one
    /// operand.
    fn value(&mut self) -> Option<Expr> {
        let e = self.operand()?;
        let end = self.pos;
        self.blanks()?;
        if matches!(self.peek(), b'+' | b'-' | b'*' | b'/' | b'.' | b'[') {
            return None;
        }
        self.pos = end;
        Some(e)
    }

    /// A number or vector with at most one sign, or a colour.
    fn operand(&mut self) -> Option<Expr> {
        let start = self.pos;
        let op = match self.peek() {
            b'-' => UnaryOp::Neg,
            b'+' => UnaryOp::Plus,
            _ => return self.primary(),
        };
        self.pos += 1;
        let sign = self.span(start, start + 1);
        self.blanks()?;
        if matches!(self.peek(), b'-' | b'+' | b'!') {
            return None;
        }
        let inner = self.primary()?;
        let span = sign.to(inner.span);
        Some(Expr { kind: ExprKind::Unary(op, Box::new(inner)), span })
    }

    fn primary(&mut self) -> Option<Expr> {
        match self.peek() {
            b'0'..=b'9' | b'.' => self.number(),
            b'<' => self.vector(),
            b'a'..=b'z' if is_colour_word(self.word_here()) => self.colour(),
            b'a'..=b'z' if Kw::from_text(self.word_here()).is_none() => self.name(),
            b'A'..=b'Z' | b'_' => self.name(),
            _ => None,
        }
    }

    /// A declared name used as a value; `None` before a `(` (a macro call) or a `{` (an
    /// unknown block, an error).
    fn name(&mut self) -> Option<Expr> {
        let (start, end) = (self.pos, self.word_end());
        self.pos = end;
        self.blanks()?;
        if matches!(self.peek(), b'(' | b'{') {
            return None;
        }
        self.pos = end;
        let sym = self.lowerer.interner.intern(&self.text[start..end]);
        Some(Expr { kind: ExprKind::Ident(sym), span: self.span(start, end) })
    }

    /// A number as the grammar's `number` rule reads it; `None` before a second decimal
    /// point (`1.2.3`, an error) or a letter.
    fn number(&mut self) -> Option<Expr> {
        let b = self.bytes;
        let digits = |mut i: usize| {
            while b.get(i).is_some_and(u8::is_ascii_digit) {
                i += 1;
            }
            i
        };
        let start = self.pos;
        let mut i = if b[start] == b'.' {
            let after = digits(start + 1);
            if after == start + 1 {
                return None;
            }
            after
        } else {
            let whole = digits(start);
            if b.get(whole) == Some(&b'.') { digits(whole + 1) } else { whole }
        };
        if matches!(b.get(i), Some(b'e' | b'E')) {
            let sign = usize::from(matches!(b.get(i + 1), Some(b'+' | b'-')));
            let exponent = digits(i + 1 + sign);
            if exponent > i + 1 + sign {
                i = exponent;
            }
        }
        if b.get(i).is_some_and(|&c| c == b'.' || c.is_ascii_alphanumeric() || c == b'_') {
            return None;
        }
        let v: f64 = self.text[start..i].parse().ok()?;
        if v.is_infinite() {
            return None;
        }
        self.pos = i;
        Some(Expr { kind: ExprKind::Number(v), span: self.span(start, i) })
    }

    /// `<a, b, ...>` with every component a value and every comma written.
    fn vector(&mut self) -> Option<Expr> {
        let start = self.pos;
        self.pos += 1;
        let mut components = Vec::new();
        loop {
            self.blanks()?;
            components.push(self.value()?);
            self.blanks()?;
            match self.peek() {
                b',' => self.pos += 1,
                b'>' => {
                    self.pos += 1;
                    break;
                }
                _ => return None,
            }
        }
        Some(Expr { kind: ExprKind::Vector(components), span: self.span(start, self.pos) })
    }

    /// `rgb V`, `color rgb V` or `color V`, without channel settings after it.
    fn colour(&mut self) -> Option<Expr> {
        let start = self.pos;
        let word = self.word_here();
        let coloured = if let Some(model) = ColourModel::from_text(word) {
            self.pos += word.len();
            self.blanks()?;
            let value = self.value()?;
            let span = self.span(start, self.pos);
            Expr { kind: ExprKind::ColourModel(model, Box::new(value)), span }
        } else if word == "color" || word == "colour" {
            self.pos += word.len();
            self.blanks()?;
            if Channel::from_text(self.word_here()).is_some() {
                return None;
            }
            let base = self.value()?;
            Expr { kind: ExprKind::Colour(Some(Box::new(base)), Vec::new()), span: self.span(start, self.pos) }
        } else {
            return None;
        };
        let end = self.pos;
        self.blanks()?;
        if Channel::from_text(self.word_here()).is_some() {
            return None;
        }
        self.pos = end;
        Some(coloured)
    }
}

/// Whether `word` starts a colour this reader takes: `color`, `colour` or a colour model.
fn is_colour_word(word: &str) -> bool {
    word == "color" || word == "colour" || ColourModel::from_text(word).is_some()
}

/// The grammar's `list_body` at the start of `b`: how many bytes it takes (up to the `}`
/// that must follow) and how many entries it holds; `None` where the rule fails.
pub(super) fn list_body(b: &[u8]) -> Option<(usize, u32)> {
    let mut i = list_blanks(b, 0);
    let mut count = 0;
    if let Some(end) = list_entry(b, i) {
        (i, count) = (end, 1);
        // Entries are separated by a comma, or by nothing before a `<`.
        loop {
            let mut k = list_blanks(b, i);
            match b.get(k) {
                Some(b',') => k = list_blanks(b, k + 1),
                Some(b'<') => {}
                _ => break,
            }
            let Some(end) = list_entry(b, k) else { break };
            (i, count) = (end, count + 1);
        }
    }
    i = list_blanks(b, i);
    if b.get(i) == Some(&b',') {
        i = list_blanks(b, i + 1);
    }
    (b.get(i) == Some(&b'}')).then_some((i, count))
}

/// Past the grammar's `list_ws` (no vertical tab or form feed) from `i`.
fn list_blanks(b: &[u8], mut i: usize) -> usize {
    while matches!(b.get(i), Some(b' ' | b'\t' | b'\r' | b'\n')) {
        i += 1;
    }
    i
}

/// Past one `list_elem` (a vector of two or three numbers, or a number) from `i`.
fn list_entry(b: &[u8], i: usize) -> Option<usize> {
    if b.get(i) != Some(&b'<') {
        return list_number(b, i);
    }
    let mut i = list_number(b, list_blanks(b, i + 1))?;
    for component in 1..3 {
        let comma = list_blanks(b, i);
        if b.get(comma) != Some(&b',') {
            // The third component is optional; the second is not.
            if component == 1 {
                return None;
            }
            break;
        }
        match list_number(b, list_blanks(b, comma + 1)) {
            Some(end) => i = end,
            None if component == 2 => break,
            None => return None,
        }
    }
    let close = list_blanks(b, i);
    (b.get(close) == Some(&b'>')).then_some(close + 1)
}

/// Past the grammar's `list_num` from `i`: a sign, digits with a point somewhere (not
/// alone), an exponent, and no word character or point right after.
fn list_number(b: &[u8], mut i: usize) -> Option<usize> {
    let digits = |i: &mut usize| {
        let start = *i;
        while b.get(*i).is_some_and(u8::is_ascii_digit) {
            *i += 1;
        }
        *i > start
    };
    if matches!(b.get(i), Some(b'+' | b'-')) {
        i += 1;
    }
    if digits(&mut i) {
        if b.get(i) == Some(&b'.') {
            i += 1;
            digits(&mut i);
        }
    } else if b.get(i) == Some(&b'.') {
        i += 1;
        if !digits(&mut i) {
            return None;
        }
    } else {
        return None;
    }
    if matches!(b.get(i), Some(b'e' | b'E')) {
        let mut e = i + 1;
        if matches!(b.get(e), Some(b'+' | b'-')) {
            e += 1;
        }
        if digits(&mut e) {
            i = e;
        }
    }
    match b.get(i) {
        Some(c) if c.is_ascii_alphanumeric() || *c == b'_' || *c == b'.' => None,
        _ => Some(i),
    }
}
