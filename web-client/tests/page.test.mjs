// The browser client in a real browser (Debian's Chromium, driven by playwright-core), against
// a server this test starts: the page must play an arm episode on load; an arm episode with the
// reference controller must draw the arm
// (its blue in the arm's screen box, pixels changing as it moves), show exactly the joint
// angles `GET /v1/envs/{id}/state` reports, and plot every step; a published robot (the Panda,
// through the `arm` plant) must be drawn from its meshes with its 7 joints, and a URDF file of the
// server's --urdf-dir (the UR5's) from its own with its 6; the hyperchaos8d view must plot
// its 8 states; a training run's learning curve must be the run's; nothing may log an error or a
// warning, or fail a request.
//
//   MTLHRL_BIN=target/debug/mtlhrl CHROMIUM=/usr/bin/chromium node web-client/tests/page.test.mjs
//
// Screenshots go to $SCREENSHOTS (default target/web-client): `SCREENSHOTS=docs/figures`
// refreshes the README's.
import { spawn } from 'node:child_process';
import { mkdtempSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { chromium } from 'playwright-core';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const binary = process.env.MTLHRL_BIN ?? path.join(root, 'target', 'debug', 'mtlhrl');
const shots = path.resolve(root, process.env.SCREENSHOTS ?? path.join('target', 'web-client'));
const TOKEN = 'page-test-token';
const STEPS = 200;

function startServer() {
  const data = mkdtempSync(path.join(tmpdir(), 'mtlhrl-page-'));
  // The shipped descriptions double as the operator's URDF directory: the page draws the UR5
  // from its file there as a client's own robot.
  const server = spawn(binary, ['serve', '--bind', '127.0.0.1:0', '--token', TOKEN, '--data-dir', data, '--max-runs', '1',
    '--urdf-dir', path.join(root, 'urdf')], {
    stdio: ['ignore', 'ignore', 'pipe'],
  });
  const url = new Promise((resolve, reject) => {
    let text = '';
    const timer = setTimeout(() => reject(new Error(`no 'listening on' in 60 s:\n${text}`)), 60_000);
    server.stderr.on('data', (chunk) => {
      text += chunk;
      const found = text.match(/listening on (http:\/\/[0-9.:]+)/);
      if (found) { clearTimeout(timer); resolve(found[1]); }
    });
    server.on('exit', (code) => reject(new Error(`the server exited (${code}):\n${text}`)));
  });
  return { server, url, data };
}

async function api(url, route, body) {
  const headers = { Authorization: `Bearer ${TOKEN}` };
  if (body) headers['Content-Type'] = 'application/json';
  const reply = await fetch(url + route, { method: body ? 'POST' : 'GET', headers, body: body && JSON.stringify(body) });
  const text = await reply.text();
  assert.ok(reply.ok, `${route}: HTTP ${reply.status} ${text}`);
  return JSON.parse(text);
}

// A training run of about a second (tests/it/runs.rs's short run): three evaluations.
const SHORT_RUN = {
  algo: 'sac', plant: 'pendulum', seed: 4, total_steps: 1500,
  config: { 'train.eval_every': 500, 'train.checkpoint_every': 500, 'train.eval_seeds': 2, 'sac.learning_starts': 200,
    'sac.batch_size': 32, 'sac.actor.width': 16, 'sac.critic.width': 16 },
};

/** In the page: the canvas's pixels (RGBA, row-major) and its size. */
const readCanvas = () => {
  const source = document.getElementById('scene');
  const copy = document.createElement('canvas');
  copy.width = source.width;
  copy.height = source.height;
  const context = copy.getContext('2d');
  context.drawImage(source, 0, 0);
  return { width: copy.width, height: copy.height, pixels: Array.from(context.getImageData(0, 0, copy.width, copy.height).data) };
};

/** The arm's blue (not the ghost's orange nor the background) in `box` of a canvas image. */
function bluePixels(image, box) {
  let blue = 0;
  for (let y = Math.max(0, box.top); y < Math.min(image.height, box.bottom); y++) {
    for (let x = Math.max(0, box.left); x < Math.min(image.width, box.right); x++) {
      const k = 4 * (y * image.width + x);
      const [r, g, b] = image.pixels.slice(k, k + 3);
      if (b > r + 40 && b > g + 10) blue++;
    }
  }
  return blue;
}

async function main() {
  const { server, url: pending, data } = startServer();
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  try {
    const url = await pending;
    const run = await api(url, '/v1/runs', SHORT_RUN);
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    const problems = [];
    // three's ColladaLoader notes every Z-up Collada file it turns to three's Y-up; urdf-loader
    // places the result in the URDF's (Z-up) link frames: the Panda stands upright
    // (docs/figures/web-panda.png).
    const notice = /^THREE\.ColladaLoader: You are loading an asset with a Z-UP coordinate system/;
    page.on('console', (m) => {
      if (['error', 'warning'].includes(m.type()) && !notice.test(m.text())) problems.push(`console ${m.type()}: ${m.text()}`);
    });
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    page.on('requestfailed', (r) => {
      // Leaving a page cancels its open event stream: not a failure.
      if (!r.url().includes('/live/events')) problems.push(`request failed: ${r.url()} ${r.failure()?.errorText}`);
    });
    page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });

    await page.goto(`${url}/#token=${TOKEN}`);
    assert.equal(new URL(page.url()).hash, '', 'the token leaves the address bar');
    // On load the page plays an episode of the paper's arm with the reference controller.
    await page.waitForFunction(() => window.mtlhrl.envId && window.mtlhrl.playing && window.mtlhrl.frames >= 20, null, { timeout: 30_000 });
    const first = await page.evaluate(() => ({ plant: window.mtlhrl.plant, controller: document.getElementById('controller').value, envId: window.mtlhrl.envId }));
    assert.deepEqual([first.plant, first.controller], ['arm5dof', 'reference']);
    // The controllers offered are the server's for the plant, and the page's own `manual`.
    const listed = await page.$$eval('#controller option', (options) => options.map((o) => o.value));
    const offered = (await api(url, '/v1/plants/arm5dof')).controllers.map((c) => c.name);
    assert.deepEqual(listed.filter((n) => n !== 'manual' && !n.startsWith('run:')), offered);
    assert.ok(listed.includes('manual'), `${listed}`);
    // An arm episode with the reference controller, stepped STEPS times while paused.
    await page.selectOption('#plant', 'arm5dof');
    await page.selectOption('#controller', 'reference');
    await page.click('#start');
    await page.waitForFunction((id) => window.mtlhrl.envId && window.mtlhrl.envId !== id && window.mtlhrl.frames >= 1, first.envId);
    assert.equal(await page.evaluate(() => window.mtlhrl.playing), false, 'a new episode starts paused');
    await page.fill('#step-count', String(STEPS));
    await page.click('#step');
    await page.waitForFunction((n) => window.mtlhrl.last && window.mtlhrl.last.step === n, STEPS);
    const envId = await page.evaluate(() => window.mtlhrl.envId);

    // (b) The joint angles the page shows are the server's state.
    const shown = await page.$$eval('#readout td[data-col=actual]', (cells) => cells.map((c) => Number(c.dataset.value)));
    const info = await api(url, `/v1/envs/${envId}/state`);
    const { state } = info;
    assert.equal(shown.length, 5);
    shown.forEach((q, i) => assert.ok(Math.abs(q - state[i]) <= 1e-9, `joint ${i}: shown ${q}, state ${state[i]}`));

    // (c) The error plot holds every step (and the start).
    await page.waitForFunction((n) => window.mtlhrl.plots.error.plot.data[0].length >= n, STEPS);
    const points = await page.evaluate(() => window.mtlhrl.plots.error.plot.data[0].length);
    assert.ok(points >= STEPS, `error plot: ${points} points`);

    // (a) The arm is drawn: the actual arm's blue inside its projected box, and the picture
    // changes as it plays.
    const box = await page.evaluate(() => window.mtlhrl.drawer.screenBox());
    const before = await page.evaluate(readCanvas);
    const blue = bluePixels(before, box);
    assert.ok(blue > 500, `the arm's box ${JSON.stringify(box)} holds ${blue} blue pixels`);
    // The env reports contacts (the page's default): the caption shows the env's clearance,
    // and the links in contact are drawn red. Step on until some are (the paper's trajectory
    // puts the hand into the floor for half the episode).
    assert.equal(Number(await page.$eval('#view-caption', (c) => c.dataset.clearance)), info.contacts.clearance);
    let touching = [];
    for (let k = 0; k < 10 && touching.length === 0; k++) {
      const { contacts, step } = await page.evaluate(() => window.mtlhrl.last);
      const drawn = await page.evaluate(() => window.mtlhrl.drawer.inContact());
      if (contacts.clearance <= 0) {
        touching = contacts.between.filter((name) => name !== 'ground');
        assert.deepEqual(drawn, touching, `drawn red at clearance ${contacts.clearance}`);
        await page.screenshot({ path: path.join(shots, 'web-arm-contact.png') });
      } else {
        assert.deepEqual(drawn, [], `nothing red at clearance ${contacts.clearance}`);
        await page.click('#step');
        await page.waitForFunction((n) => window.mtlhrl.last.step === n, step + STEPS);
      }
    }
    assert.ok(touching.length > 0, 'no contact within 10 x 200 steps');
    await page.click('#play');
    await page.waitForFunction((n) => window.mtlhrl.last.step >= n + 50, STEPS);
    const after = await page.evaluate(readCanvas);
    let changed = 0;
    for (let k = 0; k < after.pixels.length; k += 4) {
      if (Math.abs(after.pixels[k] - before.pixels[k]) + Math.abs(after.pixels[k + 2] - before.pixels[k + 2]) > 30) changed++;
    }
    assert.ok(changed > 200, `${changed} pixels changed while the arm moved`);
    mkdirSync(shots, { recursive: true });
    await page.waitForFunction(() => window.mtlhrl.last.time >= 4.0, null, { timeout: 20_000 });
    await page.click('#play');
    await page.screenshot({ path: path.join(shots, 'web-arm.png') });

    // An episode of `robot` (the robot select's value) under the reference controller, stepped
    // 50 times: its `joints` rows show the server's state, and its blue shows; the blue count.
    const drawnRobot = async (robot, joints, name, shot) => {
      const before = await page.evaluate(() => window.mtlhrl.envId);
      await page.selectOption('#robot', robot);
      await page.selectOption('#controller', 'reference');
      await page.click('#start');
      await page.waitForFunction((id) => window.mtlhrl.plant === 'arm' && window.mtlhrl.envId !== id && window.mtlhrl.frames >= 1, before);
      await page.fill('#step-count', '50');
      await page.click('#step');
      await page.waitForFunction(() => window.mtlhrl.last && window.mtlhrl.last.step === 50);
      const envId = await page.evaluate(() => window.mtlhrl.envId);
      const shown = await page.$$eval('#readout td[data-col=actual]', (cells) => cells.map((c) => Number(c.dataset.value)));
      const { state } = await api(url, `/v1/envs/${envId}/state`);
      assert.equal(shown.length, joints, name);
      shown.forEach((q, i) => assert.ok(Math.abs(q - state[i]) <= 1e-9, `${name} joint ${i}: shown ${q}, state ${state[i]}`));
      const blue = bluePixels(await page.evaluate(readCanvas), await page.evaluate(() => window.mtlhrl.drawer.screenBox()));
      assert.ok(blue > 500, `${name}'s box holds ${blue} blue pixels`);
      await page.screenshot({ path: path.join(shots, shot) });
      return blue;
    };
    // (d) A published robot through the `arm` plant: the Panda drawn from its Collada meshes
    // (served by the binary), its 7 joints shown as the server's state.
    await page.selectOption('#plant', 'arm');
    const pandaBlue = await drawnRobot('panda', 7, 'the Panda', 'web-panda.png');
    // (d') A URDF file of the server's --urdf-dir (the UR5's, as a client's own robot): listed,
    // drawn from its meshes (fetched with the token), its 6 joints shown as the server's state.
    const ur5File = 'example-robot-data/robots/ur_description/urdf/ur5_robot.urdf';
    assert.ok((await api(url, '/v1/urdf-files')).files.includes(ur5File));
    const fileBlue = await drawnRobot(`file:${ur5File}`, 6, 'the UR5 file', 'web-urdf-file.png');
    // (d'') The arms' model errors: a torque delay drawn, shown as the server has it.
    await page.selectOption('#model-error', 'delay');
    await page.click('#start');
    await page.waitForFunction(() => !document.getElementById('parameters').hidden);
    const delayEnv = await page.evaluate(() => window.mtlhrl.envId);
    const delay = (await api(url, `/v1/envs/${delayEnv}/state`)).parameters.torque_delay[0];
    const delayText = await page.textContent('#parameters');
    assert.ok([1, 2].includes(delay) && delayText.includes(`torque_delay [${delay.toPrecision(3)}]`), delayText);
    await page.selectOption('#model-error', 'none');

    // (e) hyperchaos8d: 8 state series, plotted.
    await page.selectOption('#plant', 'hyperchaos8d');
    await page.selectOption('#controller', 'reference');
    await page.click('#start');
    await page.waitForFunction(() => window.mtlhrl.plant === 'hyperchaos8d' && window.mtlhrl.frames >= 1);
    await page.click('#play');
    await page.waitForFunction(() => window.mtlhrl.last.time >= 3.0, null, { timeout: 20_000 });
    await page.click('#play');
    const states = await page.evaluate(() => {
      const { plot } = window.mtlhrl.plots.states;
      return { series: plot.series.length - 1, points: plot.data[0].length, columns: plot.data.length - 1 };
    });
    assert.deepEqual({ series: states.series, columns: states.columns }, { series: 8, columns: 8 });
    assert.ok(states.points >= 300, `${states.points} points of the states`);
    await page.screenshot({ path: path.join(shots, 'web-hyperchaos8d.png') });
    assert.ok(await page.isHidden('#parameters'), 'a nominal plant shows no drawn parameters');
    // With a model error the page shows the parameters this episode drew, as the server has them.
    await page.selectOption('#model-error', 'gain');
    await page.click('#start');
    await page.waitForFunction(() => !document.getElementById('parameters').hidden);
    const randomizedEnv = await page.evaluate(() => window.mtlhrl.envId);
    const drawn = (await api(url, `/v1/envs/${randomizedEnv}/state`)).parameters.input_gain;
    const drawnText = await page.textContent('#parameters');
    assert.ok(drawnText.includes(`input_gain [${drawn.map((v) => v.toPrecision(3)).join(', ')}]`), drawnText);
    await page.selectOption('#model-error', 'none');

    // The daemon's run, listed, and its learning curve from the event stream.
    await page.waitForSelector(`#run-table tr[data-run="${run.run_id}"]`, { timeout: 20_000 });
    await page.click(`#run-table tr[data-run="${run.run_id}"]`);
    await page.waitForFunction(() => window.mtlhrl.runs.curve?.data[0].length === 3, null, { timeout: 60_000 });
    const curve = await page.evaluate(() => window.mtlhrl.runs.curve.data);
    const served = (await api(url, `/v1/runs/${run.run_id}/curve`)).points;
    assert.deepEqual(curve, [served.map((p) => p.env_steps), served.map((p) => p.iae)]);

    // (f) Nothing went wrong on the way.
    assert.deepEqual(problems, []);
    console.log(`page test passed: ${points} error points, ${blue} blue arm pixels (the Panda's ${pandaBlue}, the UR5 file's ${fileBlue}), ${touching.join(' and ')} drawn in contact, ${changed} changed, ${states.points} state points, a run's curve of ${curve[0].length} points; screenshots in ${shots}`);
  } finally {
    await browser.close();
    server.kill('SIGTERM');
    rmSync(data, { recursive: true, force: true });
  }
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
