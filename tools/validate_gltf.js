#!/usr/bin/env node
// Runs Khronos' glTF validator (npm gltf-validator) on one .glb or .gltf file.
//   NODE_PATH=build/npm/node_modules node tools/validate_gltf.js FILE [--json]
// Prints the number of errors, warnings, infos and hints and each error and warning (code,
// pointer, message), or the whole report with --json. Exit status: 0 no errors, 1 errors,
// 2 the validator or the file could not be loaded.
'use strict';
const fs = require('fs');
const path = require('path');

let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  console.error('validate_gltf: the npm package gltf-validator is not installed (tools/bootstrap installs it): ' + e.message);
  process.exit(2);
}
const file = process.argv[2];
if (!file) {
  console.error('usage: validate_gltf.js FILE [--json]');
  process.exit(2);
}
let bytes;
try {
  bytes = new Uint8Array(fs.readFileSync(file));
} catch (e) {
  console.error('validate_gltf: ' + file + ': ' + e.message);
  process.exit(2);
}
validator
  .validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    externalResourceFunction: (uri) => Promise.reject(new Error('external resource ' + uri + ' not loaded')),
  })
  .then((report) => {
    const i = report.issues;
    if (process.argv.includes('--json')) {
      console.log(JSON.stringify(report, null, 2));
    } else {
      console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
      for (const m of i.messages)
        if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer || ''}: ${m.message}`);
    }
    process.exit(i.numErrors > 0 ? 1 : 0);
  })
  .catch((e) => {
    console.error('validate_gltf: ' + file + ': ' + e);
    process.exit(2);
  });
