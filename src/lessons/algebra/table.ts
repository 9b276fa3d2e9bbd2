/**
 * Table 1 as an interactive 4 × 4 multiplication table of 1, i, j, k (row × column). Each entry is
 * the math module's product of its row and column units; the nine imaginary entries are buttons
 * (one tab stop, arrow keys move) that pick the entry the Table 1 panel spells out. In "as printed"
 * mode, row k shows the paper's two wrong entries (E2), marked.
 */
import { multiply } from '../../math';
import type { Quat } from '../../math';
import { setAttr, setText } from '../../ui/text';
import { CELLS, Q8, UNIT, type Cell } from './state';

const NAMES = ['1', 'i', 'j', 'k'] as const;
type Name = (typeof NAMES)[number];

/** What the paper prints in row k (E2); every other entry it prints is right. */
const PRINTED: Partial<Record<Cell, string>> = { ki: '−j', kj: 'i' };

/** A unit quaternion ±1, ±i, ±j, ±k as text (the table's entries are always one of these). */
export function unitName(q: Quat): string {
  const parts: [number, string][] = [
    [q.w, '1'],
    [q.x, 'i'],
    [q.y, 'j'],
    [q.z, 'k'],
  ];
  const hit = parts.find(([c]) => Math.abs(c) === 1);
  if (!hit) return '?';
  return `${hit[0] < 0 ? '−' : ''}${hit[1]}`;
}

export function productName(a: Name, b: Name): string {
  return unitName(multiply(UNIT[a], UNIT[b]));
}

/** Darker shades of the axis colours for text, so labels meet WCAG contrast on white. */
const TEXT_COLOURS: Record<string, string> = {
  '#d62728': '#b81f20',
  '#2ca02c': '#1d7a1d',
  '#1f77b4': '#1a65a0',
};

export interface TableWidget {
  readonly element: HTMLElement;
  set(cell: Cell, printed: boolean): void;
  dispose(): void;
}

export function createTable(onPick: (cell: Cell) => void): TableWidget {
  const wrap = document.createElement('div');
  wrap.className = 'al-table-wrap';
  const table = document.createElement('table');
  table.className = 'al-table';
  const caption = document.createElement('caption');
  caption.textContent = 'Table 1: row × column. Pick an entry to see its product.';
  const head = document.createElement('tr');
  const corner = document.createElement('th');
  corner.textContent = '×';
  corner.scope = 'col';
  head.append(corner);
  for (const n of NAMES) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = n;
    th.className = `al-unit al-unit-${n}`;
    head.append(th);
  }
  const thead = document.createElement('thead');
  thead.append(head);
  const tbody = document.createElement('tbody');
  const buttons = new Map<Cell, HTMLButtonElement>();
  for (const row of NAMES) {
    const tr = document.createElement('tr');
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = row;
    th.className = `al-unit al-unit-${row}`;
    tr.append(th);
    for (const col of NAMES) {
      const td = document.createElement('td');
      const value = productName(row, col);
      if (row === '1' || col === '1') {
        td.textContent = value;
        td.className = 'al-trivial';
      } else {
        const cell = `${row}${col}` as Cell;
        const b = document.createElement('button');
        b.type = 'button';
        b.className = 'al-cell';
        b.dataset.cell = cell;
        b.dataset.value = value;
        b.textContent = value;
        b.tabIndex = -1;
        b.setAttribute('aria-label', `${row} times ${col} = ${value.replace('−', 'minus ')}`);
        b.addEventListener('click', () => onPick(cell));
        buttons.set(cell, b);
        td.append(b);
      }
      tr.append(td);
    }
    tbody.append(tr);
  }
  table.append(caption, thead, tbody);
  wrap.append(table);

  // Arrow keys move between the nine entries (a grid is one tab stop); Home and End go to the
  // row's ends, and with Ctrl to the grid's, as in the ARIA grid pattern. Left to the browser,
  // they would scroll the page away from the focused entry.
  const onKey = (event: KeyboardEvent): void => {
    const target = event.target as HTMLElement;
    const cell = target.dataset.cell as Cell | undefined;
    if (!cell) return;
    const index = CELLS.indexOf(cell);
    let row = Math.floor(index / 3);
    let col = index % 3;
    if (event.key === 'ArrowRight') col = (col + 1) % 3;
    else if (event.key === 'ArrowLeft') col = (col + 2) % 3;
    else if (event.key === 'ArrowDown') row = (row + 1) % 3;
    else if (event.key === 'ArrowUp') row = (row + 2) % 3;
    else if (event.key === 'Home') [row, col] = [event.ctrlKey ? 0 : row, 0];
    else if (event.key === 'End') [row, col] = [event.ctrlKey ? 2 : row, 2];
    else return;
    event.preventDefault();
    const next = CELLS[row * 3 + col] as Cell;
    onPick(next);
    buttons.get(next)?.focus();
  };
  table.addEventListener('keydown', onKey);

  return {
    element: wrap,
    set(selected, printed) {
      for (const [cell, b] of buttons) {
        const on = cell === selected;
        // Called on every change of the lesson: write only what differs.
        setAttr(b, 'aria-pressed', String(on));
        if (b.tabIndex !== (on ? 0 : -1)) b.tabIndex = on ? 0 : -1;
        const wrong = printed ? PRINTED[cell] : undefined;
        const value = wrong ?? (b.dataset.value as string);
        setText(b, value);
        if (b.classList.contains('is-printed') !== (wrong !== undefined))
          b.classList.toggle('is-printed', wrong !== undefined);
        const [row, col] = [cell[0], cell[1]];
        setAttr(
          b,
          'aria-label',
          `${row} times ${col} = ${value.replace('−', 'minus ')}${wrong ? ' (as the paper prints it; wrong)' : ''}`,
        );
      }
      if (wrap.classList.contains('is-printed') !== printed)
        wrap.classList.toggle('is-printed', printed);
    },
    dispose() {
      table.removeEventListener('keydown', onKey);
      wrap.remove();
    },
  };
}

/** The powers of one element of Q8, x, x², … up to 1, each multiplied out by the math module. */
export function powersOf(name: string): string[] {
  const element = Q8.find((e) => e.name === name)?.q;
  if (!element) return [];
  const out: string[] = [];
  let power = element;
  for (let n = 1; n <= 4; n++) {
    out.push(unitName(power));
    if (unitName(power) === '1') break;
    power = multiply(power, element);
  }
  return out;
}

/** What focusing or hovering an element of Q8 says: its powers, and the cycle they make. */
export function powersText(name: string): string {
  const powers = powersOf(name);
  const base = name.startsWith('−') ? `(${name})` : name;
  const spelled = powers
    .map((p, n) => (n === 0 ? name : `${base}${['', '²', '³', '⁴'][n]} = ${p}`))
    .join(', ');
  return `Powers of ${name}: ${spelled}. ${name} has order ${powers.length}${powers.length === 4 ? `: it generates the cycle 1 → ${powers[0]} → ${powers[1]} → ${powers[2]} → 1` : ''}.`;
}

/**
 * Figure 1, the cycle diagram of the quaternion group Q8 (the paper's text calls it Figure 3): each
 * of i, j, k generates a cycle 1 → x → −1 → −x → 1. Inline SVG, drawn from the math module's
 * products (each arrow goes from g to g·x). Each element is a tab stop: hovering or focusing it
 * highlights its powers, and the line under the diagram spells them out.
 */
export function cycleDiagram(): HTMLElement {
  const NS = 'http://www.w3.org/2000/svg';
  const svg = document.createElementNS(NS, 'svg');
  svg.setAttribute('viewBox', '0 0 360 260');
  svg.setAttribute('class', 'al-cycle');
  svg.setAttribute('role', 'group');
  svg.setAttribute(
    'aria-label',
    'Cycle diagram of the quaternion group: three cycles of length four, 1 to i to −1 to −i, 1 to j to −1 to −j, and 1 to k to −1 to −k, sharing 1 and −1.',
  );
  const colours: Record<'i' | 'j' | 'k', string> = { i: '#d62728', j: '#2ca02c', k: '#1f77b4' };
  const defs = document.createElementNS(NS, 'defs');
  for (const [name, colour] of Object.entries(colours)) {
    const marker = document.createElementNS(NS, 'marker');
    marker.setAttribute('id', `al-head-${name}`);
    marker.setAttribute('viewBox', '0 0 10 10');
    marker.setAttribute('refX', '9');
    marker.setAttribute('refY', '5');
    marker.setAttribute('markerWidth', '7');
    marker.setAttribute('markerHeight', '7');
    marker.setAttribute('orient', 'auto-start-reverse');
    const path = document.createElementNS(NS, 'path');
    path.setAttribute('d', 'M0 0L10 5L0 10z');
    path.setAttribute('fill', colour);
    marker.append(path);
    defs.append(marker);
  }
  svg.append(defs);
  const one: [number, number] = [40, 130];
  const minusOne: [number, number] = [320, 130];
  const heights = { i: 40, j: 80, k: 120 } as const;
  const nodes: { label: string; at: [number, number]; colour: string }[] = [
    { label: '1', at: one, colour: '#333' },
    { label: '−1', at: minusOne, colour: '#333' },
  ];
  for (const name of ['i', 'j', 'k'] as const) {
    const h = heights[name];
    const up: [number, number] = [180, 130 - h];
    const down: [number, number] = [180, 130 + h];
    // Check the diagram against the math module: 1·x = x, x·x = −1, (−1)·x = −x, (−x)·x = 1.
    const x = UNIT[name];
    const ok =
      unitName(multiply(UNIT['1'], x)) === name &&
      unitName(multiply(x, x)) === '−1' &&
      unitName(multiply(multiply(x, x), x)) === `−${name}` &&
      unitName(multiply(multiply(multiply(x, x), x), x)) === '1';
    if (!ok) throw new Error(`cycle diagram: ${name} does not have order 4`);
    const seg = (from: [number, number], to: [number, number], bend: number) => {
      const path = document.createElementNS(NS, 'path');
      const mx = (from[0] + to[0]) / 2;
      const my = (from[1] + to[1]) / 2;
      path.setAttribute(
        'd',
        `M${from[0]} ${from[1]} Q${mx + bend * (to[1] - from[1]) * 0.25} ${my - bend * (to[0] - from[0]) * 0.25} ${to[0]} ${to[1]}`,
      );
      path.setAttribute('stroke', colours[name]);
      path.setAttribute('stroke-width', '2.5');
      path.setAttribute('fill', 'none');
      path.setAttribute('marker-end', `url(#al-head-${name})`);
      path.dataset.cycle = name;
      return path;
    };
    const shrink = (from: [number, number], to: [number, number]): [number, number] => {
      const dx = to[0] - from[0];
      const dy = to[1] - from[1];
      const l = Math.hypot(dx, dy);
      return [to[0] - (dx / l) * 16, to[1] - (dy / l) * 16];
    };
    const start = (from: [number, number], to: [number, number]): [number, number] => {
      const dx = to[0] - from[0];
      const dy = to[1] - from[1];
      const l = Math.hypot(dx, dy);
      return [from[0] + (dx / l) * 16, from[1] + (dy / l) * 16];
    };
    svg.append(
      seg(start(one, up), shrink(one, up), 0),
      seg(start(up, minusOne), shrink(up, minusOne), 0),
      seg(start(minusOne, down), shrink(minusOne, down), 0),
      seg(start(down, one), shrink(down, one), 0),
    );
    nodes.push(
      { label: name, at: up, colour: colours[name] },
      { label: `−${name}`, at: down, colour: colours[name] },
    );
  }
  const wrap = document.createElement('div');
  wrap.className = 'al-cycle-wrap';
  const status = document.createElement('p');
  status.className = 'al-cycle-status';
  status.setAttribute('aria-live', 'polite');
  const hint = 'Hover over or focus an element to see its powers.';
  status.textContent = hint;
  const highlight = (name: string | null): void => {
    const powers = name ? new Set(powersOf(name)) : null;
    const cycle = name?.replace('−', '');
    svg.classList.toggle('is-focused', name !== null);
    for (const path of svg.querySelectorAll<SVGPathElement>('path[data-cycle]'))
      path.classList.toggle(
        'is-on',
        powers !== null && powers.size === 4 && path.dataset.cycle === cycle,
      );
    for (const g of svg.querySelectorAll<SVGGElement>('g[data-element]'))
      g.classList.toggle('is-on', powers?.has(g.dataset.element ?? '') ?? false);
    status.textContent = name ? powersText(name) : hint;
  };
  for (const node of nodes) {
    const g = document.createElementNS(NS, 'g');
    g.dataset.element = node.label;
    g.setAttribute('class', 'al-node-g');
    g.setAttribute('tabindex', '0');
    g.setAttribute('role', 'button');
    g.setAttribute('aria-label', `${node.label}: show its powers`);
    g.addEventListener('pointerenter', () => highlight(node.label));
    g.addEventListener('pointerleave', () => highlight(null));
    g.addEventListener('focus', () => highlight(node.label));
    g.addEventListener('blur', () => highlight(null));
    g.addEventListener('click', () => highlight(node.label));
    const c = document.createElementNS(NS, 'circle');
    c.setAttribute('cx', String(node.at[0]));
    c.setAttribute('cy', String(node.at[1]));
    c.setAttribute('r', '15');
    c.setAttribute('class', 'al-node');
    c.setAttribute('stroke', node.colour);
    const t = document.createElementNS(NS, 'text');
    t.setAttribute('x', String(node.at[0]));
    t.setAttribute('y', String(node.at[1] + 5));
    t.setAttribute('text-anchor', 'middle');
    t.setAttribute('class', 'al-node-label');
    t.setAttribute('fill', TEXT_COLOURS[node.colour] ?? node.colour);
    t.textContent = node.label;
    g.append(c, t);
    svg.append(g);
  }
  wrap.append(svg, status);
  return wrap;
}
