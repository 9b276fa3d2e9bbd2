/**
 * Lesson `#/cross-product` (§2.2): the product of two pure quaternions splits into minus their dot
 * product (Eq 2) and their cross product (Eq 3), so qr = −q·r + q×r (Eq 4). The scene shows q, r,
 * their parallelogram and q × r perpendicular to both; the panels prove each equation live, with
 * E6 (the sign of k in Eq 3) corrected and the pure-quaternion preconditions of Eq 2 and Eq 4.
 *
 * The reading column is `lesson.md` (its panels are declared in ./parts); this file wires one
 * {@link CrossState} to the scene, the controls (./controls), the readout (./readout) and the text.
 */
import { eq3, eq4 } from '../../equations';
import { vec3 } from '../../math';
import { markPart } from '../../ui/embed-parts';
import { mountEquationPanels, type EquationPanels } from '../../ui/equation-panel';
import { mountLessonText } from '../../ui/lesson-text';
import type { LessonContext, MountedLesson } from '../types';
import { createCrossControls } from './controls';
import { parts } from './parts';
import { createReadout } from './readout';
import { createCrossScene } from './scene';
import { COMPONENT_MAX, COMPONENT_MIN, quatQ, quatR, schema, type CrossState } from './state';
import './cross-product.css';

/** The key panels an embedded view shows beside the readout, with no reading column. */
const embedPanels = (s: CrossState) => [eq3(quatQ(s), quatR(s)), eq4(quatQ(s), quatR(s))];

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url, embed } = context;
  let state: CrossState = url.read(schema);

  stage.setView([3.6, 2.7, 2.3], [0.2, 0.2, 0.35]);
  // A dragged tip lands on the sliders' grid (steps of 0.1, within their range), so the figure,
  // the sliders, the panels and the link agree on every number.
  const onSlider = (x: number): number =>
    Math.min(COMPONENT_MAX, Math.max(COMPONENT_MIN, Math.round(x * 10) / 10));
  const scene = createCrossScene(stage, (which, v) => {
    const next = vec3(onSlider(v.x), onSlider(v.y), onSlider(v.z));
    const now = state[which];
    if (next.x !== now.x || next.y !== now.y || next.z !== now.z) set({ ...state, [which]: next });
  });

  // The reading column is lesson.md; its panels follow the same state as the figure.
  const text = mountLessonText(slots.text, parts, state, { url });

  const controls = createCrossControls(state, () => state, set);
  slots.controls.append(controls.element);

  const readout = createReadout();
  const keyHost = document.createElement('div');
  keyHost.className = 'cp-key';
  keyHost.append(markPart(readout.element, 'values', 'The live values'));
  slots.keyPanels.append(keyHost);
  const keyPanels: EquationPanels<CrossState> | null = embed
    ? mountEquationPanels(keyHost, embedPanels, state, { url })
    : null;

  const render = (): void => {
    scene.update(state);
    text.update(state);
    keyPanels?.update(state);
    controls.show(state);
    readout.update(state);
  };

  function set(next: CrossState): void {
    state = next;
    url.write(schema, state);
    controls.setSliders(state);
    render();
  }

  render();

  return {
    dispose() {
      text.dispose();
      keyPanels?.dispose();
      scene.dispose();
      controls.element.remove();
      keyHost.remove();
    },
  };
}
