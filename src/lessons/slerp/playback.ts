/**
 * Play and pause: t runs from 0 to 1 in {@link PLAY_SECONDS} and starts over. The motion is drawn
 * every frame and the numbers five times a second (each causes layout); with reduced motion, t
 * jumps between the markers (steps of 0.1) twice a second, with no sweeping.
 */
import type { Stage } from '../../render/stage';

/** Seconds for t to run from 0 to 1 while playing: slow enough to watch the speeds differ. */
const PLAY_SECONDS = 4;

export interface PlaybackOptions {
  readonly stage: Stage;
  readonly reducedMotion: boolean;
  /** The t to start from. */
  readonly t: () => number;
  /** A frame at `t`: `numbers` when the numbers are due too. */
  readonly frame: (t: number, numbers: boolean) => void;
  /** Playing started or stopped (after the last frame). */
  readonly playing: (playing: boolean) => void;
}

export interface Playback {
  readonly isPlaying: boolean;
  play(): void;
  pause(): void;
}

export function createPlayback(options: PlaybackOptions): Playback {
  const { stage, reducedMotion } = options;
  let stop: (() => void) | null = null;
  return {
    get isPlaying() {
      return stop !== null;
    },
    play() {
      if (stop) return;
      options.playing(true);
      let t = options.t() >= 1 ? 0 : options.t();
      let held = 0;
      let sinceNumbers = 0;
      stop = stage.animate((dt) => {
        if (reducedMotion) {
          held += dt;
          if (held < 0.5) return true;
          held = 0;
          t = Math.round(t * 10) / 10 + 0.1;
        } else {
          t += dt / PLAY_SECONDS;
        }
        if (t > 1 + 1e-9) t = 0;
        sinceNumbers += dt;
        const numbers = sinceNumbers >= 0.2 || reducedMotion;
        if (numbers) sinceNumbers = 0;
        options.frame(Math.min(t, 1), numbers);
        return true;
      });
    },
    pause() {
      if (!stop) return;
      stop();
      stop = null;
      options.playing(false);
    },
  };
}
