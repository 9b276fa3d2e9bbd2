/**
 * The stage's label layer places CSS labels again only when one could have moved: the camera, the
 * size, or a label's position, anchor, layers or visibility changed. It keeps every label inside
 * the figure.
 */
import * as THREE from 'three';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { createLabelLayer, type LabelSize } from '../../src/render/label-layer';

/** What CSS2DObject checks before it takes a removed label's element out of the page. */
class FakeElement {}

/** Just enough of an element for CSS2DRenderer: it counts the writes of `style.transform` and `style.zIndex`. */
function fakeElement(): HTMLElement & { transforms: number; zWrites: number } {
  const target: Record<string, unknown> = {};
  const element = Object.assign(Object.create(FakeElement.prototype) as object, {
    ownerDocument: { defaultView: { Element: FakeElement } },
    transforms: 0,
    zWrites: 0,
    parentNode: null as { children: unknown[] } | null,
    children: [] as unknown[],
    style: new Proxy(target, {
      set(t, key, value) {
        if (key === 'transform') element.transforms += 1;
        if (key === 'zIndex') element.zWrites += 1;
        t[key as string] = value;
        return true;
      },
    }),
    setAttribute() {},
    appendChild(child: { parentNode: unknown }) {
      child.parentNode = element;
      element.children.push(child);
    },
    remove() {
      const parent = element.parentNode;
      if (parent) parent.children.splice(parent.children.indexOf(element), 1);
      element.parentNode = null;
    },
  });
  return element as unknown as HTMLElement & { transforms: number; zWrites: number };
}

describe('createLabelLayer', () => {
  beforeEach(() => {
    vi.stubGlobal('document', { createElement: () => fakeElement() });
  });
  afterEach(() => vi.unstubAllGlobals());

  /** Every label is 40 × 20 px (a browser lays them out; here the test says what they measure). */
  const setup = (size: LabelSize = { width: 40, height: 20 }) => {
    const scene = new THREE.Scene();
    const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 100);
    camera.position.set(0, 0, 5);
    camera.updateMatrixWorld();
    const element = fakeElement();
    const label = new CSS2DObject(element);
    const group = new THREE.Group();
    group.add(label);
    scene.add(group);
    scene.updateMatrixWorld();
    const resized = { count: 0, changed: (_: HTMLElement): void => undefined };
    const layer = createLabelLayer({
      onResize: () => (resized.count += 1),
      sizes: (changed) => {
        resized.changed = changed;
        return { get: () => size, watch() {}, dispose() {} };
      },
    });
    layer.setSize(400, 300);
    return { scene, camera, label, group, element, layer, size, resized };
  };

  it('places the labels on the first render and not again while nothing moved', () => {
    const { scene, camera, element, layer } = setup();
    layer.render(scene, camera);
    expect(element.transforms).toBe(1);
    layer.render(scene, camera);
    layer.render(scene, camera);
    expect(element.transforms).toBe(1);
  });

  it('places them again when the camera turns, the figure is resized or a label moves', () => {
    const { scene, camera, group, element, layer } = setup();
    layer.render(scene, camera);
    camera.position.set(1, 0, 5);
    camera.updateMatrixWorld();
    layer.render(scene, camera);
    expect(element.transforms).toBe(2);
    layer.setSize(500, 300);
    layer.render(scene, camera);
    expect(element.transforms).toBe(3);
    // A parent that moves moves the label: the label's world position is what counts.
    group.position.x = 0.5;
    scene.updateMatrixWorld();
    layer.render(scene, camera);
    expect(element.transforms).toBe(4);
    layer.render(scene, camera);
    expect(element.transforms).toBe(4);
  });

  it('hides a label whose parent is hidden, and places it again when it is shown', () => {
    const { scene, camera, group, element, layer } = setup();
    layer.render(scene, camera);
    group.visible = false;
    layer.render(scene, camera);
    expect(element.style.display).toBe('none');
    group.visible = true;
    layer.render(scene, camera);
    expect(element.style.display).toBe('');
    expect(element.transforms).toBe(2);
  });

  it('places a label added to the scene, and one whose anchor changed', () => {
    const { scene, camera, label, element, layer } = setup();
    layer.render(scene, camera);
    const other = fakeElement();
    scene.add(new CSS2DObject(other));
    layer.render(scene, camera);
    expect(other.transforms).toBe(1);
    label.center.set(0, 0);
    layer.render(scene, camera);
    expect(element.transforms).toBe(3);
  });
  it('puts back a label moved to another parent at the same place', () => {
    const { scene, camera, label, group, element, layer } = setup();
    layer.render(scene, camera);
    const layerElement = element.parentNode;
    expect(layerElement).toBe(layer.domElement);
    // Another group at the same place: the label's world position does not change, but three.js
    // takes its element out of the page when it leaves the first group.
    const twin = new THREE.Group();
    scene.add(twin);
    twin.add(label);
    scene.updateMatrixWorld();
    expect(element.parentNode).toBeNull();
    layer.render(scene, camera);
    expect(element.parentNode).toBe(layerElement);
    expect(group.children).toHaveLength(0);
  });

  /** The label's place on screen from the transform written last: `translate(x px, y px)`. */
  const placed = (element: HTMLElement): { x: number; y: number } => {
    const m = /translate\(([-\d.e]+)px, ([-\d.e]+)px\)/.exec(String(element.style.transform));
    if (!m) throw new Error(`no placement in "${String(element.style.transform)}"`);
    return { x: Number(m[1]), y: Number(m[2]) };
  };

  it('moves a label whose anchor is past the right edge back inside the figure, whole', () => {
    const { scene, camera, label, element, layer } = setup();
    // The view's half-width at z = 0, 5 units from a 45° camera of aspect 1, is 5 tan 22.5° ≈ 2.07.
    label.position.set(3.5, 0, 0);
    scene.updateMatrixWorld();
    layer.setSize(400, 300);
    layer.render(scene, camera);
    const { x, y } = placed(element);
    // Centred on its anchor (center 0.5, 0.5): its right edge at x + 20 stays 4 px inside 400.
    expect(x).toBe(400 - 4 - 20);
    expect(y).toBeCloseTo(150, 9);
  });

  it('keeps a label past the top-left corner inside on both axes', () => {
    const { scene, camera, label, element, layer } = setup();
    label.position.set(-4, 3, 0);
    scene.updateMatrixWorld();
    layer.render(scene, camera);
    expect(placed(element)).toEqual({ x: 4 + 20, y: 4 + 10 });
  });

  it('leaves a label inside the figure where three.js put it, written once', () => {
    const { scene, camera, label, element, layer } = setup();
    label.position.set(1, 0.5, 0);
    scene.updateMatrixWorld();
    layer.render(scene, camera);
    expect(element.transforms).toBe(1);
    const { x, y } = placed(element);
    expect(x).toBeGreaterThan(200);
    expect(x).toBeLessThan(400 - 24);
    expect(y).toBeLessThan(150);
  });

  it('keeps a label with a corner anchor inside by its whole box', () => {
    const { scene, camera, label, element, layer } = setup();
    // Anchored at its top-left corner: the box reaches 40 px right of the anchor.
    label.center.set(0, 0);
    label.position.set(3.5, 0, 0);
    scene.updateMatrixWorld();
    layer.render(scene, camera);
    expect(placed(element).x).toBe(400 - 4 - 40);
  });

  it('places a label at the edge again when its text grows, and leaves one in the middle alone', () => {
    const { scene, camera, label, element, layer, size, resized } = setup();
    // Inside at 40 px wide, just: its anchor is about 30 px from the right edge.
    label.position.set(1.75, 0, 0);
    scene.updateMatrixWorld();
    layer.render(scene, camera);
    expect(element.transforms).toBe(1);
    const x = placed(element).x;
    expect(x + 20).toBeLessThan(400 - 4);
    // Its text grows to 80 px: now it would cross the edge, so the layer asks to place it again.
    size.width = 80;
    resized.changed(element);
    expect(resized.count).toBe(1);
    layer.render(scene, camera);
    expect(placed(element).x).toBe(400 - 4 - 40);
    // A label in the middle grows too, with room to spare: nothing to place again.
    label.position.set(0, 0, 0);
    scene.updateMatrixWorld();
    layer.render(scene, camera);
    size.width = 100;
    resized.changed(element);
    expect(resized.count).toBe(1);
  });
  /** Two labels, `a` in front of `b` (nearer the camera at z = 5), at screen x offsets `ax`, `bx`. */
  const pair = (ax: number, bx: number) => {
    const { scene, camera, layer, size, resized, element } = setup();
    const [ea, eb] = [fakeElement(), fakeElement()];
    const [a, b] = [new CSS2DObject(ea), new CSS2DObject(eb)];
    a.position.set(ax, 0, 1);
    b.position.set(bx, 0, -1);
    scene.add(a, b);
    scene.updateMatrixWorld();
    // `origin` is setup's own label, at the origin.
    return { scene, camera, layer, a, b, ea, eb, size, resized, origin: element };
  };
  const z = (element: HTMLElement): number => Number(element.style.zIndex);

  it('draws the nearer of two overlapping labels on top, and swaps them when they swap depth', () => {
    const { scene, camera, layer, a, ea, eb } = pair(0, 0.05);
    layer.render(scene, camera);
    expect(z(ea)).toBeGreaterThan(z(eb));
    a.position.z = -2;
    scene.updateMatrixWorld();
    layer.render(scene, camera);
    expect(z(eb)).toBeGreaterThan(z(ea));
  });

  it('leaves the draw order alone when two labels apart on screen swap depth', () => {
    const { scene, camera, layer, a, ea, eb } = pair(-1.2, 1.2);
    layer.render(scene, camera);
    const writes = ea.zWrites + eb.zWrites;
    const before = [z(ea), z(eb)];
    a.position.z = -2;
    scene.updateMatrixWorld();
    layer.render(scene, camera);
    // Moved, so placed again, but with no new z-index: a new one would repaint the layer.
    expect(ea.transforms).toBe(2);
    expect(ea.zWrites + eb.zWrites).toBe(writes);
    expect([z(ea), z(eb)]).toEqual(before);
  });

  it('orders by renderOrder before depth, as three.js does, also when renderOrder changes later', () => {
    const { scene, camera, layer, b, ea, eb } = pair(0, 0.05);
    layer.render(scene, camera);
    expect(z(ea)).toBeGreaterThan(z(eb));
    b.renderOrder = 1;
    layer.render(scene, camera);
    expect(z(eb)).toBeGreaterThan(z(ea));
  });

  it('does not sort again, frame after frame, two labels at one place and depth', () => {
    const { scene, camera, layer, b, ea, eb } = pair(0, 0);
    b.position.z = 1;
    scene.updateMatrixWorld();
    layer.render(scene, camera);
    const writes = ea.zWrites + eb.zWrites;
    for (const x of [0.1, 0.2, 0.3]) {
      camera.position.x = x;
      camera.updateMatrixWorld();
      layer.render(scene, camera);
    }
    expect(ea.transforms).toBe(4);
    expect(ea.zWrites + eb.zWrites).toBe(writes);
  });

  it('sorts again when a label hidden during the last sort comes back sharing a z-index', () => {
    const { scene, camera, layer, a, b, ea, eb, origin } = pair(0, 0.05);
    const ec = fakeElement();
    const c = new CSS2DObject(ec);
    scene.add(c);
    // Nearest first: b (z 1), the origin's label, c (z −0.5), a (z −2), all overlapping.
    a.position.z = -2;
    b.position.z = 1;
    c.position.set(0.1, 0, -0.5);
    scene.updateMatrixWorld();
    layer.render(scene, camera);
    expect([z(eb), z(origin), z(ec), z(ea)]).toEqual([4, 3, 2, 1]);
    // a hidden; c comes to the front, and the three shown are numbered again: c 3, b 2, origin 1.
    a.visible = false;
    c.position.z = 2;
    scene.updateMatrixWorld();
    layer.render(scene, camera);
    expect(z(origin)).toBe(z(ea));
    // a comes back, behind the origin's label but with its number: they are sorted again.
    a.visible = true;
    layer.render(scene, camera);
    expect(z(origin)).toBeGreaterThan(z(ea));
  });

  it('checks the draw order again when a label grows into a neighbour', () => {
    const { scene, camera, layer, a, ea, eb, size, resized } = pair(-1.2, 1.2);
    layer.render(scene, camera);
    a.position.z = -2;
    scene.updateMatrixWorld();
    layer.render(scene, camera);
    // Apart on screen: b is nearer now, but the order stays as it was.
    expect(z(ea)).toBeGreaterThan(z(eb));
    // a's text grows over b: b, the nearer, must draw over it.
    size.width = 400;
    resized.changed(ea);
    expect(z(eb)).toBeGreaterThan(z(ea));
  });
});
