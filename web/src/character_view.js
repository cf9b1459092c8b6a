// Draws characters from joint world positions: a shaded capsule per parent/child bone and a head
// sphere with a small nose for facing. One InstancedMesh per bone, one instance per character, so a
// crowd of N costs the same draw calls as one person.
import * as THREE from 'three';

// Thickness from the joint's name (works for the CMU-style and the synthesized skeleton names).
function boneRadius(name) {
  const n = name.toLowerCase();
  if (/hand|finger|thumb|wrist/.test(n)) return 0.035;
  if (/toe|foot|ankle/.test(n)) return 0.045;
  if (/forearm|lowerarm|elbow/.test(n)) return 0.04;
  if (/arm|shoulder|collar|clavicle/.test(n)) return 0.05;
  if (/leg|knee|shin|calf/.test(n)) return 0.06;
  if (/thigh|upleg|hip/.test(n)) return 0.075;
  if (/neck/.test(n)) return 0.05;
  if (/head/.test(n)) return 0.06;
  if (/spine|chest|back|torso|abdomen/.test(n)) return 0.11;
  return 0.05;
}

const UP = new THREE.Vector3(0, 1, 0);
const FWD = new THREE.Vector3(0, 0, 1);

export class CharacterView {
  // names/parents from the database; firstPose: Float32Array joints*3 to measure bone lengths.
  constructor(scene, names, parents, firstPose, capacity = 1) {
    this.scene = scene; this.names = names; this.parents = parents; this.capacity = capacity;
    this.group = new THREE.Group();
    scene.add(this.group);
    this.material = new THREE.MeshStandardMaterial({ color: 0xffffff, roughness: 0.55, metalness: 0.05 });
    this.bones = [];
    const at = (j) => new THREE.Vector3(firstPose[3 * j], firstPose[3 * j + 1], firstPose[3 * j + 2]);
    for (let j = 1; j < names.length; j++) {
      const p = parents[j];
      if (p <= 0) continue;  // joint 0 is the simulation root on the ground: no bone to it
      const length = at(j).distanceTo(at(p));
      if (length < 0.02) continue;  // end sites / coincident joints
      const r = Math.min(boneRadius(names[p]), length * 0.45);
      const geo = new THREE.CapsuleGeometry(r, Math.max(length - 2 * r, 0.001), 4, 12);
      const mesh = new THREE.InstancedMesh(geo, this.material, capacity);
      mesh.castShadow = true; mesh.receiveShadow = true; mesh.frustumCulled = false;
      this.group.add(mesh);
      this.bones.push({ parent: p, child: j, mesh });
    }
    this.head = names.findIndex((n) => /head/i.test(n) && !/end/i.test(n));
    if (this.head < 0) this.head = names.length - 1;
    this.headMesh = new THREE.InstancedMesh(new THREE.SphereGeometry(0.105, 24, 16), this.material, capacity);
    this.noseMesh = new THREE.InstancedMesh(new THREE.ConeGeometry(0.03, 0.07, 10).rotateX(Math.PI / 2),
      new THREE.MeshStandardMaterial({ color: 0x333333, roughness: 0.6 }), capacity);
    for (const m of [this.headMesh, this.noseMesh]) {
      m.castShadow = true; m.frustumCulled = false; this.group.add(m);
    }
    this.setColors([new THREE.Color(0x4f7cc4)]);
    this.setCount(1);
    this._m = new THREE.Matrix4(); this._q = new THREE.Quaternion(); this._a = new THREE.Vector3();
    this._b = new THREE.Vector3(); this._d = new THREE.Vector3(); this._s = new THREE.Vector3(1, 1, 1);
  }

  setCount(n) {
    this.count = Math.min(n, this.capacity);
    for (const b of this.bones) b.mesh.count = this.count;
    this.headMesh.count = this.count; this.noseMesh.count = this.count;
  }

  setColors(colors) {
    for (let i = 0; i < this.capacity; i++) {
      const c = colors[i % colors.length];
      for (const b of this.bones) b.mesh.setColorAt(i, c);
      this.headMesh.setColorAt(i, c);
    }
    for (const b of this.bones) b.mesh.instanceColor.needsUpdate = true;
    this.headMesh.instanceColor.needsUpdate = true;
  }

  // Instance i from positions (joints*3) and the world rotation of joint 0 (x,y,z,w) for facing.
  update(i, pos, rootQuat) {
    const { _m: m, _q: q, _a: a, _b: b, _d: d, _s: s } = this;
    for (const bone of this.bones) {
      a.set(pos[3 * bone.parent], pos[3 * bone.parent + 1], pos[3 * bone.parent + 2]);
      b.set(pos[3 * bone.child], pos[3 * bone.child + 1], pos[3 * bone.child + 2]);
      d.subVectors(b, a);
      const len = d.length();
      if (!(len > 1e-6)) continue;  // also skips NaN: the bone keeps its last pose
      q.setFromUnitVectors(UP, d.divideScalar(len));
      m.compose(a.add(b).multiplyScalar(0.5), q, s);
      bone.mesh.setMatrixAt(i, m);
      bone.mesh.instanceMatrix.needsUpdate = true;
    }
    const h = this.head, hp = Math.max(this.parents[h], 0);
    a.set(pos[3 * h], pos[3 * h + 1], pos[3 * h + 2]);
    d.set(a.x - pos[3 * hp], a.y - pos[3 * hp + 1], a.z - pos[3 * hp + 2]).normalize();
    a.addScaledVector(d, 0.07);  // the skull sits above the head joint
    q.identity();
    m.compose(a, q, s);
    this.headMesh.setMatrixAt(i, m);
    this.headMesh.instanceMatrix.needsUpdate = true;
    // Facing: the simulation root's +Z (DEVELOPERS.md: a character faces +Z in its root frame).
    q.set(rootQuat[0], rootQuat[1], rootQuat[2], rootQuat[3]);
    d.copy(FWD).applyQuaternion(q); d.y = 0;
    if (d.lengthSq() < 1e-8) d.copy(FWD);
    d.normalize();
    q.setFromUnitVectors(FWD, d);
    m.compose(a.addScaledVector(d, 0.105), q, s);
    this.noseMesh.setMatrixAt(i, m);
    this.noseMesh.instanceMatrix.needsUpdate = true;
  }

  dispose() {
    this.scene.remove(this.group);
    this.group.traverse((o) => { if (o.geometry) o.geometry.dispose(); if (o.dispose) o.dispose(); });
    this.material.dispose();
  }
}
