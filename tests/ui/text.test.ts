/** setText changes a node's characters in place, so a live number keeps its text node. */
import { describe, expect, it } from 'vitest';
import { setText } from '../../src/ui/text';

/** An element holding the given children; setting textContent replaces them with one text node. */
function element(children: object[]) {
  const el = {
    children,
    get firstChild() {
      return this.children[0] ?? null;
    },
    get lastChild() {
      return this.children[this.children.length - 1] ?? null;
    },
    get textContent() {
      return this.children.map((c) => (c as { data?: string }).data ?? '').join('');
    },
    set textContent(text: string) {
      this.children = [{ nodeType: 3, data: text }];
    },
  };
  return el;
}

describe('setText', () => {
  it('keeps a node’s one text node and changes only its characters', () => {
    const text = { nodeType: 3, data: 't = 0.25' };
    const el = element([text]);
    setText(el as unknown as Node, 't = 0.50');
    expect(el.firstChild).toBe(text);
    expect(text.data).toBe('t = 0.50');
  });

  it('gives an empty node, or one holding markup, its text through textContent', () => {
    const empty = element([]);
    setText(empty as unknown as Node, '42°');
    expect(empty.textContent).toBe('42°');
    const marked = element([{ nodeType: 1 }, { nodeType: 3, data: 'x' }]);
    setText(marked as unknown as Node, 'plain');
    expect(marked.children).toEqual([{ nodeType: 3, data: 'plain' }]);
  });
});
