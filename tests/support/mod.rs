//! What the command-line tests of every test binary share: the binary, a run that must
//! succeed, and one that must be refused (exit code 2, one message, nothing on stdout).

// Each test binary uses a part of this.
#![allow(dead_code)]

use assert_cmd::Command;

/// The command line, as a user runs it.
pub fn liftchain() -> Command {
    Command::cargo_bin("liftchain").unwrap()
}

/// The standard output of a run that must succeed.
pub fn run(args: &[&str]) -> String {
    let out = liftchain().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The standard output of a run that must succeed, as JSON.
pub fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&run(args)).unwrap()
}

/// The message of a run that must be refused: exit code 2, no panic, nothing on stdout.
pub fn refused(args: &[&str]) -> String {
    let out = liftchain().args(args).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(out.stdout.is_empty(), "{args:?}");
    err
}

/// A run that must be refused with a message containing `needle`.
pub fn fails(args: &[&str], needle: &str) {
    let err = refused(args);
    assert!(err.contains(needle), "{args:?}: {err}");
}
