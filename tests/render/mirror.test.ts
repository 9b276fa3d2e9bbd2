/**
 * The scene mirror that feeds the render worker: after any sequence of changes on the main
 * thread, the worker's copy (rebuilt from structured-cloned frames, as postMessage delivers them)
 * draws the same thing. three.js scene graphs work in Node; nothing here needs WebGL.
 */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { createArrow } from '../../src/render/arrow';
import { useRenderHook } from '../../src/render/hooks';
import { mergeColored } from '../../src/render/merge';
import {
  createMirrorReader,
  createMirrorWriter,
  type MirrorFrame,
  type MirrorOp,
} from '../../src/render/mirror';
import { createMarkers, createTrail } from '../../src/render/trail';

function setup() {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color('#eef1f5');
  const camera = new THREE.PerspectiveCamera(38, 1.5, 0.05, 200);
  camera.position.set(4, 3, 2.6);
  camera.lookAt(0, 0, 0);
  camera.updateProjectionMatrix();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8d94a0, 2.2));
  const root = new THREE.Group();
  root.name = 'lesson';
  scene.add(root);
  const arrow = createArrow({ color: '#E69F00', opacity: 0.3 });
  arrow.set({ x: 1, y: 0.5, z: 1 });
  const model = new THREE.Mesh(
    mergeColored([
      { geometry: new THREE.BoxGeometry(0.3, 1, 0.02), color: '#c9ced8' },
      { geometry: new THREE.ConeGeometry(0.05, 0.2, 8).translate(0.5, 0, 0), color: '#3b4452' },
    ]),
    new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.55 }),
  );
  const trail = createTrail({ color: '#56B4E9', capacity: 8, width: 4 });
  trail.set([0, 0, 0, 1, 0, 0, 1, 1, 0]);
  const markers = createMarkers({ color: '#D55E00', capacity: 4 });
  markers.set([0, 0, 1, 0, 1, 1]);
  root.add(arrow.object, model, trail.object, markers.object);
  const writer = createMirrorWriter(scene, camera);
  const reader = createMirrorReader();
  const send = (): MirrorFrame => {
    const frame = structuredClone(writer.frame());
    reader.apply(frame);
    reader.scene.updateMatrixWorld();
    return frame;
  };
  return { scene, camera, root, arrow, model, trail, markers, writer, reader, send };
}

const byId = (scene: THREE.Object3D): Map<string, THREE.Object3D> => {
  const map = new Map<string, THREE.Object3D>();
  scene.traverse((o) => map.set(o.uuid, o));
  return map;
};

/** Every drawable of `a` has a twin in `b` with the same world matrix, geometry and looks. */
function expectSameDrawing(a: THREE.Scene, b: THREE.Scene): void {
  const copies = byId(b);
  let drawables = 0;
  a.traverse((o) => {
    if (o === a) return;
    const copy = copies.get(o.uuid);
    expect(copy, `${o.name || o.type} is in the copy`).toBeDefined();
    expect(copy!.visible).toBe(o.visible);
    expect(copy!.renderOrder).toBe(o.renderOrder);
    const m = copy!.matrixWorld.elements;
    o.matrixWorld.elements.forEach((x, i) => expect(m[i]).toBeCloseTo(x, 12));
    const mesh = o as Partial<THREE.Mesh>;
    if (!mesh.geometry) return;
    drawables += 1;
    const twin = copy as THREE.Mesh;
    expect(twin.type).toBe(o.type);
    const g = mesh.geometry;
    expect(Object.keys(twin.geometry.attributes).sort()).toEqual(Object.keys(g.attributes).sort());
    for (const [name, attribute] of Object.entries(g.attributes))
      expect(Array.from(twin.geometry.getAttribute(name).array)).toEqual(
        Array.from((attribute as THREE.BufferAttribute).array),
      );
    expect(twin.geometry.drawRange).toEqual(g.drawRange);
    const material = mesh.material as THREE.Material;
    const copyMaterial = twin.material as THREE.Material;
    expect(copyMaterial.transparent).toBe(material.transparent);
    expect(copyMaterial.opacity).toBe(material.opacity);
    expect(copyMaterial.depthWrite).toBe(material.depthWrite);
    const uniforms = (material as THREE.ShaderMaterial).uniforms;
    // A ShaderMaterial's colour lives in its uniforms (LineMaterial's `color` is a getter on them).
    if (!uniforms)
      expect((copyMaterial as THREE.MeshStandardMaterial).color.toArray()).toEqual(
        (material as THREE.MeshStandardMaterial).color.toArray(),
      );
    if (uniforms) {
      const copyUniforms = (copyMaterial as THREE.ShaderMaterial).uniforms;
      expect((copyMaterial as THREE.ShaderMaterial).vertexShader).toBe(
        (material as THREE.ShaderMaterial).vertexShader,
      );
      for (const [name, u] of Object.entries(uniforms)) {
        const value = u.value as { toArray?: () => number[] } | number | null;
        const copyValue = copyUniforms[name]!.value as { toArray?: () => number[] } | number | null;
        if (typeof value === 'object' && value?.toArray)
          expect((copyValue as { toArray: () => number[] }).toArray()).toEqual(value.toArray());
        else if (typeof value === 'number') expect(copyValue).toBe(value);
      }
    }
  });
  expect(drawables).toBeGreaterThan(3);
  // Nothing stale is left in the copy either.
  const originals = byId(a);
  b.traverse((o) => {
    if (o !== b)
      expect(originals.has(o.uuid), `${o.name || o.type} is still in the scene`).toBe(true);
  });
}

const kinds = (ops: readonly MirrorOp[]): string[] => ops.map((op) => op.op);

describe('the render-worker mirror', () => {
  it('rebuilds the whole scene from the first frame: objects, transforms, geometry, materials', () => {
    const { scene, reader, send } = setup();
    const frame = send();
    scene.updateMatrixWorld();
    expectSameDrawing(scene, reader.scene);
    expect(frame.background).toEqual(new THREE.Color('#eef1f5').toArray());
  });

  it('keeps the vertices of a translated primitive (not the primitive’s parameters)', () => {
    const { arrow, reader, send } = setup();
    send();
    // The arrow's shaft is a CylinderGeometry translated by 0.5: rebuilt from its parameters it
    // would stand about its middle instead of on the origin.
    const shaft = arrow.object.children[0] as THREE.Mesh;
    const copy = byId(reader.scene).get(shaft.uuid) as THREE.Mesh;
    const y = Array.from(copy.geometry.getAttribute('position').array).filter(
      (_, i) => i % 3 === 1,
    );
    expect(Math.min(...y)).toBeCloseTo(0, 12);
    expect(Math.max(...y)).toBeCloseTo(1, 12);
  });

  it('sends nothing but the camera when nothing changed', () => {
    const { send } = setup();
    send();
    const frame = send();
    expect(frame.ops).toEqual([]);
    expect(frame.moved).toEqual([]);
  });

  it('sends a moved object as its matrix alone, and the copy follows it', () => {
    const { scene, model, arrow, reader, send } = setup();
    send();
    model.quaternion.setFromAxisAngle(new THREE.Vector3(0, 0, 1), 0.7);
    model.scale.setScalar(0.8);
    arrow.object.position.set(0.2, -0.1, 0.4);
    const frame = send();
    expect(frame.ops).toEqual([]);
    expect([...frame.moved].sort()).toEqual([model.uuid, arrow.object.uuid].sort());
    expect(frame.matrices).toHaveLength(32);
    scene.updateMatrixWorld();
    expectSameDrawing(scene, reader.scene);
    // Moved back, it is sent again: what was sent is kept up to date in place.
    model.quaternion.identity();
    model.scale.setScalar(1);
    expect(send().moved).toEqual([model.uuid]);
    expectSameDrawing(scene, reader.scene);
  });

  it('sends an object added and moved in one frame as its add, and its next move as a matrix', () => {
    const { scene, root, reader, send } = setup();
    send();
    const added = new THREE.Group();
    root.add(added);
    added.position.set(0.3, 0, 0);
    const first = send();
    expect(kinds(first.ops)).toEqual(['add']);
    expect(first.moved).toEqual([]);
    added.position.set(0.6, 0, 0);
    expect(send().moved).toEqual([added.uuid]);
    scene.updateMatrixWorld();
    expectSameDrawing(scene, reader.scene);
  });

  it('sends the whole state of an object moved to another parent and turned in one frame', () => {
    const { scene, root, model, arrow, reader, send } = setup();
    send();
    arrow.object.add(model);
    model.rotation.set(0, 0.4, 0);
    const frame = send();
    expect(frame.ops).toEqual([expect.objectContaining({ op: 'update', id: model.uuid })]);
    expect(frame.moved).toEqual([]);
    scene.updateMatrixWorld();
    expectSameDrawing(scene, reader.scene);
    expect(byId(reader.scene).get(model.uuid)!.parent!.uuid).toBe(arrow.object.uuid);
    expect(root.children).not.toContain(model);
  });

  it('sends the whole state of an object that moved and changed something else', () => {
    const { scene, model, reader, send } = setup();
    send();
    model.position.set(0, 1, 0);
    model.renderOrder = 3;
    const frame = send();
    expect(frame.ops).toEqual([expect.objectContaining({ op: 'update', id: model.uuid })]);
    expect(frame.moved).toEqual([]);
    scene.updateMatrixWorld();
    expectSameDrawing(scene, reader.scene);
  });

  it('sends rewritten buffers and draw ranges, not whole geometries, when a trail is redrawn', () => {
    const { scene, trail, markers, reader, send } = setup();
    send();
    trail.set([0, 0, 0, 0, 1, 0, 0, 1, 1, 1, 1, 1, 2, 1, 1]);
    markers.set([1, 2, 3]);
    const frame = send();
    expect(new Set(kinds(frame.ops))).toEqual(new Set(['attribute', 'drawRange']));
    expectSameDrawing(scene, reader.scene);
  });

  it('carries a material’s new colour and opacity exactly, and rebuilds it after needsUpdate', () => {
    const { scene, arrow, model, reader, send } = setup();
    send();
    // A colour no 8-bit hex can hold: the copy must not round it.
    arrow.setColor(new THREE.Color(0.123456789, 0.5, 0.987654321));
    let frame = send();
    expect(kinds(frame.ops)).toEqual(['materialValues']);
    expectSameDrawing(scene, reader.scene);
    // setOpacity also sets needsUpdate (transparency changes the shader): a rebuild.
    arrow.setOpacity(0.61);
    frame = send();
    expect(kinds(frame.ops)).toEqual(['material']);
    expectSameDrawing(scene, reader.scene);
    const material = model.material as THREE.MeshStandardMaterial;
    material.flatShading = true;
    material.needsUpdate = true;
    frame = send();
    expect(frame.ops).toEqual([expect.objectContaining({ op: 'material', id: material.uuid })]);
    const copy = byId(reader.scene).get(model.uuid) as THREE.Mesh;
    expect((copy.material as THREE.MeshStandardMaterial).flatShading).toBe(true);
  });

  it('follows each kind of uniform and material value in place, and sends a shared material once', () => {
    const { scene, root, reader, send } = setup();
    const shared = new THREE.ShaderMaterial({
      uniforms: {
        tint: { value: new THREE.Color(0.2, 0.4, 0.6) },
        size: { value: 1.5 },
        offset: { value: new THREE.Vector2(0.25, -0.25) },
        clip: { value: new THREE.Vector4(0, 0, 1, 1) },
        light: { value: new THREE.Vector3(0, 0, 1) },
        basis: { value: new THREE.Matrix3() },
        pose: { value: new THREE.Matrix4() },
      },
      vertexShader: 'void main() { gl_Position = vec4(0.0); }',
      fragmentShader: 'void main() { gl_FragColor = vec4(1.0); }',
    });
    const a = new THREE.Mesh(new THREE.PlaneGeometry(), shared);
    const b = new THREE.Mesh(new THREE.PlaneGeometry(), shared);
    root.add(a, b);
    let frame = send();
    expect(frame.ops.filter((op) => op.op === 'material' && op.id === shared.uuid)).toHaveLength(1);
    const copy = (byId(reader.scene).get(a.uuid) as THREE.Mesh).material as THREE.ShaderMaterial;
    expect(copy).toBe((byId(reader.scene).get(b.uuid) as THREE.Mesh).material);
    const changes: [string, () => void, (u: THREE.ShaderMaterial['uniforms']) => unknown][] = [
      ['colour', () => shared.uniforms.tint!.value.setRGB(0.3, 0.4, 0.6), (u) => u.tint!.value.r],
      ['number', () => (shared.uniforms.size!.value = 2.5), (u) => u.size!.value],
      ['vector2', () => shared.uniforms.offset!.value.setY(0.75), (u) => u.offset!.value.y],
      ['vector4', () => shared.uniforms.clip!.value.setW(0.5), (u) => u.clip!.value.w],
      [
        'matrix',
        () => shared.uniforms.basis!.value.elements.splice(4, 1, 2),
        (u) => u.basis!.value.elements[4],
      ],
      ['vector3', () => shared.uniforms.light!.value.setZ(-1), (u) => u.light!.value.z],
      [
        'matrix4',
        () => shared.uniforms.pose!.value.makeTranslation(0, 0, 2),
        (u) => u.pose!.value.elements[14],
      ],
    ];
    for (const [kind, change, read] of changes) {
      change();
      frame = send();
      expect(kinds(frame.ops), kind).toEqual(['materialValues']);
      expect(read(copy.uniforms), kind).toBe(read(shared.uniforms));
      expect(kinds(send().ops), `${kind}, then nothing`).toEqual([]);
    }
    shared.opacity = 0.5;
    shared.depthTest = false;
    expect(kinds(send().ops)).toEqual(['materialValues']);
    expect([copy.opacity, copy.depthTest]).toEqual([0.5, false]);
    expectSameDrawing(scene, reader.scene);
  });

  it('hides, shows and removes objects, and drops what no object uses any more', () => {
    const { scene, root, trail, reader, send } = setup();
    send();
    trail.object.visible = false;
    send();
    expect(byId(reader.scene).get(trail.object.uuid)!.visible).toBe(false);
    root.remove(trail.object);
    const frame = send();
    expect(kinds(frame.ops).sort()).toEqual(['dropGeometry', 'dropMaterial', 'remove']);
    expect(byId(reader.scene).has(trail.object.uuid)).toBe(false);
    expectSameDrawing(scene, reader.scene);
    root.add(trail.object);
    send();
    expectSameDrawing(scene, reader.scene);
  });

  it('gives the copy the named render hook, and refuses a bare onBeforeRender with the fix', () => {
    const { root, trail, reader, send } = setup();
    send();
    const copy = byId(reader.scene).get(trail.object.uuid)!;
    expect(copy.onBeforeRender).toBe(trail.object.onBeforeRender);
    const custom = new THREE.Mesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial());
    custom.name = 'custom';
    custom.onBeforeRender = () => undefined;
    root.add(custom);
    expect(() => send()).toThrow(/"custom" has an onBeforeRender function.*useRenderHook/);
    useRenderHook(custom, 'pointHalfHeight');
    send();
    // The refusal recorded nothing as sent: the copy now has the object, its geometry and material.
    const customCopy = byId(reader.scene).get(custom.uuid) as THREE.Mesh;
    expect(customCopy.onBeforeRender).toBe(custom.onBeforeRender);
    expect(customCopy.material).toBeInstanceOf(THREE.MeshBasicMaterial);
    expect((customCopy.material as THREE.Material).visible).toBe(true);
  });

  it('refuses what it cannot draw, and says what to use instead', () => {
    const { root, send } = setup();
    send();
    const instanced = new THREE.InstancedMesh(
      new THREE.BoxGeometry(),
      new THREE.MeshBasicMaterial(),
      4,
    );
    root.add(instanced);
    expect(() => send()).toThrow(/InstancedMesh is not mirrored.*merge/);
    root.remove(instanced);
    const textured = new THREE.Mesh(
      new THREE.PlaneGeometry(),
      new THREE.MeshBasicMaterial({ map: new THREE.DataTexture(new Uint8Array(4), 1, 1) }),
    );
    root.add(textured);
    expect(() => send()).toThrow(/has a texture.*CSS label/);
  });

  it('rebuilds a replaced geometry, a resized attribute and a rewritten index', () => {
    const { scene, model, reader, send } = setup();
    send();
    model.geometry = new THREE.BoxGeometry(0.5, 0.5, 0.5);
    send();
    expectSameDrawing(scene, reader.scene);
    const positions = model.geometry.getAttribute('position') as THREE.BufferAttribute;
    model.geometry.setAttribute(
      'position',
      new THREE.BufferAttribute(new Float32Array([...positions.array, 9, 9, 9]), 3),
    );
    send();
    expectSameDrawing(scene, reader.scene);
    const index = model.geometry.index!;
    (index.array as Uint16Array).reverse();
    index.needsUpdate = true;
    send();
    const copy = byId(reader.scene).get(model.uuid) as THREE.Mesh;
    expect(Array.from(copy.geometry.index!.array)).toEqual(Array.from(index.array));
  });

  it('follows the background colour and drops a removed group with everything in it', () => {
    const { scene, root, reader, send } = setup();
    send();
    (scene.background as THREE.Color).set('#1d222b');
    send();
    expect((reader.scene.background as THREE.Color).toArray()).toEqual(
      (scene.background as THREE.Color).toArray(),
    );
    const group = new THREE.Group();
    group.add(new THREE.Mesh(new THREE.BoxGeometry(), new THREE.MeshBasicMaterial()));
    root.add(group);
    send();
    scene.remove(root);
    const frame = send();
    expect(kinds(frame.ops)).toContain('remove');
    let left = 0;
    reader.scene.traverse((o) => {
      if ((o as THREE.Mesh).isMesh) left += 1;
    });
    expect(left).toBe(0);
  });

  it('moves an object to a new parent in the copy', () => {
    const { scene, root, model, reader, send } = setup();
    send();
    const other = new THREE.Group();
    other.position.set(0, 0, 2);
    scene.add(other);
    send();
    other.add(model);
    send();
    expect(byId(reader.scene).get(model.uuid)!.parent!.uuid).toBe(other.uuid);
    expect(root.children).not.toContain(model);
    scene.updateMatrixWorld();
    expectSameDrawing(scene, reader.scene);
  });

  it('passes the camera’s matrices through unchanged', () => {
    const { camera, reader, send } = setup();
    camera.position.set(1, -5, 2);
    camera.lookAt(0, 0, 0);
    camera.fov = 50;
    camera.updateProjectionMatrix();
    send();
    expect(reader.camera.matrixWorld.elements).toEqual(camera.matrixWorld.elements);
    expect(reader.camera.projectionMatrix.elements).toEqual(camera.projectionMatrix.elements);
  });
});
