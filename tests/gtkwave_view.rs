//! GTKWave itself opens each committed savefile and shows every trace it names: run headless
//! (`xvfb-run`), with a Tcl script that lists the displayed signals and quits, always under
//! `timeout` (a Tcl error leaves GTKWave waiting). Needs GTKWave and Xvfb (`apt-get install
//! gtkwave xvfb`); skipped, saying so, where they are absent. CI installs both.

use std::path::PathBuf;
use std::process::Command;

mod common;
use common::require_tools;

#[test]
fn gtkwave_shows_every_signal_of_each_savefile() {
    if !require_tools(&["gtkwave", "xvfb-run", "timeout"]) {
        return;
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let scratch = tempfile::tempdir().unwrap();
    let script = scratch.path().join("list.tcl");
    std::fs::write(
        &script,
        "gtkwave::/Time/Zoom/Zoom_Full\nputs \"DISPLAYED [llength [gtkwave::getDisplayedSignals]]\"\nputs \"NAMES [gtkwave::getDisplayedSignals]\"\ngtkwave::/File/Quit\n",
    )
    .unwrap();
    for name in ["span90", "stream", "overflow"] {
        let gtkw = root.join("traces").join(format!("{name}.gtkw"));
        // every trace line of the savefile: a signal name, not a comment, flag or directive
        let save = std::fs::read_to_string(&gtkw).unwrap();
        let wanted: Vec<&str> = save
            .lines()
            .filter(|l| l.starts_with("spanshade."))
            .collect();
        let o = Command::new("timeout")
            .args(["60", "xvfb-run", "-a", "gtkwave", "-S"])
            .arg(&script)
            .arg(&gtkw)
            .output()
            .unwrap();
        let out = String::from_utf8_lossy(&o.stdout);
        let names = out
            .lines()
            .find_map(|l| l.strip_prefix("NAMES "))
            .unwrap_or_else(|| panic!("{name}: no answer from GTKWave: {out}"));
        let shown: Vec<&str> = names.split_whitespace().collect();
        for w in &wanted {
            assert!(
                shown.contains(w),
                "{name}: GTKWave does not show {w} (shows {shown:?})"
            );
        }
        assert!(shown.len() >= 40, "{name}: {} signals", shown.len());
    }
}
