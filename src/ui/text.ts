/**
 * Sets the text of `node`, in place of whatever it holds. If it holds one text node, only that
 * node's characters change. `textContent =` would replace the node, and Chromium then rebuilds
 * that part of the layout tree. On a long lesson page that cost a slider step about half a
 * millisecond.
 */
export function setText(node: Node, text: string): void {
  const only = node.firstChild;
  // 3 is Node.TEXT_NODE (read as a number so that this also runs where there is no DOM).
  if (only && only === node.lastChild && only.nodeType === 3) {
    const textNode = only as Text;
    if (textNode.data !== text) textNode.data = text;
  } else if (node.textContent !== text) {
    node.textContent = text;
  }
}

/**
 * Sets an attribute only when its value changes. Chromium queues a mutation and invalidates style
 * for every write, even of the same value, and a lesson's update runs on every slider step.
 */
export function setAttr(el: Element, name: string, value: string): void {
  if (el.getAttribute(name) !== value) el.setAttribute(name, value);
}

/** Shows or hides `el`, writing `hidden` only when it changes (see {@link setAttr}). */
export function setHidden(el: HTMLElement, hidden: boolean): void {
  if (el.hidden !== hidden) el.hidden = hidden;
}
