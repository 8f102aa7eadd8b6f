#!/usr/bin/env bash
# Regenerates the book's pictures (book/src/images/*.png) with acmlab itself: the charts from
# the command line, the rendered frames offscreen, the window's screenshots under a private
# Xvfb, the FMU's figure through FMPy. Run from the repository, after `cargo build --release`
# (and `cargo build --release -p acmlab-fmu` plus the Python package for the FMU's figure):
#
#     bash book/tools/pictures.sh [--only NAME[,NAME…]] [--skip-slow]
#
# --skip-slow leaves out the Sobol study's 7168 runs (about 6 minutes on 2 cores).
# window_ab.png and window_fit.png press the window's buttons through AT-SPI (a session bus and
# the accessibility bus of the script's own; Debian's dbus-daemon, at-spi2-core,
# python3-pyatspi), as a screen reader's user would.
set -euo pipefail
cd "$(dirname "$0")/../.."
bin="${ACMLAB:-$PWD/target/release/acmlab}"
out="$PWD/book/src/images"
only="" skip_slow=0
while [ $# -gt 0 ]; do
  case "$1" in
    --only) only=",$2,"; shift 2 ;;
    --skip-slow) skip_slow=1; shift ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
want() { [ -z "$only" ] || [[ "$only" == *",$1,"* ]]; }
work="$(mktemp -d)"
# wgpu and the window want a private runtime folder (the offscreen renders too).
export XDG_RUNTIME_DIR="$work/xdg"
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
trap 'rm -rf "$work"; [ -n "${xvfb:-}" ] && kill "$xvfb" 2>/dev/null || true' EXIT
cd "$work"

# Charts from the command line.
want sweep_750v && "$bin" sweep --from 0.1 --to 20 --points 40 --voltage 750 --plot "$out/sweep_750v.png" > /dev/null
want beyond_temperature && "$bin" study --vary thermal.temperature_c=-20:80:11 \
  --chart-output rest_deg,flap_mode_start_hz,flap_mode_operating_hz --out t.csv \
  --plot "$out/beyond_temperature.png" > /dev/null 2>&1
want beyond_prony && "$bin" damping --set actuator.passive_damping_grade=0 --set actuator.active_damping_grade=0 \
  --set 'viscoelastic.passive_moduli=[0.3,0.2,0.1]' --set 'viscoelastic.passive_times_s=[0.01,0.1,1]' \
  --set 'viscoelastic.active_moduli=[0.3,0.2,0.1]' --set 'viscoelastic.active_times_s=[0.01,0.1,1]' \
  --plot "$out/beyond_prony.png" > /dev/null
if want beyond_ranking; then
  "$bin" simulate --frequency 0.5 --cycles 2 --duration 7 --output-interval 0.02 \
    --set damping.model=rayleigh --set damping.rayleigh_mass_per_s=2 \
    --set damping.rayleigh_stiffness_s=0.03 --csv rayleigh.csv > /dev/null
  "$bin" fit --measured rayleigh.csv --frequency 0.5 --cycles 2 --damping-model auto \
    --plot "$out/beyond_ranking.png" > /dev/null 2>&1
fi
want control_sensitivity_ei2 && "$bin" shaper ei2 --shaper-mode-hz 0.65 --shaper-zeta 0.05 \
  --plot "$out/control_sensitivity_ei2.png" > /dev/null
want control_shaped_step && "$bin" shaper zvd --waveform step --voltage 750 --measure --duration 12 \
  --measure-plot "$out/control_shaped_step.png" > /dev/null
want control_tracking && "$bin" simulate --control feedback --setpoint pulsating --duration 12 \
  --plot "$out/control_tracking.png" > /dev/null
want control_feedforward && "$bin" simulate --control feedforward --setpoint pulsating --duration 12 \
  --plot "$out/control_feedforward.png" > /dev/null
want study_heatmap && "$bin" study --vary excitation.frequency_hz=0.3:3:log:6 \
  --vary flap.counterweight_mass_kg=0.04,0.048,0.056 --voltage 750 --cycles 5 --out grid.csv \
  --plot "$out/study_heatmap.png" --chart-output amplitude_deg > /dev/null 2>&1
want study_morris && "$bin" study --method morris:4 --vary flap.counterweight_mass_kg=0.04:0.056 \
  --vary flap.width_m=0.05:0.1 --vary excitation.frequency_hz=0.3:3:log \
  --vary excitation.voltage_amplitude_v=300:1000 --vary actuator.passive_damping_grade=20000:35000 \
  --vary excitation.cycles=3,5,8 --out m.csv --plot "$out/study_morris.png" > /dev/null 2>&1
if want study_sobol && [ "$skip_slow" = 0 ]; then
  "$bin" study --sample saltelli:1024 --vary actuator.passive_youngs_modulus_pa=42e9:58e9 \
    --vary actuator.passive_damping_grade=22000:32000 --vary flap.counterweight_mass_kg=0.044:0.052 \
    --vary actuator.d33_m_per_v=3.9e-10:5.3e-10 --vary excitation.voltage_amplitude_v=500:1000 \
    --out s.csv --plot "$out/study_sobol.png" > /dev/null 2>&1
fi
# The calibration chapter's measurement: damping grade × 1.3, d33 × 0.9, 1 Hz × 5 at 750 V,
# 100 Hz with 0.1° noise, a zero error of 0.5°, starting 0.8 s early, four samples lost.
make_measurement() {
  [ -f measured.csv ] && return 0
  "$bin" simulate --frequency 1 --cycles 5 --voltage 750 --set actuator.passive_damping_grade=34845.85 \
    --set actuator.d33_m_per_v=4.14e-10 --output-interval 0.01 --csv truth.csv > /dev/null
  python3 - <<'PY'
import csv, random
random.seed(1)
rows = list(csv.DictReader(open("truth.csv")))
with open("measured.csv", "w") as f:
    f.write("t_s,angle_deg\n")
    for k, r in enumerate(rows):
        angle = "" if k in (200, 201, 640, 900) else f"{float(r['flap_deg']) + 0.5 + random.gauss(0, 0.1):.4f}"
        f.write(f"{float(r['t_s']) + 0.8:.4f},{angle}\n")
PY
}
if want fit; then
  make_measurement
  "$bin" fit --measured measured.csv --frequency 1 --cycles 5 --voltage 750 \
    --free actuator.passive_damping_grade,actuator.d33_m_per_v --plot "$out/fit.png" > /dev/null 2>&1
fi

# Rendered frames, offscreen.
want front_2hz && "$bin" render --frequency 2 --cycles 5 --voltage 750 --still 1.2 --out "$out/front_2hz.png" > /dev/null
want perspective_2hz && "$bin" render --frequency 2 --cycles 5 --voltage 750 --still 1.2 --camera perspective \
  --springs --coloring strain --out "$out/perspective_2hz.png" > /dev/null
if want modes; then
  # Modes 1 and 2 a quarter period from rest (frame 12 of 120), one above the other.
  "$bin" render --mode 1 --width 576 --height 324 --out mode1 > /dev/null
  "$bin" render --mode 2 --mode-amplitude 8 --width 576 --height 324 --out mode2 > /dev/null
  convert mode1/frame_00012.png mode2/frame_00012.png -append "$out/modes.png"
fi

# The window's screenshots, under a private Xvfb.
shots="window lesson1 lesson2 lesson3 lesson4 lesson5 lesson6 window_modes window_hysteresis window_ab window_fit"
need_x=0
for s in $shots; do want "$s" && need_x=1; done
if [ "$need_x" = 1 ]; then
  display=":$(( 90 + RANDOM % 100 ))"
  Xvfb "$display" -screen 0 1600x1000x24 > /dev/null 2>&1 & xvfb=$!
  sleep 1
  export DISPLAY="$display"
  gui() { "$bin" gui "$@" > /dev/null 2>&1; }
  want window && gui --set excitation.frequency_hz=2 --exit-after 10 --screenshot "$out/window.png"
  # A panel below the fold: the left column scrolled by wheel clicks over its top (not over a
  # plot, which would take the wheel for itself) while the window runs, then the screenshot.
  gui_scrolled() {
    local clicks="$1"; shift
    "$bin" gui --exit-after 16 "$@" > /dev/null 2>&1 & local pid=$!
    sleep 8
    xdotool mousemove 200 120
    for _ in $(seq 1 "$clicks"); do xdotool click 5; sleep 0.1; done
    xdotool mousemove 600 300
    wait "$pid"
  }
  # Buttons pressed by name, as a screen reader's user would (book/tools/atspi_press.py).
  gui_pressing() {
    local presses="$1" clicks="$2"; shift 2
    local bus address
    bus="$(mktemp)"
    dbus-daemon --session --fork --print-address=1 --print-pid=3 > "$bus" 3> "$bus.pid"
    address="$(head -1 "$bus")"
    DBUS_SESSION_BUS_ADDRESS="$address" /usr/libexec/at-spi-bus-launcher --launch-immediately \
      > /dev/null 2>&1 & local a11y=$!
    sleep 2
    DBUS_SESSION_BUS_ADDRESS="$address" dbus-send --session --print-reply --dest=org.a11y.Bus \
      /org/a11y/bus org.freedesktop.DBus.Properties.Set string:org.a11y.Status \
      string:IsEnabled variant:boolean:true > /dev/null
    DBUS_SESSION_BUS_ADDRESS="$address" "$bin" gui "$@" > /dev/null 2>&1 & local pid=$!
    # shellcheck disable=SC2086 # the presses are words
    DBUS_SESSION_BUS_ADDRESS="$address" /usr/bin/python3 "$OLDPWD/book/tools/atspi_press.py" $presses
    # Then the left column scrolled to what the presses opened.
    xdotool mousemove 200 120
    for _ in $(seq 1 "$clicks"); do xdotool click 5; sleep 0.1; done
    xdotool mousemove 600 300
    wait "$pid"
    kill "$a11y" "$(cat "$bus.pid")" 2>/dev/null || true
    rm -f "$bus" "$bus.pid"
  }
  # A = 1 Hz beside B = 2 Hz pinned: the default run pinned once it has run, then the paper's
  # 1-Hz case.
  want window_ab && gui_pressing "@10 Pin+as+B @1 1+Hz" 4 --open compare --exit-after 30 \
    --screenshot "$out/window_ab.png"
  # The measurement imported, the CFC damping grade and d33 ticked, Fit, then Apply.
  if want window_fit; then
    make_measurement
    gui_pressing "@8 CFC+damping+grade+D_p MFC+d33 Fit @20 Apply @2" 16 --measured measured.csv \
      --set excitation.frequency_hz=1 --exit-after 45 --screenshot "$out/window_fit.png"
  fi
  want window_modes && gui_scrolled 12 --open modes --show-mode 1 --screenshot "$out/window_modes.png"
  want window_hysteresis && gui_scrolled 10 --preset "$OLDPWD/assets/demonstrator-hysteresis.toml" \
    --open hysteresis --screenshot "$out/window_hysteresis.png"
  for n in 1 2 3 4 5 6; do
    want "lesson$n" && gui --lesson "$n" --no-predict --exit-after 14 --screenshot "$out/lesson$n.png"
  done
fi

# The projector look at zoom 1.5 on 1280 × 720, lesson 2 asking (in English and in German):
# rendered headlessly by the window's layout test, which checks that no text is cut there.
if want projector_prediction || want projector_lesson2_de; then
  (cd "$OLDPWD" && cargo test --quiet --test window_layout > /dev/null 2>&1)
  cp "$OLDPWD/target/tmp/window-projector-zoom-1.5.png" "$out/projector_prediction.png"
  cp "$OLDPWD/target/tmp/window-projector-de-zoom-1.5.png" "$out/projector_lesson2_de.png"
fi

# The FMU in FMPy (needs the FMU's binary and fmpy, matplotlib).
if want fmu_fmpy; then
  "$bin" fmu --out flap.fmu > /dev/null
  python3 "$OLDPWD/examples/python/fmu_fmpy.py" flap.fmu "$out/fmu_fmpy.png" > /dev/null
fi
echo "pictures written to $out"
