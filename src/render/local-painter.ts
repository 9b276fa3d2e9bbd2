/**
 * Drawing on the page's own thread, for a browser without OffscreenCanvas in workers or a stage
 * whose render worker failed. three.js's WebGLRenderer is most of three.js by size, and the render
 * worker has it already: this module, and the renderer with it, loads only when a stage must draw
 * here, so a page that draws in its worker never downloads it.
 */
import * as THREE from 'three';
import { CONTEXT_ATTRIBUTES } from './render-protocol';

/** Where frames are drawn: a renderer on this thread, or one in a render worker. */
export interface Painter {
  /** True when the frames are drawn on this thread (once loaded, `renderer` is set). */
  readonly local: boolean;
  /** The renderer when it lives on this thread and has loaded. */
  readonly renderer: THREE.WebGLRenderer | null;
  /** CSS pixels and the (capped) device pixel ratio. */
  setSize(width: number, height: number, pixelRatio: number): void;
  /** Draws the scene as it is now. */
  paint(): void;
  dispose(): void;
}

export interface PainterEvents {
  /** A frame reached the canvas; its drawing buffer is `width` × `height` device pixels. */
  drawn(width: number, height: number): void;
  /** The context came back after a loss: draw again. */
  restored(): void;
  /** The worker cannot draw this stage (`reason` says why): draw on the page instead. */
  failed(reason: string): void;
  /** Nothing the worker draws changed, so no frame went out: only the labels may have moved. */
  unchanged(): void;
}

/** A painter on `canvas`, or null when the page has no WebGL2 context to give it. */
export function createLocalPainter(
  canvas: HTMLCanvasElement,
  antialias: boolean,
  scene: THREE.Scene,
  camera: THREE.Camera,
  events: PainterEvents,
): Painter | null {
  let renderer: THREE.WebGLRenderer;
  try {
    // Ask for the context ourselves: a null context means "no WebGL" without three.js logging an
    // error, and passing it to the renderer keeps one context per stage.
    const gl = canvas.getContext('webgl2', { ...CONTEXT_ATTRIBUTES, antialias });
    if (!gl) return null;
    renderer = new THREE.WebGLRenderer({ canvas, context: gl, antialias });
  } catch {
    return null;
  }
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  let lost = false;
  const onLost = (event: Event): void => {
    event.preventDefault();
    lost = true;
  };
  const onRestored = (): void => {
    lost = false;
    events.restored();
  };
  canvas.addEventListener('webglcontextlost', onLost);
  canvas.addEventListener('webglcontextrestored', onRestored);
  return {
    local: true,
    renderer,
    setSize(width, height, pixelRatio) {
      renderer.setPixelRatio(pixelRatio);
      renderer.setSize(width, height, false);
    },
    paint() {
      if (lost) return;
      renderer.render(scene, camera);
      events.drawn(canvas.width, canvas.height);
    },
    dispose() {
      canvas.removeEventListener('webglcontextlost', onLost);
      canvas.removeEventListener('webglcontextrestored', onRestored);
      renderer.dispose();
      renderer.forceContextLoss();
    },
  };
}
