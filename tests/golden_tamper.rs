//! `golden --check` on a tampered set: any edit to the bytes or the manifest fields of a
//! committed set ends in an error or a report, never a panic (issue #10 part 4), and every
//! manifest field the model can recompute is compared.

mod common;
use common::copy_set;
use proptest::prelude::*;
use spanshade::golden::check;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;

const SET: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/narrow_wrap");
const FILES: &[&str] = &[
    "nl.hex",
    "np.hex",
    "len.hex",
    "r.hex",
    "h.hex",
    "dt.hex",
    "g.hex",
    "p.hex",
    "q.hex",
    "w0.hex",
    "d.hex",
    "n.hex",
    "manifest.toml",
];

/// Whether the check panicked (an error or any report is fine).
fn check_panics(dir: &Path) -> Option<String> {
    let r = catch_unwind(AssertUnwindSafe(|| check(dir).map(|r| r.passed())));
    r.err().map(|p| {
        p.downcast_ref::<String>()
            .cloned()
            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default()
    })
}

/// Edit the manifest as TOML: `path` is dotted (`design.formats.in`, `files.3.words`).
fn set_manifest(dir: &Path, path: &str, v: toml::Value) {
    let p = dir.join("manifest.toml");
    // A whole document parses as a table (toml 1.x parses `Value` from a single value only).
    let table: toml::Table = std::fs::read_to_string(&p).unwrap().parse().unwrap();
    let mut doc = toml::Value::Table(table);
    let mut cur = &mut doc;
    let keys: Vec<&str> = path.split('.').collect();
    for k in &keys[..keys.len() - 1] {
        cur = match k.parse::<usize>() {
            Ok(i) => &mut cur.as_array_mut().unwrap()[i],
            Err(_) => cur.get_mut(*k).unwrap(),
        };
    }
    let last = keys[keys.len() - 1];
    cur.as_table_mut().unwrap().insert(last.to_string(), v);
    std::fs::write(&p, toml::to_string(&doc).unwrap()).unwrap();
}

fn int(v: i64) -> toml::Value {
    toml::Value::Integer(v)
}
fn text(s: &str) -> toml::Value {
    toml::Value::String(s.into())
}

/// The reproductions from the issue, each of which panicked.
#[test]
fn a_huge_pixel_count_is_an_error_not_a_capacity_overflow() {
    let dir = copy_set(Path::new(SET));
    set_manifest(dir.path(), "pixels", int(1 << 61));
    assert_eq!(check_panics(dir.path()), None);
    // with the file's word count agreeing, so that the count is believed up to the allocation
    set_manifest(dir.path(), "files.11.words", int(3 << 61));
    assert_eq!(check_panics(dir.path()), None);
    let e = check(dir.path()).unwrap_err().to_string();
    assert!(e.contains("pixels") || e.contains("words"), "{e}");
}

#[test]
fn wide_input_words_cannot_overflow_the_dot_product() {
    // in = s33f-32 and an input word of 0ffffffff: Nl·Np at 2^-64 aligned to the dot
    // product's accumulator (which starts at 0·2^0) needs 130 bits. The width check must see it.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s33");
    let o = common::spanshade(&[
        "golden",
        "--out",
        out.to_str().unwrap(),
        "--fmt",
        "in=s33f-32",
        "--spans",
        "4",
    ]);
    if o.status.success() {
        for f in ["nl.hex", "np.hex"] {
            let p = out.join(f);
            let t = std::fs::read_to_string(&p).unwrap();
            let rest: String = t.lines().skip(1).map(|l| format!("{l}\n")).collect();
            std::fs::write(&p, format!("0ffffffff\n{rest}")).unwrap();
        }
        assert_eq!(check_panics(&out), None);
    } else {
        // refused up front by the width check: as good, if it names the operation
        let err = common::stderr(&o);
        assert!(err.contains("Nl·Np") && !err.contains("panicked"), "{err}");
    }
}

#[test]
fn edited_setup_latency_or_seed_fails_the_check() {
    for (field, v) in [
        ("setup_latency", int(7)),
        ("seed", int(2)),
        ("max_angle", toml::Value::Float(45.0)),
        ("max_len", int(63)),
    ] {
        let dir = copy_set(Path::new(SET));
        set_manifest(dir.path(), field, v);
        let passed = check(dir.path()).map(|r| r.passed()).unwrap_or(false);
        assert!(!passed, "editing {field} still passes");
    }
}

fn manifest_edit() -> impl Strategy<Value = (String, toml::Value)> {
    let fields = prop_oneof![
        Just("pixels".to_string()),
        Just("spans".to_string()),
        Just("seed".to_string()),
        Just("setup_latency".to_string()),
        Just("max_len".to_string()),
        Just("max_angle".to_string()),
        Just("version".to_string()),
        Just("design.max_len".to_string()),
        (0usize..12).prop_map(|i| format!("files.{i}.words")),
        (0usize..12).prop_map(|i| format!("files.{i}.digits")),
        (0usize..12).prop_map(|i| format!("files.{i}.words_each")),
        (0usize..12).prop_map(|i| format!("files.{i}.format")),
        (0usize..12).prop_map(|i| format!("files.{i}.per")),
        prop::sample::select(vec![
            "in", "r", "h", "coef", "S", "G", "P", "Q", "dt", "t", "A", "W", "D", "N"
        ])
        .prop_map(|r| format!("design.formats.{r}")),
        Just("design.h".to_string()),
    ];
    let values = prop_oneof![
        prop::sample::select(vec![
            0i64,
            1,
            2,
            3,
            -1,
            255,
            256,
            257,
            1 << 20,
            1 << 31,
            1 << 32,
            1 << 61,
            i64::MAX,
            i64::MIN,
        ])
        .prop_map(int),
        any::<i64>().prop_map(int),
        prop::sample::select(vec![f64::NAN, f64::INFINITY, -1.0, 0.0, 180.0, 1e300, 45.5])
            .prop_map(toml::Value::Float),
        prop::sample::select(vec![
            "s33f-32",
            "u128f0",
            "s128f127",
            "s127f200",
            "s2f-120",
            "u1f0",
            "s16f14",
            "u9f0",
            "s64f60",
            "",
            "poly:",
            "poly:1e308,1e308",
            "exact",
            "pixel",
            "span",
            "x",
        ])
        .prop_map(text),
    ];
    (fields, values)
}

fn byte_edit() -> impl Strategy<Value = (usize, prop::sample::Index, u8)> {
    (
        0..FILES.len(),
        any::<prop::sample::Index>(),
        prop::sample::select(b"0123456789abcdefF7x \n-=.\"[]#".to_vec()),
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 160, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn tampered_manifest_fields_never_panic(edits in prop::collection::vec(manifest_edit(), 1..3)) {
        let dir = copy_set(Path::new(SET));
        for (field, v) in &edits {
            set_manifest(dir.path(), field, v.clone());
        }
        prop_assert_eq!(check_panics(dir.path()), None, "{:?}", edits);
    }

    #[test]
    fn tampered_bytes_never_panic(edits in prop::collection::vec(byte_edit(), 1..6)) {
        let dir = copy_set(Path::new(SET));
        for (f, at, b) in &edits {
            let p = dir.path().join(FILES[*f]);
            let mut bytes = std::fs::read(&p).unwrap();
            if !bytes.is_empty() {
                let i = at.index(bytes.len());
                bytes[i] = *b;
            }
            std::fs::write(&p, bytes).unwrap();
        }
        prop_assert_eq!(check_panics(dir.path()), None, "{:?}", edits);
    }

    #[test]
    fn tampered_hex_lines_never_panic(
        f in 0..FILES.len() - 1,
        at in any::<prop::sample::Index>(),
        word in "[0-9a-f]{1,40}",
        drop_or_dup in 0u8..3,
    ) {
        let dir = copy_set(Path::new(SET));
        let p = dir.path().join(FILES[f]);
        let t = std::fs::read_to_string(&p).unwrap();
        let mut lines: Vec<String> = t.lines().map(String::from).collect();
        let i = at.index(lines.len());
        match drop_or_dup {
            0 => lines[i] = word,
            1 => { lines.remove(i); }
            _ => { let l = lines[i].clone(); lines.insert(i, l); }
        }
        std::fs::write(&p, lines.join("\n") + "\n").unwrap();
        prop_assert_eq!(check_panics(dir.path()), None);
    }
}
