/**
 * `#/euler-matrices`, §3 of the paper: §3.1 R_x, R_y, R_z and the axis–angle quaternion, §3.2
 * Euler angles to a rotation matrix, §3.3 the comparison. One {@link EulerState} drives the
 * airplane, the controls and every panel; `update()` is the only way it changes. The reading
 * column is lesson.md (its panels and placements are declared in parts.ts).
 */
import { mountEquationPanels } from '../../ui/equation-panel';
import { mountLessonText } from '../../ui/lesson-text';
import type { LessonContext, MountedLesson } from '../types';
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
import { appliedOf, schema, type EulerState } from './state';
import './style.css';
import { setText } from '../../ui/text';

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url } = context;
  let state: EulerState = url.read(schema);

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

  // ---------------------------------------------------------------- controls under the scene
  const model = createModelControls(slots.controls, state, (p) => update(p));
  const key = mountEquationPanels(slots.keyPanels, keyPanels, state, {
    url,
    mode: 'substituted',
  });

  // ---------------------------------------------------------------- one state, every view
  const render = (): void => {
    const applied = appliedOf(state);
    const { axis, angle } = signedAxisAngle(applied);
    scene.update({ applied, axis, angle });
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
    state = { ...state, ...patch };
    url.write(schema, state);
    model.set(state, patch, source);
    for (const view of inline) view.set(state, patch, source);
    render();
  };

  render();

  return {
    dispose() {
      e7Link?.removeEventListener('click', openE7);
      text.dispose();
      key.dispose();
      scene.dispose();
      model.dispose();
    },
  };
}
