//! The README's pictures are regenerated here, from the committed traces and the embedded
//! default sweep, and compared with the committed files:
//! * `docs/img/sweep_pareto.png`, the default sweep's plot: byte for byte (the plot is drawn by
//!   plotters with the bundled font and encoded in-process, so it is deterministic);
//! * `docs/img/span90_gtkwave.png`, GTKWave showing `traces/span90.gtkw` under Xvfb, captured with
//!   ImageMagick's `import`: a screen capture is not byte-stable across X servers and fonts, so
//!   what is checked is its size (the savefile's own window size) and that the waves were drawn.
//!
//! After an intended change: `UPDATE_PICTURES=1 cargo test --release --test readme_pictures`,
//! then look at the pictures and commit them.

mod common;
use common::{require_tools, spanshade, stderr};
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn updating() -> bool {
    std::env::var_os("UPDATE_PICTURES").is_some()
}

#[test]
fn sweep_plot_picture_is_regenerated() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("sweep_pareto.png");
    let o = spanshade(&["sweep", "--quiet", "--plot", png.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let made = std::fs::read(&png).unwrap();
    let committed = root().join("docs/img/sweep_pareto.png");
    if updating() {
        std::fs::write(&committed, &made).unwrap();
    }
    let want = std::fs::read(&committed).expect("docs/img/sweep_pareto.png is committed");
    assert!(
        made == want,
        "the default sweep's plot differs from docs/img/sweep_pareto.png \
         (UPDATE_PICTURES=1 to regenerate it after an intended change)"
    );
}

/// Pixels of the capture that are GTKWave's bright green wave colour.
fn green_pixels(img: &image::RgbImage) -> usize {
    img.pixels()
        .filter(|p| p[1] > 200 && p[0] < 80 && p[2] < 80)
        .count()
}

fn capture(gtkw: &Path, out: &Path) {
    // GTKWave opens at the savefile's [size]; the virtual screen is as large, and the capture
    // waits for the first full redraw. Always under `timeout`: a stuck GTKWave must not hang CI.
    let script = format!(
        "gtkwave '{}' >/dev/null 2>&1 & pid=$!; sleep 6; import -window root '{}'; s=$?; kill $pid; exit $s",
        gtkw.display(),
        out.display()
    );
    let st = Command::new("timeout")
        .args([
            "90",
            "xvfb-run",
            "-a",
            "-s",
            "-screen 0 1600x1000x24",
            "sh",
            "-c",
        ])
        .arg(&script)
        .status()
        .unwrap();
    assert!(st.success(), "capturing GTKWave failed: {st}");
}

#[test]
fn gtkwave_picture_is_regenerated() {
    if !require_tools(&["gtkwave", "xvfb-run", "import", "timeout"]) {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("span90_gtkwave.png");
    capture(&root().join("traces/span90.gtkw"), &png);
    let img = image::open(&png).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), (1600, 1000), "the savefile's [size]");
    // the N, slerp and error curves alone draw thousands of green pixels
    let green = green_pixels(&img);
    assert!(
        green > 3000,
        "only {green} wave pixels: GTKWave drew no waves"
    );
    let committed = root().join("docs/img/span90_gtkwave.png");
    if updating() {
        std::fs::copy(&png, &committed).unwrap();
    }
    let want = image::open(&committed)
        .expect("docs/img/span90_gtkwave.png is committed")
        .to_rgb8();
    assert_eq!(want.dimensions(), img.dimensions());
    // the committed one shows as much wave as a fresh capture, within a tenth
    let g = green_pixels(&want) as f64;
    assert!(
        (g / green as f64 - 1.0).abs() < 0.1,
        "docs/img/span90_gtkwave.png has {g} wave pixels, a fresh capture {green}"
    );
}
