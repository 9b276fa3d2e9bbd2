/**
 * The stage's scene, mirrored into the render worker.
 *
 * The main thread keeps the real scene graph: lessons build and change it as before, and the CSS
 * labels and OrbitControls use it. Each frame, `MirrorWriter.frame()` lists what changed since the
 * last frame as plain, structured-clonable data, and the worker's `MirrorReader.apply()` replays it
 * onto its own copy, which it draws. Drawing there keeps the WebGL work, and above all the wait for
 * a software renderer to finish the frame, off the thread that handles the student's input.
 *
 * What is mirrored: the object tree with local matrices, visibility and draw order; meshes, points
 * and lines with their geometry (attributes, index, groups, draw range) and materials (every number,
 * boolean, colour and vector property, ShaderMaterial uniforms, and a rebuild when `needsUpdate`
 * is set); lights (colour, intensity); the camera and a colour background. The writer refuses,
 * with a message that names the alternative, what the lessons do not use: textures (labels are CSS
 * text), instanced, skinned and batched meshes, interleaved and instanced attributes, morph
 * targets, and `onBeforeRender` functions (an object that needs one names it with
 * `useRenderHook`). The stage then draws on the page instead. Not mirrored at all, and not used:
 * fog, layers, light targets and distances, `onAfterRender` and `onBeforeCompile`.
 */
import * as THREE from 'three';
import { isRenderHookName, RENDER_HOOKS, type RenderHookName } from './hooks';

type Id = string;
type Numbers = number[];
/** A property value that crosses threads: a primitive, or the components of a colour or vector. */
type Value = number | boolean | null | { readonly components: Numbers };
type Values = Record<string, Value>;
type TypedArray =
  | Float32Array
  | Float64Array
  | Uint8Array
  | Uint16Array
  | Uint32Array
  | Int8Array
  | Int16Array
  | Int32Array;

interface AttributeData {
  readonly array: TypedArray;
  readonly itemSize: number;
  readonly normalized: boolean;
  readonly usage: number;
}

interface GeometryData {
  readonly id: Id;
  readonly attributes: Record<string, AttributeData>;
  readonly index: TypedArray | null;
  readonly groups: readonly { start: number; count: number; materialIndex?: number }[];
  readonly drawRange: readonly [number, number];
}

type ObjectKind =
  | 'Group'
  | 'Mesh'
  | 'Points'
  | 'Line'
  | 'LineSegments'
  | 'LineLoop'
  | 'HemisphereLight'
  | 'DirectionalLight'
  | 'AmbientLight'
  | 'PointLight';

interface ObjectState {
  readonly parent: Id;
  readonly matrix: Numbers;
  readonly visible: boolean;
  readonly renderOrder: number;
  readonly frustumCulled: boolean;
  readonly geometry: Id | null;
  readonly material: Id | readonly Id[] | null;
  readonly light: Values | null;
}

export type MirrorOp =
  | { readonly op: 'geometry'; readonly data: GeometryData }
  | {
      readonly op: 'attribute';
      readonly geometry: Id;
      readonly name: string;
      readonly array: TypedArray;
    }
  | { readonly op: 'drawRange'; readonly geometry: Id; readonly range: readonly [number, number] }
  | { readonly op: 'material'; readonly id: Id; readonly json: object; readonly looks: Looks }
  | { readonly op: 'materialValues'; readonly id: Id; readonly looks: Looks }
  | {
      readonly op: 'add';
      readonly id: Id;
      readonly kind: ObjectKind;
      readonly name: string;
      readonly hook: RenderHookName | null;
      readonly state: ObjectState;
    }
  | { readonly op: 'update'; readonly id: Id; readonly state: ObjectState }
  | { readonly op: 'remove'; readonly id: Id }
  | { readonly op: 'dropGeometry'; readonly id: Id }
  | { readonly op: 'dropMaterial'; readonly id: Id };

export interface MirrorFrame {
  readonly scene: Id;
  readonly ops: readonly MirrorOp[];
  /**
   * Objects whose local matrix is all that changed, and their new matrices, 16 numbers each in
   * the same order. A slider step mostly moves things: one typed array clones as a copy of bytes,
   * where an `update` op per object cloned a whole state object.
   */
  readonly moved: readonly Id[];
  readonly matrices: Float64Array;
  /** The camera's world matrix and projection matrix, column-major. */
  readonly camera: { readonly world: Numbers; readonly projection: Numbers };
  readonly background: Numbers | null;
}

// ------------------------------------------------------------------------------------------------
// Values

/** The three.js types whose components cross threads, with what is read of them. */
type Components = Partial<
  Record<'isColor' | 'isVector2' | 'isVector3' | 'isVector4' | 'isMatrix3' | 'isMatrix4', boolean>
> &
  Partial<Record<'r' | 'g' | 'b' | 'x' | 'y' | 'z' | 'w', number>> & {
    elements?: Numbers;
    toArray(): Numbers;
  };

const encode = (value: unknown): Value | undefined => {
  if (typeof value === 'number' || typeof value === 'boolean' || value === null) return value;
  if (typeof value !== 'object') return undefined;
  const v = value as Components;
  if (v.isColor || v.isVector2 || v.isVector3 || v.isVector4 || v.isMatrix3 || v.isMatrix4)
    // Raw components: Color.getHex() would round to 8 bits and convert colour space.
    return { components: v.toArray() };
  return undefined;
};

/** Writes `value` into `target[key]`: assigns a primitive, fills a colour or vector in place. */
function assign(target: Record<string, unknown>, key: string, value: Value): void {
  if (value !== null && typeof value === 'object') {
    const slot = target[key] as { fromArray?: (a: Numbers) => unknown } | undefined;
    slot?.fromArray?.(value.components);
  } else {
    target[key] = value;
  }
}

function applyValues(target: object, values: Values): void {
  for (const [key, value] of Object.entries(values))
    assign(target as Record<string, unknown>, key, value);
}

/** Whether a colour, vector or matrix still has the components `c` that `encode` took from it. */
function componentsEqual(value: unknown, c: Numbers): boolean {
  if (value === null || typeof value !== 'object') return false;
  const v = value as Components;
  if (v.isColor) return c.length === 3 && v.r === c[0] && v.g === c[1] && v.b === c[2];
  if (v.isVector2) return c.length === 2 && v.x === c[0] && v.y === c[1];
  if (v.isVector3) return c.length === 3 && v.x === c[0] && v.y === c[1] && v.z === c[2];
  if (v.isVector4)
    return c.length === 4 && v.x === c[0] && v.y === c[1] && v.z === c[2] && v.w === c[3];
  const e = v.isMatrix3 || v.isMatrix4 ? v.elements : undefined;
  if (!e || e.length !== c.length) return false;
  for (let i = 0; i < c.length; i++) if (e[i] !== c[i]) return false;
  return true;
}

/**
 * Whether `value` still equals what was sent as `sent`. It runs for every property of every
 * material on every frame, so it reads in place: copying each colour out made enough garbage for
 * the page to collect it about once every ten inputs, a millisecond and a half each time.
 */
function unchanged(value: unknown, sent: Value | undefined): boolean {
  if (sent === undefined) return false;
  if (sent === null || typeof sent !== 'object')
    return value === sent || (Number.isNaN(value) && Number.isNaN(sent));
  return componentsEqual(value, sent.components);
}

/** Whether every value in `sent` still holds on `target` (the per-frame check). */
function valuesUnchanged(target: object, sent: Values): boolean {
  const record = target as Record<string, unknown>;
  for (const key in sent) if (!unchanged(record[key], sent[key])) return false;
  return true;
}

/** A material's looks: its own number, boolean, colour and vector properties, and its uniforms. */
interface Looks {
  readonly props: Values;
  /** ShaderMaterial uniforms' values, by uniform name. */
  readonly uniforms: Values;
}

// Own properties that are identity or bookkeeping, not looks.
const SKIPPED = new Set(['version', 'uuid', 'name', 'type', 'userData', 'uniforms', 'defines']);

/** The `value` of each uniform, as an object that `valuesUnchanged` and `applyValues` can read. */
const NO_UNIFORMS: Readonly<Record<string, THREE.IUniform>> = Object.freeze({});
const uniformValues = (material: THREE.Material): Readonly<Record<string, THREE.IUniform>> =>
  (material as THREE.ShaderMaterial).uniforms ?? NO_UNIFORMS;

function looksOf(material: THREE.Material): Looks {
  const props: Values = {};
  const record = material as unknown as Record<string, unknown>;
  for (const key of Object.keys(record)) {
    if (SKIPPED.has(key) || key.startsWith('is') || key.startsWith('on')) continue;
    const value = encode(record[key]);
    if (value !== undefined) props[key] = value;
  }
  const uniforms: Values = {};
  for (const [name, uniform] of Object.entries(uniformValues(material))) {
    const value = encode(uniform.value);
    if (value !== undefined) uniforms[name] = value;
  }
  return { props, uniforms };
}

/**
 * What was sent of a material's looks, as parallel lists: walking them is the per-frame check of
 * every material, and it is several times faster than walking the keys of `Looks.props`.
 */
interface LooksCheck {
  readonly keys: readonly string[];
  readonly values: readonly Value[];
  readonly uniformNames: readonly string[];
  readonly uniformValues: readonly Value[];
}

const looksCheck = (looks: Looks): LooksCheck => ({
  keys: Object.keys(looks.props),
  values: Object.values(looks.props),
  uniformNames: Object.keys(looks.uniforms),
  uniformValues: Object.values(looks.uniforms),
});

function looksUnchanged(material: THREE.Material, sent: LooksCheck): boolean {
  const record = material as unknown as Record<string, unknown>;
  for (let i = 0; i < sent.keys.length; i++)
    if (!unchanged(record[sent.keys[i]!], sent.values[i])) return false;
  const uniforms = uniformValues(material);
  for (let i = 0; i < sent.uniformNames.length; i++)
    if (!unchanged(uniforms[sent.uniformNames[i]!]?.value, sent.uniformValues[i])) return false;
  return true;
}

function applyLooks(material: THREE.Material, looks: Looks): void {
  applyValues(material, looks.props);
  const uniforms = uniformValues(material);
  for (const [name, value] of Object.entries(looks.uniforms)) {
    const uniform = uniforms[name];
    if (uniform) assign(uniform as unknown as Record<string, unknown>, 'value', value);
  }
}

function lightValues(object: THREE.Object3D): Values | null {
  const light = object as THREE.Light & { groundColor?: THREE.Color };
  if (!light.isLight) return null;
  const values: Values = { intensity: light.intensity, color: encode(light.color)! };
  if (light.groundColor) values.groundColor = encode(light.groundColor)!;
  return values;
}

function kindOf(object: THREE.Object3D): ObjectKind {
  const o = object as Partial<THREE.Mesh & THREE.Points & THREE.LineSegments & THREE.LineLoop> &
    THREE.Object3D;
  const special = object as {
    isInstancedMesh?: boolean;
    isSkinnedMesh?: boolean;
    isBatchedMesh?: boolean;
  };
  const unsupported = special.isInstancedMesh
    ? 'InstancedMesh'
    : special.isSkinnedMesh
      ? 'SkinnedMesh'
      : special.isBatchedMesh
        ? 'BatchedMesh'
        : null;
  if (unsupported)
    throw new Error(
      `mirror: a ${unsupported} is not mirrored into the render worker. Use plain meshes (merge them with render/merge.ts), or points.`,
    );
  if (o.isMesh) return 'Mesh';
  if (o.isPoints) return 'Points';
  if (o.isLineSegments) return 'LineSegments';
  if (o.isLineLoop) return 'LineLoop';
  if (o.isLine) return 'Line';
  if (object.type === 'HemisphereLight' || object.type === 'DirectionalLight') return object.type;
  if (object.type === 'AmbientLight' || object.type === 'PointLight') return object.type;
  if ((object as THREE.Sprite).isSprite || (object as THREE.Light).isLight)
    throw new Error(
      `mirror: a ${object.type} cannot be drawn by the render worker. Use a mesh or points, or draw it as a CSS label.`,
    );
  // Groups, CSS labels and other plain nodes: they only carry a transform.
  return 'Group';
}

// ------------------------------------------------------------------------------------------------
// Writer (main thread)

interface SentAttribute {
  readonly name: string;
  readonly attribute: THREE.BufferAttribute;
  version: number;
  readonly length: number;
}

// Each record keeps the number of the last frame that saw it: what a frame did not see has left
// the scene. (Sets of what each frame saw were garbage on every frame.)
interface SentGeometry {
  readonly geometry: THREE.BufferGeometry;
  /** Each attribute as it was sent, in `geometry.attributes` order, with its version then. */
  readonly attributes: SentAttribute[];
  index: SentAttribute | null;
  range: readonly [number, number];
  seen: number;
}

interface SentMaterial {
  readonly material: THREE.Material;
  readonly version: number;
  looks: LooksCheck;
  seen: number;
}

interface SentObject {
  readonly object: THREE.Object3D;
  state: ObjectState;
  /** The local matrix last sent, in `state` or in a frame's `moved`: the writer's own copy. */
  readonly matrix: Float64Array;
  seen: number;
}

const sentAttribute = (name: string, attribute: THREE.BufferAttribute): SentAttribute => ({
  name,
  attribute,
  version: attribute.version,
  length: attribute.array.length,
});

/** Sends an attribute's array again if it was rewritten (the index is the attribute named ''). */
function rewritten(ops: MirrorOp[], geometry: Id, was: SentAttribute | null): void {
  if (!was || was.version === was.attribute.version) return;
  was.version = was.attribute.version;
  ops.push({
    op: 'attribute',
    geometry,
    name: was.name,
    array: (was.attribute.array as TypedArray).slice(),
  });
}

/** Whether `geometry` has other attributes or index than were sent, or arrays of other lengths. */
function structureChanged(geometry: THREE.BufferGeometry, sent: SentGeometry): boolean {
  const index = geometry.index;
  if ((sent.index?.attribute ?? null) !== index) return true;
  if (index && sent.index!.length !== index.array.length) return true;
  let i = 0;
  for (const name in geometry.attributes) {
    const was = sent.attributes[i++];
    const a = geometry.attributes[name] as THREE.BufferAttribute;
    // A new array of another length cannot be written into the worker's buffer.
    if (!was || was.name !== name || was.attribute !== a || was.length !== a.array.length)
      return true;
  }
  return i !== sent.attributes.length;
}

export interface MirrorWriter {
  /** What changed since the last call (everything, the first time). Updates world matrices first. */
  frame(): MirrorFrame;
}

/** The object's named per-draw hook; a bare onBeforeRender function cannot cross threads. */
function hookOf(object: THREE.Object3D): RenderHookName | null {
  const hook = object.userData.renderHook as unknown;
  if (isRenderHookName(hook)) return hook;
  if (object.onBeforeRender !== THREE.Object3D.prototype.onBeforeRender)
    throw new Error(
      `mirror: "${object.name || object.type}" has an onBeforeRender function, which cannot run in the render worker. Give it a named hook with useRenderHook (render/hooks.ts).`,
    );
  return null;
}

/** Whether `object` is as `sent` describes it, apart from its matrix (read in place). */
function sameButMatrix(object: THREE.Object3D, parent: Id, sent: ObjectState): boolean {
  const drawable = object as Partial<THREE.Mesh> & THREE.Object3D;
  const material = drawable.material;
  if (
    sent.parent !== parent ||
    sent.visible !== object.visible ||
    sent.renderOrder !== object.renderOrder ||
    sent.frustumCulled !== object.frustumCulled ||
    sent.geometry !== (drawable.geometry?.uuid ?? null)
  )
    return false;
  if (Array.isArray(material)) {
    const ids = sent.material;
    if (!Array.isArray(ids) || ids.length !== material.length) return false;
    for (let i = 0; i < ids.length; i++) if (ids[i] !== material[i]!.uuid) return false;
  } else if (sent.material !== (material?.uuid ?? null)) {
    return false;
  }
  return !sent.light || valuesUnchanged(object, sent.light);
}

function sameMatrix(object: THREE.Object3D, sent: Float64Array): boolean {
  const m = object.matrix.elements;
  for (let i = 0; i < 16; i++) if (sent[i] !== m[i]) return false;
  return true;
}

function geometryData(geometry: THREE.BufferGeometry): GeometryData {
  if ((geometry as THREE.InstancedBufferGeometry).isInstancedBufferGeometry)
    throw new Error(
      'mirror: instanced geometry is not mirrored into the render worker. Merge the parts (see render/merge.ts) or draw them as points.',
    );
  if (Object.keys(geometry.morphAttributes).length > 0)
    throw new Error(
      'mirror: morph targets are not mirrored into the render worker. Bake the shape into the position attribute.',
    );
  const attributes: Record<string, AttributeData> = {};
  for (const [name, attribute] of Object.entries(geometry.attributes)) {
    if ((attribute as THREE.InterleavedBufferAttribute).isInterleavedBufferAttribute)
      throw new Error(
        `mirror: the interleaved attribute "${name}" is not mirrored into the render worker. Use a plain BufferAttribute.`,
      );
    const a = attribute as THREE.BufferAttribute;
    if ((a as THREE.InstancedBufferAttribute).isInstancedBufferAttribute)
      throw new Error(
        `mirror: the instanced attribute "${name}" is not mirrored into the render worker. Use a plain BufferAttribute, or merge the parts (see render/merge.ts).`,
      );
    attributes[name] = {
      // A copy: the main thread keeps writing into its own array.
      array: (a.array as TypedArray).slice(),
      itemSize: a.itemSize,
      normalized: a.normalized,
      usage: a.usage,
    };
  }
  return {
    id: geometry.uuid,
    attributes,
    index: geometry.index ? (geometry.index.array as TypedArray).slice() : null,
    groups: geometry.groups.map((g) => ({ ...g })),
    drawRange: [geometry.drawRange.start, geometry.drawRange.count],
  };
}

function materialJson(material: THREE.Material): object {
  const json = material.toJSON() as unknown as Record<string, unknown>;
  if (json.textures || json.images)
    throw new Error(
      `mirror: the ${material.type} has a texture, which the render worker does not receive. Draw text as a CSS label (createLabel), or colour by vertex.`,
    );
  // A ShaderMaterial subclass (LineMaterial) is rebuilt from its shaders, uniforms and defines.
  if (
    (material as THREE.ShaderMaterial).isShaderMaterial &&
    !(material as THREE.RawShaderMaterial).isRawShaderMaterial
  )
    json.type = 'ShaderMaterial';
  return json;
}

export function createMirrorWriter(scene: THREE.Scene, camera: THREE.Camera): MirrorWriter {
  const objects = new Map<Id, SentObject>();
  const geometries = new Map<Id, SentGeometry>();
  const materials = new Map<Id, SentMaterial>();
  let stamp = 0;
  let ops: MirrorOp[] = [];
  let moved: Id[] = [];
  // This frame's moved matrices, in a list reused from frame to frame.
  const matrices: number[] = [];

  const syncGeometry = (geometry: THREE.BufferGeometry): void => {
    const sent = geometries.get(geometry.uuid);
    if (sent?.seen === stamp) return;
    if (!sent || structureChanged(geometry, sent)) {
      ops.push({ op: 'geometry', data: geometryData(geometry) });
      const index = geometry.index;
      geometries.set(geometry.uuid, {
        geometry,
        attributes: Object.entries(geometry.attributes).map(([name, a]) =>
          sentAttribute(name, a as THREE.BufferAttribute),
        ),
        index: index ? sentAttribute('', index) : null,
        range: [geometry.drawRange.start, geometry.drawRange.count],
        seen: stamp,
      });
      return;
    }
    sent.seen = stamp;
    for (const was of sent.attributes) rewritten(ops, geometry.uuid, was);
    rewritten(ops, geometry.uuid, sent.index);
    const { start, count } = geometry.drawRange;
    if (sent.range[0] !== start || sent.range[1] !== count) {
      sent.range = [start, count];
      ops.push({ op: 'drawRange', geometry: geometry.uuid, range: sent.range });
    }
  };

  const syncMaterial = (material: THREE.Material): void => {
    const sent = materials.get(material.uuid);
    if (sent?.seen === stamp) return;
    if (!sent || sent.material !== material || sent.version !== material.version) {
      // New, or `needsUpdate` (defines or shaders changed): rebuilt in the worker.
      const looks = looksOf(material);
      ops.push({ op: 'material', id: material.uuid, json: materialJson(material), looks });
      materials.set(material.uuid, {
        material,
        version: material.version,
        looks: looksCheck(looks),
        seen: stamp,
      });
      return;
    }
    sent.seen = stamp;
    if (!looksUnchanged(material, sent.looks)) {
      const looks = looksOf(material);
      sent.looks = looksCheck(looks);
      ops.push({ op: 'materialValues', id: material.uuid, looks });
    }
  };

  const visit = (object: THREE.Object3D, parent: Id): void => {
    const drawable = object as Partial<THREE.Mesh> & THREE.Object3D;
    const geometry = drawable.geometry ?? null;
    const material = drawable.material ?? null;
    const sent = objects.get(object.uuid);
    const isNew = !sent || sent.object !== object;
    // Checked before anything of it is recorded as sent, so a refusal leaves no half-sent state.
    const kind = isNew ? kindOf(object) : null;
    const hook = isNew ? hookOf(object) : null;
    if (geometry) syncGeometry(geometry);
    if (Array.isArray(material)) for (const m of material) syncMaterial(m);
    else if (material) syncMaterial(material);
    if (!isNew && sameButMatrix(object, parent, sent.state)) {
      if (!sameMatrix(object, sent.matrix)) {
        const m = object.matrix.elements;
        sent.matrix.set(m);
        for (let i = 0; i < 16; i++) matrices.push(m[i]!);
        moved.push(object.uuid);
      }
    } else {
      const state: ObjectState = {
        parent,
        matrix: object.matrix.elements.slice(),
        visible: object.visible,
        renderOrder: object.renderOrder,
        frustumCulled: object.frustumCulled,
        geometry: geometry?.uuid ?? null,
        material: Array.isArray(material) ? material.map((m) => m.uuid) : (material?.uuid ?? null),
        light: lightValues(object),
      };
      if (isNew) {
        ops.push({ op: 'add', id: object.uuid, kind: kind!, name: object.name, hook, state });
        objects.set(object.uuid, {
          object,
          state,
          matrix: Float64Array.from(state.matrix),
          seen: stamp,
        });
      } else {
        ops.push({ op: 'update', id: object.uuid, state });
        sent.state = state;
        sent.matrix.set(state.matrix);
      }
    }
    if (sent && !isNew) sent.seen = stamp;
    const children = object.children;
    for (let i = 0; i < children.length; i++) visit(children[i]!, object.uuid);
  };

  return {
    frame() {
      scene.updateMatrixWorld();
      camera.updateMatrixWorld();
      stamp += 1;
      ops = [];
      moved = [];
      matrices.length = 0;
      const children = scene.children;
      for (let i = 0; i < children.length; i++) visit(children[i]!, scene.uuid);

      // Whatever left the scene since the last frame (the worker drops a node with its subtree).
      objects.forEach((sent, id) => {
        if (sent.seen === stamp) return;
        objects.delete(id);
        ops.push({ op: 'remove', id });
      });
      geometries.forEach((sent, id) => {
        if (sent.seen === stamp) return;
        geometries.delete(id);
        ops.push({ op: 'dropGeometry', id });
      });
      materials.forEach((sent, id) => {
        if (sent.seen === stamp) return;
        materials.delete(id);
        ops.push({ op: 'dropMaterial', id });
      });

      const background = scene.background as THREE.Color | null;
      return {
        scene: scene.uuid,
        ops,
        moved,
        matrices: new Float64Array(matrices),
        camera: {
          world: camera.matrixWorld.elements.slice(),
          projection: camera.projectionMatrix.elements.slice(),
        },
        background: background?.isColor ? background.toArray() : null,
      };
    },
  };
}

// ------------------------------------------------------------------------------------------------
// Reader (render worker)

export interface MirrorReader {
  readonly scene: THREE.Scene;
  readonly camera: THREE.PerspectiveCamera;
  apply(frame: MirrorFrame): void;
  /** Frees every geometry and material of the copy. */
  dispose(): void;
}

const MAKE: Readonly<Record<ObjectKind, () => THREE.Object3D>> = {
  Group: () => new THREE.Group(),
  Mesh: () => new THREE.Mesh(),
  Points: () => new THREE.Points(),
  Line: () => new THREE.Line(),
  LineSegments: () => new THREE.LineSegments(),
  LineLoop: () => new THREE.LineLoop(),
  HemisphereLight: () => new THREE.HemisphereLight(),
  DirectionalLight: () => new THREE.DirectionalLight(),
  AmbientLight: () => new THREE.AmbientLight(),
  PointLight: () => new THREE.PointLight(),
};

function makeGeometry(data: GeometryData): THREE.BufferGeometry {
  const geometry = new THREE.BufferGeometry();
  for (const [name, a] of Object.entries(data.attributes)) {
    const attribute = new THREE.BufferAttribute(a.array, a.itemSize, a.normalized);
    attribute.setUsage(a.usage as THREE.Usage);
    geometry.setAttribute(name, attribute);
  }
  if (data.index) geometry.setIndex(new THREE.BufferAttribute(data.index, 1));
  for (const g of data.groups) geometry.addGroup(g.start, g.count, g.materialIndex);
  geometry.setDrawRange(data.drawRange[0], data.drawRange[1]);
  return geometry;
}

export function createMirrorReader(): MirrorReader {
  const scene = new THREE.Scene();
  // The main thread's matrices arrive ready-made: nothing here recomputes them from position,
  // rotation and scale.
  const camera = new THREE.PerspectiveCamera();
  camera.matrixAutoUpdate = false;
  camera.matrixWorldAutoUpdate = false;
  const objects = new Map<Id, THREE.Object3D>();
  const geometries = new Map<Id, THREE.BufferGeometry>();
  const materials = new Map<Id, THREE.Material>();
  const loader = new THREE.MaterialLoader();
  // Meshes drawn with a material that has not arrived yet would throw in the renderer.
  const placeholder = new THREE.MeshBasicMaterial({ visible: false });
  let sceneId: Id | null = null;

  const node = (id: Id): THREE.Object3D | undefined => (id === sceneId ? scene : objects.get(id));

  const applyState = (object: THREE.Object3D, state: ObjectState): void => {
    object.matrix.fromArray(state.matrix);
    object.matrixWorldNeedsUpdate = true;
    object.visible = state.visible;
    object.renderOrder = state.renderOrder;
    object.frustumCulled = state.frustumCulled;
    const drawable = object as Partial<THREE.Mesh>;
    if (state.geometry !== null && 'geometry' in drawable)
      drawable.geometry = geometries.get(state.geometry) ?? drawable.geometry!;
    if (state.material !== null && 'material' in drawable) {
      drawable.material = Array.isArray(state.material)
        ? state.material.map((id) => materials.get(id) ?? placeholder)
        : (materials.get(state.material as Id) ?? placeholder);
    }
    if (state.light) applyValues(object, state.light);
    const parent = node(state.parent);
    if (parent && object.parent !== parent) parent.add(object);
  };

  const release = (object: THREE.Object3D): void => {
    object.traverse((o) => objects.delete(o.uuid));
    object.removeFromParent();
  };

  return {
    scene,
    camera,
    apply(frame) {
      sceneId = frame.scene;
      for (const op of frame.ops) {
        switch (op.op) {
          case 'geometry': {
            const old = geometries.get(op.data.id);
            const geometry = makeGeometry(op.data);
            geometries.set(op.data.id, geometry);
            if (old) {
              // Rebuilt (new attributes): the objects drawing it take the new one.
              for (const object of objects.values()) {
                const mesh = object as Partial<THREE.Mesh>;
                if (mesh.geometry === old) mesh.geometry = geometry;
              }
              old.dispose();
            }
            break;
          }
          case 'attribute': {
            const geometry = geometries.get(op.geometry);
            const attribute = op.name === '' ? geometry?.index : geometry?.getAttribute(op.name);
            if (!geometry || !attribute) break;
            (attribute.array as TypedArray).set(op.array);
            (attribute as THREE.BufferAttribute).needsUpdate = true;
            // Culling reads the bounding sphere; let three.js compute it again from the new data.
            geometry.boundingSphere = null;
            geometry.boundingBox = null;
            break;
          }
          case 'drawRange':
            geometries.get(op.geometry)?.setDrawRange(op.range[0], op.range[1]);
            break;
          case 'material': {
            const old = materials.get(op.id);
            const material = loader.parse(op.json);
            applyLooks(material, op.looks);
            materials.set(op.id, material);
            for (const object of objects.values()) {
              const mesh = object as Partial<THREE.Mesh>;
              if (Array.isArray(mesh.material))
                mesh.material = mesh.material.map((m) => (m === old ? material : m));
              else if (old && mesh.material === old) mesh.material = material;
            }
            old?.dispose();
            break;
          }
          case 'materialValues': {
            const material = materials.get(op.id);
            if (material) applyLooks(material, op.looks);
            break;
          }
          case 'add': {
            const existing = objects.get(op.id);
            if (existing) release(existing);
            const object = MAKE[op.kind]();
            object.uuid = op.id;
            object.name = op.name;
            object.matrixAutoUpdate = false;
            if (op.hook)
              object.onBeforeRender = RENDER_HOOKS[op.hook] as THREE.Object3D['onBeforeRender'];
            objects.set(op.id, object);
            applyState(object, op.state);
            break;
          }
          case 'update': {
            const object = objects.get(op.id);
            if (object) applyState(object, op.state);
            break;
          }
          case 'remove': {
            const object = objects.get(op.id);
            if (object) release(object);
            break;
          }
          case 'dropGeometry':
            geometries.get(op.id)?.dispose();
            geometries.delete(op.id);
            break;
          case 'dropMaterial':
            materials.get(op.id)?.dispose();
            materials.delete(op.id);
            break;
        }
      }
      for (let i = 0; i < frame.moved.length; i++) {
        const object = objects.get(frame.moved[i]!);
        if (!object) continue;
        object.matrix.fromArray(frame.matrices, i * 16);
        object.matrixWorldNeedsUpdate = true;
      }
      camera.matrixWorld.fromArray(frame.camera.world);
      camera.matrixWorldInverse.copy(camera.matrixWorld).invert();
      camera.projectionMatrix.fromArray(frame.camera.projection);
      camera.projectionMatrixInverse.copy(camera.projectionMatrix).invert();
      if (frame.background) {
        if (!(scene.background as THREE.Color | null)?.isColor)
          scene.background = new THREE.Color();
        (scene.background as THREE.Color).fromArray(frame.background);
      } else {
        scene.background = null;
      }
    },
    dispose() {
      for (const geometry of geometries.values()) geometry.dispose();
      for (const material of materials.values()) material.dispose();
      geometries.clear();
      materials.clear();
      objects.clear();
      scene.clear();
    },
  };
}
