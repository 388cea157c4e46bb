//! The spanned syntax tree. Two consumers read it: the evaluator and the printer behind
//! `rayscene dump --ast`. It records what was written, not what it means: `sphere` with
//! a vector parameter is a `Block` whatever the vector holds.

use std::sync::Arc;

use super::intern::Symbol;
use super::keywords::{BlockKind, Builtin, Channel, ColourModel, Constant, Member, SettingKw, TransformOp};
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

#[derive(Debug)]
/// The directives are boxed: an item list is mostly blocks and settings, and an
/// unboxed `#for` would make every item in every list three times larger.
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
    Block(Block),
    Transform(TransformOp, Expr),
    /// `checker [A [,] B]`: the entries are colour expressions or pigment blocks.
    Checker(Vec<Expr>),
    Setting(Setting),
    /// A bare value or a macro call.
    Value(Expr),
}

#[derive(Debug)]
pub struct Declare {
    pub local: bool,
    pub name: Ident,
    pub value: Expr,
    /// Where the `;` is, or would have to be.
    pub semicolon: Option<Span>,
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
    pub span: Span,
}

/// `keyword { params items }`. Object parameters are positional (`sphere { C, r }`);
/// `transform Name` is a transform block whose single parameter is the name.
#[derive(Debug)]
pub struct Block {
    pub kind: BlockKind,
    pub keyword: Span,
    pub params: Vec<Expr>,
    pub items: Vec<Item>,
    pub span: Span,
}

#[derive(Debug)]
pub struct Setting {
    pub keyword: SettingKw,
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
