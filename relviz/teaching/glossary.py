"""The glossary of the lessons, and the narration as shown: plain file text, escaped, with formulas and
numbers that never break across lines, and the glossary's terms linked (in English and in French).

A lesson's text is plain text (``r<b and b>3`` shows as written): it is escaped before any markup
is added. No Qt, no GL.
"""

from __future__ import annotations

import html
import re
from dataclasses import dataclass

NO_BREAK = "\u00a0"
WORD_JOINER = "\u2060"  # no line break after the "/" of a formula either
GLOSSARY_SCHEME = "glossary:"  # links to a term: glossary:<term>

GLOSSARY = {
    "aberration": "The change of the directions in which light is seen, for an observer moving through it: "
                  "the sky crowds toward the direction of motion (paper section II).",
    "Doppler shift": "The change of the light's frequency seen by a moving observer: blue toward the motion, "
                     "red away from it.",
    "1 + z": "The ratio of the light's frequency where it was sent to its frequency where it is seen: "
             "below 1 the light is blueshifted, above 1 redshifted. A black body of temperature T looks like "
             "one of T/(1 + z), its intensity scaled by (1 + z)⁻⁴.",
    "impact parameter": "b = L/E of a light ray: how far from the hole it would pass if it went straight. "
                        "Rays with b below 3√3 M fall in.",
    "photon sphere": "The sphere r = 3 M, where light can circle the hole (unstably). The silhouette's edge "
                     "is light that skimmed it.",
    "silhouette": "The directions whose light, traced back, ends on the horizon (or the white hole): the hole's "
                  "black disc. It is not the hole's surface.",
    "Einstein ring": "The ring in which the point of the sky exactly behind the hole is seen: light from it "
                     "passes the hole on every side.",
    "horizon": "The sphere r = 2 M: nothing that crosses it inward can come back out. A falling observer "
               "crosses it without noticing anything there.",
    "white hole": "The past horizon of the eternal black hole: its silhouette's rays come out of it, traced back. "
                  "What it emits is not set by the geometry.",
    "amplification": "f: the solid angle a part of the view covers over the solid angle of the sky it shows; "
                     "a star seen there is f times brighter.",
    "proper time": "The time on the observer's own clock, τ; distant clocks count the Schwarzschild time t.",
    "innermost stable circular orbit": "The circular orbit at r = 6 M: closer in, circular orbits are unstable.",
    "periastron": "The point of an orbit closest to the hole.",
    "static observer": "An observer who hovers at a fixed r, held up by a rocket; none can exist at or inside "
                       "the horizon.",
}

FRENCH_GLOSSARY = {  # the same terms, keyed by the English term: the forms the French lessons write, then the meaning
    "aberration": (("aberration",),
                   "Le changement des directions dans lesquelles la lumière est vue, pour un observateur qui se "
                   "déplace à travers elle : le ciel se resserre vers la direction du mouvement (section II de "
                   "l'article)."),
    "Doppler shift": (("décalage Doppler", "décalages Doppler", "effet Doppler"),
                      "Le changement de fréquence de la lumière vue par un observateur en mouvement : vers le bleu "
                      "dans la direction du mouvement, vers le rouge à l'opposé."),
    "1 + z": (("1 + z",),
              "Le rapport de la fréquence de la lumière là où elle a été émise à sa fréquence là où elle est vue : "
              "au-dessous de 1, la lumière est décalée vers le bleu, au-dessus de 1 vers le rouge. Un corps noir de "
              "température T ressemble à un corps noir de température T/(1 + z), son intensité multipliée par "
              "(1 + z)⁻⁴."),
    "impact parameter": (("paramètre d'impact", "paramètres d'impact"),
                         "b = L/E d'un rayon lumineux : la distance à laquelle il passerait du trou s'il allait en "
                         "ligne droite. Les rayons dont b est inférieur à 3√3 M tombent dans le trou."),
    "photon sphere": (("sphère des photons", "sphère de photons"),
                      "La sphère r = 3 M, où la lumière peut tourner autour du trou (de façon instable). Le bord de "
                      "la silhouette est la lumière qui l'a frôlée."),
    "silhouette": (("silhouette", "silhouettes"),
                   "Les directions dont la lumière, remontée dans le temps, finit sur l'horizon (ou sur le trou "
                   "blanc) : le disque noir du trou. Ce n'est pas la surface du trou."),
    "Einstein ring": (("anneau d'Einstein", "anneaux d'Einstein"),
                      "L'anneau dans lequel est vu le point du ciel situé exactement derrière le trou : sa lumière "
                      "contourne le trou de tous les côtés."),
    "horizon": (("horizon", "horizons"),
                "La sphère r = 2 M : rien de ce qui la traverse vers l'intérieur ne peut en ressortir. Un "
                "observateur en chute libre la traverse sans rien y remarquer."),
    "white hole": (("trou blanc", "trous blancs"),
                   "L'horizon passé du trou noir éternel : les rayons de sa silhouette, remontés dans le temps, en "
                   "sortent. Ce qu'il émet n'est pas fixé par la géométrie."),
    "amplification": (("amplification",),
                      "f : l'angle solide que couvre une partie de la vue, divisé par l'angle solide du ciel "
                      "qu'elle montre ; une étoile vue là paraît f fois plus lumineuse."),
    "proper time": (("temps propre",),
                    "Le temps de l'horloge de l'observateur lui-même, τ ; les horloges lointaines comptent le "
                    "temps de Schwarzschild t."),
    "innermost stable circular orbit": (("dernière orbite circulaire stable",),
                                        "L'orbite circulaire à r = 6 M : plus près du trou, les orbites "
                                        "circulaires sont instables."),
    "periastron": (("périastre", "périastres"), "Le point d'une orbite le plus proche du trou."),
    "static observer": (("observateur statique", "observateurs statiques"),
                        "Un observateur qui se maintient à r fixe, soutenu par une fusée ; il n'en existe aucun "
                        "sur l'horizon ni à l'intérieur."),
}


@dataclass(frozen=True)
class Term:
    """A glossary term in one language: the forms it takes in the narration (its name first, then
    plurals and variants) and its meaning."""

    forms: tuple[str, ...]
    definition: str

    @property
    def name(self) -> str:
        return self.forms[0]


TERMS = {  # by language, then by English term
    "en": {term: Term((term, term + "s"), definition) for term, definition in GLOSSARY.items()},
    "fr": {term: Term(forms, definition) for term, (forms, definition) in FRENCH_GLOSSARY.items()},
}
COLON = {"en": ": ", "fr": " : "}  # between a term and its meaning

# kept whole on a line: a short formula in brackets "√(1 − 2/r)", "1 + z", a number and its unit,
# "10 000", "r = 3 M"
_TOGETHER = (
    (re.compile(r"\((?:[\d.,/√π²³⁻⁴∞ −+×·]|(?<![^\W\d_])[^\W\d_](?![^\W\d_])){1,24}\)"),
     lambda m: m.group().replace(" ", NO_BREAK).replace("/", "/" + WORD_JOINER)),
    (re.compile(r"(?<=\w)/(?=[√(\w])"), "/" + WORD_JOINER),  # "r/√(1 − 2/r)" never breaks after its "/"
    (re.compile(r" (?=[:;?!»])|(?<=«) "), NO_BREAK),  # French punctuation stays with its word
    (re.compile(r"1 \+ z"), lambda m: m.group().replace(" ", NO_BREAK)),
    (re.compile(r"(?<=\d) (?=\d{3}\b)"), NO_BREAK),
    (re.compile(r"(?<=[\d°]) (?=(?:M|c|K|s|%|M/2|times)(?!\w))"), NO_BREAK),
    (re.compile(r"(?<![\w])([^\W\d_]\w?|1\u00a0\+\u00a0z|z) = (?=[−\d√(])"),
     lambda m: f"{m.group(1)}{NO_BREAK}={NO_BREAK}"),
)


def keep_together(text: str) -> str:
    """The text with no-break spaces inside short bracketed formulas ("√(1 − 2/r)"), no break after
    the "/" of a quotient ("r/√(…)"), in "1 + z",
    between a number and its unit ("3.1 M", "0.954 c"), in "10 000", around the "=" of "r = 3" and
    before French "; : ? !", so that a line never breaks inside them."""
    for pattern, replacement in _TOGETHER:
        text = pattern.sub(replacement, text)
    return text


def _terms_pattern(terms: dict[str, Term]) -> re.Pattern:
    """Any form of any of the terms, as a whole word, longest first (in the text as kept together)."""
    forms = sorted((form for term in terms.values() for form in term.forms), key=len, reverse=True)
    return re.compile("|".join(rf"(?<!\w){re.escape(keep_together(form))}(?!\w)" for form in forms), re.IGNORECASE)


_PATTERNS = {language: _terms_pattern(terms) for language, terms in TERMS.items()}


def glossary_term(word: str, language: str = "en") -> str | None:
    """The name of the glossary's term for a word of the text in ``language`` (any case, any of its
    forms: "Einstein rings" → "Einstein ring", "anneaux d'Einstein" → "anneau d'Einstein"), or None
    (also in a language without a glossary)."""
    word = word.replace(NO_BREAK, " ").lower()
    for term in TERMS.get(language, {}).values():
        if word in (form.lower() for form in term.forms):
            return term.name
    return None


def narration_html(text: str, links: bool = True, link_colour: str = "", language: str = "en") -> str:
    """Plain text as HTML: escaped, kept together where it must not break, its line breaks kept,
    and (with ``links``) the first use of each of the ``language``'s glossary terms linked to
    ``glossary:<term>`` (drawn in ``link_colour`` when one is given; no links in a language without
    a glossary)."""
    linked: set[str] = set()

    def link(match: re.Match) -> str:
        term = glossary_term(match.group(), language)
        if term is None or term in linked:
            return match.group()
        linked.add(term)
        style = f' style="color: {link_colour}"' if link_colour else ""
        return f'<a href="{GLOSSARY_SCHEME}{_attribute(term)}"{style}>{match.group()}</a>'

    escaped = keep_together(html.escape(text, quote=False))
    if links and language in _PATTERNS:
        escaped = _PATTERNS[language].sub(link, escaped)
    return escaped.replace("\n", "<br>")


def _attribute(text: str) -> str:
    """Text escaped for a double-quoted HTML attribute (an apostrophe, as in "anneau d'Einstein", stays)."""
    return html.escape(text, quote=False).replace('"', "&quot;")


def term_html(term: str, language: str = "en") -> str:
    """A glossary entry of ``language`` (its term's name, as glossary_term gives it) as HTML: the term
    in bold, then its meaning."""
    entry = next(entry for entry in TERMS[language].values() if entry.name == term)
    return keep_together(f"<b>{html.escape(term, quote=False)}</b>{COLON[language]}"
                         f"{html.escape(entry.definition, quote=False)}")
