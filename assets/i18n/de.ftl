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
section-modes = Eigenformen
section-measured = Messdaten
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
input-chirp = ein Chirp von { $from } bis { $to } Hz überstreicht r = { $ratio-from } … { $ratio-to } gegen die Eigenfrequenz im Arbeitspunkt ({ $frequency } Hz): { $first } am Anfang, { $last } am Ende
source-operating = Eigenfrequenz der Klappe im Arbeitspunkt ({ $voltage } V gehalten, φ = { $angle }°)
source-preset = Vorgabe der Voreinstellung ([analytic] override_flap_mode = true)

## Lektionen (die Worte des Abschnitts; die Texte der Schritte folgen später)
lesson-predict-first = Erst vorhersagen: { $question }
lesson-skip = Überspringen
lesson-skip-hover = den Lauf ohne Vorhersage abspielen
lesson-guide = Leitfaden
lesson-write-guide = Leitfaden schreiben
lesson-write-guide-hover = der Leitfaden für Lehrkräfte zu diesem Mechanismus: Aufbau, Lernziel, Frage mit der Antwort dieses Mechanismus und die erwarteten Zahlen jedes Schritts (Markdown; fünf Läufe)
lesson-back = Zurück
lesson-next = Weiter
lesson-ask = Vor jedem Lauf eine Vorhersage erbitten
lesson-pick = Fünf Schritte durch unter- und überkritische Erregung: mit 1 beginnen.
lesson-playing = der Lauf spielt; die Auswertung folgt, wenn er zu Ende ist …
lesson-look-decomposition = Sieh dir das Diagramm der Klappe an, mit der analytischen Zerlegung.
lesson-look = Sieh dir das Diagramm der Klappe an (oben rechts).

## Die Schritte der Lektionen (lessons::title, ratio_sentence, explain)
lesson-title-1 = 1 · Die Eigenbewegung der Klappe
lesson-title-2 = 2 · Langsame Erregung: die Klappe folgt
lesson-title-3 = 3 · Resonanz im Arbeitspunkt
lesson-title-4 = 4 · Überkritisch: halber Hub, klein und nacheilend
lesson-title-5 = 5 · Weit darüber: nur der Mittelwert bleibt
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

## Vorhersagen, beobachten, erklären (lessons::predict)
choice-burst-1 = Sie folgt der Spannung, fast in Phase
choice-burst-2 = Sie schwingt am weitesten und eilt etwa eine Viertelperiode nach
choice-burst-3 = Sie öffnet auf etwa den halben Hub und schwingt klein und nacheilend
choice-burst-4 = Nur die mittlere Öffnung bleibt; die Schwingung verschwindet fast
choice-step-1 = Sie geht auf einen neuen Winkel und bleibt dort, ohne zu schwingen
choice-step-2 = Sie schwingt über und pendelt um einen neuen Winkel, abklingend
choice-step-3 = Sie springt hoch und fällt gleich wieder in die Waagerechte
question-step = Ein Sprung auf { $voltage } V wird an beide MFCs gelegt und gehalten. Was macht die Klappe?
question-burst = Ein pulsierender Impulszug 0 … { $voltage } V mit { $cycles } Perioden erregt die Klappe mit { $frequency } Hz. Wie antwortet die Klappe, solange er dauert?
why-step-swings = der Lauf schwingt mit { $frequency } Hz und ζ = { $zeta } (unter 1: er schwingt über) um { $mean }°
why-step-settles = der Lauf stellt sich ohne freie Schwingung auf { $mean }° ein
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
