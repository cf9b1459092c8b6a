// The last N seconds of what was shown (skinning matrices and root, per drawn simulated frame), so a
// paused page can scrub back over them. The simulation stays where it is; resuming goes live again.
export class Timeline {
  constructor(seconds, fps = 60) { this.capacity = Math.round(seconds * fps); this.fps = fps; this.clear(); }
  clear() { this.frames = []; this.offset = 0; }
  // One entry per simulated frame (a frame drawn twice is recorded once).
  record(frame, skin, root) {
    const lastEntry = this.frames[this.frames.length - 1];
    if (lastEntry && lastEntry.frame === frame) return;
    this.frames.push({ frame, skin: Float32Array.from(skin), root: Array.from(root) });
    if (this.frames.length > this.capacity) this.frames.shift();
  }
  live() { this.offset = 0; }
  isLive() { return this.offset === 0; }
  // seconds <= 0: that long before the newest frame (clamped to what is kept).
  seek(seconds) { this.offset = Math.min(this.frames.length - 1, Math.max(0, Math.round(-seconds * this.fps))); }
  offsetSeconds() { return -this.offset / this.fps; }
  entry() { return this.frames[this.frames.length - 1 - this.offset]; }
  skin() { return this.entry().skin; }
  length() { return this.frames.length; }
}
