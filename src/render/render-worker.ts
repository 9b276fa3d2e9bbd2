/**
 * The render worker: owns one stage's WebGL renderer on the canvas the stage transferred to it,
 * replays the main thread's scene changes (mirror.ts) and draws. One worker per mounted stage.
 */
import * as THREE from 'three';
import { createMirrorReader } from './mirror';
import {
  CONTEXT_ATTRIBUTES,
  softwareWebGL,
  type FromRenderWorker,
  type ToRenderWorker,
} from './render-protocol';

interface WorkerScope {
  postMessage(message: FromRenderWorker): void;
  addEventListener(type: 'message', listener: (event: MessageEvent<ToRenderWorker>) => void): void;
  close(): void;
  /** Chromium and Firefox have it in workers that draw to a transferred canvas. */
  requestAnimationFrame?: (callback: () => void) => number;
}
const scope = self as unknown as WorkerScope;

let canvas: OffscreenCanvas | null = null;
let renderer: THREE.WebGLRenderer | null = null;
let lost = false;
/** Whether the first frame has been drawn: only it waits for its pixels (see `render`). */
let shown = false;
const pixel = new Uint8Array(4);
const mirror = createMirrorReader();

function start(message: Extract<ToRenderWorker, { type: 'start' }>): void {
  canvas = message.canvas;
  // Asked here, not on the page: creating a context to ask costs the asking thread tens of ms.
  const software = softwareWebGL(new OffscreenCanvas(1, 1).getContext('webgl2'));
  const antialias = software === false;
  const gl =
    software === null ? null : canvas.getContext('webgl2', { ...CONTEXT_ATTRIBUTES, antialias });
  if (!gl) {
    scope.postMessage({ type: 'failed' });
    return;
  }
  canvas.addEventListener('webglcontextlost', (event) => {
    event.preventDefault();
    lost = true;
  });
  canvas.addEventListener('webglcontextrestored', () => {
    lost = false;
    scope.postMessage({ type: 'restored' });
  });
  renderer = new THREE.WebGLRenderer({ canvas, context: gl, antialias });
  renderer.outputColorSpace = THREE.SRGBColorSpace;
}

let size = { width: 1, height: 1, pixelRatio: 1 };
const current = new THREE.Vector2();
let scheduled = false;
let linked = false;

function render(): void {
  scheduled = false;
  let drawn = false;
  let first = false;
  try {
    if (renderer && canvas && !lost) {
      const { width, height, pixelRatio } = size;
      if (renderer.getPixelRatio() !== pixelRatio) renderer.setPixelRatio(pixelRatio);
      renderer.getSize(current);
      if (current.x !== width || current.y !== height) renderer.setSize(width, height, false);
      renderer.render(mirror.scene, mirror.camera);
      if (!shown) {
        // render() returns long before a context's first frame is drawn: the GPU process
        // compiles its shaders then (200-550 ms in a software renderer), and finish() does not
        // wait for that. Reading one pixel does. The page shows its labels on "drawn", so
        // it must not come before the picture. Later frames do not wait.
        const gl = renderer.getContext();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        first = true;
        shown = true;
      }
      drawn = true;
    }
  } catch (error) {
    scope.postMessage({ type: 'error', message: String((error as Error)?.stack ?? error) });
  }
  // Always answer, so the stage sends its next frame even if this one could not be drawn.
  const answer: FromRenderWorker = {
    type: 'drawn',
    drawn,
    width: canvas?.width ?? 0,
    height: canvas?.height ?? 0,
  };
  // A frame reaches the compositor when this task ends: the first answer waits for the next
  // animation frame, by when it has, so that the labels do not come before it on a busy machine.
  // (Without a worker rAF it goes at once, a moment early. While the page is hidden, the rAF
  // waits, as the page's own does: the answer comes when the reader is back.)
  if (first && scope.requestAnimationFrame)
    scope.requestAnimationFrame(() => scope.postMessage(answer));
  else scope.postMessage(answer);
}

let waiting: Extract<ToRenderWorker, { type: 'frame' }>[] = [];

function frame(message: Extract<ToRenderWorker, { type: 'frame' }>): void {
  waiting.push(message);
  if (scheduled) return;
  scheduled = true;
  if (!linked && scope.requestAnimationFrame) {
    // The first frame waits for the worker's own animation frame: a frame drawn before the
    // canvas's link to the compositor is ready (while the page loads) would never be shown.
    scope.requestAnimationFrame(() => {
      linked = true;
      drawWaiting();
    });
  } else {
    // A moment's grace: on two cores, drawing at once took the CPU from the page's thread while
    // it was still finishing the task that sent this frame.
    setTimeout(drawWaiting, 1);
  }
}

function drawWaiting(): void {
  const messages = waiting;
  waiting = [];
  for (const message of messages) {
    try {
      mirror.apply(message.frame);
    } catch (error) {
      scope.postMessage({ type: 'error', message: String((error as Error)?.stack ?? error) });
    }
    size = message.size;
  }
  render();
}

scope.addEventListener('message', (event) => {
  const message = event.data;
  switch (message.type) {
    case 'start':
      start(message);
      break;
    case 'frame':
      frame(message);
      break;
    case 'dispose':
      mirror.dispose();
      renderer?.dispose();
      renderer?.forceContextLoss();
      renderer = null;
      scope.close();
      break;
  }
});
