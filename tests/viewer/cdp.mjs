// A minimal Chrome DevTools Protocol client over --remote-debugging-pipe (fd 3: commands in, fd 4:
// replies and events out, each message JSON terminated by NUL). No npm package needed.
import { spawn } from 'node:child_process';

export function launchChromium(binary, args) {
  const child = spawn(binary, [...args, '--remote-debugging-pipe'], { stdio: ['ignore', 'ignore', 'pipe', 'pipe', 'pipe'] });
  const stderr = [];
  child.stderr.on('data', (d) => stderr.push(d.toString()));
  const out = child.stdio[3], inp = child.stdio[4];
  let nextId = 1, buffer = '';
  const pending = new Map(), listeners = [];
  inp.on('data', (chunk) => {
    buffer += chunk.toString();
    let end;
    while ((end = buffer.indexOf('\0')) >= 0) {
      const msg = JSON.parse(buffer.slice(0, end));
      buffer = buffer.slice(end + 1);
      if (msg.id && pending.has(msg.id)) {
        const { resolve, reject } = pending.get(msg.id);
        pending.delete(msg.id);
        if (msg.error) reject(new Error(`${msg.error.message} (${msg.error.code})`));
        else resolve(msg.result);
      } else {
        for (const l of listeners) l(msg);
      }
    }
  });
  const send = (method, params = {}, sessionId) => new Promise((resolve, reject) => {
    const id = nextId++;
    pending.set(id, { resolve, reject });
    out.write(JSON.stringify({ id, method, params, ...(sessionId ? { sessionId } : {}) }) + '\0');
  });
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
  return {
    send, exited, stderr: () => stderr.join(''),
    on: (f) => listeners.push(f),
    close: async () => {
      try { await Promise.race([send('Browser.close'), new Promise((r) => setTimeout(r, 3000))]); } catch { /* gone */ }
      child.kill('SIGKILL');
      await exited;
    },
  };
}
