//! Sweeps at scale: the same bytes however the work is sliced (threads, chunks, blocks, cache,
//! shards run as separate processes and merged), and clear errors for bad shards.

mod common;
use common::*;

/// A sweep with several axes (a --vary axis, two h methods, both iterations, both overflow
/// modes) over a workload of several chunks.
const SWEEP: &[&str] = &[
    "sweep",
    "--spans",
    "150",
    "--max-len",
    "40",
    "--frac",
    "9..=11",
    "--vary",
    "W.frac=14,17",
    "--h",
    "exact,cheb2",
    "--iter",
    "fdiff,horner",
    "--overflow",
    "wrap,sat",
    "--target-lsb8",
    "6",
    "-q",
];

fn run(extra: &[&str]) -> Vec<u8> {
    let mut a = SWEEP.to_vec();
    a.extend_from_slice(extra);
    let o = spanshade(&a);
    assert!(o.status.success(), "{extra:?}: {}", stderr(&o));
    o.stdout
}

#[test]
fn bytes_do_not_depend_on_threads_chunks_blocks_or_the_cache() {
    for format in ["csv", "json"] {
        let base = run(&["--format", format]);
        assert!(base.len() > 1000);
        for extra in [
            &["-j", "1"][..],
            &["-j", "2", "--chunk-spans", "32"],
            &["-j", "3", "--chunk-spans", "96", "--block-points", "5"],
            &["--chunk-spans", "64", "--block-points", "1"],
            // the streamed path: nothing cached, the workload generated again for each block
            &[
                "--chunk-spans",
                "32",
                "--block-points",
                "7",
                "--cache-pixels",
                "0",
            ],
        ] {
            let mut a = vec!["--format", format];
            a.extend_from_slice(extra);
            assert!(run(&a) == base, "{format} {extra:?} differs");
        }
    }
}

#[test]
fn shards_run_as_processes_merge_into_the_one_machine_bytes() {
    let dir = tempfile::tempdir().unwrap();
    for format in ["csv", "json"] {
        let one = run(&["--format", format]);
        let n = 5;
        let mut files = Vec::new();
        // started together, as a job array would
        let children: Vec<_> = (1..=n)
            .map(|k| {
                let path = dir.path().join(format!("shard{k}.{format}"));
                files.push(path.clone());
                let shard = format!("{k}/{n}");
                let mut a = SWEEP.to_vec();
                a.extend(["--format", format, "--shard", &shard, "-j", "1", "--output"]);
                std::process::Command::new(env!("CARGO_BIN_EXE_spanshade"))
                    .args(&a)
                    .arg(&path)
                    .spawn()
                    .unwrap()
            })
            .collect();
        for mut c in children {
            assert!(c.wait().unwrap().success());
        }
        files.reverse(); // any order
        let out = dir.path().join(format!("merged.{format}"));
        let mut a = vec!["merge".to_string()];
        a.extend(files.iter().map(|p| p.display().to_string()));
        a.extend(["--output".into(), out.display().to_string()]);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        let o = spanshade(&a);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(
            std::fs::read(&out).unwrap() == one,
            "{format}: merged bytes differ"
        );
        // the answer, recomputed: the one-machine run's (it prints it on stderr for csv/json)
        let mut loud: Vec<&str> = SWEEP.iter().copied().filter(|a| *a != "-q").collect();
        loud.extend(["--format", format]);
        let want = stderr(&spanshade(&loud));
        assert!(want.contains("cheapest meeting the target"), "{want}");
        assert!(stderr(&o).ends_with(&want), "{}\nvs\n{want}", stderr(&o));
        // every shard records the sweep and its digest
        let text = std::fs::read_to_string(&files[0]).unwrap();
        assert!(text.contains("\"digest\":") && text.contains("--vary W.frac=14,17"));
    }
}

#[test]
fn bad_shard_flags_are_named_and_exit_2() {
    for (shard, needle) in [
        ("0/3", "K must be 1 to 3"),
        ("4/3", "K must be 1 to 3"),
        ("1/0", "N must be at least 1"),
        ("x", "expected K/N"),
    ] {
        let mut a = SWEEP.to_vec();
        a.extend(["--format", "csv", "--shard", shard]);
        assert_fails_naming(&a, 2, needle);
        assert_fails_naming(&a, 2, "--shard");
    }
    let mut a = SWEEP.to_vec();
    a.extend(["--shard", "1/2"]);
    assert_fails_naming(&a, 2, "--format csv");
}

#[test]
fn bad_merges_are_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let p = |name: &str| dir.path().join(name).display().to_string();
    let shard = |k: u32, extra: &[&str], name: &str| {
        let s = format!("{k}/3");
        let mut a = SWEEP.to_vec();
        a.extend(["--shard", &s]);
        if !extra.contains(&"--format") {
            a.extend(["--format", "csv"]);
        }
        a.extend_from_slice(extra);
        let out = p(name);
        a.extend(["--output", &out]);
        let o = spanshade(&a);
        assert!(o.status.success(), "{}", stderr(&o));
    };
    shard(1, &[], "a1.csv");
    shard(2, &[], "a2.csv");
    shard(3, &[], "a3.csv");
    shard(2, &["--seed", "7"], "b2.csv");
    let merge = |files: &[&str], code: i32, needle: &str| {
        let mut a = vec!["merge".to_string()];
        a.extend(files.iter().map(|f| p(f)));
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        assert_fails_naming(&a, code, needle);
    };
    merge(&["a1.csv", "b2.csv", "a3.csv"], 2, "different sweeps");
    merge(&["a1.csv", "b2.csv", "a3.csv"], 2, "--seed");
    merge(&["a1.csv", "a3.csv"], 2, "missing shard 2 of 3");
    merge(
        &["a1.csv", "a2.csv", "a3.csv", "a2.csv"],
        2,
        "shard 2/3 is given twice",
    );
    // cut short, at every kind of place
    let whole = std::fs::read_to_string(p("a3.csv")).unwrap();
    for cut in [whole.len() - 1, whole.len() - 40, whole.len() / 2, 30] {
        std::fs::write(p("cut.csv"), &whole[..cut]).unwrap();
        merge(&["a1.csv", "a2.csv", "cut.csv"], 2, "cut.csv: truncated");
    }
    // a row removed, its end line intact
    let mut lines: Vec<&str> = whole.lines().collect();
    lines.remove(3);
    std::fs::write(p("short.csv"), lines.join("\n") + "\n").unwrap();
    merge(&["a1.csv", "a2.csv", "short.csv"], 2, "short.csv");
    // an edited record
    std::fs::write(p("edit.csv"), whole.replace("--spans 150", "--spans 151")).unwrap();
    merge(&["a1.csv", "a2.csv", "edit.csv"], 2, "corrupt");
    // not a shard at all: a one-machine output
    std::fs::write(p("plain.csv"), run(&["--format", "csv"])).unwrap();
    merge(&["plain.csv"], 2, "not a sweep shard");
    merge(&["nonexistent.csv"], 2, "cannot read");
    // JSON cut short
    shard(1, &["--format", "json"], "j1.json");
    let j = std::fs::read_to_string(p("j1.json")).unwrap();
    std::fs::write(p("jcut.json"), &j[..j.len() / 2]).unwrap();
    merge(&["jcut.json"], 2, "jcut.json: not valid JSON");
}
