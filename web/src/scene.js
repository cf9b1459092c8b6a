// One scene set-up in the manner of the three.js examples: renderer, sky, lights with shadows,
// ground with a grid, and a camera that frames what matters (the character and its target, or the
// crowd as a whole) and follows it smoothly, with OrbitControls (damped, updated every frame).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const SKY = 0xbfd8ea;
export const GROUND_SIZE = 200;  // metres; clicks outside it hit "the sky"

// A 1 m grid drawn into a texture (lines stay visible at any distance, unlike 1-px GridHelper lines).
function gridTexture() {
  const size = 256, c = document.createElement('canvas');
  c.width = c.height = size;
  // A CPU-backed canvas: uploading a GPU one reads its pixels back (Chromium warns "GPU stall due to ReadPixels").
  const g = c.getContext('2d', { willReadFrequently: true });
  g.fillStyle = '#d9d3c5'; g.fillRect(0, 0, size, size);
  g.fillStyle = '#d2cbbc'; g.fillRect(0, 0, size / 2, size / 2); g.fillRect(size / 2, size / 2, size / 2, size / 2);
  g.strokeStyle = '#a89f8e'; g.lineWidth = 3; g.strokeRect(0, 0, size, size);
  const tex = new THREE.CanvasTexture(c);
  tex.wrapS = tex.wrapT = THREE.RepeatWrapping;
  tex.repeat.set(GROUND_SIZE / 2, GROUND_SIZE / 2);  // one texture tile = 2 m, a checker of 1 m
  tex.colorSpace = THREE.SRGBColorSpace;
  return tex;
}

// The canvas, scene, camera and controls exist at once; the WebGL renderer is made by attach(), which
// start-up calls once its downloads are under way: creating the context holds the main thread while the
// GPU process starts (half a second under software GL), and the downloads go on meanwhile.
export function createScene(container) {
  const canvas = document.createElement('canvas');
  container.appendChild(canvas);
  let renderer = null;
  function attach() {
    if (renderer) return renderer;
    renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    renderer.setSize(container.clientWidth, container.clientHeight);
    renderer.shadowMap.enabled = true;
    renderer.shadowMap.type = THREE.PCFShadowMap;  // PCFSoftShadowMap is gone from three.js (it warns)
    renderer.outputColorSpace = THREE.SRGBColorSpace;
    renderer.toneMapping = THREE.ACESFilmicToneMapping;
    ground.material.map.anisotropy = renderer.capabilities.getMaxAnisotropy();
    return renderer;
  }

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(SKY);
  scene.fog = new THREE.Fog(SKY, 40, 120);  // far enough for a crowd framed whole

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
    new THREE.MeshStandardMaterial({ map: gridTexture(), roughness: 0.95, metalness: 0 }));
  ground.rotation.x = -Math.PI / 2;
  ground.receiveShadow = true;
  ground.name = 'ground';
  scene.add(ground);

  const controls = new OrbitControls(camera, canvas);
  controls.target.set(0, 0.9, 0);
  controls.enableDamping = true;
  controls.minDistance = 1.5; controls.maxDistance = 40;
  controls.maxPolarAngle = Math.PI * 0.49;  // stay above the ground
  controls.update();

  // The user's own orbit and zoom win: while they drag or scroll, and for a few seconds after, the
  // camera only follows (moves with the framed point) and does not re-frame the distance.
  let userUntil = 0;
  const touched = () => { userUntil = performance.now() + 4000; };
  controls.addEventListener('start', touched);
  controls.addEventListener('end', touched);
  canvas.addEventListener('wheel', touched, { passive: true });

  // Frame the ground box [x0, x1] x [z0, z1] (the character and its target, or the crowd): the orbit
  // target eases to its centre, the camera moves with it (the user's bearing is kept) and eases to a
  // distance that shows the box whole. Called once per drawn frame, then controls.update() applies the
  // damping (without it a drag turns the view a fraction of what it should, and never glides).
  const followed = new THREE.Vector3();
  const toCamera = new THREE.Vector3();
  function track(x0, z0, x1, z1, dt, { minDistance = 4.5, height = 0.9 } = {}) {
    followed.set((x0 + x1) / 2, height, (z0 + z1) / 2);
    const k = 1 - Math.exp(-dt * 3);
    const delta = followed.sub(controls.target).multiplyScalar(k);
    controls.target.add(delta);
    camera.position.add(delta);
    if (performance.now() > userUntil) {
      // Distance at which a circle of the box's half diagonal fits the narrower field of view.
      const radius = 0.5 * Math.hypot(x1 - x0, z1 - z0) + 1.0;
      const halfFov = THREE.MathUtils.degToRad(camera.fov / 2);
      const narrow = Math.min(halfFov, Math.atan(Math.tan(halfFov) * camera.aspect));
      const want = THREE.MathUtils.clamp(radius / Math.sin(narrow), minDistance, controls.maxDistance);
      toCamera.subVectors(camera.position, controls.target);
      const d = toCamera.length();
      if (d > 1e-6) camera.position.copy(controls.target).addScaledVector(toCamera, (d + (want - d) * (1 - Math.exp(-dt * 1.5))) / d);
    }
    update(dt);
    // Keep the shadow frustum on what is framed.
    const c = controls.target, half = Math.max(6, 0.6 * Math.max(x1 - x0, z1 - z0) + 3);
    const sc = sun.shadow.camera;
    if (sc.right !== half) { sc.left = -half; sc.right = half; sc.top = half; sc.bottom = -half; sc.updateProjectionMatrix(); }
    sun.position.set(c.x + 4, 9, c.z - 3);
    sun.target.position.set(c.x, 0, c.z);
  }
  // Drawn frames while nothing is simulated (paused) still glide and follow the user's drag.
  // Damping by time, not by frame: the glide lasts as long at 5 fps (software GL) as at 60, and a drag
  // ends up turning the view as far as OrbitControls' 2 pi per screen height says.
  function update(dt) {
    controls.dampingFactor = THREE.MathUtils.clamp(1 - Math.exp(-3 * dt), 0.01, 1);
    controls.update(dt);
  }
  const azimuth = () => controls.getAzimuthalAngle();
  const distance = () => camera.position.distanceTo(controls.target);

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
    renderer?.setSize(w, h);
  }

  const raycaster = new THREE.Raycaster();
  const ndc = new THREE.Vector2();
  // Screen position (client px) -> ground point, or null when the ray misses the ground.
  function pickGround(clientX, clientY) {
    const r = canvas.getBoundingClientRect();
    ndc.set(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(ndc, camera);
    const hit = raycaster.intersectObject(ground, false)[0];
    return hit ? hit.point : null;
  }
  // World point -> client px (tests click real screen positions of ground points).
  function toScreen(x, y, z) {
    const v = new THREE.Vector3(x, y, z).project(camera);
    const r = canvas.getBoundingClientRect();
    return { x: r.left + (v.x + 1) / 2 * r.width, y: r.top + (1 - v.y) / 2 * r.height, visible: v.z < 1 };
  }

  return { get renderer() { return renderer; }, attach, canvas, scene, camera, controls, sun, ground, track, update, azimuth, distance, frame, resize, pickGround, toScreen };
}
