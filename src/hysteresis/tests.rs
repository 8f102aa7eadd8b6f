//! Tests of the hysteresis model and its inverse.

use super::*;

/// xorshift64*, uniform in [0, 1).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A random piecewise-linear history from 0 V within −500…1500 V, 200–2000 samples.
fn history(rng: &mut Rng) -> Vec<f64> {
    let len = 200 + (rng.next() * 1801.0) as usize;
    let mut out = Vec::with_capacity(len);
    let (mut from, mut to, mut seg, mut k) = (0.0, -500.0 + 2000.0 * rng.next(), 50, 0);
    while out.len() < len {
        k += 1;
        out.push(from + (to - from) * k as f64 / seg as f64);
        if k == seg {
            (from, to, seg, k) = (
                to,
                -500.0 + 2000.0 * rng.next(),
                5 + (rng.next() * 200.0) as usize,
                0,
            );
        }
    }
    out
}

fn params(f: f64, k0: f64, gamma: f64) -> HysteresisParams {
    HysteresisParams {
        loop_width_fraction: f,
        low_field_gain_ratio: k0,
        creep_per_decade: gamma,
        ..Default::default()
    }
}

#[test]
fn major_loop_width_and_top_are_calibrated() {
    for &n in &[8, 16] {
        for &f in &[0.05, 0.1, 0.2, 0.3] {
            let model = HysteresisModel::new(&HysteresisParams {
                operators: n,
                ..params(f, 0.87, 0.0)
            })
            .expect("valid");
            let (mut s, m) = (model.initial_state(), 1000);
            let u = |k: usize| 750.0 * k as f64 / m as f64;
            for k in (1..=m).chain((0..m).rev()) {
                model.advance(&mut s, k as f64, u(k));
            }
            let up: Vec<f64> = (0..=m).map(|k| model.advance(&mut s, 0.0, u(k))).collect();
            let top = up[m];
            let width = up
                .iter()
                .enumerate()
                .rev()
                .map(|(k, y)| model.advance(&mut s, 0.0, u(k)) - y)
                .fold(0.0, f64::max);
            assert!(
                (width / top - f).abs() <= 1e-3 * f,
                "n = {n}, f = {f}: {}",
                width / top
            );
            assert!((top - 750.0).abs() <= 1e-9 * 750.0, "top {top}");
            let (w0, table) = model.operator_table();
            let c: f64 = table.iter().map(|(_, w)| w).sum();
            if n == 16 && f == 0.2 {
                println!("f = 0.2, n = 16, k0 = 0.87, U_ref = 750 V: w0 = {w0:.12}, c = {c:.12}");
            }
            assert!(
                w0 > 0.0 && (w0 + 0.75 * c - 1.0).abs() < 1e-12,
                "w0 = {w0}, c = {c}"
            );
        }
    }
}

#[test]
fn compensator_inverts_model_on_random_histories() {
    let model = HysteresisModel::new(&params(0.2, 0.87, 0.015)).expect("valid");
    let comp = Compensator::new(&model);
    let inv = model.pi.inverse();
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    for _ in 0..20 {
        let h = history(&mut rng);
        let scale = h.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let (mut cs, mut ms) = (comp.initial_state(), model.initial_state());
        let (mut cs2, mut ms2) = (comp.initial_state(), model.initial_state());
        let (mut zp, mut zi) = (model.pi.virgin_state(), inv.virgin_state());
        for (k, &v) in h.iter().enumerate() {
            let t = (k + 1) as f64 * 1e-3;
            let y = model.advance(&mut ms, t, comp.advance(&mut cs, t, v));
            assert!((y - v).abs() <= 1e-9 * scale, "H[C⁻¹[Y_d]] = {y} vs {v}");
            let back = inv.step(&mut zi, model.pi.step(&mut zp, v));
            assert!(
                (back - v).abs() <= 1e-9 * scale,
                "P⁻¹[P[u]] = {back} vs {v}"
            );
            let uc = comp.advance(&mut cs2, t, model.advance(&mut ms2, t, v));
            assert!(
                (uc - v).abs() <= 1e-9 * scale,
                "compensated H[u] = {uc} vs {v}"
            );
        }
    }
}

#[test]
fn evaluate_is_tentative_equals_advance_and_rates_agree() {
    let model = HysteresisModel::new(&params(0.2, 0.87, 0.015)).expect("valid");
    let comp = Compensator::new(&model);
    let h = history(&mut Rng(42));
    let (mut cs, mut ms) = (comp.initial_state(), model.initial_state());
    let mut previous = 0.0;
    for (k, &v) in h.iter().enumerate() {
        let t = (k + 1) as f64 * 1e-3;
        let rate = (v - previous) / 1e-3;
        previous = v;
        let (cs0, ms0) = (cs.clone(), ms.clone());
        let (uc, uc_rate) = comp.evaluate(&cs, t, v, rate);
        let (y, y_rate) = model.evaluate(&ms, t, uc, uc_rate);
        assert_eq!((&cs, &ms), (&cs0, &ms0), "evaluate changed the state");
        assert!((y - v).abs() < 1e-9 * 1500.0);
        assert!(
            (y_rate - rate).abs() <= 1e-9 * rate.abs() + 1e-9,
            "rate {y_rate} vs {rate}"
        );
        assert_eq!(comp.advance(&mut cs, t, v), uc);
        assert_eq!(model.advance(&mut ms, t, uc), y);
        assert_eq!(
            (cs.time_s(), ms.time_s(), cs.command_v(), ms.output_v()),
            (t, t, uc, y)
        );
    }
    // The rate is the slope: compare with a small committed ramp step (creep off).
    let model = HysteresisModel::new(&params(0.2, 0.87, 0.0)).expect("valid");
    let mut s = model.initial_state();
    model.advance(&mut s, 0.0, 400.0);
    let (y, rate) = model.evaluate(&s, 0.0, 300.0, -100.0);
    let y2 = model.advance(&mut s.clone(), 0.0, 300.0 - 1e-3);
    let finite_difference = (y2 - y) / -1e-3 * -100.0;
    assert!(
        (finite_difference - rate).abs() < 1e-6 * rate.abs(),
        "{rate} vs {finite_difference}"
    );
}

#[test]
fn hysteresis_off_is_bit_exact_identity() {
    let model = HysteresisModel::new(&HysteresisParams::off()).expect("valid");
    let comp = Compensator::new(&model);
    assert!(model.is_identity());
    assert_eq!(model.operator_table().0, 1.0);
    let (mut s, mut cs, mut rng) = (model.initial_state(), comp.initial_state(), Rng(7));
    for k in 0..5000 {
        let (t, u, rate) = (
            k as f64 * 1e-3,
            -500.0 + 2000.0 * rng.next(),
            1e5 * (rng.next() - 0.5),
        );
        assert_eq!(model.evaluate(&s, t, u, rate), (u, rate));
        assert_eq!(comp.evaluate(&cs, t, u, rate), (u, rate));
        assert_eq!(model.advance(&mut s, t, u), u);
        assert_eq!(comp.advance(&mut cs, t, u), u);
    }
    assert!(
        !HysteresisModel::new(&HysteresisParams::default())
            .expect("valid")
            .is_identity()
    );
}

#[test]
fn every_out_of_range_parameter_names_its_field() {
    type Edit = fn(&mut HysteresisParams);
    let cases: [(Edit, &str); 16] = [
        (|p| p.operators = 0, FIELD_OPERATORS),
        (|p| p.operators = 65, FIELD_OPERATORS),
        (|p| p.loop_width_fraction = -0.01, FIELD_FRACTION),
        (|p| p.loop_width_fraction = 0.41, FIELD_FRACTION),
        (|p| p.loop_width_fraction = f64::NAN, FIELD_FRACTION),
        (|p| p.reference_voltage_v = 0.0, FIELD_REFERENCE),
        (|p| p.reference_voltage_v = 1600.0, FIELD_REFERENCE),
        (|p| p.reference_voltage_v = f64::INFINITY, FIELD_REFERENCE),
        (|p| p.low_field_gain_ratio = 0.5, FIELD_GAIN_RATIO),
        (|p| p.low_field_gain_ratio = 1.01, FIELD_GAIN_RATIO),
        (|p| p.creep_per_decade = -0.001, FIELD_CREEP),
        (|p| p.creep_per_decade = 0.051, FIELD_CREEP),
        (|p| p.creep_reference_time_s = 0.0, FIELD_CREEP_TIME),
        (|p| p.creep_reference_time_s = 10.5, FIELD_CREEP_TIME),
        (|p| p.creep_decades = 0, FIELD_CREEP_DECADES),
        (|p| p.creep_decades = 9, FIELD_CREEP_DECADES),
    ];
    for (edit, field) in cases {
        let mut p = HysteresisParams {
            creep_per_decade: 0.01,
            ..Default::default()
        };
        edit(&mut p);
        let msg = HysteresisModel::new(&p)
            .expect_err("out of range")
            .to_string();
        let one_line = !msg.contains('\n') && (msg.contains("allowed") || msg.contains("finite"));
        assert!(msg.starts_with(field) && one_line, "{msg}");
    }
    let msg = HysteresisModel::new(&params(0.35, 0.87, 0.0))
        .expect_err("too wide")
        .to_string();
    assert!(
        msg.contains(FIELD_FRACTION) && msg.contains("0.35") && msg.contains(FIELD_OPERATORS),
        "{msg}"
    );
    println!("{msg}");
}
