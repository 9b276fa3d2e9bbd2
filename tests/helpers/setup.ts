/**
 * Vitest setup file (listed in vite.config.ts `test.setupFiles`): registers the quaternion matchers
 * `toBeRotation`, `toBeQuat`, `toBeVec3` and `toBeUnit` for every test.
 */
import { expect } from 'vitest';
import { quatMatchers } from './quat-matchers';

expect.extend(quatMatchers);
