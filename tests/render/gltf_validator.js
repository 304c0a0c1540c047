// Validates a glTF file with Khronos' glTF validator (npm package gltf-validator) and prints
// its counts; exits 1 if it reports an error or a warning, 2 if it cannot run.
//   node tests/render/gltf_validator.js FILE.glb   (NODE_PATH: the folder holding the module)
'use strict';
const fs = require('fs');
let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  console.error('gltf_validator.js: the npm package gltf-validator is not installed: ' + e.message);
  process.exit(2);
}
const file = process.argv[2];
validator.validateBytes(new Uint8Array(fs.readFileSync(file)))
  .then((report) => {
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ` +
                `${i.numInfos} infos, ${report.info.drawCallCount} meshes drawn, ` +
                `${report.info.materialCount} materials, ${report.info.animationCount} animation`);
    for (const m of i.messages) console.log(`  ${m.severity} ${m.code} ${m.pointer}: ${m.message}`);
    process.exit(i.numErrors === 0 && i.numWarnings === 0 ? 0 : 1);
  })
  .catch((e) => {
    console.error('gltf_validator.js: ' + e);
    process.exit(2);
  });
