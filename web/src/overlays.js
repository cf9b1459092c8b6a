// Scene overlays: the target marker, the policy's trajectory (3 future points + facing arrows),
// obstacle cylinders and crowd targets.
import * as THREE from 'three';

export function createTargetMarker(scene) {
  const group = new THREE.Group();
  const ring = new THREE.Mesh(new THREE.RingGeometry(0.32, 0.5, 40).rotateX(-Math.PI / 2),
    new THREE.MeshBasicMaterial({ color: 0xe8553a, transparent: true, opacity: 0.85, depthWrite: false }));
  ring.position.y = 0.01;
  const pole = new THREE.Mesh(new THREE.CylinderGeometry(0.025, 0.025, 1.2, 8),
    new THREE.MeshStandardMaterial({ color: 0xe8553a }));
  pole.position.y = 0.6; pole.castShadow = true;
  const flag = new THREE.Mesh(new THREE.ConeGeometry(0.12, 0.25, 12).rotateX(Math.PI),
    new THREE.MeshStandardMaterial({ color: 0xe8553a }));
  flag.position.y = 1.3; flag.castShadow = true;
  group.add(ring, pole, flag);
  scene.add(group);
  let t = 0;
  return {
    group,
    set(x, z) { group.position.set(x, 0, z); group.visible = true; t = 0; },
    tick(dt) { t += dt; const s = 1 + 0.08 * Math.sin(t * 5); ring.scale.set(s, 1, s); flag.position.y = 1.3 + 0.05 * Math.sin(t * 3); },
  };
}

// colors: the +20/+40/+60-frame points; line: the dashed path through them.
export function createTrajectoryOverlay(scene, { colors = [0x2bb673, 0x23a0d6, 0x8b5cf6], line: lineColor = 0x1f5f8b } = {}) {
  const group = new THREE.Group();
  const dots = colors.map((c) => new THREE.Mesh(new THREE.SphereGeometry(0.07, 14, 10),
    new THREE.MeshBasicMaterial({ color: c, depthTest: false, transparent: true })));
  const arrows = colors.map((c) => new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.5, c, 0.2, 0.12));
  for (const a of arrows) { a.line.material.depthTest = false; a.cone.material.depthTest = false; a.renderOrder = 2; }
  const lineGeo = new THREE.BufferGeometry().setAttribute('position', new THREE.Float32BufferAttribute(new Float32Array(12), 3));
  const line = new THREE.Line(lineGeo, new THREE.LineDashedMaterial({ color: lineColor, dashSize: 0.1, gapSize: 0.06, depthTest: false, transparent: true }));
  for (const d of dots) d.renderOrder = 2;
  line.renderOrder = 1;
  group.add(line, ...dots, ...arrows);
  scene.add(group);
  const dir = new THREE.Vector3();
  return {
    group,
    // traj: Float32Array(12) from ch.trajectoryWorld: 3 points (x,z) then 3 directions (x,z); root: [x,y,z].
    set(traj, root) {
      const p = lineGeo.attributes.position;
      p.setXYZ(0, root[0], 0.03, root[2]);
      for (let k = 0; k < 3; k++) {
        const x = traj[2 * k], z = traj[2 * k + 1];
        if (!Number.isFinite(x) || !Number.isFinite(z)) continue;
        dots[k].position.set(x, 0.03, z);
        p.setXYZ(k + 1, x, 0.03, z);
        dir.set(traj[6 + 2 * k], 0, traj[6 + 2 * k + 1]);
        if (dir.lengthSq() > 1e-8) arrows[k].setDirection(dir.normalize());
        arrows[k].position.set(x, 0.04, z);
      }
      p.needsUpdate = true; line.computeLineDistances();
    },
  };
}

export function createObstacleView(scene) {
  const group = new THREE.Group();
  scene.add(group);
  const mat = new THREE.MeshStandardMaterial({ color: 0x9aa4ad, roughness: 0.7 });
  // Knee-high (0.6 m): tall enough to read as solid, low enough not to hide the character.
  const geo = new THREE.CylinderGeometry(1, 1, 0.6, 32);
  geo.translate(0, 0.3, 0);
  const pool = [];
  return {
    group,
    // obs: Float32Array n*3 (x, z, radius)
    set(obs) {
      const n = obs.length / 3;
      while (pool.length < n) {
        const m = new THREE.Mesh(geo, mat); m.castShadow = true; m.receiveShadow = true;
        pool.push(m); group.add(m);
      }
      pool.forEach((m, i) => {
        m.visible = i < n;
        if (i < n) { m.position.set(obs[3 * i], 0, obs[3 * i + 1]); m.scale.set(obs[3 * i + 2], 1, obs[3 * i + 2]); }
      });
    },
    flash(on) { mat.color.setHex(on ? 0xe23c3c : 0x9aa4ad); mat.emissive.setHex(on ? 0x551010 : 0x000000); },
    clear() { for (const m of pool) m.visible = false; },
  };
}

// Crowd targets: small flat discs, one instance per character.
export function createCrowdTargets(scene, capacity) {
  const mesh = new THREE.InstancedMesh(new THREE.CircleGeometry(0.2, 20).rotateX(-Math.PI / 2),
    new THREE.MeshBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.8, depthWrite: false }), capacity);
  mesh.frustumCulled = false; mesh.count = 0;
  scene.add(mesh);
  const m = new THREE.Matrix4();
  return {
    mesh,
    // goals: Float32Array 2n (x, z); the colours are set once (the members', setColors).
    setPositions(goals, n) {
      for (let i = 0; i < n; i++) { m.makeTranslation(goals[2 * i], 0.012, goals[2 * i + 1]); mesh.setMatrixAt(i, m); }
      mesh.instanceMatrix.needsUpdate = true;
    },
    setColors(colors) {
      for (let i = 0; i < capacity; i++) mesh.setColorAt(i, colors[i % colors.length]);
      mesh.instanceColor.needsUpdate = true;
    },
    setCount(n) { mesh.count = n; },
  };
}

// The crowd member the inspector shows: a ring at its feet and a line to its goal.
export function createSelectionMarker(scene) {
  const group = new THREE.Group();
  const ring = new THREE.Mesh(new THREE.RingGeometry(0.42, 0.55, 40).rotateX(-Math.PI / 2),
    new THREE.MeshBasicMaterial({ color: 0xffe14d, transparent: true, opacity: 0.95, depthWrite: false }));
  ring.position.y = 0.015;
  const geometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
  const line = new THREE.Line(geometry, new THREE.LineDashedMaterial({ color: 0xffe14d, dashSize: 0.25, gapSize: 0.15 }));
  group.add(ring);
  scene.add(group, line);
  group.visible = line.visible = false;
  return {
    set(x, z, gx, gz) {
      group.position.set(x, 0, z);
      const p = geometry.attributes.position;
      p.setXYZ(0, x, 0.02, z); p.setXYZ(1, gx, 0.02, gz); p.needsUpdate = true;
      line.computeLineDistances();
      group.visible = line.visible = true;
    },
    hide() { group.visible = line.visible = false; },
  };
}
