// Writes the JSON Schemas of the Foxglove message types despin derives (docs/console.md,
// "Derived channels") from the npm package @foxglove/schemas into common/foxglove/schemas/,
// one file per type, exactly as the package defines them (JSON.stringify of its objects).
// Run after updating @foxglove/schemas: node tests/console/dump-foxglove-schemas.mjs
import { writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import * as schemas from "@foxglove/schemas/jsonschema.js";

export const kDerivedTypes = ["FrameTransform", "SceneUpdate", "Log"];
const out = join(dirname(fileURLToPath(import.meta.url)), "../../common/foxglove/schemas");
for (const t of kDerivedTypes) writeFileSync(join(out, `foxglove.${t}.json`), JSON.stringify(schemas[t]));
console.log(`wrote ${kDerivedTypes.length} schemas to ${out}`);
