// Bundles the viewer (src/main.js, with three.js) into one minified script, and minifies its
// style, with esbuild's API. render/CMakeLists.txt runs it at build time:
//   node bundle.js NODE_MODULES OUTDIR
// NODE_MODULES is where `npm ci` put the packages of package-lock.json; OUTDIR gets viewer.js
// and viewer.css. The script is an IIFE, not an ES module: pages opened from file:// may not
// load modules.
'use strict';
const path = require('path');
const { createRequire } = require('module');

const [nodeModules, outdir] = process.argv.slice(2);
if (!nodeModules || !outdir) {
  console.error('usage: node bundle.js NODE_MODULES OUTDIR');
  process.exit(2);
}
const esbuild = createRequire(path.join(path.resolve(nodeModules), 'noop.js'))('esbuild');
const src = path.join(__dirname, 'src');
const common = { bundle: true, minify: true, logLevel: 'warning', legalComments: 'eof', nodePaths: [path.resolve(nodeModules)] };
try {
  esbuild.buildSync({ ...common, entryPoints: [path.join(src, 'main.js')], format: 'iife', target: 'es2020', outfile: path.join(outdir, 'viewer.js') });
  esbuild.buildSync({ ...common, entryPoints: [path.join(src, 'viewer.css')], outfile: path.join(outdir, 'viewer.css') });
} catch (error) {
  // esbuild has printed the errors, with their files and lines.
  process.exit(1);
}
