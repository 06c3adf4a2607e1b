//! Printing a `Program` as Rust source: shared operations become `let` bindings, so no
//! subexpression (and no sine or cosine of one angle) is computed twice.

use crate::eval::rational_to_f64;
use crate::program::{Op, Program};
use crate::symbol::Symbol;

/// A program as Rust: `let` statements, then one expression per output.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RustCode {
    /// `let tN = …;` statements, in evaluation order.
    pub lets: Vec<String>,
    /// The expression of each output, in the program's output order.
    pub outputs: Vec<String>,
}

impl RustCode {
    /// The statements and outputs as one block: `{ let …; (out0, out1) }` (or `{ …; out0 }`).
    pub fn block(&self) -> String {
        let tail = match self.outputs.as_slice() {
            [one] => one.clone(),
            many => format!("({})", many.join(", ")),
        };
        let mut s = String::from("{\n");
        for l in &self.lets {
            s.push_str("    ");
            s.push_str(l);
            s.push('\n');
        }
        s.push_str("    ");
        s.push_str(&tail);
        s.push_str("\n}");
        s
    }
}

/// Binding strength of a printed Rust expression, loosest first.
#[derive(Clone, Copy, PartialEq, PartialOrd)]
enum Prec {
    Sum,
    Product,
    Prefix,
    Postfix,
}

impl Program {
    /// Prints the program; `name` gives the Rust expression for each symbol (such as `p.m1`).
    pub fn to_rust(&self, name: &dyn Fn(&Symbol) -> String) -> RustCode {
        let mut temps = vec![None; self.ops.len()];
        let mut lets = Vec::new();
        let printer = |temps: &[Option<String>], i: usize| {
            Printer {
                program: self,
                temps,
                name,
            }
            .expr(i, Prec::Sum)
        };
        let live_shared: Vec<usize> = (0..self.ops.len()).filter(|&i| self.shared[i]).collect();
        for i in live_shared {
            let code = printer(&temps, i);
            let t = format!("t{}", lets.len());
            lets.push(format!("let {t} = {code};"));
            temps[i] = Some(t);
        }
        let outputs = self
            .outputs
            .iter()
            .map(|&(_, i)| printer(&temps, i))
            .collect();
        RustCode { lets, outputs }
    }
}

struct Printer<'a> {
    program: &'a Program,
    temps: &'a [Option<String>],
    name: &'a dyn Fn(&Symbol) -> String,
}

impl Printer<'_> {
    /// Operand `i` printed to bind at least as tightly as `ctx`.
    fn expr(&self, i: usize, ctx: Prec) -> String {
        let (s, p) = self.prec(i);
        if p < ctx { format!("({s})") } else { s }
    }

    fn operand(&self, i: usize, ctx: Prec) -> String {
        match &self.temps[i] {
            Some(t) => t.clone(),
            None => self.expr(i, ctx),
        }
    }

    fn receiver(&self, i: usize) -> String {
        if let (Op::Const(c), None) = (&self.program.ops[i], &self.temps[i]) {
            return format!("{:?}_f64", rational_to_f64(c));
        }
        self.operand(i, Prec::Postfix)
    }

    fn prec(&self, i: usize) -> (String, Prec) {
        if let Some(t) = &self.temps[i] {
            return (t.clone(), Prec::Postfix);
        }
        match &self.program.ops[i] {
            Op::Const(c) => (format!("{:?}", rational_to_f64(c)), Prec::Postfix),
            Op::Sym(s) => ((self.name)(s), Prec::Postfix),
            Op::Sum(ts) => {
                let mut out = String::new();
                for (k, &(neg, j)) in ts.iter().enumerate() {
                    let t = self.operand(j, Prec::Product);
                    match (k, neg) {
                        (0, false) => out.push_str(&t),
                        (0, true) => out.push_str(&format!("-{}", self.operand(j, Prec::Prefix))),
                        (_, false) => out.push_str(&format!(" + {t}")),
                        (_, true) => out.push_str(&format!(" - {t}")),
                    }
                }
                (out, Prec::Sum)
            }
            Op::Neg(a) => (format!("-{}", self.operand(*a, Prec::Prefix)), Prec::Prefix),
            Op::Mul(fs) => {
                let parts: Vec<String> =
                    fs.iter().map(|&j| self.operand(j, Prec::Prefix)).collect();
                (parts.join(" * "), Prec::Product)
            }
            Op::Div(a, b) => (
                format!(
                    "{} / {}",
                    self.operand(*a, Prec::Product),
                    self.operand(*b, Prec::Prefix)
                ),
                Prec::Product,
            ),
            Op::Powi(a, n) => (format!("{}.powi({n})", self.receiver(*a)), Prec::Postfix),
            Op::Sqrt(a) => (format!("{}.sqrt()", self.receiver(*a)), Prec::Postfix),
            Op::Sin(a) => (format!("{}.sin()", self.receiver(*a)), Prec::Postfix),
            Op::Cos(a) => (format!("{}.cos()", self.receiver(*a)), Prec::Postfix),
            Op::Acos(a) => (format!("{}.acos()", self.receiver(*a)), Prec::Postfix),
            Op::Atan2(a, b) => (
                format!(
                    "{}.atan2({})",
                    self.receiver(*a),
                    self.operand(*b, Prec::Sum)
                ),
                Prec::Postfix,
            ),
        }
    }
}
