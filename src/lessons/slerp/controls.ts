/**
 * The controls under the scene: play and the t slider, the trails shown, the shortest-path
 * switch, the flip of q₁, the method the model follows, the presets with their note, the one-line
 * readout, and the key editors. They show a {@link SlerpState} and report what the student does;
 * the lesson owns the state.
 */
import { negate, type Quat } from '../../math';
import { createButton, createSelect, createSlider, createToggle } from '../../ui/controls';
import { markPart } from '../../ui/embed-parts';
import { setAttr } from '../../ui/text';
import { fmt, lerpNorm } from './equations';
import { createKeyEditors } from './key-editors';
import {
  METHOD_COLORS,
  METHOD_LABELS,
  METHODS,
  PRESETS,
  type Method,
  type Preset,
  type SlerpState,
} from './state';

/** The t slider's step. */
export const T_STEP = 0.001;

export interface ControlActions {
  /** Play, or pause if playing. */
  togglePlay(): void;
  /** The student moved the t slider. */
  setT(t: number): void;
  /** The student chose a preset. */
  preset(preset: Preset): void;
  /** Any other change. */
  update(patch: Partial<SlerpState>): void;
  /** The state now (for the toggles that depend on it). */
  state(): SlerpState;
}

export interface SlerpControls {
  /** In order, for the controls slot. */
  readonly elements: readonly HTMLElement[];
  /** The one-line readout of t and lerp's norm; see {@link readoutText}. */
  readonly readout: HTMLElement;
  setPlaying(playing: boolean): void;
  setT(t: number): void;
  /** Shows what `patch` changed (`prev`: the state before it). */
  sync(state: SlerpState, patch: Partial<SlerpState>, prev: SlerpState): void;
  dispose(): void;
}

function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className: string,
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  node.className = className;
  node.append(...children);
  return node;
}

function sameQuat(a: Quat, b: Quat): boolean {
  return (
    Math.abs(a.w - b.w) + Math.abs(a.x - b.x) + Math.abs(a.y - b.y) + Math.abs(a.z - b.z) < 1e-9
  );
}

/** The readout's text: t, lerp's norm and what it does to the vector, and the followed method. */
export function readoutText(s: SlerpState): string {
  const n = lerpNorm(s);
  return `t = ${s.t.toFixed(3)} · lerp |q| = ${fmt(n)}, so q v q* is ${fmt(n * n)} × as long · the model follows ${METHOD_LABELS[s.follow]}`;
}

export function createControls(initial: SlerpState, actions: ControlActions): SlerpControls {
  const playButton = createButton('▶ Play', actions.togglePlay, 'control-toggle slerp-play');
  playButton.setAttribute('aria-pressed', 'false');
  playButton.dataset.testid = 'slerp-play';
  const tSlider = createSlider({
    label: 't',
    min: 0,
    max: 1,
    step: T_STEP,
    value: initial.t,
    format: (v) => v.toFixed(3),
    name: 't',
    onInput: actions.setT,
  });
  tSlider.input.dataset.testid = 'slerp-t';
  tSlider.element.classList.add('slerp-t');

  const methodToggles = new Map<Method, ReturnType<typeof createToggle>>();
  const methodRow = el('div', 'control-row slerp-methods');
  methodRow.setAttribute('role', 'group');
  methodRow.setAttribute('aria-label', 'Trails shown');
  for (const method of METHODS) {
    const toggle = createToggle({
      label: METHOD_LABELS[method],
      pressed: initial.show.includes(method),
      onChange: (on) => {
        const shown = actions.state().show;
        actions.update({ show: METHODS.filter((x) => (x === method ? on : shown.includes(x))) });
      },
    });
    toggle.element.classList.add('slerp-method-toggle');
    toggle.element.dataset.method = method;
    toggle.element.style.setProperty('--method', METHOD_COLORS[method]);
    toggle.element.prepend(el('span', 'slerp-swatch'));
    methodToggles.set(method, toggle);
    methodRow.append(toggle.element);
  }

  const shortestToggle = createToggle({
    label: 'Shortest path',
    pressed: initial.shortest,
    onChange: (shortest) => actions.update({ shortest }),
  });
  shortestToggle.element.dataset.testid = 'slerp-shortest';
  const flipButton = createButton('Flip q₁ → −q₁', () =>
    actions.update({ q1: negate(actions.state().q1) }),
  );
  flipButton.dataset.testid = 'slerp-flip';
  const follow = createSelect<Method>({
    label: 'The model follows',
    options: METHODS.map((value) => ({ value, label: METHOD_LABELS[value] })),
    value: initial.follow,
    onChange: (value) => actions.update({ follow: value }),
  });

  const presetRow = el('div', 'control-row slerp-presets');
  presetRow.setAttribute('role', 'group');
  presetRow.setAttribute('aria-label', 'Presets');
  const presetNote = el('p', 'slerp-preset-note');
  presetNote.setAttribute('role', 'status');
  const presetButtons = PRESETS.map((preset) => {
    const b = createButton(
      preset.label,
      () => {
        actions.preset(preset);
        presetNote.textContent = preset.note;
      },
      'control-toggle',
    );
    b.dataset.preset = preset.id;
    b.title = preset.note;
    presetRow.append(b);
    return { preset, b };
  });
  const syncPresets = (s: SlerpState): void => {
    for (const { preset, b } of presetButtons)
      setAttr(b, 'aria-pressed', String(sameQuat(preset.q0, s.q0) && sameQuat(preset.q1, s.q1)));
  };

  const readout = el('p', 'slerp-readout');
  readout.setAttribute('aria-live', 'off');

  const keys = createKeyEditors(initial, (key, q) => actions.update({ [key]: q }));
  keys.sync(initial);
  syncPresets(initial);

  return {
    // Each a part that an embed can leave out (`show=`); the preset note goes with its presets.
    elements: [
      markPart(el('div', 'control-row slerp-time', playButton, tSlider.element), 't', 't and Play'),
      markPart(methodRow, 'trails', 'Trails shown'),
      markPart(
        el('div', 'control-row slerp-switches', shortestToggle.element, flipButton, follow.element),
        'follow',
        'Shortest path and what the model follows',
      ),
      markPart(presetRow, 'presets', 'Presets'),
      markPart(presetNote, 'presets', 'Presets'),
      markPart(readout, 'readout', 'The angles read out'),
      markPart(keys.element, 'keys', 'The keys q₀ and q₁'),
    ],
    readout,
    setPlaying(playing) {
      playButton.textContent = playing ? '❚❚ Pause' : '▶ Play';
      playButton.setAttribute('aria-pressed', String(playing));
    },
    setT: (t) => tSlider.set(t),
    sync(s, patch, prev) {
      if (patch.q0 || patch.q1) {
        keys.sync(s);
        syncPresets(s);
      }
      if (patch.t !== undefined && patch.t !== prev.t) tSlider.set(s.t);
      if (patch.shortest !== undefined) shortestToggle.set(s.shortest);
      if (patch.show)
        for (const [method, toggle] of methodToggles) toggle.set(s.show.includes(method));
      if (patch.follow) follow.set(s.follow);
    },
    dispose: () => keys.dispose(),
  };
}
