// The browser client of `mtlhrl serve`: starts a live episode on the server (which steps the
// plant and its controller), reads the episode's frames from the event stream, and draws them:
// the arm in 3-D beside its reference as a ghost, or hyperchaos8d's phase portrait, and the
// errors, actions and rewards as plots. The page never simulates anything itself.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import URDFLoader from 'urdf-loader';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './style.css';

const $ = (id) => document.getElementById(id);

// Points each plot keeps (a rolling window); the stream sends at most ~1000 frames a second.
const MAX_POINTS = 6000;
// End-effector trail length, in frames drawn.
const TRAIL_POINTS = 600;
const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2'];

// Controllers per plant, as `mtlhrl plants` lists them; `manual` is `zero` with the sliders.
// What the noise and disturbance switches set when off (the plant file's keys).
const ARM_QUIET = { process_noise_variance: 0, actuator_noise_std: 0, sensor_noise_variance: 0 };
const QUIET = { arm5dof: ARM_QUIET, arm: ARM_QUIET, hyperchaos8d: { process_noise_variance: 0 } };
const CALM = { arm5dof: { disturbance_amplitude: 0 }, arm: { disturbance_amplitude: 0 }, hyperchaos8d: {} };
// The model-error choices per plant: a label and plant keys of parameter error, drawn at every
// reset (the scenarios of docs/results.md).
const ARM_ERRORS = {
  none: ['none', {}],
  payload: ['payload 0–2 kg, links ±20 %, friction', { payload_mass: [0, 2], link_mass_scale: [0.8, 1.2], joint_viscous_friction: [0, 0.5] }],
  delay: ['… and a torque delay of 1–2 periods', { payload_mass: [0, 2], link_mass_scale: [0.8, 1.2], joint_viscous_friction: [0, 0.5], torque_delay: [1, 2] }],
};
const MODEL_ERRORS = {
  hyperchaos8d: { none: ['none', {}], gamma: ['gamma ±20 %', { gamma_scale: [0.8, 1.2] }], gain: ['actuators ×[1, 2]', { input_gain: [1.0, 2.0] }] },
  arm5dof: ARM_ERRORS,
  arm: ARM_ERRORS,
};
// The paper's arm's joints by their role; another robot's by their URDF names.
const ARM5DOF_JOINTS = ['base yaw', 'shoulder pitch', 'elbow pitch', 'wrist pitch', 'wrist roll'];
const isArm = (plant) => plant === 'arm5dof' || plant === 'arm';

/** An error reply of the API: its HTTP status, `code` and `message`. */
class ApiFailure extends Error {
  constructor(status, code, message) {
    super(`${code}: ${message}`);
    this.status = status;
    this.code = code;
  }
}

// The token: from `#token=...` (kept out of the server's logs: a fragment is never sent), else
// from this tab's storage, else asked for when the server answers 401.
let token = sessionStorage.getItem('mtlhrl-token');
const fragment = new URLSearchParams(location.hash.slice(1)).get('token');
if (fragment) {
  token = fragment;
  sessionStorage.setItem('mtlhrl-token', token);
  history.replaceState(null, '', location.pathname + location.search);
}

// One prompt at a time, however many requests were refused.
let asking = null;
function askToken() {
  asking ??= new Promise((resolve) => {
    const dialog = $('token-dialog');
    dialog.addEventListener('close', () => {
      token = $('token-input').value;
      sessionStorage.setItem('mtlhrl-token', token);
      asking = null;
      resolve();
    }, { once: true });
    dialog.showModal();
  });
  return asking;
}

async function call(method, path, body, accept = 'application/json', signal = undefined) {
  for (;;) {
    const headers = { Accept: accept };
    if (token) headers.Authorization = `Bearer ${token}`;
    if (body !== undefined) headers['Content-Type'] = 'application/json';
    const reply = await fetch(path, { method, headers, signal, body: body === undefined ? undefined : JSON.stringify(body) });
    if (reply.status === 401) {
      await askToken();
      continue;
    }
    if (!reply.ok) {
      const text = await reply.text();
      let error = { code: `http_${reply.status}`, message: text };
      try { error = JSON.parse(text).error; } catch { /* not JSON: keep the text */ }
      throw new ApiFailure(reply.status, error.code, error.message);
    }
    return reply;
  }
}
const json = async (method, path, body) => (await call(method, path, body)).json();

function status(text, isError = false) {
  $('status').textContent = text;
  $('status').classList.toggle('error', isError);
  if (isError) console.warn(text);
}

// ---------------------------------------------------------------------------------------------
// Plots

/** A uPlot chart in `#plots` with `names` series against time, its data kept as arrays. */
function makePlot(key, title, names, { log = false, range, dashes } = {}) {
  const box = document.createElement('div');
  box.className = 'plot';
  box.dataset.plot = key;
  const heading = document.createElement('h3');
  heading.textContent = title;
  box.append(heading);
  $('plots').append(box);
  const width = Math.max(420, $('side').clientWidth - 12);
  const series = [{ label: 't (s)' }, ...names.map((label, i) => ({ label, stroke: COLORS[i % COLORS.length], width: 1.2, points: { show: false } }))];
  const hooks = dashes ? { draw: [(u) => drawDashes(u, dashes())] } : {};
  const plot = new uPlot({
    width, height: 170, series, hooks,
    scales: { x: { time: false }, y: log ? { distr: 3 } : range ? { range } : {} },
    axes: [{}, { size: 60 }],
    legend: { live: false },
  }, [[], ...names.map(() => [])], box);
  return { key, plot, data: [[], ...names.map(() => [])], dirty: false };
}

/** Horizontal dashed lines at `levels` ([value, colour]): the targets and the torque limits. */
function drawDashes(u, levels) {
  const { ctx } = u;
  ctx.save();
  ctx.setLineDash([5, 4]);
  ctx.lineWidth = 1;
  for (const [value, color] of levels) {
    const y = u.valToPos(value, 'y', true);
    if (!Number.isFinite(y)) continue;
    ctx.strokeStyle = color;
    ctx.beginPath();
    ctx.moveTo(u.bbox.left, y);
    ctx.lineTo(u.bbox.left + u.bbox.width, y);
    ctx.stroke();
  }
  ctx.restore();
}

function push(plot, x, values) {
  plot.data[0].push(x);
  values.forEach((v, i) => plot.data[i + 1].push(Number.isFinite(v) ? v : null));
  if (plot.data[0].length > MAX_POINTS) plot.data.forEach((column) => column.splice(0, column.length - MAX_POINTS));
  plot.dirty = true;
}

// ---------------------------------------------------------------------------------------------
// The 3-D view

const canvas = $('scene');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
const scene = new THREE.Scene();
const BACKGROUND = new THREE.Color('#eef1f5');
scene.background = BACKGROUND;
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
const orbit = new OrbitControls(camera, canvas);
scene.add(new THREE.HemisphereLight('#ffffff', '#8a8f99', 2.2));
const sun = new THREE.DirectionalLight('#ffffff', 1.6);
sun.position.set(2, 3, 4);
scene.add(sun);
// URDF and the plant are Z-up; three.js is Y-up.
const world = new THREE.Group();
world.rotation.x = -Math.PI / 2;
scene.add(world);

function resize() {
  const { clientWidth: w, clientHeight: h } = canvas.parentElement;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
new ResizeObserver(resize).observe(canvas.parentElement);

function clearWorld() {
  world.traverse((o) => {
    o.geometry?.dispose();
    o.material?.dispose();
  });
  world.clear();
}

/** A line of at most `capacity` points, the oldest dropped first (a trail, a trajectory). */
function polyline(color, capacity) {
  const positions = new Float32Array(capacity * 3);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setDrawRange(0, 0);
  const line = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color }));
  line.frustumCulled = false;
  world.add(line);
  let count = 0;
  return (x, y, z) => {
    if (count === capacity) {
      positions.copyWithin(0, 3);
      count -= 1;
    }
    positions.set([x, y, z], 3 * count);
    count += 1;
    geometry.setDrawRange(0, count);
    geometry.attributes.position.needsUpdate = true;
  };
}

// The robot select's values: a shipped robot's name, or FILE_PREFIX and a URDF file of the
// server's --urdf-dir.
const FILE_PREFIX = 'file:';

/**
 * The arm to draw: the paper's from its plant's URDF, a shipped robot or a file of the server's
 * URDF directory from its own (whose meshes the server serves at the URLs that URDF names): its
 * URDF text, actuated joints (the plant's, from the base outwards), tip link and effort limits.
 */
async function armDescription(plant, robot) {
  const xml = (path) => call('GET', path, undefined, 'application/xml').then((r) => r.text());
  if (plant === 'arm5dof') {
    const limits = (await json('GET', '/v1/plants/arm5dof')).spec.action_space.high;
    return { urdf: await xml('/v1/plants/arm5dof/urdf'), joints: null, labels: ARM5DOF_JOINTS, tip: 'hand', limits };
  }
  const file = robot.startsWith(FILE_PREFIX) ? encodeURIComponent(robot.slice(FILE_PREFIX.length)) : null;
  const info = file
    ? await json('GET', `/v1/urdf-files/${file}`)
    : (await json('GET', '/v1/robots')).robots.find((r) => r.name === robot);
  const joints = info.joints.map((j) => j.name);
  return {
    urdf: await xml(file ? `/v1/urdf-files/${file}/urdf` : `/v1/robots/${robot}/urdf`),
    joints, labels: joints, tip: info.tip_link, limits: info.joints.map((j) => j.effort),
  };
}

/**
 * urdf-loader's mesh loading (STL, Collada), sending the token: the meshes of the server's URDF
 * directory are the operator's files, served only with it.
 */
function loadMeshWithToken(path, manager, material, done) {
  const stl = /\.stl$/i.test(path);
  if (!stl && !/\.dae$/i.test(path)) {
    done(null, new Error(`no loader for the mesh ${path} (the page draws STL and Collada)`));
    return;
  }
  const loader = stl ? new STLLoader(manager) : new ColladaLoader(manager);
  if (token) loader.setRequestHeader({ Authorization: `Bearer ${token}` });
  loader.load(path, (loaded) => done(stl ? new THREE.Mesh(loaded, material || new THREE.MeshPhongMaterial()) : loaded.scene), null, (err) => done(null, err));
}

async function armScene(arm) {
  // Published robots draw their visual meshes (Collada, STL); the paper's arm its primitive
  // collision shapes, the ones its contacts are computed from.
  const meshed = arm.urdf.includes('<mesh');
  const manager = new THREE.LoadingManager();
  const loaded = new Promise((resolve) => { manager.onLoad = resolve; });
  const loader = new URDFLoader(manager);
  loader.loadMeshCb = loadMeshWithToken;
  loader.parseVisual = meshed;
  loader.parseCollision = !meshed;
  const isShape = (o) => (meshed ? o.isURDFVisual : o.isURDFCollider);
  const robots = [];
  const build = (material) => {
    const robot = loader.parse(arm.urdf);
    robots.push([robot, material]);
    world.add(robot);
    return robot;
  };
  // The meshes arrive after parsing: painted once they all have.
  const paint = () => {
    for (const [robot, material] of robots) {
      robot.traverse((o) => {
        if (isShape(o)) o.visible = true;
        if (o.isMesh) o.material = material;
      });
    }
  };
  const blue = new THREE.MeshStandardMaterial({ color: '#3b6fb6', roughness: 0.55, metalness: 0.1 });
  const red = new THREE.MeshStandardMaterial({ color: '#d62728', roughness: 0.55, metalness: 0.1 });
  const actual = build(blue);
  const ghost = build(new THREE.MeshStandardMaterial({ color: '#e8833a', transparent: true, opacity: 0.28, depthWrite: false }));
  if (meshed) await loaded;
  paint();
  // Each link's own meshes (not its child links'), to colour the links in contact.
  const linkMeshes = Object.fromEntries(Object.entries(actual.links).map(([name, link]) => {
    const meshes = [];
    for (const child of link.children) if (isShape(child)) child.traverse((o) => { if (o.isMesh) meshes.push(o); });
    return [name, meshes];
  }));
  const grid = new THREE.GridHelper(2.4, 12, '#9aa3b2', '#c9ced8');
  grid.rotation.x = Math.PI / 2;
  world.add(grid);
  const trail = polyline('#2ca02c', TRAIL_POINTS);
  camera.position.set(1.5, 1.2, 1.6);
  orbit.target.set(0, 0.45, 0);
  orbit.update();
  const joints = arm.joints ?? Object.values(actual.joints).filter((j) => j.jointType !== 'fixed').map((j) => j.name);
  const hand = actual.links[arm.tip];
  return {
    joints,
    draw(frame) {
      joints.forEach((name, i) => {
        actual.setJointValue(name, frame.state[i]);
        ghost.setJointValue(name, frame.reference[i]);
      });
      const touching = frame.contacts && frame.contacts.clearance <= 0 ? frame.contacts.between : [];
      for (const [name, meshes] of Object.entries(linkMeshes)) {
        const material = touching.includes(name) ? red : blue;
        for (const mesh of meshes) mesh.material = material;
      }
      actual.updateMatrixWorld(true);
      const p = world.worldToLocal(hand.getWorldPosition(new THREE.Vector3()));
      trail(p.x, p.y, p.z);
    },
    /** The links drawn in contact (red), for the tests. */
    inContact() {
      return Object.entries(linkMeshes).filter(([, meshes]) => meshes.length && meshes[0].material === red).map(([name]) => name);
    },
    /** The actual arm's box on the canvas, in drawing-buffer pixels (the tests look in it). */
    screenBox() {
      const box = new THREE.Box3().setFromObject(actual);
      const corners = [];
      for (const x of [box.min.x, box.max.x]) for (const y of [box.min.y, box.max.y]) for (const z of [box.min.z, box.max.z]) corners.push(new THREE.Vector3(x, y, z));
      const screen = corners.map((c) => c.project(camera)).map((c) => [(c.x + 1) / 2 * canvas.width, (1 - c.y) / 2 * canvas.height]);
      const xs = screen.map((p) => p[0]);
      const ys = screen.map((p) => p[1]);
      return { left: Math.floor(Math.min(...xs)), right: Math.ceil(Math.max(...xs)), top: Math.floor(Math.min(...ys)), bottom: Math.ceil(Math.max(...ys)) };
    },
  };
}

function phaseScene(target) {
  const trajectory = polyline('#1f77b4', MAX_POINTS);
  const marker = new THREE.Mesh(new THREE.SphereGeometry(0.06), new THREE.MeshStandardMaterial({ color: '#d62728' }));
  marker.position.set(target[0], target[1], target[2]);
  world.add(marker);
  world.add(new THREE.AxesHelper(2));
  camera.position.set(8, 6, 8);
  orbit.target.set(target[0], target[2], -target[1]);
  orbit.update();
  return {
    draw(frame) {
      const [x1, x2, x3] = frame.state;
      if ([x1, x2, x3].every(Number.isFinite)) trajectory(x1, x2, x3);
    },
  };
}

// ---------------------------------------------------------------------------------------------
// The episode

const view = {
  envId: null,
  plant: null,
  playing: false,
  frames: 0,
  last: null,
  plots: {},
  drawer: null,
  stream: null,
  /** The joint angles (or states) the readout shows, full precision: what the tests compare. */
  shown: [],
};
window.mtlhrl = view;

function readoutRows(names) {
  const body = $('readout').querySelector('tbody');
  body.replaceChildren(...names.map((name, i) => {
    const row = document.createElement('tr');
    row.innerHTML = `<td>${name}</td><td data-col="actual" data-index="${i}"></td><td data-col="reference"></td><td data-col="error"></td><td data-col="action"></td>`;
    return row;
  }));
}

function showReadout(frame) {
  const rows = $('readout').querySelectorAll('tbody tr');
  const n = rows.length;
  view.shown = frame.state.slice(0, n);
  rows.forEach((row, i) => {
    const cells = row.querySelectorAll('td');
    const fill = (cell, v) => {
      cell.dataset.value = v === undefined || v === null ? '' : String(v);
      cell.textContent = v === undefined || v === null ? '—' : v.toFixed(4);
    };
    fill(cells[1], frame.state[i]);
    fill(cells[2], frame.reference[i]);
    fill(cells[3], frame.error[i]);
    fill(cells[4], frame.action ? frame.action[i] : null);
  });
}

function onFrames(frames) {
  for (const frame of frames) {
    view.frames += 1;
    view.last = frame;
    const t = frame.time;
    if (isArm(view.plant)) {
      const e = frame.error.slice(0, frame.error.length / 2);
      push(view.plots.error, t, [...e, Math.hypot(...e)]);
      if (frame.action) push(view.plots.torque, t, frame.action);
    } else {
      push(view.plots.states, t, frame.state);
      push(view.plots.norm, t, [Math.max(Math.hypot(...frame.error), 1e-12)]);
    }
    if (frame.reward !== null && frame.reward !== undefined) push(view.plots.reward, t, [frame.reward]);
    view.drawer?.draw(frame);
  }
  const last = frames[frames.length - 1];
  if (!last) return;
  showReadout(last);
  const contacts = last.contacts
    ? `; clearance ${last.contacts.clearance.toFixed(3)} m (${last.contacts.between.join(' – ')}), ${last.contacts.steps_in_contact} steps in contact`
    : '';
  $('view-caption').textContent = `t = ${last.time.toFixed(2)} s, step ${last.step}${last.disturbance_active ? ', disturbance on' : ''}${contacts}`;
  $('view-caption').dataset.clearance = last.contacts ? String(last.contacts.clearance) : '';
  if (last.done) {
    setPlaying(false);
    status(last.diverged ? 'diverged: the episode is over (start a new one)' : 'episode over (start a new one)', last.diverged);
  }
}

// Server-Sent Events through fetch (EventSource cannot send the token).
async function readStream(envId, signal) {
  await events(`/v1/envs/${envId}/live/events`, signal, (name, text) => {
    if (name === 'frames') onFrames(JSON.parse(text));
    else if (name === 'failed') { setPlaying(false); status(`failed: ${text}`, true); }
    else if (name === 'lagged') status(`the page fell behind: ${text} batches skipped`);
  });
  if (!signal.aborted) status('the stream ended (the env was deleted or the server stopped)', true);
}

function setPlaying(playing) {
  view.playing = playing;
  $('play').textContent = playing ? 'Pause' : 'Play';
}

function pace() {
  const speed = $('speed').value;
  return speed === 'fastest' ? { fastest: true } : { fastest: false, speed: Number(speed) };
}

async function live(body) {
  const reply = await json('POST', `/v1/envs/${view.envId}/live`, body);
  setPlaying(reply.playing);
  return reply;
}

async function newEpisode(playing = false) {
  $('start').disabled = true;
  try {
    return await startEpisode(playing);
  } finally {
    $('start').disabled = false;
  }
}

/** A new episode of the chosen plant and controller, playing when `playing`. */
async function startEpisode(playing = false) {
  const plant = $('plant').value;
  const choice = $('controller').value;
  const controller = choice === 'manual' ? 'zero' : choice;
  const seed = Number($('seed').value) || 0;
  const robot = $('robot').value;
  const config = {
    ...(plant === 'arm' ? (robot.startsWith(FILE_PREFIX) ? { urdf: robot.slice(FILE_PREFIX.length) } : { robot }) : {}),
    ...($('noise').checked ? {} : QUIET[plant]),
    ...($('disturbance').checked ? {} : CALM[plant]),
    ...(isArm(plant) && $('contacts').checked ? { contacts: 'report' } : {}),
    ...(MODEL_ERRORS[plant]?.[$('model-error').value]?.[1] ?? {}),
  };
  view.stream?.abort();
  if (view.envId) await call('DELETE', `/v1/envs/${view.envId}`).catch(() => {});
  view.envId = null;
  const created = await json('POST', '/v1/envs', { plant, config });
  view.envId = created.env_id;
  view.plant = plant;
  view.frames = 0;
  for (const p of Object.values(view.plots)) p.plot.destroy();
  view.plots = {};
  $('plots').replaceChildren();
  clearWorld();
  const started = await live({ controller, seed, playing, ...pace() });
  showParameters((await json('GET', `/v1/envs/${view.envId}/state`)).parameters);
  if (isArm(plant)) {
    const arm = await armDescription(plant, robot);
    const { labels: joints, limits } = arm;
    view.plots = {
      error: makePlot('error', 'joint errors (rad) and their norm', [...joints, '|e_q|']),
      torque: makePlot('torque', 'torques (N m), limits dashed', joints, {
        dashes: () => limits.flatMap((l, i) => [[l, COLORS[i]], [-l, COLORS[i]]]),
      }),
      reward: makePlot('reward', 'reward', ['reward']),
    };
    view.drawer = await armScene(arm);
    readoutRows(joints);
    buildSliders(joints, limits);
  } else {
    const names = Array.from({ length: 8 }, (_, i) => `x${i + 1}`);
    const target = started.frame.reference;
    view.plots = {
      states: makePlot('states', 'states, targets dashed', names, { dashes: () => target.map((v, i) => [v, COLORS[i]]) }),
      norm: makePlot('norm', 'error norm |e| (log scale)', ['|e|'], { log: true }),
      reward: makePlot('reward', 'reward', ['reward']),
    };
    view.drawer = phaseScene(target);
    readoutRows(names);
    $('manual').hidden = true;
  }
  $('play').disabled = false;
  $('step').disabled = false;
  status(`env ${view.envId}: ${plant === 'arm' ? `arm (${robot})` : plant}, ${choice}, seed ${seed}`);
  const abort = new AbortController();
  view.stream = abort;
  readStream(view.envId, abort.signal).catch((e) => { if (!abort.signal.aborted) status(String(e), true); });
  return started;
}

function buildSliders(joints, limits) {
  const box = $('sliders');
  box.replaceChildren(...joints.map((name, i) => {
    const label = document.createElement('label');
    label.innerHTML = `<span>${name}</span><input type="range" min="${-limits[i]}" max="${limits[i]}" step="${limits[i] / 100}" value="0" /><output>0</output>`;
    const input = label.querySelector('input');
    input.addEventListener('input', () => {
      label.querySelector('output').textContent = Number(input.value).toFixed(1);
      sendOffsets();
    });
    return label;
  }));
  $('manual').hidden = false;
}

function sliderValues() {
  const inputs = $('sliders').querySelectorAll('input');
  return isArm(view.plant) && inputs.length ? Array.from(inputs, (i) => Number(i.value)) : undefined;
}

// At most one offset request in flight; the latest values win.
let offsetsBusy = false;
let offsetsAgain = false;
async function sendOffsets() {
  if (!view.envId) return;
  if (offsetsBusy) { offsetsAgain = true; return; }
  offsetsBusy = true;
  try {
    do {
      offsetsAgain = false;
      await live({ action_offset: sliderValues() });
    } while (offsetsAgain);
  } catch (e) {
    status(String(e), true);
  } finally {
    offsetsBusy = false;
  }
}

/** The true parameters a randomized plant drew for this episode (none for a nominal plant). */
function showParameters(parameters) {
  const box = $('parameters');
  box.hidden = !parameters;
  box.textContent = parameters
    ? `true plant: ${Object.entries(parameters).map(([name, values]) => `${name} [${values.map((v) => v.toPrecision(3)).join(', ')}]`).join('; ')}`
    : '';
}

// Each plant's controllers as the server lists them (`GET /v1/plants/{plant}`), asked once.
const plantControllers = {};

async function fillControllers() {
  const plant = $('plant').value;
  $('robot-choice').hidden = plant !== 'arm';
  const errors = MODEL_ERRORS[plant];
  $('error-choice').hidden = !errors;
  if (errors && $('model-error').dataset.plant !== plant) {
    // The choices of this plant, `none` first.
    $('model-error').replaceChildren(...Object.entries(errors).map(([value, [label]]) => new Option(label, value)));
    $('model-error').dataset.plant = plant;
  }
  // A failed request is asked again next time, not kept.
  plantControllers[plant] ??= json('GET', `/v1/plants/${plant}`).then((d) => d.controllers.map((c) => c.name))
    .catch((e) => { delete plantControllers[plant]; throw e; });
  const names = [...await plantControllers[plant]];
  if ($('plant').value !== plant) return;
  // `manual` is the page's own: zero torque plus the sliders' (the arms), before the baselines.
  if (isArm(plant)) names.splice(names.includes('zero') ? names.indexOf('zero') : names.length, 0, 'manual');
  const select = $('controller');
  select.replaceChildren(...names.map((name) => new Option(name, name)));
  // The daemon's runs of this plant with a checkpoint, when the server trains.
  json('GET', '/v1/runs').then(({ runs }) => {
    for (const run of runs) {
      if (run.plant === plant && run.progress && run.progress.env_steps > 0) {
        select.append(new Option(`run:${run.run_id} (${run.algo}, ${run.status})`, `run:${run.run_id}`));
      }
    }
  }).catch((e) => { if (!(e instanceof ApiFailure && e.code === 'no_runs')) console.warn(e); });
}

// ---------------------------------------------------------------------------------------------
// Training runs: the daemon's runs, and one run's learning curve as its evaluations arrive.

const runs = { chosen: null, stream: null, curve: null };
view.runs = runs;

/** Reads an event stream `path` (with the token), calling `handle(name, data)` per event. */
async function events(path, signal, handle) {
  // The signal aborts the request itself, and a stream being read.
  const reply = await call('GET', path, undefined, 'text/event-stream', signal);
  const reader = reply.body.pipeThrough(new TextDecoderStream()).getReader();
  if (signal.aborted) { reader.cancel(); return; }
  signal.addEventListener('abort', () => reader.cancel());
  let buffer = '';
  for (;;) {
    const { value, done } = await reader.read();
    if (done) return;
    buffer += value;
    let end;
    while ((end = buffer.indexOf('\n\n')) >= 0) {
      const block = buffer.slice(0, end);
      buffer = buffer.slice(end + 2);
      let name = 'message';
      const data = [];
      for (const line of block.split('\n')) {
        if (line.startsWith('event:')) name = line.slice(6).trim();
        else if (line.startsWith('data:')) data.push(line.slice(5).replace(/^ /, ''));
      }
      if (data.length) handle(name, data.join('\n'));
    }
  }
}

function runRow(run) {
  const row = document.createElement('tr');
  row.dataset.run = run.run_id;
  row.classList.toggle('chosen', run.run_id === runs.chosen);
  const iae = run.progress?.last_iae;
  row.innerHTML = `<td>${run.run_id}</td><td>${run.algo}</td><td>${run.plant}</td><td>${run.status}</td><td>${run.progress?.env_steps ?? 0}</td><td>${Number.isFinite(iae) ? iae.toFixed(3) : '—'}</td>`;
  row.addEventListener('click', () => followRun(run.run_id));
  return row;
}

async function listRuns() {
  try {
    const { runs: list } = await json('GET', '/v1/runs');
    $('runs').hidden = false;
    $('run-table').querySelector('tbody').replaceChildren(...list.map(runRow));
  } catch (e) {
    // A server without a data dir trains nothing: no panel.
    if (!(e instanceof ApiFailure && e.code === 'no_runs')) console.warn(e);
  }
}

async function followRun(id) {
  runs.stream?.abort();
  runs.chosen = id;
  listRuns();
  const box = $('run-curve');
  runs.curve?.plot.destroy();
  box.replaceChildren();
  const width = Math.max(420, $('side').clientWidth - 40);
  const data = [[], []];
  const plot = new uPlot({
    width, height: 170, title: `${id}: evaluation IAE (log scale) against env steps`,
    series: [{ label: 'env steps' }, { label: 'IAE', stroke: COLORS[0], width: 1.5, points: { show: true, size: 4 } }],
    scales: { x: { time: false }, y: { distr: 3 } },
    axes: [{}, { size: 60 }],
  }, data, box);
  runs.curve = { plot, data };
  const add = (point) => {
    if (!Number.isFinite(point.iae) || point.iae <= 0) return;
    data[0].push(point.env_steps);
    data[1].push(point.iae);
    plot.setData(data);
  };
  const abort = new AbortController();
  runs.stream = abort;
  // The stream sends every evaluation so far first, then each new one; status and progress
  // events refresh the table.
  events(`/v1/runs/${id}/events`, abort.signal, (name, text) => {
    if (name === 'evaluation') add(JSON.parse(text));
    else if (name === 'status' || name === 'progress') listRuns();
  }).catch((e) => { if (!abort.signal.aborted) status(String(e), true); });
}

function guard(action) {
  return () => action().catch((e) => status(e instanceof ApiFailure ? e.message : String(e), true));
}

$('plant').addEventListener('change', guard(fillControllers));
$('start').addEventListener('click', guard(() => newEpisode()));
$('play').addEventListener('click', guard(() => live({ playing: !view.playing, ...pace() })));
$('step').addEventListener('click', guard(() => live({ steps: Number($('step-count').value) || 1 })));
$('speed').addEventListener('change', guard(() => (view.envId ? live(pace()) : Promise.resolve())));
$('zero-sliders').addEventListener('click', () => {
  $('sliders').querySelectorAll('input').forEach((i) => { i.value = 0; });
  $('sliders').querySelectorAll('output').forEach((o) => { o.textContent = '0'; });
  sendOffsets();
});

function frame() {
  for (const p of Object.values(view.plots)) {
    if (p.dirty) {
      p.plot.setData(p.data);
      p.dirty = false;
    }
  }
  orbit.update();
  renderer.render(scene, camera);
  requestAnimationFrame(frame);
}

// The robots the `arm` plant offers: the shipped ones, then the server's URDF files (when it
// serves a --urdf-dir).
Promise.all([json('GET', '/v1/robots'), json('GET', '/v1/urdf-files')]).then(([{ robots }, { files }]) => {
  const shipped = robots.filter((r) => r.name !== 'arm5dof').map((r) => new Option(`${r.name} (${r.joints.length} joints)`, r.name));
  const served = document.createElement('optgroup');
  served.label = "the server's URDF files";
  served.append(...files.map((f) => new Option(f, FILE_PREFIX + f)));
  $('robot').replaceChildren(...shipped, ...(files.length ? [served] : []));
}).catch((e) => console.warn(e));

resize();
// A newcomer sees the paper's arm track its reference at once: an episode with the reference
// controller, playing in real time (New episode replaces it).
guard(async () => {
  await fillControllers();
  await newEpisode(true);
})();
listRuns();
setInterval(listRuns, 5000);
requestAnimationFrame(frame);
