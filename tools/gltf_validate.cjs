#!/usr/bin/env node
// Validates glTF files with the Khronos glTF Validator (the npm package
// gltf-validator; install it with `npm install --prefix build gltf-validator`
// and run with NODE_PATH=build/node_modules). Prints one line per file,
// "FILE: E errors, W warnings, I infos", then each error and warning; exits 1
// if any file has an error or a warning, 2 if the validator is not installed.
'use strict';
const fs = require('fs');
let validator;
try {
    validator = require('gltf-validator');
} catch (e) {
    console.log('SKIPPED: the npm package gltf-validator is not installed (npm install --prefix build gltf-validator)');
    process.exit(2);
}

async function main(files) {
    let bad = 0;
    for (const file of files) {
        const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {uri: file, maxIssues: 50});
        const i = report.issues;
        console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos`);
        for (const m of i.messages)
            if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer || '/'}: ${m.message}`);
        if (i.numErrors > 0 || i.numWarnings > 0) ++bad;
    }
    console.log(`${files.length - bad} passed, ${bad} failed`);
    process.exit(bad > 0 ? 1 : 0);
}

main(process.argv.slice(2)).catch((e) => {
    console.log('validator failed: ' + e);
    process.exit(1);
});
