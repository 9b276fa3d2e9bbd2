/**
 * `#/slerp`: §4.2 and §4.2.1 of the paper. Two key orientations, the orientation between them by
 * four methods (slerp, nlerp, raw lerp, Euler angles) with the trails of a body-fixed vector, the
 * angle-against-t chart, Eq 5 and Eq 6 live, the long arc and its fix, and the paper's MATLAB
 * listing replayed number for number. The reading column is lesson.md (its live parts are in
 * parts.ts). One state; every view is redrawn from it by `render()`.
 */
import { markPart } from '../../ui/embed-parts';
import { mountEquationPanels } from '../../ui/equation-panel';
import { mountLessonText } from '../../ui/lesson-text';
import { createLiveViews } from '../../ui/rest';
import { setAttr, setText } from '../../ui/text';
import type { LessonContext, MountedLesson } from '../types';
import { createChart } from './chart';
import { createControls, readoutText, T_STEP } from './controls';
import {
  arcText,
  eq5Panel,
  eq6Panel,
  fmtDeg,
  keyPaths,
  takesLongArc,
  type KeyPaths,
} from './equations';
import { createMatlabView } from './matlab-view';
import { parts } from './parts';
import { buildChart, buildPath, effectiveKeys } from './paths';
import { createPlayback } from './playback';
import { createSceneView } from './scene';
import { fromUrl, METHOD_LABELS, schema, toUrl, type SlerpState } from './state';
import './slerp.css';

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url, reducedMotion } = context;
  let state: SlerpState = fromUrl(url.read(schema));

  stage.setView([4.1, 3.0, 2.6], [0, 0, 0.1]);
  const scene = createSceneView(stage);
  const chart = createChart();

  // Derived data: rebuilt when the keys or the switch change, not when t changes.
  let shown: KeyPaths | null = null;
  const rebuild = (): void => {
    const keys = keyPaths(state);
    if (keys === shown) return;
    shown = keys;
    const longArc = !state.shortest && effectiveKeys(state.q0, state.q1, true).dot < 0;
    const shortWay = longArc ? buildPath('slerp', state.q0, state.q1, true) : null;
    const label = longArc ? `${fmtDeg(keys.byMethod.get('slerp')!.sweptDeg)} the long way` : null;
    scene.setKeys(state.q0, state.q1);
    scene.setPaths(keys.paths, shortWay, label);
    chart.setData(buildChart(keys.paths), keys.paths);
  };

  // Controls under the scene, play and pause.
  const playback = createPlayback({
    stage,
    reducedMotion,
    t: () => state.t,
    frame: (t, numbers) => {
      state = { ...state, t };
      controls.setT(t);
      renderMotion();
      if (numbers) renderNumbers();
    },
    playing: (playing) => {
      controls.setPlaying(playing);
      if (playing) return;
      // Stop on a step of the t slider, so that the slider, the numbers and the link agree.
      // n / 1000 as the nearest double, not n × 0.001 (0.35000000000000003), which the link would
      // then carry in full.
      const perUnit = Math.round(1 / T_STEP);
      state = { ...state, t: Math.round(state.t * perUnit) / perUnit };
      controls.setT(state.t);
      renderT();
      stage.requestRender();
      url.write(schema, toUrl(state));
    },
  });
  const controls = createControls(state, {
    togglePlay: () => (playback.isPlaying ? playback.pause() : playback.play()),
    setT: (t) => {
      playback.pause();
      update({ t });
    },
    preset: (preset) => {
      playback.pause();
      update({
        q0: preset.q0,
        q1: preset.q1,
        shortest: preset.id === 'long-arc' ? false : state.shortest,
      });
    },
    update: (patch) => update(patch),
    state: () => state,
  });
  slots.controls.append(...controls.elements);

  // Key panels: the chart and the long-arc status.
  const arcStatus = document.createElement('p');
  arcStatus.className = 'slerp-arc-status';
  arcStatus.dataset.testid = 'slerp-arc-status';
  slots.keyPanels.append(
    markPart(chart.element, 'chart', 'The chart of angle against t'),
    arcStatus,
  );
  // Embedded, with no reading column, the section's two equations come with the chart.
  const key = context.embed
    ? mountEquationPanels(
        slots.keyPanels,
        (s: SlerpState) => [...eq5Panel(s), ...eq6Panel(s)],
        state,
        {
          url,
        },
      )
    : null;

  // The reading column (lesson.md): its panels and live numbers, and the MATLAB listing in it.
  const text = mountLessonText(slots.text, parts, state, { url });
  const matlab = createMatlabView({
    initial: { n: state.n, active: state.active },
    reducedMotion,
    onChange: (next) => update({ n: next.n, active: next.active }),
    exportOptions: () => ({ q0: state.q0, q1: state.q1, shortest: state.shortest }),
  });
  text.controls('matlab').append(matlab.element);

  // What is off screen (the chart, the readout) waits for the controls to rest, or to scroll
  // into view (see createLiveViews). Each made once: these run on every step of t.
  const views = createLiveViews();
  const moveChart = (): void => chart.setT(state.t);
  const writeReadout = (): void => setText(controls.readout, readoutText(state));

  /** The scene and the chart cursor: every frame while playing. */
  const renderMotion = (): void => {
    scene.setT(state.t, keyPaths(state).interps, state.follow);
    views.run(chart.element, moveChart);
  };
  /** The numbers in the text and panels: each causes layout, so playback refreshes them at 5 Hz. */
  const renderNumbers = (): void => {
    text.update(state);
    key?.update(state);
    views.run(controls.readout, writeReadout);
    stage.describe(
      `Two ghost planes at q₀ and q₁ and a plane at t = ${state.t.toFixed(2)} following ${METHOD_LABELS[state.follow]}. Trails shown: ${state.show.map((x) => METHOD_LABELS[x]).join(', ') || 'none'}.`,
    );
  };
  const renderT = (): void => {
    renderMotion();
    renderNumbers();
  };

  const render = (): void => {
    rebuild();
    scene.setShown(state.show);
    chart.setShown(state.show);
    setText(arcStatus, arcText(state));
    setAttr(arcStatus, 'data-long', String(takesLongArc(state)));
    renderT();
    stage.requestRender();
  };

  function update(patch: Partial<SlerpState>): void {
    const prev = state;
    state = { ...state, ...patch };
    url.write(schema, toUrl(state));
    controls.sync(state, patch, prev);
    if (patch.n !== undefined || patch.active !== undefined)
      matlab.update({ n: state.n, active: state.active });
    const keys = Object.keys(patch);
    if (keys.every((k) => k === 't')) {
      renderT();
      stage.requestRender();
    } else if (keys.every((k) => k === 'n' || k === 'active')) {
      // The MATLAB loop's settings change its listing and the text, not the keys, t or the figure.
      text.update(state);
      key?.update(state);
    } else {
      render();
    }
  }

  render();

  return {
    dispose() {
      playback.pause();
      text.dispose();
      key?.dispose();
      views.dispose();
      matlab.dispose();
      chart.dispose();
      scene.dispose();
      controls.dispose();
      slots.controls.replaceChildren();
      arcStatus.remove();
    },
  };
}
