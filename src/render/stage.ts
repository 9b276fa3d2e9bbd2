/**
 * CONTRACT (implementation owned by the foundation work): one WebGL renderer, camera and
 * OrbitControls per mounted lesson, rendered on demand.
 *
 * Conventions: world x, y, z are the quaternion axes i, j, k; k points up on screen (camera.up is
 * +z), so the default view reads like a maths textbook's right-handed axes.
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import { createAxes } from './axes';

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
  /** The renderer, or null without WebGL. */
  readonly renderer: THREE.WebGLRenderer | null;
  readonly controls: OrbitControls | null;
  /** Sets the figure's accessible description (what the scene shows right now). */
  describe(text: string): void;
  /** Frames drawn so far (render-on-demand is tested against this). */
  readonly frames: number;
}

const DEFAULT_POSITION: readonly [number, number, number] = [4.2, 3.1, 2.6];
/** Vertical field of view, degrees, for a square or wide figure. */
const BASE_FOV = 38;
const DEFAULT_TARGET: readonly [number, number, number] = [0, 0, 0];
const BACKGROUND = { light: '#eef1f5', dark: '#1d222b' };

export const NO_WEBGL_MESSAGE = 'This 3D view needs WebGL. The equations and controls still work.';

let softwareWebGL: boolean | undefined;

/**
 * Whether WebGL here runs on the CPU (SwiftShader, llvmpipe: headless Chromium, machines without a
 * GPU driver). Asked once per page, with a throwaway context that is released at once.
 */
function isSoftwareWebGL(): boolean {
  if (softwareWebGL !== undefined) return softwareWebGL;
  softwareWebGL = false;
  try {
    const probe = document.createElement('canvas').getContext('webgl2');
    if (probe) {
      const info = probe.getExtension('WEBGL_debug_renderer_info');
      const name = String(probe.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : probe.RENDERER));
      softwareWebGL = /swiftshader|llvmpipe|softpipe|software/i.test(name);
      probe.getExtension('WEBGL_lose_context')?.loseContext();
    }
  } catch {
    // No WebGL at all: createRenderer reports that.
  }
  return softwareWebGL;
}

function createRenderer(canvas: HTMLCanvasElement): THREE.WebGLRenderer | null {
  // A software renderer shades every sample on the CPU: 4× MSAA there costs more than a whole
  // frame's drawing, so it gets aliased edges and 60 fps instead.
  const antialias = !isSoftwareWebGL();
  try {
    // Ask for the context ourselves: a null context means "no WebGL" without three.js logging an
    // error, and passing it to the renderer keeps one context per stage.
    const gl = canvas.getContext('webgl2', {
      alpha: false,
      antialias,
      depth: true,
      stencil: false,
      premultipliedAlpha: true,
      preserveDrawingBuffer: false,
      powerPreference: 'default',
    });
    if (!gl) return null;
    return new THREE.WebGLRenderer({ canvas, context: gl, antialias });
  } catch {
    return null;
  }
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

  const canvas = document.createElement('canvas');
  const renderer = createRenderer(canvas);
  let labels: CSS2DRenderer | null = null;
  let controls: OrbitControls | null = null;
  let observer: ResizeObserver | null = null;
  let contextLost = false;
  let disposed = false;
  let frames = 0;
  let raf = 0;
  let ticking = false;
  let last = 0;
  const animations = new Set<(dt: number) => boolean>();
  const tracked = new Set<{ dispose(): void }>();

  const onLost = (event: Event): void => {
    event.preventDefault();
    contextLost = true;
  };
  const onRestored = (): void => {
    contextLost = false;
    requestRender();
  };
  const onScheme = (): void => {
    background.set(dark?.matches ? BACKGROUND.dark : BACKGROUND.light);
    requestRender();
  };
  dark?.addEventListener('change', onScheme);

  function render(): void {
    if (!renderer || !labels || contextLost || disposed) return;
    renderer.render(scene, camera);
    labels.render(scene, camera);
    frames += 1;
    root.dataset.frames = String(frames);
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
    if (!renderer && animations.size === 0) return;
    raf = requestAnimationFrame(tick);
  }

  function resize(): void {
    if (!renderer || !labels) return;
    const width = Math.max(1, Math.floor(root.clientWidth));
    const height = Math.max(1, Math.floor(root.clientHeight));
    renderer.setSize(width, height, false);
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

  if (renderer) {
    renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    renderer.outputColorSpace = THREE.SRGBColorSpace;
    canvas.className = 'stage-canvas';
    canvas.tabIndex = 0;
    canvas.setAttribute('role', 'img');
    canvas.addEventListener('webglcontextlost', onLost);
    canvas.addEventListener('webglcontextrestored', onRestored);
    root.append(canvas);

    labels = new CSS2DRenderer();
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
    root.classList.add('stage-no-webgl');
    const message = document.createElement('p');
    message.className = 'stage-fallback';
    message.setAttribute('role', 'note');
    message.textContent = NO_WEBGL_MESSAGE;
    root.append(message);
  }

  const describe = (text: string): void => {
    canvas.setAttribute(
      'aria-label',
      `${text} Drag or use Shift and the arrow keys to turn the view; scroll or pinch to zoom.`,
    );
  };
  describe(options.description ?? 'A 3D view of the lesson with the i, j and k axes.');

  return {
    webgl: renderer !== null,
    scene,
    camera,
    element: root,
    axes,
    renderer,
    controls,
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
      dark?.removeEventListener('change', onScheme);
      controls?.removeEventListener('change', requestRender);
      controls?.dispose();
      canvas.removeEventListener('webglcontextlost', onLost);
      canvas.removeEventListener('webglcontextrestored', onRestored);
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
      if (renderer) {
        renderer.dispose();
        renderer.forceContextLoss();
      }
      root.remove();
    },
  };
}
