<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="el_GR">
<context>
    <name>QObject</name>
    <message>
        <source>Plans washing paths on live depth data for an assistive bath robot.</source>
        <translation>Σχεδιάζει διαδρομές πλυσίματος για ένα ρομπότ υποβοήθησης στο μπάνιο, με βάση ζωντανές εικόνες βάθους της κάμερας.</translation>
    </message>
    <message>
        <source>Save a picture of the window to FILE after a few seconds, then quit.</source>
        <translation>Αποθηκεύει μια εικόνα του παραθύρου στο FILE μετά από λίγα δευτερόλεπτα και κλείνει.</translation>
    </message>
    <message>
        <source>Camera to open (default: sim:back).</source>
        <translation>Κάμερα που θα ανοίξει (προεπιλογή: sim:back).</translation>
    </message>
    <message>
        <source>Arm to drive: sim or dds (default: sim).</source>
        <translation>Βραχίονας που θα οδηγηθεί: sim ή dds (προεπιλογή: sim).</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Συσκευές</translation>
    </message>
    <message>
        <source>Not every device could be opened: %1</source>
        <translation>Δεν ήταν δυνατό να ανοίξουν όλες οι συσκευές: %1</translation>
    </message>
    <message>
        <source>Open the routine FILE at start.</source>
        <translation>Ανοίγει το αρχείο ρουτίνας FILE κατά την εκκίνηση.</translation>
    </message>
    <message>
        <source>Start the routine as soon as the camera, the arm and the body area are ready (as pressing Start).</source>
        <translation>Ξεκινά τη ρουτίνα μόλις είναι έτοιμα η κάμερα, ο βραχίονας και η περιοχή του σώματος (όπως όταν πατάτε Έναρξη).</translation>
    </message>
    <message>
        <source>Open the browser of recorded sessions (File ▸ Sessions…) at start.</source>
        <translation>Ανοίγει κατά την εκκίνηση τον κατάλογο των καταγεγραμμένων συνεδριών (Αρχείο ▸ Συνεδρίες…).</translation>
    </message>
    <message>
        <source>Open these docks and windows at start: plots, layers, sessions (comma-separated).</source>
        <translation>Άνοιγμα αυτών των πλαισίων και παραθύρων στην εκκίνηση: plots, layers, sessions (χωρισμένα με κόμμα).</translation>
    </message>
    <message>
        <source>Use this language for this run only: en, el, de or it.</source>
        <translation>Χρήση αυτής της γλώσσας μόνο για αυτή την εκτέλεση: en, el, de ή it.</translation>
    </message>
</context>
<context>
    <name>bath</name>
    <message>
        <source>The area found is too small to wash. Drag a larger box around it.</source>
        <translation>Η περιοχή που βρέθηκε είναι πολύ μικρή για πλύσιμο. Σύρετε ένα μεγαλύτερο πλαίσιο γύρω της.</translation>
    </message>
    <message>
        <source>The camera picture cannot be used right now.</source>
        <translation>Η εικόνα της κάμερας δεν μπορεί να χρησιμοποιηθεί αυτή τη στιγμή.</translation>
    </message>
    <message>
        <source>Nobody is in view of the camera in that area. Check the camera, or drag a box around the area.</source>
        <translation>Η κάμερα δεν βλέπει κανέναν σε αυτή την περιοχή. Ελέγξτε την κάμερα ή σύρετε ένα πλαίσιο γύρω από την περιοχή.</translation>
    </message>
    <message>
        <source>This is not a washing routine file (no schema version).</source>
        <translation>Αυτό δεν είναι αρχείο ρουτίνας πλυσίματος (λείπει η έκδοση σχήματος).</translation>
    </message>
    <message>
        <source>This routine was saved by a newer version of Bath assistant (format %1; this version reads up to %2). Please update the program to open it.</source>
        <translation>Αυτή η ρουτίνα αποθηκεύτηκε από νεότερη έκδοση του Βοηθού μπάνιου (μορφή %1, ενώ αυτή η έκδοση διαβάζει έως τη μορφή %2). Ενημερώστε το πρόγραμμα για να την ανοίξετε.</translation>
    </message>
    <message>
        <source>The drawn path has a point outside the square.</source>
        <translation>Η σχεδιασμένη διαδρομή έχει ένα σημείο έξω από το τετράγωνο.</translation>
    </message>
    <message>
        <source>The drawn path&apos;s timing is incomplete.</source>
        <translation>Ο χρονισμός της σχεδιασμένης διαδρομής είναι ελλιπής.</translation>
    </message>
    <message>
        <source>A sensitive area in the file is not inside the square.</source>
        <translation>Μια ευαίσθητη περιοχή στο αρχείο δεν βρίσκεται μέσα στο τετράγωνο.</translation>
    </message>
    <message>
        <source>The speed in the file (%1 cm/s) is outside the safe range of %2 to %3 cm/s.</source>
        <translation>Η ταχύτητα στο αρχείο (%1 εκ./δ) είναι εκτός του ασφαλούς εύρους %2 έως %3 εκ./δ.</translation>
    </message>
    <message>
        <source>The number of repetitions in the file (%1) must be between 1 and %2.</source>
        <translation>Ο αριθμός επαναλήψεων στο αρχείο (%1) πρέπει να είναι από 1 έως %2.</translation>
    </message>
    <message>
        <source>The file names no washing path.</source>
        <translation>Το αρχείο δεν ορίζει καμία διαδρομή πλυσίματος.</translation>
    </message>
    <message>
        <source>Could not save to %1: %2</source>
        <translation>Δεν ήταν δυνατή η αποθήκευση στο %1: %2</translation>
    </message>
    <message>
        <source>Could not open %1: %2</source>
        <translation>Δεν ήταν δυνατό το άνοιγμα του %1: %2</translation>
    </message>
    <message>
        <source>%1 is not a readable routine file (%2).</source>
        <translation>Το %1 δεν είναι αναγνώσιμο αρχείο ρουτίνας (%2).</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>The drawing is too short to learn a washing motion from.</source>
        <translation>Το σχέδιο είναι πολύ σύντομο για να προκύψει από αυτό μια κίνηση πλυσίματος.</translation>
    </message>
    <message>
        <source>The drawing could not be learned: %1</source>
        <translation>Δεν ήταν δυνατή η εκμάθηση του σχεδίου: %1</translation>
    </message>
    <message>
        <source>The drawing could not be used: %1</source>
        <translation>Δεν ήταν δυνατή η χρήση του σχεδίου: %1</translation>
    </message>
    <message>
        <source>Draw your own path first, or choose one of the paths.</source>
        <translation>Σχεδιάστε πρώτα τη δική σας διαδρομή ή επιλέξτε μία από τις διαδρομές.</translation>
    </message>
    <message>
        <source>Unknown washing path: %1</source>
        <translation>Άγνωστη διαδρομή πλυσίματος: %1</translation>
    </message>
    <message>
        <source>Two sensitive areas are too close together; remove one and draw them as one larger area.</source>
        <translation>Δύο ευαίσθητες περιοχές είναι πολύ κοντά η μία στην άλλη. Αφαιρέστε τη μία και σχεδιάστε τες ως μία μεγαλύτερη περιοχή.</translation>
    </message>
    <message>
        <source>Drag a box around the area to wash on the depth image.</source>
        <translation>Σύρετε ένα πλαίσιο στην εικόνα βάθους γύρω από την περιοχή που θα πλυθεί.</translation>
    </message>
    <message>
        <source>Drag a box around the %1 on the depth image.</source>
        <translation>Σύρετε ένα πλαίσιο στην εικόνα βάθους γύρω από την περιοχή «%1».</translation>
    </message>
    <message>
        <source>That limb was not found: the camera sees no arm or leg apart from the body there (against the body, hidden or out of view). Hold the limb out from the body, or drag a box around it.</source>
        <translation>Το άκρο δεν βρέθηκε: η κάμερα δεν βλέπει εκεί χέρι ή πόδι χωριστά από το σώμα (ακουμπά στο σώμα, είναι κρυμμένο ή εκτός εικόνας). Κρατήστε το άκρο μακριά από το σώμα ή σύρετε ένα πλαίσιο γύρω του.</translation>
    </message>
    <message>
        <source>No back found: what the camera sees nearest is not shaped like a person&apos;s back (too wide, too small or flat). Seat the person with their back to the camera, or drag a box around the back.</source>
        <translation>Δεν βρέθηκε πλάτη: αυτό που βλέπει η κάμερα πιο κοντά δεν έχει το σχήμα ανθρώπινης πλάτης (πολύ φαρδύ, πολύ μικρό ή επίπεδο). Καθίστε το άτομο με την πλάτη προς την κάμερα ή σύρετε ένα πλαίσιο γύρω από την πλάτη.</translation>
    </message>
    <message>
        <source>the upper part of %1</source>
        <translation>το πάνω μέρος (%1)</translation>
    </message>
    <message>
        <source>the lower part of %1</source>
        <translation>το κάτω μέρος (%1)</translation>
    </message>
    <message>
        <source>the middle of %1</source>
        <translation>τη μέση (%1)</translation>
    </message>
    <message>
        <source>the %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>the area</source>
        <translation>περιοχή</translation>
    </message>
    <message>
        <source>%L1 % skipped (the camera could not see %2)</source>
        <translation>%L1 % παραλείφθηκε (η κάμερα δεν έβλεπε %2)</translation>
    </message>
    <message>
        <source>%L1 % gone round (the camera could not see %2)</source>
        <translation>%L1 % παρακάμφθηκε (η κάμερα δεν έβλεπε %2)</translation>
    </message>
    <message>
        <source>%L1 % gone round the sensitive areas</source>
        <translation>%L1 % γύρω από τα ευαίσθητα σημεία</translation>
    </message>
    <message>
        <source>%L1 % washed</source>
        <translation>%L1 % πλύθηκε</translation>
    </message>
    <message>
        <source>%L1 % washed · %L2 % left out</source>
        <translation>%L1 % πλύθηκε · %L2 % παραλείφθηκε</translation>
    </message>
    <message>
        <source>Finished: %L1 % of the path washed. The arm is holding still.</source>
        <translation>Τέλος: πλύθηκε το %L1 % της διαδρομής. Ο βραχίονας μένει ακίνητος.</translation>
    </message>
    <message>
        <source>Finished: %L1 % of the path washed; %2. The arm is holding still.</source>
        <translation>Τέλος: πλύθηκε το %L1 % της διαδρομής· %2. Ο βραχίονας μένει ακίνητος.</translation>
    </message>
    <message>
        <source>The file has no washing steps, or more than %1.</source>
        <translation>Το αρχείο δεν έχει βήματα πλυσίματος ή έχει περισσότερα από %1.</translation>
    </message>
    <message>
        <source>The distance from the skin between steps must be more than 0 and at most 1 m.</source>
        <translation>Η απόσταση από το δέρμα ανάμεσα στα βήματα πρέπει να είναι πάνω από 0 και το πολύ 1 m.</translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation>Βήμα %1: %2</translation>
    </message>
    <message>
        <source>not a washing step.</source>
        <translation>δεν είναι βήμα πλυσίματος.</translation>
    </message>
    <message>
        <source>The washing path&apos;s setting &quot;%1&quot; is not a number.</source>
        <translation>Η ρύθμιση &quot;%1&quot; της διαδρομής πλυσίματος δεν είναι αριθμός.</translation>
    </message>
    <message>
        <source>The washing path&apos;s settings do not fit it: %1</source>
        <translation>Οι ρυθμίσεις δεν ταιριάζουν στη διαδρομή πλυσίματος: %1</translation>
    </message>
</context>
<context>
    <name>bath::CloudView</name>
    <message>
        <source>The 3-D view is not available here: this session has no display with OpenGL.</source>
        <translation>Η προβολή 3D δεν είναι διαθέσιμη εδώ: αυτή η συνεδρία δεν έχει οθόνη με OpenGL.</translation>
    </message>
    <message>
        <source>The 3-D view is not available: OpenGL could not be started on this display.</source>
        <translation>Η προβολή 3D δεν είναι διαθέσιμη: δεν ήταν δυνατή η εκκίνηση του OpenGL σε αυτή την οθόνη.</translation>
    </message>
    <message>
        <source>The 3-D view needs OpenGL 3.2; this display offers %1.%2.</source>
        <translation>Η προβολή 3D χρειάζεται OpenGL 3.2, ενώ αυτή η οθόνη προσφέρει %1.%2.</translation>
    </message>
    <message>
        <source>Camera points</source>
        <translation>Σημεία της κάμερας</translation>
    </message>
    <message>
        <source>Box around the body region</source>
        <translation>Πλαίσιο γύρω από την περιοχή του σώματος</translation>
    </message>
    <message>
        <source>Washing path</source>
        <translation>Διαδρομή πλυσίματος</translation>
    </message>
    <message>
        <source>Pose arrows along the path</source>
        <translation>Βέλη στάσης κατά μήκος της διαδρομής</translation>
    </message>
    <message>
        <source>Current target</source>
        <translation>Τρέχων στόχος</translation>
    </message>
    <message>
        <source>Arm&apos;s pose now</source>
        <translation>Τρέχουσα στάση του βραχίονα</translation>
    </message>
    <message>
        <source>Arm&apos;s trail</source>
        <translation>Ίχνος του βραχίονα</translation>
    </message>
    <message>
        <source>Camera&apos;s field of view</source>
        <translation>Οπτικό πεδίο της κάμερας</translation>
    </message>
    <message>
        <source>Legend in the view</source>
        <translation>Υπόμνημα στην προβολή</translation>
    </message>
    <message>
        <source>Blue arrow: surface normal</source>
        <translation>Μπλε βέλος: κάθετο στην επιφάνεια</translation>
    </message>
    <message>
        <source>Red arrow: tangent along the path</source>
        <translation>Κόκκινο βέλος: εφαπτομένη κατά μήκος της διαδρομής</translation>
    </message>
    <message>
        <source>Green arrow: second tangent</source>
        <translation>Πράσινο βέλος: δεύτερη εφαπτομένη</translation>
    </message>
    <message>
        <source>Thin arrows: poses along the path</source>
        <translation>Λεπτά βέλη: στάσεις κατά μήκος της διαδρομής</translation>
    </message>
    <message>
        <source>Light arrows: the arm&apos;s pose now</source>
        <translation>Ανοιχτόχρωμα βέλη: τρέχουσα στάση του βραχίονα</translation>
    </message>
    <message>
        <source>Violet line: where the arm has been</source>
        <translation>Μωβ γραμμή: από πού πέρασε ο βραχίονας</translation>
    </message>
    <message>
        <source>Cyan line: the path (red: cannot be reached)</source>
        <translation>Γαλάζια γραμμή: η διαδρομή (με κόκκινο: δεν μπορεί να προσεγγιστεί)</translation>
    </message>
    <message>
        <source>White box: the body region</source>
        <translation>Λευκό πλαίσιο: η περιοχή του σώματος</translation>
    </message>
    <message>
        <source>Grey lines: what the camera sees</source>
        <translation>Γκρι γραμμές: τι βλέπει η κάμερα</translation>
    </message>
    <message>
        <source>The 3-D view has not been drawn yet, so there is no picture to save.</source>
        <translation>Η προβολή 3D δεν έχει σχεδιαστεί ακόμα, οπότε δεν υπάρχει εικόνα για αποθήκευση.</translation>
    </message>
    <message>
        <source>The picture could not be saved to %1. Choose another folder.</source>
        <translation>Δεν ήταν δυνατή η αποθήκευση της εικόνας στο %1. Επιλέξτε άλλο φάκελο.</translation>
    </message>
    <message>
        <source>Thick arrows: the tool now, at its distance from the skin</source>
        <translation>Παχιά βέλη: το εργαλείο τώρα, στην απόστασή του από το δέρμα</translation>
    </message>
    <message>
        <source>Yellow cross: where the sponge touches</source>
        <translation>Κίτρινος σταυρός: εκεί που αγγίζει το σφουγγάρι</translation>
    </message>
</context>
<context>
    <name>bath::DepthImageView</name>
    <message>
        <source>Depth image</source>
        <translation>Εικόνα βάθους</translation>
    </message>
    <message>
        <source>Waiting for the camera…</source>
        <translation>Αναμονή για την κάμερα…</translation>
    </message>
    <message>
        <source>Drag a box around the body area to wash</source>
        <translation>Σύρετε ένα πλαίσιο γύρω από την περιοχή του σώματος που θα πλυθεί</translation>
    </message>
</context>
<context>
    <name>bath::DeviceNames</name>
    <message>
        <source>simulated box, standing still</source>
        <translation>προσομοιωμένο κουτί, ακίνητο</translation>
    </message>
    <message>
        <source>simulated box, turning</source>
        <translation>προσομοιωμένο κουτί, σε περιστροφή</translation>
    </message>
    <message>
        <source>simulated seated person, back to the camera</source>
        <translation>προσομοιωμένο καθιστό άτομο, με την πλάτη στην κάμερα</translation>
    </message>
    <message>
        <source>simulated person from %1</source>
        <translation>προσομοιωμένο άτομο από %1</translation>
    </message>
    <message>
        <source>recorded sequence %1</source>
        <translation>καταγεγραμμένη ακολουθία %1</translation>
    </message>
    <message>
        <source>point cloud file %1</source>
        <translation>αρχείο νέφους σημείων %1</translation>
    </message>
    <message>
        <source>Simulated box, standing still (paper experiment 1)</source>
        <translation>Προσομοιωμένο κουτί, ακίνητο (πείραμα 1 της δημοσίευσης)</translation>
    </message>
    <message>
        <source>Simulated box, turning ±15° (paper experiment 2)</source>
        <translation>Προσομοιωμένο κουτί, περιστρέφεται ±15° (πείραμα 2 της δημοσίευσης)</translation>
    </message>
    <message>
        <source>Simulated seated person, back to the camera (paper experiment 3)</source>
        <translation>Προσομοιωμένο καθιστό άτομο, με την πλάτη στην κάμερα (πείραμα 3 της δημοσίευσης)</translation>
    </message>
    <message>
        <source>Live camera (Kinect v1, Xtion, Orbbec)</source>
        <translation>Ζωντανή κάμερα (Kinect v1, Xtion, Orbbec)</translation>
    </message>
    <message>
        <source>simulated arm</source>
        <translation>προσομοιωμένος βραχίονας</translation>
    </message>
    <message>
        <source>ROS 2 robot (DDS)</source>
        <translation>Ρομπότ ROS 2 (DDS)</translation>
    </message>
</context>
<context>
    <name>bath::Examples</name>
    <message>
        <source>Back with waves</source>
        <translation>Πλάτη με κύματα</translation>
    </message>
    <message>
        <source>Back with a sensitive area</source>
        <translation>Πλάτη με ευαίσθητη περιοχή</translation>
    </message>
</context>
<context>
    <name>bath::Language</name>
    <message>
        <source>System language</source>
        <translation>Γλώσσα συστήματος</translation>
    </message>
</context>
<context>
    <name>bath::LivePreview</name>
    <message>
        <source>Choose a washing path.</source>
        <translation>Επιλέξτε μια διαδρομή πλυσίματος.</translation>
    </message>
    <message>
        <source>Found the %1: %2 points, %3–%4 m from the camera.</source>
        <translation>Βρέθηκε η περιοχή «%1»: %2 σημεία, σε απόσταση %3–%4 μ από την κάμερα.</translation>
    </message>
    <message>
        <source>%1 of %2 points of the path cannot be reached safely (shown red).</source>
        <translation>%1 από τα %2 σημεία της διαδρομής δεν μπορούν να προσεγγιστούν με ασφάλεια (με κόκκινο).</translation>
    </message>
</context>
<context>
    <name>bath::MainWindow</name>
    <message>
        <source>3-D view of the camera</source>
        <translation>Προβολή 3D της κάμερας</translation>
    </message>
    <message>
        <source>Ready. Nothing is moving.</source>
        <translation>Έτοιμο. Τίποτα δεν κινείται.</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>ΣΤΟΠ</translation>
    </message>
    <message>
        <source>Stop the arm</source>
        <translation>Σταματήστε τον βραχίονα</translation>
    </message>
    <message>
        <source>Stops the arm at once (Space or Esc)</source>
        <translation>Σταματά αμέσως τον βραχίονα (Διάστημα ή Esc)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Αρχείο</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>Έ&amp;ξοδος</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Προβολή</translation>
    </message>
    <message>
        <source>&amp;Reset 3-D view</source>
        <translation>&amp;Επαναφορά προβολής 3D</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Βοήθεια</translation>
    </message>
    <message>
        <source>&amp;About</source>
        <translation>&amp;Σχετικά</translation>
    </message>
    <message>
        <source>About Bath assistant</source>
        <translation>Σχετικά με τον Βοηθό μπάνιου</translation>
    </message>
    <message>
        <source>Bath assistant %1
Plans washing paths on live depth data for an assistive bath robot.</source>
        <translation>Βοηθός μπάνιου %1
Σχεδιάζει διαδρομές πλυσίματος για ένα ρομπότ υποβοήθησης στο μπάνιο, με βάση ζωντανές εικόνες βάθους της κάμερας.</translation>
    </message>
    <message>
        <source>Camera: %1 · %2 frames/s</source>
        <translation>Κάμερα: %1 · %2 καρέ/δ</translation>
    </message>
    <message>
        <source>Camera: %1 · paused</source>
        <translation>Κάμερα: %1 · σε παύση</translation>
    </message>
    <message>
        <source>Camera: %1 · recording ended</source>
        <translation>Κάμερα: %1 · η εγγραφή τελείωσε</translation>
    </message>
    <message>
        <source>Camera problem: %1</source>
        <translation>Πρόβλημα με την κάμερα: %1</translation>
    </message>
    <message>
        <source>Camera: %1 · stopped</source>
        <translation>Κάμερα: %1 · σταματημένη</translation>
    </message>
    <message>
        <source>%p% washed</source>
        <translation>Πλύθηκε το %p%</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Έναρξη</translation>
    </message>
    <message>
        <source>Start washing</source>
        <translation>Έναρξη πλυσίματος</translation>
    </message>
    <message>
        <source>&amp;New routine</source>
        <translation>&amp;Νέα ρουτίνα</translation>
    </message>
    <message>
        <source>&amp;Open routine…</source>
        <translation>Άνοι&amp;γμα ρουτίνας…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Πρόσφατες ρουτίνες</translation>
    </message>
    <message>
        <source>&amp;Save routine</source>
        <translation>&amp;Αποθήκευση ρουτίνας</translation>
    </message>
    <message>
        <source>Save routine &amp;as…</source>
        <translation>Αποθήκευση ρουτίνας &amp;ως…</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Επεξεργασία</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Αναίρεση</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Επανάληψη</translation>
    </message>
    <message>
        <source>&amp;Devices</source>
        <translation>&amp;Συσκευές</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Γλώσσα</translation>
    </message>
    <message>
        <source>Draw my own</source>
        <translation>Σχεδίαση δικής μου</translation>
    </message>
    <message>
        <source>draw own path</source>
        <translation>σχεδίασης δικής σας διαδρομής</translation>
    </message>
    <message>
        <source>New routine</source>
        <translation>Νέα ρουτίνα</translation>
    </message>
    <message>
        <source>%1[*] — Bath assistant</source>
        <translation>%1[*] — Βοηθός μπάνιου</translation>
    </message>
    <message>
        <source>Open routine</source>
        <translation>Άνοιγμα ρουτίνας</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Άνοιξε το %1</translation>
    </message>
    <message>
        <source>Washing routines (*.bathroutine *.json)</source>
        <translation>Ρουτίνες πλυσίματος (*.bathroutine *.json)</translation>
    </message>
    <message>
        <source>Save routine</source>
        <translation>Αποθήκευση ρουτίνας</translation>
    </message>
    <message>
        <source>Your routine is still open and nothing was lost.</source>
        <translation>Η ρουτίνα σας είναι ακόμα ανοιχτή και δεν χάθηκε τίποτα.</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Αποθηκεύτηκε το %1</translation>
    </message>
    <message>
        <source>Washing routines (*.bathroutine)</source>
        <translation>Ρουτίνες πλυσίματος (*.bathroutine)</translation>
    </message>
    <message>
        <source>Unsaved routine</source>
        <translation>Μη αποθηκευμένη ρουτίνα</translation>
    </message>
    <message>
        <source>The routine has changes that are not saved. Save them?</source>
        <translation>Η ρουτίνα έχει αλλαγές που δεν έχουν αποθηκευτεί. Να αποθηκευτούν;</translation>
    </message>
    <message>
        <source>Stopped by you. Nothing is moving. Press Start to begin again.</source>
        <translation>Το σταματήσατε εσείς. Τίποτα δεν κινείται. Πατήστε Έναρξη για να ξεκινήσετε ξανά.</translation>
    </message>
    <message>
        <source>Stopped: the arm is not connected. Check the arm, then press Start.</source>
        <translation>Σταμάτησε: ο βραχίονας δεν είναι συνδεδεμένος. Ελέγξτε τον βραχίονα και μετά πατήστε Έναρξη.</translation>
    </message>
    <message>
        <source>Holding still: the camera picture stopped coming. It continues when the camera is back.</source>
        <translation>Ο βραχίονας μένει ακίνητος: η εικόνα της κάμερας σταμάτησε. Θα συνεχίσει μόλις επανέλθει η κάμερα.</translation>
    </message>
    <message>
        <source>Holding still: the computer was too slow for a moment. It continues by itself.</source>
        <translation>Ο βραχίονας μένει ακίνητος: ο υπολογιστής καθυστέρησε για λίγο. Θα συνεχίσει μόνος του.</translation>
    </message>
    <message>
        <source>Holding still: the camera lost sight of the body area. It continues when it is seen again.</source>
        <translation>Ο βραχίονας μένει ακίνητος: η κάμερα δεν βλέπει πια την περιοχή του σώματος. Θα συνεχίσει μόλις τη δει ξανά.</translation>
    </message>
    <message>
        <source>Holding still: the body surface could not be followed safely here.</source>
        <translation>Ο βραχίονας μένει ακίνητος: εδώ δεν μπόρεσε να ακολουθήσει με ασφάλεια την επιφάνεια του σώματος.</translation>
    </message>
    <message>
        <source>Holding still: the next point is outside the arm&apos;s safe working area.</source>
        <translation>Ο βραχίονας μένει ακίνητος: το επόμενο σημείο είναι έξω από την ασφαλή περιοχή εργασίας του.</translation>
    </message>
    <message>
        <source>Waiting a moment before continuing…</source>
        <translation>Μικρή αναμονή πριν συνεχίσει…</translation>
    </message>
    <message>
        <source>Holding still.</source>
        <translation>Ο βραχίονας μένει ακίνητος.</translation>
    </message>
    <message>
        <source>The arm controller is busy; press Start again in a moment.</source>
        <translation>Ο ελεγκτής του βραχίονα είναι απασχολημένος. Πατήστε ξανά Έναρξη σε λίγο.</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Εκκίνηση…</translation>
    </message>
    <message>
        <source>Arm not connected — open Devices to connect it.</source>
        <translation>Ο βραχίονας δεν είναι συνδεδεμένος — ανοίξτε τις Συσκευές για να τον συνδέσετε.</translation>
    </message>
    <message>
        <source>Arm not connected — check the arm or open Devices.</source>
        <translation>Ο βραχίονας δεν είναι συνδεδεμένος — ελέγξτε τον βραχίονα ή ανοίξτε τις Συσκευές.</translation>
    </message>
    <message>
        <source>Ready. Press Start to begin washing.</source>
        <translation>Έτοιμο. Πατήστε Έναρξη για να ξεκινήσει το πλύσιμο.</translation>
    </message>
    <message>
        <source>Moving to the start of the path…</source>
        <translation>Μετακίνηση στην αρχή της διαδρομής…</translation>
    </message>
    <message>
        <source>Stopping…</source>
        <translation>Σταματά…</translation>
    </message>
    <message>
        <source>Paused. Press Start to continue.</source>
        <translation>Σε παύση. Πατήστε Έναρξη για να συνεχίσετε.</translation>
    </message>
    <message>
        <source>Arm: not connected</source>
        <translation>Βραχίονας: μη συνδεδεμένος</translation>
    </message>
    <message>
        <source>Arm: %1 · not connected</source>
        <translation>Βραχίονας: %1 · μη συνδεδεμένος</translation>
    </message>
    <message>
        <source>Arm: %1 · moving</source>
        <translation>Βραχίονας: %1 · σε κίνηση</translation>
    </message>
    <message>
        <source>Arm: %1 · still</source>
        <translation>Βραχίονας: %1 · ακίνητος</translation>
    </message>
    <message>
        <source>Connect the arm first (Devices menu).</source>
        <translation>Συνδέστε πρώτα τον βραχίονα (μενού Συσκευές).</translation>
    </message>
    <message>
        <source>Waiting for the arm to connect.</source>
        <translation>Αναμονή για τη σύνδεση του βραχίονα.</translation>
    </message>
    <message>
        <source>Washing is under way.</source>
        <translation>Το πλύσιμο είναι σε εξέλιξη.</translation>
    </message>
    <message>
        <source>The body area is not found yet.</source>
        <translation>Η περιοχή του σώματος δεν έχει βρεθεί ακόμα.</translation>
    </message>
    <message>
        <source>Start washing with this routine</source>
        <translation>Έναρξη πλυσίματος με αυτή τη ρουτίνα</translation>
    </message>
    <message>
        <source>No camera — open Devices to choose one</source>
        <translation>Καμία κάμερα — ανοίξτε τις Συσκευές για να επιλέξετε μία</translation>
    </message>
    <message>
        <source>adjust body region</source>
        <translation>προσαρμογής περιοχής σώματος</translation>
    </message>
    <message>
        <source>&amp;Camera</source>
        <translation>&amp;Κάμερα</translation>
    </message>
    <message>
        <source>Open a recorded sequence…</source>
        <translation>Άνοιγμα εγγραφής…</translation>
    </message>
    <message>
        <source>Recorded sequence</source>
        <translation>Εγγραφή</translation>
    </message>
    <message>
        <source>Open a point cloud file…</source>
        <translation>Άνοιγμα αρχείου νέφους σημείων…</translation>
    </message>
    <message>
        <source>Point cloud</source>
        <translation>Νέφος σημείων</translation>
    </message>
    <message>
        <source>Point clouds (*.pcd)</source>
        <translation>Νέφη σημείων (*.pcd)</translation>
    </message>
    <message>
        <source>&amp;Arm</source>
        <translation>&amp;Βραχίονας</translation>
    </message>
    <message>
        <source>Simulated arm</source>
        <translation>Προσομοιωμένος βραχίονας</translation>
    </message>
    <message>
        <source>ROS 2 robot (DDS, this computer only)</source>
        <translation>Ρομπότ ROS 2 (DDS, μόνο σε αυτόν τον υπολογιστή)</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Κάμερα</translation>
    </message>
    <message>
        <source>The camera could not be changed: %1</source>
        <translation>Δεν ήταν δυνατή η αλλαγή κάμερας: %1</translation>
    </message>
    <message>
        <source>Camera changed.</source>
        <translation>Η κάμερα άλλαξε.</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>Βραχίονας</translation>
    </message>
    <message>
        <source>The arm could not be changed: %1</source>
        <translation>Δεν ήταν δυνατή η αλλαγή βραχίονα: %1</translation>
    </message>
    <message>
        <source>Arm changed.</source>
        <translation>Ο βραχίονας άλλαξε.</translation>
    </message>
    <message>
        <source>Runs are not recorded: %1</source>
        <translation>Οι εκτελέσεις δεν καταγράφονται: %1</translation>
    </message>
    <message>
        <source>3-D view layers</source>
        <translation>Επίπεδα προβολής 3D</translation>
    </message>
    <message>
        <source>Save &amp;picture of the 3-D view…</source>
        <translation>Αποθήκευση &amp;εικόνας προβολής 3D…</translation>
    </message>
    <message>
        <source>Sessions…</source>
        <translation>Συνεδρίες…</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Διαγράμματα</translation>
    </message>
    <message>
        <source>&amp;Plots</source>
        <translation>&amp;Διαγράμματα</translation>
    </message>
    <message>
        <source>This run is not recorded: %1</source>
        <translation>Αυτή η εκτέλεση δεν καταγράφεται: %1</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Αναπαραγωγή</translation>
    </message>
    <message>
        <source>A session cannot be replayed while washing. Stop first.</source>
        <translation>Δεν μπορεί να γίνει αναπαραγωγή συνεδρίας κατά τη διάρκεια του πλυσίματος. Σταματήστε πρώτα το πλύσιμο.</translation>
    </message>
    <message>
        <source>Open &amp;example</source>
        <translation>Άνοιγμα &amp;παραδείγματος</translation>
    </message>
    <message>
        <source>No example routines were found in %1</source>
        <translation>Δεν βρέθηκαν παραδείγματα ρουτινών στο %1</translation>
    </message>
    <message>
        <source>Open example</source>
        <translation>Άνοιγμα παραδείγματος</translation>
    </message>
    <message>
        <source>Opened the example “%1”; Save routine as… keeps your own copy.</source>
        <translation>Άνοιξε το παράδειγμα «%1»· η «Αποθήκευση ρουτίνας ως…» κρατά το δικό σας αντίγραφο.</translation>
    </message>
    <message>
        <source>routine.bathroutine</source>
        <translation>πρόγραμμα.bathroutine</translation>
    </message>
    <message>
        <source>Stopped: the screen did not respond for a moment, so Stop could not have been pressed. Press Start to continue.</source>
        <translation>Σταμάτησε: η οθόνη δεν αποκρίθηκε για λίγο, οπότε η Διακοπή δεν θα μπορούσε να πατηθεί. Πατήστε Έναρξη για να συνεχίσετε.</translation>
    </message>
    <message>
        <source>The recording has ended. Nothing is moving.</source>
        <translation>Η εγγραφή τελείωσε. Τίποτα δεν κινείται.</translation>
    </message>
    <message>
        <source>Stopped by you. Nothing is moving.</source>
        <translation>Σταματήσατε εσείς. Τίποτα δεν κινείται.</translation>
    </message>
    <message>
        <source>%L1 % of the path was washed.</source>
        <translation>Πλύθηκε το %L1 % της διαδρομής.</translation>
    </message>
    <message>
        <source>%L1 % of the path was washed; %2.</source>
        <translation>Πλύθηκε το %L1 % της διαδρομής· %2.</translation>
    </message>
    <message>
        <source>Press Start to begin again.</source>
        <translation>Πατήστε Έναρξη για να ξεκινήσετε ξανά.</translation>
    </message>
    <message>
        <source>Washing — %L1 % of the path washed so far.</source>
        <translation>Πλύσιμο — έχει πλυθεί το %L1 % της διαδρομής.</translation>
    </message>
    <message>
        <source>The recording has ended: the arm was stopped.</source>
        <translation>Η εγγραφή τελείωσε: ο βραχίονας σταμάτησε.</translation>
    </message>
    <message>
        <source>The recording has ended. Play it again or choose another camera in the Devices menu.</source>
        <translation>Η εγγραφή τελείωσε. Παίξτε την ξανά ή επιλέξτε άλλη κάμερα από το μενού Συσκευές.</translation>
    </message>
    <message>
        <source>Play the recording again</source>
        <translation>Αναπαραγωγή της εγγραφής ξανά</translation>
    </message>
    <message>
        <source>Loop the recording</source>
        <translation>Επανάληψη της εγγραφής</translation>
    </message>
    <message>
        <source>Publish the plan to ROS 2</source>
        <translation>Δημοσίευση του σχεδίου στο ROS 2</translation>
    </message>
    <message>
        <source>ROS 2</source>
        <translation>ROS 2</translation>
    </message>
    <message>
        <source>The plan cannot be published to ROS 2: %1</source>
        <translation>Το σχέδιο δεν μπορεί να δημοσιευτεί στο ROS 2: %1</translation>
    </message>
    <message>
        <source>The arm is holding still and goes on by itself. Press STOP to end the wash.</source>
        <translation>Ο βραχίονας μένει ακίνητος και συνεχίζει μόνος του. Πατήστε ΣΤΟΠ για να τελειώσει το πλύσιμο.</translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation>Βήμα %1: %2</translation>
    </message>
    <message>
        <source>add step</source>
        <translation>προσθήκη βήματος</translation>
    </message>
    <message>
        <source>duplicate step</source>
        <translation>αντιγραφή βήματος</translation>
    </message>
    <message>
        <source>remove step</source>
        <translation>αφαίρεση βήματος</translation>
    </message>
    <message>
        <source>move step earlier</source>
        <translation>μετακίνηση βήματος νωρίτερα</translation>
    </message>
    <message>
        <source>move step later</source>
        <translation>μετακίνηση βήματος αργότερα</translation>
    </message>
    <message>
        <source> · done, %L1 % washed</source>
        <translation> · ολοκληρώθηκε, πλύθηκε %L1 %</translation>
    </message>
    <message>
        <source> · moving here</source>
        <translation> · ο βραχίονας έρχεται εδώ</translation>
    </message>
    <message>
        <source> · washing, %L1 %</source>
        <translation> · πλύσιμο, %L1 %</translation>
    </message>
    <message>
        <source>Step %1 of %2 done. Moving to step %3, away from the skin…</source>
        <translation>Το βήμα %1 από %2 ολοκληρώθηκε. Μετακίνηση στο βήμα %3, μακριά από το δέρμα…</translation>
    </message>
    <message>
        <source>Step %1 of %2: moving to the start of the path…</source>
        <translation>Βήμα %1 από %2: μετακίνηση στην αρχή της διαδρομής…</translation>
    </message>
    <message>
        <source>Washing step %1 of %2 — %L3 % of its path washed so far.</source>
        <translation>Πλύσιμο βήματος %1 από %2 — έχει πλυθεί το %L3 % της διαδρομής του.</translation>
    </message>
    <message>
        <source>Step %1 of %2 · %3</source>
        <translation>Βήμα %1 από %2 · %3</translation>
    </message>
</context>
<context>
    <name>bath::PathCanvas</name>
    <message>
        <source>Washing path</source>
        <translation>Διαδρομή πλυσίματος</translation>
    </message>
    <message>
        <source>Draw the washing motion with your finger or the mouse</source>
        <translation>Σχεδιάστε την κίνηση πλυσίματος με το δάχτυλο ή με το ποντίκι</translation>
    </message>
    <message>
        <source>Press on the sensitive area and drag to its size</source>
        <translation>Πατήστε πάνω στην ευαίσθητη περιοχή και σύρετε μέχρι το μέγεθός της</translation>
    </message>
</context>
<context>
    <name>bath::PlotsPanel</name>
    <message>
        <source>Back to live</source>
        <translation>Επιστροφή στα ζωντανά δεδομένα</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>κύλιση</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>πρόνευση</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>εκτροπή</translation>
    </message>
    <message>
        <source>%1 truth</source>
        <translation>%1 (αληθινή)</translation>
    </message>
    <message>
        <source>%1 executed</source>
        <translation>%1 (εκτελεσμένη)</translation>
    </message>
    <message>
        <source>distance</source>
        <translation>απόσταση</translation>
    </message>
    <message>
        <source>Engine timing</source>
        <translation>Χρονισμός επεξεργασίας</translation>
    </message>
    <message>
        <source>cycle</source>
        <translation>κύκλος</translation>
    </message>
    <message>
        <source>frame-to-pose</source>
        <translation>από καρέ σε στάση</translation>
    </message>
    <message>
        <source>This session was recorded by an older version that did not keep the engine timing.</source>
        <translation>Αυτή η συνεδρία καταγράφηκε από παλαιότερη έκδοση που δεν κρατούσε τους χρόνους του ελεγκτή.</translation>
    </message>
    <message>
        <source>Replay time</source>
        <translation>Χρόνος αναπαραγωγής</translation>
    </message>
    <message>
        <source>Live: the last %1 seconds</source>
        <translation>Ζωντανά: τα τελευταία %1 δευτερόλεπτα</translation>
    </message>
    <message>
        <source>%1 s of %2 s</source>
        <translation>%1 δευτ. από %2 δευτ.</translation>
    </message>
    <message>
        <source>Tool orientation</source>
        <translation>Προσανατολισμός εργαλείου</translation>
    </message>
    <message>
        <source>Solid: reference. Dashed: ground truth. Dotted: executed.</source>
        <translation>Συνεχής: αναφορά. Διακεκομμένη: αληθινή. Στικτή: εκτελεσμένη.</translation>
    </message>
    <message>
        <source>Tool–skin distance</source>
        <translation>Απόσταση εργαλείου–δέρματος</translation>
    </message>
</context>
<context>
    <name>bath::RoutinePanel</name>
    <message>
        <source>Waves</source>
        <translation>Κύματα</translation>
    </message>
    <message>
        <source>Rows</source>
        <translation>Γραμμές</translation>
    </message>
    <message>
        <source>Spiral</source>
        <translation>Σπείρα</translation>
    </message>
    <message>
        <source>Circles</source>
        <translation>Κύκλοι</translation>
    </message>
    <message>
        <source>Up and down</source>
        <translation>Πάνω-κάτω</translation>
    </message>
    <message>
        <source>Side to side</source>
        <translation>Δεξιά-αριστερά</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Πλάτη</translation>
    </message>
    <message>
        <source>Left upper arm</source>
        <translation>Αριστερό μπράτσο</translation>
    </message>
    <message>
        <source>Right upper arm</source>
        <translation>Δεξί μπράτσο</translation>
    </message>
    <message>
        <source>Left lower leg</source>
        <translation>Αριστερή κνήμη</translation>
    </message>
    <message>
        <source>Right lower leg</source>
        <translation>Δεξιά κνήμη</translation>
    </message>
    <message>
        <source>Own area</source>
        <translation>Δική μου περιοχή</translation>
    </message>
    <message>
        <source>1  Body region</source>
        <translation>1  Περιοχή σώματος</translation>
    </message>
    <message>
        <source>To adjust, drag a box on the depth image.</source>
        <translation>Για προσαρμογή, σύρετε ένα πλαίσιο στην εικόνα βάθους.</translation>
    </message>
    <message>
        <source>choose body region</source>
        <translation>επιλογής περιοχής σώματος</translation>
    </message>
    <message>
        <source>2  Washing path</source>
        <translation>2  Διαδρομή πλυσίματος</translation>
    </message>
    <message>
        <source>My own</source>
        <translation>Δική μου</translation>
    </message>
    <message>
        <source>My own (draw it first)</source>
        <translation>Δική μου (σχεδιάστε την πρώτα)</translation>
    </message>
    <message>
        <source>choose washing path</source>
        <translation>επιλογής διαδρομής πλυσίματος</translation>
    </message>
    <message>
        <source>Draw my own</source>
        <translation>Σχεδίαση δικής μου</translation>
    </message>
    <message>
        <source>Sensitive area</source>
        <translation>Ευαίσθητη περιοχή</translation>
    </message>
    <message>
        <source>Mark an injured or sensitive area to keep away from (hold Shift for an oval)</source>
        <translation>Σημειώστε μια τραυματισμένη ή ευαίσθητη περιοχή που πρέπει να αποφευχθεί (κρατήστε πατημένο το Shift για οβάλ)</translation>
    </message>
    <message>
        <source>Remove areas</source>
        <translation>Αφαίρεση περιοχών</translation>
    </message>
    <message>
        <source>remove sensitive areas</source>
        <translation>αφαίρεσης ευαίσθητων περιοχών</translation>
    </message>
    <message>
        <source>add sensitive area</source>
        <translation>προσθήκης ευαίσθητης περιοχής</translation>
    </message>
    <message>
        <source>3  Speed</source>
        <translation>3  Ταχύτητα</translation>
    </message>
    <message>
        <source>Speed on the body</source>
        <translation>Ταχύτητα πάνω στο σώμα</translation>
    </message>
    <message>
        <source>Repeat</source>
        <translation>Επανάληψη</translation>
    </message>
    <message>
        <source>Number of times</source>
        <translation>Αριθμός φορών</translation>
    </message>
    <message>
        <source>times</source>
        <translation>φορές</translation>
    </message>
    <message>
        <source>change speed</source>
        <translation>αλλαγής ταχύτητας</translation>
    </message>
    <message>
        <source>change repetitions</source>
        <translation>αλλαγής επαναλήψεων</translation>
    </message>
    <message>
        <source>Chosen: %1</source>
        <translation>Επιλογή: %1</translation>
    </message>
    <message>
        <source>%1 cm/s</source>
        <translation>%1 εκ./δ</translation>
    </message>
    <message>
        <source>Time needed: shown once the body region is found</source>
        <translation>Απαιτούμενος χρόνος: εμφανίζεται μόλις βρεθεί η περιοχή του σώματος</translation>
    </message>
    <message>
        <source>Time needed: about %1 min %2 s</source>
        <translation>Απαιτούμενος χρόνος: περίπου %1 λεπ. %2 δευτ.</translation>
    </message>
    <message>
        <source>Washing steps</source>
        <translation>Βήματα πλυσίματος</translation>
    </message>
    <message>
        <source>Washing steps, in order</source>
        <translation>Βήματα πλυσίματος, με τη σειρά</translation>
    </message>
    <message>
        <source>Add step</source>
        <translation>Προσθήκη βήματος</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Αντιγραφή</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Αφαίρεση</translation>
    </message>
    <message>
        <source>Earlier</source>
        <translation>Νωρίτερα</translation>
    </message>
    <message>
        <source>Wash this step earlier</source>
        <translation>Πλύσιμο αυτού του βήματος νωρίτερα</translation>
    </message>
    <message>
        <source>Later</source>
        <translation>Αργότερα</translation>
    </message>
    <message>
        <source>Wash this step later</source>
        <translation>Πλύσιμο αυτού του βήματος αργότερα</translation>
    </message>
    <message>
        <source>Bands round</source>
        <translation>Ζώνες γύρω</translation>
    </message>
    <message>
        <source>Helix</source>
        <translation>Έλικα</translation>
    </message>
    <message>
        <source>%1. %2 — %3</source>
        <translation>%1. %2 — %3</translation>
    </message>
    <message>
        <source>Strokes along</source>
        <translation>Κινήσεις κατά μήκος</translation>
    </message>
</context>
<context>
    <name>bath::SessionBrowser</name>
    <message>
        <source>start</source>
        <translation>έναρξη</translation>
    </message>
    <message>
        <source>stop</source>
        <translation>διακοπή</translation>
    </message>
    <message>
        <source>halt</source>
        <translation>ακινητοποίηση</translation>
    </message>
    <message>
        <source>fault</source>
        <translation>σφάλμα</translation>
    </message>
    <message>
        <source>note</source>
        <translation>σημείωση</translation>
    </message>
    <message>
        <source>Recorded sessions</source>
        <translation>Καταγεγραμμένες συνεδρίες</translation>
    </message>
    <message>
        <source>Sessions in %1</source>
        <translation>Συνεδρίες στο %1</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Συνεδρία</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Έναρξη</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Διάρκεια</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Κάμερα</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>Βραχίονας</translation>
    </message>
    <message>
        <source>Routine</source>
        <translation>Ρουτίνα</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Δείγματα</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>Συμβάντα</translation>
    </message>
    <message>
        <source>How it ended</source>
        <translation>Πώς τελείωσε</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Χρόνος (δευτ.)</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>Συμβάν</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Αιτία</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Αναφορά</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Ανανέωση</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Αναπαραγωγή</translation>
    </message>
    <message>
        <source>Show the session in the plots and the 3-D view. The arm does not move.</source>
        <translation>Εμφανίζει τη συνεδρία στα διαγράμματα και στην προβολή 3D. Ο βραχίονας δεν κινείται.</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Εξαγωγή CSV…</translation>
    </message>
    <message>
        <source>Export session as CSV</source>
        <translation>Εξαγωγή συνεδρίας ως CSV</translation>
    </message>
    <message>
        <source>session-%1.csv</source>
        <translation>session-%1.csv</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Αρχεία CSV (*.csv)</translation>
    </message>
    <message>
        <source>Table I of the paper for this session, when it has ground truth</source>
        <translation>Ο Πίνακας I της δημοσίευσης για αυτή τη συνεδρία, όταν έχει αληθινές τιμές</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Κλείσιμο</translation>
    </message>
    <message>
        <source>recording now</source>
        <translation>καταγράφεται τώρα</translation>
    </message>
    <message>
        <source>did not end (the program stopped)</source>
        <translation>δεν τελείωσε κανονικά (το πρόγραμμα σταμάτησε)</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>ολοκληρώθηκε</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>σταμάτησε</translation>
    </message>
    <message>
        <source>No sessions to show: %1</source>
        <translation>Δεν υπάρχουν συνεδρίες για εμφάνιση: %1</translation>
    </message>
    <message>
        <source>The sessions could not be read: %1</source>
        <translation>Δεν ήταν δυνατή η ανάγνωση των συνεδριών: %1</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 λεπ. %2 δευτ.</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 δευτ.</translation>
    </message>
    <message>
        <source>No session has been recorded yet. Every run is recorded when it starts.</source>
        <translation>Δεν έχει καταγραφεί ακόμα καμία συνεδρία. Κάθε εκτέλεση καταγράφεται από τη στιγμή που ξεκινά.</translation>
    </message>
    <message numerus="yes">
        <source>%n session(s).</source>
        <translation>
            <numerusform>%n συνεδρία.</numerusform>
            <numerusform>%n συνεδρίες.</numerusform>
        </translation>
    </message>
    <message>
        <source>Choose a session first.</source>
        <translation>Επιλέξτε πρώτα μια συνεδρία.</translation>
    </message>
    <message>
        <source>The CSV file was not written: %1</source>
        <translation>Το αρχείο CSV δεν γράφτηκε: %1</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n sample(s) of session %1 to %2.</source>
        <translation>
            <numerusform>Γράφτηκε %n δείγμα της συνεδρίας %1 στο %2.</numerusform>
            <numerusform>Γράφτηκαν %n δείγματα της συνεδρίας %1 στο %2.</numerusform>
        </translation>
    </message>
    <message>
        <source>The session could not be read: %1</source>
        <translation>Δεν ήταν δυνατή η ανάγνωση της συνεδρίας: %1</translation>
    </message>
    <message>
        <source>Table I of session %1 compares its reference poses with the ground truth.</source>
        <translation>Ο Πίνακας I της συνεδρίας %1 συγκρίνει τις στάσεις αναφοράς της με τις αληθινές τιμές.</translation>
    </message>
    <message>
        <source>Session %1 has no ground truth (a real camera, or no valid pose), so there is no Table I for it.</source>
        <translation>Η συνεδρία %1 δεν έχει αληθινές τιμές (πραγματική κάμερα ή καμία έγκυρη στάση), οπότε δεν υπάρχει Πίνακας I γι’ αυτήν.</translation>
    </message>
    <message>
        <source>Session %1 has no samples to replay.</source>
        <translation>Η συνεδρία %1 δεν έχει δείγματα για αναπαραγωγή.</translation>
    </message>
    <message>
        <source>Replaying session %1 in the plots and the 3-D view. The arm does not move.</source>
        <translation>Αναπαραγωγή της συνεδρίας %1 στα διαγράμματα και στην προβολή 3D. Ο βραχίονας δεν κινείται.</translation>
    </message>
    <message>
        <source>Replay of session %1</source>
        <translation>Αναπαραγωγή της συνεδρίας %1</translation>
    </message>
</context>
<context>
    <name>bath::ViewLayersPanel</name>
    <message>
        <source>What the 3-D view shows</source>
        <translation>Τι δείχνει η προβολή 3D</translation>
    </message>
    <message>
        <source>Arrows: blue = surface normal, red = along the path, green = across it. The target is thick, the arm&apos;s own pose light.</source>
        <translation>Βέλη: μπλε = κάθετο στην επιφάνεια, κόκκινο = κατά μήκος της διαδρομής, πράσινο = εγκάρσια σε αυτήν. Ο στόχος φαίνεται με χοντρά βέλη, η στάση του ίδιου του βραχίονα με ανοιχτόχρωμα.</translation>
    </message>
    <message>
        <source>Arrows and trail</source>
        <translation>Βέλη και ίχνος</translation>
    </message>
    <message>
        <source> cm</source>
        <translation> εκ.</translation>
    </message>
    <message>
        <source>Arrow length</source>
        <translation>Μήκος βελών</translation>
    </message>
    <message>
        <source> path poses</source>
        <translation> στάσεις της διαδρομής</translation>
    </message>
    <message>
        <source>1 draws a frame at every pose of the path; larger numbers draw fewer.</source>
        <translation>Με 1 σχεδιάζεται ένα σύνολο βελών σε κάθε στάση της διαδρομής, με μεγαλύτερους αριθμούς λιγότερα.</translation>
    </message>
    <message>
        <source>One frame per</source>
        <translation>Ένα σύνολο βελών ανά</translation>
    </message>
    <message>
        <source> s</source>
        <translation> δευτ.</translation>
    </message>
    <message>
        <source>Trail length</source>
        <translation>Μήκος ίχνους</translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation>Επαναφορά προβολής</translation>
    </message>
    <message>
        <source>Save picture of the 3-D view…</source>
        <translation>Αποθήκευση εικόνας προβολής 3D…</translation>
    </message>
    <message>
        <source>Saves what the 3-D view shows now as a PNG picture.</source>
        <translation>Αποθηκεύει ό,τι δείχνει τώρα η προβολή 3D ως εικόνα PNG.</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) along the path now</source>
        <translation>
            <numerusform>Τώρα υπάρχει %n σύνολο βελών κατά μήκος της διαδρομής</numerusform>
            <numerusform>Τώρα υπάρχουν %n σύνολα βελών κατά μήκος της διαδρομής</numerusform>
        </translation>
    </message>
    <message>
        <source>Save picture of the 3-D view</source>
        <translation>Αποθήκευση εικόνας προβολής 3D</translation>
    </message>
    <message>
        <source>PNG pictures (*.png)</source>
        <translation>Εικόνες PNG (*.png)</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Αποθηκεύτηκε το %1</translation>
    </message>
</context>
<context>
    <name>bath::VtkGLWidget</name>
    <message>
        <source>The 3-D view needs OpenGL 3.2; this display offers %1.%2.</source>
        <translation>Η προβολή 3D χρειάζεται OpenGL 3.2, ενώ αυτή η οθόνη προσφέρει %1.%2.</translation>
    </message>
</context>
</TS>
