/**
 * English: the reference catalogue. Every other language has exactly these keys (fr.ts is typed
 * so that `tsc` fails otherwise) and the same placeholders in each message (tests/messages.test.ts).
 * A placeholder is `{name}`, or `{^name}` where its value begins a sentence (see index.ts). To add
 * a message, add its key here and in every other language's file.
 */
export const en = {
  // How the language writes numbers in prose (index.ts, proseNumber)
  'number.decimalSeparator': '.',
  // core/limits.ts: the limits every entry shares
  'limits.beyond': '{^subject} is {value}, beyond ±1e9: Spline Lab takes coordinates, slopes and knots from -1e9 to 1e9.',
  'limits.notFinite': '{^subject} is not a finite number.',
  'limits.outsideUnitRange': '{^subject} is {value}; it must be a number from {min} to {max}.',
  'limits.subject.tension': 'the tension c',
  'limits.subject.alpha': 'the centripetal exponent α',
  'limits.subject.pointX': 'x of P{index}',
  'limits.subject.pointY': 'y of P{index}',
  'limits.subject.knot': 'knot u{index}',
  'limits.subject.endSlopeX': 'x′ of the clamped end slope s{end}',
  'limits.subject.endSlopeY': 'y′ of the clamped end slope s{end}',
  'limits.subject.knotTension': 'the tension t',
  'limits.subject.continuity': 'the continuity c',
  'limits.subject.bias': 'the bias b',
  'limits.subject.atKnot': '{subject} at knot u{index}',

  // core/input.ts: what the typed entry refuses
  'input.notAnObject': 'The input must be an object with "points".',
  'input.unknownMethod': '"method" must be one of {known}; it is {value}.',
  'input.unknownParametrization': '"parametrization" must be one of {known}; it is {value}.',
  'input.closedNotBoolean': '"closed" must be true or false.',
  'input.knotsNotList': '"knots" must be a list of numbers.',
  'input.pointsNotList': 'The points must be a list of [x, y] pairs.',
  'input.oddInterleaved': 'Interleaved points need an even count of numbers (x, y, x, y, ...); {got} were given.',
  'input.pointNotPair': 'Point P{index} must be a pair of numbers [x, y].',
  'input.unknownMode': '"mode" must be one of {known}; it is {value}.',
  'input.functionParametrization': 'A function y(x) takes its knots from the x values: leave "parametrization" out in function mode.',
  'input.knotShapesNotList': '"knotShapes" must be a list with one entry per point.',
  'input.tooManyKnotShapes': 'There are {got} knot shapes for {count} points; give at most one per point.',
  'input.knotShapeNotObject': 'The knot shape of u{knot} must be an object with tension, continuity and bias.',
  'input.endSlopesNotPairs': 'The end slopes must be two [x, y] pairs: the slope at the first knot and at the last.',

  // core/accuracy.ts: the error bound's warning
  'accuracy.illConditioned':
    'The system is ill-conditioned (knot gaps of very different sizes): {trusted} of the slopes can be trusted. Spread the knots more evenly.',
  'accuracy.noDigit': 'not even the first significant digit',
  'accuracy.digits.one': 'only about {digits} significant digit',
  'accuracy.digits.other': 'only about {digits} significant digits',

  // cli/solve.ts: what a case of npm run solve refuses beside the core's input
  'cli.caseNotObject': 'A case must be a JSON object with "points" and "method".',
  'cli.nurbsNotObject': '"nurbs" must be an object with "degree", "knots" and "control" (and "weights" if they are not all 1).',
  'cli.nurbsDegree': '"degree" must be a whole number from 1 to 5.',
  'cli.nurbsNumbers': '{name} must be a list of numbers.',
  'cli.nurbsControl': '"control" must be a list of [x, y] pairs of numbers.',
  'cli.caseNeedsPoints': 'A case needs "points", a list of [x, y] pairs.',
  'cli.nameNotText': '"name" must be a text.',
  'cli.additionNotBoolean': '{name} must be true or false.',
  'cli.unknownField': 'A case has no field {name} (its fields: {known}).',
  'cli.unknownFieldNear': 'A case has no field {name}: did you mean "{nearest}"?',
  'cli.perKnotListNotKochanekBartels':
    '{name} is a list, one value per point, only for "kochanek-bartels": give one number for this method.',
  'cli.perKnotCount': '{name} has {got} values for {count} points: give one per point, or one number for every knot.',

  // The errors of the core and the exercises (crates/spline-core/src/error.rs, crates/spline-exercises/src/error.rs): the English is their template
  'error.too-few-points': 'This curve needs at least {needed} points; it has {got}.',
  'error.non-finite-coordinate': 'Point P{index} has a coordinate that is not a finite number.',
  'error.non-finite-knot': 'Knot u{index} is not a finite number.',
  'error.knots-not-increasing': 'Knots must increase: u{next} is not greater than u{index}.',
  'error.knot-count-mismatch': 'There must be {needed} knots for these points; {got} were given.',
  'error.coincident-points':
    'Points P{index} and P{next} coincide, so the knot step between them would be zero. Move one of them or use uniform knots.',
  'error.non-finite-tension': 'The tension c is not a finite number.',
  'error.invalid-alpha': 'The centripetal exponent α must be a number between 0 and 1.',
  'error.missing-end-slopes': 'The clamped end condition needs both end slopes.',
  'error.non-finite-end-slope': 'End slope {index} has a component that is not a finite number.',
  'error.knots-too-close':
    'Knots u{index} and u{next} are too close together to compute with, compared with the other knot gaps: move them apart.',
  'error.points-too-close': 'Points P{index} and P{next} are too close together to compute with: move them apart or use uniform knots.',
  'error.x-too-close': 'Points P{index} and P{next} have x values too close together to compute with: move them apart, left or right.',
  'error.overflow': 'The numbers are too large to compute with: scale the points down.',
  'error.target-out-of-range': 'The exercise asks for number {index}, but this curve has only {got} of them (counted from 0).',
  'error.target-not-in-method':
    'The exercise asks for a value this curve does not compute: formula slopes need finite differences or cardinal, computed knots need chordal or centripetal, system rows and Thomas steps need natural, clamped or not-a-knot on an open curve, and a de Boor step needs a B-spline whose weights are all 1.',
  'error.answer-count-mismatch': 'This answer needs {needed} numbers; {got} were given.',
  'error.non-finite-knot-shape': 'The tension, continuity or bias at knot u{index} is not a finite number.',
  'error.knot-shape-count-mismatch':
    'Kochanek–Bartels needs a tension, continuity and bias for each of the {needed} points; {got} were given.',
  'error.closed-function': 'A function y(x) cannot be a closed curve: open the curve or leave function mode.',
  'error.equal-x':
    'Points P{index} and P{next} have the same x, so a function y(x) cannot pass through both: move one of them left or right.',
  'error.x-not-increasing': 'Point P{next} lies left of P{index}: in function mode the points go from left to right, in order of x.',
  'error.needs-function-mode': 'Monotone and Akima slopes interpolate a function y(x): switch to function mode.',
  'error.module-not-loaded': 'This part of Spline Lab is not loaded yet: wait a moment, or reload the page if it could not be fetched.',
  'error.degree-out-of-range': 'The degree must be a whole number from 1 to 5; it is {got}.',
  'error.too-few-control-points': 'A B-spline of this degree needs at least {needed} control points; it has {got}.',
  'error.non-finite-control-point': 'Control point P{index} has a coordinate that is not a finite number.',
  'error.knot-vector-length': 'The knot vector needs {needed} knots (control points + degree + 1); it has {got}.',
  'error.knots-decreasing': 'A knot vector never decreases: u{next} is smaller than u{index}.',
  'error.knot-multiplicity':
    'Knot u{index} is repeated {got} times; at most {needed} copies are allowed there (the degree inside the curve, the degree + 1 at its ends).',
  'error.empty-domain': "The curve's domain [u_p, u_n] is a single value: spread the knots apart.",
  'error.weight-count-mismatch': 'There must be one weight per control point: {needed}; {got} were given.',
  'error.non-positive-weight': 'Weight w{index} must be a number greater than 0.',
  'error.parameter-outside-domain': "The parameter u must be a number inside the curve's domain [u_p, u_n].",
  'error.insertion-too-many-copies': 'This knot is already there {got} times; inserting it again would exceed the {needed} copies allowed.',
  'error.point-count-changed': 'This exercise keeps its {needed} points: move them, but do not add or delete any (the curve has {got}).',

  // ui/names.ts: the methods, end conditions and knots
  'names.familyLabel.finite-difference': 'Finite differences',
  'names.familyLabel.cardinal': 'Cardinal',
  'names.familyLabel.natural': 'Natural spline (C²)',
  'names.familyLabel.kochanek-bartels': 'Kochanek–Bartels (TCB)',
  'names.familyLabel.monotone': 'Monotone cubic (PCHIP)',
  'names.familyLabel.akima': 'Akima',
  'names.endLabel.natural': 'Natural (x″ = 0)',
  'names.endLabel.clamped': 'Clamped (given slopes)',
  'names.endLabel.not-a-knot': 'Not-a-knot',
  'names.parametrizationLabel.uniform': 'Uniform',
  'names.parametrizationLabel.chordal': 'Chordal',
  'names.parametrizationLabel.centripetal': 'Centripetal',
  'names.parametrizationLabel.custom': 'Custom',
  'names.family.finite-difference': 'finite differences',
  'names.family.cardinal': 'cardinal',
  'names.family.natural': 'C² spline',
  'names.family.kochanek-bartels': 'Kochanek–Bartels',
  'names.family.monotone': 'monotone cubic',
  'names.family.akima': 'Akima',
  'names.familyTitle.finite-difference': 'Finite differences',
  'names.familyTitle.cardinal': 'Cardinal spline',
  'names.familyTitle.natural': 'C² spline',
  'names.familyTitle.kochanek-bartels': 'Kochanek–Bartels spline',
  'names.familyTitle.monotone': 'Monotone cubic',
  'names.familyTitle.akima': 'Akima spline',
  'names.spline.natural': 'natural spline',
  'names.spline.clamped': 'clamped spline',
  'names.spline.not-a-knot': 'not-a-knot spline',
  'names.parametrization.uniform': 'uniform',
  'names.parametrization.chordal': 'chordal',
  'names.parametrization.centripetal': 'centripetal',
  'names.parametrization.custom': 'custom knots',
  'names.knots.uniform': 'uniform knots',
  'names.knots.chordal': 'chordal knots',
  'names.knots.centripetal': 'centripetal knots',
  'names.knots.custom': 'custom knots',
  'names.modeLabel.curve': 'Curve P(u)',
  'names.modeLabel.function': 'Function y(x)',

  // state/url.ts: what a link or an attribute cannot say
  'url.tooLong': 'The link is too long to be a Spline Lab state ({length} characters; at most {max}).',
  'url.notNameValue': 'The link is damaged: {part} is not of the form name=value.',
  'url.brokenEscape': 'The link is damaged: {part} has a broken %-escape.',
  'url.linkSettingTwice': 'The link gives the setting {name} twice.',
  'url.unknownVersion': 'The link has an unknown format version {version}.',
  'url.newerVersion':
    'The link was made by a newer Spline Lab (format version {version}); this one reads version {known}. Open it with the newer Spline Lab.',
  'url.checkMismatch':
    'The link is incomplete or was changed after it was made (its check does not match). Copy the whole link again, or remove "check=…" to use a hand-edited link.',
  'url.unknownSetting': 'Spline Lab has no setting {name} (known: {known}).',
  'url.unknownSettingNear': 'Spline Lab has no setting {name}: did you mean "{nearest}"?',
  'url.settingTwice': 'The setting {name} is given twice.',
  'url.settingTooLong': 'The setting {name} is too long ({length} characters; at most {max}).',
  'url.shape.open': '{count} points',
  'url.shape.closed': '{count} points of a closed curve',
  'url.knotCount': 'The setting {name} needs {needed} values for {shape} (it has {got}).',
  'url.notANumber': 'The setting {name} has {value} where a number belongs.',
  'url.numberTooLarge': 'The setting {name} has the number {value}, too large for any computer.',
  'url.notUnit': 'The setting {name} must be a number from 0 to 1 (it is {value}).',
  'url.notAPair': 'The setting {name} has {value} where a pair "x,y" belongs.',
  'url.tooManyPoints': 'The setting {name} has {count} points; Spline Lab takes at most {max}.',
  'url.endSlopeCount': 'The setting {name} needs two slopes "x,y x,y" (start and end; it has {got}).',
  'url.tooManyValues': 'The setting {name} has {count} values; at most {max} are used.',
  'url.notBoolean': 'The setting {name} must be true or false (it is {value}).',
  'url.weightNotPositive': 'The setting {name} needs weights greater than 0 (one is {value}).',
  'url.notOneOf': 'The setting {name} must be one of {known} (it is {value}).',
  'url.namedTwice': 'The setting {name} names {value} twice.',
  'url.compareShape':
    'The setting {name} needs "method,end,parametrization", e.g. "natural,natural,chordal", or "uniform-b-spline" (it is {value}).',
  'url.stepShape': 'The setting {name} needs "stage,sub-step", e.g. "3,2" (it is {value}).',
  'url.stageRange': 'The setting {name} names stage {stage}; the stages are 1 to {last}.',
  'url.subStepRange': 'The setting {name} names sub-step {index}; at most {max}.',
  'url.notWhole': 'The setting {name} must be a whole number (it is {value}).',
  'url.selectionRange': 'The setting {name} is {index}, but there are only {count} to choose from (0 to {last}).',
  'traits.unknown': 'Spline Lab has no trait {name} (known: {known}).',
  'traits.badValue': 'The trait {name} cannot be {value}.',
  'url.exerciseShape':
    'The setting {name} needs "kind,seed", "kind,seed,attempts", "kind,seed,attempts,target" or "kind,seed,attempts,target,curve", e.g. "coefficient,7,3" (it is {value}).',
  'url.exerciseKind': 'The setting {name} names the kind {value}; the kinds are {known}.',
  'url.exerciseSeed': 'The setting {name} has the seed {value}; a seed is a whole number from 0 to {max}.',
  'url.exerciseAttempts': 'The setting {name} allows {value} attempts; allow a whole number from 1 to {max}.',
  'url.knotShapeShape': 'The setting {name} has {value} where "knot,tension,continuity,bias" belongs.',
  'url.knotShapeRange': 'The setting {name} names knot u{knot}, but there are only {count} points.',
  'url.knotShapeTwice': 'The setting {name} names knot u{knot} twice.',
  'url.exerciseTarget': 'The setting {name} names the target {value}; a target is an interval, knot or row, a whole number counted from 0.',
  'url.exerciseTargetKind': 'The setting {name} names a target, but a {kind} exercise has none: its answer is a curve.',
  'url.assignmentItemName': '{name} (item {index})',
  'url.assignmentPartTwice': 'The setting {name} gives {part} twice.',
  'url.assignmentWeight': 'The setting {name} has the weight {value}; a weight is a whole number from 1 to {max}.',
  'url.assignmentTooMany': 'The setting {name} has more than {max} items; an assignment has at most {max}.',
  'url.assignmentPart':
    'The setting {name} has {value}, which is neither an exercise ("kind,seed,attempts") nor "weights:…" nor "per-student".',
  'url.assignmentEmpty':
    'The setting {name} names no exercise; give its items as exercises separated by ";", e.g. "coefficient,7,2;system-row,7,2".',
  'url.assignmentWeights': 'The setting {name} gives {count} weights for {items} items; give one weight per item, e.g. "weights:1,2,1".',
  'url.assignmentAndExercise': 'A link names {assignment} or {exercise}, not both.',
  'url.exerciseCurve': 'The setting {name} names the shared curve {value}; a shared curve is a seed, a whole number from 0 to {max}.',
  'url.exerciseCurveKind':
    'The setting {name} names a shared curve, but a {kind} exercise cannot be asked of one: the shared curve is a natural, clamped or not-a-knot spline, for {known}.',
  'url.assignmentItemCurve': 'The setting {name} gives a curve in item {index}; give the curve the items share once, as "curve:…".',
  'url.assignmentCurveKind': 'The setting {name} shares one curve, but item {index} is a {kind} exercise; a shared curve is for {known}.',

  // ui/notice.ts: the notice above the app
  'notice.linkRejected': 'This link could not be opened. {reason} The default curve is shown instead.',
  'notice.linkRejectedSavedKept':
    'This link could not be opened. {reason} The default curve is shown instead. Your saved curve is kept until you edit this one.',
  'notice.linkUnread': 'This link could not be opened. {reason} The curve is unchanged.',
  'notice.openSaved': 'Open my saved curve',
  'notice.secondModuleMissing':
    'Part of Spline Lab could not be loaded (its second module did not arrive): the exercises, the description, the arc lengths, the plots and the forms are missing. The editor works as before; reload the page to try again.',
  'notice.dismiss': 'Dismiss',
  'notice.storageRefused':
    'This curve could not be kept: the browser refused to store it (its storage is full or blocked). The curves kept before are unchanged; copy the link to keep this one.',

  // app/lazy-view.ts: a view whose chunk is fetched after the first paint, while it loads or when it could not be
  'lazy.loading': 'Loading {part}…',
  'lazy.missing':
    '{^part} could not be loaded (the network did not deliver it). The rest of the editor works as before; reload the page to try again.',
  'lazy.part.assignment': 'the assignment',
  'lazy.part.exercise': 'the exercise',
  'lazy.part.points': 'the points and knots',
  'lazy.part.coefficients': 'the coefficients',
  'lazy.part.matrix': 'the system for the slopes',
  'lazy.part.stepper': 'the derivation step by step',
  'lazy.part.plots': 'the continuity plots',
  'lazy.part.forms': 'the forms of one cubic',
  'lazy.part.bspline': 'the B-splines and NURBS',
  'lazy.part.share': 'sharing and exporting',
  'lazy.part.description': 'the description of the curve',
  'lazy.part.audio': 'listening to the curve',

  // app/language.ts: a language whose words could not be fetched
  'language.missing':
    'The {language} words of Spline Lab could not be loaded (the network did not deliver them), so it speaks English. Reload the page to try again.',
  'language.name.en': 'English',
  'language.name.fr': 'French',

  // ui/number-input.ts: a typed number refused
  'numberInput.empty': '{^what} needs a number, so it was not changed.',
  'numberInput.notANumber': '“{text}” is not a number, so {what} was not changed. Type a decimal number such as -1.25 or 3e-2.',

  // app/element.ts: the element's notices
  'widget.traitsRejected': "The widget's traits could not be applied. {reason} The curve is unchanged.",
  'element.attributesRejected': "This <spline-lab> element's attributes could not be read. {reason} The default curve is shown instead.",
  'element.newAttributesRejected': "This <spline-lab> element's new attributes could not be read. {reason} The curve is unchanged.",
  'element.coreDidNotLoad': 'Spline Lab could not start: its WebAssembly module did not load ({reason}).',
  'element.settingsRejected': 'The settings given to this <spline-lab> element could not be applied. {reason} The curve is unchanged.',
  'element.settingsDuringExercise':
    'This <spline-lab> element holds an open exercise: its settings can be neither read nor set until the exercise is over.',

  // views/canvas: the canvas, its tools and messages
  'canvas.label': 'Spline canvas',
  'canvas.roleDescription': 'spline editor',
  'canvas.keys':
    '] and [ (Page Down, Page Up): next and previous point · Home, End: first, last · arrows: move it (Shift: fine), or pan · Delete: remove · Escape: deselect · Ctrl+Z, Ctrl+Shift+Z: undo, redo · + − 0: zoom, fit · S: hear the curve · Tab leaves the canvas.',
  'canvas.zoomIn': 'Zoom in',
  'canvas.zoomOut': 'Zoom out',
  'canvas.fit': 'Fit',
  'canvas.fitLabel': 'Fit the view to the points',
  'canvas.tangentLegend':
    'Tangent handles: the segment P − h·m/3 to P + h·m/3 at each knot (m = dP/du, h the neighbouring interval) — the Bézier control points of the curve.',
  'canvas.endSlopeLegend': 'Diamonds: the clamped end slopes s₀ and s₁, at P + h·s/3 — drag them, or type s in the points table.',
  'canvas.comparedWarning': 'The compared curve: {warning}',
  'canvas.lastValidShown': 'The last valid curve is shown, dashed.',
  'canvas.noCurveYet': 'No curve can be drawn through these points yet.',
  'canvas.selected': '{point} of {count} selected, at x {x}, y {y}.',
  'canvas.arcLengthLegend': 'rings: constant speed, dots: constant u; length {length}',
  'canvas.overshoot': 'overshoot {beyond}',

  // views/canvas/knot-line.ts: the knot line under the canvas
  'knotLine.title': 'Knots u',
  'knotLine.knot': 'Knot',
  'knotLine.label': 'Knot line',
  'knotLine.customMode': 'custom: drag a knot, use the arrow keys, or type its value',
  'knotLine.computed': '{parametrization}, computed',
  'knotLine.computedLastValid': '{parametrization}, computed for the last valid curve',
  'knotLine.computedNoneYet': '{parametrization}, computed: none yet',
  'knotLine.chooseCustom': '(choose Custom knots to edit them)',
  'knotLine.axisEditable': 'Knot u{index}: arrow keys move it',
  'knotLine.axisReadOnly': 'Knots (computed, read-only)',
  'knotLine.noKnot': 'no knot',
  'knotLine.functionMode': 'the x values of the points (function mode y(x))',

  // views/controls: the curve's settings
  'controls.label': 'Curve settings',
  'controls.method': 'Method',
  'controls.tension': 'Tension c',
  'controls.catmullRom': 'Catmull-Rom (c = 0)',
  'controls.zigzag': 'Zigzag (c = 1)',
  'controls.end': 'End condition',
  'controls.knots': 'Knots',
  'controls.alpha': 'Exponent α',
  'controls.closed': 'Closed curve',
  'controls.undo': 'Undo',
  'controls.undoHint': 'Undo (Ctrl+Z)',
  'controls.redo': 'Redo',
  'controls.redoHint': 'Redo (Ctrl+Shift+Z)',
  'controls.deletePoint': 'Delete point',
  'controls.deleteHint': 'Delete the selected point (Delete key)',
  'controls.deleteThis': 'Delete {point}',
  'controls.present': 'Present',
  'controls.presentHint': 'Presentation mode for a projector: large type, thick lines, high contrast, full screen (Escape leaves)',
  'controls.leavePresentation': 'Leave presentation',
  'controls.leaveHint': 'Back to the editor (Escape in full screen)',
  'controls.mode': 'Mode',
  'controls.shapeTension': 'Tension t',
  'controls.continuity': 'Continuity c',
  'controls.bias': 'Bias b',
  'controls.cardinalPreset': 'Cardinal (c = b = 0)',
  'controls.catmullRomPreset': 'Catmull-Rom (t = c = b = 0)',
  'controls.settings': 'Settings',

  // state/presets.ts: the classic cases
  'preset.overshoot.name': 'Overshoot at a step',
  'preset.overshoot.description':
    'The C² spline must bend continuously, so it swings past the flat runs on both sides of the step and ripples away from it. The cardinal curve (dashed) overshoots less: its slopes only see the neighbours.',
  'preset.uneven-spacing.name': 'Uneven spacing: uniform knots fail',
  'preset.uneven-spacing.description':
    'Five points on a circle, three close together, then long gaps. With uniform knots every interval gets the same share of u, so the curve hurries through the long gaps and dawdles (even loops) in the short ones. Chordal knots (dashed) give each interval the length of its chord and stay close to the circle.',
  'preset.catmull-rom-cusp.name': 'Near-coinciding points: the Catmull-Rom cusp',
  'preset.catmull-rom-cusp.description':
    'Two points almost on top of each other. Uniform Catmull-Rom keeps its long tangents across the tiny interval and makes a cusp or a loop there; centripetal knots (dashed) shrink the tangents with the chord and the loop goes away.',
  'preset.closed-shape.name': 'A closed shape',
  'preset.closed-shape.description':
    'A closed curve: P₆ = P₀, and the C² system wraps around (the corner entries of the matrix, solved with Sherman-Morrison). The curvature comb shows the curvature bending smoothly all the way round.',
  'preset.local-global.name': 'Local or global control',
  'preset.local-global.description':
    'Drag one point: with the cardinal spline only the four intervals around it move; switch to the C² spline and every interval moves, less and less with distance. The shading shows how far each interval moved.',

  // views/overlays: the teaching overlays and the insight controls
  'compare.what': '{parametrization}, {method}',
  'compare.label': 'compare: {what}',
  'compare.bspline': 'uniform cubic B-spline (approximating)',
  'evaluationPoint.label': 'P(ū = {ubar}) on interval {interval}',
  'locality.still': 'did not move',
  'locality.moved': 'moved {distance}',
  'locality.knots': 'the knots',
  'locality.endSlopes': 'the end slopes',
  'locality.caption': 'Locality: how far each interval moved since you began to move {what}; dashed: the curve before.',
  'slopeInspector.average': 'plain average',
  'slopeInspector.catmullRom': 'Catmull-Rom',
  'slopeInspector.chord': 'chord',
  'slopeInspector.slope': 'this curve',
  'insight.overlays': 'Overlays',
  'insight.comb': 'Curvature comb',
  'insight.combHint': 'Teeth along the normal, as long as the curvature',
  'insight.locality': 'Locality',
  'insight.localityHint': 'After a drag, shade how far each interval moved',
  'insight.slopeInspector': 'Slope inspector',
  'insight.slopeInspectorHint': 'The secant slopes and their averages at the selected point',
  'insight.sameMethod': 'Same method ({method}), other knots',
  'insight.sameKnots': 'Same knots ({knots}), other method',
  'insight.compareWith': 'Compare with',
  'insight.compareNothing': 'nothing',
  'insight.otherCurve': 'Another kind of curve on the same points',
  'insight.compareError': 'The second curve cannot be computed: {reason}',
  'insight.choosePreset': 'Choose a classic case…',
  'insight.presets': 'Presets',
  'insight.presetNote': '{name}: {description}',
  'insight.label': 'Why methods differ: overlays and presets',
  'insight.selectPoint': 'Select a control point (click it, or press ] on the canvas) to compare the slopes at it.',
  'insight.secant': 'secant {secant}',
  'insight.secants': 'secants {first} and {second}',
  'insight.average': 'plain average (finite differences)',
  'insight.catmullRom': 'weighted by the opposite interval (Catmull-Rom)',
  'insight.chord': 'chord {chord}',
  'insight.thisCurve': 'this curve ({method}): {slope}',
  'insight.endPoint': '{point} is an end point: there is one secant only, and every method starts from it.',
  'insight.sameLength': 'The two intervals have the same length here, so the three averages agree.',
  'insight.differentLength': 'The two intervals differ in length, so the three averages differ.',
  'insight.slopesAt': 'Slopes at {point}',
  'insight.arcLength': 'Arc length',
  'insight.arcLengthHint': 'Where a point moving at constant speed is at equal times (rings), beside one moving at constant u (dots)',

  // Small pieces of prose shared by the views
  'format.quoted': '"{text}"',
  'format.pair': '({x}, {y})',

  // view/panel-shell.ts: every side panel
  'panel.staleNote': 'These numbers belong to the last valid curve: the current one cannot be computed (see the message by the canvas).',
  'panel.noCurveNote': 'No numbers yet: these points do not make a curve (see the message by the canvas).',

  // views/panels/points-panel.ts: the points table
  'points.title': 'Points and knots',
  'points.tableLabel': 'Control points P_i with their knots u_i, steps h_i and slopes',
  'points.scrollerLabel': 'Points table: the arrow keys select a point',
  'points.column.index': 'Index of the point',
  'points.column.x': 'x coordinate of P_i (editable)',
  'points.column.y': 'y coordinate of P_i (editable)',
  'points.column.u': 'Knot u_i',
  'points.column.h': 'h_i = u_{i+1} − u_i, the interval from P_i to the next point',
  'points.column.xSlope': 'Slope x′_i = dx/du at u_i (editable at the ends when clamped)',
  'points.column.ySlope': 'Slope y′_i = dy/du at u_i (editable at the ends when clamped)',
  'points.column.knotShape': "{^subject} at knot u_i (editable: a value typed here is the knot's own)",
  'points.column.incomingSlope': 'm⁻_i: the slope the interval before P_i ends with (differs from m_i = m⁺_i where c_i ≠ 0)',
  'points.add': 'Add point',
  'points.addAfter': 'Add point after {point}',
  'points.addBeyond': 'Continues the last chord beyond {point}',
  'points.addMidpoint': 'Adds the midpoint of {point} and {next}',
  'points.removes': 'Removes {point}',
  'points.keepAtLeast': 'A curve needs at least {count} points',
  'points.selectFirst': 'Select a point first (click its row or the point on the canvas)',
  'points.closedNote':
    'Closed curve: h{last} is the interval from {point} back to {first}, and the last row, u{n}, is the knot where the curve returns to {first}.',

  // views/panels/coefficients-panel.ts: the Hermite coefficients
  'coefficients.title': 'Coefficients',
  'coefficients.caption': 'On interval i, from P_i to P_{i+1}: x(ū) = a_0 + a_1 ū + a_2 ū² + a_3 ū³ with ū = (u − u_i)/h_i, where',
  'coefficients.sameForY': 'and the same for y(ū) on the second line of each row.',
  'coefficients.column.interval': 'Interval i, from P_i to P_{i+1}',
  'coefficients.column.coordinate': 'The coordinate: x above, y below',
  'coefficients.column.coordinateName': 'coordinate',
  'coefficients.column.a': 'a{k} of x (first line) and of y (second line)',
  'coefficients.column.length': 'L_i, the arc length of interval i: ∫ |P′(u)| du from u_i to u_{i+1}',
  'coefficients.tableLabel': 'Hermite coefficients a0 to a3 of x and of y, one row per interval',
  'coefficients.scrollerLabel': 'Coefficients table: the arrow keys select an interval',
  'coefficients.rowTitle': 'From P{from} to P{to}',

  // views/panels/matrix-panel.ts: the system for the slopes, or their formulas
  'matrix.systemTitle': 'System for the slopes',
  'matrix.formulasTitle': 'Formulas for the slopes',
  'matrix.interiorRow': 'row i: {interior};',
  'matrix.cyclic.rows': 'Closed curve: every row is an interior row, row i: {interior}, with indices modulo n;',
  'matrix.cyclic.corners': 'so the corner entries A[0][n−1] = h_0 (top right) and A[n−1][0] = h_{n−2} (bottom left) close the loop.',
  'matrix.natural.first': 'row 0: 2h_0 x′_0 + h_0 x′_1 = 3(x_1 − x_0)   (x″ = 0 at the start);',
  'matrix.natural.last': 'row n−1: h_{n−2} x′_{n−2} + 2h_{n−2} x′_{n−1} = 3(x_{n−1} − x_{n−2})   (x″ = 0 at the end).',
  'matrix.natural.uniform':
    'With uniform knots (every h_i = 1) this is the course’s matrix 2 1 / 1 4 1 / … / 1 2 with d_i = 3(x_{i+1} − x_{i−1}).',
  'matrix.clamped.first': 'row 0: x′_0 = s_0, the given start slope;',
  'matrix.clamped.last': 'row n−1: x′_{n−1} = s_1, the given end slope.',
  'matrix.parabola.lead':
    'n = 3: the one inner knot u_1 joins nothing (x‴ continuous there), so the curve is one cubic through the three points: the interpolating parabola. Its slope is linear in u, so on each interval the mean of the end slopes is the secant slope v_i = (x_{i+1} − x_i)/h_i:',
  'matrix.parabola.first': 'row 0: x′_0 + x′_1 = 2v_0;',
  'matrix.parabola.middle': 'row 1: {interior};',
  'matrix.parabola.last': 'row 2: x′_1 + x′_2 = 2v_1.',
  'matrix.notAKnot.first':
    'row 0: h_1 x′_0 + (h_0 + h_1) x′_1 = ((h_0 + 2(h_0 + h_1)) h_1 v_0 + h_0² v_1)/(h_0 + h_1), with v_i = (x_{i+1} − x_i)/h_i   (x‴ continuous at u_1);',
  'matrix.notAKnot.last': 'row n−1: the mirror image of row 0 (x‴ continuous at u_{n−2}).',
  'matrix.tableLabel':
    'Tridiagonal system A x′ = d: row i is the equation of knot i and column j holds the coefficient of the unknown x′_j (when the columns do not fit, each row shows only its band, columns i−1, i and i+1); then the unknown x′_i and the right-hand sides d_x and d_y (the same matrix with d_y gives y′). Empty cells are zeros.',
  'matrix.scrollerLabel': 'System table: the arrow keys select a row',
  'matrix.systemLead': 'The system A x′ = d in the course’s scaling, one row per knot (the same A with d_y gives y′):',
  'matrix.bandNote':
    'n = {size}: the {size} columns do not fit this panel, so each row i shows only its band, the coefficients of x′ in columns i−1, i and i+1; every other entry is 0.',
  'matrix.bandNoteCyclic':
    'n = {size}: the {size} columns do not fit this panel, so each row i shows only its band, the coefficients of x′ in columns i−1, i and i+1 (the corners: row 0’s column i−1 is column n−1, row n−1’s column i+1 is column 0); every other entry is 0.',
  'matrix.windowNote': 'n = {size}: only the band near rows {first}–{last} is drawn; ⋯ stands for zeros.',
  'matrix.windowNoteCyclic':
    'n = {size}: only the band near rows {first}–{last} is drawn, with the corner columns 0 and n−1; ⋯ stands for zeros.',
  'matrix.formulaTableLabel': 'Slope at each knot: the formula with the numbers of the curve substituted, and its value',
  'matrix.formulaScrollerLabel': 'Slope formulas: the arrow keys select a knot',
  'matrix.column.knot': 'Knot i',
  'matrix.column.formula': 'slope formula at u_i',
  'matrix.column.formulaHint': 'The formula with the numbers put in',
  'matrix.column.value': 'value',
  'matrix.column.valueHint': 'The slope the core computed',
  'matrix.formulaLead': '{family}: no system to solve, each slope is a formula:',
  'matrix.formulaLeadTension': '{family}: no system to solve, each slope is a formula, here c = {tension}:',
  'matrix.formulaLeadShapes':
    '{family}: no system to solve, each slope is a formula, here t = {tension}, c = {continuity}, b = {bias} where a knot has no values of its own:',

  // views/panels/slope-formulas.ts: the slope formulas of the local methods
  'formulas.closed': 'Closed curve: every knot uses its two neighbours, indices modulo n (P_{−1} = P_{n−1}, P_n = P_0).',
  'formulas.finiteDifference': 'x′_i = (x_{i+1} − x_i)/(2h_i) + (x_i − x_{i−1})/(2h_{i−1}), the average of the two secant slopes;',
  'formulas.finiteDifferenceEnds': 'one-sided at the ends: x′_0 = (x_1 − x_0)/h_0 and x′_{n−1} = (x_{n−1} − x_{n−2})/h_{n−2}.',
  'formulas.cardinal': 'x′_i = (1 − c)(h_i v_{i−1} + h_{i−1} v_i)/(h_{i−1} + h_i) with the secant slopes v_i = (x_{i+1} − x_i)/h_i;',
  'formulas.cardinalEnds': 'at the ends: x′_0 = (1 − c) v_0 and x′_{n−1} = (1 − c) v_{n−2}.',
  'formulas.kochanekBartels':
    'm⁺_i = (1 − t)((1 + b)(1 + c) h_i v_{i−1} + (1 − b)(1 − c) h_{i−1} v_i)/(h_{i−1} + h_i) starts interval i; m⁻_i, with (1 − c) and (1 + c) exchanged, ends interval i − 1 (in the points table);',
  'formulas.kochanekBartelsEnds': 'at the ends: (1 − t) v_0 and (1 − t) v_{n−2}.',
  'formulas.monotone':
    'y′_i = 0 where v_{i−1} and v_i differ in sign or one is 0, else (w_1 + w_2)/(w_1/v_{i−1} + w_2/v_i) with w_1 = 2h_i + h_{i−1}, w_2 = h_i + 2h_{i−1};',
  'formulas.monotoneEnds':
    'at the ends the three-point estimate, limited so that the curve does not overshoot (as SciPy’s PchipInterpolator); x′_i = 1.',
  'formulas.akima':
    'y′_i = (|v_{i+1} − v_i| v_{i−1} + |v_{i−1} − v_{i−2}| v_i)/(|v_{i+1} − v_i| + |v_{i−1} − v_{i−2}|), the mean of v_{i−2} and v_{i+1} where both weights are 0;',
  'formulas.akimaEnds': 'beyond the ends the secants continue along straight lines (as SciPy’s Akima1DInterpolator); x′_i = 1.',

  // ui/system-table.ts: the rows of the system
  'system.solved': 'solved: x′{index} = {x}, y′{index} = {y}',
  'system.entry': 'A[{i}][{j}]: the coefficient of x′{j} in row {i}',
  'system.zerosLeftOut': 'zeros left out',
  'system.rowHeader': 'row',
  'system.rowHeaderHint': 'Row i: the equation of knot i',
  'system.gapHint': 'Columns of zeros left out',
  'system.columnHint': 'Column {j}: the coefficient of x′{j}',
  'system.bandColumnHint': 'Column {name} in row i: the coefficient of {unknown}',
  'system.equationHint':
    'The unknown x′_i and the right-hand sides d_x and d_y (the same matrix with d_y gives y′_i); hover a row for the solved slopes',

  // views/welcome: the title and the first visit's help
  'welcome.subtitle': 'cubic Hermite splines, step by step',
  'welcome.help':
    'Double click (or double tap) to add a point, drag a point to move it; keyboard: Tab to the canvas, then ] and [ pick a point and the arrows move it.',
  'welcome.dismiss': 'Got it',
  'welcome.dismissLabel': 'Got it: hide this help',

  // views/plots: the continuity plots
  'plots.title': 'Continuity plots',
  'plots.x': 'x against u',
  'plots.y': 'y against u',
  'plots.first': 'the first derivative in u',
  'plots.second': 'the second derivative in u',
  'plots.plotLabel': '{plot}, with the knots marked',
  'plots.derivativesOf': 'Derivatives of',
  'plots.intro': 'Each interval is drawn on its own, so a jump at a knot (dashed) shows as a gap.',
  'plots.tooManyJoins': 'With more than {max} intervals the plots do not compare {name}″ at each knot one by one.',
  'plots.singleInterval': 'A single interval: one cubic, nothing to join.',
  'plots.continuous': '{name}″ is continuous at every knot: the curve is C².',
  'plots.jumps': '{name}″ jumps at the knots (by up to {jump}, at {knot} = {u}): the curve is C¹ but not C².',
  'plots.naturalEnds': '{name}″ = 0 at both ends: the natural end condition.',
  'plots.ends': 'At the ends {name}″ = {start} and {end}.',
  'plots.speed': 'the speed |P′(u)|',

  // views/export/share-panel.ts: sharing and exporting
  // views/export/my-curves-section.ts and app/my-curves.ts: the student's own curves
  'curves.title': 'My curves',
  'curves.defaultName': 'Curve {number}',
  'curves.otherTabName': '{name} (other tab)',
  'curves.editing': 'Your edits are kept in “{name}”.',
  'curves.notKept': 'This curve is not one of yours: edit it to keep it as a new curve.',
  'curves.none': 'No curve kept yet: the curve you edit is kept here.',
  'curves.nameLabel': 'Name of {name}',
  'curves.open': 'Open',
  'curves.openLabel': 'Open {name}',
  'curves.delete': 'Delete',
  'curves.deleteLabel': 'Delete {name}',
  'curves.confirmDelete': 'Delete “{name}”? It cannot be brought back.',
  'share.title': 'Share and export',
  'share.shareTitle': 'Share this state',
  'share.copyLink': 'Copy link',
  'share.copyIframe': 'Copy iframe',
  'share.copyElement': 'Copy <spline-lab>',
  'share.asExercise': 'As an exercise: the method fixed and its controls hidden',
  'share.numbersTitle': 'Export the numbers',
  'share.tableLabel': 'Table',
  'share.formatLabel': 'Format',
  'share.table.slopes': 'Points, knots and slopes',
  'share.table.coefficients': 'Coefficients a0..a3',
  'share.table.bezier': 'Bézier control points B0..B3',
  'share.table.bsplineKnots': 'B-spline: knot vector',
  'share.table.bsplineControl': 'B-spline: control points and weights',
  'share.table.bsplineBezier': 'B-spline: Bézier spans',
  'share.table.bsplineSpans': 'B-spline: a0..a3 of each span',
  'share.table.system': 'Matrix and right-hand sides',
  'share.copy': 'Copy',
  'share.download': 'Download',
  'share.pictureTitle': 'Export the picture',
  'share.pngResolution': 'PNG resolution',
  'share.scale.screen': 'Screen resolution',
  'share.scale.2': '2×',
  'share.scale.3': '3×',
  'share.downloadPng': 'Download PNG',
  'share.downloadSvg': 'Download SVG',
  'share.svgDetails': 'with axes, point labels and tangent handles',
  'share.codeTitle': 'The same curve in code',
  'share.libraryLabel': 'Library',
  'share.copyCode': 'Copy code',
  'share.downloadCode': 'Download code',
  'share.staleNote': 'The current state cannot be computed: the exports show the last valid curve.',
  'share.noCurveNote': 'These points do not make a curve yet: the exports have no curve to show.',
  'share.copyFallback': 'Copying is not allowed here: select the text below and copy it yourself.',
  'share.copied': 'Copied {what}.',
  'share.copied.link': 'the link',
  'share.copied.iframe': 'the iframe snippet',
  'share.copied.element': 'the <spline-lab> snippet',
  'share.copied.code': 'the code',
  'share.copied.slopes': 'the points, knots and slopes',
  'share.copied.coefficients': 'the coefficients a0..a3',
  'share.copied.bezier': 'the Bézier control points',
  'share.copied.bsplineKnots': 'the B-spline’s knot vector',
  'share.copied.bsplineControl': 'the B-spline’s control points and weights',
  'share.copied.bsplineBezier': 'the B-spline’s Bézier spans',
  'share.copied.bsplineSpans': 'the a0..a3 of the B-spline’s spans',
  'share.copied.system': 'the matrix and right-hand sides',
  'share.noCanvas': 'There is no canvas to export.',
  'share.pngFailed': 'The canvas could not be exported.',

  // views/export/snippets.ts: where the code's curve differs (the code's comments stay English)
  'snippets.bspline.same': "The same curve: SciPy's BSpline with the same knot vector, control points and degree.",
  'snippets.bspline.rational':
    'The same curve: SciPy has no rational B-spline, so the code divides the BSpline of the homogeneous points (w x, w y) by the BSpline of the weights.',
  'snippets.bspline.interpolate':
    'Through the points, make_interp_spline with the same knots and end condition makes the same B-spline: it is the {spline}.',
  'snippets.scipy.same': 'The same curve: SciPy solves the same C2 system on the same knots with the same end condition.',
  'snippets.scipy.cardinal':
    "The same curve, but SciPy has no cardinal method: the slopes are Spline Lab's numbers, so moving a point in Python does not update them.",
  'snippets.scipy.finiteDifference':
    "The same curve, but SciPy has no finite-difference method: the slopes are Spline Lab's numbers, so moving a point in Python does not update them.",
  'snippets.scipy.monotone': "The same curve: SciPy's PchipInterpolator on the same x (the knots) and points.",
  'snippets.scipy.akima':
    'The same curve: SciPy\'s Akima1DInterpolator (its default method, "akima") on the same x (the knots) and points.',
  'snippets.scipy.kochanek-bartels':
    'The same curve, but SciPy has no Kochanek–Bartels method: PPoly holds the cubics Spline Lab computed, so moving a point in Python does not update them.',
  'snippets.d3.ends':
    'At the two ends d3 puts the Bézier handle on the end point (a zero end slope) where Spline Lab uses the one-sided slope, so the first and last intervals differ.',
  'snippets.d3.noPeriodic':
    'd3 has no periodic spline: curveNatural on the points with P_0 repeated closes the shape, with natural ends (a corner) at P_0 instead of the periodic condition.',
  'snippets.d3.onlyNatural': 'd3 knows only the natural end condition, not that of the {spline}, so the curve differs, most near the ends.',
  'snippets.d3.naturalUniformOnly': "d3's curveNatural is uniform only (u_i = i): on {knots} the curve differs.",
  'snippets.d3.sameNatural': "The same curve: d3's curveNatural is the uniform natural spline.",
  'snippets.d3.sameTension': "d3's tension is the same c: inside, its tangents are (1 - c)(P_{i+1} - P_{i-1})/2 as here.",
  'snippets.d3.sameSteps': 'The same knot steps {steps} and tangents inside; scale x and y alike, since the knots depend on distances.',
  'snippets.d3.noCardinal':
    'd3 has no cardinal curve on {knots}: curveCardinal is the uniform one, so the curve differs where the intervals differ in length.',
  'snippets.d3.noCardinalTension':
    'd3 has no cardinal curve on {knots} with a tension: curveCardinal is the uniform one, so the curve differs where the intervals differ in length.',
  'snippets.d3.uniformFiniteDifference':
    "With uniform knots the finite-difference slope (v_{i-1} + v_i)/2 = (P_{i+1} - P_{i-1})/2 is the Catmull-Rom tangent, so d3's curveCardinal.tension(0) is the same curve inside.",
  'snippets.d3.noFiniteDifference':
    'd3 has no finite-difference curve: curveCatmullRom uses the same {knots} but weights the two secant slopes by the opposite interval, where finite differences take their plain average.',
  'snippets.d3.noCustom':
    'd3 has no finite-difference curve, and no custom knots: curveCardinal.tension(0) is the uniform Catmull-Rom curve, which differs where the intervals differ in length.',
  'snippets.d3.monotone':
    "d3's curveMonotoneX is monotone too, but takes its slopes from Steffen's method rather than Fritsch–Carlson's, and its ends differ: the curves are close, not the same.",
  'snippets.d3.akima': 'd3 has no Akima curve; curveMonotoneX is the nearest one that does not overshoot, and differs where the data bend.',
  'snippets.d3.kochanek-bartels':
    'd3 has no Kochanek–Bartels curve: curveCardinal with the same tension is the one with continuity and bias 0 on uniform knots, so the curve differs.',
  'snippets.d3.cardinalShaped':
    "Continuity and bias are 0 on uniform knots: this is the cardinal spline, and d3's curveCardinal with the same tension is the same curve inside.",

  // views/stepper/steps.ts: the stages of the pipeline (the course notes' names)
  'stepper.stage.1': 'Instantiate the curve',
  'stepper.stage.2': 'Set control points and u',
  'stepper.stage.3': 'Compute the slopes',
  'stepper.stage.4': 'Draw with interpolation',

  // views/stepper/stage-setup.ts: stages 1 and 2
  'stepper.method.finiteDifference':
    'Finite differences: each slope {slope} is the plain average of the two secant slopes beside its knot, one-sided at the two ends.',
  'stepper.method.finiteDifferenceClosed':
    'Finite differences: each slope {slope} is the plain average of the two secant slopes beside its knot (indices wrap around the closed curve).',
  'stepper.method.cardinal': 'Cardinal spline with tension {tension}: the slopes are {scale} times the Catmull-Rom tangent.',
  'stepper.method.cardinalExtremes': '{catmullRom} gives the Catmull-Rom spline, {zigzag} zero slopes: the zigzag polyline.',
  'stepper.method.periodic':
    'Periodic C² spline: {second} is continuous at every knot, including where the curve closes; the end condition does not apply. The slopes come from one cyclic tridiagonal system.',
  'stepper.method.natural':
    'Natural spline: {second} is continuous at every inner knot (C²) and zero at both ends. The slopes come from one tridiagonal system.',
  'stepper.method.clamped':
    'Clamped spline: C² at every inner knot, with the two end slopes given. The slopes come from one tridiagonal system.',
  'stepper.method.parabola':
    'Not-a-knot spline with 3 points: {knot} is the only inner knot, and {third} continuous there makes the two intervals one cubic through the three points: the interpolating parabola (MATH.md).',
  'stepper.method.parabolaRows':
    'So rows 0 and 2 are the parabola’s: {first} and {last} (its slope is linear in {u}, so on each interval the mean of the end slopes is the secant slope); row 1 is the C² row. The slopes come from this tridiagonal system.',
  'stepper.method.notAKnot':
    'Not-a-knot spline: C² at every inner knot, and {third} continuous at {first} and {last} (the first and last inner knots are not real joins). The slopes come from one tridiagonal system.',
  'stepper.method.functionMode':
    'Function mode: the points go from left to right and their x are the knots, u_i = x_i, so the curve is the graph of y(x).',
  'stepper.method.kochanekBartels':
    'Kochanek–Bartels spline with tension {tension}, continuity {continuity} and bias {bias} (knots can have their own values, in the points table).',
  'stepper.method.kochanekBartelsSlopes':
    'Each knot has two slopes: m⁻ ends the interval before it and m⁺ starts the interval after it; they are equal unless c ≠ 0, which puts a corner in the curve.',
  'stepper.method.kochanekBartelsCases':
    'With c = b = 0 it is the cardinal spline with tension t; with t = c = b = 0 the Catmull-Rom spline.',
  'stepper.method.monotone': 'Monotone cubic (PCHIP, Fritsch–Carlson): the curve is the function y(x) and never overshoots the data.',
  'stepper.method.monotoneSlopes':
    'Where the data turn (two secants of different sign, or a flat one) the slope is 0; otherwise it is a weighted harmonic mean of the two secants.',
  'stepper.method.akima':
    'Akima spline: the curve is the function y(x); each slope comes from the four nearest secant slopes, weighted by how much they change on either side.',
  'stepper.method.akimaLines':
    'Three points on a line keep the slope of that line, so a straight run of data stays straight next to a bend.',
  'stepper.intervals': 'intervals',
  'stepper.givenEndSlopes': 'The given end slopes:',
  'stepper.closedShape': 'A closed curve through n = {n} points: {closing}, so it has {intervals} intervals.',
  'stepper.openShape': 'An open curve through n = {n} points, so it has {intervals} intervals.',
  'stepper.methodTitle': 'The method and its parameters',
  'stepper.cubicPerInterval':
    'On every interval the curve is a cubic in the local parameter {ubar}: four coefficients per coordinate, fixed by the two end points and the two end slopes.',
  'stepper.knotsGivenIncreasing': 'given (strictly increasing)',
  'stepper.knots.uniform': 'Uniform knots: every interval gets the same length 1 in u, however far apart its points are.',
  'stepper.knots.chordal': 'Chordal knots: each interval is as long as the chord between its points.',
  'stepper.knots.centripetal': 'Centripetal knots: each interval is as long as the square root (generally the power α) of its chord.',
  'stepper.knots.custom': 'Custom knots: the values typed or dragged on the knot line.',
  'stepper.dependsOnParametrization': 'The result depends on the parametrization!',
  'stepper.morePoints': '({count} more)',
  'stepper.pointsFill': "The {n} control points fill the notes' val, the knots {knots} fill pos, starting at {first}.",
  'stepper.closedKnot': 'The curve is closed: one more knot {knot} ends the interval from {last} back to {first}.',
  'stepper.pointsTitle': 'Points and parametrization',
  'stepper.knotGiven': 'given',
  'stepper.closingInterval': 'This interval closes the curve: it runs from {from} back to {to}.',
  'stepper.knotTitle': 'Knot {knot} and {span}',
  'stepper.intervalJoins': 'Interval {interval} joins {from} and {to}: its length in u is {span}.',

  // views/stepper/slopes-local.ts: stage 3 of the local methods
  'stepper.local.title': 'Slope at knot {knot}',
  'stepper.local.innerAverage':
    'An inner knot: the plain average of the secant slopes {before} and {after} on either side (the same formula for y).',
  'stepper.local.firstOneSided': 'The first knot has only one neighbour: the one-sided difference, the secant slope {secant}.',
  'stepper.local.lastOneSided': 'The last knot has only one neighbour: the one-sided difference, the secant slope {secant}.',
  'stepper.local.innerWeighted':
    'An inner knot: the secant slopes on either side, each weighted by the length of the opposite interval, then scaled by {scale}.',
  'stepper.local.uniformNotes': 'With uniform knots (all {unit}) this is the notes’ {formula}.',
  'stepper.local.firstScaled': 'The first knot: {scale} times the one secant slope beside it.',
  'stepper.local.lastScaled': 'The last knot: {scale} times the one secant slope beside it.',

  // views/stepper/slopes-thomas.ts: the Thomas algorithm, row by row
  'stepper.thomas.forwardFirst':
    'Forward elimination starts at the top row of {matrix}: divide it by its pivot {pivot} so that its diagonal entry becomes 1.',
  'stepper.thomas.forward':
    'Forward elimination, row {row}: subtract {lower} times the row above (already divided by its pivot) to clear the sub-diagonal entry, then divide by the new pivot {pivot}.',
  'stepper.thomas.forwardLast': 'The last row has no entry right of the diagonal in the band, so {upper}.',
  'stepper.thomas.forwardTitle': 'Forward elimination, row {row}',
  'stepper.thomas.backFirst': 'Back substitution starts at the bottom: after elimination the last row reads {row}.',
  'stepper.thomas.back': 'Back substitution, row {index}: the row now reads {row}, and {known} is known from the row below.',
  'stepper.thomas.backDone': 'That is the last unknown: every slope {slopes} is known, in {cost} operations and memory.',
  'stepper.thomas.backCyclic': 'For the closed curve this solves {system}; the corners are put back in the last steps.',
  'stepper.thomas.backTitle': 'Back substitution, row {row}',

  // views/stepper/slopes-sherman-morrison.ts: the closed curve's corners
  'stepper.cyclic.setupTitle': 'Sherman-Morrison: removing the corners',
  'stepper.cyclic.setup':
    'The matrix of a closed curve has two corner entries, {lower} and {upper}, so it is not tridiagonal. Write it as a tridiagonal {tridiagonal} plus a rank-one term, {split}, solve two tridiagonal systems with the Thomas algorithm, and combine them.',
  'stepper.cyclic.without':
    '{tridiagonal} is {matrix} without its corners and with two diagonal entries changed, so that {sum} gives {matrix} back:',
  'stepper.cyclic.vectorTitle': 'Sherman-Morrison: solving A′z = u',
  'stepper.cyclic.vector':
    'The same elimination (the pivots {pivots} and {uppers} do not change) applied to the right-hand side {rhs} gives {z}:',
  'stepper.cyclic.factorTitle': 'Sherman-Morrison: the correction factor',
  'stepper.cyclic.factor': 'How much of {z} to take away from {solution} so that the corner entries are satisfied as well:',
  'stepper.cyclic.correctedTitle': 'Corrected slope at knot {knot}',
  'stepper.cyclic.corrected': 'The slope of the closed curve at {point}: {solution} minus {factor} times {z}.',

  // views/stepper/slopes-rows.ts: the rows of the C² system, each from its condition
  'stepper.rows.coefficients': 'The coefficients of the row:',
  'stepper.rows.secants': 'The secant slopes it uses:',
  'stepper.rows.rhs': 'Its right-hand side, for x and for y:',
  'stepper.rows.assembled': 'Row {row} of the system, as it enters the matrix panel:',
  'stepper.rows.interior':
    'Row {row} says that the curve bends continuously through {point}: the second derivative at the end of interval {before} equals the one at the start of interval {after}. Put the Hermite coefficients in and multiply by {factor}:',
  'stepper.rows.cornerTop':
    'The curve is closed, so the interval before {first} is interval {interval}: {lower} multiplies {unknown}, the corner entry at the top right of the matrix.',
  'stepper.rows.cornerBottom':
    'The curve is closed, so {unknown} is {first}: {upper} is the corner entry at the bottom left of the matrix.',
  'stepper.rows.interiorTitle': 'Row {row}: C² at knot {knot}',
  'stepper.rows.naturalTitle': 'Row {row}: natural end, x″ = 0 at knot {row}',
  'stepper.rows.natural':
    'The natural end condition: no curvature at {point}, so {condition}. With the Hermite coefficients and times {factor} it becomes:',
  'stepper.rows.clampedTitle': 'Row {row}: clamped end, the slope at knot {row} is given',
  'stepper.rows.clamped': 'A clamped end: the slope at {point} is not computed but given, {given}. The row is simply {row}.',
  'stepper.rows.notAKnotTitle': 'Row {row}: not-a-knot at knot {knot}',
  'stepper.rows.notAKnot':
    'Not-a-knot: the third derivative is continuous at {knot}, so intervals {first} and {second} are one cubic. Eliminating {eliminated} with the C² row {row} keeps the system tridiagonal (this row is not diagonally dominant):',
  'stepper.rows.parabolaTitle': 'Row {row}: not-a-knot with 3 points (the parabola)',
  'stepper.rows.parabola':
    'With 3 points both not-a-knot conditions ask for one cubic through all of them: the interpolating parabola. Its slope is linear in {u}, so on interval {interval} the mean of the two end slopes is the secant slope:',

  // views/stepper/stage-draw.ts: stage 4, drawing by interpolation
  'stepper.draw.coefficientsTitle': 'Interval {interval}, from {from} to {to}: the coefficients',
  'stepper.draw.coefficients':
    'On interval {interval} the cubic passes through {from} at {start} and {to} at {end}, with the slopes {slopeFrom} and {slopeTo}. They are slopes in {u}, and {u} advances by {step} while {ubar} goes from 0 to 1, so they enter times {span}:',
  'stepper.draw.pointTitle': 'Interval {interval}, from {from} to {to}: the point at ū',
  'stepper.draw.point':
    'Move {ubar} with the slider: the point on the canvas follows. Each Hermite basis function weighs one of the four data of the interval: the two points and the two slopes times {span}. At {start} only {from} counts, at {end} only {to}.',
  'stepper.draw.samePoint': 'The same point from the coefficients of the previous step:',
  'stepper.draw.sameByBezier':
    'And from the interval’s Bézier points {points} (the “Forms of one cubic” panel shows them, and draws de Casteljau’s construction of this point):',

  // views/stepper/stepper-panel.ts: the stepper
  'stepper.title': 'Step through the derivation',
  'stepper.stagesLabel': 'Stages of the pipeline',
  'stepper.previous': '← Previous',
  'stepper.next': 'Next →',
  'stepper.ubarLabel': 'ū, the local parameter of the evaluated point',
  'stepper.basisPlotLabel': 'The Hermite basis functions h00, h10, h01 and h11 on [0, 1], with their values at ū',
  'stepper.articleLabel': 'The current step (← and → move between steps)',
  'stepper.mathFailed': 'The formulas could not be loaded ({reason}). Reload the page to try again.',
  'stepper.position': 'Step {stage} of {stages} · {index} / {count}',
  'stepper.heading': '{stage} · {stageTitle}: {title}',
  'stepper.weighs': 'weighs',
  'stepper.kochanekBartels.title': 'Slopes at knot {knot}',
  'stepper.kochanekBartels.inner':
    'An inner knot: the two secant slopes, weighted by the opposite interval as for the cardinal spline, each scaled by its own factor of tension, continuity and bias.',
  'stepper.kochanekBartels.innerOwn':
    'An inner knot: the two secant slopes, weighted by the opposite interval as for the cardinal spline, each scaled by its own factor of tension, continuity and bias (this knot has its own values).',
  'stepper.kochanekBartels.first':
    'The first knot has one neighbour: (1 - t) times the one secant slope beside it; continuity and bias have nothing to act on.',
  'stepper.kochanekBartels.last':
    'The last knot has one neighbour: (1 - t) times the one secant slope beside it; continuity and bias have nothing to act on.',
  'stepper.kochanekBartels.corner': 'c ≠ 0, so m⁻ and m⁺ differ: the curve has a corner at this knot.',
  'stepper.monotone.turn':
    'The secant slopes on either side differ in sign or one is 0: the data turn here, so the slope is 0 and the curve does not overshoot.',
  'stepper.monotone.mean':
    'The secant slopes on either side have the same sign: their weighted harmonic mean, which is never larger than three times the smaller one.',
  'stepper.monotone.first':
    'The first knot: the three-point estimate from the two nearest secants, set to 0 if it has the wrong sign, and limited to 3 times the end secant where the data turn.',
  'stepper.monotone.last':
    'The last knot: the three-point estimate from the two nearest secants, set to 0 if it has the wrong sign, and limited to 3 times the end secant where the data turn.',
  'stepper.akima.knot':
    'The weights are how much the secant slopes change on the far sides: a slope sits closer to the secant on the side where the data are straighter.',
  'stepper.akima.flat':
    'The secant slopes do not change on either far side, so both weights are 0: the slope is the mean of the two outer secants instead (as SciPy does).',
  'stepper.akima.ends': 'Beyond the ends the secant slopes are continued along straight lines: v₋₁ = 2v₀ - v₁, and so on.',

  // core/exercise.ts: the exercises the core grades
  'exercise.unknownKind': 'The exercise kind must be one of {known}.',
  'exercise.badSeed': 'The seed must be a whole number from 0 to {max}.',
  'exercise.right': 'Right.',
  'exercise.notRight': 'Not right yet.',
  'exercise.offOne': 'Not right yet: {wrong} is off.',
  'exercise.offMany': 'Not right yet: {wrong} are off.',
  'exercise.oneNumber': 'This answer is one number; {got} were given.',
  'exercise.rowNumbers': 'This answer needs {count} numbers ({names}); {got} were given.',
  'exercise.list.next': '{first}, {next}',
  'exercise.list.last': '{first} and {next}',
  'exercise.yourAnswer': 'Your answer',
  'exercise.number': 'Number {index}',
  'exercise.notFinite': '{label} is not a finite number.',
  'exercise.empty': '{label} is empty: type a number.',
  'exercise.notANumber': '{label}, {text}, is not a number: write it like 2.5, -0.75 or 1.2e3.',
  'exercise.tooLarge': '{label}, {text}, is too large to be a number.',
  'exercise.tooSmall': '{label}, {text}, is too small to tell from 0: write 0.',
  'exercise.formula.coefficient':
    'a0 = x_i, a1 = m_i h_i, a2 = 3(x_{i+1} - x_i) - 2 m_i h_i - m_{i+1} h_i, a3 = 2(x_i - x_{i+1}) + m_i h_i + m_{i+1} h_i, with h_i = u_{i+1} - u_i.',
  'exercise.formula.cardinalSlope':
    'm_i = (1 - c)(h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i) with v_i = (x_{i+1} - x_i)/h_i; at the ends of an open curve (1 - c) v_0 and (1 - c) v_{n-2}.',
  'exercise.formula.finiteDifferenceSlope':
    'm_i = (v_{i-1} + v_i)/2 with v_i = (x_{i+1} - x_i)/h_i; at the ends of an open curve m_0 = v_0 and m_{n-1} = v_{n-2}.',
  'exercise.formula.knot': 'u_0 = 0 and u_{i+1} = u_i + |P_{i+1} - P_i| (chordal), or + |P_{i+1} - P_i|^α (centripetal).',
  'exercise.formula.systemRow':
    'Row i: h_i x′_{i-1} + (2h_i + 2h_{i-1}) x′_i + h_{i-1} x′_{i+1} = 3(h_i v_{i-1} + h_{i-1} v_i); rows 0 and n-1 follow the end condition.',
  'exercise.formula.pivot': 'w_i = b_i - a_i c′_{i-1}.',
  'exercise.formula.upperPrime': 'c′_i = c_i / w_i, with w_i = b_i - a_i c′_{i-1}.',
  'exercise.formula.rhsPrime': 'd′_i = (d_i - a_i d′_{i-1}) / w_i, with w_i = b_i - a_i c′_{i-1}.',
  'exercise.formula.solution': 'x′_i = d′_i - c′_i x′_{i+1} (and x′_{n-1} = d′_{n-1}).',

  // The slips the core recognises (crates/spline-exercises/src/exercise.rs): the English is the core's
  'exercise.slip.swapped-a2-a3': 'This is the value of the other one of a2 and a3: the two are swapped.',
  'exercise.slipHint.swapped-a2-a3': 'a2 = 3(x_{i+1} - x_i) - 2 m_i h_i - m_{i+1} h_i and a3 = 2(x_i - x_{i+1}) + m_i h_i + m_{i+1} h_i.',
  'exercise.slip.difference-reversed':
    'The difference of the two points is the wrong way round: x_i - x_{i+1} where the formula has x_{i+1} - x_i, or the other way.',
  'exercise.slipHint.difference-reversed':
    'a2 starts with 3(x_{i+1} - x_i) and a3 with 2(x_i - x_{i+1}): the next point first in a2, this one first in a3.',
  'exercise.slip.knot-gaps-left-out':
    'This is what the uniform formula gives: the knot gaps h_i were left out, but these knots are not uniform.',
  'exercise.slipHint.knot-gaps-left-out': 'Put h_i = u_{i+1} - u_i back into the formula wherever the uniform case has a 1.',
  'exercise.slip.swapped-a2-a3-sign-flipped':
    'This is the other one of a2 and a3 with its sign flipped: the two are swapped, and a sign too.',
  'exercise.slipHint.swapped-a2-a3-sign-flipped':
    'a2 = 3(x_{i+1} - x_i) - 2 m_i h_i - m_{i+1} h_i and a3 = 2(x_i - x_{i+1}) + m_i h_i + m_{i+1} h_i.',
  'exercise.slip.tension-factor-left-out': 'This is the Catmull-Rom slope: the factor (1 - c) of the tension is left out.',
  'exercise.slipHint.tension-factor-left-out': 'The cardinal slope is (1 - c) times the Catmull-Rom slope.',
  'exercise.slip.plain-average':
    'This is the plain average of the two secant slopes; the cardinal slope weights each one by the opposite interval.',
  'exercise.slipHint.plain-average':
    'm_i = (1 - c)(h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i): v_{i-1} is weighted by h_i, v_i by h_{i-1}.',
  'exercise.slip.same-interval-average':
    'This weights each secant slope by its own interval, (x_{i+1} - x_{i-1})/(u_{i+1} - u_{i-1}); on these knots the intervals on both sides differ, so that is another average.',
  'exercise.slipHint.same-interval-average':
    'm_i = (1 - c)(h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i): v_{i-1} is weighted by h_i, v_i by h_{i-1}.',
  'exercise.slip.opposite-interval-average':
    'This weights each secant slope by the opposite interval, as Catmull-Rom does; finite differences take the plain average.',
  'exercise.slipHint.opposite-interval-average':
    'm_i = (v_{i-1} + v_i)/2, the plain average of the two secant slopes v_i = (x_{i+1} - x_i)/h_i.',
  'exercise.slip.finite-difference-slope':
    'This is the finite-difference slope (the plain average at full length); the cardinal slope weights each secant by the opposite interval and multiplies by (1 - c).',
  'exercise.slipHint.finite-difference-slope':
    'm_i = (1 - c)(h_i v_{i-1} + h_{i-1} v_i)/(h_{i-1} + h_i): v_{i-1} is weighted by h_i, v_i by h_{i-1}.',
  'exercise.slip.average-not-divided': 'The sum of the two weighted secant slopes is not divided: the average is missing its denominator.',
  'exercise.slipHint.average-not-divided': 'Divide by 2 for the plain average (v_{i-1} + v_i)/2, or by h_{i-1} + h_i for the weighted one.',
  'exercise.slip.uniform-knots': "These are uniform knots (u_i = i); this curve's knots add up the distances between the points.",
  'exercise.slipHint.uniform-knots': 'u_0 = 0 and u_{i+1} = u_i + |P_{i+1} - P_i| (chordal), or its power α (centripetal).',
  'exercise.slip.chordal-for-centripetal': 'This is the chordal sum of the distances; centripetal knots add up their square roots.',
  'exercise.slipHint.chordal-for-centripetal': 'u_{i+1} = u_i + |P_{i+1} - P_i|^α with α = 1/2: the square root of each distance.',
  'exercise.slip.centripetal-for-chordal':
    'This adds up the square roots of the distances, as centripetal knots do; chordal knots add up the distances themselves.',
  'exercise.slipHint.centripetal-for-chordal': 'u_{i+1} = u_i + |P_{i+1} - P_i|: the distances themselves.',
  'exercise.slip.distance-not-rooted': 'This adds up squared distances: the square root of Δx² + Δy² is left out.',
  'exercise.slipHint.distance-not-rooted': '|P_{i+1} - P_i| = √(Δx² + Δy²).',
  'exercise.slip.step-not-summed': 'This is the last step alone: u_i is u_{i-1} plus that step, the sum of every step from P_0.',
  'exercise.slipHint.step-not-summed': 'u_0 = 0 and u_{i+1} = u_i + |P_{i+1} - P_i| (chordal), or its power α (centripetal).',
  'exercise.slip.natural-end-row': "This is the natural end's row; this end is clamped, so its row fixes the slope.",
  'exercise.slipHint.natural-end-row': "A clamped end's row is 1 · x′_0 = s_0 (and 1 · x′_{n-1} = s_1 at the other end).",
  'exercise.slip.gaps-swapped': 'h_i and h_{i-1} are swapped: in row i, h_i multiplies x′_{i-1} and h_{i-1} multiplies x′_{i+1}.',
  'exercise.slipHint.gaps-swapped': 'Row i: h_i x′_{i-1} + (2h_i + 2h_{i-1}) x′_i + h_{i-1} x′_{i+1} = 3(h_i v_{i-1} + h_{i-1} v_i).',
  'exercise.slip.lower-upper-swapped': 'The entries left and right of the diagonal are swapped.',
  'exercise.slipHint.lower-upper-swapped':
    'Row i: h_i x′_{i-1} + (2h_i + 2h_{i-1}) x′_i + h_{i-1} x′_{i+1} = 3(h_i v_{i-1} + h_{i-1} v_i).',
  'exercise.slip.factor-three-left-out': 'd_i is missing its factor 3.',
  'exercise.slipHint.factor-three-left-out':
    'Row i: h_i x′_{i-1} + (2h_i + 2h_{i-1}) x′_i + h_{i-1} x′_{i+1} = 3(h_i v_{i-1} + h_{i-1} v_i).',
  'exercise.slip.gaps-swapped-sign-flipped': 'h_i and h_{i-1} are swapped, and the sign of d_i is flipped.',
  'exercise.slipHint.gaps-swapped-sign-flipped':
    'Row i: h_i x′_{i-1} + (2h_i + 2h_{i-1}) x′_i + h_{i-1} x′_{i+1} = 3(h_i v_{i-1} + h_{i-1} v_i).',
  'exercise.slip.diagonal-instead-of-pivot': 'This divides by the diagonal entry b_i; the forward sweep divides by the pivot w_i.',
  'exercise.slipHint.diagonal-instead-of-pivot':
    'First w_i = b_i - a_i c′_{i-1}, then c′_i = c_i / w_i and d′_i = (d_i - a_i d′_{i-1}) / w_i.',
  'exercise.slip.division-left-out': 'This is not divided by the pivot w_i.',
  'exercise.slipHint.division-left-out': 'First w_i = b_i - a_i c′_{i-1}, then c′_i = c_i / w_i and d′_i = (d_i - a_i d′_{i-1}) / w_i.',
  'exercise.slip.sign-flipped': 'A sign is flipped: the value is right up to its sign, or a minus became a plus.',
  'exercise.slipHint.sign-flipped': 'Check the order of each difference (x_{i+1} - x_i, not x_i - x_{i+1}) and each minus of the formula.',
  'exercise.slip.off-by-one': 'This is the value one interval, knot or row over: check the index.',
  'exercise.slipHint.off-by-one': 'Interval i runs from P_i to P_{i+1}; row i is the equation at knot u_i; counting starts at 0.',
  'exercise.badTarget': 'The target must be a whole number from 0 to {max}: an interval, knot or row, counted from 0.',
  // Kinds 5 and 6 (crates/spline-exercises/src/which_curve.rs, make_it_so.rs; core/curve-exercise.ts)
  'exercise.noChoice': 'Pick one of the choices first.',
  'exercise.notThisCurve': 'This setting makes another curve.',
  'exercise.hint.compareCurves':
    'Compare the curve with each choice where they differ most: near the ends, around short intervals, and in how tightly it bends through the points.',
  'exercise.slip.ends-confused':
    'Natural and not-a-knot differ most near the ends: a natural end has x″ = 0, so the curve runs straight into its end point; not-a-knot makes the first two pieces (and the last two) one cubic.',
  'exercise.slipHint.ends-confused':
    'Look at the first and the last interval: does the curve straighten out as it reaches the end point (natural), or keep bending (not-a-knot)?',
  'exercise.slip.clamped-confused':
    'A clamped end leaves its end point along the given slope s_0 and arrives along s_1; natural and not-a-knot compute their end slopes from the points.',
  'exercise.slipHint.clamped-confused':
    "Compare the curve's direction at P_0 and at the last point with the end slopes s_0 and s_1 given for clamped.",
  'exercise.slip.chordal-centripetal':
    'Chordal and centripetal knots both follow the distances between the points; centripetal takes their square root, so a long chord counts for less and the curve stays closer to the points there.',
  'exercise.slipHint.chordal-centripetal': 'Look where a long chord meets a short one: chordal swings wider on the long side.',
  'exercise.slip.uniform-knots-confused':
    'Uniform knots give every interval the same length in u whatever the distance between its points; chordal and centripetal knots follow the distances.',
  'exercise.slipHint.uniform-knots-confused':
    'Look at a short interval between long ones: on uniform knots the curve overshoots or loops there.',
  'exercise.slip.tension-too-low': 'This curve is tighter than that: its tangents are shorter, so its tension c is higher.',
  'exercise.slipHint.tension-too-low':
    "The tangents are (1 - c) times Catmull-Rom's: the higher c, the closer the curve stays to the polygon of the points.",
  'exercise.slip.tension-too-high': 'This curve is looser than that: its tangents are longer, so its tension c is lower.',
  'exercise.slipHint.tension-too-high':
    "The tangents are (1 - c) times Catmull-Rom's: the lower c, the wider the curve swings around the points.",
  'exercise.slip.local-versus-c2':
    'A local method (finite differences, cardinal) makes x″ jump at the knots; the natural family keeps x″ continuous.',
  'exercise.slipHint.local-versus-c2':
    "The Description gives x″ and y″ from both sides of each knot: a local method's jump there, a C² spline's agree.",
  'exercise.slip.average-versus-cardinal':
    'Finite differences take the plain average of the two secant slopes at full length; the cardinal slope weights each secant by the opposite interval and shortens it by (1 - c).',
  'exercise.slipHint.average-versus-cardinal':
    'Look at the length of the tangents at the points, and at the direction of the curve where a short interval meets a long one.',
  'exercise.slip.average-versus-catmull-rom':
    'Finite differences take the plain average of the two secant slopes; Catmull-Rom weights each secant by the opposite interval, and these knots are not evenly spaced.',
  'exercise.slipHint.average-versus-catmull-rom':
    "Look at the direction of the curve where a short interval meets a long one: Catmull-Rom weights the short side's secant by the long interval, finite differences take both alike.",
  'exercise.slip.tension-shortens-tangents':
    'On these evenly spaced knots finite differences make the Catmull-Rom curve; a cardinal spline with c > 0 shortens every tangent by (1 - c).',
  'exercise.slipHint.tension-shortens-tangents': 'Look at the length of the tangents at the points: the shorter they are, the higher c.',
  'exercise.goal.pass-through.off': 'The curve passes {off} from the target {target}; it must come within {tolerance}.',
  'exercise.goal.pass-through.met': 'Done: the curve passes {off} from the target {target}, within {tolerance}.',
  'exercise.goal.pass-through.hint':
    'The tension c scales every tangent by (1 - c): a higher c pulls the curve toward the polygon of the points, a lower one lets it swing wider.',
  'exercise.goal.tangent-along.off': 'The tangent at P_{{knot}} is {off}° off the direction {direction}; it must be within {tolerance}°.',
  'exercise.goal.tangent-along.met': 'Done: the tangent at P_{{knot}} is {off}° off the direction {direction}, within {tolerance}°.',
  'exercise.goal.tangent-along.hint':
    'With finite differences on uniform knots, m_{{knot}} = (P_{{after}} - P_{{before}})/2: move P_{{before}} or P_{{after}}.',
  'exercise.goal.no-overshoot.off': 'Interval {interval} still goes {off} beyond its points in {axis}; at most {tolerance} is allowed.',
  'exercise.goal.no-overshoot.met':
    'Done: interval {interval} stays between the {axis} of P_{{interval}} and P_{{next}}, within {tolerance}.',
  'exercise.goal.no-overshoot.hint': 'A higher tension shortens the tangents; at c = 1 they vanish, and no interval overshoots.',
  'exercise.goal.second-derivative-continuous.off': '{axis}″ still jumps by {off} at P_{{knot}}; at most {tolerance} is allowed.',
  'exercise.goal.second-derivative-continuous.met': 'Done: {axis}″ jumps by {off} at P_{{knot}}, within {tolerance}.',
  'exercise.goal.second-derivative-continuous.hint':
    'On Catmull-Rom the jump of {axis}″ at P_{{knot}} does not change when P_{{knot}} itself moves (its weights cancel): move P_{{before}} or P_{{after}}.',

  // views/exercise: the exercise the student answers
  'exercise.heading': 'Exercise: {kind}',
  'exercise.kind.coefficient': 'A Hermite coefficient',
  'exercise.kind.slope': 'A slope or a knot by its formula',
  'exercise.kind.system-row': 'A row of the system',
  'exercise.kind.thomas-step': 'A step of the Thomas algorithm',
  'exercise.fixedCurve': 'The curve is fixed until you are done, and the panels that would give the answer away are closed.',
  'exercise.givenTitle': 'Given',
  'exercise.pointsCaption': 'Points',
  'exercise.check': 'Check',
  'exercise.showHint': 'Show a hint',
  'exercise.hint': 'Hint: {hint}',
  'exercise.keyboardNote': 'Press Enter to check.',
  'exercise.rowEntry.lower': 'lower_{{row}}',
  'exercise.rowEntry.diagonal': 'diagonal_{{row}}',
  'exercise.rowEntry.upper': 'upper_{{row}}',
  'exercise.rowEntry.rhs': 'd_{{row}}',
  'exercise.attemptsAllowed.one': '{allowed} attempt.',
  'exercise.attemptsAllowed.other': '{allowed} attempts.',
  'exercise.attempt': 'Attempt {used} of {allowed}.',
  'exercise.outOfAttempts': 'No attempts left ({allowed} used). The stepper below shows the worked step with your numbers.',
  'exercise.outOfAttemptsCurve': 'No attempts left ({allowed} used).',
  'exercise.answered': 'You answered {numbers}.',
  'exercise.answerSeparator': ', ',
  'exercise.solved': 'Done: every panel is open again.',
  'exercise.prompt.coefficient':
    'Give the coefficient a_{{power}} of the {axis} coordinate on interval {interval} (from P_{{interval}} to P_{{next}}) of this {curve} curve.',
  'exercise.prompt.slope': 'Give the {axis} component of the slope m_{{knot}} of this {curve} curve, by its formula.',
  'exercise.prompt.knot': "Give the knot u_{{index}} of this curve's {knots} knots (u_{0} = 0).",
  'exercise.prompt.systemRow':
    'Fill row {row} of the system A x′ = d of this {curve} (the {axis} coordinate for d_{{row}}): the entry left of the diagonal, the diagonal, the entry right of it, and d_{{row}}.',
  'exercise.prompt.thomas': 'Give {quantity} of the Thomas algorithm, on the system of this {curve}.',
  'exercise.prompt.thomasAxis': 'Give {quantity} (the {axis} coordinate) of the Thomas algorithm, on the system of this {curve}.',
  'exercise.thomas.pivot': 'the pivot w_{{row}} of the forward sweep',
  'exercise.thomas.upper-prime': 'c′_{{row}} of the forward sweep',
  'exercise.thomas.rhs-prime': 'd′_{{row}} of the forward sweep',
  'exercise.thomas.solution': 'x′_{{row}} of the back substitution',
  'exercise.curve': '{shape} {method}{tension} on {knots}{clamped}',
  'exercise.curve.open': 'open',
  'exercise.curve.closed': 'closed',
  'exercise.curve.periodic': 'periodic C² spline',
  'exercise.curve.tension': ' (c = {tension})',
  'exercise.curve.centripetal': 'centripetal (α = {alpha})',
  'exercise.curve.centripetalKnots': 'centripetal knots (α = {alpha})',
  'exercise.curve.endSlopes': ', end slopes {start} and {end}',
  'exercise.kind.which-curve': 'Which one made this curve?',
  'exercise.kind.make-it-so': 'Make it so',
  'exercise.fixedSettings': 'The curve is fixed and its settings are hidden until you are done.',
  'exercise.prompt.which.method': 'This {shape} curve on {knots} was made by one of these methods. Which one?',
  'exercise.prompt.which.end-condition': 'This open C² spline on {knots} has one of these end conditions. Which one?',
  'exercise.prompt.which.tension': 'This {shape} cardinal spline on {knots} has one of these tensions c. Which one?',
  'exercise.prompt.which.parametrization': 'This open {method} was made on one of these knots. Which ones?',
  'exercise.choicesLegend': 'Your choice',
  'exercise.choice.catmullRom': 'Catmull-Rom (cardinal, c = 0)',
  'exercise.choice.cardinal': 'Cardinal, c = {tension}',
  'exercise.choice.clamped': 'Clamped, end slopes {start} and {end}',
  'exercise.choice.tension': 'c = {tension}',
  'exercise.choice.centripetal': 'Centripetal (α = {alpha})',
  'exercise.picked': 'You picked: {choice}.',
  'exercise.madeWith': 'The curve was made with: {choice}.',
  'exercise.sameCurve': 'On these points {choices} make the same curve.',
  'exercise.compareShown': 'The canvas shows your pick beside the curve (compare).',
  'exercise.prompt.goal.pass-through':
    'Set the tension c so that the curve passes through the target {target} (the ring on the canvas), within {tolerance}.',
  'exercise.prompt.goal.tangent-along':
    'Move the points so that the tangent at P_{{knot}} points along {direction} (the dashed line through P_{{knot}}), within {tolerance}°.',
  'exercise.prompt.goal.no-overshoot':
    'Set the tension c so that interval {interval} (from P_{{interval}} to P_{{next}}) does not overshoot: its {axis} stays between those of its two points (the shaded band), within {tolerance}.',
  'exercise.prompt.goal.second-derivative-continuous':
    'Move the points so that {axis}″ is continuous at P_{{knot}} (ringed on the canvas): its jump there at most {tolerance}.',
  'exercise.editable.points':
    'Only the points move (drag them, or select one and use the arrow keys) until you are done; then press Check.',
  'exercise.editable.tension': 'Only the tension c changes (the slider above the canvas) until you are done; then press Check.',
  'exercise.fixedPoints.tension':
    'The points stay where they are: this exercise asks you to set the tension c only (the slider above the canvas).',
  'exercise.fixedPoints.other': 'The points stay where they are until the exercise is done: it is graded on this curve.',
  'exercise.fixedPointCount': 'Move the points, but add or delete none: the goal is set for these points.',
  'exercise.checkCurve': 'Check the curve',
  'exercise.solution.tension': 'A tension that meets it: c = {tension}.',
  'exercise.solution.points': 'One way to meet it: move {point} to {position}.',

  // views/export/exercise-section.ts: the Share panel's Exercise section
  'shareExercise.title': 'Make an exercise',
  'shareExercise.intro':
    'The student computes one number of a curve the tool draws, picks the setting that made a curve, or changes a curve until it does what is asked; the tool grades it and names the usual slip.',
  'shareExercise.kind': 'Kind',
  'shareExercise.seed': 'Seed',
  'shareExercise.seedNote':
    'A variant per student: give each student another seed (e.g. their student number) and each gets their own friendly points; the same seed gives the same exercise on every machine.',
  'shareExercise.attempts': 'Attempts allowed',
  'shareExercise.locked': 'Lock the method controls (hidden also once the exercise is done)',
  'shareExercise.preview': 'The student is asked: {prompt}',
  'shareExercise.copyLink': 'Copy exercise link',
  'shareExercise.copyElement': 'Copy exercise <spline-lab>',
  'shareExercise.link': 'Link',
  'shareExercise.element': 'Element',
  'shareExercise.badAttempts': 'Allow a whole number of attempts from 1 to {max}.',
  'shareExercise.target': 'Target (interval, knot or row, from 0)',
  'shareExercise.slipsTitle': 'The usual wrong answers it recognises (docs/SLIPS.md gives their formulas):',
  'shareExercise.slip': '{values}: {sentence} ({code})',
  'shareExercise.curveSlip': '{choice}: {sentence} ({code})',
  'shareExercise.noSlips': 'None: its sentence says how far the curve is from the goal.',
  'shareExercise.targetNote':
    'Leave it empty for the one the seed draws; the value asked (which coefficient, which Thomas value) stays the seed’s.',

  // views/description: the curve's description in words and what an edit did
  'description.heading': 'Description',
  'description.treeLabel': 'The curve, part by part: arrow keys walk it',
  'description.keysHint': 'Up and Down: next item · Right: open it or go in · Left: close it or go out · Home, End: first, last.',
  'description.noCurve': 'No curve yet: these points do not make one.',
  'description.stale': 'The current points do not make a curve; this describes the last one that did.',
  'description.bspline.control':
    'B-spline panel: a {rational} B-spline of degree {degree} with the {count} points as its control points; {kind} knot vector {knots}.',
  'description.bspline.interpolate':
    'B-spline panel: the cubic B-spline through the {count} points as data points, with {controls} control points and the knot vector {knots}; it is the {spline} of the same points and knots.',
  'description.bspline.polynomial': 'polynomial',
  'description.bspline.rational': 'rational (NURBS)',
  'description.bspline.kind.clamped': 'clamped',
  'description.bspline.kind.uniform': 'uniform',
  'description.bspline.kind.periodic': 'periodic',
  'description.bspline.kind.custom': 'custom',
  'description.bspline.error': 'B-spline panel: {reason}',
  'description.knots.uniform': 'uniform',
  'description.knots.chordal': 'chordal',
  'description.knots.centripetal': 'centripetal',
  'description.knots.custom': 'custom knots',
  'description.methodWithheld': 'a curve whose method is the exercise',
  'description.knotsWithheld': 'knots not shown',
  'description.summary.one': '{^method}, {knots}: {points} points, {intervals} interval, {shape}.',
  'description.summary.other': '{^method}, {knots}: {points} points, {intervals} intervals, {shape}.',
  'description.open': 'open',
  'description.closed': 'closed',
  'description.tension': 'Tension {tension}.',
  'description.overshootSummary': 'Overshoots in {intervals}.',
  'description.noOvershoot': 'No interval overshoots its two points.',
  'description.corners.one': '{count} knot is only C1: x″ or y″ jumps there.',
  'description.corners.other': '{count} knots are only C1: x″ or y″ jumps there.',
  'description.secondEvidence': 'Each knot gives x″ and y″ from both sides.',
  'description.loops.one': 'The curve crosses itself once.',
  'description.loops.other': 'The curve crosses itself {count} times.',
  'description.loops.more': 'The curve crosses itself more than {count} times.',
  'description.cusps.one': '{count} cusp (P′ = 0).',
  'description.cusps.other': '{count} cusps (P′ = 0).',
  'description.list': '{items} and {last}',
  'description.separator': '; ',
  'description.treeRoot': '{^method}, {knots}: its knots and intervals',
  'description.intervalName': 'interval {interval}',
  'description.intervalItem': 'Interval {interval}, {from} to {to}: {shape}',
  'description.knotItem': '{point} at {position}, u = {u}{joint}',
  'description.knotItemWithheld': '{point} at {position}{joint}',
  'description.curveStart': '; the curve starts here',
  'description.curveEnd': '; the curve ends here',
  'description.joint': '; {continuity}',
  'description.continuity.none': 'not continuous',
  'description.continuity.0': 'C0: the tangent jumps',
  'description.continuity.1': 'C1',
  'description.continuity.2': 'C2',
  'description.trend.rising': '{axis} rises',
  'description.trend.falling': '{axis} falls',
  'description.trend.constant': '{axis} stays constant',
  'description.then.rising': 'rises',
  'description.then.falling': 'falls',
  'description.then.constant': 'stays',
  'description.andThen': '{first}, then {next}',
  'description.piece.rising': '{axis} rises from ū = {from} to {to}',
  'description.piece.falling': '{axis} falls from ū = {from} to {to}',
  'description.piece.constant': '{axis} stays from ū = {from} to {to}',
  'description.maximum': 'maximum of {axis}: {value} at ū = {ubar}',
  'description.minimum': 'minimum of {axis}: {value} at ū = {ubar}',
  'description.inflection': 'inflection of {axis} ({axis}″ = 0): {axis} = {value} at ū = {ubar}',
  'description.overshoot.above': 'overshoots: {axis} reaches {value}, {beyond} above its two points',
  'description.overshoot.below': 'overshoots: {axis} reaches {value}, {beyond} below its two points',
  'description.overshoot.both': 'overshoots: {axis} reaches {low}, {below} below its two points, and {high}, {above} above them',
  'description.overshootsShort': 'overshoots in {axes}',
  'description.cusp': 'cusp (P′ = 0) at ū = {ubar}, at {position}',
  'description.crossing': 'crosses {other} at ū = {ubar}, at {position}',
  'description.crossingItself': 'crosses itself at ū = {ubar}, at {position}',
  'description.coordinates': 'x = {x}, y = {y}',
  'description.knotValue': 'knot u = {u}',
  'description.slope': 'slope dP/du = {slope}',
  'description.smoothJoint': 'C2: x″ = {x} and y″ = {y} from both sides',
  'description.secondJump': '{axis}″ jumps by {jump}: {left} from the left, {right} from the right',
  'description.secondSides': '{axis}″ = {left} from the left and {right} from the right: a jump of {jump}',
  'description.secondAgrees': '{axis}″ = {value} from both sides',
  'description.moved': '{point} moved to {position}',
  'description.added': '{point} added at {position}',
  'description.removed.one': 'a point removed, {left} left',
  'description.removed.other': '{removed} points removed, {left} left',
  'description.reshaped': 'the curve changed',
  'description.nowMethod': 'now {method}, {knots}',
  'description.nowTension': 'tension now {tension}',
  'description.nowClosed': 'the curve is now closed',
  'description.nowOpen': 'the curve is now open',
  'description.nowOvershoots.one': '{intervals} now overshoots',
  'description.nowOvershoots.other': '{intervals} now overshoot',
  'description.noLongerOvershoots.one': '{intervals} no longer overshoots',
  'description.noLongerOvershoots.other': '{intervals} no longer overshoot',
  'description.nowCrosses': 'the curve now crosses itself',
  'description.noLongerCrosses': 'the curve no longer crosses itself',

  // views/audio: the audio trace
  'audio.heading': 'Listen',
  'audio.intro':
    'Hear the curve: the pitch follows the quantity chosen, the sound moves from left to right with x, and a tick marks each knot.',
  'audio.quantityLabel': 'Pitch follows',
  'audio.play': 'Play the curve',
  'audio.playHint': 'Play the whole curve as sound (S on the canvas)',
  'audio.previous': 'Previous interval',
  'audio.next': 'Next interval',
  'audio.stop': 'Stop',
  'audio.keys': 'S on the canvas plays the curve; [ and ] here play the previous and next interval.',
  'audio.playingCurve': 'Playing the curve: the pitch follows {quantity}.',
  'audio.playingInterval': 'Playing interval {interval}, {from} to {to}: the pitch follows {quantity}.',
  'audio.stopped': 'Stopped.',
  'audio.noCurve': 'There is no curve to play.',
  'audio.noAudio': 'This browser cannot play sound (no Web Audio).',

  // views/forms: the forms of one cubic, de Casteljau and the uniform B-spline
  'bspline.title': 'B-splines and NURBS',
  'bspline.intro':
    "The points become control points: the curve follows them without passing through them. The four steps of the course: instantiate, set the control points and weights, evaluate with de Boor's algorithm, draw.",
  'bspline.introInterpolate':
    "The points are data points: the cubic B-spline passes through them, and its control points are computed. The course's C² spline is this curve: the bridge below shows how.",
  'bspline.loading': 'Loading the B-spline module…',
  'bspline.unavailable': 'The B-spline module could not be loaded: check the connection, then close and open the panel again.',
  'bspline.step.instantiate': '1. Instantiate: the degree and the knot vector',
  'bspline.degree': 'Degree p',
  'bspline.kind': 'Knot vector',
  'bspline.kind.clamped': 'clamped (through the end points)',
  'bspline.kind.uniform': 'uniform',
  'bspline.kind.periodic': 'periodic (closed)',
  'bspline.kind.custom': 'custom',
  'bspline.knots': 'Knots',
  'bspline.knotsHelp':
    '{count} knots (control points + degree + 1), never decreasing; press Enter to apply. A knot repeated k times leaves the curve C^(p−k) there.',
  'bspline.knotsUnreadable': 'Write the knots as numbers separated by spaces or commas: {value} is not a number.',
  'bspline.continuity': 'Continuity at the inner knots: {list}.',
  'bspline.continuityNone': 'No inner knot: the curve is one polynomial piece.',
  'bspline.step.control': '2. Control points and weights',
  'bspline.weight': 'Weight w{index} of P{index}',
  'bspline.selectPoint': 'Select a control point on the canvas to set its weight.',
  'bspline.weightRefused': 'A weight must be a number greater than 0.',
  'bspline.homogeneous':
    'A weight pulls the curve towards its point. The rational curve is the polynomial B-spline of the homogeneous points (w x, w y, w), divided by its last coordinate: C(u) = Σ N_i,p(u) w_i P_i / Σ N_i,p(u) w_i.',
  'bspline.presets': 'Exact conics (nine control points, weights √2/2 at the corners):',
  'bspline.preset.circle': 'Circle',
  'bspline.preset.ellipse': 'Ellipse',
  'bspline.basis': "Basis functions N_i,p(u) by Cox–de Boor; the selected point's is highlighted",
  'bspline.step.evaluate': "3. Evaluate: de Boor's algorithm",
  'bspline.parameter': 'u along the domain',
  'bspline.span':
    'u = {u} lies in span {span}: u{span} ≤ u < u{next}. De Boor starts from P{first} … P{span} and makes p(p+1)/2 = {count} affine combinations d_j^r = (1 − α) d_(j−1)^(r−1) + α d_j^(r−1), α = (u − u_j)/(u_(j+p+1−r) − u_j).',
  'bspline.rationalSteps':
    'The weights make the curve rational: each step combines the homogeneous points (w x, w y, w), and C(u) is the last one divided by its w.',
  'bspline.step.draw': '4. Draw: Bézier spans and the Hermite coefficients',
  'bspline.bezier': 'Inserting every inner knot until it is there p times (Boehm) splits the curve into {count} Bézier spans.',
  'bspline.insert': 'Insert the knot u (Boehm): the same curve, one more control point',
  'bspline.hermite': "Each span in the course's form a0 + a1 ū + a2 ū² + a3 ū³, ū = (u − u_k)/h: the numbers of the coefficients panel.",
  'bspline.hermiteNone': 'The Hermite coefficients a0..a3 are those of a cubic with every weight 1 (a rational span is not a polynomial).',
  'bspline.spanColumn': 'Span',
  'bspline.mode': 'The points are',
  'bspline.mode.control': 'control points',
  'bspline.mode.interpolate': 'data points: the cubic B-spline through them',
  'bspline.end': 'End condition',
  'bspline.interpolateSettings':
    'Through the points, the curve is a cubic with knots of its own and every weight 1: choose “control points” to set the degree, the knots and the weights.',
  'bspline.bridge.closed': 'The B-spline through the points is made for an open curve: open the curve, or choose “control points”.',
  'bspline.bridge.heading': 'The bridge to the course: the C² spline is a cubic B-spline',
  'bspline.bridge.lead':
    'The {count} points are data points Q_0 … Q_{{last}} at the curve’s knots u_i ({knots}). The cubic B-spline through them has the knot vector {vector}: u_0 and u_{n−1} four times, every other u_i once, and {controls} control points. P_0 = Q_0 and P_{{controlLast}} = Q_{{last}} (a clamped end passes through its control point); P_1 … P_{{unknownLast}} solve the tridiagonal system below.',
  'bspline.bridge.leadNotAKnot':
    'The {count} points are data points Q_0 … Q_{{last}} at the curve’s knots u_i ({knots}). The not-a-knot cubic B-spline through them leaves u_1 and u_{n−2} out of its knot vector, {vector}, so that it is one cubic on [u_0, u_2] and on [u_{n−3}, u_{n−1}], and has {controls} control points. P_0 = Q_0 and P_{{controlLast}} = Q_{{last}}; P_1 … P_{{unknownLast}} solve the tridiagonal system below.',
  'bspline.bridge.rows.natural':
    'Row 0: C″(u_0) = 0. Row i from 1 to n−2: C(u_i) = N_{i,3}(u_i) P_i + N_{i+1,3}(u_i) P_{i+1} + N_{i+2,3}(u_i) P_{i+2} = Q_i, since only three basis functions are not 0 at a simple knot. Row n−1: C″(u_{n−1}) = 0. The known P_0 and P_{n+1} move to the right-hand side.',
  'bspline.bridge.rows.clamped':
    'Row 0: C′(u_0) = m_0, the curve’s clamped end slope. Row i from 1 to n−2: C(u_i) = N_{i,3}(u_i) P_i + N_{i+1,3}(u_i) P_{i+1} + N_{i+2,3}(u_i) P_{i+2} = Q_i, since only three basis functions are not 0 at a simple knot. Row n−1: C′(u_{n−1}) = m_{n−1}. The known P_0 and P_{n+1} move to the right-hand side.',
  'bspline.bridge.rows.notAKnot':
    'Row i: C(u_{i+1}) = Q_{i+1}, three basis functions at a simple knot. The first and the last row have four, as the Hermite not-a-knot rows do: subtracting a multiple of the next (or the previous) row removes the fourth. The known P_0 and P_{n−1} move to the right-hand side.',
  'bspline.bridge.systemLabel': 'The tridiagonal system of the control points',
  'bspline.bridge.window': 'Rows {first} to {last} of {count}: select a point on the canvas to see the rows near it.',
  'bspline.bridge.functionKnots': 'u_i = x_i, a function y(x)',
  'bspline.bridge.control': 'Its control points (the dashed polygon on the canvas):',
  'bspline.bridge.useControl': 'Make these the control points',
  'bspline.bridge.compare':
    'Interval by interval, the B-spline’s a0..a3 (its Bézier spans, every u_i a knot) beside those of the Hermite methods’ {method} of the same points and knots:',
  'bspline.bridge.compareLabel': 'The B-spline’s coefficients beside the Hermite spline’s',
  'bspline.bridge.intervalColumn': 'Interval',
  'bspline.bridge.curveColumn': 'Curve',
  'bspline.bridge.differenceColumn': 'Largest |Δ|',
  'bspline.bridge.bspline': 'B-spline',
  'bspline.bridge.same':
    'The largest difference over every coefficient is {difference}: the B-spline is the {method}, number for number, to the rounding of floating point.',
  'bspline.bridge.differs': 'The largest difference over every coefficient is {difference}: beyond rounding, the two curves differ.',
  'bspline.system.rowHint': 'Row i: one condition on the curve at a knot (the rows are explained above)',
  'bspline.system.column': 'Column {j}: the coefficient of P{j}',
  'bspline.system.entry': 'A[{i}][{j}]: the coefficient of P{j} in row {i}',
  'bspline.system.equation':
    'The unknown control point and the right-hand sides d_x and d_y (the same matrix with d_y gives its y); hover a row for the solved point',
  'bspline.system.solved': 'solved: P{index} = ({x}, {y})',
  'forms.title': 'Forms of one cubic',
  'forms.intro':
    'The cubic of one interval written three ways: by its end points and slopes (the Hermite form), by its coefficients (the power form) and by four control points (the Bézier form). A basis matrix turns one form into another. The knots enter through h_i: the slopes m are per unit of u, while ū runs from 0 to 1.',
  'forms.intervalLabel': 'Interval',
  'forms.intervalRange': 'from P_{{from}} to P_{{to}}',
  'forms.contentLabel': 'The forms of the interval (a wide matrix scrolls sideways)',
  'forms.hermiteHeading': 'Hermite form',
  'forms.hermiteText': 'The two end points and the slopes dP/du there, as the slope method computed them.',
  'forms.powerHeading': 'Power form',
  'forms.powerText':
    'P(ū) = a_0 + a_1 ū + a_2 ū² + a_3 ū³. The Hermite matrix M_H turns the Hermite form into the coefficients (the Coefficients panel lists them for every interval):',
  'forms.bezierHeading': 'Bézier form',
  'forms.bezierText':
    'P(ū) = (1 − ū)³ B_0 + 3(1 − ū)²ū B_1 + 3(1 − ū)ū² B_2 + ū³ B_3. The inner control points lie a third of h_i m along the tangents:',
  'forms.bezierToPowerText': 'and back to the coefficients with a matrix that is the same for every interval:',
  'forms.casteljauHeading': 'De Casteljau at ū',
  'forms.casteljauText':
    'Cut each leg of the control polygon at ū, then each leg of the new points, until one point is left: it is P(ū). The canvas draws the construction while this panel is open.',
  'forms.ubarLabel': 'ū, where the de Casteljau construction cuts the legs',
  'forms.bsplineHeading': 'Uniform cubic B-spline',
  'forms.bsplineText':
    'An approximating curve on the same points: C² everywhere, it passes near the points, not through them. Its piece beside interval {interval} is drawn by the four points P_{{first}} to P_{{last}}, and the 1/3, 2/3 rule gives its Bézier points (choose it in “Compare with” under the canvas to see it drawn):',
  'forms.bsplineNone': 'An open B-spline has no piece beside the first or the last interval: choose an interval from 1 to {last}.',
  'forms.bsplineFewPoints': 'An open uniform B-spline needs at least 4 points; this curve has {count}.',
  'forms.casteljauLabel': 'de Casteljau at ū = {ubar}',

  // views/assignment, views/export/assignment-section.ts: an assignment
  'assignment.heading': 'Assignment',
  'assignment.progress': '{done} of {total} done, {correct} right. Score: {score} %.',
  'assignment.listLabel': 'The items of the assignment',
  'assignment.item': '{index}. {kind}: {status}',
  'assignment.itemWeighted': '{index}. {kind} (weight {weight}): {status}',
  'assignment.status.not-started': 'not started',
  'assignment.status.open.one': '1 attempt left',
  'assignment.status.open.other': '{left} attempts left',
  'assignment.status.right': 'right',
  'assignment.status.out-of-attempts': 'out of attempts',
  'assignment.shown': 'Item {index} of {total}.',
  'assignment.previous': 'Previous',
  'assignment.next': 'Next',
  'assignment.studentPrompt':
    'Each student has their own numbers in this assignment: type your name (or the identifier your course gives you) to start. Use the same one each time you come back.',
  'assignment.studentLabel': 'Your name',
  'assignment.studentStart': 'Start',
  'assignment.studentIs': 'The numbers of {student}.',
  'assignment.summaryTitle': 'Summary',
  'assignment.finished': 'Every item is done: {correct} of {total} right, a score of {score} %.',
  'assignment.summaryItem': '{index}. {kind}: {outcome}',
  'assignment.summaryRight': 'Right, in {attempts} of {allowed} attempts.',
  'assignment.summaryOut': 'Not right in {allowed} attempts.',
  'assignment.summarySlip': 'Your last answer: {slip}',
  'assignment.workedStep': 'Show the worked step',
  'shareAssignment.title': 'Make an assignment',
  'shareAssignment.intro':
    'Several exercises, one score. Add the exercise made above as an item (as many as you like), put the items in order and weigh them: the students see them in this order, and the score is the weighted share of the items right.',
  'shareAssignment.add': 'Add this exercise',
  'shareAssignment.empty': 'No item yet: make an exercise above and add it.',
  'shareAssignment.full': 'An assignment has at most {max} items.',
  'shareAssignment.up': 'Move up',
  'shareAssignment.down': 'Move down',
  'shareAssignment.remove': 'Remove',
  'shareAssignment.weight': 'Weight of item {index}',
  'shareAssignment.itemPreview': '{index}. {prompt}',
  'shareAssignment.perStudent': ' Each student gets their own seeds (from the name they type, or the LMS’s learner id)',
  'shareAssignment.sharedCurve': 'A curve the items share (its seed; empty: each item its own)',
  'shareAssignment.sharedCurveNote':
    'With a shared curve, the coefficient, the system row and the Thomas step are asked of one spline (the natural, clamped or not-a-knot curve the system-row exercise of that seed has); each item’s seed draws what it asks.',
  'shareAssignment.link': 'Link to the assignment',
  'shareAssignment.element': 'Element for a course page',
  'shareAssignment.copyLink': 'Copy the link',
  'shareAssignment.copyElement': 'Copy the element',
  'shareAssignment.keyTitle': 'Answer key',
  'shareAssignment.keyItem': '{index}. {answer}',
  'shareAssignment.keyPerStudent':
    'Each student has their own seeds: this key is for the seeds as written. The command line prints a student’s (npm run exercise -- --assignment … --student NAME).',
  'shareAssignment.pick': 'the choice {choices}',
  'shareAssignment.goal': 'a curve that meets the goal, e.g. {solution}',
  'shareAssignment.print': 'Print the key',
  'shareAssignment.csv': 'Download the key (CSV)',
  'shareAssignment.latex': 'Download the sheet and key (LaTeX)',
  'exercise.slip.degree-below': 'This is N_{i,p-1}(u): the recursion stopped one degree short of p.',
  'exercise.slipHint.degree-below':
    'N_{i,p}(u) = (u - u_i)/(u_{i+p} - u_i) N_{i,p-1}(u) + (u_{i+p+1} - u)/(u_{i+p+1} - u_{i+1}) N_{i+1,p-1}(u), from N_{j,0} up to degree p.',
  'exercise.slip.left-term-only': 'This is the first term of the recursion alone: the term of N_{i+1,p-1} is left out.',
  'exercise.slipHint.left-term-only':
    'N_{i,p}(u) = (u - u_i)/(u_{i+p} - u_i) N_{i,p-1}(u) + (u_{i+p+1} - u)/(u_{i+p+1} - u_{i+1}) N_{i+1,p-1}(u), from N_{j,0} up to degree p.',
  'exercise.slip.right-term-only': 'This is the second term of the recursion alone: the term of N_{i,p-1} is left out.',
  'exercise.slipHint.right-term-only':
    'N_{i,p}(u) = (u - u_i)/(u_{i+p} - u_i) N_{i,p-1}(u) + (u_{i+p+1} - u)/(u_{i+p+1} - u_{i+1}) N_{i+1,p-1}(u), from N_{j,0} up to degree p.',
  'exercise.slip.neighbour-basis': 'This is the value of the neighbouring basis function, N_{i-1,p} or N_{i+1,p}: check the index.',
  'exercise.slipHint.neighbour-basis': 'N_{i,p} is nonzero on [u_i, u_{i+p+1}); counting starts at 0.',
  'exercise.slip.alpha-complement': 'This is 1 - α for α, with the point to match: α is measured from u_j, the left knot.',
  'exercise.slipHint.alpha-complement': 'α = (u - u_j)/(u_{j+p+1-r} - u_j) and d_j^r = (1 - α) d_{j-1}^{r-1} + α d_j^{r-1}.',
  'exercise.slip.points-swapped':
    'α is right, but the two weights are on the wrong points: 1 - α goes with d_{j-1}^{r-1}, α with d_j^{r-1}.',
  'exercise.slipHint.points-swapped': 'α = (u - u_j)/(u_{j+p+1-r} - u_j) and d_j^r = (1 - α) d_{j-1}^{r-1} + α d_j^{r-1}.',
  'exercise.slip.level-left-out': 'This α uses the denominator of level 1, u_{j+p+1} - u_j; at level r it is u_{j+p+1-r} - u_j.',
  'exercise.slipHint.level-left-out': 'α = (u - u_j)/(u_{j+p+1-r} - u_j) and d_j^r = (1 - α) d_{j-1}^{r-1} + α d_j^{r-1}.',
  'exercise.slip.denominator-left-out': 'This is the weighted sum Σ N_j w_j x_j, not divided by Σ N_j w_j.',
  'exercise.slipHint.denominator-left-out': 'C(u) = Σ N_j w_j P_j / Σ N_j w_j, with the new w_i in both sums.',
  'exercise.slip.weight-unchanged': 'This is the point before the change: the new weight w_i is not in the sums.',
  'exercise.slipHint.weight-unchanged': 'C(u) = Σ N_j w_j P_j / Σ N_j w_j, with the new w_i in both sums.',
  'exercise.slip.neighbour-weight': 'This puts the new weight on the neighbouring control point, P_{i-1} or P_{i+1}: check the index.',
  'exercise.slipHint.neighbour-weight': 'Change w_i of P_i only; the other weights stay.',
  'url.exerciseTargetBSpline': 'The setting {name} names a target, but a {kind} exercise draws its own from the seed.',
  'exercise.kind.basis-value': 'A B-spline basis function',
  'exercise.kind.de-boor-step': "A step of de Boor's algorithm",
  'exercise.kind.weight-effect': "A weight's effect (NURBS)",
  'exercise.prompt.basisValue':
    'Give N_{{index},{degree}}({u}), the basis function of degree {degree} on this knot vector, by the Cox–de Boor recursion.',
  'exercise.prompt.deBoorStep':
    "On this B-spline of degree {degree}, de Boor's algorithm at u = {u} runs on span k = {span}. Give α_{{index},{level}} and the point d_{{index}}^{{level}} = (1 − α) d_{{previous}}^{{below}} + α d_{{index}}^{{below}}.",
  'exercise.prompt.weightEffect':
    'On this NURBS of degree {degree}, the weight w_{{index}} of P_{{index}} becomes {weight}; the other weights stay. Give the {axis} coordinate of the new point C({u}).',
  'exercise.bspline.knots': 'Knot vector: ({knots}).',
  'exercise.bspline.weights': 'Weights: ({weights}).',
  'exercise.deBoorEntry.alpha': 'α_{{index},{level}}',
  'exercise.deBoorEntry.x': 'x of d_{{index}}^{{level}}',
  'exercise.deBoorEntry.y': 'y of d_{{index}}^{{level}}',
  'exercise.formula.basis':
    'N_{i,p}(u) = (u - u_i)/(u_{i+p} - u_i) N_{i,p-1}(u) + (u_{i+p+1} - u)/(u_{i+p+1} - u_{i+1}) N_{i+1,p-1}(u), from N_{j,0}(u) = 1 on [u_j, u_{j+1}), 0 elsewhere.',
  'exercise.formula.deBoor': 'α = (u - u_j)/(u_{j+p+1-r} - u_j) and d_j^r = (1 - α) d_{j-1}^{r-1} + α d_j^{r-1}, for x and y alike.',
  'exercise.formula.rational':
    "C(u) = Σ N_j w_j P_j / Σ N_j w_j over the p + 1 basis functions of u's span, with the new weight in both sums.",
  'stepper.bspline.stage.1': 'Degree and knots',
  'stepper.bspline.stage.2': 'Control points and weights',
  'stepper.bspline.stage.3': "De Boor's algorithm",
  'stepper.bspline.stage.4': 'Draw',
  'stepper.bspline.note': 'The B-spline panel is open: the stepper walks its B-spline, with de Boor at its u.',
  'stepper.bspline.knots.title': 'Degree {degree} and {count} knots',
  'stepper.bspline.knots.intro':
    'A B-spline of degree p = {degree} on n = {points} control points needs n + p + 1 = {count} knots, which never decrease; the curve is drawn on the domain {domain}.',
  'stepper.bspline.knots.table':
    'The Cox–de Boor table of {basis} at u = {u}: at degree 0 a function is 1 on the span that holds u and 0 elsewhere, and each value of degree q comes from the two below it, {recursion}.',
  'stepper.bspline.knots.select': 'Select a control point on the canvas to see the table of its basis function here.',
  'stepper.bspline.control.title': 'The points of span {span}',
  'stepper.bspline.control.intro':
    'u = {u} lies in span k = {span}: there only the p + 1 = {count} basis functions {functions} are not 0, so only {points} pull on C(u).',
  'stepper.bspline.control.rational':
    'A rational curve is the projection of a polynomial B-spline in one more dimension: each point becomes its homogeneous point {homogeneous}, and de Boor runs on these.',
  'stepper.bspline.control.polynomial': 'Every weight is 1: de Boor runs on the points themselves, {start}.',
  'stepper.bspline.span.title': 'The span of u = {u}',
  'stepper.bspline.span.intro':
    "De Boor's algorithm finds the span k with {condition}, and starts from the p + 1 = {count} points of stage 2. Each of the p = {degree} levels makes one point fewer, each new point an affine combination of two neighbours: {total} combinations in all.",
  'stepper.bspline.combination.title': 'Level r = {level}, point j = {index}',
  'stepper.bspline.combination.intro':
    'At level r = {level}, {alpha} measures where u lies between the knots {left} and {right}; the new point {point} divides the leg from {from} to {to} in that ratio.',
  'stepper.bspline.combination.homogeneous': 'The points are homogeneous, (w x, w y, w): the weight is combined like the coordinates.',
  'stepper.bspline.result.title': 'The point C(u)',
  'stepper.bspline.result.polynomial': 'After p = {degree} levels one point is left, {last}: it is the point of the curve at u.',
  'stepper.bspline.result.rational':
    'After p = {degree} levels one homogeneous point is left, {last}: dividing its coordinates by its weight W projects it back onto the plane, onto the curve.',
  'stepper.bspline.draw.title': 'The curve, span by span',
  'stepper.bspline.draw.intro':
    'On each of its {spans} spans of positive length the curve is one piece of degree {degree}, polynomial or, with weights, rational; the canvas samples each span. Move u in the B-spline panel to follow the construction there.',
} as const;

/** A language's messages: every key of the English catalogue, no other. */
export type Catalogue = Readonly<Record<keyof typeof en, string>>;
