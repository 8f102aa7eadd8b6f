# acmlab auf Deutsch: die Begriffe des Schulversuchs (Erreger, Eigenfrequenz, unter- und
# überkritisch, wie beim Pohlschen Rad). Dieselben Nachrichten und Argumente wie en.ftl
# (tests/i18n.rs); Zahlen kommen mit Dezimalkomma an.

## Der Fensterrahmen
app-title = acmlab
tab-3d-view = 3D-Ansicht
tab-plots = Diagramme
tab-frequency-response = Frequenzgang
region-controls = Bedienung
region-plots = Diagramme
region-main-view = Hauptansicht
region-status = Status
region-transport = Wiedergabe
section-lessons = Lektionen
section-scene = Szene (als Text teilen)
section-compare = Vergleich A/B
section-excitation = Erregung
section-mechanism = Mechanismus
section-presets = Voreinstellungen
section-hysteresis = Piezo-Hysterese
section-control = Schwingungsregelung
step-from = Sprung beginnt bei
step-from-only-step = Eine Startspannung gilt für den Sprung (eine Bewegung zwischen zwei Spannungen).
shaper = Input Shaper
shaper-hover = Eine Folge von Impulsen, mit dem Befehl gefaltet: jeder spätere Impuls löscht die Schwingung, die die früheren angestoßen haben, für die Eigenform, für die er entworfen ist.
shaper-off = Kein Shaper: der Befehl wie gegeben.
shaper-failed = Kein Shaper: { $reason }
shaper-design = Entworfen für { $frequency } Hz, ζ = { $zeta }: { $impulses } Impulse über { $duration } s
shaper-axis-ratio = Eigenfrequenz / Entwurfsfrequenz
shaper-axis-residual = Restschwingung, % der ungeformten
shaper-design-line = Entwurf
shaper-none = keiner
shaper-zv = ZV (Nullschwingung)
shaper-mzv = MZV (modifizierter ZV)
shaper-zvd = ZVD (Nullschwingung und Ableitung)
shaper-zvdd = ZVDD
shaper-ei = EI (extra unempfindlich)
shaper-ei2 = EI mit zwei Höckern
shaper-ei3 = EI mit drei Höckern
shaper-si = SI (vorgegebene Unempfindlichkeit)
loop-mode = Geschlossener Regelkreis
loop-mode-off = aus (offener Kreis)
loop-mode-feedback = Rückführung (PID + Vorsteuerung)
loop-mode-feedforward = nur Vorsteuerung
loop-off = Offener Kreis: die Erregung treibt die MFCs.
loop-setpoint = Sollwert
setpoint-step = Sprung
setpoint-pulsating = pulsierend
setpoint-sine = Sinus
setpoint-csv = Tabelle
loop-swing = Hub
loop-tune = Auf 60° Phasenreserve einstellen
loop-tune-hover = PID-Verstärkungen aus dem im Arbeitspunkt des Sollwerts linearisierten Mechanismus, mit der Verzögerung des Sensors (acmlab tune)
loop-tune-none = Keine Durchtrittsfrequenz gibt 60° Phasenreserve bei stabilem Kreis und Amplitudenreserve 2.
loop-no-linearisation = der Mechanismus ließ sich im Arbeitspunkt nicht linearisieren
loop-margins = Linearisiert bei { $voltage } V: Phasenreserve { $phase }°, Amplitudenreserve { $gain } dB, Durchtritt { $crossover } Hz, Bandbreite { $bandwidth } Hz — { $stable }
loop-stable = stabil
loop-unstable = INSTABIL
loop-bode-gain = |L|, dB
loop-bode-phase = Phase von L, °
section-modes = Eigenformen
section-measured = Messdaten
section-study = Versuchsplan
study-table = Tabelle
study-open = Öffnen
study-hint = Die Tabelle eines Versuchsplans (acmlab study … --out DATEI): wie seine Punkte ausgingen und, bei --sample saltelli:N, die Sobol-Indizes eines Ergebnisses.
study-no-manifest = ohne Manifest
study-summary = { $points } Punkte ({ $design }), { $keys } Größen: { $ok } ok, { $invalid } ungültig, { $failed } gescheitert
study-output = Ergebnis
study-no-indices = Keine Sobol-Indizes: { $why }
study-indices-of = Sobol-Indizes von { $output } (N = { $n }; { $level }-%-Halbbreiten aus { $resamples } Stichproben): S1 erster Ordnung, ST total
study-key = Größe
section-view = Ansicht
section-performance = Leistung
response-in-main = Frequenzgang:
response-show = in der Hauptansicht zeigen
button-screenshot = Bildschirmfoto
csv-style = CSV-Format
button-export-csv = CSV exportieren
no-renderer = kein wgpu-Renderer
starting-simulation = die Simulation startet …
record = Aufnehmen
record-stop = Aufnahme beenden ({ $frames } Bilder, { $seconds } s)
record-hover = Strg+R: die 3D-Ansicht mit ihrer HUD-Zeile als MP4 (oder als in Ansicht benanntes .gif) aufnehmen, während der Lauf spielt
decompose = Analytik zerlegen: Sprung + Harmonische + freie Schwingung (Gl. 16–17)
plots-after-prediction = Die Diagramme erscheinen, sobald du deine Vorhersage gemacht hast (Lektionen, links).

## Wiedergabe
play = Start
pause = Pause
step = Schritt
reset = Zurücksetzen
speed = Tempo
loop = Schleife
time = Zeit
time-of = von { $duration } s

## Erregung
voltage-amplitude = Spannungsamplitude
voltage-typed = Spannung, getippt (V)
voltage-allowed = Der MFC erlaubt { $low } … { $high } V ({ $kind })
voltage-bipolar = bipolarer Sinus
voltage-pulsating = pulsierend 0…U
frequency = Erregerfrequenz
frequency-typed = Erregerfrequenz, getippt (Hz)
cycles = Perioden
shape = Signalform
waveform-pulsating = pulsierend
waveform-step = Sprung
waveform-sine = Sinus
waveform-chirp = Chirp
regime-after-prediction = (der Bereich wird nach deiner Vorhersage verraten)
overlay-uses = die analytische Kurve nutzt die { $source }
no-flap-mode = keine Eigenfrequenz der Klappe: { $reason }

## Mechanismus
counterweight = Gegengewicht
position-on-shaft = Lage auf der Welle
temperature = Temperatur
temperature-hover = Temperatur der Aktoren: der MFC dehnt sich stärker als der CFK (die Ruhelage der Klappe wandert, ohne Spannung), Moduln, d33 und Dämpfung folgen ihren linearen Gesetzen ([thermal] im Preset)
damping-law = Dämpfungsgesetz
damping-law-hover = Wie die Schichten dissipieren: der viskose Dämpfungsgrad des Papers (Gl. 3, 6), Rayleigh (α auf den Massen, β auf den Federn) oder ein konstanter Verlustfaktor η über 0,1–20 Hz; die Moden zeigen ihr Dämpfungsmaß darunter ([damping] im Preset)
damping-viscous = viskoser Dämpfungsgrad (des Papers)
damping-rayleigh = Rayleigh α·M + β·K
damping-loss-factor = Verlustfaktor η
rayleigh-alpha = Rayleigh α (Masse)
rayleigh-beta = Rayleigh β (Steifigkeit)
loss-factor = Verlustfaktor η
bearing-friction = Lagerreibung
bearing-friction-hover = Coulombsche Reibung im Klappenlager B0, T_f·tanh((dφ/dt)/w) mit w = 0,01 rad/s, zusätzlich zum Dämpfungsgesetz
advanced = Erweitert: alle Parameter
table2-title = Abgeleitet, erste aktive Zelle (Tabelle 2 der Veröffentlichung)
table2-torsion-rigidity = Torsionssteifigkeit (je eine von 2)
table2-torsion-damping = Torsionsdämpfung
table2-traction-rigidity = Zugsteifigkeit k_l
table2-traction-damping = Zugdämpfung d_l
table2-stroke = Hub A_a

## Voreinstellungen
presets-paper-cases = Die Fälle der Veröffentlichung (750 V, 5 Perioden):
presets-file = Datei
presets-load = Laden
presets-save = Speichern
presets-open = Öffnen …
presets-save-as = Speichern unter …
presets-native-dialog = Dateiauswahl des Systems
presets-drop = oder eine .toml-Voreinstellung auf das Fenster ziehen

## Statusleiste
status-time = t = { $time } s / simuliert { $simulated } s
status-real-time = Simulation { $factor }× Echtzeit
status-frames = { $fps } Bilder/s
status-restart = Neustart { $ms } ms
no-gpu = keine GPU

## Was die Klappe antreibt (die Live-Zeile) und die Bereiche
context-driven = erregt mit { $ratio } × { $mode }: { $regime }
context-step = ein Sprung auf { $voltage } V: die Klappe stellt sich auf { $angle }° ein und schwingt frei mit { $frequency } Hz
context-move = eine Bewegung von { $from } auf { $voltage } V: die Klappe stellt sich auf { $angle }° ein und schwingt frei mit { $frequency } Hz
context-chirp = ein Chirp von { $from } bis { $to } × { $mode }: { $first } bis { $last }
context-mode-operating = der Eigenfrequenz der Klappe im Arbeitspunkt ({ $frequency } Hz)
context-mode-preset = der Eigenfrequenz der Voreinstellung ({ $frequency } Hz)
context-after-prediction = der Bereich wird nach deiner Vorhersage verraten
regime-under = unterkritisch
regime-over-amplified = überkritisch, noch verstärkt
regime-over = überkritisch
regime-under-describe = unterkritisch (r < 1): folgt der Erregung, in Phase, verstärkt
regime-over-amplified-describe = überkritisch (1 ≤ r < √2): öffnet auf etwa den halben Hub, Harmonische noch verstärkt, nacheilend
regime-over-describe = überkritisch (r ≥ √2): öffnet auf etwa den halben Hub, kleine nacheilende Harmonische, freie Schwingung darüber
regime-sentence = { $frequency } Hz sind { $ratio-start } × die Eigenfrequenz im Start ({ $start } Hz bei { $start-angle }°) und { $ratio } × { $against }: { $regime }
regime-against-operating = die Eigenfrequenz im Arbeitspunkt ({ $frequency } Hz bei { $angle }°, { $voltage } V gehalten)
regime-against-preset = das f0 der Voreinstellung = { $frequency } Hz
input-step = ein Sprung auf { $voltage } V hat keine Erregerfrequenz: die Klappe stellt sich um { $rise }° auf { $angle }° ein (statische Verstärkung { $gain } °/V) und schwingt frei mit der Eigenfrequenz im Arbeitspunkt, { $frequency } Hz, ζ = { $zeta }
input-move = eine Bewegung von { $from } auf { $voltage } V hat keine Erregerfrequenz: die Klappe stellt sich um { $rise }° auf { $angle }° ein (statische Verstärkung { $gain } °/V) und schwingt frei mit der Eigenfrequenz im Arbeitspunkt, { $frequency } Hz, ζ = { $zeta }
input-chirp = ein Chirp von { $from } bis { $to } Hz überstreicht r = { $ratio-from } … { $ratio-to } gegen die Eigenfrequenz im Arbeitspunkt ({ $frequency } Hz): { $first } am Anfang, { $last } am Ende
source-operating = Eigenfrequenz der Klappe im Arbeitspunkt ({ $voltage } V gehalten, φ = { $angle }°)
source-preset = Vorgabe der Voreinstellung ([analytic] override_flap_mode = true)

## Lektionen (die Worte des Abschnitts; die Texte der Schritte folgen später)
lesson-predict-first = Erst vorhersagen: { $question }
lesson-skip = Überspringen
lesson-skip-hover = den Lauf ohne Vorhersage abspielen
lesson-guide = Leitfaden
lesson-write-guide = Leitfaden schreiben
lesson-write-guide-hover = der Leitfaden für Lehrkräfte zu diesem Mechanismus: Aufbau, Lernziel, Frage mit der Antwort dieses Mechanismus und die erwarteten Zahlen jedes Schritts (Markdown; sechs Läufe)
lesson-back = Zurück
lesson-next = Weiter
lesson-ask = Vor jedem Lauf eine Vorhersage erbitten
lesson-pick = Sechs Schritte: unter- und überkritische Erregung, dann das Wackeln stoppen; mit 1 beginnen.
lesson-playing = der Lauf spielt; die Auswertung folgt, wenn er zu Ende ist …
lesson-look-decomposition = Sieh dir das Diagramm der Klappe an, mit der analytischen Zerlegung.
lesson-look = Sieh dir das Diagramm der Klappe an (oben rechts).

## Die Schritte der Lektionen (lessons::title, ratio_sentence, explain)
lesson-title-1 = 1 · Die Eigenbewegung der Klappe
lesson-title-2 = 2 · Langsame Erregung: die Klappe folgt
lesson-title-3 = 3 · Resonanz im Arbeitspunkt
lesson-title-4 = 4 · Überkritisch: halber Hub, klein und nacheilend
lesson-title-5 = 5 · Weit darüber: nur der Mittelwert bleibt
lesson-title-6 = 6 · Das Wackeln stoppen: ein Sprung in zwei Hälften
ratio-regime-under = unterkritisch: die Klappe folgt der Spannung
ratio-regime-over-amplified = überkritisch, aber unter √2: die Klappe öffnet auf etwa den halben Hub, und die Harmonische ist noch verstärkt
ratio-regime-over = überkritisch über √2: die Klappe öffnet auf etwa den halben Hub, und die Harmonische ist abgeschwächt
ratio-sentence = Jetzt { $frequency } Hz: r = { $ratio } gegen die Eigenfrequenz im Arbeitspunkt ({ $mode } Hz) — { $regime } (r = { $ratio-start } gegen die Eigenfrequenz von { $start } Hz beim waagerechten Start).
explain-free-none = zu wenig Abklingen in der Aufzeichnung, um sie zu bestimmen
explain-free = { $frequency } Hz (gedämpft) mit ζ = { $zeta }
explain-harmonic = ±{ $amplitude }°, um { $lag }° nacheilend
explain-no-harmonic = keine Harmonische
explain-1 = Ein Sprung auf { $voltage } V öffnet die Klappe auf { $mean }° (Spitze { $peak }°), und sie schwingt frei um diesen Winkel. Aus diesem Lauf bestimmt: { $identified }. Der linearisierte Mechanismus in diesem Arbeitspunkt ({ $held } V gehalten, φ = { $angle }°) hat seine Eigenfrequenz bei { $frequency } Hz (ungedämpft) mit ζ = { $zeta }; beim waagerechten Start sind es { $start } Hz.
explain-2-dynamic = {" "}— der Lauf zeigt ±{ $amplitude }°, { $factor } × so viel: die langsame Resonanz gibt etwas dazu
explain-2 = Bei { $frequency } Hz ist die Erregung langsam: r = { $ratio } gegen die Eigenfrequenz im Arbeitspunkt ({ $mode } Hz). Die Klappe folgt der Spannung fast in Phase ({ $harmonic }) um einen Mittelwert von { $mean }° und erreicht { $peak }°. Mit der statischen Verstärkung dort, { $gain }° je µm Hub, ergibt die Harmonische der Erregung von ±{ $stroke } µm ±{ $static }°{ $dynamic }.
explain-3 = Bei { $frequency } Hz treibt der Impulszug die Klappe mit ihrer eigenen Frequenz um den Arbeitspunkt: der größte Ausschlag ({ $harmonic } hinter der Spannung — ein linearer Schwinger mit einem Freiheitsgrad, mit seiner Eigenfrequenz erregt, eilte um 90° nach; Spitze { $peak }°) und lange Einschwingvorgänge. Diese Eigenfrequenz ({ $mode } Hz bei φ = { $angle }°, { $held } V gehalten) liegt unter der beim waagerechten Start ({ $start } Hz): die Klappe wird weicher, je weiter sie öffnet, daher liegt die Resonanz der geöffneten Klappe unter den 0,75 Hz, die man in Ruhe misst. Nach dem Impulszug schwingt sie frei mit { $identified }.
explain-4 = Bei { $frequency } Hz (r = { $ratio } gegen die Eigenfrequenz im Arbeitspunkt, über √2 = 1,41) kann die Klappe nicht folgen: sie öffnet auf einen Mittelwert von { $mean }°, etwa die Hälfte ihres statischen Hubs von { $stroke }°, und schwingt darum { $harmonic } — klein und nacheilend. In den ersten Perioden liegt die freie Schwingung mit der Eigenfrequenz der Klappe darüber (gezeichnet: der analytische Sprunganteil, die erzwungene Harmonische und die freie Schwingung). Nach der letzten Periode fällt sie auf { $final }° zurück.
explain-5 = Bei { $frequency } Hz (r = { $ratio }) bleibt nur der Mittelwert: { $mean }° mit einer Harmonischen von { $harmonic }. Wenn der Impulszug endet, fällt die Klappe zurück und schwingt frei mit { $identified }, zuletzt bei { $final }° — wieder waagerecht. Mit der Hysterese-Voreinstellung (assets/demonstrator-hysteresis.toml) kehrt sie nicht ganz zurück: der MFC behält einen Teil seines Hubs, wie im Versuch der Veröffentlichung.
explain-6 = Der erste Halbsprung ({ $first } davon) stößt die Klappe zur Schwingung in ihrer Eigenform an, { $frequency } Hz (ζ = { $zeta }). { $delay } s später — eine halbe Schwingung — ist die Klappe am anderen Ende dieser Schwingung und auf dem Rückweg; der zweite Halbsprung ({ $second }, kleiner um das, was die Dämpfung genommen hat) drückt genau gegen diese Bewegung, und die beiden Schwingungen löschen sich aus. Der Shaper ist für die Eigenform am Ende des Sprungs entworfen: liegt die Eigenform 10 % daneben, lässt ein Shaper mit zwei Impulsen (ZV) weit mehr übrig; drei Impulse (ZVD, `acmlab shaper zvd`) halten sie.
explain-6-unshaped = Dieser Lauf hat keinen Shaper: der Sprung schwingt wie in Lektion 1.

## Vorhersagen, beobachten, erklären (lessons::predict)
choice-burst-1 = Sie folgt der Spannung, fast in Phase
choice-burst-2 = Sie schwingt am weitesten und eilt etwa eine Viertelperiode nach
choice-burst-3 = Sie öffnet auf etwa den halben Hub und schwingt klein und nacheilend
choice-burst-4 = Nur die mittlere Öffnung bleibt; die Schwingung verschwindet fast
choice-step-1 = Sie geht auf einen neuen Winkel und bleibt dort, ohne zu schwingen
choice-step-2 = Sie schwingt über und pendelt um einen neuen Winkel, abklingend
choice-step-3 = Sie springt hoch und fällt gleich wieder in die Waagerechte
choice-shaped-1 = Sie schwingt genauso stark wie nach einem Sprung, nur später
choice-shaped-2 = Sie schwingt etwa halb so stark
choice-shaped-3 = Sie schwingt kaum: der zweite Halbsprung löscht die Schwingung, die der erste angestoßen hat
question-step = Ein Sprung auf { $voltage } V wird an beide MFCs gelegt und gehalten. Was macht die Klappe?
question-shaped = Derselbe Sprung auf { $voltage } V, jetzt als zwei Halbsprünge gesendet: der zweite eine halbe Schwingung der Klappe nach dem ersten. Verglichen mit einem Sprung schwingt die Klappe nach dem zweiten Halbsprung …
question-burst = Ein pulsierender Impulszug 0 … { $voltage } V mit { $cycles } Perioden erregt die Klappe mit { $frequency } Hz. Wie antwortet die Klappe, solange er dauert?
why-step-swings = der Lauf schwingt mit { $frequency } Hz und ζ = { $zeta } (unter 1: er schwingt über) um { $mean }°
why-step-settles = der Lauf stellt sich ohne freie Schwingung auf { $mean }° ein
why-shaped = nach dem zweiten Halbsprung schwingt die Klappe höchstens { $swing }°, gegen die { $rise }° eines Sprungs ({ $percent } %)
why-burst = der Lauf schwingt ±{ $amplitude }° ({ $factor } × die statischen ±{ $static }° des linearisierten Mechanismus) und eilt { $lag }° nach, bei r = { $ratio } gegen die Eigenfrequenz im Arbeitspunkt
verdict-right = Richtig: „{ $choice }“ — { $why }.
verdict-wrong = Nicht ganz: du hast „{ $chosen }“ gewählt, der Lauf zeigt „{ $right }“ — { $why }.
verdict-skipped = Die Antwort: „{ $right }“ — { $why }.

## Der Leitfaden für Lehrkräfte (lessons::guide)
guide-title = # Leitfaden für Lehrkräfte: unter- und überkritische Erregung der nachgiebigen Klappe
guide-intro = Erzeugt von acmlab { $version } für diesen Mechanismus (Gegengewicht { $mass } g, CFK E = { $modulus } GPa); jede Zahl unten stammt aus seinen eigenen simulierten Läufen und linearisierten Eigenformen. Öffne im Fenster *Lektionen*, um jeden Schritt ablaufen zu lassen; die Lernenden sagen vorher, was passiert.
guide-step = Schritt
guide-goal = Lernziel.
guide-ask = Erst fragen.
guide-this-mechanism-mark = ← dieser Mechanismus
guide-shows = Was der Lauf zeigt.
guide-discuss = Diskussion.
guide-goal-1 = Die Klappe ist ein eigener Schwinger: nach einem Sprung schwingt sie mit ihrer Eigenfrequenz, und der Ausschlag klingt mit ihrer Dämpfung ab. Alles Weitere wird an dieser Eigenfrequenz gemessen.
guide-goal-2 = Weit unter ihrer Eigenfrequenz erregt, folgt die Klappe der Spannung: ihr Winkel ist die statische Antwort des Mechanismus, etwas verstärkt, fast in Phase.
guide-goal-3 = Bei ihrer Eigenfrequenz schwingt die Klappe am weitesten und eilt etwa eine Viertelperiode nach. Es zählt die Eigenfrequenz im Arbeitspunkt: die geöffnete Klappe ist weicher als in Ruhe.
guide-goal-4 = Über dem √2-Fachen der Eigenfrequenz kann die Klappe nicht folgen: sie öffnet auf etwa den halben Hub und schwingt klein und nacheilend, anfangs mit ihrer freien Schwingung darüber; nach dem Impulszug fällt sie zurück.
guide-goal-5 = Weit über der Eigenfrequenz bleibt nur die mittlere Öffnung: die Schwingung verschwindet fast, der Mechanismus filtert die Erregung.
guide-goal-6 = Ein Befehl lässt sich so formen, dass die Klappe nicht nachschwingt: die zweite Hälfte des Sprungs kommt eine halbe Schwingung später und löscht die Schwingung, die die erste Hälfte angestoßen hat (Input Shaping, ZV).
guide-shaped-residual = Schwingung nach dem geformten Sprung
guide-shaped-residual-value = { $swing }° ({ $percent } % des Anstiegs)
guide-discuss-1-1 = Wie würde ein schwereres Gegengewicht die Frequenz der Schwingung ändern? Probiere es aus.
guide-discuss-1-2 = Warum klingt die Schwingung ab, und wohin geht ihre Energie?
guide-discuss-2-1 = Warum eilt die Klappe der Spannung hier kaum nach?
guide-discuss-2-2 = Was begrenzt, wie weit die Klappe bei dieser langsamen Erregung öffnet?
guide-discuss-3-1 = Warum liegt die Resonanz unter der in Ruhe gemessenen Eigenfrequenz?
guide-discuss-3-2 = Was würde mit dem Ausschlag bei weniger Dämpfung in der CFK-Schicht geschehen?
guide-discuss-4-1 = Warum ist die mittlere Öffnung etwa die Hälfte des statischen Hubs?
guide-discuss-4-2 = Woher kommt die freie Schwingung am Anfang, und warum klingt sie ab?
guide-discuss-5-1 = Warum wird die Schwingung mit steigender Frequenz kleiner, während der Mittelwert bleibt?
guide-discuss-5-2 = Was macht der Mechanismus mit der Erregung, als Filter gesehen?
guide-discuss-6-1 = Warum muss der zweite Halbsprung genau eine halbe Schwingung später kommen, nicht eine ganze?
guide-discuss-6-2 = Was passiert, wenn die Eigenform der Klappe nicht die ist, für die der Shaper entworfen wurde (Gegengewicht ändern)?
guide-signal-step = Sprung auf { $voltage } V, gehalten
guide-signal-burst = { $waveform } 0 … { $voltage } V, { $cycles } Perioden bei { $frequency } Hz
guide-setup = Aufbau
guide-signal = Signal
guide-counterweight = Gegengewicht
guide-counterweight-value = { $mass } g, { $position } mm hinter dem Lager
guide-cell-model = Zellmodell
guide-expected = erwartet
guide-this-mechanism = dieser Mechanismus
guide-mode-start = Eigenfrequenz der Klappe beim Start (0 V, φ = { $angle }°)
guide-mode-operating = Eigenfrequenz der Klappe im Arbeitspunkt ({ $voltage } V gehalten, φ = { $angle }°)
guide-mode-value = { $frequency } Hz, ζ = { $zeta }
guide-static-gain = statische Verstärkung im Arbeitspunkt
guide-static-gain-value = { $gain } ° je µm Hub
guide-mean = mittlere Öffnung
guide-ratio = Frequenzverhältnis r (Arbeitspunkt)
guide-oscillation = Schwingung, Nacheilen
guide-oscillation-value = ±{ $amplitude }°, { $lag }° (statisch ±{ $static }°)
guide-peak-final = Spitze, Ende
guide-free = freie Schwingung (bestimmt)
guide-free-value = { $frequency } Hz gedämpft, ζ = { $zeta }

## Die HUD-Zeile der 3D-Ansicht
hud-cycle = Periode { $k } von { $n }
hud-input-off = Erreger aus

## Schrittweite und Fehlerschätzung der Statusleiste
status-dt = dt = { $ms } ms
status-dt-extrapolated = dt = { $ms } ms, extrapoliert
status-error = { $dt }, Fehler ≈ { $rms }° RMS ({ $max }° max.)
status-no-estimate = { $dt }, keine Fehlerschätzung
status-estimating = { $dt }, Fehler: wird geschätzt …

## Ansicht, Eigenformen, Hysterese, Messdaten, Szene
view-look = Aussehen
view-look-standard = Standard
view-look-projector = Beamer
view-look-projector-hover = hoher Kontrast, größere Schrift, dickere Linien: für den Beamer
view-front = vorne
view-perspective = perspektivisch
view-record = Aufnahme
view-record-view = 3D-Ansicht + HUD
view-record-view-hover = die 3D-Ansicht mit ihrer HUD-Zeile, für den Clip gerendert
view-record-window = ganzes Fenster
view-record-window-hover = das Fenster, wie es gezeichnet ist: Bereiche, Diagramme und 3D-Ansicht
view-clip-file = Clip-Datei
view-springs = Federn (nach Last gefärbt)
view-trace = Spur der Klappe
view-mfc-colour = MFC-Farbe
view-colour-material = Material
view-colour-voltage = Spannung
view-colour-strain = Dehnung
view-exaggeration = Überhöhung von x4
view-damping-share = Analytik: Dämpfungsanteil σ
modes-linearised-at = linearisiert bei
modes-start = Start (0 V)
modes-amplitude = gezeigte Amplitude (größtes Gelenk)
modes-period = gezeigte Periode
modes-stop = Animation der Eigenform beenden
hysteresis-on = MFC-Hysterese (Prandtl–Ishlinskii, der Versuch der Veröffentlichung)
hysteresis-off = aus: der freie Hub ist d33·U·L/t (Gl. 12), die Simulation der Veröffentlichung
hysteresis-compensate = kompensieren (Stellsignal durch das inverse Modell vorgeformt)
hysteresis-loop-width = Schleifenbreite
hysteresis-low-field = d33 bei schwachem/starkem Feld
hysteresis-creep = Kriechen
hysteresis-voltage-axis = MFC-Spannung, V
hysteresis-stroke-axis = freier Hub x3, µm
measured-csv = gemessene CSV
measured-import = Importieren
measured-clear = Entfernen
measured-offset = Zeitversatz
measured-estimate = Versatz schätzen
measured-estimate-hover = die Zeitverschiebung innerhalb ±2 s mit der kleinsten RMS-Abweichung
scene-copy = Szene kopieren
scene-copy-hover = diese Szene als kurzen Text kopieren (nur was vom Standard-Demonstrator abweicht)
scene-paste = Szene einfügen
scene-paste-hover = die im Feld unten getippte oder eingefügte Szene anwenden
scene-hint = hier eine Szene einfügen, dann Szene einfügen
scene-default = jetzt: die Standardszene (ein leerer Text)
view-zoom = Zoom { $percent } % (Strg +/−/0)
view-settings-error = die Einstellungen des Fensters: { $reason }
modes-operating = Arbeitspunkt ({ $voltage } V)
modes-equilibrium = φ = { $angle }° bei { $voltage } V; { $dof } Freiheitsgrade
modes-flap-row = { $n } Klappe
modes-over-damped = überdämpft
modes-animation = Eigenform { $n }: { $frequency } Hz, ζ { $zeta } — gezeigt mit ±{ $amplitude }° am größten Gelenk (überhöht), ungedämpft, { $speed } (eine Periode in { $period } s)
modes-slowed = verlangsamt { $factor }:1
modes-sped-up = beschleunigt { $factor }:1
hysteresis-now = jetzt: { $voltage } V angelegt{ $signal }, x3 = { $stroke } µm
hysteresis-signal = {" "}(Signal { $voltage } V)
measured-offset-line = Versatz { $offset } s (gemessenes t + Versatz = simuliertes t)
measured-rms = { $name }: RMS-Abweichung von der Simulation { $rms }°
measured-no-overlap = { $name }: keine Überlappung mit der simulierten Zeit
measured-not-overlapping = die Messung überlappt den Lauf nicht
scene-now = jetzt: { $scene }

## Die verknüpften Diagramme
plot-flap-axis = Klappe °
plot-simulated = simuliertes φ
plot-analytic = analytisch (1 Freiheitsgrad)
plot-setpoint = Sollwert
plot-measured = gemessen
plot-step-part = Sprunganteil (mittlere Öffnung)
plot-forced-harmonic = erzwungene Harmonische
plot-free-oscillation = freie Schwingung
plot-stroke-axis = Hub, µm
plot-voltage-axis = Spannung, V
plot-voltage = Spannung (rechte Achse)
plot-x3 = x3, Hub des Motors
plot-x4 = x4, Dehnung der MFC-Schicht
plot-time-axis = t, s
plot-kinetic = kinetisch
plot-elastic = elastisch
plot-gravitational = Lage (Schwerkraft)
plot-dissipated = dissipiert
plot-exciter-work = Arbeit des Erregers

## Frequenzgang, A/B, CSV-Export
sweep-axis = Frequenz, Hz (logarithmisch)
sweep-under = unterkritisch (r < 1)
sweep-f0 = f0 (Arbeitspunkt)
sweep-this-run = dieser Lauf
sweep-run = Frequenzgang simulieren
sweep-cancel = Abbrechen
sweep-amplitude-axis = ±°
sweep-simulated-amplitude = simulierte Amplitude
sweep-mean-opening = mittlere Öffnung
sweep-linear-operating = linear, Arbeitspunkt
sweep-linear-start = linear, Start (0 V)
sweep-click = einen simulierten Punkt anklicken, um diese Frequenz laufen zu lassen
sweep-lag-axis = Nacheilen °
sweep-simulated-lag = simuliertes Nacheilen
compare-amplitude = Amplitude
compare-phase-lag = Phasennacheilen
compare-peak = Spitze
compare-final = Ende
compare-flap-mode = Eigenfrequenz der Klappe (Arbeitspunkt)
compare-pin = Als B festhalten
compare-pin-hover = diesen Lauf als B behalten: ein Schatten in der 3D-Ansicht, gestrichelt in den Diagrammen
compare-wait = warten, bis der Lauf fertig ist
compare-clear = B entfernen
compare-hint = Einen Lauf festhalten, einen Wert ändern und beide vergleichen.
compare-simulating = A wird simuliert …
csv-plain = schlicht
csv-english = Tabelle (en)
csv-plain-long = schlicht (für Programme: , und .)
csv-english-long = Tabelle, englisch (, und ., Szenenzeile)
compare-pinned = als B festgehalten: { $run }
compare-a = A (jetzt): { $run }
compare-b = B (Schatten, gestrichelt): { $run }
sweep-from = von
sweep-to = bis
sweep-points = Punkte
sweep-progress = simuliere … { $done } von { $of } Frequenzen
csv-written = Lauf nach acmlab-run.csv geschrieben
csv-still-simulating = der Lauf wird noch simuliert

## Die Parameter des Abschnitts Erweitert
param-actuator-passive-thickness-m = CFK-Dicke H_p
param-actuator-active-thickness-m = MFC-Dicke H_a
param-actuator-passive-width-m = CFK-Breite B_p
param-actuator-active-width-m = MFC-Breite B_a
param-actuator-passive-density-kg-m3 = CFK-Dichte ρ_p
param-actuator-active-density-kg-m3 = MFC-Dichte ρ_a
param-actuator-passive-youngs-modulus-pa = CFK-E-Modul E_p
param-actuator-active-youngs-modulus-pa = MFC-E-Modul E_a
param-actuator-passive-damping-grade = Dämpfungsgrad D_p
param-actuator-active-damping-grade = Dämpfungsgrad D_a
param-actuator-d33-m-per-v = Piezokonstante d33
param-actuator-electrode-spacing-m = Elektrodenabstand t_IDE
param-geometry-frame-clamp-angle-deg = λ12 bei A0
param-geometry-frame-actuator-curvature-per-m = κ0 von A0A
param-geometry-flap-clamp-angle-deg = λ34 bei B
param-geometry-flap-actuator-curvature-per-m = κ0 von AB
param-flap-length-m = Länge
param-flap-width-m = Breite
param-flap-thickness-m = Dicke
param-flap-mass-kg = Plattenmasse
param-flap-clamp-mass-kg = Masse des Klemmblocks
param-flap-bearing-damping-n-m-s-per-rad = Lagerdämpfung
param-environment-gravity-m-s2 = Erdbeschleunigung
param-group-actuator-layers = Aktorschichten
param-group-geometry = Geometrie
param-group-flap = Klappe
param-group-thermal = Temperatur
param-thermal-reference-temperature-c = Referenztemperatur
param-thermal-passive-expansion-per-k = Wärmedehnung CFK α_p
param-thermal-active-expansion-per-k = Wärmedehnung MFC α_a
param-thermal-passive-modulus-per-k = E_p je Kelvin
param-thermal-active-modulus-per-k = E_a je Kelvin
param-thermal-d33-per-k = d33 je Kelvin
param-thermal-passive-damping-grade-per-k = D_p je Kelvin
param-thermal-active-damping-grade-per-k = D_a je Kelvin

## Anpassung
fit-title = Anpassen … das Modell an die Messung
fit-button = Anpassen
fit-import-first = erst eine Messung importieren
fit-hover = kleinste Quadrate über die angekreuzten Größen, die Zeitverschiebung und den Nullpunktfehler
fit-apply = Übernehmen
fit-tick = mindestens eine Größe zum Anpassen ankreuzen
fit-key-passive-damping = CFK-Dämpfungsgrad D_p
fit-key-active-damping = MFC-Dämpfungsgrad D_a
fit-key-d33 = MFC d33
fit-key-passive-modulus = CFK-E-Modul
fit-key-counterweight = Masse des Gegengewichts
fit-key-flap-mass = Masse der Klappenplatte
fit-runs = { $runs } Modellläufe
fit-parameter = Größe
fit-start = Start
fit-fitted = angepasst
fit-std = Std.-Abw.
fit-summary = RMS { $rms }° (Start { $start }°), { $runs } Läufe, { $seconds } s
fit-applied = Anpassung übernommen (RMS { $rms }°)
sweep-amplified-band = 1 ≤ r < √2: Harmonische verstärkt

## Leistung und Meldungen
perf-rate = { $fps } Bilder/s, ein Bild alle { $ms } ms
perf-floor = leeres Fenster auf dieser Maschine, gleicher Lauf: { $floor } Bilder/s (das Labor: { $ratio } ×)
perf-renders-on = rendert auf { $adapter }
perf-software = Ein Software-Rasterisierer: die CPU schattiert jedes Pixel, daher wächst „rasterisieren + anzeigen“ mit der Fenstergröße und mit dem Gezeichneten (Diagramme, offene Abschnitte). Ein kleineres Fenster oder geschlossene Abschnitte machen es schneller; pausiert zeichnet das Fenster nichts.
budget-simulation = Simulation lesen
budget-panels = Bereiche
budget-plots = Diagramme
budget-egui = egui zeichnen
budget-present = rasterisieren + anzeigen
state-loaded = { $path } geladen
state-no-file = keine Datei gewählt (falls kein Dialog erschien: den Pfad tippen oder die Datei hineinziehen)
state-measurement = Messung { $path } ({ $samples } Werte)
state-saved = { $path } gespeichert
record-no-renderer = kein wgpu-Renderer zum Aufnehmen
recording-to = Aufnahme nach { $path }
screenshot-saved = Bildschirmfoto gespeichert in { $path }
screenshot-failed = Bildschirmfoto fehlgeschlagen: { $reason }
guide-wrote = { $path } geschrieben
compare-no-run = keine Simulation läuft
compare-wait-current = warten, bis der aktuelle Lauf fertig ist
compare-too-short = der Lauf ist zu kurz für eine Zusammenfassung
dialog-load-preset = Eine Voreinstellung laden
dialog-save-preset = Die Voreinstellung speichern
dialog-import = Einen gemessenen Klappenwinkel importieren
dialog-unavailable = hier gibt es keine Dateiauswahl des Systems (kein Desktop-Portal auf einer D-Bus-Sitzung, kein zenity): den Pfad tippen oder die Datei auf das Fenster ziehen
meter-measuring = ζ_num: wird gemessen …
meter-error = ζ_num: { $reason }
meter = numerische Dämpfung der Klappen-Eigenform: ζ_num { $numerical } von ζ { $zeta } ({ $share } %), { $method }
meter-map = aus der Ein-Schritt-Abbildung des Verfahrens bei dt = { $dt } s ({ $at-step }) gegen den kontinuierlichen Pol ({ $reference }), linearisiert bei 0 V
meter-decay = bestimmt aus einem freien Abklingen bei dt = { $dt } s ({ $at-step }) und bei dt = { $reference-dt } s ({ $reference })
status-step-chosen = die Schrittweite ist für { $tolerance }° RMS des Klappenwinkels gewählt (simulation.tolerance_deg); die Schätzung vergleicht den Lauf mit einem Begleitlauf bei doppelter Schrittweite
status-step-fixed = die Voreinstellung legt die Schrittweite fest (simulation.time_step_s); die Schätzung vergleicht den Lauf mit einem Begleitlauf bei doppelter Schrittweite
hud-ghost = Schatten B: { $run }   φ = { $angle }°
modes-flap-column = Klappe
hysteresis-loop = Schleife
hysteresis-point-now = jetzt

## Die Vektoren des Abschnitts Erweitert
vector-no-length = mindestens eine Elementlänge in mm angeben
vector-elements = Aktorelemente, von der Einspannung bis zum Stift
vector-lengths = Längen L_j (mm)
vector-mfc-on = MFC auf Element
vector-clamps = Einspannungen (Seitenansicht, Ursprung im Klappenlager B0)
vector-a0-x = A0 x (mm)
vector-a0-y = A0 y (mm)
vector-b-x = B x auf der Klappe (mm)
vector-b-y = B y auf der Klappe (mm)

## Probleme einer Voreinstellung (model::Rule)
problem-finite = muss eine endliche Zahl sein ({ $unit })
problem-positive = muss > 0 { $unit } sein
problem-non-negative = muss ≥ 0 { $unit } sein
problem-within = muss zwischen { $low } und { $high } { $unit } liegen
problem-positive-at-most = muss > 0 und ≤ { $high } { $unit } sein
problem-cycles = muss zwischen 1 und { $high } Perioden liegen
problem-sine-span = ein Sinussignal dieser Amplitude reicht von { $low } bis { $high } V;{" "}
problem-mfc-voltage = { $reach }der MFC erlaubt { $low } … { $high } V
problem-at-most = muss ≤ { $high } { $unit } sein
problem-count-within = muss zwischen { $low } und { $high } liegen
problem-cells-within = muss zwischen 1 und { $high } Zellen je Aktor liegen
problem-no-elements = braucht mindestens ein Element
problem-one-per-element = braucht einen Eintrag je Element ({ $elements } Elemente in actuator.element_lengths_m)
problem-no-active-element = braucht mindestens ein Element mit MFC-Schicht (true), sonst treibt nichts die Klappe an
problem-flap-mode-incomplete = braucht sowohl analytic.natural_frequency_hz als auch analytic.damping_ratio
problem-chirp-end-missing = ein Chirp braucht eine Endfrequenz > 0 Hz
problem-too-coarse = zu grob für { $frequency } Hz: mindestens { $steps } Schritte je Periode, also ≤ { $step } ms
problem-active-run = die MFC-Zone neu zu teilen braucht genau einen zusammenhängenden Block aktiver Elemente in actuator.element_active
problem-thermal-factor = macht seine Größe { $difference } K von der Referenz entfernt nicht-positiv (nötig: 1 + c·ΔT > 0)
problem-step-only = gilt nur für einen Sprung
problem-one-per-mode = braucht einen Wert für alle Moden oder einen je Mode ({ $modes })
problem-band-incomplete = braucht beide Enden des Bands
problem-band-si-only = ein Band gilt nur für den SI-Shaper
problem-setpoint-file = ein CSV-Sollwert braucht eine Datei mit t_s,flap_deg-Zeilen
problem-value-entries = { $count } Einträge
problem-value-no-active = kein aktives Element
problem-value-missing = (fehlt)
not-a-number = „{ $text }“ ist keine Zahl
lessons-cli-footer = (acmlab lessons --guide leitfaden.md schreibt den Leitfaden für Lehrkräfte mit den Antworten dieses Mechanismus)
lessons-cli-progress = simuliere die Lektionen
lessons-cli-wrote = Leitfaden für Lehrkräfte ({ $steps } Schritte) nach { $path } geschrieben
scene-example-hover = z. B. { $example }
scene-error-prefix = Szene
scene-error-too-long = Szene: { $bytes } Bytes, mehr als eine Szene hat ({ $most })
scene-error-not-key-value = Szene: „{ $what }“: erwartet Schlüssel=Wert
scene-error-twice = Szene: { $what } ist doppelt angegeben
scene-error-lesson = Szene: lesson={ $what }: erlaubt 1 … 6
scene-error-camera = Szene: camera={ $what }: erlaubt { $allowed }
record-done = { $frames } Bilder aufgenommen ({ $seconds } s bei { $rate } Bildern/s; Wiedergabe { $first } … { $last } s) nach { $path }
