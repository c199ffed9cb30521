// Bundles src/main.js (three.js included) into dist/viewer.bundle.js, the one asset CMake embeds
// into the CLI (client/html_report.cpp). `npm ci && npm run build`; the bundle is committed so a
// build without network uses it as is.
import { build } from 'esbuild';

await build({
  entryPoints: ['src/main.js'],
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['chrome100', 'firefox100', 'safari15'],
  legalComments: 'none',
  outfile: 'dist/viewer.bundle.js',
  logLevel: 'info',
});
