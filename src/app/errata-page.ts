/**
 * PLACEHOLDER for the errata page (`#/errata`). The equation-panel work owns this file and replaces
 * it; the shell only relies on `mountErrata(host) -> { dispose() }`.
 */
export function mountErrata(host: HTMLElement): { dispose(): void } {
  const section = document.createElement('section');
  section.className = 'errata-page';
  const h1 = document.createElement('h1');
  h1.textContent = 'Errata: what the paper gets wrong';
  h1.tabIndex = -1;
  const p = document.createElement('p');
  p.setAttribute('role', 'status');
  p.textContent = 'Loading the list of corrections…';
  section.append(h1, p);
  host.append(section);
  return {
    dispose() {
      section.remove();
    },
  };
}
