import fc from 'fast-check';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import {
  boolParam,
  buildHash,
  createUrlState,
  describeInvalid,
  enumParam,
  formatNumber,
  intParam,
  listParam,
  numberParam,
  parseHash,
  QUAT_PART_LIMIT,
  quatParam,
  readParams,
  URL_REST_MS,
  vec3Param,
  writeParams,
} from '../../src/ui/url-state';

describe('numberParam', () => {
  const t = numberParam({ default: 0.5, min: 0, max: 1 });

  it('reads numbers inside its range, including the ends', () => {
    expect(t.parse('0.35')).toBe(0.35);
    expect(t.parse('0')).toBe(0);
    expect(t.parse('1')).toBe(1);
    expect(t.parse('.5')).toBe(0.5);
    expect(t.parse('5e-1')).toBe(0.5);
  });

  it('rejects malformed, non-finite and out-of-range text instead of guessing', () => {
    for (const raw of [
      'abc',
      '',
      ' ',
      '0.3.5',
      '1,5',
      'NaN',
      'Infinity',
      '0x1',
      '1.0001',
      '-0.01',
      '2',
    ]) {
      expect(t.parse(raw), raw).toBeUndefined();
    }
  });

  it('accepts a typeset minus sign as well as a hyphen', () => {
    const angle = numberParam({ default: 0, min: -180, max: 180 });
    expect(angle.parse('\u221245')).toBe(-45);
    expect(angle.parse('-45')).toBe(-45);
  });

  it('writes the shortest text that reads back as the very same number, and no longer', () => {
    expect(t.format(0.35)).toBe('0.35');
    expect(t.format(1)).toBe('1');
    expect(t.format(-0)).toBe('0');
    // A link reproduces the view exactly: a third stays a third, a tiny value stays tiny.
    expect(t.parse(t.format(1 / 3))).toBe(1 / 3);
    expect(t.format(1e-7)).toBe('1e-7');
    expect(t.parse(t.format(1e-7))).toBe(1e-7);
    fc.assert(
      // Normal doubles: a subnormal has fewer digits of precision, so shorter text can still read back.
      fc.property(
        fc.double({ min: 0, max: 1, noNaN: true }).filter((v) => v === 0 || v > 1e-300),
        (v) => {
          const text = t.format(v);
          expect(t.parse(text)).toBe(v === 0 ? 0 : v);
          // No shorter decimal reads back the same: one digit fewer of precision loses it.
          const digits = text.replace(/e.*$/, '').replace(/[-.]/g, '').replace(/^0+/, '').length;
          if (digits > 1) expect(Number(Number(text).toPrecision(digits - 1))).not.toBe(v);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('says what a valid value looks like', () => {
    expect(t.expects).toBe('a number from 0 to 1');
  });
});

describe('formatNumber', () => {
  it('never writes negative zero or trailing zeros', () => {
    expect(formatNumber(-0.0001, 3)).toBe('0');
    expect(formatNumber(-0, 2)).toBe('0');
    expect(formatNumber(2.5, 3)).toBe('2.5');
    expect(formatNumber(10, 0)).toBe('10');
  });
});

describe('intParam, boolParam and enumParam', () => {
  it('reads whole numbers in range only', () => {
    const n = intParam({ default: 8, min: 2, max: 64 });
    expect(n.parse('10')).toBe(10);
    expect(n.parse('10.5')).toBeUndefined();
    expect(n.parse('1')).toBeUndefined();
    expect(n.expects).toBe('a whole number from 2 to 64');
  });

  it('reads switches as 1/0 and the usual words, and writes 1 or 0', () => {
    const b = boolParam(false);
    expect(b.parse('1')).toBe(true);
    expect(b.parse('true')).toBe(true);
    expect(b.parse('off')).toBe(false);
    expect(b.parse('maybe')).toBeUndefined();
    expect(b.format(true)).toBe('1');
  });

  it('reads one of a fixed set of words, ignoring case', () => {
    const method = enumParam(['slerp', 'nlerp', 'lerp'], 'slerp');
    expect(method.parse('LERP')).toBe('lerp');
    expect(method.parse('euler')).toBeUndefined();
    expect(method.expects).toBe('one of slerp, nlerp, lerp');
  });
});

describe('listParam, vec3Param and quatParam', () => {
  it('reads a fixed-length list and rejects the wrong count or a bad item', () => {
    const list = listParam(numberParam({ default: 0, min: -1, max: 1 }), {
      default: [0, 0],
      length: 2,
    });
    expect(list.parse('0.5,-1')).toEqual([0.5, -1]);
    expect(list.parse('0.5')).toBeUndefined();
    expect(list.parse('0.5,2')).toBeUndefined();
    expect(list.format([0.5, -1])).toBe('0.5,-1');
  });

  it('reads an axis and refuses the zero vector when a direction is needed', () => {
    const axis = vec3Param({ default: { x: 0, y: 0, z: 1 }, nonZero: true });
    expect(axis.parse('1,2,3')).toEqual({ x: 1, y: 2, z: 3 });
    expect(axis.parse('0,0,0')).toBeUndefined();
    expect(axis.parse('1,2')).toBeUndefined();
    expect(axis.format({ x: 0, y: -0.5, z: 1 })).toBe('0,-0.5,1');
  });

  it('reads a quaternion scalar first, as the paper writes a + bi + cj + dk', () => {
    const q = quatParam({ default: { w: 1, x: 0, y: 0, z: 0 } });
    expect(q.parse('0.7071,0,0,0.7071')).toEqual({ w: 0.7071, x: 0, y: 0, z: 0.7071 });
    expect(q.format({ w: 1, x: 0, y: 0, z: 0 })).toBe('1,0,0,0');
  });

  it('refuses a part beyond the limit the quaternion field also keeps, and says what the limit is', () => {
    const q = quatParam({ default: { w: 1, x: 0, y: 0, z: 0 } });
    expect(q.parse(`${QUAT_PART_LIMIT},0,0,0`)).toEqual({ w: QUAT_PART_LIMIT, x: 0, y: 0, z: 0 });
    expect(q.parse('2000000,0,0,0')).toBeUndefined();
    expect(q.expects).toContain('from -1000000 to 1000000');
  });
});

describe('hash helpers', () => {
  it('splits a hash into its route and its state', () => {
    const { route, params } = parseHash('#/slerp?t=0.35&axis=0,0,1');
    expect(route).toBe('slerp');
    expect(params.get('t')).toBe('0.35');
    expect(params.get('axis')).toBe('0,0,1');
    expect(parseHash('').route).toBe('');
    expect(parseHash('#/').route).toBe('');
    expect(parseHash('#/errata/').route).toBe('errata');
  });

  it('builds a hash with readable commas', () => {
    expect(buildHash('slerp', new URLSearchParams('t=0.35&axis=0,0,1'))).toBe(
      '#/slerp?t=0.35&axis=0,0,1',
    );
    expect(buildHash('slerp', new URLSearchParams())).toBe('#/slerp');
  });

  const schema = {
    t: numberParam({ default: 0.5, min: 0, max: 1 }),
    method: enumParam(['slerp', 'lerp'], 'slerp'),
  };

  it('loads the valid parameters, and reports each invalid one with what it expected', () => {
    const { values, invalid } = readParams(schema, new URLSearchParams('t=abc&method=lerp'));
    expect(values).toEqual({ t: 0.5, method: 'lerp' });
    expect(invalid).toEqual([{ key: 't', raw: 'abc', expects: 'a number from 0 to 1' }]);
    expect(describeInvalid(invalid[0]!)).toBe('Ignored t=abc: expected a number from 0 to 1');
  });

  it('writes only values that differ from their defaults and keeps other keys', () => {
    const params = new URLSearchParams('other=1&t=0.9');
    writeParams(schema, { t: 0.5, method: 'lerp' }, params);
    expect(params.toString()).toBe('other=1&method=lerp');
  });

  it('round-trips: what it writes, it reads back unchanged', () => {
    const params = new URLSearchParams();
    const values = { t: 0.125, method: 'lerp' as const };
    writeParams(schema, values, params);
    expect(readParams(schema, parseHash(buildHash('slerp', params)).params).values).toEqual(values);
  });

  it('uses the first of a parameter given twice, and names the other with the one used', () => {
    const { values, invalid } = readParams(schema, new URLSearchParams('t=0.3&method=lerp&t=0.7'));
    expect(values).toEqual({ t: 0.3, method: 'lerp' });
    expect(invalid).toEqual([
      { key: 't', raw: '0.7', expects: 'a number from 0 to 1', instead: '0.3' },
    ]);
    expect(describeInvalid(invalid[0]!)).toBe(
      'Ignored t=0.7: this link already sets t=0.3, which is used. Remove one of them',
    );
  });

  it('says nothing of a parameter repeated with the same value', () => {
    const { values, invalid } = readParams(schema, new URLSearchParams('t=0.3&t=0.3'));
    expect(values.t).toBe(0.3);
    expect(invalid).toEqual([]);
  });

  it('uses a later value when the first one given is bad, and names the bad one', () => {
    const { values, invalid } = readParams(schema, new URLSearchParams('t=abc&t=0.7&t=0.9'));
    expect(values.t).toBe(0.7);
    expect(invalid.map(describeInvalid)).toEqual([
      'Ignored t=abc: expected a number from 0 to 1',
      'Ignored t=0.9: this link already sets t=0.7, which is used. Remove one of them',
    ]);
  });

  it('takes the default when no value given reads', () => {
    const { values, invalid } = readParams(schema, new URLSearchParams('t=abc&t=2'));
    expect(values.t).toBe(0.5);
    expect(invalid.map((p) => p.raw)).toEqual(['abc', '2']);
  });

  it('names a parameter the lesson does not know', () => {
    expect(describeInvalid({ key: 'zoom', raw: '3', expects: undefined })).toBe(
      'Ignored zoom=3: this lesson has no setting called “zoom”',
    );
  });
});

describe('createUrlState', () => {
  const schema = { t: numberParam({ default: 0.5, min: 0, max: 1 }) };
  let writes: string[];
  let listeners: Map<string, () => void>;
  const location = { hash: '', pathname: '/course/', search: '', href: '' };

  beforeEach(() => {
    vi.useFakeTimers();
    writes = [];
    listeners = new Map();
    location.hash = '#/slerp';
    vi.stubGlobal('location', location);
    vi.stubGlobal('history', {
      state: null,
      replaceState: (_: unknown, __: string, url: string) => {
        writes.push(url);
        location.hash = url.slice(url.indexOf('#'));
        location.href = `http://host${url}`;
      },
    });
    vi.stubGlobal('addEventListener', (type: string, f: () => void) => listeners.set(type, f));
    vi.stubGlobal('removeEventListener', (type: string) => listeners.delete(type));
  });
  afterEach(() => {
    vi.useRealTimers();
    vi.unstubAllGlobals();
  });

  it('writes a drag to the URL once, with its last value, when the controls rest', () => {
    const url = createUrlState('slerp', () => undefined);
    for (let i = 1; i <= 20; i++) {
      url.write(schema, { t: i / 100 });
      vi.advanceTimersByTime(50);
    }
    expect(writes).toEqual([]);
    vi.advanceTimersByTime(URL_REST_MS);
    expect(writes).toEqual(['/course/#/slerp?t=0.2']);
  });

  it('reads back a value it has not written yet, and writes it when a link is asked for', () => {
    const url = createUrlState('slerp', () => undefined);
    url.write(schema, { t: 0.25 });
    expect(url.read(schema)).toEqual({ t: 0.25 });
    expect(url.href()).toBe('http://host/course/#/slerp?t=0.25');
    expect(writes).toHaveLength(1);
  });

  it('keeps the last values when the page is hidden mid-drag, and leaves another route alone', () => {
    const url = createUrlState('slerp', () => undefined);
    url.write(schema, { t: 0.75 });
    listeners.get('pagehide')!();
    expect(writes).toEqual(['/course/#/slerp?t=0.75']);
    url.write(schema, { t: 0.1 });
    location.hash = '#/gimbal';
    vi.advanceTimersByTime(URL_REST_MS * 2);
    expect(writes).toHaveLength(1);
  });

  it('writes the values as they were written, and the latest write where two schemas share a key', () => {
    const other = { t: numberParam({ default: 0.5, min: 0, max: 1 }) };
    const url = createUrlState('slerp', () => undefined);
    const values = { t: 0.1 };
    url.write(schema, values);
    values.t = 0.9;
    expect(url.href()).toBe('http://host/course/#/slerp?t=0.1');
    url.write(schema, { t: 0.2 });
    url.write(other, { t: 0.3 });
    url.write(schema, { t: 0.4 });
    expect(url.href()).toBe('http://host/course/#/slerp?t=0.4');
  });

  it('writes nothing once disposed', () => {
    const url = createUrlState('slerp', () => undefined);
    url.write(schema, { t: 0.3 });
    url.dispose();
    vi.advanceTimersByTime(URL_REST_MS * 2);
    url.write(schema, { t: 0.4 });
    vi.advanceTimersByTime(URL_REST_MS * 2);
    expect(writes).toEqual([]);
    expect(listeners.has('pagehide')).toBe(false);
  });
});
