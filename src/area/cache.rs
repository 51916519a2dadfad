//! The synthesis cache: one JSON file per run, named by the SHA-256 of everything that
//! determines the result (the whole Yosys script, which holds the generated RTL and the flow's
//! commands, and `yosys -V`). A file that does not parse is ignored and rewritten: the cache
//! can only save time, never change a number.

use crate::output::file::{create_dir_all, write_file};
use crate::toolchain::yosys::Synthesis;
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};

/// The hex SHA-256 of `parts` (each length-prefixed, so no two lists collide).
pub fn digest(parts: &[&str]) -> String {
    let mut h = Sha256::new();
    for p in parts {
        h.update((p.len() as u64).to_le_bytes());
        h.update(p.as_bytes());
    }
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

fn file(dir: &Path, key: &str) -> PathBuf {
    dir.join(format!("{key}.json"))
}

/// The cached run of `key`, if there is a readable one.
pub fn load(dir: &Path, key: &str) -> Option<Synthesis> {
    let text = std::fs::read_to_string(file(dir, key)).ok()?;
    serde_json::from_str(&text).ok()
}

/// Cache the run of `key` (through the one file writer).
pub fn store(dir: &Path, key: &str, s: &Synthesis) -> anyhow::Result<()> {
    create_dir_all(dir, "--cache-dir")?;
    let mut bytes = serde_json::to_vec_pretty(s)?;
    bytes.push(b'\n');
    write_file(&file(dir, key), "--cache-dir", &bytes)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::toolchain::yosys::ModuleCells;

    #[test]
    fn a_run_round_trips_and_a_broken_file_is_a_miss() {
        let dir = tempfile::tempdir().unwrap();
        let s = Synthesis {
            yosys: "Yosys 0.23".into(),
            flow: "gates".into(),
            modules: vec![ModuleCells {
                module: "m".into(),
                cells: [("$_AND_".to_string(), 3u64)].into_iter().collect(),
            }],
        };
        let k = digest(&["a", "b"]);
        assert_ne!(k, digest(&["ab", ""]), "parts are delimited");
        assert!(load(dir.path(), &k).is_none());
        store(dir.path(), &k, &s).unwrap();
        assert_eq!(load(dir.path(), &k), Some(s));
        std::fs::write(dir.path().join(format!("{k}.json")), "{").unwrap();
        assert!(load(dir.path(), &k).is_none());
    }
}
