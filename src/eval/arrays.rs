//! Arrays: `array[N]`, several dimensions, initialisers, elements of any type,
//! `A[i][j]`, `#declare A[i] = v;`, `dimensions` and `dimension_size`.
//!
//! An array is a value like any other: `#declare B = A;` copies it (the copy is made
//! only when one of them is changed). Reading an element that was never set is an
//! error, as in POV-Ray.

use std::rc::Rc;

use super::value::Value;
use super::{EvalResult, Evaluator, Stop, error};
use crate::diag::Span;
use crate::syntax::ast::{ArrayInit, ArrayLit, Expr, Ident};

/// An array's elements, in row-major order.
#[derive(Clone, Debug)]
pub struct Array {
    pub dims: Vec<usize>,
    pub elems: Vec<Option<Value>>,
}

/// At most this many elements in one array, so that `array[1e9]` is an error rather
/// than an allocation failure.
pub const MAX_ELEMENTS: usize = 16_000_000;

impl Array {
    /// The flat position of the element at `indices`, if they are in range.
    fn position(&self, indices: &[usize]) -> Option<usize> {
        if indices.len() != self.dims.len() {
            return None;
        }
        let mut at = 0;
        for (&i, &d) in indices.iter().zip(&self.dims) {
            if i >= d {
                return None;
            }
            at = at * d + i;
        }
        Some(at)
    }

    /// The size of the dimensions after the first `skip`, as a sub-array.
    fn stride(&self, skip: usize) -> usize {
        self.dims[skip..].iter().product()
    }
}

impl Evaluator<'_> {
    /// `array[d1][d2]... [{ ... }]`.
    pub(crate) fn array_literal(&mut self, lit: &ArrayLit, span: Span) -> EvalResult<Value> {
        let mut dims = Vec::with_capacity(lit.dims.len());
        for (depth, d) in lit.dims.iter().enumerate() {
            let size = match d {
                Some(e) => self.array_size(e)?,
                // `array[]`: the size comes from the initialiser.
                None => init_len(lit.init.as_ref(), depth).ok_or_else(|| {
                    Stop::from(
                        crate::diag::Diagnostic::error(
                            "rayscene::array",
                            "an array without a size needs elements",
                            span,
                        )
                        .with_label("no size and no `{ ... }`")
                        .with_help("write the size, as in `array[3]`"),
                    )
                })?,
            };
            dims.push(size);
        }
        let total = dims.iter().try_fold(1usize, |acc, &d| acc.checked_mul(d)).filter(|&n| n <= MAX_ELEMENTS);
        let Some(total) = total else {
            return error(format!("an array has at most {MAX_ELEMENTS} elements"), span, "too many elements");
        };
        let mut array = Array { dims, elems: vec![None; total] };
        if let Some(init) = &lit.init {
            self.fill(&mut array, init, 0, 0)?;
        }
        Ok(Value::Array(Rc::new(array)))
    }

    fn array_size(&mut self, e: &Expr) -> EvalResult<usize> {
        let n = self.eval_float(e)?;
        if !(n >= 1.0 && n <= MAX_ELEMENTS as f64) {
            return error(format!("an array dimension must be at least 1, found {n}"), e.span, "not a size");
        }
        Ok(n as usize)
    }

    /// Fills the elements of `init` (at `depth` in the dimensions) starting at `at`.
    fn fill(&mut self, array: &mut Array, init: &ArrayInit, depth: usize, at: usize) -> EvalResult<()> {
        let ArrayInit::List(items, span) = init else {
            let ArrayInit::Value(e) = init else { unreachable!("matched above") };
            return error("expected `{ ... }` for this dimension", e.span, "a value where a list belongs");
        };
        let want = array.dims[depth];
        if items.len() != want {
            return error(
                format!("this dimension has {want} element{}, the list {}", plural(want), items.len()),
                *span,
                "wrong number of elements",
            );
        }
        let stride = array.stride(depth + 1);
        for (k, item) in items.iter().enumerate() {
            let pos = at + k * stride;
            match item {
                ArrayInit::List(..) if depth + 1 < array.dims.len() => self.fill(array, item, depth + 1, pos)?,
                ArrayInit::Value(e) if depth + 1 == array.dims.len() => array.elems[pos] = Some(self.eval(e)?),
                ArrayInit::List(_, s) => return error("one level of `{ }` too many", *s, "expected a value"),
                ArrayInit::Value(e) => return error("expected `{ ... }` for this dimension", e.span, "a value"),
            }
        }
        Ok(())
    }

    /// `A[i]`: an element, or a sub-array of a multi-dimensional array.
    pub(crate) fn index(&mut self, base: &Expr, index: &Expr, span: Span) -> EvalResult<Value> {
        // `A[i][j]` arrives as Index(Index(A, i), j): gather the indices first.
        let mut indices = vec![index];
        let mut root = base;
        while let crate::syntax::ast::ExprKind::Index(b, i) = &root.kind {
            indices.push(i);
            root = b;
        }
        indices.reverse();
        let array = match self.eval(root)? {
            Value::Array(a) => a,
            other => {
                return error(format!("`[ ]` needs an array, found {}", other.type_name()), root.span, "not an array");
            }
        };
        let ix = self.indices(&array, &indices)?;
        self.element(&array, &ix, span)
    }

    fn indices(&mut self, array: &Array, exprs: &[&Expr]) -> EvalResult<Vec<usize>> {
        if exprs.len() > array.dims.len() {
            return error(
                format!("this array has {} dimension{}", array.dims.len(), plural(array.dims.len())),
                exprs[array.dims.len()].span,
                "one index too many",
            );
        }
        let mut out = Vec::with_capacity(exprs.len());
        for (e, &d) in exprs.iter().zip(&array.dims) {
            let i = self.eval_float(e)?;
            let k = i.trunc();
            if !(0.0..d as f64).contains(&k) {
                return error(format!("index {i} is outside the array (0 to {})", d - 1), e.span, "out of range");
            }
            out.push(k as usize);
        }
        Ok(out)
    }

    fn element(&self, array: &Array, ix: &[usize], span: Span) -> EvalResult<Value> {
        if ix.len() < array.dims.len() {
            // A sub-array of the first dimensions.
            let stride = array.stride(ix.len());
            let start: usize = ix.iter().zip(&array.dims).fold(0, |acc, (&i, &d)| acc * d + i) * stride;
            let sub =
                Array { dims: array.dims[ix.len()..].to_vec(), elems: array.elems[start..start + stride].to_vec() };
            return Ok(Value::Array(Rc::new(sub)));
        }
        let pos = array.position(ix).expect("indices checked against the dimensions");
        match &array.elems[pos] {
            Some(Value::Poison) => Err(Stop::Poisoned),
            Some(v) => Ok(v.clone()),
            None => error(
                format!(
                    "element {} of this array was never set",
                    ix.iter().map(|i| format!("[{i}]")).collect::<String>()
                ),
                span,
                "not initialised",
            ),
        }
    }

    /// `#declare A[i][j] = value;`
    pub(crate) fn assign_element(&mut self, name: Ident, indices: &[Expr], value: Value) -> EvalResult<()> {
        let Some(loc) = self.scopes.find(name.sym) else {
            return Err(self.undefined(name.sym, name.span));
        };
        let array = match self.scopes.get_at(loc) {
            Some(Value::Array(a)) => a.clone(),
            Some(Value::Poison) => return Err(Stop::Poisoned),
            Some(other) => {
                return error(
                    format!("`{}` is {}, not an array", self.name(name.sym), other.type_name()),
                    name.span,
                    "not an array",
                );
            }
            None => return Err(self.undefined(name.sym, name.span)),
        };
        let refs: Vec<&Expr> = indices.iter().collect();
        let ix = self.indices(&array, &refs)?;
        if ix.len() != array.dims.len() {
            let span = indices.last().map_or(name.span, |e| e.span);
            return error("an element needs one index per dimension", span, "too few indices");
        }
        let pos = array.position(&ix).expect("indices checked against the dimensions");
        let mut array = array;
        // Drop the table's handle first, so that an unshared array is changed in place.
        self.scopes.set_at(loc, name.sym, Value::Poison);
        Rc::make_mut(&mut array).elems[pos] = Some(value);
        self.scopes.set_at(loc, name.sym, Value::Array(array));
        Ok(())
    }

    /// `#ifdef (A[i])`: whether that element is set (false if out of range).
    pub(crate) fn element_defined(&mut self, name: Ident, indices: &[&Expr]) -> EvalResult<bool> {
        let Some(Value::Array(array)) = self.scopes.get(name.sym).cloned() else { return Ok(false) };
        let mut ix = Vec::with_capacity(indices.len());
        for (e, &d) in indices.iter().zip(&array.dims) {
            let i = self.eval_float(e)?.trunc();
            if !(0.0..d as f64).contains(&i) {
                return Ok(false);
            }
            ix.push(i as usize);
        }
        Ok(array.position(&ix).is_some_and(|p| array.elems[p].is_some()))
    }
}

/// The length of the initialiser list at `depth`, for `array[]`.
fn init_len(init: Option<&ArrayInit>, depth: usize) -> Option<usize> {
    let mut at = init?;
    for _ in 0..depth {
        let ArrayInit::List(items, _) = at else { return None };
        at = items.first()?;
    }
    match at {
        ArrayInit::List(items, _) => Some(items.len()),
        ArrayInit::Value(_) => None,
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}
