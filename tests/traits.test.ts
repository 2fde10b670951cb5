/**
 * The Jupyter widget's traits (web/src/state/traits.ts): the names the Python class declares; a
 * state's traits applied to another state give back the first state's curve, exactly; one trait changes its one field; JSON values of the
 * wrong kind, unknown traits and values the URL codec rejects come back as sentences.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { DEFAULT_STATE, type EditorState } from '../web/src/state/state';
import { applyTraits, TRAIT_NAMES, traitsOf } from '../web/src/state/traits';
import { stateWith } from './state-fixture';

/** The widget's Python class, whose synced traits are the traits both ways and the results. */
const PYTHON_WIDGET = new URL('../python/src/spline_lab/widget.py', import.meta.url);
/** The read-only traits the front end fills from each frame (widget.ts's ResultTraits). */
const RESULT_TRAITS = ['coefficients', 'slopes', 'system', 'error'];
/** The widget's own options (app/widget.ts reads them when a view is shown), which no state carries. */
const OPTION_TRAITS = ['welcome'];

/** `applyTraits`'s state, failing the test with its message if there is none. */
function applied(state: EditorState, traits: Record<string, unknown>): EditorState {
  const result = applyTraits(state, traits);
  if (!result.ok) throw new Error(result.message);
  return result.state;
}

/** applyTraits's message, failing the test if the traits were accepted. */
function rejection(traits: Record<string, unknown>): string {
  const result = applyTraits(DEFAULT_STATE, traits);
  if (result.ok) throw new Error(`accepted ${JSON.stringify(traits)}`);
  return result.message;
}

/** A state unlike DEFAULT_STATE in every field the traits carry, with numbers that have no short decimal. */
const CUSTOM: EditorState = stateWith({
  points: [
    [0.1 + 0.2, -1 / 3],
    [1, 2],
    [Math.PI, 1e-7],
  ],
  closed: true,
  family: 'cardinal',
  tension: 0.3,
  end: 'clamped',
  endSlopes: [
    [2, -1],
    [0.5, 0.25],
  ],
  parametrization: 'custom',
  alpha: 0.75,
  knots: [0, 1.5, 2, 3.25],
  panels: ['stepper', 'points'],
});

describe('widget traits', () => {
  test('the traits are the ones the Python package declares, in its order, besides the results', () => {
    // The public traits of the SplineLab class (a private one, as _front_end, is the widget's own).
    const widgetClass = readFileSync(PYTHON_WIDGET, 'utf8').split(/^class SplineLab\b/m)[1] ?? '';
    const declared = [...widgetClass.matchAll(/^ {4}([a-z]\w*) = traitlets\.\w+\(/gm)].map((match) => match[1]);
    expect(declared.filter((name) => !RESULT_TRAITS.includes(name as string) && !OPTION_TRAITS.includes(name as string))).toEqual(
      TRAIT_NAMES,
    );
  });

  test("a state's traits, through JSON, rebuild its curve exactly on another state", () => {
    const traits = JSON.parse(JSON.stringify(traitsOf(CUSTOM))) as Record<string, unknown>;
    const rebuilt = applied(DEFAULT_STATE, traits);
    expect(traitsOf(rebuilt)).toEqual(traitsOf(CUSTOM));
    expect(rebuilt.curve.points[0]).toEqual([0.1 + 0.2, -1 / 3]);
    expect(rebuilt.view.selectedPoint).toBe(DEFAULT_STATE.view.selectedPoint);
  });

  test('one trait changes its one field (method is the family, end the end condition)', () => {
    expect(applied(DEFAULT_STATE, { method: 'cardinal' })).toEqual(stateWith({ family: 'cardinal' }));
    expect(applied(DEFAULT_STATE, { end: 'not-a-knot' })).toEqual(stateWith({ end: 'not-a-knot' }));
    expect(applied(DEFAULT_STATE, { tension: 0.5 })).toEqual(stateWith({ tension: 0.5 }));
    expect(
      applied(DEFAULT_STATE, {
        end_slopes: [
          [0, 1],
          [1, 0],
        ],
      }).curve.endSlopes,
    ).toEqual([
      [0, 1],
      [1, 0],
    ]);
  });

  test('points as pairs set the points; the computed knots follow their count', () => {
    const state = applied(DEFAULT_STATE, {
      points: [
        [0, 0],
        [1, 2],
        [3, 1],
      ],
    });
    expect(state.curve.points).toEqual([
      [0, 0],
      [1, 2],
      [3, 1],
    ]);
    expect(state.curve.knots).toEqual([0, 1, 2]);
  });

  test("knots are the custom ones: empty for a computed parametrization, and empty knots keep the state's", () => {
    expect(traitsOf(DEFAULT_STATE).knots).toEqual([]);
    expect(traitsOf(CUSTOM).knots).toEqual(CUSTOM.curve.knots);
    expect(applied(CUSTOM, { knots: [] }).curve.knots).toEqual(CUSTOM.curve.knots);
    expect(applied(DEFAULT_STATE, { parametrization: 'custom', knots: [0, 2, 3, 5, 9] }).curve.knots).toEqual([0, 2, 3, 5, 9]);
  });

  test("bspline_interpolate is interpolate mode's end condition, or 'off'", () => {
    expect(traitsOf(DEFAULT_STATE).bspline_interpolate).toBe('off');
    const interpolating = applied(DEFAULT_STATE, { bspline_interpolate: 'clamped' });
    expect(interpolating.curve.bspline.interpolate).toBe('clamped');
    expect(traitsOf(interpolating).bspline_interpolate).toBe('clamped');
    expect(applied(interpolating, { bspline_interpolate: 'off' }).curve.bspline.interpolate).toBeNull();
  });

  test('an unknown trait, a value of another kind and a value the codec rejects are named', () => {
    expect(rejection({ colour: 'red' })).toBe(`Spline Lab has no trait "colour" (known: ${TRAIT_NAMES.join(', ')}).`);
    expect(rejection({ points: { x: 1 } })).toBe('The trait "points" cannot be {"x":1}.');
    expect(rejection({ closed: null })).toBe('The trait "closed" cannot be null.');
    expect(rejection({ method: 'spline' })).toMatch(/"method" must be one of finite-difference, cardinal, natural/);
    expect(rejection({ tension: 2 })).toMatch(/tension/i);
    expect(rejection({ parametrization: 'custom', knots: [0, 1] })).toMatch(/"knots" needs 5 values/);
  });
});
