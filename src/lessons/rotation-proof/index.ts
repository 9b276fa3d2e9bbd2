/**
 * Lesson `#/rotation-proof` (§2.2): Thm 2.2.1 (the polar form) and Thm 2.2.2, that R q = r q r*
 * turns q about u by 2θ when r = cos θ + u sin θ, followed through the paper's proof case by case
 * and line by line. The reading column is lesson.md; the case tabs and the step buttons decide what
 * the figure shows; every panel proves its line live. One {@link ProofState} drives the scene, the
 * controls, the readout, the double-cover plot and the panels.
 */
import { mountEquationPanels } from '../../ui/equation-panel';
import { mountLessonText } from '../../ui/lesson-text';
import { mountPanelDeck } from '../../ui/panel-deck';
import { createQuatField } from '../../ui/quat-field';
import type { LessonContext, MountedLesson } from '../types';
import { createLambdaControl, createProofControls, type KeepSlider } from './controls';
import { createCoverPlot } from './cover';
import { theoremView } from './equations';
import { parts } from './parts';
import { createReadout } from './readout';
import { createProofScene } from './scene';
import {
  CASES,
  STEP_COUNTS,
  fromLink,
  fromParams,
  schema,
  toParams,
  type ProofCase,
  type ProofState,
} from './state';
import { stepView } from './steps';
import './rotation-proof.css';

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url, embed, reducedMotion } = context;
  const read = fromLink(fromParams(url.read(schema)));
  let state: ProofState = read.state;

  stage.setView([4.1, 2.5, 3.0], [0, -0.2, 0.3]);
  const scene = createProofScene(stage);

  // The reading column (lesson.md): its panels follow the same state as the figure.
  const text = mountLessonText(slots.text, parts, state, { url });
  const polarField = createQuatField({
    label: 'p, any quaternion',
    value: state.p,
    digits: 6,
    maxPart: 1e6,
    validate: (p) =>
      p.w === 0 && p.x === 0 && p.y === 0 && p.z === 0
        ? 'p = 0 has no polar form: its length is 0, so θ and u are not defined. Type a quaternion that is not zero.'
        : null,
    onChange: (p) => set({ ...state, p }),
  });
  text.controls('polar').append(polarField.element);
  // λ for the panel on λr (erratum P7), beside it in the reading column.
  const lambda = createLambdaControl(state.lambda, {
    get: () => state.lambda,
    set: (value) => set({ ...state, lambda: value }),
  });
  text.controls('scale').append(lambda.element);
  const cover = createCoverPlot(text.figure('cover'));

  const controls = createProofControls(state, {
    get: () => state,
    set,
    animate: (frame) => stage.animate(frame),
    reducedMotion,
    linkNote: read.note,
  });
  slots.controls.append(controls.element);
  // Beside its text in the reading column; embedded, with no reading column, under the figure.
  (embed ? slots.controls : text.controls('walk')).prepend(controls.walk);
  // Every line of every case, one card each: a step then shows a card that is already laid out.
  const step = mountPanelDeck(controls.stepHost, {
    keys: CASES.flatMap((c) => Array.from({ length: STEP_COUNTS[c] }, (_, i) => `${c}-${i + 1}`)),
    keyOf: (s: ProofState) => `${s.case}-${Math.min(STEP_COUNTS[s.case], Math.max(1, s.step))}`,
    build: (s: ProofState, key: string) => {
      const [c, n] = key.split('-') as [ProofCase, string];
      return [stepView({ ...s, case: c, step: Number(n) })];
    },
    initial: state,
    panels: { url },
  });

  const readout = createReadout();
  slots.keyPanels.append(readout.element);
  // Embedded, with no reading column, the theorem's panel sits under the readout.
  const key = embed
    ? mountEquationPanels(readout.element, (s: ProofState) => [theoremView(s)], state, { url })
    : null;

  function render(keep?: KeepSlider): void {
    scene.update(state);
    text.update(state);
    step.update(state);
    key?.update(state);
    controls.show(state, keep);
    lambda.show(state.lambda);
    readout.update(state);
    cover.update(state);
  }

  function set(next: ProofState, keep?: KeepSlider): void {
    state = next;
    url.write(schema, toParams(state));
    render(keep);
  }

  if (read.note) url.write(schema, toParams(state));
  render();

  return {
    dispose() {
      controls.stop();
      text.dispose();
      step.dispose();
      key?.dispose();
      polarField.dispose();
      lambda.element.remove();
      scene.dispose();
      controls.element.remove();
      controls.walk.remove();
      readout.element.remove();
    },
  };
}
