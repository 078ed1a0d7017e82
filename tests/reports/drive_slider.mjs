// Drives a lesson page in headless Chromium through the DevTools protocol
// (Node's WebSocket, no package): waits for the page's script, takes the
// pictures of two canvases, drags a slider with the mouse as a person would,
// and takes them again. Used by tests/reports/lesson_test.cc.
//
//   node --experimental-websocket drive_slider.mjs CHROMIUM PAGE PROFILE OUT SLIDER MOVED STILL [SECTION...]
//
// SLIDER: the id of the range input to drag; MOVED, STILL: ids of a canvas
// the drag must change and of one it must leave alone. Writes OUT/moved-
// before.png, OUT/moved-after.png, OUT/still-before.png, OUT/still-after.png
// and OUT/step-SECTION.png for each SECTION (an element id) after the drag,
// and prints one JSON line: the slider's value before and after, the label
// texts and every console message or exception the page raised.
import { spawn } from 'node:child_process';
import { readFileSync, writeFileSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { setTimeout as sleep } from 'node:timers/promises';

const [chromium, page, profile, out, sliderId, movedId, stillId, ...sections] = process.argv.slice(2);
const browser = spawn(chromium, ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--remote-debugging-port=0', `--user-data-dir=${profile}`, '--window-size=1100,1400', page],
  { stdio: ['ignore', 'ignore', 'ignore'] });
const fail = (why) => { console.error(why); browser.kill('SIGKILL'); process.exit(1); };
setTimeout(() => fail('timed out'), 60000).unref();

// The port Chromium chose, from DevToolsActivePort in its profile.
const portFile = join(profile, 'DevToolsActivePort');
for (let k = 0; k < 200 && !existsSync(portFile); ++k) await sleep(100);
if (!existsSync(portFile)) fail('no DevToolsActivePort');
await sleep(200);
const port = readFileSync(portFile, 'utf8').split('\n')[0].trim();
let target = null;
for (let k = 0; k < 100 && !target; ++k) {
  const list = await (await fetch(`http://127.0.0.1:${port}/json/list`)).json();
  target = list.find((t) => t.type === 'page' && t.url.startsWith('file:'));
  if (!target) await sleep(100);
}
if (!target) fail('no page target');

const ws = new WebSocket(target.webSocketDebuggerUrl);
await new Promise((resolve, reject) => { ws.onopen = resolve; ws.onerror = reject; });
let next = 0;
const pending = new Map();
const messages = [];
ws.onmessage = (event) => {
  const m = JSON.parse(event.data);
  if (m.id !== undefined && pending.has(m.id)) { pending.get(m.id)(m); pending.delete(m.id); }
  else if (m.method === 'Runtime.consoleAPICalled')
    messages.push(m.params.type + ': ' + m.params.args.map((a) => a.value ?? a.description).join(' '));
  else if (m.method === 'Runtime.exceptionThrown')
    messages.push('exception: ' + (m.params.exceptionDetails.exception?.description ?? m.params.exceptionDetails.text));
};
const call = (method, params = {}) => new Promise((resolve) => {
  const id = ++next;
  pending.set(id, (m) => resolve(m.result ?? m));
  ws.send(JSON.stringify({ id, method, params }));
});
const evaluate = async (expression) => (await call('Runtime.evaluate', { expression, returnByValue: true })).result.value;

await call('Runtime.enable');
await call('Page.enable');
// The script has run when the body says so; a reload catches what ran before we listened.
await call('Page.reload');
for (let k = 0; k < 200 && (await evaluate("document.body && document.body.getAttribute('data-lesson-ready')")) !== 'yes'; ++k)
  await sleep(50);
const rect = async (id) => evaluate(`(function () { var e = document.getElementById(${JSON.stringify(id)});
  e.scrollIntoView({block: 'center'}); var r = e.getBoundingClientRect();
  return {x: r.left, y: r.top, width: r.width, height: r.height, pageX: r.left + window.scrollX,
          pageY: r.top + window.scrollY}; })()`);
const shoot = async (id, file) => {
  // The clip is in the document's coordinates; the mouse in the viewport's.
  const r = await rect(id);
  const shot = await call('Page.captureScreenshot', {
    format: 'png', captureBeyondViewport: true, clip: { x: r.pageX, y: r.pageY, width: r.width, height: r.height, scale: 1 } });
  writeFileSync(file, Buffer.from(shot.data, 'base64'));
};
const label = (id) => evaluate(`document.getElementById(${JSON.stringify(id.replace(/-slider$/, '-label'))}).textContent`);

await shoot(movedId, join(out, 'moved-before.png'));
await shoot(stillId, join(out, 'still-before.png'));
const before = { value: await evaluate(`document.getElementById(${JSON.stringify(sliderId)}).value`), label: await label(sliderId) };
// Drag the slider's thumb from its left end to 70% of its width.
const s = await rect(sliderId);
const y = s.y + s.height / 2;
await call('Input.dispatchMouseEvent', { type: 'mouseMoved', x: s.x + 4, y });
await call('Input.dispatchMouseEvent', { type: 'mousePressed', x: s.x + 4, y, button: 'left', clickCount: 1 });
for (let k = 1; k <= 10; ++k)
  await call('Input.dispatchMouseEvent', { type: 'mouseMoved', x: s.x + 4 + (0.7 * s.width - 4) * k / 10, y, button: 'left' });
await call('Input.dispatchMouseEvent', { type: 'mouseReleased', x: s.x + 0.7 * s.width, y, button: 'left', clickCount: 1 });
await sleep(200);
const after = { value: await evaluate(`document.getElementById(${JSON.stringify(sliderId)}).value`), label: await label(sliderId) };
await shoot(movedId, join(out, 'moved-after.png'));
await shoot(stillId, join(out, 'still-after.png'));
for (const section of sections) await shoot(section, join(out, `step-${section}.png`));
console.log(JSON.stringify({ before, after, messages }));
ws.close();
browser.kill('SIGKILL');
process.exit(0);
