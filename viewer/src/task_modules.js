// The task modules of the page (tasks/*.js): everything the page shows that only one task has. build.mjs
// finds every file in tasks/ and bundles it, so a new task's page is one new module and no edit here.
import modules from 'virtual:task-modules';

// What a module must export (README.md, "A task's module").
const MEMBERS = { task: 'string', summaryKind: 'string', pickerLabel: 'function', trialInfo: 'function',
  focusPoints: 'function', forceSeries: 'function', TopView: 'function' };

for (const [file, m] of Object.entries(modules)) {
  for (const [name, type] of Object.entries(MEMBERS)) {
    if (typeof m[name] !== type) throw new Error(`viewer/src/tasks/${file}: exports no ${type} '${name}'`);
  }
}

/// The module of a trial's task (its recording header's `task`).
export function moduleForTask(task) {
  const m = Object.values(modules).find((x) => x.task === task);
  if (!m) throw new Error(`no viewer module for task '${task}' (viewer/src/tasks/ has: ${Object.values(modules).map((x) => x.task).join(', ')})`);
  return m;
}

/// The module that draws a result's summary (by its `kind`), or null: not every task has a result panel.
export function moduleForSummary(summary) {
  return Object.values(modules).find((x) => x.summaryKind === summary?.kind && typeof x.resultPanel === 'function') ?? null;
}

/// What the test hook reports: each module's file and task.
export function moduleList() {
  return Object.entries(modules).map(([file, m]) => ({ file, task: m.task, summaryKind: m.summaryKind }));
}
