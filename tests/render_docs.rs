//! The README's pictures: regenerated from the exact commands in docs/render/README.md, each
//! must match the committed PNG byte for byte (rendering is deterministic).

use std::path::PathBuf;
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Split a command line on spaces, keeping "double-quoted" words whole.
fn words(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut any = false;
    for c in line.chars() {
        match c {
            '"' => {
                quoted = !quoted;
                any = true;
            }
            ' ' if !quoted => {
                if any {
                    out.push(std::mem::take(&mut cur));
                    any = false;
                }
            }
            _ => {
                cur.push(c);
                any = true;
            }
        }
    }
    if any {
        out.push(cur);
    }
    out
}

#[test]
fn committed_pictures_regenerate_byte_for_byte() {
    let text = std::fs::read_to_string(root().join("docs/render/README.md")).unwrap();
    let cmds: Vec<Vec<String>> = text
        .lines()
        .filter(|l| l.starts_with("spanshade render "))
        .map(|l| words(l).into_iter().skip(1).collect())
        .collect();
    assert!(cmds.len() >= 3);
    let scratch = tempfile::tempdir().unwrap();
    let mut compared = 0;
    for args in cmds {
        let mut fresh = Vec::new();
        let args: Vec<String> = args
            .into_iter()
            .map(|a| match a.strip_prefix("docs/render/") {
                Some(name) => {
                    let p = scratch.path().join(name);
                    fresh.push((p.clone(), root().join("docs/render").join(name)));
                    p.to_string_lossy().into_owned()
                }
                None => a,
            })
            .collect();
        let o = Command::new(env!("CARGO_BIN_EXE_spanshade"))
            .args(&args)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        for (new, committed) in fresh {
            let want = std::fs::read(&committed)
                .unwrap_or_else(|_| panic!("{} is committed", committed.display()));
            assert!(
                std::fs::read(&new).unwrap() == want,
                "{} differs from a fresh run (see docs/render/README.md to regenerate)",
                committed.display()
            );
            compared += 1;
        }
    }
    assert!(compared >= 6);
}

#[test]
fn the_quote_aware_split_keeps_point_flags_whole() {
    assert_eq!(
        words(r#"a --point "--h exact" b"#),
        ["a", "--point", "--h exact", "b"]
    );
}
