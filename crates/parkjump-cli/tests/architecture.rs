//! ARCHITECTURE.md stays true: every path it names exists, every module in
//! its library table and every file listed beside it exists, and every
//! function its equation table names is defined in the file it gives.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn doc() -> String {
    std::fs::read_to_string(root().join("ARCHITECTURE.md")).expect("ARCHITECTURE.md at the repository root")
}

/// The `backticked` spans of `text`.
fn ticked(text: &str) -> Vec<&str> {
    text.split('`').skip(1).step_by(2).collect()
}

/// The table rows (cells, trimmed) of the section whose heading starts with `heading`.
fn table(doc: &str, heading: &str) -> Vec<Vec<String>> {
    let start = doc.find(&format!("## {heading}")).unwrap_or_else(|| panic!("no section '{heading}'"));
    let rest = &doc[start + 3..];
    let section = &rest[..rest.find("\n## ").unwrap_or(rest.len())];
    section
        .lines()
        .filter(|l| l.starts_with('|') && !l.starts_with("|---"))
        .skip(1) // the header
        .map(|l| l.trim_matches('|').split(" | ").map(|c| c.trim().to_string()).collect())
        .collect()
}

#[test]
fn every_path_it_names_exists() {
    let doc = doc();
    let mut checked = 0;
    for t in ticked(&doc) {
        if t.starts_with("crates/") || t.starts_with(".ci/") {
            let p = t.split_whitespace().next().unwrap_or(t);
            assert!(root().join(p).exists(), "ARCHITECTURE.md names {p}, which does not exist");
            checked += 1;
        }
    }
    assert!(checked > 20, "only {checked} paths found: has the document's form changed?");
}

#[test]
fn every_library_module_and_its_files_exist() {
    let src = root().join("crates/parkjump/src");
    let rows = table(&doc(), "The library");
    let listed: Vec<&str> = rows.iter().map(|r| ticked(&r[0])[0].trim_end_matches('/')).collect();
    // Every top-level module of the library has its row.
    for entry in std::fs::read_dir(&src).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        if name != "lib.rs" {
            assert!(listed.contains(&name.as_str()), "library module {name} is missing from ARCHITECTURE.md");
        }
    }
    for row in &rows {
        let module = ticked(&row[0])[0];
        let m = src.join(module);
        assert!(m.exists(), "module {module} listed but {} does not exist", m.display());
        for f in ticked(&row[1]).into_iter().filter(|f| f.ends_with(".rs") && !f.contains('/')) {
            assert!(m.join(f).exists(), "{module}: lists {f}, which is not in {}", m.display());
        }
    }
}

#[test]
fn every_equation_function_is_defined_where_it_says() {
    let rows = table(&doc(), "Where each paper equation lives");
    assert!(rows.len() >= 15, "{rows:?}");
    for row in rows {
        let files: Vec<String> = ticked(&row[2])
            .into_iter()
            .map(|f| std::fs::read_to_string(root().join(f)).unwrap_or_else(|e| panic!("{f}: {e}")))
            .collect();
        for name in ticked(&row[3]) {
            let func = name.rsplit("::").next().unwrap_or(name).trim_end_matches("()");
            assert!(
                files.iter().any(|text| text.contains(&format!("fn {func}("))),
                "{}: `{name}` is not defined in {}",
                row[0],
                row[2]
            );
        }
    }
}
