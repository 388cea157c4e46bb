//! User functions of the scene language, compiled once to a compact stack code.
//!
//! The interpreter compiles `function { ... }` (src/eval/functions.rs) and calls the
//! result for `F(1, 2, 3)`; the tracer calls the same code millions of times for
//! isosurfaces, height fields and function patterns, so it is plain data, shareable
//! between threads, and evaluates without allocating.

pub mod internal;

use std::sync::Arc;

/// A compiled function of `arity` float arguments returning a float (or, for a pigment
/// function, a colour: see [`Function::eval_colour`]).
#[derive(Clone)]
pub struct Function {
    pub arity: usize,
    code: Vec<Op>,
    /// Functions this one calls.
    callees: Vec<Arc<Function>>,
    /// Built-in evaluators this one calls: patterns and pigments.
    natives: Vec<Native>,
    /// The deepest the value stack gets.
    max_stack: usize,
    /// Local slots, for the running variable of `sum` and `prod`.
    locals: usize,
    /// What a call in the scene gives.
    pub returns: Returns,
}

/// What a function gives when the scene calls it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Returns {
    Float,
    /// A pigment function: the colour its native gives, all five channels.
    Colour,
    /// A spline function: a vector of this many of its native's channels.
    Vector(u8),
}

impl std::fmt::Debug for Function {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Function").field("arity", &self.arity).field("ops", &self.code.len()).finish()
    }
}

/// An evaluator the function language cannot express: a pattern or a pigment at a
/// point. It returns five channels (a pattern's value is in the first).
pub type Native = Arc<dyn Fn(glam::DVec3) -> [f64; 5] + Send + Sync>;

/// One-argument maths functions, all pure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum F1 {
    Abs,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Sinh,
    Cosh,
    Tanh,
    Asinh,
    Acosh,
    Atanh,
    Sqrt,
    Exp,
    Ln,
    Log,
    Floor,
    Ceil,
    Int,
    Radians,
    Degrees,
}

/// Two-argument maths functions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum F2 {
    Pow,
    Atan2,
    Mod,
    Div,
    BitwiseAnd,
    BitwiseOr,
    BitwiseXor,
}

/// The binary operators of the function language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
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

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Op {
    Const(f64),
    Arg(u8),
    Local(u8),
    SetLocal(u8),
    Neg,
    Not,
    Bin(BinOp),
    F1(F1),
    F2(F2),
    /// `min`/`max` of the top `n` values.
    Min(u8),
    Max(u8),
    /// `select(a, b, c)`: b if a < 0, else c.
    Select3,
    /// `select(a, b, c, d)`: b if a < 0, c if a = 0, d if a > 0.
    Select4,
    /// Jump to the op index if the popped value is zero.
    JumpIfZero(u32),
    Jump(u32),
    /// Calls `callees[i]` with the top `argc` values.
    Call(u32),
    /// Calls internal function `id` with the top `argc` values.
    Internal(u16, u8),
    /// Calls `natives[i]` at the point made of the top three values, keeping channel `c`
    /// (0 to 4: red, green, blue, filter, transmit; [`GREY`]: their grey).
    Native(u32, u8),
    /// `Arg(i)` then `Bin(op)`, fused by [`fuse`]: the top value `op` argument `i`.
    BinArg(BinOp, u8),
    /// `Const(c)` then `Bin(op)`, fused by [`fuse`].
    BinConst(BinOp, f64),
    /// `Local(i)` then `Bin(op)`, fused by [`fuse`].
    BinLocal(BinOp, u8),
    /// Stores the top value in local `i`, keeping it (see [`share_repeated_calls`]).
    Tee(u8),
}

/// The channel of [`Op::Native`] that is the grey of the colour's red, green and blue.
pub const GREY: u8 = 5;

/// Where a function is being assembled.
#[derive(Default)]
pub struct Builder {
    code: Vec<Op>,
    callees: Vec<Arc<Function>>,
    natives: Vec<Native>,
    depth: usize,
    max_stack: usize,
    locals: usize,
}

impl Builder {
    /// Appends `op`; `effect` is how many values it adds to the stack (negative when it
    /// takes more than it leaves).
    pub fn push(&mut self, op: Op) -> usize {
        let effect: isize = match op {
            Op::Const(_) | Op::Arg(_) | Op::Local(_) => 1,
            Op::SetLocal(_) | Op::Bin(_) | Op::F2(_) | Op::JumpIfZero(_) => -1,
            Op::Neg | Op::Not | Op::F1(_) | Op::Jump(_) => 0,
            Op::Min(n) | Op::Max(n) => 1 - isize::from(n),
            Op::Select3 => -2,
            Op::Select4 => -3,
            Op::Call(i) => 1 - self.callees[i as usize].arity as isize,
            Op::Internal(_, argc) => 1 - isize::from(argc),
            Op::Native(..) => -2,
            Op::BinArg(..) | Op::BinConst(..) | Op::BinLocal(..) | Op::Tee(_) => 0,
        };
        self.depth = (self.depth as isize + effect).max(0) as usize;
        self.max_stack = self.max_stack.max(self.depth);
        self.code.push(op);
        self.code.len() - 1
    }

    /// Where the next op will go, for jumps.
    pub fn here(&self) -> u32 {
        self.code.len() as u32
    }

    /// Points the jump at `at` to `target`.
    pub fn patch(&mut self, at: usize, target: u32) {
        match &mut self.code[at] {
            Op::Jump(t) | Op::JumpIfZero(t) => *t = target,
            other => unreachable!("patching a non-jump {other:?}"),
        }
    }

    /// The stack depth the code has reached, to rewind it for the other arm of `?:`.
    pub fn depth(&self) -> usize {
        self.depth
    }

    pub fn set_depth(&mut self, d: usize) {
        self.depth = d;
    }

    pub fn callee(&mut self, f: Arc<Function>) -> u32 {
        self.callees.push(f);
        (self.callees.len() - 1) as u32
    }

    pub fn native(&mut self, f: Native) -> u32 {
        self.natives.push(f);
        (self.natives.len() - 1) as u32
    }

    pub fn local(&mut self) -> u8 {
        self.locals += 1;
        (self.locals - 1) as u8
    }

    pub fn finish(self, arity: usize) -> Function {
        let (code, locals) = share_repeated_calls(self.code, self.locals);
        Function {
            arity,
            code: fuse(code),
            callees: self.callees,
            natives: self.natives,
            max_stack: self.max_stack,
            locals,
            returns: Returns::Float,
        }
    }
}

/// `code` with a maths function of an argument that is written more than once
/// (`x * cos(a) - z * sin(a)` and `x * sin(a) + z * cos(a)`, as in a twist) computed
/// once: the first time it is kept in a new local, later times read the local. Only for
/// code without jumps, where the first time always runs before the others. Returns the
/// code and the new count of locals.
fn share_repeated_calls(code: Vec<Op>, locals: usize) -> (Vec<Op>, usize) {
    if code.iter().any(|op| matches!(op, Op::Jump(_) | Op::JumpIfZero(_))) {
        return (code, locals);
    }
    let call_of_arg = |w: &[Op]| match w {
        [Op::Arg(a), Op::F1(f), ..] => Some((*a, *f)),
        _ => None,
    };
    let mut seen: std::collections::HashMap<(u8, F1), (usize, Option<u8>)> = std::collections::HashMap::new();
    for w in code.windows(2) {
        if let Some(k) = call_of_arg(w) {
            seen.entry(k).or_insert((0, None)).0 += 1;
        }
    }
    let repeated = seen.values().filter(|(n, _)| *n > 1).count();
    if repeated == 0 || locals + repeated > usize::from(u8::MAX) {
        return (code, locals);
    }
    let mut next = locals;
    let mut out = Vec::with_capacity(code.len() + repeated);
    let mut i = 0;
    while i < code.len() {
        let Some(k) = call_of_arg(&code[i..]) else {
            out.push(code[i]);
            i += 1;
            continue;
        };
        match seen.get_mut(&k) {
            Some((n, slot)) if *n > 1 => match *slot {
                Some(l) => out.push(Op::Local(l)),
                None => {
                    let l = next as u8;
                    next += 1;
                    *slot = Some(l);
                    out.extend([code[i], code[i + 1], Op::Tee(l)]);
                }
            },
            _ => out.extend([code[i], code[i + 1]]),
        }
        i += 2;
    }
    (out, next)
}

/// `code` with each push of an argument, constant or local followed by a binary
/// operator made one op, so that the interpreter dispatches about a third fewer ops on
/// typical expressions. A pair whose operator is a jump target stays apart; jumps are
/// renumbered.
fn fuse(code: Vec<Op>) -> Vec<Op> {
    let mut target = vec![false; code.len() + 1];
    for op in &code {
        if let Op::Jump(t) | Op::JumpIfZero(t) = *op {
            target[t as usize] = true;
        }
    }
    // new_index[i]: where old op i (or the fused op it ends) lands.
    let mut new_index = vec![0u32; code.len() + 1];
    let mut out = Vec::with_capacity(code.len());
    let mut i = 0;
    while i < code.len() {
        new_index[i] = out.len() as u32;
        let fused = match (code[i], code.get(i + 1)) {
            (Op::Arg(a), Some(&Op::Bin(op))) if !target[i + 1] => Some(Op::BinArg(op, a)),
            (Op::Const(c), Some(&Op::Bin(op))) if !target[i + 1] => Some(Op::BinConst(op, c)),
            (Op::Local(l), Some(&Op::Bin(op))) if !target[i + 1] => Some(Op::BinLocal(op, l)),
            _ => None,
        };
        match fused {
            Some(op) => {
                new_index[i + 1] = out.len() as u32;
                out.push(op);
                i += 2;
            }
            None => {
                out.push(code[i]);
                i += 1;
            }
        }
    }
    new_index[code.len()] = out.len() as u32;
    for op in &mut out {
        if let Op::Jump(t) | Op::JumpIfZero(t) = op {
            *t = new_index[*t as usize];
        }
    }
    out
}

/// Stack space kept on the Rust stack; deeper functions use the heap. Both sizes are
/// powers of two: the interpreter masks its indices with them, which keeps them in
/// bounds without a check per access (the builder's depth count keeps them right).
const INLINE_STACK: usize = 32;
const INLINE_LOCALS: usize = 8;
/// The deepest stack a function may need; the compiler refuses deeper ones.
pub const MAX_STACK: usize = 1 << 16;
/// Locals are numbered by a byte.
const MAX_LOCALS: usize = 256;

thread_local! {
    /// The stack of the functions too deep for the fixed-size ones, between calls.
    static DEEP_STACK: std::cell::RefCell<Option<Box<[f64; MAX_STACK]>>> = const { std::cell::RefCell::new(None) };
}

impl Function {
    /// Calls the function. `args` has exactly `arity` values.
    pub fn eval(&self, args: &[f64]) -> f64 {
        if self.max_stack <= INLINE_STACK && self.locals <= INLINE_LOCALS {
            let mut stack = [0.0; INLINE_STACK];
            let mut locals = [0.0; INLINE_LOCALS];
            self.run(args, &mut stack, &mut locals)
        } else if self.max_stack <= 4 * INLINE_STACK && self.locals <= 4 * INLINE_LOCALS {
            let mut stack = [0.0; 4 * INLINE_STACK];
            let mut locals = [0.0; 4 * INLINE_LOCALS];
            self.run(args, &mut stack, &mut locals)
        } else {
            // The largest stack is kept between calls on each thread rather than made
            // afresh for each point; a function that calls another this deep while
            // running finds it taken and makes its own. What a run leaves in it is never
            // read: a function reads only the values it pushed.
            let mut stack = DEEP_STACK
                .with(|s| s.borrow_mut().take())
                .unwrap_or_else(|| vec![0.0; MAX_STACK].into_boxed_slice().try_into().expect("MAX_STACK values"));
            let mut locals = [0.0; MAX_LOCALS];
            let v = self.run(args, &mut stack, &mut locals);
            DEEP_STACK.with(|s| *s.borrow_mut() = Some(stack));
            v
        }
    }

    /// The most values the function holds at once on its stack.
    pub fn stack_depth(&self) -> usize {
        self.max_stack
    }

    /// A function of its `arity` (1 to 3) arguments that evaluates `native` at the point
    /// they make (missing coordinates 0): as a float, its first channel; called by the
    /// scene, what `returns` says.
    pub fn native(native: Native, arity: u8, returns: Returns) -> Function {
        let mut b = Builder::default();
        for i in 0..3 {
            b.push(if i < arity { Op::Arg(i) } else { Op::Const(0.0) });
        }
        let i = b.native(native);
        b.push(Op::Native(i, 0));
        Function { returns, ..b.finish(arity.into()) }
    }

    /// The evaluator of a pigment or spline function, for a call that takes one of its
    /// channels.
    pub fn channel_native(&self) -> Option<&Native> {
        self.natives.first().filter(|_| self.returns != Returns::Float)
    }

    /// All five channels of a pigment or spline function at `args`; `None` for other
    /// functions.
    pub fn eval_channels(&self, args: &[f64]) -> Option<[f64; 5]> {
        let native = self.channel_native()?;
        let p = |i: usize| args.get(i).copied().unwrap_or(0.0);
        Some(native(glam::DVec3::new(p(0), p(1), p(2))))
    }

    fn run<const S: usize, const L: usize>(&self, args: &[f64], stack: &mut [f64; S], locals: &mut [f64; L]) -> f64 {
        let at = |i: usize| i & (S - 1);
        let local = |i: u8| i as usize & (L - 1);
        let mut sp = 0usize;
        let mut pc = 0usize;
        while pc < self.code.len() {
            match self.code[pc] {
                Op::Const(c) => push(stack, &mut sp, c),
                Op::Arg(i) => push(stack, &mut sp, args.get(i as usize).copied().unwrap_or(0.0)),
                Op::Local(i) => push(stack, &mut sp, locals[local(i)]),
                Op::Tee(i) => locals[local(i)] = stack[at(sp - 1)],
                Op::SetLocal(i) => {
                    sp -= 1;
                    locals[local(i)] = stack[at(sp)];
                }
                Op::Neg => stack[at(sp - 1)] = -stack[at(sp - 1)],
                Op::Not => stack[at(sp - 1)] = truth(stack[at(sp - 1)].abs() <= EQUALITY),
                Op::Bin(op) => {
                    sp -= 1;
                    stack[at(sp - 1)] = binary(op, stack[at(sp - 1)], stack[at(sp)]);
                }
                Op::BinArg(op, i) => {
                    let y = args.get(i as usize).copied().unwrap_or(0.0);
                    stack[at(sp - 1)] = binary(op, stack[at(sp - 1)], y);
                }
                Op::BinConst(op, c) => stack[at(sp - 1)] = binary(op, stack[at(sp - 1)], c),
                Op::BinLocal(op, i) => stack[at(sp - 1)] = binary(op, stack[at(sp - 1)], locals[local(i)]),
                Op::F1(f) => stack[at(sp - 1)] = f1(f, stack[at(sp - 1)]),
                Op::F2(f) => {
                    sp -= 1;
                    stack[at(sp - 1)] = f2(f, stack[at(sp - 1)], stack[at(sp)]);
                }
                Op::Min(n) | Op::Max(n) => {
                    let n = n as usize;
                    let vals = &stack[sp - n..sp];
                    let v = if matches!(self.code[pc], Op::Min(_)) {
                        vals.iter().copied().fold(f64::INFINITY, f64::min)
                    } else {
                        vals.iter().copied().fold(f64::NEG_INFINITY, f64::max)
                    };
                    sp -= n;
                    push(stack, &mut sp, v);
                }
                Op::Select3 => {
                    sp -= 2;
                    let (a, b, c) = (stack[at(sp - 1)], stack[at(sp)], stack[at(sp + 1)]);
                    stack[at(sp - 1)] = if a < 0.0 { b } else { c };
                }
                Op::Select4 => {
                    sp -= 3;
                    let (a, b, c, d) = (stack[at(sp - 1)], stack[at(sp)], stack[at(sp + 1)], stack[at(sp + 2)]);
                    stack[at(sp - 1)] = if a < 0.0 {
                        b
                    } else if a == 0.0 {
                        c
                    } else {
                        d
                    };
                }
                Op::JumpIfZero(t) => {
                    sp -= 1;
                    if stack[at(sp)].abs() <= EQUALITY {
                        pc = t as usize;
                        continue;
                    }
                }
                Op::Jump(t) => {
                    pc = t as usize;
                    continue;
                }
                Op::Call(i) => {
                    let f = &self.callees[i as usize];
                    let n = f.arity;
                    let v = f.eval(&stack[sp - n..sp]);
                    sp -= n;
                    push(stack, &mut sp, v);
                }
                Op::Internal(id, argc) => {
                    let n = argc as usize;
                    let v = internal::call(id, &stack[sp - n..sp]);
                    sp -= n;
                    push(stack, &mut sp, v);
                }
                Op::Native(i, channel) => {
                    sp -= 3;
                    let p = glam::DVec3::new(stack[at(sp)], stack[at(sp + 1)], stack[at(sp + 2)]);
                    let c = (self.natives[i as usize])(p);
                    let v = if channel == GREY {
                        crate::colour::grey(glam::DVec3::new(c[0], c[1], c[2]))
                    } else {
                        c[channel as usize]
                    };
                    push(stack, &mut sp, v);
                }
            }
            pc += 1;
        }
        if sp == 0 { 0.0 } else { stack[at(sp - 1)] }
    }
}

#[inline(always)]
fn push<const S: usize>(stack: &mut [f64; S], sp: &mut usize, v: f64) {
    stack[*sp & (S - 1)] = v;
    *sp += 1;
}

/// POV-Ray's tolerance for `=` and for truth.
const EQUALITY: f64 = 1e-10;

fn truth(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

fn binary(op: BinOp, x: f64, y: f64) -> f64 {
    match op {
        BinOp::Add => x + y,
        BinOp::Sub => x - y,
        BinOp::Mul => x * y,
        BinOp::Div => x / y,
        BinOp::Lt => truth(x < y),
        BinOp::Le => truth(x <= y),
        BinOp::Eq => truth((x - y).abs() <= EQUALITY),
        BinOp::Ne => truth((x - y).abs() > EQUALITY),
        BinOp::Ge => truth(x >= y),
        BinOp::Gt => truth(x > y),
        BinOp::And => truth(x.abs() > EQUALITY && y.abs() > EQUALITY),
        BinOp::Or => truth(x.abs() > EQUALITY || y.abs() > EQUALITY),
    }
}

/// POV-Ray's definitions: `log` is base 10, `int` truncates toward zero.
fn f1(f: F1, x: f64) -> f64 {
    match f {
        F1::Abs => x.abs(),
        F1::Sin => x.sin(),
        F1::Cos => x.cos(),
        F1::Tan => x.tan(),
        F1::Asin => x.clamp(-1.0, 1.0).asin(),
        F1::Acos => x.clamp(-1.0, 1.0).acos(),
        F1::Atan => x.atan(),
        F1::Sinh => x.sinh(),
        F1::Cosh => x.cosh(),
        F1::Tanh => x.tanh(),
        F1::Asinh => x.asinh(),
        F1::Acosh => x.acosh(),
        F1::Atanh => x.atanh(),
        F1::Sqrt => x.sqrt(),
        F1::Exp => x.exp(),
        F1::Ln => x.ln(),
        F1::Log => x.log10(),
        F1::Floor => x.floor(),
        F1::Ceil => x.ceil(),
        F1::Int => x.trunc(),
        F1::Radians => x.to_radians(),
        F1::Degrees => x.to_degrees(),
    }
}

/// `mod` is C's `fmod`; `div` truncates toward zero.
fn f2(f: F2, x: f64, y: f64) -> f64 {
    let bits = |v: f64| v as i64;
    match f {
        F2::Pow => x.powf(y),
        F2::Atan2 => x.atan2(y),
        F2::Mod => x % y,
        F2::Div => (x / y).trunc(),
        F2::BitwiseAnd => (bits(x) & bits(y)) as f64,
        F2::BitwiseOr => (bits(x) | bits(y)) as f64,
        F2::BitwiseXor => (bits(x) ^ bits(y)) as f64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x * x + 2 * y, with a `?:` that picks 10 when x is 0.
    fn sample() -> Function {
        let mut b = Builder::default();
        b.push(Op::Arg(0));
        let jz = b.push(Op::JumpIfZero(0));
        b.push(Op::Arg(0));
        b.push(Op::Arg(0));
        b.push(Op::Bin(BinOp::Mul));
        b.push(Op::Const(2.0));
        b.push(Op::Arg(1));
        b.push(Op::Bin(BinOp::Mul));
        b.push(Op::Bin(BinOp::Add));
        let j = b.push(Op::Jump(0));
        let else_at = b.here();
        b.set_depth(0);
        b.push(Op::Const(10.0));
        let end = b.here();
        b.patch(jz, else_at);
        b.patch(j, end);
        b.finish(2)
    }

    #[test]
    fn arithmetic_and_branches() {
        let f = sample();
        assert_eq!(f.eval(&[3.0, 1.0]), 11.0);
        assert_eq!(f.eval(&[0.0, 5.0]), 10.0);
    }

    #[test]
    fn calls_and_pov_rays_maths() {
        let g = Arc::new(sample());
        let mut b = Builder::default();
        let i = b.callee(g);
        b.push(Op::Const(-7.0));
        b.push(Op::Const(2.0));
        b.push(Op::F2(F2::Mod));
        b.push(Op::Arg(0));
        b.push(Op::Call(i));
        b.push(Op::Const(1.0));
        b.push(Op::Bin(BinOp::Add));
        let f = b.finish(1);
        // f(a) = g(fmod(-7, 2), a) + 1 = g(-1, 4) + 1 = (1 + 8) + 1.
        assert_eq!(f.eval(&[4.0]), 10.0);
        assert_eq!(f1(F1::Log, 1000.0), 3.0);
        assert_eq!(f1(F1::Int, -2.5), -2.0);
        assert_eq!(f2(F2::Div, -7.0, 2.0), -3.0);
    }

    /// 1 + 2 + ... + n, with every value pushed before the first addition, so the stack
    /// holds n values at once.
    fn deep_sum(n: usize) -> Function {
        let mut b = Builder::default();
        for k in 1..=n {
            b.push(Op::Const(k as f64));
        }
        for _ in 1..n {
            b.push(Op::Bin(BinOp::Add));
        }
        b.finish(0)
    }

    #[test]
    fn every_stack_size_evaluates() {
        for n in [1, 31, 32, 33, 128, 129, 5000] {
            let f = deep_sum(n);
            assert_eq!(f.stack_depth(), n);
            assert_eq!(f.eval(&[]), (n * (n + 1) / 2) as f64, "{n} values");
        }
        // The deepest stack is reused between calls: a shallower deep function after a
        // deeper one sees nothing the first left behind.
        for n in [5000, 200, 5000] {
            assert_eq!(deep_sum(n).eval(&[]), (n * (n + 1) / 2) as f64, "{n} values again");
        }
    }

    #[test]
    fn fusing_keeps_jumps_on_their_ops() {
        // Both arms of the sample's `?:` fuse a push with its operator, and its jumps
        // land after the fused ops: the values are as before fusing.
        let f = sample();
        assert!(f.code.iter().any(|op| matches!(op, Op::BinArg(BinOp::Mul, 0))));
        assert!(f.code.len() < 13, "{:?}", f.code);
        assert_eq!(f.eval(&[-2.0, 0.5]), 5.0);
        // A jump to an operator keeps it apart from the push before it.
        let mut b = Builder::default();
        b.push(Op::Arg(0));
        b.push(Op::Arg(0));
        b.push(Op::Arg(1));
        let j = b.push(Op::JumpIfZero(0));
        b.push(Op::Const(3.0));
        let target = b.here();
        b.push(Op::Bin(BinOp::Add));
        b.patch(j, target);
        let g = b.finish(2);
        assert!(matches!(g.code[4], Op::Const(3.0)) && matches!(g.code[5], Op::Bin(BinOp::Add)));
        assert_eq!(g.eval(&[1.0, 1.0]), 4.0, "a + 3");
        assert_eq!(g.eval(&[1.0, 0.0]), 2.0, "jumped to the addition: a + a");
    }

    #[test]
    fn a_repeated_call_of_an_argument_is_computed_once() {
        // cos(a) * x + cos(a) + sin(a)
        let mut b = Builder::default();
        for op in [Op::Arg(1), Op::F1(F1::Cos), Op::Arg(0), Op::Bin(BinOp::Mul)] {
            b.push(op);
        }
        for op in [Op::Arg(1), Op::F1(F1::Cos), Op::Bin(BinOp::Add), Op::Arg(1), Op::F1(F1::Sin), Op::Bin(BinOp::Add)] {
            b.push(op);
        }
        let f = b.finish(2);
        let cosines = f.code.iter().filter(|op| matches!(op, Op::F1(F1::Cos))).count();
        assert_eq!(cosines, 1, "{:?}", f.code);
        assert!(f.code.iter().any(|op| matches!(op, Op::Tee(_))));
        let (x, a) = (1.5_f64, 0.7_f64);
        assert_eq!(f.eval(&[x, a]), a.cos() * x + a.cos() + a.sin());
        // With a jump in the code, nothing is shared.
        assert_eq!(sample().code.iter().filter(|op| matches!(op, Op::Tee(_))).count(), 0);
    }
}
