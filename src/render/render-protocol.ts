/** Messages between a stage (main thread) and its render worker. */
import type { MirrorFrame } from './mirror';

/** The WebGL context both the page's and the worker's renderer ask for (plus `antialias`). */
export const CONTEXT_ATTRIBUTES: WebGLContextAttributes = {
  alpha: false,
  depth: true,
  stencil: false,
  premultipliedAlpha: true,
  preserveDrawingBuffer: false,
  powerPreference: 'default',
};

/**
 * Whether WebGL2 runs on the CPU here (SwiftShader, llvmpipe: headless Chromium, machines without
 * a GPU driver), asked of a throwaway context that is released at once; null without WebGL2.
 * A software renderer shades every sample on the CPU: 4× MSAA there costs more than a whole
 * frame's drawing, so it gets aliased edges and 60 fps instead.
 */
export function softwareWebGL(
  probe: WebGL2RenderingContext | OffscreenRenderingContext | RenderingContext | null,
): boolean | null {
  if (!probe || !('getParameter' in probe) || !('getExtension' in probe)) return null;
  const gl = probe as WebGL2RenderingContext;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|softpipe|software/i.test(name);
}

export type ToRenderWorker =
  /** The worker asks its own throwaway context whether to antialias (see `softwareWebGL`). */
  | { readonly type: 'start'; readonly canvas: OffscreenCanvas }
  | {
      readonly type: 'frame';
      readonly frame: MirrorFrame;
      /** CSS pixels and the device pixel ratio (capped by the stage). */
      readonly size: {
        readonly width: number;
        readonly height: number;
        readonly pixelRatio: number;
      };
    }
  | { readonly type: 'dispose' };

export type FromRenderWorker =
  /**
   * One frame handled (`drawn` false while the context is lost); the drawing buffer's size in
   * device pixels.
   */
  | {
      readonly type: 'drawn';
      readonly drawn: boolean;
      readonly width: number;
      readonly height: number;
    }
  /** The worker could not get a WebGL2 context. */
  | { readonly type: 'failed' }
  | { readonly type: 'restored' }
  | { readonly type: 'error'; readonly message: string };
