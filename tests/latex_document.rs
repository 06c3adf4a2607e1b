//! `equations --format latex --out FILE`: a standalone document of the audit table that a
//! real TeX engine compiles — the article's press, and the three-link example with its muscle
//! (names with underscores, the muscle's length as a named quantity). Where `CI` is set, TeX
//! must be there (`.ci/run` installs Debian's texlive-latex-base); elsewhere a machine
//! without pdflatex checks the document's text only and says so.

#[path = "../examples/three_link.rs"]
#[allow(dead_code)]
mod example;

use liftchain::ChainModel;
use liftchain::app::equations_to;
use liftchain::model::EquationFormat;
use liftchain::models::two_link_press as press;

/// Writes the document of `equations` into `dir` through the command's own path.
fn document(dir: &std::path::Path, name: &str, equations: &[liftchain::EquationInfo]) -> String {
    let path = dir.join(format!("{name}.tex"));
    let said = equations_to(
        equations,
        "A title_with #, & and %",
        EquationFormat::Latex,
        Some(&path),
    )
    .map_err(|e| e.0)
    .unwrap();
    assert!(said.contains(&path.display().to_string()), "{said}");
    std::fs::read_to_string(&path).unwrap()
}

/// pdflatex on `name.tex` in `dir`, stopping at the first error; `None` without TeX.
fn compile(dir: &std::path::Path, name: &str) -> Option<Result<(), String>> {
    let run = std::process::Command::new("pdflatex")
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            &format!("{name}.tex"),
        ])
        .current_dir(dir)
        .output();
    match run {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            assert!(
                std::env::var_os("CI").is_none(),
                "CI must have pdflatex (.ci/run installs it)"
            );
            eprintln!("pdflatex is not installed: the documents' text is checked, not compiled");
            None
        }
        Err(e) => Some(Err(e.to_string())),
        Ok(out) if out.status.success() && dir.join(format!("{name}.pdf")).is_file() => {
            Some(Ok(()))
        }
        Ok(out) => Some(Err(String::from_utf8_lossy(&out.stdout).into_owned())),
    }
}

#[test]
fn the_equations_compile_as_a_latex_document() {
    let dir = tempfile::tempdir().unwrap();
    let tables = [
        ("press", press::Model::equations()),
        ("three_link", example::three_link_press::Model::equations()),
    ];
    for (name, equations) in tables {
        let tex = document(dir.path(), name, equations);
        assert!(tex.starts_with("\\documentclass"), "{name}");
        assert!(tex.contains("\\usepackage{amsmath}"));
        assert!(
            tex.contains("A title\\_with \\#, \\& and \\%"),
            "the title is escaped"
        );
        // Every equation once, under its escaped name, numbered where it is the article's.
        for e in equations {
            let name = format!("\\texttt{{{}}}", e.name.replace('_', "\\_"));
            assert_eq!(tex.matches(&name).count(), 1, "{name}");
            if let Some(number) = e.article {
                let tag = format!(
                    "\\tag{{{}}}\\label{{eq:{}}}",
                    number.trim_matches(['(', ')']),
                    e.name
                );
                assert!(tex.contains(&tag), "{}: {tag}", e.name);
            }
        }
        if let Some(compiled) = compile(dir.path(), name) {
            compiled.unwrap_or_else(|log| panic!("{name}.tex does not compile:\n{log}"));
        }
    }
    let press_tex = std::fs::read_to_string(dir.path().join("press.tex")).unwrap();
    assert!(press_tex.contains("\\tag{18}") && press_tex.contains("\\tag{A1}"));
}

#[test]
fn the_muscle_length_is_named_once() {
    let rows = example::three_link_press::Model::equations();
    assert_eq!(rows[0].name, "muscle_length[triceps_long]");
    assert!(rows[0].text.starts_with("ell_triceps_long = sqrt("));
    // No other row spells the length out; the muscle's rows use its name.
    assert!(rows[1..].iter().all(|e| !e.text.contains("sqrt(")));
    let named: Vec<&str> = rows
        .iter()
        .filter(|e| e.text.contains("ell_triceps_long"))
        .map(|e| e.name)
        .collect();
    for row in ["actuation[0]", "actuation[1]", "actuator_power"] {
        assert!(named.contains(&row), "{row} in {named:?}");
    }
}
