//! The audit table's row: one derived equation as the macro recorded it.

/// One derived equation, as the macro recorded it for audits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EquationInfo {
    /// A stable name, such as `mass_matrix[0][1]` or `eom_torque`.
    pub name: &'static str,
    /// The article's equation number, such as `(18)`, where it is one of the article's.
    pub article: Option<&'static str>,
    /// `lhs = rhs` in the text form.
    pub text: &'static str,
    /// `lhs = rhs` in LaTeX.
    pub latex: &'static str,
}

/// How `equations` prints the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum EquationFormat {
    Text,
    Latex,
}

/// The table as lines `(number) name: lhs = rhs`, in the text or LaTeX form.
pub fn listing(equations: &[EquationInfo], format: EquationFormat) -> String {
    equations
        .iter()
        .map(|e| {
            let number = e.article.map_or(String::new(), |a| format!("{a} "));
            let body = match format {
                EquationFormat::Text => e.text,
                EquationFormat::Latex => e.latex,
            };
            format!("{number}{}: {body}\n", e.name)
        })
        .collect()
}

/// A standalone LaTeX document (article class, amsmath) of the table: each equation under its
/// name, numbered with the article's number (`\tag`) and labelled `eq:NAME` where it is one of
/// the article's, unnumbered otherwise; long ones broken over lines (`multline`); `title` and
/// the names escaped for TeX.
pub fn latex_document(title: &str, equations: &[EquationInfo]) -> String {
    let mut out = format!(
        "\\documentclass[a4paper,10pt]{{article}}\n\
         \\usepackage[margin=15mm,landscape]{{geometry}}\n\
         \\usepackage{{amsmath}}\n\
         \\allowdisplaybreaks\n\
         \\title{{{}}}\n\\date{{}}\n\
         \\begin{{document}}\n\\maketitle\n\
         \\noindent Derived by liftchain at compile time. SI units; angles absolute from \
         $+x$, counter-clockwise positive. Numbers in the right margin are the equation \
         numbers of {}, where an equation is one of the article's.\n\n",
        tex_text(title),
        tex_text(crate::article::CITATION)
    );
    for e in equations {
        let name = tex_text(e.name);
        // Only a numbered equation can carry a label to refer to.
        let tag = e.article.map_or(String::new(), |number| {
            format!(
                "\\tag{{{}}}\\label{{eq:{}}}",
                number.trim_matches(|c| c == '(' || c == ')'),
                e.name
            )
        });
        let lines = break_lines(e.latex, LINE_CHARS);
        let environment = match (lines.len(), e.article) {
            (1, Some(_)) => "equation",
            (1, None) => "equation*",
            (_, Some(_)) => "multline",
            (_, None) => "multline*",
        };
        out.push_str(&format!(
            "\\noindent\\texttt{{{name}}}\n\\begin{{{environment}}}\n{}{tag}\n\\end{{{environment}}}\n\n",
            lines.join(" \\\\\n{} ")
        ));
    }
    out.push_str("\\end{document}\n");
    out
}

/// The longest line of an equation's LaTeX source in the document, in characters: about a
/// landscape A4 line at 10 pt.
const LINE_CHARS: usize = 150;

/// `latex` cut into lines of about `width` characters before a `+` or `−` between terms at
/// the top level (outside braces and `\left … \right`), for `multline`.
fn break_lines(latex: &str, width: usize) -> Vec<&str> {
    let mut lines = Vec::new();
    let (mut depth, mut start) = (0i32, 0);
    for (i, c) in latex.char_indices() {
        let rest = &latex[i..];
        if c == '{' || rest.starts_with("\\left") {
            depth += 1;
        } else if c == '}' || rest.starts_with("\\right") {
            depth -= 1;
        } else if depth == 0
            && (rest.starts_with(" + ") || rest.starts_with(" - "))
            && i - start > width
        {
            lines.push(latex[start..i].trim());
            start = i + 1;
        }
    }
    lines.push(latex[start..].trim());
    lines
}

/// `text` with TeX's special characters escaped, for text mode.
fn tex_text(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '\\' => out.push_str("\\textbackslash{}"),
            '_' | '#' | '%' | '&' | '$' | '{' | '}' => {
                out.push('\\');
                out.push(c);
            }
            '^' => out.push_str("\\textasciicircum{}"),
            '~' => out.push_str("\\textasciitilde{}"),
            '<' => out.push_str("\\textless{}"),
            '>' => out.push_str("\\textgreater{}"),
            _ => out.push(c),
        }
    }
    out
}
