/**
 * Lesson `#/rotation-proof` (§2.2): Thm 2.2.1 (the polar form) and Thm 2.2.2, that R q = r q r*
 * turns q about u by 2θ when r = cos θ + u sin θ, followed through the paper's proof case by case.
 * The reading column is lesson.md; the case selector decides what the figure shows; every panel
 * proves its step live. One {@link ProofState} drives the scene, the controls, the readout and the
 * panels.
 */
import { mountEquationPanels } from '../../ui/equation-panel';
import { mountLessonText } from '../../ui/lesson-text';
import type { LessonContext, MountedLesson } from '../types';
import { createProofControls, type KeepSlider } from './controls';
import { theoremView } from './equations';
import { parts } from './parts';
import { createReadout } from './readout';
import { createProofScene } from './scene';
import { schema, type ProofState } from './state';
import './rotation-proof.css';

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url, embed } = context;
  let state: ProofState = url.read(schema);

  stage.setView([4.1, 2.5, 3.0], [0, -0.2, 0.3]);
  const scene = createProofScene(stage);

  // The reading column (lesson.md): its panels follow the same state as the figure.
  const text = mountLessonText(slots.text, parts, state, { url });

  const controls = createProofControls(state, {
    get: () => state,
    set,
    animate: (frame) => stage.animate(frame),
  });
  slots.controls.append(controls.element);

  const readout = createReadout();
  slots.keyPanels.append(readout.element);
  // Embedded, with no reading column, the theorem's panel sits under the readout.
  const key = embed
    ? mountEquationPanels(readout.element, (s: ProofState) => [theoremView(s)], state, { url })
    : null;

  function render(keep?: KeepSlider): void {
    scene.update(state);
    text.update(state);
    key?.update(state);
    controls.show(state, keep);
    readout.update(state);
  }

  function set(next: ProofState, keep?: KeepSlider): void {
    state = next;
    url.write(schema, state);
    render(keep);
  }

  render();

  return {
    dispose() {
      controls.stop();
      text.dispose();
      key?.dispose();
      scene.dispose();
      controls.element.remove();
      readout.element.remove();
    },
  };
}
