/**
 * The trail and marker buffers that the slerp lesson redraws: single non-instanced draws whose
 * buffers are written in place (three.js geometry works in Node; nothing here needs WebGL).
 */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { mergeColored } from '../../src/render/merge';
import { createMarkers, createTrail } from '../../src/render/trail';

const attr = (g: THREE.BufferGeometry, name: string) => g.getAttribute(name).array as Float32Array;

describe('createTrail', () => {
  it('gives each segment its start and end on all four corners, and draws only the used ones', () => {
    const trail = createTrail({ color: '#56B4E9', capacity: 5 });
    trail.set([0, 0, 0, 1, 0, 0, 1, 2, 0]);
    const g = trail.object.geometry;
    expect(g.drawRange.count).toBe(2 * 6);
    const starts = attr(g, 'instanceStart');
    const ends = attr(g, 'instanceEnd');
    for (let c = 0; c < 4; c++) {
      expect([...starts.slice(3 * c, 3 * c + 3)]).toEqual([0, 0, 0]);
      expect([...ends.slice(3 * c, 3 * c + 3)]).toEqual([1, 0, 0]);
      expect([...starts.slice(12 + 3 * c, 12 + 3 * c + 3)]).toEqual([1, 0, 0]);
      expect([...ends.slice(12 + 3 * c, 12 + 3 * c + 3)]).toEqual([1, 2, 0]);
    }
    // The index of segment 1 points at its own corners only.
    const index = g.getIndex()!.array;
    expect(Math.min(...index.slice(6, 12))).toBe(4);
    expect(Math.max(...index.slice(6, 12))).toBe(7);
    trail.dispose();
  });

  it('keeps to its capacity and hides itself below two points', () => {
    const trail = createTrail({ color: 'red', capacity: 3 });
    trail.set([0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0, 4, 0, 0]);
    expect(trail.object.geometry.drawRange.count).toBe(2 * 6);
    trail.set([0, 0, 0]);
    expect(trail.object.visible).toBe(false);
    expect(trail.object.geometry.drawRange.count).toBe(0);
  });

  it('writes cumulative lengths for dashed trails', () => {
    const trail = createTrail({ color: 'red', capacity: 4, dashed: true });
    trail.set([0, 0, 0, 3, 4, 0, 3, 4, 12]);
    const g = trail.object.geometry;
    expect(attr(g, 'instanceDistanceStart')[4]).toBe(5);
    expect(attr(g, 'instanceDistanceEnd')[4]).toBe(17);
  });
});

describe('createMarkers', () => {
  it('places one point per marker and draws only the placed ones', () => {
    const markers = createMarkers({ color: '#E69F00', capacity: 11, radius: 0.04 });
    markers.set([1, 2, 3, -1, 0, 0.5], 2);
    expect(markers.object.geometry.drawRange.count).toBe(2);
    expect([...attr(markers.object.geometry, 'position').slice(0, 6)]).toEqual([
      1, 2, 3, -1, 0, 0.5,
    ]);
    markers.set([0, 0, 0, 1, 1, 1, 2, 2, 2], 20);
    expect(markers.object.geometry.drawRange.count).toBe(3);
    markers.dispose();
  });
});

describe('mergeColored', () => {
  it('makes one geometry with every part’s vertices, each in its own colour', () => {
    const box = new THREE.BoxGeometry(1, 1, 1);
    const cone = new THREE.ConeGeometry(0.5, 1, 8);
    const boxCount = box.getAttribute('position').count;
    const coneCount = cone.getAttribute('position').count;
    const merged = mergeColored([
      { geometry: box, color: '#ff0000' },
      { geometry: cone, color: '#0000ff' },
    ]);
    expect(merged.getAttribute('position').count).toBe(boxCount + coneCount);
    const colors = attr(merged, 'color');
    expect([...colors.slice(0, 3)]).toEqual([1, 0, 0]);
    expect([...colors.slice(3 * boxCount, 3 * boxCount + 3)]).toEqual([0, 0, 1]);
    expect(merged.getIndex()!.count).toBe(box.getIndex()!.count + cone.getIndex()!.count);
  });
});
