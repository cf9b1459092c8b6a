// One scene set-up in the manner of the three.js examples: renderer, sky, lights with soft shadows,
// ground with a grid, and a follow camera with OrbitControls.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const SKY = 0xbfd8ea;
export const GROUND_SIZE = 200;  // metres; clicks outside it hit "the sky"

// A 1 m grid drawn into a texture (lines stay visible at any distance, unlike 1-px GridHelper lines).
function gridTexture(renderer) {
  const size = 256, c = document.createElement('canvas');
  c.width = c.height = size;
  const g = c.getContext('2d');
  g.fillStyle = '#d9d3c5'; g.fillRect(0, 0, size, size);
  g.fillStyle = '#d2cbbc'; g.fillRect(0, 0, size / 2, size / 2); g.fillRect(size / 2, size / 2, size / 2, size / 2);
  g.strokeStyle = '#a89f8e'; g.lineWidth = 3; g.strokeRect(0, 0, size, size);
  const tex = new THREE.CanvasTexture(c);
  tex.wrapS = tex.wrapT = THREE.RepeatWrapping;
  tex.repeat.set(GROUND_SIZE / 2, GROUND_SIZE / 2);  // one texture tile = 2 m, a checker of 1 m
  tex.anisotropy = renderer.capabilities.getMaxAnisotropy();
  tex.colorSpace = THREE.SRGBColorSpace;
  return tex;
}

export function createScene(container) {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
  renderer.setSize(container.clientWidth, container.clientHeight);
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.PCFSoftShadowMap;
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  renderer.toneMapping = THREE.ACESFilmicToneMapping;
  container.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(SKY);
  scene.fog = new THREE.Fog(SKY, 25, 70);

  const camera = new THREE.PerspectiveCamera(45, container.clientWidth / container.clientHeight, 0.05, 200);
  camera.position.set(-3.2, 2.6, -4.6);

  const hemi = new THREE.HemisphereLight(0xdfefff, 0x6b6353, 1.6);
  scene.add(hemi);
  const sun = new THREE.DirectionalLight(0xfff4e0, 2.6);
  sun.position.set(4, 9, -3);
  sun.castShadow = true;
  sun.shadow.mapSize.set(1024, 1024);  // software GL (SwiftShader) pays per shadow texel
  const s = sun.shadow.camera;
  s.left = -6; s.right = 6; s.top = 6; s.bottom = -6; s.near = 0.5; s.far = 30;
  sun.shadow.bias = -0.0005;
  sun.shadow.radius = 4;
  scene.add(sun, sun.target);

  const ground = new THREE.Mesh(
    new THREE.PlaneGeometry(GROUND_SIZE, GROUND_SIZE),
    new THREE.MeshStandardMaterial({ map: gridTexture(renderer), roughness: 0.95, metalness: 0 }));
  ground.rotation.x = -Math.PI / 2;
  ground.receiveShadow = true;
  ground.name = 'ground';
  scene.add(ground);

  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(0, 0.9, 0);
  controls.enableDamping = true;
  controls.minDistance = 1.5; controls.maxDistance = 40;
  controls.maxPolarAngle = Math.PI * 0.49;  // stay above the ground
  controls.update();

  // Follow: move the orbit target and the camera by the same offset, so the user's orbit is kept.
  const followed = new THREE.Vector3();
  function follow(x, z, dt) {
    followed.set(x, 0.9, z);
    const k = 1 - Math.exp(-dt * 4);
    const delta = followed.sub(controls.target).multiplyScalar(k);
    controls.target.add(delta);
    camera.position.add(delta);
    // Keep the shadow frustum on the character.
    sun.position.set(x + 4, 9, z - 3);
    sun.target.position.set(x, 0, z);
  }

  // Put the camera at `distance` and `elevation` (radians above the ground) from the orbit target,
  // keeping its bearing: the obstacle mode looks from higher up so the discs do not hide the character.
  const offset = new THREE.Vector3();
  function frame(distance, elevation) {
    offset.subVectors(camera.position, controls.target).setY(0);
    if (offset.lengthSq() < 1e-8) offset.set(-0.57, 0, -0.82);
    offset.normalize().multiplyScalar(distance * Math.cos(elevation)).setY(distance * Math.sin(elevation));
    camera.position.copy(controls.target).add(offset);
    controls.update();
  }

  function resize() {
    const w = container.clientWidth, h = container.clientHeight;
    if (w === 0 || h === 0) return;
    camera.aspect = w / h; camera.updateProjectionMatrix();
    renderer.setSize(w, h);
  }

  const raycaster = new THREE.Raycaster();
  const ndc = new THREE.Vector2();
  // Screen position (client px) -> ground point, or null when the ray misses the ground.
  function pickGround(clientX, clientY) {
    const r = renderer.domElement.getBoundingClientRect();
    ndc.set(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(ndc, camera);
    const hit = raycaster.intersectObject(ground, false)[0];
    return hit ? hit.point : null;
  }
  // World point -> client px (tests click real screen positions of ground points).
  function toScreen(x, y, z) {
    const v = new THREE.Vector3(x, y, z).project(camera);
    const r = renderer.domElement.getBoundingClientRect();
    return { x: r.left + (v.x + 1) / 2 * r.width, y: r.top + (1 - v.y) / 2 * r.height, visible: v.z < 1 };
  }

  return { renderer, scene, camera, controls, sun, ground, follow, frame, resize, pickGround, toScreen };
}
