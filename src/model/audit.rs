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
    /// Operations in the right side's tree, and once shared subexpressions are reused.
    pub ops: u64,
    pub cse_ops: u64,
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
/// name, numbered with the article's number where it is one of the article's (`\tag`) and
/// unnumbered otherwise, labelled `eq:NAME`; `title` and the names escaped for TeX.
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
         numbers of Evangelista, Rum, Picerno \\& Biscarini, J.~Funct.~Morphol.~Kinesiol. \
         10(3):322 (2025), where an equation is one of the article's.\n\n",
        tex_text(title)
    );
    for e in equations {
        let name = tex_text(e.name);
        let label = format!(
            "\\label{{eq:{}}}",
            e.name.replace(['\\', '{', '}', '#', '%'], "")
        );
        let (environment, tag) = match e.article {
            Some(number) => (
                "equation",
                format!("\\tag{{{}}}", number.trim_matches(|c| c == '(' || c == ')')),
            ),
            None => ("equation*", String::new()),
        };
        out.push_str(&format!(
            "\\noindent\\texttt{{{name}}}\n\\begin{{{environment}}}\n{}{tag}{label}\n\\end{{{environment}}}\n\n",
            e.latex
        ));
    }
    out.push_str("\\end{document}\n");
    out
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
