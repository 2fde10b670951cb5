/**
 * Français : le catalogue de la classe de mathématiques. The course's notation (P_i, u_i, m_i, h_i,
 * x″, C², the TeX of the formulas) is the same as in English; the words are a French teacher's.
 * Typography: a no-break space before « : » and a narrow one before « ; ? ! », guillemets « »,
 * and a decimal comma in prose (numbers are written by the translator, see index.ts).
 */
import type { Catalogue } from './en';

export const fr = {
  // How the language writes numbers in prose (index.ts, proseNumber)
  'number.decimalSeparator': ',',
  // core/limits.ts: the limits every entry shares
  'limits.beyond': '{^subject} vaut {value}, au-delà de ±1e9 : Spline Lab accepte des coordonnées, des pentes et des nœuds de -1e9 à 1e9.',
  'limits.notFinite': '{^subject} n’est pas un nombre fini.',
  'limits.outsideUnitRange': '{^subject} vaut {value} ; ce doit être un nombre de {min} à {max}.',
  'limits.subject.tension': 'la tension c',
  'limits.subject.alpha': 'l’exposant centripète α',
  'limits.subject.pointX': 'x de P{index}',
  'limits.subject.pointY': 'y de P{index}',
  'limits.subject.knot': 'le nœud u{index}',
  'limits.subject.endSlopeX': 'x′ de la pente imposée s{end}',
  'limits.subject.endSlopeY': 'y′ de la pente imposée s{end}',
  'limits.subject.knotTension': 'la tension t',
  'limits.subject.continuity': 'la continuité c',
  'limits.subject.bias': 'le biais b',
  'limits.subject.atKnot': '{subject} au nœud u{index}',

  // core/input.ts: what the typed entry refuses
  'input.notAnObject': 'L’entrée doit être un objet avec « points ».',
  'input.unknownMethod': '« method » doit être l’une des valeurs {known} ; elle vaut {value}.',
  'input.unknownParametrization': '« parametrization » doit être l’une des valeurs {known} ; elle vaut {value}.',
  'input.closedNotBoolean': '« closed » doit valoir true ou false.',
  'input.knotsNotList': '« knots » doit être une liste de nombres.',
  'input.pointsNotList': 'Les points doivent être une liste de couples [x, y].',
  'input.oddInterleaved': 'Des points entrelacés demandent un nombre pair de valeurs (x, y, x, y, …) ; il y en a {got}.',
  'input.pointNotPair': 'Le point P{index} doit être un couple de nombres [x, y].',
  'input.unknownMode': '« mode » doit être l’une des valeurs {known} ; elle vaut {value}.',
  'input.functionParametrization':
    'Une fonction y(x) prend ses nœuds dans les valeurs de x : omettez « parametrization » en mode fonction.',
  'input.knotShapesNotList': '« knotShapes » doit être une liste avec une entrée par point.',
  'input.tooManyKnotShapes': 'Il y a {got} formes de nœuds pour {count} points ; donnez-en au plus une par point.',
  'input.knotShapeNotObject': 'La forme du nœud u{knot} doit être un objet avec tension, continuity et bias.',
  'input.endSlopesNotPairs': 'Les pentes aux bords doivent être deux paires [x, y] : la pente au premier nœud et au dernier.',

  // core/accuracy.ts: the error bound's warning
  'accuracy.illConditioned':
    'Le système est mal conditionné (écarts entre nœuds de tailles très différentes) : on ne peut se fier qu’à {trusted} des pentes. Répartissez les nœuds plus régulièrement.',
  'accuracy.noDigit': 'pas même le premier chiffre significatif',
  'accuracy.digits.one': 'environ {digits} chiffre significatif',
  'accuracy.digits.other': 'environ {digits} chiffres significatifs',

  // cli/solve.ts : ce qu'un cas de npm run solve refuse en plus de l'entrée du cœur
  'cli.caseNotObject': 'Un cas doit être un objet JSON avec « points » et « method ».',
  'cli.nurbsNotObject':
    '« nurbs » doit être un objet avec « degree », « knots » et « control » (et « weights » s’ils ne valent pas tous 1).',
  'cli.nurbsDegree': '« degree » doit être un nombre entier de 1 à 5.',
  'cli.nurbsNumbers': '{name} doit être une liste de nombres.',
  'cli.nurbsControl': '« control » doit être une liste de paires de nombres [x, y].',
  'cli.caseNeedsPoints': 'Un cas demande « points », une liste de paires [x, y].',
  'cli.nameNotText': '« name » doit être un texte.',
  'cli.additionNotBoolean': '{name} doit valoir true ou false.',
  'cli.unknownField': 'Un cas n’a pas de champ {name} (ses champs : {known}).',
  'cli.unknownFieldNear': 'Un cas n’a pas de champ {name} : vouliez-vous dire « {nearest} » ?',
  'cli.perKnotListNotKochanekBartels':
    '{name} n’est une liste, une valeur par point, que pour « kochanek-bartels » : donnez un seul nombre pour cette méthode.',
  'cli.perKnotCount': '{name} a {got} valeurs pour {count} points : donnez-en une par point, ou un seul nombre pour tous les nœuds.',

  // The errors of the core and the exercises (crates/spline-core/src/error.rs, crates/spline-exercises/src/error.rs): the English is their template
  'error.too-few-points': 'Cette courbe demande au moins {needed} points ; elle en a {got}.',
  'error.non-finite-coordinate': 'Le point P{index} a une coordonnée qui n’est pas un nombre fini.',
  'error.non-finite-knot': 'Le nœud u{index} n’est pas un nombre fini.',
  'error.knots-not-increasing': 'Les nœuds doivent être croissants : u{next} n’est pas plus grand que u{index}.',
  'error.knot-count-mismatch': 'Ces points demandent {needed} nœuds ; il y en a {got}.',
  'error.coincident-points':
    'Les points P{index} et P{next} sont confondus : le pas entre leurs nœuds serait nul. Déplacez l’un d’eux ou prenez des nœuds uniformes.',
  'error.non-finite-tension': 'La tension c n’est pas un nombre fini.',
  'error.invalid-alpha': 'L’exposant centripète α doit être un nombre entre 0 et 1.',
  'error.missing-end-slopes': 'La condition aux bords imposée demande les deux pentes aux extrémités.',
  'error.non-finite-end-slope': 'La pente au bord {index} a une composante qui n’est pas un nombre fini.',
  'error.knots-too-close':
    'Les nœuds u{index} et u{next} sont trop proches l’un de l’autre pour le calcul, comparés aux autres écarts : éloignez-les.',
  'error.points-too-close':
    'Les points P{index} et P{next} sont trop proches l’un de l’autre pour le calcul : éloignez-les ou prenez des nœuds uniformes.',
  'error.x-too-close':
    'Les points P{index} et P{next} ont des x trop proches l’un de l’autre pour le calcul : éloignez-les, vers la gauche ou la droite.',
  'error.overflow': 'Les nombres sont trop grands pour le calcul : réduisez l’échelle des points.',
  'error.target-out-of-range':
    'L’exercice demande la valeur numéro {index}, mais cette courbe n’en a que {got} (numérotées à partir de 0).',
  'error.target-not-in-method':
    'L’exercice demande une valeur que cette courbe ne calcule pas : les pentes par formule demandent les différences finies ou la spline cardinale, les nœuds calculés une paramétrisation chordale ou centripète, les lignes du système et les étapes de Thomas une spline naturelle, à pentes imposées ou sans nœud sur une courbe ouverte, et une étape de de Boor une B-spline dont tous les poids valent 1.',
  'error.answer-count-mismatch': 'Cette réponse demande {needed} nombres ; il y en a {got}.',
  'error.non-finite-knot-shape': 'La tension, la continuité ou le biais au nœud u{index} n’est pas un nombre fini.',
  'error.knot-shape-count-mismatch':
    'Kochanek–Bartels demande une tension, une continuité et un biais pour chacun des {needed} points ; {got} ont été donnés.',
  'error.closed-function': 'Une fonction y(x) ne peut pas être une courbe fermée : ouvrez la courbe ou quittez le mode fonction.',
  'error.equal-x':
    'Les points P{index} et P{next} ont le même x, donc une fonction y(x) ne peut pas passer par les deux : déplacez l’un d’eux vers la gauche ou la droite.',
  'error.x-not-increasing':
    'Le point P{next} est à gauche de P{index} : en mode fonction les points vont de gauche à droite, dans l’ordre des x.',
  'error.needs-function-mode': 'Les pentes monotones et d’Akima interpolent une fonction y(x) : passez en mode fonction.',
  'error.module-not-loaded':
    'Cette partie de Spline Lab n’est pas encore chargée : patientez un instant, ou rechargez la page si elle n’a pas pu être téléchargée.',
  'error.degree-out-of-range': 'Le degré doit être un nombre entier de 1 à 5 ; il vaut {got}.',
  'error.too-few-control-points': 'Une B-spline de ce degré demande au moins {needed} points de contrôle ; elle en a {got}.',
  'error.non-finite-control-point': 'Le point de contrôle P{index} a une coordonnée qui n’est pas un nombre fini.',
  'error.knot-vector-length': 'Le vecteur nodal demande {needed} nœuds (points de contrôle + degré + 1) ; il en a {got}.',
  'error.knots-decreasing': 'Un vecteur nodal ne décroît jamais : u{next} est plus petit que u{index}.',
  'error.knot-multiplicity':
    'Le nœud u{index} est répété {got} fois ; au plus {needed} copies y sont permises (le degré à l’intérieur de la courbe, le degré + 1 à ses extrémités).',
  'error.empty-domain': 'Le domaine [u_p, u_n] de la courbe se réduit à une valeur : écartez les nœuds.',
  'error.weight-count-mismatch': 'Il faut un poids par point de contrôle : {needed} ; {got} ont été donnés.',
  'error.non-positive-weight': 'Le poids w{index} doit être un nombre supérieur à 0.',
  'error.parameter-outside-domain': 'Le paramètre u doit être un nombre dans le domaine [u_p, u_n] de la courbe.',
  'error.insertion-too-many-copies': 'Ce nœud est déjà présent {got} fois ; l’insérer encore dépasserait les {needed} copies permises.',
  'error.point-count-changed':
    'Cet exercice garde ses {needed} points : déplacez-les, sans en ajouter ni en supprimer (la courbe en a {got}).',

  // ui/names.ts: the methods, end conditions and knots
  'names.familyLabel.finite-difference': 'Différences finies',
  'names.familyLabel.cardinal': 'Cardinale',
  'names.familyLabel.natural': 'Spline C² (naturelle)',
  'names.familyLabel.kochanek-bartels': 'Kochanek–Bartels (tension, continuité, biais)',
  'names.familyLabel.monotone': 'Cubique monotone (PCHIP)',
  'names.familyLabel.akima': 'Akima',
  'names.endLabel.natural': 'Naturelle (x″ = 0)',
  'names.endLabel.clamped': 'Pentes imposées',
  'names.endLabel.not-a-knot': 'Sans nœud (x‴ continue en u₁ et uₙ₋₂)',
  'names.parametrizationLabel.uniform': 'Uniforme',
  'names.parametrizationLabel.chordal': 'Chordale',
  'names.parametrizationLabel.centripetal': 'Centripète',
  'names.parametrizationLabel.custom': 'Personnalisée',
  'names.family.finite-difference': 'différences finies',
  'names.family.cardinal': 'spline cardinale',
  'names.family.natural': 'spline C²',
  'names.family.kochanek-bartels': 'Kochanek–Bartels',
  'names.family.monotone': 'cubique monotone',
  'names.family.akima': 'Akima',
  'names.familyTitle.finite-difference': 'Différences finies',
  'names.familyTitle.cardinal': 'Spline cardinale',
  'names.familyTitle.natural': 'Spline C²',
  'names.familyTitle.kochanek-bartels': 'Spline de Kochanek–Bartels',
  'names.familyTitle.monotone': 'Cubique monotone',
  'names.familyTitle.akima': 'Spline d’Akima',
  'names.spline.natural': 'spline naturelle',
  'names.spline.clamped': 'spline à pentes imposées',
  'names.spline.not-a-knot': 'spline sans nœud',
  'names.parametrization.uniform': 'uniforme',
  'names.parametrization.chordal': 'chordale',
  'names.parametrization.centripetal': 'centripète',
  'names.parametrization.custom': 'nœuds personnalisés',
  'names.knots.uniform': 'nœuds uniformes',
  'names.knots.chordal': 'nœuds chordaux',
  'names.knots.centripetal': 'nœuds centripètes',
  'names.knots.custom': 'nœuds personnalisés',
  'names.modeLabel.curve': 'Courbe P(u)',
  'names.modeLabel.function': 'Fonction y(x)',

  // state/url.ts: what a link or an attribute cannot say
  'url.tooLong': 'Le lien est trop long pour être un état de Spline Lab ({length} caractères ; au plus {max}).',
  'url.notNameValue': 'Le lien est abîmé : {part} n’est pas de la forme nom=valeur.',
  'url.brokenEscape': 'Le lien est abîmé : {part} contient un échappement % incomplet.',
  'url.linkSettingTwice': 'Le lien donne deux fois le réglage {name}.',
  'url.unknownVersion': 'Le lien a une version de format inconnue, {version}.',
  'url.newerVersion':
    'Le lien a été fait par une version plus récente de Spline Lab (format {version}) ; celle-ci lit le format {known}. Ouvrez-le avec la version plus récente.',
  'url.checkMismatch':
    'Le lien est incomplet ou a été modifié après sa création (sa somme de contrôle ne correspond pas). Copiez de nouveau le lien en entier, ou retirez « check=… » pour utiliser un lien modifié à la main.',
  'url.unknownSetting': 'Spline Lab n’a pas de réglage {name} (réglages connus : {known}).',
  'url.unknownSettingNear': 'Spline Lab n’a pas de réglage {name} : vouliez-vous dire « {nearest} » ?',
  'url.settingTwice': 'Le réglage {name} est donné deux fois.',
  'url.settingTooLong': 'Le réglage {name} est trop long ({length} caractères ; au plus {max}).',
  'url.shape.open': '{count} points',
  'url.shape.closed': '{count} points d’une courbe fermée',
  'url.knotCount': 'Le réglage {name} demande {needed} valeurs pour {shape} (il en a {got}).',
  'url.notANumber': 'Le réglage {name} contient {value} là où il faut un nombre.',
  'url.numberTooLarge': 'Le réglage {name} contient le nombre {value}, trop grand pour tout ordinateur.',
  'url.notUnit': 'Le réglage {name} doit être un nombre de 0 à 1 (il vaut {value}).',
  'url.notAPair': 'Le réglage {name} contient {value} là où il faut un couple « x,y ».',
  'url.tooManyPoints': 'Le réglage {name} a {count} points ; Spline Lab en accepte au plus {max}.',
  'url.endSlopeCount': 'Le réglage {name} demande deux pentes « x,y x,y » (au début et à la fin ; il en a {got}).',
  'url.tooManyValues': 'Le réglage {name} a {count} valeurs ; au plus {max} sont utilisées.',
  'url.notBoolean': 'Le réglage {name} doit valoir true ou false (il vaut {value}).',
  'url.weightNotPositive': 'Le réglage {name} demande des poids supérieurs à 0 (l’un vaut {value}).',
  'url.notOneOf': 'Le réglage {name} doit être l’une des valeurs {known} (il vaut {value}).',
  'url.namedTwice': 'Le réglage {name} nomme deux fois {value}.',
  'url.compareShape':
    'Le réglage {name} demande « méthode,bord,paramétrisation », par exemple « natural,natural,chordal », ou « uniform-b-spline » (il vaut {value}).',
  'url.stepShape': 'Le réglage {name} demande « étape,sous-étape », par exemple « 3,2 » (il vaut {value}).',
  'url.stageRange': 'Le réglage {name} désigne l’étape {stage} ; les étapes vont de 1 à {last}.',
  'url.subStepRange': 'Le réglage {name} désigne la sous-étape {index} ; au plus {max}.',
  'url.notWhole': 'Le réglage {name} doit être un nombre entier (il vaut {value}).',
  'url.selectionRange': 'Le réglage {name} vaut {index}, mais il n’y a que {count} choix possibles (de 0 à {last}).',
  'traits.unknown': 'Spline Lab n’a pas de trait {name} (traits connus : {known}).',
  'traits.badValue': 'Le trait {name} ne peut pas valoir {value}.',
  'url.exerciseShape':
    'Le réglage {name} demande « type,graine », « type,graine,essais » ou « type,graine,essais,cible », par exemple « coefficient,7,3 » (il vaut {value}).',
  'url.exerciseKind': 'Le réglage {name} désigne le type {value} ; les types sont {known}.',
  'url.exerciseSeed': 'Le réglage {name} a la graine {value} ; une graine est un nombre entier de 0 à {max}.',
  'url.exerciseAttempts': 'Le réglage {name} permet {value} essais ; permettez un nombre entier de 1 à {max}.',
  'url.knotShapeShape': 'Le réglage {name} contient {value} là où « nœud,tension,continuité,biais » est attendu.',
  'url.knotShapeRange': 'Le réglage {name} nomme le nœud u{knot}, mais il n’y a que {count} points.',
  'url.knotShapeTwice': 'Le réglage {name} nomme deux fois le nœud u{knot}.',
  'url.exerciseTarget':
    'Le réglage {name} désigne la cible {value} ; une cible est un intervalle, un nœud ou une ligne, un nombre entier compté à partir de 0.',
  'url.exerciseTargetKind': 'Le réglage {name} désigne une cible, mais un exercice {kind} n’en a pas : sa réponse est une courbe.',
  'url.assignmentItemName': '{name} (élément {index})',
  'url.assignmentPartTwice': 'Le réglage {name} donne {part} deux fois.',
  'url.assignmentWeight': 'Le réglage {name} a le poids {value} ; un poids est un nombre entier de 1 à {max}.',
  'url.assignmentTooMany': 'Le réglage {name} a plus de {max} éléments ; un devoir en a au plus {max}.',
  'url.assignmentPart':
    'Le réglage {name} contient {value}, qui n’est ni un exercice (« type,graine,essais ») ni « weights:… » ni « per-student ».',
  'url.assignmentEmpty':
    'Le réglage {name} ne désigne aucun exercice ; donnez ses éléments comme des exercices séparés par « ; », par exemple « coefficient,7,2;system-row,7,2 ».',
  'url.assignmentWeights':
    'Le réglage {name} donne {count} poids pour {items} éléments ; donnez un poids par élément, par exemple « weights:1,2,1 ».',
  'url.assignmentAndExercise': 'Un lien désigne {assignment} ou {exercise}, pas les deux.',
  'url.exerciseCurve':
    'Le réglage {name} désigne la courbe partagée {value} ; une courbe partagée est une graine, un nombre entier de 0 à {max}.',
  'url.exerciseCurveKind':
    'Le réglage {name} désigne une courbe partagée, mais un exercice {kind} ne peut pas porter sur elle : la courbe partagée est une spline naturelle, encastrée ou sans nœud (not-a-knot), pour {known}.',
  'url.assignmentItemCurve':
    'Le réglage {name} donne une courbe dans l’élément {index} ; donnez une seule fois la courbe que partagent les éléments, sous la forme « curve:… ».',
  'url.assignmentCurveKind':
    'Le réglage {name} partage une courbe, mais l’élément {index} est un exercice {kind} ; une courbe partagée sert à {known}.',

  // ui/notice.ts: the notice above the app
  'notice.linkRejected': 'Ce lien n’a pas pu être ouvert. {reason} La courbe par défaut est affichée à la place.',
  'notice.linkRejectedSavedKept':
    'Ce lien n’a pas pu être ouvert. {reason} La courbe par défaut est affichée à la place. Votre courbe enregistrée est conservée tant que vous ne modifiez pas celle-ci.',
  'notice.linkUnread': 'Ce lien n’a pas pu être ouvert. {reason} La courbe n’a pas changé.',
  'notice.openSaved': 'Ouvrir ma courbe enregistrée',
  'notice.secondModuleMissing':
    'Une partie de Spline Lab n’a pas pu être chargée (son second module n’est pas arrivé) : les exercices, la description, les longueurs d’arc, les graphes et les formes manquent. L’éditeur fonctionne comme avant ; rechargez la page pour réessayer.',
  'notice.dismiss': 'Fermer',
  'notice.storageRefused':
    'Cette courbe n’a pas pu être gardée : le navigateur a refusé de l’enregistrer (son stockage est plein ou bloqué). Les courbes gardées avant sont intactes ; copiez le lien pour garder celle-ci.',

  // app/lazy-view.ts: a view whose chunk is fetched after the first paint, while it loads or when it could not be
  'lazy.loading': 'Chargement en cours : {part}…',
  'lazy.missing':
    '{^part} n’a pas pu être chargé (le réseau ne l’a pas livré). Le reste de l’éditeur fonctionne comme avant ; rechargez la page pour réessayer.',
  'lazy.part.assignment': 'le devoir',
  'lazy.part.exercise': 'l’exercice',
  'lazy.part.points': 'le panneau des points et des nœuds',
  'lazy.part.coefficients': 'le panneau des coefficients',
  'lazy.part.matrix': 'le panneau du système des pentes',
  'lazy.part.stepper': 'le panneau de la dérivation pas à pas',
  'lazy.part.plots': 'le panneau des courbes de continuité',
  'lazy.part.forms': 'le panneau des formes d’une cubique',
  'lazy.part.bspline': 'le panneau des B-splines et NURBS',
  'lazy.part.share': 'le panneau de partage et d’export',
  'lazy.part.description': 'le panneau de description de la courbe',
  'lazy.part.audio': 'le panneau d’écoute de la courbe',

  // app/language.ts: a language whose words could not be fetched
  'language.missing':
    'Les mots en {language} de Spline Lab n’ont pas pu être chargés (le réseau ne les a pas livrés) : il parle anglais. Rechargez la page pour réessayer.',
  'language.name.en': 'anglais',
  'language.name.fr': 'français',

  // ui/number-input.ts: a typed number refused
  'numberInput.empty': '{^what} demande un nombre : la valeur n’a pas été changée.',
  'numberInput.notANumber': '« {text} » n’est pas un nombre : {what} n’a pas été changé. Tapez un nombre décimal comme -1,25 ou 3e-2.',

  // app/element.ts: the element's notices
  'widget.traitsRejected': 'Les traits du widget n’ont pas pu être appliqués. {reason} La courbe est inchangée.',
  'element.attributesRejected':
    'Les attributs de cet élément <spline-lab> n’ont pas pu être lus. {reason} La courbe par défaut est affichée à la place.',
  'element.newAttributesRejected':
    'Les nouveaux attributs de cet élément <spline-lab> n’ont pas pu être lus. {reason} La courbe n’a pas changé.',
  'element.coreDidNotLoad': 'Spline Lab n’a pas pu démarrer : son module WebAssembly ne s’est pas chargé ({reason}).',
  'element.settingsRejected':
    'Les réglages donnés à cet élément <spline-lab> n’ont pas pu être appliqués. {reason} La courbe est inchangée.',
  'element.settingsDuringExercise':
    'Cet élément <spline-lab> contient un exercice en cours : ses réglages ne peuvent être ni lus ni changés avant la fin de l’exercice.',

  // views/canvas: the canvas, its tools and messages
  'canvas.label': 'Zone de tracé de la spline',
  'canvas.roleDescription': 'éditeur de spline',
  'canvas.keys':
    '] et [ (Page suivante, Page précédente) : point suivant et précédent · Début, Fin : premier, dernier · flèches : le déplacer (Maj : finement), ou faire glisser la vue · Suppr : l’enlever · Échap : désélectionner · Ctrl+Z, Ctrl+Maj+Z : annuler, rétablir · + − 0 : zoomer, ajuster · S : écouter la courbe · Tab quitte la zone de tracé.',
  'canvas.zoomIn': 'Zoomer',
  'canvas.zoomOut': 'Dézoomer',
  'canvas.fit': 'Ajuster',
  'canvas.fitLabel': 'Ajuster la vue aux points',
  'canvas.tangentLegend':
    'Poignées des tangentes : le segment de P − h·m/3 à P + h·m/3 en chaque nœud (m = dP/du, h l’intervalle voisin), ce sont les points de contrôle de Bézier de la courbe.',
  'canvas.endSlopeLegend':
    'Losanges : les pentes imposées aux bords s₀ et s₁, en P + h·s/3 ; faites-les glisser, ou tapez s dans le tableau des points.',
  'canvas.comparedWarning': 'La courbe comparée : {warning}',
  'canvas.lastValidShown': 'La dernière courbe valide est affichée en pointillés.',
  'canvas.noCurveYet': 'Aucune courbe ne peut encore passer par ces points.',
  'canvas.selected': '{point} sélectionné sur {count}, en x = {x}, y = {y}.',
  'canvas.arcLengthLegend': 'anneaux : vitesse constante, points : u constant ; longueur {length}',
  'canvas.overshoot': 'dépassement {beyond}',

  // views/canvas/knot-line.ts: the knot line under the canvas
  'knotLine.title': 'Nœuds u',
  'knotLine.knot': 'Nœud',
  'knotLine.label': 'Axe des nœuds',
  'knotLine.customMode': 'personnalisés : faites glisser un nœud, utilisez les flèches ou tapez sa valeur',
  'knotLine.computed': 'paramétrisation {parametrization}, nœuds calculés',
  'knotLine.computedLastValid': 'paramétrisation {parametrization}, nœuds calculés pour la dernière courbe valide',
  'knotLine.computedNoneYet': 'paramétrisation {parametrization}, nœuds calculés : aucun pour l’instant',
  'knotLine.chooseCustom': '(choisissez des nœuds personnalisés pour les modifier)',
  'knotLine.axisEditable': 'Nœud u{index} : les flèches le déplacent',
  'knotLine.axisReadOnly': 'Nœuds (calculés, en lecture seule)',
  'knotLine.noKnot': 'aucun nœud',
  'knotLine.functionMode': 'les x des points (mode fonction y(x))',

  // views/controls: the curve's settings
  'controls.label': 'Réglages de la courbe',
  'controls.method': 'Méthode',
  'controls.tension': 'Tension c',
  'controls.catmullRom': 'Catmull-Rom (c = 0)',
  'controls.zigzag': 'Ligne brisée (c = 1)',
  'controls.end': 'Condition aux bords',
  'controls.knots': 'Nœuds',
  'controls.alpha': 'Exposant α',
  'controls.closed': 'Courbe fermée',
  'controls.undo': 'Annuler',
  'controls.undoHint': 'Annuler (Ctrl+Z)',
  'controls.redo': 'Rétablir',
  'controls.redoHint': 'Rétablir (Ctrl+Maj+Z)',
  'controls.deletePoint': 'Supprimer le point',
  'controls.deleteHint': 'Supprimer le point sélectionné (touche Suppr)',
  'controls.deleteThis': 'Supprimer {point}',
  'controls.present': 'Présenter',
  'controls.presentHint':
    'Mode présentation pour un vidéoprojecteur : gros caractères, traits épais, fort contraste, plein écran (Échap pour quitter)',
  'controls.leavePresentation': 'Quitter la présentation',
  'controls.leaveHint': 'Retour à l’éditeur (Échap en plein écran)',
  'controls.mode': 'Mode',
  'controls.shapeTension': 'Tension t',
  'controls.continuity': 'Continuité c',
  'controls.bias': 'Biais b',
  'controls.cardinalPreset': 'Cardinale (c = b = 0)',
  'controls.catmullRomPreset': 'Catmull-Rom (t = c = b = 0)',
  'controls.settings': 'Réglages',

  // state/presets.ts: the classic cases
  'preset.overshoot.name': 'Dépassement à une marche',
  'preset.overshoot.description':
    'La spline C² doit se courber continûment : elle dépasse les paliers de part et d’autre de la marche et ondule en s’en éloignant. La courbe cardinale (en pointillés) dépasse moins : ses pentes ne voient que les voisins.',
  'preset.uneven-spacing.name': 'Espacement irrégulier : les nœuds uniformes échouent',
  'preset.uneven-spacing.description':
    'Cinq points sur un cercle, trois très proches, puis de grands écarts. Avec des nœuds uniformes, chaque intervalle reçoit la même part de u : la courbe se précipite dans les grands écarts et traîne (jusqu’à faire des boucles) dans les petits. Des nœuds chordaux (en pointillés) donnent à chaque intervalle la longueur de sa corde et restent près du cercle.',
  'preset.catmull-rom-cusp.name': 'Points presque confondus : le point de rebroussement de Catmull-Rom',
  'preset.catmull-rom-cusp.description':
    'Deux points presque l’un sur l’autre. La spline de Catmull-Rom uniforme garde ses longues tangentes sur ce tout petit intervalle et y fait un point de rebroussement ou une boucle ; des nœuds centripètes (en pointillés) raccourcissent les tangentes avec la corde et la boucle disparaît.',
  'preset.closed-shape.name': 'Une forme fermée',
  'preset.closed-shape.description':
    'Une courbe fermée : P₆ = P₀, et le système C² se referme sur lui-même (les coefficients des coins de la matrice, résolu par Sherman-Morrison). Le peigne de courbure montre la courbure qui varie sans à-coup tout autour.',
  'preset.local-global.name': 'Contrôle local ou global',
  'preset.local-global.description':
    'Faites glisser un point : avec la spline cardinale, seuls les quatre intervalles autour de lui bougent ; passez à la spline C² et tous les intervalles bougent, de moins en moins avec la distance. L’ombrage montre de combien chaque intervalle a bougé.',

  // views/overlays: the teaching overlays and the insight controls
  'compare.what': '{parametrization}, {method}',
  'compare.label': 'comparaison : {what}',
  'compare.bspline': 'B-spline cubique uniforme (approximante)',
  'evaluationPoint.label': 'P(ū = {ubar}) sur l’intervalle {interval}',
  'locality.still': 'n’a pas bougé',
  'locality.moved': 'a bougé de {distance}',
  'locality.knots': 'les nœuds',
  'locality.endSlopes': 'les pentes aux bords',
  'locality.caption':
    'Localité : de combien chaque intervalle a bougé depuis que vous avez commencé à déplacer {what} ; en pointillés : la courbe d’avant.',
  'slopeInspector.average': 'moyenne simple',
  'slopeInspector.catmullRom': 'Catmull-Rom',
  'slopeInspector.chord': 'corde',
  'slopeInspector.slope': 'cette courbe',
  'insight.overlays': 'Superpositions',
  'insight.comb': 'Peigne de courbure',
  'insight.combHint': 'Des dents le long de la normale, aussi longues que la courbure',
  'insight.locality': 'Localité',
  'insight.localityHint': 'Après un glissement, ombrer de combien chaque intervalle a bougé',
  'insight.slopeInspector': 'Inspecteur de pentes',
  'insight.slopeInspectorHint': 'Les pentes des sécantes et leurs moyennes au point sélectionné',
  'insight.sameMethod': 'Même méthode ({method}), autres nœuds',
  'insight.sameKnots': 'Mêmes nœuds ({knots}), autre méthode',
  'insight.compareWith': 'Comparer avec',
  'insight.compareNothing': 'rien',
  'insight.otherCurve': 'Une autre sorte de courbe sur les mêmes points',
  'insight.compareError': 'La seconde courbe ne peut pas être calculée : {reason}',
  'insight.choosePreset': 'Choisir un cas classique…',
  'insight.presets': 'Exemples',
  'insight.presetNote': '{name} : {description}',
  'insight.label': 'Pourquoi les méthodes diffèrent : superpositions et exemples',
  'insight.selectPoint':
    'Sélectionnez un point de contrôle (cliquez dessus, ou appuyez sur ] dans la zone de tracé) pour y comparer les pentes.',
  'insight.secant': 'sécante {secant}',
  'insight.secants': 'sécantes {first} et {second}',
  'insight.average': 'moyenne simple (différences finies)',
  'insight.catmullRom': 'pondérée par l’intervalle opposé (Catmull-Rom)',
  'insight.chord': 'corde {chord}',
  'insight.thisCurve': 'cette courbe ({method}) : {slope}',
  'insight.endPoint': '{point} est une extrémité : il n’y a qu’une sécante, et toutes les méthodes partent d’elle.',
  'insight.sameLength': 'Les deux intervalles ont ici la même longueur : les trois moyennes coïncident.',
  'insight.differentLength': 'Les deux intervalles n’ont pas la même longueur : les trois moyennes diffèrent.',
  'insight.slopesAt': 'Pentes en {point}',
  'insight.arcLength': 'Longueur d’arc',
  'insight.arcLengthHint':
    'Où se trouve à intervalles de temps égaux un point qui avance à vitesse constante (anneaux), à côté d’un point qui avance à u constant (points)',

  // Small pieces of prose shared by the views
  'format.quoted': '« {text} »',
  'format.pair': '({x} ; {y})',

  // view/panel-shell.ts: every side panel
  'panel.staleNote':
    'Ces nombres sont ceux de la dernière courbe valide : la courbe actuelle ne peut pas être calculée (voir le message près de la zone de tracé).',
  'panel.noCurveNote': 'Pas encore de nombres : ces points ne forment pas une courbe (voir le message près de la zone de tracé).',

  // views/panels/points-panel.ts: the points table
  'points.title': 'Points et nœuds',
  'points.tableLabel': 'Points de contrôle P_i avec leurs nœuds u_i, leurs pas h_i et leurs pentes',
  'points.scrollerLabel': 'Tableau des points : les flèches sélectionnent un point',
  'points.column.index': 'Indice du point',
  'points.column.x': 'Abscisse x de P_i (modifiable)',
  'points.column.y': 'Ordonnée y de P_i (modifiable)',
  'points.column.u': 'Nœud u_i',
  'points.column.h': 'h_i = u_{i+1} − u_i, l’intervalle de P_i au point suivant',
  'points.column.xSlope': 'Pente x′_i = dx/du en u_i (modifiable aux extrémités quand les pentes sont imposées)',
  'points.column.ySlope': 'Pente y′_i = dy/du en u_i (modifiable aux extrémités quand les pentes sont imposées)',
  'points.column.knotShape': '{^subject} au nœud u_i (modifiable : une valeur saisie ici devient celle du nœud)',
  'points.column.incomingSlope': 'm⁻_i : la pente par laquelle finit l’intervalle avant P_i (diffère de m_i = m⁺_i là où c_i ≠ 0)',
  'points.add': 'Ajouter un point',
  'points.addAfter': 'Ajouter un point après {point}',
  'points.addBeyond': 'Prolonge la dernière corde au-delà de {point}',
  'points.addMidpoint': 'Ajoute le milieu de {point} et {next}',
  'points.removes': 'Supprime {point}',
  'points.keepAtLeast': 'Une courbe demande au moins {count} points',
  'points.selectFirst': 'Sélectionnez d’abord un point (cliquez sur sa ligne ou sur le point dans la zone de tracé)',
  'points.closedNote':
    'Courbe fermée : h{last} est l’intervalle de {point} qui revient à {first}, et la dernière ligne, u{n}, est le nœud où la courbe revient en {first}.',

  // views/panels/coefficients-panel.ts: the Hermite coefficients
  'coefficients.title': 'Coefficients',
  'coefficients.caption': 'Sur l’intervalle i, de P_i à P_{i+1} : x(ū) = a_0 + a_1 ū + a_2 ū² + a_3 ū³ avec ū = (u − u_i)/h_i, où',
  'coefficients.sameForY': 'et de même pour y(ū) sur la seconde ligne de chaque rangée.',
  'coefficients.column.interval': 'Intervalle i, de P_i à P_{i+1}',
  'coefficients.column.coordinate': 'La coordonnée : x en haut, y en bas',
  'coefficients.column.coordinateName': 'coordonnée',
  'coefficients.column.a': 'a{k} de x (première ligne) et de y (seconde ligne)',
  'coefficients.column.length': 'L_i, la longueur d’arc de l’intervalle i : ∫ |P′(u)| du de u_i à u_{i+1}',
  'coefficients.tableLabel': 'Coefficients de Hermite a0 à a3 de x et de y, une rangée par intervalle',
  'coefficients.scrollerLabel': 'Tableau des coefficients : les flèches sélectionnent un intervalle',
  'coefficients.rowTitle': 'De P{from} à P{to}',

  // views/panels/matrix-panel.ts: the system for the slopes, or their formulas
  'matrix.systemTitle': 'Système des pentes',
  'matrix.formulasTitle': 'Formules des pentes',
  'matrix.interiorRow': 'ligne i : {interior} ;',
  'matrix.cyclic.rows': 'Courbe fermée : toutes les lignes sont des lignes intérieures, ligne i : {interior}, avec les indices modulo n ;',
  'matrix.cyclic.corners':
    'les coefficients des coins A[0][n−1] = h_0 (en haut à droite) et A[n−1][0] = h_{n−2} (en bas à gauche) referment donc la boucle.',
  'matrix.natural.first': 'ligne 0 : 2h_0 x′_0 + h_0 x′_1 = 3(x_1 − x_0)   (x″ = 0 au début) ;',
  'matrix.natural.last': 'ligne n−1 : h_{n−2} x′_{n−2} + 2h_{n−2} x′_{n−1} = 3(x_{n−1} − x_{n−2})   (x″ = 0 à la fin).',
  'matrix.natural.uniform':
    'Avec des nœuds uniformes (tous les h_i = 1), c’est la matrice du cours 2 1 / 1 4 1 / … / 1 2 avec d_i = 3(x_{i+1} − x_{i−1}).',
  'matrix.clamped.first': 'ligne 0 : x′_0 = s_0, la pente imposée au début ;',
  'matrix.clamped.last': 'ligne n−1 : x′_{n−1} = s_1, la pente imposée à la fin.',
  'matrix.parabola.lead':
    'n = 3 : l’unique nœud intérieur u_1 ne sépare rien (x‴ y est continue), la courbe est donc une seule cubique passant par les trois points : la parabole d’interpolation. Sa pente est affine en u, donc sur chaque intervalle la moyenne des pentes aux extrémités est la pente de la sécante v_i = (x_{i+1} − x_i)/h_i :',
  'matrix.parabola.first': 'ligne 0 : x′_0 + x′_1 = 2v_0 ;',
  'matrix.parabola.middle': 'ligne 1 : {interior} ;',
  'matrix.parabola.last': 'ligne 2 : x′_1 + x′_2 = 2v_1.',
  'matrix.notAKnot.first':
    'ligne 0 : h_1 x′_0 + (h_0 + h_1) x′_1 = ((h_0 + 2(h_0 + h_1)) h_1 v_0 + h_0² v_1)/(h_0 + h_1), avec v_i = (x_{i+1} − x_i)/h_i   (x‴ continue en u_1) ;',
  'matrix.notAKnot.last': 'ligne n−1 : le symétrique de la ligne 0 (x‴ continue en u_{n−2}).',
  'matrix.tableLabel':
    'Système tridiagonal A x′ = d : la ligne i est l’équation du nœud i et la colonne j contient le coefficient de l’inconnue x′_j (quand les colonnes ne tiennent pas, chaque ligne ne montre que sa bande, les colonnes i−1, i et i+1) ; puis l’inconnue x′_i et les seconds membres d_x et d_y (la même matrice avec d_y donne y′). Les cases vides sont des zéros.',
  'matrix.scrollerLabel': 'Tableau du système : les flèches sélectionnent une ligne',
  'matrix.systemLead': 'Le système A x′ = d avec la normalisation du cours, une ligne par nœud (la même matrice A avec d_y donne y′) :',
  'matrix.bandNote':
    'n = {size} : les {size} colonnes ne tiennent pas dans ce panneau, chaque ligne i ne montre donc que sa bande, les coefficients de x′ dans les colonnes i−1, i et i+1 ; tous les autres coefficients sont nuls.',
  'matrix.bandNoteCyclic':
    'n = {size} : les {size} colonnes ne tiennent pas dans ce panneau, chaque ligne i ne montre donc que sa bande, les coefficients de x′ dans les colonnes i−1, i et i+1 (les coins : la colonne i−1 de la ligne 0 est la colonne n−1, la colonne i+1 de la ligne n−1 est la colonne 0) ; tous les autres coefficients sont nuls.',
  'matrix.windowNote': 'n = {size} : seule la bande près des lignes {first} à {last} est dessinée ; ⋯ remplace des zéros.',
  'matrix.windowNoteCyclic':
    'n = {size} : seule la bande près des lignes {first} à {last} est dessinée, avec les colonnes des coins 0 et n−1 ; ⋯ remplace des zéros.',
  'matrix.formulaTableLabel': 'Pente en chaque nœud : la formule avec les nombres de la courbe, et sa valeur',
  'matrix.formulaScrollerLabel': 'Formules des pentes : les flèches sélectionnent un nœud',
  'matrix.column.knot': 'Nœud i',
  'matrix.column.formula': 'formule de la pente en u_i',
  'matrix.column.formulaHint': 'La formule avec les nombres',
  'matrix.column.value': 'valeur',
  'matrix.column.valueHint': 'La pente calculée par le noyau',
  'matrix.formulaLead': '{family} : pas de système à résoudre, chaque pente est donnée par une formule :',
  'matrix.formulaLeadTension': '{family} : pas de système à résoudre, chaque pente est donnée par une formule, ici c = {tension} :',
  'matrix.formulaLeadShapes':
    '{family} : pas de système à résoudre, chaque pente est donnée par une formule, ici t = {tension}, c = {continuity}, b = {bias} là où un nœud n’a pas ses propres valeurs :',

  // views/panels/slope-formulas.ts: the slope formulas of the local methods
  'formulas.closed': 'Courbe fermée : chaque nœud utilise ses deux voisins, indices modulo n (P_{−1} = P_{n−1}, P_n = P_0).',
  'formulas.finiteDifference': 'x′_i = (x_{i+1} − x_i)/(2h_i) + (x_i − x_{i−1})/(2h_{i−1}), la moyenne des pentes des deux sécantes ;',
  'formulas.finiteDifferenceEnds': 'décentrée aux extrémités : x′_0 = (x_1 − x_0)/h_0 et x′_{n−1} = (x_{n−1} − x_{n−2})/h_{n−2}.',
  'formulas.cardinal': 'x′_i = (1 − c)(h_i v_{i−1} + h_{i−1} v_i)/(h_{i−1} + h_i) avec les pentes des sécantes v_i = (x_{i+1} − x_i)/h_i ;',
  'formulas.cardinalEnds': 'aux extrémités : x′_0 = (1 − c) v_0 et x′_{n−1} = (1 − c) v_{n−2}.',
  'formulas.kochanekBartels':
    'm⁺_i = (1 − t)((1 + b)(1 + c) h_i v_{i−1} + (1 − b)(1 − c) h_{i−1} v_i)/(h_{i−1} + h_i) commence l’intervalle i ; m⁻_i, avec (1 − c) et (1 + c) échangés, termine l’intervalle i − 1 (dans le tableau des points) ;',
  'formulas.kochanekBartelsEnds': 'aux extrémités : (1 − t) v_0 et (1 − t) v_{n−2}.',
  'formulas.monotone':
    'y′_i = 0 là où v_{i−1} et v_i sont de signes contraires ou l’un est nul, sinon (w_1 + w_2)/(w_1/v_{i−1} + w_2/v_i) avec w_1 = 2h_i + h_{i−1}, w_2 = h_i + 2h_{i−1} ;',
  'formulas.monotoneEnds':
    'aux extrémités l’estimation à trois points, limitée pour que la courbe ne dépasse pas (comme PchipInterpolator de SciPy) ; x′_i = 1.',
  'formulas.akima':
    'y′_i = (|v_{i+1} − v_i| v_{i−1} + |v_{i−1} − v_{i−2}| v_i)/(|v_{i+1} − v_i| + |v_{i−1} − v_{i−2}|), la moyenne de v_{i−2} et v_{i+1} là où les deux poids sont nuls ;',
  'formulas.akimaEnds':
    'au-delà des extrémités les sécantes se prolongent en ligne droite (comme Akima1DInterpolator de SciPy) ; x′_i = 1.',

  // ui/system-table.ts: the rows of the system
  'system.solved': 'solution : x′{index} = {x}, y′{index} = {y}',
  'system.entry': 'A[{i}][{j}] : le coefficient de x′{j} dans la ligne {i}',
  'system.zerosLeftOut': 'zéros omis',
  'system.rowHeader': 'ligne',
  'system.rowHeaderHint': 'Ligne i : l’équation du nœud i',
  'system.gapHint': 'Colonnes de zéros omises',
  'system.columnHint': 'Colonne {j} : le coefficient de x′{j}',
  'system.bandColumnHint': 'Colonne {name} de la ligne i : le coefficient de {unknown}',
  'system.equationHint':
    'L’inconnue x′_i et les seconds membres d_x et d_y (la même matrice avec d_y donne y′_i) ; survolez une ligne pour voir les pentes obtenues',

  // views/welcome: the title and the first visit's help
  'welcome.subtitle': 'splines cubiques de Hermite, pas à pas',
  'welcome.help':
    'Double-cliquez (ou touchez deux fois) pour ajouter un point, glissez un point pour le déplacer ; au clavier : Tab vers le tracé, puis ] et [ choisissent un point, les flèches le déplacent.',
  'welcome.dismiss': 'Compris',
  'welcome.dismissLabel': 'Compris : masquer cette aide',

  // views/plots: the continuity plots
  'plots.title': 'Graphes de continuité',
  'plots.x': 'x en fonction de u',
  'plots.y': 'y en fonction de u',
  'plots.first': 'la dérivée première en u',
  'plots.second': 'la dérivée seconde en u',
  'plots.plotLabel': '{plot}, avec les nœuds marqués',
  'plots.derivativesOf': 'Dérivées de',
  'plots.intro': 'Chaque intervalle est tracé séparément : un saut en un nœud (en pointillés) apparaît comme un écart.',
  'plots.tooManyJoins': 'Au-delà de {max} intervalles, les graphes ne comparent pas {name}″ nœud par nœud.',
  'plots.singleInterval': 'Un seul intervalle : une seule cubique, rien à raccorder.',
  'plots.continuous': '{name}″ est continue en chaque nœud : la courbe est C².',
  'plots.jumps': '{name}″ fait des sauts aux nœuds (jusqu’à {jump}, en {knot} = {u}) : la courbe est C¹ mais pas C².',
  'plots.naturalEnds': '{name}″ = 0 aux deux extrémités : la condition aux bords naturelle.',
  'plots.ends': 'Aux extrémités, {name}″ = {start} et {end}.',
  'plots.speed': 'la vitesse |P′(u)|',

  // views/export/share-panel.ts: sharing and exporting
  // views/export/my-curves-section.ts et app/my-curves.ts : les courbes de l'élève
  'curves.title': 'Mes courbes',
  'curves.defaultName': 'Courbe {number}',
  'curves.otherTabName': '{name} (autre onglet)',
  'curves.editing': 'Vos modifications sont gardées dans « {name} ».',
  'curves.notKept': 'Cette courbe n’est pas à vous : modifiez-la pour la garder comme nouvelle courbe.',
  'curves.none': 'Aucune courbe gardée : la courbe que vous modifiez sera gardée ici.',
  'curves.nameLabel': 'Nom de {name}',
  'curves.open': 'Ouvrir',
  'curves.openLabel': 'Ouvrir {name}',
  'curves.delete': 'Supprimer',
  'curves.deleteLabel': 'Supprimer {name}',
  'curves.confirmDelete': 'Supprimer « {name} » ? Elle ne pourra pas être récupérée.',
  'share.title': 'Partager et exporter',
  'share.shareTitle': 'Partager cet état',
  'share.copyLink': 'Copier le lien',
  'share.copyIframe': 'Copier l’iframe',
  'share.copyElement': 'Copier <spline-lab>',
  'share.asExercise': 'En exercice : la méthode est fixée et ses réglages sont masqués',
  'share.numbersTitle': 'Exporter les nombres',
  'share.tableLabel': 'Tableau',
  'share.formatLabel': 'Format',
  'share.table.slopes': 'Points, nœuds et pentes',
  'share.table.coefficients': 'Coefficients a0..a3',
  'share.table.bezier': 'Points de contrôle de Bézier B0..B3',
  'share.table.bsplineKnots': 'B-spline : vecteur nodal',
  'share.table.bsplineControl': 'B-spline : points de contrôle et poids',
  'share.table.bsplineBezier': 'B-spline : morceaux de Bézier',
  'share.table.bsplineSpans': 'B-spline : a0..a3 de chaque morceau',
  'share.table.system': 'Matrice et seconds membres',
  'share.copy': 'Copier',
  'share.download': 'Télécharger',
  'share.pictureTitle': 'Exporter l’image',
  'share.pngResolution': 'Résolution du PNG',
  'share.scale.screen': 'Résolution de l’écran',
  'share.scale.2': '2×',
  'share.scale.3': '3×',
  'share.downloadPng': 'Télécharger le PNG',
  'share.downloadSvg': 'Télécharger le SVG',
  'share.svgDetails': 'avec les axes, les noms des points et les poignées des tangentes',
  'share.codeTitle': 'La même courbe en code',
  'share.libraryLabel': 'Bibliothèque',
  'share.copyCode': 'Copier le code',
  'share.downloadCode': 'Télécharger le code',
  'share.staleNote': 'L’état actuel ne peut pas être calculé : les exports montrent la dernière courbe valide.',
  'share.noCurveNote': 'Ces points ne forment pas encore de courbe : les exports n’ont aucune courbe à montrer.',
  'share.copyFallback': 'La copie n’est pas autorisée ici : sélectionnez le texte ci-dessous et copiez-le vous-même.',
  'share.copied': 'Copié : {what}.',
  'share.copied.link': 'le lien',
  'share.copied.iframe': 'le code de l’iframe',
  'share.copied.element': 'le code de <spline-lab>',
  'share.copied.code': 'le code',
  'share.copied.slopes': 'le tableau des points, nœuds et pentes',
  'share.copied.coefficients': 'le tableau des coefficients a0..a3',
  'share.copied.bezier': 'les points de contrôle de Bézier',
  'share.copied.bsplineKnots': 'le vecteur nodal de la B-spline',
  'share.copied.bsplineControl': 'les points de contrôle et les poids de la B-spline',
  'share.copied.bsplineBezier': 'les morceaux de Bézier de la B-spline',
  'share.copied.bsplineSpans': 'les a0..a3 des morceaux de la B-spline',
  'share.copied.system': 'le tableau de la matrice et des seconds membres',
  'share.noCanvas': 'Il n’y a pas de zone de tracé à exporter.',
  'share.pngFailed': 'La zone de tracé n’a pas pu être exportée.',

  // views/export/snippets.ts: where the code's curve differs (the code's comments stay English)
  'snippets.bspline.same':
    'La même courbe : la BSpline de SciPy avec le même vecteur nodal, les mêmes points de contrôle et le même degré.',
  'snippets.bspline.rational':
    'La même courbe : SciPy n’a pas de B-spline rationnelle, le code divise donc la BSpline des points homogènes (w x, w y) par la BSpline des poids.',
  'snippets.bspline.interpolate':
    'Par les points, make_interp_spline avec les mêmes nœuds et la même condition aux extrémités donne la même B-spline : c’est la {spline}.',
  'snippets.scipy.same': 'La même courbe : SciPy résout le même système C2 sur les mêmes nœuds avec la même condition aux bords.',
  'snippets.scipy.cardinal':
    'La même courbe, mais SciPy n’a pas de méthode cardinale : les pentes sont les nombres de Spline Lab, et déplacer un point en Python ne les met pas à jour.',
  'snippets.scipy.finiteDifference':
    'La même courbe, mais SciPy n’a pas de méthode des différences finies : les pentes sont les nombres de Spline Lab, et déplacer un point en Python ne les met pas à jour.',
  'snippets.scipy.monotone': 'La même courbe : PchipInterpolator de SciPy sur les mêmes x (les nœuds) et les mêmes points.',
  'snippets.scipy.akima':
    'La même courbe : Akima1DInterpolator de SciPy (sa méthode par défaut, « akima ») sur les mêmes x (les nœuds) et les mêmes points.',
  'snippets.scipy.kochanek-bartels':
    'La même courbe, mais SciPy n’a pas de méthode de Kochanek–Bartels : PPoly contient les cubiques calculées par Spline Lab, donc déplacer un point en Python ne les met pas à jour.',
  'snippets.d3.ends':
    'Aux deux extrémités, d3 place la poignée de Bézier sur le point extrême (une pente nulle) là où Spline Lab prend la pente décentrée : le premier et le dernier intervalle diffèrent.',
  'snippets.d3.noPeriodic':
    'd3 n’a pas de spline périodique : curveNatural sur les points avec P_0 répété ferme la forme, avec des bords naturels (un angle) en P_0 au lieu de la condition périodique.',
  'snippets.d3.onlyNatural':
    'd3 ne connaît que la condition aux bords naturelle, pas celle de la {spline} : la courbe diffère, surtout près des extrémités.',
  'snippets.d3.naturalUniformOnly': 'curveNatural de d3 est uniforme seulement (u_i = i) : avec des {knots}, la courbe diffère.',
  'snippets.d3.sameNatural': 'La même courbe : curveNatural de d3 est la spline naturelle uniforme.',
  'snippets.d3.sameTension': 'La tension de d3 est le même c : à l’intérieur, ses tangentes sont (1 - c)(P_{i+1} - P_{i-1})/2 comme ici.',
  'snippets.d3.sameSteps':
    'Les mêmes pas entre nœuds {steps} et les mêmes tangentes à l’intérieur ; gardez la même échelle en x et en y, car les nœuds dépendent des distances.',
  'snippets.d3.noCardinal':
    'd3 n’a pas de courbe cardinale avec des {knots} : curveCardinal est la courbe uniforme, la courbe diffère donc là où les intervalles n’ont pas la même longueur.',
  'snippets.d3.noCardinalTension':
    'd3 n’a pas de courbe cardinale avec tension et des {knots} : curveCardinal est la courbe uniforme, la courbe diffère donc là où les intervalles n’ont pas la même longueur.',
  'snippets.d3.uniformFiniteDifference':
    'Avec des nœuds uniformes, la pente des différences finies (v_{i-1} + v_i)/2 = (P_{i+1} - P_{i-1})/2 est la tangente de Catmull-Rom : curveCardinal.tension(0) de d3 est la même courbe à l’intérieur.',
  'snippets.d3.noFiniteDifference':
    'd3 n’a pas de courbe des différences finies : curveCatmullRom prend les mêmes {knots} mais pondère les pentes des deux sécantes par l’intervalle opposé, là où les différences finies en prennent la moyenne simple.',
  'snippets.d3.noCustom':
    'd3 n’a ni courbe des différences finies ni nœuds personnalisés : curveCardinal.tension(0) est la courbe de Catmull-Rom uniforme, qui diffère là où les intervalles n’ont pas la même longueur.',
  'snippets.d3.monotone':
    'curveMonotoneX de d3 est monotone aussi, mais prend ses pentes de la méthode de Steffen plutôt que de celle de Fritsch–Carlson, et ses extrémités diffèrent : les courbes sont proches, pas identiques.',
  'snippets.d3.akima':
    'd3 n’a pas de courbe d’Akima ; curveMonotoneX est la plus proche qui ne dépasse pas, et diffère là où les données s’infléchissent.',
  'snippets.d3.kochanek-bartels':
    'd3 n’a pas de courbe de Kochanek–Bartels : curveCardinal avec la même tension est celle de continuité et de biais nuls sur des nœuds uniformes, donc la courbe diffère.',
  'snippets.d3.cardinalShaped':
    'Continuité et biais nuls sur des nœuds uniformes : c’est la spline cardinale, et curveCardinal de d3 avec la même tension donne la même courbe à l’intérieur.',

  // views/stepper/steps.ts: the stages of the pipeline (the course notes' names)
  'stepper.stage.1': 'Instancier la courbe',
  'stepper.stage.2': 'Placer les points de contrôle et u',
  'stepper.stage.3': 'Calculer les pentes',
  'stepper.stage.4': 'Tracer par interpolation',

  // views/stepper/stage-setup.ts: stages 1 and 2
  'stepper.method.finiteDifference':
    'Différences finies : chaque pente {slope} est la moyenne simple des pentes des deux sécantes voisines de son nœud, décentrée aux deux extrémités.',
  'stepper.method.finiteDifferenceClosed':
    'Différences finies : chaque pente {slope} est la moyenne simple des pentes des deux sécantes voisines de son nœud (les indices font le tour de la courbe fermée).',
  'stepper.method.cardinal': 'Spline cardinale de tension {tension} : les pentes valent {scale} fois la tangente de Catmull-Rom.',
  'stepper.method.cardinalExtremes': '{catmullRom} donne la spline de Catmull-Rom, {zigzag} des pentes nulles : la ligne brisée.',
  'stepper.method.periodic':
    'Spline C² périodique : {second} est continue en chaque nœud, y compris là où la courbe se referme ; la condition aux bords ne s’applique pas. Les pentes sont données par un seul système tridiagonal cyclique.',
  'stepper.method.natural':
    'Spline naturelle : {second} est continue en chaque nœud intérieur (C²) et nulle aux deux extrémités. Les pentes sont données par un seul système tridiagonal.',
  'stepper.method.clamped':
    'Spline à pentes imposées : C² en chaque nœud intérieur, avec les deux pentes aux extrémités données. Les pentes sont données par un seul système tridiagonal.',
  'stepper.method.parabola':
    'Spline sans nœud à 3 points : {knot} est le seul nœud intérieur, et {third} continue en ce nœud fait des deux intervalles une seule cubique passant par les trois points : la parabole d’interpolation (MATH.md).',
  'stepper.method.parabolaRows':
    'Les lignes 0 et 2 sont donc celles de la parabole : {first} et {last} (sa pente est affine en {u}, donc sur chaque intervalle la moyenne des pentes aux extrémités est la pente de la sécante) ; la ligne 1 est la ligne C². Les pentes sont données par ce système tridiagonal.',
  'stepper.method.notAKnot':
    'Spline sans nœud (not-a-knot) : C² en chaque nœud intérieur, et {third} continue en {first} et en {last} (le premier et le dernier nœud intérieur ne sont pas de vrais raccords). Les pentes sont données par un seul système tridiagonal.',
  'stepper.method.functionMode':
    'Mode fonction : les points vont de gauche à droite et leurs x sont les nœuds, u_i = x_i, donc la courbe est le graphe de y(x).',
  'stepper.method.kochanekBartels':
    'Spline de Kochanek–Bartels de tension {tension}, de continuité {continuity} et de biais {bias} (un nœud peut avoir ses propres valeurs, dans le tableau des points).',
  'stepper.method.kochanekBartelsSlopes':
    'Chaque nœud a deux pentes : m⁻ termine l’intervalle qui le précède et m⁺ commence celui qui le suit ; elles sont égales sauf si c ≠ 0, ce qui met un angle dans la courbe.',
  'stepper.method.kochanekBartelsCases':
    'Avec c = b = 0 c’est la spline cardinale de tension t ; avec t = c = b = 0 la spline de Catmull-Rom.',
  'stepper.method.monotone': 'Cubique monotone (PCHIP, Fritsch–Carlson) : la courbe est la fonction y(x) et ne dépasse jamais les données.',
  'stepper.method.monotoneSlopes':
    'Là où les données tournent (deux sécantes de signes contraires, ou une plate) la pente est nulle ; sinon c’est une moyenne harmonique pondérée des deux sécantes.',
  'stepper.method.akima':
    'Spline d’Akima : la courbe est la fonction y(x) ; chaque pente vient des quatre pentes de sécantes les plus proches, pondérées par leur variation de chaque côté.',
  'stepper.method.akimaLines':
    'Trois points alignés gardent la pente de leur droite, donc une suite de données alignées reste droite à côté d’un coude.',
  'stepper.intervals': 'intervalles',
  'stepper.givenEndSlopes': 'Les pentes imposées aux extrémités :',
  'stepper.closedShape': 'Une courbe fermée passant par n = {n} points : {closing}, elle a donc {intervals} intervalles.',
  'stepper.openShape': 'Une courbe ouverte passant par n = {n} points, elle a donc {intervals} intervalles.',
  'stepper.methodTitle': 'La méthode et ses paramètres',
  'stepper.cubicPerInterval':
    'Sur chaque intervalle, la courbe est une cubique du paramètre local {ubar} : quatre coefficients par coordonnée, fixés par les deux extrémités et les deux pentes aux extrémités.',
  'stepper.knotsGivenIncreasing': 'donnés (strictement croissants)',
  'stepper.knots.uniform': 'Nœuds uniformes : chaque intervalle a la même longueur 1 en u, quelle que soit la distance entre ses points.',
  'stepper.knots.chordal': 'Nœuds chordaux : chaque intervalle est aussi long que la corde entre ses points.',
  'stepper.knots.centripetal':
    'Nœuds centripètes : chaque intervalle a pour longueur la racine carrée (en général la puissance α) de sa corde.',
  'stepper.knots.custom': 'Nœuds personnalisés : les valeurs tapées ou déplacées sur l’axe des nœuds.',
  'stepper.dependsOnParametrization': 'Le résultat dépend de la paramétrisation !',
  'stepper.morePoints': '({count} de plus)',
  'stepper.pointsFill':
    'Les {n} points de contrôle remplissent val (les notes du cours), les nœuds {knots} remplissent pos, en partant de {first}.',
  'stepper.closedKnot': 'La courbe est fermée : un nœud de plus, {knot}, termine l’intervalle qui va de {last} à {first}.',
  'stepper.pointsTitle': 'Points et paramétrisation',
  'stepper.knotGiven': 'donné',
  'stepper.closingInterval': 'Cet intervalle ferme la courbe : il va de {from} à {to}.',
  'stepper.knotTitle': 'Nœud {knot} et {span}',
  'stepper.intervalJoins': 'L’intervalle {interval} relie {from} et {to} : sa longueur en u est {span}.',

  // views/stepper/slopes-local.ts: stage 3 of the local methods
  'stepper.local.title': 'Pente au nœud {knot}',
  'stepper.local.innerAverage':
    'Un nœud intérieur : la moyenne simple des pentes des sécantes {before} et {after} de part et d’autre (même formule pour y).',
  'stepper.local.firstOneSided': 'Le premier nœud n’a qu’un voisin : la différence décentrée, la pente de la sécante {secant}.',
  'stepper.local.lastOneSided': 'Le dernier nœud n’a qu’un voisin : la différence décentrée, la pente de la sécante {secant}.',
  'stepper.local.innerWeighted':
    'Un nœud intérieur : les pentes des sécantes de part et d’autre, chacune pondérée par la longueur de l’intervalle opposé, puis multipliées par {scale}.',
  'stepper.local.uniformNotes': 'Avec des nœuds uniformes (tous les {unit}), c’est le {formula} des notes du cours.',
  'stepper.local.firstScaled': 'Le premier nœud : {scale} fois la pente de l’unique sécante voisine.',
  'stepper.local.lastScaled': 'Le dernier nœud : {scale} fois la pente de l’unique sécante voisine.',

  // views/stepper/slopes-thomas.ts: the Thomas algorithm, row by row
  'stepper.thomas.forwardFirst':
    'La descente (élimination) commence à la première ligne de {matrix} : on la divise par son pivot {pivot} pour que son coefficient diagonal devienne 1.',
  'stepper.thomas.forward':
    'Descente, ligne {row} : on retranche {lower} fois la ligne du dessus (déjà divisée par son pivot) pour annuler le coefficient sous-diagonal, puis on divise par le nouveau pivot {pivot}.',
  'stepper.thomas.forwardLast': 'La dernière ligne n’a pas de coefficient à droite de la diagonale dans la bande, donc {upper}.',
  'stepper.thomas.forwardTitle': 'Descente, ligne {row}',
  'stepper.thomas.backFirst': 'La remontée commence par le bas : après l’élimination, la dernière ligne s’écrit {row}.',
  'stepper.thomas.back': 'Remontée, ligne {index} : la ligne s’écrit maintenant {row}, et {known} est connu grâce à la ligne du dessous.',
  'stepper.thomas.backDone': 'C’était la dernière inconnue : toutes les pentes {slopes} sont connues, en {cost} opérations et en mémoire.',
  'stepper.thomas.backCyclic': 'Pour la courbe fermée, on résout ainsi {system} ; les coins sont réintroduits dans les dernières étapes.',
  'stepper.thomas.backTitle': 'Remontée, ligne {row}',

  // views/stepper/slopes-sherman-morrison.ts: the closed curve's corners
  'stepper.cyclic.setupTitle': 'Sherman-Morrison : retirer les coins',
  'stepper.cyclic.setup':
    'La matrice d’une courbe fermée a deux coefficients dans les coins, {lower} et {upper} : elle n’est donc pas tridiagonale. On l’écrit comme une matrice tridiagonale {tridiagonal} plus un terme de rang un, {split}, on résout deux systèmes tridiagonaux par l’algorithme de Thomas, et on combine les résultats.',
  'stepper.cyclic.without':
    '{tridiagonal} est {matrix} sans ses coins et avec deux coefficients diagonaux modifiés, de sorte que {sum} redonne {matrix} :',
  'stepper.cyclic.vectorTitle': 'Sherman-Morrison : résoudre A′z = u',
  'stepper.cyclic.vector':
    'La même élimination (les pivots {pivots} et les {uppers} ne changent pas) appliquée au second membre {rhs} donne {z} :',
  'stepper.cyclic.factorTitle': 'Sherman-Morrison : le facteur de correction',
  'stepper.cyclic.factor': 'Quelle part de {z} retrancher de {solution} pour que les coefficients des coins soient eux aussi respectés :',
  'stepper.cyclic.correctedTitle': 'Pente corrigée au nœud {knot}',
  'stepper.cyclic.corrected': 'La pente de la courbe fermée en {point} : {solution} moins {factor} fois {z}.',

  // views/stepper/slopes-rows.ts: the rows of the C² system, each from its condition
  'stepper.rows.coefficients': 'Les coefficients de la ligne :',
  'stepper.rows.secants': 'Les pentes des sécantes qu’elle utilise :',
  'stepper.rows.rhs': 'Son second membre, pour x et pour y :',
  'stepper.rows.assembled': 'La ligne {row} du système, telle qu’elle entre dans le panneau de la matrice :',
  'stepper.rows.interior':
    'La ligne {row} exprime que la courbe se courbe continûment en {point} : la dérivée seconde à la fin de l’intervalle {before} est égale à celle du début de l’intervalle {after}. On remplace par les coefficients de Hermite et on multiplie par {factor} :',
  'stepper.rows.cornerTop':
    'La courbe est fermée : l’intervalle avant {first} est l’intervalle {interval}, et {lower} multiplie {unknown}, le coefficient du coin en haut à droite de la matrice.',
  'stepper.rows.cornerBottom':
    'La courbe est fermée : {unknown} est {first}, et {upper} est le coefficient du coin en bas à gauche de la matrice.',
  'stepper.rows.interiorTitle': 'Ligne {row} : C² au nœud {knot}',
  'stepper.rows.naturalTitle': 'Ligne {row} : bord naturel, x″ = 0 au nœud {row}',
  'stepper.rows.natural':
    'La condition aux bords naturelle : pas de courbure en {point}, donc {condition}. Avec les coefficients de Hermite, et en multipliant par {factor}, elle devient :',
  'stepper.rows.clampedTitle': 'Ligne {row} : pente imposée, la pente au nœud {row} est donnée',
  'stepper.rows.clamped':
    'Une pente imposée au bord : la pente en {point} n’est pas calculée mais donnée, {given}. La ligne est simplement {row}.',
  'stepper.rows.notAKnotTitle': 'Ligne {row} : condition sans nœud au nœud {knot}',
  'stepper.rows.notAKnot':
    'Sans nœud : la dérivée troisième est continue en {knot}, les intervalles {first} et {second} forment donc une seule cubique. Éliminer {eliminated} à l’aide de la ligne C² {row} garde le système tridiagonal (cette ligne n’est pas à diagonale dominante) :',
  'stepper.rows.parabolaTitle': 'Ligne {row} : sans nœud à 3 points (la parabole)',
  'stepper.rows.parabola':
    'Avec 3 points, les deux conditions sans nœud demandent une seule cubique passant par tous : la parabole d’interpolation. Sa pente est affine en {u}, donc sur l’intervalle {interval} la moyenne des deux pentes aux extrémités est la pente de la sécante :',

  // views/stepper/stage-draw.ts: stage 4, drawing by interpolation
  'stepper.draw.coefficientsTitle': 'Intervalle {interval}, de {from} à {to} : les coefficients',
  'stepper.draw.coefficients':
    'Sur l’intervalle {interval}, la cubique passe par {from} en {start} et par {to} en {end}, avec les pentes {slopeFrom} et {slopeTo}. Ce sont des pentes en {u}, et {u} avance de {step} quand {ubar} va de 0 à 1 : elles interviennent donc multipliées par {span} :',
  'stepper.draw.pointTitle': 'Intervalle {interval}, de {from} à {to} : le point en ū',
  'stepper.draw.point':
    'Déplacez {ubar} avec le curseur : le point suit dans la zone de tracé. Chaque fonction de base de Hermite pondère l’une des quatre données de l’intervalle : les deux points et les deux pentes multipliées par {span}. En {start}, seul {from} compte ; en {end}, seul {to}.',
  'stepper.draw.samePoint': 'Le même point à partir des coefficients de l’étape précédente :',
  'stepper.draw.sameByBezier':
    'Et à partir des points de Bézier {points} de l’intervalle (le panneau « Les formes d’une cubique » les donne, et trace la construction de De Casteljau de ce point) :',

  // views/stepper/stepper-panel.ts: the stepper
  'stepper.title': 'La dérivation pas à pas',
  'stepper.stagesLabel': 'Étapes du calcul',
  'stepper.previous': '← Précédent',
  'stepper.next': 'Suivant →',
  'stepper.ubarLabel': 'ū, le paramètre local du point évalué',
  'stepper.basisPlotLabel': 'Les fonctions de base de Hermite h00, h10, h01 et h11 sur [0, 1], avec leurs valeurs en ū',
  'stepper.articleLabel': 'L’étape en cours (← et → passent d’une étape à l’autre)',
  'stepper.mathFailed': 'Les formules n’ont pas pu être chargées ({reason}). Rechargez la page pour réessayer.',
  'stepper.position': 'Étape {stage} sur {stages} · {index} / {count}',
  'stepper.heading': '{stage} · {stageTitle} : {title}',
  'stepper.weighs': 'pondère',
  'stepper.kochanekBartels.title': 'Pentes au nœud {knot}',
  'stepper.kochanekBartels.inner':
    'Un nœud intérieur : les deux pentes des sécantes, pondérées par l’intervalle opposé comme pour la spline cardinale, chacune multipliée par son propre facteur de tension, de continuité et de biais.',
  'stepper.kochanekBartels.innerOwn':
    'Un nœud intérieur : les deux pentes des sécantes, pondérées par l’intervalle opposé comme pour la spline cardinale, chacune multipliée par son propre facteur de tension, de continuité et de biais (ce nœud a ses propres valeurs).',
  'stepper.kochanekBartels.first':
    'Le premier nœud n’a qu’un voisin : (1 - t) fois la pente de la seule sécante à côté ; la continuité et le biais n’ont rien sur quoi agir.',
  'stepper.kochanekBartels.last':
    'Le dernier nœud n’a qu’un voisin : (1 - t) fois la pente de la seule sécante à côté ; la continuité et le biais n’ont rien sur quoi agir.',
  'stepper.kochanekBartels.corner': 'c ≠ 0, donc m⁻ et m⁺ diffèrent : la courbe a un angle en ce nœud.',
  'stepper.monotone.turn':
    'Les pentes des sécantes de part et d’autre sont de signes contraires ou l’une est nulle : les données tournent ici, donc la pente est nulle et la courbe ne dépasse pas.',
  'stepper.monotone.mean':
    'Les pentes des sécantes de part et d’autre ont le même signe : leur moyenne harmonique pondérée, jamais plus grande que trois fois la plus petite.',
  'stepper.monotone.first':
    'Le premier nœud : l’estimation à trois points à partir des deux sécantes les plus proches, mise à 0 si elle a le mauvais signe, et limitée à 3 fois la sécante d’extrémité là où les données tournent.',
  'stepper.monotone.last':
    'Le dernier nœud : l’estimation à trois points à partir des deux sécantes les plus proches, mise à 0 si elle a le mauvais signe, et limitée à 3 fois la sécante d’extrémité là où les données tournent.',
  'stepper.akima.knot':
    'Les poids mesurent la variation des pentes des sécantes plus loin de chaque côté : une pente se rapproche de la sécante du côté où les données sont plus droites.',
  'stepper.akima.flat':
    'Les pentes des sécantes ne varient ni d’un côté ni de l’autre, donc les deux poids sont nuls : la pente est alors la moyenne des deux sécantes extérieures (comme le fait SciPy).',
  'stepper.akima.ends': 'Au-delà des extrémités les pentes des sécantes se prolongent en ligne droite : v₋₁ = 2v₀ - v₁, et ainsi de suite.',

  // core/exercise.ts: the exercises the core grades
  'exercise.unknownKind': 'Le type d’exercice doit être l’un de {known}.',
  'exercise.badSeed': 'La graine doit être un nombre entier de 0 à {max}.',
  'exercise.right': 'Juste.',
  'exercise.notRight': 'Pas encore juste.',
  'exercise.offOne': 'Pas encore juste : {wrong} est faux.',
  'exercise.offMany': 'Pas encore juste : {wrong} sont faux.',
  'exercise.oneNumber': 'Cette réponse est un seul nombre ; il y en a {got}.',
  'exercise.rowNumbers': 'Cette réponse demande {count} nombres ({names}) ; il y en a {got}.',
  'exercise.list.next': '{first}, {next}',
  'exercise.list.last': '{first} et {next}',
  'exercise.yourAnswer': 'Votre réponse',
  'exercise.number': 'Le nombre {index}',
  'exercise.notFinite': '{label} n’est pas un nombre fini.',
  'exercise.empty': '{label} est vide : tapez un nombre.',
  'exercise.notANumber': '{label}, {text}, n’est pas un nombre : écrivez-le comme 2,5, -0,75 ou 1,2e3.',
  'exercise.tooLarge': '{label}, {text} : ce nombre est trop grand pour être représenté.',
  'exercise.tooSmall': '{label}, {text} : ce nombre est trop petit pour être distingué de 0, écrivez 0.',
  'exercise.formula.coefficient':
    'a0 = x_i, a1 = m_i h_i, a2 = 3(x_{i+1} - x_i) - 2 m_i h_i - m_{i+1} h_i, a3 = 2(x_i - x_{i+1}) + m_i h_i + m_{i+1} h_i, avec h_i = u_{i+1} - u_i.',
  'exercise.formula.cardinalSlope':
    'm_i = (1 - c)(h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i) avec v_i = (x_{i+1} - x_i)/h_i ; aux extrémités d’une courbe ouverte, (1 - c) v_0 et (1 - c) v_{n-2}.',
  'exercise.formula.finiteDifferenceSlope':
    'm_i = (v_{i-1} + v_i)/2 avec v_i = (x_{i+1} - x_i)/h_i ; aux extrémités d’une courbe ouverte, m_0 = v_0 et m_{n-1} = v_{n-2}.',
  'exercise.formula.knot': 'u_0 = 0 et u_{i+1} = u_i + |P_{i+1} - P_i| (chordale), ou + |P_{i+1} - P_i|^α (centripète).',
  'exercise.formula.systemRow':
    'Ligne i : h_i x′_{i-1} + (2h_i + 2h_{i-1}) x′_i + h_{i-1} x′_{i+1} = 3(h_i v_{i-1} + h_{i-1} v_i) ; les lignes 0 et n-1 suivent la condition aux bords.',
  'exercise.formula.pivot': 'w_i = b_i - a_i c′_{i-1}.',
  'exercise.formula.upperPrime': 'c′_i = c_i / w_i, avec w_i = b_i - a_i c′_{i-1}.',
  'exercise.formula.rhsPrime': 'd′_i = (d_i - a_i d′_{i-1}) / w_i, avec w_i = b_i - a_i c′_{i-1}.',
  'exercise.formula.solution': 'x′_i = d′_i - c′_i x′_{i+1} (et x′_{n-1} = d′_{n-1}).',

  // The slips the core recognises (crates/spline-exercises/src/exercise.rs): the English is the core's
  'exercise.slip.swapped-a2-a3': 'C’est la valeur de l’autre coefficient, a2 ou a3 : les deux sont inversés.',
  'exercise.slipHint.swapped-a2-a3': 'a2 = 3(x_{i+1} - x_i) - 2 m_i h_i - m_{i+1} h_i et a3 = 2(x_i - x_{i+1}) + m_i h_i + m_{i+1} h_i.',
  'exercise.slip.difference-reversed':
    'La différence des deux points est prise dans le mauvais sens : x_i - x_{i+1} là où la formule a x_{i+1} - x_i, ou l’inverse.',
  'exercise.slipHint.difference-reversed':
    'a2 commence par 3(x_{i+1} - x_i) et a3 par 2(x_i - x_{i+1}) : le point suivant d’abord dans a2, celui-ci d’abord dans a3.',
  'exercise.slip.knot-gaps-left-out':
    'C’est ce que donne la formule uniforme : les écarts entre nœuds h_i ont été oubliés, mais ces nœuds ne sont pas uniformes.',
  'exercise.slipHint.knot-gaps-left-out': 'Remettez h_i = u_{i+1} - u_i dans la formule partout où le cas uniforme a un 1.',
  'exercise.slip.swapped-a2-a3-sign-flipped':
    'C’est l’autre coefficient, a2 ou a3, avec le signe inversé : les deux sont intervertis, et un signe aussi.',
  'exercise.slipHint.swapped-a2-a3-sign-flipped':
    'a2 = 3(x_{i+1} - x_i) - 2 m_i h_i - m_{i+1} h_i et a3 = 2(x_i - x_{i+1}) + m_i h_i + m_{i+1} h_i.',
  'exercise.slip.tension-factor-left-out': 'C’est la pente de Catmull-Rom : le facteur (1 - c) de la tension est oublié.',
  'exercise.slipHint.tension-factor-left-out': 'La pente cardinale vaut (1 - c) fois la pente de Catmull-Rom.',
  'exercise.slip.plain-average':
    'C’est la moyenne simple des pentes des deux sécantes ; la pente cardinale pondère chacune par l’intervalle opposé.',
  'exercise.slipHint.plain-average':
    'm_i = (1 - c)(h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i) : v_{i-1} est pondérée par h_i, v_i par h_{i-1}.',
  'exercise.slip.same-interval-average':
    'Ceci pondère chaque pente de sécante par son propre intervalle, (x_{i+1} - x_{i-1})/(u_{i+1} - u_{i-1}) ; sur ces nœuds les intervalles des deux côtés diffèrent, c’est donc une autre moyenne.',
  'exercise.slipHint.same-interval-average':
    'm_i = (1 - c)(h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i) : v_{i-1} est pondérée par h_i, v_i par h_{i-1}.',
  'exercise.slip.opposite-interval-average':
    'Ceci pondère chaque pente de sécante par l’intervalle opposé, comme Catmull-Rom ; les différences finies prennent la moyenne simple.',
  'exercise.slipHint.opposite-interval-average':
    'm_i = (v_{i-1} + v_i)/2, la moyenne simple des pentes des deux sécantes v_i = (x_{i+1} - x_i)/h_i.',
  'exercise.slip.finite-difference-slope':
    'C’est la pente des différences finies (la moyenne simple, à pleine longueur) ; la pente cardinale pondère chaque sécante par l’intervalle opposé et multiplie par (1 - c).',
  'exercise.slipHint.finite-difference-slope':
    'm_i = (1 - c)(h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i) : v_{i-1} est pondérée par h_i, v_i par h_{i-1}.',
  'exercise.slip.average-not-divided':
    'La somme des deux pentes de sécantes pondérées n’est pas divisée : il manque son dénominateur à la moyenne.',
  'exercise.slipHint.average-not-divided':
    'Divisez par 2 pour la moyenne simple (v_{i-1} + v_i)/2, ou par h_{i-1} + h_i pour la moyenne pondérée.',
  'exercise.slip.uniform-knots':
    'Ce sont des nœuds uniformes (u_i = i) ; les nœuds de cette courbe cumulent les distances entre les points.',
  'exercise.slipHint.uniform-knots': 'u_0 = 0 et u_{i+1} = u_i + |P_{i+1} - P_i| (chordale), ou sa puissance α (centripète).',
  'exercise.slip.chordal-for-centripetal': 'C’est la somme chordale des distances ; des nœuds centripètes cumulent leurs racines carrées.',
  'exercise.slipHint.chordal-for-centripetal': 'u_{i+1} = u_i + |P_{i+1} - P_i|^α avec α = 1/2 : la racine carrée de chaque distance.',
  'exercise.slip.centripetal-for-chordal':
    'Ceci cumule les racines carrées des distances, comme des nœuds centripètes ; des nœuds cordaux cumulent les distances elles-mêmes.',
  'exercise.slipHint.centripetal-for-chordal': 'u_{i+1} = u_i + |P_{i+1} - P_i| : les distances elles-mêmes.',
  'exercise.slip.distance-not-rooted': 'Ceci cumule des distances au carré : la racine carrée de Δx² + Δy² est oubliée.',
  'exercise.slipHint.distance-not-rooted': '|P_{i+1} - P_i| = √(Δx² + Δy²).',
  'exercise.slip.step-not-summed': 'C’est le dernier pas seul : u_i est u_{i-1} plus ce pas, la somme de tous les pas depuis P_0.',
  'exercise.slipHint.step-not-summed': 'u_0 = 0 et u_{i+1} = u_i + |P_{i+1} - P_i| (chordale), ou sa puissance α (centripète).',
  'exercise.slip.natural-end-row': 'C’est la ligne d’un bord naturel ; ce bord a une pente imposée, sa ligne fixe donc la pente.',
  'exercise.slipHint.natural-end-row': 'La ligne d’un bord à pente imposée est 1 · x′_0 = s_0 (et 1 · x′_{n-1} = s_1 à l’autre bout).',
  'exercise.slip.gaps-swapped': 'h_i et h_{i-1} sont intervertis : dans la ligne i, h_i multiplie x′_{i-1} et h_{i-1} multiplie x′_{i+1}.',
  'exercise.slipHint.gaps-swapped': 'Ligne i : h_i x′_{i-1} + (2h_i + 2h_{i-1}) x′_i + h_{i-1} x′_{i+1} = 3(h_i v_{i-1} + h_{i-1} v_i).',
  'exercise.slip.lower-upper-swapped': 'Les coefficients à gauche et à droite de la diagonale sont intervertis.',
  'exercise.slipHint.lower-upper-swapped':
    'Ligne i : h_i x′_{i-1} + (2h_i + 2h_{i-1}) x′_i + h_{i-1} x′_{i+1} = 3(h_i v_{i-1} + h_{i-1} v_i).',
  'exercise.slip.factor-three-left-out': 'Il manque à d_i son facteur 3.',
  'exercise.slipHint.factor-three-left-out':
    'Ligne i : h_i x′_{i-1} + (2h_i + 2h_{i-1}) x′_i + h_{i-1} x′_{i+1} = 3(h_i v_{i-1} + h_{i-1} v_i).',
  'exercise.slip.gaps-swapped-sign-flipped': 'h_i et h_{i-1} sont intervertis, et le signe de d_i est inversé.',
  'exercise.slipHint.gaps-swapped-sign-flipped':
    'Ligne i : h_i x′_{i-1} + (2h_i + 2h_{i-1}) x′_i + h_{i-1} x′_{i+1} = 3(h_i v_{i-1} + h_{i-1} v_i).',
  'exercise.slip.diagonal-instead-of-pivot': 'Ceci divise par le coefficient diagonal b_i ; la descente divise par le pivot w_i.',
  'exercise.slipHint.diagonal-instead-of-pivot':
    'D’abord w_i = b_i - a_i c′_{i-1}, puis c′_i = c_i / w_i et d′_i = (d_i - a_i d′_{i-1}) / w_i.',
  'exercise.slip.division-left-out': 'Ceci n’est pas divisé par le pivot w_i.',
  'exercise.slipHint.division-left-out': 'D’abord w_i = b_i - a_i c′_{i-1}, puis c′_i = c_i / w_i et d′_i = (d_i - a_i d′_{i-1}) / w_i.',
  'exercise.slip.sign-flipped': 'Un signe est inversé : la valeur est juste au signe près, ou un moins est devenu un plus.',
  'exercise.slipHint.sign-flipped':
    'Vérifiez l’ordre de chaque différence (x_{i+1} - x_i, et non x_i - x_{i+1}) et chaque signe moins de la formule.',
  'exercise.slip.off-by-one': 'C’est la valeur de l’intervalle, du nœud ou de la ligne d’à côté : vérifiez l’indice.',
  'exercise.slipHint.off-by-one': 'L’intervalle i va de P_i à P_{i+1} ; la ligne i est l’équation au nœud u_i ; on compte à partir de 0.',
  'exercise.badTarget': 'La cible doit être un nombre entier de 0 à {max} : un intervalle, un nœud ou une ligne, compté à partir de 0.',
  // Kinds 5 and 6 (crates/spline-exercises/src/which_curve.rs, make_it_so.rs; core/curve-exercise.ts)
  'exercise.noChoice': 'Choisissez d’abord l’une des propositions.',
  'exercise.notThisCurve': 'Ce réglage donne une autre courbe.',
  'exercise.hint.compareCurves':
    'Comparez la courbe avec chaque proposition là où elles diffèrent le plus : près des bords, autour des intervalles courts, et dans la façon dont elle se courbe aux points.',
  'exercise.slip.ends-confused':
    'Naturelle et sans nœud (not-a-knot) diffèrent surtout près des bords : un bord naturel a x″ = 0, la courbe y arrive en ligne droite ; la condition sans nœud fait des deux premiers morceaux (et des deux derniers) une seule cubique.',
  'exercise.slipHint.ends-confused':
    'Regardez le premier et le dernier intervalle : la courbe se redresse-t-elle en arrivant au point du bord (naturelle), ou continue-t-elle de se courber (sans nœud) ?',
  'exercise.slip.clamped-confused':
    'Un bord encastré quitte son point selon la pente donnée s_0 et arrive selon s_1 ; naturelle et sans nœud calculent leurs pentes aux bords à partir des points.',
  'exercise.slipHint.clamped-confused':
    'Comparez la direction de la courbe en P_0 et au dernier point avec les pentes s_0 et s_1 données pour l’encastrement.',
  'exercise.slip.chordal-centripetal':
    'Les nœuds cordaux et centripètes suivent tous deux les distances entre les points ; les centripètes en prennent la racine carrée, une longue corde compte donc moins et la courbe y reste plus près des points.',
  'exercise.slipHint.chordal-centripetal':
    'Regardez là où une longue corde rencontre une courte : la cordale s’écarte davantage du côté long.',
  'exercise.slip.uniform-knots-confused':
    'Des nœuds uniformes donnent à chaque intervalle la même longueur en u, quelle que soit la distance entre ses points ; les nœuds cordaux et centripètes suivent les distances.',
  'exercise.slipHint.uniform-knots-confused':
    'Regardez un intervalle court entre deux longs : avec des nœuds uniformes, la courbe y dépasse ou y fait une boucle.',
  'exercise.slip.tension-too-low':
    'Cette courbe est plus tendue que cela : ses tangentes sont plus courtes, sa tension c est donc plus forte.',
  'exercise.slipHint.tension-too-low':
    'Les tangentes valent (1 - c) fois celles de Catmull-Rom : plus c est grand, plus la courbe reste près du polygone des points.',
  'exercise.slip.tension-too-high':
    'Cette courbe est plus lâche que cela : ses tangentes sont plus longues, sa tension c est donc plus faible.',
  'exercise.slipHint.tension-too-high':
    'Les tangentes valent (1 - c) fois celles de Catmull-Rom : plus c est petit, plus la courbe s’écarte autour des points.',
  'exercise.slip.local-versus-c2':
    'Une méthode locale (différences finies, cardinale) fait sauter x″ aux nœuds ; la famille naturelle garde x″ continue.',
  'exercise.slipHint.local-versus-c2':
    'La description donne x″ et y″ des deux côtés de chaque nœud : ceux d’une méthode locale y sautent, ceux d’une spline C² y coïncident.',
  'exercise.slip.average-versus-cardinal':
    'Les différences finies prennent la moyenne simple des pentes des deux sécantes, à pleine longueur ; la pente cardinale pondère chaque sécante par l’intervalle opposé et la raccourcit de (1 - c).',
  'exercise.slipHint.average-versus-cardinal':
    'Regardez la longueur des tangentes aux points, et la direction de la courbe là où un intervalle court rencontre un long.',
  'exercise.slip.average-versus-catmull-rom':
    'Les différences finies prennent la moyenne simple des pentes des deux sécantes ; Catmull-Rom pondère chaque sécante par l’intervalle opposé, et ces nœuds ne sont pas régulièrement espacés.',
  'exercise.slipHint.average-versus-catmull-rom':
    'Regardez la direction de la courbe là où un intervalle court rencontre un long : Catmull-Rom pondère la sécante du côté court par l’intervalle long, les différences finies prennent les deux à égalité.',
  'exercise.slip.tension-shortens-tangents':
    'Sur ces nœuds régulièrement espacés, les différences finies donnent la courbe de Catmull-Rom ; une spline cardinale avec c > 0 raccourcit chaque tangente de (1 - c).',
  'exercise.slipHint.tension-shortens-tangents':
    'Regardez la longueur des tangentes aux points : plus elles sont courtes, plus c est grand.',
  'exercise.goal.pass-through.off': 'La courbe passe à {off} de la cible {target} ; elle doit en passer à moins de {tolerance}.',
  'exercise.goal.pass-through.met': 'C’est fait : la courbe passe à {off} de la cible {target}, à moins de {tolerance}.',
  'exercise.goal.pass-through.hint':
    'La tension c multiplie chaque tangente par (1 - c) : un c plus grand rapproche la courbe du polygone des points, un plus petit la laisse s’écarter.',
  'exercise.goal.tangent-along.off':
    'La tangente en P_{{knot}} s’écarte de {off}° de la direction {direction} ; l’écart doit rester sous {tolerance}°.',
  'exercise.goal.tangent-along.met':
    'C’est fait : la tangente en P_{{knot}} s’écarte de {off}° de la direction {direction}, sous {tolerance}°.',
  'exercise.goal.tangent-along.hint':
    'Avec les différences finies sur des nœuds uniformes, m_{{knot}} = (P_{{after}} - P_{{before}})/2 : déplacez P_{{before}} ou P_{{after}}.',
  'exercise.goal.no-overshoot.off':
    'L’intervalle {interval} dépasse encore ses points de {off} en {axis} ; au plus {tolerance} est permis.',
  'exercise.goal.no-overshoot.met':
    'C’est fait : l’intervalle {interval} reste entre les {axis} de P_{{interval}} et P_{{next}}, à {tolerance} près.',
  'exercise.goal.no-overshoot.hint':
    'Une tension plus forte raccourcit les tangentes ; à c = 1 elles s’annulent, et aucun intervalle ne dépasse.',
  'exercise.goal.second-derivative-continuous.off': '{axis}″ saute encore de {off} en P_{{knot}} ; au plus {tolerance} est permis.',
  'exercise.goal.second-derivative-continuous.met': 'C’est fait : {axis}″ saute de {off} en P_{{knot}}, sous {tolerance}.',
  'exercise.goal.second-derivative-continuous.hint':
    'Avec Catmull-Rom, le saut de {axis}″ en P_{{knot}} ne change pas quand P_{{knot}} lui-même bouge (ses poids s’annulent) : déplacez P_{{before}} ou P_{{after}}.',

  // views/exercise: the exercise the student answers
  'exercise.heading': 'Exercice : {kind}',
  'exercise.kind.coefficient': 'Un coefficient de Hermite',
  'exercise.kind.slope': 'Une pente ou un nœud par sa formule',
  'exercise.kind.system-row': 'Une ligne du système',
  'exercise.kind.thomas-step': 'Une étape de l’algorithme de Thomas',
  'exercise.fixedCurve': 'La courbe reste fixe jusqu’à la fin de l’exercice, et les panneaux qui donneraient la réponse sont fermés.',
  'exercise.givenTitle': 'Données',
  'exercise.pointsCaption': 'Points',
  'exercise.check': 'Vérifier',
  'exercise.showHint': 'Afficher un indice',
  'exercise.hint': 'Indice : {hint}',
  'exercise.keyboardNote': 'Entrée pour vérifier.',
  'exercise.rowEntry.lower': 'inférieur_{{row}}',
  'exercise.rowEntry.diagonal': 'diagonale_{{row}}',
  'exercise.rowEntry.upper': 'supérieur_{{row}}',
  'exercise.rowEntry.rhs': 'd_{{row}}',
  'exercise.attemptsAllowed.one': '{allowed} essai.',
  'exercise.attemptsAllowed.other': '{allowed} essais.',
  'exercise.attempt': 'Essai {used} sur {allowed}.',
  'exercise.outOfAttempts': 'Plus d’essai ({allowed} utilisés). Le pas-à-pas ci-dessous montre l’étape résolue avec vos nombres.',
  'exercise.outOfAttemptsCurve': 'Plus d’essai ({allowed} utilisés).',
  'exercise.answered': 'Vous avez répondu {numbers}.',
  'exercise.answerSeparator': ' ; ',
  'exercise.solved': 'Terminé : tous les panneaux sont de nouveau ouverts.',
  'exercise.prompt.coefficient':
    'Donnez le coefficient a_{{power}} de la coordonnée {axis} sur l’intervalle {interval} (de P_{{interval}} à P_{{next}}) de cette {curve}.',
  'exercise.prompt.slope': 'Donnez la composante {axis} de la pente m_{{knot}} de cette {curve}, par sa formule.',
  'exercise.prompt.knot': 'Donnez le nœud u_{{index}} de cette courbe, en paramétrisation {knots} (u_{0} = 0).',
  'exercise.prompt.systemRow':
    'Remplissez la ligne {row} du système A x′ = d de cette {curve} (coordonnée {axis} pour d_{{row}}) : le coefficient à gauche de la diagonale, la diagonale, le coefficient à sa droite, et d_{{row}}.',
  'exercise.prompt.thomas': 'Donnez {quantity} de l’algorithme de Thomas, sur le système de cette {curve}.',
  'exercise.prompt.thomasAxis': 'Donnez {quantity} (coordonnée {axis}) de l’algorithme de Thomas, sur le système de cette {curve}.',
  'exercise.thomas.pivot': 'le pivot w_{{row}} de la descente',
  'exercise.thomas.upper-prime': 'c′_{{row}} de la descente',
  'exercise.thomas.rhs-prime': 'd′_{{row}} de la descente',
  'exercise.thomas.solution': 'x′_{{row}} de la remontée',
  'exercise.curve': '{shape} ({method}{tension}, {knots}{clamped})',
  'exercise.curve.open': 'courbe ouverte',
  'exercise.curve.closed': 'courbe fermée',
  'exercise.curve.periodic': 'spline C² périodique',
  'exercise.curve.tension': ', c = {tension}',
  'exercise.curve.centripetal': 'centripète (α = {alpha})',
  'exercise.curve.centripetalKnots': 'nœuds centripètes, α = {alpha}',
  'exercise.curve.endSlopes': ', pentes aux bords {start} et {end}',
  'exercise.kind.which-curve': 'Quel réglage a fait cette courbe ?',
  'exercise.kind.make-it-so': 'Faites en sorte que…',
  'exercise.fixedSettings': 'La courbe reste fixe et ses réglages restent cachés jusqu’à la fin de l’exercice.',
  'exercise.prompt.which.method': 'Cette courbe {shape} sur {knots} a été faite par l’une de ces méthodes. Laquelle ?',
  'exercise.prompt.which.end-condition': 'Cette spline C² ouverte sur {knots} a l’une de ces conditions aux bords. Laquelle ?',
  'exercise.prompt.which.tension': 'Cette spline cardinale {shape} sur {knots} a l’une de ces tensions c. Laquelle ?',
  'exercise.prompt.which.parametrization': 'Cette {method} ouverte a été faite sur l’un de ces nœuds. Lesquels ?',
  'exercise.choicesLegend': 'Votre choix',
  'exercise.choice.catmullRom': 'Catmull-Rom (cardinale, c = 0)',
  'exercise.choice.cardinal': 'Cardinale, c = {tension}',
  'exercise.choice.clamped': 'Encastrée, pentes aux bords {start} et {end}',
  'exercise.choice.tension': 'c = {tension}',
  'exercise.choice.centripetal': 'Centripètes (α = {alpha})',
  'exercise.picked': 'Vous avez choisi : {choice}.',
  'exercise.madeWith': 'La courbe a été faite avec : {choice}.',
  'exercise.sameCurve': 'Sur ces points, {choices} donnent la même courbe.',
  'exercise.compareShown': 'La zone de tracé montre votre choix à côté de la courbe (comparaison).',
  'exercise.prompt.goal.pass-through':
    'Réglez la tension c pour que la courbe passe par la cible {target} (l’anneau dans la zone de tracé), à {tolerance} près.',
  'exercise.prompt.goal.tangent-along':
    'Déplacez les points pour que la tangente en P_{{knot}} suive la direction {direction} (la ligne en tirets par P_{{knot}}), à {tolerance}° près.',
  'exercise.prompt.goal.no-overshoot':
    'Réglez la tension c pour que l’intervalle {interval} (de P_{{interval}} à P_{{next}}) ne dépasse pas : son {axis} reste entre ceux de ses deux points (la bande ombrée), à {tolerance} près.',
  'exercise.prompt.goal.second-derivative-continuous':
    'Déplacez les points pour que {axis}″ soit continue en P_{{knot}} (entouré dans la zone de tracé) : son saut y reste sous {tolerance}.',
  'exercise.editable.points':
    'Seuls les points bougent (faites-les glisser, ou sélectionnez-en un et utilisez les flèches) jusqu’à la fin ; appuyez alors sur Vérifier.',
  'exercise.editable.tension':
    'Seule la tension c change (le curseur au-dessus de la zone de tracé) jusqu’à la fin ; appuyez alors sur Vérifier.',
  'exercise.fixedPoints.tension':
    'Les points restent où ils sont : cet exercice demande de régler seulement la tension c (le curseur au-dessus de la zone de tracé).',
  'exercise.fixedPoints.other': 'Les points restent où ils sont jusqu’à la fin de l’exercice : il est corrigé sur cette courbe.',
  'exercise.fixedPointCount': 'Déplacez les points, sans en ajouter ni en supprimer : l’objectif porte sur ces points.',
  'exercise.checkCurve': 'Vérifier la courbe',
  'exercise.solution.tension': 'Une tension qui convient : c = {tension}.',
  'exercise.solution.points': 'Une façon d’y arriver : déplacer {point} en {position}.',

  // views/export/exercise-section.ts: the Share panel's Exercise section
  'shareExercise.title': 'Créer un exercice',
  'shareExercise.intro':
    'L’élève calcule un nombre d’une courbe que l’outil trace, choisit le réglage qui a fait une courbe, ou modifie une courbe jusqu’à ce qu’elle fasse ce qui est demandé ; l’outil corrige sa réponse et nomme l’erreur classique.',
  'shareExercise.kind': 'Type',
  'shareExercise.seed': 'Graine',
  'shareExercise.seedNote':
    'Une variante par élève : donnez à chaque élève une autre graine (par exemple son numéro d’élève) et chacun reçoit ses propres points, aux valeurs simples ; la même graine donne le même exercice sur toutes les machines.',
  'shareExercise.attempts': 'Essais permis',
  'shareExercise.locked': 'Verrouiller les réglages de la méthode (masqués aussi une fois l’exercice terminé)',
  'shareExercise.preview': 'On demande à l’élève : {prompt}',
  'shareExercise.copyLink': 'Copier le lien de l’exercice',
  'shareExercise.copyElement': 'Copier le <spline-lab> de l’exercice',
  'shareExercise.link': 'Lien',
  'shareExercise.element': 'Élément',
  'shareExercise.badAttempts': 'Permettez un nombre entier d’essais, de 1 à {max}.',
  'shareExercise.target': 'Cible (intervalle, nœud ou ligne, à partir de 0)',
  'shareExercise.slipsTitle': 'Les erreurs courantes qu’il reconnaît (docs/SLIPS.md en donne les formules) :',
  'shareExercise.slip': '{values} : {sentence} ({code})',
  'shareExercise.curveSlip': '{choice} : {sentence} ({code})',
  'shareExercise.noSlips': 'Aucune : sa phrase dit à quelle distance du but est la courbe.',
  'shareExercise.targetNote':
    'Laissez vide pour celle que tire la graine ; la valeur demandée (quel coefficient, quelle valeur de Thomas) reste celle de la graine.',

  // views/description: the curve's description in words and what an edit did
  'description.heading': 'Description',
  'description.treeLabel': 'La courbe, morceau par morceau : les flèches la parcourent',
  'description.keysHint':
    'Haut et Bas : élément suivant · Droite : l’ouvrir ou y entrer · Gauche : le fermer ou en sortir · Début, Fin : premier, dernier.',
  'description.noCurve': 'Pas encore de courbe : ces points n’en forment pas.',
  'description.stale': 'Les points actuels ne forment pas de courbe ; voici la description de la dernière qui en formait une.',
  'description.bspline.control':
    'Panneau des B-splines : une B-spline {rational} de degré {degree} dont les {count} points sont les points de contrôle ; vecteur nodal {kind} {knots}.',
  'description.bspline.interpolate':
    'Panneau des B-splines : la B-spline cubique qui passe par les {count} points, pris comme données, avec {controls} points de contrôle et le vecteur nodal {knots} ; c’est la {spline} des mêmes points et des mêmes nœuds.',
  'description.bspline.polynomial': 'polynomiale',
  'description.bspline.rational': 'rationnelle (NURBS)',
  'description.bspline.kind.clamped': 'ancré',
  'description.bspline.kind.uniform': 'uniforme',
  'description.bspline.kind.periodic': 'périodique',
  'description.bspline.kind.custom': 'personnalisé',
  'description.bspline.error': 'Panneau des B-splines : {reason}',
  'description.knots.uniform': 'nœuds uniformes',
  'description.knots.chordal': 'nœuds chordaux',
  'description.knots.centripetal': 'nœuds centripètes',
  'description.knots.custom': 'nœuds personnalisés',
  'description.methodWithheld': 'une courbe dont la méthode est l’exercice',
  'description.knotsWithheld': 'nœuds non montrés',
  'description.summary.one': '{^method}, {knots} : {points} points, {intervals} intervalle, {shape}.',
  'description.summary.other': '{^method}, {knots} : {points} points, {intervals} intervalles, {shape}.',
  'description.open': 'courbe ouverte',
  'description.closed': 'courbe fermée',
  'description.tension': 'Tension {tension}.',
  'description.overshootSummary': 'Dépassement sur {intervals}.',
  'description.noOvershoot': 'Aucun intervalle ne dépasse ses deux points.',
  'description.corners.one': '{count} nœud n’est que C1 : x″ ou y″ y fait un saut.',
  'description.corners.other': '{count} nœuds ne sont que C1 : x″ ou y″ y fait un saut.',
  'description.secondEvidence': 'Chaque nœud donne x″ et y″ des deux côtés.',
  'description.loops.one': 'La courbe se recoupe une fois.',
  'description.loops.other': 'La courbe se recoupe {count} fois.',
  'description.loops.more': 'La courbe se recoupe plus de {count} fois.',
  'description.cusps.one': '{count} point de rebroussement (P′ = 0).',
  'description.cusps.other': '{count} points de rebroussement (P′ = 0).',
  'description.list': '{items} et {last}',
  'description.separator': ' ; ',
  'description.treeRoot': '{^method}, {knots} : ses nœuds et ses intervalles',
  'description.intervalName': 'l’intervalle {interval}',
  'description.intervalItem': 'Intervalle {interval}, de {from} à {to} : {shape}',
  'description.knotItem': '{point} en {position}, u = {u}{joint}',
  'description.knotItemWithheld': '{point} en {position}{joint}',
  'description.curveStart': ' ; la courbe commence ici',
  'description.curveEnd': ' ; la courbe finit ici',
  'description.joint': ' ; {continuity}',
  'description.continuity.none': 'non continue',
  'description.continuity.0': 'C0 : la tangente fait un saut',
  'description.continuity.1': 'C1',
  'description.continuity.2': 'C2',
  'description.trend.rising': '{axis} croît',
  'description.trend.falling': '{axis} décroît',
  'description.trend.constant': '{axis} reste constant',
  'description.then.rising': 'croît',
  'description.then.falling': 'décroît',
  'description.then.constant': 'reste constant',
  'description.andThen': '{first}, puis {next}',
  'description.piece.rising': '{axis} croît de ū = {from} à {to}',
  'description.piece.falling': '{axis} décroît de ū = {from} à {to}',
  'description.piece.constant': '{axis} reste constant de ū = {from} à {to}',
  'description.maximum': 'maximum de {axis} : {value} en ū = {ubar}',
  'description.minimum': 'minimum de {axis} : {value} en ū = {ubar}',
  'description.inflection': 'inflexion de {axis} ({axis}″ = 0) : {axis} = {value} en ū = {ubar}',
  'description.overshoot.above': 'dépassement : {axis} atteint {value}, soit {beyond} au-dessus de ses deux points',
  'description.overshoot.below': 'dépassement : {axis} atteint {value}, soit {beyond} en dessous de ses deux points',
  'description.overshoot.both':
    'dépassement : {axis} atteint {low}, soit {below} en dessous de ses deux points, et {high}, soit {above} au-dessus',
  'description.overshootsShort': 'dépassement en {axes}',
  'description.cusp': 'point de rebroussement (P′ = 0) en ū = {ubar}, en {position}',
  'description.crossing': 'recoupe {other} en ū = {ubar}, en {position}',
  'description.crossingItself': 'se recoupe en ū = {ubar}, en {position}',
  'description.coordinates': 'x = {x} ; y = {y}',
  'description.knotValue': 'nœud u = {u}',
  'description.slope': 'pente dP/du = {slope}',
  'description.smoothJoint': 'C2 : x″ = {x} et y″ = {y} des deux côtés',
  'description.secondJump': '{axis}″ fait un saut de {jump} : {left} à gauche et {right} à droite',
  'description.secondSides': '{axis}″ = {left} à gauche et {right} à droite : un saut de {jump}',
  'description.secondAgrees': '{axis}″ = {value} des deux côtés',
  'description.moved': '{point} déplacé en {position}',
  'description.added': '{point} ajouté en {position}',
  'description.removed.one': 'un point supprimé, il en reste {left}',
  'description.removed.other': '{removed} points supprimés, il en reste {left}',
  'description.reshaped': 'la courbe a changé',
  'description.nowMethod': 'désormais {method}, {knots}',
  'description.nowTension': 'tension désormais {tension}',
  'description.nowClosed': 'la courbe est désormais fermée',
  'description.nowOpen': 'la courbe est désormais ouverte',
  'description.nowOvershoots.one': '{intervals} dépasse désormais',
  'description.nowOvershoots.other': '{intervals} dépassent désormais',
  'description.noLongerOvershoots.one': '{intervals} ne dépasse plus',
  'description.noLongerOvershoots.other': '{intervals} ne dépassent plus',
  'description.nowCrosses': 'la courbe se recoupe désormais',
  'description.noLongerCrosses': 'la courbe ne se recoupe plus',

  // views/audio: the audio trace
  'audio.heading': 'Écouter',
  'audio.intro':
    'Écoutez la courbe : la hauteur du son suit la grandeur choisie, le son va de gauche à droite avec x, et un clic marque chaque nœud.',
  'audio.quantityLabel': 'La hauteur suit',
  'audio.play': 'Jouer la courbe',
  'audio.playHint': 'Faire entendre toute la courbe (S sur la zone de tracé)',
  'audio.previous': 'Intervalle précédent',
  'audio.next': 'Intervalle suivant',
  'audio.stop': 'Arrêter',
  'audio.keys': 'S sur la zone de tracé joue la courbe ; ici, les touches [ et ] jouent l’intervalle précédent et le suivant.',
  'audio.playingCurve': 'Lecture de la courbe : la hauteur suit {quantity}.',
  'audio.playingInterval': 'Lecture de l’intervalle {interval}, de {from} à {to} : la hauteur suit {quantity}.',
  'audio.stopped': 'Arrêté.',
  'audio.noCurve': 'Il n’y a pas de courbe à jouer.',
  'audio.noAudio': 'Ce navigateur ne peut pas jouer de son (pas de Web Audio).',

  // views/forms: the forms of one cubic, de Casteljau and the uniform B-spline
  'bspline.title': 'B-splines et NURBS',
  'bspline.intro':
    'Les points deviennent des points de contrôle : la courbe les suit sans passer par eux. Les quatre étapes du cours : instancier, placer les points de contrôle et les poids, évaluer par l’algorithme de de Boor, tracer.',
  'bspline.introInterpolate':
    'Les points sont des données : la B-spline cubique passe par eux, et ses points de contrôle sont calculés. La spline C² du cours est cette courbe : le pont ci-dessous montre comment.',
  'bspline.loading': 'Chargement du module des B-splines…',
  'bspline.unavailable': 'Le module des B-splines n’a pas pu être chargé : vérifiez la connexion, puis fermez et rouvrez le panneau.',
  'bspline.step.instantiate': '1. Instancier : le degré et le vecteur nodal',
  'bspline.degree': 'Degré p',
  'bspline.kind': 'Vecteur nodal',
  'bspline.kind.clamped': 'ancré (passe par les extrémités)',
  'bspline.kind.uniform': 'uniforme',
  'bspline.kind.periodic': 'périodique (fermé)',
  'bspline.kind.custom': 'personnalisé',
  'bspline.knots': 'Nœuds',
  'bspline.knotsHelp':
    '{count} nœuds (points de contrôle + degré + 1), jamais décroissants ; appuyez sur Entrée pour appliquer. Un nœud répété k fois laisse la courbe C^(p−k) en ce point.',
  'bspline.knotsUnreadable': 'Écrivez les nœuds comme des nombres séparés par des espaces ou des virgules : {value} n’est pas un nombre.',
  'bspline.continuity': 'Continuité aux nœuds intérieurs : {list}.',
  'bspline.continuityNone': 'Aucun nœud intérieur : la courbe est un seul morceau polynomial.',
  'bspline.step.control': '2. Points de contrôle et poids',
  'bspline.weight': 'Poids w{index} de P{index}',
  'bspline.selectPoint': 'Sélectionnez un point de contrôle dans la zone de tracé pour régler son poids.',
  'bspline.weightRefused': 'Un poids doit être un nombre supérieur à 0.',
  'bspline.homogeneous':
    'Un poids attire la courbe vers son point. La courbe rationnelle est la B-spline polynomiale des points homogènes (w x, w y, w), divisée par sa dernière coordonnée : C(u) = Σ N_i,p(u) w_i P_i / Σ N_i,p(u) w_i.',
  'bspline.presets': 'Coniques exactes (neuf points de contrôle, poids √2/2 aux coins) :',
  'bspline.preset.circle': 'Cercle',
  'bspline.preset.ellipse': 'Ellipse',
  'bspline.basis': 'Fonctions de base N_i,p(u) par Cox–de Boor ; celle du point sélectionné est mise en évidence',
  'bspline.step.evaluate': '3. Évaluer : l’algorithme de de Boor',
  'bspline.parameter': 'u le long du domaine',
  'bspline.span':
    'u = {u} est dans l’intervalle {span} : u{span} ≤ u < u{next}. De Boor part de P{first} … P{span} et fait p(p+1)/2 = {count} combinaisons affines d_j^r = (1 − α) d_(j−1)^(r−1) + α d_j^(r−1), α = (u − u_j)/(u_(j+p+1−r) − u_j).',
  'bspline.rationalSteps':
    'Les poids rendent la courbe rationnelle : chaque étape combine les points homogènes (w x, w y, w), et C(u) est le dernier divisé par son w.',
  'bspline.step.draw': '4. Tracer : morceaux de Bézier et coefficients d’Hermite',
  'bspline.bezier':
    'Insérer chaque nœud intérieur jusqu’à ce qu’il soit présent p fois (Boehm) découpe la courbe en {count} morceaux de Bézier.',
  'bspline.insert': 'Insérer le nœud u (Boehm) : la même courbe, un point de contrôle de plus',
  'bspline.hermite':
    'Chaque morceau sous la forme du cours a0 + a1 ū + a2 ū² + a3 ū³, ū = (u − u_k)/h : les nombres du panneau des coefficients.',
  'bspline.hermiteNone':
    'Les coefficients d’Hermite a0..a3 sont ceux d’une cubique dont tous les poids valent 1 (un morceau rationnel n’est pas un polynôme).',
  'bspline.spanColumn': 'Morceau',
  'bspline.mode': 'Les points sont',
  'bspline.mode.control': 'des points de contrôle',
  'bspline.mode.interpolate': 'des données : la B-spline cubique qui passe par eux',
  'bspline.end': 'Condition aux extrémités',
  'bspline.interpolateSettings':
    'Par les points, la courbe est une cubique avec ses propres nœuds et tous les poids à 1 : choisissez « des points de contrôle » pour régler le degré, les nœuds et les poids.',
  'bspline.bridge.closed':
    'La B-spline qui passe par les points est faite pour une courbe ouverte : ouvrez la courbe, ou choisissez « des points de contrôle ».',
  'bspline.bridge.heading': 'Le pont avec le cours : la spline C² est une B-spline cubique',
  'bspline.bridge.lead':
    'Les {count} points sont des données Q_0 … Q_{{last}} aux nœuds u_i de la courbe ({knots}). La B-spline cubique qui passe par eux a le vecteur nodal {vector} : u_0 et u_{n−1} quatre fois, chaque autre u_i une fois, et {controls} points de contrôle. P_0 = Q_0 et P_{{controlLast}} = Q_{{last}} (une extrémité ancrée passe par son point de contrôle) ; P_1 … P_{{unknownLast}} sont la solution du système tridiagonal ci-dessous.',
  'bspline.bridge.leadNotAKnot':
    'Les {count} points sont des données Q_0 … Q_{{last}} aux nœuds u_i de la courbe ({knots}). La B-spline cubique sans nœud qui passe par eux omet u_1 et u_{n−2} de son vecteur nodal, {vector}, si bien qu’elle est une seule cubique sur [u_0, u_2] et sur [u_{n−3}, u_{n−1}], et a {controls} points de contrôle. P_0 = Q_0 et P_{{controlLast}} = Q_{{last}} ; P_1 … P_{{unknownLast}} sont la solution du système tridiagonal ci-dessous.',
  'bspline.bridge.rows.natural':
    'Ligne 0 : C″(u_0) = 0. Ligne i de 1 à n−2 : C(u_i) = N_{i,3}(u_i) P_i + N_{i+1,3}(u_i) P_{i+1} + N_{i+2,3}(u_i) P_{i+2} = Q_i, car seules trois fonctions de base ne sont pas nulles en un nœud simple. Ligne n−1 : C″(u_{n−1}) = 0. Les points connus P_0 et P_{n+1} passent au second membre.',
  'bspline.bridge.rows.clamped':
    'Ligne 0 : C′(u_0) = m_0, la pente imposée de la courbe. Ligne i de 1 à n−2 : C(u_i) = N_{i,3}(u_i) P_i + N_{i+1,3}(u_i) P_{i+1} + N_{i+2,3}(u_i) P_{i+2} = Q_i, car seules trois fonctions de base ne sont pas nulles en un nœud simple. Ligne n−1 : C′(u_{n−1}) = m_{n−1}. Les points connus P_0 et P_{n+1} passent au second membre.',
  'bspline.bridge.rows.notAKnot':
    'Ligne i : C(u_{i+1}) = Q_{i+1}, trois fonctions de base en un nœud simple. La première et la dernière ligne en ont quatre, comme les lignes sans nœud de Hermite : retrancher un multiple de la ligne suivante (ou précédente) élimine la quatrième. Les points connus P_0 et P_{n−1} passent au second membre.',
  'bspline.bridge.systemLabel': 'Le système tridiagonal des points de contrôle',
  'bspline.bridge.window':
    'Lignes {first} à {last} sur {count} : sélectionnez un point dans la zone de tracé pour voir les lignes voisines.',
  'bspline.bridge.functionKnots': 'u_i = x_i, une fonction y(x)',
  'bspline.bridge.control': 'Ses points de contrôle (le polygone en pointillés dans la zone de tracé) :',
  'bspline.bridge.useControl': 'En faire les points de contrôle',
  'bspline.bridge.compare':
    'Intervalle par intervalle, les a0..a3 de la B-spline (ses morceaux de Bézier, chaque u_i étant un nœud) à côté de ceux de la {method} des méthodes de Hermite, sur les mêmes points et les mêmes nœuds :',
  'bspline.bridge.compareLabel': 'Les coefficients de la B-spline à côté de ceux de la spline de Hermite',
  'bspline.bridge.intervalColumn': 'Intervalle',
  'bspline.bridge.curveColumn': 'Courbe',
  'bspline.bridge.differenceColumn': 'Plus grand |Δ|',
  'bspline.bridge.bspline': 'B-spline',
  'bspline.bridge.same':
    'Le plus grand écart sur tous les coefficients est {difference} : la B-spline est la {method}, nombre pour nombre, aux arrondis de la virgule flottante près.',
  'bspline.bridge.differs':
    'Le plus grand écart sur tous les coefficients est {difference} : au-delà des arrondis, les deux courbes diffèrent.',
  'bspline.system.rowHint': 'Ligne i : une condition sur la courbe en un nœud (les lignes sont expliquées au-dessus)',
  'bspline.system.column': 'Colonne {j} : le coefficient de P{j}',
  'bspline.system.entry': 'A[{i}][{j}] : le coefficient de P{j} à la ligne {i}',
  'bspline.system.equation':
    'Le point de contrôle inconnu et les seconds membres d_x et d_y (la même matrice avec d_y donne son y) ; survolez une ligne pour le point obtenu',
  'bspline.system.solved': 'solution : P{index} = ({x} ; {y})',
  'forms.title': 'Les formes d’une cubique',
  'forms.intro':
    'La cubique d’un intervalle écrite de trois façons : par ses extrémités et ses pentes (la forme de Hermite), par ses coefficients (la forme polynomiale) et par quatre points de contrôle (la forme de Bézier). Une matrice de base fait passer d’une forme à l’autre. Les nœuds interviennent par h_i : les pentes m sont par unité de u, tandis que ū va de 0 à 1.',
  'forms.intervalLabel': 'Intervalle',
  'forms.intervalRange': 'de P_{{from}} à P_{{to}}',
  'forms.contentLabel': 'Les formes de l’intervalle (une matrice large défile horizontalement)',
  'forms.hermiteHeading': 'Forme de Hermite',
  'forms.hermiteText': 'Les deux extrémités et les pentes dP/du en ces points, telles que la méthode les a calculées.',
  'forms.powerHeading': 'Forme polynomiale',
  'forms.powerText':
    'P(ū) = a_0 + a_1 ū + a_2 ū² + a_3 ū³. La matrice de Hermite M_H donne les coefficients à partir de la forme de Hermite (le panneau Coefficients les donne pour chaque intervalle) :',
  'forms.bezierHeading': 'Forme de Bézier',
  'forms.bezierText':
    'P(ū) = (1 − ū)³ B_0 + 3(1 − ū)²ū B_1 + 3(1 − ū)ū² B_2 + ū³ B_3. Les points de contrôle intérieurs sont au tiers de h_i m le long des tangentes :',
  'forms.bezierToPowerText': 'et retour aux coefficients, par une matrice qui est la même pour tous les intervalles :',
  'forms.casteljauHeading': 'De Casteljau en ū',
  'forms.casteljauText':
    'Coupez chaque côté du polygone de contrôle en ū, puis chaque côté des nouveaux points, jusqu’à ce qu’il reste un seul point : c’est P(ū). La zone de tracé montre la construction tant que ce panneau est ouvert.',
  'forms.ubarLabel': 'ū, où la construction de De Casteljau coupe les côtés',
  'forms.bsplineHeading': 'B-spline cubique uniforme',
  'forms.bsplineText':
    'Une courbe d’approximation sur les mêmes points : C² partout, elle passe près des points, pas par eux. Son morceau à côté de l’intervalle {interval} est tracé par les quatre points P_{{first}} à P_{{last}}, et la règle du tiers et des deux tiers donne ses points de Bézier (choisissez-la dans « Comparer avec » sous la zone de tracé pour la voir) :',
  'forms.bsplineNone':
    'Une B-spline ouverte n’a pas de morceau à côté du premier ni du dernier intervalle : choisissez un intervalle de 1 à {last}.',
  'forms.bsplineFewPoints': 'Une B-spline uniforme ouverte demande au moins 4 points ; cette courbe en a {count}.',
  'forms.casteljauLabel': 'De Casteljau en ū = {ubar}',

  // views/assignment, views/export/assignment-section.ts: an assignment
  'assignment.heading': 'Devoir',
  'assignment.progress': '{done} sur {total} terminés, {correct} justes. Note : {score} %.',
  'assignment.listLabel': 'Les éléments du devoir',
  'assignment.item': '{index}. {kind} : {status}',
  'assignment.itemWeighted': '{index}. {kind} (poids {weight}) : {status}',
  'assignment.status.not-started': 'pas commencé',
  'assignment.status.open.one': '1 essai restant',
  'assignment.status.open.other': '{left} essais restants',
  'assignment.status.right': 'juste',
  'assignment.status.out-of-attempts': 'plus d’essai',
  'assignment.shown': 'Élément {index} sur {total}.',
  'assignment.previous': 'Précédent',
  'assignment.next': 'Suivant',
  'assignment.studentPrompt':
    'Chaque élève a ses propres nombres dans ce devoir : tapez votre nom (ou l’identifiant que votre cours vous donne) pour commencer. Reprenez le même à chaque retour.',
  'assignment.studentLabel': 'Votre nom',
  'assignment.studentStart': 'Commencer',
  'assignment.studentIs': 'Les nombres de {student}.',
  'assignment.summaryTitle': 'Bilan',
  'assignment.finished': 'Tous les éléments sont terminés : {correct} justes sur {total}, une note de {score} %.',
  'assignment.summaryItem': '{index}. {kind} : {outcome}',
  'assignment.summaryRight': 'Juste, en {attempts} essais sur {allowed}.',
  'assignment.summaryOut': 'Pas juste en {allowed} essais.',
  'assignment.summarySlip': 'Votre dernière réponse : {slip}',
  'assignment.workedStep': 'Montrer l’étape détaillée',
  'shareAssignment.title': 'Créer un devoir',
  'shareAssignment.intro':
    'Plusieurs exercices, une note. Ajoutez l’exercice créé ci-dessus comme élément (autant que vous voulez), mettez les éléments dans l’ordre et pondérez-les : les élèves les voient dans cet ordre, et la note est la part pondérée des éléments justes.',
  'shareAssignment.add': 'Ajouter cet exercice',
  'shareAssignment.empty': 'Aucun élément : créez un exercice ci-dessus et ajoutez-le.',
  'shareAssignment.full': 'Un devoir a au plus {max} éléments.',
  'shareAssignment.up': 'Monter',
  'shareAssignment.down': 'Descendre',
  'shareAssignment.remove': 'Retirer',
  'shareAssignment.weight': 'Poids de l’élément {index}',
  'shareAssignment.itemPreview': '{index}. {prompt}',
  'shareAssignment.perStudent': ' Chaque élève a ses propres graines (d’après le nom qu’il tape, ou l’identifiant de la plateforme)',
  'shareAssignment.sharedCurve': 'Une courbe commune aux éléments (sa graine ; vide : chacun la sienne)',
  'shareAssignment.sharedCurveNote':
    'Avec une courbe commune, le coefficient, la ligne du système et l’étape de Thomas portent sur une seule spline (la courbe naturelle, encastrée ou sans nœud (not-a-knot) de l’exercice de ligne du système de cette graine) ; la graine de chaque élément tire ce qu’il demande.',
  'shareAssignment.link': 'Lien vers le devoir',
  'shareAssignment.element': 'Élément pour une page de cours',
  'shareAssignment.copyLink': 'Copier le lien',
  'shareAssignment.copyElement': 'Copier l’élément',
  'shareAssignment.keyTitle': 'Corrigé',
  'shareAssignment.keyItem': '{index}. {answer}',
  'shareAssignment.keyPerStudent':
    'Chaque élève a ses propres graines : ce corrigé est celui des graines écrites. La ligne de commande imprime celui d’un élève (npm run exercise -- --assignment … --student NOM).',
  'shareAssignment.pick': 'le choix {choices}',
  'shareAssignment.goal': 'une courbe qui atteint le but, par exemple {solution}',
  'shareAssignment.print': 'Imprimer le corrigé',
  'shareAssignment.csv': 'Télécharger le corrigé (CSV)',
  'shareAssignment.latex': 'Télécharger la feuille et le corrigé (LaTeX)',
  'exercise.slip.degree-below': 'C’est N_{i,p-1}(u) : la récurrence s’est arrêtée un degré avant p.',
  'exercise.slipHint.degree-below':
    'N_{i,p}(u) = (u - u_i)/(u_{i+p} - u_i) N_{i,p-1}(u) + (u_{i+p+1} - u)/(u_{i+p+1} - u_{i+1}) N_{i+1,p-1}(u), de N_{j,0} jusqu’au degré p.',
  'exercise.slip.left-term-only': 'C’est le premier terme de la récurrence seul : le terme de N_{i+1,p-1} est oublié.',
  'exercise.slipHint.left-term-only':
    'N_{i,p}(u) = (u - u_i)/(u_{i+p} - u_i) N_{i,p-1}(u) + (u_{i+p+1} - u)/(u_{i+p+1} - u_{i+1}) N_{i+1,p-1}(u), de N_{j,0} jusqu’au degré p.',
  'exercise.slip.right-term-only': 'C’est le second terme de la récurrence seul : le terme de N_{i,p-1} est oublié.',
  'exercise.slipHint.right-term-only':
    'N_{i,p}(u) = (u - u_i)/(u_{i+p} - u_i) N_{i,p-1}(u) + (u_{i+p+1} - u)/(u_{i+p+1} - u_{i+1}) N_{i+1,p-1}(u), de N_{j,0} jusqu’au degré p.',
  'exercise.slip.neighbour-basis': 'C’est la valeur de la fonction de base voisine, N_{i-1,p} ou N_{i+1,p} : vérifiez l’indice.',
  'exercise.slipHint.neighbour-basis': 'N_{i,p} est non nulle sur [u_i, u_{i+p+1}) ; on compte à partir de 0.',
  'exercise.slip.alpha-complement': 'C’est 1 - α au lieu de α, avec le point qui va avec : α se mesure depuis u_j, le nœud de gauche.',
  'exercise.slipHint.alpha-complement': 'α = (u - u_j)/(u_{j+p+1-r} - u_j) et d_j^r = (1 - α) d_{j-1}^{r-1} + α d_j^{r-1}.',
  'exercise.slip.points-swapped':
    'α est juste, mais les deux poids sont sur les mauvais points : 1 - α va avec d_{j-1}^{r-1}, α avec d_j^{r-1}.',
  'exercise.slipHint.points-swapped': 'α = (u - u_j)/(u_{j+p+1-r} - u_j) et d_j^r = (1 - α) d_{j-1}^{r-1} + α d_j^{r-1}.',
  'exercise.slip.level-left-out': 'Cet α prend le dénominateur du niveau 1, u_{j+p+1} - u_j ; au niveau r c’est u_{j+p+1-r} - u_j.',
  'exercise.slipHint.level-left-out': 'α = (u - u_j)/(u_{j+p+1-r} - u_j) et d_j^r = (1 - α) d_{j-1}^{r-1} + α d_j^{r-1}.',
  'exercise.slip.denominator-left-out': 'C’est la somme pondérée Σ N_j w_j x_j, sans la division par Σ N_j w_j.',
  'exercise.slipHint.denominator-left-out': 'C(u) = Σ N_j w_j P_j / Σ N_j w_j, avec le nouveau w_i dans les deux sommes.',
  'exercise.slip.weight-unchanged': 'C’est le point d’avant le changement : le nouveau poids w_i n’est pas dans les sommes.',
  'exercise.slipHint.weight-unchanged': 'C(u) = Σ N_j w_j P_j / Σ N_j w_j, avec le nouveau w_i dans les deux sommes.',
  'exercise.slip.neighbour-weight': 'Ceci met le nouveau poids sur le point de contrôle voisin, P_{i-1} ou P_{i+1} : vérifiez l’indice.',
  'exercise.slipHint.neighbour-weight': 'Changez seulement w_i de P_i ; les autres poids restent.',
  'url.exerciseTargetBSpline': 'Le réglage {name} désigne une cible, mais un exercice {kind} tire la sienne de la graine.',
  'exercise.kind.basis-value': 'Une fonction de base de B-spline',
  'exercise.kind.de-boor-step': 'Une étape de l’algorithme de de Boor',
  'exercise.kind.weight-effect': 'L’effet d’un poids (NURBS)',
  'exercise.prompt.basisValue':
    'Donnez N_{{index},{degree}}({u}), la fonction de base de degré {degree} sur ce vecteur de nœuds, par la récurrence de Cox–de Boor.',
  'exercise.prompt.deBoorStep':
    'Sur cette B-spline de degré {degree}, l’algorithme de de Boor en u = {u} opère sur l’intervalle k = {span}. Donnez α_{{index},{level}} et le point d_{{index}}^{{level}} = (1 − α) d_{{previous}}^{{below}} + α d_{{index}}^{{below}}.',
  'exercise.prompt.weightEffect':
    'Sur cette NURBS de degré {degree}, le poids w_{{index}} de P_{{index}} devient {weight} ; les autres poids restent. Donnez la coordonnée {axis} du nouveau point C({u}).',
  'exercise.bspline.knots': 'Vecteur de nœuds : ({knots}).',
  'exercise.bspline.weights': 'Poids : ({weights}).',
  'exercise.deBoorEntry.alpha': 'α_{{index},{level}}',
  'exercise.deBoorEntry.x': 'x de d_{{index}}^{{level}}',
  'exercise.deBoorEntry.y': 'y de d_{{index}}^{{level}}',
  'exercise.formula.basis':
    'N_{i,p}(u) = (u - u_i)/(u_{i+p} - u_i) N_{i,p-1}(u) + (u_{i+p+1} - u)/(u_{i+p+1} - u_{i+1}) N_{i+1,p-1}(u), à partir de N_{j,0}(u) = 1 sur [u_j, u_{j+1}), 0 ailleurs.',
  'exercise.formula.deBoor': 'α = (u - u_j)/(u_{j+p+1-r} - u_j) et d_j^r = (1 - α) d_{j-1}^{r-1} + α d_j^{r-1}, pour x comme pour y.',
  'exercise.formula.rational':
    'C(u) = Σ N_j w_j P_j / Σ N_j w_j sur les p + 1 fonctions de base de l’intervalle de u, avec le nouveau poids dans les deux sommes.',
  'stepper.bspline.stage.1': 'Degré et nœuds',
  'stepper.bspline.stage.2': 'Points de contrôle et poids',
  'stepper.bspline.stage.3': 'Algorithme de de Boor',
  'stepper.bspline.stage.4': 'Tracer',
  'stepper.bspline.note': 'Le panneau B-spline est ouvert : le pas à pas suit sa B-spline, avec de Boor en son u.',
  'stepper.bspline.knots.title': 'Degré {degree} et {count} nœuds',
  'stepper.bspline.knots.intro':
    'Une B-spline de degré p = {degree} sur n = {points} points de contrôle demande n + p + 1 = {count} nœuds, jamais décroissants ; la courbe est tracée sur le domaine {domain}.',
  'stepper.bspline.knots.table':
    'La table de Cox–de Boor de {basis} en u = {u} : au degré 0 une fonction vaut 1 sur l’intervalle qui contient u et 0 ailleurs, et chaque valeur de degré q vient des deux en dessous, {recursion}.',
  'stepper.bspline.knots.select': 'Sélectionnez un point de contrôle dans la zone de tracé pour voir ici la table de sa fonction de base.',
  'stepper.bspline.control.title': 'Les points de l’intervalle {span}',
  'stepper.bspline.control.intro':
    'u = {u} est dans l’intervalle k = {span} : seules les p + 1 = {count} fonctions de base {functions} y sont non nulles, donc seuls {points} tirent sur C(u).',
  'stepper.bspline.control.rational':
    'Une courbe rationnelle est la projection d’une B-spline polynomiale dans une dimension de plus : chaque point devient son point homogène {homogeneous}, et de Boor opère sur ceux-ci.',
  'stepper.bspline.control.polynomial': 'Tous les poids valent 1 : de Boor opère sur les points eux-mêmes, {start}.',
  'stepper.bspline.span.title': 'L’intervalle de u = {u}',
  'stepper.bspline.span.intro':
    'L’algorithme de de Boor trouve l’intervalle k tel que {condition}, et part des p + 1 = {count} points de l’étape 2. Chacun des p = {degree} niveaux fait un point de moins, chaque nouveau point une combinaison affine de deux voisins : {total} combinaisons en tout.',
  'stepper.bspline.combination.title': 'Niveau r = {level}, point j = {index}',
  'stepper.bspline.combination.intro':
    'Au niveau r = {level}, {alpha} mesure où se trouve u entre les nœuds {left} et {right} ; le nouveau point {point} partage le segment de {from} à {to} dans ce rapport.',
  'stepper.bspline.combination.homogeneous': 'Les points sont homogènes, (w x, w y, w) : le poids se combine comme les coordonnées.',
  'stepper.bspline.result.title': 'Le point C(u)',
  'stepper.bspline.result.polynomial': 'Après p = {degree} niveaux il reste un point, {last} : c’est le point de la courbe en u.',
  'stepper.bspline.result.rational':
    'Après p = {degree} niveaux il reste un point homogène, {last} : diviser ses coordonnées par son poids W le ramène dans le plan, sur la courbe.',
  'stepper.bspline.draw.title': 'La courbe, intervalle par intervalle',
  'stepper.bspline.draw.intro':
    'Sur chacun de ses {spans} intervalles de longueur non nulle la courbe est un morceau de degré {degree}, polynomial ou, avec des poids, rationnel ; la zone de tracé échantillonne chaque intervalle. Déplacez u dans le panneau B-spline pour y suivre la construction.',
} as const satisfies Catalogue;
