/**
 * The small airplane that the Euler and gimbal lessons turn: an asymmetric model, so that every
 * orientation reads at a glance. Shared here because lessons never import each other.
 */
import * as THREE from 'three';

/**
 * An airplane of boxes along +x (nose), wings along y, fin up along +z: about 1.4 units long.
 * A `ghost` is one see-through colour, for a second orientation beside the model.
 */
export function createAirplane(
  track: <T extends { dispose(): void }>(r: T) => T,
  color: THREE.ColorRepresentation = '#E69F00',
  ghost?: { readonly opacity: number },
): THREE.Group {
  const group = new THREE.Group();
  group.name = ghost ? 'airplane-ghost' : 'airplane';
  const see = ghost
    ? { transparent: true, opacity: ghost.opacity, depthWrite: false }
    : ({} as THREE.MeshStandardMaterialParameters);
  const mat = (c: THREE.ColorRepresentation, extra: THREE.MeshStandardMaterialParameters = {}) =>
    track(
      new THREE.MeshStandardMaterial({
        color: ghost ? color : c,
        roughness: 0.5,
        metalness: 0.05,
        ...extra,
        ...see,
      }),
    );
  const body = mat(color);
  const dark = mat('#b87c00');
  const wing = mat('#f2c45a');
  const glass = mat('#3b4a5c', { roughness: 0.25 });
  const add = (
    geometry: THREE.BufferGeometry,
    material: THREE.Material,
    x: number,
    y: number,
    z: number,
  ) => {
    const mesh = new THREE.Mesh(track(geometry), material);
    mesh.position.set(x, y, z);
    group.add(mesh);
    return mesh;
  };
  add(new THREE.BoxGeometry(1.1, 0.2, 0.2), body, 0, 0, 0);
  const nose = add(new THREE.ConeGeometry(0.1, 0.3, 20), dark, 0.7, 0, 0);
  nose.rotation.z = -Math.PI / 2;
  add(new THREE.BoxGeometry(0.32, 1.5, 0.04), wing, 0.08, 0, 0);
  add(new THREE.BoxGeometry(0.18, 0.56, 0.035), wing, -0.48, 0, 0.02);
  add(new THREE.BoxGeometry(0.22, 0.035, 0.32), dark, -0.47, 0, 0.24);
  add(new THREE.BoxGeometry(0.22, 0.14, 0.09), glass, 0.28, 0, 0.13);
  return group;
}
