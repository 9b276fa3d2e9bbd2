/**
 * PLACEHOLDER lesson for `#/slerp`: the lesson's own work replaces this folder. It shows the
 * shape every lesson has: read state from the URL, draw into the shared stage, mirror the controls
 * back into the URL, and free everything in dispose().
 */
import * as THREE from 'three';
import { createArrow } from '../../render/arrow';
import { createSlider } from '../../ui/controls';
import { numberParam } from '../../ui/url-state';
import type { LessonContext, MountedLesson } from '../types';

const schema = {
  /** The arrow's turn about k, degrees. */
  angle: numberParam({ default: 30, min: -180, max: 180, digits: 1 }),
};

const K = new THREE.Vector3(0, 0, 1);
const BASE = new THREE.Vector3(0.2, 1.3, 0.7);

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url } = context;
  let state = url.read(schema);

  const intro = document.createElement('p');
  intro.className = 'lesson-placeholder';
  intro.textContent =
    'This lesson is being written: it will show how slerp and lerp interpolate between two orientations. Until then, turn the orange arrow about the k axis with the slider.';
  slots.text.append(intro);

  const arrow = createArrow({ color: '#E69F00' });
  stage.scene.add(arrow.object);

  const readout = document.createElement('p');
  readout.className = 'placeholder-readout';
  slots.keyPanels.append(readout);

  const v = new THREE.Vector3();
  const fmt = (n: number): string =>
    n
      .toFixed(3)
      .replace(/^-(?=0\.000$)/, '')
      .replace(/^-/, '\u2212');
  const apply = (): void => {
    v.copy(BASE).applyAxisAngle(K, (state.angle * Math.PI) / 180);
    arrow.set(v);
    readout.textContent = `v = (${fmt(v.x)}, ${fmt(v.y)}, ${fmt(v.z)})`;
    stage.describe(`An orange arrow turned ${state.angle}° about the k axis.`);
    stage.requestRender();
  };

  const slider = createSlider({
    label: 'Turn about k',
    min: -180,
    max: 180,
    step: 1,
    value: state.angle,
    unit: '°',
    onInput: (angle) => {
      state = { ...state, angle };
      url.write(schema, state);
      apply();
    },
  });
  slots.controls.append(slider.element);
  apply();

  return {
    dispose() {
      arrow.dispose();
      intro.remove();
      readout.remove();
      slider.element.remove();
    },
  };
}
