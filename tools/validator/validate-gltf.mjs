// validate-gltf.mjs — runs the Khronos glTF Validator on .glb/.gltf files.
//
//   node tools/validator/validate-gltf.mjs FILE...
//
// Prints, per file, the report's summary line and every issue (errors,
// warnings, infos, hints). Exit status: 0 when no file has an error or a
// warning; 1 when one has; 2 for bad arguments or an unreadable file; 77 when
// the gltf-validator package is not installed here (run scripts/install-
// validator), which ctest reports as skipped (tests/validator).
// The package version is pinned in package.json / package-lock.json next to
// this script; node resolves it from node_modules in this folder.
import { readFile } from 'node:fs/promises';
import { basename } from 'node:path';

const kSkipped = 77;
const kSeverity = ['error', 'warning', 'info', 'hint'];

let validator;
try {
  validator = await import('gltf-validator');
} catch (error) {
  console.log(`skipped: gltf-validator is not installed next to ${import.meta.url} ` +
              `(run scripts/install-validator): ${error.message.split('\n')[0]}`);
  process.exit(kSkipped);
}

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node validate-gltf.mjs FILE...');
  process.exit(2);
}

let failed = false;
for (const file of files) {
  let bytes;
  try {
    bytes = await readFile(file);
  } catch (error) {
    console.error(`${file}: cannot be read: ${error.message}`);
    process.exit(2);
  }
  const report = await validator.validateBytes(new Uint8Array(bytes), {
    uri: basename(file),
    maxIssues: 0,  // no limit: list everything
    // Our assets are self-contained; an external reference is itself an error.
    externalResourceFunction: (uri) => Promise.reject(`external resource ${uri} not allowed`),
  });
  const issues = report.issues;
  console.log(`${file}: ${report.validatorVersion}: errors ${issues.numErrors}, ` +
              `warnings ${issues.numWarnings}, infos ${issues.numInfos}, ` +
              `hints ${issues.numHints}${issues.truncated ? ' (truncated)' : ''}`);
  if (report.info) {
    const info = report.info;
    console.log(`  generator "${info.generator}", ${info.drawCallCount} draw calls, ` +
                `${info.totalVertexCount} vertices, ${info.totalTriangleCount} triangles, ` +
                `${info.materialCount} materials`);
  }
  for (const message of issues.messages) {
    const where = message.pointer ?? (message.offset !== undefined ? `byte ${message.offset}` : '');
    console.log(`  ${kSeverity[message.severity] ?? message.severity} ${message.code} ` +
                `${where}: ${message.message}`);
  }
  if (issues.numErrors > 0 || issues.numWarnings > 0) failed = true;
}
process.exit(failed ? 1 : 0);
