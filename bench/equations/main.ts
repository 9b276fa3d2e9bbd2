/**
 * The benchmark and gallery page for equation panels (built by bench/equations/run.mjs).
 * `?scenario=<name>` mounts a lesson-like set of panels and exposes `window.bench.runTasks(n)`,
 * which drives n control changes, one task each, and resolves to each update's main-thread cost
 * (panel update plus the style and layout it causes). `?gallery=1` shows one panel in each mode
 * for screenshots.
 */
import {
  axisAngleQuat,
  axisMatrix,
  eq2,
  eq3,
  eq4,
  eq5,
  eq6,
  properEulerR,
  taitBryanR,
  type EquationView,
} from '../../src/equations';
import { normalize, quat, vec3 } from '../../src/math';
import { createEquationPanel, mountEquationPanels } from '../../src/ui/equation-panel';

const host = document.getElementById('host') as HTMLElement;
const params = new URLSearchParams(location.search);
const deg = (d: number) => (d * Math.PI) / 180;

/** A lesson's visible panels as a function of one slider value s ∈ [0, 1]. */
const SCENARIOS: Record<string, (s: number) => EquationView[]> = {
  // Cross-product lesson: drag x1 of q from −2 to 2 (signs flip once on the way).
  'cross-product': (s) => {
    const q = vec3(-2 + 4 * s, 0.4, 0.2);
    const r = vec3(0.5, 1.2, 0.3);
    return [eq2(q, r), eq3(q, r), eq4(q, r)];
  },
  // Euler-matrices lesson: drag θ from 5° to 85° for R_x, R_y, R_z and the axis–angle quaternion.
  'euler-matrices': (s) => {
    const t = deg(5 + 80 * s);
    return [
      axisMatrix('x', t),
      axisMatrix('y', t),
      axisMatrix('z', t),
      axisAngleQuat(vec3(0, 0, 1), t),
    ];
  },
  // Gimbal and §3.2: drag one angle of the two 3×3 products.
  matrices: (s) => [
    properEulerR(deg(30), deg(10 + 60 * s), deg(70)),
    taitBryanR(deg(40), deg(10 + 60 * s), deg(20)),
  ],
  // Slerp lesson: drag t from 0.05 to 0.95.
  slerp: (s) => {
    const q0 = quat(1, 0, 0, 0);
    const q1 = normalize(quat(0.5, 0.5, 0.5, 0.5));
    const t = 0.05 + 0.9 * s;
    return [eq5(q0, q1, t), eq6(q0, q1, t)];
  },
};

declare global {
  interface Window {
    bench: {
      /**
       * n control changes, one macrotask each (like input events), marked `eqp-update` for traces;
       * resolves to each change's cost in ms (panel update plus the style and layout it causes).
       */
      runTasks?(n: number): Promise<number[]>;
      /**
       * Waits for the controls to count as resting, and resolves to the cost in ms of the work the
       * panels did then (MathML and closing up gaps: idle callbacks plus the layout they cause).
       */
      rest?(): Promise<number>;
      ready: boolean;
      renders(): number;
    };
  }
}

/** Every idle callback's cost (its work plus the style and layout it causes), in ms. */
const idleCosts: number[] = [];
if (typeof requestIdleCallback === 'function') {
  const request = requestIdleCallback.bind(window);
  window.requestIdleCallback = (work, options) =>
    request((deadline) => {
      const t0 = performance.now();
      work(deadline);
      void document.body.offsetHeight;
      idleCosts.push(performance.now() - t0);
    }, options);
}

const scenario = params.get('scenario');
if (scenario && SCENARIOS[scenario]) {
  const build = SCENARIOS[scenario];
  const panels = mountEquationPanels<number>(host, build, 0);
  window.bench = {
    ready: true,
    renders: () => panels.panels.reduce((sum, p) => sum + p.renders, 0),
    async rest() {
      const from = idleCosts.length;
      // The panels rest 400 ms after the last change, then wait for idle time (at most 300 ms).
      await new Promise((done) => setTimeout(done, 1200));
      return idleCosts.slice(from).reduce((a, b) => a + b, 0);
    },
    runTasks(n) {
      return new Promise((done) => {
        const costs: number[] = [];
        let i = 0;
        const step = () => {
          i += 1;
          const s = (i % 200 < 100 ? i % 100 : 100 - (i % 100)) / 100;
          performance.mark('eqp-update');
          const t0 = performance.now();
          panels.update(s);
          if (!params.has('nolayout')) void document.body.offsetHeight;
          costs.push(performance.now() - t0);
          if (i < n) setTimeout(step, 0);
          else setTimeout(() => done(costs), 0);
        };
        setTimeout(step, 0);
      });
    },
  };
} else if (params.get('gallery')) {
  const q = vec3(1, 2, 3);
  const r = vec3(-2, 1, 0.5);
  const view = eq3(q, r);
  const heading = (text: string) => {
    const h = document.createElement('h2');
    h.textContent = text;
    h.style.fontSize = '1rem';
    host.append(h);
  };
  heading('Symbolic');
  createEquationPanel(host, view, { mode: 'symbolic' });
  heading('Numbers substituted');
  createEquationPanel(host, view, { mode: 'substituted' });
  heading('Show as printed');
  createEquationPanel(host, view, { mode: 'substituted', printed: true });
  heading('A matrix, as printed (§3.1 R_z)');
  createEquationPanel(host, axisMatrix('z', deg(30)), { printed: true });
  window.bench = { ready: true, renders: () => 0 };
}
