//! `spanshade render` and `spanshade spans` from the command line: outputs, statistics, and a
//! clear error (naming the flag or file) with exit status 2 for every bad input.

mod common;
use common::{assert_fails_naming, spanshade, stderr, stdout};

#[test]
fn render_writes_pngs_and_prints_statistics() {
    let dir = tempfile::tempdir().unwrap();
    let p = |n: &str| dir.path().join(n).to_string_lossy().into_owned();
    let o = spanshade(&[
        "render",
        "--width",
        "96",
        "--height",
        "64",
        "--out",
        &p("a.png"),
        "--reference",
        &p("r.png"),
        "--diff",
        &p("d.png"),
        "--format",
        "csv",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for (name, w, h) in [("a.png", 96, 64), ("r.png", 96, 64)] {
        let img = image::open(p(name)).unwrap().to_rgb8();
        assert_eq!(img.dimensions(), (w, h), "{name}");
    }
    // The heatmap has the colour bar panel beside it and the statistics line below.
    let d = image::open(p("d.png")).unwrap().to_rgb8();
    assert!(d.width() > 96 && d.height() > 64);
    let out = stdout(&o);
    let mut lines = out.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("point,covered_px,differing_px,max_levels,mean_levels,p999_levels"));
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(row[0], "default design point");
    let covered: u64 = row[1].parse().unwrap();
    let differing: u64 = row[2].parse().unwrap();
    assert!(covered > 500 && differing <= covered);
    assert!(stderr(&o).contains("mesh scene"));
}

#[test]
fn render_output_is_the_same_at_any_thread_count() {
    let dir = tempfile::tempdir().unwrap();
    let run = |threads: &str, name: &str| {
        let path = dir.path().join(name);
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_spanshade"))
            .env("RAYON_NUM_THREADS", threads)
            .args([
                "render", "--mesh", "torus:10", "--width", "120", "--height", "90", "--frac", "9",
            ])
            .arg("--diff")
            .arg(&path)
            .output()
            .unwrap();
        assert!(o.status.success());
        (o.stdout, std::fs::read(path).unwrap())
    };
    assert_eq!(run("1", "a.png"), run("2", "b.png"));
}

#[test]
fn montage_puts_points_side_by_side() {
    let dir = tempfile::tempdir().unwrap();
    let m = dir.path().join("m.png").to_string_lossy().into_owned();
    let o = spanshade(&[
        "render",
        "--width",
        "80",
        "--height",
        "60",
        "--montage",
        &m,
        "--point",
        "--frac 8",
        "--point",
        "--h exact --frac 16",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(&m).unwrap().to_rgb8();
    assert!(img.width() > 3 * 80 && img.height() > 2 * 60);
    let out = stdout(&o);
    let levels = |label: &str| -> u32 {
        let line = out.lines().find(|l| l.starts_with(label)).unwrap();
        // point, covered, differing, max_levels
        line[label.len()..]
            .split_whitespace()
            .nth(2)
            .unwrap()
            .parse()
            .unwrap()
    };
    assert!(levels("--frac 8") > levels("--h exact --frac 16"), "{out}");
}

#[test]
fn spans_prints_histograms_that_add_up() {
    let o = spanshade(&[
        "spans", "--mesh", "sphere:8", "--width", "100", "--height", "100", "--format", "csv",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    let total: u64 = err
        .lines()
        .find_map(|l| l.split(" spans, ").next().and_then(|n| n.parse().ok()))
        .expect("a line `N spans, M pixels`");
    let (mut by_len, mut by_angle) = (0u64, 0u64);
    for l in stdout(&o).lines().skip(1) {
        let f: Vec<&str> = l.split(',').collect();
        let n: u64 = f[f.len() - 3].parse().unwrap();
        match f[0] {
            "length" => by_len += n,
            "angle_deg" => by_angle += n,
            other => panic!("histogram {other}"),
        }
    }
    assert!(total > 0);
    assert_eq!(by_len, total);
    assert_eq!(by_angle, total);
}

#[test]
fn sweep_runs_a_mesh_workload() {
    let o = spanshade(&[
        "sweep",
        "--workload",
        "mesh:torus:6",
        "--width",
        "64",
        "--height",
        "64",
        "--frac",
        "9..=10",
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("workload: mesh torus:6"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn spans_wider_than_the_fit_are_warned_about() {
    // One big triangle facing +z whose vertex normals splay 147 degrees apart left to right.
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("wide.obj");
    std::fs::write(
        &p,
        "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nvn -1 0 0.3\nvn 1 0 0.3\nvn 0 0 1\nf 1//1 2//2 3//3\n",
    )
    .unwrap();
    let o = spanshade(&[
        "spans",
        "--mesh",
        p.to_str().unwrap(),
        "--view",
        "0,0",
        "--width",
        "64",
        "--height",
        "64",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("wider than 90 degrees"),
        "{}",
        stderr(&o)
    );
    assert!(stdout(&o).contains("[90, 180]"));
}

#[test]
fn bad_inputs_are_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let obj = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p.to_string_lossy().into_owned()
    };
    let nan = obj("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    let empty = obj("empty.obj", "v 0 0 0\n");
    let flat = obj("flat.obj", "v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\n");
    let junk = obj("junk.obj", "v 0 0 0\nf 1 2 x\n");
    let cases: &[(&[&str], &str)] = &[
        (
            &["render", "--mesh", "/nonexistent/m.obj"],
            "--mesh /nonexistent/m.obj",
        ),
        (&["render", "--mesh", &nan], "not a finite number"),
        (&["render", "--mesh", &empty], "no faces"),
        (&["render", "--mesh", &flat], "zero area"),
        (&["spans", "--mesh", &junk], "not a valid OBJ"),
        (&["render", "--mesh", "sphere:1"], "--mesh"),
        (&["render", "--width", "0"], "--width"),
        (&["render", "--height", "99999"], "--height"),
        (&["render", "--width", "4097"], "--width"),
        (&["render", "--view", "10"], "--view"),
        (&["render", "--view", "10,90"], "elevation"),
        (&["render", "--view", "10,20,0.5"], "distance"),
        (&["render", "--light", "0,0,0"], "--light"),
        (&["render", "--light", "1,1,1,-2"], "intensity"),
        (&["render", "--specular-exp", "0"], "--specular-exp"),
        (&["render", "--out", "x.jpg"], "--out x.jpg"),
        (&["render", "--diff", "/nonexistent/dir/d.png"], "--diff"),
        (
            &["render", "--montage", "m.png", "--point", "--frac zz"],
            "--point `--frac zz`",
        ),
        (&["render", "--frac", "99"], "--frac"),
        (&["spans", "--max-len", "1"], "--max-len"),
        (
            &["sweep", "--workload", "mesh:/nonexistent.obj", "-q"],
            "/nonexistent.obj",
        ),
    ];
    for (args, needle) in cases {
        assert_fails_naming(args, 2, needle);
    }
}
