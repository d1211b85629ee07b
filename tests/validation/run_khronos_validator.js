#!/usr/bin/env node
// Development tool: run the Khronos glTF-Validator (npm package "gltf-validator",
// installed with `npm install -g gltf-validator`) on glTF/GLB files and print its report.
//
//   node run_khronos_validator.js FILE            -> the report of FILE, as JSON
//   node run_khronos_validator.js FILE1 FILE2 ... -> {"FILE1": report, "FILE2": report, ...}
//
// External resources (buffer/image URIs) are read from the folder of the file being validated.
// Exit status: 0 when every file was validated (whatever the verdict), 3 when the validator
// could not be loaded or refused to run on a file (e.g. format not detected).
// CI does not have the validator: its verdicts are recorded in tests/data/validation/expected.json.
'use strict';
const fs = require('fs');
const path = require('path');

function loadValidator() {
  try {
    return require('gltf-validator');
  } catch (e) {
    // A global npm install is not on Node's module path by default.
    const { execSync } = require('child_process');
    const root = execSync('npm root -g', { encoding: 'utf8' }).trim();
    return require(path.join(root, 'gltf-validator'));
  }
}

async function validateFile(validator, file) {
  const full = path.resolve(file);
  const bytes = new Uint8Array(fs.readFileSync(full));
  return validator.validateBytes(bytes, {
    uri: path.basename(full),
    maxIssues: 0,  // no limit
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        const resource = path.resolve(path.dirname(full), decodeURIComponent(uri));
        fs.readFile(resource, (err, data) => (err ? reject(err.toString()) : resolve(new Uint8Array(data))));
      }),
  });
}

async function main() {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: run_khronos_validator.js FILE [FILE...]');
    process.exit(2);
  }
  let validator;
  try {
    validator = loadValidator();
  } catch (e) {
    console.error('gltf-validator is not installed (npm install -g gltf-validator): ' + e.message);
    process.exit(3);
  }
  const reports = {};
  let failed = false;
  for (const file of files) {
    try {
      reports[file] = await validateFile(validator, file);
    } catch (e) {
      console.error(file + ': the validator did not run: ' + e);
      reports[file] = { validatorFailure: String(e) };
      failed = true;
    }
  }
  const out = files.length === 1 ? reports[files[0]] : reports;
  // exitCode, not exit(): exit() would cut off output still queued for a pipe.
  process.stdout.write(JSON.stringify(out, null, 2) + '\n');
  process.exitCode = failed ? 3 : 0;
}

main();
