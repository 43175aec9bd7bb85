// Runs the Khronos glTF validator (npm package gltf-validator, installed in this folder by
// tools/setup) on one .glb/.gltf file and prints its report as JSON on stdout: the
// validator's `issues` object (numErrors, numWarnings, numInfos, numHints, messages[]).
// External resources (a .gltf's .bin) are read relative to the file.
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

const file = process.argv[2];
if (!file) {
  console.error('usage: gltf-validate FILE.(glb|gltf)');
  process.exit(2);
}
let bytes;
try {
  bytes = fs.readFileSync(file);
} catch (e) {
  console.error(`gltf-validate: cannot read '${file}': ${e.message}`);
  process.exit(2);
}
validator.validateBytes(new Uint8Array(bytes), {
  uri: path.basename(file),
  maxIssues: 1000,
  externalResourceFunction: (uri) => new Promise((resolve, reject) => {
    fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)),
                (err, data) => (err ? reject(err.toString()) : resolve(new Uint8Array(data))));
  }),
}).then((report) => {
  console.log(JSON.stringify(report.issues, null, 1));
  process.exit(report.issues.numErrors > 0 ? 1 : 0);
}, (err) => {
  console.error(`gltf-validate: '${file}': ${err}`);
  process.exit(2);
});
