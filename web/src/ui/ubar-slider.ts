/**
 * A slider for ū in [0, 1], the local parameter of an interval: a range input with its value
 * written beside it, in a label that starts with "ū". The stepper's step 4 and the Forms panel's
 * de Casteljau construction each have one; the view says what the slider sets.
 */
import type { Translator } from '../messages';
import { element, setText } from './cells';
import { formatNumber } from './format';

/** The slider's resolution. */
const UBAR_STEP = 0.01;

export class UbarSlider {
  /** The label holding "ū", the slider and its value: what the view places. */
  readonly element: HTMLLabelElement;
  readonly input: HTMLInputElement;
  readonly #output: HTMLOutputElement;

  /** A slider named `accessibleName` for screen readers, found by tests as `testId`; `onInput` gets each ū the student moves it to. */
  constructor(accessibleName: string, testId: string, onInput: (ubar: number) => void) {
    this.input = element('input', 'sl-ubar__input');
    this.input.type = 'range';
    this.input.min = '0';
    this.input.max = '1';
    this.input.step = String(UBAR_STEP);
    this.input.dataset.testid = testId;
    this.input.setAttribute('aria-label', accessibleName);
    this.input.addEventListener('input', () => onInput(Number(this.input.value)));
    this.#output = element('output', 'sl-ubar__value');
    this.element = element('label', 'sl-ubar', 'ū ', this.input, this.#output);
  }

  /** Shows ū on the slider and beside it, written for the language of `t`. */
  show(ubar: number, t: Translator): void {
    if (Number(this.input.value) !== ubar) this.input.value = String(ubar);
    setText(this.#output, t.number(formatNumber(ubar)));
  }
}
