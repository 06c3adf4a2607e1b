//! Measured lifts, one test binary (one link, not six): reading traces, the article's
//! similarity, comparing, fitting, what-if and the load–velocity profile, and the shipped
//! synthetic trace.

mod compare;
mod fit;
mod similarity;
mod synthetic_data;
mod trace;
mod what_if;

#[path = "../support/mod.rs"]
mod support;
use support::liftchain;

/// `liftchain fit --trace TRACE --load-kg 100 --out OUT`, which must succeed; the file's JSON.
fn fit_at_100_kg(trace: &std::path::Path, out: &std::path::Path) -> serde_json::Value {
    let run = liftchain()
        .args([
            "fit",
            "--trace",
            trace.to_str().unwrap(),
            "--load-kg",
            "100",
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    serde_json::from_slice(&std::fs::read(out).unwrap()).unwrap()
}
