/**
 * The audio trace's controls: what the pitch follows (y, x' or x''), Play (also S on the canvas,
 * through context.playAudioTrace), the previous and next interval (also [ and ] here), Stop. A
 * play samples the frame's solution (solution.sample, which reads it and solves nothing), makes the
 * schedule (audio-schedule.ts) and plays it (audio-player.ts) on one AudioContext, made on the
 * first play (a browser allows sound only after a click or a key). Nothing moves on screen while
 * it plays, so there is no motion for prefers-reduced-motion to stop.
 */

import { element, setText } from '../../ui/cells';
import type { Frame, View, ViewContext, ViewFactory } from '../../view/frame';
import { type PlayingTrace, playTrace } from './audio-player';
import type { TracedPart, TraceQuantity } from './audio-schedule';
import { TRACE_QUANTITIES, TRACE_SAMPLES_PER_INTERVAL, traceSchedule } from './audio-schedule';

/** What the pitch can follow, in the course's notation (the same in every language). */
const QUANTITY_NAMES: Readonly<Record<TraceQuantity, string>> = { y: 'y(u)', first: 'x′(u)', second: 'x″(u)' };

/** Seconds between asking for a trace and its start, so that the first ramp is not cut. */
const START_DELAY_SECONDS = 0.05;

export const createAudioView: ViewFactory = (root, context) => new AudioView(root, context);

class AudioView implements View {
  readonly #root: HTMLElement;
  readonly #context: ViewContext;
  readonly #quantity: HTMLSelectElement;
  readonly #status: HTMLElement;
  #frame: Frame | null = null;
  #audio: AudioContext | null = null;
  #playing: PlayingTrace | null = null;
  /** The interval the step buttons played last (null: none yet). */
  #interval: number | null = null;

  constructor(root: HTMLElement, context: ViewContext) {
    this.#root = root;
    this.#context = context;
    const { t } = context;
    this.#quantity = element('select', 'sl-audio__quantity');
    this.#quantity.dataset.testid = 'audio-quantity';
    for (const quantity of TRACE_QUANTITIES) {
      const option = element('option', null, QUANTITY_NAMES[quantity]);
      option.value = quantity;
      this.#quantity.append(option);
    }
    const button = (text: string, testId: string, onClick: () => void): HTMLButtonElement => {
      const created = element('button', 'sl-audio__button', text);
      created.type = 'button';
      created.dataset.testid = testId;
      created.addEventListener('click', onClick);
      return created;
    };
    const play = button(t('audio.play'), 'audio-play', () => this.#play({ kind: 'curve' }));
    play.title = t('audio.playHint');
    this.#status = element('p', 'sl-audio__status');
    this.#status.setAttribute('role', 'status');
    this.#status.dataset.testid = 'audio-status';
    const section = element(
      'section',
      // The panels' look (panel-shell.css), without their toggle.
      'sl-panel sl-audio',
      element('h2', 'sl-panel__heading', t('audio.heading')),
      element('p', 'sl-audio__intro', t('audio.intro')),
      element(
        'div',
        'sl-audio__controls',
        element('label', null, `${t('audio.quantityLabel')} `, this.#quantity),
        play,
        button(t('audio.previous'), 'audio-previous', () => this.#step(-1)),
        button(t('audio.next'), 'audio-next', () => this.#step(1)),
        button(t('audio.stop'), 'audio-stop', () => this.#stop(t('audio.stopped'))),
      ),
      element('p', 'sl-audio__keys', t('audio.keys')),
      this.#status,
    );
    section.addEventListener('keydown', (event) => {
      if (event.key !== '[' && event.key !== ']') return;
      event.preventDefault();
      this.#step(event.key === '[' ? -1 : 1);
    });
    root.replaceChildren(section);
    context.playAudioTrace.provide(() => this.#play({ kind: 'curve' }));
  }

  render(frame: Frame): void {
    this.#frame = frame;
  }

  destroy(): void {
    this.#context.playAudioTrace.provide(null);
    this.#playing?.stop();
    void this.#audio?.close();
    this.#root.replaceChildren();
  }

  /** Plays the interval before or after the one played last (the first or last at the start). */
  #step(direction: -1 | 1): void {
    const count = this.#frame?.solution.intervalCount ?? 0;
    if (count === 0) return;
    const next = this.#interval === null ? (direction > 0 ? 0 : count - 1) : Math.min(Math.max(this.#interval + direction, 0), count - 1);
    this.#interval = next;
    this.#play({ kind: 'interval', index: next });
  }

  #play(part: TracedPart): void {
    const frame = this.#frame;
    if (frame === null || !frame.hasValidCurve) {
      setText(this.#status, this.#context.t('audio.noCurve'));
      return;
    }
    if (typeof AudioContext === 'undefined') {
      setText(this.#status, this.#context.t('audio.noAudio'));
      return;
    }
    const quantity = this.#quantity.value as TraceQuantity;
    const samples = frame.solution.sample(TRACE_SAMPLES_PER_INTERVAL);
    const schedule = traceSchedule(samples, frame.solution.knots, quantity, part);
    if (schedule === null) {
      setText(this.#status, this.#context.t('audio.noCurve'));
      return;
    }
    this.#playing?.stop();
    this.#audio ??= new AudioContext();
    void this.#audio.resume();
    const playing = playTrace(this.#audio, schedule, this.#audio.currentTime + START_DELAY_SECONDS);
    this.#playing = playing;
    const { t } = this.#context;
    const name = QUANTITY_NAMES[quantity];
    const points = frame.solution.pointCount;
    setText(
      this.#status,
      part.kind === 'curve'
        ? t('audio.playingCurve', { quantity: name })
        : t('audio.playingInterval', {
            interval: part.index,
            from: `P${part.index}`,
            to: `P${(part.index + 1) % points}`,
            quantity: name,
          }),
    );
    void playing.ended.then(() => {
      if (this.#playing === playing) this.#playing = null;
    });
  }

  #stop(message: string): void {
    this.#playing?.stop();
    this.#playing = null;
    setText(this.#status, message);
  }
}
