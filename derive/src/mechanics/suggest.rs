//! "Did you mean": the known name nearest to a misspelt one, as rustc suggests.

/// The candidate nearest to `name` by edit distance (insertions, deletions, substitutions and
/// swaps of two neighbouring characters), if it is within a typo's reach: at most a third of
/// the name's length, and at least one edit. Ties go to the first candidate.
pub fn nearest<'a, S>(name: &str, candidates: impl IntoIterator<Item = &'a S>) -> Option<&'a str>
where
    S: AsRef<str> + ?Sized + 'a,
{
    let reach = (name.chars().count() / 3).max(1);
    candidates
        .into_iter()
        .map(|c| (distance(name, c.as_ref()), c.as_ref()))
        .filter(|(d, _)| *d <= reach)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// `; did you mean `near`?` to end a message about the unknown `name`, or nothing.
pub fn did_you_mean<'a, S>(name: &str, candidates: impl IntoIterator<Item = &'a S>) -> String
where
    S: AsRef<str> + ?Sized + 'a,
{
    nearest(name, candidates).map_or_else(String::new, |n| format!("; did you mean `{n}`?"))
}

/// `did you mean `near`?` for the candidate nearest `name`, or `otherwise` where none is
/// near: the end of a message about an unknown name.
pub fn suggestion<'a, S>(
    name: &str,
    candidates: impl IntoIterator<Item = &'a S>,
    otherwise: impl FnOnce() -> String,
) -> String
where
    S: AsRef<str> + ?Sized + 'a,
{
    nearest(name, candidates).map_or_else(otherwise, |n| format!("did you mean `{n}`?"))
}

/// `` `a`, `b` or `c` ``: the names a message offers instead.
pub fn alternatives(names: &[&str]) -> String {
    match names {
        [] => String::new(),
        [one] => format!("`{one}`"),
        [rest @ .., last] => format!("{} or `{last}`", quoted(rest)),
    }
}

/// `` `a`, `b` ``: names quoted for a message.
pub fn quoted(names: &[&str]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    quoted.join(", ")
}

/// The optimal-string-alignment distance between `a` and `b`, by characters.
fn distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    // d[i][j]: the distance between the first i characters of a and the first j of b.
    let mut d: Vec<Vec<usize>> = (0..=a.len()).map(|i| vec![i; b.len() + 1]).collect();
    d[0] = (0..=b.len()).collect();
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let substitute = d[i - 1][j - 1] + usize::from(a[i - 1] != b[j - 1]);
            let mut best = substitute.min(d[i - 1][j] + 1).min(d[i][j - 1] + 1);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = best;
        }
    }
    d[a.len()][b.len()]
}

#[cfg(test)]
mod tests {
    use super::{distance, nearest};

    #[test]
    fn distances_count_typos() {
        assert_eq!(distance("upper_am", "upper_arm"), 1);
        assert_eq!(distance("froearm", "forearm"), 1);
        assert_eq!(distance("kitten", "sitting"), 3);
        assert_eq!(distance("θ1", "θ2"), 1);
    }

    #[test]
    fn only_near_names_are_suggested() {
        let links = ["upper_arm", "forearm"];
        assert_eq!(nearest("upper_am", &links), Some("upper_arm"));
        assert_eq!(nearest("humerus", &links), None);
        assert_eq!(nearest("thet1", &["theta1", "theta2"]), Some("theta1"));
    }
}
