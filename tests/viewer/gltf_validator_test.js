// `rubicon export`'s glTF against the Khronos glTF validator (npm gltf-validator): the paper's
// panel and the 40-unit demonstration building, each simulated and exported, must give no errors.
//
//   node gltf_validator_test.js --rubicon build/bin/rubicon --root . --node-modules build/render/viewer-npm/node_modules [--building yes]
'use strict';
const fs = require('fs');
const path = require('path');
const h = require('./harness.js');

const options = h.parseArguments(process.argv.slice(2), ['rubicon', 'root', 'node-modules']);
const validator = h.packages(options['node-modules'])('gltf-validator');
const root = path.resolve(options.root);
const rubicon = path.resolve(options.rubicon);
const work = h.temporaryFolder('gltf-test');
const checks = new h.Checks();

async function validated(plan, name, expectStatus) {
  const run = path.join(work, name);
  h.rubicon(rubicon, ['simulate', path.join(root, plan), '-o', run, '-q'], expectStatus);
  const glb = path.join(work, `${name}.glb`);
  h.rubicon(rubicon, ['export', run, '--gltf', glb, '-q']);
  const bytes = new Uint8Array(fs.readFileSync(glb));
  const report = await validator.validateBytes(bytes, { uri: `${name}.glb`, maxIssues: 0 });
  const issues = report.issues;
  const errors = issues.messages.filter((m) => m.severity === 0);
  console.log(`  ${name}.glb: ${(bytes.length / 1e6).toFixed(1)} MB, ${report.info.nodeCount ?? '?'} nodes, ${report.info.animationCount} animation, ` +
    `${issues.numErrors} errors, ${issues.numWarnings} warnings, ${issues.numInfos} infos, ${issues.numHints} hints`);
  h.assert(issues.numErrors === 0, `the validator found ${issues.numErrors} errors:\n${errors.slice(0, 20).map((m) => `${m.code} ${m.pointer || ''}: ${m.message}`).join('\n')}`);
  h.assert(report.info.animationCount === 1, `${report.info.animationCount} animations`);
  return report;
}

(async () => {
  await checks.check("the paper panel's glTF is valid glTF 2.0", () => validated('scenes/paper-panel/panel.plan.yaml', 'panel', 0));
  if (options.building === 'yes')
    await checks.check("the 40-unit building's glTF is valid glTF 2.0", () => validated('scenes/demo-building/building.plan.yaml', 'building', 0));
})()
  .catch((error) => {
    console.log(`not ok - the glTF tests could not run\n  ${String(error.stack || error)}`);
    ++checks.failed;
  })
  .finally(() => {
    checks.finish();
    fs.rmSync(work, { recursive: true, force: true });
  });
