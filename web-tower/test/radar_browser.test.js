// The radar PPI in headless chromium: the built tower page with its radar panel transmitting,
// fed binary spoke frames in the documented format by a WebSocket peer; pixels of the WebGL
// canvas must show the echo where it is, nothing where it is not, fade with the sweep
// (afterglow) and turn with head-up; the panel sends the subscription and the controls.
import { after, before, describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { WebSocketServer } from 'ws';
import { kDist, launch_browser, serve_dist } from './support/harness.js';
import { revolution, spoke_message } from './support/radar_frames.js';

const kSize_px = 400;
const kRange_m = 3704;
// an echo block east of the antenna: spokes 124-132 of 512 (87-93 deg), cells 120-136 of 256
const kEcho = { spoke_first: 124, spoke_last: 132, cell_first: 120, cell_last: 136 };
const kEchoPx = { x: 200 + 100, y: 200 };  // 1860 m east at 200 px per 3704 m
const kWestPx = { x: 100, y: 200 };
const kNorthPx = { x: 200, y: 100 };

/// A peer for both of the page's links (the tower's and the radar's): welcome, ack, and the
/// radar connection kept for sending video.
async function start_peer() {
  const wss = new WebSocketServer({ host: '127.0.0.1', port: 0 });
  await new Promise((ok) => wss.on('listening', ok));
  const peer = { url: `ws://127.0.0.1:${wss.address().port}/ws`, received: [], radar: null, wss };
  wss.on('connection', (ws) => ws.on('message', (data) => {
    const m = JSON.parse(String(data));
    peer.received.push(m);
    if (m.type === 'hello') ws.send(JSON.stringify({ v: 1, type: 'welcome', re: m.seq, role: 'controller', session_id: 1, vessel_id: '', feeds: ['ais', 'events', 'radar'], server: 'radar test peer' }));
    else ws.send(JSON.stringify({ v: 1, type: 'ack', re: m.seq }));
    if (m.type === 'subscribe' && m.feeds.includes('radar')) peer.radar = ws;
  }));
  return peer;
}

describe('radar PPI in chromium', () => {
  let http, peer, browser, page;
  const page_errors = [];
  const spokes = revolution({ spoke_count: 512, cell_count: 256, range_m: kRange_m, echo: kEcho });
  const send = (list) => peer.radar.send(spoke_message(list));
  const pixel = (p) => page.evaluate(([x, y]) => window.lastmile_radar.ppi.pixel(x, y), [p.x, p.y]);

  before(async () => {
    http = await serve_dist();
    peer = await start_peer();
    browser = await launch_browser();
    page = await browser.newPage({ viewport: { width: 1600, height: 1400 } });
    page.on('pageerror', (e) => page_errors.push(e.message));
    page.setDefaultTimeout(20000);
    await page.goto(`${http.url}?ws=${encodeURIComponent(peer.url)}&token=radar-test-token&radar=shore&radar_px=${kSize_px}`);
    const deadline = Date.now() + 20000;
    while (!peer.radar && Date.now() < deadline) await new Promise((ok) => setTimeout(ok, 50));
  });

  after(async () => {
    await browser?.close();
    for (const c of peer?.wss.clients ?? []) c.terminate();
    await new Promise((ok) => peer?.wss.close(ok));
    await http?.close();
  });

  it('subscribes to the shore radar on its own link', () => {
    assert.ok(peer.radar, 'the radar panel did not subscribe');
    const sub = peer.received.find((m) => m.type === 'subscribe' && m.feeds.includes('radar'));
    assert.deepEqual(sub.feeds, ['radar']);
    assert.equal(sub.antenna, 'shore');
  });

  it('paints the echo where it is and nothing where it is not', async () => {
    send(spokes.slice(0, 141));
    await page.waitForFunction(([x, y]) => window.lastmile_radar.ppi.pixel(x, y)[0] > 180, [kEchoPx.x, kEchoPx.y]);
    const echo = await pixel(kEchoPx);
    const west = await pixel(kWestPx);
    const north = await pixel(kNorthPx);
    assert.ok(echo[0] > 180 && echo[1] > 120, `echo pixel ${echo}`);
    assert.ok(west[0] < 20 && north[0] < 20, `empty pixels ${west} ${north}`);
    const just_inside = await pixel({ x: kEchoPx.x - 15, y: kEchoPx.y });
    assert.ok(just_inside[0] < 20, `range resolution: ${just_inside}`);
    mkdirSync(join(kDist, 'screenshots'), { recursive: true });
    await page.locator('#panel-radar').screenshot({ path: join(kDist, 'screenshots', 'radar_ppi.png') });
  });

  it('lets the echo fade as the sweep goes on (afterglow)', async () => {
    const bright = (await pixel(kEchoPx))[0];
    send(spokes.slice(141));
    await page.waitForFunction(([x, y, b]) => window.lastmile_radar.ppi.pixel(x, y)[0] < b * 0.6, [kEchoPx.x, kEchoPx.y, bright]);
    const faded = (await pixel(kEchoPx))[0];
    assert.ok(faded > 40, `the afterglow keeps the echo visible: ${faded}`);
  });

  it('turns the picture head-up with the platform heading in the frames', async () => {
    const ship = revolution({ spoke_count: 512, cell_count: 256, range_m: kRange_m, echo: kEcho, heading_rad: Math.PI / 2 });
    await page.selectOption('#panel-radar select:nth-of-type(2)', 'head-up');
    send(ship.slice(0, 141));
    await page.waitForFunction(([x, y]) => window.lastmile_radar.ppi.pixel(x, y)[0] > 180, [kNorthPx.x, kNorthPx.y]);
    assert.ok((await pixel(kEchoPx))[0] < 20, 'the echo left the east side');
    await page.selectOption('#panel-radar select:nth-of-type(2)', 'north-up');
  });

  it('draws ARPA targets, lists CPA/TCPA and sends the controls', async () => {
    const scan = { kind: 'scan', antenna: 'shore', antenna_id: 0, t_s: 10, site: { north_m: 0, east_m: 0, heading_rad: 0, course_rad: 0, speed_mps: 0 },
      range_m: kRange_m, spoke_count: 512, cell_count: 256, period_s: 2.5, controls: {}, guard_zones: [], plots: 1,
      tracks: [{ id: 4, state: 'tracking', auto_acquired: false, t_s: 10, north_m: 0, east_m: 1860, range_m: 1860, bearing_rad: Math.PI / 2,
        course_rad: Math.PI, speed_mps: 5, north_mps: -5, east_mps: 0, relative_north_mps: -5, relative_east_mps: 0,
        cpa_m: 1860, tcpa_s: 0, cpa_alarm: false, past: [{ north_m: 50, east_m: 1860 }] }] };
    peer.radar.send(JSON.stringify({ v: 1, type: 'radar', seq: 1, tick: 500, data: scan }));
    await page.waitForFunction(() => document.querySelector('#panel-radar .radar-tracks li')?.textContent.includes('4 tracking'));
    // the overlay draws the symbol on the next animation frame (see the exclusion area below)
    const ring_at = [kEchoPx.x, kEchoPx.y - 7];
    await page.waitForFunction(([x, y]) => {
      const p = document.getElementById('radar-overlay').getContext('2d').getImageData(x, y, 1, 1).data;
      return p[3] > 0 && p[1] > 100;
    }, ring_at, { timeout: 10000 }).catch(() => {});
    const ring = await page.evaluate(([x, y]) => [...document.getElementById('radar-overlay').getContext('2d').getImageData(x, y, 1, 1).data], ring_at);
    assert.ok(ring[3] > 0 && ring[1] > 100, `ARPA symbol ring ${ring}`);
    await page.evaluate(() => { const s = document.querySelector('#panel-radar input[data-control=gain_pct]'); s.value = '80'; s.dispatchEvent(new Event('change')); });
    await page.selectOption('#panel-radar select:nth-of-type(1)', '1.5');
    const deadline = Date.now() + 10000;
    while (Date.now() < deadline && peer.received.filter((m) => m.type === 'radar_control').length < 2) await new Promise((ok) => setTimeout(ok, 50));
    const controls = peer.received.filter((m) => m.type === 'radar_control');
    assert.deepEqual(controls.map(({ antenna, gain_pct, range_nmi }) => ({ antenna, gain_pct, range_nmi })),
      [{ antenna: 'shore', gain_pct: 80, range_nmi: undefined }, { antenna: 'shore', gain_pct: undefined, range_nmi: 1.5 }]);
    assert.deepEqual(page_errors, []);
  });

  it('draws an exclusion area corner by corner, shows the server\'s areas and removes one', async () => {
    const corners_px = [{ x: 300, y: 120 }, { x: 360, y: 120 }, { x: 330, y: 170 }];
    await page.click('#radar-exclude');
    for (const position of corners_px) await page.locator('#radar-overlay').click({ position });
    await page.click('#radar-exclude');
    const sent = async (action) => {
      const deadline = Date.now() + 10000;
      while (Date.now() < deadline && !peer.received.some((m) => m.type === 'arpa' && m.action === action)) await new Promise((ok) => setTimeout(ok, 50));
      return peer.received.find((m) => m.type === 'arpa' && m.action === action);
    };
    const add = await sent('exclusion_area');
    assert.ok(add, 'no exclusion_area was sent');
    assert.equal(add.antenna, 'shore');
    assert.equal(add.exclusion_id, 1);
    assert.equal(add.points.length, 3);
    const px_per_m = kSize_px / 2 / kRange_m;
    corners_px.forEach((c, i) => {
      const dx = c.x - kSize_px / 2;
      const dy = c.y - kSize_px / 2;
      assert.ok(Math.abs(add.points[i].range_nmi - Math.hypot(dx, dy) / px_per_m / 1852) < 0.02, `corner ${i} range ${add.points[i].range_nmi}`);
      const bearing = (Math.atan2(dx, -dy) * 180 / Math.PI + 360) % 360;
      assert.ok(Math.abs(add.points[i].bearing_deg - bearing) < 1.5, `corner ${i} bearing ${add.points[i].bearing_deg}`);
    });
    const points = add.points.map((p) => ({ north_m: p.range_nmi * 1852 * Math.cos(p.bearing_deg * Math.PI / 180),
      east_m: p.range_nmi * 1852 * Math.sin(p.bearing_deg * Math.PI / 180) }));
    const scan = { kind: 'scan', antenna: 'shore', antenna_id: 0, t_s: 12, site: { north_m: 0, east_m: 0, heading_rad: 0, course_rad: 0, speed_mps: 0 },
      range_m: kRange_m, spoke_count: 512, cell_count: 256, period_s: 2.5, controls: { gain_ratio: 0.5, sea_ratio: 0.9, rain_ratio: 0.4 },
      guard_zones: [], exclusion_areas: [{ id: 1, shape: 'polygon', points }], plots: 0, tracks: [] };
    peer.radar.send(JSON.stringify({ v: 1, type: 'radar', seq: 2, tick: 600, data: scan }));
    await page.waitForFunction(() => document.querySelector('#radar-exclusions li')?.textContent.includes('excl 1 polygon 3 corners'));
    // The list is rebuilt when the scan arrives; the overlay is drawn on the next animation
    // frame, which a busy machine can put off: wait for the fill rather than read it at once.
    const fill_at = [330, 137];
    await page.waitForFunction(([x, y]) => {
      const p = document.getElementById('radar-overlay').getContext('2d').getImageData(x, y, 1, 1).data;
      return p[3] > 0 && p[0] > p[1];
    }, fill_at, { timeout: 10000 }).catch(() => {});
    const inside = await page.evaluate(([x, y]) => [...document.getElementById('radar-overlay').getContext('2d').getImageData(x, y, 1, 1).data], fill_at);
    assert.ok(inside[3] > 0 && inside[0] > inside[1], `exclusion area fill ${inside}`);
    assert.equal(await page.locator('#panel-radar input[data-control=sea_pct]').inputValue(), '90');
    assert.equal(await page.locator('#panel-radar input[data-control=rain_pct]').inputValue(), '40');
    await page.click('#radar-exclusions button[data-exclusion="1"]');
    const remove = await sent('remove_exclusion_area');
    assert.ok(remove, 'no remove_exclusion_area was sent');
    assert.equal(remove.exclusion_id, 1);
    assert.deepEqual(page_errors, []);
  });
});
