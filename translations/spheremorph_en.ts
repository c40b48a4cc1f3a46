<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>CommandLine</name>
    <message>
        <source>Spheremorph: feature-based morphing of two genus-0 meshes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Morph parameter in [0, 1] for the morph view.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Screenshot size in pixels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User interface language (en, el).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model A (source).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model B (target).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>at most two models (A and B) can be given, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown view '%1'; choose one of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--t needs a number in [0, 1], not '%1'</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--size needs WIDTHxHEIGHT between 16 and 8192, not '%1'</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--screenshot needs at least one model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Render the view to a PNG file and exit (%v in FILE: the view's name).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>View to show: %1 (several, comma-separated, with --screenshot FILE containing %v).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>several views need --screenshot FILE with %v in it (e.g. shots/%v.png)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>SceneBuilder</name>
    <message>
        <source>Distance to the convex hull / bounding-box diagonal</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>View</name>
    <message>
        <source>Model A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side by side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sphere map of A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sphere map of B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Both sphere maps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hull distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Regions and region graph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature pairs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Morph</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::ExportDialog</name>
    <message>
        <source>Export morph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export to folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rendered images (PNG)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No mesh frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OBJ mesh frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PLY mesh frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>glTF morph file (morph.glb)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Meshes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::FrameExporter</name>
    <message>
        <source>Choose at least 2 frames and a size.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not create the folder %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Export cancelled after %n frame(s); those are complete.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Could not render frame %1 (no OpenGL).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote %1 frames to %2.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::MainWindow</name>
    <message>
        <source>A and B have the same faces: vertex i of A morphs into vertex i of B.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Meshes (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Morph ready: %1 merged faces; map distortion %2 mean, %3 at the 95th percentile.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The compact mesh missed its bound; the exact overlay is shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 % of A turns over on the way (up to %2°): there the in-betweens face away from both ends.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>B's pose follows the pairs: the surfaces alone fit best with B turned %1°.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The alignment is uncertain: B turned %1° fits almost as well; if B looks turned round, add a few pairs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spheremorph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cancelled; the previous result is kept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Models</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Morph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open model &amp;A…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open model &amp;B…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;project…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save pro&amp;ject</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save project &amp;as…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export morph…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save &amp;screenshot…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Morph: previous frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Morph: next frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pipeline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Continue computing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>C&amp;ancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Main</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open two models (File → Open, or drop files on the window).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open model A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open model B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save screenshot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not write %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open as model A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open as model B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 loaded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 loaded, but it cannot be morphed yet: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature pairs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move pair %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pair started at vertex %1 of A: Shift-click model B to finish it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add pair %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete pair %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete %1 pairs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import pairs: one CSV file, or the landmark files of A and B (in that order)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pairs and landmarks (*.csv *.pp *.txt *.lmk);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>choose one CSV file or two landmark files</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Import %n pair(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Import pairs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export pairs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language changes at the next start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open both models first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spheremorph — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the model %2 is missing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export morph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no morph yet: open two models and let the pipeline finish.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote the mesh frames to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mesh export cancelled; the frames written are complete.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rendering frames…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::MeshViewer</name>
    <message>
        <source>OpenGL 3.3 is required; this context provides %1.%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A shader failed to build: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::ModelPanel</name>
    <message>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 vertices, %2 faces, %3 edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>components: %1, boundary loops: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Euler characteristic: %1, genus: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>undefined</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>closed: %1, manifold: %2, oriented: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready: a closed genus-0 surface.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loader:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repairs made:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none needed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No model loaded. Use File → Open or drop a file on the window.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep only the largest component</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repair</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weld coincident vertices, drop degenerate and duplicate faces, orient outward and fill holes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This model cannot be used.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::MorphBar</name>
    <message>
        <source>Play</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play the morph back and forth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Checker through the sphere maps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::OptionsPanel</name>
    <message>
        <source>Two models with the same faces (poses or edits of one mesh): vertex i of A morphs into vertex i of B; off: they are mapped like any two models</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Same mesh: pair vertices by index</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Relax the overlay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the merged vertices within their triangles and edges on the other model so that the map between the two surfaces stretches less; off: where the two sphere maps put them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Low distortion, pairs exact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thesis feature map (ε)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How B's map is made to agree with A's: every pair exact and the stretch between the surfaces minimised, or the thesis's ε-constrained feature map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correspondence map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Laplacian smoothing (thesis §2.2.1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Brechbühler thermal latitude/longitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Multi-resolution embedding (default, always valid)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start of the sphere map; a start that folds falls back to the progressive embedding</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>automatic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Margin of the orientation constraint (eq. 2.5): larger keeps triangles fatter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How far each edge's arc may change in the feature optimisation (eq. 3.3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature-based correspondence</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pair automatically</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Automatic pairs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Extremities</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature points (thesis)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What is paired automatically: the tips of the models' protrusions, by their geodesic distances and handedness whatever the poses, or the thesis's feature points in matched regions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>As rigid as possible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How the in-betweens move: parts turn and stretch as rigidly as they can, or every point on a straight line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In-betweens</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Linear (thesis)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>System language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Initial map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Orientation ε</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature ε</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language applies at the next start.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::PairPanel</name>
    <message>
        <source>Add</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a manual pair (or Shift-click model A, then model B, in the feature view)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read pairs from CSV, or landmarks of A and B (MeshLab .pp or index lists)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the pairs as CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag a pair's end over the model in the feature view; Shift-click A then B to add one.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::PairTableModel</name>
    <message>
        <source>manual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A vertex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>B vertex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Origin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>On</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enable pair %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disable pair %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit pair %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::PipelineController</name>
    <message>
        <source>Exporting mesh frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loading model A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loading model B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repairing model A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repairing model B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sphere map of A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sphere map of B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sphere maps of A and B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature correspondence</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inter-surface map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Merging the two maps</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>spheremorph::ui::ScreenshotRunner</name>
    <message>
        <source>the view '%1' has nothing to show for these models</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the view '%1' needs both models morphable, and model %2 (%3) is not: %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>could not write %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
