// Validate .glb/.gltf files with the Khronos glTF-Validator; prints one JSON report per
// file (an array) on stdout. Usage: node tools/validate-gltf.mjs FILE...
import { readFile } from "node:fs/promises";
import validator from "gltf-validator";

const reports = [];
for (const path of process.argv.slice(2)) {
  const data = new Uint8Array(await readFile(path));
  const report = await validator.validateBytes(data, {
    uri: path,
    maxIssues: 100,
    externalResourceFunction: () => Promise.reject(new Error("no external resources")),
  });
  reports.push({ path, issues: report.issues });
}
process.stdout.write(JSON.stringify(reports, null, 1) + "\n");
