// The report's interactive 3D views (report/detail/scene_view.hpp writes their data). Inlined into the report as a
// module script, after three.js and its OrbitControls as text: each is imported from a Blob URL, so the report
// stays one file that opens offline. Each view is a <div class="view3d"> inside a filmstrip's figure, with a 2D
// canvas: the scene, the object and the finger pair at the filmstrip's frame, orbited and zoomed with the mouse,
// redrawn whenever the filmstrip's slider (or its play button) shows another frame. report.html#check-3d draws
// every view, moves every slider and says what it saw in #view-check (the browser test reads it).
const text = (id) => document.getElementById(id).textContent;
const blobUrl = (source) => URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));

function decode(base64, Type) {
  const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
  return new Type(bytes.buffer);
}

function geometries(THREE) {
  const meshes = JSON.parse(text('glab-meshes')), made = new Map();
  return (key) => {
    if (!made.has(key)) {
      const m = meshes[key], g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(decode(m.v, Float32Array), 3));
      g.setIndex(new THREE.BufferAttribute(decode(m.f, m.wide ? Uint32Array : Uint16Array), 1));
      made.set(key, g);
    }
    return made.get(key);
  };
}

function setPose(THREE, object, p) {  // p: x y z (m), then the quaternion w x y z
  object.position.set(p[0], p[1], p[2]);
  object.quaternion.set(p[4], p[5], p[6], p[3]);
}

// One WebGL renderer for every view (a browser keeps only about 16 WebGL contexts a page alive): it draws a view off
// screen, and the view copies the picture onto its own 2D canvas.
function makeView(THREE, OrbitControls, geometry, renderer, div) {
  const data = JSON.parse(div.querySelector('script').textContent);
  const canvas = div.querySelector('canvas'), context = canvas.getContext('2d');
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
  const camera = new THREE.PerspectiveCamera((data.camera.fov_y * 180) / Math.PI, 1.5, 1e-3, 50);
  camera.up.set(0, 0, 1);
  camera.position.fromArray(data.camera.eye);
  const sun = new THREE.DirectionalLight(0xffffff, 1.2);
  camera.add(sun);
  scene.add(camera);
  const groups = {};
  const bodies = data.bodies.map((b) => {
    const g = b.box ? new THREE.BoxGeometry(b.box[0], b.box[1], b.box[2]) : geometry(b.mesh);
    const material = new THREE.MeshPhongMaterial({ color: b.color, flatShading: true, shininess: 10 });
    const mesh = new THREE.Mesh(g, material);
    (groups[b.group] = groups[b.group] || []).push(mesh);
    scene.add(mesh);
    return { mesh, poses: b.poses };
  });
  const controls = new OrbitControls(camera, canvas);
  controls.target.fromArray(data.camera.target);
  controls.update();
  let shown = 0;
  const draw = () => {
    renderer.setSize(canvas.width, canvas.height, false);
    renderer.render(scene, camera);
    context.drawImage(renderer.domElement, 0, 0);
  };
  const show = (i) => {
    i = Math.max(0, Math.min(data.frames.length - 1, i));
    const move = new THREE.Vector3().fromArray(data.follow[i]).sub(new THREE.Vector3().fromArray(data.follow[shown]));
    camera.position.add(move);
    controls.target.add(move);
    controls.update();
    for (const b of bodies) setPose(THREE, b.mesh, b.poses[Math.min(i, b.poses.length - 1)]);
    shown = i;
    div.setAttribute('data-shown', i);
    draw();
  };
  controls.addEventListener('change', draw);
  for (const box of div.querySelectorAll('input[data-group]'))
    box.addEventListener('change', () => {
      for (const m of groups[box.dataset.group] || []) m.visible = box.checked;
      draw();
    });
  const resize = () => {
    const ratio = window.devicePixelRatio || 1, w = canvas.clientWidth || 300, h = Math.round(w / 1.5);
    canvas.width = Math.round(w * ratio);
    canvas.height = Math.round(h * ratio);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    draw();
  };
  new ResizeObserver(resize).observe(canvas);
  const film = div.closest('.film');
  if (film) film.addEventListener('glab-frame', (e) => show(e.detail));
  div.hidden = false;
  resize();
  show(film && film.hasAttribute('data-shown') ? +film.getAttribute('data-shown') : data.frames.length - 1);
  return { canvas, film, draw };
}

// What a view shows now: the pixels that are not the background, and a hash of every pixel.
function look(view) {
  view.draw();
  const c = document.createElement('canvas');  // a copy to read: reading a view's own canvas would slow its drawing
  c.width = view.canvas.width;
  c.height = view.canvas.height;
  const context = c.getContext('2d', { willReadFrequently: true });
  context.drawImage(view.canvas, 0, 0);
  const px = context.getImageData(0, 0, c.width, c.height).data;
  let drawn = 0, hash = 2166136261;
  for (let k = 0; k < px.length; k += 4) {
    if (px[k] < 245 || px[k + 1] < 245 || px[k + 2] < 245) ++drawn;
    hash = Math.imul(hash ^ (px[k] | (px[k + 1] << 8) | (px[k + 2] << 16)), 16777619);
  }
  return { drawn, hash, pixels: c.width * c.height };
}

function check(views) {
  let drawn = 0, changed = 0;
  for (const v of views) {
    const before = look(v);
    if (before.drawn > before.pixels / 50) ++drawn;
    const range = v.film && v.film.querySelector('input[type=range]');
    if (!range) continue;
    range.value = 0;
    range.dispatchEvent(new Event('input'));
    const after = look(v);
    if (after.hash !== before.hash) ++changed;
  }
  const p = document.getElementById('view-check');
  p.textContent = '3D views: ' + views.length + ', drawn ' + drawn + ', the slider changed the picture in ' + changed;
  p.setAttribute('data-views', views.length);
  p.setAttribute('data-drawn', drawn);
  p.setAttribute('data-changed', changed);
}

const divs = document.querySelectorAll('.view3d');
if (divs.length) {
  const threeUrl = blobUrl(text('glab-three'));
  const THREE = await import(threeUrl);
  const orbit = text('glab-orbit').replace(/from\s*['"]three['"]/g, "from '" + threeUrl + "'");
  const { OrbitControls } = await import(blobUrl(orbit));
  const geometry = geometries(THREE);
  const views = [];
  let renderer = null;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {  // no WebGL here: the static pictures stand in, and the views stay hidden
  }
  for (const div of renderer ? divs : []) views.push(makeView(THREE, OrbitControls, geometry, renderer, div));
  if (location.hash === '#check-3d') check(views);
}
