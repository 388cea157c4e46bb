//! The spanned syntax tree. Two consumers read it: the evaluator and the printer behind
//! `rayscene dump --ast`. It records what was written, not what it means: `sphere` with
//! a vector parameter is a `Block` whatever the vector holds.

use std::sync::Arc;

use super::intern::Symbol;
use super::keywords::{Builtin, Channel, ColourModel, Constant, Kw, Member, TransformOp};
use crate::diag::Span;

/// One parsed file.
#[derive(Debug)]
pub struct Ast {
    pub items: Vec<Item>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ident {
    pub sym: Symbol,
    pub span: Span,
}

#[derive(Debug)]
pub struct Item {
    pub kind: ItemKind,
    pub span: Span,
}

/// The directives are boxed: an item list is mostly blocks and settings, and an
/// unboxed `#for` would make every item in every list three times larger.
#[derive(Debug)]
pub enum ItemKind {
    Declare(Box<Declare>),
    Undef(Ident),
    Version(Expr),
    Include(Expr),
    Message(MessageKind, Expr),
    If(Box<If>),
    IfDef(Box<IfDef>),
    While(Box<While>),
    For(Box<For>),
    Switch(Box<Switch>),
    /// `#break`, ending a `#switch` case or a loop.
    Break,
    Macro(Arc<MacroDef>),
    /// `#default { ... }`
    Default(Vec<Item>),
    /// `#fopen Name "file" read|write|append`
    Fopen(Box<Fopen>),
    /// `#fclose Name`
    Fclose(Ident),
    /// `#read (Name, A, B[i], ...)`
    Read(Box<Read>),
    /// `#write (Name, value, ...)`
    Write(Box<Write>),
    Block(Block),
    Transform(TransformOp, Expr),
    Setting(Setting),
    /// `[key items]` in a map.
    MapEntry(Box<MapEntry>),
    /// A bare value or a macro call.
    Value(Expr),
    /// A top-level item kept as text, whose conditional branches open blocks that close
    /// after them (`#if (A) merge { #else union { #end ... }`); it is read once the
    /// conditions are known.
    Deferred(Span),
    /// The `;` after a value in a macro body or a branch, which POV-Ray reads as the end
    /// of the declaration the macro's value goes into (`#declare X = M()` with `Q;` at
    /// the end of `M`).
    ValueEnd,
    /// A mesh2 list of plain numbers (`vertex_vectors { 3, <0,0,0>, ... }`), read
    /// without building an expression per number.
    NumberList(Box<NumberList>),
}

/// `vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }` written with plain numbers only.
/// The numbers stay in the source text until the list is evaluated
/// ([`read_number_list`](super::read_number_list)): a tree of them would take
/// about as much memory again as the text, for lists of millions of entries.
#[derive(Debug)]
pub struct NumberList {
    pub kw: Kw,
    pub keyword: Span,
    /// The text between the braces.
    pub body: Span,
    /// How many numbers and vectors it holds.
    pub len: u32,
}

/// One entry of a mesh2 list: a number (`len` 0, in `v[0]`) or a vector of `len`
/// components; `start..end` is where it is written.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ListElem {
    pub v: [f64; 3],
    pub len: u8,
    pub start: u32,
    pub end: u32,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileMode {
    Read,
    Write,
    Append,
}

#[derive(Debug)]
pub struct Fopen {
    pub name: Ident,
    pub path: Expr,
    pub mode: FileMode,
}

#[derive(Debug)]
pub struct Read {
    pub file: Ident,
    /// Each variable, with the array indices after it.
    pub targets: Vec<(Ident, Vec<Expr>)>,
}

#[derive(Debug)]
pub struct Write {
    pub file: Ident,
    /// Each value, with the binary word type it is written as (`uint8 V`), if any.
    pub values: Vec<(Option<WordType>, Expr)>,
}

/// The binary words `#write` can write: `uint8`, `sint16be`, ...
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WordType {
    U8,
    S8,
    U16Be,
    U16Le,
    S16Be,
    S16Le,
    S32Be,
    S32Le,
}

impl WordType {
    pub fn from_text(text: &str) -> Option<WordType> {
        Some(match text {
            "uint8" => WordType::U8,
            "sint8" => WordType::S8,
            "uint16be" => WordType::U16Be,
            "uint16le" => WordType::U16Le,
            "sint16be" => WordType::S16Be,
            "sint16le" => WordType::S16Le,
            "sint32be" => WordType::S32Be,
            "sint32le" => WordType::S32Le,
            _ => return None,
        })
    }

    pub fn text(self) -> &'static str {
        match self {
            WordType::U8 => "uint8",
            WordType::S8 => "sint8",
            WordType::U16Be => "uint16be",
            WordType::U16Le => "uint16le",
            WordType::S16Be => "sint16be",
            WordType::S16Le => "sint16le",
            WordType::S32Be => "sint32be",
            WordType::S32Le => "sint32le",
        }
    }

    /// `v` rounded to the nearest integer the type holds, as bytes in its order.
    pub fn bytes(self, v: f64) -> Vec<u8> {
        let round = |lo: f64, hi: f64| v.round().clamp(lo, hi);
        match self {
            WordType::U8 => vec![round(0.0, 255.0) as u8],
            WordType::S8 => (round(-128.0, 127.0) as i8).to_be_bytes().to_vec(),
            WordType::U16Be => (round(0.0, 65535.0) as u16).to_be_bytes().to_vec(),
            WordType::U16Le => (round(0.0, 65535.0) as u16).to_le_bytes().to_vec(),
            WordType::S16Be => (round(-32768.0, 32767.0) as i16).to_be_bytes().to_vec(),
            WordType::S16Le => (round(-32768.0, 32767.0) as i16).to_le_bytes().to_vec(),
            WordType::S32Be => (round(-2147483648.0, 2147483647.0) as i32).to_be_bytes().to_vec(),
            WordType::S32Le => (round(-2147483648.0, 2147483647.0) as i32).to_le_bytes().to_vec(),
        }
    }
}

#[derive(Debug)]
pub struct MapEntry {
    pub key: Expr,
    pub items: Vec<Item>,
}

#[derive(Debug)]
pub struct Declare {
    pub local: bool,
    pub name: Ident,
    /// `#declare A[i][j] = ...`: the element's indices.
    pub indices: Vec<Expr>,
    pub value: Expr,
    /// Where the `;` is, or would have to be.
    pub semicolon: Option<Span>,
    /// `#declare deprecated [once] "message" Name = ...`.
    pub deprecated: Option<Box<Deprecation>>,
}

/// The warning a deprecated name gives where it is used; `once`: at its first use only.
#[derive(Debug)]
pub struct Deprecation {
    pub message: Expr,
    pub once: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MessageKind {
    Debug,
    Warning,
    Error,
}

#[derive(Debug)]
pub struct If {
    /// `#if` and each `#elseif`, in order.
    pub branches: Vec<(Expr, Vec<Item>)>,
    pub otherwise: Option<Vec<Item>>,
}

#[derive(Debug)]
pub struct IfDef {
    /// `#ifndef` rather than `#ifdef`.
    pub negated: bool,
    pub name: Ident,
    /// `#ifdef (A[i])`: whether that element is set.
    pub indices: Vec<Expr>,
    pub then: Vec<Item>,
    pub otherwise: Option<Vec<Item>>,
}

#[derive(Debug)]
pub struct While {
    pub cond: Expr,
    pub body: Vec<Item>,
}

#[derive(Debug)]
pub struct For {
    pub var: Ident,
    pub start: Expr,
    pub end: Expr,
    pub step: Option<Expr>,
    pub body: Vec<Item>,
}

#[derive(Debug)]
pub struct Switch {
    pub value: Expr,
    pub clauses: Vec<SwitchClause>,
    pub otherwise: Option<Vec<Item>>,
}

#[derive(Debug)]
pub struct SwitchClause {
    pub test: CaseTest,
    pub span: Span,
    pub body: Vec<Item>,
}

#[derive(Debug)]
pub enum CaseTest {
    Case(Expr),
    Range(Expr, Expr),
}

#[derive(Debug)]
pub struct MacroDef {
    pub name: Ident,
    pub params: Vec<Ident>,
    pub body: Vec<Item>,
    /// A body kept as text, read at each call (see [`ItemKind::Deferred`]): where it
    /// is, and the text (its conditionals as they were when the macro was defined).
    pub deferred: Option<(Span, Arc<str>)>,
    pub span: Span,
}

/// `keyword { items }`. An object's parameters are its leading value items
/// (`sphere { C, r }` holds the values C and r, then its modifiers).
#[derive(Debug)]
pub struct Block {
    pub kw: Kw,
    pub keyword: Span,
    pub items: Vec<Item>,
    pub span: Span,
}

/// `keyword [value, ...]`, with as many values as the keyword table allows; values
/// written after it without commas are included where the keyword takes them
/// (`checker Red Blue`).
#[derive(Debug)]
pub struct Setting {
    pub kw: Kw,
    pub keyword_span: Span,
    /// `diffuse albedo 0.6`: the value is an albedo rather than a raw coefficient.
    pub albedo: bool,
    pub args: Vec<Expr>,
}

#[derive(Debug)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Debug)]
pub enum ExprKind {
    Number(f64),
    Str(Arc<str>),
    Ident(Symbol),
    Const(Constant),
    Vector(Vec<Expr>),
    Unary(UnaryOp, Box<Expr>),
    Binary(BinaryOp, Box<Expr>, Box<Expr>),
    /// `cond ? a : b`
    Ternary(Box<Expr>, Box<Expr>, Box<Expr>),
    Member(Box<Expr>, Member),
    Call(Builtin, Vec<Expr>),
    MacroCall(Ident, Vec<Expr>),
    /// `color [base] [channel value]...`
    Colour(Option<Box<Expr>>, Vec<(Channel, Expr)>),
    /// `rgb v`, `rgbft v`, ...
    ColourModel(ColourModel, Box<Expr>),
    /// A block used as a value: `#declare F = finish { ... };`
    Block(Box<Block>),
    /// `A[i]`
    Index(Box<Expr>, Box<Expr>),
    /// `function { ... }`
    Function(Box<FunctionDef>),
    /// `array[n] { ... }`
    Array(Box<ArrayLit>),
    /// `#if (c) a #elseif (d) b #else e #end` where a value goes: the taken branch's
    /// value. An `#ifdef (N)` condition is `defined(N)`.
    IfValue(Box<IfValue>),
    /// `#include "file"` where a value goes: the value the file holds.
    IncludeValue(Box<Expr>),
}

/// The branches of a conditional value, tried in order, and the `#else` value.
#[derive(Debug)]
pub struct IfValue {
    pub branches: Vec<(Expr, Expr)>,
    pub otherwise: Option<Expr>,
}

/// `function [W, H] [(params)] { body }`.
#[derive(Debug)]
pub struct FunctionDef {
    /// `function 64, 64 { }`: a height field's resolution.
    pub size: Option<(Expr, Expr)>,
    /// `None`: the default parameters `x, y, z`.
    pub params: Option<Vec<Ident>>,
    /// An expression of the function language, or a `pigment`/`pattern` block.
    pub body: Expr,
}

/// `array[d1][d2]... [{ init }]`; a dimension left empty takes its size from the
/// initialiser.
#[derive(Debug)]
pub struct ArrayLit {
    pub dims: Vec<Option<Expr>>,
    pub init: Option<ArrayInit>,
}

#[derive(Debug)]
pub enum ArrayInit {
    Value(Expr),
    List(Vec<ArrayInit>, Span),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnaryOp {
    Neg,
    Plus,
    Not,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinaryOp {
    Add,
    Sub,
    Mul,
    Div,
    Lt,
    Le,
    Eq,
    Ne,
    Ge,
    Gt,
    And,
    Or,
}

impl BinaryOp {
    pub fn text(self) -> &'static str {
        match self {
            BinaryOp::Add => "+",
            BinaryOp::Sub => "-",
            BinaryOp::Mul => "*",
            BinaryOp::Div => "/",
            BinaryOp::Lt => "<",
            BinaryOp::Le => "<=",
            BinaryOp::Eq => "=",
            BinaryOp::Ne => "!=",
            BinaryOp::Ge => ">=",
            BinaryOp::Gt => ">",
            BinaryOp::And => "&",
            BinaryOp::Or => "|",
        }
    }

    /// Binding power for precedence climbing; higher binds tighter.
    pub fn precedence(self) -> u8 {
        match self {
            BinaryOp::And | BinaryOp::Or => 1,
            BinaryOp::Lt | BinaryOp::Le | BinaryOp::Eq | BinaryOp::Ne | BinaryOp::Ge | BinaryOp::Gt => 2,
            BinaryOp::Add | BinaryOp::Sub => 3,
            BinaryOp::Mul | BinaryOp::Div => 4,
        }
    }

    pub fn from_text(text: &str) -> Option<BinaryOp> {
        Some(match text {
            "+" => BinaryOp::Add,
            "-" => BinaryOp::Sub,
            "*" => BinaryOp::Mul,
            "/" => BinaryOp::Div,
            "<" => BinaryOp::Lt,
            "<=" => BinaryOp::Le,
            "=" => BinaryOp::Eq,
            "!=" => BinaryOp::Ne,
            ">=" => BinaryOp::Ge,
            ">" => BinaryOp::Gt,
            "&" => BinaryOp::And,
            "|" => BinaryOp::Or,
            _ => return None,
        })
    }
}

impl UnaryOp {
    pub fn text(self) -> &'static str {
        match self {
            UnaryOp::Neg => "-",
            UnaryOp::Plus => "+",
            UnaryOp::Not => "!",
        }
    }
}
