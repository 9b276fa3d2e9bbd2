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
