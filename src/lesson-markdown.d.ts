/** `import text from './lesson.md'`: compiled by build/vite-plugin-lesson-markdown.ts. */
declare module '*/lesson.md' {
  import type { LessonMarkdown } from './equations/lesson-text';
  const text: LessonMarkdown;
  export default text;
}

/** The render worker's URL: a chunk of the app's own build (build/vite-plugin-render-worker.ts). */
declare module 'virtual:render-worker' {
  const url: string;
  export default url;
}
