//! A seeded generator of scenes from the language's constructs: blocks, settings,
//! directives and expressions, nested at random, then sometimes corrupted (text cut
//! out, repeated, or sprinkled with tokens, keywords, control characters and line
//! breaks of every kind). The same seed gives the same scene on every machine.
//!
//! The generator aims at the interesting edges rather than at valid scenes: names are
//! drawn from a small pool so that uses meet declarations, numbers include the huge,
//! the tiny and zero, loops usually end, and macros may call themselves.

use crate::syntax::keywords;

/// A small, fast, seedable generator (xorshift64*).
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// A number in `0..n` (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// True one time in `n`.
    pub fn one_in(&mut self, n: usize) -> bool {
        self.below(n) == 0
    }

    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }
}

/// Variable names: few, so that uses meet declarations.
const NAMES: &[&str] = &["A", "B", "C", "I", "N", "S", "Obj", "Tex", "Pig", "Fin", "T1", "Red", "White"];

/// Macro names, and how many parameters each takes.
const MACROS: &[(&str, usize)] = &[("Mac", 0), ("Two", 2), ("Rec", 1)];

const NUMBERS: &[&str] = &[
    "0",
    "1",
    "-1",
    "2",
    "0.5",
    ".25",
    "3",
    "10",
    "255",
    "1e3",
    "1e-3",
    "1e300",
    "-1e300",
    "1e-300",
    "1e39",
    "1e50",
    "4294967296",
    "0.001",
    "1e308",
    "7.5",
];

/// Built-in functions with their argument counts.
const FUNCTIONS: &[(&str, usize)] = &[
    ("abs", 1),
    ("sin", 1),
    ("tan", 1),
    ("asin", 1),
    ("acosh", 1),
    ("bitwise_or", 2),
    ("asc", 1),
    ("dimensions", 1),
    ("vturbulence", 4),
    ("datetime", 2),
    ("sum", 4),
    ("prod", 4),
    ("internal", 1),
    ("cos", 1),
    ("sqrt", 1),
    ("pow", 2),
    ("exp", 1),
    ("log", 1),
    ("ln", 1),
    ("int", 1),
    ("floor", 1),
    ("ceil", 1),
    ("mod", 2),
    ("div", 2),
    ("min", 3),
    ("max", 2),
    ("atan2", 2),
    ("select", 3),
    ("vlength", 1),
    ("vnormalize", 1),
    ("vcross", 2),
    ("vdot", 2),
    ("vrotate", 2),
    ("vaxis_rotate", 3),
    ("seed", 1),
    ("rand", 1),
    ("str", 3),
    ("concat", 2),
    ("strlen", 1),
    ("strcmp", 2),
    ("substr", 3),
    ("chr", 1),
    ("val", 1),
    ("vstr", 5),
    ("strupr", 1),
    ("strlwr", 1),
    ("defined", 1),
    ("radians", 1),
    ("bitwise_and", 2),
];

const STRINGS: &[&str] = &[
    "\"\"",
    "\"text\"",
    "\"colors.inc\"",
    "\"a\\nb\"",
    "\"tab\\tend\"",
    "\"\\q\"",
    "\"\\x00\"",
    "\"\\\"\"",
    "\"%s\"",
    "\"é ü\"",
    "\"\\\\\"",
];

/// Tokens sprinkled into a scene to corrupt it.
const NOISE: &[&str] = &[
    "{",
    "}",
    "(",
    ")",
    "<",
    ">",
    "[",
    "]",
    ",",
    ";",
    "#end",
    "#declare",
    "#if",
    "#else",
    "#while",
    "#macro",
    "#",
    "\"",
    "/*",
    "*/",
    "//",
    "\r",
    "\r\n",
    "\n",
    "\t",
    "\x0b",
    "\x1b[2J",
    "\u{7}",
    "\u{0}",
    "é",
    "\u{202e}",
    "\u{feff}",
    "1e400",
    "1.2.3",
    "0x1F",
    "..",
    "=",
    "==",
    "!",
    "?",
    ":",
    ".x",
    ".red",
    "\\",
    "9999999999",
    "// café\n",
    "/* é */",
    "\"é\"",
    "é{",
    "{é",
    "\u{fffd}",
];

/// The scene for `seed`: generated from the constructs, or, when `bases` is not empty,
/// sometimes one of them mutated instead.
pub fn scene(seed: u64, bases: &[String]) -> String {
    let mut rng = Rng::new(seed);
    let mut text = if !bases.is_empty() && rng.one_in(2) {
        bases[rng.below(bases.len())].clone()
    } else {
        let mut g = Generator { rng: rng.clone(), out: String::new() };
        for _ in 0..1 + g.rng.below(10) {
            g.item(0);
        }
        rng = g.rng;
        g.out
    };
    if rng.below(5) < 2 {
        corrupt(&mut rng, &mut text);
    }
    text
}

/// Applies one to four corruptions.
fn corrupt(rng: &mut Rng, text: &mut String) {
    for _ in 0..1 + rng.below(4) {
        let len = text.len();
        let at = boundary(text, rng.below(len + 1));
        let to = boundary(text, (at + rng.below(64)).min(len));
        match rng.below(6) {
            0 => text.replace_range(at..to, ""),
            1 => {
                let piece = text[at..to].to_string();
                text.insert_str(at, &piece.repeat(1 + rng.below(3)));
            }
            2 => text.insert_str(at, rng.pick(NOISE)),
            3 => {
                let words = keywords::all_keywords();
                text.insert_str(at, &format!(" {} ", rng.pick(&words)));
            }
            4 => text.truncate(at),
            _ => {
                let piece: String = (0..1 + rng.below(8)).map(|_| (b' ' + rng.below(95) as u8) as char).collect();
                text.insert_str(at, &piece);
            }
        }
    }
}

/// The nearest character boundary at or before `i`.
fn boundary(text: &str, mut i: usize) -> usize {
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

struct Generator {
    rng: Rng,
    out: String,
}

/// Nesting stops growing past this depth.
const MAX_DEPTH: usize = 4;

impl Generator {
    fn push(&mut self, s: &str) {
        self.out.push_str(s);
    }

    fn name(&mut self) -> &'static str {
        self.rng.pick(NAMES)
    }

    /// One top-level or body item: an object, a setting block or a directive.
    fn item(&mut self, depth: usize) {
        let choices = if depth >= MAX_DEPTH { 3 } else { 16 };
        match self.rng.below(choices) {
            0 | 1 => self.object(depth),
            2 => self.declare(depth),
            3 => self.if_directive(depth),
            4 => self.while_loop(depth),
            5 => self.for_loop(depth),
            6 => self.switch(depth),
            7 => self.macro_def(depth),
            8 => self.macro_call(depth),
            9 => self.camera(),
            10 => self.light(),
            11 => self.settings(),
            12 => self.include(),
            13 => self.message(depth),
            14 => {
                let n = self.name();
                self.push(&format!("#undef {n}\n"));
            }
            _ => {
                let s = if self.rng.one_in(4) { "#break\n" } else { "#version 3.7;\n" };
                self.push(s);
            }
        }
    }

    fn body(&mut self, depth: usize) {
        for _ in 0..self.rng.below(4) {
            self.item(depth + 1);
        }
    }

    fn object(&mut self, depth: usize) {
        let e = |g: &mut Generator| g.expr(depth + 1);
        let v = |g: &mut Generator| g.vector(depth + 1);
        let head = match self.rng.below(9) {
            0 | 1 => format!("sphere {{ {}, {}", v(self), e(self)),
            2 => format!("box {{ {}, {}", v(self), v(self)),
            3 => format!("cylinder {{ {}, {}, {}{}", v(self), v(self), e(self), self.maybe(" open")),
            4 => format!("cone {{ {}, {}, {}, {}{}", v(self), e(self), v(self), e(self), self.maybe(" open")),
            5 => format!("plane {{ {}, {}", v(self), e(self)),
            6 if depth < MAX_DEPTH => {
                self.push("union {\n");
                for _ in 0..self.rng.below(4) {
                    self.object(depth + 1);
                }
                String::new()
            }
            7 => format!("object {{ {}", self.name()),
            _ => format!("light_source {{ {}, {}{}", v(self), self.colour(depth + 1), self.maybe(" shadowless")),
        };
        self.push(&head);
        for _ in 0..self.rng.below(4) {
            self.push(" ");
            self.modifier(depth + 1);
        }
        self.push(" }\n");
    }

    fn maybe(&mut self, s: &str) -> String {
        if self.rng.one_in(3) { s.to_string() } else { String::new() }
    }

    fn modifier(&mut self, depth: usize) {
        match self.rng.below(11) {
            0 => {
                let t = self.transform(depth);
                self.push(&t);
            }
            1 | 2 => {
                let p = self.pigment(depth);
                self.push(&p);
            }
            3 | 4 => {
                let f = self.finish(depth);
                self.push(&f);
            }
            5 => {
                let (p, f) = (self.pigment(depth), self.finish(depth));
                self.push(&format!("texture {{ {p} {f} }}"));
            }
            6 => {
                let e = self.expr(depth);
                self.push(&format!("interior {{ ior {e} }}"));
            }
            7 => {
                let s = self.rng.pick(&["no_shadow", "hollow", "open", "inverse"]);
                self.push(s);
            }
            8 => {
                let n = self.name();
                self.push(&format!("transform {n}"));
            }
            9 => {
                let t = self.transform(depth);
                let inverse = if self.rng.one_in(3) { " inverse" } else { "" };
                self.push(&format!("transform {{ {t}{inverse} }}"));
            }
            _ => {
                let t = self.transform(depth);
                self.push(&t);
            }
        }
    }

    fn transform(&mut self, depth: usize) -> String {
        match self.rng.below(5) {
            0 => format!("translate {}", self.vector(depth)),
            1 => format!("rotate {}", self.vector(depth)),
            2 => format!("scale {}", self.expr(depth)),
            3 => {
                let items: Vec<String> = (0..12).map(|_| self.rng.pick(NUMBERS).to_string()).collect();
                format!("matrix <{}>", items.join(", "))
            }
            _ => format!("scale {}", self.vector(depth)),
        }
    }

    fn pigment(&mut self, depth: usize) -> String {
        let inner = match self.rng.below(4) {
            0 => format!("checker {}, {}", self.colour(depth), self.colour(depth)),
            1 => self.name().to_string(),
            2 if depth < MAX_DEPTH => format!("checker pigment {{ {} }}, {}", self.colour(depth), self.name()),
            _ => self.colour(depth),
        };
        let t = if self.rng.one_in(3) { format!(" {}", self.transform(depth)) } else { String::new() };
        format!("pigment {{ {inner}{t} }}")
    }

    fn finish(&mut self, depth: usize) -> String {
        let settings = ["ambient", "diffuse", "phong", "phong_size", "specular", "roughness", "metallic", "brilliance"];
        let mut s = String::from("finish { ");
        for _ in 0..self.rng.below(4) {
            let k = self.rng.pick(&settings);
            let e = self.expr(depth);
            s.push_str(&format!("{k} {e} "));
        }
        if self.rng.one_in(3) {
            let r = self.expr(depth);
            s.push_str(&format!("reflection {{ {r}, 1 fresnel falloff 2 }} "));
        } else if self.rng.one_in(3) {
            s.push_str(&format!("reflection {} ", self.expr(depth)));
        }
        s.push('}');
        s
    }

    fn declare(&mut self, depth: usize) {
        let kw = if self.rng.one_in(3) { "#local" } else { "#declare" };
        let n = self.name();
        let value = match self.rng.below(6) {
            0 => {
                let saved = std::mem::take(&mut self.out);
                self.object(depth + 1);
                std::mem::replace(&mut self.out, saved)
            }
            1 => self.pigment(depth + 1),
            2 => self.finish(depth + 1),
            3 => format!("transform {{ {} }}", self.transform(depth + 1)),
            _ => format!("{};", self.expr(depth + 1)),
        };
        self.push(&format!("{kw} {n} = {value}\n"));
    }

    fn if_directive(&mut self, depth: usize) {
        if self.rng.one_in(3) {
            let kw = if self.rng.one_in(2) { "#ifdef" } else { "#ifndef" };
            let n = self.name();
            self.push(&format!("{kw} ({n})\n"));
        } else {
            let c = self.condition(depth);
            self.push(&format!("#if ({c})\n"));
        }
        self.body(depth);
        if self.rng.one_in(3) {
            let c = self.condition(depth);
            self.push(&format!("#elseif ({c})\n"));
            self.body(depth);
        }
        if self.rng.one_in(2) {
            self.push("#else\n");
            self.body(depth);
        }
        self.push("#end\n");
    }

    fn while_loop(&mut self, depth: usize) {
        let n = self.name();
        let limit = self.rng.pick(NUMBERS);
        match self.rng.below(3) {
            0 => {
                let c = self.condition(depth);
                self.push(&format!("#while ({c})\n"));
                self.body(depth);
            }
            _ => {
                self.push(&format!("#declare {n} = 0;\n#while ({n} < {limit})\n"));
                self.body(depth);
                let step = if self.rng.one_in(4) { "0" } else { "1" };
                self.push(&format!("#declare {n} = {n} + {step};\n"));
            }
        }
        self.push("#end\n");
    }

    fn for_loop(&mut self, depth: usize) {
        let n = self.name();
        let (a, b) = (self.rng.pick(NUMBERS), self.rng.pick(&["0", "3", "10", "-2", "1e300"]));
        let step =
            if self.rng.one_in(3) { format!(", {}", self.rng.pick(&["1", "-1", "0", "0.5"])) } else { String::new() };
        self.push(&format!("#for ({n}, {a}, {b}{step})\n"));
        self.body(depth);
        self.push("#end\n");
    }

    fn switch(&mut self, depth: usize) {
        let e = self.expr(depth);
        self.push(&format!("#switch ({e})\n"));
        for _ in 0..1 + self.rng.below(3) {
            if self.rng.one_in(2) {
                let v = self.rng.pick(NUMBERS);
                self.push(&format!("#case ({v})\n"));
            } else {
                let (a, b) = (self.rng.pick(NUMBERS), self.rng.pick(NUMBERS));
                self.push(&format!("#range ({a}, {b})\n"));
            }
            self.body(depth);
            if self.rng.one_in(2) {
                self.push("#break\n");
            }
        }
        if self.rng.one_in(2) {
            self.push("#else\n");
            self.body(depth);
        }
        self.push("#end\n");
    }

    fn macro_def(&mut self, depth: usize) {
        let (name, arity) = self.rng.pick(MACROS);
        let params: Vec<&str> = ["P", "Q"].iter().take(arity).copied().collect();
        self.push(&format!("#macro {name}({})\n", params.join(", ")));
        if name == "Rec" {
            self.push("#if (P > 0) Rec(P - 1) #end\n");
        }
        if self.rng.one_in(2) {
            let e = self.expr(depth + 1);
            self.push(&format!("({e})\n"));
        } else {
            self.body(depth);
        }
        self.push("#end\n");
    }

    fn macro_call(&mut self, depth: usize) {
        let call = self.call(depth);
        self.push(&format!("{call}\n"));
    }

    fn call(&mut self, depth: usize) -> String {
        let (name, arity) = self.rng.pick(MACROS);
        let arity = if self.rng.one_in(5) { self.rng.below(4) } else { arity };
        let args: Vec<String> = (0..arity).map(|_| self.expr(depth + 1)).collect();
        format!("{name}({})", args.join(", "))
    }

    fn camera(&mut self) {
        let settings = ["location", "look_at", "right", "up", "direction", "sky", "angle"];
        self.push("camera { ");
        for _ in 0..self.rng.below(5) {
            let k = self.rng.pick(&settings);
            let v = if k == "angle" { self.rng.pick(NUMBERS).to_string() } else { self.vector(2) };
            self.push(&format!("{k} {v} "));
        }
        if self.rng.one_in(4) {
            self.push("perspective ");
        }
        self.push("}\n");
    }

    fn light(&mut self) {
        let (v, c) = (self.vector(2), self.colour(2));
        let fade = if self.rng.one_in(3) { " fade_distance 2 fade_power 2" } else { "" };
        self.push(&format!("light_source {{ {v}, {c}{fade} }}\n"));
    }

    fn settings(&mut self) {
        if self.rng.one_in(2) {
            let c = self.colour(2);
            self.push(&format!("background {{ {c} }}\n"));
            return;
        }
        let pairs = ["ambient_light", "max_trace_level", "adc_bailout", "assumed_gamma"];
        self.push("global_settings { ");
        for _ in 0..self.rng.below(4) {
            let k = self.rng.pick(&pairs);
            let v = self.rng.pick(NUMBERS);
            self.push(&format!("{k} {v} "));
        }
        self.push("}\n");
    }

    fn include(&mut self) {
        let name = self.rng.pick(&["colors.inc", "finish.inc", "colors", "nothing_here.inc", "", ".", "/dev/null"]);
        self.push(&format!("#include \"{name}\"\n"));
    }

    fn message(&mut self, depth: usize) {
        let kw = self.rng.pick(&["#debug", "#debug", "#warning", "#error"]);
        let s = self.string(depth);
        self.push(&format!("{kw} {s}\n"));
    }

    fn condition(&mut self, depth: usize) -> String {
        let ops = ["<", "<=", "=", "!=", ">=", ">", "&", "|"];
        let (a, b) = (self.expr(depth + 1), self.expr(depth + 1));
        format!("{a} {} {b}", self.rng.pick(&ops))
    }

    fn string(&mut self, depth: usize) -> String {
        match self.rng.below(5) {
            0 => format!("concat({}, {})", self.string(depth + 1), self.string(depth + 1)),
            1 => format!("str({}, 0, 3)", self.expr(depth + 1)),
            2 => format!("chr({})", self.rng.pick(&["27", "7", "0", "65", "233", "8238", "70000"])),
            3 if depth < MAX_DEPTH => format!("concat({}, \"\\n\")", self.name()),
            _ => self.rng.pick(STRINGS).to_string(),
        }
    }

    fn vector(&mut self, depth: usize) -> String {
        if depth >= MAX_DEPTH || self.rng.one_in(4) {
            return self.leaf();
        }
        let n = 2 + self.rng.below(4);
        let items: Vec<String> = (0..n).map(|_| self.expr(depth + 1)).collect();
        format!("<{}>", items.join(", "))
    }

    fn colour(&mut self, depth: usize) -> String {
        match self.rng.below(6) {
            0 => format!("rgb {}", self.expr(depth + 1)),
            1 => format!("rgbft {}", self.vector(depth + 1)),
            2 => format!("color {}", self.name()),
            3 => format!("color red {} filter {}", self.expr(depth + 1), self.expr(depth + 1)),
            4 => format!("srgb {}", self.vector(depth + 1)),
            _ => format!("rgb <{}, {}, {}>", self.leaf(), self.leaf(), self.leaf()),
        }
    }

    fn leaf(&mut self) -> String {
        match self.rng.below(6) {
            0 | 1 => self.rng.pick(NUMBERS).to_string(),
            2 => self.name().to_string(),
            3 => self.rng.pick(&["x", "y", "z", "pi", "image_width", "clock", "true", "t", "u", "version"]).to_string(),
            4 => self.rng.pick(STRINGS).to_string(),
            _ => format!("-{}", self.rng.pick(NUMBERS)),
        }
    }

    fn expr(&mut self, depth: usize) -> String {
        if depth >= MAX_DEPTH {
            return self.leaf();
        }
        let ops = ["+", "-", "*", "/", "<", "=", "&"];
        match self.rng.below(10) {
            0..=2 => self.leaf(),
            3 => format!("{} {} {}", self.expr(depth + 1), self.rng.pick(&ops), self.expr(depth + 1)),
            4 => format!("({})", self.condition(depth)),
            5 => format!("{}{}", self.rng.pick(&["-", "!", "+"]), self.expr(depth + 1)),
            6 => {
                let (f, n) = self.rng.pick(FUNCTIONS);
                let n = if self.rng.one_in(6) { self.rng.below(4) } else { n };
                let args: Vec<String> = (0..n).map(|_| self.expr(depth + 1)).collect();
                format!("{f}({})", args.join(", "))
            }
            7 => format!("{}{}", self.vector(depth + 1), self.rng.pick(&[".x", ".y", ".z", ".red", ".t", ".gray"])),
            8 => format!("({} ? {} : {})", self.expr(depth + 1), self.expr(depth + 1), self.expr(depth + 1)),
            _ => self.call(depth),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_seed_gives_the_same_scene() {
        for seed in 0..50 {
            assert_eq!(scene(seed, &[]), scene(seed, &[]));
        }
        let distinct: std::collections::HashSet<String> = (0..50).map(|s| scene(s, &[])).collect();
        assert!(distinct.len() > 40, "only {} distinct scenes", distinct.len());
    }
}
