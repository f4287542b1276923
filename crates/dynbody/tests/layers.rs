//! The module layering of the engine crate, checked against the layer table of
//! `ARCHITECTURE.md` (section "Layers"): a module may refer only to modules of lower layers.
//!
//! The test reads every `.rs` file under `crates/dynbody/src`, drops comments, and collects
//! each `crate::<module>` path (in `use` lines and inline paths alike). A reference from a
//! module to one of the same or a higher layer fails, naming the file and the line, and so
//! does a module that the table does not list (or a table entry without a module). Strict
//! layers also rule out cycles: in a cycle at least one edge points up or sideways.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

fn crate_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `module → layer` from the table of ARCHITECTURE.md's "## Layers" section: rows
/// `| n | `a`, `b` | ... |`.
fn layer_table() -> BTreeMap<String, u32> {
    let path = crate_root().join("../../ARCHITECTURE.md");
    let text = fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let section = text
        .split("\n## ")
        .find(|s| s.starts_with("Layers"))
        .expect("ARCHITECTURE.md has a '## Layers' section");
    let mut table = BTreeMap::new();
    for line in section.lines().filter(|l| l.starts_with('|')) {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        let Ok(layer) = cells.get(1).unwrap_or(&"").parse::<u32>() else {
            continue; // the header and the separator
        };
        for module in cells[2].split(',') {
            let module = module.trim().trim_matches('`');
            assert!(!module.is_empty(), "empty module name in layer {layer}: {line}");
            assert!(
                table.insert(module.to_string(), layer).is_none(),
                "module '{module}' listed twice in the layer table"
            );
        }
    }
    assert!(
        !table.is_empty(),
        "the layer table of ARCHITECTURE.md has no rows"
    );
    table
}

/// The top-level module a source file belongs to (`src/frame/tree.rs` → `frame`,
/// `src/error.rs` → `error`; `lib.rs` → None).
fn module_of(src: &Path, file: &Path) -> Option<String> {
    let relative = file.strip_prefix(src).ok()?;
    let first = relative.components().next()?.as_os_str().to_str()?;
    let name = first.strip_suffix(".rs").unwrap_or(first);
    (name != "lib").then(|| name.to_string())
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The modules named by `crate::<name>` on a line of code (comments dropped).
fn referenced_modules(line: &str) -> Vec<String> {
    let code = line.split("//").next().unwrap_or("");
    let mut found = Vec::new();
    let mut rest = code;
    while let Some(at) = rest.find("crate::") {
        let before = rest[..at].chars().next_back();
        let tail = &rest[at + "crate::".len()..];
        let name: String = tail
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        // `$crate::` and `dynbody_crate::` are not this crate's paths.
        if !matches!(before, Some(c) if c.is_ascii_alphanumeric() || c == '_' || c == '$') && !name.is_empty()
        {
            found.push(name);
        }
        rest = tail;
    }
    found
}

#[test]
fn no_module_refers_to_its_own_or_a_higher_layer() {
    let table = layer_table();
    let src = crate_root().join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    let mut seen = std::collections::BTreeSet::new();
    let mut violations = Vec::new();
    for file in &files {
        let Some(module) = module_of(&src, file) else {
            continue;
        };
        let Some(&layer) = table.get(&module) else {
            violations.push(format!(
                "{}: module '{module}' is not in the layer table",
                file.display()
            ));
            continue;
        };
        seen.insert(module.clone());
        let text = fs::read_to_string(file).unwrap();
        for (n, line) in text.lines().enumerate() {
            let trimmed = line.trim_start();
            if trimmed.starts_with("//") {
                continue;
            }
            for target in referenced_modules(line) {
                if target == module || matches!(target.as_str(), "Error" | "Result" | "World") {
                    continue; // the crate-root re-exports of error::{Error, Result}, world::World
                }
                let Some(&target_layer) = table.get(&target) else {
                    violations.push(format!(
                        "{}:{}: refers to crate::{target}, which is not in the layer table",
                        file.display(),
                        n + 1
                    ));
                    continue;
                };
                if target_layer >= layer {
                    violations.push(format!(
                        "{}:{}: '{module}' (layer {layer}) refers to '{target}' (layer {target_layer}): {}",
                        file.display(),
                        n + 1,
                        line.trim()
                    ));
                }
            }
        }
    }
    for module in table.keys() {
        if !seen.contains(module) {
            violations.push(format!(
                "the layer table lists '{module}', which has no source file"
            ));
        }
    }
    assert!(
        violations.is_empty(),
        "layering violations:\n{}",
        violations.join("\n")
    );
}

/// The checker itself: paths are found in `use` lines and inline, comments are not read.
#[test]
fn references_are_read_from_code_only() {
    assert_eq!(
        referenced_modules("use crate::frame::{FrameState, FrameTree};"),
        ["frame"]
    );
    assert_eq!(
        referenced_modules("    let t = crate::time::now(); // see crate::sim"),
        ["time"]
    );
    assert_eq!(
        referenced_modules("macro_rules! m { () => { $crate::math::x } }"),
        Vec::<String>::new()
    );
    assert!(referenced_modules("/// [`crate::sim::World`]").is_empty());
}
