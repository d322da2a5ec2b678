// Validates glTF binaries with the Khronos glTF-Validator (npm gltf-validator):
//   node validate_gltf.js FILE.glb...
// Prints each file's error/warning counts and every error; exits 1 if any file has an error.
'use strict';
const fs = require('fs');
const validator = require('gltf-validator');

async function main(files) {
  let failed = false;
  for (const file of files) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)));
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos`);
    for (const m of i.messages) {
      if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer || ''}: ${m.message}`);
    }
    if (i.numErrors > 0) failed = true;
  }
  process.exit(failed ? 1 : 0);
}
main(process.argv.slice(2)).catch((e) => { console.error(e); process.exit(1); });
