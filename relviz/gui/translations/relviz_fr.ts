<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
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
        <location filename="../overlay.py" line="39"/>
        <source>aberration</source>
        <translation>aberration</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="40"/>
        <source>Doppler shift</source>
        <translation>décalage Doppler</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="41"/>
        <source>intensity</source>
        <translation>intensité</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="42"/>
        <source>light bending</source>
        <translation>déviation de la lumière</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="43"/>
        <source>gravitational shift</source>
        <translation>décalage gravitationnel</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="44"/>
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
    <name>LessonPanel</name>
    <message>
        <location filename="../lesson_panel.py" line="263"/>
        <source>Lesson</source>
        <translation>Leçon</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="264"/>
        <source>Choose a lesson; it opens where you left it</source>
        <translation>Choisissez une leçon&#xa0;; elle s&apos;ouvre là où vous l&apos;avez laissée</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="268"/>
        <source>Choose a lesson</source>
        <translation>Choisissez une leçon</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="277"/>
        <source>Step text</source>
        <translation>Texte de l&apos;étape</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="280"/>
        <source>Glossary entry</source>
        <translation>Entrée du glossaire</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="283"/>
        <source>Teacher note</source>
        <translation>Note pour l&apos;enseignant</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="285"/>
        <source>Progress in this lesson</source>
        <translation>Progression dans cette leçon</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="294"/>
        <source>Text</source>
        <translation>Texte</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="295"/>
        <source>Questions</source>
        <translation>Questions</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="296"/>
        <source>Teacher</source>
        <translation>Enseignant</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="298"/>
        <source>Step text, questions and teacher notes</source>
        <translation>Texte de l&apos;étape, questions et notes pour l&apos;enseignant</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="299"/>
        <source>Previous</source>
        <translation>Précédente</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="299"/>
        <source>Previous step</source>
        <translation>Étape précédente</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="301"/>
        <source>Next</source>
        <translation>Suivante</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="301"/>
        <source>Next step</source>
        <translation>Étape suivante</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="304"/>
        <source>Play the step&apos;s animation</source>
        <translation>Lancer l&apos;animation de l&apos;étape</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="308"/>
        <source>Restart this step from its start</source>
        <translation>Reprendre cette étape depuis son début</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="309"/>
        <source>Restart step</source>
        <translation>Reprendre l&apos;étape</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="312"/>
        <source>Teacher notes</source>
        <translation>Notes pour l&apos;enseignant</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="315"/>
        <source>Reset progress (forget every answer, task and step done)</source>
        <translation>Remettre à zéro la progression (oublier réponses, tâches et étapes faites)</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="319"/>
        <source>More: teacher notes, reset progress</source>
        <translation>Plus&#xa0;: notes pour l&apos;enseignant, remise à zéro de la progression</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="320"/>
        <source>Teacher notes, reset progress</source>
        <translation>Notes pour l&apos;enseignant, remise à zéro de la progression</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="347"/>
        <source>Step {number} of {count}:  {title}</source>
        <translation>Étape {number} sur {count}&#xa0;:  {title}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="354"/>
        <source>{name} (cannot be read)</source>
        <translation>{name} (illisible)</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="383"/>
        <source>No lesson</source>
        <translation>Aucune leçon</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="398"/>
        <source>This lesson cannot be read</source>
        <translation>Cette leçon ne peut pas être lue</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="434"/>
        <source>{lesson}, step {number} of {count}: {title}.</source>
        <translation>{lesson}, étape {number} sur {count}&#xa0;: {title}.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="440"/>
        <source>Predict first: answer the question below. The step&apos;s view and its text follow your answer.</source>
        <translation>Prédisez d&apos;abord&#xa0;: répondez à la question ci-dessous. La vue de l&apos;étape et son texte suivront votre réponse.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="446"/>
        <source>No teacher note for this step.</source>
        <translation>Pas de note pour l&apos;enseignant à cette étape.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="522"/>
        <source>Questions ({count})</source>
        <translation>Questions ({count})</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="545"/>
        <source>Done in this lesson: {seen} of {steps} steps seen, {answered} of {questions} questions, {found} of {tasks} tasks.</source>
        <translation>Fait dans cette leçon&#xa0;: étapes vues {seen}/{steps}, questions {answered}/{questions}, tâches {found}/{tasks}.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="567"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="568"/>
        <source>Play ({seconds} s)</source>
        <translation>Lecture ({seconds}&#xa0;s)</translation>
    </message>
</context>
<context>
    <name>ObserverReadout</name>
    <message>
        <location filename="../readout.py" line="97"/>
        <source>{speed} c relative to the sky&apos;s rest frame</source>
        <translation>{speed} c par rapport au référentiel du ciel</translation>
    </message>
    <message>
        <location filename="../readout.py" line="103"/>
        <source>{speed} c relative to the free-falling observer</source>
        <translation>{speed} c par rapport à l&apos;observateur en chute libre</translation>
    </message>
    <message>
        <location filename="../readout.py" line="104"/>
        <source>{speed} c relative to the static observer</source>
        <translation>{speed} c par rapport à l&apos;observateur statique</translation>
    </message>
    <message>
        <location filename="../readout.py" line="106"/>
        <source>{region} (inside the horizon)</source>
        <translation>{region} (à l&apos;intérieur de l&apos;horizon)</translation>
    </message>
    <message>
        <location filename="../readout.py" line="107"/>
        <source>{region} (outside the horizon)</source>
        <translation>{region} (à l&apos;extérieur de l&apos;horizon)</translation>
    </message>
</context>
<context>
    <name>Overlay</name>
    <message>
        <location filename="../overlay.py" line="65"/>
        <source>{name}, {angle} from the hole</source>
        <translation>{name}, à {angle} du trou</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="79"/>
        <source>also on: {effects}</source>
        <translation>activés aussi&#xa0;: {effects}</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="80"/>
        <source>no other effect on</source>
        <translation>aucun autre effet activé</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="81"/>
        <source>without {effect}</source>
        <translation>sans {effect}</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="82"/>
        <source>with {effect}</source>
        <translation>avec {effect}</translation>
    </message>
</context>
<context>
    <name>QuestionBox</name>
    <message>
        <location filename="../lesson_panel.py" line="173"/>
        <source>Question {number}. {prompt}</source>
        <translation>Question {number}. {prompt}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="181"/>
        <source>a number in {unit}</source>
        <translation>un nombre en {unit}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="182"/>
        <source>a number</source>
        <translation>un nombre</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="183"/>
        <source>Answer to question {number}</source>
        <translation>Réponse à la question {number}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="191"/>
        <source>Question {number}, answer {letter}: {choice}</source>
        <translation>Question {number}, réponse {letter}&#xa0;: {choice}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="198"/>
        <source>Check</source>
        <translation>Vérifier</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="199"/>
        <source>Check the answer to question {number}</source>
        <translation>Vérifier la réponse à la question {number}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="205"/>
        <source>Outcome of question {number}</source>
        <translation>Résultat de la question {number}</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="209"/>
        <source>Answered before: {answer}.</source>
        <translation>Déjà répondu&#xa0;: {answer}.</translation>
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
    <name>SkyName</name>
    <message>
        <location filename="../overlay.py" line="32"/>
        <source>LMC</source>
        <translation>GNM</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="32"/>
        <source>SMC</source>
        <translation>PNM</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="33"/>
        <source>Galactic centre</source>
        <translation>centre galactique</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="33"/>
        <source>north pole</source>
        <translation>pôle nord</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="34"/>
        <source>south pole</source>
        <translation>pôle sud</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="34"/>
        <source>silhouette</source>
        <translation>silhouette</translation>
    </message>
    <message>
        <location filename="../overlay.py" line="35"/>
        <source>Einstein ring</source>
        <translation>anneau d&apos;Einstein</translation>
    </message>
</context>
<context>
    <name>TaskBox</name>
    <message>
        <location filename="../lesson_panel.py" line="227"/>
        <source>Find it {number}. {prompt} (click on the view)</source>
        <translation>À trouver {number}. {prompt} (cliquez sur la vue)</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="231"/>
        <source>Found before.</source>
        <translation>Déjà trouvé.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="232"/>
        <source>Outcome of find-it task {number}</source>
        <translation>Résultat de la recherche {number}</translation>
    </message>
</context>
<context>
    <name>Verdict</name>
    <message>
        <location filename="../lesson_panel.py" line="121"/>
        <source>Choose one of the answers.</source>
        <translation>Choisissez l&apos;une des réponses.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="121"/>
        <source>Right.</source>
        <translation>Exact.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="122"/>
        <source>Not quite.</source>
        <translation>Pas tout à fait.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="122"/>
        <source>Give a number.</source>
        <translation>Donnez un nombre.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="123"/>
        <source>Give a number in {unit}.</source>
        <translation>Donnez un nombre en {unit}.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="123"/>
        <source>Right: {answer}.</source>
        <translation>Exact&#xa0;: {answer}.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="124"/>
        <source>Not quite: {value} is too high. Try again.</source>
        <translation>Pas tout à fait&#xa0;: {value} est trop grand. Réessayez.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="125"/>
        <source>Not quite: {value} is too low. Try again.</source>
        <translation>Pas tout à fait&#xa0;: {value} est trop petit. Réessayez.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="126"/>
        <source>It is not in the view just now: restart the step.</source>
        <translation>Ce n&apos;est pas dans la vue en ce moment&#xa0;: reprenez l&apos;étape.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="127"/>
        <source>Found it.</source>
        <translation>Trouvé.</translation>
    </message>
    <message>
        <location filename="../lesson_panel.py" line="127"/>
        <source>Not there.</source>
        <translation>Pas là.</translation>
    </message>
</context>
<context>
    <name>Viewport</name>
    <message>
        <location filename="../viewport.py" line="52"/>
        <source>Look at the hole</source>
        <translation>Regarder le trou</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="53"/>
        <source>Look forward</source>
        <translation>Regarder vers l&apos;avant</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="54"/>
        <source>Look backward</source>
        <translation>Regarder vers l&apos;arrière</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="55"/>
        <source>Look away from the hole</source>
        <translation>Regarder à l&apos;opposé du trou</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="74"/>
        <source>Every effect is off.</source>
        <translation>Tous les effets sont désactivés.</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="76"/>
        <source>Every effect is on.</source>
        <translation>Tous les effets sont activés.</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="77"/>
        <source>Effects on: {on}; off: {off}.</source>
        <translation>Effets activés&#xa0;: {on}&#xa0;; désactivés&#xa0;: {off}.</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="229"/>
        <source>View of the sky</source>
        <translation>Vue du ciel</translation>
    </message>
    <message>
        <location filename="../viewport.py" line="255"/>
        <source>Look sideways (again: the other side)</source>
        <translation>Regarder de côté (encore&#xa0;: l&apos;autre côté)</translation>
    </message>
</context>
</TS>
