//! Hostile input made by machine: property tests (proptest) over every reader of user text —
//! the preset (TOML text and `--set` values), the measurement (CSV/TSV bytes), the study spec
//! (`--vary` texts and the `--spec` TOML) and the merge of a study's parts (manifests and rows).
//! Each case must give a value or a one-line error: no panic, no hang, and no allocation beyond
//! the stated bounds, checked by a counting global allocator that records the peak of the
//! bytes a case holds on its thread. Cases per target: 256 in CI, `PROPTEST_CASES=N` for a
//! longer run by hand (the book's *Reliability*, book/src/reliability.md, says how many ran).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use proptest::prelude::*;

/// Counts the bytes held by this thread and their peak.
struct Counting;

thread_local! {
    static HELD: Cell<isize> = const { Cell::new(0) };
    static PEAK: Cell<isize> = const { Cell::new(0) };
}

fn add(bytes: isize) {
    // try_with: the thread's counters may be gone while it exits.
    let _ = HELD.try_with(|h| {
        let now = h.get() + bytes;
        h.set(now);
        let _ = PEAK.try_with(|p| p.set(p.get().max(now)));
    });
}

// SAFETY: every call is passed on to the system allocator unchanged; the counting touches
// only `const`-initialised thread locals, which never allocate.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        add(layout.size() as isize);
        // SAFETY: the caller's layout, as GlobalAlloc::alloc requires.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        add(-(layout.size() as isize));
        // SAFETY: ptr came from System.alloc with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        add(new_size as isize - layout.size() as isize);
        // SAFETY: as for realloc's contract.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Runs `case` and returns the peak of the bytes it held above what the thread held before.
fn peak_of<T>(case: impl FnOnce() -> T) -> (T, usize) {
    let base = HELD.with(Cell::get);
    PEAK.with(|p| p.set(base));
    let out = case();
    let peak = PEAK.with(Cell::get) - base;
    (out, peak.max(0) as usize)
}

const MIB: usize = 1 << 20;

/// An error must be one line per problem, and say something.
fn one_line_each(lines: &[String]) -> Result<(), TestCaseError> {
    prop_assert!(!lines.is_empty());
    for l in lines {
        prop_assert!(!l.trim().is_empty() && !l.contains('\n'), "{l:?}");
    }
    Ok(())
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(256),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// Tokens a hostile or careless hand writes where a value belongs.
fn token() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("1e308".to_string()),
        Just("-1e308".to_string()),
        Just("0".to_string()),
        Just("-0.0".to_string()),
        Just("\"text\"".to_string()),
        Just("[]".to_string()),
        Just("[1, 2, [3]]".to_string()),
        Just("{ a = 1 }".to_string()),
        Just("true".to_string()),
        Just("9223372036854775807".to_string()),
        Just("-9223372036854775808".to_string()),
        Just("1979-05-27T07:32:00Z".to_string()),
        any::<f64>().prop_map(|v| format!("{v:?}")),
        any::<i64>().prop_map(|v| v.to_string()),
        "[ -~]{0,12}",
    ]
}

/// The demonstrator's text with one value replaced by a token, or cut, or with a line added.
fn mutated_preset() -> impl Strategy<Value = String> {
    let base = acmlab::model::load::DEMONSTRATOR_TOML;
    let lines: Vec<String> = base.lines().map(String::from).collect();
    let n = lines.len();
    (0..n, token(), 0..4usize, 0..base.len()).prop_map(move |(line, tok, how, cut)| {
        let mut l = lines.clone();
        match how {
            0 => {
                if let Some((k, _)) = l[line].split_once('=') {
                    l[line] = format!("{k}= {tok}");
                }
            }
            1 => l.insert(line, format!("extra_key = {tok}")),
            2 => {
                l.remove(line);
            }
            _ => {
                let mut cut = cut;
                while !base.is_char_boundary(cut) {
                    cut -= 1;
                }
                return base[..cut].to_string();
            }
        }
        l.join("\n")
    })
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn preset_text_gives_a_preset_or_one_line_errors(text in prop_oneof![
        mutated_preset(),
        "\\PC{0,400}",
        proptest::collection::vec(any::<u8>(), 0..400).prop_map(|b| String::from_utf8_lossy(&b).into_owned()),
    ]) {
        let (result, peak) = peak_of(|| acmlab::model::load::from_toml_str(&text, "<case>", &[]));
        prop_assert!(peak < 16 * MIB, "{peak} bytes for {} bytes of text", text.len());
        if let Err(e) = result {
            one_line_each(&e.lines())?;
        }
    }

    #[test]
    fn set_values_give_a_preset_or_one_line_errors(
        key in prop_oneof![
            Just("flap.counterweight_mass_kg".to_string()),
            Just("excitation.cycles".to_string()),
            Just("actuator.element_lengths_m".to_string()),
            Just("simulation.cells".to_string()),
            Just("hysteresis.model".to_string()),
            "[a-z_.]{0,24}",
        ],
        value in token(),
    ) {
        let arg = format!("{key}={value}");
        let (result, peak) = peak_of(|| acmlab::model::load::from_toml_str(
            acmlab::model::load::DEMONSTRATOR_TOML, "<built-in>", std::slice::from_ref(&arg)));
        prop_assert!(peak < 16 * MIB, "{peak} bytes for --set {arg}");
        if let Err(e) = result {
            one_line_each(&e.lines())?;
        }
    }

    #[test]
    fn measurements_give_a_curve_or_a_one_line_error(rows in proptest::collection::vec(
        prop_oneof![
            (any::<f64>(), any::<f64>()).prop_map(|(t, a)| format!("{t},{a}")),
            (0.0..10.0f64, -90.0..90.0f64).prop_map(|(t, a)| format!("{t};{}", a.to_string().replace('.', ","))),
            (0.0..10.0f64).prop_map(|t| format!("{t}\tNaN")),
            Just("t_s,angle_deg".to_string()),
            Just("# comment".to_string()),
            Just("\"1\",\"2\"".to_string()),
            Just(String::new()),
            "[ -~]{0,30}",
        ], 0..60)) {
        let text = rows.join("\n");
        let (result, peak) = peak_of(|| acmlab::analysis::measured::parse_measured(&text, "<case>"));
        prop_assert!(peak < 16 * MIB + 64 * text.len(), "{peak} bytes for {} bytes", text.len());
        match result {
            Ok(m) => {
                prop_assert_eq!(m.t_s.len(), m.angle_deg.len());
                prop_assert!(m.t_s.windows(2).all(|w| w[0] < w[1]));
                prop_assert!(m.angle_deg.iter().filter(|a| a.is_finite()).count() >= 4);
            }
            Err(e) => one_line_each(&[e.to_string()])?,
        }
    }

    #[test]
    fn vary_texts_give_a_plan_or_a_one_line_error(
        texts in proptest::collection::vec(prop_oneof![
            (token(), token(), 0..200_000u64).prop_map(|(a, b, n)| format!("excitation.frequency_hz={a}:{b}:{n}")),
            (token(), token(), 0..200_000u64).prop_map(|(a, b, n)| format!("flap.counterweight_mass_kg={a}:{b}:log:{n}")),
            (token(), token()).prop_map(|(a, b)| format!("excitation.cycles={a}:{b}")),
            proptest::collection::vec(token(), 0..6).prop_map(|l| format!("simulation.cells={}", l.join(","))),
            "[ -~]{0,40}",
        ], 1..4),
        sample in prop_oneof![Just(None), "(lhs|sobol|morris|grid|x):[0-9]{0,9}".prop_map(Some)],
        method in prop_oneof![Just(None), "morris:[0-9]{0,9}".prop_map(Some)],
        seed in any::<u64>(),
    ) {
        let (result, peak) = peak_of(|| -> Result<usize, String> {
            let spec = acmlab::study::session::StudySpec::build(&texts, None, sample.clone(), method.clone(), Some(seed))
                .map_err(|e| e.to_string())?;
            let plan = acmlab::study::design::plan(&spec.factors, spec.design, spec.seed)
                .map_err(|e| e.to_string())?;
            Ok(plan.len())
        });
        match result {
            // A plan holds its points: bounded by the design's limit of points.
            Ok(points) => prop_assert!(points <= acmlab::study::design::MAX_POINTS),
            Err(e) => {
                one_line_each(std::slice::from_ref(&e))?;
                prop_assert!(peak < 64 * MIB, "{peak} bytes to refuse {texts:?}: {e}");
            }
        }
    }

    #[test]
    fn spec_files_give_a_spec_or_a_one_line_error(
        body in prop_oneof![
            (token(), token()).prop_map(|(a, b)| format!("[vary]\nexcitation.frequency_hz = {a}\n[study]\nsample = {b}\nseed = {b}\n")),
            proptest::collection::vec(token(), 0..5).prop_map(|l| format!("[vary]\nflap.counterweight_mass_kg = [{}]\n", l.join(", "))),
            "\\PC{0,200}",
        ],
    ) {
        let result = acmlab::study::session::parse_spec_text(&body, "<case>");
        if let Err(e) = result {
            one_line_each(&[e.to_string()])?;
        }
    }

    #[test]
    fn merging_parts_gives_a_table_or_a_one_line_error(
        total in prop_oneof![Just(4u64), any::<u64>(), 0..10u64],
        hash in prop_oneof![Just("same"), Just("other")],
        rows in proptest::collection::vec(
            prop_oneof![
                (0..8usize).prop_map(|i| format!("{i},1,ok")),
                "[ -~]{0,20}",
                Just("3,1".to_string()),
                Just(String::new()),
            ], 0..8),
        manifest_noise in "\\PC{0,20}",
        garble in any::<bool>(),
    ) {
        let dir = tempfile::tempdir().expect("tmp");
        let mut parts = Vec::new();
        for k in 0..2 {
            let path = dir.path().join(format!("part-{k}.csv"));
            let mut text = String::from("point,x.y,status\n");
            for (j, r) in rows.iter().enumerate() {
                if j % 2 == k {
                    text.push_str(r);
                    text.push('\n');
                }
            }
            std::fs::write(&path, &text).expect("part");
            let h = if k == 1 { hash } else { "same" };
            let mut manifest = format!(
                r#"{{"acmlab_version":"0.1.0","features":[],"spec_hash":"{h}","spec":{{}},"rng":"x","total_points":{total},"shard":"{}/2","columns":["point","x.y","status"]}}"#,
                k + 1
            );
            if garble {
                manifest.insert_str(manifest.len() / 2, &manifest_noise);
            }
            std::fs::write(acmlab::study::table::Manifest::path_for(&path), manifest).expect("manifest");
            parts.push(path);
        }
        let (result, peak) = peak_of(|| acmlab::study::table::merge(&parts));
        prop_assert!(peak < 16 * MIB, "{peak} bytes to merge two parts of {} rows (total_points {total})", rows.len());
        if let Err(e) = result {
            one_line_each(&[e.to_string()])?;
        }
    }
}

#[test]
fn the_stated_bounds_hold_at_their_edges() {
    // A preset over 1 MiB is refused before it is read.
    let dir = tempfile::tempdir().expect("tmp");
    let big = dir.path().join("big.toml");
    std::fs::write(&big, vec![b'#'; (1 << 20) + 1]).expect("file");
    let (result, peak) = peak_of(|| acmlab::model::load_file(&big, &[]));
    assert!(result.is_err_and(|e| e.to_string().contains("over the limit")));
    assert!(peak < MIB, "{peak} bytes to refuse a file by its size");
    // A measurement over 2 000 000 rows is refused, holding about those rows and no more.
    let rows: String = (0..2_000_001).map(|i| format!("{i},0\n")).collect();
    let (result, peak) = peak_of(|| acmlab::analysis::measured::parse_measured(&rows, "<rows>"));
    assert!(result.is_err_and(|e| e.to_string().contains("more than 2000000 data rows")));
    assert!(peak < 128 * MIB, "{peak} bytes for 2 000 001 rows");
    // A factor over 100 000 levels is refused without making them.
    let (result, peak) =
        peak_of(|| acmlab::study::Factor::parse("excitation.frequency_hz=1:2:100001"));
    assert!(result.is_err());
    assert!(peak < MIB, "{peak} bytes to refuse 100 001 levels");
}
