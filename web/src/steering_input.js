// The person's controller: keyboard (WASD / arrows, Shift runs), a gamepad's left stick and an on-screen
// stick for touch, as a desired ground velocity and facing relative to the camera (up on the stick walks
// away from the viewer), for the steering controller (shared/env/steering.h) - the springs the baseline uses.
import * as THREE from 'three';

const WALK = 1.5, RUN = 3.0;  // m/s
const KEYS = { KeyW: [0, 1], ArrowUp: [0, 1], KeyS: [0, -1], ArrowDown: [0, -1], KeyA: [-1, 0], ArrowLeft: [-1, 0], KeyD: [1, 0], ArrowRight: [1, 0] };

export function createSteeringInput(parent, { camera, onTakeOver = () => {} }) {
  const held = new Set();
  let run = false, forced = null;
  const stick = document.createElement('div');
  stick.id = 'stick';
  stick.hidden = true;
  stick.innerHTML = '<div class="knob"></div>';
  parent.appendChild(stick);
  const knob = stick.firstChild;
  let touch = null;  // {x, y} of the stick, -1..1, while pressed

  const editable = (e) => /input|textarea|select/i.test(e.target?.tagName || '');
  window.addEventListener('keydown', (e) => {
    if (editable(e)) return;
    if (e.code === 'ShiftLeft' || e.code === 'ShiftRight') run = true;
    if (!KEYS[e.code]) return;
    e.preventDefault();
    if (!held.size) onTakeOver();
    held.add(e.code);
  });
  window.addEventListener('keyup', (e) => {
    if (e.code === 'ShiftLeft' || e.code === 'ShiftRight') run = false;
    held.delete(e.code);
  });
  window.addEventListener('blur', () => { held.clear(); run = false; });

  const stickAt = (e) => {
    const r = stick.getBoundingClientRect(), half = r.width / 2;
    let x = (e.clientX - r.left - half) / half, y = -(e.clientY - r.top - half) / half;
    const l = Math.hypot(x, y);
    if (l > 1) { x /= l; y /= l; }
    touch = { x, y };
    knob.style.transform = `translate(${x * half * 0.6}px, ${-y * half * 0.6}px)`;
  };
  stick.addEventListener('pointerdown', (e) => { stick.setPointerCapture(e.pointerId); onTakeOver(); stickAt(e); e.preventDefault(); });
  stick.addEventListener('pointermove', (e) => { if (touch) stickAt(e); });
  const release = () => { touch = null; knob.style.transform = ''; };
  stick.addEventListener('pointerup', release);
  stick.addEventListener('pointercancel', release);

  const fwd = new THREE.Vector3(), right = new THREE.Vector3();
  let padWas = false;
  return {
    show(on) { stick.hidden = !on; if (!on) release(); },
    // A test drives it as a stick would: x right, y away from the viewer, -1..1 (null: let go).
    set(x, y) { forced = x === null ? null : { x, y }; },
    // Desired world velocity and facing now (facing 0, 0: keep the facing).
    poll() {
      let x = 0, y = 0, speed = run ? RUN : WALK;
      for (const k of held) { x += KEYS[k][0]; y += KEYS[k][1]; }
      const pad = [...(navigator.getGamepads?.() || [])].find((g) => g && g.axes.length >= 2);
      if (pad) {
        const ax = pad.axes[0], ay = -pad.axes[1], m = Math.hypot(ax, ay);
        if (m > 0.15) {
          if (!padWas) onTakeOver();
          x += ax; y += ay; speed = RUN * Math.min(1, m);
          padWas = true;
        } else padWas = false;
      }
      if (touch) { x += touch.x; y += touch.y; speed = RUN * Math.min(1, Math.hypot(touch.x, touch.y)); }
      if (forced) { x = forced.x; y = forced.y; speed = RUN * Math.min(1, Math.hypot(x, y)); }
      const l = Math.hypot(x, y);
      if (l < 1e-3) return { vx: 0, vz: 0, fx: 0, fz: 0, active: false };
      camera.getWorldDirection(fwd); fwd.y = 0;
      if (fwd.lengthSq() < 1e-8) fwd.set(0, 0, 1);
      fwd.normalize();
      right.set(-fwd.z, 0, fwd.x);  // screen right on the ground (Y up)
      const dx = (right.x * x + fwd.x * y) / l, dz = (right.z * x + fwd.z * y) / l;
      return { vx: dx * speed, vz: dz * speed, fx: dx, fz: dz, active: true };
    },
  };
}
