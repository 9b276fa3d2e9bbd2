/*
 * Quaternion Lab embed resizer, version 1. Add it once to a course page that embeds lessons:
 *   <script src="https://<where the app is served>/embed-v1.js" async></script>
 * Each embedded lesson posts its height whenever it changes; this sets the height of the iframe
 * that sent it. A message is used only if it comes from the origin this script was loaded from,
 * from one of the page's iframes, and has this version's shape. Without the script, an iframe
 * keeps the height the Embed panel measured. Public domain (CC0): copy it freely.
 */
(function () {
  'use strict';
  var script = document.currentScript;
  if (!script || !script.src) return;
  var origin = new URL(script.src, location.href).origin;
  // One listener per origin, however many snippets the page pasted.
  var seen = (window.__quaternionLabEmbedV1 = window.__quaternionLabEmbedV1 || {});
  if (seen[origin]) return;
  seen[origin] = true;
  window.addEventListener('message', function (event) {
    if (event.origin !== origin) return;
    var data = event.data;
    if (!data || data.type !== 'quaternion-lab:height' || data.version !== 1) return;
    var height = Math.round(Number(data.height));
    if (!(height >= 50 && height <= 20000)) return;
    var frames = document.getElementsByTagName('iframe');
    for (var i = 0; i < frames.length; i += 1) {
      if (frames[i].contentWindow === event.source) {
        frames[i].style.height = height + 'px';
        frames[i].setAttribute('height', String(height));
        return;
      }
    }
  });
})();
