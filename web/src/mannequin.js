// A skinned mannequin generated in code from the database's skeleton: pelvis, torso, neck, head with a
// face, limbs, hands and feet, modelled on the rest pose (so it fits every rig the importer accepts) and
// deformed by the core's skinning matrices (shared/pose/skinning.h: 3x4 per joint). Many characters are
// one instanced draw: the vertex shader reads instance i's matrices from a float texture, row i, so a
// crowd of N costs the draw calls of one person (three.js SkinnedMesh would be one draw call per person).
import * as THREE from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';

// Radius (m, for a 1.75 m person) of the limb that starts at a joint, from its name.
function limbRadius(name) {
  const n = name.toLowerCase();
  if (/finger|thumb|hand|wrist/.test(n)) return 0.038;
  if (/toe/.test(n)) return 0.035;
  if (/foot|ankle/.test(n)) return 0.045;
  if (/forearm|lowerarm|elbow/.test(n)) return 0.042;
  if (/shoulder|collar|clavicle/.test(n)) return 0.05;
  if (/arm/.test(n)) return 0.05;
  if (/leg|knee|shin|calf/.test(n)) return 0.058;
  if (/thigh|upleg/.test(n)) return 0.078;
  if (/neck/.test(n)) return 0.05;
  if (/head/.test(n)) return 0.06;
  if (/hips|pelvis/.test(n)) return 0.12;
  if (/spine|chest|back|torso|abdomen/.test(n)) return 0.12;
  return 0.05;
}
const isTorso = (n) => /hips|pelvis|spine|chest|back|torso|abdomen/i.test(n);

// World positions of the rest pose (the root at the origin), as shared/pose/skinning.cpp computes them.
export function restPositions(parents, offsets) {
  const rest = [new THREE.Vector3()];
  for (let j = 1; j < parents.length; j++) rest.push(rest[parents[j]].clone().add(new THREE.Vector3(offsets[3 * j], offsets[3 * j + 1], offsets[3 * j + 2])));
  return rest;
}

// Appends geometry `g` (non-indexed or indexed) skinned to joints a (weight 1 - w) and b (w(y)).
function appendPart(parts, g, color, jointA, jointB = jointA, weightOf = () => 0) {
  const pos = g.attributes.position, nor = g.attributes.normal, n = pos.count;
  const index = new Float32Array(2 * n), weight = new Float32Array(2 * n), col = new Float32Array(3 * n);
  for (let i = 0; i < n; i++) {
    const w = weightOf(pos.getX(i), pos.getY(i), pos.getZ(i));
    index[2 * i] = jointA; index[2 * i + 1] = jointB;
    weight[2 * i] = 1 - w; weight[2 * i + 1] = w;
    col[3 * i] = color[0]; col[3 * i + 1] = color[1]; col[3 * i + 2] = color[2];
  }
  g.setAttribute('mmJoint', new THREE.BufferAttribute(index, 2));
  g.setAttribute('mmWeight', new THREE.BufferAttribute(weight, 2));
  g.setAttribute('color', new THREE.BufferAttribute(col, 3));
  g.deleteAttribute('uv');
  parts.push(g);
  void nor;
}

// Mannequin geometry in the rest pose: names, parents, rest positions (Vector3 per joint).
export function buildMannequinGeometry(names, parentsIn, rest) {
  const parents = Array.from(parentsIn);
  const parts = [];
  const body = [1, 1, 1], face = [0.16, 0.17, 0.2], joint = [0.82, 0.82, 0.82];
  const height = Math.max(...rest.map((p) => p.y)) - Math.min(...rest.map((p) => p.y));
  const scale = THREE.MathUtils.clamp(height / 1.65, 0.6, 1.6);  // rest heights differ by rig (a T-pose's top is the head)
  const head = names.findIndex((n) => /head/i.test(n) && !/end|site|top/i.test(n));
  const up = new THREE.Vector3(0, 1, 0), q = new THREE.Quaternion(), m = new THREE.Matrix4();
  const children = parents.map(() => []);
  for (let j = 1; j < parents.length; j++) if (parents[j] >= 0) children[parents[j]].push(j);

  for (let j = 1; j < parents.length; j++) {
    const p = parents[j];
    if (p <= 0) continue;  // joint 0 is the simulation root on the ground
    const a = rest[p], b = rest[j], d = new THREE.Vector3().subVectors(b, a), len = d.length();
    if (len < 0.02) continue;  // end sites and coincident joints
    const name = names[p];
    if (p === head) continue;  // the skull is a sphere, below
    let r = limbRadius(name) * scale;
    // A torso segment is wide and flat; its radius is bounded by the segment so chest pieces overlap.
    const torso = isTorso(name) && isTorso(names[j]) || (isTorso(name) && /neck/i.test(names[j]));
    r = Math.min(r, torso ? 0.14 * scale : len * 0.42);
    const g = new THREE.CapsuleGeometry(r, Math.max(len - r, 0.001), 3, 10);
    if (torso) g.scale(1.35, 1, 0.8);
    // Along +Y from a to b; the far end blends into the child joint (soft knees and elbows).
    g.translate(0, len / 2, 0);
    q.setFromUnitVectors(up, d.clone().divideScalar(len));
    m.compose(a, q, new THREE.Vector3(1, 1, 1));
    const blend = torso ? 0.35 : 0.5;
    const local = new THREE.Vector3(), inv = new THREE.Matrix4().copy(m).invert();
    g.applyMatrix4(m);
    appendPart(parts, g, body, p, j, (x, y, z) => {
      local.set(x, y, z).applyMatrix4(inv);
      return blend * THREE.MathUtils.smoothstep(local.y / len, 0.75, 1.05);
    });
    // A ball at the joint where a limb meets the next (knees, elbows, ankles, wrists).
    if (!torso && children[j].length) {
      const s = new THREE.SphereGeometry(r * 0.92, 8, 6);
      s.translate(b.x, b.y, b.z);
      appendPart(parts, s, joint, j);
    }
  }
  if (head >= 0) {
    // Skull above the head joint along the neck's direction, and a face on the side it faces (+Z).
    const hp = Math.max(parents[head], 0), dir = new THREE.Vector3().subVectors(rest[head], rest[hp]).normalize();
    const skull = rest[head].clone().addScaledVector(dir, 0.07 * scale);
    const r = 0.105 * scale;
    const g = new THREE.SphereGeometry(r, 16, 12);
    g.scale(0.9, 1.08, 1);
    g.translate(skull.x, skull.y, skull.z);
    appendPart(parts, g, body, head);
    const visor = new THREE.SphereGeometry(r * 0.72, 16, 8, -Math.PI * 0.38, Math.PI * 0.76, Math.PI * 0.36, Math.PI * 0.22);
    visor.translate(skull.x, skull.y, skull.z + r * 0.32);
    appendPart(parts, visor, face, head);
    const nose = new THREE.ConeGeometry(0.022 * scale, 0.05 * scale, 8).rotateX(Math.PI / 2);
    nose.translate(skull.x, skull.y - 0.01 * scale, skull.z + r * 1.02);
    appendPart(parts, nose, face, head);
  }
  // One indexed geometry (the vertex shader runs once per vertex: software GL pays per vertex).
  const merged = mergeGeometries(parts, false);
  for (const g of parts) g.dispose();
  merged.computeBoundingSphere();
  return merged;
}

// The vertex shader: position and normal through the two joints' 3x4 matrices of this instance.
const SKIN_PARS = /* glsl */`
uniform highp sampler2D mmSkin;
attribute vec2 mmJoint;
attribute vec2 mmWeight;
vec3 mmApply(int j, vec4 v) {
  ivec2 at = ivec2(j * 3, gl_InstanceID);
  return vec3(dot(texelFetch(mmSkin, at, 0), v), dot(texelFetch(mmSkin, at + ivec2(1, 0), 0), v), dot(texelFetch(mmSkin, at + ivec2(2, 0), 0), v));
}
vec3 mmSkinPoint(vec3 p) { return mmWeight.x * mmApply(int(mmJoint.x), vec4(p, 1.0)) + mmWeight.y * mmApply(int(mmJoint.y), vec4(p, 1.0)); }
vec3 mmSkinDir(vec3 n) { return mmWeight.x * mmApply(int(mmJoint.x), vec4(n, 0.0)) + mmWeight.y * mmApply(int(mmJoint.y), vec4(n, 0.0)); }
`;

function skinned(material, texture) {
  material.onBeforeCompile = (shader) => {
    shader.uniforms.mmSkin = { value: texture };
    shader.vertexShader = shader.vertexShader
      .replace('#include <common>', `#include <common>\n${SKIN_PARS}`)
      .replace('#include <beginnormal_vertex>', 'vec3 objectNormal = normalize(mmSkinDir(normal));\n#ifdef USE_TANGENT\nvec3 objectTangent = vec3(tangent.xyz);\n#endif')
      .replace('#include <begin_vertex>', 'vec3 transformed = mmSkinPoint(position);');
  };
  material.customProgramCacheKey = () => 'mmrl-skin';
  return material;
}

// N characters (capacity fixed at creation) drawn from skinning matrices: joints * 12 floats each.
export class MannequinCrowd {
  constructor(scene, geometry, joints, capacity, { opacity = 1, shadows = true } = {}) {
    this.joints = joints; this.capacity = capacity;
    this.data = new Float32Array(capacity * joints * 12);
    this.texture = new THREE.DataTexture(this.data, joints * 3, capacity, THREE.RGBAFormat, THREE.FloatType);
    this.texture.magFilter = this.texture.minFilter = THREE.NearestFilter;
    this.texture.needsUpdate = true;
    const transparent = opacity < 1;
    this.material = skinned(new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.6, metalness: 0.02, transparent, opacity, depthWrite: !transparent }), this.texture);
    this.mesh = new THREE.InstancedMesh(geometry, this.material, capacity);
    this.mesh.frustumCulled = false;  // the instances are placed by the shader, not by instanceMatrix
    this.mesh.castShadow = shadows && !transparent; this.mesh.receiveShadow = !transparent;
    this.mesh.customDepthMaterial = skinned(new THREE.MeshDepthMaterial({ depthPacking: THREE.RGBADepthPacking }), this.texture);
    this.mesh.count = 0;
    scene.add(this.mesh);
  }
  setCount(n) { this.mesh.count = Math.min(n, this.capacity); }
  // skin: Float32Array of count * joints * 12 (a view into wasm memory is fine: it is copied).
  setSkins(skin, first = 0) {
    this.data.set(skin.length + first * this.joints * 12 > this.data.length ? skin.subarray(0, this.data.length - first * this.joints * 12) : skin, first * this.joints * 12);
    this.texture.needsUpdate = true;
  }
  // A full-size Float32Array (capacity * joints * 12) becomes the texture's data itself, no copy (the
  // crowd worker's frames): true. Else it is copied (setSkins): false.
  useSkins(skin) {
    if (skin.length !== this.data.length) { this.setSkins(skin); return false; }
    this.data = skin; this.texture.image.data = skin;
    this.texture.needsUpdate = true;
    return true;
  }
  setColors(colors) {
    for (let i = 0; i < this.capacity; i++) this.mesh.setColorAt(i, colors[i % colors.length]);
    this.mesh.instanceColor.needsUpdate = true;
  }
  set visible(v) { this.mesh.visible = v; }
  get visible() { return this.mesh.visible; }
}
