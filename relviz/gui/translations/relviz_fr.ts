<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>CameraPanel</name>
    <message>
        <location filename="../observer_panel.py" line="172"/>
        <source>Camera</source>
        <translation>Caméra</translation>
    </message>
    <message>
        <location filename="../observer_panel.py" line="173"/>
        <source>In the view: drag to look around, wheel to zoom.
Keys: H at the hole, F forward, B backward, A away, S sideways.</source>
        <translation>Dans la vue&#xa0;: faites glisser pour regarder autour de vous, la molette zoome.
Touches&#xa0;: H vers le trou, F devant, B derrière, A à l&apos;opposé du trou, S de côté.</translation>
    </message>
</context>
<context>
    <name>Choice</name>
    <message>
        <location filename="../controls.py" line="126"/>
        <source>collapse</source>
        <translation>effondrement</translation>
    </message>
    <message>
        <location filename="../controls.py" line="127"/>
        <source>maximal</source>
        <translation>maximale</translation>
    </message>
    <message>
        <location filename="../controls.py" line="128"/>
        <source>static</source>
        <translation>statique</translation>
    </message>
    <message>
        <location filename="../controls.py" line="129"/>
        <source>free-fall</source>
        <translation>chute libre</translation>
    </message>
    <message>
        <location filename="../controls.py" line="130"/>
        <source>free-fall-from</source>
        <translation>chute libre depuis r0</translation>
    </message>
    <message>
        <location filename="../controls.py" line="131"/>
        <source>circular</source>
        <translation>circulaire</translation>
    </message>
    <message>
        <location filename="../controls.py" line="132"/>
        <source>parabolic</source>
        <translation>parabolique</translation>
    </message>
    <message>
        <location filename="../controls.py" line="133"/>
        <source>hyperbolic</source>
        <translation>hyperbolique</translation>
    </message>
    <message>
        <location filename="../controls.py" line="134"/>
        <source>geodesic</source>
        <translation>géodésique</translation>
    </message>
    <message>
        <location filename="../controls.py" line="135"/>
        <source>uniform</source>
        <translation>uniforme</translation>
    </message>
    <message>
        <location filename="../controls.py" line="136"/>
        <source>in</source>
        <translation>entrante</translation>
    </message>
    <message>
        <location filename="../controls.py" line="137"/>
        <source>out</source>
        <translation>sortante</translation>
    </message>
    <message>
        <location filename="../controls.py" line="138"/>
        <source>hole</source>
        <translation>vers le trou</translation>
    </message>
    <message>
        <location filename="../controls.py" line="139"/>
        <source>away</source>
        <translation>à l&apos;opposé</translation>
    </message>
    <message>
        <location filename="../controls.py" line="140"/>
        <source>forward</source>
        <translation>devant</translation>
    </message>
    <message>
        <location filename="../controls.py" line="141"/>
        <source>backward</source>
        <translation>derrière</translation>
    </message>
    <message>
        <location filename="../controls.py" line="142"/>
        <source>left</source>
        <translation>à gauche</translation>
    </message>
    <message>
        <location filename="../controls.py" line="143"/>
        <source>right</source>
        <translation>à droite</translation>
    </message>
    <message>
        <location filename="../controls.py" line="144"/>
        <source>up</source>
        <translation>en haut</translation>
    </message>
    <message>
        <location filename="../controls.py" line="145"/>
        <source>down</source>
        <translation>en bas</translation>
    </message>
    <message>
        <location filename="../controls.py" line="146"/>
        <source>stereographic</source>
        <translation>stéréographique</translation>
    </message>
    <message>
        <location filename="../controls.py" line="147"/>
        <source>rectilinear</source>
        <translation>rectiligne</translation>
    </message>
    <message>
        <location filename="../controls.py" line="148"/>
        <source>checkerboard</source>
        <translation>damier</translation>
    </message>
    <message>
        <location filename="../controls.py" line="149"/>
        <source>milky-way</source>
        <translation>Voie lactée</translation>
    </message>
    <message>
        <location filename="../controls.py" line="150"/>
        <source>none</source>
        <translation>aucun</translation>
    </message>
</context>
<context>
    <name>ChoiceQuestionDialog</name>
    <message>
        <location filename="../editor.py" line="196"/>
        <source>Add a choice question</source>
        <translation>Ajouter une question à choix</translation>
    </message>
    <message>
        <location filename="../editor.py" line="197"/>
        <source>Question</source>
        <translation>Question</translation>
    </message>
    <message>
        <location filename="../editor.py" line="198"/>
        <source>Choices, one a line</source>
        <translation>Les choix, un par ligne</translation>
    </message>
    <message>
        <location filename="../editor.py" line="199"/>
        <source>The right choice (counted from 1)</source>
        <translation>Le bon choix (compté à partir de 1)</translation>
    </message>
    <message>
        <location filename="../editor.py" line="201"/>
        <source>Why each is right or wrong, one a line</source>
        <translation>Pourquoi chacun est juste ou faux, un par ligne</translation>
    </message>
</context>
<context>
    <name>CommandLine</name>
    <message>
        <location filename="../../cli.py" line="175"/>
        <source>{count} steps</source>
        <translation>{count} étapes</translation>
    </message>
    <message>
        <location filename="../../cli.py" line="262"/>
        <source>wrote {path}</source>
        <translation>{path} écrit</translation>
    </message>
    <message>
        <location filename="../../cli.py" line="261"/>
        <source>wrote {path} (with answers)</source>
        <translation>{path} écrit (avec les réponses)</translation>
    </message>
    <message>
        <location filename="../../cli.py" line="228"/>
        <source>{name}: no such lesson; the lessons: {names}</source>
        <translation>{name}&#xa0;: aucune leçon de ce nom&#xa0;; les leçons&#xa0;: {names}</translation>
    </message>
    <message>
        <location filename="../../cli.py" line="227"/>
        <source>{name}: names several lessons: {names}</source>
        <translation>{name}&#xa0;: plusieurs leçons commencent ainsi&#xa0;: {names}</translation>
    </message>
</context>
<context>
    <name>DeflectionPlot</name>
    <message>
        <location filename="../plots.py" line="34"/>
        <source>look angle ψ (°), 180 = at the hole</source>
        <translation>angle de visée ψ (°), 180 = le trou</translation>
    </message>
    <message>
        <location filename="../plots.py" line="67"/>
        <source>Flat spacetime: φ∞ = ψ</source>
        <translation>Espace-temps plat&#xa0;: φ∞ = ψ</translation>
    </message>
    <message>
        <location filename="../plots.py" line="69"/>
        <source>Light bending off: φ∞ = ψ</source>
        <translation>Déviation de la lumière désactivée&#xa0;: φ∞ = ψ</translation>
    </message>
    <message>
        <location filename="../plots.py" line="70"/>
        <source>Deflection at r = {r} M</source>
        <translation>Déviation à r = {r} M</translation>
    </message>
    <message>
        <location filename="../plots.py" line="83"/>
        <source>sky azimuth φ∞ (°)</source>
        <translation>azimut sur le ciel φ∞ (°)</translation>
    </message>
    <message>
        <location filename="../plots.py" line="88"/>
        <source>straight rays: φ∞ = ψ</source>
        <translation>rayons rectilignes&#xa0;: φ∞ = ψ</translation>
    </message>
    <message>
        <location filename="../plots.py" line="89"/>
        <source>from our sky</source>
        <translation>depuis notre ciel</translation>
    </message>
    <message>
        <location filename="../plots.py" line="90"/>
        <source>from the other universe</source>
        <translation>depuis l&apos;autre univers</translation>
    </message>
    <message>
        <location filename="../plots.py" line="105"/>
        <source>look angle ψ (°)</source>
        <translation>angle de visée ψ (°)</translation>
    </message>
</context>
<context>
    <name>EditorPanel</name>
    <message>
        <location filename="../editor.py" line="261"/>
        <source>Lesson title</source>
        <translation>Titre de la leçon</translation>
    </message>
    <message>
        <location filename="../editor.py" line="262"/>
        <source>Summary</source>
        <translation>Résumé</translation>
    </message>
    <message>
        <location filename="../editor.py" line="265"/>
        <source>Steps of the lesson being written</source>
        <translation>Étapes de la leçon en cours d&apos;écriture</translation>
    </message>
    <message>
        <location filename="../editor.py" line="267"/>
        <location filename="../editor.py" line="279"/>
        <source>Add this view as a step</source>
        <translation>Ajouter cette vue comme étape</translation>
    </message>
    <message>
        <location filename="../editor.py" line="270"/>
        <location filename="../editor.py" line="292"/>
        <source>Undo</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location filename="../editor.py" line="273"/>
        <location filename="../editor.py" line="293"/>
        <source>Redo</source>
        <translation>Rétablir</translation>
    </message>
    <message>
        <location filename="../editor.py" line="281"/>
        <source>Start from the lesson shown</source>
        <translation>Partir de la leçon affichée</translation>
    </message>
    <message>
        <location filename="../editor.py" line="282"/>
        <source>Its steps, words, questions and tasks, to adapt: saved as a new file</source>
        <translation>Ses étapes, textes, questions et tâches, à adapter&#xa0;: enregistrée dans un nouveau fichier</translation>
    </message>
    <message>
        <location filename="../editor.py" line="283"/>
        <source>Take this view</source>
        <translation>Prendre cette vue</translation>
    </message>
    <message>
        <location filename="../editor.py" line="284"/>
        <source>The chosen step shows the view as it is now</source>
        <translation>L&apos;étape choisie montre la vue telle qu&apos;elle est maintenant</translation>
    </message>
    <message>
        <location filename="../editor.py" line="286"/>
        <source>Move the step up</source>
        <translation>Monter l&apos;étape</translation>
    </message>
    <message>
        <location filename="../editor.py" line="288"/>
        <source>Move the step down</source>
        <translation>Descendre l&apos;étape</translation>
    </message>
    <message>
        <location filename="../editor.py" line="289"/>
        <source>Duplicate</source>
        <translation>Dupliquer</translation>
    </message>
    <message>
        <location filename="../editor.py" line="291"/>
        <source>Delete</source>
        <translation>Supprimer</translation>
    </message>
    <message>
        <location filename="../editor.py" line="302"/>
        <location filename="../editor.py" line="325"/>
        <source>Narration</source>
        <translation>Récit</translation>
    </message>
    <message>
        <location filename="../editor.py" line="304"/>
        <location filename="../editor.py" line="326"/>
        <source>Teacher note</source>
        <translation>Note pour l&apos;enseignant</translation>
    </message>
    <message>
        <location filename="../editor.py" line="315"/>
        <source>Insert a number</source>
        <translation>Insérer un nombre</translation>
    </message>
    <message>
        <location filename="../editor.py" line="316"/>
        <source>A placeholder at the cursor: the number this step&apos;s scene gives, never stale</source>
        <translation>Un paramètre au curseur&#xa0;: le nombre que donne la scène de l&apos;étape, jamais périmé</translation>
    </message>
    <message>
        <location filename="../editor.py" line="319"/>
        <source>Image angle: click it</source>
        <translation>Angle d&apos;une image&#xa0;: cliquez-la</translation>
    </message>
    <message>
        <location filename="../editor.py" line="320"/>
        <source>Click a star&apos;s image on the view: the placeholder of its angle from the centre goes to the cursor</source>
        <translation>Cliquez l&apos;image d&apos;une étoile sur la vue&#xa0;: le paramètre de son angle au centre va au curseur</translation>
    </message>
    <message>
        <location filename="../editor.py" line="323"/>
        <source>Step title</source>
        <translation>Titre de l&apos;étape</translation>
    </message>
    <message>
        <location filename="../editor.py" line="324"/>
        <source>Caption</source>
        <translation>Légende</translation>
    </message>
    <message>
        <location filename="../editor.py" line="333"/>
        <source>Questions and find-it tasks of the step</source>
        <translation>Questions et tâches à trouver de l&apos;étape</translation>
    </message>
    <message>
        <location filename="../editor.py" line="335"/>
        <source>Choice question…</source>
        <translation>Question à choix…</translation>
    </message>
    <message>
        <location filename="../editor.py" line="336"/>
        <source>Number question…</source>
        <translation>Question numérique…</translation>
    </message>
    <message>
        <location filename="../editor.py" line="337"/>
        <source>Find-it task: click it…</source>
        <translation>Tâche à trouver&#xa0;: cliquez-la…</translation>
    </message>
    <message>
        <location filename="../editor.py" line="338"/>
        <source>Then click on the view what the student is to find: a star&apos;s image, a ring or the silhouette&apos;s edge</source>
        <translation>Puis cliquez sur la vue ce que l&apos;élève doit trouver&#xa0;: l&apos;image d&apos;une étoile, un anneau ou le bord de la silhouette</translation>
    </message>
    <message>
        <location filename="../editor.py" line="340"/>
        <source>Remove</source>
        <translation>Retirer</translation>
    </message>
    <message>
        <location filename="../editor.py" line="350"/>
        <source>Proper time at the end of the animation</source>
        <translation>Temps propre à la fin de l&apos;animation</translation>
    </message>
    <message>
        <location filename="../editor.py" line="355"/>
        <source>Length of the animation in seconds</source>
        <translation>Durée de l&apos;animation en secondes</translation>
    </message>
    <message>
        <location filename="../editor.py" line="356"/>
        <source>Animate</source>
        <translation>Animer</translation>
    </message>
    <message>
        <location filename="../editor.py" line="357"/>
        <source>Still</source>
        <translation>Fixe</translation>
    </message>
    <message>
        <location filename="../editor.py" line="359"/>
        <source>τ from now to</source>
        <translation>τ d&apos;ici à</translation>
    </message>
    <message>
        <location filename="../editor.py" line="365"/>
        <source>Save…</source>
        <translation>Enregistrer…</translation>
    </message>
    <message>
        <location filename="../editor.py" line="366"/>
        <source>Save a copy in my lessons</source>
        <translation>Enregistrer une copie dans mes leçons</translation>
    </message>
    <message>
        <location filename="../editor.py" line="367"/>
        <source>Present it</source>
        <translation>La présenter</translation>
    </message>
    <message>
        <location filename="../editor.py" line="368"/>
        <source>Open the saved lesson in the lesson panel, as a student sees it</source>
        <translation>Ouvrir la leçon enregistrée dans le panneau des leçons, comme un élève la voit</translation>
    </message>
    <message>
        <location filename="../editor.py" line="369"/>
        <source>Check</source>
        <translation>Contrôler</translation>
    </message>
    <message>
        <location filename="../editor.py" line="370"/>
        <source>What relviz lessons check says of the lesson as it would be saved</source>
        <translation>Ce que relviz lessons check dit de la leçon telle qu&apos;elle serait enregistrée</translation>
    </message>
    <message>
        <location filename="../editor.py" line="373"/>
        <source>The check&apos;s report</source>
        <translation>Le rapport de la vérification</translation>
    </message>
    <message>
        <location filename="../editor.py" line="395"/>
        <source>Questions and find-it tasks</source>
        <translation>Questions et tâches à trouver</translation>
    </message>
    <message>
        <location filename="../editor.py" line="431"/>
        <source>{number}. {title}</source>
        <translation>{number}. {title}</translation>
    </message>
    <message>
        <location filename="../editor.py" line="461"/>
        <source>Number</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <location filename="../editor.py" line="461"/>
        <source>Choice</source>
        <translation>Choix</translation>
    </message>
    <message>
        <location filename="../editor.py" line="464"/>
        <source>Find it: {prompt}</source>
        <translation>À trouver&#xa0;: {prompt}</translation>
    </message>
    <message>
        <location filename="../editor.py" line="503"/>
        <source>Step {number} added: write its narration.</source>
        <translation>Étape {number} ajoutée&#xa0;: écrivez son récit.</translation>
    </message>
    <message>
        <location filename="../editor.py" line="563"/>
        <source>Click on the view: a star&apos;s image, a ring or the silhouette&apos;s edge.</source>
        <translation>Cliquez sur la vue&#xa0;: l&apos;image d&apos;une étoile, un anneau ou le bord de la silhouette.</translation>
    </message>
    <message>
        <location filename="../editor.py" line="564"/>
        <source>Click on a star&apos;s image in the view: its angle from the centre goes into the text.</source>
        <translation>Cliquez l&apos;image d&apos;une étoile dans la vue&#xa0;: son angle au centre va dans le texte.</translation>
    </message>
    <message>
        <location filename="../editor.py" line="572"/>
        <source>Nothing to find there: click closer to a star&apos;s image, a ring or an edge.</source>
        <translation>Rien à trouver là&#xa0;: cliquez plus près de l&apos;image d&apos;une étoile, d&apos;un anneau ou d&apos;un bord.</translation>
    </message>
    <message>
        <location filename="../editor.py" line="582"/>
        <source>{name} is {value} in this step&apos;s scene; it follows the scene when it changes.</source>
        <translation>{name} vaut {value} dans la scène de l&apos;étape&#xa0;; il suit la scène quand elle change.</translation>
    </message>
    <message>
        <location filename="../editor.py" line="608"/>
        <location filename="../editor.py" line="622"/>
        <source>Could not write {path}: {error}</source>
        <translation>Impossible d&apos;écrire {path}&#xa0;: {error}</translation>
    </message>
    <message>
        <location filename="../editor.py" line="613"/>
        <source>Saved to {path}</source>
        <translation>Enregistrée dans {path}</translation>
    </message>
    <message>
        <location filename="../editor.py" line="631"/>
        <source>Save lesson</source>
        <translation>Enregistrer la leçon</translation>
    </message>
    <message>
        <location filename="../editor.py" line="631"/>
        <source>Lessons (*.toml)</source>
        <translation>Leçons (*.toml)</translation>
    </message>
    <message>
        <location filename="../editor.py" line="642"/>
        <source>Checked as it would be saved: the report is below.</source>
        <translation>Vérifiée telle qu&apos;elle serait enregistrée&#xa0;: le rapport est ci-dessous.</translation>
    </message>
    <message>
        <location filename="../editor.py" line="663"/>
        <source>No lesson is shown: choose one in the lesson panel first.</source>
        <translation>Aucune leçon n&apos;est affichée&#xa0;: choisissez-en une dans le panneau des leçons.</translation>
    </message>
    <message>
        <location filename="../editor.py" line="671"/>
        <source>Writing on from {title}: save it as a file of your own.</source>
        <translation>À partir de {title}&#xa0;: enregistrez-la dans un fichier à vous.</translation>
    </message>
</context>
<context>
    <name>Effect</name>
    <message>
        <location filename="../effects_panel.py" line="26"/>
        <source>Aberration</source>
        <translation>Aberration</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="27"/>
        <source>Doppler shift</source>
        <translation>Décalage Doppler</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="28"/>
        <source>Intensity</source>
        <translation>Intensité</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="29"/>
        <source>Light bending</source>
        <translation>Déviation de la lumière</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="30"/>
        <source>Gravitational shift</source>
        <translation>Décalage gravitationnel</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="31"/>
        <source>Amplification</source>
        <translation>Amplification</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="34"/>
        <source>Your motion crowds the sky toward where you are going.</source>
        <translation>Votre mouvement resserre le ciel vers là où vous allez.</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="35"/>
        <source>Light ahead of you turns bluer, light behind you redder.</source>
        <translation>La lumière devant vous bleuit, celle de derrière rougit.</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="36"/>
        <source>Beaming: brightness follows the shift as (1 + z)⁻⁴; off, only colours change.</source>
        <translation>Effet de phare&#xa0;: l&apos;éclat suit le décalage comme (1 + z)⁻⁴&#xa0;; désactivé, seules les couleurs changent.</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="38"/>
        <source>Light rays bend: the black silhouette, the Einstein ring, ghost images.</source>
        <translation>Les rayons lumineux se courbent&#xa0;: silhouette noire, anneau d&apos;Einstein, images fantômes.</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="39"/>
        <source>Light falling toward the hole gains energy and turns bluer.</source>
        <translation>La lumière qui tombe vers le trou gagne de l&apos;énergie et bleuit.</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="40"/>
        <source>Lensing focuses starlight: each star image is brightened by f.</source>
        <translation>La lentille concentre la lumière des étoiles&#xa0;: chaque image d&apos;étoile est amplifiée d&apos;un facteur f.</translation>
    </message>
</context>
<context>
    <name>EffectInText</name>
    <message>
        <location filename="../overlay.py" line="42"/>
        <source>aberration</source>
        <translation>aberration</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="43"/>
        <source>Doppler shift</source>
        <translation>décalage Doppler</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="44"/>
        <source>intensity</source>
        <translation>intensité</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="45"/>
        <source>light bending</source>
        <translation>déviation de la lumière</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="46"/>
        <source>gravitational shift</source>
        <translation>décalage gravitationnel</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="47"/>
        <source>amplification</source>
        <translation>amplification</translation>
    </message>
</context>
<context>
    <name>EffectsPanel</name>
    <message>
        <location filename="../effects_panel.py" line="72"/>
        <source>Flat, no black hole</source>
        <translation>Plat, sans trou noir</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="74"/>
        <source>Eternal black hole</source>
        <translation>Trou noir éternel</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="75"/>
        <source>Black hole from collapse</source>
        <translation>Trou noir issu d&apos;un effondrement</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="100"/>
        <source>All off</source>
        <translation>Tout désactiver</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="122"/>
        <source>Spacetime</source>
        <translation>Espace-temps</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="127"/>
        <source>Sky</source>
        <translation>Ciel</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="128"/>
        <source>Display</source>
        <translation>Affichage</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="167"/>
        <source>No black hole in flat spacetime: nothing for this effect to act on</source>
        <translation>Pas de trou noir en espace-temps plat&#xa0;: cet effet n&apos;a rien sur quoi agir</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="171"/>
        <source>Start again: all off</source>
        <translation>Recommencer&#xa0;: tout désactiver</translation>
    </message>
    <message>
        <location filename="../effects_panel.py" line="174"/>
        <source>Next: {effect}</source>
        <translation>Puis&#xa0;: {effect}</translation>
    </message>
</context>
<context>
    <name>Field</name>
    <message>
        <location filename="../controls.py" line="38"/>
        <source>mass</source>
        <translation>masse</translation>
    </message>
    <message>
        <location filename="../controls.py" line="39"/>
        <source>extension</source>
        <translation>extension</translation>
    </message>
    <message>
        <location filename="../controls.py" line="40"/>
        <source>white hole temperature</source>
        <translation>température du trou blanc</translation>
    </message>
    <message>
        <location filename="../controls.py" line="41"/>
        <source>motion</source>
        <translation>mouvement</translation>
    </message>
    <message>
        <location filename="../controls.py" line="42"/>
        <source>r</source>
        <translation>r</translation>
    </message>
    <message>
        <location filename="../controls.py" line="43"/>
        <source>tau</source>
        <translation>τ</translation>
    </message>
    <message>
        <location filename="../controls.py" line="44"/>
        <source>r0</source>
        <translation>r0</translation>
    </message>
    <message>
        <location filename="../controls.py" line="45"/>
        <source>r periastron</source>
        <translation>r du périastre</translation>
    </message>
    <message>
        <location filename="../controls.py" line="46"/>
        <source>v infinity</source>
        <translation>v à l&apos;infini</translation>
    </message>
    <message>
        <location filename="../controls.py" line="47"/>
        <source>energy</source>
        <translation>énergie</translation>
    </message>
    <message>
        <location filename="../controls.py" line="48"/>
        <source>angular momentum</source>
        <translation>moment cinétique</translation>
    </message>
    <message>
        <location filename="../controls.py" line="49"/>
        <source>direction</source>
        <translation>sens</translation>
    </message>
    <message>
        <location filename="../controls.py" line="50"/>
        <source>speed</source>
        <translation>vitesse</translation>
    </message>
    <message>
        <location filename="../controls.py" line="51"/>
        <source>longitude</source>
        <translation>longitude</translation>
    </message>
    <message>
        <location filename="../controls.py" line="52"/>
        <source>latitude</source>
        <translation>latitude</translation>
    </message>
    <message>
        <location filename="../controls.py" line="53"/>
        <source>heading</source>
        <translation>cap</translation>
    </message>
    <message>
        <location filename="../controls.py" line="54"/>
        <source>look</source>
        <translation>regard</translation>
    </message>
    <message>
        <location filename="../controls.py" line="55"/>
        <source>yaw</source>
        <translation>lacet</translation>
    </message>
    <message>
        <location filename="../controls.py" line="56"/>
        <source>pitch</source>
        <translation>tangage</translation>
    </message>
    <message>
        <location filename="../controls.py" line="57"/>
        <source>roll</source>
        <translation>roulis</translation>
    </message>
    <message>
        <location filename="../controls.py" line="58"/>
        <source>fov</source>
        <translation>ouverture</translation>
    </message>
    <message>
        <location filename="../controls.py" line="59"/>
        <source>projection</source>
        <translation>projection</translation>
    </message>
    <message>
        <location filename="../controls.py" line="60"/>
        <source>aberration</source>
        <translation>aberration</translation>
    </message>
    <message>
        <location filename="../controls.py" line="61"/>
        <source>doppler</source>
        <translation>décalage Doppler</translation>
    </message>
    <message>
        <location filename="../controls.py" line="62"/>
        <source>intensity</source>
        <translation>intensité</translation>
    </message>
    <message>
        <location filename="../controls.py" line="63"/>
        <source>lensing</source>
        <translation>déviation de la lumière</translation>
    </message>
    <message>
        <location filename="../controls.py" line="64"/>
        <source>gravitational shift</source>
        <translation>décalage gravitationnel</translation>
    </message>
    <message>
        <location filename="../controls.py" line="65"/>
        <source>amplification</source>
        <translation>amplification</translation>
    </message>
    <message>
        <location filename="../controls.py" line="66"/>
        <source>background</source>
        <translation>fond du ciel</translation>
    </message>
    <message>
        <location filename="../controls.py" line="67"/>
        <source>stars</source>
        <translation>étoiles</translation>
    </message>
    <message>
        <location filename="../controls.py" line="68"/>
        <source>star magnitude limit</source>
        <translation>magnitude limite</translation>
    </message>
    <message>
        <location filename="../controls.py" line="69"/>
        <source>temperature</source>
        <translation>température</translation>
    </message>
    <message>
        <location filename="../controls.py" line="70"/>
        <source>exposure</source>
        <translation>exposition</translation>
    </message>
    <message>
        <location filename="../controls.py" line="71"/>
        <source>amplification map</source>
        <translation>carte d&apos;amplification</translation>
    </message>
    <message>
        <location filename="../controls.py" line="72"/>
        <source>supersample</source>
        <translation>suréchantillonnage</translation>
    </message>
</context>
<context>
    <name>FieldControl</name>
    <message>
        <location filename="../controls.py" line="172"/>
        <source>{key}: {doc} (allowed: {allowed})</source>
        <translation>{key}&#xa0;: {doc} (valeurs permises&#xa0;: {allowed})</translation>
    </message>
</context>
<context>
    <name>FieldDoc</name>
    <message>
        <location filename="../controls.py" line="75"/>
        <source>mass M of the hole; 0 is flat spacetime</source>
        <translation>masse M du trou&#x202f;; 0 donne l&apos;espace-temps plat</translation>
    </message>
    <message>
        <location filename="../controls.py" line="76"/>
        <source>collapse: past-horizon rays are black (the star that collapsed); maximal: the full analytic extension, with region III&apos;s own sky and a glowing white hole</source>
        <translation>effondrement&#xa0;: les rayons venus de l&apos;horizon passé sont noirs (l&apos;étoile qui s&apos;est effondrée)&#x202f;; maximale&#xa0;: l&apos;extension analytique complète, avec le ciel propre de la région III et un trou blanc lumineux</translation>
    </message>
    <message>
        <location filename="../controls.py" line="79"/>
        <source>black-body temperature of the white hole (maximal extension)</source>
        <translation>température de corps noir du trou blanc (extension maximale)</translation>
    </message>
    <message>
        <location filename="../controls.py" line="81"/>
        <source>trajectory: at rest; radial fall from rest at infinity; radial fall from rest at r0; circular orbit; E = 1 orbit of periastron r_periastron; orbit of speed v_infinity at infinity and periastron r_periastron; geodesic of energy and angular_momentum through r; uniform motion at speed in flat spacetime</source>
        <translation>trajectoire&#xa0;: au repos&#x202f;; chute radiale depuis le repos à l&apos;infini&#x202f;; chute radiale depuis le repos en r0&#x202f;; orbite circulaire&#x202f;; orbite E = 1 de périastre r_periastron&#x202f;; orbite de vitesse v_infinity à l&apos;infini et de périastre r_periastron&#x202f;; géodésique d&apos;énergie energy et de moment cinétique angular_momentum passant par r&#x202f;; mouvement uniforme à la vitesse speed en espace-temps plat</translation>
    </message>
    <message>
        <location filename="../controls.py" line="86"/>
        <source>Schwarzschild radius r at τ = 0 (static, free-fall, circular, geodesic)</source>
        <translation>coordonnée radiale de Schwarzschild r en τ = 0 (statique, chute libre, circulaire, géodésique)</translation>
    </message>
    <message>
        <location filename="../controls.py" line="87"/>
        <source>proper time along the trajectory, from its τ = 0 event</source>
        <translation>temps propre le long de la trajectoire, compté depuis son événement τ = 0</translation>
    </message>
    <message>
        <location filename="../controls.py" line="88"/>
        <source>radius of rest where free-fall-from starts</source>
        <translation>rayon de repos d&apos;où part la chute libre depuis r0</translation>
    </message>
    <message>
        <location filename="../controls.py" line="89"/>
        <source>periastron of the parabolic and hyperbolic orbits</source>
        <translation>périastre des orbites parabolique et hyperbolique</translation>
    </message>
    <message>
        <location filename="../controls.py" line="90"/>
        <source>speed at infinity of the hyperbolic orbit</source>
        <translation>vitesse à l&apos;infini de l&apos;orbite hyperbolique</translation>
    </message>
    <message>
        <location filename="../controls.py" line="91"/>
        <source>energy per unit mass E of the geodesic</source>
        <translation>énergie par unité de masse E de la géodésique</translation>
    </message>
    <message>
        <location filename="../controls.py" line="92"/>
        <source>angular momentum per unit mass L of the geodesic</source>
        <translation>moment cinétique par unité de masse L de la géodésique</translation>
    </message>
    <message>
        <location filename="../controls.py" line="93"/>
        <source>whether the geodesic moves inward or outward at r</source>
        <translation>si la géodésique va vers l&apos;intérieur ou vers l&apos;extérieur en r</translation>
    </message>
    <message>
        <location filename="../controls.py" line="94"/>
        <source>speed of the uniform motion</source>
        <translation>vitesse du mouvement uniforme</translation>
    </message>
    <message>
        <location filename="../controls.py" line="95"/>
        <source>sky longitude of the outward radial direction e_r at τ = 0</source>
        <translation>longitude sur le ciel de la direction radiale sortante e_r en τ = 0</translation>
    </message>
    <message>
        <location filename="../controls.py" line="96"/>
        <source>sky latitude of the outward radial direction e_r at τ = 0</source>
        <translation>latitude sur le ciel de la direction radiale sortante e_r en τ = 0</translation>
    </message>
    <message>
        <location filename="../controls.py" line="97"/>
        <source>direction of e_t (the motion, the orbital plane) on the sky at e_r: 0 = toward increasing longitude, 90 = toward the north pole</source>
        <translation>direction de e_t (le mouvement, le plan de l&apos;orbite) sur le ciel en e_r&#xa0;: 0 = vers les longitudes croissantes, 90 = vers le pôle nord</translation>
    </message>
    <message>
        <location filename="../controls.py" line="100"/>
        <source>named view: at the hole (-e_r), away from it, along the motion, against it, or sideways to it (up is the orbit normal e_n)</source>
        <translation>vue nommée&#xa0;: vers le trou (-e_r), à l&apos;opposé, dans le sens du mouvement, à contresens, ou de côté (le haut est la normale à l&apos;orbite e_n)</translation>
    </message>
    <message>
        <location filename="../controls.py" line="103"/>
        <source>turns the view right about the camera&apos;s up axis</source>
        <translation>tourne la vue vers la droite autour de l&apos;axe vertical de la caméra</translation>
    </message>
    <message>
        <location filename="../controls.py" line="104"/>
        <source>tilts the view up about its right axis, after the yaw</source>
        <translation>incline la vue vers le haut autour de son axe horizontal, après le lacet</translation>
    </message>
    <message>
        <location filename="../controls.py" line="105"/>
        <source>turns the camera clockwise about the view axis, last</source>
        <translation>tourne la caméra dans le sens horaire autour de l&apos;axe de visée, en dernier</translation>
    </message>
    <message>
        <location filename="../controls.py" line="106"/>
        <source>full horizontal opening angle (its upper bound depends on projection)</source>
        <translation>angle d&apos;ouverture horizontal total (sa borne supérieure dépend de la projection)</translation>
    </message>
    <message>
        <location filename="../controls.py" line="107"/>
        <source>stereographic keeps the silhouette a circle; rectilinear is the perspective view</source>
        <translation>la projection stéréographique garde la silhouette circulaire&#x202f;; la rectiligne est la vue en perspective</translation>
    </message>
    <message>
        <location filename="../controls.py" line="109"/>
        <source>off: view directions are the reference frame&apos;s</source>
        <translation>désactivée&#xa0;: les directions de visée sont celles de l&apos;observateur de référence</translation>
    </message>
    <message>
        <location filename="../controls.py" line="110"/>
        <source>off: the kinetic part of the frequency shift is 1</source>
        <translation>désactivé&#xa0;: la part cinématique du décalage de fréquence vaut 1</translation>
    </message>
    <message>
        <location filename="../controls.py" line="111"/>
        <source>on: bolometric intensity scales as (1 + z)^-4; off: only the colour shifts</source>
        <translation>activée&#xa0;: l&apos;intensité bolométrique varie comme (1 + z)^-4&#x202f;; désactivée&#xa0;: seule la couleur change</translation>
    </message>
    <message>
        <location filename="../controls.py" line="113"/>
        <source>off: light travels in straight lines and no silhouette is drawn</source>
        <translation>désactivée&#xa0;: la lumière se propage en ligne droite et aucune silhouette n&apos;est dessinée</translation>
    </message>
    <message>
        <location filename="../controls.py" line="114"/>
        <source>off: the gravitational part of the frequency shift is 1</source>
        <translation>désactivé&#xa0;: la part gravitationnelle du décalage de fréquence vaut 1</translation>
    </message>
    <message>
        <location filename="../controls.py" line="115"/>
        <source>stars&apos; flux scales by the solid-angle ratio f of each image</source>
        <translation>le flux des étoiles est multiplié par le rapport d&apos;angles solides f de chaque image</translation>
    </message>
    <message>
        <location filename="../controls.py" line="116"/>
        <source>the paper&apos;s 5° checkerboard, the Milky Way panorama, a uniform black body, or black</source>
        <translation>le damier de 5° de l&apos;article, le panorama de la Voie lactée, un corps noir uniforme, ou du noir</translation>
    </message>
    <message>
        <location filename="../controls.py" line="118"/>
        <source>draw the catalogue stars as point sources</source>
        <translation>dessine les étoiles du catalogue comme des sources ponctuelles</translation>
    </message>
    <message>
        <location filename="../controls.py" line="119"/>
        <source>faintest V magnitude of the stars drawn</source>
        <translation>magnitude V des étoiles les plus faibles dessinées</translation>
    </message>
    <message>
        <location filename="../controls.py" line="120"/>
        <source>black-body temperature of the uniform sky and the checkerboard</source>
        <translation>température de corps noir du ciel uniforme et du damier</translation>
    </message>
    <message>
        <location filename="../controls.py" line="121"/>
        <source>brightness multiplier before tone mapping</source>
        <translation>facteur de luminosité avant la compression des tons</translation>
    </message>
    <message>
        <location filename="../controls.py" line="122"/>
        <source>multiply the sky by the amplification f (paper Fig. 8)</source>
        <translation>multiplie le ciel par l&apos;amplification f (figure 8 de l&apos;article)</translation>
    </message>
    <message>
        <location filename="../controls.py" line="123"/>
        <source>samples per pixel along each axis</source>
        <translation>échantillons par pixel selon chaque axe</translation>
    </message>
</context>
<context>
    <name>FieldSpec</name>
    <message>
        <location filename="../controls.py" line="152"/>
        <source>true, false</source>
        <translation>oui, non</translation>
    </message>
    <message>
        <location filename="../controls.py" line="152"/>
        <source>any text</source>
        <translation>tout texte</translation>
    </message>
    <message>
        <location filename="../controls.py" line="153"/>
        <source>any finite number</source>
        <translation>tout nombre fini</translation>
    </message>
</context>
<context>
    <name>KeysHelp</name>
    <message>
        <location filename="../window.py" line="203"/>
        <source>Mouse and keys</source>
        <translation>Souris et touches</translation>
    </message>
</context>
<context>
    <name>LessonPanel</name>
    <message>
        <location filename="../lesson_panel.py" line="57"/>
        <source>For schools (ages 14–18), without formulas</source>
        <translation>Pour le collège et le lycée (14–18 ans), sans formules</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="328"/>
        <source>Lesson</source>
        <translation>Leçon</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="329"/>
        <source>Choose a lesson; it opens where you left it</source>
        <translation>Choisissez une leçon&#xa0;; elle s&apos;ouvre là où vous l&apos;avez laissée</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="333"/>
        <source>Choose a lesson</source>
        <translation>Choisissez une leçon</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="341"/>
        <source>Step text</source>
        <translation>Texte de l&apos;étape</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="344"/>
        <source>Glossary entry</source>
        <translation>Entrée du glossaire</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="348"/>
        <source>Teacher note</source>
        <translation>Note pour l&apos;enseignant</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="350"/>
        <source>Progress in this lesson</source>
        <translation>Progression dans cette leçon</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="359"/>
        <source>Text</source>
        <translation>Texte</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="360"/>
        <source>Questions</source>
        <translation>Questions</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="361"/>
        <source>Teacher</source>
        <translation>Enseignant</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="365"/>
        <source>Step text, questions and teacher notes</source>
        <translation>Texte de l&apos;étape, questions et notes pour l&apos;enseignant</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="366"/>
        <source>Previous</source>
        <translation>Précédente</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="366"/>
        <source>Previous step</source>
        <translation>Étape précédente</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="368"/>
        <source>Next</source>
        <translation>Suivante</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="368"/>
        <source>Next step</source>
        <translation>Étape suivante</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="371"/>
        <source>Play the step&apos;s animation</source>
        <translation>Lancer l&apos;animation de l&apos;étape</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="375"/>
        <source>Restart this step from its start</source>
        <translation>Reprendre cette étape depuis son début</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="376"/>
        <source>Restart step</source>
        <translation>Reprendre l&apos;étape</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="379"/>
        <source>Teacher notes</source>
        <translation>Notes pour l&apos;enseignant</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="382"/>
        <source>Reset progress (forget every answer, task and step done)</source>
        <translation>Remettre à zéro la progression (oublier réponses, tâches et étapes faites)</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="386"/>
        <source>More: teacher notes, reset progress</source>
        <translation>Plus&#xa0;: notes pour l&apos;enseignant, remise à zéro de la progression</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="387"/>
        <source>Teacher notes, reset progress</source>
        <translation>Notes pour l&apos;enseignant, remise à zéro de la progression</translation>
    </message>
    <message>
        <source>Step {number} of {count}:  {title}</source>
        <translation type="vanished">Étape {number} sur {count}&#xa0;:  {title}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="429"/>
        <source>{name} (cannot be read)</source>
        <translation>{name} (illisible)</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="448"/>
        <source>My lessons</source>
        <translation>Mes leçons</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="502"/>
        <source>No lesson</source>
        <translation>Aucune leçon</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="517"/>
        <source>This lesson cannot be read</source>
        <translation>Cette leçon ne peut pas être lue</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="553"/>
        <source>{lesson}, step {number} of {count}: {title}.</source>
        <translation>{lesson}, étape {number} sur {count}&#xa0;: {title}.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="559"/>
        <source>Predict first: answer the question below. The step&apos;s view and its text follow your answer.</source>
        <translation>Prédisez d&apos;abord&#xa0;: répondez à la question ci-dessous. La vue de l&apos;étape et son texte suivront votre réponse.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="564"/>
        <source>No teacher note for this step.</source>
        <translation>Pas de note pour l&apos;enseignant à cette étape.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="660"/>
        <source>Questions ({count})</source>
        <translation>Questions ({count})</translation>
    </message>
    <message>
        <source>Done in this lesson: {seen} of {steps} steps seen, {answered} of {questions} questions, {found} of {tasks} tasks.</source>
        <translation type="vanished">Fait dans cette leçon&#xa0;: étapes vues {seen}/{steps}, questions {answered}/{questions}, tâches {found}/{tasks}.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="742"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="743"/>
        <source>Play ({seconds} s)</source>
        <translation>Lecture ({seconds}&#xa0;s)</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="414"/>
        <source>Step {number} of {count}: {title}</source>
        <translation>Étape {number} sur {count}&#xa0;: {title}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="670"/>
        <source>Reset progress</source>
        <translation>Effacer la progression</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="671"/>
        <source>Forget every answer, task and step done, in every lesson? This cannot be undone.</source>
        <translation>Oublier toutes les réponses, tâches et étapes faites, dans toutes les leçons&#xa0;? Impossible de revenir en arrière.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="720"/>
        <source>Done in this lesson: steps seen {seen} of {steps}, questions {answered} of {questions}, find-it tasks {found} of {tasks}.</source>
        <translation>Fait dans cette leçon&#xa0;: étapes vues {seen}/{steps}, questions {answered}/{questions}, tâches {found}/{tasks}.</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <location filename="../window.py" line="78"/>
        <source>Play / pause the step&apos;s animation (proper time where it has none)</source>
        <translation>Lecture / pause de l&apos;animation de l&apos;étape (le temps propre si elle n&apos;en a pas)</translation>
    </message>
    <message>
        <location filename="../window.py" line="80"/>
        <source>{effect} on / off</source>
        <translation>{effect}&#xa0;: activer / désactiver</translation>
    </message>
    <message>
        <location filename="../window.py" line="82"/>
        <source>All effects off</source>
        <translation>Désactiver tous les effets</translation>
    </message>
    <message>
        <location filename="../window.py" line="83"/>
        <source>Next effect</source>
        <translation>Effet suivant</translation>
    </message>
    <message>
        <source>Divide the view: without / with the effect switched on last</source>
        <translation type="vanished">Partager la vue&#xa0;: sans / avec le dernier effet activé</translation>
    </message>
    <message>
        <location filename="../window.py" line="86"/>
        <source>Labels: names at each image, silhouette, Einstein ring, angle scale</source>
        <translation>Étiquettes&#xa0;: noms sur chaque image, silhouette, anneau d&apos;Einstein, échelle des angles</translation>
    </message>
    <message>
        <location filename="../window.py" line="88"/>
        <source>Larger caption and panel text</source>
        <translation>Légende et texte des panneaux plus grands</translation>
    </message>
    <message>
        <location filename="../window.py" line="89"/>
        <source>Smaller caption and panel text</source>
        <translation>Légende et texte des panneaux plus petits</translation>
    </message>
    <message>
        <location filename="../window.py" line="90"/>
        <source>Restart the step</source>
        <translation>Recommencer l&apos;étape</translation>
    </message>
    <message>
        <source>Next step</source>
        <translation type="vanished">Étape suivante</translation>
    </message>
    <message>
        <location filename="../window.py" line="95"/>
        <source>Previous step</source>
        <translation>Étape précédente</translation>
    </message>
    <message>
        <location filename="../window.py" line="100"/>
        <source>Caption and effect strip on / off</source>
        <translation>Afficher / masquer la légende et le bandeau des effets</translation>
    </message>
    <message>
        <location filename="../window.py" line="101"/>
        <source>Blank screen</source>
        <translation>Écran noir</translation>
    </message>
    <message>
        <location filename="../window.py" line="102"/>
        <source>Leave the presentation</source>
        <translation>Quitter la présentation</translation>
    </message>
    <message>
        <location filename="../window.py" line="104"/>
        <source>Play / pause proper time (while presenting: the next step)</source>
        <translation>Lecture / pause du temps propre (en présentation&#xa0;: l&apos;étape suivante)</translation>
    </message>
    <message>
        <location filename="../window.py" line="106"/>
        <source>Hide / show the panels</source>
        <translation>Masquer / afficher les panneaux</translation>
    </message>
    <message>
        <location filename="../window.py" line="107"/>
        <source>Present</source>
        <translation>Présenter</translation>
    </message>
    <message>
        <location filename="../window.py" line="108"/>
        <source>Presenter&apos;s notes: the step&apos;s full text in a window</source>
        <translation>Notes du présentateur&#xa0;: le texte complet de l&apos;étape dans une fenêtre</translation>
    </message>
    <message>
        <location filename="../window.py" line="131"/>
        <source>&lt;b&gt;Mouse&lt;/b&gt;: drag the view to look around; the wheel zooms (field of view). The line under the view tells where the ray under the cursor comes from.</source>
        <translation>&lt;b&gt;Souris&lt;/b&gt;&#xa0;: faites glisser la vue pour regarder autour de vous&#x202f;; la molette zoome (champ de vision). La ligne sous la vue indique d&apos;où vient le rayon sous le curseur.</translation>
    </message>
    <message>
        <location filename="../window.py" line="133"/>
        <source>&lt;b&gt;Presenting&lt;/b&gt; (F5); the keys above still work, but B:</source>
        <translation>&lt;b&gt;En présentation&lt;/b&gt; (F5)&#x202f;; les touches ci-dessus restent actives, sauf B&#xa0;:</translation>
    </message>
    <message>
        <location filename="../window.py" line="398"/>
        <source>Move the mouse over the view to read where its light comes from.</source>
        <translation>Passez la souris sur la vue pour lire d&apos;où vient sa lumière.</translation>
    </message>
    <message>
        <location filename="../window.py" line="416"/>
        <source>Lesson</source>
        <translation>Leçon</translation>
    </message>
    <message>
        <location filename="../window.py" line="417"/>
        <source>Effects</source>
        <translation>Effets</translation>
    </message>
    <message>
        <location filename="../window.py" line="418"/>
        <source>Observer</source>
        <translation>Observateur</translation>
    </message>
    <message>
        <location filename="../window.py" line="419"/>
        <source>Plots</source>
        <translation>Tracés</translation>
    </message>
    <message>
        <location filename="../window.py" line="437"/>
        <source>Write a lesson</source>
        <translation>Écrire une leçon</translation>
    </message>
    <message>
        <location filename="../window.py" line="472"/>
        <source>Choose a lesson above, or open a scene from the File menu.</source>
        <translation>Choisissez une leçon ci-dessus, ou ouvrez une scène depuis le menu Fichier.</translation>
    </message>
    <message>
        <location filename="../window.py" line="759"/>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <location filename="../window.py" line="761"/>
        <source>&amp;Open scene (TOML or PNG)...</source>
        <translation>&amp;Ouvrir une scène (TOML ou PNG)…</translation>
    </message>
    <message>
        <location filename="../window.py" line="762"/>
        <source>Open &amp;lesson...</source>
        <translation>Ouvrir une &amp;leçon...</translation>
    </message>
    <message>
        <location filename="../window.py" line="763"/>
        <source>&amp;Save scene...</source>
        <translation>&amp;Enregistrer la scène…</translation>
    </message>
    <message>
        <location filename="../window.py" line="764"/>
        <source>&amp;Export view (PNG)...</source>
        <translation>E&amp;xporter la vue (PNG)…</translation>
    </message>
    <message>
        <location filename="../window.py" line="765"/>
        <source>Export effect &amp;panel (PNG)...</source>
        <translation>Exporter un &amp;panneau d&apos;effets (PNG)…</translation>
    </message>
    <message>
        <location filename="../window.py" line="771"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location filename="../window.py" line="774"/>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <location filename="../window.py" line="779"/>
        <source>Play / pause proper time</source>
        <translation>Lecture / pause du temps propre</translation>
    </message>
    <message>
        <location filename="../window.py" line="785"/>
        <source>&amp;Panels</source>
        <translation>&amp;Panneaux</translation>
    </message>
    <message>
        <location filename="../window.py" line="789"/>
        <source>Hide / show all panels</source>
        <translation>Masquer / afficher tous les panneaux</translation>
    </message>
    <message>
        <location filename="../window.py" line="795"/>
        <source>Presenter&apos;s &amp;notes (the step&apos;s full text in a window)</source>
        <translation>&amp;Notes du présentateur (le texte complet de l&apos;étape dans une fenêtre)</translation>
    </message>
    <message>
        <location filename="../window.py" line="801"/>
        <source>&amp;Write a lesson (record steps from the view)</source>
        <translation>É&amp;crire une leçon (enregistrer des étapes depuis la vue)</translation>
    </message>
    <message>
        <location filename="../window.py" line="807"/>
        <source>&amp;Present (view full screen, caption)</source>
        <translation>P&amp;résenter (vue en plein écran, légende)</translation>
    </message>
    <message>
        <location filename="../window.py" line="827"/>
        <source>E&amp;ffects</source>
        <translation>&amp;Effets</translation>
    </message>
    <message>
        <location filename="../window.py" line="839"/>
        <source>&amp;Help</source>
        <translation>A&amp;ide</translation>
    </message>
    <message>
        <location filename="../window.py" line="841"/>
        <source>Mouse and keys</source>
        <translation>Souris et touches</translation>
    </message>
    <message>
        <location filename="../window.py" line="842"/>
        <location filename="../window.py" line="848"/>
        <source>About relviz</source>
        <translation>À propos de relviz</translation>
    </message>
    <message>
        <location filename="../window.py" line="855"/>
        <source>relviz {version}: what an observer really sees near a Schwarzschild black hole, after A. Riazuelo, Seeing relativity I (arXiv:1511.06025).</source>
        <translation>relviz {version}&#xa0;: ce que voit réellement un observateur près d&apos;un trou noir de Schwarzschild, d&apos;après A. Riazuelo, Seeing relativity I (arXiv:1511.06025).</translation>
    </message>
    <message>
        <location filename="../window.py" line="870"/>
        <location filename="../window.py" line="891"/>
        <source>{path}: cannot open: {error}</source>
        <translation>{path}&#xa0;: ouverture impossible&#xa0;: {error}</translation>
    </message>
    <message>
        <location filename="../window.py" line="872"/>
        <source>This scene comes from {file}. Choose a lesson above to start one.</source>
        <translation>Cette scène vient de {file}. Choisissez une leçon ci-dessus pour en commencer une.</translation>
    </message>
    <message>
        <location filename="../window.py" line="874"/>
        <location filename="../window.py" line="893"/>
        <source>Opened {path}</source>
        <translation>Scène ouverte&#xa0;: {path}</translation>
    </message>
    <message>
        <location filename="../window.py" line="920"/>
        <source>Saved the scene to {path}</source>
        <translation>Scène enregistrée dans {path}</translation>
    </message>
    <message>
        <location filename="../window.py" line="926"/>
        <source>Exported the view to {path}</source>
        <translation>Vue exportée dans {path}</translation>
    </message>
    <message>
        <location filename="../window.py" line="940"/>
        <source>Exported the effect panel to {path}</source>
        <translation>Panneau d&apos;effets exporté dans {path}</translation>
    </message>
    <message>
        <location filename="../window.py" line="943"/>
        <source>Open scene</source>
        <translation>Ouvrir une scène</translation>
    </message>
    <message>
        <location filename="../window.py" line="944"/>
        <source>Scenes (*.toml *.png);;All files (*)</source>
        <translation>Scènes (*.toml *.png);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location filename="../window.py" line="949"/>
        <source>Open lesson</source>
        <translation>Ouvrir une leçon</translation>
    </message>
    <message>
        <location filename="../window.py" line="949"/>
        <source>Lessons (*.toml);;All files (*)</source>
        <translation>Leçons (*.toml);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location filename="../window.py" line="954"/>
        <source>Save scene</source>
        <translation>Enregistrer la scène</translation>
    </message>
    <message>
        <location filename="../window.py" line="954"/>
        <source>Scenes (*.toml)</source>
        <translation>Scènes (*.toml)</translation>
    </message>
    <message>
        <location filename="../window.py" line="959"/>
        <source>Export view</source>
        <translation>Exporter la vue</translation>
    </message>
    <message>
        <location filename="../window.py" line="959"/>
        <location filename="../window.py" line="968"/>
        <source>PNG images (*.png)</source>
        <translation>Images PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../window.py" line="967"/>
        <source>Export effect panel</source>
        <translation>Exporter un panneau d&apos;effets</translation>
    </message>
    <message>
        <location filename="../window.py" line="977"/>
        <source>Could not write {path}: {error}</source>
        <translation>Impossible d&apos;écrire {path}&#xa0;: {error}</translation>
    </message>
    <message>
        <location filename="../window.py" line="1006"/>
        <source>full quality</source>
        <translation>pleine qualité</translation>
    </message>
    <message>
        <location filename="../window.py" line="1006"/>
        <source>preview at {percent}% resolution</source>
        <translation>aperçu à {percent}&#xa0;% de la résolution</translation>
    </message>
    <message>
        <location filename="../window.py" line="1008"/>
        <source>{width}×{height}  {quality}  {milliseconds} ms</source>
        <translation>{width}×{height}  {quality}  {milliseconds}&#xa0;ms</translation>
    </message>
    <message>
        <location filename="../window.py" line="1010"/>
        <source>{line}  {rate} fps</source>
        <translation>{line}  {rate}&#xa0;im/s</translation>
    </message>
    <message>
        <location filename="../window.py" line="84"/>
        <source>Divide the view: without / with the effect the step compares</source>
        <translation>Partager la vue&#xa0;: sans / avec l&apos;effet que l&apos;étape compare</translation>
    </message>
    <message>
        <location filename="../window.py" line="91"/>
        <source>Heads-up line on / off: r, proper time τ and speed</source>
        <translation>Ligne d&apos;état affichée / masquée&#xa0;: r, temps propre τ et vitesse</translation>
    </message>
    <message>
        <location filename="../window.py" line="93"/>
        <source>Next step (on a prediction: the answer first)</source>
        <translation>Étape suivante (sur une prédiction&#xa0;: d&apos;abord la réponse)</translation>
    </message>
    <message>
        <location filename="../window.py" line="96"/>
        <source>First step</source>
        <translation>Première étape</translation>
    </message>
    <message>
        <location filename="../window.py" line="97"/>
        <source>Last step</source>
        <translation>Dernière étape</translation>
    </message>
    <message>
        <location filename="../window.py" line="98"/>
        <source>Go to step N: its number, then Enter</source>
        <translation>Aller à l&apos;étape N&#xa0;: son numéro, puis Entrée</translation>
    </message>
</context>
<context>
    <name>NumberQuestionDialog</name>
    <message>
        <location filename="../editor.py" line="164"/>
        <source>Add a number question</source>
        <translation>Ajouter une question numérique</translation>
    </message>
    <message>
        <location filename="../editor.py" line="165"/>
        <source>Question</source>
        <translation>Question</translation>
    </message>
    <message>
        <location filename="../editor.py" line="166"/>
        <source>Answer (a number or a placeholder)</source>
        <translation>Réponse (un nombre ou un paramètre)</translation>
    </message>
    <message>
        <location filename="../editor.py" line="168"/>
        <source>A number of the scene as the answer</source>
        <translation>Un nombre de la scène comme réponse</translation>
    </message>
    <message>
        <location filename="../editor.py" line="169"/>
        <source>— or a number of the scene —</source>
        <translation>— ou un nombre de la scène —</translation>
    </message>
    <message>
        <location filename="../editor.py" line="173"/>
        <source>Answer from the scene</source>
        <translation>Réponse tirée de la scène</translation>
    </message>
    <message>
        <location filename="../editor.py" line="174"/>
        <source>Tolerance</source>
        <translation>Tolérance</translation>
    </message>
    <message>
        <location filename="../editor.py" line="175"/>
        <source>Unit</source>
        <translation>Unité</translation>
    </message>
    <message>
        <location filename="../editor.py" line="176"/>
        <source>Explanation</source>
        <translation>Explication</translation>
    </message>
</context>
<context>
    <name>ObserverPanel</name>
    <message>
        <location filename="../observer_panel.py" line="28"/>
        <source>speed</source>
        <translation>vitesse</translation>
    </message>
    <message>
        <location filename="../observer_panel.py" line="29"/>
        <source>region</source>
        <translation>région</translation>
    </message>
    <message>
        <location filename="../observer_panel.py" line="137"/>
        <source>Motion</source>
        <translation>Mouvement</translation>
    </message>
    <message>
        <location filename="../observer_panel.py" line="139"/>
        <source>The observer measures</source>
        <translation>L&apos;observateur mesure</translation>
    </message>
    <message>
        <location filename="../observer_panel.py" line="149"/>
        <source>Placement on the sky</source>
        <translation>Position sur le ciel</translation>
    </message>
</context>
<context>
    <name>ObserverReadout</name>
    <message>
        <location filename="../readout.py" line="105"/>
        <source>{speed} c relative to the sky&apos;s rest frame</source>
        <translation>{speed} c par rapport au référentiel du ciel</translation>
    </message>
    <message>
        <location filename="../readout.py" line="111"/>
        <source>{speed} c relative to the free-falling observer</source>
        <translation>{speed} c par rapport à l&apos;observateur en chute libre</translation>
    </message>
    <message>
        <location filename="../readout.py" line="112"/>
        <source>{speed} c relative to the static observer</source>
        <translation>{speed} c par rapport à l&apos;observateur statique</translation>
    </message>
    <message>
        <location filename="../readout.py" line="114"/>
        <source>{region} (inside the horizon)</source>
        <translation>{region} (à l&apos;intérieur de l&apos;horizon)</translation>
    </message>
    <message>
        <location filename="../readout.py" line="115"/>
        <source>{region} (outside the horizon)</source>
        <translation>{region} (à l&apos;extérieur de l&apos;horizon)</translation>
    </message>
</context>
<context>
    <name>OrbitPlot</name>
    <message>
        <location filename="../plots.py" line="227"/>
        <source>Flat spacetime: no hole to orbit</source>
        <translation>Espace-temps plat&#xa0;: pas de trou autour duquel orbiter</translation>
    </message>
    <message>
        <location filename="../plots.py" line="228"/>
        <source>Orbit seen from above (region {region} now)</source>
        <translation>Orbite vue de dessus (région {region} à présent)</translation>
    </message>
</context>
<context>
    <name>Overlay</name>
    <message>
        <location filename="../overlay.py" line="68"/>
        <source>{name}, {angle} from the hole</source>
        <translation>{name}, à {angle} du trou</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="82"/>
        <source>also on: {effects}</source>
        <translation>activés aussi&#xa0;: {effects}</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="83"/>
        <source>no other effect on</source>
        <translation>aucun autre effet activé</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="84"/>
        <source>without {effect}</source>
        <translation>sans {effect}</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="85"/>
        <source>with {effect}</source>
        <translation>avec {effect}</translation>
    </message>
</context>
<context>
    <name>PanelExportDialog</name>
    <message>
        <location filename="../window.py" line="178"/>
        <source>Export effect panel</source>
        <translation>Exporter un panneau d&apos;effets</translation>
    </message>
    <message>
        <location filename="../window.py" line="185"/>
        <source>The view with the effects added one at a time, in teaching order.</source>
        <translation>La vue avec les effets ajoutés un à un, dans l&apos;ordre de l&apos;enseignement.</translation>
    </message>
    <message>
        <location filename="../window.py" line="188"/>
        <source>width of each view (px)</source>
        <translation>largeur de chaque vue (px)</translation>
    </message>
    <message>
        <location filename="../window.py" line="189"/>
        <source>height of each view (px)</source>
        <translation>hauteur de chaque vue (px)</translation>
    </message>
    <message>
        <location filename="../window.py" line="190"/>
        <source>columns</source>
        <translation>colonnes</translation>
    </message>
</context>
<context>
    <name>PlotsPanel</name>
    <message>
        <location filename="../plots.py" line="252"/>
        <source>Deflection φ∞(ψ)</source>
        <translation>Déviation φ∞(ψ)</translation>
    </message>
    <message>
        <location filename="../plots.py" line="253"/>
        <source>Potential</source>
        <translation>Potentiel</translation>
    </message>
    <message>
        <location filename="../plots.py" line="254"/>
        <source>Orbit</source>
        <translation>Orbite</translation>
    </message>
</context>
<context>
    <name>PotentialPlot</name>
    <message>
        <location filename="../plots.py" line="187"/>
        <source>Effective potential, L = {L} M, E² = {energy_squared}</source>
        <translation>Potentiel effectif, L = {L} M, E² = {energy_squared}</translation>
    </message>
</context>
<context>
    <name>PresenterNotes</name>
    <message>
        <location filename="../window.py" line="238"/>
        <source>Presenter&apos;s notes</source>
        <translation>Notes du présentateur</translation>
    </message>
    <message>
        <location filename="../window.py" line="257"/>
        <source>Teacher: {note}</source>
        <translation>Pour l&apos;enseignant&#xa0;: {note}</translation>
    </message>
</context>
<context>
    <name>QuestionBox</name>
    <message>
        <location filename="../lesson_panel.py" line="213"/>
        <source>Question {number}. {prompt}</source>
        <translation>Question {number}. {prompt}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="221"/>
        <source>a number in {unit}</source>
        <translation>un nombre en {unit}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="222"/>
        <source>a number</source>
        <translation>un nombre</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="223"/>
        <source>Answer to question {number}</source>
        <translation>Réponse à la question {number}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="233"/>
        <source>Question {number}, answer {letter}: {choice}</source>
        <translation>Question {number}, réponse {letter}&#xa0;: {choice}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="240"/>
        <source>Check</source>
        <translation>Vérifier</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="241"/>
        <source>Check the answer to question {number}</source>
        <translation>Vérifier la réponse à la question {number}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="247"/>
        <source>Outcome of question {number}</source>
        <translation>Résultat de la question {number}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="257"/>
        <source>Answered before: {answer}.</source>
        <translation>Déjà répondu&#xa0;: {answer}.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="155"/>
        <source>Hint: {value} is more than twice the answer. Look again at the step&apos;s text.</source>
        <translation>Indice&#xa0;: {value} dépasse le double de la réponse. Relisez le texte de l&apos;étape.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="157"/>
        <source>Hint: {value} is less than half the answer. Look again at the step&apos;s text.</source>
        <translation>Indice&#xa0;: {value} est moins de la moitié de la réponse. Relisez le texte de l&apos;étape.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="159"/>
        <source>Hint: {value} is within a factor of two of the answer. Check the arithmetic and the unit.</source>
        <translation>Indice&#xa0;: {value} est à moins d&apos;un facteur deux de la réponse. Vérifiez le calcul et l&apos;unité.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="251"/>
        <source>Show the answer</source>
        <translation>Voir la réponse</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="252"/>
        <source>Show the answer to question {number}</source>
        <translation>Voir la réponse à la question {number}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="279"/>
        <source>The answer: {answer}. {explanation}</source>
        <translation>La réponse&#xa0;: {answer}. {explanation}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="153"/>
        <source>Hint: {value} has the wrong sign.</source>
        <translation>Indice&#xa0;: {value} n&apos;a pas le bon signe.</translation>
    </message>
</context>
<context>
    <name>RayReadout</name>
    <message>
        <location filename="../readout.py" line="25"/>
        <source>from our sky</source>
        <translation>de notre ciel</translation>
    </message>
    <message>
        <location filename="../readout.py" line="26"/>
        <source>from the other universe (region III)</source>
        <translation>de l&apos;autre univers (région III)</translation>
    </message>
    <message>
        <location filename="../readout.py" line="27"/>
        <source>from the white hole</source>
        <translation>du trou blanc</translation>
    </message>
    <message>
        <location filename="../readout.py" line="28"/>
        <source>from the horizon (the star that collapsed)</source>
        <translation>de l&apos;horizon (l&apos;étoile effondrée)</translation>
    </message>
    <message>
        <location filename="../readout.py" line="55"/>
        <source>{angle}° from the centre</source>
        <translation>à {angle}° du centre</translation>
    </message>
    <message>
        <location filename="../readout.py" line="58"/>
        <source>{angle}° from the hole</source>
        <translation>à {angle}° du trou</translation>
    </message>
    <message>
        <location filename="../readout.py" line="66"/>
        <source>from the sky (flat spacetime: straight rays)</source>
        <translation>du ciel (espace-temps plat&#xa0;: rayons droits)</translation>
    </message>
    <message>
        <location filename="../readout.py" line="67"/>
        <source>1 + z = {shift} (Doppler)</source>
        <translation>1 + z = {shift} (Doppler)</translation>
    </message>
    <message>
        <location filename="../readout.py" line="71"/>
        <source>direct image</source>
        <translation>image directe</translation>
    </message>
    <message>
        <location filename="../readout.py" line="72"/>
        <source>ghost image of order {order}</source>
        <translation>image fantôme d&apos;ordre {order}</translation>
    </message>
    <message>
        <location filename="../readout.py" line="74"/>
        <source>1 + z = {shift} (gravitational {gravitational} × kinetic {kinetic})</source>
        <translation>1 + z = {shift} (gravitationnel {gravitational} × cinématique {kinetic})</translation>
    </message>
    <message>
        <location filename="../readout.py" line="79"/>
        <source>no light arrives</source>
        <translation>aucune lumière n&apos;arrive</translation>
    </message>
    <message>
        <location filename="../readout.py" line="81"/>
        <source>look angle ψ = {angle}° (free fall)</source>
        <translation>angle de visée ψ = {angle}° (chute libre)</translation>
    </message>
</context>
<context>
    <name>SceneError</name>
    <message>
        <location filename="../../scene/fields.py" line="36"/>
        <source>a static observer needs r &gt; {horizon}: nothing stays at rest on or inside the horizon (got {value})</source>
        <translation>un observateur statique exige r &gt; {horizon}&#xa0;: rien ne peut rester immobile sur l&apos;horizon ni à l&apos;intérieur (valeur donnée&#xa0;: {value})</translation>
    </message>
    <message>
        <location filename="../../scene/fields.py" line="38"/>
        <source>must be &gt; 2: nothing can be at rest on or inside the horizon (got {value})</source>
        <translation>doit être &gt; 2&#xa0;: rien ne peut rester immobile sur l&apos;horizon ni à l&apos;intérieur (valeur donnée&#xa0;: {value})</translation>
    </message>
    <message>
        <location filename="../../scene/fields.py" line="39"/>
        <source>circular orbits need r &gt; 3 (timelike only outside the photon sphere; stable for r ≥ 6) (got {value})</source>
        <translation>une orbite circulaire exige r &gt; 3 (possible seulement hors de la sphère des photons&#xa0;; stable pour r ≥ 6) (valeur donnée&#xa0;: {value})</translation>
    </message>
    <message>
        <location filename="../../scene/fields.py" line="41"/>
        <source>must be &gt; 3: no orbit from infinity turns at r ≤ 3 (got {value})</source>
        <translation>doit être &gt; 3&#xa0;: aucune orbite venue de l&apos;infini ne fait demi-tour en r ≤ 3 (valeur donnée&#xa0;: {value})</translation>
    </message>
    <message>
        <location filename="../../scene/fields.py" line="42"/>
        <source>must lie in (0, 1) (got {value})</source>
        <translation>doit être dans ]0&#xa0;; 1[ (valeur donnée&#xa0;: {value})</translation>
    </message>
    <message>
        <location filename="../../scene/fields.py" line="43"/>
        <source>must satisfy 0 ≤ v &lt; 1 (got {value})</source>
        <translation>doit vérifier 0 ≤ v &lt; 1 (valeur donnée&#xa0;: {value})</translation>
    </message>
    <message>
        <location filename="../../scene/fields.py" line="44"/>
        <source>must be &gt; 0 (got {value})</source>
        <translation>doit être &gt; 0 (valeur donnée&#xa0;: {value})</translation>
    </message>
    <message>
        <location filename="../../scene/fields.py" line="29"/>
        <source>must be in {allowed} (got {value})</source>
        <translation>doit être dans {allowed} (valeur donnée&#xa0;: {value})</translation>
    </message>
    <message>
        <location filename="../../scene/fields.py" line="30"/>
        <source>must be a finite number (got {value})</source>
        <translation>doit être un nombre fini (valeur donnée&#xa0;: {value})</translation>
    </message>
    <message>
        <location filename="../../scene/fields.py" line="31"/>
        <source>expected a number, got {value}</source>
        <translation>un nombre est attendu (valeur donnée&#xa0;: {value})</translation>
    </message>
    <message>
        <location filename="../../scene/fields.py" line="32"/>
        <source>expected an integer, got {value}</source>
        <translation>un nombre entier est attendu (valeur donnée&#xa0;: {value})</translation>
    </message>
    <message>
        <location filename="../../scene/fields.py" line="33"/>
        <source>expected true or false, got {value}</source>
        <translation>vrai ou faux est attendu (valeur donnée&#xa0;: {value})</translation>
    </message>
    <message>
        <location filename="../../scene/fields.py" line="34"/>
        <source>{value} is not one of {allowed}</source>
        <translation>{value} n&apos;est pas l&apos;une des valeurs {allowed}</translation>
    </message>
</context>
<context>
    <name>SchoolReadout</name>
    <message>
        <location filename="../../teaching/school.py" line="20"/>
        <source>this light came the short way, on this side of the hole</source>
        <translation>cette lumière est venue par le chemin court, de ce côté du trou</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="21"/>
        <source>this light went round the far side of the hole: a second picture of the sky</source>
        <translation>cette lumière a contourné le trou par l&apos;autre côté&#xa0;: une deuxième image du ciel</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="22"/>
        <source>this light went once around the hole</source>
        <translation>cette lumière a fait une fois le tour du trou</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="24"/>
        <source>this light went {turns} times around the hole</source>
        <translation>cette lumière a fait {turns} fois le tour du trou</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="25"/>
        <source>no black hole here: this light came straight to you</source>
        <translation>pas de trou noir ici&#xa0;: cette lumière vous arrive en ligne droite</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="27"/>
        <source>this light comes from another universe, beyond the hole</source>
        <translation>cette lumière vient d&apos;un autre univers, au-delà du trou</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="28"/>
        <source>this light comes from the white hole</source>
        <translation>cette lumière vient du trou blanc</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="30"/>
        <source>no light reaches you from here: this is the black disc</source>
        <translation>aucune lumière ne vous vient d&apos;ici&#xa0;: c&apos;est le disque noir</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="31"/>
        <source>this light keeps its colour</source>
        <translation>cette lumière garde sa couleur</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="32"/>
        <source>this light is bluer: you move toward it</source>
        <translation>cette lumière est plus bleue&#xa0;: vous allez vers elle</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="33"/>
        <source>this light is bluer: it gained energy falling toward the hole</source>
        <translation>cette lumière est plus bleue&#xa0;: elle a gagné de l&apos;énergie en tombant vers le trou</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="34"/>
        <source>this light is redder: you move away from it</source>
        <translation>cette lumière est plus rouge&#xa0;: vous vous éloignez d&apos;elle</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="35"/>
        <source>this light is redder: it lost energy climbing away from the hole</source>
        <translation>cette lumière est plus rouge&#xa0;: elle a perdu de l&apos;énergie en s&apos;éloignant du trou</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="36"/>
        <source>the hole makes it brighter, as a magnifying glass does</source>
        <translation>le trou la rend plus brillante, comme une loupe</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="37"/>
        <source>the hole spreads it out: it is fainter</source>
        <translation>le trou l&apos;étale&#xa0;: elle est plus pâle</translation>
    </message>
    <message>
        <location filename="../../teaching/school.py" line="38"/>
        <source>{angle}° from the hole</source>
        <translation>à {angle}° du trou</translation>
    </message>
</context>
<context>
    <name>SkyName</name>
    <message>
        <location filename="../overlay.py" line="35"/>
        <source>LMC</source>
        <translation>GNM</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="35"/>
        <source>SMC</source>
        <translation>PNM</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="36"/>
        <source>Galactic centre</source>
        <translation>centre galactique</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="36"/>
        <source>north pole</source>
        <translation>pôle nord</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="37"/>
        <source>south pole</source>
        <translation>pôle sud</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="37"/>
        <source>silhouette</source>
        <translation>silhouette</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="38"/>
        <source>Einstein ring</source>
        <translation>anneau d&apos;Einstein</translation>
    </message>
</context>
<context>
    <name>TaskBox</name>
    <message>
        <location filename="../lesson_panel.py" line="288"/>
        <source>Find it {number}. {prompt} (click on the view)</source>
        <translation>À trouver {number}. {prompt} (cliquez sur la vue)</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="292"/>
        <source>Found before.</source>
        <translation>Déjà trouvé.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="293"/>
        <source>Outcome of find-it task {number}</source>
        <translation>Résultat de la recherche {number}</translation>
    </message>
</context>
<context>
    <name>TaskDialog</name>
    <message>
        <location filename="../editor.py" line="216"/>
        <source>Add a find-it task</source>
        <translation>Ajouter une tâche à trouver</translation>
    </message>
    <message>
        <location filename="../editor.py" line="218"/>
        <source>Task</source>
        <translation>Tâche</translation>
    </message>
    <message>
        <location filename="../editor.py" line="219"/>
        <source>Hint (after a wrong click)</source>
        <translation>Indice (après un clic faux)</translation>
    </message>
    <message>
        <location filename="../editor.py" line="220"/>
        <source>Explanation (once found)</source>
        <translation>Explication (une fois trouvée)</translation>
    </message>
    <message>
        <location filename="../editor.py" line="221"/>
        <source>Tolerance (pixels)</source>
        <translation>Tolérance (pixels)</translation>
    </message>
    <message>
        <location filename="../editor.py" line="229"/>
        <source>Click on image {number} of {star}.</source>
        <translation>Cliquez sur l&apos;image {number} de {star}.</translation>
    </message>
    <message>
        <location filename="../editor.py" line="232"/>
        <source>Click on the Einstein ring.</source>
        <translation>Cliquez sur l&apos;anneau d&apos;Einstein.</translation>
    </message>
    <message>
        <location filename="../editor.py" line="233"/>
        <source>Click on the ring of the point behind you.</source>
        <translation>Cliquez sur l&apos;anneau du point derrière vous.</translation>
    </message>
    <message>
        <location filename="../editor.py" line="234"/>
        <source>Click on the edge of the silhouette.</source>
        <translation>Cliquez sur le bord de la silhouette.</translation>
    </message>
</context>
<context>
    <name>TimeControl</name>
    <message>
        <location filename="../observer_panel.py" line="42"/>
        <source>Proper time τ</source>
        <translation>Temps propre τ</translation>
    </message>
    <message>
        <location filename="../observer_panel.py" line="48"/>
        <source>proper time τ</source>
        <translation>temps propre τ</translation>
    </message>
    <message>
        <location filename="../observer_panel.py" line="59"/>
        <source>1×: the whole range in {seconds} s</source>
        <translation>1×&#xa0;: tout l&apos;intervalle en {seconds}&#xa0;s</translation>
    </message>
    <message>
        <location filename="../observer_panel.py" line="60"/>
        <source>playing speed</source>
        <translation>vitesse de lecture</translation>
    </message>
    <message>
        <location filename="../observer_panel.py" line="63"/>
        <source>speed</source>
        <translation>vitesse</translation>
    </message>
    <message>
        <location filename="../observer_panel.py" line="103"/>
        <source>❚❚  Pause</source>
        <translation>❚❚  Pause</translation>
    </message>
    <message>
        <location filename="../observer_panel.py" line="103"/>
        <source>▶  Play</source>
        <translation>▶  Lecture</translation>
    </message>
    <message>
        <location filename="../observer_panel.py" line="113"/>
        <source>no proper-time range on this trajectory ({error})</source>
        <translation>pas d&apos;intervalle de temps propre sur cette trajectoire ({error})</translation>
    </message>
    <message>
        <location filename="../observer_panel.py" line="120"/>
        <source>τ does not change what a static or uniformly moving observer sees</source>
        <translation>τ ne change rien à ce que voit un observateur statique ou en mouvement uniforme</translation>
    </message>
    <message>
        <location filename="../observer_panel.py" line="126"/>
        <source>τ = {tau} M   (slider from {low} to {high})</source>
        <translation>τ = {tau} M   (curseur de {low} à {high})</translation>
    </message>
</context>
<context>
    <name>Verdict</name>
    <message>
        <location filename="../lesson_panel.py" line="132"/>
        <source>Choose one of the answers.</source>
        <translation>Choisissez l&apos;une des réponses.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="132"/>
        <source>Right.</source>
        <translation>Exact.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="133"/>
        <source>Not quite.</source>
        <translation>Pas tout à fait.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="133"/>
        <source>Give a number.</source>
        <translation>Donnez un nombre.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="134"/>
        <source>Give a number in {unit}.</source>
        <translation>Donnez un nombre en {unit}.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="134"/>
        <source>Right: {answer}.</source>
        <translation>Exact&#xa0;: {answer}.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="135"/>
        <source>Not quite: {value} is too high. Try again.</source>
        <translation>Pas tout à fait&#xa0;: {value} est trop grand. Réessayez.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="136"/>
        <source>Not quite: {value} is too low. Try again.</source>
        <translation>Pas tout à fait&#xa0;: {value} est trop petit. Réessayez.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="137"/>
        <source>It is not in the view just now: restart the step.</source>
        <translation>Ce n&apos;est pas dans la vue en ce moment&#xa0;: reprenez l&apos;étape.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="138"/>
        <source>Found it.</source>
        <translation>Trouvé.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="138"/>
        <source>Not there.</source>
        <translation>Pas là.</translation>
    </message>
</context>
<context>
    <name>Viewport</name>
    <message>
        <location filename="../viewport.py" line="64"/>
        <source>Look at the hole</source>
        <translation>Regarder le trou</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="65"/>
        <source>Look forward</source>
        <translation>Regarder vers l&apos;avant</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="66"/>
        <source>Look backward</source>
        <translation>Regarder vers l&apos;arrière</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="67"/>
        <source>Look away from the hole</source>
        <translation>Regarder à l&apos;opposé du trou</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="91"/>
        <source>Every effect is off.</source>
        <translation>Tous les effets sont désactivés.</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="93"/>
        <source>Every effect is on.</source>
        <translation>Tous les effets sont activés.</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="94"/>
        <source>Effects on: {on}; off: {off}.</source>
        <translation>Effets activés&#xa0;: {on}&#xa0;; désactivés&#xa0;: {off}.</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="303"/>
        <source>View of the sky</source>
        <translation>Vue du ciel</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="73"/>
        <source>Look sideways (again: the other side)</source>
        <translation>Regarder de côté (encore&#xa0;: l&apos;autre côté)</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="107"/>
        <source>The black silhouette of the hole is {angle}° across.</source>
        <translation>La silhouette noire du trou mesure {angle}&#xa0;° de diamètre apparent.</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="110"/>
        <source>The Einstein ring is {angle}° from the hole.</source>
        <translation>L&apos;anneau d&apos;Einstein est à {angle}&#xa0;° du trou.</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="115"/>
        <source>In view: {names}.</source>
        <translation>Dans le champ&#xa0;: {names}.</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="147"/>
        <source>All the light is bluer than at its source: 1 + z from {low} to {high}.</source>
        <translation>Toute la lumière est plus bleue qu&apos;à sa source&#xa0;: 1 + z de {low} à {high}.</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="150"/>
        <source>All the light is redder than at its source: 1 + z from {low} to {high}.</source>
        <translation>Toute la lumière est plus rouge qu&apos;à sa source&#xa0;: 1 + z de {low} à {high}.</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="152"/>
        <source>The light is bluer where 1 + z is below 1 (down to {low}) and redder where it is above (up to {high}).</source>
        <translation>La lumière est plus bleue là où 1 + z est inférieur à 1 (jusqu&apos;à {low}) et plus rouge là où il est supérieur (jusqu&apos;à {high}).</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="142"/>
        <source>All the light is bluer than at its source: 1 + z = {value}.</source>
        <translation>Toute la lumière est plus bleue qu&apos;à sa source&#xa0;: 1 + z = {value}.</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="144"/>
        <source>All the light is redder than at its source: 1 + z = {value}.</source>
        <translation>Toute la lumière est plus rouge qu&apos;à sa source&#xa0;: 1 + z = {value}.</translation>
    </message>
</context>
<context>
    <name>Worksheet</name>
    <message>
        <location filename="../../teaching/worksheet.py" line="86"/>
        <source>(predict before you look)</source>
        <translation>(prédisez avant de regarder)</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="87"/>
        <source>Why do you think so?</source>
        <translation>Justifiez votre choix.</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="88"/>
        <source>How did you find it?</source>
        <translation>Détaillez votre raisonnement.</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="89"/>
        <source>Answer</source>
        <translation>Réponse</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="90"/>
        <source>right</source>
        <translation>juste</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="91"/>
        <source>wrong</source>
        <translation>faux</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="92"/>
        <source>Find it</source>
        <translation>À trouver</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="93"/>
        <source>Mark it on the picture above (in the window, click it: relviz judges the click).</source>
        <translation>Marquez-le sur l&apos;image ci-dessus (dans la fenêtre, cliquez dessus&#xa0;: relviz juge le clic).</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="95"/>
        <source>Hint</source>
        <translation>Indice</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="96"/>
        <source>before the step&apos;s switches: predict first</source>
        <translation>avant les changements de l&apos;étape&#xa0;: prédisez d&apos;abord</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="97"/>
        <source>Now look: the step&apos;s view, once you have answered</source>
        <translation>Une fois que vous avez répondu, regardez&#xa0;: la vue de l&apos;étape</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="98"/>
        <source>the step&apos;s view</source>
        <translation>la vue de l&apos;étape</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="99"/>
        <source>Step</source>
        <translation>Étape</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="100"/>
        <source>Teacher note</source>
        <translation>Note pour l&apos;enseignant</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="101"/>
        <source>teacher&apos;s copy, with answers</source>
        <translation>exemplaire de l&apos;enseignant, avec les réponses</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="102"/>
        <source>worksheet</source>
        <translation>fiche d&apos;exercices</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="103"/>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <location filename="../../teaching/worksheet.py" line="104"/>
        <source>Date</source>
        <translation>Date</translation>
    </message>
</context>
</TS>
