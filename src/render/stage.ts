/**
 * CONTRACT (implementation owned by the foundation work): one WebGL renderer, camera and
 * OrbitControls per mounted lesson, rendered on demand.
 *
 * Lessons build and change `stage.scene` on this thread. Where the browser can (OffscreenCanvas in
 * a worker), the renderer lives in a render worker that draws a mirror of that scene (mirror.ts),
 * so a frame's WebGL work, and a software renderer's wait for its pixels, happen off the thread
 * that handles input. Elsewhere, or if the worker cannot draw, it draws here, as before.
 *
 * Conventions: world x, y, z are the quaternion axes i, j, k; k points up on screen (camera.up is
 * +z), so the default view reads like a maths textbook's right-handed axes.
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { createAxes } from './axes';
import { createLabelLayer, type LabelLayer } from './label-layer';
import { createMirrorWriter, type MirrorFrame } from './mirror';
import renderWorkerUrl from 'virtual:render-worker';
import type { Painter, PainterEvents } from './local-painter';
import { softwareWebGL, type FromRenderWorker, type ToRenderWorker } from './render-protocol';

export interface StageOptions {
  /** Camera start position, world units (the lesson's point must be visible from here). */
  readonly cameraPosition?: readonly [number, number, number];
  readonly target?: readonly [number, number, number];
  /** Draw right-handed axes labelled i, j, k (default true). */
  readonly axes?: boolean;
  /** Accessible description of the figure (also settable later with `describe`). */
  readonly description?: string;
}

export interface Stage {
  /** False when WebGL is unavailable: the scene graph still exists, nothing is drawn. */
  readonly webgl: boolean;
  readonly scene: THREE.Scene;
  readonly camera: THREE.PerspectiveCamera;
  /** Ask for one frame (coalesced to the next animation frame). Call after changing the scene. */
  requestRender(): void;
  /** Calls `frame(dtSeconds)` each animation frame until it returns false or the returned stop() is called. */
  animate(frame: (dtSeconds: number) => boolean): () => void;
  /** Registers a geometry, material, texture or any disposable to free with the stage. */
  track<T extends { dispose(): void }>(resource: T): T;
  /** Changes the camera's home view (used by "reset view") and moves the camera there. */
  setView(
    position: readonly [number, number, number],
    target?: readonly [number, number, number],
  ): void;
  resetView(): void;
  /** Frees the renderer, controls, every tracked resource and every geometry/material in the scene. */
  dispose(): void;

  // Additions beyond the lead's contract (all optional to use).
  /** The stage's root element (holds the canvas, the labels and the "Reset view" button). */
  readonly element: HTMLElement;
  /** The labelled i, j, k axes group (hide it with `stage.axes.visible = false`). */
  readonly axes: THREE.Group;
  /** The renderer when it draws on this thread; null when a render worker draws, or without WebGL. */
  readonly renderer: THREE.WebGLRenderer | null;
  readonly controls: OrbitControls | null;
  /** Sets the figure's accessible description (what the scene shows right now). */
  describe(text: string): void;
  /** Frames that reached the canvas so far (render-on-demand is tested against this). */
  readonly frames: number;
}

const DEFAULT_POSITION: readonly [number, number, number] = [4.2, 3.1, 2.6];
/** Vertical field of view, degrees, for a square or wide figure. */
const BASE_FOV = 38;
const DEFAULT_TARGET: readonly [number, number, number] = [0, 0, 0];
const BACKGROUND = { light: '#eef1f5', dark: '#1d222b' };

export const NO_WEBGL_MESSAGE = 'This 3D view needs WebGL. The equations and controls still work.';

/**
 * Whether this page's thread has WebGL2, and whether it runs on the CPU: asked once, only when the
 * stage draws here (the render worker asks its own), since creating a context to ask costs the
 * page tens of ms at load.
 */
let support: { readonly available: boolean; readonly software: boolean } | undefined;
function probeWebGL(): { readonly available: boolean; readonly software: boolean } {
  if (support) return support;
  let software: boolean | null = null;
  try {
    software = softwareWebGL(document.createElement('canvas').getContext('webgl2'));
  } catch {
    // No WebGL at all: the stage shows its fallback message.
  }
  support = { available: software !== null, software: software === true };
  return support;
}

/**
 * A painter on this thread whose renderer is still loading (./local-painter): frames asked for
 * meanwhile are drawn once it has, by `loaded`. `unavailable` is called instead if the page has no
 * WebGL2 context for it after all, or the module cannot load.
 */
function createDeferredLocalPainter(
  canvas: HTMLCanvasElement,
  antialias: boolean,
  scene: THREE.Scene,
  camera: THREE.Camera,
  events: PainterEvents,
  on: { loaded(): void; unavailable(reason: string): void },
): Painter {
  let inner: Painter | null = null;
  let size: [number, number, number] | null = null;
  let disposed = false;
  import('./local-painter')
    .then(({ createLocalPainter }) => {
      if (disposed) return;
      inner = createLocalPainter(canvas, antialias, scene, camera, events);
      if (!inner) return on.unavailable('no WebGL2 context');
      if (size) inner.setSize(...size);
      on.loaded();
    })
    .catch((error: unknown) => {
      if (!disposed) on.unavailable(`its renderer did not load (${String(error)})`);
    });
  return {
    local: true,
    get renderer() {
      return inner?.renderer ?? null;
    },
    setSize(width, height, pixelRatio) {
      size = [width, height, pixelRatio];
      inner?.setSize(width, height, pixelRatio);
    },
    paint() {
      inner?.paint();
    },
    dispose() {
      disposed = true;
      inner?.dispose();
    },
  };
}

// A module worker on a chunk of this build: it imports the same three.js chunks as the page.
const startRenderWorker = (): Worker => new Worker(renderWorkerUrl, { type: 'module' });

const canUseWorker = (): boolean =>
  typeof Worker === 'function' &&
  typeof HTMLCanvasElement.prototype.transferControlToOffscreen === 'function';

let spare: { worker: Worker; error: string | null } | null = null;

/**
 * Starts the next stage's render worker now, so that its script loads and compiles while the
 * lesson's own code does, and the figure's first frame comes sooner.
 */
export function prewarmRenderWorker(): void {
  if (spare || !canUseWorker()) return;
  const started = { worker: startRenderWorker(), error: null as string | null };
  // Kept for the stage that takes this worker: it draws on the page instead.
  started.worker.addEventListener('error', (event) => {
    started.error = event.message || 'the render worker script failed to load';
  });
  spare = started;
}

const sameNumbers = (a: readonly number[] | null, b: readonly number[] | null): boolean =>
  a === b || (a !== null && b !== null && a.length === b.length && a.every((x, i) => x === b[i]));

/** Whether two frames look the same, apart from their scene changes. */
function sameFrame(
  a: MirrorFrame,
  b: MirrorFrame,
  sizeA: { width: number; height: number; pixelRatio: number },
  sizeB: { width: number; height: number; pixelRatio: number },
): boolean {
  return (
    sizeA.width === sizeB.width &&
    sizeA.height === sizeB.height &&
    sizeA.pixelRatio === sizeB.pixelRatio &&
    sameNumbers(a.camera.world, b.camera.world) &&
    sameNumbers(a.camera.projection, b.camera.projection) &&
    sameNumbers(a.background, b.background)
  );
}

/**
 * Draws in a worker, on the canvas transferred to it. A software renderer's frame costs the
 * thread that draws it several milliseconds of waiting for the pixels (its `ReadPixels`), which on
 * this thread would land on every slider input; there, it only delays the worker.
 */
function createWorkerPainter(
  canvas: HTMLCanvasElement,
  scene: THREE.Scene,
  camera: THREE.Camera,
  events: PainterEvents,
): Painter {
  const taken = spare;
  spare = null;
  if (taken?.error) throw new Error(taken.error);
  // Before the transfer: if the worker cannot start, the canvas is still the page's to draw on.
  const worker = taken?.worker ?? startRenderWorker();
  const offscreen = canvas.transferControlToOffscreen();
  const mirror = createMirrorWriter(scene, camera);
  const send = (message: ToRenderWorker, transfer: Transferable[] = []): void =>
    worker.postMessage(message, transfer);
  let size = { width: 1, height: 1, pixelRatio: 1 };
  let last: MirrorFrame | null = null;
  let lastSize = size;
  let inFlight = false;
  let pending = false;
  let disposed = false;

  const paint = (): void => {
    if (disposed) return;
    // One frame in flight: while the worker draws, changes wait and go out together in the next.
    if (inFlight) {
      pending = true;
      return;
    }
    pending = false;
    let frame: MirrorFrame;
    try {
      frame = mirror.frame();
    } catch (error) {
      events.failed(String((error as Error)?.message ?? error));
      return;
    }
    // Nothing moved: the worker's canvas already shows this (a frame asked for during load, say).
    if (
      last &&
      frame.ops.length === 0 &&
      frame.moved.length === 0 &&
      sameFrame(frame, last, size, lastSize)
    ) {
      events.unchanged();
      return;
    }
    last = frame;
    lastSize = size;
    inFlight = true;
    // Taken now, while the page's thread has the CPU to itself, and sent in a task after this
    // frame's style, layout and paint: the worker's drawing (and the software renderer's threads)
    // then do not compete with them for the CPU.
    const message: ToRenderWorker = { type: 'frame', frame, size };
    setTimeout(() => {
      if (!disposed) send(message);
    }, 0);
  };

  worker.addEventListener('message', (event: MessageEvent<FromRenderWorker>) => {
    if (disposed) return;
    const message = event.data;
    switch (message.type) {
      case 'drawn':
        inFlight = false;
        if (message.drawn) events.drawn(message.width, message.height);
        // Taken at once, not in the next animation frame: waiting for one cost the worker a
        // quarter of its frames during playback (46-52 drawn per second instead of 55-58).
        if (pending) {
          pending = false;
          paint();
        }
        break;
      case 'restored':
        // The frame before the loss was not drawn again: send one even if nothing moved.
        last = null;
        events.restored();
        break;
      case 'failed':
        events.failed('WebGL2 is not available in a worker here');
        break;
      case 'error':
        events.failed(`it could not draw a frame (${message.message})`);
        break;
    }
  });
  worker.addEventListener('error', (event) => {
    if (!disposed) events.failed(event.message || 'the render worker script failed to load');
  });
  send({ type: 'start', canvas: offscreen }, [offscreen]);

  return {
    local: false,
    renderer: null,
    setSize(width, height, pixelRatio) {
      size = { width, height, pixelRatio };
    },
    paint,
    dispose() {
      if (disposed) return;
      disposed = true;
      // The worker frees its renderer and closes itself; terminate() is the backstop.
      send({ type: 'dispose' });
      setTimeout(() => worker.terminate(), 1000);
    },
  };
}

function disposeMaterial(material: THREE.Material): void {
  for (const value of Object.values(material)) {
    if (value instanceof THREE.Texture) value.dispose();
  }
  material.dispose();
}

export function createStage(host: HTMLElement, options: StageOptions = {}): Stage {
  const root = document.createElement('div');
  root.className = 'stage';
  host.append(root);

  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(BASE_FOV, 1, 0.05, 200);
  camera.up.set(0, 0, 1);
  let home = {
    position: options.cameraPosition ?? DEFAULT_POSITION,
    target: options.target ?? DEFAULT_TARGET,
  };
  camera.position.set(...home.position);
  camera.lookAt(...home.target);

  const dark = typeof matchMedia === 'function' ? matchMedia('(prefers-color-scheme: dark)') : null;
  const background = new THREE.Color(dark?.matches ? BACKGROUND.dark : BACKGROUND.light);
  scene.background = background;
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8d94a0, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 2.0);
  sun.position.set(3, 2, 5);
  scene.add(sun);

  const axes = createAxes();
  axes.visible = options.axes ?? true;
  scene.add(axes);

  let canvas = document.createElement('canvas');
  let labels: LabelLayer | null = null;
  let controls: OrbitControls | null = null;
  let observer: ResizeObserver | null = null;
  let disposed = false;
  let frames = 0;
  let raf = 0;
  let ticking = false;
  let last = 0;
  const animations = new Set<(dt: number) => boolean>();
  const tracked = new Set<{ dispose(): void }>();

  let drawing: HTMLElement | null = null;
  const events: PainterEvents = {
    drawn(width, height) {
      if (frames === 0) {
        drawing?.remove();
        drawing = null;
        // What the labels wait for (no style rule reads data-frames, so counting costs no frame).
        root.dataset.drawn = 'true';
      }
      frames += 1;
      root.dataset.frames = String(frames);
      const size = `${width}x${height}`;
      if (root.dataset.drawingBuffer !== size) root.dataset.drawingBuffer = size;
      // The worker's canvas now shows this frame: move the labels with it, not ahead of it.
      if (!painter?.renderer) labels?.render(scene, camera);
    },
    restored: () => requestRender(),
    failed: (reason) => drawHere(reason),
    // A label's anchor or layers can change with nothing in the canvas changing.
    unchanged: () => labels?.render(scene, camera),
  };
  let painter: Painter | null = null;
  if (canUseWorker()) {
    try {
      painter = createWorkerPainter(canvas, scene, camera, events);
    } catch (error) {
      console.warn(
        `The 3D view draws on the page: its render worker did not start (${String(error)}).`,
      );
      canvas = document.createElement('canvas');
    }
  }
  /** A painter on this thread, or null (and the fallback message) without WebGL2 here. */
  const local = (): Painter | null => {
    const webgl = probeWebGL();
    if (!webgl.available) return null;
    return createDeferredLocalPainter(canvas, !webgl.software, scene, camera, events, {
      loaded: () => {
        resize();
        requestRender();
      },
      unavailable: (reason) => {
        if (disposed) return;
        console.warn(`The 3D view cannot draw: ${reason}.`);
        showFallback();
      },
    });
  };
  if (!painter) painter = local();

  /**
   * The render worker could not draw (no WebGL in workers, a script that failed to load, a scene
   * it cannot mirror): draw on this thread instead, on a new canvas, as browsers without
   * OffscreenCanvas do.
   */
  function drawHere(reason: string): void {
    if (disposed || !painter || painter.local) return;
    painter.dispose();
    if (!probeWebGL().available) {
      // No WebGL2 on the page either: what the figure says, not a warning, is the news.
      painter = null;
      showFallback();
      return;
    }
    console.warn(`The 3D view draws on the page instead of in a worker: ${reason}`);
    const fresh = document.createElement('canvas');
    for (const name of ['class', 'tabindex', 'role', 'aria-label']) {
      const value = canvas.getAttribute(name);
      if (value !== null) fresh.setAttribute(name, value);
    }
    canvas.replaceWith(fresh);
    canvas = fresh;
    painter = local();
    controls?.disconnect();
    controls?.connect(canvas);
    controls?.listenToKeyEvents(canvas);
    resize();
    requestRender();
  }

  const onScheme = (): void => {
    background.set(dark?.matches ? BACKGROUND.dark : BACKGROUND.light);
    requestRender();
  };
  dark?.addEventListener('change', onScheme);

  function render(): void {
    if (!painter || !labels || disposed) return;
    painter.paint();
    // With a worker, the labels move when its frame arrives (events.drawn).
    if (painter.renderer) labels.render(scene, camera);
  }

  function tick(now: number): void {
    raf = 0;
    if (disposed) return;
    const dt = last ? Math.min((now - last) / 1000, 0.1) : 0;
    // A frame that changes the scene may call requestRender(); this tick draws anyway, and a second
    // requestAnimationFrame here would double the ticks every frame.
    ticking = true;
    try {
      for (const frame of [...animations]) {
        let keep = false;
        try {
          keep = frame(dt);
        } catch (error) {
          animations.delete(frame);
          throw error;
        }
        if (!keep) animations.delete(frame);
      }
    } finally {
      ticking = false;
    }
    render();
    if (animations.size > 0) {
      last = now;
      raf = requestAnimationFrame(tick);
    } else {
      last = 0;
    }
  }

  function requestRender(): void {
    if (disposed || raf || ticking) return;
    // Without WebGL there is nothing to draw, but animations still drive the lesson's state.
    if (!painter && animations.size === 0) return;
    raf = requestAnimationFrame(tick);
  }

  function resize(): void {
    if (!painter || !labels) return;
    const width = Math.max(1, Math.floor(root.clientWidth));
    const height = Math.max(1, Math.floor(root.clientHeight));
    painter.setSize(width, height, Math.min(window.devicePixelRatio || 1, 2));
    labels.setSize(width, height);
    camera.aspect = width / height;
    // A tall, narrow figure (a phone, a thin iframe) keeps the horizontal field of view it would
    // have when square, so the axes' labels stay inside the frame.
    camera.fov =
      camera.aspect >= 1
        ? BASE_FOV
        : Math.min(
            75,
            (2 * Math.atan(Math.tan((BASE_FOV * Math.PI) / 360) / camera.aspect) * 180) / Math.PI,
          );
    camera.updateProjectionMatrix();
    requestRender();
  }

  function applyHome(): void {
    camera.position.set(...home.position);
    if (controls) {
      controls.target.set(...home.target);
      controls.update();
    } else {
      camera.lookAt(...home.target);
    }
    requestRender();
  }

  /** Without WebGL the figure says so; the scene graph stays, so the lesson works unchanged. */
  function showFallback(): void {
    painter?.dispose();
    painter = null;
    controls?.removeEventListener('change', requestRender);
    controls?.dispose();
    controls = null;
    observer?.disconnect();
    root.replaceChildren();
    root.classList.add('stage-no-webgl');
    const message = document.createElement('p');
    message.className = 'stage-fallback';
    message.setAttribute('role', 'note');
    message.textContent = NO_WEBGL_MESSAGE;
    root.append(message);
  }

  if (painter) {
    canvas.className = 'stage-canvas';
    canvas.tabIndex = 0;
    canvas.setAttribute('role', 'img');
    root.append(canvas);
    if (!painter.renderer) {
      // The render worker's first frame comes once it has loaded and compiled its shaders.
      drawing = document.createElement('p');
      drawing.className = 'stage-loading';
      drawing.setAttribute('role', 'status');
      drawing.textContent = 'Drawing the 3D view…';
      root.append(drawing);
    }

    labels = createLabelLayer({ onResize: () => requestRender() });
    labels.domElement.className = 'stage-labels';
    labels.domElement.setAttribute('aria-hidden', 'true');
    root.append(labels.domElement);

    controls = new OrbitControls(camera, canvas);
    controls.target.set(...home.target);
    controls.enablePan = false;
    controls.minDistance = 1.5;
    controls.maxDistance = 30;
    controls.listenToKeyEvents(canvas);
    controls.addEventListener('change', requestRender);
    controls.update();

    const reset = document.createElement('button');
    reset.type = 'button';
    reset.className = 'stage-reset';
    reset.textContent = 'Reset view';
    reset.addEventListener('click', () => applyHome());
    root.append(reset);

    observer = new ResizeObserver(() => resize());
    observer.observe(root);
    resize();
  } else {
    showFallback();
  }

  const describe = (text: string): void => {
    const label = `${text} Drag or use Shift and the arrow keys to turn the view; scroll or pinch to zoom.`;
    // Lessons describe the scene on every change; an unchanged label is not written again.
    if (canvas.getAttribute('aria-label') !== label) canvas.setAttribute('aria-label', label);
  };
  describe(options.description ?? 'A 3D view of the lesson with the i, j and k axes.');

  return {
    get webgl() {
      return painter !== null;
    },
    scene,
    camera,
    element: root,
    axes,
    get renderer() {
      return painter?.renderer ?? null;
    },
    get controls() {
      return controls;
    },
    get frames() {
      return frames;
    },
    requestRender,
    animate(frame) {
      if (disposed) return () => undefined;
      animations.add(frame);
      if (!raf) raf = requestAnimationFrame(tick);
      return () => {
        animations.delete(frame);
      };
    },
    track(resource) {
      tracked.add(resource);
      return resource;
    },
    setView(position, target = DEFAULT_TARGET) {
      home = { position, target };
      applyHome();
    },
    resetView: applyHome,
    describe,
    dispose() {
      if (disposed) return;
      disposed = true;
      if (raf) cancelAnimationFrame(raf);
      raf = 0;
      animations.clear();
      observer?.disconnect();
      labels?.dispose();
      dark?.removeEventListener('change', onScheme);
      controls?.removeEventListener('change', requestRender);
      controls?.dispose();
      scene.traverse((object) => {
        const mesh = object as Partial<THREE.Mesh>;
        mesh.geometry?.dispose();
        const material = mesh.material;
        if (Array.isArray(material)) material.forEach(disposeMaterial);
        else if (material) disposeMaterial(material);
      });
      for (const resource of tracked) resource.dispose();
      tracked.clear();
      scene.clear();
      painter?.dispose();
      painter = null;
      root.remove();
    },
  };
}
