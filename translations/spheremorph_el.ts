<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="el">
<context>
    <name>CommandLine</name>
    <message>
        <source>Spheremorph: feature-based morphing of two genus-0 meshes.</source>
        <translation>Spheremorph: μεταμόρφωση δύο πλεγμάτων γένους 0 βάσει χαρακτηριστικών.</translation>
    </message>
    <message>
        <source>Morph parameter in [0, 1] for the morph view.</source>
        <translation>Παράμετρος μεταμόρφωσης στο [0, 1] για την όψη μεταμόρφωσης.</translation>
    </message>
    <message>
        <source>Screenshot size in pixels.</source>
        <translation>Μέγεθος στιγμιότυπου σε εικονοστοιχεία.</translation>
    </message>
    <message>
        <source>User interface language (en, el).</source>
        <translation>Γλώσσα διεπαφής (en, el).</translation>
    </message>
    <message>
        <source>Model A (source).</source>
        <translation>Μοντέλο A (αφετηρία).</translation>
    </message>
    <message>
        <source>Model B (target).</source>
        <translation>Μοντέλο B (στόχος).</translation>
    </message>
    <message>
        <source>at most two models (A and B) can be given, not %1</source>
        <translation>δίνονται το πολύ δύο μοντέλα (A και B), όχι %1</translation>
    </message>
    <message>
        <source>unknown view '%1'; choose one of %2</source>
        <translation>άγνωστη όψη '%1'· επιλέξτε μία από τις %2</translation>
    </message>
    <message>
        <source>--t needs a number in [0, 1], not '%1'</source>
        <translation>το --t θέλει αριθμό στο [0, 1], όχι '%1'</translation>
    </message>
    <message>
        <source>--size needs WIDTHxHEIGHT between 16 and 8192, not '%1'</source>
        <translation>το --size θέλει ΠΛΑΤΟΣxΥΨΟΣ από 16 έως 8192, όχι '%1'</translation>
    </message>
    <message>
        <source>--screenshot needs at least one model</source>
        <translation>το --screenshot θέλει τουλάχιστον ένα μοντέλο</translation>
    </message>
    <message>
        <source>Render the view to a PNG file and exit (%v in FILE: the view's name).</source>
        <translation>Απόδοση της όψης σε αρχείο PNG και έξοδος (%v στο FILE: το όνομα της όψης).</translation>
    </message>
    <message>
        <source>View to show: %1 (several, comma-separated, with --screenshot FILE containing %v).</source>
        <translation>Όψη προς εμφάνιση: %1 (πολλές, χωρισμένες με κόμμα, με --screenshot FILE που περιέχει %v).</translation>
    </message>
    <message>
        <source>several views need --screenshot FILE with %v in it (e.g. shots/%v.png)</source>
        <translation>πολλές όψεις θέλουν --screenshot FILE με %v μέσα (π.χ. shots/%v.png)</translation>
    </message>
</context>
<context>
    <name>SceneBuilder</name>
    <message>
        <source>Distance to the convex hull / bounding-box diagonal</source>
        <translation>Απόσταση από το κυρτό περίβλημα / διαγώνιος περιβάλλοντος κουτιού</translation>
    </message>
</context>
<context>
    <name>View</name>
    <message>
        <source>Model A</source>
        <translation>Μοντέλο A</translation>
    </message>
    <message>
        <source>Model B</source>
        <translation>Μοντέλο B</translation>
    </message>
    <message>
        <source>Side by side</source>
        <translation>Δίπλα δίπλα</translation>
    </message>
    <message>
        <source>Sphere map of A</source>
        <translation>Σφαιρική απεικόνιση του A</translation>
    </message>
    <message>
        <source>Sphere map of B</source>
        <translation>Σφαιρική απεικόνιση του B</translation>
    </message>
    <message>
        <source>Both sphere maps</source>
        <translation>Και οι δύο σφαιρικές απεικονίσεις</translation>
    </message>
    <message>
        <source>Hull distance</source>
        <translation>Απόσταση από το περίβλημα</translation>
    </message>
    <message>
        <source>Regions and region graph</source>
        <translation>Περιοχές και γράφος περιοχών</translation>
    </message>
    <message>
        <source>Feature pairs</source>
        <translation>Ζεύγη χαρακτηριστικών</translation>
    </message>
    <message>
        <source>Morph</source>
        <translation>Μεταμόρφωση</translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::ExportDialog</name>
    <message>
        <source>Export morph</source>
        <translation>Εξαγωγή μεταμόρφωσης</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Αναζήτηση…</translation>
    </message>
    <message>
        <source>Export to folder</source>
        <translation>Εξαγωγή σε φάκελο</translation>
    </message>
    <message>
        <source>Rendered images (PNG)</source>
        <translation>Αποδοσμένες εικόνες (PNG)</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>No mesh frames</source>
        <translation>Χωρίς καρέ πλέγματος</translation>
    </message>
    <message>
        <source>OBJ mesh frames</source>
        <translation>Καρέ πλέγματος OBJ</translation>
    </message>
    <message>
        <source>PLY mesh frames</source>
        <translation>Καρέ πλέγματος PLY</translation>
    </message>
    <message>
        <source>glTF morph file (morph.glb)</source>
        <translation>Αρχείο μεταμόρφωσης glTF (morph.glb)</translation>
    </message>
    <message>
        <source>Folder</source>
        <translation>Φάκελος</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Καρέ</translation>
    </message>
    <message>
        <source>Image size</source>
        <translation>Μέγεθος εικόνας</translation>
    </message>
    <message>
        <source>Meshes</source>
        <translation>Πλέγματα</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Εξαγωγή</translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::FrameExporter</name>
    <message>
        <source>Choose at least 2 frames and a size.</source>
        <translation>Επιλέξτε τουλάχιστον 2 καρέ και ένα μέγεθος.</translation>
    </message>
    <message>
        <source>Could not create the folder %1.</source>
        <translation>Δεν ήταν δυνατή η δημιουργία του φακέλου %1.</translation>
    </message>
    <message numerus="yes">
        <source>Export cancelled after %n frame(s); those are complete.</source>
        <translation>
            <numerusform>Η εξαγωγή ακυρώθηκε μετά από %n καρέ· αυτό είναι πλήρες.</numerusform><numerusform>Η εξαγωγή ακυρώθηκε μετά από %n καρέ· αυτά είναι πλήρη.</numerusform></translation>
    </message>
    <message>
        <source>Could not render frame %1 (no OpenGL).</source>
        <translation>Δεν ήταν δυνατή η απόδοση του καρέ %1 (χωρίς OpenGL).</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>Δεν ήταν δυνατή η εγγραφή του %1: %2</translation>
    </message>
    <message>
        <source>Wrote %1 frames to %2.</source>
        <translation>Γράφτηκαν %1 καρέ στο %2.</translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::MainWindow</name>
    <message>
        <source>A and B have the same faces: vertex i of A morphs into vertex i of B.</source>
        <translation>Τα A και B έχουν τις ίδιες έδρες: η κορυφή i του A μεταμορφώνεται στην κορυφή i του B.</translation>
    </message>
    <message>
        <source>Meshes (%1)</source>
        <translation>Πλέγματα (%1)</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>Όλα τα αρχεία (*)</translation>
    </message>
    <message>
        <source>Morph ready: %1 merged faces; map distortion %2 mean, %3 at the 95th percentile.</source>
        <translation>Η μεταμόρφωση είναι έτοιμη: %1 συγχωνευμένες έδρες· παραμόρφωση απεικόνισης %2 κατά μέσο όρο, %3 στο 95ο εκατοστημόριο.</translation>
    </message>
    <message>
        <source>The compact mesh missed its bound; the exact overlay is shown.</source>
        <translation>Το συμπαγές πλέγμα ξεπέρασε το όριό του· εμφανίζεται η ακριβής επικάλυψη.</translation>
    </message>
    <message>
        <source>%1 % of A turns over on the way (up to %2°): there the in-betweens face away from both ends.</source>
        <translation>%1 % του A αναποδογυρίζει στη διαδρομή (έως %2°): εκεί τα ενδιάμεσα καρέ κοιτούν αντίθετα από τα δύο άκρα.</translation>
    </message>
    <message>
        <source>B's pose follows the pairs: the surfaces alone fit best with B turned %1°.</source>
        <translation>Η στάση του B ακολουθεί τα ζεύγη: οι επιφάνειες μόνες ταιριάζουν καλύτερα με το B στραμμένο κατά %1°.</translation>
    </message>
    <message>
        <source>The alignment is uncertain: B turned %1° fits almost as well; if B looks turned round, add a few pairs.</source>
        <translation>Η ευθυγράμμιση είναι αβέβαιη: το B στραμμένο κατά %1° ταιριάζει σχεδόν εξίσου καλά· αν το B φαίνεται αναποδογυρισμένο, προσθέστε μερικά ζεύγη.</translation>
    </message>
    <message>
        <source>Spheremorph</source>
        <translation>Spheremorph</translation>
    </message>
    <message>
        <source>%1: cancelled; the previous result is kept</source>
        <translation>%1: ακυρώθηκε· το προηγούμενο αποτέλεσμα διατηρείται</translation>
    </message>
    <message>
        <source>Models</source>
        <translation>Μοντέλα</translation>
    </message>
    <message>
        <source>Morph</source>
        <translation>Μεταμόρφωση</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Αρχείο</translation>
    </message>
    <message>
        <source>Open model &amp;A…</source>
        <translation>Άνοιγμα μοντέλου &amp;A…</translation>
    </message>
    <message>
        <source>Open model &amp;B…</source>
        <translation>Άνοιγμα μοντέλου &amp;B…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Π&amp;ρόσφατα</translation>
    </message>
    <message>
        <source>Open &amp;project…</source>
        <translation>Άνοιγμα έρ&amp;γου…</translation>
    </message>
    <message>
        <source>Save pro&amp;ject</source>
        <translation>Αποθήκευση έρ&amp;γου</translation>
    </message>
    <message>
        <source>Save project &amp;as…</source>
        <translation>Αποθήκευση έργου &amp;ως…</translation>
    </message>
    <message>
        <source>&amp;Export morph…</source>
        <translation>&amp;Εξαγωγή μεταμόρφωσης…</translation>
    </message>
    <message>
        <source>Save &amp;screenshot…</source>
        <translation>Αποθήκευση &amp;στιγμιότυπου…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Έξοδος</translation>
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
        <translation>Ε&amp;πανάληψη</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Προβολή</translation>
    </message>
    <message>
        <source>&amp;Fit</source>
        <translation>&amp;Προσαρμογή</translation>
    </message>
    <message>
        <source>&amp;Reset camera</source>
        <translation>Επανα&amp;φορά κάμερας</translation>
    </message>
    <message>
        <source>Morph: previous frame</source>
        <translation>Μεταμόρφωση: προηγούμενο καρέ</translation>
    </message>
    <message>
        <source>Morph: next frame</source>
        <translation>Μεταμόρφωση: επόμενο καρέ</translation>
    </message>
    <message>
        <source>&amp;Pipeline</source>
        <translation>&amp;Διοχέτευση</translation>
    </message>
    <message>
        <source>&amp;Continue computing</source>
        <translation>&amp;Συνέχιση υπολογισμού</translation>
    </message>
    <message>
        <source>C&amp;ancel</source>
        <translation>Ακύ&amp;ρωση</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Κύρια</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Ακύρωση</translation>
    </message>
    <message>
        <source>Open two models (File → Open, or drop files on the window).</source>
        <translation>Ανοίξτε δύο μοντέλα (Αρχείο → Άνοιγμα, ή σύρετε αρχεία στο παράθυρο).</translation>
    </message>
    <message>
        <source>Open model A</source>
        <translation>Άνοιγμα μοντέλου A</translation>
    </message>
    <message>
        <source>Open model B</source>
        <translation>Άνοιγμα μοντέλου B</translation>
    </message>
    <message>
        <source>Save screenshot</source>
        <translation>Αποθήκευση στιγμιότυπου</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Εικόνες PNG (*.png)</translation>
    </message>
    <message>
        <source>Could not write %1.</source>
        <translation>Δεν ήταν δυνατή η εγγραφή του %1.</translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation>Φόρτωση %1…</translation>
    </message>
    <message>
        <source>Open as model A</source>
        <translation>Άνοιγμα ως μοντέλο A</translation>
    </message>
    <message>
        <source>Open as model B</source>
        <translation>Άνοιγμα ως μοντέλο B</translation>
    </message>
    <message>
        <source>%1 loaded.</source>
        <translation>Το %1 φορτώθηκε.</translation>
    </message>
    <message>
        <source>%1 loaded, but it cannot be morphed yet: %2</source>
        <translation>Το %1 φορτώθηκε, αλλά δεν μπορεί ακόμη να μεταμορφωθεί: %2</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1: αποτυχία: %2</translation>
    </message>
    <message>
        <source>Feature pairs</source>
        <translation>Ζεύγη χαρακτηριστικών</translation>
    </message>
    <message>
        <source>Move pair %1</source>
        <translation>Μετακίνηση ζεύγους %1</translation>
    </message>
    <message>
        <source>Pair started at vertex %1 of A: Shift-click model B to finish it.</source>
        <translation>Το ζεύγος ξεκίνησε στην κορυφή %1 του A: Shift-κλικ στο μοντέλο B για να ολοκληρωθεί.</translation>
    </message>
    <message>
        <source>Add pair %1</source>
        <translation>Προσθήκη ζεύγους %1</translation>
    </message>
    <message>
        <source>Delete pair %1</source>
        <translation>Διαγραφή ζεύγους %1</translation>
    </message>
    <message>
        <source>Delete %1 pairs</source>
        <translation>Διαγραφή %1 ζευγών</translation>
    </message>
    <message>
        <source>Import pairs: one CSV file, or the landmark files of A and B (in that order)</source>
        <translation>Εισαγωγή ζευγών: ένα αρχείο CSV, ή τα αρχεία σημείων αναφοράς του A και του B (με αυτή τη σειρά)</translation>
    </message>
    <message>
        <source>Pairs and landmarks (*.csv *.pp *.txt *.lmk);;All files (*)</source>
        <translation>Ζεύγη και σημεία αναφοράς (*.csv *.pp *.txt *.lmk);;Όλα τα αρχεία (*)</translation>
    </message>
    <message>
        <source>choose one CSV file or two landmark files</source>
        <translation>επιλέξτε ένα αρχείο CSV ή δύο αρχεία σημείων αναφοράς</translation>
    </message>
    <message numerus="yes">
        <source>Import %n pair(s)</source>
        <translation>
            <numerusform>Εισαγωγή %n ζεύγους</numerusform><numerusform>Εισαγωγή %n ζευγών</numerusform></translation>
    </message>
    <message>
        <source>Import pairs</source>
        <translation>Εισαγωγή ζευγών</translation>
    </message>
    <message>
        <source>Export pairs</source>
        <translation>Εξαγωγή ζευγών</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Αρχεία CSV (*.csv)</translation>
    </message>
    <message>
        <source>Wrote %1.</source>
        <translation>Γράφτηκε το %1.</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Παράμετροι</translation>
    </message>
    <message>
        <source>The language changes at the next start.</source>
        <translation>Η γλώσσα αλλάζει στην επόμενη εκκίνηση.</translation>
    </message>
    <message>
        <source>Open project</source>
        <translation>Άνοιγμα έργου</translation>
    </message>
    <message>
        <source>Save project</source>
        <translation>Αποθήκευση έργου</translation>
    </message>
    <message>
        <source>Open both models first.</source>
        <translation>Ανοίξτε πρώτα και τα δύο μοντέλα.</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>Δεν ήταν δυνατή η εγγραφή του %1: %2</translation>
    </message>
    <message>
        <source>Spheremorph — %1</source>
        <translation>Spheremorph — %1</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>Αποθηκεύτηκε το %1.</translation>
    </message>
    <message>
        <source>%1: the model %2 is missing.</source>
        <translation>%1: λείπει το μοντέλο %2.</translation>
    </message>
    <message>
        <source>Export morph</source>
        <translation>Εξαγωγή μεταμόρφωσης</translation>
    </message>
    <message>
        <source>There is no morph yet: open two models and let the pipeline finish.</source>
        <translation>Δεν υπάρχει ακόμη μεταμόρφωση: ανοίξτε δύο μοντέλα και αφήστε τη διοχέτευση να ολοκληρωθεί.</translation>
    </message>
    <message>
        <source>Wrote the mesh frames to %1.</source>
        <translation>Τα καρέ πλέγματος γράφτηκαν στο %1.</translation>
    </message>
    <message>
        <source>Mesh export cancelled; the frames written are complete.</source>
        <translation>Η εξαγωγή πλεγμάτων ακυρώθηκε· τα καρέ που γράφτηκαν είναι πλήρη.</translation>
    </message>
    <message>
        <source>Rendering frames…</source>
        <translation>Απόδοση καρέ…</translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::MeshViewer</name>
    <message>
        <source>OpenGL 3.3 is required; this context provides %1.%2</source>
        <translation>Απαιτείται OpenGL 3.3· αυτό το περιβάλλον παρέχει %1.%2</translation>
    </message>
    <message>
        <source>A shader failed to build: %1</source>
        <translation>Ένας σκιαστής απέτυχε να μεταγλωττιστεί: %1</translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::ModelPanel</name>
    <message>
        <source>yes</source>
        <translation>ναι</translation>
    </message>
    <message>
        <source>no</source>
        <translation>όχι</translation>
    </message>
    <message>
        <source>%1 vertices, %2 faces, %3 edges</source>
        <translation>%1 κορυφές, %2 έδρες, %3 ακμές</translation>
    </message>
    <message>
        <source>components: %1, boundary loops: %2</source>
        <translation>συνιστώσες: %1, βρόχοι συνόρου: %2</translation>
    </message>
    <message>
        <source>Euler characteristic: %1, genus: %2</source>
        <translation>χαρακτηριστική Euler: %1, γένος: %2</translation>
    </message>
    <message>
        <source>undefined</source>
        <translation>απροσδιόριστο</translation>
    </message>
    <message>
        <source>closed: %1, manifold: %2, oriented: %3</source>
        <translation>κλειστό: %1, πολλαπλότητα: %2, προσανατολισμένο: %3</translation>
    </message>
    <message>
        <source>Ready: a closed genus-0 surface.</source>
        <translation>Έτοιμο: κλειστή επιφάνεια γένους 0.</translation>
    </message>
    <message>
        <source>Loader:</source>
        <translation>Φόρτωση:</translation>
    </message>
    <message>
        <source>Repairs made:</source>
        <translation>Επιδιορθώσεις:</translation>
    </message>
    <message>
        <source>none needed</source>
        <translation>δεν χρειάστηκαν</translation>
    </message>
    <message>
        <source>Model A</source>
        <translation>Μοντέλο A</translation>
    </message>
    <message>
        <source>Model B</source>
        <translation>Μοντέλο B</translation>
    </message>
    <message>
        <source>Open…</source>
        <translation>Άνοιγμα…</translation>
    </message>
    <message>
        <source>No model loaded. Use File → Open or drop a file on the window.</source>
        <translation>Δεν έχει φορτωθεί μοντέλο. Χρησιμοποιήστε Αρχείο → Άνοιγμα ή σύρετε ένα αρχείο στο παράθυρο.</translation>
    </message>
    <message>
        <source>Keep only the largest component</source>
        <translation>Διατήρηση μόνο της μεγαλύτερης συνιστώσας</translation>
    </message>
    <message>
        <source>Repair</source>
        <translation>Επιδιόρθωση</translation>
    </message>
    <message>
        <source>Weld coincident vertices, drop degenerate and duplicate faces, orient outward and fill holes</source>
        <translation>Συγκόλληση συμπιπτουσών κορυφών, αφαίρεση εκφυλισμένων και διπλών εδρών, προσανατολισμός προς τα έξω και γέμισμα οπών</translation>
    </message>
    <message>
        <source>This model cannot be used.</source>
        <translation>Αυτό το μοντέλο δεν μπορεί να χρησιμοποιηθεί.</translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::MorphBar</name>
    <message>
        <source>Play</source>
        <translation>Αναπαραγωγή</translation>
    </message>
    <message>
        <source>Play the morph back and forth</source>
        <translation>Αναπαραγωγή της μεταμόρφωσης μπρος και πίσω</translation>
    </message>
    <message>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <source>Checker through the sphere maps</source>
        <translation>Σκακιέρα μέσω των σφαιρικών απεικονίσεων</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Παύση</translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::OptionsPanel</name>
    <message>
        <source>Two models with the same faces (poses or edits of one mesh): vertex i of A morphs into vertex i of B; off: they are mapped like any two models</source>
        <translation>Δύο μοντέλα με τις ίδιες έδρες (στάσεις ή επεξεργασίες ενός πλέγματος): η κορυφή i του A μεταμορφώνεται στην κορυφή i του B· ανενεργό: απεικονίζονται όπως οποιαδήποτε δύο μοντέλα</translation>
    </message>
    <message>
        <source>Same mesh: pair vertices by index</source>
        <translation>Ίδιο πλέγμα: ζεύγη κορυφών κατά δείκτη</translation>
    </message>
    <message>
        <source>Relax the overlay</source>
        <translation>Χαλάρωση της επικάλυψης</translation>
    </message>
    <message>
        <source>Move the merged vertices within their triangles and edges on the other model so that the map between the two surfaces stretches less; off: where the two sphere maps put them</source>
        <translation>Μετακίνηση των συγχωνευμένων κορυφών μέσα στα τρίγωνα και τις ακμές τους στο άλλο μοντέλο, ώστε η απεικόνιση μεταξύ των δύο επιφανειών να παραμορφώνεται λιγότερο· απενεργοποιημένη: όπου τις τοποθετούν οι δύο σφαιρικές απεικονίσεις</translation>
    </message>
    <message>
        <source>Low distortion, pairs exact</source>
        <translation>Χαμηλή παραμόρφωση, ακριβή ζεύγη</translation>
    </message>
    <message>
        <source>Thesis feature map (ε)</source>
        <translation>Απεικόνιση χαρακτηριστικών της διατριβής (ε)</translation>
    </message>
    <message>
        <source>How B's map is made to agree with A's: every pair exact and the stretch between the surfaces minimised, or the thesis's ε-constrained feature map</source>
        <translation>Πώς η απεικόνιση του B συμφωνεί με του A: κάθε ζεύγος ακριβές και ελάχιστη παραμόρφωση μεταξύ των επιφανειών, ή η απεικόνιση χαρακτηριστικών της διατριβής με περιορισμό ε</translation>
    </message>
    <message>
        <source>Correspondence map</source>
        <translation>Απεικόνιση αντιστοίχισης</translation>
    </message>
    <message>
        <source>Merged mesh</source>
        <translation>Συγχωνευμένο πλέγμα</translation>
    </message>
    <message>
        <source> % of the diagonal</source>
        <translation> % της διαγωνίου</translation>
    </message>
    <message>
        <source>exact overlay</source>
        <translation>ακριβής επικάλυψη</translation>
    </message>
    <message>
        <source>Compact the merged mesh: collapse edges while both ends stay this close to A and B (fewer faces, faster playback and export)</source>
        <translation>Συμπίεση του συγχωνευμένου πλέγματος: σύμπτυξη ακμών όσο και τα δύο άκρα μένουν τόσο κοντά στα A και B (λιγότερες έδρες, ταχύτερη αναπαραγωγή και εξαγωγή)</translation>
    </message>
    <message>
        <source>Laplacian smoothing (thesis §2.2.1)</source>
        <translation>Εξομάλυνση Laplace (διατριβή §2.2.1)</translation>
    </message>
    <message>
        <source>Brechbühler thermal latitude/longitude</source>
        <translation>Θερμικό γεωγρ. πλάτος/μήκος Brechbühler</translation>
    </message>
    <message>
        <source>Multi-resolution embedding (default, always valid)</source>
        <translation>Εμβάπτιση πολλαπλής ανάλυσης (προεπιλογή, πάντα έγκυρη)</translation>
    </message>
    <message>
        <source>Start of the sphere map; a start that folds falls back to the progressive embedding</source>
        <translation>Αρχή της σφαιρικής απεικόνισης· μια αρχή με αναδιπλώσεις αντικαθίσταται από την προοδευτική εμβάπτιση</translation>
    </message>
    <message>
        <source>automatic</source>
        <translation>αυτόματο</translation>
    </message>
    <message>
        <source>Margin of the orientation constraint (eq. 2.5): larger keeps triangles fatter</source>
        <translation>Περιθώριο του περιορισμού προσανατολισμού (εξ. 2.5): μεγαλύτερο κρατά τα τρίγωνα παχύτερα</translation>
    </message>
    <message>
        <source>How far each edge's arc may change in the feature optimisation (eq. 3.3)</source>
        <translation>Πόσο μπορεί να αλλάξει το τόξο κάθε ακμής στη βελτιστοποίηση χαρακτηριστικών (εξ. 3.3)</translation>
    </message>
    <message>
        <source>Feature-based correspondence</source>
        <translation>Αντιστοίχιση βάσει χαρακτηριστικών</translation>
    </message>
    <message>
        <source>Pair automatically</source>
        <translation>Αυτόματη σύζευξη</translation>
    </message>
    <message>
        <source>Automatic pairs</source>
        <translation>Αυτόματα ζεύγη</translation>
    </message>
    <message>
        <source>Extremities</source>
        <translation>Άκρα</translation>
    </message>
    <message>
        <source>Feature points (thesis)</source>
        <translation>Σημεία χαρακτηριστικών (διατριβή)</translation>
    </message>
    <message>
        <source>What is paired automatically: the tips of the models' protrusions, by their geodesic distances and handedness whatever the poses, or the thesis's feature points in matched regions</source>
        <translation>Τι συζευγνύεται αυτόματα: οι άκρες των προεξοχών των μοντέλων, με τις γεωδαισιακές αποστάσεις και τον προσανατολισμό τους όποια κι αν είναι η στάση, ή τα σημεία χαρακτηριστικών της διατριβής σε αντιστοιχισμένες περιοχές</translation>
    </message>
    <message>
        <source>As rigid as possible</source>
        <translation>Όσο το δυνατόν πιο άκαμπτα</translation>
    </message>
    <message>
        <source>How the in-betweens move: parts turn and stretch as rigidly as they can, or every point on a straight line</source>
        <translation>Πώς κινούνται τα ενδιάμεσα: τα μέρη στρέφονται και τεντώνονται όσο πιο άκαμπτα μπορούν, ή κάθε σημείο σε ευθεία γραμμή</translation>
    </message>
    <message>
        <source>In-betweens</source>
        <translation>Ενδιάμεσα</translation>
    </message>
    <message>
        <source>Linear (thesis)</source>
        <translation>Γραμμικά (διατριβή)</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Γλώσσα συστήματος</translation>
    </message>
    <message>
        <source>Initial map</source>
        <translation>Αρχική απεικόνιση</translation>
    </message>
    <message>
        <source>Orientation ε</source>
        <translation>ε προσανατολισμού</translation>
    </message>
    <message>
        <source>Feature ε</source>
        <translation>ε χαρακτηριστικών</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Καρέ</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Γλώσσα</translation>
    </message>
    <message>
        <source>The language applies at the next start.</source>
        <translation>Η γλώσσα εφαρμόζεται στην επόμενη εκκίνηση.</translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::PairPanel</name>
    <message>
        <source>Add</source>
        <translation>Προσθήκη</translation>
    </message>
    <message>
        <source>Add a manual pair (or Shift-click model A, then model B, in the feature view)</source>
        <translation>Προσθήκη χειροκίνητου ζεύγους (ή Shift-κλικ στο μοντέλο A και μετά στο B, στην όψη χαρακτηριστικών)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Διαγραφή</translation>
    </message>
    <message>
        <source>Import…</source>
        <translation>Εισαγωγή…</translation>
    </message>
    <message>
        <source>Read pairs from CSV, or landmarks of A and B (MeshLab .pp or index lists)</source>
        <translation>Ανάγνωση ζευγών από CSV, ή σημείων αναφοράς του A και του B (MeshLab .pp ή λίστες δεικτών)</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Εξαγωγή…</translation>
    </message>
    <message>
        <source>Write the pairs as CSV</source>
        <translation>Εγγραφή των ζευγών ως CSV</translation>
    </message>
    <message>
        <source>Drag a pair's end over the model in the feature view; Shift-click A then B to add one.</source>
        <translation>Σύρετε το άκρο ενός ζεύγους πάνω στο μοντέλο στην όψη χαρακτηριστικών· Shift-κλικ στο A και μετά στο B για προσθήκη.</translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::PairTableModel</name>
    <message>
        <source>manual</source>
        <translation>χειροκίνητο</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>αυτόματο</translation>
    </message>
    <message>
        <source>A vertex</source>
        <translation>Κορυφή A</translation>
    </message>
    <message>
        <source>B vertex</source>
        <translation>Κορυφή B</translation>
    </message>
    <message>
        <source>Origin</source>
        <translation>Προέλευση</translation>
    </message>
    <message>
        <source>On</source>
        <translation>Ενεργό</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Σφάλμα</translation>
    </message>
    <message>
        <source>Enable pair %1</source>
        <translation>Ενεργοποίηση ζεύγους %1</translation>
    </message>
    <message>
        <source>Disable pair %1</source>
        <translation>Απενεργοποίηση ζεύγους %1</translation>
    </message>
    <message>
        <source>Edit pair %1</source>
        <translation>Επεξεργασία ζεύγους %1</translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::PipelineController</name>
    <message>
        <source>Exporting mesh frames</source>
        <translation>Εξαγωγή καρέ πλέγματος</translation>
    </message>
    <message>
        <source>Loading model A</source>
        <translation>Φόρτωση μοντέλου A</translation>
    </message>
    <message>
        <source>Loading model B</source>
        <translation>Φόρτωση μοντέλου B</translation>
    </message>
    <message>
        <source>Repairing model A</source>
        <translation>Επιδιόρθωση μοντέλου A</translation>
    </message>
    <message>
        <source>Repairing model B</source>
        <translation>Επιδιόρθωση μοντέλου B</translation>
    </message>
    <message>
        <source>Sphere map of A</source>
        <translation>Σφαιρική απεικόνιση του A</translation>
    </message>
    <message>
        <source>Sphere map of B</source>
        <translation>Σφαιρική απεικόνιση του B</translation>
    </message>
    <message>
        <source>Sphere maps of A and B</source>
        <translation>Σφαιρικές απεικονίσεις των A και B</translation>
    </message>
    <message>
        <source>Feature correspondence</source>
        <translation>Αντιστοίχιση χαρακτηριστικών</translation>
    </message>
    <message>
        <source>Inter-surface map</source>
        <translation>Απεικόνιση μεταξύ των επιφανειών</translation>
    </message>
    <message>
        <source>Merging the two maps</source>
        <translation>Συγχώνευση των δύο απεικονίσεων</translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::ScreenshotRunner</name>
    <message>
        <source>the view '%1' has nothing to show for these models</source>
        <translation>η όψη '%1' δεν έχει τίποτα να δείξει για αυτά τα μοντέλα</translation>
    </message>
    <message>
        <source>the view '%1' needs both models morphable, and model %2 (%3) is not: %4</source>
        <translation>η όψη '%1' χρειάζεται και τα δύο μοντέλα μορφοποιήσιμα, και το μοντέλο %2 (%3) δεν είναι: %4</translation>
    </message>
    <message>
        <source>could not write %1</source>
        <translation>δεν ήταν δυνατή η εγγραφή του %1</translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation>γράφτηκε το %1</translation>
    </message>
</context>
</TS>