//! The one file writer's policy and the one stdout writer's, through the CLI: every
//! reproduction of issue #10 parts 1 and 2. Devices are private nodes made in a temporary
//! folder (`mknod DIR/full c 1 7`), never the machine's own /dev.

mod common;
use common::{spanshade, stderr};
use std::fs;
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

const SMALL_SWEEP: &[&str] = &[
    "sweep", "--spans", "20", "--frac", "8..=9", "--h", "cheb2", "--format", "csv", "-q",
];

fn sweep_to(path: &Path) -> std::process::Output {
    let mut a = SMALL_SWEEP.to_vec();
    a.extend(["--output", path.to_str().unwrap()]);
    spanshade(&a)
}

/// A private character device (`null` = 1,3; `full` = 1,7), or `None` with a visible note where
/// this process may not make device nodes (then the device cases cannot be tried here).
fn mknod(dir: &Path, name: &str, minor: u32) -> Option<PathBuf> {
    let p = dir.join(name);
    let ok = Command::new("mknod")
        .arg(&p)
        .args(["c", "1", &minor.to_string()])
        .status()
        .is_ok_and(|s| s.success());
    if ok {
        Some(p)
    } else if common::under_ci() {
        panic!("CI=true and mknod failed: the device tests need to make device nodes (root)");
    } else {
        common::skip("mknod permission (device-node tests; run as root)");
        None
    }
}

fn names_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    v.sort();
    v
}

#[test]
fn sweep_output_to_a_device_writes_through_it_and_leaves_the_node() {
    let dir = tempfile::tempdir().unwrap();
    let Some(null) = mknod(dir.path(), "null", 3) else {
        return;
    };
    let o = sweep_to(&null);
    assert!(o.status.success(), "{}", stderr(&o));
    let m = fs::symlink_metadata(&null).unwrap();
    assert!(
        m.file_type().is_char_device(),
        "the device node was replaced"
    );
    assert_eq!(names_in(dir.path()), ["null"], "nothing created beside it");
}

#[test]
fn sweep_output_to_a_full_device_fails_naming_the_flag_and_keeps_the_node() {
    let dir = tempfile::tempdir().unwrap();
    let Some(full) = mknod(dir.path(), "full", 7) else {
        return;
    };
    let o = sweep_to(&full);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("--output") && err.contains("full"), "{err}");
    assert!(err.contains("No space left"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(fs::symlink_metadata(&full)
        .unwrap()
        .file_type()
        .is_char_device());
    assert_eq!(names_in(dir.path()), ["full"]);
}

#[test]
fn trace_to_a_full_device_fails_naming_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    let Some(full) = mknod(dir.path(), "full.vcd", 7) else {
        return;
    };
    let o = spanshade(&["trace", "--spans", "2", "--out", full.to_str().unwrap()]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("--out") && err.contains("full.vcd"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn sweep_output_to_a_fifo_reaches_the_reader() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("fifo");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || fs::read_to_string(fifo).unwrap())
    };
    let o = sweep_to(&fifo);
    assert!(o.status.success(), "{}", stderr(&o));
    let got = reader.join().unwrap();
    let file = dir.path().join("direct.csv");
    assert!(sweep_to(&file).status.success());
    assert_eq!(
        got,
        fs::read_to_string(&file).unwrap(),
        "the reader got it all"
    );
    assert!(fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
}

#[test]
fn sweep_output_through_a_symlink_rewrites_its_target_and_keeps_the_link() {
    let dir = tempfile::tempdir().unwrap();
    let real = dir.path().join("real.csv");
    fs::write(&real, "stale\n").unwrap();
    let link = dir.path().join("link.csv");
    std::os::unix::fs::symlink("real.csv", &link).unwrap();
    let o = sweep_to(&link);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    let text = fs::read_to_string(&real).unwrap();
    assert!(
        text.starts_with("config,"),
        "the target was not rewritten: {text}"
    );
    assert_eq!(names_in(dir.path()), ["link.csv", "real.csv"]);
}

#[test]
fn a_dangling_symlink_gets_its_target_created() {
    let dir = tempfile::tempdir().unwrap();
    let link = dir.path().join("link.csv");
    std::os::unix::fs::symlink("made.csv", &link).unwrap();
    assert!(sweep_to(&link).status.success());
    assert!(fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(fs::read_to_string(dir.path().join("made.csv"))
        .unwrap()
        .starts_with("config,"));
}

#[test]
fn rewriting_a_file_keeps_its_permissions() {
    let dir = tempfile::tempdir().unwrap();
    for mode in [0o644, 0o640, 0o600, 0o755] {
        let p = dir.path().join(format!("r{mode:o}.csv"));
        fs::write(&p, "old\n").unwrap();
        fs::set_permissions(&p, fs::Permissions::from_mode(mode)).unwrap();
        assert!(sweep_to(&p).status.success());
        let got = fs::metadata(&p).unwrap().permissions().mode() & 0o7777;
        assert_eq!(got, mode, "{}", p.display());
    }
}

#[test]
fn a_new_file_gets_0666_less_the_umask() {
    let dir = tempfile::tempdir().unwrap();
    for (umask, want) in [("022", 0o644), ("027", 0o640), ("000", 0o666)] {
        let p = dir.path().join(format!("u{umask}.csv"));
        let mut a = SMALL_SWEEP.to_vec();
        a.extend(["--output", p.to_str().unwrap()]);
        let o = Command::new("sh")
            .arg("-c")
            .arg(format!("umask {umask} && exec \"$0\" \"$@\""))
            .arg(env!("CARGO_BIN_EXE_spanshade"))
            .args(&a)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
        let got = fs::metadata(&p).unwrap().permissions().mode() & 0o7777;
        assert_eq!(got, want, "umask {umask}");
    }
}

/// Run spanshade with a file-size limit of 1 block and SIGXFSZ ignored (inherited across exec),
/// so any write past it fails with EFBIG as a full disk would with ENOSPC — also as root.
fn with_tiny_file_limit(args: &[&str]) -> std::process::Output {
    Command::new("sh")
        .arg("-c")
        .arg("trap '' XFSZ; ulimit -f 1 && exec \"$0\" \"$@\"")
        .arg(env!("CARGO_BIN_EXE_spanshade"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn a_failed_write_keeps_the_old_file_and_leaves_no_temporary_file() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("old.csv");
    let vcd = dir.path().join("old.vcd");
    let svg = dir.path().join("old.svg");
    for p in [&csv, &vcd, &svg] {
        fs::write(p, "the old contents\n").unwrap();
    }
    let sweep = vec![
        "sweep",
        "--spans",
        "20",
        "--frac",
        "6..=14",
        "--h",
        "cheb2",
        "--format",
        "csv",
        "-q",
        "--output",
        csv.to_str().unwrap(),
    ];
    // the rows go to stdout (a pipe, which has no size limit); the plot fails
    let mut plot = SMALL_SWEEP.to_vec();
    plot.extend(["--plot", svg.to_str().unwrap()]);
    for (args, flag, path) in [
        (sweep, "--output", &csv),
        (
            vec!["trace", "--spans", "20", "--out", vcd.to_str().unwrap()],
            "--out",
            &vcd,
        ),
        (plot, "--plot", &svg),
    ] {
        let o = with_tiny_file_limit(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(flag) && err.contains("too large"),
            "{args:?}: {err}"
        );
        assert_eq!(fs::read_to_string(path).unwrap(), "the old contents\n");
    }
    assert_eq!(names_in(dir.path()), ["old.csv", "old.svg", "old.vcd"]);
}

#[test]
fn unwritable_output_paths_are_errors_naming_flag_and_path() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("plain");
    fs::write(&file, "x").unwrap();
    for (path, needle) in [
        (dir.path().to_path_buf(), "is a directory"),
        (dir.path().join("missing/x.csv"), "No such file"),
        (file.join("under-a-file.csv"), "Not a directory"),
    ] {
        let o = sweep_to(&path);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(err.contains("--output") && err.contains(needle), "{err}");
        assert!(err.contains(path.to_str().unwrap()), "{err}");
    }
    let o = spanshade(&[
        "trace",
        "--spans",
        "2",
        "--out",
        file.join("t.vcd").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--out"), "{}", stderr(&o));
    let o = spanshade(&[
        "golden",
        "--spans",
        "2",
        "--out",
        file.join("g").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--out"), "{}", stderr(&o));
}

#[test]
fn output_to_dev_stdout_goes_to_stdout() {
    let mut a = SMALL_SWEEP.to_vec();
    a.extend(["--output", "/dev/stdout"]);
    let o = spanshade(&a);
    assert!(o.status.success(), "{}", stderr(&o));
    let direct = spanshade(SMALL_SWEEP);
    assert_eq!(o.stdout, direct.stdout);
}

#[test]
fn trace_writes_vcd_and_savefile_through_the_writer() {
    let dir = tempfile::tempdir().unwrap();
    let vcd = dir.path().join("t.vcd");
    let o = spanshade(&["trace", "--spans", "2", "--out", vcd.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(names_in(dir.path()), ["t.gtkw", "t.vcd"]);
}

// ---- stdout ----

fn to_full_device(args: &[&str]) -> Option<std::process::Output> {
    let dir = tempfile::tempdir().unwrap();
    let full = mknod(dir.path(), "full", 7)?;
    let f = fs::OpenOptions::new().write(true).open(full).unwrap();
    Some(
        Command::new(env!("CARGO_BIN_EXE_spanshade"))
            .args(args)
            .stdout(f)
            .stderr(Stdio::piped())
            .output()
            .unwrap(),
    )
}

#[test]
fn stdout_on_a_full_device_is_one_error_line_not_a_panic() {
    let golden = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/default");
    for args in [
        &["paper", "--no-timing"][..],
        &["golden", "--check", golden][..],
        &["config"][..],
        &["quantize", "s16f14", "0.5"][..],
    ] {
        let Some(o) = to_full_device(args) else {
            return;
        };
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("Error: stdout"), "{args:?}: {err}");
    }
}

#[test]
fn stdout_error_says_the_os_error_once() {
    for args in [
        &["paper", "--no-timing"][..],
        &["sweep", "--spans", "20", "--frac", "8..=9", "-q"][..],
    ] {
        let Some(o) = to_full_device(args) else {
            return;
        };
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(
            err, "Error: stdout: cannot write: No space left on device (os error 28)\n",
            "{args:?}"
        );
    }
}

#[test]
fn file_error_says_the_os_error_once() {
    let dir = tempfile::tempdir().unwrap();
    let Some(full) = mknod(dir.path(), "full.vcd", 7) else {
        return;
    };
    let full = full.to_str().unwrap();
    for args in [
        &[
            "sweep", "--spans", "20", "--frac", "8..=9", "-q", "--output", full,
        ][..],
        &["trace", "--spans", "2", "--out", full][..],
    ] {
        let o = spanshade(args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert_eq!(
            err.matches("No space left on device").count(),
            1,
            "{args:?}: {err}"
        );
    }
}

#[test]
fn a_closed_pipe_ends_quietly_with_exit_0() {
    for args in [
        &["paper"][..],
        &["sweep", "--spans", "20", "--frac", "8..=9", "-q"][..],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_spanshade"))
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take()); // the reader goes away before anything is printed
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
        assert_eq!(stderr(&o), "", "{args:?}");
    }
}
