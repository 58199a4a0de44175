<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>QObject</name>
    <message>
        <source>Plans washing paths on live depth data for an assistive bath robot.</source>
        <translation>Plant Waschbahnen für einen Bade-Assistenzroboter anhand aktueller Tiefenbilder der Kamera.</translation>
    </message>
    <message>
        <source>Save a picture of the window to FILE after a few seconds, then quit.</source>
        <translation>Nach einigen Sekunden ein Bild des Fensters in FILE speichern und dann beenden.</translation>
    </message>
    <message>
        <source>Camera to open (default: sim:back).</source>
        <translation>Zu öffnende Kamera (Standard: sim:back).</translation>
    </message>
    <message>
        <source>Arm to drive: sim or dds (default: sim).</source>
        <translation>Zu steuernder Roboterarm: sim oder dds (Standard: sim).</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Geräte</translation>
    </message>
    <message>
        <source>Not every device could be opened: %1</source>
        <translation>Nicht alle Geräte konnten geöffnet werden: %1</translation>
    </message>
    <message>
        <source>Open the routine FILE at start.</source>
        <translation>Beim Start die Ablaufdatei FILE öffnen.</translation>
    </message>
    <message>
        <source>Start the routine as soon as the camera, the arm and the body area are ready (as pressing Start).</source>
        <translation>Den Ablauf starten, sobald Kamera, Roboterarm und Körperbereich bereit sind (wie ein Druck auf „Start“).</translation>
    </message>
    <message>
        <source>Open the browser of recorded sessions (File ▸ Sessions…) at start.</source>
        <translation>Beim Start die Übersicht der aufgezeichneten Sitzungen öffnen (Datei ▸ Sitzungen…).</translation>
    </message>
    <message>
        <source>Open these docks and windows at start: plots, layers, sessions (comma-separated).</source>
        <translation>Diese Docks und Fenster beim Start öffnen: plots, layers, sessions (durch Kommas getrennt).</translation>
    </message>
    <message>
        <source>Use this language for this run only: en, el, de or it.</source>
        <translation>Diese Sprache nur für diesen Start verwenden: en, el, de oder it.</translation>
    </message>
</context>
<context>
    <name>bath</name>
    <message>
        <source>The area found is too small to wash. Drag a larger box around it.</source>
        <translation>Der gefundene Bereich ist zu klein zum Waschen. Ziehen Sie einen größeren Rahmen darum.</translation>
    </message>
    <message>
        <source>The camera picture cannot be used right now.</source>
        <translation>Das Kamerabild kann gerade nicht verwendet werden.</translation>
    </message>
    <message>
        <source>Nobody is in view of the camera in that area. Check the camera, or drag a box around the area.</source>
        <translation>In diesem Bereich sieht die Kamera niemanden. Prüfen Sie die Kamera oder ziehen Sie einen Rahmen um den Bereich.</translation>
    </message>
    <message>
        <source>This is not a washing routine file (no schema version).</source>
        <translation>Dies ist keine Datei mit einem Waschablauf (keine Schemaversion).</translation>
    </message>
    <message>
        <source>This routine was saved by a newer version of Bath assistant (format %1; this version reads up to %2). Please update the program to open it.</source>
        <translation>Dieser Ablauf wurde mit einer neueren Version des Badeassistenten gespeichert (Format %1; diese Version liest bis Format %2). Bitte aktualisieren Sie das Programm, um ihn zu öffnen.</translation>
    </message>
    <message>
        <source>The drawn path has a point outside the square.</source>
        <translation>Die gezeichnete Waschbahn hat einen Punkt außerhalb des Quadrats.</translation>
    </message>
    <message>
        <source>The drawn path&apos;s timing is incomplete.</source>
        <translation>Die Zeitangaben der gezeichneten Waschbahn sind unvollständig.</translation>
    </message>
    <message>
        <source>A sensitive area in the file is not inside the square.</source>
        <translation>Eine empfindliche Stelle in der Datei liegt nicht innerhalb des Quadrats.</translation>
    </message>
    <message>
        <source>The speed in the file (%1 cm/s) is outside the safe range of %2 to %3 cm/s.</source>
        <translation>Die Geschwindigkeit in der Datei (%1 cm/s) liegt außerhalb des sicheren Bereichs von %2 bis %3 cm/s.</translation>
    </message>
    <message>
        <source>The number of repetitions in the file (%1) must be between 1 and %2.</source>
        <translation>Die Anzahl der Wiederholungen in der Datei (%1) muss zwischen 1 und %2 liegen.</translation>
    </message>
    <message>
        <source>The file names no washing path.</source>
        <translation>In der Datei ist keine Waschbahn angegeben.</translation>
    </message>
    <message>
        <source>Could not save to %1: %2</source>
        <translation>Speichern in %1 nicht möglich: %2</translation>
    </message>
    <message>
        <source>Could not open %1: %2</source>
        <translation>%1 konnte nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>%1 is not a readable routine file (%2).</source>
        <translation>%1 ist keine lesbare Ablaufdatei (%2).</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>The drawing is too short to learn a washing motion from.</source>
        <translation>Die Zeichnung ist zu kurz, um daraus eine Waschbewegung zu lernen.</translation>
    </message>
    <message>
        <source>The drawing could not be learned: %1</source>
        <translation>Die Zeichnung konnte nicht gelernt werden: %1</translation>
    </message>
    <message>
        <source>The drawing could not be used: %1</source>
        <translation>Die Zeichnung konnte nicht verwendet werden: %1</translation>
    </message>
    <message>
        <source>Draw your own path first, or choose one of the paths.</source>
        <translation>Zeichnen Sie zuerst Ihre eigene Waschbahn oder wählen Sie eine der Waschbahnen.</translation>
    </message>
    <message>
        <source>Unknown washing path: %1</source>
        <translation>Unbekannte Waschbahn: %1</translation>
    </message>
    <message>
        <source>Two sensitive areas are too close together; remove one and draw them as one larger area.</source>
        <translation>Zwei empfindliche Stellen liegen zu nah beieinander. Entfernen Sie eine und zeichnen Sie beide als eine größere Stelle.</translation>
    </message>
    <message>
        <source>Drag a box around the area to wash on the depth image.</source>
        <translation>Ziehen Sie im Tiefenbild einen Rahmen um den Bereich, der gewaschen werden soll.</translation>
    </message>
    <message>
        <source>Drag a box around the %1 on the depth image.</source>
        <translation>Ziehen Sie im Tiefenbild einen Rahmen um den Bereich „%1“.</translation>
    </message>
    <message>
        <source>That limb was not found: the camera sees no arm or leg apart from the body there (against the body, hidden or out of view). Hold the limb out from the body, or drag a box around it.</source>
        <translation>Diese Gliedmaße wurde nicht gefunden: Die Kamera sieht dort keinen Arm und kein Bein abseits vom Körper (am Körper anliegend, verdeckt oder außerhalb des Bildes). Halten Sie die Gliedmaße vom Körper weg oder ziehen Sie einen Rahmen darum.</translation>
    </message>
    <message>
        <source>No back found: what the camera sees nearest is not shaped like a person&apos;s back (too wide, too small or flat). Seat the person with their back to the camera, or drag a box around the back.</source>
        <translation>Keinen Rücken gefunden: Was die Kamera am nächsten sieht, hat nicht die Form eines menschlichen Rückens (zu breit, zu klein oder flach). Setzen Sie die Person mit dem Rücken zur Kamera oder ziehen Sie einen Rahmen um den Rücken.</translation>
    </message>
    <message>
        <source>the upper part of %1</source>
        <translation>den oberen Teil (%1)</translation>
    </message>
    <message>
        <source>the lower part of %1</source>
        <translation>den unteren Teil (%1)</translation>
    </message>
    <message>
        <source>the middle of %1</source>
        <translation>die Mitte (%1)</translation>
    </message>
    <message>
        <source>the %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>the area</source>
        <translation>Bereich</translation>
    </message>
    <message>
        <source>%L1 % skipped (the camera could not see %2)</source>
        <translation>%L1 % ausgelassen (die Kamera konnte %2 nicht sehen)</translation>
    </message>
    <message>
        <source>%L1 % gone round (the camera could not see %2)</source>
        <translation>%L1 % umfahren (die Kamera konnte %2 nicht sehen)</translation>
    </message>
    <message>
        <source>%L1 % gone round the sensitive areas</source>
        <translation>%L1 % um die empfindlichen Stellen herum</translation>
    </message>
    <message>
        <source>%L1 % washed</source>
        <translation>%L1 % gewaschen</translation>
    </message>
    <message>
        <source>%L1 % washed · %L2 % left out</source>
        <translation>%L1 % gewaschen · %L2 % ausgelassen</translation>
    </message>
    <message>
        <source>Finished: %L1 % of the path washed. The arm is holding still.</source>
        <translation>Fertig: %L1 % des Wegs gewaschen. Der Arm steht still.</translation>
    </message>
    <message>
        <source>Finished: %L1 % of the path washed; %2. The arm is holding still.</source>
        <translation>Fertig: %L1 % des Wegs gewaschen; %2. Der Arm steht still.</translation>
    </message>
    <message>
        <source>The file has no washing steps, or more than %1.</source>
        <translation>Die Datei enthält keine Waschschritte oder mehr als %1.</translation>
    </message>
    <message>
        <source>The distance from the skin between steps must be more than 0 and at most 1 m.</source>
        <translation>Der Abstand zur Haut zwischen den Schritten muss größer als 0 und höchstens 1 m sein.</translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation>Schritt %1: %2</translation>
    </message>
    <message>
        <source>not a washing step.</source>
        <translation>kein Waschschritt.</translation>
    </message>
    <message>
        <source>The washing path&apos;s setting &quot;%1&quot; is not a number.</source>
        <translation>Die Einstellung &quot;%1&quot; der Waschbahn ist keine Zahl.</translation>
    </message>
    <message>
        <source>The washing path&apos;s settings do not fit it: %1</source>
        <translation>Die Einstellungen passen nicht zur Waschbahn: %1</translation>
    </message>
</context>
<context>
    <name>bath::CloudView</name>
    <message>
        <source>The 3-D view is not available here: this session has no display with OpenGL.</source>
        <translation>Die 3D-Ansicht ist hier nicht verfügbar: Diese Sitzung hat keine Anzeige mit OpenGL.</translation>
    </message>
    <message>
        <source>The 3-D view is not available: OpenGL could not be started on this display.</source>
        <translation>Die 3D-Ansicht ist nicht verfügbar: OpenGL konnte auf dieser Anzeige nicht gestartet werden.</translation>
    </message>
    <message>
        <source>The 3-D view needs OpenGL 3.2; this display offers %1.%2.</source>
        <translation>Die 3D-Ansicht benötigt OpenGL 3.2; diese Anzeige bietet %1.%2.</translation>
    </message>
    <message>
        <source>Camera points</source>
        <translation>Kamerapunkte</translation>
    </message>
    <message>
        <source>Box around the body region</source>
        <translation>Rahmen um den Körperbereich</translation>
    </message>
    <message>
        <source>Washing path</source>
        <translation>Waschbahn</translation>
    </message>
    <message>
        <source>Pose arrows along the path</source>
        <translation>Posen-Pfeile entlang der Waschbahn</translation>
    </message>
    <message>
        <source>Current target</source>
        <translation>Aktuelles Ziel</translation>
    </message>
    <message>
        <source>Arm&apos;s pose now</source>
        <translation>Aktuelle Pose des Roboterarms</translation>
    </message>
    <message>
        <source>Arm&apos;s trail</source>
        <translation>Spur des Roboterarms</translation>
    </message>
    <message>
        <source>Camera&apos;s field of view</source>
        <translation>Sichtfeld der Kamera</translation>
    </message>
    <message>
        <source>Legend in the view</source>
        <translation>Legende in der Ansicht</translation>
    </message>
    <message>
        <source>Blue arrow: surface normal</source>
        <translation>Blauer Pfeil: Flächennormale</translation>
    </message>
    <message>
        <source>Red arrow: tangent along the path</source>
        <translation>Roter Pfeil: Tangente entlang der Waschbahn</translation>
    </message>
    <message>
        <source>Green arrow: second tangent</source>
        <translation>Grüner Pfeil: zweite Tangente</translation>
    </message>
    <message>
        <source>Thin arrows: poses along the path</source>
        <translation>Dünne Pfeile: Posen entlang der Waschbahn</translation>
    </message>
    <message>
        <source>Light arrows: the arm&apos;s pose now</source>
        <translation>Helle Pfeile: aktuelle Pose des Roboterarms</translation>
    </message>
    <message>
        <source>Violet line: where the arm has been</source>
        <translation>Violette Linie: wo der Roboterarm war</translation>
    </message>
    <message>
        <source>Cyan line: the path (red: cannot be reached)</source>
        <translation>Cyanfarbene Linie: die Waschbahn (rot: nicht erreichbar)</translation>
    </message>
    <message>
        <source>White box: the body region</source>
        <translation>Weißer Rahmen: der Körperbereich</translation>
    </message>
    <message>
        <source>Grey lines: what the camera sees</source>
        <translation>Graue Linien: was die Kamera sieht</translation>
    </message>
    <message>
        <source>The 3-D view has not been drawn yet, so there is no picture to save.</source>
        <translation>Die 3D-Ansicht wurde noch nicht gezeichnet, daher gibt es kein Bild zum Speichern.</translation>
    </message>
    <message>
        <source>The picture could not be saved to %1. Choose another folder.</source>
        <translation>Das Bild konnte nicht in %1 gespeichert werden. Wählen Sie einen anderen Ordner.</translation>
    </message>
    <message>
        <source>Thick arrows: the tool now, at its distance from the skin</source>
        <translation>Dicke Pfeile: das Werkzeug jetzt, im Abstand zur Haut</translation>
    </message>
    <message>
        <source>Yellow cross: where the sponge touches</source>
        <translation>Gelbes Kreuz: wo der Schwamm die Haut berührt</translation>
    </message>
</context>
<context>
    <name>bath::DepthImageView</name>
    <message>
        <source>Depth image</source>
        <translation>Tiefenbild</translation>
    </message>
    <message>
        <source>Waiting for the camera…</source>
        <translation>Warten auf die Kamera…</translation>
    </message>
    <message>
        <source>Drag a box around the body area to wash</source>
        <translation>Ziehen Sie einen Rahmen um den Körperbereich, der gewaschen werden soll</translation>
    </message>
</context>
<context>
    <name>bath::DeviceNames</name>
    <message>
        <source>simulated box, standing still</source>
        <translation>simulierte Kiste, stehend</translation>
    </message>
    <message>
        <source>simulated box, turning</source>
        <translation>simulierte Kiste, drehend</translation>
    </message>
    <message>
        <source>simulated seated person, back to the camera</source>
        <translation>simulierte sitzende Person, Rücken zur Kamera</translation>
    </message>
    <message>
        <source>simulated person from %1</source>
        <translation>simulierte Person aus %1</translation>
    </message>
    <message>
        <source>recorded sequence %1</source>
        <translation>aufgezeichnete Sequenz %1</translation>
    </message>
    <message>
        <source>point cloud file %1</source>
        <translation>Punktwolkendatei %1</translation>
    </message>
    <message>
        <source>Simulated box, standing still (paper experiment 1)</source>
        <translation>Simulierte Kiste, stehend (Experiment 1 der Veröffentlichung)</translation>
    </message>
    <message>
        <source>Simulated box, turning ±15° (paper experiment 2)</source>
        <translation>Simulierte Kiste, um ±15° drehend (Experiment 2 der Veröffentlichung)</translation>
    </message>
    <message>
        <source>Simulated seated person, back to the camera (paper experiment 3)</source>
        <translation>Simulierte sitzende Person, Rücken zur Kamera (Experiment 3 der Veröffentlichung)</translation>
    </message>
    <message>
        <source>Live camera (Kinect v1, Xtion, Orbbec)</source>
        <translation>Live-Kamera (Kinect v1, Xtion, Orbbec)</translation>
    </message>
    <message>
        <source>simulated arm</source>
        <translation>simulierter Roboterarm</translation>
    </message>
    <message>
        <source>ROS 2 robot (DDS)</source>
        <translation>ROS-2-Roboter (DDS)</translation>
    </message>
</context>
<context>
    <name>bath::Examples</name>
    <message>
        <source>Back with waves</source>
        <translation>Rücken mit Wellen</translation>
    </message>
    <message>
        <source>Back with a sensitive area</source>
        <translation>Rücken mit empfindlicher Stelle</translation>
    </message>
</context>
<context>
    <name>bath::Language</name>
    <message>
        <source>System language</source>
        <translation>Systemsprache</translation>
    </message>
</context>
<context>
    <name>bath::LivePreview</name>
    <message>
        <source>Choose a washing path.</source>
        <translation>Wählen Sie eine Waschbahn.</translation>
    </message>
    <message>
        <source>Found the %1: %2 points, %3–%4 m from the camera.</source>
        <translation>Bereich „%1“ gefunden: %2 Punkte, %3–%4 m von der Kamera entfernt.</translation>
    </message>
    <message>
        <source>%1 of %2 points of the path cannot be reached safely (shown red).</source>
        <translation>%1 von %2 Punkten der Waschbahn sind nicht sicher erreichbar (rot markiert).</translation>
    </message>
</context>
<context>
    <name>bath::MainWindow</name>
    <message>
        <source>3-D view of the camera</source>
        <translation>3D-Ansicht der Kamera</translation>
    </message>
    <message>
        <source>Ready. Nothing is moving.</source>
        <translation>Bereit. Nichts bewegt sich.</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>STOPP</translation>
    </message>
    <message>
        <source>Stop the arm</source>
        <translation>Roboterarm anhalten</translation>
    </message>
    <message>
        <source>Stops the arm at once (Space or Esc)</source>
        <translation>Hält den Roboterarm sofort an (Leertaste oder Esc)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Reset 3-D view</source>
        <translation>3D-Ansicht &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About</source>
        <translation>Ü&amp;ber</translation>
    </message>
    <message>
        <source>About Bath assistant</source>
        <translation>Über Badeassistent</translation>
    </message>
    <message>
        <source>Bath assistant %1
Plans washing paths on live depth data for an assistive bath robot.</source>
        <translation>Badeassistent %1
Plant Waschbahnen für einen Bade-Assistenzroboter anhand aktueller Tiefenbilder der Kamera.</translation>
    </message>
    <message>
        <source>Camera: %1 · %2 frames/s</source>
        <translation>Kamera: %1 · %2 Bilder/s</translation>
    </message>
    <message>
        <source>Camera: %1 · paused</source>
        <translation>Kamera: %1 · pausiert</translation>
    </message>
    <message>
        <source>Camera: %1 · recording ended</source>
        <translation>Kamera: %1 · Aufnahme zu Ende</translation>
    </message>
    <message>
        <source>Camera problem: %1</source>
        <translation>Problem mit der Kamera: %1</translation>
    </message>
    <message>
        <source>Camera: %1 · stopped</source>
        <translation>Kamera: %1 · gestoppt</translation>
    </message>
    <message>
        <source>%p% washed</source>
        <translation>%p% gewaschen</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Start washing</source>
        <translation>Waschen starten</translation>
    </message>
    <message>
        <source>&amp;New routine</source>
        <translation>&amp;Neuer Ablauf</translation>
    </message>
    <message>
        <source>&amp;Open routine…</source>
        <translation>Ablauf ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Save routine</source>
        <translation>Ablauf &amp;speichern</translation>
    </message>
    <message>
        <source>Save routine &amp;as…</source>
        <translation>Ablauf speichern &amp;unter…</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig:</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen:</translation>
    </message>
    <message>
        <source>&amp;Devices</source>
        <translation>&amp;Geräte</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>Draw my own</source>
        <translation>Selbst zeichnen</translation>
    </message>
    <message>
        <source>draw own path</source>
        <translation>eigene Waschbahn zeichnen</translation>
    </message>
    <message>
        <source>New routine</source>
        <translation>Neuer Ablauf</translation>
    </message>
    <message>
        <source>%1[*] — Bath assistant</source>
        <translation>%1[*] — Badeassistent</translation>
    </message>
    <message>
        <source>Open routine</source>
        <translation>Ablauf öffnen</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>Washing routines (*.bathroutine *.json)</source>
        <translation>Waschabläufe (*.bathroutine *.json)</translation>
    </message>
    <message>
        <source>Save routine</source>
        <translation>Ablauf speichern</translation>
    </message>
    <message>
        <source>Your routine is still open and nothing was lost.</source>
        <translation>Ihr Ablauf ist noch geöffnet, es ist nichts verloren gegangen.</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Washing routines (*.bathroutine)</source>
        <translation>Waschabläufe (*.bathroutine)</translation>
    </message>
    <message>
        <source>Unsaved routine</source>
        <translation>Ablauf nicht gespeichert</translation>
    </message>
    <message>
        <source>The routine has changes that are not saved. Save them?</source>
        <translation>Der Ablauf hat Änderungen, die noch nicht gespeichert sind. Jetzt speichern?</translation>
    </message>
    <message>
        <source>Stopped by you. Nothing is moving. Press Start to begin again.</source>
        <translation>Von Ihnen gestoppt. Nichts bewegt sich. Drücken Sie „Start“, um neu zu beginnen.</translation>
    </message>
    <message>
        <source>Stopped: the arm is not connected. Check the arm, then press Start.</source>
        <translation>Gestoppt: Der Roboterarm ist nicht verbunden. Prüfen Sie den Roboterarm und drücken Sie dann „Start“.</translation>
    </message>
    <message>
        <source>Holding still: the camera picture stopped coming. It continues when the camera is back.</source>
        <translation>Roboterarm hält still: Das Kamerabild kommt nicht mehr an. Es geht weiter, sobald die Kamera wieder da ist.</translation>
    </message>
    <message>
        <source>Holding still: the computer was too slow for a moment. It continues by itself.</source>
        <translation>Roboterarm hält still: Der Computer war kurz zu langsam. Es geht von selbst weiter.</translation>
    </message>
    <message>
        <source>Holding still: the camera lost sight of the body area. It continues when it is seen again.</source>
        <translation>Roboterarm hält still: Die Kamera sieht den Körperbereich nicht mehr. Es geht weiter, sobald er wieder zu sehen ist.</translation>
    </message>
    <message>
        <source>Holding still: the body surface could not be followed safely here.</source>
        <translation>Roboterarm hält still: Er kann hier der Körperoberfläche nicht sicher folgen.</translation>
    </message>
    <message>
        <source>Holding still: the next point is outside the arm&apos;s safe working area.</source>
        <translation>Roboterarm hält still: Der nächste Punkt liegt außerhalb seines sicheren Arbeitsbereichs.</translation>
    </message>
    <message>
        <source>Waiting a moment before continuing…</source>
        <translation>Kurze Pause, dann geht es weiter…</translation>
    </message>
    <message>
        <source>Holding still.</source>
        <translation>Der Roboterarm hält still.</translation>
    </message>
    <message>
        <source>The arm controller is busy; press Start again in a moment.</source>
        <translation>Die Steuerung des Roboterarms ist gerade beschäftigt. Drücken Sie gleich noch einmal „Start“.</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Wird gestartet…</translation>
    </message>
    <message>
        <source>Arm not connected — open Devices to connect it.</source>
        <translation>Roboterarm nicht verbunden — öffnen Sie „Geräte“, um ihn zu verbinden.</translation>
    </message>
    <message>
        <source>Arm not connected — check the arm or open Devices.</source>
        <translation>Roboterarm nicht verbunden — prüfen Sie den Roboterarm oder öffnen Sie „Geräte“.</translation>
    </message>
    <message>
        <source>Ready. Press Start to begin washing.</source>
        <translation>Bereit. Drücken Sie „Start“, um mit dem Waschen zu beginnen.</translation>
    </message>
    <message>
        <source>Moving to the start of the path…</source>
        <translation>Fährt zum Anfang der Waschbahn…</translation>
    </message>
    <message>
        <source>Stopping…</source>
        <translation>Wird angehalten…</translation>
    </message>
    <message>
        <source>Paused. Press Start to continue.</source>
        <translation>Pausiert. Drücken Sie „Start“, um fortzufahren.</translation>
    </message>
    <message>
        <source>Arm: not connected</source>
        <translation>Roboterarm: nicht verbunden</translation>
    </message>
    <message>
        <source>Arm: %1 · not connected</source>
        <translation>Roboterarm: %1 · nicht verbunden</translation>
    </message>
    <message>
        <source>Arm: %1 · moving</source>
        <translation>Roboterarm: %1 · bewegt sich</translation>
    </message>
    <message>
        <source>Arm: %1 · still</source>
        <translation>Roboterarm: %1 · steht still</translation>
    </message>
    <message>
        <source>Connect the arm first (Devices menu).</source>
        <translation>Verbinden Sie zuerst den Roboterarm (Menü „Geräte“).</translation>
    </message>
    <message>
        <source>Waiting for the arm to connect.</source>
        <translation>Warten auf die Verbindung zum Roboterarm.</translation>
    </message>
    <message>
        <source>Washing is under way.</source>
        <translation>Das Waschen läuft.</translation>
    </message>
    <message>
        <source>The body area is not found yet.</source>
        <translation>Der Körperbereich wurde noch nicht gefunden.</translation>
    </message>
    <message>
        <source>Start washing with this routine</source>
        <translation>Waschen mit diesem Ablauf starten</translation>
    </message>
    <message>
        <source>No camera — open Devices to choose one</source>
        <translation>Keine Kamera — öffnen Sie „Geräte“, um eine zu wählen</translation>
    </message>
    <message>
        <source>adjust body region</source>
        <translation>Körperbereich anpassen</translation>
    </message>
    <message>
        <source>&amp;Camera</source>
        <translation>&amp;Kamera</translation>
    </message>
    <message>
        <source>Open a recorded sequence…</source>
        <translation>Aufnahme öffnen…</translation>
    </message>
    <message>
        <source>Recorded sequence</source>
        <translation>Aufnahme</translation>
    </message>
    <message>
        <source>Open a point cloud file…</source>
        <translation>Punktwolken-Datei öffnen…</translation>
    </message>
    <message>
        <source>Point cloud</source>
        <translation>Punktwolke</translation>
    </message>
    <message>
        <source>Point clouds (*.pcd)</source>
        <translation>Punktwolken (*.pcd)</translation>
    </message>
    <message>
        <source>&amp;Arm</source>
        <translation>&amp;Roboterarm</translation>
    </message>
    <message>
        <source>Simulated arm</source>
        <translation>Simulierter Roboterarm</translation>
    </message>
    <message>
        <source>ROS 2 robot (DDS, this computer only)</source>
        <translation>ROS-2-Roboter (DDS, nur auf diesem Computer)</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>The camera could not be changed: %1</source>
        <translation>Die Kamera konnte nicht gewechselt werden: %1</translation>
    </message>
    <message>
        <source>Camera changed.</source>
        <translation>Kamera gewechselt.</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>Roboterarm</translation>
    </message>
    <message>
        <source>The arm could not be changed: %1</source>
        <translation>Der Roboterarm konnte nicht gewechselt werden: %1</translation>
    </message>
    <message>
        <source>Arm changed.</source>
        <translation>Roboterarm gewechselt.</translation>
    </message>
    <message>
        <source>Runs are not recorded: %1</source>
        <translation>Durchläufe werden nicht aufgezeichnet: %1</translation>
    </message>
    <message>
        <source>3-D view layers</source>
        <translation>Ebenen der 3D-Ansicht</translation>
    </message>
    <message>
        <source>Save &amp;picture of the 3-D view…</source>
        <translation>B&amp;ild der 3D-Ansicht speichern…</translation>
    </message>
    <message>
        <source>Sessions…</source>
        <translation>Sitzungen…</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <source>&amp;Plots</source>
        <translation>&amp;Diagramme</translation>
    </message>
    <message>
        <source>This run is not recorded: %1</source>
        <translation>Dieser Durchlauf wird nicht aufgezeichnet: %1</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Wiedergabe</translation>
    </message>
    <message>
        <source>A session cannot be replayed while washing. Stop first.</source>
        <translation>Während des Waschens kann keine Sitzung wiedergegeben werden. Stoppen Sie zuerst das Waschen.</translation>
    </message>
    <message>
        <source>Open &amp;example</source>
        <translation>&amp;Beispiel öffnen</translation>
    </message>
    <message>
        <source>No example routines were found in %1</source>
        <translation>In %1 wurden keine Beispielabläufe gefunden</translation>
    </message>
    <message>
        <source>Open example</source>
        <translation>Beispiel öffnen</translation>
    </message>
    <message>
        <source>Opened the example “%1”; Save routine as… keeps your own copy.</source>
        <translation>Beispiel „%1“ geöffnet; „Ablauf speichern unter…“ bewahrt Ihre eigene Kopie auf.</translation>
    </message>
    <message>
        <source>routine.bathroutine</source>
        <translation>ablauf.bathroutine</translation>
    </message>
    <message>
        <source>Stopped: the screen did not respond for a moment, so Stop could not have been pressed. Press Start to continue.</source>
        <translation>Gestoppt: Der Bildschirm hat kurz nicht reagiert, Stopp hätte nicht gedrückt werden können. Drücken Sie Start, um fortzufahren.</translation>
    </message>
    <message>
        <source>The recording has ended. Nothing is moving.</source>
        <translation>Die Aufnahme ist zu Ende. Nichts bewegt sich.</translation>
    </message>
    <message>
        <source>Stopped by you. Nothing is moving.</source>
        <translation>Von Ihnen gestoppt. Nichts bewegt sich.</translation>
    </message>
    <message>
        <source>%L1 % of the path was washed.</source>
        <translation>%L1 % des Wegs wurden gewaschen.</translation>
    </message>
    <message>
        <source>%L1 % of the path was washed; %2.</source>
        <translation>%L1 % des Wegs wurden gewaschen; %2.</translation>
    </message>
    <message>
        <source>Press Start to begin again.</source>
        <translation>Drücken Sie Start, um neu zu beginnen.</translation>
    </message>
    <message>
        <source>Washing — %L1 % of the path washed so far.</source>
        <translation>Waschen — bisher %L1 % des Wegs gewaschen.</translation>
    </message>
    <message>
        <source>The recording has ended: the arm was stopped.</source>
        <translation>Die Aufnahme ist zu Ende: Der Arm wurde gestoppt.</translation>
    </message>
    <message>
        <source>The recording has ended. Play it again or choose another camera in the Devices menu.</source>
        <translation>Die Aufnahme ist zu Ende. Spielen Sie sie erneut ab oder wählen Sie im Menü Geräte eine andere Kamera.</translation>
    </message>
    <message>
        <source>Play the recording again</source>
        <translation>Aufnahme erneut abspielen</translation>
    </message>
    <message>
        <source>Loop the recording</source>
        <translation>Aufnahme in Schleife abspielen</translation>
    </message>
    <message>
        <source>Publish the plan to ROS 2</source>
        <translation>Den Plan an ROS 2 veröffentlichen</translation>
    </message>
    <message>
        <source>ROS 2</source>
        <translation>ROS 2</translation>
    </message>
    <message>
        <source>The plan cannot be published to ROS 2: %1</source>
        <translation>Der Plan kann nicht an ROS 2 veröffentlicht werden: %1</translation>
    </message>
    <message>
        <source>The arm is holding still and goes on by itself. Press STOP to end the wash.</source>
        <translation>Der Arm hält still und macht von selbst weiter. Drücken Sie STOPP, um das Waschen zu beenden.</translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation>Schritt %1: %2</translation>
    </message>
    <message>
        <source>add step</source>
        <translation>Schritt hinzufügen</translation>
    </message>
    <message>
        <source>duplicate step</source>
        <translation>Schritt duplizieren</translation>
    </message>
    <message>
        <source>remove step</source>
        <translation>Schritt entfernen</translation>
    </message>
    <message>
        <source>move step earlier</source>
        <translation>Schritt nach vorn</translation>
    </message>
    <message>
        <source>move step later</source>
        <translation>Schritt nach hinten</translation>
    </message>
    <message>
        <source> · done, %L1 % washed</source>
        <translation> · fertig, %L1 % gewaschen</translation>
    </message>
    <message>
        <source> · moving here</source>
        <translation> · Arm unterwegs hierher</translation>
    </message>
    <message>
        <source> · washing, %L1 %</source>
        <translation> · wird gewaschen, %L1 %</translation>
    </message>
    <message>
        <source>Step %1 of %2 done. Moving to step %3, away from the skin…</source>
        <translation>Schritt %1 von %2 fertig. Der Arm fährt mit Abstand zur Haut zu Schritt %3…</translation>
    </message>
    <message>
        <source>Step %1 of %2: moving to the start of the path…</source>
        <translation>Schritt %1 von %2: zum Anfang des Wegs…</translation>
    </message>
    <message>
        <source>Washing step %1 of %2 — %L3 % of its path washed so far.</source>
        <translation>Schritt %1 von %2 wird gewaschen — bisher %L3 % seines Wegs gewaschen.</translation>
    </message>
    <message>
        <source>Step %1 of %2 · %3</source>
        <translation>Schritt %1 von %2 · %3</translation>
    </message>
</context>
<context>
    <name>bath::PathCanvas</name>
    <message>
        <source>Washing path</source>
        <translation>Waschbahn</translation>
    </message>
    <message>
        <source>Draw the washing motion with your finger or the mouse</source>
        <translation>Zeichnen Sie die Waschbewegung mit dem Finger oder der Maus</translation>
    </message>
    <message>
        <source>Press on the sensitive area and drag to its size</source>
        <translation>Drücken Sie auf die empfindliche Stelle und ziehen Sie bis zu ihrer Größe</translation>
    </message>
</context>
<context>
    <name>bath::PlotsPanel</name>
    <message>
        <source>Back to live</source>
        <translation>Zurück zur Live-Anzeige</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>Rollen</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>Nicken</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>Gieren</translation>
    </message>
    <message>
        <source>%1 truth</source>
        <translation>%1 (Ground Truth)</translation>
    </message>
    <message>
        <source>%1 executed</source>
        <translation>%1 (ausgeführt)</translation>
    </message>
    <message>
        <source>distance</source>
        <translation>Abstand</translation>
    </message>
    <message>
        <source>Engine timing</source>
        <translation>Zeitverhalten der Verarbeitung</translation>
    </message>
    <message>
        <source>cycle</source>
        <translation>Zyklus</translation>
    </message>
    <message>
        <source>frame-to-pose</source>
        <translation>Bild bis Pose</translation>
    </message>
    <message>
        <source>This session was recorded by an older version that did not keep the engine timing.</source>
        <translation>Diese Sitzung wurde von einer älteren Version aufgezeichnet, die die Zeitmessung der Steuerung nicht gespeichert hat.</translation>
    </message>
    <message>
        <source>Replay time</source>
        <translation>Wiedergabezeit</translation>
    </message>
    <message>
        <source>Live: the last %1 seconds</source>
        <translation>Live: die letzten %1 Sekunden</translation>
    </message>
    <message>
        <source>%1 s of %2 s</source>
        <translation>%1 s von %2 s</translation>
    </message>
    <message>
        <source>Tool orientation</source>
        <translation>Werkzeugausrichtung</translation>
    </message>
    <message>
        <source>Solid: reference. Dashed: ground truth. Dotted: executed.</source>
        <translation>Durchgezogen: Sollwert. Gestrichelt: Ground Truth. Gepunktet: ausgeführt.</translation>
    </message>
    <message>
        <source>Tool–skin distance</source>
        <translation>Abstand Werkzeug–Haut</translation>
    </message>
</context>
<context>
    <name>bath::RoutinePanel</name>
    <message>
        <source>Waves</source>
        <translation>Wellen</translation>
    </message>
    <message>
        <source>Rows</source>
        <translation>Reihen</translation>
    </message>
    <message>
        <source>Spiral</source>
        <translation>Spirale</translation>
    </message>
    <message>
        <source>Circles</source>
        <translation>Kreise</translation>
    </message>
    <message>
        <source>Up and down</source>
        <translation>Auf und ab</translation>
    </message>
    <message>
        <source>Side to side</source>
        <translation>Hin und her</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Rücken</translation>
    </message>
    <message>
        <source>Left upper arm</source>
        <translation>Linker Oberarm</translation>
    </message>
    <message>
        <source>Right upper arm</source>
        <translation>Rechter Oberarm</translation>
    </message>
    <message>
        <source>Left lower leg</source>
        <translation>Linker Unterschenkel</translation>
    </message>
    <message>
        <source>Right lower leg</source>
        <translation>Rechter Unterschenkel</translation>
    </message>
    <message>
        <source>Own area</source>
        <translation>Eigener Bereich</translation>
    </message>
    <message>
        <source>1  Body region</source>
        <translation>1  Körperbereich</translation>
    </message>
    <message>
        <source>To adjust, drag a box on the depth image.</source>
        <translation>Zum Anpassen ziehen Sie einen Rahmen im Tiefenbild.</translation>
    </message>
    <message>
        <source>choose body region</source>
        <translation>Körperbereich wählen</translation>
    </message>
    <message>
        <source>2  Washing path</source>
        <translation>2  Waschbahn</translation>
    </message>
    <message>
        <source>My own</source>
        <translation>Eigene</translation>
    </message>
    <message>
        <source>My own (draw it first)</source>
        <translation>Eigene (zuerst zeichnen)</translation>
    </message>
    <message>
        <source>choose washing path</source>
        <translation>Waschbahn wählen</translation>
    </message>
    <message>
        <source>Draw my own</source>
        <translation>Selbst zeichnen</translation>
    </message>
    <message>
        <source>Sensitive area</source>
        <translation>Empfindliche Stelle</translation>
    </message>
    <message>
        <source>Mark an injured or sensitive area to keep away from (hold Shift for an oval)</source>
        <translation>Markieren Sie eine verletzte oder empfindliche Stelle, die ausgespart wird (Umschalttaste halten für ein Oval)</translation>
    </message>
    <message>
        <source>Remove areas</source>
        <translation>Stellen entfernen</translation>
    </message>
    <message>
        <source>remove sensitive areas</source>
        <translation>empfindliche Stellen entfernen</translation>
    </message>
    <message>
        <source>add sensitive area</source>
        <translation>empfindliche Stelle hinzufügen</translation>
    </message>
    <message>
        <source>3  Speed</source>
        <translation>3  Geschwindigkeit</translation>
    </message>
    <message>
        <source>Speed on the body</source>
        <translation>Geschwindigkeit auf dem Körper</translation>
    </message>
    <message>
        <source>Repeat</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>Number of times</source>
        <translation>Anzahl der Wiederholungen</translation>
    </message>
    <message>
        <source>times</source>
        <translation>Mal</translation>
    </message>
    <message>
        <source>change speed</source>
        <translation>Geschwindigkeit ändern</translation>
    </message>
    <message>
        <source>change repetitions</source>
        <translation>Wiederholungen ändern</translation>
    </message>
    <message>
        <source>Chosen: %1</source>
        <translation>Gewählt: %1</translation>
    </message>
    <message>
        <source>%1 cm/s</source>
        <translation>%1 cm/s</translation>
    </message>
    <message>
        <source>Time needed: shown once the body region is found</source>
        <translation>Benötigte Zeit: wird angezeigt, sobald der Körperbereich gefunden ist</translation>
    </message>
    <message>
        <source>Time needed: about %1 min %2 s</source>
        <translation>Benötigte Zeit: etwa %1 min %2 s</translation>
    </message>
    <message>
        <source>Washing steps</source>
        <translation>Waschschritte</translation>
    </message>
    <message>
        <source>Washing steps, in order</source>
        <translation>Waschschritte, der Reihe nach</translation>
    </message>
    <message>
        <source>Add step</source>
        <translation>Schritt hinzufügen</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Duplizieren</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Earlier</source>
        <translation>Früher</translation>
    </message>
    <message>
        <source>Wash this step earlier</source>
        <translation>Diesen Schritt früher waschen</translation>
    </message>
    <message>
        <source>Later</source>
        <translation>Später</translation>
    </message>
    <message>
        <source>Wash this step later</source>
        <translation>Diesen Schritt später waschen</translation>
    </message>
    <message>
        <source>Bands round</source>
        <translation>Bänder rundum</translation>
    </message>
    <message>
        <source>Helix</source>
        <translation>Wendel</translation>
    </message>
    <message>
        <source>%1. %2 — %3</source>
        <translation>%1. %2 — %3</translation>
    </message>
    <message>
        <source>Strokes along</source>
        <translation>Striche entlang</translation>
    </message>
</context>
<context>
    <name>bath::SessionBrowser</name>
    <message>
        <source>start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <source>halt</source>
        <translation>Halt</translation>
    </message>
    <message>
        <source>fault</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>note</source>
        <translation>Hinweis</translation>
    </message>
    <message>
        <source>Recorded sessions</source>
        <translation>Aufgezeichnete Sitzungen</translation>
    </message>
    <message>
        <source>Sessions in %1</source>
        <translation>Sitzungen in %1</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Beginn</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>Roboterarm</translation>
    </message>
    <message>
        <source>Routine</source>
        <translation>Ablauf</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Messwerte</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>Ereignisse</translation>
    </message>
    <message>
        <source>How it ended</source>
        <translation>Wie sie endete</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>Ereignis</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Grund</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Bericht</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Wiedergeben</translation>
    </message>
    <message>
        <source>Show the session in the plots and the 3-D view. The arm does not move.</source>
        <translation>Zeigt die Sitzung in den Diagrammen und in der 3D-Ansicht. Der Roboterarm bewegt sich nicht.</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Als CSV exportieren…</translation>
    </message>
    <message>
        <source>Export session as CSV</source>
        <translation>Sitzung als CSV exportieren</translation>
    </message>
    <message>
        <source>session-%1.csv</source>
        <translation>sitzung-%1.csv</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>Table I of the paper for this session, when it has ground truth</source>
        <translation>Tabelle I der Veröffentlichung für diese Sitzung, sofern sie eine Ground Truth hat</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>recording now</source>
        <translation>wird gerade aufgezeichnet</translation>
    </message>
    <message>
        <source>did not end (the program stopped)</source>
        <translation>nicht zu Ende (das Programm wurde beendet)</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>abgeschlossen</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>gestoppt</translation>
    </message>
    <message>
        <source>No sessions to show: %1</source>
        <translation>Keine Sitzungen anzuzeigen: %1</translation>
    </message>
    <message>
        <source>The sessions could not be read: %1</source>
        <translation>Die Sitzungen konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>No session has been recorded yet. Every run is recorded when it starts.</source>
        <translation>Es wurde noch keine Sitzung aufgezeichnet. Jeder Durchlauf wird ab seinem Start aufgezeichnet.</translation>
    </message>
    <message numerus="yes">
        <source>%n session(s).</source>
        <translation>
            <numerusform>%n Sitzung.</numerusform>
            <numerusform>%n Sitzungen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Choose a session first.</source>
        <translation>Wählen Sie zuerst eine Sitzung.</translation>
    </message>
    <message>
        <source>The CSV file was not written: %1</source>
        <translation>Die CSV-Datei wurde nicht geschrieben: %1</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n sample(s) of session %1 to %2.</source>
        <translation>
            <numerusform>%n Messwert von Sitzung %1 in %2 geschrieben.</numerusform>
            <numerusform>%n Messwerte von Sitzung %1 in %2 geschrieben.</numerusform>
        </translation>
    </message>
    <message>
        <source>The session could not be read: %1</source>
        <translation>Die Sitzung konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Table I of session %1 compares its reference poses with the ground truth.</source>
        <translation>Tabelle I von Sitzung %1 vergleicht ihre Referenzposen mit der Ground Truth.</translation>
    </message>
    <message>
        <source>Session %1 has no ground truth (a real camera, or no valid pose), so there is no Table I for it.</source>
        <translation>Sitzung %1 hat keine Ground Truth (echte Kamera oder keine gültige Pose), daher gibt es für sie keine Tabelle I.</translation>
    </message>
    <message>
        <source>Session %1 has no samples to replay.</source>
        <translation>Sitzung %1 hat keine Messwerte zum Wiedergeben.</translation>
    </message>
    <message>
        <source>Replaying session %1 in the plots and the 3-D view. The arm does not move.</source>
        <translation>Sitzung %1 wird in den Diagrammen und in der 3D-Ansicht wiedergegeben. Der Roboterarm bewegt sich nicht.</translation>
    </message>
    <message>
        <source>Replay of session %1</source>
        <translation>Wiedergabe von Sitzung %1</translation>
    </message>
</context>
<context>
    <name>bath::ViewLayersPanel</name>
    <message>
        <source>What the 3-D view shows</source>
        <translation>Was die 3D-Ansicht zeigt</translation>
    </message>
    <message>
        <source>Arrows: blue = surface normal, red = along the path, green = across it. The target is thick, the arm&apos;s own pose light.</source>
        <translation>Pfeile: blau = Flächennormale, rot = entlang der Waschbahn, grün = quer dazu. Das Ziel ist dick dargestellt, die eigene Pose des Roboterarms hell.</translation>
    </message>
    <message>
        <source>Arrows and trail</source>
        <translation>Pfeile und Spur</translation>
    </message>
    <message>
        <source> cm</source>
        <translation> cm</translation>
    </message>
    <message>
        <source>Arrow length</source>
        <translation>Pfeillänge</translation>
    </message>
    <message>
        <source> path poses</source>
        <translation> Posen der Waschbahn</translation>
    </message>
    <message>
        <source>1 draws a frame at every pose of the path; larger numbers draw fewer.</source>
        <translation>Bei 1 wird an jeder Pose der Waschbahn ein Achsenkreuz gezeichnet, bei größeren Zahlen weniger.</translation>
    </message>
    <message>
        <source>One frame per</source>
        <translation>Ein Achsenkreuz pro</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Trail length</source>
        <translation>Länge der Spur</translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
    <message>
        <source>Save picture of the 3-D view…</source>
        <translation>Bild der 3D-Ansicht speichern…</translation>
    </message>
    <message>
        <source>Saves what the 3-D view shows now as a PNG picture.</source>
        <translation>Speichert den aktuellen Inhalt der 3D-Ansicht als PNG-Bild.</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) along the path now</source>
        <translation>
            <numerusform>Derzeit %n Achsenkreuz entlang der Waschbahn</numerusform>
            <numerusform>Derzeit %n Achsenkreuze entlang der Waschbahn</numerusform>
        </translation>
    </message>
    <message>
        <source>Save picture of the 3-D view</source>
        <translation>Bild der 3D-Ansicht speichern</translation>
    </message>
    <message>
        <source>PNG pictures (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
</context>
<context>
    <name>bath::VtkGLWidget</name>
    <message>
        <source>The 3-D view needs OpenGL 3.2; this display offers %1.%2.</source>
        <translation>Die 3D-Ansicht benötigt OpenGL 3.2; diese Anzeige bietet %1.%2.</translation>
    </message>
</context>
</TS>
