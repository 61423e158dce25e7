//! The house has no import that runs back up and no circle: every top-level module of `src/`
//! imports only from its own layer or lower ones (a layer marked apart not even from its own),
//! and the modules' imports form no cycle. The layers are written down once, in
//! `tests/layers.json` (the page's in the same file, checked by `tests/node/layers.test.mjs`).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use serde_json::Value;

/// The layers of `tests/layers.json`'s `rust` list: module -> (layer index, apart).
fn layers() -> BTreeMap<String, (usize, bool)> {
    let text = std::fs::read_to_string("tests/layers.json").expect("tests/layers.json");
    let v: Value = serde_json::from_str(&text).expect("layers.json is JSON");
    let mut out = BTreeMap::new();
    for (i, layer) in v["rust"]
        .as_array()
        .expect("a rust list")
        .iter()
        .enumerate()
    {
        let apart = layer["apart"].as_bool().unwrap_or(false);
        for m in layer["modules"].as_array().expect("modules") {
            let name = m.as_str().expect("a module name").to_string();
            assert!(
                out.insert(name.clone(), (i, apart)).is_none(),
                "{name} twice"
            );
        }
    }
    out
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("a readable directory") {
        let path = entry.expect("an entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The top-level module a file of `src/` belongs to (None for `lib.rs`, the root).
fn module_of(path: &Path) -> Option<String> {
    let rel = path.strip_prefix("src").expect("under src");
    let first = rel.components().next()?.as_os_str().to_str()?.to_string();
    match first.as_str() {
        "lib.rs" => None,
        _ => Some(first.trim_end_matches(".rs").to_string()),
    }
}

/// The modules a file's code names: `crate::m` (and `smclab::m` in the binary), outside
/// comments and its unit tests; the crate root's re-exports are mapped to their modules.
fn imports(text: &str) -> BTreeSet<String> {
    let code = text.split("#[cfg(test)]").next().unwrap_or(text);
    let mut out = BTreeSet::new();
    for line in code.lines() {
        let line = line.split("//").next().unwrap_or("");
        for prefix in ["crate::", "smclab::"] {
            let mut rest = line;
            while let Some(i) = rest.find(prefix) {
                let after = &rest[i + prefix.len()..];
                let name: String = after
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect();
                let name = match name.as_str() {
                    "ConfigError" => "error".to_string(),
                    "LabConfig" => "shell".to_string(),
                    _ => name,
                };
                if !name.is_empty() && name != "self" {
                    out.insert(name);
                }
                rest = after;
            }
        }
    }
    out
}

#[test]
fn no_import_runs_back_up_and_no_module_imports_in_a_circle() {
    let layers = layers();
    let mut files = Vec::new();
    rust_files(Path::new("src"), &mut files);
    files.sort();
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut wrong = Vec::new();
    for file in &files {
        let Some(module) = module_of(file) else {
            continue;
        };
        let Some(&(here, _)) = layers.get(&module) else {
            wrong.push(format!(
                "{}: module {module} is in no layer of tests/layers.json",
                file.display()
            ));
            continue;
        };
        let text = std::fs::read_to_string(file).expect("a readable file");
        for used in imports(&text) {
            if used == module {
                continue;
            }
            let Some(&(there, apart)) = layers.get(&used) else {
                wrong.push(format!("{}: imports {used}, in no layer", file.display()));
                continue;
            };
            if there > here {
                wrong.push(format!(
                    "{}: {module} imports {used}, a higher layer",
                    file.display()
                ));
            } else if there == here && apart {
                wrong.push(format!(
                    "{}: {module} imports {used}, of its own layer, which is kept apart",
                    file.display()
                ));
            }
            graph.entry(module.clone()).or_default().insert(used);
        }
    }
    // A circle: a module that reaches itself through its imports.
    for start in graph.keys() {
        let mut seen = BTreeSet::new();
        let mut stack: Vec<&String> = graph[start].iter().collect();
        while let Some(m) = stack.pop() {
            if m == start {
                wrong.push(format!("{start} reaches itself through its imports"));
                break;
            }
            if seen.insert(m.clone()) {
                stack.extend(graph.get(m).into_iter().flatten());
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    // The check reads what it should: the labs import the core, the shell imports the labs.
    assert!(graph["tracking"].contains("lab"));
    assert!(graph["shell"].contains("abs"));
}

#[test]
fn the_reader_finds_paths_and_skips_comments_and_tests() {
    let text = "use crate::lab::Lab;\n// crate::shell\nlet x = smclab::tune::x(crate::ConfigError::new);\n#[cfg(test)]\nuse crate::cli;";
    let found: Vec<String> = imports(text).into_iter().collect();
    assert_eq!(found, ["error", "lab", "tune"]);
}

#[test]
fn one_module_style_a_folder_with_mod_rs_never_a_file_beside_a_folder() {
    fn walk(dir: &Path, wrong: &mut Vec<String>) {
        for entry in std::fs::read_dir(dir).expect("a readable directory") {
            let path = entry.expect("an entry").path();
            if path.is_dir() {
                if path.with_extension("rs").exists() {
                    wrong.push(format!(
                        "{} beside {}/: move it to {}/mod.rs",
                        path.with_extension("rs").display(),
                        path.display(),
                        path.display()
                    ));
                }
                if !path.join("mod.rs").exists() {
                    wrong.push(format!("{}/ has no mod.rs", path.display()));
                }
                walk(&path, wrong);
            }
        }
    }
    let mut wrong = Vec::new();
    walk(Path::new("src"), &mut wrong);
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn a_lab_is_named_only_in_its_folder_and_its_line_of_the_registry() {
    // Outside its own folder (and the unit tests), a lab's definition is named by the
    // registry's one line alone: adding a lab touches its folder and that line. The doors and
    // the applications reach a lab through the shell, by the registry's list.
    let mut files = Vec::new();
    rust_files(Path::new("src"), &mut files);
    let text_of = |f: &PathBuf| std::fs::read_to_string(f).expect("a readable file");
    let registry = Path::new("src/shell/registry.rs");
    let defs: Vec<(String, String)> = {
        let text = text_of(&registry.to_path_buf());
        let body = text.split("labs! {").nth(1).expect("the registry's list");
        body.lines()
            .filter_map(|l| l.trim().split_once("=> crate::"))
            .map(|(_, path)| {
                let path = path.trim_end_matches(',');
                let (folder, def) = path.split_once("::").expect("crate::lab::Def");
                (folder.to_string(), def.to_string())
            })
            .collect()
    };
    assert!(defs.len() >= 3, "{defs:?}");
    let mut wrong = Vec::new();
    for file in &files {
        let code = text_of(file);
        let code = code.split("#[cfg(test)]").next().unwrap_or("");
        for (folder, def) in &defs {
            let own = file.starts_with(Path::new("src").join(folder));
            if !own && file.as_path() != registry && code.contains(def.as_str()) {
                wrong.push(format!("{} names {def}", file.display()));
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
