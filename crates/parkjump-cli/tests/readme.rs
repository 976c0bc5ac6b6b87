//! Runs every command of the repository's README, as written, and fails on
//! the first that does not succeed: the README's examples are a contract.
//!
//! Commands run in a scratch copy of the repository root (its `examples/`
//! folder), so the files they write (`jump.svg`, `reproduce-out/`, …) do not
//! land in the working tree. `parkjump …` is the binary under test, which is
//! what `cargo install --path crates/parkjump-cli` puts on the PATH; the
//! README's `cargo run --release --bin parkjump -- ARGS` line runs as
//! `parkjump ARGS`. `cargo test` and `cargo install` lines are the set-up and
//! are not re-run from inside the test suite; any other command is an error,
//! so the README cannot grow a command this test does not run.

use std::path::{Path, PathBuf};
use std::process::Command;

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().expect("repository root")
}

/// The command lines of the README's ```sh blocks, comments stripped.
fn readme_commands(readme: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut in_sh = false;
    for line in readme.lines() {
        let t = line.trim();
        if t.starts_with("```") {
            in_sh = !in_sh && t == "```sh";
            continue;
        }
        if !in_sh {
            continue;
        }
        let cmd = match t.find(" #") {
            Some(i) => &t[..i],
            None if t.starts_with('#') => "",
            None => t,
        };
        if !cmd.trim().is_empty() {
            out.push(cmd.trim().to_string());
        }
    }
    out
}

/// The parkjump arguments of a README line, or `None` for a set-up line.
fn parkjump_args(cmd: &str) -> Option<Vec<String>> {
    assert!(
        !cmd.contains(['"', '\'', '|', '>', '<', '&', ';', '$', '`', '\\']),
        "README line needs a shell; keep examples to plain words: {cmd}"
    );
    let words: Vec<String> = cmd.split_whitespace().map(str::to_string).collect();
    match words.first().map(String::as_str) {
        Some("parkjump") => Some(words[1..].to_vec()),
        Some("cargo") if words.starts_with(&["cargo".into(), "run".into()]) => {
            let sep = words.iter().position(|w| w == "--").expect("cargo run line has `--`");
            assert!(words.contains(&"parkjump".to_string()), "cargo run of another binary: {cmd}");
            Some(words[sep + 1..].to_vec())
        }
        Some("cargo") if matches!(words.get(1).map(String::as_str), Some("test" | "install")) => None,
        _ => panic!("README command this test does not know how to run: {cmd}"),
    }
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let dest = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &dest);
        } else {
            std::fs::copy(e.path(), dest).unwrap();
        }
    }
}

#[test]
fn readme_keeps_its_first_two_commands() {
    let readme = std::fs::read_to_string(repo_root().join("README.md")).unwrap();
    let cmds = readme_commands(&readme);
    assert!(cmds.len() > 10, "README has {} commands", cmds.len());
    assert_eq!(cmds[0], "cargo run --release --bin parkjump -- design");
    assert_eq!(cmds[1], "cargo test --workspace");
    assert!(cmds.iter().any(|c| c == "cargo install --path crates/parkjump-cli"), "no install line");
}

#[test]
fn every_readme_command_runs() {
    let root = repo_root();
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let scratch = std::env::temp_dir().join(format!("parkjump-readme-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&scratch);
    copy_dir(&root.join("examples"), &scratch.join("examples"));
    let mut ran = 0;
    for cmd in readme_commands(&readme) {
        let Some(args) = parkjump_args(&cmd) else { continue };
        let out = Command::new(env!("CARGO_BIN_EXE_parkjump"))
            .args(&args)
            .current_dir(&scratch)
            .env_remove("RUST_BACKTRACE")
            .output()
            .expect("run parkjump");
        assert!(out.status.success(), "README command failed: {cmd}\nstderr: {}", String::from_utf8_lossy(&out.stderr));
        assert!(!out.stdout.is_empty() || args.iter().any(|a| a.starts_with("--out")), "no output: {cmd}");
        // Every file the command names after an output flag must now exist.
        for w in args.windows(2) {
            if matches!(w[0].as_str(), "--svg" | "--csv" | "--out" | "--build-sheet") {
                assert!(scratch.join(&w[1]).exists(), "{cmd}: {} was not written", w[1]);
            }
        }
        ran += 1;
    }
    let _ = std::fs::remove_dir_all(&scratch);
    assert!(ran > 10, "ran only {ran} README commands");
}

#[test]
fn every_readme_link_and_example_file_exists() {
    let root = repo_root();
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    // The folder beside the repository that users do not have (spelt in two
    // parts so that this test is not itself such a pointer).
    let outside = concat!("..", "/", "shared");
    assert!(!readme.contains(outside), "README points outside the repository");
    for word in readme.split(|c: char| c.is_whitespace() || "()`[]".contains(c)) {
        let word = word.trim_end_matches([',', '.', ':']);
        if (word.starts_with("examples/") || word.starts_with("docs/")) && !word.ends_with('/') {
            assert!(root.join(word).exists(), "README names {word}, which is not in the repository");
        }
    }
    for doc in ["docs/conventions.md", "docs/modelling.md", "docs/file-formats.md"] {
        assert!(readme.contains(doc), "README does not link {doc}");
        let text = std::fs::read_to_string(root.join(doc)).unwrap();
        assert!(!text.contains(outside), "{doc} points outside the repository");
    }
}

#[test]
fn parser_sees_comments_and_set_up_lines() {
    let md = "text\n```sh\n# a comment\nparkjump fly --speed-m-s 3   # why\ncargo test --workspace\n```\n```text\nparkjump no\n```\n";
    let cmds = readme_commands(md);
    assert_eq!(cmds, vec!["parkjump fly --speed-m-s 3", "cargo test --workspace"]);
    assert_eq!(parkjump_args(&cmds[0]).unwrap(), vec!["fly", "--speed-m-s", "3"]);
    assert!(parkjump_args(&cmds[1]).is_none());
}
