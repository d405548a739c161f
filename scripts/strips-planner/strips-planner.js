#!/usr/bin/env node
// IPC command line for the npm `strips` planner: strips-planner.js DOMAIN PROBLEM PLAN
// [--search bfs|strips-bfs|strips-dfs]. Parsing, successor generation and goal tests are the
// library's (strips.load, strips.getChildStates, strips.isGoal); the default search `bfs` is
// a breadth-first search over them with duplicate detection at generation (optimal in plan
// length), `strips-bfs` / `strips-dfs` call the library's own strips.solve.
// The library reads lowercase names without hyphens and no `not` opening an `and`: give it
// corvid's compat export (`corvid export --strips`). Exit codes follow corvid's table:
// 0 plan written, 3 input the library cannot parse, 10 no plan exists (search exhausted).
'use strict';

const fs = require('fs');
const path = require('path');

const EXIT_INPUT = 3;
const EXIT_UNSOLVABLE = 10;

function usage() {
  process.stderr.write('usage: strips-planner.js DOMAIN PROBLEM PLAN [--search bfs|strips-bfs|strips-dfs]\n');
  process.exit(2);
}

const args = process.argv.slice(2);
let search = 'bfs';
const files = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--search') search = args[++i];
  else files.push(args[i]);
}
if (files.length !== 3 || !['bfs', 'strips-bfs', 'strips-dfs'].includes(search)) usage();
const [domainFile, problemFile, planFile] = files;

let strips;
try {
  strips = require('strips');
} catch (e) {
  process.stderr.write('strips-planner: the npm package "strips" is not installed; run ' +
                       '`npm ci --prefix ' + path.dirname(__filename) + '`\n');
  process.exit(1);
}
// baseN parameter combinations: slower, but complete (actions may repeat an argument).
strips.fast = false;

process.on('uncaughtException', (e) => {
  const where = e.location ? ` at line ${e.location.start.line}, column ${e.location.start.column}` : '';
  process.stderr.write(`strips-planner: cannot read the task${where}: ${e.message}\n`);
  process.exit(EXIT_INPUT);
});

function breadthFirst(domain, init, goal) {
  const key = (s) => strips.stateToString(s);
  const nodes = [{ state: init, parent: -1, action: null }];
  const seen = new Set([key(init)]);
  for (let head = 0; head < nodes.length; ++head) {
    const node = nodes[head];
    if (strips.isGoal(node.state, goal)) {
      const steps = [];
      for (let n = head; nodes[n].parent >= 0; n = nodes[n].parent) steps.push(nodes[n].action);
      return steps.reverse();
    }
    for (const child of strips.getChildStates(domain, node.state)) {
      const k = key(child.state);
      if (seen.has(k)) continue;
      seen.add(k);
      nodes.push({ state: child.state, parent: head, action: strips.actionToString(child.action) });
    }
  }
  return null;
}

for (const f of [domainFile, problemFile]) {
  if (!fs.existsSync(f)) {
    process.stderr.write(`strips-planner: no such file: ${f}\n`);
    process.exit(EXIT_INPUT);
  }
}

strips.load(domainFile, problemFile, (domain, problem) => {
  let steps = null;
  if (search === 'bfs') {
    steps = breadthFirst(domain, problem.states[0], problem.states[1]);
  } else {
    const solutions = strips.solve(domain, problem, search === 'strips-dfs', 1);
    if (solutions && solutions.length > 0) steps = solutions[0].path;
  }
  if (steps === null) {
    process.stderr.write('strips-planner: search space exhausted, no plan\n');
    process.exit(EXIT_UNSOLVABLE);
  }
  const text = steps.map((s) => `(${s})`).join('\n') + (steps.length ? '\n' : '') +
               `; cost = ${steps.length} (unit cost)\n`;
  fs.writeFileSync(planFile + '.tmp', text);
  fs.renameSync(planFile + '.tmp', planFile);
  process.stdout.write(`strips-planner: plan of ${steps.length} steps written to ${planFile}\n`);
  process.exit(0);
});
