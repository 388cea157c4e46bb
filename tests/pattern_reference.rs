//! Exact parity of the deterministic patterns with POV-Ray 3.7, without POV-Ray: the 16x16
//! tables in `tests/fixtures/pattern/` were rendered by POV-Ray through
//! `tests/pattern_probe.rs`; our values must match them to 2/65535, except for a few pixels
//! that sit on a discontinuity.

mod pattern_cases;

use std::path::Path;

fn read_table(name: &str) -> Option<Vec<f64>> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/fixtures/pattern/{name}.txt"));
    let text = std::fs::read_to_string(path).ok()?;
    let values = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .flat_map(|l| l.split_whitespace().map(|v| v.parse::<f64>().unwrap() / 65535.0))
        .collect();
    Some(values)
}

#[test]
fn deterministic_patterns_match_povray_tables() {
    let mut failures = Vec::new();
    let mut checked = 0;
    for case in pattern_cases::exact_cases() {
        let Some(table) = read_table(case.name) else { continue };
        checked += 1;
        let n = 16;
        let mut off = 0;
        for (k, pov) in table.iter().enumerate() {
            let ours = case.ours(case.point(k % n, k / n, n, n));
            if (ours - pov).abs() > 2.0 / 65535.0 {
                off += 1;
            }
        }
        // Up to 2 of 256 pixels may straddle a discontinuity.
        if off > 2 {
            failures.push(format!("{}: {off} of 256 pixels differ", case.name));
        }
    }
    assert!(checked >= 20, "only {checked} reference tables found");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
