//! Built-in functions, with POV-Ray's definitions: `log` is base 10, `mod` is C's
//! `fmod`, `int` and `div` truncate toward zero, angles are radians except in the
//! vector rotation functions, which take degrees like `rotate`.

use std::sync::Arc;

use glam::{DQuat, DVec3};

use super::expr::{expect_float, expect_vec3};
use super::value::{Value, Vector};
use super::{EvalResult, Evaluator, Stop, error};
use crate::diag::{Diagnostic, Span};
use crate::pattern::turbulence::{MAX_OCTAVES, Turbulence};
use crate::syntax::ast::{Expr, ExprKind};
use crate::syntax::keywords::Builtin;

/// Strings longer than this are refused, so that a loop doubling a string fails with
/// an error instead of exhausting memory.
const MAX_STRING: usize = 1 << 20;

/// POV-Ray's random number generator (`POV_rand`): a 32-bit linear congruential
/// generator, so the same seed gives the same numbers as POV-Ray.
pub fn next_random(state: &mut u32) -> f64 {
    *state = state.wrapping_mul(1_812_433_253).wrapping_add(12_345);
    f64::from(*state) / f64::from(u32::MAX)
}

/// The rotation `rotate <a, b, c>` performs: about x, then y, then z, in degrees.
pub fn rotation_xyz(degrees: DVec3) -> glam::DMat3 {
    let r = degrees * (std::f64::consts::PI / 180.0);
    glam::DMat3::from_rotation_z(r.z) * glam::DMat3::from_rotation_y(r.y) * glam::DMat3::from_rotation_x(r.x)
}

/// Why a vector has no direction.
#[derive(Clone, Copy, Debug, PartialEq)]
enum NoDirection {
    Zero,
    NotFinite,
}

impl NoDirection {
    fn what(self) -> &'static str {
        match self {
            NoDirection::Zero => "a zero vector",
            NoDirection::NotFinite => "a vector that is not finite",
        }
    }

    fn label(self) -> &'static str {
        match self {
            NoDirection::Zero => "this vector has no direction",
            NoDirection::NotFinite => "a component is infinite or not a number",
        }
    }
}

/// The unit vector along `v`. A vector whose length overflows (components near 1e200)
/// or underflows still has a direction: it is scaled by its largest component first.
fn direction(v: DVec3) -> Result<DVec3, NoDirection> {
    if !v.is_finite() {
        return Err(NoDirection::NotFinite);
    }
    let largest = v.abs().max_element();
    if largest == 0.0 {
        return Err(NoDirection::Zero);
    }
    v.try_normalize().or_else(|| (v / largest).try_normalize()).ok_or(NoDirection::Zero)
}

impl Evaluator<'_> {
    /// Calls a built-in function; a new string it makes counts against the memory budget.
    pub(crate) fn call_builtin(&mut self, f: Builtin, args: &[Expr], span: Span) -> EvalResult<Value> {
        let v = self.builtin_value(f, args, span)?;
        if let Value::Str(s) = &v {
            if s.len() > MAX_STRING {
                return error(
                    format!("`{}` made a string longer than {} KiB", f.text(), MAX_STRING >> 10),
                    span,
                    "too long",
                );
            }
            self.count_new_string(s.len(), span)?;
        }
        Ok(v)
    }

    fn builtin_value(&mut self, f: Builtin, args: &[Expr], span: Span) -> EvalResult<Value> {
        use Builtin as B;
        match f {
            B::Defined => return self.defined(args, span),
            B::Min | B::Max => return self.min_max(f, args, span),
            B::Concat => return self.concat(args, span),
            B::Select => return self.select(args, span),
            B::Vstr => return self.vstr(args, span),
            B::Dimensions | B::DimensionSize => return self.dimensions(f, args, span),
            B::Trace | B::Inside | B::MinExtent | B::MaxExtent => return self.object_query(f, args, span),
            B::Sum | B::Prod | B::Internal => {
                return error(format!("`{}` is only for functions", f.text()), span, "outside a function").map_err(
                    |e| {
                        e.with_help(&format!(
                            "use it inside `function {{ ... }}`, as in `#declare F = function {{ {}(...) }}`",
                            f.text()
                        ))
                    },
                );
            }
            _ => {}
        }
        let (min, max) = arity(f);
        if args.len() < min || args.len() > max {
            let expected = if min == max { format!("{min}") } else { format!("{min} to {max}") };
            let plural = if max == 1 { "" } else { "s" };
            return error(
                format!("`{}` takes {expected} argument{plural}, found {}", f.text(), args.len()),
                span,
                "wrong number of arguments",
            );
        }
        let mut values = Vec::with_capacity(args.len());
        for a in args {
            values.push(self.eval(a)?);
        }
        let cx = Call { f, args, values: &values, span };
        match f {
            B::Vlength => Ok(Value::Float(cx.vec3(0)?.length())),
            B::Vnormalize => match direction(cx.vec3(0)?) {
                Ok(n) => Ok(vec3(n)),
                Err(why) => error(format!("`vnormalize` of {}", why.what()), args[0].span, why.label()),
            },
            B::Vcross => Ok(vec3(cx.vec3(0)?.cross(cx.vec3(1)?))),
            B::Vdot => Ok(Value::Float(cx.vec3(0)?.dot(cx.vec3(1)?))),
            B::Vrotate => Ok(vec3(rotation_xyz(cx.vec3(1)?) * cx.vec3(0)?)),
            B::VaxisRotate => {
                let axis = match direction(cx.vec3(1)?) {
                    Ok(a) => a,
                    Err(why) => {
                        return error(format!("`vaxis_rotate` about {}", why.what()), args[1].span, why.label());
                    }
                };
                let q = DQuat::from_axis_angle(axis, cx.float(2)?.to_radians());
                Ok(vec3(q * cx.vec3(0)?))
            }
            B::Seed => {
                self.rand_streams.push(cx.float(0)? as i64 as u32);
                self.scopes.note_global_change();
                Ok(Value::Float((self.rand_streams.len() - 1) as f64))
            }
            B::Rand => {
                let h = cx.float(0)?;
                let stream = self.rand_streams.get_mut(h as usize).filter(|_| h >= 0.0);
                match stream {
                    Some(state) => {
                        let r = next_random(state);
                        self.scopes.note_global_change();
                        Ok(Value::Float(r))
                    }
                    None => error("`rand` needs a stream made by `seed`", args[0].span, "not a random stream")
                        .map_err(|e| e.with_help("write `#declare R = seed(42);` then `rand(R)`")),
                }
            }
            B::Str => self.str_fn(&cx),
            B::Strlen => Ok(Value::Float(cx.string(0)?.chars().count() as f64)),
            B::Strcmp => Ok(Value::Float(strcmp(&cx.string(0)?, &cx.string(1)?))),
            B::Substr => substr(&cx),
            B::Chr => {
                let n = cx.float(0)? as i64;
                match u32::try_from(n).ok().filter(|&c| c <= 0xFFFF).and_then(char::from_u32) {
                    Some(c) => Ok(Value::Str(c.to_string().into())),
                    None => error(format!("`chr({n})`: not a character code"), args[0].span, "must be 0 to 65535"),
                }
            }
            B::Val => Ok(Value::Float(atof(&cx.string(0)?))),
            B::Strupr => Ok(Value::Str(cx.string(0)?.to_ascii_uppercase().into())),
            B::Strlwr => Ok(Value::Str(cx.string(0)?.to_ascii_lowercase().into())),
            B::Asc => Ok(Value::Float(cx.string(0)?.chars().next().map_or(0.0, |c| f64::from(u32::from(c))))),
            B::FileExists => Ok(Value::Float(f64::from(u8::from(self.file_exists(&cx.string(0)?, args[0].span))))),
            B::Datetime => {
                let format = if values.len() > 1 { cx.string(1)? } else { super::datetime::DEFAULT_FORMAT.into() };
                match super::datetime::format(cx.float(0)?, &format) {
                    Ok(s) => Ok(Value::Str(s.into())),
                    Err(bad) => error(format!("`datetime` does not know `{bad}`"), args[1].span, "unknown conversion")
                        .map_err(|e| e.with_help(&format!("the conversions are {}", super::datetime::CONVERSIONS))),
                }
            }
            B::Vturbulence => {
                let octaves = cx.float(2)?;
                if !(1.0..=f64::from(MAX_OCTAVES)).contains(&octaves) {
                    return error(
                        format!("`vturbulence` with {octaves} octaves"),
                        args[2].span,
                        format!("octaves must be 1 to {MAX_OCTAVES}"),
                    );
                }
                let turbulence = Turbulence {
                    amount: DVec3::ONE,
                    octaves: octaves as u32,
                    omega: cx.float(1)?,
                    lambda: cx.float(0)?,
                };
                Ok(vec3(turbulence.vector(cx.vec3(3)?)))
            }
            _ => self.math(&cx),
        }
    }

    fn math(&mut self, cx: &Call<'_>) -> EvalResult<Value> {
        use Builtin as B;
        let a = cx.float(0)?;
        let b = || cx.float(1);
        let r = match cx.f {
            B::Abs => a.abs(),
            B::Sin => a.sin(),
            B::Cos => a.cos(),
            B::Tan => a.tan(),
            B::Asin | B::Acos => {
                if !(-1.0..=1.0).contains(&a) {
                    self.warn(
                        Diagnostic::warning(
                            "rayscene::domain",
                            format!("`{}` of {a} is outside [-1, 1]", cx.f.text()),
                            cx.args[0].span,
                        )
                        .with_label("clamped to the nearest end"),
                    );
                }
                let a = a.clamp(-1.0, 1.0);
                if cx.f == B::Asin { a.asin() } else { a.acos() }
            }
            B::Atan => a.atan(),
            B::Atan2 => {
                let x = b()?;
                if a == 0.0 && x == 0.0 {
                    return error("`atan2(0, 0)` has no angle", cx.span, "both arguments are zero");
                }
                a.atan2(x)
            }
            B::Sinh => a.sinh(),
            B::Cosh => a.cosh(),
            B::Tanh => a.tanh(),
            B::Asinh => a.asinh(),
            B::Acosh => a.acosh(),
            B::Atanh => a.atanh(),
            B::Sqrt => {
                if a < 0.0 {
                    return error(format!("`sqrt` of the negative number {a}"), cx.args[0].span, "negative");
                }
                a.sqrt()
            }
            B::Pow => {
                let e = b()?;
                if a == 0.0 && e == 0.0 {
                    return error("`pow(0, 0)` is undefined", cx.span, "zero to the power zero");
                }
                a.powf(e)
            }
            B::Exp => a.exp(),
            B::Log | B::Ln => {
                if a <= 0.0 {
                    return error(
                        format!("`{}` of {a}: the logarithm needs a positive number", cx.f.text()),
                        cx.args[0].span,
                        "not positive",
                    );
                }
                if cx.f == B::Log { a.log10() } else { a.ln() }
            }
            B::Int => a.trunc(),
            B::Floor => a.floor(),
            B::Ceil => a.ceil(),
            B::Mod | B::Div => {
                let d = b()?;
                if d == 0.0 {
                    return error(format!("`{}` by zero", cx.f.text()), cx.args[1].span, "this is zero");
                }
                if cx.f == B::Mod { a % d } else { (a / d).trunc() }
            }
            B::Radians => a.to_radians(),
            B::Degrees => a.to_degrees(),
            B::BitwiseAnd | B::BitwiseOr | B::BitwiseXor => {
                let (x, y) = (a as i64, b()? as i64);
                (match cx.f {
                    B::BitwiseAnd => x & y,
                    B::BitwiseOr => x | y,
                    _ => x ^ y,
                }) as f64
            }
            other => unreachable!("not a float function: {other:?}"),
        };
        Ok(Value::Float(r))
    }

    /// `defined(Name)` looks the name up without evaluating it.
    fn defined(&mut self, args: &[Expr], span: Span) -> EvalResult<Value> {
        match args {
            [Expr { kind: ExprKind::Ident(sym), .. }] => {
                Ok(Value::Float(f64::from(u8::from(self.scopes.get(*sym).is_some()))))
            }
            [e @ Expr { kind: ExprKind::Index(..), .. }] => {
                let (name, indices) = index_chain(e);
                match name {
                    Some(name) => Ok(Value::Float(f64::from(u8::from(self.element_defined(name, &indices)?)))),
                    None => error("`defined` takes one identifier", span, "expected `defined(Name)`"),
                }
            }
            [Expr { kind: ExprKind::Const(_), .. }] => Ok(Value::Float(0.0)),
            _ => error("`defined` takes one identifier", span, "expected `defined(Name)`"),
        }
    }

    /// `dimensions(A)` and `dimension_size(A, d)` (d counts from 1).
    fn dimensions(&mut self, f: Builtin, args: &[Expr], span: Span) -> EvalResult<Value> {
        let want = if f == Builtin::Dimensions { 1 } else { 2 };
        if args.len() != want {
            return error(
                format!("`{}` takes {want} argument{}", f.text(), if want == 1 { "" } else { "s" }),
                span,
                "wrong number of arguments",
            );
        }
        let array = match self.eval(&args[0])? {
            Value::Array(a) => a,
            other => {
                return error(
                    format!("`{}` needs an array, found {}", f.text(), other.type_name()),
                    args[0].span,
                    "not an array",
                );
            }
        };
        if f == Builtin::Dimensions {
            return Ok(Value::Float(array.dims.len() as f64));
        }
        let d = self.eval_float(&args[1])?;
        let n = array.dims.len();
        if !(d >= 1.0 && d < n as f64 + 1.0) {
            return error(format!("this array has dimensions 1 to {n}"), args[1].span, "no such dimension");
        }
        Ok(Value::Float(array.dims[d as usize - 1] as f64))
    }

    fn min_max(&mut self, f: Builtin, args: &[Expr], span: Span) -> EvalResult<Value> {
        if args.is_empty() {
            return error(format!("`{}` needs at least one argument", f.text()), span, "no arguments");
        }
        let mut best = self.eval_float(&args[0])?;
        for a in &args[1..] {
            let v = self.eval_float(a)?;
            best = if f == Builtin::Min { best.min(v) } else { best.max(v) };
        }
        Ok(Value::Float(best))
    }

    fn concat(&mut self, args: &[Expr], span: Span) -> EvalResult<Value> {
        if args.is_empty() {
            return error("`concat` needs at least one string", span, "no arguments");
        }
        let mut out = String::new();
        for a in args {
            out.push_str(&self.eval_string(a, "a string")?);
            if out.len() > MAX_STRING {
                return error(
                    format!("`concat` made a string longer than {} KiB", MAX_STRING >> 10),
                    span,
                    "this string grows too long",
                );
            }
        }
        Ok(Value::Str(out.into()))
    }

    /// `select(v, a, b)`: a if v < 0, else b; `select(v, a, b, c)`: a, b or c for
    /// v < 0, v = 0, v > 0. Only the chosen branch is evaluated.
    fn select(&mut self, args: &[Expr], span: Span) -> EvalResult<Value> {
        if !(3..=4).contains(&args.len()) {
            return error(
                format!("`select` takes 3 or 4 arguments, found {}", args.len()),
                span,
                "wrong number of arguments",
            );
        }
        let v = self.eval_float(&args[0])?;
        let pick = if v < 0.0 {
            1
        } else if args.len() == 3 || v == 0.0 {
            2
        } else {
            3
        };
        self.eval(&args[pick])
    }

    /// `str(F, L, P)`: like C's printf: |L| is the width (negative pads with zeros) and
    /// P the number of decimals (negative: six).
    fn str_fn(&mut self, cx: &Call<'_>) -> EvalResult<Value> {
        let (v, l, p) = (cx.float(0)?, cx.float(1)? as i64, cx.float(2)? as i64);
        Ok(Value::Str(format_float(v, l, p).into()))
    }

    /// `vstr(N, V, S, L, P)`: N components of V, each formatted like `str`, joined by S.
    fn vstr(&mut self, args: &[Expr], span: Span) -> EvalResult<Value> {
        if args.len() != 5 {
            return error(format!("`vstr` takes 5 arguments, found {}", args.len()), span, "wrong number of arguments");
        }
        let n = (self.eval_float(&args[0])? as i64).clamp(2, 5) as usize;
        let v = self.eval(&args[1])?;
        let comps = match &v {
            Value::Float(f) => {
                let mut c = [0.0; 5];
                c[0] = *f;
                c
            }
            other => other.components().map(|(c, _)| c).ok_or_else(|| {
                Stop::from(
                    Diagnostic::error(
                        "rayscene::type",
                        format!("`vstr` needs a vector, found {}", other.type_name()),
                        args[1].span,
                    )
                    .with_label("not a vector"),
                )
            })?,
        };
        let sep = self.eval_string(&args[2], "a separator string")?;
        let (l, p) = (self.eval_float(&args[3])? as i64, self.eval_float(&args[4])? as i64);
        let parts: Vec<String> = comps[..n].iter().map(|&c| format_float(c, l, p)).collect();
        Ok(Value::Str(parts.join(&sep).into()))
    }
}

/// The evaluated arguments of one call, with typed accessors that report errors at the
/// argument.
struct Call<'a> {
    f: Builtin,
    args: &'a [Expr],
    values: &'a [Value],
    span: Span,
}

impl Call<'_> {
    fn float(&self, i: usize) -> EvalResult<f64> {
        expect_float(&self.values[i], self.args[i].span, format_args!("a float argument to `{}`", self.f.text()))
    }

    fn vec3(&self, i: usize) -> EvalResult<DVec3> {
        expect_vec3(&self.values[i], self.args[i].span, format_args!("argument to `{}`", self.f.text()))
    }

    fn string(&self, i: usize) -> EvalResult<Arc<str>> {
        match &self.values[i] {
            Value::Str(s) => Ok(s.clone()),
            Value::Poison => Err(Stop::Poisoned),
            other => error(
                format!("`{}` needs a string, found {}", self.f.text(), other.type_name()),
                self.args[i].span,
                "not a string",
            ),
        }
    }
}

pub(super) fn vec3(v: DVec3) -> Value {
    Value::Vector(Vector::from_vec3(v))
}

/// Minimum and maximum argument counts of the fixed-arity functions.
fn arity(f: Builtin) -> (usize, usize) {
    use Builtin as B;
    match f {
        B::Atan2 | B::Pow | B::Mod | B::Div | B::Vcross | B::Vdot | B::Vrotate | B::Strcmp => (2, 2),
        B::BitwiseAnd | B::BitwiseOr | B::BitwiseXor => (2, 2),
        B::VaxisRotate | B::Str | B::Substr => (3, 3),
        B::Datetime => (1, 2),
        B::Vturbulence => (4, 4),
        _ => (1, 1),
    }
}

/// `A[i][j]` as the array's name and its indices, outermost first.
fn index_chain(e: &Expr) -> (Option<crate::syntax::ast::Ident>, Vec<&Expr>) {
    let mut indices = Vec::new();
    let mut at = e;
    while let ExprKind::Index(base, i) = &at.kind {
        indices.push(&**i);
        at = base;
    }
    indices.reverse();
    match at.kind {
        ExprKind::Ident(sym) => (Some(crate::syntax::ast::Ident { sym, span: at.span }), indices),
        _ => (None, indices),
    }
}

/// printf("%*.*f") as POV-Ray's `str` builds it.
pub fn format_float(v: f64, width: i64, precision: i64) -> String {
    let p = if precision < 0 { 6 } else { precision.min(64) as usize };
    let body = format!("{v:.p$}");
    let w = width.unsigned_abs().min(255) as usize;
    if body.len() >= w {
        return body;
    }
    if width < 0 {
        // Zero padding goes after the sign.
        let (sign, digits) = body.strip_prefix('-').map_or(("", body.as_str()), |d| ("-", d));
        format!("{sign}{}{digits}", "0".repeat(w - body.len()))
    } else {
        format!("{}{body}", " ".repeat(w - body.len()))
    }
}

/// POV-Ray's `strcmp`: the difference of the first differing character codes.
fn strcmp(a: &str, b: &str) -> f64 {
    let (mut ia, mut ib) = (a.chars().map(u32::from), b.chars().map(u32::from));
    loop {
        match (ia.next(), ib.next()) {
            (None, None) => return 0.0,
            (x, y) => {
                let (x, y) = (i64::from(x.unwrap_or(0)), i64::from(y.unwrap_or(0)));
                if x != y {
                    return (x - y) as f64;
                }
            }
        }
    }
}

/// `substr(S, P, L)`: L characters from the 1-based position P.
fn substr(cx: &Call<'_>) -> EvalResult<Value> {
    let s = cx.string(0)?;
    let (p, l) = (cx.float(1)? as i64, cx.float(2)? as i64);
    let chars: Vec<char> = s.chars().collect();
    // Checked: the positions come from floats and may be far beyond any string.
    let fits = p >= 1 && l >= 0 && p.checked_add(l - 1).is_some_and(|last| last as u64 <= chars.len() as u64);
    if !fits {
        return error(
            format!("`substr` of {l} characters from position {p} is outside the {}-character string", chars.len()),
            cx.span,
            "out of range",
        )
        .map_err(|e| e.with_help("positions start at 1"));
    }
    Ok(Value::Str(chars[(p - 1) as usize..(p - 1 + l) as usize].iter().collect::<String>().into()))
}

/// C's `atof`: leading blanks skipped, the longest numeric prefix read (sign, digits,
/// a fraction, an exponent), 0 if there is none. One pass over the text.
fn atof(s: &str) -> f64 {
    let t = s.trim_start().as_bytes();
    let digits = |from: usize| from + t[from..].iter().take_while(|b| b.is_ascii_digit()).count();
    let mut end = usize::from(matches!(t.first(), Some(b'+' | b'-')));
    let int_end = digits(end);
    let mut mantissa_digits = int_end - end;
    end = int_end;
    if t.get(end) == Some(&b'.') {
        let frac_end = digits(end + 1);
        mantissa_digits += frac_end - end - 1;
        end = frac_end;
    }
    if mantissa_digits == 0 {
        return 0.0;
    }
    if matches!(t.get(end), Some(b'e' | b'E')) {
        let sign = usize::from(matches!(t.get(end + 1), Some(b'+' | b'-')));
        let exp_end = digits(end + 1 + sign);
        if exp_end > end + 1 + sign {
            end = exp_end;
        }
    }
    std::str::from_utf8(&t[..end]).ok().and_then(|n| n.parse().ok()).unwrap_or(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_and_tiny_vectors_have_a_direction() {
        assert_eq!(direction(DVec3::new(1e300, 0.0, 0.0)), Ok(DVec3::X));
        assert_eq!(direction(DVec3::new(0.0, 1e-320, 0.0)), Ok(DVec3::Y));
        let d = direction(DVec3::new(3e200, 4e200, 0.0)).unwrap();
        assert!((d - DVec3::new(0.6, 0.8, 0.0)).length() < 1e-15);
        assert_eq!(direction(DVec3::ZERO), Err(NoDirection::Zero));
        assert_eq!(direction(DVec3::new(f64::INFINITY, 0.0, 0.0)), Err(NoDirection::NotFinite));
    }

    #[test]
    fn random_numbers_match_pov_ray() {
        let mut s = 42u32;
        assert!((next_random(&mut s) - 0.723583).abs() < 1e-6);
        assert!((next_random(&mut s) - 0.329979).abs() < 1e-6);
    }

    #[test]
    fn rotation_follows_pov_ray() {
        let v = rotation_xyz(DVec3::new(90.0, 90.0, 0.0)) * DVec3::X;
        assert!(v.abs_diff_eq(DVec3::new(0.0, 0.0, -1.0), 1e-12));
        let v = rotation_xyz(DVec3::new(0.0, 90.0, 0.0)) * DVec3::X;
        assert!(v.abs_diff_eq(DVec3::new(0.0, 0.0, -1.0), 1e-12));
        let v = rotation_xyz(DVec3::new(90.0, 0.0, 0.0)) * DVec3::Y;
        assert!(v.abs_diff_eq(DVec3::Z, 1e-12));
    }

    #[test]
    fn str_formats_like_printf() {
        assert_eq!(format_float(5.0, -3, 0), "005");
        assert_eq!(format_float(5.0, 3, 0), "  5");
        assert_eq!(format_float(1.5, 0, -1), "1.500000");
        assert_eq!(format_float(-2.0, -4, 0), "-002");
    }

    #[test]
    fn strcmp_returns_the_code_difference() {
        assert_eq!(strcmp("a", "b"), -1.0);
        assert_eq!(strcmp("A", "a"), -32.0);
        assert_eq!(strcmp("ab", "abc"), -99.0);
        assert_eq!(strcmp("abc", "abc"), 0.0);
    }

    #[test]
    fn atof_reads_the_numeric_prefix() {
        assert_eq!(atof("  3.5abc"), 3.5);
        assert_eq!(atof("x"), 0.0);
        assert_eq!(atof("-2e2"), -200.0);
        assert_eq!(atof("1e"), 1.0);
        assert_eq!(atof(".5."), 0.5);
        assert_eq!(atof("-"), 0.0);
        assert_eq!(atof("7.e1x"), 70.0);
    }
}
