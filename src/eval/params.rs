//! An object's positional parameters: the values that open its block, as the keyword
//! table lists them (`sphere { <centre>, radius }`), checked for count and type.

use glam::DVec3;

use super::expr::{expect_float, expect_vec3, finite};
use super::value::Value;
use super::{EvalResult, Evaluator, Stop};
use crate::diag::{Diagnostic, Span};
use crate::scene::graph::Colour;
use crate::syntax::keywords::{Kw, Param, ParamType};

/// One converted parameter.
#[derive(Clone, Debug)]
pub(crate) enum Arg {
    Float(f64),
    Vector(DVec3),
    Colour(Colour),
    Coefficients(Vec<f64>),
    /// An optional parameter that was left out.
    Missing,
}

/// The parameters of one object, converted and with their spans.
#[derive(Debug)]
pub(crate) struct Args {
    pub values: Vec<(Arg, Span)>,
}

impl Args {
    pub fn float(&self, i: usize) -> f64 {
        match self.values[i].0 {
            Arg::Float(f) => f,
            _ => 0.0,
        }
    }

    pub fn vec3(&self, i: usize) -> DVec3 {
        match self.values[i].0 {
            Arg::Vector(v) => v,
            _ => DVec3::ZERO,
        }
    }

    pub fn colour(&self, i: usize) -> Option<Colour> {
        match self.values.get(i).map(|(a, _)| a) {
            Some(Arg::Colour(c)) => Some(*c),
            _ => None,
        }
    }

    pub fn coefficients(&self, i: usize) -> &[f64] {
        match &self.values[i].0 {
            Arg::Coefficients(c) => c,
            _ => &[],
        }
    }

    pub fn has(&self, i: usize) -> bool {
        self.values.get(i).is_some_and(|(a, _)| !matches!(a, Arg::Missing))
    }

    pub fn len(&self) -> usize {
        self.values.len()
    }

    pub fn span(&self, i: usize) -> Span {
        self.values[i].1
    }
}

impl Evaluator<'_> {
    /// Checks and converts the values that opened the block of `kw`. `end` is where a
    /// missing parameter would have been written.
    pub(crate) fn positional(&self, kw: Kw, values: &[(Value, Span)], end: Span) -> EvalResult<Args> {
        let spec = kw.info().params.expect("positional: an object with parameters");
        if let Some((_, span)) = values.get(spec.list.len()).filter(|_| spec.rest.is_none()) {
            return Err(Diagnostic::error(
                "rayscene::parameters",
                format!("`{}` takes {}, found one value more", kw.text(), describe_params(spec.list)),
                *span,
            )
            .with_label("one value too many")
            .with_help(format!("write it as {}", spec.usage))
            .into());
        }
        let mut out = Vec::with_capacity(spec.list.len());
        for (i, param) in spec.list.iter().enumerate() {
            match values.get(i) {
                Some((v, span)) => out.push((convert(self, v, *span, param)?, *span)),
                None if param.optional => out.push((Arg::Missing, end)),
                None => return Err(missing(kw, param, spec.usage, values.last().map_or(end, |(_, s)| s.after()))),
            }
        }
        if let Some(rest) = &spec.rest {
            for (v, span) in &values[spec.list.len().min(values.len())..] {
                out.push((convert(self, v, *span, rest)?, *span));
            }
        }
        Ok(Args { values: out })
    }
}

fn convert(ev: &Evaluator<'_>, v: &Value, span: Span, param: &Param) -> EvalResult<Arg> {
    let arg = match param.ty {
        ParamType::Float => Arg::Float(expect_float(v, span, format_args!("a float {}", param.name))?),
        ParamType::Vector => Arg::Vector(expect_vec3(v, span, format_args!("{}", param.name))?),
        ParamType::Colour => Arg::Colour(ev.colour_of(v, span)?),
        ParamType::Coefficients(n) => Arg::Coefficients(coefficients(v, n, span, param)?),
    };
    match &arg {
        Arg::Float(f) => finite(&[*f], span)?,
        Arg::Vector(p) => finite(&p.to_array(), span)?,
        Arg::Colour(c) => finite(&c.to_array(), span)?,
        Arg::Coefficients(c) => finite(c, span)?,
        Arg::Missing => {}
    }
    Ok(arg)
}

fn coefficients(v: &Value, n: usize, span: Span, param: &Param) -> EvalResult<Vec<f64>> {
    let list: Vec<f64> = match v {
        Value::Coefficients(c) => c.to_vec(),
        Value::Vector(vec) => vec.components().to_vec(),
        Value::Poison => return Err(Stop::Poisoned),
        other => {
            return super::error(
                format!("expected {n} {} in `< >`, found {}", param.name, other.type_name()),
                span,
                "not a list of numbers",
            );
        }
    };
    if n != 0 && list.len() != n {
        return super::error(format!("expected {n} {}, found {}", param.name, list.len()), span, "wrong count");
    }
    Ok(list)
}

fn missing(kw: Kw, param: &Param, usage: &str, at: Span) -> Stop {
    Diagnostic::error("rayscene::parameters", format!("`{}` is missing its {}", kw.text(), param.name), at)
        .with_label(format!("the {} goes here", param.name))
        .with_help(format!("write it as {usage}"))
        .into()
}

/// "a centre and a radius".
fn describe_params(list: &[Param]) -> String {
    let names: Vec<String> = list
        .iter()
        .map(|p| {
            let article = if p.name.starts_with(['a', 'e', 'i', 'o', 'u']) { "an" } else { "a" };
            let opt = if p.optional { " (optional)" } else { "" };
            format!("{article} {}{opt}", p.name)
        })
        .collect();
    match names.as_slice() {
        [] => "no values".into(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}
