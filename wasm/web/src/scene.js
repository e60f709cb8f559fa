// The three.js scene of a robot in the loop, shared by the demo (main.js) and the replay page
// (replay.js): the renderer, the lights, the ground, the robot's bodies and the load built from
// the scene JSON (`closed_loop::scene`), placed by column-major 4 x 4 world transforms (the
// links', then the load's), and a camera that follows the torso.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

/** The vehicle's standing height (m): the view's sizes below are for it, and scale with the
 * robot's. */
const VEHICLE_HEIGHT = 0.687;
/** How far the ground reaches from the scene's features (m). */
const FAR = 200;
const SUN_OFFSET = new THREE.Vector3(4, -3, 9);
const CAMERA_OFFSET = new THREE.Vector3(-2.6, -3.6, 1.5);

export const materials = {
  torso: new THREE.MeshStandardMaterial({ color: 0x2f67b1, roughness: 0.55, metalness: 0.25 }),
  hip: new THREE.MeshStandardMaterial({ color: 0x8796a6, roughness: 0.5, metalness: 0.4 }),
  leg: new THREE.MeshStandardMaterial({ color: 0x4c535b, roughness: 0.6, metalness: 0.3 }),
  foot: new THREE.MeshStandardMaterial({ color: 0x1d1f22, roughness: 0.9 }),
  load: new THREE.MeshStandardMaterial({ color: 0xc98a43, roughness: 0.8 }),
  step: new THREE.MeshStandardMaterial({ color: 0xb9a77c, roughness: 0.95 }),
  push: new THREE.MeshBasicMaterial({ color: 0xd0342c, depthTest: false, transparent: true, opacity: 0.9 }),
};

/** Whether WebGL is rendered in software (SwiftShader, llvmpipe: headless tests, no GPU). */
function softwareWebGL() {
  const gl = document.createElement('canvas').getContext('webgl2');
  const info = gl?.getExtension('WEBGL_debug_renderer_info');
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
}

/** The material of shape `name` (a link's or a foot's) on link `link` (0: the torso). */
function materialOf(name, link) {
  const n = name.toLowerCase();
  if (n.endsWith('foot')) return materials.foot;
  if (n.endsWith('_hip') || n.includes('hipassembly') || n.includes('shoulder')) return materials.hip;
  if (link === 0 || n.includes('torso') || n.includes('base') || n.includes('trunk')) return materials.torso;
  return materials.leg;
}

function geometryOf(shape) {
  switch (shape.type) {
    case 'box':
      return new THREE.BoxGeometry(...shape.size);
    case 'cylinder':
      // three's cylinders run along y, URDF's along z.
      return new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 28).rotateX(Math.PI / 2);
    case 'sphere':
      return new THREE.SphereGeometry(shape.radius, 20, 14);
    default:
      return null;
  }
}

/** The view: the renderer on `canvas`, the scene, the camera orbiting the torso, the ground
 * and the bodies. */
export class SceneView {
  constructor(canvas) {
    this.canvas = canvas;
    // Multisampling costs a software renderer more than everything else in the frame.
    const renderer = new THREE.WebGLRenderer({ canvas, antialias: !softwareWebGL() });
    renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    renderer.shadowMap.enabled = true;
    renderer.shadowMap.type = THREE.PCFShadowMap;
    this.renderer = renderer;

    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xcfdbe6);
    scene.fog = new THREE.Fog(0xcfdbe6, 25, 70);
    this.scene = scene;

    this.camera = new THREE.PerspectiveCamera(45, 1, 0.05, 200);
    /** The view's scale: the robot's standing height over the vehicle's, and the ground's
     * checks (m), 1 m for the vehicle. */
    this.view = { scale: 1, check: 1 };
    this.camera.up.set(0, 0, 1); // the simulation's world is z-up
    const controls = new OrbitControls(this.camera, canvas);
    controls.enablePan = false;
    controls.minDistance = 1.2;
    controls.maxDistance = 15;
    controls.maxPolarAngle = Math.PI * 0.49;
    this.controls = controls;

    scene.add(new THREE.HemisphereLight(0xf2f6ff, 0x6b6355, 1.4));
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.castShadow = true;
    sun.shadow.mapSize.set(1024, 1024);
    Object.assign(sun.shadow.camera, { left: -4, right: 4, top: 4, bottom: -4, near: 0.5, far: 30 });
    sun.shadow.bias = -0.0005;
    scene.add(sun, sun.target);
    this.sun = sun;
    this.sunOffset = SUN_OFFSET.clone();

    this.groundTexture = this.checkerTexture();
    this.ground = null;
    /** The robot's links (groups placed by the transforms) and the load. */
    this.links = [];
    this.load = null;
    this.bodies = new THREE.Group();
    scene.add(this.bodies);
    /** The torso's origin as last placed (world). */
    this.torso = new THREE.Vector3();
    this.offset = new THREE.Vector3();
  }

  checkerTexture() {
    const c = document.createElement('canvas');
    c.width = c.height = 256;
    const g = c.getContext('2d');
    const colors = ['#dfe3e6', '#c8cfd5'];
    for (let i = 0; i < 2; i++) {
      for (let j = 0; j < 2; j++) {
        g.fillStyle = colors[(i + j) % 2];
        g.fillRect(i * 128, j * 128, 128, 128);
      }
    }
    g.strokeStyle = 'rgba(70, 80, 90, 0.35)';
    g.lineWidth = 2;
    g.strokeRect(0, 0, 256, 256);
    const texture = new THREE.CanvasTexture(c);
    texture.wrapS = texture.wrapT = THREE.RepeatWrapping;
    texture.colorSpace = THREE.SRGBColorSpace;
    texture.anisotropy = this.renderer.capabilities.getMaxAnisotropy();
    return texture;
  }

  /** A checked material, `length` x `width` metres of checks of `view.check`. */
  checkedMaterial(length, width, color = 0xffffff) {
    const texture = this.groundTexture.clone();
    texture.repeat.set(length / (2 * this.view.check), width / (2 * this.view.check));
    texture.needsUpdate = true;
    return new THREE.MeshStandardMaterial({ map: texture, color, roughness: 0.95 });
  }

  /** A ground plane of `length` x `width` metres, centred at its origin. */
  groundPlane(length, width, color = 0xffffff) {
    const mesh = new THREE.Mesh(new THREE.PlaneGeometry(length, width), this.checkedMaterial(length, width, color));
    mesh.receiveShadow = true;
    return mesh;
  }

  /** Builds the ground of the scene's `terrain` (`closed_loop::scene::terrain`'s drawing). */
  buildGround(terrain) {
    if (this.ground) {
      this.scene.remove(this.ground);
      this.ground.traverse((o) => { o.geometry?.dispose(); o.material?.map?.dispose(); if (o.material !== materials.step) o.material?.dispose(); });
    }
    const ground = new THREE.Group();
    const [far, width] = [FAR, FAR];
    if (terrain.type === 'slope' || terrain.type === 'incline') {
      const { angle } = terrain;
      const length = terrain.type === 'slope' ? far : 2 * far;
      const slope = this.groundPlane(length, width, 0xf0dfb4); // tinted, so that the slope shows
      slope.rotation.y = -angle; // rises along +x
      if (terrain.type === 'slope') {
        // Flat up to `start`, then rising from there.
        const { start } = terrain;
        const flat = this.groundPlane(start + far, width);
        flat.position.set((start - far) / 2, 0, 0);
        ground.add(flat);
        slope.position.set(start + (length / 2) * Math.cos(angle), 0, (length / 2) * Math.sin(angle));
      }
      // An incline is the plane z = x tan(angle) through the origin: the plane centred there.
      ground.add(slope);
    } else if (terrain.type === 'steps') {
      const { steps } = terrain;
      const first = steps[0]?.x ?? 0;
      const flat = this.groundPlane(first + far, width);
      flat.position.set((first - far) / 2, 0, 0);
      ground.add(flat);
      let top = 0;
      steps.forEach(({ x, height }, k) => {
        top += height;
        const end = steps[k + 1]?.x ?? x + far;
        const length = end - x;
        const tread = this.groundPlane(length, width, 0xf0dfb4); // tinted, as the slope
        tread.position.set(x + length / 2, 0, top);
        // The step's body, its top just under the tread so that the two do not fight.
        const riser = new THREE.Mesh(new THREE.BoxGeometry(length, width, top * 0.99), materials.step);
        riser.position.set(x + length / 2, 0, top * 0.495);
        riser.castShadow = riser.receiveShadow = true;
        ground.add(tread, riser);
      });
    } else if (terrain.type === 'rough') {
      ground.add(this.heightField(terrain));
      // Around the field, flat ground just below its lowest point, so that it shows nowhere
      // through the field.
      const around = this.groundPlane(2 * far, width);
      around.position.z = terrain.heights.reduce((a, b) => Math.min(a, b), 0) - 0.01 * this.view.scale;
      ground.add(around);
    } else if (terrain.type === 'flat') {
      const plane = this.groundPlane(2 * far, width);
      plane.position.z = terrain.height ?? 0;
      ground.add(plane);
    }
    this.ground = ground;
    this.scene.add(ground);
  }

  /** A rough field's heights (a grid of `nx` x `ny` from (`x0`, `y0`), `dx` apart) as a mesh. */
  heightField({ x0, y0, dx, nx, ny, heights }) {
    const geometry = new THREE.PlaneGeometry((nx - 1) * dx, (ny - 1) * dx, nx - 1, ny - 1);
    // PlaneGeometry's vertices run row by row from its top-left corner (+y): flipped to our rows.
    const position = geometry.attributes.position;
    for (let j = 0; j < ny; j++) {
      for (let i = 0; i < nx; i++) {
        const v = (ny - 1 - j) * nx + i;
        position.setXYZ(v, x0 + i * dx, y0 + j * dx, heights[j * nx + i]);
      }
    }
    geometry.computeVertexNormals();
    const mesh = new THREE.Mesh(geometry, this.checkedMaterial((nx - 1) * dx, (ny - 1) * dx, 0xf0dfb4));
    mesh.receiveShadow = true;
    return mesh;
  }

  /** Builds the robot's links and the load from the scene JSON: its shapes (a mesh robot's are
   * drawn along its links) and the load box. */
  buildBodies(description) {
    this.bodies.traverse((o) => {
      o.geometry?.dispose();
      if (o.material && !Object.values(materials).includes(o.material)) o.material.dispose();
    });
    this.bodies.clear();
    this.links = description.links.map((name) => {
      const group = new THREE.Group();
      group.name = name;
      group.matrixAutoUpdate = false;
      this.bodies.add(group);
      return group;
    });
    for (const s of description.shapes) {
      const geometry = geometryOf(s.shape);
      if (!geometry) continue;
      const mesh = new THREE.Mesh(geometry, materialOf(s.name, s.link));
      mesh.matrixAutoUpdate = false;
      mesh.matrix.fromArray(s.placement);
      mesh.castShadow = true;
      mesh.receiveShadow = true;
      this.links[s.link].add(mesh);
    }
    const load = new THREE.Group();
    load.matrixAutoUpdate = false;
    const box = new THREE.BoxGeometry(...description.load.size);
    const mesh = new THREE.Mesh(box, materials.load);
    mesh.castShadow = mesh.receiveShadow = true;
    const edges = new THREE.LineSegments(new THREE.EdgesGeometry(box), new THREE.LineBasicMaterial({ color: 0x5b3a16 }));
    load.add(mesh, edges);
    this.bodies.add(load);
    this.load = load;
  }

  /** Sizes the view for a robot standing `height` m tall: the camera's distance and limits, the
   * ground's checks (a power of two in metres, 1 m for the vehicle), the fog and the shadows. */
  scaleView(height) {
    const s = height / VEHICLE_HEIGHT;
    this.view.scale = s;
    this.view.check = 2 ** Math.round(Math.log2(s));
    this.controls.minDistance = 1.2 * s;
    this.controls.maxDistance = 15 * s;
    this.camera.near = 0.05 * s;
    this.camera.updateProjectionMatrix();
    this.scene.fog.near = 25 * s;
    this.scene.fog.far = 70 * s;
    this.sunOffset.copy(SUN_OFFSET).multiplyScalar(s);
    Object.assign(this.sun.shadow.camera, { left: -4 * s, right: 4 * s, top: 4 * s, bottom: -4 * s, near: 0.5 * s, far: 30 * s });
    this.sun.shadow.camera.updateProjectionMatrix();
  }

  /** Places the links and the load by `m`: 16 values (column-major 4 x 4) per link, then the
   * load's, all zeros while there is none. */
  place(m) {
    const { links, load } = this;
    for (let i = 0; i < links.length; i++) {
      links[i].matrix.fromArray(m, 16 * i);
      links[i].matrixWorldNeedsUpdate = true;
    }
    const k = 16 * links.length;
    load.visible = m[k + 15] !== 0;
    if (load.visible) {
      load.matrix.fromArray(m, k);
      load.matrixWorldNeedsUpdate = true;
    }
    this.torso.set(m[12], m[13], m[14]);
  }

  /** The camera back to its place behind the torso, placed by `m`. */
  resetCamera(m) {
    this.place(m);
    this.controls.target.copy(this.torso);
    this.camera.position.copy(this.torso).addScaledVector(CAMERA_OFFSET, this.view.scale);
    this.controls.update();
  }

  /** Places the bodies by `m` and draws them, the camera following the torso at the offset the
   * operator orbited it to. */
  render(m) {
    const { camera, controls, sun, torso, offset } = this;
    this.place(m);
    offset.subVectors(camera.position, controls.target);
    controls.target.copy(torso);
    camera.position.copy(torso).add(offset);
    controls.update();
    sun.position.copy(torso).add(this.sunOffset);
    sun.target.position.copy(torso);
    this.renderer.render(this.scene, camera);
  }

  /** Fits the renderer to the canvas's parent. */
  resize() {
    const { clientWidth: w, clientHeight: h } = this.canvas.parentElement;
    if (w === 0 || h === 0) return;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }
}
