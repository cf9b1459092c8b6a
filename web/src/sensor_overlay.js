// What the obstacle policy senses, drawn on the ground: the occupancy planes of the observation the
// step playing started from (Character.stepSensor: the numbers the policy was fed, not recomputed
// here), each cell a quad where it was sensed - in the root frame of the step's start, which is the
// frame the grid is defined in (shared/env/sensor.h). Plane 0 (the discs now) is drawn strongest and
// on top; the predicted planes (+0.5, +1.0, +1.5 s by default) fainter, in cooler colours.
// One InstancedMesh for every cell of every plane, opacity per cell from an instanced attribute.
import * as THREE from 'three';

const PLANE_COLORS = [0xe03a1e, 0xf28c28, 0xe6c229, 0x2f6fe8];  // now, then later and later
const PLANE_ALPHA = [0.85, 0.55, 0.45, 0.4];
const GAP = 0.9;  // a cell quad covers 90% of its cell, so the grid reads as cells

const vertexShader = `
attribute float value;
attribute vec3 tint;
attribute float strength;
varying vec3 vTint;
varying float vAlpha;
void main() {
  vTint = tint;
  vAlpha = value * strength;
  gl_Position = projectionMatrix * modelViewMatrix * instanceMatrix * vec4(position, 1.0);
}`;
const fragmentShader = `
varying vec3 vTint;
varying float vAlpha;
void main() {
  if (vAlpha <= 0.0) discard;
  gl_FragColor = vec4(vTint, vAlpha);
}`;

export function createSensorOverlay(scene) {
  const group = new THREE.Group();
  group.matrixAutoUpdate = false;  // set from the sensor's root frame
  group.visible = false;
  scene.add(group);
  let mesh = null, border = null, layout = '', planes = 0, n = 0;
  const values = { attr: null };

  // (Re)builds the instances for a grid of `cells` x `cells` and `count` planes. Instance order: the
  // last plane first, plane 0 last, so the now-plane blends over the predicted ones.
  function build(s) {
    const key = `${s.cells}/${s.cellSize}/${s.forwardOffset}/${s.planes.length}`;
    if (key === layout) return;
    layout = key;
    if (mesh) { group.remove(mesh, border); mesh.geometry.dispose(); border.geometry.dispose(); }
    n = s.cells * s.cells;
    planes = s.planes.length / n;
    const count = planes * n;
    const geo = new THREE.PlaneGeometry(1, 1).rotateX(-Math.PI / 2);
    const tint = new Float32Array(3 * count), strength = new Float32Array(count), c = new THREE.Color();
    values.attr = new THREE.InstancedBufferAttribute(new Float32Array(count), 1);
    geo.setAttribute('value', values.attr);
    geo.setAttribute('tint', new THREE.InstancedBufferAttribute(tint, 3));
    geo.setAttribute('strength', new THREE.InstancedBufferAttribute(strength, 1));
    mesh = new THREE.InstancedMesh(geo, new THREE.ShaderMaterial({
      vertexShader, fragmentShader, transparent: true, depthWrite: false,
      polygonOffset: true, polygonOffsetFactor: -2, polygonOffsetUnits: -2,
    }), count);
    mesh.frustumCulled = false; mesh.renderOrder = 1;
    const m = new THREE.Matrix4();
    for (let p = 0; p < planes; p++) {
      const q = planes - 1 - p;  // draw slot block of plane p
      c.setHex(PLANE_COLORS[Math.min(p, PLANE_COLORS.length - 1)]);
      for (let k = 0; k < n; k++) {
        const i = q * n + k;
        // Cell centre in the root frame as the core computes it: x left, z forward; a hair higher per plane.
        m.makeScale(GAP * s.cellSize, 1, GAP * s.cellSize)
          .setPosition(s.centres[2 * k], 0.012 + 0.002 * q, s.centres[2 * k + 1]);
        mesh.setMatrixAt(i, m);
        c.toArray(tint, 3 * i);
        strength[i] = PLANE_ALPHA[Math.min(p, PLANE_ALPHA.length - 1)];
      }
    }
    // The sensor's extent, so an empty grid still shows where the policy looks.
    const h = (s.cells * s.cellSize) / 2, f = s.forwardOffset, y = 0.011;
    const pts = [[-h, f - h], [h, f - h], [h, f + h], [-h, f + h]];
    const line = [];
    for (let k = 0; k < 4; k++) { const a = pts[k], b = pts[(k + 1) % 4]; line.push(a[0], y, a[1], b[0], y, b[1]); }
    border = new THREE.LineSegments(new THREE.BufferGeometry().setAttribute('position', new THREE.Float32BufferAttribute(line, 3)),
      new THREE.LineBasicMaterial({ color: 0x7a2a1a, transparent: true, opacity: 0.6, depthWrite: false }));
    group.add(mesh, border);
  }

  const basis = new THREE.Matrix4();
  let shown = null;  // the stepSensor drawn now
  return {
    group,
    // s: Character.stepSensor() (null: nothing sensed this episode yet - hidden).
    set(s) {
      shown = s;
      if (!s) { group.visible = false; return; }
      build(s);
      const a = values.attr.array;
      for (let p = 0; p < planes; p++) a.set(s.planes.subarray(p * n, (p + 1) * n), (planes - 1 - p) * n);
      values.attr.needsUpdate = true;
      // Local +X (left) and +Z (forward) of the root frame the grid was sensed in, on the ground.
      basis.set(
        s.left[0], 0, s.forward[0], s.root[0],
        0, 1, 0, 0,
        s.left[1], 0, s.forward[1], s.root[1],
        0, 0, 0, 1);
      group.matrix.copy(basis);
      group.matrixWorldNeedsUpdate = true;
      group.visible = true;
    },
    hide() { shown = null; group.visible = false; },
    // What is drawn (tests): null when hidden, else the planes in the observation's order (read back
    // from the instanced attribute the GPU gets) and each cell's world centre (x, z), cell k of plane 0
    // at centres[2k], from the instance and group matrices.
    drawn() {
      if (!group.visible || !shown) return null;
      group.updateMatrixWorld(true);
      const a = values.attr.array, out = new Float32Array(planes * n), centres = new Float32Array(2 * planes * n);
      const m = new THREE.Matrix4(), v = new THREE.Vector3();
      for (let p = 0; p < planes; p++) {
        for (let k = 0; k < n; k++) {
          const i = (planes - 1 - p) * n + k;
          out[p * n + k] = a[i];
          mesh.getMatrixAt(i, m);
          v.set(0, 0, 0).applyMatrix4(m).applyMatrix4(group.matrixWorld);
          centres[2 * (p * n + k)] = v.x; centres[2 * (p * n + k) + 1] = v.z;
        }
      }
      return { planes: out, centres, count: mesh.count, visible: group.visible };
    },
  };
}
