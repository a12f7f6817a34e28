// Browser tests against the real lastmile-server running its default scenario (Salerno): the
// tower page served by the server in headless chromium, a pilot's client and an instructor's
// client (for the truth feed) on the same session over real WebSockets.
import { after, before, describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { kDist, kWebGlArgs, launch_browser } from './support/harness.js';
import { ProtocolClient, start_server } from './support/server_process.js';
import { ship_shape } from '../src/teleport_scene.js';

const kShots = join(kDist, 'screenshots');
const kR_m = 6378137;
const web_mercator = (lon, lat) => [kR_m * lon * Math.PI / 180, kR_m * Math.log(Math.tan(Math.PI / 4 + (lat * Math.PI) / 360))];
/// The default scenario's ships (scenarios/salerno_default.json) and their MMSIs.
const kShips = { kcs: 247123450, tug1: 247000101, pilot1: 247000201, anch1: 636012345 };

/// Distance between two WGS-84 points on a local sphere [m] (a few metres apart).
function distance_m(a, b) {
  const k = Math.PI / 180;
  const dn = (b.lat_deg - a.lat_deg) * k * kR_m;
  const de = (b.lon_deg - a.lon_deg) * k * kR_m * Math.cos(a.lat_deg * k);
  return Math.hypot(dn, de);
}

/// Where the truth feed had a vessel at time t_s ({ lat_deg, lon_deg, heading_rad }),
/// interpolated between the two truth frames around it; null when none bracket t_s.
function truth_at(frames, vessel_id, t_s) {
  const poses = frames.map((f) => ({ t_s: f.data.t_s, v: f.data.vessels.find((x) => x.vessel_id === vessel_id) }))
    .filter((p) => p.v).sort((a, b) => a.t_s - b.t_s);
  const i = poses.findIndex((p) => p.t_s >= t_s);
  if (i <= 0) return poses[i]?.t_s === t_s ? poses[i].v : null;
  const [a, b] = [poses[i - 1], poses[i]];
  const f = (t_s - a.t_s) / (b.t_s - a.t_s);
  const turn = Math.atan2(Math.sin(b.v.heading_rad - a.v.heading_rad), Math.cos(b.v.heading_rad - a.v.heading_rad));
  return { lat_deg: a.v.lat_deg + f * (b.v.lat_deg - a.v.lat_deg), lon_deg: a.v.lon_deg + f * (b.v.lon_deg - a.v.lon_deg),
    heading_rad: a.v.heading_rad + f * turn };
}

describe('web tower against the real lastmile-server', () => {
  let server, instructor, pilot, browser, page;
  const page_errors = [];

  before(async () => {
    server = await start_server();
    instructor = await ProtocolClient.connect(server.ws_url, server.instructor_token, server.session_id);
    assert.equal((await instructor.request({ type: 'subscribe', feeds: ['truth', 'ais'] })).type, 'ack');
    pilot = await ProtocolClient.connect(server.ws_url, server.pilot.token);
    assert.equal(pilot.welcome.role, 'pilot');
    assert.equal((await pilot.request({ type: 'subscribe', feeds: ['ais', 'events'] })).type, 'ack');
    browser = await launch_browser(kWebGlArgs);
    page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    page.on('pageerror', (e) => page_errors.push(e.message));
    page.setDefaultTimeout(30000);
    await page.goto(server.tower_url);
  });

  after(async () => {
    await browser?.close();
    instructor?.close();
    pilot?.close();
    await server?.stop();
  });

  it('joins as the controller and draws every ship of the scenario where the truth feed has it', async () => {
    await page.waitForSelector('#connection.conn-up');
    await page.waitForSelector('body[data-port="loaded"]');
    await page.waitForFunction((n) => window.lastmile_tower.map_view.target_layer.drawn().length === n,
      Object.keys(kShips).length, { timeout: 45000 });
    assert.equal(await page.evaluate(() => window.lastmile_tower.model.welcome.role), 'controller');
    // the weather and the time of day came with the subscription, before any change
    await page.waitForFunction(() => window.lastmile_tower.model.weather?.visibility_m > 0);
    assert.match(await page.locator('#weather dd[data-field="Time of day"]').textContent(), /^\d\d:\d\d:\d\d$/);
    const targets = await page.evaluate(() => window.lastmile_tower.model.targets.positioned().map((t) => ({
      mmsi: t.mmsi, vessel_id: t.position.vessel_id, t_s: t.position.t_s, lat_deg: t.position.lat_deg, lon_deg: t.position.lon_deg })));
    assert.deepEqual(Object.fromEntries(targets.map((t) => [t.vessel_id, t.mmsi])), kShips);
    const newest_s = Math.max(...targets.map((t) => t.t_s));
    await instructor.next((m) => m.type === 'truth' && m.data.t_s > newest_s, 20000, `a truth frame after t = ${newest_s} s`);
    const truth = instructor.received.filter((m) => m.type === 'truth');
    for (const t of targets) {
      const want = truth_at(truth, t.vessel_id, t.t_s);
      assert.ok(want, `no truth frames around t = ${t.t_s} s for ${t.vessel_id}`);
      assert.ok(distance_m(t, want) < 2, `${t.vessel_id}: AIS ${t.lat_deg},${t.lon_deg} vs truth ${want.lat_deg},${want.lon_deg}`);
    }
    const kcs = targets.find((t) => t.vessel_id === 'kcs');
    const at = web_mercator(kcs.lon_deg, kcs.lat_deg);
    await page.evaluate((c) => { const v = window.lastmile_tower.map_view.map.getView(); v.setZoom(16); v.setCenter(c); }, at);
    await page.waitForTimeout(400);
    const [pixel, expected] = await page.evaluate(([m, c]) => [window.lastmile_tower.map_view.target_pixel(m),
      window.lastmile_tower.map_view.map.getPixelFromCoordinate(c)], [kShips.kcs, at]);
    assert.ok(Math.hypot(pixel[0] - expected[0], pixel[1] - expected[1]) < 1, `${pixel} vs ${expected}`);
  });

  it('selecting a ship on the map shows its AIS data', async () => {
    const stat = await instructor.next((m) => m.type === 'ais' && m.data.msg === 'static' && m.data.vessel_id === 'kcs',
      45000, 'the static report of kcs');
    const pixel = await page.evaluate((m) => window.lastmile_tower.map_view.target_pixel(m), kShips.kcs);
    const box = await page.locator('#map').boundingBox();
    await page.mouse.click(box.x + pixel[0], box.y + pixel[1]);
    const field = (k) => page.locator(`#detail dd[data-field="${k}"]`).textContent();
    await page.waitForFunction(() => document.querySelector('#detail dd[data-field="MMSI"]')?.textContent === '247123450');
    await page.waitForFunction((name) => document.querySelector('#detail dd[data-field="Name"]')?.textContent === name,
      stat.data.name, { timeout: 45000 });
    assert.equal(await field('Call sign'), stat.data.call_sign);
    assert.equal(await field('Length'), `${stat.data.length_m.toFixed(1)} m`);
    // the detail shows the newest report's speed (a new report may come while we look)
    await page.waitForFunction((m) => {
      const sog_kn = window.lastmile_tower.model.targets.get(m).position.sog_mps * 3600 / 1852;
      return document.querySelector('#detail dd[data-field="SOG"]')?.textContent === `${sog_kn.toFixed(1)} kn`;
    }, kShips.kcs);
    assert.equal(await page.locator('#vessel-table tbody tr.selected td').first().textContent(), stat.data.name);
    mkdirSync(kShots, { recursive: true });
    await page.screenshot({ path: join(kShots, 'tower_server_selected.png') });
  });

  it("shows a pilot's clearance request, grants it by a click, and the pilot's client gets the clearance", async () => {
    const ask = { type: 'clearance_request', vessel_id: 'kcs', direction: 'entry', text: 'ETA 10 minutes' };
    assert.equal((await pilot.request(ask)).type, 'ack');
    const item = page.locator('#channel-requests li[data-request="kcs:entrance_channel"]');
    await item.waitFor();
    assert.match(await item.textContent(), /Salerno Express requests entry \(“ETA 10 minutes”\): pending/);
    await item.locator('button[data-answer="grant"]').click();
    const cleared = await pilot.next((m) => m.type === 'events' && m.data.kind === 'command' &&
      m.data.command.type === 'clearance', 20000, 'the clearance event');
    assert.equal(cleared.data.command.sender.role, 'controller');
    assert.equal(cleared.data.command.vessel_id, 'kcs');
    assert.ok(['inbound', 'outbound'].includes(cleared.data.command.clearance), cleared.data.command.clearance);
    await page.waitForSelector('#channel-requests li[data-request="kcs:entrance_channel"][data-status="granted"]');
    await page.waitForFunction(() => /for Salerno Express/.test(document.getElementById('channel-state').textContent));
  });

  it('carries VHF messages with their markers both ways between the tower and the pilot', async () => {
    const text = 'Salerno VTS, Salerno Express: Entry through the entrance channel, ETA 10 minutes.';
    assert.equal((await pilot.request({ type: 'vhf', channel: 12, marker: 'REQUEST', text })).type, 'ack');
    const heard = page.locator('#vhf-log li', { hasText: 'Entry through the entrance channel' });
    await heard.waitFor();
    assert.match(await heard.textContent(), /ch12 Salerno Express {2}REQUEST\. Salerno VTS, Salerno Express: Entry/);
    await page.selectOption('#vhf-channel', '12');
    await page.selectOption('#vhf-marker', 'INSTRUCTION');
    await page.selectOption('#vhf-to', 'kcs');
    await page.fill('#vhf-text', 'Salerno Express, proceed, keep to the centre line');
    await page.click('#vhf-form button[type="submit"]');
    const got = await pilot.next((m) => m.type === 'events' && m.data.kind === 'vhf' && m.data.role === 'controller',
      20000, "the tower's VHF message");
    assert.deepEqual([got.data.channel, got.data.marker, got.data.to_vessel_id, got.data.text],
      [12, 'INSTRUCTION', 'kcs', 'Salerno Express, proceed, keep to the centre line']);
    const line = page.locator('#vhf-log li', { hasText: 'proceed, keep to the centre line' });
    await line.first().waitFor();
    await page.waitForFunction(() => window.lastmile_tower.model.comms.entries().some((e) => e.own && e.echoed));
    await page.waitForTimeout(1300); // the log redraws at most once a second
    assert.equal(await page.locator('#vhf-log li.pending').count(), 0);
    assert.equal(await line.count(), 1, 'the server echo does not log the message twice');
    assert.match(await line.textContent(), /ch12 Salerno VTS → Salerno Express {2}INSTRUCTION\. Salerno Express, proceed/);
  });

  it("logs the pilot's horn as the ship sounding it", async () => {
    assert.equal((await pilot.request({ type: 'horn', on: true })).type, 'ack');
    const line = page.locator('#vhf-log li.signal', { hasText: 'Salerno Express sounding horn' });
    await line.first().waitFor();
    assert.equal((await pilot.request({ type: 'horn', on: false })).type, 'ack');
    await page.locator('#vhf-log li.signal', { hasText: 'Salerno Express horn silent' }).first().waitFor();
    assert.equal((await instructor.request({ type: 'horn', on: true })).code, 'forbidden');
  });

  it("shows the instructor's change of the sea state and visibility", async () => {
    const ack = await instructor.request({ type: 'weather', wave_height_m: 2.5, wave_from_deg: 200, visibility_nmi: 1 });
    assert.equal(ack.type, 'ack');
    await page.waitForFunction(() => /^2\.5 m from 200\.0°/.test(document.querySelector('#weather dd[data-field="Waves"]')?.textContent ?? ''));
    assert.equal(await page.locator('#weather dd[data-field="Visibility"]').textContent(), '1.00 NM');
  });

  it("teleports to the pilot's ship's bridge where the truth feed has the ship, with sky above and water below", async () => {
    await page.evaluate((m) => window.lastmile_tower.select(m), kShips.kcs);
    await page.click('#teleport-open');
    await page.waitForFunction(() => window.lastmile_tower.teleport.view()?.frames > 3);
    assert.equal(await page.locator('#teleport-title').textContent(), 'Bridge of Salerno Express');
    await page.waitForFunction(() => window.lastmile_tower.teleport.view().eye().source === 'ownship', null, { timeout: 10000 });
    assert.equal(await page.evaluate(() => window.lastmile_tower.model.ownship.vessel_id), 'kcs');
    const seen = await page.evaluate(() => {
      const { model, teleport } = window.lastmile_tower;
      const v = teleport.view();
      const img = v.pixels();
      const mean = (y0, y1) => {
        const sum = [0, 0, 0]; let n = 0;
        for (let y = Math.floor(y0 * img.height); y < y1 * img.height; y += 3) {
          for (let x = 0; x < img.width; x += 3) { for (let k = 0; k < 3; k++) sum[k] += img.data[4 * (y * img.width + x) + k]; n++; }
        }
        return sum.map((c) => c / n);
      };
      return { eye: v.eye(), t_s: model.now_s, particulars: model.targets.get(v.viewpoint.mmsi).static, sky: mean(0.05, 0.3), water: mean(0.52, 0.58), origin: v.origin,
        amplitude_m: v.water_.material.uniforms.amplitude_m.value, fog_m: v.water_.material.uniforms.fog_m.value };
    });
    assert.equal(seen.amplitude_m, 1.25, 'the waves are half the significant height the instructor set');
    assert.ok(Math.abs(seen.fog_m - 1852) < 1, `the haze closes in at the visibility: ${seen.fog_m}`);
    assert.ok(seen.sky[2] > seen.sky[0] + 30, `sky: ${seen.sky}`);
    assert.ok(seen.water[2] > seen.water[0] && seen.water[2] < seen.sky[2], `water: ${seen.water}`);
    // The instructor's truth feed reaches this test on its own socket; on a busy machine its
    // frame for the moment the page drew may not have come in yet.
    await instructor.next((m) => m.type === 'truth' && m.data.t_s >= seen.t_s, 20000, `a truth frame after t = ${seen.t_s} s`);
    const truth = instructor.received.filter((m) => m.type === 'truth');
    const latest = truth_at(truth, 'kcs', seen.t_s);
    assert.ok(latest, `truth frames around t = ${seen.t_s} s`);
    const k = Math.PI / 180;
    const x = (latest.lon_deg - seen.origin.lon_deg) * k * 6371008.8 * Math.cos(seen.origin.lat_deg * k);
    const z = -(latest.lat_deg - seen.origin.lat_deg) * k * 6371008.8;
    // back from the bridge to the ship's reference point along the truth heading
    const bridge_x_m = ship_shape(seen.particulars).bridge_x_m;
    const ship_x = seen.eye.x - bridge_x_m * Math.sin(latest.heading_rad);
    const ship_z = seen.eye.z + bridge_x_m * Math.cos(latest.heading_rad);
    assert.ok(Math.hypot(ship_x - x, ship_z - z) < 10, `ship from the eye ${ship_x},${ship_z} vs truth ${x},${z}`);
    const turn = seen.eye.heading_rad - latest.heading_rad;
    assert.ok(Math.abs(Math.atan2(Math.sin(turn), Math.cos(turn))) < 0.05, `heading ${seen.eye.heading_rad} vs ${latest.heading_rad}`);
    await page.screenshot({ path: join(kShots, 'tower_server_teleport.png') });
  });

  it('understands every frame the server sent and threw nothing', async () => {
    const errors = await page.evaluate(() => window.lastmile_tower.model.errors.filter((e) => e.level === 'error').map((e) => e.text));
    assert.deepEqual(errors, []);
    assert.deepEqual(page_errors, []);
  });
});
