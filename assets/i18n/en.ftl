# acmlab's words, English. Every message here has a German twin in de.ftl with the same
# arguments (tests/i18n.rs). Numbers arrive written out in the language's decimal mark.

## The window's frame
app-title = acmlab
tab-3d-view = 3D view
tab-plots = Plots
tab-frequency-response = Frequency response
region-controls = controls
region-plots = plots
region-main-view = main view
region-status = status
region-transport = transport
section-lessons = Lessons
section-scene = Scene (share as text)
section-compare = Compare A/B
section-excitation = Excitation
section-mechanism = Mechanism
section-presets = Presets
section-hysteresis = Piezo hysteresis
section-control = Vibration control
step-from = Step starts at
step-from-only-step = A start voltage applies to the step (a move between two voltages).
shaper = Input shaper
shaper-hover = A train of impulses convolved with the command: each later impulse cancels the vibration the earlier ones started, for the flap mode it is designed for.
shaper-off = No shaper: the command as given.
shaper-failed = No shaper: { $reason }
shaper-design = Designed for { $frequency } Hz, ζ = { $zeta }: { $impulses } impulses over { $duration } s
shaper-axis-ratio = mode frequency / design frequency
shaper-axis-residual = residual, % of unshaped
shaper-design-line = design
shaper-none = none
shaper-zv = ZV (zero vibration)
shaper-mzv = MZV (modified ZV)
shaper-zvd = ZVD (zero vibration and derivative)
shaper-zvdd = ZVDD
shaper-ei = EI (extra insensitive)
shaper-ei2 = two-hump EI
shaper-ei3 = three-hump EI
shaper-si = SI (specified insensitivity)
loop-mode = Closed loop
loop-mode-off = off (open loop)
loop-mode-feedback = feedback (PID + feedforward)
loop-mode-feedforward = feedforward alone
loop-off = Open loop: the excitation drives the MFCs.
loop-setpoint = setpoint
setpoint-step = step
setpoint-pulsating = pulsating
setpoint-sine = sine
setpoint-csv = table
loop-swing = swing
loop-tune = Tune for 60° phase margin
loop-tune-hover = PID gains from the mechanism linearised at the setpoint's operating point, the sensor's delay counted (acmlab tune)
loop-tune-none = No crossover gives a 60° phase margin with a stable loop and a gain margin of 2.
loop-no-linearisation = the mechanism could not be linearised at the operating point
loop-margins = Linearised at { $voltage } V: phase margin { $phase }°, gain margin { $gain } dB, crossover { $crossover } Hz, bandwidth { $bandwidth } Hz — { $stable }
loop-stable = stable
loop-unstable = UNSTABLE
loop-bode-gain = |L|, dB
loop-bode-phase = phase of L, °
section-modes = Modes
section-measured = Measured data
section-study = Design study
study-table = Table
study-open = Open
study-hint = A study's table (acmlab study … --out FILE): how its points ended and, for --sample saltelli:N, the Sobol indices of a result.
study-no-manifest = no manifest
study-summary = { $points } points ({ $design }), { $keys } keys: { $ok } ok, { $invalid } invalid, { $failed } failed
study-output = result
study-no-indices = No Sobol indices: { $why }
study-indices-of = Sobol indices of { $output } (N = { $n }; { $level } % half-widths from { $resamples } resamples): S1 first order, ST total
study-key = key
section-view = View
section-performance = Performance
response-in-main = Frequency response:
response-show = show in the main area
button-screenshot = screenshot
csv-style = CSV style
button-export-csv = export CSV
no-renderer = no wgpu renderer
starting-simulation = starting the simulation…
record = Record
record-stop = Stop recording ({ $frames } frames, { $seconds } s)
record-hover = Ctrl+R: record the 3D view with its HUD line to an MP4 (or a .gif named in View) while the run plays
decompose = decompose analytic: step + harmonic + free (Eq. 16–17)
plots-after-prediction = The plots appear once you have made your prediction (Lessons, left).

## Transport
play = play
pause = pause
step = step
reset = reset
speed = speed
loop = loop
time = time
time-of = of { $duration } s

## Excitation
voltage-amplitude = voltage amplitude
voltage-typed = voltage, typed (V)
voltage-allowed = MFC allows { $low } … { $high } V ({ $kind })
voltage-bipolar = bipolar sine
voltage-pulsating = pulsating 0…U
frequency = frequency
frequency-typed = frequency, typed (Hz)
cycles = cycles
shape = shape
waveform-pulsating = pulsating
waveform-step = step
waveform-sine = sine
waveform-chirp = chirp
regime-after-prediction = (the regime is told after your prediction)
overlay-uses = the analytic overlay uses the { $source }
no-flap-mode = no flap mode: { $reason }

## Mechanism
counterweight = counterweight
position-on-shaft = position on shaft
temperature = temperature
temperature-hover = Temperature of the actuators: the MFC expands more than the CFC (the flap's rest moves, with no voltage), the moduli, d33 and damping follow their linear laws ([thermal] in the preset)
damping-law = damping law
damping-law-hover = How the layers dissipate: the paper's viscous grade (Eq. 3, 6), Rayleigh (α on the masses, β on the springs) or a constant loss factor η over 0.1–20 Hz; the modes list each mode's damping ratio under it ([damping] in the preset)
damping-viscous = viscous grade (the paper's)
damping-rayleigh = Rayleigh α·M + β·K
damping-loss-factor = loss factor η
rayleigh-alpha = Rayleigh α (mass)
rayleigh-beta = Rayleigh β (stiffness)
loss-factor = loss factor η
bearing-friction = bearing friction
bearing-friction-hover = Coulomb friction in the flap bearing B0, T_f·tanh((dφ/dt)/w) with w = 0.01 rad/s, on top of the damping law
advanced = Advanced: every parameter
table2-title = Derived, first active cell (the paper's Table 2)
table2-torsion-rigidity = torsion rigidity (each of 2)
table2-torsion-damping = torsion damping
table2-traction-rigidity = traction rigidity k_l
table2-traction-damping = traction damping d_l
table2-stroke = stroke A_a

## Presets
presets-paper-cases = The paper's cases (750 V, 5 cycles):
presets-file = file
presets-load = Load
presets-save = Save
presets-open = Open…
presets-save-as = Save as…
presets-native-dialog = native file dialog
presets-drop = or drop a .toml preset onto the window

## Status bar
status-time = t = { $time } s / simulated { $simulated } s
status-real-time = sim { $factor }× real time
status-frames = { $fps } frames/s
status-restart = restart { $ms } ms
no-gpu = no GPU

## What drives the flap (the live context line) and the regimes
context-driven = driven at { $ratio } × { $mode }: { $regime }
context-step = a { $voltage } V step: the flap settles at { $angle }° and swings freely at { $frequency } Hz
context-move = a move from { $from } to { $voltage } V: the flap settles at { $angle }° and swings freely at { $frequency } Hz
context-chirp = a chirp from { $from } to { $to } × { $mode }: { $first } to { $last }
context-mode-operating = the flap mode at the operating point ({ $frequency } Hz)
context-mode-preset = the preset's flap mode ({ $frequency } Hz)
context-after-prediction = the regime is told after your prediction
regime-under = under-critical
regime-over-amplified = over-critical, still amplified
regime-over = over-critical
regime-under-describe = under-critical (r < 1): follows the input, in phase, amplified
regime-over-amplified-describe = over-critical (1 ≤ r < √2): opens to about half the stroke, harmonic still amplified, lagging
regime-over-describe = over-critical (r ≥ √2): opens to about half the stroke, small lagging harmonic, free oscillation on top
regime-sentence = { $frequency } Hz is { $ratio-start } × the start mode ({ $start } Hz at { $start-angle }°) and { $ratio } × { $against }: { $regime }
regime-against-operating = the operating-point mode ({ $frequency } Hz at { $angle }°, { $voltage } V held)
regime-against-preset = the preset's override f0 = { $frequency } Hz
input-step = a { $voltage } V step has no excitation frequency: the flap settles { $rise }° to { $angle }° (static gain { $gain } °/V) with its free oscillation at the operating-point mode, { $frequency } Hz, ζ = { $zeta }
input-move = a move from { $from } to { $voltage } V has no excitation frequency: the flap settles { $rise }° to { $angle }° (static gain { $gain } °/V) with its free oscillation at the operating-point mode, { $frequency } Hz, ζ = { $zeta }
input-chirp = a chirp from { $from } to { $to } Hz sweeps r = { $ratio-from } … { $ratio-to } against the operating-point mode ({ $frequency } Hz): { $first } at its start, { $last } at its end
source-operating = flap mode at the operating point ({ $voltage } V held, φ = { $angle }°)
source-preset = preset override ([analytic] override_flap_mode = true)

## Lessons (the section's own words; the steps' texts follow in a later change)
lesson-predict-first = Predict first: { $question }
lesson-skip = Skip
lesson-skip-hover = play the run without a prediction
lesson-guide = guide
lesson-write-guide = Write guide
lesson-write-guide-hover = the teacher's guide for this mechanism: each step's set-up, goal, question with this mechanism's answer, expected numbers (Markdown; six runs)
lesson-back = Back
lesson-next = Next
lesson-ask = Ask for a prediction before each run
lesson-pick = Six steps: under- and over-critical excitation, then stopping the wobble; pick 1 to start.
lesson-playing = the run plays; its verdict follows when it has ended…
lesson-look-decomposition = Look at the flap plot, with the analytic decomposition drawn.
lesson-look = Look at the flap plot (top right).

## The lesson steps (lessons::title, ratio_sentence, explain)
lesson-title-1 = 1 · The flap's own motion
lesson-title-2 = 2 · Slow excitation: the flap follows
lesson-title-3 = 3 · Resonance at the operating point
lesson-title-4 = 4 · Over-critical: half the stroke, small and lagging
lesson-title-5 = 5 · Far above: only the mean remains
lesson-title-6 = 6 · Stop the wobble: a step in two halves
ratio-regime-under = under-critical: the flap follows the voltage
ratio-regime-over-amplified = over-critical but below √2: the flap opens to about half the stroke and the harmonic is still amplified
ratio-regime-over = over-critical above √2: the flap opens to about half the stroke and the harmonic is attenuated
ratio-sentence = Now { $frequency } Hz: r = { $ratio } against the operating-point mode ({ $mode } Hz) — { $regime } (r = { $ratio-start } against the { $start } Hz mode at the horizontal start).
explain-free-none = too little decay in the record to identify it
explain-free = { $frequency } Hz (damped) with ζ = { $zeta }
explain-harmonic = ±{ $amplitude }° lagging { $lag }°
explain-no-harmonic = no harmonic
explain-1 = A { $voltage } V step opens the flap to { $mean }° (peak { $peak }°), and it swings freely around that angle. Identified from this run: { $identified }. The linearised mechanism at this operating point ({ $held } V held, φ = { $angle }°) has its flap mode at { $frequency } Hz (undamped) with ζ = { $zeta }; at the horizontal start it is { $start } Hz.
explain-2-dynamic = {" "}— the run shows ±{ $amplitude }°, { $factor } × that: the slow resonance adds a little
explain-2 = At { $frequency } Hz the excitation is slow: r = { $ratio } against the operating-point mode ({ $mode } Hz). The flap follows the voltage almost in phase ({ $harmonic }) around a mean of { $mean }°, reaching { $peak }°. With the static gain there, { $gain }° per µm of stroke, the input's harmonic of ±{ $stroke } µm gives ±{ $static }°{ $dynamic }.
explain-3 = At { $frequency } Hz the burst drives the flap at its own mode around the operating point: the largest swing ({ $harmonic } behind the voltage — a linear 1-DOF oscillator driven at its mode would lag 90°; peak { $peak }°) and long transients. This mode ({ $mode } Hz at φ = { $angle }°, { $held } V held) is lower than at the horizontal start ({ $start } Hz): the flap softens as it opens, so the resonance of the opened flap sits below the 0.75 Hz one measures at rest. After the burst it swings freely at { $identified }.
explain-4 = At { $frequency } Hz (r = { $ratio } against the operating-point mode, above √2 = 1.41) the flap cannot follow: it opens to a mean of { $mean }°, about half of its { $stroke }° static stroke, and oscillates around it { $harmonic } — small and lagging. The free oscillation at the flap's own frequency rides on top in the first cycles (drawn: the analytic step part, forced harmonic and free oscillation). After the last cycle it drops back to { $final }°.
explain-5 = At { $frequency } Hz (r = { $ratio }) only the mean remains: { $mean }° with a harmonic of { $harmonic }. When the burst ends the flap drops back and swings freely at { $identified }, ending at { $final }° — back at the horizontal. With the hysteresis preset (assets/demonstrator-hysteresis.toml) it does not return all the way: the MFC keeps part of its stroke, as in the paper's experiment.
explain-6 = The first half-step ({ $first } of it) starts the flap swinging at its mode, { $frequency } Hz (ζ = { $zeta }). { $delay } s later — half a swing — the flap is at the far end of that swing and on its way back; the second half-step ({ $second }, less by what the damping took) pushes against exactly that motion, and the two swings cancel. The shaper is designed for the flap mode at the step's end: with the mode 10 % off, a two-impulse shaper (ZV) leaves far more; three impulses (ZVD, `acmlab shaper zvd`) hold it.
explain-6-unshaped = This run has no shaper: the step rings as lesson 1's did.

## Predict, observe, explain (lessons::predict)
choice-burst-1 = It follows the voltage, nearly in phase
choice-burst-2 = It swings widest, lagging about a quarter period
choice-burst-3 = It opens to about half the stroke and oscillates small, lagging
choice-burst-4 = Only the mean opening remains; the oscillation all but vanishes
choice-step-1 = It moves to a new angle and stays there, without swinging
choice-step-2 = It overshoots and swings around a new angle, dying away
choice-step-3 = It jumps up and falls straight back to horizontal
choice-shaped-1 = It rings just as much as after one step, only later
choice-shaped-2 = It rings about half as much
choice-shaped-3 = It hardly rings: the second half-step cancels the swing the first one started
question-step = A { $voltage } V step is applied to both MFCs and then held. What does the flap do?
question-shaped = The same { $voltage } V step, now sent as two half-steps: the second half a swing of the flap after the first. Compared with one step, the flap after the second half-step…
question-burst = A pulsating 0 … { $voltage } V burst of { $cycles } cycles drives the flap at { $frequency } Hz. How does the flap respond while it lasts?
why-step-swings = the run swings at { $frequency } Hz with ζ = { $zeta } (under 1: it overshoots) around { $mean }°
why-step-settles = the run settles at { $mean }° without a free oscillation
why-shaped = after the second half-step the flap swings { $swing }° at most, against the { $rise }° of one step ({ $percent } %)
why-burst = the run oscillates ±{ $amplitude }° ({ $factor } × the static ±{ $static }° of the linearised mechanism) lagging { $lag }°, at r = { $ratio } against the operating-point mode
verdict-right = Right: "{ $choice }" — { $why }.
verdict-wrong = Not quite: you chose "{ $chosen }", the run shows "{ $right }" — { $why }.
verdict-skipped = The answer: "{ $right }" — { $why }.

## The teacher's guide (lessons::guide)
guide-title = # Teacher's guide: under- and over-critical excitation of the compliant flap
guide-intro = Generated by acmlab { $version } for this mechanism (counterweight { $mass } g, CFC E = { $modulus } GPa); every number below comes from its own simulated runs and linearised modes. Open the window's *Lessons* to run each step; students predict before the run plays.
guide-step = Step
guide-goal = Learning goal.
guide-ask = Ask first.
guide-this-mechanism-mark = ← this mechanism
guide-shows = What the run shows.
guide-discuss = Discuss.
guide-goal-1 = The flap is an oscillator of its own: after a step it swings at its natural frequency and the swing dies away with its damping. Everything later is measured against this mode.
guide-goal-2 = Excited well below its mode, the flap follows the voltage: its angle is the static response of the mechanism, amplified a little, nearly in phase.
guide-goal-3 = At its mode the flap swings widest and lags about a quarter period. The mode that counts is the one at the operating point: the opened flap is softer than at rest.
guide-goal-4 = Above √2 times the mode the flap cannot follow: it opens to about half the stroke and oscillates small and lagging, with its free oscillation on top at first; after the burst it drops back.
guide-goal-5 = Far above the mode only the mean opening remains: the oscillation all but vanishes, the mechanism filters the excitation.
guide-goal-6 = A command can be shaped so that the flap does not ring: the second half of the step arrives half a swing later and cancels the swing the first half started (input shaping, ZV).
guide-shaped-residual = swing left after the shaped step
guide-shaped-residual-value = { $swing }° ({ $percent } % of the rise)
guide-discuss-1-1 = How would a heavier counterweight change the frequency of the swing? Try it.
guide-discuss-1-2 = Why does the swing die away, and where does its energy go?
guide-discuss-2-1 = Why does the flap lag the voltage hardly at all here?
guide-discuss-2-2 = What limits how far the flap opens at this slow excitation?
guide-discuss-3-1 = Why is the resonance lower than the mode measured at rest?
guide-discuss-3-2 = What would happen to the swing with less damping in the CFC layer?
guide-discuss-4-1 = Why is the mean opening about half of the static stroke?
guide-discuss-4-2 = Where does the free oscillation at the start come from, and why does it fade?
guide-discuss-5-1 = Why does the oscillation shrink as the frequency rises, while the mean stays?
guide-discuss-5-2 = What does the mechanism do to the excitation, seen as a filter?
guide-discuss-6-1 = Why must the second half-step come exactly half a swing later, not a whole one?
guide-discuss-6-2 = What happens when the flap's mode is not the one the shaper was designed for (change the counterweight)?
guide-signal-step = step to { $voltage } V, held
guide-signal-burst = { $waveform } 0 … { $voltage } V, { $cycles } cycles at { $frequency } Hz
guide-setup = set-up
guide-signal = signal
guide-counterweight = counterweight
guide-counterweight-value = { $mass } g at { $position } mm behind the bearing
guide-cell-model = cell model
guide-expected = expected
guide-this-mechanism = this mechanism
guide-mode-start = flap mode at the start (0 V, φ = { $angle }°)
guide-mode-operating = flap mode at the operating point ({ $voltage } V held, φ = { $angle }°)
guide-mode-value = { $frequency } Hz, ζ = { $zeta }
guide-static-gain = static gain at the operating point
guide-static-gain-value = { $gain } ° per µm of stroke
guide-mean = mean opening
guide-ratio = frequency ratio r (operating point)
guide-oscillation = oscillation, lag
guide-oscillation-value = ±{ $amplitude }°, { $lag }° (static ±{ $static }°)
guide-peak-final = peak, final
guide-free = free oscillation (identified)
guide-free-value = { $frequency } Hz damped, ζ = { $zeta }

## The HUD line of the 3D view
hud-cycle = cycle { $k } of { $n }
hud-input-off = input off

## The status bar's step and error estimate
status-dt = dt = { $ms } ms
status-dt-extrapolated = dt = { $ms } ms, extrapolated
status-error = { $dt }, error ≈ { $rms }° RMS ({ $max }° max)
status-no-estimate = { $dt }, no error estimate
status-estimating = { $dt }, error: estimating…

## View, modes, hysteresis, measured data, scene
view-look = Look
view-look-standard = standard
view-look-projector = projector
view-look-projector-hover = high contrast, larger type, thicker lines: for a projector
view-front = front
view-perspective = perspective
view-record = Record
view-record-view = 3D view + HUD
view-record-view-hover = the 3D view with its HUD line, rendered for the clip
view-record-window = whole window
view-record-window-hover = the window as drawn: panels, plots and the 3D view
view-clip-file = clip file
view-springs = springs (coloured by load)
view-trace = flap trace
view-mfc-colour = MFC colour
view-colour-material = material
view-colour-voltage = voltage
view-colour-strain = strain
view-exaggeration = x4 exaggeration
view-damping-share = analytic: damping share σ
modes-linearised-at = linearised at
modes-start = start (0 V)
modes-amplitude = shown amplitude (largest joint)
modes-period = shown period
modes-stop = stop the mode animation
hysteresis-on = MFC hysteresis (Prandtl–Ishlinskii, the paper's experiment)
hysteresis-off = off: the free stroke is d33·U·L/t (Eq. 12), the paper's simulation
hysteresis-compensate = compensate (command pre-shaped by the inverse model)
hysteresis-loop-width = loop width
hysteresis-low-field = low/high-field d33
hysteresis-creep = creep
hysteresis-voltage-axis = MFC voltage, V
hysteresis-stroke-axis = free stroke x3, µm
measured-csv = measured CSV
measured-import = Import
measured-clear = Clear
measured-offset = time offset
measured-estimate = estimate offset
measured-estimate-hover = the time shift within ±2 s with the smallest RMS difference
scene-copy = Copy scene
scene-copy-hover = copy this scene as a short text (only what differs from the default demonstrator)
scene-paste = Paste scene
scene-paste-hover = apply the scene typed or pasted in the field below
scene-hint = paste a scene here, then Paste scene
scene-default = now: the default scene (an empty text)
view-zoom = zoom { $percent } % (Ctrl +/−/0)
view-settings-error = the window's settings: { $reason }
modes-operating = operating point ({ $voltage } V)
modes-equilibrium = φ = { $angle }° at { $voltage } V; { $dof } DoF
modes-flap-row = { $n } flap
modes-over-damped = over-damped
modes-animation = mode { $n }: { $frequency } Hz, ζ { $zeta } — shown ±{ $amplitude }° on the largest joint (exaggerated), undamped, { $speed } (one period in { $period } s)
modes-slowed = slowed { $factor }:1
modes-sped-up = sped up { $factor }:1
hysteresis-now = now: { $voltage } V applied{ $signal }, x3 = { $stroke } µm
hysteresis-signal = {" "}(signal { $voltage } V)
measured-offset-line = offset { $offset } s (measured t + offset = simulated t)
measured-rms = { $name }: RMS difference to the simulation { $rms }°
measured-no-overlap = { $name }: no overlap with the simulated time
measured-not-overlapping = the measurement does not overlap the run
scene-now = now: { $scene }

## The linked plots
plot-flap-axis = flap °
plot-simulated = simulated φ
plot-analytic = analytic 1-DOF
plot-setpoint = setpoint
plot-measured = measured
plot-step-part = step part (mean opening)
plot-forced-harmonic = forced harmonic
plot-free-oscillation = free oscillation
plot-stroke-axis = stroke, µm
plot-voltage-axis = voltage, V
plot-voltage = voltage (right axis)
plot-x3 = x3, the motor's stroke
plot-x4 = x4, the MFC layer's extension
plot-time-axis = t, s
plot-kinetic = kinetic
plot-elastic = elastic
plot-gravitational = gravitational
plot-dissipated = dissipated
plot-exciter-work = exciter work

## Frequency response, A/B, CSV export
sweep-axis = frequency, Hz (logarithmic)
sweep-under = under-critical (r < 1)
sweep-f0 = f0 (operating point)
sweep-this-run = this run
sweep-run = Run sweep
sweep-cancel = Cancel
sweep-amplitude-axis = ±°
sweep-simulated-amplitude = simulated amplitude
sweep-mean-opening = mean opening
sweep-linear-operating = linear, operating point
sweep-linear-start = linear, start (0 V)
sweep-click = click a simulated point to run that frequency
sweep-lag-axis = lag °
sweep-simulated-lag = simulated lag
compare-amplitude = amplitude
compare-phase-lag = phase lag
compare-peak = peak
compare-final = final
compare-flap-mode = flap mode (operating point)
compare-pin = Pin as B
compare-pin-hover = keep this run as B: a ghost in the 3D view, dashed in the plots
compare-wait = wait until the run is complete
compare-clear = clear B
compare-hint = Pin a run, change a value, and compare the two.
compare-simulating = simulating A…
csv-plain = plain
csv-english = spreadsheet (en)
csv-plain-long = plain (programs: , and .)
csv-english-long = spreadsheet, English (, and ., scene line)
compare-pinned = pinned as B: { $run }
compare-a = A (now): { $run }
compare-b = B (ghost, dashed): { $run }
sweep-from = from
sweep-to = to
sweep-points = points
sweep-progress = simulating… { $done } of { $of } frequencies
csv-written = run written to acmlab-run.csv
csv-still-simulating = the run is still being simulated

## The Advanced section's parameters (param- and the preset key, dots and underscores as dashes)
param-actuator-passive-thickness-m = CFC thickness H_p
param-actuator-active-thickness-m = MFC thickness H_a
param-actuator-passive-width-m = CFC width B_p
param-actuator-active-width-m = MFC width B_a
param-actuator-passive-density-kg-m3 = CFC density ρ_p
param-actuator-active-density-kg-m3 = MFC density ρ_a
param-actuator-passive-youngs-modulus-pa = CFC modulus E_p
param-actuator-active-youngs-modulus-pa = MFC modulus E_a
param-actuator-passive-damping-grade = damping grade D_p
param-actuator-active-damping-grade = damping grade D_a
param-actuator-d33-m-per-v = piezo constant d33
param-actuator-electrode-spacing-m = electrode spacing t_IDE
param-geometry-frame-clamp-angle-deg = λ12 at A0
param-geometry-frame-actuator-curvature-per-m = κ0 of A0A
param-geometry-flap-clamp-angle-deg = λ34 at B
param-geometry-flap-actuator-curvature-per-m = κ0 of AB
param-flap-length-m = length
param-flap-width-m = width
param-flap-thickness-m = thickness
param-flap-mass-kg = plate mass
param-flap-clamp-mass-kg = clamp block mass
param-flap-bearing-damping-n-m-s-per-rad = bearing damping
param-environment-gravity-m-s2 = gravity
param-group-actuator-layers = Actuator layers
param-group-geometry = Geometry
param-group-flap = Flap
param-group-thermal = Thermal
param-thermal-reference-temperature-c = reference temperature
param-thermal-passive-expansion-per-k = CFC expansion α_p
param-thermal-active-expansion-per-k = MFC expansion α_a
param-thermal-passive-modulus-per-k = E_p per kelvin
param-thermal-active-modulus-per-k = E_a per kelvin
param-thermal-d33-per-k = d33 per kelvin
param-thermal-passive-damping-grade-per-k = D_p per kelvin
param-thermal-active-damping-grade-per-k = D_a per kelvin

## Fit
fit-title = Fit… the model to the measurement
fit-button = Fit
fit-import-first = import a measurement first
fit-hover = least squares over the ticked keys, the time shift and the zero error
fit-apply = Apply
fit-tick = tick at least one key to fit
fit-key-passive-damping = CFC damping grade D_p
fit-key-active-damping = MFC damping grade D_a
fit-key-d33 = MFC d33
fit-key-passive-modulus = CFC Young's modulus
fit-key-counterweight = counterweight mass
fit-key-flap-mass = flap plate mass
fit-runs = { $runs } model runs
fit-parameter = parameter
fit-start = start
fit-fitted = fitted
fit-std = std
fit-summary = RMS { $rms }° (start { $start }°), { $runs } runs, { $seconds } s
fit-applied = applied the fit (RMS { $rms }°)
sweep-amplified-band = 1 ≤ r < √2: harmonic amplified

## Performance and messages
perf-rate = { $fps } frames/s, a frame every { $ms } ms
perf-floor = empty window on this machine, same run: { $floor } frames/s (the lab: { $ratio } ×)
perf-renders-on = renders on { $adapter }
perf-software = A software rasteriser: the CPU shades every pixel, so "rasterise + present" grows with the window's size and with what is drawn (plots, open sections). A smaller window or closed sections make it faster; paused, the window draws nothing.
budget-simulation = simulation read
budget-panels = panels
budget-plots = plots
budget-egui = egui paint
budget-present = rasterise + present
state-loaded = loaded { $path }
state-no-file = no file chosen (if no dialog appeared, type the path or drop the file)
state-measurement = measurement { $path } ({ $samples } samples)
state-saved = saved { $path }
record-no-renderer = no wgpu renderer to record
recording-to = recording to { $path }
screenshot-saved = screenshot saved to { $path }
screenshot-failed = screenshot failed: { $reason }
guide-wrote = wrote { $path }
compare-no-run = no simulation is running
compare-wait-current = wait until the current run is complete
compare-too-short = the run is too short to summarise
dialog-load-preset = Load a preset
dialog-save-preset = Save the preset
dialog-import = Import a measured flap angle
dialog-unavailable = no native file dialog here (no desktop portal on a D-Bus session, no zenity): type the path or drop the file onto the window
meter-measuring = ζ_num: measuring…
meter-error = ζ_num: { $reason }
meter = numerical damping of the flap mode: ζ_num { $numerical } of ζ { $zeta } ({ $share } %), { $method }
meter-map = from the scheme's one-step map at dt = { $dt } s ({ $at-step }) against the continuous pole ({ $reference }), linearised at 0 V
meter-decay = identified from a free decay at dt = { $dt } s ({ $at-step }) and at dt = { $reference-dt } s ({ $reference })
status-step-chosen = the step is chosen for { $tolerance }° RMS of the flap angle (simulation.tolerance_deg); the estimate compares the run with a companion at twice the step
status-step-fixed = the preset fixes the step (simulation.time_step_s); the estimate compares the run with a companion at twice the step
hud-ghost = ghost B: { $run }   φ = { $angle }°
modes-flap-column = flap
hysteresis-loop = loop
hysteresis-point-now = now

## The Advanced section's vectors
vector-no-length = give at least one element length in mm
vector-elements = Actuator elements, from the clamp to the pin
vector-lengths = lengths L_j (mm)
vector-mfc-on = MFC on element
vector-clamps = Clamps (side view, origin at the flap bearing B0)
vector-a0-x = A0 x (mm)
vector-a0-y = A0 y (mm)
vector-b-x = B x on the flap (mm)
vector-b-y = B y on the flap (mm)

## A preset's problems (model::Rule)
problem-finite = must be a finite number ({ $unit })
problem-positive = must be > 0 { $unit }
problem-non-negative = must be ≥ 0 { $unit }
problem-within = must be within { $low } … { $high } { $unit }
problem-positive-at-most = must be > 0 and ≤ { $high } { $unit }
problem-cycles = must be within 1 … { $high } cycles
problem-sine-span = a sine signal of this amplitude spans { $low } … { $high } V;{" "}
problem-mfc-voltage = { $reach }the MFC allows { $low } … { $high } V
problem-at-most = must be ≤ { $high } { $unit }
problem-count-within = must be within { $low } … { $high }
problem-cells-within = must be within 1 … { $high } cells per actuator
problem-no-elements = needs at least one element
problem-one-per-element = needs one entry per element ({ $elements } elements in actuator.element_lengths_m)
problem-no-active-element = needs at least one element with an MFC layer (true), or nothing drives the flap
problem-flap-mode-incomplete = needs both analytic.natural_frequency_hz and analytic.damping_ratio
problem-chirp-end-missing = a chirp needs an end frequency > 0 Hz
problem-too-coarse = too coarse for { $frequency } Hz: needs ≥ { $steps } steps per period, i.e. ≤ { $step } ms
problem-active-run = re-dividing the MFC region needs exactly one contiguous run of active elements in actuator.element_active
problem-thermal-factor = turns its property non-positive { $difference } K from the reference (needs 1 + c·ΔT > 0)
problem-step-only = applies to a step only
problem-one-per-mode = needs one value for all modes or one per mode ({ $modes })
problem-band-incomplete = needs both ends of the band
problem-band-si-only = a band applies to the si shaper only
problem-setpoint-file = a csv setpoint needs a file of t_s,flap_deg rows
problem-value-entries = { $count } entries
problem-value-no-active = no active element
problem-value-missing = (missing)
not-a-number = '{ $text }' is not a number
lessons-cli-footer = (acmlab lessons --guide guide.md writes the teacher's guide with this mechanism's answers)
lessons-cli-progress = simulating the lessons
lessons-cli-wrote = wrote the teacher's guide ({ $steps } steps) to { $path }
scene-example-hover = e.g. { $example }
scene-error-prefix = scene
scene-error-too-long = scene: { $bytes } bytes, more than a scene has ({ $most })
scene-error-not-key-value = scene: '{ $what }': expected key=value
scene-error-twice = scene: { $what } is given twice
scene-error-lesson = scene: lesson={ $what }: allowed 1 … 6
scene-error-camera = scene: camera={ $what }: allowed { $allowed }
record-done = recorded { $frames } frames ({ $seconds } s at { $rate } frames/s; playback { $first } … { $last } s) to { $path }
