//! Values by name on the command line: `NAME=VALUE` pairs and comma-separated lists, each
//! checked to be a finite number and one of the model's names.

use super::Failure;
use crate::model::ChainModel;

/// `NAME=VALUE` pairs, each VALUE a finite number and each NAME once; `flag` names the flag
/// for the message. Each of `pairs` is one use of the flag, a comma-separated list.
pub fn named_values(pairs: &[String], flag: &str) -> Result<Vec<(String, f64)>, Failure> {
    let mut out: Vec<(String, f64)> = Vec::new();
    for text in pairs {
        let entries: Vec<&str> = text.split(',').collect();
        for (k, p) in entries.iter().enumerate() {
            if p.trim().is_empty() {
                // A trailing comma is nothing; an empty entry anywhere else is a slip.
                if k > 0 && k + 1 == entries.len() {
                    continue;
                }
                return Err(Failure(format!(
                    "{flag} {text}: an empty entry; write NAME=VALUE pairs separated by commas"
                )));
            }
            let (name, value) = p.split_once('=').ok_or_else(|| {
                Failure(format!(
                    "{flag} {p}: write NAME=VALUE, such as {flag} tau1=40"
                ))
            })?;
            let v: f64 = value
                .trim()
                .parse()
                .map_err(|_| Failure(format!("{flag} {p}: `{value}` is not a number")))?;
            if !v.is_finite() {
                return Err(Failure(format!(
                    "{flag} {p}: the value must be a finite number"
                )));
            }
            let name = name.trim();
            if out.iter().any(|(n, _)| n == name) {
                return Err(Failure(format!(
                    "{flag}: `{name}` is given twice; give each name once"
                )));
            }
            out.push((name.to_string(), v));
        }
    }
    Ok(out)
}

/// Inputs whose muscle tensions (the model's last `TENSIONS`) pull: a negative one is a
/// mistake that names it.
pub fn tensions_pull<M: ChainModel>(u: &[f64]) -> Result<(), Failure> {
    let first = M::INPUTS.len() - M::TENSIONS;
    match (first..u.len()).find(|&i| u[i] < 0.0) {
        Some(i) => Err(Failure(format!(
            "the muscle tension `{}` = {} N: a muscle pulls, so its tension is 0 or more",
            M::INPUTS[i],
            u[i]
        ))),
        None => Ok(()),
    }
}

/// Sets `values[i]` where `names[i]` is `name`; an unknown name is a mistake that lists the
/// model's names.
pub fn assign(
    names: &[&str],
    values: &mut [f64],
    name: &str,
    v: f64,
    what: &str,
) -> Result<(), Failure> {
    let i = names.iter().position(|n| *n == name).ok_or_else(|| {
        Failure(format!(
            "the model has no {what} `{name}`; it has {}",
            names.join(", ")
        ))
    })?;
    values[i] = v;
    Ok(())
}

/// A comma-separated list of exactly `names.len()` finite numbers, in the model's order.
pub fn list(text: &str, names: &[&str], flag: &str) -> Result<Vec<f64>, Failure> {
    let v: Vec<f64> = text
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .map_err(|_| Failure(format!("{flag} {text}: `{x}` is not a finite number")))
        })
        .collect::<Result<_, _>>()?;
    one_per_name(v, names, &format!("{flag} {text}"))
}

/// `v` where it holds exactly `names.len()` finite numbers; `source` (a flag and its text, or
/// a key of a file) says where they come from.
pub fn one_per_name(v: Vec<f64>, names: &[&str], source: &str) -> Result<Vec<f64>, Failure> {
    if let Some(x) = v.iter().find(|x| !x.is_finite()) {
        return Err(Failure(format!("{source}: `{x}` is not a finite number")));
    }
    if v.len() != names.len() {
        return Err(Failure(format!(
            "{source}: give {} values, for {}",
            names.len(),
            names.join(", ")
        )));
    }
    Ok(v)
}

/// The model's inputs, zero where not named.
pub fn inputs(names: &[&str], given: &[String]) -> Result<Vec<f64>, Failure> {
    let mut u = vec![0.0; names.len()];
    for (name, v) in named_values(given, "--inputs")? {
        assign(names, &mut u, &name, v, "input")?;
    }
    Ok(u)
}

/// `--dependent`: coordinate indices, comma-separated, one per constraint condition; `None`
/// where the flag is not given (the simulator then chooses them).
pub fn indices<M: ChainModel>(given: Option<&str>) -> Result<Option<Vec<usize>>, Failure> {
    let Some(text) = given else {
        return Ok(None);
    };
    let source = format!("--dependent {text}");
    let v: Vec<usize> = text
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<usize>()
                .map_err(|_| Failure(format!("{source}: `{x}` is not a coordinate index")))
        })
        .collect::<Result<_, _>>()?;
    one_per_condition::<M>(v, &source).map(Some)
}

/// `v` where it holds one coordinate index per constraint condition, each below the number of
/// coordinates; `source` says where they come from.
pub fn one_per_condition<M: ChainModel>(
    v: Vec<usize>,
    source: &str,
) -> Result<Vec<usize>, Failure> {
    let (n, c) = (M::COORDINATES.len(), M::REACTIONS.len());
    if let Some(i) = v.iter().find(|i| **i >= n) {
        return Err(Failure(format!(
            "{source}: `{i}` is not a coordinate index below {n}"
        )));
    }
    if v.len() != c {
        return Err(Failure(format!(
            "{source}: give {c} indices, one per constraint condition"
        )));
    }
    Ok(v)
}
