/** `import text from './lesson.md'`: compiled by build/vite-plugin-lesson-markdown.ts. */
declare module '*/lesson.md' {
  import type { LessonMarkdown } from './equations/lesson-text';
  const text: LessonMarkdown;
  export default text;
}
