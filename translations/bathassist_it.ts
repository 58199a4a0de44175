<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="it_IT">
<context>
    <name>QObject</name>
    <message>
        <source>Plans washing paths on live depth data for an assistive bath robot.</source>
        <translation>Pianifica i percorsi di lavaggio per un robot di assistenza al bagno, usando le immagini di profondità in tempo reale.</translation>
    </message>
    <message>
        <source>Save a picture of the window to FILE after a few seconds, then quit.</source>
        <translation>Dopo alcuni secondi salva un&apos;immagine della finestra in FILE, poi chiude il programma.</translation>
    </message>
    <message>
        <source>Camera to open (default: sim:back).</source>
        <translation>Telecamera da aprire (predefinita: sim:back).</translation>
    </message>
    <message>
        <source>Arm to drive: sim or dds (default: sim).</source>
        <translation>Braccio robotico da comandare: sim o dds (predefinito: sim).</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Dispositivi</translation>
    </message>
    <message>
        <source>Not every device could be opened: %1</source>
        <translation>Non è stato possibile aprire tutti i dispositivi: %1</translation>
    </message>
    <message>
        <source>Open the routine FILE at start.</source>
        <translation>All&apos;avvio apre il file di routine FILE.</translation>
    </message>
    <message>
        <source>Start the routine as soon as the camera, the arm and the body area are ready (as pressing Start).</source>
        <translation>Avvia la routine appena telecamera, braccio robotico e zona del corpo sono pronti (come premere Avvia).</translation>
    </message>
    <message>
        <source>Open the browser of recorded sessions (File ▸ Sessions…) at start.</source>
        <translation>All&apos;avvio apre l&apos;elenco delle sessioni registrate (File ▸ Sessioni…).</translation>
    </message>
    <message>
        <source>Open these docks and windows at start: plots, layers, sessions (comma-separated).</source>
        <translation>Apri questi pannelli e finestre all&apos;avvio: plots, layers, sessions (separati da virgole).</translation>
    </message>
    <message>
        <source>Use this language for this run only: en, el, de or it.</source>
        <translation>Usa questa lingua solo per questa esecuzione: en, el, de o it.</translation>
    </message>
</context>
<context>
    <name>bath</name>
    <message>
        <source>The area found is too small to wash. Drag a larger box around it.</source>
        <translation>La zona trovata è troppo piccola per il lavaggio. Trascina attorno un riquadro più grande.</translation>
    </message>
    <message>
        <source>The camera picture cannot be used right now.</source>
        <translation>L&apos;immagine della telecamera non si può usare in questo momento.</translation>
    </message>
    <message>
        <source>Nobody is in view of the camera in that area. Check the camera, or drag a box around the area.</source>
        <translation>In quella zona la telecamera non vede nessuno. Controlla la telecamera o trascina un riquadro attorno alla zona.</translation>
    </message>
    <message>
        <source>This is not a washing routine file (no schema version).</source>
        <translation>Questo non è un file di routine di lavaggio (manca la versione dello schema).</translation>
    </message>
    <message>
        <source>This routine was saved by a newer version of Bath assistant (format %1; this version reads up to %2). Please update the program to open it.</source>
        <translation>Questa routine è stata salvata con una versione più recente di Assistente per il bagno (formato %1; questa versione legge fino al formato %2). Aggiorna il programma per aprirla.</translation>
    </message>
    <message>
        <source>The drawn path has a point outside the square.</source>
        <translation>Il percorso disegnato ha un punto fuori dal quadrato.</translation>
    </message>
    <message>
        <source>The drawn path&apos;s timing is incomplete.</source>
        <translation>I tempi del percorso disegnato sono incompleti.</translation>
    </message>
    <message>
        <source>A sensitive area in the file is not inside the square.</source>
        <translation>Una zona sensibile nel file non è dentro il quadrato.</translation>
    </message>
    <message>
        <source>The speed in the file (%1 cm/s) is outside the safe range of %2 to %3 cm/s.</source>
        <translation>La velocità nel file (%1 cm/s) è fuori dall&apos;intervallo sicuro da %2 a %3 cm/s.</translation>
    </message>
    <message>
        <source>The number of repetitions in the file (%1) must be between 1 and %2.</source>
        <translation>Il numero di ripetizioni nel file (%1) deve essere tra 1 e %2.</translation>
    </message>
    <message>
        <source>The file names no washing path.</source>
        <translation>Il file non indica nessun percorso di lavaggio.</translation>
    </message>
    <message>
        <source>Could not save to %1: %2</source>
        <translation>Impossibile salvare in %1: %2</translation>
    </message>
    <message>
        <source>Could not open %1: %2</source>
        <translation>Impossibile aprire %1: %2</translation>
    </message>
    <message>
        <source>%1 is not a readable routine file (%2).</source>
        <translation>%1 non è un file di routine leggibile (%2).</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>The drawing is too short to learn a washing motion from.</source>
        <translation>Il disegno è troppo breve per ricavarne un movimento di lavaggio.</translation>
    </message>
    <message>
        <source>The drawing could not be learned: %1</source>
        <translation>Non è stato possibile imparare il disegno: %1</translation>
    </message>
    <message>
        <source>The drawing could not be used: %1</source>
        <translation>Non è stato possibile usare il disegno: %1</translation>
    </message>
    <message>
        <source>Draw your own path first, or choose one of the paths.</source>
        <translation>Disegna prima il tuo percorso oppure scegli uno dei percorsi.</translation>
    </message>
    <message>
        <source>Unknown washing path: %1</source>
        <translation>Percorso di lavaggio sconosciuto: %1</translation>
    </message>
    <message>
        <source>Two sensitive areas are too close together; remove one and draw them as one larger area.</source>
        <translation>Due zone sensibili sono troppo vicine: rimuovine una e disegnale come un&apos;unica zona più grande.</translation>
    </message>
    <message>
        <source>Drag a box around the area to wash on the depth image.</source>
        <translation>Trascina un riquadro attorno alla zona da lavare sull&apos;immagine di profondità.</translation>
    </message>
    <message>
        <source>Drag a box around the %1 on the depth image.</source>
        <translation>Trascina un riquadro attorno alla zona «%1» sull&apos;immagine di profondità.</translation>
    </message>
    <message>
        <source>That limb was not found: the camera sees no arm or leg apart from the body there (against the body, hidden or out of view). Hold the limb out from the body, or drag a box around it.</source>
        <translation>Arto non trovato: la telecamera non vede lì nessun braccio o gamba staccati dal corpo (appoggiati al corpo, nascosti o fuori dall&apos;immagine). Tenete l&apos;arto lontano dal corpo, oppure tracciate un riquadro intorno ad esso.</translation>
    </message>
    <message>
        <source>No back found: what the camera sees nearest is not shaped like a person&apos;s back (too wide, too small or flat). Seat the person with their back to the camera, or drag a box around the back.</source>
        <translation>Nessuna schiena trovata: ciò che la telecamera vede più vicino non ha la forma della schiena di una persona (troppo largo, troppo piccolo o piatto). Fate sedere la persona con la schiena rivolta alla telecamera, oppure tracciate un riquadro intorno alla schiena.</translation>
    </message>
    <message>
        <source>the upper part of %1</source>
        <translation>la parte alta (%1)</translation>
    </message>
    <message>
        <source>the lower part of %1</source>
        <translation>la parte bassa (%1)</translation>
    </message>
    <message>
        <source>the middle of %1</source>
        <translation>il centro (%1)</translation>
    </message>
    <message>
        <source>the %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>the area</source>
        <translation>zona</translation>
    </message>
    <message>
        <source>%L1 % skipped (the camera could not see %2)</source>
        <translation>%L1 % saltato (la telecamera non vedeva %2)</translation>
    </message>
    <message>
        <source>%L1 % gone round (the camera could not see %2)</source>
        <translation>%L1 % aggirato (la telecamera non vedeva %2)</translation>
    </message>
    <message>
        <source>%L1 % gone round the sensitive areas</source>
        <translation>%L1 % intorno alle zone sensibili</translation>
    </message>
    <message>
        <source>%L1 % washed</source>
        <translation>%L1 % lavato</translation>
    </message>
    <message>
        <source>%L1 % washed · %L2 % left out</source>
        <translation>%L1 % lavato · %L2 % tralasciato</translation>
    </message>
    <message>
        <source>Finished: %L1 % of the path washed. The arm is holding still.</source>
        <translation>Finito: lavato il %L1 % del percorso. Il braccio resta fermo.</translation>
    </message>
    <message>
        <source>Finished: %L1 % of the path washed; %2. The arm is holding still.</source>
        <translation>Finito: lavato il %L1 % del percorso; %2. Il braccio resta fermo.</translation>
    </message>
    <message>
        <source>The file has no washing steps, or more than %1.</source>
        <translation>Il file non contiene passi di lavaggio, o ne contiene più di %1.</translation>
    </message>
    <message>
        <source>The distance from the skin between steps must be more than 0 and at most 1 m.</source>
        <translation>La distanza dalla pelle tra i passi deve essere maggiore di 0 e al massimo 1 m.</translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation>Passo %1: %2</translation>
    </message>
    <message>
        <source>not a washing step.</source>
        <translation>non è un passo di lavaggio.</translation>
    </message>
    <message>
        <source>The washing path&apos;s setting &quot;%1&quot; is not a number.</source>
        <translation>L&apos;impostazione &quot;%1&quot; del percorso di lavaggio non è un numero.</translation>
    </message>
    <message>
        <source>The washing path&apos;s settings do not fit it: %1</source>
        <translation>Le impostazioni non si adattano al percorso di lavaggio: %1</translation>
    </message>
</context>
<context>
    <name>bath::CloudView</name>
    <message>
        <source>The 3-D view is not available here: this session has no display with OpenGL.</source>
        <translation>La vista 3D non è disponibile qui: questa sessione non ha uno schermo con OpenGL.</translation>
    </message>
    <message>
        <source>The 3-D view is not available: OpenGL could not be started on this display.</source>
        <translation>La vista 3D non è disponibile: non è stato possibile avviare OpenGL su questo schermo.</translation>
    </message>
    <message>
        <source>The 3-D view needs OpenGL 3.2; this display offers %1.%2.</source>
        <translation>La vista 3D richiede OpenGL 3.2; questo schermo offre %1.%2.</translation>
    </message>
    <message>
        <source>Camera points</source>
        <translation>Punti della telecamera</translation>
    </message>
    <message>
        <source>Box around the body region</source>
        <translation>Riquadro attorno alla zona del corpo</translation>
    </message>
    <message>
        <source>Washing path</source>
        <translation>Percorso di lavaggio</translation>
    </message>
    <message>
        <source>Pose arrows along the path</source>
        <translation>Frecce di posa lungo il percorso</translation>
    </message>
    <message>
        <source>Current target</source>
        <translation>Obiettivo attuale</translation>
    </message>
    <message>
        <source>Arm&apos;s pose now</source>
        <translation>Posa attuale del braccio</translation>
    </message>
    <message>
        <source>Arm&apos;s trail</source>
        <translation>Scia del braccio</translation>
    </message>
    <message>
        <source>Camera&apos;s field of view</source>
        <translation>Campo visivo della telecamera</translation>
    </message>
    <message>
        <source>Legend in the view</source>
        <translation>Legenda nella vista</translation>
    </message>
    <message>
        <source>Blue arrow: surface normal</source>
        <translation>Freccia blu: normale alla superficie</translation>
    </message>
    <message>
        <source>Red arrow: tangent along the path</source>
        <translation>Freccia rossa: tangente lungo il percorso</translation>
    </message>
    <message>
        <source>Green arrow: second tangent</source>
        <translation>Freccia verde: seconda tangente</translation>
    </message>
    <message>
        <source>Thin arrows: poses along the path</source>
        <translation>Frecce sottili: pose lungo il percorso</translation>
    </message>
    <message>
        <source>Light arrows: the arm&apos;s pose now</source>
        <translation>Frecce chiare: posa attuale del braccio</translation>
    </message>
    <message>
        <source>Violet line: where the arm has been</source>
        <translation>Linea viola: dove è passato il braccio</translation>
    </message>
    <message>
        <source>Cyan line: the path (red: cannot be reached)</source>
        <translation>Linea ciano: il percorso (in rosso: non raggiungibile)</translation>
    </message>
    <message>
        <source>White box: the body region</source>
        <translation>Riquadro bianco: la zona del corpo</translation>
    </message>
    <message>
        <source>Grey lines: what the camera sees</source>
        <translation>Linee grigie: ciò che vede la telecamera</translation>
    </message>
    <message>
        <source>The 3-D view has not been drawn yet, so there is no picture to save.</source>
        <translation>La vista 3D non è ancora stata disegnata, quindi non c&apos;è nessuna immagine da salvare.</translation>
    </message>
    <message>
        <source>The picture could not be saved to %1. Choose another folder.</source>
        <translation>Impossibile salvare l&apos;immagine in %1. Scegli un&apos;altra cartella.</translation>
    </message>
    <message>
        <source>Thick arrows: the tool now, at its distance from the skin</source>
        <translation>Frecce spesse: lo strumento ora, alla sua distanza dalla pelle</translation>
    </message>
    <message>
        <source>Yellow cross: where the sponge touches</source>
        <translation>Croce gialla: dove la spugna tocca la pelle</translation>
    </message>
</context>
<context>
    <name>bath::DepthImageView</name>
    <message>
        <source>Depth image</source>
        <translation>Immagine di profondità</translation>
    </message>
    <message>
        <source>Waiting for the camera…</source>
        <translation>In attesa della telecamera…</translation>
    </message>
    <message>
        <source>Drag a box around the body area to wash</source>
        <translation>Trascina un riquadro attorno alla zona del corpo da lavare</translation>
    </message>
</context>
<context>
    <name>bath::DeviceNames</name>
    <message>
        <source>simulated box, standing still</source>
        <translation>scatola simulata, ferma</translation>
    </message>
    <message>
        <source>simulated box, turning</source>
        <translation>scatola simulata, in rotazione</translation>
    </message>
    <message>
        <source>simulated seated person, back to the camera</source>
        <translation>persona seduta simulata, di spalle alla telecamera</translation>
    </message>
    <message>
        <source>simulated person from %1</source>
        <translation>persona simulata da %1</translation>
    </message>
    <message>
        <source>recorded sequence %1</source>
        <translation>sequenza registrata %1</translation>
    </message>
    <message>
        <source>point cloud file %1</source>
        <translation>file di nuvola di punti %1</translation>
    </message>
    <message>
        <source>Simulated box, standing still (paper experiment 1)</source>
        <translation>Scatola simulata, ferma (esperimento 1 dell&apos;articolo)</translation>
    </message>
    <message>
        <source>Simulated box, turning ±15° (paper experiment 2)</source>
        <translation>Scatola simulata, ruota di ±15° (esperimento 2 dell&apos;articolo)</translation>
    </message>
    <message>
        <source>Simulated seated person, back to the camera (paper experiment 3)</source>
        <translation>Persona seduta simulata, di spalle alla telecamera (esperimento 3 dell&apos;articolo)</translation>
    </message>
    <message>
        <source>Live camera (Kinect v1, Xtion, Orbbec)</source>
        <translation>Telecamera dal vivo (Kinect v1, Xtion, Orbbec)</translation>
    </message>
    <message>
        <source>simulated arm</source>
        <translation>braccio simulato</translation>
    </message>
    <message>
        <source>ROS 2 robot (DDS)</source>
        <translation>Robot ROS 2 (DDS)</translation>
    </message>
</context>
<context>
    <name>bath::Examples</name>
    <message>
        <source>Back with waves</source>
        <translation>Schiena con onde</translation>
    </message>
    <message>
        <source>Back with a sensitive area</source>
        <translation>Schiena con una zona sensibile</translation>
    </message>
</context>
<context>
    <name>bath::Language</name>
    <message>
        <source>System language</source>
        <translation>Lingua del sistema</translation>
    </message>
</context>
<context>
    <name>bath::LivePreview</name>
    <message>
        <source>Choose a washing path.</source>
        <translation>Scegli un percorso di lavaggio.</translation>
    </message>
    <message>
        <source>Found the %1: %2 points, %3–%4 m from the camera.</source>
        <translation>Trovata la zona «%1»: %2 punti, a %3–%4 m dalla telecamera.</translation>
    </message>
    <message>
        <source>%1 of %2 points of the path cannot be reached safely (shown red).</source>
        <translation>%1 dei %2 punti del percorso non si possono raggiungere in sicurezza (in rosso).</translation>
    </message>
</context>
<context>
    <name>bath::MainWindow</name>
    <message>
        <source>3-D view of the camera</source>
        <translation>Vista 3D della telecamera</translation>
    </message>
    <message>
        <source>Ready. Nothing is moving.</source>
        <translation>Pronto. Nulla si muove.</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>STOP</translation>
    </message>
    <message>
        <source>Stop the arm</source>
        <translation>Ferma il braccio robotico</translation>
    </message>
    <message>
        <source>Stops the arm at once (Space or Esc)</source>
        <translation>Ferma subito il braccio robotico (Spazio o Esc)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Visualizza</translation>
    </message>
    <message>
        <source>&amp;Reset 3-D view</source>
        <translation>&amp;Reimposta vista 3D</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Aiuto</translation>
    </message>
    <message>
        <source>&amp;About</source>
        <translation>&amp;Informazioni</translation>
    </message>
    <message>
        <source>About Bath assistant</source>
        <translation>Informazioni su Assistente per il bagno</translation>
    </message>
    <message>
        <source>Bath assistant %1
Plans washing paths on live depth data for an assistive bath robot.</source>
        <translation>Assistente per il bagno %1
Pianifica i percorsi di lavaggio per un robot di assistenza al bagno, usando le immagini di profondità in tempo reale.</translation>
    </message>
    <message>
        <source>Camera: %1 · %2 frames/s</source>
        <translation>Telecamera: %1 · %2 fotogrammi/s</translation>
    </message>
    <message>
        <source>Camera: %1 · paused</source>
        <translation>Telecamera: %1 · in pausa</translation>
    </message>
    <message>
        <source>Camera: %1 · recording ended</source>
        <translation>Telecamera: %1 · registrazione finita</translation>
    </message>
    <message>
        <source>Camera problem: %1</source>
        <translation>Problema con la telecamera: %1</translation>
    </message>
    <message>
        <source>Camera: %1 · stopped</source>
        <translation>Telecamera: %1 · ferma</translation>
    </message>
    <message>
        <source>%p% washed</source>
        <translation>Lavato il %p%</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Avvia</translation>
    </message>
    <message>
        <source>Start washing</source>
        <translation>Avvia il lavaggio</translation>
    </message>
    <message>
        <source>&amp;New routine</source>
        <translation>&amp;Nuova routine</translation>
    </message>
    <message>
        <source>&amp;Open routine…</source>
        <translation>&amp;Apri routine…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Routine &amp;recenti</translation>
    </message>
    <message>
        <source>&amp;Save routine</source>
        <translation>&amp;Salva routine</translation>
    </message>
    <message>
        <source>Save routine &amp;as…</source>
        <translation>Salva routine &amp;come…</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Modifica</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annulla</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Ripeti</translation>
    </message>
    <message>
        <source>&amp;Devices</source>
        <translation>&amp;Dispositivi</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Lingua</translation>
    </message>
    <message>
        <source>Draw my own</source>
        <translation>Disegna il mio</translation>
    </message>
    <message>
        <source>draw own path</source>
        <translation>disegno del proprio percorso</translation>
    </message>
    <message>
        <source>New routine</source>
        <translation>Nuova routine</translation>
    </message>
    <message>
        <source>%1[*] — Bath assistant</source>
        <translation>%1[*] — Assistente per il bagno</translation>
    </message>
    <message>
        <source>Open routine</source>
        <translation>Apri routine</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Aperto %1</translation>
    </message>
    <message>
        <source>Washing routines (*.bathroutine *.json)</source>
        <translation>Routine di lavaggio (*.bathroutine *.json)</translation>
    </message>
    <message>
        <source>Save routine</source>
        <translation>Salva routine</translation>
    </message>
    <message>
        <source>Your routine is still open and nothing was lost.</source>
        <translation>La tua routine è ancora aperta e non è andato perso nulla.</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Salvato %1</translation>
    </message>
    <message>
        <source>Washing routines (*.bathroutine)</source>
        <translation>Routine di lavaggio (*.bathroutine)</translation>
    </message>
    <message>
        <source>Unsaved routine</source>
        <translation>Routine non salvata</translation>
    </message>
    <message>
        <source>The routine has changes that are not saved. Save them?</source>
        <translation>La routine ha modifiche non salvate. Vuoi salvarle?</translation>
    </message>
    <message>
        <source>Stopped by you. Nothing is moving. Press Start to begin again.</source>
        <translation>Fermato da te. Nulla si muove. Premi Avvia per ricominciare.</translation>
    </message>
    <message>
        <source>Stopped: the arm is not connected. Check the arm, then press Start.</source>
        <translation>Fermato: il braccio robotico non è collegato. Controlla il braccio, poi premi Avvia.</translation>
    </message>
    <message>
        <source>Holding still: the camera picture stopped coming. It continues when the camera is back.</source>
        <translation>Braccio fermo: l&apos;immagine della telecamera non arriva più. Riprende quando la telecamera torna.</translation>
    </message>
    <message>
        <source>Holding still: the computer was too slow for a moment. It continues by itself.</source>
        <translation>Braccio fermo: il computer è stato troppo lento per un momento. Riprende da solo.</translation>
    </message>
    <message>
        <source>Holding still: the camera lost sight of the body area. It continues when it is seen again.</source>
        <translation>Braccio fermo: la telecamera non vede più la zona del corpo. Riprende quando la vede di nuovo.</translation>
    </message>
    <message>
        <source>Holding still: the body surface could not be followed safely here.</source>
        <translation>Braccio fermo: qui non è stato possibile seguire in sicurezza la superficie del corpo.</translation>
    </message>
    <message>
        <source>Holding still: the next point is outside the arm&apos;s safe working area.</source>
        <translation>Braccio fermo: il punto successivo è fuori dall&apos;area di lavoro sicura del braccio.</translation>
    </message>
    <message>
        <source>Waiting a moment before continuing…</source>
        <translation>Un momento di attesa prima di continuare…</translation>
    </message>
    <message>
        <source>Holding still.</source>
        <translation>Il braccio resta fermo.</translation>
    </message>
    <message>
        <source>The arm controller is busy; press Start again in a moment.</source>
        <translation>Il controllo del braccio è occupato: premi di nuovo Avvia tra un momento.</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Avvio in corso…</translation>
    </message>
    <message>
        <source>Arm not connected — open Devices to connect it.</source>
        <translation>Braccio robotico non collegato — apri Dispositivi per collegarlo.</translation>
    </message>
    <message>
        <source>Arm not connected — check the arm or open Devices.</source>
        <translation>Braccio robotico non collegato — controlla il braccio o apri Dispositivi.</translation>
    </message>
    <message>
        <source>Ready. Press Start to begin washing.</source>
        <translation>Pronto. Premi Avvia per iniziare il lavaggio.</translation>
    </message>
    <message>
        <source>Moving to the start of the path…</source>
        <translation>Spostamento all&apos;inizio del percorso…</translation>
    </message>
    <message>
        <source>Stopping…</source>
        <translation>Arresto in corso…</translation>
    </message>
    <message>
        <source>Paused. Press Start to continue.</source>
        <translation>In pausa. Premi Avvia per continuare.</translation>
    </message>
    <message>
        <source>Arm: not connected</source>
        <translation>Braccio robotico: non collegato</translation>
    </message>
    <message>
        <source>Arm: %1 · not connected</source>
        <translation>Braccio robotico: %1 · non collegato</translation>
    </message>
    <message>
        <source>Arm: %1 · moving</source>
        <translation>Braccio robotico: %1 · in movimento</translation>
    </message>
    <message>
        <source>Arm: %1 · still</source>
        <translation>Braccio robotico: %1 · fermo</translation>
    </message>
    <message>
        <source>Connect the arm first (Devices menu).</source>
        <translation>Collega prima il braccio robotico (menu Dispositivi).</translation>
    </message>
    <message>
        <source>Waiting for the arm to connect.</source>
        <translation>In attesa del collegamento del braccio robotico.</translation>
    </message>
    <message>
        <source>Washing is under way.</source>
        <translation>Lavaggio in corso.</translation>
    </message>
    <message>
        <source>The body area is not found yet.</source>
        <translation>La zona del corpo non è ancora stata trovata.</translation>
    </message>
    <message>
        <source>Start washing with this routine</source>
        <translation>Avvia il lavaggio con questa routine</translation>
    </message>
    <message>
        <source>No camera — open Devices to choose one</source>
        <translation>Nessuna telecamera — apri Dispositivi per sceglierne una</translation>
    </message>
    <message>
        <source>adjust body region</source>
        <translation>regolazione della zona del corpo</translation>
    </message>
    <message>
        <source>&amp;Camera</source>
        <translation>&amp;Telecamera</translation>
    </message>
    <message>
        <source>Open a recorded sequence…</source>
        <translation>Apri una registrazione…</translation>
    </message>
    <message>
        <source>Recorded sequence</source>
        <translation>Registrazione</translation>
    </message>
    <message>
        <source>Open a point cloud file…</source>
        <translation>Apri un file di nuvola di punti…</translation>
    </message>
    <message>
        <source>Point cloud</source>
        <translation>Nuvola di punti</translation>
    </message>
    <message>
        <source>Point clouds (*.pcd)</source>
        <translation>Nuvole di punti (*.pcd)</translation>
    </message>
    <message>
        <source>&amp;Arm</source>
        <translation>&amp;Braccio robotico</translation>
    </message>
    <message>
        <source>Simulated arm</source>
        <translation>Braccio simulato</translation>
    </message>
    <message>
        <source>ROS 2 robot (DDS, this computer only)</source>
        <translation>Robot ROS 2 (DDS, solo su questo computer)</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Telecamera</translation>
    </message>
    <message>
        <source>The camera could not be changed: %1</source>
        <translation>Non è stato possibile cambiare telecamera: %1</translation>
    </message>
    <message>
        <source>Camera changed.</source>
        <translation>Telecamera cambiata.</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>Braccio robotico</translation>
    </message>
    <message>
        <source>The arm could not be changed: %1</source>
        <translation>Non è stato possibile cambiare braccio robotico: %1</translation>
    </message>
    <message>
        <source>Arm changed.</source>
        <translation>Braccio robotico cambiato.</translation>
    </message>
    <message>
        <source>Runs are not recorded: %1</source>
        <translation>Le esecuzioni non vengono registrate: %1</translation>
    </message>
    <message>
        <source>3-D view layers</source>
        <translation>Livelli della vista 3D</translation>
    </message>
    <message>
        <source>Save &amp;picture of the 3-D view…</source>
        <translation>Salva &amp;immagine della vista 3D…</translation>
    </message>
    <message>
        <source>Sessions…</source>
        <translation>Sessioni…</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Grafici</translation>
    </message>
    <message>
        <source>&amp;Plots</source>
        <translation>&amp;Grafici</translation>
    </message>
    <message>
        <source>This run is not recorded: %1</source>
        <translation>Questa esecuzione non viene registrata: %1</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Riproduzione</translation>
    </message>
    <message>
        <source>A session cannot be replayed while washing. Stop first.</source>
        <translation>Non si può riprodurre una sessione durante il lavaggio. Prima ferma il lavaggio.</translation>
    </message>
    <message>
        <source>Open &amp;example</source>
        <translation>Apri &amp;esempio</translation>
    </message>
    <message>
        <source>No example routines were found in %1</source>
        <translation>Nessuna routine di esempio trovata in %1</translation>
    </message>
    <message>
        <source>Open example</source>
        <translation>Apri esempio</translation>
    </message>
    <message>
        <source>Opened the example “%1”; Save routine as… keeps your own copy.</source>
        <translation>Aperto l’esempio «%1»; «Salva routine come…» conserva la tua copia.</translation>
    </message>
    <message>
        <source>routine.bathroutine</source>
        <translation>routine.bathroutine</translation>
    </message>
    <message>
        <source>Stopped: the screen did not respond for a moment, so Stop could not have been pressed. Press Start to continue.</source>
        <translation>Fermato: lo schermo non ha risposto per un momento, quindi Stop non si sarebbe potuto premere. Premere Avvia per continuare.</translation>
    </message>
    <message>
        <source>The recording has ended. Nothing is moving.</source>
        <translation>La registrazione è finita. Nulla si muove.</translation>
    </message>
    <message>
        <source>Stopped by you. Nothing is moving.</source>
        <translation>Fermato da lei. Nulla si muove.</translation>
    </message>
    <message>
        <source>%L1 % of the path was washed.</source>
        <translation>È stato lavato il %L1 % del percorso.</translation>
    </message>
    <message>
        <source>%L1 % of the path was washed; %2.</source>
        <translation>È stato lavato il %L1 % del percorso; %2.</translation>
    </message>
    <message>
        <source>Press Start to begin again.</source>
        <translation>Premere Avvia per ricominciare.</translation>
    </message>
    <message>
        <source>Washing — %L1 % of the path washed so far.</source>
        <translation>Lavaggio — finora lavato il %L1 % del percorso.</translation>
    </message>
    <message>
        <source>The recording has ended: the arm was stopped.</source>
        <translation>La registrazione è finita: il braccio è stato fermato.</translation>
    </message>
    <message>
        <source>The recording has ended. Play it again or choose another camera in the Devices menu.</source>
        <translation>La registrazione è finita. Riproducetela di nuovo o scegliete un&apos;altra telecamera nel menu Dispositivi.</translation>
    </message>
    <message>
        <source>Play the recording again</source>
        <translation>Riproduci di nuovo la registrazione</translation>
    </message>
    <message>
        <source>Loop the recording</source>
        <translation>Riproduci la registrazione in ciclo</translation>
    </message>
    <message>
        <source>Publish the plan to ROS 2</source>
        <translation>Pubblica il piano su ROS 2</translation>
    </message>
    <message>
        <source>ROS 2</source>
        <translation>ROS 2</translation>
    </message>
    <message>
        <source>The plan cannot be published to ROS 2: %1</source>
        <translation>Il piano non può essere pubblicato su ROS 2: %1</translation>
    </message>
    <message>
        <source>The arm is holding still and goes on by itself. Press STOP to end the wash.</source>
        <translation>Il braccio resta fermo e riprende da solo. Premete STOP per terminare il lavaggio.</translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation>Passo %1: %2</translation>
    </message>
    <message>
        <source>add step</source>
        <translation>aggiungi passo</translation>
    </message>
    <message>
        <source>duplicate step</source>
        <translation>duplica passo</translation>
    </message>
    <message>
        <source>remove step</source>
        <translation>rimuovi passo</translation>
    </message>
    <message>
        <source>move step earlier</source>
        <translation>sposta il passo prima</translation>
    </message>
    <message>
        <source>move step later</source>
        <translation>sposta il passo dopo</translation>
    </message>
    <message>
        <source> · done, %L1 % washed</source>
        <translation> · fatto, %L1 % lavato</translation>
    </message>
    <message>
        <source> · moving here</source>
        <translation> · il braccio si sposta qui</translation>
    </message>
    <message>
        <source> · washing, %L1 %</source>
        <translation> · lavaggio in corso, %L1 %</translation>
    </message>
    <message>
        <source>Step %1 of %2 done. Moving to step %3, away from the skin…</source>
        <translation>Passo %1 di %2 fatto. Spostamento al passo %3, lontano dalla pelle…</translation>
    </message>
    <message>
        <source>Step %1 of %2: moving to the start of the path…</source>
        <translation>Passo %1 di %2: spostamento all&apos;inizio del percorso…</translation>
    </message>
    <message>
        <source>Washing step %1 of %2 — %L3 % of its path washed so far.</source>
        <translation>Lavaggio del passo %1 di %2 — finora lavato il %L3 % del suo percorso.</translation>
    </message>
    <message>
        <source>Step %1 of %2 · %3</source>
        <translation>Passo %1 di %2 · %3</translation>
    </message>
</context>
<context>
    <name>bath::PathCanvas</name>
    <message>
        <source>Washing path</source>
        <translation>Percorso di lavaggio</translation>
    </message>
    <message>
        <source>Draw the washing motion with your finger or the mouse</source>
        <translation>Disegna il movimento di lavaggio con il dito o con il mouse</translation>
    </message>
    <message>
        <source>Press on the sensitive area and drag to its size</source>
        <translation>Premi sulla zona sensibile e trascina fino alla sua grandezza</translation>
    </message>
</context>
<context>
    <name>bath::PlotsPanel</name>
    <message>
        <source>Back to live</source>
        <translation>Torna al tempo reale</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>rollio</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>beccheggio</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>imbardata</translation>
    </message>
    <message>
        <source>%1 truth</source>
        <translation>%1 (valore vero)</translation>
    </message>
    <message>
        <source>%1 executed</source>
        <translation>%1 (valore eseguito)</translation>
    </message>
    <message>
        <source>distance</source>
        <translation>distanza</translation>
    </message>
    <message>
        <source>Engine timing</source>
        <translation>Tempi di elaborazione</translation>
    </message>
    <message>
        <source>cycle</source>
        <translation>ciclo</translation>
    </message>
    <message>
        <source>frame-to-pose</source>
        <translation>da fotogramma a posa</translation>
    </message>
    <message>
        <source>This session was recorded by an older version that did not keep the engine timing.</source>
        <translation>Questa sessione è stata registrata da una versione precedente che non conservava i tempi del controllo.</translation>
    </message>
    <message>
        <source>Replay time</source>
        <translation>Tempo di riproduzione</translation>
    </message>
    <message>
        <source>Live: the last %1 seconds</source>
        <translation>In tempo reale: ultimi %1 secondi</translation>
    </message>
    <message>
        <source>%1 s of %2 s</source>
        <translation>%1 s di %2 s</translation>
    </message>
    <message>
        <source>Tool orientation</source>
        <translation>Orientamento dello strumento</translation>
    </message>
    <message>
        <source>Solid: reference. Dashed: ground truth. Dotted: executed.</source>
        <translation>Continua: riferimento. Tratteggiata: valore vero. Punteggiata: valore eseguito.</translation>
    </message>
    <message>
        <source>Tool–skin distance</source>
        <translation>Distanza strumento–pelle</translation>
    </message>
</context>
<context>
    <name>bath::RoutinePanel</name>
    <message>
        <source>Waves</source>
        <translation>Onde</translation>
    </message>
    <message>
        <source>Rows</source>
        <translation>Righe</translation>
    </message>
    <message>
        <source>Spiral</source>
        <translation>Spirale</translation>
    </message>
    <message>
        <source>Circles</source>
        <translation>Cerchi</translation>
    </message>
    <message>
        <source>Up and down</source>
        <translation>Su e giù</translation>
    </message>
    <message>
        <source>Side to side</source>
        <translation>Da un lato all&apos;altro</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Schiena</translation>
    </message>
    <message>
        <source>Left upper arm</source>
        <translation>Braccio sinistro</translation>
    </message>
    <message>
        <source>Right upper arm</source>
        <translation>Braccio destro</translation>
    </message>
    <message>
        <source>Left lower leg</source>
        <translation>Gamba sinistra</translation>
    </message>
    <message>
        <source>Right lower leg</source>
        <translation>Gamba destra</translation>
    </message>
    <message>
        <source>Own area</source>
        <translation>Zona a scelta</translation>
    </message>
    <message>
        <source>1  Body region</source>
        <translation>1  Zona del corpo</translation>
    </message>
    <message>
        <source>To adjust, drag a box on the depth image.</source>
        <translation>Per regolarla, trascina un riquadro sull&apos;immagine di profondità.</translation>
    </message>
    <message>
        <source>choose body region</source>
        <translation>scelta della zona del corpo</translation>
    </message>
    <message>
        <source>2  Washing path</source>
        <translation>2  Percorso di lavaggio</translation>
    </message>
    <message>
        <source>My own</source>
        <translation>Il mio</translation>
    </message>
    <message>
        <source>My own (draw it first)</source>
        <translation>Il mio (prima disegnalo)</translation>
    </message>
    <message>
        <source>choose washing path</source>
        <translation>scelta del percorso di lavaggio</translation>
    </message>
    <message>
        <source>Draw my own</source>
        <translation>Disegna il mio</translation>
    </message>
    <message>
        <source>Sensitive area</source>
        <translation>Zona sensibile</translation>
    </message>
    <message>
        <source>Mark an injured or sensitive area to keep away from (hold Shift for an oval)</source>
        <translation>Segna una zona ferita o sensibile da evitare (tieni premuto Maiusc per un ovale)</translation>
    </message>
    <message>
        <source>Remove areas</source>
        <translation>Rimuovi zone</translation>
    </message>
    <message>
        <source>remove sensitive areas</source>
        <translation>rimozione delle zone sensibili</translation>
    </message>
    <message>
        <source>add sensitive area</source>
        <translation>aggiunta di una zona sensibile</translation>
    </message>
    <message>
        <source>3  Speed</source>
        <translation>3  Velocità</translation>
    </message>
    <message>
        <source>Speed on the body</source>
        <translation>Velocità sul corpo</translation>
    </message>
    <message>
        <source>Repeat</source>
        <translation>Ripeti</translation>
    </message>
    <message>
        <source>Number of times</source>
        <translation>Numero di volte</translation>
    </message>
    <message>
        <source>times</source>
        <translation>volte</translation>
    </message>
    <message>
        <source>change speed</source>
        <translation>modifica della velocità</translation>
    </message>
    <message>
        <source>change repetitions</source>
        <translation>modifica delle ripetizioni</translation>
    </message>
    <message>
        <source>Chosen: %1</source>
        <translation>Scelto: %1</translation>
    </message>
    <message>
        <source>%1 cm/s</source>
        <translation>%1 cm/s</translation>
    </message>
    <message>
        <source>Time needed: shown once the body region is found</source>
        <translation>Tempo necessario: appare quando la zona del corpo viene trovata</translation>
    </message>
    <message>
        <source>Time needed: about %1 min %2 s</source>
        <translation>Tempo necessario: circa %1 min %2 s</translation>
    </message>
    <message>
        <source>Washing steps</source>
        <translation>Passi di lavaggio</translation>
    </message>
    <message>
        <source>Washing steps, in order</source>
        <translation>Passi di lavaggio, in ordine</translation>
    </message>
    <message>
        <source>Add step</source>
        <translation>Aggiungi passo</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Duplica</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Rimuovi</translation>
    </message>
    <message>
        <source>Earlier</source>
        <translation>Prima</translation>
    </message>
    <message>
        <source>Wash this step earlier</source>
        <translation>Lava questo passo prima</translation>
    </message>
    <message>
        <source>Later</source>
        <translation>Dopo</translation>
    </message>
    <message>
        <source>Wash this step later</source>
        <translation>Lava questo passo dopo</translation>
    </message>
    <message>
        <source>Bands round</source>
        <translation>Fasce intorno</translation>
    </message>
    <message>
        <source>Helix</source>
        <translation>Elica</translation>
    </message>
    <message>
        <source>%1. %2 — %3</source>
        <translation>%1. %2 — %3</translation>
    </message>
    <message>
        <source>Strokes along</source>
        <translation>Passate per il lungo</translation>
    </message>
</context>
<context>
    <name>bath::SessionBrowser</name>
    <message>
        <source>start</source>
        <translation>avvio</translation>
    </message>
    <message>
        <source>stop</source>
        <translation>arresto</translation>
    </message>
    <message>
        <source>halt</source>
        <translation>fermo</translation>
    </message>
    <message>
        <source>fault</source>
        <translation>errore</translation>
    </message>
    <message>
        <source>note</source>
        <translation>nota</translation>
    </message>
    <message>
        <source>Recorded sessions</source>
        <translation>Sessioni registrate</translation>
    </message>
    <message>
        <source>Sessions in %1</source>
        <translation>Sessioni in %1</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sessione</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Inizio</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Durata</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Telecamera</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>Braccio robotico</translation>
    </message>
    <message>
        <source>Routine</source>
        <translation>Routine</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Campioni</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>Eventi</translation>
    </message>
    <message>
        <source>How it ended</source>
        <translation>Come è finita</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Tempo (s)</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>Evento</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Motivo</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Rapporto</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Aggiorna</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Riproduci</translation>
    </message>
    <message>
        <source>Show the session in the plots and the 3-D view. The arm does not move.</source>
        <translation>Mostra la sessione nei grafici e nella vista 3D. Il braccio non si muove.</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Esporta CSV…</translation>
    </message>
    <message>
        <source>Export session as CSV</source>
        <translation>Esporta la sessione come CSV</translation>
    </message>
    <message>
        <source>session-%1.csv</source>
        <translation>sessione-%1.csv</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>File CSV (*.csv)</translation>
    </message>
    <message>
        <source>Table I of the paper for this session, when it has ground truth</source>
        <translation>Tabella I dell&apos;articolo per questa sessione, quando ha valori veri</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Chiudi</translation>
    </message>
    <message>
        <source>recording now</source>
        <translation>registrazione in corso</translation>
    </message>
    <message>
        <source>did not end (the program stopped)</source>
        <translation>non finita (il programma si è chiuso)</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>completata</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>interrotta</translation>
    </message>
    <message>
        <source>No sessions to show: %1</source>
        <translation>Nessuna sessione da mostrare: %1</translation>
    </message>
    <message>
        <source>The sessions could not be read: %1</source>
        <translation>Impossibile leggere le sessioni: %1</translation>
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
        <translation>Non è stata ancora registrata nessuna sessione. Ogni esecuzione viene registrata dal momento in cui parte.</translation>
    </message>
    <message numerus="yes">
        <source>%n session(s).</source>
        <translation>
            <numerusform>%n sessione.</numerusform>
            <numerusform>%n sessioni.</numerusform>
        </translation>
    </message>
    <message>
        <source>Choose a session first.</source>
        <translation>Scegli prima una sessione.</translation>
    </message>
    <message>
        <source>The CSV file was not written: %1</source>
        <translation>Il file CSV non è stato scritto: %1</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n sample(s) of session %1 to %2.</source>
        <translation>
            <numerusform>Scritto %n campione della sessione %1 in %2.</numerusform>
            <numerusform>Scritti %n campioni della sessione %1 in %2.</numerusform>
        </translation>
    </message>
    <message>
        <source>The session could not be read: %1</source>
        <translation>Impossibile leggere la sessione: %1</translation>
    </message>
    <message>
        <source>Table I of session %1 compares its reference poses with the ground truth.</source>
        <translation>La Tabella I della sessione %1 confronta le sue pose di riferimento con i valori veri.</translation>
    </message>
    <message>
        <source>Session %1 has no ground truth (a real camera, or no valid pose), so there is no Table I for it.</source>
        <translation>La sessione %1 non ha valori veri (una telecamera reale o nessuna posa valida), quindi non ha una Tabella I.</translation>
    </message>
    <message>
        <source>Session %1 has no samples to replay.</source>
        <translation>La sessione %1 non ha campioni da riprodurre.</translation>
    </message>
    <message>
        <source>Replaying session %1 in the plots and the 3-D view. The arm does not move.</source>
        <translation>Riproduzione della sessione %1 nei grafici e nella vista 3D. Il braccio non si muove.</translation>
    </message>
    <message>
        <source>Replay of session %1</source>
        <translation>Riproduzione della sessione %1</translation>
    </message>
</context>
<context>
    <name>bath::ViewLayersPanel</name>
    <message>
        <source>What the 3-D view shows</source>
        <translation>Cosa mostra la vista 3D</translation>
    </message>
    <message>
        <source>Arrows: blue = surface normal, red = along the path, green = across it. The target is thick, the arm&apos;s own pose light.</source>
        <translation>Frecce: blu = normale alla superficie, rosso = lungo il percorso, verde = di traverso. L&apos;obiettivo ha frecce spesse, la posa del braccio frecce chiare.</translation>
    </message>
    <message>
        <source>Arrows and trail</source>
        <translation>Frecce e scia</translation>
    </message>
    <message>
        <source> cm</source>
        <translation> cm</translation>
    </message>
    <message>
        <source>Arrow length</source>
        <translation>Lunghezza delle frecce</translation>
    </message>
    <message>
        <source> path poses</source>
        <translation> pose del percorso</translation>
    </message>
    <message>
        <source>1 draws a frame at every pose of the path; larger numbers draw fewer.</source>
        <translation>Con 1 si disegna una terna in ogni posa del percorso; con numeri più grandi se ne disegnano meno.</translation>
    </message>
    <message>
        <source>One frame per</source>
        <translation>Una terna ogni</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Trail length</source>
        <translation>Lunghezza della scia</translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation>Reimposta vista</translation>
    </message>
    <message>
        <source>Save picture of the 3-D view…</source>
        <translation>Salva immagine della vista 3D…</translation>
    </message>
    <message>
        <source>Saves what the 3-D view shows now as a PNG picture.</source>
        <translation>Salva ciò che la vista 3D mostra ora come immagine PNG.</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) along the path now</source>
        <translation>
            <numerusform>Adesso c&apos;è %n terna lungo il percorso</numerusform>
            <numerusform>Adesso ci sono %n terne lungo il percorso</numerusform>
        </translation>
    </message>
    <message>
        <source>Save picture of the 3-D view</source>
        <translation>Salva immagine della vista 3D</translation>
    </message>
    <message>
        <source>PNG pictures (*.png)</source>
        <translation>Immagini PNG (*.png)</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Salvato %1</translation>
    </message>
</context>
<context>
    <name>bath::VtkGLWidget</name>
    <message>
        <source>The 3-D view needs OpenGL 3.2; this display offers %1.%2.</source>
        <translation>La vista 3D richiede OpenGL 3.2; questo schermo offre %1.%2.</translation>
    </message>
</context>
</TS>
