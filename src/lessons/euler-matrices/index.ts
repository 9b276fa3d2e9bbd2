/**
 * `#/euler-matrices`, §3 of the paper: §3.1 R_x, R_y, R_z and the axis–angle quaternion, §3.2
 * Euler angles to a rotation matrix, §3.3 the comparison. One {@link EulerState} drives the
 * airplane, the controls and every panel; `update()` is the only way it changes. The reading
 * column is lesson.md (its panels and placements are declared in parts.ts).
 */
import { mountEquationPanels } from '../../ui/equation-panel';
import { mountLessonText } from '../../ui/lesson-text';
import { linkNote } from '../../ui/notice';
import type { LessonContext, MountedLesson } from '../types';
import { setText } from '../../ui/text';
import {
  createAxisAngleControls,
  createMatricesControls,
  createModelControls,
  type ControlsView,
  type Source,
} from './controls';
import { keyPanels, signedAxisAngle } from './equations';
import { drawExample180 } from './example';
import { parts } from './parts';
import { stageDescription, statusText } from './readout';
import { createEulerScene } from './scene';
import { figureOf } from './figure';
import {
  STEP_MAX,
  angleNamesOf,
  angleNamesSchema,
  appliedOf,
  positionalOf,
  schema,
  withAngleNames,
  type EulerState,
} from './state';
import './style.css';

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url, reducedMotion } = context;
  const read = withAngleNames(url.read(schema), url.read(angleNamesSchema));
  let state: EulerState = read.state;
  const writeUrl = (s: EulerState): void => {
    url.write(schema, positionalOf(s));
    url.write(angleNamesSchema, angleNamesOf(s));
  };

  stage.setView([4.4, 2.9, 2.4]);
  const scene = createEulerScene(stage);

  // ---------------------------------------------------------------- the reading column
  const text = mountLessonText(slots.text, parts, state, { url });
  const inline: ControlsView[] = [
    createMatricesControls(text.controls('matrices'), state, (p) => update(p)),
    createAxisAngleControls(
      text.controls('axis-angle'),
      state,
      (p, source) => update(p, source),
      () => state,
    ),
  ];
  drawExample180(text.figure('example180'));

  // The E7 link stays on this page with the rest of the state: it sets θ and opens R_z as printed.
  const e7Link = slots.text.querySelector<HTMLAnchorElement>('a[data-link="e7"]');
  const openE7 = (event: MouseEvent): void => {
    event.preventDefault();
    update({ theta: 30 });
    const panel = text.panels('matrices')?.panel('s31-rz');
    panel?.setPrinted(true);
    panel?.element.scrollIntoView({
      block: 'center',
      behavior: context.reducedMotion ? 'auto' : 'smooth',
    });
  };
  e7Link?.addEventListener('click', openE7);

  // §3.3's table links to the live panels on this page: go there and keep the angles (the href,
  // for a new tab, opens the lesson at that panel with the defaults). The swapped order's link
  // also switches the swap on, so the ghost it describes is there.
  const openPanel = (event: MouseEvent): void => {
    const link = (event.target as Element).closest<HTMLAnchorElement>('a[data-panel]');
    if (!link) return;
    const panel = slots.text.querySelector<HTMLElement>(`[data-eq="${link.dataset.panel}"]`);
    if (!panel) return;
    event.preventDefault();
    if (link.dataset.panel === 'order' && !state.swap) update({ swap: true });
    panel.tabIndex = -1;
    panel.focus({ preventScroll: true });
    panel.scrollIntoView({ block: 'start', behavior: context.reducedMotion ? 'auto' : 'smooth' });
  };
  slots.text.addEventListener('click', openPanel);

  // ---------------------------------------------------------------- controls under the scene
  // Playback of the three turns: `made` runs from 0 to 3 (a turn a second), or, with reduced
  // motion, a whole turn at a time twice a second. The state keeps whole turns only.
  let made: number | null = null;
  let stopAnimation: (() => void) | null = null;
  const endPlay = (): void => {
    stopAnimation?.();
    stopAnimation = null;
    made = null;
    model.setPlaying(false);
  };
  const playTurns = (): (() => void) => {
    endPlay();
    made = 0;
    walked = true;
    update({ step: 0 });
    model.setPlaying(true);
    let held = 0;
    stopAnimation = stage.animate((dt) => {
      if (made === null) return false;
      if (reducedMotion) {
        held += dt;
        if (held < 0.5) return true;
        held = 0;
        made = Math.floor(made) + 1;
      } else {
        made = Math.min(STEP_MAX, made + dt);
      }
      if (made >= STEP_MAX) {
        endPlay();
        update({ step: STEP_MAX });
        return false;
      }
      const whole = Math.floor(made);
      if (whole !== state.step) update({ step: whole });
      else draw();
      return true;
    });
    return endPlay;
  };
  // Once the turns have been shown one by one, their frames stay as ghosts at the end too.
  let walked = state.step < STEP_MAX;
  // How an older link's angles were read: shown above the controls until something changes.
  const note = linkNote(slots.controls, read.note, 'euler-link-note');
  const model = createModelControls(
    slots.controls,
    state,
    (p) => update(p),
    () => state,
    {
      playTurns,
      typed: (patch) => update(patch, 'typed'),
    },
  );
  const key = mountEquationPanels(slots.keyPanels, keyPanels, state, {
    url,
    mode: 'substituted',
  });

  // ---------------------------------------------------------------- one state, every view
  /** The figure alone: every frame of the playback. */
  const draw = (): void => {
    scene.update(figureOf(state, made ?? state.step, walked));
    stage.requestRender();
  };

  const render = (): void => {
    const applied = appliedOf(state);
    const { axis, angle } = signedAxisAngle(applied);
    scene.update(figureOf(state, made ?? state.step, walked));
    text.update(state);
    key.update(state);
    setText(model.status, statusText(state, axis, angle));
    stage.describe(stageDescription(state, axis, angle));
    stage.element.dataset.modelMatrix = scene
      .modelMatrix()
      .map((v) => (Math.abs(v) < 5e-8 ? 0 : v).toFixed(7))
      .join(',');
    stage.requestRender();
  };

  const update = (patch: Partial<EulerState>, source: Source = 'other'): void => {
    // Stepping by hand stops a playback; a step set by the playback itself does not.
    if (made !== null && patch.step !== undefined && patch.step !== Math.floor(made)) endPlay();
    if (patch.step !== undefined && patch.step < STEP_MAX) walked = true;
    // New angles all at once (a reset, a typed rotation) or a new sequence start a new walk, once
    // the current one is over: mid-walk, the turns made so far keep their ghosts.
    else if (
      made === null &&
      (patch.step ?? state.step) >= STEP_MAX &&
      ('seq' in patch || ('phi' in patch && 'psi' in patch))
    )
      walked = false;
    state = { ...state, ...patch };
    writeUrl(state);
    note?.remove();
    model.set(state, patch, source);
    for (const view of inline) view.set(state, patch, source);
    render();
  };

  render();

  return {
    dispose() {
      endPlay();
      e7Link?.removeEventListener('click', openE7);
      slots.text.removeEventListener('click', openPanel);
      text.dispose();
      key.dispose();
      scene.dispose();
      model.dispose();
    },
  };
}
